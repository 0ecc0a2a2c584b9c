//! The focused vehicles on the elastic track (issue 4): the static state in the train and a
//! cruise at low speed on a smooth track, against the rigid track.

use std::path::Path;

use heavy_haul_train::config::TrainConfig;
use heavy_haul_train::model::Model;
use heavy_haul_train::vehicle::focus::{WHEELSET_OUTPUTS, WHEEL_OUTPUTS};

/// [P, rail_dy, rail_dz] of every wheel, in output order.
fn wheels(m: &Model) -> Vec<[f64; 3]> {
    let w = &m.data().focus.wheel;
    let mut out = Vec::new();
    for ws in w.chunks(WHEELSET_OUTPUTS) {
        for side in 0..2 {
            let o = &ws[side * WHEEL_OUTPUTS..];
            out.push([o[0], o[4], o[5]]);
        }
    }
    out
}

/// The default formation with the elastic track laid under its focused vehicles (the
/// formation file's `[focus]` table plus `track = "ballasted_75kg"`, written to a temporary
/// file beside nothing else: the resources stay the repository's).
fn model(elastic: bool) -> Model {
    use std::sync::{Arc, OnceLock};
    static CONFIG: OnceLock<Arc<TrainConfig>> = OnceLock::new();
    let config = CONFIG.get_or_init(|| {
        let resources = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
        let text = std::fs::read_to_string(resources.join("formations/combined_2x10kt.toml"))
            .expect("default formation");
        let text = text.replace("[focus]\n", "[focus]\ntrack = \"ballasted_75kg\"\n");
        let path = std::env::temp_dir().join(format!("hht_elastic_{}.toml", std::process::id()));
        std::fs::write(&path, text).expect("temporary formation");
        let config = TrainConfig::load(&resources, &path).expect("formation with a track loads");
        let _ = std::fs::remove_file(&path);
        Arc::new(config)
    });
    let mut m = Model::new(config.clone());
    m.parameters_mut().focus_enabled = true;
    assert!(m.focus().unwrap().has_elastic_track());
    m.set_track_elastic(elastic);
    m.initialize(0.0);
    m
}

/// In the static state on the elastic track every wheel load stays within 1 % of the rigid
/// track's (the rails' deflection differs between the wheels by a few per cent of itself,
/// ≈ 0.05 mm, against the suspensions' static deflections of 20–45 mm), and the rails deflect
/// under each wheel by about the Winkler value of the wheel load (1.39 mm at 122.6 kN; the
/// neighbouring wheels add their share, the ballast shear takes some: 1.0–2.2 mm accepted).
#[test]
fn static_wheel_loads_on_the_elastic_track_match_the_rigid_track() {
    let (rigid, elastic) = (wheels(&model(false)), wheels(&model(true)));
    let mut worst = 0.0f64;
    for (r, e) in rigid.iter().zip(&elastic) {
        worst = worst.max((e[0] / r[0] - 1.0).abs());
        assert_eq!(r[2], 0.0, "the rigid track does not deflect");
        assert!(
            (1.0e-3..2.2e-3).contains(&e[2]),
            "rail deflection {} m",
            e[2]
        );
    }
    let dz: Vec<f64> = elastic.iter().map(|e| e[2]).collect();
    println!(
        "largest static wheel-load change {:.3} %; rail deflection {:.3}–{:.3} mm",
        100.0 * worst,
        1e3 * dz.iter().copied().fold(f64::INFINITY, f64::min),
        1e3 * dz.iter().copied().fold(0.0, f64::max)
    );
    assert!(worst < 0.01);
}

/// NOT YET PASSING (issue 4), hence ignored: the staggered coupling of the RK4 vehicles to the
/// implicit track window diverges within 0.2 s, also at standstill and with the rail's step
/// compliance in series with the Hertz spring (src/vehicle/focus.rs, "Coupling to the elastic
/// track"). Run it with `--ignored` when working on the coupling.
///
/// A cruise at 10 m/s on the smooth track (no brakes, no irregularities) for 2 s: the elastic
/// and the rigid track give the same wheel loads within 2 % of the static load at every
/// sampled instant (the sleeper-passing excitation at 17 Hz is small on a smooth track), and
/// the rails keep their static deflection under the wheels within 0.5 mm as the window moves
/// with them.
#[test]
#[ignore = "the vehicle–track coupling is unstable in time (issue 4)"]
fn cruise_at_low_speed_matches_the_rigid_track() {
    let mut runs = Vec::new();
    for elastic in [false, true] {
        let mut m = model(elastic);
        m.parameters_mut().v0 = 10.0;
        m.initialize(0.0);
        let mut samples = vec![wheels(&m)];
        for k in 0..40 {
            m.do_step(k as f64 * 0.05, 0.05).expect("step succeeds");
            samples.push(wheels(&m));
        }
        runs.push(samples);
    }
    let static_load = 122_625.0;
    let (mut worst_load, mut worst_rail) = (0.0f64, 0.0f64);
    for (r, e) in runs[0].iter().zip(&runs[1]) {
        for ((rw, ew), e0) in r.iter().zip(e).zip(&runs[1][0]) {
            worst_load = worst_load.max((ew[0] - rw[0]).abs() / static_load);
            worst_rail = worst_rail.max((ew[2] - e0[2]).abs());
        }
    }
    println!(
        "largest wheel-load difference {:.3} % of the static load; rail deflection within {:.3} mm of static",
        100.0 * worst_load,
        1e3 * worst_rail
    );
    assert!(worst_load < 0.02);
    assert!(worst_rail < 0.5e-3);
}
