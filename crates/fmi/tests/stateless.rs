//! A second toy model through the exported C functions (`export_fmi2!`): no continuous
//! states, a Real input `u` fed straight through to the output `y = gain·u` (clipped to
//! ±limit when the Boolean parameter `saturate` is on). It drives both interfaces with
//! nx = 0 and NULL arrays, the Boolean functions, and multi-value sets that must apply all
//! or nothing.

use fmi2_export::description::{
    Capabilities, Causality, DefaultExperiment, DependencyKind, ModelDescription, ScalarVariable,
    Unknown, Variability, VariableType,
};
use fmi2_export::state_bytes::{Reader, Writer};
use fmi2_export::types::{fmi2Component, fmi2EventInfo};
use fmi2_export::{Interface, Model, ModelError};
use fmi2_host::{Calls, Host};

use fmi2_export::types::fmi2Status::{fmi2Error, fmi2OK};

const U: u32 = 1;
const Y: u32 = 2;
const GAIN: u32 = 3;
const LIMIT: u32 = 1;
const SATURATE: u32 = 1;

#[derive(Debug, Clone, PartialEq)]
struct Amplifier {
    u: f64,
    gain: f64,
    limit: i32,
    saturate: bool,
    time: f64,
}

fn real(start: Option<f64>) -> VariableType {
    VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start,
        min: None,
        max: None,
        derivative: None,
    }
}

fn variable(
    name: &str,
    vr: u32,
    c: Causality,
    v: Variability,
    kind: VariableType,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality: c,
        variability: v,
        initial: None,
        kind,
    }
}

impl Amplifier {
    fn y(&self) -> f64 {
        let y = self.gain * self.u;
        if self.saturate {
            y.clamp(-f64::from(self.limit), f64::from(self.limit))
        } else {
            y
        }
    }
}

impl Model for Amplifier {
    fn description() -> ModelDescription {
        ModelDescription {
            model_name: "Amplifier".into(),
            model_identifier: "Amplifier".into(),
            description: String::new(),
            version: "1".into(),
            generation_tool: "test".into(),
            capabilities: Capabilities {
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                ..Capabilities::default()
            },
            units: vec![],
            enumerations: vec![],
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
            },
            variables: vec![
                variable(
                    "u",
                    U,
                    Causality::Input,
                    Variability::Continuous,
                    real(Some(0.0)),
                ),
                variable(
                    "y",
                    Y,
                    Causality::Output,
                    Variability::Continuous,
                    real(None),
                ),
                variable(
                    "gain",
                    GAIN,
                    Causality::Parameter,
                    Variability::Fixed,
                    real(Some(1.0)),
                ),
                variable(
                    "limit",
                    LIMIT,
                    Causality::Parameter,
                    Variability::Tunable,
                    VariableType::Integer {
                        start: Some(10),
                        min: Some(0),
                        max: None,
                    },
                ),
                variable(
                    "saturate",
                    SATURATE,
                    Causality::Parameter,
                    Variability::Tunable,
                    VariableType::Boolean { start: Some(false) },
                ),
            ],
            outputs: vec![Unknown {
                value_reference: Y,
                dependencies: Some(vec![(U, DependencyKind::Dependent)]),
                write_kinds: true,
            }],
            derivatives: vec![],
            initial_unknowns: vec![Unknown {
                value_reference: Y,
                dependencies: None,
                write_kinds: false,
            }],
        }
    }
    fn guid() -> &'static str {
        "{gain}"
    }
    fn new(_: Interface) -> Self {
        Amplifier {
            u: 0.0,
            gain: 1.0,
            limit: 10,
            saturate: false,
            time: 0.0,
        }
    }
    fn setup_experiment(&mut self, start: f64, _: Option<f64>) {
        self.time = start;
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn real(&self, vr: u32) -> Result<f64, ModelError> {
        Ok(match vr {
            U => self.u,
            Y => self.y(),
            _ => self.gain,
        })
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        if !value.is_finite() {
            return Err(format!("value {value} must be finite").into());
        }
        if vr == U {
            self.u = value;
        } else if value < 0.0 {
            return Err(format!("gain {value} must not be negative").into());
        } else {
            self.gain = value;
        }
        Ok(())
    }
    fn integer(&self, _: u32) -> i32 {
        self.limit
    }
    fn set_integer(&mut self, _: u32, value: i32) -> Result<(), ModelError> {
        if value < 0 {
            return Err(format!("limit {value} must not be negative").into());
        }
        self.limit = value;
        Ok(())
    }
    fn boolean(&self, _: u32) -> Result<bool, ModelError> {
        Ok(self.saturate)
    }
    fn set_boolean(&mut self, _: u32, value: bool) -> Result<(), ModelError> {
        self.saturate = value;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn set_time(&mut self, t: f64) {
        self.time = t;
    }
    fn continuous_states(&self, out: &mut [f64]) {
        assert!(out.is_empty(), "no states");
    }
    fn set_continuous_states(&mut self, states: &[f64]) {
        assert!(states.is_empty(), "no states");
    }
    fn derivatives(&self, out: &mut [f64]) -> Result<(), ModelError> {
        assert!(out.is_empty(), "no states");
        Ok(())
    }
    fn do_step(&mut self, current: f64, step: f64) -> Result<(), ModelError> {
        self.time = current + step;
        Ok(())
    }
    fn set_input_derivative(&mut self, _: u32, _: i32, _: f64) -> Result<(), ModelError> {
        Err("inputs are not interpolated".into())
    }
    fn output_derivative(&self, _: u32, _: i32) -> Result<f64, ModelError> {
        Ok(0.0)
    }
    fn partial_derivative(&self, _: u32, _: u32) -> Result<f64, ModelError> {
        Ok(self.gain)
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        let mut w = Writer::new(out);
        for v in [self.u, self.gain, self.time] {
            w.f64(v);
        }
        w.i32(self.limit);
        w.flag(self.saturate);
    }
    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut r = Reader::new(bytes);
        let (u, gain, time) = (r.f64()?, r.f64()?, r.f64()?);
        let limit = r.i32()?;
        let saturate = r.flag("saturate")?;
        if !r.is_done() {
            return Err("trailing bytes".into());
        }
        Ok(Amplifier {
            u,
            gain,
            limit,
            saturate,
            time,
        })
    }
}

fmi2_export::export_fmi2!(crate::Amplifier);
use fmi2_exports::*;

/// An instance of `Amplifier` for `fmu_type` (0 model exchange, 1 co-simulation), logging into
/// `log`, which must outlive it.
fn instantiate(fmu_type: i32, log: &Host) -> fmi2Component {
    // SAFETY: fmi2Instantiate is the layer's; every test frees its instance before `log` goes.
    let c = unsafe { log.instantiate(fmi2Instantiate, fmu_type, "gain", "{gain}") };
    assert!(!c.is_null(), "{log:?}");
    c
}

/// The calls of fmi2_host on `c`, through this library's exported functions.
///
/// # Safety
/// `c` is NULL or a live instance of `Amplifier`.
unsafe fn calls(c: fmi2Component) -> Calls {
    unsafe { Calls::new(exported_functions(), c) }
}

#[test]
fn the_description_is_legal_with_no_states() {
    let d = Amplifier::description();
    assert_eq!(d.validate(), Ok(()));
    assert!(d.states().is_empty());
    let xml = d.to_xml();
    assert!(!xml.contains("<Derivatives"), "{xml}");
    assert!(xml.contains(r#"numberOfEventIndicators="0""#), "{xml}");
    assert!(xml.contains(r#"<Boolean start="false"/>"#), "{xml}");
    assert!(
        xml.contains(r#"<Unknown index="2" dependencies="1" dependenciesKind="dependent"/>"#),
        "{xml}"
    );
}

#[test]
#[allow(clippy::too_many_lines)] // one instance through every state, each refusal checked
fn co_simulation_with_no_states_and_a_boolean_parameter() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        // Booleans: any non-zero int is true, read back as fmi2True.
        let two = 2;
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const two), fmi2OK);
        // fmi2GetBoolean is not allowed before initialization mode (the standard's table).
        let mut b = [-99];
        assert_eq!(fmi2GetBoolean(c, &SATURATE, 1, b.as_mut_ptr()), fmi2Error);
        assert!(
            log.last_message()
                .contains("not allowed in the instantiated state")
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(calls(c).boolean(SATURATE), 1);
        let limit = 3;
        assert_eq!(fmi2SetInteger(c, &LIMIT, 1, &raw const limit), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);

        // Direct feedthrough, no states: y follows u at once, clipped while saturating.
        let u = 5.0;
        assert_eq!(fmi2SetReal(c, &U, 1, &raw const u), fmi2OK);
        assert_eq!(calls(c).real(Y), 3.0);
        let off = 0;
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const off), fmi2OK);
        assert_eq!(calls(c).real(Y), 5.0);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, 1), fmi2OK);
        assert_eq!(calls(c).real(Y), 5.0);

        // Wrong type, unknown value reference, NULL arrays with nvr > 0.
        let unknown = 9;
        assert_eq!(
            fmi2GetBoolean(c, &raw const unknown, 1, b.as_mut_ptr()),
            fmi2Error
        );
        assert!(
            log.last_message()
                .contains("no Boolean variable has value reference 9")
        );
        assert_eq!(fmi2GetBoolean(c, &GAIN, 1, b.as_mut_ptr()), fmi2Error);
        assert!(
            log.last_message()
                .contains("value reference 3 is gain, of type Real, not Boolean"),
            "{}",
            log.last_message()
        );
        assert_eq!(fmi2SetBoolean(c, &GAIN, 1, &raw const off), fmi2Error);
        assert_eq!(
            fmi2GetBoolean(c, &SATURATE, 1, std::ptr::null_mut()),
            fmi2Error
        );
        assert!(
            log.last_message()
                .contains("fmi2GetBoolean: value is NULL but its length is 1")
        );
        assert_eq!(
            fmi2SetBoolean(c, std::ptr::null(), 1, &raw const off),
            fmi2Error
        );
        assert!(
            log.last_message()
                .contains("fmi2SetBoolean: vr is NULL but its length is 1")
        );
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, std::ptr::null()), fmi2Error);
        assert_eq!(
            fmi2GetBoolean(c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(
            fmi2SetBoolean(c, std::ptr::null(), 0, std::ptr::null()),
            fmi2OK
        );

        // Saved states, in memory and serialised, bring the Boolean back.
        let mut state = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &raw mut state), fmi2OK);
        let on = 1;
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const on), fmi2OK);
        assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
        assert_eq!(calls(c).boolean(SATURATE), 0);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &raw mut size), fmi2OK);
        let mut bytes = vec![0; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const on), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.2, 0.1, 1), fmi2OK);
        let mut restored = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &raw mut restored),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(c, restored), fmi2OK);
        assert_eq!(calls(c).boolean(SATURATE), 0);
        assert!((get_real_status(c) - 0.2).abs() < 1e-15);
        assert_eq!(fmi2DoStep(c, 0.2, 0.1, 1), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &raw mut state), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &raw mut restored), fmi2OK);

        // The model-exchange functions are refused for a co-simulation instance.
        assert_eq!(
            fmi2GetContinuousStates(c, std::ptr::null_mut(), 0),
            fmi2Error
        );
        assert_eq!(fmi2Terminate(c), fmi2OK);
        assert_eq!(calls(c).boolean(SATURATE), 0);
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const on), fmi2Error);
        assert!(
            log.last_message()
                .contains("not allowed in the terminated state")
        );
        fmi2FreeInstance(c);
    }
}

unsafe fn get_real_status(c: fmi2Component) -> f64 {
    let mut t = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetRealStatus(c, fmi2_export::types::FMI2_LAST_SUCCESSFUL_TIME, &raw mut t) },
        fmi2OK
    );
    t
}

#[test]
fn model_exchange_with_no_states_accepts_nx_zero_and_null_arrays() {
    let log = Host::new();
    let c = instantiate(0, &log);
    unsafe {
        let null = std::ptr::null_mut::<f64>();
        assert_eq!(fmi2GetNominalsOfContinuousStates(c, null, 0), fmi2OK);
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
        assert_eq!(info.newDiscreteStatesNeeded, 0);
        let on = 1;
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const on), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
        for k in 1..=3 {
            let t = f64::from(k) * 0.1;
            assert_eq!(fmi2SetTime(c, t), fmi2OK);
            assert_eq!(fmi2SetContinuousStates(c, std::ptr::null(), 0), fmi2OK);
            assert_eq!(fmi2GetDerivatives(c, null, 0), fmi2OK);
            assert_eq!(fmi2GetEventIndicators(c, null, 0), fmi2OK);
            assert_eq!(fmi2GetContinuousStates(c, null, 0), fmi2OK);
            assert_eq!(fmi2GetNominalsOfContinuousStates(c, null, 0), fmi2OK);
            let u = 4.0 * t * 10.0;
            assert_eq!(fmi2SetReal(c, &U, 1, &raw const u), fmi2OK);
            assert_eq!(calls(c).real(Y), u.min(10.0));
            let (mut event, mut terminate) = (1, 1);
            assert_eq!(
                fmi2CompletedIntegratorStep(c, 1, &raw mut event, &raw mut terminate),
                fmi2OK
            );
            assert_eq!((event, terminate), (0, 0));
        }
        // nx must be the number of states, 0.
        let mut x = [0.0];
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 1), fmi2Error);
        assert!(
            log.last_message()
                .contains("nx = 1, but the model has 0 continuous states"),
            "{}",
            log.last_message()
        );
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), 1), fmi2Error);
        // Booleans are set only in event mode, not in continuous-time mode.
        let off = 0;
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const off), fmi2Error);
        assert!(
            log.last_message()
                .contains("not allowed in the continuous-time mode state")
        );
        assert_eq!(calls(c).boolean(SATURATE), 1);
        assert_eq!(fmi2EnterEventMode(c), fmi2OK);
        assert_eq!(fmi2SetBoolean(c, &SATURATE, 1, &raw const off), fmi2OK);
        assert_eq!(calls(c).boolean(SATURATE), 0);
        assert_eq!(fmi2DoStep(c, 0.3, 0.1, 1), fmi2Error);
        assert_eq!(fmi2Terminate(c), fmi2OK);
        assert_eq!(fmi2GetDerivatives(c, null, 0), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_set_of_several_values_is_all_or_nothing() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);

        // Real: the third value breaks the model's rule (gain ≥ 0), or names no Real.
        let vrs = [GAIN, U, GAIN];
        let values = [2.0, 3.0, -1.0];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 3, values.as_ptr()), fmi2Error);
        assert!(log.last_message().contains("gain -1 must not be negative"));
        assert_eq!((calls(c).real(GAIN), calls(c).real(U)), (1.0, 0.0));
        let vrs = [GAIN, U, 99];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 3, values.as_ptr()), fmi2Error);
        assert!(
            log.last_message()
                .contains("no Real variable has value reference 99")
        );
        assert_eq!((calls(c).real(GAIN), calls(c).real(U)), (1.0, 0.0));
        let vrs = [GAIN, U, Y];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 3, values.as_ptr()), fmi2Error);
        assert!(log.last_message().contains("it is calculated by the FMU"));
        assert_eq!((calls(c).real(GAIN), calls(c).real(U)), (1.0, 0.0));
        let values = [2.0, 3.0, 4.0];
        let vrs = [GAIN, U, GAIN];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 3, values.as_ptr()), fmi2OK);
        assert_eq!((calls(c).real(GAIN), calls(c).real(U)), (4.0, 3.0));

        // Integer: the third value breaks the model's rule (limit ≥ 0).
        let vrs = [LIMIT; 3];
        let values = [5, 6, -1];
        assert_eq!(
            fmi2SetInteger(c, vrs.as_ptr(), 3, values.as_ptr()),
            fmi2Error
        );
        assert!(log.last_message().contains("limit -1 must not be negative"));
        assert_eq!(calls(c).integer(LIMIT), 10);
        let vrs = [LIMIT, LIMIT, 7];
        assert_eq!(
            fmi2SetInteger(c, vrs.as_ptr(), 3, values.as_ptr()),
            fmi2Error
        );
        assert_eq!(calls(c).integer(LIMIT), 10);

        // Boolean: the third names no Boolean variable.
        let vrs = [SATURATE, SATURATE, 42];
        let values = [1, 1, 1];
        assert_eq!(
            fmi2SetBoolean(c, vrs.as_ptr(), 3, values.as_ptr()),
            fmi2Error
        );
        assert!(
            log.last_message()
                .contains("no Boolean variable has value reference 42")
        );
        assert_eq!(calls(c).boolean(SATURATE), 0);
        let vrs = [SATURATE; 3];
        assert_eq!(fmi2SetBoolean(c, vrs.as_ptr(), 3, values.as_ptr()), fmi2OK);
        assert_eq!(calls(c).boolean(SATURATE), 1);

        // After initialization a fixed parameter third in the list stops the whole call.
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let vrs = [U, U, GAIN];
        let values = [7.0, 8.0, 1.0];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 3, values.as_ptr()), fmi2Error);
        assert!(log.last_message().contains("it is a fixed parameter"));
        assert_eq!(calls(c).real(U), 3.0);
        fmi2FreeInstance(c);
    }
}

#[test]
fn do_step_accepts_rounding_only_in_the_communication_point() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, -0.3, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        // A master that counts t0 + n·h while the FMU adds h to each point: they part by
        // rounding only, and near 0 by ulps of the start time, not of the time.
        for n in 0..30 {
            let t = -0.3 + f64::from(n) * 0.1;
            assert_eq!(
                fmi2DoStep(c, t, 0.1, 1),
                fmi2OK,
                "{n}: {}",
                log.last_message()
            );
        }
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        // 1 µs off at time 0 is no rounding, however long the step.
        assert_eq!(fmi2DoStep(c, 1e-6, 1000.0, 1), fmi2Error);
        let message = log.last_message();
        assert!(
            message.contains("currentCommunicationPoint 1e-6 s is not the FMU's time 0.0 s"),
            "{message}"
        );
        assert_eq!(fmi2DoStep(c, -1e-9, 1.0, 1), fmi2Error);
        assert_eq!(fmi2DoStep(c, 1e-13, 1000.0, 1), fmi2OK);
        // Far out in time the tolerance is a few ulps of the time.
        assert!((get_real_status(c) - 1000.0).abs() < 1e-12);
        let t = get_real_status(c);
        assert_eq!(fmi2DoStep(c, t + 1e-9, 1.0, 1), fmi2Error);
        assert_eq!(
            fmi2DoStep(c, t * (1.0 + 4.0 * f64::EPSILON), 1.0, 1),
            fmi2OK
        );
        assert_eq!(fmi2DoStep(c, f64::NAN, 1.0, 1), fmi2Error);
        fmi2FreeInstance(c);
    }
}

/// Finding: values that overflowed were returned with fmi2OK. A model's result that is not
/// finite is refused by the layer, naming the variable, in a read of one value or of many,
/// and the finite values stay readable.
#[test]
fn a_result_that_is_not_finite_is_never_fmi2ok() {
    let log = Host::new();
    let c = instantiate(1, &log);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        let vrs = [GAIN, U];
        let values = [1e308, 1e308];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, values.as_ptr()), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        for vrs in [vec![Y], vec![U, Y, GAIN], vec![Y, Y]] {
            let mut out = vec![0.0; vrs.len()];
            assert_eq!(
                fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                fmi2Error,
                "{vrs:?}"
            );
            let message = log.last_message();
            assert!(
                message.contains("`y` evaluates to inf") && message.contains("not finite"),
                "{message}"
            );
        }
        assert_eq!(calls(c).real(U), 1e308);
        // Back in range, the same read is fmi2OK.
        let (u, one) = (U, 1.0);
        assert_eq!(fmi2SetReal(c, &raw const u, 1, &raw const one), fmi2OK);
        assert_eq!(calls(c).real(Y), 1e308);
        fmi2FreeInstance(c);
    }
}
