//! Smoke runs of the FMI targets on SuspensionController.fmu: seeded random call sequences through
//! its exported C functions, and its state deserialisation. This file names only
//! `suspension_controller_fmu`: HalfCar.fmu exports the same symbol names and is fuzzed from
//! `tests/halfcar_fmu.rs`. `cargo xtask fuzz --target calls-controller|state-controller`
//! runs the same tests for longer.

use std::path::Path;
use std::sync::Arc;

use halfcar_fuzz::Target;
use halfcar_fuzz::fmi::{CallsTarget, Fmu, StateTarget};
use halfcar_fuzz::isolate;

fn fmu() -> Fmu {
    Fmu {
        name: "controller",
        api: suspension_controller_fmu::exported_functions(),
        description: suspension_controller_fmu::variables::model_description(),
        guid: suspension_controller_fmu::guid().to_string(),
    }
}

/// Runs `target` from the test `test` (`halfcar_fuzz::isolate::smoke`).
fn smoke(target: Arc<dyn Target>, cases: u64, test: &'static str) {
    isolate::smoke(target, cases, test, Path::new(env!("CARGO_TARGET_TMPDIR")));
}

#[test]
fn calls_controller() {
    smoke(
        Arc::new(CallsTarget::new(fmu(), "calls-controller")),
        150,
        "calls_controller",
    );
}

#[test]
fn state_controller() {
    let target = StateTarget::new(fmu(), "state-controller");
    assert!(
        target.seed_count() >= 6,
        "the scripts serialize too few states"
    );
    smoke(Arc::new(target), 300, "state_controller");
}
