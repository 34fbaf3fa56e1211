//! Instantiation with good and bad arguments, freeing, debug logging.

use std::ffi::CString;
use std::ptr::{null, null_mut};

use rand::RngExt;

use super::ops::{ptr, Op::*};
use super::{Slot, World};
use crate::abi::{self, Bool, Str};

impl World<'_> {
    pub(super) fn set_debug_logging(&mut self, sane: bool) -> Result<(), String> {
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

    pub(super) fn instantiate(&mut self, sane: bool) -> Result<(), String> {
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

    pub(super) fn free_instance(&mut self, sane: bool) {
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
}
