//! FMU state calls: the instance's own states, others' and stale ones,
//! intact and damaged serialized states.

use std::ffi::c_char;
use std::ptr::null_mut;

use rand::RngExt;

use super::ops::{ptr, ptr_mut, Op::*};
use super::pick;
use super::{Saved, World};
use crate::abi::{self, Component, FmuState};

impl World<'_> {
    /// An FMU state to pass: one of `c`'s own (sane), else another
    /// instance's, the other FMU's, a freed one, host memory, or NULL.
    pub(super) fn pick_state(&mut self, c: Component, sane: bool) -> FmuState {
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

    pub(super) fn known_size(&self, p: FmuState) -> Option<usize> {
        self.states
            .iter()
            .find(|s| s.p == p && s.live)
            .and_then(|s| s.size)
    }

    /// After fmi2SetFMUstate the instance's time is the saved one: ask it.
    pub(super) fn resync_time(&mut self, c: Component) -> Result<(), String> {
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

    pub(super) fn get_fmu_state(&mut self, sane: bool) -> Result<(), String> {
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

    pub(super) fn free_fmu_state(&mut self, sane: bool) -> Result<(), String> {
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

    pub(super) fn serialize(&mut self, sane: bool) -> Result<(), String> {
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

    pub(super) fn deserialize(&mut self, sane: bool) -> Result<(), String> {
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
    /// fmi2SetFMUstate, then the host asks the instance for its time.
    pub(super) fn set_fmu_state(&mut self, sane: bool) -> Result<(), String> {
        let api = self.fmu.api;
        let c = self.pick_c(sane);
        let p = self.pick_state(c, sane);
        self.note(|| format!("fmi2SetFMUstate({c:?}, {p:?})"));
        // SAFETY: any pointer value: the FMU must check it before use.
        let s = self.checked(SetFmuState, c, || unsafe { (api.set_fmu_state)(c, p) })?;
        if s <= 1 {
            self.resync_time(c)?;
        }
        Ok(())
    }

    /// fmi2SerializedFMUstateSize; the size is kept for a later serialize.
    pub(super) fn serialized_size(&mut self, sane: bool) -> Result<(), String> {
        let api = self.fmu.api;
        let c = self.pick_c(sane);
        let p = self.pick_state(c, sane);
        let null_out = !sane && self.chance(0.1);
        let mut size = 0usize;
        self.note(|| format!("fmi2SerializedFMUstateSize({c:?}, {p:?}, null out = {null_out})"));
        let out: *mut usize = if null_out { null_mut() } else { &mut size };
        // SAFETY: `out` is NULL or writable.
        let s = self.checked(SerializedFmuStateSize, c, || unsafe {
            (api.serialized_fmu_state_size)(c, p, out)
        })?;
        if s <= 1 && !null_out {
            if let Some(saved) = self.states.iter_mut().find(|x| x.p == p && x.live) {
                saved.size = Some(size);
            }
        }
        Ok(())
    }
}
