//! The findings of the hostile run through the raw C ABI (issue 10), each through the
//! exported C functions as an importer calls them: no call may hang, run for minutes, or
//! return fmi2OK with a value that is not finite; a refused call says why.

mod common;

use std::time::{Duration, Instant};

use common::Fmu;
use fmi2_export::types::fmi2Status;
use fmi2_export::types::fmi2Status::{fmi2Error, fmi2OK};
use halfcar_fmu as fmu;
use halfcar_fmu::variables::parameter_reference;

impl Fmu {
    fn set_parameter(&self, key: &str, value: f64) -> fmi2Status {
        self.set_real(parameter(key), value)
    }

    fn set_integer_parameter(&self, key: &str, value: i32) -> fmi2Status {
        self.set_integer(parameter(key), value)
    }

    /// Every output, state and derivative read one at a time: each is fmi2OK with a finite
    /// value or fmi2Error with a message. Returns how many were refused.
    fn check_reads(&self) -> usize {
        let mut refused = 0;
        for vr in 1..=30 {
            let before = self.log.len();
            let (status, v) = self.get_real(vr);
            match status {
                fmi2OK => assert!(v.is_finite(), "value reference {vr}: fmi2OK with {v}"),
                fmi2Error => {
                    assert!(self.log.len() > before, "value reference {vr}: no message");
                    refused += 1;
                }
                other => panic!("value reference {vr}: {other:?}"),
            }
        }
        refused
    }
}

fn parameter(key: &str) -> u32 {
    parameter_reference(key).expect("a parameter of the FMU")
}

/// Runs `f`, which must finish within `limit`.
fn quickly<T>(limit: Duration, what: &str, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let result = f();
    let took = start.elapsed();
    assert!(took <= limit, "{what} took {took:?} (at most {limit:?})");
    result
}

#[test]
fn a_huge_tyre_stiffness_is_refused_quickly_when_initialization_ends() {
    // Beyond the model's limits: refused by the setter, with the bound named.
    for value in [1e150, 1e300, f64::MAX] {
        let f = Fmu::new(1, "hostile");
        let status = quickly(Duration::from_secs(1), "the set", || {
            f.set_parameter("front.tireStiffness", value)
        });
        assert_eq!(status, fmi2Error, "{value}");
        assert!(f.last().contains("front.tireStiffness"), "{}", f.last());
        assert_eq!(f.exit_initialization(), fmi2OK, "{}", f.last());
    }
    // Within the limits one by one, but together too stiff for the road-sample interval:
    // the setters only store; initialization ends with the reason, at once.
    {
        let f = Fmu::new(1, "hostile");
        assert_eq!(f.set_parameter("front.unsprungMass", 1e-3), fmi2OK);
        assert_eq!(f.set_parameter("front.tireStiffness", 1e10), fmi2OK);
        let status = quickly(Duration::from_secs(2), "exit initialization", || {
            f.exit_initialization()
        });
        assert_eq!(status, fmi2Error);
        let message = f.last();
        assert!(
            message.contains("0.001") && message.contains("road.sampleInterval"),
            "{message}"
        );
        // A good value set afterwards is taken.
        assert_eq!(f.set_parameter("front.tireStiffness", 300_000.0), fmi2OK);
        assert_eq!(f.exit_initialization(), fmi2OK);
    }
}

#[test]
fn a_step_that_would_run_for_minutes_is_refused_at_once() {
    let f = Fmu::new(1, "hostile");
    assert_eq!(f.set_integer_parameter("road.harmonics", 100_000), fmi2OK);
    assert_eq!(f.set_parameter("road.speed", 35.65), fmi2OK);
    let start = Instant::now();
    assert_eq!(f.exit_initialization(), fmi2OK, "{}", f.last());
    eprintln!("exit initialization: {:?}", start.elapsed());
    // A second of road costs what its samples cost, not minutes.
    let start = Instant::now();
    quickly(Duration::from_secs(5), "a 1 s step", || {
        assert_eq!(f.do_step(0.0, 1.0), fmi2OK, "{}", f.last());
    });
    eprintln!(
        "a 1 s step of 100000 harmonics at 35.65 m/s: {:?}",
        start.elapsed()
    );
    let status = quickly(Duration::from_secs(1), "a 999 s step", || {
        f.do_step(1.0, 999.0)
    });
    assert_eq!(status, fmi2Error);
    let message = f.last();
    assert!(
        message.contains("999") && message.contains("harmonics"),
        "{message}"
    );
    // Nothing changed: the FMU carries on from 1 s.
    assert_eq!(f.do_step(1.0, 1e-3), fmi2OK, "{}", f.last());
}

#[test]
fn roads_that_overflow_never_give_fmi2ok_with_a_value_that_is_not_finite() {
    for (key, value) in [
        ("road.length", 1e54),
        ("road.G0", 1e308),
        ("road.nu0", 1e308),
        ("road.length", 1e300),
    ] {
        let f = Fmu::new(1, "hostile");
        // Beyond the model's limits the setter refuses, naming the key and its bound.
        if f.set_parameter(key, value) == fmi2Error {
            assert!(f.last().contains(key), "{key} = {value}: {}", f.last());
            continue;
        }
        let status = quickly(Duration::from_secs(5), key, || f.exit_initialization());
        if status == fmi2OK {
            f.check_reads();
            for k in 0..100 {
                let t = f64::from(k) * 1e-3;
                match f.do_step(t, 1e-3) {
                    fmi2OK => {
                        f.check_reads();
                    }
                    fmi2Error => break,
                    other => panic!("{key} = {value}: {other:?}"),
                }
            }
        } else {
            assert_eq!(status, fmi2Error);
            let message = f.last();
            assert!(message.contains(key), "{key} = {value}: {message}");
        }
    }
}

#[test]
fn huge_states_never_give_fmi2ok_with_a_value_that_is_not_finite() {
    for value in [1e308, -1e308, 1e300] {
        // Co-simulation: start values of the states.
        let f = Fmu::new(1, "hostile");
        let states: Vec<u32> = (1..=8).collect();
        assert_eq!(f.set_reals(&states, &[value; 8]), fmi2OK);
        match f.exit_initialization() {
            fmi2OK => {
                f.check_reads();
                for k in 0..10 {
                    match f.do_step(f64::from(k) * 1e-3, 1e-3) {
                        fmi2OK => {}
                        fmi2Error => {
                            assert!(f.last().contains("not finite"), "{}", f.last());
                            break;
                        }
                        other => panic!("{other:?}"),
                    }
                    f.check_reads();
                }
            }
            status => {
                assert_eq!(status, fmi2Error);
                assert!(!f.last().is_empty());
            }
        }
        // Model exchange: states set by the integrator.
        let f = Fmu::new(0, "hostile");
        assert_eq!(f.exit_initialization(), fmi2OK);
        assert_eq!(unsafe { fmu::fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
        let x = [value; 8];
        assert_eq!(
            unsafe { fmu::fmi2SetContinuousStates(f.c, x.as_ptr(), 8) },
            fmi2OK
        );
        let refused = f.check_reads();
        if value.abs() >= 1e308 {
            // The accelerations overflow: those reads are refused, not handed out.
            assert!(refused > 0, "{value:e}: something overflows");
        }
        let mut xdot = [0.0; 8];
        let status = unsafe { fmu::fmi2GetDerivatives(f.c, xdot.as_mut_ptr(), 8) };
        assert!(
            status == fmi2Error || xdot.iter().all(|v| v.is_finite()),
            "{status:?} {xdot:?}"
        );
    }
}

/// Finding: a parameter set one at a time passed through combinations nobody meant (a stiff
/// spring set while a tiny mass was still in place), and a valid value was refused.
#[test]
fn parameters_are_checked_together_when_initialization_ends() {
    let f = Fmu::new(1, "hostile");
    // The lightest wheel the rules allow, set first ...
    assert_eq!(f.set_parameter("rear.unsprungMass", 1e-3), fmi2OK);
    // ... and a valid value set meanwhile is not refused for it.
    assert_eq!(f.set_parameter("rear.springStiffness", 16989.0), fmi2OK);
    assert_eq!(f.set_parameter("rear.unsprungMass", 40.0), fmi2OK);
    assert_eq!(f.exit_initialization(), fmi2OK, "{}", f.last());
    assert_eq!(
        f.get_real(parameter("rear.springStiffness")),
        (fmi2OK, 16989.0)
    );
}

/// Finding: a set of several values that failed on a later element left the earlier ones
/// changed.
#[test]
fn a_failed_set_of_eight_values_changes_nothing() {
    let f = Fmu::new(1, "hostile");
    let keys = [
        "body.mass",
        "body.pitchInertia",
        "front.damping",
        "rear.damping",
        "front.springStiffness",
        "rear.springStiffness",
        "front.unsprungMass",
        "road.speed",
    ];
    let vrs: Vec<u32> = keys.iter().map(|k| parameter(k)).collect();
    let before: Vec<f64> = vrs.iter().map(|vr| f.get_real(*vr).1).collect();
    let mut values: Vec<f64> = before.iter().map(|v| v * 1.1).collect();
    values[7] = -1.0;
    assert_eq!(f.set_reals(&vrs, &values), fmi2Error);
    assert!(f.last().contains("road.speed"), "{}", f.last());
    let after: Vec<f64> = vrs.iter().map(|vr| f.get_real(*vr).1).collect();
    assert_eq!(after, before);
    values[7] = 30.0;
    assert_eq!(f.set_reals(&vrs, &values), fmi2OK);
}

/// Found by `cargo xtask fuzz --seconds 30 --seed 11` (calls-halfcar, case 35697): with a
/// semi-active skyhook damper, a read in initialization mode computes the force held over the
/// first interval; a set of two states and a refused value then put the states back but
/// dropped that force, so the failed call changed the serialized state; the same after a
/// failed set that had changed a parameter (the stepper rebuilt without the force).
#[test]
fn a_failed_set_of_states_keeps_the_semi_active_force_held() {
    let f = Fmu::new(1, "hostile");
    assert_eq!(
        f.set_integer_parameter("control.law", 2),
        fmi2OK,
        "skyhook: {}",
        f.last()
    );
    let vr = parameter("control.semiActive");
    let on = fmi2_export::types::FMI2_TRUE;
    assert_eq!(
        unsafe { fmu::fmi2SetBoolean(f.c, &raw const vr, 1, &raw const on) },
        fmi2OK
    );
    // value references 9 and 3, 4: body.bounceAcceleration, the two wheel displacements.
    assert_eq!(f.get_real(9).0, fmi2OK, "{}", f.last());
    let before = f.serialized_state();
    let vrs = [4, 3, parameter("road.nuMin")];
    assert_eq!(f.set_reals(&vrs, &[0.0, 4.23, 1e6]), fmi2Error);
    assert!(f.last().contains("road.nuMin"), "{}", f.last());
    assert!(
        f.serialized_state() == before,
        "a failed set of states changed it"
    );
    // A failed set that had changed a parameter first rebuilds the stepper: the force too.
    let vrs = [parameter("road.source"), parameter("control.law")];
    let values = [1, 0];
    let status = unsafe { fmu::fmi2SetInteger(f.c, vrs.as_ptr(), 2, values.as_ptr()) };
    assert_eq!(status, fmi2Error);
    assert!(f.last().contains("control.law"), "{}", f.last());
    assert!(
        f.serialized_state() == before,
        "a failed set of parameters changed it"
    );
    assert_eq!(f.exit_initialization(), fmi2OK, "{}", f.last());
    assert_eq!(f.do_step(0.0, 0.01), fmi2OK, "{}", f.last());
}

/// Finding: at time 0, fmi2DoStep(c, 1e-6, 1000) was accepted (a tolerance scaled by the
/// end of the step).
#[test]
fn a_communication_point_off_by_more_than_rounding_is_refused() {
    let f = Fmu::new(1, "hostile");
    assert_eq!(f.exit_initialization(), fmi2OK);
    assert_eq!(f.do_step(1e-6, 1000.0), fmi2Error);
    let message = f.last();
    assert!(
        message.contains("1e-6") && message.contains("0.0"),
        "{message}"
    );
    assert_eq!(f.do_step(0.0, 1e-3), fmi2OK);
}
