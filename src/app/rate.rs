//! `rate`: the ISO 6336 rating of one external gear pair (a gear-pair file, SI units).

use super::{Failure, Report, to_json};
use crate::model::stress::pair::{GearRating, PairRating, PairSpec};
use crate::model::stress::{CONTACT_EDITION, ROOT_EDITION};
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// `edgt rate`: the rating of the gear pair of a file.
#[derive(Debug, Clone, PartialEq)]
pub struct RateRequest {
    /// The gear-pair file (TOML), e.g. examples/rating/iso-tr-6336-30-example-1.toml.
    pub pair: PathBuf,
}

/// The pair's rating: what `rate --json` prints (SI units, stresses in Pa).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RateReport {
    pub title: Option<String>,
    pub edition: String,
    pub geometry: PairGeometry,
    pub tangential_force: f64,
    pub pitch_line_velocity: f64,
    /// The contact factors: zone, elasticity, contact ratio, helix, single pair (pinion, wheel).
    #[serde(rename = "Z_H")]
    pub zone: f64,
    #[serde(rename = "Z_E")]
    pub elasticity: f64,
    #[serde(rename = "Z_epsilon")]
    pub contact_ratio_factor: f64,
    #[serde(rename = "Z_beta")]
    pub helix: f64,
    #[serde(rename = "Z_B")]
    pub single_pair_pinion: f64,
    #[serde(rename = "Z_D")]
    pub single_pair_wheel: f64,
    pub contact_stress_nominal: f64,
    /// The larger of the two gears' contact stresses.
    pub contact_stress: f64,
    /// Pinion, then wheel.
    pub gears: [GearReport; 2],
    pub notes: Vec<String>,
}

/// The pair's working geometry (diameters of pinion and wheel [m], angles in degrees).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairGeometry {
    pub reference_diameters: [f64; 2],
    pub tip_diameters: [f64; 2],
    pub base_diameters: [f64; 2],
    pub centre_distance: f64,
    pub transverse_pressure_angle_deg: f64,
    pub working_pressure_angle_deg: f64,
    pub base_helix_angle_deg: f64,
    pub contact_ratio: f64,
    pub overlap_ratio: f64,
    pub virtual_contact_ratio: f64,
}

/// One gear's stresses, root factors and root geometry; the safety factors where the file
/// gives allowables.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GearReport {
    pub name: &'static str,
    pub root_stress_nominal: f64,
    pub root_stress: f64,
    pub contact_stress: f64,
    #[serde(rename = "Y_F")]
    pub form_factor: f64,
    #[serde(rename = "Y_S")]
    pub stress_correction: f64,
    #[serde(rename = "Y_beta")]
    pub helix: f64,
    #[serde(rename = "Y_B")]
    pub rim: f64,
    #[serde(rename = "Y_DT")]
    pub deep_tooth: f64,
    pub f_epsilon: f64,
    pub root_geometry: RootGeometryReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_safety_factor: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub root_safety_factor: Option<f64>,
}

/// The critical root section of ISO 6336-3 method B (lengths [m], angles in degrees).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RootGeometryReport {
    pub virtual_teeth: f64,
    pub theta_deg: f64,
    pub root_chord: f64,
    pub bending_arm: f64,
    pub fillet_radius: f64,
    pub load_diameter: f64,
    pub load_angle_deg: f64,
}

pub fn rate(a: &RateRequest) -> Result<Report, Failure> {
    let spec = PairSpec::load(&a.pair)?;
    let r = spec.rate();
    Ok(Report {
        text: text(&spec, &r),
        json: to_json(&report(&spec, &r)),
        notes: r.notes.clone(),
        status: 0,
    })
}

fn gear(name: &'static str, g: &GearRating) -> GearReport {
    let geo = &g.root.geometry;
    GearReport {
        name,
        root_stress_nominal: g.root_stress_nominal,
        root_stress: g.root_stress,
        contact_stress: g.contact_stress,
        form_factor: g.root.form_factor,
        stress_correction: g.root.stress_correction,
        helix: g.root.helix,
        rim: g.root.rim,
        deep_tooth: g.root.deep_tooth,
        f_epsilon: g.root.load_sharing,
        root_geometry: RootGeometryReport {
            virtual_teeth: geo.virtual_teeth,
            theta_deg: geo.theta.to_degrees(),
            root_chord: geo.root_chord,
            bending_arm: geo.bending_arm,
            fillet_radius: geo.fillet_radius,
            load_diameter: geo.load_diameter,
            load_angle_deg: geo.load_angle.to_degrees(),
        },
        contact_safety_factor: g.contact_safety_factor,
        root_safety_factor: g.root_safety_factor,
    }
}

fn report(spec: &PairSpec, r: &PairRating) -> RateReport {
    let s = &r.section;
    let c = &r.contact;
    RateReport {
        title: spec.title.clone(),
        edition: format!("{CONTACT_EDITION} (flank), {ROOT_EDITION} (root)"),
        geometry: PairGeometry {
            reference_diameters: r.reference_diameters,
            tip_diameters: s.tip_radii.map(|x| 2.0 * x),
            base_diameters: s.base_radii.map(|x| 2.0 * x),
            centre_distance: s.centre_distance,
            transverse_pressure_angle_deg: s.transverse_pressure_angle.to_degrees(),
            working_pressure_angle_deg: s.working_pressure_angle.to_degrees(),
            base_helix_angle_deg: s.base_helix_angle.to_degrees(),
            contact_ratio: s.contact_ratio,
            overlap_ratio: s.overlap_ratio,
            virtual_contact_ratio: r.virtual_contact_ratio,
        },
        tangential_force: r.tangential_force,
        pitch_line_velocity: r.pitch_line_velocity,
        zone: c.zone,
        elasticity: c.elasticity,
        contact_ratio_factor: c.contact_ratio,
        helix: c.helix,
        single_pair_pinion: c.single_pair[0],
        single_pair_wheel: c.single_pair[1],
        contact_stress_nominal: r.contact_stress_nominal,
        contact_stress: r.gears[0].contact_stress.max(r.gears[1].contact_stress),
        gears: [gear("pinion", &r.gears[0]), gear("wheel", &r.gears[1])],
        notes: r.notes.clone(),
    }
}

fn text(spec: &PairSpec, r: &PairRating) -> String {
    let s = &r.section;
    let c = &r.contact;
    let mpa = 1e-6;
    let mut t = String::new();
    if let Some(title) = &spec.title {
        let _ = writeln!(t, "{title}");
    }
    let _ = writeln!(t, "{CONTACT_EDITION} (flank), {ROOT_EDITION} (root)");
    let _ = writeln!(
        t,
        "eps_alpha {:.4}  eps_beta {:.4}  eps_alpha_n {:.4}  alpha_wt {:.4} deg  F_t {:.1} N  v {:.3} m/s",
        s.contact_ratio,
        s.overlap_ratio,
        r.virtual_contact_ratio,
        s.working_pressure_angle.to_degrees(),
        r.tangential_force,
        r.pitch_line_velocity
    );
    let _ = writeln!(
        t,
        "Z_H {:.5}  Z_E {:.4} sqrt(N/mm²)  Z_eps {:.5}  Z_beta {:.5}  Z_B {:.4}  Z_D {:.4}",
        c.zone,
        c.elasticity * 1e-3,
        c.contact_ratio,
        c.helix,
        c.single_pair[0],
        c.single_pair[1]
    );
    let _ = writeln!(t, "sigma_H0 {:.2} N/mm²", r.contact_stress_nominal * mpa);
    let _ = writeln!(
        t,
        "          Y_F      Y_S     Y_beta   Y_B    Y_DT   f_eps    sigma_F0   sigma_F    sigma_H [N/mm²]    S_H     S_F"
    );
    for (name, g) in ["pinion", "wheel"].iter().zip(&r.gears) {
        let cell = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3}"));
        let _ = writeln!(
            t,
            "{name:<8}{:>7.4}{:>9.4}{:>9.5}{:>6.3}{:>7.3}{:>9.5}{:>10.2}{:>10.2}{:>11.2}{:>12}{:>8}",
            g.root.form_factor,
            g.root.stress_correction,
            g.root.helix,
            g.root.rim,
            g.root.deep_tooth,
            g.root.load_sharing,
            g.root_stress_nominal * mpa,
            g.root_stress * mpa,
            g.contact_stress * mpa,
            cell(g.contact_safety_factor),
            cell(g.root_safety_factor)
        );
    }
    t
}
