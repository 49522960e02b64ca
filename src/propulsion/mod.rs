//! The gearbox's partners in a propulsion chain, as plain physics (no FMI): a governed diesel
//! engine, a Wageningen B-series propeller and a ship's hull in surge. `fmi2::partner` turns
//! each into an FMU.

#![forbid(unsafe_code)]

pub mod engine;
pub mod hull;
pub mod propeller;
pub mod wageningen;
