//! Study aid: the default focused vehicles cruising at 80 km/h over the FRA class 6
//! irregularities (no brakes), on the elastic or the rigid track, until a wheel leaves its
//! contact table or `SECONDS` pass: prints each second the largest Q/P and ΔP/P̄ so far.
//!
//! `cargo run --release --example irregular_cruise -- [rigid|elastic] [SECONDS] [VEHICLES]
//! [SCALE]` (VEHICLES: the focused vehicles instead of the default ones, e.g. `107` or
//! `106,107,108`, `default` for the default ones; SCALE: `irregularity.scale`, default 1).
//! `TRACE=FROM,TO` (seconds) prints every step's P, Q and rail displacements of the first focused
//! vehicle's wheels in between.
#[path = "../tests/common/mod.rs"]
mod common;
use common::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let elastic = args.get(1).is_none_or(|a| a != "rigid");
    let seconds: f64 = args.get(2).map_or(15.0, |s| s.parse().expect("seconds"));
    let mut m = match args.get(3).filter(|a| *a != "default") {
        Some(list) => default_with_focus(
            &list
                .split(',')
                .map(|v| v.trim().parse().expect("vehicle numbers"))
                .collect::<Vec<usize>>(),
        ),
        None => default_model_3d(),
    };
    m.set_track_elastic(elastic);
    m.parameters_mut().irregularity_enabled = true;
    m.parameters_mut().irregularity_scale = args.get(4).map_or(1.0, |s| s.parse().expect("scale"));
    // TRACE=from,to [s]: every step's wheel outputs of the first focused vehicle in between.
    let trace: Option<(f64, f64)> = std::env::var("TRACE").ok().map(|v| {
        let (a, b) = v.split_once(',').expect("TRACE=from,to");
        (a.parse().expect("from"), b.parse().expect("to"))
    });
    m.initialize(0.0);
    let wall = std::time::Instant::now();
    let steps = (seconds / 0.01).round() as usize;
    for k in 0..steps {
        if let Err(e) = m.do_step(k as f64 * 0.01, 0.01) {
            println!("t = {:.2} s: {e:?}", m.time());
            return;
        }
        if let Some((from, to)) = trace {
            let t = m.time();
            if t >= from && t <= to {
                // Wheelset by wheelset of the first focused vehicle: P, Q and the rail's
                // lateral and vertical displacement of each wheel, left then right [kN, mm].
                let w = &m.data().focus.wheel;
                let mut line = format!("{t:.2}");
                for ws in w.chunks(13).take(4) {
                    for wheel in [&ws[0..6], &ws[6..12]] {
                        line += &format!(
                            " | {:6.1} {:6.1} {:5.2} {:5.2}",
                            wheel[0] / 1e3,
                            wheel[1] / 1e3,
                            wheel[4] * 1e3,
                            wheel[5] * 1e3
                        );
                    }
                }
                println!("{line}");
            }
        }
        if (k + 1) % 100 == 0 {
            let d = m.data();
            println!(
                "t = {:>5.1} s: max Q/P {:.3} at {:?}, max dP/P {:.3} at {:?}",
                m.time(),
                d.focus.max_qp,
                d.focus.max_qp_at,
                d.focus.max_dpp,
                d.focus.max_dpp_at
            );
        }
    }
    println!("{seconds} s in {:.1} s wall", wall.elapsed().as_secs_f64());
}
