//! `static`: the static solution at mean stiffness (mesh forces, bearing reactions and films,
//! torques, load sharing, working geometry, derived values).

use super::{
    Design, Failure, ModelOptions, OperatingPointReport, PerStage, Prepared, Report, fixed,
    operating_point, prepare, to_json,
};
use crate::model::film::FilmData;
use crate::model::{self, kinematics, statics};
use serde::Serialize;
use std::fmt::Write;

/// `edgt static`: the static solution of a design at an operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticsRequest {
    pub design: Design,
    pub model: ModelOptions,
    /// Also list every value the model derived instead of reading it.
    pub explain: bool,
}

/// The static solution: what `static --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticsReport {
    /// Overall ratio i = input / output speed.
    pub ratio: f64,
    /// Torques [N·m]: the operating point's, and the output's with its two paths.
    pub input_torque: f64,
    pub load_torque: f64,
    pub output_torque: f64,
    pub pin_torque: f64,
    pub sleeve_torque: f64,
    /// The static force of one planet mesh of each stage [N].
    pub static_mesh_force: PerStage<f64>,
    pub meshes: Vec<MeshForce>,
    pub bearings: Vec<PlanetBearingReport>,
    pub carrier_bearing: Option<CarrierBearingReport>,
    /// K_γ: max/mean of the static planet mesh forces.
    pub load_sharing: PerStage<f64>,
    /// Values the model derived instead of reading them.
    pub derived: Vec<DerivedValue>,
    pub geometry: Vec<StageGeometry>,
    /// Planet and carrier bearings' films at their static loads [W] (the films carrying them).
    pub bearing_friction_power_total: f64,
    /// The losses acting on the power flow at the operating point.
    #[serde(flatten)]
    pub losses: super::LossReport,
    pub operating_point: OperatingPointReport,
    pub notes: Vec<String>,
}

/// One mesh's static line-of-action force [N].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshForce {
    pub name: String,
    pub stage: &'static str,
    pub kind: &'static str,
    pub planet: usize,
    pub force: f64,
}

/// A bearing's oil film where a film carries its load (SI units; angles in degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FilmValues {
    pub min_film_thickness: f64,
    pub max_pressure: f64,
    pub max_pressure_angle_deg: f64,
    pub attitude_angle_deg: f64,
    pub specific_load: f64,
    pub friction_torque: f64,
    pub friction_power: f64,
    pub side_flow: f64,
}

impl FilmValues {
    fn of(f: &FilmData) -> Self {
        FilmValues {
            min_film_thickness: f.min_film_thickness,
            max_pressure: f.max_pressure,
            max_pressure_angle_deg: f.max_pressure_angle.to_degrees(),
            attitude_angle_deg: f.attitude_angle.to_degrees(),
            specific_load: f.specific_load,
            friction_torque: f.friction_torque,
            friction_power: f.friction_power,
            side_flow: f.side_flow,
        }
    }
}

/// [`FilmValues`] with every field null where no film carries the load (springs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FilmReport {
    pub min_film_thickness: Option<f64>,
    pub max_pressure: Option<f64>,
    pub max_pressure_angle_deg: Option<f64>,
    pub attitude_angle_deg: Option<f64>,
    pub specific_load: Option<f64>,
    pub friction_torque: Option<f64>,
    pub friction_power: Option<f64>,
    pub side_flow: Option<f64>,
}

impl FilmReport {
    fn of(film: Option<FilmData>) -> Self {
        let v = film.as_ref().map(FilmValues::of);
        FilmReport {
            min_film_thickness: v.map(|v| v.min_film_thickness),
            max_pressure: v.map(|v| v.max_pressure),
            max_pressure_angle_deg: v.map(|v| v.max_pressure_angle_deg),
            attitude_angle_deg: v.map(|v| v.attitude_angle_deg),
            specific_load: v.map(|v| v.specific_load),
            friction_torque: v.map(|v| v.friction_torque),
            friction_power: v.map(|v| v.friction_power),
            side_flow: v.map(|v| v.side_flow),
        }
    }
}

/// A planet bearing: its static reaction [N] in the bearing frame, the model's eccentricity,
/// the journal speed and the film that carries the load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanetBearingReport {
    pub name: String,
    pub stage: &'static str,
    pub planet: usize,
    pub radial: f64,
    pub tangential: f64,
    pub magnitude: f64,
    pub eccentricity: Option<f64>,
    pub journal_speed_rad_s: f64,
    #[serde(flatten)]
    pub film: FilmReport,
    pub film_eccentricity: Option<f64>,
}

/// The carrier bearing: its static load [N] and the film that carries it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CarrierBearingReport {
    pub name: &'static str,
    pub load: f64,
    pub eccentricity: f64,
    pub journal_speed_rad_s: f64,
    #[serde(flatten)]
    pub film: FilmValues,
    pub film_eccentricity: f64,
}

/// A value the model derived from the geometry (the file leaves it out).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DerivedValue {
    pub path: String,
    pub value: f64,
    pub unit: &'static str,
    pub source: String,
}

/// A stage's working geometry (lengths in m, angles in degrees).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StageGeometry {
    pub stage: &'static str,
    pub centre_distance: f64,
    pub working_pressure_angle_sun_deg: f64,
    pub working_pressure_angle_ring_deg: f64,
    pub contact_ratio_sun: f64,
    pub contact_ratio_ring: f64,
    pub overlap_ratio: f64,
}

/// Everything `static --json` holds, as a designer reads it.
fn statics_text(p: &Prepared, sol: &statics::StaticSolution) -> String {
    let s = &p.system;
    let op = s.operating_point;
    let rpm = |w: f64| fixed(w * 30.0 / std::f64::consts::PI, 2);
    let (f1, f2) = kinematics::mesh_frequencies(&p.gearbox, op.input_speed);
    let mut t = String::new();
    let w = &mut t;
    let _ = writeln!(
        w,
        "ratio i = {:.6}; input {} r/min, output {} r/min",
        s.ratios.overall,
        rpm(s.speeds.sun1),
        rpm(s.speeds.carrier)
    );
    let _ = writeln!(
        w,
        "speeds [r/min]: s1 {}, H {}, r1 {}, s2 {}, r2 {}, differential planets relative to H {}, star planets {}",
        rpm(s.speeds.sun1),
        rpm(s.speeds.carrier),
        rpm(s.speeds.ring1),
        rpm(s.speeds.sun2),
        rpm(s.speeds.ring2),
        rpm(s.speeds.planet_relative),
        rpm(s.speeds.star_planet)
    );
    let _ = writeln!(
        w,
        "mesh frequencies [Hz]: differential {}, encased {}",
        fixed(f1, 2),
        fixed(f2, 2)
    );
    for (name, g) in ["differential", "encased"].iter().zip(&s.geometry) {
        let _ = writeln!(
            w,
            "{name} geometry: planet centre distance {} mm, working pressure angle sun–planet {}°, \
             ring–planet {}°, contact ratio {} / {}, overlap ratio per helix {}",
            fixed(g.centre_distance * 1e3, 3),
            fixed(g.pressure_angle.to_degrees(), 4),
            fixed(g.pressure_angle_ring.to_degrees(), 4),
            fixed(g.contact_ratio_sun, 3),
            fixed(g.contact_ratio_ring, 3),
            fixed(g.overlap_ratio, 3)
        );
    }
    let _ = writeln!(
        w,
        "torques [N·m]: input {}, load {}, output {} = differential planet pins {} + f2-H sleeve {}",
        fixed(op.input_torque, 1),
        fixed(op.load_torque, 1),
        fixed(sol.output_torque, 1),
        fixed(sol.pin_torque, 1),
        fixed(sol.sleeve_torque, 1)
    );
    let _ = writeln!(
        w,
        "static mesh force [N]: differential {}, encased {}",
        fixed(s.static_mesh_force[0], 1),
        fixed(s.static_mesh_force[1], 1)
    );
    let _ = writeln!(w, "meshes [N]:");
    for m in &sol.meshes {
        let _ = writeln!(w, "  {:<24} {:>12}", m.name, fixed(m.force, 1));
    }
    let _ = writeln!(
        w,
        "planet bearings [N]            radial   tangential    magnitude  eccentricity  journal speed [rad/s]"
    );
    for (r, b) in sol.bearings.iter().zip(&s.planet_bearings) {
        let _ = writeln!(
            w,
            "  {:<26} {:>10} {:>12} {:>12} {:>13} {:>14}",
            r.name,
            fixed(r.force.x, 1),
            fixed(r.force.y, 1),
            fixed(r.force.norm(), 1),
            b.eccentricity.map_or("-".to_string(), |e| fixed(e, 4)),
            fixed(b.journal_speed, 2)
        );
    }
    let _ = writeln!(
        w,
        "load sharing (max/mean of the static planet mesh forces): differential {}, encased {}",
        fixed(sol.load_sharing[0], 6),
        fixed(sol.load_sharing[1], 6)
    );
    t
}

/// The static solution as a report rendered as text and JSON.
pub fn statics(args: &StaticsRequest) -> Result<Report, Failure> {
    let (report, text) = statics_report(args)?;
    Ok(Report {
        text,
        json: to_json(&report),
        notes: report.notes.clone(),
        status: 0,
    })
}

/// The static solution as a typed report, and its text rendering.
pub fn statics_report(args: &StaticsRequest) -> Result<(StaticsReport, String), Failure> {
    let p = prepare(&args.design, &args.model)?;
    let s = &p.system;
    let sol = statics::solve(s)?;
    let op = s.operating_point;
    let meshes: Vec<MeshForce> = sol
        .meshes
        .iter()
        .map(|m| MeshForce {
            name: m.name.clone(),
            stage: m.stage.as_str(),
            kind: m.kind.as_str(),
            planet: m.planet,
            force: m.force,
        })
        .collect();
    let loads: Vec<f64> = sol.bearings.iter().map(|r| r.force.norm()).collect();
    let films = model::film::planet_films(&p.gearbox, s, &loads);
    let bearings: Vec<PlanetBearingReport> = sol
        .bearings
        .iter()
        .zip(&s.planet_bearings)
        .zip(&films)
        .map(|((r, b), film)| {
            let film = film.as_ref().ok().copied().flatten();
            PlanetBearingReport {
                name: r.name.clone(),
                stage: r.stage.as_str(),
                planet: r.planet,
                radial: r.force.x,
                tangential: r.force.y,
                magnitude: r.force.norm(),
                eccentricity: b.eccentricity,
                journal_speed_rad_s: b.journal_speed,
                film: FilmReport::of(film.map(|f| f.film)),
                film_eccentricity: film.map(|f| f.eccentricity),
            }
        })
        .collect();
    let mut notes = s.notes.clone();
    for (r, film) in sol.bearings.iter().zip(&films) {
        match film {
            Ok(Some(f)) => notes.extend(model::film::warnings(&r.name, f.eccentricity, &f.film)),
            Ok(None) => {}
            Err(message) => notes.push(message.clone()),
        }
    }
    let carried: Vec<(&str, model::film::PlanetFilm)> = sol
        .bearings
        .iter()
        .zip(&films)
        .filter_map(|(r, f)| {
            f.as_ref()
                .ok()
                .copied()
                .flatten()
                .map(|f| (r.name.as_str(), f))
        })
        .collect();
    // + 0.0: an empty sum is −0.0.
    let friction_total: f64 = carried
        .iter()
        .map(|(_, f)| f.film.friction_power)
        .sum::<f64>()
        + 0.0;
    // The carrier bearing: its static force (zero for a balanced train) and the film that
    // carries it at the carrier speed; the Petroff friction when unloaded.
    let carrier_force = model::film::carrier_static_force(s, &sol.q);
    let carrier = model::film::carrier_film(&p.gearbox, s, carrier_force);
    let friction_total = friction_total + carrier.map_or(0.0, |c| c.film.friction_power);
    notes.extend(model::film::paper_mode_notes(&p.gearbox, s, &films));
    if let Some(c) = &carrier {
        notes.extend(model::film::warnings(
            "carrier bearing",
            c.eccentricity,
            &c.film,
        ));
    }
    let carrier_report = carrier.map(|c| CarrierBearingReport {
        name: "carrier bearing",
        load: carrier_force,
        eccentricity: c.model_eccentricity,
        journal_speed_rad_s: s.speeds.carrier.abs(),
        film: FilmValues::of(&c.film),
        film_eccentricity: c.eccentricity,
    });
    let mut text = statics_text(&p, &sol);
    if !carried.is_empty() {
        text.push_str(
            "planet bearing films (at the eps that carries the load)\n                             eps (model)  h_min [µm]  p_max [MPa] at [deg]  W/(B d) [MPa]  friction [W]  side flow [l/min]\n",
        );
        for (name, f) in &carried {
            {
                writeln!(
                    text,
                    "  {:<26} {:>6} ({}) {:>10} {:>12} {:>8} {:>14} {:>13} {:>18}",
                    name,
                    fixed(f.eccentricity, 4),
                    fixed(f.model_eccentricity, 2),
                    fixed(f.film.min_film_thickness * 1e6, 2),
                    fixed(f.film.max_pressure / 1e6, 2),
                    fixed(f.film.max_pressure_angle.to_degrees(), 1),
                    fixed(f.film.specific_load / 1e6, 2),
                    fixed(f.film.friction_power, 1),
                    fixed(f.film.side_flow * 6e4, 3),
                )
                .unwrap();
            }
        }
    }
    if let Some(c) = &carrier {
        writeln!(
            text,
            "carrier bearing film: load {} N (the model has no weight or external shaft loads), eps {} (model {}), h_min {} µm, friction {} W",
            fixed(carrier_force, 1),
            fixed(c.eccentricity, 4),
            fixed(c.model_eccentricity, 2),
            fixed(c.film.min_film_thickness * 1e6, 2),
            fixed(c.film.friction_power, 1)
        )
        .unwrap();
    }
    if !carried.is_empty() || carrier.is_some() {
        writeln!(
            text,
            "bearing friction power, total (planet and carrier bearings, at the films that carry the static loads): {} W",
            fixed(friction_total, 1)
        )
        .unwrap();
    }
    let losses = super::LossReport::at(s);
    writeln!(text, "{}", losses.line()).unwrap();
    let derived: Vec<DerivedValue> = p
        .gearbox
        .derived
        .iter()
        .map(|d| DerivedValue {
            path: d.path.clone(),
            value: d.value,
            unit: d.unit,
            source: d.source.clone(),
        })
        .collect();
    if args.explain {
        if p.gearbox.derived.is_empty() {
            text.push_str("derived from the geometry: nothing (the file gives every value)\n");
        } else {
            text.push_str("derived from the geometry (the file leaves these out):\n");
            for d in &p.gearbox.derived {
                writeln!(
                    text,
                    "  {} = {:.6e} {}: {}",
                    d.path, d.value, d.unit, d.source
                )
                .unwrap();
            }
        }
    }
    let report = StaticsReport {
        ratio: s.ratios.overall,
        input_torque: op.input_torque,
        load_torque: op.load_torque,
        output_torque: sol.output_torque,
        pin_torque: sol.pin_torque,
        sleeve_torque: sol.sleeve_torque,
        static_mesh_force: PerStage::of(s.static_mesh_force),
        meshes,
        bearings,
        carrier_bearing: carrier_report,
        load_sharing: PerStage::of(sol.load_sharing),
        derived,
        geometry: s
            .geometry
            .iter()
            .zip(["differential", "encased"])
            .map(|(g, stage)| StageGeometry {
                stage,
                centre_distance: g.centre_distance,
                working_pressure_angle_sun_deg: g.pressure_angle.to_degrees(),
                working_pressure_angle_ring_deg: g.pressure_angle_ring.to_degrees(),
                contact_ratio_sun: g.contact_ratio_sun,
                contact_ratio_ring: g.contact_ratio_ring,
                overlap_ratio: g.overlap_ratio,
            })
            .collect(),
        bearing_friction_power_total: friction_total,
        losses,
        operating_point: operating_point(&p),
        notes,
    };
    Ok((report, text))
}
