//! Dynamics model of a marine encased differential gear train with journal-bearing-supported
//! planets (lumped parameters, 19 + 3(N+M) degrees of freedom).
//!
//! `model` holds the physics and knows nothing of FMI.
//!
//! Cargo feature `tools` (default): the packager (`package`), the parameter studies (`study`),
//! the application API (`app`: one typed request per analysis, answered by a report that the
//! command line and the Python extension both render) and the `edgt` command line (`cli`). The
//! FMU's library is built without it
//! (`--no-default-features`, build/fmu-binary): it links only the model, the solvers and the
//! FMI layer.

// `!(x <= max)` is the house idiom for a range check that also refuses NaN.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "range checks written as !(x <= max) refuse NaN too"
)]
// The error types carry every problem of a file with its place (ParamError, StudyError): they
// are built once on the way out, never in a hot path.
#![allow(
    clippy::result_large_err,
    reason = "rich, cold-path error types that name every problem"
)]
// `unsafe` is allowed in two modules only: the FMU's C shell (fmi2::ffi) and the packager's
// dlopen check (package::smoke); each allows it where it is declared.
#![deny(unsafe_code)]

#[cfg(feature = "tools")]
pub mod app;
#[cfg(feature = "tools")]
pub mod cli;
pub mod fmi2;
pub mod linalg;
pub mod model;
pub mod numbers;
#[cfg(feature = "tools")]
pub mod package;
pub mod propulsion;
#[cfg(feature = "python")]
#[allow(
    unsafe_code,
    reason = "pyo3's #[pyfunction] and #[pymodule] expand to unsafe glue; python.rs writes none"
)]
mod python;
pub mod solve;
#[cfg(feature = "tools")]
pub mod study;
