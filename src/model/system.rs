//! The assembled system and its parts: operating point, model switches, meshes in low-rank
//! form, planet bearings, couplings, and what is computed from a state (bearing forces, output
//! torque, shaft speeds and angles, transmission error, load sharing) — one home for the FMU,
//! the command line and the statics.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::dofs::{Layout, THETA};
use super::kinematics::{self, Ratios, Speeds, StageGeometry};
use super::losses::LossModel;
use super::mesh_stiffness::StiffnessSeries;
use super::params::Gearbox;
use nalgebra::{DMatrix, DVector, Matrix2, Vector2};
use std::f64::consts::PI;

pub use super::params::PlanetSupport;

/// Support of the output carrier H (bearing No. 15).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CarrierSupport {
    /// Journal bearing, rotation-invariant part (decision 4).
    Journal,
    /// Isotropic spring `model.carrier_spring_stiffness` (for symmetry checks).
    Spring,
}

/// Modelling switches and installation data that are not gearbox data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelConfig {
    pub planet_support: PlanetSupport,
    pub carrier_support: CarrierSupport,
    pub gyroscopic: bool,
    /// Shaft-line inertia on the input shaft (engine, flywheel, coupling) [kg·m²], attached
    /// rigidly to the torsion of the sun s1.
    pub input_inertia: f64,
    /// Shaft-line inertia on the output shaft (propeller with entrained water, shafting)
    /// [kg·m²], attached rigidly to the torsion of the carrier H.
    pub output_inertia: f64,
    /// The gearbox's losses act on the dynamics (`model::losses`; the applications take
    /// `[losses] enabled` of the file). Off by default: the lossless linear model of the paper.
    pub losses: bool,
}

impl Default for ModelConfig {
    fn default() -> Self {
        ModelConfig {
            planet_support: PlanetSupport::Journal,
            carrier_support: CarrierSupport::Journal,
            gyroscopic: false,
            input_inertia: 0.0,
            output_inertia: 0.0,
            losses: false,
        }
    }
}

impl ModelConfig {
    /// The configuration the applications start from: the file's planet support, gyroscopic
    /// switch and losses, journal-bearing carrier, no shaft-line inertias.
    pub fn of(gb: &Gearbox) -> ModelConfig {
        ModelConfig {
            planet_support: gb.model.planet_support,
            gyroscopic: gb.model.gyroscopic,
            losses: gb.losses().enabled,
            ..ModelConfig::default()
        }
    }
}

/// Operating point: input speed and the torques on the input sun and the output carrier.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatingPoint {
    /// Input (sun s1) speed [rad/s], counter-clockwise positive (ahead); zero and negative
    /// (astern) speeds are allowed.
    pub input_speed: f64,
    /// Torque on the sun s1 [N·m].
    pub input_torque: f64,
    /// Load torque on the carrier H [N·m], resisting its rotation.
    pub load_torque: f64,
}

impl OperatingPoint {
    /// Constant power P [W] at input speed n [r/min], load torque balanced (T_L = i·T_D).
    pub fn from_power(gb: &Gearbox, speed_rpm: f64, power: f64) -> OperatingPoint {
        let input_speed = kinematics::rpm_to_rad_s(speed_rpm);
        let input_torque = kinematics::input_torque(power, input_speed);
        OperatingPoint {
            input_speed,
            input_torque,
            load_torque: Ratios::new(gb).overall * input_torque,
        }
    }

    /// Constant power P [W] at input speed n [r/min], the load torque balancing the input
    /// torque less the losses where `config` has them (T_L = i·T_D − T_loss, referred to the
    /// carrier): the operating point of steady running.
    pub fn balanced(
        gb: &Gearbox,
        config: &ModelConfig,
        speed_rpm: f64,
        power: f64,
    ) -> OperatingPoint {
        let mut op = OperatingPoint::from_power(gb, speed_rpm, power);
        op.load_torque =
            OperatingPoint::balancing_load(gb, config, op.input_speed, op.input_torque);
        op
    }

    /// The load torque that holds the speed at input speed ω and input torque T_D: i·T_D less
    /// the losses referred to the carrier where `config` has them (i·T_D if the point does not
    /// assemble: the caller's own assembly then reports why).
    pub fn balancing_load(
        gb: &Gearbox,
        config: &ModelConfig,
        input_speed: f64,
        input_torque: f64,
    ) -> f64 {
        let mut op = OperatingPoint {
            input_speed,
            input_torque,
            load_torque: Ratios::new(gb).overall * input_torque,
        };
        if config.losses
            && let Ok(sys) = super::assemble(gb, config, &op)
            && let Some(losses) = &sys.losses
        {
            op.load_torque -= losses.carrier_torque(sys.speeds.carrier, input_torque);
        }
        op.load_torque
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StageId {
    Differential,
    Encased,
}

impl StageId {
    /// Both stages, in index order.
    pub const ALL: [StageId; 2] = [StageId::Differential, StageId::Encased];

    /// 0 for the differential stage, 1 for the encased stage (the order of per-stage arrays).
    pub fn index(self) -> usize {
        match self {
            StageId::Differential => 0,
            StageId::Encased => 1,
        }
    }

    pub fn as_str(&self) -> &'static str {
        match self {
            StageId::Differential => "differential",
            StageId::Encased => "encased",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshKind {
    /// Sun–planet.
    External,
    /// Ring–planet.
    Internal,
}

impl MeshKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            MeshKind::External => "external",
            MeshKind::Internal => "internal",
        }
    }
}

/// One gear mesh in low-rank form.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// `{stage}_{kind}_{planet}`, e.g. `encased_internal_3`.
    pub name: String,
    pub stage: StageId,
    pub kind: MeshKind,
    /// Planet number, from 1.
    pub planet: usize,
    /// Normal-plane deflection gradient: δ_n = wᵀq + e_n (w = cosβ_b·∂δ_t/∂q, §3.2).
    pub w: DVector<f64>,
    /// Mean normal-plane stiffness k0 [N/m].
    pub k0: f64,
    /// Relative stiffness harmonics: k/k0 = 1 + Σ a_s cos 2πs(τ−γ) + b_s sin 2πs(τ−γ).
    pub series: StiffnessSeries,
    /// Mesh phase γ [fraction of a mesh period] (Parker–Lin).
    pub phase: f64,
    /// Mesh frequency f [Hz] at the operating point.
    pub frequency_hz: f64,
    /// Normal-plane transmission-error amplitude E·cosβ_b [m].
    pub error_amplitude: f64,
    /// Error phase φ0 [rad].
    pub error_phase: f64,
    /// Mesh damping c [N·s/m] on δ_n'.
    pub damping: f64,
    /// cosβ_b: the reported transverse force is F_t = cosβ_b·F_n (decision 1).
    pub cos_base_helix: f64,
    /// The loaded flank: +1 the drive flank of forward operation, −1 the coast flank (the input
    /// torque is negative). The coast flank is the mirror image: its line of action, mesh phases
    /// and contact-length and error functions are those of the reversed sense; w, the stiffness
    /// and the error describe the compression of the loaded flank, and reported forces carry
    /// this sign (negative on the coast flank).
    pub flank: f64,
    /// Static transverse force of the stage T/(N r_b) [N], for deviations.
    pub static_force: f64,
    /// Normal-plane gap of the loaded flank at q = 0 [m]: δ_n = wᵀq + e_n − gap. The
    /// coordinates are those of the drive flank: its gap is 0, the coast flank's the backlash.
    pub gap: f64,
    /// The other flank, across the backlash (docs/model.md §15.3).
    pub other: OtherFlank,
}

/// The flank of a mesh that the assembly does not load: its own line of action, phase and
/// gap; the stiffness series, error amplitude, damping and k0 are the mesh's (symmetric
/// teeth), its mesh angle runs the other way (−`System::mesh_angle_per_carrier_angle`) and its
/// reported force has the other sign.
#[derive(Debug, Clone, PartialEq)]
pub struct OtherFlank {
    /// Normal-plane compression gradient of this flank.
    pub w: DVector<f64>,
    /// Mesh phase γ [fraction of a mesh period].
    pub phase: f64,
    /// Normal-plane gap at q = 0 [m]: the backlash for the coast flank, 0 for the drive flank.
    pub gap: f64,
}

impl Mesh {
    /// Name of its force history (FMU output and CSV column): `mesh_force_{name}`.
    pub fn force_output(&self) -> String {
        format!("mesh_force_{}", self.name)
    }

    /// Name of its transmission-error history: `dte_{name}`.
    pub fn dte_output(&self) -> String {
        format!("dte_{}", self.name)
    }

    /// Reported (transverse, signed by the flank) force per normal-plane force: flank·cosβ_b.
    pub fn report_scale(&self) -> f64 {
        self.flank * self.cos_base_helix
    }

    /// Mesh angle 2π(f t − γ) at time t for a constant speed.
    pub fn angle(&self, t: f64) -> f64 {
        2.0 * PI * (self.frequency_hz * t - self.phase)
    }

    /// Relative stiffness k(t)/k0 at mesh angle θ.
    pub fn relative_stiffness(&self, angle: f64) -> f64 {
        self.series.relative_stiffness(angle / (2.0 * PI))
    }

    /// One flank's stiffness k, error less its gap e − gap and error rate at mesh phase θ = ω t
    /// and mesh angular frequency ω: the drive flank along θ − 2πγ, the coast flank (`coast`)
    /// along −θ − 2πγ_c, its contact running the other way (docs/model.md §15.3).
    pub fn flank_terms(&self, coast: bool, theta: f64, omega: f64) -> (f64, f64, f64) {
        let (sense, phase, gap) = if coast {
            (-1.0, self.other.phase, self.other.gap)
        } else {
            (1.0, self.phase, self.gap)
        };
        let angle = sense * theta - 2.0 * PI * phase;
        let (e, rate) = self.error(angle, sense * omega);
        (self.k0 * self.relative_stiffness(angle), e - gap, rate)
    }

    /// Normal-plane transmission error and its rate at mesh angle θ and mesh angular speed θ'.
    pub fn error(&self, angle: f64, angle_rate: f64) -> (f64, f64) {
        let phi = angle + self.error_phase;
        (
            self.error_amplitude * phi.sin(),
            self.error_amplitude * angle_rate * phi.cos(),
        )
    }
}

/// A two-coordinate elastic support: Δ = B q, force on the support (pin or ground) K Δ + D Δ'.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanetBearing {
    pub name: String,
    pub stage: StageId,
    pub planet: usize,
    /// 2 × n map from q to the deformation Δ = planet − pin in planet (ζ, η) coordinates.
    pub b: DMatrix<f64>,
    /// Its non-zero columns in ascending order: (coordinate, [row 0, row 1]).
    pub b_columns: Vec<(usize, [f64; 2])>,
    /// Stiffness and damping in planet coordinates.
    pub k: Matrix2<f64>,
    pub d: Matrix2<f64>,
    /// Eccentricity ratio used (journal bearings).
    pub eccentricity: Option<f64>,
    /// Journal speed used for the coefficients [rad/s] (after the low-speed hold).
    pub journal_speed: f64,
    /// The planet's actual spin relative to its pin, |ω| [rad/s] (no hold): the speed of the
    /// film's operating data.
    pub relative_speed: f64,
    /// Static force the planet exerts on the pin, (ζ, η) [N].
    pub static_load: Vector2<f64>,
    /// Pin-position error (radial, tangential) [m]: the bearing acts on Δ − e.
    pub pin_error: Vector2<f64>,
}

impl PlanetBearing {
    /// `{stage}_{planet}`, e.g. `encased_3`: the name its outputs carry
    /// (`bearing_force_{stage}_{planet}_radial`, `_tangential`) in the FMU and the CSV.
    pub fn output_key(&self) -> String {
        format!("{}_{}", self.stage.as_str(), self.planet)
    }

    /// Names of its (radial, tangential) force histories (FMU outputs and CSV columns).
    pub fn force_outputs(&self) -> [String; 2] {
        let key = self.output_key();
        [
            format!("bearing_force_{key}_radial"),
            format!("bearing_force_{key}_tangential"),
        ]
    }
}

/// A torsional spring-damper κ(θ_a − θ_b) between two angle DOFs.
#[derive(Debug, Clone, PartialEq)]
pub struct TorsionalCoupling {
    pub name: &'static str,
    pub a: usize,
    pub b: usize,
    pub stiffness: f64,
    pub damping: f64,
}

impl TorsionalCoupling {
    /// Torque transmitted from a to b, κ(θ_a − θ_b) [N·m].
    pub fn torque(&self, q: &DVector<f64>) -> f64 {
        self.stiffness * (q[self.a] - q[self.b])
    }
}

/// The assembled linear time-periodic system at one operating point.
#[derive(Debug, Clone)]
pub struct System {
    pub layout: Layout,
    pub config: ModelConfig,
    pub operating_point: OperatingPoint,
    pub speeds: Speeds,
    pub ratios: Ratios,
    pub geometry: [StageGeometry; 2],
    pub mass: DMatrix<f64>,
    /// Viscous damping: meshes, supports, couplings, bearings.
    pub damping: DMatrix<f64>,
    /// Gyroscopic (Coriolis) matrix, already multiplied by Ω (zero unless enabled).
    pub gyroscopic: DMatrix<f64>,
    /// Mean stiffness K̄ (meshes at k0, supports, bearings, couplings, −Ω²K_Ω if gyroscopic).
    pub stiffness: DMatrix<f64>,
    /// The centripetal part −Ω²K_Ω contained in `stiffness` (zero unless gyroscopic).
    pub centripetal: DMatrix<f64>,
    /// Static generalized forces: input and load torques, centrifugal planet forces.
    pub force: DVector<f64>,
    /// Centrifugal planet forces per unit carrier speed squared [N·s²]: the part of `force` that
    /// is Ω²·`centrifugal` (the integrator rescales it as the speed changes).
    pub centrifugal: DVector<f64>,
    /// Mesh angle per carrier angle, differential and encased stage [rad/rad]: ±Z_s1(i − 1) and
    /// ±Z_r2, the sign of the loaded flank (the coast flank's contact runs the other way). A
    /// geometric constant: the mesh angles follow the rigid-body rotation either way.
    pub mesh_angle_per_carrier_angle: [f64; 2],
    pub meshes: Vec<Mesh>,
    pub planet_bearings: Vec<PlanetBearing>,
    /// Torsional couplings between floating members and shafts.
    pub couplings: Vec<TorsionalCoupling>,
    /// Carrier bearing stiffness and damping in the carrier frame (H.x, H.y).
    pub carrier_bearing: (Matrix2<f64>, Matrix2<f64>),
    /// Rigid-body rotation (kinematic motion with θ_H = 1): K r = 0.
    pub rigid_body: DVector<f64>,
    /// Static transverse mesh force per stage [N] (T/(N r_b)).
    pub static_mesh_force: [f64; 2],
    /// Messages about model limits met at this operating point (e.g. the low-speed hold).
    pub notes: Vec<String>,
    /// The loss torques (None: the lossless model); their force at the operating point is in
    /// `force`.
    pub losses: Option<LossModel>,
}

/// The loaded flank for an input torque: +1 drive (forward), −1 coast (negative torque).
pub fn loaded_flank(input_torque: f64) -> f64 {
    if input_torque < 0.0 { -1.0 } else { 1.0 }
}

impl System {
    /// Σ k0 gap w over the loaded flanks: the constant force that holds them a gap away from
    /// q = 0 (the coast flank loaded: the backlash); `None` when every gap is zero.
    pub fn gap_force(&self) -> Option<DVector<f64>> {
        let mut force = None;
        for m in self.meshes.iter().filter(|m| m.gap != 0.0) {
            force
                .get_or_insert_with(|| DVector::zeros(self.dof()))
                .axpy(m.k0 * m.gap, &m.w, 1.0);
        }
        force
    }

    pub fn dof(&self) -> usize {
        self.layout.len()
    }

    /// +1 where the loaded flank's mesh angle of the stage increases with time at the assembled
    /// speed (the torque drives the rotation: ahead on the drive flank, astern on the coast
    /// flank), −1 where it decreases (the torque brakes it), +1 at a standstill.
    pub fn mesh_angle_direction(&self, stage: StageId) -> f64 {
        let rate = self.mesh_angle_per_carrier_angle[stage.index()] * self.speeds.carrier;
        if rate < 0.0 { -1.0 } else { 1.0 }
    }

    /// Mesh indices of one stage and kind.
    pub fn mesh_group(&self, stage: StageId, kind: MeshKind) -> Vec<usize> {
        (0..self.meshes.len())
            .filter(|&j| self.meshes[j].stage == stage && self.meshes[j].kind == kind)
            .collect()
    }

    /// Force of planet bearing `b` on its pin, (radial ζ, tangential η) = K Δ + D Δ' with
    /// Δ = B q, for displacement q and velocity q' [N].
    pub fn bearing_force(&self, b: usize, q: &[f64], rate: &[f64]) -> Vector2<f64> {
        let pb = &self.planet_bearings[b];
        let mut delta = Vector2::zeros();
        let mut delta_rate = Vector2::zeros();
        for r in 0..2 {
            for &(k, c) in &pb.b_columns {
                if c[r] != 0.0 {
                    delta[r] += c[r] * q[k];
                    delta_rate[r] += c[r] * rate[k];
                }
            }
        }
        pb.k * (delta - pb.pin_error) + pb.d * delta_rate
    }

    /// The losses' torque on the carrier H at carrier speed Ω and input torque T_D [N·m]: the
    /// differential planets' friction reacted on it, less the carrier bearing's drag (0 without
    /// losses).
    pub fn loss_torque_on_carrier(&self, carrier_speed: f64, input_torque: f64) -> f64 {
        self.losses.as_ref().map_or(0.0, |l| {
            l.force_on(self.layout.carrier + THETA, carrier_speed, input_torque)
        })
    }

    /// `output_torque_at` the assembled operating point (statics: `StaticSolution::output_torque`).
    pub fn output_torque(&self, q: &[f64], rate: &[f64]) -> f64 {
        let op = &self.operating_point;
        self.output_torque_at(q, rate, self.speeds.carrier, op.input_torque)
    }

    /// Torque the train delivers to the output shaft through the carrier H [N·m] at carrier
    /// speed Ω and input torque T_D: the differential planet pins, r_c·Σ F_η, plus the f2–H
    /// sleeve, κ(θ_f2 − θ_H) + c(θ̇_f2 − θ̇_H), plus the losses' torque on H
    /// (`loss_torque_on_carrier`). In steady running, the load torque.
    pub fn output_torque_at(
        &self,
        q: &[f64],
        rate: &[f64],
        carrier_speed: f64,
        input_torque: f64,
    ) -> f64 {
        let r_c = self.geometry[0].centre_distance;
        let pins: f64 = (0..self.planet_bearings.len())
            .filter(|&b| self.planet_bearings[b].stage == StageId::Differential)
            .map(|b| r_c * self.bearing_force(b, q, rate).y)
            .sum();
        let sleeve = self.coupling("f2-H");
        pins + sleeve.stiffness * (q[sleeve.a] - q[sleeve.b])
            + sleeve.damping * (rate[sleeve.a] - rate[sleeve.b])
            + self.loss_torque_on_carrier(carrier_speed, input_torque)
    }

    /// Input (sun s1) and output (carrier H) speeds [rad/s]: the rigid rotation at carrier speed
    /// Ω plus the elastic torsional rates.
    pub fn shaft_speeds(&self, carrier_speed: f64, rate: &[f64]) -> [f64; 2] {
        let l = &self.layout;
        [
            self.ratios.overall * carrier_speed + rate[l.sun1 + THETA],
            carrier_speed + rate[l.carrier + THETA],
        ]
    }

    /// Input and output shaft angles [rad]: the rigid rotation of the carrier angle plus the
    /// elastic torsion.
    pub fn shaft_angles(&self, carrier_angle: f64, q: &[f64]) -> [f64; 2] {
        let l = &self.layout;
        [
            self.ratios.overall * carrier_angle + q[l.sun1 + THETA],
            carrier_angle + q[l.carrier + THETA],
        ]
    }

    /// Dynamic transmission error of mesh j [m]: the transverse deflection of the loaded flank,
    /// error included, from its normal-plane deflection δ_n (signed like the reported force).
    pub fn transmission_error(&self, j: usize, normal_deflection: f64) -> f64 {
        let m = &self.meshes[j];
        normal_deflection * m.flank / m.cos_base_helix
    }

    /// Load sharing of a stage: max |F| over the planets / |mean F|, for its sun and its ring
    /// meshes apart, the larger of the two; 0 without load. (Apart: with the losses a planet's
    /// two meshes differ by its loss torque, which is not unequal sharing.)
    pub fn load_sharing(&self, forces: &[f64], stage: StageId) -> f64 {
        let groups =
            [MeshKind::External, MeshKind::Internal].map(|kind| self.mesh_group(stage, kind));
        load_sharing_of(groups.iter().map(|g| g.as_slice()), |j| forces[j])
    }

    /// Total rotational inertia of the rigid-body rotation referred to the carrier, J = rᵀMr
    /// [kg·m²] (attached shaft-line inertias included).
    pub fn rigid_body_inertia(&self) -> f64 {
        self.rigid_body.dot(&(&self.mass * &self.rigid_body))
    }

    /// A coupling by name (`r1-g1`, `g1-f1`, `f1-s2`, `r2-g2`, `g2-f2`, `f2-H`).
    pub fn coupling(&self, name: &str) -> &TorsionalCoupling {
        self.couplings
            .iter()
            .find(|c| c.name == name)
            .expect("coupling names are fixed by the assembly")
    }

    /// The formulas behind the exported matrices, for independent re-integration.
    pub fn conventions() -> &'static str {
        CONVENTIONS
    }
}

const CONVENTIONS: &str = "Equation: M q'' + (C + G) q' + K(t) q = F + F_e(t), SI units, q as in dof_names/dof_units \
(angles in rad are absolute rotation perturbations, CCW positive; the differential stage (s1, r1, H, p*) in the frame \
of carrier H, the encased stage in the fixed frame). G already includes the carrier speed (zero unless gyroscopic). \
K(t) = K + sum_j k0_j * D_j(t) * w_j w_j^T with D_j(t) = sum_{s=1..S} fourier_a[s-1] cos(s*phi_j) + fourier_b[s-1] sin(s*phi_j), \
phi_j(t) = 2*pi*(frequency_hz_j * t - phase_j); K already contains k0_j w_j w_j^T and C already contains damping_j w_j w_j^T. \
Normal-plane mesh deflection delta_j = w_j^T q + e_j(t), e_j(t) = error_amplitude_j * sin(phi_j(t) + error_phase_j). \
Normal mesh force F_n,j = k_j(t) delta_j + damping_j delta_j', k_j(t) = k0_j (1 + D_j(t)); reported (transverse, both helices) \
mesh force F_j = flank_j * cos_base_helix_j * F_n,j (flank = +1, the drive flank loaded, for the positive input torque of \
this export; -1 marks the coast flank of a negative torque, whose w and phases are those of the mirrored sense). Generalized force of the meshes on q: -sum_j F_n,j w_j, so the error excitation is \
F_e(t) = -sum_j w_j (k_j(t) e_j(t) + damping_j e_j'(t)). F = static generalized forces (input torque on s1.theta, minus load \
torque on H.theta, centrifugal force on each differential planet zeta, and the loss torques: on each planet theta \
against its carrier, on H.theta and, with a no-load loss, on s1.theta; zero with losses.enabled = false). The rigid-body vector r (K r = 0) is exported; \
remove it (e.g. project onto the M-orthogonal complement of r) for statics, modes and steady states.";

/// The larger over the given mesh groups of max |F_j| / |mean F_j| (`System::load_sharing`), 0
/// where a group's mean is zero or not finite; `force(j)` is mesh j's force.
pub fn load_sharing_of<'a>(
    groups: impl IntoIterator<Item = &'a [usize]>,
    force: impl Fn(usize) -> f64,
) -> f64 {
    let mut worst = 0.0_f64;
    for group in groups {
        let (mut sum, mut max, mut n) = (0.0, 0.0_f64, 0.0);
        for &j in group {
            let f = force(j);
            sum += f;
            max = max.max(f.abs());
            n += 1.0;
        }
        let mean = sum / n;
        if !(mean != 0.0 && mean.is_finite()) {
            return 0.0;
        }
        worst = worst.max(max / mean.abs());
    }
    worst
}
