//! The controller behind the FMI functions: the parameters as set (checked with the core's
//! vocabulary), the four velocities as last set, and the core's [`Control`] built from the
//! parameters when initialization ends.
//!
//! The forces are computed on every read from the current inputs with
//! [`Control::force`]: no states, so fmi2DoStep only advances the time. The parameters are
//! fixed: a setter stores the value alone (checked against its own rule, so a master may set
//! them in any order), fmi2ExitInitializationMode checks the set as a whole (c_min ≤ c_max)
//! and builds the `Control`. Before that, a read of a force uses the values stored so far
//! when they are consistent, else the last `Control` built (the defaults after
//! instantiation): never a clamp with c_min > c_max.

use fmi2_export::state_bytes::{Reader, Writer};
use fmi2_export::{Interface, Model, ModelDescription, ModelError};
use halfcar_core::control::{AxleVelocities, Control};
use halfcar_core::params::{Parameters, Value};

use crate::variables::{
    FIRST_INPUT, FIRST_OUTPUT, INPUT_NAMES, INPUTS, OUTPUT_NAMES, OUTPUTS, axle_inputs,
    law_listing, law_of, law_value, parameter, parameters,
};

/// Layout version of the serialized model state.
const FORMAT: u32 = 1;
const TAG: &[u8; 8] = b"SUSPCTL\0";

/// The suspension controller as an FMU model.
#[derive(Debug, Clone, PartialEq)]
pub struct SuspensionController {
    /// The parameters as set; only the `control.*` entries are reachable.
    params: Parameters,
    /// The controller built at fmi2ExitInitializationMode (the defaults before).
    control: Control,
    /// Whether initialization has ended (`control` is the parameters').
    built: bool,
    /// The inputs as last set, m/s, in value-reference order.
    inputs: [f64; INPUTS],
    time: f64,
}

/// Checks the control parameters as a set with the core's rules (the same message as the
/// command line and the TOML files give).
fn consistent(control: Control) -> Result<(), ModelError> {
    Parameters {
        control,
        ..Parameters::default()
    }
    .validate()
    .map_err(|e| ModelError::error(e.to_string()))
}

impl SuspensionController {
    /// A new instance whose parameters start at `params` (the model description's start
    /// values of SuspensionController or of a variant).
    fn starting_from(params: Parameters) -> Self {
        Self {
            control: params.control,
            params,
            built: false,
            inputs: [0.0; INPUTS],
            time: 0.0,
        }
    }

    /// The controller in use: the one built at the end of initialization, or before it the
    /// parameters set so far when they are consistent.
    pub fn control(&self) -> Control {
        if self.built || consistent(self.params.control).is_err() {
            self.control
        } else {
            self.params.control
        }
    }

    /// The velocities of axle `axle` (0 front, 1 rear).
    pub fn velocities(&self, axle: usize) -> AxleVelocities {
        let (body, wheel) = axle_inputs(axle);
        AxleVelocities {
            body: self.inputs[(body - FIRST_INPUT) as usize],
            wheel: self.inputs[(wheel - FIRST_INPUT) as usize],
        }
    }

    /// The actuator force of axle `axle`, N: the core's [`Control::force`].
    pub fn force(&self, axle: usize) -> f64 {
        self.control().force(self.velocities(axle))
    }

    fn output(vr: u32) -> Option<usize> {
        let i = vr.checked_sub(FIRST_OUTPUT)? as usize;
        (i < OUTPUTS).then_some(i)
    }

    fn input(vr: u32) -> Option<usize> {
        let j = vr.checked_sub(FIRST_INPUT)? as usize;
        (j < INPUTS).then_some(j)
    }

    fn set_parameter(&mut self, vr: u32, value: &Value) -> Result<(), ModelError> {
        let spec = parameter(vr).expect("the layer checked the value reference");
        self.params
            .set(spec.key, value)
            .map_err(|e| ModelError::error(e.to_string()))
    }
}

/// ∂F/∂(v_b, v_w) of `control` at `v`: the gains of the law when the loop is linear; for a
/// semi-active damper the slope of the linear piece that the core's force lies on (the
/// demand itself where the damping is within its limits, −c·v_r at c_min or c_max). At a
/// kink (a limit reached exactly, or the damper at rest, v_r = 0) it is the slope of one of
/// the pieces that meet there: the demand's where it is one of them, else c_min's.
pub fn force_gradient(control: &Control, v: AxleVelocities) -> (f64, f64) {
    let (sky, ground) = control.gains();
    if control.is_linear() {
        return (-sky, ground);
    }
    let force = control.force(v);
    let relative = v.body - v.wheel;
    let pieces = [
        (control.demand(v), (-sky, ground)),
        (
            -control.min_damping * relative,
            (-control.min_damping, control.min_damping),
        ),
        (
            -control.max_damping * relative,
            (-control.max_damping, control.max_damping),
        ),
    ];
    let mut best = pieces[0];
    for piece in &pieces[1..] {
        if (piece.0 - force).abs() < (best.0 - force).abs() {
            best = *piece;
        }
    }
    best.1
}

impl Model for SuspensionController {
    fn description() -> ModelDescription {
        crate::variables::model_description()
    }

    const PACKAGE: fmi2_export::variant::Package = crate::PACKAGE;

    fn new(_interface: Interface) -> Self {
        Self::starting_from(Parameters::default())
    }

    fn new_variant(_interface: Interface, index: usize) -> Self {
        Self::starting_from(crate::variants::defaults(&crate::variants::VARIANTS[index]))
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>) {
        self.time = start_time;
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        consistent(self.params.control)?;
        self.control = self.params.control;
        self.built = true;
        Ok(())
    }

    fn real(&self, vr: u32) -> Result<f64, ModelError> {
        if let Some(axle) = Self::output(vr) {
            return Ok(self.force(axle));
        }
        if let Some(j) = Self::input(vr) {
            return Ok(self.inputs[j]);
        }
        let spec = parameter(vr).expect("the layer checked the value reference");
        match spec.get(&self.params) {
            Value::Real(v) => Ok(v),
            other => unreachable!("{} is Real, not {other}", spec.key),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        if let Some(j) = Self::input(vr) {
            if !value.is_finite() {
                return Err(format!(
                    "invalid value {value} for `{}`: must be a finite velocity in m/s",
                    INPUT_NAMES[j]
                )
                .into());
            }
            self.inputs[j] = value;
            return Ok(());
        }
        self.set_parameter(vr, &Value::Real(value))
    }

    fn integer(&self, vr: u32) -> i32 {
        // The only Integer-typed variable is the Enumeration control.law.
        let _ = vr;
        law_value(self.params.control.law)
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        let spec = parameter(vr).expect("the layer checked the value reference");
        let law = law_of(value).ok_or_else(|| {
            format!(
                "invalid value {value} for `{}`: must be one of {}",
                spec.key,
                law_listing()
            )
        })?;
        self.set_parameter(vr, &Value::Text(law.key().into()))
    }

    fn boolean(&self, vr: u32) -> Result<bool, ModelError> {
        let spec = parameter(vr).expect("the layer checked the value reference");
        match spec.get(&self.params) {
            Value::Boolean(b) => Ok(b),
            other => Err(format!("{} is not a Boolean: {other}", spec.key).into()),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        self.set_parameter(vr, &Value::Boolean(value))
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    fn continuous_states(&self, _out: &mut [f64]) {}

    fn set_continuous_states(&mut self, _states: &[f64]) {}

    fn derivatives(&self, _out: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64) -> Result<(), ModelError> {
        self.time = current_time + step;
        Ok(())
    }

    fn set_input_derivative(&mut self, vr: u32, order: i32, _value: f64) -> Result<(), ModelError> {
        let name = Self::input(vr).map_or("?", |j| INPUT_NAMES[j]);
        Err(format!(
            "derivative of order {order} for `{name}`: canInterpolateInputs is false; the \
             forces follow the inputs as set, so input derivatives have no use"
        )
        .into())
    }

    fn output_derivative(&self, vr: u32, order: i32) -> Result<f64, ModelError> {
        let name = Self::output(vr).map_or("?", |i| OUTPUT_NAMES[i]);
        Err(
            format!("derivative of order {order} of `{name}`: maxOutputDerivativeOrder is 0")
                .into(),
        )
    }

    fn partial_derivative(&self, unknown: u32, known: u32) -> Result<f64, ModelError> {
        let Some(axle) = Self::output(unknown) else {
            return Err(format!(
                "no partial derivative of value reference {unknown}: the unknowns are the \
                 outputs {} and {} (value references {FIRST_OUTPUT}, {})",
                OUTPUT_NAMES[0],
                OUTPUT_NAMES[1],
                FIRST_OUTPUT + 1
            )
            .into());
        };
        if Self::input(known).is_none() && parameter(known).is_none() {
            return Err(format!(
                "no partial derivative with respect to value reference {known}: the knowns \
                 are the inputs (value references {FIRST_INPUT}-{})",
                FIRST_INPUT + INPUTS as u32 - 1
            )
            .into());
        }
        let (body, wheel) = axle_inputs(axle);
        let (d_body, d_wheel) = force_gradient(&self.control(), self.velocities(axle));
        Ok(if known == body {
            d_body
        } else if known == wheel {
            d_wheel
        } else if Self::input(known).is_some() {
            0.0 // the other axle's velocities
        } else {
            return Err(format!(
                "no partial derivative of `{}` with respect to the parameter `{}`: the knowns \
                 are the inputs",
                OUTPUT_NAMES[axle],
                parameter(known).map_or("?", |p| p.key)
            )
            .into());
        })
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let mut w = Writer::new(out);
        w.bytes(TAG);
        w.u32(FORMAT);
        let c = &self.params.control;
        w.i32(law_value(c.law));
        w.flag(c.semi_active);
        for v in [
            c.skyhook_damping,
            c.groundhook_damping,
            c.min_damping,
            c.max_damping,
        ] {
            w.f64(v);
        }
        w.flag(self.built);
        w.f64(self.time);
        for v in self.inputs {
            w.f64(v);
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut r = Reader::new(bytes);
        if r.take(8)? != TAG {
            return Err("the SuspensionController model tag is missing".into());
        }
        let format = r.u32()?;
        if format != FORMAT {
            return Err(format!("model format {format}, this FMU reads {FORMAT}").into());
        }
        let law_value = r.i32()?;
        let law = law_of(law_value).ok_or_else(|| format!("unknown control law {law_value}"))?;
        let semi_active = r.flag("control.semiActive")?;
        let mut params = Parameters::default();
        params
            .set("control.law", &Value::Text(law.key().into()))
            .and_then(|()| params.set("control.semiActive", &Value::Boolean(semi_active)))
            .map_err(|e| e.to_string())?;
        for spec in parameters().into_iter().skip(2) {
            let v = r.f64()?;
            params
                .set(spec.key, &Value::Real(v))
                .map_err(|e| e.to_string())?;
        }
        let built = r.flag("the initialization flag")?;
        let time = r.f64()?;
        let mut inputs = [0.0; INPUTS];
        for (j, v) in inputs.iter_mut().enumerate() {
            *v = r.f64()?;
            if !v.is_finite() {
                return Err(format!("`{}` = {v} is not finite", INPUT_NAMES[j]).into());
            }
        }
        if !r.is_done() {
            return Err("bytes follow the end of the model state".into());
        }
        if !time.is_finite() {
            return Err(format!("time {time} is not finite").into());
        }
        let control = if built {
            consistent(params.control)?;
            params.control
        } else {
            Parameters::default().control
        };
        Ok(Self {
            params,
            control,
            built,
            inputs,
            time,
        })
    }
}
