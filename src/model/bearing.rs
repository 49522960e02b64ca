//! Oil-film stiffness and damping of a plain journal bearing: short-bearing (Ocvirk) theory with
//! the π-film (Gümbel) cavitation condition, docs/model.md §7 and decisions 3–4 of §0.1.
//!
//! Sources: F. W. Ocvirk, "Short-bearing approximation for full journal bearings", NACA TN 2808
//! (1952), for the pressure field and the static load; the eight linearised coefficients in the
//! load-normalised form a_ij, b_ij of §7.2 are those of `petrobras/ross`,
//! `ross/fluid_flow/fluid_flow_coefficients.py` (`calculate_short_stiffness_matrix`,
//! `calculate_short_damping_matrix`); they reproduce the short-bearing Example 5.5.1 of Friswell
//! et al., *Dynamics of Rotating Machines* (CUP 2010) (see `tests/model/literature_bearing.rs`). This
//! module evaluates the load-independent form K*_ij = f·a_ij, D*_ij = f·b_ij of §7.3, which stays
//! regular as ε → 0.
//!
//! Frame (§7.2): index 0 is u (perpendicular to the load), index 1 is v (along the load line;
//! the film force on the journal points along +v). ω is the *sum* of the surface speeds of
//! journal and bush and turns from u towards v; clockwise rotation is handled by
//! [`Coefficients::mirrored`] (decision 3). Linearisation (§7.1): F = F0 − K·ξ − D·ξ′ with ξ the
//! journal displacement from its static position.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use nalgebra::{Matrix2, Vector2};
use std::f64::consts::PI;

/// Invalid input to a bearing calculation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BearingError {
    #[error("eccentricity ratio {0} is outside the allowed range 0 < eps < 1")]
    Eccentricity(f64),
    #[error("{name} = {value} is outside the allowed range {range}")]
    Invalid {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    #[error(
        "no eccentricity in (0, {max_eps}) carries load {load} N at journal speed {omega} rad/s"
    )]
    NoEquilibrium { load: f64, omega: f64, max_eps: f64 },
}

/// Relative tolerance on ε of [`JournalBearing::eccentricity_for_load`].
const ECCENTRICITY_RTOL: f64 = 1e-12;

fn check_eps(eps: f64) -> Result<(), BearingError> {
    // Written so that NaN fails too.
    if eps > 0.0 && eps < 1.0 {
        Ok(())
    } else {
        Err(BearingError::Eccentricity(eps))
    }
}

fn check_positive(name: &'static str, value: f64, range: &'static str) -> Result<(), BearingError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(BearingError::Invalid { name, value, range })
    }
}

/// 1 − ε², factored to keep its relative accuracy as ε → 1.
fn one_minus_eps2(eps: f64) -> f64 {
    (1.0 - eps) * (1.0 + eps)
}

/// f(ε) without validation (0 ≤ ε < 1).
fn load_function_raw(eps: f64) -> f64 {
    let s = one_minus_eps2(eps);
    eps * (PI * PI * s + 16.0 * eps * eps).sqrt() / (s * s)
}

/// df/dε without validation (0 ≤ ε < 1).
fn load_function_derivative(eps: f64) -> f64 {
    let e2 = eps * eps;
    let s = one_minus_eps2(eps);
    let q = (PI * PI * s + 16.0 * e2).sqrt();
    q / (s * s) + (16.0 - PI * PI) * e2 / (q * s * s) + 4.0 * e2 * q / (s * s * s)
}

/// Short-bearing load function of docs/model.md §7.2, f(ε) = ε·√(π²(1−ε²)+16ε²)/(1−ε²)², so that
/// the static load is W = μωB³f/(2ψ²d) (Ocvirk 1952). Strictly increasing from 0 to ∞ on (0, 1).
pub fn load_function(eps: f64) -> Result<f64, BearingError> {
    check_eps(eps)?;
    Ok(load_function_raw(eps))
}

/// Attitude angle φ (rad) between the load line and the line of centres, tanφ = π√(1−ε²)/(4ε)
/// (docs/model.md §7.2). The journal is displaced from the load direction by φ in the direction of
/// rotation; φ → π/2 as ε → 0 and φ → 0 as ε → 1.
pub fn attitude_angle(eps: f64) -> Result<f64, BearingError> {
    check_eps(eps)?;
    Ok((PI * one_minus_eps2(eps).sqrt()).atan2(4.0 * eps))
}

/// Sommerfeld number S = μ·N_s·B·d/(W·ψ²) = (d/B)²/(π·f(ε)) with N_s in rev/s (docs/model.md §7.2).
pub fn sommerfeld(eps: f64, diameter: f64, width: f64) -> Result<f64, BearingError> {
    check_eps(eps)?;
    check_positive("diameter", diameter, "0 < diameter < inf")?;
    check_positive("width", width, "0 < width < inf")?;
    let ratio = diameter / width;
    Ok(ratio * ratio / (PI * load_function_raw(eps)))
}

/// Dimensionless load-independent coefficients K*_ij, D*_ij of §7.3, in the (u, v) frame:
/// index 0 = u (perpendicular to the load), 1 = v (along the load; film force on the journal is +v),
/// rotation positive from u towards v. Matrix2 element (i, j) = coefficient ij, e.g. `k[(0,1)]` = K*_uv.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dimensionless {
    pub k: Matrix2<f64>,
    pub d: Matrix2<f64>,
}

/// K*_ij(ε) and D*_ij(ε) by the closed forms of docs/model.md §7.3 (equal to f·a_ij and f·b_ij of
/// §7.2, i.e. the ROSS short-bearing matrices times W/c). Regular as ε → 0: K*_uv → π,
/// K*_vu → −π, D*_uu = D*_vv → 2π, the rest vanish like ε.
pub fn dimensionless(eps: f64) -> Result<Dimensionless, BearingError> {
    check_eps(eps)?;
    let pi2 = PI * PI;
    let e2 = eps * eps;
    let s = one_minus_eps2(eps);
    let s2 = s * s;
    let root_s = s.sqrt();
    let q2 = pi2 * s + 16.0 * e2;
    let direct = s2 * q2; // s²Q²
    let cross = s2 * root_s * q2; // s^{5/2}Q²
    let bracket_d = pi2 * (1.0 + 2.0 * e2) - 16.0 * e2;

    let k_uu = 4.0 * eps * (pi2 * (2.0 - e2) + 16.0 * e2) / direct;
    let k_uv = PI * (pi2 * s2 - 16.0 * e2 * e2) / cross;
    let k_vu = -PI * (pi2 * s * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / cross;
    let k_vv = 4.0 * eps * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / s) / direct;
    let d_uu = 2.0 * PI * bracket_d / (s * root_s * q2);
    let d_uv = -8.0 * eps * bracket_d / direct;
    let d_vv = 2.0 * PI * (pi2 * s2 + 48.0 * e2) / cross;

    Ok(Dimensionless {
        k: Matrix2::new(k_uu, k_uv, k_vu, k_vv),
        d: Matrix2::new(d_uu, d_uv, d_uv, d_vv),
    })
}

/// Dimensional coefficients (N/m, N s/m) in the (u, v) frame or, after `oriented`, in the planet frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    pub k: Matrix2<f64>,
    pub d: Matrix2<f64>,
}

impl Coefficients {
    /// Mirror for clockwise relative rotation: flip the signs of the uv and vu terms of K and D
    /// (docs/model.md §7.5, decision 3). This is the reflection u → −u of the (u, v) frame.
    pub fn mirrored(&self) -> Coefficients {
        let flip = |m: &Matrix2<f64>| Matrix2::new(m[(0, 0)], -m[(0, 1)], -m[(1, 0)], m[(1, 1)]);
        Coefficients {
            k: flip(&self.k),
            d: flip(&self.d),
        }
    }

    /// Coefficients for a signed rotation factor `s` ∈ [−1, 1]: the mirror-even part (uu, vv)
    /// is kept and the mirror-odd part (uv, vu), which the rotation creates, is multiplied by
    /// `s`. s = 1 gives `self`, s = −1 gives [`Coefficients::mirrored`]; a journal speed below the
    /// low-speed hold uses s = ω/ω_min, so that the coefficients pass continuously through a
    /// standstill and a reversal (the cross-coupling vanishes with the speed, the direct terms
    /// stay at their held value).
    pub fn with_rotation(&self, s: f64) -> Coefficients {
        let part =
            |m: &Matrix2<f64>| Matrix2::new(m[(0, 0)], s * m[(0, 1)], s * m[(1, 0)], m[(1, 1)]);
        Coefficients {
            k: part(&self.k),
            d: part(&self.d),
        }
    }

    /// Rotate from the (u, v) bearing frame into a body frame where the load (force the planet
    /// exerts on the pin) has direction `load` (need not be unit; must be non-zero):
    /// v̂ = +load/|load|, û = v̂ rotated by −90°, R = (û v̂) as columns, K_body = R·K·Rᵀ, same for D
    /// (docs/model.md §7.5, decision 3).
    ///
    /// A zero or non-finite `load` has no direction: every entry of the result is then NaN.
    /// Use [`Coefficients::try_oriented`] to get an error instead.
    pub fn oriented(&self, load: Vector2<f64>) -> Coefficients {
        self.try_oriented(load).unwrap_or(Coefficients {
            k: Matrix2::repeat(f64::NAN),
            d: Matrix2::repeat(f64::NAN),
        })
    }

    /// [`Coefficients::oriented`], returning [`BearingError::Invalid`] (name "load") when `load`
    /// is zero or not finite.
    pub fn try_oriented(&self, load: Vector2<f64>) -> Result<Coefficients, BearingError> {
        let norm = load.x.hypot(load.y);
        if !(load.x.is_finite() && load.y.is_finite() && norm > 0.0) {
            return Err(BearingError::Invalid {
                name: "load",
                value: norm,
                range: "0 < |load| < inf",
            });
        }
        let v = load / norm;
        let u = Vector2::new(v.y, -v.x);
        let r = Matrix2::from_columns(&[u, v]);
        Ok(Coefficients {
            k: r * self.k * r.transpose(),
            d: r * self.d * r.transpose(),
        })
    }

    /// Rotation-invariant part for the carrier bearing (decision 4): k_iso·I + k_skew·J with
    /// k_iso = (k_uu+k_vv)/2, k_skew = (k_vu − k_uv)/2, J = ((0, −1), (1, 0)) by rows; the same for D.
    /// It commutes with every rotation, so the result does not depend on the load direction.
    pub fn rotation_invariant(&self) -> Coefficients {
        let part = |m: &Matrix2<f64>| {
            let iso = 0.5 * (m[(0, 0)] + m[(1, 1)]);
            let skew = 0.5 * (m[(1, 0)] - m[(0, 1)]);
            Matrix2::new(iso, -skew, skew, iso)
        };
        Coefficients {
            k: part(&self.k),
            d: part(&self.d),
        }
    }
}

/// Geometry and oil of one plain journal bearing (SI units).
///
/// `diameter` d (m), `width` B (m, the axial length L), `viscosity` μ (Pa s), `clearance_ratio`
/// ψ = c/R (radial clearance over journal radius, dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JournalBearing {
    pub diameter: f64,
    pub width: f64,
    pub viscosity: f64,
    pub clearance_ratio: f64,
}

impl JournalBearing {
    /// Validates all four fields (> 0, finite) returning BearingError::Invalid naming the field ("diameter", ...).
    pub fn validate(&self) -> Result<(), BearingError> {
        check_positive("diameter", self.diameter, "0 < diameter < inf")?;
        check_positive("width", self.width, "0 < width < inf")?;
        check_positive("viscosity", self.viscosity, "0 < viscosity < inf")?;
        check_positive(
            "clearance_ratio",
            self.clearance_ratio,
            "0 < clearance_ratio < inf",
        )
    }

    /// μB³/(ψ³d²) (N s/m), the damping scale of §7.3 (equal to μRL³/(4c³)).
    pub fn damping_scale(&self) -> f64 {
        let psi = self.clearance_ratio;
        self.viscosity * self.width.powi(3) / (psi * psi * psi * self.diameter * self.diameter)
    }

    /// §7.3: k_ij = μωB³/(ψ³d²)·K*_ij(ε), d_ij = μB³/(ψ³d²)·D*_ij(ε); ω ≥ 0 is the sum of the
    /// surface speeds in rad/s (magnitude). (u, v) frame, not mirrored.
    pub fn coefficients(&self, eps: f64, omega: f64) -> Result<Coefficients, BearingError> {
        self.validate()?;
        check_speed(omega)?;
        let dimensionless = dimensionless(eps)?;
        let scale = self.damping_scale();
        Ok(Coefficients {
            k: dimensionless.k * (scale * omega),
            d: dimensionless.d * scale,
        })
    }

    /// Static load the film carries at (ε, ω): W = μωB³f(ε)/(2ψ²d) in N (docs/model.md §7.2);
    /// ω ≥ 0 is the sum of the surface speeds in rad/s.
    pub fn load_capacity(&self, eps: f64, omega: f64) -> Result<f64, BearingError> {
        self.validate()?;
        check_speed(omega)?;
        let f = load_function(eps)?;
        Ok(self.load_scale() * omega * f)
    }

    /// μB³/(2ψ²d) (N s), so that W = load_scale·ω·f(ε).
    fn load_scale(&self) -> f64 {
        let psi = self.clearance_ratio;
        self.viscosity * self.width.powi(3) / (2.0 * psi * psi * self.diameter)
    }

    /// Self-consistent mode (docs/model.md §7.4): the ε in (0, max_eps] at which
    /// `load_capacity(ε, ω) = load`. Safeguarded Newton on the strictly increasing, convex f(ε),
    /// kept inside a bisection bracket, to a relative tolerance of 1e-12 on ε.
    /// Errors: `Invalid` for load ≤ 0, ω ≤ 0, max_eps outside (0, 1) or any non-finite input;
    /// `NoEquilibrium` if even max_eps cannot carry the load.
    pub fn eccentricity_for_load(
        &self,
        load: f64,
        omega: f64,
        max_eps: f64,
    ) -> Result<f64, BearingError> {
        self.validate()?;
        check_positive("load", load, "0 < load < inf")?;
        check_positive("omega", omega, "0 < omega < inf")?;
        if !(max_eps > 0.0 && max_eps < 1.0) {
            return Err(BearingError::Invalid {
                name: "max_eps",
                value: max_eps,
                range: "0 < max_eps < 1",
            });
        }
        let no_equilibrium = BearingError::NoEquilibrium {
            load,
            omega,
            max_eps,
        };
        let target = load / (self.load_scale() * omega);
        if target.is_nan() || target.is_infinite() {
            return Err(no_equilibrium);
        }
        if target <= 0.0 {
            // Only reachable through underflow of load/(scale·ω).
            return Err(BearingError::Invalid {
                name: "load",
                value: load,
                range: "0 < load < inf (too small for this bearing and speed)",
            });
        }
        let f_max = load_function_raw(max_eps);
        if f_max <= target {
            return if target - f_max <= ECCENTRICITY_RTOL * target {
                Ok(max_eps)
            } else {
                Err(no_equilibrium)
            };
        }

        // f(ε) ≥ πε, so target/π bounds the root from above; f is convex, so Newton from the
        // right converges monotonically. The bracket only guards against round-off.
        let mut lo = 0.0_f64;
        let mut hi = max_eps;
        let mut x = (target / PI).min(max_eps);
        for _ in 0..200 {
            let residual = load_function_raw(x) - target;
            if residual == 0.0 {
                return Ok(x);
            }
            if residual > 0.0 {
                hi = x;
            } else {
                lo = x;
            }
            let mut next = x - residual / load_function_derivative(x);
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - x).abs() <= 0.01 * ECCENTRICITY_RTOL * next {
                return Ok(next);
            }
            x = next;
        }
        Ok(0.5 * (lo + hi))
    }
}

fn check_speed(omega: f64) -> Result<(), BearingError> {
    if omega.is_finite() && omega >= 0.0 {
        Ok(())
    } else {
        Err(BearingError::Invalid {
            name: "omega",
            value: omega,
            range: "0 <= omega < inf",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivative_of_load_function_matches_central_difference() {
        for eps in [1e-3_f64, 0.1, 0.4, 0.8, 0.95] {
            let h = 1e-6 * eps.min(1.0 - eps);
            let fd = (load_function_raw(eps + h) - load_function_raw(eps - h)) / (2.0 * h);
            let exact = load_function_derivative(eps);
            assert!(
                (fd - exact).abs() <= 1e-7 * exact,
                "eps {eps}: {fd} vs {exact}"
            );
        }
    }

    #[test]
    fn nan_eccentricity_is_rejected() {
        assert!(
            matches!(load_function(f64::NAN), Err(BearingError::Eccentricity(e)) if e.is_nan())
        );
        assert!(dimensionless(f64::NAN).is_err());
    }

    #[test]
    fn zero_or_nan_load_direction_gives_nan_or_error() {
        let c = Coefficients {
            k: Matrix2::identity(),
            d: Matrix2::identity(),
        };
        assert!(c.oriented(Vector2::zeros()).k.iter().all(|x| x.is_nan()));
        assert!(c.try_oriented(Vector2::new(f64::NAN, 1.0)).is_err());
        assert!(c.try_oriented(Vector2::new(f64::INFINITY, 1.0)).is_err());
    }

    #[test]
    fn bad_speed_is_rejected() {
        let b = JournalBearing {
            diameter: 0.08,
            width: 0.06,
            viscosity: 0.04,
            clearance_ratio: 1e-3,
        };
        assert!(b.coefficients(0.3, -1.0).is_err());
        assert!(b.coefficients(0.3, f64::NAN).is_err());
        assert!(b.load_capacity(0.3, f64::INFINITY).is_err());
        assert!(b.eccentricity_for_load(1e3, 0.0, 0.99).is_err());
        assert!(b.eccentricity_for_load(1e3, 100.0, 1.0).is_err());
        assert!(b.eccentricity_for_load(f64::NAN, 100.0, 0.9).is_err());
    }
}
