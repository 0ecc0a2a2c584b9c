//! modelDescription.xml, generated from the one variable table ([`VariableTable`]) and the
//! formation. The output is deterministic (no generation date), so the guid can be a hash of
//! the content: [`guid`] hashes the XML generated with an empty guid, [`model_description`]
//! writes it with that guid, and fmi2Instantiate recomputes it from the resources it loads and
//! refuses a mismatch.
//!
//! ModelStructure ([`model_structure`]): every output is listed under `<Outputs>` with
//! `dependencies=""`. That is true of a co-simulation step: the outputs are read from the
//! model's state, which only fmi2DoStep changes; an input set with fmi2SetReal/Integer/Boolean
//! acts from the next step on, so no output depends directly on an input at a communication
//! point (no direct feedthrough). If an output that is computed from the current inputs is ever
//! added, list those inputs here. `<InitialUnknowns>` holds exactly what FMI 2.0 §3.2.3
//! requires for co-simulation: the outputs with initial "approx" or "calculated" (this FMU has
//! no calculated parameters), in index order, each with the knowns its value at the end of
//! initialization depends on, from the variable table
//! ([`VariableTable::initial_dependencies`]). Without the attribute an unknown would depend on
//! every known, and an importer that builds the dependency graph (OMSimulator) would spend
//! minutes on its million edges. `tests/model_structure.rs` checks both declarations against
//! the model by perturbing every known.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

use crate::config::TrainConfig;
use crate::fmi::logging::Category;
use crate::hash::content_guid;
use crate::model::ModelKind;
use crate::variables::{Causality, Initial, Start, VarType, Variable, VariableTable, UNITS};

// modelName and modelIdentifier (also the name of the shared library in `binaries/`) are the
// table's kind's: `ModelKind::fmu_name`. Both FMUs carry the same library (one FMI glue), which
// tells from its resources (`FMU_KIND_FILE`) which model an instance is.
/// DefaultExperiment: long enough for the default emergency-braking run to reach standstill.
pub const DEFAULT_STOP_TIME: f64 = 150.0;
/// DefaultExperiment: the preferred communication step [s].
pub const DEFAULT_STEP_SIZE: f64 = 0.01;

/// `generationTool` (no date or host: the XML must be reproducible).
pub fn generation_tool() -> String {
    format!("heavy_haul_train {}", env!("CARGO_PKG_VERSION"))
}

/// The guid of a formation's FMU: the content hash of its modelDescription.xml written with an
/// empty guid.
pub fn guid(table: &VariableTable, config: &TrainConfig) -> String {
    content_guid(generate(table, config, "").as_bytes())
}

/// The complete modelDescription.xml, with its content-derived guid.
pub fn model_description(table: &VariableTable, config: &TrainConfig) -> String {
    generate(table, config, &guid(table, config))
}

/// A number as xs:double: plain notation, or exponent notation where that is shorter and the
/// plain one is long (both are the shortest digits that round-trip).
pub fn format_real(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "INF".into() } else { "-INF".into() };
    }
    let plain = format!("{v}");
    let exp = format!("{v:e}");
    if plain.len() > 10 && exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

fn format_bool(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

struct Xml {
    w: Writer<Vec<u8>>,
}

impl Xml {
    fn event(&mut self, e: Event<'_>) {
        self.w
            .write_event(e)
            .expect("writing XML to memory cannot fail");
    }

    fn start(&mut self, name: &str, attrs: &[(&str, &str)]) {
        let mut e = BytesStart::new(name);
        for &a in attrs {
            e.push_attribute(a);
        }
        self.event(Event::Start(e));
    }

    fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) {
        let mut e = BytesStart::new(name);
        for &a in attrs {
            e.push_attribute(a);
        }
        self.event(Event::Empty(e));
    }

    fn end(&mut self, name: &str) {
        self.event(Event::End(BytesEnd::new(name)));
    }

    fn comment(&mut self, text: &str) {
        debug_assert!(!text.contains("--"));
        self.event(Event::Comment(BytesText::from_escaped(format!(" {text} "))));
    }
}

/// The modelDescription.xml of `table` (a formation's variables, start values from its model's
/// defaults) with the given guid.
pub fn generate(table: &VariableTable, config: &TrainConfig, guid: &str) -> String {
    let mut x = Xml {
        w: Writer::new_with_indent(Vec::new(), b' ', 2),
    };
    x.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    x.comment("Generated from the variable table of heavy_haul_train (src/variables.rs) for one formation; do not edit by hand");

    let train = if config.formation.description.is_empty() {
        config.formation.name.clone()
    } else {
        config.formation.description.clone()
    };
    let description = match table.kind {
        ModelKind::Train => train,
        ModelKind::BrakeSystem => format!(
            "The air brake alone (brake pipe, 120 valves, locomotive brake valves, radio, EOT) of: {train}"
        ),
    };
    let name = table.kind.fmu_name();
    let tool = generation_tool();
    x.start(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", name),
            ("guid", guid),
            ("description", &description),
            ("version", env!("CARGO_PKG_VERSION")),
            ("license", env!("CARGO_PKG_LICENSE")),
            ("generationTool", &tool),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    );

    x.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", name),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    );

    x.start("UnitDefinitions", &[]);
    for u in UNITS {
        x.start("Unit", &[("name", u.name)]);
        let exps: Vec<(&str, String)> = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)]
            .into_iter()
            .filter(|&(_, e)| e != 0)
            .map(|(n, e)| (n, e.to_string()))
            .collect();
        let attrs: Vec<(&str, &str)> = exps.iter().map(|(n, e)| (*n, e.as_str())).collect();
        x.empty("BaseUnit", &attrs);
        for &(name, factor) in u.display {
            x.empty(
                "DisplayUnit",
                &[("name", name), ("factor", &format_real(factor))],
            );
        }
        x.end("Unit");
    }
    x.end("UnitDefinitions");

    x.start("LogCategories", &[]);
    for c in Category::ALL {
        x.empty(
            "Category",
            &[("name", c.name()), ("description", c.description())],
        );
    }
    x.end("LogCategories");

    x.empty(
        "DefaultExperiment",
        &[
            ("startTime", "0"),
            ("stopTime", &format_real(DEFAULT_STOP_TIME)),
            ("stepSize", &format_real(DEFAULT_STEP_SIZE)),
        ],
    );

    x.start("ModelVariables", &[]);
    for (k, v) in table.variables.iter().enumerate() {
        x.comment(&format!("index {}", k + 1));
        scalar_variable(&mut x, v);
    }
    x.end("ModelVariables");

    x.start("ModelStructure", &[]);
    let structure = model_structure(table);
    for (element, list) in [
        ("Outputs", &structure.outputs),
        ("InitialUnknowns", &structure.initial_unknowns),
    ] {
        if list.is_empty() {
            continue;
        }
        x.start(element, &[]);
        for (index, dependencies) in list {
            let deps = dependencies
                .iter()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(" ");
            x.empty(
                "Unknown",
                &[("index", &index.to_string()), ("dependencies", &deps)],
            );
        }
        x.end(element);
    }
    x.end("ModelStructure");

    x.end("fmiModelDescription");
    let mut out = String::from_utf8(x.w.into_inner()).expect("the writer wrote UTF-8");
    out.push('\n');
    out
}

/// The `<ModelStructure>`: each unknown as (index, indices of the knowns it depends on), indices
/// 1-based positions in ModelVariables, both in increasing order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    /// Every output, with the inputs it depends on at a communication point: none (see the
    /// module's documentation).
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// Every initial unknown, with the parameters and inputs its value at the end of
    /// initialization depends on ([`VariableTable::initial_dependencies`]).
    pub initial_unknowns: Vec<(usize, Vec<usize>)>,
}

/// The ModelStructure of `table`'s FMU.
pub fn model_structure(table: &VariableTable) -> ModelStructure {
    let index = |vr: u32| vr as usize + 1;
    let rows = table.variables.iter();
    ModelStructure {
        outputs: rows
            .clone()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| (index(v.value_reference), Vec::new()))
            .collect(),
        initial_unknowns: rows
            .filter(|v| is_initial_unknown(v))
            .map(|v| {
                let mut deps: Vec<usize> = table
                    .initial_dependencies(v)
                    .into_iter()
                    .map(index)
                    .collect();
                deps.sort_unstable();
                deps.dedup();
                (index(v.value_reference), deps)
            })
            .collect(),
    }
}

/// FMI 2.0 §3.2.3, co-simulation: outputs with initial approx/calculated are initial unknowns.
pub fn is_initial_unknown(v: &Variable) -> bool {
    v.causality == Causality::Output && matches!(v.initial, Some(Initial::Calculated) | None)
}

fn scalar_variable(x: &mut Xml, v: &Variable) {
    let vr = v.value_reference.to_string();
    let mut attrs: Vec<(&str, &str)> = vec![
        ("name", &v.name),
        ("valueReference", &vr),
        ("description", &v.description),
        ("causality", v.causality.name()),
        ("variability", v.variability.name()),
    ];
    if let Some(initial) = v.initial {
        attrs.push(("initial", initial.name()));
    }
    x.start("ScalarVariable", &attrs);

    let mut a: Vec<(&str, &str)> = Vec::new();
    if v.var_type == VarType::Real {
        if let Some(u) = v.unit {
            a.push(("unit", u));
        }
        if let Some(d) = v.display_unit {
            a.push(("displayUnit", d));
        }
    }
    let (min, max) = match v.var_type {
        VarType::Real => (v.min.map(format_real), v.max.map(format_real)),
        VarType::Integer => (
            v.min.map(|m| (m as i64).to_string()),
            v.max.map(|m| (m as i64).to_string()),
        ),
        VarType::Boolean => (None, None),
    };
    if let Some(m) = &min {
        a.push(("min", m));
    }
    if let Some(m) = &max {
        a.push(("max", m));
    }
    let start = v.start.map(|s| match s {
        Start::Real(r) => format_real(r),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => format_bool(b).to_string(),
    });
    if let Some(s) = &start {
        a.push(("start", s));
    }
    x.empty(v.var_type.name(), &a);
    x.end("ScalarVariable");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_are_written_short_and_exact() {
        for v in [
            0.0,
            1.0,
            -1290.5,
            22.22222222222222,
            1e-6,
            1e10,
            0.001,
            1e-300,
        ] {
            let s = format_real(v);
            assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
        }
        assert_eq!(format_real(1e-6), "0.000001");
        assert_eq!(format_real(1e-9), "1e-9");
        assert_eq!(format_real(1000.0), "1000");
        assert_eq!(format_real(0.01), "0.01");
        assert_eq!(format_real(1e10), "1e10");
    }
}
