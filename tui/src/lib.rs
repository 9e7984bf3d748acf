//! The `halfcar` front end: the command line, the headless subcommands and the terminal UI.
//!
//! All computing is done by `halfcar-core`; this crate reads files, parses arguments,
//! formats results and draws the terminal UI. It is a library as well as a binary so that
//! the UI's snapshot tests and redraw benchmarks can drive it without a terminal.

#[allow(missing_docs)]
pub mod cli;
pub mod headless;
pub mod load;
pub mod sweep;
pub mod ui;
