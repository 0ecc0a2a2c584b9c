//! Shared by the FMI robustness tests (`fmi_fuzz.rs`, `fmi_robustness.rs`): the C logger of
//! `fmi_abi.rs` (compiled with `cc` at test time, since stable Rust cannot define a variadic
//! function), FMU-style resources directories for any formation, an instance wrapper over the
//! C ABI, a deterministic PRNG and the resident set size.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::ptr;
use std::sync::{Arc, Mutex, OnceLock};

use heavy_haul_train::config::{self, TrainConfig, FMU_FORMATION_FILE};
use heavy_haul_train::fmi::*;
use heavy_haul_train::model::{ModelKind, FMU_KIND_FILE};
use heavy_haul_train::model_description;
use heavy_haul_train::variables::{Causality, VarType, VariableTable};
use heavy_haul_train::Model;

// ---------------------------------------------------------------------------------------------
// The C logger, shared by the ABI tests: formats with vsnprintf, hands the text to a Rust sink.

const LOGGER_C: &str = r#"
#include <stdarg.h>
#include <stdio.h>
typedef void (*sink_fn)(void *ctx, const char *instance, int status, const char *category,
                        const char *format, const char *message);
typedef struct { sink_fn sink; void *ctx; } env_t;
void hht_test_logger(void *env, const char *instance, int status, const char *category,
                     const char *format, ...) {
    char buf[16384];
    va_list ap;
    va_start(ap, format);
    vsnprintf(buf, sizeof buf, format, ap);
    va_end(ap);
    env_t *e = (env_t *)env;
    if (e && e->sink) e->sink(e->ctx, instance, status, category, format, buf);
}
"#;

pub fn c_logger() -> fmi2CallbackLogger {
    static ADDR: OnceLock<usize> = OnceLock::new();
    let addr = *ADDR.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fmi_support_logger");
        std::fs::create_dir_all(&dir).unwrap();
        let pid = std::process::id();
        let src = dir.join(format!("logger-{pid}.c"));
        let lib = dir.join(format!("liblogger-{pid}.so"));
        std::fs::write(&src, LOGGER_C).unwrap();
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        let status = Command::new(&cc)
            .args(["-shared", "-fPIC", "-O1", "-o"])
            .arg(&lib)
            .arg(&src)
            .status()
            .unwrap_or_else(|e| panic!("cannot run the C compiler '{cc}': {e}"));
        assert!(status.success(), "compiling the test logger failed");
        let path = CString::new(lib.to_str().unwrap()).unwrap();
        // SAFETY: loading a library we just compiled; the handle stays open for the process.
        unsafe {
            let handle = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
            assert!(!handle.is_null(), "dlopen of the test logger failed");
            let sym = libc::dlsym(handle, c"hht_test_logger".as_ptr());
            assert!(!sym.is_null(), "the test logger has no hht_test_logger");
            sym as usize
        }
    });
    // SAFETY: the symbol is a C function with exactly the fmi2CallbackLogger signature.
    unsafe { std::mem::transmute::<usize, fmi2CallbackLogger>(addr) }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub format: String,
    pub message: String,
}

type Sink = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

#[repr(C)]
struct Env {
    sink: Sink,
    ctx: *mut c_void,
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<null>".into()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let records = &*(ctx as *const Mutex<Vec<Record>>);
    records.lock().unwrap().push(Record {
        instance: text(instance),
        status,
        category: text(category),
        format: text(format),
        message: text(message),
    });
}

/// The importer side of the logger: the environment passed to the FMU and what it received.
pub struct Log {
    env: Box<Env>,
    records: Box<Mutex<Vec<Record>>>,
}

// SAFETY: the records are behind a mutex; the environment is only read by the C logger.
unsafe impl Send for Log {}

impl Default for Log {
    fn default() -> Self {
        Log::new()
    }
}

impl Log {
    pub fn new() -> Log {
        let records = Box::new(Mutex::new(Vec::new()));
        let env = Box::new(Env {
            sink,
            ctx: &*records as *const Mutex<Vec<Record>> as *mut c_void,
        });
        Log { env, records }
    }

    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(c_logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*self.env as *const Env as *mut c_void,
        }
    }

    pub fn take(&self) -> Vec<Record> {
        std::mem::take(&mut *self.records.lock().unwrap())
    }
}

/// The log category of the messages of a status.
pub fn category_of(status: fmi2Status) -> &'static str {
    [
        (fmi2Warning, "logStatusWarning"),
        (fmi2Discard, "logStatusDiscard"),
        (fmi2Error, "logStatusError"),
        (fmi2Fatal, "logStatusFatal"),
    ]
    .iter()
    .find(|(s, _)| *s == status)
    .map_or("logEvents", |(_, c)| c)
}

/// Checks what a call logged: every record uses "%s"; a call that returned `status` other
/// than fmi2OK logged at least one message of that status, in its category, that starts with
/// the function's name; a call that returned fmi2OK logged nothing of status Warning or worse.
/// Returns a description of what is wrong, if anything.
pub fn check_log(function: &str, status: fmi2Status, records: &[Record]) -> Option<String> {
    if let Some(r) = records.iter().find(|r| r.format != "%s") {
        return Some(format!(
            "{function}: logged with format {:?}: {r:?}",
            r.format
        ));
    }
    if status == fmi2OK {
        if let Some(r) = records.iter().find(|r| r.status != fmi2OK) {
            return Some(format!("{function} returned fmi2OK but logged {r:?}"));
        }
        return None;
    }
    let ok = records.iter().any(|r| {
        r.status == status
            && r.category == category_of(status)
            && r.message.starts_with(function)
            && r.message.len() > function.len() + 10
    });
    if ok {
        None
    } else {
        Some(format!(
            "{function} returned status {status} without a matching log message: {records:#?}"
        ))
    }
}

// ---------------------------------------------------------------------------------------------
// Resources and formations

/// `CARGO_TARGET_TMPDIR/<tag>-<pid>`, the root of this test binary's files.
pub fn tmp_root(tag: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{tag}-{}", std::process::id()))
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), dest).unwrap();
        }
    }
}

/// A resources/ directory as the FMU carries it — the source tree's resources plus
/// `formation_toml` as formation.toml — at `root/resources`.
pub fn make_resources(root: &Path, formation_toml: &str) -> PathBuf {
    let dir = root.join("resources");
    if dir.exists() {
        std::fs::remove_dir_all(&dir).unwrap();
    }
    copy_dir(&config::default_resource_dir(), &dir);
    std::fs::write(dir.join(FMU_FORMATION_FILE), formation_toml).unwrap();
    dir
}

/// The text of a formation file in the source tree's resources/formations/.
pub fn formation_file(name: &str) -> String {
    std::fs::read_to_string(config::default_resource_dir().join("formations").join(name)).unwrap()
}

/// A small formation: `groups` of (vehicle type, count) from the head, brake stations at the
/// given 1-based vehicles.
pub fn formation_toml(name: &str, groups: &[(&str, usize)], stations: &[usize]) -> String {
    let mut s = format!("name = \"{name}\"\ndescription = \"test formation\"\n");
    for (t, n) in groups {
        s.push_str(&format!("\n[[vehicles]]\ntype = \"{t}\"\ncount = {n}\n"));
    }
    let list: Vec<String> = stations.iter().map(|k| k.to_string()).collect();
    s.push_str(&format!("\n[brake]\nstations = [{}]\n", list.join(", ")));
    s
}

pub fn uri(dir: &Path) -> String {
    format!("file://{}", dir.display())
}

/// One formation's FMU as an importer sees it: resources directory, variable table, guid.
pub struct Formation {
    pub dir: PathBuf,
    pub uri: String,
    pub config: Arc<TrainConfig>,
    pub table: VariableTable,
    pub guid: String,
}

impl Formation {
    /// The formation of the resources directory `dir` (which holds formation.toml).
    pub fn at(dir: PathBuf) -> Formation {
        let kind = ModelKind::of_resources(&dir).unwrap();
        let (config, model) = Model::load(kind, &dir, &dir.join(FMU_FORMATION_FILE)).unwrap();
        let table = VariableTable::for_model(&model);
        let guid = model_description::guid(&table, &config);
        Formation {
            uri: uri(&dir),
            dir,
            config,
            table,
            guid,
        }
    }

    /// A resources directory with `formation_toml` under `root`, and its formation.
    pub fn make(root: &Path, formation_toml: &str) -> Formation {
        Formation::at(make_resources(root, formation_toml))
    }

    pub fn vehicles(&self) -> usize {
        self.config.vehicle_count()
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .by_name(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    }

    pub fn vrs(&self, t: VarType) -> Vec<u32> {
        self.vrs_where(|v| v.var_type == t)
    }

    pub fn outputs(&self, t: VarType) -> Vec<u32> {
        self.vrs_where(|v| v.var_type == t && v.causality == Causality::Output)
    }

    pub fn vrs_where(
        &self,
        keep: impl Fn(&heavy_haul_train::variables::Variable) -> bool,
    ) -> Vec<u32> {
        self.table
            .variables
            .iter()
            .filter(|v| keep(v))
            .map(|v| v.value_reference)
            .collect()
    }
}

/// The default formation (212 vehicles) in a resources directory under `root`.
pub fn default_formation(root: &Path) -> Formation {
    Formation::make(root, &formation_file(config::DEFAULT_FORMATION_FILE))
}

/// The brake-system FMU (HeavyHaulBrake) of the default formation, its resources under `root`.
pub fn default_brake_system(root: &Path) -> Formation {
    let dir = make_resources(root, &formation_file(config::DEFAULT_FORMATION_FILE));
    std::fs::write(dir.join(FMU_KIND_FILE), "model = \"HeavyHaulBrake\"\n").unwrap();
    Formation::at(dir)
}

// ---------------------------------------------------------------------------------------------
// An instance

/// Everything an importer can read: every variable's value (Reals as bit patterns).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Snapshot {
    pub reals: Vec<u64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<fmi2Boolean>,
}

pub fn instantiate_raw(
    name: &str,
    fmu_type: fmi2Type,
    guid: &str,
    resource_uri: &str,
    logging_on: bool,
    log: &Log,
) -> fmi2Component {
    let callbacks = log.callbacks();
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    let location = CString::new(resource_uri).unwrap();
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            location.as_ptr(),
            &callbacks,
            fmi2False,
            if logging_on { fmi2True } else { fmi2False },
        )
    }
}

/// One instance, its logger and its formation's variables.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Log,
    pub real_vrs: Vec<u32>,
    pub integer_vrs: Vec<u32>,
    pub boolean_vrs: Vec<u32>,
}

// SAFETY: an FMU instance may be used from any thread, one thread at a time; tests move it
// whole into one thread.
unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(f: &Formation) -> Fmu {
        Fmu::named(f, "train", false)
    }

    pub fn named(f: &Formation, name: &str, logging_on: bool) -> Fmu {
        let log = Log::new();
        let c = instantiate_raw(name, fmi2CoSimulation, &f.guid, &f.uri, logging_on, &log);
        assert!(!c.is_null(), "instantiation failed: {:#?}", log.take());
        Fmu {
            c,
            log,
            real_vrs: f.vrs(VarType::Real),
            integer_vrs: f.vrs(VarType::Integer),
            boolean_vrs: f.vrs(VarType::Boolean),
        }
    }

    pub fn ok(&self, status: fmi2Status, what: &str) {
        assert_eq!(status, fmi2OK, "{what} failed: {:#?}", self.log.take());
    }

    pub fn init(&self, start: f64) {
        unsafe {
            self.ok(
                fmi2SetupExperiment(self.c, fmi2False, 0.0, start, fmi2False, 0.0),
                "setup",
            );
            self.ok(fmi2EnterInitializationMode(self.c), "enter init");
            self.ok(fmi2ExitInitializationMode(self.c), "exit init");
        }
    }

    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_integers(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.ok(s, "fmi2GetReal");
        out
    }

    pub fn integers(&self, vrs: &[u32]) -> Vec<i32> {
        let mut out = vec![0; vrs.len()];
        let s = unsafe { fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.ok(s, "fmi2GetInteger");
        out
    }

    pub fn booleans(&self, vrs: &[u32]) -> Vec<fmi2Boolean> {
        let mut out = vec![0; vrs.len()];
        let s = unsafe { fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.ok(s, "fmi2GetBoolean");
        out
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    /// Every variable's value.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            reals: self
                .reals(&self.real_vrs)
                .iter()
                .map(|x| x.to_bits())
                .collect(),
            integers: self.integers(&self.integer_vrs),
            booleans: self.booleans(&self.boolean_vrs),
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        let s = unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) };
        self.ok(s, "fmi2GetRealStatus");
        t
    }

    pub fn terminated(&self) -> bool {
        let mut b = -1;
        let s = unsafe { fmi2GetBooleanStatus(self.c, fmi2Terminated, &mut b) };
        self.ok(s, "fmi2GetBooleanStatus");
        b == fmi2True
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        self.ok(
            unsafe { fmi2GetFMUstate(self.c, &mut s) },
            "fmi2GetFMUstate",
        );
        assert!(!s.is_null());
        s
    }

    pub fn set_state(&self, s: fmi2FMUstate) {
        self.ok(unsafe { fmi2SetFMUstate(self.c, s) }, "fmi2SetFMUstate");
    }

    pub fn free_state(&self, mut s: fmi2FMUstate) {
        self.ok(
            unsafe { fmi2FreeFMUstate(self.c, &mut s) },
            "fmi2FreeFMUstate",
        );
        assert!(s.is_null());
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        self.ok(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            "fmi2SerializedFMUstateSize",
        );
        let mut bytes = vec![0u8; size];
        self.ok(
            unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) },
            "fmi2SerializeFMUstate",
        );
        bytes
    }

    /// The current state, serialized (the state made for it is freed again).
    pub fn serialized_state(&self) -> Vec<u8> {
        let s = self.get_state();
        let bytes = self.serialize(s);
        self.free_state(s);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let status = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        (status, s)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

// ---------------------------------------------------------------------------------------------
// A deterministic PRNG and the resident set size

/// SplitMix64 (Steele, Lea & Flood 2014): tiny, fast, passes BigCrush; plenty for test inputs.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        ((self.next_u64() as u128 * n as u128) >> 64) as usize
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Log-uniform in [lo, hi] (0 < lo < hi).
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Resident set size of this process [bytes] (/proc/self/statm, second field, in pages).
pub fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as u64;
    pages * page
}
