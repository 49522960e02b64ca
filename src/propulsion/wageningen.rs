//! Open-water thrust and torque coefficients of the Wageningen B-screw series (fixed-pitch
//! propellers, first quadrant): the regression polynomials of Oosterveld & van Oossanen,
//! "Further computer-analyzed data of the Wageningen B-screw series", International
//! Shipbuilding Progress 22 (1975), as tabulated by Bernitsas, Ray & Kinley, "KT, KQ and
//! efficiency curves for the Wageningen B-series propellers", University of Michigan report
//! 237 (1981), Tables I and II (Reynolds number 2·10⁶):
//!
//! K = Σ C · J^s · (P/D)^t · (A_E/A_0)^u · Z^v
//!
//! Range of the regression: 0.5 ≤ P/D ≤ 1.4, 0.30 ≤ A_E/A_0 ≤ 1.05, 2 ≤ Z ≤ 7.

/// (C, s, t, u, v) of K_T: 39 terms.
pub const KT_TERMS: [(f64, i32, i32, i32, i32); 39] = [
    (0.00880496, 0, 0, 0, 0),
    (-0.204554, 1, 0, 0, 0),
    (0.166351, 0, 1, 0, 0),
    (0.158114, 0, 2, 0, 0),
    (-0.147581, 2, 0, 1, 0),
    (-0.481497, 1, 1, 1, 0),
    (0.415437, 0, 2, 1, 0),
    (0.0144043, 0, 0, 0, 1),
    (-0.0530054, 2, 0, 0, 1),
    (0.0143481, 0, 1, 0, 1),
    (0.0606826, 1, 1, 0, 1),
    (-0.0125894, 0, 0, 1, 1),
    (0.0109689, 1, 0, 1, 1),
    (-0.133698, 0, 3, 0, 0),
    (0.00638407, 0, 6, 0, 0),
    (-0.00132718, 2, 6, 0, 0),
    (0.168496, 3, 0, 1, 0),
    (-0.0507214, 0, 0, 2, 0),
    (0.0854559, 2, 0, 2, 0),
    (-0.0504475, 3, 0, 2, 0),
    (0.010465, 1, 6, 2, 0),
    (-0.00648272, 2, 6, 2, 0),
    (-0.00841728, 0, 3, 0, 1),
    (0.0168424, 1, 3, 0, 1),
    (-0.00102296, 3, 3, 0, 1),
    (-0.0317791, 0, 3, 1, 1),
    (0.018604, 1, 0, 2, 1),
    (-0.00410798, 0, 2, 2, 1),
    (-0.000606848, 0, 0, 0, 2),
    (-0.0049819, 1, 0, 0, 2),
    (0.0025983, 2, 0, 0, 2),
    (-0.000560528, 3, 0, 0, 2),
    (-0.00163652, 1, 2, 0, 2),
    (-0.000328787, 1, 6, 0, 2),
    (0.000116502, 2, 6, 0, 2),
    (0.000690904, 0, 0, 1, 2),
    (0.00421749, 0, 3, 1, 2),
    (0.0000565229, 3, 6, 1, 2),
    (-0.00146564, 0, 3, 2, 2),
];

/// (C, s, t, u, v) of K_Q: 47 terms.
pub const KQ_TERMS: [(f64, i32, i32, i32, i32); 47] = [
    (0.00379368, 0, 0, 0, 0),
    (0.00886523, 2, 0, 0, 0),
    (-0.032241, 1, 1, 0, 0),
    (0.00344778, 0, 2, 0, 0),
    (-0.0408811, 0, 1, 1, 0),
    (-0.108009, 1, 1, 1, 0),
    (-0.0885381, 2, 1, 1, 0),
    (0.188561, 0, 2, 1, 0),
    (-0.00370871, 1, 0, 0, 1),
    (0.00513696, 0, 1, 0, 1),
    (0.0209449, 1, 1, 0, 1),
    (0.00474319, 2, 1, 0, 1),
    (-0.00723408, 2, 0, 1, 1),
    (0.00438388, 1, 1, 1, 1),
    (-0.0269403, 0, 2, 1, 1),
    (0.0558082, 3, 0, 1, 0),
    (0.0161886, 0, 3, 1, 0),
    (0.00318086, 1, 3, 1, 0),
    (0.015896, 0, 0, 2, 0),
    (0.0471729, 1, 0, 2, 0),
    (0.0196283, 3, 0, 2, 0),
    (-0.0502782, 0, 1, 2, 0),
    (-0.030055, 3, 1, 2, 0),
    (0.0417122, 2, 2, 2, 0),
    (-0.0397722, 0, 3, 2, 0),
    (-0.00350024, 0, 6, 2, 0),
    (-0.0106854, 3, 0, 0, 1),
    (0.00110903, 3, 3, 0, 1),
    (-0.000313912, 0, 6, 0, 1),
    (0.0035985, 3, 0, 1, 1),
    (-0.00142121, 0, 6, 1, 1),
    (-0.00383637, 1, 0, 2, 1),
    (0.0126803, 0, 2, 2, 1),
    (-0.00318278, 2, 3, 2, 1),
    (0.00334268, 0, 6, 2, 1),
    (-0.00183491, 1, 1, 0, 2),
    (0.000112451, 3, 2, 0, 2),
    (-0.0000297228, 3, 6, 0, 2),
    (0.000269551, 1, 0, 1, 2),
    (0.00083265, 2, 0, 1, 2),
    (0.00155334, 0, 2, 1, 2),
    (0.000302683, 0, 6, 1, 2),
    (-0.0001843, 0, 0, 2, 2),
    (-0.000425399, 0, 3, 2, 2),
    (0.0000869243, 3, 3, 2, 2),
    (-0.0004659, 0, 6, 2, 2),
    (0.0000554194, 1, 6, 2, 2),
];

/// A B-series propeller: pitch ratio P/D, blade-area ratio A_E/A_0, blade count Z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BSeries {
    pub pitch_ratio: f64,
    pub blade_area_ratio: f64,
    pub blades: f64,
}

fn evaluate(terms: &[(f64, i32, i32, i32, i32)], p: &BSeries, j: f64) -> f64 {
    terms
        .iter()
        .map(|&(c, s, t, u, v)| {
            c * j.powi(s) * p.pitch_ratio.powi(t) * p.blade_area_ratio.powi(u) * p.blades.powi(v)
        })
        .sum()
}

impl BSeries {
    /// K_T at advance ratio J.
    pub fn kt(&self, j: f64) -> f64 {
        evaluate(&KT_TERMS, self, j)
    }

    /// K_Q at advance ratio J.
    pub fn kq(&self, j: f64) -> f64 {
        evaluate(&KQ_TERMS, self, j)
    }

    /// Open-water efficiency η_0 = J K_T / (2π K_Q).
    pub fn efficiency(&self, j: f64) -> f64 {
        j * self.kt(j) / (2.0 * std::f64::consts::PI * self.kq(j))
    }

    /// The advance ratio of zero thrust (bisection on [0, 2]).
    pub fn zero_thrust_advance(&self) -> f64 {
        let (mut lo, mut hi) = (0.0, 2.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.kt(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
