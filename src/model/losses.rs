//! The gearbox's power losses as torques on the members that carry them (docs/model.md §20):
//!
//! * **Mesh friction** (ISO/TR 14179-2, the method of Ohlendorf and Schlenk as in Höhn,
//!   Michaelis & Hinterstoißer, "Optimization of gearbox efficiency", Goriva i maziva 48(4),
//!   2009): the load-dependent loss of a mesh is P = μ_mz·H_V·P_roll, with the rolling power
//!   P_roll = F_bt·v_b in the carrier frame (F_bt the transverse force on the line of action,
//!   v_b the base-circle speed of the planet relative to its carrier),
//!   H_V = π (1/z_p ± 1/z_o)/cos β_b · (1 − ε_α + ε_1² + ε_2²) (+ sun, − ring) and
//!   μ_mz = 0.048 (F_bt/b / (v_ΣC ρ_redC))^0.2 η_oil^−0.05 Ra^0.25 X_L with F_bt/b in N/mm, v_ΣC in
//!   m/s, ρ_redC in mm, η_oil in mPa·s and Ra in µm.
//! * **Planet and carrier bearings**: the film friction torque of `film` (Couette over the
//!   whole clearance plus the Poiseuille part of the short bearing), at the eccentricity that
//!   carries the static load.
//! * **No-load loss**: a drag torque on the input shaft whose power grows with the square of
//!   the speed, given at the rated speed.
//!
//! Each loss is a torque pair on a member and the body it turns against (planet and carrier,
//! or a member and the casing), so its power is torque × relative speed and the train's
//! torque balance carries it: in steady running P_in − P_out = Σ P_loss. A loss torque is a
//! viscous part (∝ the relative speed) plus a Coulomb part whose direction follows the speed,
//! regularized below `SPEED_SCALE` of the rated carrier speed so that a start from rest and a
//! reversal stay smooth; the mesh friction and the films' Poiseuille part scale with the input
//! torque |T_D| between assemblies (the friction coefficient and the film's eccentricity are
//! those of the assembly).

use super::bearing::{JournalBearing, attitude_angle};
use super::dofs::{Layout, THETA};
use super::kinematics::{self, Speeds, StageGeometry};
use super::params::{Gearbox, JournalParams, StageParams};
use super::system::{PlanetBearing, StageId};
use nalgebra::DVector;
use std::f64::consts::PI;

/// Carrier speed below which the Coulomb parts of the losses fall linearly to zero, as a
/// fraction of the rated carrier speed (a friction torque at standstill has no direction).
pub const SPEED_SCALE: f64 = 1e-3;
/// Sum velocity below which Schlenk's coefficient of friction is held at its value there
/// [m/s] (the formula grows without bound as the velocity falls).
pub const MIN_SUM_VELOCITY: f64 = 1.0;
/// Input torque, as a fraction of the rated, below which the coefficient of friction is
/// evaluated at that fraction (μ_mz → 0 with the load, the loss with it).
const MIN_LOAD_FRACTION: f64 = 1e-2;

/// What a loss element belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LossSource {
    Meshes(StageId),
    PlanetBearings(StageId),
    CarrierBearing,
    NoLoad,
}

/// The `reaction` of a loss torque that the casing takes (no coordinate). A plain index, not
/// an `Option`: the force is summed at every step, and a comparison on an `Option`'s absent
/// payload is what memory checkers flag in optimized code.
pub const CASING: usize = usize::MAX;

/// One loss torque: on `member` against `reaction` (`CASING`: the casing).
#[derive(Debug, Clone, PartialEq)]
pub struct LossElement {
    pub source: LossSource,
    pub member: usize,
    pub reaction: usize,
    /// Relative speed of member over reaction per unit carrier speed [-].
    pub ratio: f64,
    /// Viscous part: torque per relative speed [N·m·s].
    pub viscous: f64,
    /// Coulomb part independent of the torque [N·m].
    pub constant: f64,
    /// Coulomb part per unit |input torque| [N·m/N·m].
    pub per_input_torque: f64,
}

impl LossElement {
    /// The torque on the member against its relative motion [N·m] at carrier speed Ω and
    /// input torque T_D.
    fn torque(&self, omega: f64, input_torque: f64, speed_scale: f64) -> f64 {
        let coulomb = self.constant + self.per_input_torque * input_torque.abs();
        self.viscous * self.ratio * omega
            + coulomb * self.ratio.signum() * (omega / speed_scale).tanh()
    }
}

/// The loss powers of one instant [W] (each ≥ 0).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct LossPowers {
    /// Mesh friction of the differential and the encased stage.
    pub meshes: [f64; 2],
    /// Film friction of the planet bearings of either stage.
    pub planet_bearings: [f64; 2],
    pub carrier_bearing: f64,
    pub no_load: f64,
}

impl LossPowers {
    /// Meshes and planet bearings of a stage [W].
    pub fn stage(&self, stage: StageId) -> f64 {
        let k = stage.index();
        self.meshes[k] + self.planet_bearings[k]
    }

    /// Every loss [W]: both stages, the carrier bearing and the no-load loss.
    pub fn total(&self) -> f64 {
        self.stage(StageId::Differential)
            + self.stage(StageId::Encased)
            + self.carrier_bearing
            + self.no_load
    }
}

/// Loss torques referred to the carrier, T = viscous·Ω + (constant + per_input_torque·|T_D|)
/// tanh(Ω/Ω_ε): the sum of elements' ratio·torque (each element's ratio² and |ratio| folded in).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Referred {
    viscous: f64,
    constant: f64,
    per_input_torque: f64,
}

impl Referred {
    fn add(&mut self, e: &LossElement) {
        self.viscous += e.viscous * e.ratio * e.ratio;
        self.constant += e.constant * e.ratio.abs();
        self.per_input_torque += e.per_input_torque * e.ratio.abs();
    }

    /// The torque at Ω and T_D with s = tanh(Ω/Ω_ε).
    fn torque(&self, omega: f64, input_torque: f64, s: f64) -> f64 {
        self.viscous * omega + (self.constant + self.per_input_torque * input_torque.abs()) * s
    }
}

/// The order of `LossModel::referred`: both stages' meshes and planet bearings, the carrier
/// bearing, the no-load loss.
const SOURCES: [LossSource; 6] = [
    LossSource::Meshes(StageId::Differential),
    LossSource::Meshes(StageId::Encased),
    LossSource::PlanetBearings(StageId::Differential),
    LossSource::PlanetBearings(StageId::Encased),
    LossSource::CarrierBearing,
    LossSource::NoLoad,
];

/// The loss torques of one assembly.
#[derive(Debug, Clone, PartialEq)]
pub struct LossModel {
    pub elements: Vec<LossElement>,
    /// Carrier speed of the regularization [rad/s].
    pub speed_scale: f64,
    /// The elements referred to the carrier, per source (`SOURCES`) and all together: what
    /// every step evaluates (one tanh for all).
    referred: [Referred; 6],
    total: Referred,
}

impl LossModel {
    /// The model of these elements.
    pub fn new(elements: Vec<LossElement>, speed_scale: f64) -> LossModel {
        let mut referred = [Referred::default(); 6];
        let mut total = Referred::default();
        for e in &elements {
            let k = SOURCES.iter().position(|s| *s == e.source).unwrap_or(5);
            referred[k].add(e);
            total.add(e);
        }
        LossModel {
            elements,
            speed_scale,
            referred,
            total,
        }
    }

    /// The torque of every loss referred to the carrier, Σ torque·ratio = P_loss/Ω [N·m].
    pub fn carrier_torque(&self, omega: f64, input_torque: f64) -> f64 {
        let s = (omega / self.speed_scale).tanh();
        self.total.torque(omega, input_torque, s)
    }

    /// d carrier_torque / dΩ [N·m·s] (≥ 0).
    pub fn carrier_torque_slope(&self, omega: f64, input_torque: f64) -> f64 {
        let c = (omega / self.speed_scale).cosh();
        let t = &self.total;
        t.viscous
            + (t.constant + t.per_input_torque * input_torque.abs()) / (self.speed_scale * c * c)
    }

    /// The loss powers at carrier speed Ω and input torque T_D.
    pub fn powers(&self, omega: f64, input_torque: f64) -> LossPowers {
        let s = (omega / self.speed_scale).tanh();
        let p = self
            .referred
            .map(|r| r.torque(omega, input_torque, s) * omega);
        LossPowers {
            meshes: [p[0], p[1]],
            planet_bearings: [p[2], p[3]],
            carrier_bearing: p[4],
            no_load: p[5],
        }
    }

    /// The losses' generalized force on one coordinate (`force`'s entry, without the vector).
    pub fn force_on(&self, dof: usize, omega: f64, input_torque: f64) -> f64 {
        self.elements
            .iter()
            .map(|e| {
                let t = e.torque(omega, input_torque, self.speed_scale);
                let on_reaction = if e.reaction == dof { t } else { 0.0 };
                let on_member = if e.member == dof { -t } else { 0.0 };
                on_reaction + on_member
            })
            .sum()
    }

    /// The losses' generalized force per unit loss torque referred to the carrier, in the mix of
    /// (Ω, T_D) — at rest in the mix of the rated carrier speed (no loss acts there to weigh).
    pub fn unit_force(&self, dof: usize, omega: f64, input_torque: f64) -> DVector<f64> {
        let omega = if omega.abs() >= self.speed_scale {
            omega
        } else {
            self.speed_scale / SPEED_SCALE
        };
        let t = self.carrier_torque(omega, input_torque);
        let f = self.force(dof, omega, input_torque);
        if t != 0.0 { f / t } else { f * 0.0 }
    }

    /// The generalized force of the losses on q [N, N·m]: −torque on each member, +torque on
    /// its reaction (so that rᵀf = −carrier_torque).
    pub fn force(&self, dof: usize, omega: f64, input_torque: f64) -> DVector<f64> {
        let mut f = DVector::zeros(dof);
        for e in &self.elements {
            let t = e.torque(omega, input_torque, self.speed_scale);
            f[e.member] -= t;
            if e.reaction != CASING {
                f[e.reaction] += t;
            }
        }
        f
    }
}

/// Everything the loss model needs from an assembly.
pub struct LossInputs<'a> {
    pub layout: &'a Layout,
    pub geometry: &'a [StageGeometry; 2],
    pub speeds: &'a Speeds,
    pub rigid_body: &'a DVector<f64>,
    pub planet_bearings: &'a [PlanetBearing],
    pub input_torque: f64,
}

/// The loss model of a gearbox at an assembled operating point.
pub fn loss_model(gb: &Gearbox, at: &LossInputs) -> LossModel {
    let rated_input_speed = kinematics::rpm_to_rad_s(gb.rating().input_speed_rpm);
    let rated_carrier = kinematics::speeds(gb, rated_input_speed).carrier.abs();
    let rated_torque = kinematics::input_torque(gb.rating().power, rated_input_speed).abs();
    let load_torque = at.input_torque.abs().max(MIN_LOAD_FRACTION * rated_torque);
    let r = at.rigid_body;
    let l = at.layout;
    let mut elements = Vec::new();
    for (stage, params, planets, carrier) in [
        (
            StageId::Differential,
            &gb.differential,
            &l.planets1,
            l.carrier + THETA,
        ),
        (StageId::Encased, &gb.encased, &l.planets2, CASING),
    ] {
        let g = &at.geometry[stage.index()];
        let spin = match stage {
            StageId::Differential => at.speeds.planet_relative,
            StageId::Encased => at.speeds.star_planet,
        };
        // Transverse force on the line of action per unit input torque [N/N·m].
        let (f1, f2) = kinematics::static_mesh_forces(gb, &at.geometry[0], &at.geometry[1], 1.0);
        let force_per_torque = [f1, f2][stage.index()].abs();
        let friction = MeshFriction {
            gb,
            stage: params,
            geometry: g,
            planet_spin: spin.abs(),
            force: force_per_torque * load_torque,
        };
        // Both meshes of a planet turn it against its carrier: one torque per planet.
        let per_planet_torque =
            force_per_torque * g.planet_base_radius * (friction.sun() + friction.ring());
        for &p in planets.iter() {
            let member = p + THETA;
            let ratio = r[member] - if carrier == CASING { 0.0 } else { r[carrier] };
            elements.push(LossElement {
                source: LossSource::Meshes(stage),
                member,
                reaction: carrier,
                ratio,
                viscous: 0.0,
                constant: 0.0,
                per_input_torque: per_planet_torque,
            });
        }
        for (b, &p) in at
            .planet_bearings
            .iter()
            .filter(|b| b.stage == stage)
            .zip(planets.iter())
        {
            let (viscous, poiseuille) = film_torques(
                &params.planet_bearing,
                b.static_load.norm(),
                b.relative_speed,
                gb.model.max_eccentricity,
            );
            // The Poiseuille part follows the load: with |T_D| (the mesh forces carry it) from a
            // loaded assembly, held at an unloaded one (the centrifugal load only).
            let loaded = at.input_torque.abs() >= MIN_LOAD_FRACTION * rated_torque;
            let (constant, per_input_torque) = if loaded {
                (0.0, poiseuille / at.input_torque.abs())
            } else {
                (poiseuille, 0.0)
            };
            let member = p + THETA;
            elements.push(LossElement {
                source: LossSource::PlanetBearings(stage),
                member,
                reaction: carrier,
                ratio: r[member] - if carrier == CASING { 0.0 } else { r[carrier] },
                viscous,
                constant,
                per_input_torque,
            });
        }
    }
    // The carrier bearing: no static load (a balanced train), so the Petroff film.
    let (viscous, constant) = film_torques(
        &gb.carrier.bearing,
        0.0,
        at.speeds.carrier.abs(),
        gb.model.max_eccentricity,
    );
    elements.push(LossElement {
        source: LossSource::CarrierBearing,
        member: l.carrier + THETA,
        reaction: CASING,
        ratio: r[l.carrier + THETA],
        viscous,
        constant,
        per_input_torque: 0.0,
    });
    let no_load = gb.losses().no_load_power;
    if no_load > 0.0 {
        elements.push(LossElement {
            source: LossSource::NoLoad,
            member: l.sun1 + THETA,
            reaction: CASING,
            ratio: r[l.sun1 + THETA],
            viscous: no_load / (rated_input_speed * rated_input_speed),
            constant: 0.0,
            per_input_torque: 0.0,
        });
    }
    LossModel::new(elements, SPEED_SCALE * rated_carrier)
}

/// The viscous (Couette, per relative speed) and Coulomb (Poiseuille) friction torques of a
/// journal bearing [N·m·s, N·m] at the eccentricity that carries `load` at ω (no load: the
/// concentric film; at rest or beyond the film's capacity: the eccentricity cap).
fn film_torques(p: &JournalParams, load: f64, omega: f64, max_eps: f64) -> (f64, f64) {
    let bearing = JournalBearing {
        diameter: p.diameter,
        width: p.width,
        viscosity: p.viscosity,
        clearance_ratio: p.clearance_ratio,
    };
    let eps = if load <= 0.0 {
        1e-9
    } else if omega > 0.0 {
        bearing
            .eccentricity_for_load(load, omega, max_eps)
            .unwrap_or(max_eps)
    } else {
        max_eps
    };
    let radius = 0.5 * p.diameter;
    let clearance = p.clearance_ratio * radius;
    // film.rs: T = R [2π μ ω R² L / (c √(1 − ε²)) + c ε W sin φ / (2R)].
    let viscous = radius * 2.0 * PI * p.viscosity * radius * radius * p.width
        / (clearance * (1.0 - eps * eps).sqrt());
    let phi = attitude_angle(eps).unwrap_or(0.0);
    let constant = 0.5 * clearance * eps * load * phi.sin();
    (viscous, constant)
}

/// The mesh friction of one stage at one operating point: the loss of a mesh per unit rolling
/// power, μ_mz·H_V.
struct MeshFriction<'a> {
    gb: &'a Gearbox,
    stage: &'a StageParams,
    geometry: &'a StageGeometry,
    /// |ω_p| relative to the carrier [rad/s].
    planet_spin: f64,
    /// Transverse force on the line of action [N] (at the load μ is evaluated at).
    force: f64,
}

impl MeshFriction<'_> {
    /// μ_mz·H_V of the sun–planet meshes.
    fn sun(&self) -> f64 {
        let [_, x_p, _] = self.stage.profile_shifts();
        self.loss_factor(
            self.stage.sun_teeth,
            self.geometry.pressure_angle,
            self.geometry.contact_ratio_sun,
            1.0,
            x_p,
        )
    }

    /// μ_mz·H_V of the ring–planet meshes.
    fn ring(&self) -> f64 {
        let [_, x_p, _] = self.stage.profile_shifts();
        self.loss_factor(
            self.stage.ring_teeth,
            self.geometry.pressure_angle_ring,
            self.geometry.contact_ratio_ring,
            -1.0,
            x_p,
        )
    }

    /// μ_mz·H_V of the planet's mesh with a gear of `teeth` (external: sign +1, internal −1).
    fn loss_factor(
        &self,
        teeth: u32,
        pressure_angle: f64,
        contact_ratio: f64,
        sign: f64,
        planet_shift: f64,
    ) -> f64 {
        let h = self.stage.helical();
        let m = h.normal_module;
        let beta_b = self.geometry.base_helix_angle;
        let z_p = f64::from(self.stage.planet_teeth);
        let z_o = f64::from(teeth);
        // Working pitch radii: r_w = r_b / cos α_wt.
        let r_bp = self.geometry.planet_base_radius;
        let r_wp = r_bp / pressure_angle.cos();
        let r_wo = h.base_radius(teeth) / pressure_angle.cos();
        // The planet's addendum part of the path of contact, ε_p, and the other gear's.
        let r_ap = h.pitch_radius(self.stage.planet_teeth) + m * (1.0 + planet_shift);
        let eps_p = ((r_ap * r_ap - r_bp * r_bp).sqrt() - r_bp * pressure_angle.tan())
            / h.transverse_base_pitch();
        let eps_o = contact_ratio - eps_p;
        let tooth_loss_factor = PI * (1.0 / z_p + sign / z_o) / beta_b.cos()
            * (1.0 - contact_ratio + eps_p * eps_p + eps_o * eps_o);
        // Schlenk, in the units of its fit.
        let face_width_mm = 2.0 * h.face_width * 1e3;
        let load = self.force / face_width_mm;
        let sum_velocity =
            (2.0 * self.planet_spin * r_wp * pressure_angle.sin()).max(MIN_SUM_VELOCITY);
        let rho_p = r_wp * pressure_angle.sin() / beta_b.cos();
        let rho_o = r_wo * pressure_angle.sin() / beta_b.cos();
        // Convex–convex (sun) or convex–concave (ring).
        let rho_reduced_mm = 1e3 * rho_p * rho_o / (rho_o + sign * rho_p);
        let losses = self.gb.losses();
        let viscosity_mpas = self.gb.mesh_oil_viscosity() * 1e3;
        let roughness_um = losses.flank_roughness * 1e6;
        let friction = 0.048
            * (load / (sum_velocity * rho_reduced_mm)).powf(0.2)
            * viscosity_mpas.powf(-0.05)
            * roughness_um.powf(0.25)
            * losses.lubricant_factor;
        friction * tooth_loss_factor
    }
}

/// The coefficient of friction μ_mz and the tooth loss factor H_V of every mesh group at an
/// operating point, for the report (docs/model.md §20).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeshLossFactors {
    /// μ_mz·H_V of the sun–planet and the ring–planet meshes of the stage.
    pub sun_planet: f64,
    pub ring_planet: f64,
}

/// μ_mz·H_V of both mesh groups of a stage at input speed ω and input torque T_D.
pub fn mesh_loss_factors(
    gb: &Gearbox,
    geometry: &[StageGeometry; 2],
    stage: StageId,
    input_speed: f64,
    input_torque: f64,
) -> MeshLossFactors {
    let speeds = kinematics::speeds(gb, input_speed);
    let (f1, f2) = kinematics::static_mesh_forces(gb, &geometry[0], &geometry[1], input_torque);
    let (params, spin, force) = match stage {
        StageId::Differential => (&gb.differential, speeds.planet_relative, f1),
        StageId::Encased => (&gb.encased, speeds.star_planet, f2),
    };
    let friction = MeshFriction {
        gb,
        stage: params,
        geometry: &geometry[stage.index()],
        planet_spin: spin.abs(),
        force: force.abs(),
    };
    MeshLossFactors {
        sun_planet: friction.sun(),
        ring_planet: friction.ring(),
    }
}
