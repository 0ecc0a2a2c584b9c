//! One wheelset on rigid straight track, with the full wheel–rail force element
//! ([`super::contact`]) and an optional axlebox suspension to a body that moves along the track
//! at the forward speed V: the first dynamic building block of the 3D vehicles (MODEL.md §6).
//!
//! # Degrees of freedom
//!
//! Lateral y, vertical z, roll φ and yaw ψ of the wheelset (vehicle frame: x forward, y left, z
//! up; z relative to the centred rigid-contact axle height), with their rates. Vertical and roll
//! are real degrees of freedom on Zhai's Hertz springs (≈ 280 Hz bounce for a 25 t axle on rigid
//! track), which is what the vehicle–track model needs; on rigid track nothing damps them, so
//! runs start from the static equilibrium ([`Wheelset::static_equilibrium`]). The spin is not a
//! degree of freedom: [`WheelRailContact::spin_equilibrium`] balances the longitudinal creep
//! torque at every evaluation (the spin mode's time constant is below a millisecond). The forward
//! speed V is an input, held through a step (the longitudinal train supplies it).
//!
//! Equations of motion (small angles, gyroscopic coupling of the spinning axle included):
//!
//! ```text
//!   m ÿ  = F_y,contact + F_y,suspension + F_y,applied
//!   m z̈  = F_z,contact − m g − W              (W: the body's load on the two axleboxes)
//!   Ixx φ̈ = M_x,contact + Iyy ω ψ̇
//!   Izz ψ̈ = M_z,contact + M_z,suspension + M_z,applied − Iyy ω φ̇
//! ```
//!
//! Suspension, per axlebox at ±b from the wheelset centre (optional): lateral k_y, c_y and
//! longitudinal k_x, c_x to the body, which runs on the track centre line (its lateral position
//! and yaw are inputs, zero by default), giving F_y = −2k_y(y − y_b) − 2c_y ẏ and
//! M_z = −2k_x b²(ψ − ψ_b) − 2c_x b² ψ̇.
//!
//! # Integrator
//!
//! Classical fourth-order Runge–Kutta at a fixed step, on a fixed-size state array (no
//! allocation). Why RK4 rather than semi-implicit Euler: (1) the kinematic oscillation must keep
//! its phase over many cycles, and RK4 is fourth order (a unit test checks the order; the error
//! after 0.5 s at h = 10⁻⁴ s is 2×10⁻¹³ m); (2) its stability region covers both kinds of
//! stiffness the element has — the undamped Hertz modes on the imaginary axis (|ωh| < 2.83;
//! ≈ 0.2 for the wagon wheelset at h = 10⁻⁴ s, tread or flange) and the creep damping on the
//! negative real axis (λh < 2.78, λ ≈ 2f/(m·V̄), f Kalker's creep coefficient), where
//! semi-implicit Euler, first order with damping, stops at λh = 2.
//! The creep damping grows as 1/V̄ at low speed, which is why the rolling speed has a floor, and
//! the floor bounds the step: for the C80 wheelset on LM/CHN75 (f22 ≈ 1.5×10⁷ N per wheel on the
//! tread) λ ≈ 2.7×10⁴ s⁻¹·(1 m/s)/v_floor, so the default floor of 3 m/s gives λh ≈ 1.8 at
//! h = 2×10⁻⁴ s ([`Wheelset::creep_damping_rate`] measures it at any pose; in the assembled
//! wagon, examples/wagon_stability.rs --fastest, the wheelsets' lateral mode at the floor has
//! λ ≈ −1.1×10⁴ s⁻¹, |R(λh)| = 0.43; at a floor of 2 m/s it had −1.67×10⁴ s⁻¹, |R| = 2.2 > 1). A lower floor needs a
//! proportionally smaller step; above it the creep law is Kalker's, unchanged. MODEL.md §9
//! allows RK4 next to Zhai's two-step method; both are explicit.

use std::sync::Arc;

use super::contact::{
    ContactGeometry, ContactParams, RailMotion, WheelRailContact, WheelsetForces, WheelsetPose,
    WheelsetRates,
};
use super::params::WagonK6;
use crate::train::GRAVITY;
use crate::wheel_rail::{Result, WheelRailError};

/// Springs and dampers of one axlebox to the body (per axlebox; two per wheelset).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxleboxSuspension {
    /// Longitudinal stiffness k_x [N/m].
    pub kx: f64,
    /// Lateral stiffness k_y [N/m].
    pub ky: f64,
    /// Longitudinal damping c_x [N s/m].
    pub cx: f64,
    /// Lateral damping c_y [N s/m].
    pub cy: f64,
    /// Lateral semi-spacing b of the axleboxes [m].
    pub semi_spacing: f64,
}

/// Mass, inertia, load and suspension of the wheelset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetParams {
    /// Mass [kg].
    pub mass: f64,
    /// Principal inertias Ixx (roll), Iyy (spin), Izz (yaw) [kg m²].
    pub inertia: [f64; 3],
    /// Vertical load of the body on the two axleboxes together, W [N].
    pub sprung_load: f64,
    /// Axlebox suspension; `None` for a free wheelset.
    pub suspension: Option<AxleboxSuspension>,
}

impl WheelsetParams {
    /// A wheelset of the C80 on K6 bogies (VEHICLES.md §A): mass and inertias of the table, the
    /// body load that makes its wheel loads the wagon's static wheel load, and the adapter pads
    /// (k_x, k_y per axlebox at the journal semi-spacing) to the body, undamped.
    pub fn c80(wagon: &WagonK6) -> Self {
        let mass = wagon.masses.wheelset;
        Self {
            mass,
            inertia: wagon.inertias.wheelset,
            sprung_load: 2.0 * wagon.static_wheel_load() - mass * GRAVITY,
            suspension: Some(AxleboxSuspension {
                kx: wagon.adapter_pad.kx,
                ky: wagon.adapter_pad.ky,
                cx: 0.0,
                cy: 0.0,
                semi_spacing: wagon.geometry.journal_semi_spacing,
            }),
        }
    }

    /// The same wheelset without suspension (free in y and ψ).
    pub fn free(self) -> Self {
        Self {
            suspension: None,
            ..self
        }
    }

    /// Axle load on the rails, m g + W [N].
    pub fn axle_load(&self) -> f64 {
        self.mass * GRAVITY + self.sprung_load
    }
}

/// State of the wheelset, vehicle frame (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetState {
    pub pose: WheelsetPose,
    /// Lateral, vertical, roll and yaw rates (the forward speed is an input).
    pub rates: [f64; 4],
}

impl WheelsetState {
    fn to_array(self) -> [f64; 8] {
        let p = self.pose;
        let r = self.rates;
        [p.y, p.z, p.roll, p.yaw, r[0], r[1], r[2], r[3]]
    }

    fn from_array(x: &[f64; 8]) -> Self {
        Self {
            pose: WheelsetPose {
                y: x[0],
                z: x[1],
                roll: x[2],
                yaw: x[3],
            },
            rates: [x[4], x[5], x[6], x[7]],
        }
    }

    fn wheelset_rates(&self, speed: f64) -> WheelsetRates {
        WheelsetRates {
            speed,
            lateral: self.rates[0],
            vertical: self.rates[1],
            roll: self.rates[2],
            yaw: self.rates[3],
        }
    }
}

/// Inputs held through a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetInputs {
    /// Forward speed V [m/s] (≥ 0).
    pub speed: f64,
    /// Lateral force applied at the wheelset centre [N], +left.
    pub lateral_force: f64,
    /// Yaw moment applied to the wheelset [N m].
    pub yaw_moment: f64,
    /// Torque applied about the axle (+y) [N m], e.g. a brake torque (< 0 rolling forward).
    pub axle_torque: f64,
    /// Lateral position of the body at the axleboxes [m].
    pub body_lateral: f64,
    /// Yaw of the body [rad].
    pub body_yaw: f64,
}

/// A wheelset on rigid straight track (see the module documentation).
#[derive(Debug, Clone)]
pub struct Wheelset {
    params: WheelsetParams,
    contact: WheelRailContact,
    state: WheelsetState,
    time: f64,
}

impl Wheelset {
    /// A wheelset at rest at the centred rigid-contact position (not yet loaded: call
    /// [`static_equilibrium`](Self::static_equilibrium) and [`set_state`](Self::set_state)).
    pub fn new(
        params: WheelsetParams,
        geometry: Arc<ContactGeometry>,
        contact: ContactParams,
    ) -> Self {
        Self {
            params,
            contact: WheelRailContact::new(geometry, contact),
            state: WheelsetState::default(),
            time: 0.0,
        }
    }

    pub fn params(&self) -> &WheelsetParams {
        &self.params
    }

    pub fn contact(&self) -> &WheelRailContact {
        &self.contact
    }

    pub fn state(&self) -> &WheelsetState {
        &self.state
    }

    pub fn set_state(&mut self, state: WheelsetState) {
        self.state = state;
    }

    /// Time integrated so far [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Contact forces at the current state.
    pub fn forces(&self, inputs: &WheelsetInputs) -> Result<WheelsetForces> {
        self.contact.evaluate(
            &self.state.pose,
            &self.state.wheelset_rates(inputs.speed),
            inputs.axle_torque,
        )
    }

    /// Time derivative of the state array and the contact forces behind it, on rigid track
    /// (the rails do not move).
    fn derivative(
        &self,
        x: &[f64; 8],
        inputs: &WheelsetInputs,
    ) -> Result<([f64; 8], WheelsetForces)> {
        self.derivative_on_rails(x, inputs, &RailMotion::default())
    }

    /// Accelerations (ÿ, z̈, φ̈, ψ̈) at the current state.
    pub fn accelerations(&self, inputs: &WheelsetInputs) -> Result<[f64; 4]> {
        let (d, _) = self.derivative(&self.state.to_array(), inputs)?;
        Ok([d[4], d[5], d[6], d[7]])
    }

    /// Advances the state by one RK4 step of `h` [s] with the inputs held. On error (the
    /// wheelset left the contact table) the state is unchanged.
    pub fn step(&mut self, h: f64, inputs: &WheelsetInputs) -> Result<()> {
        let x = self.state.to_array();
        let add = |a: &[f64; 8], k: &[f64; 8], c: f64| {
            let mut out = *a;
            for (o, d) in out.iter_mut().zip(k) {
                *o += c * d;
            }
            out
        };
        let (k1, _) = self.derivative(&x, inputs)?;
        let (k2, _) = self.derivative(&add(&x, &k1, 0.5 * h), inputs)?;
        let (k3, _) = self.derivative(&add(&x, &k2, 0.5 * h), inputs)?;
        let (k4, _) = self.derivative(&add(&x, &k3, h), inputs)?;
        let mut next = x;
        for i in 0..8 {
            next[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        self.state = WheelsetState::from_array(&next);
        self.time += h;
        Ok(())
    }

    /// The largest creep-damping rate of the lateral, vertical, roll and yaw motions at the
    /// current pose at standstill, max_i |∂a_i/∂v_i| [1/s] (forward differences of the
    /// accelerations in each rate). Below the creep-speed floor the creep law is viscous with a
    /// coefficient ∝ 1/v_floor; an explicit RK4 step h is stable while h times this rate stays
    /// below 2.78 on the real axis, and keeps a margin for the coupled modes below ≈ 1.5. For the
    /// C80 wheelset on LM/CHN75 it is ≈ 2.7×10⁴ s⁻¹ × (1 m/s)/v_floor on the tread (lateral
    /// motion), ≈ 10 % less in flange contact.
    pub fn creep_damping_rate(&self, inputs: &WheelsetInputs) -> Result<f64> {
        let at_rest = WheelsetInputs {
            speed: 0.0,
            ..*inputs
        };
        let x = self.state.to_array();
        let (d0, _) = self.derivative(&x, &at_rest)?;
        let dv = 1e-7;
        let mut rate = 0.0f64;
        for i in 4..8 {
            let mut xi = x;
            xi[i] += dv;
            let (di, _) = self.derivative(&xi, &at_rest)?;
            rate = rate.max(((di[i] - d0[i]) / dv).abs());
        }
        Ok(rate)
    }

    /// Contact forces of the wheelset at rest (no creep) at lateral position `y`, height `z`
    /// and roll `roll`, yaw zero.
    fn rest_forces(&self, y: f64, z: f64, roll: f64) -> Result<WheelsetForces> {
        let pose = WheelsetPose {
            y,
            z,
            roll,
            yaw: 0.0,
        };
        let state = self
            .contact
            .contact_state(&pose, &WheelsetRates::default())?;
        Ok(self.contact.forces(&state, 0.0))
    }

    /// Vertical and roll equilibrium at lateral position `y` (Newton on z and φ with a
    /// central-difference Jacobian; the Hertz springs are smooth while both wheels touch).
    /// Returns (z, φ, forces).
    fn vertical_equilibrium(&self, y: f64) -> Result<(f64, f64, WheelsetForces)> {
        let g = self
            .contact
            .geometry()
            .lookup(y, 0.0)
            .ok_or_else(|| WheelRailError::Contact {
                y,
                message: "outside the contact table".into(),
            })?;
        let load = self.params.axle_load();
        let hertz = self.contact.params().hertz;
        let cos_d = 0.5 * (g.wheels[0].angle.cos() + g.wheels[1].angle.cos());
        let (mut z, mut roll) = (g.height - hertz.approach(0.5 * load) / cos_d, g.roll);
        let residual = |z: f64, roll: f64| -> Result<([f64; 2], WheelsetForces)> {
            let f = self.rest_forces(y, z, roll)?;
            Ok(([f.force[2] - load, f.moment[0]], f))
        };
        let (dz, dr) = (1e-9, 1e-9);
        for _ in 0..60 {
            let (r, f) = residual(z, roll)?;
            if r[0].abs() < 1e-9 * load && r[1].abs() < 1e-9 * load {
                return Ok((z, roll, f));
            }
            let (rzp, _) = residual(z + dz, roll)?;
            let (rzm, _) = residual(z - dz, roll)?;
            let (rrp, _) = residual(z, roll + dr)?;
            let (rrm, _) = residual(z, roll - dr)?;
            let j = [
                [
                    (rzp[0] - rzm[0]) / (2.0 * dz),
                    (rrp[0] - rrm[0]) / (2.0 * dr),
                ],
                [
                    (rzp[1] - rzm[1]) / (2.0 * dz),
                    (rrp[1] - rrm[1]) / (2.0 * dr),
                ],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det == 0.0 || !det.is_finite() {
                break;
            }
            let step_z = (r[0] * j[1][1] - r[1] * j[0][1]) / det;
            let step_r = (j[0][0] * r[1] - j[1][0] * r[0]) / det;
            // Damped: the approach stays within a factor of two per iteration.
            let limit = hertz.approach(0.5 * load);
            z -= step_z.clamp(-limit, limit);
            roll -= step_r.clamp(-limit, limit);
        }
        Err(WheelRailError::Contact {
            y,
            message: "no vertical/roll equilibrium (a wheel has lifted?)".into(),
        })
    }

    /// The wheelset at rest at lateral position `y` [m] in vertical and roll equilibrium under
    /// its load (yaw and rates zero): the initial state of a run started off-centre without a
    /// bounce transient (the Hertz modes are undamped on rigid track).
    pub fn rest_state(&self, y: f64) -> Result<WheelsetState> {
        let (z, roll, _) = self.vertical_equilibrium(y)?;
        Ok(WheelsetState {
            pose: WheelsetPose {
                y,
                z,
                roll,
                yaw: 0.0,
            },
            rates: [0.0; 4],
        })
    }

    /// The static equilibrium at rest (V = 0, no creep, yaw zero) under a lateral force
    /// `lateral_force` [N] at the wheelset centre (+left), the body centred: the position where
    /// the normal forces and the suspension alone carry the load and the force. At rest the
    /// creep law with its speed floor is a stiff viscous law, so a wheelset pushed slowly creeps
    /// to exactly this position. The lateral position is the first zero of the lateral residual
    /// on a scan of the table step, refined by bisection to 1e-12 m.
    pub fn static_equilibrium(&self, lateral_force: f64) -> Result<WheelsetState> {
        let ky2 = self.params.suspension.map_or(0.0, |k| 2.0 * k.ky);
        let lateral = |y: f64| -> Result<(f64, f64, f64)> {
            let (z, roll, f) = self.vertical_equilibrium(y)?;
            Ok((f.force[1] - ky2 * y + lateral_force, z, roll))
        };
        let state = |y: f64, z: f64, roll: f64| WheelsetState {
            pose: WheelsetPose {
                y,
                z,
                roll,
                yaw: 0.0,
            },
            rates: [0.0; 4],
        };
        let (r0, z0, roll0) = lateral(0.0)?;
        if lateral_force == 0.0 || r0 == 0.0 {
            return Ok(state(0.0, z0, roll0));
        }
        let dir = lateral_force.signum();
        let geometry = self.contact.geometry();
        let (reach, scan) = (geometry.y_max(), 0.5 * geometry.step());
        let (mut lo, mut hi) = (0.0, f64::NAN);
        let mut y = scan;
        while y <= reach * (1.0 - 1e-9) {
            if lateral(dir * y)?.0 * dir <= 0.0 {
                hi = y;
                break;
            }
            lo = y;
            y += scan;
        }
        if hi.is_nan() {
            return Err(WheelRailError::Contact {
                y: dir * reach,
                message: format!(
                    "no static equilibrium within the contact table under {:.1} kN",
                    lateral_force * 1e-3
                ),
            });
        }
        while hi - lo > 1e-12 {
            let mid = 0.5 * (lo + hi);
            if lateral(dir * mid)?.0 * dir > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let y = dir * 0.5 * (lo + hi);
        let (_, z, roll) = lateral(y)?;
        Ok(state(y, z, roll))
    }
}

impl Wheelset {
    /// Time derivative of the state array on displaced rails ([`RailMotion`], elastic track),
    /// and the contact forces behind it: [`derivative`](Self::derivative) with the normal
    /// approach and slip taken relative to the moving rails.
    fn derivative_on_rails(
        &self,
        x: &[f64; 8],
        inputs: &WheelsetInputs,
        rails: &RailMotion,
    ) -> Result<([f64; 8], WheelsetForces)> {
        let s = WheelsetState::from_array(x);
        let f = self.contact.evaluate_on_rails(
            &s.pose,
            &s.wheelset_rates(inputs.speed),
            rails,
            inputs.axle_torque,
        )?;
        let p = &self.params;
        let (mut f_y, mut m_z) = (inputs.lateral_force, inputs.yaw_moment);
        if let Some(k) = &p.suspension {
            let b2 = k.semi_spacing * k.semi_spacing;
            f_y += -2.0 * k.ky * (s.pose.y - inputs.body_lateral) - 2.0 * k.cy * s.rates[0];
            m_z += -2.0 * k.kx * b2 * (s.pose.yaw - inputs.body_yaw) - 2.0 * k.cx * b2 * s.rates[3];
        }
        let [ixx, iyy, izz] = p.inertia;
        let gyro = iyy * f.spin;
        let acc = [
            (f.force[1] + f_y) / p.mass,
            (f.force[2] - p.mass * GRAVITY - p.sprung_load) / p.mass,
            (f.moment[0] + gyro * s.rates[3]) / ixx,
            (f.moment[2] + m_z - gyro * s.rates[2]) / izz,
        ];
        Ok(([x[4], x[5], x[6], x[7], acc[0], acc[1], acc[2], acc[3]], f))
    }

    /// Contact forces at the current state on displaced rails.
    pub fn forces_on_rails(
        &self,
        inputs: &WheelsetInputs,
        rails: &RailMotion,
    ) -> Result<WheelsetForces> {
        self.contact.evaluate_on_rails(
            &self.state.pose,
            &self.state.wheelset_rates(inputs.speed),
            rails,
            inputs.axle_torque,
        )
    }

    /// One RK4 step of `h` [s] on moving rails: the rails under the wheels start at
    /// `rails.displacement` and move at `rails.velocity` through the step (w(τ) = w₀ + ẇ₀τ at
    /// each stage). Returns the wheel loads P [N] (left, right; downward on the rails) averaged
    /// with the RK4 weights, (P₁ + 2P₂ + 2P₃ + P₄)/6: the load that, held through the step,
    /// gives the rails exactly the vertical impulse the wheelset received from them. On error
    /// the state is unchanged.
    pub fn step_on_rails(
        &mut self,
        h: f64,
        inputs: &WheelsetInputs,
        rails: &RailMotion,
    ) -> Result<[f64; 2]> {
        let x = self.state.to_array();
        let add = |a: &[f64; 8], k: &[f64; 8], c: f64| {
            let mut out = *a;
            for (o, d) in out.iter_mut().zip(k) {
                *o += c * d;
            }
            out
        };
        let at = |tau: f64| RailMotion {
            displacement: [
                rails.displacement[0] + tau * rails.velocity[0],
                rails.displacement[1] + tau * rails.velocity[1],
            ],
            ..*rails
        };
        let (mid, end) = (at(0.5 * h), at(h));
        let (k1, f1) = self.derivative_on_rails(&x, inputs, rails)?;
        let (k2, f2) = self.derivative_on_rails(&add(&x, &k1, 0.5 * h), inputs, &mid)?;
        let (k3, f3) = self.derivative_on_rails(&add(&x, &k2, 0.5 * h), inputs, &mid)?;
        let (k4, f4) = self.derivative_on_rails(&add(&x, &k3, h), inputs, &end)?;
        let mut next = x;
        for i in 0..8 {
            next[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        let load = |i: usize| {
            (f1.wheels[i].vertical
                + 2.0 * f2.wheels[i].vertical
                + 2.0 * f3.wheels[i].vertical
                + f4.wheels[i].vertical)
                / 6.0
        };
        self.state = WheelsetState::from_array(&next);
        self.time += h;
        Ok([load(0), load(1)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::contact::{Material, Tread};
    use crate::wheel_rail::creep::KalkerTable;
    use crate::wheel_rail::{analytic, ContactConfig, ContactModel};

    fn c80() -> WheelsetParams {
        let dir = crate::config::default_resource_dir();
        WheelsetParams::c80(&WagonK6::load(&dir.join("vehicles_3d/C80_K6_loaded.toml")).unwrap())
    }

    /// A free C80 wheelset on the 1:20 cone / R300 rail pair.
    fn cone_wheelset() -> Wheelset {
        let dir = crate::config::default_resource_dir();
        let kalker =
            KalkerTable::load(&dir.join("contact/kalker_linear_coefficients.toml")).unwrap();
        let wheel = analytic::cone_wheel(0.05, -0.0695, 0.060).unwrap();
        let rail = analytic::circular_rail(0.300, 0.030).unwrap();
        let model =
            ContactModel::new(&wheel, &rail, ContactConfig::manchester_benchmark()).unwrap();
        let g = ContactGeometry::build(&model, 5e-3, 0.1e-3, 0.0, &Material::default(), &kalker)
            .unwrap();
        Wheelset::new(
            c80().free(),
            Arc::new(g),
            ContactParams::new(Tread::Conical, 0.46),
        )
    }

    /// The C80 wheelset's body load makes its axle load twice the wagon's static wheel load
    /// (100 t / 8 wheels): 245.17 kN.
    #[test]
    fn c80_wheelset_carries_the_static_axle_load() {
        let p = c80();
        assert!((p.axle_load() - 100e3 * GRAVITY / 4.0).abs() < 1e-6);
        assert!(p.suspension.is_some() && p.free().suspension.is_none());
        let s = WheelsetState {
            pose: WheelsetPose {
                y: 1.0,
                z: 2.0,
                roll: 3.0,
                yaw: 4.0,
            },
            rates: [5.0, 6.0, 7.0, 8.0],
        };
        assert_eq!(WheelsetState::from_array(&s.to_array()), s);
    }

    /// RK4 converges at fourth order: the lateral position after 0.5 s at 20 m/s (started 1 mm
    /// off centre in equilibrium) at steps h = 2e-4 and 1e-4 s against h = 6.25e-6 s; halving
    /// the step divides the error by 12.2 (accepted 10…22: the 280 Hz Hertz bounce is at
    /// ωh = 0.35 at 2e-4 s, not quite asymptotic, and the kinks of the linearly interpolated
    /// table cost a little order). The error at 1e-4 s is 2.5e-13 m. At 5e-5 s the error
    /// (≈ 1e-14 m) is at the floor set by rounding: changing how the patch size's cube root is
    /// computed (cbrt against √(δ/G), equal to the last bits) moved it by 40 %, so that step only
    /// has to stay below 2e-14 m, not to show the order.
    #[test]
    fn rk4_converges_at_fourth_order() {
        let base = cone_wheelset();
        let start = base.rest_state(1e-3).unwrap();
        let inputs = WheelsetInputs {
            speed: 20.0,
            ..Default::default()
        };
        let run = |h: f64| {
            let mut ws = base.clone();
            ws.set_state(start);
            for _ in 0..(0.5 / h).round() as usize {
                ws.step(h, &inputs).unwrap();
            }
            ws.state().pose.y
        };
        let reference = run(6.25e-6);
        let errors: Vec<f64> = [2e-4, 1e-4, 5e-5]
            .iter()
            .map(|&h| (run(h) - reference).abs())
            .collect();
        let ratio = errors[0] / errors[1];
        assert!((10.0..22.0).contains(&ratio), "{errors:?}");
        assert!(errors[2] < 2e-14, "{errors:?}");
    }

    /// The static equilibrium of the centred wheelset carries the axle load on two equal
    /// wheel loads, and a stepped run started there at rest does not move.
    #[test]
    fn static_equilibrium_is_at_rest() {
        let mut ws = cone_wheelset();
        let s = ws.static_equilibrium(0.0).unwrap();
        ws.set_state(s);
        let f = ws.forces(&WheelsetInputs::default()).unwrap();
        assert!((f.total_vertical() / ws.params().axle_load() - 1.0).abs() < 1e-9);
        let acc = ws.accelerations(&WheelsetInputs::default()).unwrap();
        assert!(acc.iter().all(|a| a.abs() < 1e-4), "{acc:?}");
        ws.step(1e-4, &WheelsetInputs::default()).unwrap();
        assert!((ws.state().pose.z - s.pose.z).abs() < 1e-12);
        assert_eq!(ws.time(), 1e-4);
    }
}
