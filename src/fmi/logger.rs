//! Messages to the importer's logger, filtered by the categories of `fmi2SetDebugLogging`.

use super::types::*;
use crate::cosim::variables::LogCategory;
use std::ffi::CString;

/// Category of the messages that go with a status (declared in every model description
/// of this library; build.rs does not enforce it, [`Logger::log`] falls back to the first
/// declared category).
pub fn category_for_status(status: fmi2Status) -> &'static str {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => "logEvents",
        fmi2Status::fmi2Warning => "logStatusWarning",
        fmi2Status::fmi2Discard => "logStatusDiscard",
        fmi2Status::fmi2Error => "logStatusError",
        fmi2Status::fmi2Fatal => "logStatusFatal",
    }
}

/// `fmi2SetDebugLogging` named a category the model description does not declare.
/// `Display` gives the message logged.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownLogCategory {
    /// The category asked for.
    pub category: String,
    /// The categories the model declares.
    pub declared: Vec<&'static str>,
}

impl std::fmt::Display for UnknownLogCategory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "unknown log category \"{}\" (declared: {})", self.category, self.declared.join(", "))
    }
}

impl std::error::Error for UnknownLogCategory {}

/// The importer's logger for one instance.
///
/// Policy: messages with `fmi2Error` or `fmi2Fatal` always reach the logger (an importer
/// must learn why a call failed); all others only while debug logging is on and their
/// category is enabled (all categories when `fmi2SetDebugLogging` named none; `logAll`
/// enables all).
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    categories: &'static [LogCategory],
    debug_logging: bool,
    /// `None`: every category.
    enabled: Option<Vec<&'static str>>,
}

// SAFETY: the environment pointer is only handed back to the importer's logger; the FMI
// standard lets the importer call an instance from any thread (one at a time), and the
// logger must then accept that environment from that thread.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(
        callbacks: Option<&fmi2CallbackFunctions>,
        instance_name: &str,
        categories: &'static [LogCategory],
        debug_logging: bool,
    ) -> Logger {
        Logger {
            callback: callbacks.and_then(|c| c.logger),
            environment: callbacks.map_or(std::ptr::null_mut(), |c| c.componentEnvironment),
            instance_name: c_string(instance_name),
            categories,
            debug_logging,
            enabled: None,
        }
    }

    /// A logger that drops everything (while an instance is being rebuilt).
    pub fn silent() -> Logger {
        Logger {
            callback: None,
            environment: std::ptr::null_mut(),
            instance_name: CString::default(),
            categories: &[],
            debug_logging: false,
            enabled: None,
        }
    }

    /// `fmi2SetDebugLogging`: refuses (and changes nothing) when a category is not declared.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), UnknownLogCategory> {
        let mut enabled = Vec::new();
        for category in categories {
            match self.categories.iter().find(|c| c.name == category) {
                Some(c) => enabled.push(c.name),
                None => {
                    let declared = self.categories.iter().map(|c| c.name).collect();
                    return Err(UnknownLogCategory { category: category.clone(), declared });
                }
            }
        }
        self.debug_logging = on;
        self.enabled = if enabled.is_empty() || enabled.contains(&"logAll") { None } else { Some(enabled) };
        Ok(())
    }

    pub fn is_enabled(&self, status: fmi2Status, category: &str) -> bool {
        if self.callback.is_none() {
            return false;
        }
        if status >= fmi2Status::fmi2Error && status != fmi2Status::fmi2Pending {
            return true;
        }
        self.debug_logging && self.enabled.as_ref().is_none_or(|e| e.contains(&category))
    }

    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.is_enabled(status, category) {
            return;
        }
        let Some(callback) = self.callback else { return };
        let category = if self.categories.iter().any(|c| c.name == category) {
            category
        } else {
            self.categories.first().map_or(category, |c| c.name)
        };
        let category = c_string(category);
        let message = c_string(message);
        // SAFETY: the importer promised a logger of this signature; every string is a
        // valid NUL-terminated C string alive for the call, and the format "%s" consumes
        // exactly the one variadic argument given.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }

    /// Messages of this status under its own category ([`category_for_status`]).
    pub fn log_status(&self, status: fmi2Status, message: &str) {
        self.log(status, category_for_status(status), message);
    }

    pub fn calls_enabled(&self) -> bool {
        self.is_enabled(fmi2Status::fmi2OK, "logCalls")
    }
}

/// A C string of `text`, with interior NUL bytes (which C would read as the end) replaced.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).expect("NUL bytes were replaced")
}
