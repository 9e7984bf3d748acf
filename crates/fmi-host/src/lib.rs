//! The importer's side of FMI 2.0, for tests: what a test hands to fmi2Instantiate
//! ([`Host`]: a logger that records every message, calloc/free).
//!
//! A separate crate rather than a module of `fmi2-export`: the layer ships inside every
//! FMU, and test-only code and a logger built on a calling-convention detail do
//! not belong in what ships, behind a feature or not. `publish = false`; only
//! dev-dependencies name it.

mod host;

pub use host::{Entry, Host};
