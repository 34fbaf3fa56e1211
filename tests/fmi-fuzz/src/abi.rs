//! The FMI 2.0 C ABI as an importer sees it: the types of
//! `fmi2TypesPlatform.h`/`fmi2FunctionTypes.h`, transcribed here rather
//! than taken from the `wishbone` crate, so the FMU is checked against the
//! header and not against itself; and the 44 functions looked up with
//! `dlopen`/`dlsym` in the `.so` of an unzipped FMU.
//!
//! Statuses are read as `c_int`: an FMU that returned a value outside
//! `fmi2Status` is a finding to report, which a Rust enum could not hold.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = u32;
pub type Bool = c_int;
pub type Str = *const c_char;
/// `fmi2Status`, as returned: valid values are 0 (OK) ..= 4 (Fatal).
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const FATAL: Status = 4;
pub const MODEL_EXCHANGE: c_int = 0;
pub const CO_SIMULATION: c_int = 1;

/// `fmi2CallbackLogger` (C-variadic).
pub type Logger = unsafe extern "C" fn(*mut c_void, Str, Status, Str, Str, ...);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: Bool,
    pub terminate_simulation: Bool,
    pub nominals_of_continuous_states_changed: Bool,
    pub values_of_continuous_states_changed: Bool,
    pub next_event_time_defined: Bool,
    pub next_event_time: f64,
}

/// Declares [`Api`], one field per `fmi2*` symbol, and its loader.
macro_rules! api {
    ($($field:ident: $symbol:literal => $ty:ty,)*) => {
        /// The 44 entry points of one loaded `.so`.
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $field: $ty,)*
        }

        /// Every symbol name, in `fmi2Functions.h` order.
        #[cfg(test)]
        pub const SYMBOLS: &[&str] = &[$($symbol),*];

        impl Api {
            fn resolve(handle: *mut c_void) -> Result<Api, String> {
                Ok(Api {
                    $($field: {
                        let p = symbol(handle, concat!($symbol, "\0"))?;
                        // SAFETY: the FMU exports this symbol with the
                        // header's signature, which `$ty` transcribes
                        // (checked at compile time by tests/fmi_export.rs).
                        unsafe { std::mem::transmute::<*mut c_void, $ty>(p) }
                    },)*
                })
            }
        }
    };
}

api! {
    get_types_platform: "fmi2GetTypesPlatform" => unsafe extern "C" fn() -> Str,
    get_version: "fmi2GetVersion" => unsafe extern "C" fn() -> Str,
    set_debug_logging: "fmi2SetDebugLogging" => unsafe extern "C" fn(Component, Bool, usize, *const Str) -> Status,
    instantiate: "fmi2Instantiate" => unsafe extern "C" fn(Str, c_int, Str, Str, *const CallbackFunctions, Bool, Bool) -> Component,
    free_instance: "fmi2FreeInstance" => unsafe extern "C" fn(Component),
    setup_experiment: "fmi2SetupExperiment" => unsafe extern "C" fn(Component, Bool, f64, f64, Bool, f64) -> Status,
    enter_initialization_mode: "fmi2EnterInitializationMode" => unsafe extern "C" fn(Component) -> Status,
    exit_initialization_mode: "fmi2ExitInitializationMode" => unsafe extern "C" fn(Component) -> Status,
    terminate: "fmi2Terminate" => unsafe extern "C" fn(Component) -> Status,
    reset: "fmi2Reset" => unsafe extern "C" fn(Component) -> Status,
    get_real: "fmi2GetReal" => unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status,
    get_integer: "fmi2GetInteger" => unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status,
    get_boolean: "fmi2GetBoolean" => unsafe extern "C" fn(Component, *const Vr, usize, *mut Bool) -> Status,
    get_string: "fmi2GetString" => unsafe extern "C" fn(Component, *const Vr, usize, *mut Str) -> Status,
    set_real: "fmi2SetReal" => unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> Status,
    set_integer: "fmi2SetInteger" => unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status,
    set_boolean: "fmi2SetBoolean" => unsafe extern "C" fn(Component, *const Vr, usize, *const Bool) -> Status,
    set_string: "fmi2SetString" => unsafe extern "C" fn(Component, *const Vr, usize, *const Str) -> Status,
    get_fmu_state: "fmi2GetFMUstate" => unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    set_fmu_state: "fmi2SetFMUstate" => unsafe extern "C" fn(Component, FmuState) -> Status,
    free_fmu_state: "fmi2FreeFMUstate" => unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status,
    serialize_fmu_state: "fmi2SerializeFMUstate" => unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> Status,
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> Status,
    get_directional_derivative: "fmi2GetDirectionalDerivative" => unsafe extern "C" fn(Component, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> Status,
    enter_event_mode: "fmi2EnterEventMode" => unsafe extern "C" fn(Component) -> Status,
    new_discrete_states: "fmi2NewDiscreteStates" => unsafe extern "C" fn(Component, *mut EventInfo) -> Status,
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode" => unsafe extern "C" fn(Component) -> Status,
    completed_integrator_step: "fmi2CompletedIntegratorStep" => unsafe extern "C" fn(Component, Bool, *mut Bool, *mut Bool) -> Status,
    set_time: "fmi2SetTime" => unsafe extern "C" fn(Component, f64) -> Status,
    set_continuous_states: "fmi2SetContinuousStates" => unsafe extern "C" fn(Component, *const f64, usize) -> Status,
    get_derivatives: "fmi2GetDerivatives" => unsafe extern "C" fn(Component, *mut f64, usize) -> Status,
    get_event_indicators: "fmi2GetEventIndicators" => unsafe extern "C" fn(Component, *mut f64, usize) -> Status,
    get_continuous_states: "fmi2GetContinuousStates" => unsafe extern "C" fn(Component, *mut f64, usize) -> Status,
    get_nominals_of_continuous_states: "fmi2GetNominalsOfContinuousStates" => unsafe extern "C" fn(Component, *mut f64, usize) -> Status,
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *const f64) -> Status,
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> Status,
    do_step: "fmi2DoStep" => unsafe extern "C" fn(Component, f64, f64, Bool) -> Status,
    cancel_step: "fmi2CancelStep" => unsafe extern "C" fn(Component) -> Status,
    get_status: "fmi2GetStatus" => unsafe extern "C" fn(Component, c_int, *mut Status) -> Status,
    get_real_status: "fmi2GetRealStatus" => unsafe extern "C" fn(Component, c_int, *mut f64) -> Status,
    get_integer_status: "fmi2GetIntegerStatus" => unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    get_boolean_status: "fmi2GetBooleanStatus" => unsafe extern "C" fn(Component, c_int, *mut Bool) -> Status,
    get_string_status: "fmi2GetStringStatus" => unsafe extern "C" fn(Component, c_int, *mut Str) -> Status,
}

fn symbol(handle: *mut c_void, name: &'static str) -> Result<*mut c_void, String> {
    // SAFETY: `handle` is a live dlopen handle and `name` is NUL-terminated.
    let p = unsafe { libc::dlsym(handle, name.as_ptr().cast()) };
    if p.is_null() {
        Err(format!(
            "symbol {} not exported",
            name.trim_end_matches('\0')
        ))
    } else {
        Ok(p)
    }
}

/// `dlopen` the `.so` (`RTLD_LOCAL`: two FMUs with the same symbol names
/// stay apart) and resolve the 44 functions. The library is never closed:
/// the instances' threads and Rust's thread-local destructors may still
/// refer to it until the process ends.
pub fn load(so: &Path) -> Result<Api, String> {
    let path = CString::new(so.as_os_str().as_encoded_bytes())
        .map_err(|_| format!("{}: path contains NUL", so.display()))?;
    // SAFETY: a NUL-terminated path; the FMU's initialisers are plain Rust.
    let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    if handle.is_null() {
        // SAFETY: dlerror returns NULL or a NUL-terminated message.
        let why = unsafe { libc::dlerror() };
        let why = if why.is_null() {
            "unknown error".into()
        } else {
            // SAFETY: non-NULL, NUL-terminated.
            unsafe { CStr::from_ptr(why) }.to_string_lossy()
        };
        return Err(format!("dlopen {}: {why}", so.display()));
    }
    Api::resolve(handle)
}
