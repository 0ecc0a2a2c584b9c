//! The longitudinal train against closed forms and physical laws (VALIDATION.md, "Longitudinal
//! train"). Each test states its tolerance and why.

mod common;

use common::*;
use heavy_haul_train::brake::HeldBrake;
use heavy_haul_train::model::{BrakeSource, ProfileSource};
use heavy_haul_train::solver::gradient_force;
use heavy_haul_train::train::TrainState;

/// Runs with every input held, communication step `comm`, until `t_end` or standstill.
fn coast(model: &mut heavy_haul_train::Model, comm: f64, t_end: f64) -> f64 {
    let mut t = model.time();
    while t < t_end - 1e-12 {
        model.do_step(t, comm).unwrap();
        t = model.time();
        if model.data().train.velocity.iter().all(|&v| v == 0.0) {
            break;
        }
    }
    t
}

/// Two loaded wagons meet at a relative speed with their slack open: no force until the slack
/// has closed; then the gears close on the loading curve until the relative kinetic energy is
/// absorbed, and open on the unloading curve, returning its (smaller) area. The rebound speed
/// follows from the table areas: ½μΔv′² = ∫₀^{d*} F_unloading. Tolerance 0.5 %: the switching
/// band (v_f = 0.1 mm/s here) bends the loop only near the turning point.
#[test]
fn two_wagons_collide_through_slack_and_hysteresis() {
    let mut m = model_of(&[("C80_loaded", 2)]);
    m.parameters_mut().switching_speed = 1e-4;
    m.parameters_mut().v0 = 0.0;
    m.initialize(0.0);
    let dv = 1.5; // closing speed [m/s]: the rear wagon runs into the front one
    m.set_train_state(TrainState {
        displacement: vec![0.0, 0.0],
        velocity: vec![0.0, dv],
    })
    .unwrap();
    let inertia = m.train().inertia.clone();
    let mu = inertia[0] * inertia[1] / (inertia[0] + inertia[1]);
    let slack = m.parameters().slack;
    let curve = m.train().curve(0).clone();
    let comm = 1e-4;
    let mut t = 0.0;
    let mut max_deflection: f64 = 0.0;
    let mut force_before_slack_closed: f64 = 0.0;
    loop {
        m.do_step(t, comm).unwrap();
        t = m.time();
        let x = m.data().train.stroke(0);
        if -x < slack {
            force_before_slack_closed =
                force_before_slack_closed.max(m.data().coupler_force[0].abs());
        }
        max_deflection = max_deflection.max(-x - slack);
        // Separated again: the relative speed is the rebound speed.
        if -x < slack && m.data().train.stroke_rate(0) > 0.0 && max_deflection > 0.0 {
            break;
        }
        assert!(t < 5.0, "no rebound within 5 s");
    }
    assert!(
        force_before_slack_closed < 1e-9,
        "force inside the slack: {force_before_slack_closed}"
    );
    // No brakes or resistance at relative motion? Resistance acts on both (both move forward
    // slowly); it is negligible over the < 1 s of the impact compared with the gear forces.
    let energy = 0.5 * mu * dv * dv;
    let loading_area = integrate(&|d| curve.loading_force(d), 0.0, max_deflection, 1e-6);
    assert!(
        (loading_area - energy).abs() < 5e-3 * energy,
        "absorbed {loading_area} J on loading vs relative kinetic energy {energy} J"
    );
    let returned = integrate(&|d| curve.unloading_force(d), 0.0, max_deflection, 1e-6);
    let rebound = m.data().train.stroke_rate(0);
    let expected = (2.0 * returned / mu).sqrt();
    assert!(
        (rebound - expected).abs() < 5e-3 * expected,
        "rebound {rebound} m/s vs {expected} m/s from the unloading area"
    );
}

/// Two wagons on one coupler whose gears are linear springs without hysteresis (unloading =
/// loading, a 1 N preload) and no slack oscillate with ω = sqrt(k·(m₁+m₂)/(m₁·m₂)), k the
/// connection's stiffness (two gears of stiffness k_g in series: k = k_g/2) and m the inertia
/// masses. Measured from 20 zero crossings of the stroke; tolerance 1e-4 (symplectic Euler's
/// frequency error at ωh = 0.01 is ~1e-5).
#[test]
fn two_wagons_on_a_linear_coupler_oscillate_at_the_closed_form_frequency() {
    let k_gear = 10.0e6; // N/m
    let stroke = 0.2;
    let gear = format!(
        "name = \"TEST\"\nstroke = {stroke}\n[loading]\nstroke = [0.0, {stroke}]\nforce = [1.0, {}]\n[unloading]\nloading_fraction = 1.0\n",
        1.0 + k_gear * stroke
    );
    let mut m = model_with_gear(&gear, 2);
    m.parameters_mut().slack = 0.0;
    m.parameters_mut().v0 = 0.0;
    m.initialize(0.0);
    m.set_train_state(TrainState {
        displacement: vec![0.0, 0.0],
        velocity: vec![0.05, -0.05],
    })
    .unwrap();
    let inertia = m.train().inertia.clone();
    let k = 0.5 * k_gear;
    let omega = (k * (inertia[0] + inertia[1]) / (inertia[0] * inertia[1])).sqrt();
    let (mut t, h) = (0.0, 1e-3);
    let mut crossings = Vec::new();
    let mut previous = m.data().train.stroke(0);
    while crossings.len() < 21 {
        m.do_step(t, h).unwrap();
        t = m.time();
        let x = m.data().train.stroke(0);
        if previous != 0.0 && (x > 0.0) != (previous > 0.0) {
            // Linear interpolation of the crossing time within the step.
            crossings.push(t - h * x / (x - previous));
        }
        previous = x;
        assert!(t < 60.0);
    }
    let half_periods = (crossings[20] - crossings[0]) / 20.0;
    let measured = std::f64::consts::PI / half_periods;
    assert!(
        (measured - omega).abs() < 1e-4 * omega,
        "ω = {measured} rad/s vs {omega} rad/s"
    );
}

/// A quasi-static closing–opening cycle of one MT-2 + MT-2 connection to full stroke stores the
/// area under the loading curves (2 × 54.5 kJ for the tabled MT-2) and dissipates the area
/// between loading and unloading (80 % of it, MT-2 rating ≥ 80 %). Integrated by the
/// trapezoidal rule over the force law itself at 10 μm steps; tolerance 0.1 %.
#[test]
fn quasi_static_gear_cycle_dissipates_the_loop_area() {
    let m = model_of(&[("C80_loaded", 2)]);
    let law = m.parameters().connection_law();
    let curve = m.train().curve(0);
    let (slack, full) = (law.slack, curve.full_stroke);
    let steps = 20_000;
    let mut stored = 0.0;
    let mut returned = 0.0;
    for k in 0..steps {
        let (x0, x1) = (
            slack + full * k as f64 / steps as f64,
            slack + full * (k + 1) as f64 / steps as f64,
        );
        // Closing (stretching) at 0.1 m/s, then opening at 0.1 m/s: both outside the band.
        stored += 0.5 * (curve.force(x0, 0.1, &law) + curve.force(x1, 0.1, &law)) * (x1 - x0);
        returned += 0.5 * (curve.force(x0, -0.1, &law) + curve.force(x1, -0.1, &law)) * (x1 - x0);
    }
    let one_gear_table = 54_530.0; // trapezoids of the MT-2 loading table [J]
    assert!(
        (stored - 2.0 * one_gear_table).abs() < 1e-3 * stored,
        "stored {stored} J"
    );
    let absorption = 1.0 - returned / stored;
    assert!((absorption - 0.8).abs() < 1e-3, "absorption {absorption}");
}

/// Closed form of a braked vehicle's stop at a constant brake cylinder pressure:
/// s = ∫ m_eff v dv / (F_b(v) + F_r(v) + m g sin(arctan i)), t = ∫ m_eff dv / (…), v₀ → 0,
/// by adaptive quadrature to 1e-9. The model's fixed-step integration is first-order: the
/// tolerance 1e-3 (relative) is ten times its error at the default 1 ms step.
#[test]
fn one_braked_wagon_stops_where_the_closed_form_says() {
    for gradient in [0.0, 0.004, -0.004, -0.012] {
        let mut m = model_of(&[("C80_loaded", 1)]);
        let p = 420e3;
        m.inputs_mut().bc_pressure[0] = p;
        m.inputs_mut().gradient[0] = gradient;
        m.initialize(0.0);
        let v0 = m.parameters().v0;
        let t_stop = coast(&mut m, 0.01, 300.0);
        let s = m.data().train.displacement[0];

        let vt = &m.config().vehicles[0];
        let brake = HeldBrake::at_pressure(&vt.brake, p, 1.0);
        let mass = vt.mass;
        let inertia = m.train().inertia[0];
        let resistance = m.train().resistance[0];
        let retarding =
            |v: f64| brake.force(v) + resistance.force(v) + gradient_force(mass, gradient);
        let s_ref = integrate(&|v| inertia * v / retarding(v), 0.0, v0, 1e-9);
        let t_ref = integrate(&|v| inertia / retarding(v), 0.0, v0, 1e-9);
        assert!(
            (s - s_ref).abs() < 1e-3 * s_ref,
            "i = {gradient}: s = {s} m vs {s_ref} m"
        );
        // The stop is detected at the communication step that reaches zero speed.
        assert!(
            (t_stop - t_ref).abs() < 1e-3 * t_ref + 0.01,
            "i = {gradient}: t = {t_stop} s vs {t_ref} s"
        );
    }
}

/// A braked wagon at rest on a ramp stays exactly at rest when gravity is within the holding
/// force φ(0)·K, and rolls down when it is not. Exact: zero speed, unchanged position.
#[test]
fn braked_wagon_on_a_ramp_holds_within_its_holding_force() {
    for (pressure, gradient, holds) in [
        (420e3, -0.012, true),
        (420e3, 0.012, true),
        (30e3, -0.012, false),
    ] {
        let mut m = model_of(&[("C80_loaded", 1)]);
        m.parameters_mut().v0 = 0.0;
        m.inputs_mut().bc_pressure[0] = pressure;
        m.inputs_mut().gradient[0] = gradient;
        m.initialize(0.0);
        let vt = &m.config().vehicles[0];
        let hold = HeldBrake::at_pressure(&vt.brake, pressure, 1.0).force(0.0);
        let pull = gradient_force(vt.mass, gradient).abs();
        assert_eq!(
            hold > pull,
            holds,
            "case set-up: hold {hold} N, pull {pull} N"
        );
        let mut t = 0.0;
        for _ in 0..2000 {
            m.do_step(t, 0.01).unwrap();
            t = m.time();
        }
        let (u, v) = (m.data().train.displacement[0], m.data().train.velocity[0]);
        if holds {
            assert_eq!((u, v), (0.0, 0.0), "p = {pressure}, i = {gradient}: crept");
        } else {
            assert!(
                v * gradient.signum() < -0.1,
                "p = {pressure}, i = {gradient}: did not roll down (v = {v})"
            );
        }
    }
}

/// The whole train at rest on a −12 ‰ ramp under full brakes stays at rest: the coupler forces
/// that the gradient builds up are held by the brakes of every wagon.
#[test]
fn braked_train_at_rest_on_a_ramp_stays_at_rest() {
    let mut m = default_model();
    m.parameters_mut().v0 = 0.0;
    m.parameters_mut().profile_source = ProfileSource::BuiltIn;
    m.parameters_mut().profile.grade_before = -0.012;
    m.parameters_mut().profile.grade_after = -0.012;
    let maxima = SyntheticBrake::default().maxima(m.config());
    m.inputs_mut().bc_pressure.copy_from_slice(&maxima);
    m.initialize(0.0);
    let mut t = 0.0;
    for _ in 0..500 {
        m.do_step(t, 0.01).unwrap();
        t = m.time();
    }
    assert!(m.data().train.velocity.iter().all(|&v| v == 0.0));
    assert!(m.data().train.displacement.iter().all(|&u| u == 0.0));
}

/// Momentum balance of the whole train at every step of an emergency braking on the concave
/// curve (brakes, resistance, gravity on a varying gradient, gears through every regime):
/// Σ m_eff,i·a_i = Σ F_ext,i, the coupler forces cancelling pairwise. Tolerance: rounding,
/// 1e-9 of the sum of the magnitudes.
#[test]
fn momentum_balance_holds_at_every_step() {
    let mut m = default_model();
    set_line(&mut m, -0.004, 0.004);
    let brake = SyntheticBrake {
        wave_speed: 70.0,
        ..Default::default()
    };
    let mut checked = 0;
    run_emergency(&mut m, &brake, 0.01, 90.0, |m| {
        let inertia = &m.train().inertia;
        let a = &m.data().vehicle.acceleration;
        let f = m.last_external_forces();
        let lhs: f64 = inertia.iter().zip(a).map(|(m, a)| m * a).sum();
        let rhs: f64 = f.iter().sum();
        let scale: f64 = inertia
            .iter()
            .zip(a)
            .map(|(m, a)| (m * a).abs())
            .sum::<f64>()
            + f.iter().map(|x| x.abs()).sum::<f64>();
        assert!(
            (lhs - rhs).abs() <= 1e-9 * scale.max(1.0),
            "t = {}: {lhs} vs {rhs}",
            m.time()
        );
        checked += 1;
    });
    assert!(checked > 5000);
}

/// Two equal loaded wagons, the front one braked at a held 300 kPa, the rear one not: once the
/// slack has closed they decelerate together, and the coupler must carry what makes their
/// decelerations equal, T = (m₁E₀ − m₀E₁)/(m₀ + m₁) (E the external forces, the realised brake
/// and resistance). Checked at 1 and 5 ms, to 0.1 % of T: the brake's friction was once
/// projected after the implicit band damping, which let the damping carry h·c·Δa too much (at
/// 4 ms the force came out 6 % high, at 1 ms 1.5 %), a first-order error in the step that moved
/// the level run's peak tension by 0.7 % per millisecond.
#[test]
fn issue_23_a_braked_pair_carries_the_quasi_static_coupler_force_at_any_step() {
    for h in [1e-3, 5e-3] {
        let mut m = model_of(&[("C80_loaded", 2)]);
        m.parameters_mut().step_size = h;
        m.initialize(0.0);
        m.inputs_mut().bc_pressure[0] = 300e3;
        m.inputs_mut().bc_pressure[1] = 0.0;
        let inertia = m.train().inertia.clone();
        let mut t = 0.0;
        for check in [15.0, 20.0, 25.0] {
            while t < check - 1e-9 {
                m.do_step(t, 0.01).unwrap();
                t = m.time();
            }
            let e = m.last_external_forces();
            let expected = (inertia[1] * e[0] - inertia[0] * e[1]) / (inertia[0] + inertia[1]);
            let got = m.data().coupler_force[0];
            assert!(expected < -10e3, "the pair is in compression: {expected}");
            assert!(
                (got - expected).abs() < 1e-3 * expected.abs(),
                "h = {h} s, t = {t} s: coupler force {got:.1} N, quasi-static {expected:.1} N"
            );
        }
    }
}

/// Halving the internal step changes the peak tensile and compressive coupler forces by less
/// than 0.5 % on all six line conditions and on the slow-wave level run (MODEL.md §9 asks for
/// 1 %; at the default 5 ms the largest change measured is 0.2 %, the slow wave's compression,
/// whose run-in impacts are what a longer step resolves worst: 12 % off at 10 ms).
#[test]
fn default_step_is_converged() {
    let mut cases: Vec<(String, f64, f64, f64)> = LINE_CONDITIONS
        .iter()
        .map(|(n, a, b)| (n.to_string(), *a, *b, 250.0))
        .collect();
    cases.push(("level, slow wave".into(), 0.0, 0.0, 70.0));
    for (name, a, b, wave) in cases {
        let brake = SyntheticBrake {
            wave_speed: wave,
            ..Default::default()
        };
        let run = |step_scale: f64| {
            let mut m = default_model();
            set_line(&mut m, a, b);
            let h = m.parameters().step_size * step_scale;
            m.parameters_mut().step_size = h;
            run_emergency(&mut m, &brake, 0.01, 150.0, |_| {})
        };
        let (full, half) = (run(1.0), run(0.5));
        let dt = (full.max_tension - half.max_tension).abs() / half.max_tension;
        let dc = (full.max_compression - half.max_compression).abs() / half.max_compression;
        assert!(
            dt < 0.005,
            "{name}: peak tension {} vs {} kN",
            full.max_tension / 1e3,
            half.max_tension / 1e3
        );
        assert!(
            dc < 0.005,
            "{name}: peak compression {} vs {} kN",
            full.max_compression / 1e3,
            half.max_compression / 1e3
        );
        assert!((full.stop_distance - half.stop_distance).abs() < 1e-3 * half.stop_distance);
    }
}

/// A single wagon coasting (no brakes) over the built-in convex vertical curve feels, at every
/// step, the gradient of Eq. 11 at its centre: m_eff·a = −m g sin(arctan i(s)) − F_r(v).
/// Tolerance: the gradient changes along the 1 ms step by ≤ v·h/R ≈ 2e-6 ‰: 1e-6 relative.
#[test]
fn coasting_wagon_feels_the_vertical_curve_gradient() {
    let mut m = model_of(&[("C80_loaded", 1)]);
    {
        let p = m.parameters_mut();
        p.profile_source = ProfileSource::BuiltIn;
        p.profile.grade_before = 0.004;
        p.profile.grade_after = -0.004;
        p.profile.change_point = 200.0;
        p.profile.radius = 10_000.0;
        p.step_size = 0.01; // one internal step per communication step: a is its acceleration
    }
    m.initialize(0.0);
    let profile = m.parameters().profile;
    let mass = m.config().vehicles[0].mass;
    let inertia = m.train().inertia[0];
    let resistance = m.train().resistance[0];
    let mut t = 0.0;
    let mut on_curve = 0;
    for _ in 0..4000 {
        let s_before = m.position(0);
        let v_before = m.data().train.velocity[0];
        m.do_step(t, 0.01).unwrap();
        t = m.time();
        let i = profile.gradient(s_before);
        let expected = -(gradient_force(mass, i) + resistance.force(v_before)) / inertia;
        let a = m.data().vehicle.acceleration[0];
        assert!(
            (a - expected).abs() < 1e-9 + 1e-6 * expected.abs(),
            "s = {s_before}: a = {a} vs {expected}"
        );
        if (s_before - profile.curve_start()).abs() < profile.curve_length() / 2.0 {
            on_curve += 1;
        }
        assert!((-0.004..=0.004).contains(&i));
    }
    assert!(
        on_curve > 100,
        "the wagon must cross the curve ({on_curve} steps on it)"
    );
}

/// Station pressures are interpolated linearly along the train (by vehicle centre position)
/// between stations, and held beyond the first and last.
#[test]
fn station_pressures_interpolate_along_the_train() {
    let mut m = default_model();
    m.parameters_mut().brake_source = BrakeSource::Stations;
    let stations = m.parameters().station_vehicle.clone();
    for (k, p) in m.inputs_mut().station_pressure.iter_mut().enumerate() {
        *p = 100e3 + 40e3 * k as f64;
    }
    let pos = m.train().initial_position.clone();
    for w in stations.windows(2).zip(0..) {
        let ((a, b), k) = ((w.0[0], w.0[1]), w.1);
        for i in a..=b {
            let t = (pos[i] - pos[a]) / (pos[b] - pos[a]);
            let expected = 100e3 + 40e3 * (k as f64 + t);
            assert!((m.station_pressure_at(i) - expected).abs() < 1e-6);
        }
    }
    let last = *stations.last().unwrap();
    let n = m.config().vehicle_count();
    for i in last..n {
        assert_eq!(
            m.station_pressure_at(i),
            100e3 + 40e3 * (stations.len() - 1) as f64
        );
    }
}

/// Traction accelerates the train; dynamic brake slows a locomotive down to rest and, at
/// standstill, holds nothing and pushes nothing: it never drives it backwards.
#[test]
fn locomotive_forces_pull_and_brake_but_never_reverse() {
    let mut m = default_model();
    m.parameters_mut().v0 = 10.0;
    m.inputs_mut().loco_force[0] = 700e3;
    m.inputs_mut().loco_force[1] = 700e3;
    m.initialize(0.0);
    let mut t = 0.0;
    for _ in 0..1000 {
        m.do_step(t, 0.01).unwrap();
        t = m.time();
    }
    assert!(
        m.data().train.velocity[0] > 10.5,
        "traction must accelerate the train"
    );

    let mut loco = model_of(&[("HXD1", 1)]);
    loco.parameters_mut().v0 = 2.0;
    loco.inputs_mut().loco_force[0] = -461e3;
    loco.initialize(0.0);
    let mut t = 0.0;
    let mut stopped_at = None;
    for _ in 0..1000 {
        loco.do_step(t, 0.01).unwrap();
        t = loco.time();
        let v = loco.data().train.velocity[0];
        assert!(v >= 0.0, "driven backwards: v = {v} at t = {t}");
        if v == 0.0 && stopped_at.is_none() {
            stopped_at = Some(loco.data().train.displacement[0]);
        }
    }
    // 200 t·1.08 from 2 m/s against ≈ 463 kN: about 0.93 m, then no further motion.
    let stop = stopped_at.expect("the dynamic brake stops the locomotive");
    assert!((0.8..1.0).contains(&stop), "stopped after {stop} m");
    assert_eq!(loco.data().train.displacement[0], stop);
}

/// Energy balance of the whole train over an emergency braking with slow-wave brake curves on
/// the concave curve (gears through every regime, past full stroke): the change of kinetic
/// energy equals the work of the external forces (brakes, resistance, gravity) plus the work of
/// the coupler forces (energy dissipated in the gears and stored in them). Observed at every
/// internal step, the coupler work by the trapezoidal rule on the coupler forces. Tolerance
/// 1e-4 of the initial kinetic energy (5.5 GJ): the imbalance measured at the default step is
/// 2e-5, the trapezoidal rule's error over the sharp regime changes of the gears.
#[test]
fn energy_balance_holds_over_the_run() {
    let mut m = default_model();
    set_line(&mut m, -0.004, 0.004);
    let h = m.parameters().step_size;
    let brake = SyntheticBrake {
        wave_speed: 70.0,
        ..Default::default()
    };
    m.initialize(0.0);
    let starts = brake.start_times(&m);
    let maxima = brake.maxima(m.config());
    let inertia = m.train().inertia.clone();
    let kinetic = |m: &heavy_haul_train::Model| -> f64 {
        m.data()
            .train
            .velocity
            .iter()
            .zip(&inertia)
            .map(|(v, mi)| 0.5 * mi * v * v)
            .sum()
    };
    let ke0 = kinetic(&m);
    let (mut external_work, mut coupler_work) = (0.0, 0.0);
    let mut t = 0.0;
    while !m.stopped() {
        for i in 0..starts.len() {
            m.inputs_mut().bc_pressure[i] = brake.pressure(t + 0.5 * h, starts[i], maxima[i]);
        }
        let u_before = m.data().train.displacement.clone();
        let f_before = m.data().coupler_force.clone();
        m.do_step(t, h).unwrap();
        t = m.time();
        let d = m.data();
        let f_ext = m.last_external_forces();
        for i in 0..u_before.len() {
            external_work += f_ext[i] * (d.train.displacement[i] - u_before[i]);
        }
        for j in 0..f_before.len() {
            let dx = (d.train.displacement[j] - d.train.displacement[j + 1])
                - (u_before[j] - u_before[j + 1]);
            coupler_work -= 0.5 * (f_before[j] + d.coupler_force[j]) * dx;
        }
        assert!(t < 150.0, "the train must stop");
    }
    let ke1 = kinetic(&m);
    let imbalance = (ke1 - ke0) - (external_work + coupler_work);
    assert!(
        imbalance.abs() < 1e-4 * ke0,
        "ΔKE = {:.4} MJ, external work {:.4} MJ, coupler work {:.4} MJ: imbalance {:.4} MJ",
        (ke1 - ke0) / 1e6,
        external_work / 1e6,
        coupler_work / 1e6,
        imbalance / 1e6
    );
    // The gears dissipate: their net work on the train is negative (energy taken out).
    assert!(coupler_work < 0.0);
}
