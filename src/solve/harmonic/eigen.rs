//! Dense eigen-decomposition helpers of the modal path: the complex Schur form from the real
//! one, and the eigenvectors of a triangular matrix with their inverse (balancing is
//! `linalg::balance`).

pub(super) use crate::linalg::balance;

use super::{C, ZERO};
use nalgebra::DMatrix;

/// Complex Schur form from the real one (MATLAB's rsf2csf): A = Q_c T_c Q_cᴴ, T_c triangular.
pub(super) fn complex_schur(q: &DMatrix<f64>, t: &DMatrix<f64>) -> (DMatrix<C>, DMatrix<C>) {
    let n = t.nrows();
    let mut u = q.map(|x| C::new(x, 0.0));
    let mut tc = t.map(|x| C::new(x, 0.0));
    for m in (1..n).rev() {
        if tc[(m, m - 1)] == ZERO {
            continue;
        }
        let (a, b, c, d) = (
            tc[(m - 1, m - 1)],
            tc[(m - 1, m)],
            tc[(m, m - 1)],
            tc[(m, m)],
        );
        let half = (a - d) * 0.5;
        let disc = (half * half + b * c).sqrt();
        let mu = (a + d) * 0.5 + disc - d;
        let r = (mu.norm_sqr() + c.norm_sqr()).sqrt();
        if r == 0.0 {
            continue;
        }
        let cc = mu / r;
        let s = c.re / r;
        // Rows m−1, m from column m−1 on: G = [[conj(cc), s], [−s, cc]].
        for col in (m - 1)..n {
            let (x, y) = (tc[(m - 1, col)], tc[(m, col)]);
            tc[(m - 1, col)] = cc.conj() * x + y * s;
            tc[(m, col)] = cc * y - x * s;
        }
        // Columns m−1, m times Gᴴ = [[cc, −s], [s, conj(cc)]].
        for row in 0..=m {
            let (x, y) = (tc[(row, m - 1)], tc[(row, m)]);
            tc[(row, m - 1)] = x * cc + y * s;
            tc[(row, m)] = y * cc.conj() - x * s;
        }
        for row in 0..n {
            let (x, y) = (u[(row, m - 1)], u[(row, m)]);
            u[(row, m - 1)] = x * cc + y * s;
            u[(row, m)] = y * cc.conj() - x * s;
        }
        tc[(m, m - 1)] = ZERO;
    }
    (u, tc)
}

/// Eigenvectors Y (unit upper triangular, T Y = Y Λ) of an upper-triangular T and Y⁻¹.
pub(super) fn triangular_eigenvectors(t: &DMatrix<C>) -> (DMatrix<C>, DMatrix<C>) {
    let n = t.nrows();
    let tmax = t.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let smin = (f64::EPSILON * tmax).max(f64::MIN_POSITIVE);
    let mut y = DMatrix::identity(n, n);
    let mut col = vec![ZERO; n];
    for k in 0..n {
        col.iter_mut().for_each(|v| *v = ZERO);
        col[k] = C::new(1.0, 0.0);
        let lk = t[(k, k)];
        for j in (0..k).rev() {
            let mut s = ZERO;
            for (l, c) in col.iter().enumerate().take(k + 1).skip(j + 1) {
                s += t[(j, l)] * c;
            }
            let mut den = t[(j, j)] - lk;
            if den.norm() < smin {
                den = C::new(smin, 0.0);
            }
            col[j] = -s / den;
        }
        for j in 0..=k {
            y[(j, k)] = col[j];
        }
    }
    let mut z = DMatrix::identity(n, n);
    for k in 0..n {
        for j in (0..k).rev() {
            let mut s = ZERO;
            for l in (j + 1)..=k {
                s += y[(j, l)] * z[(l, k)];
            }
            z[(j, k)] = -s;
        }
    }
    (y, z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::linalg::Schur;

    #[test]
    fn complex_schur_and_eigenvectors_reproduce_the_matrix() {
        let n = 12;
        let mut a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 11) as f64 - 5.0 + if i == j { 0.5 } else { 0.0 }
        });
        a[(0, 1)] = 9.0;
        let a0 = a.clone();
        let d = balance(&mut a);
        let ab = a.clone();
        for i in 0..n {
            for j in 0..n {
                assert!((ab[(i, j)] * d[i] / d[j] - a0[(i, j)]).abs() < 1e-12);
            }
        }
        let schur = Schur::try_new(a, f64::EPSILON, 100_000).unwrap();
        let (q, t) = schur.unpack();
        let (qc, tc) = complex_schur(&q, &t);
        let ac = ab.map(|x| C::new(x, 0.0));
        let err = (&ac * &qc - &qc * &tc).norm() / ac.norm();
        assert!(err < 1e-13, "{err}");
        for i in 0..n {
            for j in 0..i {
                assert_eq!(tc[(i, j)], ZERO);
            }
        }
        let (y, yi) = triangular_eigenvectors(&tc);
        let lam = DMatrix::from_diagonal(&tc.diagonal());
        assert!((&tc * &y - &y * lam).norm() / tc.norm() < 1e-12);
        assert!((&y * &yi - DMatrix::identity(n, n)).norm() < 1e-12);
    }
}
