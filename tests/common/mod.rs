//! Shared by the integration tests and the benchmarks: the examples' synthetic emergency
//! brake-cylinder curves (MODEL.md §10, never part of the model) and small drivers.
#![allow(dead_code)]

use std::path::Path;
use std::sync::Arc;

use heavy_haul_train::config::{TrainConfig, VehicleKind};
use heavy_haul_train::model::{Model, ProfileSource};

/// The synthetic emergency application of MODEL.md §10: it starts at each locomotive (the
/// others after a radio delay) and travels along the brake pipe in both directions; at each
/// vehicle the pressure ramps to `first_fraction` of its maximum in `first_rise`, then to the
/// maximum in a further `second_rise`. SYNTHETIC: an example input, not a measurement.
#[derive(Debug, Clone, Copy)]
pub struct SyntheticBrake {
    pub wave_speed: f64,
    pub radio_delay: f64,
    pub first_fraction: f64,
    pub first_rise: f64,
    pub second_rise: f64,
    pub wagon_max: f64,
    pub loco_max: f64,
}

impl Default for SyntheticBrake {
    fn default() -> Self {
        SyntheticBrake {
            wave_speed: 250.0,
            radio_delay: 0.5,
            first_fraction: 0.4,
            first_rise: 1.5,
            second_rise: 10.0,
            wagon_max: 420e3,
            loco_max: 450e3,
        }
    }
}

impl SyntheticBrake {
    /// Start time of the application at each vehicle [s].
    pub fn start_times(&self, model: &Model) -> Vec<f64> {
        let pos = &model.train().initial_position;
        let locos = &model.config().locomotives;
        (0..pos.len())
            .map(|i| {
                locos
                    .iter()
                    .enumerate()
                    .map(|(k, &l)| {
                        let delay = if k == 0 { 0.0 } else { self.radio_delay };
                        delay + (pos[i] - pos[l]).abs() / self.wave_speed
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .collect()
    }

    /// Maximum pressure of each vehicle [Pa].
    pub fn maxima(&self, config: &TrainConfig) -> Vec<f64> {
        config
            .vehicles
            .iter()
            .map(|v| match v.kind {
                VehicleKind::Locomotive => self.loco_max,
                VehicleKind::Wagon => self.wagon_max,
            })
            .collect()
    }

    /// Pressure at time `t` of a vehicle whose application starts at `t0` [Pa].
    pub fn pressure(&self, t: f64, t0: f64, p_max: f64) -> f64 {
        let tau = t - t0;
        let p1 = self.first_fraction * p_max;
        if tau <= 0.0 {
            0.0
        } else if tau < self.first_rise {
            p1 * tau / self.first_rise
        } else if tau < self.first_rise + self.second_rise {
            p1 + (p_max - p1) * (tau - self.first_rise) / self.second_rise
        } else {
            p_max
        }
    }
}

/// The default formation, purely longitudinal (its focused vehicles switched off).
pub fn default_model() -> Model {
    let mut m = default_model_3d();
    m.parameters_mut().focus_enabled = false;
    m
}

/// The default formation with its focused vehicles' 3D models running.
pub fn default_model_3d() -> Model {
    use std::sync::OnceLock;
    static CONFIG: OnceLock<Arc<TrainConfig>> = OnceLock::new();
    let config = CONFIG
        .get_or_init(|| Arc::new(TrainConfig::load_default().expect("default formation loads")));
    let mut m = Model::new(config.clone());
    m.parameters_mut().focus_enabled = true;
    m
}

/// The six line conditions of MODEL.md §5: (name, grade before, grade after).
pub const LINE_CONDITIONS: [(&str, f64, f64); 6] = [
    ("level", 0.0, 0.0),
    ("convex", 0.004, -0.004),
    ("concave", -0.004, 0.004),
    ("ramp_up_4", 0.004, 0.004),
    ("ramp_down_4", -0.004, -0.004),
    ("ramp_down_12", -0.012, -0.012),
];

/// Sets the built-in profile of a line condition.
pub fn set_line(model: &mut Model, before: f64, after: f64) {
    let p = model.parameters_mut();
    p.profile_source = ProfileSource::BuiltIn;
    p.profile.grade_before = before;
    p.profile.grade_after = after;
}

/// Peaks of an emergency-braking run.
#[derive(Debug, Clone, Copy)]
pub struct RunSummary {
    pub max_tension: f64,
    pub max_tension_coupler: usize,
    pub max_compression: f64,
    pub max_compression_coupler: usize,
    pub stop_time: f64,
    pub stop_distance: f64,
}

/// Runs emergency braking with the synthetic curves, communication step `comm`, until the
/// train stops or `t_end`; `each_step` sees the model after every communication step.
pub fn run_emergency(
    model: &mut Model,
    brake: &SyntheticBrake,
    comm: f64,
    t_end: f64,
    mut each_step: impl FnMut(&Model),
) -> RunSummary {
    model.initialize(0.0);
    let starts = brake.start_times(model);
    let maxima = brake.maxima(model.config());
    let steps = (t_end / comm).round() as usize;
    let mut stop_time = f64::NAN;
    for k in 0..steps {
        let t = k as f64 * comm;
        // Pressure held over the step at its mid-point value (the examples feed the same way).
        let tm = t + 0.5 * comm;
        for i in 0..starts.len() {
            model.inputs_mut().bc_pressure[i] = brake.pressure(tm, starts[i], maxima[i]);
        }
        model.do_step(t, comm).expect("step succeeds");
        each_step(model);
        if model.stopped() {
            stop_time = model.time();
            break;
        }
    }
    let (max_tension, jt) = model.max_tension();
    let (max_compression, jc) = model.max_compression();
    RunSummary {
        max_tension,
        max_tension_coupler: jt + 1,
        max_compression,
        max_compression_coupler: jc + 1,
        stop_time,
        stop_distance: model.data().train.displacement[0],
    }
}

/// A model of an ad-hoc formation of the shipped vehicle types, e.g. `[("C80_loaded", 2)]`.
pub fn model_of(groups: &[(&str, usize)]) -> Model {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let mut text = String::from("name = \"test\"\n");
    for (t, n) in groups {
        text.push_str(&format!("[[vehicles]]\ntype = \"{t}\"\ncount = {n}\n"));
    }
    let path = std::env::temp_dir().join(format!(
        "hht-formation-{}-{}.toml",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::write(&path, text).unwrap();
    let dir = heavy_haul_train::config::default_resource_dir();
    let config = TrainConfig::load(&dir, &path).expect("test formation loads");
    let _ = std::fs::remove_file(&path);
    Model::new(Arc::new(config))
}

/// The default formation with only `vehicles` (1-based) as focused 3D models, running; an
/// empty list gives the purely longitudinal train.
pub fn default_with_focus(vehicles: &[usize]) -> Model {
    focus_model_in(&heavy_haul_train::config::default_resource_dir(), vehicles)
}

/// [`default_with_focus`] with the resources in `dir`.
fn focus_model_in(dir: &Path, vehicles: &[usize]) -> Model {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let text = std::fs::read_to_string(dir.join("formations/combined_2x10kt.toml")).unwrap();
    let list = vehicles
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    let text = text.replace(
        "vehicles = [107, 106, 108, 169]",
        &format!("vehicles = [{list}]"),
    );
    let text = if vehicles.is_empty() {
        text.split("\n[focus]").next().unwrap().to_string()
    } else {
        text
    };
    let path = std::env::temp_dir().join(format!(
        "hht-focus-{}-{}.toml",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::write(&path, text).unwrap();
    let config = TrainConfig::load(dir, &path).expect("focus formation loads");
    let _ = std::fs::remove_file(&path);
    let mut m = Model::new(Arc::new(config));
    m.parameters_mut().focus_enabled = !vehicles.is_empty();
    m
}

/// [`default_with_focus`] on a copy of the resources in which `edit` has changed the file at
/// `file` (a path below `resources/`): e.g. the track table's lateral step ratio.
pub fn default_with_focus_edited(
    vehicles: &[usize],
    file: &str,
    edit: impl Fn(String) -> String,
) -> Model {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let source = heavy_haul_train::config::default_resource_dir();
    let copy = std::env::temp_dir().join(format!(
        "hht-resources-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    copy_tree(&source, &copy);
    let target = copy.join(file);
    let text = std::fs::read_to_string(&target).expect("the file to edit");
    let edited = edit(text.clone());
    assert!(edited != text, "the edit leaves {file} as it was");
    std::fs::write(&target, edited).unwrap();
    let m = focus_model_in(&copy, vehicles);
    let _ = std::fs::remove_dir_all(&copy);
    m
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

/// The largest magnitude in `values`, infinite if any value is not finite (a blown-up
/// integration).
pub fn largest_magnitude(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |a, v| {
        if v.is_finite() {
            a.max(v.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Adaptive Simpson quadrature of `f` over [a, b] to absolute tolerance `tol`.
pub fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    fn simpson(f: &dyn Fn(f64) -> f64, a: f64, fa: f64, b: f64, fb: f64) -> (f64, f64, f64) {
        let m = 0.5 * (a + b);
        let fm = f(m);
        (m, fm, (b - a) / 6.0 * (fa + 4.0 * fm + fb))
    }
    #[allow(clippy::too_many_arguments)]
    fn recurse(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        fa: f64,
        b: f64,
        fb: f64,
        whole: f64,
        m: f64,
        fm: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let (lm, flm, left) = simpson(f, a, fa, m, fm);
        let (rm, frm, right) = simpson(f, m, fm, b, fb);
        let delta = left + right - whole;
        if depth == 0 || delta.abs() <= 15.0 * tol {
            return left + right + delta / 15.0;
        }
        recurse(f, a, fa, m, fm, left, lm, flm, tol / 2.0, depth - 1)
            + recurse(f, m, fm, b, fb, right, rm, frm, tol / 2.0, depth - 1)
    }
    let (fa, fb) = (f(a), f(b));
    let (m, fm, whole) = simpson(f, a, fa, b, fb);
    recurse(f, a, fa, b, fb, whole, m, fm, tol, 50)
}

/// A model of `count` copies of a wagon type made for a test: the loaded C80 with its draft
/// gear replaced by `gear_toml` (a draft-gear file named "TEST") and no running resistance, in
/// a temporary copy of the resources.
pub fn model_with_gear(gear_toml: &str, count: usize) -> Model {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let src = heavy_haul_train::config::default_resource_dir();
    let dir = std::env::temp_dir().join(format!(
        "hht-resources-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::create_dir_all(dir.join("vehicles")).unwrap();
    std::fs::create_dir_all(dir.join("draft_gears")).unwrap();
    std::fs::copy(src.join("couplers.toml"), dir.join("couplers.toml")).unwrap();
    std::fs::write(dir.join("draft_gears").join("TEST.toml"), gear_toml).unwrap();
    let wagon = std::fs::read_to_string(src.join("vehicles").join("C80_loaded.toml")).unwrap();
    let wagon = wagon
        .replace("name = \"C80_loaded\"", "name = \"TEST_WAGON\"")
        .replace("draft_gear = \"MT-2\"", "draft_gear = \"TEST\"")
        .replace("a = 0.92", "a = 0.0")
        .replace("b = 0.0048", "b = 0.0")
        .replace("c = 0.000125", "c = 0.0");
    std::fs::write(dir.join("vehicles").join("TEST_WAGON.toml"), wagon).unwrap();
    let formation = dir.join("formation.toml");
    std::fs::write(
        &formation,
        format!("name = \"test\"\n[[vehicles]]\ntype = \"TEST_WAGON\"\ncount = {count}\n"),
    )
    .unwrap();
    let config = TrainConfig::load(&dir, &formation).expect("test resources load");
    let _ = std::fs::remove_dir_all(&dir);
    Model::new(Arc::new(config))
}

/// Lowest natural frequency of the smeared track at zero wavenumber (where the infinite rail's
/// receptance has its low-frequency peak): rail m, sleepers M_s/a and ballast M_b/a per metre,
/// chained by k_p/a, k_b/a and k_f/a; the three-mass chain's lowest eigenvalue by bisection on
/// the characteristic determinant. [Hz]
pub fn layered_cut_on(p: &heavy_haul_train::track::TrackParams) -> f64 {
    use std::f64::consts::PI;
    let a = p.sleeper.spacing;
    let (m1, m2, m3) = (
        p.rail.mass_per_length,
        p.sleeper.half_mass / a,
        p.ballast.mass / a,
    );
    let (k1, k2, k3) = (
        p.pad.stiffness / a,
        p.ballast.stiffness / a,
        p.subgrade.stiffness / a,
    );
    let det = |w2: f64| {
        let (a11, a22, a33) = (k1 - m1 * w2, k1 + k2 - m2 * w2, k2 + k3 - m3 * w2);
        a11 * (a22 * a33 - k2 * k2) - k1 * k1 * a33
    };
    let (mut lo, mut hi) = (0.0, (2.0 * PI * 100.0).powi(2));
    assert!(det(lo) * det(hi) < 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if det(lo) * det(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (0.5 * (lo + hi)).sqrt() / (2.0 * PI)
}

/// The rails under the focused vehicles of the default formation (its `[focus.rails]`), with
/// their gauge grid (the tables the train's focused vehicles run on).
pub fn formation_rails() -> heavy_haul_train::vehicle::assembly::RailSetting {
    use heavy_haul_train::config::{default_resource_dir, FormationFile, DEFAULT_FORMATION_FILE};
    let path = default_resource_dir()
        .join("formations")
        .join(DEFAULT_FORMATION_FILE);
    let text = std::fs::read_to_string(&path).expect("the default formation file");
    let formation: FormationFile = toml::from_str(&text).expect("the default formation parses");
    formation
        .focus
        .expect("the default formation focuses vehicles")
        .rails
}

/// The rails of [`formation_rails`] on the nominal gauge only (the stand-alone vehicle tests
/// and studies on a track without gauge irregularity).
pub fn nominal_gauge_rails() -> heavy_haul_train::vehicle::assembly::RailSetting {
    heavy_haul_train::vehicle::assembly::RailSetting {
        gauge_widenings: Vec::new(),
        ..formation_rails()
    }
}

/// The coupler table and the contact tables of a wheel (profile, back-to-back [m], radius [m])
/// on the nominal-gauge rails: what a stand-alone vehicle is assembled with.
fn stand_alone_parts(
    profile: &str,
    back_to_back: f64,
    radius: f64,
    static_wheel_load: f64,
) -> (
    heavy_haul_train::vehicle::CouplerParams3d,
    std::sync::Arc<heavy_haul_train::vehicle::contact::ContactGeometry>,
) {
    stand_alone_parts_on(
        profile,
        back_to_back,
        radius,
        static_wheel_load,
        &nominal_gauge_rails(),
    )
}

/// [`stand_alone_parts`] on the rails `rails`.
fn stand_alone_parts_on(
    profile: &str,
    back_to_back: f64,
    radius: f64,
    static_wheel_load: f64,
    rails: &heavy_haul_train::vehicle::assembly::RailSetting,
) -> (
    heavy_haul_train::vehicle::CouplerParams3d,
    std::sync::Arc<heavy_haul_train::vehicle::contact::ContactGeometry>,
) {
    use heavy_haul_train::config::default_resource_dir;
    let dir = default_resource_dir();
    let couplers =
        heavy_haul_train::vehicle::CouplerParams3d::load(&dir.join("vehicles_3d/couplers_3d.toml"))
            .expect("the coupler table");
    let geometry = heavy_haul_train::vehicle::assembly::contact_geometry(
        &dir,
        profile,
        back_to_back,
        radius,
        static_wheel_load,
        rails,
    )
    .expect("the contact tables");
    (couplers, geometry)
}

/// A stand-alone vehicle's multibody system, settled in its static equilibrium on level track.
fn settled_alone(
    a: heavy_haul_train::vehicle::assembly::Assembly,
) -> heavy_haul_train::vehicle::multibody::Multibody {
    use heavy_haul_train::vehicle::multibody::Multibody;
    let mut mb = Multibody::new(a.bodies, a.elements, a.wheelsets, a.internal_couplers);
    mb.settle(a.guess).expect("the vehicle settles");
    mb
}

/// The C80 of table `wagon` alone on the nominal-gauge rails, friction 0.3, settled in its
/// static equilibrium on level track.
pub fn settled_c80(
    wagon: &heavy_haul_train::vehicle::WagonK6,
) -> heavy_haul_train::vehicle::multibody::Multibody {
    settled_c80_on(wagon, &nominal_gauge_rails())
}

/// The C80 of table `wagon` alone on the default formation's rails with their gauge grid
/// (so that it can run over the gauge irregularity too), friction 0.3, settled at rest.
#[allow(dead_code)]
pub fn settled_c80_on_gauge_grid(
    wagon: &heavy_haul_train::vehicle::WagonK6,
) -> heavy_haul_train::vehicle::multibody::Multibody {
    settled_c80_on(wagon, &formation_rails())
}

/// The C80 of table `wagon` alone on `rails`, friction 0.3, settled at rest.
fn settled_c80_on(
    wagon: &heavy_haul_train::vehicle::WagonK6,
    rails: &heavy_haul_train::vehicle::assembly::RailSetting,
) -> heavy_haul_train::vehicle::multibody::Multibody {
    use heavy_haul_train::vehicle::assembly::ContactSetting;
    let w = &wagon.wheel;
    let (couplers, geometry) = stand_alone_parts_on(
        &w.profile,
        w.back_to_back,
        wagon.geometry.wheel_radius,
        wagon.static_wheel_load(),
        rails,
    );
    settled_alone(heavy_haul_train::vehicle::c80::c80(
        wagon,
        &couplers,
        geometry,
        &ContactSetting { friction: 0.3 },
    ))
}

/// The HXD1 locomotive (both sections) of table `section` alone on the nominal-gauge rails,
/// friction 0.3, settled in its static equilibrium on level track.
pub fn settled_hxd1(
    section: &heavy_haul_train::vehicle::LocomotiveSection,
) -> heavy_haul_train::vehicle::multibody::Multibody {
    use heavy_haul_train::vehicle::assembly::ContactSetting;
    let w = &section.wheel;
    let (couplers, geometry) = stand_alone_parts(
        &w.profile,
        w.back_to_back,
        section.geometry.wheel_radius,
        section.static_wheel_load(),
    );
    settled_alone(heavy_haul_train::vehicle::hxd1::hxd1(
        section,
        &couplers,
        geometry,
        &ContactSetting { friction: 0.3 },
    ))
}

/// Which irregularity components a stand-alone vehicle runs over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Irregularities {
    /// The alignment alone (the centre line shifted and turned).
    Alignment,
    /// All four components (the vehicle's contact tables need a gauge grid:
    /// [`settled_c80_on_gauge_grid`]).
    All,
    /// Alignment, vertical profile and cross-level (for contact tables without a gauge grid).
    AllButGauge,
    /// The vertical profile alone (both rails alike).
    Vertical,
    /// The cross-level alone (the rail plane rolled by it).
    CrossLevel,
}

/// Puts every wheelset of a stand-alone vehicle running at `v` [m/s] on the irregular track at
/// time `t` [s]: wheelset w at ground position `start + v·t + offsets[w]`, the irregularities
/// faded in over the first 50 m. Returns the largest centre-line offset [m].
#[allow(dead_code)]
pub fn follow_irregular_track(
    mb: &mut heavy_haul_train::vehicle::multibody::Multibody,
    track: &heavy_haul_train::track::irregularity::TrackIrregularity,
    which: Irregularities,
    offsets: &[f64],
    start: f64,
    v: f64,
    t: f64,
) -> f64 {
    use heavy_haul_train::vehicle::multibody::CentreLine;
    let fade = ((v * t) / 50.0).min(1.0);
    let mut largest = 0.0f64;
    for (w, dx) in offsets.iter().enumerate() {
        let x = start + v * t + dx;
        // [alignment, vertical profile, cross-level, gauge] at x.
        let at = |x: f64| {
            let i = track.at(x);
            match which {
                Irregularities::All => [i.alignment, i.vertical, i.cross_level, i.gauge],
                Irregularities::AllButGauge => [i.alignment, i.vertical, i.cross_level, 0.0],
                Irregularities::Alignment => [i.alignment, 0.0, 0.0, 0.0],
                Irregularities::Vertical => [0.0, i.vertical, 0.0, 0.0],
                Irregularities::CrossLevel => [0.0, 0.0, i.cross_level, 0.0],
            }
        };
        let d = 0.05;
        let (here, ahead, behind) = (at(x), at(x + d), at(x - d));
        let rate = |k: usize| v * fade * (ahead[k] - behind[k]) / (2.0 * d);
        let rails = &mut mb.rails[w];
        // Both rails lifted by the vertical profile; the cross-level rolls their plane.
        rails.displacement = [-fade * here[1]; 2];
        rails.velocity = [-rate(1); 2];
        rails.gauge_widening = fade * here[3];
        let offset = fade * here[0];
        let rate = rate(0);
        mb.track_shift[w] = CentreLine {
            offset,
            rate,
            heading: rate / v,
            cross_level: fade * here[2],
        };
        largest = largest.max(offset.abs());
    }
    largest
}
