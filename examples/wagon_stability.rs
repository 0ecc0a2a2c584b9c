//! Study aid: the loaded C80 alone on straight rigid track, started with every wheelset 3 mm off
//! centre, at a sweep of speeds: prints the leading wheelset's lateral amplitude over each second,
//! so that a decaying (stable) motion is told from a limit cycle (hunting), its frequency and the
//! car body's amplitude. With `--alignment` it instead runs at the first speed over the FRA
//! class-6 alignment alone (rigid track, 50 m run-in) and prints each second's largest Q/P,
//! ΔP/P̄ and wheelset offset from the centre line.
//!
//! `cargo run --release --example wagon_stability -- [--alignment] [SPEED ...]
//! [section.key=value ...]` (m/s, default 10 to 35; each override replaces one number of the
//! wagon's table, e.g. `adapter_pad.kx=7.2e6`)
use heavy_haul_train::config::default_resource_dir;
use heavy_haul_train::vehicle::assembly::{contact_geometry, ContactSetting, RailSetting};
use heavy_haul_train::vehicle::c80::{c80, WHEELSETS};
use heavy_haul_train::vehicle::multibody::{CentreLine, FrameInputs, Multibody, MultibodyState, Y};
use heavy_haul_train::vehicle::{CouplerParams3d, WagonK6};

/// The wagon's table with `section.key=value` overrides applied (a study of one parameter).
fn wagon_table(overrides: &[String]) -> WagonK6 {
    let path = default_resource_dir().join("vehicles_3d/C80_K6_loaded.toml");
    let mut table: toml::Table = std::fs::read_to_string(path).unwrap().parse().unwrap();
    for o in overrides {
        let (key, value) = o.split_once('=').expect("section.key=value");
        let (section, field) = key.split_once('.').expect("section.key=value");
        let value: f64 = value.parse().expect("a number");
        let entry = table[section]
            .as_table_mut()
            .expect("a section")
            .get_mut(field);
        *entry.unwrap_or_else(|| panic!("no field {key}")) = toml::Value::Float(value);
    }
    table.try_into().unwrap()
}

fn wagon(overrides: &[String]) -> Multibody {
    let dir = default_resource_dir();
    let w = wagon_table(overrides);
    let c = CouplerParams3d::load(&dir.join("vehicles_3d/couplers_3d.toml")).unwrap();
    let rails = RailSetting {
        profile: "CHN75".into(),
        cant: "1:40".into(),
        gauge: 1.435,
        gauge_height: 0.016,
        table_half_width: 14e-3,
        table_step: 0.05e-3,
        gauge_widenings: Vec::new(),
        gauge_table_step: 1e-4,
    };
    let g = contact_geometry(&dir, &w.wheel.profile, w.wheel.back_to_back, 0.42, &rails).unwrap();
    let a = c80(&w, &c, g, &ContactSetting { friction: 0.3 });
    let mut mb = Multibody::new(a.bodies, a.elements, a.wheelsets, vec![]);
    let guess = MultibodyState {
        q: a.guess.clone(),
        v: vec![[0.0; 6]; a.guess.len()],
    };
    mb.settle(guess).unwrap();
    mb
}

fn main() {
    let alignment = std::env::args().any(|a| a == "--alignment");
    let (overrides, speeds): (Vec<String>, Vec<String>) = std::env::args()
        .skip(1)
        .filter(|a| a != "--alignment")
        .partition(|a| a.contains('='));
    let speeds: Vec<f64> = speeds
        .iter()
        .map(|s| s.parse().expect("speed in m/s"))
        .collect();
    let speeds = if speeds.is_empty() {
        vec![10.0, 15.0, 20.0, 25.0, 30.0, 35.0]
    } else {
        speeds
    };
    if alignment {
        alignment_run(&overrides, speeds[0]);
        return;
    }
    for v in speeds {
        let mut mb = wagon(&overrides);
        mb.frames[0] = FrameInputs {
            speed: v,
            ..Default::default()
        };
        for &w in &WHEELSETS {
            mb.state_mut().q[w][Y] += 3e-3;
        }
        let mut line = format!("{v:>5.1} m/s:");
        let (mut crossings, mut last, mut body) = (0usize, 0.0f64, 0.0f64);
        for _second in 0..10 {
            let (mut lo, mut hi) = (f64::MAX, f64::MIN);
            for _ in 0..10_000 {
                if let Err(e) = mb.step(1e-4) {
                    line += &format!(" {e:?}");
                    break;
                }
                let y = mb.state().q[WHEELSETS[0]][Y];
                if _second >= 6 {
                    if (y > 0.0) != (last > 0.0) {
                        crossings += 1;
                    }
                    body = body.max(mb.state().q[0][Y].abs());
                }
                last = y;
                lo = lo.min(y);
                hi = hi.max(y);
            }
            line += &format!(" {:>6.3}", 0.5e3 * (hi - lo));
        }
        println!(
            "{line}  (mm, half peak-to-peak per second); {:.2} Hz, body {:.3} mm",
            crossings as f64 / 8.0,
            body * 1e3
        );
    }
}

/// The wagon over the class-6 alignment alone (smooth run-in over 50 m).
fn alignment_run(overrides: &[String], v: f64) {
    use heavy_haul_train::track::irregularity::{IrregularityParams, TrackIrregularity};
    let p = IrregularityParams::load(
        &default_resource_dir().join("track/irregularity_fra_class6.toml"),
    )
    .unwrap();
    let track = TrackIrregularity::generate(&p, 4096.0).unwrap();
    let mut mb = wagon(overrides);
    mb.frames[0] = FrameInputs {
        speed: v,
        ..Default::default()
    };
    let offsets = [4.1 + 0.915, 4.1 - 0.915, -4.1 + 0.915, -4.1 - 0.915];
    let h = 1e-4;
    let mut t = 0.0;
    for second in 0..15 {
        let (mut qp, mut dpp, mut y, mut a) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for _ in 0..10_000 {
            for (w, dx) in offsets.iter().enumerate() {
                let x = 200.0 + v * (t + 0.5 * h) + dx;
                let fade = ((v * t) / 50.0).min(1.0);
                let r = |x: f64| track.at(x).alignment;
                let d = 0.05;
                let heading = fade * (r(x + d) - r(x - d)) / (2.0 * d);
                mb.track_shift[w] = CentreLine {
                    offset: fade * r(x),
                    rate: v * heading,
                    heading,
                };
                a = a.max(r(x).abs() * fade);
            }
            mb.step(h).unwrap();
            t += h;
            mb.update_outputs().unwrap();
            for (w, f) in mb.wheel_forces().iter().enumerate() {
                for wheel in &f.wheels {
                    qp = qp.max((wheel.lateral / wheel.vertical).abs());
                    dpp = dpp.max(1.0 - wheel.vertical / 122.6e3);
                }
                y = y.max((mb.state().q[WHEELSETS[w]][Y] - mb.track_shift[w].offset).abs());
            }
        }
        println!(
            "{second:>2}-{:>2} s: Q/P {qp:.3} dP/P {dpp:.3} |y - a| {:.2} mm, |a| {:.2} mm",
            second + 1,
            1e3 * y,
            1e3 * a
        );
    }
}
