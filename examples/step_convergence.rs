//! How the peak coupler forces and the stopping distance of emergency braking depend on the
//! longitudinal integrator's internal step: the six line conditions and the slow-wave level run
//! with the synthetic brake curves (MODEL.md §10), each at several steps, against a run at a
//! quarter of the default step as the reference. Prints the relative differences and the wall
//! time of each run (one core).
//!
//! `cargo run --release --example step_convergence [-- STEP_MS ...]` (default 0.5 1 2 4 5).
#[path = "../tests/common/mod.rs"]
mod common;

use common::*;

fn main() {
    let steps: Vec<f64> = {
        let given: Vec<f64> = std::env::args()
            .skip(1)
            .map(|s| {
                s.parse::<f64>()
                    .unwrap_or_else(|_| panic!("a step in ms must be a number, got '{s}'"))
                    * 1e-3
            })
            .collect();
        if given.is_empty() {
            vec![0.5e-3, 1e-3, 2e-3, 4e-3, 5e-3]
        } else {
            given
        }
    };
    let default_step = default_model().parameters().step_size;
    let reference_step = default_step / 4.0;
    let mut cases: Vec<(String, f64, f64, f64)> = LINE_CONDITIONS
        .iter()
        .map(|(n, a, b)| (n.to_string(), *a, *b, 250.0))
        .collect();
    cases.push(("level, slow wave".into(), 0.0, 0.0, 70.0));
    println!(
        "reference step {:.3} ms; relative differences of peak tension / compression / stop distance",
        reference_step * 1e3
    );
    for (name, a, b, wave) in cases {
        let brake = SyntheticBrake {
            wave_speed: wave,
            ..Default::default()
        };
        let run = |h: f64| {
            let mut m = default_model();
            set_line(&mut m, a, b);
            m.parameters_mut().step_size = h;
            let t0 = std::time::Instant::now();
            let s = run_emergency(&mut m, &brake, 0.01, 150.0, |_| {});
            (s, t0.elapsed().as_secs_f64())
        };
        let (reference, _) = run(reference_step);
        print!(
            "{name:<18} T {:7.1} kN  C {:7.1} kN  d {:6.1} m |",
            reference.max_tension / 1e3,
            reference.max_compression / 1e3,
            reference.stop_distance
        );
        for &h in &steps {
            let (s, wall) = run(h);
            let rel = |x: f64, r: f64| (x - r) / r;
            print!(
                "  {:.1} ms: {:+.2e} {:+.2e} {:+.1e} ({:.2} s)",
                h * 1e3,
                rel(s.max_tension, reference.max_tension),
                rel(s.max_compression, reference.max_compression),
                rel(s.stop_distance, reference.stop_distance),
                wall
            );
        }
        println!();
    }
}
