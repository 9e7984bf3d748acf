//! The FMU's variable table, built from the core's vocabulary (the `control.*` entries of
//! `PARAMETERS`, `ControlLaw::ALL`): the one table that `modelDescription.xml` is written
//! from and that the library dispatches on.
//!
//! Value references (unique across types): 1–4 the inputs ([`INPUT_NAMES`]), 5–6 the
//! outputs ([`OUTPUT_NAMES`]), 100 + i the parameters, in the order of [`parameters`] (the
//! core's order: law, semiActive, skyhook, groundhook, min and max damping).

use fmi2_export::description::{
    Capabilities, Causality, DefaultExperiment, DependencyKind, EnumerationType, Generator,
    ModelDescription, ScalarVariable, Unit, Unknown, Variability, VariableType,
};
use halfcar_core::control::ControlLaw;
use halfcar_core::params::{PARAMETERS, ParameterSpec, Parameters, Rule, Value};
use halfcar_core::stepper::DEFAULT_SAMPLE_INTERVAL;
use halfcar_core::vocabulary::unit_definition;

/// Value reference of the first input (the others follow in [`INPUT_NAMES`] order).
pub const FIRST_INPUT: u32 = 1;
/// Number of inputs.
pub const INPUTS: usize = 4;
/// Value reference of the first output.
pub const FIRST_OUTPUT: u32 = FIRST_INPUT + INPUTS as u32;
/// Number of outputs (one per axle).
pub const OUTPUTS: usize = 2;
/// Value reference of the first parameter.
pub const FIRST_PARAMETER: u32 = 100;

/// The inputs: body and wheel vertical velocity at each strut, m/s (the HalfCar outputs of
/// the same names).
pub const INPUT_NAMES: [&str; INPUTS] = [
    "front.bodyVelocity",
    "rear.bodyVelocity",
    "front.wheelVelocity",
    "rear.wheelVelocity",
];

/// The outputs: the actuator force of each axle, N (the HalfCar inputs of the same names).
pub const OUTPUT_NAMES: [&str; OUTPUTS] = ["front.actuatorForce", "rear.actuatorForce"];

/// The axles, in the order of the outputs.
pub const AXLES: [&str; OUTPUTS] = ["front", "rear"];

/// Value references of the (body, wheel) velocity inputs of axle `axle` (0 front, 1 rear).
pub const fn axle_inputs(axle: usize) -> (u32, u32) {
    (
        FIRST_INPUT + axle as u32,
        FIRST_INPUT + OUTPUTS as u32 + axle as u32,
    )
}

/// The name of the FMI enumeration type of `control.law` (and of the SSP's).
pub const CONTROL_LAW_TYPE: &str = "ControlLaw";

/// The FMI value of a law: its 1-based position in `ControlLaw::ALL`.
pub fn law_value(law: ControlLaw) -> i32 {
    let i = ControlLaw::ALL
        .iter()
        .position(|l| *l == law)
        .expect("every law is in ALL");
    i32::try_from(i + 1).expect("few laws")
}

/// The law of an FMI value.
pub fn law_of(value: i32) -> Option<ControlLaw> {
    usize::try_from(value.checked_sub(1)?)
        .ok()
        .and_then(|i| ControlLaw::ALL.get(i).copied())
}

/// `1 (passive), 2 (skyhook), …` for messages.
pub fn law_listing() -> String {
    ControlLaw::ALL
        .iter()
        .map(|l| format!("{} ({l})", law_value(*l)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn law_description(law: ControlLaw) -> &'static str {
    match law {
        ControlLaw::Passive => "no control force: F = 0",
        ControlLaw::Skyhook => "skyhook (Karnopp): F* = -c_sky*v_b",
        ControlLaw::Groundhook => "groundhook: F* = +c_gnd*v_w",
        ControlLaw::Hybrid => "hybrid: F* = -c_sky*v_b + c_gnd*v_w",
    }
}

/// Every parameter of the FMU: the core's `control.*` entries, in the core's order.
pub fn parameters() -> Vec<&'static ParameterSpec> {
    PARAMETERS
        .iter()
        .filter(|p| p.key.starts_with("control."))
        .collect()
}

/// The parameter of value reference `vr`, if it is one.
pub fn parameter(vr: u32) -> Option<&'static ParameterSpec> {
    let i = vr.checked_sub(FIRST_PARAMETER)? as usize;
    parameters().get(i).copied()
}

/// The value reference of the parameter `key`.
pub fn parameter_reference(key: &str) -> Option<u32> {
    parameters()
        .iter()
        .position(|p| p.key == key)
        .map(|i| FIRST_PARAMETER + i as u32)
}

fn real(unit: &str, start: Option<f64>, min: Option<f64>) -> VariableType {
    VariableType::Real {
        declared_type: None,
        unit: Some(unit.into()),
        // The core's vocabulary, as in HalfCar.fmu: forces in kN, speeds in SI.
        display_unit: halfcar_core::vocabulary::fmi_display_unit(unit).map(str::to_string),
        start,
        min,
        max: None,
        derivative: None,
    }
}

/// The units of the controller's variables, as the core's vocabulary defines them.
fn units() -> Vec<Unit> {
    ["m/s", "N", "N.s/m"]
        .into_iter()
        .map(|si| {
            let u = unit_definition(si).expect("the core defines every unit it uses");
            Unit::of_base_units(u.si, [u.kg, u.m, u.s, u.rad], u.display)
        })
        .collect()
}

/// The scalar variables: inputs, outputs, parameters starting at `defaults`.
fn variables(defaults: &Parameters) -> Vec<ScalarVariable> {
    let mut variables = Vec::new();
    for (j, name) in INPUT_NAMES.iter().enumerate() {
        let (axle, what) = (AXLES[j % OUTPUTS], ["body", "wheel"][j / OUTPUTS]);
        variables.push(ScalarVariable {
            name: (*name).into(),
            value_reference: FIRST_INPUT + j as u32,
            description: format!(
                "{what} vertical velocity at the {axle} strut, positive up (v_{})",
                &what[..1]
            ),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: real("m/s", Some(0.0), None),
        });
    }
    for (i, name) in OUTPUT_NAMES.iter().enumerate() {
        variables.push(ScalarVariable {
            name: (*name).into(),
            value_reference: FIRST_OUTPUT + i as u32,
            description: format!(
                "{} actuator force, positive extends the strut (up on the body, down on the \
                 wheel): the law's F* when active, the clamped damper force when semi-active",
                AXLES[i]
            ),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: None,
            kind: real("N", None, None),
        });
    }
    for (i, spec) in parameters().into_iter().enumerate() {
        let symbol = if spec.symbol == "-" {
            String::new()
        } else {
            format!(" ({})", spec.symbol)
        };
        let kind = match (spec.rule, spec.get(defaults)) {
            (Rule::OneOf(_), Value::Text(t)) => VariableType::Enumeration {
                declared_type: CONTROL_LAW_TYPE.into(),
                start: Some(law_value(
                    ControlLaw::from_key(&t).expect("the default is a law"),
                )),
            },
            (Rule::Boolean, Value::Boolean(b)) => VariableType::Boolean { start: Some(b) },
            (Rule::NonNegative, Value::Real(v)) => real(spec.unit, Some(v), Some(0.0)),
            (rule, value) => unreachable!("{}: no FMI type for {rule:?} {value}", spec.key),
        };
        variables.push(ScalarVariable {
            name: spec.key.into(),
            value_reference: FIRST_PARAMETER + i as u32,
            description: format!("{}{symbol}; rule: {}", spec.description, spec.rule),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            kind,
        });
    }
    variables
}

/// What the model description says the FMU is (a variant adds its summary).
const DESCRIPTION: &str = "Active and semi-active suspension control of a half car (skyhook, \
                           groundhook, hybrid), the same law on both axles; no states";

/// The model's interface: SuspensionController.fmu's, every parameter at the core's default.
pub fn model_description() -> ModelDescription {
    model_description_of("SuspensionController", "", &Parameters::default())
}

/// The interface of the model packaged as `identifier` (SuspensionController, or a variant
/// of [`crate::variants`]) with the start values of `defaults`; `summary` says how the
/// variant differs ("" for SuspensionController itself).
pub fn model_description_of(
    identifier: &str,
    summary: &str,
    defaults: &Parameters,
) -> ModelDescription {
    // Each force depends on its own axle's velocities only. Not "fixed": the semi-active
    // clamp makes the force nonlinear in them for some parameter values, and the
    // declaration must hold for every value.
    let outputs = (0..OUTPUTS)
        .map(|axle| {
            let (body, wheel) = axle_inputs(axle);
            Unknown {
                value_reference: FIRST_OUTPUT + axle as u32,
                dependencies: Some(vec![
                    (body, DependencyKind::Dependent),
                    (wheel, DependencyKind::Dependent),
                ]),
                write_kinds: true,
            }
        })
        .collect();
    // At initialization the forces also depend on the parameters: no `dependencies`
    // attribute (may depend on every known).
    let initial_unknowns = (0..OUTPUTS)
        .map(|axle| Unknown {
            value_reference: FIRST_OUTPUT + axle as u32,
            dependencies: None,
            write_kinds: false,
        })
        .collect();

    ModelDescription {
        capabilities: Capabilities {
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            completed_integrator_step_not_needed: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        },
        units: units(),
        enumerations: vec![EnumerationType {
            name: CONTROL_LAW_TYPE.into(),
            description: "suspension control law, the same on both axles".into(),
            items: ControlLaw::ALL
                .iter()
                .map(|l| (l.key().into(), law_value(*l), law_description(*l).into()))
                .collect(),
        }],
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            // The car's default experiment, so that the two run side by side.
            stop_time: defaults.road.pass_duration(),
            step_size: DEFAULT_SAMPLE_INTERVAL,
        },
        variables: variables(defaults),
        outputs,
        derivatives: vec![],
        initial_unknowns,
        ..ModelDescription::packaged(
            identifier,
            DESCRIPTION,
            summary,
            Generator {
                name: env!("CARGO_PKG_NAME"),
                version: env!("CARGO_PKG_VERSION"),
            },
        )
    }
}
