//! The conditions between the fields of a gearbox whose fields are each in range (coaxial,
//! assembly and neighbour conditions, tooth geometry, the rating against the FMU's torque
//! bound), reported as problems of the file, and the plausibility notes: values the model can
//! run with but a designer most likely did not mean (docs/model.md §11.4 states the limits).

use super::params::{BearingMode, Gearbox, MAX_RATED_TORQUE, StageParams, StagePaths};
use super::schema::{Locator, Problem, number};
use super::{derive, kinematics};

/// Three significant digits.
fn significant(x: f64) -> String {
    let digits = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}

/// Factor by which a planet's mass or inertia may differ from the steel ring of its geometry.
pub const MASS_FACTOR: f64 = 3.0;
/// Smallest rim under the teeth of a planet, in normal modules (between root circle and bore).
pub const MIN_RIM_MODULES: f64 = 2.0;
/// Range of the mean mesh stiffness per unit face width (both helices) [N/m per m]: ISO 6336-1
/// gives c_γ ≈ 20 N/(mm·µm) = 2e10 for steel spur and helical gears; a factor 10 either way.
pub const MESH_STIFFNESS_PER_WIDTH: (f64, f64) = (2e9, 2e11);

impl Gearbox {
    /// Plausibility warnings: values a designer most likely did not mean, though the model can
    /// run with them (docs/model.md §11.4 states the limits). Empty for the shipped designs.
    pub fn plausibility_notes(&self) -> Vec<String> {
        let mut notes = vec![];
        for (stage, p) in [
            ("differential", &self.differential),
            ("encased", &self.encased),
        ] {
            p.plausibility(stage, &mut notes);
        }
        notes
    }

    /// Conditions between fields, every field being in range: carrier bearing mode, then per
    /// stage the coaxial, assembly and neighbour conditions and the tooth geometry.
    pub(crate) fn conditions(&self, at: &Locator) -> Vec<Problem> {
        let paths = &Gearbox::PATHS;
        let mut out = vec![];
        if self.carrier.bearing.mode != BearingMode::Paper {
            out.push(at.problem(
                &paths.carrier.bearing.mode.dotted(),
                "carrier.bearing.mode = \"self-consistent\" is outside the allowed range: \"paper\" only \
                 (no static load sets the carrier bearing's eccentricity, so it must be given)"
                    .to_string(),
            ));
        }
        // The FMU's torque inputs stop at 1e9 N·m: a rating beyond them has no start values.
        let rating = self.rating();
        let omega = kinematics::rpm_to_rad_s(rating.input_speed_rpm);
        let load_torque = kinematics::Ratios::new(self).overall * rating.power / omega;
        if load_torque > MAX_RATED_TORQUE {
            out.push(at.problem(
                &paths.rating.power.dotted(),
                format!(
                    "rating.power = {} W is outside the allowed range: at {} r/min it gives an output torque \
                     of {:.3e} N·m, above {MAX_RATED_TORQUE:e} N·m",
                    number(rating.power),
                    number(rating.input_speed_rpm),
                    load_torque
                ),
            ));
        }
        self.differential
            .conditions("differential", &paths.differential, at, &mut out);
        self.encased
            .conditions("encased", &paths.encased, at, &mut out);
        out
    }
}

impl StageParams {
    /// Warnings for values far from what the stage's geometry implies.
    fn plausibility(&self, stage: &str, notes: &mut Vec<String>) {
        let m_t = self.normal_module / self.helix_angle_deg.to_radians().cos();
        let d_planet = f64::from(self.planet_teeth) * m_t;
        let d_root = d_planet - 2.0 * self.normal_module * (1.25 - self.profile_shifts()[1]);
        let bore = self.planet_bearing.diameter;
        let rim = 0.5 * (d_root - bore);
        if rim < MIN_RIM_MODULES * self.normal_module {
            notes.push(format!(
                "{stage}.planet_bearing.diameter = {} m leaves a rim of {:.1} mm under the planet teeth \
                 (root diameter {:.1} mm): a rim of at least {MIN_RIM_MODULES} normal modules ({:.1} mm) is \
                 expected; check the bearing or the planet size",
                number(bore),
                rim * 1e3,
                d_root * 1e3,
                MIN_RIM_MODULES * self.normal_module * 1e3
            ));
        }
        let face = 2.0 * self.face_width_per_helix;
        if self.planet_bearing.width > 1.5 * face {
            notes.push(format!(
                "{stage}.planet_bearing.width = {} m is wider than 1.5 × the planet's two helices \
                 ({:.1} mm): check the bearing width",
                number(self.planet_bearing.width),
                face * 1e3
            ));
        }
        // Every member against the steel body its geometry gives (the rule of the derived
        // masses); the file's value is what the model uses.
        let width = derive::total_width(self.face_width_per_helix, self.helix_gap);
        for shape in derive::stage_members(self) {
            if !(shape.inner >= 0.0 && shape.outer > shape.inner) {
                continue;
            }
            let (mass, inertia) = derive::steel_ring(shape.outer, shape.inner, width);
            let (given_mass, given_inertia) = match shape.member {
                "sun" => (self.sun.mass, self.sun.inertia),
                "planet" => (self.planet.mass, self.planet.inertia),
                _ => (self.ring.mass, self.ring.inertia),
            };
            for (key, given, derived, unit) in [
                ("mass", given_mass, mass, "kg"),
                ("inertia", given_inertia, inertia, "kg·m²"),
            ] {
                if !(derived / MASS_FACTOR..=derived * MASS_FACTOR).contains(&given) {
                    notes.push(format!(
                        "{stage}.{}.{key} = {} {unit} is more than a factor {MASS_FACTOR} from {} {unit}, \
                         derived from the geometry ({}, {:.1} mm wide): check it",
                        shape.member,
                        number(given),
                        significant(derived),
                        shape.shape,
                        width * 1e3
                    ));
                }
            }
        }
        let (lo, hi) = MESH_STIFFNESS_PER_WIDTH;
        for (field, k) in [
            ("sun_planet_stiffness", self.sun_planet_stiffness),
            ("ring_planet_stiffness", self.ring_planet_stiffness),
        ] {
            let per_width = k / face;
            if !(lo..=hi).contains(&per_width) {
                notes.push(format!(
                    "{stage}.{field} = {} N/m is {:.2e} N/m per metre of face width (both helices), outside \
                     {lo:e}..{hi:e} (ISO 6336-1: about 2e10 for steel gears): check it",
                    number(k),
                    per_width
                ));
            }
        }
    }

    /// The conditions between the fields of a stage whose fields are each in range.
    fn conditions(&self, stage: &str, paths: &StagePaths, at: &Locator, out: &mut Vec<Problem>) {
        let [x_s, x_p, x_r] = self.profile_shifts();
        let coaxial = self.sun_teeth + 2 * self.planet_teeth;
        let shifted = [x_s, x_p, x_r] != [0.0; 3];
        if !shifted && self.ring_teeth != coaxial {
            out.push(at.problem(
                &paths.ring_teeth.dotted(),
                format!(
                    "{} = {} is outside the allowed range: sun_teeth + 2 × planet_teeth = {coaxial} \
                     (coaxial sun and ring with standard, unshifted teeth; profile-shifted gears \
                     give sun_profile_shift, planet_profile_shift, ring_profile_shift)",
                    paths.ring_teeth,
                    self.ring_teeth
                ),
            ));
        }
        // Working centre distances equal within a hundredth of the module (micrometres: what a
        // backlash allowance absorbs).
        let before = out.len();
        if shifted
            && self.ring_teeth > self.planet_teeth
            && let Some((a_sp, a_rp, x_r_coaxial)) = self.working_centre_distances()
            && (a_sp - a_rp).abs() > 0.01 * self.normal_module
        {
            let given = if self.ring_profile_shift.is_some() {
                String::new()
            } else {
                " (not given: 0)".to_string()
            };
            let remedy = if (-1.0..=1.5).contains(&x_r_coaxial) {
                format!("x_r = {x_r_coaxial:.5} makes them equal")
            } else {
                "no ring shift from -1 to 1.5 makes them equal: change the teeth or the sun and planet shifts"
                    .to_string()
            };
            out.push(at.problem(
                &paths.ring_profile_shift.dotted(),
                format!(
                    "{} = {x_r}{given} is outside the allowed range: the sun–planet and ring–planet working \
                     centre distances must agree (coaxial condition), here {:.4} mm and {:.4} mm; {remedy}",
                    paths.ring_profile_shift,
                    a_sp * 1e3,
                    a_rp * 1e3
                ),
            ));
        }
        // Without tip shortening, a shifted pair must keep a radial clearance between every tip
        // and the opposite root.
        if shifted
            && out.len() == before
            && let Some(clearance) = self.tip_clearance()
            && clearance < 0.0
        {
            out.push(at.problem(
                &paths.planet_profile_shift.dotted(),
                format!(
                    "{stage}: the profile shifts make a tip reach {:.3} mm into the opposite root \
                     (tips are not shortened): reduce the shifts",
                    -clearance * 1e3
                ),
            ));
        }
        for (key, list) in [
            (paths.sun_mesh_backlash, &self.sun_mesh_backlash),
            (paths.ring_mesh_backlash, &self.ring_mesh_backlash),
        ] {
            if let Some(v) = list
                && let Some(small) = v.iter().find(|b| **b < super::params::MIN_BACKLASH)
            {
                out.push(at.problem(
                    &key.dotted(),
                    format!(
                        "{key} has {} m: each backlash is at least {} m (one flank touches at a time)",
                        crate::numbers::number(*small),
                        crate::numbers::number(super::params::MIN_BACKLASH)
                    ),
                ));
            }
        }
        for (key, list) in [
            (paths.pin_tangential_errors, &self.pin_tangential_errors),
            (paths.pin_radial_errors, &self.pin_radial_errors),
            (paths.sun_mesh_backlash, &self.sun_mesh_backlash),
            (paths.ring_mesh_backlash, &self.ring_mesh_backlash),
        ] {
            if let Some(v) = list
                && v.len() != self.planets as usize
            {
                out.push(at.problem(
                    &key.dotted(),
                    format!(
                        "{} has {} values: give one per planet ({})",
                        key,
                        v.len(),
                        self.planets
                    ),
                ));
            }
        }
        let sum = self.sun_teeth + self.ring_teeth;
        if !sum.is_multiple_of(self.planets) {
            out.push(at.problem(
                &paths.planets.dotted(),
                format!(
                    "{} = {} is outside the allowed range: a divisor of sun_teeth + ring_teeth = {sum} \
                     (assembly condition: equally spaced planets need (Zs + Zr)/N whole)",
                    paths.planets,
                    self.planets
                ),
            ));
        }
        // Neighbouring planets must not touch: tip circle diameter below the planet spacing chord.
        let transverse_module = self.normal_module / self.helix_angle_deg.to_radians().cos();
        let centre = 0.5 * f64::from(self.sun_teeth + self.planet_teeth) * transverse_module;
        let tip = f64::from(self.planet_teeth) * transverse_module
            + 2.0 * self.normal_module * (1.0 + x_p);
        let centre = self
            .working_centre_distances()
            .map_or(centre, |(a_sp, _, _)| a_sp);
        if self.planets > 1 {
            let chord = 2.0 * centre * (std::f64::consts::PI / f64::from(self.planets)).sin();
            if tip >= chord {
                out.push(at.problem(
                    &paths.planets.dotted(),
                    format!(
                        "{} = {} is outside the allowed range: neighbouring planets overlap \
                         (planet tip diameter {:.1} mm >= centre spacing {:.1} mm)",
                        paths.planets,
                        self.planets,
                        tip * 1e3,
                        chord * 1e3
                    ),
                ));
            }
        }
        let d_root = f64::from(self.planet_teeth) * transverse_module
            - 2.0 * self.normal_module * (1.25 - x_p);
        if self.planet_bearing.diameter >= d_root {
            out.push(at.problem(
                &paths.planet_bearing.diameter.dotted(),
                format!(
                    "{} = {} m is outside the allowed range: below the planet's root diameter {:.1} mm \
                     (the bearing must fit inside the planet)",
                    paths.planet_bearing.diameter,
                    number(self.planet_bearing.diameter),
                    d_root * 1e3
                ),
            ));
        }
        if out.iter().all(|p| !p.path.starts_with(stage))
            && let Err(e) = kinematics::StageGeometry::new(self)
        {
            out.push(at.problem(
                &paths.sun_teeth.dotted(),
                format!("{stage}: the teeth cannot be cut as given: {e}"),
            ));
        }
    }
}
