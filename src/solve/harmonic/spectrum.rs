//! Mesh-force spectra: the 2-D Fourier coefficients of a real signal on the harmonic box and
//! their separable evaluation on the torus grid (max, min and mean absolute deviation).

use super::cmat::CMat;
use super::{C, TORUS_POINTS_PER_PERIOD, ZERO};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// 2-D Fourier coefficients c_pq of a real signal Σ c_pq e^{iΩ_pq t}, |p| ≤ p_max, |q| ≤ q_max.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    pub(super) p_max: usize,
    pub(super) q_max: usize,
    pub(super) coeffs: Vec<C>,
}

impl Spectrum {
    pub(super) fn zeros(p_max: usize, q_max: usize) -> Spectrum {
        Spectrum {
            p_max,
            q_max,
            coeffs: vec![ZERO; (2 * p_max + 1) * (2 * q_max + 1)],
        }
    }

    pub(super) fn idx(&self, p: i32, q: i32) -> Option<usize> {
        let (pm, qm) = (self.p_max as i32, self.q_max as i32);
        if p.abs() > pm || q.abs() > qm {
            None
        } else {
            Some(((p + pm) * (2 * qm + 1) + (q + qm)) as usize)
        }
    }

    pub fn p_max(&self) -> usize {
        self.p_max
    }

    pub fn q_max(&self) -> usize {
        self.q_max
    }

    /// Coefficient of e^{i(pω1+qω2)t}; zero outside the box.
    pub fn get(&self, p: i32, q: i32) -> C {
        self.idx(p, q).map(|i| self.coeffs[i]).unwrap_or(ZERO)
    }

    /// Time average (the (0,0) coefficient).
    pub fn mean(&self) -> f64 {
        self.get(0, 0).re
    }

    /// Time average of the square (Parseval).
    pub fn mean_square(&self) -> f64 {
        self.coeffs.iter().map(|c| c.norm_sqr()).sum()
    }

    /// Σ a_i s_i of spectra of the same orders (terms with a_i = 0 are left out, so that a
    /// combination with a single non-zero term reproduces it exactly). Panics on spectra of
    /// different orders (a programming error: they come from one solve).
    pub fn combination(first: &Spectrum, terms: &[(&Spectrum, f64)]) -> Spectrum {
        let mut out = first.clone();
        for (sp, a) in terms {
            assert!(
                sp.p_max == first.p_max && sp.q_max == first.q_max,
                "spectra of different orders"
            );
            if *a == 0.0 {
                continue;
            }
            for (o, c) in out.coeffs.iter_mut().zip(&sp.coeffs) {
                *o += c * *a;
            }
        }
        out
    }

    /// Max and min of the signal on the torus grid of its orders (20 points per period of the
    /// highest order in each direction, decision 10), as `SteadyState::mesh_stats` has them.
    pub fn extremes(&self) -> (f64, f64) {
        let (max, min, _) = TorusGrid::shared(self.p_max, self.q_max).extremes(self, 0.0);
        (max, min)
    }

    /// Time average of the square of the fluctuating part (Parseval without (0,0), summed
    /// directly: no cancellation against the mean).
    pub fn dynamic_mean_square(&self) -> f64 {
        let c = self.idx(0, 0).expect("(0,0) is in every box");
        self.coeffs
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != c)
            .map(|(_, z)| z.norm_sqr())
            .sum()
    }
}

/// Separable evaluation of a real 2-D Fourier series on the grid θ1 = 2πa/N1, θ2 = 2πb/N2.
/// The fast direction (larger order) is summed first as a small complex product, the slow one
/// (using conjugate symmetry, orders 0..) as one real matrix product.
pub(super) struct TorusGrid {
    /// True when p is the fast direction.
    p_fast: bool,
    fast: usize,
    slow: usize,
    /// e^{ikθ_a}, N_fast × (2 fast + 1), as real and imaginary parts.
    e_fast: CMat,
    /// [c_l cos lθ_b ; −c_l sin lθ_b], 2(slow+1) × N_slow, c_0 = 1, c_l = 2.
    b_slow: DMatrix<f64>,
}

/// Grids by their orders (p_max, q_max).
type GridCache = Vec<((usize, usize), std::rc::Rc<TorusGrid>)>;

thread_local! {
    /// Grids already built on this thread, by (p_max, q_max): a sweep evaluates thousands of
    /// spectra of the same orders, and the grid's trigonometric tables cost about as much as
    /// one evaluation.
    static GRIDS: std::cell::RefCell<GridCache> =
        const { std::cell::RefCell::new(Vec::new()) };
}

impl TorusGrid {
    /// The grid for these orders, built once per thread.
    pub(super) fn shared(p_max: usize, q_max: usize) -> std::rc::Rc<TorusGrid> {
        GRIDS.with(|grids| {
            let mut grids = grids.borrow_mut();
            if let Some((_, g)) = grids.iter().find(|(k, _)| *k == (p_max, q_max)) {
                return g.clone();
            }
            let g = std::rc::Rc::new(TorusGrid::new(p_max, q_max));
            grids.push(((p_max, q_max), g.clone()));
            g
        })
    }

    pub(super) fn new(p_max: usize, q_max: usize) -> TorusGrid {
        let p_fast = p_max >= q_max;
        let (fast, slow) = if p_fast {
            (p_max, q_max)
        } else {
            (q_max, p_max)
        };
        let nf = TORUS_POINTS_PER_PERIOD * fast.max(1);
        let ns = TORUS_POINTS_PER_PERIOD * slow.max(1);
        let mut e_fast = CMat::zeros(nf, 2 * fast + 1);
        for a in 0..nf {
            let th = 2.0 * PI * a as f64 / nf as f64;
            for k in 0..=2 * fast {
                let ang = (k as f64 - fast as f64) * th;
                e_fast.re[(a, k)] = ang.cos();
                e_fast.im[(a, k)] = ang.sin();
            }
        }
        let mut b_slow = DMatrix::zeros(2 * (slow + 1), ns);
        for b in 0..ns {
            let th = 2.0 * PI * b as f64 / ns as f64;
            for l in 0..=slow {
                let c = if l == 0 { 1.0 } else { 2.0 };
                let ang = l as f64 * th;
                b_slow[(l, b)] = c * ang.cos();
                b_slow[(slow + 1 + l, b)] = -c * ang.sin();
            }
        }
        TorusGrid {
            p_fast,
            fast,
            slow,
            e_fast,
            b_slow,
        }
    }

    /// (max, min, mean |F − F_s|) over the grid.
    pub(super) fn extremes(&self, sp: &Spectrum, fs: f64) -> (f64, f64, f64) {
        let (f, s) = (self.fast as i32, self.slow as i32);
        // Coefficients c(k_fast, l_slow) for l = 0..=slow.
        let mut coef = CMat::zeros(2 * self.fast + 1, self.slow + 1);
        for k in -f..=f {
            for l in 0..=s {
                let z = if self.p_fast {
                    sp.get(k, l)
                } else {
                    sp.get(l, k)
                };
                coef.re[((k + f) as usize, l as usize)] = z.re;
                coef.im[((k + f) as usize, l as usize)] = z.im;
            }
        }
        // G_l(θ_fast) = Σ_k c(k, l) e^{ikθ}; F = Σ_l c_l Re(e^{ilθ_slow} G_l).
        let g = self.e_fast.mul(&coef);
        let nf = g.re.nrows();
        let ns1 = self.slow + 1;
        let mut gg = DMatrix::zeros(nf, 2 * ns1);
        gg.view_mut((0, 0), (nf, ns1)).copy_from(&g.re);
        gg.view_mut((0, ns1), (nf, ns1)).copy_from(&g.im);
        let vals = &gg * &self.b_slow;
        // Lane-wise reductions (vectorizable).
        const L: usize = 8;
        let data = vals.as_slice();
        let mut mx = [f64::NEG_INFINITY; L];
        let mut mn = [f64::INFINITY; L];
        let mut ab = [0.0; L];
        let chunks = data.chunks_exact(L);
        let rest = chunks.remainder();
        for ch in chunks {
            for l in 0..L {
                let v = ch[l];
                mx[l] = if v > mx[l] { v } else { mx[l] };
                mn[l] = if v < mn[l] { v } else { mn[l] };
                ab[l] += (v - fs).abs();
            }
        }
        let mut max = mx.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut min = mn.iter().copied().fold(f64::INFINITY, f64::min);
        let mut abs: f64 = ab.iter().sum();
        for &v in rest {
            max = max.max(v);
            min = min.min(v);
            abs += (v - fs).abs();
        }
        (max, min, abs / data.len() as f64)
    }
}
