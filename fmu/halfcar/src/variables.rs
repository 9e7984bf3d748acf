//! The FMU's variable table, built from the core's vocabulary (`PARAMETERS`, `Signal::ALL`):
//! the one table that `modelDescription.xml` is written from and that the library
//! dispatches on.
//!
//! Value references: 0 time; 1–16 the first sixteen signals (outputs; 1–8 are also the
//! continuous states); 17–18 the external road inputs; 19–26 the state derivatives; 27–30
//! the controller signals (body and suspension velocities); 31–34 the force inputs;
//! 100 + i the parameters, in the order of [`fmu_parameters`]. The core's actuator-force
//! signals are not outputs here: `front.actuatorForce` and `rear.actuatorForce` are the
//! FMU's inputs. [`Variable::of`] resolves a value reference once into what it means.

use fmi2_export::description::{
    Capabilities, Causality, DefaultExperiment, DependencyKind, EnumerationType, Generator,
    Initial, ModelDescription, ScalarVariable, Unit, Unknown, Variability, VariableType,
};
use halfcar_core::model::{DOF, HalfCarModel, InputKind, STATES, Signal};
use halfcar_core::params::{PARAMETERS, ParameterSpec, Parameters, Rule, Value};
use halfcar_core::vocabulary::UNIT_DEFINITIONS;

/// Value reference of time.
pub const TIME: u32 = 0;
/// Value reference of the first signal (signal i < 16 has 1 + i).
pub const FIRST_SIGNAL: u32 = 1;
/// Value reference of the front road input (the rear one follows).
pub const FIRST_INPUT: u32 = 17;
/// Value reference of der(body.bounce) (the other derivatives follow, in state order).
pub const FIRST_DERIVATIVE: u32 = 19;
/// Value reference of the first controller signal (signal 16 + i has 27 + i).
pub const FIRST_CONTROLLER_SIGNAL: u32 = 27;
/// Value reference of the first force input (front.actuatorForce; the others follow).
pub const FIRST_FORCE_INPUT: u32 = 31;
/// Value reference of the first parameter.
pub const FIRST_PARAMETER: u32 = 100;

/// How many of the core's signals come before the controller signals in `Signal::ALL`:
/// the outputs with value references 1–16 (the controller signals, added later, have
/// 27–30).
const SIGNALS_BEFORE_CONTROLLER: usize = 16;

/// The signals that are outputs of the FMU, in value-reference order: every signal but the
/// actuator forces, which are inputs here. The outputs `front.roadElevation` and
/// `rear.roadElevation` always report the road under the tyres; with `road.source =
/// External` that road is the road inputs, with the other sources those are ignored.
pub fn output_signals() -> impl Iterator<Item = Signal> {
    Signal::ALL
        .into_iter()
        .filter(|s| !matches!(s, Signal::FrontActuatorForce | Signal::RearActuatorForce))
}

/// What a value reference names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Variable {
    /// Time.
    Time,
    /// An output signal (signals 0–7 are also the continuous states).
    Signal(Signal),
    /// An input.
    Input(InputKind),
    /// der(state i).
    Derivative(usize),
    /// Parameter i of [`fmu_parameters`].
    Parameter(usize),
}

impl Variable {
    /// What value reference `vr` names, if anything.
    pub fn of(vr: u32) -> Option<Variable> {
        let offset = |first: u32| (vr - first) as usize;
        match vr {
            TIME => Some(Variable::Time),
            1..=16 => Some(Variable::Signal(Signal::ALL[offset(FIRST_SIGNAL)])),
            17..=18 => Some(Variable::Input(InputKind::ALL[offset(FIRST_INPUT)])),
            19..=26 => Some(Variable::Derivative(offset(FIRST_DERIVATIVE))),
            27..=30 => Some(Variable::Signal(
                Signal::ALL[SIGNALS_BEFORE_CONTROLLER + offset(FIRST_CONTROLLER_SIGNAL)],
            )),
            31..=34 => Some(Variable::Input(
                InputKind::ALL[2 + offset(FIRST_FORCE_INPUT)],
            )),
            _ if vr >= FIRST_PARAMETER => {
                let i = offset(FIRST_PARAMETER);
                (i < fmu_parameters().len()).then_some(Variable::Parameter(i))
            }
            _ => None,
        }
    }

    /// The value reference of this variable (`None` for a signal that is not an output).
    pub fn value_reference(self) -> Option<u32> {
        let n = |i: usize| u32::try_from(i).expect("few variables");
        Some(match self {
            Variable::Time => TIME,
            Variable::Signal(Signal::FrontActuatorForce | Signal::RearActuatorForce) => {
                return None;
            }
            Variable::Signal(s) if s.index() < SIGNALS_BEFORE_CONTROLLER => {
                FIRST_SIGNAL + n(s.index())
            }
            Variable::Signal(s) => {
                FIRST_CONTROLLER_SIGNAL + n(s.index() - SIGNALS_BEFORE_CONTROLLER)
            }
            Variable::Input(i) if !i.is_force() => FIRST_INPUT + n(i.index()),
            Variable::Input(i) => FIRST_FORCE_INPUT + n(i.index() - 2),
            Variable::Derivative(i) => FIRST_DERIVATIVE + n(i),
            Variable::Parameter(i) => FIRST_PARAMETER + n(i),
        })
    }

    /// The signal index (in `Signal::ALL`) of the output that `vr` names, if it names one:
    /// one load from a table built at compile time, for the reads a master makes at every
    /// step (the same answer as [`Variable::of`], which a test checks for every reference).
    #[inline]
    pub fn output_index(vr: u32) -> Option<usize> {
        match OUTPUT_INDEX.get(vr as usize) {
            Some(&i) if i != NOT_AN_OUTPUT => Some(usize::from(i)),
            _ => None,
        }
    }

    /// The continuous state this variable is, if it is one.
    pub fn state(self) -> Option<usize> {
        match self {
            Variable::Signal(s) if s.index() < STATES => Some(s.index()),
            _ => None,
        }
    }
}

/// Marks a value reference of [`OUTPUT_INDEX`] that is not an output.
const NOT_AN_OUTPUT: u8 = u8::MAX;

/// Value reference → signal index for the outputs (1–16: signals 0–15; 27–30: signals
/// 16–19), [`NOT_AN_OUTPUT`] for the rest below 31.
const OUTPUT_INDEX: [u8; FIRST_FORCE_INPUT as usize] = {
    let mut table = [NOT_AN_OUTPUT; FIRST_FORCE_INPUT as usize];
    let mut vr = FIRST_SIGNAL;
    while vr < FIRST_INPUT {
        table[vr as usize] = (vr - FIRST_SIGNAL) as u8;
        vr += 1;
    }
    let mut vr = FIRST_CONTROLLER_SIGNAL;
    while vr < FIRST_FORCE_INPUT {
        table[vr as usize] =
            (SIGNALS_BEFORE_CONTROLLER as u32 + vr - FIRST_CONTROLLER_SIGNAL) as u8;
        vr += 1;
    }
    table
};

/// The road-sample interval parameter, which exists only in the FMU.
pub const SAMPLE_INTERVAL: &str = "road.sampleInterval";
/// The stepper's default and largest road-sample intervals, s.
pub use halfcar_core::stepper::{DEFAULT_SAMPLE_INTERVAL, MAX_SAMPLE_INTERVAL};

/// An enumeration parameter: the FMI type name and its items (FMI name, core key).
#[derive(Debug, Clone, Copy)]
pub struct Enumeration {
    /// The parameter key.
    pub key: &'static str,
    /// `SimpleType` name.
    pub type_name: &'static str,
    /// Description of the type.
    pub description: &'static str,
    /// Items in value order (value = position + 1): FMI item name, core key, description.
    pub items: &'static [(&'static str, &'static str, &'static str)],
}

/// The enumerations. `road.source = profile` is left out: the FMU reads no files.
pub const ENUMERATIONS: [Enumeration; 4] = [
    Enumeration {
        key: "road.source",
        type_name: "RoadSource",
        description: "where the road elevation under the tyres comes from",
        items: &[
            (
                "Gillespie",
                "gillespie",
                "random road from the Gillespie PSD (road.G0, road.nu0, road.nuMin)",
            ),
            (
                "ISO8608",
                "iso8608",
                "random road of an ISO 8608 class (road.isoClass)",
            ),
            ("Bump", "bump", "a single bump (road.event*)"),
            ("Pothole", "pothole", "a single pothole (road.event*)"),
            ("Step", "step", "a step up or down (road.event*)"),
            (
                "External",
                "external",
                "the inputs front/rear.roadElevationInput",
            ),
        ],
    },
    Enumeration {
        key: "road.isoClass",
        type_name: "IsoClass",
        description: "ISO 8608 road class, A (smooth) to H (very rough)",
        items: &[
            ("A", "A", "G_d(n_0) = 16e-6 m3"),
            ("B", "B", "G_d(n_0) = 64e-6 m3"),
            ("C", "C", "G_d(n_0) = 256e-6 m3"),
            ("D", "D", "G_d(n_0) = 1024e-6 m3"),
            ("E", "E", "G_d(n_0) = 4096e-6 m3"),
            ("F", "F", "G_d(n_0) = 16384e-6 m3"),
            ("G", "G", "G_d(n_0) = 65536e-6 m3"),
            ("H", "H", "G_d(n_0) = 262144e-6 m3"),
        ],
    },
    Enumeration {
        key: "road.eventShape",
        type_name: "EventShape",
        description: "profile shape of a bump or pothole",
        items: &[
            ("halfSine", "halfSine", "h*sin(pi*s): sharp-edged"),
            (
                "cosine",
                "cosine",
                "h*(1 - cos(2*pi*s))/2: smooth at both ends",
            ),
        ],
    },
    Enumeration {
        key: "control.law",
        type_name: "ControlLaw",
        description: "suspension control law (the same on both axles)",
        items: &[
            ("passive", "passive", "no control force"),
            ("skyhook", "skyhook", "F* = -c_sky*v_b"),
            ("groundhook", "groundhook", "F* = +c_gnd*v_w"),
            ("hybrid", "hybrid", "F* = -c_sky*v_b + c_gnd*v_w"),
        ],
    },
];

impl Enumeration {
    /// The FMI value of a core key.
    pub fn value_of(&self, core_key: &str) -> Option<i32> {
        self.items
            .iter()
            .position(|(_, k, _)| k.eq_ignore_ascii_case(core_key))
            .map(|i| i32::try_from(i + 1).expect("few items"))
    }

    /// The core key of an FMI value.
    pub fn key_of(&self, value: i32) -> Option<&'static str> {
        usize::try_from(value - 1)
            .ok()
            .and_then(|i| self.items.get(i))
            .map(|(_, k, _)| *k)
    }

    /// `1 (Gillespie), 2 (ISO8608), …` for messages.
    pub fn listing(&self) -> String {
        self.items
            .iter()
            .enumerate()
            .map(|(i, (n, _, _))| format!("{} ({n})", i + 1))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The FMI type of an FMU parameter (with an Integer's range, an Enumeration's items).
#[derive(Debug, Clone, Copy)]
pub enum ParameterType {
    /// A Real.
    Real,
    /// An Integer in `min..=max`.
    Integer {
        /// Smallest value.
        min: i32,
        /// Largest value.
        max: i32,
    },
    /// An Enumeration.
    Enumeration(&'static Enumeration),
    /// A Boolean.
    Boolean,
}

/// One parameter of the FMU.
#[derive(Debug, Clone, Copy)]
pub struct FmuParameter {
    /// Its key (the FMI variable name).
    pub key: &'static str,
    /// The core's entry; `None` for [`SAMPLE_INTERVAL`].
    pub spec: Option<&'static ParameterSpec>,
    /// Its FMI type.
    pub kind: ParameterType,
}

/// Parameters of the core that came after the control parameters: they take the value
/// references after the last one, so that every earlier parameter keeps its own.
const PARAMETERS_ADDED_AFTER_CONTROL: [&str; 1] = ["road.nuMin"];

/// The value reference of the parameter `key` (as the controller FMU's
/// `parameter_reference`).
pub fn parameter_reference(key: &str) -> Option<u32> {
    let i = fmu_parameters().iter().position(|p| p.key == key)?;
    Some(FIRST_PARAMETER + u32::try_from(i).ok()?)
}

/// Every parameter of the FMU: the core's vocabulary except the text parameter
/// `road.profileFile` (an FMU reads no files), with `road.sampleInterval` after the road
/// parameters (so that the value references of the first FMU stay where they were) and the
/// [`PARAMETERS_ADDED_AFTER_CONTROL`] ones last.
pub fn fmu_parameters() -> Vec<FmuParameter> {
    let (appended, mut list): (Vec<FmuParameter>, Vec<FmuParameter>) = PARAMETERS
        .iter()
        .filter_map(|spec| {
            let kind = match spec.rule {
                Rule::Positive | Rule::NonNegative | Rule::Finite => ParameterType::Real,
                Rule::IntegerRange { min, max } => ParameterType::Integer {
                    min: i32::try_from(min).unwrap_or(i32::MIN),
                    max: i32::try_from(max).unwrap_or(i32::MAX),
                },
                Rule::OneOf(_) => ParameterType::Enumeration(
                    ENUMERATIONS
                        .iter()
                        .find(|e| e.key == spec.key)
                        .expect("every word parameter has an FMI enumeration"),
                ),
                Rule::Boolean => ParameterType::Boolean,
                Rule::AnyText => return None,
            };
            Some(FmuParameter {
                key: spec.key,
                spec: Some(spec),
                kind,
            })
        })
        .partition(|p| PARAMETERS_ADDED_AFTER_CONTROL.contains(&p.key));
    let after_road = list
        .iter()
        .rposition(|p| p.key.starts_with("road."))
        .map_or(list.len(), |i| i + 1);
    list.insert(
        after_road,
        FmuParameter {
            key: SAMPLE_INTERVAL,
            spec: None,
            kind: ParameterType::Real,
        },
    );
    list.extend(appended);
    list
}

/// The FMI unit of a core unit string (`-` has none).
fn unit_of(core: &str) -> Option<String> {
    (core != "-").then(|| core.to_string())
}

/// The display unit a variable declares: the core's vocabulary, so that the FMU shows a
/// quantity in the unit the summary and the screens use.
fn display_unit_of(unit: &str) -> Option<String> {
    halfcar_core::vocabulary::fmi_display_unit(unit).map(str::to_string)
}

/// Every unit of the core's vocabulary, with the display units it offers.
fn units() -> Vec<Unit> {
    UNIT_DEFINITIONS
        .iter()
        .map(|u| Unit::of_base_units(u.si, [u.kg, u.m, u.s, u.rad], u.display))
        .collect()
}

fn real(
    unit: Option<String>,
    start: Option<f64>,
    min: Option<f64>,
    derivative: Option<u32>,
) -> VariableType {
    let display_unit = unit.as_deref().and_then(display_unit_of);
    VariableType::Real {
        declared_type: None,
        unit,
        display_unit,
        start,
        min,
        max: None,
        derivative,
    }
}

/// Dependencies of one row of [A B] or [C D] on the states, the inputs and time (the
/// internal road enters wherever a road input does). `accelerating` rows (the velocity
/// derivatives and accelerations) depend on the velocities through the damper, which is
/// nonlinear when semi-active: those dependencies are `dependent`.
fn row_dependencies(
    states: &[f64],
    inputs: &[f64],
    accelerating: bool,
) -> Vec<(u32, DependencyKind)> {
    let coefficient = |a: f64| {
        if a == 1.0 {
            DependencyKind::Constant
        } else {
            DependencyKind::Fixed
        }
    };
    let mut deps = Vec::new();
    let mut road = false;
    for (j, a) in states.iter().enumerate() {
        if *a != 0.0 {
            let kind = if accelerating && j >= DOF {
                DependencyKind::Dependent
            } else {
                coefficient(*a)
            };
            let vr = Variable::Signal(Signal::ALL[j]).value_reference();
            deps.push((vr.expect("states are outputs"), kind));
        }
    }
    for (j, b) in inputs.iter().enumerate() {
        if *b != 0.0 {
            let input = InputKind::ALL[j];
            road |= !input.is_force();
            let vr = Variable::Input(input).value_reference();
            deps.push((vr.expect("every input has one"), coefficient(*b)));
        }
    }
    if road {
        deps.push((TIME, DependencyKind::Dependent));
    }
    deps.sort_by_key(|(vr, _)| *vr);
    deps
}

/// What the model description says the FMU is (a variant adds its summary).
const DESCRIPTION: &str = "Planar half-car ride model (bounce, pitch, front and rear wheel hop) \
                           driven by a road profile and four force inputs (strut actuators, \
                           body force and moment), with an optional built-in controller; exact \
                           stepping";

/// The model's interface: HalfCar.fmu's, every parameter at the core's default.
pub fn model_description() -> ModelDescription {
    model_description_of("HalfCar", "", &Parameters::default())
}

/// The interface of the model packaged as `identifier` (HalfCar, or a variant of
/// [`crate::variants`]) with the start values of `defaults`; `summary` says how the
/// variant differs ("" for HalfCar itself).
#[allow(clippy::too_many_lines)]
pub fn model_description_of(
    identifier: &str,
    summary: &str,
    defaults: &Parameters,
) -> ModelDescription {
    let mut variables = vec![ScalarVariable {
        name: "time".into(),
        value_reference: TIME,
        description: "simulation time".into(),
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: None,
        kind: real(Some("s".into()), None, None, None),
    }];
    let signal_variable = |signal: Signal| {
        let is_state = signal.index() < STATES;
        ScalarVariable {
            name: signal.key().into(),
            value_reference: Variable::Signal(signal)
                .value_reference()
                .expect("an output"),
            description: if is_state {
                format!(
                    "{} (a continuous state; starts at 0, at rest)",
                    signal.description()
                )
            } else {
                signal.description().into()
            },
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: is_state.then_some(Initial::Exact),
            kind: real(
                Some(signal.unit().into()),
                is_state.then_some(0.0),
                None,
                None,
            ),
        }
    };
    let input_variable = |input: InputKind| {
        let description = if input.is_force() {
            format!("{} (0 when not set)", input.description())
        } else {
            let axle = if input == InputKind::FrontRoad {
                "front"
            } else {
                "rear"
            };
            format!(
                "road elevation under the {axle} tyre when road.source = External (else ignored)"
            )
        };
        ScalarVariable {
            name: input.key().into(),
            value_reference: Variable::Input(input).value_reference().expect("an input"),
            description,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: real(Some(input.unit().into()), Some(0.0), None, None),
        }
    };
    for signal in output_signals().take(SIGNALS_BEFORE_CONTROLLER) {
        variables.push(signal_variable(signal));
    }
    for input in InputKind::ALL.into_iter().filter(|i| !i.is_force()) {
        variables.push(input_variable(input));
    }
    for (i, signal) in Signal::ALL.iter().take(STATES).enumerate() {
        let unit = match signal.unit() {
            "m" => "m/s",
            "rad" => "rad/s",
            "m/s" => "m/s2",
            _ => "rad/s2",
        };
        variables.push(ScalarVariable {
            name: format!("der({})", signal.key()),
            value_reference: FIRST_DERIVATIVE + i as u32,
            description: format!("time derivative of {}", signal.key()),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            kind: VariableType::Real {
                declared_type: None,
                unit: Some(unit.into()),
                display_unit: None,
                start: None,
                min: None,
                max: None,
                derivative: Some(FIRST_SIGNAL + i as u32),
            },
        });
    }
    for signal in output_signals().skip(SIGNALS_BEFORE_CONTROLLER) {
        variables.push(signal_variable(signal));
    }
    for input in InputKind::ALL.into_iter().filter(|i| i.is_force()) {
        variables.push(input_variable(input));
    }
    for (i, p) in fmu_parameters().iter().enumerate() {
        let vr = FIRST_PARAMETER + i as u32;
        let (description, kind) = match (p.spec, p.kind) {
            (None, _) => (
                "interval between road samples, s: the road under the tyres is the straight-line \
                 interpolant of samples taken every road.sampleInterval (the --dt of halfcar \
                 simulate); results do not depend on the communication step"
                    .to_string(),
                real(Some("s".into()), Some(DEFAULT_SAMPLE_INTERVAL), None, None),
            ),
            (Some(spec), kind) => {
                let symbol = if spec.symbol == "-" {
                    String::new()
                } else {
                    format!(" ({})", spec.symbol)
                };
                let description = format!("{}{symbol}; rule: {}", spec.description, spec.rule);
                let value = spec.get(defaults);
                let kind = match (kind, value) {
                    (ParameterType::Real, Value::Real(v)) => {
                        let min =
                            matches!(spec.rule, Rule::Positive | Rule::NonNegative).then_some(0.0);
                        real(unit_of(spec.unit), Some(v), min, None)
                    }
                    (ParameterType::Integer { min, max }, Value::Integer(v)) => {
                        VariableType::Integer {
                            start: Some(i32::try_from(v).expect("defaults fit an FMI Integer")),
                            min: Some(min),
                            max: Some(max),
                        }
                    }
                    (ParameterType::Enumeration(e), Value::Text(t)) => VariableType::Enumeration {
                        declared_type: e.type_name.into(),
                        start: Some(e.value_of(&t).expect("the default is an item")),
                    },
                    (ParameterType::Boolean, Value::Boolean(b)) => {
                        VariableType::Boolean { start: Some(b) }
                    }
                    _ => unreachable!("the kind follows the rule"),
                };
                (description, kind)
            }
        };
        variables.push(ScalarVariable {
            name: p.key.into(),
            value_reference: vr,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            kind,
        });
    }

    let model = HalfCarModel::structural();
    // One row of [state matrix | input matrix] gives what an unknown depends on.
    let unknown =
        |value_reference: u32, states: Vec<f64>, inputs: Vec<f64>, accelerating| Unknown {
            value_reference,
            dependencies: Some(row_dependencies(&states, &inputs, accelerating)),
            write_kinds: true,
        };
    let accelerations = [
        Signal::BodyBounceAcceleration,
        Signal::BodyPitchAcceleration,
    ];
    let outputs = output_signals()
        .map(|signal| {
            let i = signal.index();
            unknown(
                Variable::Signal(signal)
                    .value_reference()
                    .expect("an output"),
                model.c.row(i).iter().copied().collect(),
                model.d.row(i).iter().copied().collect(),
                accelerations.contains(&signal),
            )
        })
        .collect();
    let derivatives = (0..STATES)
        .map(|i| {
            unknown(
                FIRST_DERIVATIVE + i as u32,
                model.a.row(i).iter().copied().collect(),
                model.b.row(i).iter().copied().collect(),
                i >= DOF,
            )
        })
        .collect();
    // At initialization the unknowns also depend on the parameters; no `dependencies`
    // attribute says exactly that: they may depend on every known.
    let mut initial_unknowns: Vec<u32> = output_signals()
        .filter(|s| s.index() >= STATES)
        .filter_map(|s| Variable::Signal(s).value_reference())
        .chain((0..STATES).map(|i| FIRST_DERIVATIVE + i as u32))
        .collect();
    initial_unknowns.sort_unstable();
    let initial_unknowns = initial_unknowns
        .into_iter()
        .map(|vr| Unknown {
            value_reference: vr,
            dependencies: None,
            write_kinds: false,
        })
        .collect();

    let enumerations = ENUMERATIONS
        .iter()
        .map(|e| EnumerationType {
            name: e.type_name.into(),
            description: e.description.into(),
            items: e
                .items
                .iter()
                .enumerate()
                .map(|(i, (n, _, d))| {
                    let value = i32::try_from(i + 1).expect("few items");
                    ((*n).into(), value, (*d).into())
                })
                .collect(),
        })
        .collect();

    ModelDescription {
        capabilities: Capabilities {
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: true,
            max_output_derivative_order: 1,
            completed_integrator_step_not_needed: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        },
        units: units(),
        enumerations,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: defaults.road.pass_duration(),
            step_size: DEFAULT_SAMPLE_INTERVAL,
        },
        variables,
        outputs,
        derivatives,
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
