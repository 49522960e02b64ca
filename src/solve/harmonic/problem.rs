//! The discretized problem: the harmonic box, the per-mesh data the solver needs, and everything
//! fixed by the system and the orders (validation, Ω of every half-box block, right-hand side).

use super::cmat::CMat;
use super::{C, HarmonicError, HarmonicOrders, MAX_ORDER, SolverOptions, ZERO};
use crate::model::{StageId, System};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The harmonic box |p| ≤ P, |q| ≤ Q; block b = (p+P)(2Q+1) + (q+Q). The half box is
/// b ≥ center (p > 0, or p = 0 and q ≥ 0); the partner of b is nb − 1 − b.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Grid {
    pub(super) p: usize,
    pub(super) q: usize,
    pub(super) nq: usize,
    pub(super) nb: usize,
    pub(super) center: usize,
}

impl Grid {
    pub(super) fn new(orders: HarmonicOrders) -> Grid {
        let nq = 2 * orders.q + 1;
        let nb = (2 * orders.p + 1) * nq;
        Grid {
            p: orders.p,
            q: orders.q,
            nq,
            nb,
            center: (nb - 1) / 2,
        }
    }

    pub(super) fn nh(&self) -> usize {
        self.nb - self.center
    }

    pub(super) fn index(&self, p: i32, q: i32) -> usize {
        ((p + self.p as i32) * self.nq as i32 + (q + self.q as i32)) as usize
    }

    /// Block-major values over the whole box (`width` per block) from the half box, `value(hh,
    /// i)`: each block's partner is its conjugate, block (0,0) real.
    pub(super) fn full_box(&self, width: usize, value: impl Fn(usize, usize) -> C) -> Vec<C> {
        let mut out = vec![ZERO; self.nb * width];
        for hh in 0..self.nh() {
            let b = self.center + hh;
            let pb = self.nb - 1 - b;
            for i in 0..width {
                let mut v = value(hh, i);
                if hh == 0 {
                    v.im = 0.0;
                }
                out[b * width + i] = v;
                out[pb * width + i] = v.conj();
            }
        }
        out
    }

    pub(super) fn pq(&self, b: usize) -> (i32, i32) {
        (
            (b / self.nq) as i32 - self.p as i32,
            (b % self.nq) as i32 - self.q as i32,
        )
    }
}

/// What the solver needs of one mesh.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct MeshData {
    /// 0 = differential (ω1, index p), 1 = encased (ω2, index q).
    pub(super) stage: usize,
    /// κ̃_s, s = 0..=S (κ̃_0 = k0, κ̃_s = κ_js); κ̃_{−s} = conj(κ̃_s).
    pub(super) kappa: Vec<C>,
    pub(super) damping: f64,
    /// ê: e_j(t) = ê e^{iω t} + conj.
    pub(super) error: C,
    /// Normal-plane gap of the loaded flank at q = 0 [m] (the backlash on the coast flank):
    /// the deflection is wᵀq + e − gap, so the gap acts as a constant error of −gap.
    pub(super) gap: f64,
    /// Reported force per normal force: flank · cosβ_b (negative on the coast flank).
    pub(super) report_scale: f64,
}

impl MeshData {
    pub(super) fn kappa_signed(&self, s: i32) -> C {
        let a = s.unsigned_abs() as usize;
        match self.kappa.get(a) {
            None => ZERO,
            Some(&k) if s >= 0 => k,
            Some(&k) => k.conj(),
        }
    }
}

/// Everything fixed by the system and the orders.
pub(super) struct Problem {
    pub(super) orders: HarmonicOrders,
    pub(super) grid: Grid,
    pub(super) omega: [f64; 2],
    pub(super) n: usize,
    pub(super) m: usize,
    pub(super) harmonics: usize,
    pub(super) meshes: Vec<MeshData>,
    /// Ω of every half-box block.
    pub(super) omegas: Vec<f64>,
    pub(super) w: DMatrix<f64>,
    pub(super) wt: DMatrix<f64>,
    /// C + G.
    pub(super) damping: DMatrix<f64>,
    /// Right-hand side on the half box (n × nh).
    pub(super) force: CMat,
    pub(super) mr: DVector<f64>,
    pub(super) options: SolverOptions,
}

impl Problem {
    pub(super) fn new(
        sys: &System,
        orders: HarmonicOrders,
        options: &SolverOptions,
    ) -> Result<Problem, HarmonicError> {
        if orders.p < 1 || orders.q < 1 || orders.p > MAX_ORDER || orders.q > MAX_ORDER {
            return Err(HarmonicError::Orders {
                p: orders.p,
                q: orders.q,
            });
        }
        if !(options.tolerance.is_finite() && options.tolerance > 0.0 && options.tolerance < 1.0) {
            return Err(HarmonicError::Tolerance {
                value: options.tolerance,
            });
        }
        if options.restart < 1 || options.max_iterations < 1 {
            return Err(HarmonicError::IterationLimits {
                restart: options.restart,
                max_iterations: options.max_iterations,
            });
        }
        let n = sys.dof();
        let m = sys.meshes.len();
        if m == 0 {
            return Err(HarmonicError::NoMeshes);
        }
        let mut omega = [f64::NAN; 2];
        for mesh in &sys.meshes {
            let st = stage_index(mesh.stage);
            let w = 2.0 * PI * mesh.frequency_hz;
            if !(w.is_finite() && w > 0.0) {
                return Err(HarmonicError::MeshFrequency {
                    mesh: mesh.name.clone(),
                    frequency_hz: mesh.frequency_hz,
                });
            }
            // The loaded flank's mesh angle runs backwards where the torque brakes the rotation
            // (the coast flank ahead, the drive flank astern): ω < 0, the same series.
            let w = w * sys.mesh_angle_direction(mesh.stage);
            if omega[st].is_nan() {
                omega[st] = w;
            } else if (omega[st] - w).abs() > 1e-12 * w.abs() {
                return Err(HarmonicError::StageFrequency {
                    mesh: mesh.name.clone(),
                    frequency_hz: mesh.frequency_hz,
                });
            }
            if mesh.w.len() != n {
                return Err(HarmonicError::GradientSize {
                    mesh: mesh.name.clone(),
                    entries: mesh.w.len(),
                    dofs: n,
                });
            }
        }
        for (st, name) in [(0, "differential"), (1, "encased")] {
            if omega[st].is_nan() {
                return Err(HarmonicError::NoStageMeshes { stage: name });
            }
        }
        let harmonics = sys
            .meshes
            .iter()
            .map(|m| m.series.harmonics())
            .max()
            .unwrap_or(0);
        let meshes: Vec<MeshData> = sys
            .meshes
            .iter()
            .map(|mesh| {
                let mut kappa = vec![C::new(mesh.k0, 0.0)];
                for s in 1..=harmonics {
                    let a = mesh.series.a.get(s - 1).copied().unwrap_or(0.0);
                    let b = mesh.series.b.get(s - 1).copied().unwrap_or(0.0);
                    let rot = C::from_polar(1.0, -2.0 * PI * s as f64 * mesh.phase);
                    kappa.push(C::new(a, -b) * (0.5 * mesh.k0) * rot);
                }
                // e = E sin(φ + φ0) = E/(2i) e^{i(φ0 − 2πγ)} e^{iωt} + conj.
                let error = C::from_polar(
                    mesh.error_amplitude,
                    mesh.error_phase - 2.0 * PI * mesh.phase,
                ) / C::new(0.0, 2.0);
                MeshData {
                    stage: stage_index(mesh.stage),
                    kappa,
                    damping: mesh.damping,
                    error,
                    gap: mesh.gap,
                    report_scale: mesh.report_scale(),
                }
            })
            .collect();
        for (k, v) in [
            ("mass", &sys.mass),
            ("damping", &sys.damping),
            ("gyroscopic", &sys.gyroscopic),
            ("stiffness", &sys.stiffness),
        ] {
            if v.nrows() != n || v.ncols() != n || v.iter().any(|x| !x.is_finite()) {
                return Err(HarmonicError::Matrix { matrix: k, n });
            }
        }
        if meshes.iter().any(|md| {
            md.kappa
                .iter()
                .any(|k| !k.re.is_finite() || !k.im.is_finite())
                || !md.error.re.is_finite()
                || !md.error.im.is_finite()
                || !md.damping.is_finite()
                || !md.gap.is_finite()
        }) {
            return Err(HarmonicError::MeshDataNotFinite);
        }

        let grid = Grid::new(orders);
        let nh = grid.nh();
        let omegas: Vec<f64> = (0..nh)
            .map(|h| {
                let (p, q) = grid.pq(grid.center + h);
                p as f64 * omega[0] + q as f64 * omega[1]
            })
            .collect();
        let w = DMatrix::from_fn(n, m, |i, j| sys.meshes[j].w[i]);
        let wt = w.transpose();

        // Right-hand side on the half box.
        let mut force = CMat::zeros(n, nh);
        for i in 0..n {
            force.re[(i, 0)] = sys.force[i];
        }
        for (j, md) in meshes.iter().enumerate() {
            let (order_max, stride) = if md.stage == 0 {
                (orders.p, grid.nq)
            } else {
                (orders.q, 1)
            };
            let e1 = md.error;
            let wom = omega[md.stage];
            // Orders o = 0..=S+1 of k (e − gap) + c e' (the negative ones are the conjugates).
            for o in 0..=(harmonics + 1).min(order_max) {
                let oi = o as i32;
                let mut c = md.kappa_signed(oi - 1) * e1 + md.kappa_signed(oi + 1) * e1.conj()
                    - md.kappa_signed(oi) * md.gap;
                if o == 1 {
                    c += C::new(0.0, md.damping * wom) * e1;
                }
                if o == 0 {
                    c = C::new(c.re, 0.0);
                }
                let h = o * stride;
                for i in 0..n {
                    let v = -c * w[(i, j)];
                    force.re[(i, h)] += v.re;
                    force.im[(i, h)] += v.im;
                }
            }
        }
        let mr = &sys.mass * &sys.rigid_body;
        Ok(Problem {
            orders,
            grid,
            omega,
            n,
            m,
            harmonics,
            meshes,
            omegas,
            w,
            wt,
            damping: &sys.damping + &sys.gyroscopic,
            force,
            mr,
            options: *options,
        })
    }

    /// K̄ r, rᵀ K̄, (C+G) r and rᵀ (C+G) vanish (relative 1e-10): the modal path is exact.
    pub(super) fn rigid_body_conditions_hold(&self, sys: &System) -> bool {
        let r = &sys.rigid_body;
        let rn = r.norm();
        if rn.is_nan() || rn <= 0.0 {
            return false;
        }
        [&sys.stiffness, &self.damping].iter().all(|a| {
            let scale = a.norm() * rn;
            let right = (*a * r).norm();
            let left = (a.transpose() * r).norm();
            scale == 0.0 || (right <= 1e-10 * scale && left <= 1e-10 * scale)
        })
    }
}

fn stage_index(stage: StageId) -> usize {
    stage.index()
}
