//! The terminal given back when the UI's process ends without running any of its own code:
//! an abort (Rust aborts when an allocation fails, and an abort runs no destructor and no
//! panic hook) or a signal (the kernel's out-of-memory killer). On Unix the UI runs in a
//! child process of the same program; this parent only waits for it and, when a signal
//! ended it, leaves the alternate screen, shows the cursor, stops mouse reporting and puts
//! back the terminal settings it saved (`stty -g`) before the child started.
//!
//! The UI bounds what it holds (a study is refused beyond what the screen can hold), so
//! this is the last line, not the first: it cannot save the run, only the terminal.

use std::ffi::OsString;
use std::process::{Command, ExitCode, Stdio};

/// Set in the environment of the child that runs the UI.
const GUARDED: &str = "HALFCAR_UI_GUARDED";

/// Runs the UI in a guarded child process and returns its exit code, or None when this
/// process is the child (or no child can be started): the caller then runs the UI itself.
#[cfg(unix)]
pub fn run_guarded() -> Option<ExitCode> {
    use std::os::unix::process::ExitStatusExt as _;
    if std::env::var_os(GUARDED).is_some() {
        return None;
    }
    let saved = stty(&["-g".into()]);
    let status = Command::new(std::env::current_exe().ok()?)
        .args(std::env::args_os().skip(1))
        .env(GUARDED, "1")
        .status()
        .ok()?;
    let Some(signal) = status.signal() else {
        return Some(ExitCode::from(
            status.code().unwrap_or(1).clamp(0, 255) as u8
        ));
    };
    restore(saved.as_deref());
    let why = if signal == 6 {
        " (an abort: was memory exhausted?)"
    } else {
        ""
    };
    eprintln!("halfcar: error: the terminal UI was ended by signal {signal}{why}");
    Some(ExitCode::from((128 + signal).clamp(0, 255) as u8))
}

/// Without Unix signals there is nothing to guard against here: the UI runs in place.
#[cfg(not(unix))]
pub fn run_guarded() -> Option<ExitCode> {
    None
}

/// The terminal as the UI found it: its settings, then the screen, cursor and mouse.
fn restore(saved: Option<&str>) {
    let settings = saved.map_or_else(|| vec![OsString::from("sane")], |s| vec![s.into()]);
    let _ = stty(&settings);
    let _ = ratatui::crossterm::execute!(
        std::io::stdout(),
        ratatui::crossterm::event::DisableMouseCapture,
        ratatui::crossterm::terminal::LeaveAlternateScreen,
        ratatui::crossterm::cursor::Show
    );
}

/// Runs `stty` with `args` on the terminal (`stty` acts on its standard input) and
/// returns what it printed.
fn stty(args: &[OsString]) -> Option<String> {
    let terminal = std::fs::File::open("/dev/tty").ok()?;
    let output = Command::new("stty")
        .args(args)
        .stdin(terminal)
        .stderr(Stdio::null())
        .output()
        .ok()?;
    output
        .status
        .success()
        .then(|| String::from_utf8_lossy(&output.stdout).trim().to_string())
}
