//! What a model's answer becomes at the C ABI: a toy model (ẋ = −k·x) that answers
//! fmi2Warning, fmi2Discard and fmi2Error through [`ModelError`], driven through its
//! exported functions; and the messages the layer logs for failing calls, each prefixed
//! with its function's name once.

mod common;
use common::{real, variable};
use fmi2_export::description::{
    Capabilities, Causality, DefaultExperiment, DependencyKind, Initial, ModelDescription, Unknown,
    Variability,
};
use fmi2_export::state_bytes::{Reader, Writer};
use fmi2_export::types::fmi2Status::{fmi2Discard, fmi2Error, fmi2OK, fmi2Warning};
use fmi2_export::types::{FMI2_LAST_SUCCESSFUL_TIME, fmi2Component, fmi2FMUstate, fmi2Status};
use fmi2_export::{Interface, Model, ModelError};
use fmi2_host::{Calls, Host};

const X: u32 = 1;
const DER_X: u32 = 2;
const K: u32 = 3;

/// Above this `k` a set is carried out with a warning (the model doubts it).
const LARGE_K: f64 = 10.0;
/// Longer steps are discarded (the model cannot take them; a shorter one may follow).
const LONGEST_STEP: f64 = 1.0;

#[derive(Debug, Clone)]
struct Decay {
    x: f64,
    k: f64,
    time: f64,
}

impl Model for Decay {
    fn description() -> ModelDescription {
        ModelDescription {
            model_name: "Decay".into(),
            model_identifier: "Decay".into(),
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
                    "x",
                    X,
                    Causality::Output,
                    Variability::Continuous,
                    Some(Initial::Exact),
                    real(Some(1.0), None),
                ),
                variable(
                    "der(x)",
                    DER_X,
                    Causality::Local,
                    Variability::Continuous,
                    None,
                    real(None, Some(X)),
                ),
                variable(
                    "k",
                    K,
                    Causality::Parameter,
                    Variability::Fixed,
                    None,
                    real(Some(1.0), None),
                ),
            ],
            outputs: vec![Unknown {
                value_reference: X,
                dependencies: Some(vec![]),
                write_kinds: false,
            }],
            derivatives: vec![Unknown {
                value_reference: DER_X,
                dependencies: Some(vec![(X, DependencyKind::Fixed)]),
                write_kinds: true,
            }],
            initial_unknowns: vec![Unknown {
                value_reference: DER_X,
                dependencies: None,
                write_kinds: false,
            }],
        }
    }
    fn guid() -> &'static str {
        "{decay}"
    }
    fn new(_: Interface) -> Self {
        Decay {
            x: 1.0,
            k: 1.0,
            time: 0.0,
        }
    }
    fn setup_experiment(&mut self, start: f64, _: Option<f64>) {
        self.time = start;
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.k > LARGE_K {
            return Err(ModelError::warning(format!(
                "k = {} decays within a few steps",
                self.k
            )));
        }
        Ok(())
    }
    fn real(&self, vr: u32) -> Result<f64, ModelError> {
        Ok(match vr {
            X => self.x,
            DER_X => -self.k * self.x,
            _ => self.k,
        })
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        if vr == X {
            self.x = value;
            return Ok(());
        }
        if value < 0.0 {
            return Err(ModelError::error(format!(
                "k = {value} must not be negative"
            )));
        }
        self.k = value;
        if value > LARGE_K {
            return Err(ModelError::warning(format!("k = {value} is large")));
        }
        Ok(())
    }
    fn integer(&self, _: u32) -> i32 {
        unreachable!("no Integer variables")
    }
    fn set_integer(&mut self, _: u32, _: i32) -> Result<(), ModelError> {
        unreachable!("no Integer variables")
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn set_time(&mut self, t: f64) {
        self.time = t;
    }
    fn continuous_states(&self, out: &mut [f64]) {
        out[0] = self.x;
    }
    fn set_continuous_states(&mut self, s: &[f64]) {
        self.x = s[0];
    }
    fn derivatives(&self, out: &mut [f64]) -> Result<(), ModelError> {
        out[0] = -self.k * self.x;
        Ok(())
    }
    fn do_step(&mut self, current: f64, step: f64) -> Result<(), ModelError> {
        if step > LONGEST_STEP {
            return Err(ModelError::discard(format!(
                "a step of {step} s is longer than {LONGEST_STEP} s"
            )));
        }
        self.x *= (-self.k * step).exp();
        self.time = current + step;
        Ok(())
    }
    fn set_input_derivative(&mut self, _: u32, _: i32, _: f64) -> Result<(), ModelError> {
        Err("no inputs".into())
    }
    fn output_derivative(&self, _: u32, _: i32) -> Result<f64, ModelError> {
        Ok(-self.k * self.x)
    }
    fn partial_derivative(&self, _: u32, _: u32) -> Result<f64, ModelError> {
        // A read that cannot hand over a value with a warning: the layer refuses it.
        Err(ModelError::warning("the slope is doubtful"))
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        let mut w = Writer::new(out);
        for v in [self.x, self.k, self.time] {
            w.f64(v);
        }
    }
    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut r = Reader::new(bytes);
        let decay = Decay {
            x: r.f64()?,
            k: r.f64()?,
            time: r.f64()?,
        };
        if !r.is_done() {
            return Err("trailing bytes".into());
        }
        Ok(decay)
    }
}

fmi2_export::export_fmi2!(crate::Decay);
use fmi2_exports::*;

/// An instance for `fmu_type` (0 model exchange, 1 co-simulation) in initialization mode,
/// logging into `log`, which must outlive it.
fn initializing(fmu_type: i32, log: &Host) -> fmi2Component {
    // SAFETY: fmi2Instantiate is the layer's; every test frees its instance before `log` goes.
    let c = unsafe { log.instantiate(fmi2Instantiate, fmu_type, "decay", "{decay}") };
    assert!(!c.is_null(), "{log:?}");
    unsafe { calls(c) }.start_initialization();
    c
}

/// The calls of fmi2_host on `c`, through this library's exported functions.
///
/// # Safety
/// `c` is NULL or a live instance of `Decay`.
unsafe fn calls(c: fmi2Component) -> Calls {
    unsafe { Calls::new(exported_functions(), c) }
}

unsafe fn set(c: fmi2Component, vrs: &[u32], values: &[f64]) -> fmi2Status {
    unsafe { calls(c) }.set_reals(vrs, values)
}

unsafe fn get(c: fmi2Component, vr: u32) -> f64 {
    unsafe { calls(c) }.real(vr)
}

#[test]
fn a_warning_is_carried_out_and_logged_as_a_warning() {
    let log = Host::new();
    let c = initializing(1, &log);
    unsafe {
        assert_eq!(set(c, &[K], &[20.0]), fmi2Warning);
        assert_eq!(
            log.last().unwrap(),
            (
                fmi2Warning,
                "logStatusWarning".to_owned(),
                "fmi2SetReal: k = 20 is large".to_owned()
            )
        );
        assert_eq!(get(c, K), 20.0);

        // In a call of several values a warning does not stop the others.
        assert_eq!(set(c, &[K, X], &[30.0, 3.0]), fmi2Warning);
        assert_eq!((get(c, K), get(c, X)), (30.0, 3.0));

        // The initialization ends despite its warning: steps are allowed after it.
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Warning);
        assert!(log.last_message().contains("k = 30 decays"), "{log:?}");
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn an_error_changes_nothing_even_after_an_element_that_succeeded() {
    let log = Host::new();
    let c = initializing(1, &log);
    unsafe {
        assert_eq!(set(c, &[K], &[-1.0]), fmi2Error);
        assert_eq!(
            log.last().unwrap(),
            (
                fmi2Error,
                "logStatusError".to_owned(),
                "fmi2SetReal: k = -1 must not be negative".to_owned()
            )
        );
        assert_eq!(set(c, &[X, K], &[5.0, -1.0]), fmi2Error);
        assert_eq!((get(c, X), get(c, K)), (1.0, 1.0));
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_discarded_step_leaves_the_time_where_it_was() {
    let log = Host::new();
    let c = initializing(1, &log);
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 2.0, 1), fmi2Discard);
        let (status, _, message) = log.last().unwrap();
        assert_eq!(status, fmi2Discard);
        assert_eq!(message, "fmi2DoStep: a step of 2 s is longer than 1 s");
        let mut time = f64::NAN;
        assert_eq!(
            fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &raw mut time),
            fmi2OK
        );
        assert_eq!((time, get(c, X)), (0.0, 1.0));
        // A shorter step is taken.
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), fmi2OK);
        assert_eq!(get(c, X), (-0.5f64).exp());
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_warning_from_a_read_that_returns_its_value_is_an_error() {
    let log = Host::new();
    let c = initializing(1, &log);
    unsafe {
        let (unknown, known, seed) = (DER_X, X, 1.0);
        let mut result = f64::NAN;
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                &raw const unknown,
                1,
                &raw const known,
                1,
                &raw const seed,
                &raw mut result
            ),
            fmi2Error
        );
        assert!(
            log.last_message().contains("warned without a value"),
            "{log:?}"
        );
        assert!(result.is_nan(), "no value was written");
        fmi2FreeInstance(c);
    }
}

/// Failing calls of every kind the layer refuses (state machine, interface, handles,
/// counts, arguments), for the message test.
unsafe fn failing_calls(log: &Host) {
    unsafe {
        let cs = initializing(1, log);
        let me = initializing(0, log);
        let mut x = [0.0; 2];
        let bogus = 0x10 as fmi2FMUstate;
        let mut handle = bogus;
        let mut size = 0;
        let statuses = [
            fmi2SetFMUstate(cs, bogus),
            fmi2SetFMUstate(cs, std::ptr::null_mut()),
            fmi2FreeFMUstate(cs, &raw mut handle),
            fmi2SerializedFMUstateSize(cs, bogus, &raw mut size),
            fmi2SerializeFMUstate(cs, std::ptr::null_mut(), std::ptr::null_mut(), 0),
            fmi2DoStep(cs, 0.0, 0.1, 1),
            fmi2DoStep(me, 0.0, 0.1, 1),
            fmi2GetContinuousStates(cs, x.as_mut_ptr(), 1),
            fmi2GetContinuousStates(me, x.as_mut_ptr(), 2),
            fmi2GetDerivatives(me, x.as_mut_ptr(), 1),
            fmi2GetNominalsOfContinuousStates(me, x.as_mut_ptr(), 2),
            fmi2SetContinuousStates(me, x.as_ptr(), 1),
            fmi2EnterEventMode(cs),
            fmi2CancelStep(cs),
            fmi2Terminate(cs),
            fmi2SetupExperiment(cs, 0, 0.0, 0.0, 0, 0.0),
        ];
        assert!(
            statuses.iter().all(|s| *s == fmi2Error),
            "{statuses:?} {log:?}"
        );
        fmi2FreeInstance(cs);
        fmi2FreeInstance(me);
    }
}

#[test]
fn a_failing_call_never_repeats_its_prefix() {
    let log = Host::new();
    unsafe { failing_calls(&log) };
    let failures: Vec<String> = log
        .entries()
        .into_iter()
        .filter(|(status, _, _)| *status != fmi2OK)
        .map(|(_, _, message)| message)
        .collect();
    assert!(failures.len() >= 16, "{failures:#?}");
    for message in &failures {
        let (function, rest) = message
            .split_once(": ")
            .unwrap_or_else(|| panic!("no function prefix: {message}"));
        assert!(function.starts_with("fmi2"), "{message}");
        assert!(
            !rest.starts_with(function),
            "the message repeats its prefix {function}: {message}"
        );
    }
}
