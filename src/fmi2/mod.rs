//! FMI 2.0 Co-Simulation export, in three parts and a shell:
//!
//! * `core/` — generic FMI, safe code only: the instance and its state machine, logging
//!   categories, the `Model` trait, variables and rows, the XML writer and the shared parts of a
//!   model description, FMU states, resource URIs, OSP-IS descriptions;
//! * `gearbox/` — the gearbox's FMU: its variable table, modelDescription.xml and model side;
//! * `partner/` — the propulsion partners' FMUs (engine, propeller, hull) on the same core;
//! * `ffi/` — the C shell, the only code with `unsafe`: the 34 exports, the component pointer,
//!   the host's logger.
//!
//! The gearbox and the partners import nothing from each other; `resources` is the one place
//! that chooses between them (by the file the resources hold) and `chain` holds the ranges their
//! connected variables share. ARCHITECTURE.md traces a call from fmi2DoStep to the integrator.

pub mod chain;
pub mod core;
#[allow(unsafe_code, reason = "the C boundary of the FMU")]
pub mod ffi;
pub mod gearbox;
pub mod partner;
pub mod resources;

pub use ffi::{exports, types};

/// The FMU's model identifier: the name of the shared library and the `modelName`.
pub const MODEL_IDENTIFIER: &str = "EncasedDifferentialGearbox";
