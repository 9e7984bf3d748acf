//! The single-line field editor: every keystroke is parsed and validated by the core; a
//! bad value shows its reason and is never applied, Esc goes back to the last good value.

use halfcar_core::Parameters;

use super::fields::{Field, candidate};

/// Most characters a field or the file-name prompt holds: more than any number or path
/// needs, and a bound on the work a long paste makes (each key re-validates the text).
pub const MAX_FIELD_CHARS: usize = 1024;

/// The message when a key would make a field longer than [`MAX_FIELD_CHARS`].
pub fn too_long() -> String {
    format!("a field holds at most {MAX_FIELD_CHARS} characters; the rest was not typed")
}

/// A field being edited.
#[derive(Debug, Clone, PartialEq)]
pub struct Editor {
    /// The field.
    pub field: Field,
    /// The text typed so far, in the field's display unit.
    pub buffer: String,
    /// Why the text is not acceptable (None: it would be applied as is).
    pub error: Option<String>,
}

impl Editor {
    /// Starts editing `field` from its current value.
    pub fn new(field: Field, params: &Parameters) -> Self {
        let buffer = field.display_value(params);
        Self {
            field,
            buffer,
            error: None,
        }
    }

    /// Re-validates the buffer against `params`.
    pub fn validate(&mut self, params: &Parameters) {
        self.error = candidate(params, &self.field, &self.buffer).err();
    }
}
