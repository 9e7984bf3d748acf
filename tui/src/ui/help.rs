//! The `?` overlay: every key of every screen.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

use super::App;

/// Every key, as (keys, what they do).
pub const KEYS: [(&str, &str); 19] = [
    ("1-6 Tab S-Tab", "switch screen"),
    ("↑↓ jk", "move in a list or form"),
    ("Enter", "edit the field / apply the edit"),
    ("Esc", "cancel the edit, close a dialog"),
    ("←→ hl Space", "choose a word (road source, class)"),
    ("Ctrl-U Bksp", "clear / delete while typing"),
    ("r", "new road seed"),
    ("s / o", "save / open parameters (TOML)"),
    ("e", "export screen: CSV data, SVG chart"),
    ("Space", "Time, Frequency: show a signal"),
    ("i", "Frequency: road / front / rear input"),
    ("+ - 0", "Time: zoom in, out, whole run"),
    ("←→ hl", "Time: pan when zoomed"),
    ("a", "Modes: animate the mode shape"),
    ("?", "this help"),
    ("q Ctrl-C", "quit"),
    ("--params F", "start from a parameter file"),
    ("--no-color", "no colours (also NO_COLOR)"),
    ("--ascii --mouse", "charts without Braille; mouse"),
];

/// Draws the overlay over `area`.
pub fn render(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.theme();
    let height = (KEYS.len() as u16 + 2).min(area.height);
    let width = 58.min(area.width);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    let lines: Vec<Line> = KEYS
        .iter()
        .map(|(keys, what)| {
            Line::from(vec![
                Span::styled(format!(" {keys:<16}"), theme.key()),
                Span::raw(*what),
            ])
        })
        .collect();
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
