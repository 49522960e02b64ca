//! Messages to the master through its logger callback, by category.
//!
//! The logger is C-variadic; the message always travels as the single argument of a `"%s"`
//! format, so a `%` in a variable name or value cannot make the host read garbage varargs. The
//! first argument is the master's `componentEnvironment`, as the standard requires.

use super::types::{fmi2CallbackFunctions, fmi2Status};
use std::ffi::CString;

/// Log categories (declared in `<LogCategories>`, switched by fmi2SetDebugLogging).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Warning,
    Discard,
    Error,
    Fatal,
    Calls,
}

pub const CATEGORIES: [Category; 5] = [
    Category::Warning,
    Category::Discard,
    Category::Error,
    Category::Fatal,
    Category::Calls,
];

impl Category {
    pub fn name(self) -> &'static str {
        match self {
            Category::Warning => "logStatusWarning",
            Category::Discard => "logStatusDiscard",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
            Category::Calls => "logCalls",
        }
    }

    fn c_name(self) -> &'static std::ffi::CStr {
        match self {
            Category::Warning => c"logStatusWarning",
            Category::Discard => c"logStatusDiscard",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::Warning => "Warnings. Always on.",
            Category::Discard => {
                "Discarded steps and unavailable statuses: the response diverged, an output went non-finite or \
                 the free speed ran away; says when. Always on."
            }
            Category::Error => {
                "Errors: illegal call sequences, values outside their range, unknown value references, \
                 corrupted FMU states, unsupported functions. Always on."
            }
            Category::Fatal => {
                "Fatal errors (an internal panic); the instance is unusable. Always on."
            }
            Category::Calls => "One line per fmi2 function call with its arguments (verbose).",
        }
    }

    pub fn parse(name: &str) -> Option<Category> {
        CATEGORIES.into_iter().find(|c| c.name() == name)
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// Which categories reach the master.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Switches(u8);

impl Switches {
    /// Errors always; warnings and discards with loggingOn; calls only on request.
    pub fn initial(logging_on: bool) -> Switches {
        let mut s = Switches(Category::Error.bit() | Category::Fatal.bit());
        if logging_on {
            s.0 |= Category::Warning.bit() | Category::Discard.bit();
        }
        s
    }

    pub fn set(&mut self, c: Category, on: bool) {
        if on {
            self.0 |= c.bit();
        } else {
            self.0 &= !c.bit();
        }
    }

    pub fn set_all(&mut self, on: bool) {
        for c in CATEGORIES {
            self.set(c, on);
        }
    }

    pub fn is_on(&self, c: Category) -> bool {
        self.0 & c.bit() != 0
    }
}

/// Sends one message through the host logger (if the host gave one).
pub fn send(
    callbacks: &fmi2CallbackFunctions,
    instance_name: &CString,
    status: fmi2Status,
    category: Category,
    message: &str,
) {
    let Some(logger) = callbacks.logger else {
        return;
    };
    // Interior NULs cannot cross a C string; replace them rather than lose the message.
    let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
    // SAFETY: the logger is the host's function with the fmi2CallbackLogger signature; all
    // pointers are valid NUL-terminated strings for the duration of the call, and the format
    // "%s" consumes exactly the one string argument passed.
    unsafe {
        logger(
            callbacks.componentEnvironment,
            instance_name.as_ptr(),
            status,
            category.c_name().as_ptr(),
            c"%s".as_ptr(),
            text.as_ptr(),
        );
    }
}
