//! The 44 calls, each with sane arguments (a normal run) or hostile ones:
//! the list, the normal run, and the dispatch with the short calls here;
//! `instances`, `values` and `states` hold the longer ones. Every buffer
//! passed is as long as the length passed with it (or NULL): the FMU is
//! tested, not the fuzzer's own memory safety.

use std::ffi::c_int;
use std::ptr::{null, null_mut};

use rand::RngExt;

use super::pick::{self, TS};
use super::{Slot, World};
use crate::abi::{self, Bool, Component, EventInfo};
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
pub(super) fn ptr<T>(v: &[T], null_it: bool) -> *const T {
    if null_it {
        null()
    } else {
        v.as_ptr()
    }
}

pub(super) fn ptr_mut<T>(v: &mut [T], null_it: bool) -> *mut T {
    if null_it {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

impl World<'_> {
    pub(super) fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    /// The instance a call goes to: the normal run's, or any (or NULL).
    pub(super) fn pick_c(&mut self, sane: bool) -> Component {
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

    pub(super) fn slot(&mut self, c: Component) -> Option<&mut Slot> {
        self.slots.iter_mut().find(|s| s.c == c && !c.is_null())
    }

    pub(super) fn time_of(&self, c: Component) -> f64 {
        self.slots.iter().find(|s| s.c == c).map_or(0.0, |s| s.t)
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
            SetFmuState => self.set_fmu_state(sane)?,
            FreeFmuState => self.free_fmu_state(sane)?,
            SerializedFmuStateSize => self.serialized_size(sane)?,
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
    pub(super) fn state_count(&mut self, sane: bool) -> usize {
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
