//! Results.
//!
//! Accessors of the steady state, evaluation of q(t) and of the mesh forces, the mesh-force
//! spectra and the mesh statistics (decision 10).
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::aft::Aft;
use super::contact::{FlankSamples, flank_force};
use super::problem::Grid;
use super::spectrum::{Spectrum, TorusGrid};
use super::{BlockSolver, C, HarmonicOrders, SolveTimings, SteadyState, ZERO};
use crate::model::System;
use crate::solve::metrics::{Accumulator, MeshStats};
use nalgebra::DVector;
use std::f64::consts::PI;

impl SteadyState {
    /// Total GMRES iterations (all refinement passes); for a solution with tooth contact the
    /// Newton iterations (as `newton_iterations`).
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Relative residual ‖F − 𝒜X‖/‖F‖ of the full block equations over the whole box; for a
    /// solution with tooth contact the Newton residual ‖R(u)‖/‖W₂ᵀD⁻¹F‖ (docs/model.md §9.4).
    pub fn residual(&self) -> f64 {
        self.residual
    }

    pub fn orders(&self) -> HarmonicOrders {
        self.orders
    }

    /// [ω1, ω2] [rad/s]: differential and encased mesh angular frequencies, negative where the
    /// loaded flank's mesh angle runs backwards (`System::mesh_angle_direction`).
    pub fn omega(&self) -> [f64; 2] {
        self.omega
    }

    /// Number of stiffness harmonics S used (largest over the meshes).
    pub fn stiffness_harmonics(&self) -> usize {
        self.harmonics
    }

    /// The block-inversion path that produced the solution (`Modal` or `Direct`).
    pub fn block_solver(&self) -> BlockSolver {
        self.block_solver
    }

    /// Eigenvalues λ of the first-order mean system restricted to the complement of the
    /// rigid-body rotation (the roots `model::modes::stability` judges), when the modal path
    /// computed them: a sweep then needs no second eigen-solve for the stability check.
    pub fn mean_system_roots(&self) -> Option<&[C]> {
        self.roots.as_deref()
    }

    pub fn timings(&self) -> SolveTimings {
        self.timings
    }

    /// Ω_pq = pω1 + qω2 [rad/s].
    pub fn frequency(&self, p: i32, q: i32) -> f64 {
        p as f64 * self.omega[0] + q as f64 * self.omega[1]
    }

    fn block(&self, p: i32, q: i32) -> Option<usize> {
        if p.unsigned_abs() as usize > self.grid.p || q.unsigned_abs() as usize > self.grid.q {
            None
        } else {
            Some(self.grid.index(p, q))
        }
    }

    /// X_pq (coefficient of e^{iΩ_pq t} in q(t)); None outside the box.
    pub fn coefficient(&self, p: i32, q: i32) -> Option<DVector<C>> {
        let b = self.block(p, q)?;
        Some(DVector::from_column_slice(
            &self.x[b * self.n..(b + 1) * self.n],
        ))
    }

    /// w_jᵀ X_pq of mesh j (normal-plane elastic mesh deflection, without the error).
    pub fn mesh_coefficient(&self, j: usize, p: i32, q: i32) -> Option<C> {
        let b = self.block(p, q)?;
        (j < self.m).then(|| self.delta[b * self.m + j])
    }

    fn phases(&self, t: f64) -> (Vec<C>, Vec<C>) {
        let th1 = (self.omega[0] * t).rem_euclid(2.0 * PI);
        let th2 = (self.omega[1] * t).rem_euclid(2.0 * PI);
        let e1: Vec<C> = (-(self.grid.p as i32)..=self.grid.p as i32)
            .map(|p| C::from_polar(1.0, p as f64 * th1))
            .collect();
        let e2: Vec<C> = (-(self.grid.q as i32)..=self.grid.q as i32)
            .map(|q| C::from_polar(1.0, q as f64 * th2))
            .collect();
        (e1, e2)
    }

    /// Σ_pq (iΩ_pq)^d c_pq e^{iΩ_pq t} over a block-major array with `width` entries per block.
    fn evaluate(&self, data: &[C], width: usize, t: f64, derivative: u32) -> Vec<f64> {
        let (e1, e2) = self.phases(t);
        let mut out = vec![0.0; width];
        for b in 0..self.grid.nb {
            let (p, q) = self.grid.pq(b);
            let mut f =
                e1[(p + self.grid.p as i32) as usize] * e2[(q + self.grid.q as i32) as usize];
            let om = self.frequency(p, q);
            for _ in 0..derivative {
                f *= C::new(0.0, om);
            }
            for (i, o) in out.iter_mut().enumerate() {
                let z = data[b * width + i] * f;
                *o += z.re;
            }
        }
        out
    }

    /// w_jᵀq(t) and its rate for one mesh.
    fn mesh_deflection(&self, j: usize, t: f64) -> (f64, f64) {
        self.flank_deflection(&self.delta, j, t)
    }

    /// Column j of block-major full-box coefficients (m per block) and its rate at time t.
    fn flank_deflection(&self, coefficients: &[C], j: usize, t: f64) -> (f64, f64) {
        let (e1, e2) = self.phases(t);
        let (mut d, mut dv) = (0.0, 0.0);
        for b in 0..self.grid.nb {
            let (p, q) = self.grid.pq(b);
            let f = e1[(p + self.grid.p as i32) as usize] * e2[(q + self.grid.q as i32) as usize];
            let z = coefficients[b * self.m + j] * f;
            d += z.re;
            dv -= self.frequency(p, q) * z.im;
        }
        (d, dv)
    }

    /// Generalized displacement q(t) (elastic part, M-orthogonal to r).
    pub fn displacement(&self, t: f64) -> DVector<f64> {
        DVector::from_vec(self.evaluate(&self.x, self.n, t, 0))
    }

    /// q'(t).
    pub fn velocity(&self, t: f64) -> DVector<f64> {
        DVector::from_vec(self.evaluate(&self.x, self.n, t, 1))
    }

    /// q''(t).
    pub fn acceleration(&self, t: f64) -> DVector<f64> {
        DVector::from_vec(self.evaluate(&self.x, self.n, t, 2))
    }

    /// Reported (transverse) mesh force of mesh j at time t,
    /// flank·cosβ_b·[k_j(t)(w_jᵀq + e_j − gap_j) + c_j(w_jᵀq' + e_j')], with k_j, e_j and the
    /// gap (the backlash on the coast flank) from the mesh itself.
    /// With tooth contact (`solve_contact`) it is cosβ_b·(N_d − N_c), the two flanks' forces by
    /// the contact law.
    pub fn mesh_force(&self, sys: &System, j: usize, t: f64) -> f64 {
        let mesh = &sys.meshes[j];
        let (d, dv) = self.mesh_deflection(j, t);
        if let Some(contact) = &self.contact {
            let (dc, dcv) = self.flank_deflection(&contact.coast, j, t);
            let om = 2.0 * PI * mesh.frequency_hz;
            let theta = om * t;
            let mut force = 0.0;
            for (coast, u, uv, sign) in [(false, d, dv, 1.0), (true, dc, dcv, -1.0)] {
                let (k, e, ev) = mesh.flank_terms(coast, theta, om);
                let (n, _, _) = flank_force(k, mesh.damping, u + e, uv + ev, contact.ramp[j]);
                force += sign * n;
            }
            return mesh.cos_base_helix * force;
        }
        // The mesh angle in the solve's sense (backwards where the torque brakes).
        let sense = self.omega[self.meshes[j].stage].signum();
        let angle = 2.0 * PI * (sense * mesh.frequency_hz * t - mesh.phase);
        let k = mesh.k0 * mesh.relative_stiffness(angle);
        // A load response (`solve_load_responses`) carries neither the error nor the gap.
        let md = &self.meshes[j];
        let (e, ev) = if md.error == ZERO {
            (0.0, 0.0)
        } else {
            mesh.error(angle, sense * 2.0 * PI * mesh.frequency_hz)
        };
        mesh.report_scale() * (k * (d + e - md.gap) + mesh.damping * (dv + ev))
    }

    /// 2-D spectrum of the reported force of mesh j (the full product, decision 10): orders
    /// |p| ≤ P+S+1, |q| ≤ Q for a differential mesh, |p| ≤ P, |q| ≤ Q+S+1 for an encased one.
    ///
    /// With tooth contact (`solve_contact`) the spectrum of the sampled contact forces, on
    /// the same orders, from the grid of `CONTACT_STATS_OVERSAMPLING`.
    pub fn mesh_force_spectrum(&self, j: usize) -> Spectrum {
        let md = &self.meshes[j];
        if self.contact.is_some() {
            return self.contact_force_spectrum(j);
        }
        let g = self.grid;
        let s_max = self.harmonics as i32;
        let (pe, qe) = if md.stage == 0 {
            (g.p + self.harmonics + 1, g.q)
        } else {
            (g.p, g.q + self.harmonics + 1)
        };
        let mut out = Spectrum::zeros(pe, qe);
        // Total deflection u = δ + e on the response box, indexed [fast + F][slow + Sl] with the
        // fast direction the one of the mesh's own stage.
        let (fmax, smax) = if md.stage == 0 {
            (g.p, g.q)
        } else {
            (g.q, g.p)
        };
        let ns = 2 * smax + 1;
        let mut u = vec![ZERO; (2 * fmax + 1) * ns];
        for a in -(fmax as i32)..=fmax as i32 {
            for b in -(smax as i32)..=smax as i32 {
                let (p, q) = if md.stage == 0 { (a, b) } else { (b, a) };
                let mut v = self.delta[g.index(p, q) * self.m + j];
                if b == 0 && a == 0 {
                    v -= md.gap;
                } else if b == 0 && a == 1 {
                    v += md.error;
                } else if b == 0 && a == -1 {
                    v += md.error.conj();
                }
                u[(a + fmax as i32) as usize * ns + (b + smax as i32) as usize] = v;
            }
        }
        let kap: Vec<C> = (-s_max..=s_max).map(|s| md.kappa_signed(s)).collect();
        let fe = fmax as i32 + s_max + 1;
        for a in -fe..=fe {
            for b in -(smax as i32)..=smax as i32 {
                let bi = (b + smax as i32) as usize;
                let mut acc = ZERO;
                for (si, k) in kap.iter().enumerate() {
                    let src = a - (si as i32 - s_max);
                    if src.unsigned_abs() as usize <= fmax {
                        acc += k * u[(src + fmax as i32) as usize * ns + bi];
                    }
                }
                let (p, q) = if md.stage == 0 { (a, b) } else { (b, a) };
                if a.unsigned_abs() as usize <= fmax {
                    acc += C::new(0.0, md.damping * self.frequency(p, q))
                        * u[(a + fmax as i32) as usize * ns + bi];
                }
                let i = out.idx(p, q).expect("inside the force box");
                out.coeffs[i] = acc * md.report_scale;
            }
        }
        out
    }

    /// Mesh-force statistics in the order of `sys.meshes` (which must be the solved system):
    /// mean, rms, rms_dynamic and mean_square_deviation exactly by Parseval; max, min and
    /// mean_abs_deviation on the torus grid (20 points per period of the highest order of the
    /// mesh-force spectrum in each direction).
    ///
    /// With tooth contact (`solve_contact`) every statistic is the grid mean over the contact
    /// forces sampled on `CONTACT_STATS_OVERSAMPLING`·(2P+1) × ·(2Q+1) points of the torus.
    pub fn mesh_stats(&self, sys: &System) -> Vec<MeshStats> {
        assert_eq!(
            sys.meshes.len(),
            self.m,
            "mesh_stats needs the system that was solved"
        );
        if let Some(contact) = &self.contact {
            return contact.stats.clone();
        }
        let spectra: Vec<Spectrum> = (0..self.m).map(|j| self.mesh_force_spectrum(j)).collect();
        let mut stats = Vec::with_capacity(self.m);
        // One torus evaluator per stage (spectra of a stage share their orders).
        let mut evaluators: [Option<std::rc::Rc<TorusGrid>>; 2] = [None, None];
        for (j, mesh) in sys.meshes.iter().enumerate() {
            let sp = &spectra[j];
            let st = self.meshes[j].stage;
            let ev = evaluators[st].get_or_insert_with(|| TorusGrid::shared(sp.p_max, sp.q_max));
            let fs = mesh.static_force;
            let (max, min, abs_dev) = ev.extremes(sp, fs);
            let mean = sp.mean();
            let dyn_sq = sp.dynamic_mean_square().max(0.0);
            stats.push(MeshStats {
                name: mesh.name.clone(),
                stage: mesh.stage,
                kind: mesh.kind,
                planet: mesh.planet,
                static_force: fs,
                mean,
                rms: (mean * mean + dyn_sq).sqrt(),
                rms_dynamic: dyn_sq.sqrt(),
                max,
                min,
                mean_square_deviation: (mean - fs).powi(2) + dyn_sq,
                mean_abs_deviation: abs_dev,
            });
        }
        stats
    }
}

/// Samples per period and retained order of the grid on which the statistics and spectra of a
/// contact solution are taken (twice the solver's default: its samples are among them).
pub const CONTACT_STATS_OVERSAMPLING: usize = 8;

impl SteadyState {
    /// True when the solution is one with tooth contact (`solve_contact`).
    pub fn has_contact(&self) -> bool {
        self.contact.is_some()
    }

    /// Newton iterations of a solution with tooth contact.
    pub fn newton_iterations(&self) -> Option<usize> {
        self.contact.as_ref().map(|c| c.newton_iterations)
    }

    /// The reported force of every mesh on the statistics grid, and that grid.
    fn contact_force_samples(&self, sys: &System) -> (Aft, Vec<Vec<f64>>) {
        let contact = self.contact.as_ref().expect("a contact solution");
        let g = self.grid;
        let n = [
            CONTACT_STATS_OVERSAMPLING * (2 * g.p + 1),
            CONTACT_STATS_OVERSAMPLING * (2 * g.q + 1),
        ];
        let aft = Aft::new(g, n, self.omega);
        let flanks = FlankSamples::new(sys, n);
        let m = self.m;
        let half = g.center * m;
        let len = aft.len();
        let mut buf = [vec![0.0; len], vec![0.0; len]];
        let forces = (0..m)
            .map(|j| {
                let mut force = vec![0.0; len];
                for (col, coefficients, sign) in
                    [(j, &self.delta, 1.0), (m + j, &contact.coast, -1.0)]
                {
                    let [x, xv] = &mut buf;
                    aft.to_samples(&coefficients[half..], m, j, false, x);
                    aft.to_samples(&coefficients[half..], m, j, true, xv);
                    let st = flanks.stage[col];
                    let (k, e, ev) = (&flanks.k[col], &flanks.e[col], &flanks.ev[col]);
                    for s in 0..len {
                        let i = aft.stage_index(s, st);
                        let (f, _, _) = flank_force(
                            k[i],
                            flanks.damping[col],
                            x[s] + e[i],
                            xv[s] + ev[i],
                            contact.ramp[j],
                        );
                        force[s] += sign * sys.meshes[j].cos_base_helix * f;
                    }
                }
                force
            })
            .collect();
        (aft, forces)
    }

    fn contact_force_spectrum(&self, j: usize) -> Spectrum {
        let contact = self.contact.as_ref().expect("a contact solution");
        contact.spectra[j].clone()
    }

    /// The statistics and spectra of a contact solution, from its sampled forces (stored with
    /// it by `solve_contact`: the spectra need the flank data of the system).
    pub(super) fn contact_results(&self, sys: &System) -> (Vec<MeshStats>, Vec<Spectrum>) {
        let (aft, forces) = self.contact_force_samples(sys);
        let stats = contact_mesh_stats(sys, &forces);
        let spectra = forces
            .iter()
            .enumerate()
            .map(|(j, f)| {
                let (pe, qe) = if self.meshes[j].stage == 0 {
                    (self.grid.p + self.harmonics + 1, self.grid.q)
                } else {
                    (self.grid.p, self.grid.q + self.harmonics + 1)
                };
                let box_grid = Grid::new(HarmonicOrders { p: pe, q: qe });
                let on_box = Aft::new(box_grid, aft.n, self.omega);
                let mut half = vec![ZERO; box_grid.nh()];
                on_box.to_half_box(f, &mut half, 1, 0);
                let mut out = Spectrum::zeros(pe, qe);
                out.coeffs = box_grid.full_box(1, |hh, _| half[hh]);
                out
            })
            .collect();
        (stats, spectra)
    }
}

/// Grid means of the sampled contact forces of every mesh (each sample one equal weight).
fn contact_mesh_stats(sys: &System, forces: &[Vec<f64>]) -> Vec<MeshStats> {
    let mut acc = Accumulator::new(sys);
    let mut sample = vec![0.0; forces.len()];
    for s in 0..forces.first().map_or(0, Vec::len) {
        for (v, f) in sample.iter_mut().zip(forces) {
            *v = f[s];
        }
        acc.add(&sample, 1.0);
    }
    acc.finish(sys)
}
