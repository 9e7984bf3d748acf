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
//! - No asynchronous steps: fmi2DoStep never returns fmi2Pending or fmi2Discard, so
//!   fmi2CancelStep, fmi2GetStatus, fmi2GetIntegerStatus and fmi2GetStringStatus are
//!   refused; fmi2GetRealStatus answers fmi2LastSuccessfulTime and fmi2GetBooleanStatus
//!   fmi2Terminated only.
//! - Outputs and calculated parameters are Real: `ModelStructure` indexes Real variables
//!   only (its unknowns and their dependencies), and [`ModelDescription::validate`] refuses
//!   any other. The tolerance of fmi2SetupExperiment is ignored.

pub mod abi;
pub mod description;
pub mod documentation;
pub mod instance;
pub mod logging;
pub mod model;
pub mod types;
pub mod variant;

pub use description::ModelDescription;
pub use model::{Interface, Model};

/// Exports the 44 FMI 2.0 functions (common, co-simulation and model exchange) for model
/// type `$model`, as `#[no_mangle] extern "C"` symbols. Use it once, in a cdylib.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]
            use super::*;
            use $crate::abi;
            use $crate::description::BaseType;
            use $crate::instance::{Instance, Mode, allowed};
            use $crate::libc::{c_int, size_t};
            use $crate::types::*;

            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                abi::types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                abi::version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: size_t,
                categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { abi::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    abi::instantiate::<M>(
                        name, fmu_type, guid, resources, functions, visible, logging_on,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { abi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    abi::setup_experiment::<M>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start,
                        stop_defined,
                        stop,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe {
                    abi::simple::<M>(
                        c,
                        "fmi2EnterInitializationMode",
                        Instance::enter_initialization_mode,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe {
                    abi::simple::<M>(
                        c,
                        "fmi2ExitInitializationMode",
                        Instance::exit_initialization_mode,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { abi::simple::<M>(c, "fmi2Terminate", Instance::terminate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { abi::simple::<M>(c, "fmi2Reset", Instance::reset) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::get_real::<M>(c, vr, n, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { abi::get_integer::<M>(c, vr, n, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { abi::get_boolean::<M>(c, vr, n, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { abi::other::<M>(c, "fmi2GetString", BaseType::String, false, vr, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::set_real::<M>(c, vr, n, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { abi::set_integer::<M>(c, vr, n, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { abi::set_boolean::<M>(c, vr, n, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                _value: *const fmi2String,
            ) -> fmi2Status {
                unsafe { abi::other::<M>(c, "fmi2SetString", BaseType::String, true, vr, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { abi::get_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { abi::set_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { abi::free_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut size_t,
            ) -> fmi2Status {
                unsafe { abi::serialized_size::<M>(c, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: size_t,
            ) -> fmi2Status {
                unsafe { abi::serialize::<M>(c, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: size_t,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { abi::deserialize::<M>(c, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                unknowns: *const fmi2ValueReference,
                n_unknown: size_t,
                knowns: *const fmi2ValueReference,
                n_known: size_t,
                seed: *const fmi2Real,
                result: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    abi::directional_derivative::<M>(
                        c, unknowns, n_unknown, knowns, n_known, seed, result,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::set_input_derivatives::<M>(c, vr, n, order, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::output_derivatives::<M>(c, vr, n, order, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current: fmi2Real,
                step: fmi2Real,
                no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { abi::do_step::<M>(c, current, step, no_set_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { abi::cancel_step::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                _value: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { abi::no_status::<M>(c, "fmi2GetStatus", kind) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { abi::real_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                _value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { abi::no_status::<M>(c, "fmi2GetIntegerStatus", kind) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { abi::boolean_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { abi::no_status::<M>(c, "fmi2GetStringStatus", kind) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe {
                    abi::simple::<M>(c, "fmi2EnterEventMode", |i| {
                        i.enter_mode(
                            "fmi2EnterEventMode",
                            allowed::EVENT_OR_CONTINUOUS,
                            Mode::EventMode,
                        )
                    })
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { abi::new_discrete_states::<M>(c, info) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe {
                    abi::simple::<M>(c, "fmi2EnterContinuousTimeMode", |i| {
                        i.enter_mode(
                            "fmi2EnterContinuousTimeMode",
                            allowed::EVENT,
                            Mode::ContinuousTimeMode,
                        )
                    })
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                no_set_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    abi::completed_integrator_step::<M>(
                        c,
                        no_set_prior,
                        enter_event_mode,
                        terminate,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                unsafe { abi::set_time::<M>(c, time) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                n: size_t,
            ) -> fmi2Status {
                unsafe { abi::set_continuous_states::<M>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                n: size_t,
            ) -> fmi2Status {
                unsafe {
                    abi::state_vector::<M>(c, "fmi2GetDerivatives", allowed::DERIVATIVES, dx, n)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                indicators: *mut fmi2Real,
                n: size_t,
            ) -> fmi2Status {
                unsafe { abi::event_indicators::<M>(c, indicators, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                n: size_t,
            ) -> fmi2Status {
                unsafe {
                    abi::state_vector::<M>(c, "fmi2GetContinuousStates", allowed::GET_STATES, x, n)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                n: size_t,
            ) -> fmi2Status {
                unsafe {
                    abi::state_vector::<M>(
                        c,
                        "fmi2GetNominalsOfContinuousStates",
                        allowed::NOMINALS,
                        x,
                        n,
                    )
                }
            }
        }
    };
}

#[doc(hidden)]
pub use libc;
