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

use crate::solve::galpha::mat_vec;
use nalgebra::{DMatrix, DVector};

/// [Φ | Γ0 | Γ1] of one step size and one assembly, row-major, so that a step is one
/// matrix-vector product with [z; u0; u1 − u0].
pub(super) struct Propagator {
    pub(super) h: f64,
    omega0: f64,
    rows: Vec<f64>,
    /// The Γ1 columns of the fed-back inputs, row-major 2n × q (`feedback_gain` sets them).
    end_columns: Vec<f64>,
    z: Vec<f64>,
    next: Vec<f64>,
}

impl Propagator {
    /// The propagator of M q'' + C q' + K q = Σ_k u_k basis_k (M diagonal, given as `mass`)
    /// over step h.
    pub(super) fn new(
        mass: &DVector<f64>,
        damping: &DMatrix<f64>,
        stiffness: &DMatrix<f64>,
        basis: &[&DVector<f64>],
        h: f64,
    ) -> Propagator {
        let n = mass.len();
        let k = basis.len();
        let mean_rate = (0..n)
            .map(|i| stiffness[(i, i)] / mass[i])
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
            let mi = mass[i];
            for j in 0..n {
                a[(n + i, j)] = -stiffness[(i, j)] / (mi * omega0) * h;
                a[(n + i, n + j)] = -damping[(i, j)] / mi * h;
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
            end_columns: Vec::new(),
            z: vec![0.0; size],
            next: vec![0.0; 2 * n],
        }
    }

    /// z = [d; v/ω0; u0; u1 − u0] for the given inputs (the first u0.len() of the k).
    fn load(&mut self, d: &DVector<f64>, v: &DVector<f64>, u0: &[f64], u1: &[f64]) {
        let n = d.len();
        let k = self.z.len() / 2 - n;
        let inv = 1.0 / self.omega0;
        for i in 0..n {
            self.z[i] = d[i];
            self.z[n + i] = v[i] * inv;
        }
        for (c, (a, b)) in u0.iter().zip(u1).enumerate() {
            self.z[2 * n + c] = *a;
            self.z[2 * n + k + c] = b - a;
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
        self.load(d, v, u0, u1);
        mat_vec(&self.rows, &self.z, &mut self.next);
        for i in 0..n {
            d[i] = self.next[i];
            v[i] = self.next[n + i] * self.omega0;
        }
    }

    /// The end-of-step response of y = [Y d; Y v/ω0] to the fed-back inputs, the last q of the
    /// k (G = Y Γ1_γ over both halves of z, 2q × q, stored by columns: for each input c the
    /// displacement half's q entries, then the velocity half's): what `advance_with_feedback`
    /// needs of the rows Y of the feedback's coordinates.
    pub(super) fn feedback_gain(&mut self, y: &[DVector<f64>]) -> Vec<f64> {
        let n = y.first().map_or(0, |r| r.len());
        let q = y.len();
        let k = self.z.len() / 2 - n;
        let width = 2 * n + 2 * k;
        self.end_columns = (0..2 * n)
            .flat_map(|i| (0..q).map(move |c| (i, c)))
            .map(|(i, c)| self.rows[i * width + 2 * n + 2 * k - q + c])
            .collect();
        let mut gain = vec![0.0; 2 * q * q];
        for half in 0..2 {
            for (r, row) in y.iter().enumerate() {
                for c in 0..q {
                    let col = 2 * n + 2 * k - q + c;
                    gain[c * 2 * q + half * q + r] = (0..n)
                        .map(|i| row[i] * self.rows[(half * n + i) * width + col])
                        .sum();
                }
            }
        }
        gain
    }

    /// Advances (d, v) where the last q of the k inputs are fed back from the motion: the
    /// force γ = −Λ [y; y'] of the coordinates y = Y q (rows `y`), Λ (q × 2q row-major) at
    /// either end of the step (`lambda`), the first k − q inputs given as in
    /// `advance`. The end value makes the step implicit in γ: z1 = R + Γ1_γ γ1 with
    /// γ1 = −Λ1 [Y d1; Y v1], solved through the q × q system (I + Λ1 G) γ1 = −Λ1 y(R), G from
    /// `feedback_gain`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn advance_with_feedback(
        &mut self,
        d: &mut DVector<f64>,
        v: &mut DVector<f64>,
        u0: &[f64],
        u1: &[f64],
        y: &[DVector<f64>],
        gain: &[f64],
        lambda: [&[f64]; 2],
    ) {
        let n = d.len();
        let k = self.z.len() / 2 - n;
        let given = u0.len();
        let q = y.len();
        debug_assert!(q == k - given && q <= MAX_FEEDBACK);
        // [Y x; Y x'] of a state (x, x') with the velocity in displacement units (÷ ω0).
        let coordinates = |x: &[f64], rate: &[f64], scale: f64| {
            let mut out = [0.0; 2 * MAX_FEEDBACK];
            for (r, row) in y.iter().enumerate() {
                let (mut a, mut b) = (0.0, 0.0);
                for ((w, xi), ri) in row.as_slice()[..n].iter().zip(&x[..n]).zip(&rate[..n]) {
                    a += w * xi;
                    b += w * ri;
                }
                out[r] = a;
                out[q + r] = b * scale;
            }
            out
        };
        // γ = −Λ [y; y'] with y' = ω0 × the scaled velocity part.
        let force = |lambda: &[f64], c: &[f64; 2 * MAX_FEEDBACK], omega0: f64| {
            let mut g = [0.0; MAX_FEEDBACK];
            for (r, out) in g.iter_mut().enumerate().take(q) {
                let row = &lambda[r * 2 * q..(r + 1) * 2 * q];
                let mut sum = 0.0;
                for j in 0..q {
                    sum += row[j] * c[j] + row[q + j] * c[q + j] * omega0;
                }
                *out = -sum;
            }
            g
        };
        let start = coordinates(d.as_slice(), v.as_slice(), 1.0 / self.omega0);
        let gamma0 = force(lambda[0], &start, self.omega0);
        self.load(d, v, u0, u1);
        for (c, g) in gamma0.iter().enumerate().take(q) {
            self.z[2 * n + given + c] = *g;
            // The end value's part is added once it is known.
            self.z[2 * n + k + given + c] = -g;
        }
        mat_vec(&self.rows, &self.z, &mut self.next);
        let (next_d, next_v) = self.next.split_at(n);
        let free = coordinates(next_d, next_v, 1.0);
        // (I + Λ1 G) γ1 = −Λ1 y(R), y' scaled by ω0 in Λ's velocity half.
        let lambda1 = lambda[1];
        let mut rhs = force(lambda1, &free, self.omega0);
        let mut system = [[0.0; MAX_FEEDBACK]; MAX_FEEDBACK];
        let omega0 = self.omega0;
        for (r, (out, row)) in system
            .iter_mut()
            .zip(lambda1.chunks_exact(2 * q))
            .enumerate()
        {
            let (row_k, row_c) = row.split_at(q);
            for (c, (x, column)) in out.iter_mut().zip(gain.chunks_exact(2 * q)).enumerate() {
                let (g_d, g_v) = column.split_at(q);
                let mut sum = if r == c { 1.0 } else { 0.0 };
                for ((a, b), (gd, gv)) in row_k.iter().zip(row_c).zip(g_d.iter().zip(g_v)) {
                    sum += a * gd + b * omega0 * gv;
                }
                *x = sum;
            }
        }
        let gamma1 = solve_small(&mut system, &mut rhs, q);
        for (next, column) in self.next.iter_mut().zip(self.end_columns.chunks_exact(q)) {
            *next += column.iter().zip(&gamma1).map(|(a, g)| a * g).sum::<f64>();
        }
        for i in 0..n {
            d[i] = self.next[i];
            v[i] = self.next[n + i] * self.omega0;
        }
    }
}

/// Most fed-back inputs of `Propagator::advance_with_feedback`.
pub(super) const MAX_FEEDBACK: usize = 6;

/// Solves the q × q system by Gaussian elimination with partial pivoting (q ≤ MAX_FEEDBACK);
/// returns the solution in the first q entries.
fn solve_small(
    a: &mut [[f64; MAX_FEEDBACK]; MAX_FEEDBACK],
    b: &mut [f64; MAX_FEEDBACK],
    q: usize,
) -> [f64; MAX_FEEDBACK] {
    for col in 0..q {
        let pivot = (col..q)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = a[col];
        for r in col + 1..q {
            let f = a[r][col] / pivot_row[col];
            for (x, p) in a[r][col..q].iter_mut().zip(&pivot_row[col..q]) {
                *x -= f * p;
            }
            b[r] -= f * b[col];
        }
    }
    let mut x = [0.0; MAX_FEEDBACK];
    for r in (0..q).rev() {
        let mut s = b[r];
        for c in r + 1..q {
            s -= a[r][c] * x[c];
        }
        x[r] = s / a[r][r];
    }
    x
}
