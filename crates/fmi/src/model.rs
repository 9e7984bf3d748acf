//! What a model provides to the FMI layer. The layer checks call sequences, value
//! references, types and who may set what; the model only computes.

use crate::description::ModelDescription;

/// The interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Model exchange: the importer integrates the states.
    ModelExchange,
    /// Co-simulation: the model steps itself.
    CoSimulation,
}

/// A model behind the FMI 2.0 functions. Value references passed to its methods have
/// already been checked against [`Model::description`]: they name a variable of the right
/// base type that may be read or set in the instance's current state.
pub trait Model: Clone + Send + 'static {
    /// The interface of the model (the same table `modelDescription.xml` is written from).
    fn description() -> ModelDescription;

    /// The GUID of the `modelDescription.xml` shipped with this library.
    fn guid() -> &'static str;

    /// A new instance with every start value, at time 0.
    fn new(interface: Interface) -> Self;

    /// fmi2SetupExperiment: the start time and, if given, the stop time, s.
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>);

    /// fmi2ExitInitializationMode: the parameters are final; prepare the simulation.
    fn exit_initialization(&mut self) -> Result<(), String>;

    /// The value of a Real variable.
    fn real(&self, vr: u32) -> f64;

    /// Sets a Real variable; an invalid value is refused with the rule it breaks and
    /// leaves the last good value.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;

    /// The value of an Integer or Enumeration variable.
    fn integer(&self, vr: u32) -> i32;

    /// Sets an Integer or Enumeration variable, as [`Model::set_real`].
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;

    /// Current time, s.
    fn time(&self) -> f64;

    /// Model exchange: sets the time, s.
    fn set_time(&mut self, time: f64);

    /// Model exchange: the continuous states, in the order of `Derivatives`.
    fn continuous_states(&self, out: &mut [f64]);

    /// Model exchange: sets the continuous states.
    fn set_continuous_states(&mut self, states: &[f64]);

    /// Model exchange: the state derivatives.
    fn derivatives(&self, out: &mut [f64]);

    /// Nominal magnitudes of the states.
    fn nominals(&self, out: &mut [f64]) {
        out.fill(1.0);
    }

    /// Co-simulation: advances from `time()` to `current_time + step` (the layer has
    /// checked that `current_time` is the model's time up to rounding and that `step` is
    /// finite and positive). On error nothing changes.
    fn do_step(&mut self, current_time: f64, step: f64) -> Result<(), String>;

    /// Co-simulation: the `order`-th time derivative of a Real input over the next step.
    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String>;

    /// Co-simulation: the `order`-th time derivative of a Real output now.
    fn output_derivative(&self, vr: u32, order: i32) -> Result<f64, String>;

    /// ∂unknown/∂known at the current operating point (linear models: a matrix entry).
    fn partial_derivative(&self, unknown: u32, known: u32) -> Result<f64, String>;

    /// Writes every field that makes up the model's state, versioned, to `out`.
    fn serialize(&self, out: &mut Vec<u8>);

    /// Reads what [`Model::serialize`] wrote; refuses bytes that are not its own.
    fn deserialize(bytes: &[u8]) -> Result<Self, String>;
}
