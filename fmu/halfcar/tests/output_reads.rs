//! The fast read of outputs through the C functions: an fmi2GetReal whose value references
//! are all outputs is copied by the layer from the model's block of signals
//! (`Model::with_real_block`), one of mixed variables goes through `Model::reals`, one
//! variable at a time. Both must give the same bits after every kind of change, and the
//! fast read keeps every check of the layer.

mod common;

use std::ffi::c_void;

use common::Fmu;
use fmi2_export::types::fmi2Status::{fmi2Error, fmi2OK};
use halfcar_fmu as fmu;
use halfcar_fmu::variables::{FIRST_FORCE_INPUT, TIME, Variable, output_signals};

impl Fmu {
    /// Every output read at once (the block copy), checked against the same outputs read
    /// with time in the call (each through the model's own read), bit for bit.
    fn outputs(&self) -> Vec<f64> {
        let outputs = outputs();
        let (status, fast) = self.get_reals(&outputs);
        assert_eq!(status, fmi2OK, "{:?}", self.log.last());
        let mut mixed_vrs = outputs.clone();
        mixed_vrs.push(TIME);
        let (status, mixed) = self.get_reals(&mixed_vrs);
        assert_eq!(status, fmi2OK, "{:?}", self.log.last());
        assert_eq!(bits(&fast), bits(&mixed[..outputs.len()]));
        fast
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
    let f = Fmu::new(1, "reads");
    // Before the stepper exists the states read as their start values, and every other
    // output of the same call is computed (once, the outputs after the first one read
    // were left unwritten before).
    let start = [1e-3, -2e-3, 3e-3, 0.0, 0.0, 0.0, 0.0, 0.0];
    let states: Vec<u32> = (1..=8).collect();
    assert_eq!(f.set_reals(&states, &start), fmi2OK);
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
        assert_eq!(f.set_reals(&forces, &[100.0 + f64::from(k), -50.0]), fmi2OK);
        let forced = f.outputs();
        assert_ne!(bits(&forced), bits(&stepped), "step {k}: the force acts");
        // A failed set changes nothing: the same outputs, still fresh from the block.
        assert_eq!(f.set_reals(&forces, &[1.0, f64::NAN]), fmi2Error);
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
    let f = Fmu::new(0, "reads");
    assert_eq!(unsafe { fmu::fmi2ExitInitializationMode(f.c) }, fmi2OK);
    assert_eq!(unsafe { fmu::fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
    let outputs = outputs();
    assert_eq!(f.get_reals(&outputs).0, fmi2OK);
    // States that make the accelerations overflow: the same value references, read from
    // the block as before, are refused with the reason, never fmi2OK with inf or NaN.
    let x = [1e308; 8];
    assert_eq!(
        unsafe { fmu::fmi2SetContinuousStates(f.c, x.as_ptr(), 8) },
        fmi2OK
    );
    assert_eq!(f.get_reals(&outputs).0, fmi2Error);
    assert!(f.last().contains("not finite"), "{:?}", f.log.last());
    // Back to finite states: the read is fmi2OK again and fresh.
    let x = [1e-3; 8];
    assert_eq!(
        unsafe { fmu::fmi2SetContinuousStates(f.c, x.as_ptr(), 8) },
        fmi2OK
    );
    let (status, values) = f.get_reals(&outputs);
    assert_eq!(status, fmi2OK);
    assert_eq!(&values[..8], &x);
    // A value reference that is no Real is refused even when the rest is the known set.
    let mut wrong = outputs.clone();
    wrong.push(99_999);
    assert_eq!(f.get_reals(&wrong).0, fmi2Error);
    // The same length with one reference changed is checked again, not taken for the set
    // checked before; the same references in another order are read in that order.
    let mut wrong = outputs.clone();
    *wrong.last_mut().unwrap() = 99_999;
    assert_eq!(f.get_reals(&wrong).0, fmi2Error);
    assert!(f.last().contains("99999"), "{:?}", f.log.last());
    let reversed: Vec<u32> = outputs.iter().rev().copied().collect();
    let (status, backwards) = f.get_reals(&reversed);
    assert_eq!(status, fmi2OK);
    let (_, forwards) = f.get_reals(&outputs);
    assert_eq!(
        bits(&backwards),
        bits(&forwards.iter().rev().copied().collect::<Vec<_>>())
    );
    // And a read outside the allowed states is refused with the same array.
    assert_eq!(unsafe { fmu::fmi2Terminate(f.c) }, fmi2OK);
    assert_eq!(
        f.get_reals(&outputs).0,
        fmi2OK,
        "fmi2GetReal is allowed after terminate"
    );
    assert_eq!(unsafe { fmu::fmi2Reset(f.c) }, fmi2OK);
    assert_eq!(
        f.get_reals(&outputs).0,
        fmi2Error,
        "not before initialization"
    );
}
