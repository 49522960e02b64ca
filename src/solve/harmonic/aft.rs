//! Alternating frequency–time transforms on the 2-torus (Cameron & Griffin 1989, extended to two
//! incommensurate frequencies): the half-box coefficients of a real quasi-periodic signal to its
//! samples on an N1 × N2 grid of the phases (θ1, θ2) = (ω1 t, ω2 t), and back.
//!
//! A signal Σ_pq c_pq e^{i(pθ1 + qθ2)} with c_{−p,−q} = conj(c_pq) is real; its samples are
//! f(a, b) = Re t_0(b) + 2 Σ_{p>0} Re[e^{ipθ1_a} t_p(b)] with t_p(b) = Σ_q c_pq e^{iqθ2_b}, so only
//! the half p ≥ 0 of the partial sums is formed. The transform back is the grid mean of
//! f e^{−i(pθ1 + qθ2)}, exact for a signal inside the box when N1 > 2P and N2 > 2Q; the
//! piecewise-linear mesh forces have every order, and what lies beyond the grid folds back
//! (aliasing), small when the grid is several times the box.

use super::problem::Grid;
use super::{C, ZERO};
use std::f64::consts::PI;

/// The transforms between one half box and one sample grid.
pub(super) struct Aft {
    grid: Grid,
    /// Samples per period in θ1 and θ2.
    pub(super) n: [usize; 2],
    omega: [f64; 2],
    /// e^{ipθ1_a}, p = 0..=P: row a, (P+1) per row.
    e1: Vec<C>,
    /// e^{iqθ2_b}, q = −Q..=Q: row b, (2Q+1) per row.
    e2: Vec<C>,
}

impl Aft {
    pub(super) fn new(grid: Grid, n: [usize; 2], omega: [f64; 2]) -> Aft {
        let e1 = (0..n[0])
            .flat_map(|a| {
                let th = 2.0 * PI * a as f64 / n[0] as f64;
                (0..=grid.p).map(move |p| C::from_polar(1.0, p as f64 * th))
            })
            .collect();
        let e2 = (0..n[1])
            .flat_map(|b| {
                let th = 2.0 * PI * b as f64 / n[1] as f64;
                (-(grid.q as i32)..=grid.q as i32).map(move |q| C::from_polar(1.0, q as f64 * th))
            })
            .collect();
        Aft {
            grid,
            n,
            omega,
            e1,
            e2,
        }
    }

    /// Number of samples, N1·N2 (row a holds N2 samples of θ2 at θ1_a).
    pub(super) fn len(&self) -> usize {
        self.n[0] * self.n[1]
    }

    /// The phase of the sample index along stage `stage`'s direction: θ = 2π·index/N.
    pub(super) fn stage_index(&self, sample: usize, stage: usize) -> usize {
        if stage == 0 {
            sample / self.n[1]
        } else {
            sample % self.n[1]
        }
    }

    /// Samples of the signal whose half-box coefficients are `half[hh·stride + col]` (block 0
    /// taken as real), or of its time derivative (each coefficient times iΩ_pq).
    pub(super) fn to_samples(
        &self,
        half: &[C],
        stride: usize,
        col: usize,
        derivative: bool,
        out: &mut [f64],
    ) {
        let g = self.grid;
        let (pp, nq) = (g.p + 1, g.nq);
        // Coefficients c_pq for p ≥ 0, all q: (p, q) from the half box or as the conjugate of
        // its partner (−p, −q) when p = 0, q < 0.
        let mut c = vec![ZERO; pp * nq];
        for hh in 0..g.nh() {
            let (p, q) = g.pq(g.center + hh);
            let mut v = half[hh * stride + col];
            if hh == 0 {
                v.im = 0.0;
            }
            if derivative {
                v *= C::new(0.0, p as f64 * self.omega[0] + q as f64 * self.omega[1]);
            }
            c[p as usize * nq + (q + g.q as i32) as usize] = v;
            if p == 0 && q > 0 {
                c[(g.q as i32 - q) as usize] = v.conj();
            }
        }
        let n2 = self.n[1];
        let mut t = vec![ZERO; pp * n2];
        for p in 0..pp {
            let row = &c[p * nq..(p + 1) * nq];
            for b in 0..n2 {
                let e = &self.e2[b * nq..(b + 1) * nq];
                t[p * n2 + b] = row.iter().zip(e).map(|(x, y)| x * y).sum();
            }
        }
        for a in 0..self.n[0] {
            let e = &self.e1[a * pp..(a + 1) * pp];
            let o = &mut out[a * n2..(a + 1) * n2];
            for (b, ob) in o.iter_mut().enumerate() {
                let mut s = 0.0;
                for p in 1..pp {
                    let z = t[p * n2 + b];
                    s += e[p].re * z.re - e[p].im * z.im;
                }
                *ob = t[b].re + 2.0 * s;
            }
        }
    }

    /// The half-box coefficients of a sampled real signal into `half[hh·stride + col]`.
    pub(super) fn to_half_box(&self, samples: &[f64], half: &mut [C], stride: usize, col: usize) {
        let g = self.grid;
        let (pp, nq) = (g.p + 1, g.nq);
        let (n1, n2) = (self.n[0], self.n[1]);
        // s(a, q) = Σ_b f(a, b) e^{−iqθ2_b}.
        let mut s = vec![ZERO; n1 * nq];
        for a in 0..n1 {
            let f = &samples[a * n2..(a + 1) * n2];
            let sa = &mut s[a * nq..(a + 1) * nq];
            for (b, fb) in f.iter().enumerate() {
                let e = &self.e2[b * nq..(b + 1) * nq];
                for (x, y) in sa.iter_mut().zip(e) {
                    *x += y.conj() * *fb;
                }
            }
        }
        let scale = 1.0 / (n1 * n2) as f64;
        for hh in 0..g.nh() {
            let (p, q) = g.pq(g.center + hh);
            let qi = (q + g.q as i32) as usize;
            let mut acc = ZERO;
            for a in 0..n1 {
                acc += self.e1[a * pp + p as usize].conj() * s[a * nq + qi];
            }
            let mut v = acc * scale;
            if hh == 0 {
                v.im = 0.0;
            }
            half[hh * stride + col] = v;
        }
    }
}
