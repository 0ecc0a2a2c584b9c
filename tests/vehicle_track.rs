//! A single wheelset on elastic track (`heavy_haul_train::vehicle::track_coupling`): the C80
//! wheelset (LM on CHN75) on two rails of Zhai's ballasted 75 kg/m track, against the static
//! solution of the track and against the same wheelset on rigid track. Each test states its
//! tolerance and why; the measured figures are printed
//! (`cargo test --release --test vehicle_track -- --nocapture`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use heavy_haul_train::track::{PointLoad, TrackParams, VerticalTrack};
use heavy_haul_train::vehicle::contact::*;
use heavy_haul_train::vehicle::track_coupling::WheelsetOnTrack;
use heavy_haul_train::vehicle::wheelset::*;
use heavy_haul_train::vehicle::WagonK6;
use heavy_haul_train::wheel_rail::creep::KalkerTable;
use heavy_haul_train::wheel_rail::*;

/// The common step of wheelset and rails [s].
const STEP: f64 = 1e-5;

fn resources() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")
}

fn track() -> TrackParams {
    TrackParams::load(&resources().join("track/ballasted_75kg.toml")).unwrap()
}

/// The loaded C80 wheelset (adapter pads to a centred body) with LM on CHN75 at 1:40, gauge
/// 1435 mm at 16 mm, flange-back 1353 mm, r0 = 420 mm; a ±5 mm table (the runs stay centred).
fn c80_lm() -> Wheelset {
    let p = resources().join("profiles");
    let rail = read_profile(&p.join("CHN75.csv")).unwrap();
    let wheel = read_profile(&p.join("LM.csv")).unwrap();
    let mut cfg = ContactConfig::manchester_benchmark();
    cfg.gauge_height = 0.016;
    cfg.flange_back = 1.353;
    cfg.nominal_radius = 0.420;
    cfg.cant = RailCant::parse("1:40").unwrap();
    let model = ContactModel::new(&wheel, &rail, cfg).unwrap();
    let kalker =
        KalkerTable::load(&resources().join("contact/kalker_linear_coefficients.toml")).unwrap();
    let g =
        ContactGeometry::build(&model, 5e-3, 0.1e-3, 0.0, &Material::default(), &kalker).unwrap();
    let wagon = WagonK6::load(&resources().join("vehicles_3d/C80_K6_loaded.toml")).unwrap();
    Wheelset::new(
        WheelsetParams::c80(&wagon),
        Arc::new(g),
        ContactParams::new(Tread::Worn, 0.42),
    )
}

/// Static rail deflection of a fresh track under one wheel load at x [m].
fn static_deflection(track: &TrackParams, x: f64, load: f64) -> f64 {
    let mut rail = VerticalTrack::new(track);
    rail.set_static(&[PointLoad { x, force: load }]);
    rail.rail_displacement(x)
}

fn inputs(speed: f64) -> WheelsetInputs {
    WheelsetInputs {
        speed,
        ..Default::default()
    }
}

/// With the rails at rest the elastic-track hooks are the rigid-track element exactly, and the
/// coupled model refuses a step beyond the track's stable step (4.3e-5 s) at start-up.
#[test]
fn rigid_rails_reproduce_the_rigid_element_and_the_step_is_checked() {
    let ws = c80_lm();
    let pose = ws.rest_state(1e-3).unwrap().pose;
    let rates = WheelsetRates {
        speed: 10.0,
        lateral: 0.01,
        vertical: -0.002,
        roll: 0.001,
        yaw: 0.003,
    };
    let rigid = ws.contact().evaluate(&pose, &rates, -500.0).unwrap();
    let on_rails = ws
        .contact()
        .evaluate_on_rails(&pose, &rates, &RailMotion::default(), -500.0)
        .unwrap();
    assert_eq!(rigid, on_rails);
    // A rail 0.1 mm down on the left lowers the approach by 0.1 mm·cos δ.
    let rails = RailMotion {
        displacement: [1e-4, 0.0],
        velocity: [0.0; 2],
        compliance: [0.0; 2],
        gauge_widening: 0.0,
        lateral_velocity: [0.0; 2],
    };
    let a = ws.contact().contact_state(&pose, &rates).unwrap();
    let b = ws
        .contact()
        .contact_state_on_rails(&pose, &rates, &rails)
        .unwrap();
    let drop = a.wheels[LEFT].approach - b.wheels[LEFT].approach;
    assert!((drop - 1e-4 * a.wheels[LEFT].normal[2]).abs() < 1e-18);
    assert_eq!(a.wheels[RIGHT], b.wheels[RIGHT]);
    let too_big = std::panic::catch_unwind(|| WheelsetOnTrack::new(c80_lm(), &track(), 18.0, 1e-4));
    assert!(too_big.is_err());
}

/// A rail head moving outward at u under a wheel: the wheel's slip relative to it drops by
/// u·cos δ along the contact's lateral tangent (the other wheel's contact unchanged), and the
/// wheel's lateral force on the rail, Q, by `rail_lateral_damping`·u, the tangent of the
/// saturated creep law f₂₂ cos²δ / V · ∂F_y/∂L_y: to 0.1 % over u = 0.1 mm/s (a centred
/// wheelset at 15 m/s, whose spin creepage already saturates the law by a few per cent).
#[test]
fn the_rail_heads_lateral_velocity_enters_the_slip_as_a_creep_damper() {
    let ws = c80_lm();
    let pose = ws.rest_state(0.0).unwrap().pose;
    let rates = WheelsetRates {
        speed: 15.0,
        ..Default::default()
    };
    let u = 1e-4;
    let moving = |i: usize| {
        let mut rails = RailMotion::default();
        rails.lateral_velocity[i] = u;
        rails
    };
    let still = ws.contact().contact_state(&pose, &rates).unwrap();
    for i in [LEFT, RIGHT] {
        let state = ws
            .contact()
            .contact_state_on_rails(&pose, &rates, &moving(i))
            .unwrap();
        let w = &still.wheels[i];
        let change = state.wheels[i].slip[1] - w.slip[1];
        assert!(
            (change + SIDE_SIGN[i] * u * w.tangent[1]).abs() < 1e-15,
            "{change}"
        );
        assert_eq!(state.wheels[1 - i], still.wheels[1 - i]);
    }
    let torque = 0.0;
    let at = |rails: &RailMotion| {
        ws.contact()
            .evaluate_on_rails(&pose, &rates, rails, torque)
            .unwrap()
    };
    let base = at(&RailMotion::default());
    for i in [LEFT, RIGHT] {
        let w = &base.wheels[i];
        let slope = (at(&moving(i)).wheels[i].lateral - w.lateral) / u;
        println!(
            "wheel {i}: dQ/du {slope:.4e}, damping {:.4e} N s/m",
            w.rail_lateral_damping
        );
        assert!((slope / -w.rail_lateral_damping - 1.0).abs() < 1e-3);
    }
}

/// Dropped onto undeflected elastic track (rigid-track rest state, rails at rest) at standstill,
/// the wheelset settles within 0.5 s (the track's damping) to half the axle load on each wheel
/// and the rails' static deflection under it. Tolerances: wheel loads 0.5 % (the brief; the
/// residual oscillation after 0.5 s is far smaller), deflection against the track's direct
/// static solve 2 % (the brief; it is the same model, so only the decay of the drop remains).
/// The coupled `set_static` lands on the same state (axle height within 1 % of the deflection).
/// Against the Winkler closed form, which has no ballast shear coupling (it stiffens the track
/// by ≈ 5 %, printed), the coupled static state on the track with the shear coupling off
/// deflects within 2 % of w₀ = Pβ/(2k_f) (discrete supports: −0.2 % over a sleeper,
/// tests/track.rs).
#[test]
fn dropped_wheelset_settles_to_the_static_track_deflection() {
    let p = track();
    let ws = c80_lm();
    let wheel_load = 0.5 * ws.params().axle_load();
    let rest = ws.rest_state(0.0).unwrap();
    let x = 18.0; // the centre sleeper
    let mut sys = WheelsetOnTrack::new(ws, &p, x, STEP);
    sys.set_wheelset_state(rest);
    let (mut peak, mut min_load) = (0.0f64, f64::INFINITY);
    let steps = (0.5 / STEP).round() as usize;
    let mut tail = [0.0; 2];
    let tail_steps = 1000;
    for n in 0..steps {
        sys.advance(&inputs(0.0)).unwrap();
        let l = sys.wheel_loads();
        peak = peak.max(l[LEFT]);
        min_load = min_load.min(l[LEFT]);
        if n >= steps - tail_steps {
            tail[0] += l[0] / tail_steps as f64;
            tail[1] += l[1] / tail_steps as f64;
        }
    }
    let w = sys.rail_motion().displacement;
    let w_static = static_deflection(&p, x, wheel_load);
    let w_winkler = p.winkler_deflection(wheel_load);
    println!(
        "drop: wheel load peak {:.1} kN, min {:.1} kN; after 0.5 s P = {:.3}/{:.3} kN \
         (static {:.3} kN); w = {:.4}/{:.4} mm, direct static {:.4} mm, Winkler {:.4} mm",
        peak * 1e-3,
        min_load * 1e-3,
        tail[0] * 1e-3,
        tail[1] * 1e-3,
        wheel_load * 1e-3,
        w[0] * 1e3,
        w[1] * 1e3,
        w_static * 1e3,
        w_winkler * 1e3
    );
    assert!(peak > 1.2 * wheel_load, "the drop is a real transient");
    for i in [LEFT, RIGHT] {
        assert!((tail[i] / wheel_load - 1.0).abs() < 5e-3, "{tail:?}");
        assert!((w[i] / w_static - 1.0).abs() < 0.02, "{w:?} vs {w_static}");
    }
    // The coupled static equilibrium is where it settled.
    let settled = *sys.wheelset().state();
    sys.set_static(0.0).unwrap();
    let z_static = sys.wheelset().state().pose.z;
    println!(
        "axle height settled {:.5} mm, set_static {:.5} mm (rigid {:.5} mm)",
        settled.pose.z * 1e3,
        z_static * 1e3,
        rest.pose.z * 1e3
    );
    assert!((settled.pose.z - z_static).abs() < 0.01 * w_static);
    assert!((z_static - (rest.pose.z - w_static)).abs() < 0.01 * w_static);
    // Winkler, shear coupling off.
    let mut winkler_track = p.clone();
    winkler_track.ballast.shear_stiffness = 0.0;
    let mut sys = WheelsetOnTrack::new(c80_lm(), &winkler_track, x, STEP);
    sys.set_static(0.0).unwrap();
    let w0 = winkler_track.winkler_deflection(wheel_load);
    let w = sys.rail_motion().displacement;
    println!(
        "shear off: w = {:.4}/{:.4} mm, Winkler {:.4} mm ({:+.2} %)",
        w[0] * 1e3,
        w[1] * 1e3,
        w0 * 1e3,
        100.0 * (w[0] / w0 - 1.0)
    );
    for wi in w {
        assert!((wi / w0 - 1.0).abs() < 0.02);
    }
}

/// Summary of a run: wheel loads and rail deflections after the start transient.
struct Run {
    /// Largest |P − P_rigid| / P_rigid over both wheels [-].
    load_deviation: f64,
    /// Largest |w − w_static(x)| / w_static(x), w_static the direct static solve at x [-].
    deflection_deviation: f64,
    /// Mean of P_L + P_R over the whole run [N].
    mean_total: f64,
    /// Largest |z − z_static| [m] and |ż| [m/s] of the wheelset.
    max_z_offset: f64,
    max_z_rate: f64,
}

/// Runs the wheelset from the coupled static state at x0 at `speed` for `duration`, with the
/// rigid-track wheelset alongside; after `transient` compares the wheel loads, and every 1000
/// steps the rail deflection under the wheel against the direct static solve at that x.
fn run(speed: f64, x0: f64, duration: f64, transient: f64) -> Run {
    let p = track();
    let ws = c80_lm();
    let mut rigid = ws.clone();
    rigid.set_state(rigid.rest_state(0.0).unwrap());
    let mut sys = WheelsetOnTrack::new(ws, &p, x0, STEP);
    sys.set_static(0.0).unwrap();
    let z_static = sys.wheelset().state().pose.z;
    let u = inputs(speed);
    let steps = (duration / STEP).round() as usize;
    let mut out = Run {
        load_deviation: 0.0,
        deflection_deviation: 0.0,
        mean_total: 0.0,
        max_z_offset: 0.0,
        max_z_rate: 0.0,
    };
    for n in 0..steps {
        sys.advance(&u).unwrap();
        rigid.step(STEP, &u).unwrap();
        let l = sys.wheel_loads();
        assert!(l.iter().all(|l| l.is_finite()), "NaN at step {n}");
        out.mean_total += (l[0] + l[1]) / steps as f64;
        let s = sys.wheelset().state();
        out.max_z_offset = out.max_z_offset.max((s.pose.z - z_static).abs());
        out.max_z_rate = out.max_z_rate.max(s.rates[1].abs());
        if (n + 1) as f64 * STEP < transient {
            continue;
        }
        let f = rigid.forces(&u).unwrap();
        for i in [LEFT, RIGHT] {
            let dev = (l[i] / f.wheels[i].vertical - 1.0).abs();
            out.load_deviation = out.load_deviation.max(dev);
        }
        if n % 1000 == 0 {
            let x = sys.position();
            let w_static = static_deflection(&p, x, 0.5 * rigid.params().axle_load());
            for w in sys.rail_motion().displacement {
                out.deflection_deviation = out.deflection_deviation.max((w / w_static - 1.0).abs());
            }
        }
    }
    println!(
        "V = {speed} m/s over {duration} s (x {x0} → {:.2} m): max |ΔP/P| vs rigid {:.3} %, \
         max |Δw/w_static| {:.3} %, mean ΣP / axle load − 1 = {:.2e}, max |z − z_static| \
         {:.2e} m, max |ż| {:.2e} m/s",
        sys.position(),
        100.0 * out.load_deviation,
        100.0 * out.deflection_deviation,
        out.mean_total / rigid.params().axle_load() - 1.0,
        out.max_z_offset,
        out.max_z_rate
    );
    out
}

/// At 5 m/s on smooth track the wheel loads on elastic and on rigid track agree within 1 % after
/// a 50 ms start transient (the brief's figure; the sleeper-passing variation of the support
/// stiffness at 8.3 Hz is quasi-static at this speed), and the rail deflection under the wheel
/// stays within 3 % of the static one at the same position (the moving-load effect at 5 m/s,
/// far below the critical speed of several hundred m/s, is ≪ 1 %; 3 % leaves room for the
/// start transient).
#[test]
fn low_speed_wheel_loads_match_rigid_track() {
    let r = run(5.0, 15.5, 0.6, 0.05);
    assert!(r.load_deviation < 0.01);
    assert!(r.deflection_deviation < 0.03);
}

/// At 20 m/s the sleeper passing (33 Hz) starts to load the wheelset dynamically: the loads still
/// agree with rigid track within 2 % and the deflection within 3 % of static (wider than at
/// 5 m/s because of the dynamic part; measured figures printed).
#[test]
fn moderate_speed_wheel_loads_stay_close_to_rigid_track() {
    let r = run(20.0, 13.0, 0.5, 0.05);
    assert!(r.load_deviation < 0.02);
    assert!(r.deflection_deviation < 0.03);
}

/// Force sanity over 1 s at 20 m/s (x from 8 to 28 m, ≥ 8 m, 8/β, from the window's pinned
/// ends): no NaN (checked every step), bounded vertical motion (the axle stays within 0.05 mm
/// of its static height, its rate below 5 mm/s: the step is stable), and the mean of P_L + P_R
/// equals the axle load within 0.1 % — the wheelset's vertical momentum balance makes the
/// mean exact up to m·Δż/T, far below that.
#[test]
fn one_second_run_is_stable_and_carries_the_axle_load() {
    let r = run(20.0, 8.0, 1.0, 1.0);
    let axle = c80_lm().params().axle_load();
    assert!((r.mean_total / axle - 1.0).abs() < 1e-3);
    assert!(r.max_z_offset < 5e-5);
    assert!(r.max_z_rate < 5e-3);
}
