//! Physics only: parameters, geometry and kinematics, oil-film bearings, mesh stiffness and
//! phasing, assembly with named DOFs, statics and modes. No FMI, no `unsafe`.

#![forbid(unsafe_code)]

pub mod assembly;
pub mod bearing;
pub mod checks;
pub mod declare;
pub mod derive;
pub mod dofs;
pub mod film;
pub mod kinematics;
pub mod load;
pub mod losses;
pub mod mesh_stiffness;
pub mod modes;
pub mod params;
pub mod schema;
pub mod statics;
pub mod stress;
pub mod system;

pub use assembly::assemble;
pub use params::Gearbox;
pub use system::{
    CarrierSupport, Mesh, MeshKind, ModelConfig, OperatingPoint, PlanetSupport, StageId, System,
};
