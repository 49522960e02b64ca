//! `steady`: periodic steady state by harmonic balance.

use super::dynamics::{
    MeshSummary, contact_loss, deviations, mesh_summaries, stability, summary_text,
};
use super::{
    Design, Failure, ModelOptions, OperatingPointReport, PerStage, Prepared, Report,
    operating_point, prepare, to_json,
};
use crate::solve::harmonic::{self, HarmonicOrders};
use crate::solve::metrics::{Deviation, MeshStats};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// `edgt steady`: the periodic steady state of a design by harmonic balance.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyRequest {
    pub design: Design,
    pub model: ModelOptions,
    /// Retained response orders (P, Q) of the two mesh frequencies, each at least 1.
    pub harmonics: (i64, i64),
    pub deviation: Deviation,
}

/// The orders (P, Q), each at least 1.
pub fn harmonic_orders((p, q): (i64, i64)) -> Result<HarmonicOrders, Failure> {
    let valid = |n: i64| usize::try_from(n).ok().filter(|&n| n >= 1);
    match (valid(p), valid(q)) {
        (Some(p), Some(q)) => Ok(HarmonicOrders { p, q }),
        _ => Err(Failure {
            message: format!(
                "--harmonics '{p},{q}' is not of the form P,Q with integers P, Q >= 1"
            ),
            status: 1,
        }),
    }
}

/// The periodic steady state: what `steady --json` prints for a stable operating point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadyReport {
    pub stable: bool,
    /// Mesh-force statistics over the cycle [N] with the stresses at its peak force.
    pub meshes: Vec<MeshStress>,
    pub dynamic_deviation: BTreeMap<String, f64>,
    pub deviation: &'static str,
    /// The retained orders (P, Q).
    pub harmonics: [usize; 2],
    pub contact_loss: bool,
    /// The harmonic balance with tooth contact, run where the linear steady state leaves the
    /// loaded flank (null otherwise).
    pub tooth_contact: Option<ToothContact>,
    /// The losses acting on the power flow at the operating point.
    #[serde(flatten)]
    pub losses: super::LossReport,
    /// K_γ: max/mean of the time-mean planet mesh forces.
    pub load_sharing_factor: PerStage<f64>,
    pub stress_edition: String,
    pub bearings: Vec<PlanetBearingCycle>,
    pub carrier_bearing: Option<CarrierBearingCycle>,
    pub iterations: usize,
    pub residual: f64,
    pub wall_seconds: f64,
    pub max_relative_growth: f64,
    pub operating_point: OperatingPointReport,
    pub notes: Vec<String>,
}

/// The harmonic balance with tooth contact of a steady state with contact loss.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToothContact {
    /// True when it converged: the statistics are then those of the contact solution.
    pub solved: bool,
    pub newton_iterations: Option<usize>,
    pub residual: Option<f64>,
    pub wall_seconds: f64,
    /// Why it did not converge (the statistics are then the linear ones).
    pub error: Option<String>,
}

/// An unstable operating point: no steady state (status 3); the fields of a steady state are
/// null.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnstableReport {
    pub stable: bool,
    pub meshes: Option<()>,
    pub dynamic_deviation: Option<()>,
    pub contact_loss: Option<()>,
    pub harmonics: [usize; 2],
    pub max_relative_growth: f64,
    pub operating_point: OperatingPointReport,
    pub notes: Vec<String>,
}

/// One mesh's statistics over the cycle and its ISO 6336 stresses [Pa].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshStress {
    #[serde(flatten)]
    pub summary: MeshSummary,
    /// σ_H at the peak and at the static force.
    pub contact_stress: f64,
    pub static_contact_stress: f64,
    /// K_v = peak / static force (0 without a static force).
    pub dynamic_factor: f64,
    /// σ_F of the larger of its external gears, at the peak and at the static force.
    pub root_stress: f64,
    pub static_root_stress: f64,
    /// By gear ("sun", "planet").
    pub root_stresses: BTreeMap<&'static str, RootStress>,
    /// With the file's `[material]` allowables only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_safety_factor: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub root_safety_factor: Option<f64>,
}

/// One gear's ISO 6336-3 root stress [Pa] and its factors.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RootStress {
    pub root_stress: f64,
    pub static_root_stress: f64,
    pub form_factor: f64,
    pub stress_correction_factor: f64,
    pub helix_factor: f64,
    pub f_epsilon: f64,
    pub rim_factor: f64,
}

/// A planet bearing over the cycle: its largest force [N] and displacement [m], its thinnest
/// film [m] (null where no film carries the load).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanetBearingCycle {
    pub name: String,
    pub max_force: Option<f64>,
    pub max_displacement: Option<f64>,
    pub min_film_thickness: Option<f64>,
    pub film_eccentricity: Option<f64>,
}

/// The carrier bearing over the cycle, with its friction [W].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CarrierBearingCycle {
    pub name: &'static str,
    pub max_force: f64,
    pub max_displacement: f64,
    pub min_film_thickness: f64,
    pub film_eccentricity: f64,
    pub friction_power: f64,
}

pub fn steady(a: &SteadyRequest) -> Result<Report, Failure> {
    let orders = harmonic_orders(a.harmonics)?;
    let def = a.deviation;
    let p = prepare(&a.design, &a.model)?;
    let sys = &p.system;
    let an = stability(sys)?;
    let mut notes = sys.notes.clone();
    notes.extend(crate::model::film::static_film_notes(&p.gearbox, sys));
    if an.unstable {
        let msg = format!(
            "unstable operating point: the averaged system has an eigenvalue with Re(lambda)/|lambda| = {:.3e}; \
             no steady state exists",
            an.max_relative_growth
        );
        notes.push(msg.clone());
        return Ok(Report {
            text: format!("{msg}\n"),
            json: to_json(&UnstableReport {
                stable: false,
                meshes: None,
                dynamic_deviation: None,
                contact_loss: None,
                harmonics: [orders.p, orders.q],
                max_relative_growth: an.max_relative_growth,
                operating_point: operating_point(&p),
                notes: notes.clone(),
            }),
            notes,
            status: 3,
        });
    }
    let start = std::time::Instant::now();
    let mut ss = harmonic::solve(sys, orders)?;
    let mut stats = ss.mesh_stats(sys);
    let seconds = start.elapsed().as_secs_f64();
    let (iterations, residual) = (ss.iterations(), ss.residual());
    let mut tooth_contact = None;
    let mut loss = stats.iter().any(|s| s.min < 0.0);
    if loss {
        // The linear steady state leaves the loaded flank: solve it again with the teeth in
        // contact, separating and striking (docs/model.md §9.4), from the linear state.
        let t = std::time::Instant::now();
        let solved =
            harmonic::solve_contact(sys, orders, &harmonic::ContactOptions::default(), Some(&ss));
        let wall_seconds = t.elapsed().as_secs_f64();
        match solved {
            Ok(contact) => {
                // Strong rattle (a linear swing below −2 F_s): the time integration also shows
                // impacts beyond the quasi-periodic state.
                if stats.iter().any(|s| s.min < -2.0 * s.static_force.abs()) {
                    notes.push(
                        "strong rattle: the linear steady state swings a mesh force below twice \
                         its static force in pull; the time integration (`simulate`) may show \
                         impacts beyond the quasi-periodic state found here (at 3000 r/min, \
                         100 kW its peaks are twice these and the encased stage's dynamic RMS \
                         twice; docs/model.md §9.4)"
                            .into(),
                    );
                }
                stats = contact.mesh_stats(sys);
                tooth_contact = Some(ToothContact {
                    solved: true,
                    newton_iterations: contact.newton_iterations(),
                    residual: Some(contact.residual()),
                    wall_seconds,
                    error: None,
                });
                ss = contact;
                loss = stats.iter().any(|s| s.min <= 0.0);
                super::dynamics::contact_loss_note(
                    loss,
                    super::dynamics::Separation::ToothContact,
                    &mut notes,
                );
            }
            Err(e) => {
                tooth_contact = Some(ToothContact {
                    solved: false,
                    newton_iterations: None,
                    residual: None,
                    wall_seconds,
                    error: Some(e.to_string()),
                });
                contact_loss(&stats, &mut notes);
                notes.push(match e {
                    harmonic::HarmonicError::ContactNoConvergence { .. } => format!(
                        "{e}, started from the linear steady state: no quasi-periodic steady \
                         state with tooth contact found near it; the statistics are the linear \
                         steady state's"
                    ),
                    _ => format!(
                        "the harmonic balance with tooth contact failed ({e}); the statistics are \
                         the linear steady state's"
                    ),
                });
            }
        }
    }
    // ISO 6336 / AGMA 6123 K_γ: the largest time-mean planet mesh force over the mean of all.
    let means: Vec<f64> = stats.iter().map(|m| m.mean).collect();
    let k_gamma = crate::model::StageId::ALL.map(|st| sys.load_sharing(&means, st));
    // The thinnest film of each bearing over the cycle: 4096 samples over 64 periods of the
    // slower mesh frequency (the two mesh frequencies are incommensurate: the samples sweep the
    // torus).
    let slow = ss.omega()[0].min(ss.omega()[1]);
    let window = 64.0 * 2.0 * std::f64::consts::PI / slow;
    let times: Vec<f64> = (0..4096).map(|k| window * k as f64 / 4096.0).collect();
    // q(t) includes the static deflection (the harmonic balance's (0,0) block).
    let films = crate::model::film::cycle_min_films(
        &p.gearbox,
        sys,
        (ss.orders().p, ss.orders().q),
        ss.omega(),
        |pp, qq| ss.coefficient(pp, qq),
        &times,
    );
    let bearings: Vec<PlanetBearingCycle> = sys
        .planet_bearings
        .iter()
        .zip(&films)
        .map(|(b, f)| PlanetBearingCycle {
            name: b.name.clone(),
            max_force: f.map(|f| f.max_force),
            max_displacement: f.map(|f| f.max_displacement),
            min_film_thickness: f.map(|f| f.film.min_film_thickness),
            film_eccentricity: f.map(|f| f.eccentricity),
        })
        .collect();
    // The carrier's static force from the mean deflection (zero for a balanced train).
    let mean = ss.coefficient(0, 0).map(|x| x.map(|c| c.re));
    let carrier_static = mean.map_or(0.0, |q| crate::model::film::carrier_static_force(sys, &q));
    let carrier = crate::model::film::carrier_cycle_min_film(
        &p.gearbox,
        sys,
        carrier_static,
        (ss.orders().p, ss.orders().q),
        ss.omega(),
        |pp, qq| ss.coefficient(pp, qq),
        &times,
    );
    let carrier_bearing = carrier.map(|c| CarrierBearingCycle {
        name: "carrier bearing",
        max_force: c.max_force,
        max_displacement: c.max_displacement,
        min_film_thickness: c.film.min_film_thickness,
        film_eccentricity: c.eccentricity,
        friction_power: c.film.friction_power,
    });
    if let Some(c) = &carrier {
        for w in crate::model::film::warnings(
            "carrier bearing (over the cycle)",
            c.eccentricity,
            &c.film,
        ) {
            if !notes.contains(&w) {
                notes.push(w);
            }
        }
    }
    for (b, f) in sys.planet_bearings.iter().zip(&films) {
        if let Some(c) = f {
            for w in crate::model::film::warnings(
                &format!("{} (over the cycle)", b.name),
                c.eccentricity,
                &c.film,
            ) {
                if !notes.contains(&w) {
                    notes.push(w);
                }
            }
        }
    }
    let meshes = with_stresses(mesh_summaries(&stats), &stats, &p);
    for (stage, params) in [
        ("differential", &p.gearbox.differential),
        ("encased", &p.gearbox.encased),
    ] {
        notes.extend(crate::model::stress::rim_notes(stage, params));
    }
    let mut text = summary_text(&stats, def);
    text.push_str(&stress_text(&meshes));
    let losses = super::LossReport::at(sys);
    writeln!(text, "{}", losses.line()).unwrap();
    writeln!(
        text,
        "load-sharing factor K_gamma (max/mean of the time-mean planet mesh forces): differential {:.6}, encased {:.6}",
        k_gamma[0], k_gamma[1]
    )
    .unwrap();
    writeln!(
        text,
        "harmonics P,Q = {},{}; {} iterations, residual {:.2e}; {:.1} ms",
        orders.p,
        orders.q,
        iterations,
        residual,
        seconds * 1e3
    )
    .unwrap();
    if let Some(tc) = &tooth_contact {
        match (&tc.error, tc.newton_iterations, tc.residual) {
            (None, Some(its), Some(r)) => writeln!(
                text,
                "with tooth contact: {its} Newton iterations, residual {r:.2e}; {:.1} ms",
                tc.wall_seconds * 1e3
            ),
            _ => writeln!(
                text,
                "with tooth contact: no steady state found ({}); the statistics above are linear",
                tc.error.as_deref().unwrap_or("no convergence")
            ),
        }
        .unwrap();
    }
    let report = SteadyReport {
        stable: true,
        meshes,
        dynamic_deviation: deviations(&stats, def),
        deviation: def.as_str(),
        harmonics: [orders.p, orders.q],
        contact_loss: loss,
        tooth_contact,
        losses,
        load_sharing_factor: PerStage::of(k_gamma),
        stress_edition: stress_edition(),
        bearings,
        carrier_bearing,
        iterations,
        residual,
        wall_seconds: seconds,
        max_relative_growth: an.max_relative_growth,
        operating_point: operating_point(&p),
        notes,
    };
    Ok(Report {
        text,
        json: to_json(&report),
        notes: report.notes,
        status: 0,
    })
}

/// The ISO 6336 editions of the stresses, as the outputs name them.
fn stress_edition() -> String {
    use crate::model::stress::{CONTACT_EDITION, ROOT_EDITION};
    format!("{CONTACT_EDITION} (flank), {ROOT_EDITION} (root)")
}

/// A value as its JSON shows it: a non-finite one is null.
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// The stress table of the text output: per mesh K_v, σ_H and σ_F at the cycle's peak force
/// [MPa], and the safety factors where the file gives allowables.
fn stress_text(meshes: &[MeshStress]) -> String {
    let with_safety = meshes
        .first()
        .is_some_and(|m| m.contact_safety_factor.is_some() || m.root_safety_factor.is_some());
    let mut out = format!(
        "stresses at the cycle's peak force, {}\n{:<24}{:>8}{:>16}{:>16}",
        stress_edition(),
        "mesh",
        "K_v",
        "sigma_H [MPa]",
        "sigma_F [MPa]"
    );
    if with_safety {
        out.push_str(&format!("{:>8}{:>8}", "S_H", "S_F"));
    }
    out.push('\n');
    // As the JSON has them: a non-finite value prints as a missing one.
    let num = |v: f64| finite(v).unwrap_or(f64::NAN);
    for m in meshes {
        let _ = write!(
            out,
            "{:<24}{:>8.4}{:>16.1}{:>16.1}",
            m.summary.name,
            num(m.dynamic_factor),
            num(m.contact_stress) / 1e6,
            num(m.root_stress) / 1e6
        );
        if with_safety {
            let cell = |v: Option<f64>| {
                v.and_then(finite)
                    .map_or("-".to_string(), |v| format!("{v:.2}"))
            };
            let _ = write!(
                out,
                "{:>8}{:>8}",
                cell(m.contact_safety_factor),
                cell(m.root_safety_factor)
            );
        }
        out.push('\n');
    }
    out
}

/// Every mesh's summary with its ISO 6336-2 contact stress at the peak force of the cycle
/// (`contact_stress` [Pa]), at the static force (`static_contact_stress`), the dynamic factor
/// the model gives, K_v = peak / static force (`dynamic_factor`), the ISO 6336-3 root stresses
/// of its external gears (`root_stresses` by gear, `root_stress` the larger, and the static
/// ones) and, with the file's `[material]` allowables, the safety factors.
fn with_stresses(meshes: Vec<MeshSummary>, stats: &[MeshStats], p: &Prepared) -> Vec<MeshStress> {
    use crate::model::stress::{Member, contact_stress, root_stress};
    use crate::model::{MeshKind, StageId};
    let sys = &p.system;
    let gb = &p.gearbox;
    let material = gb.material.unwrap_or_default();
    meshes
        .into_iter()
        .zip(stats)
        .zip(&sys.meshes)
        .map(|((summary, s), m)| {
            let (params, geometry) = match m.stage {
                StageId::Differential => (&gb.differential, &sys.geometry[0]),
                StageId::Encased => (&gb.encased, &sys.geometry[1]),
            };
            let c = contact_stress(params, geometry, m.kind);
            let peak = s.max.abs().max(s.min.abs());
            let members: &[(Member, &'static str)] = match m.kind {
                MeshKind::External => &[(Member::Sun, "sun"), (Member::Planet, "planet")],
                MeshKind::Internal => &[(Member::Planet, "planet")],
            };
            let mut root_stresses = BTreeMap::new();
            let (mut worst, mut worst_static) = (0.0_f64, 0.0_f64);
            let mut root_safety = f64::INFINITY;
            for &(member, name) in members {
                let Some(r) = root_stress(params, geometry, m.kind, member) else {
                    continue;
                };
                let sigma = r.stress(peak);
                worst = worst.max(sigma);
                worst_static = worst_static.max(r.stress(s.static_force));
                root_stresses.insert(
                    name,
                    RootStress {
                        root_stress: sigma,
                        static_root_stress: r.stress(s.static_force),
                        form_factor: r.factors.form_factor,
                        stress_correction_factor: r.factors.stress_correction,
                        helix_factor: r.factors.helix,
                        f_epsilon: r.factors.load_sharing,
                        rim_factor: r.factors.rim,
                    },
                );
                if let Some(limit) = material.bending_stress_limit {
                    root_safety = root_safety.min(crate::model::stress::root_safety_factor(
                        limit, member, sigma,
                    ));
                }
            }
            MeshStress {
                summary,
                contact_stress: c.stress(peak),
                static_contact_stress: c.stress(s.static_force),
                dynamic_factor: if s.static_force != 0.0 {
                    peak / s.static_force.abs()
                } else {
                    0.0
                },
                root_stress: worst,
                static_root_stress: worst_static,
                root_stresses,
                contact_safety_factor: material
                    .contact_stress_limit
                    .map(|limit| limit / c.stress(peak)),
                root_safety_factor: material.bending_stress_limit.map(|_| root_safety),
            }
        })
        .collect()
}
