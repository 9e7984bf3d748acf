//! The 44 functions of the FMI 2.0 C API for a model `M`, as generic `unsafe fn`s that
//! the `export_fmi2!` macro wraps in `#[no_mangle] extern "C"` symbols.
//!
//! Each function checks its component pointer (importers keep calling with the NULL a
//! failed fmi2Instantiate returned), turns pointers and counts into slices, runs the call
//! under `catch_unwind` (a panic becomes fmi2Fatal and a log message, never an abort of the
//! host) and logs every failure with the function's name.

use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};

use libc::{c_int, size_t};

use crate::description::BaseType;
use crate::instance::{Failure, Instance, Mode, allowed};
use crate::logging::{Category, Logger, log_without_instance};
use crate::model::{Interface, Model};
use crate::types::{
    FMI2_FALSE, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED, FMI2_TRUE, fmi2Boolean, fmi2Byte,
    fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2FMUstate, fmi2Integer, fmi2Real,
    fmi2Status, fmi2StatusKind, fmi2String, fmi2ValueReference,
};

/// The text of a C string, or `None` for NULL.
///
/// # Safety
/// `text` is NULL or a NUL-terminated string.
unsafe fn text(text: fmi2String) -> Option<String> {
    if text.is_null() {
        None
    } else {
        // SAFETY: the caller promises a NUL-terminated string.
        Some(
            unsafe { CStr::from_ptr(text) }
                .to_string_lossy()
                .into_owned(),
        )
    }
}

/// `n` items at `pointer` (which may be NULL only when `n` is 0).
///
/// # Safety
/// A non-NULL `pointer` points to `n` valid items.
#[inline]
unsafe fn slice<'a, T>(pointer: *const T, n: size_t, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        Ok(&[])
    } else if pointer.is_null() {
        Err(null_array(what, n))
    } else {
        // SAFETY: the caller promises `n` items.
        Ok(unsafe { std::slice::from_raw_parts(pointer, n) })
    }
}

/// As [`slice`], for an array the call writes.
///
/// # Safety
/// A non-NULL `pointer` points to `n` writable items.
#[inline]
unsafe fn slice_mut<'a, T>(pointer: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        Ok(&mut [])
    } else if pointer.is_null() {
        Err(null_array(what, n))
    } else {
        // SAFETY: the caller promises `n` writable items.
        Ok(unsafe { std::slice::from_raw_parts_mut(pointer, n) })
    }
}

/// Why an array argument of `n` items cannot be read.
#[cold]
#[inline(never)]
fn null_array(what: &str, n: size_t) -> Failure {
    Failure::error(format!("{what} is NULL but its length is {n}"))
}

fn out<T>(pointer: *mut T, what: &str) -> Result<*mut T, Failure> {
    if pointer.is_null() {
        Err(Failure::error(format!(
            "the output argument {what} is NULL"
        )))
    } else {
        Ok(pointer)
    }
}

fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `call` on the instance behind `c`: NULL or foreign pointers give fmi2Error,
/// failures are logged, a panic makes the instance fatal.
///
/// Inlined into each exported function so that a successful call is a few checks around
/// the call itself; every path that formats or logs a message is a cold function of its
/// own, kept out of the way of the common one.
///
/// # Safety
/// `c` is NULL or a pointer fmi2Instantiate of model `M` returned and that was not freed.
#[inline]
unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &str,
    call: impl FnOnce(&mut Instance<M>) -> Result<(), Failure>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: the caller promises an instance of `M`; the magic number is checked before use.
    let instance = unsafe { &mut *c.cast::<Instance<M>>() };
    if !instance.is_valid() {
        return fmi2Status::fmi2Error;
    }
    if instance.mode == Mode::Fatal {
        return after_fatal(&instance.logger, function);
    }
    match catch_unwind(AssertUnwindSafe(|| call(&mut *instance))) {
        Ok(Ok(())) => {
            // Formatted only when someone listens: a successful call allocates nothing.
            if instance.logger.is_enabled(Category::All) {
                log_ok(&instance.logger, function);
            }
            fmi2Status::fmi2OK
        }
        Ok(Err(failure)) => log_failure(&instance.logger, function, &failure),
        Err(panic) => {
            instance.mode = Mode::Fatal;
            log_panic(&instance.logger, function, &*panic)
        }
    }
}

/// A call after an instance failed fatally: refused and logged.
#[cold]
#[inline(never)]
fn after_fatal(logger: &Logger, function: &str) -> fmi2Status {
    logger.log(
        fmi2Status::fmi2Error,
        Category::Error,
        &format!(
            "{function}: the instance failed fatally before; only fmi2FreeInstance is allowed"
        ),
    );
    fmi2Status::fmi2Error
}

/// A successful call, logged in category logAll.
#[cold]
#[inline(never)]
fn log_ok(logger: &Logger, function: &str) {
    logger.log(
        fmi2Status::fmi2OK,
        Category::All,
        &format!("{function}: ok"),
    );
}

/// A failed call: logged with its reason; its status returned.
#[cold]
#[inline(never)]
fn log_failure(logger: &Logger, function: &str, failure: &Failure) -> fmi2Status {
    let category = if failure.status == fmi2Status::fmi2Fatal {
        Category::Fatal
    } else {
        Category::Error
    };
    logger.log(
        failure.status,
        category,
        &format!("{function}: {}", failure.message),
    );
    failure.status
}

/// A panic inside the call (a bug): logged; the instance is fatal from now on.
#[cold]
#[inline(never)]
fn log_panic(logger: &Logger, function: &str, panic: &(dyn std::any::Any + Send)) -> fmi2Status {
    logger.log(
        fmi2Status::fmi2Fatal,
        Category::Fatal,
        &format!("{function}: internal error: {}", panic_text(panic)),
    );
    fmi2Status::fmi2Fatal
}

/// fmi2GetTypesPlatform.
pub fn types_platform() -> fmi2String {
    c"default".as_ptr()
}

/// fmi2GetVersion.
pub fn version() -> fmi2String {
    c"2.0".as_ptr()
}

/// fmi2Instantiate.
///
/// # Safety
/// Arguments as the standard defines them.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: a non-NULL pointer to the importer's callback struct.
        let callbacks = unsafe { *functions };
        // SAFETY: instanceName and guid are NULL or C strings.
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        let fail = |message: &str| {
            log_without_instance(
                callbacks.logger,
                callbacks.componentEnvironment,
                &name,
                fmi2Status::fmi2Error,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if callbacks.logger.is_none() {
            return std::ptr::null_mut();
        }
        if callbacks.allocateMemory.is_none() || callbacks.freeMemory.is_none() {
            return fail("the callback functions allocateMemory and freeMemory must not be NULL");
        }
        if name.is_empty() {
            return fail("instanceName must be a non-empty string");
        }
        let expected = M::guid();
        // SAFETY: as above.
        let given = unsafe { text(guid) };
        let mut variants = 0;
        let mut chosen = None;
        while let Some(variant_guid) = M::variant_guid(variants) {
            if given.as_deref() == Some(variant_guid) {
                chosen = Some(variants);
            }
            variants += 1;
        }
        let variant = match given {
            Some(g) if g == expected => None,
            Some(_) if chosen.is_some() => chosen,
            Some(g) => {
                let variants = match variants {
                    0 => String::new(),
                    n => format!(" (nor that of any of its {n} variants)"),
                };
                return fail(&format!(
                    "the GUID \"{g}\" does not match this FMU's GUID \"{expected}\"{variants}: \
                     the modelDescription.xml and the binary come from different builds"
                ));
            }
            None => {
                return fail(&format!(
                    "fmuGUID is NULL; this FMU's GUID is \"{expected}\""
                ));
            }
        };
        let interface = match fmu_type {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            other => {
                return fail(&format!(
                    "fmuType {other} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                ));
            }
        };
        let on = logging_on != FMI2_FALSE;
        let logger = Logger::new(callbacks.logger, callbacks.componentEnvironment, &name, on);
        let instance = Instance::<M>::new(interface, logger, on, variant);
        instance.log_event(&format!("instantiated for {interface:?}"));
        Box::into_raw(Box::new(instance)).cast()
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: a live instance, checked by its magic number before it is freed.
        let instance = unsafe { &mut *c.cast::<Instance<M>>() };
        if !instance.is_valid() {
            return;
        }
        instance.free_all_states();
        // SAFETY: allocated by `instantiate` with Box; never used again.
        drop(unsafe { Box::from_raw(c.cast::<Instance<M>>()) });
    });
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", |i| {
            let names = slice(categories, n, "categories")?
                .iter()
                .map(|p| text(*p).ok_or_else(|| Failure::error("a category name is NULL")))
                .collect::<Result<Vec<_>, _>>()?;
            i.set_debug_logging(logging_on != FMI2_FALSE, &names)
        })
    }
}

/// fmi2SetupExperiment.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |i| {
            let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
            i.setup_experiment(start_time, stop)
        })
    }
}

/// A call with no arguments but the instance.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn simple<M: Model>(
    c: fmi2Component,
    function: &str,
    call: fn(&mut Instance<M>) -> Result<(), Failure>,
) -> fmi2Status {
    unsafe { with_instance::<M>(c, function, call) }
}

/// fmi2GetReal.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetReal", |i| {
            i.get_real(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
        })
    }
}

/// fmi2GetInteger.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetInteger", |i| {
            i.get_integer(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
        })
    }
}

/// fmi2GetString, fmi2SetString: the value arrays are never touched, because the layer
/// has no String variables; a non-empty call fails naming the first value reference.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn other<M: Model>(
    c: fmi2Component,
    function: &str,
    base: BaseType,
    set: bool,
    vr: *const fmi2ValueReference,
    n: size_t,
) -> fmi2Status {
    let allowed = if set {
        allowed::SET_OTHER
    } else {
        allowed::GET
    };
    unsafe {
        with_instance::<M>(c, function, |i| {
            i.check_other(function, base, allowed, slice(vr, n, "vr")?)
        })
    }
}

/// fmi2GetBoolean.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetBoolean", |i| {
            i.get_boolean(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
        })
    }
}

/// fmi2SetBoolean (any non-zero value is true).
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetBoolean", |i| {
            i.set_boolean(slice(vr, n, "vr")?, slice(value, n, "value")?)
        })
    }
}

/// fmi2SetReal.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetReal", |i| {
            i.set_real(slice(vr, n, "vr")?, slice(value, n, "value")?)
        })
    }
}

/// fmi2SetInteger.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetInteger", |i| {
            i.set_integer(slice(vr, n, "vr")?, slice(value, n, "value")?)
        })
    }
}

/// fmi2GetFMUstate.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetFMUstate", |i| {
            let state = out(state, "FMUstate")?;
            let handle = i.get_state((*state) as usize)?;
            *state = handle as fmi2FMUstate;
            Ok(())
        })
    }
}

/// fmi2SetFMUstate.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { with_instance::<M>(c, "fmi2SetFMUstate", |i| i.set_state(state as usize)) }
}

/// fmi2FreeFMUstate.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2FreeFMUstate", |i| {
            let state = out(state, "FMUstate")?;
            i.free_state((*state) as usize)?;
            *state = std::ptr::null_mut();
            Ok(())
        })
    }
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn serialized_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializedFMUstateSize", |i| {
            let size = out(size, "size")?;
            *size = i
                .serialized(state as usize, "fmi2SerializedFMUstateSize")?
                .len();
            Ok(())
        })
    }
}

/// fmi2SerializeFMUstate.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn serialize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializeFMUstate", |i| {
            let data = i.serialized(state as usize, "fmi2SerializeFMUstate")?;
            if size != data.len() {
                return Err(Failure::error(format!(
                    "size {size} is not the {} bytes fmi2SerializedFMUstateSize reported",
                    data.len()
                )));
            }
            let target = slice_mut(bytes.cast::<u8>(), size, "serializedState")?;
            target.copy_from_slice(&data);
            Ok(())
        })
    }
}

/// fmi2DeSerializeFMUstate.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn deserialize<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DeSerializeFMUstate", |i| {
            let state = out(state, "FMUstate")?;
            let data = slice(bytes.cast::<u8>(), size, "serializedState")?;
            *state = i.deserialize(data)? as fmi2FMUstate;
            Ok(())
        })
    }
}

/// fmi2GetDirectionalDerivative.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknown: size_t,
    knowns: *const fmi2ValueReference,
    n_known: size_t,
    seed: *const fmi2Real,
    result: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetDirectionalDerivative", |i| {
            i.directional_derivative(
                slice(unknowns, n_unknown, "vUnknown_ref")?,
                slice(knowns, n_known, "vKnown_ref")?,
                slice(seed, n_known, "dvKnown")?,
                slice_mut(result, n_unknown, "dvUnknown")?,
            )
        })
    }
}

/// fmi2SetRealInputDerivatives.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetRealInputDerivatives", |i| {
            i.set_input_derivatives(
                slice(vr, n, "vr")?,
                slice(order, n, "order")?,
                slice(value, n, "value")?,
            )
        })
    }
}

/// fmi2GetRealOutputDerivatives.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetRealOutputDerivatives", |i| {
            i.output_derivatives(
                slice(vr, n, "vr")?,
                slice(order, n, "order")?,
                slice_mut(value, n, "value")?,
            )
        })
    }
}

/// fmi2DoStep.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current: fmi2Real,
    step: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    unsafe { with_instance::<M>(c, "fmi2DoStep", |i| i.do_step(current, step)) }
}

/// fmi2CancelStep: steps are synchronous, so there is never one to cancel.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", |i| {
            i.require_interface("fmi2CancelStep", Interface::CoSimulation)?;
            i.require("fmi2CancelStep", allowed::NEVER)
        })
    }
}

/// Answers one status kind for an instance.
pub type StatusWriter<'a, M> =
    &'a mut dyn FnMut(&Instance<M>, fmi2StatusKind) -> Result<(), Failure>;

/// The fmi2Get*Status functions. fmi2DoStep never returns fmi2Pending or fmi2Discard,
/// so only fmi2LastSuccessfulTime (Real) and fmi2Terminated (Boolean) have an answer.
///
/// # Safety
/// `value` is NULL or writable for the kind's type.
pub unsafe fn status<M: Model>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    write: StatusWriter<'_, M>,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, function, |i| {
            i.require_interface(function, Interface::CoSimulation)?;
            i.require(function, allowed::AFTER_STEP)?;
            write(i, kind)
        })
    }
}

/// fmi2GetRealStatus.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        status::<M>(c, "fmi2GetRealStatus", kind, &mut |i, kind| {
            let value = out(value, "value")?;
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Err(unknown_status(kind, "fmi2LastSuccessfulTime"));
            }
            *value = i.time();
            Ok(())
        })
    }
}

/// fmi2GetBooleanStatus.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        status::<M>(c, "fmi2GetBooleanStatus", kind, &mut |i, kind| {
            let value = out(value, "value")?;
            if kind != FMI2_TERMINATED {
                return Err(unknown_status(kind, "fmi2Terminated"));
            }
            *value = if i.mode == Mode::Terminated {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            };
            Ok(())
        })
    }
}

/// fmi2GetStatus, fmi2GetIntegerStatus, fmi2GetStringStatus: no status of these kinds
/// exists, because no step is ever pending.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn no_status<M: Model>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
) -> fmi2Status {
    unsafe {
        status::<M>(c, function, kind, &mut |_, kind| {
            Err(Failure::error(format!(
                "status kind {kind} is not available: fmi2DoStep never returns fmi2Pending \
                 or fmi2Discard, so there is no pending or asynchronous status to report"
            )))
        })
    }
}

fn unknown_status(kind: fmi2StatusKind, known: &str) -> Failure {
    Failure::error(format!(
        "status kind {kind} is not available from this function; it answers {known} only"
    ))
}

/// fmi2NewDiscreteStates: the model has no discrete states and no events.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2NewDiscreteStates", |i| {
            i.model_exchange("fmi2NewDiscreteStates", allowed::EVENT)?;
            let info = out(info, "fmi2EventInfo")?;
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: FMI2_FALSE,
                terminateSimulation: FMI2_FALSE,
                nominalsOfContinuousStatesChanged: FMI2_FALSE,
                valuesOfContinuousStatesChanged: FMI2_FALSE,
                nextEventTimeDefined: FMI2_FALSE,
                nextEventTime: 0.0,
            };
            Ok(())
        })
    }
}

/// fmi2CompletedIntegratorStep: never asks for an event or the end.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2CompletedIntegratorStep", |i| {
            i.model_exchange("fmi2CompletedIntegratorStep", allowed::CONTINUOUS)?;
            *out(enter_event_mode, "enterEventMode")? = FMI2_FALSE;
            *out(terminate, "terminateSimulation")? = FMI2_FALSE;
            Ok(())
        })
    }
}

/// fmi2SetTime.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe { with_instance::<M>(c, "fmi2SetTime", |i| i.set_time(time)) }
}

/// fmi2SetContinuousStates.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    n: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetContinuousStates", |i| {
            i.set_continuous_states(slice(x, n, "x")?)
        })
    }
}

/// fmi2GetContinuousStates, fmi2GetDerivatives, fmi2GetNominalsOfContinuousStates.
///
/// # Safety
/// As the standard defines the arguments.
pub unsafe fn state_vector<M: Model>(
    c: fmi2Component,
    function: &'static str,
    allowed: u32,
    x: *mut fmi2Real,
    n: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, function, |i| {
            i.state_vector(function, allowed, slice_mut(x, n, "array")?)
        })
    }
}

/// fmi2GetEventIndicators: the model has none.
///
/// # Safety
/// `c` is NULL or a live instance of `M`.
pub unsafe fn event_indicators<M: Model>(
    c: fmi2Component,
    _indicators: *mut fmi2Real,
    n: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetEventIndicators", |i| {
            i.model_exchange("fmi2GetEventIndicators", allowed::GET_STATES)?;
            if n == 0 {
                Ok(())
            } else {
                Err(Failure::error(format!(
                    "ni = {n}, but the model has no event indicators"
                )))
            }
        })
    }
}
