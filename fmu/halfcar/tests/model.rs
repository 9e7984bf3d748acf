//! The HalfCar model behind the C functions, through the `Model` trait: exact stepping over
//! the road-sample grid whatever the step, state serialisation, refused values.

use fmi2_export::{Interface, Model};
use halfcar_core::control::AxleVelocities;
use halfcar_core::model::InputKind;
use halfcar_core::params::Parameters;
use halfcar_core::road::Road;
use halfcar_core::simulation::{InitialState, simulate};
use halfcar_core::{ControlLaw, Signal};
use halfcar_fmu::HalfCar;
use halfcar_fmu::variables::{Variable, output_signals, parameter_reference};

fn outputs(m: &HalfCar) -> Vec<f64> {
    output_signals()
        .map(|s| m.real(vr(Variable::Signal(s))).unwrap())
        .collect()
}

fn vr(v: Variable) -> u32 {
    v.value_reference().unwrap()
}

/// The reference outputs at sample k, in the FMU's output order.
fn expected_outputs(values: &[f64; halfcar_core::model::SIGNALS]) -> Vec<f64> {
    output_signals().map(|s| values[s.index()]).collect()
}

fn parameter(key: &str) -> u32 {
    parameter_reference(key).expect("a parameter of the FMU")
}

#[test]
fn steps_of_any_length_reproduce_the_core_simulation() {
    let p = Parameters::default();
    let reference = simulate(
        &p,
        &Road::from_parameters(&p.road, None).unwrap(),
        1e-3,
        1.46,
        InitialState::Rest,
        None,
    )
    .unwrap();
    let peak: Vec<f64> = output_signals()
        .map(|s| {
            reference
                .column(s)
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()))
        })
        .collect();
    for step in [1e-3, 7.3e-3, 0.73e-3, 0.146_f64] {
        let mut m = HalfCar::new(Interface::CoSimulation);
        m.setup_experiment(0.0, None);
        m.exit_initialization().unwrap();
        let n = (1.46 / step).round() as usize;
        for k in 0..n {
            m.do_step(k as f64 * step, step).unwrap();
            let t = (k + 1) as f64 * step;
            let sample = (t / 1e-3).round();
            if (t / 1e-3 - sample).abs() < 1e-9 {
                let expected = expected_outputs(&reference.values[sample as usize]);
                for (i, (a, e)) in outputs(&m).iter().zip(&expected).enumerate() {
                    assert!(
                        (a - e).abs() <= 1e-9 * peak[i],
                        "h {step} t {t} signal {i}: {a} vs {e}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_serialized_model_continues_bit_for_bit() {
    let mut m = HalfCar::new(Interface::CoSimulation);
    m.set_real(parameter("body.mass"), 1700.0).unwrap();
    m.set_integer(parameter("road.source"), 2).unwrap();
    m.setup_experiment(0.0, None);
    m.exit_initialization().unwrap();
    for k in 0..100 {
        m.do_step(f64::from(k) * 2.3e-3, 2.3e-3).unwrap();
    }
    let mut bytes = Vec::new();
    m.serialize(&mut bytes);
    let mut copy = HalfCar::deserialize(&bytes).unwrap();
    for k in 100..200 {
        m.do_step(f64::from(k) * 2.3e-3, 2.3e-3).unwrap();
        copy.do_step(f64::from(k) * 2.3e-3, 2.3e-3).unwrap();
        assert_eq!(outputs(&m), outputs(&copy));
    }
    assert!(HalfCar::deserialize(&bytes[..bytes.len() - 1]).is_err());
    assert!(
        HalfCar::deserialize(b"HALFCAR\0\x09\0\0\0")
            .unwrap_err()
            .message
            .contains("format 9")
    );
    let mut foreign = bytes.clone();
    foreign[0] = b'X';
    assert!(
        HalfCar::deserialize(&foreign)
            .unwrap_err()
            .message
            .contains("tag")
    );
}

#[test]
fn refused_values_leave_the_last_good_one() {
    let mut m = HalfCar::new(Interface::CoSimulation);
    let mass = parameter("body.mass");
    let error = m.set_real(mass, -3.0).unwrap_err();
    assert!(
        error.message.contains("body.mass") && error.message.contains("-3"),
        "{error}"
    );
    assert_eq!(m.real(mass).unwrap(), 1500.0);
    let error = m.set_integer(parameter("road.source"), 0).unwrap_err();
    assert!(error.message.contains("1 (Gillespie)"), "{error}");
    assert_eq!(m.integer(parameter("road.source")), 1);
    let error = m
        .set_real(parameter("road.sampleInterval"), 0.5)
        .unwrap_err();
    assert!(error.message.contains("at most 0.1"), "{error}");
    let error = m.do_step(0.0, 5.0e4).unwrap_err();
    assert!(error.message.contains("road samples"), "{error}");
    assert_eq!(m.time(), 0.0);
}

/// The built-in semi-active law is the core's: the FMU with `control.*` set equals
/// `halfcar simulate` of the same car, and equals the passive FMU driven from outside by the
/// core's control law from the outputs at each step (what a master does with
/// SuspensionController.fmu), to rounding.
#[test]
fn a_semi_active_car_equals_the_plant_driven_by_the_law_step_by_step() {
    let mut p = Parameters::default();
    p.control.law = ControlLaw::Skyhook;
    p.control.semi_active = true;
    let dt = 1e-3;
    let reference = simulate(
        &p,
        &Road::from_parameters(&p.road, None).unwrap(),
        dt,
        2.0,
        InitialState::Rest,
        None,
    )
    .unwrap();
    let mut internal = HalfCar::new(Interface::CoSimulation);
    internal.set_integer(parameter("control.law"), 2).unwrap();
    internal
        .set_boolean(parameter("control.semiActive"), true)
        .unwrap();
    let mut plant = HalfCar::new(Interface::CoSimulation);
    for m in [&mut internal, &mut plant] {
        m.setup_experiment(0.0, None);
        m.exit_initialization().unwrap();
    }
    let body = |m: &HalfCar, s: Signal| m.real(vr(Variable::Signal(s))).unwrap();
    let peak = reference
        .column(Signal::BodyBounceAcceleration)
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let mut largest_force = 0.0f64;
    for k in 0..2000 {
        let t = k as f64 * dt;
        // The master reads the plant's velocities and feeds the law's forces back.
        let front = p.control.force(AxleVelocities {
            body: body(&plant, Signal::FrontBodyVelocity),
            wheel: body(&plant, Signal::FrontWheelVelocity),
        });
        let rear = p.control.force(AxleVelocities {
            body: body(&plant, Signal::RearBodyVelocity),
            wheel: body(&plant, Signal::RearWheelVelocity),
        });
        largest_force = largest_force.max(front.abs());
        plant
            .set_real(vr(Variable::Input(InputKind::FrontActuatorForce)), front)
            .unwrap();
        plant
            .set_real(vr(Variable::Input(InputKind::RearActuatorForce)), rear)
            .unwrap();
        let expected = reference.values[k][Signal::BodyBounceAcceleration.index()];
        for m in [&internal, &plant] {
            let got = body(m, Signal::BodyBounceAcceleration);
            assert!(
                (got - expected).abs() <= 1e-9 * peak,
                "t {t}: {got} vs {expected}"
            );
        }
        internal.do_step(t, dt).unwrap();
        plant.do_step(t, dt).unwrap();
    }
    assert!(largest_force > 10.0, "the law did act: {largest_force} N");
}

#[test]
fn the_damping_range_is_checked_when_initialization_ends() {
    let mut m = HalfCar::new(Interface::CoSimulation);
    // Each value alone is valid; set in this order they pass through c_min > c_max.
    m.set_real(parameter("control.minDamping"), 6000.0).unwrap();
    let error = m.exit_initialization().unwrap_err();
    assert!(
        error.message.contains("control.minDamping")
            && error.message.contains("control.maxDamping"),
        "{error}"
    );
    m.set_real(parameter("control.maxDamping"), 7000.0).unwrap();
    m.exit_initialization().unwrap();
}

/// road.nuMin is a parameter of HalfCar.fmu (value reference 131, after every older one):
/// the road under the tyres is the core's road with that floor, and a floor above the top
/// line is refused when initialization ends, naming both keys.
#[test]
fn the_road_floor_is_a_parameter_checked_when_initialization_ends() {
    assert_eq!(parameter("road.nuMin"), 131);
    assert_eq!(parameter("control.maxDamping"), 130);
    let mut m = HalfCar::new(Interface::CoSimulation);
    m.set_real(parameter("road.nuMin"), 0.6).unwrap();
    let error = m.exit_initialization().unwrap_err();
    assert!(
        error.message.contains("road.nuMin") && error.message.contains("road.harmonics"),
        "{error}"
    );
    // A 1 km road of 1000 lines with the floor at 0.02 cycles/m: the core's road.
    m.set_real(parameter("road.length"), 1000.0).unwrap();
    m.set_integer(parameter("road.harmonics"), 1000).unwrap();
    m.set_real(parameter("road.nuMin"), 0.02).unwrap();
    m.setup_experiment(0.0, None);
    m.exit_initialization().unwrap();
    let mut p = Parameters::default();
    p.road.length = 1000.0;
    p.road.harmonics = 1000;
    p.road.lowest_wavenumber = 0.02;
    let road = Road::from_parameters(&p.road, None).unwrap();
    let front = vr(Variable::Signal(Signal::FrontRoadElevation));
    for k in 1..=50 {
        m.do_step(f64::from(k - 1) * 0.01, 0.01).unwrap();
        let x = p.road.speed * f64::from(k) * 0.01;
        let z = m.real(front).unwrap();
        assert!((z - road.elevation(x)).abs() < 1e-12, "x {x}: {z}");
    }
}

#[test]
fn a_failed_multi_value_set_changes_nothing() {
    let mut m = HalfCar::new(Interface::CoSimulation);
    let (mass, damping) = (parameter("body.mass"), parameter("front.damping"));
    let result = m.all_or_nothing(&mut |m: &mut HalfCar| {
        m.set_real(mass, 1700.0)?;
        m.set_real(damping, -1.0)
    });
    assert!(result.is_err());
    assert_eq!(m.real(mass).unwrap(), 1500.0);
    m.setup_experiment(0.0, None);
    m.exit_initialization().unwrap();
    let force = vr(Variable::Input(InputKind::FrontActuatorForce));
    let pitch = vr(Variable::Input(InputKind::BodyPitchMoment));
    let result = m.all_or_nothing(&mut |m: &mut HalfCar| {
        m.set_real(force, 250.0)?;
        m.set_real(pitch, f64::NAN)
    });
    let error = result.unwrap_err();
    assert!(error.message.contains("body.pitchMoment"), "{error}");
    assert_eq!(m.real(force).unwrap(), 0.0);
}

/// A master that adds up its time (t += h) drifts off the grid t = k·h by rounding (1.7e-5
/// of an interval after 10^6 steps of 1 ms); it must still take the fixed-step path and give
/// the results of a master that computes t = k·h, bit for bit.
#[test]
fn a_master_that_adds_up_its_time_equals_one_that_multiplies() {
    let car = |semi_active: bool| {
        let mut m = HalfCar::new(Interface::CoSimulation);
        if semi_active {
            m.set_integer(parameter("control.law"), 2).unwrap();
            m.set_boolean(parameter("control.semiActive"), true)
                .unwrap();
        }
        m
    };
    for (name, semi_active) in [("passive", false), ("semi-active", true)] {
        let (mut adding, mut multiplying) = (car(semi_active), car(semi_active));
        for m in [&mut adding, &mut multiplying] {
            m.setup_experiment(0.0, None);
            m.exit_initialization().unwrap();
        }
        let h = 1e-3;
        let steps = if name == "passive" {
            1_000_000
        } else {
            200_000
        };
        let mut t = 0.0_f64;
        for k in 0..steps {
            adding.do_step(t, h).unwrap();
            t += h;
            multiplying.do_step(f64::from(k) * h, h).unwrap();
            if k % 10_000 == 0 || k == steps - 1 {
                assert_eq!(outputs(&adding), outputs(&multiplying), "{name} step {k}");
            }
        }
        let drift = (t / h - f64::from(steps)).abs();
        assert!(
            drift > 1e-9,
            "{name}: the clock drifted by {drift} intervals"
        );
        let (mut a, mut b) = (vec![0.0; 8], vec![0.0; 8]);
        adding.continuous_states(&mut a);
        multiplying.continuous_states(&mut b);
        assert_eq!(a, b, "{name}");
        assert!(a.iter().any(|v| *v != 0.0));
    }
}

/// fmi2GetReal resolves an output's value reference by a table built at compile time; it
/// must say what `Variable::of` says for every value reference, output or not.
#[test]
fn the_output_table_agrees_with_the_variable_table() {
    for vr in 0..=200 {
        let expected = match Variable::of(vr) {
            Some(Variable::Signal(signal)) => Some(signal.index()),
            _ => None,
        };
        assert_eq!(Variable::output_index(vr), expected, "value reference {vr}");
    }
    let outputs: Vec<usize> = output_signals().map(Signal::index).collect();
    let listed: Vec<usize> = (0..=200).filter_map(Variable::output_index).collect();
    assert_eq!(listed, outputs);
}
