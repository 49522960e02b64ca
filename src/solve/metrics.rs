//! Response metrics of the mesh forces (docs/model.md §9–§10): mean, RMS, dynamic RMS (of F − mean),
//! extremes, and the dynamic deviations S_e, S_i per stage.
//!
//! S (default `rms`) = sqrt( (1/(N·Q)) Σ_i Σ_q ((F_iq − F_s)/F_s)² ) over the N planets of a mesh
//! group (stage × kind) and the Q samples of the window, F_s = T/(N r_b) the static force of the
//! stage; `mean-abs` = (1/(N·Q)) ΣΣ |F_iq − F_s|/F_s; `absolute` = sqrt((1/(N·Q)) ΣΣ (F_iq − F_s)²) [N].

use crate::model::{MeshKind, StageId, System};

/// Statistics of one mesh force over a window (time averages).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeshStats {
    pub name: String,
    pub stage: StageId,
    pub kind: MeshKind,
    pub planet: usize,
    /// Static force of the stage F_s [N] (its mean over the window when the torque changes).
    pub static_force: f64,
    pub mean: f64,
    /// sqrt(mean(F²)).
    pub rms: f64,
    /// sqrt(mean((F − mean)²)).
    pub rms_dynamic: f64,
    pub max: f64,
    pub min: f64,
    /// mean((F − F_s)²) [N²].
    pub mean_square_deviation: f64,
    /// mean(|F − F_s|) [N].
    pub mean_abs_deviation: f64,
}

/// Definition of the dynamic deviation (docs/model.md §10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Deviation {
    /// RMS of (F − F_s)/F_s.
    #[default]
    Rms,
    /// Mean of |F − F_s|/F_s.
    MeanAbs,
    /// RMS of (F − F_s) [N], not normalised.
    Absolute,
}

impl Deviation {
    pub fn parse(text: &str) -> Option<Deviation> {
        match text {
            "rms" => Some(Deviation::Rms),
            "mean-abs" => Some(Deviation::MeanAbs),
            "absolute" => Some(Deviation::Absolute),
            _ => None,
        }
    }

    pub fn as_str(&self) -> &'static str {
        match self {
            Deviation::Rms => "rms",
            Deviation::MeanAbs => "mean-abs",
            Deviation::Absolute => "absolute",
        }
    }
}

/// The four mesh groups in report order.
pub const GROUPS: [(StageId, MeshKind); 4] = [
    (StageId::Differential, MeshKind::External),
    (StageId::Differential, MeshKind::Internal),
    (StageId::Encased, MeshKind::External),
    (StageId::Encased, MeshKind::Internal),
];

/// `differential_external`, … : the key of a mesh group.
pub fn group_key(stage: StageId, kind: MeshKind) -> String {
    format!("{}_{}", stage.as_str(), kind.as_str())
}

/// Dynamic deviation of one mesh group from per-mesh statistics.
pub fn dynamic_deviation(
    stats: &[MeshStats],
    stage: StageId,
    kind: MeshKind,
    def: Deviation,
) -> f64 {
    let group: Vec<&MeshStats> = stats
        .iter()
        .filter(|s| s.stage == stage && s.kind == kind)
        .collect();
    let n = group.len() as f64;
    // A magnitude: astern the static force is negative.
    let fs = group
        .first()
        .map(|s| s.static_force.abs())
        .unwrap_or(f64::NAN);
    match def {
        Deviation::Rms => {
            (group.iter().map(|s| s.mean_square_deviation).sum::<f64>() / n).sqrt() / fs
        }
        Deviation::MeanAbs => group.iter().map(|s| s.mean_abs_deviation).sum::<f64>() / n / fs,
        Deviation::Absolute => {
            (group.iter().map(|s| s.mean_square_deviation).sum::<f64>() / n).sqrt()
        }
    }
}

/// Accumulates weighted samples of every mesh force (weights allow a smooth window). The
/// deviations are taken from the static force at each sample's input torque, so a run whose
/// torque changes is measured against the load of the moment.
#[derive(Debug, Clone)]
pub struct Accumulator {
    weight: f64,
    sum: Vec<f64>,
    sum_sq: Vec<f64>,
    /// Sums of F − F₀ and (F − F₀)² about the first sample F₀, so that the dynamic RMS does not
    /// come from cancelling mean(F²) − mean(F)² (a mesh whose dynamic part is 1e-4 of its mean
    /// force would lose eight digits).
    shift: Option<Vec<f64>>,
    sum_shifted: Vec<f64>,
    sum_sq_shifted: Vec<f64>,
    sum_sq_dev: Vec<f64>,
    sum_abs_dev: Vec<f64>,
    sum_static: Vec<f64>,
    max: Vec<f64>,
    min: Vec<f64>,
    /// Static force per unit input torque of every mesh [N/(N·m)] and the assembled torque.
    per_torque: Vec<f64>,
    torque: f64,
}

impl Accumulator {
    pub fn new(sys: &System) -> Accumulator {
        let m = sys.meshes.len();
        let [g1, g2] = &sys.geometry;
        let planets = |stage| sys.meshes.iter().filter(|x| x.stage == stage).count() as f64 / 2.0;
        let per_stage = [
            1.0 / (planets(StageId::Differential) * g1.sun_base_radius),
            sys.ratios.u1 / (planets(StageId::Encased) * g2.sun_base_radius),
        ];
        Accumulator {
            weight: 0.0,
            sum: vec![0.0; m],
            sum_sq: vec![0.0; m],
            shift: None,
            sum_shifted: vec![0.0; m],
            sum_sq_shifted: vec![0.0; m],
            sum_sq_dev: vec![0.0; m],
            sum_abs_dev: vec![0.0; m],
            sum_static: vec![0.0; m],
            max: vec![f64::NEG_INFINITY; m],
            min: vec![f64::INFINITY; m],
            per_torque: sys
                .meshes
                .iter()
                .map(|x| per_stage[x.stage.index()])
                .collect(),
            torque: sys.operating_point.input_torque,
        }
    }

    /// Adds one sample of all mesh forces with weight `w` (w > 0 for extremes to count), at the
    /// input torque of the assembly.
    pub fn add(&mut self, forces: &[f64], w: f64) {
        self.add_at(forces, w, self.torque);
    }

    /// Adds one sample taken at input torque `input_torque` [N·m].
    pub fn add_at(&mut self, forces: &[f64], w: f64, input_torque: f64) {
        self.weight += w;
        let shift = self.shift.get_or_insert_with(|| forces.to_vec());
        for (j, &f) in forces.iter().enumerate() {
            let fs = self.per_torque[j] * input_torque;
            self.sum[j] += w * f;
            self.sum_sq[j] += w * f * f;
            let x = f - shift[j];
            self.sum_shifted[j] += w * x;
            self.sum_sq_shifted[j] += w * x * x;
            self.sum_sq_dev[j] += w * (f - fs) * (f - fs);
            self.sum_abs_dev[j] += w * (f - fs).abs();
            self.sum_static[j] += w * fs;
            if w > 0.0 {
                self.max[j] = self.max[j].max(f);
                self.min[j] = self.min[j].min(f);
            }
        }
    }

    pub fn is_empty(&self) -> bool {
        self.weight == 0.0
    }

    pub fn finish(&self, sys: &System) -> Vec<MeshStats> {
        sys.meshes
            .iter()
            .enumerate()
            .map(|(j, m)| {
                let mean = self.sum[j] / self.weight;
                let mean_sq = self.sum_sq[j] / self.weight;
                let mean_shifted = self.sum_shifted[j] / self.weight;
                let variance = self.sum_sq_shifted[j] / self.weight - mean_shifted * mean_shifted;
                let fs = self.sum_static[j] / self.weight;
                MeshStats {
                    name: m.name.clone(),
                    stage: m.stage,
                    kind: m.kind,
                    planet: m.planet,
                    static_force: fs,
                    mean,
                    rms: mean_sq.max(0.0).sqrt(),
                    rms_dynamic: variance.max(0.0).sqrt(),
                    max: self.max[j],
                    min: self.min[j],
                    mean_square_deviation: self.sum_sq_dev[j] / self.weight,
                    mean_abs_deviation: self.sum_abs_dev[j] / self.weight,
                }
            })
            .collect()
    }
}

/// The measurement window of a settled time integration: samples after `start` are weighted
/// with the Hann (sin²) window over `length`, so slow beats of the two stages' mesh
/// frequencies do not bias the averages. One recipe for `edgt simulate` and the studies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HannWindow {
    pub start: f64,
    pub length: f64,
}

impl HannWindow {
    /// The weight of a sample at time t, `None` before the window starts.
    pub fn weight(&self, t: f64) -> Option<f64> {
        (t >= self.start).then(|| {
            (std::f64::consts::PI * (t - self.start) / self.length)
                .sin()
                .powi(2)
        })
    }
}

/// Settling time: `decays` decay times of the slowest damped mode; 0 when there is no damped
/// mode (an infinite slowest decay rate), infinite when a mode does not decay (rate ≤ 0).
pub fn settle_time(slowest_decay: f64, decays: f64) -> f64 {
    if slowest_decay.is_infinite() && slowest_decay > 0.0 {
        0.0
    } else if slowest_decay > 0.0 {
        decays / slowest_decay
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Gearbox, ModelConfig, OperatingPoint, assemble};

    /// F = F̄ + a·sin(2πt/T) sampled uniformly over whole periods has the dynamic RMS a/√2
    /// (closed form). With a/F̄ = 1e-7, mean(F²) − mean(F)² would keep about two digits of it.
    #[test]
    fn dynamic_rms_of_a_small_ripple_on_a_large_mean() {
        let gb = Gearbox::reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1000.0);
        let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        let (mean, a) = (1.0e7, 1.0);
        let mut acc = Accumulator::new(&sys);
        let samples = 1000;
        let mut forces = vec![0.0; sys.meshes.len()];
        for k in 0..samples {
            let f = mean + a * (2.0 * std::f64::consts::PI * k as f64 / 100.0).sin();
            forces.iter_mut().for_each(|x| *x = f);
            acc.add(&forces, 1.0);
        }
        for s in acc.finish(&sys) {
            let wanted = a / 2f64.sqrt();
            assert!(
                (s.rms_dynamic / wanted - 1.0).abs() < 1e-9,
                "{}: {} against {wanted}",
                s.name,
                s.rms_dynamic
            );
        }
    }
}
