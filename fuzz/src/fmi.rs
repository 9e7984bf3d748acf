//! Random FMI 2.0 call sequences through the exported C functions of an FMU, and FMU
//! state deserialisation fed mutated bytes.
//!
//! The oracle is the standard's allowed-call tables (FMI 2.0.4, sections 3.2.3 and 4.2.4,
//! with the footnotes on who may set which variable when), written out here in
//! [`Oracle::refusal`] without looking at the FMU's own state machine
//! (`crates/fmi/src/instance.rs`). For every call it judges:
//! - outside the table (state, interface, variable, NULL array, non-finite argument, a
//!   count that is not the model's): the answer must be fmi2Error with a logged message;
//! - inside it: fmi2OK, or fmi2Error with a message (a value rule of the model);
//! - never fmi2Fatal (a panic the FMU caught), another status, or fmi2OK with a value that
//!   is not finite; no call may take longer than its limit;
//! - a failed call changes nothing: the serialized FMU state before and after is the same.
//!
//! Two readings of the standard are deliberately lenient, because the FMU's README
//! promises more than the standard asks and an importer may rely on it: after fmi2Error
//! the instance carries on where it was (the standard would allow only reset, restore and
//! free), and inputs may be set in the instantiated state (FMI 2.0 footnote 1 lists only
//! variables with initial exact or approx; FMI 3.0 and many importers set inputs there).
//! Reads in initialization mode are allowed for every variable (footnote 2 is read
//! generously: a read changes nothing).
//!
//! This module must never dereference a pointer an FMU did not give it, call a function
//! with a component it freed, or pass an array shorter than the count it gives.

use std::ffi::CString;
use std::fmt::Write as _;
use std::time::{Duration, Instant};

use fmi2_export::ModelDescription;
use fmi2_export::description::{BaseType, Causality, Initial, ScalarVariable, Variability};
use fmi2_export::libc::size_t;
use fmi2_export::types::{
    fmi2Boolean, fmi2Component, fmi2EventInfo, fmi2FMUstate, fmi2Status, fmi2String,
};
use fmi2_host::Host;

use crate::engine::{EXTREME_VALUES, Kind, Outcome, Problem, Rng, Target, corpus, mutate_binary};

/// The exported C functions of one FMU, as an importer loads them: the FMU crate's
/// `exported_functions()`, the table of its `#[no_mangle]` symbols.
pub type Api = fmi2_export::abi::Functions;

/// One FMU under test: its functions, its description and the GUID it was built with.
#[derive(Clone)]
pub struct Fmu {
    /// Short name for reports (`halfcar`, `controller`).
    pub name: &'static str,
    /// The exported functions.
    pub api: Api,
    /// The interface, as the shipped modelDescription.xml states it.
    pub description: ModelDescription,
    /// The GUID of the shipped modelDescription.xml.
    pub guid: String,
}

// ----- call sequences -----

/// A list of value references, or NULL with a count.
#[derive(Debug, Clone, PartialEq)]
pub enum Refs {
    /// These value references.
    List(Vec<u32>),
    /// A NULL array with this count (must be refused when the count is not 0).
    Null(usize),
}

impl Refs {
    fn len(&self) -> usize {
        match self {
            Refs::List(v) => v.len(),
            Refs::Null(n) => *n,
        }
    }
}

/// The communication point or time a call passes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Point {
    /// The FMU's time, as the harness tracks it, plus an offset.
    Now(f64),
    /// A number.
    At(f64),
}

/// Which fmi2Get*Status function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusFn {
    /// fmi2GetStatus.
    Plain,
    /// fmi2GetRealStatus.
    Real,
    /// fmi2GetIntegerStatus.
    Integer,
    /// fmi2GetBooleanStatus.
    Boolean,
    /// fmi2GetStringStatus.
    String,
}

const STATUS_FNS: [(StatusFn, &str); 5] = [
    (StatusFn::Plain, "plain"),
    (StatusFn::Real, "real"),
    (StatusFn::Integer, "integer"),
    (StatusFn::Boolean, "boolean"),
    (StatusFn::String, "string"),
];

/// Slots for saved FMU states; `BOGUS` stands for a handle no instance gave out.
const SLOTS: usize = 4;
const BOGUS: usize = 9;

/// One C call of a sequence, with its arguments.
#[allow(missing_docs)]
#[derive(Debug, Clone, PartialEq)]
pub enum Call {
    /// fmi2Instantiate (skipped while an instance exists).
    Instantiate {
        kind: i32,
        guid_ok: bool,
        name_ok: bool,
        logging: bool,
    },
    Free,
    Logging {
        on: bool,
        categories: Vec<String>,
    },
    Setup {
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get(BaseType, Refs),
    SetReal(Refs, Vec<f64>),
    SetInteger(Refs, Vec<i32>),
    SetBoolean(Refs, Vec<i32>),
    SetString(Refs),
    GetState(usize),
    SetState(usize),
    FreeState(usize),
    StateSize(usize),
    Serialize(usize),
    /// Deserializes the bytes last serialized from slot `from` (edited) into slot `to`.
    Deserialize {
        from: usize,
        to: usize,
        edits: Vec<(usize, u8)>,
    },
    Directional(Refs, Refs),
    InputDerivatives(Refs, Vec<i32>, Vec<f64>),
    OutputDerivatives(Refs, Vec<i32>),
    DoStep(Point, f64),
    CancelStep,
    Status(StatusFn, i32),
    EnterEvent,
    NewDiscrete,
    EnterContinuous,
    Completed,
    SetTime(Point),
    SetStates(usize, Vec<f64>),
    GetDerivatives(usize),
    GetIndicators(usize),
    GetStates(usize),
    GetNominals(usize),
}

fn base_word(base: BaseType) -> &'static str {
    match base {
        BaseType::Real => "get_real",
        BaseType::Integer => "get_integer",
        BaseType::Boolean => "get_boolean",
        BaseType::String => "get_string",
    }
}

/// Writes and reads the text form of sequences: one call a line, value references by
/// variable name (`#17` for one the description does not have), `-` for an empty list and
/// `null*3` for a NULL array of 3.
pub struct Script<'a> {
    description: &'a ModelDescription,
}

impl<'a> Script<'a> {
    /// The text form for an FMU with `description`.
    pub fn new(description: &'a ModelDescription) -> Self {
        Self { description }
    }

    fn vr_word(&self, vr: u32) -> String {
        // Prefer the name of a variable of any type; reading resolves it back.
        match self
            .description
            .variables
            .iter()
            .find(|v| v.value_reference == vr)
        {
            Some(v) if self.resolve(&v.name) == Some(vr) => v.name.clone(),
            _ => format!("#{vr}"),
        }
    }

    fn resolve(&self, word: &str) -> Option<u32> {
        if let Some(n) = word.strip_prefix('#') {
            return n.parse().ok();
        }
        self.description
            .variables
            .iter()
            .find(|v| v.name == word)
            .map(|v| v.value_reference)
    }

    fn refs(&self, refs: &Refs) -> String {
        match refs {
            Refs::Null(n) => format!("null*{n}"),
            Refs::List(v) if v.is_empty() => "-".into(),
            Refs::List(v) => v
                .iter()
                .map(|vr| self.vr_word(*vr))
                .collect::<Vec<_>>()
                .join(","),
        }
    }

    fn list<T: std::fmt::Debug>(items: &[T]) -> String {
        if items.is_empty() {
            "-".into()
        } else {
            items
                .iter()
                .map(|x| format!("{x:?}"))
                .collect::<Vec<_>>()
                .join(",")
        }
    }

    fn point(p: Point) -> String {
        match p {
            Point::Now(0.0) => "now".into(),
            Point::Now(offset) => format!("now{offset:+e}"),
            Point::At(t) => format!("{t:?}"),
        }
    }

    /// The text of one call.
    pub fn write_call(&self, call: &Call) -> String {
        match call {
            Call::Instantiate {
                kind,
                guid_ok,
                name_ok,
                logging,
            } => {
                let mut s = match kind {
                    0 => "instantiate me".to_string(),
                    1 => "instantiate cs".to_string(),
                    k => format!("instantiate {k}"),
                };
                if !guid_ok {
                    s.push_str(" guid=bad");
                }
                if !name_ok {
                    s.push_str(" name=empty");
                }
                if *logging {
                    s.push_str(" log=on");
                }
                s
            }
            Call::Free => "free".into(),
            Call::Logging { on, categories } => format!(
                "logging {} {}",
                if *on { "on" } else { "off" },
                if categories.is_empty() {
                    "-".into()
                } else {
                    categories.join(",")
                }
            ),
            Call::Setup { start, stop } => match stop {
                Some(stop) => format!("setup {start:?} {stop:?}"),
                None => format!("setup {start:?} -"),
            },
            Call::EnterInit => "enter_init".into(),
            Call::ExitInit => "exit_init".into(),
            Call::Terminate => "terminate".into(),
            Call::Reset => "reset".into(),
            Call::Get(base, refs) => format!("{} {}", base_word(*base), self.refs(refs)),
            Call::SetReal(refs, v) => format!("set_real {} {}", self.refs(refs), Self::list(v)),
            Call::SetInteger(refs, v) => {
                format!("set_integer {} {}", self.refs(refs), Self::list(v))
            }
            Call::SetBoolean(refs, v) => {
                format!("set_boolean {} {}", self.refs(refs), Self::list(v))
            }
            Call::SetString(refs) => format!("set_string {}", self.refs(refs)),
            Call::GetState(s) => format!("get_state {}", slot_word(*s)),
            Call::SetState(s) => format!("set_state {}", slot_word(*s)),
            Call::FreeState(s) => format!("free_state {}", slot_word(*s)),
            Call::StateSize(s) => format!("state_size {}", slot_word(*s)),
            Call::Serialize(s) => format!("serialize {}", slot_word(*s)),
            Call::Deserialize { from, to, edits } => {
                let edits: Vec<String> = edits.iter().map(|(at, b)| format!("{at}:{b}")).collect();
                format!(
                    "deserialize {from} {to} {}",
                    if edits.is_empty() {
                        "-".into()
                    } else {
                        edits.join(",")
                    }
                )
            }
            Call::Directional(u, k) => {
                format!("directional {} {}", self.refs(u), self.refs(k))
            }
            Call::InputDerivatives(r, o, v) => format!(
                "input_derivatives {} {} {}",
                self.refs(r),
                Self::list(o),
                Self::list(v)
            ),
            Call::OutputDerivatives(r, o) => {
                format!("output_derivatives {} {}", self.refs(r), Self::list(o))
            }
            Call::DoStep(p, h) => format!("do_step {} {h:?}", Self::point(*p)),
            Call::CancelStep => "cancel_step".into(),
            Call::Status(f, kind) => format!(
                "status {} {kind}",
                STATUS_FNS.iter().find(|(g, _)| g == f).expect("every fn").1
            ),
            Call::EnterEvent => "enter_event".into(),
            Call::NewDiscrete => "new_discrete".into(),
            Call::EnterContinuous => "enter_continuous".into(),
            Call::Completed => "completed".into(),
            Call::SetTime(p) => format!("set_time {}", Self::point(*p)),
            Call::SetStates(n, v) => format!("set_states {n} {}", Self::list(v)),
            Call::GetDerivatives(n) => format!("get_derivatives {n}"),
            Call::GetIndicators(n) => format!("get_indicators {n}"),
            Call::GetStates(n) => format!("get_states {n}"),
            Call::GetNominals(n) => format!("get_nominals {n}"),
        }
    }

    /// The text of a sequence.
    pub fn write(&self, calls: &[Call]) -> String {
        calls.iter().fold(String::new(), |mut s, c| {
            let _ = writeln!(s, "{}", self.write_call(c));
            s
        })
    }

    /// Reads a sequence; blank lines and `#` comments are skipped. A line that cannot be
    /// read is an error naming it (a corpus file must be exact).
    pub fn read(&self, text: &str) -> Result<Vec<Call>, String> {
        text.lines()
            .enumerate()
            .map(|(i, l)| (i, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with("# ") && *l != "#")
            .map(|(i, l)| {
                self.read_call(l)
                    .ok_or_else(|| format!("line {}: cannot read `{l}`", i + 1))
            })
            .collect()
    }

    fn read_refs(&self, word: &str) -> Option<Refs> {
        if let Some(n) = word.strip_prefix("null*") {
            return n.parse().ok().map(Refs::Null);
        }
        if word == "-" {
            return Some(Refs::List(Vec::new()));
        }
        word.split(',')
            .map(|w| self.resolve(w))
            .collect::<Option<Vec<_>>>()
            .map(Refs::List)
    }

    fn read_list<T: std::str::FromStr>(word: &str) -> Option<Vec<T>> {
        if word == "-" {
            return Some(Vec::new());
        }
        word.split(',').map(|w| w.parse().ok()).collect()
    }

    fn read_point(word: &str) -> Option<Point> {
        match word.strip_prefix("now") {
            Some("") => Some(Point::Now(0.0)),
            Some(offset) => offset.parse().ok().map(Point::Now),
            None => word.parse().ok().map(Point::At),
        }
    }

    fn read_call(&self, line: &str) -> Option<Call> {
        let words: Vec<&str> = line.split_whitespace().collect();
        let arg = |i: usize| words.get(i).copied();
        let slot = |i: usize| arg(i).and_then(read_slot);
        Some(match words[0] {
            "instantiate" => Call::Instantiate {
                kind: match arg(1)? {
                    "me" => 0,
                    "cs" => 1,
                    k => k.parse().ok()?,
                },
                guid_ok: !words.contains(&"guid=bad"),
                name_ok: !words.contains(&"name=empty"),
                logging: words.contains(&"log=on"),
            },
            "free" => Call::Free,
            "logging" => Call::Logging {
                on: arg(1)? == "on",
                categories: match arg(2)? {
                    "-" => Vec::new(),
                    list => list.split(',').map(String::from).collect(),
                },
            },
            "setup" => Call::Setup {
                start: arg(1)?.parse().ok()?,
                stop: match arg(2)? {
                    "-" => None,
                    s => Some(s.parse().ok()?),
                },
            },
            "enter_init" => Call::EnterInit,
            "exit_init" => Call::ExitInit,
            "terminate" => Call::Terminate,
            "reset" => Call::Reset,
            "get_real" => Call::Get(BaseType::Real, self.read_refs(arg(1)?)?),
            "get_integer" => Call::Get(BaseType::Integer, self.read_refs(arg(1)?)?),
            "get_boolean" => Call::Get(BaseType::Boolean, self.read_refs(arg(1)?)?),
            "get_string" => Call::Get(BaseType::String, self.read_refs(arg(1)?)?),
            "set_real" => Call::SetReal(self.read_refs(arg(1)?)?, Self::read_list(arg(2)?)?),
            "set_integer" => Call::SetInteger(self.read_refs(arg(1)?)?, Self::read_list(arg(2)?)?),
            "set_boolean" => Call::SetBoolean(self.read_refs(arg(1)?)?, Self::read_list(arg(2)?)?),
            "set_string" => Call::SetString(self.read_refs(arg(1)?)?),
            "get_state" => Call::GetState(slot(1)?),
            "set_state" => Call::SetState(slot(1)?),
            "free_state" => Call::FreeState(slot(1)?),
            "state_size" => Call::StateSize(slot(1)?),
            "serialize" => Call::Serialize(slot(1)?),
            "deserialize" => Call::Deserialize {
                from: slot(1)?,
                to: slot(2)?,
                edits: match arg(3)? {
                    "-" => Vec::new(),
                    list => list
                        .split(',')
                        .map(|e| {
                            let (at, b) = e.split_once(':')?;
                            Some((at.parse().ok()?, b.parse().ok()?))
                        })
                        .collect::<Option<Vec<_>>>()?,
                },
            },
            "directional" => Call::Directional(self.read_refs(arg(1)?)?, self.read_refs(arg(2)?)?),
            "input_derivatives" => Call::InputDerivatives(
                self.read_refs(arg(1)?)?,
                Self::read_list(arg(2)?)?,
                Self::read_list(arg(3)?)?,
            ),
            "output_derivatives" => {
                Call::OutputDerivatives(self.read_refs(arg(1)?)?, Self::read_list(arg(2)?)?)
            }
            "do_step" => Call::DoStep(Self::read_point(arg(1)?)?, arg(2)?.parse().ok()?),
            "cancel_step" => Call::CancelStep,
            "status" => {
                let word = arg(1)?;
                Call::Status(
                    STATUS_FNS.iter().find(|(_, w)| *w == word)?.0,
                    arg(2)?.parse().ok()?,
                )
            }
            "enter_event" => Call::EnterEvent,
            "new_discrete" => Call::NewDiscrete,
            "enter_continuous" => Call::EnterContinuous,
            "completed" => Call::Completed,
            "set_time" => Call::SetTime(Self::read_point(arg(1)?)?),
            "set_states" => Call::SetStates(arg(1)?.parse().ok()?, Self::read_list(arg(2)?)?),
            "get_derivatives" => Call::GetDerivatives(arg(1)?.parse().ok()?),
            "get_indicators" => Call::GetIndicators(arg(1)?.parse().ok()?),
            "get_states" => Call::GetStates(arg(1)?.parse().ok()?),
            "get_nominals" => Call::GetNominals(arg(1)?.parse().ok()?),
            _ => return None,
        })
    }
}

fn slot_word(slot: usize) -> String {
    if slot == BOGUS {
        "bogus".into()
    } else {
        slot.to_string()
    }
}

fn read_slot(word: &str) -> Option<usize> {
    if word == "bogus" {
        return Some(BOGUS);
    }
    word.parse().ok().filter(|s| *s < SLOTS)
}

// ----- the oracle -----

/// The states of the FMI 2.0 state machines that a call can be made in (the error and
/// fatal states are not modelled: a failed call changes nothing, and a fatal answer ends
/// the judgement of a sequence).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Initialization mode.
    Initialization,
    /// Model exchange: event mode.
    Event,
    /// Model exchange: continuous-time mode.
    Continuous,
    /// Co-simulation: step complete.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
}

use State::{
    Continuous as CONT, Event as EVENT, Initialization as INIT, Instantiated as INST,
    StepComplete as STEP, Terminated as TERM,
};

/// What the harness knows of the instance: its interface (`true`: co-simulation), its
/// state, its time.
#[derive(Debug, Clone, Copy)]
pub struct Oracle {
    /// Co-simulation (true) or model exchange.
    pub cs: bool,
    /// The state the FMU should be in.
    pub state: State,
    /// The FMU's time as the harness tracks it (NaN: unknown).
    pub time: f64,
}

fn settable_now(v: &ScalarVariable, cs: bool, state: State) -> Result<(), String> {
    let initial = v.effective_initial();
    let exact_or_approx = matches!(initial, Some(Initial::Exact | Initial::Approx));
    let input = v.causality == Causality::Input;
    let tunable_parameter =
        v.causality == Causality::Parameter && v.variability == Variability::Tunable;
    let ok = v.variability != Variability::Constant
        && match state {
            // Footnote 1 (plus inputs, see the module text).
            INST => exact_or_approx || input,
            // Footnote 3.
            INIT => initial == Some(Initial::Exact) || input,
            // Footnotes 4 and 6.
            EVENT | STEP => input || tunable_parameter,
            // Footnote 5.
            CONT => input && v.variability == Variability::Continuous,
            TERM => false,
        };
    let _ = cs;
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{} ({:?}, {:?}, initial {:?}) may not be set in {state:?}",
            v.name, v.causality, v.variability, initial
        ))
    }
}

impl Oracle {
    fn states_of(&self, cs_states: &[State], me_states: &[State]) -> bool {
        if self.cs {
            cs_states.contains(&self.state)
        } else {
            me_states.contains(&self.state)
        }
    }

    /// Why the standard does not allow `call` now (None: it is allowed, and the FMU may
    /// still refuse it by a value rule). The tables of FMI 2.0.4, sections 3.2.3 (model
    /// exchange) and 4.2.4 (co-simulation).
    #[allow(clippy::too_many_lines)]
    pub fn refusal(&self, fmu: &Fmu, call: &Call) -> Option<String> {
        let d = &fmu.description;
        let nx = d.states().len();
        let cs_only =
            |name: &str| (!self.cs).then(|| format!("{name} on a model-exchange instance"));
        let me_only = |name: &str| {
            self.cs
                .then(|| format!("{name} on a co-simulation instance"))
        };
        let only_in = |cs_states: &[State], me_states: &[State], name: &str| {
            (!self.states_of(cs_states, me_states)).then(|| format!("{name} in {:?}", self.state))
        };
        let refs_of = |refs: &Refs, base: BaseType| -> Option<String> {
            match refs {
                Refs::Null(0) => None,
                Refs::Null(n) => Some(format!("a NULL array of {n}")),
                Refs::List(vrs) => vrs.iter().find_map(|vr| {
                    d.variable(base, *vr)
                        .is_none()
                        .then(|| format!("no {base:?} variable has value reference {vr}"))
                }),
            }
        };
        let variable = |base: BaseType, vr: u32| d.variable(base, vr);
        let sets = |refs: &Refs, base: BaseType, name: &str, cs_states: &[State]| {
            only_in(
                cs_states,
                if base == BaseType::Real {
                    &[INST, INIT, EVENT, CONT]
                } else {
                    &[INST, INIT, EVENT]
                },
                name,
            )
            .or_else(|| refs_of(refs, base))
            .or_else(|| match refs {
                Refs::List(vrs) => vrs
                    .iter()
                    .find_map(|vr| settable_now(variable(base, *vr)?, self.cs, self.state).err()),
                Refs::Null(_) => None,
            })
        };
        let get_states: &[State] = &[INIT, EVENT, CONT, STEP, TERM];
        match call {
            // Allowed in every state; Deserialize and FreeState judge only their bytes and
            // handle, which the FMU checks (a NULL state is nothing to free).
            Call::Instantiate { .. }
            | Call::Free
            | Call::Logging { .. }
            | Call::Reset
            | Call::FreeState(_)
            | Call::Deserialize { .. } => None,
            Call::Setup { start, stop } => only_in(&[INST], &[INST], "fmi2SetupExperiment")
                .or_else(|| (!start.is_finite()).then(|| format!("startTime {start}")))
                .or_else(|| {
                    stop.filter(|s| !(s.is_finite() && s >= start))
                        .map(|s| format!("stopTime {s} before startTime {start}"))
                }),
            Call::EnterInit => only_in(&[INST], &[INST], "fmi2EnterInitializationMode"),
            Call::ExitInit => only_in(&[INIT], &[INIT], "fmi2ExitInitializationMode"),
            Call::Terminate => only_in(&[STEP], &[EVENT, CONT], "fmi2Terminate"),
            Call::Get(base, refs) => {
                only_in(get_states, get_states, "fmi2Get").or_else(|| refs_of(refs, *base))
            }
            Call::SetReal(refs, values) => {
                sets(refs, BaseType::Real, "fmi2SetReal", &[INST, INIT, STEP]).or_else(|| {
                    values
                        .iter()
                        .take(refs.len())
                        .find(|v| !v.is_finite())
                        .map(|v| format!("the value {v}"))
                })
            }
            Call::SetInteger(refs, _) => sets(
                refs,
                BaseType::Integer,
                "fmi2SetInteger",
                &[INST, INIT, STEP],
            ),
            Call::SetBoolean(refs, _) => sets(
                refs,
                BaseType::Boolean,
                "fmi2SetBoolean",
                &[INST, INIT, STEP],
            ),
            Call::SetString(refs) => {
                sets(refs, BaseType::String, "fmi2SetString", &[INST, INIT, STEP])
            }
            Call::GetState(slot)
            | Call::SetState(slot)
            | Call::StateSize(slot)
            | Call::Serialize(slot) => {
                (*slot == BOGUS).then(|| "a state handle no instance gave out".to_string())
            }
            Call::Directional(unknowns, knowns) => {
                only_in(get_states, get_states, "fmi2GetDirectionalDerivative")
                    .or_else(|| {
                        (!d.capabilities.provides_directional_derivative)
                            .then(|| "providesDirectionalDerivative is false".to_string())
                    })
                    .or_else(|| refs_of(unknowns, BaseType::Real))
                    .or_else(|| refs_of(knowns, BaseType::Real))
            }
            Call::InputDerivatives(refs, orders, values) => cs_only("fmi2SetRealInputDerivatives")
                .or_else(|| only_in(&[INST, INIT, STEP], &[], "fmi2SetRealInputDerivatives"))
                .or_else(|| refs_of(refs, BaseType::Real))
                .or_else(|| match refs {
                    Refs::List(vrs) => vrs.iter().find_map(|vr| {
                        (variable(BaseType::Real, *vr)?.causality != Causality::Input)
                            .then(|| format!("value reference {vr} is not an input"))
                    }),
                    Refs::Null(_) => None,
                })
                .or_else(|| {
                    orders
                        .iter()
                        .take(refs.len())
                        .find(|o| **o < 1)
                        .map(|o| format!("derivative order {o}"))
                })
                .or_else(|| {
                    values
                        .iter()
                        .take(refs.len())
                        .find(|v| !v.is_finite())
                        .map(|v| format!("the value {v}"))
                }),
            Call::OutputDerivatives(refs, orders) => cs_only("fmi2GetRealOutputDerivatives")
                .or_else(|| only_in(&[STEP, TERM], &[], "fmi2GetRealOutputDerivatives"))
                .or_else(|| refs_of(refs, BaseType::Real))
                .or_else(|| match refs {
                    Refs::List(vrs) => vrs.iter().find_map(|vr| {
                        (variable(BaseType::Real, *vr)?.causality != Causality::Output)
                            .then(|| format!("value reference {vr} is not an output"))
                    }),
                    Refs::Null(_) => None,
                })
                .or_else(|| {
                    let max = i32::try_from(d.capabilities.max_output_derivative_order)
                        .unwrap_or(i32::MAX);
                    orders
                        .iter()
                        .take(refs.len())
                        .find(|o| **o < 1 || **o > max)
                        .map(|o| format!("derivative order {o}, maxOutputDerivativeOrder {max}"))
                }),
            Call::DoStep(point, h) => cs_only("fmi2DoStep")
                .or_else(|| only_in(&[STEP], &[], "fmi2DoStep"))
                .or_else(|| (!(h.is_finite() && *h > 0.0)).then(|| format!("step {h}")))
                .or_else(|| {
                    let t = self.at(*point);
                    // Far beyond rounding from the FMU's time (when the harness knows it).
                    (self.time.is_finite()
                        && !(t.is_finite()
                            && (t - self.time).abs() <= 1e-9 * self.time.abs().max(1.0)))
                    .then(|| format!("communication point {t}, the FMU is at {}", self.time))
                }),
            Call::CancelStep => cs_only("fmi2CancelStep")
                .or_else(|| Some("fmi2CancelStep without a pending step".into())),
            Call::Status(_, _) => {
                cs_only("fmi2Get*Status").or_else(|| only_in(&[STEP, TERM], &[], "fmi2Get*Status"))
            }
            Call::EnterEvent => me_only("fmi2EnterEventMode")
                .or_else(|| only_in(&[], &[EVENT, CONT], "fmi2EnterEventMode")),
            Call::NewDiscrete => me_only("fmi2NewDiscreteStates")
                .or_else(|| only_in(&[], &[EVENT], "fmi2NewDiscreteStates")),
            Call::EnterContinuous => me_only("fmi2EnterContinuousTimeMode")
                .or_else(|| only_in(&[], &[EVENT], "fmi2EnterContinuousTimeMode")),
            Call::Completed => me_only("fmi2CompletedIntegratorStep")
                .or_else(|| only_in(&[], &[CONT], "fmi2CompletedIntegratorStep")),
            Call::SetTime(point) => me_only("fmi2SetTime")
                .or_else(|| only_in(&[], &[EVENT, CONT], "fmi2SetTime"))
                .or_else(|| {
                    let t = self.at(*point);
                    (!(t.is_finite() || self.time.is_nan() && matches!(point, Point::Now(_))))
                        .then(|| format!("time {t}"))
                }),
            Call::SetStates(n, values) => me_only("fmi2SetContinuousStates")
                .or_else(|| only_in(&[], &[CONT], "fmi2SetContinuousStates"))
                .or_else(|| (*n != nx).then(|| format!("nx = {n}, the model has {nx}")))
                .or_else(|| {
                    values
                        .iter()
                        .take(*n)
                        .find(|v| !v.is_finite())
                        .map(|v| format!("the state {v}"))
                }),
            Call::GetDerivatives(n) => me_only("fmi2GetDerivatives")
                .or_else(|| only_in(&[], &[INIT, EVENT, CONT, TERM], "fmi2GetDerivatives"))
                .or_else(|| (*n != nx).then(|| format!("nx = {n}, the model has {nx}"))),
            Call::GetStates(n) => me_only("fmi2GetContinuousStates")
                .or_else(|| only_in(&[], &[INIT, EVENT, CONT, TERM], "fmi2GetContinuousStates"))
                .or_else(|| (*n != nx).then(|| format!("nx = {n}, the model has {nx}"))),
            Call::GetNominals(n) => me_only("fmi2GetNominalsOfContinuousStates")
                .or_else(|| {
                    only_in(
                        &[],
                        &[INST, EVENT, CONT, TERM],
                        "fmi2GetNominalsOfContinuousStates",
                    )
                })
                .or_else(|| (*n != nx).then(|| format!("nx = {n}, the model has {nx}"))),
            Call::GetIndicators(n) => me_only("fmi2GetEventIndicators")
                .or_else(|| only_in(&[], &[INIT, EVENT, CONT, TERM], "fmi2GetEventIndicators"))
                .or_else(|| (*n != 0).then(|| format!("ni = {n}, the model has none"))),
        }
    }

    fn at(&self, point: Point) -> f64 {
        match point {
            Point::Now(offset) => self.time + offset,
            Point::At(t) => t,
        }
    }
}

/// The state a serialized FMU state says it was saved in: the FMI layer's documented
/// layout (tag `FMI2STAT`, u32 format, u32 GUID length, the GUID, one mode byte).
fn saved_state(bytes: &[u8]) -> Option<State> {
    let guid_length = u32::from_le_bytes(bytes.get(12..16)?.try_into().ok()?) as usize;
    let mode = *bytes.get(16usize.checked_add(guid_length)?)?;
    Some(match mode {
        1 => INST,
        2 => INIT,
        4 => EVENT,
        8 => CONT,
        16 => STEP,
        32 => TERM,
        _ => return None,
    })
}

// ----- running a sequence -----

/// A saved state the harness holds: the handle, and what the oracle knows of it.
#[derive(Clone, Copy)]
struct Slot {
    handle: fmi2FMUstate,
    state: State,
    time: f64,
}

/// Runs calls against one FMU and judges each.
pub struct Exec<'a> {
    fmu: &'a Fmu,
    c: fmi2Component,
    /// The importer's side: the logger that records every message, calloc/free.
    log: Host,
    oracle: Option<Oracle>,
    slots: [Option<Slot>; SLOTS],
    /// Bytes last serialized from each slot (kept across instances).
    bytes: [Option<(Vec<u8>, f64)>; SLOTS],
    /// A call slower than this is a hang.
    call_limit: Duration,
    /// Set after fmi2Fatal: the rest of the sequence is not judged.
    fatal: bool,
    /// What was found, and how many C calls were made.
    pub outcome: Outcome,
}

impl Drop for Exec<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance of this FMU.
            unsafe { (self.fmu.api.free_instance)(self.c) };
        }
    }
}

const BOGUS_HANDLE: usize = 0x00de_ad00;

impl<'a> Exec<'a> {
    /// A harness with no instance yet.
    pub fn new(fmu: &'a Fmu, call_limit: Duration) -> Self {
        Self {
            fmu,
            c: std::ptr::null_mut(),
            log: Host::new(),
            oracle: None,
            slots: [None; SLOTS],
            bytes: [const { None }; SLOTS],
            call_limit,
            fatal: false,
            outcome: Outcome::default(),
        }
    }

    /// Whether a message after the first `from` was logged with a NULL text or category.
    /// The shared host records a NULL as "(NULL)" instead of reading it; no message or
    /// category of the layer is that bare text, so it stands for a NULL the FMU passed,
    /// still a finding, as it was (a crash) when the harness had its own logger.
    fn logged_null(&self, from: usize) -> bool {
        self.log
            .since(from)
            .iter()
            .any(|(_, category, message)| category == "(NULL)" || message == "(NULL)")
    }

    fn problem(&mut self, kind: Kind, call: &str, message: impl Into<String>) {
        self.outcome.problems.push(Problem {
            kind,
            message: format!("`{call}`: {}", message.into()),
        });
    }

    /// Gives slot `slot` serialized bytes to deserialize from (the state target's input).
    pub fn preload(&mut self, slot: usize, bytes: Vec<u8>) {
        self.bytes[slot] = Some((bytes, f64::NAN));
    }

    /// The FMU's time as the harness tracks it (None without an instance).
    pub fn time(&self) -> Option<f64> {
        self.oracle.map(|o| o.time)
    }

    /// Whether `slot` holds a saved state the FMU handed out.
    pub fn holds_state(&self, slot: usize) -> bool {
        self.slots[slot].is_some()
    }

    /// The bytes last serialized from `slot`, if any.
    pub fn serialized(&self, slot: usize) -> Option<&[u8]> {
        self.bytes[slot].as_ref().map(|(b, _)| b.as_slice())
    }

    /// The current serialized state of the instance (for "a failed call changes
    /// nothing"), through the C functions.
    fn snapshot(&mut self) -> Option<Vec<u8>> {
        if self.c.is_null() || self.fatal {
            return None;
        }
        let api = &self.fmu.api;
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut size: size_t = 0;
        self.outcome.calls += 4;
        // SAFETY: a live instance; the out pointers are ours.
        unsafe {
            if (api.get_fmu_state)(self.c, &raw mut state) != fmi2Status::fmi2OK {
                return None;
            }
            let mut bytes = None;
            if (api.serialized_size)(self.c, state, &raw mut size) == fmi2Status::fmi2OK {
                let mut buffer = vec![0u8; size];
                if (api.serialize)(self.c, state, buffer.as_mut_ptr().cast(), size)
                    == fmi2Status::fmi2OK
                {
                    bytes = Some(buffer);
                }
            }
            (api.free_fmu_state)(self.c, &raw mut state);
            bytes
        }
    }

    fn changes_state(call: &Call) -> bool {
        !matches!(
            call,
            Call::Get(..)
                | Call::StateSize(_)
                | Call::Serialize(_)
                | Call::Directional(..)
                | Call::OutputDerivatives(..)
                | Call::Status(..)
                | Call::GetDerivatives(_)
                | Call::GetIndicators(_)
                | Call::GetStates(_)
                | Call::GetNominals(_)
                | Call::Instantiate { .. }
                | Call::Free
        )
    }

    /// Runs a whole sequence.
    pub fn run(&mut self, calls: &[Call]) {
        let script = Script::new(&self.fmu.description);
        for call in calls {
            if self.fatal {
                break;
            }
            self.call(call, &script.write_call(call));
        }
    }

    /// Runs and judges one call.
    #[allow(clippy::too_many_lines)]
    pub fn call(&mut self, call: &Call, text: &str) {
        if matches!(call, Call::Instantiate { .. }) && !self.c.is_null() {
            return;
        }
        if let Call::Deserialize { from, .. } = call
            && self.bytes[(*from).min(SLOTS - 1)].is_none()
        {
            return;
        }
        let refusal = self.oracle.map(|o| o.refusal(self.fmu, call));
        let before = if Self::changes_state(call) {
            self.snapshot()
        } else {
            None
        };
        let logged = self.log.len();
        let started = Instant::now();
        let (status, reals) = self.perform(call);
        let took = started.elapsed();
        self.outcome.calls += 1;
        if took > self.call_limit {
            self.problem(
                Kind::Hang,
                text,
                format!(
                    "took {:.2} s (limit {:.2} s)",
                    took.as_secs_f64(),
                    self.call_limit.as_secs_f64()
                ),
            );
        }
        if self.logged_null(logged) {
            self.problem(
                Kind::Wrong,
                text,
                "a message logged with a NULL text or category",
            );
        }
        let Some(status) = status else {
            return;
        };
        let has_instance = self.oracle.is_some() || !self.c.is_null();
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Error => {}
            fmi2Status::fmi2Fatal => {
                let message = self.log.last_message();
                self.problem(Kind::Crash, text, format!("fmi2Fatal: {message}"));
                self.fatal = true;
                return;
            }
            other => self.problem(
                Kind::Wrong,
                text,
                format!("{other:?}, which this FMU never returns"),
            ),
        }
        if status == fmi2Status::fmi2Error {
            if has_instance && self.log.len() == logged {
                self.problem(Kind::Wrong, text, "fmi2Error without a logged message");
            }
            if let Some(before) = before {
                let after = self.snapshot().unwrap_or_default();
                if after != before {
                    let at = before
                        .iter()
                        .zip(&after)
                        .take_while(|(a, b)| a == b)
                        .count();
                    self.problem(
                        Kind::Wrong,
                        text,
                        format!(
                            "a failed call changed the FMU's state (its {} serialized bytes \
                             differ from byte {at} on; {} after)",
                            before.len(),
                            after.len()
                        ),
                    );
                }
            }
            return;
        }
        // fmi2OK from here.
        if self.oracle.is_none() && !matches!(call, Call::Free) {
            self.problem(Kind::Wrong, text, "fmi2OK without an instance");
            return;
        }
        if let Some(Some(why)) = refusal {
            self.problem(
                Kind::Wrong,
                text,
                format!("fmi2OK for a call outside the standard's table: {why}"),
            );
        }
        if let Some(v) = reals.iter().find(|v| !v.is_finite()) {
            self.problem(Kind::Wrong, text, format!("fmi2OK with the value {v}"));
        }
        self.advance(call, text);
    }

    /// The oracle's state after `call` succeeded.
    fn advance(&mut self, call: &Call, text: &str) {
        let Some(oracle) = self.oracle.as_mut() else {
            return;
        };
        match call {
            Call::Setup { start, .. } => oracle.time = *start,
            Call::EnterInit => oracle.state = INIT,
            Call::ExitInit => oracle.state = if oracle.cs { STEP } else { EVENT },
            Call::Terminate => oracle.state = TERM,
            Call::Reset => {
                oracle.state = INST;
                oracle.time = 0.0;
            }
            Call::EnterEvent => oracle.state = EVENT,
            Call::EnterContinuous => oracle.state = CONT,
            Call::SetTime(p) => {
                oracle.time = match p {
                    Point::Now(offset) if oracle.time.is_nan() => *offset,
                    _ => oracle.at(*p),
                };
            }
            Call::SetState(slot) | Call::GetState(slot) if *slot == BOGUS => {}
            Call::SetState(slot) => {
                if let Some(s) = self.slots[*slot] {
                    let cs = oracle.cs;
                    oracle.state = s.state;
                    oracle.time = s.time;
                    let foreign = if cs {
                        matches!(s.state, EVENT | CONT)
                    } else {
                        s.state == STEP
                    };
                    if foreign {
                        let interface = if cs {
                            "co-simulation"
                        } else {
                            "model-exchange"
                        };
                        self.problem(
                            Kind::Wrong,
                            text,
                            format!(
                                "a {interface} instance accepted a saved state in {:?}",
                                s.state
                            ),
                        );
                        // Judging on would blame the FMU again for the same fault.
                        self.fatal = true;
                    }
                }
            }
            Call::GetState(slot) => {
                let (state, time) = (oracle.state, oracle.time);
                if let Some(s) = self.slots[*slot].as_mut() {
                    s.state = state;
                    s.time = time;
                }
            }
            _ => {}
        }
    }

    fn vrs(refs: &Refs) -> (Vec<u32>, bool) {
        match refs {
            Refs::List(v) => (v.clone(), false),
            Refs::Null(n) => (vec![0; *n], true),
        }
    }

    fn padded<T: Copy + Default>(values: &[T], n: usize) -> Vec<T> {
        (0..n)
            .map(|i| values.get(i).copied().unwrap_or_default())
            .collect()
    }

    /// Makes the C call; returns its status (None when nothing was called) and the reals
    /// it handed back.
    #[allow(clippy::too_many_lines)]
    fn perform(&mut self, call: &Call) -> (Option<fmi2Status>, Vec<f64>) {
        let api = self.fmu.api;
        let c = self.c;
        let ptr = |v: &Vec<u32>, null: bool| if null { std::ptr::null() } else { v.as_ptr() };
        // SAFETY (every call below): `c` is NULL or a live instance of this FMU, every
        // array has at least the count passed with it (or is NULL), out pointers are ours.
        unsafe {
            let status = match call {
                Call::Instantiate {
                    kind,
                    guid_ok,
                    name_ok,
                    logging,
                } => {
                    // Not `Host::instantiate`: that passes logging off, and the call under
                    // test chooses its own name, GUID and logging flag.
                    let callbacks = self.log.callbacks();
                    let name = CString::new(if *name_ok { "fuzz" } else { "" }).expect("no NUL");
                    let guid = CString::new(if *guid_ok {
                        self.fmu.guid.as_str()
                    } else {
                        "{00000000-0000-0000-0000-000000000000}"
                    })
                    .expect("no NUL");
                    let logged = self.log.len();
                    self.c = (api.instantiate)(
                        name.as_ptr(),
                        *kind,
                        guid.as_ptr(),
                        std::ptr::null(),
                        &raw const callbacks,
                        0,
                        fmi2Boolean::from(*logging),
                    );
                    let valid = *guid_ok && *name_ok && matches!(kind, 0 | 1);
                    let text = Script::new(&self.fmu.description).write_call(call);
                    if self.c.is_null() {
                        if valid {
                            self.problem(
                                Kind::Wrong,
                                &text,
                                "a valid fmi2Instantiate returned NULL",
                            );
                        } else if self.log.len() == logged {
                            self.problem(
                                Kind::Wrong,
                                &text,
                                "NULL from fmi2Instantiate without a message",
                            );
                        }
                    } else if !valid {
                        self.problem(
                            Kind::Wrong,
                            &text,
                            "an invalid fmi2Instantiate returned an instance",
                        );
                    } else {
                        self.oracle = Some(Oracle {
                            cs: *kind == 1,
                            state: INST,
                            time: 0.0,
                        });
                    }
                    return (None, Vec::new());
                }
                Call::Free => {
                    (api.free_instance)(c);
                    self.c = std::ptr::null_mut();
                    self.oracle = None;
                    self.slots = [None; SLOTS];
                    return (None, Vec::new());
                }
                Call::Logging { on, categories } => {
                    let names: Vec<CString> = categories
                        .iter()
                        .map(|n| CString::new(n.as_str()).unwrap_or_default())
                        .collect();
                    let pointers: Vec<fmi2String> = names.iter().map(|n| n.as_ptr()).collect();
                    (api.set_debug_logging)(
                        c,
                        fmi2Boolean::from(*on),
                        pointers.len(),
                        pointers.as_ptr(),
                    )
                }
                Call::Setup { start, stop } => (api.setup_experiment)(
                    c,
                    0,
                    0.0,
                    *start,
                    fmi2Boolean::from(stop.is_some()),
                    stop.unwrap_or(0.0),
                ),
                Call::EnterInit => (api.enter_initialization_mode)(c),
                Call::ExitInit => (api.exit_initialization_mode)(c),
                Call::Terminate => (api.terminate)(c),
                Call::Reset => (api.reset)(c),
                Call::Get(base, refs) => {
                    let (vrs, null) = Self::vrs(refs);
                    let n = vrs.len();
                    match base {
                        BaseType::Real => {
                            let mut out = vec![0.0; n];
                            let s = (api.get_real)(c, ptr(&vrs, null), n, out.as_mut_ptr());
                            return (
                                Some(s),
                                if s == fmi2Status::fmi2OK {
                                    out
                                } else {
                                    Vec::new()
                                },
                            );
                        }
                        BaseType::Integer => {
                            let mut out = vec![0; n];
                            (api.get_integer)(c, ptr(&vrs, null), n, out.as_mut_ptr())
                        }
                        BaseType::Boolean => {
                            let mut out = vec![7; n];
                            let s = (api.get_boolean)(c, ptr(&vrs, null), n, out.as_mut_ptr());
                            if s == fmi2Status::fmi2OK && out.iter().any(|b| *b != 0 && *b != 1) {
                                self.problem(
                                    Kind::Wrong,
                                    "get_boolean",
                                    format!("fmi2OK with {out:?}, not fmi2True/fmi2False"),
                                );
                            }
                            s
                        }
                        BaseType::String => {
                            let mut out = vec![std::ptr::null(); n];
                            (api.get_string)(c, ptr(&vrs, null), n, out.as_mut_ptr())
                        }
                    }
                }
                Call::SetReal(refs, values) => {
                    let (vrs, null) = Self::vrs(refs);
                    let v = Self::padded(values, vrs.len());
                    (api.set_real)(
                        c,
                        ptr(&vrs, null),
                        vrs.len(),
                        if null { std::ptr::null() } else { v.as_ptr() },
                    )
                }
                Call::SetInteger(refs, values) => {
                    let (vrs, null) = Self::vrs(refs);
                    let v = Self::padded(values, vrs.len());
                    (api.set_integer)(
                        c,
                        ptr(&vrs, null),
                        vrs.len(),
                        if null { std::ptr::null() } else { v.as_ptr() },
                    )
                }
                Call::SetBoolean(refs, values) => {
                    let (vrs, null) = Self::vrs(refs);
                    let v = Self::padded(values, vrs.len());
                    (api.set_boolean)(
                        c,
                        ptr(&vrs, null),
                        vrs.len(),
                        if null { std::ptr::null() } else { v.as_ptr() },
                    )
                }
                Call::SetString(refs) => {
                    let (vrs, null) = Self::vrs(refs);
                    let text = CString::new("x").expect("no NUL");
                    let v = vec![text.as_ptr(); vrs.len()];
                    (api.set_string)(c, ptr(&vrs, null), vrs.len(), v.as_ptr())
                }
                Call::GetState(slot) => {
                    if *slot == BOGUS {
                        let mut handle = BOGUS_HANDLE as fmi2FMUstate;
                        (api.get_fmu_state)(c, &raw mut handle)
                    } else {
                        let mut handle =
                            self.slots[*slot].map_or(std::ptr::null_mut(), |s| s.handle);
                        let s = (api.get_fmu_state)(c, &raw mut handle);
                        if s == fmi2Status::fmi2OK {
                            if handle.is_null() {
                                self.problem(Kind::Wrong, "get_state", "fmi2OK with a NULL state");
                            } else if let Some(o) = self.oracle {
                                self.slots[*slot] = Some(Slot {
                                    handle,
                                    state: o.state,
                                    time: o.time,
                                });
                            }
                        }
                        s
                    }
                }
                Call::SetState(slot) => (api.set_fmu_state)(c, self.handle(*slot)),
                Call::FreeState(slot) => {
                    let mut handle = self.handle(*slot);
                    let s = (api.free_fmu_state)(c, &raw mut handle);
                    if s == fmi2Status::fmi2OK && *slot < SLOTS {
                        self.slots[*slot] = None;
                    }
                    s
                }
                Call::StateSize(slot) => {
                    let mut size: size_t = 0;
                    (api.serialized_size)(c, self.handle(*slot), &raw mut size)
                }
                Call::Serialize(slot) => {
                    let handle = self.handle(*slot);
                    let mut size: size_t = 0;
                    let s = (api.serialized_size)(c, handle, &raw mut size);
                    self.outcome.calls += 1;
                    if s == fmi2Status::fmi2OK {
                        // A wrong size first: it must be refused and write nothing.
                        let mut buffer = vec![0u8; size + 1];
                        let wrong =
                            (api.serialize)(c, handle, buffer.as_mut_ptr().cast(), size + 1);
                        self.outcome.calls += 1;
                        if wrong != fmi2Status::fmi2Error {
                            self.problem(
                                Kind::Wrong,
                                "serialize",
                                format!("{wrong:?} for a buffer of the wrong size"),
                            );
                        }
                        let s = (api.serialize)(c, handle, buffer.as_mut_ptr().cast(), size);
                        if s == fmi2Status::fmi2OK && *slot < SLOTS {
                            buffer.truncate(size);
                            let time = self.slots[*slot].map_or(f64::NAN, |s| s.time);
                            self.bytes[*slot] = Some((buffer, time));
                        }
                        s
                    } else {
                        s
                    }
                }
                Call::Deserialize { from, to, edits } => {
                    let Some((mut bytes, time)) = self.bytes[(*from).min(SLOTS - 1)].clone() else {
                        return (None, Vec::new());
                    };
                    for (at, b) in edits {
                        if !bytes.is_empty() {
                            let i = at % bytes.len();
                            bytes[i] = *b;
                        }
                    }
                    let mut handle: fmi2FMUstate = std::ptr::null_mut();
                    let s =
                        (api.deserialize)(c, bytes.as_ptr().cast(), bytes.len(), &raw mut handle);
                    if s == fmi2Status::fmi2OK {
                        let to = (*to).min(SLOTS - 1);
                        match saved_state(&bytes) {
                            Some(state) if !handle.is_null() => {
                                let time = if edits.is_empty() { time } else { f64::NAN };
                                self.slots[to] = Some(Slot {
                                    handle,
                                    state,
                                    time,
                                });
                            }
                            _ => self.problem(
                                Kind::Wrong,
                                "deserialize",
                                "fmi2OK for bytes without a valid mode, or with a NULL state",
                            ),
                        }
                    }
                    s
                }
                Call::Directional(unknowns, knowns) => {
                    let (u, un) = Self::vrs(unknowns);
                    let (k, kn) = Self::vrs(knowns);
                    let seed = vec![1.0; k.len()];
                    let mut out = vec![0.0; u.len()];
                    let s = (api.directional_derivative)(
                        c,
                        ptr(&u, un),
                        u.len(),
                        ptr(&k, kn),
                        k.len(),
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    return (
                        Some(s),
                        if s == fmi2Status::fmi2OK {
                            out
                        } else {
                            Vec::new()
                        },
                    );
                }
                Call::InputDerivatives(refs, orders, values) => {
                    let (vrs, null) = Self::vrs(refs);
                    let o = Self::padded(orders, vrs.len());
                    let v = Self::padded(values, vrs.len());
                    (api.set_input_derivatives)(
                        c,
                        ptr(&vrs, null),
                        vrs.len(),
                        o.as_ptr(),
                        v.as_ptr(),
                    )
                }
                Call::OutputDerivatives(refs, orders) => {
                    let (vrs, null) = Self::vrs(refs);
                    let o = Self::padded(orders, vrs.len());
                    let mut out = vec![0.0; vrs.len()];
                    let s = (api.get_output_derivatives)(
                        c,
                        ptr(&vrs, null),
                        vrs.len(),
                        o.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    return (
                        Some(s),
                        if s == fmi2Status::fmi2OK {
                            out
                        } else {
                            Vec::new()
                        },
                    );
                }
                Call::DoStep(point, h) => {
                    self.learn_time();
                    let t = self.oracle.map_or(0.0, |o| o.at(*point));
                    let s = (api.do_step)(c, t, *h, 1);
                    if s == fmi2Status::fmi2OK {
                        self.after_step(t, *h);
                    }
                    s
                }
                Call::CancelStep => (api.cancel_step)(c),
                Call::Status(f, kind) => match f {
                    StatusFn::Plain => {
                        let mut v = fmi2Status::fmi2OK;
                        (api.get_status)(c, *kind, &raw mut v)
                    }
                    StatusFn::Real => {
                        let mut v = 0.0;
                        let s = (api.get_real_status)(c, *kind, &raw mut v);
                        return (
                            Some(s),
                            if s == fmi2Status::fmi2OK {
                                vec![v]
                            } else {
                                Vec::new()
                            },
                        );
                    }
                    StatusFn::Integer => {
                        let mut v = 0;
                        (api.get_integer_status)(c, *kind, &raw mut v)
                    }
                    StatusFn::Boolean => {
                        let mut v = 0;
                        (api.get_boolean_status)(c, *kind, &raw mut v)
                    }
                    StatusFn::String => {
                        let mut v = std::ptr::null();
                        (api.get_string_status)(c, *kind, &raw mut v)
                    }
                },
                Call::EnterEvent => (api.enter_event_mode)(c),
                Call::NewDiscrete => {
                    let mut info = fmi2EventInfo {
                        newDiscreteStatesNeeded: 0,
                        terminateSimulation: 0,
                        nominalsOfContinuousStatesChanged: 0,
                        valuesOfContinuousStatesChanged: 0,
                        nextEventTimeDefined: 0,
                        nextEventTime: 0.0,
                    };
                    (api.new_discrete_states)(c, &raw mut info)
                }
                Call::EnterContinuous => (api.enter_continuous_time_mode)(c),
                Call::Completed => {
                    let (mut event, mut terminate) = (0, 0);
                    (api.completed_integrator_step)(c, 1, &raw mut event, &raw mut terminate)
                }
                Call::SetTime(point) => {
                    // With the time unknown (an edited saved state), "now" is 0.
                    let t = match (self.oracle, point) {
                        (Some(o), Point::Now(offset)) if o.time.is_nan() => *offset,
                        (Some(o), _) => o.at(*point),
                        (None, _) => 0.0,
                    };
                    (api.set_time)(c, t)
                }
                Call::SetStates(n, values) => {
                    let v = Self::padded(values, *n);
                    (api.set_continuous_states)(c, v.as_ptr(), *n)
                }
                Call::GetDerivatives(n)
                | Call::GetIndicators(n)
                | Call::GetStates(n)
                | Call::GetNominals(n) => {
                    let mut out = vec![0.0; *n];
                    let f = match call {
                        Call::GetDerivatives(_) => api.get_derivatives,
                        Call::GetIndicators(_) => api.get_event_indicators,
                        Call::GetStates(_) => api.get_continuous_states,
                        _ => api.get_nominals,
                    };
                    let s = f(c, out.as_mut_ptr(), *n);
                    return (
                        Some(s),
                        if s == fmi2Status::fmi2OK {
                            out
                        } else {
                            Vec::new()
                        },
                    );
                }
            };
            (Some(status), Vec::new())
        }
    }

    fn handle(&self, slot: usize) -> fmi2FMUstate {
        if slot == BOGUS {
            BOGUS_HANDLE as fmi2FMUstate
        } else {
            self.slots[slot].map_or(std::ptr::null_mut(), |s| s.handle)
        }
    }

    /// When the harness lost track of the FMU's time (a deserialized, edited state), asks
    /// it (fmi2GetRealStatus, fmi2LastSuccessfulTime), so that steps can still go on.
    fn learn_time(&mut self) {
        let Some(oracle) = self.oracle else { return };
        if !oracle.time.is_nan() || !oracle.cs || !matches!(oracle.state, STEP | TERM) {
            return;
        }
        let mut t = f64::NAN;
        self.outcome.calls += 1;
        // SAFETY: a live instance; the out pointer is ours.
        let s = unsafe { (self.fmu.api.get_real_status)(self.c, 2, &raw mut t) };
        if s == fmi2Status::fmi2OK
            && let Some(o) = self.oracle.as_mut()
        {
            o.time = t;
        }
    }

    /// After a step from `t` by `h`: the FMU's time (fmi2LastSuccessfulTime) must be
    /// `t + h` up to rounding.
    fn after_step(&mut self, t: f64, h: f64) {
        let mut now = f64::NAN;
        self.outcome.calls += 1;
        // SAFETY: a live instance; the out pointer is ours.
        let s = unsafe { (self.fmu.api.get_real_status)(self.c, 2, &raw mut now) };
        let expected = t + h;
        if s != fmi2Status::fmi2OK || !((now - expected).abs() <= 1e-12 * expected.abs().max(1.0)) {
            self.problem(
                Kind::Wrong,
                "do_step",
                format!("after a step from {t} by {h}, fmi2LastSuccessfulTime is {now} ({s:?})"),
            );
        }
        if let Some(o) = self.oracle.as_mut() {
            o.time = if now.is_finite() { now } else { expected };
        }
    }
}

// ----- generating sequences -----

fn random_refs(rng: &mut Rng, d: &ModelDescription, base: BaseType) -> Refs {
    if rng.chance(1, 25) {
        return Refs::Null(rng.below(3));
    }
    let of_base: Vec<u32> = d
        .variables
        .iter()
        .filter(|v| v.kind.base() == base)
        .map(|v| v.value_reference)
        .collect();
    let n = if rng.chance(1, 10) {
        0
    } else {
        1 + rng.below(4)
    };
    Refs::List(
        (0..n)
            .map(|_| {
                if of_base.is_empty() || rng.chance(1, 10) {
                    // Another type's, or one that does not exist.
                    if rng.chance(1, 2) {
                        rng.pick(&d.variables).value_reference
                    } else {
                        *rng.pick(&[200, 9999, u32::MAX, 99])
                    }
                } else {
                    *rng.pick(&of_base)
                }
            })
            .collect(),
    )
}

fn random_real(rng: &mut Rng, d: &ModelDescription, vr: u32) -> f64 {
    use fmi2_export::description::VariableType;
    let start = d.variable(BaseType::Real, vr).and_then(|v| match v.kind {
        VariableType::Real { start, .. } => start,
        _ => None,
    });
    match (rng.below(4), start) {
        (0, _) => *rng.pick(EXTREME_VALUES),
        (1 | 2, Some(s)) => s * (0.5 + rng.unit()),
        _ => rng.unit() * 10.0 - 5.0,
    }
}

#[allow(clippy::too_many_lines)] // one arm per C function, in the order of the standard
fn random_call(rng: &mut Rng, d: &ModelDescription) -> Call {
    let nx = d.states().len();
    let count = |rng: &mut Rng| {
        if rng.chance(9, 10) {
            nx
        } else {
            rng.below(nx + 3)
        }
    };
    let point = |rng: &mut Rng| match rng.below(6) {
        0 => Point::At(*rng.pick(EXTREME_VALUES)),
        1 => Point::Now(*rng.pick(&[1e-15, -1e-15, 1e-9, 1e-6, -0.5, 1.0])),
        2 => Point::Now(rng.unit() * 0.1),
        _ => Point::Now(0.0),
    };
    let step = |rng: &mut Rng| {
        if rng.chance(1, 5) {
            *rng.pick(EXTREME_VALUES)
        } else {
            *rng.pick(&[1e-3, 0.01, 0.1, 0.0123, 1e-4, 0.5])
        }
    };
    match rng.below(34) {
        0 => Call::Instantiate {
            kind: if rng.chance(1, 10) {
                7
            } else {
                i32::from(rng.chance(1, 2))
            },
            guid_ok: !rng.chance(1, 10),
            name_ok: !rng.chance(1, 10),
            logging: rng.chance(1, 4),
        },
        1 => Call::Free,
        2 => Call::Logging {
            on: rng.chance(1, 2),
            categories: (0..rng.below(3))
                .map(|_| {
                    (*rng.pick(&[
                        "logEvents",
                        "logStatusError",
                        "logAll",
                        "nonsense",
                        "LOGALL",
                    ]))
                    .to_string()
                })
                .collect(),
        },
        3 => Call::Setup {
            start: if rng.chance(1, 5) {
                *rng.pick(EXTREME_VALUES)
            } else {
                0.0
            },
            stop: rng
                .chance(1, 2)
                .then(|| *rng.pick(&[10.0, 1.0, -1.0, f64::NAN, 1e308])),
        },
        4 => Call::EnterInit,
        5 => Call::ExitInit,
        6 => Call::Terminate,
        7 => Call::Reset,
        8..=10 => {
            let base = *rng.pick(&[
                BaseType::Real,
                BaseType::Real,
                BaseType::Integer,
                BaseType::Boolean,
                BaseType::String,
            ]);
            Call::Get(base, random_refs(rng, d, base))
        }
        11..=13 => {
            let refs = random_refs(rng, d, BaseType::Real);
            let values = match &refs {
                Refs::List(v) => v.iter().map(|vr| random_real(rng, d, *vr)).collect(),
                Refs::Null(_) => Vec::new(),
            };
            Call::SetReal(refs, values)
        }
        14 => {
            let refs = random_refs(rng, d, BaseType::Integer);
            let n = refs.len();
            Call::SetInteger(
                refs,
                (0..n)
                    .map(|_| *rng.pick(&[0, 1, 2, 3, -1, 50, 1000, 100_000, i32::MAX, i32::MIN]))
                    .collect(),
            )
        }
        15 => {
            let refs = random_refs(rng, d, BaseType::Boolean);
            let n = refs.len();
            Call::SetBoolean(refs, (0..n).map(|_| *rng.pick(&[0, 1, 2, -1])).collect())
        }
        16 => Call::SetString(random_refs(rng, d, BaseType::String)),
        17 => Call::GetState(if rng.chance(1, 10) {
            BOGUS
        } else {
            rng.below(SLOTS)
        }),
        18 => Call::SetState(if rng.chance(1, 10) {
            BOGUS
        } else {
            rng.below(SLOTS)
        }),
        19 => Call::FreeState(rng.below(SLOTS)),
        20 => Call::Serialize(rng.below(SLOTS)),
        21 => Call::Deserialize {
            from: rng.below(SLOTS),
            to: rng.below(SLOTS),
            edits: (0..rng.below(3))
                .map(|_| (rng.below(4096), rng.next_u64() as u8))
                .collect(),
        },
        22 => Call::Directional(
            random_refs(rng, d, BaseType::Real),
            random_refs(rng, d, BaseType::Real),
        ),
        23 => {
            let refs = random_refs(rng, d, BaseType::Real);
            let n = refs.len();
            Call::InputDerivatives(
                refs,
                (0..n).map(|_| *rng.pick(&[1, 1, 2, 0, -1])).collect(),
                (0..n).map(|_| *rng.pick(EXTREME_VALUES)).collect(),
            )
        }
        24 => {
            let refs = random_refs(rng, d, BaseType::Real);
            let n = refs.len();
            Call::OutputDerivatives(refs, (0..n).map(|_| *rng.pick(&[1, 1, 2, 0])).collect())
        }
        25..=27 => Call::DoStep(point(rng), step(rng)),
        28 => Call::Status(rng.pick(&STATUS_FNS).0, *rng.pick(&[0, 1, 2, 3, 4, -1])),
        29 => rng
            .pick(&[
                Call::EnterEvent,
                Call::NewDiscrete,
                Call::EnterContinuous,
                Call::Completed,
                Call::CancelStep,
            ])
            .clone(),
        30 => Call::SetTime(point(rng)),
        31 => {
            let n = count(rng);
            Call::SetStates(
                n,
                (0..n)
                    .map(|_| {
                        if rng.chance(1, 8) {
                            *rng.pick(EXTREME_VALUES)
                        } else {
                            rng.unit() * 0.01
                        }
                    })
                    .collect(),
            )
        }
        32 => {
            let n = count(rng);
            let ni = rng.below(2);
            rng.pick(&[
                Call::GetDerivatives(n),
                Call::GetStates(n),
                Call::GetNominals(n),
                Call::GetIndicators(ni),
            ])
            .clone()
        }
        _ => Call::StateSize(rng.below(SLOTS)),
    }
}

/// Random FMI call sequences: committed scripts (`corpus/calls/`), mutated by inserting,
/// deleting, duplicating and replacing calls and by splicing two scripts.
pub struct CallsTarget {
    fmu: Fmu,
    seeds: Vec<Vec<Call>>,
    name: &'static str,
    /// A call slower than this is a hang.
    pub call_limit: Duration,
}

/// The longest sequence generated.
const MAX_CALLS: usize = 160;

impl CallsTarget {
    /// The target for `fmu`, named `name` (`calls-halfcar`).
    pub fn new(fmu: Fmu, name: &'static str) -> Self {
        let seeds = parse_corpus(&fmu);
        Self {
            fmu,
            seeds,
            name,
            call_limit: Duration::from_secs(5),
        }
    }
}

/// The committed call scripts that apply to `fmu` (names it does not have are skipped with
/// their file: a script of the other FMU is not a seed of this one).
fn parse_corpus(fmu: &Fmu) -> Vec<Vec<Call>> {
    let script = Script::new(&fmu.description);
    let seeds: Vec<Vec<Call>> = corpus("calls")
        .iter()
        .map(|bytes| String::from_utf8_lossy(bytes).into_owned())
        // `# for: halfcar` at the top: a script of one FMU only.
        .filter(|text| {
            text.lines()
                .find_map(|l| l.strip_prefix("# for: "))
                .is_none_or(|name| name.trim() == fmu.name)
        })
        .map(|text| {
            script
                .read(&text)
                .unwrap_or_else(|e| panic!("a call script for {} does not read: {e}", fmu.name))
        })
        .collect();
    assert!(
        !seeds.is_empty(),
        "no call script in corpus/calls reads for {}",
        fmu.name
    );
    seeds
}

impl Target for CallsTarget {
    fn name(&self) -> &'static str {
        self.name
    }

    fn generate(&self, rng: &mut Rng) -> Vec<u8> {
        let d = &self.fmu.description;
        let mut calls = rng.pick(&self.seeds).clone();
        for _ in 0..=rng.below(8) {
            let n = calls.len();
            match rng.below(6) {
                0 | 1 => {
                    let at = rng.below(n + 1);
                    calls.insert(at, random_call(rng, d));
                }
                2 if n > 0 => {
                    calls.remove(rng.below(n));
                }
                3 if n > 0 => {
                    let at = rng.below(n);
                    calls[at] = random_call(rng, d);
                }
                4 if n > 0 => {
                    let start = rng.below(n);
                    let end = (start + 1 + rng.below(8)).min(n);
                    let copy: Vec<Call> = calls[start..end].to_vec();
                    let at = rng.below(n + 1);
                    calls.splice(at..at, copy);
                }
                _ => {
                    let other = rng.pick(&self.seeds);
                    let cut = rng.below(n + 1);
                    let from = rng.below(other.len() + 1);
                    calls.truncate(cut);
                    calls.extend_from_slice(&other[from..]);
                }
            }
        }
        calls.truncate(MAX_CALLS);
        Script::new(d).write(&calls).into_bytes()
    }

    fn check(&self, input: &[u8]) -> Outcome {
        let calls = match Script::new(&self.fmu.description).read(&String::from_utf8_lossy(input)) {
            Ok(calls) => calls,
            Err(e) => {
                return Outcome {
                    calls: 0,
                    problems: vec![Problem::wrong(format!(
                        "the generated script does not read back: {e}"
                    ))],
                };
            }
        };
        let mut exec = Exec::new(&self.fmu, self.call_limit);
        exec.run(&calls);
        // Every sequence ends with the instance freed.
        exec.run(&[Call::Free]);
        std::mem::take(&mut exec.outcome)
    }
}

/// FMU state deserialisation: serialized states the corpus scripts produce, mutated
/// (bytes, lengths, extreme doubles), read back with fmi2DeSerializeFMUstate, restored,
/// read and stepped; and an accepted state must serialize to bytes that read back to the
/// same bytes.
pub struct StateTarget {
    fmu: Fmu,
    seeds: Vec<Vec<u8>>,
    name: &'static str,
}

impl StateTarget {
    /// The target for `fmu`: its seeds are every state the corpus scripts serialize, and
    /// the committed files of `corpus/state/`.
    pub fn new(fmu: Fmu, name: &'static str) -> Self {
        let mut seeds = corpus("state");
        for calls in parse_corpus(&fmu) {
            let mut exec = Exec::new(&fmu, Duration::from_secs(60));
            let mut taken: Vec<Vec<u8>> = Vec::new();
            for call in &calls {
                exec.run(std::slice::from_ref(call));
                if let Call::Serialize(slot) = call
                    && let Some(bytes) = exec.serialized(*slot)
                    && !taken.iter().any(|b| b == bytes)
                {
                    taken.push(bytes.to_vec());
                }
            }
            seeds.extend(taken);
        }
        Self { fmu, seeds, name }
    }

    /// How many seeds there are (for a test that the scripts serialize something).
    pub fn seed_count(&self) -> usize {
        self.seeds.len()
    }
}

impl Target for StateTarget {
    fn name(&self) -> &'static str {
        self.name
    }

    fn generate(&self, rng: &mut Rng) -> Vec<u8> {
        let mut bytes = rng.pick(&self.seeds).clone();
        // The first byte chooses the interface the state is restored into.
        let interface = rng.below(2) as u8;
        for _ in 0..=rng.below(3) {
            match rng.below(5) {
                0 | 1 => mutate_binary(rng, &mut bytes),
                2 if !bytes.is_empty() => {
                    let i = rng.below(bytes.len());
                    bytes[i] ^= 1 << rng.below(8);
                }
                3 if !bytes.is_empty() => bytes.truncate(rng.below(bytes.len())),
                _ => {}
            }
        }
        let mut input = vec![interface];
        input.extend_from_slice(&bytes);
        input
    }

    fn check(&self, input: &[u8]) -> Outcome {
        let Some((&interface, bytes)) = input.split_first() else {
            return Outcome::default();
        };
        let mut exec = Exec::new(&self.fmu, Duration::from_secs(5));
        exec.preload(0, bytes.to_vec());
        let d = &self.fmu.description;
        let reals: Vec<u32> = d
            .variables
            .iter()
            .filter(|v| v.kind.base() == BaseType::Real)
            .map(|v| v.value_reference)
            .collect();
        let mut calls = vec![
            Call::Instantiate {
                kind: i32::from(interface & 1),
                guid_ok: true,
                name_ok: true,
                logging: false,
            },
            Call::Deserialize {
                from: 0,
                to: 1,
                edits: Vec::new(),
            },
            Call::SetState(1),
        ];
        calls.extend(
            reals
                .iter()
                .map(|vr| Call::Get(BaseType::Real, Refs::List(vec![*vr]))),
        );
        calls.extend([
            Call::DoStep(Point::Now(0.0), 1e-3),
            Call::GetDerivatives(d.states().len()),
            Call::Serialize(1),
        ]);
        exec.run(&calls);
        // An accepted state is a fixed point of serialize ∘ deserialize.
        if let Some(first) = exec.serialized(1).map(<[u8]>::to_vec)
            && exec.slots[1].is_some()
            && !exec.fatal
        {
            exec.preload(2, first.clone());
            exec.run(&[
                Call::Deserialize {
                    from: 2,
                    to: 3,
                    edits: Vec::new(),
                },
                Call::Serialize(3),
            ]);
            if exec.serialized(3) != Some(first.as_slice()) {
                exec.outcome.problems.push(Problem::wrong(
                    "the bytes of an accepted state do not read back to the same bytes",
                ));
            }
        }
        exec.run(&[Call::Free]);
        std::mem::take(&mut exec.outcome)
    }
}
