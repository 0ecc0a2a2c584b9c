//! The loaded C80 alone over real track (issue 18, acceptance): FRA class-6 irregularities at
//! full amplitude, a sinusoidal alignment, and its stability against hunting. The safety limits
//! are those of docs/research/k6_parameters.md §6 (the values widely quoted from GB/T 5599;
//! the standard's own limit tables were not at hand): derailment coefficient Q/P ≤ 1.0 and wheel
//! load reduction ΔP/P̄ ≤ 0.65 for the assessment, and this issue's stricter acceptance
//! Q/P < 0.5, ΔP/P̄ < 0.6.

mod common;

use common::{follow_irregular_track, settled_c80, settled_c80_on_gauge_grid, Irregularities};
use heavy_haul_train::config::default_resource_dir;
use heavy_haul_train::track::irregularity::{IrregularityParams, TrackIrregularity};
use heavy_haul_train::vehicle::multibody::{CentreLine, FrameInputs, Multibody, X, Y};
use heavy_haul_train::vehicle::WagonK6;

/// 80 km/h [m/s].
const SPEED: f64 = 22.2;
/// The 3D models' default step [s] (the formation's `focus.step`).
const STEP: f64 = 2e-4;

fn wagon() -> Multibody {
    let dir = default_resource_dir();
    let w = WagonK6::load(&dir.join("vehicles_3d/C80_K6_loaded.toml")).unwrap();
    let mut mb = settled_c80(&w);
    mb.frames[0] = FrameInputs {
        speed: SPEED,
        ..Default::default()
    };
    mb
}

/// The wheelsets' positions along the wagon [m], from the front.
fn wheelset_offsets(mb: &Multibody) -> Vec<f64> {
    mb.wheelsets()
        .iter()
        .map(|w| mb.bodies()[w.body].position[X])
        .collect()
}

/// The largest Q/P (signed outward, as the outputs) and ΔP/P̄ of any wheel at the last step.
fn safety_indices(mb: &Multibody) -> (f64, f64) {
    let (mut qp, mut dpp) = (0.0f64, 0.0f64);
    for (slot, f) in mb.wheelsets().iter().zip(mb.wheel_forces()) {
        for wheel in &f.wheels {
            qp = qp.max(wheel.derailment_coefficient());
            dpp = dpp.max(wheel.load_reduction(slot.static_wheel_load));
        }
    }
    (qp, dpp)
}

/// Over 15 s (333 m) of FRA class-6 track at full amplitude at 80 km/h, from five
/// realisations or start points (seeds 6, 1, 2 from 200 m; seed 6 from 1000 and 2000 m),
/// first over the alignment, vertical profile and cross-level (nominal-gauge tables), then
/// over all four components (the gauge too, on the formation's gauge grid): the wagon never
/// leaves its contact tables, stays within the assessment limits Q/P ≤ 1.0 and ΔP/P̄ ≤ 0.65,
/// and meets the issue's ΔP/P̄ < 0.6 with the gauge.
///
/// Measured with the wedges, side bearings and centre plates sticking (Dahl's law, issue 18
/// D4; the nest's shear 0.55 kz), Q/P and ΔP/P̄ per run, without the gauge: 0.117 / 0.246,
/// 0.091 / 0.248, 0.189 / 0.246, 0.102 / 0.267, 0.105 / 0.233; with it: 0.245 / 0.246,
/// 0.095 / 0.249, 0.221 / 0.243, 0.101 / 0.265, 0.106 / 0.233 — the issue's Q/P < 0.5 and
/// ΔP/P̄ < 0.6, asserted. With the smoothed friction (a viscous damper below 10–25 mm/s that
/// never stuck) the same runs touched a flange at Q/P 0.5–0.6 (seed 6 at 2–3 s, seed 2 at
/// 10–11 s); with the wedges sticking but the side bearings' caps free to shear their rubber
/// (4e5 N/m) 0.66; with one contact point per wheel 0.455 and 0.675 at those contacts, and with
/// the gauge Q/P 1.08 and a fully unloaded wheel (the flange met as an impact). Before the
/// cross-level rolled the rail plane (D1), and with the pads of Zhai's table, the wagon left
/// its contact table after 2.7 s of seed 6.
#[test]
fn issue_18_the_loaded_wagon_runs_class_6_at_full_amplitude_with_and_without_the_gauge() {
    let dir = default_resource_dir();
    let table = WagonK6::load(&dir.join("vehicles_3d/C80_K6_loaded.toml")).unwrap();
    let mut params =
        IrregularityParams::load(&dir.join("track/irregularity_fra_class6.toml")).unwrap();
    let cases = [(6, 200.0), (1, 200.0), (2, 200.0), (6, 1000.0), (6, 2000.0)];
    let tracks: Vec<TrackIrregularity> = cases
        .iter()
        .map(|&(seed, _)| {
            params.seed = seed;
            TrackIrregularity::generate(&params, 4096.0).unwrap()
        })
        .collect();
    let at_speed = |mut mb: Multibody| {
        mb.frames[0] = FrameInputs {
            speed: SPEED,
            ..Default::default()
        };
        mb
    };
    for (label, base, which) in [
        ("without the gauge", wagon(), Irregularities::AllButGauge),
        (
            "with the gauge",
            at_speed(settled_c80_on_gauge_grid(&table)),
            Irregularities::All,
        ),
    ] {
        let offsets = wheelset_offsets(&base);
        // The five runs are independent: one thread each.
        let results: Vec<(f64, f64)> = std::thread::scope(|scope| {
            let runs: Vec<_> = cases
                .iter()
                .zip(&tracks)
                .map(|(&(seed, start), track)| {
                    let (base, offsets) = (&base, &offsets);
                    scope.spawn(move || {
                        let mut mb = base.clone();
                        let (mut qp, mut dpp) = (0.0f64, 0.0f64);
                        for k in 0..(15.0 / STEP) as usize {
                            let t_mid = (k as f64 + 0.5) * STEP;
                            follow_irregular_track(
                                &mut mb, track, which, offsets, start, SPEED, t_mid,
                            );
                            mb.step(STEP).unwrap_or_else(|e| {
                                panic!("{label}, seed {seed} from {start} m at {t_mid:.2} s: {e:?}")
                            });
                            mb.update_outputs().unwrap();
                            let (q, d) = safety_indices(&mb);
                            qp = qp.max(q);
                            dpp = dpp.max(d);
                        }
                        println!("{label}, seed {seed} from {start} m: Q/P {qp:.3}, dP/P {dpp:.3}");
                        (qp, dpp)
                    })
                })
                .collect();
            runs.into_iter().map(|r| r.join().unwrap()).collect()
        });
        let worst = results
            .iter()
            .fold((0.0f64, 0.0f64), |w, r| (w.0.max(r.0), w.1.max(r.1)));
        println!("{label}, worst: Q/P {:.3}, dP/P {:.3}", worst.0, worst.1);
        // The issue's acceptance, inside the assessment limits (Q/P ≤ 1.0, ΔP/P̄ ≤ 0.65).
        assert!(worst.0 < 0.5, "{label}: Q/P {}", worst.0);
        assert!(worst.1 < 0.6, "{label}: dP/P {}", worst.1);
    }
}

/// The peak offset of the wheelsets from a sinusoidal alignment of amplitude `amplitude` and
/// wavelength `wavelength` [m] at 80 km/h, over the last 3 of 8 s (the first 50 m faded in).
fn sine_response(base: &Multibody, offsets: &[f64], wavelength: f64, amplitude: f64) -> f64 {
    let mut mb = base.clone();
    let k_wave = 2.0 * std::f64::consts::PI / wavelength;
    let steps = (8.0 / STEP) as usize;
    let mut peak = 0.0f64;
    for k in 0..steps {
        let t = (k as f64 + 0.5) * STEP;
        let fade = (SPEED * t / 50.0).min(1.0);
        for (w, dx) in offsets.iter().enumerate() {
            let x = SPEED * t + dx;
            let slope = fade * amplitude * k_wave * (k_wave * x).cos();
            mb.track_shift[w] = CentreLine {
                offset: fade * amplitude * (k_wave * x).sin(),
                rate: SPEED * slope,
                heading: slope,
                ..Default::default()
            };
        }
        mb.step(STEP).unwrap();
        if k * 8 >= steps * 5 {
            for w in 0..mb.wheelsets().len() {
                peak = peak.max(mb.offset_from_rails(w).abs());
            }
        }
    }
    peak
}

/// A sinusoidal alignment of 3 mm amplitude and 8 to 40 m wavelength at 80 km/h: the
/// wheelsets' peak offset from the rails, per unit of amplitude. Issue 18 asks for at most 2.5;
/// this release reaches 3.45 at 14 m (3.36 at 12 m, 2.81 at 16 m, ≤ 1.67 elsewhere): the
/// bogies' kinematic mode (LM on CHN75, tan γe = 0.117: a wheelset's wavelength of 10.3 m, a
/// rigid bogie's 16 m) resonates with 12–16 m waves at this speed, and at 3 mm the flange
/// (≈ 10 mm of clearance) bounds it. At 1 mm amplitude, below the flange, the peak is 4.1
/// (14 m); it was 5.5 before the friction stuck. Neither the pads (up to Barber's), the nest
/// shear, the wedges' stick stiffness, the side bearings' preload nor the cross-bracing (1e7
/// to 6e7 N/m per bar) brought it below 3.0 at 14 m (docs/research/k6_parameters.md §8).
/// This test pins today's response (≤ 3.6) so that a change which makes it worse fails; the
/// issue's 2.5 is open.
#[test]
fn issue_18_the_sinusoidal_alignment_response_does_not_grow() {
    let base = wagon();
    let offsets = wheelset_offsets(&base);
    let amplitude = 3e-3;
    let mut worst = 0.0f64;
    for wavelength in [8.0, 12.0, 14.0, 16.0, 18.0, 20.0, 25.0, 30.0, 40.0] {
        let ratio = sine_response(&base, &offsets, wavelength, amplitude) / amplitude;
        println!("wavelength {wavelength} m: peak offset / amplitude {ratio:.2}");
        worst = worst.max(ratio);
    }
    assert!(worst <= 3.6, "{worst}");
}

/// The half peak-to-peak lateral motion of the leading wheelset in each of 10 s at `speed`
/// [m/s], every wheelset kicked 5 mm off centre at the start.
fn kicked(mut mb: Multibody, speed: f64) -> Vec<f64> {
    mb.frames[0].speed = speed;
    let bodies: Vec<usize> = mb.wheelsets().iter().map(|w| w.body).collect();
    for &b in &bodies {
        mb.state_mut().q[b][Y] += 5e-3;
    }
    let per_second = (1.0 / STEP) as usize;
    let mut amplitudes = Vec::new();
    for _ in 0..10 {
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for _ in 0..per_second {
            mb.step(STEP).unwrap();
            let y = mb.state().q[bodies[0]][Y];
            lo = lo.min(y);
            hi = hi.max(y);
        }
        amplitudes.push(0.5 * (hi - lo));
    }
    println!(
        "{speed} m/s: half peak-to-peak per second [mm]: {:?}",
        amplitudes
            .iter()
            .map(|a| (a * 1e5).round() / 100.0)
            .collect::<Vec<_>>()
    );
    amplitudes
}

/// No hunting up to 100 km/h, loaded or empty: every wheelset kicked 5 mm off centre at
/// 27.8 m/s, the lateral motion decays: its half peak-to-peak in the tenth second is below a
/// tenth of the first's (measured, loaded: 3.8 mm in the first second, 0.04 mm in the fifth,
/// a stick-slip cycle of 0.02–0.03 mm after; empty: 3.3 mm, below 0.01 mm in the fourth).
/// With the friction faces sticking the kick finds the critical speeds that the smoothed
/// friction (a stiff viscous damper at small amplitude) had hidden: see wagon_stability.
#[test]
fn issue_18_the_wagon_does_not_hunt_up_to_100_km_h_loaded_or_empty() {
    let loaded = kicked(wagon(), 27.8);
    assert!(loaded[9] < 0.1 * loaded[0], "loaded: {loaded:?}");
    let dir = default_resource_dir();
    let empty = WagonK6::load(&dir.join("vehicles_3d/C80_K6_empty.toml")).unwrap();
    let empty = kicked(settled_c80(&empty), 27.8);
    assert!(empty[9] < 0.1 * empty[0], "empty: {empty:?}");
}
