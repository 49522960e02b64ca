//! The C shell of the FMU: everything that touches a C pointer or the C calling convention.
//! `types` (the standard's C types), `exports` (the 34 FMI `extern "C"` functions, each a few
//! lines into `component::guard`, and the packager's `edgt_resource_guid`), `component` (the `fmi2Component` pointer, `catch_unwind`,
//! fmi2Instantiate's strings), `logger` (the host's variadic logger as the instance's `Host`).
//! The safe side (`core`, `gearbox`, `partner`) never sees a pointer.

pub mod component;
pub mod exports;
pub mod logger;
pub mod types;
