//! The `halfcar` binary as scripts use it: documented JSON and CSV shapes, and clear
//! errors with a nonzero exit for bad input.

use std::fmt::Write as _;

use assert_cmd::Command;
use serde_json::Value;

fn halfcar() -> Command {
    Command::cargo_bin("halfcar").unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = halfcar()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON: {e}"))
}

/// A JSON array of numbers.
fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn stdout(args: &[&str]) -> String {
    String::from_utf8(
        halfcar()
            .args(args)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone(),
    )
    .unwrap()
}

fn failure(args: &[&str]) -> String {
    let out = halfcar().args(args).assert().failure().get_output().clone();
    assert!(out.stdout.is_empty(), "{args:?} wrote to stdout on failure");
    String::from_utf8(out.stderr).unwrap()
}

const SIGNAL_KEYS: [&str; 16] = [
    "body.bounce",
    "body.pitch",
    "front.wheelDisplacement",
    "rear.wheelDisplacement",
    "body.bounceVelocity",
    "body.pitchRate",
    "front.wheelVelocity",
    "rear.wheelVelocity",
    "body.bounceAcceleration",
    "body.pitchAcceleration",
    "front.suspensionTravel",
    "rear.suspensionTravel",
    "front.tireForce",
    "rear.tireForce",
    "front.roadElevation",
    "rear.roadElevation",
];

#[test]
fn modes_are_four_sorted_and_labelled() {
    let v = json(&["modes", "--json"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 4);
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "{f:?}");
    let mut labels: Vec<&str> = modes.iter().map(|m| m["label"].as_str().unwrap()).collect();
    labels.sort_unstable();
    assert_eq!(
        labels,
        ["bounce", "front wheel hop", "pitch", "rear wheel hop"]
    );
    for m in modes {
        assert!(m["damping_ratio"].as_f64().unwrap() > 0.0);
        assert!(m["shape"]["body.pitch"]["magnitude"].is_number());
    }
}

#[test]
fn parameters_change_the_results() {
    let soft = json(&[
        "modes",
        "--set",
        "front.springStiffness=15000",
        "--set",
        "rear.springStiffness=15000",
    ]);
    let hard = json(&["modes"]);
    let f0 = |v: &Value| v["modes"][0]["frequency_hz"].as_f64().unwrap();
    assert!(f0(&soft) < f0(&hard) * 0.8);
}

#[test]
fn static_loads_follow_the_lever_rule() {
    let v = json(&["static", "--json", "--set", "body.mass=1200"]);
    let front = v["front_axle_load_n"].as_f64().unwrap();
    assert!((front - 1200.0 * 9.81 * 1.68 / 2.84).abs() < 1e-9);
    let deflection = v["front_spring_deflection_m"].as_f64().unwrap();
    assert!((deflection - front / 30_000.0).abs() < 1e-12);
    for key in [
        "rear_spring_deflection_m",
        "front_tire_deflection_m",
        "rear_tire_deflection_m",
        "rear_axle_load_n",
    ] {
        assert!(v[key].as_f64().unwrap() > 0.0, "{key}");
    }
}

#[test]
fn frf_has_every_signal_on_the_requested_grid() {
    let v = json(&[
        "frf", "--json", "--fmin", "0.5", "--fmax", "20", "--points", "37",
    ]);
    let f = v["frequency_hz"].as_array().unwrap();
    assert_eq!(f.len(), 37);
    assert!((f[0].as_f64().unwrap() - 0.5).abs() < 1e-12);
    assert!((f[36].as_f64().unwrap() - 20.0).abs() < 1e-9);
    for key in SIGNAL_KEYS {
        let r = &v["responses"][key];
        assert_eq!(r["magnitude"].as_array().unwrap().len(), 37, "{key}");
        assert_eq!(r["phase_deg"].as_array().unwrap().len(), 37, "{key}");
    }
    // The road under the front tyre is the input itself.
    let front = &v["responses"]["front.roadElevation"]["magnitude"];
    assert!(
        front
            .as_array()
            .unwrap()
            .iter()
            .all(|m| (m.as_f64().unwrap() - 1.0).abs() < 1e-12)
    );
    let csv = stdout(&["frf", "--csv", "--points", "5", "--input", "front"]);
    assert!(csv.starts_with("frequency_hz,body.bounce.magnitude,body.bounce.phase_deg,"));
    assert_eq!(csv.lines().count(), 6);
}

#[test]
fn road_csv_covers_one_length_and_json_reports_the_band() {
    let csv = stdout(&["road", "--csv"]);
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("x_m,elevation_m"));
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let (x, z) = l.split_once(',').unwrap();
            (x.parse().unwrap(), z.parse().unwrap())
        })
        .collect();
    assert_eq!(rows[0].0, 0.0);
    assert!((rows.last().unwrap().0 - 100.0).abs() < 1e-9);
    // 16 samples per shortest wave (2 m at the default 50 harmonics over 100 m).
    assert!(rows[1].0 - rows[0].0 <= 2.0 / 16.0 + 1e-12);

    let v = json(&["road", "--json"]);
    let (lo, hi) = (v["nu_min"].as_f64().unwrap(), v["nu_max"].as_f64().unwrap());
    assert!((lo - 0.005).abs() < 1e-12 && (hi - 0.505).abs() < 1e-12);
    let expected = v["expected_variance_m2"].as_f64().unwrap();
    let sample = v["sample_variance_m2"].as_f64().unwrap();
    assert!((expected - sample).abs() < 1e-9 * expected);
    assert!(v["iri_m_per_km"].as_f64().unwrap() > 0.0);

    let iso = json(&[
        "road",
        "--json",
        "--set",
        "road.source=iso8608",
        "--set",
        "road.isoClass=C",
        "--set",
        "road.harmonics=400",
    ]);
    assert_eq!(iso["nu_min"].as_f64(), Some(0.011));
    assert_eq!(iso["nu_max"].as_f64(), Some(2.83));
}

#[test]
fn simulate_csv_has_time_then_every_signal() {
    let csv = stdout(&["simulate", "--csv", "--dt", "0.01", "--duration", "2"]);
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    let mut expected = vec!["time"];
    expected.extend(SIGNAL_KEYS);
    assert_eq!(header.split(',').collect::<Vec<_>>(), expected);
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 201);
    assert!((rows[200][0] - 2.0).abs() < 1e-12);
    assert!(
        rows.iter()
            .all(|r| r.len() == 17 && r.iter().all(|v| v.is_finite()))
    );
    // Default duration: the road length over the speed (100 m at 20 m/s).
    let csv = stdout(&["simulate", "--dt", "0.05"]);
    assert_eq!(csv.lines().count(), 1 + 101);
}

#[test]
fn metrics_report_both_domains() {
    let v = json(&["metrics", "--json"]);
    for domain in ["frequency_domain", "time_domain"] {
        let m = &v[domain];
        for key in [
            "body_acceleration_rms_m_s2",
            "weighted_acceleration_rms_m_s2",
            "front_suspension_travel_rms_m",
            "rear_suspension_travel_rms_m",
            "front_relative_tire_load",
            "rear_relative_tire_load",
            "front_lift_off",
            "rear_lift_off",
        ] {
            assert!(m[key].as_f64().unwrap() >= 0.0, "{domain}.{key}");
        }
        assert!(m["comfort"].is_string());
    }
    // A bump has no spectrum: only the time domain.
    let bump = json(&["metrics", "--set", "road.source=bump"]);
    assert!(bump["frequency_domain"].is_null());
    assert!(
        bump["time_domain"]["body_acceleration_rms_m_s2"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

#[test]
fn params_round_trip_through_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("car.toml");
    let text = stdout(&[
        "params",
        "--set",
        "front.damping=777",
        "--set",
        "road.seed=42",
    ]);
    std::fs::write(&path, &text).unwrap();
    let again = stdout(&["params", "--params", path.to_str().unwrap()]);
    assert_eq!(text, again);
    assert!(text.contains("[front]") && text.contains("damping = 777.0"));
}

#[test]
fn profile_files_drive_the_road() {
    let dir = tempfile::tempdir().unwrap();
    let profile = dir.path().join("track.csv");
    let mut csv = String::from("x_m,elevation_m\n");
    for k in 0..=400 {
        let x = f64::from(k) * 0.25;
        let _ = writeln!(csv, "{x},{}", 0.003 * (x / 3.0).sin());
    }
    std::fs::write(&profile, csv).unwrap();
    std::fs::write(
        dir.path().join("p.toml"),
        "[road]\nsource = \"profile\"\nprofileFile = \"track.csv\"\n",
    )
    .unwrap();
    let params = dir.path().join("p.toml");
    let v = json(&["road", "--json", "--params", params.to_str().unwrap()]);
    assert_eq!(v["length_m"].as_f64(), Some(100.0));
    assert!(v["nu_min"].is_null());
    let broken = dir.path().join("broken.csv");
    std::fs::write(&broken, "0,0\n1,zz\n").unwrap();
    let set = format!("road.profileFile={}", broken.display());
    let err = failure(&["road", "--set", "road.source=profile", "--set", &set]);
    assert!(err.contains("line 2"), "{err}");
}

#[test]
fn bad_values_name_the_key_the_value_and_the_rule() {
    let err = failure(&["modes", "--set", "body.mass=-1"]);
    assert!(
        err.contains("body.mass") && err.contains("-1") && err.contains("greater than 0"),
        "{err}"
    );
    let err = failure(&["modes", "--set", "road.harmonics=0"]);
    assert!(
        err.contains("road.harmonics") && err.contains("1 to 100000"),
        "{err}"
    );
    let err = failure(&["modes", "--set", "front.damping=abc"]);
    assert!(
        err.contains("front.damping") && err.contains("abc"),
        "{err}"
    );
    let err = failure(&["modes", "--set", "body.weight=3"]);
    assert!(err.contains("unknown parameter `body.weight`"), "{err}");
    let err = failure(&["modes", "--set", "body.mass"]);
    assert!(err.contains("KEY=VALUE"), "{err}");
    let err = failure(&["simulate", "--dt", "0"]);
    assert!(err.contains("step"), "{err}");
    let err = failure(&["frf", "--fmin", "5", "--fmax", "1"]);
    assert!(
        err.contains("highest frequency 1 Hz") && err.contains("greater than the lowest, 5 Hz"),
        "{err}"
    );
}

#[test]
fn malformed_and_missing_files_are_reported_with_their_place() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, "[body]\nmass = 1500\n\n[rear]\ndamping = = 3\n").unwrap();
    let err = failure(&["modes", "--params", path.to_str().unwrap()]);
    assert!(err.contains("bad.toml") && err.contains("line 5"), "{err}");
    std::fs::write(&path, "[rear]\ndampin = 3\n").unwrap();
    let err = failure(&["modes", "--params", path.to_str().unwrap()]);
    assert!(
        err.contains("line 2") && err.contains("rear.dampin"),
        "{err}"
    );
    let err = failure(&["modes", "--params", "/nonexistent/car.toml"]);
    assert!(err.contains("cannot read parameter file"), "{err}");
}

#[test]
fn no_subcommand_prints_the_summary() {
    let text = stdout(&[]);
    for needle in [
        "bounce",
        "pitch",
        "wheel hop",
        "axle load",
        "Wk-weighted",
        "comfort",
    ] {
        assert!(text.contains(needle), "missing {needle}:\n{text}");
    }
}

#[test]
fn response_psd_integrates_to_the_reported_rms() {
    let v = json(&["psd", "--points", "4000"]);
    let f = numbers(&v["frequency_hz"]);
    let band = v["road_band_hz"].as_array().unwrap();
    assert!((f[0] - band[0].as_f64().unwrap()).abs() < 1e-12);
    // Trapezoid over the 4000-point log grid: an independent, coarser quadrature.
    let r = &v["responses"]["body.bounceAcceleration"];
    let s = numbers(&r["psd"]);
    let variance: f64 = f
        .windows(2)
        .zip(s.windows(2))
        .map(|(fw, sw)| (fw[1] - fw[0]) * (sw[0] + sw[1]) / 2.0)
        .sum();
    let rms = r["rms_over_road_band"].as_f64().unwrap();
    assert!(
        (variance.sqrt() - rms).abs() < 1e-3 * rms,
        "{} vs {rms}",
        variance.sqrt()
    );
    let err = failure(&["psd", "--set", "road.source=bump"]);
    assert!(err.contains("needs a random road"), "{err}");
}

#[test]
fn aliasing_and_external_roads_are_warned_about() {
    let out = halfcar()
        .args([
            "simulate",
            "--duration",
            "0.01",
            "--set",
            "road.harmonics=3000",
        ])
        .assert()
        .success()
        .get_output()
        .clone();
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("warning") && err.contains("alias"), "{err}");
    let out = halfcar()
        .args([
            "simulate",
            "--duration",
            "0.01",
            "--set",
            "road.source=external",
        ])
        .assert()
        .success()
        .get_output()
        .clone();
    assert!(String::from_utf8(out.stderr).unwrap().contains("flat road"));
}

#[test]
fn summary_subcommand_equals_the_piped_default_and_ui_flags_parse() {
    let piped = stdout(&[]);
    assert_eq!(stdout(&["summary"]), piped);
    // The UI flags are accepted; with stdout piped the summary is still printed.
    assert_eq!(stdout(&["--no-color", "--ascii", "--mouse"]), piped);
    let with_mass = stdout(&["summary", "--set", "body.mass=1600"]);
    assert!(with_mass.contains("m_v = 1600 kg"), "{with_mass}");
}
