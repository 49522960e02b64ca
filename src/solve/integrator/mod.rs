//! Time integration of the gearbox: the solver the FMU drives inside every communication step.
//!
//! * The motion is split into the rigid-body rotation of the train (carrier angle Φ and speed
//!   Ω, driven by i·T_D − T_L through the total inertia J = rᵀMr referred to the carrier,
//!   attached shaft-line inertias included) and the elastic part d, driven by the projected
//!   force P F = F − M r (rᵀF)/J and the mesh error excitation. Mesh angles follow the
//!   integrated rotation in either direction: φ_j = Z_j Φ − 2πγ_j with Z_1 = Z_s1(i − 1),
//!   Z_2 = Z_r2 mesh radians per carrier radian. The Euler force of a changing carrier speed on
//!   the rotating frame is neglected.
//! * The elastic part is integrated by generalized-α (`galpha`), second order, unconditionally
//!   stable, with user-set ρ∞.
//! * What is linear in the inputs acts at every internal step: the input and load torques (with
//!   optional linear ramps) and the centrifugal planet force Ω²·f_c enter the force vector
//!   through fixed projected basis vectors. Only the genuinely nonlinear dependencies wait for a
//!   re-assembly (`reassembly.rs`): the oil-film coefficients and carrier-bearing terms on the
//!   speed, the bearing orientation (and the self-consistent eccentricity) on the load, the
//!   gyroscopic terms on the speed. A re-assembly carries the elastic state over
//!   quasi-statically (the change of the static deflection is added), so no output steps.
//! * Time is t_start + k·h with an integer k: `advance(duration)` covers the interval exactly
//!   with h = duration / ceil(duration / h_nominal), re-planned after a re-assembly.

mod cyclic;
mod exact;
mod fidelity;
mod reassembly;

use super::galpha::{Contact, GeneralizedAlpha, LinearModel, MeshTerm, OtherTerm};
use crate::model::dofs::THETA;
use crate::model::losses::LossPowers;
use crate::model::schema::number;
use crate::model::{
    Gearbox, ModelConfig, OperatingPoint, PlanetSupport, StageId, System, assemble, statics,
};
use nalgebra::DVector;
use std::f64::consts::PI;

/// How the input speed evolves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SpeedMode {
    /// The rigid-body speed is held at its initial value (the paper's constant-speed setting).
    Prescribed,
    /// The rigid-body rotation is driven by the input and load torques.
    Free,
}

/// The mesh fidelity of the time integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum MeshModel {
    /// Time-varying mesh stiffness and transmission error, resolved by the step rule.
    Resolved,
    /// Mean mesh stiffness without mesh-frequency excitation: the model is linear apart from
    /// its films and is advanced exactly (matrix exponential, `AveragedStep`) in steps of at
    /// most `AVERAGED_MAX_STEP`, for system-level simulation (`edgt simulate --mesh-model
    /// averaged`, the FMU's `mesh_model = 1`). In the drivetrain scenarios of
    /// tests/model/averaged.rs (a torque step and a run-up, with and without losses) the shaft
    /// speeds agree with `Resolved` within 1e-4, the mean mesh forces and the step-mean output
    /// torque within 0.2 % (the run-up's torque 0.07 % of its peak); through a reversal both
    /// rattle, chaotically, and agree on the shaft line's time scale only (speed 1e-3, output
    /// torque over 50 ms 0.5 %). The statistics of the mesh dynamics are not part of the run
    /// (the CLI and the FMU take them from the harmonic balance, `solve::envelope`).
    Averaged,
}

/// How the averaged mesh model takes its exact step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum AveragedStep {
    /// In the axisymmetric subspace where the assembly leaves it invariant (`cyclic.rs`), with
    /// the planet films following the speed and the load; the whole system otherwise.
    #[default]
    Axisymmetric,
    /// Always the whole system, its films re-assembled in steps of `Settings::speed_tolerance`
    /// (the implementation before the subspace; kept as the benchmarks' baseline and the
    /// subspace's reference in the tests).
    Full,
}

/// Longest internal step of the averaged mesh model [s] (re-assembly checks and the rigid-body
/// speed update happen at this interval in free speed mode).
pub const AVERAGED_MAX_STEP: f64 = 1e-3;

/// Integrator controls.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    /// Steps per period of the resolved frequency (see `Simulator::nominal_step`).
    pub steps_per_period: usize,
    /// High-frequency spectral radius ρ∞ ∈ [0, 1]; 1 is the trapezoidal (average acceleration) rule.
    pub rho_inf: f64,
    pub speed_mode: SpeedMode,
    pub mesh_model: MeshModel,
    #[serde(default)]
    pub averaged_step: AveragedStep,
    /// Relative change of the carrier speed that triggers a re-assembly (relative to the speed,
    /// but at least to the speed at which the fastest journal reaches the low-speed hold).
    pub speed_tolerance: f64,
    /// Change of a planet-bearing load that triggers a re-assembly: its direction in rad, and
    /// (self-consistent bearings) its magnitude relative to the larger of old and new.
    pub load_tolerance: f64,
    /// Whether a re-assembly of the whole system carries the elastic state over
    /// quasi-statically (`reassembly.rs`: the assembled terms jump, the static deflection jumps
    /// with them). Without, the state is kept: with a small `speed_tolerance` and
    /// `load_tolerance` that approaches films following the speed and the load continuously,
    /// which the averaged model's axisymmetric step has exactly (the reference of its tests).
    #[serde(default = "default_transfer")]
    pub quasi_static_transfer: bool,
    /// Overspeed limit: a free-speed step beyond this |input speed| [rad/s] ends the advance with
    /// `SimError::Overspeed`.
    pub max_input_speed: f64,
    /// Most internal steps one `advance` may take.
    pub max_steps: u64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            steps_per_period: 16,
            rho_inf: 0.9,
            speed_mode: SpeedMode::Prescribed,
            mesh_model: MeshModel::Resolved,
            averaged_step: AveragedStep::Axisymmetric,
            speed_tolerance: 0.005,
            load_tolerance: 0.01,
            quasi_static_transfer: true,
            max_input_speed: f64::INFINITY,
            max_steps: MAX_STEPS_PER_ADVANCE,
        }
    }
}

fn default_transfer() -> bool {
    true
}

impl Settings {
    pub fn validate(&self) -> Result<(), SimError> {
        if !(2..=10_000).contains(&self.steps_per_period) {
            return Err(SimError::StepsPerPeriod {
                value: self.steps_per_period,
            });
        }
        if !(self.rho_inf >= 0.0 && self.rho_inf <= 1.0) {
            return Err(SimError::OutOfRange {
                name: "rho_inf",
                value: self.rho_inf,
                range: "0 <= rho_inf <= 1",
            });
        }
        for (name, v) in [
            ("speed tolerance", self.speed_tolerance),
            ("load tolerance", self.load_tolerance),
        ] {
            if !(v > 0.0 && v < 1.0) {
                return Err(SimError::OutOfRange {
                    name,
                    value: v,
                    range: "0 < value < 1",
                });
            }
        }
        if !(self.max_input_speed > 0.0) {
            return Err(SimError::NotAllowed {
                name: "max input speed",
                value: self.max_input_speed,
                allowed: "> 0 rad/s",
            });
        }
        if self.max_steps == 0 {
            return Err(SimError::NoSteps);
        }
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error(
        "the response diverged at t = {} s (parametric instability or an unstable operating point)",
        number(*time)
    )]
    Diverged { time: f64 },
    /// A re-plan inside an interval needs more internal steps than allowed: the speed ran away.
    #[error(
        "at t = {} s the carrier speed reached {} rad/s and the interval needs more than {limit} \
         internal steps (a runaway: the torques are far from balanced)",
        number(*time),
        number(*speed)
    )]
    StepLimit { time: f64, speed: f64, limit: u64 },
    /// The input speed went beyond `Settings::max_input_speed` in free speed mode.
    #[error(
        "the input speed reached {} rad/s at t = {} s, beyond the limit of {} rad/s (a runaway: \
         the torques are far from balanced)",
        number(*speed),
        number(*time),
        number(*limit)
    )]
    Overspeed { time: f64, speed: f64, limit: f64 },
    /// The observer of [`Simulator::advance_while`] stopped the run after the step ending at
    /// `time`.
    #[error("the run was interrupted at t = {} s", number(*time))]
    Interrupted { time: f64 },
    /// A setting outside its range; `range` follows "the allowed range" (e.g. "0 < value < 1").
    #[error("{name} = {} is outside the allowed range {range}", number(*value))]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    /// A setting or argument that breaks a condition; `allowed` follows "the allowed range: "
    /// (e.g. "finite and > 0", "a finite value [N·m]").
    #[error("{name} = {} is outside the allowed range: {allowed}", number(*value))]
    NotAllowed {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
    /// `Settings::steps_per_period` outside 2..=10000.
    #[error("steps per period = {value} is outside the allowed range 2 to 10000")]
    StepsPerPeriod { value: usize },
    /// `Settings::max_steps` = 0.
    #[error("max steps = 0 is outside the allowed range: at least 1")]
    NoSteps,
    /// A saved state whose vectors do not match the model's number of coordinates.
    #[error("saved state has {saved} coordinates, the model has {model}")]
    StateSize { saved: usize, model: usize },
    /// A saved state with a NaN or infinite value.
    #[error("saved state has a value that is NaN or infinite")]
    StateNotFinite,
    /// An interval that needs more internal steps than `Settings::max_steps` (refused before any
    /// step is taken).
    #[error(
        "the interval of {} s needs {steps} internal steps (more than {limit}); \
         advance in shorter intervals",
        number(*duration)
    )]
    TooManySteps {
        duration: f64,
        steps: u64,
        limit: u64,
    },
    #[error("model: {0}")]
    Assembly(#[from] crate::model::assembly::AssemblyError),
    #[error("model: {0}")]
    Statics(#[from] crate::model::statics::StaticError),
    /// The natural frequencies the step rule resolves could not be computed.
    #[error("model: the natural frequencies for the step rule: {0}")]
    Modal(#[from] crate::model::modes::ModalError),
}

impl SimError {
    /// Whether the error refuses an input (settings, a saved state, torques, the interval)
    /// before anything changed, as opposed to a failure of the model or of the integration.
    pub fn is_rejected_input(&self) -> bool {
        match self {
            SimError::OutOfRange { .. }
            | SimError::NotAllowed { .. }
            | SimError::StepsPerPeriod { .. }
            | SimError::NoSteps
            | SimError::StateSize { .. }
            | SimError::StateNotFinite
            | SimError::TooManySteps { .. } => true,
            SimError::Diverged { .. }
            | SimError::StepLimit { .. }
            | SimError::Overspeed { .. }
            | SimError::Interrupted { .. }
            | SimError::Assembly(_)
            | SimError::Statics(_)
            | SimError::Modal(_) => false,
        }
    }
}

/// Mesh deflection beyond which the response is declared divergent [m] (200–1300× the static
/// mesh deflections of the reference gearbox at rated torque).
pub const DIVERGENCE_DEFLECTION: f64 = 1e-2;
/// Internal steps one step plan may take (a guard against a runaway free speed).
pub const MAX_STEPS_PER_ADVANCE: u64 = 50_000_000;
/// Natural frequencies up to this multiple of the highest retained mesh harmonic are resolved.
const MODAL_BAND: f64 = 4.0;
/// Oversampling of those natural frequencies relative to `steps_per_period`: lightly damped
/// resonances turn the O((ωh)²) period error into amplitude error, so the modes in the band get
/// three times the steps of the mesh harmonic.
const MODAL_OVERSAMPLING: f64 = 3.0;

/// The integrator state that defines the future (what an FMU state must hold).
#[derive(
    Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, postcard_schema::Schema,
)]
pub struct State {
    pub time: f64,
    /// Carrier angle Φ of the rigid-body rotation [rad] and its speed Ω [rad/s].
    pub carrier_angle: f64,
    pub carrier_speed: f64,
    pub d: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    /// C v + K(t) d − F(t) at the current time (generalized-α history term).
    pub history: Vec<f64>,
    /// Torques at `torque_time` and their rates: T(t) = T + rate·(t − torque_time) [N·m, N·m/s].
    pub input_torque: f64,
    pub load_torque: f64,
    pub input_torque_rate: f64,
    pub load_torque_rate: f64,
    pub torque_time: f64,
    /// Carrier speed, input speed and torques at which the speed- and load-dependent terms were
    /// last assembled (the input speed is kept as given, so a restored state re-assembles exactly).
    pub assembled_speed: f64,
    pub assembled_input_speed: f64,
    pub assembled_input_torque: f64,
    pub assembled_load_torque: f64,
    /// Carrier speed and input torque of the loss model (`System::losses`): the assembly's,
    /// or where the averaged model steps in the axisymmetric subspace, the point at which it
    /// last renewed the losses (`reassembly.rs`).
    pub loss_speed: f64,
    pub loss_input_torque: f64,
    /// Whether the losses were renewed at that point since the assembly (`assemble`'s own
    /// model and a renewed one at the same point may differ in the last bits).
    pub losses_renewed: bool,
    /// Undamped natural frequencies used by the step rule [Hz] and the carrier speed they were
    /// computed at (they are refreshed less often than the assembly).
    pub natural_frequencies: Vec<f64>,
    pub modal_speed: f64,
    pub steps: u64,
    pub reassemblies: u64,
    /// The shaft angles' (input, output) accumulated shifts by the quasi-static transfers of
    /// the re-assemblies [rad]: displacement the transfer sets, not motion the shafts make.
    pub transfer_angles: [f64; 2],
    /// The flank every mesh is on: 1 drive, 0 free (inside the backlash), −1 coast.
    pub contact: Vec<i8>,
    /// Entries into contact from free flight so far, per mesh.
    pub impacts: Vec<u64>,
    /// The averaged model is in a resolved stretch (`fidelity.rs`), since `resolved_since`.
    pub resolving: bool,
    pub resolved_since: f64,
}

/// What an observer sees after every step.
pub struct StepView<'a> {
    pub time: f64,
    /// The system as assembled for this step (bearing coefficients follow re-assemblies; in the
    /// averaged model's axisymmetric step the planet bearings carry the films of the moment,
    /// the matrices those of the reference assembly).
    pub system: &'a System,
    /// Transverse mesh forces of both helices [N], in the order of `System::meshes`.
    pub mesh_forces: &'a [f64],
    /// Normal-plane mesh deflections w_jᵀq + e_j [m].
    pub mesh_deflections: &'a [f64],
    pub carrier_speed: f64,
    pub carrier_angle: f64,
    /// Elastic displacement and velocity.
    pub displacement: &'a DVector<f64>,
    pub velocity: &'a DVector<f64>,
    /// Torques acting at the end of the step [N·m].
    pub input_torque: f64,
    pub load_torque: f64,
    /// Whether the system was re-assembled right after the previous step.
    pub reassembled: bool,
    /// `Simulator::transfer_angles` after this step.
    pub transfer_angles: [f64; 2],
    /// The contact state of every mesh, relative to `system`'s loaded flank.
    pub contact: &'a [Contact],
    /// The step carried the mesh dynamics and the contact (the resolved model, or a resolved
    /// stretch of the averaged one); false: the averaged model's linear step.
    pub resolved: bool,
    /// The loss powers at the end of the step [W] (zero without losses).
    pub losses: LossPowers,
}

/// The projected force vectors that the inputs scale: P F = base + ΔT_D·input + ΔT_L·load +
/// Δ(Ω²)·centrifugal + ΔT_loss·loss, deltas against the assembled point.
#[derive(Debug, Clone)]
struct ForceBasis {
    base: DVector<f64>,
    input: DVector<f64>,
    load: DVector<f64>,
    centrifugal: DVector<f64>,
    /// The losses' force per unit loss torque referred to the carrier (zero without losses):
    /// the mix of the assembly, scaled by the loss torque of the moment.
    loss: DVector<f64>,
    /// The loss torque referred to the carrier at the assembled point [N·m].
    assembled_loss: f64,
    /// The deltas of the force last handed to the integrator core (NaN: none yet; a plain array,
    /// not an `Option`, whose absent payload memory checkers flag in the comparison).
    applied: [f64; 4],
    /// Work vector for the force.
    work: DVector<f64>,
}

/// Time integrator of one gearbox.
pub struct Simulator {
    gearbox: Gearbox,
    config: ModelConfig,
    settings: Settings,
    sys: System,
    core: GeneralizedAlpha,
    inertia: f64,
    /// `reassembly::speed_floor_of` of the gearbox (the same for every assembly).
    speed_floor: f64,
    forces: ForceBasis,
    state: State,
    /// The exact step of the averaged mesh model, for the current assembly and step size.
    propagator: Option<exact::Propagator>,
    /// The same in the axisymmetric subspace, where the assembly leaves it invariant.
    axisymmetric: Option<Reduced>,
    axisymmetric_steps: u64,
    complement_steps: u64,
    /// Per mesh, the force below which the averaged model runs resolved (`fidelity.rs`) [N],
    /// and the steady state's excursion from the mean towards zero the caller has given.
    margins: Vec<f64>,
    excursions: Vec<f64>,
}

/// The integrator's linear model of an assembled system: projected static force (the gap force
/// included), meshes in sparse form with their other flanks, reported forces transverse. The
/// same for both mesh models: the averaged one switches the mesh excitation off
/// (`GeneralizedAlpha::set_excitation`) and steps the mean system exactly, except in its
/// resolved stretches (`fidelity.rs`).
pub fn linear_model(sys: &System) -> LinearModel {
    LinearModel {
        mass: sys.mass.diagonal(),
        damping: &sys.damping + &sys.gyroscopic,
        stiffness: sys.stiffness.clone(),
        force: match sys.gap_force() {
            None => projected(sys, &sys.force),
            Some(gap) => projected(sys, &sys.force) + projected(sys, &gap),
        },
        meshes: sys
            .meshes
            .iter()
            .map(|m| MeshTerm {
                w: sparse(&m.w),
                k0: m.k0,
                damping: m.damping,
                a: m.series.a.clone(),
                b: m.series.b.clone(),
                phase: m.phase,
                stage: if m.stage == StageId::Differential {
                    0
                } else {
                    1
                },
                error_amplitude: m.error_amplitude,
                error_phase: m.error_phase,
                output_scale: m.report_scale(),
                gap: m.gap,
                other: Some(OtherTerm {
                    w: sparse(&m.other.w),
                    phase: m.other.phase,
                    gap: m.other.gap,
                    output_scale: -m.report_scale(),
                }),
            })
            .collect(),
        cycles: sys.mesh_angle_per_carrier_angle,
    }
}

/// The non-zero entries of a vector.
fn sparse(w: &DVector<f64>) -> Vec<(usize, f64)> {
    w.iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(i, v)| (i, *v))
        .collect()
}

/// P f = f − M r (rᵀf)/J: the part of a force that deforms the train.
fn projected(sys: &System, f: &DVector<f64>) -> DVector<f64> {
    let r = &sys.rigid_body;
    let mr = &sys.mass * r;
    f - &mr * (r.dot(f) / r.dot(&mr))
}

impl ForceBasis {
    fn of(sys: &System) -> ForceBasis {
        let n = sys.dof();
        let unit = |i: usize, sign: f64| {
            let mut e = DVector::zeros(n);
            e[i] = sign;
            projected(sys, &e)
        };
        // The gap force holds the loaded flanks a gap away (`System::gap_force`).
        let mut base = projected(sys, &sys.force);
        if let Some(g) = sys.gap_force() {
            base += projected(sys, &g);
        }
        let op = &sys.operating_point;
        let (loss, assembled_loss) = match &sys.losses {
            None => (DVector::zeros(n), 0.0),
            Some(l) => (
                projected(sys, &l.unit_force(n, sys.speeds.carrier, op.input_torque)),
                l.carrier_torque(sys.speeds.carrier, op.input_torque),
            ),
        };
        ForceBasis {
            base,
            input: unit(sys.layout.sun1 + THETA, 1.0),
            load: unit(sys.layout.carrier + THETA, -1.0),
            centrifugal: projected(sys, &sys.centrifugal),
            loss,
            assembled_loss,
            applied: [f64::NAN; 4],
            work: DVector::zeros(n),
        }
    }

    /// The force vectors in the order of the coefficients [1, ΔT_D, ΔT_L, Δ(Ω²), ΔT_loss].
    fn bases(&self) -> [&DVector<f64>; 5] {
        [
            &self.base,
            &self.input,
            &self.load,
            &self.centrifugal,
            &self.loss,
        ]
    }

    /// base + Σ delta_k·basis_k into the work vector.
    fn compose(&mut self, deltas: [f64; 4]) -> &DVector<f64> {
        self.work.copy_from(&self.base);
        for (delta, basis) in
            deltas
                .iter()
                .zip([&self.input, &self.load, &self.centrifugal, &self.loss])
        {
            if *delta != 0.0 {
                self.work.axpy(*delta, basis, 1.0);
            }
        }
        &self.work
    }
}

impl Simulator {
    /// Starts with the rigid-body speed of `op` and the elastic part at the static solution
    /// (no errors, mean stiffness), zero elastic velocity, at t = 0 and Φ = 0.
    pub fn new(
        gearbox: &Gearbox,
        config: &ModelConfig,
        settings: Settings,
        op: &OperatingPoint,
    ) -> Result<Simulator, SimError> {
        settings.validate()?;
        let sys = assemble(gearbox, config, op)?;
        let stat = statics::solve(&sys)?;
        let natural_frequencies = reassembly::natural_frequencies(&sys)?;
        let n = sys.dof();
        let state = State {
            time: 0.0,
            carrier_angle: 0.0,
            carrier_speed: sys.speeds.carrier,
            d: stat.q.iter().copied().collect(),
            v: vec![0.0; n],
            a: vec![0.0; n],
            history: vec![0.0; n],
            input_torque: op.input_torque,
            load_torque: op.load_torque,
            input_torque_rate: 0.0,
            load_torque_rate: 0.0,
            torque_time: 0.0,
            assembled_speed: sys.speeds.carrier,
            assembled_input_speed: op.input_speed,
            assembled_input_torque: op.input_torque,
            assembled_load_torque: op.load_torque,
            loss_speed: sys.speeds.carrier,
            loss_input_torque: op.input_torque,
            losses_renewed: false,
            natural_frequencies,
            modal_speed: sys.speeds.carrier,
            steps: 0,
            reassemblies: 0,
            transfer_angles: [0.0; 2],
            contact: Vec::new(),
            impacts: Vec::new(),
            resolving: false,
            resolved_since: 0.0,
        };
        let mut sim = Simulator::with_system(gearbox, config, settings, sys, state);
        sim.core
            .set_state(&stat.q, &DVector::zeros(n), 0.0, sim.state.carrier_speed);
        Ok(sim)
    }

    /// Restores a state saved by `state()` (same gearbox, configuration and settings).
    pub fn from_state(
        gearbox: &Gearbox,
        config: &ModelConfig,
        settings: Settings,
        state: State,
    ) -> Result<Simulator, SimError> {
        settings.validate()?;
        let sys = assemble(gearbox, config, &assembly_point(&state))?;
        let n = sys.dof();
        if [
            state.d.len(),
            state.v.len(),
            state.a.len(),
            state.history.len(),
        ] != [n; 4]
        {
            return Err(SimError::StateSize {
                saved: state.d.len(),
                model: n,
            });
        }
        let scalars = [
            state.time,
            state.carrier_angle,
            state.carrier_speed,
            state.input_torque,
            state.load_torque,
            state.input_torque_rate,
            state.load_torque_rate,
            state.torque_time,
            state.assembled_speed,
            state.assembled_input_speed,
            state.assembled_input_torque,
            state.assembled_load_torque,
            state.loss_speed,
            state.loss_input_torque,
            state.modal_speed,
            state.transfer_angles[0],
            state.transfer_angles[1],
            state.resolved_since,
        ];
        let vectors = [
            &state.d,
            &state.v,
            &state.a,
            &state.history,
            &state.natural_frequencies,
        ];
        if scalars
            .iter()
            .chain(vectors.into_iter().flatten())
            .any(|x| !x.is_finite())
        {
            return Err(SimError::StateNotFinite);
        }
        let m = sys.meshes.len();
        if state.contact.len() != m
            || state.impacts.len() != m
            || state.contact.iter().any(|c| c.abs() > 1)
        {
            return Err(SimError::StateSize {
                saved: state.contact.len(),
                model: m,
            });
        }
        let mut sim = Simulator::with_system(gearbox, config, settings, sys, state);
        // The losses as they were renewed since the assembly (the force basis above keeps the
        // assembly's split, as in the run).
        sim.renew_losses_at_state_point();
        let contact = sim.relative_contact(&sim.state.contact);
        let impacts = sim.state.impacts.clone();
        sim.core.set_contact_states(&contact, &impacts);
        // The force of the present time first: the core records it as the start of the next
        // step (a step split by a contact change interpolates from it).
        let (t, omega) = (sim.state.time, sim.state.carrier_speed);
        sim.apply_force(t, omega);
        let s = &sim.state;
        sim.core.restore(
            &s.d,
            &s.v,
            &s.a,
            &s.history,
            s.carrier_angle,
            s.carrier_speed,
        );
        Ok(sim)
    }

    fn with_system(
        gearbox: &Gearbox,
        config: &ModelConfig,
        settings: Settings,
        sys: System,
        state: State,
    ) -> Simulator {
        let model = linear_model(&sys);
        let inertia = sys.rigid_body_inertia();
        let forces = ForceBasis::of(&sys);
        let axisymmetric = Reduced::wanted(&settings)
            .then(|| Reduced::of(gearbox, &sys, &model, &forces))
            .flatten();
        let mut core = GeneralizedAlpha::new(model, settings.rho_inf);
        core.set_excitation(settings.mesh_model == MeshModel::Resolved || state.resolving);
        Simulator {
            gearbox: gearbox.clone(),
            config: *config,
            settings,
            core,
            forces,
            margins: fidelity::margins(gearbox, &sys),
            excursions: Vec::new(),
            speed_floor: reassembly::speed_floor_of(gearbox, config, sys.ratios.overall),
            sys,
            inertia,
            state,
            propagator: None,
            axisymmetric,
            axisymmetric_steps: 0,
            complement_steps: 0,
        }
    }

    /// Snapshot of the state (for FMU states and restarts).
    pub fn state(&self) -> State {
        let mut s = self.state.clone();
        s.d = self.core.displacement().iter().copied().collect();
        s.v = self.core.velocity().iter().copied().collect();
        s.a = self.core.acceleration().iter().copied().collect();
        s.history = self.core.history().iter().copied().collect();
        s.contact = self.contact_states();
        s.impacts = self.core.impacts().to_vec();
        s
    }

    /// The flank every mesh is on: 1 drive, 0 free (inside the backlash), −1 coast.
    pub fn contact_states(&self) -> Vec<i8> {
        self.core
            .contact_states()
            .iter()
            .zip(&self.sys.meshes)
            .map(|(c, m)| crate::solve::cosim::flank_of(*c, m.flank))
            .collect()
    }

    /// Entries into contact from free flight so far, per mesh (a flank striking after a
    /// separation).
    pub fn impacts(&self) -> &[u64] {
        self.core.impacts()
    }

    /// Flanks (1 drive, 0 free, −1 coast) as contact states relative to the present assembly.
    fn relative_contact(&self, flanks: &[i8]) -> Vec<Contact> {
        flanks
            .iter()
            .zip(&self.sys.meshes)
            .map(|(&c, m)| {
                let loaded = if m.flank > 0.0 { 1 } else { -1 };
                match c {
                    0 => Contact::Free,
                    c if c == loaded => Contact::Loaded,
                    _ => Contact::Other,
                }
            })
            .collect()
    }

    pub fn system(&self) -> &System {
        &self.sys
    }

    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    pub fn gearbox(&self) -> &Gearbox {
        &self.gearbox
    }

    pub fn config(&self) -> &ModelConfig {
        &self.config
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    pub fn steps(&self) -> u64 {
        self.state.steps
    }

    /// Rotation of the input and output shafts [rad]: `System::shaft_angles` less the shifts of
    /// the re-assembly transfers, so that its increments over an interval are the shafts' motion.
    pub fn shaft_angles(&self) -> [f64; 2] {
        let [a, b] = self.sys.shaft_angles(
            self.state.carrier_angle,
            self.core.displacement().as_slice(),
        );
        let t = self.state.transfer_angles;
        [a - t[0], b - t[1]]
    }

    /// The shaft angles' accumulated shifts by re-assembly transfers [rad] (`State::transfer_angles`).
    pub fn transfer_angles(&self) -> [f64; 2] {
        self.state.transfer_angles
    }

    /// Number of re-assemblies since the start.
    pub fn reassemblies(&self) -> u64 {
        self.state.reassemblies
    }

    pub fn carrier_speed(&self) -> f64 {
        self.state.carrier_speed
    }

    pub fn carrier_angle(&self) -> f64 {
        self.state.carrier_angle
    }

    /// Total rotational inertia referred to the carrier, J = rᵀMr [kg·m²]: the train and the
    /// attached shaft-line inertias (i²·J_in + J_out).
    pub fn reduced_inertia(&self) -> f64 {
        self.inertia
    }

    /// Elastic displacement and velocity (the motion relative to the rigid-body rotation).
    pub fn displacement(&self) -> &DVector<f64> {
        self.core.displacement()
    }

    pub fn velocity(&self) -> &DVector<f64> {
        self.core.velocity()
    }

    /// Transverse mesh forces at the current time [N].
    pub fn mesh_forces(&self) -> &[f64] {
        self.core.mesh_forces()
    }

    /// Normal-plane mesh deflections w_jᵀq + e_j at the current time [m].
    pub fn mesh_deflections(&self) -> &[f64] {
        self.core.mesh_deflections()
    }

    /// Input torque acting now [N·m] (the ramp evaluated at the current time).
    pub fn input_torque(&self) -> f64 {
        self.torques_at(self.state.time).0
    }

    /// Load torque acting now [N·m].
    pub fn load_torque(&self) -> f64 {
        self.torques_at(self.state.time).1
    }

    /// Sets constant torques from now on.
    pub fn set_torques(&mut self, input_torque: f64, load_torque: f64) -> Result<(), SimError> {
        self.set_torque_ramps(input_torque, load_torque, 0.0, 0.0)
    }

    /// Sets torques that change linearly from now on: T(t) = T + rate·(t − now) [N·m, N·m/s].
    pub fn set_torque_ramps(
        &mut self,
        input_torque: f64,
        load_torque: f64,
        input_rate: f64,
        load_rate: f64,
    ) -> Result<(), SimError> {
        for (name, v, allowed) in [
            ("input torque", input_torque, "a finite value [N·m]"),
            ("load torque", load_torque, "a finite value [N·m]"),
            ("input torque rate", input_rate, "a finite value [N·m/s]"),
            ("load torque rate", load_rate, "a finite value [N·m/s]"),
        ] {
            if !v.is_finite() {
                return Err(SimError::NotAllowed {
                    name,
                    value: v,
                    allowed,
                });
            }
        }
        let s = &mut self.state;
        s.input_torque = input_torque;
        s.load_torque = load_torque;
        s.input_torque_rate = input_rate;
        s.load_torque_rate = load_rate;
        s.torque_time = s.time;
        Ok(())
    }

    fn torques_at(&self, t: f64) -> (f64, f64) {
        let s = &self.state;
        let dt = t - s.torque_time;
        (
            s.input_torque + s.input_torque_rate * dt,
            s.load_torque + s.load_torque_rate * dt,
        )
    }

    fn ramping(&self) -> bool {
        self.state.input_torque_rate != 0.0 || self.state.load_torque_rate != 0.0
    }

    /// Deltas of the torques, of Ω² and of the loss torque at time t against the assembled
    /// point.
    fn force_deltas(&self, t: f64, omega: f64) -> [f64; 4] {
        let (td, tl) = self.torques_at(t);
        let s = &self.state;
        [
            td - s.assembled_input_torque,
            tl - s.assembled_load_torque,
            omega * omega - s.assembled_speed * s.assembled_speed,
            self.loss_torque(omega, td) - self.forces.assembled_loss,
        ]
    }

    /// The loss torque referred to the carrier at carrier speed Ω and input torque T_D [N·m]
    /// (zero without losses).
    fn loss_torque(&self, omega: f64, input_torque: f64) -> f64 {
        self.sys
            .losses
            .as_ref()
            .map_or(0.0, |l| l.carrier_torque(omega, input_torque))
    }

    /// The loss powers at the current state [W] (zero without losses).
    pub fn loss_powers(&self) -> LossPowers {
        let (td, _) = self.torques_at(self.state.time);
        self.loss_powers_at(self.state.carrier_speed, td)
    }

    fn loss_powers_at(&self, omega: f64, input_torque: f64) -> LossPowers {
        self.sys
            .losses
            .as_ref()
            .map_or(LossPowers::default(), |l| l.powers(omega, input_torque))
    }

    /// The carrier speed at the end of a free step of size h from Ω0 under the net torque
    /// `drive` = i·T_D − T_L referred to the carrier, the losses taken at the end of the step
    /// (backward Euler: a stiff regularized friction stays stable at any step):
    /// J (Ω1 − Ω0) = h (drive − T_loss(Ω1)). T_loss is increasing in Ω with the sign of Ω, so
    /// Ω1 lies between 0 and the lossless Ω0 + h·drive/J; safeguarded Newton in that bracket.
    fn free_speed(&self, omega0: f64, h: f64, drive: f64, input_torque: f64) -> f64 {
        let lossless = omega0 + h * drive / self.inertia;
        let Some(losses) = &self.sys.losses else {
            return lossless;
        };
        let residual =
            |w: f64| w - lossless + h * losses.carrier_torque(w, input_torque) / self.inertia;
        let (mut lo, mut hi) = if lossless >= 0.0 {
            (0.0, lossless)
        } else {
            (lossless, 0.0)
        };
        // From the present speed: in steady running it is the root to round-off, and keeping
        // it bit for bit keeps the step's speed-dependent terms cached, as without losses.
        let mut w = omega0.clamp(lo, hi);
        let tolerance = 4.0 * f64::EPSILON * lossless.abs().max(omega0.abs());
        for _ in 0..100 {
            let r = residual(w);
            if r.abs() <= tolerance {
                return w;
            }
            if r > 0.0 {
                hi = w;
            } else {
                lo = w;
            }
            let slope = 1.0 + h * losses.carrier_torque_slope(w, input_torque) / self.inertia;
            let newton = w - r / slope;
            w = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= tolerance {
                return w;
            }
        }
        w
    }

    /// Projected force at time t and carrier speed Ω.
    fn force_now(&mut self, t: f64, omega: f64) -> &DVector<f64> {
        let deltas = self.force_deltas(t, omega);
        self.forces.compose(deltas)
    }

    /// Hands the force at (t, Ω) to the integrator core (nothing to do if it is unchanged).
    fn apply_force(&mut self, t: f64, omega: f64) {
        let deltas = self.force_deltas(t, omega);
        // NaN compares unequal: the first force is always handed over.
        if self.forces.applied != deltas {
            self.forces.compose(deltas);
            self.core.set_force(&self.forces.work);
            self.forces.applied = deltas;
        }
    }

    /// Nominal step at the current speed: one period of the resolved frequency divided by
    /// `steps_per_period`. The resolved frequency is the highest retained mesh harmonic S·f_m
    /// (faster stage), or three times the highest undamped natural frequency of the mean system
    /// below 4·S·f_m if that is higher: the steady response has resonant combination tones near
    /// the lightly damped modes, which the mesh harmonic alone under-resolves (measured at 16
    /// steps per period, dynamic RMS against a step-halved run: 4.5 % at 500 r/min and 1.4 % at
    /// 3000 r/min with springs under the mesh rule alone; 0.2 % and 0.34 % with this rule).
    /// Near a standstill the mesh harmonic is taken as at least the lowest elastic natural
    /// frequency, so that torque changes still excite resolved modes.
    pub fn nominal_step(&self) -> f64 {
        match self.settings.mesh_model {
            MeshModel::Resolved => {
                1.0 / (self.resolved_frequency() * self.settings.steps_per_period as f64)
            }
            MeshModel::Averaged if self.state.resolving => {
                1.0 / (self.resolved_frequency() * self.settings.steps_per_period as f64)
            }
            MeshModel::Averaged => AVERAGED_MAX_STEP,
        }
    }

    /// The frequency the nominal step resolves [Hz].
    pub fn resolved_frequency(&self) -> f64 {
        let c = self.core.model().cycles;
        let omega = self.state.carrier_speed.abs();
        let lowest = self
            .state
            .natural_frequencies
            .iter()
            .copied()
            .find(|&f| f > 0.0)
            .unwrap_or(0.0);
        let mesh =
            (self.gearbox.model.stiffness_harmonics as f64 * c[0].abs().max(c[1].abs()) * omega
                / (2.0 * PI))
                .max(lowest);
        let modal = self
            .state
            .natural_frequencies
            .iter()
            .copied()
            .filter(|&f| f <= MODAL_BAND * mesh)
            .fold(0.0, f64::max);
        mesh.max(MODAL_OVERSAMPLING * modal)
    }

    /// Number of steps and step size that cover `duration` exactly at the current speed.
    pub fn step_plan(&self, duration: f64) -> (u64, f64) {
        let n = (duration / self.nominal_step() - 1e-9).ceil().max(1.0);
        if n.is_finite() && n < u64::MAX as f64 {
            (n as u64, duration / n)
        } else {
            (u64::MAX, 0.0)
        }
    }

    /// Whether an interval of `duration` fits in `Settings::max_steps` at the current speed
    /// (what `advance` checks before it changes anything).
    pub fn check_duration(&self, duration: f64) -> Result<(), SimError> {
        self.checked_plan(duration, 0).map(|_| ())
    }

    fn checked_plan(&self, duration: f64, taken: u64) -> Result<(u64, f64), SimError> {
        let (steps, h) = self.step_plan(duration);
        let limit = self.settings.max_steps;
        if steps.saturating_add(taken) > limit || !(h > 0.0) {
            return Err(SimError::TooManySteps {
                duration,
                steps,
                limit,
            });
        }
        Ok((steps, h))
    }

    /// Integrates over [t, t + duration], calling `observe` after every step. On divergence the
    /// state is that of the failed step and the error carries its time.
    pub fn advance(
        &mut self,
        duration: f64,
        mut observe: impl FnMut(&StepView),
    ) -> Result<(), SimError> {
        self.advance_while(duration, |view| {
            observe(view);
            true
        })
    }

    /// Like [`Simulator::advance`], `observe` deciding after every step whether to go on: when
    /// it returns false the run stops there with [`SimError::Interrupted`] (the state is that
    /// of the completed step).
    pub fn advance_while(
        &mut self,
        duration: f64,
        mut observe: impl FnMut(&StepView) -> bool,
    ) -> Result<(), SimError> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(SimError::NotAllowed {
                name: "step duration",
                value: duration,
                allowed: "finite and > 0",
            });
        }
        let t_end = self.state.time + duration;
        // Refused before anything changes if the interval needs too many steps.
        self.check_duration(duration)?;
        self.update_fidelity()?;
        let mut reassembled = self.maybe_reassemble()?;
        // After a re-assembly the plan may need more steps: the state has changed, so that is
        // a step limit reached, not a refusal.
        let (mut steps, mut h) =
            self.checked_plan(duration, 0)
                .map_err(|_| SimError::StepLimit {
                    time: self.state.time,
                    speed: self.state.carrier_speed,
                    limit: self.settings.max_steps,
                })?;
        let mut taken = 0;
        let mut plan_start = self.state.time;
        let mut k = 0;
        loop {
            k += 1;
            let t = if k == steps {
                t_end
            } else {
                plan_start + k as f64 * h
            };
            self.step_to(t, h)?;
            taken += 1;
            let go_on = observe(&StepView {
                time: t,
                system: &self.sys,
                mesh_forces: self.core.mesh_forces(),
                mesh_deflections: self.core.mesh_deflections(),
                carrier_speed: self.state.carrier_speed,
                carrier_angle: self.state.carrier_angle,
                displacement: self.core.displacement(),
                velocity: self.core.velocity(),
                input_torque: self.torques_at(t).0,
                load_torque: self.torques_at(t).1,
                reassembled,
                transfer_angles: self.state.transfer_angles,
                contact: self.core.contact_states(),
                resolved: self.resolved_now(),
                losses: self.loss_powers_at(self.state.carrier_speed, self.torques_at(t).0),
            });
            if k == steps {
                return Ok(());
            }
            if !go_on {
                return Err(SimError::Interrupted { time: t });
            }
            reassembled = false;
            // The averaged model's resolved stretches start and end between steps (its step
            // changes with them); the re-assembly checks follow the moving speed and torques.
            let switched = self.update_fidelity()?;
            if self.settings.speed_mode == SpeedMode::Free || self.ramping() {
                reassembled = self.maybe_reassemble()?;
            }
            if switched || reassembled {
                plan_start = t;
                k = 0;
                (steps, h) =
                    self.checked_plan(t_end - t, taken)
                        .map_err(|_| SimError::StepLimit {
                            time: t,
                            speed: self.state.carrier_speed,
                            limit: self.settings.max_steps,
                        })?;
            }
        }
    }

    /// One step of size h ending at time t (the last step of a plan ends exactly at the end of
    /// the interval; it differs from h by round-off only).
    fn step_to(&mut self, t: f64, h: f64) -> Result<(), SimError> {
        let omega0 = self.state.carrier_speed;
        let omega1 = match self.settings.speed_mode {
            SpeedMode::Prescribed => omega0,
            SpeedMode::Free => {
                // The torque at the mid-step: exact for constant and linearly ramped torques.
                let (td, tl) = self.torques_at(t - 0.5 * h);
                self.free_speed(omega0, h, self.sys.ratios.overall * td - tl, td)
            }
        };
        let phi1 = self.state.carrier_angle + 0.5 * h * (omega0 + omega1);
        let stepped = if self.resolved_now() {
            self.apply_force(t, omega1);
            self.core.step(h, phi1, omega1, DIVERGENCE_DEFLECTION)
        } else {
            self.exact_step(t, h, [omega0, omega1], phi1)
        };
        self.state.time = t;
        self.state.steps += 1;
        self.state.carrier_angle = phi1;
        self.state.carrier_speed = omega1;
        if stepped.is_err() || !omega1.is_finite() || !phi1.is_finite() {
            return Err(SimError::Diverged { time: t });
        }
        let input_speed = omega1 * self.sys.ratios.overall;
        if input_speed.abs() > self.settings.max_input_speed {
            return Err(SimError::Overspeed {
                time: t,
                speed: input_speed,
                limit: self.settings.max_input_speed,
            });
        }
        Ok(())
    }
}

impl Simulator {
    /// The averaged model's exact step from the present time to t (nominal size h) with the
    /// carrier speeds [Ω0, Ω1] at its ends; the core takes the new state (its acceleration and
    /// mesh forces follow from the equation of motion).
    fn exact_step(
        &mut self,
        t: f64,
        h: f64,
        omega: [f64; 2],
        phi1: f64,
    ) -> Result<(), crate::solve::galpha::Divergence> {
        let coefficients = |deltas: [f64; 4]| [1.0, deltas[0], deltas[1], deltas[2], deltas[3]];
        let u0 = coefficients(self.force_deltas(self.state.time, omega[0]));
        let u1 = coefficients(self.force_deltas(t, omega[1]));
        if !self.reduced_step(t, h, omega, &u0, &u1) {
            // Chunk lengths of a schedule or a coupling interval differ from each other by
            // round-off of the time (≈ 1e-15 s); a propagator within 1e-9 of h is that step's
            // to 1e-13.
            let mut propagator = match self.propagator.take() {
                Some(p) if same_step(p.h, h) => p,
                _ => {
                    let (m, f) = (self.core.model(), &self.forces);
                    exact::Propagator::new(&m.mass, &m.damping, &m.stiffness, &f.bases(), h)
                }
            };
            let (d, v) = self.core.motion_mut();
            propagator.advance(d, v, &u0, &u1);
            self.propagator = Some(propagator);
        }
        self.apply_force(t, omega[1]);
        self.core.refresh_outputs(phi1, omega[1]);
        // Written so that a NaN deflection fails.
        if self
            .core
            .mesh_deflections()
            .iter()
            .all(|x| x.abs() < DIVERGENCE_DEFLECTION)
        {
            Ok(())
        } else {
            Err(crate::solve::galpha::Divergence)
        }
    }

    /// The exact step in the axisymmetric subspace (`cyclic.rs`), if the assembly leaves it
    /// invariant; false: the full step is needed. The planet films and the rotating frame
    /// follow the speed and the load through the step (`FilmCoupling`), so the assembly is
    /// only the reference they are measured from. Motion outside the subspace (what a resolved
    /// stretch's mesh excitation leaves) is free vibration there, which no input reaches: it
    /// is stepped apart by the whole system's propagator with the films of the reference, until
    /// it has decayed to round-off.
    fn reduced_step(&mut self, t: f64, h: f64, omega: [f64; 2], u0: &[f64], u1: &[f64]) -> bool {
        if !self.subspace_step_applies() {
            return false;
        }
        let start = self.films_at(self.state.time, omega[0]);
        let end = self.films_at(t, omega[1]);
        let (Ok(start), Ok(end)) = (start, end) else {
            return false;
        };
        let reduced = self.axisymmetric.as_mut().expect("checked above");
        let model = self.core.model();
        if !matches!(&reduced.propagator, Some(p) if same_step(p.h, h)) {
            let (mass, damping, stiffness) = reduced.basis.reduce(model);
            let mut inputs: Vec<DVector<f64>> = self
                .forces
                .bases()
                .iter()
                .map(|b| {
                    let mut xi = DVector::zeros(reduced.basis.dim());
                    reduced.basis.project(b, &mut xi);
                    xi
                })
                .collect();
            inputs.extend(reduced.coupling.inputs().iter().cloned());
            let refs: Vec<&DVector<f64>> = inputs.iter().collect();
            let mut propagator = exact::Propagator::new(&mass, &damping, &stiffness, &refs, h);
            reduced.gain = propagator.feedback_gain(reduced.coupling.inputs());
            reduced.propagator = Some(propagator);
        }
        // Unchanged since this step's own lift at the end of the last one: a lift, exactly.
        let outside = reduced.lifted_at != Some(self.core.motion_version())
            && !reduced.basis.outside_negligible(
                self.core.displacement(),
                self.core.velocity(),
                reduced.time_scale,
            );
        if outside {
            let n = model.mass.len();
            let c = reduced.complement.get_or_insert_with(|| Complement {
                propagator: None,
                d: DVector::zeros(n),
                v: DVector::zeros(n),
            });
            if !matches!(&c.propagator, Some(p) if same_step(p.h, h)) {
                c.propagator = Some(exact::Propagator::new(
                    &model.mass,
                    &model.damping,
                    &model.stiffness,
                    &[],
                    h,
                ));
            }
        }
        let (d, v) = self.core.motion_mut();
        if outside {
            // The part outside: what the subspace's part leaves of (d, v).
            let c = reduced.complement.as_mut().expect("set above");
            reduced.basis.project(d, &mut reduced.xi);
            reduced.basis.lift(&reduced.xi, &mut c.d);
            c.d.zip_apply(d, |w, x| *w = x - *w);
            reduced.basis.project(v, &mut reduced.xi_rate);
            reduced.basis.lift(&reduced.xi_rate, &mut c.v);
            c.v.zip_apply(v, |w, x| *w = x - *w);
            let p = c.propagator.as_mut().expect("set above");
            p.advance(&mut c.d, &mut c.v, &[], &[]);
        } else {
            reduced.complement = None;
            reduced.basis.project(d, &mut reduced.xi);
            reduced.basis.project(v, &mut reduced.xi_rate);
        }
        let propagator = reduced.propagator.as_mut().expect("set above");
        if reduced.coupling.len() == 0 {
            propagator.advance(&mut reduced.xi, &mut reduced.xi_rate, u0, u1);
        } else {
            reduced
                .coupling
                .feedback(&start, omega[0], &mut reduced.feedback[0]);
            reduced
                .coupling
                .feedback(&end, omega[1], &mut reduced.feedback[1]);
            propagator.advance_with_feedback(
                &mut reduced.xi,
                &mut reduced.xi_rate,
                u0,
                u1,
                reduced.coupling.inputs(),
                &reduced.gain,
                [&reduced.feedback[0], &reduced.feedback[1]],
            );
        }
        reduced.basis.lift(&reduced.xi, d);
        reduced.basis.lift(&reduced.xi_rate, v);
        if let Some(c) = reduced.complement.as_ref().filter(|_| outside) {
            *d += &c.d;
            *v += &c.v;
            self.complement_steps += 1;
        }
        reduced.lifted_at = (!outside).then(|| self.core.motion_version());
        self.set_films(&end);
        self.axisymmetric_steps += 1;
        true
    }

    /// Whether the averaged model's next step is taken in the axisymmetric subspace: the
    /// setting asks for it, no resolved stretch, and the assembly leaves the subspace
    /// invariant.
    fn subspace_step_applies(&self) -> bool {
        self.settings.mesh_model == MeshModel::Averaged
            && self.settings.averaged_step == AveragedStep::Axisymmetric
            && !self.state.resolving
            && self.axisymmetric.is_some()
    }

    /// The planet films at time t and carrier speed Ω (the last two evaluations kept: a step's
    /// start is the previous step's end).
    fn films_at(
        &mut self,
        t: f64,
        omega: f64,
    ) -> Result<[crate::model::assembly::PlanetFilm; 2], SimError> {
        let torque = self.torques_at(t).0;
        let reduced = self.axisymmetric.as_mut().expect("called in the subspace");
        if let Some(hit) = reduced
            .films
            .iter()
            .find(|(key, _)| *key == (omega, torque))
        {
            return Ok(hit.1);
        }
        let films = match (&reduced.film_model, reduced.coupling.len()) {
            (Some(model), 1..) => model.films(omega, torque)?,
            _ => reduced.reference_films,
        };
        reduced.films.rotate_left(1);
        reduced.films[1] = ((omega, torque), films);
        Ok(films)
    }

    /// The planet bearings of the system take the films of the moment (their forces, the
    /// output torque and the film data follow them; the assembled matrices stay the reference).
    fn set_films(&mut self, films: &[crate::model::assembly::PlanetFilm; 2]) {
        if self.config.planet_support != PlanetSupport::Journal {
            return;
        }
        for pb in &mut self.sys.planet_bearings {
            let f = &films[pb.stage.index()];
            pb.k = f.k;
            pb.d = f.d;
            pb.eccentricity = Some(f.eccentricity);
            pb.journal_speed = f.journal_speed;
            pb.static_load = f.static_load;
        }
    }

    /// The films' largest relative departure from the assembled reference where the averaged
    /// model steps in the axisymmetric subspace (None elsewhere: the assembly is the model).
    fn film_deviation(&mut self) -> Result<Option<f64>, SimError> {
        if !self.subspace_step_applies() {
            return Ok(None);
        }
        let films = self.films_at(self.state.time, self.state.carrier_speed)?;
        let reduced = self.axisymmetric.as_ref().expect("checked above");
        Ok(Some(reduced.coupling.deviation(&films)))
    }

    /// Steps of the averaged model taken in the axisymmetric subspace since this simulator
    /// was made (a diagnostic, not part of the state).
    pub fn axisymmetric_steps(&self) -> u64 {
        self.axisymmetric_steps
    }

    /// Of `axisymmetric_steps`, those that also stepped motion outside the subspace (the free
    /// vibration a resolved stretch leaves).
    pub fn complement_steps(&self) -> u64 {
        self.complement_steps
    }
}

/// The averaged model's exact step in the axisymmetric subspace and its work vectors.
struct Reduced {
    basis: cyclic::Axisymmetric,
    coupling: cyclic::FilmCoupling,
    propagator: Option<exact::Propagator>,
    /// 1/ω0 of the reduced system (velocities in displacement units for the subspace test).
    time_scale: f64,
    /// The motion outside the subspace while it lasts.
    complement: Option<Complement>,
    /// The films as functions of the speed and the load (journal bearings), those of the
    /// reference and the last two evaluations, keyed by (Ω, T_D).
    film_model: Option<crate::model::assembly::FilmModel>,
    reference_films: [crate::model::assembly::PlanetFilm; 2],
    films: [((f64, f64), [crate::model::assembly::PlanetFilm; 2]); 2],
    feedback: [Vec<f64>; 2],
    /// `Propagator::feedback_gain` of the propagator.
    gain: Vec<f64>,
    /// The core's `motion_version` right after this step lifted the reduced state into it.
    lifted_at: Option<u64>,
    xi: DVector<f64>,
    xi_rate: DVector<f64>,
}

impl Reduced {
    /// Whether the settings ask for the subspace step.
    fn wanted(settings: &Settings) -> bool {
        settings.mesh_model == MeshModel::Averaged
            && settings.averaged_step == AveragedStep::Axisymmetric
    }

    /// The subspace step of an assembly, if it leaves the subspace invariant.
    fn of(gb: &Gearbox, sys: &System, model: &LinearModel, forces: &ForceBasis) -> Option<Reduced> {
        let basis = cyclic::Axisymmetric::of(sys, model, &forces.bases())?;
        let carrier_speed = sys.speeds.carrier;
        let coupling = cyclic::FilmCoupling::of(sys, &basis, carrier_speed);
        let (mass, _, stiffness) = basis.reduce(model);
        let rate = (0..mass.len())
            .map(|i| stiffness[(i, i)] / mass[i])
            .filter(|x| x.is_finite() && *x > 0.0)
            .sum::<f64>()
            / mass.len() as f64;
        let film_of = |id: StageId| {
            sys.planet_bearings
                .iter()
                .find(|b| b.stage == id)
                .map(|pb| crate::model::assembly::PlanetFilm {
                    k: pb.k,
                    d: pb.d,
                    eccentricity: pb.eccentricity.unwrap_or(f64::NAN),
                    journal_speed: pb.journal_speed,
                    static_load: pb.static_load,
                })
                .expect("every stage has planets")
        };
        let reference_films = [film_of(StageId::Differential), film_of(StageId::Encased)];
        // Journal bearings only (the coupling has no film rows otherwise); a model that cannot
        // be set up leaves the whole system's step.
        let film_model = if sys.config.planet_support == PlanetSupport::Journal {
            Some(crate::model::assembly::FilmModel::new(gb, &sys.geometry).ok()?)
        } else {
            None
        };
        let key = (carrier_speed, sys.operating_point.input_torque);
        let r = basis.dim();
        Some(Reduced {
            basis,
            coupling,
            propagator: None,
            time_scale: if rate > 0.0 { 1.0 / rate.sqrt() } else { 1.0 },
            complement: None,
            film_model,
            reference_films,
            films: [(key, reference_films); 2],
            feedback: [Vec::new(), Vec::new()],
            gain: Vec::new(),
            lifted_at: None,
            xi: DVector::zeros(r),
            xi_rate: DVector::zeros(r),
        })
    }
}

/// Free vibration outside the axisymmetric subspace and its propagator (the whole system's,
/// without inputs).
struct Complement {
    propagator: Option<exact::Propagator>,
    d: DVector<f64>,
    v: DVector<f64>,
}

/// Whether a propagator built for step `built` serves a step h (the same to round-off).
fn same_step(built: f64, h: f64) -> bool {
    (built - h).abs() <= 1e-9 * h
}

/// Operating point of the last assembly recorded in a state.
fn assembly_point(s: &State) -> OperatingPoint {
    OperatingPoint {
        input_speed: s.assembled_input_speed,
        input_torque: s.assembled_input_torque,
        load_torque: s.assembled_load_torque,
    }
}
