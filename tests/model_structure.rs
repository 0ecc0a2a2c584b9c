//! Issue 21: the ModelStructure's dependencies checked against the model through the C ABI.
//!
//! In initialization mode every known (parameter with initial="exact", input) is perturbed in
//! turn and every initial unknown read back: each one that changes must list that known in its
//! `dependencies`. After initialization, setting an input without a step must change no output
//! (the outputs are declared with no direct feedthrough). Each check runs from several base
//! configurations (the brake sources, the focus on the rigid and the elastic track), because a
//! known may matter only in some of them (the air brake's parameters only shape the outputs
//! `vehicle[i].air.*`, which every configuration shows).

mod fmi_support;

use std::collections::{BTreeMap, BTreeSet};

use heavy_haul_train::fmi::*;
use heavy_haul_train::model_description;
use heavy_haul_train::variables::{Causality, Start, VarType, Variable};

use fmi_support::{default_brake_system, default_formation, tmp_root, Fmu, Formation, Snapshot};

/// A value of a variable, typed.
#[derive(Clone, Copy, Debug)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

fn set(fmu: &Fmu, vr: u32, value: Value) -> fmi2Status {
    match value {
        Value::Real(x) => fmu.set_reals(&[vr], &[x]),
        Value::Integer(i) => fmu.set_integers(&[vr], &[i]),
        Value::Boolean(b) => unsafe {
            let b = if b { fmi2True } else { fmi2False };
            fmi2SetBoolean(fmu.c, &vr, 1, &b)
        },
    }
}

fn start_value(v: &Variable) -> Value {
    match v.start.expect("knowns have start values") {
        Start::Real(x) => Value::Real(x),
        Start::Integer(i) => Value::Integer(i),
        Start::Boolean(b) => Value::Boolean(b),
    }
}

/// Values to try instead of `current`, within the variable's min and max, nearest first.
fn candidates(v: &Variable, current: Value) -> Vec<Value> {
    let within = |x: f64| v.min.is_none_or(|m| x >= m) && v.max.is_none_or(|m| x <= m);
    match current {
        Value::Real(s) => {
            let d = if s == 0.0 { 1.0 } else { 0.1 * s.abs() };
            let mut c = vec![s + d, s - d, s + 0.01 * d, s - 0.01 * d];
            if let (Some(lo), Some(hi)) = (v.min, v.max) {
                c.push(0.5 * (lo + hi));
            }
            c.into_iter()
                .filter(|&x| within(x) && x != s)
                .map(Value::Real)
                .collect()
        }
        Value::Integer(s) => {
            let mut c = vec![s + 1, s - 1, s + 2, s - 2];
            c.extend(v.min.map(|m| m as i32));
            c.extend(v.max.map(|m| m as i32));
            c.into_iter()
                .filter(|&x| within(x as f64) && x != s)
                .map(Value::Integer)
                .collect()
        }
        Value::Boolean(b) => vec![Value::Boolean(!b)],
    }
}

/// Which reals, integers and booleans differ (as value references).
fn changed(f: &Formation, a: &Snapshot, b: &Snapshot) -> BTreeSet<u32> {
    let mut out = BTreeSet::new();
    for (vrs, diff) in [
        (
            f.vrs(VarType::Real),
            a.reals
                .iter()
                .zip(&b.reals)
                .map(|(x, y)| x != y)
                .collect::<Vec<_>>(),
        ),
        (
            f.vrs(VarType::Integer),
            a.integers
                .iter()
                .zip(&b.integers)
                .map(|(x, y)| x != y)
                .collect(),
        ),
        (
            f.vrs(VarType::Boolean),
            a.booleans
                .iter()
                .zip(&b.booleans)
                .map(|(x, y)| x != y)
                .collect(),
        ),
    ] {
        out.extend(vrs.iter().zip(diff).filter(|(_, d)| *d).map(|(vr, _)| *vr));
    }
    out
}

fn is_known(v: &Variable) -> bool {
    v.causality != Causality::Output
}

/// A base configuration: values set in initialization mode before the knowns are perturbed.
type Base = &'static [(&'static str, Value)];

const BASES: &[(&str, Base)] = &[
    ("default", &[]),
    ("stations", &[("brake.source", Value::Integer(2))]),
    ("air brake", &[("brake.source", Value::Integer(3))]),
    (
        "focus, rigid track",
        &[
            ("focus.enabled", Value::Boolean(true)),
            ("track.elastic", Value::Boolean(false)),
        ],
    ),
    (
        "focus, elastic track, irregular",
        &[
            ("focus.enabled", Value::Boolean(true)),
            ("track.elastic", Value::Boolean(true)),
            ("irregularity.enabled", Value::Boolean(true)),
        ],
    ),
];

/// An instance in initialization mode with `base` applied.
fn in_initialization(f: &Formation, base: Base) -> Fmu {
    let fmu = Fmu::new(f);
    unsafe {
        fmu.ok(
            fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            "setup",
        );
        fmu.ok(fmi2EnterInitializationMode(fmu.c), "enter init");
    }
    for &(name, value) in base {
        fmu.ok(set(&fmu, f.vr(name), value), name);
    }
    fmu
}

/// For each known that can be perturbed from `base`, the outputs that changed; and the knowns
/// that could not be perturbed (every candidate value refused in this base).
fn observed_initial_dependencies(
    f: &Formation,
    base: Base,
) -> (BTreeMap<u32, BTreeSet<u32>>, Vec<String>) {
    let fmu = in_initialization(f, base);
    let reference = fmu.snapshot();
    let mut observed = BTreeMap::new();
    let mut refused = Vec::new();
    for v in f.table.variables.iter().filter(|v| is_known(v)) {
        let vr = v.value_reference;
        let current = base
            .iter()
            .find(|(n, _)| *n == v.name)
            .map(|(_, x)| *x)
            .unwrap_or_else(|| start_value(v));
        let Some(perturbed) = candidates(v, current)
            .into_iter()
            .find(|&c| set(&fmu, vr, c) == fmi2OK)
        else {
            fmu.log.take();
            refused.push(v.name.clone());
            continue;
        };
        let after = fmu.snapshot();
        fmu.ok(set(&fmu, vr, current), &format!("restore {}", v.name));
        assert_eq!(
            fmu.snapshot(),
            reference,
            "{}: the initial values do not come back with the known's value ({perturbed:?} → {current:?})",
            v.name
        );
        let mut outputs = changed(f, &reference, &after);
        outputs.retain(|&o| !is_known(&f.table.variables[o as usize]));
        observed.insert(vr, outputs);
    }
    (observed, refused)
}

/// The declared dependencies of each initial unknown, by value reference (from the generator's
/// indices, 1-based positions in ModelVariables).
fn declared(f: &Formation) -> (BTreeMap<u32, BTreeSet<u32>>, BTreeMap<u32, BTreeSet<u32>>) {
    let structure = model_description::model_structure(&f.table);
    let to_vr = |index: usize| f.table.variables[index - 1].value_reference;
    let map = |list: &[(usize, Vec<usize>)]| {
        list.iter()
            .map(|(u, deps)| (to_vr(*u), deps.iter().map(|&k| to_vr(k)).collect()))
            .collect()
    };
    (map(&structure.outputs), map(&structure.initial_unknowns))
}

/// A name with its indices replaced by `[i]`, for grouped messages.
fn pattern(name: &str) -> String {
    let mut out = String::new();
    let mut in_index = false;
    for ch in name.chars() {
        match ch {
            '[' => {
                in_index = true;
                out.push_str("[i");
            }
            ']' => {
                in_index = false;
                out.push(']');
            }
            _ if in_index => {}
            _ => out.push(ch),
        }
    }
    out
}

/// The brake-system FMU has one configuration: the air brake.
const BRAKE_BASES: &[(&str, Base)] = &[("brake system", &[])];

#[test]
fn issue_21_initial_unknowns_declare_every_known_they_depend_on() {
    let root = tmp_root("model-structure-init");
    check_initial_dependencies(&default_formation(&root), BASES);
}

#[test]
fn issue_21_the_brake_systems_initial_unknowns_declare_their_knowns() {
    let root = tmp_root("model-structure-init-brake");
    check_initial_dependencies(&default_brake_system(&root), BRAKE_BASES);
}

#[test]
fn issue_21_no_output_depends_directly_on_an_input() {
    let root = tmp_root("model-structure-outputs");
    check_no_feedthrough(&default_formation(&root), BASES);
}

#[test]
fn issue_21_no_output_of_the_brake_system_depends_directly_on_an_input() {
    let root = tmp_root("model-structure-outputs-brake");
    check_no_feedthrough(&default_brake_system(&root), BRAKE_BASES);
}

fn check_initial_dependencies(f: &Formation, bases: &[(&str, Base)]) {
    let (_, declared_initial) = declared(f);
    let name = |vr: u32| f.table.variables[vr as usize].name.clone();
    let mut perturbed_somewhere = BTreeSet::new();
    let mut missing = Vec::new();
    for &(label, base) in bases {
        let (observed, refused) = observed_initial_dependencies(f, base);
        eprintln!(
            "{label}: {} knowns perturbed, {} refused ({})",
            observed.len(),
            refused.len(),
            refused
                .iter()
                .take(4)
                .cloned()
                .collect::<Vec<_>>()
                .join(", ")
        );
        let mut groups: BTreeMap<(String, String), usize> = BTreeMap::new();
        for (known, outputs) in &observed {
            perturbed_somewhere.insert(*known);
            for o in outputs {
                *groups
                    .entry((pattern(&name(*o)), pattern(&name(*known))))
                    .or_default() += 1;
                if !declared_initial[o].contains(known) {
                    missing.push(format!("{} on {} (base: {label})", name(*o), name(*known)));
                }
            }
        }
        for ((o, k), c) in &groups {
            eprintln!("  {c:5} {o} on {k}");
        }
    }
    assert!(
        missing.is_empty(),
        "{} observed dependencies are not declared, e.g.:\n{}",
        missing.len(),
        missing
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
    let knowns: Vec<u32> = f
        .table
        .variables
        .iter()
        .filter(|v| is_known(v))
        .map(|v| v.value_reference)
        .collect();
    // A parameter that admits one value only (focus[k].vehicle: fixed by the formation) cannot
    // be perturbed, and nothing can depend on it.
    let single_valued = |vr: u32| {
        let v = &f.table.variables[vr as usize];
        v.min.is_some() && v.min == v.max
    };
    let never: Vec<String> = knowns
        .iter()
        .filter(|&&k| !perturbed_somewhere.contains(&k) && !single_valued(k))
        .map(|&k| name(k))
        .collect();
    assert!(never.is_empty(), "knowns no base could perturb: {never:?}");
    // Sparse: far from every unknown on every known (the train: 0.07 %, the brake system, with
    // 12 knowns, 3 %), and no unknown on more than two knowns.
    let edges: usize = declared_initial.values().map(|d| d.len()).sum();
    let full = declared_initial.len() * knowns.len();
    eprintln!("declared initial dependencies: {edges} of {full} possible");
    assert!(edges * 10 < full, "{edges} of {full}: not sparse");
    assert!(declared_initial.values().all(|d| d.len() <= 2));
}

fn check_no_feedthrough(f: &Formation, bases: &[(&str, Base)]) {
    let (declared_outputs, _) = declared(f);
    assert!(declared_outputs.values().all(|d| d.is_empty()));
    let name = |vr: u32| f.table.variables[vr as usize].name.clone();
    for &(label, base) in bases {
        let fmu = in_initialization(f, base);
        unsafe { fmu.ok(fmi2ExitInitializationMode(fmu.c), "exit init") };
        // At the start and after a second of steps (the emergency brake applied, the train
        // decelerating, the focused vehicles moving).
        for t in [0.0, 1.0] {
            let mut at = 0.0;
            while at < t - 1e-9 {
                for v in f
                    .table
                    .variables
                    .iter()
                    .filter(|v| v.causality == Causality::Input)
                {
                    // Emergency everywhere the source takes it: full BC pressure, handle 4.
                    let value = match v.var_type {
                        VarType::Real if v.name.ends_with("bc_pressure") => Value::Real(4.2e5),
                        VarType::Integer if v.name.ends_with("brake_handle") => Value::Integer(4),
                        _ => continue,
                    };
                    set(&fmu, v.value_reference, value);
                }
                fmu.log.take();
                fmu.ok(fmu.step(at, 0.05), "step");
                at += 0.05;
            }
            let reference = fmu.snapshot();
            for v in f
                .table
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
            {
                let vr = v.value_reference;
                let current = match v.var_type {
                    VarType::Real => Value::Real(fmu.reals(&[vr])[0]),
                    VarType::Integer => Value::Integer(fmu.integers(&[vr])[0]),
                    VarType::Boolean => Value::Boolean(fmu.booleans(&[vr])[0] == fmi2True),
                };
                let Some(_) = candidates(v, current)
                    .into_iter()
                    .find(|&c| set(&fmu, vr, c) == fmi2OK)
                else {
                    fmu.log.take();
                    continue;
                };
                let mut outputs = changed(f, &reference, &fmu.snapshot());
                outputs.retain(|&o| !is_known(&f.table.variables[o as usize]));
                assert!(
                    outputs.is_empty(),
                    "{label}, t = {t} s: setting {} changed the outputs {:?} without a step",
                    v.name,
                    outputs.iter().take(5).map(|&o| name(o)).collect::<Vec<_>>()
                );
                fmu.ok(set(&fmu, vr, current), "restore");
            }
        }
    }
}
