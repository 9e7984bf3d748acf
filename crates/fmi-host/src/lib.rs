//! The importer's side of FMI 2.0, for tests: what a test hands to fmi2Instantiate
//! ([`Host`]: a logger that records every message, calloc/free), the calls a test makes
//! through an FMU's C functions ([`Calls`], [`Instance`]: one copy for every test crate),
//! and the checks that the committed model descriptions and documentation pages are the
//! ones the code generates ([`fresh`]).
//!
//! A separate crate rather than a module of `fmi2-export`: the layer ships inside every
//! FMU, and test-only code, file I/O and a logger built on a calling-convention detail do
//! not belong in what ships, behind a feature or not. `publish = false`; only test code
//! names it: dev-dependencies, and the fuzzer (`halfcar-fuzz`, itself `publish = false`).

mod calls;
pub mod fresh;
mod host;

pub use calls::{Calls, Instance};
pub use host::{Entry, Host, Instantiate};
