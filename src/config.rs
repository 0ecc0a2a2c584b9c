//! Loading the train's structural data from the resource files: the formation, the vehicle types,
//! the draft gears and the coupler-connection constants. Everything here is read once, at
//! instantiation; the physics modules receive plain, validated numbers.

use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

use crate::coupler::{ConnectionCurve, GearCurve};

/// An error in a resource file, naming the file and the field.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    pub message: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ConfigError {}

fn err(message: impl Into<String>) -> ConfigError {
    ConfigError {
        message: message.into(),
    }
}

/// One group of identical vehicles in a formation file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleGroup {
    /// Vehicle type: a file `resources/vehicles/<type>.toml`.
    #[serde(rename = "type")]
    pub vehicle_type: String,
    /// Number of consecutive vehicles of this type (≥ 1).
    pub count: usize,
}

#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct FormationBrake {
    /// Vehicle indices (1-based) of the brake-pressure measuring stations.
    #[serde(default)]
    pub stations: Vec<usize>,
}

#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct FormationDefaults {
    /// Initial speed of the train [m/s].
    pub v0: Option<f64>,
}

/// A formation file: which vehicles, in which order.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormationFile {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub vehicles: Vec<VehicleGroup>,
    #[serde(default)]
    pub brake: FormationBrake,
    #[serde(default)]
    pub defaults: FormationDefaults,
    /// The focused vehicles (3D models), if any.
    #[serde(default)]
    pub focus: Option<crate::vehicle::focus::FocusSection>,
}

/// Brake rigging of one vehicle type (MODEL.md §2).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BrakeRigging {
    /// Brake cylinder area A_cyl [m²].
    pub cylinder_area: f64,
    /// Rigging ratio times efficiency n_rig·η [-].
    pub rigging_ratio: f64,
    /// Number of brake shoes of the vehicle [-].
    pub shoes: u32,
}

/// Davis-type running resistance w₀ = a + b·v + c·v² in N per kN of weight, v in km/h.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ResistanceCoefficients {
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

/// Traction limits of a locomotive [N].
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TractionLimits {
    pub max_traction: f64,
    pub max_dynamic_brake: f64,
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum VehicleKind {
    Wagon,
    Locomotive,
}

/// A vehicle type file (`resources/vehicles/*.toml`): the longitudinal data of one vehicle.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleType {
    pub name: String,
    pub kind: VehicleKind,
    /// Mass [kg].
    pub mass: f64,
    /// Equivalent rotating mass as a fraction of `mass`, in the inertia term only [-].
    pub rotating_mass_fraction: f64,
    /// Length over couplers [m].
    pub length: f64,
    pub axles: u32,
    /// Wheel diameter [m].
    pub wheel_diameter: f64,
    /// Draft gear at each end: a file `resources/draft_gears/<name>.toml`.
    pub draft_gear: String,
    pub brake: BrakeRigging,
    pub resistance: ResistanceCoefficients,
    pub traction: Option<TractionLimits>,
}

/// `resources/couplers.toml`: the constants shared by every coupler connection (MODEL.md §3).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ConnectionConstants {
    /// Total free slack f_c of one connection [m].
    pub slack: f64,
    /// Chassis stiffness K_s past full gear stroke [N/m].
    pub chassis_stiffness: f64,
    /// Switching speed v_f between loading and unloading curves [m/s].
    pub switching_speed: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GearFile {
    name: String,
    #[serde(default)]
    #[allow(dead_code)]
    source: String,
    stroke: f64,
    loading: GearLoading,
    unloading: GearUnloading,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GearLoading {
    stroke: Vec<f64>,
    force: Vec<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GearUnloading {
    loading_fraction: f64,
}

/// The whole structural description of one train, validated and ready for the model.
#[derive(Debug, Clone)]
pub struct TrainConfig {
    pub formation: FormationFile,
    /// The vehicle type of each vehicle, from the head.
    pub vehicles: Vec<VehicleType>,
    /// The composite force law of each connection j (between vehicles j and j+1).
    pub connections: Vec<ConnectionCurve>,
    /// Index into `connection_kinds` of each connection, to tell the connection kinds apart.
    pub connection_kind: Vec<usize>,
    /// Distinct connection kinds, named "front gear + rear gear".
    pub connection_kinds: Vec<String>,
    pub connection_constants: ConnectionConstants,
    /// Indices (0-based) of the locomotives, in train order.
    pub locomotives: Vec<usize>,
    /// Indices (0-based) of the brake measuring stations.
    pub stations: Vec<usize>,
    /// Text of every file read, in order, for the content-derived guid.
    pub source_text: String,
    /// The focused vehicles' 3D models in their static equilibrium (None without a `[focus]`
    /// table): built once per formation, cloned by every model instance.
    pub focus: Option<std::sync::Arc<crate::vehicle::focus::FocusedTrain>>,
    /// The built-in air brake's parameters (`brake/air_brake.toml`; None if the resources have
    /// none).
    pub air_brake: Option<crate::brake::air::AirBrakeParams>,
}

fn read_text(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|e| {
        err(format!(
            "cannot read resource file '{}': {e}",
            path.display()
        ))
    })
}

fn parse_toml<T: for<'de> Deserialize<'de>>(path: &Path, text: &str) -> Result<T, ConfigError> {
    toml::from_str(text).map_err(|e| err(format!("in '{}': {e}", path.display())))
}

/// Reads and parses a TOML resource file; the error names the file (and, from the parser, the
/// line and field). Every subsystem's table loader starts here.
pub fn load_toml<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, ConfigError> {
    parse_toml(path, &read_text(path)?)
}

fn check_positive(file: &Path, field: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(err(format!(
            "in '{}': field '{field}' must be a positive finite number, got {value}",
            file.display()
        )))
    }
}

fn check_non_negative(file: &Path, field: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(err(format!(
            "in '{}': field '{field}' must be a non-negative finite number, got {value}",
            file.display()
        )))
    }
}

impl VehicleType {
    fn validate(&self, file: &Path) -> Result<(), ConfigError> {
        check_positive(file, "mass", self.mass)?;
        check_non_negative(file, "rotating_mass_fraction", self.rotating_mass_fraction)?;
        check_positive(file, "length", self.length)?;
        check_positive(file, "wheel_diameter", self.wheel_diameter)?;
        check_non_negative(file, "brake.cylinder_area", self.brake.cylinder_area)?;
        check_non_negative(file, "brake.rigging_ratio", self.brake.rigging_ratio)?;
        if self.brake.shoes == 0 && self.brake.cylinder_area > 0.0 {
            return Err(err(format!(
                "in '{}': field 'brake.shoes' must be at least 1 for a braked vehicle, got 0",
                file.display()
            )));
        }
        check_non_negative(file, "resistance.a", self.resistance.a)?;
        check_non_negative(file, "resistance.b", self.resistance.b)?;
        check_non_negative(file, "resistance.c", self.resistance.c)?;
        if let Some(t) = self.traction {
            check_non_negative(file, "traction.max_traction", t.max_traction)?;
            check_non_negative(file, "traction.max_dynamic_brake", t.max_dynamic_brake)?;
        }
        if self.kind == VehicleKind::Locomotive && self.traction.is_none() {
            return Err(err(format!(
                "in '{}': a locomotive needs a [traction] table (max_traction, max_dynamic_brake)",
                file.display()
            )));
        }
        Ok(())
    }
}

impl ConnectionConstants {
    pub fn validate(&self, file: &Path) -> Result<(), ConfigError> {
        check_non_negative(file, "slack", self.slack)?;
        check_positive(file, "chassis_stiffness", self.chassis_stiffness)?;
        check_positive(file, "switching_speed", self.switching_speed)?;
        Ok(())
    }
}

fn load_gear(dir: &Path, name: &str, text_log: &mut String) -> Result<GearCurve, ConfigError> {
    let path = dir.join("draft_gears").join(format!("{name}.toml"));
    let text = read_text(&path)?;
    text_log.push_str(&text);
    let file: GearFile = parse_toml(&path, &text)?;
    if file.name != name {
        return Err(err(format!(
            "in '{}': field 'name' is '{}' but the file is named for '{name}'",
            path.display(),
            file.name
        )));
    }
    GearCurve::new(
        file.stroke,
        &file.loading.stroke,
        &file.loading.force,
        file.unloading.loading_fraction,
    )
    .map_err(|m| err(format!("in '{}': {m}", path.display())))
}

impl TrainConfig {
    /// Loads a formation file and everything it refers to from the resource directory `dir`
    /// (which holds `vehicles/`, `draft_gears/` and `couplers.toml`).
    pub fn load(dir: &Path, formation_path: &Path) -> Result<TrainConfig, ConfigError> {
        Self::load_with(dir, formation_path, true)
    }

    /// [`load`](Self::load) without building the focused vehicles' 3D models (their contact
    /// tables take seconds): for a model that never runs them, the brake system alone. The
    /// `[focus]` table is still read and checked as TOML; `focus` is `None`.
    pub fn load_without_focus(
        dir: &Path,
        formation_path: &Path,
    ) -> Result<TrainConfig, ConfigError> {
        Self::load_with(dir, formation_path, false)
    }

    fn load_with(
        dir: &Path,
        formation_path: &Path,
        build_focus: bool,
    ) -> Result<TrainConfig, ConfigError> {
        let mut source_text = String::new();
        let ftext = read_text(formation_path)?;
        source_text.push_str(&ftext);
        let formation: FormationFile = parse_toml(formation_path, &ftext)?;

        let coupler_path = dir.join("couplers.toml");
        let ctext = read_text(&coupler_path)?;
        source_text.push_str(&ctext);
        let connection_constants: ConnectionConstants = parse_toml(&coupler_path, &ctext)?;
        connection_constants.validate(&coupler_path)?;

        let mut types: Vec<VehicleType> = Vec::new();
        let mut vehicles = Vec::new();
        for (g, group) in formation.vehicles.iter().enumerate() {
            if group.count == 0 {
                return Err(err(format!(
                    "in '{}': vehicles[{}].count must be at least 1, got 0",
                    formation_path.display(),
                    g + 1
                )));
            }
            let known = types.iter().position(|t| t.name == group.vehicle_type);
            let vt = match known {
                Some(k) => types[k].clone(),
                None => {
                    let path = vehicle_type_path(dir, &group.vehicle_type);
                    let text = read_text(&path)?;
                    source_text.push_str(&text);
                    let vt: VehicleType = parse_toml(&path, &text)?;
                    if vt.name != group.vehicle_type {
                        return Err(err(format!(
                            "in '{}': field 'name' is '{}' but the formation asks for '{}'",
                            path.display(),
                            vt.name,
                            group.vehicle_type
                        )));
                    }
                    vt.validate(&path)?;
                    types.push(vt.clone());
                    vt
                }
            };
            vehicles.extend(std::iter::repeat_n(vt, group.count));
        }
        if vehicles.is_empty() {
            return Err(err(format!(
                "in '{}': the formation has no vehicles",
                formation_path.display()
            )));
        }

        let mut gears: Vec<(String, GearCurve)> = Vec::new();
        let mut connections = Vec::new();
        let mut connection_kind = Vec::new();
        let mut connection_kinds: Vec<String> = Vec::new();
        for pair in vehicles.windows(2) {
            let (front, rear) = (&pair[0].draft_gear, &pair[1].draft_gear);
            for name in [front, rear] {
                if !gears.iter().any(|(n, _)| n == name) {
                    let g = load_gear(dir, name, &mut source_text)?;
                    gears.push((name.clone(), g));
                }
            }
            let gear = |n: &str| gears.iter().find(|(k, _)| k == n).map(|(_, g)| g.clone());
            let (gf, gr) = (gear(front).unwrap(), gear(rear).unwrap());
            let kind_name = format!("{front} + {rear}");
            let kind = match connection_kinds.iter().position(|k| *k == kind_name) {
                Some(k) => k,
                None => {
                    connection_kinds.push(kind_name);
                    connection_kinds.len() - 1
                }
            };
            connection_kind.push(kind);
            connections.push(ConnectionCurve::in_series(&[gf, gr]));
        }

        let locomotives = vehicles
            .iter()
            .enumerate()
            .filter(|(_, v)| v.kind == VehicleKind::Locomotive)
            .map(|(i, _)| i)
            .collect();
        let mut stations = Vec::new();
        for (k, &s) in formation.brake.stations.iter().enumerate() {
            if s == 0 || s > vehicles.len() {
                return Err(err(format!(
                    "in '{}': brake.stations[{}] = {s} is not a vehicle index (1..={})",
                    formation_path.display(),
                    k + 1,
                    vehicles.len()
                )));
            }
            if k > 0 && s <= formation.brake.stations[k - 1] {
                return Err(err(format!(
                    "in '{}': brake.stations must increase along the train, but station {} (vehicle {s}) follows vehicle {}",
                    formation_path.display(),
                    k + 1,
                    formation.brake.stations[k - 1]
                )));
            }
            stations.push(s - 1);
        }
        if let Some(v0) = formation.defaults.v0 {
            check_non_negative(formation_path, "defaults.v0", v0)?;
        }

        let focus = match formation.focus.as_ref().filter(|_| build_focus) {
            Some(section) => {
                let types: Vec<String> = vehicles
                    .iter()
                    .map(|v: &VehicleType| v.name.clone())
                    .collect();
                let lengths: Vec<f64> = vehicles.iter().map(|v: &VehicleType| v.length).collect();
                let built = crate::vehicle::focus::FocusedTrain::build_shared(
                    dir, section, &types, &lengths,
                )
                .map_err(|e| err(format!("in '{}': {}", formation_path.display(), e.message)))?;
                Some(built)
            }
            None => None,
        };
        // The built-in air brake's parameters, where the resources carry them (the shipped
        // tree and the FMU do; a resource set without `brake/` has no air brake, and
        // brake.source = 3 does not exist for it).
        let air_path = dir
            .join("brake")
            .join(crate::brake::air::params::DEFAULT_PARAMS_FILE);
        let air_brake = if air_path.is_file() {
            source_text.push_str(&read_text(&air_path)?);
            let p = crate::brake::air::AirBrakeParams::load(&air_path)?;
            // The FMU shows the seed as the Integer parameter air.scatter_seed.
            let seed = p.wagon_valve.switch_seed;
            if seed > i32::MAX as u64 {
                return Err(err(format!(
                    "in '{}': wagon_valve.switch_seed = {seed} is above {}, the largest value of the FMU's Integer parameter air.scatter_seed",
                    air_path.display(),
                    i32::MAX
                )));
            }
            Some(p)
        } else {
            None
        };
        Ok(TrainConfig {
            air_brake,
            focus,
            formation,
            vehicles,
            connections,
            connection_kind,
            connection_kinds,
            connection_constants,
            locomotives,
            stations,
            source_text,
        })
    }

    /// The default formation shipped in the source tree's `resources/` (for tests and benches).
    pub fn load_default() -> Result<TrainConfig, ConfigError> {
        let dir = default_resource_dir();
        TrainConfig::load(&dir, &dir.join("formations").join(DEFAULT_FORMATION_FILE))
    }

    pub fn vehicle_count(&self) -> usize {
        self.vehicles.len()
    }

    pub fn coupler_count(&self) -> usize {
        self.vehicles.len() - 1
    }

    /// A hash of every resource file read: two configurations with the same fingerprint are
    /// the same train.
    pub fn fingerprint(&self) -> u64 {
        crate::hash::fnv1a_64(self.source_text.as_bytes())
    }

    /// Total length of the train over couplers [m].
    pub fn train_length(&self) -> f64 {
        self.vehicles.iter().map(|v| v.length).sum()
    }
}

fn vehicle_type_path(dir: &Path, name: &str) -> PathBuf {
    dir.join("vehicles").join(format!("{name}.toml"))
}

/// File name of the default formation under `resources/formations/`.
pub const DEFAULT_FORMATION_FILE: &str = "combined_2x10kt.toml";

/// Name of the formation file inside an FMU's `resources/` (the build tool copies the chosen
/// formation there).
pub const FMU_FORMATION_FILE: &str = "formation.toml";

/// `resources/` of the source tree.
pub fn default_resource_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")
}
