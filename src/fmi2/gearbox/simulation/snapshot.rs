//! What an FMU state holds of the gearbox's model side, and its restoration (checked first:
//! nothing changes if it does not fit).

use super::*;
use crate::model::system::loaded_flank;
use crate::solve::envelope::{Envelope, MAX_SPEED_TOLERANCE, MIN_SPEED_TOLERANCE, RefreshRule};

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
    /// Averaged mesh model: the steady-state envelope in use and the state of its refresh rule,
    /// so that a restored state need not solve the harmonic balance again.
    pub envelope: Option<EnvelopeRecord>,
}

/// What a saved state holds of the averaged model's envelope cache.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, postcard_schema::Schema)]
pub struct EnvelopeRecord {
    /// The base point of the basis tried: input speed, input and load torque.
    pub base: [f64; 3],
    /// Whether the envelope's absence has been reported.
    pub reported: bool,
    /// The envelope in use (none where the harmonic balance failed): its point and per mesh
    /// [dynamic mean square, above, below].
    pub envelope: Option<([f64; 3], Vec<[f64; 3]>)>,
    /// The refresh rule: the speed tolerance, the envelope at the base's own torques and the
    /// settling anchor (input speed, time).
    pub speed_tolerance: f64,
    pub at_base: Option<Vec<[f64; 3]>>,
    pub anchor: Option<[f64; 2]>,
    /// The warning of the envelope solved at the start, before the first step reports it.
    pub start_warning: Option<String>,
}

fn mesh_rows(meshes: &[MeshEnvelope]) -> Vec<[f64; 3]> {
    meshes
        .iter()
        .map(|m| [m.dynamic_mean_square, m.above, m.below])
        .collect()
}

fn mesh_envelopes(rows: &[[f64; 3]]) -> Vec<MeshEnvelope> {
    rows.iter()
        .map(|&[dynamic_mean_square, above, below]| MeshEnvelope {
            dynamic_mean_square,
            above,
            below,
        })
        .collect()
}

fn point(&[input_speed, input_torque, load_torque]: &[f64; 3]) -> OperatingPoint {
    OperatingPoint {
        input_speed,
        input_torque,
        load_torque,
    }
}

fn triple(p: &OperatingPoint) -> [f64; 3] {
    [p.input_speed, p.input_torque, p.load_torque]
}

impl Slave {
    pub fn snapshot(&self) -> Snapshot {
        // The film outputs that are due are written into the state as computed values (a
        // restored state then reads what the uninterrupted run would).
        let mut values = self.values.clone();
        if let Some(from_last_good) = self.films_due {
            for (i, value) in self.film_values(from_last_good) {
                values[i] = value;
            }
        }
        Snapshot {
            values,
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
                    let rule = r.envelope.rule();
                    r.envelope.attempted().map(|base| EnvelopeRecord {
                        base: triple(&base),
                        reported: r.envelope_missing_reported,
                        envelope: r
                            .envelope
                            .current()
                            .map(|e| (triple(&e.point), mesh_rows(&e.meshes))),
                        speed_tolerance: rule.speed_tolerance,
                        at_base: rule.at_base.as_deref().map(mesh_rows),
                        anchor: rule.anchor.map(|(speed, time)| [speed, time]),
                        start_warning: r.start_warning.clone(),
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
        if let Some(record) = &s.envelope {
            numbers.extend(record.base);
            numbers.push(record.speed_tolerance);
            numbers.extend(record.anchor.iter().flatten());
            let envelope = record.envelope.as_ref();
            numbers.extend(envelope.iter().flat_map(|(at, _)| at));
            for meshes in envelope
                .map(|(_, meshes)| meshes)
                .into_iter()
                .chain(record.at_base.as_ref())
            {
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
            // The envelope is the base's, recombined at other torques of its speed and flank.
            if let Some((at, _)) = envelope
                && (at[0] != record.base[0] || loaded_flank(at[1]) != loaded_flank(record.base[1]))
            {
                return Err(SlaveError::Rejected(
                    "the FMU state is not valid: its steady-state envelope is not of its basis's \
                     speed and flank"
                        .into(),
                ));
            }
            let (low, high) = (MIN_SPEED_TOLERANCE, MAX_SPEED_TOLERANCE);
            if !(low..=high).contains(&record.speed_tolerance) {
                return Err(SlaveError::Rejected(format!(
                    "the FMU state is not valid: its envelope's speed tolerance {} is outside \
                     the allowed range [{low}, {high}]",
                    number(record.speed_tolerance)
                )));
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
                if let Some([_, since]) = s.envelope.as_ref().and_then(|r| r.anchor)
                    && since > state.time
                {
                    return Err(SlaveError::Rejected(format!(
                        "the FMU state is not valid: its envelope's settling time {} s is after \
                         the state's time {} s",
                        number(since),
                        number(state.time)
                    )));
                }
                if step.force_max.len() != m || step.force_min.len() != m {
                    return Err(SlaveError::Rejected(format!(
                        "the FMU state has {} per-step mesh extremes, this model has {m} meshes",
                        step.force_max.len()
                    )));
                }
                let mut run = self.finish_run(gearbox, sim, *offset)?;
                run.stepper.record = step.clone();
                run.angle_origin = *origin;
                if let Some(record) = &s.envelope {
                    let envelope = record.envelope.as_ref().map(|(at, meshes)| Envelope {
                        point: point(at),
                        meshes: mesh_envelopes(meshes),
                    });
                    let rule = RefreshRule {
                        speed_tolerance: record.speed_tolerance,
                        at_base: record.at_base.as_deref().map(mesh_envelopes),
                        anchor: record.anchor.map(|[speed, time]| (speed, time)),
                    };
                    run.envelope.restore(point(&record.base), envelope, rule);
                    run.envelope_missing_reported = record.reported;
                    run.start_warning = record.start_warning.clone();
                }
                Some(run)
            }
        };
        self.values = s.values.clone();
        self.outputs_fresh = s.outputs_fresh;
        self.films_due = None;
        self.run = run;
        self.provisional = false;
        self.stats = s.stats.clone();
        self.input_rates = s.input_rates;
        Ok(())
    }
}
