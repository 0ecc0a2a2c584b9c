//! The generated modelDescription.xml: the golden copy, the guid, the ModelStructure, and that
//! it is well-formed XML that says what the variable table says.

use std::collections::{BTreeMap, HashSet};
use std::path::Path;
use std::sync::Arc;

use quick_xml::events::Event;
use quick_xml::Reader;

use heavy_haul_train::config::TrainConfig;
use heavy_haul_train::model_description::{self, generate, guid};
use heavy_haul_train::variables::{Causality, VariableTable};
use heavy_haul_train::Model;

fn default_table() -> (Arc<TrainConfig>, VariableTable) {
    let config = Arc::new(TrainConfig::load_default().unwrap());
    let model = Model::new(config.clone());
    let table = VariableTable::for_model(&model);
    (config, table)
}

#[test]
fn generated_xml_equals_the_golden_copy() {
    let (config, table) = default_table();
    let xml = model_description::model_description(&table, &config);
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription")
        .join("modelDescription.xml");
    let golden = std::fs::read_to_string(&path).unwrap_or_default();
    if xml != golden {
        let line = xml
            .lines()
            .zip(golden.lines())
            .position(|(a, b)| a != b)
            .map(|k| k + 1)
            .unwrap_or_else(|| xml.lines().count().min(golden.lines().count()) + 1);
        panic!(
            "{} differs from the generator's output (first at line {line}).\n\
             If the change of the variables is intended, regenerate the golden copy with\n  \
             cargo run --release -p fmu-build -- --write-golden\nand commit it.",
            path.display()
        );
    }
}

#[test]
fn the_brake_systems_xml_equals_its_golden_copy() {
    let (config, _) = default_table();
    let model = Model::brake_system(config.clone()).unwrap();
    let table = VariableTable::for_model(&model);
    let xml = model_description::model_description(&table, &config);
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription")
        .join("HeavyHaulBrake.xml");
    let golden = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        xml == golden,
        "{} differs from the generator's output; regenerate with\n  cargo run --release -p fmu-build -- --write-golden",
        path.display()
    );
    let p = parse(&xml);
    assert_eq!(p.root["modelName"], "HeavyHaulBrake");
    assert_eq!(p.cosim["modelIdentifier"], "HeavyHaulBrake");
    // Another FMU than the train's: another guid.
    let (_, train) = default_table();
    assert_ne!(guid(&table, &config), guid(&train, &config));
}

#[test]
fn guid_is_the_content_hash_and_tracks_start_values() {
    let (config, table) = default_table();
    let g = guid(&table, &config);
    assert_eq!(g, guid(&table, &config), "the guid must be deterministic");
    assert_eq!(
        g,
        heavy_haul_train::hash::content_guid(generate(&table, &config, "").as_bytes())
    );
    let xml = model_description::model_description(&table, &config);
    assert!(xml.contains(&format!("guid=\"{g}\"")));
    // Another default of a parameter is another FMU.
    let mut model = Model::new(config.clone());
    model.parameters_mut().v0 = 10.0;
    let changed = VariableTable::for_model(&model);
    assert_ne!(guid(&changed, &config), g);
    // Another formation too.
    let dir = heavy_haul_train::config::default_resource_dir();
    let unit = Arc::new(
        TrainConfig::load(&dir, &dir.join("formations").join("unit_1x10kt.toml")).unwrap(),
    );
    let unit_table = VariableTable::for_model(&Model::new(unit.clone()));
    assert_ne!(guid(&unit_table, &unit), g);
}

type Attributes = BTreeMap<String, String>;
/// (attributes of ScalarVariable, type element name, attributes of the type element)
type ParsedVariable = (Attributes, String, Attributes);

/// What the test reads back from the XML.
#[derive(Default)]
struct Parsed {
    root: BTreeMap<String, String>,
    cosim: BTreeMap<String, String>,
    variables: Vec<ParsedVariable>,
    outputs: Vec<BTreeMap<String, String>>,
    initial_unknowns: Vec<BTreeMap<String, String>>,
    units: Vec<String>,
    display_units: Vec<(String, String)>,
    categories: Vec<String>,
    default_experiment: BTreeMap<String, String>,
}

fn attrs(e: &quick_xml::events::BytesStart<'_>) -> BTreeMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.expect("well-formed attribute");
            (
                String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                a.unescape_value().expect("valid escapes").into_owned(),
            )
        })
        .collect()
}

fn parse(xml: &str) -> Parsed {
    let mut r = Reader::from_str(xml);
    let mut p = Parsed::default();
    let mut stack: Vec<String> = Vec::new();
    let mut unit = String::new();
    loop {
        let ev = r.read_event().expect("well-formed XML");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let parent = stack.last().cloned().unwrap_or_default();
        let a = attrs(&e);
        match (parent.as_str(), name.as_str()) {
            ("", "fmiModelDescription") => p.root = a,
            ("fmiModelDescription", "CoSimulation") => p.cosim = a,
            ("fmiModelDescription", "DefaultExperiment") => p.default_experiment = a,
            ("UnitDefinitions", "Unit") => {
                unit = a["name"].clone();
                p.units.push(unit.clone());
            }
            ("Unit", "DisplayUnit") => p.display_units.push((unit.clone(), a["name"].clone())),
            ("LogCategories", "Category") => p.categories.push(a["name"].clone()),
            ("ModelVariables", "ScalarVariable") => {
                p.variables.push((a, String::new(), BTreeMap::new()))
            }
            ("ScalarVariable", t) => {
                let last = p.variables.last_mut().unwrap();
                last.1 = t.to_string();
                last.2 = a;
            }
            ("Outputs", "Unknown") => p.outputs.push(a),
            ("InitialUnknowns", "Unknown") => p.initial_unknowns.push(a),
            _ => {}
        }
        if !empty {
            stack.push(name);
        }
    }
    assert!(stack.is_empty(), "unclosed elements: {stack:?}");
    p
}

#[test]
fn xml_parses_and_says_what_the_table_says() {
    let (config, table) = default_table();
    let xml = model_description::model_description(&table, &config);
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    assert!(!xml.contains("generationDateAndTime"));
    let p = parse(&xml);

    assert_eq!(p.root["fmiVersion"], "2.0");
    assert_eq!(p.root["modelName"], "HeavyHaulTrain");
    assert_eq!(p.root["variableNamingConvention"], "structured");
    assert_eq!(p.root["description"], config.formation.description);
    assert_eq!(p.root["guid"], guid(&table, &config));
    for (k, v) in [
        ("modelIdentifier", "HeavyHaulTrain"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("needsExecutionTool", "false"),
    ] {
        assert_eq!(p.cosim[k], v, "CoSimulation/@{k}");
    }
    assert_eq!(p.default_experiment["startTime"], "0");
    assert!(p.default_experiment["stopTime"].parse::<f64>().unwrap() >= 100.0);
    assert!(p.default_experiment["stepSize"].parse::<f64>().unwrap() > 0.0);
    for c in ["logEvents", "logStatusError", "logStatusFatal", "logCalls"] {
        assert!(p.categories.iter().any(|x| x == c), "{c}");
    }
    for (u, d) in [("N", "kN"), ("Pa", "kPa"), ("m/s", "km/h"), ("1", "‰")] {
        assert!(
            p.display_units.iter().any(|(a, b)| a == u && b == d),
            "display unit {d} of {u}"
        );
    }

    assert_eq!(p.variables.len(), table.variables.len());
    let mut names = HashSet::new();
    for (k, ((sv, ty, el), v)) in p.variables.iter().zip(&table.variables).enumerate() {
        assert_eq!(sv["name"], v.name);
        assert!(names.insert(v.name.clone()), "duplicate name {}", v.name);
        assert_eq!(
            sv["valueReference"],
            k.to_string(),
            "value reference = row index"
        );
        assert_eq!(sv["causality"], v.causality.name());
        assert_eq!(sv["variability"], v.variability.name());
        assert_eq!(ty, v.var_type.name());
        if let Some(u) = v.unit {
            assert_eq!(el["unit"], u);
            assert!(p.units.iter().any(|x| x == u), "unit {u} is defined");
        }
        match v.causality {
            Causality::Input | Causality::Parameter => {
                assert!(el.contains_key("start"), "{} needs a start value", v.name)
            }
            Causality::Output => {
                assert!(
                    !el.contains_key("start"),
                    "{} must not have a start",
                    v.name
                );
                assert_eq!(sv["initial"], "calculated");
            }
        }
        if sv["causality"] == "input" {
            assert!(
                !sv.contains_key("initial"),
                "inputs carry no initial attribute"
            );
        }
    }

    // ModelStructure: every output exactly once, in order, 1-based; the same for InitialUnknowns.
    let expected: Vec<String> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| (k + 1).to_string())
        .collect();
    assert!(!expected.is_empty());
    let outputs: Vec<String> = p.outputs.iter().map(|a| a["index"].clone()).collect();
    assert_eq!(outputs, expected);
    for o in &p.outputs {
        let i: usize = o["index"].parse().unwrap();
        assert_eq!(p.variables[i - 1].0["causality"], "output");
        assert_eq!(o.get("dependencies").map(String::as_str), Some(""));
    }
    let initial: Vec<String> = p
        .initial_unknowns
        .iter()
        .map(|a| a["index"].clone())
        .collect();
    assert_eq!(initial, expected);
    // Every initial unknown says what it depends on (a missing attribute would mean "on every
    // known", which makes importers that build the dependency graph take minutes): knowns only
    // (parameters with initial="exact", inputs), ascending, as the generator's structure says.
    let structure = model_description::model_structure(&table);
    assert_eq!(structure.initial_unknowns.len(), p.initial_unknowns.len());
    for (a, (index, deps)) in p.initial_unknowns.iter().zip(&structure.initial_unknowns) {
        assert_eq!(a["index"], index.to_string());
        let listed: Vec<usize> = a["dependencies"]
            .split_whitespace()
            .map(|k| k.parse().unwrap())
            .collect();
        assert_eq!(&listed, deps);
        assert!(
            listed.windows(2).all(|w| w[0] < w[1]),
            "ascending: {listed:?}"
        );
        for k in listed {
            let (sv, _, _) = &p.variables[k - 1];
            let known = sv["causality"] == "input"
                || (sv["causality"] == "parameter"
                    && sv.get("initial").map(String::as_str) == Some("exact"));
            assert!(known, "index {k} ({}) is not a known", sv["name"]);
        }
    }
}
