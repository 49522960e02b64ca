//! Masses and polar inertias derived from the gear geometry when a parameter file leaves them
//! out (docs/model.md §11.2 and §11.4): steel (7850 kg/m³) bodies over the total face width —
//! the two helices and the gap between them — a sun as a disk of its pitch diameter (with an
//! optional bore), a planet as a ring from the bore of its bearing bush to its pitch diameter, a
//! ring gear as a ring from its pitch diameter to its outer diameter. These are the rules the
//! reference gearbox's [DER] values were computed with.
//!
//! Mean mesh stiffnesses left out are k0 = c′ (0.75 ε_α + 0.25) · 2B, ISO 6336-1's mesh stiffness
//! c_γα from the single stiffness c′ = 14 N/(mm·µm) (its value for solid steel gears of the
//! standard basic rack), over the two helices' face width: the rule of the reference's k0.

use super::params::{Derived, StageParams};
use super::schema::{Locator, Problem};
use std::f64::consts::PI;

/// Density of gear steel [kg/m³], of the derived masses and the plausibility checks' bodies.
pub const STEEL_DENSITY: f64 = 7850.0;

/// Gap between the two helices of a herringbone member when the file gives none [m] (the
/// reference gearbox's 30 mm).
pub const DEFAULT_HELIX_GAP: f64 = 0.030;
/// Wall of the bush between a planet's bore and its journal, on the diameter [m]: bore =
/// journal diameter + this (the reference's 80 → 90 mm and 110 → 120 mm).
pub const DEFAULT_BUSH_ALLOWANCE: f64 = 0.010;
/// Outer diameter of a ring gear over its pitch diameter when the file gives none (the
/// reference's rims: Ø460 mm on Ø401.6 mm, 1.145; Ø650 on Ø584.8, 1.111).
pub const DEFAULT_RING_OUTER_RATIO: f64 = 1.15;

/// ISO 6336-1's single stiffness of solid steel spur and helical gears with the standard basic
/// rack, c′ [N/(mm·µm)], used for the derived mean mesh stiffness.
pub const SINGLE_STIFFNESS: f64 = 14.0;

/// The recommended minimum normal backlash of ISO/TR 10064-2:1996 (ferrous gears in a ferrous
/// housing, also AGMA 2002-B88's) [m]: j_bn,min = 2/3 (0.06 + 0.0005 a + 0.03 m_n) mm with the
/// centre distance a and the normal module m_n in mm — the default of a stage that gives no
/// `backlash` (docs/model.md §15.3).
pub fn default_backlash(centre_distance: f64, normal_module: f64) -> f64 {
    let (a, m_n) = (centre_distance * 1e3, normal_module * 1e3);
    2.0 / 3.0 * (0.06 + 0.0005 * a + 0.03 * m_n) * 1e-3
}

/// Mean normal-plane mesh stiffness of a herringbone mesh [N/m]: c_γα = c′ (0.75 ε_α + 0.25)
/// per unit face width (ISO 6336-1), times the two helices' face width 2B.
pub fn mesh_stiffness(contact_ratio: f64, face_width_per_helix: f64) -> f64 {
    // N/(mm·µm) × mm = N/µm = 1e6 N/m; the width in mm is 1e3 × metres.
    SINGLE_STIFFNESS * (0.75 * contact_ratio + 0.25) * (2.0 * face_width_per_helix * 1e3) * 1e6
}

/// Mass and polar inertia of a steel ring (a disk for `inner` = 0) [kg], [kg·m²]:
/// m = ρ π/4 (D² − d²) w, I = m (D² + d²)/8 (a thick-walled cylinder about its axis).
pub fn steel_ring(outer: f64, inner: f64, width: f64) -> (f64, f64) {
    let mass = STEEL_DENSITY * PI / 4.0 * (outer * outer - inner * inner) * width;
    (mass, mass * (outer * outer + inner * inner) / 8.0)
}

/// The steel body a derived mass stands for.
pub struct MemberShape {
    /// "sun", "planet" or "ring".
    pub member: &'static str,
    pub outer: f64,
    pub inner: f64,
    /// In words, with its diameters.
    pub shape: String,
}

/// Total face width of a member: two helices and the gap [m].
pub fn total_width(face_width_per_helix: f64, helix_gap: Option<f64>) -> f64 {
    2.0 * face_width_per_helix + helix_gap.unwrap_or(DEFAULT_HELIX_GAP)
}

/// Sun, planet and ring of a stage as steel bodies: teeth [Z_s, Z_p, Z_r], transverse module,
/// the optional sun bore, planet bore (else journal + bush allowance) and ring outer diameter.
pub fn members(
    teeth: [f64; 3],
    transverse_module: f64,
    sun_bore: Option<f64>,
    planet_bore: Option<f64>,
    journal: f64,
    ring_outer: Option<f64>,
) -> [MemberShape; 3] {
    let [d_sun, d_planet, d_ring] = teeth.map(|z| z * transverse_module);
    let sun_bore = sun_bore.unwrap_or(0.0);
    let planet_bore = planet_bore.unwrap_or(journal + DEFAULT_BUSH_ALLOWANCE);
    let ring_outer = ring_outer.unwrap_or(DEFAULT_RING_OUTER_RATIO * d_ring);
    [
        MemberShape {
            member: "sun",
            outer: d_sun,
            inner: sun_bore,
            shape: format!(
                "steel disk Ø{:.1} mm (pitch){}",
                d_sun * 1e3,
                if sun_bore > 0.0 {
                    format!(", bore Ø{:.1} mm", sun_bore * 1e3)
                } else {
                    String::new()
                }
            ),
        },
        MemberShape {
            member: "planet",
            outer: d_planet,
            inner: planet_bore,
            shape: format!(
                "steel ring Ø{:.1} mm (pitch) on a bore of Ø{:.1} mm",
                d_planet * 1e3,
                planet_bore * 1e3
            ),
        },
        MemberShape {
            member: "ring",
            outer: ring_outer,
            inner: d_ring,
            shape: format!(
                "steel ring Ø{:.1} mm (pitch) to Ø{:.1} mm",
                d_ring * 1e3,
                ring_outer * 1e3
            ),
        },
    ]
}

/// The members of a parsed stage as steel bodies (for the plausibility checks).
pub fn stage_members(p: &StageParams) -> [MemberShape; 3] {
    members(
        [p.sun_teeth, p.planet_teeth, p.ring_teeth].map(f64::from),
        p.normal_module / p.helix_angle_deg.to_radians().cos(),
        p.sun.bore,
        p.planet.bore,
        p.planet_bearing.diameter,
        p.ring.outer_diameter,
    )
}

fn get(tree: &toml::Value, path: &[&str]) -> Option<f64> {
    let mut node = tree;
    for key in path {
        node = node.get(key)?;
    }
    node.as_float()
        .or_else(|| node.as_integer().map(|i| i as f64))
}

/// Fills every omitted mass and inertia of the suns, planets and rings of `tree` (whose fields
/// have passed the schema) and returns what it derived; a geometry that leaves no material
/// (a bore at or beyond the pitch circle) is a problem.
pub fn fill(tree: &mut toml::Value, at: &Locator, problems: &mut Vec<Problem>) -> Vec<Derived> {
    let mut out = vec![];
    fill_mesh_stiffness(tree, at, problems, &mut out);
    for stage in ["differential", "encased"] {
        let num = |key: &str| get(tree, &[stage, key]).unwrap_or(f64::NAN);
        let teeth = |key: &str| get(tree, &[stage, key]).unwrap_or(f64::NAN);
        let m_t = num("normal_module") / num("helix_angle_deg").to_radians().cos();
        let gap = get(tree, &[stage, "helix_gap"]).unwrap_or(DEFAULT_HELIX_GAP);
        let width = total_width(num("face_width_per_helix"), Some(gap));
        let journal = get(tree, &[stage, "planet_bearing", "diameter"]).unwrap_or(f64::NAN);
        let members = members(
            [
                teeth("sun_teeth"),
                teeth("planet_teeth"),
                teeth("ring_teeth"),
            ],
            m_t,
            get(tree, &[stage, "sun", "bore"]),
            get(tree, &[stage, "planet", "bore"]),
            journal,
            get(tree, &[stage, "ring", "outer_diameter"]),
        );
        for MemberShape {
            member,
            outer,
            inner,
            shape,
        } in members
        {
            let table = format!("{stage}.{member}");
            let has = |key: &str| {
                tree.get(stage)
                    .and_then(|s| s.get(member))
                    .and_then(|m| m.get(key))
                    .is_some()
            };
            let (missing_mass, missing_inertia) = (!has("mass"), !has("inertia"));
            if !(missing_mass || missing_inertia) {
                continue;
            }
            if !(inner >= 0.0 && outer > inner) {
                let remedy = match member {
                    "sun" => "a smaller sun bore",
                    "planet" => {
                        "a smaller planet bore or planet_bearing.diameter (the bore is the journal + 10 mm when not given)"
                    }
                    _ => "a larger ring outer_diameter",
                };
                problems.push(at.problem(
                    &table,
                    format!(
                        "[{table}] has no mass or inertia and its geometry leaves no material to derive them \
                         from: {shape}; give {remedy}"
                    ),
                ));
                continue;
            }
            let (mass, inertia) = steel_ring(outer, inner, width);
            let how = format!(
                "{shape}, {:.1} mm wide (two helices and a {:.1} mm gap), 7850 kg/m³",
                width * 1e3,
                gap * 1e3
            );
            let entries = tree
                .get_mut(stage)
                .and_then(|s| s.get_mut(member))
                .and_then(|m| m.as_table_mut())
                .expect("the schema checked the member table");
            for (missing, key, value, unit) in [
                (missing_mass, "mass", mass, "kg"),
                (missing_inertia, "inertia", inertia, "kg·m²"),
            ] {
                if missing {
                    entries.insert(key.to_string(), toml::Value::Float(value));
                    out.push(Derived {
                        path: format!("{table}.{key}"),
                        value,
                        unit,
                        source: how.clone(),
                    });
                }
            }
        }
    }
    out
}

/// Fills the omitted mean mesh stiffnesses from the contact ratios of the stage's geometry.
fn fill_mesh_stiffness(
    tree: &mut toml::Value,
    at: &Locator,
    problems: &mut Vec<Problem>,
    out: &mut Vec<Derived>,
) {
    use super::mesh_stiffness::HelicalGeometry;
    for stage in ["differential", "encased"] {
        let missing = |key: &str| tree.get(stage).and_then(|s| s.get(key)).is_none();
        let wanted: Vec<&str> = ["sun_planet_stiffness", "ring_planet_stiffness"]
            .into_iter()
            .filter(|k| missing(k))
            .collect();
        if wanted.is_empty() {
            continue;
        }
        let num = |key: &str| get(tree, &[stage, key]).unwrap_or(f64::NAN);
        let whole = |key: &str| {
            tree.get(stage)
                .and_then(|s| s.get(key))
                .and_then(|v| v.as_integer())
                .and_then(|i| u32::try_from(i).ok())
                .unwrap_or(0)
        };
        let shift = |key: &str| get(tree, &[stage, key]).unwrap_or(0.0);
        let face = num("face_width_per_helix");
        let g = HelicalGeometry {
            normal_module: num("normal_module"),
            normal_pressure_angle: num("normal_pressure_angle_deg").to_radians(),
            helix_angle: num("helix_angle_deg").to_radians(),
            face_width: face,
        };
        let (z_s, z_p, z_r) = (
            whole("sun_teeth"),
            whole("planet_teeth"),
            whole("ring_teeth"),
        );
        let (x_s, x_p, x_r) = (
            shift("sun_profile_shift"),
            shift("planet_profile_shift"),
            shift("ring_profile_shift"),
        );
        for key in wanted {
            let pair = if key == "sun_planet_stiffness" {
                g.external_pair(z_s, z_p, x_s, x_p)
            } else {
                g.internal_pair(z_p, z_r, x_p, x_r)
            };
            let path = format!("{stage}.{key}");
            match pair {
                Err(e) => problems.push(at.problem(
                    &path,
                    format!("{path} is left out and cannot be derived: the teeth cannot be cut as given ({e})"),
                )),
                Ok(pair) => {
                    let k0 = mesh_stiffness(pair.contact_ratio, face);
                    if let Some(t) = tree.get_mut(stage).and_then(|s| s.as_table_mut()) {
                        t.insert(key.to_string(), toml::Value::Float(k0));
                    }
                    out.push(Derived {
                        path,
                        value: k0,
                        unit: "N/m",
                        source: format!(
                            "ISO 6336-1: c' = {SINGLE_STIFFNESS} N/(mm·µm), c_gamma = c' (0.75 eps_alpha + 0.25) with \
                             eps_alpha = {:.3}, over 2 x {:.1} mm of face width",
                            pair.contact_ratio,
                            face * 1e3
                        ),
                    });
                }
            }
        }
    }
}
