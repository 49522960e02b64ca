//! Exact advance of the averaged (time-invariant) model over one step: the mean mesh stiffness
//! without mesh-frequency excitation makes M q'' + C q' + K̄ q = P F(t) linear time-invariant
//! between re-assemblies, and with the force linear in time over the step (first-order hold:
//! exact for torque ramps) the step is the matrix exponential of the first-order system
//! (Van Loan 1978, "Computing integrals involving the matrix exponential", IEEE TAC 23(3)):
//!
//! ```text
//! z = [q; q'/ω0],  z' = A z + B u(t),  u(s) = u0 + (u1 − u0) s/h
//! exp(h [[A, B, 0], [0, 0, I/h], [0, 0, 0]]) = [[Φ, Γ0, Γ1], [0, I, I], [0, 0, I]]
//! z(h) = Φ z0 + Γ0 u0 + Γ1 (u1 − u0)
//! ```
//! The velocity is scaled by ω0 = sqrt(mean(K̄_ii/m_i)) so that the blocks of A are of one size
//! and the scaling-and-squaring of the exponential needs few squarings.

use crate::solve::galpha::{LinearModel, mat_vec};
use nalgebra::{DMatrix, DVector};

/// [Φ | Γ0 | Γ1] of one step size and one assembly, row-major, so that a step is one
/// matrix-vector product with [z; u0; u1 − u0].
pub(super) struct Propagator {
    pub(super) h: f64,
    omega0: f64,
    rows: Vec<f64>,
    z: Vec<f64>,
    next: Vec<f64>,
}

impl Propagator {
    /// The propagator of `model` (mass, damping, mean stiffness) over step h for the force
    /// P F = Σ_k u_k basis_k.
    pub(super) fn new(model: &LinearModel, basis: &[&DVector<f64>], h: f64) -> Propagator {
        let n = model.mass.len();
        let k = basis.len();
        let mean_rate = (0..n)
            .map(|i| model.stiffness[(i, i)] / model.mass[i])
            .filter(|x| x.is_finite() && *x > 0.0)
            .sum::<f64>()
            / n as f64;
        let omega0 = if mean_rate > 0.0 {
            mean_rate.sqrt()
        } else {
            1.0
        };
        let size = 2 * n + 2 * k;
        let mut a = DMatrix::zeros(size, size);
        for i in 0..n {
            a[(i, n + i)] = omega0 * h;
            let mi = model.mass[i];
            for j in 0..n {
                a[(n + i, j)] = -model.stiffness[(i, j)] / (mi * omega0) * h;
                a[(n + i, n + j)] = -model.damping[(i, j)] / mi * h;
            }
            for (c, b) in basis.iter().enumerate() {
                a[(n + i, 2 * n + c)] = b[i] / (mi * omega0) * h;
            }
        }
        for c in 0..k {
            a[(2 * n + c, 2 * n + k + c)] = 1.0;
        }
        let e = a.exp();
        let top = e.rows(0, 2 * n);
        Propagator {
            h,
            omega0,
            rows: top.transpose().as_slice().to_vec(),
            z: vec![0.0; size],
            next: vec![0.0; 2 * n],
        }
    }

    /// Advances (d, v) over the step with the force coefficients u0 at its start and u1 at its
    /// end.
    pub(super) fn advance(
        &mut self,
        d: &mut DVector<f64>,
        v: &mut DVector<f64>,
        u0: &[f64],
        u1: &[f64],
    ) {
        let n = d.len();
        let inv = 1.0 / self.omega0;
        for i in 0..n {
            self.z[i] = d[i];
            self.z[n + i] = v[i] * inv;
        }
        let k = u0.len();
        for c in 0..k {
            self.z[2 * n + c] = u0[c];
            self.z[2 * n + k + c] = u1[c] - u0[c];
        }
        mat_vec(&self.rows, &self.z, &mut self.next);
        for i in 0..n {
            d[i] = self.next[i];
            v[i] = self.next[n + i] * self.omega0;
        }
    }
}
