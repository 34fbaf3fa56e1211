//! Drives the generic FMI layer through its C signatures, as a host does:
//! raw pointers, a C callback struct, and a logger that records messages.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::marker::PhantomData;
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use wishbone::fmi::api;
use wishbone::fmi::ffi::{
    Fmi2CallbackFunctions, Fmi2CallbackLogger, Fmi2Component, Fmi2EventInfo, Fmi2FmuState, Status,
    FMI2_CO_SIMULATION, FMI2_FALSE, FMI2_MODEL_EXCHANGE, FMI2_TRUE,
};
use wishbone::fmi::identity::{self, Identity};
use wishbone::fmi::instance::Instance;
use wishbone::fmi::model::Model;

/// [s] sample time of the fixtures
pub const TS: f64 = 1e-3;

/// One message the FMU sent to the host logger.
#[derive(Debug, Clone)]
pub struct Message {
    pub status: c_int,
    pub category: String,
    /// The message as the host prints it (`%%` formatted to `%`).
    pub text: String,
    /// The raw printf format the FMU passed.
    pub raw: String,
}

#[derive(Default)]
pub struct Recorder(pub Mutex<Vec<Message>>);

/// The host logger, non-variadic. Rust cannot define C-variadic functions
/// on stable; the FMU never passes variadic arguments (its format has
/// every `%` escaped), and on the x86-64 SysV and AArch64 Linux ABIs a
/// call through the variadic pointer type then reaches this function with
/// exactly these five arguments.
unsafe extern "C" fn record(
    env: *mut c_void,
    _instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Recorder this harness registered; strings are C strings.
    let (rec, category, raw) = unsafe {
        (
            &*(env as *const Recorder),
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    assert!(
        !raw.replace("%%", "").contains('%'),
        "unescaped % in format {raw:?}"
    );
    let text = raw.replace("%%", "%");
    rec.0.lock().unwrap().push(Message {
        status,
        category,
        text,
        raw,
    });
}

pub fn host_logger() -> Fmi2CallbackLogger {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`: same ABI for the calls the FMU makes.
    unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(record) }
}

/// The GUID the test resources of `M` carry in their `identity.json` (the
/// packager derives a real one from the archive's content).
pub fn guid<M: Model>() -> String {
    format!("{{test-guid-of-{}}}", M::MODEL_IDENTIFIER)
}

/// A `resources/` directory laid out as the packager lays it out for `M`:
/// each of `M::RESOURCES` copied from its source file, and an
/// `identity.json` with `M`'s default identifier and [`guid`]. Made once
/// per model and process, so tests running in parallel share it.
pub fn resources<M: Model>() -> PathBuf {
    static MADE: Mutex<Vec<(&str, PathBuf)>> = Mutex::new(Vec::new());
    let mut made = MADE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, dir)) = made.iter().find(|(id, _)| *id == M::MODEL_IDENTIFIER) {
        return dir.clone();
    }
    let dir = temp_dir(&format!("{} resources", M::MODEL_IDENTIFIER));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for r in M::RESOURCES {
        std::fs::copy(root.join(r.source), dir.join(r.name))
            .unwrap_or_else(|e| panic!("{}: {e}", r.source));
    }
    write_identity::<M>(&dir);
    made.push((M::MODEL_IDENTIFIER, dir.clone()));
    dir
}

/// `dir/identity.json` naming `M` with [`guid`].
pub fn write_identity<M: Model>(dir: &Path) {
    let identity = Identity {
        model_identifier: M::MODEL_IDENTIFIER.into(),
        guid: guid::<M>(),
    };
    std::fs::write(dir.join(identity::FILE), identity.to_json()).unwrap();
}

pub fn file_uri(path: &Path) -> String {
    format!("file://{}", path.display())
}

/// A fresh directory under the system temp dir (name may contain spaces).
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wishbone-fmi {} {}", std::process::id(), name));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub enum Kind {
    ModelExchange,
    CoSimulation,
}

/// One FMU instance of model `M`, freed on drop.
pub struct Fmu<M: Model> {
    pub c: Fmi2Component,
    pub log: Box<Recorder>,
    _m: PhantomData<M>,
}

pub struct Failed {
    pub log: Box<Recorder>,
}

impl Failed {
    pub fn messages(&self) -> Vec<Message> {
        self.log.0.lock().unwrap().clone()
    }
}

pub fn instantiate_with<M: Model>(
    kind: Kind,
    guid: &str,
    uri: Option<&str>,
    logging_on: bool,
) -> Result<Fmu<M>, Failed> {
    let log = Box::new(Recorder::default());
    let callbacks = Fmi2CallbackFunctions {
        logger: Some(host_logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: &*log as *const Recorder as *mut c_void,
    };
    let name = CString::new("fixture 100%").unwrap();
    let guid = CString::new(guid).unwrap();
    let uri = uri.map(|u| CString::new(u).unwrap());
    let ty = match kind {
        Kind::ModelExchange => FMI2_MODEL_EXCHANGE,
        Kind::CoSimulation => FMI2_CO_SIMULATION,
    };
    // SAFETY: valid C strings and callback struct for the duration of the call.
    let c = unsafe {
        api::instantiate::<M>(
            name.as_ptr(),
            ty,
            guid.as_ptr(),
            uri.as_ref().map_or(null(), |u| u.as_ptr()),
            &callbacks,
            FMI2_FALSE,
            if logging_on { FMI2_TRUE } else { FMI2_FALSE },
        )
    };
    if c.is_null() {
        Err(Failed { log })
    } else {
        Ok(Fmu {
            c,
            log,
            _m: PhantomData,
        })
    }
}

pub fn instantiate<M: Model>(kind: Kind) -> Fmu<M> {
    match instantiate_with::<M>(
        kind,
        &guid::<M>(),
        Some(&file_uri(&resources::<M>())),
        false,
    ) {
        Ok(f) => f,
        Err(e) => panic!("instantiate failed: {:?}", e.messages()),
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        // SAFETY: our live instance, freed once.
        unsafe { api::free_instance::<M>(self.c) }
    }
}

impl<M: Model> Fmu<M> {
    pub fn messages(&self) -> Vec<Message> {
        self.log.0.lock().unwrap().clone()
    }

    pub fn last_message(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    pub fn clear_log(&self) {
        self.log.0.lock().unwrap().clear();
    }

    /// White-box view of the instance (tick count, FMI state).
    pub fn instance(&self) -> &Instance<M> {
        // SAFETY: our live instance; no call is running.
        unsafe { &*(self.c as *const Instance<M>) }
    }

    pub fn setup(&self, start: f64) -> Status {
        // SAFETY: our live instance.
        unsafe { api::setup_experiment::<M>(self.c, FMI2_FALSE, 0.0, start, FMI2_FALSE, 0.0) }
    }
    pub fn enter_init(&self) -> Status {
        // SAFETY: our live instance.
        unsafe { api::enter_initialization_mode::<M>(self.c) }
    }
    pub fn exit_init(&self) -> Status {
        // SAFETY: our live instance.
        unsafe { api::exit_initialization_mode::<M>(self.c) }
    }
    /// SetupExperiment(0), Enter/ExitInitializationMode.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0), Status::Ok);
        assert_eq!(self.enter_init(), Status::Ok);
        assert_eq!(self.exit_init(), Status::Ok);
    }
    pub fn terminate(&self) -> Status {
        // SAFETY: our live instance.
        unsafe { api::terminate::<M>(self.c) }
    }
    pub fn reset(&self) -> Status {
        // SAFETY: our live instance.
        unsafe { api::reset::<M>(self.c) }
    }
    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> Status {
        assert_eq!(vr.len(), v.len());
        // SAFETY: arrays of vr.len() elements.
        unsafe { api::set_real::<M>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_real(&self, vr: &[u32]) -> (Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        // SAFETY: arrays of vr.len() elements.
        let s = unsafe { api::get_real::<M>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, Status::Ok, "{}", self.last_message());
        v[0]
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> Status {
        let v: Vec<c_int> = v.iter().map(|&b| c_int::from(b)).collect();
        // SAFETY: arrays of vr.len() elements.
        unsafe { api::set_boolean::<M>(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_boolean(&self, vr: &[u32]) -> (Status, Vec<bool>) {
        let mut v = vec![7; vr.len()];
        // SAFETY: arrays of vr.len() elements.
        let s = unsafe { api::get_boolean::<M>(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v.into_iter().map(|b| b != 0).collect())
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        // SAFETY: our live instance.
        unsafe { api::do_step::<M>(self.c, t, h, FMI2_TRUE) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: ptrs.len() C strings.
        unsafe { api::set_debug_logging::<M>(self.c, c_int::from(on), ptrs.len(), ptrs.as_ptr()) }
    }

    // Model Exchange
    pub fn enter_event_mode(&self) -> Status {
        // SAFETY: our live instance.
        unsafe { api::enter_event_mode::<M>(self.c) }
    }
    pub fn new_discrete_states(&self) -> (Status, Fmi2EventInfo) {
        let mut info = Fmi2EventInfo {
            new_discrete_states_needed: 7,
            terminate_simulation: 7,
            nominals_of_continuous_states_changed: 7,
            values_of_continuous_states_changed: 7,
            next_event_time_defined: 7,
            next_event_time: f64::NAN,
        };
        // SAFETY: our live instance and a writable struct.
        let s = unsafe { api::new_discrete_states::<M>(self.c, &mut info) };
        (s, info)
    }
    pub fn enter_continuous_time_mode(&self) -> Status {
        // SAFETY: our live instance.
        unsafe { api::enter_continuous_time_mode::<M>(self.c) }
    }
    pub fn set_time(&self, t: f64) -> Status {
        // SAFETY: our live instance.
        unsafe { api::set_time::<M>(self.c, t) }
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        // SAFETY: x.len() states.
        unsafe { api::set_continuous_states::<M>(self.c, x.as_ptr(), x.len()) }
    }
    pub fn derivatives(&self, n: usize) -> (Status, Vec<f64>) {
        let mut dx = vec![f64::NAN; n];
        // SAFETY: room for n values.
        let s = unsafe { api::get_derivatives::<M>(self.c, dx.as_mut_ptr(), n) };
        (s, dx)
    }
    pub fn states(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        // SAFETY: room for n values.
        let s = unsafe { api::get_continuous_states::<M>(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }

    // FMU state
    pub fn get_state(&self) -> (Status, Fmi2FmuState) {
        let mut s: Fmi2FmuState = null_mut();
        // SAFETY: writable out-pointer.
        let st = unsafe { api::get_fmu_state::<M>(self.c, &mut s) };
        (st, s)
    }
    pub fn set_state(&self, s: Fmi2FmuState) -> Status {
        // SAFETY: a state of this instance.
        unsafe { api::set_fmu_state::<M>(self.c, s) }
    }
    pub fn free_state(&self, s: &mut Fmi2FmuState) -> Status {
        // SAFETY: a state of this instance.
        unsafe { api::free_fmu_state::<M>(self.c, s) }
    }
    pub fn serialize(&self, s: Fmi2FmuState) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: a state of this instance, writable size.
        assert_eq!(
            unsafe { api::serialized_fmu_state_size::<M>(self.c, s, &mut n) },
            Status::Ok
        );
        let mut bytes = vec![0u8; n];
        // SAFETY: buffer of n bytes.
        let st = unsafe { api::serialize_fmu_state::<M>(self.c, s, bytes.as_mut_ptr().cast(), n) };
        assert_eq!(st, Status::Ok, "{}", self.last_message());
        bytes
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, Fmi2FmuState) {
        let mut s: Fmi2FmuState = null_mut();
        // SAFETY: buffer of bytes.len() bytes, writable out-pointer.
        let st = unsafe {
            api::deserialize_fmu_state::<M>(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
        };
        (st, s)
    }
}
