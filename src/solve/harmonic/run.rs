//! One solve along a block-inversion path: block inverses and mesh receptances, GMRES on the
//! reduced mesh-coordinate system, recovery of X, the full-space residual and iterative
//! refinement, and the assembly of the steady state on the whole box.

use super::blocks::{Blocks, Direct, Modal};
use super::cmat::{CMat, mul_real_left, weighted_norm_cmat};
use super::gmres::{Reduced, Split, Workspace};
use super::problem::{MeshData, Problem};
use super::{BlockSolver, C, HarmonicError, SolveTimings, SteadyState, ZERO};
use crate::model::System;
use nalgebra::DVector;
use std::time::Instant;

impl Problem {
    /// The steady state of the problem's own right-hand side (if `own`), then the responses to `loads`
    /// (static generalized forces on the (0,0) block, solved without the transmission errors
    /// and gaps: the homogeneous parts that the linear model adds to the first), all from one
    /// set of block inverses and mesh receptances.
    pub(super) fn run_with_loads(
        &self,
        sys: &System,
        path: BlockSolver,
        loads: &[DVector<f64>],
        own: bool,
    ) -> Result<Vec<SteadyState>, HarmonicError> {
        let t0 = Instant::now();
        let blocks = match path {
            BlockSolver::Modal => Blocks::Modal(Box::new(Modal::new(sys, self)?)),
            _ => Blocks::Direct(Direct::new(sys, self)?),
        };
        let h = blocks.receptance(self)?;
        let setup = t0.elapsed().as_secs_f64();
        let op = Reduced::new(self.grid, self.harmonics, &self.meshes, &h);
        let mut ws = Workspace::new(
            self.grid.nh() * self.m,
            self.options.restart,
            self.grid.nb * self.m,
            self.m,
        );
        let homogeneous: Vec<MeshData> = self
            .meshes
            .iter()
            .map(|md| MeshData {
                error: ZERO,
                gap: 0.0,
                ..md.clone()
            })
            .collect();
        let mut states = Vec::with_capacity(1 + loads.len());
        if own {
            let state = self.solve_force(sys, path, &blocks, &op, &mut ws, &self.force, setup)?;
            states.push(state);
        }
        for load in loads {
            let mut force = CMat::zeros(self.n, self.grid.nh());
            for i in 0..self.n {
                force.re[(i, 0)] = load[i];
            }
            let mut state = self.solve_force(sys, path, &blocks, &op, &mut ws, &force, 0.0)?;
            state.meshes.clone_from(&homogeneous);
            states.push(state);
        }
        Ok(states)
    }

    /// GMRES on the reduced system and iterative refinement for one right-hand side `force`.
    #[allow(clippy::too_many_arguments)]
    fn solve_force(
        &self,
        sys: &System,
        path: BlockSolver,
        blocks: &Blocks,
        op: &Reduced,
        ws: &mut Workspace,
        force: &CMat,
        setup: f64,
    ) -> Result<SteadyState, HarmonicError> {
        let mut timings = SolveTimings {
            setup,
            ..SolveTimings::default()
        };
        let (n, m) = (self.n, self.m);
        let nh = self.grid.nh();
        let weights: Vec<f64> = (0..nh * m).map(|i| if i < m { 1.0 } else { 2.0 }).collect();
        let fnorm = weighted_norm_cmat(force);
        if fnorm == 0.0 {
            return Ok(self.finish(CMat::zeros(n, nh), 0, 0.0, path, timings, blocks.roots()));
        }

        let mut x = CMat::zeros(n, nh);
        let mut rhs = force.clone();
        let mut iterations = 0;
        let mut rel = f64::INFINITY;
        const PASSES: usize = 4;
        for pass in 0..PASSES {
            let t1 = Instant::now();
            // g = Wᵀ D⁻¹ rhs on the half box.
            let xt = blocks.solve(&rhs, self);
            let gm = mul_real_left(&self.wt, &xt);
            let mut g = vec![ZERO; nh * m];
            for hh in 0..nh {
                for j in 0..m {
                    g[hh * m + j] = gm.get(j, hh);
                }
            }
            for v in g.iter_mut().take(m) {
                v.im = 0.0;
            }
            let rhs_norm = weighted_norm_cmat(&rhs);
            let inner_tol = if pass == 0 {
                0.01 * self.options.tolerance
            } else {
                (0.01 * self.options.tolerance * fnorm / rhs_norm).clamp(1e-14, 1e-2)
            };
            timings.recovery += t1.elapsed().as_secs_f64();

            let t2 = Instant::now();
            let mut delta = vec![ZERO; nh * m];
            let remaining = self.options.max_iterations.saturating_sub(iterations);
            let out = ws.gmres(
                op,
                &g,
                &mut delta,
                &weights,
                inner_tol,
                self.options.restart,
                remaining.max(1),
            );
            timings.iterations += t2.elapsed().as_secs_f64();
            let its = match out {
                Ok((its, _)) => its,
                Err((its, res)) => {
                    return Err(HarmonicError::NoConvergence {
                        iterations: iterations + its,
                        residual: res,
                    });
                }
            };
            iterations += its;

            let t3 = Instant::now();
            // X = D⁻¹ (rhs − W y(δ)).
            let y = op.coupling_cmat(&delta, &mut ws.full);
            let wy = mul_real_left(&self.w, &y);
            let mut r2 = rhs.clone();
            r2.re -= &wy.re;
            r2.im -= &wy.im;
            let dx = blocks.solve(&r2, self);
            x.re += &dx.re;
            x.im += &dx.im;
            let (resid, rnorm) = self.residual(sys, force, &x, &mut ws.full);
            rel = rnorm / fnorm;
            timings.recovery += t3.elapsed().as_secs_f64();
            if rel <= self.options.tolerance {
                return Ok(self.finish(x, iterations, rel, path, timings, blocks.roots()));
            }
            if !rel.is_finite() {
                break;
            }
            rhs = resid;
        }
        Err(HarmonicError::NoConvergence {
            iterations,
            residual: rel,
        })
    }

    /// Full-space residual R = F − 𝒜X on the half box (the (0,0) block with the best constraint
    /// force along M r removed) and its norm over the whole box.
    fn residual(&self, sys: &System, force: &CMat, x: &CMat, full: &mut Split) -> (CMat, f64) {
        let (n, m) = (self.n, self.m);
        let nh = self.grid.nh();
        let kx = mul_real_left(&sys.stiffness, x);
        let cx = mul_real_left(&self.damping, x);
        let mx = mul_real_left(&sys.mass, x);
        let d = mul_real_left(&self.wt, x);
        let mut dv = vec![ZERO; nh * m];
        for hh in 0..nh {
            for j in 0..m {
                dv[hh * m + j] = d.get(j, hh);
            }
        }
        let op_c = Reduced::new(self.grid, self.harmonics, &self.meshes, &[]);
        let y = op_c.coupling_cmat(&dv, full);
        let wy = mul_real_left(&self.w, &y);
        let mut r = force.clone();
        for hh in 0..nh {
            let om = self.omegas[hh];
            for i in 0..n {
                // 𝒜X = K X + iΩ C X − Ω² M X + W y
                let re = kx.re[(i, hh)] - om * cx.im[(i, hh)] - om * om * mx.re[(i, hh)]
                    + wy.re[(i, hh)];
                let im = kx.im[(i, hh)] + om * cx.re[(i, hh)] - om * om * mx.im[(i, hh)]
                    + wy.im[(i, hh)];
                r.re[(i, hh)] -= re;
                r.im[(i, hh)] -= im;
            }
        }
        // Constraint force at (0,0): remove the component along M r (free multiplier).
        let mrn = self.mr.norm_squared();
        if mrn > 0.0 {
            let mu_re = (0..n).map(|i| self.mr[i] * r.re[(i, 0)]).sum::<f64>() / mrn;
            let mu_im = (0..n).map(|i| self.mr[i] * r.im[(i, 0)]).sum::<f64>() / mrn;
            for i in 0..n {
                r.re[(i, 0)] -= mu_re * self.mr[i];
                r.im[(i, 0)] -= mu_im * self.mr[i];
            }
        }
        let norm = weighted_norm_cmat(&r);
        (r, norm)
    }

    pub(super) fn finish(
        &self,
        xh: CMat,
        iterations: usize,
        residual: f64,
        path: BlockSolver,
        timings: SolveTimings,
        roots: Option<Vec<C>>,
    ) -> SteadyState {
        let (n, m) = (self.n, self.m);
        let g = self.grid;
        let x = g.full_box(n, |hh, i| xh.get(i, hh));
        // δ = Wᵀ X on the half box as one real matrix product, the other half by conjugation.
        let mut xh = xh;
        for i in 0..n {
            xh.im[(i, 0)] = 0.0;
        }
        let dh = mul_real_left(&self.wt, &xh);
        let delta = g.full_box(m, |hh, j| dh.get(j, hh));
        SteadyState {
            orders: self.orders,
            grid: g,
            omega: self.omega,
            n,
            m,
            harmonics: self.harmonics,
            meshes: self.meshes.clone(),
            x,
            delta,
            iterations,
            residual,
            block_solver: path,
            timings,
            roots,
            contact: None,
        }
    }
}
