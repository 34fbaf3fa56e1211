//! A normal Co-Simulation run through the C ABI, shared by the leak loop
//! and the thread check: instantiate, initialize, step with a varying
//! input, read every Real output.

use std::cell::Cell;
use std::ffi::CString;
use std::ptr::null_mut;

use crate::abi::{self, Component, Status};
use crate::fmu::Fmu;
use crate::host::Host;

/// [s] the communication step: one sample of the FMUs.
pub const TS: f64 = 1e-3;

/// One instance with its host; freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: Component,
    host: Box<Host>,
    /// Calls checked with [`Instance::ok`].
    calls: Cell<u64>,
    _callbacks: Box<abi::CallbackFunctions>,
}

impl<'a> Instance<'a> {
    pub fn new(fmu: &'a Fmu, name: &str, interface: std::ffi::c_int) -> Result<Self, String> {
        let host = Box::<Host>::default();
        let callbacks = Box::new(host.callbacks(false));
        let cstr = |s: &str| CString::new(s).map_err(|e| e.to_string());
        let (name, guid, uri) = (cstr(name)?, cstr(&fmu.guid)?, cstr(&fmu.resource_uri)?);
        // SAFETY: NUL-terminated strings; callbacks live as long as the instance.
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                interface,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(format!(
                "{}: fmi2Instantiate: {}",
                fmu.identifier,
                host.last_message()
            ));
        }
        Ok(Instance {
            fmu,
            c,
            host,
            calls: Cell::new(0),
            _callbacks: callbacks,
        })
    }

    /// Fail unless `status` is OK or Warning.
    pub fn ok(&self, call: &str, status: Status) -> Result<(), String> {
        self.calls.set(self.calls.get() + 1);
        if status <= 1 {
            Ok(())
        } else {
            Err(format!(
                "{}: {call} returned {status}: {}",
                self.fmu.identifier,
                self.host.last_message()
            ))
        }
    }

    /// Calls made: those checked, plus fmi2Instantiate and fmi2FreeInstance.
    pub fn calls(&self) -> u64 {
        self.calls.get() + 2
    }

    pub fn initialize(&self) -> Result<(), String> {
        let api = self.fmu.api;
        // SAFETY: a live instance.
        unsafe {
            self.ok(
                "fmi2SetupExperiment",
                (api.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0),
            )?;
            self.ok(
                "fmi2EnterInitializationMode",
                (api.enter_initialization_mode)(self.c),
            )?;
            self.ok(
                "fmi2ExitInitializationMode",
                (api.exit_initialization_mode)(self.c),
            )
        }
    }

    pub fn set_inputs(&self, k: u64) -> Result<(), String> {
        let vrs = self.fmu.real_inputs();
        let u = stimulus(vrs.len(), k);
        // SAFETY: a live instance; arrays of equal length.
        self.ok("fmi2SetReal", unsafe {
            (self.fmu.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), u.as_ptr())
        })
    }

    pub fn outputs(&self) -> Result<Vec<f64>, String> {
        let vrs = self.fmu.real_outputs();
        let mut y = vec![0.0; vrs.len()];
        // SAFETY: a live instance; arrays of equal length.
        self.ok("fmi2GetReal", unsafe {
            (self.fmu.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), y.as_mut_ptr())
        })?;
        Ok(y)
    }

    /// Co-Simulation steps `first..first + n` with the stimulus; the bits of
    /// every output after every step.
    pub fn run_cs(&self, first: u64, n: u64) -> Result<Vec<u64>, String> {
        let mut bits = Vec::new();
        for k in first..first + n {
            self.set_inputs(k)?;
            // SAFETY: a live instance.
            self.ok("fmi2DoStep", unsafe {
                (self.fmu.api.do_step)(self.c, k as f64 * TS, TS, 1)
            })?;
            bits.extend(self.outputs()?.into_iter().map(f64::to_bits));
        }
        Ok(bits)
    }

    /// Save, measure, serialize, free, deserialize and restore the FMU state.
    pub fn state_round_trip(&self) -> Result<(), String> {
        let api = self.fmu.api;
        let mut state = null_mut();
        let mut size = 0;
        // SAFETY: a live instance, out-pointers and a buffer of `size` bytes.
        unsafe {
            self.ok("fmi2GetFMUstate", (api.get_fmu_state)(self.c, &mut state))?;
            self.ok(
                "fmi2SerializedFMUstateSize",
                (api.serialized_fmu_state_size)(self.c, state, &mut size),
            )?;
            let mut blob = vec![0u8; size];
            self.ok(
                "fmi2SerializeFMUstate",
                (api.serialize_fmu_state)(self.c, state, blob.as_mut_ptr().cast(), size),
            )?;
            self.ok("fmi2FreeFMUstate", (api.free_fmu_state)(self.c, &mut state))?;
            self.ok(
                "fmi2DeSerializeFMUstate",
                (api.deserialize_fmu_state)(self.c, blob.as_ptr().cast(), size, &mut state),
            )?;
            self.ok("fmi2SetFMUstate", (api.set_fmu_state)(self.c, state))?;
            self.ok("fmi2FreeFMUstate", (api.free_fmu_state)(self.c, &mut state))
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: our live instance, not used after this.
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}

/// Input `j` at tick `k`: two sines per input at distinct frequencies,
/// scaled to a moderate maneuver (hub loads in N and N.m, rack in m).
pub fn stimulus(n: usize, k: u64) -> Vec<f64> {
    const AMPLITUDE: [f64; 7] = [800.0, 1500.0, 1000.0, 50.0, 50.0, 30.0, 0.01];
    let t = k as f64 * TS;
    (0..n)
        .map(|j| {
            let (f1, f2) = (1.3 + 0.7 * j as f64, 7.1 + 1.9 * j as f64);
            let a = AMPLITUDE.get(j).copied().unwrap_or(1.0);
            a * (0.7 * (std::f64::consts::TAU * f1 * t).sin()
                + 0.3 * (std::f64::consts::TAU * f2 * t).sin())
        })
        .collect()
}
