//! The finite-element track window (src/track/window.rs) against the closed forms of
//! VALIDATION.md "Track" and against the modal reference model: the Winkler beam (vertical and
//! lateral), the pinned–pinned frequency and the track resonance in the receptance, convergence
//! in the elements per bay and the window margin, the time stepping against the static solve,
//! and a window that follows a moving load against a long fixed one.

mod common;

use std::f64::consts::PI;
use std::path::Path;

use heavy_haul_train::track::{PointLoad, RailLoad, TrackParams, TrackWindow, VerticalTrack};

/// A wheel load of a 25 t axle [N].
const WHEEL_LOAD: f64 = 122_625.0;
const LATERAL_FORCE: f64 = 30_000.0;
const STEP: f64 = 1e-4;

fn params() -> TrackParams {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/track/ballasted_75kg.toml");
    TrackParams::load(&path).expect("track table")
}

fn window(p: &TrackParams, bays: usize, elements: usize) -> TrackWindow {
    TrackWindow::new(p, bays, elements, 0.0, STEP)
}

/// Ground position of the sleeper nearest the window centre.
fn centre(w: &TrackWindow) -> f64 {
    (w.bays() / 2) as f64 * w.params().sleeper.spacing
}

fn vertical(x: f64, rail: usize, force: f64) -> RailLoad {
    RailLoad {
        x,
        rail,
        vertical: force,
        ..Default::default()
    }
}

/// Static rail deflection under one vertical load at x.
fn static_vertical(w: &mut TrackWindow, x: f64) -> f64 {
    w.set_static(&[vertical(x, 0, WHEEL_LOAD)]);
    w.rail_point(0, x).vertical
}

/// Winkler w₀ = P β / (2 k_f) against the discretely supported FE rail, the ballast shear off
/// (the closed form has none). Tolerance 1 %, as for the modal model (tests/track.rs): the
/// discreteness effect at β a ≈ 0.64 is a few tenths of a per cent. The FE and modal models
/// of the same discrete track agree to 0.3 % (the modal rail is converged to < 1 % in its
/// modes; the FE rail is exact in statics at the nodes).
#[test]
fn static_deflection_matches_the_winkler_beam_and_the_modal_rail() {
    let mut p = params();
    p.ballast.shear_stiffness = 0.0;
    let w0 = p.winkler_deflection(WHEEL_LOAD);
    let mut w = window(&p, 60, 2);
    let x = centre(&w);
    let over = static_vertical(&mut w, x);
    let mid = static_vertical(&mut w, x + 0.3);
    let mut modal = VerticalTrack::new(&p);
    let xm = modal.sleeper_position(modal.sleepers() / 2);
    let modal_at = |t: &mut VerticalTrack, x: f64| {
        t.set_static(&[PointLoad {
            x,
            force: WHEEL_LOAD,
        }]);
        t.rail_displacement(x)
    };
    let (m_over, m_mid) = (modal_at(&mut modal, xm), modal_at(&mut modal, xm + 0.3));
    println!(
        "Winkler {:.4} mm; FE over sleeper {:.4} ({:+.2} %), mid-span {:.4} ({:+.2} %); modal {:.4} / {:.4}",
        1e3 * w0,
        1e3 * over,
        100.0 * (over / w0 - 1.0),
        1e3 * mid,
        100.0 * (mid / w0 - 1.0),
        1e3 * m_over,
        1e3 * m_mid
    );
    assert!((over / w0 - 1.0).abs() < 0.01 && (mid / w0 - 1.0).abs() < 0.01);
    assert!(mid > over, "mid-span must be the softer position");
    assert!((over / m_over - 1.0).abs() < 0.003 && (mid / m_mid - 1.0).abs() < 0.003);
}

/// Lateral Winkler y₀ = Q β / (2 k_f) (pad in series with half the sleeper's lateral ballast
/// spring) under equal forces at the shear centre of both rails, foot depth zero (the closed
/// form has no torsion). Tolerance 1 %, as for the modal lateral model.
#[test]
fn static_lateral_deflection_matches_the_winkler_beam() {
    let mut p = params();
    p.lateral.foot_depth = 0.0;
    let y0 = p.lateral_winkler_deflection(LATERAL_FORCE);
    let mut w = window(&p, 60, 2);
    let x = centre(&w);
    let h = p.lateral.head_height;
    let at_shear_centre = |rail| RailLoad {
        x,
        rail,
        lateral: LATERAL_FORCE,
        moment: -h * LATERAL_FORCE,
        ..Default::default()
    };
    w.set_static(&[at_shear_centre(0), at_shear_centre(1)]);
    // Head displacement minus the roll's share at the head: the shear-centre displacement.
    let (left, right) = (w.rail_point(0, x), w.rail_point(1, x));
    println!(
        "lateral Winkler {:.4} mm; FE head {:.4} / {:.4} mm",
        1e3 * y0,
        1e3 * left.lateral,
        1e3 * right.lateral
    );
    assert!((left.lateral - right.lateral).abs() < 1e-9 * y0);
    // With d = 0 and the moment cancelling the head lever the rail does not roll (the sleeper
    // rolls by nothing under equal loads), so the head moves as the shear centre.
    assert!((left.lateral / y0 - 1.0).abs() < 0.01);
}

/// Doubling the elements per bay and the window margin changes the static deflection under the
/// load by < 0.5 % (measured: far less).
#[test]
fn static_deflection_is_converged_in_elements_and_window() {
    let p = params();
    let at = |bays: usize, elements: usize, offset: f64| {
        let mut w = window(&p, bays, elements);
        let x = centre(&w) + offset;
        static_vertical(&mut w, x)
    };
    for offset in [0.0, 0.3, 0.15] {
        let base = at(34, 2, offset);
        let elements = at(34, 4, offset) / base - 1.0;
        let longer = at(68, 2, offset) / base - 1.0;
        println!(
            "offset {offset}: {:.5} mm; 2× elements {elements:+.2e}, 2× window {longer:+.2e}",
            1e3 * base
        );
        assert!(elements.abs() < 0.005 && longer.abs() < 0.005);
    }
}

/// Driving-point receptance |w/F| of the vertical rail at `x` for each frequency, from the
/// complex dynamic stiffness K − ω²M + iωC of the window (dense Gaussian elimination).
fn receptance(w: &TrackWindow, x: f64, frequencies: &[f64]) -> Vec<f64> {
    let s = w.vertical_system(0);
    let n = s.dofs();
    let (m, c, k) = (
        s.dense(|[m, _, _]| m),
        s.dense(|[_, c, _]| c),
        s.dense(|[_, _, k]| k),
    );
    // A unit force at x loads the element's nodes with the Hermite shape functions at x, and
    // the displacement at x is the same combination of the nodal values.
    let spacing = w.params().sleeper.spacing;
    let le = spacing / w.elements_per_bay() as f64;
    let g = (x / le).floor() as usize;
    let xi = x / le - g as f64;
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let shape = [
        1.0 - 3.0 * x2 + 2.0 * x3,
        le * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        le * (x3 - x2),
    ];
    let (n1, n2) = (w.vertical_node(g), w.vertical_node(g + 1));
    let dofs = [n1, n1 + 1, n2, n2 + 1];
    frequencies
        .iter()
        .map(|&f| {
            let om = 2.0 * PI * f;
            let mut a: Vec<[f64; 2]> = (0..n * n)
                .map(|i| [k[i] - om * om * m[i], om * c[i]])
                .collect();
            let mut b = vec![[0.0; 2]; n];
            for (d, v) in dofs.iter().zip(shape) {
                b[*d][0] += v;
            }
            complex_solve(&mut a, &mut b, n);
            let (re, im) = dofs.iter().zip(shape).fold((0.0, 0.0), |(r, i), (d, v)| {
                (r + v * b[*d][0], i + v * b[*d][1])
            });
            re.hypot(im)
        })
        .collect()
}

fn cmul(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]]
}

fn cdiv(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let d = b[0] * b[0] + b[1] * b[1];
    [
        (a[0] * b[0] + a[1] * b[1]) / d,
        (a[1] * b[0] - a[0] * b[1]) / d,
    ]
}

/// Gaussian elimination with partial pivoting, complex, dense row-major; x replaces b.
fn complex_solve(a: &mut [[f64; 2]], b: &mut [[f64; 2]], n: usize) {
    let abs = |z: [f64; 2]| z[0].hypot(z[1]);
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&i, &j| abs(a[i * n + col]).total_cmp(&abs(a[j * n + col])))
            .unwrap();
        if pivot != col {
            for j in 0..n {
                a.swap(col * n + j, pivot * n + j);
            }
            b.swap(col, pivot);
        }
        let d = a[col * n + col];
        for i in col + 1..n {
            let factor = cdiv(a[i * n + col], d);
            if factor == [0.0, 0.0] {
                continue;
            }
            for j in col..n {
                let t = cmul(factor, a[col * n + j]);
                a[i * n + j][0] -= t[0];
                a[i * n + j][1] -= t[1];
            }
            let t = cmul(factor, b[col]);
            b[i][0] -= t[0];
            b[i][1] -= t[1];
        }
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for j in i + 1..n {
            let t = cmul(a[i * n + j], b[j]);
            s[0] -= t[0];
            s[1] -= t[1];
        }
        b[i] = cdiv(s, a[i * n + i]);
    }
}

/// The frequency of the largest value on a grid, refined on a finer grid around it.
fn peak_frequency(f: impl Fn(&[f64]) -> Vec<f64>, lo: f64, hi: f64, coarse: f64) -> f64 {
    let grid = |lo: f64, hi: f64, d: f64| -> Vec<f64> {
        (0..=((hi - lo) / d).round() as usize)
            .map(|i| lo + i as f64 * d)
            .collect()
    };
    let argmax = |xs: &[f64], ys: &[f64]| {
        xs[(0..ys.len())
            .max_by(|&a, &b| ys[a].total_cmp(&ys[b]))
            .unwrap()]
    };
    let xs = grid(lo, hi, coarse);
    let first = argmax(&xs, &f(&xs));
    let fine = grid(first - coarse, first + coarse, coarse / 20.0);
    argmax(&fine, &f(&fine))
}

/// The mid-span receptance of the FE rail peaks at the pinned–pinned frequency (1538 Hz) and
/// at the layered track's cut-on; over a sleeper the pinned–pinned peak is absent (< 5 % of
/// mid-span). The pinned–pinned mode is a half sine over each bay, so its FE frequency carries
/// the cubic element's error, which falls as (elements per bay)⁻⁴: measured +0.38 % with two
/// elements (the default: the mode is far above what braking excites) and +0.03 % with four.
/// Asserted: within 0.5 % with four elements, within 1 % with two, and the error falling by at
/// least 8× between them (the convergence order); 25 % for the broad damped track resonance,
/// as for the modal model.
#[test]
fn receptance_peaks_at_pinned_pinned_and_track_resonance() {
    let p = params();
    let expected_pp = p.pinned_pinned_frequency();
    let mut errors = Vec::new();
    for elements in [2, 4] {
        let w = window(&p, 24, elements);
        let x_mid = centre(&w) + 0.3;
        let f_pp = peak_frequency(|f| receptance(&w, x_mid, f), 1300.0, 1800.0, 10.0);
        let error = f_pp / expected_pp - 1.0;
        println!("{elements} elements per bay: pinned–pinned {f_pp:.1} Hz vs {expected_pp:.1} Hz ({:+.2} %)", 100.0 * error);
        let mid = receptance(&w, x_mid, &[f_pp])[0];
        let over = receptance(&w, centre(&w), &[f_pp])[0];
        println!("  at f_pp: mid-span {mid:.3e} m/N, over sleeper {over:.3e} m/N");
        assert!(over < 0.05 * mid);
        errors.push(error.abs());
    }
    assert!(errors[0] < 0.01 && errors[1] < 0.005 && errors[0] > 8.0 * errors[1]);
    let w = window(&p, 24, 2);
    let x_mid = centre(&w) + 0.3;
    let f_track = peak_frequency(|f| receptance(&w, x_mid, f), 20.0, 400.0, 5.0);
    let expected_track = common::layered_cut_on(&p);
    println!("track resonance {f_track:.1} Hz vs the layered cut-on {expected_track:.1} Hz");
    assert!((f_track / expected_track - 1.0).abs() < 0.25);
    assert!((20.0..150.0).contains(&f_track));
}

/// A load ramped on smoothly and held: the Newmark steps settle on the direct static solution
/// (to 0.5 %: the track resonance decays by e⁻¹⁰ within the hold).
#[test]
fn time_stepping_settles_on_the_static_solution() {
    let p = params();
    let mut w = window(&p, 40, 2);
    let x = centre(&w) + 0.2;
    let reference = static_vertical(&mut w, x);
    let mut w = window(&p, 40, 2);
    let ramp = 0.05;
    for s in 0..3000 {
        let t = s as f64 * STEP;
        let u = (t / ramp).min(1.0);
        let force = WHEEL_LOAD * u * u * (3.0 - 2.0 * u);
        w.step(&[vertical(x, 0, force)]);
    }
    let point = w.rail_point(0, x);
    println!(
        "settled {:.5} mm vs static {:.5} mm",
        1e3 * point.vertical,
        1e3 * reference
    );
    assert!((point.vertical / reference - 1.0).abs() < 0.005);
    assert!(point.vertical_rate.abs() < 1e-5);
}

/// A load moving at 20 m/s through a window that follows it (margin 10 m, the default) gives
/// the same rail deflection under the load as a window long enough never to move: the window's
/// ends and its moves do not disturb the result (< 0.5 % of the deflection).
#[test]
fn a_following_window_matches_a_long_fixed_window() {
    let p = params();
    let speed = 20.0;
    let margin = p.moving_window.margin;
    let mut long = window(&p, 200, 2);
    let mut moving = TrackWindow::new(&p, 40, 2, 0.0, STEP);
    let start = 15.0;
    let load = |x| vertical(x, 0, WHEEL_LOAD);
    long.set_static(&[load(start)]);
    moving.set_static(&[load(start)]);
    let (mut worst, mut moves) = (0.0f64, 0);
    for s in 0..4000 {
        let x = start + speed * (s as f64 + 0.5) * STEP;
        moves += moving.follow(x, x, margin);
        long.step(&[load(x)]);
        moving.step(&[load(x)]);
        let (a, b) = (
            long.rail_point(0, x).vertical,
            moving.rail_point(0, x).vertical,
        );
        worst = worst.max((b / a - 1.0).abs());
    }
    println!("window moved {moves} bays; worst deviation {worst:.2e}");
    assert!(moves > 0, "the window must have moved");
    assert!(worst < 0.005);
}

/// With the loaded element's clamped deflection added (`element_compliance`), the static
/// deflection under a load anywhere in a bay is converged already at one element per bay:
/// within 0.05 % of four elements per bay at the sleeper, a quarter and half way between
/// (without it, one element per bay is ≈ 1 % stiff at mid-span).
#[test]
fn the_element_compliance_makes_one_element_per_bay_exact_in_statics() {
    let p = params();
    let deflection = |elements: usize, offset: f64, with_local: bool| {
        let mut w = window(&p, 40, elements);
        let x = centre(&w) + offset;
        let nodal = static_vertical(&mut w, x);
        nodal
            + if with_local {
                w.element_compliance(x) * WHEEL_LOAD
            } else {
                0.0
            }
    };
    for offset in [0.0, 0.15, 0.3] {
        let reference = deflection(4, offset, true);
        let one = deflection(1, offset, true) / reference - 1.0;
        let bare = deflection(1, offset, false) / reference - 1.0;
        println!(
            "offset {offset}: one element {one:+.2e}, without the element compliance {bare:+.2e}"
        );
        assert!(one.abs() < 5e-4);
    }
}

/// The creep damper a wheel holds against the rail head's lateral motion (window.rs, "Creep
/// damping"), taken implicitly in the lateral step: a lateral head force F₀ applied through a
/// damper c to a fixed wheel, the load computed with the head velocity the wheel last saw
/// (F₀ − c u_seen, as a wheel's creep force is), moves the head as the first-order lag
/// c ẏ + k y = F₀ of the rail's static lateral head stiffness k: y = y_s (1 − e^(−t/τ)),
/// τ = c/k. Here c = 2×10⁶ N s/m (f₂₂/V at ≈ 8 m/s), c H / m ≈ 50 for the head’s ≈ 17 kg at
/// the lateral step H = 4×10⁻⁴ s: explicit, the loop diverges in a few steps. Tolerance 2 % of
/// y_s at t = τ, 1 % at 4τ: the rail's inertia and its pads' damping lag the quasi-static
/// solution by a few milliseconds against τ ≈ 130 ms (k ≈ 16 MN/m).
#[test]
fn a_creep_damper_on_the_rail_head_lags_its_deflection_by_c_over_k() {
    let p = params();
    let mut w = window(&p, 40, p.moving_window.elements_per_bay);
    let x = centre(&w) + 0.17;
    let head = |lateral, lateral_damping, lateral_rate| RailLoad {
        x,
        rail: 1,
        lateral,
        lateral_damping,
        lateral_rate,
        ..Default::default()
    };
    w.set_static(&[head(LATERAL_FORCE, 0.0, 0.0)]);
    let settled = w.rail_point(1, x).lateral;
    let k = LATERAL_FORCE / settled;
    let c = 2.0e6;
    let tau = c / k;
    let mut w = window(&p, 40, p.moving_window.elements_per_bay);
    let steps = (4.0 * tau / STEP).round() as usize;
    let mut worst = [0.0f64; 2];
    for s in 1..=steps {
        let seen = w.rail_point(1, x).lateral_rate;
        w.step(&[head(LATERAL_FORCE - c * seen, c, seen)]);
        let t = s as f64 * STEP;
        let y = w.rail_point(1, x).lateral;
        assert!(y.is_finite(), "diverged at {t} s");
        let lag = settled * (1.0 - (-t / tau).exp());
        let error = (y - lag).abs() / settled;
        let k = usize::from(t > tau);
        worst[k] = worst[k].max(error);
    }
    println!(
        "k {:.1} MN/m, τ {:.1} ms: largest departure from the lag {:.2} % up to τ, {:.2} % after",
        k * 1e-6,
        tau * 1e3,
        100.0 * worst[0],
        100.0 * worst[1]
    );
    assert!(worst[0] < 0.02, "{worst:?}");
    assert!(worst[1] < 0.01, "{worst:?}");
}
