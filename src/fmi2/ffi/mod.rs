//! The C shell of the FMU: everything that touches a C pointer or the C calling convention.
//! The safe model side (`crate::fmi2::*`) never sees either.

pub mod exports;
pub mod instance;
pub mod logger;
pub mod registry;
pub mod types;
