//! The vertical ballasted track (src/track/) against the closed forms of VALIDATION.md "Track":
//! the Winkler beam, the pinned–pinned frequency, the low-frequency track resonance, and the
//! convergence of the numerical window (modes, length) and of the time step against the direct
//! static solve.

mod common;
use common::{largest_magnitude, layered_cut_on};

use std::f64::consts::PI;
use std::path::Path;

use heavy_haul_train::track::{PointLoad, TrackParams, VerticalTrack};

/// A wheel load of a 25 t axle [N].
const WHEEL_LOAD: f64 = 122_625.0;

fn params() -> TrackParams {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/track/ballasted_75kg.toml");
    TrackParams::load(&path).expect("track table")
}

/// Static rail deflection under one load at x, from the direct solve.
fn static_deflection(track: &mut VerticalTrack, x: f64) -> f64 {
    track.set_static(&[PointLoad {
        x,
        force: WHEEL_LOAD,
    }]);
    track.rail_displacement(x)
}

/// Static rail deflection under one load `offset` beyond the centre sleeper.
fn static_at_centre(track: &mut VerticalTrack, offset: f64) -> f64 {
    let x = centre_sleeper(track) + offset;
    static_deflection(track, x)
}

/// Position of the sleeper nearest the window centre [m].
fn centre_sleeper(track: &VerticalTrack) -> f64 {
    track.sleeper_position(track.sleepers() / 2)
}

#[test]
fn the_table_reproduces_the_quoted_closed_forms() {
    let p = params();
    // 1/k = 1/6.5e7 + 1/1.3775e8 + 1/7.75e7 → 2.814e7 N/m; k_f = k/0.6; EI = 9.245e6 N m².
    let k = p.support_stiffness();
    assert!((k - 2.8137e7).abs() < 1e4, "support stiffness {k}");
    let f_pp = p.pinned_pinned_frequency();
    println!(
        "support {k:.4e} N/m, k_f {:.4e} N/m², β {:.4} 1/m, w0 {:.4} mm, f_pp {f_pp:.1} Hz",
        p.foundation_modulus(),
        p.winkler_beta(),
        1e3 * p.winkler_deflection(WHEEL_LOAD)
    );
    // 75 kg/m rail at 0.6 m: √(EI/m) = 352.5 m²/s → f_pp = 1538 Hz (60 kg/m: ≈ 1.4 kHz).
    assert!((f_pp - 1538.0).abs() < 2.0, "f_pp {f_pp}");
}

/// Winkler: w₀ = P β / (2 k_f) against the discretely supported rail, the ballast shear coupling
/// off (the closed form has none). The discrete supports make the rail stiffer over a sleeper
/// and softer at mid-span; at β a ≈ 0.64 both stay within a few % of the smeared value.
/// Tolerance 1 %: the discreteness effect (measured: −0.2 % over a sleeper, +0.1 % at mid-span)
/// plus margin; window and modes contribute < 0.2 % (convergence test).
#[test]
fn static_deflection_matches_the_winkler_beam() {
    let mut p = params();
    p.ballast.shear_stiffness = 0.0;
    let w0 = p.winkler_deflection(WHEEL_LOAD);
    let mut track = VerticalTrack::new(&p);
    let x_sleeper = centre_sleeper(&track);
    let x_mid = x_sleeper + 0.5 * p.sleeper.spacing;
    let over_sleeper = static_deflection(&mut track, x_sleeper);
    let mid_span = static_deflection(&mut track, x_mid);
    println!(
        "Winkler w0 = {:.4} mm; model over sleeper {:.4} mm ({:+.2} %), mid-span {:.4} mm ({:+.2} %)",
        1e3 * w0,
        1e3 * over_sleeper,
        100.0 * (over_sleeper / w0 - 1.0),
        1e3 * mid_span,
        100.0 * (mid_span / w0 - 1.0)
    );
    assert!((over_sleeper / w0 - 1.0).abs() < 0.01);
    assert!((mid_span / w0 - 1.0).abs() < 0.01);
    assert!(
        mid_span > over_sleeper,
        "mid-span must be the softer position"
    );

    // With Zhai's shear coupling the ballast spreads the load: stiffer, but not by much.
    let mut coupled = VerticalTrack::new(&params());
    let with_shear = static_deflection(&mut coupled, x_sleeper);
    println!(
        "with ballast shear coupling: {:.4} mm over the sleeper",
        1e3 * with_shear
    );
    assert!(with_shear < over_sleeper && with_shear > 0.7 * over_sleeper);
}

/// Doubling the number of modes or the window length changes the static deflection under the
/// load by < 1 % (the brief's criterion; measured: far less).
#[test]
fn static_deflection_is_converged_in_modes_and_window() {
    let p = params();
    let n = p.window.sleepers;
    let mut base = VerticalTrack::new(&p);
    let mut more_modes = VerticalTrack::with_window(&p, n, 2 * p.window.modes_per_bay);
    let mut longer = VerticalTrack::with_window(&p, 2 * n + 1, p.window.modes_per_bay);
    for offset in [0.0, 0.5 * p.sleeper.spacing] {
        let reference = static_at_centre(&mut base, offset);
        let modes = static_at_centre(&mut more_modes, offset);
        let window = static_at_centre(&mut longer, offset);
        let dm = modes / reference - 1.0;
        let dw = window / reference - 1.0;
        println!(
            "offset {offset} m: {:.5} mm; 2× modes {:+.3e}, 2× window {:+.3e}",
            1e3 * reference,
            dm,
            dw
        );
        assert!(dm.abs() < 0.01 && dw.abs() < 0.01);
    }
}

/// The time integration settles on the direct static solution: a load ramped on smoothly over
/// 50 ms (not to excite the undamped pinned–pinned mode) and held, 0.3 s at h = 2×10⁻⁵ s.
/// Tolerance 0.5 %: the track's modes decay by e⁻¹⁰ and more within the hold (ζ of the track
/// resonance ≈ 0.3), so what remains is the step error, which is far smaller.
#[test]
fn time_stepping_settles_on_the_static_solution() {
    let p = params();
    let mut track = VerticalTrack::new(&p);
    let x = centre_sleeper(&track);
    let reference = static_deflection(&mut track, x);
    let h = 2e-5;
    assert!(
        h < track.stable_step(),
        "stable step {}",
        track.stable_step()
    );
    println!("stable step estimate {:.3e} s", track.stable_step());
    track.reset();
    let ramp = 0.05;
    let steps = (0.3 / h) as usize;
    for s in 0..steps {
        let t = s as f64 * h;
        let shape = if t < ramp {
            0.5 * (1.0 - (PI * t / ramp).cos())
        } else {
            1.0
        };
        track.step(
            h,
            &[PointLoad {
                x,
                force: WHEEL_LOAD * shape,
            }],
        );
    }
    let w = track.rail_displacement(x);
    println!(
        "settled {:.5} mm vs static {:.5} mm",
        1e3 * w,
        1e3 * reference
    );
    assert!((w / reference - 1.0).abs() < 0.005);
    assert!(track.rail_velocity(x).abs() < 1e-5);
}

/// Receptance |W(f)/F(f)| at mid-span from the response to a short half-sine force pulse (DFT of
/// the recorded load and displacement).
fn mid_span_receptance(frequencies: &[f64]) -> Vec<f64> {
    receptance(frequencies, 0.5 * params().sleeper.spacing)
}

/// Driving-point receptance `offset` beyond the centre sleeper of a 29-sleeper window (18 m),
/// at h = 10⁻⁵ s over 0.25 s (4 Hz resolution).
fn receptance(frequencies: &[f64], offset: f64) -> Vec<f64> {
    let p = params();
    let mut track = VerticalTrack::with_window(&p, 29, p.window.modes_per_bay);
    let x = centre_sleeper(&track) + offset;
    let (h, duration, pulse) = (1e-5, 0.25, 1e-4);
    let steps = (duration / h) as usize;
    let mut force = Vec::with_capacity(steps);
    let mut displacement = Vec::with_capacity(steps);
    for s in 0..steps {
        let t = s as f64 * h;
        let f = if t < pulse {
            1e4 * (PI * t / pulse).sin()
        } else {
            0.0
        };
        track.step(h, &[PointLoad { x, force: f }]);
        force.push(f);
        displacement.push(track.rail_displacement(x));
    }
    frequencies
        .iter()
        .map(|&f| dft_magnitude(&displacement, f, h) / dft_magnitude(&force, f, h))
        .collect()
}

fn dft_magnitude(signal: &[f64], frequency: f64, h: f64) -> f64 {
    let (mut re, mut im) = (0.0, 0.0);
    for (s, v) in signal.iter().enumerate() {
        let phase = 2.0 * PI * frequency * s as f64 * h;
        re += v * phase.cos();
        im -= v * phase.sin();
    }
    re.hypot(im)
}

fn peak(frequencies: &[f64], values: &[f64]) -> f64 {
    let i = (0..values.len())
        .max_by(|&a, &b| values[a].total_cmp(&values[b]))
        .unwrap();
    frequencies[i]
}

/// The mid-span receptance peaks at the pinned–pinned frequency (1538 Hz for 75 kg/m rail at
/// 0.6 m), and its low-frequency peak (rail, sleeper and ballast on the subgrade) sits at the
/// cut-on frequency of the smeared layered track. Tolerances: 1 % for f_pp (the window's mode
/// N + 1 is exactly the pinned–pinned mode; what is left is the DFT resolution of 4 Hz and the
/// step's frequency error (ωh)²/24 ≈ 4×10⁻⁴); 25 % for the track resonance, a broad peak
/// (ζ ≈ 0.3), whose damped peak is shifted from the undamped closed form.
#[test]
fn receptance_peaks_at_pinned_pinned_and_track_resonance() {
    let p = params();
    let high: Vec<f64> = (0..=1000).map(|i| 1000.0 + i as f64).collect();
    let low: Vec<f64> = (0..=390).map(|i| 10.0 + i as f64).collect();
    let f_pp = peak(&high, &mid_span_receptance(&high));
    let expected_pp = p.pinned_pinned_frequency();
    let f_track = peak(&low, &mid_span_receptance(&low));
    let expected_track = layered_cut_on(&p);
    println!(
        "pinned–pinned {f_pp:.0} Hz vs {expected_pp:.0} Hz; track resonance {f_track:.0} Hz vs {expected_track:.1} Hz"
    );
    assert!((f_pp / expected_pp - 1.0).abs() < 0.01);
    assert!((f_track / expected_track - 1.0).abs() < 0.25);
    assert!((20.0..150.0).contains(&f_track));
}

/// The step-size estimate is safe and not far below the real limit: free vibration after a
/// hammer blow stays bounded at the estimate and blows up at 1.1 × 2/ω_max (ω_max the highest
/// rail mode, which sets the limit of symplectic Euler).
#[test]
fn stable_step_estimate_is_safe_and_close() {
    let p = params();
    let track = VerticalTrack::new(&p);
    let estimate = track.stable_step();
    let m = p.rail.mass_per_length;
    let k_max = track.modes() as f64 * PI / track.length();
    let omega_max = k_max * k_max * (p.rail.bending_stiffness() / m).sqrt();
    let limit = 2.0 / omega_max;
    println!("stable step estimate {estimate:.3e} s, 2/ω_max {limit:.3e} s");
    assert!(estimate < limit && estimate > 0.7 * limit);
    let largest_state = |h: f64| {
        let mut t = VerticalTrack::new(&p);
        let x = centre_sleeper(&t) + 0.5 * p.sleeper.spacing;
        for s in 0..5000 {
            let force = if s < 3 { WHEEL_LOAD } else { 0.0 };
            t.step(h, &[PointLoad { x, force }]);
        }
        largest_magnitude(t.state())
    };
    assert!(largest_state(estimate) < 1.0);
    assert!(largest_state(1.1 * limit) > 1e3);
}

/// Above a sleeper the pinned–pinned mode has a node: the receptance there shows no peak at
/// f_pp: there it is ≈ 1 % of the mid-span value (the undamped mid-span peak grows with the
/// record length; the bound 5 % leaves margin).
#[test]
fn receptance_over_a_sleeper_has_no_pinned_pinned_peak() {
    let f_pp = params().pinned_pinned_frequency();
    let at = [f_pp];
    let mid = mid_span_receptance(&at)[0];
    let support = receptance(&at, 0.0)[0];
    println!("receptance at f_pp: mid-span {mid:.3e} m/N, over sleeper {support:.3e} m/N");
    assert!(support < 0.05 * mid);
}
