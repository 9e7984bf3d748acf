//! [`Host`]: the callbacks an importer hands to fmi2Instantiate, with a logger that
//! records every message in order, and calloc/free as the memory functions.

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::marker::PhantomData;

use fmi2_export::types::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2Status, fmi2String,
};

/// One logged message: its status, its category and its text, as the logger received them.
pub type Entry = (fmi2Status, String, String);

/// The signature of fmi2Instantiate, so that a test can pass the one its FMU exports.
pub type Instantiate = unsafe extern "C" fn(
    fmi2String,
    c_int,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;

/// The importer's side of the instances a test makes: every message their logger
/// receives, in order.
///
/// The log sits in a `RefCell` behind a `Box`: the environment pointer the instances keep
/// is a shared pointer to it, so that the host may read the log between calls without
/// invalidating that pointer, and it stays put when the `Host` moves. The host never
/// lends a borrow of the log past one of its own methods, none of which calls into an
/// FMU, so the logger's `borrow_mut` always succeeds. The host must outlive every
/// instance made with its callbacks; it is neither `Send` nor `Sync`, as the instances
/// log on the thread that calls them.
pub struct Host {
    log: Box<RefCell<Vec<Entry>>>,
    _one_thread: PhantomData<*const ()>,
}

impl Default for Host {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for Host {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.log.borrow().iter()).finish()
    }
}

impl Host {
    /// A host with an empty log.
    pub fn new() -> Self {
        Self {
            log: Box::new(RefCell::new(Vec::new())),
            _one_thread: PhantomData,
        }
    }

    /// The callbacks for fmi2Instantiate: the recording logger, calloc and free, no
    /// stepFinished, and this host's log as the environment.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            // SAFETY: `record` has the fixed parameters of fmi2CallbackLogger and no
            // variadic tail, because Rust cannot define a C-variadic function. On the
            // C calling conventions the FMUs are built for (x86-64 System V, AArch64
            // AAPCS) the fixed arguments of a variadic call are passed exactly as those
            // of a plain call; the callee never reads variadic ones, and the layer
            // passes none (its message is the finished text with `%` doubled, see
            // `fmi2_export::logging`). ctypes loggers in Python importers rely on the same.
            logger: Some(unsafe { std::mem::transmute::<Plain, Variadic>(record as Plain) }),
            allocateMemory: Some(allocate),
            freeMemory: Some(release),
            stepFinished: None,
            componentEnvironment: std::ptr::from_ref::<RefCell<Vec<Entry>>>(&self.log)
                .cast_mut()
                .cast(),
        }
    }

    /// Calls `instantiate` (an FMU's fmi2Instantiate) for `fmu_type` (0 model exchange,
    /// 1 co-simulation) with `name`, `guid`, no resource location, invisible, logging off,
    /// and this host's callbacks. NULL when the FMU refuses; the log says why.
    ///
    /// # Safety
    /// `instantiate` must be an fmi2Instantiate that keeps the callbacks only as FMI 2.0
    /// allows (copied, the environment used until fmi2FreeInstance), and the host must
    /// outlive the instance.
    pub unsafe fn instantiate(
        &self,
        instantiate: Instantiate,
        fmu_type: i32,
        name: &str,
        guid: &str,
    ) -> fmi2Component {
        let callbacks = self.callbacks();
        // A name or GUID with a NUL byte is a bug in the test, not input under test.
        let name = CString::new(name).expect("an instance name without NUL bytes");
        let guid = CString::new(guid).expect("a GUID without NUL bytes");
        unsafe {
            instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &raw const callbacks,
                0,
                0,
            )
        }
    }

    /// Every message so far, in order.
    pub fn entries(&self) -> Vec<Entry> {
        self.log.borrow().clone()
    }

    /// The messages after the first `from`, in order: what a call logged, given the
    /// [`len`](Self::len) before it, without copying the whole log.
    pub fn since(&self, from: usize) -> Vec<Entry> {
        self.log.borrow().get(from..).unwrap_or_default().to_vec()
    }

    /// The last message, if any.
    pub fn last(&self) -> Option<Entry> {
        self.log.borrow().last().cloned()
    }

    /// The text of the last message ("" when none).
    pub fn last_message(&self) -> String {
        self.last().map(|(_, _, m)| m).unwrap_or_default()
    }

    /// How many messages were logged.
    pub fn len(&self) -> usize {
        self.log.borrow().len()
    }

    /// Whether nothing was logged.
    pub fn is_empty(&self) -> bool {
        self.log.borrow().is_empty()
    }
}

type Plain =
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char);
type Variadic =
    unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, ...);

/// The logger: records status, category and message into the `Host` behind `env`. The
/// message is kept as the layer passed it, the format string with `%` doubled; nothing
/// is formatted here, as the layer passes no arguments to format.
unsafe extern "C" fn record(
    env: *mut c_void,
    _instance: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    // NULL would be a layer bug. A NULL text is recorded as "(NULL)" and a NULL
    // environment leaves the log without the message, so that the test that provoked it
    // fails on what it expected to read instead of crashing in the logger.
    if env.is_null() {
        return;
    }
    let text = |p: *const c_char| {
        if p.is_null() {
            "(NULL)".to_owned()
        } else {
            // SAFETY: the layer passes NUL-terminated strings that live for the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: `env` is the `RefCell` of a live `Host` (see `Host::callbacks`), only ever
    // reached through shared references.
    let log = unsafe { &*env.cast_const().cast::<RefCell<Vec<Entry>>>() };
    log.borrow_mut()
        .push((status, text(category), text(message)));
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    // SAFETY: calloc accepts any sizes and returns NULL when it cannot allocate.
    unsafe { libc::calloc(n, size) }
}

unsafe extern "C" fn release(p: *mut c_void) {
    // SAFETY: the layer frees only what `allocate` returned, or NULL.
    unsafe { libc::free(p) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::types::fmi2Status::{fmi2OK, fmi2Warning};

    /// The logger is called through its variadic type, as the layer calls it, and keeps
    /// the text as passed: `%%` stays doubled, since nothing is formatted.
    #[test]
    fn the_logger_records_status_category_and_the_text_as_passed() {
        let host = Host::new();
        let callbacks = host.callbacks();
        let logger = callbacks.logger.unwrap();
        let category = CString::new("logStatusWarning").unwrap();
        let message = CString::new("gain at 100%% of its range").unwrap();
        unsafe {
            logger(
                callbacks.componentEnvironment,
                std::ptr::null(),
                fmi2Warning,
                category.as_ptr(),
                message.as_ptr(),
            );
            logger(
                callbacks.componentEnvironment,
                std::ptr::null(),
                fmi2OK,
                std::ptr::null(),
                message.as_ptr(),
            );
        }
        assert_eq!(
            host.entries(),
            vec![
                (
                    fmi2Warning,
                    "logStatusWarning".to_owned(),
                    "gain at 100%% of its range".to_owned()
                ),
                (
                    fmi2OK,
                    "(NULL)".to_owned(),
                    "gain at 100%% of its range".to_owned()
                ),
            ]
        );
        assert_eq!(host.len(), 2);
        assert_eq!(host.since(1), host.entries()[1..]);
        assert_eq!(host.since(2), []);
        assert_eq!(host.since(3), []);
        assert_eq!(host.last_message(), "gain at 100%% of its range");
    }

    #[test]
    fn an_empty_host_has_no_last_message() {
        let host = Host::new();
        assert!(host.is_empty());
        assert_eq!(host.last(), None);
        assert_eq!(host.last_message(), "");
    }

    #[test]
    fn the_memory_functions_hand_out_zeroed_memory() {
        let callbacks = Host::new().callbacks();
        let (allocate, release) = (
            callbacks.allocateMemory.unwrap(),
            callbacks.freeMemory.unwrap(),
        );
        unsafe {
            let p = allocate(4, 8).cast::<u64>();
            assert!(!p.is_null());
            assert_eq!(std::slice::from_raw_parts(p, 4), &[0; 4]);
            release(p.cast());
            release(std::ptr::null_mut());
        }
    }
}
