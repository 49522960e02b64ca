//! Solvers of the assembled linear time-periodic model: the time integrator driven by the FMU
//! (generalized-α with a low-rank mesh update) and the Fourier-series (harmonic balance) steady
//! state used by the parameter studies; the two check each other. Response metrics are shared.

#![forbid(unsafe_code)]

pub mod contact_balance;
pub mod cosim;
pub mod drive;
pub mod driven;
pub mod envelope;
pub mod galpha;
pub mod harmonic;
pub mod integrator;
pub mod metrics;
