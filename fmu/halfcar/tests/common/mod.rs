//! The C-ABI harness the FMU's integration tests share: an instance made through the
//! exported functions, as an importer makes it, with a logger that records every message.
//! Each test binary uses part of it, hence `dead_code` is allowed here.
#![allow(dead_code)]

use std::ffi::{CStr, CString, c_char, c_void};

use fmi2_export::types::fmi2Status::fmi2OK;
use fmi2_export::types::{fmi2CallbackFunctions, fmi2Component, fmi2Status};
use halfcar_fmu as fmu;

/// Every logged message with its status, in order.
pub type Log = Vec<(fmi2Status, String)>;

/// Rust cannot define a C-variadic function; on x86-64 System V the fixed arguments of a
/// variadic call are passed as in a plain call (see `crates/fmi/tests/lifecycle.rs`).
unsafe extern "C" fn record(
    env: *mut c_void,
    _: *const c_char,
    status: fmi2Status,
    _: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &mut *env.cast::<Log>() };
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    log.push((status, text));
}

type Plain =
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char);
type Variadic =
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, ...);

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    unsafe { fmi2_export::libc::calloc(n, size) }
}
unsafe extern "C" fn release(p: *mut c_void) {
    unsafe { fmi2_export::libc::free(p) }
}

/// An FMU instance logging into its `Log`, freed when dropped.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

impl Fmu {
    /// An instance named `name` (`fmu_type` 0 model exchange, 1 co-simulation), set up
    /// from time 0 and in initialization mode.
    pub fn new(fmu_type: i32, name: &str) -> Self {
        let mut log = Box::new(Log::new());
        let callbacks = fmi2CallbackFunctions {
            // SAFETY: see `record`.
            logger: Some(unsafe { std::mem::transmute::<Plain, Variadic>(record as Plain) }),
            allocateMemory: Some(allocate),
            freeMemory: Some(release),
            stepFinished: None,
            componentEnvironment: std::ptr::from_mut(&mut *log).cast(),
        };
        let name = CString::new(name).unwrap();
        let guid = CString::new(fmu::guid()).unwrap();
        let c = unsafe {
            fmu::fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &raw const callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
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
        self.log.last().map(|(_, m)| m.clone()).unwrap_or_default()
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
