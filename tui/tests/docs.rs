//! The README documents the whole vocabulary: every parameter and signal key appears in it,
//! so a new key cannot land undocumented.

use halfcar_core::Signal;
use halfcar_core::params::PARAMETERS;

#[test]
fn readme_lists_every_parameter_and_signal_key() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md"))
        .expect("README.md at the workspace root");
    let missing: Vec<&str> = PARAMETERS
        .iter()
        .map(|p| p.key)
        .chain(Signal::ALL.iter().map(|s| s.key()))
        .filter(|key| !readme.contains(&format!("`{key}`")))
        .collect();
    assert!(
        missing.is_empty(),
        "README.md does not document: {missing:?}"
    );
}
