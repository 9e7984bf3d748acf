//! The terminal's bytes turned into key and mouse events, by the UI itself.
//!
//! crossterm's reader guesses that a lone Esc byte is the start of an escape sequence
//! whenever its 1024-byte read buffer came back full, and then holds it until more bytes
//! arrive: after a burst (3,000 pasted characters) Esc took no effect until the next key,
//! which it then merged with (Esc and `q` read as Alt-q; Esc then F6 read as `1`, a screen
//! switch). Here a lone Esc is answered as soon as no further byte follows
//! within [`ESC_TIMEOUT`], however long the burst before it, and an Esc followed by a byte
//! that cannot continue a sequence is an Esc and that key, never one merged key.
//!
//! The decoder is pure (bytes in, events out) so that every sequence is tested without a
//! terminal; it must never block, read, or hold a byte longer than the caller's timeout.
//! Unknown or overlong escape sequences are dropped whole, never typed as characters.

use std::time::Duration;

use ratatui::crossterm::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};

/// How long a lone Esc waits for the rest of a sequence. A terminal writes a sequence in
/// one go, so its bytes arrive together even over SSH; a person cannot type Esc and a
/// second key this fast.
pub const ESC_TIMEOUT: Duration = Duration::from_millis(25);

/// Longest escape sequence kept; longer ones are garbage and dropped.
const MAX_SEQUENCE: usize = 32;

/// Turns bytes into events; keeps an unfinished sequence or character between calls.
#[derive(Debug, Default)]
pub struct Decoder {
    pending: Vec<u8>,
}

fn key(code: KeyCode, modifiers: KeyModifiers) -> Event {
    Event::Key(KeyEvent::new(code, modifiers))
}

fn plain(code: KeyCode) -> Event {
    key(code, KeyModifiers::NONE)
}

/// The modifiers of an xterm modifier parameter (`1;5A`: 5 = 1 + Ctrl).
fn modifiers(parameter: u16) -> KeyModifiers {
    let bits = parameter.saturating_sub(1);
    let mut m = KeyModifiers::NONE;
    if bits & 1 != 0 {
        m |= KeyModifiers::SHIFT;
    }
    if bits & 2 != 0 {
        m |= KeyModifiers::ALT;
    }
    if bits & 4 != 0 {
        m |= KeyModifiers::CONTROL;
    }
    m
}

/// What the bytes at the start of a buffer are.
enum Parsed {
    /// An event (or nothing, for a sequence that means nothing here) and its length.
    Done(Option<Event>, usize),
    /// The bytes could be the start of something longer.
    Incomplete,
}

impl Decoder {
    /// Whether bytes are held, waiting for the rest of a sequence.
    pub fn is_waiting(&self) -> bool {
        !self.pending.is_empty()
    }

    /// The events in `bytes` (with what was held before); an unfinished sequence at the
    /// end is held for the next call or for [`Decoder::timeout`].
    pub fn feed(&mut self, bytes: &[u8]) -> Vec<Event> {
        self.pending.extend_from_slice(bytes);
        let mut events = Vec::new();
        let mut at = 0;
        while at < self.pending.len() {
            match parse(&self.pending[at..]) {
                Parsed::Done(event, length) => {
                    events.extend(event);
                    at += length;
                }
                Parsed::Incomplete => break,
            }
        }
        self.pending.drain(..at);
        events
    }

    /// No byte came within [`ESC_TIMEOUT`]: a held lone Esc is the Esc key, anything else
    /// held (half a sequence, half a character) is dropped.
    pub fn timeout(&mut self) -> Vec<Event> {
        let lone_esc = self.pending == [0x1b];
        self.pending.clear();
        if lone_esc {
            vec![plain(KeyCode::Esc)]
        } else {
            Vec::new()
        }
    }
}

fn parse(bytes: &[u8]) -> Parsed {
    let ctrl = KeyModifiers::CONTROL;
    match bytes[0] {
        0x1b => parse_escape(bytes),
        b'\r' | b'\n' => Parsed::Done(Some(plain(KeyCode::Enter)), 1),
        b'\t' => Parsed::Done(Some(plain(KeyCode::Tab)), 1),
        0x7f | 0x08 => Parsed::Done(Some(plain(KeyCode::Backspace)), 1),
        0 => Parsed::Done(Some(key(KeyCode::Char(' '), ctrl)), 1),
        c @ 0x01..=0x1a => {
            Parsed::Done(Some(key(KeyCode::Char(char::from(c - 1 + b'a')), ctrl)), 1)
        }
        c @ 0x1c..=0x1f => Parsed::Done(
            Some(key(KeyCode::Char(char::from(c - 0x1c + b'4')), ctrl)),
            1,
        ),
        c if c < 0x80 => Parsed::Done(Some(plain(KeyCode::Char(char::from(c)))), 1),
        _ => parse_utf8(bytes),
    }
}

fn parse_utf8(bytes: &[u8]) -> Parsed {
    let length = match bytes[0] {
        0xc2..=0xdf => 2,
        0xe0..=0xef => 3,
        0xf0..=0xf4 => 4,
        // A continuation byte or an invalid lead: not a character.
        _ => return Parsed::Done(None, 1),
    };
    if bytes.len() < length {
        // A byte that cannot continue the character ends it as garbage at once.
        if bytes[1..].iter().any(|b| b & 0xc0 != 0x80) {
            return Parsed::Done(None, 1);
        }
        return Parsed::Incomplete;
    }
    match std::str::from_utf8(&bytes[..length]) {
        Ok(s) => Parsed::Done(s.chars().next().map(|c| plain(KeyCode::Char(c))), length),
        Err(_) => Parsed::Done(None, 1),
    }
}

fn parse_escape(bytes: &[u8]) -> Parsed {
    let Some(&next) = bytes.get(1) else {
        return Parsed::Incomplete;
    };
    match next {
        b'[' => parse_csi(bytes),
        b'O' => match bytes.get(2) {
            None => Parsed::Incomplete,
            Some(&c) => Parsed::Done(ss3(c), 3),
        },
        // Esc followed by anything else (another Esc, a letter): the Esc key alone; the
        // next byte is read on its own.
        _ => Parsed::Done(Some(plain(KeyCode::Esc)), 1),
    }
}

/// `ESC O x`: the application-mode arrows, Home, End and F1–F4.
fn ss3(c: u8) -> Option<Event> {
    Some(plain(match c {
        b'A' => KeyCode::Up,
        b'B' => KeyCode::Down,
        b'C' => KeyCode::Right,
        b'D' => KeyCode::Left,
        b'H' => KeyCode::Home,
        b'F' => KeyCode::End,
        b'P' => KeyCode::F(1),
        b'Q' => KeyCode::F(2),
        b'R' => KeyCode::F(3),
        b'S' => KeyCode::F(4),
        _ => return None,
    }))
}

/// `ESC [ parameters final`.
fn parse_csi(bytes: &[u8]) -> Parsed {
    // X10 mouse: ESC [ M and three bytes.
    if bytes.get(2) == Some(&b'M') {
        return match bytes.get(3..6) {
            Some(&[b, x, y]) => Parsed::Done(
                Some(mouse(
                    u16::from(b.saturating_sub(32)),
                    u16::from(x.saturating_sub(33)),
                    u16::from(y.saturating_sub(33)),
                    false,
                )),
                6,
            ),
            _ => Parsed::Incomplete,
        };
    }
    let body = &bytes[2..];
    let Some(end) = body.iter().position(|b| (0x40..=0x7e).contains(b)) else {
        // Parameters and intermediates only so far.
        if bytes.len() >= MAX_SEQUENCE || body.iter().any(|b| !(0x20..=0x3f).contains(b)) {
            // Garbage: drop what there is; a new Esc inside starts over.
            let garbage = 2 + body.iter().position(|b| *b == 0x1b).unwrap_or(body.len());
            return Parsed::Done(None, garbage);
        }
        return Parsed::Incomplete;
    };
    let length = 2 + end + 1;
    if body[..end].iter().any(|b| !(0x20..=0x3f).contains(b)) {
        let garbage = 2 + body.iter().position(|b| *b == 0x1b).unwrap_or(end + 1);
        return Parsed::Done(None, garbage);
    }
    let parameters = std::str::from_utf8(&body[..end]).unwrap_or("");
    Parsed::Done(csi(parameters, body[end]), length)
}

fn csi(parameters: &str, last: u8) -> Option<Event> {
    if let Some(sgr) = parameters.strip_prefix('<') {
        // SGR mouse: ESC [ < b ; x ; y M (press) or m (release).
        let numbers: Vec<u16> = sgr
            .split(';')
            .map(|n| n.parse().ok())
            .collect::<Option<_>>()?;
        let [b, x, y] = numbers[..] else { return None };
        return Some(mouse(b, x.checked_sub(1)?, y.checked_sub(1)?, last == b'm'));
    }
    let numbers: Vec<u16> = if parameters.is_empty() {
        Vec::new()
    } else {
        parameters
            .split(';')
            .map(|n| n.parse().ok())
            .collect::<Option<_>>()?
    };
    let m = modifiers(numbers.get(1).copied().unwrap_or(1));
    let code = match last {
        b'A' => KeyCode::Up,
        b'B' => KeyCode::Down,
        b'C' => KeyCode::Right,
        b'D' => KeyCode::Left,
        b'H' => KeyCode::Home,
        b'F' => KeyCode::End,
        b'Z' => return Some(key(KeyCode::BackTab, KeyModifiers::SHIFT)),
        b'P' => KeyCode::F(1),
        b'Q' => KeyCode::F(2),
        b'R' => KeyCode::F(3),
        b'S' => KeyCode::F(4),
        b'~' => match numbers.first()? {
            1 | 7 => KeyCode::Home,
            2 => KeyCode::Insert,
            3 => KeyCode::Delete,
            4 | 8 => KeyCode::End,
            5 => KeyCode::PageUp,
            6 => KeyCode::PageDown,
            n @ 11..=15 => KeyCode::F((n - 10) as u8),
            n @ 17..=21 => KeyCode::F((n - 11) as u8),
            n @ 23..=24 => KeyCode::F((n - 12) as u8),
            _ => return None,
        },
        _ => return None,
    };
    Some(key(code, m))
}

/// A mouse report: button code `b` (xterm's encoding), cell (`column`, `row`) from 0.
fn mouse(b: u16, column: u16, row: u16, release: bool) -> Event {
    let button = match b & 3 {
        0 => MouseButton::Left,
        1 => MouseButton::Middle,
        _ => MouseButton::Right,
    };
    let kind = if b & 64 != 0 {
        match b & 3 {
            0 => MouseEventKind::ScrollUp,
            1 => MouseEventKind::ScrollDown,
            2 => MouseEventKind::ScrollLeft,
            _ => MouseEventKind::ScrollRight,
        }
    } else if b & 32 != 0 {
        if b & 3 == 3 {
            MouseEventKind::Moved
        } else {
            MouseEventKind::Drag(button)
        }
    } else if release || b & 3 == 3 {
        MouseEventKind::Up(button)
    } else {
        MouseEventKind::Down(button)
    };
    let mut modifiers = KeyModifiers::NONE;
    if b & 4 != 0 {
        modifiers |= KeyModifiers::SHIFT;
    }
    if b & 8 != 0 {
        modifiers |= KeyModifiers::ALT;
    }
    if b & 16 != 0 {
        modifiers |= KeyModifiers::CONTROL;
    }
    Event::Mouse(MouseEvent {
        kind,
        column,
        row,
        modifiers,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn codes(events: &[Event]) -> Vec<(KeyCode, KeyModifiers)> {
        events
            .iter()
            .map(|e| match e {
                Event::Key(k) => (k.code, k.modifiers),
                other => panic!("not a key: {other:?}"),
            })
            .collect()
    }

    fn keys(bytes: &[u8]) -> Vec<(KeyCode, KeyModifiers)> {
        let mut d = Decoder::default();
        let mut events = d.feed(bytes);
        events.extend(d.timeout());
        codes(&events)
    }

    const NONE: KeyModifiers = KeyModifiers::NONE;

    #[test]
    fn plain_keys_control_keys_and_utf8() {
        assert_eq!(
            keys(b"a1\r\t\x7f\x15"),
            vec![
                (KeyCode::Char('a'), NONE),
                (KeyCode::Char('1'), NONE),
                (KeyCode::Enter, NONE),
                (KeyCode::Tab, NONE),
                (KeyCode::Backspace, NONE),
                (KeyCode::Char('u'), KeyModifiers::CONTROL),
            ]
        );
        assert_eq!(
            keys("é€".as_bytes()),
            vec![(KeyCode::Char('é'), NONE), (KeyCode::Char('€'), NONE)]
        );
        // A character split over two reads.
        let mut d = Decoder::default();
        let euro = "€".as_bytes();
        assert!(d.feed(&euro[..1]).is_empty());
        assert!(d.is_waiting());
        assert_eq!(codes(&d.feed(&euro[1..])), vec![(KeyCode::Char('€'), NONE)]);
        // Invalid bytes are nothing, and do not swallow what follows.
        assert_eq!(keys(b"\xff\xc3x"), vec![(KeyCode::Char('x'), NONE)]);
    }

    #[test]
    fn sequences_of_arrows_function_keys_and_modifiers() {
        assert_eq!(
            keys(b"\x1b[A\x1bOB\x1b[1;5C\x1b[17~\x1b[3~\x1b[Z\x1bOP\x1b[24~"),
            vec![
                (KeyCode::Up, NONE),
                (KeyCode::Down, NONE),
                (KeyCode::Right, KeyModifiers::CONTROL),
                (KeyCode::F(6), NONE),
                (KeyCode::Delete, NONE),
                (KeyCode::BackTab, KeyModifiers::SHIFT),
                (KeyCode::F(1), NONE),
                (KeyCode::F(12), NONE),
            ]
        );
        // Unknown and overlong sequences are dropped whole, never typed.
        assert_eq!(keys(b"\x1b[99~x"), vec![(KeyCode::Char('x'), NONE)]);
        let mut long = b"\x1b[".to_vec();
        long.extend(std::iter::repeat_n(b'1', 100));
        long.extend(b"~q");
        assert_eq!(keys(&long).last(), Some(&(KeyCode::Char('q'), NONE)));
        assert!(!keys(&long).iter().any(|(c, _)| *c == KeyCode::Char('1')));
    }

    /// After a long burst a lone Esc must not be held until the next key, nor merged
    /// with it: it is the Esc key as soon as the input goes quiet, and Esc followed
    /// at once by another key is two keys.
    #[test]
    fn a_lone_esc_after_a_burst_is_answered_and_never_merged() {
        let mut d = Decoder::default();
        let mut burst = vec![b'9'; 3000];
        burst.push(0x1b);
        // Chunks of 1024, as a reader sees a paste: Esc is the last byte of a full chunk.
        let mut events = Vec::new();
        for chunk in burst.chunks(1024) {
            events.extend(d.feed(chunk));
        }
        assert_eq!(events.len(), 3000);
        assert!(
            d.is_waiting(),
            "Esc waits for the rest of a sequence, briefly"
        );
        assert_eq!(codes(&d.timeout()), vec![(KeyCode::Esc, NONE)]);
        assert!(!d.is_waiting());
        assert_eq!(
            keys(b"\x1bq"),
            vec![(KeyCode::Esc, NONE), (KeyCode::Char('q'), NONE)]
        );
        assert_eq!(
            keys(b"\x1b\x1b"),
            vec![(KeyCode::Esc, NONE), (KeyCode::Esc, NONE)]
        );
        // Esc, then F6 in the same read: Esc and F6, not a `1` that switches screens.
        assert_eq!(
            keys(b"\x1b\x1b[17~"),
            vec![(KeyCode::Esc, NONE), (KeyCode::F(6), NONE)]
        );
        // A sequence split between two reads is still one key.
        let mut d = Decoder::default();
        assert!(d.feed(b"\x1b[1").is_empty());
        assert_eq!(codes(&d.feed(b"7~")), vec![(KeyCode::F(6), NONE)]);
        // Half a sequence when the input goes quiet is dropped, not typed.
        let mut d = Decoder::default();
        assert!(d.feed(b"\x1b[1").is_empty());
        assert!(d.timeout().is_empty());
    }

    #[test]
    fn sgr_and_x10_mouse_reports() {
        let mut d = Decoder::default();
        let events = d.feed(b"\x1b[<0;5;1M\x1b[<65;3;4M\x1b[<0;5;1m\x1b[M !!");
        let kinds: Vec<(MouseEventKind, u16, u16)> = events
            .iter()
            .map(|e| match e {
                Event::Mouse(m) => (m.kind, m.column, m.row),
                other => panic!("{other:?}"),
            })
            .collect();
        assert_eq!(
            kinds,
            vec![
                (MouseEventKind::Down(MouseButton::Left), 4, 0),
                (MouseEventKind::ScrollDown, 2, 3),
                (MouseEventKind::Up(MouseButton::Left), 4, 0),
                (MouseEventKind::Down(MouseButton::Left), 0, 0),
            ]
        );
    }
}
