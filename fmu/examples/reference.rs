//! Reference numbers from the core for the FMU's tests (tests/): what `halfcar simulate`
//! computes, without going through the FMU.
//!
//! ```text
//! reference simulate --dt 0.001 --duration 5 [--set KEY=VALUE]...
//!     CSV: time and every signal at t_k = k·dt (halfcar_core::simulation::simulate, from rest)
//! reference response --frequency 2.5 [--set KEY=VALUE]...
//!     CSV: signal,magnitude,phase_rad of the road-to-signal response with the wheelbase delay
//! ```
//! Numbers are written with `{:?}`, which reads back to the same f64.

use std::fmt::Write as _;
use std::process::ExitCode;

use halfcar_core::frequency::{Excitation, response_at};
use halfcar_core::params::Parameters;
use halfcar_core::road::Road;
use halfcar_core::simulation::{InitialState, simulate};
use halfcar_core::{HalfCarModel, Signal};

fn run(args: &[String]) -> Result<String, String> {
    let mut params = Parameters::default();
    let (mut dt, mut duration, mut frequency) = (1e-3, 1.0, 1.0);
    let mut i = 1;
    while i < args.len() {
        let value = args
            .get(i + 1)
            .ok_or(format!("{} needs a value", args[i]))?;
        let number = || value.parse::<f64>().map_err(|e| format!("{value}: {e}"));
        match args[i].as_str() {
            "--dt" => dt = number()?,
            "--duration" => duration = number()?,
            "--frequency" => frequency = number()?,
            "--set" => params.apply_assignment(value).map_err(|e| e.to_string())?,
            other => return Err(format!("unknown option {other}")),
        }
        i += 2;
    }
    let model = HalfCarModel::new(&params.vehicle);
    let mut out = String::new();
    match args.first().map(String::as_str) {
        Some("simulate") => {
            let road = Road::from_parameters(&params.road, None).map_err(|e| e.to_string())?;
            let response = simulate(
                &model,
                &road,
                params.road.speed,
                params.vehicle.wheelbase(),
                dt,
                duration,
                InitialState::Rest,
            )
            .map_err(|e| e.to_string())?;
            out.push_str("time");
            for s in Signal::ALL {
                out.push(',');
                out.push_str(s.key());
            }
            out.push('\n');
            for (t, row) in response.time.iter().zip(&response.values) {
                let _ = write!(out, "{t:?}");
                for v in row {
                    let _ = write!(out, ",{v:?}");
                }
                out.push('\n');
            }
        }
        Some("response") => {
            let delay = params.vehicle.wheelbase() / params.road.speed;
            let h = response_at(&model, Excitation::Road { delay }, frequency);
            out.push_str("signal,magnitude,phase_rad\n");
            for s in Signal::ALL {
                let c = h[s.index()];
                let _ = writeln!(out, "{},{:?},{:?}", s.key(), c.norm(), c.arg());
            }
        }
        _ => return Err("usage: reference simulate|response [options]".into()),
    }
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("reference: {e}");
            ExitCode::FAILURE
        }
    }
}
