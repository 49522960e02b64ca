//! The rating of one external gear pair (`edgt rate --pair FILE`): the same ISO 6336-2:2019
//! and 6336-3:2019 method B factors as the planetary meshes, from a small TOML file that gives
//! both gears, the basic racks, the load, optional load factors K and material allowables.
//! SI units (m, N·m, Pa); angles in degrees, in fields ending in `_deg`.

use super::contact::{PairSection, contact_factors, elasticity_factor};
use super::root::{ExternalGear, RootConditions, RootFactors, rim_factor, root_factors};
use super::{BASIC_RACK_DEDENDUM, BASIC_RACK_ROOT_RADIUS, TEST_GEAR_STRESS_CORRECTION};
use super::{ContactFactors, STEEL_E, STEEL_NU};
use crate::model::mesh_stiffness::{inverse_involute, involute};
use crate::model::params::{ParamError, Problems};
use crate::model::schema::{
    self, Bound, Field, Kind, Locator, Problem, number, number_field, opt, req,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::Path;

/// A pair file, as read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub title: Option<String>,
    pub pair: PairData,
    pub pinion: GearData,
    pub wheel: GearData,
    pub load: LoadData,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairData {
    /// Normal module m_n [m], normal pressure angle α_n and helix angle β [deg].
    pub normal_module: f64,
    pub normal_pressure_angle_deg: f64,
    pub helix_angle_deg: f64,
    /// Working centre distance a_w [m]; from the profile shifts when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centre_distance: Option<f64>,
    /// ISO 1328-1 tolerance class of the pair (for Y_DT); Y_DT = 1 when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance_class: Option<u32>,
    /// Double helical (herringbone): the gears' face widths are per helix; the overlap ratio is
    /// a helix's, the stresses carry both helices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub double_helical: Option<bool>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearData {
    pub teeth: u32,
    /// Nominal profile-shift coefficient x.
    pub profile_shift: f64,
    /// Generating profile shift x_E (x less the tooth-thickness allowance); x when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub generating_profile_shift: Option<f64>,
    /// Tip diameter d_a [m]; d + 2 m_n (1 + x) when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_diameter: Option<f64>,
    /// Face width b [m] (of one helix for a double-helical pair).
    pub face_width: f64,
    /// Basic rack of the cutter in normal modules: dedendum h_fP, root radius ρ_fP and
    /// protuberance residual s_pr (ISO 53 profile A, 1.25 / 0.38 / 0, when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rack_dedendum: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rack_root_radius: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rack_protuberance: Option<f64>,
    /// Rim thickness under the root s_R [m]; a solid gear (Y_B = 1) when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rim_thickness: Option<f64>,
    /// Young's modulus [Pa] and Poisson's ratio (steel, 206 GPa and 0.3, when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<GearMaterial>,
}

/// Allowable stress numbers and the factors of the permissible stresses (each 1 when absent:
/// the endurance of the reference test gear).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearMaterial {
    /// σ_Hlim and σ_Flim [Pa].
    pub contact_stress_limit: Option<f64>,
    pub bending_stress_limit: Option<f64>,
    /// Z_NT, Z_L, Z_v, Z_R, Z_W, Z_X of σ_HP = σ_Hlim Z_NT Z_L Z_v Z_R Z_W Z_X.
    pub contact_life_factor: Option<f64>,
    pub lubricant_factor: Option<f64>,
    pub velocity_factor: Option<f64>,
    pub roughness_factor: Option<f64>,
    pub work_hardening_factor: Option<f64>,
    pub contact_size_factor: Option<f64>,
    /// Y_NT, Y_δrelT, Y_RrelT, Y_X and the mean-stress factor Y_M of
    /// σ_FP = σ_Flim Y_ST Y_NT Y_δrelT Y_RrelT Y_X Y_M (Y_ST = 2).
    pub root_life_factor: Option<f64>,
    pub notch_sensitivity_factor: Option<f64>,
    pub surface_factor: Option<f64>,
    pub root_size_factor: Option<f64>,
    pub mean_stress_factor: Option<f64>,
}

impl GearMaterial {
    /// The product of the permissible contact stress's factors.
    fn contact_factors(&self) -> f64 {
        [
            self.contact_life_factor,
            self.lubricant_factor,
            self.velocity_factor,
            self.roughness_factor,
            self.work_hardening_factor,
            self.contact_size_factor,
        ]
        .iter()
        .map(|f| f.unwrap_or(1.0))
        .product()
    }

    /// The product of the permissible root stress's factors (Y_ST included).
    fn root_factors(&self) -> f64 {
        TEST_GEAR_STRESS_CORRECTION
            * [
                self.root_life_factor,
                self.notch_sensitivity_factor,
                self.surface_factor,
                self.root_size_factor,
                self.mean_stress_factor,
            ]
            .iter()
            .map(|f| f.unwrap_or(1.0))
            .product::<f64>()
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadData {
    /// Pinion torque T_1 [N·m] and speed n_1 [r/min].
    pub torque: f64,
    pub speed_rpm: f64,
    /// K_A, K_γ, K_v, K_Hβ, K_Fβ, K_Hα, K_Fα (1 when absent).
    pub application_factor: Option<f64>,
    pub load_sharing_factor: Option<f64>,
    pub dynamic_factor: Option<f64>,
    pub face_load_factor_contact: Option<f64>,
    pub face_load_factor_root: Option<f64>,
    pub transverse_load_factor_contact: Option<f64>,
    pub transverse_load_factor_root: Option<f64>,
}

impl LoadData {
    /// K_A K_γ K_v, common to both stresses.
    fn common(&self) -> f64 {
        [
            self.application_factor,
            self.load_sharing_factor,
            self.dynamic_factor,
        ]
        .iter()
        .map(|f| f.unwrap_or(1.0))
        .product()
    }

    fn contact(&self) -> f64 {
        self.common()
            * self.face_load_factor_contact.unwrap_or(1.0)
            * self.transverse_load_factor_contact.unwrap_or(1.0)
    }

    fn root(&self) -> f64 {
        self.common()
            * self.face_load_factor_root.unwrap_or(1.0)
            * self.transverse_load_factor_root.unwrap_or(1.0)
    }
}

const FACTOR: Kind = number_field(
    Bound::Exclusive(0.0),
    Bound::Inclusive(10.0),
    "",
    "a factor",
    "1.0",
);
const DIAMETER: Kind = number_field(
    Bound::Exclusive(0.0),
    Bound::Inclusive(20.0),
    "m",
    "a diameter in metres",
    "0.15966",
);
const STRESS: Kind = number_field(
    Bound::Exclusive(0.0),
    Bound::Inclusive(crate::model::params::MAX_STRESS_LIMIT),
    "Pa",
    "a stress number in pascals",
    "1.5e9",
);
const SHIFT: Kind = number_field(
    Bound::Inclusive(-1.0),
    Bound::Inclusive(1.5),
    "",
    "a profile-shift coefficient (a fraction of the normal module)",
    "0.145",
);

const MATERIAL: &[Field] = &[
    opt("contact_stress_limit", STRESS),
    opt("bending_stress_limit", STRESS),
    opt("contact_life_factor", FACTOR),
    opt("lubricant_factor", FACTOR),
    opt("velocity_factor", FACTOR),
    opt("roughness_factor", FACTOR),
    opt("work_hardening_factor", FACTOR),
    opt("contact_size_factor", FACTOR),
    opt("root_life_factor", FACTOR),
    opt("notch_sensitivity_factor", FACTOR),
    opt("surface_factor", FACTOR),
    opt("root_size_factor", FACTOR),
    opt("mean_stress_factor", FACTOR),
];

const GEAR: &[Field] = &[
    req(
        "teeth",
        Kind::Whole {
            min: 5,
            max: 1000,
            words: "a whole number of teeth",
            example: "17",
        },
    ),
    req("profile_shift", SHIFT),
    opt("generating_profile_shift", SHIFT),
    opt("tip_diameter", DIAMETER),
    req(
        "face_width",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(5.0),
            "m",
            "a face width in metres",
            "0.100",
        ),
    ),
    opt(
        "rack_dedendum",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(3.0),
            "normal modules",
            "a basic-rack dedendum in normal modules",
            "1.25",
        ),
    ),
    opt(
        "rack_root_radius",
        number_field(
            Bound::Inclusive(0.0),
            Bound::Inclusive(1.0),
            "normal modules",
            "a basic-rack root radius in normal modules",
            "0.38",
        ),
    ),
    opt(
        "rack_protuberance",
        number_field(
            Bound::Inclusive(0.0),
            Bound::Inclusive(0.5),
            "normal modules",
            "a protuberance residual pr − q in normal modules",
            "0.0",
        ),
    ),
    opt(
        "rim_thickness",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(10.0),
            "m",
            "a rim thickness under the root in metres",
            "0.02",
        ),
    ),
    opt(
        "youngs_modulus",
        number_field(
            Bound::Exclusive(1e9),
            Bound::Inclusive(1e12),
            "Pa",
            "a Young's modulus in pascals",
            "206e9",
        ),
    ),
    opt(
        "poisson_ratio",
        number_field(
            Bound::Inclusive(0.0),
            Bound::Exclusive(0.5),
            "",
            "a Poisson's ratio",
            "0.3",
        ),
    ),
    opt("material", Kind::Table(MATERIAL)),
];

const PAIR: &[Field] = &[
    req(
        "normal_module",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(0.2),
            "m",
            "a normal module in metres",
            "0.008",
        ),
    ),
    req(
        "normal_pressure_angle_deg",
        number_field(
            Bound::Exclusive(5.0),
            Bound::Exclusive(45.0),
            "deg",
            "an angle in degrees",
            "20.0",
        ),
    ),
    req(
        "helix_angle_deg",
        number_field(
            Bound::Inclusive(0.0),
            Bound::Exclusive(45.0),
            "deg",
            "an angle in degrees",
            "15.8",
        ),
    ),
    opt(
        "centre_distance",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(20.0),
            "m",
            "a working centre distance in metres",
            "0.500",
        ),
    ),
    opt(
        "tolerance_class",
        Kind::Whole {
            min: 1,
            max: 11,
            words: "an ISO 1328-1 tolerance class",
            example: "5",
        },
    ),
    opt("double_helical", Kind::Flag),
];

const LOAD: &[Field] = &[
    req(
        "torque",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(1e9),
            "N·m",
            "the pinion torque in N·m",
            "9000.0",
        ),
    ),
    req(
        "speed_rpm",
        number_field(
            Bound::Exclusive(0.0),
            Bound::Inclusive(1e6),
            "r/min",
            "the pinion speed in revolutions per minute",
            "360.0",
        ),
    ),
    opt("application_factor", FACTOR),
    opt("load_sharing_factor", FACTOR),
    opt("dynamic_factor", FACTOR),
    opt("face_load_factor_contact", FACTOR),
    opt("face_load_factor_root", FACTOR),
    opt("transverse_load_factor_contact", FACTOR),
    opt("transverse_load_factor_root", FACTOR),
];

const FILE: &[Field] = &[
    opt("title", Kind::Text),
    req("pair", Kind::Table(PAIR)),
    req("pinion", Kind::Table(GEAR)),
    req("wheel", Kind::Table(GEAR)),
    req("load", Kind::Table(LOAD)),
];

/// The rating of one gear of the pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearRating {
    pub root: RootFactors,
    /// σ_F0 and σ_F [Pa].
    pub root_stress_nominal: f64,
    pub root_stress: f64,
    /// σ_H with this gear's single-pair factor (Z_B pinion, Z_D wheel) [Pa].
    pub contact_stress: f64,
    /// S_H = σ_HP/σ_H and S_F = σ_FP/σ_F when the material gives the limits.
    pub contact_safety_factor: Option<f64>,
    pub root_safety_factor: Option<f64>,
}

/// The rating of a pair.
#[derive(Debug, Clone, PartialEq)]
pub struct PairRating {
    pub section: PairSection,
    /// Reference diameters d_1, d_2 [m].
    pub reference_diameters: [f64; 2],
    /// ε_αn = ε_α / cos²β_b.
    pub virtual_contact_ratio: f64,
    /// F_t = 2 T_1 / d_1 [N] and the pitch-line velocity [m/s].
    pub tangential_force: f64,
    pub pitch_line_velocity: f64,
    pub contact: ContactFactors,
    /// σ_H0 [Pa].
    pub contact_stress_nominal: f64,
    pub gears: [GearRating; 2],
    pub notes: Vec<String>,
}

impl PairSpec {
    /// Parses and checks a pair file: every field (type, range, unknown and missing keys),
    /// then the geometry; every problem at once, in file order, with its line.
    pub fn from_toml_str(text: &str) -> Result<PairSpec, ParamError> {
        let tree: toml::Value =
            toml::from_str(text).map_err(|e| ParamError::Parse(e.to_string()))?;
        let at = Locator::of_text(text);
        let mut problems = vec![];
        schema::check(&tree, FILE, "", &at, &mut problems);
        if problems.is_empty() {
            let spec: PairSpec = tree
                .try_into()
                .map_err(|e: toml::de::Error| ParamError::Parse(e.to_string()))?;
            problems = spec.geometry_problems(&at);
            if problems.is_empty() {
                return Ok(spec);
            }
        }
        problems.sort_by_key(|p| p.origin);
        Err(ParamError::Invalid(Problems(problems)))
    }

    pub fn load(path: &Path) -> Result<PairSpec, ParamError> {
        if let Ok(m) = std::fs::metadata(path)
            && !m.is_file()
        {
            return Err(ParamError::Io {
                path: path.display().to_string(),
                reason: "not a regular file".into(),
            });
        }
        let text = std::fs::read_to_string(path).map_err(|e| ParamError::Io {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::from_toml_str(&text)
    }

    /// Helices carrying the load: 2 for a double-helical pair.
    fn helices(&self) -> f64 {
        if self.pair.double_helical == Some(true) {
            2.0
        } else {
            1.0
        }
    }

    fn helix(&self) -> f64 {
        self.pair.helix_angle_deg.to_radians()
    }

    fn normal_pressure_angle(&self) -> f64 {
        self.pair.normal_pressure_angle_deg.to_radians()
    }

    fn transverse_pressure_angle(&self) -> f64 {
        (self.normal_pressure_angle().tan() / self.helix().cos()).atan()
    }

    fn reference_diameter(&self, g: &GearData) -> f64 {
        f64::from(g.teeth) * self.pair.normal_module / self.helix().cos()
    }

    fn tip_diameter(&self, g: &GearData) -> f64 {
        g.tip_diameter.unwrap_or_else(|| {
            self.reference_diameter(g) + 2.0 * self.pair.normal_module * (1.0 + g.profile_shift)
        })
    }

    fn base_diameter(&self, g: &GearData) -> f64 {
        self.reference_diameter(g) * self.transverse_pressure_angle().cos()
    }

    fn root_diameter(&self, g: &GearData) -> f64 {
        let x_e = g.generating_profile_shift.unwrap_or(g.profile_shift);
        self.reference_diameter(g)
            - 2.0 * self.pair.normal_module * (g.rack_dedendum.unwrap_or(BASIC_RACK_DEDENDUM) - x_e)
    }

    /// α_wt and a_w: from the given centre distance, else from the shifts (ISO 21771).
    fn working(&self) -> (f64, f64) {
        let alpha_t = self.transverse_pressure_angle();
        let a0 =
            0.5 * (self.reference_diameter(&self.pinion) + self.reference_diameter(&self.wheel));
        match self.pair.centre_distance {
            Some(a) => ((a0 * alpha_t.cos() / a).acos(), a),
            None => {
                let sum_x = self.pinion.profile_shift + self.wheel.profile_shift;
                let sum_z = f64::from(self.pinion.teeth + self.wheel.teeth);
                let alpha_w = inverse_involute(
                    involute(alpha_t) + 2.0 * self.normal_pressure_angle().tan() * sum_x / sum_z,
                );
                (alpha_w, a0 * alpha_t.cos() / alpha_w.cos())
            }
        }
    }

    fn geometry_problems(&self, at: &Locator) -> Vec<Problem> {
        let mut out = vec![];
        if self.pinion.teeth > self.wheel.teeth {
            out.push(at.problem(
                "pinion.teeth",
                format!(
                    "pinion.teeth = {} is more than wheel.teeth = {}: the pinion is the smaller gear; swap [pinion] and [wheel]",
                    self.pinion.teeth, self.wheel.teeth
                ),
            ));
            return out;
        }
        for (name, g) in [("pinion", &self.pinion), ("wheel", &self.wheel)] {
            let (da, db, df) = (
                self.tip_diameter(g),
                self.base_diameter(g),
                self.root_diameter(g),
            );
            if !(da > db && da > df) {
                out.push(at.problem(
                    &format!("{name}.tip_diameter"),
                    format!(
                        "{name}.tip_diameter = {} m is outside the allowed range: above the base diameter {} m and the root diameter {} m",
                        number(da),
                        number(db),
                        number(df)
                    ),
                ));
            }
        }
        let alpha_t = self.transverse_pressure_angle();
        let a0 =
            0.5 * (self.reference_diameter(&self.pinion) + self.reference_diameter(&self.wheel));
        if let Some(a) = self.pair.centre_distance {
            let cos_w = a0 * alpha_t.cos() / a;
            if !(cos_w > 0.0 && cos_w < 1.0) || (cos_w.acos() < 1e-3) {
                out.push(at.problem(
                    "pair.centre_distance",
                    format!(
                        "pair.centre_distance = {} m is outside the allowed range: above the base-circle sum {} m, \
                         with a working pressure angle above 0",
                        number(a),
                        number(a0 * alpha_t.cos())
                    ),
                ));
            }
        }
        if out.is_empty() {
            out.extend(self.tooth_problems(at));
        }
        if out.is_empty() {
            let (alpha_w, _) = self.working();
            if !(alpha_w.is_finite() && alpha_w > 0.0) {
                out.push(at.problem(
                    "pinion.profile_shift",
                    "pinion.profile_shift + wheel.profile_shift gives no working pressure angle above 0: give pair.centre_distance or other shifts".into(),
                ));
            } else {
                let s = self.section();
                if !(s.contact_ratio >= 1.0) {
                    out.push(at.problem(
                        "pair",
                        format!(
                            "the transverse contact ratio is {:.3}, below 1: the teeth lose contact; check the tip diameters and the centre distance",
                            s.contact_ratio
                        ),
                    ));
                }
            }
        }
        out
    }

    /// Teeth that the rating does not cover: undercut by the generating rack (ISO 6336-3's
    /// method B assumes the fillet of an uncut root), pointed at the tip, or meshing inside the
    /// mate's base circle (involute interference).
    fn tooth_problems(&self, at: &Locator) -> Vec<Problem> {
        let mut out = vec![];
        let m = self.pair.normal_module;
        let an = self.normal_pressure_angle();
        let alpha_t = self.transverse_pressure_angle();
        let gears = [("pinion", &self.pinion), ("wheel", &self.wheel)];
        for (name, g) in gears {
            let x_e = g.generating_profile_shift.unwrap_or(g.profile_shift);
            let h_fp = g.rack_dedendum.unwrap_or(BASIC_RACK_DEDENDUM);
            let rho_fp = g.rack_root_radius.unwrap_or(BASIC_RACK_ROOT_RADIUS);
            // The rack's straight flank ends (h_fP − ρ_fP (1 − sin α_n)) m_n − x m_n below the
            // pitch line; the gear's base tangent point lies r sin²α_t below it.
            let r = 0.5 * self.reference_diameter(g);
            let x_min = h_fp - rho_fp * (1.0 - an.sin()) - r * alpha_t.sin().powi(2) / m;
            if x_e < x_min - 1e-12 {
                out.push(at.problem(
                    &format!("{name}.profile_shift"),
                    format!(
                        "{name}: the generating rack undercuts the teeth (generating shift {} below the {:.4} \
                         that {} teeth and this rack need): ISO 6336-3's method B does not rate an undercut \
                         root; give a larger profile shift or more teeth",
                        number(x_e),
                        x_min,
                        g.teeth
                    ),
                ));
            }
            let (ra, rb) = (0.5 * self.tip_diameter(g), 0.5 * self.base_diameter(g));
            let alpha_a = (rb / ra).acos();
            let s_t = m / self.helix().cos() * (PI / 2.0 + 2.0 * x_e * an.tan());
            let tip_thickness =
                2.0 * ra * (s_t / (2.0 * r) + involute(alpha_t) - involute(alpha_a));
            if !(tip_thickness > 0.0) {
                out.push(at.problem(
                    &format!("{name}.tip_diameter"),
                    format!(
                        "{name}: the teeth come to a point below the tip diameter {} m: give a smaller tip \
                         diameter or profile shift",
                        number(2.0 * ra)
                    ),
                ));
            }
        }
        if out.is_empty() {
            let (alpha_w, a) = self.working();
            let t1t2 = a * alpha_w.sin();
            for (k, (name, _)) in gears.iter().enumerate() {
                let (mate, g) = gears[1 - k];
                let (ra, rb) = (0.5 * self.tip_diameter(g), 0.5 * self.base_diameter(g));
                if (ra * ra - rb * rb).sqrt() >= t1t2 {
                    out.push(at.problem(
                        &format!("{mate}.tip_diameter"),
                        format!(
                            "the {mate}'s tip reaches inside the {name}'s base circle (involute interference): \
                             give a smaller {mate} tip diameter, other profile shifts or another centre distance"
                        ),
                    ));
                }
            }
        }
        out
    }

    /// The pair's transverse section.
    pub fn section(&self) -> PairSection {
        let m = self.pair.normal_module;
        let beta = self.helix();
        let alpha_t = self.transverse_pressure_angle();
        let (alpha_w, a) = self.working();
        let tips = [
            0.5 * self.tip_diameter(&self.pinion),
            0.5 * self.tip_diameter(&self.wheel),
        ];
        let bases = [
            0.5 * self.base_diameter(&self.pinion),
            0.5 * self.base_diameter(&self.wheel),
        ];
        let base_pitch = PI * m / beta.cos() * alpha_t.cos();
        let path = (tips[0].powi(2) - bases[0].powi(2)).sqrt()
            + (tips[1].powi(2) - bases[1].powi(2)).sqrt()
            - a * alpha_w.sin();
        let b = self.pinion.face_width.min(self.wheel.face_width);
        PairSection {
            transverse_pressure_angle: alpha_t,
            working_pressure_angle: alpha_w,
            helix_angle: beta,
            base_helix_angle: (beta.tan() * alpha_t.cos()).atan(),
            contact_ratio: path / base_pitch,
            overlap_ratio: b * beta.sin() / (PI * m),
            tip_radii: tips,
            base_radii: bases,
            centre_distance: a,
            base_pitch,
            teeth: [self.pinion.teeth, self.wheel.teeth].map(f64::from),
            internal: false,
        }
    }

    /// The rating: both stresses of both gears and, with allowables, the safety factors.
    pub fn rate(&self) -> PairRating {
        let section = self.section();
        let m = self.pair.normal_module;
        let d = [
            self.reference_diameter(&self.pinion),
            self.reference_diameter(&self.wheel),
        ];
        let elastic = |g: &GearData| {
            (
                g.youngs_modulus.unwrap_or(STEEL_E),
                g.poisson_ratio.unwrap_or(STEEL_NU),
            )
        };
        let ((e1, nu1), (e2, nu2)) = (elastic(&self.pinion), elastic(&self.wheel));
        let b_contact = self.helices() * self.pinion.face_width.min(self.wheel.face_width);
        let contact = contact_factors(
            &section,
            b_contact,
            d[0],
            elasticity_factor(e1, nu1, e2, nu2),
        );
        let ft = 2.0 * self.load.torque / d[0];
        let sigma_h0 = contact.nominal_coefficient * ft.sqrt();
        let eps_an = section.contact_ratio / section.base_helix_angle.cos().powi(2);
        let mut notes = vec![];
        let gears = [(&self.pinion, "pinion", 0), (&self.wheel, "wheel", 1)].map(|(g, name, i)| {
            // ISO 6336-3: the wider gear counts at most m_n beyond the narrower on each side.
            let b = self.helices() * g.face_width.min(b_contact / self.helices() + 2.0 * m);
            let height = 0.5 * (self.tip_diameter(g) - self.root_diameter(g));
            let rim = match g.rim_thickness {
                None => 1.0,
                Some(s_r) => rim_factor(s_r, height).unwrap_or_else(|| {
                    notes.push(format!(
                        "{name}.rim_thickness = {} m is at most half the tooth height {} m: ISO 6336-3:2019 §9.3 \
                         does not rate so thin a rim; Y_B is taken at s_R/h_t = 0.5",
                        number(s_r),
                        number(height)
                    ));
                    1.6 * (2.242f64 / 0.5).ln()
                }),
            };
            let gear = ExternalGear {
                teeth: f64::from(g.teeth),
                profile_shift: g.generating_profile_shift.unwrap_or(g.profile_shift),
                normal_module: m,
                normal_pressure_angle: self.normal_pressure_angle(),
                helix_angle: self.helix(),
                tip_diameter: self.tip_diameter(g),
                rack_dedendum: g.rack_dedendum.unwrap_or(BASIC_RACK_DEDENDUM),
                rack_root_radius: g.rack_root_radius.unwrap_or(BASIC_RACK_ROOT_RADIUS),
                rack_protuberance: g.rack_protuberance.unwrap_or(0.0),
            };
            let root = root_factors(
                &gear,
                &RootConditions {
                    contact_ratio: section.contact_ratio,
                    overlap_ratio: section.overlap_ratio,
                    face_width: b,
                    rim,
                    tolerance_class: self.pair.tolerance_class,
                },
            );
            let root_stress_nominal = root.per_tangential_force * ft;
            let root_stress = root_stress_nominal * self.load.root();
            let contact_stress = contact.single_pair[i] * sigma_h0 * self.load.contact().sqrt();
            let material = g.material.unwrap_or_default();
            GearRating {
                root,
                root_stress_nominal,
                root_stress,
                contact_stress,
                contact_safety_factor: material
                    .contact_stress_limit
                    .map(|limit| limit * material.contact_factors() / contact_stress),
                root_safety_factor: material
                    .bending_stress_limit
                    .map(|limit| limit * material.root_factors() / root_stress),
            }
        });
        if section.contact_ratio >= 2.0 && section.overlap_ratio < 1.0 {
            notes.push(format!(
                "ε_α = {:.3} ≥ 2 with ε_β = {:.3} < 1: no single-pair contact, Z_B = Z_D = 1 taken; ISO 6336-2 \
                 method B is meant for lower contact ratios (method A for such high-contact-ratio gears)",
                section.contact_ratio, section.overlap_ratio
            ));
        }
        if eps_an > 2.05 && self.pair.tolerance_class.is_none() {
            notes.push(format!(
                "ε_αn = {eps_an:.3} > 2.05: the deep-tooth factor Y_DT may be below 1 for tolerance class 4 or finer; \
                 give pair.tolerance_class to apply it (Y_DT = 1 taken)"
            ));
        }
        PairRating {
            section,
            reference_diameters: d,
            virtual_contact_ratio: eps_an,
            tangential_force: ft,
            pitch_line_velocity: self.load.speed_rpm * PI / 30.0 * d[0] / 2.0,
            contact,
            contact_stress_nominal: sigma_h0,
            gears,
            notes,
        }
    }
}
