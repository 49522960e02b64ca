//! Block inverses.
//!
//! D_pq⁻¹ for every half-box block and the mesh receptances H_pq = Wᵀ D_pq⁻¹ W, by the modal
//! path (`Modal`, with the (0,0) block as `StaticBlock`) or the direct path (`Direct`).
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::cmat::{CMat, mul_real_left};
use super::eigen::{balance, complex_schur, triangular_eigenvectors};
use super::problem::Problem;
use super::{C, HarmonicError, ZERO};
use crate::linalg::orthogonal_complement;
use crate::model::System;
use nalgebra::{Cholesky, DMatrix, DVector, linalg::Schur};

pub(super) enum Blocks {
    Modal(Box<Modal>),
    Direct(Direct),
}

impl Blocks {
    /// The eigenvalues of the first-order mean system, when this path computed them.
    pub(super) fn roots(&self) -> Option<Vec<C>> {
        match self {
            Blocks::Modal(md) => Some(md.lambda.clone()),
            Blocks::Direct(_) => None,
        }
    }
}

impl Blocks {
    /// H_pq = Wᵀ D_pq⁻¹ W of every half-box block, row-major m × m per block.
    pub(super) fn receptance(&self, pr: &Problem) -> Result<Vec<C>, HarmonicError> {
        match self {
            Blocks::Modal(md) => Ok(md.receptance(pr)),
            Blocks::Direct(d) => d.receptance(pr),
        }
    }

    /// D_pq⁻¹ R_pq for every half-box block (columns of `rhs`).
    pub(super) fn solve(&self, rhs: &CMat, pr: &Problem) -> CMat {
        let mut x = match self {
            Blocks::Modal(md) => md.solve(rhs),
            Blocks::Direct(d) => d.solve(rhs, pr),
        };
        for i in 0..x.im.nrows() {
            x.im[(i, 0)] = 0.0;
        }
        x
    }
}

/// D(Ω)⁻¹ = Φ diag(1/(iΩ − λ_k)) Ψ from the eigen-decomposition of the first-order mean system
/// on the M-orthogonal complement of r.
pub(super) struct Modal {
    phi: CMat,
    psi: CMat,
    /// Wᵀ Φ (m × N) and Ψ W (N × m).
    a_w: CMat,
    b_w: CMat,
    /// 1/(iΩ_h − λ_k), N × nh (column 0 unused).
    dinv: CMat,
    /// The eigenvalues λ_k of the first-order mean system.
    lambda: Vec<C>,
    /// The (0,0) block as the bordered static problem, solved directly: the modal sum would lose
    /// accuracy there (‖A‖/|λ_min| ≈ 1e6 for the reference gearbox).
    dc: StaticBlock,
}

/// Real LU of [[K̄, s·M r], [s·(M r)ᵀ, 0]] (decision 6, as `model::statics`).
struct StaticBlock {
    lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl StaticBlock {
    fn new(sys: &System, mr: &DVector<f64>) -> Result<StaticBlock, HarmonicError> {
        let n = sys.dof();
        let scale = sys.stiffness.diagonal().abs().max() / mr.abs().max().max(f64::MIN_POSITIVE);
        let mut a = DMatrix::zeros(n + 1, n + 1);
        a.view_mut((0, 0), (n, n)).copy_from(&sys.stiffness);
        for i in 0..n {
            a[(i, n)] = mr[i] * scale;
            a[(n, i)] = mr[i] * scale;
        }
        let lu = a.lu();
        if !pivots_regular(
            lu.u().iter().copied(),
            &lu.u().diagonal().iter().copied().collect::<Vec<_>>(),
        ) {
            return Err(HarmonicError::Singular { p: 0, q: 0 });
        }
        Ok(StaticBlock { lu })
    }

    /// Solves K̄ x + μ M r = b, (M r)ᵀ x = 0 for the columns of b (n rows); returns x.
    fn solve(&self, b: &DMatrix<f64>) -> DMatrix<f64> {
        let n = b.nrows();
        let mut ext = DMatrix::zeros(n + 1, b.ncols());
        ext.view_mut((0, 0), (n, b.ncols())).copy_from(b);
        self.lu.solve_mut(&mut ext);
        ext.rows(0, n).into_owned()
    }
}

/// LU pivots bounded away from zero relative to the largest entry of U.
fn pivots_regular(u: impl Iterator<Item = f64>, diag: &[f64]) -> bool {
    let umax = u.map(f64::abs).fold(0.0, f64::max);
    let umin = diag.iter().map(|d| d.abs()).fold(f64::INFINITY, f64::min);
    umax.is_finite() && umin > 1e-14 * umax
}

impl Modal {
    pub(super) fn new(sys: &System, pr: &Problem) -> Result<Modal, HarmonicError> {
        let n = pr.n;
        let v = orthogonal_complement(&pr.mr);
        let n1 = n - 1;
        let vt = v.transpose();
        let mred = &vt * &sys.mass * &v;
        let kred = &vt * &sys.stiffness * &v;
        let cred = &vt * &pr.damping * &v;
        let chol = Cholesky::new(mred).ok_or(HarmonicError::MassNotPositiveDefinite)?;
        let l = chol.l();
        let l_inv = l
            .solve_lower_triangular(&DMatrix::identity(n1, n1))
            .ok_or(HarmonicError::MassSingular)?;
        let l_inv_t = l_inv.transpose();
        let kt = &l_inv * &kred * &l_inv_t;
        let ct = &l_inv * &cred * &l_inv_t;
        let trace = kt.trace() / n1 as f64;
        let w0 = if trace.is_finite() && trace > 0.0 {
            trace.sqrt()
        } else {
            1.0
        };
        let nn = 2 * n1;
        let mut a = DMatrix::zeros(nn, nn);
        for i in 0..n1 {
            a[(i, n1 + i)] = w0;
        }
        a.view_mut((n1, 0), (n1, n1))
            .copy_from(&(&kt * (-1.0 / w0)));
        a.view_mut((n1, n1), (n1, n1)).copy_from(&(-&ct));
        let dscale = balance(&mut a);
        // nalgebra's Schur iteration occasionally stalls at one deflation tolerance and converges
        // at once at another; the true residual check after the solve guards the accuracy (and
        // falls back to the direct path if it is missed).
        let schur = [f64::EPSILON, 1e-14, 1e-12]
            .into_iter()
            .find_map(|eps| Schur::try_new(a.clone(), eps, 10_000))
            .ok_or(HarmonicError::NoConvergence {
                iterations: 0,
                residual: f64::NAN,
            })?;
        let (q, t) = schur.unpack();
        let (qc, tc) = complex_schur(&q, &t);
        let lambda: Vec<C> = (0..nn).map(|k| tc[(k, k)]).collect();
        if lambda
            .iter()
            .any(|l| !l.re.is_finite() || !l.im.is_finite())
        {
            return Err(HarmonicError::NoConvergence {
                iterations: 0,
                residual: f64::NAN,
            });
        }
        let (y, yinv) = triangular_eigenvectors(&tc);
        // Right eigenvectors of A (top half rows): diag(d) Q_c Y; left (bottom half columns):
        // Y⁻¹ Q_cᴴ diag(1/d).
        let top = DMatrix::from_fn(n1, nn, |i, k| qc[(i, k)] * dscale[i]);
        let bottom_h = DMatrix::from_fn(nn, n1, |k, i| qc[(n1 + i, k)].conj() / dscale[n1 + i]);
        let r_top = CMat::from_complex(&top).mul(&CMat::from_complex(&y));
        let l_bot = CMat::from_complex(&yinv).mul(&CMat::from_complex(&bottom_h));
        // X = V L⁻ᵀ x, state input L⁻¹ Vᵀ f / ω0.
        let out_map = &v * &l_inv_t;
        let in_map = (&l_inv * &vt) * (1.0 / w0);
        let mut phi = mul_real_left(&out_map, &r_top);
        let mut psi = l_bot.mul_real(&in_map);
        // Equilibrate the pair (column k of Φ against row k of Ψ).
        for k in 0..nn {
            let cn = (0..n)
                .map(|i| phi.re[(i, k)].powi(2) + phi.im[(i, k)].powi(2))
                .sum::<f64>()
                .sqrt();
            let rn = (0..n)
                .map(|i| psi.re[(k, i)].powi(2) + psi.im[(k, i)].powi(2))
                .sum::<f64>()
                .sqrt();
            if cn > 0.0 && rn > 0.0 && cn.is_finite() && rn.is_finite() {
                let s = (rn / cn).sqrt();
                for i in 0..n {
                    phi.re[(i, k)] *= s;
                    phi.im[(i, k)] *= s;
                    psi.re[(k, i)] /= s;
                    psi.im[(k, i)] /= s;
                }
            }
        }
        if phi
            .re
            .iter()
            .chain(phi.im.iter())
            .chain(psi.re.iter())
            .chain(psi.im.iter())
            .any(|v| !v.is_finite())
        {
            return Err(HarmonicError::NoConvergence {
                iterations: 0,
                residual: f64::NAN,
            });
        }
        let a_w = mul_real_left(&pr.wt, &phi);
        let b_w = psi.mul_real(&pr.w);
        let nh = pr.grid.nh();
        let lmax = lambda.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let mut dinv = CMat::zeros(nn, nh);
        for hh in 0..nh {
            let om = pr.omegas[hh];
            if hh == 0 {
                continue;
            }
            for (k, lam) in lambda.iter().enumerate() {
                let den = C::new(-lam.re, om - lam.im);
                if den.norm() <= 1e-13 * lmax.max(om.abs()) {
                    let (p, q) = pr.grid.pq(pr.grid.center + hh);
                    return Err(HarmonicError::Singular { p, q });
                }
                let z = den.inv();
                dinv.re[(k, hh)] = z.re;
                dinv.im[(k, hh)] = z.im;
            }
        }
        Ok(Modal {
            phi,
            psi,
            a_w,
            b_w,
            dinv,
            lambda,
            dc: StaticBlock::new(sys, &pr.mr)?,
        })
    }

    /// Mesh receptances H_pq = Wᵀ Φ diag(1/(iΩ − λ)) Ψ W of every half-box block. The eigenvalues
    /// of the real mean system come in conjugate pairs whose residues R_k = (WᵀΦ)_k (ΨW)_k are
    /// conjugate (a residue does not depend on how the eigenvectors are scaled), so each pair
    /// contributes R d + R̄ d' with d = 1/(iΩ − λ), d' = 1/(iΩ − λ̄): one real matrix product over
    /// the upper half of the spectrum and the real roots, half the work of the full sum.
    fn receptance(&self, pr: &Problem) -> Vec<C> {
        let m = pr.m;
        let nh = pr.grid.nh();
        let h0 = &pr.wt * self.dc.solve(&pr.w);
        let Some(modes) = self.paired_modes() else {
            return self.receptance_full(pr, &h0);
        };
        let u = modes.len();
        // Columns: [Re R_k | Im R_k] over the used modes, rows (i, j) of the m × m residue.
        let mut residues = DMatrix::zeros(m * m, 2 * u);
        for (c, &(k, _)) in modes.iter().enumerate() {
            for i in 0..m {
                let a = self.a_w.get(i, k);
                for j in 0..m {
                    let r = a * self.b_w.get(k, j);
                    residues[(i * m + j, 2 * c)] = r.re;
                    residues[(i * m + j, 2 * c + 1)] = r.im;
                }
            }
        }
        // Coefficients: Re H = Re R·Re s − Im R·Im t, Im H = Re R·Im s + Im R·Re t with
        // s = d + d', t = d − d' for a pair and s = t = d for a real root.
        let mut coef = DMatrix::zeros(2 * u, 2 * nh);
        for hh in 1..nh {
            let om = pr.omegas[hh];
            for (c, &(k, paired)) in modes.iter().enumerate() {
                let d = C::new(self.dinv.re[(k, hh)], self.dinv.im[(k, hh)]);
                let (s, t) = if paired {
                    let lam = self.lambda[k];
                    let d2 = C::new(-lam.re, om + lam.im).inv();
                    (d + d2, d - d2)
                } else {
                    (d, d)
                };
                coef[(2 * c, hh)] = s.re;
                coef[(2 * c + 1, hh)] = -t.im;
                coef[(2 * c, nh + hh)] = s.im;
                coef[(2 * c + 1, nh + hh)] = t.re;
            }
        }
        let hm = &residues * &coef;
        blocks_of(nh, m, &h0, |hh, i, j| {
            C::new(hm[(i * m + j, hh)], hm[(i * m + j, nh + hh)])
        })
    }

    /// The modes the paired receptance sums over, `(k, paired)`: every root with Im λ > 0 (its
    /// conjugate is implied) and every real root. `None` if the spectrum does not split into
    /// exact pairs and real roots (then the full sum is used).
    fn paired_modes(&self) -> Option<Vec<(usize, bool)>> {
        let scale = self.lambda.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let tol = 1e-10 * scale;
        let mut upper = vec![];
        let mut lower = vec![];
        let mut modes = vec![];
        for (k, l) in self.lambda.iter().enumerate() {
            if l.im > tol {
                upper.push(*l);
                modes.push((k, true));
            } else if l.im < -tol {
                lower.push(l.conj());
            } else {
                modes.push((k, false));
            }
        }
        if upper.len() != lower.len() {
            return None;
        }
        // Every upper root has a conjugate partner among the lower ones.
        let key = |a: &C, b: &C| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im));
        upper.sort_by(key);
        lower.sort_by(key);
        let close = upper
            .iter()
            .zip(&lower)
            .all(|(a, b)| (a - b).norm() <= 1e-8 * scale);
        close.then_some(modes)
    }

    /// The receptances as the full modal sum (every root on its own).
    fn receptance_full(&self, pr: &Problem, h0: &DMatrix<f64>) -> Vec<C> {
        let m = pr.m;
        let nh = pr.grid.nh();
        let nn = self.a_w.re.ncols();
        // Rows (h, i): [Re | Im] of A_w[i, k]·d_h[k]; times [[Br, Bi], [−Bi, Br]].
        let mut big = DMatrix::zeros(nh * m, 2 * nn);
        for k in 0..nn {
            for hh in 0..nh {
                let d = C::new(self.dinv.re[(k, hh)], self.dinv.im[(k, hh)]);
                for i in 0..m {
                    let z = self.a_w.get(i, k) * d;
                    big[(hh * m + i, k)] = z.re;
                    big[(hh * m + i, nn + k)] = z.im;
                }
            }
        }
        let mut bb = DMatrix::zeros(2 * nn, 2 * m);
        for k in 0..nn {
            for j in 0..m {
                let z = self.b_w.get(k, j);
                bb[(k, j)] = z.re;
                bb[(k, m + j)] = z.im;
                bb[(nn + k, j)] = -z.im;
                bb[(nn + k, m + j)] = z.re;
            }
        }
        let hm = &big * &bb;
        blocks_of(nh, m, h0, |hh, i, j| {
            C::new(hm[(hh * m + i, j)], hm[(hh * m + i, m + j)])
        })
    }

    fn solve(&self, rhs: &CMat) -> CMat {
        let mut t = self.psi.mul(rhs);
        for hh in 0..t.re.ncols() {
            for k in 0..t.re.nrows() {
                let z = C::new(t.re[(k, hh)], t.im[(k, hh)])
                    * C::new(self.dinv.re[(k, hh)], self.dinv.im[(k, hh)]);
                t.re[(k, hh)] = z.re;
                t.im[(k, hh)] = z.im;
            }
        }
        let mut x = self.phi.mul(&t);
        let x0 = self.dc.solve(&rhs.re.columns(0, 1).into_owned());
        x.re.set_column(0, &x0.column(0));
        x
    }
}

/// The receptances of every half-box block, block-major m × m: the static block from `h0`, the
/// others from `entry(block, i, j)`.
fn blocks_of(
    nh: usize,
    m: usize,
    h0: &DMatrix<f64>,
    entry: impl Fn(usize, usize, usize) -> C,
) -> Vec<C> {
    let mut h = vec![ZERO; nh * m * m];
    for hh in 0..nh {
        for i in 0..m {
            for j in 0..m {
                h[(hh * m + i) * m + j] = if hh == 0 {
                    C::new(h0[(i, j)], 0.0)
                } else {
                    entry(hh, i, j)
                };
            }
        }
    }
    h
}

/// One complex LU per half-box block; (0,0) bordered with (M r)ᵀ X = 0.
pub(super) struct Direct {
    lus: Vec<nalgebra::LU<C, nalgebra::Dyn, nalgebra::Dyn>>,
}

impl Direct {
    pub(super) fn new(sys: &System, pr: &Problem) -> Result<Direct, HarmonicError> {
        let n = pr.n;
        let nh = pr.grid.nh();
        let scale = sys.stiffness.diagonal().abs().max() / pr.mr.abs().max().max(f64::MIN_POSITIVE);
        let mut lus = Vec::with_capacity(nh);
        for hh in 0..nh {
            let om = pr.omegas[hh];
            let lu = if hh == 0 {
                let mut a = DMatrix::from_element(n + 1, n + 1, ZERO);
                for i in 0..n {
                    for j in 0..n {
                        a[(i, j)] = C::new(sys.stiffness[(i, j)], 0.0);
                    }
                    a[(i, n)] = C::new(pr.mr[i] * scale, 0.0);
                    a[(n, i)] = C::new(pr.mr[i] * scale, 0.0);
                }
                a.lu()
            } else {
                DMatrix::from_fn(n, n, |i, j| {
                    C::new(
                        sys.stiffness[(i, j)] - om * om * sys.mass[(i, j)],
                        om * pr.damping[(i, j)],
                    )
                })
                .lu()
            };
            let u = lu.u();
            let diag: Vec<f64> = u.diagonal().iter().map(|z| z.norm()).collect();
            if !pivots_regular(u.iter().map(|z| z.norm()), &diag) {
                let (p, q) = pr.grid.pq(pr.grid.center + hh);
                return Err(HarmonicError::Singular { p, q });
            }
            lus.push(lu);
        }
        Ok(Direct { lus })
    }

    fn solve_block(&self, hh: usize, b: &DMatrix<C>) -> DMatrix<C> {
        let n = b.nrows();
        if hh == 0 {
            let mut ext = DMatrix::from_element(n + 1, b.ncols(), ZERO);
            ext.view_mut((0, 0), (n, b.ncols())).copy_from(b);
            let s = self.lus[0].solve(&ext).unwrap_or(ext);
            s.rows(0, n).into_owned()
        } else {
            self.lus[hh].solve(b).unwrap_or_else(|| b.clone())
        }
    }

    fn receptance(&self, pr: &Problem) -> Result<Vec<C>, HarmonicError> {
        let (m, n) = (pr.m, pr.n);
        let nh = pr.grid.nh();
        let wc = pr.w.map(|v| C::new(v, 0.0));
        let mut h = vec![ZERO; nh * m * m];
        for hh in 0..nh {
            let s = self.solve_block(hh, &wc);
            for i in 0..m {
                for j in 0..m {
                    let mut acc = ZERO;
                    for k in 0..n {
                        acc += s[(k, j)] * pr.w[(k, i)];
                    }
                    if hh == 0 {
                        acc.im = 0.0;
                    }
                    h[(hh * m + i) * m + j] = acc;
                }
            }
        }
        Ok(h)
    }

    fn solve(&self, rhs: &CMat, pr: &Problem) -> CMat {
        let n = pr.n;
        let mut out = CMat::zeros(n, rhs.re.ncols());
        for hh in 0..rhs.re.ncols() {
            let b = DMatrix::from_fn(n, 1, |i, _| rhs.get(i, hh));
            let s = self.solve_block(hh, &b);
            for i in 0..n {
                out.re[(i, hh)] = s[(i, 0)].re;
                out.im[(i, hh)] = s[(i, 0)].im;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Gearbox, ModelConfig, OperatingPoint, PlanetSupport, assemble};
    use crate::solve::harmonic::{HarmonicOrders, SolverOptions};

    /// The receptances summed over the conjugate pairs equal the full modal sum (the same
    /// algebraic quantity computed two ways), and the reference gearbox's spectrum does split
    /// into pairs and real roots.
    #[test]
    fn paired_receptances_equal_the_full_sum() {
        let gb = Gearbox::reference();
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            let config = ModelConfig {
                planet_support: support,
                ..ModelConfig::default()
            };
            let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
            let sys = assemble(&gb, &config, &op).unwrap();
            let pr =
                Problem::new(&sys, HarmonicOrders::default(), &SolverOptions::default()).unwrap();
            let modal = Modal::new(&sys, &pr).unwrap();
            assert!(modal.paired_modes().is_some(), "{support:?}: no pairing");
            let h0 = &pr.wt * modal.dc.solve(&pr.w);
            let paired = modal.receptance(&pr);
            let full = modal.receptance_full(&pr, &h0);
            let scale = full.iter().map(|z| z.norm()).fold(0.0, f64::max);
            let worst = paired
                .iter()
                .zip(&full)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max);
            assert!(
                worst <= 1e-10 * scale,
                "{support:?}: {worst} against {scale}"
            );
        }
    }
}
