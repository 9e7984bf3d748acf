//! The layer with a toy model (ẋ = −k·x), through the generic C functions: a panic in the
//! model becomes fmi2Fatal with a log message and only fmi2FreeInstance is allowed after it;
//! the description checks catch illegal tables; a state saved by one interface is not
//! restored into the other.

use std::ffi::CString;

use fmi2_export::abi;
use fmi2_export::description::{
    Capabilities, Causality, DefaultExperiment, Initial, ModelDescription, ScalarVariable, Unknown,
    Variability, VariableType,
};
use fmi2_export::types::{fmi2CallbackFunctions, fmi2Status};
use fmi2_export::{Interface, Model, ModelError};
use fmi2_host::Host;

#[derive(Debug, Clone)]
struct Toy {
    x: f64,
    k: f64,
    time: f64,
}

fn real(start: Option<f64>, derivative: Option<u32>) -> VariableType {
    VariableType::Real {
        declared_type: None,
        unit: None,
        display_unit: None,
        start,
        min: None,
        max: None,
        derivative,
    }
}

fn variable(
    name: &str,
    vr: u32,
    c: Causality,
    v: Variability,
    i: Option<Initial>,
    kind: VariableType,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: String::new(),
        causality: c,
        variability: v,
        initial: i,
        kind,
    }
}

impl Model for Toy {
    fn description() -> ModelDescription {
        ModelDescription {
            model_name: "Toy".into(),
            model_identifier: "Toy".into(),
            description: String::new(),
            version: "1".into(),
            generation_tool: "test".into(),
            capabilities: Capabilities::default(),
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
                    1,
                    Causality::Output,
                    Variability::Continuous,
                    Some(Initial::Exact),
                    real(Some(1.0), None),
                ),
                variable(
                    "der(x)",
                    2,
                    Causality::Local,
                    Variability::Continuous,
                    None,
                    real(None, Some(1)),
                ),
                variable(
                    "k",
                    3,
                    Causality::Parameter,
                    Variability::Fixed,
                    None,
                    real(Some(1.0), None),
                ),
            ],
            outputs: vec![Unknown {
                value_reference: 1,
                dependencies: Some(vec![]),
                write_kinds: false,
            }],
            derivatives: vec![Unknown {
                value_reference: 2,
                dependencies: Some(vec![(1, fmi2_export::description::DependencyKind::Fixed)]),
                write_kinds: true,
            }],
            initial_unknowns: vec![Unknown {
                value_reference: 2,
                dependencies: None,
                write_kinds: false,
            }],
        }
    }
    fn guid() -> &'static str {
        "{toy}"
    }
    fn variant_guid(index: usize) -> Option<&'static str> {
        (index == 0).then_some("{toy with k = 2}")
    }
    fn new(_: Interface) -> Self {
        Toy {
            x: 1.0,
            k: 1.0,
            time: 0.0,
        }
    }
    fn new_variant(_: Interface, index: usize) -> Self {
        assert_eq!(index, 0, "the toy has one variant");
        Toy {
            x: 1.0,
            k: 2.0,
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
            1 => self.x,
            2 => -self.k * self.x,
            _ => self.k,
        })
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        if vr == 1 {
            self.x = value;
        } else {
            self.k = value;
        }
        Ok(())
    }
    fn integer(&self, _: u32) -> i32 {
        unreachable!()
    }
    fn set_integer(&mut self, _: u32, _: i32) -> Result<(), ModelError> {
        unreachable!()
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
        assert!(step < 100.0, "toy model refuses to step {step} s");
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
        Ok(-self.k)
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.x.to_le_bytes());
    }
    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let x = f64::from_le_bytes(bytes.try_into().map_err(|_| "8 bytes")?);
        Ok(Toy {
            x,
            k: 1.0,
            time: 0.0,
        })
    }
}

#[test]
fn a_panic_is_fatal_logged_and_only_free_instance_follows() {
    let log = Host::new();
    let callbacks = log.callbacks();
    let name = CString::new("toy").unwrap();
    let guid = CString::new("{toy}").unwrap();
    unsafe {
        let c = abi::fmi2Instantiate::<Toy>(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &raw const callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(
            abi::fmi2SetupExperiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            abi::fmi2EnterInitializationMode::<Toy>(c),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            abi::fmi2ExitInitializationMode::<Toy>(c),
            fmi2Status::fmi2OK
        );
        assert_eq!(abi::fmi2DoStep::<Toy>(c, 0.0, 0.5, 0), fmi2Status::fmi2OK);
        let vr = [1u32];
        let mut x = [0.0];
        assert_eq!(
            abi::fmi2GetReal::<Toy>(c, vr.as_ptr(), 1, x.as_mut_ptr()),
            fmi2Status::fmi2OK
        );
        assert!((x[0] - (-0.5f64).exp()).abs() < 1e-15);

        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let status = abi::fmi2DoStep::<Toy>(c, 0.5, 500.0, 0);
        std::panic::set_hook(hook);
        assert_eq!(status, fmi2Status::fmi2Fatal);
        let (s, category, message) = log.last().unwrap();
        assert_eq!(
            (s, category.as_str()),
            (fmi2Status::fmi2Fatal, "logStatusFatal")
        );
        assert!(
            message.contains("fmi2DoStep: internal error: toy model refuses to step 500 s"),
            "{message}"
        );

        assert_eq!(
            abi::fmi2GetReal::<Toy>(c, vr.as_ptr(), 1, x.as_mut_ptr()),
            fmi2Status::fmi2Error
        );
        assert!(
            log.last()
                .unwrap()
                .2
                .contains("only fmi2FreeInstance is allowed")
        );
        assert_eq!(abi::fmi2Reset::<Toy>(c), fmi2Status::fmi2Error);
        abi::fmi2FreeInstance::<Toy>(c);
    }
}

#[test]
fn the_description_checks_catch_illegal_tables() {
    let good = Toy::description();
    assert_eq!(good.validate(), Ok(()));
    let xml = good.to_xml();
    assert!(
        xml.contains(r#"<Unknown index="1" dependencies=""/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"<Real derivative="1"/>"#), "{xml}");

    let mut bad = good.clone();
    bad.variables[2].causality = Causality::Input;
    bad.variables[2].variability = Variability::Fixed;
    let problems = bad.validate().unwrap_err().join("\n");
    assert!(
        problems.contains("causality input with variability fixed is not allowed"),
        "{problems}"
    );

    let mut bad = good.clone();
    bad.variables[1].name = "x".into();
    bad.outputs.clear();
    bad.initial_unknowns.clear();
    let problems = bad.validate().unwrap_err().join("\n");
    assert!(problems.contains("duplicate variable name x"), "{problems}");
    assert!(
        problems.contains("Outputs must list every output"),
        "{problems}"
    );
    assert!(problems.contains("InitialUnknowns must list"), "{problems}");

    let mut bad = good;
    if let VariableType::Real { start, .. } = &mut bad.variables[1].kind {
        *start = Some(0.0);
    }
    let problems = bad.validate().unwrap_err().join("\n");
    assert!(
        problems.contains("der(x): a start value is not allowed"),
        "{problems}"
    );
}

#[test]
fn a_model_without_booleans_refuses_them_with_a_message_not_a_panic() {
    let mut toy = Toy::new(Interface::CoSimulation);
    let error = toy.boolean(7).unwrap_err();
    assert!(
        error
            .message
            .contains("declares a Boolean variable with value reference 7")
            && error.message.contains("does not implement Model::boolean"),
        "{error}"
    );
    let error = toy.set_boolean(7, true).unwrap_err();
    assert!(
        error
            .message
            .contains("does not implement Model::set_boolean"),
        "{error}"
    );
}

/// Instantiates the toy for co-simulation with `guid`, logging into `log`.
unsafe fn toy_instance(
    guid: &str,
    callbacks: &fmi2CallbackFunctions,
) -> fmi2_export::types::fmi2Component {
    let name = CString::new("toy").unwrap();
    let guid = CString::new(guid).unwrap();
    unsafe {
        abi::fmi2Instantiate::<Toy>(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks,
            0,
            0,
        )
    }
}

/// Initializes `c` and steps it by 0.5 s; returns x.
unsafe fn step_half_a_second(c: fmi2_export::types::fmi2Component) -> f64 {
    unsafe {
        assert_eq!(
            abi::fmi2SetupExperiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        for (name, call) in [
            (
                "fmi2EnterInitializationMode",
                abi::fmi2EnterInitializationMode::<Toy> as Step,
            ),
            (
                "fmi2ExitInitializationMode",
                abi::fmi2ExitInitializationMode::<Toy>,
            ),
        ] {
            assert_eq!(call(c), fmi2Status::fmi2OK, "{name}");
        }
        assert_eq!(abi::fmi2DoStep::<Toy>(c, 0.0, 0.5, 0), fmi2Status::fmi2OK);
        let mut x = [0.0];
        assert_eq!(
            abi::fmi2GetReal::<Toy>(c, [1u32].as_ptr(), 1, x.as_mut_ptr()),
            fmi2Status::fmi2OK
        );
        x[0]
    }
}

#[test]
fn a_variant_guid_chooses_its_start_values_through_reset_and_saved_states() {
    let log = Host::new();
    let callbacks = log.callbacks();
    unsafe {
        let own = toy_instance("{toy}", &callbacks);
        let variant = toy_instance("{toy with k = 2}", &callbacks);
        assert!(!own.is_null() && !variant.is_null());
        assert_eq!(step_half_a_second(own), (-0.5f64).exp());
        assert_eq!(step_half_a_second(variant), (-1.0f64).exp());

        // A state saved by the variant is the variant's: the own model refuses it.
        let mut state: fmi2_export::types::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            abi::fmi2GetFMUstate::<Toy>(variant, &raw mut state),
            fmi2Status::fmi2OK
        );
        let mut size = 0;
        assert_eq!(
            abi::fmi2SerializedFMUstateSize::<Toy>(variant, state, &raw mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0; size];
        assert_eq!(
            abi::fmi2SerializeFMUstate::<Toy>(variant, state, bytes.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        let mut restored: fmi2_export::types::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            abi::fmi2DeSerializeFMUstate::<Toy>(own, bytes.as_ptr(), size, &raw mut restored),
            fmi2Status::fmi2Error
        );
        assert!(
            log.last()
                .unwrap()
                .2
                .contains("saved by the FMU with GUID {toy with k = 2}, this is {toy}"),
            "{:?}",
            log.last()
        );
        assert_eq!(
            abi::fmi2FreeFMUstate::<Toy>(variant, &raw mut state),
            fmi2Status::fmi2OK
        );

        // fmi2Reset returns to the variant's start values, not the own model's.
        assert_eq!(abi::fmi2Reset::<Toy>(variant), fmi2Status::fmi2OK);
        assert_eq!(step_half_a_second(variant), (-1.0f64).exp());
        abi::fmi2FreeInstance::<Toy>(own);
        abi::fmi2FreeInstance::<Toy>(variant);

        // A GUID of neither is refused, and the message counts the variants.
        assert!(toy_instance("{other}", &callbacks).is_null());
        let message = &log.last().unwrap().2;
        assert!(
            message.contains(
                "the GUID \"{other}\" does not match this FMU's GUID \"{toy}\" (nor that of \
                 any of its 1 variants)"
            ),
            "{message}"
        );
    }
}

#[test]
fn a_variant_may_differ_in_the_start_values_it_sets_and_nothing_else() {
    use fmi2_export::variant::Variant;
    let own = Toy::description();
    let variant = Variant {
        identifier: "ToyFast",
        summary: "k = 2",
        settings: &[("k", "2")],
        model_description: "",
    };
    let mut description = Toy::description();
    description.model_identifier = "ToyFast".into();
    description.variables[2].kind = real(Some(2.0), None);
    assert_eq!(variant.check(&own, &description), Ok(()));

    // Another start value than the settings name, a setting that changes nothing, a
    // changed causality and the wrong identifier are each reported.
    let mut wrong = Toy::description();
    wrong.variables[0].kind = real(Some(3.0), None);
    wrong.variables[1].causality = Causality::Output;
    let problems = variant.check(&own, &wrong).unwrap_err();
    for needle in [
        "the model identifier is Toy, the variant is ToyFast",
        "x: its start value differs but the variant does not set it",
        "k: the variant sets it to its own start value",
        "variable der(x) is not the model's der(x)",
    ] {
        assert!(
            problems.iter().any(|p| p == needle),
            "{needle}: {problems:?}"
        );
    }
}

/// A state serialized by a model-exchange instance in continuous-time mode, deserialized
/// into a co-simulation instance, would put that instance in continuous-time mode, a state
/// co-simulation does not have (and back for step complete).
/// A C function that takes only the instance.
type Step = unsafe extern "C" fn(fmi2_export::types::fmi2Component) -> fmi2Status;

#[test]
#[allow(clippy::too_many_lines)] // three saved states, five restores
fn a_state_of_the_other_interface_is_refused() {
    let log = Host::new();
    let callbacks = log.callbacks();
    let name = CString::new("toy").unwrap();
    let guid = CString::new("{toy}").unwrap();
    let instantiate = |kind| unsafe {
        let c = abi::fmi2Instantiate::<Toy>(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &raw const callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        c
    };
    // The bytes of a state saved by an instance of `kind` after `calls`.
    let saved = |kind, calls: &[(&str, Step)]| unsafe {
        let c = instantiate(kind);
        for (name, f) in calls {
            assert_eq!(f(c), fmi2Status::fmi2OK, "{name}");
        }
        let mut state = std::ptr::null_mut();
        assert_eq!(
            abi::fmi2GetFMUstate::<Toy>(c, &raw mut state),
            fmi2Status::fmi2OK
        );
        let mut size = 0;
        assert_eq!(
            abi::fmi2SerializedFMUstateSize::<Toy>(c, state, &raw mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0 as std::ffi::c_char; size];
        assert_eq!(
            abi::fmi2SerializeFMUstate::<Toy>(c, state, bytes.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        abi::fmi2FreeInstance::<Toy>(c);
        bytes
    };
    let enter: Step = abi::fmi2EnterInitializationMode::<Toy>;
    let exit: Step = abi::fmi2ExitInitializationMode::<Toy>;
    let continuous: Step = abi::fmi2EnterContinuousTimeMode::<Toy>;
    let me_continuous = saved(
        0,
        &[
            ("fmi2EnterInitializationMode", enter),
            ("fmi2ExitInitializationMode", exit),
            ("fmi2EnterContinuousTimeMode", continuous),
        ],
    );
    let cs_step_complete = saved(
        1,
        &[
            ("fmi2EnterInitializationMode", enter),
            ("fmi2ExitInitializationMode", exit),
        ],
    );
    let me_initialization = saved(0, &[("fmi2EnterInitializationMode", enter)]);
    for (kind, bytes, refused) in [
        (
            1,
            &me_continuous,
            Some("saved by a model-exchange instance (in the continuous-time mode state)"),
        ),
        (
            0,
            &cs_step_complete,
            Some("saved by a co-simulation instance (in the step complete state)"),
        ),
        // States both interfaces have, and each interface's own, are restored.
        (1, &me_initialization, None),
        (0, &me_continuous, None),
        (1, &cs_step_complete, None),
    ] {
        unsafe {
            let c = instantiate(kind);
            let mut state = std::ptr::null_mut();
            let status =
                abi::fmi2DeSerializeFMUstate::<Toy>(c, bytes.as_ptr(), bytes.len(), &raw mut state);
            if let Some(why) = refused {
                assert_eq!(status, fmi2Status::fmi2Error);
                assert!(state.is_null());
                let message = &log.last().unwrap().2;
                assert!(message.contains(why), "{message}");
            } else {
                assert_eq!(status, fmi2Status::fmi2OK, "{:?}", log.last());
                assert_eq!(abi::fmi2SetFMUstate::<Toy>(c, state), fmi2Status::fmi2OK);
            }
            abi::fmi2FreeInstance::<Toy>(c);
        }
    }
}
