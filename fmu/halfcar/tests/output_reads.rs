//! The fast read of outputs through the C functions: an fmi2GetReal whose value references
//! are all outputs is copied by the layer from the model's block of signals
//! (`Model::with_real_block`), one of mixed variables goes through `Model::reals`, one
//! variable at a time. Both must give the same bits after every kind of change, and the
//! fast read keeps every check of the layer.

use std::ffi::{CStr, CString, c_char, c_void};

use fmi2_export::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2_export::types::{fmi2CallbackFunctions, fmi2Component, fmi2Status};
use halfcar_fmu as fmu;
use halfcar_fmu::variables::{FIRST_FORCE_INPUT, TIME, Variable, output_signals};

type Log = Vec<String>;

/// Rust cannot define a C-variadic function; on x86-64 System V the fixed arguments of a
/// variadic call are passed as in a plain call (see `crates/fmi/tests/lifecycle.rs`).
unsafe extern "C" fn record(
    env: *mut c_void,
    _: *const c_char,
    _: fmi2Status,
    _: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &mut *env.cast::<Log>() };
    log.push(
        unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned(),
    );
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

struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmu::fmi2FreeInstance(self.c) }
    }
}

impl Fmu {
    /// An instance (`fmu_type` 0 model exchange, 1 co-simulation) in initialization mode.
    fn new(fmu_type: i32) -> Self {
        let mut log = Box::new(Log::new());
        let callbacks = fmi2CallbackFunctions {
            // SAFETY: see `record`.
            logger: Some(unsafe { std::mem::transmute::<Plain, Variadic>(record as Plain) }),
            allocateMemory: Some(allocate),
            freeMemory: Some(release),
            stepFinished: None,
            componentEnvironment: std::ptr::from_mut(&mut *log).cast(),
        };
        let name = CString::new("reads").unwrap();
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

    fn get(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        let status =
            unsafe { fmu::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        (status, values)
    }

    /// Every output read at once (the block copy), checked against the same outputs read
    /// with time in the call (each through the model's own read), bit for bit.
    fn outputs(&self) -> Vec<f64> {
        let outputs = outputs();
        let (status, fast) = self.get(&outputs);
        assert_eq!(status, fmi2OK, "{:?}", self.log.last());
        let mut mixed_vrs = outputs.clone();
        mixed_vrs.push(TIME);
        let (status, mixed) = self.get(&mixed_vrs);
        assert_eq!(status, fmi2OK, "{:?}", self.log.last());
        assert_eq!(bits(&fast), bits(&mixed[..outputs.len()]));
        fast
    }

    fn set(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        unsafe { fmu::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
}

fn outputs() -> Vec<u32> {
    output_signals()
        .map(|s| Variable::Signal(s).value_reference().unwrap())
        .collect()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn outputs_read_at_once_are_fresh_after_every_change() {
    let mut f = Fmu::new(1);
    // Before the stepper exists the states read as their start values, and every other
    // output of the same call is computed (once, the outputs after the first one read
    // were left unwritten before).
    let start = [1e-3, -2e-3, 3e-3, 0.0, 0.0, 0.0, 0.0, 0.0];
    let states: Vec<u32> = (1..=8).collect();
    assert_eq!(f.set(&states, &start), fmi2OK);
    assert_eq!(&f.outputs()[..8], &start);
    assert_eq!(unsafe { fmu::fmi2ExitInitializationMode(f.c) }, fmi2OK);
    let mut last = f.outputs();
    assert_eq!(&last[..8], &start);
    let forces: Vec<u32> = (FIRST_FORCE_INPUT..FIRST_FORCE_INPUT + 2).collect();
    for k in 0..20 {
        assert_eq!(
            unsafe { fmu::fmi2DoStep(f.c, f64::from(k) * 1e-3, 1e-3, 1) },
            fmi2OK
        );
        let stepped = f.outputs();
        assert_ne!(
            bits(&stepped),
            bits(&last),
            "step {k}: the outputs moved on"
        );
        // A set input changes the outputs at once (the accelerations feel the force).
        assert_eq!(f.set(&forces, &[100.0 + f64::from(k), -50.0]), fmi2OK);
        let forced = f.outputs();
        assert_ne!(bits(&forced), bits(&stepped), "step {k}: the force acts");
        // A failed set changes nothing: the same outputs, still fresh from the block.
        assert_eq!(f.set(&forces, &[1.0, f64::NAN]), fmi2Error);
        assert_eq!(bits(&f.outputs()), bits(&forced));
        last = forced;
    }
    // A restored state gives that state's outputs.
    let mut state: *mut c_void = std::ptr::null_mut();
    assert_eq!(unsafe { fmu::fmi2GetFMUstate(f.c, &raw mut state) }, fmi2OK);
    let saved = f.outputs();
    assert_eq!(unsafe { fmu::fmi2DoStep(f.c, 20e-3, 1e-3, 1) }, fmi2OK);
    assert_ne!(bits(&f.outputs()), bits(&saved));
    assert_eq!(unsafe { fmu::fmi2SetFMUstate(f.c, state) }, fmi2OK);
    assert_eq!(bits(&f.outputs()), bits(&saved));
    assert_eq!(
        unsafe { fmu::fmi2FreeFMUstate(f.c, &raw mut state) },
        fmi2OK
    );
}

#[test]
fn outputs_read_at_once_keep_the_checks_of_the_layer() {
    let f = Fmu::new(0);
    assert_eq!(unsafe { fmu::fmi2ExitInitializationMode(f.c) }, fmi2OK);
    assert_eq!(unsafe { fmu::fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
    let outputs = outputs();
    assert_eq!(f.get(&outputs).0, fmi2OK);
    // States that make the accelerations overflow: the same value references, read from
    // the block as before, are refused with the reason, never fmi2OK with inf or NaN.
    let x = [1e308; 8];
    assert_eq!(
        unsafe { fmu::fmi2SetContinuousStates(f.c, x.as_ptr(), 8) },
        fmi2OK
    );
    assert_eq!(f.get(&outputs).0, fmi2Error);
    assert!(
        f.log.last().unwrap().contains("not finite"),
        "{:?}",
        f.log.last()
    );
    // Back to finite states: the read is fmi2OK again and fresh.
    let x = [1e-3; 8];
    assert_eq!(
        unsafe { fmu::fmi2SetContinuousStates(f.c, x.as_ptr(), 8) },
        fmi2OK
    );
    let (status, values) = f.get(&outputs);
    assert_eq!(status, fmi2OK);
    assert_eq!(&values[..8], &x);
    // A value reference that is no Real is refused even when the rest is the known set.
    let mut wrong = outputs.clone();
    wrong.push(99_999);
    assert_eq!(f.get(&wrong).0, fmi2Error);
    // And a read outside the allowed states is refused with the same array.
    assert_eq!(unsafe { fmu::fmi2Terminate(f.c) }, fmi2OK);
    assert_eq!(
        f.get(&outputs).0,
        fmi2OK,
        "fmi2GetReal is allowed after terminate"
    );
    assert_eq!(unsafe { fmu::fmi2Reset(f.c) }, fmi2OK);
    assert_eq!(f.get(&outputs).0, fmi2Error, "not before initialization");
}
