//! HeavyHaulBrake.fmu through the C ABI (issue 19, item 3): the one FMI glue serves the
//! brake-system model as it serves the train — a resources file naming an unknown model is
//! refused at instantiation, naming the field and the value; a handle out of range is refused
//! with the state unchanged; FMU states round-trip within the brake FMU and are refused by a
//! train instance of the same formation.

mod fmi_support;

use heavy_haul_train::fmi::*;
use heavy_haul_train::model::FMU_KIND_FILE;
use heavy_haul_train::variables::VarType;

use fmi_support::{
    default_brake_system, default_formation, formation_file, instantiate_raw, make_resources,
    tmp_root, uri, Fmu, Log,
};

#[test]
fn an_unknown_model_in_the_resources_is_refused_naming_it() {
    let root = tmp_root("brake-abi-kind");
    let dir = make_resources(&root, &formation_file("combined_2x10kt.toml"));
    std::fs::write(dir.join(FMU_KIND_FILE), "model = \"HeavyHaulTram\"\n").unwrap();
    let f = default_formation(&root.join("guid"));
    let log = Log::new();
    let c = instantiate_raw("x", fmi2CoSimulation, &f.guid, &uri(&dir), false, &log);
    assert!(c.is_null());
    let records = log.take();
    assert!(
        records.iter().any(|r| r.message.contains("'model'")
            && r.message.contains("HeavyHaulTram")
            && r.message.contains(FMU_KIND_FILE)),
        "{records:#?}"
    );
}

#[test]
fn the_brake_fmu_refuses_a_bad_handle_and_keeps_its_state() {
    let root = tmp_root("brake-abi-handle");
    let f = default_brake_system(&root);
    let fmu = Fmu::new(&f);
    fmu.init(0.0);
    for k in 0..100 {
        fmu.ok(fmu.step(k as f64 * 0.01, 0.01), "step");
    }
    let before = fmu.snapshot();
    let handle = f.vr("loco[1].brake_handle");
    assert_eq!(fmu.set_integers(&[handle], &[5]), fmi2Error);
    let records = fmu.log.take();
    assert!(
        records
            .iter()
            .any(|r| r.message.contains("loco[1].brake_handle") && r.message.contains('5')),
        "{records:#?}"
    );
    assert_eq!(fmu.snapshot(), before);
    fmu.ok(fmu.step(1.0, 0.01), "a step after the refusal");
    let bc = fmu.reals(&[f.vr("vehicle[2].air.bc")])[0];
    assert!(bc > 100e3, "the emergency goes on: BC {bc} Pa");
}

#[test]
fn brake_states_round_trip_and_a_train_instance_refuses_them() {
    let root = tmp_root("brake-abi-state");
    let brake = default_brake_system(&root.join("brake"));
    let train = default_formation(&root.join("train"));
    let a = Fmu::new(&brake);
    a.init(0.0);
    for k in 0..200 {
        a.ok(a.step(k as f64 * 0.01, 0.01), "step");
    }
    let bytes = a.serialized_state();
    let b = Fmu::new(&brake);
    b.init(0.0);
    let (status, s) = b.deserialize(&bytes);
    assert_eq!(status, fmi2OK, "{:#?}", b.log.take());
    b.set_state(s);
    b.free_state(s);
    assert_eq!(a.snapshot(), b.snapshot());
    a.ok(a.step(2.0, 0.5), "step a");
    b.ok(b.step(2.0, 0.5), "step b");
    assert_eq!(a.snapshot(), b.snapshot());

    let t = Fmu::new(&train);
    t.init(0.0);
    let (status, _) = t.deserialize(&bytes);
    assert_eq!(status, fmi2Error);
    let records = t.log.take();
    assert!(
        records.iter().any(|r| r.message.contains("brake-system")),
        "{records:#?}"
    );
    // Its variables are the brake system's: the train's value references are not there.
    assert!(brake.table.by_name("train.speed").is_none());
    let n_real = brake.vrs(VarType::Real).len();
    // Five Real parameters, two service reductions, five outputs per vehicle.
    assert_eq!(n_real, 5 + 2 + 212 * 5);
}
