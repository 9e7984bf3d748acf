//! The controller behind the `Model` trait: its forces are the core's `Control::force` for
//! every law, active and semi-active (clamp edges included), values are refused with the
//! core's rules, the cross-key rule waits for the end of initialization, and a serialized
//! model comes back bit for bit.

use fmi2_export::{Interface, Model};
use halfcar_core::control::{AxleVelocities, Control, ControlLaw};
use suspension_controller_fmu::SuspensionController;
use suspension_controller_fmu::controller::force_gradient;
use suspension_controller_fmu::variables::{
    FIRST_INPUT, FIRST_OUTPUT, law_value, parameter_reference,
};

const FRONT_BODY: u32 = FIRST_INPUT;
const REAR_BODY: u32 = FIRST_INPUT + 1;
const FRONT_WHEEL: u32 = FIRST_INPUT + 2;
const REAR_WHEEL: u32 = FIRST_INPUT + 3;
const FRONT_FORCE: u32 = FIRST_OUTPUT;
const REAR_FORCE: u32 = FIRST_OUTPUT + 1;

fn vr(key: &str) -> u32 {
    parameter_reference(key).unwrap()
}

/// A controller with `control`'s parameters, initialized.
fn controller(control: &Control) -> SuspensionController {
    let mut m = SuspensionController::new(Interface::CoSimulation);
    m.set_integer(vr("control.law"), law_value(control.law))
        .unwrap();
    m.set_boolean(vr("control.semiActive"), control.semi_active)
        .unwrap();
    for (key, value) in [
        ("control.skyhookDamping", control.skyhook_damping),
        ("control.groundhookDamping", control.groundhook_damping),
        ("control.minDamping", control.min_damping),
        ("control.maxDamping", control.max_damping),
    ] {
        m.set_real(vr(key), value).unwrap();
    }
    m.setup_experiment(0.0, None);
    m.exit_initialization().unwrap();
    m
}

fn set_velocities(m: &mut SuspensionController, front: AxleVelocities, rear: AxleVelocities) {
    m.set_real(FRONT_BODY, front.body).unwrap();
    m.set_real(FRONT_WHEEL, front.wheel).unwrap();
    m.set_real(REAR_BODY, rear.body).unwrap();
    m.set_real(REAR_WHEEL, rear.wheel).unwrap();
}

fn v(body: f64, wheel: f64) -> AxleVelocities {
    AxleVelocities { body, wheel }
}

/// Velocity sets: ordinary ones, the damper at rest (v_r = 0), and for the default dampings
/// and skyhook (c_sky = 2500, c_min = 100, c_max = 5000) the clamp's edges: the demand
/// exactly c_min·|v_r| and c_max·|v_r|, beyond them, and of the wrong sign.
fn velocity_sets() -> Vec<AxleVelocities> {
    vec![
        v(0.0, 0.0),
        v(0.2, -0.5),
        v(-0.3, 0.1),
        v(0.3, 0.3),    // v_r = 0
        v(-0.1, 0.0),   // skyhook: wanted c = 2500, within the limits
        v(0.04, -0.96), // skyhook: wanted c = 100 = c_min exactly
        v(0.08, -0.96), // skyhook: wanted c = 192, within
        v(0.01, -0.99), // skyhook: wanted c = 25 < c_min
        v(0.2, 0.1),    // skyhook: wanted c = 5000 = c_max exactly
        v(0.2, 0.15),   // skyhook: wanted c = 10000 > c_max
        v(0.2, 0.3),    // skyhook: wrong sign (would push while compressing): c_min
        v(1e-300, 0.0), // tiny v_r
    ]
}

#[test]
fn forces_are_the_cores_for_every_law_and_actuator() {
    for law in ControlLaw::ALL {
        for semi_active in [false, true] {
            let control = Control {
                law,
                semi_active,
                ..Control::default()
            };
            let mut m = controller(&control);
            let sets = velocity_sets();
            for (front, rear) in sets.iter().zip(sets.iter().rev()) {
                set_velocities(&mut m, *front, *rear);
                assert_eq!(
                    m.real(FRONT_FORCE).unwrap().to_bits(),
                    control.force(*front).to_bits(),
                    "{law} semi-active {semi_active} front {front:?}"
                );
                assert_eq!(
                    m.real(REAR_FORCE).unwrap().to_bits(),
                    control.force(*rear).to_bits(),
                    "{law} semi-active {semi_active} rear {rear:?}"
                );
            }
        }
    }
}

#[test]
fn the_semi_active_clamp_edges_give_the_documented_forces() {
    let control = Control {
        law: ControlLaw::Skyhook,
        semi_active: true,
        ..Control::default()
    };
    let mut m = controller(&control);
    let force = |m: &mut SuspensionController, body: f64, wheel: f64| {
        set_velocities(m, v(body, wheel), v(0.0, 0.0));
        m.real(FRONT_FORCE).unwrap()
    };
    // At rest: no force whatever the demand.
    assert_eq!(force(&mut m, 0.3, 0.3), 0.0);
    // Within the limits the demand passes: F = -2500·(-0.1).
    assert!((force(&mut m, -0.1, 0.0) - 250.0).abs() < 1e-9);
    // Wrong sign (extending needs a pull): c_min·|v_r|.
    assert!((force(&mut m, 0.2, 0.3) - 100.0 * 0.1).abs() < 1e-9);
    // Beyond c_max: c_max.
    assert!((force(&mut m, 0.2, 0.15) - -5000.0 * 0.05).abs() < 1e-9);
    // The rear axle saw zero velocities throughout.
    assert_eq!(m.real(REAR_FORCE).unwrap(), 0.0);
}

#[test]
fn non_finite_inputs_are_refused_and_the_last_good_value_stays() {
    let mut m = controller(&Control {
        law: ControlLaw::Hybrid,
        ..Control::default()
    });
    m.set_real(REAR_WHEEL, 0.25).unwrap();
    let before = m.real(REAR_FORCE).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let error = m.set_real(REAR_WHEEL, bad).unwrap_err();
        assert!(
            error.message.contains("rear.wheelVelocity") && error.message.contains("finite"),
            "{error}"
        );
        assert_eq!(m.real(REAR_WHEEL).unwrap(), 0.25);
        assert_eq!(m.real(REAR_FORCE).unwrap(), before);
    }
}

#[test]
fn parameters_are_checked_with_the_cores_rules() {
    let mut m = SuspensionController::new(Interface::CoSimulation);
    let error = m.set_real(vr("control.skyhookDamping"), -1.0).unwrap_err();
    assert_eq!(
        error.message,
        "invalid value -1 for `control.skyhookDamping`: must be a finite number greater than \
         or equal to 0"
    );
    let error = m.set_real(vr("control.maxDamping"), f64::NAN).unwrap_err();
    assert!(error.message.contains("control.maxDamping") && error.message.contains("NaN"));
    assert_eq!(m.real(vr("control.skyhookDamping")).unwrap(), 2500.0);
    assert_eq!(m.real(vr("control.maxDamping")).unwrap(), 5000.0);
    for bad in [0, 5, -1] {
        let error = m.set_integer(vr("control.law"), bad).unwrap_err();
        assert!(
            error.message.contains("control.law")
                && error.message.contains("1 (passive), 2 (skyhook)"),
            "{error}"
        );
    }
    assert_eq!(m.integer(vr("control.law")), 1);
    m.set_integer(vr("control.law"), 4).unwrap();
    assert_eq!(m.integer(vr("control.law")), 4);
    assert!(!m.boolean(vr("control.semiActive")).unwrap());
    m.set_boolean(vr("control.semiActive"), true).unwrap();
    assert!(m.boolean(vr("control.semiActive")).unwrap());
}

#[test]
fn min_above_max_is_refused_at_the_end_of_initialization_only() {
    let mut m = SuspensionController::new(Interface::CoSimulation);
    m.set_integer(vr("control.law"), 2).unwrap();
    m.set_boolean(vr("control.semiActive"), true).unwrap();
    // One at a time, in an order that passes through min > max: each setter accepts.
    m.set_real(vr("control.minDamping"), 6000.0).unwrap();
    // Reading a force meanwhile never clamps with c_min > c_max (f64::clamp would panic).
    m.set_real(FRONT_BODY, 0.2).unwrap();
    let meanwhile = m.real(FRONT_FORCE).unwrap();
    assert!(meanwhile.is_finite());
    let error = m.exit_initialization().unwrap_err();
    assert!(
        error.message.contains("`control.minDamping` = 6000")
            && error.message.contains("`control.maxDamping` = 5000"),
        "{error}"
    );
    m.set_real(vr("control.maxDamping"), 7000.0).unwrap();
    m.exit_initialization().unwrap();
    let expected = Control {
        law: ControlLaw::Skyhook,
        semi_active: true,
        min_damping: 6000.0,
        max_damping: 7000.0,
        ..Control::default()
    };
    assert_eq!(m.control(), expected);
    assert_eq!(m.real(FRONT_FORCE).unwrap(), expected.force(v(0.2, 0.0)));
}

#[test]
fn during_initialization_forces_follow_the_values_set() {
    let mut m = SuspensionController::new(Interface::CoSimulation);
    m.set_real(FRONT_BODY, 0.1).unwrap();
    assert_eq!(m.real(FRONT_FORCE).unwrap(), 0.0); // passive by default
    m.set_integer(vr("control.law"), 2).unwrap();
    assert_eq!(m.real(FRONT_FORCE).unwrap(), -250.0);
}

#[test]
fn do_step_only_advances_the_time() {
    let mut m = controller(&Control {
        law: ControlLaw::Skyhook,
        ..Control::default()
    });
    m.set_real(FRONT_BODY, 0.1).unwrap();
    let before = m.real(FRONT_FORCE).unwrap();
    m.do_step(0.0, 0.25).unwrap();
    m.do_step(0.25, 1e-6).unwrap();
    assert_eq!(m.time(), 0.25 + 1e-6);
    assert_eq!(m.real(FRONT_FORCE).unwrap(), before);
}

#[test]
fn directional_derivatives_are_the_local_slopes_of_the_law() {
    for law in ControlLaw::ALL {
        for semi_active in [false, true] {
            let control = Control {
                law,
                semi_active,
                ..Control::default()
            };
            let mut m = controller(&control);
            let (sky, ground) = control.gains();
            for (body, wheel) in [(0.2, -0.5), (-0.3, 0.1), (0.01, -0.99), (0.2, 0.15)] {
                set_velocities(&mut m, v(body, wheel), v(wheel, body));
                let d_body = m.partial_derivative(FRONT_FORCE, FRONT_BODY).unwrap();
                let d_wheel = m.partial_derivative(FRONT_FORCE, FRONT_WHEEL).unwrap();
                if !semi_active {
                    assert_eq!((d_body, d_wheel), (-sky, ground));
                }
                // Away from kinks the slope is the finite difference of the core's force.
                let h = 1e-7;
                let fd_body = (control.force(v(body + h, wheel))
                    - control.force(v(body - h, wheel)))
                    / (2.0 * h);
                let fd_wheel = (control.force(v(body, wheel + h))
                    - control.force(v(body, wheel - h)))
                    / (2.0 * h);
                assert!(
                    (d_body - fd_body).abs() < 1e-4 * (1.0 + fd_body.abs()),
                    "{law} {semi_active} ({body}, {wheel}): {d_body} vs {fd_body}"
                );
                assert!(
                    (d_wheel - fd_wheel).abs() < 1e-4 * (1.0 + fd_wheel.abs()),
                    "{law} {semi_active} ({body}, {wheel}): {d_wheel} vs {fd_wheel}"
                );
                // The other axle's inputs do not enter.
                assert_eq!(m.partial_derivative(FRONT_FORCE, REAR_BODY).unwrap(), 0.0);
                assert_eq!(m.partial_derivative(REAR_FORCE, FRONT_WHEEL).unwrap(), 0.0);
            }
        }
    }
    let m = controller(&Control::default());
    assert!(m.partial_derivative(FRONT_BODY, FRONT_BODY).is_err());
    assert!(
        m.partial_derivative(FRONT_FORCE, vr("control.skyhookDamping"))
            .is_err()
    );
}

#[test]
fn clamped_pieces_have_the_dampings_slopes() {
    let control = Control {
        law: ControlLaw::Skyhook,
        semi_active: true,
        ..Control::default()
    };
    assert_eq!(force_gradient(&control, v(0.01, -0.99)), (-100.0, 100.0));
    assert_eq!(force_gradient(&control, v(0.2, 0.15)), (-5000.0, 5000.0));
    assert_eq!(force_gradient(&control, v(-0.1, 0.0)), (-2500.0, 0.0));
    // At rest with a demand: one of the one-sided slopes, c_min's.
    assert_eq!(force_gradient(&control, v(0.3, 0.3)), (-100.0, 100.0));
    // At the origin the demand's piece touches: the law's.
    assert_eq!(force_gradient(&control, v(0.0, 0.0)), (-2500.0, 0.0));
}

#[test]
fn a_serialized_model_comes_back_bit_for_bit() {
    let mut m = controller(&Control {
        law: ControlLaw::Groundhook,
        semi_active: true,
        groundhook_damping: 1234.5,
        min_damping: 50.0,
        max_damping: 4000.0,
        ..Control::default()
    });
    set_velocities(&mut m, v(0.1, -0.7), v(-0.2, 0.4));
    m.do_step(0.0, 0.125).unwrap();
    let mut bytes = Vec::new();
    m.serialize(&mut bytes);
    let copy = SuspensionController::deserialize(&bytes).unwrap();
    assert_eq!(copy, m);
    assert_eq!(
        copy.real(FRONT_FORCE).unwrap(),
        m.real(FRONT_FORCE).unwrap()
    );
    assert_eq!(copy.time(), 0.125);
    // Before initialization too (the flag travels).
    let mut fresh = SuspensionController::new(Interface::ModelExchange);
    fresh.set_real(vr("control.minDamping"), 9000.0).unwrap();
    let mut early = Vec::new();
    fresh.serialize(&mut early);
    assert_eq!(SuspensionController::deserialize(&early).unwrap(), fresh);
    // Truncated, trailing, foreign, other version.
    assert!(SuspensionController::deserialize(&bytes[..bytes.len() - 1]).is_err());
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(SuspensionController::deserialize(&longer).is_err());
    let mut foreign = bytes.clone();
    foreign[0] = b'X';
    assert!(
        SuspensionController::deserialize(&foreign)
            .unwrap_err()
            .message
            .contains("tag")
    );
    let mut version = bytes.clone();
    version[8] = 9;
    assert!(
        SuspensionController::deserialize(&version)
            .unwrap_err()
            .message
            .contains("format 9")
    );
}
