//! documentation/index.html of the FMU, generated from the variable table and the formation.

use std::collections::BTreeSet;
use std::fmt::Write;

use heavy_haul_train::config::TrainConfig;
use heavy_haul_train::model_description::{format_real, DEFAULT_STEP_SIZE, DEFAULT_STOP_TIME};
use heavy_haul_train::variables::{Causality, Start, VarType, Variable, VariableTable};

fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// A name split into its text and its bracketed indices: `coupler[3].force` → (["coupler[", "].force"], [3]).
fn split_indices(name: &str) -> (Vec<String>, Vec<u64>) {
    let mut texts = vec![String::new()];
    let mut indices = Vec::new();
    let mut chars = name.chars().peekable();
    while let Some(c) = chars.next() {
        texts.last_mut().unwrap().push(c);
        if c == '[' {
            let mut digits = String::new();
            while let Some(d) = chars.peek().copied().filter(char::is_ascii_digit) {
                digits.push(d);
                chars.next();
            }
            if let (Ok(n), Some(']')) = (digits.parse(), chars.peek()) {
                indices.push(n);
                texts.push(String::new());
            } else {
                texts.last_mut().unwrap().push_str(&digits);
            }
        }
    }
    (texts, indices)
}

fn index_letter(text_before: &str, used: &mut Vec<char>) -> char {
    let word = text_before
        .trim_end_matches('[')
        .rsplit(|c: char| !c.is_ascii_alphanumeric() && c != '_')
        .next()
        .unwrap_or("");
    let preferred = match word {
        "vehicle" => 'i',
        "coupler" => 'j',
        "wheelset" => 'w',
        _ => 'k',
    };
    let letter = if used.contains(&preferred) {
        ['k', 'm', 'n', 'p', 'q']
            .into_iter()
            .find(|l| !used.contains(l))
            .unwrap_or('x')
    } else {
        preferred
    };
    used.push(letter);
    letter
}

/// Variables with the same name pattern, e.g. every `vehicle[i].bc_pressure`.
struct Group<'a> {
    pattern: String,
    letters: Vec<char>,
    members: Vec<(&'a Variable, Vec<u64>)>,
}

fn groups<'a>(vars: &[&'a Variable]) -> Vec<Group<'a>> {
    let mut out: Vec<Group<'_>> = Vec::new();
    for &v in vars {
        let (texts, indices) = split_indices(&v.name);
        let mut letters = Vec::new();
        let mut pattern = String::new();
        for (k, t) in texts.iter().enumerate() {
            pattern.push_str(t);
            if k < indices.len() {
                let l = index_letter(t, &mut letters);
                pattern.push(l);
            }
        }
        match out.iter_mut().find(|g| g.pattern == pattern) {
            Some(g) => g.members.push((v, indices)),
            None => out.push(Group {
                pattern,
                letters,
                members: vec![(v, indices)],
            }),
        }
    }
    out
}

/// Splits text into runs of digits and runs of anything else.
fn runs(s: &str) -> Vec<(bool, String)> {
    let mut out: Vec<(bool, String)> = Vec::new();
    for c in s.chars() {
        let digit = c.is_ascii_digit();
        match out.last_mut() {
            Some((d, text)) if *d == digit => text.push(c),
            _ => out.push((digit, c.to_string())),
        }
    }
    out
}

/// The description of a group with its index written as a letter where the members' texts
/// show it (e.g. "coupler j (between vehicles j and j+1)"); the first member's text otherwise.
fn group_description(g: &Group<'_>) -> String {
    match pattern_description(g) {
        Some(d) => d,
        None if g.members.len() > 1 => {
            let (first, _) = &g.members[0];
            format!("{} (shown for {})", first.description, first.name)
        }
        None => g.members[0].0.description.clone(),
    }
}

fn pattern_description(g: &Group<'_>) -> Option<String> {
    let (first, fi) = &g.members[0];
    if g.members.len() < 2 || g.letters.len() != 1 {
        return None;
    }
    let (second, si) = &g.members[1];
    let (a, b) = (runs(&first.description), runs(&second.description));
    if a.len() != b.len() {
        return None;
    }
    let (i1, i2) = (fi[0] as i64, si[0] as i64);
    let letter = g.letters[0];
    let mut out = String::new();
    for ((da, ta), (db, tb)) in a.iter().zip(&b) {
        if da != db {
            return None;
        }
        if !da || ta == tb {
            if !da && ta != tb {
                return None;
            }
            out.push_str(ta);
            continue;
        }
        let (na, nb): (i64, i64) = match (ta.parse(), tb.parse()) {
            (Ok(x), Ok(y)) => (x, y),
            _ => return None,
        };
        let off = na - i1;
        if nb - i2 != off {
            return None;
        }
        match off {
            0 => out.push(letter),
            o if o > 0 => write!(out, "{letter}+{o}").unwrap(),
            o => write!(out, "{letter}{o}").unwrap(),
        }
    }
    Some(out)
}

fn start_text(v: &Variable) -> String {
    match v.start {
        Some(Start::Real(r)) => format_real(r),
        Some(Start::Integer(i)) => i.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        None => "–".into(),
    }
}

fn range_text(v: &Variable) -> String {
    let f = |x: f64| {
        if v.var_type == VarType::Integer {
            (x as i64).to_string()
        } else {
            format_real(x)
        }
    };
    match (v.min, v.max) {
        (Some(a), Some(b)) => format!("{} … {}", f(a), f(b)),
        (Some(a), None) => format!("≥ {}", f(a)),
        (None, Some(b)) => format!("≤ {}", f(b)),
        (None, None) => String::new(),
    }
}

/// The value references of a group: one, a range, or a start and a stride along the index.
fn value_references(g: &Group<'_>) -> String {
    let vr: Vec<i64> = g
        .members
        .iter()
        .map(|(v, _)| i64::from(v.value_reference))
        .collect();
    let (first, last) = (vr[0], *vr.last().unwrap());
    if vr.len() == 1 {
        return first.to_string();
    }
    let stride = vr[1] - vr[0];
    let regular = vr.windows(2).all(|w| w[1] - w[0] == stride);
    match (regular, stride, g.letters.first()) {
        (true, 1, _) => format!("{first} … {last}"),
        (true, s, Some(l)) if g.letters.len() == 1 => {
            let i0 = g.members[0].1[0];
            format!("{first} + {s}·({l} − {i0}), up to {last}")
        }
        _ => format!("{first} … {last} (not contiguous)"),
    }
}

fn variables_table(html: &mut String, title: &str, vars: &[&Variable]) {
    if vars.is_empty() {
        return;
    }
    writeln!(html, "<h3>{}</h3>", esc(title)).unwrap();
    html.push_str("<table>\n<tr><th>name</th><th>indices</th><th>type</th><th>unit (display)</th><th>range</th><th>start</th><th>value references</th><th>description</th></tr>\n");
    for g in groups(vars) {
        let (first, _) = &g.members[0];
        let indices = if g.letters.is_empty() {
            String::new()
        } else {
            g.letters
                .iter()
                .enumerate()
                .map(|(k, l)| {
                    let set: BTreeSet<u64> = g.members.iter().map(|(_, ix)| ix[k]).collect();
                    let (lo, hi) = (set.first().unwrap(), set.last().unwrap());
                    let contiguous = (hi - lo + 1) as usize == set.len();
                    if lo == hi {
                        format!("{l} = {lo}")
                    } else if contiguous {
                        format!("{l} = {lo} … {hi}")
                    } else {
                        format!(
                            "{l} ∈ {{{}}}",
                            set.iter()
                                .map(u64::to_string)
                                .collect::<Vec<_>>()
                                .join(", ")
                        )
                    }
                })
                .collect::<Vec<_>>()
                .join("; ")
        };
        let unit = match (first.unit, first.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.to_string(),
            _ => String::new(),
        };
        let starts: BTreeSet<String> = g.members.iter().map(|(v, _)| start_text(v)).collect();
        let start = if starts.len() == 1 {
            start_text(first)
        } else if g.members.len() <= 12 {
            g.members
                .iter()
                .map(|(v, _)| start_text(v))
                .collect::<Vec<_>>()
                .join(", ")
        } else {
            format!("{} (first; varies)", start_text(first))
        };
        let ranges: BTreeSet<String> = g.members.iter().map(|(v, _)| range_text(v)).collect();
        let range = if ranges.len() == 1 {
            range_text(first)
        } else {
            format!("{} (first; varies)", range_text(first))
        };
        let vrs = value_references(&g);
        writeln!(
            html,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&g.pattern),
            esc(&indices),
            first.var_type.name(),
            if first.causality == Causality::Parameter { ", fixed" } else { "" },
            esc(&unit),
            esc(&range),
            esc(&start),
            esc(&vrs),
            esc(&group_description(&g)),
        )
        .unwrap();
    }
    html.push_str("</table>\n");
}

fn example_script(config: &TrainConfig) -> String {
    // With stations, drive them (brake.source = 2); otherwise every vehicle's pressure.
    let (source, pressure_inputs) = if config.stations.is_empty() {
        ("", "vehicle[")
    } else {
        ("\n    start_values={\"brake.source\": 2},  # brake pressures from the measuring stations", "brake.station[")
    };
    format!(
        r#"import numpy as np
from fmpy import read_model_description, simulate_fmu

fmu = "HeavyHaulTrain.fmu"
inputs = [v for v in read_model_description(fmu).modelVariables if v.causality == "input"]

# A crude synthetic emergency application: every brake pressure input ("{pressure_inputs}...") steps
# from 0 to 420 kPa at t = 1 s (a repeated time is a step); all other inputs keep their start values.
def value(v, applied):
    is_pressure = v.name.startswith("{pressure_inputs}") and v.name.endswith("bc_pressure")
    return 420e3 if (is_pressure and applied) else float(v.start)

rows = [(0.0, False), (1.0, False), (1.0, True), ({stop}, True)]
signals = np.array(
    [(t, *[value(v, applied) for v in inputs]) for t, applied in rows],
    dtype=[("time", np.float64)] + [(v.name, np.float64) for v in inputs],
)
result = simulate_fmu(
    fmu,{source}
    input=signals,
    stop_time={stop},
    output_interval=0.5,
    output=["train.speed", "train.distance", "train.max_compression", "train.stopped"],
)
stopped = result["time"][result["train.stopped"]]
print("standstill at t =", stopped[0] if len(stopped) else None, "s")
print("distance run:", result["train.distance"][-1], "m")
print("largest compressive coupler force:", result["train.max_compression"][-1] / 1e3, "kN")
"#,
        stop = format_real(DEFAULT_STOP_TIME),
    )
}

fn formation_text(config: &TrainConfig) -> String {
    let mut groups: Vec<(String, usize)> = Vec::new();
    for v in &config.vehicles {
        match groups.last_mut() {
            Some((name, count)) if *name == v.name => *count += 1,
            _ => groups.push((v.name.clone(), 1)),
        }
    }
    groups
        .iter()
        .map(|(name, count)| {
            if *count == 1 {
                name.clone()
            } else {
                format!("{count} × {name}")
            }
        })
        .collect::<Vec<_>>()
        .join(" + ")
}

/// The summary of the reference results that fmu-build ships (`reference/summary.tsv`, written
/// by `examples/run_scenarios.py --write-reference`): tab-separated, a header line, one row per
/// scenario with the columns of [`REFERENCE_COLUMNS`].
pub const REFERENCE_SUMMARY: &str = "summary.tsv";
const REFERENCE_COLUMNS: [&str; 9] = [
    "scenario",
    "title",
    "formation",
    "peak_tension_kN",
    "tension_coupler",
    "peak_compression_kN",
    "compression_coupler",
    "stopping_distance_m",
    "stopping_time_s",
];

/// The reference results as the documentation lists them.
pub struct Reference {
    /// The formation every reference run used.
    pub formation: String,
    /// One row per scenario, the cells in the order of [`REFERENCE_COLUMNS`].
    pub rows: Vec<Vec<String>>,
    /// The figures (PNG files, relative to the reference folder), sorted.
    pub figures: Vec<String>,
}

impl Reference {
    /// Reads the summary text; `files` are the reference folder's files (relative, full path).
    pub fn parse(text: &str, files: &[(String, std::path::PathBuf)]) -> Result<Reference, String> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header: Vec<&str> = lines.next().ok_or("empty")?.split('\t').collect();
        if header != REFERENCE_COLUMNS {
            return Err(format!(
                "header {header:?} is not the expected {REFERENCE_COLUMNS:?}"
            ));
        }
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split('\t').map(str::to_string).collect::<Vec<_>>())
            .collect();
        if rows.is_empty() {
            return Err("no scenario rows".into());
        }
        if let Some(bad) = rows.iter().find(|r| r.len() != REFERENCE_COLUMNS.len()) {
            return Err(format!(
                "row {bad:?} has not {} cells",
                REFERENCE_COLUMNS.len()
            ));
        }
        let formation = rows[0][2].clone();
        if let Some(other) = rows.iter().find(|r| r[2] != formation) {
            return Err(format!(
                "rows of two formations ('{formation}', '{}')",
                other[2]
            ));
        }
        let figures = files
            .iter()
            .map(|(rel, _)| rel.clone())
            .filter(|rel| rel.ends_with(".png"))
            .collect();
        Ok(Reference {
            formation,
            rows,
            figures,
        })
    }
}

/// The "Reference results" section: the headline numbers and the figures of `extra/reference/`.
fn reference_section(r: &Reference) -> String {
    let mut h = String::from(
        r#"<h2>Reference results</h2>
<p>Emergency braking from 80 km/h on the six line conditions of the source paper, longitudinal model
only (focused vehicles off), driven by the <b>synthetic</b> brake-cylinder curves of the project's examples
(brake wave 250 m/s, radio delay 0.5 s of the middle locomotive; not measured curves). The full results —
the envelope of every coupler, stopping time and distance, time series of speed, distance and the middle
locomotive's couplers — are in <code>extra/reference/&lt;scenario&gt;.json</code>; the project's regression
test reruns the scenarios on this FMU and holds them to these files. Compression as a positive magnitude;
coupler <i>j</i> joins vehicles <i>j</i> and <i>j</i>+1.</p>
<table>
<tr><th>scenario</th><th>line condition</th><th>peak tension [kN]</th><th>at coupler</th><th>peak compression [kN]</th><th>at coupler</th><th>stopping distance [m]</th><th>stopping time [s]</th></tr>
"#,
    );
    for row in &r.rows {
        h.push_str("<tr>");
        for (i, cell) in row.iter().enumerate() {
            if i != 2 {
                write!(h, "<td>{}</td>", esc(cell)).unwrap();
            }
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
    if !r.figures.is_empty() {
        h.push_str("<p>Figures (files in <code>extra/reference/</code>):</p>\n");
        for f in &r.figures {
            writeln!(
                h,
                "<figure><img src=\"../extra/reference/{f}\" alt=\"{f}\" style=\"max-width: 100%\"><figcaption><code>{f}</code></figcaption></figure>",
                f = esc(f)
            )
            .unwrap();
        }
    }
    h
}

/// The whole page; `reference`, if given, adds the section of the shipped reference results.
/// One engineering estimate of the resource files: the file (relative to `resources/`), its
/// line number and the line (a `key = value  # … [E] …` entry or its comment).
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    pub file: String,
    pub line: usize,
    pub text: String,
}

/// Every line tagged [E] in the TOML files below `resources` (sorted by file, then line).
pub fn estimates(resources: &std::path::Path) -> Result<Vec<Estimate>, String> {
    fn walk(
        base: &std::path::Path,
        dir: &std::path::Path,
        out: &mut Vec<Estimate>,
    ) -> Result<(), String> {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(base, &path, out)?;
            } else if path.extension().is_some_and(|x| x == "toml") {
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                let file = path
                    .strip_prefix(base)
                    .unwrap_or(&path)
                    .display()
                    .to_string();
                for (n, line) in text.lines().enumerate() {
                    if line.contains("[E]") {
                        out.push(Estimate {
                            file: file.clone(),
                            line: n + 1,
                            text: line.trim().to_string(),
                        });
                    }
                }
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(resources, resources, &mut out)?;
    Ok(out)
}

fn estimates_section(list: &[Estimate]) -> String {
    let mut h = String::from(
        "<h2>Engineering estimates [E]</h2>\n<p>Values in the resource files that are not \
         published figures but estimates, each with its reasoning in the file (a comment on the \
         line or above it). They are the parameters to replace with better data and to vary in \
         sensitivity studies. Generated from the files packed in this FMU.</p>\n\
         <table><tr><th>file</th><th>line</th><th>entry</th></tr>\n",
    );
    for e in list {
        writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td><code>{}</code></td></tr>",
            esc(&e.file),
            e.line,
            esc(&e.text)
        )
        .unwrap();
    }
    h.push_str("</table>\n");
    h
}

const FOCUS_SECTION: &str = r#"<h2>Focused vehicles in 3D and the elastic track</h2>
<p>The vehicles of the formation's <code>[focus]</code> table (see <code>focus[k].vehicle</code>) run as
multibody models inside the train when <code>focus.enabled</code> is true; their car bodies' longitudinal
motion is the train model's own degree of freedom. The C80 wagon on K6 three-piece bogies has 11 bodies (car
body, bolsters, side frames, wheelsets; centre plate with yaw friction, side bearings, spring nests,
variable-friction wedges, adapter pads); the HXD1 locomotive has two sections of 7 bodies (car body, two
bogie frames, four wheelsets; primary and secondary suspension with dampers, traction rods) joined by a
drawbar. Adjacent focused vehicles form one system; they advance in RK4 steps of 10<sup>−4</sup> s inside
each step of the train.</p>
<p><b>Wheel–rail contact.</b> Contact geometry tables from the wheel and rail profiles (LM / JM3 against the
75 kg/m rail at 1:40, flange contact included), Zhai's Hertz spring N = (δ/G)<sup>3/2</sup>, Kalker's linear
creep coefficients saturated by Shen–Hedrick–Elkins, the wheelset spin in quasi-static equilibrium with the
brake torque; Q/P = lateral over vertical wheel force (Q positive outward), ΔP/P̄ = (P<sub>static</sub> − P)/P<sub>static</sub>,
H = Q<sub>left</sub> − Q<sub>right</sub>.</p>
<p><b>Coupler swing</b> (seed Eq. 4–9): each coupler is a bar between the draft keys of the two car bodies;
its angles follow from their lateral, roll and yaw motion, with the free swing limit of the DFC-E100 coupler
(3°) and a stiff stop beyond, the compression-dependent centring of the wagon couplers, the lateral bar force
on both car bodies and a stick–slip vertical force between the coupler heads.</p>
<p><b>Elastic track</b> (<code>track.elastic</code>, on by default where the formation lays one): each group of
focused vehicles runs on a track window that moves with it by whole sleeper bays: both rails as Hermite
Euler–Bernoulli beams in vertical and lateral bending and in torsion on discrete rail pads, the two half
sleepers (vertical and roll) and the sleeper's lateral motion, ballast blocks with shear coupling and the
subgrade (Zhai's ballasted track). Newmark steps (γ = 0.6) at the vehicles' step; the wheels' step-mean forces
load the rails; the rails' vertical displacement enters the Hertz contact in series with the rail's give
within the step; the track centre line follows the rail heads and the gauge their spread (contact tables
solved on a grid of widened and narrowed gauges). Not modelled: the rails' lateral velocity in the creepages.
Outputs: <code>rail_dz</code> (down) and <code>rail_dy</code> (outward) under every wheel.</p>
<p><b>Track irregularities</b> (<code>irregularity.enabled</code>, off by default): FRA class 5/6 PSDs,
reproducible from a seed; a 100 m run-in. Vertical profile and cross-level lift each rail, the alignment
shifts and turns the centre line (a wheelset rolling along it slips on neither rail), the gauge enters
through the contact tables' gauge grid. Off by default because on FRA class 6 at 80 km/h the focused
vehicles still reach flange contact over the alignment, and the middle locomotive unloads a wheel
after about 5 s (the known limitation of this release). The wagon itself is stable there: linearized
at 80 km/h its lateral modes have damping ratios of 0.04 and more, its linear critical speed is about
100 km/h.</p>
"#;

/// The page's head (title, style) and the opening of its body.
fn page_head(model: &str, formation: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{model} — {name}</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 1em auto; padding: 0 1em; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 90%; margin-bottom: 1.5em; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; vertical-align: top; text-align: left; }}
th {{ background: #eee; }}
pre {{ background: #f6f6f6; padding: 0.8em; overflow-x: auto; }}
</style>
</head>
<body>
"#,
        name = esc(formation),
    )
}

/// The parameters', inputs' and outputs' tables of the page.
fn variable_sections(h: &mut String, table: &VariableTable, inputs_title: &str) {
    let by = |c: Causality| -> Vec<&Variable> {
        table
            .variables
            .iter()
            .filter(|v| v.causality == c)
            .collect()
    };
    variables_table(
        h,
        "Parameters (set before fmi2ExitInitializationMode)",
        &by(Causality::Parameter),
    );
    variables_table(h, inputs_title, &by(Causality::Input));
    variables_table(h, "Outputs", &by(Causality::Output));
}

pub fn index_html(
    table: &VariableTable,
    config: &TrainConfig,
    guid: &str,
    reference: Option<&Reference>,
    estimates: &[Estimate],
) -> String {
    let mut h = String::new();
    let f = &config.formation;
    let mass: f64 = config.vehicles.iter().map(|v| v.mass).sum();
    let locos: Vec<String> = config
        .locomotives
        .iter()
        .map(|&i| (i + 1).to_string())
        .collect();
    let stations: Vec<String> = config
        .stations
        .iter()
        .map(|&i| (i + 1).to_string())
        .collect();
    let has_3d = table.variables.iter().any(|v| v.name.starts_with("focus["));

    h.push_str(&page_head(table.kind.fmu_name(), &f.name));
    write!(
        h,
        r#"<h1>{model}: heavy-haul train longitudinal dynamics (FMI 2.0 co-simulation)</h1>
<p>Formation <b>{name}</b>: {desc}.<br>
{count} vehicles ({formation}), {couplers} couplers, {length} m over couplers, {mass_t} t.
Locomotives (vehicle indices): {locos}. Brake measuring stations (vehicle indices): {stations}.<br>
FMU version {version}, guid <code>{guid}</code>, {nvars} variables.</p>
"#,
        model = table.kind.fmu_name(),
        name = esc(&f.name),
        desc = esc(&f.description),
        count = config.vehicle_count(),
        formation = esc(&formation_text(config)),
        couplers = config.coupler_count(),
        length = format_real((config.train_length() * 1000.0).round() / 1000.0),
        mass_t = format_real((mass / 1000.0).round()),
        locos = if locos.is_empty() {
            "none".into()
        } else {
            locos.join(", ")
        },
        stations = if stations.is_empty() {
            "none".into()
        } else {
            stations.join(", ")
        },
        version = env!("CARGO_PKG_VERSION"),
        guid = esc(guid),
        nvars = table.variables.len(),
    )
    .unwrap();

    h.push_str(r#"<h2>What the FMU computes</h2>
<p>Every vehicle is a single mass moving along the track. Vehicle <i>i</i> (numbered from the head)
obeys m<sub>i</sub> ẍ<sub>i</sub> = F<sub>c,i−1</sub> − F<sub>c,i</sub> − F<sub>b,i</sub> − F<sub>r,i</sub> − F<sub>g,i</sub> + F<sub>t,i</sub>:
coupler forces (tension positive; coupler <i>j</i> joins vehicles <i>j</i> and <i>j</i>+1), brake force,
running resistance, gradient force and, for locomotives, traction or dynamic-brake force. An equivalent
rotating mass (an estimate: 4 % for wagons, 8 % for locomotives) is added in the inertia term only.</p>
<p><b>Brakes.</b> The brake cylinder pressure of each vehicle is an input — either one input per vehicle
(<code>vehicle[i].bc_pressure</code>, <code>brake.source</code> = 1) or a handful of measuring stations
interpolated linearly along the train (<code>brake.station[k].bc_pressure</code>, <code>brake.source</code> = 2)
— or computed by the built-in air brake (<code>brake.source</code> = 3: brake pipe, 120 valves, locomotive
brake valves, radio distributed power, EOT vent), driven by <code>loco[k].brake_handle</code>,
<code>loco[k].service_reduction</code> and <code>brake.eot_vent</code>, its pressures the outputs
<code>vehicle[i].air.*</code>. The inputs of the sources not chosen are refused, never ignored.
The shoe force is pressure × cylinder area × rigging ratio; the friction coefficient of the composite shoes
depends on shoe force and speed (a formula from Chinese traction-calculation practice, an estimate). At
standstill the brake holds the vehicle like static friction and never drives it backwards. Brake rigging
values are engineering estimates kept in the resource files.</p>
<p><b>Couplers and draft gears.</b> Each connection has a free slack (no force), then two draft gears in series
with loading and unloading curves taken from tables in the resource files (MT-2 gears on wagons, an
elastomer gear on the locomotive side): the force follows the loading curve while the gears close, the
unloading curve while they open, and blends between them below a switching speed. A gear does not move until its preload is exceeded: from the slack edge the force rises with the chassis stiffness up to the curves. Past full gear stroke the
car-body chassis stiffness acts. Slack, switching speed and chassis stiffness are parameters; peak coupler
forces are sensitive to them and to the timing of the brake pressures along the train.</p>
<p><b>Running resistance and gradient.</b> Davis-type resistance a + b·v + c·v² (N per kN of weight, v in km/h)
per vehicle type, none at standstill. The gradient force is m·g·sin(arctan i) with the gradient i under each
vehicle either from the inputs <code>vehicle[i].gradient</code> (<code>profile.source</code> = 1) or from the
built-in vertical profile (<code>profile.source</code> = 2): two ramps (<code>profile.grade_before</code>,
<code>profile.grade_after</code>) joined at <code>profile.change_point</code> by a parabolic vertical curve of
radius <code>profile.vertical_curve_radius</code>. At t = 0 the front of the head vehicle is at track position 0
and the train runs towards +; by default the grade change point is under the middle of the train.</p>
<p><b>Numerics.</b> A fixed-step semi-implicit integrator (explicit elastic forces, implicit draft-gear switching-band damping, brakes as a Coulomb projection; the default 1 ms step is converged); each communication step is split into equal internal
steps no longer than <code>solver.step_size</code>, and fmi2DoStep lands exactly on t + h for any h &gt; 0.
Inputs are held constant over a communication step. Gradients beyond ±50 ‰, negative or non-finite
values are refused with fmi2Error and a log message naming the variable.</p>
"#);
    if has_3d {
        h.push_str(FOCUS_SECTION);
    } else {
        h.push_str("<p><b>Not in this FMU.</b> The 3D vehicle–track models of focused vehicles (coupler swing angles, coupler lateral and vertical forces, wheel–rail forces, derailment coefficients) are not part of this build: all its outputs are longitudinal.</p>\n");
    }

    h.push_str("<h2>Variables</h2>\n<p>Names follow FMI's structured naming convention; indices are 1-based. A row stands for every variable of its pattern; the description is written for index i, j or k where that is unambiguous, otherwise it is the first variable's. Display units: N→kN, Pa→kPa, m/s→km/h, slope 1→‰.</p>\n");
    variable_sections(
        &mut h,
        table,
        "Inputs (held constant over each communication step; never set inputs keep their start values)",
    );

    if let Some(r) = reference {
        h.push_str(&reference_section(r));
    }
    if !estimates.is_empty() {
        h.push_str(&estimates_section(estimates));
    }

    write!(
        h,
        r#"<h2>Using the FMU</h2>
<p>FMI 2.0 co-simulation, one binary for linux64. Default experiment: 0 … {stop} s, communication step {step} s.
Variable communication step sizes are supported. fmi2GetFMUstate / fmi2SetFMUstate and serialization restore the
state bit for bit (also into another instance of the same FMU); fmi2Reset goes back to the start values.
Several instances may run in one process and on several threads. Log categories: logEvents, logStatusWarning,
logStatusDiscard, logStatusError, logStatusFatal, logCalls, logAll; error messages are always logged.</p>
<h3>Example (fmpy)</h3>
<pre>{script}</pre>
</body>
</html>
"#,
        stop = format_real(DEFAULT_STOP_TIME),
        step = format_real(DEFAULT_STEP_SIZE),
        script = esc(&example_script(config)),
    )
    .unwrap();
    h
}

/// documentation/index.html of the brake-system FMU (the train's air brake alone).
pub fn brake_index_html(
    table: &VariableTable,
    config: &TrainConfig,
    guid: &str,
    estimates: &[Estimate],
) -> String {
    let mut h = String::new();
    let f = &config.formation;
    let locos: Vec<String> = config
        .locomotives
        .iter()
        .map(|&i| (i + 1).to_string())
        .collect();
    h.push_str(&page_head(table.kind.fmu_name(), &f.name));
    write!(
        h,
        r#"<h1>{model}: the air brake of a heavy-haul train (FMI 2.0 co-simulation)</h1>
<p>Formation <b>{name}</b>: {desc}.<br>
{count} vehicles ({formation}); locomotives (vehicle indices): {locos}.<br>
FMU version {version}, guid <code>{guid}</code>, {nvars} variables.</p>
<h2>What the FMU computes</h2>
<p>The train's air brake alone, the same code as the built-in air brake of HeavyHaulTrain.fmu
(<code>brake.source</code> = 3): the brake pipe along the whole train as 1-D isothermal compressible flow
with wall friction, hose and branch losses; a 120-type distributing valve per wagon (service with quick
service, emergency with local venting, two-stage brake-cylinder rise with a switch pressure that can
scatter from valve to valve, release and recharge); each locomotive's brake valve (emergency, service
reduction at a set rate, release, recharge to the regulated pressure); radio distributed power (the
remotes repeat the lead's handle after <code>air.radio_delay</code>, or never with
<code>air.radio_lost</code>); the end-of-train vent. The train's motion does not act on the brake, so the
coupling to a train model is one way: the brake's BC pressures are the train's inputs.</p>
<p><b>Coupling to the train FMU.</b> Connect <code>vehicle[i].air.bc_step_mean</code> to
HeavyHaulTrain.fmu's <code>vehicle[i].bc_pressure</code> (with its <code>brake.source</code> = 1). Step the
brake first over [t, t+h], then the train over the same interval with those pressures: the
<code>bc_step_mean</code> outputs are the pressures over the step as the train's own air brake applies
them (the mean of each 10 ms interval's ends). At h = 10 ms the pair then brakes bit for bit as the
train FMU with its built-in air brake.</p>
<p><b>Numerics.</b> Inside a communication step the brake advances in intervals of at most 10 ms; the
brake pipe steps explicitly at its stable step within each. fmi2DoStep lands exactly on t + h for any
h &gt; 0.</p>
"#,
        model = table.kind.fmu_name(),
        name = esc(&f.name),
        desc = esc(&f.description),
        count = config.vehicle_count(),
        formation = esc(&formation_text(config)),
        locos = if locos.is_empty() { "none".into() } else { locos.join(", ") },
        version = env!("CARGO_PKG_VERSION"),
        guid = esc(guid),
        nvars = table.variables.len(),
    )
    .unwrap();
    h.push_str("<h2>Variables</h2>\n<p>Names follow FMI's structured naming convention; indices are 1-based. Display units: Pa→kPa.</p>\n");
    variable_sections(
        &mut h,
        table,
        "Inputs (a handle acts when its value changes)",
    );
    let brake_estimates: Vec<Estimate> = estimates
        .iter()
        .filter(|e| e.file.contains("brake"))
        .cloned()
        .collect();
    if !brake_estimates.is_empty() {
        h.push_str(&estimates_section(&brake_estimates));
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_summary_is_read_and_listed() {
        let header = REFERENCE_COLUMNS.join("\t");
        let text = format!(
            "{header}\nlevel\tLevel track\tcombined\t263.6\t107\t356.4\t169\t750.4\t59.6\n"
        );
        let files = vec![
            ("level.json".to_string(), std::path::PathBuf::new()),
            ("envelopes.png".to_string(), std::path::PathBuf::new()),
        ];
        let r = Reference::parse(&text, &files).unwrap();
        assert_eq!(r.formation, "combined");
        assert_eq!(r.figures, vec!["envelopes.png".to_string()]);
        let html = reference_section(&r);
        assert!(html.contains("<td>356.4</td><td>169</td>"));
        assert!(html.contains("../extra/reference/envelopes.png"));
        assert!(Reference::parse("scenario\ttitle\n", &files).is_err());
        let two = format!("{text}convex\tConvex\tother\t1\t1\t1\t1\t1\t1\n");
        assert!(Reference::parse(&two, &files).is_err());
    }

    #[test]
    fn estimates_are_collected_from_the_resource_files() {
        let resources = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../resources");
        let list = estimates(&resources).unwrap();
        assert!(list.iter().all(|e| e.text.contains("[E]") && e.line > 0));
        // The ballast shear coupling of Zhai's track is one (resources/track/ballasted_75kg.toml).
        assert!(list
            .iter()
            .any(|e| e.file.ends_with("ballasted_75kg.toml")
                && e.text.starts_with("shear_stiffness")));
        let html = estimates_section(&list);
        assert_eq!(html.matches("<tr><td>").count(), list.len());
    }

    #[test]
    fn names_split_into_patterns() {
        let (t, i) = split_indices("coupler[12].force");
        assert_eq!(t, vec!["coupler[", "].force"]);
        assert_eq!(i, vec![12]);
        let (t, i) = split_indices("train.speed");
        assert_eq!(t, vec!["train.speed"]);
        assert!(i.is_empty());
    }
}
