//! The C-ABI harness the FMU's integration tests share: an instance made through the
//! exported functions, as an importer makes it, with a logger that records every message.
//! Each test binary uses part of it, hence `dead_code` is allowed here.
#![allow(dead_code)]

use fmi2_export::types::fmi2Status::fmi2OK;
use fmi2_export::types::{fmi2Component, fmi2FMUstate, fmi2Status};
use fmi2_host::Host;
use halfcar_fmu as fmu;

/// An FMU instance logging into its `Host`, freed when dropped.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Host,
}

impl Fmu {
    /// An instance named `name` (`fmu_type` 0 model exchange, 1 co-simulation), set up
    /// from time 0 and in initialization mode.
    pub fn new(fmu_type: i32, name: &str) -> Self {
        let log = Host::new();
        // SAFETY: the host lives in the `Fmu`, which frees the instance when dropped.
        let c = unsafe { log.instantiate(fmu::fmi2Instantiate, fmu_type, name, fmu::guid()) };
        assert!(!c.is_null(), "{log:?}");
        let f = Fmu { c, log };
        assert_eq!(
            unsafe { fmu::fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) },
            fmi2OK
        );
        assert_eq!(unsafe { fmu::fmi2EnterInitializationMode(f.c) }, fmi2OK);
        f
    }

    /// The last message logged ("" when none).
    pub fn last(&self) -> String {
        self.log.last_message()
    }

    /// fmi2SetReal of `vrs`.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        unsafe { fmu::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// fmi2GetReal of `vrs` into a buffer of NaN (so a value left unwritten shows).
    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        let status =
            unsafe { fmu::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        (status, values)
    }

    /// The instance's state as fmi2SerializeFMUstate writes it.
    pub fn serialized_state(&self) -> Vec<u8> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0;
        // SAFETY: a live instance; the out pointers and the buffer are ours.
        unsafe {
            assert_eq!(fmu::fmi2GetFMUstate(self.c, &raw mut state), fmi2OK);
            assert_eq!(
                fmu::fmi2SerializedFMUstateSize(self.c, state, &raw mut size),
                fmi2OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmu::fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr().cast(), size),
                fmi2OK
            );
            assert_eq!(fmu::fmi2FreeFMUstate(self.c, &raw mut state), fmi2OK);
            bytes
        }
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization(&mut self) -> fmi2Status {
        unsafe { fmu::fmi2ExitInitializationMode(self.c) }
    }

    /// fmi2DoStep from `t` by `h`, a new step.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmu::fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmu::fmi2FreeInstance(self.c) }
    }
}
