#![allow(dead_code)]
#[path = "../tests/common/mod.rs"]
mod common;
use common::*;
use heavy_haul_train::variables::VariableTable;
fn main() {
    let mut cases: Vec<(String, f64, f64, bool, bool, f64)> = LINE_CONDITIONS.iter().map(|(n, a, b)| (n.to_string(), *a, *b, false, false, 1.0)).collect();
    cases.push(("eot_vent".into(), 0.0, 0.0, true, false, 1.0));
    cases.push(("radio_lost_eot".into(), 0.0, 0.0, true, true, 1.0));
    cases.push(("radio_0".into(), 0.0, 0.0, false, false, 0.0));
    cases.push(("radio_3".into(), 0.0, 0.0, false, false, 3.0));
    for (name, a, b, eot, lost, delay) in cases {
        print!("{name:>14}:");
        let mut r = (0.0, 0.0);
        for h in [0.5e-3, 1e-3, 5e-3] {
            let mut model = default_model();
            let table = VariableTable::for_model(&model);
            let vr = |n: &str| table.by_name(n).unwrap().value_reference;
            table.set_integer(&mut model, vr("brake.source"), 3).unwrap();
            if lost { table.set_boolean(&mut model, vr("air.radio_lost"), true).unwrap(); }
            table.set_real(&mut model, vr("air.radio_delay"), delay).unwrap();
            set_line(&mut model, a, b);
            model.parameters_mut().step_size = h;
            model.initialize(0.0);
            if eot { model.inputs_mut().eot_vent = true; }
            let mut t = 0.0;
            while t < 150.0 && !model.stopped() { model.do_step(t, 0.01).unwrap(); t = model.time(); }
            let (tt, _) = model.max_tension(); let (c, _) = model.max_compression();
            if h == 0.5e-3 { r = (tt, c); print!(" 0.5ms T {:.1} C {:.1}", tt/1e3, c/1e3); }
            else { print!(" | {:.0}ms T {:+.2}% C {:+.2}%", h*1e3, 100.0*(tt/r.0-1.0), 100.0*(c/r.1-1.0)); }
        }
        println!();
    }
}
