//! What a model provides to the FMI layer. The layer checks call sequences, value
//! references, types and who may set what; the model only computes.
//!
//! # What the layer guarantees a model
//! - Every value reference passed to a getter or setter names a variable of that base type
//!   in [`Model::description`], and a setter is called only when the standard allows that
//!   variable to be set in the instance's current state (causality, variability, initial).
//!   Real, Integer, Enumeration (through the Integer functions) and Boolean variables exist;
//!   String variables do not.
//! - The slices of the state functions have exactly as many elements as the description has
//!   continuous states, which may be none: a model without states gets empty slices (the
//!   importer may pass NULL with nx = 0) and its state methods may do nothing.
//! - [`Model::do_step`] gets a finite step > 0 and a `current_time` within rounding of
//!   [`Model::time`].
//! - Every call that changes the model (a set, fmi2DoStep, fmi2SetRealInputDerivatives,
//!   fmi2ExitInitializationMode) runs on a clone of it, which replaces the model only when
//!   the call succeeds: a failed call changes nothing, and a call with several values is
//!   all or nothing, whatever the model changed before it failed. A model keeps what is
//!   large and fixed behind an `Arc`, so that the clone is cheap.
//!
//! # What a model promises the layer
//! - A block lent by [`Model::with_real_block`] holds finite values only.
//! - A panic is a bug: the layer catches it, returns fmi2Fatal and logs it, and the
//!   instance accepts only fmi2FreeInstance afterwards.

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

    /// The GUID of variant `index` of the variants the library also serves, `None` past
    /// the last: model descriptions with the same variables as [`Model::description`]
    /// that differ in start values only (and in the model identifier they are packaged
    /// under), so that one binary ships as several preconfigured FMUs. fmi2Instantiate
    /// picks the variant by its GUID. None by default.
    fn variant_guid(index: usize) -> Option<&'static str> {
        let _ = index;
        None
    }

    /// A new instance with every start value, at time 0.
    fn new(interface: Interface) -> Self;

    /// A new instance of variant `index` of [`Model::variant_guid`] with its start
    /// values, at time 0. The layer calls it only with an index of that list, so a model
    /// without variants keeps this default, which is never called.
    fn new_variant(interface: Interface, index: usize) -> Self {
        let _ = index;
        Self::new(interface)
    }

    /// fmi2SetupExperiment: the start time and, if given, the stop time, s.
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>);

    /// fmi2ExitInitializationMode: the parameters are final; prepare the simulation.
    fn exit_initialization(&mut self) -> Result<(), String>;

    /// The value of a Real variable, or why it cannot be computed now (the layer also
    /// refuses a non-finite value: no fmi2OK ever carries inf or NaN).
    fn real(&self, vr: u32) -> Result<f64, String>;

    /// The values of several Real variables, one per value reference (each checked by the
    /// layer), for one fmi2GetReal. The default reads them one at a time with
    /// [`Model::real`]; a model whose values come from one computation (the outputs of the
    /// current state) may do it once for all of them.
    fn reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        for (vr, value) in vrs.iter().zip(out.iter_mut()) {
            *value = self.real(*vr)?;
        }
        Ok(())
    }

    /// Where the Real variable `vr` sits in the block of values [`Model::with_real_block`]
    /// lends, when it is one of the values the model computes together (HalfCar: the
    /// outputs of the current state); `None` by default. It must depend on the value
    /// reference only, never on the state: the layer resolves the value references of an
    /// fmi2GetReal with it once, when it checks them, and reuses that for as long as the
    /// master passes the same array, so a read of block values is one model call and a copy
    /// per run of neighbours, with no per-element dispatch and no second comparison of the
    /// array in the model.
    fn real_block_index(vr: u32) -> Option<usize> {
        let _ = vr;
        None
    }

    /// Lends the block of [`Model::real_block_index`] as it is now to `read`: element
    /// `real_block_index(vr)` must equal what [`Model::real`] returns for `vr`, and every
    /// element must be finite (the layer copies a read from it without checking each value
    /// again: a model knows once per state what the layer would find at every read). `None`
    /// when the block is not at hand (before the model can compute it, say) or holds a
    /// value that is not finite; the layer then reads through [`Model::reals`], checks
    /// those values and refuses a read with inf or NaN, naming the variable. The default
    /// never has one.
    fn with_real_block<R>(&self, read: impl FnOnce(&[f64]) -> R) -> Option<R> {
        let _ = read;
        None
    }

    /// Sets a Real variable; an invalid value is refused with the rule it breaks and
    /// leaves the last good value.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;

    /// The value of an Integer or Enumeration variable.
    fn integer(&self, vr: u32) -> i32;

    /// Sets an Integer or Enumeration variable, as [`Model::set_real`].
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;

    /// The value of a Boolean variable.
    ///
    /// The default is for models without Boolean variables: the layer calls it only for a
    /// value reference the description declares Boolean, so reaching it means the
    /// description declares a Boolean the model forgot to implement, and fmi2GetBoolean
    /// fails with that message (never a panic or a made-up value).
    fn boolean(&self, vr: u32) -> Result<bool, String> {
        Err(not_implemented("Boolean", "Model::boolean", vr))
    }

    /// Sets a Boolean variable, as [`Model::set_real`]. The default refuses, as
    /// [`Model::boolean`].
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        let _ = value;
        Err(not_implemented("Boolean", "Model::set_boolean", vr))
    }

    /// Current time, s.
    fn time(&self) -> f64;

    /// Model exchange: sets the time, s.
    fn set_time(&mut self, time: f64);

    /// Model exchange: the continuous states, in the order of `Derivatives`.
    fn continuous_states(&self, out: &mut [f64]);

    /// Model exchange: sets the continuous states.
    fn set_continuous_states(&mut self, states: &[f64]);

    /// Model exchange: the state derivatives (an error when they cannot be computed).
    fn derivatives(&self, out: &mut [f64]) -> Result<(), String>;

    /// Nominal magnitudes of the states.
    fn nominals(&self, out: &mut [f64]) {
        out.fill(1.0);
    }

    /// Co-simulation: advances from `time()` to `current_time + step` (the layer has
    /// checked that `current_time` is the model's time up to rounding and that `step` is
    /// finite and positive).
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

fn not_implemented(base: &str, method: &str, vr: u32) -> String {
    format!(
        "the model description declares a {base} variable with value reference {vr}, but \
         the model does not implement {method} (the FMU is built wrongly)"
    )
}
