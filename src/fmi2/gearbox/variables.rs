//! The variable table: the single source of truth for value references, names, causality,
//! variability, initial, type, unit, display unit, description, range, start value and what each
//! variable reads or writes (`Role`); its rows are data, in `rows.rs`. The model description (`description.rs`), the
//! documentation page (`package::documentation`) and fmi2Get*/fmi2Set* (`simulation.rs`) all
//! read it.
//!
//! The list depends on the gearbox file: one `mesh_force_*`, `dte_*` and `mesh_force_rms_*` per
//! mesh and two bearing forces per planet, named after `System::meshes` and
//! `System::planet_bearings`. Value references are the 0-based position in the table, so they
//! are unique across types; the fixed-size part (inputs, parameters, scalar outputs) comes first
//! and keeps its value references whatever N and M are.

#![forbid(unsafe_code)]

use crate::fmi2::core::variable::{self, Causality, Variability};
use crate::model::declare::FieldPath;
use crate::model::{Gearbox, OperatingPoint, kinematics};

/// A variable of the gearbox's table.
pub type Variable = variable::Variable<Role>;

/// Largest attached shaft-line inertia [kg·m²].
pub const MAX_ATTACHED_INERTIA: f64 = 1e7;
/// Default most internal steps per fmi2DoStep (about 2 µs each: a few seconds of computing).
pub const DEFAULT_MAX_INTERNAL_STEPS: u64 = 200_000;
/// The most a master may allow (`max_internal_steps`' maximum).
pub const MAX_INTERNAL_STEPS: f64 = 1e7;
/// Rated input speed [rad/s] of a design (its `[rating]`; the start value of `initial_speed`).
pub fn rated_input_speed(gb: &Gearbox) -> f64 {
    kinematics::rpm_to_rad_s(gb.rating().input_speed_rpm)
}

/// Rated input torque [N·m]: the rated power at the rated input speed.
pub fn rated_input_torque(gb: &Gearbox) -> f64 {
    kinematics::input_torque(gb.rating().power, rated_input_speed(gb))
}

/// Inputs, in the order of `Role::Input`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputId {
    /// Torque on the differential sun s1 [N·m].
    InputTorque,
    /// Load torque on the output carrier H [N·m].
    LoadTorque,
}

/// Simulation controls (parameters that are not gearbox fields).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// 0 = journal bearings, 1 = isotropic springs.
    PlanetBearingModel,
    /// 0 = resolved meshes, 1 = averaged meshes.
    MeshModel,
    /// 1 = the losses act on the power flow, 0 = the lossless model.
    Losses,
    StepsPerPeriod,
    RhoInf,
    /// Input speed at the start [rad/s].
    InitialSpeed,
    /// 0 = prescribed, 1 = free.
    SpeedMode,
    StatisticsStartTime,
    /// Shaft-line inertias attached to the input sun and the output carrier [kg·m²].
    InputInertia,
    OutputInertia,
    /// Overspeed limit of the free speed mode [rad/s].
    MaxSpeed,
    /// Most internal steps per fmi2DoStep.
    MaxInternalSteps,
}

/// Calculated parameters: constants of the gearbox file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CalculatedId {
    Ratio,
    TrainInertiaInput,
    TrainInertiaOutput,
}

/// Outputs. Indices refer to `System::meshes`, `System::planet_bearings`, the stages
/// (0 = differential, 1 = encased) and `metrics::GROUPS`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputId {
    InputSpeed,
    OutputSpeed,
    /// Angle increment over the last communication step divided by its length.
    InputSpeedMean,
    OutputSpeedMean,
    /// Static transverse mesh force of a stage at the current input torque.
    StaticMeshForce(usize),
    /// 1 if a mesh force left the loaded flank (its sign against the torque's flank) in the last step.
    ContactLoss,
    InputAngle,
    OutputAngle,
    OutputTorque,
    InputPower,
    OutputPower,
    /// The instantaneous max/mean of the stage's mesh forces.
    LoadSharing(usize),
    /// The running K_γ of the stage from the time-mean mesh forces.
    LoadSharingFactor(usize),
    DynamicDeviation(usize),
    MeshForce(usize),
    Dte(usize),
    BearingRadial(usize),
    BearingTangential(usize),
    MeshForceRms(usize),
    /// Largest and smallest mesh force over the internal steps of the last communication step.
    MeshForceMax(usize),
    MeshForceMin(usize),
    /// Minimum film thickness of planet bearing b at its instantaneous film force.
    BearingMinFilm(usize),
    /// Friction power of all journal-supported planet bearings.
    BearingFrictionPowerTotal,
    /// Flank of mesh j: 1 drive, 0 free, −1 coast.
    ContactState(usize),
    /// Entries into contact from free flight in stage k since the start.
    Impacts(usize),
    /// Step-mean loss power of stage k, of every loss, and the step's efficiency.
    PowerLoss(usize),
    PowerLossTotal,
    Efficiency,
}

impl OutputId {
    /// The film outputs, which the FMU computes when they are read (one film solve per
    /// bearing), not after every step.
    pub fn is_film(self) -> bool {
        matches!(
            self,
            OutputId::BearingMinFilm(_) | OutputId::BearingFrictionPowerTotal
        )
    }
}

/// What a variable reads or writes: the getter/setter column of the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    Input(InputId),
    /// A field of the gearbox file, set with `Gearbox::set_fields` on this path.
    GearboxField(FieldPath),
    /// Element `index` of a list field of the gearbox file (one value per planet); the FMU
    /// writes the whole list.
    GearboxListItem(FieldPath, usize),
    Control(Control),
    /// A constant of the gearbox file and its value.
    Calculated(CalculatedId, f64),
    Output(OutputId),
}

impl variable::Role for Role {
    fn causality(&self) -> (Causality, Variability) {
        match self {
            Role::Input(_) => (Causality::Input, Variability::Continuous),
            Role::Output(_) => (Causality::Output, Variability::Continuous),
            Role::Calculated(..) => (Causality::CalculatedParameter, Variability::Fixed),
            _ => (Causality::Parameter, Variability::Fixed),
        }
    }
}

/// The variable table of one gearbox.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub variables: Vec<Variable>,
    /// Mesh names in `System::meshes` order.
    pub meshes: Vec<String>,
    /// `{stage}_{planet}` per planet bearing in `System::planet_bearings` order.
    pub bearings: Vec<String>,
}

impl Table {
    /// The variable with this value reference.
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn index_of(&self, role: Role) -> usize {
        self.variables
            .iter()
            .position(|v| v.role == role)
            .expect("every role used by the FMU is in the table")
    }

    /// Start values of all variables (outputs: 0; calculated parameters: their value).
    pub fn start_values(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| match v.role {
                Role::Calculated(_, value) => value,
                _ => v.start.unwrap_or(0.0),
            })
            .collect()
    }
}

/// Operating point of the start values: the design's rating (`initial_speed` at the rated
/// speed, T_D = P / ω_in, T_L = i·T_D less the losses of the file's configuration, balanced).
pub fn default_operating_point(gb: &Gearbox) -> OperatingPoint {
    let rating = gb.rating();
    OperatingPoint::balanced(
        gb,
        &crate::model::ModelConfig::of(gb),
        rating.input_speed_rpm,
        rating.power,
    )
}

pub use super::rows::table;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_checked_strictly_and_named() {
        let t = table(&Gearbox::reference()).unwrap();
        let eps = t.by_name("differential_eccentricity").unwrap();
        assert_eq!(eps.range_text(), "0.001 <= value <= 0.999");
        assert!(eps.check(0.5).is_ok());
        for bad in [0.0, 1.0, 1.5, f64::NAN] {
            let e = eps.check(bad).unwrap_err().to_string();
            assert!(
                e.contains("differential_eccentricity") && e.contains("0.001 <= value <= 0.999"),
                "{e}"
            );
        }
        let mu = t.by_name("encased_viscosity").unwrap();
        assert!(mu.check(-0.01).unwrap_err().to_string().contains("[Pa.s]"));
        assert_eq!(
            t.by_name("input_torque").unwrap().range_text(),
            "-1e9 <= value <= 1e9"
        );
        assert_eq!(
            t.by_name("steps_per_period").unwrap().range_text(),
            "2 <= value <= 10000"
        );
        // Value references are positions; all inputs and parameters have a start inside range.
        for (i, v) in t.variables.iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
            if let Some(s) = v.start {
                v.check(s).unwrap();
            }
        }
    }

    #[test]
    fn the_gearbox_file_chooses_the_planet_support_start_value() {
        let start = |toml: &str| {
            let gb = Gearbox::from_toml_str(toml, &[]).unwrap();
            table(&gb)
                .unwrap()
                .by_name("planet_bearing_model")
                .unwrap()
                .start
        };
        let reference = crate::model::params::REFERENCE_TOML;
        assert_eq!(start(reference), Some(0.0));
        let spring = reference.replacen(
            "planet_support = \"journal\"",
            "planet_support = \"spring\"",
            1,
        );
        assert_eq!(start(&spring), Some(1.0));
        // Optional: a file without the key keeps journal bearings.
        let line = reference
            .lines()
            .find(|l| l.starts_with("planet_support"))
            .unwrap();
        assert_eq!(start(&reference.replacen(line, "", 1)), Some(0.0));
        assert!(
            Gearbox::from_toml_str(&reference.replacen("\"journal\"", "\"roller\"", 1), &[])
                .is_err()
        );
    }
}
