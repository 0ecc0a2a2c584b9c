//! One FMU instance: the model, its variable table, its logger and where it is in the FMI 2.0
//! co-simulation state machine. Everything here is safe Rust on slices; `super::api` turns the
//! C calls into these.
//!
//! The state machine is the standard's (FMI 2.0.x §4.2.4) without the states of asynchronous
//! stepping (this FMU steps synchronously, so stepInProgress and stepCanceled never occur).
//! Deviation, as FMI.md asks: a call refused with fmi2Error (an illegal call, a bad value, a bad
//! step) leaves the instance exactly as it was — same state, same values — so the importer may
//! go on; the standard's `error` state is not entered. A panic caught at the C boundary puts
//! the instance in the `fatal` state, from which only fmi2FreeInstance is possible.

use crate::config::FMU_FORMATION_FILE;
use crate::model::{Model, ModelKind, StepError};
use crate::model_description;
use crate::variables::{Causality, VarType, Variable, VariableTable};

use super::logging::{Category, Logger};
use super::state::{self, SavedState, STATE_TAG};
use super::types::*;
use super::uri;

/// Where an instance is in the state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Fatal,
}

impl Mode {
    fn bit(self) -> u32 {
        1 << (self as u32)
    }

    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "instantiated",
            Mode::InitializationMode => "initializationMode",
            Mode::StepComplete => "stepComplete",
            Mode::StepFailed => "stepFailed",
            Mode::Terminated => "terminated",
            Mode::Fatal => "fatal",
        }
    }

    const ALL: [Mode; 6] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepComplete,
        Mode::StepFailed,
        Mode::Terminated,
        Mode::Fatal,
    ];
}

/// Sets of modes in which a function may be called.
#[derive(Debug, Clone, Copy)]
pub struct Allowed(u32);

const fn modes(bits: u32) -> Allowed {
    Allowed(bits)
}
const INST: u32 = 1 << (Mode::Instantiated as u32);
const INIT: u32 = 1 << (Mode::InitializationMode as u32);
const DONE: u32 = 1 << (Mode::StepComplete as u32);
const FAILED: u32 = 1 << (Mode::StepFailed as u32);
const TERM: u32 = 1 << (Mode::Terminated as u32);

/// Every mode but fatal.
pub const ANY: Allowed = modes(INST | INIT | DONE | FAILED | TERM);
pub const SETUP: Allowed = modes(INST);
pub const EXIT_INIT: Allowed = modes(INIT);
pub const TERMINATE: Allowed = modes(DONE | FAILED);
pub const GET: Allowed = modes(INIT | DONE | FAILED | TERM);
pub const SET: Allowed = modes(INST | INIT | DONE);
pub const DO_STEP: Allowed = modes(DONE);
pub const STATUS: Allowed = modes(DONE | FAILED | TERM);

/// Why a call was refused; the message has been logged already.
pub struct Refused(pub Status);

pub type Outcome = Result<Status, Refused>;

impl From<Refused> for Status {
    fn from(r: Refused) -> Status {
        r.0
    }
}

pub struct Instance {
    logger: Logger,
    model: Model,
    table: VariableTable,
    mode: Mode,
    start_time: f64,
    /// Parameters or inputs were set in initialization mode since the outputs were computed.
    dirty: bool,
    /// The model asked to end the simulation (fmi2GetBooleanStatus(fmi2Terminated)).
    terminated: bool,
    last_step_status: Status,
}

impl Instance {
    /// fmi2Instantiate after the C arguments are decoded; logs and returns `None` on refusal.
    pub fn new(
        logger: Logger,
        fmu_type: fmi2Type,
        guid: &str,
        resource_location: &str,
    ) -> Option<Instance> {
        let fail = |m: String| {
            logger.log(Status::Error, &format!("fmi2Instantiate: {m}"));
            None
        };
        if fmu_type != fmi2CoSimulation {
            let what = if fmu_type == fmi2ModelExchange {
                "fmi2ModelExchange".to_string()
            } else {
                format!("the unknown type {fmu_type}")
            };
            return fail(format!(
                "fmuType is {what}; this FMU supports fmi2CoSimulation only"
            ));
        }
        let dir = match uri::resource_dir(resource_location) {
            Ok(d) => d,
            Err(e) => return fail(e),
        };
        let formation = dir.join(FMU_FORMATION_FILE);
        let kind = match ModelKind::of_resources(&dir) {
            Ok(k) => k,
            Err(e) => return fail(e),
        };
        let (config, model) = match Model::load(kind, &dir, &formation) {
            Ok(loaded) => loaded,
            Err(e) => return fail(e),
        };
        let table = VariableTable::for_model(&model);
        let expected = model_description::guid(&table, &config);
        if guid != expected {
            return fail(format!(
                "fmuGUID '{guid}' does not match the guid '{expected}' of the train in '{}': the modelDescription.xml and the resources are from different builds",
                dir.display()
            ));
        }
        let inst = Instance {
            logger,
            model,
            table,
            mode: Mode::Instantiated,
            start_time: 0.0,
            dirty: false,
            terminated: false,
            last_step_status: Status::Ok,
        };
        inst.event(|| {
            format!(
                "fmi2Instantiate: {} of {} with {} vehicles, {} variables, resources '{}'",
                inst.table.kind.fmu_name(),
                inst.model.config().formation.name,
                inst.model.config().vehicle_count(),
                inst.table.variables.len(),
                dir.display()
            )
        });
        Some(inst)
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    pub fn table(&self) -> &VariableTable {
        &self.table
    }

    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    /// Logs an error and returns the refusal.
    pub fn refuse(&self, message: &str) -> Refused {
        self.logger.log(Status::Error, message);
        Refused(Status::Error)
    }

    /// An OK-status message in logEvents, formatted only if it will be shown.
    pub fn event(&self, message: impl FnOnce() -> String) {
        if self.logger.wants(Status::Ok, Category::Events) {
            self.logger.log_in(Status::Ok, Category::Events, &message());
        }
    }

    /// An OK-status message in logCalls, formatted only if it will be shown.
    pub fn trace(&self, message: impl FnOnce() -> String) {
        if self.logger.wants(Status::Ok, Category::Calls) {
            self.logger.log_in(Status::Ok, Category::Calls, &message());
        }
    }

    /// Refuses a call that the state machine does not allow now.
    pub fn check(&self, function: &str, allowed: Allowed) -> Result<(), Refused> {
        if allowed.0 & self.mode.bit() != 0 {
            return Ok(());
        }
        if self.mode == Mode::Fatal {
            return Err(self.refuse(&format!(
                "{function}: the instance is in the fatal state after an internal fault; only fmi2FreeInstance is possible"
            )));
        }
        let states: Vec<&str> = Mode::ALL
            .iter()
            .filter(|m| allowed.0 & m.bit() != 0)
            .map(|m| m.name())
            .collect();
        Err(self.refuse(&format!(
            "{function}: illegal call sequence: not allowed in state {}, only in {}",
            self.mode.name(),
            states.join(", ")
        )))
    }

    /// After a caught panic: log it and stop the instance for good.
    pub fn enter_fatal(&mut self, function: &str, message: &str) {
        self.mode = Mode::Fatal;
        self.logger.log(
            Status::Fatal,
            &format!(
                "{function}: internal fault (panic): {message}; the instance can only be freed"
            ),
        );
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Outcome {
        self.check("fmi2SetDebugLogging", ANY)?;
        self.logger
            .set_debug_logging(on, categories)
            .map_err(|e| self.refuse(&format!("fmi2SetDebugLogging: {e}; logging unchanged")))?;
        Ok(Status::Ok)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Outcome {
        self.check("fmi2SetupExperiment", SETUP)?;
        if !start_time.is_finite() {
            return Err(self.refuse(&format!(
                "fmi2SetupExperiment: startTime = {start_time} rejected: it must be finite"
            )));
        }
        if let Some(stop) = stop_time {
            if stop.is_nan() || stop < start_time {
                return Err(self.refuse(&format!(
                    "fmi2SetupExperiment: stopTime = {stop} rejected: it must not be before startTime = {start_time}"
                )));
            }
        }
        self.start_time = start_time;
        if let Some(tol) = tolerance {
            self.event(|| format!("fmi2SetupExperiment: tolerance {tol} noted; the model integrates with a fixed internal step (parameter solver.step_size), so it has no effect"));
        }
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.check("fmi2EnterInitializationMode", SETUP)?;
        self.model.initialize(self.start_time);
        self.dirty = false;
        self.mode = Mode::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.check("fmi2ExitInitializationMode", EXIT_INIT)?;
        self.model.initialize(self.start_time);
        self.dirty = false;
        self.mode = Mode::StepComplete;
        self.event(|| {
            format!(
                "fmi2ExitInitializationMode: initial state at t = {} s, v0 = {} m/s",
                self.start_time,
                self.model.parameters().v0
            )
        });
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.check("fmi2Terminate", TERMINATE)?;
        self.mode = Mode::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> Outcome {
        self.check("fmi2Reset", ANY)?;
        self.model.reset();
        self.mode = Mode::Instantiated;
        self.start_time = 0.0;
        self.dirty = false;
        self.terminated = false;
        self.last_step_status = Status::Ok;
        self.event(|| "fmi2Reset: back to the start values, state instantiated".into());
        Ok(Status::Ok)
    }

    /// In initialization mode, outputs follow the parameters set so far.
    fn refresh(&mut self) {
        if self.mode == Mode::InitializationMode && self.dirty {
            self.model.initialize(self.start_time);
            self.dirty = false;
        }
    }

    fn lookup_all(&self, function: &str, vrs: &[u32], var_type: VarType) -> Result<(), Refused> {
        for &vr in vrs {
            self.table
                .lookup(vr, var_type)
                .map_err(|e| self.refuse(&format!("{function}: {e}")))?;
        }
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.check("fmi2GetReal", GET)?;
        self.lookup_all("fmi2GetReal", vrs, VarType::Real)?;
        self.refresh();
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.table.get_real(&self.model, vr).expect("looked up");
        }
        Ok(Status::Ok)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.check("fmi2GetInteger", GET)?;
        self.lookup_all("fmi2GetInteger", vrs, VarType::Integer)?;
        self.refresh();
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.table.get_integer(&self.model, vr).expect("looked up");
        }
        Ok(Status::Ok)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> Outcome {
        self.check("fmi2GetBoolean", GET)?;
        self.lookup_all("fmi2GetBoolean", vrs, VarType::Boolean)?;
        self.refresh();
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let b = self.table.get_boolean(&self.model, vr).expect("looked up");
            *o = if b { fmi2True } else { fmi2False };
        }
        Ok(Status::Ok)
    }

    /// This FMU has no String variables: any value reference is unknown.
    pub fn get_or_set_string(&mut self, function: &str, allowed: Allowed, vrs: &[u32]) -> Outcome {
        self.check(function, allowed)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(self.refuse(&format!(
                "{function}: value reference {vr} is not a String variable of this FMU (it has none)"
            ))),
        }
    }

    /// Whether the row may be set in the current mode.
    fn settable(&self, function: &str, var: &Variable) -> Result<(), Refused> {
        if var.causality == Causality::Output {
            return Err(self.refuse(&format!(
                "{function}: variable '{}' is an output and cannot be set; no value of this call was applied",
                var.name
            )));
        }
        if self.mode == Mode::StepComplete && var.causality != Causality::Input {
            return Err(self.refuse(&format!(
                "{function}: '{}' is a parameter with variability \"{}\": it can be set only before fmi2ExitInitializationMode; no value of this call was applied",
                var.name,
                var.variability.name()
            )));
        }
        Ok(())
    }

    /// Applies `set` to each (vr, value) in order; all or nothing.
    fn set_all<T: Copy + std::fmt::Debug>(
        &mut self,
        function: &str,
        var_type: VarType,
        vrs: &[u32],
        values: &[T],
        set: impl Fn(&VariableTable, &mut Model, u32, T) -> Result<(), crate::variables::VarError>,
    ) -> Outcome {
        self.check(function, SET)?;
        let saved = (self.model.parameters().clone(), self.model.inputs().clone());
        for (&vr, &value) in vrs.iter().zip(values) {
            let result = match self.table.lookup(vr, var_type) {
                Ok(var) => match self.settable(function, var) {
                    Ok(()) => set(&self.table, &mut self.model, vr, value).map_err(|e| {
                        self.refuse(&format!(
                            "{function}: {e}; no value of this call was applied"
                        ))
                    }),
                    Err(r) => Err(r),
                },
                Err(e) => Err(self.refuse(&format!(
                    "{function}: {e}; no value of this call was applied"
                ))),
            };
            if let Err(r) = result {
                *self.model.parameters_mut() = saved.0;
                *self.model.inputs_mut() = saved.1;
                return Err(r);
            }
        }
        if self.mode == Mode::InitializationMode && !vrs.is_empty() {
            self.dirty = true;
        }
        self.trace(|| format!("{function}: {} values set", vrs.len()));
        Ok(Status::Ok)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        self.set_all("fmi2SetReal", VarType::Real, vrs, values, |t, m, vr, v| {
            t.set_real(m, vr, v)
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        self.set_all(
            "fmi2SetInteger",
            VarType::Integer,
            vrs,
            values,
            |t, m, vr, v| t.set_integer(m, vr, v),
        )
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[fmi2Boolean]) -> Outcome {
        self.set_all(
            "fmi2SetBoolean",
            VarType::Boolean,
            vrs,
            values,
            |t, m, vr, v| t.set_boolean(m, vr, v != fmi2False),
        )
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.check("fmi2DoStep", DO_STEP)?;
        self.trace(|| {
            format!("fmi2DoStep(currentCommunicationPoint = {t}, communicationStepSize = {h})")
        });
        match self.model.do_step(t, h) {
            Ok(()) => {
                self.last_step_status = Status::Ok;
                Ok(Status::Ok)
            }
            Err(
                e @ (StepError::BadStepSize(_)
                | StepError::TimeMismatch { .. }
                | StepError::TooLong { .. }
                | StepError::BadInput(_)),
            ) => Err(self.refuse(&format!(
                "fmi2DoStep: {e}; the FMU stays at t = {} s",
                self.model.time()
            ))),
            Err(e @ (StepError::NonFinite { .. } | StepError::PhysicalLimit { .. })) => {
                self.terminated = true;
                self.mode = Mode::StepFailed;
                self.last_step_status = Status::Discard;
                self.logger.log(
                    Status::Discard,
                    &format!(
                        "fmi2DoStep: {e}; the simulation cannot go on (fmi2Terminated is true, fmi2LastSuccessfulTime = {} s); restore an earlier FMU state or reset",
                        self.model.time()
                    ),
                );
                Ok(Status::Discard)
            }
        }
    }

    pub fn get_status(&self, function: &str, kind: fmi2StatusKind) -> Result<Status, Refused> {
        self.check(function, STATUS)?;
        if kind == fmi2DoStepStatus && function == "fmi2GetStatus" {
            return Ok(self.last_step_status);
        }
        Err(self.not_available(function, kind))
    }

    pub fn get_real_status(&self, kind: fmi2StatusKind) -> Result<f64, Refused> {
        self.check("fmi2GetRealStatus", STATUS)?;
        if kind == fmi2LastSuccessfulTime {
            return Ok(self.model.time());
        }
        Err(self.not_available("fmi2GetRealStatus", kind))
    }

    pub fn get_boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, Refused> {
        self.check("fmi2GetBooleanStatus", STATUS)?;
        if kind == fmi2Terminated {
            return Ok(self.terminated);
        }
        Err(self.not_available("fmi2GetBooleanStatus", kind))
    }

    /// A status this function does not provide: fmi2Discard, as the standard asks.
    pub fn not_available(&self, function: &str, kind: fmi2StatusKind) -> Refused {
        let name = match kind {
            fmi2DoStepStatus => "fmi2DoStepStatus",
            fmi2PendingStatus => "fmi2PendingStatus",
            fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
            fmi2Terminated => "fmi2Terminated",
            _ => "an unknown status kind",
        };
        self.logger.log(
            Status::Discard,
            &format!("{function}: {name} ({kind}) is not available from this function (steps are synchronous: nothing is ever pending)"),
        );
        Refused(Status::Discard)
    }

    pub fn save_state(&self) -> Result<SavedState, Refused> {
        self.check("fmi2GetFMUstate", ANY)?;
        Ok(SavedState {
            tag: STATE_TAG,
            fingerprint: self.model.config().fingerprint(),
            mode: self.mode,
            terminated: self.terminated,
            dirty: self.dirty,
            start_time: self.start_time,
            data: self.model.snapshot(),
        })
    }

    /// Overwrites `into` with the current state, reusing its allocations.
    pub fn save_state_into(&self, into: &mut SavedState) -> Outcome {
        self.check("fmi2GetFMUstate", ANY)?;
        into.tag = STATE_TAG;
        into.fingerprint = self.model.config().fingerprint();
        into.mode = self.mode;
        into.terminated = self.terminated;
        into.dirty = self.dirty;
        into.start_time = self.start_time;
        into.data.clone_from(self.model.data());
        Ok(Status::Ok)
    }

    fn check_formation(&self, function: &str, s: &SavedState) -> Result<(), Refused> {
        if s.fingerprint != self.model.config().fingerprint() {
            return Err(self.refuse(&format!(
                "{function}: the FMU state belongs to another formation (fingerprint {:016x}, this instance's is {:016x})",
                s.fingerprint,
                self.model.config().fingerprint()
            )));
        }
        Ok(())
    }

    pub fn restore_state(&mut self, s: &SavedState) -> Outcome {
        self.check("fmi2SetFMUstate", ANY)?;
        self.check_formation("fmi2SetFMUstate", s)?;
        self.model.restore(&s.data);
        self.mode = s.mode;
        self.terminated = s.terminated;
        self.dirty = s.dirty;
        self.start_time = s.start_time;
        self.event(|| {
            format!(
                "fmi2SetFMUstate: restored the state at t = {} s ({})",
                s.time(),
                s.mode.name()
            )
        });
        Ok(Status::Ok)
    }

    pub fn serialize_state(&self, function: &str, s: &SavedState) -> Result<Vec<u8>, Refused> {
        self.check(function, ANY)?;
        self.check_formation(function, s)?;
        Ok(state::to_bytes(&self.model, s))
    }

    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<SavedState, Refused> {
        let f = "fmi2DeSerializeFMUstate";
        self.check(f, ANY)?;
        let s =
            state::from_bytes(&self.model, bytes).map_err(|e| self.refuse(&format!("{f}: {e}")))?;
        self.check_values(&s.data).map_err(|e| {
            self.refuse(&format!(
                "{f}: the serialized FMU state holds a value this FMU never takes: {e}"
            ))
        })?;
        Ok(s)
    }

    /// Every parameter and input of a decoded state is its start value or one that fmi2SetXXX
    /// accepts (checked by the setters themselves, on a copy of the model), so a forged state
    /// cannot bring values no importer could set (a zero internal step, a negative slack).
    fn check_values(&self, data: &crate::model::ModelData) -> Result<(), String> {
        let mut probe = self.model.clone();
        probe.restore(data);
        for var in &self.table.variables {
            let vr = var.value_reference;
            let checked = match (var.causality, var.var_type, var.start) {
                (Causality::Output, _, _) => Ok(()),
                (_, VarType::Real, start) => {
                    let v = self.table.get_real(&probe, vr).map_err(|e| e.to_string())?;
                    if start == Some(crate::variables::Start::Real(v)) {
                        Ok(())
                    } else {
                        self.table.set_real(&mut probe, vr, v)
                    }
                }
                (_, VarType::Integer, start) => {
                    let v = self
                        .table
                        .get_integer(&probe, vr)
                        .map_err(|e| e.to_string())?;
                    if start == Some(crate::variables::Start::Integer(v)) {
                        Ok(())
                    } else {
                        self.table.set_integer(&mut probe, vr, v)
                    }
                }
                (_, VarType::Boolean, _) => Ok(()),
            };
            checked.map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    /// A function this co-simulation-only FMU does not provide.
    pub fn unsupported(&self, function: &str, why: &str) -> Refused {
        if self.mode == Mode::Fatal {
            return self.check(function, modes(0)).unwrap_err();
        }
        self.refuse(&format!("{function}: not supported: {why}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::test_support::default_fmu_resources;

    #[test]
    fn a_non_finite_step_gives_discard_terminated_and_step_failed() {
        let (dir, uri, guid) = default_fmu_resources("discard");
        let logger = Logger::new(None, std::ptr::null_mut(), "d", false);
        let mut inst = Instance::new(logger, fmi2CoSimulation, &guid, &uri).unwrap();
        inst.setup_experiment(None, 0.0, None).ok().unwrap();
        inst.enter_initialization_mode().ok().unwrap();
        inst.exit_initialization_mode().ok().unwrap();
        let good = inst.save_state().ok().unwrap();
        // A vehicle infinitely far away: one internal step (h = solver.step_size) makes its
        // position NaN. (One step only: the solver is not meant to run on with NaNs.)
        let mut bad = inst.model.snapshot();
        bad.train.displacement[5] = f64::INFINITY;
        inst.model.restore(&bad);
        let h = inst.model.parameters().step_size;
        assert_eq!(inst.do_step(0.0, h).ok(), Some(Status::Discard));
        assert_eq!(inst.mode(), Mode::StepFailed);
        assert_eq!(inst.get_boolean_status(fmi2Terminated).ok(), Some(true));
        assert_eq!(inst.get_real_status(fmi2LastSuccessfulTime).ok(), Some(0.0));
        assert_eq!(
            inst.get_status("fmi2GetStatus", fmi2DoStepStatus).ok(),
            Some(Status::Discard)
        );
        // No more steps; outputs still readable; a good state brings it back.
        assert!(inst.do_step(0.0, h).is_err());
        let mut x = [0.0];
        assert!(inst.get_real(&[0], &mut x).is_ok());
        inst.restore_state(&good).ok().unwrap();
        assert_eq!(inst.mode(), Mode::StepComplete);
        assert_eq!(inst.get_boolean_status(fmi2Terminated).ok(), Some(false));
        assert_eq!(inst.do_step(0.0, 0.1).ok(), Some(Status::Ok));
        // fmi2Terminate is allowed from stepFailed too.
        inst.restore_state(&good).ok().unwrap();
        inst.model.restore(&bad);
        assert_eq!(inst.do_step(0.0, h).ok(), Some(Status::Discard));
        assert_eq!(inst.terminate().ok(), Some(Status::Ok));
        std::fs::remove_dir_all(dir.parent().unwrap()).unwrap();
    }
}
