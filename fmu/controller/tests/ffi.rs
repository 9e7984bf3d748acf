//! SuspensionController through its exported C functions: the GUID check, both interfaces
//! with no states, refused inputs and parameters, fmi2Reset, saved and serialized states,
//! directional derivatives, and two instances (also on two threads) that share nothing.

use halfcar_core::control::{AxleVelocities, Control, ControlLaw};
use suspension_controller_fmu::variables::{FIRST_INPUT, FIRST_OUTPUT, parameter_reference};
use suspension_controller_fmu::*;

use fmi2_export::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi2_export::types::{fmi2Component, fmi2EventInfo};
use fmi2_host::{Calls, Host};

const FRONT_BODY: u32 = FIRST_INPUT;
const REAR_BODY: u32 = FIRST_INPUT + 1;
const FRONT_WHEEL: u32 = FIRST_INPUT + 2;
const REAR_WHEEL: u32 = FIRST_INPUT + 3;
const FRONT_FORCE: u32 = FIRST_OUTPUT;
const REAR_FORCE: u32 = FIRST_OUTPUT + 1;

fn vr(key: &str) -> u32 {
    parameter_reference(key).unwrap()
}

/// An instance for `fmu_type` (0 model exchange, 1 co-simulation) with `guid`, logging into
/// `log`, which must outlive it; NULL when instantiation fails.
fn instantiate_with(fmu_type: i32, guid: &str, log: &Host) -> fmi2Component {
    // SAFETY: fmi2Instantiate is the FMU's; every test frees its instances before `log` goes.
    unsafe { log.instantiate(fmi2Instantiate, fmu_type, "controller", guid) }
}

fn instantiate(fmu_type: i32, log: &Host) -> fmi2Component {
    let c = instantiate_with(fmu_type, guid(), log);
    assert!(!c.is_null(), "{log:?}");
    c
}

/// The calls of fmi2_host on `c`.
///
/// # Safety
/// `c` is NULL or a live instance of this FMU.
unsafe fn calls(c: fmi2Component) -> Calls {
    unsafe { Calls::new(exported_functions(), c) }
}

unsafe fn set_law(c: fmi2Component, law: i32, semi_active: bool) {
    let calls = unsafe { calls(c) };
    assert_eq!(calls.set_integer(vr("control.law"), law), fmi2OK);
    assert_eq!(
        calls.set_boolean(vr("control.semiActive"), semi_active),
        fmi2OK
    );
}

fn v(body: f64, wheel: f64) -> AxleVelocities {
    AxleVelocities { body, wheel }
}

#[test]
fn a_wrong_guid_gives_null_and_says_why() {
    let log = Host::new();
    let c = instantiate_with(1, "{00000000-0000-0000-0000-000000000000}", &log);
    assert!(c.is_null());
    let message = log.last_message();
    assert!(
        message.contains("{00000000-0000-0000-0000-000000000000}") && message.contains(guid()),
        "{message}"
    );
    assert!(!guid().is_empty());
}

#[test]
fn co_simulation_forces_follow_the_inputs_and_the_law() {
    let log = Host::new();
    let c = instantiate(1, &log);
    let control = Control {
        law: ControlLaw::Hybrid,
        semi_active: true,
        ..Control::default()
    };
    unsafe {
        set_law(c, 4, true);
        calls(c).initialize();
        // Several inputs in one call, then the outputs in one call.
        let inputs = [FRONT_BODY, REAR_BODY, FRONT_WHEEL, REAR_WHEEL];
        let values = [0.2, -0.3, -0.5, 0.1];
        assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 4, values.as_ptr()), fmi2OK);
        let outputs = [FRONT_FORCE, REAR_FORCE];
        let mut forces = [f64::NAN; 2];
        assert_eq!(
            fmi2GetReal(c, outputs.as_ptr(), 2, forces.as_mut_ptr()),
            fmi2OK
        );
        assert_eq!(forces[0], control.force(v(0.2, -0.5)));
        assert_eq!(forces[1], control.force(v(-0.3, 0.1)));
        for k in 0..10 {
            assert_eq!(fmi2DoStep(c, f64::from(k) * 0.01, 0.01, 1), fmi2OK);
        }
        assert_eq!(calls(c).real(FRONT_FORCE), forces[0]);
        // A NaN in a multi-value set: nothing of the call is applied.
        let values = [1.0, 1.0, f64::NAN, 1.0];
        assert_eq!(
            fmi2SetReal(c, inputs.as_ptr(), 4, values.as_ptr()),
            fmi2Error
        );
        let message = log.last_message();
        assert!(
            message.contains("front.wheelVelocity") && message.contains("NaN"),
            "{message}"
        );
        assert_eq!(calls(c).real(FRONT_BODY), 0.2);
        assert_eq!(calls(c).real(FRONT_FORCE), forces[0]);
        // Fixed parameters cannot change after initialization.
        assert_eq!(
            calls(c).set_real(vr("control.skyhookDamping"), 1.0),
            fmi2Error
        );
        assert!(log.last_message().contains("fixed parameter"));
        assert_eq!(calls(c).set_real(FRONT_FORCE, 1.0), fmi2Error);
        // Directional derivatives: the law's local slopes, zero across axles.
        let unknowns = [FRONT_FORCE, REAR_FORCE];
        let knowns = [FRONT_BODY];
        let seed = [1.0];
        let mut result = [f64::NAN; 2];
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                2,
                knowns.as_ptr(),
                1,
                seed.as_ptr(),
                result.as_mut_ptr()
            ),
            fmi2OK
        );
        // Within the limits (wanted c = 1000/0.7): the hybrid law's -c_sky.
        assert_eq!(result, [-2500.0, 0.0]);
        assert_eq!(fmi2Terminate(c), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn min_above_max_fails_exit_initialization_naming_both_and_can_be_corrected() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        set_law(c, 2, true);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(calls(c).set_real(vr("control.maxDamping"), 50.0), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
        let message = log.last_message();
        assert!(
            message.contains("control.minDamping") && message.contains("control.maxDamping"),
            "{message}"
        );
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), fmi2Error);
        assert_eq!(calls(c).set_real(vr("control.minDamping"), 40.0), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn reset_brings_back_every_start_value() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        set_law(c, 2, false);
        assert_eq!(
            calls(c).set_real(vr("control.skyhookDamping"), 4000.0),
            fmi2OK
        );
        calls(c).initialize();
        assert_eq!(calls(c).set_real(FRONT_BODY, 0.1), fmi2OK);
        assert_eq!(calls(c).real(FRONT_FORCE), -400.0);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), fmi2OK);
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(calls(c).real(FRONT_BODY), 0.0);
        assert_eq!(calls(c).real(vr("control.skyhookDamping")), 2500.0);
        let mut law = [0];
        let law_vr = vr("control.law");
        assert_eq!(
            fmi2GetInteger(c, &raw const law_vr, 1, law.as_mut_ptr()),
            fmi2OK
        );
        assert_eq!(law, [1]);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(calls(c).set_real(FRONT_BODY, 0.1), fmi2OK);
        assert_eq!(calls(c).real(FRONT_FORCE), 0.0); // passive again
        // The time starts over (setupExperiment was not called: 0).
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn saved_and_serialized_states_round_trip() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        set_law(c, 3, false);
        calls(c).initialize();
        assert_eq!(calls(c).set_real(FRONT_WHEEL, -0.4), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.3, 1), fmi2OK);
        let mut state = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &raw mut state), fmi2OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &raw mut size), fmi2OK);
        let mut bytes = vec![0; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(calls(c).set_real(FRONT_WHEEL, 0.9), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.3, 0.3, 1), fmi2OK);
        let mut restored = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &raw mut restored),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(c, restored), fmi2OK);
        assert_eq!(calls(c).real(FRONT_WHEEL), -0.4);
        assert_eq!(calls(c).real(FRONT_FORCE), 1000.0 * -0.4);
        // The time came back too: the next step starts at 0.3.
        assert_eq!(fmi2DoStep(c, 0.3, 0.1, 1), fmi2OK);
        // A corrupted copy is refused.
        bytes[size - 1] = !bytes[size - 1];
        let mut bad = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size - 3, &raw mut bad),
            fmi2Error
        );
        assert_eq!(fmi2FreeFMUstate(c, &raw mut state), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &raw mut restored), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn model_exchange_with_no_states() {
    let log = Host::new();
    let c = instantiate(0, &log);
    let null = std::ptr::null_mut::<f64>();
    unsafe {
        set_law(c, 2, false);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2GetContinuousStates(c, null, 0), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 1,
            terminateSimulation: 1,
            nominalsOfContinuousStatesChanged: 1,
            valuesOfContinuousStatesChanged: 1,
            nextEventTimeDefined: 1,
            nextEventTime: 0.0,
        };
        assert_eq!(fmi2NewDiscreteStates(c, &raw mut info), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
        for k in 1..=3 {
            let t = f64::from(k) * 0.1;
            assert_eq!(fmi2SetTime(c, t), fmi2OK);
            assert_eq!(fmi2SetContinuousStates(c, std::ptr::null(), 0), fmi2OK);
            assert_eq!(fmi2GetDerivatives(c, null, 0), fmi2OK);
            assert_eq!(calls(c).set_real(REAR_BODY, t), fmi2OK);
            assert_eq!(calls(c).real(REAR_FORCE), -2500.0 * t);
            let (mut event, mut terminate) = (1, 1);
            assert_eq!(
                fmi2CompletedIntegratorStep(c, 1, &raw mut event, &raw mut terminate),
                fmi2OK
            );
            assert_eq!((event, terminate), (0, 0));
        }
        assert_eq!(calls(c).set_real(REAR_BODY, f64::INFINITY), fmi2Error);
        assert!(log.last_message().contains("rear.bodyVelocity"));
        assert_eq!(fmi2DoStep(c, 0.3, 0.1, 1), fmi2Error);
        fmi2FreeInstance(c);
    }
}

/// One instance's whole run with its own law and inputs; returns its forces.
fn run(law: i32, body: f64, steps: u32) -> Vec<f64> {
    let log = Host::new();
    let c = instantiate(1, &log);
    let mut forces = Vec::new();
    unsafe {
        set_law(c, law, false);
        calls(c).initialize();
        for k in 0..steps {
            let t = f64::from(k) * 1e-3;
            assert_eq!(calls(c).set_real(FRONT_BODY, body * t), fmi2OK);
            assert_eq!(calls(c).set_real(FRONT_WHEEL, -body * t), fmi2OK);
            forces.push(calls(c).real(FRONT_FORCE));
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2OK);
        }
        fmi2FreeInstance(c);
    }
    forces
}

fn expected(law: ControlLaw, body: f64, steps: u32) -> Vec<f64> {
    let control = Control {
        law,
        ..Control::default()
    };
    (0..steps)
        .map(|k| {
            let t = f64::from(k) * 1e-3;
            control.force(v(body * t, -body * t))
        })
        .collect()
}

#[test]
fn two_instances_share_nothing() {
    let log_a = Host::new();
    let log_b = Host::new();
    let a = instantiate(1, &log_a);
    let b = instantiate(1, &log_b);
    unsafe {
        set_law(a, 2, false);
        set_law(b, 3, false);
        calls(a).initialize();
        calls(b).initialize();
        assert_eq!(calls(a).set_real(FRONT_BODY, 0.1), fmi2OK);
        assert_eq!(calls(b).set_real(FRONT_WHEEL, 0.1), fmi2OK);
        assert_eq!(calls(a).real(FRONT_FORCE), -250.0);
        assert_eq!(calls(b).real(FRONT_FORCE), 100.0);
        assert_eq!(calls(a).real(FRONT_WHEEL), 0.0);
        assert_eq!(fmi2DoStep(a, 0.0, 0.5, 1), fmi2OK);
        assert_eq!(fmi2DoStep(b, 0.0, 0.1, 1), fmi2OK);
        assert_eq!(fmi2DoStep(a, 0.5, 0.5, 1), fmi2OK);
        assert_eq!(fmi2DoStep(b, 0.1, 0.1, 1), fmi2OK);
        assert_eq!(calls(a).set_real(FRONT_BODY, f64::NAN), fmi2Error);
        assert!(
            log_b.entries().iter().all(|(s, _, _)| *s == fmi2OK),
            "{log_b:?}"
        );
        fmi2FreeInstance(a);
        assert_eq!(calls(b).real(FRONT_FORCE), 100.0);
        fmi2FreeInstance(b);
    }
}

#[test]
fn two_instances_on_two_threads_give_their_own_results() {
    let steps = 2000;
    let skyhook = std::thread::spawn(move || run(2, 0.5, steps));
    let groundhook = std::thread::spawn(move || run(3, -0.25, steps));
    assert_eq!(
        skyhook.join().unwrap(),
        expected(ControlLaw::Skyhook, 0.5, steps)
    );
    assert_eq!(
        groundhook.join().unwrap(),
        expected(ControlLaw::Groundhook, -0.25, steps)
    );
}
