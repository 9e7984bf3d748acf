//! `cargo xtask cross-check`: the FMI Cross-Check vendor layout for the exported FMUs,
//!
//! `fmus/2.0/{cs,me}/{linux64,win64}/HalfCar/<version>/<Model>/` under
//! `<target dir>/cross-check/`, each folder with `<Model>.fmu` (the archive of
//! `cargo xtask fmu`, both platforms in it), `<Model>_ref.csv` (the reference, computed by
//! the core through the `halfcar` command line, never by the FMU), `<Model>_ref.opt` (the
//! settings that reproduce it), `<Model>_cmp.csv` (the variables to compare) and
//! `ReadMe.txt`, within the rules' limits (a CSV at most 1 MB, an FMU at most 10 MB).
//! `tests/test_cross_check.py` validates the layout with fmpy and simulates every FMU with
//! its options against its reference.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::platforms::PLATFORMS;

/// The rules' limits (FMI Cross-Check rules 4.1, appendix B and the validation script).
const MAX_CSV_BYTES: usize = 1_000_000;
const MAX_FMU_BYTES: usize = 10_000_000;

/// The variables a reference holds: the rules recommend at most ten.
const COMPARED: [&str; 10] = [
    "body.bounce",
    "body.pitch",
    "front.wheelDisplacement",
    "rear.wheelDisplacement",
    "body.bounceAcceleration",
    "body.pitchAcceleration",
    "front.suspensionTravel",
    "rear.suspensionTravel",
    "front.tireForce",
    "rear.tireForce",
];

/// One model of the bundle.
struct Model {
    /// The folder and file name (`<Model>`).
    name: &'static str,
    /// The archive in `target/fmu/`.
    fmu: &'static str,
    /// What ReadMe.txt says the model is.
    about: &'static str,
}

const MODELS: [Model; 1] = [Model {
    name: "HalfCar",
    fmu: "HalfCar.fmu",
    about: "The planar half car (body bounce and pitch, front and rear wheel hop) with every \
            parameter at its default: the default vehicle at 20 m/s on its default random road \
            (Gillespie roughness, a 100 m profile from a fixed seed).",
}];

/// The simulation settings of every reference.
const STOP_TIME: f64 = 5.0;
const STEP_SIZE: f64 = 1e-3;
/// The reference is written every 10 steps: 501 rows keep the CSV far below 1 MB.
const OUTPUT_INTERVAL: f64 = 1e-2;
const ROWS_PER_OUTPUT: usize = 10;

/// Writes the bundle into `out` with the FMUs of `fmu_folder` and the `halfcar` binary.
pub fn write(out: &Path, fmu_folder: &Path, halfcar: &Path) -> Result<(), String> {
    let version = env!("CARGO_PKG_VERSION");
    if out.exists() {
        fs::remove_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    }
    for model in &MODELS {
        let fmu_path = fmu_folder.join(model.fmu);
        let fmu = fs::read(&fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
        if fmu.len() > MAX_FMU_BYTES {
            return Err(format!(
                "{} is {} bytes, more than the cross-check's limit of {MAX_FMU_BYTES}",
                fmu_path.display(),
                fmu.len()
            ));
        }
        let reference = reference_csv(halfcar)?;
        if reference.len() > MAX_CSV_BYTES {
            return Err(format!(
                "the reference of {} is {} bytes, more than the cross-check's limit of \
                 {MAX_CSV_BYTES}",
                model.name,
                reference.len()
            ));
        }
        for interface in ["cs", "me"] {
            for platform in PLATFORMS {
                let folder: PathBuf = [
                    out,
                    Path::new("fmus/2.0"),
                    Path::new(interface),
                    Path::new(platform.fmi_folder),
                    Path::new("HalfCar"),
                    Path::new(version),
                    Path::new(model.name),
                ]
                .iter()
                .collect();
                fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
                let files = [
                    (format!("{}.fmu", model.name), fmu.clone()),
                    (
                        format!("{}_ref.csv", model.name),
                        reference.clone().into_bytes(),
                    ),
                    (format!("{}_ref.opt", model.name), options().into_bytes()),
                    (format!("{}_cmp.csv", model.name), compared().into_bytes()),
                    (
                        "ReadMe.txt".to_string(),
                        read_me(model, interface, platform.fmi_folder).into_bytes(),
                    ),
                ];
                for (name, bytes) in files {
                    let path = folder.join(name);
                    fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
                }
            }
        }
    }
    Ok(())
}

/// The reference: `halfcar simulate` of the defaults from rest (as the FMU starts), at
/// the step the options give, every tenth row, the compared variables only, names quoted.
fn reference_csv(halfcar: &Path) -> Result<String, String> {
    let output = Command::new(halfcar)
        .args(["simulate", "--csv", "--start", "rest", "--dt"])
        .arg(STEP_SIZE.to_string())
        .arg("--duration")
        .arg(STOP_TIME.to_string())
        .output()
        .map_err(|e| format!("{}: {e}", halfcar.display()))?;
    if !output.status.success() {
        return Err(format!(
            "halfcar simulate failed: {}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    let text = String::from_utf8(output.stdout).map_err(|e| format!("halfcar simulate: {e}"))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines
        .next()
        .ok_or("halfcar simulate printed nothing")?
        .split(',')
        .collect();
    let mut columns = vec![0];
    for name in COMPARED {
        columns.push(
            header
                .iter()
                .position(|h| *h == name)
                .ok_or_else(|| format!("halfcar simulate has no column {name}"))?,
        );
    }
    let mut csv = columns
        .iter()
        .map(|&c| format!("\"{}\"", header[c]))
        .collect::<Vec<_>>()
        .join(",");
    csv.push('\n');
    let mut rows = 0;
    for line in lines.step_by(ROWS_PER_OUTPUT) {
        let cells: Vec<&str> = line.split(',').collect();
        let row: Vec<&str> = columns.iter().map(|&c| cells[c]).collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
        rows += 1;
    }
    let expected = (STOP_TIME / OUTPUT_INTERVAL).round() as usize + 1;
    if rows != expected {
        return Err(format!(
            "the reference has {rows} rows, {expected} expected (0 to {STOP_TIME} s every \
             {OUTPUT_INTERVAL} s)"
        ));
    }
    Ok(csv)
}

/// `<Model>_ref.opt`: the settings of the reference (rules 9.1.4).
fn options() -> String {
    format!(
        "StartTime, 0.0\nStopTime, {STOP_TIME:?}\nStepSize, {STEP_SIZE:?}\nRelTol, 1e-06\n\
         OutputIntervalLength, {OUTPUT_INTERVAL:?}\n"
    )
}

/// `<Model>_cmp.csv`: the variables to compare, one per line.
fn compared() -> String {
    COMPARED.iter().fold(String::new(), |mut text, name| {
        text.push('"');
        text.push_str(name);
        text.push_str("\"\n");
        text
    })
}

fn read_me(model: &Model, interface: &str, platform: &str) -> String {
    let kind = if interface == "cs" {
        "co-simulation: the FMU steps itself exactly (a matrix exponential per road sample), \
         so a master with communication step StepSize reproduces the reference to rounding"
    } else {
        "model exchange: the reference is the exact solution; an integrator with relative \
         tolerance RelTol reproduces it within the cross-check's band"
    };
    format!(
        "{name}.fmu, FMI 2.0 {interface}, {platform}, exported by HalfCar {version}\n\
         \n\
         {about}\n\
         \n\
         Interface: {kind}.\n\
         The archive carries binaries/linux64 (glibc 2.17 or later) and binaries/win64\n\
         (Windows 10 or later); it needs no licence and no file outside it.\n\
         \n\
         Reference: {name}_ref.csv is computed by the HalfCar core, not by the FMU:\n\
         `halfcar simulate --csv --start rest --dt {STEP_SIZE} --duration {STOP_TIME}`,\n\
         every {ROWS_PER_OUTPUT}th row, the variables of {name}_cmp.csv. The settings are in\n\
         {name}_ref.opt; the model has no inputs that the reference drives.\n",
        name = model.name,
        about = model.about,
        version = env!("CARGO_PKG_VERSION"),
    )
}
