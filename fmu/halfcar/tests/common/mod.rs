//! The instance the FMU's integration tests share: made through the exported functions,
//! as an importer makes it, set up from time 0 and in initialization mode, with a logger
//! that records every message. The calls themselves are `fmi2_host`'s, reached through
//! `Deref`. Each test binary uses part of it, hence `dead_code` is allowed here.
#![allow(dead_code)]

use fmi2_host::Instance;
use halfcar_fmu as fmu;

/// A HalfCar instance in initialization mode, freed when dropped.
pub struct Fmu(Instance);

impl Fmu {
    /// An instance named `name` (`fmu_type` 0 model exchange, 1 co-simulation), set up
    /// from time 0 and in initialization mode.
    pub fn new(fmu_type: i32, name: &str) -> Self {
        let instance = Instance::new(fmu::exported_functions(), fmu_type, name, fmu::guid())
            .unwrap_or_else(|log| panic!("{log:?}"));
        instance.start_initialization();
        Fmu(instance)
    }

    /// The last message logged ("" when none).
    pub fn last(&self) -> String {
        self.0.last_message()
    }
}

impl std::ops::Deref for Fmu {
    type Target = Instance;

    fn deref(&self) -> &Instance {
        &self.0
    }
}
