//! Benchmark: emergency braking of the default 212-vehicle train from 80 km/h on level track
//! with the synthetic brake curves (MODEL.md §10), natively (the model crate, no FMI), 10 ms
//! communication steps (the pressures set at every step, as an importer would), default
//! internal step. Reports simulated seconds per wall-clock second for 100 s (the train stops
//! after about 60 s and stands for the rest: standstill is part of a real run), and for the
//! braking phase alone, as the median and the best of several runs, and the braking phase's
//! cost per vehicle and internal step in nanoseconds (everything a communication step does,
//! the pressures set included, over the internal steps it takes).
//!
//! `cargo bench --bench emergency_braking` (add `-- --quick` for one run of each).
#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use std::time::Instant;

const SIMULATED: f64 = 100.0;
const COMMUNICATION_STEP: f64 = 0.01;

/// Wall-clock seconds of (the braking phase until standstill, the whole 100 s).
fn one_run(brake: &SyntheticBrake) -> (f64, f64, RunSummary) {
    let mut model = default_model();
    let start = Instant::now();
    let summary = run_emergency(&mut model, brake, COMMUNICATION_STEP, SIMULATED, |_| {});
    let braking = start.elapsed().as_secs_f64();
    let mut t = model.time();
    while t < SIMULATED - 1e-9 {
        model.do_step(t, COMMUNICATION_STEP).expect("step at rest");
        t = model.time();
    }
    (braking, start.elapsed().as_secs_f64(), summary)
}

fn median_and_best(mut values: Vec<f64>) -> (f64, f64) {
    values.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (values[values.len() / 2], values[0])
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let runs = if quick { 1 } else { 7 };
    let step = default_model().internal_step_limit();
    let vehicles = default_model().config().vehicle_count() as f64;
    let internal_steps_per_second = (COMMUNICATION_STEP / step).ceil() / COMMUNICATION_STEP;
    println!(
        "emergency braking from 80 km/h, level track, 212 vehicles, internal step {:.1} ms, \
         communication step {:.0} ms, {runs} runs",
        step * 1e3,
        COMMUNICATION_STEP * 1e3
    );
    for wave_speed in [250.0, 70.0] {
        let brake = SyntheticBrake {
            wave_speed,
            ..Default::default()
        };
        let results: Vec<_> = (0..runs).map(|_| one_run(&brake)).collect();
        let stop = results[0].2.stop_time;
        let (whole_med, whole_best) = median_and_best(results.iter().map(|r| r.1).collect());
        let (brk_med, brk_best) = median_and_best(results.iter().map(|r| r.0).collect());
        println!(
            "  brake wave {wave_speed:>5.0} m/s: 100 s run {:>5.0}x real time (median; best {:.0}x); \
             braking phase to standstill at {stop:.1} s {:>5.0}x (best {:.0}x), \
             {:.1} ns per vehicle and internal step",
            SIMULATED / whole_med,
            SIMULATED / whole_best,
            stop / brk_med,
            stop / brk_best,
            brk_med / (stop * internal_steps_per_second * vehicles) * 1e9,
        );
    }
}
