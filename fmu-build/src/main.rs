//! Builds `HeavyHaulTrain.fmu` for one formation.
//!
//! ```text
//! cargo run --release -p fmu-build [-- --formation FILE] [--out PATH] [--no-cargo-build]
//! cargo run --release -p fmu-build -- --write-golden   # rewrite modelDescription/modelDescription.xml
//! cargo run --release -p fmu-build -- --check-golden   # compare it with the generator (exit 1 on a difference)
//! ```
//!
//! Steps: build the release library (`$CARGO build --release -p heavy_haul_train --lib`), stage
//! the FMU's `resources/` (the repository's `resources/` tree plus the formation as
//! `resources/formation.toml`), load the train from the staged resources exactly as
//! fmi2Instantiate will, generate modelDescription.xml and documentation/index.html from the
//! variable table, add the reference results of the shipped scenarios (`reference/` →
//! `extra/reference/`, for their formation only), and zip everything (deflate, forward
//! slashes, fixed timestamps so that the same sources give the same archive).
//!
//! Portability of the binary: `-C link-arg=-static-libgcc` was tried and changes nothing —
//! with `panic = "unwind"` (needed so that the FMI glue can catch panics) Rust's unwinder links
//! `libgcc_s.so.1` itself, so it stays a NEEDED library; it is present on every glibc system
//! and only its oldest symbol versions are used (GCC_3.0, GCC_3.3, GCC_4.2.0). The glibc floor
//! is set by the glibc of the build machine (symbols up to GLIBC_2.34 from Rust's std on
//! Debian 12); an FMU for older systems has to be built on (or against a sysroot of) an older
//! distribution. Check with `objdump -p` / `objdump -T` on binaries/linux64/HeavyHaulTrain.so.

mod doc;

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::sync::Arc;

use heavy_haul_train::config::{self, TrainConfig, FMU_FORMATION_FILE};
use heavy_haul_train::model::{ModelKind, FMU_KIND_FILE};
use heavy_haul_train::model_description;
use heavy_haul_train::{Model, VariableTable};

const USAGE: &str =
    "usage: fmu-build [--formation FILE] [--out PATH] [--brake-out PATH] [--no-cargo-build]
       fmu-build --write-golden | --check-golden

  --formation FILE   formation file (default resources/formations/combined_2x10kt.toml)
  --out PATH         the train FMU to write (default target/fmu/HeavyHaulTrain.fmu)
  --brake-out PATH   the brake-system FMU to write, the train's air brake alone (default: beside
                     the train FMU, HeavyHaulBrake.fmu, or <stem>_brake.fmu for another --out;
                     not built for a formation without an air brake)
  --no-cargo-build   package the existing target/release/libheavy_haul_train.so as it is
  --write-golden     write the modelDescription.xml of both FMUs of the default formation to
                     modelDescription/ (modelDescription.xml, HeavyHaulBrake.xml)
  --check-golden     compare those files with the generator's output";

struct Args {
    formation: PathBuf,
    out: PathBuf,
    brake_out: Option<PathBuf>,
    cargo_build: bool,
    golden: Option<Golden>,
}

#[derive(Clone, Copy, PartialEq)]
enum Golden {
    Write,
    Check,
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build sits inside the workspace")
        .to_path_buf()
}

fn parse_args() -> Result<Args, String> {
    let root = repo_root();
    let mut args = Args {
        formation: root
            .join("resources")
            .join("formations")
            .join(config::DEFAULT_FORMATION_FILE),
        out: target_dir(&root).join("fmu").join("HeavyHaulTrain.fmu"),
        brake_out: None,
        cargo_build: true,
        golden: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--formation" => {
                args.formation = PathBuf::from(it.next().ok_or("--formation needs a file")?)
            }
            "--out" => args.out = PathBuf::from(it.next().ok_or("--out needs a path")?),
            "--brake-out" => {
                args.brake_out = Some(PathBuf::from(it.next().ok_or("--brake-out needs a path")?))
            }
            "--no-cargo-build" => args.cargo_build = false,
            "--write-golden" => args.golden = Some(Golden::Write),
            "--check-golden" => args.golden = Some(Golden::Check),
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    Ok(args)
}

fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                root.join(d)
            }
        }
        None => root.join("target"),
    }
}

/// The golden modelDescription.xml of the default formation's FMU of `kind`.
pub fn golden_path(kind: ModelKind) -> PathBuf {
    let dir = repo_root().join("modelDescription");
    match kind {
        ModelKind::Train => dir.join("modelDescription.xml"),
        ModelKind::BrakeSystem => dir.join(format!("{}.xml", kind.fmu_name())),
    }
}

/// The train of a formation loaded from a resource directory, and the default model and table
/// of its FMU of `kind`.
fn load(
    dir: &Path,
    formation: &Path,
    kind: ModelKind,
) -> Result<(Arc<TrainConfig>, Model, VariableTable), String> {
    let (config, model) = Model::load(kind, dir, formation)?;
    let table = VariableTable::for_model(&model);
    Ok((config, model, table))
}

fn golden(mode: Golden) -> Result<(), String> {
    for kind in [ModelKind::Train, ModelKind::BrakeSystem] {
        golden_of(mode, kind)?;
    }
    Ok(())
}

fn golden_of(mode: Golden, kind: ModelKind) -> Result<(), String> {
    let dir = config::default_resource_dir();
    let formation = dir.join("formations").join(config::DEFAULT_FORMATION_FILE);
    let (config, _, table) = load(&dir, &formation, kind)?;
    let xml = model_description::model_description(&table, &config);
    let path = golden_path(kind);
    match mode {
        Golden::Write => {
            fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
            fs::write(&path, &xml).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!(
                "wrote {} ({} variables, guid {})",
                path.display(),
                table.variables.len(),
                model_description::guid(&table, &config)
            );
            Ok(())
        }
        Golden::Check => {
            let old = fs::read_to_string(&path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            if old == xml {
                println!("{} is up to date", path.display());
                Ok(())
            } else {
                Err(format!(
                    "{} differs from the generator's output; regenerate it with\n  cargo run --release -p fmu-build -- --write-golden",
                    path.display()
                ))
            }
        }
    }
}

fn cargo_build_library(root: &Path) -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    println!("building the library: cargo build --release -p heavy_haul_train --lib");
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "-p", "heavy_haul_train", "--lib"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("cargo build failed ({status})"))
    }
}

/// Every regular file under `dir`, as (path relative to `dir` with forward slashes, full path),
/// sorted. Symbolic links are refused: an FMU holds no links.
fn files_under(dir: &Path) -> Result<Vec<(String, PathBuf)>, String> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<(String, PathBuf)>) -> Result<(), String> {
        let entries =
            fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        for entry in entries {
            let entry = entry.map_err(|e| e.to_string())?;
            let path = entry.path();
            let kind = entry.file_type().map_err(|e| e.to_string())?;
            if kind.is_symlink() {
                return Err(format!(
                    "{} is a symbolic link; an FMU cannot hold links",
                    path.display()
                ));
            } else if kind.is_dir() {
                walk(base, &path, out)?;
            } else if kind.is_file() {
                let rel = path.strip_prefix(base).unwrap();
                let name: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                out.push((name.join("/"), path));
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out)?;
    out.sort();
    Ok(out)
}

/// Copies the repository's resources/ and the formation into a fresh staging directory.
fn stage_resources(root: &Path, formation: &Path, staging: &Path) -> Result<(), String> {
    if staging.exists() {
        fs::remove_dir_all(staging).map_err(|e| e.to_string())?;
    }
    for (rel, full) in files_under(&root.join("resources"))? {
        let dest = staging.join(&rel);
        fs::create_dir_all(dest.parent().unwrap()).map_err(|e| e.to_string())?;
        fs::copy(&full, &dest).map_err(|e| format!("cannot copy {}: {e}", full.display()))?;
    }
    fs::copy(formation, staging.join(FMU_FORMATION_FILE))
        .map_err(|e| format!("cannot copy the formation {}: {e}", formation.display()))?;
    Ok(())
}

/// The reference results of the shipped scenarios (`reference/`, written by
/// `examples/run_scenarios.py --write-reference`) if they were computed for this formation:
/// an FMU of another formation ships none rather than another train's numbers.
fn reference_for(root: &Path, formation: &str) -> Result<Option<doc::Reference>, String> {
    let dir = root.join(REFERENCE_DIR);
    let summary = dir.join(doc::REFERENCE_SUMMARY);
    if !summary.is_file() {
        return Ok(None);
    }
    let text = fs::read_to_string(&summary)
        .map_err(|e| format!("cannot read {}: {e}", summary.display()))?;
    let reference = doc::Reference::parse(&text, &files_under(&dir)?)
        .map_err(|e| format!("{}: {e}", summary.display()))?;
    Ok((reference.formation == formation).then_some(reference))
}

/// `reference/` as `extra/reference/` of the FMU (FMI 2.0's folder for files the FMU itself
/// does not read).
fn reference_entries(root: &Path) -> Result<Vec<Entry>, String> {
    files_under(&root.join(REFERENCE_DIR))?
        .into_iter()
        .map(|(rel, full)| {
            Ok(Entry {
                name: format!("extra/{REFERENCE_DIR}/{rel}"),
                bytes: fs::read(&full).map_err(|e| e.to_string())?,
                executable: false,
            })
        })
        .collect()
}

/// The folder of the reference results, in the repository and below the FMU's `extra/`.
const REFERENCE_DIR: &str = "reference";

struct Entry {
    name: String,
    bytes: Vec<u8>,
    executable: bool,
}

fn write_zip(out: &Path, entries: &[Entry]) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    use zip::{CompressionMethod, DateTime, ZipWriter};
    if let Some(parent) = out.parent() {
        fs::create_dir_all(parent).map_err(|e| e.to_string())?;
    }
    let file =
        fs::File::create(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = ZipWriter::new(file);
    for e in entries {
        assert!(
            !e.name.contains('\\'),
            "zip entry names use forward slashes"
        );
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(if e.executable { 0o755 } else { 0o644 });
        zip.start_file(e.name.as_str(), options)
            .map_err(|err| format!("zip: {err}"))?;
        zip.write_all(&e.bytes)
            .map_err(|err| format!("zip: {err}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(())
}

fn build(args: &Args) -> Result<(), String> {
    let root = repo_root();
    let formation = fs::canonicalize(&args.formation)
        .map_err(|e| format!("formation {}: {e}", args.formation.display()))?;
    if args.cargo_build {
        cargo_build_library(&root)?;
    }
    let target = target_dir(&root);
    let library = target.join("release").join("libheavy_haul_train.so");
    let library_bytes =
        fs::read(&library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    let has_air = package(
        &root,
        &formation,
        &args.out,
        ModelKind::Train,
        &library_bytes,
    )?;
    if has_air {
        let brake_out = args
            .brake_out
            .clone()
            .unwrap_or_else(|| brake_path_beside(&args.out));
        package(
            &root,
            &formation,
            &brake_out,
            ModelKind::BrakeSystem,
            &library_bytes,
        )?;
    } else if let Some(p) = &args.brake_out {
        return Err(format!(
            "--brake-out {}: formation {} has no air brake (resources brake/air_brake.toml)",
            p.display(),
            formation.display()
        ));
    }
    Ok(())
}

/// Where the brake-system FMU goes when `--brake-out` is not given: beside the train FMU.
fn brake_path_beside(train: &Path) -> PathBuf {
    let name = ModelKind::BrakeSystem.fmu_name();
    let file = match train.file_stem().and_then(|s| s.to_str()) {
        Some(s) if s == ModelKind::Train.fmu_name() => format!("{name}.fmu"),
        Some(s) => format!("{s}_brake.fmu"),
        None => format!("{name}.fmu"),
    };
    train.with_file_name(file)
}

/// Writes the FMU of `kind` for `formation` to `out` (both kinds carry the same library, which
/// reads its kind from the resources); returns whether the formation has an air brake.
fn package(
    root: &Path,
    formation: &Path,
    out: &Path,
    kind: ModelKind,
    library_bytes: &[u8],
) -> Result<bool, String> {
    let target = target_dir(root);
    let staging = target.join("fmu").join("staging-resources");
    stage_resources(root, formation, &staging)?;
    if kind != ModelKind::Train {
        fs::write(
            staging.join(FMU_KIND_FILE),
            format!(
                "# Which model this FMU's library runs (written by fmu-build).\nmodel = \"{}\"\n",
                kind.fmu_name()
            ),
        )
        .map_err(|e| e.to_string())?;
    }
    // Load from the staged resources, exactly as fmi2Instantiate will.
    let config = TrainConfig::load_without_focus(&staging, &staging.join(FMU_FORMATION_FILE))
        .map_err(|e| e.message)?;
    if kind == ModelKind::BrakeSystem && config.air_brake.is_none() {
        fs::remove_dir_all(&staging).map_err(|e| e.to_string())?;
        return Ok(false);
    }
    let staged_kind = ModelKind::of_resources(&staging)?;
    assert_eq!(
        staged_kind, kind,
        "the staged resources say which FMU this is"
    );
    let (config, _, table) = load(&staging, &staging.join(FMU_FORMATION_FILE), kind)?;
    let xml = model_description::model_description(&table, &config);
    let guid = model_description::guid(&table, &config);
    let estimates = doc::estimates(&staging)?;
    let (html, reference) = match kind {
        ModelKind::Train => {
            let reference = reference_for(root, &config.formation.name)?;
            let html = doc::index_html(&table, &config, &guid, reference.as_ref(), &estimates);
            (html, reference)
        }
        ModelKind::BrakeSystem => (
            doc::brake_index_html(&table, &config, &guid, &estimates),
            None,
        ),
    };

    let mut entries = vec![
        Entry {
            name: "modelDescription.xml".into(),
            bytes: xml.into_bytes(),
            executable: false,
        },
        Entry {
            name: format!("binaries/linux64/{}.so", kind.fmu_name()),
            bytes: library_bytes.to_vec(),
            executable: true,
        },
    ];
    for (rel, full) in files_under(&staging)? {
        entries.push(Entry {
            name: format!("resources/{rel}"),
            bytes: fs::read(&full).map_err(|e| e.to_string())?,
            executable: false,
        });
    }
    if reference.is_some() {
        entries.extend(reference_entries(root)?);
    }
    entries.push(Entry {
        name: "documentation/index.html".into(),
        bytes: html.into_bytes(),
        executable: false,
    });
    write_zip(out, &entries)?;
    fs::remove_dir_all(&staging).map_err(|e| e.to_string())?;
    println!(
        "wrote {}: {} of formation '{}' ({} vehicles), {} variables, guid {}",
        out.display(),
        kind.fmu_name(),
        config.formation.name,
        config.vehicle_count(),
        table.variables.len(),
        guid
    );
    Ok(config.air_brake.is_some())
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("fmu-build: {e}");
            }
            eprintln!("{USAGE}");
            return if e.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(2)
            };
        }
    };
    let result = match args.golden {
        Some(mode) => golden(mode),
        None => build(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
