//! The one table of the FMU's variables. Each row names a variable, gives its value reference,
//! causality, variability, unit and description, and an [`Accessor`] that says which number of
//! the model it reads or writes. The modelDescription.xml is generated from this table and the
//! FMI get/set calls are served from it, so the two cannot drift apart.

use std::fmt;

use crate::model::{
    check_handle_input, handle, BrakeSource, Model, ModelKind, ProfileSource, MAX_BC_PRESSURE,
    MAX_GRADIENT,
};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization only.
    Fixed,
    /// Changes only at communication points (Integer and Boolean inputs/outputs).
    Discrete,
    Continuous,
}

impl Variability {
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// A start value, of the variable's type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Which number of the model a variable is. Indices are 0-based here (the names are 1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Accessor {
    // Parameters.
    BrakeSource,
    StationVehicle(usize),
    ProfileSource,
    GradeBefore,
    GradeAfter,
    ChangePoint,
    CurveRadius,
    InitialSpeed,
    Slack,
    SwitchingSpeed,
    ChassisStiffness,
    ShoeFrictionScale,
    StepSize,
    WheelRailFriction,
    IrregularityScale,
    FocusEnabled,
    IrregularityEnabled,
    TrackElastic,
    FocusVehicle(usize),
    // Inputs.
    BcPressure(usize),
    Gradient(usize),
    StationPressure(usize),
    LocoForce(usize),
    // Outputs.
    Position(usize),
    Speed(usize),
    Acceleration(usize),
    BrakeForce(usize),
    CouplerForce(usize),
    CouplerStroke(usize),
    CouplerMaxTension(usize),
    CouplerMaxCompression(usize),
    TrainSpeed,
    TrainDistance,
    TrainMaxTension,
    TrainMaxTensionCoupler,
    TrainMaxCompression,
    TrainMaxCompressionCoupler,
    TrainStopped,
    /// Wheel output at its flat index (see `focus::WHEELSET_OUTPUTS`).
    FocusWheel(usize),
    /// Coupler swing output at flat index (4 per coupler).
    CouplerSwing(usize),
    TrainMaxQP,
    TrainMaxDPP,
    /// Car-body acceleration output at flat index (2 per car body).
    FocusBody(usize),
    /// Where train.max_QP occurred: 0 vehicle, 1 wheelset.
    TrainMaxQPAt(usize),
    /// Where train.max_dPP occurred: 0 vehicle, 1 wheelset.
    TrainMaxDPPAt(usize),
    // The built-in air brake (brake.source = 3): parameters, inputs, outputs.
    AirRegulatedPressure,
    AirRadioDelay,
    AirRadioLost,
    AirEotDelay,
    AirSwitchPressure,
    AirSwitchScatter,
    AirScatterSeed,
    BrakeHandle(usize),
    ServiceReduction(usize),
    EotVent,
    AirBp(usize),
    AirAr(usize),
    AirBc(usize),
    AirArrival(usize),
    /// The brake system alone: BC pressure the train's brake acts at over the last step.
    AirBcStepMean(usize),
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub accessor: Accessor,
}

/// A unit of the UnitDefinitions: SI base-unit exponents and display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    /// Exponents of kg, m, s, rad.
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    /// (name, factor): display value = factor · value.
    pub display: &'static [(&'static str, f64)],
}

/// Every unit the table uses.
pub const UNITS: &[UnitDefinition] = &[
    UnitDefinition {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        display: &[("mm", 1000.0), ("km", 0.001)],
    },
    UnitDefinition {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[("km/h", 3.6)],
    },
    UnitDefinition {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        rad: 0,
        display: &[],
    },
    UnitDefinition {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        display: &[("kN", 0.001), ("MN", 1e-6)],
    },
    UnitDefinition {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        rad: 0,
        display: &[("kN/mm", 1e-6)],
    },
    UnitDefinition {
        name: "Pa",
        kg: 1,
        m: -1,
        s: -2,
        rad: 0,
        display: &[("kPa", 0.001)],
    },
    UnitDefinition {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        rad: 0,
        display: &[("ms", 1000.0)],
    },
    UnitDefinition {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
        display: &[("deg", 57.29577951308232)],
    },
    UnitDefinition {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        display: &[("‰", 1000.0)],
    },
];

/// Why a get or set was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum VarError {
    UnknownReference {
        value_reference: u32,
        var_type: VarType,
    },
    NotSettable {
        name: String,
    },
    Rejected {
        name: String,
        value: String,
        reason: String,
    },
}

impl fmt::Display for VarError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VarError::UnknownReference {
                value_reference,
                var_type,
            } => write!(
                f,
                "value reference {value_reference} is not a {} variable of this FMU",
                var_type.name()
            ),
            VarError::NotSettable { name } => {
                write!(f, "variable '{name}' is an output and cannot be set")
            }
            VarError::Rejected {
                name,
                value,
                reason,
            } => {
                write!(f, "value {value} for '{name}' rejected: {reason}")
            }
        }
    }
}

/// The table of one formation's variables; the value reference of a row is its position.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableTable {
    /// Which FMU the table is of (its modelName and modelIdentifier).
    pub kind: ModelKind,
    pub variables: Vec<Variable>,
}

struct Builder {
    variables: Vec<Variable>,
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: String,
        var_type: VarType,
        causality: Causality,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
        description: String,
        accessor: Accessor,
        model: &Model,
    ) -> &mut Variable {
        let variability = match (causality, var_type) {
            (Causality::Parameter, _) => Variability::Fixed,
            (_, VarType::Real) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        let (initial, start) = match causality {
            Causality::Parameter => (Some(Initial::Exact), Some(read(model, accessor))),
            Causality::Input => (None, Some(read(model, accessor))),
            Causality::Output => (Some(Initial::Calculated), None),
        };
        let value_reference = self.variables.len() as u32;
        self.variables.push(Variable {
            name,
            value_reference,
            var_type,
            causality,
            variability,
            initial,
            start,
            unit,
            display_unit,
            min: None,
            max: None,
            description,
            accessor,
        });
        self.variables.last_mut().unwrap()
    }
}

fn read(model: &Model, accessor: Accessor) -> Start {
    match var_type_of(accessor) {
        VarType::Real => Start::Real(get_real(model, accessor)),
        VarType::Integer => Start::Integer(get_integer(model, accessor)),
        VarType::Boolean => Start::Boolean(get_boolean(model, accessor)),
    }
}

fn var_type_of(a: Accessor) -> VarType {
    use Accessor::*;
    match a {
        BrakeSource
        | StationVehicle(_)
        | ProfileSource
        | TrainMaxTensionCoupler
        | TrainMaxCompressionCoupler
        | FocusVehicle(_)
        | TrainMaxQPAt(_)
        | TrainMaxDPPAt(_)
        | AirScatterSeed
        | BrakeHandle(_) => VarType::Integer,
        TrainStopped | FocusEnabled | IrregularityEnabled | TrackElastic | AirRadioLost
        | EotVent => VarType::Boolean,
        _ => VarType::Real,
    }
}

impl VariableTable {
    /// The table of `model`'s formation; parameter and input start values are the model's
    /// current values (its defaults when freshly made).
    pub fn for_model(model: &Model) -> VariableTable {
        use Accessor as A;
        use Causality::{Input, Output, Parameter};
        use VarType::{Boolean, Integer, Real};
        let config = model.config();
        let n = config.vehicle_count();
        let mut b = Builder {
            variables: Vec::new(),
        };
        if model.kind() == ModelKind::BrakeSystem {
            // The air brake alone: only its own variables.
            let base = config
                .air_brake
                .as_ref()
                .expect("Model::brake_system requires an air brake");
            push_air_variables(&mut b, model, base);
            return VariableTable {
                kind: ModelKind::BrakeSystem,
                variables: b.variables,
            };
        }

        b.push(
            "v0".into(),
            Real,
            Parameter,
            Some("m/s"),
            Some("km/h"),
            "Initial speed of the whole train".into(),
            A::InitialSpeed,
            model,
        )
        .with_range(0.0, 50.0);
        let (source_max, source_air) = if config.air_brake.is_some() {
            (3.0, ", 3 = the built-in air brake driven by the brake handles loco[k].brake_handle and the EOT vent brake.eot_vent (its pressures are the outputs vehicle[i].air.*)")
        } else {
            (2.0, "")
        };
        b.push("brake.source".into(), Integer, Parameter, None, None,
            format!("Brake cylinder pressures: 1 = per-vehicle inputs vehicle[i].bc_pressure, 2 = measuring stations brake.station[k].bc_pressure interpolated along the train{source_air}; the inputs of the other sources are refused"),
            A::BrakeSource, model).with_range(1.0, source_max);
        for k in 0..config.stations.len() {
            b.push(format!("brake.station[{}].vehicle", k + 1), Integer, Parameter, None, None,
                format!("Vehicle index (1-based, from the head) of brake measuring station {}; stations increase along the train", k + 1),
                A::StationVehicle(k), model).with_range(1.0, n as f64);
        }
        b.push("brake.shoe_friction_scale".into(), Real, Parameter, None, None,
            "Multiplier on the composite-shoe friction coefficient of MODEL.md section 2 (1 = the formula)".into(),
            A::ShoeFrictionScale, model).with_range(0.0, 5.0);
        b.push("profile.source".into(), Integer, Parameter, None, None,
            "Gradient under each vehicle: 1 = inputs vehicle[i].gradient, 2 = built-in profile (ramps and a parabolic vertical curve)".into(),
            A::ProfileSource, model).with_range(1.0, 2.0);
        b.push(
            "profile.grade_before".into(),
            Real,
            Parameter,
            Some("1"),
            Some("‰"),
            "Built-in profile: gradient before the grade change point (rise/run, positive uphill)"
                .into(),
            A::GradeBefore,
            model,
        )
        .with_range(-MAX_GRADIENT, MAX_GRADIENT);
        b.push(
            "profile.grade_after".into(),
            Real,
            Parameter,
            Some("1"),
            Some("‰"),
            "Built-in profile: gradient after the grade change point (rise/run, positive uphill)"
                .into(),
            A::GradeAfter,
            model,
        )
        .with_range(-MAX_GRADIENT, MAX_GRADIENT);
        b.push("profile.change_point".into(), Real, Parameter, Some("m"), None,
            "Built-in profile: track position of the grade change point (tangent intersection); at t = 0 the head's front is at 0 and the train runs towards +".into(),
            A::ChangePoint, model);
        b.push(
            "profile.vertical_curve_radius".into(),
            Real,
            Parameter,
            Some("m"),
            None,
            "Built-in profile: radius R_vc of the parabolic vertical curve".into(),
            A::CurveRadius,
            model,
        )
        .with_min(1.0);
        b.push(
            "coupler.slack".into(),
            Real,
            Parameter,
            Some("m"),
            Some("mm"),
            "Total free slack f_c of every coupler connection".into(),
            A::Slack,
            model,
        )
        .with_range(0.0, 0.2);
        b.push(
            "coupler.switching_speed".into(),
            Real,
            Parameter,
            Some("m/s"),
            None,
            "Switching speed v_f of the draft gears between the loading and unloading curves"
                .into(),
            A::SwitchingSpeed,
            model,
        )
        .with_range(1e-6, 1.0);
        b.push(
            "coupler.chassis_stiffness".into(),
            Real,
            Parameter,
            Some("N/m"),
            Some("kN/mm"),
            "Car-body chassis stiffness K_s acting past full draft-gear stroke".into(),
            A::ChassisStiffness,
            model,
        )
        .with_range(1e5, 1e10);
        b.push("solver.step_size".into(), Real, Parameter, Some("s"), Some("ms"),
            "Largest internal integration step of the longitudinal train; each communication step is split into equal internal steps no longer than this, nor than half the stability limit of the stiffest connection on the lightest vehicle, nor, while focused 3D vehicles run, than 1 ms".into(),
            A::StepSize, model).with_range(1e-6, 0.01);

        for i in 0..n {
            b.push(
                format!("vehicle[{}].bc_pressure", i + 1),
                Real,
                Input,
                Some("Pa"),
                Some("kPa"),
                format!(
                    "Brake cylinder pressure of vehicle {} (used when brake.source = 1)",
                    i + 1
                ),
                A::BcPressure(i),
                model,
            )
            .with_range(0.0, MAX_BC_PRESSURE);
        }
        for i in 0..n {
            b.push(format!("vehicle[{}].gradient", i + 1), Real, Input, Some("1"), Some("‰"),
                format!("Gradient under vehicle {} (rise/run, positive uphill; used when profile.source = 1)", i + 1),
                A::Gradient(i), model).with_range(-MAX_GRADIENT, MAX_GRADIENT);
        }
        for k in 0..config.stations.len() {
            b.push(
                format!("brake.station[{}].bc_pressure", k + 1),
                Real,
                Input,
                Some("Pa"),
                Some("kPa"),
                format!(
                    "Brake cylinder pressure measured at station {} (used when brake.source = 2)",
                    k + 1
                ),
                A::StationPressure(k),
                model,
            )
            .with_range(0.0, MAX_BC_PRESSURE);
        }
        for (k, &i) in config.locomotives.iter().enumerate() {
            let t = config.vehicles[i]
                .traction
                .expect("locomotives have traction limits");
            b.push(
                format!("loco[{}].force", k + 1),
                Real,
                Input,
                Some("N"),
                Some("kN"),
                format!(
                    "Traction (+) or dynamic-brake (−) force of locomotive {} (vehicle {})",
                    k + 1,
                    i + 1
                ),
                A::LocoForce(k),
                model,
            )
            .with_range(-t.max_dynamic_brake, t.max_traction);
        }

        for i in 0..n {
            let v = i + 1;
            b.push(
                format!("vehicle[{v}].x"),
                Real,
                Output,
                Some("m"),
                None,
                format!("Track position of the centre of vehicle {v}"),
                A::Position(i),
                model,
            );
            b.push(
                format!("vehicle[{v}].v"),
                Real,
                Output,
                Some("m/s"),
                Some("km/h"),
                format!("Speed of vehicle {v}"),
                A::Speed(i),
                model,
            );
            b.push(
                format!("vehicle[{v}].a"),
                Real,
                Output,
                Some("m/s2"),
                None,
                format!("Acceleration of vehicle {v} over the last internal step"),
                A::Acceleration(i),
                model,
            );
            b.push(format!("vehicle[{v}].brake_force"), Real, Output, Some("N"), Some("kN"),
                format!("Brake force on vehicle {v} (opposing motion; at rest, the part of the holding capacity in use)"),
                A::BrakeForce(i), model);
        }
        for j in 0..config.coupler_count() {
            let c = j + 1;
            b.push(format!("coupler[{c}].force"), Real, Output, Some("N"), Some("kN"),
                format!("Longitudinal force of coupler {c} (between vehicles {c} and {}), tension positive", c + 1),
                A::CouplerForce(j), model);
            b.push(
                format!("coupler[{c}].stroke"),
                Real,
                Output,
                Some("m"),
                Some("mm"),
                format!(
                    "Relative displacement of coupler {c} (slack included), positive stretched"
                ),
                A::CouplerStroke(j),
                model,
            );
            b.push(
                format!("coupler[{c}].max_tension"),
                Real,
                Output,
                Some("N"),
                Some("kN"),
                format!("Largest tensile force of coupler {c} so far (0 if none)"),
                A::CouplerMaxTension(j),
                model,
            );
            b.push(format!("coupler[{c}].max_compression"), Real, Output, Some("N"), Some("kN"),
                format!("Largest compressive force of coupler {c} so far, as a positive magnitude (0 if none)"),
                A::CouplerMaxCompression(j), model);
        }
        b.push(
            "train.speed".into(),
            Real,
            Output,
            Some("m/s"),
            Some("km/h"),
            "Speed of the head vehicle".into(),
            A::TrainSpeed,
            model,
        );
        b.push(
            "train.distance".into(),
            Real,
            Output,
            Some("m"),
            None,
            "Distance run by the head vehicle since t = 0".into(),
            A::TrainDistance,
            model,
        );
        b.push(
            "train.max_tension".into(),
            Real,
            Output,
            Some("N"),
            Some("kN"),
            "Largest tensile coupler force so far".into(),
            A::TrainMaxTension,
            model,
        );
        b.push(
            "train.max_tension_coupler".into(),
            Integer,
            Output,
            None,
            None,
            "Coupler (1-based) where train.max_tension occurred".into(),
            A::TrainMaxTensionCoupler,
            model,
        );
        b.push(
            "train.max_compression".into(),
            Real,
            Output,
            Some("N"),
            Some("kN"),
            "Largest compressive coupler force so far, as a positive magnitude".into(),
            A::TrainMaxCompression,
            model,
        );
        b.push(
            "train.max_compression_coupler".into(),
            Integer,
            Output,
            None,
            None,
            "Coupler (1-based) where train.max_compression occurred".into(),
            A::TrainMaxCompressionCoupler,
            model,
        );
        b.push(
            "train.stopped".into(),
            Boolean,
            Output,
            None,
            None,
            "True when every vehicle is at rest".into(),
            A::TrainStopped,
            model,
        );
        if let Some(focus) = model.focus() {
            push_focus_variables(&mut b, model, focus);
        }
        // Last, so that the value references before them stay those of earlier releases.
        if let Some(base) = &config.air_brake {
            push_air_variables(&mut b, model, base);
        }

        VariableTable {
            kind: ModelKind::Train,
            variables: b.variables,
        }
    }

    /// The row of a value reference, if it is of the asked type.
    pub fn lookup(&self, vr: u32, var_type: VarType) -> Result<&Variable, VarError> {
        match self.variables.get(vr as usize) {
            Some(v) if v.var_type == var_type => Ok(v),
            _ => Err(VarError::UnknownReference {
                value_reference: vr,
                var_type,
            }),
        }
    }

    /// The knowns (parameters, inputs; value references) that `output`'s value at the end of
    /// initialization depends on ([`initial_dependencies_of`]).
    pub fn initial_dependencies(&self, output: &Variable) -> Vec<u32> {
        initial_dependencies_of(output.accessor)
            .iter()
            .map(|&known| {
                self.variables
                    .iter()
                    .find(|v| v.accessor == known)
                    .unwrap_or_else(|| {
                        panic!("{}: its known {known:?} is not in the table", output.name)
                    })
                    .value_reference
            })
            .collect()
    }

    /// The row of a name.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    pub fn get_real(&self, model: &Model, vr: u32) -> Result<f64, VarError> {
        Ok(get_real(model, self.lookup(vr, VarType::Real)?.accessor))
    }

    pub fn get_integer(&self, model: &Model, vr: u32) -> Result<i32, VarError> {
        Ok(get_integer(
            model,
            self.lookup(vr, VarType::Integer)?.accessor,
        ))
    }

    pub fn get_boolean(&self, model: &Model, vr: u32) -> Result<bool, VarError> {
        Ok(get_boolean(
            model,
            self.lookup(vr, VarType::Boolean)?.accessor,
        ))
    }

    /// Sets a Real parameter or input after checking the value; a refused value changes nothing.
    pub fn set_real(&self, model: &mut Model, vr: u32, value: f64) -> Result<(), VarError> {
        let var = self.lookup(vr, VarType::Real)?;
        if var.causality == Causality::Output {
            return Err(VarError::NotSettable {
                name: var.name.clone(),
            });
        }
        let reject = |reason: &str| VarError::Rejected {
            name: var.name.clone(),
            value: format!("{value}"),
            reason: reason.to_string(),
        };
        if !value.is_finite() {
            return Err(reject("the value must be finite"));
        }
        if let Some(reason) = source_refusal(model, var.accessor) {
            return Err(reject(&reason));
        }
        if let Some(min) = var.min {
            if value < min {
                return Err(reject(&format!(
                    "below the minimum {min}{}",
                    unit_suffix(var)
                )));
            }
        }
        if let Some(max) = var.max {
            if value > max {
                return Err(reject(&format!(
                    "above the maximum {max}{}",
                    unit_suffix(var)
                )));
            }
        }
        set_real_checked(model, var.accessor, value);
        Ok(())
    }

    /// Sets an Integer parameter after checking the value; a refused value changes nothing.
    pub fn set_integer(&self, model: &mut Model, vr: u32, value: i32) -> Result<(), VarError> {
        let var = self.lookup(vr, VarType::Integer)?;
        if var.causality == Causality::Output {
            return Err(VarError::NotSettable {
                name: var.name.clone(),
            });
        }
        let reject = |reason: String| VarError::Rejected {
            name: var.name.clone(),
            value: format!("{value}"),
            reason,
        };
        if let Some(reason) = source_refusal(model, var.accessor) {
            return Err(reject(reason));
        }
        let has_air = model.config().air_brake.is_some();
        if let Accessor::BrakeHandle(k) = var.accessor {
            let base = model
                .config()
                .air_brake
                .expect("handles exist only with an air brake");
            let reduction = model.inputs().service_reduction[k];
            if let Err(e) = check_handle_input(&base, k, value, reduction) {
                return Err(reject(e));
            }
            model.inputs_mut().brake_handle[k] = value;
            return Ok(());
        }
        if let Accessor::AirScatterSeed = var.accessor {
            if value < 0 {
                return Err(reject("the seed must be non-negative".into()));
            }
            air_settings_mut(model).scatter_seed = value as u64;
            return Ok(());
        }
        if let Accessor::BrakeSource = var.accessor {
            let to = match value {
                1 => BrakeSource::PerVehicle,
                2 => BrakeSource::Stations,
                3 if has_air => BrakeSource::Air,
                _ if has_air => {
                    return Err(reject(
                        "must be 1 (per-vehicle inputs), 2 (stations) or 3 (the built-in air brake)"
                            .into(),
                    ))
                }
                _ => {
                    return Err(reject(
                        "must be 1 (per-vehicle inputs) or 2 (stations); this formation's resources have no air brake"
                            .into(),
                    ))
                }
            };
            if let Some(reason) = source_change_refusal(model, to) {
                return Err(reject(reason));
            }
            model.parameters_mut().brake_source = to;
            return Ok(());
        }
        let p = model.parameters_mut();
        match var.accessor {
            Accessor::ProfileSource => {
                p.profile_source = match value {
                    1 => ProfileSource::Inputs,
                    2 => ProfileSource::BuiltIn,
                    _ => {
                        return Err(reject(
                            "must be 1 (gradient inputs) or 2 (built-in profile)".into(),
                        ))
                    }
                }
            }
            Accessor::StationVehicle(k) => {
                let n = var.max.unwrap_or(f64::INFINITY);
                if value < 1 || f64::from(value) > n {
                    return Err(reject(format!("not a vehicle index (1..={n})")));
                }
                let i = (value - 1) as usize;
                let s = &mut p.station_vehicle;
                if k > 0 && i <= s[k - 1] {
                    return Err(reject(format!(
                        "stations must increase along the train: station {} is at vehicle {}",
                        k,
                        s[k - 1] + 1
                    )));
                }
                if k + 1 < s.len() && i >= s[k + 1] {
                    return Err(reject(format!(
                        "stations must increase along the train: station {} is at vehicle {}",
                        k + 2,
                        s[k + 1] + 1
                    )));
                }
                s[k] = i;
            }
            Accessor::FocusVehicle(_) => {
                // Fixed by the formation: only its own value is accepted.
                let fixed = var.min.unwrap_or(0.0);
                if f64::from(value) != fixed {
                    return Err(reject(format!(
                        "the focused vehicles are fixed by the formation (this one is vehicle {fixed})"
                    )));
                }
            }
            _ => unreachable!("every Integer accessor that is not an output is handled"),
        }
        Ok(())
    }

    /// Sets a Boolean parameter (`focus.enabled`); the other Booleans are outputs.
    pub fn set_boolean(&self, model: &mut Model, vr: u32, value: bool) -> Result<(), VarError> {
        let var = self.lookup(vr, VarType::Boolean)?;
        match var.accessor {
            Accessor::FocusEnabled => {
                model.parameters_mut().focus_enabled = value;
                Ok(())
            }
            Accessor::IrregularityEnabled => {
                model.parameters_mut().irregularity_enabled = value;
                Ok(())
            }
            Accessor::TrackElastic => {
                model.set_track_elastic(value);
                Ok(())
            }
            Accessor::AirRadioLost => {
                air_settings_mut(model).radio_lost = value;
                Ok(())
            }
            Accessor::EotVent => match source_refusal(model, var.accessor) {
                Some(reason) => Err(VarError::Rejected {
                    name: var.name.clone(),
                    value: format!("{value}"),
                    reason,
                }),
                None => {
                    model.inputs_mut().eot_vent = value;
                    Ok(())
                }
            },
            _ => Err(VarError::NotSettable {
                name: var.name.clone(),
            }),
        }
    }
}

/// The focused vehicles' parameters and outputs, and the live couplers' swing outputs
/// (FMI.md, MODEL.md §4, §7).
fn push_focus_variables(
    b: &mut Builder,
    model: &Model,
    focus: &crate::vehicle::focus::FocusedTrain,
) {
    use crate::vehicle::focus::{BODY_OUTPUTS, COUPLER_OUTPUTS, WHEELSET_OUTPUTS, WHEEL_OUTPUTS};
    use Accessor as A;
    use Causality::{Output, Parameter};
    use VarType::{Boolean, Integer, Real};
    b.push("focus.enabled".into(), Boolean, Parameter, None, None,
        "Run the focused vehicles' 3D models (false: the train is purely longitudinal and the 3D outputs keep their static values)".into(),
        A::FocusEnabled, model);
    b.push(
        "irregularity.enabled".into(),
        Boolean,
        Parameter,
        None,
        None,
        "Track irregularities under the focused vehicles (from the formation's irregularity \
         file, reproducible from its seed); false: a perfect track"
            .into(),
        A::IrregularityEnabled,
        model,
    );
    if focus.has_elastic_track() {
        b.push(
            "track.elastic".into(),
            Boolean,
            Parameter,
            None,
            None,
            "Run the focused vehicles on the elastic track of the formation (rails, sleepers, \
             ballast in a window that moves with them); false: the rigid track"
                .into(),
            A::TrackElastic,
            model,
        );
    }
    b.push(
        "wheel_rail.friction".into(),
        Real,
        Parameter,
        Some("1"),
        None,
        "Wheel–rail friction coefficient of the focused vehicles' contacts".into(),
        A::WheelRailFriction,
        model,
    )
    .with_range(0.05, 1.0);
    let mut offset = 0;
    for (k, slot) in focus.slots.iter().enumerate() {
        let f = format!("focus[{}]", k + 1);
        b.push(format!("{f}.vehicle"), Integer, Parameter, None, None,
            format!("Which vehicle (1-based, from the head) focused model {} is (fixed by the formation)", k + 1),
            A::FocusVehicle(k), model).with_range(1.0 + slot.vehicle as f64, 1.0 + slot.vehicle as f64);
        for w in 0..slot.wheelsets {
            let ws = format!("{f}.wheelset[{}]", w + 1);
            for (side, side_name) in ["left", "right"].iter().enumerate() {
                let base = offset + w * WHEELSET_OUTPUTS + WHEEL_OUTPUTS * side;
                let rows: [(&str, Option<&'static str>, Option<&'static str>, &str);
                    WHEEL_OUTPUTS] = [
                    (
                        "P",
                        Some("N"),
                        Some("kN"),
                        "vertical wheel–rail force on the rail, positive downward",
                    ),
                    (
                        "Q",
                        Some("N"),
                        Some("kN"),
                        "lateral wheel–rail force on the rail, positive outward (field side)",
                    ),
                    (
                        "QP",
                        Some("1"),
                        None,
                        "derailment coefficient Q/P, signed as Q (positive outward: a wheel \
                         pushing its flange against the rail has Q/P > 0, the value Nadal's \
                         limit applies to); 0 for an unloaded wheel",
                    ),
                    (
                        "dPP",
                        Some("1"),
                        None,
                        "wheel load reduction rate (P_static − P)/P_static",
                    ),
                    (
                        "rail_dy",
                        Some("m"),
                        Some("mm"),
                        "lateral displacement of the rail head under the wheel, positive \
                         outward (elastic track; 0 on the rigid track)",
                    ),
                    (
                        "rail_dz",
                        Some("m"),
                        Some("mm"),
                        "vertical displacement of the rail under the wheel, positive downward \
                         (elastic track; 0 on the rigid track)",
                    ),
                ];
                // The rail displacements exist only where an elastic track is laid.
                let shown = if focus.has_elastic_track() {
                    WHEEL_OUTPUTS
                } else {
                    4
                };
                for (i, (name, unit, display, what)) in rows.iter().enumerate().take(shown) {
                    b.push(
                        format!("{ws}.{side_name}.{name}"),
                        Real,
                        Output,
                        *unit,
                        *display,
                        format!(
                            "Vehicle {}, wheelset {}, {side_name} wheel: {what}",
                            slot.vehicle + 1,
                            w + 1
                        ),
                        A::FocusWheel(base + i),
                        model,
                    );
                }
            }
            b.push(format!("{ws}.H"), Real, Output, Some("N"), Some("kN"),
                format!("Vehicle {}, wheelset {}: net lateral force on the track H = Q_left − Q_right (outward Q), positive to the left", slot.vehicle + 1, w + 1),
                A::FocusWheel(offset + w * WHEELSET_OUTPUTS + 2 * WHEEL_OUTPUTS), model);
        }
        offset += slot.wheelsets * WHEELSET_OUTPUTS;
    }
    let mut body = 0;
    for (k, slot) in focus.slots.iter().enumerate() {
        for section in 0..focus.car_body_count(k) {
            let name = format!("focus[{}].body[{}]", k + 1, section + 1);
            for (i, (axis, what)) in [("ay", "lateral"), ("az", "vertical")].iter().enumerate() {
                b.push(
                    format!("{name}.{axis}"),
                    Real,
                    Output,
                    Some("m/s2"),
                    None,
                    format!(
                        "Vehicle {}, car body {}: {what} acceleration at the centre of mass \
                         (dynamic part, zero at rest)",
                        slot.vehicle + 1,
                        section + 1
                    ),
                    A::FocusBody(body + i),
                    model,
                );
            }
            body += BODY_OUTPUTS;
        }
    }
    for j in focus.live_couplers() {
        let c = format!("coupler[{}]", j + 1);
        let base = COUPLER_OUTPUTS * j;
        let rows: [(&str, &'static str, Option<&'static str>, &str); 4] = [
            ("swing_front", "rad", Some("deg"), "swing angle of the front vehicle's coupler relative to its car body, counter-clockwise seen from above"),
            ("swing_rear", "rad", Some("deg"), "swing angle of the rear vehicle's coupler relative to its car body"),
            ("lateral_force", "N", Some("kN"), "lateral force of the coupler bar on the front vehicle's car body, positive to the left (the rear body feels the opposite)"),
            ("vertical_force", "N", Some("kN"), "vertical force between the coupler heads, positive pushing the front head up"),
        ];
        for (i, (name, unit, display, what)) in rows.iter().enumerate() {
            b.push(
                format!("{c}.{name}"),
                Real,
                Output,
                Some(unit),
                *display,
                format!("Coupler {} (live in 3D): {what}", j + 1),
                A::CouplerSwing(base + i),
                model,
            );
        }
    }
    b.push(
        "train.max_QP".into(),
        Real,
        Output,
        Some("1"),
        None,
        "Largest derailment coefficient Q/P of the focused vehicles' wheels so far".into(),
        A::TrainMaxQP,
        model,
    );
    b.push(
        "train.max_dPP".into(),
        Real,
        Output,
        Some("1"),
        None,
        "Largest wheel load reduction rate of the focused vehicles' wheels so far".into(),
        A::TrainMaxDPP,
        model,
    );
    for (i, what) in ["vehicle", "wheelset"].iter().enumerate() {
        b.push(
            format!("train.max_QP_{what}"),
            Integer,
            Output,
            None,
            None,
            format!("The {what} (1-based; 0 before any) where train.max_QP occurred"),
            A::TrainMaxQPAt(i),
            model,
        );
        b.push(
            format!("train.max_dPP_{what}"),
            Integer,
            Output,
            None,
            None,
            format!("The {what} (1-based; 0 before any) where train.max_dPP occurred"),
            A::TrainMaxDPPAt(i),
            model,
        );
    }
    // Last, so that the value references before it stay those of earlier releases.
    b.push(
        "irregularity.scale".into(),
        Real,
        Parameter,
        Some("1"),
        None,
        "Multiplier on the track irregularities' amplitudes (1: the formation's irregularity \
         file as generated; 0: a perfect track; e.g. 0.5 for a track better than the file's class)"
            .into(),
        A::IrregularityScale,
        model,
    )
    .with_range(0.0, 4.0);
}

/// The built-in air brake's parameters, inputs and outputs (BRAKE.md §4; brake.source = 3).
fn push_air_variables(b: &mut Builder, model: &Model, base: &crate::brake::air::AirBrakeParams) {
    use Accessor as A;
    use Causality::{Input, Output, Parameter};
    use VarType::{Boolean, Integer, Real};
    let config = model.config();
    let l = &base.locomotive;
    // In the train FMU these variables act only with the air brake selected.
    let in_train = model.kind() == ModelKind::Train;
    let when_selected = if in_train { "; brake.source = 3" } else { "" };
    let regulated_min = (l.max_service_reduction + 100e3).max(300e3);
    let regulated_max = base.supply.main_reservoir_pressure - 50e3;
    b.push(
        "air.regulated_pressure".into(),
        Real,
        Parameter,
        Some("Pa"),
        Some("kPa"),
        "Air brake: regulated brake-pipe pressure (gauge) the train is charged to and the \
         brake valves recharge to"
            .into(),
        A::AirRegulatedPressure,
        model,
    )
    .with_range(regulated_min, regulated_max);
    b.push(
        "air.radio_delay".into(),
        Real,
        Parameter,
        Some("s"),
        None,
        "Air brake: delay of the radio from the lead's handle to the remote locomotives acting \
         on it"
            .into(),
        A::AirRadioDelay,
        model,
    )
    .with_range(0.0, 10.0);
    b.push(
        "air.radio_lost".into(),
        Boolean,
        Parameter,
        None,
        None,
        "Air brake fault: the remote locomotives never receive the lead's commands (they act \
         only on their own handle and on an emergency they sense in the brake pipe)"
            .into(),
        A::AirRadioLost,
        model,
    );
    b.push(
        "air.eot_delay".into(),
        Real,
        Parameter,
        Some("s"),
        None,
        "Air brake: delay from the EOT vent command brake.eot_vent to the vent opening".into(),
        A::AirEotDelay,
        model,
    )
    .with_range(0.0, 10.0);
    b.push(
        "air.switch_pressure".into(),
        Real,
        Parameter,
        Some("Pa"),
        Some("kPa"),
        "Air brake: middle of the BC pressures at which the wagons' 120 valves switch from the \
         fast to the slow (choked) rise"
            .into(),
        A::AirSwitchPressure,
        model,
    )
    .with_range(80e3, 200e3);
    b.push(
        "air.switch_scatter".into(),
        Real,
        Parameter,
        Some("Pa"),
        Some("kPa"),
        "Air brake: half-width of the valve-to-valve scatter of the switch pressure (uniform, \
         reproducible from air.scatter_seed; 0: every valve switches at air.switch_pressure)"
            .into(),
        A::AirSwitchScatter,
        model,
    )
    .with_range(0.0, 50e3);
    b.push(
        "air.scatter_seed".into(),
        Integer,
        Parameter,
        None,
        None,
        "Air brake: seed of the switch pressures' scatter".into(),
        A::AirScatterSeed,
        model,
    )
    .with_range(0.0, f64::from(i32::MAX));
    for (k, &i) in config.locomotives.iter().enumerate() {
        let (lowest, follow) = if k == 0 {
            (handle::RELEASE, "")
        } else {
            (
                handle::FOLLOW,
                "0 = follow the lead by radio (the start value), ",
            )
        };
        b.push(
            format!("loco[{}].brake_handle", k + 1),
            Integer,
            Input,
            None,
            None,
            format!(
                "Brake handle of locomotive {} (vehicle {}{when_selected}): {follow}1 = release, \
                 2 = running, 3 = service (reduction loco[{}].service_reduction), 4 = emergency{}; \
                 a change acts at the next step{}",
                k + 1,
                i + 1,
                k + 1,
                if k == 0 { " (the start value)" } else { "" },
                if k == 0 {
                    ", and goes by radio to the remotes after air.radio_delay"
                } else {
                    "; a later radio command from the lead overrides it"
                }
            ),
            A::BrakeHandle(k),
            model,
        )
        .with_range(f64::from(lowest), f64::from(handle::EMERGENCY));
        b.push(
            format!("loco[{}].service_reduction", k + 1),
            Real,
            Input,
            Some("Pa"),
            Some("kPa"),
            format!(
                "Brake-pipe reduction of locomotive {}'s service position (acts while \
                 loco[{}].brake_handle = 3{when_selected})",
                k + 1,
                k + 1
            ),
            A::ServiceReduction(k),
            model,
        )
        .with_range(l.min_service_reduction, l.max_service_reduction);
    }
    b.push(
        "brake.eot_vent".into(),
        Boolean,
        Input,
        None,
        None,
        format!(
            "Command to the end-of-train device to vent the brake pipe at the rear (opens after \
             air.eot_delay{when_selected})"
        ),
        A::EotVent,
        model,
    );
    type Row = (
        &'static str,
        fn(usize) -> Accessor,
        &'static str,
        Option<&'static str>,
        &'static str,
    );
    let rows: [Row; 4] = [
        (
            "bp",
            A::AirBp,
            "Pa",
            Some("kPa"),
            "brake-pipe pressure (gauge) at its valve",
        ),
        (
            "ar",
            A::AirAr,
            "Pa",
            Some("kPa"),
            "auxiliary-reservoir pressure (gauge; a locomotive's equalising reservoir)",
        ),
        (
            "bc",
            A::AirBc,
            "Pa",
            Some("kPa"),
            "brake-cylinder pressure (gauge)",
        ),
        (
            "application_time",
            A::AirArrival,
            "s",
            None,
            "time its brake application arrived (BC above the arrival threshold; -1 before)",
        ),
    ];
    let step_mean: Row = (
        "bc_step_mean",
        A::AirBcStepMean,
        "Pa",
        Some("kPa"),
        "brake-cylinder pressure as a train model holding it over the last communication step \
         should take it: the mean of each 10 ms interval's ends, averaged over the step (connect \
         it to the train FMU's vehicle[i].bc_pressure)",
    );
    let rows: &[Row] = if in_train {
        &rows
    } else {
        &[rows[0], rows[1], rows[2], step_mean, rows[3]]
    };
    let prefix = if in_train {
        "Air brake (brake.source = 3; else the charged, released values)"
    } else {
        "Air brake"
    };
    for i in 0..config.vehicle_count() {
        for (name, accessor, unit, display, what) in rows {
            b.push(
                format!("vehicle[{}].air.{name}", i + 1),
                Real,
                Output,
                Some(unit),
                *display,
                format!("{prefix}: vehicle {}'s {what}", i + 1),
                accessor(i),
                model,
            );
        }
    }
}

fn unit_suffix(var: &Variable) -> String {
    match var.unit {
        Some("1") | None => String::new(),
        Some(u) => format!(" {u}"),
    }
}

impl Variable {
    fn with_range(&mut self, min: f64, max: f64) -> &mut Variable {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    fn with_min(&mut self, min: f64) -> &mut Variable {
        self.min = Some(min);
        self
    }
}

fn get_real(model: &Model, accessor: Accessor) -> f64 {
    use Accessor::*;
    let d = model.data();
    let p = &d.parameters;
    match accessor {
        GradeBefore => p.profile.grade_before,
        GradeAfter => p.profile.grade_after,
        ChangePoint => p.profile.change_point,
        CurveRadius => p.profile.radius,
        InitialSpeed => p.v0,
        Slack => p.slack,
        SwitchingSpeed => p.switching_speed,
        ChassisStiffness => p.chassis_stiffness,
        ShoeFrictionScale => p.shoe_friction_scale,
        StepSize => p.step_size,
        WheelRailFriction => p.wheel_rail_friction,
        IrregularityScale => p.irregularity_scale,
        FocusWheel(k) => d.focus.wheel[k],
        CouplerSwing(k) => d.focus.coupler[k],
        TrainMaxQP => d.focus.max_qp,
        TrainMaxDPP => d.focus.max_dpp,
        FocusBody(k) => d.focus.body[k],
        BcPressure(i) => d.inputs.bc_pressure[i],
        Gradient(i) => d.inputs.gradient[i],
        StationPressure(k) => d.inputs.station_pressure[k],
        LocoForce(k) => d.inputs.loco_force[k],
        Position(i) => model.position(i),
        Speed(i) => d.train.velocity[i],
        Acceleration(i) => d.vehicle.acceleration[i],
        BrakeForce(i) => d.vehicle.brake_force[i],
        CouplerForce(j) => d.coupler_force[j],
        CouplerStroke(j) => d.train.stroke(j),
        CouplerMaxTension(j) => d.peaks.tension[j],
        CouplerMaxCompression(j) => d.peaks.compression[j],
        TrainSpeed => d.train.velocity[0],
        TrainDistance => d.train.displacement[0],
        TrainMaxTension => model.max_tension().0,
        TrainMaxCompression => model.max_compression().0,
        AirRegulatedPressure => air_settings(model).regulated_pressure,
        AirRadioDelay => air_settings(model).radio_delay,
        AirEotDelay => air_settings(model).eot_delay,
        AirSwitchPressure => air_settings(model).switch_pressure,
        AirSwitchScatter => air_settings(model).switch_scatter,
        ServiceReduction(k) => d.inputs.service_reduction[k],
        AirBp(i) => d.air.bp[i],
        AirAr(i) => d.air.ar[i],
        AirBc(i) => d.air.bc[i],
        AirArrival(i) => d.air.arrival[i],
        AirBcStepMean(i) => d.air.bc_step_mean[i],
        BrakeSource
        | StationVehicle(_)
        | ProfileSource
        | TrainMaxTensionCoupler
        | TrainMaxCompressionCoupler
        | TrainStopped
        | FocusEnabled
        | IrregularityEnabled
        | TrackElastic
        | FocusVehicle(_)
        | TrainMaxQPAt(_)
        | TrainMaxDPPAt(_)
        | AirRadioLost
        | AirScatterSeed
        | BrakeHandle(_)
        | EotVent => {
            unreachable!("not a Real accessor: {accessor:?}")
        }
    }
}

fn get_integer(model: &Model, accessor: Accessor) -> i32 {
    let p = model.parameters();
    match accessor {
        Accessor::BrakeSource => p.brake_source as i32,
        Accessor::ProfileSource => p.profile_source as i32,
        Accessor::StationVehicle(k) => p.station_vehicle[k] as i32 + 1,
        Accessor::TrainMaxTensionCoupler => model.max_tension().1 as i32 + 1,
        Accessor::TrainMaxCompressionCoupler => model.max_compression().1 as i32 + 1,
        Accessor::FocusVehicle(k) => model.focus().map_or(0, |f| f.slots[k].vehicle as i32 + 1),
        Accessor::TrainMaxQPAt(i) => model.data().focus.max_qp_at[i] as i32,
        Accessor::TrainMaxDPPAt(i) => model.data().focus.max_dpp_at[i] as i32,
        // The table's range keeps the seed within i32.
        Accessor::AirScatterSeed => air_settings(model).scatter_seed as i32,
        Accessor::BrakeHandle(k) => model.inputs().brake_handle[k],
        _ => unreachable!("not an Integer accessor: {accessor:?}"),
    }
}

/// The knowns an output's value at the end of initialization depends on, as the structure of
/// [`Model::initialize`] gives them: every vehicle at `v0` at its place in the formation with the
/// couplers centred in their slack (no force, no stroke), accelerations, brake forces, running
/// maxima and arrival times cleared, the focused vehicles at rest in their static equilibrium
/// on the rigid or the elastic track (irregularities, friction and the brake reach them from
/// the first step), the air brake charged to its regulated pressure and released. No output
/// depends on an input at initialization: inputs act from the first step on. The test
/// `tests/model_structure.rs` perturbs every known and checks this list holds every change.
fn initial_dependencies_of(output: Accessor) -> &'static [Accessor] {
    use Accessor::*;
    match output {
        Speed(_) | TrainSpeed | TrainStopped => &[InitialSpeed],
        FocusWheel(_) | CouplerSwing(_) | FocusBody(_) => &[TrackElastic],
        AirBp(_) | AirAr(_) => &[AirRegulatedPressure],
        _ => &[],
    }
}

fn get_boolean(model: &Model, accessor: Accessor) -> bool {
    match accessor {
        Accessor::TrainStopped => model.stopped(),
        Accessor::FocusEnabled => model.parameters().focus_enabled,
        Accessor::IrregularityEnabled => model.parameters().irregularity_enabled,
        Accessor::TrackElastic => model.parameters().track_elastic,
        Accessor::AirRadioLost => air_settings(model).radio_lost,
        Accessor::EotVent => model.inputs().eot_vent,
        _ => unreachable!("not a Boolean accessor: {accessor:?}"),
    }
}

/// The air brake's settings; the air variables exist only where the formation has an air brake.
fn air_settings(model: &Model) -> crate::brake::air::params::AirSettings {
    model
        .parameters()
        .air
        .expect("air variables exist only with an air brake")
}

fn air_settings_mut(model: &mut Model) -> &mut crate::brake::air::params::AirSettings {
    model
        .parameters_mut()
        .air
        .as_mut()
        .expect("air variables exist only with an air brake")
}

/// Why an input of one brake source may not be set under the current source, if it may not
/// (a value set on an input the model does not read would be silently ignored).
fn source_refusal(model: &Model, accessor: Accessor) -> Option<String> {
    let source = model.parameters().brake_source;
    let (wanted, what) = match accessor {
        Accessor::BcPressure(_) | Accessor::StationPressure(_) => (
            source != BrakeSource::Air,
            "the brake cylinder pressures come from the built-in air brake (brake.source = 3); \
             set brake.source = 1 (per-vehicle inputs) or 2 (stations) to drive them",
        ),
        Accessor::BrakeHandle(_) | Accessor::ServiceReduction(_) | Accessor::EotVent => (
            source == BrakeSource::Air,
            "it is an input of the built-in air brake, and brake.source is not 3: the brake \
             cylinder pressures are inputs; set brake.source = 3 first to drive the air brake",
        ),
        _ => (true, ""),
    };
    (!wanted).then(|| what.to_string())
}

/// Why the brake source may not change to `to`, if it may not: an input of the source it
/// leaves holds a value set on it (no longer its start value), which would then be ignored.
fn source_change_refusal(model: &Model, to: BrakeSource) -> Option<String> {
    let from = model.parameters().brake_source;
    let (now, start) = (model.inputs(), model.start_inputs());
    let leaving_air = from == BrakeSource::Air && to != BrakeSource::Air;
    let entering_air = from != BrakeSource::Air && to == BrakeSource::Air;
    if entering_air {
        if let Some(i) =
            (0..now.bc_pressure.len()).find(|&i| now.bc_pressure[i] != start.bc_pressure[i])
        {
            return Some(format!(
                "vehicle[{}].bc_pressure was set to {} Pa, which the air brake would ignore; set it back to {} first",
                i + 1,
                now.bc_pressure[i],
                start.bc_pressure[i]
            ));
        }
        if let Some(k) = (0..now.station_pressure.len())
            .find(|&k| now.station_pressure[k] != start.station_pressure[k])
        {
            return Some(format!(
                "brake.station[{}].bc_pressure was set to {} Pa, which the air brake would ignore; set it back to {} first",
                k + 1,
                now.station_pressure[k],
                start.station_pressure[k]
            ));
        }
    }
    if leaving_air {
        for k in 0..now.brake_handle.len() {
            if now.brake_handle[k] != start.brake_handle[k]
                || now.service_reduction[k] != start.service_reduction[k]
            {
                return Some(format!(
                    "loco[{}]'s brake handle was set (to {}, service reduction {} Pa), which brake.source = {} would ignore; set it back first",
                    k + 1,
                    now.brake_handle[k],
                    now.service_reduction[k],
                    to as i32
                ));
            }
        }
        if now.eot_vent != start.eot_vent {
            return Some(format!(
                "brake.eot_vent was set, which brake.source = {} would ignore; set it back to false first",
                to as i32
            ));
        }
    }
    None
}

/// Writes a value that has passed the row's range check.
fn set_real_checked(model: &mut Model, accessor: Accessor, value: f64) {
    use Accessor::*;
    match accessor {
        BcPressure(i) => model.inputs_mut().bc_pressure[i] = value,
        Gradient(i) => model.inputs_mut().gradient[i] = value,
        StationPressure(k) => model.inputs_mut().station_pressure[k] = value,
        LocoForce(k) => model.inputs_mut().loco_force[k] = value,
        ServiceReduction(k) => model.inputs_mut().service_reduction[k] = value,
        AirRegulatedPressure => air_settings_mut(model).regulated_pressure = value,
        AirRadioDelay => air_settings_mut(model).radio_delay = value,
        AirEotDelay => air_settings_mut(model).eot_delay = value,
        AirSwitchPressure => air_settings_mut(model).switch_pressure = value,
        AirSwitchScatter => air_settings_mut(model).switch_scatter = value,
        _ => {
            let p = model.parameters_mut();
            match accessor {
                GradeBefore => p.profile.grade_before = value,
                GradeAfter => p.profile.grade_after = value,
                ChangePoint => p.profile.change_point = value,
                CurveRadius => p.profile.radius = value,
                InitialSpeed => p.v0 = value,
                Slack => p.slack = value,
                SwitchingSpeed => p.switching_speed = value,
                ChassisStiffness => p.chassis_stiffness = value,
                ShoeFrictionScale => p.shoe_friction_scale = value,
                StepSize => p.step_size = value,
                WheelRailFriction => p.wheel_rail_friction = value,
                IrregularityScale => p.irregularity_scale = value,
                _ => unreachable!("not a settable Real accessor: {accessor:?}"),
            }
        }
    }
}
