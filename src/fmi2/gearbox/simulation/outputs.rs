//! The outputs computed from the integrator state (or the last good internal step after a
//! divergence) into the value vector.

use super::*;
use statistics::{deviation, load_sharing};

/// A borrowed integrator state the outputs are computed from.
pub(super) struct View<'a> {
    carrier_speed: f64,
    carrier_angle: f64,
    /// `Simulator::transfer_angles`: left out of the reported shaft angles.
    transfer_angles: [f64; 2],
    d: &'a [f64],
    v: &'a [f64],
    forces: &'a [f64],
    deflections: &'a [f64],
}

impl View<'_> {
    pub(super) fn of(sim: &Simulator) -> View<'_> {
        View {
            carrier_speed: sim.carrier_speed(),
            carrier_angle: sim.carrier_angle(),
            transfer_angles: sim.transfer_angles(),
            d: sim.displacement().as_slice(),
            v: sim.velocity().as_slice(),
            forces: sim.mesh_forces(),
            deflections: sim.mesh_deflections(),
        }
    }

    pub(super) fn of_last_good(lg: &LastGood) -> View<'_> {
        View {
            carrier_speed: lg.carrier_speed,
            carrier_angle: lg.carrier_angle,
            transfer_angles: lg.transfer_angles,
            d: lg.d.as_slice(),
            v: lg.v.as_slice(),
            forces: &lg.forces,
            deflections: &lg.deflections,
        }
    }
}

impl Slave {
    /// The first output that is NaN, infinite or outside its declared range, if any (an
    /// output's range is what the FMU promises the variable it feeds).
    pub(super) fn output_outside_range(&self) -> Option<RangeError> {
        // A flat pass over the bounds; the variable's own check words the error.
        self.slots
            .checked_outputs
            .iter()
            .find(|&&(i, lo, hi)| {
                let v = self.values[i];
                !(v.is_finite() && v >= lo && v <= hi)
            })
            .and_then(|&(i, _, _)| self.desc.table.variables[i].check(self.values[i]).err())
    }

    /// Fills every output from the simulator (or from the last good step).
    pub(super) fn compute_outputs(&mut self, from_last_good: bool) {
        let Some(run) = self.run.as_ref() else {
            return;
        };
        let sys = run.stepper.sim().system();
        let view = if from_last_good {
            View::of_last_good(&run.stepper.last_good)
        } else {
            View::of(run.stepper.sim())
        };
        let input_torque = self.values[self.slots.input_torque];
        let o = outputs(sys, &view, input_torque);
        let bearing_forces: Vec<[f64; 2]> = (0..sys.planet_bearings.len())
            .map(|b| bearing_force(sys, &view, b))
            .collect();
        let contact = if from_last_good {
            run.stepper.last_good.contact.clone()
        } else {
            run.stepper.sim().contact_states()
        };
        let mut impacts = [0u64; 2];
        for (m, n) in sys.meshes.iter().zip(run.stepper.sim().impacts()) {
            impacts[m.stage.index()] += n;
        }
        // Before the first step: the powers of the present state.
        let powers = run.stepper.record.powers.unwrap_or_else(|| {
            let sim = run.stepper.sim();
            let losses = sim.loss_powers();
            let [input_speed, output_speed] =
                sys.shaft_speeds(sim.carrier_speed(), sim.velocity().as_slice());
            crate::solve::cosim::PowerMeans {
                input: sim.input_torque() * input_speed,
                output: sim.load_torque() * output_speed,
                loss_stages: StageId::ALL.map(|s| losses.stage(s)),
                loss_total: losses.total(),
            }
        });
        for &(i, id) in &self.slots.outputs {
            self.values[i] = match id {
                OutputId::InputSpeed => o.input_speed,
                OutputId::OutputSpeed => o.output_speed,
                OutputId::InputSpeedMean => run
                    .stepper
                    .record
                    .mean_speeds
                    .map_or(o.input_speed, |m| m[0]),
                OutputId::OutputSpeedMean => run
                    .stepper
                    .record
                    .mean_speeds
                    .map_or(o.output_speed, |m| m[1]),
                OutputId::StaticMeshForce(k) => run.static_force_per_torque[k] * input_torque,
                OutputId::ContactLoss => f64::from(u8::from(run.stepper.record.contact_loss)),
                OutputId::InputAngle => o.input_angle - run.angle_origin[0],
                OutputId::OutputAngle => o.output_angle - run.angle_origin[1],
                OutputId::OutputTorque => o.output_torque,
                OutputId::InputPower => o.input_power,
                OutputId::OutputPower => o.output_torque * o.output_speed,
                OutputId::LoadSharing(k)
                    if input_torque.abs()
                        < DEVIATION_MIN_LOAD * rated_input_torque(run.stepper.sim().gearbox()) =>
                {
                    // No load, no sharing (the description's 0).
                    let _ = k;
                    0.0
                }
                OutputId::LoadSharing(k) => {
                    load_sharing(&run.groups, StageId::ALL[k], |j| view.forces[j])
                }
                OutputId::LoadSharingFactor(k) => {
                    self.stats.load_sharing_factor(&run.groups, StageId::ALL[k])
                }
                OutputId::DynamicDeviation(g) => deviation(&self.stats, &run.groups, g),
                OutputId::MeshForce(j) => view.forces[j],
                OutputId::Dte(j) => sys.transmission_error(j, view.deflections[j]),
                OutputId::BearingRadial(b) => bearing_forces[b][0],
                OutputId::BearingTangential(b) => bearing_forces[b][1],
                OutputId::MeshForceRms(j) => self.stats.rms(j),
                OutputId::MeshForceMax(j) => run.stepper.record.force_max[j],
                OutputId::MeshForceMin(j) => run.stepper.record.force_min[j],
                OutputId::ContactState(j) => f64::from(contact[j]),
                OutputId::Impacts(k) => impacts[k] as f64,
                OutputId::PowerLoss(k) => powers.loss_stages[k],
                OutputId::PowerLossTotal => powers.loss_total,
                OutputId::Efficiency => powers.efficiency(),
                // Computed when read (`film_values`).
                OutputId::BearingMinFilm(_) | OutputId::BearingFrictionPowerTotal => {
                    continue;
                }
            };
        }
        self.films_due = Some(from_last_good);
        self.outputs_fresh = true;
    }

    /// Whether the variable at `slot` is a film output (computed when read).
    pub(super) fn is_film_slot(&self, slot: usize) -> bool {
        self.slots.film_outputs[slot]
    }

    /// Writes the film outputs that are due (`films_due`), checked against their ranges as a
    /// step checks the others (a film of a finite state is finite and non-negative, so this
    /// only refuses what the step's check of the forces would have let through).
    pub(super) fn fill_film_outputs(&mut self) -> Result<(), SlaveError> {
        if let Some(from_last_good) = self.films_due.take() {
            for (i, value) in self.film_values(from_last_good) {
                self.values[i] = value;
                if let Err(e) = self.desc.table.variables[i].check(value) {
                    return Err(SlaveError::Rejected(format!(
                        "the output {} = {} is not finite or outside its range {} (computed when \
                         read, from the last step's state)",
                        e.name,
                        number(e.value),
                        e.range
                    )));
                }
            }
        }
        Ok(())
    }

    /// The film outputs (slot, value) of the simulator's state or the last good step: the film
    /// of each planet bearing at its instantaneous force, and the friction power of all with
    /// the carrier bearing's. They are finite and non-negative for every finite state (c(1 − ε)
    /// with ε capped, the friction of a film), so the step's range check of the forces they
    /// come from covers them.
    pub(super) fn film_values(&self, from_last_good: bool) -> Vec<(usize, f64)> {
        let Some(run) = self.run.as_ref() else {
            return Vec::new();
        };
        let sys = run.stepper.sim().system();
        let view = if from_last_good {
            View::of_last_good(&run.stepper.last_good)
        } else {
            View::of(run.stepper.sim())
        };
        // Bearings of a stage at the same speed and force (the averaged model's axisymmetric
        // motion) share one solution.
        let mut solved: Vec<((usize, u64, u64), Option<crate::model::film::FilmData>)> = Vec::new();
        let films: Vec<Option<crate::model::film::FilmData>> = (0..sys.planet_bearings.len())
            .map(|b| {
                let [fr, ft] = bearing_force(sys, &view, b);
                let force = fr.hypot(ft);
                let pb = &sys.planet_bearings[b];
                let key = (
                    pb.stage.index(),
                    pb.relative_speed.to_bits(),
                    force.to_bits(),
                );
                if let Some((_, film)) = solved.iter().find(|(k, _)| *k == key) {
                    return *film;
                }
                let film = crate::model::film::instantaneous_film(
                    run.stepper.sim().gearbox(),
                    sys,
                    b,
                    force,
                )
                .map(|(_, f)| f);
                solved.push((key, film));
                film
            })
            .collect();
        self.slots
            .outputs
            .iter()
            .filter_map(|&(i, id)| match id {
                OutputId::BearingMinFilm(b) => {
                    Some((i, films[b].map_or(0.0, |f| f.min_film_thickness)))
                }
                OutputId::BearingFrictionPowerTotal => {
                    let carrier = crate::model::film::carrier_film(
                        run.stepper.sim().gearbox(),
                        sys,
                        crate::model::film::carrier_force(sys, view.d, view.v),
                    );
                    // + 0.0: an empty sum is −0.0.
                    let total = films
                        .iter()
                        .flatten()
                        .chain(carrier.as_ref().map(|c| &c.film))
                        .map(|f| f.friction_power)
                        .sum::<f64>()
                        + 0.0;
                    Some((i, total))
                }
                _ => None,
            })
            .collect()
    }
}

/// Outputs that need more than a copy.
struct Outputs {
    input_speed: f64,
    output_speed: f64,
    input_angle: f64,
    output_angle: f64,
    output_torque: f64,
    input_power: f64,
}

/// Rotation of the input sun and the output carrier since the start [rad]: the shaft angles
/// less the re-assembly transfers' shifts (which are not rotation).
pub(super) fn shaft_angles(sys: &System, view: &View) -> [f64; 2] {
    let [a, b] = sys.shaft_angles(view.carrier_angle, view.d);
    [a - view.transfer_angles[0], b - view.transfer_angles[1]]
}

/// Force of planet bearing b on its pin, (radial, tangential) [N].
fn bearing_force(sys: &System, view: &View, b: usize) -> [f64; 2] {
    let f = sys.bearing_force(b, view.d, view.v);
    [f.x, f.y]
}

fn outputs(sys: &System, view: &View, input_torque: f64) -> Outputs {
    let [input_speed, output_speed] = sys.shaft_speeds(view.carrier_speed, view.v);
    let [input_angle, output_angle] = shaft_angles(sys, view);
    Outputs {
        input_speed,
        output_speed,
        input_angle,
        output_angle,
        output_torque: sys.output_torque_at(view.d, view.v, view.carrier_speed, input_torque),
        input_power: input_torque * input_speed,
    }
}
