//! Logging through the host's callback. Only the standard categories of
//! FMI 2.0 are used (the packager writes [`CATEGORIES`] into
//! `<LogCategories>`). Errors are always reported, as FMI asks for every
//! fmi2Error and fmi2Discard; events and warnings only when the host switched their
//! category on, and then nothing is formatted unless it will be sent.

use std::ffi::{CStr, CString};
use std::fmt;

use super::ffi::{HostLogger, Status};

/// One log category: name and description, as written into the XML.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Category {
    pub name: &'static str,
    pub description: &'static str,
    bit: u8,
    c_name: &'static CStr,
}

pub const LOG_EVENTS: Category = Category {
    name: "logEvents",
    description: "Model Exchange time events (sample instants)",
    bit: 1 << 0,
    c_name: c"logEvents",
};
pub const LOG_STATUS_WARNING: Category = Category {
    name: "logStatusWarning",
    description: "Warnings, e.g. an input outside the model's validated envelope",
    bit: 1 << 1,
    c_name: c"logStatusWarning",
};
pub const LOG_STATUS_DISCARD: Category = Category {
    name: "logStatusDiscard",
    description: "Discarded calls, e.g. a status inquiry with no step pending (always logged)",
    bit: 1 << 4,
    c_name: c"logStatusDiscard",
};
pub const LOG_STATUS_ERROR: Category = Category {
    name: "logStatusError",
    description: "Errors: illegal calls, refused inputs, failed steps (always logged)",
    bit: 1 << 2,
    c_name: c"logStatusError",
};
pub const LOG_STATUS_FATAL: Category = Category {
    name: "logStatusFatal",
    description: "Fatal errors (always logged)",
    bit: 1 << 3,
    c_name: c"logStatusFatal",
};
pub const LOG_ALL: Category = Category {
    name: "logAll",
    description: "All of the above",
    bit: 0b1_1111,
    c_name: c"logAll",
};

/// The categories this FMU logs, in XML order.
pub const CATEGORIES: [Category; 6] = [
    LOG_EVENTS,
    LOG_STATUS_WARNING,
    LOG_STATUS_DISCARD,
    LOG_STATUS_ERROR,
    LOG_STATUS_FATAL,
    LOG_ALL,
];

/// A category name the FMU does not declare (from `fmi2SetDebugLogging`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownCategory(pub String);

/// The per-instance logger.
pub struct Logger {
    instance_name: CString,
    host: HostLogger,
    /// Categories switched on (bits of [`Category`]).
    enabled: u8,
}

impl Logger {
    pub fn new(instance_name: CString, host: HostLogger, logging_on: bool) -> Self {
        Self {
            instance_name,
            host,
            enabled: if logging_on { LOG_ALL.bit } else { 0 },
        }
    }

    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled & category.bit != 0
    }

    /// `fmi2SetDebugLogging`: no categories = all of them. Every name is
    /// checked before any is applied.
    pub fn set_debug_logging<'a>(
        &mut self,
        on: bool,
        categories: impl Iterator<Item = &'a str>,
    ) -> Result<(), UnknownCategory> {
        let mut bits = 0;
        let mut any = false;
        for name in categories {
            any = true;
            bits |= CATEGORIES
                .iter()
                .find(|c| c.name == name)
                .ok_or_else(|| UnknownCategory(name.to_owned()))?
                .bit;
        }
        if !any {
            bits = LOG_ALL.bit;
        }
        if on {
            self.enabled |= bits;
        } else {
            self.enabled &= !bits;
        }
        Ok(())
    }

    /// Log an error (always sent).
    pub fn error(&self, message: fmt::Arguments<'_>) {
        self.send(Status::Error, LOG_STATUS_ERROR, message);
    }

    /// Log why a call answers fmi2Discard (always sent, like errors: the
    /// host gets a non-OK status and must be able to see why).
    pub fn discard(&self, message: fmt::Arguments<'_>) {
        self.send(Status::Discard, LOG_STATUS_DISCARD, message);
    }

    /// Log a warning if `logStatusWarning` is on.
    pub fn warning(&self, message: fmt::Arguments<'_>) {
        if self.is_enabled(LOG_STATUS_WARNING) {
            self.send(Status::Warning, LOG_STATUS_WARNING, message);
        }
    }

    /// Log an event if `logEvents` is on.
    pub fn event(&self, message: fmt::Arguments<'_>) {
        if self.is_enabled(LOG_EVENTS) {
            self.send(Status::Ok, LOG_EVENTS, message);
        }
    }

    fn send(&self, status: Status, category: Category, message: fmt::Arguments<'_>) {
        let text = escape_percent(&message.to_string());
        self.host
            .call(&self.instance_name, status, category.c_name, &text);
    }
}

/// The host treats the message as a printf format: write `%` as `%%` and
/// drop interior NULs, so any text arrives as written.
pub fn escape_percent(text: &str) -> CString {
    let mut bytes = Vec::with_capacity(text.len() + 8);
    for &b in text.as_bytes() {
        match b {
            0 => {}
            b'%' => bytes.extend_from_slice(b"%%"),
            _ => bytes.push(b),
        }
    }
    CString::new(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_is_escaped_and_nul_dropped() {
        assert_eq!(escape_percent("100% of u\0").as_bytes(), b"100%% of u");
    }

    fn silent() -> Logger {
        let callbacks = crate::fmi::ffi::Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        Logger::new(c"i".into(), HostLogger::new(&callbacks), false)
    }

    #[test]
    fn no_categories_switch_all_and_named_ones_switch_only_themselves() {
        let mut log = silent();
        assert!(!log.is_enabled(LOG_EVENTS));
        log.set_debug_logging(true, [].into_iter()).unwrap();
        assert!(log.is_enabled(LOG_EVENTS) && log.is_enabled(LOG_STATUS_WARNING));
        log.set_debug_logging(false, ["logEvents"].into_iter())
            .unwrap();
        assert!(!log.is_enabled(LOG_EVENTS) && log.is_enabled(LOG_STATUS_WARNING));
        assert_eq!(
            log.set_debug_logging(true, ["logEvents", "logNonsense"].into_iter()),
            Err(UnknownCategory("logNonsense".into()))
        );
        assert!(!log.is_enabled(LOG_EVENTS), "nothing applied on error");
    }
}
