//! The brake-system model behind HeavyHaulBrake.fmu (issue 19, item 3): the train's air brake
//! alone, the same code as the train's built-in air brake. Its pressures equal, bit for bit,
//! those of the train model with `brake.source = 3`; its `bc_step_mean` outputs fed to the
//! train model's BC inputs (`brake.source = 1`) brake the train exactly as the built-in air
//! brake does at 10 ms steps; its variable table holds only the air brake's variables; a
//! formation without an air brake has no brake-system model; and its FMU state round-trips
//! through bytes and is refused by a train instance.

mod common;

use std::sync::Arc;

use heavy_haul_train::config::TrainConfig;
use heavy_haul_train::model::{handle, ModelKind};
use heavy_haul_train::state_bytes;
use heavy_haul_train::variables::{Causality, VariableTable};
use heavy_haul_train::Model;

fn config() -> Arc<TrainConfig> {
    use std::sync::OnceLock;
    static CONFIG: OnceLock<Arc<TrainConfig>> = OnceLock::new();
    CONFIG
        .get_or_init(|| Arc::new(TrainConfig::load_default().unwrap()))
        .clone()
}

/// A copy of `from` without the air brake's parameter file.
fn copy_without_air_brake(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_without_air_brake(&e.path(), &dest);
        } else if e.file_name() != "air_brake.toml" {
            std::fs::copy(e.path(), dest).unwrap();
        }
    }
}

fn vr(table: &VariableTable, name: &str) -> u32 {
    table
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// The train model with its built-in air brake and the brake-system model, both initialized.
fn pair() -> (Model, Model) {
    let mut train = common::default_model();
    let table = VariableTable::for_model(&train);
    table
        .set_integer(&mut train, vr(&table, "brake.source"), 3)
        .unwrap();
    train.initialize(0.0);
    let mut brake = Model::brake_system(config()).unwrap();
    brake.initialize(0.0);
    (train, brake)
}

#[test]
fn pressures_equal_the_trains_built_in_air_brake_bit_for_bit() {
    for h in [0.01, 0.05, 0.013] {
        let (mut train, mut brake) = pair();
        // Emergency from the start; at 20 s release, then recharge.
        let steps = (30.0 / h) as usize;
        for k in 0..steps {
            if k == (20.0 / h) as usize {
                for m in [&mut train, &mut brake] {
                    m.inputs_mut().brake_handle[0] = handle::RELEASE;
                }
            }
            let t = train.time();
            train.do_step(t, h).unwrap();
            brake.do_step(t, h).unwrap();
            let (a, b) = (&train.data().air, &brake.data().air);
            assert_eq!(a.bp, b.bp, "BP at t = {} s, h = {h}", t + h);
            assert_eq!(a.ar, b.ar);
            assert_eq!(a.bc, b.bc);
            assert_eq!(a.arrival, b.arrival);
        }
        let a = &brake.data().air;
        assert!(
            a.arrival[211] > 5.0 && a.arrival[211] < 7.0,
            "{}",
            a.arrival[211]
        );
        assert!(
            brake
                .data()
                .train
                .velocity
                .iter()
                .all(|&v| v == train.parameters().v0),
            "the brake system does not move the train"
        );
    }
}

/// 62 s of emergency braking at communication step `h`, twice: the train on its built-in air
/// brake, and a train on BC inputs fed by the brake-system model (the brake stepped first: it
/// does not depend on the train). `check` sees both after every step (and the time).
fn fed_and_builtin(h: f64, mut check: impl FnMut(&Model, &Model, f64)) -> (Model, Model) {
    let (mut builtin, mut brake) = pair();
    let mut fed = common::default_model();
    fed.initialize(0.0);
    for _ in 0..(62.0 / h) as usize {
        let t = builtin.time();
        builtin.do_step(t, h).unwrap();
        brake.do_step(t, h).unwrap();
        fed.inputs_mut()
            .bc_pressure
            .copy_from_slice(&brake.data().air.bc_step_mean);
        fed.do_step(t, h).unwrap();
        check(&fed, &builtin, t + h);
    }
    (fed, builtin)
}

#[test]
fn the_train_fed_with_the_step_means_brakes_as_with_its_own_air_brake() {
    let (fed, builtin) = fed_and_builtin(0.01, |fed, builtin, t| {
        assert_eq!(
            fed.data().train,
            builtin.data().train,
            "train state at t = {t} s"
        );
    });
    assert!(builtin.stopped());
    assert_eq!(fed.max_compression(), builtin.max_compression());
    assert_eq!(fed.max_tension(), builtin.max_tension());

    // At 50 ms steps the pair holds each step's mean where the built-in brake holds 10 ms
    // means: the peaks move by well under 0.1 %.
    let (fed, builtin) = fed_and_builtin(0.05, |_, _, _| {});
    for (what, a, b) in [
        (
            "compression",
            fed.max_compression().0,
            builtin.max_compression().0,
        ),
        ("tension", fed.max_tension().0, builtin.max_tension().0),
    ] {
        let rel = (a - b).abs() / b;
        eprintln!("50 ms steps: peak {what} {a:.1} N against {b:.1} N ({rel:.2e})");
        assert!(rel < 1e-3, "{what}: {a} against {b}");
    }
}

#[test]
fn the_step_mean_is_the_mean_of_the_intervals() {
    let mut brake = Model::brake_system(config()).unwrap();
    brake.initialize(0.0);
    brake.do_step(0.0, 1.0).unwrap();
    let mut fine = Model::brake_system(config()).unwrap();
    fine.initialize(0.0);
    let mut sum = vec![0.0; 212];
    for k in 0..100 {
        fine.do_step(k as f64 * 0.01, 0.01).unwrap();
        for (s, p) in sum.iter_mut().zip(&fine.data().air.bc_step_mean) {
            *s += p * 0.01;
        }
    }
    assert_eq!(brake.data().air.bc, fine.data().air.bc);
    for (i, (mean, s)) in brake.data().air.bc_step_mean.iter().zip(&sum).enumerate() {
        assert!(
            (mean - s).abs() <= 1e-9 * s.abs().max(1.0),
            "vehicle {}: {mean} against {s}",
            i + 1
        );
    }
    // The leading wagon's BC rose over the second, so its mean is below its end value.
    assert!(brake.data().air.bc_step_mean[1] < brake.data().air.bc[1]);
}

#[test]
fn its_table_holds_the_air_brake_only() {
    let brake = Model::brake_system(config()).unwrap();
    let table = VariableTable::for_model(&brake);
    assert_eq!(table.kind, ModelKind::BrakeSystem);
    assert!(table.variables.iter().all(|v| v.name.starts_with("air.")
        || v.name.starts_with("loco[")
        || v.name == "brake.eot_vent"
        || v.name.contains(".air.")));
    let outputs: Vec<_> = table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    assert_eq!(outputs.len(), 212 * 5);
    assert!(table.by_name("vehicle[212].air.bc_step_mean").is_some());
    assert!(table.by_name("brake.source").is_none());
    assert!(!table
        .variables
        .iter()
        .any(|v| v.description.contains("brake.source")));
    // The train's table has no step means.
    let train = VariableTable::for_model(&common::default_model());
    assert_eq!(train.kind, ModelKind::Train);
    assert!(train.by_name("vehicle[1].air.bc_step_mean").is_none());
}

#[test]
fn a_formation_without_an_air_brake_has_no_brake_system() {
    let resources = std::env::temp_dir().join(format!("hht-brake-fmu-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&resources);
    copy_without_air_brake(
        &heavy_haul_train::config::default_resource_dir(),
        &resources,
    );
    let config = Arc::new(
        TrainConfig::load(
            &resources,
            &resources.join("formations").join("combined_2x10kt.toml"),
        )
        .unwrap(),
    );
    assert!(config.air_brake.is_none());
    let e = Model::brake_system(config).unwrap_err();
    assert!(
        e.contains("combined_2x10kt") && e.contains("no air brake"),
        "{e}"
    );
}

#[test]
fn its_state_round_trips_and_a_train_refuses_it() {
    let mut brake = Model::brake_system(config()).unwrap();
    brake.initialize(0.0);
    for k in 0..300 {
        brake.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    let bytes = state_bytes::to_bytes(&brake, brake.data());
    let back = state_bytes::from_bytes(&brake, &bytes).unwrap();
    assert_eq!(&back, brake.data());
    let train = common::default_model();
    let e = state_bytes::from_bytes(&train, &bytes).unwrap_err();
    assert!(e.message.contains("brake-system"), "{e}");
}

#[test]
fn without_the_focused_vehicles_the_brake_system_is_the_same_fmu() {
    // The brake FMU loads its formation without the 3D models (their contact tables take
    // seconds and it never runs them): the same variables, start values and guid.
    let dir = heavy_haul_train::config::default_resource_dir();
    let formation = dir.join("formations").join("combined_2x10kt.toml");
    let light = Arc::new(TrainConfig::load_without_focus(&dir, &formation).unwrap());
    assert!(light.focus.is_none() && config().focus.is_some());
    let a = VariableTable::for_model(&Model::brake_system(light.clone()).unwrap());
    let b = VariableTable::for_model(&Model::brake_system(config()).unwrap());
    assert_eq!(a.variables, b.variables);
    use heavy_haul_train::model_description::guid;
    assert_eq!(guid(&a, &light), guid(&b, &config()));
    let (mut with, mut without) = (
        Model::brake_system(config()).unwrap(),
        Model::brake_system(light).unwrap(),
    );
    with.initialize(0.0);
    without.initialize(0.0);
    for k in 0..200 {
        with.do_step(k as f64 * 0.05, 0.05).unwrap();
        without.do_step(k as f64 * 0.05, 0.05).unwrap();
    }
    assert_eq!(with.data().air, without.data().air);
}
