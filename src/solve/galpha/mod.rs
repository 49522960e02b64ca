//! Generalized-α integration (Chung & Hulbert 1993) of a linear system with low-rank,
//! angle-periodic mesh stiffness:
//!
//! ```text
//! diag(m) x'' + C x' + [K̄ + Σ_j k0_j D_j(φ_j) w_j w_jᵀ] x = F − Σ_j w_j [k_j e_j + c_j e_j']
//! φ_j = cycles[stage_j]·Φ − 2πγ_j,  D_j = Σ_s a_s cos sφ_j + b_s sin sφ_j,  e_j = E_j sin(φ_j + φ0_j)
//! ```
//! Φ(t) is supplied by the caller (the rigid-body rotation). The constant part of the effective
//! matrix S̄ = (1−α_m)M + (1−α_f)(γhC + βh²K̄) is inverted once per step size; the mesh
//! fluctuation is a rank-m update solved with the Woodbury identity. No allocation per step.
//!
//! A mesh with another flank (`MeshTerm::other`) is a contact (`contact`): it pushes only while
//! compressed, flies free through its backlash and strikes the other flank; the step locates
//! each change inside itself and restarts there (docs/model.md §15.3).

mod contact;

pub use contact::Contact;

use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// How the m × m capacitance system of the Woodbury update is solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CapacitanceSolver {
    /// The Neumann series when ‖ΣG‖∞ is provably small (the usual case: a few m × m products),
    /// elimination otherwise.
    Auto,
    /// Gaussian elimination at every step (the earlier kernel; kept for benchmarks and checks).
    Elimination,
}

/// One mesh of the low-rank part.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshTerm {
    /// Non-zero entries of w_j.
    pub w: Vec<(usize, f64)>,
    pub k0: f64,
    pub damping: f64,
    /// Relative stiffness harmonics a_s, b_s.
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    /// Phase γ_j [fraction of a mesh period].
    pub phase: f64,
    /// Index into `LinearModel::cycles`.
    pub stage: usize,
    pub error_amplitude: f64,
    pub error_phase: f64,
    /// Reported force = output_scale × (k_j δ_j + c_j δ_j') (cosβ_b: transverse force).
    pub output_scale: f64,
    /// Normal-plane gap of this flank at d = 0 [m]: δ_j = w_jᵀd + e_j − gap_j. The mean part
    /// k0_j gap_j w_j belongs to the constant force F.
    pub gap: f64,
    /// The other flank across the backlash; `None`: a linear mesh that never separates.
    pub other: Option<OtherTerm>,
}

/// The other flank of a contact mesh: its own line of action, phase, gap and sign; the
/// stiffness harmonics, error amplitude and phase, k0 and damping are the mesh's, and its mesh
/// angle runs the other way: φ_o = −cycles·Φ − 2πγ_o.
#[derive(Debug, Clone, PartialEq)]
pub struct OtherTerm {
    pub w: Vec<(usize, f64)>,
    pub phase: f64,
    pub gap: f64,
    pub output_scale: f64,
}

/// A linear system for the integrator (mass matrix diagonal).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModel {
    pub mass: DVector<f64>,
    /// All velocity terms (viscous and gyroscopic).
    pub damping: DMatrix<f64>,
    /// Mean stiffness K̄ (including k0_j w_j w_jᵀ).
    pub stiffness: DMatrix<f64>,
    /// Constant generalized force.
    pub force: DVector<f64>,
    pub meshes: Vec<MeshTerm>,
    /// Mesh cycles per radian of the driving angle Φ, per stage.
    pub cycles: [f64; 2],
}

/// Generalized-α parameters for ρ∞ (Chung & Hulbert 1993, eqs. 25–27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Alpha {
    pub am: f64,
    pub af: f64,
    pub gamma: f64,
    pub beta: f64,
}

impl Alpha {
    pub fn new(rho_inf: f64) -> Alpha {
        let am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let af = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 - am + af;
        Alpha {
            am,
            af,
            gamma,
            beta: 0.25 * (1.0 - am + af).powi(2),
        }
    }
}

/// Per-step work vectors.
struct Buffers {
    dt: DVector<f64>,
    vt: DVector<f64>,
    b: DVector<f64>,
    y: DVector<f64>,
    wd: DVector<f64>,
    wv: DVector<f64>,
    gj: DVector<f64>,
    sigma: DVector<f64>,
    /// Capacitance matrix I + Σ G, row-major.
    cap: Vec<f64>,
    zsol: DVector<f64>,
    stiff_rel: Vec<f64>,
    err: Vec<f64>,
    err_rate: Vec<f64>,
}

/// The integrator: model, factorization for the current step, state (d, v, a and the history
/// term f = C v + K d − F(t) at the current time).
pub struct GeneralizedAlpha {
    model: LinearModel,
    alpha: Alpha,
    paired: PairedRows,
    /// (sin, cos) of 2πγ_j and of φ0_j per mesh.
    phase_rotation: Vec<(f64, f64)>,
    error_rotation: Vec<(f64, f64)>,
    /// The factorization of the regular step size, and those of the pieces a contact change
    /// splits a step into: the split instants lie on a grid of `contact::SPLIT_GRID` per step,
    /// so the pieces are whole multiples of h / SPLIT_GRID and each length is factorized once
    /// (index k − 1 for k/SPLIT_GRID of the step).
    primary: Factorization,
    pieces: Vec<Option<Factorization>>,
    capacitance: CapacitanceSolver,
    /// No mesh has a stiffness fluctuation or a transmission error (the averaged model): the
    /// mesh terms are zero at every angle.
    constant_meshes: bool,
    /// The mesh-frequency excitation (stiffness fluctuation, transmission error) acts; off, the
    /// meshes have their mean stiffness only (the averaged model between its resolved stretches).
    excited: bool,
    /// Steps whose capacitance system the Neumann series solved.
    series_steps: u64,
    buf: Buffers,
    d: DVector<f64>,
    v: DVector<f64>,
    a: DVector<f64>,
    f: DVector<f64>,
    forces: Vec<f64>,
    deflections: Vec<f64>,
    /// Contact meshes: their states, the entries into contact so far and the step's work.
    contact: contact::Contacts,
    /// Counts the changes of d and v from outside (`set_state`, `motion_mut`, `restore`) and
    /// the steps: a caller that last wrote them itself knows them unchanged while it stays.
    motion_version: u64,
}

/// S̄⁻¹ and Z = S̄⁻¹W for one step size, row-major: the hot products are dot products along
/// rows.
struct Factorization {
    h: f64,
    s_inv: Vec<f64>,
    z: Vec<f64>,
    g_rows: Vec<f64>,
    /// ‖G‖∞ (largest absolute row sum): with max|σ| it bounds ‖ΣG‖∞, which decides whether the
    /// capacitance system is solved by the Neumann series or by elimination.
    g_norm: f64,
    /// Contact meshes: Z_o = S̄⁻¹W_o of the other flanks and the Gram matrix of [W W_o]
    /// against S̄⁻¹ (2m × 2m), for the steps in which a mesh is off its loaded flank.
    z_other: Vec<f64>,
    g_all: Vec<f64>,
}

impl Factorization {
    fn empty() -> Factorization {
        Factorization {
            h: 0.0,
            s_inv: Vec::new(),
            z: Vec::new(),
            g_rows: Vec::new(),
            g_norm: 0.0,
            z_other: Vec::new(),
            g_all: Vec::new(),
        }
    }
}

/// The largest mesh deflection exceeded the limit (or became NaN) in a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Divergence;

impl GeneralizedAlpha {
    pub fn new(model: LinearModel, rho_inf: f64) -> GeneralizedAlpha {
        let constant_meshes = model
            .meshes
            .iter()
            .all(|m| m.error_amplitude == 0.0 && m.a.iter().chain(&m.b).all(|x| *x == 0.0));
        let n = model.mass.len();
        let m = model.meshes.len();
        GeneralizedAlpha {
            paired: PairedRows::new(&model.damping, &model.stiffness),
            phase_rotation: model
                .meshes
                .iter()
                .map(|m| (2.0 * PI * m.phase).sin_cos())
                .collect(),
            error_rotation: model
                .meshes
                .iter()
                .map(|m| m.error_phase.sin_cos())
                .collect(),
            contact: contact::Contacts::new(&model),
            model,
            alpha: Alpha::new(rho_inf),
            primary: Factorization::empty(),
            pieces: Vec::new(),
            capacitance: CapacitanceSolver::Auto,
            constant_meshes,
            excited: true,
            series_steps: 0,
            buf: Buffers::new(n, m),
            d: DVector::zeros(n),
            v: DVector::zeros(n),
            a: DVector::zeros(n),
            f: DVector::zeros(n),
            forces: vec![0.0; m],
            deflections: vec![0.0; m],
            motion_version: 0,
        }
    }

    /// See the field: unchanged while nothing but the caller's own writes touched d and v.
    pub fn motion_version(&self) -> u64 {
        self.motion_version
    }

    /// Chooses the capacitance solver (the default is `Auto`).
    pub fn set_capacitance_solver(&mut self, solver: CapacitanceSolver) {
        self.capacitance = solver;
    }

    /// Switches the mesh-frequency excitation on or off (on from construction); off, every mesh
    /// has its mean stiffness and no transmission error. The outputs follow at the next step
    /// or refresh.
    pub fn set_excitation(&mut self, on: bool) {
        self.excited = on;
        self.contact.forget_other_terms();
        if !on {
            let b = &mut self.buf;
            b.stiff_rel.fill(0.0);
            b.err.fill(0.0);
            b.err_rate.fill(0.0);
        }
    }

    /// Whether the mesh-frequency excitation acts.
    pub fn excited(&self) -> bool {
        self.excited && !self.constant_meshes
    }

    /// Steps so far whose capacitance system was solved by the Neumann series.
    pub fn series_steps(&self) -> u64 {
        self.series_steps
    }

    pub fn model(&self) -> &LinearModel {
        &self.model
    }

    pub fn displacement(&self) -> &DVector<f64> {
        &self.d
    }

    pub fn velocity(&self) -> &DVector<f64> {
        &self.v
    }

    pub fn acceleration(&self) -> &DVector<f64> {
        &self.a
    }

    pub fn history(&self) -> &DVector<f64> {
        &self.f
    }

    /// Reported mesh forces at the current time.
    pub fn mesh_forces(&self) -> &[f64] {
        &self.forces
    }

    /// Normal-plane mesh deflections w_jᵀd + e_j at the current time.
    pub fn mesh_deflections(&self) -> &[f64] {
        &self.deflections
    }

    /// Sets the constant generalized force F for the following steps (the force at the end of
    /// the next step; the force at its start is carried by the history term).
    pub fn set_force(&mut self, force: &DVector<f64>) {
        self.model.force.copy_from(force);
    }

    /// Sets displacement and velocity at driving angle Φ and speed Ω; the acceleration follows
    /// from the equation of motion.
    pub fn set_state(&mut self, d: &DVector<f64>, v: &DVector<f64>, phi: f64, omega: f64) {
        self.motion_version += 1;
        self.d.copy_from(d);
        self.v.copy_from(v);
        self.reinitialize(phi, omega);
    }

    /// Displacement and velocity for a caller that advances them itself (the exact step of the
    /// averaged model); `refresh_outputs` must follow. The acceleration and the history term
    /// are left as they were: only `step` reads them, and a caller that mixes both calls
    /// `set_state` instead.
    pub fn motion_mut(&mut self) -> (&mut DVector<f64>, &mut DVector<f64>) {
        self.motion_version += 1;
        (&mut self.d, &mut self.v)
    }

    /// Mesh deflections and forces of the current displacement and velocity at angle Φ and
    /// speed Ω.
    pub fn refresh_outputs(&mut self, phi: f64, omega: f64) {
        self.update_forces(phi, omega);
        self.contact.anchor(phi, omega, &self.model.force);
    }

    /// Restores a full state saved from `displacement`, `velocity`, `acceleration`, `history`.
    pub fn restore(&mut self, d: &[f64], v: &[f64], a: &[f64], f: &[f64], phi: f64, omega: f64) {
        self.motion_version += 1;
        self.d.copy_from_slice(d);
        self.v.copy_from_slice(v);
        self.a.copy_from_slice(a);
        self.f.copy_from_slice(f);
        self.update_forces(phi, omega);
        self.contact.anchor(phi, omega, &self.model.force);
    }

    /// a = M⁻¹(F(t) − C v − K(t) d), consistent with the current d, v and contact states.
    pub fn reinitialize(&mut self, phi: f64, omega: f64) {
        self.mesh_terms(phi, omega);
        self.f.gemv(1.0, &self.model.damping, &self.v, 0.0);
        self.f.gemv(1.0, &self.model.stiffness, &self.d, 1.0);
        self.f -= &self.model.force;
        if self.contact.all_loaded() {
            let model = &self.model;
            let b = &mut self.buf;
            for (j, mesh) in model.meshes.iter().enumerate() {
                let wd: f64 = mesh.w.iter().map(|&(i, v)| v * self.d[i]).sum();
                b.gj[j] = mesh.k0 * b.stiff_rel[j] * (wd - mesh.gap)
                    + mesh.k0 * (1.0 + b.stiff_rel[j]) * b.err[j]
                    + mesh.damping * b.err_rate[j];
            }
            expand_add(&model.meshes, &b.gj, &mut self.f);
        } else {
            self.contact_remainders_into_history(phi, omega);
        }
        for i in 0..self.a.len() {
            self.a[i] = -self.f[i] / self.model.mass[i];
        }
        self.update_forces(phi, omega);
        self.contact.anchor(phi, omega, &self.model.force);
    }

    fn update_forces(&mut self, phi: f64, omega: f64) {
        self.mesh_terms(phi, omega);
        self.end_values(phi, omega);
    }

    /// Deflections and forces of the loaded flanks of the present motion, whose mesh terms at
    /// (Φ, Ω) are evaluated, then the contact values.
    fn end_values(&mut self, phi: f64, omega: f64) {
        let b = &mut self.buf;
        project(&self.model.meshes, &self.d, &mut b.wd);
        project(&self.model.meshes, &self.v, &mut b.wv);
        for (j, mesh) in self.model.meshes.iter().enumerate() {
            let delta = b.wd[j] + b.err[j] - mesh.gap;
            self.deflections[j] = delta;
            let normal =
                mesh.k0 * (1.0 + b.stiff_rel[j]) * delta + mesh.damping * (b.wv[j] + b.err_rate[j]);
            self.forces[j] = mesh.output_scale * normal;
            self.contact.loaded_force[j] = normal;
        }
        if self.contact.enabled() {
            self.contact_end_values(phi, omega);
        }
    }

    /// Inverts the constant part of the effective matrix for step h (flat row-major arrays and
    /// the meshes' sparse gradients, no dense matrix products).
    fn factorization(&self, h: f64) -> Factorization {
        let al = self.alpha;
        let model = &self.model;
        let n = model.mass.len();
        let m = model.meshes.len();
        // S̄ = (1−α_m)M + (1−α_f)γh C + (1−α_f)βh² K, row by row. It is dominated by the
        // positive definite (1−α_m)M for small h and by the supports and meshes otherwise.
        let (cd, ck) = (
            (1.0 - al.af) * al.gamma * h,
            (1.0 - al.af) * al.beta * h * h,
        );
        let mut s_bar = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                s_bar[i * n + j] = cd * model.damping[(i, j)] + ck * model.stiffness[(i, j)];
            }
            s_bar[i * n + i] += (1.0 - al.am) * model.mass[i];
        }
        let s_inv = invert(s_bar, n).unwrap_or_else(|| vec![f64::NAN; n * n]);
        // Z = S̄⁻¹ W and G = Wᵀ Z over the gradients' non-zero entries.
        let times_inverse = |columns: &[&[(usize, f64)]]| {
            let k = columns.len();
            let mut z = vec![0.0; n * k];
            for i in 0..n {
                let row = &s_inv[i * n..(i + 1) * n];
                for (j, w) in columns.iter().enumerate() {
                    z[i * k + j] = w.iter().map(|&(c, v)| row[c] * v).sum();
                }
            }
            z
        };
        let gram = |rows: &[&[(usize, f64)]], z: &[f64], k: usize| {
            let mut g = vec![0.0; rows.len() * k];
            for (r, w) in rows.iter().enumerate() {
                for c in 0..k {
                    g[r * k + c] = w.iter().map(|&(i, v)| v * z[i * k + c]).sum();
                }
            }
            g
        };
        let loaded: Vec<&[(usize, f64)]> = model.meshes.iter().map(|mm| &mm.w[..]).collect();
        let z = times_inverse(&loaded);
        let g_rows = gram(&loaded, &z, m);
        let contact = self.contact.enabled().then(|| {
            let other: Vec<&[(usize, f64)]> = model
                .meshes
                .iter()
                .map(|mm| mm.other.as_ref().map_or(&[][..], |o| &o.w[..]))
                .collect();
            let z_other = times_inverse(&other);
            // Gram matrix of [W W_o] against S̄⁻¹, 2m × 2m: [WᵀZ, WᵀZ_o; W_oᵀZ, W_oᵀZ_o].
            let blocks = [
                g_rows.clone(),
                gram(&loaded, &z_other, m),
                gram(&other, &z, m),
                gram(&other, &z_other, m),
            ];
            let mut all = vec![0.0; 4 * m * m];
            for (b, block) in blocks.iter().enumerate() {
                let (r0, c0) = ((b / 2) * m, (b % 2) * m);
                for r in 0..m {
                    all[(r0 + r) * 2 * m + c0..(r0 + r) * 2 * m + c0 + m]
                        .copy_from_slice(&block[r * m..(r + 1) * m]);
                }
            }
            (z_other, all)
        });
        let mut fac = Factorization::empty();
        fac.g_norm = g_rows
            .chunks_exact(m.max(1))
            .map(|row| row.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        fac.s_inv = s_inv;
        fac.z = z;
        fac.g_rows = g_rows;
        if let Some((z_other, all)) = contact {
            fac.z_other = z_other;
            fac.g_all = all;
        }
        fac.h = h;
        fac
    }

    /// One step of size h to the driving angle Φ1 and speed Ω1 at the end of the step.
    /// `limit` is the largest admissible mesh deflection [m]. Contact meshes change state inside
    /// the step where they must: the step is split there (`contact`).
    pub fn step(&mut self, h: f64, phi1: f64, omega1: f64, limit: f64) -> Result<(), Divergence> {
        self.motion_version += 1;
        if self.contact.enabled() {
            self.save_start();
            self.advance(h, phi1, omega1, None);
            if self.contact.changes_pending(&self.model, &self.deflections) {
                self.resolve_contact_changes(h, phi1, omega1);
            }
        } else {
            self.advance(h, phi1, omega1, None);
        }
        self.contact.anchor(phi1, omega1, &self.model.force);
        // Written so that a NaN deflection fails (f64::max would drop it).
        if self.deflections.iter().all(|x| x.abs() < limit) {
            Ok(())
        } else {
            Err(Divergence)
        }
    }

    /// The generalized-α step with the present contact states, from the factorization of this
    /// step size: the primary one, or for `piece` = Some(k) the one of the pieces k/SPLIT_GRID
    /// of the primary step a split step is made of.
    fn advance(&mut self, h: f64, phi1: f64, omega1: f64, piece: Option<usize>) {
        match piece {
            None if self.primary.h != h => self.primary = self.factorization(h),
            None => {}
            Some(k) => {
                if self.pieces.len() != contact::SPLIT_GRID {
                    self.pieces = (0..contact::SPLIT_GRID).map(|_| None).collect();
                }
                // Exactly that length (k·h/SPLIT_GRID of the same h has the same bits): a
                // restored core, which factorizes afresh, then steps on bit for bit.
                let fits = |f: &Factorization| f.h == h;
                if !self.pieces[k - 1].as_ref().is_some_and(fits) {
                    self.pieces[k - 1] = Some(self.factorization(h));
                }
            }
        }
        if !self.contact.all_loaded() {
            self.advance_in_contact(h, phi1, omega1, piece);
            return;
        }
        let Alpha { af, beta, .. } = self.alpha;
        self.mesh_terms(phi1, omega1);
        let fac = factorization_of(&self.primary, &self.pieces, piece);
        let model = &self.model;
        let b = &mut self.buf;
        // b = (1−αf)[F − C ṽ − K̄ d̃ + Σ w_j g_j] − αf f − αm M a, g_j holding the mesh terms.
        predict(
            b,
            &self.paired,
            model,
            [&self.d, &self.v, &self.a],
            h,
            self.alpha,
        );
        project(&model.meshes, &b.dt, &mut b.wd);
        for (j, mesh) in model.meshes.iter().enumerate() {
            let k = mesh.k0 * (1.0 + b.stiff_rel[j]);
            b.gj[j] = -(mesh.k0 * b.stiff_rel[j] * (b.wd[j] - mesh.gap)
                + k * b.err[j]
                + mesh.damping * b.err_rate[j]);
            b.sigma[j] = (1.0 - af) * beta * h * h * mesh.k0 * b.stiff_rel[j];
        }
        expand_add(&model.meshes, &b.gj, &mut b.b);
        weigh(&mut b.b, &self.f, &self.a, &model.mass, self.alpha);
        // Woodbury: (S̄ + W Σ Wᵀ)⁻¹ b = y − Z (I + Σ G)⁻¹ Σ Wᵀ y with y = S̄⁻¹ b.
        mat_vec(&fac.s_inv, b.b.as_slice(), b.y.as_mut_slice());
        project(&model.meshes, &b.y, &mut b.wv);
        let m = b.sigma.len();
        for r in 0..m {
            b.zsol[r] = b.sigma[r] * b.wv[r];
        }
        let sigma_max = b.sigma.iter().fold(0.0f64, |acc, s| acc.max(s.abs()));
        let by_series = self.capacitance == CapacitanceSolver::Auto
            && sigma_max * fac.g_norm < NEUMANN_BOUND
            && neumann(&fac.g_rows, &b.sigma, &mut b.zsol, &mut b.wd, &mut b.gj);
        if by_series {
            self.series_steps += 1;
        } else {
            for r in 0..m {
                let row = &mut b.cap[r * m..(r + 1) * m];
                let sr = b.sigma[r];
                for (x, g) in row.iter_mut().zip(&fac.g_rows[r * m..(r + 1) * m]) {
                    *x = sr * g;
                }
                row[r] += 1.0;
                b.zsol[r] = sr * b.wv[r];
            }
            solve_capacitance(&mut b.cap, b.zsol.as_mut_slice(), m);
        }
        mat_vec_sub(&fac.z, b.zsol.as_slice(), b.y.as_mut_slice());
        self.finish_step(h);
        self.end_values(phi1, omega1);
    }

    /// The end of a step from its acceleration (in `buf.y`): history term from the step
    /// equation itself, then a, d, v.
    fn finish_step(&mut self, h: f64) {
        let Alpha {
            am,
            af,
            gamma,
            beta,
        } = self.alpha;
        let model = &self.model;
        let b = &mut self.buf;
        for i in 0..self.f.len() {
            let mi = model.mass[i];
            self.f[i] =
                (-(1.0 - am) * mi * b.y[i] - am * mi * self.a[i] - af * self.f[i]) / (1.0 - af);
        }
        self.a.copy_from(&b.y);
        self.d.copy_from(&b.dt);
        self.d.axpy(beta * h * h, &self.a, 1.0);
        self.v.copy_from(&b.vt);
        self.v.axpy(gamma * h, &self.a, 1.0);
    }

    /// D_j, e_j, e_j' of every mesh at driving angle φ and speed Ω: one sin/cos per stage,
    /// each mesh rotates it by its own phase.
    fn mesh_terms(&mut self, phi: f64, omega: f64) {
        if self.constant_meshes || !self.excited {
            return; // the buffers hold zeros from construction
        }
        let c = self.model.cycles;
        let base = [(c[0] * phi).sin_cos(), (c[1] * phi).sin_cos()];
        let b = &mut self.buf;
        for (j, mesh) in self.model.meshes.iter().enumerate() {
            let (sb, cb) = base[mesh.stage];
            let rate = c[mesh.stage] * omega;
            let (sp, cp) = self.phase_rotation[j];
            // φ_j = base − 2πγ_j
            let s1 = sb * cp - cb * sp;
            let c1 = cb * cp + sb * sp;
            let (mut sk, mut ck) = (s1, c1);
            let mut d = 0.0;
            for (a, bb) in mesh.a.iter().zip(&mesh.b) {
                d += a * ck + bb * sk;
                let next_c = ck * c1 - sk * s1;
                sk = sk * c1 + ck * s1;
                ck = next_c;
            }
            b.stiff_rel[j] = d;
            let (se0, ce0) = self.error_rotation[j];
            // error angle φ_j + φ0_j
            b.err[j] = mesh.error_amplitude * (s1 * ce0 + c1 * se0);
            b.err_rate[j] = mesh.error_amplitude * rate * (c1 * ce0 - s1 * se0);
        }
    }
}

/// The primary factorization, or that of piece k (set up by `GeneralizedAlpha::advance`).
fn factorization_of<'a>(
    primary: &'a Factorization,
    pieces: &'a [Option<Factorization>],
    piece: Option<usize>,
) -> &'a Factorization {
    match piece {
        None => primary,
        Some(k) => pieces[k - 1].as_ref().expect("factorized by advance"),
    }
}

/// The predictors d̃ = d + h v + h²(½ − β) a, ṽ = v + h(1 − γ) a into `b.dt`, `b.vt`, and
/// F − C ṽ − K̄ d̃ into `b.b` (the mesh terms are added by the caller).
fn predict(
    b: &mut Buffers,
    paired: &PairedRows,
    model: &LinearModel,
    [d, v, a]: [&DVector<f64>; 3],
    h: f64,
    alpha: Alpha,
) {
    b.dt.copy_from(d);
    b.dt.axpy(h, v, 1.0);
    b.dt.axpy(h * h * (0.5 - alpha.beta), a, 1.0);
    b.vt.copy_from(v);
    b.vt.axpy(h * (1.0 - alpha.gamma), a, 1.0);
    paired.subtract_from(&model.force, &b.vt, &b.dt, &mut b.b);
}

/// rhs ← (1−αf) rhs − αf f − αm M a: the step equation's weighting of the generalized-α
/// method.
fn weigh(
    rhs: &mut DVector<f64>,
    f: &DVector<f64>,
    a: &DVector<f64>,
    mass: &DVector<f64>,
    alpha: Alpha,
) {
    *rhs *= 1.0 - alpha.af;
    rhs.axpy(-alpha.af, f, 1.0);
    for i in 0..rhs.len() {
        rhs[i] -= alpha.am * mass[i] * a[i];
    }
}

/// The inverse of the n × n row-major matrix `a` by Gauss–Jordan elimination with partial
/// pivoting; None where a pivot vanishes or is not finite.
fn invert(mut a: Vec<f64>, n: usize) -> Option<Vec<f64>> {
    let mut inv = vec![0.0; n * n];
    for i in 0..n {
        inv[i * n + i] = 1.0;
    }
    let mut pivot_a = vec![0.0; n];
    let mut pivot_inv = vec![0.0; n];
    for col in 0..n {
        let p = (col..n).max_by(|&x, &y| a[x * n + col].abs().total_cmp(&a[y * n + col].abs()))?;
        let pv = a[p * n + col];
        if !(pv.is_finite() && pv != 0.0) {
            return None;
        }
        if p != col {
            for j in 0..n {
                a.swap(p * n + j, col * n + j);
                inv.swap(p * n + j, col * n + j);
            }
        }
        let scale = 1.0 / pv;
        for j in 0..n {
            a[col * n + j] *= scale;
            inv[col * n + j] *= scale;
        }
        pivot_a.copy_from_slice(&a[col * n..(col + 1) * n]);
        pivot_inv.copy_from_slice(&inv[col * n..(col + 1) * n]);
        for r in (0..n).filter(|&r| r != col) {
            let f = a[r * n + col];
            if f == 0.0 {
                continue;
            }
            for (x, p) in a[r * n..(r + 1) * n].iter_mut().zip(&pivot_a) {
                *x -= f * p;
            }
            for (x, p) in inv[r * n..(r + 1) * n].iter_mut().zip(&pivot_inv) {
                *x -= f * p;
            }
        }
    }
    Some(inv)
}

/// x·y with four partial sums (independent chains the compiler can keep in vector registers).
#[inline]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (xc, yc) = (x.chunks_exact(4), y.chunks_exact(4));
    let tail: f64 = xc
        .remainder()
        .iter()
        .zip(yc.remainder())
        .map(|(a, b)| a * b)
        .sum();
    for (a, b) in xc.zip(yc) {
        for k in 0..4 {
            acc[k] += a[k] * b[k];
        }
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
}

/// out = A x for a row-major A with x.len() columns.
pub(crate) fn mat_vec(a: &[f64], x: &[f64], out: &mut [f64]) {
    if x.is_empty() {
        out.fill(0.0);
        return;
    }
    for (o, row) in out.iter_mut().zip(a.chunks_exact(x.len())) {
        *o = dot(row, x);
    }
}

/// out −= A x for a row-major A with x.len() columns.
fn mat_vec_sub(a: &[f64], x: &[f64], out: &mut [f64]) {
    if x.is_empty() {
        return;
    }
    for (o, row) in out.iter_mut().zip(a.chunks_exact(x.len())) {
        *o -= dot(row, x);
    }
}

/// out_j = w_jᵀ x.
fn project(meshes: &[MeshTerm], x: &DVector<f64>, out: &mut DVector<f64>) {
    let x = x.as_slice();
    for (o, mesh) in out.as_mut_slice().iter_mut().zip(meshes) {
        *o = mesh.w.iter().map(|&(i, v)| v * x[i]).sum();
    }
}

/// out += Σ_j g_j w_j.
fn expand_add(meshes: &[MeshTerm], g: &DVector<f64>, out: &mut DVector<f64>) {
    for (j, mesh) in meshes.iter().enumerate() {
        for &(i, v) in &mesh.w {
            out[i] += g[j] * v;
        }
    }
}

impl Buffers {
    fn new(n: usize, m: usize) -> Buffers {
        Buffers {
            dt: DVector::zeros(n),
            vt: DVector::zeros(n),
            b: DVector::zeros(n),
            y: DVector::zeros(n),
            wd: DVector::zeros(m),
            wv: DVector::zeros(m),
            gj: DVector::zeros(m),
            sigma: DVector::zeros(m),
            cap: vec![0.0; m * m],
            zsol: DVector::zeros(m),
            stiff_rel: vec![0.0; m],
            err: vec![0.0; m],
            err_rate: vec![0.0; m],
        }
    }
}

/// Two matrices with their union sparsity pattern in compressed rows (C and K̄ are about 25 %
/// dense for the gearbox): the hot product C ṽ + K̄ d̃ in one pass.
struct PairedRows {
    start: Vec<usize>,
    entries: Vec<PairedEntry>,
}

/// Column and the two matrices' values there, side by side for one load per entry.
#[derive(Clone, Copy)]
struct PairedEntry {
    col: usize,
    a: f64,
    b: f64,
}

impl PairedRows {
    fn new(a: &DMatrix<f64>, b: &DMatrix<f64>) -> PairedRows {
        let mut rows = PairedRows {
            start: vec![0],
            entries: Vec::new(),
        };
        for i in 0..a.nrows() {
            for j in 0..a.ncols() {
                if a[(i, j)] != 0.0 || b[(i, j)] != 0.0 {
                    rows.entries.push(PairedEntry {
                        col: j,
                        a: a[(i, j)],
                        b: b[(i, j)],
                    });
                }
            }
            rows.start.push(rows.entries.len());
        }
        rows
    }

    /// out = base − A x − B y.
    fn subtract_from(
        &self,
        base: &DVector<f64>,
        x: &DVector<f64>,
        y: &DVector<f64>,
        out: &mut DVector<f64>,
    ) {
        let (x, y) = (x.as_slice(), y.as_slice());
        // Two partial sums, alternate entries (the step's second-largest cost: written out
        // so that the loop carries no inner index).
        for ((o, &b0), bounds) in out
            .as_mut_slice()
            .iter_mut()
            .zip(base.as_slice())
            .zip(self.start.windows(2))
        {
            let (mut s0, mut s1) = (b0, 0.0);
            let mut pairs = self.entries[bounds[0]..bounds[1]].chunks_exact(2);
            for p in &mut pairs {
                let (e0, e1) = (&p[0], &p[1]);
                s0 -= e0.a * x[e0.col] + e0.b * y[e0.col];
                s1 -= e1.a * x[e1.col] + e1.b * y[e1.col];
            }
            if let [e] = pairs.remainder() {
                s0 -= e.a * x[e.col] + e.b * y[e.col];
            }
            *o = s0 + s1;
        }
    }
}

/// Largest bound on ‖ΣG‖∞ for which the capacitance system is solved by the Neumann series
/// (each term at least 20 times smaller than the last; typically ‖ΣG‖ is about 1e-3, the
/// mesh stiffness fluctuation times the small βh²k/m of a resolving step).
const NEUMANN_BOUND: f64 = 0.05;

/// Solves (I + ΣG) x = r in place (x holds r) by the Neumann series x = Σ_k (−ΣG)^k r, until
/// a term no longer changes x; `term` and `next` are work vectors of length m. Returns false
/// (x unusable) if it did not settle within the iteration limit.
fn neumann(
    g_rows: &[f64],
    sigma: &DVector<f64>,
    x: &mut DVector<f64>,
    term: &mut DVector<f64>,
    next: &mut DVector<f64>,
) -> bool {
    let m = sigma.len();
    term.copy_from(x);
    for _ in 0..60 {
        mat_vec(g_rows, term.as_slice(), next.as_mut_slice());
        let mut change = 0.0f64;
        let mut size = 0.0f64;
        for r in 0..m {
            let t = -sigma[r] * next[r];
            term[r] = t;
            x[r] += t;
            // Not f64::max, which would drop a NaN.
            if !(t.abs() <= change) {
                change = t.abs();
            }
            if !(x[r].abs() <= size) {
                size = x[r].abs();
            }
        }
        if !(change.is_finite() && size.is_finite()) {
            return false;
        }
        if change <= f64::EPSILON * 0.25 * size {
            return true;
        }
    }
    false
}

/// Solves the m × m capacitance system I + ΣG (row-major) in place by Gaussian elimination
/// without pivoting. ΣG ≈ diag(k0_j D_j)·Wᵀ(K̄ + …)⁻¹W is bounded by the relative stiffness
/// fluctuation |D_j| < 1 (k_j(t) > 0), so the matrix is a perturbation of the identity.
fn solve_capacitance(a: &mut [f64], x: &mut [f64], m: usize) {
    for k in 0..m {
        let (upper, lower) = a.split_at_mut((k + 1) * m);
        let pivot_row = &upper[k * m..];
        let inv = 1.0 / pivot_row[k];
        for (r, row) in lower.chunks_exact_mut(m).enumerate() {
            let f = row[k] * inv;
            if f != 0.0 {
                for (x_rc, p) in row[k..].iter_mut().zip(&pivot_row[k..]) {
                    *x_rc -= f * p;
                }
                x[k + 1 + r] -= f * x[k];
            }
        }
    }
    for k in (0..m).rev() {
        let row = &a[k * m..(k + 1) * m];
        let s: f64 = x[k]
            - row[k + 1..]
                .iter()
                .zip(&x[k + 1..])
                .map(|(a, b)| a * b)
                .sum::<f64>();
        x[k] = s / row[k];
    }
}
