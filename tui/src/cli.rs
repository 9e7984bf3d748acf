//! The command line: subcommands, options and their help texts.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Half-car vehicle ride analysis: modes, statics, frequency and time response over a
/// random road, and ride metrics.
#[derive(Debug, Parser)]
#[command(name = "halfcar", version, about, long_about = None)]
pub struct Cli {
    /// The parameter set (used when no subcommand is given).
    #[command(flatten)]
    pub parameters: ParameterArgs,
    /// How the terminal UI draws (used when no subcommand is given).
    #[command(flatten)]
    pub display: DisplayArgs,
    /// What to compute; without one, opens the terminal UI (or, when the output is not a
    /// terminal, prints the analysis summary of the parameter set).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// Options of the terminal UI.
#[derive(Debug, Args, Clone, Copy, Default)]
pub struct DisplayArgs {
    /// Draw without colours (as the NO_COLOR environment variable does).
    #[arg(long)]
    pub no_color: bool,
    /// Draw charts with plain ASCII characters instead of Braille dots.
    #[arg(long)]
    pub ascii: bool,
    /// Let the UI take the mouse (click tabs, scroll lists); off by default so that the
    /// terminal's own text selection keeps working.
    #[arg(long)]
    pub mouse: bool,
}

/// Where the parameters come from: the defaults, a TOML file, then `--set` assignments.
#[derive(Debug, Args, Clone, Default)]
pub struct ParameterArgs {
    /// TOML parameter file ([body] mass = 1500, …); missing keys keep their defaults.
    #[arg(long, value_name = "FILE", global = true)]
    pub params: Option<PathBuf>,
    /// Set one parameter, e.g. --set front.damping=1200 (repeatable; applied after --params).
    #[arg(long = "set", value_name = "KEY=VALUE", global = true)]
    pub assignments: Vec<String>,
}

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// JSON document.
    Json,
    /// Comma-separated values with a header line.
    Csv,
}

/// Flags that choose the output format.
#[derive(Debug, Args, Clone, Copy, Default)]
#[group(multiple = false)]
pub struct FormatArgs {
    /// Write JSON.
    #[arg(long)]
    pub json: bool,
    /// Write CSV.
    #[arg(long)]
    pub csv: bool,
}

impl FormatArgs {
    /// The chosen format, or `default` when neither flag was given.
    pub fn or(self, default: Format) -> Format {
        if self.json {
            Format::Json
        } else if self.csv {
            Format::Csv
        } else {
            default
        }
    }
}

/// Which road input drives a frequency response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputChoice {
    /// One road under both tyres, the rear one wheelbase later.
    Road,
    /// Front tyre only.
    Front,
    /// Rear tyre only.
    Rear,
}

/// Where a simulation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StartChoice {
    /// At rest at static equilibrium.
    Rest,
    /// On the periodic steady state of a random road.
    SteadyState,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// The analysis summary as plain text: modes, statics and ride metrics.
    Summary,
    /// Natural frequencies, damping ratios and mode shapes, sorted by frequency.
    Modes {
        #[command(flatten)]
        format: FormatArgs,
    },
    /// Static equilibrium: axle loads, spring and tyre deflections.
    Static {
        #[command(flatten)]
        format: FormatArgs,
    },
    /// Frequency response of every signal per metre of road elevation.
    Frf {
        #[command(flatten)]
        format: FormatArgs,
        /// Lowest frequency, Hz.
        #[arg(long, default_value_t = 0.1)]
        fmin: f64,
        /// Highest frequency, Hz.
        #[arg(long, default_value_t = 25.0)]
        fmax: f64,
        /// Number of log-spaced frequencies.
        #[arg(long, default_value_t = 400)]
        points: usize,
        /// Road input: one road with the wheelbase delay, or one tyre alone.
        #[arg(long, value_enum, default_value_t = InputChoice::Road)]
        input: InputChoice,
    },
    /// The road profile over one road length (CSV), or its statistics (JSON).
    Road {
        #[command(flatten)]
        format: FormatArgs,
    },
    /// Time response of every signal over the road.
    Simulate {
        #[command(flatten)]
        format: FormatArgs,
        /// Time step, s (the road is sampled at this step and joined linearly).
        #[arg(long, default_value_t = 0.001)]
        dt: f64,
        /// Simulated time, s [default: road length / speed].
        #[arg(long)]
        duration: Option<f64>,
        /// Initial state.
        #[arg(long, value_enum, default_value_t = StartChoice::Rest)]
        start: StartChoice,
        /// Also report on stderr how long the core took (simulation only, no formatting).
        #[arg(long)]
        timing: bool,
    },
    /// Response PSD S_y = |H|²·S_z of every signal over a random road, and the RMS from it.
    Psd {
        /// Lowest frequency, Hz [default: the road's temporal band].
        #[arg(long)]
        fmin: Option<f64>,
        /// Highest frequency, Hz [default: the road's temporal band].
        #[arg(long)]
        fmax: Option<f64>,
        /// Number of log-spaced frequencies.
        #[arg(long, default_value_t = 400)]
        points: usize,
        /// Write CSV instead of JSON.
        #[arg(long)]
        csv: bool,
    },
    /// The linear model as matrices: ẋ = A·x + B·u, y = C·x + D·u (JSON).
    Statespace,
    /// Ride metrics: comfort, suspension working space, road holding.
    Metrics {
        #[command(flatten)]
        format: FormatArgs,
        /// Time step of the simulation, s.
        #[arg(long, default_value_t = 0.001)]
        dt: f64,
        /// Simulated time, s [default: one road period, L/V less one step].
        #[arg(long)]
        duration: Option<f64>,
    },
    /// The parameter set as TOML (a starting point for --params), or every key with its
    /// symbol, unit, rule and value as JSON.
    Params {
        /// Write JSON instead of TOML.
        #[arg(long)]
        json: bool,
    },
}
