//! Assembly of the lumped-parameter equations (physics.md §3, with the §0.1 decisions):
//!
//! ```text
//! M q'' + (C + G) q' + K(t) q = F + F_e(t)
//! K(t) = K̄ + Σ_j k0_j·[Σ_s a_js cos(2πs(f_j t − γ_j)) + b_js sin(2πs(f_j t − γ_j))]·w_j w_jᵀ
//! δ_j = w_jᵀ q + e_j(t),  e_j(t) = E_j sin(2π(f_j t − γ_j) + φ0_j)       (normal plane)
//! F_e = −Σ_j w_j [k_j(t) e_j(t) + c_j e_j'(t)]
//! ```
//! The differential stage is written in the frame of the carrier H (turning at Ω = ω_H), the
//! encased stage in the fixed frame; the stages couple through torsional members only.

use super::bearing::{Coefficients, JournalBearing};
use super::dofs::{Layout, THETA, X, Y};
use super::kinematics::{self, Ratios, Speeds, StageGeometry};
use super::mesh_stiffness::{StiffnessSeries, mesh_phases};
use super::params::{BearingMode, Gearbox, JournalParams, StageParams};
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
}

impl Default for ModelConfig {
    fn default() -> Self {
        ModelConfig {
            planet_support: PlanetSupport::Journal,
            carrier_support: CarrierSupport::Journal,
            gyroscopic: false,
            input_inertia: 0.0,
            output_inertia: 0.0,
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
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StageId {
    Differential,
    Encased,
}

impl StageId {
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
}

impl Mesh {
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
    /// Stiffness and damping in planet coordinates.
    pub k: Matrix2<f64>,
    pub d: Matrix2<f64>,
    /// Eccentricity ratio used (journal bearings).
    pub eccentricity: Option<f64>,
    /// Journal speed used for the coefficients [rad/s] (after the low-speed hold).
    pub journal_speed: f64,
    /// Static force the planet exerts on the pin, (ζ, η) [N].
    pub static_load: Vector2<f64>,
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
}

/// Errors from assembly (bad geometry or bearing data reaching the model).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssemblyError {
    #[error(transparent)]
    Mesh(#[from] super::mesh_stiffness::MeshError),
    #[error("{context}: {source}")]
    Bearing {
        context: String,
        source: super::bearing::BearingError,
    },
    #[error("input speed {0} rad/s is outside the allowed range: a finite value")]
    Speed(f64),
    #[error("{0}")]
    Invalid(String),
}

struct Builder {
    n: usize,
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    gyroscopic: DMatrix<f64>,
    centripetal: DMatrix<f64>,
}

impl Builder {
    fn body(&mut self, start: usize, mass: f64, inertia: f64) {
        self.mass[(start + X, start + X)] += mass;
        self.mass[(start + Y, start + Y)] += mass;
        self.mass[(start + THETA, start + THETA)] += inertia;
    }

    /// Δ = B q with force on the support K Δ + D Δ': adds Bᵀ K B and Bᵀ D B.
    fn support(&mut self, b: &DMatrix<f64>, k: &Matrix2<f64>, d: &Matrix2<f64>) {
        let kd = DMatrix::from_fn(2, 2, |i, j| k[(i, j)]);
        let dd = DMatrix::from_fn(2, 2, |i, j| d[(i, j)]);
        self.stiffness += b.transpose() * kd * b;
        self.damping += b.transpose() * dd * b;
    }

    /// Torsional spring κ between angles a and b (b may be absent: grounded).
    fn torsion(&mut self, a: usize, b: usize, kappa: f64, c: f64) {
        for (m, v) in [(&mut self.stiffness, kappa), (&mut self.damping, c)] {
            m[(a, a)] += v;
            m[(b, b)] += v;
            m[(a, b)] -= v;
            m[(b, a)] -= v;
        }
    }

    fn rank_one(&mut self, w: &DVector<f64>, k: f64, c: f64) {
        let ww = w * w.transpose();
        self.stiffness += &ww * k;
        self.damping += ww * c;
    }

    fn translation_b(&self, start: usize) -> DMatrix<f64> {
        let mut b = DMatrix::zeros(2, self.n);
        b[(0, start + X)] = 1.0;
        b[(1, start + Y)] = 1.0;
        b
    }

    /// Coriolis and centripetal terms of a body translating in the carrier frame (LP99).
    fn rotating_frame(&mut self, start: usize, mass: f64, omega: f64) {
        self.gyroscopic[(start + X, start + Y)] -= 2.0 * mass * omega;
        self.gyroscopic[(start + Y, start + X)] += 2.0 * mass * omega;
        for i in [start + X, start + Y] {
            self.stiffness[(i, i)] -= mass * omega * omega;
            self.centripetal[(i, i)] -= mass * omega * omega;
        }
    }
}

fn damping_coefficient(zeta: f64, k: f64, m: f64) -> f64 {
    2.0 * zeta * (k * m).sqrt()
}

fn reduced(a: f64, b: f64) -> f64 {
    a * b / (a + b)
}

fn journal(p: &JournalParams) -> JournalBearing {
    JournalBearing {
        diameter: p.diameter,
        width: p.width,
        viscosity: p.viscosity,
        clearance_ratio: p.clearance_ratio,
    }
}

/// Oil-film coefficients of a planet bearing in planet (ζ, η) coordinates (§7.5, decision 3).
fn planet_bearing_coefficients(
    params: &JournalParams,
    relative_spin: f64,
    load: Vector2<f64>,
    gb: &Gearbox,
    label: &str,
    notes: &mut Vec<String>,
) -> Result<(Coefficients, f64, f64), AssemblyError> {
    let bearing = journal(params);
    let err = |source| AssemblyError::Bearing {
        context: label.to_string(),
        source,
    };
    let omega = held_journal_speed(relative_spin.abs(), gb, label, notes);
    let eps = match params.mode {
        BearingMode::Paper => params.eccentricity,
        BearingMode::SelfConsistent if load.norm() < MIN_SELF_CONSISTENT_LOAD => {
            notes.push(format!(
                "{label}: the static load {:.3e} N is below {MIN_SELF_CONSISTENT_LOAD} N; the self-consistent \
                 eccentricity ratio is held at {MIN_SELF_CONSISTENT_ECCENTRICITY}",
                load.norm()
            ));
            MIN_SELF_CONSISTENT_ECCENTRICITY
        }
        BearingMode::SelfConsistent => {
            let eps = bearing
                .eccentricity_for_load(load.norm(), omega, gb.model.max_eccentricity)
                .map_err(err)?;
            if (eps - gb.model.max_eccentricity).abs() < 1e-12 {
                notes.push(format!(
                    "{label}: self-consistent eccentricity ratio held at model.max_eccentricity = {}",
                    gb.model.max_eccentricity
                ));
            }
            eps
        }
    };
    // The short-bearing forms assume rotation from u to v (CCW in the oriented frame); the
    // other sense mirrors them, continuously through a standstill.
    let c = bearing
        .coefficients(eps, omega)
        .map_err(err)?
        .with_rotation(rotation_factor(relative_spin, gb));
    // Without load (zero torque) no direction is preferred: keep the bearing frame.
    let direction = if load.norm() > 0.0 {
        load
    } else {
        Vector2::new(0.0, 1.0)
    };
    Ok((c.oriented(direction), eps, omega))
}

/// Sense of rotation for the oil-film coefficients: sign(ω) at and above the low-speed hold,
/// ω/ω_min below it (continuous through zero; see `Coefficients::with_rotation`).
fn rotation_factor(omega: f64, gb: &Gearbox) -> f64 {
    (omega / gb.model.min_journal_speed).clamp(-1.0, 1.0)
}

/// Below this static load a self-consistent bearing has no meaningful equilibrium [N].
const MIN_SELF_CONSISTENT_LOAD: f64 = 1e-6;
/// Eccentricity ratio used for a self-consistent bearing below `MIN_SELF_CONSISTENT_LOAD`.
const MIN_SELF_CONSISTENT_ECCENTRICITY: f64 = 1e-3;

/// Prefix of the note that lists the bearings below the low-speed hold.
const HOLD_NOTE: &str = "journal speed below model.min_journal_speed";

/// Journal speed with the low-speed hold (the short-bearing stiffness vanishes as ω → 0): below
/// `model.min_journal_speed` the direct terms keep their value there and the cross-coupling
/// falls with the speed (`rotation_factor`). The bearing is added to the one note that lists them.
fn held_journal_speed(omega: f64, gb: &Gearbox, label: &str, notes: &mut Vec<String>) -> f64 {
    let min = gb.model.min_journal_speed;
    if omega >= min {
        return omega;
    }
    let entry = format!("{label} ({omega:.3} rad/s)");
    match notes.iter_mut().find(|n| n.starts_with(HOLD_NOTE)) {
        Some(note) => {
            let at = note.rfind(';').unwrap_or(note.len());
            note.insert_str(at, &format!(", {entry}"));
        }
        None => notes.push(format!(
            "{HOLD_NOTE} = {min} rad/s: {entry}; the direct oil-film terms are held at their value \
             there and the cross-coupling falls linearly with the speed"
        )),
    }
    min
}

/// Geometry of one stage's mesh w-vectors. `sense` = +1 when the sun drives CCW, −1 when CW.
struct StageFrame<'a> {
    stage: &'a StageParams,
    geom: &'a StageGeometry,
    sense: f64,
}

impl StageFrame<'_> {
    fn planet_angle(&self, i: usize) -> f64 {
        2.0 * PI * i as f64 / self.stage.planets as f64
    }

    /// Transverse gradient of the sun–planet (`External`) or ring–planet deflection of planet i
    /// (0-based), generic formula §3.2: δ = (u_a − u_b)·n + ρ_a θ_a − ρ_b θ_b.
    fn mesh_gradient(
        &self,
        n_dof: usize,
        kind: MeshKind,
        central: usize,
        planet: usize,
        i: usize,
    ) -> DVector<f64> {
        let psi = self.planet_angle(i);
        let s = self.sense;
        let a = self.geom.pressure_angle;
        let (line_angle, rho_central, rho_planet) = match kind {
            MeshKind::External => (
                psi - s * a,
                s * self.geom.sun_base_radius,
                -s * self.geom.planet_base_radius,
            ),
            MeshKind::Internal => (
                psi + s * a,
                s * self.geom.ring_base_radius,
                s * self.geom.planet_base_radius,
            ),
        };
        // Force of the central member on the planet.
        let n = Vector2::new(-line_angle.sin(), line_angle.cos()) * s;
        let e_zeta = Vector2::new(psi.cos(), psi.sin());
        let e_eta = Vector2::new(-psi.sin(), psi.cos());
        let mut w = DVector::zeros(n_dof);
        w[central + X] = n.x;
        w[central + Y] = n.y;
        w[central + THETA] = rho_central;
        w[planet + X] = -n.dot(&e_zeta);
        w[planet + Y] = -n.dot(&e_eta);
        w[planet + THETA] = -rho_planet;
        w * self.geom.base_helix_angle.cos()
    }
}

/// Assembles the whole train at an operating point.
pub fn assemble(
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
) -> Result<System, AssemblyError> {
    if !op.input_speed.is_finite() {
        return Err(AssemblyError::Speed(op.input_speed));
    }
    for (name, v) in [
        ("input inertia", config.input_inertia),
        ("output inertia", config.output_inertia),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(AssemblyError::Invalid(format!(
                "{name} = {v} kg·m² is outside the allowed range: finite and >= 0"
            )));
        }
    }
    for (name, v) in [
        ("input torque", op.input_torque),
        ("load torque", op.load_torque),
    ] {
        if !v.is_finite() {
            return Err(AssemblyError::Invalid(format!(
                "{name} = {v} is outside the allowed range: a finite value"
            )));
        }
    }
    if gb.carrier.bearing.mode != BearingMode::Paper {
        return Err(AssemblyError::Invalid(
            "carrier.bearing.mode = self-consistent is outside the allowed range: \"paper\" only \
             (no static load fixes the carrier bearing, decision 4)"
                .into(),
        ));
    }
    let d = &gb.differential;
    let e = &gb.encased;
    let n1 = d.planets as usize;
    let n2 = e.planets as usize;
    let layout = Layout::new(n1, n2);
    let n = layout.len();
    let g1 = StageGeometry::new(d)?;
    let g2 = StageGeometry::new(e)?;
    let ratios = Ratios::new(gb);
    let speeds = kinematics::speeds(gb, op.input_speed);
    let omega = speeds.carrier;
    let (fm1, fm2) = kinematics::mesh_frequencies(gb, op.input_speed);
    let (fs1, fs2) = kinematics::static_mesh_forces(gb, &g1, &g2, op.input_torque);
    let bearing_loads = planet_bearing_loads(gb, &[g1, g2], op.input_torque, omega);
    // The loaded flank of both stages follows the sign of the transmitted (input) torque.
    let flank = loaded_flank(op.input_torque);
    let zs = gb.model.support_damping_ratio;
    let mut notes = Vec::new();

    let mut bld = Builder {
        n,
        mass: DMatrix::zeros(n, n),
        damping: DMatrix::zeros(n, n),
        stiffness: DMatrix::zeros(n, n),
        gyroscopic: DMatrix::zeros(n, n),
        centripetal: DMatrix::zeros(n, n),
    };
    let mut force = DVector::zeros(n);
    let mut centrifugal = DVector::zeros(n);

    // Bodies.
    bld.body(layout.sun1, d.sun.mass, d.sun.inertia);
    bld.body(layout.ring1, d.ring.mass, d.ring.inertia);
    bld.body(layout.carrier, gb.carrier.mass, gb.carrier.inertia);
    for &p in &layout.planets1 {
        bld.body(p, d.planet.mass, d.planet.inertia);
    }
    bld.body(layout.sun2, e.sun.mass, e.sun.inertia);
    bld.body(layout.ring2, e.ring.mass, e.ring.inertia);
    for &m in &layout.planets2 {
        bld.body(m, e.planet.mass, e.planet.inertia);
    }
    let c = &gb.couplings;
    for (i, inertia) in [
        (layout.g1, c.g1_inertia),
        (layout.f1, c.f1_inertia),
        (layout.g2, c.g2_inertia),
        (layout.f2, c.f2_inertia),
    ] {
        bld.mass[(i, i)] += inertia;
    }

    // Isotropic radial supports of the floating suns and rings (fixed to the casing; isotropic, so
    // the same in the carrier frame).
    for (start, body) in [
        (layout.sun1, d.sun),
        (layout.ring1, d.ring),
        (layout.sun2, e.sun),
        (layout.ring2, e.ring),
    ] {
        let k = body.support_stiffness;
        let cd = damping_coefficient(zs, k, body.mass);
        let b = bld.translation_b(start);
        bld.support(&b, &(Matrix2::identity() * k), &(Matrix2::identity() * cd));
    }

    // Carrier bearing No. 15 in the carrier frame.
    let carrier_bearing = match config.carrier_support {
        CarrierSupport::Journal => {
            let jb = journal(&gb.carrier.bearing);
            let label = "carrier bearing";
            let w = held_journal_speed(omega.abs(), gb, label, &mut notes);
            let coeffs = jb
                .coefficients(gb.carrier.bearing.eccentricity, w)
                .map_err(|source| AssemblyError::Bearing {
                    context: label.into(),
                    source,
                })?
                .with_rotation(rotation_factor(omega, gb))
                .rotation_invariant();
            let d_iso = 0.5 * (coeffs.d[(0, 0)] + coeffs.d[(1, 1)]);
            let j = Matrix2::new(0.0, -1.0, 1.0, 0.0);
            // Decision 14: a housing-fixed damper seen from the carrier frame adds Ω·d_iso·J.
            (coeffs.k + j * (omega * d_iso), coeffs.d)
        }
        CarrierSupport::Spring => {
            let k = gb.model.carrier_spring_stiffness;
            let cd = damping_coefficient(zs, k, gb.carrier.mass);
            (Matrix2::identity() * k, Matrix2::identity() * cd)
        }
    };
    {
        let b = bld.translation_b(layout.carrier);
        bld.support(&b, &carrier_bearing.0, &carrier_bearing.1);
    }

    // Torsional couplings (decision 13: damping from the reduced inertia).
    let tors = [
        (
            "r1-g1",
            layout.ring1 + THETA,
            layout.g1,
            c.r1_g1.torsional_stiffness(),
        ),
        ("g1-f1", layout.g1, layout.f1, c.g1_f1.torsional_stiffness()),
        (
            "f1-s2",
            layout.f1,
            layout.sun2 + THETA,
            c.f1_s2_shaft_stiffness,
        ),
        (
            "r2-g2",
            layout.ring2 + THETA,
            layout.g2,
            c.r2_g2.torsional_stiffness(),
        ),
        ("g2-f2", layout.g2, layout.f2, c.g2_f2.torsional_stiffness()),
        (
            "f2-H",
            layout.f2,
            layout.carrier + THETA,
            c.f2_h_shaft_stiffness,
        ),
    ];
    let mut couplings = Vec::new();
    for (name, a, b, kappa) in tors {
        let i_red = reduced(bld.mass[(a, a)], bld.mass[(b, b)]);
        let damping = damping_coefficient(zs, kappa, i_red);
        bld.torsion(a, b, kappa, damping);
        couplings.push(TorsionalCoupling {
            name,
            a,
            b,
            stiffness: kappa,
            damping,
        });
    }

    // Meshes and planet bearings, stage by stage.
    let mut meshes = Vec::new();
    let mut planet_bearings = Vec::new();
    let frames = [
        (
            StageId::Differential,
            StageFrame {
                stage: d,
                geom: &g1,
                sense: flank,
            },
            layout.sun1,
            layout.ring1,
            &layout.planets1,
            fm1,
            fs1,
            speeds.planet_relative,
        ),
        (
            StageId::Encased,
            StageFrame {
                stage: e,
                geom: &g2,
                sense: -flank,
            },
            layout.sun2,
            layout.ring2,
            &layout.planets2,
            fm2,
            fs2,
            speeds.star_planet,
        ),
    ];
    for (stage_id, frame, sun, ring, planets, fm, fs, spin) in frames {
        let st = frame.stage;
        let geom = frame.geom;
        let harmonics = gb.model.stiffness_harmonics;
        let series_sun = StiffnessSeries::herringbone(
            geom.contact_ratio_sun,
            geom.overlap_ratio,
            harmonics,
            st.apex_stagger,
        )?;
        let series_ring = StiffnessSeries::herringbone(
            geom.contact_ratio_ring,
            geom.overlap_ratio,
            harmonics,
            st.apex_stagger,
        )?;
        let phases = mesh_phases(st.sun_teeth, st.ring_teeth, st.planets, frame.sense > 0.0);
        let m_sun = st.sun.inertia / geom.sun_base_radius.powi(2);
        let m_planet = st.planet.inertia / geom.planet_base_radius.powi(2);
        let m_ring = st.ring.inertia / geom.ring_base_radius.powi(2);
        let zeta = gb.model.mesh_damping_ratio;
        let cos_bb = geom.base_helix_angle.cos();
        for (i, &p) in planets.iter().enumerate() {
            for (kind, central, k0, series, m_central, phase) in [
                (
                    MeshKind::External,
                    sun,
                    st.sun_planet_stiffness,
                    &series_sun,
                    m_sun,
                    phases[i].0,
                ),
                (
                    MeshKind::Internal,
                    ring,
                    st.ring_planet_stiffness,
                    &series_ring,
                    m_ring,
                    phases[i].1,
                ),
            ] {
                let w = frame.mesh_gradient(n, kind, central, p, i);
                let cm = damping_coefficient(zeta, k0, reduced(m_central, m_planet));
                bld.rank_one(&w, k0, cm);
                meshes.push(Mesh {
                    name: format!("{}_{}_{}", stage_id.as_str(), kind.as_str(), i + 1),
                    stage: stage_id,
                    kind,
                    planet: i + 1,
                    w,
                    k0,
                    series: series.clone(),
                    phase,
                    frequency_hz: fm,
                    error_amplitude: st.error_amplitude * cos_bb,
                    error_phase: st.error_phase_deg.to_radians(),
                    damping: cm,
                    cos_base_helix: cos_bb,
                    flank,
                    static_force: fs,
                });
            }

            // Planet bearing: Δ = (ζ, η) − pin, pin = T_i q_H in the carrier frame, fixed in the
            // encased stage.
            let psi = frame.planet_angle(i);
            let mut b = DMatrix::zeros(2, n);
            b[(0, p + X)] = 1.0;
            b[(1, p + Y)] = 1.0;
            let per_speed_squared = if stage_id == StageId::Differential {
                let h = layout.carrier;
                b[(0, h + X)] = -psi.cos();
                b[(0, h + Y)] = -psi.sin();
                b[(1, h + X)] = psi.sin();
                b[(1, h + Y)] = -psi.cos();
                b[(1, h + THETA)] = -geom.centre_distance;
                st.planet.mass * geom.centre_distance
            } else {
                0.0
            };
            let load = bearing_loads[usize::from(stage_id == StageId::Encased)];
            force[p + X] += load.x;
            centrifugal[p + X] += per_speed_squared;
            let label = format!("{} planet bearing {}", stage_id.as_str(), i + 1);
            let (k, dm, eps, w) = match config.planet_support {
                PlanetSupport::Journal => {
                    let (coef, eps, w) = planet_bearing_coefficients(
                        &st.planet_bearing,
                        spin,
                        load,
                        gb,
                        &label,
                        &mut notes,
                    )?;
                    (coef.k, coef.d, Some(eps), w)
                }
                PlanetSupport::Spring => {
                    let k = gb.model.planet_spring_stiffness;
                    let cd = damping_coefficient(zs, k, st.planet.mass);
                    (
                        Matrix2::identity() * k,
                        Matrix2::identity() * cd,
                        None,
                        spin.abs(),
                    )
                }
            };
            bld.support(&b, &k, &dm);
            planet_bearings.push(PlanetBearing {
                name: label,
                stage: stage_id,
                planet: i + 1,
                b,
                k,
                d: dm,
                eccentricity: eps,
                journal_speed: w,
                static_load: load,
            });
        }
    }
    notes.dedup();

    if config.gyroscopic {
        for &start in [layout.sun1, layout.ring1].iter() {
            let mass = bld.mass[(start + X, start + X)];
            bld.rotating_frame(start, mass, omega);
        }
        bld.rotating_frame(layout.carrier, gb.carrier.mass, omega);
        for &p in &layout.planets1 {
            bld.rotating_frame(p, d.planet.mass, omega);
        }
    }

    // Shaft-line inertias, after the coupling damping: they belong to the installation, not to
    // the gearbox, and leave its damping unchanged.
    bld.mass[(layout.sun1 + THETA, layout.sun1 + THETA)] += config.input_inertia;
    bld.mass[(layout.carrier + THETA, layout.carrier + THETA)] += config.output_inertia;

    // Torques.
    force[layout.sun1 + THETA] += op.input_torque;
    force[layout.carrier + THETA] -= op.load_torque;

    let rigid_body = rigid_body_vector(gb, &layout, &g1);
    Ok(System {
        layout,
        config: *config,
        operating_point: *op,
        speeds,
        ratios,
        geometry: [g1, g2],
        mass: bld.mass,
        damping: bld.damping,
        gyroscopic: bld.gyroscopic,
        stiffness: bld.stiffness,
        centripetal: bld.centripetal,
        force,
        centrifugal,
        mesh_angle_per_carrier_angle: [
            flank * d.sun_teeth as f64 * (ratios.overall - 1.0),
            flank * e.ring_teeth as f64,
        ],
        meshes,
        planet_bearings,
        couplings,
        carrier_bearing,
        rigid_body,
        static_mesh_force: [fs1, fs2],
        notes,
    })
}

/// The loaded flank for an input torque: +1 drive (forward), −1 coast (negative torque).
pub fn loaded_flank(input_torque: f64) -> f64 {
    if input_torque < 0.0 { -1.0 } else { 1.0 }
}

/// Static force a planet exerts on its pin, in planet (ζ radial, η tangential) coordinates [N],
/// for the differential and the encased stage: the centrifugal force M_p·r_c·Ω² (differential
/// planets only) and 2·F_s·cos α_t on the loaded flank (physics.md §8; its sign follows the
/// input torque).
pub fn planet_bearing_loads(
    gb: &Gearbox,
    geometry: &[StageGeometry; 2],
    input_torque: f64,
    carrier_speed: f64,
) -> [Vector2<f64>; 2] {
    let [g1, g2] = geometry;
    let (fs1, fs2) = kinematics::static_mesh_forces(gb, g1, g2, input_torque);
    [
        Vector2::new(
            gb.differential.planet.mass * g1.centre_distance * carrier_speed * carrier_speed,
            2.0 * fs1 * g1.pressure_angle.cos(),
        ),
        Vector2::new(0.0, -2.0 * fs2 * g2.pressure_angle.cos()),
    ]
}

/// Kinematic rigid-body motion for a unit carrier rotation (physics.md §1.1, §3.6): every
/// angle follows the speed ratio, the differential planets ride on their pins (η = r_c).
pub fn rigid_body_vector(gb: &Gearbox, layout: &Layout, g1: &StageGeometry) -> DVector<f64> {
    let s = kinematics::speeds(gb, Ratios::new(gb).overall);
    let mut r = DVector::zeros(layout.len());
    r[layout.sun1 + THETA] = s.sun1;
    r[layout.ring1 + THETA] = s.ring1;
    r[layout.carrier + THETA] = s.carrier;
    for &p in &layout.planets1 {
        r[p + Y] = g1.centre_distance * s.carrier;
        r[p + THETA] = s.carrier + s.planet_relative;
    }
    r[layout.g1] = s.ring1;
    r[layout.f1] = s.ring1;
    r[layout.sun2 + THETA] = s.sun2;
    r[layout.ring2 + THETA] = s.ring2;
    for &m in &layout.planets2 {
        r[m + THETA] = s.star_planet;
    }
    r[layout.g2] = s.ring2;
    r[layout.f2] = s.ring2;
    r
}

impl System {
    pub fn dof(&self) -> usize {
        self.layout.len()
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
            for (k, (x, v)) in q.iter().zip(rate).enumerate() {
                let c = pb.b[(r, k)];
                if c != 0.0 {
                    delta[r] += c * x;
                    delta_rate[r] += c * v;
                }
            }
        }
        pb.k * delta + pb.d * delta_rate
    }

    /// Torque delivered into the carrier H [N·m]: the differential planet pins, r_c·Σ F_η, plus
    /// the f2–H sleeve, κ(θ_f2 − θ_H) + c(θ̇_f2 − θ̇_H) (statics: `StaticSolution::output_torque`).
    pub fn output_torque(&self, q: &[f64], rate: &[f64]) -> f64 {
        let r_c = self.geometry[0].centre_distance;
        let pins: f64 = (0..self.planet_bearings.len())
            .filter(|&b| self.planet_bearings[b].stage == StageId::Differential)
            .map(|b| r_c * self.bearing_force(b, q, rate).y)
            .sum();
        let sleeve = self.coupling("f2-H");
        pins + sleeve.stiffness * (q[sleeve.a] - q[sleeve.b])
            + sleeve.damping * (rate[sleeve.a] - rate[sleeve.b])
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
torque on H.theta, centrifugal force on each differential planet zeta). The rigid-body vector r (K r = 0) is exported; \
remove it (e.g. project onto the M-orthogonal complement of r) for statics, modes and steady states.";
