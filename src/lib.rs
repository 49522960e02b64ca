//! Dynamics model of a marine encased differential gear train with journal-bearing-supported
//! planets (lumped parameters, 19 + 3(N+M) degrees of freedom).
//!
//! `model` holds the physics and knows nothing of FMI.

pub mod fmi2;
pub mod model;
pub mod package;
pub mod propulsion;
pub mod solve;
pub mod study;
