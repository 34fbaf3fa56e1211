//! The importer's side of the callbacks: a logger that counts the messages
//! an FMU sends (the fuzzer asks that every non-OK status comes with one)
//! and notes malformed ones.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use std::sync::Mutex;

use crate::abi::{CallbackFunctions, Logger};

/// Counts what the FMU logged; the `componentEnvironment` of its callbacks.
#[derive(Default)]
pub struct Host {
    messages: AtomicUsize,
    malformed: AtomicUsize,
    last: Mutex<String>,
}

impl Host {
    pub fn messages(&self) -> usize {
        self.messages.load(Relaxed)
    }

    /// Messages with a NULL string or an unescaped `%` (the FMU passes its
    /// text as a printf format without arguments).
    pub fn malformed(&self) -> usize {
        self.malformed.load(Relaxed)
    }

    pub fn last_message(&self) -> String {
        self.last.lock().map(|m| m.clone()).unwrap_or_default()
    }

    /// Callbacks whose environment is `self`; `memory` adds calloc/free
    /// (our FMUs declare canNotUseMemoryManagementFunctions, so either way).
    pub fn callbacks(&self, memory: bool) -> CallbackFunctions {
        CallbackFunctions {
            logger: Some(logger()),
            allocate_memory: memory.then_some(calloc as unsafe extern "C" fn(usize, usize) -> _),
            free_memory: memory.then_some(free as unsafe extern "C" fn(_)),
            step_finished: None,
            component_environment: std::ptr::from_ref(self).cast_mut().cast(),
        }
    }
}

unsafe extern "C" fn calloc(n: usize, size: usize) -> *mut c_void {
    // SAFETY: plain libc allocation.
    unsafe { libc::calloc(n, size) }
}

unsafe extern "C" fn free(p: *mut c_void) {
    // SAFETY: `p` came from `calloc` above or is NULL.
    unsafe { libc::free(p) }
}

/// The logger, non-variadic. Rust cannot define a C-variadic function on
/// stable; our FMUs never pass variadic arguments (every `%` of the text is
/// escaped, which [`Host::malformed`] checks), and on the x86-64 SysV and
/// AArch64 Linux ABIs a call through the variadic pointer then reaches this
/// function with exactly these five arguments.
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    _status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: the environment of our callbacks is always a live `Host`.
    let host = unsafe { &*env.cast::<Host>() };
    host.messages.fetch_add(1, Relaxed);
    if instance.is_null() || category.is_null() || message.is_null() {
        host.malformed.fetch_add(1, Relaxed);
        return;
    }
    // SAFETY: non-NULL strings from the FMU, NUL-terminated per FMI.
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy();
    if text.replace("%%", "").contains('%') {
        host.malformed.fetch_add(1, Relaxed);
    }
    if let Ok(mut last) = host.last.lock() {
        last.clear();
        last.push_str(&text);
    }
}

fn logger() -> Logger {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`: the same ABI for the calls the FMU makes.
    unsafe { std::mem::transmute::<Fixed, Logger>(record) }
}
