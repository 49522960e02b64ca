//! The gearbox's FMU: its variable table (`variables`, the single source of truth for the
//! interface), its modelDescription.xml (`description`) and its model side (`simulation`: values,
//! the co-simulation stepper, outputs, running statistics) behind the generic `core::Model`.
//! Nothing here knows C or the partners.

#![forbid(unsafe_code)]

pub mod description;
mod rows;
pub mod simulation;
pub mod variables;

use crate::fmi2::core::osp::{Port, PortKind};

/// The gearbox: torques in, step-mean speeds out (the connections the coupling section of the
/// README recommends).
pub const PORTS: [Port; 2] = [
    Port {
        kind: PortKind::Angular,
        name: "input_shaft",
        effort: "input_torque",
        flow: "input_speed_mean",
    },
    Port {
        kind: PortKind::Angular,
        name: "output_shaft",
        effort: "load_torque",
        flow: "output_speed_mean",
    },
];
