//! Harmonic-balance ("Fourier series method") steady state of the linear quasi-periodic model
//! (docs/model.md §9, §0.1 decisions 6 and 10).
//!
//! # Problem
//! `M q'' + (C + G) q' + K(t) q = F + F_e(t)` exactly as in `System::conventions()`. The
//! differential-stage meshes turn at ω1 = 2π f_m1, the encased-stage meshes at ω2 = 2π f_m2; the
//! two are treated as incommensurate and the response is sought on the 2-torus,
//!
//! ```text
//! q(t) = Σ_{|p|≤P, |q|≤Q} X_pq e^{iΩ_pq t},   Ω_pq = pω1 + qω2      (full box, combination tones)
//! [K̄ + iΩ_pq (C+G) − Ω_pq² M] X_pq + Σ_{j∈stage 1} Σ_{s=±1..±S} κ_js w_j w_jᵀ X_{p−s,q}
//!                                  + Σ_{j∈stage 2} Σ_{s=±1..±S} κ_js w_j w_jᵀ X_{p,q−s} = F_pq
//! κ_js = k0_j (a_s − i b_s)/2 · e^{−i2πsγ_j} (s > 0),  κ_{j,−s} = conj(κ_js)
//! ```
//! with blocks outside the box taken as zero. F_pq holds the static F at (0,0) and the exact
//! Fourier coefficients of F_e = −Σ_j w_j [k_j (e_j − g_j) + c_j e_j'] (k_j e_j is the product of
//! the stiffness series and a first harmonic: orders 0..S+1, truncated to the box). g_j is the
//! loaded flank's gap at q = 0: zero on the drive flank, the backlash on the coast flank (a
//! negative input torque, astern), whose meshes carry the mirrored phases and line of action
//! (`model::Mesh::flank`); k_j g_j holds the coast flank a backlash away. The (0,0) block
//! is singular along the rigid-body rotation r; it carries the constraint (M r)ᵀ X_00 = 0
//! (decision 6, as `model::statics`). The mesh forces do not see that component (w_jᵀ r = 0).
//!
//! # Solver
//! The real-valued response gives X_{−p,−q} = conj(X_pq), so only the half box
//! {p > 0} ∪ {p = 0, q ≥ 0} is stored and solved for. The mesh coupling acts only through the m
//! mesh coordinates δ_pq = Wᵀ X_pq (W = [w_1 … w_m]), so the block system is reduced exactly to
//! them (a Schur complement onto mesh coordinates):
//!
//! ```text
//! X_pq = D_pq⁻¹ (F_pq − W y_pq),   y_pq = (κ ⋆ δ)_pq   (the shift-convolution above)
//! δ_pq + H_pq y_pq = Wᵀ D_pq⁻¹ F_pq,   H_pq = Wᵀ D_pq⁻¹ W  (m × m mesh receptance)
//! ```
//! The reduced system (m = 16 unknowns per block) is solved by restarted GMRES (real
//! coefficients in the conjugate-symmetric subspace, no allocation inside the iteration); one
//! operator application costs O(blocks · (m² + m S)).
//!
//! The block inverses D_pq⁻¹ come from one of two paths:
//! * **modal** (default when it applies): one damped eigen-decomposition per operating point of the
//!   first-order form of the mean system, restricted to the M-orthogonal complement of r (exact
//!   when K̄ r = rᵀK̄ = (C+G) r = rᵀ(C+G) = 0, which holds for the model without gyroscopic
//!   terms: every element acts through a deformation that a rigid rotation leaves at zero).
//!   Then D(Ω)⁻¹ = Φ diag(1/(iΩ − λ_k)) Ψ for every block Ω ≠ 0, and all H_pq, all block
//!   solves and the full-space residual are a few dense real matrix products. The (0,0) block is
//!   the bordered static problem [[K̄, M r], [(M r)ᵀ, 0]], solved by one real LU (the modal sum
//!   would lose accuracy there: ‖A‖/|λ_min| ≈ 1e6 for the reference gearbox).
//! * **direct**: one complex LU per half-box block, the (0,0) block bordered with (M r)ᵀ. Used
//!   when the rigid-body conditions fail (e.g. gyroscopic terms on), if the eigen-decomposition
//!   fails, or if the modal path does not reach the tolerance.
//!
//! Whatever the path, the solution is checked against the full (not reduced) block equations:
//! `residual()` is ‖F − 𝒜X‖/‖F‖ over all (2P+1)(2Q+1) blocks (the (0,0) block with the
//! constraint force along M r as a free unknown, as in the bordered system), and iterative
//! refinement runs until it is below the tolerance (1e-10 by default).
//!
//! # Metrics (decision 10)
//! The reported force of mesh j is F_j = ±cosβ_b,j [k_j (w_jᵀq + e_j − g_j) + c_j (w_jᵀq' + e_j')]
//! (negative on the coast flank), the
//! full product of the truncated spectra: for a differential mesh its spectrum has orders
//! |p| ≤ P+S+1, |q| ≤ Q (encased: |p| ≤ P, |q| ≤ Q+S+1). Mean, RMS, dynamic RMS and the mean
//! square deviation about F_s are exact time averages by Parseval; max, min and the mean absolute
//! deviation are sampled on the torus (ω1 t, ω2 t) with 20 points per period of the highest order
//! of that spectrum in each direction (separable sums: one small complex product over the fast
//! direction, then one real matrix product over the slow direction).
//!
//! Caveat: the torus averages equal time averages when no combination tone Ω_pq, (p,q) ≠ (0,0),
//! in the box vanishes (f_m1/f_m2 not a ratio of small integers). For the reference gearbox
//! f_m1/f_m2 = 6825/2332, far outside any box used.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

mod aft;
mod blocks;
mod cmat;
mod contact;
mod eigen;
mod gmres;
mod lines;
mod problem;
mod response;
mod run;
mod spectrum;

pub use contact::{ContactOptions, solve_contact};
pub use spectrum::Spectrum;

use crate::model::System;
use nalgebra::DVector;
use num_complex::Complex64;
use problem::{Grid, MeshData, Problem};

type C = Complex64;
const ZERO: C = C::new(0.0, 0.0);

/// Largest order accepted in either direction (memory and run time grow as (2P+1)(2Q+1)).
pub const MAX_ORDER: usize = 64;

/// Points per period of the highest order of a mesh-force spectrum on the torus (decision 10).
pub const TORUS_POINTS_PER_PERIOD: usize = 20;

/// Retained response orders: |p| ≤ P in ω1 (differential meshes), |q| ≤ Q in ω2 (encased).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct HarmonicOrders {
    pub p: usize,
    pub q: usize,
}

impl Default for HarmonicOrders {
    /// P = Q = 8 (decision 10).
    fn default() -> Self {
        HarmonicOrders { p: 8, q: 8 }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HarmonicError {
    #[error(
        "harmonic balance did not converge: relative residual {residual:e} after {iterations} GMRES iterations"
    )]
    NoConvergence { iterations: usize, residual: f64 },
    #[error(
        "the harmonic block (p, q) = ({p}, {q}) is singular: the mean system has an undamped root at that frequency or is not supported beyond the rigid-body rotation"
    )]
    Singular { p: i32, q: i32 },
    /// Harmonic orders P or Q outside 1..=`MAX_ORDER`.
    #[error(
        "harmonic orders (p, q) = ({p}, {q}) are outside the allowed range: 1 to {MAX_ORDER} each"
    )]
    Orders { p: usize, q: usize },
    /// `SolverOptions::tolerance` outside (0, 1).
    #[error("tolerance {value} is outside the allowed range: 0 < value < 1")]
    Tolerance { value: f64 },
    /// `SolverOptions::restart` or `max_iterations` is 0.
    #[error("restart and max_iterations must be at least 1")]
    IterationLimits {
        restart: usize,
        max_iterations: usize,
    },
    /// The harmonic balance with tooth contact stalled or ran out of iterations.
    #[error(
        "the harmonic balance with tooth contact did not converge: relative residual {residual:e} \
         after {newton} Newton iterations ({linear} GMRES iterations), entry ramp {ramp}×ε"
    )]
    ContactNoConvergence {
        newton: usize,
        linear: usize,
        residual: f64,
        ramp: f64,
    },
    /// No static mesh load (zero torque): nothing sets the scale of the contact residual.
    #[error(
        "the harmonic balance with tooth contact needs a static mesh load (a non-zero input torque)"
    )]
    ContactUnloaded,
    /// `ContactOptions` with a limit of 0.
    #[error(
        "contact options: max_newton ({max_newton}), max_linear ({max_linear}) and oversampling \
         ({oversampling}) must each be at least 1"
    )]
    ContactLimits {
        max_newton: usize,
        max_linear: usize,
        oversampling: usize,
    },
    #[error("the system has no meshes")]
    NoMeshes,
    /// A static load of `solve_load_responses` that is not a finite vector of the DOFs.
    #[error(
        "a static load has {entries} entries or a value that is not finite; the system has {dofs} DOFs"
    )]
    LoadSize { entries: usize, dofs: usize },
    /// The system has no mesh in one stage (`stage`: "differential", "encased").
    #[error("the system has no {stage}-stage meshes: the two-frequency basis needs both")]
    NoStageMeshes { stage: &'static str },
    /// A mesh on its coast flank (negative input torque) in the solve with tooth contact.
    #[error(
        "mesh {mesh}: the harmonic balance with tooth contact assumes forward drive (the drive \
         flank loaded, a positive input torque); the linear one takes either flank"
    )]
    NotForwardDrive { mesh: String },
    /// A mesh frequency that is not finite and positive.
    #[error(
        "mesh {mesh}: frequency {frequency_hz} Hz is outside the allowed range: finite and > 0"
    )]
    MeshFrequency { mesh: String, frequency_hz: f64 },
    /// A mesh frequency that differs from the first mesh of its stage.
    #[error("mesh {mesh}: frequency {frequency_hz} Hz differs from the other meshes of its stage")]
    StageFrequency { mesh: String, frequency_hz: f64 },
    /// A mesh gradient whose length is not the number of DOFs.
    #[error("mesh {mesh}: gradient has {entries} entries, the system {dofs} DOFs")]
    GradientSize {
        mesh: String,
        entries: usize,
        dofs: usize,
    },
    /// A system matrix (`matrix`: "mass", "damping", "gyroscopic", "stiffness") that is not
    /// n × n or has a value that is not finite.
    #[error("the {matrix} matrix is not a finite {n} × {n} matrix")]
    Matrix { matrix: &'static str, n: usize },
    #[error("mesh data (stiffness series, error, damping) must be finite")]
    MeshDataNotFinite,
    /// `BlockSolver::Modal` requested where the rigid-body conditions do not hold.
    #[error(
        "block_solver = modal needs K̄r = rᵀK̄ = (C+G)r = rᵀ(C+G) = 0 (not the case, e.g. with \
         gyroscopic terms): use auto or direct"
    )]
    ModalNotApplicable,
    /// The reduced mass matrix of the modal path has no Cholesky factor.
    #[error("the mass matrix is not positive definite")]
    MassNotPositiveDefinite,
    /// The Cholesky factor of the reduced mass matrix cannot be inverted.
    #[error("the mass matrix is singular")]
    MassSingular,
}

/// How the per-harmonic blocks D_pq = K̄ + iΩ(C+G) − Ω²M are inverted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BlockSolver {
    /// Modal when the rigid-body conditions hold, direct otherwise or as a fallback.
    #[default]
    Auto,
    /// Damped eigen-decomposition of the mean system (fast).
    Modal,
    /// One complex LU per block (robust reference).
    Direct,
}

/// Solver settings; `SolverOptions::default()` is what `solve` uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Relative residual of the full block equations to reach.
    pub tolerance: f64,
    /// Total GMRES iterations allowed (all restarts and refinement passes).
    pub max_iterations: usize,
    /// GMRES restart length.
    pub restart: usize,
    pub block_solver: BlockSolver,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            tolerance: 1e-10,
            max_iterations: 1000,
            restart: 60,
            block_solver: BlockSolver::Auto,
        }
    }
}

/// Wall-clock split of one solve [s].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SolveTimings {
    /// Block inverses: eigen-decomposition or LU factorizations, and the mesh receptances H_pq.
    pub setup: f64,
    /// GMRES iterations on the reduced mesh-coordinate system.
    pub iterations: f64,
    /// Block solves for X, full-space residual checks and refinement.
    pub recovery: f64,
}

/// The harmonic-balance steady state at one operating point.
#[derive(Debug, Clone)]
pub struct SteadyState {
    orders: HarmonicOrders,
    grid: Grid,
    omega: [f64; 2],
    n: usize,
    m: usize,
    harmonics: usize,
    meshes: Vec<MeshData>,
    /// X_pq for every block of the box, block-major (nb × n).
    x: Vec<C>,
    /// δ_pq = Wᵀ X_pq, block-major (nb × m).
    delta: Vec<C>,
    iterations: usize,
    residual: f64,
    block_solver: BlockSolver,
    timings: SolveTimings,
    /// Eigenvalues of the first-order mean system (modal path only).
    roots: Option<Vec<C>>,
    /// The coast flanks and contact law of a solution with tooth contact (`solve_contact`).
    contact: Option<Box<contact::ContactSolution>>,
}

/// Solves the harmonic balance with the default options (tolerance 1e-10).
pub fn solve(sys: &System, orders: HarmonicOrders) -> Result<SteadyState, HarmonicError> {
    solve_with(sys, orders, &SolverOptions::default())
}

/// Solves the harmonic balance with explicit solver options.
pub fn solve_with(
    sys: &System,
    orders: HarmonicOrders,
    options: &SolverOptions,
) -> Result<SteadyState, HarmonicError> {
    let mut states = solve_many(sys, orders, options, &[], true)?;
    Ok(states.remove(0))
}

/// The responses of `sys` (default options) to static loads: each a generalized force of the
/// mean (0,0) block, solved from one set of block inverses without the transmission errors and
/// the gaps. The model being linear, the steady state under the force F + Σ a_i f_i is that of
/// F (`solve`) plus Σ a_i times the i-th response (their spectra, mesh forces and coefficients
/// add); the responses' mesh forces are the homogeneous k(t)(wᵀq) + c(wᵀq').
pub fn solve_load_responses(
    sys: &System,
    orders: HarmonicOrders,
    loads: &[DVector<f64>],
) -> Result<Vec<SteadyState>, HarmonicError> {
    if let Some(load) = loads
        .iter()
        .find(|l| l.len() != sys.dof() || l.iter().any(|x| !x.is_finite()))
    {
        return Err(HarmonicError::LoadSize {
            entries: load.len(),
            dofs: sys.dof(),
        });
    }
    solve_many(sys, orders, &SolverOptions::default(), loads, false)
}

fn solve_many(
    sys: &System,
    orders: HarmonicOrders,
    options: &SolverOptions,
    loads: &[DVector<f64>],
    own: bool,
) -> Result<Vec<SteadyState>, HarmonicError> {
    let problem = Problem::new(sys, orders, options)?;
    let rigid_ok = problem.rigid_body_conditions_hold(sys);
    match options.block_solver {
        BlockSolver::Direct => problem.run_with_loads(sys, BlockSolver::Direct, loads, own),
        BlockSolver::Modal => {
            if !rigid_ok {
                return Err(HarmonicError::ModalNotApplicable);
            }
            problem.run_with_loads(sys, BlockSolver::Modal, loads, own)
        }
        BlockSolver::Auto => {
            if rigid_ok {
                match problem.run_with_loads(sys, BlockSolver::Modal, loads, own) {
                    Ok(s) => return Ok(s),
                    // Only a modal path that does not converge falls back to the direct one; a
                    // singular block is a property of the system, not of the path.
                    Err(HarmonicError::NoConvergence { .. }) => {}
                    Err(e) => return Err(e),
                }
            }
            problem.run_with_loads(sys, BlockSolver::Direct, loads, own)
        }
    }
}
