//! Colours and text styles: the 16 ANSI colours only (truecolor is often not forwarded over
//! SSH), and no colour at all under `NO_COLOR` / `--no-color`, where selection and errors
//! are still told apart by reverse video and bold.

use ratatui::style::{Color, Modifier, Style};

/// The styles the screens use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    /// Whether colours may be used.
    pub color: bool,
}

/// Colours of the chart series, in order; each also has an ASCII symbol.
const SERIES: [Color; 6] = [
    Color::Cyan,
    Color::Yellow,
    Color::Magenta,
    Color::Green,
    Color::LightRed,
    Color::LightBlue,
];

/// Symbols of the chart series when drawing without Braille.
pub const SERIES_SYMBOLS: [char; 6] = ['*', '+', 'o', 'x', '#', '%'];

impl Theme {
    fn fg(self, color: Color) -> Style {
        if self.color {
            Style::new().fg(color)
        } else {
            Style::new()
        }
    }

    /// Plain text.
    pub fn text(self) -> Style {
        Style::new()
    }

    /// Secondary text: units, gridlines, hints.
    pub fn dim(self) -> Style {
        self.fg(Color::DarkGray)
    }

    /// A heading or a selected tab.
    pub fn title(self) -> Style {
        self.fg(Color::Cyan).add_modifier(Modifier::BOLD)
    }

    /// A key name in the footer and the help.
    pub fn key(self) -> Style {
        self.fg(Color::Yellow).add_modifier(Modifier::BOLD)
    }

    /// The selected row of a list or form.
    pub fn selected(self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED)
    }

    /// An error: a rejected value, a file that could not be read.
    pub fn error(self) -> Style {
        self.fg(Color::Red).add_modifier(Modifier::BOLD)
    }

    /// A confirmation: a file written.
    pub fn ok(self) -> Style {
        self.fg(Color::Green)
    }

    /// A marker on a chart (natural frequencies, comfort thresholds, band limits).
    pub fn marker(self) -> Style {
        self.fg(Color::Yellow)
    }

    /// A pinned baseline's lines on a chart and its columns in a table: dimmer than
    /// any current line (without colour, charts mark it with a dot of its own).
    pub fn baseline(self) -> Style {
        self.fg(Color::DarkGray)
    }

    /// The colour of chart series number `index`.
    pub fn series(self, index: usize) -> Style {
        self.fg(SERIES[index % SERIES.len()])
    }
}

/// The RGB colour an SVG export uses for series `index` (the 16-colour palette's hues).
pub fn series_rgb(index: usize) -> (u8, u8, u8) {
    [
        (0, 150, 170),
        (200, 150, 0),
        (170, 0, 170),
        (0, 150, 0),
        (220, 50, 50),
        (60, 90, 220),
    ][index % SERIES.len()]
}
