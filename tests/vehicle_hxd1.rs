//! The HXD1 locomotive as a multibody model on rigid track (MODEL.md §6, VEHICLES.md §B): static
//! loads, and the body bounce against the table's check frequency.

mod common;

use common::settled_hxd1;
use heavy_haul_train::config::default_resource_dir;
use heavy_haul_train::train::GRAVITY;
use heavy_haul_train::vehicle::hxd1::car_body;
use heavy_haul_train::vehicle::multibody::{Multibody, Z};
use heavy_haul_train::vehicle::LocomotiveSection;

fn locomotive() -> (Multibody, LocomotiveSection) {
    let dir = default_resource_dir();
    let l = LocomotiveSection::load(&dir.join("vehicles_3d/HXD1_section.toml")).unwrap();
    (settled_hxd1(&l), l)
}

/// At rest the 16 wheel loads sum to the locomotive's 200 t·g and are equal.
#[test]
fn static_wheel_loads_sum_to_the_weight() {
    let (mut mb, l) = locomotive();
    mb.update_outputs().unwrap();
    let weight = 2.0 * l.section_mass() * GRAVITY;
    let total: f64 = mb.wheel_forces().iter().map(|f| f.total_vertical()).sum();
    assert!((total / weight - 1.0).abs() < 1e-6, "{total} vs {weight}");
    for f in mb.wheel_forces() {
        for w in &f.wheels {
            assert!(
                (w.vertical / (weight / 16.0) - 1.0).abs() < 1e-3,
                "{}",
                w.vertical
            );
        }
    }
}

/// Both car bodies lifted by 10 mm and released at rest bounce at the frequency of the body on
/// its secondary and primary springs in series, VEHICLES.md's check 1.28 Hz
/// (`LocomotiveSection::body_bounce_frequency`): the period between the first two upward zero
/// crossings of the body's motion agrees within 3 % (the bogie frames move with the body, which
/// the series-spring estimate neglects only partly; the dampers shift the frequency by ζ²/2).
#[test]
fn body_bounce_matches_the_series_spring_frequency() {
    let (mut mb, l) = locomotive();
    let rest = mb.state().q[car_body(0)][Z];
    let mut s = mb.state().clone();
    for sec in 0..2 {
        s.q[car_body(sec)][Z] += 0.010;
    }
    mb.set_state(s);
    let h = 1e-4;
    let mut crossings = Vec::new();
    let mut last = mb.state().q[car_body(0)][Z] - rest;
    for i in 0..40_000 {
        mb.step(h).unwrap();
        let d = mb.state().q[car_body(0)][Z] - rest;
        if last < 0.0 && d >= 0.0 {
            crossings.push((i + 1) as f64 * h);
        }
        last = d;
        if crossings.len() == 2 {
            break;
        }
    }
    assert_eq!(crossings.len(), 2, "the body did not oscillate");
    let f = 1.0 / (crossings[1] - crossings[0]);
    let expected = l.body_bounce_frequency();
    eprintln!("body bounce {f:.3} Hz, series-spring estimate {expected:.3} Hz");
    assert!(
        (f / expected - 1.0).abs() < 0.03,
        "{f:.3} Hz vs {expected:.3} Hz"
    );
}
