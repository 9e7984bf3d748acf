//! `halfcar`: the command line of the HalfCar ride model.
//!
//! Without a subcommand it prints the analysis summary of the parameter set; the
//! subcommands write one JSON or CSV document each for scripts. All computing is done by
//! `halfcar-core`; this crate only reads files, parses arguments and formats results.

mod cli;
mod headless;
mod load;

use std::io::Write as _;
use std::process::ExitCode;

use clap::Parser as _;

use cli::{Cli, Command, Format};
use headless::{Context, FrfOptions, SimulateOptions};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(output) => {
            let mut stdout = std::io::stdout().lock();
            // A closed pipe (`halfcar simulate | head`) is the reader's choice, not an error.
            match stdout
                .write_all(output.as_bytes())
                .and_then(|()| stdout.flush())
            {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    eprintln!("halfcar: error: cannot write the output: {e}");
                    ExitCode::FAILURE
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(message) => {
            eprintln!("halfcar: error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: &Cli) -> Result<String, String> {
    let params = load::parameters(&cli.parameters)?;
    let profile = load::profile(&params)?;
    let ctx = Context { params, profile };
    match &cli.command {
        None => headless::summary(&ctx),
        Some(Command::Modes { format }) => headless::modes_command(&ctx, format.or(Format::Json)),
        Some(Command::Static { format }) => {
            Ok(headless::static_command(&ctx, format.or(Format::Json)))
        }
        Some(Command::Frf {
            format,
            fmin,
            fmax,
            points,
            input,
        }) => headless::frf_command(
            &ctx,
            &FrfOptions {
                fmin: *fmin,
                fmax: *fmax,
                points: *points,
                input: *input,
            },
            format.or(Format::Json),
        ),
        Some(Command::Road { format }) => headless::road_command(&ctx, format.or(Format::Csv)),
        Some(Command::Simulate {
            format,
            dt,
            duration,
            start,
            timing,
        }) => headless::simulate_command(
            &ctx,
            &SimulateOptions {
                dt: *dt,
                duration: *duration,
                start: *start,
                timing: *timing,
            },
            format.or(Format::Csv),
        ),
        Some(Command::Metrics {
            format,
            dt,
            duration,
        }) => headless::metrics_command(&ctx, *dt, *duration, format.or(Format::Json)),
        Some(Command::Psd {
            fmin,
            fmax,
            points,
            csv,
        }) => headless::psd_command(
            &ctx,
            &headless::PsdOptions {
                fmin: *fmin,
                fmax: *fmax,
                points: *points,
            },
            if *csv { Format::Csv } else { Format::Json },
        ),
        Some(Command::Statespace) => Ok(headless::statespace_command(&ctx)),
        Some(Command::Params { json }) => Ok(headless::params_command(&ctx, *json)),
    }
}
