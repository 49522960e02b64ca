//! What an FMU state holds of the gearbox's model side, and its restoration (checked first:
//! nothing changes if it does not fit).

use super::*;
use crate::solve::envelope::Envelope;

/// What an FMU state holds of the model side.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, postcard_schema::Schema)]
pub struct Snapshot {
    pub values: Vec<f64>,
    pub outputs_fresh: bool,
    /// Integrator state, time offset, last step record and angle origin of a committed run
    /// (none before initialization).
    pub run: Option<(State, f64, StepRecord, [f64; 2])>,
    /// Input derivatives for the next step: d(input_torque)/dt, d(load_torque)/dt [N·m/s].
    pub input_rates: [f64; 2],
    pub stats: Statistics,
    /// Averaged mesh model: the operating point of the envelope in use (input speed, input and
    /// load torque), whether its absence has been reported, and the envelope found there (per
    /// mesh the dynamic mean square and the excursions above and below the mean; none where the
    /// harmonic balance failed), so that a restored state need not solve it again.
    pub envelope: Option<EnvelopeRecord>,
}

/// The operating point (input speed, input and load torque) of the envelope in use, whether its
/// absence has been reported, and per mesh [dynamic mean square, above, below] of the envelope.
pub type EnvelopeRecord = ([f64; 3], bool, Option<Vec<[f64; 3]>>);

impl Slave {
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            values: self.values.clone(),
            outputs_fresh: self.outputs_fresh,
            run: match &self.run {
                Some(r) if !self.provisional => Some((
                    r.stepper.sim().state(),
                    r.time_offset,
                    r.stepper.record.clone(),
                    r.angle_origin,
                )),
                _ => None,
            },
            input_rates: self.input_rates,
            stats: self.stats.clone(),
            envelope: self
                .run
                .as_ref()
                .filter(|_| !self.provisional)
                .and_then(|r| {
                    r.envelope.attempted().map(|p| {
                        (
                            [p.input_speed, p.input_torque, p.load_torque],
                            r.envelope_missing_reported,
                            r.envelope.current().map(|e| {
                                e.meshes
                                    .iter()
                                    .map(|m| [m.dynamic_mean_square, m.above, m.below])
                                    .collect()
                            }),
                        )
                    })
                }),
        }
    }

    /// Restores a snapshot (checked first: nothing changes if it does not fit this model).
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), SlaveError> {
        let n = self.desc.table.variables.len();
        let m = self.desc.table.meshes.len();
        if s.values.len() != n
            || s.stats.sum_sq.len() != m
            || s.stats.deviation_sq.len() != m
            || s.stats.sum.len() != m
        {
            return Err(SlaveError::Rejected(format!(
                "the FMU state has {} variables and {} meshes, this model has {n} and {m}",
                s.values.len(),
                s.stats.sum_sq.len()
            )));
        }
        for (v, &x) in self.desc.table.variables.iter().zip(&s.values) {
            if v.is_output() {
                if !x.is_finite() {
                    return Err(SlaveError::Rejected(format!(
                        "the FMU state is not valid: the output {} = {x} is not finite",
                        v.name
                    )));
                }
            } else {
                v.check(x).map_err(|e| {
                    SlaveError::Rejected(format!("the FMU state is not valid: {e}"))
                })?;
            }
        }
        let stats = &s.stats;
        let mut numbers: Vec<f64> = vec![stats.start, stats.weight, stats.deviation_weight];
        numbers.extend(&s.input_rates);
        numbers.extend(&stats.sum_sq);
        numbers.extend(&stats.deviation_sq);
        numbers.extend(&stats.sum);
        if let Some((point, _, meshes)) = &s.envelope {
            numbers.extend(point);
            if let Some(meshes) = meshes {
                if meshes.len() != m {
                    return Err(SlaveError::Rejected(format!(
                        "the FMU state has a steady-state envelope of {} meshes, this model has {m}",
                        meshes.len()
                    )));
                }
                numbers.extend(meshes.iter().flatten());
                if meshes
                    .iter()
                    .any(|&[square, above, below]| !(square >= 0.0 && above >= 0.0 && below <= 0.0))
                {
                    return Err(SlaveError::Rejected(
                        "the FMU state is not valid: a steady-state envelope has a negative mean \
                         square, a negative excursion above or a positive one below the mean"
                            .into(),
                    ));
                }
            }
        }
        if let Some((_, offset, step, origin)) = &s.run {
            numbers.push(*offset);
            numbers.extend(origin);
            numbers.extend(step.mean_speeds.into_iter().flatten());
            numbers.extend(&step.force_max);
            numbers.extend(&step.force_min);
        }
        if numbers.iter().any(|x| !x.is_finite())
            || stats.weight < 0.0
            || stats.deviation_weight < 0.0
        {
            return Err(SlaveError::Rejected(
                "the FMU state is not valid: a time, statistic or step record is NaN, infinite or negative".into(),
            ));
        }
        let run = match &s.run {
            None => None,
            Some((state, offset, step, origin)) => {
                let (gearbox, config, settings) = self.configure(&s.values)?;
                let sim = Simulator::from_state(&gearbox, &config, settings, state.clone())
                    .map_err(|e| {
                        SlaveError::Rejected(format!("the FMU state does not fit this model: {e}"))
                    })?;
                if step.force_max.len() != m || step.force_min.len() != m {
                    return Err(SlaveError::Rejected(format!(
                        "the FMU state has {} per-step mesh extremes, this model has {m} meshes",
                        step.force_max.len()
                    )));
                }
                let mut run = self.finish_run(gearbox, sim, *offset)?;
                run.stepper.record = step.clone();
                run.angle_origin = *origin;
                if let Some(([input_speed, input_torque, load_torque], reported, meshes)) =
                    &s.envelope
                {
                    let point = OperatingPoint {
                        input_speed: *input_speed,
                        input_torque: *input_torque,
                        load_torque: *load_torque,
                    };
                    let envelope = meshes.as_ref().map(|meshes| Envelope {
                        point,
                        meshes: meshes
                            .iter()
                            .map(|&[dynamic_mean_square, above, below]| MeshEnvelope {
                                dynamic_mean_square,
                                above,
                                below,
                            })
                            .collect(),
                    });
                    run.envelope.restore(point, envelope);
                    run.envelope_missing_reported = *reported;
                }
                Some(run)
            }
        };
        self.values = s.values.clone();
        self.outputs_fresh = s.outputs_fresh;
        self.run = run;
        self.provisional = false;
        self.stats = s.stats.clone();
        self.input_rates = s.input_rates;
        Ok(())
    }
}
