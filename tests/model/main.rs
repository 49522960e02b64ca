//! Physics and design outputs: literature checks (each names its source), independent and
//! structural checks of the model, the solvers against each other, the drivetrain and the
//! propulsion partners' physics, and the design outputs through the command line. One test binary;
//! each file a module.

#[path = "../common/mod.rs"]
mod common;

mod averaged;
mod averaged_subspace;
mod contact;
mod contact_steady;
mod design_outputs;
mod drivetrain;
mod envelope;
mod harmonic_balance;
mod integrator;
mod literature_bearing;
mod literature_mesh;
mod literature_rating;
mod losses;
mod model_core;
mod propulsion;
mod solver_crosscheck;
