//! The one shape of a screen, as gitui's components have one: a [`View`] says its title and
//! slug, declares its keys ([`View::bindings`]), answers the actions they ask for, draws
//! itself from `&App` and exports its table and charts. [`Screen::ALL`] (in `ui.rs`) is the
//! tab order; the number keys, Tab and Shift-Tab, the mouse's tab clicks, the help and the
//! README's key table all follow from it.
//!
//! Adding a screen: a module `ui/<slug>.rs` with a unit struct implementing [`View`] and a
//! `pub const SCREEN: Screen = Screen(&TheStruct);`, declared in `ui.rs` (`mod <slug>;`) and
//! its `SCREEN` put in `Screen::ALL`. Its keys are a `&'static [Binding]` in the module (an
//! `Action` variant added to `bindings::Action` if none fits; a binding several screens
//! share is one `const`, as `time::SIGNAL_LIST`); `update` answers each of them with
//! [`Outcome::Consumed`]. Its state goes in a type of the module and a field of `App`.
//! A screen with a form of its own that takes every key while open (as the Study screen's)
//! declares it with [`View::dialog`] and answers it in [`View::dialog_update`]; work that
//! outlives a key (the Study screen's worker) is polled on `Msg::Tick`, which the event loop
//! sends while `App::ticking` says so.
//! Then `UPDATE_README=1 cargo test -p halfcar --lib readme` and the snapshots.

use std::fmt;

use ratatui::Frame;
use ratatui::crossterm::event::{KeyEvent, MouseEvent};
use ratatui::layout::Rect;

use super::bindings::{self, Action, Binding, FOOTER_END, GLOBAL, Hint};
use super::{App, Effect, Plot};

/// Whether a screen took an action (gitui's `EventState`).
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// The action is the screen's: done, perhaps with an effect for the event loop.
    Consumed(Option<Effect>),
    /// Not an action of this screen.
    Ignored,
}

impl Outcome {
    /// Taken, nothing for the event loop.
    pub const DONE: Outcome = Outcome::Consumed(None);

    /// The effect, if any.
    pub fn effect(self) -> Option<Effect> {
        match self {
            Outcome::Consumed(effect) => effect,
            Outcome::Ignored => None,
        }
    }
}

/// One screen. Implemented by a unit struct in the screen's module; the state it needs is in
/// [`App`], which every method reads or (only `update` and `leave`) changes.
pub trait View: Sync {
    /// The tab title, e.g. "Frequency".
    fn title(&self) -> &'static str;

    /// The word used in exported file names and snapshot names, e.g. "frequency".
    fn slug(&self) -> &'static str;

    /// The screen's own keys (the global ones are [`bindings::GLOBAL`]).
    fn bindings(&self) -> &'static [Binding];

    /// The global actions the footer offers on this screen after the screen's own hints
    /// (`e`, `?` and `q` always come last). A footer has 80 columns at most.
    fn footer_globals(&self) -> &'static [Action] {
        &[]
    }

    /// The footer now: the screen's hints, then its global ones, then export, help, quit.
    fn hints(&self, _app: &App) -> Vec<Hint> {
        footer(bindings::hints(self.bindings()), self.footer_globals())
    }

    /// Answers one action of [`View::bindings`]; [`Outcome::Ignored`] for any other.
    fn update(&self, app: &mut App, action: Action) -> Outcome;

    /// Draws the screen's body.
    fn render(&self, app: &App, frame: &mut Frame, area: Rect);

    /// The screen's table as CSV, if it has one.
    fn table_csv(&self, _app: &App) -> Option<String> {
        None
    }

    /// The screen's charts, each with a short name for file names.
    fn plots(&self, _app: &App) -> Vec<(&'static str, Plot)> {
        Vec::new()
    }

    /// Called when another screen is chosen: stop what only this screen shows.
    fn leave(&self, _app: &mut App) -> Option<Effect> {
        None
    }

    /// The name and keys of a dialog the screen can open (the Study form), which while
    /// open takes every key but Ctrl-C, as the field editor does (a dialog that declares
    /// [`bindings::OPEN_HELP`] opens the help, which then lists the dialog's keys). Declared
    /// whether or not it is open, for the README's key table and the help.
    fn dialog(&self) -> Option<(&'static str, &'static [Binding])> {
        None
    }

    /// Whether the dialog of [`View::dialog`] is open.
    fn dialog_open(&self, _app: &App) -> bool {
        false
    }

    /// Answers one action of the open dialog; `key` is the key pressed (the character an
    /// `Action::Type` types).
    fn dialog_update(&self, _app: &mut App, _action: Action, _key: KeyEvent) -> Outcome {
        Outcome::Ignored
    }

    /// A mouse event over the screen's body (`area`, as last drawn), with `--mouse`: the
    /// tabs and the wheel are the App's.
    fn mouse(&self, _app: &mut App, _event: MouseEvent, _area: Rect) -> Outcome {
        Outcome::Ignored
    }

    /// Esc's meaning on this screen, tried before its global one (clearing the status
    /// line): true when the screen took it (the Study screen cancels a running study).
    fn escape(&self, _app: &mut App) -> bool {
        false
    }
}

/// A footer of `own` hints, then the hints of the `globals`, then export, help and quit.
pub fn footer(mut own: Vec<Hint>, globals: &[Action]) -> Vec<Hint> {
    own.extend(
        globals
            .iter()
            .chain(&FOOTER_END)
            .filter_map(|a| bindings::hint_of(GLOBAL, *a)),
    );
    own
}

/// A screen of the tab list: a handle on its [`View`].
#[derive(Clone, Copy)]
pub struct Screen(pub &'static dyn View);

impl Screen {
    /// The screen's view.
    pub fn view(self) -> &'static dyn View {
        self.0
    }

    /// The tab title.
    pub fn title(self) -> &'static str {
        self.0.title()
    }

    /// The word used in exported file names.
    pub fn slug(self) -> &'static str {
        self.0.slug()
    }

    /// The place in the tab order (0-based).
    pub fn index(self) -> usize {
        Screen::ALL
            .iter()
            .position(|s| *s == self)
            .expect("every screen is in Screen::ALL")
    }

    /// The screen with this slug.
    pub fn named(slug: &str) -> Option<Screen> {
        Screen::ALL.iter().copied().find(|s| s.slug() == slug)
    }
}

// Screens are told apart by their slug, which is unique (a test checks it): two
// references to one unit struct need not have the same address.
impl PartialEq for Screen {
    fn eq(&self, other: &Self) -> bool {
        self.slug() == other.slug()
    }
}

impl Eq for Screen {}

impl fmt::Debug for Screen {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.title())
    }
}
