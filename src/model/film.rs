//! Operating data of a plain journal bearing from the short-bearing (Ocvirk) film: minimum film
//! thickness, peak pressure and its angle, friction torque and power, side leakage (theory
//! manual §7.7). Same conventions as `bearing`: ω is the relative surface speed of journal and
//! bush [rad/s], the film is the π-film (Gümbel) for the pressure, the load and the side flow,
//! and the whole clearance is sheared for the friction.
//!
//! With c = ψ d/2, R = d/2, L = B and θ measured from the thickest film in the direction of
//! rotation (Ocvirk, NACA TN 2808, 1952):
//!
//! ```text
//! h = c (1 + ε cos θ),  p(θ, z) = 3 μ ω / c² · (L²/4 − z²) · ε sin θ / (1 + ε cos θ)³   (0 ≤ θ ≤ π)
//! h_min = c (1 − ε) at θ = π
//! p_max = 3 μ ω L² / (4 c²) · ε sin θ_m / (1 + ε cos θ_m)³,  cos θ_m = (1 − √(1 + 24 ε²)) / (4 ε)
//! Q_side = ε ω R c L                      (both ends, from −h³/(12 μ) ∂p/∂z at z = ±L/2)
//! T = R [2π μ ω R² L / (c √(1 − ε²)) + c ε W sin φ / (2 R)]   (Couette over 2π + Poiseuille)
//! ```
//!
//! T → 2π μ ω R³ L / c as ε → 0 (Petroff 1883).

use super::bearing::{BearingError, JournalBearing, attitude_angle};
use std::f64::consts::PI;

/// Operating data of one bearing at (ε, ω).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmData {
    /// Minimum film thickness c (1 − ε) [m].
    pub min_film_thickness: f64,
    /// Peak film pressure [Pa] (mid-plane).
    pub max_pressure: f64,
    /// Angle of the peak pressure from the thickest film, in the direction of rotation [rad].
    pub max_pressure_angle: f64,
    /// Attitude angle between the load line and the line of centres [rad].
    pub attitude_angle: f64,
    /// Static load of the bearing [N] (given: in paper mode ε is given and the film's own load
    /// capacity at ε may differ).
    pub load: f64,
    /// Specific load W / (B d) [Pa].
    pub specific_load: f64,
    /// Friction torque on the journal [N·m].
    pub friction_torque: f64,
    /// Friction power T ω [W].
    pub friction_power: f64,
    /// Side leakage of both ends [m³/s].
    pub side_flow: f64,
}

/// Limits of the operating-data warnings (theory manual §7.7).
pub mod limits {
    /// Smallest minimum film thickness [m]: well above the combined roughness of a ground
    /// journal and a fine-bored bush (full film needs h_min several times the roughness).
    pub const MIN_FILM: f64 = 5e-6;
    /// Largest eccentricity ratio before the film is too thin for shocks and misalignment.
    pub const MAX_ECCENTRICITY: f64 = 0.9;
    /// Largest specific load W/(B d) [Pa] of bronze or white-metal bushes.
    pub const MAX_SPECIFIC_LOAD: f64 = 10e6;
}

impl JournalBearing {
    /// The operating data at eccentricity ratio ε (0 < ε < 1), relative speed ω ≥ 0 and static
    /// load W ≥ 0 [N] (the Poiseuille part of the friction and the specific load use W).
    pub fn film(&self, eps: f64, omega: f64, load: f64) -> Result<FilmData, BearingError> {
        self.validate()?;
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(BearingError::Invalid {
                name: "omega",
                value: omega,
                range: "0 <= omega < inf",
            });
        }
        if !(load.is_finite() && load >= 0.0) {
            return Err(BearingError::Invalid {
                name: "load",
                value: load,
                range: "0 <= load < inf",
            });
        }
        let phi = attitude_angle(eps)?;
        let r = 0.5 * self.diameter;
        let l = self.width;
        let c = self.clearance_ratio * r;
        let mu = self.viscosity;
        let cos_m = (1.0 - (1.0 + 24.0 * eps * eps).sqrt()) / (4.0 * eps);
        let theta_m = cos_m.clamp(-1.0, 1.0).acos();
        let g = eps * theta_m.sin() / (1.0 + eps * cos_m).powi(3);
        let max_pressure = 3.0 * mu * omega * l * l / (4.0 * c * c) * g;
        let couette = 2.0 * PI * mu * omega * r * r * l / (c * (1.0 - eps * eps).sqrt());
        let poiseuille = c * eps * load * phi.sin() / (2.0 * r);
        let friction_torque = r * (couette + poiseuille);
        Ok(FilmData {
            min_film_thickness: c * (1.0 - eps),
            max_pressure,
            max_pressure_angle: theta_m,
            attitude_angle: phi,
            load,
            specific_load: load / (l * self.diameter),
            friction_torque,
            friction_power: friction_torque * omega,
            side_flow: eps * omega * r * c * l,
        })
    }

    /// The film at the eccentricity that carries `load` at ω (self-consistent, ε ≤ `max_eps`);
    /// no load: the concentric film (ε → 0, taken as 1e-9).
    pub fn film_for_load(
        &self,
        load: f64,
        omega: f64,
        max_eps: f64,
    ) -> Result<(f64, FilmData), BearingError> {
        let eps = if load > 0.0 {
            self.eccentricity_for_load(load, omega, max_eps)?
        } else {
            1e-9
        };
        Ok((eps, self.film(eps, omega, load)?))
    }
}

/// Warnings for one bearing's operating data, naming the bearing, the value and the limit.
pub fn warnings(name: &str, eps: f64, film: &FilmData) -> Vec<String> {
    let mut out = vec![];
    if film.min_film_thickness < limits::MIN_FILM {
        out.push(format!(
            "{name}: minimum film thickness {:.1} µm is below {:.0} µm (ε = {eps:.3}): the film is thin for \
             the surface roughness",
            film.min_film_thickness * 1e6,
            limits::MIN_FILM * 1e6
        ));
    }
    if eps > limits::MAX_ECCENTRICITY {
        out.push(format!(
            "{name}: eccentricity ratio {eps:.3} is above {}",
            limits::MAX_ECCENTRICITY
        ));
    }
    if film.specific_load > limits::MAX_SPECIFIC_LOAD {
        out.push(format!(
            "{name}: specific load W/(B d) = {:.1} MPa is above {:.0} MPa",
            film.specific_load / 1e6,
            limits::MAX_SPECIFIC_LOAD / 1e6
        ));
    }
    out
}

/// The film of one planet bearing of an assembled train at its static load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanetFilm {
    /// The ε the model's coefficients use (given in paper mode, solved in self-consistent mode).
    pub model_eccentricity: f64,
    /// The ε at which the film carries the static load at this speed (the self-consistent
    /// value; in paper mode a diagnostic): the film data below are at this ε.
    pub eccentricity: f64,
    pub film: FilmData,
}

/// The bearing of planet bearing `b` of `sys` (its stage's journal data).
fn journal_of(gb: &super::Gearbox, sys: &super::System, b: usize) -> JournalBearing {
    let p = match sys.planet_bearings[b].stage {
        super::StageId::Differential => &gb.differential.planet_bearing,
        super::StageId::Encased => &gb.encased.planet_bearing,
    };
    JournalBearing {
        diameter: p.diameter,
        width: p.width,
        viscosity: p.viscosity,
        clearance_ratio: p.clearance_ratio,
    }
}

/// The quasi-static film of journal bearing `b` under an instantaneous film force `force` [N]:
/// the film that carries it at the bearing's journal speed. `None` for a spring-supported
/// planet, at rest, or beyond the eccentricity cap (no film carries it).
pub fn instantaneous_film(
    gb: &super::Gearbox,
    sys: &super::System,
    b: usize,
    force: f64,
) -> Option<(f64, FilmData)> {
    let pb = &sys.planet_bearings[b];
    pb.eccentricity?;
    let omega = pb.relative_speed;
    if omega == 0.0 || !force.is_finite() {
        return None;
    }
    journal_of(gb, sys, b)
        .film_for_load(force, omega, gb.model.max_eccentricity)
        .ok()
}

/// The load-carrying film of every planet bearing of `sys` at the static loads `loads` [N]
/// (magnitudes, in the order of `sys.planet_bearings`): Ok(None) for spring-supported planets,
/// Err(message) where no film carries the load (at rest, or beyond the eccentricity cap).
pub fn planet_films(
    gb: &super::Gearbox,
    sys: &super::System,
    loads: &[f64],
) -> Vec<Result<Option<PlanetFilm>, String>> {
    sys.planet_bearings
        .iter()
        .zip(loads)
        .enumerate()
        .map(|(i, (b, &load))| {
            let Some(model_eccentricity) = b.eccentricity else {
                return Ok(None);
            };
            let bearing = journal_of(gb, sys, i);
            let omega = b.relative_speed;
            if omega == 0.0 {
                return Err(format!("{}: at rest no oil film carries the load", b.name));
            }
            // No load: the concentric film (ε → 0).
            let eps = if load > 0.0 {
                bearing
                    .eccentricity_for_load(load, omega, gb.model.max_eccentricity)
                    .map_err(|_| {
                        format!(
                            "{}: no oil film carries {:.0} N at {:.1} rad/s below the eccentricity cap {} \
                             (model.max_eccentricity): the bearing runs in mixed friction",
                            b.name, load, omega, gb.model.max_eccentricity
                        )
                    })?
            } else {
                1e-9
            };
            let film = bearing.film(eps, omega, load).map_err(|e| format!("{}: {e}", b.name))?;
            Ok(Some(PlanetFilm {
                model_eccentricity,
                eccentricity: eps,
                film,
            }))
        })
        .collect()
}

/// The planet bearings' films at their static loads, summed up for a table row.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticFilms {
    /// The thinnest load-carrying film of the journal bearings [m]: 0 where a bearing runs in
    /// mixed friction (no film carries its load), `None` without journal bearings.
    pub min_film_thickness: Option<f64>,
    /// Every warning (thin film, high ε, high specific load, no film), naming the bearing.
    pub warnings: Vec<String>,
}

/// The films of every planet bearing of `sys` at its static load (the assembly's static
/// bearing load), for the commands that report notes.
pub fn static_films(gb: &super::Gearbox, sys: &super::System) -> StaticFilms {
    // The static solution's bearing forces (those of `edgt static`: with the losses, the planets'
    // two meshes differ by their loss torque); the assembly's nominal loads if it fails.
    let loads: Vec<f64> = match super::statics::solve(sys) {
        Ok(sol) => sol.bearings.iter().map(|b| b.force.norm()).collect(),
        Err(_) => sys
            .planet_bearings
            .iter()
            .map(|b| b.static_load.norm())
            .collect(),
    };
    let mut out = StaticFilms {
        min_film_thickness: None,
        warnings: vec![],
    };
    for (b, film) in sys
        .planet_bearings
        .iter()
        .zip(planet_films(gb, sys, &loads))
    {
        match film {
            Ok(Some(f)) => {
                let h = f.film.min_film_thickness;
                out.min_film_thickness = Some(out.min_film_thickness.map_or(h, |m: f64| m.min(h)));
                out.warnings
                    .extend(warnings(&b.name, f.eccentricity, &f.film));
            }
            Ok(None) => {}
            Err(message) => {
                // No film carries the load: the thinnest film is none at all.
                out.min_film_thickness = Some(0.0);
                out.warnings.push(message);
            }
        }
    }
    out
}

/// The film warnings of every planet bearing of `sys` at its static load.
pub fn static_film_notes(gb: &super::Gearbox, sys: &super::System) -> Vec<String> {
    static_films(gb, sys).warnings
}

/// A bearing seen by the force spectrum: q ↦ Δ = b q, force K Δ + D Δ̇ − offset.
struct Support<'a> {
    b: &'a nalgebra::DMatrix<f64>,
    k: nalgebra::Matrix2<f64>,
    d: nalgebra::Matrix2<f64>,
    offset: nalgebra::Vector2<f64>,
}

/// The largest force magnitude of each support over a quasi-periodic response
/// q(t) = Σ X_pq e^{i(pω1 + qω2)t} (|p| ≤ P, |q| ≤ Q, X_{−p,−q} = conj X_pq), from the force's
/// own spectrum F_pq = K b X_pq + iΩ_pq D b X_pq (− offset at (0,0)), and the largest dynamic
/// displacement |b (q(t) − q̄)|, sampled at `times`: (force, displacement) per support.
fn max_forces(
    supports: &[Support],
    orders: (usize, usize),
    omega: [f64; 2],
    coefficient: &impl Fn(i32, i32) -> Option<nalgebra::DVector<num_complex::Complex64>>,
    times: &[f64],
) -> Vec<(f64, f64)> {
    use num_complex::Complex64 as C;
    let (pm, qm) = (orders.0 as i32, orders.1 as i32);
    // Per block (p, q) of the half box {p > 0} ∪ {p = 0, q ≥ 0}: frequency, and per support
    // the force and the displacement (two components each).
    let mut blocks: Vec<(i32, i32, Vec<[C; 4]>)> = vec![];
    for p in 0..=pm {
        for q in -qm..=qm {
            if p == 0 && q < 0 {
                continue;
            }
            let Some(x) = coefficient(p, q) else { continue };
            let w = p as f64 * omega[0] + q as f64 * omega[1];
            let parts = supports
                .iter()
                .map(|s| {
                    let mut delta = [C::new(0.0, 0.0); 2];
                    for (r, d) in delta.iter_mut().enumerate() {
                        for (k, xk) in x.iter().enumerate() {
                            let c = s.b[(r, k)];
                            if c != 0.0 {
                                *d += xk * c;
                            }
                        }
                    }
                    let mut f = [C::new(0.0, 0.0); 2];
                    for (r, fr) in f.iter_mut().enumerate() {
                        for (c, dc) in delta.iter().enumerate() {
                            *fr += dc * s.k[(r, c)] + dc * C::new(0.0, w) * s.d[(r, c)];
                        }
                        if p == 0 && q == 0 {
                            *fr -= C::new(s.offset[r], 0.0);
                        }
                    }
                    // The mean displacement is not part of the orbit about the static position.
                    let dynamic = if p == 0 && q == 0 {
                        [C::new(0.0, 0.0); 2]
                    } else {
                        delta
                    };
                    [f[0], f[1], dynamic[0], dynamic[1]]
                })
                .collect();
            blocks.push((p, q, parts));
        }
    }
    let mut max = vec![(0.0f64, 0.0f64); supports.len()];
    for &t in times {
        let mut sum = vec![[0.0f64; 4]; supports.len()];
        for (p, q, parts) in &blocks {
            let phase = (*p as f64 * omega[0] + *q as f64 * omega[1]) * t;
            let e = C::new(phase.cos(), phase.sin());
            // Real signal: the (0,0) block once, every other block with its conjugate (2 Re).
            let weight = if *p == 0 && *q == 0 { 1.0 } else { 2.0 };
            for (s, f) in sum.iter_mut().zip(parts) {
                for (sk, fk) in s.iter_mut().zip(f) {
                    *sk += weight * (fk * e).re;
                }
            }
        }
        for (m, s) in max.iter_mut().zip(&sum) {
            m.0 = m.0.max(s[0].hypot(s[1]));
            m.1 = m.1.max(s[2].hypot(s[3]));
        }
    }
    max
}

/// A bearing over the steady-state cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleFilm {
    /// The largest bearing force K Δ + D Δ̇ met [N] (film stiffness and squeeze damping).
    pub max_force: f64,
    /// The largest dynamic displacement |Δ(t) − Δ̄| of the journal about its static position [m].
    pub max_displacement: f64,
    /// The thinnest film over the cycle: the static film thinned by the whole dynamic
    /// displacement, h = c (1 − ε_static) − max |Δ − Δ̄| (a bound: the orbit taken along the
    /// line of centres), at ε = 1 − h/c, with the static load.
    pub eccentricity: f64,
    pub film: FilmData,
}

/// The thinnest film from a static film and the orbit's largest displacement; `None` where the
/// orbit reaches the bush (h ≤ 0).
fn thinned(
    bearing: &JournalBearing,
    omega: f64,
    load: f64,
    static_eps: f64,
    max_force: f64,
    max_displacement: f64,
) -> Option<CycleFilm> {
    let c = bearing.clearance_ratio * bearing.diameter / 2.0;
    let h = c * (1.0 - static_eps) - max_displacement;
    if !(h > 0.0) {
        return None;
    }
    let eps = (1.0 - h / c).max(1e-9);
    Some(CycleFilm {
        max_force,
        max_displacement,
        eccentricity: eps,
        film: bearing.film(eps, omega, load).ok()?,
    })
}

/// The thinnest film of every journal bearing over a quasi-periodic response (see
/// `max_forces` and `CycleFilm`). `None` entries for spring-supported planets, where no film
/// carries the static load, or where the orbit reaches the bush.
pub fn cycle_min_films(
    gb: &super::Gearbox,
    sys: &super::System,
    orders: (usize, usize),
    omega: [f64; 2],
    coefficient: impl Fn(i32, i32) -> Option<nalgebra::DVector<num_complex::Complex64>>,
    times: &[f64],
) -> Vec<Option<CycleFilm>> {
    let supports: Vec<Support> = sys
        .planet_bearings
        .iter()
        .map(|pb| Support {
            b: &pb.b,
            k: pb.k,
            d: pb.d,
            offset: pb.k * pb.pin_error,
        })
        .collect();
    let loads: Vec<f64> = sys
        .planet_bearings
        .iter()
        .map(|b| b.static_load.norm())
        .collect();
    let statics = planet_films(gb, sys, &loads);
    max_forces(&supports, orders, omega, &coefficient, times)
        .iter()
        .zip(&statics)
        .enumerate()
        .map(|(b, (&(force, disp), st))| {
            let st = st.as_ref().ok().copied().flatten()?;
            let pb = &sys.planet_bearings[b];
            thinned(
                &journal_of(gb, sys, b),
                pb.relative_speed,
                loads[b],
                st.eccentricity,
                force,
                disp,
            )
        })
        .collect()
}

/// The carrier bearing's journal data.
fn carrier_journal(gb: &super::Gearbox) -> JournalBearing {
    let p = &gb.carrier.bearing;
    JournalBearing {
        diameter: p.diameter,
        width: p.width,
        viscosity: p.viscosity,
        clearance_ratio: p.clearance_ratio,
    }
}

/// The carrier bearing's film: ε from the file (what the coefficients use) and, at the given
/// force [N], the film that carries it at the carrier speed (housing-fixed bush): `None` for the
/// spring-supported carrier, at rest, or where no film carries the force.
pub fn carrier_film(gb: &super::Gearbox, sys: &super::System, force: f64) -> Option<PlanetFilm> {
    if sys.config.carrier_support != super::CarrierSupport::Journal {
        return None;
    }
    let bearing = carrier_journal(gb);
    let omega = sys.speeds.carrier.abs();
    if omega == 0.0 || !force.is_finite() {
        return None;
    }
    let (eps, film) = bearing
        .film_for_load(force, omega, gb.model.max_eccentricity)
        .ok()?;
    Some(PlanetFilm {
        model_eccentricity: gb.carrier.bearing.eccentricity,
        eccentricity: eps,
        film,
    })
}

/// The 2 × n map from q to the carrier centre's displacement (carrier frame) at its bearing.
pub fn carrier_bearing_map(sys: &super::System) -> nalgebra::DMatrix<f64> {
    let n = sys.mass.nrows();
    let mut b = nalgebra::DMatrix::zeros(2, n);
    b[(0, sys.layout.carrier + super::dofs::X)] = 1.0;
    b[(1, sys.layout.carrier + super::dofs::Y)] = 1.0;
    b
}

/// The carrier bearing over the cycle (as `cycle_min_films`): its static film at the static
/// load `static_force` [N] thinned by the carrier centre's largest dynamic displacement.
pub fn carrier_cycle_min_film(
    gb: &super::Gearbox,
    sys: &super::System,
    static_force: f64,
    orders: (usize, usize),
    omega: [f64; 2],
    coefficient: impl Fn(i32, i32) -> Option<nalgebra::DVector<num_complex::Complex64>>,
    times: &[f64],
) -> Option<CycleFilm> {
    let st = carrier_film(gb, sys, static_force)?;
    let b = carrier_bearing_map(sys);
    let (k, d) = sys.carrier_bearing;
    let support = Support {
        b: &b,
        k,
        d,
        offset: nalgebra::Vector2::zeros(),
    };
    let (force, disp) = max_forces(&[support], orders, omega, &coefficient, times)[0];
    let bearing = carrier_journal(gb);
    thinned(
        &bearing,
        sys.speeds.carrier.abs(),
        static_force,
        st.eccentricity,
        force,
        disp,
    )
}

/// The carrier bearing's force magnitude |K Δ + D Δ̇| [N] at the displacement `q` and velocity
/// `v` (the film force the planets' instantaneous films use too).
pub fn carrier_force(sys: &super::System, q: &[f64], v: &[f64]) -> f64 {
    let l = sys.layout.carrier;
    let at = |x: &[f64]| nalgebra::Vector2::new(x[l + super::dofs::X], x[l + super::dofs::Y]);
    let (k, d) = sys.carrier_bearing;
    (k * at(q) + d * at(v)).norm()
}

/// The carrier bearing's static force magnitude [N] for the static deflection `q`.
pub fn carrier_static_force(sys: &super::System, q: &nalgebra::DVector<f64>) -> f64 {
    let l = sys.layout.carrier;
    let delta = nalgebra::Vector2::new(q[l + super::dofs::X], q[l + super::dofs::Y]);
    (sys.carrier_bearing.0 * delta).norm()
}

/// Notes on paper-mode planet bearings whose load-carrying films run at another eccentricity than
/// the file's ε that their coefficients use (docs/model.md §7.3–7.4): one per stage, with the
/// range of the films' ε, when they differ from it by more than 0.05.
pub fn paper_mode_notes(
    gb: &super::Gearbox,
    sys: &super::System,
    films: &[Result<Option<PlanetFilm>, String>],
) -> Vec<String> {
    let mut notes = vec![];
    for stage in super::StageId::ALL {
        let params = match stage {
            super::StageId::Differential => &gb.differential.planet_bearing,
            super::StageId::Encased => &gb.encased.planet_bearing,
        };
        if params.mode != super::params::BearingMode::Paper {
            continue;
        }
        let eps: Vec<f64> = sys
            .planet_bearings
            .iter()
            .zip(films)
            .filter(|(b, _)| b.stage == stage)
            .filter_map(|(_, f)| f.as_ref().ok().copied().flatten())
            .map(|f| f.eccentricity)
            .collect();
        let (lo, hi) = eps
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &e| {
                (lo.min(e), hi.max(e))
            });
        if eps.is_empty()
            || (lo - params.eccentricity)
                .abs()
                .max((hi - params.eccentricity).abs())
                <= 0.05
        {
            continue;
        }
        let range = if hi - lo < 5e-3 {
            format!("{lo:.2}")
        } else {
            format!("{lo:.2} to {hi:.2}")
        };
        notes.push(format!(
            "{} planet bearings (mode = \"paper\"): the films that carry the loads run at eps = {range}, while \
             the stiffness and damping use the file's eccentricity = {}; mode = \"self-consistent\" takes the \
             films' own eps",
            stage.as_str(),
            params.eccentricity
        ));
    }
    notes
}
