//! The 44 `fmi2*` functions of FMI 2.0 Model Exchange and Co-Simulation,
//! generic over the model. [`crate::export_fmi2!`] exports them with C
//! linkage; tests call them directly.
//!
//! Every function with an instance starts with its one-line state check
//! (`run`), runs inside `catch_unwind` (a panic becomes fmi2Error with a
//! message, never an unwind into C), logs every error with the function
//! name, and moves the instance to `Error` on fmi2Error (FMI 2.0.4 section
//! 2.1.3), except for refused illegal calls, which change nothing.
//!
//! # Safety
//! All functions take the raw arguments of the C API. The caller (the
//! FMI host) must keep FMI 2.0's contract: `c` is NULL or an instance
//! returned by [`instantiate`] for the same model and not yet freed, used
//! by one thread at a time; arrays hold the number of elements passed with
//! them; strings are NUL-terminated. An `fmi2FMUstate` may be any pointer
//! value: it is only compared with the instance's own states.
#![deny(unsafe_op_in_unsafe_fn)]
#![allow(clippy::missing_safety_doc)]

use std::any::Any;
use std::ffi::{c_char, c_int, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use super::ffi::{
    self, Fmi2Boolean, Fmi2Byte, Fmi2CallbackFunctions, Fmi2Component, Fmi2EventInfo, Fmi2FmuState,
    Fmi2Integer, Fmi2Real, Fmi2String, Fmi2ValueReference, HostLogger, Status, FMI2_CO_SIMULATION,
    FMI2_FALSE, FMI2_LAST_SUCCESSFUL_TIME, FMI2_MODEL_EXCHANGE, FMI2_TERMINATED,
};
use super::fmustate::{self, FmuState, Saved, StateError};
use super::identity::{self, Identity};
use super::instance::{Fault, Instance};
use super::log::Logger;
use super::model::{Kind, Model, VarType};
use super::state::{self as calls, Call, Interface, State};
use super::uri;
use super::values;

fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("unknown panic")
}

/// The instance behind `c`; `None` for NULL.
///
/// # Safety
/// The module contract: `c` is NULL or a live instance of `M`.
unsafe fn instance<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    // SAFETY: the caller's contract.
    unsafe { ffi::object_mut::<Instance<M>>(c) }
}

/// The frame of every entry point with an instance: state check, panic
/// guard, error logging, error state.
fn run<M: Model>(
    inst: Option<&mut Instance<M>>,
    call: &Call,
    f: impl FnOnce(&mut Instance<M>) -> Result<Status, Fault>,
) -> Status {
    let Some(inst) = inst else {
        return Status::Error;
    };
    if let Err(refusal) = call.check(inst.core.state, inst.interface) {
        inst.log.error(format_args!("{refusal}"));
        return Status::Error;
    }
    let fault = match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(Ok(status)) => return status,
        Ok(Err(fault)) => fault,
        Err(payload) => Fault(format!(
            "internal error (panic): {}",
            panic_message(&*payload)
        )),
    };
    inst.log.error(format_args!("{}: {fault}", call.name));
    inst.core.state = State::Error;
    Status::Error
}

fn null(arg: &str) -> Fault {
    Fault(format!("{arg} is NULL"))
}

fn n_states<M: Model>() -> usize {
    match M::KIND {
        Kind::Continuous { n_states } => n_states,
        Kind::Sampled => 0,
    }
}

fn check_nx<M: Model>(nx: usize) -> Result<(), Fault> {
    let n = n_states::<M>();
    if nx == n {
        Ok(())
    } else {
        Err(Fault(format!(
            "nx = {nx}, but the model has {n} continuous states"
        )))
    }
}

// ---------------------------------------------------------------------------
// Inquire version numbers, logging
// ---------------------------------------------------------------------------

pub fn get_types_platform() -> *const c_char {
    ffi::FMI2_TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> *const c_char {
    ffi::FMI2_VERSION.as_ptr()
}

pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::SET_DEBUG_LOGGING,
        |inst| {
            // SAFETY: the host passes n_categories strings.
            let list = unsafe { ffi::slice(categories, n_categories) }
                .ok_or_else(|| null("categories[]"))?;
            let mut names = Vec::with_capacity(list.len());
            for (i, &p) in list.iter().enumerate() {
                // SAFETY: each entry is a NUL-terminated string or NULL.
                let s =
                    unsafe { ffi::c_str(p) }.ok_or_else(|| null(&format!("categories[{i}]")))?;
                names.push(
                    s.to_str()
                        .map_err(|_| Fault(format!("categories[{i}] is not UTF-8")))?,
                );
            }
            inst.log
                .set_debug_logging(logging_on != FMI2_FALSE, names.into_iter())?;
            Ok(Status::Ok)
        },
    )
}

// ---------------------------------------------------------------------------
// Creation and destruction
// ---------------------------------------------------------------------------

/// What a successful `fmi2Instantiate` builds the instance from.
type Built<M> = (M, Interface, Identity);

pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    // SAFETY: NULL or the host's callback struct, valid during the call.
    let Some(functions) = (unsafe { functions.as_ref() }) else {
        return null_mut();
    };
    // SAFETY: NULL or a NUL-terminated string.
    let name = unsafe { ffi::c_str(instance_name) };
    let log = Logger::new(
        name.map(CString::from).unwrap_or_default(),
        HostLogger::new(functions),
        logging_on != FMI2_FALSE,
    );
    let built = catch_unwind(AssertUnwindSafe(|| -> Result<Built<M>, Fault> {
        if name.is_none_or(|n| n.is_empty()) {
            return Err(Fault("instanceName is NULL or empty".into()));
        }
        let interface = match fmu_type {
            FMI2_MODEL_EXCHANGE => Interface::ModelExchange,
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            t => {
                return Err(Fault(format!(
                    "fmuType {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                )))
            }
        };
        // SAFETY: NULL or a NUL-terminated string.
        let guid = unsafe { ffi::c_str(fmu_guid) }.ok_or_else(|| null("fmuGUID"))?;
        // The identity lives in resources/, so every FMU needs the location.
        // SAFETY: NULL or a NUL-terminated string.
        let loc = unsafe { ffi::c_str(fmu_resource_location) }
            .ok_or_else(|| null("fmuResourceLocation"))?
            .to_str()
            .map_err(|_| Fault("fmuResourceLocation is not UTF-8".into()))?;
        let dir = uri::file_uri_to_path(loc)?;
        uri::check_resources(&dir, M::RESOURCES)?;
        let identity = Identity::read(&dir)?;
        if guid.to_bytes() != identity.guid.as_bytes() {
            return Err(Fault(format!(
                "fmuGUID {:?} does not match this FMU's GUID {:?} in {} (modelDescription.xml and resources/ come from different packagings)",
                guid.to_string_lossy(),
                identity.guid,
                dir.join(identity::FILE).display()
            )));
        }
        let model = M::instantiate(&dir)
            .map_err(|e| Fault(format!("cannot load the model from {}: {e}", dir.display())))?;
        Ok((model, interface, identity))
    }));
    let fault = match built {
        Ok(Ok((model, interface, identity))) => {
            return ffi::into_raw(Box::new(Instance::new(model, interface, log, identity)));
        }
        Ok(Err(fault)) => fault,
        Err(payload) => Fault(format!(
            "internal error (panic): {}",
            panic_message(&*payload)
        )),
    };
    log.error(format_args!("fmi2Instantiate: {fault}"));
    null_mut()
}

pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: module contract: `c` is a live instance of M, freed only here.
    let inst = unsafe { ffi::from_raw::<Instance<M>>(c) };
    // A panicking Drop of the model must not unwind into C; the memory is
    // released either way.
    let _ = catch_unwind(AssertUnwindSafe(move || drop(inst)));
}

// ---------------------------------------------------------------------------
// Initialization, termination, reset
// ---------------------------------------------------------------------------

pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    _stop_time_defined: Fmi2Boolean,
    _stop_time: Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::SETUP_EXPERIMENT,
        |inst| {
            inst.setup_experiment(start_time)?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::ENTER_INITIALIZATION_MODE,
        |inst| {
            inst.enter_initialization();
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::EXIT_INITIALIZATION_MODE,
        |inst| {
            inst.exit_initialization()?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::TERMINATE, |inst| {
        inst.core.state = State::Terminated;
        Ok(Status::Ok)
    })
}

pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::RESET, |inst| {
        inst.reset();
        Ok(Status::Ok)
    })
}

// ---------------------------------------------------------------------------
// Getting and setting values
// ---------------------------------------------------------------------------

/// The `vr[]` and `value[]` arrays of a get call.
unsafe fn get_args<'a, T>(
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
) -> Result<(&'a [u32], &'a mut [T]), Fault> {
    // SAFETY: the host passes nvr value references and nvr values.
    let vrs = unsafe { ffi::slice(vr, nvr) }.ok_or_else(|| null("vr[]"))?;
    // SAFETY: as above.
    let out = unsafe { ffi::slice_mut(value, nvr) }.ok_or_else(|| null("value[]"))?;
    Ok((vrs, out))
}

/// The `vr[]` and `value[]` arrays of a set call.
unsafe fn set_args<'a, T>(
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> Result<(&'a [u32], &'a [T]), Fault> {
    // SAFETY: the host passes nvr value references and nvr values.
    let vrs = unsafe { ffi::slice(vr, nvr) }.ok_or_else(|| null("vr[]"))?;
    // SAFETY: as above.
    let values = unsafe { ffi::slice(value, nvr) }.ok_or_else(|| null("value[]"))?;
    Ok((vrs, values))
}

/// Integer and String: no model has such variables, so any vr is unknown.
fn no_variables(vrs: &[u32], ty: &str) -> Result<Status, Fault> {
    match vrs.first() {
        None => Ok(Status::Ok),
        Some(vr) => Err(Fault(format!(
            "value reference {vr} is not a {ty} variable of this model (it has none)"
        ))),
    }
}

pub unsafe fn get_real<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::GET_REAL, |inst| {
        // SAFETY: module contract.
        let (vrs, out) = unsafe { get_args(vr, nvr, value) }?;
        for (o, &r) in out.iter_mut().zip(vrs) {
            *o = inst.core.model.get_real(r)?;
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn get_integer<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::GET_INTEGER, |_| {
        // SAFETY: module contract.
        let (vrs, _) = unsafe { get_args(vr, nvr, value) }?;
        no_variables(vrs, "Integer")
    })
}

pub unsafe fn get_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::GET_BOOLEAN, |inst| {
        // SAFETY: module contract.
        let (vrs, out) = unsafe { get_args(vr, nvr, value) }?;
        for (o, &r) in out.iter_mut().zip(vrs) {
            *o = Fmi2Boolean::from(inst.core.model.get_boolean(r)?);
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::GET_STRING, |_| {
        // SAFETY: module contract.
        let (vrs, _) = unsafe { get_args(vr, nvr, value) }?;
        no_variables(vrs, "String")
    })
}

/// Every value is checked (known, settable now, finite) before any is
/// applied, so a refused call leaves all previous values in place.
pub unsafe fn set_real<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::SET_REAL, |inst| {
        // SAFETY: module contract.
        let (vrs, vals) = unsafe { set_args(vr, nvr, value) }?;
        let state = inst.core.state;
        for (&r, &v) in vrs.iter().zip(vals) {
            values::check_real(M::VARIABLES, &M::REAL_INDEX, state, r, v)?;
        }
        for (&r, &v) in vrs.iter().zip(vals) {
            inst.core.model.set_real(r, v)?;
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn set_integer<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::SET_INTEGER, |_| {
        // SAFETY: module contract.
        let (vrs, _) = unsafe { set_args(vr, nvr, value) }?;
        no_variables(vrs, "Integer")
    })
}

pub unsafe fn set_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::SET_BOOLEAN, |inst| {
        // SAFETY: module contract.
        let (vrs, vals) = unsafe { set_args(vr, nvr, value) }?;
        let state = inst.core.state;
        for &r in vrs {
            values::check_settable(values::find(M::VARIABLES, VarType::Boolean, r)?, state)?;
        }
        for (&r, &v) in vrs.iter().zip(vals) {
            inst.core.model.set_boolean(r, v != FMI2_FALSE)?;
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::SET_STRING, |_| {
        // SAFETY: module contract.
        let (vrs, _) = unsafe { set_args(vr, nvr, value) }?;
        no_variables(vrs, "String")
    })
}

// ---------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------

/// Store `saved` in the host's `*fmu_state`: a new state for NULL, else
/// into the state already there, which must be one of this instance's
/// (FMI 2.0: a non-NULL `*FMUstate` is a state this FMU returned).
unsafe fn store<M: Model>(
    inst: &mut Instance<M>,
    fmu_state: *mut Fmi2FmuState,
    saved: FmuState<M>,
) -> Result<(), Fault> {
    if fmu_state.is_null() {
        return Err(null("FMUstate"));
    }
    // SAFETY: non-NULL out-pointer from the host.
    let existing = unsafe { *fmu_state };
    if existing.is_null() {
        // SAFETY: non-NULL out-pointer from the host.
        unsafe { *fmu_state = inst.states.insert(saved) };
    } else {
        *inst
            .states
            .get_mut(existing)
            .ok_or_else(|| not_ours(existing))? = saved;
    }
    Ok(())
}

fn not_ours(fmu_state: Fmi2FmuState) -> Fault {
    StateError::NotOurs(format!("{fmu_state:?}")).into()
}

/// This instance's saved state behind a host `fmi2FMUstate`.
fn saved<M: Model>(states: &Saved<M>, fmu_state: Fmi2FmuState) -> Result<&FmuState<M>, Fault> {
    if fmu_state.is_null() {
        return Err(null("FMUstate"));
    }
    states.get(fmu_state).ok_or_else(|| not_ours(fmu_state))
}

pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::GET_FMU_STATE, |inst| {
        let saved = FmuState {
            core: inst.core.clone(),
            interface: inst.interface,
        };
        // SAFETY: module contract.
        unsafe { store(inst, fmu_state, saved) }?;
        Ok(Status::Ok)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, fmu_state: Fmi2FmuState) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::SET_FMU_STATE, |inst| {
        let saved = saved(&inst.states, fmu_state)?;
        if saved.interface != inst.interface {
            return Err(StateError::OtherInterface {
                saved: saved.interface,
                this: inst.interface,
            }
            .into());
        }
        inst.core.clone_from(&saved.core);
        Ok(Status::Ok)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::FREE_FMU_STATE,
        |inst| {
            if fmu_state.is_null() {
                return Err(null("FMUstate"));
            }
            // SAFETY: non-NULL out-pointer from the host.
            let p = unsafe { *fmu_state };
            if !p.is_null() {
                if !inst.states.remove(p) {
                    return Err(not_ours(p));
                }
                // SAFETY: non-NULL out-pointer from the host.
                unsafe { *fmu_state = null_mut() };
            }
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    size: *mut usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::SERIALIZED_FMU_STATE_SIZE,
        |inst| {
            let n = fmustate::serialize(saved(&inst.states, fmu_state)?, &inst.identity).len();
            // SAFETY: NULL or the host's out-pointer.
            if unsafe { ffi::write_out(size, n) } {
                Ok(Status::Ok)
            } else {
                Err(null("size"))
            }
        },
    )
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    serialized_state: *mut Fmi2Byte,
    size: usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::SERIALIZE_FMU_STATE,
        |inst| {
            let bytes = fmustate::serialize(saved(&inst.states, fmu_state)?, &inst.identity);
            if size != bytes.len() {
                return Err(StateError::BufferSize {
                    given: size,
                    needed: bytes.len(),
                }
                .into());
            }
            // SAFETY: the host's buffer holds `size` bytes.
            let out = unsafe { ffi::slice_mut(serialized_state.cast::<u8>(), size) }
                .ok_or_else(|| null("serializedState"))?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    serialized_state: *const Fmi2Byte,
    size: usize,
    fmu_state: *mut Fmi2FmuState,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::DESERIALIZE_FMU_STATE,
        |inst| {
            // SAFETY: the host's buffer holds `size` bytes.
            let bytes = unsafe { ffi::slice(serialized_state.cast::<u8>(), size) }
                .ok_or_else(|| null("serializedState"))?;
            let saved =
                fmustate::deserialize(bytes, &inst.core.model, inst.interface, &inst.identity)?;
            // SAFETY: module contract.
            unsafe { store(inst, fmu_state, saved) }?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_directional_derivative<M: Model>(
    c: Fmi2Component,
    _v_unknown_ref: *const Fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_DIRECTIONAL_DERIVATIVE,
        |_| {
            Err(Fault(
                "not supported (providesDirectionalDerivative = false)".into(),
            ))
        },
    )
}

// ---------------------------------------------------------------------------
// Model Exchange
// ---------------------------------------------------------------------------

pub unsafe fn enter_event_mode<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::ENTER_EVENT_MODE,
        |inst| {
            inst.core.state = State::EventMode;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn new_discrete_states<M: Model>(
    c: Fmi2Component,
    event_info: *mut Fmi2EventInfo,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::NEW_DISCRETE_STATES,
        |inst| {
            // SAFETY: NULL or the host's out-struct.
            let info = unsafe { event_info.as_mut() }.ok_or_else(|| null("eventInfo"))?;
            inst.new_discrete_states(info)
        },
    )
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::ENTER_CONTINUOUS_TIME_MODE,
        |inst| {
            inst.enter_continuous_time()?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::COMPLETED_INTEGRATOR_STEP,
        |_| {
            // SAFETY: NULL or the host's out-pointers.
            let ok = unsafe {
                ffi::write_out(enter_event_mode, FMI2_FALSE)
                    && ffi::write_out(terminate_simulation, FMI2_FALSE)
            };
            if ok {
                Ok(Status::Ok)
            } else {
                Err(null("enterEventMode or terminateSimulation"))
            }
        },
    )
}

pub unsafe fn set_time<M: Model>(c: Fmi2Component, time: Fmi2Real) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::SET_TIME, |inst| {
        inst.set_time(time)?;
        Ok(Status::Ok)
    })
}

pub unsafe fn set_continuous_states<M: Model>(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::SET_CONTINUOUS_STATES,
        |inst| {
            check_nx::<M>(nx)?;
            // SAFETY: the host passes nx states.
            let x = unsafe { ffi::slice(x, nx) }.ok_or_else(|| null("x[]"))?;
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return Err(Fault(format!(
                    "x[{i}] = {} refused: not a finite number",
                    x[i]
                )));
            }
            inst.core.model.set_states(x)?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_derivatives<M: Model>(
    c: Fmi2Component,
    derivatives: *mut Fmi2Real,
    nx: usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_DERIVATIVES,
        |inst| {
            check_nx::<M>(nx)?;
            // SAFETY: the host passes room for nx derivatives.
            let dx =
                unsafe { ffi::slice_mut(derivatives, nx) }.ok_or_else(|| null("derivatives[]"))?;
            inst.core.model.derivatives(dx)?;
            if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
                return Err(Fault(format!(
                    "model derivative {i} is {} (not finite)",
                    dx[i]
                )));
            }
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_event_indicators<M: Model>(
    c: Fmi2Component,
    _event_indicators: *mut Fmi2Real,
    ni: usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_EVENT_INDICATORS,
        |_| {
            if ni == 0 {
                Ok(Status::Ok)
            } else {
                Err(Fault(format!(
                    "ni = {ni}, but the model has no event indicators"
                )))
            }
        },
    )
}

pub unsafe fn get_continuous_states<M: Model>(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_CONTINUOUS_STATES,
        |inst| {
            check_nx::<M>(nx)?;
            // SAFETY: the host passes room for nx states.
            let x = unsafe { ffi::slice_mut(x, nx) }.ok_or_else(|| null("x[]"))?;
            inst.core.model.get_states(x);
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: Fmi2Component,
    x_nominal: *mut Fmi2Real,
    nx: usize,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_NOMINALS_OF_CONTINUOUS_STATES,
        |_| {
            check_nx::<M>(nx)?;
            // SAFETY: the host passes room for nx nominals.
            let x = unsafe { ffi::slice_mut(x_nominal, nx) }.ok_or_else(|| null("x_nominal[]"))?;
            x.fill(1.0);
            Ok(Status::Ok)
        },
    )
}

// ---------------------------------------------------------------------------
// Co-Simulation
// ---------------------------------------------------------------------------

pub unsafe fn set_real_input_derivatives<M: Model>(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::SET_REAL_INPUT_DERIVATIVES,
        |_| {
            Err(Fault(
                "not supported: inputs are held over a step (canInterpolateInputs = false)".into(),
            ))
        },
    )
}

pub unsafe fn get_real_output_derivatives<M: Model>(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_REAL_OUTPUT_DERIVATIVES,
        |_| Err(Fault("not supported (maxOutputDerivativeOrder = 0)".into())),
    )
}

pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::DO_STEP, |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Status {
    // SAFETY: module contract. The state check refuses every call:
    // fmi2DoStep is synchronous, so there is never a step to cancel.
    run(unsafe { instance::<M>(c) }, &calls::CANCEL_STEP, |_| {
        Ok(Status::Error)
    })
}

/// fmi2Discard, with its reason logged, for a status kind this FMU cannot
/// answer, as FMI 2.0 asks: those statuses only exist while an
/// asynchronous step is pending, and fmi2DoStep is synchronous.
fn discard<M: Model>(inst: &Instance<M>, call: &Call, kind: c_int) -> Result<Status, Fault> {
    inst.log.discard(format_args!(
        "{}: status kind {kind} not available (fmi2DoStep is synchronous, no step is ever pending)",
        call.name
    ));
    Ok(Status::Discard)
}

pub unsafe fn get_status<M: Model>(c: Fmi2Component, kind: c_int, _value: *mut Status) -> Status {
    // SAFETY: module contract.
    run(unsafe { instance::<M>(c) }, &calls::GET_STATUS, |inst| {
        discard(inst, &calls::GET_STATUS, kind)
    })
}

pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Real,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_REAL_STATUS,
        |inst| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return discard(inst, &calls::GET_REAL_STATUS, kind);
            }
            // SAFETY: NULL or the host's out-pointer.
            if unsafe { ffi::write_out(value, inst.core.clock.time()) } {
                Ok(Status::Ok)
            } else {
                Err(null("value"))
            }
        },
    )
}

pub unsafe fn get_integer_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut Fmi2Integer,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_INTEGER_STATUS,
        |inst| discard(inst, &calls::GET_INTEGER_STATUS, kind),
    )
}

pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_BOOLEAN_STATUS,
        |inst| {
            if kind != FMI2_TERMINATED {
                return discard(inst, &calls::GET_BOOLEAN_STATUS, kind);
            }
            // The model never asks to end the simulation.
            // SAFETY: NULL or the host's out-pointer.
            if unsafe { ffi::write_out(value, FMI2_FALSE) } {
                Ok(Status::Ok)
            } else {
                Err(null("value"))
            }
        },
    )
}

pub unsafe fn get_string_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut Fmi2String,
) -> Status {
    // SAFETY: module contract.
    run(
        unsafe { instance::<M>(c) },
        &calls::GET_STRING_STATUS,
        |inst| discard(inst, &calls::GET_STRING_STATUS, kind),
    )
}
