//! `steady`: periodic steady state by harmonic balance.

use super::dynamics::{contact_loss, deviation_json, meshes_json, stability, summary_text};
use super::{Design, Failure, ModelOptions, Prepared, Report, operating_json, prepare};
use crate::solve::harmonic::{self, HarmonicOrders};
use crate::solve::metrics::Deviation;
use serde_json::json;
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
            json: json!({
                "stable": false, "meshes": null, "dynamic_deviation": null, "contact_loss": null,
                "harmonics": [orders.p, orders.q], "max_relative_growth": an.max_relative_growth,
                "operating_point": operating_json(&p), "notes": notes,
            }),
            notes,
            status: 3,
        });
    }
    let start = std::time::Instant::now();
    let ss = harmonic::solve(sys, orders)?;
    let stats = ss.mesh_stats(sys);
    let seconds = start.elapsed().as_secs_f64();
    let loss = contact_loss(&stats, &mut notes);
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
    let bearings_json: Vec<serde_json::Value> = sys
        .planet_bearings
        .iter()
        .zip(&films)
        .map(|(b, f)| {
            json!({
                "name": b.name,
                "max_force": f.map(|f| f.max_force),
                "max_displacement": f.map(|f| f.max_displacement),
                "min_film_thickness": f.map(|f| f.film.min_film_thickness),
                "film_eccentricity": f.map(|f| f.eccentricity),
            })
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
    let carrier_json = carrier.map(|c| {
        json!({
            "name": "carrier bearing",
            "max_force": c.max_force,
            "max_displacement": c.max_displacement,
            "min_film_thickness": c.film.min_film_thickness,
            "film_eccentricity": c.eccentricity,
            "friction_power": c.film.friction_power,
        })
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
    let meshes = with_stresses(meshes_json(&stats), &stats, &p);
    for (stage, params) in [
        ("differential", &p.gearbox.differential),
        ("encased", &p.gearbox.encased),
    ] {
        notes.extend(crate::model::stress::rim_notes(stage, params));
    }
    let mut text = summary_text(&stats, def);
    text.push_str(&stress_text(&meshes));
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
        ss.iterations(),
        ss.residual(),
        seconds * 1e3
    )
    .unwrap();
    Ok(Report {
        text,
        json: json!({
            "stable": true,
            "meshes": meshes,
            "dynamic_deviation": deviation_json(&stats, def),
            "deviation": def.as_str(),
            "harmonics": [orders.p, orders.q],
            "contact_loss": loss,
            "load_sharing_factor": {"differential": k_gamma[0], "encased": k_gamma[1]},
            "stress_edition": stress_edition(),
            "bearings": bearings_json,
            "carrier_bearing": carrier_json,
            "iterations": ss.iterations(),
            "residual": ss.residual(),
            "wall_seconds": seconds,
            "max_relative_growth": an.max_relative_growth,
            "operating_point": operating_json(&p),
            "notes": notes,
        }),
        notes,
        status: 0,
    })
}

/// The ISO 6336 editions of the stresses, as the outputs name them.
fn stress_edition() -> String {
    use crate::model::stress::{CONTACT_EDITION, ROOT_EDITION};
    format!("{CONTACT_EDITION} (flank), {ROOT_EDITION} (root)")
}

/// The stress table of the text output: per mesh K_v, σ_H and σ_F at the cycle's peak force
/// [MPa], and the safety factors where the file gives allowables.
fn stress_text(meshes: &serde_json::Value) -> String {
    let list = meshes.as_array().map(Vec::as_slice).unwrap_or(&[]);
    let with_safety = list.first().is_some_and(|m| {
        m.get("contact_safety_factor").is_some() || m.get("root_safety_factor").is_some()
    });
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
    let num = |m: &serde_json::Value, k: &str| m.get(k).and_then(serde_json::Value::as_f64);
    for m in list {
        let _ = write!(
            out,
            "{:<24}{:>8.4}{:>16.1}{:>16.1}",
            m["name"].as_str().unwrap_or(""),
            num(m, "dynamic_factor").unwrap_or(f64::NAN),
            num(m, "contact_stress").unwrap_or(f64::NAN) / 1e6,
            num(m, "root_stress").unwrap_or(f64::NAN) / 1e6
        );
        if with_safety {
            let cell = |k: &str| num(m, k).map_or("-".to_string(), |v| format!("{v:.2}"));
            let _ = write!(
                out,
                "{:>8}{:>8}",
                cell("contact_safety_factor"),
                cell("root_safety_factor")
            );
        }
        out.push('\n');
    }
    out
}

/// Adds to every mesh its ISO 6336-2 contact stress at the peak force of the cycle
/// (`contact_stress` [Pa]), at the static force (`static_contact_stress`), the dynamic factor
/// the model gives, K_v = peak / static force (`dynamic_factor`), the ISO 6336-3 root stresses
/// of its external gears (`root_stresses` by gear, `root_stress` the larger, and the static
/// ones) and, with the file's `[material]` allowables, the safety factors.
fn with_stresses(
    mut meshes: serde_json::Value,
    stats: &[crate::solve::metrics::MeshStats],
    p: &Prepared,
) -> serde_json::Value {
    use crate::model::stress::{Member, contact_stress, root_stress};
    use crate::model::{MeshKind, StageId};
    let sys = &p.system;
    let gb = &p.gearbox;
    let material = gb.material.unwrap_or_default();
    if let Some(list) = meshes.as_array_mut() {
        for ((entry, s), m) in list.iter_mut().zip(stats).zip(&sys.meshes) {
            let (params, geometry) = match m.stage {
                StageId::Differential => (&gb.differential, &sys.geometry[0]),
                StageId::Encased => (&gb.encased, &sys.geometry[1]),
            };
            let c = contact_stress(params, geometry, m.kind);
            let peak = s.max.abs().max(s.min.abs());
            let Some(obj) = entry.as_object_mut() else {
                continue;
            };
            obj.insert("contact_stress".into(), json!(c.stress(peak)));
            obj.insert(
                "static_contact_stress".into(),
                json!(c.stress(s.static_force)),
            );
            obj.insert(
                "dynamic_factor".into(),
                json!(if s.static_force != 0.0 {
                    peak / s.static_force.abs()
                } else {
                    0.0
                }),
            );
            let members: &[(Member, &str)] = match m.kind {
                MeshKind::External => &[(Member::Sun, "sun"), (Member::Planet, "planet")],
                MeshKind::Internal => &[(Member::Planet, "planet")],
            };
            let mut by_gear = serde_json::Map::new();
            let (mut worst, mut worst_static) = (0.0_f64, 0.0_f64);
            let mut root_safety = f64::INFINITY;
            for &(member, name) in members {
                let Some(r) = root_stress(params, geometry, m.kind, member) else {
                    continue;
                };
                let sigma = r.stress(peak);
                worst = worst.max(sigma);
                worst_static = worst_static.max(r.stress(s.static_force));
                by_gear.insert(
                    name.into(),
                    json!({
                        "root_stress": sigma,
                        "static_root_stress": r.stress(s.static_force),
                        "form_factor": r.factors.form_factor,
                        "stress_correction_factor": r.factors.stress_correction,
                        "helix_factor": r.factors.helix,
                        "f_epsilon": r.factors.load_sharing,
                        "rim_factor": r.factors.rim,
                    }),
                );
                if let Some(limit) = material.bending_stress_limit {
                    root_safety = root_safety.min(crate::model::stress::root_safety_factor(
                        limit, member, sigma,
                    ));
                }
            }
            obj.insert("root_stress".into(), json!(worst));
            obj.insert("static_root_stress".into(), json!(worst_static));
            obj.insert("root_stresses".into(), serde_json::Value::Object(by_gear));
            if let Some(limit) = material.contact_stress_limit {
                obj.insert(
                    "contact_safety_factor".into(),
                    json!(limit / c.stress(peak)),
                );
            }
            if material.bending_stress_limit.is_some() {
                obj.insert("root_safety_factor".into(), json!(root_safety));
            }
        }
    }
    meshes
}
