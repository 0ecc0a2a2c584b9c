//! The cross-level as a roll of the rail plane (issue 18, D1): the contact tables describe level
//! rails, so a cross-level must turn the plane the contact is evaluated in, not only raise one
//! rail and lower the other (`vehicle::multibody::CentreLine`).

mod common;

use common::settled_c80;
use heavy_haul_train::config::default_resource_dir;
use heavy_haul_train::train::GRAVITY;
use heavy_haul_train::vehicle::c80::WHEELSETS;
use heavy_haul_train::vehicle::multibody::{CentreLine, FrameInputs, Multibody, ROLL, X, Y, Z};
use heavy_haul_train::vehicle::WagonK6;

fn wagon() -> (Multibody, WagonK6) {
    let dir = default_resource_dir();
    let w = WagonK6::load(&dir.join("vehicles_3d/C80_K6_loaded.toml")).unwrap();
    (settled_c80(&w), w)
}

/// At rest on a rail plane tilted by a constant cross-level of 8 mm (θ = 5.36 mrad, about the
/// largest of FRA class-6 track), the weight's component along the plane is carried by the
/// rails: the wheelsets' lateral forces on the track sum to W·sin θ towards the low rail, the
/// wheel loads to W·cos θ (to 10⁻⁶ of the weight), no wheel leaves the tread (contact angle
/// below 0.2 rad) and no wheel loses or gains more than 5 % of its load (the body's weight
/// component at its 1.9 m centre of mass shifts about 1.5 % between the rails).
#[test]
fn issue_18_a_static_tilt_puts_w_sin_theta_on_the_track_and_no_spurious_approach() {
    let (mut mb, wagon) = wagon();
    let cross_level = 8e-3;
    for line in mb.track_shift.iter_mut() {
        line.cross_level = cross_level;
    }
    let theta = mb.plane_roll(0);
    // From the wagon turned rigidly with the plane about the centre line at rail level.
    let mut guess = mb.state().clone();
    for (q, body) in guess.q.iter_mut().zip(mb.bodies()) {
        let [_, y, z] = body.position;
        q[Y] -= theta * z;
        q[Z] += theta * y;
        q[ROLL] += theta;
    }
    mb.settle(guess.q).unwrap();
    mb.update_outputs().unwrap();
    let weight = wagon.total_mass() * GRAVITY;
    let h: f64 = mb.wheel_forces().iter().map(|f| f.lateral_force()).sum();
    let p: f64 = mb.wheel_forces().iter().map(|f| f.total_vertical()).sum();
    println!(
        "theta {:.3} mrad: sum H = {:.1} N (W sin theta = {:.1} N), sum P / W cos theta - 1 = {:.2e}",
        theta * 1e3,
        h,
        weight * theta.sin(),
        p / (weight * theta.cos()) - 1.0
    );
    // H is positive to the left; the left rail is the high one.
    assert!(
        (h + weight * theta.sin()).abs() < 1e-6 * weight,
        "sum H {h}"
    );
    assert!(
        (p - weight * theta.cos()).abs() < 1e-6 * weight,
        "sum P {p}"
    );
    let nominal = weight / 8.0;
    for (w, f) in mb.wheel_forces().iter().enumerate() {
        for wheel in &f.wheels {
            let change = wheel.vertical / nominal - 1.0;
            println!(
                "wheelset {w}: P {:.1} kN ({:+.2} %), angle {:.1} deg",
                wheel.vertical * 1e-3,
                100.0 * change,
                wheel.angle().to_degrees()
            );
            assert!(change.abs() < 0.05, "wheelset {w}: P {}", wheel.vertical);
            assert!(wheel.angle().abs() < 0.2, "wheelset {w}: flange contact");
        }
    }
}

/// The loaded wagon at 80 km/h onto a cross-level that ramps from 0 to 8 mm over 20 m and then
/// stays: it neither drifts nor flanges. Over 6 s (133 m) every wheelset stays within 0.5 mm of
/// the rolled rails' centre (flange contact is about 10 mm off; measured 0.23 mm), its lateral
/// speed in the last second is below 2 mm/s (0.05) and its Q/P below 0.1 (0.03). In the vehicle
/// frame the wheelsets sit r₀·sin θ = 2.2 mm towards the low rail, rolled by θ = 5.3 mrad.
#[test]
fn issue_18_a_wagon_on_a_cross_level_ramp_neither_drifts_nor_flanges() {
    let (mut mb, _) = wagon();
    let speed = 22.2;
    mb.frames[0] = FrameInputs {
        speed,
        ..Default::default()
    };
    let x0: Vec<f64> = WHEELSETS
        .iter()
        .map(|&b| mb.bodies()[b].position[X])
        .collect();
    let ramp = |x: f64| 8e-3 * ((x - 20.0) / 20.0).clamp(0.0, 1.0);
    let h = 2e-4;
    let steps = 30_000;
    let (mut largest, mut largest_qp, mut late_speed) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..steps {
        let t = (k as f64 + 0.5) * h;
        for (w, x) in x0.iter().enumerate() {
            mb.track_shift[w] = CentreLine {
                cross_level: ramp(x + speed * t),
                ..Default::default()
            };
        }
        mb.step(h).unwrap();
        mb.update_outputs().unwrap();
        for (w, &b) in WHEELSETS.iter().enumerate() {
            // The offset from the rolled plane's centre line: a wheelset centred on the rails
            // sits r₀·sin θ towards the low rail.
            largest = largest.max(mb.offset_from_rails(w).abs());
            if k * 6 >= steps * 5 {
                late_speed = late_speed.max(mb.state().v[b][Y].abs());
            }
            for wheel in &mb.wheel_forces()[w].wheels {
                largest_qp = largest_qp.max(wheel.derailment_coefficient());
            }
        }
    }
    println!(
        "largest offset {:.2} mm, Q/P {:.3}, lateral speed in the last second {:.2} mm/s",
        largest * 1e3,
        largest_qp,
        late_speed * 1e3
    );
    assert!(largest < 0.5e-3, "offset {largest}");
    assert!(late_speed < 2e-3, "drift {late_speed}");
    assert!(largest_qp < 0.1, "Q/P {largest_qp}");
}
