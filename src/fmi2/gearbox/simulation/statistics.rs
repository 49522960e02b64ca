//! The running statistics of the FMU's outputs: time-weighted over the internal steps since
//! `statistics_start_time`, carried in FMU states.

use super::*;

/// Input torque below this fraction of the rated torque is left out of the running deviation.
pub(super) const DEVIATION_MIN_LOAD: f64 = 1e-3;

/// Running statistics over the internal steps since `start` (time-weighted by step length).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, postcard_schema::Schema)]
pub struct Statistics {
    /// Samples whose step ends at or after this time count [s].
    pub start: f64,
    /// Σ w, Σ w F_j².
    pub weight: f64,
    pub sum_sq: Vec<f64>,
    /// Σ w over samples with a non-zero static force, Σ w ((F_j − F_s)/F_s)².
    pub deviation_weight: f64,
    pub deviation_sq: Vec<f64>,
    /// Σ w F_j: the time-mean forces behind the running load-sharing factor K_γ.
    pub sum: Vec<f64>,
}

impl Statistics {
    pub(super) fn new(meshes: usize, start: f64) -> Statistics {
        Statistics {
            start,
            weight: 0.0,
            sum_sq: vec![0.0; meshes],
            deviation_weight: 0.0,
            deviation_sq: vec![0.0; meshes],
            sum: vec![0.0; meshes],
        }
    }

    /// Adds one internal step of length `w` ending at `t`; `fs[stage]` is the static force (zero:
    /// the step is left out of the deviation).
    pub(super) fn add(&mut self, t: f64, w: f64, forces: &[f64], stage: &[usize], fs: [f64; 2]) {
        if t + 1e-12 * t.abs().max(1.0) < self.start {
            return;
        }
        self.weight += w;
        for (s, f) in self.sum_sq.iter_mut().zip(forces) {
            *s += w * f * f;
        }
        // Loaded samples only (as the deviation): K_γ of an unloaded train means nothing. The
        // forces count with the sign of the loaded flank, so astern means are positive too.
        if fs[0] != 0.0 && fs[1] != 0.0 && fs[0].is_finite() && fs[1].is_finite() {
            self.deviation_weight += w;
            for (((s, m), f), k) in self
                .deviation_sq
                .iter_mut()
                .zip(&mut self.sum)
                .zip(forces)
                .zip(stage)
            {
                let r = (f - fs[*k]) / fs[*k];
                *s += w * r * r;
                *m += w * f * fs[*k].signum();
            }
        }
    }

    /// Adds the dynamic mean square of the steady state (averaged mesh model) over the same
    /// internal step: mean(F²) and mean((F − F_s)²) gain mean((F − F̄)²), the mesh dynamics
    /// the averaged forces do not carry.
    pub(super) fn add_dynamic(
        &mut self,
        t: f64,
        w: f64,
        envelopes: &[MeshEnvelope],
        stage: &[usize],
        fs: [f64; 2],
    ) {
        if t + 1e-12 * t.abs().max(1.0) < self.start {
            return;
        }
        for (s, e) in self.sum_sq.iter_mut().zip(envelopes) {
            *s += w * e.dynamic_mean_square;
        }
        if fs[0] != 0.0 && fs[1] != 0.0 && fs[0].is_finite() && fs[1].is_finite() {
            for ((s, e), k) in self.deviation_sq.iter_mut().zip(envelopes).zip(stage) {
                *s += w * e.dynamic_mean_square / (fs[*k] * fs[*k]);
            }
        }
    }

    /// The running load-sharing factor K_γ of a stage (ISO 6336-1 / AGMA 6123): the largest
    /// time-mean mesh force of the stage over the mean of all, over the loaded samples (input
    /// torque at least 1e-3 of the rated); 0 before any. `groups` as `Run::groups`.
    pub(super) fn load_sharing_factor(&self, groups: &[Vec<usize>; 4], stage: StageId) -> f64 {
        if self.deviation_weight > 0.0 {
            load_sharing(groups, stage, |j| self.sum[j] / self.deviation_weight)
        } else {
            0.0
        }
    }

    pub(super) fn rms(&self, j: usize) -> f64 {
        if self.weight > 0.0 {
            (self.sum_sq[j] / self.weight).sqrt()
        } else {
            0.0
        }
    }
}

/// rms dynamic deviation of mesh group g (metrics.rs definition), 0 without samples:
/// sqrt(Σ_j Σ w ((F_j − F_s)/F_s)² / (n Σ w)) over the n meshes of the group (`Run::groups`).
pub(super) fn deviation(s: &Statistics, groups: &[Vec<usize>; 4], g: usize) -> f64 {
    if s.deviation_weight <= 0.0 {
        return 0.0;
    }
    let group = &groups[g];
    let sum: f64 = group.iter().map(|&j| s.deviation_sq[j]).sum();
    (sum / (group.len() as f64 * s.deviation_weight)).sqrt()
}

/// `System::load_sharing` of a stage over the precomputed groups (`Run::groups`): the same
/// sums in the same order; `force(j)` is mesh j's force.
pub(super) fn load_sharing(
    groups: &[Vec<usize>; 4],
    stage: StageId,
    force: impl Fn(usize) -> f64,
) -> f64 {
    let of_stage = GROUPS
        .iter()
        .zip(groups)
        .filter(|((s, _), _)| *s == stage)
        .map(|(_, g)| g.as_slice());
    crate::model::system::load_sharing_of(of_stage, force)
}
