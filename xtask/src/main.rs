//! Project automation, reached as `cargo xtask <task>` through the alias in
//! `.cargo/config.toml`.
//!
//! - `cargo xtask test`: every check CI runs, in order, stopping at the first failure.
//!
//! It only orchestrates other tools (cargo, python); it holds no product logic.

use std::env;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str =
    "usage: cargo xtask <task>\n\ntasks:\n  test    formatting, lints and every test";

fn main() -> ExitCode {
    let task = env::args().nth(1);
    let result = match task.as_deref() {
        Some("test") => test(),
        Some(other) => Err(format!("unknown task `{other}`\n\n{USAGE}")),
        None => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (the parent of this crate's folder).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives one folder below the root")
        .to_path_buf()
}

fn cargo() -> Command {
    let mut command = Command::new(env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    command.current_dir(root());
    command
}

/// Runs `command`, echoing it first; fails with its description when it fails.
fn run(description: &str, command: &mut Command) -> Result<(), String> {
    eprintln!("xtask: {description}");
    let status = command
        .status()
        .map_err(|e| format!("{description}: could not start: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{description} failed ({status})"))
    }
}

fn test() -> Result<(), String> {
    run(
        "cargo fmt --check",
        cargo().args(["fmt", "--all", "--", "--check"]),
    )?;
    run(
        "cargo clippy --all-targets -- -D warnings",
        cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]),
    )?;
    // Release: the numeric tests step hundreds of thousands of exact updates, and the
    // release build is shared with the FMU packaging.
    run(
        "cargo test --workspace --release",
        cargo().args(["test", "--workspace", "--release"]),
    )?;
    Ok(())
}
