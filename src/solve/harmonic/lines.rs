//! The preconditioner of the contact Newton steps: the Jacobian J = I + H₂ A with the contact's
//! time-varying coefficients A(θ1, θ2) replaced by their average along one torus direction.
//!
//! The flanks that separate (the columns N whose Jacobian has a damping part that varies) are
//! those the Jacobian's time variation lives in; the flanks always in contact keep (k − k0),
//! which the linear harmonic balance solves unpreconditioned, and the flanks never in contact
//! have A = 0. With A_N averaged over the other direction for the columns of the dominant
//! stage d (a function of θ_d alone: a convolution along d) and over the whole torus for the
//! others (a constant), P = I + H₂ Ā couples only the blocks of one line of the box along d.
//! P z = r is then
//!
//! ```text
//! z_N + H_NN Ā_N z_N = r_N          one dense (2L+1)|N| system per line (L = P or Q)
//! z_¬N = r_¬N − H_¬N,N Ā_N z_N
//! ```
//! with the lines o ≥ 0 of the other direction solved and the lines −o their conjugates.

use super::problem::Grid;
use super::{C, ZERO};
use nalgebra::{DMatrix, DVector, Dyn, LU};

/// The factored line systems of one Newton step.
pub(super) struct LinePreconditioner<'a> {
    grid: Grid,
    h: &'a [C],
    mm: usize,
    omega: [f64; 2],
    /// The direction of the lines: 0 along p (lines of fixed q), 1 along q.
    along: usize,
    /// The columns with separating flanks.
    cols: Vec<usize>,
    /// Fourier coefficients σ = −2L..=2L of the averaged ∂y/∂u and ∂y/∂u' per column of N.
    ca: Vec<Vec<C>>,
    cb: Vec<Vec<C>>,
    lus: Vec<LU<C, Dyn, Dyn>>,
}

impl<'a> LinePreconditioner<'a> {
    /// `du`, `dv`: the Jacobian coefficients per column at the samples of an `n[0]` × `n[1]`
    /// grid; `stage` of each column; `h` the receptances of the half box.
    pub(super) fn new(
        grid: Grid,
        omega: [f64; 2],
        n: [usize; 2],
        h: &'a [C],
        du: &[Vec<f64>],
        dv: &[Vec<f64>],
        stage: &[usize],
    ) -> LinePreconditioner<'a> {
        let mm = du.len();
        let cols: Vec<usize> = (0..mm)
            .filter(|&c| dv[c].iter().any(|v| *v != 0.0))
            .collect();
        let in_stage = |s: usize| cols.iter().filter(|&&c| stage[c] == s).count();
        let along = if in_stage(1) > in_stage(0) { 1 } else { 0 };
        let half = if along == 0 { grid.p } else { grid.q };
        let mut ca = Vec::with_capacity(cols.len());
        let mut cb = Vec::with_capacity(cols.len());
        for &c in &cols {
            let own = stage[c] == along;
            ca.push(line_coefficients(&du[c], n, along, half, own));
            cb.push(line_coefficients(&dv[c], n, along, half, own));
        }
        let mut pre = LinePreconditioner {
            grid,
            h,
            mm,
            omega,
            along,
            cols,
            ca,
            cb,
            lus: vec![],
        };
        let other = if along == 0 { grid.q } else { grid.p };
        let nn = pre.cols.len();
        let len = (2 * half + 1) * nn;
        pre.lus = (0..=other as i32)
            .map(|line| {
                let mut a = DMatrix::from_element(len, len, ZERO);
                for s in -(half as i32)..=half as i32 {
                    let (p, q) = pre.block(s, line);
                    for (ii, &ci) in pre.cols.iter().enumerate() {
                        let row = (s + half as i32) as usize * nn + ii;
                        a[(row, row)] += C::new(1.0, 0.0);
                        for t in -(half as i32)..=half as i32 {
                            let (p2, q2) = pre.block(t, line);
                            let om = p2 as f64 * omega[0] + q2 as f64 * omega[1];
                            let sigma = (s - t + 2 * half as i32) as usize;
                            for (jj, &cj) in pre.cols.iter().enumerate() {
                                let coef = pre.ca[jj][sigma] + C::new(0.0, om) * pre.cb[jj][sigma];
                                if coef == ZERO {
                                    continue;
                                }
                                let col = (t + half as i32) as usize * nn + jj;
                                a[(row, col)] += receptance(h, grid, mm, p, q, ci, cj) * coef;
                            }
                        }
                    }
                }
                a.lu()
            })
            .collect();
        pre
    }

    /// The block (p, q) at position s of line `line`.
    fn block(&self, s: i32, line: i32) -> (i32, i32) {
        if self.along == 0 {
            (s, line)
        } else {
            (line, s)
        }
    }

    /// z = P⁻¹ r on the half box (mm columns per block).
    pub(super) fn apply(&self, r: &[C], z: &mut [C]) {
        let g = self.grid;
        let (mm, nn) = (self.mm, self.cols.len());
        z.copy_from_slice(r);
        if nn == 0 {
            return;
        }
        let half = if self.along == 0 { g.p } else { g.q } as i32;
        for (line, lu) in self.lus.iter().enumerate() {
            let line = line as i32;
            let len = (2 * half as usize + 1) * nn;
            let mut b = DVector::from_element(len, ZERO);
            for s in -half..=half {
                let (p, q) = self.block(s, line);
                for (ii, &c) in self.cols.iter().enumerate() {
                    b[(s + half) as usize * nn + ii] = full_value(r, g, mm, p, q, c);
                }
            }
            // A singular line system leaves that line unpreconditioned (GMRES still converges).
            let x = lu.solve(&b).unwrap_or(b);
            for s in -half..=half {
                if line == 0 && s < 0 {
                    continue;
                }
                let (p, q) = self.block(s, line);
                for (ii, &c) in self.cols.iter().enumerate() {
                    let v = x[(s + half) as usize * nn + ii];
                    match half_index(g, p, q) {
                        Some(hh) => z[hh * mm + c] = v,
                        None => z[half_index(g, -p, -q).expect("partner") * mm + c] = v.conj(),
                    }
                }
            }
        }
        // v = Ā_N z_N, then z_¬N = r_¬N − (H v)_¬N.
        let nh = g.nh();
        let mut v = vec![ZERO; nh * nn];
        for hh in 0..nh {
            let (p, q) = g.pq(g.center + hh);
            let (s, line) = if self.along == 0 { (p, q) } else { (q, p) };
            for (jj, &c) in self.cols.iter().enumerate() {
                let mut acc = ZERO;
                for t in -half..=half {
                    let sigma = (s - t + 2 * half) as usize;
                    let (p2, q2) = self.block(t, line);
                    let om = p2 as f64 * self.omega[0] + q2 as f64 * self.omega[1];
                    let coef = self.ca[jj][sigma] + C::new(0.0, om) * self.cb[jj][sigma];
                    if coef != ZERO {
                        acc += coef * full_value(z, g, mm, p2, q2, c);
                    }
                }
                v[hh * nn + jj] = acc;
            }
        }
        let mut is_col = vec![false; mm];
        for &c in &self.cols {
            is_col[c] = true;
        }
        for hh in 0..nh {
            let hb = &self.h[hh * mm * mm..(hh + 1) * mm * mm];
            for i in (0..mm).filter(|&i| !is_col[i]) {
                let mut acc = ZERO;
                for (jj, &c) in self.cols.iter().enumerate() {
                    acc += hb[i * mm + c] * v[hh * nn + jj];
                }
                if hh == 0 {
                    acc.im = 0.0;
                }
                z[hh * mm + i] -= acc;
            }
        }
        for v in z.iter_mut().take(mm) {
            v.im = 0.0;
        }
    }
}

/// The half-box index of block (p, q), or None if it is the conjugate of one.
fn half_index(g: Grid, p: i32, q: i32) -> Option<usize> {
    let b = g.index(p, q);
    (b >= g.center).then(|| b - g.center)
}

/// Column c of block (p, q) of half-box data (the conjugate of the partner's when (p, q) lies
/// in the other half).
fn full_value(data: &[C], g: Grid, mm: usize, p: i32, q: i32, c: usize) -> C {
    match half_index(g, p, q) {
        Some(hh) => data[hh * mm + c],
        None => data[half_index(g, -p, -q).expect("partner") * mm + c].conj(),
    }
}

/// H₂,pq[i, j] for any block of the box.
fn receptance(h: &[C], g: Grid, mm: usize, p: i32, q: i32, i: usize, j: usize) -> C {
    match half_index(g, p, q) {
        Some(hh) => h[(hh * mm + i) * mm + j],
        None => h[(half_index(g, -p, -q).expect("partner") * mm + i) * mm + j].conj(),
    }
}

/// The Fourier coefficients σ = −2L..=2L along direction `along` of samples averaged over the
/// other direction (`own`), or only their mean (σ = 0).
fn line_coefficients(
    samples: &[f64],
    n: [usize; 2],
    along: usize,
    half: usize,
    own: bool,
) -> Vec<C> {
    let mut out = vec![ZERO; 4 * half + 1];
    let total = samples.len() as f64;
    if !own {
        out[2 * half] = C::new(samples.iter().sum::<f64>() / total, 0.0);
        return out;
    }
    let nd = n[along];
    let mut avg = vec![0.0; nd];
    for (s, v) in samples.iter().enumerate() {
        let i = if along == 0 { s / n[1] } else { s % n[1] };
        avg[i] += v;
    }
    let per = (samples.len() / nd) as f64;
    for (k, o) in out.iter_mut().enumerate() {
        let sigma = k as f64 - 2.0 * half as f64;
        let mut acc = ZERO;
        for (i, a) in avg.iter().enumerate() {
            let th = 2.0 * std::f64::consts::PI * i as f64 / nd as f64;
            acc += C::from_polar(a / per, -sigma * th);
        }
        *o = acc / nd as f64;
    }
    out
}
