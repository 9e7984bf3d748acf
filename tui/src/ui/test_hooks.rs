//! Hooks that make the UI panic on purpose, so that the tests can reach the panic paths
//! (the terminal given back, a failed analysis or study reported) that no known input
//! reaches.
//!
//! They exist only in the unit tests and in a build with the `test-hooks` feature (which
//! the pty tests' binary is built with, through the crate's dev-dependency on itself): in
//! the shipped binary [`Hooks`] holds nothing, reads no environment variable and every
//! check is empty, so no key and no design can trigger them.

use ratatui::crossterm::event::KeyCode;

/// The environment variable of the test of the UI loop's panic: when it holds a
/// character, that key makes the loop panic.
#[cfg(feature = "test-hooks")]
pub const PANIC_KEY: &str = "HALFCAR_TEST_PANIC_KEY";

/// The environment variable of the test of an abort (what a failed allocation does): when
/// it holds a character, that key aborts the UI's process.
#[cfg(feature = "test-hooks")]
pub const ABORT_KEY: &str = "HALFCAR_TEST_ABORT_KEY";

/// The environment variable of the tests of the analysis's and the study's panic: when it
/// holds a sprung mass in kg, the analysis of a set, or the hand-over of a study's design,
/// of exactly that body mass panics.
#[cfg(feature = "test-hooks")]
pub const PANIC_MASS: &str = "HALFCAR_TEST_PANIC_MASS";

/// The message of the panic of the mass hook.
#[cfg(any(test, feature = "test-hooks"))]
pub const PANIC_MASS_MESSAGE: &str = "HALFCAR_TEST_PANIC_MASS: test panic";

/// Which panics the tests asked for (none in the shipped binary).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Hooks {
    #[cfg(any(test, feature = "test-hooks"))]
    panic_key: Option<char>,
    #[cfg(any(test, feature = "test-hooks"))]
    abort_key: Option<char>,
    #[cfg(any(test, feature = "test-hooks"))]
    panic_mass: Option<f64>,
}

impl Hooks {
    /// The hooks the environment asks for (with the `test-hooks` feature; none otherwise).
    pub fn from_env() -> Self {
        #[cfg(feature = "test-hooks")]
        {
            Self {
                panic_key: std::env::var(PANIC_KEY).ok().and_then(|k| k.chars().next()),
                abort_key: std::env::var(ABORT_KEY).ok().and_then(|k| k.chars().next()),
                panic_mass: std::env::var(PANIC_MASS)
                    .ok()
                    .and_then(|text| text.trim().parse::<f64>().ok())
                    .filter(|mass| mass.is_finite()),
            }
        }
        #[cfg(not(feature = "test-hooks"))]
        Self::default()
    }

    /// Hooks that panic on the analysis or the design of exactly this body mass.
    #[cfg(any(test, feature = "test-hooks"))]
    pub fn panicking_at_mass(mass: f64) -> Self {
        Self {
            panic_mass: Some(mass),
            ..Self::default()
        }
    }

    /// Panics when `key` is the panic hook's key; aborts when it is the abort hook's.
    #[cfg_attr(not(any(test, feature = "test-hooks")), allow(clippy::unused_self))]
    pub fn check_key(self, key: KeyCode) {
        #[cfg(any(test, feature = "test-hooks"))]
        if self.abort_key.is_some_and(|c| key == KeyCode::Char(c)) {
            std::process::abort();
        }
        #[cfg(any(test, feature = "test-hooks"))]
        assert!(
            !self.panic_key.is_some_and(|c| key == KeyCode::Char(c)),
            "HALFCAR_TEST_PANIC_KEY: the test of the panic path pressed its key"
        );
        #[cfg(not(any(test, feature = "test-hooks")))]
        let _ = key;
    }

    /// Panics when `mass` is the hook's body mass.
    #[cfg_attr(not(any(test, feature = "test-hooks")), allow(clippy::unused_self))]
    pub fn check_mass(self, mass: f64) {
        #[cfg(any(test, feature = "test-hooks"))]
        assert!(self.panic_mass != Some(mass), "{PANIC_MASS_MESSAGE}");
        #[cfg(not(any(test, feature = "test-hooks")))]
        let _ = mass;
    }
}
