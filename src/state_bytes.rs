//! The serialized FMU state: a versioned, checksummed byte string of [`ModelData`].
//!
//! Layout: magic `HHTSTATE`, format version (u32), formation fingerprint (u64), payload length
//! (u64), payload, FNV-1a checksum of everything before it (u64); all little-endian. The payload
//! is the fields of `ModelData` in a fixed order, vectors as a u64 length and their items.

use std::fmt;

use crate::brake::air::params::AirSettings;
use crate::hash::fnv1a_64;
use crate::model::{
    AirData, BrakeSource, FocusData, Inputs, Model, ModelData, ModelKind, Parameters,
    ProfileSource, VehicleOutputs,
};
use crate::profile::VerticalProfile;
use crate::solver::CouplerPeaks;
use crate::train::TrainState;

const MAGIC: &[u8; 8] = b"HHTSTATE";
/// Version of the byte layout; bump it whenever `ModelData` or its order changes.
pub const STATE_FORMAT_VERSION: u32 = 7;
const HEADER_LEN: usize = 8 + 4 + 8 + 8;

#[derive(Debug, Clone, PartialEq)]
pub struct StateError {
    pub message: String,
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

fn fail(message: impl Into<String>) -> StateError {
    StateError {
        message: message.into(),
    }
}

/// Serializes a model's state.
pub fn to_bytes(model: &Model, data: &ModelData) -> Vec<u8> {
    let mut w = Writer {
        out: Vec::with_capacity(estimated_len(data)),
    };
    write_data(&mut w, data);
    let payload = w.out;
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len() + 8);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&model.config().fingerprint().to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = fnv1a_64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Decodes bytes made by [`to_bytes`] for this model's formation; anything else is refused
/// with a message saying what is wrong.
pub fn from_bytes(model: &Model, bytes: &[u8]) -> Result<ModelData, StateError> {
    if bytes.len() < HEADER_LEN + 8 {
        return Err(fail(format!(
            "serialized state of {} bytes is too short to be a state of this FMU",
            bytes.len()
        )));
    }
    if &bytes[..8] != MAGIC {
        return Err(fail(
            "serialized state does not start with this FMU's marker",
        ));
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
    if version != STATE_FORMAT_VERSION {
        return Err(fail(format!(
            "serialized state has format version {version}; this FMU reads version {STATE_FORMAT_VERSION}"
        )));
    }
    let fingerprint = u64::from_le_bytes(bytes[12..20].try_into().unwrap());
    if fingerprint != model.config().fingerprint() {
        return Err(fail(format!(
            "serialized state belongs to another formation (fingerprint {fingerprint:016x}, this FMU's is {:016x})",
            model.config().fingerprint()
        )));
    }
    let len = u64::from_le_bytes(bytes[20..28].try_into().unwrap());
    if len != (bytes.len() - HEADER_LEN - 8) as u64 {
        return Err(fail(format!(
            "serialized state is truncated or padded: header says {len} payload bytes, {} are there",
            bytes.len() as i128 - HEADER_LEN as i128 - 8
        )));
    }
    let body_end = bytes.len() - 8;
    let sum = u64::from_le_bytes(bytes[body_end..].try_into().unwrap());
    if sum != fnv1a_64(&bytes[..body_end]) {
        return Err(fail(
            "serialized state is corrupt: its checksum does not match",
        ));
    }
    let mut r = Reader {
        bytes: &bytes[HEADER_LEN..body_end],
        pos: 0,
    };
    let data = read_data(&mut r)?;
    if r.pos != r.bytes.len() {
        return Err(fail(
            "serialized state has trailing bytes after its payload",
        ));
    }
    check_shape(model, &data)?;
    model
        .check_air_state(&data)
        .map_err(|e| fail(format!("serialized state is inconsistent: {e}")))?;
    Ok(data)
}

fn estimated_len(d: &ModelData) -> usize {
    8 * (32 + 6 * d.train.velocity.len() + 4 * d.coupler_force.len())
}

struct Writer {
    out: Vec<u8>,
}

impl Writer {
    fn f64(&mut self, v: f64) {
        self.out.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.out.extend_from_slice(&v.to_le_bytes());
    }
    fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.f64(x));
    }
    fn usizes(&mut self, v: &[usize]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.u64(x as u64));
    }
    fn i32s(&mut self, v: &[i32]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|&x| self.u64(i64::from(x) as u64));
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], StateError> {
        if self.bytes.len() - self.pos < n {
            return Err(fail("serialized state ends in the middle of a field"));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u64(&mut self) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn len(&mut self) -> Result<usize, StateError> {
        let n = self.u64()?;
        if n > (self.bytes.len() - self.pos) as u64 / 8 {
            return Err(fail(format!(
                "serialized state claims a list of {n} items that is not there"
            )));
        }
        Ok(n as usize)
    }
    fn f64s(&mut self) -> Result<Vec<f64>, StateError> {
        let n = self.len()?;
        (0..n).map(|_| self.f64()).collect()
    }
    fn usizes(&mut self) -> Result<Vec<usize>, StateError> {
        let n = self.len()?;
        (0..n).map(|_| self.u64().map(|v| v as usize)).collect()
    }
    fn i32s(&mut self) -> Result<Vec<i32>, StateError> {
        let n = self.len()?;
        (0..n)
            .map(|_| {
                let v = self.u64()? as i64;
                i32::try_from(v)
                    .map_err(|_| fail(format!("serialized state has a handle code {v}")))
            })
            .collect()
    }
    fn flag(&mut self, what: &str) -> Result<bool, StateError> {
        match self.u64()? {
            0 => Ok(false),
            1 => Ok(true),
            k => Err(fail(format!("serialized state has {what} = {k}"))),
        }
    }
}

fn write_data(w: &mut Writer, d: &ModelData) {
    w.f64(d.time);
    let p = &d.parameters;
    w.u64(p.brake_source as u64);
    w.usizes(&p.station_vehicle);
    w.u64(p.profile_source as u64);
    for v in [
        p.profile.grade_before,
        p.profile.grade_after,
        p.profile.change_point,
        p.profile.radius,
    ] {
        w.f64(v);
    }
    for v in [
        p.v0,
        p.slack,
        p.switching_speed,
        p.chassis_stiffness,
        p.shoe_friction_scale,
        p.step_size,
        p.wheel_rail_friction,
        p.irregularity_scale,
    ] {
        w.f64(v);
    }
    w.u64(p.focus_enabled as u64);
    w.u64(p.irregularity_enabled as u64);
    w.u64(p.track_elastic as u64);
    let i = &d.inputs;
    w.f64s(&i.bc_pressure);
    w.f64s(&i.gradient);
    w.f64s(&i.station_pressure);
    w.f64s(&i.loco_force);
    w.f64s(&d.train.displacement);
    w.f64s(&d.train.velocity);
    w.f64s(&d.peaks.tension);
    w.f64s(&d.peaks.compression);
    w.f64s(&d.coupler_force);
    w.f64s(&d.vehicle.acceleration);
    w.f64s(&d.vehicle.brake_force);
    w.f64s(&d.focus.state);
    w.f64s(&d.focus.wheel);
    w.f64s(&d.focus.coupler);
    w.f64(d.focus.max_qp);
    w.f64(d.focus.max_dpp);
    for v in d.focus.max_qp_at.iter().chain(&d.focus.max_dpp_at) {
        w.u64(*v);
    }
    w.f64s(&d.focus.body);
    // The air brake (format 5), after everything of format 4: its settings, its inputs, its
    // state and outputs.
    match &p.air {
        None => w.u64(0),
        Some(a) => {
            w.u64(1);
            w.f64(a.regulated_pressure);
            w.f64(a.radio_delay);
            w.u64(a.radio_lost as u64);
            w.f64(a.eot_delay);
            w.f64(a.switch_pressure);
            w.f64(a.switch_scatter);
            w.u64(a.scatter_seed);
        }
    }
    w.i32s(&i.brake_handle);
    w.f64s(&i.service_reduction);
    w.u64(i.eot_vent as u64);
    let a = &d.air;
    w.f64s(&a.state);
    w.i32s(&a.applied_handle);
    w.f64s(&a.applied_reduction);
    w.f64s(&a.bp);
    w.f64s(&a.ar);
    w.f64s(&a.bc);
    w.f64s(&a.arrival);
    // Format 6: the brake system alone's BC step means (empty for the train).
    w.f64s(&a.bc_step_mean);
}

fn read_data(r: &mut Reader<'_>) -> Result<ModelData, StateError> {
    let time = r.f64()?;
    let brake_source = match r.u64()? {
        1 => BrakeSource::PerVehicle,
        2 => BrakeSource::Stations,
        3 => BrakeSource::Air,
        k => return Err(fail(format!("serialized state has brake.source = {k}"))),
    };
    let station_vehicle = r.usizes()?;
    let profile_source = match r.u64()? {
        1 => ProfileSource::Inputs,
        2 => ProfileSource::BuiltIn,
        k => return Err(fail(format!("serialized state has profile.source = {k}"))),
    };
    let profile = VerticalProfile {
        grade_before: r.f64()?,
        grade_after: r.f64()?,
        change_point: r.f64()?,
        radius: r.f64()?,
    };
    let parameters = Parameters {
        brake_source,
        station_vehicle,
        profile_source,
        profile,
        v0: r.f64()?,
        slack: r.f64()?,
        switching_speed: r.f64()?,
        chassis_stiffness: r.f64()?,
        shoe_friction_scale: r.f64()?,
        step_size: r.f64()?,
        wheel_rail_friction: r.f64()?,
        irregularity_scale: r.f64()?,
        focus_enabled: match r.u64()? {
            0 => false,
            1 => true,
            k => return Err(fail(format!("serialized state has focus.enabled = {k}"))),
        },
        irregularity_enabled: match r.u64()? {
            0 => false,
            1 => true,
            k => {
                return Err(fail(format!(
                    "serialized state has irregularity.enabled = {k}"
                )))
            }
        },
        track_elastic: match r.u64()? {
            0 => false,
            1 => true,
            k => return Err(fail(format!("serialized state has track.elastic = {k}"))),
        },
        air: None,
    };
    let inputs = Inputs {
        bc_pressure: r.f64s()?,
        gradient: r.f64s()?,
        station_pressure: r.f64s()?,
        loco_force: r.f64s()?,
        brake_handle: Vec::new(),
        service_reduction: Vec::new(),
        eot_vent: false,
    };
    let train = TrainState {
        displacement: r.f64s()?,
        velocity: r.f64s()?,
    };
    let peaks = CouplerPeaks {
        tension: r.f64s()?,
        compression: r.f64s()?,
    };
    let coupler_force = r.f64s()?;
    let vehicle = VehicleOutputs {
        acceleration: r.f64s()?,
        brake_force: r.f64s()?,
    };
    let focus = FocusData {
        state: r.f64s()?,
        wheel: r.f64s()?,
        coupler: r.f64s()?,
        max_qp: r.f64()?,
        max_dpp: r.f64()?,
        max_qp_at: [r.u64()?, r.u64()?],
        max_dpp_at: [r.u64()?, r.u64()?],
        body: r.f64s()?,
    };
    let mut parameters = parameters;
    let mut inputs = inputs;
    parameters.air = if r.flag("the air brake's presence")? {
        Some(AirSettings {
            regulated_pressure: r.f64()?,
            radio_delay: r.f64()?,
            radio_lost: r.flag("air.radio_lost")?,
            eot_delay: r.f64()?,
            switch_pressure: r.f64()?,
            switch_scatter: r.f64()?,
            scatter_seed: r.u64()?,
        })
    } else {
        None
    };
    inputs.brake_handle = r.i32s()?;
    inputs.service_reduction = r.f64s()?;
    inputs.eot_vent = r.flag("brake.eot_vent")?;
    let air = AirData {
        state: r.f64s()?,
        applied_handle: r.i32s()?,
        applied_reduction: r.f64s()?,
        bp: r.f64s()?,
        ar: r.f64s()?,
        bc: r.f64s()?,
        arrival: r.f64s()?,
        bc_step_mean: r.f64s()?,
    };
    Ok(ModelData {
        air,
        focus,
        time,
        parameters,
        inputs,
        train,
        peaks,
        coupler_force,
        vehicle,
    })
}

fn check_shape(model: &Model, d: &ModelData) -> Result<(), StateError> {
    let c = model.config();
    let (n, m) = (c.vehicle_count(), c.coupler_count());
    let n_loco = c.locomotives.len();
    let air_n = if c.air_brake.is_some() { n } else { 0 };
    let air_loco = if c.air_brake.is_some() { n_loco } else { 0 };
    let step_mean_n = if model.kind() == ModelKind::BrakeSystem {
        n
    } else {
        0
    };
    let checks: [(&str, usize, usize); 26] = [
        (
            "BC step means (the brake-system FMU's; the train FMU has none)",
            d.air.bc_step_mean.len(),
            step_mean_n,
        ),
        ("brake handles", d.inputs.brake_handle.len(), n_loco),
        (
            "service reductions",
            d.inputs.service_reduction.len(),
            n_loco,
        ),
        (
            "applied brake handles",
            d.air.applied_handle.len(),
            air_loco,
        ),
        (
            "applied service reductions",
            d.air.applied_reduction.len(),
            air_loco,
        ),
        ("air brake BP pressures", d.air.bp.len(), air_n),
        ("air brake AR pressures", d.air.ar.len(), air_n),
        ("air brake BC pressures", d.air.bc.len(), air_n),
        ("air brake arrival times", d.air.arrival.len(), air_n),
        (
            "air brake settings",
            usize::from(d.parameters.air.is_some()),
            usize::from(c.air_brake.is_some()),
        ),
        (
            "brake stations",
            d.parameters.station_vehicle.len(),
            c.stations.len(),
        ),
        ("vehicle pressures", d.inputs.bc_pressure.len(), n),
        ("vehicle gradients", d.inputs.gradient.len(), n),
        (
            "station pressures",
            d.inputs.station_pressure.len(),
            c.stations.len(),
        ),
        (
            "locomotive forces",
            d.inputs.loco_force.len(),
            c.locomotives.len(),
        ),
        ("displacements", d.train.displacement.len(), n),
        ("speeds", d.train.velocity.len(), n),
        ("peak tensions", d.peaks.tension.len(), m),
        ("peak compressions", d.peaks.compression.len(), m),
        ("coupler forces", d.coupler_force.len(), m),
        ("accelerations", d.vehicle.acceleration.len(), n),
        ("brake forces", d.vehicle.brake_force.len(), n),
        (
            "focused-vehicle state values",
            d.focus.state.len(),
            model.focus().map_or(0, |f| f.state_len()),
        ),
        (
            "focused-vehicle wheel outputs",
            d.focus.wheel.len(),
            model.focus().map_or(0, |f| f.wheel_output_len()),
        ),
        (
            "car-body acceleration outputs",
            d.focus.body.len(),
            model.focus().map_or(0, |f| f.body_output_len()),
        ),
        (
            "coupler swing outputs",
            d.focus.coupler.len(),
            model
                .focus()
                .map_or(0, |_| crate::vehicle::focus::COUPLER_OUTPUTS * m),
        ),
    ];
    for (what, got, want) in checks {
        if got != want {
            return Err(fail(format!(
                "serialized state has {got} {what}; this formation has {want}"
            )));
        }
    }
    if d.parameters.station_vehicle.iter().any(|&s| s >= n) {
        return Err(fail(
            "serialized state names a brake station beyond the last vehicle",
        ));
    }
    if d.parameters
        .station_vehicle
        .windows(2)
        .any(|w| w[0] >= w[1])
    {
        return Err(fail(
            "serialized state has brake stations that do not increase along the train",
        ));
    }
    // The model never keeps a non-finite number (a step that makes one is undone), so a state
    // with one was not made by this FMU.
    let p = &d.parameters;
    let scalars = [
        ("time", d.time),
        ("profile.grade_before", p.profile.grade_before),
        ("profile.grade_after", p.profile.grade_after),
        ("profile.change_point", p.profile.change_point),
        ("profile.vertical_curve_radius", p.profile.radius),
        ("v0", p.v0),
        ("coupler.slack", p.slack),
        ("coupler.switching_speed", p.switching_speed),
        ("coupler.chassis_stiffness", p.chassis_stiffness),
        ("brake.shoe_friction_scale", p.shoe_friction_scale),
        ("solver.step_size", p.step_size),
        ("wheel_rail.friction", p.wheel_rail_friction),
        ("irregularity.scale", p.irregularity_scale),
    ];
    if let Some((what, v)) = scalars.iter().find(|(_, v)| !v.is_finite()) {
        return Err(fail(format!(
            "serialized state has a non-finite {what} = {v}"
        )));
    }
    if let Some(a) = &p.air {
        let values = [
            ("air.regulated_pressure", a.regulated_pressure),
            ("air.radio_delay", a.radio_delay),
            ("air.eot_delay", a.eot_delay),
            ("air.switch_pressure", a.switch_pressure),
            ("air.switch_scatter", a.switch_scatter),
        ];
        if let Some((what, v)) = values.iter().find(|(_, v)| !v.is_finite()) {
            return Err(fail(format!(
                "serialized state has a non-finite {what} = {v}"
            )));
        }
    }
    let lists: [(&str, &[f64]); 17] = [
        ("service reduction", &d.inputs.service_reduction),
        ("applied service reduction", &d.air.applied_reduction),
        ("air brake BP pressure", &d.air.bp),
        ("air brake AR pressure", &d.air.ar),
        ("air brake BC pressure", &d.air.bc),
        ("air brake arrival time", &d.air.arrival),
        ("vehicle pressure", &d.inputs.bc_pressure),
        ("vehicle gradient", &d.inputs.gradient),
        ("station pressure", &d.inputs.station_pressure),
        ("locomotive force", &d.inputs.loco_force),
        ("displacement", &d.train.displacement),
        ("speed", &d.train.velocity),
        ("peak tension", &d.peaks.tension),
        ("peak compression", &d.peaks.compression),
        ("coupler force", &d.coupler_force),
        ("acceleration", &d.vehicle.acceleration),
        ("brake force", &d.vehicle.brake_force),
    ];
    for (what, values) in lists {
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(fail(format!(
                "serialized state has a non-finite {what} = {} (item {})",
                values[k],
                k + 1
            )));
        }
    }
    Ok(())
}
