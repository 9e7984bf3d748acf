//! The `?` overlay, written from the key declaration (`bindings`): the current screen's
//! own keys, the keys of every screen, and the keys while typing; over a screen's open
//! dialog (the Study form, which takes every key), that dialog's keys instead, which are
//! the only ones that work there. Each view then fits the 19 rows an 80×24 terminal gives
//! it, where all of them together would not.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

use super::App;
use super::bindings::{ANYWHERE, Binding, GLOBAL, TYPING};

/// Width of the keys column.
const KEYS_WIDTH: usize = 16;

/// The overlay's sections for `app`'s screen, or for its dialog while that is open: a
/// title and its bindings each.
pub fn sections(app: &App) -> Vec<(&'static str, Vec<Binding>)> {
    let view = app.screen.view();
    if let Some((name, dialog)) = view.dialog()
        && view.dialog_open(app)
    {
        return vec![(name, dialog.to_vec()), ("Anywhere", ANYWHERE.to_vec())];
    }
    let everywhere: Vec<Binding> = GLOBAL.iter().chain(ANYWHERE).copied().collect();
    vec![
        (app.screen.title(), app.screen.view().bindings().to_vec()),
        ("Every screen", everywhere),
        ("Typing a value or a path", TYPING.to_vec()),
    ]
}

/// Draws the overlay over `area`.
pub fn render(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.theme();
    let mut lines = Vec::new();
    for (title, bindings) in sections(app) {
        if bindings.is_empty() {
            continue;
        }
        lines.push(Line::styled(format!(" {title}"), theme.title()));
        for binding in bindings {
            lines.push(Line::from(vec![
                Span::styled(format!("  {:<KEYS_WIDTH$} ", binding.label()), theme.key()),
                Span::raw(binding.what),
            ]));
        }
    }
    let height = (lines.len() as u16 + 2).min(area.height);
    let width = 60.min(area.width);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    frame.render_widget(Clear, popup);
    frame.render_widget(
        Paragraph::new(lines).block(
            Block::bordered()
                .border_style(theme.title())
                .title(Span::styled(" Keys (Esc closes) ", theme.title())),
        ),
        popup,
    );
}
