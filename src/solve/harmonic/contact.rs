//! Harmonic balance with tooth contact: the quasi-periodic steady state of the gearbox when its
//! teeth separate (docs/model.md §9.4).
//!
//! # Problem
//! Both flanks of every mesh act, each by the law of the time integrator (§15.3): a flank
//! pushes with N = k_f(φ_f)·δ_f + c·δ_f' while it is compressed and pushing, and not at all
//! otherwise, N = H(δ_f)·max(0, k_f δ_f + c δ_f'), with the drive flank's compression
//! δ_d = w_dᵀq + e_d and the coast flank's δ_c = w_cᵀq + e_c − j_bn, each with its own stiffness
//! and error along its own mesh angle. The drive flank's mean stiffness k0 and damping c stay in
//! the linear blocks D_pq (the assembly is about the drive flank: forward drive), so with the
//! 2m flank coordinates u = W₂ᵀ X (W₂ = [W_d W_c])
//!
//! ```text
//! D_pq X_pq + W₂ y_pq = F δ_pq,00,   y_d = N_d − k0 u_d − c u_d',   y_c = N_c
//! R(u) = u + H₂ y(u) − W₂ᵀ D⁻¹ F = 0,   H₂,pq = W₂ᵀ D_pq⁻¹ W₂      (2m × 2m per block)
//! ```
//! With the drive flank always in contact and the coast flank never, y_d = (k − k0)u_d + k e_d +
//! c e_d' and y_c = 0: the linear harmonic balance of `solve` (its excitation moved into y).
//!
//! # Solver
//! y(u) by alternating frequency–time on the torus (`Aft`): u and u' sampled on an N1 × N2 grid
//! (4(2P+1) × 4(2Q+1) by default), the forces evaluated there and projected back. Newton on R
//! with a backtracking line search; each step by GMRES, matrix-free (the Jacobian's product is the
//! same transform of ∂N/∂δ Δu + ∂N/∂δ' Δu'), right-preconditioned by `LinePreconditioner` (the
//! separating flanks' coefficients averaged along one torus direction).
//!
//! The law is discontinuous where a flank enters with δ' > 0 (the damping force c δ' appears at
//! once); the samples would then make R jump with the entry instant and Newton stall, so H(δ) is
//! the ramp min(1, δ/ε) with ε one grid step's travel of that mesh's deflection in the linear
//! steady state (2π·rms(u')/(ω N)): the damping force builds up over about one sample, the
//! impulse it loses is c ε/2. Newton reaches the wider ramps 16ε and 4ε first (continuation);
//! where that stalls, a homotopy blends the force from the linear law to the contact law.
//!
//! § numbers refer to the theory manual, docs/model.md.

use super::Spectrum;
use super::aft::Aft;
use super::blocks::{Blocks, Direct, Modal};
use super::cmat::{CMat, mul_real_left};
use super::gmres::{Krylov, gmres, wdot};
use super::lines::LinePreconditioner;
use super::problem::{Grid, Problem};
use super::{
    BlockSolver, C, HarmonicError, HarmonicOrders, SolveTimings, SolverOptions, SteadyState,
};
use super::{ZERO, solve_with};
use crate::model::System;
use crate::solve::metrics::MeshStats;
use nalgebra::DMatrix;
use std::f64::consts::PI;
use std::time::Instant;

/// Settings of the harmonic balance with contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactOptions {
    /// ‖R‖/‖W₂ᵀD⁻¹F‖ to reach (the static flank deflections set the scale).
    pub tolerance: f64,
    /// Newton iterations allowed.
    pub max_newton: usize,
    /// GMRES iterations allowed per Newton step.
    pub max_linear: usize,
    /// Samples per period in each direction, per retained order: N = `oversampling`·(2P+1).
    pub oversampling: usize,
}

impl Default for ContactOptions {
    fn default() -> Self {
        ContactOptions {
            tolerance: 1e-8,
            max_newton: 60,
            max_linear: 40,
            oversampling: 4,
        }
    }
}

/// The flank data of a contact solution that the results need.
#[derive(Debug, Clone)]
pub(super) struct ContactSolution {
    /// u_c = w_cᵀ X_pq of every mesh's coast flank, block-major (nb × m) over the whole box.
    pub(super) coast: Vec<C>,
    /// The ramp width ε of each mesh's contact law [m].
    pub(super) ramp: Vec<f64>,
    pub(super) newton_iterations: usize,
    /// The mesh statistics and force spectra from the sampled contact forces.
    pub(super) stats: Vec<MeshStats>,
    pub(super) spectra: Vec<Spectrum>,
}

/// Harmonic balance with tooth contact from the linear steady state (or from `start`, a solution
/// of a nearby operating point of the same gearbox and orders: the continuation of a sweep).
pub fn solve_contact(
    sys: &System,
    orders: HarmonicOrders,
    options: &ContactOptions,
    start: Option<&SteadyState>,
) -> Result<SteadyState, HarmonicError> {
    if !(options.tolerance.is_finite() && options.tolerance > 0.0 && options.tolerance < 1.0) {
        return Err(HarmonicError::Tolerance {
            value: options.tolerance,
        });
    }
    if options.max_newton < 1 || options.max_linear < 1 || options.oversampling < 1 {
        return Err(HarmonicError::ContactLimits {
            max_newton: options.max_newton,
            max_linear: options.max_linear,
            oversampling: options.oversampling,
        });
    }
    // The contact law's flank pair is written for the drive flank loaded, turning ahead.
    if let Some(mesh) = sys
        .meshes
        .iter()
        .find(|m| m.flank < 0.0 || sys.mesh_angle_direction(m.stage) < 0.0)
    {
        return Err(HarmonicError::NotForwardDrive {
            mesh: mesh.name.clone(),
        });
    }
    let t0 = Instant::now();
    let linear_options = SolverOptions::default();
    let pr = Problem::new(sys, orders, &linear_options)?;
    // The linear steady state sets the contact law's ramp (so the law is the operating
    // point's, whatever the start) and is the start unless a nearby solution is given.
    let linear = solve_with(sys, orders, &linear_options)?;
    let start = match start {
        Some(s) if s.orders == orders && s.n == pr.n && s.m == pr.m => s,
        _ => &linear,
    };
    let mut two = Problem::new(sys, orders, &linear_options)?;
    let m = pr.m;
    let w2 = DMatrix::from_fn(pr.n, 2 * m, |i, c| {
        if c < m {
            sys.meshes[c].w[i]
        } else {
            sys.meshes[c - m].other.w[i]
        }
    });
    two.wt = w2.transpose();
    two.w = w2;
    two.m = 2 * m;
    let (blocks, path) = match start.block_solver {
        BlockSolver::Modal => match Modal::new(sys, &two) {
            Ok(md) => (Blocks::Modal(Box::new(md)), BlockSolver::Modal),
            Err(_) => (Blocks::Direct(Direct::new(sys, &two)?), BlockSolver::Direct),
        },
        _ => (Blocks::Direct(Direct::new(sys, &two)?), BlockSolver::Direct),
    };
    let h = blocks.receptance(&two)?;
    let mut timings = SolveTimings {
        setup: t0.elapsed().as_secs_f64(),
        ..SolveTimings::default()
    };

    let t1 = Instant::now();
    let newton = Newton::new(sys, &two, &h, &blocks, options, start, &linear);
    let gnorm = wdot(&newton.weights, &newton.g, &newton.g).sqrt();
    if !(gnorm.is_finite() && gnorm > 0.0) {
        return Err(HarmonicError::ContactUnloaded);
    }
    // Continuation in the ramp width: the wider ramps are smoother and Newton reaches them from
    // the linear state; each solution starts the next, narrower one.
    let mut u = newton.u0.clone();
    let linear_start = flank_coordinates(&two, &linear);
    let mut iterations = 0;
    let mut residual = f64::NAN;
    // A start that already solves the final law (no flank leaves contact) takes no
    // continuation, nor does a neighbour's solution (a wider ramp could leave its branch): the
    // ladder of ramps only if Newton does not reach the final law from it.
    let final_width = RAMP_CONTINUATION.len() - 1;
    // A contact solution is a neighbour's; a linear state (given or not) takes the ladder.
    let continued = start.contact.is_some();
    let mut width = if continued
        || newton.relative_residual(&u, RAMP_CONTINUATION[final_width]) <= options.tolerance
    {
        final_width
    } else {
        0
    };
    let mut ladder_tried = !continued;
    while width < RAMP_CONTINUATION.len() {
        let scale = RAMP_CONTINUATION[width];
        let last = width == final_width;
        let tolerance = if last {
            options.tolerance
        } else {
            options.tolerance.max(1e-4)
        };
        match newton.solve(u.clone(), scale, tolerance) {
            Ok((next, its, rel)) => {
                u = next;
                iterations += its;
                residual = rel;
                width += 1;
            }
            Err(_) if last && !ladder_tried => {
                ladder_tried = true;
                width = 0;
            }
            Err(e) if last => match homotopy(&newton, &linear_start, options) {
                Some((next, its, rel)) => {
                    u = next;
                    iterations += its;
                    residual = rel;
                    break;
                }
                None => return Err(e),
            },
            // A wider ramp that stalls: the final width from the last solution.
            Err(_) => width = final_width,
        }
    }
    timings.iterations = t1.elapsed().as_secs_f64();

    let t2 = Instant::now();
    // X = D⁻¹ (F − W₂ y(u)).
    let y = newton.forces(&u, 1.0).y;
    let nh = two.grid.nh();
    let mut rhs = CMat::zeros(two.n, nh);
    for i in 0..two.n {
        rhs.re[(i, 0)] = sys.force[i];
    }
    let ym = CMat {
        re: DMatrix::from_fn(2 * m, nh, |c, hh| y[hh * 2 * m + c].re),
        im: DMatrix::from_fn(2 * m, nh, |c, hh| y[hh * 2 * m + c].im),
    };
    let wy = mul_real_left(&two.w, &ym);
    rhs.re -= &wy.re;
    rhs.im -= &wy.im;
    let x = blocks.solve(&rhs, &two);
    let coast_half = mul_real_left(&two.wt.rows(m, m).into_owned(), &x);
    timings.recovery = t2.elapsed().as_secs_f64();
    let mut steady = pr.finish(x, iterations, residual, path, timings, blocks.roots());
    steady.contact = Some(Box::new(ContactSolution {
        coast: pr.grid.full_box(m, |hh, j| coast_half.get(j, hh)),
        ramp: newton.ramp.clone(),
        newton_iterations: iterations,
        stats: vec![],
        spectra: vec![],
    }));
    let (stats, spectra) = steady.contact_results(sys);
    if let Some(c) = steady.contact.as_mut() {
        c.stats = stats;
        c.spectra = spectra;
    }
    Ok(steady)
}

/// The fallback where the ladder of ramps stalls: from the linear state, the force blended
/// from the linear law to the contact law in adaptive steps of λ at the ramp 4ε, then ε at
/// λ = 1; None if a step of λ below 1/32 stalls or Newton's budget is spent.
fn homotopy(
    newton: &Newton,
    linear: &[C],
    options: &ContactOptions,
) -> Option<(Vec<C>, usize, f64)> {
    let mut u = linear.to_vec();
    let (mut lambda, mut step, mut iterations): (f64, f64, usize) = (0.0, 0.25, 0);
    let loose = options.tolerance.max(1e-4);
    while lambda < 1.0 && iterations < HOMOTOPY_BUDGET {
        let next = (lambda + step).min(1.0);
        newton.blend.set(next);
        match newton.solve(u.clone(), 4.0, loose) {
            Ok((v, its, _)) => {
                iterations += its;
                u = v;
                lambda = next;
                step = (1.5 * step).min(0.5);
            }
            Err(_) => {
                iterations += STAGNATION_WINDOW;
                step *= 0.5;
                if step < 1.0 / 32.0 {
                    break;
                }
            }
        }
    }
    newton.blend.set(1.0);
    if lambda < 1.0 {
        return None;
    }
    let (v, its, rel) = newton.solve(u, 1.0, options.tolerance).ok()?;
    Some((v, iterations + its, rel))
}

/// Newton iterations the homotopy may spend.
const HOMOTOPY_BUDGET: usize = 30;

/// Newton stops when its residual has not halved over this many iterations.
const STAGNATION_WINDOW: usize = 6;

/// The ramp widths of the continuation, in units of the final one.
const RAMP_CONTINUATION: [f64; 3] = [16.0, 4.0, 1.0];

/// u = W₂ᵀ X of a steady state on the half box: its drive- and coast-flank coordinates.
fn flank_coordinates(two: &Problem, state: &SteadyState) -> Vec<C> {
    let (grid, mm) = (two.grid, two.m);
    let mut u = vec![ZERO; grid.nh() * mm];
    for hh in 0..grid.nh() {
        let (p, q) = grid.pq(grid.center + hh);
        let xb = state.coefficient(p, q).expect("inside the box");
        for c in 0..mm {
            let mut v: C = (0..two.n).map(|i| xb[i] * two.w[(i, c)]).sum();
            if hh == 0 {
                v.im = 0.0;
            }
            u[hh * mm + c] = v;
        }
    }
    u
}

/// One flank's force and its derivatives by compression and compression rate: the integrator's
/// law with the entry ramp H(δ) = min(1, δ/ε).
pub(super) fn flank_force(k: f64, c: f64, d: f64, dv: f64, ramp: f64) -> (f64, f64, f64) {
    if d <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    let push = k * d + c * dv;
    if push <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    if d >= ramp {
        (push, k, c)
    } else {
        let s = d / ramp;
        (s * push, s * k + push / ramp, s * c)
    }
}

/// Stiffness, error and error rate of both flanks along their stage's direction.
pub(super) struct FlankSamples {
    /// Per flank column (drive 0..m, coast m..2m): k(θ_a), e(θ_a), e'(θ_a) at θ_a = 2πa/N.
    pub(super) k: Vec<Vec<f64>>,
    pub(super) e: Vec<Vec<f64>>,
    pub(super) ev: Vec<Vec<f64>>,
    pub(super) stage: Vec<usize>,
    pub(super) damping: Vec<f64>,
}

impl FlankSamples {
    pub(super) fn new(sys: &System, n: [usize; 2]) -> FlankSamples {
        let m = sys.meshes.len();
        let mut out = FlankSamples {
            k: Vec::with_capacity(2 * m),
            e: Vec::with_capacity(2 * m),
            ev: Vec::with_capacity(2 * m),
            stage: Vec::with_capacity(2 * m),
            damping: Vec::with_capacity(2 * m),
        };
        for coast in [false, true] {
            for mesh in &sys.meshes {
                let st = mesh.stage.index();
                let ns = n[st];
                let om = 2.0 * PI * mesh.frequency_hz;
                let (mut k, mut e, mut ev) = (vec![0.0; ns], vec![0.0; ns], vec![0.0; ns]);
                for a in 0..ns {
                    let th = 2.0 * PI * a as f64 / ns as f64;
                    (k[a], e[a], ev[a]) = mesh.flank_terms(coast, th, om);
                }
                out.k.push(k);
                out.e.push(e);
                out.ev.push(ev);
                out.stage.push(st);
                out.damping.push(mesh.damping);
            }
        }
        out
    }
}

/// The flank forces of a state on the grid and what Newton needs of them.
struct Forces {
    /// y on the half box (nh × 2m, block-major).
    y: Vec<C>,
    /// ∂y/∂u and ∂y/∂u' at every sample, per column.
    du: Vec<Vec<f64>>,
    dv: Vec<Vec<f64>>,
}

struct Newton<'a> {
    grid: Grid,
    mm: usize,
    omega: [f64; 2],
    h: &'a [C],
    aft: Aft,
    flanks: FlankSamples,
    /// The linear parts already in D: k0 and c on the drive columns, 0 on the coast ones.
    k_lin: Vec<f64>,
    c_lin: Vec<f64>,
    ramp: Vec<f64>,
    /// The share λ of the contact law in the force, (1 − λ) of the linear one: 1 but in the
    /// homotopy that a stalled ladder of ramps falls back to.
    blend: std::cell::Cell<f64>,
    /// W₂ᵀ D⁻¹ F (block 0 only).
    g: Vec<C>,
    u0: Vec<C>,
    weights: Vec<f64>,
    options: ContactOptions,
}

impl<'a> Newton<'a> {
    fn new(
        sys: &System,
        two: &'a Problem,
        h: &'a [C],
        blocks: &Blocks,
        options: &ContactOptions,
        start: &SteadyState,
        linear: &SteadyState,
    ) -> Newton<'a> {
        let grid = two.grid;
        let (m, mm, nh) = (two.m / 2, two.m, grid.nh());
        let n = [
            options.oversampling * (2 * grid.p + 1),
            options.oversampling * (2 * grid.q + 1),
        ];
        let aft = Aft::new(grid, n, two.omega);
        let flanks = FlankSamples::new(sys, n);
        let mut rhs = CMat::zeros(two.n, nh);
        for i in 0..two.n {
            rhs.re[(i, 0)] = sys.force[i];
        }
        let gx = mul_real_left(&two.wt, &blocks.solve(&rhs, two));
        let mut g = vec![ZERO; nh * mm];
        for (c, v) in g.iter_mut().take(mm).enumerate() {
            *v = C::new(gx.re[(c, 0)], 0.0);
        }
        let u0 = flank_coordinates(two, start);
        let mut k_lin = vec![0.0; mm];
        let mut c_lin = vec![0.0; mm];
        for (j, mesh) in sys.meshes.iter().enumerate() {
            k_lin[j] = mesh.k0;
            c_lin[j] = mesh.damping;
        }
        // ε: one grid step's travel of the flank's deflection in the linear steady state.
        let ul = flank_coordinates(two, linear);
        let mut ramp = vec![0.0; m];
        let mut v = vec![0.0; aft.len()];
        for (j, r) in ramp.iter_mut().enumerate() {
            aft.to_samples(&ul, mm, j, true, &mut v);
            let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
            let st = flanks.stage[j];
            let om = two.omega[st];
            let floor = 1e-3 * sys.meshes[j].static_force.abs()
                / (sys.meshes[j].k0 * sys.meshes[j].cos_base_helix);
            *r = (2.0 * PI * rms / (om * n[st] as f64)).max(floor).max(1e-12);
        }
        let weights = (0..nh * mm)
            .map(|i| if i < mm { 1.0 } else { 2.0 })
            .collect();
        Newton {
            grid,
            mm,
            omega: two.omega,
            h,
            aft,
            flanks,
            k_lin,
            c_lin,
            ramp,
            blend: std::cell::Cell::new(1.0),
            g,
            u0,
            weights,
            options: *options,
        }
    }

    fn forces(&self, u: &[C], scale: f64) -> Forces {
        let (mm, m) = (self.mm, self.mm / 2);
        let blend = self.blend.get();
        let ns = self.aft.len();
        let nh = self.grid.nh();
        let mut y = vec![ZERO; nh * mm];
        let mut du = Vec::with_capacity(mm);
        let mut dv = Vec::with_capacity(mm);
        let (mut x, mut xv, mut f) = (vec![0.0; ns], vec![0.0; ns], vec![0.0; ns]);
        for c in 0..mm {
            self.aft.to_samples(u, mm, c, false, &mut x);
            self.aft.to_samples(u, mm, c, true, &mut xv);
            let st = self.flanks.stage[c];
            let (k, e, ev) = (&self.flanks.k[c], &self.flanks.e[c], &self.flanks.ev[c]);
            let damping = self.flanks.damping[c];
            let ramp = scale * self.ramp[c % m];
            let (mut a, mut b) = (vec![0.0; ns], vec![0.0; ns]);
            for s in 0..ns {
                let i = self.aft.stage_index(s, st);
                let (d, dd) = (x[s] + e[i], xv[s] + ev[i]);
                let (mut nf, mut dn, mut dnv) = flank_force(k[i], damping, d, dd, ramp);
                if blend < 1.0 {
                    // The homotopy towards the contact law from the linear one (the drive
                    // flank always in contact, the coast flank never).
                    let (lf, ld, ldv) = if c < m {
                        (k[i] * d + damping * dd, k[i], damping)
                    } else {
                        (0.0, 0.0, 0.0)
                    };
                    nf = blend * nf + (1.0 - blend) * lf;
                    dn = blend * dn + (1.0 - blend) * ld;
                    dnv = blend * dnv + (1.0 - blend) * ldv;
                }
                f[s] = nf - self.k_lin[c] * x[s] - self.c_lin[c] * xv[s];
                a[s] = dn - self.k_lin[c];
                b[s] = dnv - self.c_lin[c];
            }
            self.aft.to_half_box(&f, &mut y, mm, c);
            du.push(a);
            dv.push(b);
        }
        Forces { y, du, dv }
    }

    /// ‖R(u)‖/‖g‖ with the ramp `scale` times the final one.
    fn relative_residual(&self, u: &[C], scale: f64) -> f64 {
        let (_, norm) = self.residual(u, &self.forces(u, scale).y);
        norm / wdot(&self.weights, &self.g, &self.g).sqrt()
    }

    /// R = u + H₂ y − g and its weighted norm.
    fn residual(&self, u: &[C], y: &[C]) -> (Vec<C>, f64) {
        let mut r = self.apply_h(y);
        for (i, v) in r.iter_mut().enumerate() {
            *v += u[i] - self.g[i];
        }
        let norm = wdot(&self.weights, &r, &r).sqrt();
        (r, norm)
    }

    /// H₂,pq z_pq blockwise.
    fn apply_h(&self, z: &[C]) -> Vec<C> {
        let mm = self.mm;
        let mut out = vec![ZERO; z.len()];
        for hh in 0..self.grid.nh() {
            let hb = &self.h[hh * mm * mm..(hh + 1) * mm * mm];
            let zb = &z[hh * mm..(hh + 1) * mm];
            for i in 0..mm {
                let row = &hb[i * mm..(i + 1) * mm];
                let mut acc: C = row.iter().zip(zb).map(|(a, b)| a * b).sum();
                if hh == 0 {
                    acc.im = 0.0;
                }
                out[hh * mm + i] = acc;
            }
        }
        out
    }

    /// J Δ = Δ + H₂ (∂y/∂u Δu + ∂y/∂u' Δu') by the same transforms.
    fn jacobian(&self, jac: &Forces, d: &[C], out: &mut [C]) {
        let mm = self.mm;
        let ns = self.aft.len();
        let (mut x, mut xv) = (vec![0.0; ns], vec![0.0; ns]);
        let mut dy = vec![ZERO; d.len()];
        for c in 0..mm {
            if jac.du[c].iter().all(|v| *v == 0.0) && jac.dv[c].iter().all(|v| *v == 0.0) {
                continue;
            }
            self.aft.to_samples(d, mm, c, false, &mut x);
            self.aft.to_samples(d, mm, c, true, &mut xv);
            for s in 0..ns {
                x[s] = jac.du[c][s] * x[s] + jac.dv[c][s] * xv[s];
            }
            self.aft.to_half_box(&x, &mut dy, mm, c);
        }
        let hy = self.apply_h(&dy);
        for i in 0..d.len() {
            out[i] = d[i] + hy[i];
        }
    }

    /// Newton with backtracking from the start: (u, iterations, relative residual).
    fn solve(
        &self,
        start: Vec<C>,
        scale: f64,
        tolerance: f64,
    ) -> Result<(Vec<C>, usize, f64), HarmonicError> {
        let gnorm = wdot(&self.weights, &self.g, &self.g).sqrt();
        let len = start.len();
        let mut u = start;
        let mut state = self.forces(&u, scale);
        let (mut r, mut rnorm) = self.residual(&u, &state.y);
        let restart = 60;
        let mut krylov = Krylov::new(len, restart);
        let mut total_linear = 0;
        let mut history = Vec::with_capacity(self.options.max_newton);
        for it in 0..self.options.max_newton {
            let rel = rnorm / gnorm;
            if rel <= tolerance {
                return Ok((u, it, rel));
            }
            // Stagnation (no quasi-periodic state near this start, or a fold): stop early.
            history.push(rel);
            if it >= STAGNATION_WINDOW && rel > 0.5 * history[it - STAGNATION_WINDOW] {
                return Err(HarmonicError::ContactNoConvergence {
                    newton: it,
                    linear: total_linear,
                    residual: rel,
                    ramp: scale,
                });
            }
            let pre = LinePreconditioner::new(
                self.grid,
                self.omega,
                self.aft.n,
                self.h,
                &state.du,
                &state.dv,
                &self.flanks.stage,
            );
            let mut tmp = vec![ZERO; len];
            let mut apply = |z: &[C], out: &mut [C]| {
                pre.apply(z, &mut tmp);
                self.jacobian(&state, &tmp, out);
            };
            let minus_r: Vec<C> = r.iter().map(|v| -v).collect();
            let mut z = vec![ZERO; len];
            // Inexact Newton: a linear tolerance that tightens as the residual falls.
            let eta = (0.1 * rel.sqrt())
                .clamp(1e-6, 1e-2)
                .max(0.1 * self.options.tolerance / rel);
            let (its, _) = gmres(
                &mut apply,
                &minus_r,
                &mut z,
                &self.weights,
                eta.min(1e-2),
                restart,
                self.options.max_linear,
                &mut krylov,
            )
            .unwrap_or_else(|e| e);
            total_linear += its;
            let mut step = vec![ZERO; len];
            pre.apply(&z, &mut step);
            // Backtracking on ‖R‖.
            let mut lambda = 1.0;
            let mut accepted = false;
            for _ in 0..12 {
                let trial: Vec<C> = u.iter().zip(&step).map(|(a, b)| a + b * lambda).collect();
                let st = self.forces(&trial, scale);
                let (rt, nt) = self.residual(&trial, &st.y);
                if nt.is_finite() && nt <= (1.0 - 1e-4 * lambda) * rnorm {
                    u = trial;
                    state = st;
                    r = rt;
                    rnorm = nt;
                    accepted = true;
                    break;
                }
                lambda *= 0.5;
            }
            if !accepted {
                return Err(HarmonicError::ContactNoConvergence {
                    newton: it + 1,
                    linear: total_linear,
                    residual: rnorm / gnorm,
                    ramp: scale,
                });
            }
        }
        let rel = rnorm / gnorm;
        if rel <= tolerance {
            Ok((u, self.options.max_newton, rel))
        } else {
            Err(HarmonicError::ContactNoConvergence {
                newton: self.options.max_newton,
                linear: total_linear,
                residual: rel,
                ramp: scale,
            })
        }
    }
}
