//! # fmi2-export
//!
//! A generic FMI 2.0 export layer: a model implements [`Model`] (its variable table,
//! get/set by value reference, derivatives, a co-simulation step, state serialisation) and
//! [`export_fmi2!`] turns it into the 44 C functions of FMI 2.0 for model exchange and
//! co-simulation.
//!
//! The layer owns everything the standard says about *how* a model is called: the C types,
//! the allowed-call state machine of both interfaces, who may set which variable when, the
//! GUID check, logging categories and fmi2SetDebugLogging, saved states with a versioned,
//! length-checked serialisation, panics turned into fmi2Fatal, and `modelDescription.xml`
//! with the legality checks of FMI 2.0.4. It knows no physics, and holds no global state:
//! everything lives in the instance the importer owns.
//!
//! ## What the layer supports
//! - Real, Integer, Enumeration (fmi2Get/SetInteger) and Boolean variables (fmi2Boolean: any
//!   non-zero value is true, fmi2True is returned), each get and set checked for value
//!   reference, type, call sequence and who may set what now; NULL arrays with nvr > 0 are
//!   refused with a message, nvr = 0 with NULL is a valid empty call.
//! - Multi-value sets that apply all or nothing (see [`model`]).
//! - Model exchange and co-simulation, with any number of continuous states including none
//!   (nx = 0, NULL arrays allowed); saved states in memory and serialised (versioned, with
//!   the GUID and a length check); directional derivatives of Real variables;
//!   fmi2SetRealInputDerivatives on Real inputs and fmi2GetRealOutputDerivatives on Real
//!   outputs, as far as the model implements them.
//! - fmi2DoStep from the FMU's own time, up to rounding (16 ulps, at least 1e-12 s).
//! - Variants ([`variant`]): one library served under several model descriptions that
//!   differ in start values only, chosen by the GUID at fmi2Instantiate and kept through
//!   fmi2Reset and saved states.
//!
//! ## What it does not (each such call returns fmi2Error with a log message)
//! - No event indicators and no state or time events: `numberOfEventIndicators="0"`,
//!   fmi2GetEventIndicators with ni > 0 is refused, fmi2NewDiscreteStates and
//!   fmi2CompletedIntegratorStep never ask for an event, a new iteration or the end.
//! - No String variables: fmi2GetString and fmi2SetString refuse every value reference.
//! - No input derivatives for Integer, Boolean or String inputs (only Real ones exist).
//! - No asynchronous steps: fmi2DoStep never returns fmi2Pending (it returns fmi2Discard
//!   only when the model discards the step), so fmi2CancelStep, fmi2GetStatus,
//!   fmi2GetIntegerStatus and fmi2GetStringStatus are refused; fmi2GetRealStatus answers
//!   fmi2LastSuccessfulTime and fmi2GetBooleanStatus fmi2Terminated only.
//! - Outputs and calculated parameters are Real: `ModelStructure` indexes Real variables
//!   only (its unknowns and their dependencies), and [`ModelDescription::validate`] refuses
//!   any other. The tolerance of fmi2SetupExperiment is ignored.

pub mod abi;
pub mod description;
pub mod documentation;
pub mod instance;
pub mod logging;
pub mod model;
pub mod state_bytes;
pub mod types;
pub mod variant;

pub use description::ModelDescription;
pub use model::{Interface, Model, ModelError, ModelStatus};

/// Exports the 44 FMI 2.0 functions (common, co-simulation and model exchange) for model
/// type `$model`, as `#[no_mangle] extern "C"` symbols, in a module `fmi2_exports` that
/// also holds `exported_functions()`, the [`abi::Functions`] of those symbols. Use it once,
/// in a cdylib. The signatures are the ones of [`abi`], written there once.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]
            use super::*;
            use $crate::libc::{c_int, size_t};
            use $crate::types::*;

            $crate::__fmi2_exported_functions!($model);
        }
    };
}

#[doc(hidden)]
pub use libc;
