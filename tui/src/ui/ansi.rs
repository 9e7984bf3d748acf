//! A terminal backend that writes the 16 ANSI colours as the classic SGR codes (30–37,
//! 90–97 and their backgrounds), which every colour terminal understands.
//!
//! crossterm writes even the 16 named colours in the 256-colour form (`38;5;6` for cyan),
//! which a 16-colour terminal (a plain console, an old SSH client) may not parse. This
//! backend draws the cells itself and hands everything else (cursor, clearing, size) to
//! ratatui's crossterm backend.

use std::io::{self, Write};

use ratatui::backend::{Backend, ClearType, CrosstermBackend, WindowSize};
use ratatui::buffer::Cell;
use ratatui::layout::{Position, Size};
use ratatui::style::{Color, Modifier};

/// The crossterm backend with 16-colour SGR output.
pub struct Ansi16Backend<W: Write> {
    inner: CrosstermBackend<W>,
}

impl<W: Write> Ansi16Backend<W> {
    /// A backend writing to `writer`.
    pub fn new(writer: W) -> Self {
        Self {
            inner: CrosstermBackend::new(writer),
        }
    }
}

/// The SGR parameter of a colour: `base` is 30 for the foreground, 40 for the background.
fn colour_code(colour: Color, base: u8) -> String {
    let bright = base + 60;
    match colour {
        Color::Reset => format!("{}", base + 9),
        Color::Black => format!("{base}"),
        Color::Red => format!("{}", base + 1),
        Color::Green => format!("{}", base + 2),
        Color::Yellow => format!("{}", base + 3),
        Color::Blue => format!("{}", base + 4),
        Color::Magenta => format!("{}", base + 5),
        Color::Cyan => format!("{}", base + 6),
        Color::Gray => format!("{}", base + 7),
        Color::DarkGray => format!("{bright}"),
        Color::LightRed => format!("{}", bright + 1),
        Color::LightGreen => format!("{}", bright + 2),
        Color::LightYellow => format!("{}", bright + 3),
        Color::LightBlue => format!("{}", bright + 4),
        Color::LightMagenta => format!("{}", bright + 5),
        Color::LightCyan => format!("{}", bright + 6),
        Color::White => format!("{}", bright + 7),
        // Never used by the UI's theme; written in the only form they have.
        Color::Indexed(i) => format!("{};5;{i}", base + 8),
        Color::Rgb(r, g, b) => format!("{};2;{r};{g};{b}", base + 8),
    }
}

/// The full SGR sequence for a cell's style, starting from a reset.
pub fn sgr(fg: Color, bg: Color, modifier: Modifier) -> String {
    let mut codes = vec!["0".to_string()];
    for (flag, code) in [
        (Modifier::BOLD, "1"),
        (Modifier::DIM, "2"),
        (Modifier::ITALIC, "3"),
        (Modifier::UNDERLINED, "4"),
        (Modifier::SLOW_BLINK, "5"),
        (Modifier::RAPID_BLINK, "6"),
        (Modifier::REVERSED, "7"),
        (Modifier::HIDDEN, "8"),
        (Modifier::CROSSED_OUT, "9"),
    ] {
        if modifier.contains(flag) {
            codes.push(code.to_string());
        }
    }
    if fg != Color::Reset {
        codes.push(colour_code(fg, 30));
    }
    if bg != Color::Reset {
        codes.push(colour_code(bg, 40));
    }
    format!("\x1b[{}m", codes.join(";"))
}

impl<W: Write> Backend for Ansi16Backend<W> {
    type Error = io::Error;

    fn draw<'a, I>(&mut self, content: I) -> io::Result<()>
    where
        I: Iterator<Item = (u16, u16, &'a Cell)>,
    {
        let mut style = (Color::Reset, Color::Reset, Modifier::empty());
        let mut last: Option<(u16, u16)> = None;
        for (x, y, cell) in content {
            if last != Some((x.wrapping_sub(1), y)) {
                write!(self.inner, "\x1b[{};{}H", y + 1, x + 1)?;
            }
            last = Some((x, y));
            let wanted = (cell.fg, cell.bg, cell.modifier);
            if wanted != style {
                self.inner
                    .write_all(sgr(cell.fg, cell.bg, cell.modifier).as_bytes())?;
                style = wanted;
            }
            self.inner.write_all(cell.symbol().as_bytes())?;
        }
        self.inner.write_all(b"\x1b[0m")
    }

    fn hide_cursor(&mut self) -> io::Result<()> {
        self.inner.hide_cursor()
    }

    fn show_cursor(&mut self) -> io::Result<()> {
        self.inner.show_cursor()
    }

    fn get_cursor_position(&mut self) -> io::Result<Position> {
        self.inner.get_cursor_position()
    }

    fn set_cursor_position<P: Into<Position>>(&mut self, position: P) -> io::Result<()> {
        self.inner.set_cursor_position(position)
    }

    fn clear(&mut self) -> io::Result<()> {
        self.inner.clear()
    }

    fn clear_region(&mut self, clear_type: ClearType) -> io::Result<()> {
        self.inner.clear_region(clear_type)
    }

    fn size(&self) -> io::Result<Size> {
        self.inner.size()
    }

    fn window_size(&mut self) -> io::Result<WindowSize> {
        self.inner.window_size()
    }

    fn flush(&mut self) -> io::Result<()> {
        Backend::flush(&mut self.inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_colours_use_the_16_colour_codes() {
        assert_eq!(
            sgr(Color::Cyan, Color::Reset, Modifier::BOLD),
            "\x1b[0;1;36m"
        );
        assert_eq!(
            sgr(Color::DarkGray, Color::Red, Modifier::empty()),
            "\x1b[0;90;41m"
        );
        assert_eq!(
            sgr(Color::Reset, Color::Reset, Modifier::REVERSED),
            "\x1b[0;7m"
        );
        assert_eq!(
            sgr(Color::LightBlue, Color::Reset, Modifier::empty()),
            "\x1b[0;94m"
        );
    }

    #[test]
    fn a_drawn_row_has_no_256_colour_codes() {
        let mut out = Vec::new();
        let mut cells = [Cell::new("a"), Cell::new("b"), Cell::new("c")];
        cells[1].set_fg(Color::Yellow);
        cells[2].set_fg(Color::Yellow);
        Ansi16Backend::new(&mut out)
            .draw(cells.iter().enumerate().map(|(x, c)| (x as u16, 2, c)))
            .unwrap();
        let written = String::from_utf8(out).unwrap();
        assert_eq!(written, "\x1b[3;1Ha\x1b[0;33mbc\x1b[0m");
    }
}
