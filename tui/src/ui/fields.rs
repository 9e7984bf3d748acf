//! The parameter forms of the Vehicle and Road screens: which keys they show, in which
//! display unit, and how typed text becomes a checked parameter set. The rules and their
//! messages are the core's (`Parameters::set_from_text`); this module only converts units.

use std::fmt::Write as _;

use halfcar_core::Parameters;
use halfcar_core::params::{PARAMETERS, ParameterSpec, RoadSource, Rule, Value, spec};
use ratatui::Frame;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

use super::plot::csv_field;
use super::{App, Editor, Effect, Screen};

/// One row of a form: a parameter key and its display unit, SI = display·10^exponent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// The parameter key.
    pub key: &'static str,
    /// Display unit.
    pub unit: &'static str,
    /// Power of ten from the display unit to SI (3 for kN/m).
    pub exponent: i32,
}

impl Field {
    const fn si(key: &'static str, unit: &'static str) -> Self {
        Self {
            key,
            unit,
            exponent: 0,
        }
    }

    /// The vocabulary entry.
    pub fn spec(&self) -> &'static ParameterSpec {
        spec(self.key).expect("form fields are vocabulary keys")
    }

    /// Whether the value is one word of a list (cycled, not typed).
    pub fn is_choice(&self) -> bool {
        matches!(self.spec().rule, Rule::OneOf(_))
    }

    /// The current value in the display unit, as the form shows it.
    pub fn display_value(&self, params: &Parameters) -> String {
        match self.spec().get(params) {
            Value::Real(x) => format!("{}", x / 10f64.powi(self.exponent)),
            Value::Integer(i) => i.to_string(),
            Value::Text(t) => t,
        }
    }
}

/// The Vehicle form: every vehicle parameter of MODEL.md §3, stiffness in kN/m.
pub fn vehicle_fields() -> Vec<Field> {
    PARAMETERS
        .iter()
        .filter(|p| p.is_vehicle())
        .map(|p| match p.unit {
            "N/m" => Field {
                key: p.key,
                unit: "kN/m",
                exponent: 3,
            },
            "N.s/m" => Field::si(p.key, "N·s/m"),
            "kg.m2" => Field::si(p.key, "kg·m²"),
            unit => Field::si(p.key, unit),
        })
        .collect()
}

/// The Road form: the source, the parameters that source uses, and the speed.
pub fn road_fields(params: &Parameters) -> Vec<Field> {
    // The file is always offered, so that it can be set before choosing the profile source.
    let mut keys = vec![
        Field::si("road.source", ""),
        Field::si("road.profileFile", ""),
    ];
    let random = [
        Field::si("road.length", "m"),
        Field::si("road.harmonics", ""),
        Field::si("road.seed", ""),
    ];
    match params.road.source {
        RoadSource::Gillespie => {
            keys.push(Field::si("road.G0", "m/cycle"));
            keys.push(Field::si("road.nu0", "cycles/m"));
            keys.extend(random);
        }
        RoadSource::Iso8608 => {
            keys.push(Field::si("road.isoClass", ""));
            keys.extend(random);
        }
        RoadSource::Profile | RoadSource::External => {}
        RoadSource::Bump | RoadSource::Pothole => {
            keys.push(Field::si("road.eventHeight", "m"));
            keys.push(Field::si("road.eventLength", "m"));
            keys.push(Field::si("road.eventPosition", "m"));
            keys.push(Field::si("road.eventShape", ""));
        }
        RoadSource::Step => {
            keys.push(Field::si("road.eventHeight", "m"));
            keys.push(Field::si("road.eventLength", "m"));
            keys.push(Field::si("road.eventPosition", "m"));
        }
    }
    keys.push(Field::si("road.speed", "m/s"));
    keys
}

/// `params` with `field` set from `text` (in the display unit), or the core's reason why not.
pub fn candidate(params: &Parameters, field: &Field, text: &str) -> Result<Parameters, String> {
    let text = text.trim();
    let mut next = params.clone();
    let si_text = match field.spec().rule {
        Rule::Positive | Rule::NonNegative | Rule::Finite if field.exponent != 0 => {
            match text.parse::<f64>() {
                // Shifting the decimal point in the text keeps 1.1 kN/m exactly 1100 N/m.
                Ok(_) if !text.contains(['e', 'E']) => format!("{text}e{}", field.exponent),
                Ok(v) => format!("{}", v * 10f64.powi(field.exponent)),
                Err(_) => text.to_string(),
            }
        }
        _ => text.to_string(),
    };
    next.set_from_text(field.key, &si_text)
        .map_err(|e| e.to_string())?;
    Ok(next)
}

/// The fields and their values as CSV.
pub fn csv(params: &Parameters, fields: &[Field]) -> String {
    let mut out = String::from("key,symbol,description,value,unit,si_value,si_unit\n");
    for f in fields {
        let spec = f.spec();
        let si = match spec.get(params) {
            Value::Real(x) => format!("{x}"),
            Value::Integer(i) => i.to_string(),
            Value::Text(t) => t,
        };
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{}",
            f.key,
            csv_field(spec.symbol),
            csv_field(spec.description),
            csv_field(&f.display_value(params)),
            f.unit,
            csv_field(&si),
            spec.unit
        );
    }
    out
}

/// Footer keys of a form.
pub fn hints(road: bool) -> Vec<(&'static str, &'static str)> {
    let mut hints = vec![("jk", "move"), ("Enter", "edit"), ("hl", "choose")];
    if road {
        hints.push(("r", "seed"));
    }
    hints.push(("s/o", "save/open"));
    hints
}

impl App {
    fn form(&self) -> (Vec<Field>, usize) {
        match self.screen {
            Screen::Road => (road_fields(&self.params), self.road_cursor),
            _ => (vehicle_fields(), self.vehicle_cursor),
        }
    }

    fn set_cursor(&mut self, cursor: usize) {
        match self.screen {
            Screen::Road => self.road_cursor = cursor,
            _ => self.vehicle_cursor = cursor,
        }
    }

    /// Keys of the Vehicle and Road forms when no field is being edited.
    pub(super) fn form_key(&mut self, key: KeyEvent) -> Option<Effect> {
        let (fields, cursor) = self.form();
        let cursor = cursor.min(fields.len() - 1);
        let field = fields[cursor];
        match key.code {
            KeyCode::Down | KeyCode::Char('j') => self.set_cursor((cursor + 1) % fields.len()),
            KeyCode::Up | KeyCode::Char('k') => {
                self.set_cursor((cursor + fields.len() - 1) % fields.len());
            }
            KeyCode::Home | KeyCode::Char('g') => self.set_cursor(0),
            KeyCode::End | KeyCode::Char('G') => self.set_cursor(fields.len() - 1),
            KeyCode::Enter | KeyCode::Char(' ' | 'l') | KeyCode::Right if field.is_choice() => {
                return self.cycle(&field, true);
            }
            KeyCode::Char('h') | KeyCode::Left if field.is_choice() => {
                return self.cycle(&field, false);
            }
            KeyCode::Enter => {
                let mut editor = Editor::new(field, &self.params);
                editor.validate(&self.params);
                self.editor = Some(editor);
            }
            _ => {}
        }
        None
    }

    /// Moves a choice field to the next (`forward`) or previous word and applies it.
    fn cycle(&mut self, field: &Field, forward: bool) -> Option<Effect> {
        let Rule::OneOf(words) = field.spec().rule else {
            return None;
        };
        let current = field.display_value(&self.params);
        let at = words.iter().position(|w| *w == current).unwrap_or(0);
        let n = words.len();
        let step = if forward { 1 } else { n - 1 };
        let mut next = words[(at + step) % n];
        if field.key == "road.source"
            && next == "profile"
            && self.params.road.profile_file.is_empty()
        {
            // A profile needs its file: skip it until road.profileFile is set.
            next = words[(at + 2 * step) % n];
        }
        match candidate(&self.params, field, next) {
            Ok(c) => self.apply_field(field, c),
            Err(e) => {
                self.info(e, super::StatusKind::Error);
                None
            }
        }
    }

    /// Applies a form edit and, when it went through, says so.
    fn apply_field(&mut self, field: &Field, candidate: Parameters) -> Option<Effect> {
        let effect = self.apply(candidate);
        // A successful commit clears the status; a refusal or a pending read sets it.
        if effect.is_none() && self.status.is_none() {
            self.info(
                format!(
                    "applied {} = {} {}",
                    field.key,
                    field.display_value(&self.params),
                    field.unit
                )
                .trim_end()
                .to_string(),
                super::StatusKind::Ok,
            );
        }
        effect
    }

    /// Keys while a field is being edited.
    pub(super) fn edit_key(&mut self, key: KeyEvent) -> Option<Effect> {
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        let editor = self.editor.as_mut().expect("editing");
        match key.code {
            KeyCode::Esc => {
                self.editor = None;
                return None;
            }
            KeyCode::Enter => {
                if editor.error.is_some() {
                    // Never applied; the reason is already on screen.
                    return None;
                }
                let editor = self.editor.take().expect("editing");
                match candidate(&self.params, &editor.field, &editor.buffer) {
                    Ok(c) => return self.apply_field(&editor.field, c),
                    Err(e) => self.info(e, super::StatusKind::Error),
                }
                return None;
            }
            KeyCode::Backspace => {
                editor.buffer.pop();
            }
            KeyCode::Char('u') if ctrl => editor.buffer.clear(),
            KeyCode::Char(c) if !ctrl => editor.buffer.push(c),
            _ => return None,
        }
        editor.validate(&self.params);
        None
    }
}

/// Draws a form: one row per field, the edited one with its text and, when bad, its reason.
pub fn render_form(
    app: &App,
    frame: &mut Frame,
    area: Rect,
    title: &str,
    fields: &[Field],
    cursor: usize,
    extra: Vec<Line<'static>>,
) {
    let theme = app.theme();
    let editing = app.editor.as_ref().filter(|e| fields.contains(&e.field));
    let bad = editing.and_then(|e| e.error.clone());
    let mut block = Block::bordered()
        .title(Span::styled(format!(" {title} "), theme.title()))
        .border_style(if bad.is_some() {
            theme.error()
        } else {
            theme.dim()
        });
    if let Some(reason) = &bad {
        block = block.title_bottom(Span::styled(format!(" {reason} "), theme.error()));
    }
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let wide = inner.width >= 100;
    let road = fields.first().is_some_and(|f| f.key.starts_with("road."));
    let (name_width, value_width) = match (road, wide) {
        (true, _) => (14, 13),
        (false, true) => (52, 14),
        (false, false) => (30, 10),
    };
    let mut lines = Vec::new();
    for (i, field) in fields.iter().enumerate() {
        let spec = field.spec();
        let selected = i == cursor;
        let (value, value_style) = match editing {
            Some(e) if e.field == *field => (
                format!("{}█", e.buffer),
                if e.error.is_some() {
                    theme.error()
                } else {
                    theme.ok()
                },
            ),
            _ => (field.display_value(&app.params), theme.text()),
        };
        let value = if field.is_choice() {
            format!("‹ {value} ›")
        } else {
            value
        };
        let name = if field.key.starts_with("road.") {
            field.key.trim_start_matches("road.").to_string()
        } else {
            spec.description.to_string()
        };
        let name: String = name.chars().take(name_width).collect();
        let symbol = if spec.symbol == "-" { "" } else { spec.symbol };
        let mut spans = vec![
            Span::styled(format!(" {symbol:<5}"), theme.title()),
            Span::raw(format!("{name:<name_width$}")),
            Span::styled(format!("{value:>value_width$}"), value_style),
            Span::styled(format!(" {:<8}", field.unit), theme.dim()),
        ];
        if !road {
            spans.push(Span::styled(field.key, theme.dim()));
        }
        let mut line = Line::from(spans);
        if selected && editing.is_none() {
            line = line.style(theme.selected());
        }
        lines.push(line);
    }
    if let Some(field) = fields.get(cursor)
        && field.key.starts_with("road.")
    {
        lines.push(Line::styled(
            format!(" {}", field.spec().description),
            theme.dim(),
        ));
    }
    lines.extend(extra);
    frame.render_widget(Paragraph::new(lines), inner);
}
