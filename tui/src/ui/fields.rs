//! The parameter forms of the Vehicle and Road screens: which keys they show, in which
//! display unit (the core vocabulary's `parameter_unit`), and how typed text becomes a checked parameter set. The rules and their
//! messages are the core's (`Parameters::set_from_text`); this module only converts units.

use std::fmt::Write as _;

use halfcar_core::Parameters;
use halfcar_core::params::{PARAMETERS, ParameterSpec, RoadSource, Rule, Value, spec};
use halfcar_core::vocabulary::parameter_unit;
use ratatui::Frame;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph};

use super::bindings::Action;
use super::editor::{MAX_FIELD_CHARS, too_long};
use super::plot::csv_field;
use super::{App, Editor, Effect, Outcome};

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
    /// The field of `key`, in the unit the core's vocabulary shows parameters in
    /// (`parameter_unit`). The form shifts the decimal point of the typed text (so that
    /// 1.1 kN/m is exactly 1100 N/m), which needs the factor as a power of ten.
    fn of(key: &'static str) -> Self {
        let si = spec(key).expect("form fields are vocabulary keys").unit;
        let unit = parameter_unit(si);
        // The factors of the vocabulary are powers of ten; a test checks the round trip.
        let exponent = -unit.factor.log10().round() as i32;
        Self {
            key,
            unit: unit.symbol,
            exponent,
        }
    }

    /// The vocabulary entry.
    pub fn spec(&self) -> &'static ParameterSpec {
        spec(self.key).expect("form fields are vocabulary keys")
    }

    /// Whether the value is one word of a list (cycled, not typed).
    pub fn is_choice(&self) -> bool {
        matches!(self.spec().rule, Rule::OneOf(_) | Rule::Boolean)
    }

    /// The words a choice field cycles through.
    pub fn words(&self) -> &'static [&'static str] {
        match self.spec().rule {
            Rule::OneOf(words) => words,
            Rule::Boolean => &["false", "true"],
            _ => &[],
        }
    }

    /// The current value in the display unit, as the form shows it.
    pub fn display_value(&self, params: &Parameters) -> String {
        match self.spec().get(params) {
            Value::Real(x) => format!("{}", x / 10f64.powi(self.exponent)),
            Value::Integer(i) => i.to_string(),
            Value::Text(t) => t,
            Value::Boolean(b) => b.to_string(),
        }
    }
}

/// The Vehicle form: every vehicle parameter of docs/model.md §3, stiffness in kN/m.
pub fn vehicle_fields() -> Vec<Field> {
    form_fields(|key| !key.starts_with("road.") && !key.starts_with("control."))
}

/// The Control group of the Vehicle screen: every `control.*` parameter of docs/model.md §8.
pub fn control_fields() -> Vec<Field> {
    form_fields(|key| key.starts_with("control."))
}

/// Everything the Vehicle screen edits: the vehicle, then the Control group.
pub fn vehicle_screen_fields() -> Vec<Field> {
    let mut fields = vehicle_fields();
    fields.extend(control_fields());
    fields
}

fn form_fields(keep: impl Fn(&str) -> bool) -> Vec<Field> {
    PARAMETERS
        .iter()
        .filter(|p| keep(p.key))
        .map(|p| Field::of(p.key))
        .collect()
}

/// The Road form: the source, the parameters that source uses, and the speed.
pub fn road_fields(params: &Parameters) -> Vec<Field> {
    // The file is always offered, so that it can be set before choosing the profile source.
    let mut keys = vec![Field::of("road.source"), Field::of("road.profileFile")];
    let random = [
        Field::of("road.length"),
        Field::of("road.harmonics"),
        Field::of("road.seed"),
    ];
    match params.road.source {
        RoadSource::Gillespie => {
            keys.push(Field::of("road.G0"));
            keys.push(Field::of("road.nu0"));
            keys.push(Field::of("road.nuMin"));
            keys.extend(random);
        }
        RoadSource::Iso8608 => {
            keys.push(Field::of("road.isoClass"));
            keys.extend(random);
        }
        RoadSource::Profile | RoadSource::External => {}
        RoadSource::Bump | RoadSource::Pothole => {
            keys.push(Field::of("road.eventHeight"));
            keys.push(Field::of("road.eventLength"));
            keys.push(Field::of("road.eventPosition"));
            keys.push(Field::of("road.eventShape"));
        }
        RoadSource::Step => {
            keys.push(Field::of("road.eventHeight"));
            keys.push(Field::of("road.eventLength"));
            keys.push(Field::of("road.eventPosition"));
        }
    }
    keys.push(Field::of("road.speed"));
    keys
}

/// `params` with `field` set from `text` (in the display unit), or the core's reason why not:
/// the value alone, then the whole set (so that `control.minDamping` above
/// `control.maxDamping` is refused with the message that names both).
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
    next.validate().map_err(|e| e.to_string())?;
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
            Value::Boolean(b) => b.to_string(),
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

/// Which of the two forms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FormKind {
    /// The Vehicle screen's (vehicle and Control group).
    Vehicle,
    /// The Road screen's.
    Road,
}

impl App {
    fn form(&self, kind: FormKind) -> (Vec<Field>, usize) {
        match kind {
            FormKind::Road => (road_fields(&self.params), self.road_cursor),
            FormKind::Vehicle => (vehicle_screen_fields(), self.vehicle_cursor),
        }
    }

    fn set_cursor(&mut self, kind: FormKind, cursor: usize) {
        match kind {
            FormKind::Road => self.road_cursor = cursor,
            FormKind::Vehicle => self.vehicle_cursor = cursor,
        }
    }

    /// The actions of a form ([`super::bindings::FORM`]) when no field is being edited.
    pub(super) fn form_action(&mut self, kind: FormKind, action: Action) -> Outcome {
        let (fields, cursor) = self.form(kind);
        let cursor = cursor.min(fields.len() - 1);
        let field = fields[cursor];
        let n = fields.len();
        match action {
            Action::Down => self.set_cursor(kind, (cursor + 1) % n),
            Action::Up => self.set_cursor(kind, (cursor + n - 1) % n),
            Action::First => self.set_cursor(kind, 0),
            Action::Last => self.set_cursor(kind, n - 1),
            Action::Activate | Action::ChooseNext if field.is_choice() => {
                return Outcome::Consumed(self.cycle(&field, true));
            }
            Action::ChoosePrevious if field.is_choice() => {
                return Outcome::Consumed(self.cycle(&field, false));
            }
            Action::Activate => {
                let mut editor = Editor::new(field, &self.params);
                editor.validate(&self.params);
                self.editor = Some(editor);
            }
            // A word is chosen only on a choice field; elsewhere h and l do nothing.
            Action::ChooseNext | Action::ChoosePrevious => {}
            _ => return Outcome::Ignored,
        }
        Outcome::DONE
    }

    /// Moves a choice field to the next (`forward`) or previous word and applies it.
    fn cycle(&mut self, field: &Field, forward: bool) -> Option<Effect> {
        let words = field.words();
        if words.is_empty() {
            return None;
        }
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
        let done = format!(
            "applied {} = {} {}",
            field.key,
            field.display_value(&candidate),
            field.unit
        )
        .trim_end()
        .to_string();
        self.apply(candidate, Some(done))
    }

    /// The actions of [`super::bindings::TYPING`] while a field is being edited.
    pub(super) fn edit_action(&mut self, action: Action, key: KeyEvent) -> Outcome {
        let Some(editor) = self.editor.as_mut() else {
            return Outcome::Ignored;
        };
        match action {
            Action::Cancel => {
                self.editor = None;
                return Outcome::DONE;
            }
            Action::Confirm => {
                if editor.error.is_some() {
                    // Never applied; the reason is already on screen.
                    return Outcome::DONE;
                }
                if self.analysing {
                    // The text stays in the field, to be applied once the last change is in.
                    self.info(App::BUSY, super::StatusKind::Error);
                    return Outcome::DONE;
                }
                let editor = self.editor.take().expect("editing");
                let effect = match candidate(&self.params, &editor.field, &editor.buffer) {
                    Ok(c) => self.apply_field(&editor.field, c),
                    Err(e) => {
                        self.info(e, super::StatusKind::Error);
                        None
                    }
                };
                return Outcome::Consumed(effect);
            }
            Action::DeleteChar => {
                editor.buffer.pop();
            }
            Action::Clear => editor.buffer.clear(),
            Action::Type => {
                let KeyCode::Char(c) = key.code else {
                    return Outcome::DONE;
                };
                if editor.buffer.chars().count() >= MAX_FIELD_CHARS {
                    self.info(too_long(), super::StatusKind::Error);
                    return Outcome::DONE;
                }
                editor.buffer.push(c);
            }
            _ => return Outcome::Ignored,
        }
        editor.validate(&self.params);
        Outcome::DONE
    }
}

/// The rows of a form: its fields, the selected one, and where its sections start.
#[derive(Debug, Clone, Copy)]
pub struct Form<'a> {
    /// The fields, in order.
    pub fields: &'a [Field],
    /// The selected row.
    pub cursor: usize,
    /// `(index, title)`: a titled rule before the field at `index`.
    pub sections: &'a [(usize, &'a str)],
}

/// Draws a form: one row per field, the edited one with its text and, when bad, its reason.
/// Each `(index, title)` of `sections` draws a titled rule across the form before that field.
pub fn render_form(
    app: &App,
    frame: &mut Frame,
    area: Rect,
    title: &str,
    form: &Form,
    extra: Vec<Line<'static>>,
) {
    let Form {
        fields,
        cursor,
        sections,
    } = *form;
    let theme = app.theme();
    let editing = app.editor.as_ref().filter(|e| fields.contains(&e.field));
    let bad = editing.and_then(|e| e.error.clone());
    let block = form_block(theme, title, bad.as_deref(), area.width);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let road = fields.first().is_some_and(|f| f.key.starts_with("road."));
    let Columns {
        symbol: symbol_width,
        name: name_width,
        value: value_width,
        unit: unit_width,
    } = Columns::of(fields, road, inner.width);
    let mut lines = Vec::new();
    let mut rules = Vec::new();
    for (i, field) in fields.iter().enumerate() {
        if let Some((_, section)) = sections.iter().find(|(at, _)| *at == i) {
            rules.push(lines.len());
            let head = format!("─ {section} ");
            let fill = usize::from(inner.width).saturating_sub(head.chars().count());
            lines.push(Line::styled(
                format!("{head}{}", "─".repeat(fill)),
                theme.dim(),
            ));
        }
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
            short_name(spec.description).to_string()
        };
        // A value wider than its column (‹ groundhook ›) takes its room from the name.
        let value_chars = value.chars().count().max(value_width);
        let name_width = (name_width + value_width).saturating_sub(value_chars);
        let name: String = name.chars().take(name_width).collect();
        let symbol = if spec.symbol == "-" { "" } else { spec.symbol };
        let symbol = format!(" {symbol:<symbol_width$} ");
        let mut spans = vec![
            Span::styled(symbol, theme.title()),
            Span::raw(format!("{name:<name_width$}")),
            Span::styled(format!("{value:>value_width$}"), value_style),
            Span::styled(format!(" {:<unit_width$}", field.unit), theme.dim()),
        ];
        if !road {
            spans.push(Span::styled(format!(" {}", field.key), theme.dim()));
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
    let border = if bad.is_some() {
        theme.error()
    } else {
        theme.dim()
    };
    join_to_border(frame, area, inner, &rules, border);
}

/// The widths of a form row's columns, in characters; the symbol is written with a space
/// either side of it, the unit and the key after a space.
struct Columns {
    symbol: usize,
    name: usize,
    value: usize,
    unit: usize,
}

impl Columns {
    /// The columns of a form whose rows are `width` wide.
    fn of(fields: &[Field], road: bool, width: u16) -> Self {
        // The road form's symbols run to six characters (nu_min), its names to thirteen
        // (eventPosition); a wider value (‹ gillespie ›) takes its room from the name.
        if road {
            return Columns {
                symbol: 6,
                name: 13,
                value: 12,
                unit: 8,
            };
        }
        // The vehicle form's row is symbol, name, value, unit and key (its symbols, c_sky,
        // and keys, control.groundhookDamping, are the longest, so its unit column is
        // narrower than the road form's m/cycle): the name takes the room the row leaves,
        // from 28 characters (an 80-column terminal) up to its longest, so that no name is
        // cut while the row has room for it.
        let (symbol, value, unit) = (5, if width >= 100 { 14 } else { 10 }, 6);
        let longest = |measure: fn(&Field) -> usize| fields.iter().map(measure).max().unwrap_or(0);
        let key = longest(|f| f.key.chars().count());
        let name_longest = longest(|f| short_name(f.spec().description).chars().count());
        let row = (1 + symbol + 1) + value + (1 + unit) + (1 + key);
        let room = usize::from(width).saturating_sub(row);
        Columns {
            symbol,
            name: room.clamp(28, name_longest.max(28)),
            value,
            unit,
        }
    }
}

/// The form's border: its title on top and, when the edited text is bad, the reason at the
/// bottom (cut with an ellipsis, not silently, when longer than the border).
fn form_block(theme: super::Theme, title: &str, bad: Option<&str>, width: u16) -> Block<'static> {
    let mut block = Block::bordered()
        .title(Span::styled(format!(" {title} "), theme.title()))
        .border_style(if bad.is_some() {
            theme.error()
        } else {
            theme.dim()
        });
    if let Some(reason) = bad {
        let reason = super::fit::ellipsis(reason, usize::from(width.saturating_sub(4)));
        block = block.title_bottom(Span::styled(format!(" {reason} "), theme.error()));
    }
    block
}

/// Joins the rules drawn on `rows` of `inner` to the border of `area`.
fn join_to_border(
    frame: &mut Frame,
    area: Rect,
    inner: Rect,
    rows: &[usize],
    style: ratatui::style::Style,
) {
    for &row in rows {
        let y = inner.y + row as u16;
        if y >= inner.y + inner.height || area.width < 2 {
            continue;
        }
        let buffer = frame.buffer_mut();
        buffer[(area.x, y)].set_symbol("├").set_style(style);
        buffer[(area.x + area.width - 1, y)]
            .set_symbol("┤")
            .set_style(style);
    }
}

/// A description up to its first colon or parenthesis: the name a form row has room for.
pub(super) fn short_name(description: &str) -> &str {
    let end = [description.find(':'), description.find(" (")]
        .into_iter()
        .flatten()
        .min()
        .unwrap_or(description.len());
    &description[..end]
}
