//! Harmonic balance with tooth contact: the periodic steady state of a linear system whose
//! meshes are piecewise-linear contacts with backlash, by the alternating frequency–time (AFT)
//! method (Cameron & Griffin 1989, J. Appl. Mech. 56(1)), Newton on the Fourier coefficients and
//! natural continuation in frequency (docs/model.md §15.3).
//!
//! ```text
//! M q'' + C q' + K q + Σ_j w_j f_j(δ_j, δ_j') = F0 + Fc cos ωt + Fs sin ωt,   δ_j = w_jᵀ q
//! f_j = k_j g(δ_j) + c_j δ_j',   g(δ) = δ (δ > 0, drive flank), 0 (−b_j ≤ δ ≤ 0, inside the
//!                                backlash), δ + b_j (δ < −b_j, coast flank)
//! ```
//! — Kahraman & Singh's clearance law (1990, J. Sound Vib. 142(1)): the mesh's viscous damping
//! acts throughout, the stiffness only while a flank is compressed. (The time integrator damps
//! only in contact, `galpha::contact`; here the force must be continuous in time: a damping force
//! that jumps at each entry makes the sampled residual jump with the switching instants, and
//! Newton stalls.) q(t) = a_0 + Σ_{n=1..H} a_n cos nωt + b_n sin nωt; the mesh forces are
//! evaluated at N samples of the period and projected back (AFT); the Jacobian is the projection
//! of the compressed flanks' k_j and of c_j (exact for the piecewise-linear law away from the
//! switching instants). A sweep takes each frequency from the solution at the previous one,
//! so an up-sweep and a down-sweep follow the two branches of a softening resonance to their
//! folds and jump there.
//!
//! Scope: a time-invariant linear part and one excitation frequency (a gear pair, one stage at
//! its mesh frequency). The gearbox's steady state (two incommensurate mesh frequencies on a
//! torus, time-varying mesh stiffness) stays the linear harmonic balance of `harmonic`.

use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// One contact: deflection δ = wᵀq, stiffness and damping while a flank carries, backlash.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactMesh {
    pub w: DVector<f64>,
    pub stiffness: f64,
    pub damping: f64,
    /// Normal backlash b ≥ 0 [m]: the coast flank carries below δ = −b.
    pub backlash: f64,
}

/// The linear part (without the meshes) and the contacts.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSystem {
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    pub meshes: Vec<ContactMesh>,
}

/// F(t) = mean + cos·cos ωt + sin·sin ωt.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    pub mean: DVector<f64>,
    pub cos: DVector<f64>,
    pub sin: DVector<f64>,
}

/// Truncation and Newton controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BalanceOptions {
    /// Harmonics H of the response.
    pub harmonics: usize,
    /// Samples N per period of the AFT evaluation (≥ 4H; more resolve the switching instants).
    pub samples: usize,
    /// ‖residual‖ ≤ tolerance · ‖F‖.
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for BalanceOptions {
    fn default() -> Self {
        BalanceOptions {
            harmonics: 16,
            samples: 256,
            tolerance: 1e-9,
            max_iterations: 60,
        }
    }
}

/// A periodic steady state.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicState {
    pub omega: f64,
    /// [a_0, a_1, b_1, …, a_H, b_H], each of the system's dimension.
    pub coefficients: Vec<DVector<f64>>,
    pub iterations: usize,
    /// ‖residual‖ / ‖F‖ at the end.
    pub residual: f64,
    /// Some mesh leaves its flanks (free flight) somewhere in the period.
    pub separates: bool,
    /// Per mesh, the extreme forces over the period [N].
    pub force_max: Vec<f64>,
    pub force_min: Vec<f64>,
    /// The largest modulus of the Floquet multipliers (the monodromy matrix of the linearized
    /// motion about this orbit): below 1 the orbit is stable, what a time integration settles
    /// on. (The clearance law is continuous in the state, so no saltation at the switchings.)
    pub floquet: f64,
}

impl PeriodicState {
    /// The orbit is stable: every Floquet multiplier inside the unit circle (to 1e-6).
    pub fn stable(&self) -> bool {
        self.floquet < 1.0 + 1e-6
    }
}

impl PeriodicState {
    /// q(t) at the samples of one period of `samples` points: (t_k, q_k).
    pub fn samples(&self, samples: usize) -> Vec<DVector<f64>> {
        let basis = Basis::new(self.coefficients.len() / 2, samples);
        (0..samples)
            .map(|k| basis.value(&self.coefficients, k))
            .collect()
    }

    /// (max − min)/2 of coordinate i over the period (at `samples` points).
    pub fn amplitude(&self, i: usize, samples: usize) -> f64 {
        let (lo, hi) = self
            .samples(samples)
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), q| {
                (lo.min(q[i]), hi.max(q[i]))
            });
        0.5 * (hi - lo)
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BalanceError {
    #[error(
        "no periodic solution at {omega} rad/s: Newton stopped at a residual of {residual:.3e} after {iterations} iterations"
    )]
    NotConverged {
        omega: f64,
        residual: f64,
        iterations: usize,
    },
    #[error("the harmonic-balance Jacobian is singular at {omega} rad/s")]
    Singular { omega: f64 },
    #[error("invalid input: {0}")]
    Invalid(String),
}

/// cos nθ_k and sin nθ_k at the samples θ_k = 2πk/N.
struct Basis {
    harmonics: usize,
    samples: usize,
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl Basis {
    fn new(harmonics: usize, samples: usize) -> Basis {
        let (mut cos, mut sin) = (Vec::new(), Vec::new());
        for n in 0..=harmonics {
            for k in 0..samples {
                let theta = 2.0 * PI * (n * k % samples) as f64 / samples as f64;
                cos.push(theta.cos());
                sin.push(theta.sin());
            }
        }
        Basis {
            harmonics,
            samples,
            cos,
            sin,
        }
    }

    fn c(&self, n: usize, k: usize) -> f64 {
        self.cos[n * self.samples + k]
    }

    fn s(&self, n: usize, k: usize) -> f64 {
        self.sin[n * self.samples + k]
    }

    /// Σ of the series at sample k.
    fn value(&self, x: &[DVector<f64>], k: usize) -> DVector<f64> {
        let mut q = x[0].clone();
        for n in 1..=self.harmonics {
            q.axpy(self.c(n, k), &x[2 * n - 1], 1.0);
            q.axpy(self.s(n, k), &x[2 * n], 1.0);
        }
        q
    }

    /// d/dθ of the series at sample k (times ω: the time derivative).
    fn rate(&self, x: &[DVector<f64>], k: usize) -> DVector<f64> {
        let mut q = DVector::zeros(x[0].len());
        for n in 1..=self.harmonics {
            let nf = n as f64;
            q.axpy(-nf * self.s(n, k), &x[2 * n - 1], 1.0);
            q.axpy(nf * self.c(n, k), &x[2 * n], 1.0);
        }
        q
    }

    /// Basis function r (0: 1; 2n−1: cos nθ; 2n: sin nθ) and its θ-derivative at sample k.
    fn function(&self, r: usize, k: usize) -> (f64, f64) {
        if r == 0 {
            (1.0, 0.0)
        } else {
            let n = r.div_ceil(2);
            let nf = n as f64;
            if r % 2 == 1 {
                (self.c(n, k), -nf * self.s(n, k))
            } else {
                (self.s(n, k), nf * self.c(n, k))
            }
        }
    }

    /// Projection weight of basis r: the Fourier coefficient of a sampled signal is
    /// Σ_k weight·function(r, k)·f_k.
    fn weight(&self, r: usize) -> f64 {
        if r == 0 {
            1.0 / self.samples as f64
        } else {
            2.0 / self.samples as f64
        }
    }
}

/// The residual of the balance at one set of coefficients, its Jacobian (empty unless asked
/// for), per mesh the (largest, smallest) force over the period, whether a mesh flies free.
struct Evaluation {
    residual: DVector<f64>,
    jacobian: DMatrix<f64>,
    extremes: Vec<(f64, f64)>,
    separates: bool,
}

/// The clearance law: force and its derivatives with respect to δ and δ' (the stiffness 0
/// inside the backlash).
fn contact_force(m: &ContactMesh, delta: f64, rate: f64) -> (f64, f64, f64) {
    let (g, k) = if delta > 0.0 {
        (delta, m.stiffness)
    } else if delta < -m.backlash {
        (delta + m.backlash, m.stiffness)
    } else {
        (0.0, 0.0)
    };
    (m.stiffness * g + m.damping * rate, k, m.damping)
}

impl ContactSystem {
    fn dim(&self) -> usize {
        self.mass.nrows()
    }

    fn validate(&self, e: &Excitation, o: &BalanceOptions) -> Result<(), BalanceError> {
        let n = self.dim();
        let square = |m: &DMatrix<f64>| m.nrows() == n && m.ncols() == n;
        if !(square(&self.mass) && square(&self.damping) && square(&self.stiffness)) {
            return Err(BalanceError::Invalid(
                "M, C, K must be square of one size".into(),
            ));
        }
        if self
            .meshes
            .iter()
            .any(|m| m.w.len() != n || m.backlash < 0.0)
        {
            return Err(BalanceError::Invalid(
                "every mesh needs a w of the system's size and a backlash >= 0".into(),
            ));
        }
        if e.mean.len() != n || e.cos.len() != n || e.sin.len() != n {
            return Err(BalanceError::Invalid(
                "the excitation has the wrong size".into(),
            ));
        }
        if o.harmonics == 0 || o.samples < 4 * o.harmonics {
            return Err(BalanceError::Invalid(
                "harmonics >= 1 and samples >= 4 harmonics".into(),
            ));
        }
        Ok(())
    }

    /// Residual R(x) and Jacobian at frequency ω, with the per-mesh force extremes and whether
    /// a mesh flies free at some sample.
    fn evaluate(
        &self,
        e: &Excitation,
        omega: f64,
        basis: &Basis,
        x: &[DVector<f64>],
        jacobian: bool,
    ) -> Evaluation {
        let n = self.dim();
        let blocks = 2 * basis.harmonics + 1;
        let size = n * blocks;
        let mut r = DVector::zeros(size);
        let mut jac = DMatrix::zeros(
            if jacobian { size } else { 0 },
            if jacobian { size } else { 0 },
        );
        // Linear part, harmonic by harmonic.
        let k0 = &self.stiffness;
        r.rows_mut(0, n).copy_from(&(k0 * &x[0] - &e.mean));
        if jacobian {
            jac.view_mut((0, 0), (n, n)).copy_from(k0);
        }
        for h in 1..=basis.harmonics {
            let w = h as f64 * omega;
            let dynamic = k0 - &self.mass * (w * w);
            let wc = &self.damping * w;
            let (a, b) = (&x[2 * h - 1], &x[2 * h]);
            let mut ra = &dynamic * a + &wc * b;
            let mut rb = &dynamic * b - &wc * a;
            if h == 1 {
                ra -= &e.cos;
                rb -= &e.sin;
            }
            let (ia, ib) = ((2 * h - 1) * n, 2 * h * n);
            r.rows_mut(ia, n).copy_from(&ra);
            r.rows_mut(ib, n).copy_from(&rb);
            if jacobian {
                jac.view_mut((ia, ia), (n, n)).copy_from(&dynamic);
                jac.view_mut((ia, ib), (n, n)).copy_from(&wc);
                jac.view_mut((ib, ib), (n, n)).copy_from(&dynamic);
                jac.view_mut((ib, ia), (n, n)).copy_from(&(-&wc));
            }
        }
        // The contacts by AFT.
        let mut extremes = vec![(f64::NEG_INFINITY, f64::INFINITY); self.meshes.len()];
        let mut separates = false;
        let samples = basis.samples;
        let mut force = vec![0.0; samples];
        let mut dk = vec![0.0; samples];
        let mut dc = vec![0.0; samples];
        for (j, m) in self.meshes.iter().enumerate() {
            for k in 0..samples {
                let delta = m.w.dot(&basis.value(x, k));
                let rate = omega * m.w.dot(&basis.rate(x, k));
                let (f, a, c) = contact_force(m, delta, rate);
                separates |= a == 0.0;
                force[k] = f;
                dk[k] = a;
                dc[k] = c * omega;
                extremes[j].0 = extremes[j].0.max(f);
                extremes[j].1 = extremes[j].1.min(f);
            }
            // G[row][col] = projection onto basis `row` of ∂f/∂(coefficient col of δ).
            let mut g = DMatrix::<f64>::zeros(blocks, blocks);
            for row in 0..blocks {
                let weight = basis.weight(row);
                let mut fr = 0.0;
                for k in 0..samples {
                    let (phi, _) = basis.function(row, k);
                    fr += weight * phi * force[k];
                    if jacobian {
                        for col in 0..blocks {
                            let (psi, dpsi) = basis.function(col, k);
                            g[(row, col)] += weight * phi * (dk[k] * psi + dc[k] * dpsi);
                        }
                    }
                }
                let mut rows = r.rows_mut(row * n, n);
                rows.axpy(fr, &m.w, 1.0);
            }
            if !jacobian {
                continue;
            }
            let wwt = &m.w * m.w.transpose();
            for row in 0..blocks {
                for col in 0..blocks {
                    if g[(row, col)] != 0.0 {
                        let mut v = jac.view_mut((row * n, col * n), (n, n));
                        v += &wwt * g[(row, col)];
                    }
                }
            }
        }
        Evaluation {
            residual: r,
            jacobian: jac,
            extremes,
            separates,
        }
    }

    /// The periodic steady state at ω from `guess` (None: the static solution of the mean
    /// force with every flank as it carries it, then Newton).
    pub fn solve(
        &self,
        e: &Excitation,
        omega: f64,
        options: &BalanceOptions,
        guess: Option<&PeriodicState>,
    ) -> Result<PeriodicState, BalanceError> {
        self.validate(e, options)?;
        let n = self.dim();
        let blocks = 2 * options.harmonics + 1;
        let basis = Basis::new(options.harmonics, options.samples);
        let mut x: Vec<DVector<f64>> = match guess {
            Some(g) if g.coefficients.len() == blocks && g.coefficients[0].len() == n => {
                g.coefficients.clone()
            }
            _ => {
                let mut x = vec![DVector::zeros(n); blocks];
                // The linear system with every mesh on its drive flank.
                let mut k = self.stiffness.clone();
                for m in &self.meshes {
                    k += &m.w * m.w.transpose() * m.stiffness;
                }
                x[0] = k
                    .lu()
                    .solve(&e.mean)
                    .ok_or(BalanceError::Singular { omega })?;
                x
            }
        };
        let scale = (e.mean.norm() + e.cos.norm() + e.sin.norm()).max(f64::MIN_POSITIVE);
        let flatten = |x: &[DVector<f64>]| {
            DVector::from_iterator(n * blocks, x.iter().flat_map(|v| v.iter().copied()))
        };
        let unflatten = |z: &DVector<f64>| -> Vec<DVector<f64>> {
            (0..blocks).map(|b| z.rows(b * n, n).into_owned()).collect()
        };
        let mut iterations = 0;
        loop {
            let Evaluation {
                residual: r,
                jacobian: jac,
                extremes,
                separates,
            } = self.evaluate(e, omega, &basis, &x, true);
            let norm = r.norm() / scale;
            if norm <= options.tolerance {
                let floquet = self.floquet(omega, &x, 8 * options.samples)?;
                return Ok(PeriodicState {
                    omega,
                    coefficients: x,
                    iterations,
                    residual: norm,
                    separates,
                    force_max: extremes.iter().map(|e| e.0).collect(),
                    force_min: extremes.iter().map(|e| e.1).collect(),
                    floquet,
                });
            }
            if iterations >= options.max_iterations {
                return Err(BalanceError::NotConverged {
                    omega,
                    residual: norm,
                    iterations,
                });
            }
            iterations += 1;
            let step = jac
                .lu()
                .solve(&(-&r))
                .ok_or(BalanceError::Singular { omega })?;
            // Backtracking on ‖R‖ (the law is piecewise linear: a full step may cross
            // switching instants and overshoot).
            let z = flatten(&x);
            let mut lambda = 1.0;
            let mut accepted = None;
            for _ in 0..30 {
                let trial = unflatten(&(&z + &step * lambda));
                let rt = self.evaluate(e, omega, &basis, &trial, false).residual;
                if rt.norm() / scale < (1.0 - 1e-4 * lambda) * norm {
                    accepted = Some(trial);
                    break;
                }
                lambda *= 0.5;
            }
            x = accepted.unwrap_or_else(|| unflatten(&(&z + &step * lambda)));
        }
    }

    /// The largest Floquet multiplier modulus of the orbit with coefficients x: the monodromy
    /// matrix of δy' = J(t) δy, y = (q, q'), over one period by the classical Runge–Kutta method
    /// in `steps` steps, J(t) with the stiffness of the flanks compressed at t.
    fn floquet(&self, omega: f64, x: &[DVector<f64>], steps: usize) -> Result<f64, BalanceError> {
        let n = self.dim();
        let harmonics = x.len() / 2;
        let minv = self
            .mass
            .clone()
            .try_inverse()
            .ok_or(BalanceError::Singular { omega })?;
        let mut damping = self.damping.clone();
        for m in &self.meshes {
            damping += &m.w * m.w.transpose() * m.damping;
        }
        let damping = -(&minv * damping);
        let period = 2.0 * PI / omega;
        let h = period / steps as f64;
        // J(t) at phase θ = ωt.
        let jacobian = |theta: f64| {
            let mut q = x[0].clone();
            for k in 1..=harmonics {
                let (s, c) = (k as f64 * theta).sin_cos();
                q.axpy(c, &x[2 * k - 1], 1.0);
                q.axpy(s, &x[2 * k], 1.0);
            }
            let mut k = self.stiffness.clone();
            for m in &self.meshes {
                let delta = m.w.dot(&q);
                if delta > 0.0 || delta < -m.backlash {
                    k += &m.w * m.w.transpose() * m.stiffness;
                }
            }
            let mut j = DMatrix::zeros(2 * n, 2 * n);
            j.view_mut((0, n), (n, n)).fill_with_identity();
            j.view_mut((n, 0), (n, n)).copy_from(&(-(&minv * k)));
            j.view_mut((n, n), (n, n)).copy_from(&damping);
            j
        };
        let mut phi = DMatrix::<f64>::identity(2 * n, 2 * n);
        for i in 0..steps {
            let t = i as f64 * h;
            let (j1, j2, j4) = (
                jacobian(omega * t),
                jacobian(omega * (t + 0.5 * h)),
                jacobian(omega * (t + h)),
            );
            let k1 = &j1 * &phi;
            let k2 = &j2 * (&phi + &k1 * (0.5 * h));
            let k3 = &j2 * (&phi + &k2 * (0.5 * h));
            let k4 = &j4 * (&phi + &k3 * h);
            phi += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        Ok(phi
            .complex_eigenvalues()
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max))
    }

    /// A sweep over `omegas` in the given order, each from the solution at the previous one
    /// (natural continuation), keeping to stable orbits: where the branch it followed ends (a
    /// fold: Newton fails) or turns unstable (a Floquet multiplier leaves the unit circle), the
    /// point is restarted from the previous solution's oscillation scaled by 2, 4 and 1/2 and
    /// from the static solution, and the first stable orbit found is taken — the jump to the
    /// other branch, as a slow sweep in time makes it. Where no start gives a stable orbit the
    /// first converged one is kept (`stable()` false); a point that fails every start is an
    /// error, and the next starts from the static solution.
    pub fn sweep(
        &self,
        e: &Excitation,
        omegas: &[f64],
        options: &BalanceOptions,
    ) -> Vec<Result<PeriodicState, BalanceError>> {
        let mut previous: Option<PeriodicState> = None;
        omegas
            .iter()
            .map(|&w| {
                let mut result = self.solve(e, w, options, previous.as_ref());
                if !result.as_ref().is_ok_and(PeriodicState::stable) {
                    let mut starts: Vec<Option<PeriodicState>> = Vec::new();
                    if let Some(p) = &previous {
                        for factor in [2.0, 4.0, 0.5] {
                            let mut guess = p.clone();
                            for c in guess.coefficients.iter_mut().skip(1) {
                                *c *= factor;
                            }
                            starts.push(Some(guess));
                        }
                    }
                    starts.push(None);
                    for start in &starts {
                        if let Ok(s) = self.solve(e, w, options, start.as_ref()) {
                            let stable = s.stable();
                            if result.is_err() || stable {
                                result = Ok(s);
                            }
                            if stable {
                                break;
                            }
                        }
                    }
                }
                previous = result.as_ref().ok().cloned();
                result
            })
            .collect()
    }
}
