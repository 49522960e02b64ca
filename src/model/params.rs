//! The gearbox parameter file's data (TOML, SI units): every table and field declared once
//! (`declare_table!`: the struct, its schema entry with type, unit, range and example, and the
//! field's typed path). Reading a file is `model::load`, the conditions between fields
//! `model::checks`, the masses and stiffnesses a file may leave out `model::derive`.
//!
//! The shipped `gearboxes/reference.toml` is the proposed substitute for the paper's missing
//! Table 1 (docs/model.md §11). Angles are the only non-SI quantities: they are given in degrees
//! and the field names say so (`*_deg`).
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::declare::{FieldPath, declare_table, not_set_by_value};
use super::schema::{Bound, Kind, Problem, Range, closed};
use serde::{Deserialize, Serialize};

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
    #[error("unknown parameter path '{path}'{}", suggestion.as_ref().map(|s| format!(" (did you mean '{s}'?)")).unwrap_or_default())]
    UnknownPath {
        path: String,
        suggestion: Option<String>,
    },
    /// Every problem found in one pass over the file, in file order.
    #[error("{0}")]
    Invalid(Problems),
    #[error("override '{0}' is not of the form path.to.field=value")]
    BadOverride(String),
}

/// The problems of a parameter file, in file order (overrides after the file's lines).
#[derive(Debug, Clone, PartialEq)]
pub struct Problems(pub Vec<Problem>);

impl std::fmt::Display for Problems {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.0.as_slice() {
            [one] => write!(f, "{one}"),
            many => {
                write!(f, "{} problems in the parameter file:", many.len())?;
                for p in many {
                    write!(f, "\n  {p}")?;
                }
                Ok(())
            }
        }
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

// Choices: read from the file's text, not set by a number (`Gearbox::set`).
not_set_by_value!(BearingMode, PlanetSupport);

// The ranges of the fields (the FMU's parameters take the same).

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
/// Smallest normal backlash [m]: 10 µm. A mesh touches on one flank at a time; below several
/// transmission-error amplitudes both could touch at once, which the model does not represent.
pub const MIN_BACKLASH: f64 = 1e-5;
/// Largest normal backlash [m]: 5 mm, a worn-out marine gear several times over.
pub const MAX_BACKLASH: f64 = 5e-3;
/// Largest planet pin-position error magnitude [m]: 1 mm, far beyond any tolerance class.
pub const MAX_PIN_ERROR: f64 = 1e-3;

/// Largest rated power [W] and input speed [r/min] of a `[rating]` section.
pub const MAX_RATED_POWER: f64 = 1e9;
/// (three times it, the FMU's `max_speed` start, stays within its 1e4 rad/s bound).
pub const MAX_RATED_SPEED_RPM: f64 = 30_000.0;
/// Largest allowable stress number of a `[material]` section [Pa].
pub const MAX_STRESS_LIMIT: f64 = 1e10;

// The kinds several fields share.
const DAMPING_RATIO: Kind = Kind::Number {
    lo: Bound::Inclusive(0.0),
    hi: Bound::Inclusive(MAX_DAMPING_RATIO),
    unit: "",
    words: "a damping ratio (a fraction of critical damping)",
    example: "0.07",
};
const BODY_MASS: Kind = closed(MASS, "a mass in kilograms", "20.6");
const BODY_INERTIA: Kind = closed(INERTIA, "a polar moment of inertia in kg·m²", "0.0615");
const SPRING: Kind = closed(STIFFNESS, "a stiffness in N/m", "1.0e8");
const TEETH: Kind = Kind::Whole {
    min: 8,
    max: 1000,
    words: "a whole number of teeth",
    example: "35",
};
/// Pin-position errors of the planets [m], one per planet.
const PIN_ERRORS: Kind = Kind::Numbers {
    max: MAX_PIN_ERROR,
    unit: "m",
    words: "a list of pin-position errors in metres, one per planet",
    example: "[20e-6, 0.0, 0.0]",
};
/// Per-mesh normal backlashes, one per planet (each also at least `MIN_BACKLASH`, a condition
/// of `checks`).
const MESH_BACKLASH: Kind = Kind::Numbers {
    max: MAX_BACKLASH,
    unit: "m",
    words: "a list of normal backlashes in metres, one per planet",
    example: "[2.0e-4, 2.0e-4, 3.5e-4]",
};
/// A normal profile-shift coefficient (a fraction of the normal module).
const PROFILE_SHIFT: Kind = Kind::Number {
    lo: Bound::Inclusive(-1.0),
    hi: Bound::Inclusive(1.5),
    unit: "",
    words: "a profile-shift coefficient (a fraction of the normal module)",
    example: "0.0",
};
/// A diameter of a body's geometry, used for the derived masses only [m].
const DIAMETER: Kind = Kind::Number {
    lo: Bound::Inclusive(0.0),
    hi: Bound::Inclusive(10.0),
    unit: "m",
    words: "a diameter in metres",
    example: "0.09",
};
const MEMBER_INERTIA: Kind = closed(INERTIA, "a polar moment of inertia in kg·m²", "0.8");
const SHAFT: Kind = closed(
    TORSIONAL_STIFFNESS,
    "a torsional stiffness in N·m/rad",
    "3.0e6",
);

declare_table! {
    /// Planet or carrier journal bearing.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct JournalParams, paths JournalPaths {
        /// Journal diameter d [m].
        diameter: f64 => required(closed(LENGTH, "a journal diameter in metres", "0.080")),
        /// Bearing width B [m].
        width: f64 => required(closed(LENGTH, "a bearing width in metres", "0.060")),
        /// Dynamic viscosity of the oil μ [Pa·s].
        viscosity: f64 => required(closed(VISCOSITY, "a dynamic viscosity in Pa·s", "0.04")),
        /// Clearance-to-radius ratio ψ = c/R [-] (a fraction: 0.001 means 1 ‰).
        clearance_ratio: f64 => required(closed(
            CLEARANCE_RATIO,
            "a radial clearance over the journal radius, as a fraction",
            "0.001",
        )),
        /// Eccentricity ratio ε [-], used in `paper` mode.
        eccentricity: f64 => required(closed(ECCENTRICITY, "an eccentricity ratio", "0.37")),
        /// Paper mode (ε given) or self-consistent mode (ε from the static load).
        mode: BearingMode => required(Kind::Choice(&["paper", "self-consistent"])),
    }
}

// Masses and inertias of suns, planets and rings may be left out: they are then derived from
// the geometry (`model::derive`) before the file is read.

declare_table! {
    /// A sun: a central member floating on an isotropic radial spring.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct SunBody, paths SunPaths {
        /// Mass [kg] (derived from the geometry when the file leaves it out).
        mass: f64 => derived(BODY_MASS),
        /// Polar moment of inertia [kg·m²] (derived likewise).
        inertia: f64 => derived(BODY_INERTIA),
        /// Isotropic radial support stiffness [N/m].
        support_stiffness: f64 => required(SPRING),
        /// Bore [m], for the derived mass only (default: solid).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        bore: Option<f64> => optional(DIAMETER),
    }
}

declare_table! {
    /// A planet of a stage: mass and polar moment of inertia.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct PlanetBody, paths PlanetPaths {
        /// Mass [kg] (derived from the geometry when the file leaves it out).
        mass: f64 => derived(BODY_MASS),
        /// Polar moment of inertia [kg·m²] (derived likewise).
        inertia: f64 => derived(BODY_INERTIA),
        /// Bore [m], for the derived mass only (default: journal diameter + 10 mm).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        bore: Option<f64> => optional(DIAMETER),
    }
}

declare_table! {
    /// A ring gear: a central member floating on an isotropic radial spring.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct RingBody, paths RingPaths {
        /// Mass [kg] (derived from the geometry when the file leaves it out).
        mass: f64 => derived(BODY_MASS),
        /// Polar moment of inertia [kg·m²] (derived likewise).
        inertia: f64 => derived(BODY_INERTIA),
        /// Isotropic radial support stiffness [N/m].
        support_stiffness: f64 => required(SPRING),
        /// Outer diameter [m], for the derived mass only (default: 1.15 × pitch).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        outer_diameter: Option<f64> => optional(DIAMETER),
    }
}

declare_table! {
    /// One planetary stage (the differential stage or the encased star stage).
    #[derive(Debug, Clone, PartialEq)]
    pub struct StageParams, paths StagePaths {
        sun_teeth: u32 => required(TEETH),
        planet_teeth: u32 => required(TEETH),
        ring_teeth: u32 => required(TEETH),
        /// Number of planets (N for the differential stage, M for the encased stage), 1..=12.
        planets: u32 => required(Kind::Whole {
            min: 1,
            max: 12,
            words: "a whole number of planets",
            example: "3",
        }),
        /// Normal module m_n [m].
        normal_module: f64 => required(closed(MODULE, "a normal module in metres", "0.004")),
        /// Normal pressure angle α_n [deg].
        normal_pressure_angle_deg: f64 => required(Kind::Number {
            lo: Bound::Exclusive(5.0),
            hi: Bound::Exclusive(45.0),
            unit: "deg",
            words: "an angle in degrees",
            example: "20.0",
        }),
        /// Helix angle β [deg] (herringbone: one right and one left helix).
        helix_angle_deg: f64 => required(Kind::Number {
            lo: Bound::Inclusive(0.0),
            hi: Bound::Exclusive(45.0),
            unit: "deg",
            words: "an angle in degrees",
            example: "25.0",
        }),
        /// Face width of one helix B [m].
        face_width_per_helix: f64 => required(closed(
            LENGTH,
            "the face width of one helix in metres",
            "0.055",
        )),
        /// Pin-position errors of the planets [m], one per planet: tangential (counter-clockwise,
        /// the positive rotation sense) and radial (outward); absent: none. A pin displaced by e
        /// loads its planet through the bearing as K e, so the planets share the load unequally.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        pin_tangential_errors: Option<Vec<f64>> => optional(PIN_ERRORS),
        #[serde(default, skip_serializing_if = "Option::is_none")]
        pin_radial_errors: Option<Vec<f64>> => optional(PIN_ERRORS),
        /// Normal profile-shift coefficients x_s, x_p, x_r [-] (default 0: standard teeth, which
        /// need Z_r = Z_s + 2 Z_p; with shift the two working centre distances must agree).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        sun_profile_shift: Option<f64> => optional(PROFILE_SHIFT),
        #[serde(default, skip_serializing_if = "Option::is_none")]
        planet_profile_shift: Option<f64> => optional(PROFILE_SHIFT),
        #[serde(default, skip_serializing_if = "Option::is_none")]
        ring_profile_shift: Option<f64> => optional(PROFILE_SHIFT),
        /// Gap between the two helices [m], for the derived masses only (default 30 mm).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        helix_gap: Option<f64> => optional(Kind::Number {
            lo: Bound::Inclusive(0.0),
            hi: Bound::Inclusive(1.0),
            unit: "m",
            words: "the gap between the two helices in metres",
            example: "0.030",
        }),
        /// Apex stagger of the two helices [fraction of a base pitch], 0 = aligned.
        apex_stagger: f64 => required(Kind::Number {
            lo: Bound::Inclusive(0.0),
            hi: Bound::Exclusive(1.0),
            unit: "base pitches",
            words: "a fraction of a base pitch",
            example: "0.0",
        }),
        /// Mean normal-plane mesh stiffness of the sun–planet mesh, both helices [N/m] (left
        /// out: derived from the geometry, ISO 6336-1's c_gamma).
        sun_planet_stiffness: f64 => derived(closed(
            STIFFNESS,
            "a mean mesh stiffness in N/m",
            "2.06e9",
        )),
        /// Mean normal-plane mesh stiffness of the ring–planet mesh, both halves [N/m] (likewise).
        ring_planet_stiffness: f64 => derived(closed(
            STIFFNESS,
            "a mean mesh stiffness in N/m",
            "2.25e9",
        )),
        /// Transmission-error amplitude E on every mesh of the stage [m].
        error_amplitude: f64 => required(Kind::Number {
            lo: Bound::Inclusive(0.0),
            hi: Bound::Inclusive(MAX_ERROR_AMPLITUDE),
            unit: "m",
            words: "a transmission-error amplitude in metres",
            example: "1.0e-6",
        }),
        /// Phase φ0 of the transmission error [deg].
        error_phase_deg: f64 => required(Kind::Number {
            lo: Bound::Open,
            hi: Bound::Open,
            unit: "deg",
            words: "an angle in degrees",
            example: "0.0",
        }),
        /// Normal backlash j_bn of every mesh of the stage [m]: the free play between the coast
        /// flanks when the drive flanks touch (left out: ISO/TR 10064-2's recommended minimum
        /// for the stage's centre distance and module, `derive::default_backlash`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        backlash: Option<f64> => optional(Kind::Number {
            lo: Bound::Inclusive(MIN_BACKLASH),
            hi: Bound::Inclusive(MAX_BACKLASH),
            unit: "m",
            words: "a normal backlash in metres",
            example: "2.0e-4",
        }),
        /// Normal backlash of each sun–planet and ring–planet mesh [m], one per planet: a worn or
        /// out-of-tolerance mesh (absent: the stage's `backlash` for every mesh).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        sun_mesh_backlash: Option<Vec<f64>> => optional(MESH_BACKLASH),
        #[serde(default, skip_serializing_if = "Option::is_none")]
        ring_mesh_backlash: Option<Vec<f64>> => optional(MESH_BACKLASH),
        sun: SunBody => table(SunPaths),
        planet: PlanetBody => table(PlanetPaths),
        ring: RingBody => table(RingPaths),
        planet_bearing: JournalParams => table(JournalPaths),
    }
}

declare_table! {
    /// The output carrier H and its journal bearing (No. 15).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct CarrierParams, paths CarrierPaths {
        mass: f64 => required(closed(MASS, "a mass in kilograms", "80.0")),
        inertia: f64 => required(closed(INERTIA, "a polar moment of inertia in kg·m²", "2.0")),
        bearing: JournalParams => table(JournalPaths),
    }
}

declare_table! {
    /// A tooth coupling between floating members: tangential contact stiffness at a radius,
    /// κ = k_t·R².
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct ToothCoupling, paths ToothCouplingPaths {
        /// Tangential contact stiffness k_t [N/m].
        tangential_stiffness: f64 => required(closed(
            STIFFNESS,
            "a tangential contact stiffness in N/m",
            "2.0e9",
        )),
        /// Coupling pitch radius R [m].
        radius: f64 => required(closed(LENGTH, "a pitch radius in metres", "0.235")),
    }
}

declare_table! {
    /// Floating members and shafts between the stages (docs/model.md §1, §11.3).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct CouplingParams, paths CouplingPaths {
        /// Polar inertia of g1, f1, g2, f2 [kg·m²].
        g1_inertia: f64 => required(MEMBER_INERTIA),
        f1_inertia: f64 => required(MEMBER_INERTIA),
        g2_inertia: f64 => required(MEMBER_INERTIA),
        f2_inertia: f64 => required(MEMBER_INERTIA),
        r1_g1: ToothCoupling => table(ToothCouplingPaths),
        g1_f1: ToothCoupling => table(ToothCouplingPaths),
        r2_g2: ToothCoupling => table(ToothCouplingPaths),
        g2_f2: ToothCoupling => table(ToothCouplingPaths),
        /// Torsional stiffness of the shaft f1–s2 [N·m/rad].
        f1_s2_shaft_stiffness: f64 => required(SHAFT),
        /// Torsional stiffness of the sleeve f2–H [N·m/rad].
        f2_h_shaft_stiffness: f64 => required(SHAFT),
    }
}

declare_table! {
    /// Model-wide options.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct ModelOptions, paths ModelPaths {
        /// Mesh damping ratio ζ [-] (paper: 0.07).
        mesh_damping_ratio: f64 => required(DAMPING_RATIO),
        /// Damping ratio of springs, couplings and shafts ζ_s [-] (decision 5).
        support_damping_ratio: f64 => required(DAMPING_RATIO),
        /// Number of stiffness harmonics S per mesh (paper: 5).
        stiffness_harmonics: usize => required(Kind::Whole {
            min: 1,
            max: 50,
            words: "a whole number of harmonics",
            example: "5",
        }),
        /// Isotropic planet spring of the comparison model [N/m] (paper: 6e6).
        planet_spring_stiffness: f64 => required(SPRING),
        /// Isotropic carrier spring of the symmetry-check option [N/m].
        carrier_spring_stiffness: f64 => required(SPRING),
        /// Coriolis and centripetal terms of the carrier frame (docs/model.md §3.5).
        gyroscopic: bool => required(Kind::Flag),
        /// Journal speed below which the oil-film coefficients are held at their value there
        /// [rad/s].
        min_journal_speed: f64 => required(closed(
            JOURNAL_SPEED,
            "a journal speed in rad/s",
            "5.0",
        )),
        /// Upper bound of the eccentricity ratio in self-consistent mode [-].
        max_eccentricity: f64 => required(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Exclusive(1.0),
            unit: "",
            words: "an eccentricity ratio",
            example: "0.995",
        }),
        /// Planet support a simulation (the FMU's `planet_bearing_model` start value, `edgt
        /// simulate` without `--bearing`) starts from; optional, journal bearings by default.
        #[serde(default)]
        planet_support: PlanetSupport => defaulted(Kind::Choice(&["journal", "spring"])),
    }
}

declare_table! {
    /// The rated operating point of a design.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Rating, paths RatingPaths {
        /// Transmitted power [W] (1 MW when the section leaves it out).
        #[serde(default = "default_rated_power")]
        power: f64 => defaulted(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Inclusive(MAX_RATED_POWER),
            unit: "W",
            words: "a power in watts",
            example: "1.0e6",
        }),
        /// Input (sun s1) speed [r/min] (3000 when left out).
        #[serde(default = "default_rated_speed")]
        input_speed_rpm: f64 => defaulted(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Inclusive(MAX_RATED_SPEED_RPM),
            unit: "r/min",
            words: "an input speed in revolutions per minute",
            example: "3000.0",
        }),
    }
}

declare_table! {
    /// Allowable stress numbers of the gear material (ISO 6336-5), each optional.
    #[derive(Debug, Clone, Copy, PartialEq, Default)]
    pub struct Material, paths MaterialPaths {
        /// Allowable contact stress number σ_Hlim [Pa] (e.g. 1.5e9 for case-carburized steel).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        contact_stress_limit: Option<f64> => optional(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Inclusive(MAX_STRESS_LIMIT),
            unit: "Pa",
            words: "an allowable contact stress number sigma_Hlim in pascals",
            example: "1.5e9",
        }),
        /// Nominal bending stress number σ_Flim [Pa] (e.g. 5e8 for case-carburized steel).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        bending_stress_limit: Option<f64> => optional(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Inclusive(MAX_STRESS_LIMIT),
            unit: "Pa",
            words: "a nominal bending stress number sigma_Flim in pascals",
            example: "5.0e8",
        }),
    }
}

declare_table! {
    /// The gearbox's losses (docs/model.md §20): mesh friction (ISO/TR 14179-2: Ohlendorf's
    /// tooth loss factor, Schlenk's mean coefficient of friction), the planet- and carrier-bearing
    /// film friction, and an optional no-load loss, all acting on the dynamics.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Losses, paths LossesPaths {
        /// Losses act on the power flow (false: the lossless linear model of the paper).
        #[serde(default = "default_losses_enabled")]
        enabled: bool => defaulted(Kind::Flag),
        /// Dynamic viscosity of the oil at the tooth contacts [Pa·s] (default: the differential
        /// planet bearings' viscosity).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        oil_viscosity: Option<f64> => optional(closed(VISCOSITY, "a dynamic viscosity in Pa·s", "0.04")),
        /// Arithmetic mean roughness of the flanks Ra = (Ra1 + Ra2)/2 [m] (0.5 µm: ground teeth).
        #[serde(default = "default_flank_roughness")]
        flank_roughness: f64 => defaulted(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Inclusive(1.0e-5),
            unit: "m",
            words: "a mean flank roughness Ra in metres",
            example: "5.0e-7",
        }),
        /// Lubricant factor X_L of Schlenk's coefficient of friction [-] (1.0: mineral oil).
        #[serde(default = "default_lubricant_factor")]
        lubricant_factor: f64 => defaulted(Kind::Number {
            lo: Bound::Exclusive(0.0),
            hi: Bound::Inclusive(2.0),
            unit: "",
            words: "a lubricant factor X_L (1.0 mineral oil, about 0.8 polyalphaolefin)",
            example: "1.0",
        }),
        /// No-load (churning, windage) loss at the rated input speed [W], growing with the
        /// square of the speed (0: none).
        #[serde(default)]
        no_load_power: f64 => defaulted(Kind::Number {
            lo: Bound::Inclusive(0.0),
            hi: Bound::Inclusive(MAX_RATED_POWER),
            unit: "W",
            words: "a no-load power loss at the rated speed in watts",
            example: "2.0e3",
        }),
    }
}

declare_table! {
    /// The whole gearbox parameter set.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Gearbox, paths GearboxPaths {
        /// Design name (letters, digits, '-', '_'): the FMU's model name and identifier
        /// `EncasedDifferentialGearbox_<name>`; absent for the reference gearbox.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String> => optional(Kind::Name),
        /// Rated operating point: the default of the command line, the studies and the FMU's
        /// start values; absent: 1 MW at 3000 r/min.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rating: Option<Rating> => optional_table(Rating, RatingPaths),
        /// Allowable stresses of the gear material: with them `steady` reports safety factors.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        material: Option<Material> => optional_table(Material, MaterialPaths),
        /// Losses acting on the power flow; absent: every loss with its default.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        losses: Option<Losses> => optional_table(Losses, LossesPaths),
        model: ModelOptions => table(ModelPaths),
        differential: StageParams => table(StagePaths),
        encased: StageParams => table(StagePaths),
        carrier: CarrierParams => table(CarrierPaths),
        couplings: CouplingParams => table(CouplingPaths),
    }
    not declared {
        /// Masses, inertias and mesh stiffnesses the file left out, derived from the geometry
        /// (in the fields above).
        #[serde(skip)]
        derived: Vec<Derived>,
    }
}

/// A value the model computed instead of reading it from the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Derived {
    /// Dotted path of the field, e.g. "differential.planet.mass".
    pub path: String,
    pub value: f64,
    pub unit: &'static str,
    /// How it was obtained, in words with the numbers used.
    pub source: String,
}

impl Gearbox {
    /// The typed path of every field, e.g. `Gearbox::PATHS.differential.error_amplitude`.
    pub const PATHS: GearboxPaths = GearboxPaths::at(FieldPath::ROOT);

    /// The model identifier of the FMU of this design: `EncasedDifferentialGearbox` for an
    /// unnamed design, `EncasedDifferentialGearbox_<name>` ('-' as '_') otherwise.
    pub fn model_identifier(&self) -> String {
        match &self.name {
            None => IDENTIFIER_BASE.to_string(),
            Some(n) => format!("{IDENTIFIER_BASE}_{}", n.replace('-', "_")),
        }
    }

    /// The rated operating point (1 MW at 3000 r/min when the file has no `[rating]`).
    pub fn rating(&self) -> Rating {
        self.rating.unwrap_or_default()
    }

    /// The loss data (every default when the file has no `[losses]`).
    pub fn losses(&self) -> Losses {
        self.losses.unwrap_or_default()
    }

    /// Dynamic viscosity of the oil at the tooth contacts [Pa·s].
    pub fn mesh_oil_viscosity(&self) -> f64 {
        self.losses()
            .oil_viscosity
            .unwrap_or(self.differential.planet_bearing.viscosity)
    }
}

impl ToothCoupling {
    /// Torsional stiffness κ = k_t·R² [N·m/rad].
    pub fn torsional_stiffness(&self) -> f64 {
        self.tangential_stiffness * self.radius * self.radius
    }
}

fn default_losses_enabled() -> bool {
    true
}

fn default_flank_roughness() -> f64 {
    Losses::default().flank_roughness
}

fn default_lubricant_factor() -> f64 {
    Losses::default().lubricant_factor
}

impl Default for Losses {
    /// Every loss on, ground teeth in mineral oil, no no-load loss.
    fn default() -> Losses {
        Losses {
            enabled: true,
            oil_viscosity: None,
            flank_roughness: 5.0e-7,
            lubricant_factor: 1.0,
            no_load_power: 0.0,
        }
    }
}

fn default_rated_power() -> f64 {
    Rating::default().power
}

fn default_rated_speed() -> f64 {
    Rating::default().input_speed_rpm
}

impl Default for Rating {
    /// The reference gearbox's rating: 1 MW at 3000 r/min.
    fn default() -> Rating {
        Rating {
            power: 1.0e6,
            input_speed_rpm: 3000.0,
        }
    }
}

/// Largest rated output torque [N·m] (the FMU's torque inputs are bounded there).
pub const MAX_RATED_TORQUE: f64 = 1e9;

/// Prefix of every gearbox FMU's model identifier.
pub const IDENTIFIER_BASE: &str = "EncasedDifferentialGearbox";

impl StageParams {
    /// Pin-position error (radial, tangential) of planet i [m] (0 where the file gives none).
    pub fn pin_error(&self, i: usize) -> (f64, f64) {
        let at = |v: &Option<Vec<f64>>| v.as_ref().and_then(|v| v.get(i).copied()).unwrap_or(0.0);
        (at(&self.pin_radial_errors), at(&self.pin_tangential_errors))
    }

    /// The stage's involute helical geometry (one helix of the herringbone), angles in radians.
    pub fn helical(&self) -> super::mesh_stiffness::HelicalGeometry {
        super::mesh_stiffness::HelicalGeometry {
            normal_module: self.normal_module,
            normal_pressure_angle: self.normal_pressure_angle_deg.to_radians(),
            helix_angle: self.helix_angle_deg.to_radians(),
            face_width: self.face_width_per_helix,
        }
    }

    /// Normal backlash of every mesh [m]: the file's, or ISO/TR 10064-2's recommended minimum
    /// at the centre distance `centre_distance` [m] (`derive::default_backlash`).
    pub fn normal_backlash(&self, centre_distance: f64) -> f64 {
        self.backlash
            .unwrap_or_else(|| super::derive::default_backlash(centre_distance, self.normal_module))
    }

    /// Normal backlash of the sun mesh (`ring` false) or the ring mesh of planet i [m]: its
    /// per-mesh value, or the stage's.
    pub fn mesh_backlash(&self, ring: bool, i: usize, centre_distance: f64) -> f64 {
        let list = if ring {
            &self.ring_mesh_backlash
        } else {
            &self.sun_mesh_backlash
        };
        list.as_ref()
            .and_then(|v| v.get(i).copied())
            .unwrap_or_else(|| self.normal_backlash(centre_distance))
    }

    /// Profile-shift coefficients [x_s, x_p, x_r] (0 where the file gives none).
    pub fn profile_shifts(&self) -> [f64; 3] {
        [
            self.sun_profile_shift,
            self.planet_profile_shift,
            self.ring_profile_shift,
        ]
        .map(|x| x.unwrap_or(0.0))
    }

    /// The working centre distances of the sun–planet and the ring–planet pair [m] and the ring
    /// shift that would make the second equal to the first (None when a working pressure
    /// angle does not exist).
    pub fn working_centre_distances(&self) -> Option<(f64, f64, f64)> {
        let [x_s, x_p, x_r] = self.profile_shifts();
        let g = self.helical();
        let alpha_t = g.transverse_pressure_angle();
        let a_sp = (g.pitch_radius(self.sun_teeth) + g.pitch_radius(self.planet_teeth))
            * (alpha_t.cos()
                / g.working_pressure_angle(
                    x_s + x_p,
                    f64::from(self.sun_teeth + self.planet_teeth),
                )
                .cos());
        let dz = f64::from(self.ring_teeth.checked_sub(self.planet_teeth)?);
        let r_diff = g.pitch_radius(self.ring_teeth) - g.pitch_radius(self.planet_teeth);
        let a_rp = r_diff * (alpha_t.cos() / g.working_pressure_angle(x_r - x_p, dz).cos());
        // cos α_w = r_diff cos α_t / a_sp gives the ring shift of a coaxial train.
        let alpha_w = (r_diff * alpha_t.cos() / a_sp).acos();
        let x_r_coaxial = x_p
            + (alpha_w.tan() - alpha_w - (alpha_t.tan() - alpha_t)) * dz
                / (2.0 * g.normal_pressure_angle.tan());
        (a_sp.is_finite() && a_rp.is_finite()).then_some((a_sp, a_rp, x_r_coaxial))
    }

    /// Smallest radial clearance between a tip and the opposite root over the stage's two pairs
    /// [m] (0.25 m_n for standard teeth): sun tip / planet root and planet tip / sun root at the
    /// sun–planet working centre distance, ring tip / planet root and planet tip / ring root at
    /// the planet centres. Roots r ∓ (1.25 ∓ x) m_n.
    pub fn tip_clearance(&self) -> Option<f64> {
        let (a, _, _) = self.working_centre_distances()?;
        let m = self.normal_module;
        let m_t = m / self.helix_angle_deg.to_radians().cos();
        let [x_s, x_p, x_r] = self.profile_shifts();
        let r = |z: u32| 0.5 * f64::from(z) * m_t;
        let (rs, rp, rr) = (r(self.sun_teeth), r(self.planet_teeth), r(self.ring_teeth));
        let (tip_s, tip_p, tip_r) = (
            rs + (1.0 + x_s) * m,
            rp + (1.0 + x_p) * m,
            rr - (1.0 - x_r) * m,
        );
        let (root_s, root_p, root_r) = (
            rs - (1.25 - x_s) * m,
            rp - (1.25 - x_p) * m,
            rr + (1.25 + x_r) * m,
        );
        Some(
            [
                a - tip_s - root_p,
                a - tip_p - root_s,
                tip_r - (a + root_p),
                root_r - (a + tip_p),
            ]
            .into_iter()
            .fold(f64::INFINITY, f64::min),
        )
    }
}

/// The reference parameter file, shipped as `gearboxes/reference.toml`.
pub const REFERENCE_TOML: &str = include_str!("../../gearboxes/reference.toml");
