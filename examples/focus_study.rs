//! The focused vehicles' peaks natively (no FMI): for each scenario, the largest coupler swing,
//! lateral force and compression at the middle locomotive's couplers (106, 107) and at the far
//! wagon's (168, 169), and the largest Q/P, ΔP/P̄ and |H| of each focused vehicle. Synthetic brake
//! curves (MODEL.md §10, not measured).
//!
//! `cargo run --release --example focus_study -- lines [WAVE]` (the six line conditions at brake
//! wave WAVE m/s, default 250), `-- level [WAVE]` (the level line alone) or `-- sweep` (level
//! track at wave speeds 250, 100, 70, 50 m/s);
//! add `--elastic` for the elastic track (then also the peak rail displacements, the largest
//! vertical rail deflection and lateral head displacement under the wheels, and the largest
//! wheel load P of each focused vehicle), `--step=H` for the 3D models' step H [s] instead of
//! the formation file's (a step-convergence study).
#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use heavy_haul_train::vehicle::focus::{WHEELSET_OUTPUTS, WHEEL_OUTPUTS};

/// The default train with its default focused vehicles, their 3D step `step` [s] if given.
fn model(step: Option<f64>) -> heavy_haul_train::Model {
    let Some(h) = step else {
        return default_model_3d();
    };
    let default_focus = [107, 106, 108, 169];
    default_with_focus_edited(&default_focus, "formations/combined_2x10kt.toml", |t| {
        let line = t
            .lines()
            .find(|l| l.starts_with("step = "))
            .expect("the formation's [focus] step");
        t.replace(line, &format!("step = {h:e}"))
    })
}

fn run(name: &str, before: f64, after: f64, wave: f64, until: f64, elastic: bool) {
    let step = std::env::args().find_map(|a| {
        a.strip_prefix("--step=")
            .map(|h| h.parse::<f64>().expect("--step=H"))
    });
    let mut m = model(step);
    m.set_track_elastic(elastic);
    set_line(&mut m, before, after);
    let brake = SyntheticBrake {
        wave_speed: wave,
        ..Default::default()
    };
    let focus = m.focus().unwrap().clone();
    let mut swing = [0.0f64; 4];
    let mut lateral = [0.0f64; 4];
    let mut compression = [0.0f64; 4];
    let couplers = [105usize, 106, 167, 168];
    let n = focus.slots.len();
    let (mut qp, mut dpp, mut h) = (vec![0.0f64; n], vec![0.0f64; n], vec![0.0f64; n]);
    let (mut dz, mut dy, mut p) = (vec![0.0f64; n], vec![0.0f64; n], vec![0.0f64; n]);
    let t0 = std::time::Instant::now();
    let s = run_emergency(&mut m, &brake, 0.01, until, |m| {
        let d = m.data();
        for (k, &j) in couplers.iter().enumerate() {
            let c = &d.focus.coupler[4 * j..4 * j + 4];
            swing[k] = swing[k].max(c[0].abs()).max(c[1].abs());
            lateral[k] = lateral[k].max(c[2].abs());
            compression[k] = compression[k].max(-d.coupler_force[j]);
        }
        let mut at = 0;
        for (k, slot) in focus.slots.iter().enumerate() {
            for _ in 0..slot.wheelsets {
                let w = &d.focus.wheel[at..at + WHEELSET_OUTPUTS];
                let r = WHEEL_OUTPUTS;
                qp[k] = qp[k].max(w[2]).max(w[r + 2]);
                dpp[k] = dpp[k].max(w[3]).max(w[r + 3]);
                h[k] = h[k].max(w[2 * r].abs());
                for side in [0, r] {
                    p[k] = p[k].max(w[side]);
                    dy[k] = dy[k].max(w[side + 4].abs());
                    dz[k] = dz[k].max(w[side + 5]);
                }
                at += WHEELSET_OUTPUTS;
            }
        }
    });
    let wall = t0.elapsed().as_secs_f64();
    let mut line = format!("{name:<14} wave {wave:>3.0} | ");
    for (k, &j) in couplers.iter().enumerate() {
        line += &format!(
            "c{} {:>5.0} kN {:>5.2}° {:>5.1} kN | ",
            j + 1,
            compression[k] / 1e3,
            swing[k].to_degrees(),
            lateral[k] / 1e3
        );
    }
    for (k, slot) in focus.slots.iter().enumerate() {
        line += &format!(
            "v{} Q/P {:.3} dP/P {:.3} H {:.1} kN | ",
            slot.vehicle + 1,
            qp[k],
            dpp[k],
            h[k] / 1e3
        );
        if elastic {
            line += &format!(
                "P {:.1} kN rail dz {:.3} dy {:.3} mm | ",
                p[k] / 1e3,
                1e3 * dz[k],
                1e3 * dy[k]
            );
        }
    }
    line += &format!(
        "max Q/P {:.3} dP/P {:.3}; stop {:.1} s; {:.2}x real time",
        m.data().focus.max_qp,
        m.data().focus.max_dpp,
        s.stop_time,
        m.time() / wall
    );
    println!("{line}");
}

fn main() {
    let elastic = std::env::args().any(|a| a == "--elastic");
    let args: Vec<String> = std::env::args().filter(|a| !a.starts_with("--")).collect();
    let mode = args.get(1).cloned().unwrap_or_else(|| "sweep".into());
    match mode.as_str() {
        "lines" => {
            let wave = args
                .get(2)
                .map(|s| s.parse().expect("wave speed"))
                .unwrap_or(250.0);
            for (name, a, b) in LINE_CONDITIONS {
                run(name, a, b, wave, 90.0, elastic);
            }
        }
        "level" => {
            let wave = args
                .get(2)
                .map(|s| s.parse().expect("wave speed"))
                .unwrap_or(250.0);
            run("level", 0.0, 0.0, wave, 90.0, elastic);
        }
        _ => {
            for wave in [250.0, 100.0, 70.0, 50.0] {
                run("level", 0.0, 0.0, wave, 90.0, elastic);
            }
        }
    }
}
