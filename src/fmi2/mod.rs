//! FMI 2.0 Co-Simulation export: the only module with `unsafe` code.
//!
//! * `types`: hand-written C types of the standard's headers;
//! * `exports`: the 34 `extern "C"` functions, each a few lines into `instance::guard`;
//! * `instance`: the state machine (one mask per call), the mapping of outcomes to
//!   `fmi2Status`, fmi2Instantiate (resource location, GUID check);
//! * `variables`: the variable table, single source of truth for the interface;
//! * `description`: modelDescription.xml and documentation rendered from the table, and the GUID;
//! * `simulation`: values, the `Simulator`, outputs and running statistics (no FFI);
//! * `fmustate`: FMU states in memory and serialized;
//! * `logger`: log categories and the call of the host's variadic logger.
//!
//! ARCHITECTURE.md traces a call from fmi2DoStep to the integrator.

pub mod description;
pub mod exports;
pub mod fmustate;
pub mod instance;
pub mod logger;
pub mod model;
pub mod osp;
pub mod partner;
pub mod simulation;
pub mod smoke;
pub mod types;
pub mod variables;

/// The FMU's model identifier: the name of the shared library and the `modelName`.
pub const MODEL_IDENTIFIER: &str = "EncasedDifferentialGearbox";
