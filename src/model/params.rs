//! Gearbox parameter file (TOML, SI units) with validation and `path=value` overrides.
//!
//! The shipped `gearboxes/reference.toml` is the proposed substitute for the paper's missing
//! Table 1 (docs/model.md §11). Angles are the only non-SI quantities: they are given in degrees
//! and the field names say so (`*_deg`).
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// A parameter problem, naming the field, the value and the allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("{field} = {value} is outside the allowed range {range}")]
    OutOfRange {
        field: String,
        value: String,
        range: String,
    },
    #[error("cannot read parameter file {path}: {reason}")]
    Io { path: String, reason: String },
    #[error("invalid parameter file: {0}")]
    Parse(String),
    #[error("unknown parameter path '{0}'")]
    UnknownPath(String),
    #[error("override '{0}' is not of the form path.to.field=value")]
    BadOverride(String),
}

fn out_of_range(field: &str, value: impl ToString, range: &str) -> ParamError {
    ParamError::OutOfRange {
        field: field.to_string(),
        value: value.to_string(),
        range: range.to_string(),
    }
}

/// How the oil-film coefficients of a planet bearing are obtained (docs/model.md §7.3–7.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BearingMode {
    /// The paper's form: eccentricity ratio and clearance ratio given, load-independent (§7.3).
    Paper,
    /// Eccentricity ratio solved from the static bearing load at the operating speed (§7.4).
    SelfConsistent,
}

/// Planet support of both stages.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlanetSupport {
    /// Oil-film journal bearings, 4 stiffness and 4 damping coefficients (the paper's model).
    #[default]
    Journal,
    /// Isotropic springs (`model.planet_spring_stiffness`, the paper's comparison model).
    Spring,
}

/// Planet or carrier journal bearing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JournalParams {
    /// Journal diameter d [m].
    pub diameter: f64,
    /// Bearing width B [m].
    pub width: f64,
    /// Dynamic viscosity of the oil μ [Pa·s].
    pub viscosity: f64,
    /// Clearance-to-radius ratio ψ = c/R [-] (a fraction: 0.001 means 1 ‰).
    pub clearance_ratio: f64,
    /// Eccentricity ratio ε [-], used in `paper` mode.
    pub eccentricity: f64,
    /// Paper mode (ε given) or self-consistent mode (ε from the static load).
    pub mode: BearingMode,
}

/// A rigid body of a stage: mass and polar moment of inertia.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Mass [kg].
    pub mass: f64,
    /// Polar moment of inertia [kg·m²].
    pub inertia: f64,
}

/// A central member (sun or ring) floating on an isotropic radial spring.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportedBody {
    pub mass: f64,
    pub inertia: f64,
    /// Isotropic radial support stiffness [N/m].
    pub support_stiffness: f64,
}

/// One planetary stage (the differential stage or the encased star stage).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageParams {
    pub sun_teeth: u32,
    pub planet_teeth: u32,
    pub ring_teeth: u32,
    /// Number of planets (N for the differential stage, M for the encased stage), 1..=12.
    pub planets: u32,
    /// Normal module m_n [m].
    pub normal_module: f64,
    /// Normal pressure angle α_n [deg].
    pub normal_pressure_angle_deg: f64,
    /// Helix angle β [deg] (herringbone: one right and one left helix).
    pub helix_angle_deg: f64,
    /// Face width of one helix B [m].
    pub face_width_per_helix: f64,
    /// Apex stagger of the two helices [fraction of a base pitch], 0 = aligned.
    pub apex_stagger: f64,
    /// Mean normal-plane mesh stiffness of the sun–planet mesh, both helices [N/m].
    pub sun_planet_stiffness: f64,
    /// Mean normal-plane mesh stiffness of the ring–planet mesh, both halves [N/m].
    pub ring_planet_stiffness: f64,
    /// Transmission-error amplitude E on every mesh of the stage [m].
    pub error_amplitude: f64,
    /// Phase φ0 of the transmission error [deg].
    pub error_phase_deg: f64,
    pub sun: SupportedBody,
    pub planet: Body,
    pub ring: SupportedBody,
    pub planet_bearing: JournalParams,
}

/// The output carrier H and its journal bearing (No. 15).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarrierParams {
    pub mass: f64,
    pub inertia: f64,
    pub bearing: JournalParams,
}

/// A tooth coupling between floating members: tangential contact stiffness at a radius, κ = k_t·R².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToothCoupling {
    /// Tangential contact stiffness k_t [N/m].
    pub tangential_stiffness: f64,
    /// Coupling pitch radius R [m].
    pub radius: f64,
}

impl ToothCoupling {
    /// Torsional stiffness κ = k_t·R² [N·m/rad].
    pub fn torsional_stiffness(&self) -> f64 {
        self.tangential_stiffness * self.radius * self.radius
    }
}

/// Floating members and shafts between the stages (docs/model.md §1, §11.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CouplingParams {
    /// Polar inertia of g1, f1, g2, f2 [kg·m²].
    pub g1_inertia: f64,
    pub f1_inertia: f64,
    pub g2_inertia: f64,
    pub f2_inertia: f64,
    pub r1_g1: ToothCoupling,
    pub g1_f1: ToothCoupling,
    pub r2_g2: ToothCoupling,
    pub g2_f2: ToothCoupling,
    /// Torsional stiffness of the shaft f1–s2 [N·m/rad].
    pub f1_s2_shaft_stiffness: f64,
    /// Torsional stiffness of the sleeve f2–H [N·m/rad].
    pub f2_h_shaft_stiffness: f64,
}

/// Model-wide options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelOptions {
    /// Mesh damping ratio ζ [-] (paper: 0.07).
    pub mesh_damping_ratio: f64,
    /// Damping ratio of springs, couplings and shafts ζ_s [-] (decision 5).
    pub support_damping_ratio: f64,
    /// Number of stiffness harmonics S per mesh (paper: 5).
    pub stiffness_harmonics: usize,
    /// Isotropic planet spring of the comparison model [N/m] (paper: 6e6).
    pub planet_spring_stiffness: f64,
    /// Isotropic carrier spring of the symmetry-check option [N/m].
    pub carrier_spring_stiffness: f64,
    /// Coriolis and centripetal terms of the carrier frame (docs/model.md §3.5).
    pub gyroscopic: bool,
    /// Journal speed below which the oil-film coefficients are held at their value there [rad/s].
    pub min_journal_speed: f64,
    /// Upper bound of the eccentricity ratio in self-consistent mode [-].
    pub max_eccentricity: f64,
    /// Planet support a simulation (the FMU's `planet_bearing_model` start value, `edgt
    /// simulate` without `--bearing`) starts from; optional, journal bearings by default.
    #[serde(default)]
    pub planet_support: PlanetSupport,
}

/// The whole gearbox parameter set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gearbox {
    pub model: ModelOptions,
    pub differential: StageParams,
    pub encased: StageParams,
    pub carrier: CarrierParams,
    pub couplings: CouplingParams,
}

/// Parses an override value the way TOML would: integer, float, boolean, or else a string.
fn parse_override_value(text: &str) -> toml::Value {
    let text = text.trim();
    if let Ok(i) = text.parse::<i64>() {
        return toml::Value::Integer(i);
    }
    if let Ok(f) = text.parse::<f64>() {
        return toml::Value::Float(f);
    }
    match text {
        "true" => toml::Value::Boolean(true),
        "false" => toml::Value::Boolean(false),
        _ => toml::Value::String(text.trim_matches('"').to_string()),
    }
}

/// Applies `path.to.field=value` to a parsed TOML tree; the path must already exist.
pub fn apply_override(tree: &mut toml::Value, assignment: &str) -> Result<(), ParamError> {
    let (path, value) = assignment
        .split_once('=')
        .ok_or_else(|| ParamError::BadOverride(assignment.to_string()))?;
    let path = path.trim();
    if path.is_empty() {
        return Err(ParamError::BadOverride(assignment.to_string()));
    }
    let mut node = tree;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, key) in parts.iter().enumerate() {
        let table = node
            .as_table_mut()
            .ok_or_else(|| ParamError::UnknownPath(path.to_string()))?;
        let child = table
            .get_mut(*key)
            .ok_or_else(|| ParamError::UnknownPath(path.to_string()))?;
        if i + 1 == parts.len() {
            if child.is_table() {
                return Err(ParamError::UnknownPath(format!(
                    "{path} (a table, not a field)"
                )));
            }
            let mut new = parse_override_value(value);
            // An integer typed where the file holds a float stays a float.
            if let (toml::Value::Float(_), toml::Value::Integer(i)) = (&*child, &new) {
                new = toml::Value::Float(*i as f64);
            }
            *child = new;
            return Ok(());
        }
        node = child;
    }
    unreachable!("loop returns on the last path element")
}

impl Gearbox {
    /// Parses TOML text, applies overrides, validates.
    pub fn from_toml_str(text: &str, overrides: &[String]) -> Result<Gearbox, ParamError> {
        let mut tree: toml::Value =
            toml::from_str(text).map_err(|e| ParamError::Parse(e.to_string()))?;
        for o in overrides {
            apply_override(&mut tree, o)?;
        }
        let gearbox: Gearbox = tree
            .try_into()
            .map_err(|e: toml::de::Error| ParamError::Parse(e.to_string()))?;
        gearbox.validate()?;
        Ok(gearbox)
    }

    /// Reads a parameter file, applies overrides, validates.
    pub fn load(path: &Path, overrides: &[String]) -> Result<Gearbox, ParamError> {
        // A regular file only: reading a FIFO of that name would block.
        if let Ok(m) = std::fs::metadata(path) {
            if !m.is_file() {
                return Err(ParamError::Io {
                    path: path.display().to_string(),
                    reason: "not a regular file".into(),
                });
            }
        }
        let text = std::fs::read_to_string(path).map_err(|e| ParamError::Io {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::from_toml_str(&text, overrides)
    }

    /// The reference gearbox compiled into the library (identical to `gearboxes/reference.toml`).
    pub fn reference() -> Gearbox {
        Self::from_toml_str(REFERENCE_TOML, &[]).expect("the shipped reference gearbox is valid")
    }

    /// Checks every field against its physical range.
    pub fn validate(&self) -> Result<(), ParamError> {
        let m = &self.model;
        for (name, v) in [
            ("model.mesh_damping_ratio", m.mesh_damping_ratio),
            ("model.support_damping_ratio", m.support_damping_ratio),
        ] {
            bounded(
                name,
                v,
                Range {
                    min: 0.0,
                    max: MAX_DAMPING_RATIO,
                    unit: "",
                },
            )?;
        }
        if !(1..=50).contains(&m.stiffness_harmonics) {
            return Err(out_of_range(
                "model.stiffness_harmonics",
                m.stiffness_harmonics,
                "1..=50",
            ));
        }
        bounded(
            "model.planet_spring_stiffness",
            m.planet_spring_stiffness,
            STIFFNESS,
        )?;
        bounded(
            "model.carrier_spring_stiffness",
            m.carrier_spring_stiffness,
            STIFFNESS,
        )?;
        bounded(
            "model.min_journal_speed",
            m.min_journal_speed,
            JOURNAL_SPEED,
        )?;
        if !(m.max_eccentricity > 0.0 && m.max_eccentricity < 1.0) {
            return Err(out_of_range(
                "model.max_eccentricity",
                m.max_eccentricity,
                "0 < value < 1",
            ));
        }
        self.differential.validate("differential")?;
        self.encased.validate("encased")?;
        bounded("carrier.mass", self.carrier.mass, MASS)?;
        bounded("carrier.inertia", self.carrier.inertia, INERTIA)?;
        validate_journal("carrier.bearing", &self.carrier.bearing)?;
        let c = &self.couplings;
        for (name, v, range) in [
            ("couplings.g1_inertia", c.g1_inertia, INERTIA),
            ("couplings.f1_inertia", c.f1_inertia, INERTIA),
            ("couplings.g2_inertia", c.g2_inertia, INERTIA),
            ("couplings.f2_inertia", c.f2_inertia, INERTIA),
            (
                "couplings.f1_s2_shaft_stiffness",
                c.f1_s2_shaft_stiffness,
                TORSIONAL_STIFFNESS,
            ),
            (
                "couplings.f2_h_shaft_stiffness",
                c.f2_h_shaft_stiffness,
                TORSIONAL_STIFFNESS,
            ),
        ] {
            bounded(name, v, range)?;
        }
        for (name, t) in [
            ("couplings.r1_g1", c.r1_g1),
            ("couplings.g1_f1", c.g1_f1),
            ("couplings.r2_g2", c.r2_g2),
            ("couplings.g2_f2", c.g2_f2),
        ] {
            bounded(
                &format!("{name}.tangential_stiffness"),
                t.tangential_stiffness,
                STIFFNESS,
            )?;
            bounded(&format!("{name}.radius"), t.radius, LENGTH)?;
        }
        Ok(())
    }
}

/// A physically meaningful range (inclusive) and its unit: far beyond any marine gearbox, but
/// finite, so that no product or ratio of parameters overflows or underflows in the assembly.
#[derive(Debug, Clone, Copy)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
}

pub const MASS: Range = Range {
    min: 1e-3,
    max: 1e5,
    unit: "kg",
};
pub const INERTIA: Range = Range {
    min: 1e-6,
    max: 1e5,
    unit: "kg·m²",
};
/// Translational stiffness: supports, springs, meshes, couplings [N/m].
pub const STIFFNESS: Range = Range {
    min: 1e3,
    max: 1e13,
    unit: "N/m",
};
pub const TORSIONAL_STIFFNESS: Range = Range {
    min: 1e2,
    max: 1e12,
    unit: "N·m/rad",
};
/// Lengths: radii, bearing diameters and widths, face widths [m].
pub const LENGTH: Range = Range {
    min: 1e-3,
    max: 10.0,
    unit: "m",
};
pub const MODULE: Range = Range {
    min: 1e-4,
    max: 0.1,
    unit: "m",
};
pub const VISCOSITY: Range = Range {
    min: 1e-4,
    max: 10.0,
    unit: "Pa·s",
};
pub const CLEARANCE_RATIO: Range = Range {
    min: 1e-5,
    max: 0.05,
    unit: "(a fraction: 0.001 = 1 per mille)",
};
pub const ECCENTRICITY: Range = Range {
    min: 1e-3,
    max: 0.999,
    unit: "",
};
pub const JOURNAL_SPEED: Range = Range {
    min: 1e-3,
    max: 1e3,
    unit: "rad/s",
};
/// Largest mesh and support damping ratio (critically damped is 1; beyond 0.5 is no gear).
pub const MAX_DAMPING_RATIO: f64 = 0.5;
/// Largest transmission-error amplitude [m].
pub const MAX_ERROR_AMPLITUDE: f64 = 1e-3;

fn bounded(field: &str, v: f64, r: Range) -> Result<(), ParamError> {
    if v.is_finite() && v >= r.min && v <= r.max {
        Ok(())
    } else {
        let number = |x: f64| {
            if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
                format!("{x}")
            } else {
                format!("{x:e}")
            }
        };
        Err(out_of_range(
            field,
            v,
            format!("{} <= value <= {} {}", number(r.min), number(r.max), r.unit).trim_end(),
        ))
    }
}

fn check_range(field: &str, v: f64, lo: f64, hi: f64, text: &str) -> Result<(), ParamError> {
    if v.is_finite() && v >= lo && v < hi {
        Ok(())
    } else {
        Err(out_of_range(field, v, text))
    }
}

fn validate_journal(prefix: &str, j: &JournalParams) -> Result<(), ParamError> {
    bounded(&format!("{prefix}.diameter"), j.diameter, LENGTH)?;
    bounded(&format!("{prefix}.width"), j.width, LENGTH)?;
    bounded(&format!("{prefix}.viscosity"), j.viscosity, VISCOSITY)?;
    bounded(
        &format!("{prefix}.clearance_ratio"),
        j.clearance_ratio,
        CLEARANCE_RATIO,
    )?;
    bounded(
        &format!("{prefix}.eccentricity"),
        j.eccentricity,
        ECCENTRICITY,
    )
}

impl StageParams {
    fn validate(&self, stage: &str) -> Result<(), ParamError> {
        let f = |name: &str| format!("{stage}.{name}");
        if !(1..=12).contains(&self.planets) {
            return Err(out_of_range(&f("planets"), self.planets, "1..=12"));
        }
        for (name, z) in [
            ("sun_teeth", self.sun_teeth),
            ("planet_teeth", self.planet_teeth),
            ("ring_teeth", self.ring_teeth),
        ] {
            if !(8..=1000).contains(&z) {
                return Err(out_of_range(&f(name), z, "8..=1000 teeth"));
            }
        }
        if self.ring_teeth != self.sun_teeth + 2 * self.planet_teeth {
            return Err(out_of_range(
                &f("ring_teeth"),
                self.ring_teeth,
                &format!(
                    "sun_teeth + 2*planet_teeth = {} (coaxial condition, no profile shift)",
                    self.sun_teeth + 2 * self.planet_teeth
                ),
            ));
        }
        if (self.sun_teeth + self.ring_teeth) % self.planets != 0 {
            return Err(out_of_range(
                &f("planets"),
                self.planets,
                &format!(
                    "a divisor of sun_teeth + ring_teeth = {} (assembly condition (Zs+Zr)/N integer)",
                    self.sun_teeth + self.ring_teeth
                ),
            ));
        }
        // Neighbouring planets must not touch: tip circle diameter below the planet spacing chord.
        let centre = 0.5 * (self.sun_teeth + self.planet_teeth) as f64 * self.normal_module
            / self.helix_angle_deg.to_radians().cos();
        let tip = self.planet_teeth as f64 * self.normal_module
            / self.helix_angle_deg.to_radians().cos()
            + 2.0 * self.normal_module;
        if self.planets > 1 {
            let chord = 2.0 * centre * (std::f64::consts::PI / self.planets as f64).sin();
            if tip >= chord {
                return Err(out_of_range(
                    &f("planets"),
                    self.planets,
                    &format!(
                        "a number whose neighbouring planets do not overlap (tip diameter {:.1} mm >= spacing {:.1} mm)",
                        tip * 1e3,
                        chord * 1e3
                    ),
                ));
            }
        }
        bounded(&f("normal_module"), self.normal_module, MODULE)?;
        if !(self.normal_pressure_angle_deg > 5.0 && self.normal_pressure_angle_deg < 45.0) {
            return Err(out_of_range(
                &f("normal_pressure_angle_deg"),
                self.normal_pressure_angle_deg,
                "5 < value < 45 deg",
            ));
        }
        if !(self.helix_angle_deg >= 0.0 && self.helix_angle_deg < 45.0) {
            return Err(out_of_range(
                &f("helix_angle_deg"),
                self.helix_angle_deg,
                "0 <= value < 45 deg",
            ));
        }
        bounded(
            &f("face_width_per_helix"),
            self.face_width_per_helix,
            LENGTH,
        )?;
        check_range(
            &f("apex_stagger"),
            self.apex_stagger,
            0.0,
            1.0,
            "0 <= value < 1",
        )?;
        bounded(
            &f("sun_planet_stiffness"),
            self.sun_planet_stiffness,
            STIFFNESS,
        )?;
        bounded(
            &f("ring_planet_stiffness"),
            self.ring_planet_stiffness,
            STIFFNESS,
        )?;
        bounded(
            &f("error_amplitude"),
            self.error_amplitude,
            Range {
                min: 0.0,
                max: MAX_ERROR_AMPLITUDE,
                unit: "m",
            },
        )?;
        if !self.error_phase_deg.is_finite() {
            return Err(out_of_range(
                &f("error_phase_deg"),
                self.error_phase_deg,
                "a finite angle",
            ));
        }
        for (name, b) in [("sun", self.sun), ("ring", self.ring)] {
            bounded(&f(&format!("{name}.mass")), b.mass, MASS)?;
            bounded(&f(&format!("{name}.inertia")), b.inertia, INERTIA)?;
            bounded(
                &f(&format!("{name}.support_stiffness")),
                b.support_stiffness,
                STIFFNESS,
            )?;
        }
        bounded(&f("planet.mass"), self.planet.mass, MASS)?;
        bounded(&f("planet.inertia"), self.planet.inertia, INERTIA)?;
        validate_journal(&f("planet_bearing"), &self.planet_bearing)
    }
}

/// The reference parameter file, shipped as `gearboxes/reference.toml`.
pub const REFERENCE_TOML: &str = include_str!("../../gearboxes/reference.toml");
