//! Project automation, reached as `cargo xtask <task>` through the alias in
//! `.cargo/config.toml`.
//!
//! - `cargo xtask test`: every check CI runs, in order, stopping at the first failure:
//!   formatting, clippy, the Rust tests, then the FMU packaged and tested with fmpy
//!   (pytest in a virtual environment at `tests/.venv` that this task creates).
//! - `cargo xtask fmu`: builds the release libraries and writes `HalfCar.fmu`,
//!   `SuspensionController.fmu` and `ActiveHalfCar.ssp` (the two in a closed loop) into
//!   `<target dir>/fmu/` (`target/fmu/` by default).
//! - `cargo xtask fmu-test`: the FMU and its pytest suite only (the last step of `test`).
//!
//! It only orchestrates other tools (cargo, python); it holds no product logic.

use std::env;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod fuzz;
mod ssp;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

const USAGE: &str = "usage: cargo xtask <task>\n\ntasks:\n  test      formatting, lints and \
                     every test (Rust and the FMU's pytest suite)\n  fmu       build \
                     target/fmu/HalfCar.fmu, SuspensionController.fmu and ActiveHalfCar.ssp\n  fmu-test  build the FMU and run only its pytest suite\n  fuzz      the fuzz \
                     targets of fuzz/ for longer: [--target T] [--seconds S | --cases N] [--seed N]";

fn main() -> ExitCode {
    let task = env::args().nth(1);
    let result = match task.as_deref() {
        Some("test") => test(),
        Some("fmu") => fmu().map(|_| ()),
        Some("fmu-test") => fmu_test(),
        Some("fuzz") => fuzz::fuzz(&env::args().skip(2).collect::<Vec<_>>()),
        Some(other) => Err(format!("unknown task `{other}`\n\n{USAGE}")),
        None => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (the parent of this crate's folder).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives one folder below the root")
        .to_path_buf()
}

fn cargo() -> Command {
    let mut command = Command::new(env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    command.current_dir(root());
    command
}

/// Runs `command`, echoing it first; fails with its description when it fails.
fn run(description: &str, command: &mut Command) -> Result<(), String> {
    eprintln!("xtask: {description}");
    let status = command
        .status()
        .map_err(|e| format!("{description}: could not start: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{description} failed ({status})"))
    }
}

/// Cargo's target directory: `CARGO_TARGET_DIR` if set, else what `cargo metadata` says.
fn target_dir() -> Result<PathBuf, String> {
    if let Some(dir) = env::var_os("CARGO_TARGET_DIR") {
        let dir = PathBuf::from(dir);
        return Ok(if dir.is_absolute() {
            dir
        } else {
            root().join(dir)
        });
    }
    let output = cargo()
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .map_err(|e| format!("cargo metadata: {e}"))?;
    let text = String::from_utf8_lossy(&output.stdout);
    let key = "\"target_directory\":\"";
    let start = text
        .find(key)
        .ok_or("cargo metadata printed no target_directory")?
        + key.len();
    let end = text[start..]
        .find('"')
        .ok_or("cargo metadata: unterminated target_directory")?
        + start;
    Ok(PathBuf::from(text[start..end].replace("\\\\", "\\")))
}

/// One FMU: its model identifier, the crate's library file and the committed files.
struct Fmu {
    identifier: &'static str,
    package: &'static str,
    library: &'static str,
    model_description: &'static str,
    documentation: &'static str,
}

const HALFCAR: Fmu = Fmu {
    identifier: "HalfCar",
    package: "halfcar-fmu",
    library: "libhalfcar_fmu.so",
    model_description: "modelDescription/HalfCar.xml",
    documentation: "fmu/halfcar/documentation/index.html",
};

const CONTROLLER: Fmu = Fmu {
    identifier: "SuspensionController",
    package: "suspension-controller-fmu",
    library: "libsuspension_controller_fmu.so",
    model_description: "modelDescription/SuspensionController.xml",
    documentation: "fmu/controller/documentation/index.html",
};

/// Zips `fmu` from the release library in `target` into `folder/<identifier>.fmu`.
fn package(fmu: &Fmu, target: &Path, folder: &Path) -> Result<PathBuf, String> {
    let read = |path: &Path| fs::read(path).map_err(|e| format!("{}: {e}", path.display()));
    let binary = format!("binaries/linux64/{}.so", fmu.identifier);
    let entries = [
        (
            "modelDescription.xml",
            read(&root().join(fmu.model_description))?,
            0o644,
        ),
        (
            binary.as_str(),
            read(&target.join("release").join(fmu.library))?,
            0o755,
        ),
        (
            "documentation/index.html",
            read(&root().join(fmu.documentation))?,
            0o644,
        ),
    ];
    let path = folder.join(format!("{}.fmu", fmu.identifier));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, bytes, mode) in entries {
        // A fixed date (the zip default, 1980-01-01) keeps the archive reproducible.
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .unix_permissions(mode);
        zip.start_file(name, options)
            .and_then(|()| zip.write_all(&bytes).map_err(Into::into))
            .map_err(|e| format!("{}: {name}: {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Builds the release library of `fmu` and zips it into `folder`; returns the FMU's path.
fn build_and_package(fmu: &Fmu, folder: &Path) -> Result<PathBuf, String> {
    run(
        &format!("cargo build --release -p {} --lib", fmu.package),
        cargo().args(["build", "--release", "-p", fmu.package, "--lib"]),
    )?;
    fs::create_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let path = package(fmu, &target_dir()?, folder)?;
    eprintln!("xtask: wrote {}", path.display());
    Ok(path)
}

/// Builds the release libraries and writes SuspensionController.fmu, HalfCar.fmu and
/// ActiveHalfCar.ssp; returns the path of HalfCar.fmu. The controller comes first: it does
/// not need the car, so it is there even when the car does not build.
fn fmu() -> Result<PathBuf, String> {
    let folder = target_dir()?.join("fmu");
    let controller = build_and_package(&CONTROLLER, &folder)?;
    let path = build_and_package(&HALFCAR, &folder)?;
    // ActiveHalfCar.ssp (the car in a closed loop with the controller) once the controller
    // FMU exists beside HalfCar.fmu. Keep this after the controller FMU is written.
    if controller.exists() {
        let ssp = folder.join("ActiveHalfCar.ssp");
        write_ssp(&ssp, &path, &controller)?;
        eprintln!("xtask: wrote {}", ssp.display());
    }
    Ok(path)
}

/// Writes the SSP archive `out` that wires the two FMUs into a closed loop (see `ssp.rs`).
pub fn write_ssp(out: &Path, halfcar_fmu: &Path, controller_fmu: &Path) -> Result<(), String> {
    let read = |path: &Path| fs::read(path).map_err(|e| format!("{}: {e}", path.display()));
    let bytes = ssp::archive(&read(halfcar_fmu)?, &read(controller_fmu)?)?;
    fs::write(out, bytes).map_err(|e| format!("{}: {e}", out.display()))
}

/// The venv's python, after creating the venv and installing `tests/requirements.txt`
/// unless an up-to-date one exists.
fn venv() -> Result<PathBuf, String> {
    let root = root();
    let venv = root.join("tests/.venv");
    let python = venv.join("bin/python");
    let requirements = root.join("tests/requirements.txt");
    let wanted = fs::read_to_string(&requirements)
        .map_err(|e| format!("{}: {e}", requirements.display()))?;
    let stamp = venv.join("requirements.installed");
    if python.exists() && fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(python);
    }
    let system_python = env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    run(
        "python3 -m venv tests/.venv",
        Command::new(&system_python)
            .args(["-m", "venv", "--clear"])
            .arg(&venv),
    )
    .map_err(|e| {
        format!(
            "{e}\n(the FMU tests need Python 3 with its venv module: on Debian or Ubuntu \
             `apt-get install python3-venv`; set PYTHON to use another interpreter)"
        )
    })?;
    run(
        "pip install -r tests/requirements.txt",
        Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--disable-pip-version-check",
                "-q",
                "-r",
            ])
            .arg(&requirements),
    )?;
    fs::write(&stamp, wanted).map_err(|e| format!("{}: {e}", stamp.display()))?;
    Ok(python)
}

fn test() -> Result<(), String> {
    run(
        "cargo fmt --check",
        cargo().args(["fmt", "--all", "--", "--check"]),
    )?;
    run(
        "cargo clippy --all-targets -- -D warnings",
        cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]),
    )?;
    // Release: the numeric tests step hundreds of thousands of exact updates, and the
    // release build is shared with the FMU packaging.
    run(
        "cargo test --workspace --release",
        cargo().args(["test", "--workspace", "--release"]),
    )?;
    fmu_test()
}

/// Packages the FMUs, builds the `halfcar` command line (the core's reference numbers) and
/// runs pytest on `tests/`.
fn fmu_test() -> Result<(), String> {
    let fmu = fmu()?;
    run(
        "cargo build --release -p halfcar",
        cargo().args(["build", "--release", "-p", "halfcar"]),
    )?;
    let halfcar = target_dir()?.join("release/halfcar");
    let python = venv()?;
    run(
        "pytest tests",
        Command::new(python)
            .args(["-m", "pytest", "-q", "tests"])
            .current_dir(root())
            .env("HALFCAR_FMU", &fmu)
            .env("HALFCAR_SSP", fmu.with_file_name("ActiveHalfCar.ssp"))
            .env(
                "HALFCAR_CONTROLLER_FMU",
                fmu.with_file_name("SuspensionController.fmu"),
            )
            .env("HALFCAR_BIN", &halfcar),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The SSP's view of the controller (its enumeration, its connectors) is the committed
    /// modelDescription of SuspensionController.fmu.
    #[test]
    fn the_ssp_matches_the_controllers_model_description() {
        let path = root().join(CONTROLLER.model_description);
        let xml = fs::read_to_string(&path).expect("modelDescription/SuspensionController.xml");
        for e in ssp::ENUMERATIONS {
            assert!(xml.contains(&format!("<SimpleType name=\"{}\"", e.name)));
            let items: Vec<(String, i32)> = xml
                .split("<Item name=\"")
                .skip(1)
                .map(|rest| {
                    let name = rest.split('"').next().unwrap().to_string();
                    let value = rest.split("value=\"").nth(1).unwrap().split('"').next();
                    (name, value.unwrap().parse().unwrap())
                })
                .collect();
            let expected: Vec<(String, i32)> = e
                .items
                .iter()
                .map(|(n, v)| ((*n).to_string(), *v))
                .collect();
            assert_eq!(items, expected, "{}", e.name);
        }
        let controller = ssp::COMPONENTS
            .iter()
            .find(|c| c.source == ssp::CONTROLLER_FMU)
            .expect("the SSP has the controller");
        for connector in controller.connectors {
            let line = xml
                .lines()
                .find(|l| l.contains(&format!("<ScalarVariable name=\"{}\"", connector.name)))
                .unwrap_or_else(|| panic!("no variable {}", connector.name));
            let causality = match connector.kind {
                ssp::Kind::Input => "input",
                ssp::Kind::Output => "output",
                ssp::Kind::Parameter => "parameter",
            };
            assert!(
                line.contains(&format!("causality=\"{causality}\"")),
                "{}: {line}",
                connector.name
            );
        }
    }
}
