//! Assembly of the lumped-parameter equations (docs/model.md §3, with the §0.1 decisions):
//!
//! ```text
//! M q'' + (C + G) q' + K(t) q = F + F_e(t)
//! K(t) = K̄ + Σ_j k0_j·[Σ_s a_js cos(2πs(f_j t − γ_j)) + b_js sin(2πs(f_j t − γ_j))]·w_j w_jᵀ
//! δ_j = w_jᵀ q + e_j(t),  e_j(t) = E_j sin(2π(f_j t − γ_j) + φ0_j)       (normal plane)
//! F_e = −Σ_j w_j [k_j(t) e_j(t) + c_j e_j'(t)]
//! ```
//! The differential stage is written in the frame of the carrier H (turning at Ω = ω_H), the
//! encased stage in the fixed frame; the stages couple through torsional members only.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

pub use super::system::*;

use super::bearing::{Coefficients, JournalBearing};
use super::dofs::{Layout, THETA, X, Y};
use super::kinematics::{self, Ratios, StageGeometry};
use super::mesh_stiffness::{StiffnessSeries, mesh_phases};
use super::params::{BearingMode, Gearbox, JournalParams, StageParams};
use nalgebra::{DMatrix, DVector, Matrix2, Vector2};
use std::f64::consts::PI;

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

/// Static force a planet exerts on its pin, in planet (ζ radial, η tangential) coordinates [N],
/// for the differential and the encased stage: the centrifugal force M_p·r_c·Ω² (differential
/// planets only) and 2·F_s·cos α_t on the loaded flank (docs/model.md §8; its sign follows the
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

/// Kinematic rigid-body motion for a unit carrier rotation (docs/model.md §1.1, §3.6): every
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
