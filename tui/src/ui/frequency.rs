//! Screen 4, Frequency: magnitude and phase of the chosen responses to the road (with the
//! wheelbase delay) against log frequency, gridlines on the decades, natural frequencies
//! marked.

use halfcar_core::Signal;
use ratatui::Frame;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};

use super::App;
use super::plot::{Axis, Mark, Plot, Series, draw_plots, range_or};
use super::time::{SYMBOLS, render_signal_list};

/// Draws the screen.
pub fn render(app: &App, frame: &mut Frame, area: Rect) {
    let [list, charts] =
        Layout::horizontal([Constraint::Length(32), Constraint::Min(0)]).areas(area);
    render_signal_list(
        app,
        frame,
        list,
        "Responses per m of road",
        &app.frequency.shown,
        app.frequency.cursor,
    );
    let [magnitude, phase] =
        Layout::vertical([Constraint::Percentage(60), Constraint::Percentage(40)]).areas(charts);
    let plots = plots(app);
    draw_plots(app, frame, &plots, [magnitude, phase]);
}

/// Magnitude and phase charts.
pub fn plots(app: &App) -> Vec<(&'static str, Plot)> {
    let frf = match app.frequency.input {
        1 => &app.results.single_inputs[0],
        2 => &app.results.single_inputs[1],
        _ => &app.results.analysis.frequency_response,
    };
    let f = &frf.frequency_hz;
    let log_f: Vec<f64> = f.iter().map(|v| v.log10()).collect();
    let shown: Vec<Signal> = Signal::ALL
        .iter()
        .enumerate()
        .filter(|(i, _)| app.frequency.shown[*i])
        .map(|(_, s)| *s)
        .collect();
    let name = |s: Signal| format!("{} ({}/m)", SYMBOLS[s.index()], s.unit());
    let magnitude_series: Vec<Series> = shown
        .iter()
        .map(|&s| Series {
            name: name(s),
            points: log_f
                .iter()
                .zip(&frf.signal(s).magnitude)
                .map(|(x, m)| (*x, m.log10()))
                .collect(),
        })
        .collect();
    let phase_series: Vec<Series> = shown
        .iter()
        .map(|&s| Series {
            name: name(s),
            points: log_f
                .iter()
                .copied()
                .zip(frf.signal(s).phase_deg.iter().copied())
                .collect(),
        })
        .collect();
    let (fmin, fmax) = (
        f.first().copied().unwrap_or(0.1),
        f.last().copied().unwrap_or(25.0),
    );
    let marks: Vec<Mark> = app
        .results
        .analysis
        .modes
        .iter()
        .map(|m| Mark {
            at: m.frequency_hz.log10(),
            label: format!("{:.2}", m.frequency_hz),
        })
        .collect();
    let magnitude_y = Axis::log_fit(
        "|H|",
        shown
            .iter()
            .flat_map(|&s| frf.signal(s).magnitude.iter().copied()),
        6,
    );
    let phase_range = range_or(
        phase_series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1)),
        (-180.0, 180.0),
    );
    vec![
        (
            "magnitude",
            Plot {
                title: format!("Magnitude, {} (modes marked, Hz)", input_name(app)),
                x: Axis::log("f (Hz)", fmin, fmax, 8),
                y: magnitude_y,
                series: magnitude_series,
                vertical: marks.clone(),
                horizontal: Vec::new(),
            },
        ),
        (
            "phase",
            Plot {
                title: "Phase".into(),
                x: Axis::log("f (Hz)", fmin, fmax, 8),
                y: Axis::linear("deg", phase_range, 4),
                series: phase_series,
                vertical: marks,
                horizontal: Vec::new(),
            },
        ),
    ]
}

/// What drives the response shown.
pub fn input_name(app: &App) -> String {
    match app.frequency.input {
        1 => "front tyre only".to_string(),
        2 => "rear tyre only".to_string(),
        _ => format!(
            "road, rear {:.3} s later",
            app.params.vehicle.wheelbase() / app.params.road.speed
        ),
    }
}

/// Footer keys.
pub fn hints() -> Vec<(&'static str, &'static str)> {
    vec![
        ("jk", "signal"),
        ("Space", "show"),
        ("i", "input"),
        ("Tab/1-6", "screen"),
    ]
}

/// Keys of the screen.
pub fn key(app: &mut App, key: KeyEvent) {
    let n = Signal::ALL.len();
    let view = &mut app.frequency;
    match key.code {
        KeyCode::Down | KeyCode::Char('j') => view.cursor = (view.cursor + 1) % n,
        KeyCode::Up | KeyCode::Char('k') => view.cursor = (view.cursor + n - 1) % n,
        KeyCode::Char(' ') | KeyCode::Enter => view.shown[view.cursor] = !view.shown[view.cursor],
        KeyCode::Char('i') => view.input = (view.input + 1) % 3,
        _ => {}
    }
}
