//! One communication step, written once: the FMU's fmi2DoStep and the driven runs of
//! `edgt simulate` and the time-integrated studies take it. A step advances the simulator over
//! its interval under the torques the caller has set, with the caller's observer seeing every
//! internal step, and records what every user of a step needs besides the state:
//!
//! * the (input, output) shaft-angle increments over the interval, from
//!   [`Simulator::shaft_angles`] (the re-assembly transfers left out), and the step-mean speeds
//!   they give;
//! * the extreme mesh forces over the internal steps (with the averaged model's steady-state
//!   excursions when envelopes are given) and whether a mesh left its loaded flank;
//! * the last internal step that stayed within the divergence limit, from which the outputs of
//!   a failed step are computed.

use super::envelope::MeshEnvelope;
use super::integrator::{SimError, Simulator, StepView};
use crate::model::StageId;
use crate::model::assembly::loaded_flank;
use crate::solve::galpha::Contact;
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// What the last communication step produced besides the state: the step-mean speeds, the
/// extreme mesh forces over its internal steps and whether a mesh left its loaded flank.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, postcard_schema::Schema)]
pub struct StepRecord {
    /// (input, output) angle increment / step size [rad/s]; None before the first step.
    pub mean_speeds: Option<[f64; 2]>,
    pub force_max: Vec<f64>,
    pub force_min: Vec<f64>,
    pub contact_loss: bool,
    /// The time means of the powers over the step's internal steps; None before the first.
    pub powers: Option<PowerMeans>,
}

/// Time-mean powers over a communication step [W]: the shafts' (input torque × input speed,
/// load torque × output speed) and the losses.
#[derive(
    Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, postcard_schema::Schema,
)]
pub struct PowerMeans {
    pub input: f64,
    pub output: f64,
    /// Loss of the differential stage, the encased stage, and every loss.
    pub loss_stages: [f64; 2],
    pub loss_total: f64,
}

/// Time-weighted sums of the powers over internal steps (rectangles ending at each step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerSums {
    energy: PowerMeans,
    span: f64,
    previous: f64,
}

impl PowerSums {
    /// Sums from time `start` on.
    pub fn from(start: f64) -> PowerSums {
        PowerSums {
            energy: PowerMeans::default(),
            span: 0.0,
            previous: start,
        }
    }

    /// Adds the internal step that ends at `view.time` (steps ending before the start only move
    /// the start).
    pub fn add(&mut self, view: &StepView) {
        let w = view.time - self.previous;
        if w <= 0.0 {
            return;
        }
        self.previous = view.time;
        let [input_speed, output_speed] = view
            .system
            .shaft_speeds(view.carrier_speed, view.velocity.as_slice());
        let e = &mut self.energy;
        e.input += w * view.input_torque * input_speed;
        e.output += w * view.load_torque * output_speed;
        for (x, s) in e.loss_stages.iter_mut().zip(StageId::ALL) {
            *x += w * view.losses.stage(s);
        }
        e.loss_total += w * view.losses.total();
        self.span += w;
    }

    /// The means; None before any step.
    pub fn mean(&self) -> Option<PowerMeans> {
        (self.span > 0.0).then(|| {
            let e = &self.energy;
            PowerMeans {
                input: e.input / self.span,
                output: e.output / self.span,
                loss_stages: e.loss_stages.map(|x| x / self.span),
                loss_total: e.loss_total / self.span,
            }
        })
    }
}

impl PowerMeans {
    /// Output over input power where the power flows in, input over output where it flows
    /// back: 1 − P_loss / max(|P_in|, |P_out|) in [0, 1]; 0 with no power through.
    pub fn efficiency(&self) -> f64 {
        let through = self.input.abs().max(self.output.abs());
        if through > 0.0 {
            (1.0 - self.loss_total / through).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}

impl StepRecord {
    /// Before any step: the extremes are the current forces.
    pub fn at(forces: &[f64]) -> StepRecord {
        StepRecord {
            mean_speeds: None,
            force_max: forces.to_vec(),
            force_min: forces.to_vec(),
            contact_loss: false,
            powers: None,
        }
    }
}

/// The integrator state of the last internal step that stayed within the divergence limit.
#[derive(Debug, Clone)]
pub struct LastGood {
    pub time: f64,
    pub carrier_speed: f64,
    pub carrier_angle: f64,
    pub transfer_angles: [f64; 2],
    pub d: DVector<f64>,
    pub v: DVector<f64>,
    pub forces: Vec<f64>,
    pub deflections: Vec<f64>,
    /// The flank of every mesh: 1 drive, 0 free, −1 coast.
    pub contact: Vec<i8>,
}

/// The flank a mesh in contact state `c` is on, its assembly loading `flank` (±1): 1 drive,
/// 0 free, −1 coast.
pub fn flank_of(c: Contact, flank: f64) -> i8 {
    let loaded = if flank > 0.0 { 1 } else { -1 };
    match c {
        Contact::Loaded => loaded,
        Contact::Free => 0,
        Contact::Other => -loaded,
    }
}

impl LastGood {
    pub fn of(sim: &Simulator) -> LastGood {
        LastGood {
            time: sim.time(),
            carrier_speed: sim.carrier_speed(),
            carrier_angle: sim.carrier_angle(),
            transfer_angles: sim.transfer_angles(),
            d: sim.displacement().clone(),
            v: sim.velocity().clone(),
            forces: sim.mesh_forces().to_vec(),
            deflections: sim.mesh_deflections().to_vec(),
            contact: sim.contact_states(),
        }
    }

    /// Copies the simulator's current state into this buffer (no allocation: the sizes are
    /// the system's).
    fn capture(&mut self, sim: &Simulator) {
        self.time = sim.time();
        self.carrier_speed = sim.carrier_speed();
        self.carrier_angle = sim.carrier_angle();
        self.transfer_angles = sim.transfer_angles();
        self.d.copy_from(sim.displacement());
        self.v.copy_from(sim.velocity());
        self.forces.copy_from_slice(sim.mesh_forces());
        self.deflections.copy_from_slice(sim.mesh_deflections());
        self.contact.copy_from_slice(&sim.contact_states());
    }

    /// Copies an internal step in.
    fn take(&mut self, v: &StepView) {
        self.time = v.time;
        self.carrier_speed = v.carrier_speed;
        self.carrier_angle = v.carrier_angle;
        self.transfer_angles = v.transfer_angles;
        self.d.copy_from(v.displacement);
        self.v.copy_from(v.velocity);
        self.forces.copy_from_slice(v.mesh_forces);
        self.deflections.copy_from_slice(v.mesh_deflections);
        for ((x, &c), m) in self.contact.iter_mut().zip(v.contact).zip(&v.system.meshes) {
            *x = flank_of(c, m.flank);
        }
    }

    /// The shaft angles of this state (as [`Simulator::shaft_angles`]) on the system `sim`
    /// has now.
    fn shaft_angles(&self, sim: &Simulator) -> [f64; 2] {
        let [a, b] = sim
            .system()
            .shaft_angles(self.carrier_angle, self.d.as_slice());
        [a - self.transfer_angles[0], b - self.transfer_angles[1]]
    }
}

/// The communication stepper: the simulator, the last good internal step and the record of
/// the last step.
pub struct Stepper {
    sim: Simulator,
    pub last_good: LastGood,
    pub record: StepRecord,
    /// (input, output) shaft-angle increments over the last step [rad] and the time it covered
    /// [s] (what the step-mean speeds divide).
    pub angle_increments: [f64; 2],
    pub elapsed: f64,
}

impl Stepper {
    /// The stepper of `sim`, the record that of no step yet.
    pub fn new(sim: Simulator) -> Stepper {
        Stepper {
            last_good: LastGood::of(&sim),
            record: StepRecord::at(sim.mesh_forces()),
            angle_increments: [0.0; 2],
            elapsed: 0.0,
            sim,
        }
    }

    pub fn sim(&self) -> &Simulator {
        &self.sim
    }

    /// The simulator, for what the caller sets between steps (torques, settings).
    pub fn sim_mut(&mut self) -> &mut Simulator {
        &mut self.sim
    }

    pub fn into_simulator(self) -> Simulator {
        self.sim
    }

    /// Advances the simulator by `h` under the torques set on it, `observe` seeing every
    /// internal step first; `envelopes` (averaged mesh model) widen the recorded extremes by the
    /// steady state's excursions. The record and the last good step are refilled in place. On
    /// an error the simulator holds the failed state, `last_good` the last good internal step
    /// and the record covers the steps up to it.
    pub fn step(
        &mut self,
        h: f64,
        envelopes: Option<&[MeshEnvelope]>,
        mut observe: impl FnMut(&StepView),
    ) -> Result<(), SimError> {
        self.step_while(h, envelopes, |view| {
            observe(view);
            true
        })
    }

    /// Like [`Stepper::step`], `observe` deciding after every internal step whether to go on
    /// (false: the step ends there with [`SimError::Interrupted`]).
    pub fn step_while(
        &mut self,
        h: f64,
        envelopes: Option<&[MeshEnvelope]>,
        mut observe: impl FnMut(&StepView) -> bool,
    ) -> Result<(), SimError> {
        let Stepper {
            sim,
            last_good,
            record,
            ..
        } = self;
        let start_angles = sim.shaft_angles();
        let sim_start = sim.time();
        last_good.capture(sim);
        let meshes = sim.mesh_forces().len();
        record.mean_speeds = None;
        record.force_max.fill(f64::NEG_INFINITY);
        record.force_min.fill(f64::INFINITY);
        record.force_max.resize(meshes, f64::NEG_INFINITY);
        record.force_min.resize(meshes, f64::INFINITY);
        record.contact_loss = false;
        let mut powers = PowerSums::from(sim_start);
        let result = sim.advance_while(h, |view| {
            let go_on = observe(view);
            powers.add(view);
            let flank = loaded_flank(view.input_torque);
            for (j, &f) in view.mesh_forces.iter().enumerate() {
                // The averaged model's mean force plus the steady state's excursions.
                // (Not in a resolved stretch of the averaged model: its forces carry the dynamics.)
                let (hi, lo) = envelopes
                    .filter(|_| !view.resolved)
                    .map_or((f, f), |env| (f + env[j].above, f + env[j].below));
                record.force_max[j] = record.force_max[j].max(hi);
                record.force_min[j] = record.force_min[j].min(lo);
                // The averaged model's linear step: a force (with the steady state's
                // excursion) across zero is where the teeth would separate.
                record.contact_loss |= !view.resolved && (hi * flank < 0.0 || lo * flank < 0.0);
            }
            // With contact: the teeth separated (a mesh free inside the backlash).
            record.contact_loss |= view.contact.contains(&Contact::Free);
            last_good.take(view);
            go_on
        });
        let (end_time, end_angles, end_forces) = match result {
            Ok(()) => (sim.time(), sim.shaft_angles(), sim.mesh_forces()),
            Err(_) => (
                last_good.time,
                last_good.shaft_angles(sim),
                last_good.forces.as_slice(),
            ),
        };
        let elapsed = end_time - sim_start;
        self.elapsed = elapsed;
        self.angle_increments = [
            end_angles[0] - start_angles[0],
            end_angles[1] - start_angles[1],
        ];
        if elapsed > 0.0 {
            self.record.mean_speeds = Some([
                self.angle_increments[0] / elapsed,
                self.angle_increments[1] / elapsed,
            ]);
        }
        self.record.powers = powers.mean();
        if self.record.force_max.iter().any(|f| !f.is_finite()) {
            self.record.force_max.copy_from_slice(end_forces);
            self.record.force_min.copy_from_slice(end_forces);
        }
        result
    }
}
