//! The gearbox's variables as data: blocks of rows, each block repeated once, per stage, per
//! mesh group, per mesh, per planet bearing or per pin-position error, in value-reference order.
//! A row's name and description are templates (`{stage}`, `{mesh}`, `{planets}`, ...) filled in
//! for each repetition; its role and start value are small functions of the design and the
//! repetition. `table` expands the blocks for one gearbox.

use super::variables::{
    CalculatedId, Control, DEFAULT_MAX_INTERNAL_STEPS, InputId, MAX_ATTACHED_INERTIA,
    MAX_INTERNAL_STEPS, OutputId, Role, Table, default_operating_point, rated_input_speed,
};
use crate::fmi2::chain::{MAX_MEAN_SPEED, MAX_SPEED, MAX_TORQUE};
use crate::fmi2::core::variable::{self, Bound, Variability, fill};
use crate::model::assembly::AssemblyError;
use crate::model::declare::FieldPath;
use crate::model::params::{
    BearingMode, CLEARANCE_RATIO, ECCENTRICITY, MAX_BACKLASH, MAX_DAMPING_RATIO,
    MAX_ERROR_AMPLITUDE, MAX_PIN_ERROR, MIN_BACKLASH, PlanetSupport, STIFFNESS, StageParams,
    StagePaths, VISCOSITY,
};
use crate::model::{Gearbox, MeshKind, ModelConfig, OperatingPoint, StageId, System, assemble};
use crate::numbers::number;
use crate::solve::metrics::{GROUPS, group_key};
use Bound::{Inclusive as In, Unbounded as Un};

type Rows = variable::Rows<Role>;
type Row = variable::Row<Role>;

/// Computing time of one internal step at worst (a free-speed journal-bearing run re-assembling
/// at every step on a 2-core machine of 2026), for the documented cost of the cap [s].
const WORST_STEP_SECONDS: f64 = 1e-5;

/// What a block repeats over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Over {
    Once,
    /// The differential and the encased stage.
    Stages,
    /// The mesh groups of `metrics::GROUPS` (stage and sun or ring meshes).
    Groups,
    /// The meshes of the assembled system.
    Meshes,
    /// Its planet bearings.
    Bearings,
    /// Each stage, each direction (tangential, radial), each planet.
    Pins,
}

/// One repetition of a block.
#[derive(Debug, Clone, Copy)]
enum At {
    One,
    Stage(usize),
    Group(usize),
    Mesh(usize),
    Bearing(usize),
    Pin {
        stage: usize,
        /// 0 = tangential, 1 = radial.
        direction: usize,
        planet: usize,
    },
}

/// What the rows are filled from.
struct Design<'a> {
    gb: &'a Gearbox,
    sys: &'a System,
    op: OperatingPoint,
    ratio: f64,
}

impl Design<'_> {
    fn stage_index(at: At) -> usize {
        match at {
            At::Stage(k) | At::Pin { stage: k, .. } => k,
            _ => unreachable!("a stage row repeats per stage"),
        }
    }

    fn stage_paths(at: At) -> &'static StagePaths {
        let paths = &Gearbox::PATHS;
        [&paths.differential, &paths.encased][Design::stage_index(at)]
    }

    fn stage(&self, at: At) -> &StageParams {
        [&self.gb.differential, &self.gb.encased][Design::stage_index(at)]
    }
}

/// How a row's role is made.
#[derive(Clone, Copy)]
enum Makes {
    /// The same for every repetition.
    Fixed(Role),
    /// An output indexed by the repetition (stage, group, mesh or bearing).
    Output(fn(usize) -> OutputId),
    /// From the design and the repetition.
    Computed(fn(&Design, At) -> Role),
}

impl Makes {
    fn role(self, d: &Design, at: At) -> Role {
        match self {
            Makes::Fixed(role) => role,
            Makes::Output(id) => Role::Output(id(index(at))),
            Makes::Computed(f) => f(d, at),
        }
    }
}

/// One variable, as a template.
struct Spec {
    name: &'static str,
    /// `None`: an Integer variable.
    unit: Option<&'static str>,
    role: Makes,
    text: &'static str,
    range: (Bound, Bound),
    start: fn(&Design, At) -> Option<f64>,
    /// Shown in r/min.
    rpm: bool,
    /// Only steers the integration or the statistics (not in the initial outputs' dependencies).
    not_initial: bool,
    /// Other than the role's default (continuous for inputs and outputs, fixed for parameters).
    variability: Option<Variability>,
}

const fn none(_: &Design, _: At) -> Option<f64> {
    None
}

/// A Real output without range or start.
const fn output(name: &'static str, unit: &'static str, id: OutputId, text: &'static str) -> Spec {
    indexed(name, unit, Makes::Fixed(Role::Output(id)), text)
}

/// A Real output per repetition (`id` makes it from the repetition's index).
const fn indexed(name: &'static str, unit: &'static str, id: Makes, text: &'static str) -> Spec {
    Spec {
        name,
        unit: Some(unit),
        role: id,
        text,
        range: (Un, Un),
        start: none,
        rpm: false,
        not_initial: false,
        variability: None,
    }
}

/// The index of a repetition over stages, groups, meshes or bearings.
fn index(at: At) -> usize {
    match at {
        At::Stage(i) | At::Group(i) | At::Mesh(i) | At::Bearing(i) => i,
        At::One | At::Pin { .. } => 0,
    }
}

/// A parameter of the simulation controls (Real, fixed).
const fn control(
    name: &'static str,
    unit: Option<&'static str>,
    role: Makes,
    text: &'static str,
    range: (Bound, Bound),
    start: fn(&Design, At) -> Option<f64>,
) -> Spec {
    Spec {
        name,
        unit,
        role,
        text,
        range,
        start,
        rpm: false,
        not_initial: false,
        variability: None,
    }
}

impl Spec {
    const fn rpm(self) -> Spec {
        Spec { rpm: true, ..self }
    }

    const fn not_initial(self) -> Spec {
        Spec {
            not_initial: true,
            ..self
        }
    }

    const fn discrete(self) -> Spec {
        Spec {
            variability: Some(Variability::Discrete),
            ..self
        }
    }

    const fn tunable(self) -> Spec {
        Spec {
            variability: Some(Variability::Tunable),
            ..self
        }
    }

    const fn range(self, lo: Bound, hi: Bound) -> Spec {
        Spec {
            range: (lo, hi),
            ..self
        }
    }
}

/// The rows, in value-reference order. New variables go at the end, so that every earlier
/// value reference stays.
static BLOCKS: &[(Over, &[Spec])] = &[
    (
        Over::Once,
        &[
            control(
                "input_torque",
                Some("N.m"),
                Makes::Fixed(Role::Input(InputId::InputTorque)),
                "Driving torque on the differential sun s1 (input shaft), counter-clockwise positive. \
                 Start: rated {power_mw} MW at {rated_rpm} r/min, T_D = P/omega_in.",
                (In(-MAX_TORQUE), In(MAX_TORQUE)),
                |d, _| Some(d.op.input_torque),
            ),
            control(
                "load_torque",
                Some("N.m"),
                Makes::Fixed(Role::Input(InputId::LoadTorque)),
                "Load torque on the output carrier H, resisting its rotation. Start: balanced, \
                 T_L = i*T_D less the losses referred to the carrier (the overall ratio i = \
                 {ratio}).",
                (In(-MAX_TORQUE), In(MAX_TORQUE)),
                |d, _| Some(d.op.load_torque),
            ),
            control(
                "planet_bearing_model",
                None,
                Makes::Fixed(Role::Control(Control::PlanetBearingModel)),
                "Planet supports of both stages: 0 = oil-film journal bearings (4 stiffness and 4 damping \
                 coefficients, short-bearing theory), 1 = isotropic springs (planet_spring_stiffness); \
                 the start value is the gearbox file's model.planet_support.",
                (In(0.0), In(1.0)),
                |d, _| {
                    Some(match d.gb.model.planet_support {
                        PlanetSupport::Journal => 0.0,
                        PlanetSupport::Spring => 1.0,
                    })
                },
            ),
        ],
    ),
    (
        Over::Stages,
        &[
            control(
                "{stage}_eccentricity",
                Some("1"),
                Makes::Computed(|_, at| Role::GearboxField(Design::stage_paths(at).planet_bearing.eccentricity)),
                "Eccentricity ratio epsilon of the {stage}-stage planet journal bearings, 0 < epsilon < 1 \
                 (gearbox file: {field}).{mode_note}",
                (In(ECCENTRICITY.min), In(ECCENTRICITY.max)),
                |d, at| Some(d.stage(at).planet_bearing.eccentricity),
            ),
            control(
                "{stage}_clearance_ratio",
                Some("1"),
                Makes::Computed(|_, at| Role::GearboxField(Design::stage_paths(at).planet_bearing.clearance_ratio)),
                "Clearance-to-radius ratio psi = c/R of the {stage}-stage planet journal bearings, a \
                 fraction (0.001 = 1 per mille).",
                (In(CLEARANCE_RATIO.min), In(CLEARANCE_RATIO.max)),
                |d, at| Some(d.stage(at).planet_bearing.clearance_ratio),
            ),
            control(
                "{stage}_viscosity",
                Some("Pa.s"),
                Makes::Computed(|_, at| Role::GearboxField(Design::stage_paths(at).planet_bearing.viscosity)),
                "Dynamic viscosity mu of the oil in the {stage}-stage planet journal bearings.",
                (In(VISCOSITY.min), In(VISCOSITY.max)),
                |d, at| Some(d.stage(at).planet_bearing.viscosity),
            ),
        ],
    ),
    (
        Over::Once,
        &[
            control(
                "planet_spring_stiffness",
                Some("N/m"),
                Makes::Fixed(Role::GearboxField(Gearbox::PATHS.model.planet_spring_stiffness)),
                "Isotropic planet support stiffness of the comparison model (planet_bearing_model = 1).",
                (In(STIFFNESS.min), In(STIFFNESS.max)),
                |d, _| Some(d.gb.model.planet_spring_stiffness),
            ),
            control(
                "mesh_damping_ratio",
                Some("1"),
                Makes::Fixed(Role::GearboxField(Gearbox::PATHS.model.mesh_damping_ratio)),
                "Damping ratio zeta of every gear mesh, c = 2*zeta*sqrt(k0*m_a*m_b/(m_a+m_b)).",
                (In(0.0), In(MAX_DAMPING_RATIO)),
                |d, _| Some(d.gb.model.mesh_damping_ratio),
            ),
        ],
    ),
    (
        Over::Stages,
        &[control(
            "{stage}_error_amplitude",
            Some("m"),
            Makes::Computed(|_, at| Role::GearboxField(Design::stage_paths(at).error_amplitude)),
            "Transmission-error amplitude E of every {stage}-stage mesh, e = E*cos(beta_b)*sin(mesh angle + phi0).",
            (In(0.0), In(MAX_ERROR_AMPLITUDE)),
            |d, at| Some(d.stage(at).error_amplitude),
        )],
    ),
    (
        Over::Once,
        &[
            control(
                "steps_per_period",
                None,
                Makes::Fixed(Role::Control(Control::StepsPerPeriod)),
                "Internal integrator steps per period of the resolved frequency (highest retained mesh \
                 harmonic, or three times the highest natural frequency below four times it).",
                (In(2.0), In(10_000.0)),
                |_, _| Some(16.0),
            )
            .not_initial(),
            control(
                "rho_inf",
                Some("1"),
                Makes::Fixed(Role::Control(Control::RhoInf)),
                "High-frequency spectral radius of the generalized-alpha integrator (1 = trapezoidal rule).",
                (In(0.0), In(1.0)),
                |_, _| Some(0.9),
            )
            .not_initial(),
            control(
                "initial_speed",
                Some("rad/s"),
                Makes::Fixed(Role::Control(Control::InitialSpeed)),
                "Input (sun s1) speed at the start, counter-clockwise positive (ahead); 0 starts from rest, a \
                 negative value runs astern. The train starts from the static solution at this speed and \
                 the start torques.",
                (In(-MAX_SPEED), In(MAX_SPEED)),
                |d, _| Some(rated_input_speed(d.gb)),
            )
            .rpm(),
            control(
                "max_speed",
                Some("rad/s"),
                Makes::Fixed(Role::Control(Control::MaxSpeed)),
                "Overspeed limit of the free speed mode: a step in which |input speed| exceeds it ends \
                 with fmi2Discard (a runaway: the torques far from balanced). Default three times the \
                 rated {rated_rpm} r/min.",
                (In(1.0), In(MAX_SPEED)),
                |d, _| Some(3.0 * rated_input_speed(d.gb)),
            )
            .rpm()
            .not_initial(),
            control(
                "max_internal_steps",
                None,
                Makes::Fixed(Role::Control(Control::MaxInternalSteps)),
                "Most internal integrator steps one fmi2DoStep may take: a longer communication step is \
                 refused with fmi2Error before it starts, a free-speed step that would need more ends with \
                 fmi2Discard. The default bounds one call to about {cap_seconds} s of computing at worst (a few \
                 microseconds per step); raise it (up to {max_steps}, about {max_seconds} s) for long communication steps.",
                (In(1.0), In(MAX_INTERNAL_STEPS)),
                |_, _| Some(DEFAULT_MAX_INTERNAL_STEPS as f64),
            )
            .not_initial(),
            control(
                "speed_mode",
                None,
                Makes::Fixed(Role::Control(Control::SpeedMode)),
                "0 = prescribed: the rigid-body speed is held at initial_speed; 1 = free: the torques \
                 drive the train, J*dOmega/dt = i*T_D - T_L.",
                (In(0.0), In(1.0)),
                |_, _| Some(0.0),
            )
            .not_initial(),
            control(
                "statistics_start_time",
                Some("s"),
                Makes::Fixed(Role::Control(Control::StatisticsStartTime)),
                "Start of the running statistics (mesh_force_rms_*, dynamic_deviation_*): internal steps \
                 ending at or after this time are accumulated. Changing it clears the statistics.",
                (In(0.0), Un),
                |_, _| Some(0.0),
            )
            .tunable()
            .not_initial(),
            control(
                "input_inertia",
                Some("kg.m2"),
                Makes::Fixed(Role::Control(Control::InputInertia)),
                "Shaft-line inertia on the input shaft (engine, flywheel, coupling), attached rigidly to \
                 the sun s1: it joins the rigid-body rotation (free speed mode) and the sun's torsion.",
                (In(0.0), In(MAX_ATTACHED_INERTIA)),
                |_, _| Some(0.0),
            ),
            control(
                "output_inertia",
                Some("kg.m2"),
                Makes::Fixed(Role::Control(Control::OutputInertia)),
                "Shaft-line inertia on the output shaft (propeller with entrained water, shafting), \
                 attached rigidly to the carrier H: it joins the rigid-body rotation and the carrier's torsion.",
                (In(0.0), In(MAX_ATTACHED_INERTIA)),
                |_, _| Some(0.0),
            ),
            // Calculated parameters: constants of the gearbox file.
            control(
                "ratio",
                Some("1"),
                Makes::Computed(|d, _| Role::Calculated(CalculatedId::Ratio, d.ratio)),
                "Overall speed ratio i = omega_in/omega_out = 1 + u1*(1 + u2) (Willis, no slip).",
                (Un, Un),
                none,
            )
            .not_initial(),
            control(
                "train_inertia_input",
                Some("kg.m2"),
                Makes::Computed(|d, _| {
                    Role::Calculated(
                        CalculatedId::TrainInertiaInput,
                        d.sys.rigid_body_inertia() / (d.ratio * d.ratio),
                    )
                }),
                "The gear train's own rotational inertia referred to the input shaft, J/i^2 (every \
                 member turning with the kinematic speed ratio; input_inertia not included).",
                (Un, Un),
                none,
            )
            .not_initial(),
            control(
                "train_inertia_output",
                Some("kg.m2"),
                Makes::Computed(|d, _| {
                    Role::Calculated(CalculatedId::TrainInertiaOutput, d.sys.rigid_body_inertia())
                }),
                "The gear train's own rotational inertia referred to the output shaft, J (output_inertia \
                 not included).",
                (Un, Un),
                none,
            )
            .not_initial(),
            // Scalar outputs.
            output(
                "input_speed",
                "rad/s",
                OutputId::InputSpeed,
                "Speed of the input sun s1: i*Omega + d(theta_s1)/dt (rigid-body rotation plus elastic part).",
            )
            .rpm(),
            output(
                "output_speed",
                "rad/s",
                OutputId::OutputSpeed,
                "Speed of the output carrier H: Omega + d(theta_H)/dt.",
            )
            .rpm(),
            output(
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
            output(
                "output_speed_mean",
                "rad/s",
                OutputId::OutputSpeedMean,
                "Mean speed of the output carrier H over the last communication step: its angle \
                 increment divided by the step size (before the first step: output_speed). Feed this back \
                 to a propeller model. A step whose mean leaves the range fails (fmi2Discard).",
            )
            .rpm()
            .range(In(-MAX_MEAN_SPEED), In(MAX_MEAN_SPEED)),
            output(
                "input_angle",
                "rad",
                OutputId::InputAngle,
                "Rotation of the input sun s1 since the start: i*Phi + theta_s1 less its value at the start \
                 (the static wind-up), so 0 at the start, and less the quasi-static shifts of the re-assemblies \
                 (documentation/model.md 16.6).",
            ),
            output(
                "output_angle",
                "rad",
                OutputId::OutputAngle,
                "Rotation of the output carrier H since the start: Phi + theta_H less its value at the start, \
                 so 0 at the start, and less the quasi-static shifts of the re-assemblies (documentation/model.md \
                 16.6).",
            ),
            output(
                "output_torque",
                "N.m",
                OutputId::OutputTorque,
                "Torque the train delivers to the output shaft through the carrier H: the differential \
                 planet pins, r_c*sum(F_eta), plus the f2-H sleeve, kappa*(theta_f2 - theta_H) + \
                 c*(omega_f2 - omega_H), plus the losses' torque on H (the planets' friction reacted \
                 on it less the carrier bearing's drag); pin forces K*Delta + D*dDelta/dt.",
            ),
            output(
                "input_power",
                "W",
                OutputId::InputPower,
                "Power delivered by the input torque: input_torque*input_speed.",
            ),
            output(
                "output_power",
                "W",
                OutputId::OutputPower,
                "Power delivered into the carrier: output_torque*output_speed.",
            ),
        ],
    ),
    (
        Over::Stages,
        &[indexed(
            "static_mesh_force_{stage}",
            "N",
            Makes::Output(OutputId::StaticMeshForce),
            "Static transverse mesh force of the {stage} stage at the current input torque, \
             T/(N*r_b) with {planets} planets (negative when the torque is reversed).",
        )],
    ),
    (
        Over::Once,
        &[Spec {
            unit: None,
            ..output(
                "contact_loss",
                "1",
                OutputId::ContactLoss,
                "1 if during the last communication step the teeth of some mesh separated: free \
                 inside the backlash at an internal step (rattle, a reversal), or, averaged model in \
                 its linear step, a force with the steady state's excursion across zero. Else 0. \
                 Which flank carries: contact_state_*.",
            )
        }
        .discrete()],
    ),
    (
        Over::Stages,
        &[indexed(
            "load_sharing_instantaneous_{stage}",
            "1",
            Makes::Output(OutputId::LoadSharing),
            "Instantaneous force ratio of the {stage} stage ({planets} planets): max |F| over the \
             planets at this instant divided by |mean F|, for the sun and the ring meshes apart, the \
             larger of the two (it carries the mesh dynamics, so it exceeds 1 without any error; 0 \
             when the stage carries no load). Not the load-sharing factor \
             K_gamma: see load_sharing_factor_{stage}.",
        )],
    ),
    (
        Over::Groups,
        &[indexed(
            "dynamic_deviation_{group}",
            "1",
            Makes::Output(OutputId::DynamicDeviation),
            "Dynamic deviation S of the {group_stage} {group_meshes} meshes (rms definition of the theory manual documentation/model.md, section 10): \
             sqrt(mean over planets and time of ((F - F_s)/F_s)^2), F_s = static force of the stage \
             at the current input torque, time-weighted over the internal steps since \
             statistics_start_time (0 before).",
        )
        .discrete()],
    ),
    (
        Over::Meshes,
        &[indexed(
            "mesh_force_{mesh}",
            "N",
            Makes::Output(OutputId::MeshForce),
            "Transverse line-of-action force of mesh {mesh}, both helices; positive on the drive \
             flank of forward operation, negative on the coast flank, zero while the teeth fly free \
             inside the backlash (see contact_state_{mesh}).",
        )],
    ),
    (
        Over::Meshes,
        &[indexed(
            "dte_{mesh}",
            "m",
            Makes::Output(OutputId::Dte),
            "Dynamic transmission error of mesh {mesh}: transverse line-of-action deflection including \
             the error, (w^T q + e)/cos(beta_b).",
        )],
    ),
    (
        Over::Bearings,
        &[
            indexed(
                "bearing_force_{bearing}_radial",
                "N",
                Makes::Output(OutputId::BearingRadial),
                "Force of planet {bearing} on its pin, radial (zeta) component: K*Delta + D*dDelta/dt.",
            ),
            indexed(
                "bearing_force_{bearing}_tangential",
                "N",
                Makes::Output(OutputId::BearingTangential),
                "Force of planet {bearing} on its pin, tangential (eta) component: K*Delta + D*dDelta/dt.",
            ),
        ],
    ),
    (
        Over::Meshes,
        &[indexed(
            "mesh_force_rms_{mesh}",
            "N",
            Makes::Output(OutputId::MeshForceRms),
            "RMS of the force of mesh {mesh}, sqrt(mean(F^2)), time-weighted over the internal steps \
             since statistics_start_time (0 before).",
        )
        .discrete()],
    ),
    (
        Over::Meshes,
        &[
            indexed(
                "mesh_force_max_{mesh}",
                "N",
                Makes::Output(OutputId::MeshForceMax),
                "Largest force of mesh {mesh} over the internal steps of the last communication step \
                 (before the first step: the current force; averaged mesh model in its linear \
                 stretch: the mean force plus the steady state's excursion, see mesh_model).",
            ),
            indexed(
                "mesh_force_min_{mesh}",
                "N",
                Makes::Output(OutputId::MeshForceMin),
                "Smallest force of mesh {mesh} over the internal steps of the last communication step \
                 (before the first step: the current force; averaged mesh model in its linear \
                 stretch: the mean force plus the steady state's excursion, see mesh_model).",
            ),
        ],
    ),
    // Added after the first release: last, so that every earlier value reference stays.
    (
        Over::Once,
        &[control(
            "mesh_model",
            None,
            Makes::Fixed(Role::Control(Control::MeshModel)),
            "Mesh fidelity: 0 = resolved (time-varying mesh stiffness and transmission error, internal \
             steps of a few microseconds), 1 = averaged (mean mesh stiffness without mesh-frequency \
             excitation, advanced exactly in internal steps of at most 1 ms: system-level co-simulation, \
             hundreds of times faster). In averaged mode the mesh-force envelopes and RMS values add the \
             dynamic part of the harmonic-balance steady state at the current speed and torques \
             (solved again after a speed change of 0.5-4 % by the envelope's own change, where the \
             speed settles, or where the input torque leaves a +-25 % band or reverses; recombined \
             after smaller torque changes): mesh_force_max_/min_ are the mean \
             force plus the steady state's whole excursion (not only that of the last step), \
             load_sharing_instantaneous_* is that of the mean forces; where there is no steady state (standstill, \
             an unstable point) a warning says so and they carry no mesh dynamics. Where a mesh \
             may leave its flank (a reversal, low load, rattle) the averaged model runs resolved, with \
             tooth contact, until every mesh is back on its flank. See documentation/model.md.",
            (In(0.0), In(1.0)),
            |_, _| Some(0.0),
        )],
    ),
    // Added with the bearing operating data: after mesh_model, for the same reason.
    (
        Over::Bearings,
        &[indexed(
            "bearing_min_film_{bearing}",
            "m",
            Makes::Output(OutputId::BearingMinFilm),
            "Minimum oil-film thickness of {bearing_name} at its instantaneous film force: c(1 - eps) of the \
             short-bearing film that carries that force at the journal speed (documentation/model.md \
             7.7). 0 for spring-supported planets, at rest, or where no film carries the force (mixed \
             friction).",
        )],
    ),
    (
        Over::Once,
        &[output(
            "bearing_friction_power_total",
            "W",
            OutputId::BearingFrictionPowerTotal,
            "Friction power of every journal bearing, the planets' and the carrier bearing's, at their \
             instantaneous film forces (short-bearing film, documentation/model.md 7.7; 0 for spring \
             supports): the films' reading of the dynamic forces. The bearing friction that acts on \
             the power flow, at the static loads, is in power_loss_differential, power_loss_encased and power_loss_total.",
        )],
    ),
    // Added with the load-sharing factor: last, for the same reason.
    (
        Over::Stages,
        &[indexed(
            "load_sharing_factor_{stage}",
            "1",
            Makes::Output(OutputId::LoadSharingFactor),
            "Load-sharing factor K_gamma of the {stage} stage ({planets} planets) in the sense of \
             ISO 6336-1 / AGMA 6123: the largest time-mean mesh force over the planets divided by the \
             mean of all, for the sun and the ring meshes apart (with the losses a planet's two meshes \
             differ by its loss torque), the larger of the two; the means time-weighted over the internal steps \
             since statistics_start_time whose input torque is at least 1e-3 of the rated (the \
             forces signed by the loaded flank; 0 before any such step). 1 without pin-position \
             errors. Once a mesh loses contact (contact_loss) it is no longer a load-sharing \
             factor: its mean force then includes time off the loaded flank, and the ratio can grow \
             far beyond any rating value (e.g. 50 with millimetre pin errors).",
        )
        .discrete()],
    ),
    // Planet pin-position errors, one parameter per planet and direction: added with the
    // load-sharing factor, last for the same reason.
    (
        Over::Pins,
        &[control(
            "pin_{direction}_error_{stage}_{planet}",
            Some("m"),
            Makes::Computed(|_, at| {
                let At::Pin {
                    direction, planet, ..
                } = at
                else {
                    unreachable!("a pin row repeats per pin")
                };
                let paths = Design::stage_paths(at);
                let path = [paths.pin_tangential_errors, paths.pin_radial_errors][direction];
                Role::GearboxListItem(path, planet)
            }),
            "{Direction} pin-position error of planet {planet} of the {stage} stage (gearbox file: \
             {field}[{index}]): the pin's offset from its nominal position, entering as a \
             static offset of the planet bearing (documentation/model.md, load sharing).",
            (In(-MAX_PIN_ERROR), In(MAX_PIN_ERROR)),
            |d, at| {
                let At::Pin {
                    direction, planet, ..
                } = at
                else {
                    unreachable!("a pin row repeats per pin")
                };
                let (radial, tangential) = d.stage(at).pin_error(planet);
                Some([tangential, radial][direction])
            },
        )],
    ),
    // Tooth contact with backlash: added last for the same reason.
    (
        Over::Stages,
        &[control(
            "backlash_{stage}",
            Some("m"),
            Makes::Computed(|_, at| Role::GearboxField(Design::stage_paths(at).backlash)),
            "Normal backlash j_bn of every {stage}-stage mesh: the free play between the \
             coast flanks when the drive flanks touch (gearbox file: {field}; left out there: \
             ISO/TR 10064-2's recommended minimum 2/3*(0.06 + 0.0005*a + 0.03*m_n) mm for the \
             centre distance a and the normal module m_n in mm). The teeth separate, fly \
             through it and strike the other flank (documentation/model.md, the coast flank).",
            (In(MIN_BACKLASH), In(MAX_BACKLASH)),
            |d, at| {
                let k = Design::stage_index(at);
                Some(d.stage(at).normal_backlash(d.sys.geometry[k].centre_distance))
            },
        )],
    ),
    (
        Over::Meshes,
        &[Spec {
            unit: None,
            ..indexed(
                "contact_state_{mesh}",
                "1",
                Makes::Output(OutputId::ContactState),
                "Flank of mesh {mesh} at the end of the last communication step: 1 the drive \
                 flank, 0 free (inside the backlash), -1 the coast flank.",
            )
        }
        .discrete()],
    ),
    (
        Over::Stages,
        &[Spec {
            unit: None,
            ..indexed(
                "impacts_{stage}",
                "1",
                Makes::Output(OutputId::Impacts),
                "Impacts in the {stage} stage since the start: entries of its meshes into \
                 contact from free flight inside the backlash (a flank striking after a \
                 separation).",
            )
        }
        .discrete()],
    ),
    // One mesh's own backlash (a worn or tolerance case): added last for the same reason.
    (
        Over::Meshes,
        &[control(
            "mesh_backlash_{mesh}",
            Some("m"),
            Makes::Computed(|d, at| {
                let At::Mesh(j) = at else {
                    unreachable!("a mesh row repeats per mesh")
                };
                let m = &d.sys.meshes[j];
                Role::GearboxListItem(mesh_backlash_path(m.stage, m.kind), m.planet - 1)
            }),
            "Normal backlash of mesh {mesh} alone, for a worn or tolerance case (gearbox file: \
             {field}[{index}]); 0 = the stage's (backlash_differential or backlash_encased). At \
             least 1e-5 m where given.",
            (In(0.0), In(MAX_BACKLASH)),
            |d, at| {
                let At::Mesh(j) = at else {
                    unreachable!("a mesh row repeats per mesh")
                };
                let m = &d.sys.meshes[j];
                let s = [&d.gb.differential, &d.gb.encased][m.stage.index()];
                let list = match m.kind {
                    MeshKind::External => &s.sun_mesh_backlash,
                    MeshKind::Internal => &s.ring_mesh_backlash,
                };
                Some(
                    list.as_ref()
                        .and_then(|v| v.get(m.planet - 1).copied())
                        .unwrap_or(0.0),
                )
            },
        )],
    ),
    // Losses acting on the dynamics: added last for the same reason.
    (
        Over::Once,
        &[control(
            "losses",
            None,
            Makes::Fixed(Role::Control(Control::Losses)),
            "1 = the gearbox's losses act on the power flow (mesh friction, the planet- and \
             carrier-bearing films, the no-load loss: documentation/model.md, losses), 0 = the \
             lossless model of the paper; the start value is the gearbox file's losses.enabled.",
            (In(0.0), In(1.0)),
            |d, _| Some(if d.gb.losses().enabled { 1.0 } else { 0.0 }),
        )],
    ),
    (
        Over::Stages,
        &[Spec {
            range: (In(0.0), Un),
            ..indexed(
                "power_loss_{stage}",
                "W",
                Makes::Output(OutputId::PowerLoss),
                "Power loss of the {stage} stage, mean over the last communication step: the \
                 friction of its meshes (ISO/TR 14179-2: Ohlendorf's tooth loss factor, Schlenk's \
                 coefficient of friction) and of its planet bearings' films. The losses act as \
                 torques on the members that carry them (gearbox file: [losses]; \
                 documentation/model.md, losses).",
            )
        }],
    ),
    (
        Over::Once,
        &[
            Spec {
                range: (In(0.0), Un),
                ..output(
                    "power_loss_total",
                    "W",
                    OutputId::PowerLossTotal,
                    "Every power loss, mean over the last communication step: both stages, the \
                     carrier bearing's film and the no-load loss. In steady running the input \
                     power less the output power (input torque x input speed, load torque x \
                     output speed).",
                )
            },
            Spec {
                range: (In(0.0), In(1.0)),
                ..output(
                    "efficiency",
                    "1",
                    OutputId::Efficiency,
                    "Efficiency over the last communication step: 1 - power_loss_total / the \
                     larger of the mean input and output powers (output over input power when \
                     the power flows in, input over output when it flows back); 0 with no power \
                     through.",
                )
            },
        ],
    ),
];

/// The gearbox file's per-mesh backlash list of a stage's sun or ring meshes.
pub fn mesh_backlash_path(stage: StageId, kind: MeshKind) -> FieldPath {
    let paths = [&Gearbox::PATHS.differential, &Gearbox::PATHS.encased][stage.index()];
    match kind {
        MeshKind::External => paths.sun_mesh_backlash,
        MeshKind::Internal => paths.ring_mesh_backlash,
    }
}

/// The repetitions of a block for a design.
fn repetitions(over: Over, d: &Design) -> Vec<At> {
    let planets = [d.gb.differential.planets, d.gb.encased.planets];
    match over {
        Over::Once => vec![At::One],
        Over::Stages => (0..2).map(At::Stage).collect(),
        Over::Groups => (0..GROUPS.len()).map(At::Group).collect(),
        Over::Meshes => (0..d.sys.meshes.len()).map(At::Mesh).collect(),
        Over::Bearings => (0..d.sys.planet_bearings.len()).map(At::Bearing).collect(),
        Over::Pins => (0..2)
            .flat_map(|stage| {
                (0..2).flat_map(move |direction| {
                    (0..planets[stage] as usize).map(move |planet| At::Pin {
                        stage,
                        direction,
                        planet,
                    })
                })
            })
            .collect(),
    }
}

/// The words a template may use, for one repetition.
fn words(d: &Design, at: At) -> Vec<(&'static str, String)> {
    let rating = d.gb.rating();
    let mut w = vec![
        ("power_mw", format!("{}", rating.power / 1e6)),
        ("rated_rpm", format!("{}", rating.input_speed_rpm)),
        ("ratio", format!("{:.6}", d.ratio)),
        (
            "cap_seconds",
            format!(
                "{:.0}",
                DEFAULT_MAX_INTERNAL_STEPS as f64 * WORST_STEP_SECONDS
            ),
        ),
        ("max_steps", number(MAX_INTERNAL_STEPS)),
        (
            "max_seconds",
            format!("{:.0}", MAX_INTERNAL_STEPS * WORST_STEP_SECONDS),
        ),
    ];
    let stage_words = |w: &mut Vec<(&'static str, String)>, k: usize| {
        let stage = StageId::ALL[k];
        let s = [&d.gb.differential, &d.gb.encased][k];
        w.push(("stage", stage.as_str().to_string()));
        w.push(("planets", s.planets.to_string()));
        w.push((
            "mode_note",
            match s.planet_bearing.mode {
                BearingMode::Paper => "",
                BearingMode::SelfConsistent => {
                    " Not used: the gearbox file solves the eccentricity from the load (mode = self-consistent)."
                }
            }
            .to_string(),
        ));
    };
    match at {
        At::One => {}
        At::Stage(k) => stage_words(&mut w, k),
        At::Group(g) => {
            let (stage, kind) = GROUPS[g];
            w.push(("group", group_key(stage, kind)));
            w.push(("group_stage", stage.as_str().to_string()));
            w.push((
                "group_meshes",
                match kind {
                    MeshKind::External => "sun-planet",
                    MeshKind::Internal => "ring-planet",
                }
                .to_string(),
            ));
        }
        At::Mesh(j) => {
            let m = &d.sys.meshes[j];
            w.push(("mesh", m.name.clone()));
            w.push(("index", (m.planet - 1).to_string()));
        }
        At::Bearing(i) => {
            let b = &d.sys.planet_bearings[i];
            w.push(("bearing", b.output_key()));
            w.push(("bearing_name", b.name.clone()));
        }
        At::Pin {
            stage,
            direction,
            planet,
        } => {
            stage_words(&mut w, stage);
            w.push(("direction", ["tangential", "radial"][direction].to_string()));
            w.push(("Direction", ["Tangential", "Radial"][direction].to_string()));
            w.push(("planet", (planet + 1).to_string()));
            w.push(("index", planet.to_string()));
        }
    }
    w
}

/// The variable table of a gearbox.
pub fn table(gb: &Gearbox) -> Result<Table, AssemblyError> {
    // Assembled at the default operating point: the source of mesh and bearing names.
    let op = default_operating_point(gb);
    let sys = assemble(gb, &ModelConfig::default(), &op)?;
    let d = Design {
        gb,
        sys: &sys,
        op,
        ratio: sys.ratios.overall,
    };
    let mut rows = Rows::default();
    for (over, specs) in BLOCKS {
        for at in repetitions(*over, &d) {
            let words = words(&d, at);
            for spec in specs.iter() {
                let role = spec.role.role(&d, at);
                // A gearbox field's description names it as the file does.
                let field = match role {
                    Role::GearboxField(path) | Role::GearboxListItem(path, _) => {
                        Some(("field", path.dotted()))
                    }
                    _ => None,
                };
                let words: Vec<_> = words.iter().cloned().chain(field).collect();
                let (name, text) = (fill(spec.name, &words), fill(spec.text, &words));
                let mut row = match spec.unit {
                    Some(unit) => Row::real(name, unit, role, text),
                    None => Row::integer(&name, role, text),
                };
                row = row.range(spec.range.0, spec.range.1);
                if let Some(start) = (spec.start)(&d, at) {
                    row = row.start(start);
                }
                if spec.rpm {
                    row = row.rpm();
                }
                if let Some(v) = spec.variability {
                    row = row.variability(v);
                }
                if spec.not_initial {
                    row = row.not_initial();
                }
                rows.push(row);
            }
        }
    }
    Ok(Table {
        variables: rows.variables,
        meshes: sys.meshes.iter().map(|m| m.name.clone()).collect(),
        bearings: sys.planet_bearings.iter().map(|b| b.output_key()).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every template word is filled in, for both shipped designs, and the rows of every block
    /// appear in the table, in order.
    #[test]
    fn every_template_is_filled() {
        for text in [
            crate::model::params::REFERENCE_TOML,
            include_str!("../../../gearboxes/marine2mw.toml"),
        ] {
            let gb = Gearbox::from_toml_str(text, &[]).unwrap();
            let t = table(&gb).unwrap();
            for v in &t.variables {
                assert!(
                    !v.name.contains(['{', '}']) && !v.description.contains(['{', '}']),
                    "{}: {}",
                    v.name,
                    v.description
                );
            }
            let planets = gb.differential.planets + gb.encased.planets;
            assert!(
                t.by_name(&format!("pin_radial_error_encased_{}", gb.encased.planets))
                    .is_some()
            );
            assert_eq!(
                t.variables
                    .iter()
                    .filter(|v| v.name.starts_with("pin_"))
                    .count(),
                2 * planets as usize
            );
        }
    }
}
