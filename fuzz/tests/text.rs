//! Smoke runs of the text-reader targets: a few hundred seeded cases each, a second or
//! less. `cargo xtask fuzz --target toml|profile|inputs` runs the same tests for longer.

use std::path::Path;
use std::sync::Arc;

use halfcar_fuzz::text::{InputsTarget, ProfileTarget, TomlTarget};
use halfcar_fuzz::{Budget, Target, run};

fn smoke(target: Arc<dyn Target>, cases: u64) {
    let budget = Budget::from_env(cases, &Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz"));
    let report = run(target, &budget);
    println!("{}", report.summary());
    assert!(report.cases > 0, "{}", report.summary());
    assert!(report.is_clean(), "{}", report.summary());
}

#[test]
fn toml_parameter_files() {
    smoke(Arc::new(TomlTarget::default()), 600);
}

#[test]
fn profile_csv() {
    smoke(Arc::new(ProfileTarget::default()), 600);
}

#[test]
fn inputs_csv() {
    smoke(Arc::new(InputsTarget::default()), 600);
}
