//! The variable table: the single source of truth for value references, names, causality,
//! variability, initial, type, unit, display unit, description, range, start value and what each
//! variable reads or writes (`Role`). The model description (`description.rs`), the
//! documentation page (`package::documentation`) and fmi2Get*/fmi2Set* (`simulation.rs`) all
//! read it.
//!
//! The list depends on the gearbox file: one `mesh_force_*`, `dte_*` and `mesh_force_rms_*` per
//! mesh and two bearing forces per planet, named after `System::meshes` and
//! `System::planet_bearings`. Value references are the 0-based position in the table, so they
//! are unique across types; the fixed-size part (inputs, parameters, scalar outputs) comes first
//! and keeps its value references whatever N and M are.

#![forbid(unsafe_code)]

use crate::fmi2::chain::{MAX_MEAN_SPEED, MAX_SPEED, MAX_TORQUE};
use crate::fmi2::core::variable::{self, Bound, Causality, Variability};
use crate::model::assembly::AssemblyError;
use crate::model::declare::FieldPath;
use crate::model::params::{
    CLEARANCE_RATIO, ECCENTRICITY, MAX_DAMPING_RATIO, MAX_ERROR_AMPLITUDE, MAX_PIN_ERROR,
    PlanetSupport, STIFFNESS, VISCOSITY,
};
use crate::model::schema::number;
use crate::model::{
    Gearbox, MeshKind, ModelConfig, OperatingPoint, StageId, System, assemble, kinematics,
};
use crate::solve::metrics::{GROUPS, group_key};

/// A variable of the gearbox's table.
pub type Variable = variable::Variable<Role>;
type Rows = variable::Rows<Role>;
type Row = variable::Row<Role>;

/// Largest attached shaft-line inertia [kg·m²].
pub const MAX_ATTACHED_INERTIA: f64 = 1e7;
/// Default most internal steps per fmi2DoStep (about 2 µs each: a few seconds of computing).
pub const DEFAULT_MAX_INTERNAL_STEPS: u64 = 200_000;
/// The most a master may allow (`max_internal_steps`' maximum).
pub const MAX_INTERNAL_STEPS: f64 = 1e7;
/// A duration for a description, to the second.
fn fixed_seconds(s: f64) -> String {
    format!("{s:.0}")
}

/// Computing time of one internal step at worst (a free-speed journal-bearing run re-assembling
/// at every step on a 2-core machine of 2026), for the documented cost of the cap [s].
const WORST_STEP_SECONDS: f64 = 1e-5;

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

/// Assembled system at the default operating point: the source of mesh and bearing names.
fn reference_system(gb: &Gearbox) -> Result<System, AssemblyError> {
    let op = default_operating_point(gb);
    assemble(gb, &ModelConfig::default(), &op)
}

/// Operating point of the start values: the design's rating (`initial_speed` at the rated
/// speed, T_D = P / ω_in, T_L = i·T_D, balanced).
pub fn default_operating_point(gb: &Gearbox) -> OperatingPoint {
    let rating = gb.rating();
    OperatingPoint::from_power(gb, rating.input_speed_rpm, rating.power)
}

/// The variable table of a gearbox.
pub fn table(gb: &Gearbox) -> Result<Table, AssemblyError> {
    use Bound::{Inclusive as In, Unbounded as Un};
    let sys = reference_system(gb)?;
    let op = default_operating_point(gb);
    let ratio = sys.ratios.overall;
    let (n, m) = (gb.differential.planets, gb.encased.planets);
    let mut rows = Rows::default();

    // Inputs.
    rows.push(
        Row::real(
            "input_torque",
            "N.m",
            Role::Input(InputId::InputTorque),
            format!(
                "Driving torque on the differential sun s1 (input shaft), counter-clockwise positive. \
                 Start: rated {} MW at {} r/min, T_D = P/omega_in.",
                gb.rating().power / 1e6,
                gb.rating().input_speed_rpm
            ),
        )
        .range(In(-MAX_TORQUE), In(MAX_TORQUE))
        .start(op.input_torque),
    );
    rows.push(
        Row::real(
            "load_torque",
            "N.m",
            Role::Input(InputId::LoadTorque),
            format!(
                "Load torque on the output carrier H, resisting its rotation. Start: balanced, \
                 T_L = i*T_D with the overall ratio i = {ratio:.6}."
            ),
        )
        .range(In(-MAX_TORQUE), In(MAX_TORQUE))
        .start(op.load_torque),
    );

    // Parameters.
    rows.push(
        Row::integer(
            "planet_bearing_model",
            Role::Control(Control::PlanetBearingModel),
            "Planet supports of both stages: 0 = oil-film journal bearings (4 stiffness and 4 damping \
             coefficients, short-bearing theory), 1 = isotropic springs (planet_spring_stiffness); \
             the start value is the gearbox file's model.planet_support."
                .into(),
        )
        .range(In(0.0), In(1.0))
        .start(match gb.model.planet_support {
            PlanetSupport::Journal => 0.0,
            PlanetSupport::Spring => 1.0,
        }),
    );
    let paths = &Gearbox::PATHS;
    for (stage, p, path) in [
        (
            "differential",
            &gb.differential.planet_bearing,
            &paths.differential.planet_bearing,
        ),
        (
            "encased",
            &gb.encased.planet_bearing,
            &paths.encased.planet_bearing,
        ),
    ] {
        let mode_note = match p.mode {
            crate::model::params::BearingMode::Paper => "",
            crate::model::params::BearingMode::SelfConsistent => {
                " Not used: the gearbox file solves the eccentricity from the load (mode = self-consistent)."
            }
        };
        rows.push(
            Row::real(
                format!("{stage}_eccentricity"),
                "1",
                Role::GearboxField(path.eccentricity),
                format!(
                    "Eccentricity ratio epsilon of the {stage}-stage planet journal bearings, 0 < epsilon < 1 \
                     (gearbox file: {stage}.planet_bearing.eccentricity).{mode_note}"
                ),
            )
            .range(In(ECCENTRICITY.min), In(ECCENTRICITY.max))
            .start(p.eccentricity),
        );
        rows.push(
            Row::real(
                format!("{stage}_clearance_ratio"),
                "1",
                Role::GearboxField(path.clearance_ratio),
                format!(
                    "Clearance-to-radius ratio psi = c/R of the {stage}-stage planet journal bearings, a \
                     fraction (0.001 = 1 per mille)."
                ),
            )
            .range(In(CLEARANCE_RATIO.min), In(CLEARANCE_RATIO.max))
            .start(p.clearance_ratio),
        );
        rows.push(
            Row::real(
                format!("{stage}_viscosity"),
                "Pa.s",
                Role::GearboxField(path.viscosity),
                format!(
                    "Dynamic viscosity mu of the oil in the {stage}-stage planet journal bearings."
                ),
            )
            .range(In(VISCOSITY.min), In(VISCOSITY.max))
            .start(p.viscosity),
        );
    }
    rows.push(
        Row::real(
            "planet_spring_stiffness",
            "N/m",
            Role::GearboxField(paths.model.planet_spring_stiffness),
            "Isotropic planet support stiffness of the comparison model (planet_bearing_model = 1).".into(),
        )
        .range(In(STIFFNESS.min), In(STIFFNESS.max))
        .start(gb.model.planet_spring_stiffness),
    );
    rows.push(
        Row::real(
            "mesh_damping_ratio",
            "1",
            Role::GearboxField(paths.model.mesh_damping_ratio),
            "Damping ratio zeta of every gear mesh, c = 2*zeta*sqrt(k0*m_a*m_b/(m_a+m_b)).".into(),
        )
        .range(In(0.0), In(MAX_DAMPING_RATIO))
        .start(gb.model.mesh_damping_ratio),
    );
    for (stage, s, path) in [
        ("differential", &gb.differential, &paths.differential),
        ("encased", &gb.encased, &paths.encased),
    ] {
        rows.push(
            Row::real(
                format!("{stage}_error_amplitude"),
                "m",
                Role::GearboxField(path.error_amplitude),
                format!(
                    "Transmission-error amplitude E of every {stage}-stage mesh, e = E*cos(beta_b)*sin(mesh angle + phi0)."
                ),
            )
            .range(In(0.0), In(MAX_ERROR_AMPLITUDE))
            .start(s.error_amplitude),
        );
    }
    rows.push(
        Row::integer(
            "steps_per_period",
            Role::Control(Control::StepsPerPeriod),
            "Internal integrator steps per period of the resolved frequency (highest retained mesh \
             harmonic, or three times the highest natural frequency below four times it)."
                .into(),
        )
        .range(In(2.0), In(10_000.0))
        .start(16.0)
        .not_initial(),
    );
    rows.push(
        Row::real(
            "rho_inf",
            "1",
            Role::Control(Control::RhoInf),
            "High-frequency spectral radius of the generalized-alpha integrator (1 = trapezoidal rule).".into(),
        )
        .range(In(0.0), In(1.0))
        .start(0.9)
        .not_initial(),
    );
    rows.push(
        Row::real(
            "initial_speed",
            "rad/s",
            Role::Control(Control::InitialSpeed),
            "Input (sun s1) speed at the start, counter-clockwise positive (ahead); 0 starts from rest, a \
             negative value runs astern. The train starts from the static solution at this speed and \
             the start torques."
                .into(),
        )
        .rpm()
        .range(In(-MAX_SPEED), In(MAX_SPEED))
        .start(rated_input_speed(gb)),
    );
    rows.push(
        Row::real(
            "max_speed",
            "rad/s",
            Role::Control(Control::MaxSpeed),
            format!(
                "Overspeed limit of the free speed mode: a step in which |input speed| exceeds it ends \
                 with fmi2Discard (a runaway: the torques far from balanced). Default three times the \
                 rated {} r/min.",
                gb.rating().input_speed_rpm
            ),
        )
        .rpm()
        .range(In(1.0), In(MAX_SPEED))
        .start(3.0 * rated_input_speed(gb))
        .not_initial(),
    );
    rows.push(
        Row::integer(
            "max_internal_steps",
            Role::Control(Control::MaxInternalSteps),
            format!(
                "Most internal integrator steps one fmi2DoStep may take: a longer communication step is \
                 refused with fmi2Error before it starts, a free-speed step that would need more ends with \
                 fmi2Discard. The default bounds one call to about {} s of computing at worst (a few \
                 microseconds per step); raise it (up to {}, about {} s) for long communication steps.",
                fixed_seconds(DEFAULT_MAX_INTERNAL_STEPS as f64 * WORST_STEP_SECONDS),
                number(MAX_INTERNAL_STEPS),
                fixed_seconds(MAX_INTERNAL_STEPS * WORST_STEP_SECONDS)
            ),
        )
        .range(In(1.0), In(MAX_INTERNAL_STEPS))
        .start(DEFAULT_MAX_INTERNAL_STEPS as f64)
        .not_initial(),
    );
    rows.push(
        Row::integer(
            "speed_mode",
            Role::Control(Control::SpeedMode),
            "0 = prescribed: the rigid-body speed is held at initial_speed; 1 = free: the torques \
             drive the train, J*dOmega/dt = i*T_D - T_L."
                .into(),
        )
        .range(In(0.0), In(1.0))
        .start(0.0)
        .not_initial(),
    );
    rows.push(
        Row::real(
            "statistics_start_time",
            "s",
            Role::Control(Control::StatisticsStartTime),
            "Start of the running statistics (mesh_force_rms_*, dynamic_deviation_*): internal steps \
             ending at or after this time are accumulated. Changing it clears the statistics."
                .into(),
        )
        .variability(Variability::Tunable)
        .range(In(0.0), Un)
        .start(0.0)
        .not_initial(),
    );
    for (name, id, text) in [
        (
            "input_inertia",
            Control::InputInertia,
            "Shaft-line inertia on the input shaft (engine, flywheel, coupling), attached rigidly to \
             the sun s1: it joins the rigid-body rotation (free speed mode) and the sun's torsion.",
        ),
        (
            "output_inertia",
            Control::OutputInertia,
            "Shaft-line inertia on the output shaft (propeller with entrained water, shafting), \
             attached rigidly to the carrier H: it joins the rigid-body rotation and the carrier's torsion.",
        ),
    ] {
        rows.push(
            Row::real(name, "kg.m2", Role::Control(id), text.into())
                .range(In(0.0), In(MAX_ATTACHED_INERTIA))
                .start(0.0),
        );
    }

    // Calculated parameters.
    let train_inertia = sys.rigid_body_inertia();
    for (name, unit, id, value, text) in [
        (
            "ratio",
            "1",
            CalculatedId::Ratio,
            ratio,
            "Overall speed ratio i = omega_in/omega_out = 1 + u1*(1 + u2) (Willis, no slip).".to_string(),
        ),
        (
            "train_inertia_input",
            "kg.m2",
            CalculatedId::TrainInertiaInput,
            train_inertia / (ratio * ratio),
            "The gear train's own rotational inertia referred to the input shaft, J/i^2 (every \
             member turning with the kinematic speed ratio; input_inertia not included)."
                .to_string(),
        ),
        (
            "train_inertia_output",
            "kg.m2",
            CalculatedId::TrainInertiaOutput,
            train_inertia,
            "The gear train's own rotational inertia referred to the output shaft, J (output_inertia \
             not included)."
                .to_string(),
        ),
    ] {
        rows.push(Row::real(name, unit, Role::Calculated(id, value), text).not_initial());
    }

    // Scalar outputs.
    let out = |name: &str, unit, id, text: &str| {
        Row::real(name, unit, Role::Output(id), text.to_string())
    };
    rows.push(
        out(
            "input_speed",
            "rad/s",
            OutputId::InputSpeed,
            "Speed of the input sun s1: i*Omega + d(theta_s1)/dt (rigid-body rotation plus elastic part).",
        )
        .rpm(),
    );
    rows.push(
        out(
            "output_speed",
            "rad/s",
            OutputId::OutputSpeed,
            "Speed of the output carrier H: Omega + d(theta_H)/dt.",
        )
        .rpm(),
    );
    rows.push(
        out(
            "input_speed_mean",
            "rad/s",
            OutputId::InputSpeedMean,
            "Mean speed of the input sun s1 over the last communication step: its angle increment \
             divided by the step size (before the first step: input_speed). Feed this back to an \
             engine model: it carries no aliased mesh-frequency vibration. A step whose mean \
             leaves the range fails (fmi2Discard).",
        )
        .rpm()
        .range(In(-MAX_MEAN_SPEED), In(MAX_MEAN_SPEED)),
    );
    rows.push(
        out(
            "output_speed_mean",
            "rad/s",
            OutputId::OutputSpeedMean,
            "Mean speed of the output carrier H over the last communication step: its angle \
             increment divided by the step size (before the first step: output_speed). Feed this back \
             to a propeller model. A step whose mean leaves the range fails (fmi2Discard).",
        )
        .rpm()
        .range(In(-MAX_MEAN_SPEED), In(MAX_MEAN_SPEED)),
    );
    rows.push(out(
        "input_angle",
        "rad",
        OutputId::InputAngle,
        "Rotation of the input sun s1 since the start: i*Phi + theta_s1 less its value at the start \
         (the static wind-up), so 0 at the start, and less the quasi-static shifts of the re-assemblies \
         (documentation/model.md 16.6).",
    ));
    rows.push(out(
        "output_angle",
        "rad",
        OutputId::OutputAngle,
        "Rotation of the output carrier H since the start: Phi + theta_H less its value at the start, \
         so 0 at the start, and less the quasi-static shifts of the re-assemblies (documentation/model.md \
         16.6).",
    ));
    rows.push(out(
        "output_torque",
        "N.m",
        OutputId::OutputTorque,
        "Torque delivered into the carrier H by the differential planet pins, r_c*sum(F_eta), plus \
         the f2-H sleeve, kappa*(theta_f2 - theta_H) + c*(omega_f2 - omega_H); pin forces K*Delta + D*dDelta/dt.",
    ));
    rows.push(out(
        "input_power",
        "W",
        OutputId::InputPower,
        "Power delivered by the input torque: input_torque*input_speed.",
    ));
    rows.push(out(
        "output_power",
        "W",
        OutputId::OutputPower,
        "Power delivered into the carrier: output_torque*output_speed.",
    ));
    for (k, stage) in StageId::ALL.iter().enumerate() {
        let planets = if k == 0 { n } else { m };
        rows.push(out(
            &format!("static_mesh_force_{}", stage.as_str()),
            "N",
            OutputId::StaticMeshForce(k),
            &format!(
                "Static transverse mesh force of the {} stage at the current input torque, \
                 T/(N*r_b) with {planets} planets (negative when the torque is reversed).",
                stage.as_str()
            ),
        ));
    }
    rows.push(
        Row::integer(
            "contact_loss",
            Role::Output(OutputId::ContactLoss),
            "1 if during the last communication step some mesh force left the flank the input torque \
             loads (the drive flank at zero or positive torque, the coast flank at negative): with \
             backlash the teeth would separate (rattle, at zero torque too); this zero-backlash linear \
             model lets the other flank carry it. Else 0."
                .into(),
        )
        .variability(Variability::Discrete),
    );
    for (k, stage) in StageId::ALL.iter().enumerate() {
        let planets = if k == 0 { n } else { m };
        rows.push(out(
            &format!("load_sharing_instantaneous_{}", stage.as_str()),
            "1",
            OutputId::LoadSharing(k),
            &format!(
                "Instantaneous force ratio of the {} stage ({planets} planets): max |F| over the stage's \
                 sun and ring meshes at this instant divided by |mean F| (it carries the mesh dynamics, so it \
                 exceeds 1 without any error; 0 when the stage carries no load). Not the load-sharing factor \
                 K_gamma: see load_sharing_factor_{}.",
                stage.as_str(),
                stage.as_str()
            ),
        ));
    }
    for (g, (stage, kind)) in GROUPS.iter().enumerate() {
        rows.push(
            out(
                &format!("dynamic_deviation_{}", group_key(*stage, *kind)),
                "1",
                OutputId::DynamicDeviation(g),
                &format!(
                    "Dynamic deviation S of the {} {} meshes (rms definition of the theory manual documentation/model.md, section 10): \
                     sqrt(mean over planets and time of ((F - F_s)/F_s)^2), F_s = static force of the stage \
                     at the current input torque, time-weighted over the internal steps since \
                     statistics_start_time (0 before).",
                    stage.as_str(),
                    match kind {
                        MeshKind::External => "sun-planet",
                        MeshKind::Internal => "ring-planet",
                    }
                ),
            )
            .variability(Variability::Discrete),
        );
    }

    // Per-mesh and per-bearing outputs.
    let meshes: Vec<String> = sys.meshes.iter().map(|m| m.name.clone()).collect();
    for (j, (name, m)) in meshes.iter().zip(&sys.meshes).enumerate() {
        rows.push(out(
            &m.force_output(),
            "N",
            OutputId::MeshForce(j),
            &format!(
                "Transverse line-of-action force of mesh {name}, both helices; positive on the drive \
                 flank of forward operation, negative on the coast flank (loaded when the input torque \
                 is negative; zero-backlash linear model)."
            ),
        ));
    }
    for (j, (name, m)) in meshes.iter().zip(&sys.meshes).enumerate() {
        rows.push(out(
            &m.dte_output(),
            "m",
            OutputId::Dte(j),
            &format!(
                "Dynamic transmission error of mesh {name}: transverse line-of-action deflection including \
                 the error, (w^T q + e)/cos(beta_b)."
            ),
        ));
    }
    let bearings: Vec<String> = sys.planet_bearings.iter().map(|b| b.output_key()).collect();
    for (i, (name, b)) in bearings.iter().zip(&sys.planet_bearings).enumerate() {
        let [radial, tangential] = b.force_outputs();
        rows.push(out(
            &radial,
            "N",
            OutputId::BearingRadial(i),
            &format!(
                "Force of planet {name} on its pin, radial (zeta) component: K*Delta + D*dDelta/dt."
            ),
        ));
        rows.push(out(
            &tangential,
            "N",
            OutputId::BearingTangential(i),
            &format!("Force of planet {name} on its pin, tangential (eta) component: K*Delta + D*dDelta/dt."),
        ));
    }
    for (j, name) in meshes.iter().enumerate() {
        rows.push(
            out(
                &format!("mesh_force_rms_{name}"),
                "N",
                OutputId::MeshForceRms(j),
                &format!(
                    "RMS of the force of mesh {name}, sqrt(mean(F^2)), time-weighted over the internal steps \
                     since statistics_start_time (0 before)."
                ),
            )
            .variability(Variability::Discrete),
        );
    }
    for (j, name) in meshes.iter().enumerate() {
        rows.push(out(
            &format!("mesh_force_max_{name}"),
            "N",
            OutputId::MeshForceMax(j),
            &format!(
                "Largest force of mesh {name} over the internal steps of the last communication step \
                 (before the first step: the current force)."
            ),
        ));
        rows.push(out(
            &format!("mesh_force_min_{name}"),
            "N",
            OutputId::MeshForceMin(j),
            &format!(
                "Smallest force of mesh {name} over the internal steps of the last communication step \
                 (before the first step: the current force)."
            ),
        ));
    }
    // Added after the first release: last, so that every earlier value reference stays.
    rows.push(
        Row::integer(
            "mesh_model",
            Role::Control(Control::MeshModel),
            "Mesh fidelity: 0 = resolved (time-varying mesh stiffness and transmission error, internal \
             steps of a few microseconds), 1 = averaged (mean mesh stiffness without mesh-frequency \
             excitation, advanced exactly in internal steps of at most 1 ms: system-level co-simulation, \
             hundreds of times faster). In averaged mode the mesh-force envelopes and RMS values add the \
             dynamic part of the harmonic-balance steady state at the current speed and torque \
             (recomputed after 1 % speed or 2 % torque changes): mesh_force_max_/min_ are the mean \
             force plus the steady state's whole excursion (not only that of the last step), \
             load_sharing_instantaneous_* is that of the mean forces; where there is no steady state (standstill, \
             astern, an unstable point) a warning says so and they carry no mesh dynamics. See \
             documentation/model.md."
                .into(),
        )
        .range(In(0.0), In(1.0))
        .start(0.0),
    );
    // Added with the bearing operating data: after mesh_model, for the same reason.
    for (i, b) in sys.planet_bearings.iter().enumerate() {
        rows.push(out(
            &format!("bearing_min_film_{}_{}", b.stage.as_str(), b.planet),
            "m",
            OutputId::BearingMinFilm(i),
            &format!(
                "Minimum oil-film thickness of {} at its instantaneous film force: c(1 - eps) of the \
                 short-bearing film that carries that force at the journal speed (documentation/model.md \
                 7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed \
                 friction).",
                b.name
            ),
        ));
    }
    rows.push(out(
        "bearing_friction_power_total",
        "W",
        OutputId::BearingFrictionPowerTotal,
        "Friction power of every journal bearing, the planets' and the carrier bearing's, at their \
         instantaneous film forces (short-bearing film, documentation/model.md 7.7; 0 for spring \
         supports). A post-processed figure: the losses do not act on the dynamics, the shaft path \
         is lossless (input power = output power + the change of stored energy).",
    ));
    // Added with the load-sharing factor: last, for the same reason.
    for (k, stage) in StageId::ALL.iter().enumerate() {
        let planets = if k == 0 { n } else { m };
        rows.push(
            out(
                &format!("load_sharing_factor_{}", stage.as_str()),
                "1",
                OutputId::LoadSharingFactor(k),
                &format!(
                    "Load-sharing factor K_gamma of the {} stage ({planets} planets) in the sense of \
                     ISO 6336-1 / AGMA 6123: the largest time-mean mesh force over the stage's sun and ring \
                     meshes divided by the mean of all, the means time-weighted over the internal steps \
                     since statistics_start_time whose input torque is at least 1e-3 of the rated (the \
                     forces signed by the loaded flank; 0 before any such step). 1 without pin-position \
                     errors. Once a mesh loses contact (contact_loss) it is no longer a load-sharing \
                     factor: its mean force then includes time off the loaded flank, and the ratio can grow \
                     far beyond any rating value (e.g. 50 with millimetre pin errors).",
                    stage.as_str()
                ),
            )
            .variability(Variability::Discrete),
        );
    }
    // Planet pin-position errors, one parameter per planet and direction: added with the
    // load-sharing factor, last for the same reason.
    for (stage, s, planets, stage_paths) in [
        ("differential", &gb.differential, n, &paths.differential),
        ("encased", &gb.encased, m, &paths.encased),
    ] {
        for (direction, path) in [
            ("tangential", stage_paths.pin_tangential_errors),
            ("radial", stage_paths.pin_radial_errors),
        ] {
            for i in 0..planets as usize {
                let (radial, tangential) = s.pin_error(i);
                rows.push(
                    Row::real(
                        format!("pin_{direction}_error_{stage}_{}", i + 1),
                        "m",
                        Role::GearboxListItem(path, i),
                        format!(
                            "{} pin-position error of planet {} of the {stage} stage (gearbox file: \
                             {path}[{i}]): the pin's offset from its nominal position, entering as a \
                             static offset of the planet bearing (documentation/model.md, load sharing).",
                            if direction == "tangential" { "Tangential" } else { "Radial" },
                            i + 1
                        ),
                    )
                    .range(In(-MAX_PIN_ERROR), In(MAX_PIN_ERROR))
                    .start(if direction == "tangential" { tangential } else { radial }),
                );
            }
        }
    }
    Ok(Table {
        variables: rows.variables,
        meshes,
        bearings,
    })
}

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
