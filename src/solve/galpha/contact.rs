//! Meshes as contacts (docs/model.md §15.3): a mesh with another flank pushes only while its
//! flank is compressed and pushing, flies free inside the backlash and strikes the other flank
//! with the relative speed it gathered. The force of a flank is
//!
//! ```text
//! F = k(φ) δ + c δ'  while in contact,   δ = wᵀd + e − gap,
//! ```
//!
//! and zero otherwise: a flank leaves when F falls to zero (it cannot pull) and enters when δ
//! and F both turn positive. The state is never taken from the sign of a torque.
//!
//! The mean stiffness in K̄ is that of the flank the assembly loads; a mesh off it cancels it
//! through the Woodbury update (σ = −(1−α_f)(βh²k0 + γhc)) and, on the other flank, adds that
//! flank's stiffness and damping as a second column (Z_o = S̄⁻¹W_o, factored with the rest).
//! A step whose end finds a mesh wanting another state is split: the first change is located
//! by linear interpolation of its switching function (F, or min(k0 δ, F) for an entry) between
//! the ends of the trial, the step is retaken to that instant with the old states, the states
//! change there, the acceleration is made consistent (a restart of the generalized-α
//! recursion), and the rest of the step is a new trial. The split instants are rounded to a
//! grid of `SPLIT_GRID` per step, so that the pieces' factorizations are made once per length
//! and kept; the regular step size keeps its own.

use super::*;

/// The flank a mesh is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Contact {
    /// On the flank the assembly loads (the one whose mean stiffness is in K̄).
    Loaded,
    /// Inside the backlash: no force.
    Free,
    /// On the other flank.
    Other,
}

/// Most contact changes one step is split at; beyond, the rest of the step takes the states
/// its end asks for (a chattering contact).
const MAX_EVENTS: usize = 32;
/// The instants a step is split at lie on a grid of this many intervals per step (the
/// interpolated instant rounded to the nearest): the pieces are then whole multiples of
/// h/SPLIT_GRID, each factorized once per step size instead of once per split (an n × n
/// inverse: a rattling crash stop splits thousands of steps). The rounding moves a contact
/// change by at most h/(2·SPLIT_GRID), 0.06 µs at the 3.9 µs step of the reference gearbox: at
/// a relative flank speed of 0.1 m/s, 6 nm of penetration, against the 10–100 µm deflections
/// of a loaded mesh.
pub(super) const SPLIT_GRID: usize = 32;

/// The start of a piece of a step: the motion and the switching functions there.
struct Start {
    d: DVector<f64>,
    v: DVector<f64>,
    a: DVector<f64>,
    f: DVector<f64>,
    loaded_comp: Vec<f64>,
    loaded_force: Vec<f64>,
    other_comp: Vec<f64>,
    other_force: Vec<f64>,
}

pub(super) struct Contacts {
    /// Some mesh has another flank.
    enabled: bool,
    state: Vec<Contact>,
    all_loaded: bool,
    /// Entries into contact from free flight, per mesh.
    impacts: Vec<u64>,
    /// Normal force of the loaded flank as if in contact, k δ + c δ' [N] (its compression is
    /// `GeneralizedAlpha::deflections`), at the present time.
    pub(super) loaded_force: Vec<f64>,
    /// The other flank's compression and force as if in contact (where `other_known`).
    other_comp: Vec<f64>,
    other_force: Vec<f64>,
    other_known: Vec<bool>,
    /// (sin, cos) of 2πγ_o of the other flanks.
    other_rotation: Vec<(f64, f64)>,
    start: Start,
    /// Driving angle, speed and force at the start of the next step.
    phi: f64,
    omega: f64,
    force: DVector<f64>,
    /// The forces at the start and the end of a step being split.
    force_start: DVector<f64>,
    force_end: DVector<f64>,
    /// σ of the other flanks in a step off the loaded flanks.
    sigma_other: Vec<f64>,
    /// The other flanks' (relative stiffness, error, error rate), and the (Φ, Ω) they are of.
    other_values: Vec<(f64, f64, f64)>,
    other_at: Vec<Option<(f64, f64)>>,
    /// Work of the steps off the loaded flanks: active columns, their σ, the capacitance
    /// system.
    active: Vec<usize>,
    sigma_active: Vec<f64>,
    rhs: Vec<f64>,
    cap: Vec<f64>,
}

impl Contacts {
    pub(super) fn new(model: &LinearModel) -> Contacts {
        let n = model.mass.len();
        let m = model.meshes.len();
        let zeros = || DVector::zeros(n);
        Contacts {
            enabled: model.meshes.iter().any(|x| x.other.is_some()),
            state: vec![Contact::Loaded; m],
            all_loaded: true,
            impacts: vec![0; m],
            loaded_force: vec![0.0; m],
            other_comp: vec![0.0; m],
            other_force: vec![0.0; m],
            other_known: vec![false; m],
            other_rotation: model
                .meshes
                .iter()
                .map(|x| {
                    x.other
                        .as_ref()
                        .map_or((0.0, 1.0), |o| (2.0 * PI * o.phase).sin_cos())
                })
                .collect(),
            start: Start {
                d: zeros(),
                v: zeros(),
                a: zeros(),
                f: zeros(),
                loaded_comp: vec![0.0; m],
                loaded_force: vec![0.0; m],
                other_comp: vec![0.0; m],
                other_force: vec![0.0; m],
            },
            phi: 0.0,
            omega: 0.0,
            force: model.force.clone(),
            force_start: model.force.clone(),
            force_end: model.force.clone(),
            sigma_other: vec![0.0; m],
            other_values: vec![(0.0, 0.0, 0.0); m],
            other_at: vec![None; m],
            active: Vec::with_capacity(2 * m),
            sigma_active: Vec::with_capacity(2 * m),
            rhs: Vec::with_capacity(2 * m),
            cap: Vec::with_capacity(4 * m * m),
        }
    }

    /// Forgets the other flanks' evaluated terms (the excitation changed).
    pub(super) fn forget_other_terms(&mut self) {
        self.other_at.fill(None);
    }

    pub(super) fn enabled(&self) -> bool {
        self.enabled
    }

    pub(super) fn all_loaded(&self) -> bool {
        self.all_loaded
    }

    /// The driving angle, speed and force the next step starts from.
    pub(super) fn anchor(&mut self, phi: f64, omega: f64, force: &DVector<f64>) {
        self.phi = phi;
        self.omega = omega;
        self.force.copy_from(force);
    }

    fn set(&mut self, j: usize, to: Contact) {
        if self.state[j] == Contact::Free && to != Contact::Free {
            self.impacts[j] += 1;
        }
        self.state[j] = to;
        self.all_loaded = self.state.iter().all(|s| *s == Contact::Loaded);
    }

    /// The state mesh j asks for at the present time.
    fn wanted(&self, j: usize, loaded_comp: f64) -> Contact {
        let loaded = self.loaded_force[j];
        let (other_comp, other) = (self.other_comp[j], self.other_force[j]);
        let other_enters = self.other_known[j] && other_comp > 0.0 && other > 0.0;
        let loaded_enters = loaded_comp > 0.0 && loaded > 0.0;
        match self.state[j] {
            Contact::Loaded if loaded > 0.0 => Contact::Loaded,
            Contact::Other if self.other_known[j] && other > 0.0 => Contact::Other,
            Contact::Free | Contact::Other if loaded_enters => Contact::Loaded,
            Contact::Free | Contact::Loaded if other_enters => Contact::Other,
            _ => Contact::Free,
        }
    }

    /// Whether a contact mesh asks for another state at the present time.
    pub(super) fn changes_pending(&self, model: &LinearModel, deflections: &[f64]) -> bool {
        if self.all_loaded {
            // The hot path: every mesh on its loaded flank, still pushing.
            return model
                .meshes
                .iter()
                .zip(&self.loaded_force)
                .any(|(m, f)| m.other.is_some() && !(*f > 0.0));
        }
        (0..self.state.len()).any(|j| {
            model.meshes[j].other.is_some() && self.wanted(j, deflections[j]) != self.state[j]
        })
    }

    /// The switching function of mesh j going from its state to `to` (positive on the side of
    /// its present state... for an exit; negative before an entry), from the values given.
    fn switching(&self, j: usize, to: Contact, k0: f64, values: [f64; 4]) -> f64 {
        let [loaded_comp, loaded_force, other_comp, other_force] = values;
        match (self.state[j], to) {
            (Contact::Loaded, _) => loaded_force,
            (Contact::Other, _) => other_force,
            (Contact::Free, Contact::Loaded) => (k0 * loaded_comp).min(loaded_force),
            (Contact::Free, _) => (k0 * other_comp).min(other_force),
        }
    }
}

/// Linear interpolation between a and b at fraction s.
fn lerp(a: f64, b: f64, s: f64) -> f64 {
    a + s * (b - a)
}

impl GeneralizedAlpha {
    /// The contact state of every mesh (`Loaded` for a mesh without another flank).
    pub fn contact_states(&self) -> &[Contact] {
        &self.contact.state
    }

    /// Entries into contact from free flight so far, per mesh.
    pub fn impacts(&self) -> &[u64] {
        &self.contact.impacts
    }

    /// Sets the contact states and impact counts (a restored or re-assembled state); a call of
    /// `set_state` or `restore` must follow, which makes the rest consistent with them.
    pub fn set_contact_states(&mut self, states: &[Contact], impacts: &[u64]) {
        let c = &mut self.contact;
        for (j, mesh) in self.model.meshes.iter().enumerate() {
            c.state[j] = if mesh.other.is_some() {
                states[j]
            } else {
                Contact::Loaded
            };
            c.impacts[j] = impacts[j];
        }
        c.all_loaded = c.state.iter().all(|s| *s == Contact::Loaded);
    }

    pub(super) fn save_start(&mut self) {
        let s = &mut self.contact.start;
        s.d.copy_from(&self.d);
        s.v.copy_from(&self.v);
        s.a.copy_from(&self.a);
        s.f.copy_from(&self.f);
        s.loaded_comp.copy_from_slice(&self.deflections);
        s.loaded_force.copy_from_slice(&self.contact.loaded_force);
        s.other_comp.copy_from_slice(&self.contact.other_comp);
        s.other_force.copy_from_slice(&self.contact.other_force);
    }

    fn restore_start(&mut self) {
        let s = &self.contact.start;
        self.d.copy_from(&s.d);
        self.v.copy_from(&s.v);
        self.a.copy_from(&s.a);
        self.f.copy_from(&s.f);
    }

    /// Relative stiffness, error and error rate of the other flank of mesh j at driving angle φ
    /// and speed Ω (evaluated once per angle and mesh).
    fn other_terms(&mut self, j: usize, phi: f64, omega: f64) -> (f64, f64, f64) {
        let key = Some((phi, omega));
        if self.contact.other_at[j] != key {
            self.contact.other_values[j] = self.evaluate_other_terms(j, phi, omega);
            self.contact.other_at[j] = key;
        }
        self.contact.other_values[j]
    }

    /// `other_terms` evaluated: the mesh angle of the other flank runs the other way,
    /// φ_o = −cycles·Φ − 2πγ_o.
    fn evaluate_other_terms(&self, j: usize, phi: f64, omega: f64) -> (f64, f64, f64) {
        if !self.excited() {
            return (0.0, 0.0, 0.0);
        }
        let mesh = &self.model.meshes[j];
        let cycles = self.model.cycles[mesh.stage];
        let (sp, cp) = self.contact.other_rotation[j];
        let (sb, cb) = (-cycles * phi).sin_cos();
        let (s1, c1) = (sb * cp - cb * sp, cb * cp + sb * sp);
        let (mut sk, mut ck) = (s1, c1);
        let mut rel = 0.0;
        for (a, b) in mesh.a.iter().zip(&mesh.b) {
            rel += a * ck + b * sk;
            let next = ck * c1 - sk * s1;
            sk = sk * c1 + ck * s1;
            ck = next;
        }
        let (se, ce) = self.error_rotation[j];
        let error = mesh.error_amplitude * (s1 * ce + c1 * se);
        let rate = mesh.error_amplitude * (-cycles * omega) * (c1 * ce - s1 * se);
        (rel, error, rate)
    }

    /// The other flanks' compression and force where they matter (a mesh off its loaded flank,
    /// or leaving it), and the reported forces of the meshes off their loaded flank. The loaded
    /// flanks' values (`deflections`, `contact.loaded_force`) must be those of the present
    /// motion.
    pub(super) fn contact_end_values(&mut self, phi: f64, omega: f64) {
        for j in 0..self.model.meshes.len() {
            let known = self.model.meshes[j].other.is_some()
                && (self.contact.state[j] != Contact::Loaded
                    || !(self.contact.loaded_force[j] > 0.0));
            self.contact.other_known[j] = known;
            if known {
                let (rel, error, rate) = self.other_terms(j, phi, omega);
                let mesh = &self.model.meshes[j];
                let o = mesh.other.as_ref().expect("a contact mesh");
                let wd: f64 = o.w.iter().map(|&(i, x)| x * self.d[i]).sum();
                let wv: f64 = o.w.iter().map(|&(i, x)| x * self.v[i]).sum();
                let comp = wd + error - o.gap;
                self.contact.other_comp[j] = comp;
                self.contact.other_force[j] =
                    mesh.k0 * (1.0 + rel) * comp + mesh.damping * (wv + rate);
            }
            let mesh = &self.model.meshes[j];
            match self.contact.state[j] {
                Contact::Loaded => {}
                Contact::Free => self.forces[j] = 0.0,
                Contact::Other => {
                    let o = mesh.other.as_ref().expect("a contact mesh");
                    self.forces[j] = o.output_scale * self.contact.other_force[j];
                }
            }
        }
    }

    /// f += the mesh terms beyond the mean of K̄ and C, with the present contact states (the
    /// loaded flank's fluctuation, or its cancellation off it; the other flank's force on it).
    pub(super) fn contact_remainders_into_history(&mut self, phi: f64, omega: f64) {
        for j in 0..self.model.meshes.len() {
            let mesh = &self.model.meshes[j];
            let b = &self.buf;
            let wd: f64 = mesh.w.iter().map(|&(i, x)| x * self.d[i]).sum();
            let r = match self.contact.state[j] {
                Contact::Loaded => {
                    mesh.k0 * b.stiff_rel[j] * (wd - mesh.gap)
                        + mesh.k0 * (1.0 + b.stiff_rel[j]) * b.err[j]
                        + mesh.damping * b.err_rate[j]
                }
                _ => {
                    let wv: f64 = mesh.w.iter().map(|&(i, x)| x * self.v[i]).sum();
                    -(mesh.k0 * (wd - mesh.gap) + mesh.damping * wv)
                }
            };
            for &(i, x) in &mesh.w {
                self.f[i] += r * x;
            }
            if self.contact.state[j] == Contact::Other {
                let (rel, error, rate) = self.other_terms(j, phi, omega);
                let mesh = &self.model.meshes[j];
                let o = mesh.other.as_ref().expect("a contact mesh");
                let wd: f64 = o.w.iter().map(|&(i, x)| x * self.d[i]).sum();
                let wv: f64 = o.w.iter().map(|&(i, x)| x * self.v[i]).sum();
                let r = mesh.k0 * (1.0 + rel) * (wd + error - o.gap) + mesh.damping * (wv + rate);
                for &(i, x) in &o.w {
                    self.f[i] += r * x;
                }
            }
        }
    }

    /// The generalized-α step with some mesh off its loaded flank: every loaded column in the
    /// Woodbury update, and the other flanks of the meshes on them.
    pub(super) fn advance_in_contact(
        &mut self,
        h: f64,
        phi1: f64,
        omega1: f64,
        piece: Option<usize>,
    ) {
        let Alpha {
            af, gamma, beta, ..
        } = self.alpha;
        self.mesh_terms(phi1, omega1);
        let m = self.model.meshes.len();
        for j in 0..m {
            if self.contact.state[j] == Contact::Other {
                self.other_terms(j, phi1, omega1);
            }
        }
        let model = &self.model;
        let b = &mut self.buf;
        let c = &mut self.contact;
        predict(
            b,
            &self.paired,
            model,
            [&self.d, &self.v, &self.a],
            h,
            self.alpha,
        );
        project(&model.meshes, &b.dt, &mut b.wd);
        project(&model.meshes, &b.vt, &mut b.wv);
        for (j, mesh) in model.meshes.iter().enumerate() {
            if c.state[j] == Contact::Loaded {
                let k = mesh.k0 * (1.0 + b.stiff_rel[j]);
                b.gj[j] = -(mesh.k0 * b.stiff_rel[j] * (b.wd[j] - mesh.gap)
                    + k * b.err[j]
                    + mesh.damping * b.err_rate[j]);
                b.sigma[j] = (1.0 - af) * beta * h * h * mesh.k0 * b.stiff_rel[j];
            } else {
                b.gj[j] = mesh.k0 * (b.wd[j] - mesh.gap) + mesh.damping * b.wv[j];
                b.sigma[j] = -(1.0 - af) * (beta * h * h * mesh.k0 + gamma * h * mesh.damping);
            }
            c.sigma_other[j] = 0.0;
            if c.state[j] == Contact::Other {
                let o = mesh.other.as_ref().expect("a contact mesh");
                let (rel, error, rate) = c.other_values[j];
                let k = mesh.k0 * (1.0 + rel);
                let wd: f64 = o.w.iter().map(|&(i, x)| x * b.dt[i]).sum();
                let wv: f64 = o.w.iter().map(|&(i, x)| x * b.vt[i]).sum();
                let g = -(k * (wd + error - o.gap) + mesh.damping * (wv + rate));
                for &(i, x) in &o.w {
                    b.b[i] += g * x;
                }
                c.sigma_other[j] = (1.0 - af) * (beta * h * h * k + gamma * h * mesh.damping);
            }
        }
        expand_add(&model.meshes, &b.gj, &mut b.b);
        weigh(&mut b.b, &self.f, &self.a, &model.mass, self.alpha);
        let fac = factorization_of(&self.primary, &self.pieces, piece);
        mat_vec(&fac.s_inv, b.b.as_slice(), b.y.as_mut_slice());
        // The active columns: every loaded flank, and the other flanks in contact (m + j).
        let mut active = std::mem::take(&mut c.active);
        active.clear();
        active.extend(0..m);
        active.extend(
            (0..m)
                .filter(|&j| c.state[j] == Contact::Other)
                .map(|j| m + j),
        );
        let size = active.len();
        let mut sigma = std::mem::take(&mut c.sigma_active);
        sigma.clear();
        sigma.extend(active.iter().map(|&col| {
            if col < m {
                b.sigma[col]
            } else {
                c.sigma_other[col - m]
            }
        }));
        let column = |col: usize| -> &[(usize, f64)] {
            if col < m {
                &model.meshes[col].w
            } else {
                &model.meshes[col - m]
                    .other
                    .as_ref()
                    .expect("a contact mesh")
                    .w
            }
        };
        let mut rhs = std::mem::take(&mut c.rhs);
        let mut cap = std::mem::take(&mut c.cap);
        rhs.clear();
        cap.clear();
        for (r, &row) in active.iter().enumerate() {
            let p: f64 = column(row).iter().map(|&(i, x)| x * b.y[i]).sum();
            rhs.push(sigma[r] * p);
            for &col in &active {
                let g = fac.g_all[row * 2 * m + col];
                cap.push(sigma[r] * g + if row == col { 1.0 } else { 0.0 });
            }
        }
        solve_pivoted(&mut cap, &mut rhs, size);
        for ((y, z), z_other) in
            b.y.as_mut_slice()
                .iter_mut()
                .zip(fac.z.chunks_exact(m))
                .zip(fac.z_other.chunks_exact(m))
        {
            let mut s = 0.0;
            for (&col, r) in active.iter().zip(&rhs) {
                let z = if col < m { z[col] } else { z_other[col - m] };
                s += z * r;
            }
            *y -= s;
        }
        (c.active, c.sigma_active, c.rhs, c.cap) = (active, sigma, rhs, cap);
        self.finish_step(h);
        self.end_values(phi1, omega1);
    }

    /// Splits the present step (h, ending at Φ1, Ω1; its trial taken, its start saved) at its
    /// contact changes, in order.
    pub(super) fn resolve_contact_changes(&mut self, h: f64, phi1: f64, omega1: f64) {
        let (phi0, omega0) = (self.contact.phi, self.contact.omega);
        let c = &mut self.contact;
        c.force_start.copy_from(&c.force);
        c.force_end.copy_from(&self.model.force);
        let m = self.model.meshes.len();
        let mut elapsed = 0.0;
        let mut wanted = vec![Contact::Loaded; m];
        for _ in 0..MAX_EVENTS {
            // The trial from `elapsed` to the end of the step: its first change.
            let mut theta = 1.0f64;
            let mut changing = vec![f64::INFINITY; m];
            for j in 0..m {
                if self.model.meshes[j].other.is_none() {
                    continue;
                }
                wanted[j] = self.contact.wanted(j, self.deflections[j]);
                if wanted[j] == self.contact.state[j] {
                    continue;
                }
                let k0 = self.model.meshes[j].k0;
                let s = &self.contact.start;
                let g0 = self.contact.switching(
                    j,
                    wanted[j],
                    k0,
                    [
                        s.loaded_comp[j],
                        s.loaded_force[j],
                        s.other_comp[j],
                        s.other_force[j],
                    ],
                );
                let g1 = self.contact.switching(
                    j,
                    wanted[j],
                    k0,
                    [
                        self.deflections[j],
                        self.contact.loaded_force[j],
                        self.contact.other_comp[j],
                        self.contact.other_force[j],
                    ],
                );
                let at = if g0 != g1 { g0 / (g0 - g1) } else { 1.0 };
                let at = if at.is_finite() {
                    at.clamp(0.0, 1.0)
                } else {
                    0.0
                };
                changing[j] = at;
                theta = theta.min(at);
            }
            if changing.iter().all(|x| x.is_infinite()) {
                return;
            }
            let piece = 1.0 - elapsed;
            // On the grid of split instants (`SPLIT_GRID`), not before the piece's start.
            let grid = SPLIT_GRID as f64;
            let start = (elapsed * grid).round() as usize;
            let end = ((elapsed + theta * piece) * grid).round() as usize;
            let end = end.clamp(start, SPLIT_GRID);
            let at = end as f64 / grid;
            let (phi, omega) = (lerp(phi0, phi1, at), lerp(omega0, omega1, at));
            self.restore_start();
            let c = &self.contact;
            self.model.force.copy_from(&c.force_start);
            self.model.force.axpy(at, &c.force_end, 1.0 - at);
            if end > start && end - start < SPLIT_GRID {
                let k = end - start;
                self.advance(k as f64 * h / grid, phi, omega, Some(k));
            } else if end > start {
                // The whole step: the trial itself, retaken with the regular factorization.
                self.advance(h, phi, omega, None);
            } else {
                self.update_forces(phi, omega);
            }
            // The meshes whose change comes first change now: to the state the instant asks
            // for, or (interpolation having fallen just short) free after an exit and the state
            // the trial's end asked for after an entry.
            for j in 0..m {
                if changing[j] <= theta + 1e-9 {
                    let now = self.contact.wanted(j, self.deflections[j]);
                    let to = if now != self.contact.state[j] {
                        now
                    } else if self.contact.state[j] != Contact::Free {
                        // An exit the interpolation placed just short: the flank leaves, and
                        // the other one is still a backlash away.
                        Contact::Free
                    } else {
                        wanted[j]
                    };
                    self.contact.set(j, to);
                }
            }
            self.reinitialize(phi, omega);
            elapsed = at;
            self.model.force.copy_from(&self.contact.force_end);
            if end == SPLIT_GRID {
                self.reinitialize(phi1, omega1);
                return;
            }
            self.save_start();
            let rest = SPLIT_GRID - end;
            self.advance(rest as f64 * h / grid, phi1, omega1, Some(rest));
            if !self.contact.changes_pending(&self.model, &self.deflections) {
                return;
            }
        }
        // A chattering contact: the rest of the step keeps the states its end asks for.
        for j in 0..m {
            if self.model.meshes[j].other.is_some() {
                let to = self.contact.wanted(j, self.deflections[j]);
                self.contact.set(j, to);
            }
        }
        self.reinitialize(phi1, omega1);
    }
}

/// Solves the k × k system a x = r (row-major, r holding the right-hand side) in place by
/// Gaussian elimination with partial pivoting (off the loaded flanks the capacitance matrix is
/// no longer a small perturbation of the identity).
fn solve_pivoted(a: &mut [f64], x: &mut [f64], k: usize) {
    for col in 0..k {
        let pivot = (col..k)
            .max_by(|&p, &q| a[p * k + col].abs().total_cmp(&a[q * k + col].abs()))
            .unwrap_or(col);
        if pivot != col {
            for c in 0..k {
                a.swap(col * k + c, pivot * k + c);
            }
            x.swap(col, pivot);
        }
        let inv = 1.0 / a[col * k + col];
        // On row slices (the elimination is a rattling step's largest cost): the same
        // operations in the same order as by index.
        let (upper, lower) = a.split_at_mut((col + 1) * k);
        let pivot_row = &upper[col * k + col..(col + 1) * k];
        let (x_upper, x_lower) = x.split_at_mut(col + 1);
        let x_col = x_upper[col];
        for (row, x_r) in lower.chunks_exact_mut(k).zip(x_lower.iter_mut()) {
            let f = row[col] * inv;
            if f != 0.0 {
                for (v, p) in row[col..].iter_mut().zip(pivot_row) {
                    *v -= f * p;
                }
                *x_r -= f * x_col;
            }
        }
    }
    for r in (0..k).rev() {
        let row = &a[r * k..(r + 1) * k];
        let s: f64 = x[r]
            - row[r + 1..]
                .iter()
                .zip(&x[r + 1..k])
                .map(|(a, b)| a * b)
                .sum::<f64>();
        x[r] = s / row[r];
    }
}
