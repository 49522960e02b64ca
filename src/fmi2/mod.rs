//! FMI 2.0 Co-Simulation export, in two halves:
//!
//! * `ffi/` — the C shell, the only code with `unsafe`: `types` (the standard's C types),
//!   `exports` (the 34 `extern "C"` functions, each a few lines into `instance::guard`),
//!   `instance` (the mapping of outcomes to `fmi2Status`, fmi2Instantiate), `registry` (the
//!   `fmi2FMUstate` pointers), `logger` (the host's variadic logger);
//! * the safe FMU model, each module `#![forbid(unsafe_code)]`: `state_machine` (one mask per
//!   call), `resources` (resource URI, which model), `variables` (the variable table, single
//!   source of truth for the interface), `description` (modelDescription.xml, documentation,
//!   GUID), `simulation` (values, the `Simulator`, outputs, running statistics), `fmustate`
//!   (FMU states in memory and serialized), `model` (the trait the shell drives), `partner`
//!   (the propulsion partners), `osp` (OSP-IS model descriptions).
//!
//! ARCHITECTURE.md traces a call from fmi2DoStep to the integrator.

pub mod description;
pub mod ffi;
pub mod fmustate;
pub mod model;
pub mod osp;
pub mod partner;
pub mod resources;
pub mod simulation;
pub mod state_machine;
pub mod variables;

pub use ffi::{exports, instance, logger, types};

/// The FMU's model identifier: the name of the shared library and the `modelName`.
pub const MODEL_IDENTIFIER: &str = "EncasedDifferentialGearbox";
