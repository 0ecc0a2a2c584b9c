//! A second FMI 2.0 importer, independent of fmpy and of this crate's FMI glue: it unzips the
//! built `HeavyHaulTrain.fmu`, reads its modelDescription.xml, dlopen()s
//! `binaries/linux64/<modelIdentifier>.so`, binds every FMI 2.0 function by the standard's
//! symbol names with its own C types, and drives the FMU as any importer would. The outputs of
//! every step must equal, bit for bit, those of the model run directly in Rust
//! (`Model::do_step`) on the same inputs.
//!
//! The FMU is `HHT_FMU`, or `target/fmu/HeavyHaulTrain.fmu` (built by `cargo run --release -p
//! fmu-build`). The test is `#[ignore]`d in plain `cargo test`, which does not build the FMU (an
//! FMU left from an older build would be compared with newer code); `scripts/test_all.sh` runs
//! it right after building the FMU: `cargo test --release --test second_importer -- --ignored`
//! with `HHT_REQUIRE_FMU=1`, which makes a missing FMU a failure instead of a skip.
//! (The `fmi` crate of crates.io was considered and not used: its `fmi-sys` runs bindgen at
//! build time, which needs libclang, a system library this project's machines lack.)

mod fmi_support;

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::ptr;
use std::sync::Arc;

use heavy_haul_train::config::{TrainConfig, FMU_FORMATION_FILE};
use heavy_haul_train::model::ModelKind;
use heavy_haul_train::variables::VariableTable;
use heavy_haul_train::Model;

// ---------------------------------------------------------------------------------------------
// The standard's C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h), declared here anew

type Component = *mut c_void;
type Status = c_int;
const OK: Status = 0;
const DISCARD: Status = 2;
const ERROR: Status = 3;
const CO_SIMULATION: c_int = 1;

#[repr(C)]
struct CallbackFunctions {
    logger: *const c_void,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> Component;
type FreeInstance = unsafe extern "C" fn(Component);
type SetupExperiment = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
type NoArgs = unsafe extern "C" fn(Component) -> Status;
type GetReal = unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status;
type SetReal = unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status;
type GetInteger = unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> Status;
type SetInteger = unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status;
type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
type GetRealStatus = unsafe extern "C" fn(Component, c_int, *mut f64) -> Status;
type GetFMUstate = unsafe extern "C" fn(Component, *mut *mut c_void) -> Status;
type SerializedSize = unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> Status;
type Serialize = unsafe extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> Status;
type GetString = unsafe extern "C" fn() -> *const c_char;

/// Every function of fmi2Functions.h: an importer such as fmpy binds them all at load time.
const ALL_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The loaded library and its functions.
struct Library {
    symbols: HashMap<&'static str, usize>,
}

impl Library {
    fn open(path: &Path) -> Library {
        let c = CString::new(path.to_str().unwrap()).unwrap();
        // SAFETY: loading the FMU's library, as any importer does; it stays loaded.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            let e = unsafe { CStr::from_ptr(libc::dlerror()) };
            panic!("dlopen {}: {}", path.display(), e.to_string_lossy());
        }
        let mut symbols = HashMap::new();
        for name in ALL_FUNCTIONS {
            let s = CString::new(name).unwrap();
            let p = unsafe { libc::dlsym(handle, s.as_ptr()) };
            assert!(!p.is_null(), "{} exports no {name}", path.display());
            symbols.insert(name, p as usize);
        }
        Library { symbols }
    }

    /// The function `name` as a `T` (a function pointer type matching its C signature).
    fn get<T: Copy>(&self, name: &str) -> T {
        assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<usize>());
        let p = self.symbols[name];
        // SAFETY: T is the function pointer type of the standard's declaration of `name`.
        unsafe { std::mem::transmute_copy::<usize, T>(&p) }
    }
}

// ---------------------------------------------------------------------------------------------
// The .fmu: unzip, modelDescription.xml

#[derive(Debug, Clone)]
struct ScalarVariable {
    name: String,
    value_reference: u32,
    causality: String,
    var_type: String,
}

#[derive(Debug, Default)]
struct ModelDescription {
    fmi_version: String,
    guid: String,
    model_identifier: String,
    capabilities: HashMap<String, String>,
    variables: Vec<ScalarVariable>,
}

impl ModelDescription {
    fn parse(xml: &str) -> ModelDescription {
        use quick_xml::events::{BytesStart, Event};
        let attrs = |e: &BytesStart| -> HashMap<String, String> {
            e.attributes()
                .map(|a| {
                    let a = a.unwrap();
                    (
                        String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                        a.unescape_value().unwrap().into_owned(),
                    )
                })
                .collect()
        };
        let mut md = ModelDescription::default();
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut current: Option<ScalarVariable> = None;
        loop {
            match reader.read_event().unwrap() {
                Event::Start(e) | Event::Empty(e) => {
                    let a = attrs(&e);
                    match e.name().as_ref() {
                        b"fmiModelDescription" => {
                            md.fmi_version = a["fmiVersion"].clone();
                            md.guid = a["guid"].clone();
                        }
                        b"CoSimulation" => {
                            md.model_identifier = a["modelIdentifier"].clone();
                            md.capabilities = a;
                        }
                        b"ScalarVariable" => {
                            current = Some(ScalarVariable {
                                name: a["name"].clone(),
                                value_reference: a["valueReference"].parse().unwrap(),
                                causality: a.get("causality").cloned().unwrap_or("local".into()),
                                var_type: String::new(),
                            })
                        }
                        t @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                            if let Some(v) = current.as_mut() {
                                v.var_type = String::from_utf8(t.to_vec()).unwrap();
                            }
                        }
                        _ => {}
                    }
                }
                Event::End(e) if e.name().as_ref() == b"ScalarVariable" => {
                    md.variables.push(current.take().unwrap());
                }
                Event::Eof => break,
                _ => {}
            }
        }
        md
    }

    fn vr(&self, name: &str) -> u32 {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("the modelDescription has no {name}"))
            .value_reference
    }
}

/// Unzips the FMU into `dir` (which must not exist) and returns `dir`.
fn unzip(fmu: &Path, dir: &Path) -> PathBuf {
    let file = std::fs::File::open(fmu).unwrap();
    let mut archive = zip::ZipArchive::new(file).unwrap();
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).unwrap();
        let name = entry
            .enclosed_name()
            .expect("entry names stay inside the archive");
        let path = dir.join(name);
        if entry.is_dir() {
            std::fs::create_dir_all(&path).unwrap();
            continue;
        }
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        std::fs::write(&path, bytes).unwrap();
    }
    dir.to_path_buf()
}

fn fmu_path() -> Option<PathBuf> {
    let path = std::env::var_os("HHT_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/HeavyHaulTrain.fmu")
        });
    if path.is_file() {
        Some(path)
    } else if std::env::var_os("HHT_REQUIRE_FMU").is_some() {
        panic!(
            "the FMU {} is missing: build it with `cargo run --release -p fmu-build`",
            path.display()
        );
    } else {
        eprintln!(
            "SKIPPED: the FMU {} is not built (cargo run --release -p fmu-build), or set HHT_FMU",
            path.display()
        );
        None
    }
}

// ---------------------------------------------------------------------------------------------
// The importer

struct Importer {
    lib: Library,
    md: ModelDescription,
    resources: PathBuf,
}

struct Instance<'a> {
    imp: &'a Importer,
    c: Component,
    log: fmi_support::Log,
}

impl Importer {
    fn load(fmu: &Path) -> Importer {
        Importer::load_into(fmu, "second_importer")
    }

    /// Unzips `fmu` below the temporary folder `tag` (one per FMU a test loads).
    fn load_into(fmu: &Path, tag: &str) -> Importer {
        let dir = fmi_support::tmp_root(tag).join("unzipped");
        if dir.exists() {
            std::fs::remove_dir_all(&dir).unwrap();
        }
        let dir = unzip(fmu, &dir);
        let md = ModelDescription::parse(
            &std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap(),
        );
        let so = dir
            .join("binaries/linux64")
            .join(format!("{}.so", md.model_identifier));
        Importer {
            lib: Library::open(&so),
            resources: dir.join("resources"),
            md,
        }
    }

    fn instantiate(&self, name: &str) -> Instance<'_> {
        let log = fmi_support::Log::new();
        let cb = log.callbacks();
        let callbacks = CallbackFunctions {
            logger: cb.logger.map_or(ptr::null(), |f| f as *const c_void),
            allocate_memory: ptr::null(),
            free_memory: ptr::null(),
            step_finished: ptr::null(),
            component_environment: cb.componentEnvironment,
        };
        let instantiate: Instantiate = self.lib.get("fmi2Instantiate");
        let name = CString::new(name).unwrap();
        let guid = CString::new(self.md.guid.clone()).unwrap();
        let uri = CString::new(format!("file://{}", self.resources.display())).unwrap();
        let c = unsafe {
            instantiate(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed: {:#?}", log.take());
        Instance { imp: self, c, log }
    }
}

impl Instance<'_> {
    fn ok(&self, status: Status, what: &str) {
        assert_eq!(status, OK, "{what}: {:#?}", self.log.take());
    }

    fn call(&self, name: &str) {
        let f: NoArgs = self.imp.lib.get(name);
        self.ok(unsafe { f(self.c) }, name);
    }

    fn set_reals(&self, vrs: &[u32], values: &[f64]) {
        let f: SetReal = self.imp.lib.get("fmi2SetReal");
        self.ok(
            unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            "fmi2SetReal",
        );
    }

    fn set_integers(&self, vrs: &[u32], values: &[c_int]) {
        let f: SetInteger = self.imp.lib.get("fmi2SetInteger");
        self.ok(
            unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            "fmi2SetInteger",
        );
    }

    fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let f: GetReal = self.imp.lib.get("fmi2GetReal");
        let mut v = vec![0.0; vrs.len()];
        self.ok(
            unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            "fmi2GetReal",
        );
        v
    }

    fn integers(&self, vrs: &[u32]) -> Vec<c_int> {
        let f: GetInteger = self.imp.lib.get("fmi2GetInteger");
        let mut v = vec![0; vrs.len()];
        self.ok(
            unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            "fmi2GetInteger",
        );
        v
    }

    fn step(&self, t: f64, h: f64) -> Status {
        let f: DoStep = self.imp.lib.get("fmi2DoStep");
        unsafe { f(self.c, t, h, 1) }
    }

    fn serialized_state(&self) -> Vec<u8> {
        let get: GetFMUstate = self.imp.lib.get("fmi2GetFMUstate");
        let size_of: SerializedSize = self.imp.lib.get("fmi2SerializedFMUstateSize");
        let serialize: Serialize = self.imp.lib.get("fmi2SerializeFMUstate");
        let free: GetFMUstate = self.imp.lib.get("fmi2FreeFMUstate");
        let mut s: *mut c_void = ptr::null_mut();
        unsafe {
            self.ok(get(self.c, &mut s), "fmi2GetFMUstate");
            let mut size = 0;
            self.ok(size_of(self.c, s, &mut size), "fmi2SerializedFMUstateSize");
            let mut b = vec![0u8; size];
            self.ok(
                serialize(self.c, s, b.as_mut_ptr() as *mut c_char, size),
                "fmi2SerializeFMUstate",
            );
            self.ok(free(self.c, &mut s), "fmi2FreeFMUstate");
            b
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        let free: FreeInstance = self.imp.lib.get("fmi2FreeInstance");
        unsafe { free(self.c) };
    }
}

// ---------------------------------------------------------------------------------------------
// The comparison

/// A run's inputs: per communication step, its size and the input values by name.
struct Scenario {
    integers: Vec<(String, i32)>,
    parameters: Vec<(String, f64)>,
    steps: Vec<(f64, Vec<(String, f64)>)>,
}

fn scenarios(vehicles: usize, stations: usize) -> Vec<(&'static str, Scenario)> {
    // Emergency braking on the built-in concave profile, per-vehicle pressures from a wave at
    // 250 m/s, variable communication steps.
    let sizes = [0.05, 0.02, 0.1, 1.0 / 3.0, 0.05, 0.007, 0.25];
    let mut steps = Vec::new();
    let mut t = 0.0;
    for k in 0..180 {
        let h = sizes[k % sizes.len()];
        let mut inputs = Vec::new();
        for i in 1..=vehicles {
            let arrival = i as f64 * 12.5 / 250.0;
            let p = if t < arrival {
                0.0
            } else {
                (400e3 * (t - arrival) / 2.0 + 60e3).min(420e3)
            };
            inputs.push((format!("vehicle[{i}].bc_pressure"), p));
        }
        inputs.push(("loco[1].force".into(), if t < 2.0 { 200e3 } else { -150e3 }));
        steps.push((h, inputs));
        t += h;
    }
    let wave = Scenario {
        integers: vec![("profile.source".into(), 2)],
        parameters: vec![
            ("profile.grade_before".into(), -0.004),
            ("profile.grade_after".into(), 0.004),
            ("v0".into(), 75.0 / 3.6),
        ],
        steps,
    };
    // Station pressures (brake.source = 2), gradient inputs, another slack and step size.
    let mut steps = Vec::new();
    for k in 0..150 {
        let t = k as f64 * 0.1;
        let mut inputs = Vec::new();
        for s in 1..=stations {
            inputs.push((
                format!("brake.station[{s}].bc_pressure"),
                (50e3 * (t - 0.4 * s as f64)).clamp(0.0, 380e3),
            ));
        }
        for i in 1..=vehicles {
            inputs.push((
                format!("vehicle[{i}].gradient"),
                0.003 * ((i as f64 / 30.0 + t / 10.0).sin()),
            ));
        }
        steps.push((0.1, inputs));
    }
    let stations = Scenario {
        integers: vec![("brake.source".into(), 2)],
        parameters: vec![
            ("coupler.slack".into(), 0.03),
            ("solver.step_size".into(), 5e-4),
        ],
        steps,
    };
    vec![
        ("wave on the concave profile", wave),
        ("stations", stations),
    ]
}

/// The modelDescription and this build's variable table are the same list.
fn assert_same_variables(md: &ModelDescription, table: &VariableTable) {
    assert_eq!(md.variables.len(), table.variables.len());
    for (x, v) in md.variables.iter().zip(&table.variables) {
        assert_eq!(
            (
                x.name.as_str(),
                x.value_reference,
                x.causality.as_str(),
                x.var_type.as_str()
            ),
            (
                v.name.as_str(),
                v.value_reference,
                v.causality.name(),
                v.var_type.name()
            )
        );
    }
}

#[test]
#[ignore = "needs the built FMU; scripts/test_all.sh runs it after the FMU build"]
fn the_built_fmu_through_a_second_importer_matches_the_model_run_directly() {
    let Some(fmu) = fmu_path() else {
        return;
    };
    // Load times, for the record (issue 21; shown with --nocapture, not asserted: the machine
    // is shared).
    let loading = std::time::Instant::now();
    let imp = Importer::load(&fmu);
    let loaded = loading.elapsed();
    let md = &imp.md;
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_identifier, "HeavyHaulTrain");
    for cap in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
    ] {
        assert_eq!(
            md.capabilities.get(cap).map(String::as_str),
            Some("true"),
            "{cap}"
        );
    }
    let version: GetString = imp.lib.get("fmi2GetVersion");
    assert_eq!(
        unsafe { CStr::from_ptr(version()) }.to_str().unwrap(),
        "2.0"
    );
    // The library is the FMU's own, not this test binary's copy of the glue.
    let ours = heavy_haul_train::fmi::fmi2DoStep as *const () as usize;
    assert_ne!(imp.lib.symbols["fmi2DoStep"], ours);

    // The model run directly, from the FMU's own resources.
    let config = Arc::new(
        TrainConfig::load(&imp.resources, &imp.resources.join(FMU_FORMATION_FILE)).unwrap(),
    );
    let table = VariableTable::for_model(&Model::new(config.clone()));
    assert_same_variables(md, &table);
    let outputs: Vec<&ScalarVariable> = md
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .collect();
    let real_out: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == "Real")
        .map(|v| v.value_reference)
        .collect();
    let int_out: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == "Integer")
        .map(|v| v.value_reference)
        .collect();

    let mut compared = 0usize;
    for (what, sc) in scenarios(config.vehicle_count(), config.stations.len()) {
        let instantiating = std::time::Instant::now();
        let fmu = imp.instantiate("second importer");
        eprintln!(
            "second importer: unzip + modelDescription + dlopen {:.3} s, fmi2Instantiate {:.3} s",
            loaded.as_secs_f64(),
            instantiating.elapsed().as_secs_f64()
        );
        let setup: SetupExperiment = imp.lib.get("fmi2SetupExperiment");
        fmu.ok(unsafe { setup(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, "setup");
        fmu.call("fmi2EnterInitializationMode");
        let mut model = Model::new(config.clone());
        for (name, v) in &sc.integers {
            fmu.set_integers(&[md.vr(name)], &[*v]);
            table.set_integer(&mut model, md.vr(name), *v).unwrap();
        }
        for (name, v) in &sc.parameters {
            fmu.set_reals(&[md.vr(name)], &[*v]);
            table.set_real(&mut model, md.vr(name), *v).unwrap();
        }
        fmu.call("fmi2ExitInitializationMode");
        model.initialize(0.0);
        let mut t = 0.0;
        for (k, (h, inputs)) in sc.steps.iter().enumerate() {
            let vrs: Vec<u32> = inputs.iter().map(|(n, _)| md.vr(n)).collect();
            let values: Vec<f64> = inputs.iter().map(|(_, v)| *v).collect();
            fmu.set_reals(&vrs, &values);
            for (&vr, &v) in vrs.iter().zip(&values) {
                table.set_real(&mut model, vr, v).unwrap();
            }
            fmu.ok(fmu.step(t, *h), "fmi2DoStep");
            model.do_step(t, *h).unwrap();
            t += h;
            let got = fmu.reals(&real_out);
            for (&vr, x) in real_out.iter().zip(&got) {
                let want = table.get_real(&model, vr).unwrap();
                assert_eq!(
                    x.to_bits(),
                    want.to_bits(),
                    "{what}, step {k}: {} is {x} through the FMU, {want} in the model",
                    table.variables[vr as usize].name
                );
            }
            for (&vr, x) in int_out.iter().zip(fmu.integers(&int_out)) {
                assert_eq!(x, table.get_integer(&model, vr).unwrap());
            }
            compared += real_out.len() + int_out.len();
        }
        let mut last = f64::NAN;
        let status: GetRealStatus = imp.lib.get("fmi2GetRealStatus");
        fmu.ok(unsafe { status(fmu.c, 2, &mut last) }, "fmi2GetRealStatus");
        assert_eq!(last, t);
        // Refusals reach this importer's logger too.
        assert_eq!(fmu.step(t + 1.0, 0.1), ERROR);
        let r = fmu.log.take();
        assert!(
            r.len() == 1 && r[0].message.contains("currentCommunicationPoint"),
            "{r:#?}"
        );
        // Its serialized state restores into an instance of this build's glue (same format,
        // same formation), and the two go on alike.
        let bytes = fmu.serialized_state();
        let here = fmi_support::Formation::at(imp.resources.clone());
        assert_eq!(here.guid, md.guid);
        let g = fmi_support::Fmu::new(&here);
        let (st, s) = g.deserialize(&bytes);
        g.ok(st, "deserialize the .so's state");
        g.set_state(s);
        g.free_state(s);
        let status = fmu.step(t, 0.2);
        assert!(status != DISCARD && status != ERROR);
        g.ok(g.step(t, 0.2), "step");
        let got: Vec<u64> = fmu.reals(&real_out).iter().map(|x| x.to_bits()).collect();
        let want: Vec<u64> = g.reals(&real_out).iter().map(|x| x.to_bits()).collect();
        assert_eq!(
            got, want,
            "{what}: after restoring the .so's state in-process"
        );
        fmu.call("fmi2Terminate");
        println!(
            "{what}: {} steps, t = {t} s, outputs identical",
            sc.steps.len()
        );
    }
    println!("second importer: {compared} output values compared bit for bit");
    // The library stays mapped; the unzipped files can go.
    let _ = std::fs::remove_dir_all(imp.resources.parent().unwrap());
}

#[test]
#[ignore = "needs the built FMUs; scripts/test_all.sh runs it after the FMU build"]
fn the_built_brake_fmu_through_a_second_importer_matches_the_brake_model() {
    let Some(train_fmu) = fmu_path() else {
        return;
    };
    // fmu-build writes the brake-system FMU beside the train's.
    let fmu = train_fmu.with_file_name("HeavyHaulBrake.fmu");
    assert!(
        fmu.is_file(),
        "{} is missing: `cargo run --release -p fmu-build` builds it beside {}",
        fmu.display(),
        train_fmu.display()
    );
    let imp = Importer::load_into(&fmu, "second_importer_brake");
    let md = &imp.md;
    assert_eq!(md.model_identifier, "HeavyHaulBrake");
    let (_, mut model) = Model::load(
        ModelKind::BrakeSystem,
        &imp.resources,
        &imp.resources.join(FMU_FORMATION_FILE),
    )
    .unwrap();
    let table = VariableTable::for_model(&model);
    assert_same_variables(md, &table);
    let real_out: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.var_type == "Real")
        .map(|v| v.value_reference)
        .collect();
    let fmu = imp.instantiate("second importer, brake");
    let setup: SetupExperiment = imp.lib.get("fmi2SetupExperiment");
    fmu.ok(unsafe { setup(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, "setup");
    fmu.call("fmi2EnterInitializationMode");
    fmu.call("fmi2ExitInitializationMode");
    model.initialize(0.0);
    let lead = md.vr("loco[1].brake_handle");
    let (mut t, h) = (0.0, 0.01);
    // Emergency from the start, release at 10 s, then recharge.
    for k in 0..2000 {
        if k == 1000 {
            fmu.set_integers(&[lead], &[1]);
            table.set_integer(&mut model, lead, 1).unwrap();
        }
        fmu.ok(fmu.step(t, h), "fmi2DoStep");
        model.do_step(t, h).unwrap();
        t += h;
        for (&vr, x) in real_out.iter().zip(fmu.reals(&real_out)) {
            let want = table.get_real(&model, vr).unwrap();
            assert_eq!(
                x.to_bits(),
                want.to_bits(),
                "step {k}: {} is {x} through the FMU, {want} in the model",
                table.variables[vr as usize].name
            );
        }
    }
    // The release recharges the brake pipe from the locomotives (the emergency vented it).
    let bp = |i: usize| {
        table
            .get_real(&model, md.vr(&format!("vehicle[{i}].air.bp")))
            .unwrap()
    };
    eprintln!(
        "brake FMU, 10 s after the release: BP {:.0} / {:.0} / {:.0} kPa at vehicles 2, 106, 212",
        bp(2) / 1e3,
        bp(106) / 1e3,
        bp(212) / 1e3
    );
    assert!(bp(2) > 100e3, "the lead end recharges: BP {} Pa", bp(2));
}
