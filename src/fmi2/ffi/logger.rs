//! The master's logger as the instance's `Host`.
//!
//! The logger is C-variadic; the message always travels as the single argument of a `"%s"`
//! format, so a `%` in a variable name or value cannot make the host read garbage varargs. The
//! first argument is the master's `componentEnvironment`, as the standard requires.

use super::types::{fmi2CallbackFunctions, fmi2Status};
use crate::fmi2::core::logging::{Category, Host, Status};
use std::ffi::CString;

impl From<Status> for fmi2Status {
    fn from(s: Status) -> fmi2Status {
        match s {
            Status::Ok => fmi2Status::fmi2OK,
            Status::Warning => fmi2Status::fmi2Warning,
            Status::Discard => fmi2Status::fmi2Discard,
            Status::Error => fmi2Status::fmi2Error,
            Status::Fatal => fmi2Status::fmi2Fatal,
        }
    }
}

/// The master's callbacks, copied at fmi2Instantiate (the master may free its struct).
pub struct MasterLogger(pub fmi2CallbackFunctions);

impl Host for MasterLogger {
    fn log(&self, instance_name: &str, status: Status, category: Category, message: &str) {
        let Some(logger) = self.0.logger else {
            return;
        };
        // Interior NULs cannot cross a C string; replace them rather than lose the message.
        let c_string = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
        let (name, category, text) = (
            c_string(instance_name),
            c_string(category.name()),
            c_string(message),
        );
        // SAFETY: the logger is the host's function with the fmi2CallbackLogger signature; all
        // pointers are valid NUL-terminated strings for the duration of the call, and the format
        // "%s" consumes exactly the one string argument passed.
        unsafe {
            logger(
                self.0.componentEnvironment,
                name.as_ptr(),
                fmi2Status::from(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}
