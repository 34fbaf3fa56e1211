//! Getting and setting values, and the Co-Simulation status inquiries.

use std::ffi::{c_int, CString};
use std::ptr::{null, null_mut};

use rand::RngExt;

use super::ops::{ptr, ptr_mut, Op, Op::*};
use super::pick;
use super::World;
use crate::abi::{Bool, Status, Str};
use crate::fmu::Type;

impl World<'_> {
    pub(super) fn get_values(&mut self, op: Op, sane: bool) -> Result<(), String> {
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

    pub(super) fn set_values(&mut self, op: Op, sane: bool) -> Result<(), String> {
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

    pub(super) fn get_status(&mut self, op: Op, sane: bool) -> Result<(), String> {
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
