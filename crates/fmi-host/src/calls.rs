//! The FMI calls a test makes on an instance, through the C functions of its FMU
//! ([`Functions`]: the exported symbols, or the layer's generic ones): arrays as slices,
//! the status returned, a buffer of NaN (or -99) where the FMU writes, so that a value it
//! leaves unwritten shows. [`Calls`] owns nothing; [`Instance`] also owns the [`Host`] it
//! logs into and frees the instance when dropped.

use fmi2_export::abi::Functions;
use fmi2_export::types::fmi2Status::fmi2OK;
use fmi2_export::types::{FMI2_FALSE, FMI2_TRUE, fmi2Component, fmi2FMUstate, fmi2Status};

use crate::Host;

/// One instance and the functions of its FMU.
#[derive(Debug, Clone, Copy)]
pub struct Calls {
    /// The FMU's functions.
    pub functions: Functions,
    /// The instance (NULL after a failed fmi2Instantiate: the FMU must refuse every call).
    pub c: fmi2Component,
}

impl Calls {
    /// The calls of `functions` on `c`.
    ///
    /// # Safety
    /// `c` is NULL or an instance that `functions.instantiate` returned and that stays
    /// alive while these calls are used.
    pub unsafe fn new(functions: Functions, c: fmi2Component) -> Self {
        Self { functions, c }
    }

    /// fmi2SetupExperiment from `start` without a tolerance, with `stop` if given.
    pub fn setup_experiment(self, start: f64, stop: Option<f64>) -> fmi2Status {
        let (defined, stop) = stop.map_or((FMI2_FALSE, 0.0), |s| (FMI2_TRUE, s));
        // SAFETY (every call below): `c` is NULL or live, as `new` requires, and every
        // array passed holds as many items as its count.
        unsafe { (self.functions.setup_experiment)(self.c, FMI2_FALSE, 0.0, start, defined, stop) }
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(self) -> fmi2Status {
        unsafe { (self.functions.enter_initialization_mode)(self.c) }
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization(self) -> fmi2Status {
        unsafe { (self.functions.exit_initialization_mode)(self.c) }
    }

    /// fmi2SetupExperiment from 0 s and fmi2EnterInitializationMode, each asserted fmi2OK.
    pub fn start_initialization(self) {
        assert_eq!(self.setup_experiment(0.0, None), fmi2OK);
        assert_eq!(self.enter_initialization(), fmi2OK);
    }

    /// [`Calls::start_initialization`] and fmi2ExitInitializationMode, asserted fmi2OK.
    pub fn initialize(self) {
        self.start_initialization();
        assert_eq!(self.exit_initialization(), fmi2OK);
    }

    /// fmi2Terminate.
    pub fn terminate(self) -> fmi2Status {
        unsafe { (self.functions.terminate)(self.c) }
    }

    /// fmi2Reset.
    pub fn reset(self) -> fmi2Status {
        unsafe { (self.functions.reset)(self.c) }
    }

    /// fmi2DoStep from `t` by `h`, a new step (noSetFMUStatePriorToCurrentPoint true).
    pub fn do_step(self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.functions.do_step)(self.c, t, h, FMI2_TRUE) }
    }

    /// fmi2GetReal of `vrs`.
    pub fn get_reals(self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        let status = unsafe {
            (self.functions.get_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        (status, values)
    }

    /// fmi2GetReal of `vr`.
    pub fn get_real(self, vr: u32) -> (fmi2Status, f64) {
        let (status, values) = self.get_reals(&[vr]);
        (status, values[0])
    }

    /// The value of `vr`, which must be read with fmi2OK.
    pub fn real(self, vr: u32) -> f64 {
        let (status, value) = self.get_real(vr);
        assert_eq!(status, fmi2OK, "fmi2GetReal of value reference {vr}");
        value
    }

    /// fmi2SetReal of `vrs` to `values` (as many).
    pub fn set_reals(self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len(), "a value per value reference");
        unsafe { (self.functions.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// fmi2SetReal of `vr` to `value`.
    pub fn set_real(self, vr: u32, value: f64) -> fmi2Status {
        self.set_reals(&[vr], &[value])
    }

    /// The value of the Integer or Enumeration `vr`, which must be read with fmi2OK.
    pub fn integer(self, vr: u32) -> i32 {
        let mut value = -99;
        let status =
            unsafe { (self.functions.get_integer)(self.c, &raw const vr, 1, &raw mut value) };
        assert_eq!(status, fmi2OK, "fmi2GetInteger of value reference {vr}");
        value
    }

    /// fmi2SetInteger of `vr` to `value`.
    pub fn set_integer(self, vr: u32, value: i32) -> fmi2Status {
        unsafe { (self.functions.set_integer)(self.c, &raw const vr, 1, &raw const value) }
    }

    /// The fmi2Boolean of `vr` as the FMU writes it, which must be read with fmi2OK.
    pub fn boolean(self, vr: u32) -> i32 {
        let mut value = -99;
        let status =
            unsafe { (self.functions.get_boolean)(self.c, &raw const vr, 1, &raw mut value) };
        assert_eq!(status, fmi2OK, "fmi2GetBoolean of value reference {vr}");
        value
    }

    /// fmi2SetBoolean of `vr` to `value`.
    pub fn set_boolean(self, vr: u32, value: bool) -> fmi2Status {
        let value = if value { FMI2_TRUE } else { FMI2_FALSE };
        unsafe { (self.functions.set_boolean)(self.c, &raw const vr, 1, &raw const value) }
    }

    /// The instance's state as fmi2SerializeFMUstate writes it (each call asserted fmi2OK;
    /// the saved state is freed again).
    pub fn serialized_state(self) -> Vec<u8> {
        let f = &self.functions;
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0;
        unsafe {
            assert_eq!((f.get_fmu_state)(self.c, &raw mut state), fmi2OK);
            assert_eq!((f.serialized_size)(self.c, state, &raw mut size), fmi2OK);
            let mut bytes = vec![0u8; size];
            assert_eq!(
                (f.serialize)(self.c, state, bytes.as_mut_ptr().cast(), size),
                fmi2OK
            );
            assert_eq!((f.free_fmu_state)(self.c, &raw mut state), fmi2OK);
            bytes
        }
    }
}

/// An instance made through an FMU's fmi2Instantiate, logging into its own [`Host`],
/// freed when dropped. Its [`Calls`] are reached through `Deref`.
#[derive(Debug)]
pub struct Instance {
    /// The calls on the instance.
    pub calls: Calls,
    /// Every message the instance logged.
    pub log: Host,
}

impl Instance {
    /// An instance of the FMU of `functions` for `fmu_type` (0 model exchange, 1
    /// co-simulation) named `name`, for `guid`; `Err` with the log that says why when
    /// fmi2Instantiate returns NULL.
    pub fn new(functions: Functions, fmu_type: i32, name: &str, guid: &str) -> Result<Self, Host> {
        let log = Host::new();
        // SAFETY: the layer's fmi2Instantiate keeps the callbacks as FMI 2.0 allows; the
        // host lives in the `Instance`, which frees the instance before the host goes.
        let c = unsafe { log.instantiate(functions.instantiate, fmu_type, name, guid) };
        if c.is_null() {
            return Err(log);
        }
        // SAFETY: `c` is the live instance just made; `Drop` frees it.
        let calls = unsafe { Calls::new(functions, c) };
        Ok(Self { calls, log })
    }

    /// The last message logged ("" when none).
    pub fn last_message(&self) -> String {
        self.log.last_message()
    }
}

impl std::ops::Deref for Instance {
    type Target = Calls;

    fn deref(&self) -> &Calls {
        &self.calls
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the instance is live until here and never used after.
        unsafe { (self.calls.functions.free_instance)(self.calls.c) }
    }
}
