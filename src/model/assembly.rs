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
    /// An attached shaft-line inertia (`name`: "input inertia", "output inertia") that is
    /// negative or not finite.
    #[error("{name} = {value} kg·m² is outside the allowed range: finite and >= 0")]
    Inertia { name: &'static str, value: f64 },
    /// A torque of the operating point (`name`: "input torque", "load torque") that is not finite.
    #[error("{name} = {value} is outside the allowed range: a finite value")]
    Torque { name: &'static str, value: f64 },
    /// The carrier bearing is not in paper mode.
    #[error(
        "carrier.bearing.mode = self-consistent is outside the allowed range: \"paper\" only \
         (no static load sets the carrier bearing's eccentricity, so it must be given)"
    )]
    CarrierBearingMode,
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
        // bᵀ K b over the few coordinates b touches (b is a 2 × n selector or projection).
        let cols: Vec<usize> = (0..b.ncols())
            .filter(|&j| b[(0, j)] != 0.0 || b[(1, j)] != 0.0)
            .collect();
        for (m, e) in [(&mut self.stiffness, k), (&mut self.damping, d)] {
            for &i in &cols {
                for &j in &cols {
                    let mut v = 0.0;
                    for r in 0..2 {
                        for c in 0..2 {
                            v += b[(r, i)] * e[(r, c)] * b[(c, j)];
                        }
                    }
                    m[(i, j)] += v;
                }
            }
        }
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
        let nz: Vec<(usize, f64)> = w
            .iter()
            .copied()
            .enumerate()
            .filter(|(_, v)| *v != 0.0)
            .collect();
        for &(i, wi) in &nz {
            for &(j, wj) in &nz {
                let ww = wi * wj;
                self.stiffness[(i, j)] += ww * k;
                self.damping[(i, j)] += ww * c;
            }
        }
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

/// Oil-film coefficients of a planet bearing in planet (ζ, η) coordinates (§7.5, decision 3),
/// with its eccentricity ratio and journal speed; the notes on holds go to `notes` (none when
/// absent: the time integration's evaluation between assemblies).
fn planet_bearing_coefficients(
    params: &JournalParams,
    relative_spin: f64,
    load: Vector2<f64>,
    gb: &Gearbox,
    label: &str,
    mut notes: Option<&mut Vec<String>>,
) -> Result<(Coefficients, f64, f64), AssemblyError> {
    let bearing = journal(params);
    let err = |source| AssemblyError::Bearing {
        context: label.to_string(),
        source,
    };
    let omega = match notes.as_deref_mut() {
        Some(notes) => held_journal_speed(relative_spin.abs(), gb, label, notes),
        None => relative_spin.abs().max(gb.model.min_journal_speed),
    };
    let eps = match params.mode {
        BearingMode::Paper => params.eccentricity,
        BearingMode::SelfConsistent if load.norm() < MIN_SELF_CONSISTENT_LOAD => {
            if let Some(notes) = notes {
                notes.push(format!(
                    "{label}: the static load {:.3e} N is below {MIN_SELF_CONSISTENT_LOAD} N; the self-consistent \
                     eccentricity ratio is held at {MIN_SELF_CONSISTENT_ECCENTRICITY}",
                    load.norm()
                ));
            }
            MIN_SELF_CONSISTENT_ECCENTRICITY
        }
        BearingMode::SelfConsistent => {
            let eps = bearing
                .eccentricity_for_load(load.norm(), omega, gb.model.max_eccentricity)
                .map_err(err)?;
            if let Some(notes) = notes
                && (eps - gb.model.max_eccentricity).abs() < 1e-12
            {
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

/// The oil-film state every planet bearing of a stage shares (they carry the same static load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanetFilm {
    /// Stiffness and damping in planet (ζ, η) coordinates [N/m, N·s/m].
    pub k: Matrix2<f64>,
    pub d: Matrix2<f64>,
    pub eccentricity: f64,
    /// Journal speed with the low-speed hold [rad/s].
    pub journal_speed: f64,
    pub static_load: Vector2<f64>,
}

/// The journal-bearing films of both stages' planets as functions of the carrier speed Ω and
/// the input torque T_D, as `assemble` sets them (without its notes): what the time
/// integration evaluates between assemblies, where the films follow the speed and the load
/// continuously. What depends on neither (the bearings' scales, paper-mode dimensionless
/// coefficients, the load's geometry, the speed ratios) is computed once.
#[derive(Debug, Clone)]
pub struct FilmModel {
    stages: [StageFilm; 2],
    min_journal_speed: f64,
    max_eccentricity: f64,
}

#[derive(Debug, Clone)]
struct StageFilm {
    label: &'static str,
    bearing: JournalBearing,
    mode: BearingMode,
    /// Paper mode: the given eccentricity ratio and its dimensionless coefficients.
    paper: Option<(f64, super::bearing::Dimensionless)>,
    /// μB³/(ψ³d²) [N·s/m].
    damping_scale: f64,
    /// Planet spin relative to its pin per carrier speed.
    spin_per_carrier: f64,
    /// Static mesh force per input torque [N/(N·m)], and the load's tangential and radial
    /// factors (cos α_s + cos α_r, sin α_s − sin α_r) and sign of the tangential part.
    force_per_torque: f64,
    tangential: f64,
    radial: f64,
    /// Centrifugal force per Ω² [N·s²] (differential planets only).
    centrifugal: f64,
}

impl FilmModel {
    pub fn new(gb: &Gearbox, geometry: &[StageGeometry; 2]) -> Result<FilmModel, AssemblyError> {
        let r = Ratios::new(gb);
        let d = &gb.differential;
        let e = &gb.encased;
        let [g1, g2] = geometry;
        let stage = |label: &'static str,
                     params: &JournalParams,
                     spin_per_carrier: f64,
                     force_per_torque: f64,
                     g: &StageGeometry,
                     sign: f64,
                     centrifugal: f64| {
            let bearing = journal(params);
            let err = |source| AssemblyError::Bearing {
                context: label.to_string(),
                source,
            };
            bearing.validate().map_err(err)?;
            let paper = match params.mode {
                BearingMode::Paper => Some((
                    params.eccentricity,
                    super::bearing::dimensionless(params.eccentricity).map_err(err)?,
                )),
                BearingMode::SelfConsistent => None,
            };
            Ok::<StageFilm, AssemblyError>(StageFilm {
                label,
                bearing,
                mode: params.mode,
                paper,
                damping_scale: bearing.damping_scale(),
                spin_per_carrier,
                force_per_torque,
                tangential: sign * (g.pressure_angle.cos() + g.pressure_angle_ring.cos()),
                radial: g.pressure_angle.sin() - g.pressure_angle_ring.sin(),
                centrifugal,
            })
        };
        Ok(FilmModel {
            stages: [
                stage(
                    "differential planet bearings",
                    &d.planet_bearing,
                    -(d.sun_teeth as f64 / d.planet_teeth as f64) * (r.overall - 1.0),
                    1.0 / (d.planets as f64 * g1.sun_base_radius),
                    g1,
                    1.0,
                    d.planet.mass * g1.centre_distance,
                )?,
                stage(
                    "encased planet bearings",
                    &e.planet_bearing,
                    (e.sun_teeth as f64 / e.planet_teeth as f64) * r.u2,
                    r.u1 / (e.planets as f64 * g2.sun_base_radius),
                    g2,
                    -1.0,
                    0.0,
                )?,
            ],
            min_journal_speed: gb.model.min_journal_speed,
            max_eccentricity: gb.model.max_eccentricity,
        })
    }

    /// Both stages' films at carrier speed Ω and input torque T_D.
    pub fn films(
        &self,
        carrier_speed: f64,
        input_torque: f64,
    ) -> Result<[PlanetFilm; 2], AssemblyError> {
        let [a, b] = &self.stages;
        Ok([
            self.film(a, carrier_speed, input_torque)?,
            self.film(b, carrier_speed, input_torque)?,
        ])
    }

    fn film(&self, s: &StageFilm, omega: f64, torque: f64) -> Result<PlanetFilm, AssemblyError> {
        let err = |source| AssemblyError::Bearing {
            context: s.label.to_string(),
            source,
        };
        let spin = s.spin_per_carrier * omega;
        let force = s.force_per_torque * torque;
        // The static load as `planet_bearing_loads` has it.
        let load = Vector2::new(
            s.centrifugal * omega * omega + force.abs() * s.radial,
            force * s.tangential,
        );
        let journal_speed = spin.abs().max(self.min_journal_speed);
        let (eps, c) = match (&s.paper, s.mode) {
            (Some((eps, dimensionless)), _) => (
                *eps,
                Coefficients {
                    k: dimensionless.k * (s.damping_scale * journal_speed),
                    d: dimensionless.d * s.damping_scale,
                },
            ),
            (None, _) => {
                let eps = if load.norm() < MIN_SELF_CONSISTENT_LOAD {
                    MIN_SELF_CONSISTENT_ECCENTRICITY
                } else {
                    s.bearing
                        .eccentricity_for_load(load.norm(), journal_speed, self.max_eccentricity)
                        .map_err(err)?
                };
                (
                    eps,
                    s.bearing.coefficients(eps, journal_speed).map_err(err)?,
                )
            }
        };
        let c = c.with_rotation((spin / self.min_journal_speed).clamp(-1.0, 1.0));
        let direction = if load.norm() > 0.0 {
            load
        } else {
            Vector2::new(0.0, 1.0)
        };
        let c = c.oriented(direction);
        Ok(PlanetFilm {
            k: c.k,
            d: c.d,
            eccentricity: eps,
            journal_speed,
            static_load: load,
        })
    }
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
#[derive(Clone, Copy)]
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
        let (line_angle, rho_central, rho_planet) = match kind {
            MeshKind::External => (
                psi - s * self.geom.pressure_angle,
                s * self.geom.sun_base_radius,
                -s * self.geom.planet_base_radius,
            ),
            MeshKind::Internal => (
                psi + s * self.geom.pressure_angle_ring,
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

/// One stage as the assembly walks it: where its members sit in q and what the operating point
/// gives it.
struct StageAssembly<'a> {
    id: StageId,
    frame: StageFrame<'a>,
    sun: usize,
    ring: usize,
    planets: &'a [usize],
    /// Mesh frequency [Hz].
    mesh_frequency: f64,
    /// Static transverse mesh force T/(N r_b) [N].
    static_force: f64,
    /// Spin of the planets relative to their pins [rad/s] (the journal speed).
    planet_spin: f64,
    /// External static radial force on each planet [N]: the centrifugal M_p r_c Ω² (differential).
    centrifugal_force: f64,
}

/// What the element functions add to besides the matrices.
struct Parts {
    force: DVector<f64>,
    centrifugal: DVector<f64>,
    meshes: Vec<Mesh>,
    planet_bearings: Vec<PlanetBearing>,
    notes: Vec<String>,
}

/// Assembles the whole train at an operating point: the elements in a fixed order (bodies,
/// central supports, carrier bearing, couplings, each stage's meshes and planet bearings,
/// rotating-frame terms, shaft-line inertias, torques).
pub fn assemble(
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
) -> Result<System, AssemblyError> {
    check_inputs(gb, config, op)?;
    let d = &gb.differential;
    let e = &gb.encased;
    let layout = Layout::new(d.planets as usize, e.planets as usize);
    let n = layout.len();
    let g1 = StageGeometry::new(d)?;
    let g2 = StageGeometry::new(e)?;
    let ratios = Ratios::new(gb);
    let speeds = kinematics::speeds(gb, op.input_speed);
    let omega = speeds.carrier;
    let (fm1, fm2) = kinematics::mesh_frequencies(gb, op.input_speed);
    let (fs1, fs2) = kinematics::static_mesh_forces(gb, &g1, &g2, op.input_torque);
    // The loaded flank of both stages follows the sign of the transmitted (input) torque.
    let flank = loaded_flank(op.input_torque);
    let mut parts = Parts {
        force: DVector::zeros(n),
        centrifugal: DVector::zeros(n),
        meshes: Vec::new(),
        planet_bearings: Vec::new(),
        notes: gb.plausibility_notes(),
    };
    let mut bld = Builder {
        n,
        mass: DMatrix::zeros(n, n),
        damping: DMatrix::zeros(n, n),
        stiffness: DMatrix::zeros(n, n),
        gyroscopic: DMatrix::zeros(n, n),
        centripetal: DMatrix::zeros(n, n),
    };

    add_bodies(&mut bld, gb, &layout);
    add_central_supports(&mut bld, gb, &layout);
    let carrier_bearing = carrier_bearing(gb, config, omega, &mut parts.notes)?;
    bld.support(
        &bld.translation_b(layout.carrier),
        &carrier_bearing.0,
        &carrier_bearing.1,
    );
    let couplings = add_couplings(&mut bld, gb, &layout);
    let bearing_loads = planet_bearing_loads(gb, &[g1, g2], op.input_torque, omega);
    let stages = [
        StageAssembly {
            id: StageId::Differential,
            frame: StageFrame {
                stage: d,
                geom: &g1,
                sense: flank,
            },
            sun: layout.sun1,
            ring: layout.ring1,
            planets: &layout.planets1,
            mesh_frequency: fm1,
            static_force: fs1,
            planet_spin: speeds.planet_relative,
            centrifugal_force: centrifugal_planet_force(gb, &g1, omega),
        },
        StageAssembly {
            id: StageId::Encased,
            frame: StageFrame {
                stage: e,
                geom: &g2,
                sense: -flank,
            },
            sun: layout.sun2,
            ring: layout.ring2,
            planets: &layout.planets2,
            mesh_frequency: fm2,
            static_force: fs2,
            planet_spin: speeds.star_planet,
            centrifugal_force: 0.0,
        },
    ];
    for stage in &stages {
        let load = bearing_loads[stage.id.index()];
        add_stage(
            &mut bld, &mut parts, gb, config, &layout, stage, flank, load,
        )?;
    }
    parts.notes.dedup();
    if config.gyroscopic {
        add_rotating_frame_terms(&mut bld, gb, &layout, omega);
    }

    // Shaft-line inertias, after the coupling damping: they belong to the installation, not to
    // the gearbox, and leave its damping unchanged.
    bld.mass[(layout.sun1 + THETA, layout.sun1 + THETA)] += config.input_inertia;
    bld.mass[(layout.carrier + THETA, layout.carrier + THETA)] += config.output_inertia;

    // Torques.
    parts.force[layout.sun1 + THETA] += op.input_torque;
    parts.force[layout.carrier + THETA] -= op.load_torque;

    let rigid_body = rigid_body_vector(gb, &layout, &g1);
    let geometry = [g1, g2];
    let losses = config.losses.then(|| {
        super::losses::loss_model(
            gb,
            &super::losses::LossInputs {
                layout: &layout,
                geometry: &geometry,
                speeds: &speeds,
                rigid_body: &rigid_body,
                planet_bearings: &parts.planet_bearings,
                input_torque: op.input_torque,
            },
        )
    });
    if let Some(l) = &losses {
        parts.force += l.force(n, omega, op.input_torque);
    }
    Ok(System {
        layout,
        config: *config,
        operating_point: *op,
        speeds,
        ratios,
        geometry,
        mass: bld.mass,
        damping: bld.damping,
        gyroscopic: bld.gyroscopic,
        stiffness: bld.stiffness,
        centripetal: bld.centripetal,
        force: parts.force,
        centrifugal: parts.centrifugal,
        mesh_angle_per_carrier_angle: [
            flank * d.sun_teeth as f64 * (ratios.overall - 1.0),
            flank * e.ring_teeth as f64,
        ],
        meshes: parts.meshes,
        planet_bearings: parts.planet_bearings,
        couplings,
        carrier_bearing,
        rigid_body,
        static_mesh_force: [fs1, fs2],
        notes: parts.notes,
        losses,
    })
}

/// Finite speed and torques, non-negative attached inertias, a paper-mode carrier bearing.
fn check_inputs(
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
) -> Result<(), AssemblyError> {
    if !op.input_speed.is_finite() {
        return Err(AssemblyError::Speed(op.input_speed));
    }
    for (name, v) in [
        ("input inertia", config.input_inertia),
        ("output inertia", config.output_inertia),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(AssemblyError::Inertia { name, value: v });
        }
    }
    for (name, v) in [
        ("input torque", op.input_torque),
        ("load torque", op.load_torque),
    ] {
        if !v.is_finite() {
            return Err(AssemblyError::Torque { name, value: v });
        }
    }
    if gb.carrier.bearing.mode != BearingMode::Paper {
        return Err(AssemblyError::CarrierBearingMode);
    }
    Ok(())
}

/// Masses and inertias of every body and the torsional inertias of the floating members.
fn add_bodies(bld: &mut Builder, gb: &Gearbox, layout: &Layout) {
    let (d, e) = (&gb.differential, &gb.encased);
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
}

/// Isotropic radial supports of the floating suns and rings (fixed to the casing; isotropic, so
/// the same in the carrier frame).
fn add_central_supports(bld: &mut Builder, gb: &Gearbox, layout: &Layout) {
    let (d, e) = (&gb.differential, &gb.encased);
    let zs = gb.model.support_damping_ratio;
    for (start, k, mass) in [
        (layout.sun1, d.sun.support_stiffness, d.sun.mass),
        (layout.ring1, d.ring.support_stiffness, d.ring.mass),
        (layout.sun2, e.sun.support_stiffness, e.sun.mass),
        (layout.ring2, e.ring.support_stiffness, e.ring.mass),
    ] {
        let cd = damping_coefficient(zs, k, mass);
        let b = bld.translation_b(start);
        bld.support(&b, &(Matrix2::identity() * k), &(Matrix2::identity() * cd));
    }
}

/// Stiffness and damping of the carrier bearing No. 15 in the carrier frame.
fn carrier_bearing(
    gb: &Gearbox,
    config: &ModelConfig,
    omega: f64,
    notes: &mut Vec<String>,
) -> Result<(Matrix2<f64>, Matrix2<f64>), AssemblyError> {
    Ok(match config.carrier_support {
        CarrierSupport::Journal => {
            let jb = journal(&gb.carrier.bearing);
            let label = "carrier bearing";
            let w = held_journal_speed(omega.abs(), gb, label, notes);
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
            let cd = damping_coefficient(gb.model.support_damping_ratio, k, gb.carrier.mass);
            (Matrix2::identity() * k, Matrix2::identity() * cd)
        }
    })
}

/// The torsional couplings between floating members and shafts (decision 13: damping from the
/// reduced inertia of the bodies assembled so far).
fn add_couplings(bld: &mut Builder, gb: &Gearbox, layout: &Layout) -> Vec<TorsionalCoupling> {
    let c = &gb.couplings;
    let zs = gb.model.support_damping_ratio;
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
    couplings
}

/// The meshes and planet bearings of one stage, planet by planet (the sun mesh, the ring mesh,
/// the bearing).
#[allow(clippy::too_many_arguments)]
fn add_stage(
    bld: &mut Builder,
    parts: &mut Parts,
    gb: &Gearbox,
    config: &ModelConfig,
    layout: &Layout,
    stage: &StageAssembly,
    flank: f64,
    load: Vector2<f64>,
) -> Result<(), AssemblyError> {
    let st = stage.frame.stage;
    let geom = stage.frame.geom;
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
    let phases = mesh_phases(
        st.sun_teeth,
        st.ring_teeth,
        st.planets,
        stage.frame.sense > 0.0,
    );
    // The other flank: the mirrored sense (§15.3), with its own line of action and phases.
    let other_frame = StageFrame {
        sense: -stage.frame.sense,
        ..stage.frame
    };
    let other_phases = mesh_phases(
        st.sun_teeth,
        st.ring_teeth,
        st.planets,
        other_frame.sense > 0.0,
    );
    // Coordinates of the drive flank: it touches at δ = 0, the coast flank a backlash away.
    let gaps = |backlash: f64| {
        if flank > 0.0 {
            (0.0, backlash)
        } else {
            (backlash, 0.0)
        }
    };
    let m_sun = st.sun.inertia / geom.sun_base_radius.powi(2);
    let m_planet = st.planet.inertia / geom.planet_base_radius.powi(2);
    let m_ring = st.ring.inertia / geom.ring_base_radius.powi(2);
    for (i, &p) in stage.planets.iter().enumerate() {
        for (kind, central, k0, series, m_central, phase, other_phase) in [
            (
                MeshKind::External,
                stage.sun,
                st.sun_planet_stiffness,
                &series_sun,
                m_sun,
                phases[i].0,
                other_phases[i].0,
            ),
            (
                MeshKind::Internal,
                stage.ring,
                st.ring_planet_stiffness,
                &series_ring,
                m_ring,
                phases[i].1,
                other_phases[i].1,
            ),
        ] {
            let backlash = st.mesh_backlash(kind == MeshKind::Internal, i, geom.centre_distance);
            let (gap, other_gap) = gaps(backlash);
            let other = OtherFlank {
                w: other_frame.mesh_gradient(bld.n, kind, central, p, i),
                phase: other_phase,
                gap: other_gap,
            };
            let mesh = mesh(
                bld,
                gb,
                stage,
                MeshSpec {
                    kind,
                    central,
                    planet_dof: p,
                    planet: i,
                    k0,
                    series,
                    reduced_mass: reduced(m_central, m_planet),
                    phase,
                    gap,
                    other,
                },
                flank,
            );
            parts.meshes.push(mesh);
        }
        add_planet_bearing(bld, parts, gb, config, layout, stage, i, p, load)?;
    }
    Ok(())
}

/// One mesh's data for `mesh`.
struct MeshSpec<'a> {
    kind: MeshKind,
    central: usize,
    planet_dof: usize,
    /// Planet index from 0.
    planet: usize,
    k0: f64,
    series: &'a StiffnessSeries,
    reduced_mass: f64,
    phase: f64,
    gap: f64,
    other: OtherFlank,
}

/// A mesh in low-rank form: its gradient w, mean stiffness k0 and damping, added as rank-one
/// terms (§3.2, §5, §6).
fn mesh(bld: &mut Builder, gb: &Gearbox, stage: &StageAssembly, m: MeshSpec, flank: f64) -> Mesh {
    let st = stage.frame.stage;
    let cos_bb = stage.frame.geom.base_helix_angle.cos();
    let w = stage
        .frame
        .mesh_gradient(bld.n, m.kind, m.central, m.planet_dof, m.planet);
    let cm = damping_coefficient(gb.model.mesh_damping_ratio, m.k0, m.reduced_mass);
    bld.rank_one(&w, m.k0, cm);
    Mesh {
        name: format!("{}_{}_{}", stage.id.as_str(), m.kind.as_str(), m.planet + 1),
        stage: stage.id,
        kind: m.kind,
        planet: m.planet + 1,
        w,
        k0: m.k0,
        series: m.series.clone(),
        phase: m.phase,
        frequency_hz: stage.mesh_frequency,
        error_amplitude: st.error_amplitude * cos_bb,
        error_phase: st.error_phase_deg.to_radians(),
        damping: cm,
        cos_base_helix: cos_bb,
        flank,
        static_force: stage.static_force,
        gap: m.gap,
        other: m.other,
    }
}

/// Planet bearing i: Δ = (ζ, η) − pin, the pin at T_i q_H in the carrier frame (differential
/// stage) or fixed (encased stage); journal-bearing or spring coefficients; its static load
/// and, for the differential planets, the centrifugal force per Ω².
#[allow(clippy::too_many_arguments)]
fn add_planet_bearing(
    bld: &mut Builder,
    parts: &mut Parts,
    gb: &Gearbox,
    config: &ModelConfig,
    layout: &Layout,
    stage: &StageAssembly,
    i: usize,
    p: usize,
    load: Vector2<f64>,
) -> Result<(), AssemblyError> {
    let st = stage.frame.stage;
    let geom = stage.frame.geom;
    let psi = stage.frame.planet_angle(i);
    let mut b = DMatrix::zeros(2, bld.n);
    b[(0, p + X)] = 1.0;
    b[(1, p + Y)] = 1.0;
    let per_speed_squared = if stage.id == StageId::Differential {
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
    // The only external static force on a planet: the centrifugal one (the mesh part of the
    // bearing load comes from the meshes themselves).
    parts.force[p + X] += stage.centrifugal_force;
    parts.centrifugal[p + X] += per_speed_squared;
    let label = format!("{} planet bearing {}", stage.id.as_str(), i + 1);
    let (k, dm, eps, w) = match config.planet_support {
        PlanetSupport::Journal => {
            let (coef, eps, w) = planet_bearing_coefficients(
                &st.planet_bearing,
                stage.planet_spin,
                load,
                gb,
                &label,
                Some(&mut parts.notes),
            )?;
            (coef.k, coef.d, Some(eps), w)
        }
        PlanetSupport::Spring => {
            let k = gb.model.planet_spring_stiffness;
            let cd = damping_coefficient(gb.model.support_damping_ratio, k, st.planet.mass);
            (
                Matrix2::identity() * k,
                Matrix2::identity() * cd,
                None,
                stage.planet_spin.abs(),
            )
        }
    };
    bld.support(&b, &k, &dm);
    // A pin displaced by e = (radial, tangential): the bearing acts on Δ − e, i.e. the static
    // force bᵀ K e on the planet (and, through b, on the carrier).
    let (e_r, e_t) = st.pin_error(i);
    if e_r != 0.0 || e_t != 0.0 {
        let ke = k * Vector2::new(e_r, e_t);
        for j in 0..bld.n {
            let v = b[(0, j)] * ke.x + b[(1, j)] * ke.y;
            if v != 0.0 {
                parts.force[j] += v;
            }
        }
    }
    let b_columns = (0..bld.n)
        .filter(|&j| b[(0, j)] != 0.0 || b[(1, j)] != 0.0)
        .map(|j| (j, [b[(0, j)], b[(1, j)]]))
        .collect();
    parts.planet_bearings.push(PlanetBearing {
        name: label,
        stage: stage.id,
        planet: i + 1,
        b,
        b_columns,
        k,
        d: dm,
        eccentricity: eps,
        journal_speed: w,
        relative_speed: stage.planet_spin.abs(),
        static_load: load,
        pin_error: Vector2::new(e_r, e_t),
    });
    Ok(())
}

/// Coriolis and centripetal terms of the bodies that translate in the carrier frame (§3.5).
fn add_rotating_frame_terms(bld: &mut Builder, gb: &Gearbox, layout: &Layout, omega: f64) {
    for &start in [layout.sun1, layout.ring1].iter() {
        let mass = bld.mass[(start + X, start + X)];
        bld.rotating_frame(start, mass, omega);
    }
    bld.rotating_frame(layout.carrier, gb.carrier.mass, omega);
    for &p in &layout.planets1 {
        bld.rotating_frame(p, gb.differential.planet.mass, omega);
    }
}

/// The loss model of an assembled system renewed at carrier speed Ω and input torque T_D: the
/// mesh friction coefficients and the planet films' eccentricities of that point (their static
/// loads as `planet_bearing_loads` gives them, their spins at Ω), everything else the
/// assembly's. What `assemble` builds at its own point, for the averaged model's axisymmetric
/// step, whose reference assembly stays while the losses follow the moment.
pub fn loss_model_at(
    gb: &Gearbox,
    sys: &System,
    carrier_speed: f64,
    input_torque: f64,
) -> super::losses::LossModel {
    let speeds = kinematics::speeds(gb, carrier_speed * sys.ratios.overall);
    let loads = planet_bearing_loads(gb, &sys.geometry, input_torque, carrier_speed);
    let planet_bearings: Vec<PlanetBearing> = sys
        .planet_bearings
        .iter()
        .map(|pb| {
            let spin = match pb.stage {
                StageId::Differential => speeds.planet_relative,
                StageId::Encased => speeds.star_planet,
            };
            PlanetBearing {
                relative_speed: spin.abs(),
                static_load: loads[pb.stage.index()],
                ..pb.clone()
            }
        })
        .collect();
    super::losses::loss_model(
        gb,
        &super::losses::LossInputs {
            layout: &sys.layout,
            geometry: &sys.geometry,
            speeds: &speeds,
            rigid_body: &sys.rigid_body,
            planet_bearings: &planet_bearings,
            input_torque,
        },
    )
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
    let centrifugal = centrifugal_planet_force(gb, g1, carrier_speed);
    // Sun and ring push the planet along their lines of action: tangentially F (cos α_s + cos α_r)
    // (2 F cos α_t without profile shift), radially |F| (sin α_s − sin α_r), zero without shift.
    let tangential =
        |f: f64, g: &StageGeometry| f * (g.pressure_angle.cos() + g.pressure_angle_ring.cos());
    let radial = |f: f64, g: &StageGeometry| {
        f.abs() * (g.pressure_angle.sin() - g.pressure_angle_ring.sin())
    };
    [
        Vector2::new(centrifugal + radial(fs1, g1), tangential(fs1, g1)),
        Vector2::new(radial(fs2, g2), -tangential(fs2, g2)),
    ]
}

/// Centrifugal force M_p·r_c·Ω² on a differential planet [N] (radial, outward).
pub fn centrifugal_planet_force(gb: &Gearbox, g1: &StageGeometry, carrier_speed: f64) -> f64 {
    gb.differential.planet.mass * g1.centre_distance * carrier_speed * carrier_speed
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
