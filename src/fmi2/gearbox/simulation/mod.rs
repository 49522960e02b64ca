//! The FMU's model side: variable values, the `Simulator` it drives, the outputs computed from
//! the integrator state, the running statistics and the snapshot behind FMU states. Nothing
//! here knows the FMI state machine or C; `core::instance` calls it after the call-sequence
//! check.

#![forbid(unsafe_code)]

mod outputs;
mod snapshot;
mod statistics;

use outputs::{View, shaft_angles};
pub use snapshot::Snapshot;
use statistics::DEVIATION_MIN_LOAD;
pub use statistics::Statistics;

use super::description::Description;
use super::variables::{
    Control, InputId, OutputId, Role, Table, Variable, rated_input_speed, rated_input_torque,
};
pub use crate::fmi2::core::model::SlaveError;
use crate::fmi2::core::model::{Model, VariableTable, layout_of, variable_of};
use crate::fmi2::core::variable::{Bound, RangeError, VarType};
use crate::model::declare::{FieldPath, FieldValue};
use crate::model::kinematics;
use crate::model::{
    CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport, StageId, System,
};
use crate::numbers::number;
use crate::solve::cosim::{LastGood, StepRecord, Stepper};
use crate::solve::envelope::{EnvelopeCache, MeshEnvelope, Rated};
use crate::solve::integrator::{MeshModel, Settings, SimError, Simulator, SpeedMode, State};
use crate::solve::metrics::GROUPS;
use serde::{Deserialize, Serialize};

/// A running simulation (after fmi2ExitInitializationMode, or provisional in
/// initialization mode so that outputs can be read there).
struct Run {
    /// FMU time = time_offset + simulator time.
    time_offset: f64,
    /// Stage index (0 differential, 1 encased) of every mesh.
    mesh_stage: Vec<usize>,
    /// The meshes of every group of `metrics::GROUPS` (stage and kind), in mesh order.
    groups: [Vec<usize>; 4],
    /// Static transverse mesh force per unit input torque, per stage [N/(N·m)].
    static_force_per_torque: [f64; 2],
    /// The simulator and the communication step's buffers (the last good internal step, the
    /// step record).
    stepper: Stepper,
    /// Shaft angles at the start (the static wind-up): the angle outputs count from there.
    angle_origin: [f64; 2],
    /// Averaged mesh model: the steady-state envelopes in use, and whether their absence has
    /// been reported.
    envelope: EnvelopeCache,
    envelope_missing_reported: bool,
    /// The warning of the envelope solved at the start (fmi2ExitInitializationMode), which
    /// the first step reports.
    start_warning: Option<String>,
}

/// Positions in the table of the variables the model side reads.
#[derive(Debug, Clone)]
struct Slots {
    input_torque: usize,
    load_torque: usize,
    planet_bearing_model: usize,
    losses: usize,
    mesh_model: usize,
    steps_per_period: usize,
    rho_inf: usize,
    initial_speed: usize,
    speed_mode: usize,
    statistics_start_time: usize,
    input_inertia: usize,
    output_inertia: usize,
    max_speed: usize,
    max_internal_steps: usize,
    outputs: Vec<(usize, OutputId)>,
    /// The outputs a step checks against their ranges, with the bounds (infinite where
    /// unbounded): every output but the film outputs (`OutputId::is_film`).
    checked_outputs: Vec<(usize, f64, f64)>,
    /// Per variable: a film output (computed when read).
    film_outputs: Vec<bool>,
    gearbox_fields: Vec<(usize, FieldPath)>,
    /// List fields written element by element: (slot, path, index).
    gearbox_list_items: Vec<(usize, (FieldPath, usize))>,
}

pub struct Slave {
    pub desc: Description,
    gearbox_toml: String,
    slots: Slots,
    /// Current value of every variable, indexed like the table (outputs once computed).
    values: Vec<f64>,
    outputs_fresh: bool,
    /// The film outputs (`OutputId::is_film`) are computed when read, not at every step: a
    /// film solve per bearing is the costliest output and most masters never read them.
    /// `Some(from_last_good)`: they are due, from the simulator's state or the last good step.
    films_due: Option<bool>,
    run: Option<Run>,
    /// The run was built in initialization mode and is rebuilt if a value changes.
    provisional: bool,
    /// fmi2SetupExperiment's start time, as fmi2ExitInitializationMode passes it.
    start_time: f64,
    stats: Statistics,
    /// Input derivatives set by fmi2SetRealInputDerivatives for the next step (cleared by it).
    input_rates: [f64; 2],
}

/// (slot, what `pick` takes from its role) for every variable whose role it takes.
fn slots_of<T>(t: &Table, pick: impl Fn(Role) -> Option<T>) -> Vec<(usize, T)> {
    t.variables
        .iter()
        .enumerate()
        .filter_map(|(i, v)| pick(v.role).map(|x| (i, x)))
        .collect()
}

impl Slave {
    pub fn new(desc: Description, gearbox_toml: String) -> Slave {
        let t = &desc.table;
        let find = |role| t.index_of(role);
        let slots = Slots {
            input_torque: find(Role::Input(InputId::InputTorque)),
            load_torque: find(Role::Input(InputId::LoadTorque)),
            planet_bearing_model: find(Role::Control(Control::PlanetBearingModel)),
            losses: find(Role::Control(Control::Losses)),
            mesh_model: find(Role::Control(Control::MeshModel)),
            steps_per_period: find(Role::Control(Control::StepsPerPeriod)),
            rho_inf: find(Role::Control(Control::RhoInf)),
            initial_speed: find(Role::Control(Control::InitialSpeed)),
            speed_mode: find(Role::Control(Control::SpeedMode)),
            statistics_start_time: find(Role::Control(Control::StatisticsStartTime)),
            input_inertia: find(Role::Control(Control::InputInertia)),
            output_inertia: find(Role::Control(Control::OutputInertia)),
            max_speed: find(Role::Control(Control::MaxSpeed)),
            max_internal_steps: find(Role::Control(Control::MaxInternalSteps)),
            outputs: slots_of(t, |role| match role {
                Role::Output(o) => Some(o),
                _ => None,
            }),
            checked_outputs: slots_of(t, |role| match role {
                Role::Output(o) if !o.is_film() => Some(()),
                _ => None,
            })
            .into_iter()
            .map(|(i, ())| {
                let bound = |b: &Bound, open: f64| match b {
                    Bound::Unbounded => open,
                    Bound::Inclusive(v) => *v,
                };
                let v = &t.variables[i];
                (
                    i,
                    bound(&v.min, f64::NEG_INFINITY),
                    bound(&v.max, f64::INFINITY),
                )
            })
            .collect(),
            film_outputs: t
                .variables
                .iter()
                .map(|v| matches!(v.role, Role::Output(o) if o.is_film()))
                .collect(),
            gearbox_fields: slots_of(t, |role| match role {
                Role::GearboxField(p) => Some(p),
                _ => None,
            }),
            gearbox_list_items: slots_of(t, |role| match role {
                Role::GearboxListItem(p, k) => Some((p, k)),
                _ => None,
            }),
        };
        let values = t.start_values();
        let stats = Statistics::new(t.meshes.len(), values[slots.statistics_start_time]);
        Slave {
            desc,
            gearbox_toml,
            slots,
            values,
            outputs_fresh: false,
            films_due: None,
            run: None,
            provisional: false,
            start_time: 0.0,
            stats,
            input_rates: [0.0; 2],
        }
    }

    /// The FMU's current time.
    pub fn time(&self) -> f64 {
        match &self.run {
            Some(r) if !self.provisional => r.time_offset + r.stepper.sim().time(),
            _ => self.start_time,
        }
    }

    fn variable(&self, vr: u32, ty: VarType) -> Result<(usize, &Variable), SlaveError> {
        variable_of(&self.desc.table.variables, vr, ty).map(|v| (vr as usize, v))
    }

    /// Applies a checked batch of values (`before_run`: before fmi2ExitInitializationMode).
    pub fn set(&mut self, vrs: &[u32], values: &[f64], before_run: bool) {
        for (&vr, &value) in vrs.iter().zip(values) {
            let i = vr as usize;
            if value.to_bits() == self.values[i].to_bits() {
                continue;
            }
            self.values[i] = value;
            if i == self.slots.statistics_start_time {
                let now = if before_run {
                    value
                } else {
                    value.max(self.time())
                };
                self.stats = Statistics::new(self.desc.table.meshes.len(), now);
            }
            if before_run && self.provisional {
                self.run = None;
                self.provisional = false;
            }
            self.outputs_fresh = false;
        }
    }

    /// fmi2SetRealInputDerivatives: first derivatives of the torque inputs for the next
    /// communication step (the torque then changes linearly inside it); nothing is applied if
    /// one entry is refused.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), SlaveError> {
        let mut rates = self.input_rates;
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let (i, v) = self.variable(vr, VarType::Real)?;
            let slot = if i == self.slots.input_torque {
                0
            } else if i == self.slots.load_torque {
                1
            } else {
                return Err(SlaveError::Rejected(format!(
                    "{} (value reference {vr}) is not an input: derivatives can be set for input_torque \
                     and load_torque only",
                    v.name
                )));
            };
            if order != 1 {
                return Err(SlaveError::Rejected(format!(
                    "order = {order} for {} is outside the allowed range: 1 (this FMU interpolates inputs \
                     to first order)",
                    v.name
                )));
            }
            if !value.is_finite() {
                return Err(SlaveError::Rejected(format!(
                    "the derivative of {} = {} [N.m/s] is outside the allowed range: a finite value; \
                     the value was not applied",
                    v.name,
                    number(value)
                )));
            }
            rates[slot] = value;
        }
        self.input_rates = rates;
        Ok(())
    }

    /// Reads a checked batch of values (computing the outputs first if needed).
    pub fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), SlaveError> {
        if vrs
            .iter()
            .any(|&vr| self.desc.table.variables[vr as usize].is_output())
        {
            self.ensure_outputs()?;
            if self.films_due.is_some() && vrs.iter().any(|&vr| self.is_film_slot(vr as usize)) {
                self.fill_film_outputs()?;
            }
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values[vr as usize];
        }
        Ok(())
    }

    fn ensure_outputs(&mut self) -> Result<(), SlaveError> {
        if self.outputs_fresh {
            return Ok(());
        }
        if self.run.is_none() {
            // Initialization mode: the outputs are those of the static start.
            self.run = Some(self.build_run()?);
            self.provisional = true;
        }
        self.compute_outputs(false);
        Ok(())
    }

    /// Gearbox, configuration and integrator settings from the current parameter values.
    fn configure(&self, values: &[f64]) -> Result<(Gearbox, ModelConfig, Settings), SlaveError> {
        let mut assignments: Vec<(FieldPath, FieldValue)> = self
            .slots
            .gearbox_fields
            .iter()
            .map(|&(i, path)| (path, FieldValue::Real(values[i])))
            .collect();
        // Each list whole, its elements in index order.
        let mut lists: Vec<(FieldPath, Vec<(usize, f64)>)> = Vec::new();
        for &(i, (path, k)) in &self.slots.gearbox_list_items {
            match lists.iter_mut().find(|(p, _)| *p == path) {
                Some((_, items)) => items.push((k, values[i])),
                None => lists.push((path, vec![(k, values[i])])),
            }
        }
        for (path, mut items) in lists {
            items.sort_by_key(|(k, _)| *k);
            let mut list: Vec<f64> = items.iter().map(|(_, v)| *v).collect();
            // A mesh backlash of 0 is the stage's: left out where every mesh of the list is.
            if let Some(stage) = mesh_backlash_stage(path) {
                if list.iter().all(|v| *v == 0.0) {
                    continue;
                }
                let stage_path =
                    [&Gearbox::PATHS.differential, &Gearbox::PATHS.encased][stage.index()].backlash;
                let stage_value = self
                    .slots
                    .gearbox_fields
                    .iter()
                    .find(|(_, p)| *p == stage_path)
                    .map(|&(i, _)| values[i]);
                if let Some(b) = stage_value {
                    for v in list.iter_mut().filter(|v| **v == 0.0) {
                        *v = b;
                    }
                }
            }
            assignments.push((path, FieldValue::Reals(list)));
        }
        let gearbox = Gearbox::from_toml_str(&self.gearbox_toml, &[])
            .and_then(|mut gearbox| gearbox.set_fields(&assignments).map(|()| gearbox))
            .map_err(|e| {
                SlaveError::Rejected(format!("the parameters do not give a valid gearbox: {e}"))
            })?;
        let config = ModelConfig {
            planet_support: if values[self.slots.planet_bearing_model] == 0.0 {
                PlanetSupport::Journal
            } else {
                PlanetSupport::Spring
            },
            carrier_support: CarrierSupport::Journal,
            gyroscopic: gearbox.model.gyroscopic,
            input_inertia: values[self.slots.input_inertia],
            output_inertia: values[self.slots.output_inertia],
            losses: values[self.slots.losses] != 0.0,
        };
        let speed_mode = if values[self.slots.speed_mode] == 0.0 {
            SpeedMode::Prescribed
        } else {
            SpeedMode::Free
        };
        let settings = Settings {
            steps_per_period: values[self.slots.steps_per_period] as usize,
            rho_inf: values[self.slots.rho_inf],
            speed_mode,
            mesh_model: if values[self.slots.mesh_model] == 0.0 {
                MeshModel::Resolved
            } else {
                MeshModel::Averaged
            },
            // The overspeed limit guards the free speed only.
            max_input_speed: match speed_mode {
                SpeedMode::Free => values[self.slots.max_speed],
                SpeedMode::Prescribed => f64::INFINITY,
            },
            max_steps: values[self.slots.max_internal_steps] as u64,
            ..Settings::default()
        };
        if speed_mode == SpeedMode::Free
            && values[self.slots.initial_speed].abs() > values[self.slots.max_speed]
        {
            return Err(SlaveError::Rejected(format!(
                "initial_speed = {} rad/s is outside the allowed range: |initial_speed| <= max_speed = {} rad/s",
                number(values[self.slots.initial_speed]),
                number(values[self.slots.max_speed])
            )));
        }
        Ok((gearbox, config, settings))
    }

    fn finish_run(
        &self,
        gearbox: Gearbox,
        sim: Simulator,
        time_offset: f64,
    ) -> Result<Run, SlaveError> {
        let sys: &System = sim.system();
        let names: Vec<&str> = sys.meshes.iter().map(|m| m.name.as_str()).collect();
        if names
            != self
                .desc
                .table
                .meshes
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
        {
            return Err(SlaveError::Failed(
                "the assembled meshes differ from the variable table (internal error)".into(),
            ));
        }
        let mesh_stage = sys.meshes.iter().map(|m| m.stage.index()).collect();
        let groups = GROUPS.map(|(stage, kind)| sys.mesh_group(stage, kind));
        let (fs1, fs2) =
            kinematics::static_mesh_forces(&gearbox, &sys.geometry[0], &sys.geometry[1], 1.0);
        let angle_origin = shaft_angles(sim.system(), &View::of(&sim));
        let stepper = Stepper::new(sim);
        Ok(Run {
            time_offset,
            mesh_stage,
            groups,
            static_force_per_torque: [fs1, fs2],
            stepper,
            angle_origin,
            envelope: EnvelopeCache::default(),
            envelope_missing_reported: false,
            start_warning: None,
        })
    }

    /// The simulator at the start: static solution at `initial_speed` and the current torques.
    fn build_run(&self) -> Result<Run, SlaveError> {
        let (gearbox, config, settings) = self.configure(&self.values)?;
        let op = OperatingPoint {
            input_speed: self.values[self.slots.initial_speed],
            input_torque: self.values[self.slots.input_torque],
            load_torque: self.values[self.slots.load_torque],
        };
        let rejected =
            |e: SimError| SlaveError::Rejected(format!("cannot start the simulation: {e}"));
        let first = Simulator::new(&gearbox, &config, settings, &op).map_err(rejected)?;
        // Restart through `from_state` so that the live simulator and one restored from an FMU
        // state are assembled at the same operating point (the rigid-body speed times the
        // ratio): stepping on from a restored state is then bit-identical.
        let sim =
            Simulator::from_state(&gearbox, &config, settings, first.state()).map_err(rejected)?;
        self.finish_run(gearbox, sim, self.start_time)
    }

    /// fmi2ExitInitializationMode: commits the run, which starts at `start_time`.
    pub fn start(&mut self, start_time: f64) -> Result<(), SlaveError> {
        self.start_time = start_time;
        match &mut self.run {
            // The outputs read in initialization mode came from this run: it goes on.
            Some(run) if self.provisional => run.time_offset = start_time,
            _ => self.run = Some(self.build_run()?),
        }
        self.provisional = false;
        self.stats = Statistics::new(
            self.desc.table.meshes.len(),
            self.values[self.slots.statistics_start_time],
        );
        self.outputs_fresh = false;
        // The averaged model's first envelope is part of the initialization, not of the first
        // step (its warning, if any, comes with that step).
        let (input_torque, load_torque) = (
            self.values[self.slots.input_torque],
            self.values[self.slots.load_torque],
        );
        if let Some(run) = self.run.as_mut() {
            run.start_warning = refresh_envelope(run, input_torque, load_torque, start_time);
        }
        Ok(())
    }

    /// One communication step from the master's time `t` (the instance has checked it against
    /// `time()`). Ok(Some(text)): done with a warning. A refused step (`SlaveError::Rejected`)
    /// changes nothing: time, inputs, their derivatives, statistics.
    pub fn step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError> {
        let mismatch = t - self.time();
        let mut warning = None;
        let (input_torque, load_torque) = (
            self.values[self.slots.input_torque],
            self.values[self.slots.load_torque],
        );
        // Input derivatives apply to this step only (kept if the step is refused).
        let [input_rate, load_rate] = self.input_rates;
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| SlaveError::Failed("no simulation (internal error)".into()))?;
        // Refused before anything changes when the step needs more internal steps than allowed.
        if let Err(e) = run.stepper.sim().check_duration(h) {
            return Err(SlaveError::Rejected(format!(
                "{e} (max_internal_steps = {}): use a shorter communication step or raise \
                 max_internal_steps (each internal step costs a few microseconds)",
                self.values[self.slots.max_internal_steps]
            )));
        }
        run.stepper
            .sim_mut()
            .set_torque_ramps(input_torque, load_torque, input_rate, load_rate)
            .map_err(|e| SlaveError::Rejected(e.to_string()))?;
        self.input_rates = [0.0; 2];
        // Continue from the master's time (within the tolerance).
        run.time_offset += mismatch;
        let min_deviation_torque =
            DEVIATION_MIN_LOAD * rated_input_torque(run.stepper.sim().gearbox());
        let averaged = run.stepper.sim().settings().mesh_model == MeshModel::Averaged;
        if let Some(w) = refresh_envelope(run, input_torque, load_torque, t) {
            warning = Some(w);
        }
        if let Some(w) = run.start_warning.take() {
            warning = Some(w);
        }
        if averaged {
            // The steady state's swings towards zero: a mean force closer to zero than that
            // makes the averaged model run resolved. Not in a resolved stretch (its envelope is
            // of the point before it; the stretch's own dynamics decide when it ends).
            let below: Vec<f64> = match run.envelope.current() {
                Some(env) if !run.stepper.sim().resolving() => env.excursions_towards_zero(),
                _ => Vec::new(),
            };
            run.stepper.sim_mut().set_dynamic_excursions(&below);
        }
        let Run {
            time_offset,
            mesh_stage,
            static_force_per_torque: per_torque,
            stepper,
            envelope,
            ..
        } = run;
        let dynamic = envelope.current().filter(|_| averaged);
        let offset = *time_offset;
        let stats = &mut self.stats;
        let mut previous = stepper.sim().time();
        let result = stepper.step(h, dynamic.map(|env| env.meshes.as_slice()), |view| {
            let fs = per_torque.map(|k| k * view.input_torque);
            let deviation_fs = if view.input_torque.abs() < min_deviation_torque {
                [0.0, 0.0]
            } else {
                fs
            };
            stats.add(
                offset + view.time,
                view.time - previous,
                view.mesh_forces,
                mesh_stage,
                deviation_fs,
            );
            if let Some(env) = dynamic.filter(|_| !view.resolved) {
                stats.add_dynamic(
                    offset + view.time,
                    view.time - previous,
                    &env.meshes,
                    mesh_stage,
                    deviation_fs,
                );
            }
            previous = view.time;
        });
        let last_good = &stepper.last_good;
        match result {
            Ok(()) => {
                self.compute_outputs(false);
                if let Some(e) = self.output_outside_range() {
                    return Err(SlaveError::Diverged {
                        why: format!(
                            "the output {} = {} is not finite or outside its range {} after the step from t = {} s \
                             (the inputs are beyond the model's range); the step failed",
                            e.name,
                            number(e.value),
                            e.range,
                            number(t)
                        ),
                        last_good: None,
                    });
                }
                Ok(warning)
            }
            Err(SimError::Diverged { time }) => {
                let good = offset + last_good.time;
                self.compute_outputs(true);
                Err(SlaveError::diverged(
                    good,
                    format!(
                        "the response diverged at t = {} s (a mesh deflection beyond 10 mm or not finite: parametric \
                     instability, an unstable operating point or inputs beyond the model's range); the last good \
                     internal step ended at t = {} s and the outputs hold its values",
                        number(offset + time),
                        number(good)
                    ),
                ))
            }
            Err(SimError::StepLimit { time, speed, .. }) => {
                let good = offset + last_good.time;
                self.compute_outputs(true);
                Err(SlaveError::diverged(
                    good,
                    format!(
                        "at t = {} s (carrier speed {} rad/s) a re-assembly left the step needing more than \
                     max_internal_steps = {} internal steps: in free speed mode most likely a runaway (the \
                     torques far from balanced), else a step close to the cap (use shorter communication steps \
                     or raise max_internal_steps); the last good internal step ended at t = {} s",
                        number(offset + time),
                        number(speed),
                        self.values[self.slots.max_internal_steps],
                        number(good)
                    ),
                ))
            }
            Err(SimError::Overspeed { time, speed, limit }) => {
                let good = offset + last_good.time;
                self.compute_outputs(true);
                Err(SlaveError::diverged(
                    good,
                    format!(
                        "free speed mode: the input speed reached {} rad/s at t = {} s, beyond max_speed = {} \
                     rad/s (a runaway: the torques are far from balanced); the last good internal step ended at \
                     t = {} s and the outputs hold its values",
                        number(speed),
                        number(offset + time),
                        number(limit),
                        number(good)
                    ),
                ))
            }
            // Checked before the step (check_duration): not reached in practice. The outputs
            // (the film outputs, computed when read, too) are those of the last good step.
            Err(e) if e.is_rejected_input() => {
                self.compute_outputs(true);
                Err(SlaveError::Rejected(format!(
                    "{e} (max_internal_steps = {}): use a shorter communication step or raise max_internal_steps",
                    self.values[self.slots.max_internal_steps]
                )))
            }
            Err(e) => {
                self.compute_outputs(true);
                Err(SlaveError::Failed(format!(
                    "the step from t = {} s failed: {e}",
                    number(t)
                )))
            }
        }
    }
}

impl Model for Slave {
    fn guid(&self) -> &str {
        &self.desc.guid
    }

    fn variables(&self) -> &dyn VariableTable {
        &self.desc.table.variables
    }

    fn time(&self) -> f64 {
        Slave::time(self)
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), SlaveError> {
        Slave::get(self, vrs, out)
    }

    fn set(&mut self, vrs: &[u32], values: &[f64], before_run: bool) -> Result<(), SlaveError> {
        Slave::set(self, vrs, values, before_run);
        Ok(())
    }

    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), SlaveError> {
        Slave::set_input_derivatives(self, vrs, orders, values)
    }

    fn start(&mut self, start_time: f64) -> Result<(), SlaveError> {
        Slave::start(self, start_time)
    }

    fn step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError> {
        Slave::step(self, t, h)
    }

    fn snapshot(&self) -> Vec<u8> {
        postcard::to_stdvec(&Slave::snapshot(self)).expect("postcard encodes plain data")
    }

    fn restore(&mut self, bytes: &[u8]) -> Result<(), SlaveError> {
        let s: Snapshot = postcard::from_bytes(bytes)
            .map_err(|e| SlaveError::Rejected(format!("the FMU state cannot be decoded ({e})")))?;
        Slave::restore(self, &s)
    }

    fn layout(&self) -> u64 {
        layout_of::<Snapshot>()
    }
}

/// The averaged model's steady-state envelope at the present speed and the torques (refreshed
/// by its rule, `EnvelopeCache::refresh`); the warning to give where there is none. A resolved
/// stretch of the averaged model carries the mesh dynamics itself: no envelope then (and none
/// is looked for where the linear state fails).
fn refresh_envelope(run: &mut Run, input_torque: f64, load_torque: f64, t: f64) -> Option<String> {
    let sim = run.stepper.sim();
    if sim.settings().mesh_model != MeshModel::Averaged || sim.resolving() {
        return None;
    }
    let op = OperatingPoint {
        input_speed: sim.carrier_speed() * sim.system().ratios.overall,
        input_torque,
        load_torque,
    };
    let rated_torque = rated_input_torque(sim.gearbox());
    let rated = Rated {
        input_speed: rated_input_speed(sim.gearbox()),
        input_torque: rated_torque,
        load_torque: sim.system().ratios.overall * rated_torque,
    };
    let failed = run
        .envelope
        .refresh(sim.gearbox(), sim.config(), &op, sim.time(), rated);
    if run.envelope.current().is_some() {
        run.envelope_missing_reported = false;
    }
    let e = failed.filter(|_| !run.envelope_missing_reported)?;
    run.envelope_missing_reported = true;
    Some(format!(
        "mesh_model = 1 (averaged): no harmonic-balance steady state at t = {} s (input \
         speed {} rad/s, input torque {} N·m: {e}); the mesh-force envelopes and RMS values \
         carry no mesh dynamics until there is one (reported again after the next loss)",
        number(t),
        number(op.input_speed),
        number(input_torque)
    ))
}

/// The stage whose per-mesh backlash list `path` is, if it is one.
fn mesh_backlash_stage(path: FieldPath) -> Option<StageId> {
    use crate::model::MeshKind;
    StageId::ALL.into_iter().find(|&stage| {
        [MeshKind::External, MeshKind::Internal]
            .iter()
            .any(|&kind| super::rows::mesh_backlash_path(stage, kind) == path)
    })
}
