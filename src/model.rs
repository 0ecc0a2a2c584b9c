//! The model as plain Rust: parameters, inputs, state and a `do_step` that lands exactly on the
//! end of a communication interval. The FMI glue (`crate::fmi`) drives it through the variable
//! table (`crate::variables`); Rust tests and benches drive it directly.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

use crate::brake::air::params::AirSettings;
use crate::brake::air::{self, AirBrake, Handle};
use crate::brake::HeldBrake;
use crate::config::TrainConfig;
use crate::coupler::ConnectionLaw;
use crate::profile::VerticalProfile;
use crate::solver::{self, CouplerPeaks, GradientSource, Scratch, StepInputs};
use crate::train::{Train, TrainState};
use crate::vehicle::focus::{self, FocusedTrain, VehicleDrive};

/// Largest gradient accepted from an input or a parameter (±50 ‰).
pub const MAX_GRADIENT: f64 = 0.050;
/// Largest brake cylinder pressure accepted [Pa] (well above any brake system's 450–600 kPa).
pub const MAX_BC_PRESSURE: f64 = 1.0e6;
/// Default internal step of the longitudinal train [s]: converged (halving it moves the peak
/// coupler forces of the line conditions by < 0.2 %, `default_step_is_converged` in
/// tests/longitudinal.rs), and a sixth of the default train's stability limit of 32 ms (see
/// [`Train::stable_step`]).
pub const DEFAULT_STEP_SIZE: f64 = 5.0e-3;
/// Longest internal step of the train while focused 3D vehicles run [s]: each internal step
/// hands the 3D models the train's accelerations, brake and coupler forces, held over it, and
/// the 3D results were converged with them handed over every millisecond
/// (`issue_4_the_3d_step_has_converged_on_the_level_braking_run`).
pub const FOCUS_COUPLING_STEP: f64 = 1.0e-3;
/// Speed below which a vehicle counts as at rest for `train.stopped` [m/s] (1 mm/s). A braked
/// vehicle at rest has exactly zero speed; one whose coupler pull just exceeds its holding
/// capacity may creep at a speed far below this (its draft gears relax through the switching
/// band), which is standstill for every practical purpose.
pub const STANDSTILL_SPEED: f64 = 1e-3;
/// Relative tolerance of time comparisons (communication points).
pub const TIME_TOLERANCE: f64 = 1e-9;
/// Most internal steps one `do_step` takes: at 1 ms, a communication step of up to 10⁶ s (11.6
/// days). A longer step is refused instead of running for hours — or, past 2⁶⁴
/// internal steps (where the step count saturates), forever.
pub const MAX_INTERNAL_STEPS: u64 = 1_000_000_000;

/// Where the brake cylinder pressures come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BrakeSource {
    /// `vehicle[i].bc_pressure`, one input per vehicle (FMI value 1).
    PerVehicle = 1,
    /// `brake.station[k].bc_pressure`, interpolated along the train (FMI value 2).
    Stations = 2,
    /// The built-in air brake (`crate::brake::air`) driven by the locomotives' brake handles
    /// `loco[k].brake_handle` and the EOT vent command (FMI value 3).
    Air = 3,
}

/// Codes of a locomotive's brake-handle input `loco[k].brake_handle` (brake.source = 3).
pub mod handle {
    /// A remote locomotive follows the lead's handle by radio (after `air.radio_delay`); not
    /// a position of the lead's handle.
    pub const FOLLOW: i32 = 0;
    /// Release: recharge the brake pipe to the regulated pressure.
    pub const RELEASE: i32 = 1;
    /// Running: hold the brake pipe at the regulated pressure.
    pub const RUNNING: i32 = 2;
    /// Service: reduce the brake pipe by `loco[k].service_reduction` and hold it there.
    pub const SERVICE: i32 = 3;
    /// Emergency: vent the brake pipe at the locomotive.
    pub const EMERGENCY: i32 = 4;
}

/// Longest interval over which the train holds the air brake's BC pressures [s]: within a
/// communication step the air brake advances in intervals of whole internal steps no longer
/// than this, and each vehicle's brake acts at its BC pressure's mean over the interval (the
/// mean of its ends, second order). 10 ms is about one stable step of the brake pipe at 3 m
/// cells, and the fastest BC rise (the first stage, ~175 kPa/s) moves 1.75 kPa in it.
pub const AIR_COUPLING_INTERVAL: f64 = 0.01;

/// What a model instance simulates: the train (the longitudinal train, its focused 3D vehicles
/// and, with `brake.source = 3`, its air brake), or the train's air brake alone, whose BC
/// pressures another model (the train FMU with `brake.source = 1`) takes as inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelKind {
    Train,
    BrakeSystem,
}

/// The file in an FMU's resources that says which model it is (absent: the train):
/// `model = "HeavyHaulBrake"` for the brake system alone. Written by fmu-build.
pub const FMU_KIND_FILE: &str = "fmu.toml";

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FmuKindFile {
    model: String,
}

impl ModelKind {
    /// The kind of the FMU whose resources are `dir` ([`FMU_KIND_FILE`]).
    pub fn of_resources(dir: &std::path::Path) -> Result<ModelKind, String> {
        let path = dir.join(FMU_KIND_FILE);
        if !path.exists() {
            return Ok(ModelKind::Train);
        }
        let file: FmuKindFile = crate::config::load_toml(&path).map_err(|e| e.message)?;
        [ModelKind::Train, ModelKind::BrakeSystem]
            .into_iter()
            .find(|k| k.fmu_name() == file.model)
            .ok_or_else(|| {
                format!(
                    "in '{}': field 'model' is '{}'; this library is 'HeavyHaulTrain' or 'HeavyHaulBrake'",
                    path.display(),
                    file.model
                )
            })
    }

    /// The FMU's modelName and modelIdentifier (the name of its shared library).
    pub fn fmu_name(self) -> &'static str {
        match self {
            ModelKind::Train => "HeavyHaulTrain",
            ModelKind::BrakeSystem => "HeavyHaulBrake",
        }
    }
}

/// Where the gradient under each vehicle comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ProfileSource {
    /// `vehicle[i].gradient`, one input per vehicle (FMI value 1).
    Inputs = 1,
    /// The built-in vertical profile (MODEL.md §5) (FMI value 2).
    BuiltIn = 2,
}

/// Run-time parameters (FMU parameters), SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    pub brake_source: BrakeSource,
    /// The built-in air brake's settings (None if the formation's resources have no air brake).
    pub air: Option<AirSettings>,
    /// Vehicle index (0-based) of each brake measuring station.
    pub station_vehicle: Vec<usize>,
    pub profile_source: ProfileSource,
    /// The built-in profile (used with `ProfileSource::BuiltIn`).
    pub profile: VerticalProfile,
    /// Initial speed of the whole train [m/s].
    pub v0: f64,
    /// Free slack f_c of every connection [m].
    pub slack: f64,
    /// Switching speed v_f of the draft gears [m/s].
    pub switching_speed: f64,
    /// Chassis stiffness K_s past full gear stroke [N/m].
    pub chassis_stiffness: f64,
    /// Multiplier on the shoe friction coefficient φ_k [-] (1 = the formula of MODEL.md §2).
    pub shoe_friction_scale: f64,
    /// Internal integration step [s].
    pub step_size: f64,
    /// Wheel–rail friction coefficient μ of the focused vehicles [-].
    pub wheel_rail_friction: f64,
    /// Whether the focused vehicles' 3D models run (off: the train is purely longitudinal and
    /// the 3D outputs keep their static values).
    pub focus_enabled: bool,
    /// Whether the track irregularities of the `[focus]` table enter the 3D models' contacts.
    pub irregularity_enabled: bool,
    /// Multiplier on the track irregularities' amplitudes [-] (1: the irregularity file's
    /// realisation as generated; 0: a perfect track).
    pub irregularity_scale: f64,
    /// Whether the focused vehicles run on the elastic track of the `[focus]` table (else on
    /// the rigid track).
    pub track_elastic: bool,
}

impl Parameters {
    /// The connection constants in the form the coupler law uses.
    pub fn connection_law(&self) -> ConnectionLaw {
        ConnectionLaw::new(self.slack, self.switching_speed, self.chassis_stiffness)
    }

    /// The defaults of a formation: its resource values, level track, 80 km/h unless the
    /// formation says otherwise.
    pub fn defaults(config: &TrainConfig) -> Parameters {
        let c = &config.connection_constants;
        Parameters {
            brake_source: BrakeSource::PerVehicle,
            air: config.air_brake.as_ref().map(AirSettings::of),
            station_vehicle: config.stations.clone(),
            profile_source: ProfileSource::Inputs,
            profile: VerticalProfile {
                grade_before: 0.0,
                grade_after: 0.0,
                change_point: -0.5 * config.train_length(),
                radius: 10_000.0,
            },
            v0: config.formation.defaults.v0.unwrap_or(80.0 / 3.6),
            slack: c.slack,
            switching_speed: c.switching_speed,
            chassis_stiffness: c.chassis_stiffness,
            shoe_friction_scale: 1.0,
            step_size: DEFAULT_STEP_SIZE,
            wheel_rail_friction: config.focus.as_ref().map_or(0.3, |f| f.friction),
            // Off by default in this release: the 3D models run at about real time, which the
            // longitudinal studies (and their tests) do not need; `focus.enabled` switches them on.
            focus_enabled: false,
            // On by default, at the file's amplitude: the wheel-rail outputs (Q/P, ΔP/P̄, H)
            // mean something only over a real track, and the default focus runs the class-6
            // track at full amplitude within Q/P 0.27, ΔP/P̄ 0.30 (issue 18,
            // tests/focused_elastic.rs); `irregularity.enabled` = false gives the perfect track.
            irregularity_enabled: true,
            irregularity_scale: 1.0,
            // On wherever the formation lays an elastic track: the focused vehicles then run
            // on it (the default formation at about real time); `track.elastic` = false puts
            // them back on the rigid track.
            track_elastic: config.focus.as_ref().is_some_and(|f| f.has_elastic_track()),
        }
    }
}

/// Input values (FMU inputs), SI units. Never set inputs keep these start values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Brake cylinder pressure of each vehicle [Pa].
    pub bc_pressure: Vec<f64>,
    /// Gradient under each vehicle [-], rise/run, positive uphill.
    pub gradient: Vec<f64>,
    /// Pressure measured at each station [Pa].
    pub station_pressure: Vec<f64>,
    /// Force of each locomotive [N]: traction (+) or dynamic brake (−).
    pub loco_force: Vec<f64>,
    /// Brake handle of each locomotive (a [`handle`] code; brake.source = 3).
    pub brake_handle: Vec<i32>,
    /// Service reduction of each locomotive's handle [Pa] (acts while its handle is
    /// [`handle::SERVICE`]).
    pub service_reduction: Vec<f64>,
    /// The EOT vent command (brake.source = 3).
    pub eot_vent: bool,
}

impl Inputs {
    pub fn zeros(config: &TrainConfig) -> Inputs {
        Inputs {
            bc_pressure: vec![0.0; config.vehicle_count()],
            gradient: vec![0.0; config.vehicle_count()],
            station_pressure: vec![0.0; config.stations.len()],
            loco_force: vec![0.0; config.locomotives.len()],
            // The lead's handle starts at emergency and the remotes follow it by radio: with
            // brake.source = 3 and nothing else set, the run is the reference emergency
            // application (BRAKE.md §3).
            brake_handle: (0..config.locomotives.len())
                .map(|k| {
                    if k == 0 {
                        handle::EMERGENCY
                    } else {
                        handle::FOLLOW
                    }
                })
                .collect(),
            service_reduction: vec![
                config
                    .air_brake
                    .map_or(50e3, |p| p.locomotive.min_service_reduction);
                config.locomotives.len()
            ],
            eot_vent: false,
        }
    }
}

/// What the last step produced for each vehicle, kept for the outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleOutputs {
    /// Acceleration over the last internal step [m/s²].
    pub acceleration: Vec<f64>,
    /// Brake force realised in the last internal step [N].
    pub brake_force: Vec<f64>,
}

/// The focused vehicles' state and outputs (empty without focused vehicles).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FocusData {
    /// Coordinates and rates of every body of every group, flattened
    /// ([`FocusedTrain::read_flat`]).
    pub state: Vec<f64>,
    /// Wheel outputs of every focused vehicle ([`focus::WHEELSET_OUTPUTS`] per wheelset).
    pub wheel: Vec<f64>,
    /// Swing angles and forces of every train coupler ([`focus::COUPLER_OUTPUTS`] each).
    pub coupler: Vec<f64>,
    /// Largest derailment coefficient Q/P so far [-].
    pub max_qp: f64,
    /// Largest wheel load reduction rate ΔP/P̄ so far [-].
    pub max_dpp: f64,
    /// Where `max_qp` and `max_dpp` occurred: [vehicle, wheelset], 1-based (0 before any).
    pub max_qp_at: [u64; 2],
    pub max_dpp_at: [u64; 2],
    /// Lateral and vertical accelerations of the focused vehicles' car bodies
    /// ([`focus::BODY_OUTPUTS`] per car body) [m/s²].
    pub body: Vec<f64>,
}

/// The built-in air brake's state and outputs (empty without an air brake).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct AirData {
    /// The air brake's dynamic state, flattened ([`AirBrake::write_flat`]).
    pub state: Vec<f64>,
    /// The handle code and service reduction [Pa] of each locomotive last acted on: a handle
    /// input acts when it changes.
    pub applied_handle: Vec<i32>,
    pub applied_reduction: Vec<f64>,
    /// BP, AR and BC pressure of each vehicle, gauge [Pa].
    pub bp: Vec<f64>,
    pub ar: Vec<f64>,
    pub bc: Vec<f64>,
    /// Time each vehicle's brake application arrived [s] (−1 before it has).
    pub arrival: Vec<f64>,
    /// The brake system alone ([`ModelKind::BrakeSystem`]): each vehicle's BC pressure as the
    /// train's brake acts at it over the last communication step [Pa] — the mean of each
    /// coupling interval's ends, averaged over the step's intervals (empty for the train, which
    /// uses the interval means inside its step).
    pub bc_step_mean: Vec<f64>,
}

/// Everything that changes while the model runs: the FMU state that get/set/serialize copy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelData {
    pub time: f64,
    pub parameters: Parameters,
    pub inputs: Inputs,
    pub train: TrainState,
    pub peaks: CouplerPeaks,
    /// Force of each coupler at the current state [N], tension positive.
    pub coupler_force: Vec<f64>,
    pub vehicle: VehicleOutputs,
    pub focus: FocusData,
    pub air: AirData,
}

/// Why a step was refused or failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step size is not a positive finite number. The state is unchanged.
    BadStepSize(f64),
    /// The step does not start at the model's current time. The state is unchanged.
    TimeMismatch { expected: f64, got: f64 },
    /// The step needs more than [`MAX_INTERNAL_STEPS`] internal steps (`max` is the longest
    /// step allowed with the current internal step size [s]). The state is unchanged.
    TooLong { h: f64, max: f64 },
    /// A quantity became non-finite during the step; the state is back to the step's start.
    NonFinite { quantity: String, time: f64 },
    /// A focused vehicle reached a physical limit (a wheel left its contact table: flange
    /// climb or derailment); the state is back to the step's start.
    PhysicalLimit { message: String, time: f64 },
    /// An input or parameter the step needs cannot be used (set through the Rust API past the
    /// variable table's checks). The state is unchanged.
    BadInput(String),
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::BadStepSize(h) => write!(
                f,
                "communicationStepSize = {h} rejected: the step size must be a positive finite number"
            ),
            StepError::TimeMismatch { expected, got } => write!(
                f,
                "currentCommunicationPoint = {got} rejected: the FMU is at time {expected}"
            ),
            StepError::TooLong { h, max } => write!(
                f,
                "communicationStepSize = {h} rejected: one step covers at most {max} s ({MAX_INTERNAL_STEPS} internal steps of solver.step_size); split it into shorter steps"
            ),
            StepError::NonFinite { quantity, time } => write!(
                f,
                "the step from t = {time} s produced a non-finite {quantity}; the state is back at t = {time} s"
            ),
            StepError::PhysicalLimit { message, time } => write!(
                f,
                "the step from t = {time} s reached a physical limit: {message}; the state is back at t = {time} s"
            ),
            StepError::BadInput(message) => write!(f, "{message}"),
        }
    }
}

/// Held values of the inputs for one communication step (recomputed at each step's start).
#[derive(Debug, Clone, PartialEq)]
struct Held {
    brakes: Vec<HeldBrake>,
    gravity: Vec<f64>,
    traction: Vec<f64>,
    dynamic_brake: Vec<f64>,
}

/// One instance of the longitudinal train model.
#[derive(Debug, Clone)]
pub struct Model {
    kind: ModelKind,
    config: Arc<TrainConfig>,
    train: Arc<Train>,
    data: ModelData,
    start: ModelData,
    held: Held,
    /// The held values being prepared for the next step (compared with `held`, then swapped).
    held_next: Held,
    /// Copy of the state and coupler forces at the start of a step, to go back to if the step
    /// fails.
    backup: (TrainState, CouplerPeaks, Vec<f64>),
    /// Internal step size for which the current state is a fixed point of the step map with
    /// `held` (the last internal step changed nothing): a train at rest, held by its brakes.
    /// Not part of the FMU state: it only lets `do_step` skip work whose result is known.
    rest_step: Option<f64>,
    scratch: Scratch,
    /// The focused vehicles' 3D models (their state lives in `data.focus`, copied in and out
    /// around each step).
    focus: Option<FocusedTrain>,
    /// What the train gives each vehicle's 3D frame in an internal step.
    drive: Vec<VehicleDrive>,
    /// Coupler forces of the current internal step [N].
    coupler_now: Vec<f64>,
    /// The built-in air brake (its state lives in `data.air`, read in when `air_synced` is
    /// false and written out after every step).
    air: Option<AirBrake>,
    /// `air` holds the state of `data.air.state`.
    air_synced: bool,
    /// Why the air brake could not be built from the current settings (Rust API only: the
    /// variable table's ranges always give a valid one).
    air_error: Option<String>,
    /// BC pressures at the start of an air-brake coupling interval [Pa].
    air_bc_start: Vec<f64>,
}

impl Model {
    pub fn new(config: Arc<TrainConfig>) -> Model {
        let train = Arc::new(Train::new(&config));
        let n = config.vehicle_count();
        let parameters = Parameters::defaults(&config);
        let data = ModelData {
            time: 0.0,
            train: TrainState::uniform(n, parameters.v0),
            parameters,
            inputs: Inputs::zeros(&config),
            peaks: CouplerPeaks::new(config.coupler_count()),
            coupler_force: vec![0.0; config.coupler_count()],
            vehicle: VehicleOutputs {
                acceleration: vec![0.0; n],
                brake_force: vec![0.0; n],
            },
            focus: FocusData::default(),
            air: AirData::default(),
        };
        let air = parameters_air(&config, &data.parameters).map(|r| {
            r.expect("the air brake's parameters were validated when the resources were loaded")
        });
        let focus: Option<FocusedTrain> = config.focus.as_deref().cloned();
        let mut data = data;
        if let Some(a) = &air {
            let n_loco = config.locomotives.len();
            data.air = AirData {
                state: Vec::new(),
                applied_handle: initial_applied_handles(n_loco),
                applied_reduction: vec![0.0; n_loco],
                bp: vec![0.0; n],
                ar: vec![0.0; n],
                bc: vec![0.0; n],
                arrival: vec![-1.0; n],
                bc_step_mean: Vec::new(),
            };
            write_air(a, &mut data.air);
        }
        if let Some(f) = &focus {
            data.focus = FocusData {
                state: f.initial_flat(data.parameters.track_elastic),
                wheel: vec![0.0; f.wheel_output_len()],
                coupler: vec![0.0; focus::COUPLER_OUTPUTS * config.coupler_count()],
                max_qp: 0.0,
                max_dpp: 0.0,
                max_qp_at: [0; 2],
                max_dpp_at: [0; 2],
                body: vec![0.0; f.body_output_len()],
            };
        }
        let held = Held {
            brakes: vec![HeldBrake::default(); n],
            gravity: vec![0.0; n],
            traction: vec![0.0; n],
            dynamic_brake: vec![0.0; n],
        };
        Model {
            kind: ModelKind::Train,
            held_next: held.clone(),
            held,
            backup: (
                data.train.clone(),
                data.peaks.clone(),
                data.coupler_force.clone(),
            ),
            rest_step: None,
            scratch: Scratch::new(n),
            focus,
            drive: vec![VehicleDrive::default(); n],
            coupler_now: vec![0.0; config.coupler_count()],
            air,
            air_synced: true,
            air_error: None,
            air_bc_start: vec![0.0; n],
            start: data.clone(),
            data,
            train,
            config,
        }
    }

    /// The train's air brake alone (brake pipe, valves, radio, EOT), for the brake-system FMU:
    /// its inputs are the handles and the EOT vent, its outputs the pressures; the train's
    /// dynamics are not run. Refused if the formation's resources have no air brake.
    pub fn brake_system(config: Arc<TrainConfig>) -> Result<Model, String> {
        if config.air_brake.is_none() {
            return Err(format!(
                "formation '{}' has no air brake (resources brake/air_brake.toml), so it has no brake system to simulate",
                config.formation.name
            ));
        }
        let mut m = Model::new(config);
        m.kind = ModelKind::BrakeSystem;
        m.data.parameters.brake_source = BrakeSource::Air;
        m.data.air.bc_step_mean = m.data.air.bc.clone();
        m.start.clone_from(&m.data);
        Ok(m)
    }

    /// The model of `kind` for `formation` from the resource directory `dir` (an FMU's
    /// resources or the source tree's), with its configuration. The brake system loads the
    /// formation without the focused vehicles' 3D models (their contact tables take seconds and
    /// it never runs them). One place for fmi2Instantiate, the build tool and the tests.
    pub fn load(
        kind: ModelKind,
        dir: &std::path::Path,
        formation: &std::path::Path,
    ) -> Result<(Arc<TrainConfig>, Model), String> {
        let loaded = match kind {
            ModelKind::Train => TrainConfig::load(dir, formation),
            ModelKind::BrakeSystem => TrainConfig::load_without_focus(dir, formation),
        };
        let config = Arc::new(loaded.map_err(|e| {
            format!(
                "cannot load the train from the resources '{}': {e}",
                dir.display()
            )
        })?);
        let model = match kind {
            ModelKind::Train => Model::new(config.clone()),
            ModelKind::BrakeSystem => Model::brake_system(config.clone())?,
        };
        Ok((config, model))
    }

    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    pub fn config(&self) -> &TrainConfig {
        &self.config
    }

    pub fn train(&self) -> &Train {
        &self.train
    }

    pub fn data(&self) -> &ModelData {
        &self.data
    }

    pub fn time(&self) -> f64 {
        self.data.time
    }

    pub fn parameters(&self) -> &Parameters {
        &self.data.parameters
    }

    /// Parameters for changes before `initialize` (validated by the variable table's setters).
    pub fn parameters_mut(&mut self) -> &mut Parameters {
        &mut self.data.parameters
    }

    /// Switches the focused vehicles between the elastic and the rigid track (a parameter of
    /// the set-up: the 3D state goes back to the static equilibrium on the chosen track).
    pub fn set_track_elastic(&mut self, on: bool) {
        self.data.parameters.track_elastic = on;
        if let Some(f) = self.focus.as_mut() {
            f.set_elastic_on(on);
            self.data.focus.state = f.initial_flat(on);
        }
        self.refresh_focus_outputs();
    }

    pub fn inputs(&self) -> &Inputs {
        &self.data.inputs
    }

    /// The inputs' start values (what `reset` goes back to).
    pub fn start_inputs(&self) -> &Inputs {
        &self.start.inputs
    }

    pub fn inputs_mut(&mut self) -> &mut Inputs {
        &mut self.data.inputs
    }

    /// Back to the start values of every parameter and input, at time 0.
    pub fn reset(&mut self) {
        self.data.clone_from(&self.start);
        self.scratch.forget_coupler_split();
        self.rest_step = None;
        self.air_synced = false;
    }

    /// Sets up the initial state from the parameters: every vehicle at `v0`, couplers centred in
    /// their slack, running maxima cleared, time `start_time`.
    pub fn initialize(&mut self, start_time: f64) {
        let n = self.config.vehicle_count();
        self.scratch.forget_coupler_split();
        self.rest_step = None;
        self.data.time = start_time;
        self.data.train = TrainState::uniform(n, self.data.parameters.v0);
        self.data.peaks = CouplerPeaks::new(self.config.coupler_count());
        self.data
            .vehicle
            .acceleration
            .iter_mut()
            .for_each(|a| *a = 0.0);
        self.data
            .vehicle
            .brake_force
            .iter_mut()
            .for_each(|a| *a = 0.0);
        let elastic = self.data.parameters.track_elastic;
        if let Some(f) = self.focus.as_mut() {
            f.set_elastic_on(elastic);
            let d = &mut self.data.focus;
            d.state = f.initial_flat(elastic);
            d.wheel.iter_mut().for_each(|x| *x = 0.0);
            d.coupler.iter_mut().for_each(|x| *x = 0.0);
            d.max_qp = 0.0;
            d.max_dpp = 0.0;
            d.max_qp_at = [0; 2];
            d.max_dpp_at = [0; 2];
            d.body.iter_mut().for_each(|x| *x = 0.0);
        }
        self.refresh_coupler_forces();
        self.refresh_focus_outputs();
        self.initialize_air(start_time);
    }

    /// A charged, released air brake built from the current settings, its clock at
    /// `start_time`, every handle input to act at the first step.
    fn initialize_air(&mut self, start_time: f64) {
        self.air_error = None;
        match parameters_air(&self.config, &self.data.parameters) {
            None => {}
            Some(Err(e)) => self.air_error = Some(e),
            Some(Ok(mut a)) => {
                a.start_at(start_time);
                let n_loco = self.config.locomotives.len();
                self.data.air.applied_handle = initial_applied_handles(n_loco);
                self.data.air.applied_reduction = vec![0.0; n_loco];
                write_air(&a, &mut self.data.air);
                if self.kind == ModelKind::BrakeSystem {
                    self.data.air.bc_step_mean.clone_from(&self.data.air.bc);
                }
                self.air = Some(a);
                self.air_synced = true;
            }
        }
    }

    /// The built-in air brake as of the last step (None if the resources have none).
    pub fn air_brake(&self) -> Option<&AirBrake> {
        self.air.as_ref().filter(|_| self.air_synced)
    }

    /// Replaces the train's dynamic state (displacements from the initial positions and speeds),
    /// for initial conditions other than a uniform speed. Refused, with nothing changed, unless
    /// there is one finite value per vehicle in each list.
    pub fn set_train_state(&mut self, state: TrainState) -> Result<(), String> {
        let n = self.config.vehicle_count();
        for (what, values) in [
            ("displacement", &state.displacement),
            ("velocity", &state.velocity),
        ] {
            if values.len() != n {
                return Err(format!(
                    "{what} has {} values; the train has {n} vehicles",
                    values.len()
                ));
            }
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                return Err(format!("{what} of vehicle {} is {}", i + 1, values[i]));
            }
        }
        self.data.train = state;
        self.scratch.forget_coupler_split();
        self.rest_step = None;
        self.refresh_coupler_forces();
        Ok(())
    }

    /// Whether `data`'s air brake state is one an air brake with `data`'s settings can hold
    /// (for a decoded FMU state); the air brake's inputs are checked by the variable table.
    pub fn check_air_state(&self, data: &ModelData) -> Result<(), String> {
        // The inputs of the sources not chosen are at their start values: the variable table
        // refuses to set them (and to change the source away from set ones).
        let (i, start) = (&data.inputs, &self.start.inputs);
        if data.parameters.brake_source == BrakeSource::Air {
            if i.bc_pressure != start.bc_pressure || i.station_pressure != start.station_pressure {
                return Err(
                    "brake.source = 3 (the air brake), but brake cylinder pressure inputs hold values it would ignore"
                        .into(),
                );
            }
        } else if i.brake_handle != start.brake_handle
            || i.service_reduction != start.service_reduction
            || i.eot_vent != start.eot_vent
        {
            return Err(format!(
                "brake.source = {}, but the air brake's handle inputs hold values it would ignore",
                data.parameters.brake_source as i32
            ));
        }
        let Some(built) = parameters_air(&self.config, &data.parameters) else {
            return Ok(());
        };
        let mut a = built?;
        a.read_flat(&data.air.state)
    }

    /// A copy of the state (for fmi2GetFMUstate).
    pub fn snapshot(&self) -> ModelData {
        self.data.clone()
    }

    /// Restores a copy made by [`Model::snapshot`] of this formation.
    pub fn restore(&mut self, data: &ModelData) {
        self.data.clone_from(data);
        self.scratch.forget_coupler_split();
        self.rest_step = None;
        self.air_synced = false;
    }

    /// The longest internal step the next `do_step` takes [s]: the `step_size` parameter, no
    /// longer than half the stability limit of the train's stiffest connection on its lightest
    /// vehicle, nor, while focused 3D vehicles run, than [`FOCUS_COUPLING_STEP`]. (The air
    /// brake alone, `ModelKind::BrakeSystem`, steps by its own intervals: the parameter only.)
    pub fn internal_step_limit(&self) -> f64 {
        let p = &self.data.parameters;
        if self.kind == ModelKind::BrakeSystem {
            return p.step_size;
        }
        let mut limit = p.step_size.min(self.train.stable_step(p.chassis_stiffness));
        if self.focus.is_some() && p.focus_enabled {
            limit = limit.min(FOCUS_COUPLING_STEP);
        }
        limit
    }

    /// Advances from `t` (which must be the current time) to exactly `t + h`, in equal internal
    /// steps no longer than [`Model::internal_step_limit`].
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::BadStepSize(h));
        }
        let now = self.data.time;
        // NaN compares false: test it explicitly, or a NaN time would be taken.
        if t.is_nan() || (t - now).abs() > TIME_TOLERANCE * now.abs().max(1.0) {
            return Err(StepError::TimeMismatch {
                expected: now,
                got: t,
            });
        }
        let largest = self.internal_step_limit();
        let steps = internal_step_count(h, largest);
        if steps > MAX_INTERNAL_STEPS {
            return Err(StepError::TooLong {
                h,
                max: MAX_INTERNAL_STEPS as f64 * largest,
            });
        }
        let dt = h / steps as f64;
        if self.kind == ModelKind::BrakeSystem {
            return self.step_brake_system(t, h, steps, dt);
        }
        let air_on = self.data.parameters.brake_source == BrakeSource::Air;
        if air_on {
            self.prepare_air()?;
        }
        let inputs_unchanged = self.hold_inputs();
        let focus_on = self.focus.is_some() && self.data.parameters.focus_enabled;
        if inputs_unchanged && self.rest_step == Some(dt) && !focus_on && !air_on {
            // At rest under the same inputs: every internal step would repeat the last one.
            self.data.time = t + h;
            return Ok(());
        }
        self.backup.0.clone_from(&self.data.train);
        self.backup.1.clone_from(&self.data.peaks);
        if let Some(f) = self.focus.as_mut().filter(|_| focus_on) {
            f.read_flat(&self.data.focus.state);
            f.set_friction(self.data.parameters.wheel_rail_friction);
            f.set_irregularity_on(self.data.parameters.irregularity_enabled);
            f.set_irregularity_scale(self.data.parameters.irregularity_scale);
            f.set_elastic_on(self.data.parameters.track_elastic);
        }
        // With the air brake, the train holds its BC pressures over coupling intervals of
        // `chunk` internal steps, and the air brake advances one interval ahead of it.
        let chunk = if air_on {
            air_coupling_steps(dt)
        } else {
            u64::MAX
        };
        let mut k = 0;
        let mut last_changed = true;
        while k < steps {
            if air_on && k % chunk == 0 {
                let interval = chunk.min(steps - k) as f64 * dt;
                let air = self
                    .air
                    .as_mut()
                    .expect("prepare_air checked the air brake");
                advance_air(
                    air,
                    interval,
                    &self.config,
                    self.data.parameters.shoe_friction_scale,
                    &mut self.air_bc_start,
                    &mut self.held.brakes,
                );
            }
            let p = &self.data.parameters;
            let gradient = match p.profile_source {
                ProfileSource::Inputs => GradientSource::Held(&self.held.gravity),
                ProfileSource::BuiltIn => GradientSource::Profile(&p.profile),
            };
            let inputs = StepInputs {
                brakes: &self.held.brakes,
                traction: &self.held.traction,
                dynamic_brake: &self.held.dynamic_brake,
                gradient,
                law: p.connection_law(),
            };
            let last = k + 1 == steps;
            let changed = solver::step(
                &self.train,
                &inputs,
                &mut self.data.train,
                &mut self.data.peaks,
                &mut self.scratch,
                dt,
                // The 3D models need every internal step's accelerations and brake forces.
                last || focus_on,
            );
            if let Some(f) = self.focus.as_mut().filter(|_| focus_on) {
                if let Err(e) = advance_focus(
                    f,
                    &self.train,
                    &self.data,
                    &self.scratch,
                    &self.held.traction,
                    &mut self.drive,
                    &mut self.coupler_now,
                    dt,
                ) {
                    self.data.train.clone_from(&self.backup.0);
                    self.data.peaks.clone_from(&self.backup.1);
                    self.rest_step = None;
                    self.air_synced = !air_on;
                    return Err(StepError::PhysicalLimit {
                        message: e.to_string(),
                        time: now,
                    });
                }
                let peaks = f.write_wheel_outputs(&mut self.data.focus.wheel);
                let d = &mut self.data.focus;
                if peaks.qp > d.max_qp {
                    d.max_qp = peaks.qp;
                    d.max_qp_at = peaks.qp_at.map(|i| i as u64);
                }
                if peaks.dpp > d.max_dpp {
                    d.max_dpp = peaks.dpp;
                    d.max_dpp_at = peaks.dpp_at.map(|i| i as u64);
                }
                k += 1;
                last_changed = true;
                continue;
            }
            // A step that changed nothing will repeat itself exactly: go to the last step,
            // which also records the outputs (not with the air brake, whose pressures move
            // within the step).
            k = if changed || last || air_on {
                k + 1
            } else {
                steps - 1
            };
            last_changed = changed;
        }
        self.rest_step = if last_changed || air_on {
            None
        } else {
            Some(dt)
        };
        // The outputs must be finite too: a state can still be finite while a coupler force or
        // an acceleration computed from it overflows (an unstable run just before its speeds
        // do). Coupler forces are computed first and their peaks recorded only once all is
        // known to be finite.
        let fault = self
            .first_non_finite()
            .or_else(|| self.first_non_finite_air(air_on))
            .or_else(|| {
                // Into the spare buffer, which becomes the outputs once all is finite.
                solver::coupler_forces(
                    &self.train,
                    &self.data.parameters.connection_law(),
                    &self.data.train,
                    &mut self.scratch,
                    &mut self.backup.2,
                );
                self.first_non_finite_output(&self.backup.2)
            });
        if let Some(quantity) = fault {
            self.data.train.clone_from(&self.backup.0);
            self.data.peaks.clone_from(&self.backup.1);
            self.scratch.forget_coupler_split();
            self.rest_step = None;
            self.air_synced = !air_on;
            return Err(StepError::NonFinite {
                quantity,
                time: now,
            });
        }
        std::mem::swap(&mut self.data.coupler_force, &mut self.backup.2);
        self.data.time = t + h;
        if air_on {
            self.finish_air_step();
        }
        if let Some(f) = self.focus.as_ref().filter(|_| focus_on) {
            f.write_flat(&mut self.data.focus.state);
            f.write_coupler_outputs(&mut self.data.focus.coupler);
            f.write_body_outputs(&mut self.data.focus.body);
        }
        let out = &mut self.data.vehicle;
        out.acceleration.copy_from_slice(&self.scratch.acceleration);
        for (i, f) in out.brake_force.iter_mut().enumerate() {
            *f = self.scratch.retarding_force[i] * self.scratch.brake_share[i];
        }
        self.record_coupler_peaks();
        Ok(())
    }

    /// [`do_step`](Self::do_step) of the brake system alone: the air brake over the same
    /// coupling intervals as inside the train's step (so that the train FMU fed with
    /// `bc_step_mean` at 10 ms steps brakes exactly as with its own air brake).
    fn step_brake_system(&mut self, t: f64, h: f64, steps: u64, dt: f64) -> Result<(), StepError> {
        self.prepare_air()?;
        let chunk = air_coupling_steps(dt);
        let a = self
            .air
            .as_mut()
            .expect("prepare_air checked the air brake");
        let mean = &mut self.data.air.bc_step_mean;
        let mut k = 0;
        let mut weight = 0.0;
        while k < steps {
            let n = chunk.min(steps - k);
            let interval = n as f64 * dt;
            step_air_interval(a, interval, &mut self.air_bc_start);
            for (i, m) in mean.iter_mut().enumerate() {
                let p = (0.5 * (self.air_bc_start[i] + a.bc_pressure(i))).max(0.0);
                // A step of one interval gives that interval's mean exactly.
                *m = if weight == 0.0 {
                    p
                } else {
                    (*m * weight + p * interval) / (weight + interval)
                };
            }
            weight += interval;
            k += n;
        }
        if let Some(quantity) = self.first_non_finite_air(true) {
            self.air_synced = false;
            self.data.air.bc_step_mean.clone_from(&self.data.air.bc);
            return Err(StepError::NonFinite { quantity, time: t });
        }
        self.data.time = t + h;
        self.finish_air_step();
        Ok(())
    }

    /// After a successful step with the air brake: its state and outputs into `data.air`, and
    /// the handle inputs it has now acted on.
    fn finish_air_step(&mut self) {
        let a = self
            .air
            .as_ref()
            .expect("prepare_air checked the air brake");
        let d = &mut self.data.air;
        write_air(a, d);
        d.applied_handle
            .copy_from_slice(&self.data.inputs.brake_handle);
        d.applied_reduction
            .copy_from_slice(&self.data.inputs.service_reduction);
    }

    /// The external forces of the last internal step on each vehicle [N] (gravity, traction and
    /// the realised retarding forces; the coupler forces are internal).
    pub fn last_external_forces(&self) -> &[f64] {
        &self.scratch.external_force
    }

    /// Makes the air brake hold `data.air`'s state and act on the handle inputs that changed.
    /// Refused, with the state unchanged, if an input cannot be used.
    fn prepare_air(&mut self) -> Result<(), StepError> {
        if let Some(e) = &self.air_error {
            return Err(StepError::BadInput(e.clone()));
        }
        let (Some(base), Some(settings)) = (self.config.air_brake, self.data.parameters.air) else {
            return Err(StepError::BadInput(
                "brake.source = 3 (the built-in air brake), but this formation's resources have no air brake (brake/air_brake.toml)".into(),
            ));
        };
        let inputs = &self.data.inputs;
        for k in 0..inputs.brake_handle.len() {
            check_handle_input(
                &base,
                k,
                inputs.brake_handle[k],
                inputs.service_reduction[k],
            )
            .map_err(StepError::BadInput)?;
        }
        let Some(a) = self.air.as_mut() else {
            return Err(StepError::BadInput("the air brake was not built".into()));
        };
        if !self.air_synced {
            let want = settings.applied_to(&base);
            if *a.params() != want {
                *a = AirBrake::new(&want, &air::vehicles_of(&self.config))
                    .map_err(|e| StepError::BadInput(e.message))?;
            }
            a.read_flat(&self.data.air.state)
                .map_err(StepError::BadInput)?;
            self.air_synced = true;
        }
        let d = &self.data.air;
        for k in 0..inputs.brake_handle.len() {
            let (code, reduction) = (inputs.brake_handle[k], inputs.service_reduction[k]);
            let changed = code != d.applied_handle[k]
                || (code == handle::SERVICE && reduction != d.applied_reduction[k]);
            if !changed {
                continue;
            }
            if let Some(h) = handle_of(code, reduction) {
                if let Err(e) = a.set_handle(k, h) {
                    self.air_synced = false;
                    return Err(StepError::BadInput(e.message));
                }
            }
        }
        a.set_eot_vent(inputs.eot_vent);
        Ok(())
    }

    /// The first non-finite pressure of the air brake after a step with it.
    fn first_non_finite_air(&self, air_on: bool) -> Option<String> {
        let a = self.air.as_ref().filter(|_| air_on)?;
        let i = (0..a.vehicle_count())
            .find(|&i| !(a.bc_pressure(i).is_finite() && a.bp_pressure(i).is_finite()))?;
        Some(format!("air brake pressure at vehicle {}", i + 1))
    }

    fn first_non_finite(&self) -> Option<String> {
        let s = &self.data.train;
        if all_finite(&s.velocity) && all_finite(&s.displacement) {
            return None;
        }
        for i in 0..s.velocity.len() {
            if !s.velocity[i].is_finite() {
                return Some(format!("speed of vehicle {}", i + 1));
            }
            if !s.displacement[i].is_finite() {
                return Some(format!("position of vehicle {}", i + 1));
            }
        }
        None
    }

    /// The first non-finite output of the last internal step, after `compute_coupler_forces`.
    fn first_non_finite_output(&self, coupler_force: &[f64]) -> Option<String> {
        let s = &self.scratch;
        if all_finite(&s.acceleration)
            && all_finite(&s.retarding_force)
            && all_finite(&s.brake_share)
            && all_finite(coupler_force)
        {
            return None;
        }
        for i in 0..s.acceleration.len() {
            if !s.acceleration[i].is_finite() {
                return Some(format!("acceleration of vehicle {}", i + 1));
            }
            if !(s.retarding_force[i] * s.brake_share[i]).is_finite() {
                return Some(format!("brake force of vehicle {}", i + 1));
            }
        }
        let j = coupler_force.iter().position(|f| !f.is_finite())?;
        Some(format!("force of coupler {}", j + 1))
    }

    /// Evaluates the input-dependent forces that stay constant through a communication step,
    /// and says whether they equal those of the previous step.
    fn hold_inputs(&mut self) -> bool {
        let p = &self.data.parameters;
        let inputs = &self.data.inputs;
        let n = self.config.vehicle_count();
        let next = &mut self.held_next;
        let train = &self.train;
        for i in 0..n {
            let pressure = match p.brake_source {
                BrakeSource::PerVehicle => Some(inputs.bc_pressure[i]),
                BrakeSource::Stations => Some(station_pressure_at(&self.train, p, inputs, i)),
                // Set interval by interval within the step (`advance_air`).
                BrakeSource::Air => None,
            };
            next.brakes[i] = match pressure {
                Some(pressure) => {
                    HeldBrake::at_pressure(&train.brake[i], pressure, p.shoe_friction_scale)
                }
                None => self.held.brakes[i],
            };
            next.gravity[i] = solver::gradient_force(train.mass[i], inputs.gradient[i]);
        }
        for (k, &i) in self.config.locomotives.iter().enumerate() {
            let f = inputs.loco_force[k];
            next.traction[i] = f.max(0.0);
            next.dynamic_brake[i] = (-f).max(0.0);
        }
        let unchanged = self.held_next == self.held;
        std::mem::swap(&mut self.held, &mut self.held_next);
        unchanged
    }

    /// Brake pressure at vehicle `i` from the stations (see [`station_pressure_at`]).
    pub fn station_pressure_at(&self, i: usize) -> f64 {
        station_pressure_at(&self.train, &self.data.parameters, &self.data.inputs, i)
    }

    fn refresh_coupler_forces(&mut self) {
        self.compute_coupler_forces();
        self.record_coupler_peaks();
    }

    /// The focused vehicles' outputs at the current state (after a state change outside
    /// `do_step`).
    fn refresh_focus_outputs(&mut self) {
        if let Some(f) = self.focus.as_mut() {
            f.read_flat(&self.data.focus.state);
            f.set_elastic_on(self.data.parameters.track_elastic);
            f.refresh_elastic_rails(&self.data.train.displacement);
            for g in f.groups.iter_mut() {
                // The state is a valid static or stepped state: the evaluation cannot leave
                // the contact table; if it did, the outputs keep their last values.
                let _ = g.system.update_outputs();
            }
            f.write_wheel_outputs(&mut self.data.focus.wheel);
            f.write_coupler_outputs(&mut self.data.focus.coupler);
            f.write_body_outputs(&mut self.data.focus.body);
        }
    }

    /// The focused vehicles, if the formation has any.
    pub fn focus(&self) -> Option<&FocusedTrain> {
        self.focus.as_ref()
    }

    /// The coupler forces of the current state.
    fn compute_coupler_forces(&mut self) {
        let law = self.data.parameters.connection_law();
        solver::coupler_forces(
            &self.train,
            &law,
            &self.data.train,
            &mut self.scratch,
            &mut self.data.coupler_force,
        );
    }

    /// The current coupler forces into the running maxima.
    fn record_coupler_peaks(&mut self) {
        for (j, &f) in self.data.coupler_force.iter().enumerate() {
            self.data.peaks.record(j, f);
        }
    }

    /// Track position of vehicle i's centre [m].
    pub fn position(&self, i: usize) -> f64 {
        self.train.initial_position[i] + self.data.train.displacement[i]
    }

    /// Largest tension so far and its coupler (0-based); (0, 0) before any tension.
    pub fn max_tension(&self) -> (f64, usize) {
        arg_max(&self.data.peaks.tension)
    }

    /// Largest compression so far (positive) and its coupler (0-based).
    pub fn max_compression(&self) -> (f64, usize) {
        arg_max(&self.data.peaks.compression)
    }

    /// True when every vehicle is at rest: slower than [`STANDSTILL_SPEED`].
    pub fn stopped(&self) -> bool {
        self.data
            .train
            .velocity
            .iter()
            .all(|&v| v.abs() < STANDSTILL_SPEED)
    }
}

/// Advances the focused vehicles through one internal step `dt` of the train (see
/// `crate::vehicle::focus`): each focused vehicle's frame follows its speed, acceleration,
/// gradient and vertical curvature, its wheelsets carry its brake and traction forces, and the
/// live couplers carry their current longitudinal forces.
#[allow(clippy::too_many_arguments)]
fn advance_focus(
    focus: &mut FocusedTrain,
    train: &Train,
    data: &ModelData,
    scratch: &Scratch,
    traction: &[f64],
    drive: &mut [VehicleDrive],
    coupler_now: &mut [f64],
    dt: f64,
) -> Result<(), crate::wheel_rail::WheelRailError> {
    let p = &data.parameters;
    let law = p.connection_law();
    for g in &focus.groups {
        let first = g.vehicles[0];
        let last = *g.vehicles.last().unwrap();
        let couplers = first.saturating_sub(1)..(last + 1).min(coupler_now.len());
        for j in couplers {
            let s = &data.train;
            coupler_now[j] = train.curve(j).force(s.stroke(j), s.stroke_rate(j), &law);
        }
        for &i in &g.vehicles {
            let position = train.initial_position[i] + data.train.displacement[i];
            let (gradient, curvature) = match p.profile_source {
                ProfileSource::Inputs => (data.inputs.gradient[i], 0.0),
                ProfileSource::BuiltIn => {
                    (p.profile.gradient(position), p.profile.curvature(position))
                }
            };
            drive[i] = VehicleDrive {
                position,
                travelled: data.train.displacement[i],
                frame: crate::vehicle::multibody::FrameInputs {
                    speed: data.train.velocity[i],
                    acceleration: scratch.acceleration[i],
                    gradient,
                    curvature,
                },
                brake_force: scratch.retarding_force[i] * scratch.brake_share[i],
                traction: traction[i],
            };
        }
    }
    focus.advance(dt, drive, coupler_now)
}

/// The air brake of the formation built with the parameters' settings (None without one).
fn parameters_air(config: &TrainConfig, p: &Parameters) -> Option<Result<AirBrake, String>> {
    let base = config.air_brake.as_ref()?;
    let settings = p.air.unwrap_or_else(|| AirSettings::of(base));
    Some(
        AirBrake::new(&settings.applied_to(base), &air::vehicles_of(config))
            .map_err(|e| format!("the air brake cannot be built from its parameters: {e}")),
    )
}

/// The handles the air brake starts with, as input codes: the lead at running (the air brake
/// starts charged and released), the remotes following it.
fn initial_applied_handles(locomotives: usize) -> Vec<i32> {
    (0..locomotives)
        .map(|k| {
            if k == 0 {
                handle::RUNNING
            } else {
                handle::FOLLOW
            }
        })
        .collect()
}

/// The handle of a valid handle input (None: follow the lead).
fn handle_of(code: i32, reduction: f64) -> Option<Handle> {
    match code {
        handle::RELEASE => Some(Handle::Release),
        handle::RUNNING => Some(Handle::Running),
        handle::SERVICE => Some(Handle::Service {
            reduction_pa: reduction,
        }),
        handle::EMERGENCY => Some(Handle::Emergency),
        _ => None,
    }
}

/// Why locomotive `k`'s handle input (code, service reduction [Pa]) cannot be used, if it
/// cannot: codes 1–4 for every locomotive and 0 (follow the lead) for a remote; a reduction
/// within the brake valve's range.
pub fn check_handle_input(
    base: &air::AirBrakeParams,
    k: usize,
    code: i32,
    reduction: f64,
) -> Result<(), String> {
    let lowest = if k == 0 {
        handle::RELEASE
    } else {
        handle::FOLLOW
    };
    if !(lowest..=handle::EMERGENCY).contains(&code) {
        return Err(format!(
            "loco[{}].brake_handle = {code} is not a handle position: {} 1 release, 2 running, 3 service, 4 emergency",
            k + 1,
            if k == 0 { "the lead's are" } else { "0 follow the lead by radio," }
        ));
    }
    let l = &base.locomotive;
    if !(reduction.is_finite()
        && reduction >= l.min_service_reduction
        && reduction <= l.max_service_reduction)
    {
        return Err(format!(
            "loco[{}].service_reduction = {reduction} Pa is outside the brake valve's range [{}, {}] Pa",
            k + 1,
            l.min_service_reduction,
            l.max_service_reduction
        ));
    }
    Ok(())
}

/// The air brake's state and outputs into `d` (after a step or a rebuild).
fn write_air(a: &AirBrake, d: &mut AirData) {
    d.state.clear();
    a.write_flat(&mut d.state);
    for i in 0..a.vehicle_count() {
        d.bp[i] = a.bp_pressure(i);
        d.ar[i] = a.ar_pressure(i);
        d.bc[i] = a.bc_pressure(i);
        d.arrival[i] = a.application_time(i).unwrap_or(-1.0);
    }
}

/// Internal steps of length `dt` per air-brake coupling interval (whole steps, at least one).
fn air_coupling_steps(dt: f64) -> u64 {
    ((AIR_COUPLING_INTERVAL / dt) * (1.0 + 1e-9))
        .floor()
        .max(1.0) as u64
}

/// Advances the air brake over one coupling interval, its BC pressures at the interval's start
/// kept in `bc_start` (allocation-free: scratch).
fn step_air_interval(a: &mut AirBrake, interval: f64, bc_start: &mut [f64]) {
    for (i, p) in bc_start.iter_mut().enumerate() {
        *p = a.bc_pressure(i);
    }
    a.step(interval);
}

/// Advances the air brake over one coupling interval and sets each vehicle's held brake to
/// its BC pressure's mean over the interval (allocation-free: `bc_start` is scratch).
fn advance_air(
    a: &mut AirBrake,
    interval: f64,
    config: &TrainConfig,
    friction_scale: f64,
    bc_start: &mut [f64],
    brakes: &mut [HeldBrake],
) {
    step_air_interval(a, interval, bc_start);
    for (i, b) in brakes.iter_mut().enumerate() {
        let p = 0.5 * (bc_start[i] + a.bc_pressure(i));
        *b = HeldBrake::at_pressure(&config.vehicles[i].brake, p.max(0.0), friction_scale);
    }
}

/// Brake pressure at vehicle `i` from the stations: linear along the train (by the vehicles'
/// centre positions) between the stations on either side, the nearest station's value beyond
/// the first and the last.
pub fn station_pressure_at(train: &Train, p: &Parameters, inputs: &Inputs, i: usize) -> f64 {
    let stations = &p.station_vehicle;
    let pressures = &inputs.station_pressure;
    if stations.is_empty() {
        return 0.0;
    }
    let pos = &train.initial_position;
    let k = stations.partition_point(|&s| s <= i);
    if k == 0 {
        return pressures[0];
    }
    if k == stations.len() {
        return pressures[k - 1];
    }
    let (a, b) = (stations[k - 1], stations[k]);
    let t = (pos[i] - pos[a]) / (pos[b] - pos[a]);
    pressures[k - 1] + t * (pressures[k] - pressures[k - 1])
}

fn arg_max(values: &[f64]) -> (f64, usize) {
    let mut best = (f64::NEG_INFINITY, 0);
    for (j, &v) in values.iter().enumerate() {
        if v > best.0 {
            best = (v, j);
        }
    }
    if values.is_empty() {
        (0.0, 0)
    } else {
        best
    }
}

/// Number of equal internal steps that cover `h` with steps no longer than `max_step` (a step
/// within 1e-9 relative of the limit counts as fitting, so h = k·max_step gives k steps).
/// Whether every value is finite: x·0 is 0 for a finite x and NaN otherwise, so one sum over
/// the slice (which the compiler vectorises) stands for a test and branch per value.
fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(0.0, |acc, &x| acc + x * 0.0) == 0.0
}

pub fn internal_step_count(h: f64, max_step: f64) -> u64 {
    let ratio = h / max_step;
    let n = (ratio * (1.0 - 1e-9)).ceil();
    n.max(1.0) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn internal_steps_cover_the_interval() {
        assert_eq!(internal_step_count(0.01, 0.001), 10);
        assert_eq!(internal_step_count(0.0105, 0.001), 11);
        assert_eq!(internal_step_count(1e-6, 0.001), 1);
        assert_eq!(internal_step_count(0.003, 0.001), 3);
    }

    #[test]
    fn step_lands_exactly_on_t_plus_h() {
        let config = Arc::new(TrainConfig::load_default().unwrap());
        let mut m = Model::new(config);
        m.initialize(0.0);
        let mut t = 0.0;
        for h in [0.1, 0.0333, 1e-4, 0.7] {
            m.do_step(t, h).unwrap();
            assert_eq!(m.time(), t + h);
            t += h;
        }
        assert!(matches!(
            m.do_step(t + 0.5, 0.1),
            Err(StepError::TimeMismatch { .. })
        ));
        assert!(matches!(m.do_step(t, -0.1), Err(StepError::BadStepSize(_))));
        assert!(matches!(
            m.do_step(t, f64::NAN),
            Err(StepError::BadStepSize(_))
        ));
        assert_eq!(m.time(), t);
    }
}
