//! Checks of the short-bearing module `model::bearing` (docs/model.md §7).
//!
//! * `literature`: a published textbook example (Friswell et al. 2010).
//! * `independent`: an independent numerical solution of the short-bearing Reynolds equation,
//!   the analytical ε → 0 limits, and the identity with the load-normalised [ROSS] forms.
//! * `regression`: numbers derived in docs/model.md (§7.3 table, §11.3 self-consistent ε) and the
//!   ε → load → ε round trip. These pin the implementation; they are not external evidence.
//! * `frames` and `errors`: frame transformations (§7.5, decisions 3–4) and input validation.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use crate::common;
use common::rel;

use edgt::model::bearing::{
    BearingError, Coefficients, JournalBearing, attitude_angle, dimensionless, load_function,
    sommerfeld,
};
use nalgebra::{Matrix2, Vector2};
use std::f64::consts::PI;

/// Differential planet bearing of docs/model.md §11.3 (d = 80 mm, B = 60 mm, μ = 0.04 Pa s, ψ = 1‰).
fn planet_bearing() -> JournalBearing {
    JournalBearing {
        diameter: 0.080,
        width: 0.060,
        viscosity: 0.04,
        clearance_ratio: 0.001,
    }
}

/// |value − printed| within half a unit of the last printed digit (plus round-off slack).
fn assert_printed(value: f64, printed: &str, what: &str) {
    let reference: f64 = printed.parse().expect("printed number");
    let decimals = printed.split('.').nth(1).map_or(0, str::len) as i32;
    let half_unit = 0.5 * 10f64.powi(-decimals);
    assert!(
        (value - reference).abs() <= half_unit * (1.0 + 1e-9) + 1e-12 * reference.abs(),
        "{what}: computed {value}, printed {printed}"
    );
}

/// Every entry of `a` within `rtol`·max|b_ij| of `b`.
fn assert_matrix_close(a: &Matrix2<f64>, b: &Matrix2<f64>, rtol: f64, what: &str) {
    let scale = b.amax();
    let err = (a - b).amax();
    assert!(
        err <= rtol * scale,
        "{what}: relative error {:.3e} > {rtol:e}\n got {a}\n want {b}",
        err / scale
    );
}

mod literature {
    use super::*;

    /// Friswell, Penny, Garvey & Lees, *Dynamics of Rotating Machines*, Cambridge University
    /// Press 2010, Example 5.5.1 (p. 200): short (Ocvirk) bearing, D = 100 mm, L = 30 mm,
    /// c = 0.1 mm, η = 0.1 Pa s, static load 525 N, 1500 rev/min (bush stationary, so the sum
    /// of the surface speeds is the journal speed). Published result (4 significant digits):
    /// K = [[12.81, 16.39], [−25.06, 8.815]] MN/m, C = [[232.9, −81.92], [−81.92, 294.9]] kN s/m;
    /// entry by entry these are the (u, v) matrices here (u horizontal, v along the load line).
    /// The numbers were read from the transcription in github.com/TuubaLord/UJO,
    /// `test_compute_K_C.py` ("Matrixes from page 200 example 5.5.1"); the book itself was not
    /// available. Tolerance: half a unit of the last printed digit.
    #[test]
    fn friswell_example_5_5_1() {
        let bearing = JournalBearing {
            diameter: 0.100,
            width: 0.030,
            viscosity: 0.1,
            clearance_ratio: 0.1e-3 / 0.050,
        };
        let omega = 1500.0 * PI / 30.0;
        let eps = bearing.eccentricity_for_load(525.0, omega, 0.999).unwrap();
        let c = bearing.coefficients(eps, omega).unwrap();
        let k_printed = [["12.81", "16.39"], ["-25.06", "8.815"]];
        let d_printed = [["232.9", "-81.92"], ["-81.92", "294.9"]];
        for i in 0..2 {
            for j in 0..2 {
                assert_printed(
                    c.k[(i, j)] / 1e6,
                    k_printed[i][j],
                    &format!("k{i}{j} [MN/m]"),
                );
                assert_printed(
                    c.d[(i, j)] / 1e3,
                    d_printed[i][j],
                    &format!("d{i}{j} [kN s/m]"),
                );
            }
        }
    }
}

mod independent {
    use super::*;

    /// Gauss–Legendre nodes and weights on [−1, 1] (Newton iteration on the Legendre recurrence).
    fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
        let legendre = |x: f64| {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            let derivative = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            (p1, derivative)
        };
        (0..n)
            .map(|i| {
                let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
                for _ in 0..100 {
                    let (p, dp) = legendre(x);
                    let dx = p / dp;
                    x -= dx;
                    if dx.abs() < 1e-16 {
                        break;
                    }
                }
                let (_, dp) = legendre(x);
                (x, 2.0 / ((1.0 - x * x) * dp * dp))
            })
            .collect()
    }

    /// ∫ q dz over −L/2 ≤ z ≤ L/2 for q'' = 1, q(±L/2) = 0, solved by second-order finite
    /// differences (Thomas algorithm) and integrated by Simpson's rule.
    fn axial_unit_integral(length: f64, intervals: usize) -> f64 {
        assert!(intervals.is_multiple_of(2));
        let dz = length / intervals as f64;
        let n = intervals - 1; // interior nodes
        // (q_{i-1} − 2 q_i + q_{i+1}) / dz² = 1
        let (a, b, c) = (1.0, -2.0, 1.0);
        let mut c_prime = vec![0.0; n];
        let mut d_prime = vec![0.0; n];
        for i in 0..n {
            let rhs = dz * dz;
            let denom = if i == 0 { b } else { b - a * c_prime[i - 1] };
            c_prime[i] = c / denom;
            d_prime[i] = if i == 0 {
                rhs / denom
            } else {
                (rhs - a * d_prime[i - 1]) / denom
            };
        }
        let mut q = vec![0.0; n + 2];
        for i in (0..n).rev() {
            q[i + 1] = d_prime[i] - c_prime[i] * q[i + 2];
        }
        let mut sum = q[0] + q[n + 1];
        for (i, qi) in q.iter().enumerate().take(n + 1).skip(1) {
            sum += if i % 2 == 1 { 4.0 * qi } else { 2.0 * qi };
        }
        sum * dz / 3.0
    }

    /// Short-bearing oil film in a fixed (X, Y) frame of the bush. Journal centre at `pos`
    /// (relative to the bush centre) moving with `vel`; bush angle θ from +X towards +Y. The
    /// surfaces move with the angular speed sum `speed_sum` (positive from X towards Y).
    ///
    /// Film gap h = c − x cosθ − y sinθ; short-bearing Reynolds equation (circumferential
    /// pressure flow neglected): ∂/∂z(h³ ∂p/∂z) = 6μ·speed_sum·∂h/∂θ + 12μ·∂h/∂t, p(z = ±L/2) = 0.
    /// The film load per radian is P(θ) = ∫p dz and the force on the journal is
    /// F = −R ∫ P(θ) (cosθ, sinθ) dθ over the region where the film carries pressure.
    struct ShortFilm {
        radius: f64,
        clearance: f64,
        viscosity: f64,
        speed_sum: f64,
        /// ∫q dz for q'' = 1 (numerical; −L³/12 exactly).
        axial: f64,
        gauss: Vec<(f64, f64)>,
    }

    /// Where the film is integrated.
    #[derive(Clone, Copy)]
    enum Extent<'a> {
        /// Gümbel condition: only the arcs where P > 0, found afresh for every state.
        Gumbel,
        /// Signed pressure over given arcs (the π-film frozen at the equilibrium extent).
        Fixed(&'a [(f64, f64)]),
    }

    impl ShortFilm {
        fn new(bearing: &JournalBearing, speed_sum: f64) -> ShortFilm {
            let radius = 0.5 * bearing.diameter;
            ShortFilm {
                radius,
                clearance: bearing.clearance_ratio * radius,
                viscosity: bearing.viscosity,
                speed_sum,
                axial: axial_unit_integral(bearing.width, 40),
                gauss: gauss_legendre(16),
            }
        }

        fn line_pressure(&self, theta: f64, pos: Vector2<f64>, vel: Vector2<f64>) -> f64 {
            let (s, c) = theta.sin_cos();
            let h = self.clearance - pos.x * c - pos.y * s;
            let dh_dtheta = pos.x * s - pos.y * c;
            let dh_dt = -vel.x * c - vel.y * s;
            let rhs =
                6.0 * self.viscosity * self.speed_sum * dh_dtheta + 12.0 * self.viscosity * dh_dt;
            rhs / (h * h * h) * self.axial
        }

        /// Arcs (start < end, end − start ≤ 2π) where P(θ) > 0: sign changes on a 256-point
        /// grid, refined by bisection.
        fn positive_arcs(&self, pos: Vector2<f64>, vel: Vector2<f64>) -> Vec<(f64, f64)> {
            let n = 256;
            let p = |t: f64| self.line_pressure(t, pos, vel);
            let grid: Vec<f64> = (0..=n).map(|k| 2.0 * PI * k as f64 / n as f64).collect();
            let mut roots = Vec::new();
            for w in grid.windows(2) {
                let (mut a, mut b) = (w[0], w[1]);
                let (pa, pb) = (p(a), p(b));
                if pa == 0.0 {
                    roots.push(a);
                    continue;
                }
                if pa * pb >= 0.0 {
                    continue;
                }
                for _ in 0..200 {
                    let m = 0.5 * (a + b);
                    if m <= a || m >= b {
                        break;
                    }
                    if (p(m) > 0.0) == (pa > 0.0) {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                roots.push(0.5 * (a + b));
            }
            if roots.is_empty() {
                return if p(0.0) > 0.0 {
                    vec![(0.0, 2.0 * PI)]
                } else {
                    vec![]
                };
            }
            let m = roots.len();
            (0..m)
                .filter_map(|i| {
                    let start = roots[i];
                    let end = if i + 1 < m {
                        roots[i + 1]
                    } else {
                        roots[0] + 2.0 * PI
                    };
                    (p(0.5 * (start + end)) > 0.0).then_some((start, end))
                })
                .collect()
        }

        fn force(&self, pos: Vector2<f64>, vel: Vector2<f64>, extent: Extent) -> Vector2<f64> {
            let gumbel_arcs;
            let (arcs, clamp) = match extent {
                Extent::Gumbel => {
                    gumbel_arcs = self.positive_arcs(pos, vel);
                    (&gumbel_arcs[..], true)
                }
                Extent::Fixed(arcs) => (arcs, false),
            };
            let panels = 32;
            let mut f = Vector2::zeros();
            for &(a, b) in arcs {
                let width = (b - a) / panels as f64;
                for k in 0..panels {
                    let mid = a + (k as f64 + 0.5) * width;
                    for &(x, w) in &self.gauss {
                        let theta = mid + 0.5 * width * x;
                        let mut p = self.line_pressure(theta, pos, vel);
                        if clamp {
                            p = p.max(0.0);
                        }
                        let weight = 0.5 * width * w * p;
                        f -= Vector2::new(theta.cos(), theta.sin()) * weight;
                    }
                }
            }
            f * self.radius
        }

        /// Journal position at eccentricity ratio `eps` where the film force on the journal
        /// points along +`dir`: root of dir × F(α) with dir·F > 0 over the direction α of the
        /// displacement (scan, then bisection).
        fn equilibrium(&self, eps: f64, dir: Vector2<f64>) -> Vector2<f64> {
            let e = eps * self.clearance;
            let at = |alpha: f64| Vector2::new(alpha.cos(), alpha.sin()) * e;
            let g = |alpha: f64| {
                let f = self.force(at(alpha), Vector2::zeros(), Extent::Gumbel);
                (dir.x * f.y - dir.y * f.x, dir.dot(&f))
            };
            let n = 360;
            for k in 0..n {
                let mut a = 2.0 * PI * k as f64 / n as f64;
                let mut b = 2.0 * PI * (k + 1) as f64 / n as f64;
                let (ga, da) = g(a);
                let (gb, db) = g(b);
                if ga * gb > 0.0 || da <= 0.0 || db <= 0.0 {
                    continue;
                }
                for _ in 0..200 {
                    let m = 0.5 * (a + b);
                    if m <= a || m >= b {
                        break;
                    }
                    if (g(m).0 > 0.0) == (ga > 0.0) {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                return at(0.5 * (a + b));
            }
            panic!("no equilibrium found for eps {eps}");
        }

        /// k_ij = −∂F_i/∂ξ_j and d_ij = −∂F_i/∂ξ'_j (docs/model.md §7.1) by central differences
        /// about the static position.
        fn linearise(&self, pos: Vector2<f64>, extent: Extent) -> Coefficients {
            let dx = 1e-5 * self.clearance;
            let dv = dx * self.speed_sum.abs();
            let mut k = Matrix2::zeros();
            let mut d = Matrix2::zeros();
            for j in 0..2 {
                let mut step = Vector2::zeros();
                step[j] = dx;
                let df = self.force(pos + step, Vector2::zeros(), extent)
                    - self.force(pos - step, Vector2::zeros(), extent);
                k.set_column(j, &(-df / (2.0 * dx)));
                let mut vstep = Vector2::zeros();
                vstep[j] = dv;
                let df = self.force(pos, vstep, extent) - self.force(pos, -vstep, extent);
                d.set_column(j, &(-df / (2.0 * dv)));
            }
            Coefficients { k, d }
        }
    }

    /// Angle from `from` to `to`, positive from X towards Y.
    fn signed_angle(from: Vector2<f64>, to: Vector2<f64>) -> f64 {
        (from.x * to.y - from.y * to.x).atan2(from.dot(&to))
    }

    const OMEGA: f64 = 705.8; // differential planet journal speed at 6000 r/min (§11.3)

    /// The axial finite-difference solution integrates to Ocvirk's parabola, ∫(z² − L²/4)/2 dz
    /// = −L³/12 (exact for a 3-point scheme and Simpson's rule on a quadratic).
    #[test]
    fn axial_solution_is_ocvirk_parabola() {
        let length = 0.06;
        let integral = axial_unit_integral(length, 40);
        assert!(rel(integral, -length.powi(3) / 12.0) < 1e-12, "{integral}");
        let sum: f64 = gauss_legendre(16).iter().map(|&(_, w)| w).sum();
        assert!((sum - 2.0).abs() < 1e-14);
    }

    /// INDEPENDENT CHECK of §7.2/§7.3 (journal turning from u towards v): solve the
    /// short-bearing Reynolds equation numerically (axial finite differences, Gauss–Legendre
    /// quadrature over the Gümbel π-film with its boundary located numerically), find the
    /// static position whose film force points along +v, and differentiate the force by central
    /// differences. Frame: X = u, Y = v. Compared with `coefficients` (relative to the largest
    /// entry), the static load with `load_capacity` and the attitude angle with
    /// `attitude_angle`.
    ///
    /// Cavitation boundary: with a velocity (or position) perturbation the Gümbel boundary
    /// moves, here recomputed for every perturbed state. The pressure vanishes on that boundary,
    /// so the Leibniz boundary term of dF is zero and the moving-boundary coefficients equal the
    /// classical ones, which freeze the π-film at its equilibrium extent (see
    /// `fixed_extent_gives_the_same_coefficients`). Achieved agreement ≈1e-9 (1.8e-8 for K at
    /// ε = 0.9: the O(δ²) truncation of the central differences, δ = 1e-5·c); tolerance 1e-7.
    #[test]
    fn numerical_reynolds_reproduces_closed_forms() {
        let bearing = planet_bearing();
        let film = ShortFilm::new(&bearing, OMEGA);
        for eps in [0.1, 0.3, 0.5, 0.7, 0.9] {
            let v_hat = Vector2::new(0.0, 1.0);
            let pos = film.equilibrium(eps, v_hat);
            let f0 = film.force(pos, Vector2::zeros(), Extent::Gumbel);

            let w = bearing.load_capacity(eps, OMEGA).unwrap();
            assert!(
                rel(f0.norm(), w) < 1e-10,
                "eps {eps}: W {} vs {w}",
                f0.norm()
            );
            assert!(f0.x.abs() < 1e-10 * w);
            let phi = signed_angle(-v_hat, pos);
            let phi_ref = attitude_angle(eps).unwrap();
            assert!(
                (phi - phi_ref).abs() < 1e-10,
                "eps {eps}: phi {phi} vs {phi_ref}"
            );

            let numeric = film.linearise(pos, Extent::Gumbel);
            let closed = bearing.coefficients(eps, OMEGA).unwrap();
            assert_matrix_close(&numeric.k, &closed.k, 1e-7, &format!("K at eps {eps}"));
            assert_matrix_close(&numeric.d, &closed.d, 1e-7, &format!("D at eps {eps}"));
        }
    }

    /// The π-film frozen at its equilibrium extent (signed pressure integrated over the
    /// equilibrium arc) and the moving Gümbel boundary give the same linear coefficients.
    #[test]
    fn fixed_extent_gives_the_same_coefficients() {
        let bearing = planet_bearing();
        let film = ShortFilm::new(&bearing, OMEGA);
        for eps in [0.2, 0.6] {
            let pos = film.equilibrium(eps, Vector2::new(0.0, 1.0));
            let arcs = film.positive_arcs(pos, Vector2::zeros());
            assert_eq!(arcs.len(), 1);
            assert!((arcs[0].1 - arcs[0].0 - PI).abs() < 1e-12, "π-film");
            let moving = film.linearise(pos, Extent::Gumbel);
            let frozen = film.linearise(pos, Extent::Fixed(&arcs));
            assert_matrix_close(&moving.k, &frozen.k, 1e-8, "K moving vs frozen");
            assert_matrix_close(&moving.d, &frozen.d, 1e-8, "D moving vs frozen");
        }
    }

    /// Decision 3: with the surfaces turning from v towards u (clockwise here) the numerical
    /// film gives the mirrored coefficients, and the journal sits on the other side.
    #[test]
    fn numerical_reynolds_clockwise_is_mirrored() {
        let bearing = planet_bearing();
        let film = ShortFilm::new(&bearing, -OMEGA);
        for eps in [0.25, 0.65] {
            let v_hat = Vector2::new(0.0, 1.0);
            let pos = film.equilibrium(eps, v_hat);
            let phi = signed_angle(-v_hat, pos);
            assert!((phi + attitude_angle(eps).unwrap()).abs() < 1e-10);
            let numeric = film.linearise(pos, Extent::Gumbel);
            let closed = bearing.coefficients(eps, OMEGA).unwrap().mirrored();
            assert_matrix_close(&numeric.k, &closed.k, 1e-7, "mirrored K");
            assert_matrix_close(&numeric.d, &closed.d, 1e-7, "mirrored D");
        }
    }

    /// §7.5: load along an arbitrary direction of the body frame. `oriented(F0)`, with F0 the
    /// film force on the journal (= the force the planet exerts on the pin), reproduces the
    /// numerical coefficients taken directly in the body frame.
    #[test]
    fn numerical_reynolds_oriented_load() {
        let bearing = planet_bearing();
        let film = ShortFilm::new(&bearing, OMEGA);
        let eps = 0.4;
        let angle = 2.2_f64; // film force direction in the body frame [rad]
        let dir = Vector2::new(angle.cos(), angle.sin());
        let pos = film.equilibrium(eps, dir);
        let f0 = film.force(pos, Vector2::zeros(), Extent::Gumbel);
        let numeric = film.linearise(pos, Extent::Gumbel);
        let closed = bearing.coefficients(eps, OMEGA).unwrap().oriented(f0);
        assert_matrix_close(&numeric.k, &closed.k, 1e-7, "oriented K");
        assert_matrix_close(&numeric.d, &closed.d, 1e-7, "oriented D");
    }

    /// §7.3 limits as ε → 0 (from the closed forms: K*_uu ≈ 8ε, K*_vv ≈ 4ε, D*_uv ≈ −8ε), and
    /// the centred short bearing k_cross = πμωRL³/(4c³), d = πμRL³/(2c³) (classical Ocvirk
    /// result quoted in §7.3), checked at ε = 1e-6 where the O(ε²) corrections are ~1e-12.
    #[test]
    fn small_eccentricity_limits() {
        let eps = 1e-6;
        let c = dimensionless(eps).unwrap();
        assert!(rel(c.k[(0, 1)], PI) < 1e-10);
        assert!(rel(c.k[(1, 0)], -PI) < 1e-10);
        assert!(rel(c.d[(0, 0)], 2.0 * PI) < 1e-10);
        assert!(rel(c.d[(1, 1)], 2.0 * PI) < 1e-10);
        assert!(rel(c.k[(0, 0)] / eps, 8.0) < 1e-8);
        assert!(rel(c.k[(1, 1)] / eps, 4.0) < 1e-8);
        assert!(rel(c.d[(0, 1)] / eps, -8.0) < 1e-8);
        assert_eq!(c.d[(0, 1)], c.d[(1, 0)]);
        for x in [c.k[(0, 0)], c.k[(1, 1)], c.d[(0, 1)]] {
            assert!(x.abs() < 1e-5);
        }
        assert!(rel(load_function(eps).unwrap() / eps, PI) < 1e-10);
        assert!((attitude_angle(eps).unwrap() - PI / 2.0).abs() < 1e-5);

        let bearing = planet_bearing();
        let (mu, r, l) = (bearing.viscosity, 0.5 * bearing.diameter, bearing.width);
        let cl = bearing.clearance_ratio * r;
        let coeffs = bearing.coefficients(eps, OMEGA).unwrap();
        let k_cross = PI * mu * OMEGA * r * l.powi(3) / (4.0 * cl.powi(3));
        let damping = PI * mu * r * l.powi(3) / (2.0 * cl.powi(3));
        assert!(rel(coeffs.k[(0, 1)], k_cross) < 1e-10);
        assert!(rel(coeffs.k[(1, 0)], -k_cross) < 1e-10);
        assert!(rel(coeffs.d[(0, 0)], damping) < 1e-10);
        assert!(rel(coeffs.d[(1, 1)], damping) < 1e-10);
    }

    /// K* = f·a and D* = f·b with the load-normalised a_ij, b_ij of docs/model.md §7.2 (the [ROSS]
    /// `calculate_short_stiffness_matrix` / `calculate_short_damping_matrix` forms, which carry
    /// the 1/ε singularity that the §7.3 forms remove), to 1e-12 relative, and the Sommerfeld
    /// number S = (d/B)²/(πf).
    #[test]
    fn closed_forms_equal_load_normalised_forms() {
        for i in 1..100 {
            let e = i as f64 / 100.0;
            let e2 = e * e;
            let s = 1.0 - e2;
            let pi2 = PI * PI;
            let h0 = 1.0 / (pi2 * s + 16.0 * e2).powf(1.5);
            let root = (e * s.sqrt()).recip();
            let a = Matrix2::new(
                4.0 * h0 * (pi2 * (2.0 - e2) + 16.0 * e2),
                h0 * PI * (pi2 * s * s - 16.0 * e2 * e2) * root,
                -h0 * PI * (pi2 * s * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) * root,
                4.0 * h0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / s),
            );
            let b_uv = -8.0 * h0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2);
            let b = Matrix2::new(
                2.0 * PI * h0 * s.sqrt() * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / e,
                b_uv,
                b_uv,
                2.0 * PI * h0 * (pi2 * s * s + 48.0 * e2) * root,
            );
            let f = load_function(e).unwrap();
            let c = dimensionless(e).unwrap();
            for idx in 0..4 {
                assert!(rel(c.k[idx], f * a[idx]) < 1e-12, "K* at eps {e}");
                assert!(rel(c.d[idx], f * b[idx]) < 1e-12, "D* at eps {e}");
            }
            let som = sommerfeld(e, 0.08, 0.06).unwrap();
            assert!(rel(som, (0.08_f64 / 0.06).powi(2) / (PI * f)) < 1e-14);
        }
    }
}

mod regression {
    use super::*;

    /// Regression table of docs/model.md §7.3 [DER], columns K*uu, K*uv, K*vu, K*vv, D*uu, D*uv,
    /// D*vv, f(ε). Derived in the notes, not published: compared to the printed digits (half a
    /// unit of the last digit, i.e. ≤ 5e-5 relative for the 5-digit entries).
    #[test]
    fn regression_table_7_3() {
        #[rustfmt::skip]
        let table: [(f64, [&str; 8]); 6] = [
            (0.01, ["0.0800", "3.1416", "-3.1435", "0.0400", "6.2840", "-0.0800", "6.2862", "0.03142"]),
            (0.19, ["1.6180", "3.1226", "-3.8899", "0.9585", "6.5827", "-1.6220", "7.4422", "0.64961"]),
            (0.37, ["3.8178", "2.9895", "-6.7108", "3.4029", "7.5964", "-3.8520", "11.804", "1.62537"]),
            (0.55, ["8.3288", "2.2011", "-15.602", "13.082", "10.121", "-8.4861", "25.485", "3.87091"]),
            (0.73, ["23.438", "-3.8336", "-57.197", "77.786", "17.773", "-24.170", "88.954", "12.1267"]),
            (0.91, ["204.53", "-183.24", "-908.43", "2538.7", "76.479", "-213.73", "1373.9", "119.057"]),
        ];
        let names = ["K*uu", "K*uv", "K*vu", "K*vv", "D*uu", "D*uv", "D*vv", "f"];
        for (eps, row) in table {
            let c = dimensionless(eps).unwrap();
            let values = [
                c.k[(0, 0)],
                c.k[(0, 1)],
                c.k[(1, 0)],
                c.k[(1, 1)],
                c.d[(0, 0)],
                c.d[(0, 1)],
                c.d[(1, 1)],
                load_function(eps).unwrap(),
            ];
            for ((value, printed), name) in values.iter().zip(row).zip(names) {
                assert_printed(*value, printed, &format!("{name} at eps {eps}"));
            }
            assert_eq!(c.d[(1, 0)], c.d[(0, 1)]);
        }
    }

    /// Self-consistent ε of the docs/model.md §11.3 operating-point table [DER, derived in the
    /// notes, not published]. Speeds: 705.8 rad/s (planet) and 217.8 rad/s (star) at
    /// 6000 r/min, scaled linearly with the input speed for 3000 and 500 r/min (the kinematics
    /// are linear). Tolerance: ±0.01 for the two-decimal entries, ±0.001 for the three-decimal
    /// ones. The two values asked for explicitly are the ψ = 1‰ entries at 6000 r/min:
    /// planet 14.2 kN → 0.11, star 13.6 kN → 0.20.
    #[test]
    fn regression_table_11_3_self_consistent_eps() {
        let planet = planet_bearing();
        let star = JournalBearing {
            diameter: 0.110,
            width: 0.080,
            viscosity: 0.04,
            clearance_ratio: 0.001,
        };
        // (input r/min, planet load, star load, planet eps at psi = 0.1/1/2.5 ‰, star eps)
        type Row = (f64, f64, f64, [&'static str; 3], [&'static str; 3]);
        #[rustfmt::skip]
        let rows: [Row; 3] = [
            (500.0, 164.8e3, 163.7e3, ["0.16", "0.87", "0.95"], ["0.26", "0.90", "0.96"]),
            (3000.0, 27.5e3, 27.3e3, ["0.005", "0.34", "0.69"], ["0.009", "0.48", "0.77"]),
            (6000.0, 14.2e3, 13.6e3, ["0.001", "0.11", "0.45"], ["0.002", "0.20", "0.57"]),
        ];
        for (n_in, planet_load, star_load, planet_eps, star_eps) in rows {
            let scale = n_in / 6000.0;
            for (bearing, omega, load, expected) in [
                (planet, 705.8 * scale, planet_load, planet_eps),
                (star, 217.8 * scale, star_load, star_eps),
            ] {
                for (psi, printed) in [1e-4, 1e-3, 2.5e-3].into_iter().zip(expected) {
                    let b = JournalBearing {
                        clearance_ratio: psi,
                        ..bearing
                    };
                    let eps = b.eccentricity_for_load(load, omega, 0.999).unwrap();
                    let decimals = printed.split('.').nth(1).unwrap().len() as i32;
                    let tol = 10f64.powi(-decimals);
                    let reference: f64 = printed.parse().unwrap();
                    assert!(
                        (eps - reference).abs() <= tol,
                        "n_in {n_in}, psi {psi}, load {load}: eps {eps} vs {printed}"
                    );
                }
            }
        }
    }

    /// ε → W(ε) → ε round trip over (0, 1) to 1e-10 relative.
    #[test]
    fn eccentricity_load_round_trip() {
        let bearing = planet_bearing();
        let omega = 300.0;
        let mut grid = vec![1e-8, 1e-6, 1e-4, 1e-3];
        grid.extend((1..100).map(|i| i as f64 / 100.0));
        grid.extend([0.995, 0.999, 0.9999]);
        for eps in grid {
            let load = bearing.load_capacity(eps, omega).unwrap();
            let back = bearing.eccentricity_for_load(load, omega, 0.99999).unwrap();
            assert!(rel(back, eps) < 1e-10, "eps {eps} -> {back}");
        }
        // The bound itself is reachable.
        let load = bearing.load_capacity(0.9, omega).unwrap();
        let back = bearing.eccentricity_for_load(load, omega, 0.9).unwrap();
        assert!(rel(back, 0.9) < 1e-10);
    }
}

mod frames {
    use super::*;

    fn rotation(a: f64) -> Matrix2<f64> {
        Matrix2::new(a.cos(), -a.sin(), a.sin(), a.cos())
    }

    fn sample() -> Coefficients {
        planet_bearing().coefficients(0.37, 705.8).unwrap()
    }

    /// Decision 3 / §7.5: mirroring flips the signs of uv and vu of K and D, nothing else.
    #[test]
    fn mirroring_flips_off_diagonal_terms() {
        let c = sample();
        let m = c.mirrored();
        for (a, b) in [(&c.k, &m.k), (&c.d, &m.d)] {
            assert_eq!(b[(0, 0)], a[(0, 0)]);
            assert_eq!(b[(1, 1)], a[(1, 1)]);
            assert_eq!(b[(0, 1)], -a[(0, 1)]);
            assert_eq!(b[(1, 0)], -a[(1, 0)]);
        }
        assert_eq!(m.mirrored(), c);
    }

    /// A load along +v of the body frame leaves the (u, v) coefficients unchanged (any length).
    #[test]
    fn oriented_along_v_is_identity() {
        let c = sample();
        for length in [1.0, 2.5e4, 1e-3] {
            let o = c.oriented(Vector2::new(0.0, length));
            assert_matrix_close(&o.k, &c.k, 1e-15, "K");
            assert_matrix_close(&o.d, &c.d, 1e-15, "D");
        }
    }

    /// Orienting by the load R(a)·(0, 1) equals rotating the matrices: R(a)·K·R(a)ᵀ.
    #[test]
    fn oriented_by_rotated_load_rotates_matrices() {
        let c = sample();
        for a in [0.3, -1.2, 2.0, PI, 4.5] {
            let r = rotation(a);
            let o = c.oriented(r * Vector2::new(0.0, 3.0));
            assert_matrix_close(&o.k, &(r * c.k * r.transpose()), 1e-14, "K");
            assert_matrix_close(&o.d, &(r * c.d * r.transpose()), 1e-14, "D");
        }
        // û = v̂ rotated by −90°: a load along −u of the bearing frame (body −X) puts u along +Y.
        let o = c.oriented(Vector2::new(-1.0, 0.0));
        assert!((o.k[(1, 1)] - c.k[(0, 0)]).abs() <= 1e-14 * c.k.amax());
    }

    /// Decision 4: the rotation-invariant part is k_iso·I + k_skew·J, commutes with every
    /// rotation, and does not depend on the load direction.
    #[test]
    fn rotation_invariant_part_commutes_with_rotations() {
        let c = sample();
        let inv = c.rotation_invariant();
        let j = Matrix2::new(0.0, -1.0, 1.0, 0.0);
        let k_iso = 0.5 * (c.k[(0, 0)] + c.k[(1, 1)]);
        let k_skew = 0.5 * (c.k[(1, 0)] - c.k[(0, 1)]);
        assert_matrix_close(
            &inv.k,
            &(Matrix2::identity() * k_iso + j * k_skew),
            1e-15,
            "K",
        );
        let d_iso = 0.5 * (c.d[(0, 0)] + c.d[(1, 1)]);
        assert_matrix_close(
            &inv.d,
            &(Matrix2::identity() * d_iso),
            1e-15,
            "D (symmetric)",
        );
        for a in [0.1, 1.0, 2.5, -0.7] {
            let r = rotation(a);
            assert_matrix_close(&(r * inv.k), &(inv.k * r), 1e-14, "K commutes");
            assert_matrix_close(&(r * inv.d), &(inv.d * r), 1e-14, "D commutes");
            let rotated = c.oriented(r * Vector2::new(0.0, 1.0)).rotation_invariant();
            assert_matrix_close(&rotated.k, &inv.k, 1e-14, "K invariant");
            assert_matrix_close(&rotated.d, &inv.d, 1e-14, "D invariant");
        }
    }
}

mod errors {
    use super::*;

    #[test]
    fn bad_eccentricity_is_a_typed_error() {
        let bearing = planet_bearing();
        for eps in [0.0, 1.0, 1.2, -0.1, f64::NAN, f64::INFINITY] {
            let is_ecc = |r: Result<(), BearingError>| match r {
                Err(BearingError::Eccentricity(e)) => e.to_bits() == eps.to_bits(),
                _ => false,
            };
            assert!(is_ecc(load_function(eps).map(drop)), "{eps}");
            assert!(is_ecc(attitude_angle(eps).map(drop)));
            assert!(is_ecc(sommerfeld(eps, 0.08, 0.06).map(drop)));
            assert!(is_ecc(dimensionless(eps).map(drop)));
            assert!(is_ecc(bearing.coefficients(eps, 100.0).map(drop)));
            assert!(is_ecc(bearing.load_capacity(eps, 100.0).map(drop)));
        }
        let text = load_function(1.2).unwrap_err().to_string();
        assert!(text.contains("eccentricity ratio 1.2"), "{text}");
        assert!(text.contains("0 < eps < 1"), "{text}");
        let text = dimensionless(f64::NAN).unwrap_err().to_string();
        assert!(
            text.contains("NaN") && text.contains("0 < eps < 1"),
            "{text}"
        );
    }

    #[test]
    fn bad_bearing_fields_name_the_field() {
        let good = planet_bearing();
        let cases = [
            (
                "viscosity",
                JournalBearing {
                    viscosity: -0.04,
                    ..good
                },
            ),
            (
                "viscosity",
                JournalBearing {
                    viscosity: f64::NAN,
                    ..good
                },
            ),
            (
                "diameter",
                JournalBearing {
                    diameter: 0.0,
                    ..good
                },
            ),
            (
                "width",
                JournalBearing {
                    width: f64::INFINITY,
                    ..good
                },
            ),
            (
                "clearance_ratio",
                JournalBearing {
                    clearance_ratio: -1e-3,
                    ..good
                },
            ),
        ];
        for (field, bearing) in cases {
            let results = [
                bearing.validate().map(drop),
                bearing.coefficients(0.3, 100.0).map(drop),
                bearing.load_capacity(0.3, 100.0).map(drop),
                bearing.eccentricity_for_load(1e3, 100.0, 0.99).map(drop),
            ];
            for r in results {
                match r {
                    Err(BearingError::Invalid { name, .. }) => assert_eq!(name, field),
                    other => panic!("{field}: expected Invalid, got {other:?}"),
                }
            }
        }
        let text = JournalBearing {
            viscosity: -0.04,
            ..good
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert_eq!(
            text,
            "viscosity = -0.04 is outside the allowed range 0 < viscosity < inf"
        );
        assert!(matches!(
            sommerfeld(0.3, -1.0, 0.06),
            Err(BearingError::Invalid {
                name: "diameter",
                ..
            })
        ));
    }

    #[test]
    fn bad_load_speed_and_bound() {
        let b = planet_bearing();
        let invalid = |r: Result<f64, BearingError>, field: &str| matches!(r, Err(BearingError::Invalid { name, .. }) if name == field);
        assert!(invalid(b.eccentricity_for_load(0.0, 100.0, 0.99), "load"));
        assert!(invalid(b.eccentricity_for_load(-5.0, 100.0, 0.99), "load"));
        assert!(invalid(
            b.eccentricity_for_load(f64::NAN, 100.0, 0.99),
            "load"
        ));
        assert!(invalid(b.eccentricity_for_load(1e3, 0.0, 0.99), "omega"));
        assert!(invalid(
            b.eccentricity_for_load(1e3, f64::NAN, 0.99),
            "omega"
        ));
        assert!(invalid(b.eccentricity_for_load(1e3, 100.0, 1.0), "max_eps"));
        assert!(invalid(
            b.eccentricity_for_load(1e3, 100.0, f64::NAN),
            "max_eps"
        ));
        assert!(invalid(b.coefficients(0.3, -1.0).map(|c| c.k[0]), "omega"));
        assert!(invalid(b.load_capacity(0.3, f64::NAN), "omega"));

        // More than the film can carry at max_eps.
        let capacity = b.load_capacity(0.5, 100.0).unwrap();
        let err = b
            .eccentricity_for_load(1.01 * capacity, 100.0, 0.5)
            .unwrap_err();
        assert_eq!(
            err,
            BearingError::NoEquilibrium {
                load: 1.01 * capacity,
                omega: 100.0,
                max_eps: 0.5
            }
        );
        let text = err.to_string();
        assert!(text.contains("no eccentricity in (0, 0.5)") && text.contains("100 rad/s"));

        let c = b.coefficients(0.3, 100.0).unwrap();
        assert!(matches!(
            c.try_oriented(Vector2::zeros()),
            Err(BearingError::Invalid { name: "load", .. })
        ));
    }
}

/// Operating data of the film (theory manual §7.7): Petroff's limit and an independent numerical
/// quadrature of Ocvirk's short-bearing pressure field (NACA TN 2808, 1952).
mod film {
    use super::*;

    /// Petroff (1883): a concentric journal's friction torque is 2π μ ω R³ L / c; the short
    /// film tends to it as ε → 0 (its Poiseuille part vanishes with ε).
    #[test]
    fn friction_tends_to_petroff_as_the_eccentricity_vanishes() {
        let b = planet_bearing();
        let omega = 700.0;
        let (r, l) = (0.5 * b.diameter, b.width);
        let c = b.clearance_ratio * r;
        let petroff = 2.0 * PI * b.viscosity * omega * r.powi(3) * l / c;
        let f = b
            .film(1e-7, omega, b.load_capacity(1e-7, omega).unwrap())
            .unwrap();
        assert!(
            rel(f.friction_torque, petroff) < 1e-9,
            "{} vs {petroff}",
            f.friction_torque
        );
        assert!(rel(f.friction_power, petroff * omega) < 1e-9);
        assert!((f.min_film_thickness - c).abs() < 2e-7 * c);
    }

    /// Ocvirk's field p = 3μω/c² (L²/4 − z²) ε sinθ/(1 + ε cosθ)³ on the π-film, integrated
    /// numerically (midpoint rule, 4000 × 200 cells): its largest value is the closed-form p_max at
    /// θ_m, its resultant the load W = μωB³f(ε)/(2ψ²d) of `load_capacity`, the flow out of both
    /// ends −h³/(12μ) ∂p/∂z the closed-form ε ω R c L, and the journal's shear μU/h over the whole
    /// circumference plus (h/2R) ∂p/∂θ over the film the closed-form friction torque.
    #[test]
    fn closed_forms_match_a_quadrature_of_the_ocvirk_field() {
        let b = planet_bearing();
        let omega = 500.0;
        let (r, l, mu) = (0.5 * b.diameter, b.width, b.viscosity);
        let c = b.clearance_ratio * r;
        for eps in [0.2, 0.5, 0.8, 0.95] {
            let w = b.load_capacity(eps, omega).unwrap();
            let f = b.film(eps, omega, w).unwrap();
            let g = |t: f64| eps * t.sin() / (1.0 + eps * t.cos()).powi(3);
            let p = |t: f64, z: f64| 3.0 * mu * omega / (c * c) * (l * l / 4.0 - z * z) * g(t);
            let (nt, nz) = (4000, 200);
            let (dt, dz) = (PI / nt as f64, l / nz as f64);
            let (mut fx, mut fy, mut pmax, mut theta_at_max) = (0.0, 0.0, 0.0f64, 0.0);
            let mut poiseuille = 0.0;
            for i in 0..nt {
                let t = (i as f64 + 0.5) * dt;
                let h = c * (1.0 + eps * t.cos());
                // ∂p/∂θ at z, by a central difference of the closed field.
                let dg = (g(t + 1e-7) - g(t - 1e-7)) / 2e-7;
                for k in 0..nz {
                    let z = -0.5 * l + (k as f64 + 0.5) * dz;
                    let pv = p(t, z);
                    fx += pv * t.cos() * r * dt * dz;
                    fy += pv * t.sin() * r * dt * dz;
                    let dpdt = 3.0 * mu * omega / (c * c) * (l * l / 4.0 - z * z) * dg;
                    poiseuille += h / (2.0 * r) * dpdt * r * dt * dz;
                }
                let mid = p(t, 0.0);
                if mid > pmax {
                    pmax = mid;
                    theta_at_max = t;
                }
            }
            // The midpoint rule overestimates ∫(L²/4 − z²)dz by the relative 1/(2 nz²) = 1.25e-5.
            assert!(
                rel(fx.hypot(fy), w) < 5e-5,
                "eps {eps}: load {} vs {w}",
                fx.hypot(fy)
            );
            assert!(
                rel(pmax, f.max_pressure) < 1e-6,
                "eps {eps}: p_max {pmax} vs {}",
                f.max_pressure
            );
            assert!(
                (theta_at_max - f.max_pressure_angle).abs() < 2.0 * dt,
                "eps {eps}"
            );
            // Side flow: q_z = −h³/(12μ) ∂p/∂z at z = L/2, both ends.
            let mut q = 0.0;
            for i in 0..nt {
                let t = (i as f64 + 0.5) * dt;
                let h = c * (1.0 + eps * t.cos());
                let dpdz = 3.0 * mu * omega / (c * c) * (-l) * g(t);
                q += 2.0 * (-h.powi(3) / (12.0 * mu) * dpdz) * r * dt;
            }
            assert!(
                rel(q, f.side_flow) < 1e-6,
                "eps {eps}: side flow {q} vs {}",
                f.side_flow
            );
            // Friction: Couette over the whole circumference.
            let n2 = 8000;
            let d2 = 2.0 * PI / n2 as f64;
            let mut couette = 0.0;
            for i in 0..n2 {
                let t = (i as f64 + 0.5) * d2;
                couette += mu * omega * r / (c * (1.0 + eps * t.cos())) * r * d2 * l;
            }
            let torque = r * (couette + poiseuille);
            assert!(
                rel(torque, f.friction_torque) < 1e-4,
                "eps {eps}: friction {torque} vs {}",
                f.friction_torque
            );
            assert!((f.min_film_thickness - c * (1.0 - eps)).abs() < 1e-15);
        }
    }
}
