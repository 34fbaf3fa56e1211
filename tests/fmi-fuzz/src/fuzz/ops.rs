//! The 44 calls, each with sane arguments (a normal run) or hostile ones.
//! Every buffer passed is as long as the length passed with it (or NULL):
//! the FMU is tested, not the fuzzer's own memory safety.

use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};

use rand::RngExt;

use super::pick::{self, TS};
use super::{Saved, Slot, World};
use crate::abi::{self, Bool, Component, EventInfo, FmuState, Status, Str};
use crate::fmu::Type;

/// One `fmi2*` function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use Op::*;

/// Every function, in `fmi2Functions.h` order (= [`crate::abi::SYMBOLS`]).
pub const ALL: [Op; 44] = [
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
];

/// The FMU state calls a normal run makes now and then.
pub const STATE_OPS: [Op; 6] = [
    GetFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    SetFmuState,
    FreeFmuState,
];

/// Call `k` of a normal run: initialization, then a repeated step.
pub fn script(interface: c_int, continuous: bool, k: usize) -> Op {
    const INIT: [Op; 4] = [
        SetupExperiment,
        EnterInitializationMode,
        SetReal,
        ExitInitializationMode,
    ];
    const CS: [Op; 3] = [SetReal, DoStep, GetReal];
    const ME_START: [Op; 2] = [NewDiscreteStates, EnterContinuousTimeMode];
    const ME: [Op; 10] = [
        SetTime,
        SetReal,
        GetContinuousStates,
        SetContinuousStates,
        GetDerivatives,
        CompletedIntegratorStep,
        EnterEventMode,
        NewDiscreteStates,
        EnterContinuousTimeMode,
        GetReal,
    ];
    if k < INIT.len() {
        return INIT[k];
    }
    let k = k - INIT.len();
    if interface == abi::CO_SIMULATION {
        return CS[k % CS.len()];
    }
    if k < ME_START.len() {
        return ME_START[k];
    }
    let op = ME[(k - ME_START.len()) % ME.len()];
    if !continuous
        && matches!(
            op,
            GetContinuousStates | SetContinuousStates | GetDerivatives
        )
    {
        GetReal
    } else {
        op
    }
}

/// A pointer to `v`'s data, or NULL when `null`.
fn ptr<T>(v: &[T], null_it: bool) -> *const T {
    if null_it {
        null()
    } else {
        v.as_ptr()
    }
}

fn ptr_mut<T>(v: &mut [T], null_it: bool) -> *mut T {
    if null_it {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

impl World<'_> {
    fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    /// The instance a call goes to: the normal run's, or any (or NULL).
    fn pick_c(&mut self, sane: bool) -> Component {
        let live: Vec<Component> = self
            .slots
            .iter()
            .filter(|s| !s.fatal)
            .map(|s| s.c)
            .collect();
        if live.is_empty() || (!sane && self.chance(0.05)) {
            return null_mut();
        }
        if sane {
            live[0]
        } else {
            live[self.rng.random_range(0..live.len())]
        }
    }

    fn slot(&mut self, c: Component) -> Option<&mut Slot> {
        self.slots.iter_mut().find(|s| s.c == c && !c.is_null())
    }

    fn time_of(&self, c: Component) -> f64 {
        self.slots.iter().find(|s| s.c == c).map_or(0.0, |s| s.t)
    }

    /// An FMU state to pass: one of `c`'s own (sane), else another
    /// instance's, the other FMU's, a freed one, host memory, or NULL.
    fn pick_state(&mut self, c: Component, sane: bool) -> FmuState {
        let own: Vec<FmuState> = self
            .states
            .iter()
            .filter(|s| s.live && s.owner == c)
            .map(|s| s.p)
            .collect();
        if sane && !own.is_empty() {
            return own[self.rng.random_range(0..own.len())];
        }
        match self.rng.random_range(0..10) {
            0 => null_mut(),
            1 => self.junk.as_mut_ptr().cast(),
            2 => self.foreign.map_or(null_mut(), |f| f.state),
            3 | 4 if !self.states.is_empty() => {
                self.states[self.rng.random_range(0..self.states.len())].p
            }
            _ if !own.is_empty() => own[self.rng.random_range(0..own.len())],
            _ => null_mut(),
        }
    }

    fn known_size(&self, p: FmuState) -> Option<usize> {
        self.states
            .iter()
            .find(|s| s.p == p && s.live)
            .and_then(|s| s.size)
    }

    pub(super) fn op(&mut self, op: Op, sane: bool) -> Result<(), String> {
        let api = self.fmu.api;
        match op {
            GetTypesPlatform | GetVersion => {
                let (f, want) = if op == GetVersion {
                    (api.get_version, "2.0")
                } else {
                    (api.get_types_platform, "default")
                };
                self.note(|| format!("{op:?}()"));
                // SAFETY: no arguments.
                let p = unsafe { f() };
                self.count(op);
                // SAFETY: non-NULL pointers are the FMU's static C strings.
                if p.is_null()
                    || unsafe { std::ffi::CStr::from_ptr(p) }.to_bytes() != want.as_bytes()
                {
                    return Err(format!("{op:?} did not return {want:?}"));
                }
            }
            SetDebugLogging => self.set_debug_logging(sane)?,
            Instantiate => self.instantiate(sane)?,
            FreeInstance => self.free_instance(sane),
            SetupExperiment => {
                let c = self.pick_c(sane);
                let start = if sane || self.chance(0.5) {
                    0.0
                } else {
                    pick::real(&mut self.rng)
                };
                let (tol, stop) = (pick::real(&mut self.rng), pick::real(&mut self.rng));
                let (tol_on, stop_on) = (
                    Bool::from(self.chance(0.5)),
                    Bool::from(!sane && self.chance(0.5)),
                );
                self.note(|| format!("fmi2SetupExperiment({c:?}, {tol_on}, {tol:?}, {start:?}, {stop_on}, {stop:?})"));
                // SAFETY: scalar arguments.
                let s = self.checked(op, c, || unsafe {
                    (api.setup_experiment)(c, tol_on, tol, start, stop_on, stop)
                })?;
                if s <= 1 {
                    if let Some(slot) = self.slot(c) {
                        slot.t = start;
                    }
                }
            }
            EnterInitializationMode
            | ExitInitializationMode
            | Terminate
            | Reset
            | EnterEventMode
            | EnterContinuousTimeMode
            | CancelStep => {
                let c = self.pick_c(sane);
                let f = match op {
                    EnterInitializationMode => api.enter_initialization_mode,
                    ExitInitializationMode => api.exit_initialization_mode,
                    Terminate => api.terminate,
                    Reset => api.reset,
                    EnterEventMode => api.enter_event_mode,
                    EnterContinuousTimeMode => api.enter_continuous_time_mode,
                    _ => api.cancel_step,
                };
                self.note(|| format!("{op:?}({c:?})"));
                // SAFETY: a live instance or NULL.
                let s = self.checked(op, c, || unsafe { f(c) })?;
                if op == Reset && s <= 1 {
                    if let Some(slot) = self.slot(c) {
                        (slot.t, slot.script) = (0.0, 0);
                    }
                }
            }
            GetReal | GetInteger | GetBoolean | GetString => self.get_values(op, sane)?,
            SetReal | SetInteger | SetBoolean | SetString => self.set_values(op, sane)?,
            GetFmuState => self.get_fmu_state(sane)?,
            SetFmuState => {
                let c = self.pick_c(sane);
                let p = self.pick_state(c, sane);
                self.note(|| format!("fmi2SetFMUstate({c:?}, {p:?})"));
                // SAFETY: any pointer value: the FMU must check it before use.
                let s = self.checked(op, c, || unsafe { (api.set_fmu_state)(c, p) })?;
                if s <= 1 {
                    self.resync_time(c)?;
                }
            }
            FreeFmuState => self.free_fmu_state(sane)?,
            SerializedFmuStateSize => {
                let c = self.pick_c(sane);
                let p = self.pick_state(c, sane);
                let null_out = !sane && self.chance(0.1);
                let mut size = 0usize;
                self.note(|| {
                    format!("fmi2SerializedFMUstateSize({c:?}, {p:?}, null out = {null_out})")
                });
                let out: *mut usize = if null_out { null_mut() } else { &mut size };
                // SAFETY: `out` is NULL or writable.
                let s = self.checked(op, c, || unsafe {
                    (api.serialized_fmu_state_size)(c, p, out)
                })?;
                if s <= 1 && !null_out {
                    if let Some(saved) = self.states.iter_mut().find(|x| x.p == p && x.live) {
                        saved.size = Some(size);
                    }
                }
            }
            SerializeFmuState => self.serialize(sane)?,
            DeSerializeFmuState => self.deserialize(sane)?,
            GetDirectionalDerivative => {
                let c = self.pick_c(sane);
                let n_all = self.fmu.variables.len();
                let (nu, nk) = (
                    pick::length(&mut self.rng, n_all),
                    pick::length(&mut self.rng, n_all),
                );
                let unknown = pick::vrs(&mut self.rng, self.fmu, Type::Real, nu);
                let known = pick::vrs(&mut self.rng, self.fmu, Type::Real, nk);
                let dv_known: Vec<f64> = (0..nk).map(|_| pick::real(&mut self.rng)).collect();
                let mut dv_unknown = vec![0.0; nu];
                let nulls: [bool; 4] = std::array::from_fn(|_| self.rng.random_bool(0.1));
                self.note(|| format!("fmi2GetDirectionalDerivative({c:?}, {unknown:?}, {known:?}, {dv_known:?}, nulls {nulls:?})"));
                // SAFETY: each array NULL or of its length.
                self.checked(op, c, || unsafe {
                    (api.get_directional_derivative)(
                        c,
                        ptr(&unknown, nulls[0]),
                        nu,
                        ptr(&known, nulls[1]),
                        nk,
                        ptr(&dv_known, nulls[2]),
                        ptr_mut(&mut dv_unknown, nulls[3]),
                    )
                })?;
            }
            NewDiscreteStates => {
                let c = self.pick_c(sane);
                let null_info = !sane && self.chance(0.15);
                let mut info = EventInfo::default();
                let out: *mut EventInfo = if null_info { null_mut() } else { &mut info };
                self.note(|| format!("fmi2NewDiscreteStates({c:?}, null info = {null_info})"));
                // SAFETY: NULL or a writable struct.
                self.checked(op, c, || unsafe { (api.new_discrete_states)(c, out) })?;
            }
            CompletedIntegratorStep => {
                let c = self.pick_c(sane);
                let nulls = [!sane && self.chance(0.15), !sane && self.chance(0.15)];
                let (mut enter, mut stop) = (0 as Bool, 0 as Bool);
                let enter_p: *mut Bool = if nulls[0] { null_mut() } else { &mut enter };
                let stop_p: *mut Bool = if nulls[1] { null_mut() } else { &mut stop };
                let no_prior = Bool::from(self.chance(0.5));
                self.note(|| {
                    format!("fmi2CompletedIntegratorStep({c:?}, {no_prior}, nulls {nulls:?})")
                });
                // SAFETY: NULL or writable out-pointers.
                self.checked(op, c, || unsafe {
                    (api.completed_integrator_step)(c, no_prior, enter_p, stop_p)
                })?;
            }
            SetTime => {
                let c = self.pick_c(sane);
                let t = self.time_of(c);
                let t = if sane {
                    t + TS
                } else {
                    pick::time_near(&mut self.rng, t)
                };
                self.note(|| format!("fmi2SetTime({c:?}, {t:?})"));
                // SAFETY: scalar arguments.
                let s = self.checked(op, c, || unsafe { (api.set_time)(c, t) })?;
                if s <= 1 {
                    if let Some(slot) = self.slot(c) {
                        slot.t = t;
                    }
                }
            }
            SetContinuousStates => {
                let c = self.pick_c(sane);
                let nx = self.fmu.nx;
                let x: Vec<f64> = match self.slot(c) {
                    Some(slot) if sane && slot.x.len() == nx => slot.x.clone(),
                    _ => {
                        let n = self.state_count(sane);
                        (0..n).map(|_| pick::real(&mut self.rng)).collect()
                    }
                };
                let null_x = !sane && self.chance(0.1);
                self.note(|| format!("fmi2SetContinuousStates({c:?}, {x:?}, null = {null_x})"));
                // SAFETY: NULL or x.len() values.
                self.checked(op, c, || unsafe {
                    (api.set_continuous_states)(c, ptr(&x, null_x), x.len())
                })?;
            }
            GetDerivatives
            | GetEventIndicators
            | GetContinuousStates
            | GetNominalsOfContinuousStates => {
                let c = self.pick_c(sane);
                let n = if op == GetEventIndicators && sane {
                    0
                } else {
                    self.state_count(sane)
                };
                let f = match op {
                    GetDerivatives => api.get_derivatives,
                    GetEventIndicators => api.get_event_indicators,
                    GetContinuousStates => api.get_continuous_states,
                    _ => api.get_nominals_of_continuous_states,
                };
                let mut out = vec![0.0; n];
                let null_out = !sane && self.chance(0.1);
                self.note(|| format!("{op:?}({c:?}, n = {n}, null = {null_out})"));
                // SAFETY: NULL or room for n values.
                let s = self.checked(op, c, || unsafe { f(c, ptr_mut(&mut out, null_out), n) })?;
                if op == GetContinuousStates && s <= 1 && !null_out {
                    if let Some(slot) = self.slot(c) {
                        slot.x = out;
                    }
                }
            }
            SetRealInputDerivatives | GetRealOutputDerivatives => {
                let c = self.pick_c(sane);
                let n = pick::length(&mut self.rng, self.fmu.variables.len());
                let vrs = pick::vrs(&mut self.rng, self.fmu, Type::Real, n);
                let order: Vec<c_int> = (0..n).map(|_| self.rng.random_range(-1..=3)).collect();
                let mut values: Vec<f64> = (0..n).map(|_| pick::real(&mut self.rng)).collect();
                let nulls: [bool; 3] = std::array::from_fn(|_| self.rng.random_bool(0.1));
                self.note(|| {
                    format!("{op:?}({c:?}, {vrs:?}, {order:?}, {values:?}, nulls {nulls:?})")
                });
                let (v, o) = (ptr(&vrs, nulls[0]), ptr(&order, nulls[1]));
                if op == SetRealInputDerivatives {
                    let x = ptr(&values, nulls[2]);
                    // SAFETY: each array NULL or of length n.
                    self.checked(op, c, || unsafe {
                        (api.set_real_input_derivatives)(c, v, n, o, x)
                    })?;
                } else {
                    let x = ptr_mut(&mut values, nulls[2]);
                    // SAFETY: each array NULL or of length n.
                    self.checked(op, c, || unsafe {
                        (api.get_real_output_derivatives)(c, v, n, o, x)
                    })?;
                }
            }
            DoStep => {
                let c = self.pick_c(sane);
                let t = self.time_of(c);
                let (t, h) = if sane {
                    (
                        t,
                        if self.chance(0.8) {
                            TS
                        } else {
                            self.rng.random_range(2..=10) as f64 * TS
                        },
                    )
                } else {
                    (pick::time_near(&mut self.rng, t), pick::step(&mut self.rng))
                };
                let no_prior = Bool::from(self.chance(0.5));
                self.note(|| format!("fmi2DoStep({c:?}, {t:?}, {h:?}, {no_prior})"));
                // SAFETY: scalar arguments.
                let s = self.checked(op, c, || unsafe { (api.do_step)(c, t, h, no_prior) })?;
                if s <= 1 {
                    if let Some(slot) = self.slot(c) {
                        slot.t = t + h;
                    }
                }
            }
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                self.get_status(op, sane)?;
            }
        }
        Ok(())
    }

    /// A length for a continuous-state array: the model's, or wrong.
    fn state_count(&mut self, sane: bool) -> usize {
        let nx = self.fmu.nx;
        if sane {
            return nx;
        }
        match self.rng.random_range(0..6) {
            0 => 0,
            1 => nx + 1,
            2 => nx.saturating_sub(1),
            3 => 100,
            _ => nx,
        }
    }

    /// After fmi2SetFMUstate the instance's time is the saved one: ask it.
    fn resync_time(&mut self, c: Component) -> Result<(), String> {
        let Some(slot) = self.slots.iter().find(|s| s.c == c) else {
            return Ok(());
        };
        if slot.interface != abi::CO_SIMULATION {
            return Ok(());
        }
        let mut t = 0.0;
        let api = self.fmu.api;
        self.note(|| format!("fmi2GetRealStatus({c:?}, fmi2LastSuccessfulTime)"));
        // SAFETY: a writable out-pointer.
        let s = self.checked(GetRealStatus, c, || unsafe {
            (api.get_real_status)(c, 2, &mut t)
        })?;
        if s == abi::OK {
            if let Some(slot) = self.slot(c) {
                slot.t = t;
            }
        }
        Ok(())
    }

    fn set_debug_logging(&mut self, sane: bool) -> Result<(), String> {
        const NAMES: [&str; 7] = [
            "logEvents",
            "logStatusWarning",
            "logStatusError",
            "logStatusFatal",
            "logAll",
            "logNonsense",
            "",
        ];
        let c = self.pick_c(sane);
        let n = self.rng.random_range(0..=4);
        let names: Vec<CString> = (0..n)
            .map(|_| {
                CString::new(NAMES[self.rng.random_range(0..if sane { 5 } else { 7 })])
                    .unwrap_or_default()
            })
            .collect();
        let list: Vec<Str> = names
            .iter()
            .map(|s| {
                if !sane && self.rng.random_bool(0.1) {
                    null()
                } else {
                    s.as_ptr()
                }
            })
            .collect();
        let null_list = !sane && n > 0 && self.chance(0.1);
        let on = Bool::from(self.chance(0.7));
        self.note(|| format!("fmi2SetDebugLogging({c:?}, {on}, {names:?}, null entries {:?}, null list {null_list})", list.iter().map(|p| p.is_null()).collect::<Vec<_>>()));
        let api = self.fmu.api;
        // SAFETY: NULL or n strings, each NULL or NUL-terminated.
        let s = self.checked(SetDebugLogging, c, || unsafe {
            (api.set_debug_logging)(c, on, n, ptr(&list, null_list))
        })?;
        let warnings = names.is_empty()
            || names
                .iter()
                .any(|n| matches!(n.to_bytes(), b"logStatusWarning" | b"logAll"));
        if s == abi::OK && warnings {
            if let Some(slot) = self.slot(c) {
                slot.warnings_on = on != 0;
            }
        }
        Ok(())
    }

    fn instantiate(&mut self, sane: bool) -> Result<(), String> {
        let fmu = self.fmu;
        let mut bad = Vec::new();
        let interface = if sane && !self.slots.is_empty() {
            self.slots[0].interface
        } else {
            self.rng.random_range(0..=1)
        };
        let fmu_type = if !sane && self.chance(0.05) {
            bad.push("fmuType");
            [2, -1, 1 << 20][self.rng.random_range(0..3)]
        } else {
            interface
        };
        self.instantiated += 1;
        let name = match (sane, self.rng.random_range(0..20)) {
            (false, 0) => {
                bad.push("instanceName");
                None
            }
            (false, 1) => {
                bad.push("instanceName");
                Some(CString::default())
            }
            _ => Some(CString::new(format!("fuzz{}", self.instantiated)).unwrap_or_default()),
        };
        let guid = match (sane, self.rng.random_range(0..16)) {
            (false, 0) => {
                bad.push("GUID");
                None
            }
            (false, 1) => {
                bad.push("GUID");
                Some("{00000000-0000-0000-0000-000000000000}".to_owned())
            }
            (false, 2) => {
                bad.push("GUID");
                Some(fmu.guid.to_uppercase().replace(['{', '}'], "") + " ")
            }
            _ => Some(fmu.guid.clone()),
        };
        let uri = match (sane, self.rng.random_range(0..24)) {
            (false, 0) => None,
            (false, 1) => Some("http://example.com/resources".to_owned()),
            (false, 2) => Some("file://otherhost/tmp/resources".to_owned()),
            (false, 3) => Some("resources".to_owned()),
            (false, 4) => Some("file:///tmp/bad%zzescape".to_owned()),
            (false, 5) => Some("file:///nonexistent/fmi-fuzz/resources".to_owned()),
            (false, 6) => Some(String::new()),
            (false, 7) => Some(fmu.resource_uri.replace("resources", "binaries")),
            _ => Some(fmu.resource_uri.clone()),
        };
        if uri.as_ref().is_none_or(|u| u != &fmu.resource_uri) {
            bad.push("fmuResourceLocation");
        }
        let callbacks_null = !sane && self.chance(0.03);
        let logger_null = !sane && self.chance(0.03);
        let memory = self.chance(0.5);
        let logging_on = Bool::from(self.chance(0.5));
        let mut callbacks = Box::new(self.host.callbacks(memory));
        if logger_null {
            callbacks.logger = None;
        }
        if callbacks_null {
            bad.push("functions");
        }
        let guid_c = guid.map(|g| CString::new(g).unwrap_or_default());
        let uri_c = uri.map(|u| CString::new(u).unwrap_or_default());
        let name_p = name.as_ref().map_or(null(), |n| n.as_ptr());
        let guid_p = guid_c.as_ref().map_or(null(), |g| g.as_ptr());
        let uri_p = uri_c.as_ref().map_or(null(), |u| u.as_ptr());
        let cb_p: *const abi::CallbackFunctions = if callbacks_null { null() } else { &*callbacks };
        self.note(|| {
            format!("fmi2Instantiate({name:?}, {fmu_type}, {guid_c:?}, {uri_c:?}, functions null = {callbacks_null}, logger null = {logger_null}, memory = {memory}, loggingOn = {logging_on})")
        });
        let api = fmu.api;
        let before = self.host.messages();
        // SAFETY: every string NULL or NUL-terminated; the callbacks (if
        // any) live in the slot as long as the instance.
        let c = unsafe { (api.instantiate)(name_p, fmu_type, guid_p, uri_p, cb_p, 0, logging_on) };
        self.count(Instantiate);
        let logged = self.host.messages() - before;
        self.note(|| format!("    -> {c:?}, {logged} message(s)"));
        if c.is_null() {
            if bad.is_empty() {
                return Err(format!(
                    "fmi2Instantiate with good arguments gave NULL: {}",
                    self.host.last_message()
                ));
            }
            if !callbacks_null && !logger_null {
                if logged == 0 {
                    return Err(format!(
                        "fmi2Instantiate refused ({bad:?}) without a log message"
                    ));
                }
                self.totals.instantiations_refused += 1;
            }
            return Ok(());
        }
        if !bad.is_empty() {
            // SAFETY: the instance just returned.
            unsafe { (api.free_instance)(c) };
            return Err(format!("fmi2Instantiate accepted a bad {bad:?}"));
        }
        self.totals.instances += 1;
        self.slots.push(Slot {
            c,
            interface,
            t: 0.0,
            script: 0,
            logs: !logger_null,
            warnings_on: logging_on != 0,
            errored: false,
            fatal: false,
            x: Vec::new(),
            _callbacks: callbacks,
            _name: name.unwrap_or_default(),
        });
        Ok(())
    }

    fn free_instance(&mut self, sane: bool) {
        let c = if self.slots.is_empty() || (!sane && self.chance(0.1)) {
            null_mut()
        } else {
            self.slots[self.rng.random_range(0..self.slots.len())].c
        };
        self.note(|| format!("fmi2FreeInstance({c:?})"));
        let api = self.fmu.api;
        // SAFETY: a live instance or NULL, never used again.
        unsafe { (api.free_instance)(c) };
        self.count(FreeInstance);
        self.slots.retain(|s| s.c != c);
        for s in self.states.iter_mut().filter(|s| s.owner == c) {
            s.live = false;
        }
    }

    fn get_values(&mut self, op: Op, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let ty = match op {
            GetReal => Type::Real,
            GetInteger => Type::Integer,
            GetBoolean => Type::Boolean,
            _ => Type::String,
        };
        let vrs = if sane && op == GetReal {
            self.fmu.real_outputs()
        } else {
            let n = pick::length(&mut self.rng, self.fmu.variables.len());
            pick::vrs(&mut self.rng, self.fmu, ty, n)
        };
        let n = vrs.len();
        let nulls = [!sane && self.chance(0.08), !sane && self.chance(0.08)];
        self.note(|| format!("{op:?}({c:?}, {vrs:?}, nulls {nulls:?})"));
        let api = self.fmu.api;
        let v = ptr(&vrs, nulls[0]);
        match op {
            GetReal => {
                let mut out = vec![0.0f64; n];
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.get_real)(c, v, n, ptr_mut(&mut out, nulls[1]))
                })?;
            }
            GetInteger => {
                let mut out = vec![0 as c_int; n];
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.get_integer)(c, v, n, ptr_mut(&mut out, nulls[1]))
                })?;
            }
            GetBoolean => {
                let mut out = vec![0 as Bool; n];
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.get_boolean)(c, v, n, ptr_mut(&mut out, nulls[1]))
                })?;
            }
            _ => {
                let mut out: Vec<Str> = vec![null(); n];
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.get_string)(c, v, n, ptr_mut(&mut out, nulls[1]))
                })?;
            }
        }
        Ok(())
    }

    fn set_values(&mut self, op: Op, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let ty = match op {
            SetReal => Type::Real,
            SetInteger => Type::Integer,
            SetBoolean => Type::Boolean,
            _ => Type::String,
        };
        let vrs = if sane && op == SetReal {
            self.fmu.real_inputs()
        } else {
            let n = pick::length(&mut self.rng, self.fmu.variables.len());
            pick::vrs(&mut self.rng, self.fmu, ty, n)
        };
        let n = vrs.len();
        let nulls = [!sane && self.chance(0.08), !sane && self.chance(0.08)];
        let api = self.fmu.api;
        let v = ptr(&vrs, nulls[0]);
        match op {
            SetReal => {
                let values: Vec<f64> = (0..n)
                    .map(|_| {
                        if sane {
                            pick::input(&mut self.rng)
                        } else {
                            pick::real(&mut self.rng)
                        }
                    })
                    .collect();
                self.note(|| format!("fmi2SetReal({c:?}, {vrs:?}, {values:?}, nulls {nulls:?})"));
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.set_real)(c, v, n, ptr(&values, nulls[1]))
                })?;
            }
            SetInteger => {
                let values: Vec<c_int> = (0..n).map(|_| self.rng.random()).collect();
                self.note(|| {
                    format!("fmi2SetInteger({c:?}, {vrs:?}, {values:?}, nulls {nulls:?})")
                });
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.set_integer)(c, v, n, ptr(&values, nulls[1]))
                })?;
            }
            SetBoolean => {
                let values: Vec<Bool> = (0..n)
                    .map(|_| [0, 1, -7][self.rng.random_range(0..3)])
                    .collect();
                self.note(|| {
                    format!("fmi2SetBoolean({c:?}, {vrs:?}, {values:?}, nulls {nulls:?})")
                });
                // SAFETY: each array NULL or of length n.
                self.checked(op, c, || unsafe {
                    (api.set_boolean)(c, v, n, ptr(&values, nulls[1]))
                })?;
            }
            _ => {
                let strings: Vec<CString> = (0..n)
                    .map(|i| CString::new(format!("s{i}%d%%")).unwrap_or_default())
                    .collect();
                let values: Vec<Str> = strings
                    .iter()
                    .map(|s| {
                        if self.rng.random_bool(0.2) {
                            null()
                        } else {
                            s.as_ptr()
                        }
                    })
                    .collect();
                self.note(|| {
                    format!("fmi2SetString({c:?}, {vrs:?}, {strings:?}, nulls {nulls:?})")
                });
                // SAFETY: each array NULL or of length n, strings NULL or NUL-terminated.
                self.checked(op, c, || unsafe {
                    (api.set_string)(c, v, n, ptr(&values, nulls[1]))
                })?;
            }
        }
        Ok(())
    }

    fn get_fmu_state(&mut self, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let null_out = !sane && self.chance(0.05);
        // *FMUstate: NULL (a new state), or a state to overwrite.
        let mut p: FmuState = if sane || self.chance(0.6) {
            null_mut()
        } else {
            self.pick_state(c, false)
        };
        let given = p;
        self.note(|| {
            format!("fmi2GetFMUstate({c:?}, *FMUstate = {given:?}, null out = {null_out})")
        });
        let out: *mut FmuState = if null_out { null_mut() } else { &mut p };
        let api = self.fmu.api;
        // SAFETY: NULL or a writable out-pointer; *out any pointer value.
        let s = self.checked(GetFmuState, c, || unsafe { (api.get_fmu_state)(c, out) })?;
        if s <= 1 && !null_out && !p.is_null() && !self.states.iter().any(|x| x.p == p && x.live) {
            self.states.push(Saved {
                p,
                owner: c,
                live: true,
                size: None,
            });
        }
        Ok(())
    }

    fn free_fmu_state(&mut self, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let null_out = !sane && self.chance(0.05);
        let mut p = self.pick_state(c, sane);
        let given = p;
        self.note(|| {
            format!("fmi2FreeFMUstate({c:?}, *FMUstate = {given:?}, null out = {null_out})")
        });
        let out: *mut FmuState = if null_out { null_mut() } else { &mut p };
        let api = self.fmu.api;
        // SAFETY: NULL or a writable out-pointer; *out any pointer value.
        let s = self.checked(FreeFmuState, c, || unsafe { (api.free_fmu_state)(c, out) })?;
        if s <= 1 && !null_out && !given.is_null() {
            if !p.is_null() {
                return Err(format!(
                    "fmi2FreeFMUstate answered {s} but left *FMUstate = {p:?}"
                ));
            }
            for x in self.states.iter_mut().filter(|x| x.p == given) {
                x.live = false;
            }
        }
        Ok(())
    }

    fn serialize(&mut self, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let p = self.pick_state(c, sane);
        let size = match self.known_size(p) {
            Some(n) if sane || self.chance(0.6) => n,
            Some(n) => [0, n - 1, n + 1, n * 2][self.rng.random_range(0..4)],
            None => self.rng.random_range(0..256),
        };
        let mut buf = vec![0u8; size];
        let null_buf = !sane && self.chance(0.1);
        self.note(|| {
            format!("fmi2SerializeFMUstate({c:?}, {p:?}, size {size}, null buffer = {null_buf})")
        });
        let out: *mut c_char = ptr_mut(&mut buf, null_buf).cast();
        let api = self.fmu.api;
        // SAFETY: NULL or a buffer of `size` bytes.
        let s = self.checked(SerializeFmuState, c, || unsafe {
            (api.serialize_fmu_state)(c, p, out, size)
        })?;
        if s <= 1 && !null_buf && self.blobs.len() < 8 {
            self.blobs.push(buf);
        }
        Ok(())
    }

    fn deserialize(&mut self, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let intact = (!self.blobs.is_empty())
            .then(|| self.blobs[self.rng.random_range(0..self.blobs.len())].clone());
        let mut null_bytes = false;
        let bytes = match (sane, intact) {
            (true, Some(b)) => b,
            (false, Some(b)) if self.chance(0.3) => b,
            (false, Some(b)) => pick::damage(&mut self.rng, &b),
            _ => match self.rng.random_range(0..4) {
                0 => self.foreign.map(|f| f.blob.clone()).unwrap_or_default(),
                1 => {
                    null_bytes = true;
                    vec![0; 16]
                }
                2 => Vec::new(),
                _ => pick::bytes(&mut self.rng, 64),
            },
        };
        let null_out = !sane && self.chance(0.05);
        let mut p: FmuState = if sane || self.chance(0.7) {
            null_mut()
        } else {
            self.pick_state(c, false)
        };
        let given = p;
        self.note(|| format!("fmi2DeSerializeFMUstate({c:?}, {} bytes (null = {null_bytes}), *FMUstate = {given:?}, null out = {null_out})", bytes.len()));
        let src: *const c_char = ptr(&bytes, null_bytes).cast();
        let out: *mut FmuState = if null_out { null_mut() } else { &mut p };
        let n = bytes.len();
        let api = self.fmu.api;
        // SAFETY: NULL or `n` readable bytes; NULL or a writable out-pointer.
        let s = self.checked(DeSerializeFmuState, c, || unsafe {
            (api.deserialize_fmu_state)(c, src, n, out)
        })?;
        if s <= 1 && !null_out && !p.is_null() && !self.states.iter().any(|x| x.p == p && x.live) {
            self.states.push(Saved {
                p,
                owner: c,
                live: true,
                size: None,
            });
        }
        Ok(())
    }

    fn get_status(&mut self, op: Op, sane: bool) -> Result<(), String> {
        let c = self.pick_c(sane);
        let kind: c_int = self.rng.random_range(-1..=4);
        let null_out = !sane && self.chance(0.1);
        self.note(|| format!("{op:?}({c:?}, kind {kind}, null out = {null_out})"));
        let api = self.fmu.api;
        match op {
            GetStatus => {
                let mut v: Status = 0;
                let out: *mut Status = if null_out { null_mut() } else { &mut v };
                // SAFETY: NULL or a writable out-pointer.
                self.checked(op, c, || unsafe { (api.get_status)(c, kind, out) })?;
            }
            GetRealStatus => {
                let mut v = 0.0;
                let out: *mut f64 = if null_out { null_mut() } else { &mut v };
                // SAFETY: NULL or a writable out-pointer.
                self.checked(op, c, || unsafe { (api.get_real_status)(c, kind, out) })?;
            }
            GetIntegerStatus => {
                let mut v: c_int = 0;
                let out: *mut c_int = if null_out { null_mut() } else { &mut v };
                // SAFETY: NULL or a writable out-pointer.
                self.checked(op, c, || unsafe { (api.get_integer_status)(c, kind, out) })?;
            }
            GetBooleanStatus => {
                let mut v: Bool = 0;
                let out: *mut Bool = if null_out { null_mut() } else { &mut v };
                // SAFETY: NULL or a writable out-pointer.
                self.checked(op, c, || unsafe { (api.get_boolean_status)(c, kind, out) })?;
            }
            _ => {
                let mut v: Str = null();
                let out: *mut Str = if null_out { null_mut() } else { &mut v };
                // SAFETY: NULL or a writable out-pointer.
                self.checked(op, c, || unsafe { (api.get_string_status)(c, kind, out) })?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fuzzer_knows_all_44_functions_in_header_order() {
        assert_eq!(ALL.len(), abi::SYMBOLS.len());
        for (op, symbol) in ALL.iter().zip(abi::SYMBOLS) {
            let name = format!("fmi2{op:?}").to_lowercase();
            assert_eq!(name, symbol.to_lowercase(), "{op:?}");
        }
        assert!(ALL.iter().enumerate().all(|(i, &op)| op as usize == i));
    }
}
