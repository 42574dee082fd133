//! Logging through the importer's logger only. The instance name and the callback are copied at
//! instantiation; messages are formatted in Rust and passed to an FMI 2.0 logger as `"%s"` plus
//! the text, to an FMI 3.0 one (fmi3LogMessageCallback, which takes no instance name and no
//! format) as the text.

use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use libc::{c_char, c_int, c_void};
use std::ffi::CString;

/// FMI 3.0's fmi3LogMessageCallback: `(instanceEnvironment, status, category, message)`; the
/// status is fmi3Status, whose values are fmi2Status's without fmi2Pending.
pub type Fmi3LogMessage =
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// The importer's callback, as the standard of its instance calls it.
#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(Fmi3LogMessage),
}

/// The category that enables every other one.
const ALL: &str = "logAll";

/// A copy of what the importer gave us for logging.
pub struct Logger {
    callback: Sink,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Debug logging switched on by fmi2Instantiate(loggingOn) / fmi2SetDebugLogging.
    pub debug_on: bool,
    /// The log categories of modelDescription.xml `<LogCategories>`.
    categories: &'static [&'static str],
    /// Per category (same order as `categories`) whether it is enabled.
    pub enabled: Vec<bool>,
}

// The environment pointer is the importer's opaque handle; we only pass it back to its logger.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        name: &str,
        categories: &'static [&'static str],
    ) -> Self {
        Self::with(Sink::Fmi2(callback), env, name, categories)
    }

    /// A logger calling an FMI 3.0 importer's fmi3LogMessageCallback.
    pub fn fmi3(
        callback: Fmi3LogMessage,
        env: *mut c_void,
        name: &str,
        categories: &'static [&'static str],
    ) -> Self {
        Self::with(Sink::Fmi3(callback), env, name, categories)
    }

    fn with(
        callback: Sink,
        env: fmi2ComponentEnvironment,
        name: &str,
        categories: &'static [&'static str],
    ) -> Self {
        Logger {
            callback,
            env,
            instance_name: to_cstring(name),
            debug_on: false,
            categories,
            enabled: vec![true; categories.len()],
        }
    }

    /// A logger that drops everything (the importer gave none).
    pub fn none(name: &str, categories: &'static [&'static str]) -> Self {
        Self::new(None, std::ptr::null_mut(), name, categories)
    }

    /// Enables debug logging (`on`) for the named categories (all of them when `names` is
    /// empty), or says which name is not a category.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        let mut enabled = vec![names.is_empty(); self.categories.len()];
        for c in names {
            match self.categories.iter().position(|k| k == c) {
                Some(i) => enabled[i] = true,
                None => return Err(format!("unknown log category {c:?}")),
            }
        }
        self.debug_on = on;
        self.enabled = enabled;
        Ok(())
    }

    /// Errors and fatal messages are always passed on; warnings too; events only with debug
    /// logging on and their category enabled.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if matches!(self.callback, Sink::Fmi2(None) | Sink::Fmi3(None)) {
            return;
        }
        let important = status >= fmi2Status::fmi2Warning;
        let on = |name: &str| {
            self.categories
                .iter()
                .position(|c| *c == name)
                .map(|i| self.enabled[i])
        };
        let cat_on = on(category).is_none_or(|c| c || on(ALL) == Some(true));
        if !(important || self.debug_on && cat_on) {
            return;
        }
        let cat = to_cstring(category);
        let msg = to_cstring(message);
        let fmt = c"%s";
        // SAFETY: the importer promised a valid logger; all strings are NUL-terminated and live
        // for the duration of the call.
        match self.callback {
            Sink::Fmi2(Some(cb)) => unsafe {
                cb(
                    self.env,
                    self.instance_name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    fmt.as_ptr(),
                    msg.as_ptr(),
                );
            },
            Sink::Fmi3(Some(cb)) => unsafe {
                // fmi3Status has no fmi2Pending, which no function of ours returns.
                let s = (status as c_int).min(fmi2Status::fmi2Fatal as c_int);
                cb(self.env, s, cat.as_ptr(), msg.as_ptr());
            },
            _ => {}
        }
    }

    pub fn error(&self, message: &str) {
        self.log(fmi2Status::fmi2Error, "logStatusError", message);
    }

    pub fn warning(&self, message: &str) {
        self.log(fmi2Status::fmi2Warning, "logWarning", message);
    }

    pub fn event(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, "logEvents", message);
    }
}

/// CString from Rust text, with interior NULs replaced so nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}
