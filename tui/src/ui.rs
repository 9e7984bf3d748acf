//! The terminal UI: six screens over one [`Analysis`] of the current parameter set.
//!
//! The structure is ratatui's plain one: [`App`] holds the state, [`App::update`] turns a
//! [`Msg`] (a key, a finished file operation) into a new state without doing any I/O, and
//! [`App::render`] draws from `&self`, so drawing cannot change anything. What needs the
//! outside world (reading and writing files, quitting) comes back from `update` as an
//! [`Effect`], which only the event loop in [`run`] carries out; its answer comes back as
//! another [`Msg`]. Every number on screen comes from `halfcar-core`.

mod ansi;
mod editor;
mod fields;
mod frequency;
mod help;
mod io;
mod keys;
mod modes;
mod plot;
mod ride;
mod road;
pub mod study;
mod theme;
mod time;
mod vehicle;

use std::path::PathBuf;
use std::time::{Duration, Instant};

use halfcar_core::analysis::NotLinear;
use halfcar_core::analysis::RoadSummary;
use halfcar_core::frequency::{Excitation, FrequencyResponse};
use halfcar_core::metrics::spectral_metrics;
use halfcar_core::model::SIGNALS;
use halfcar_core::params::RoadSource;
use halfcar_core::road::spectrum::{Spectrum, welch};
use halfcar_core::road::{ProfileRoad, Road};
use halfcar_core::{Analysis, AnalysisOptions, ControlLaw, InputKind, Parameters};
use ratatui::Frame;
use ratatui::crossterm::event::{
    KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

pub use ansi::Ansi16Backend;
pub use editor::{Editor, MAX_FIELD_CHARS};
pub use io::{perform, run};
pub use plot::Plot;
pub use theme::Theme;

/// Smallest usable terminal.
pub const MIN_WIDTH: u16 = 80;
/// Smallest usable terminal.
pub const MIN_HEIGHT: u16 = 24;

/// How the UI draws and what it listens to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Use the 16 ANSI colours (false under `NO_COLOR` or `--no-color`).
    pub color: bool,
    /// Draw charts with ASCII characters instead of Braille.
    pub ascii: bool,
    /// Capture the mouse.
    pub mouse: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            color: true,
            ascii: false,
            mouse: false,
        }
    }
}

/// The six screens, in tab order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Screen {
    /// Vehicle parameters and a sketch of the car.
    Vehicle,
    /// Road source, its parameters, the profile and its PSD.
    Road,
    /// Time response.
    Time,
    /// Frequency response.
    Frequency,
    /// Natural frequencies, damping, mode shapes and statics.
    Modes,
    /// Ride metrics and the speed sweep.
    Ride,
}

impl Screen {
    /// Every screen, in tab order.
    pub const ALL: [Screen; 6] = [
        Screen::Vehicle,
        Screen::Road,
        Screen::Time,
        Screen::Frequency,
        Screen::Modes,
        Screen::Ride,
    ];

    /// The tab title.
    pub fn title(self) -> &'static str {
        match self {
            Screen::Vehicle => "Vehicle",
            Screen::Road => "Road",
            Screen::Time => "Time",
            Screen::Frequency => "Frequency",
            Screen::Modes => "Modes",
            Screen::Ride => "Ride",
        }
    }

    /// The word used in exported file names.
    pub fn slug(self) -> &'static str {
        match self {
            Screen::Vehicle => "vehicle",
            Screen::Road => "road",
            Screen::Time => "time",
            Screen::Frequency => "frequency",
            Screen::Modes => "modes",
            Screen::Ride => "ride",
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// Something that happened: a key, a resize, a timer tick, or the answer of an [`Effect`].
#[derive(Debug, Clone)]
pub enum Msg {
    /// A key press.
    Key(KeyEvent),
    /// A mouse event (only with `--mouse`).
    Mouse(MouseEvent),
    /// The terminal was resized (the next draw uses the new size).
    Resize,
    /// The animation timer fired.
    Tick,
    /// A parameter file was read (or not).
    Opened {
        /// The file.
        path: PathBuf,
        /// The parameters and the profile they name, or why not.
        result: Result<Box<(Parameters, Option<ProfileRoad>)>, String>,
    },
    /// The profile file of `params` was read (or not).
    ProfileLoaded {
        /// The parameters waiting for their profile.
        params: Box<Parameters>,
        /// The samples, or why not.
        result: Result<Option<ProfileRoad>, String>,
    },
    /// An [`Effect::Analyse`] finished (or failed).
    Analysed {
        /// What was asked.
        request: Box<Analyse>,
        /// The results, or why the set cannot be analysed.
        result: Result<Box<Results>, String>,
    },
    /// Files were written (or not).
    Written {
        /// What was written, for the status line.
        what: String,
        /// The files written, or why not.
        result: Result<Vec<PathBuf>, String>,
    },
}

/// What the event loop must do for the app.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Leave the UI.
    Quit,
    /// Read a parameter file (and its profile file) and answer [`Msg::Opened`].
    Open(PathBuf),
    /// Read the profile file of these parameters and answer [`Msg::ProfileLoaded`].
    LoadProfile(Box<Parameters>),
    /// Write these files and answer [`Msg::Written`].
    Write {
        /// What is written, for the status line.
        what: String,
        /// Path and contents of each file.
        files: Vec<(PathBuf, String)>,
    },
    /// Start or stop the animation timer.
    Animate(bool),
    /// Analyse a parameter set and answer [`Msg::Analysed`]. The event loop runs it on a
    /// thread of its own, so that keys (`q` above all) are answered while it runs.
    Analyse(Box<Analyse>),
}

/// A parameter set to analyse and put in force.
#[derive(Debug, Clone, PartialEq)]
pub struct Analyse {
    /// The candidate set.
    pub params: Parameters,
    /// Its profile samples (a profile road).
    pub profile: Option<ProfileRoad>,
    /// The status once it is in force (None: the status line is cleared).
    pub done: Option<String>,
    /// The parameter file it was opened from, which then becomes the default of `s`.
    pub opened: Option<PathBuf>,
}

/// Whether the status line reports success or a problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// Plain information.
    Info,
    /// Something was done.
    Ok,
    /// Something failed; nothing changed.
    Error,
}

/// A path being typed for `s` (save) or `o` (open).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Prompt {
    /// Save (true) or open (false).
    pub save: bool,
    /// The path typed so far.
    pub buffer: String,
}

/// One point of the speed sweep: comfort and road holding over the current random road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    /// Speed, m/s.
    pub speed: f64,
    /// W_k-weighted RMS body acceleration, m/s².
    pub weighted_acceleration: f64,
    /// RMS dynamic front tyre load over the static load.
    pub front_relative_tire_load: f64,
    /// RMS dynamic rear tyre load over the static load.
    pub rear_relative_tire_load: f64,
}

/// The speeds of the sweep, m/s.
pub fn sweep_speeds() -> impl Iterator<Item = f64> {
    (1..=20).map(|k| 2.0 * f64::from(k))
}

/// Most samples of a time response the UI computes on an edit (1 ms steps: 1000 s of
/// driving, about 130 MB): beyond that an edit would freeze the UI, so it is refused.
pub const MAX_TIME_SAMPLES: f64 = 1e6;

/// Most harmonic terms (harmonics × time steps) the UI sums on an edit: the core's budget,
/// the one the command line keeps too.
pub use halfcar_core::road::MAX_HARMONIC_WORK;

/// Everything computed from one parameter set, kept so that drawing only reads.
#[derive(Debug, Clone)]
pub struct Results {
    /// The core's whole analysis: of the closed loop when a controller is on.
    pub analysis: Analysis,
    /// With a controller (control.law ≠ passive), the same car and road with
    /// control.law = passive, for the Ride screen's comparison; None without one.
    pub passive: Option<Box<Analysis>>,
    /// The road profile over one length and its statistics.
    pub road: RoadSummary,
    /// Welch PSD estimate of the sampled profile (None when too short).
    pub road_spectrum: Option<Spectrum>,
    /// Comfort and road holding against speed (random roads only; a semi-active car has
    /// no response PSD, so no sweep).
    pub sweep: Result<Option<Vec<SweepPoint>>, NotLinear>,
    /// The passive car's sweep, with a controller on a random road.
    pub passive_sweep: Option<Vec<SweepPoint>>,
    /// Frequency responses to each input alone, in `InputKind::ALL` order, on the grid of
    /// the road response.
    pub single_inputs: Result<Vec<FrequencyResponse>, NotLinear>,
    /// How long the computation took.
    pub elapsed: Duration,
}

/// The speed sweep of `analysis` over its random road (None on other roads).
fn sweep_of(analysis: &Analysis) -> Option<Vec<SweepPoint>> {
    let Road::Harmonic(h) = &analysis.road else {
        return None;
    };
    let wheelbase = analysis.parameters.vehicle.wheelbase();
    Some(
        sweep_speeds()
            .map(|speed| {
                let m = spectral_metrics(
                    &analysis.model,
                    &analysis.statics,
                    &h.psd,
                    speed,
                    wheelbase,
                    (h.band.0 * speed, h.band.1 * speed),
                );
                SweepPoint {
                    speed,
                    weighted_acceleration: m.weighted_acceleration_rms,
                    front_relative_tire_load: m.front_relative_tire_load,
                    rear_relative_tire_load: m.rear_relative_tire_load,
                }
            })
            .collect(),
    )
}

impl Results {
    /// Runs the analysis of `params` and everything the screens draw from it.
    pub fn compute(params: &Parameters, profile: Option<ProfileRoad>) -> Result<Self, String> {
        let start = Instant::now();
        let options = AnalysisOptions::default();
        let road =
            Road::from_parameters(&params.road, profile.clone()).map_err(|e| e.to_string())?;
        let samples = road.length() / params.road.speed / options.time_step;
        if samples > MAX_TIME_SAMPLES {
            return Err(format!(
                "the time response would take {samples:.0} steps of {} s \
                 (road length {} m at {} m/s); the UI computes at most {MAX_TIME_SAMPLES:.0}: \
                 shorten road.length or drive faster",
                options.time_step,
                road.length(),
                params.road.speed
            ));
        }
        let controlled = params.control.law != ControlLaw::Passive;
        if let Road::Harmonic(h) = &road {
            // Every step sums every harmonic: about 2 ns each, so 1e9 is two seconds (twice
            // the steps with a controller: the passive car runs too).
            let runs = if controlled { 2.0 } else { 1.0 };
            let work = h.wavenumbers.len() as f64 * samples * runs;
            if work > MAX_HARMONIC_WORK {
                return Err(format!(
                    "{} harmonics over {samples:.0} time steps{} is {work:.1e} terms, more \
                     than the UI computes on an edit ({MAX_HARMONIC_WORK:.0e}): lower \
                     road.harmonics or road.length",
                    h.wavenumbers.len(),
                    if controlled {
                        ", for the controlled and the passive car,"
                    } else {
                        ""
                    }
                ));
            }
        }
        // The road summary first: its budget refuses a road too long to sample.
        let road = RoadSummary::within_budget(&road).map_err(|e| e.to_string())?;
        let analysis =
            Analysis::run(params, profile.clone(), &options).map_err(|e| e.to_string())?;
        let passive = if controlled {
            let mut plant = params.clone();
            plant.control.law = ControlLaw::Passive;
            Some(Box::new(
                Analysis::run(&plant, profile, &options).map_err(|e| e.to_string())?,
            ))
        } else {
            None
        };
        let z: Vec<f64> = road.samples.iter().map(|s| s.1).collect();
        let road_spectrum =
            (z.len() >= 64).then(|| welch(&z[..z.len() - 1], road.spacing, z.len() / 4));
        let sweep = analysis
            .linear
            .as_ref()
            .map(|_| sweep_of(&analysis))
            .map_err(|e| *e);
        let passive_sweep = passive.as_deref().and_then(sweep_of);
        let single_inputs = analysis.frequency_response().map(|frf| {
            InputKind::ALL
                .map(|input| {
                    FrequencyResponse::compute(
                        &analysis.model,
                        Excitation::Single(input),
                        &frf.frequency_hz,
                    )
                })
                .to_vec()
        });
        Ok(Self {
            analysis,
            passive,
            road,
            road_spectrum,
            sweep,
            passive_sweep,
            single_inputs,
            elapsed: start.elapsed(),
        })
    }
}

/// State of the Time screen.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeView {
    /// Which signals are drawn, in `Signal::ALL` order.
    pub shown: [bool; SIGNALS],
    /// The highlighted signal of the list.
    pub cursor: usize,
    /// Visible window: start and length, s (None: the whole run).
    pub window: Option<(f64, f64)>,
}

/// State of the Frequency screen.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyView {
    /// Which responses are drawn, in `Signal::ALL` order.
    pub shown: [bool; SIGNALS],
    /// The highlighted signal of the list.
    pub cursor: usize,
    /// Which input drives the response: 0 the road (rear one wheelbase later), then
    /// 1 + the index of one input of `InputKind::ALL` alone (front tyre, rear tyre, front
    /// and rear actuator, body force, body moment).
    pub input: usize,
}

fn first_four() -> [bool; SIGNALS] {
    std::array::from_fn(|i| i < 4)
}

/// The whole state of the UI.
#[derive(Debug, Clone)]
pub struct App {
    /// The parameter set in force (always valid and analysed).
    pub params: Parameters,
    /// The samples of a profile road.
    pub profile: Option<ProfileRoad>,
    /// Results of `params`.
    pub results: Results,
    /// The screen shown.
    pub screen: Screen,
    /// Drawing options.
    pub options: Options,
    /// Selected row of the Vehicle form.
    pub vehicle_cursor: usize,
    /// Selected row of the Road form.
    pub road_cursor: usize,
    /// The field being edited.
    pub editor: Option<Editor>,
    /// Time screen state.
    pub time: TimeView,
    /// Frequency screen state.
    pub frequency: FrequencyView,
    /// Selected mode on the Modes screen.
    pub mode_cursor: usize,
    /// Phase of the mode animation, in steps of 1/24 period (None: not animating).
    pub animation: Option<u32>,
    /// The help overlay is open.
    pub help: bool,
    /// A path being typed.
    pub prompt: Option<Prompt>,
    /// The last message.
    pub status: Option<(String, StatusKind)>,
    /// Where `s` saves by default (the file given with --params or last opened).
    pub parameter_file: PathBuf,
    /// Folder of exported files.
    pub export_dir: PathBuf,
    /// The user asked to quit.
    pub quit: bool,
    /// An analysis is running: the values in force are still the last ones.
    pub analysing: bool,
}

impl App {
    /// The UI over `params`. Falls back to the defaults (with a message) if the analysis of
    /// `params` fails, so that the UI always opens.
    pub fn new(params: Parameters, profile: Option<ProfileRoad>, options: Options) -> Self {
        let (params, profile, results, status) = match Results::compute(&params, profile.clone()) {
            Ok(results) => (params, profile, results, None),
            Err(e) => {
                let defaults = Parameters::default();
                let results = Results::compute(&defaults, None)
                    .expect("the default parameters are analysable");
                (
                    defaults,
                    None,
                    results,
                    Some((format!("{e}; showing the defaults"), StatusKind::Error)),
                )
            }
        };
        Self {
            params,
            profile,
            results,
            screen: Screen::Vehicle,
            options,
            vehicle_cursor: 0,
            road_cursor: 0,
            editor: None,
            time: TimeView {
                shown: first_four(),
                cursor: 0,
                window: None,
            },
            frequency: FrequencyView {
                shown: first_four(),
                cursor: 0,
                input: 0,
            },
            mode_cursor: 0,
            animation: None,
            help: false,
            prompt: None,
            status,
            parameter_file: PathBuf::from("halfcar.toml"),
            export_dir: PathBuf::from("."),
            quit: false,
            analysing: false,
        }
    }

    /// Sets the file `s` saves to by default.
    pub fn set_parameter_file(&mut self, path: PathBuf) {
        self.parameter_file = path;
    }

    /// The styles in force.
    pub fn theme(&self) -> Theme {
        Theme {
            color: self.options.color,
        }
    }

    fn info(&mut self, text: impl Into<String>, kind: StatusKind) {
        self.status = Some((text.into(), kind));
    }

    /// Makes `candidate` the parameter set in force if it can be analysed; otherwise keeps
    /// the current one and says why. A profile road whose samples are not loaded yet asks
    /// the event loop to read them first.
    pub fn apply(&mut self, candidate: Parameters, done: Option<String>) -> Option<Effect> {
        if candidate.road.source == RoadSource::Profile
            && (self.profile.is_none()
                || candidate.road.profile_file != self.params.road.profile_file)
        {
            self.info(
                format!("reading {} ...", candidate.road.profile_file),
                StatusKind::Info,
            );
            return Some(Effect::LoadProfile(Box::new(candidate)));
        }
        let profile = if candidate.road.source == RoadSource::Profile {
            self.profile.clone()
        } else {
            None
        };
        self.commit(candidate, profile, done, None)
    }

    /// The message while an analysis runs and another change is asked for.
    pub const BUSY: &str = "still analysing the last change: try again once it is in force";

    /// Asks for the analysis of `candidate`; [`Msg::Analysed`] puts it in force if it
    /// can be analysed. One analysis at a time: every change is made on the set in force.
    fn commit(
        &mut self,
        candidate: Parameters,
        profile: Option<ProfileRoad>,
        done: Option<String>,
        opened: Option<PathBuf>,
    ) -> Option<Effect> {
        if self.analysing {
            self.info(Self::BUSY, StatusKind::Error);
            return None;
        }
        self.analysing = true;
        self.info("analysing ...", StatusKind::Info);
        Some(Effect::Analyse(Box::new(Analyse {
            params: candidate,
            profile,
            done,
            opened,
        })))
    }

    /// Puts the results of an analysis in force, or says why not.
    fn analysed(&mut self, request: Analyse, result: Result<Box<Results>, String>) {
        self.analysing = false;
        match result {
            Ok(results) => {
                let duration_changed = results.analysis.time_response.time.last()
                    != self.results.analysis.time_response.time.last();
                self.params = request.params;
                self.profile = request.profile;
                self.results = *results;
                if duration_changed {
                    self.time.window = None;
                }
                if let Some(path) = request.opened {
                    self.parameter_file = path;
                }
                match request.done {
                    Some(text) => self.info(text, StatusKind::Ok),
                    None => self.status = None,
                }
            }
            Err(e) => self.info(format!("not applied: {e}"), StatusKind::Error),
        }
    }

    /// Handles one message. Never does I/O: what needs the outside world is returned.
    pub fn update(&mut self, msg: Msg) -> Option<Effect> {
        match msg {
            Msg::Key(key) if key.kind != KeyEventKind::Release => self.key(key),
            Msg::Key(_) | Msg::Resize => None,
            Msg::Mouse(mouse) => self.mouse(mouse),
            Msg::Tick => {
                if let Some(phase) = &mut self.animation {
                    *phase = (*phase + 1) % modes::ANIMATION_STEPS;
                }
                None
            }
            Msg::Opened { path, result } => match result {
                Ok(loaded) => {
                    let (params, profile) = *loaded;
                    let text = format!("opened {}", path.display());
                    self.commit(params, profile, Some(text), Some(path))
                }
                Err(e) => {
                    self.info(format!("{e} (values kept)"), StatusKind::Error);
                    None
                }
            },
            Msg::ProfileLoaded { params, result } => match result {
                Ok(profile) => self.commit(*params, profile, None, None),
                Err(e) => {
                    self.info(format!("not applied: {e}"), StatusKind::Error);
                    None
                }
            },
            Msg::Analysed { request, result } => {
                self.analysed(*request, result);
                None
            }
            Msg::Written { what, result } => {
                match result {
                    Ok(files) => {
                        self.info(format!("{what} {}", file_list(&files)), StatusKind::Ok);
                    }
                    Err(e) => self.info(e, StatusKind::Error),
                }
                None
            }
        }
    }

    // The global keys in the order they take precedence: dialogs first, then the screen.
    #[allow(clippy::too_many_lines)]
    fn key(&mut self, key: KeyEvent) -> Option<Effect> {
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        if ctrl && key.code == KeyCode::Char('c') {
            self.quit = true;
            return Some(Effect::Quit);
        }
        if self.help {
            match key.code {
                KeyCode::Char('q') => {
                    self.quit = true;
                    return Some(Effect::Quit);
                }
                KeyCode::Esc | KeyCode::Char('?') | KeyCode::Enter => self.help = false,
                _ => {}
            }
            return None;
        }
        if let Some(prompt) = &mut self.prompt {
            match key.code {
                KeyCode::Esc => {
                    self.prompt = None;
                    self.info("cancelled", StatusKind::Info);
                }
                KeyCode::Enter => {
                    let prompt = self.prompt.take().expect("open");
                    let path = PathBuf::from(prompt.buffer.trim());
                    if path.as_os_str().is_empty() {
                        self.info("no file name given", StatusKind::Error);
                        return None;
                    }
                    return Some(if prompt.save {
                        self.parameter_file.clone_from(&path);
                        Effect::Write {
                            what: "saved parameters".into(),
                            files: vec![(path, self.params.to_toml_string())],
                        }
                    } else {
                        Effect::Open(path)
                    });
                }
                KeyCode::Backspace => {
                    prompt.buffer.pop();
                }
                KeyCode::Char('u') if ctrl => prompt.buffer.clear(),
                KeyCode::Char(_) if !ctrl && prompt.buffer.chars().count() >= MAX_FIELD_CHARS => {
                    self.info(editor::too_long(), StatusKind::Error);
                }
                KeyCode::Char(c) if !ctrl => prompt.buffer.push(c),
                _ => {}
            }
            return None;
        }
        if self.editor.is_some() {
            return self.edit_key(key);
        }
        match key.code {
            KeyCode::Char('q') => {
                self.quit = true;
                return Some(Effect::Quit);
            }
            KeyCode::Char('?') => {
                self.help = true;
                return None;
            }
            KeyCode::Esc => {
                self.status = None;
                return None;
            }
            KeyCode::Tab => {
                return self.switch(Screen::ALL[(self.screen.index() + 1) % Screen::ALL.len()]);
            }
            KeyCode::BackTab => {
                let n = Screen::ALL.len();
                return self.switch(Screen::ALL[(self.screen.index() + n - 1) % n]);
            }
            KeyCode::Char(c @ '1'..='6') => {
                return self.switch(Screen::ALL[c as usize - '1' as usize]);
            }
            KeyCode::Char('s') => {
                self.prompt = Some(Prompt {
                    save: true,
                    buffer: self.parameter_file.display().to_string(),
                });
                return None;
            }
            KeyCode::Char('o') => {
                self.prompt = Some(Prompt {
                    save: false,
                    buffer: self.parameter_file.display().to_string(),
                });
                return None;
            }
            KeyCode::Char('e') => return self.export(),
            KeyCode::Char('r') => {
                let mut candidate = self.params.clone();
                candidate.road.seed = next_seed(candidate.road.seed);
                let seed = candidate.road.seed;
                return self.apply(candidate, Some(format!("new road seed {seed}")));
            }
            _ => {}
        }
        match self.screen {
            Screen::Vehicle | Screen::Road => self.form_key(key),
            Screen::Time => {
                time::key(self, key);
                None
            }
            Screen::Frequency => {
                frequency::key(self, key);
                None
            }
            Screen::Modes => modes::key(self, key),
            Screen::Ride => None,
        }
    }

    fn switch(&mut self, screen: Screen) -> Option<Effect> {
        let was_animating = self.animation.is_some();
        self.screen = screen;
        if screen != Screen::Modes && was_animating {
            self.animation = None;
            return Some(Effect::Animate(false));
        }
        None
    }

    fn mouse(&mut self, mouse: MouseEvent) -> Option<Effect> {
        match mouse.kind {
            MouseEventKind::Down(MouseButton::Left) if mouse.row == 0 => {
                let column = mouse.column as usize;
                let mut start = TITLE.len();
                for screen in Screen::ALL {
                    let width = tab_label(screen).chars().count();
                    if (start..start + width).contains(&column) {
                        return self.switch(screen);
                    }
                    start += width;
                }
                None
            }
            MouseEventKind::ScrollDown => self.key(KeyEvent::from(KeyCode::Down)),
            MouseEventKind::ScrollUp => self.key(KeyEvent::from(KeyCode::Up)),
            _ => None,
        }
    }

    fn export(&mut self) -> Option<Effect> {
        let slug = self.screen.slug();
        let mut files = Vec::new();
        if let Some(table) = self.table_csv() {
            files.push((self.export_dir.join(format!("halfcar-{slug}.csv")), table));
        }
        for (name, plot) in self.plots() {
            let stem = format!("halfcar-{slug}-{name}");
            files.push((
                self.export_dir.join(format!("{stem}.csv")),
                plot::to_csv(&plot),
            ));
            match plot::to_svg(&plot, 900, 560) {
                Ok(svg) => files.push((self.export_dir.join(format!("{stem}.svg")), svg)),
                Err(e) => {
                    self.info(e, StatusKind::Error);
                    return None;
                }
            }
        }
        Some(Effect::Write {
            what: "exported".into(),
            files,
        })
    }

    /// The current screen's table as CSV, if it has one.
    pub fn table_csv(&self) -> Option<String> {
        match self.screen {
            Screen::Vehicle => Some(fields::csv(&self.params, &fields::vehicle_fields())),
            Screen::Road => Some(fields::csv(
                &self.params,
                &fields::road_fields(&self.params),
            )),
            Screen::Modes => Some(modes::csv(self)),
            Screen::Ride => Some(ride::csv(self)),
            Screen::Time | Screen::Frequency => None,
        }
    }

    /// The current screen's charts, each with a short name for file names.
    pub fn plots(&self) -> Vec<(&'static str, Plot)> {
        match self.screen {
            Screen::Vehicle => Vec::new(),
            Screen::Road => road::plots(self),
            Screen::Time => time::plots(self),
            Screen::Frequency => frequency::plots(self),
            Screen::Modes => modes::shape_plot(self)
                .map(|plot| vec![("shape", plot)])
                .unwrap_or_default(),
            Screen::Ride => ride::plots(self),
        }
    }

    /// Draws the whole UI. Never changes the state.
    pub fn render(&self, frame: &mut Frame) {
        let area = frame.area();
        let theme = self.theme();
        if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
            let text = format!(
                "terminal too small (need {MIN_WIDTH}×{MIN_HEIGHT}, have {}×{})",
                area.width, area.height
            );
            let y = area.height / 2;
            frame.render_widget(
                Paragraph::new(Line::styled(text, theme.error())).centered(),
                Rect {
                    y,
                    height: 1,
                    ..area
                },
            );
            return;
        }
        let [tabs, body, status, footer] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(0),
            Constraint::Length(1),
            Constraint::Length(1),
        ])
        .areas(area);
        self.render_tabs(frame, tabs);
        match self.screen {
            Screen::Vehicle => vehicle::render(self, frame, body),
            Screen::Road => road::render(self, frame, body),
            Screen::Time => time::render(self, frame, body),
            Screen::Frequency => frequency::render(self, frame, body),
            Screen::Modes => modes::render(self, frame, body),
            Screen::Ride => ride::render(self, frame, body),
        }
        self.render_status(frame, status);
        self.render_footer(frame, footer);
        if self.help {
            help::render(self, frame, body);
        }
    }

    fn render_tabs(&self, frame: &mut Frame, area: Rect) {
        let theme = self.theme();
        let mut spans = vec![Span::styled(TITLE, theme.title())];
        for screen in Screen::ALL {
            let style = if screen == self.screen {
                theme.selected().patch(theme.title())
            } else {
                theme.text()
            };
            spans.push(Span::styled(tab_label(screen), style));
        }
        frame.render_widget(Line::from(spans), area);
    }

    fn render_status(&self, frame: &mut Frame, area: Rect) {
        let theme = self.theme();
        let line = if let Some(prompt) = &self.prompt {
            let what = if prompt.save {
                "save parameters to: "
            } else {
                "open parameters from: "
            };
            Line::from(vec![
                Span::styled(what, theme.key()),
                Span::raw(prompt.buffer.clone()),
                Span::styled("█", theme.text()),
            ])
        } else if let Some((text, kind)) = &self.status {
            let style = match kind {
                StatusKind::Info => theme.text(),
                StatusKind::Ok => theme.ok(),
                StatusKind::Error => theme.error(),
            };
            Line::styled(text.clone(), style)
        } else {
            Line::styled(self.summary_line(), theme.dim())
        };
        frame.render_widget(line, area);
    }

    /// One line that says what is analysed.
    fn summary_line(&self) -> String {
        let p = &self.params;
        let road = match p.road.source {
            RoadSource::Iso8608 => format!("ISO 8608 class {}", p.road.iso_class.key()),
            source => source.key().to_string(),
        };
        let control = if p.control.law == ControlLaw::Passive {
            String::new()
        } else {
            format!(" · control {}", ride::control_name(p))
        };
        format!(
            "road {road}, {} m at {} m/s, seed {}{control} · parameters: {}",
            p.road.length,
            p.road.speed,
            p.road.seed,
            self.parameter_file.display()
        )
    }

    /// The keys the footer offers now, as (key, action).
    pub fn hints(&self) -> Vec<(&'static str, &'static str)> {
        if self.prompt.is_some() {
            return vec![("Enter", "confirm"), ("Esc", "cancel"), ("Ctrl-U", "clear")];
        }
        if self.editor.is_some() {
            return vec![
                ("Enter", "apply"),
                ("Esc", "cancel"),
                ("Ctrl-U", "clear"),
                ("Bksp", "delete"),
            ];
        }
        if self.help {
            return vec![("Esc/?", "close help"), ("q", "quit")];
        }
        let mut hints = match self.screen {
            Screen::Vehicle => fields::hints(false),
            Screen::Road => fields::hints(true),
            Screen::Time => time::hints(),
            Screen::Frequency => frequency::hints(),
            Screen::Modes => modes::hints(self),
            Screen::Ride => ride::hints(),
        };
        hints.extend([("e", "export"), ("?", "help"), ("q", "quit")]);
        hints
    }

    fn render_footer(&self, frame: &mut Frame, area: Rect) {
        let theme = self.theme();
        let mut spans = Vec::new();
        for (key, action) in self.hints() {
            spans.push(Span::styled(key, theme.key()));
            spans.push(Span::styled(format!(" {action}  "), theme.dim()));
        }
        frame.render_widget(Line::from(spans), area);
    }
}

const TITLE: &str = " HalfCar ";

/// Names files briefly: the folder once, then each stem with its extensions, e.g.
/// `./: halfcar-ride.csv, halfcar-ride-comfort.{csv,svg}`.
pub fn file_list(files: &[PathBuf]) -> String {
    let folder = files
        .first()
        .and_then(|f| f.parent())
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    let mut stems: Vec<(String, Vec<String>)> = Vec::new();
    for file in files {
        let stem = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let extension = file
            .extension()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        match stems.iter_mut().find(|s| s.0 == stem) {
            Some(entry) => entry.1.push(extension),
            None => stems.push((stem, vec![extension])),
        }
    }
    let names: Vec<String> = stems
        .into_iter()
        .map(|(stem, extensions)| match extensions.as_slice() {
            [one] if one.is_empty() => stem,
            [one] => format!("{stem}.{one}"),
            many => format!("{stem}.{{{}}}", many.join(",")),
        })
        .collect();
    if folder.is_empty() {
        names.join(", ")
    } else {
        format!("in {folder}: {}", names.join(", "))
    }
}

fn tab_label(screen: Screen) -> String {
    format!(" {} {} ", screen.index() + 1, screen.title())
}

/// The seed `r` draws after `seed`: a SplitMix64 step, so that a session can be replayed.
pub fn next_seed(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    // Keep seeds short enough to read and type.
    (z ^ (z >> 31)) % 1_000_000
}

#[cfg(test)]
mod tests;
