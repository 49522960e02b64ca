//! Log categories as data (declared in `<LogCategories>`, switched by fmi2SetDebugLogging) and
//! the host a message goes to. The C logger behind `Host` lives in `ffi/logger.rs`.

/// How a call ended, as the master reads it (`fmi2Status`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// Where an instance's messages go: the master's logger.
pub trait Host {
    fn log(&self, instance_name: &str, status: Status, category: Category, message: &str);
}

/// One log category: its name in the XML and in fmi2SetDebugLogging, and what it carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Warning,
    Discard,
    Error,
    Fatal,
    Calls,
}

/// Name and description of each category, in `Category` order.
const DECLARED: [(&str, &str); 5] = [
    ("logStatusWarning", "Warnings. Always on."),
    (
        "logStatusDiscard",
        "Discarded steps and unavailable statuses: the response diverged, an output went non-finite or \
         the free speed ran away; says when. Always on.",
    ),
    (
        "logStatusError",
        "Errors: illegal call sequences, values outside their range, unknown value references, \
         corrupted FMU states, unsupported functions. Always on.",
    ),
    (
        "logStatusFatal",
        "Fatal errors (an internal panic); the instance is unusable. Always on.",
    ),
    (
        "logCalls",
        "One line per fmi2 function call with its arguments (verbose).",
    ),
];

pub const CATEGORIES: [Category; 5] = [
    Category::Warning,
    Category::Discard,
    Category::Error,
    Category::Fatal,
    Category::Calls,
];

impl Category {
    pub fn name(self) -> &'static str {
        DECLARED[self as usize].0
    }

    pub fn description(self) -> &'static str {
        DECLARED[self as usize].1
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
