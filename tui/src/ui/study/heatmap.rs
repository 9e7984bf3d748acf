//! A heat map widget: a grid of values, one cell per design of a two-key study, the first
//! key along x and the second up y. With colour the cells are coloured backgrounds of the
//! 16 ANSI colours; without colour (`NO_COLOR`, `--no-color`) or under `--ascii` they are
//! shade characters, so the map reads the same in a plain terminal and in a snapshot.
//! Below the map a legend gives the value of each shade.
//!
//! The grid is stretched or thinned to the area: each screen cell shows the design under
//! its centre, and the marks (cursor, current design) are drawn last, so that they show
//! even when their row or column was thinned away. The widget only draws given numbers.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Widget};

use super::super::Theme;

/// Backgrounds from low to high value, on the 16 ANSI colours.
const COLOURS: [Color; 6] = [
    Color::Blue,
    Color::Cyan,
    Color::Green,
    Color::Yellow,
    Color::LightRed,
    Color::Magenta,
];
/// Shades from low to high value without colour.
const SHADES: [char; 5] = ['·', '░', '▒', '▓', '█'];
/// Shades from low to high value in plain ASCII.
const ASCII_SHADES: [char; 8] = ['.', ':', '-', '=', '+', '*', '#', '%'];

/// The marks over the cells: (Unicode, ASCII).
const CURSOR: (char, char) = ('▣', 'O');
const CURRENT: (char, char) = ('◆', '@');
const BREAKS: (char, char) = ('×', 'x');

/// A heat map of `columns` × `rows` values.
pub struct HeatMap<'a> {
    /// Title on the border.
    pub title: String,
    /// The value of design `column * rows + row` (row 0 at the bottom) and whether it
    /// breaks the limit; None for a design not yet done or without the metric. Only the
    /// designs under a screen cell are asked for, so a map of any size draws in the time
    /// of its screen cells.
    pub cell: &'a dyn Fn(usize) -> Option<(f64, bool)>,
    /// The smallest and largest value of every design, which the shades span.
    pub bounds: Option<(f64, f64)>,
    /// Number of values of the first key.
    pub columns: usize,
    /// Number of values of the second key.
    pub rows: usize,
    /// Labels of the first key's first and last value, and its name.
    pub x_labels: (String, String, String),
    /// Labels of the second key's first and last value, and its name.
    pub y_labels: (String, String, String),
    /// The unit of the values, for the legend.
    pub unit: String,
    /// The cursor cell (column, row).
    pub cursor: (usize, usize),
    /// The design in force, when the study holds it.
    pub current: Option<(usize, usize)>,
    /// Styles.
    pub theme: Theme,
    /// Plain ASCII characters.
    pub ascii: bool,
}

impl HeatMap<'_> {
    fn levels(&self) -> usize {
        if self.ascii {
            ASCII_SHADES.len()
        } else if self.theme.color {
            COLOURS.len()
        } else {
            SHADES.len()
        }
    }

    /// The shade index of a value: equal bins from the smallest to the largest value.
    fn level(&self, value: f64, (lo, hi): (f64, f64)) -> usize {
        let n = self.levels();
        if hi <= lo {
            return 0;
        }
        (((value - lo) / (hi - lo) * n as f64) as usize).min(n - 1)
    }

    fn shade(&self, level: usize) -> (char, Style) {
        // `--ascii` asks for characters that read anywhere (a log, a mail), so it wins over
        // colour, as NO_COLOR does.
        if self.ascii {
            (ASCII_SHADES[level], Style::new())
        } else if self.theme.color {
            (' ', Style::new().bg(COLOURS[level]).fg(Color::Black))
        } else {
            (SHADES[level], Style::new())
        }
    }

    fn mark(&self, mark: (char, char)) -> char {
        if self.ascii { mark.1 } else { mark.0 }
    }

    /// The keys' first and last values beside and below the map, what the marks mean,
    /// and the legend of the shades.
    fn render_labels(
        &self,
        inner: Rect,
        canvas: Rect,
        bounds: Option<(f64, f64)>,
        buf: &mut Buffer,
    ) {
        // The second key's first and last value beside the map, the first key's below.
        buf.set_string(inner.x, canvas.y, &self.y_labels.1, self.theme.dim());
        buf.set_string(
            inner.x,
            canvas.bottom() - 1,
            &self.y_labels.0,
            self.theme.dim(),
        );
        let below = canvas.bottom();
        buf.set_string(canvas.x, below, &self.x_labels.0, self.theme.dim());
        let last = &self.x_labels.1;
        let last_x = canvas.right().saturating_sub(last.chars().count() as u16);
        buf.set_string(last_x, below, last, self.theme.dim());
        // Between the first key's first and last value: what the marks mean.
        let marks: Vec<Span> = [
            (BREAKS, "> limit"),
            (CURRENT, "current"),
            (CURSOR, "cursor"),
        ]
        .into_iter()
        .map(|(mark, meaning)| {
            Span::styled(format!("{} {meaning}  ", self.mark(mark)), self.theme.dim())
        })
        .collect();
        let marks = Line::from(marks);
        let marks_x = canvas.x + self.x_labels.0.chars().count() as u16 + 2;
        if marks_x + marks.width() as u16 <= last_x {
            buf.set_line(marks_x, below, &marks, last_x - marks_x);
        }
        // The legend: the value range over the shades, then the keys where they fit.
        let mut legend = Vec::new();
        if let Some((lo, hi)) = bounds {
            legend.push(Span::styled(format!("{} ", short(lo)), self.theme.text()));
            for level in 0..self.levels() {
                let (symbol, style) = self.shade(level);
                legend.push(Span::styled(symbol.to_string(), style));
            }
            legend.push(Span::styled(
                format!(" {} {}", short(hi), self.unit),
                self.theme.text(),
            ));
        }
        let names = format!("   x {}  y {}", self.x_labels.2, self.y_labels.2);
        if Line::from(legend.clone()).width() + names.chars().count() <= usize::from(inner.width) {
            legend.push(Span::styled(names, self.theme.dim()));
        }
        buf.set_line(inner.x, below + 1, &Line::from(legend), inner.width);
    }
}

/// The width of the second key's labels left of the map, with a space.
pub fn label_width(y_labels: &(String, String, String)) -> u16 {
    y_labels.0.chars().count().max(y_labels.1.chars().count()) as u16 + 1
}

/// The cells of the map inside the border: right of the labels, above the x labels and
/// the legend. None when the area is too small to draw a map.
fn canvas(inner: Rect, label_width: u16) -> Option<Rect> {
    let canvas = Rect {
        x: inner.x + label_width,
        y: inner.y,
        width: inner.width.saturating_sub(label_width),
        height: inner.height.saturating_sub(2),
    };
    (canvas.width >= 4 && canvas.height >= 2).then_some(canvas)
}

/// The design (column, row) drawn at screen position `(x, y)` by a map of `columns` ×
/// `rows` in `area` (its border included), when the position is on the map.
pub fn cell_at(
    area: Rect,
    label_width: u16,
    (columns, rows): (usize, usize),
    (x, y): (u16, u16),
) -> Option<(usize, usize)> {
    let canvas = canvas(Block::bordered().inner(area), label_width)?;
    if columns == 0 || rows == 0 || !canvas.contains(ratatui::layout::Position { x, y }) {
        return None;
    }
    let (w, h) = (usize::from(canvas.width), usize::from(canvas.height));
    let (cx, cy) = (usize::from(x - canvas.x), usize::from(y - canvas.y));
    Some((design_at(cx, w, columns), design_at(h - 1 - cy, h, rows)))
}

/// Screen cells `0..cells` over `n` designs: the design under cell `c`'s centre.
fn design_at(c: usize, cells: usize, n: usize) -> usize {
    ((2 * c + 1) * n / (2 * cells)).min(n - 1)
}

/// The screen cell that shows design `i` of `n` across `cells`.
fn cell_of(i: usize, cells: usize, n: usize) -> usize {
    ((2 * i + 1) * cells / (2 * n)).min(cells - 1)
}

impl Widget for HeatMap<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let theme = self.theme;
        let block = Block::bordered()
            .border_style(theme.dim())
            .title(Span::styled(format!(" {} ", self.title), theme.title()));
        let inner = block.inner(area);
        block.render(area, buf);
        if self.columns == 0 || self.rows == 0 {
            return;
        }
        let Some(canvas) = canvas(inner, label_width(&self.y_labels)) else {
            return;
        };
        let (w, h) = (usize::from(canvas.width), usize::from(canvas.height));
        let bounds = self.bounds;
        let index = |column: usize, row: usize| column * self.rows + row;
        for cy in 0..h {
            // Screen rows go down, the second key goes up.
            let row = design_at(h - 1 - cy, h, self.rows);
            for cx in 0..w {
                let column = design_at(cx, w, self.columns);
                let i = index(column, row);
                let cell = &mut buf[(canvas.x + cx as u16, canvas.y + cy as u16)];
                match ((self.cell)(i), bounds) {
                    (Some((v, broken)), Some(b)) => {
                        let (symbol, style) = self.shade(self.level(v, b));
                        // A cell breaking the limit shows its mark at its centre.
                        let centre = cell_of(column, w, self.columns) == cx
                            && cell_of(row, h, self.rows) == h - 1 - cy;
                        let symbol = if centre && broken {
                            self.mark(BREAKS)
                        } else {
                            symbol
                        };
                        cell.set_char(symbol).set_style(style);
                    }
                    _ => {
                        cell.set_char(' ').set_style(Style::new());
                    }
                }
            }
        }
        let mut put = |at: (usize, usize), mark: (char, char), style: Style| {
            if at.0 < self.columns && at.1 < self.rows {
                let cx = cell_of(at.0, w, self.columns) as u16;
                let cy = (h - 1 - cell_of(at.1, h, self.rows)) as u16;
                buf[(canvas.x + cx, canvas.y + cy)]
                    .set_char(self.mark(mark))
                    .set_style(style);
            }
        };
        if let Some(current) = self.current {
            put(current, CURRENT, theme.title());
        }
        put(self.cursor, CURSOR, theme.selected());
        self.render_labels(inner, canvas, bounds, buf);
    }
}

/// A value in four significant digits (whole numbers as they are), for labels.
pub fn short(value: f64) -> String {
    // Whole numbers (most ranges of stiffness, damping, mass) without a decimal point.
    if !value.is_finite() || (value.fract() == 0.0 && value.abs() < 1e6) {
        return format!("{value}");
    }
    let digits = (3 - value.abs().log10().floor() as i32).clamp(0, 6) as usize;
    format!("{value:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_design_has_a_cell_and_every_cell_a_design() {
        for n in [1, 2, 7, 25, 40] {
            for cells in [1, 3, 12, 25, 75] {
                for c in 0..cells {
                    assert!(design_at(c, cells, n) < n);
                }
                for i in 0..n {
                    let c = cell_of(i, cells, n);
                    assert!(c < cells);
                    // Where there are more cells than designs, the cell shows that design.
                    if cells >= n {
                        assert_eq!(design_at(c, cells, n), i, "n {n} cells {cells} i {i}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_extremes_take_the_first_and_last_shade() {
        let map = HeatMap {
            title: String::new(),
            cell: &|_| None,
            bounds: Some((1.0, 3.0)),
            columns: 2,
            rows: 2,
            x_labels: Default::default(),
            y_labels: Default::default(),
            unit: String::new(),
            cursor: (0, 0),
            current: None,
            theme: Theme { color: false },
            ascii: true,
        };
        let b = map.bounds.unwrap();
        assert_eq!(map.level(1.0, b), 0);
        assert_eq!(map.level(3.0, b), ASCII_SHADES.len() - 1);
        assert_eq!(short(0.61234), "0.6123");
        assert_eq!(short(1234.4), "1234");
    }
}
