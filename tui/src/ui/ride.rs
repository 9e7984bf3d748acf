//! Screen 6, Ride: the ride triad for the current road and speed (comfort with the ISO 2631
//! band, suspension working space, tyre load and lift-off) from the response PSD and from
//! the time response, and the speed sweep of comfort and road holding.

use std::fmt::Write as _;

use halfcar_core::Signal;
use halfcar_core::comfort::comfort_bands;
use halfcar_core::metrics::RideMetrics;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

use super::App;
use super::plot::{Axis, Mark, Plot, Series, draw_plots, range_or};

/// The ISO 2631-1 annex C reactions with their ranges, m/s².
const BANDS: [(&str, &str, &str); 6] = [
    ("< 0.315", "not uncomfortable", "not"),
    ("0.315–0.63", "a little uncomfortable", "a little"),
    ("0.5–1", "fairly uncomfortable", "fairly"),
    ("0.8–1.6", "uncomfortable", "uncomfortable"),
    ("1.25–2.5", "very uncomfortable", "very"),
    ("> 2", "extremely uncomfortable", "extremely"),
];

type Row = (&'static str, fn(&RideMetrics) -> String);

fn rows() -> Vec<Row> {
    vec![
        ("body acceleration RMS (m/s²)", |m| {
            format!("{:.4}", m.rms_of(Signal::BodyBounceAcceleration))
        }),
        ("Wk-weighted a_w (m/s²)", |m| {
            format!("{:.4}", m.weighted_acceleration_rms)
        }),
        ("front travel RMS (mm)", |m| {
            format!("{:.2}", 1e3 * m.rms_of(Signal::FrontSuspensionTravel))
        }),
        ("rear travel RMS (mm)", |m| {
            format!("{:.2}", 1e3 * m.rms_of(Signal::RearSuspensionTravel))
        }),
        ("front tyre load RMS/static", |m| {
            format!("{:.4}", m.front_relative_tire_load)
        }),
        ("rear tyre load RMS/static", |m| {
            format!("{:.4}", m.rear_relative_tire_load)
        }),
        ("front lift-off (%)", |m| {
            format!("{:.3}", 100.0 * m.front_lift_off)
        }),
        ("rear lift-off (%)", |m| {
            format!("{:.3}", 100.0 * m.rear_lift_off)
        }),
    ]
}

/// The metric that judges comfort: spectral on random roads, else the time response's.
fn judged(app: &App) -> &RideMetrics {
    let a = &app.results.analysis;
    a.spectral_metrics.as_ref().unwrap_or(&a.time_metrics)
}

/// Draws the screen.
pub fn render(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.theme();
    let [top, charts] = Layout::vertical([Constraint::Length(12), Constraint::Min(0)]).areas(area);
    let [table, comfort] =
        Layout::horizontal([Constraint::Min(48), Constraint::Length(32)]).areas(top);
    let a = &app.results.analysis;
    let mut lines = vec![Line::styled(
        format!("{:<28}{:>9}{:>9}", "", "spectral", "time"),
        theme.dim(),
    )];
    for (name, value) in rows() {
        let spectral = a.spectral_metrics.as_ref().map_or("-".to_string(), value);
        lines.push(Line::raw(format!(
            "{name:<28}{spectral:>9}{:>9}",
            value(&a.time_metrics)
        )));
    }
    let first = |t: Option<f64>| t.map_or("never".to_string(), |t| format!("{t:.3} s"));
    lines.push(Line::raw(format!(
        "first lift-off: front {}, rear {}",
        first(a.time_metrics.front_first_lift_off),
        first(a.time_metrics.rear_first_lift_off)
    )));
    let duration = a.time_response.time.last().copied().unwrap_or(0.0);
    frame.render_widget(
        Paragraph::new(lines).block(Block::bordered().border_style(theme.dim()).title(
            Span::styled(
                format!(
                    " Ride at {} m/s ({duration:.2} s simulated) ",
                    app.params.road.speed
                ),
                theme.title(),
            ),
        )),
        table,
    );
    let m = judged(app);
    let inside = comfort_bands(m.weighted_acceleration_rms);
    let mut lines = vec![
        Line::raw(format!("a_w = {:.3} m/s²:", m.weighted_acceleration_rms)),
        Line::styled(m.comfort.clone(), theme.key()),
    ];
    for (range, label, short) in BANDS {
        let hit = inside.contains(&label);
        let text = format!("{} {range:<11}{short}", if hit { "▶" } else { " " });
        lines.push(if hit {
            Line::styled(text, theme.key())
        } else {
            Line::styled(text, theme.dim())
        });
    }
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(ratatui::widgets::Wrap { trim: false })
            .block(
                Block::bordered()
                    .border_style(theme.dim())
                    .title(Span::styled(" ISO 2631-1 comfort ", theme.title())),
            ),
        comfort,
    );
    let plots = plots(app);
    if plots.is_empty() {
        frame.render_widget(
            Paragraph::new(
                "The speed sweep needs a random road (gillespie or iso8608): \
                 its PSD gives comfort and road holding at every speed.",
            )
            .wrap(ratatui::widgets::Wrap { trim: true })
            .block(
                Block::bordered()
                    .border_style(theme.dim())
                    .title(Span::styled(" Speed sweep ", theme.title())),
            ),
            charts,
        );
        return;
    }
    let halves =
        Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).split(charts);
    draw_plots(app, frame, &plots, halves.iter().copied());
}

/// The speed sweep charts (random roads only).
pub fn plots(app: &App) -> Vec<(&'static str, Plot)> {
    let Some(sweep) = &app.results.sweep else {
        return Vec::new();
    };
    let speeds = range_or(sweep.iter().map(|p| p.speed), (0.0, 40.0));
    let now = vec![Mark {
        at: app.params.road.speed,
        label: "V".into(),
    }];
    let comfort: Vec<(f64, f64)> = sweep
        .iter()
        .map(|p| (p.speed, p.weighted_acceleration))
        .collect();
    let (_, top) = range_or(comfort.iter().map(|p| p.1), (0.0, 1.0));
    let thresholds: Vec<Mark> = [0.315, 0.63, 1.0, 1.6, 2.5]
        .iter()
        .filter(|t| **t <= top * 1.05)
        .map(|t| Mark {
            at: *t,
            label: format!("{t}"),
        })
        .collect();
    let front: Vec<(f64, f64)> = sweep
        .iter()
        .map(|p| (p.speed, p.front_relative_tire_load))
        .collect();
    let rear: Vec<(f64, f64)> = sweep
        .iter()
        .map(|p| (p.speed, p.rear_relative_tire_load))
        .collect();
    let (_, load_top) = range_or(front.iter().chain(&rear).map(|p| p.1), (0.0, 1.0));
    vec![
        (
            "comfort",
            Plot {
                title: "Comfort a_w vs speed".into(),
                x: Axis::linear("V (m/s)", speeds, 4),
                y: Axis::linear("m/s²", (0.0, top * 1.05), 4),
                series: vec![Series {
                    name: "a_w".into(),
                    points: comfort,
                }],
                vertical: now.clone(),
                horizontal: thresholds,
            },
        ),
        (
            "road-holding",
            Plot {
                title: "Tyre load RMS/static vs speed".into(),
                x: Axis::linear("V (m/s)", speeds, 4),
                y: Axis::linear("-", (0.0, load_top * 1.05), 4),
                series: vec![
                    Series {
                        name: "front".into(),
                        points: front,
                    },
                    Series {
                        name: "rear".into(),
                        points: rear,
                    },
                ],
                vertical: now,
                horizontal: Vec::new(),
            },
        ),
    ]
}

/// The metrics as CSV: one row per quantity, spectral and time columns.
pub fn csv(app: &App) -> String {
    let a = &app.results.analysis;
    let mut out = String::from("quantity,spectral,time\n");
    for (name, value) in rows() {
        let spectral = a.spectral_metrics.as_ref().map(value).unwrap_or_default();
        let _ = writeln!(out, "\"{name}\",{spectral},{}", value(&a.time_metrics));
    }
    let _ = writeln!(
        out,
        "comfort,\"{}\",\"{}\"",
        a.spectral_metrics
            .as_ref()
            .map(|m| m.comfort.clone())
            .unwrap_or_default(),
        a.time_metrics.comfort
    );
    out
}

/// Footer keys.
pub fn hints() -> Vec<(&'static str, &'static str)> {
    vec![("r", "new seed"), ("Tab/1-6", "screen")]
}
