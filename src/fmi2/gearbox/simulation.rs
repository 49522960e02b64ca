//! The FMU's model side: variable values, the `Simulator` it drives, the outputs computed from
//! the integrator state, the running statistics and the snapshot behind FMU states. Nothing
//! here knows the FMI state machine or C; `core::instance` calls it after the call-sequence
//! check.

#![forbid(unsafe_code)]

use super::description::Description;
use super::variables::{
    Control, InputId, OutputId, Role, Table, Variable, rated_input_speed, rated_input_torque,
};
pub use crate::fmi2::core::model::SlaveError;
use crate::fmi2::core::model::{
    Model, check_communication_point, check_experiment, check_values, layout_of, variable_of,
};
use crate::fmi2::core::variable::{RangeError, VarType};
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

/// Input torque below this fraction of the rated torque is left out of the running deviation.
const DEVIATION_MIN_LOAD: f64 = 1e-3;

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
    fn new(meshes: usize, start: f64) -> Statistics {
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
    fn add(&mut self, t: f64, w: f64, forces: &[f64], stage: &[usize], fs: [f64; 2]) {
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
    fn add_dynamic(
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
    /// torque at least 1e-3 of the rated); 0 before any.
    fn load_sharing_factor(&self, sys: &System, stage: StageId) -> f64 {
        if self.deviation_weight > 0.0 {
            let means: Vec<f64> = self.sum.iter().map(|m| m / self.deviation_weight).collect();
            sys.load_sharing(&means, stage)
        } else {
            0.0
        }
    }

    fn rms(&self, j: usize) -> f64 {
        if self.weight > 0.0 {
            (self.sum_sq[j] / self.weight).sqrt()
        } else {
            0.0
        }
    }
}

/// A borrowed integrator state the outputs are computed from.
struct View<'a> {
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
    fn of(sim: &Simulator) -> View<'_> {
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

    fn of_last_good(lg: &LastGood) -> View<'_> {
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

/// A running simulation (after fmi2ExitInitializationMode, or provisional in
/// initialization mode so that outputs can be read there).
struct Run {
    /// FMU time = time_offset + simulator time.
    time_offset: f64,
    /// Stage index (0 differential, 1 encased) of every mesh.
    mesh_stage: Vec<usize>,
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
}

/// Positions in the table of the variables the model side reads.
#[derive(Debug, Clone)]
struct Slots {
    input_torque: usize,
    load_torque: usize,
    planet_bearing_model: usize,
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
    gearbox_fields: Vec<(usize, FieldPath)>,
    /// List fields written element by element: (slot, path, index).
    gearbox_list_items: Vec<(usize, (FieldPath, usize))>,
}

/// What an FMU state holds of the model side.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, postcard_schema::Schema)]
pub struct Snapshot {
    pub values: Vec<f64>,
    pub outputs_fresh: bool,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Integrator state, time offset, last step record and angle origin of a committed run
    /// (none before initialization).
    pub run: Option<(State, f64, StepRecord, [f64; 2])>,
    /// Input derivatives for the next step: d(input_torque)/dt, d(load_torque)/dt [N·m/s].
    pub input_rates: [f64; 2],
    pub stats: Statistics,
    pub last_successful_time: f64,
    /// Averaged mesh model: the operating point of the envelope in use (input speed, input and
    /// load torque) and whether its absence has been reported.
    pub envelope: Option<([f64; 3], bool)>,
}

pub struct Slave {
    pub desc: Description,
    gearbox_toml: String,
    slots: Slots,
    /// Current value of every variable, indexed like the table (outputs once computed).
    values: Vec<f64>,
    outputs_fresh: bool,
    run: Option<Run>,
    /// The run was built in initialization mode and is rebuilt if a value changes.
    provisional: bool,
    start_time: f64,
    stop_time: Option<f64>,
    stats: Statistics,
    last_successful_time: f64,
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
            run: None,
            provisional: false,
            start_time: 0.0,
            stop_time: None,
            stats,
            last_successful_time: 0.0,
            input_rates: [0.0; 2],
        }
    }

    /// Back to the start values and time (fmi2Reset).
    pub fn reset(&mut self) {
        let desc = self.desc.clone();
        let toml = std::mem::take(&mut self.gearbox_toml);
        *self = Slave::new(desc, toml);
    }

    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), SlaveError> {
        check_experiment(start_time, stop_time)?;
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.last_successful_time = start_time;
        Ok(())
    }

    /// The FMU's current time.
    pub fn time(&self) -> f64 {
        match &self.run {
            Some(r) if !self.provisional => r.time_offset + r.stepper.sim().time(),
            _ => self.start_time,
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    fn variable(&self, vr: u32, ty: VarType) -> Result<(usize, &Variable), SlaveError> {
        variable_of(&self.desc.table.variables, vr, ty).map(|v| (vr as usize, v))
    }

    /// Checks and applies a batch of values; nothing is applied if one is refused.
    /// `before_run`: fixed parameters may still be set; `state`: for the message.
    pub fn set(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        ty: VarType,
        before_run: bool,
        state: &str,
    ) -> Result<(), SlaveError> {
        check_values(
            &self.desc.table.variables,
            vrs,
            values,
            ty,
            before_run,
            state,
        )?;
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
        Ok(())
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

    /// Reads a batch of values (computing the outputs first if needed).
    pub fn get(&mut self, vrs: &[u32], out: &mut [f64], ty: VarType) -> Result<(), SlaveError> {
        for &vr in vrs {
            self.variable(vr, ty)?;
        }
        if vrs
            .iter()
            .any(|&vr| self.desc.table.variables[vr as usize].is_output())
        {
            self.ensure_outputs()?;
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
            let list = items.iter().map(|(_, v)| *v).collect();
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
        let (fs1, fs2) =
            kinematics::static_mesh_forces(&gearbox, &sys.geometry[0], &sys.geometry[1], 1.0);
        let angle_origin = shaft_angles(sim.system(), &View::of(&sim));
        let stepper = Stepper::new(sim);
        Ok(Run {
            time_offset,
            mesh_stage,
            static_force_per_torque: [fs1, fs2],
            stepper,
            angle_origin,
            envelope: EnvelopeCache::default(),
            envelope_missing_reported: false,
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

    /// fmi2ExitInitializationMode: commits the run.
    pub fn start(&mut self) -> Result<(), SlaveError> {
        if self.run.is_none() || !self.provisional {
            self.run = Some(self.build_run()?);
        }
        self.provisional = false;
        self.stats = Statistics::new(
            self.desc.table.meshes.len(),
            self.values[self.slots.statistics_start_time],
        );
        self.last_successful_time = self.time();
        self.outputs_fresh = false;
        Ok(())
    }

    /// One communication step. Ok(Some(text)): done with a warning. A refused step
    /// (`SlaveError::Rejected`) changes nothing: time, inputs, their derivatives, statistics.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError> {
        let now = self.time();
        let mismatch = t - now;
        let mut warning = check_communication_point(t, h, now, self.stop_time)?;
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
        if averaged {
            let op = OperatingPoint {
                input_speed: run.stepper.sim().carrier_speed()
                    * run.stepper.sim().system().ratios.overall,
                input_torque,
                load_torque,
            };
            let rated = Rated {
                input_speed: rated_input_speed(run.stepper.sim().gearbox()),
                input_torque: rated_input_torque(run.stepper.sim().gearbox()),
            };
            let failed = run.envelope.refresh(
                run.stepper.sim().gearbox(),
                run.stepper.sim().config(),
                &op,
                rated,
            );
            if run.envelope.current().is_some() {
                run.envelope_missing_reported = false;
            }
            if let Some(e) = failed
                && !run.envelope_missing_reported
            {
                run.envelope_missing_reported = true;
                let previous = warning.take().map(|w| format!("{w}; ")).unwrap_or_default();
                warning = Some(format!(
                    "{previous}mesh_model = 1 (averaged): no harmonic-balance steady state at t = {} s (input \
                         speed {} rad/s, input torque {} N·m: {e}); the mesh-force envelopes and RMS values \
                         carry no mesh dynamics until there is one (reported again after the next loss)",
                    number(t),
                    number(op.input_speed),
                    number(input_torque)
                ));
            }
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
            if let Some(env) = dynamic {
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
                    return Err(SlaveError::Diverged(format!(
                        "the output {} = {} is not finite or outside its range {} after the step from t = {} s \
                         (the inputs are beyond the model's range); the step failed",
                        e.name,
                        number(e.value),
                        e.range,
                        number(t)
                    )));
                }
                self.last_successful_time = self.time();
                Ok(warning)
            }
            Err(SimError::Diverged { time }) => {
                let good = offset + last_good.time;
                self.last_successful_time = good;
                self.compute_outputs(true);
                Err(SlaveError::Diverged(format!(
                    "the response diverged at t = {} s (a mesh deflection beyond 10 mm or not finite: parametric \
                     instability, an unstable operating point or inputs beyond the model's range); the last good \
                     internal step ended at t = {} s and the outputs hold its values",
                    number(offset + time),
                    number(good)
                )))
            }
            Err(SimError::StepLimit { time, speed, .. }) => {
                let good = offset + last_good.time;
                self.last_successful_time = good;
                self.compute_outputs(true);
                Err(SlaveError::Diverged(format!(
                    "at t = {} s (carrier speed {} rad/s) a re-assembly left the step needing more than \
                     max_internal_steps = {} internal steps: in free speed mode most likely a runaway (the \
                     torques far from balanced), else a step close to the cap (use shorter communication steps \
                     or raise max_internal_steps); the last good internal step ended at t = {} s",
                    number(offset + time),
                    number(speed),
                    self.values[self.slots.max_internal_steps],
                    number(good)
                )))
            }
            Err(SimError::Overspeed { time, speed, limit }) => {
                let good = offset + last_good.time;
                self.last_successful_time = good;
                self.compute_outputs(true);
                Err(SlaveError::Diverged(format!(
                    "free speed mode: the input speed reached {} rad/s at t = {} s, beyond max_speed = {} \
                     rad/s (a runaway: the torques are far from balanced); the last good internal step ended at \
                     t = {} s and the outputs hold its values",
                    number(speed),
                    number(offset + time),
                    number(limit),
                    number(good)
                )))
            }
            // Checked before the step (check_duration): not reached in practice.
            Err(e) if e.is_rejected_input() => Err(SlaveError::Rejected(format!(
                "{e} (max_internal_steps = {}): use a shorter communication step or raise max_internal_steps",
                self.values[self.slots.max_internal_steps]
            ))),
            Err(e) => Err(SlaveError::Failed(format!(
                "the step from t = {} s failed: {e}",
                number(t)
            ))),
        }
    }

    /// The first output that is NaN, infinite or outside its declared range, if any (an
    /// output's range is what the FMU promises the variable it feeds).
    fn output_outside_range(&self) -> Option<RangeError> {
        self.slots
            .outputs
            .iter()
            .find_map(|(i, _)| self.desc.table.variables[*i].check(self.values[*i]).err())
    }

    /// Fills every output from the simulator (or from the last good step).
    fn compute_outputs(&mut self, from_last_good: bool) {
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
        // The film of each planet bearing at its instantaneous force, once per refresh (two kinds
        // of output read it).
        let films: Vec<Option<crate::model::film::FilmData>> = (0..sys.planet_bearings.len())
            .map(|b| {
                let [fr, ft] = bearing_force(sys, &view, b);
                crate::model::film::instantaneous_film(
                    run.stepper.sim().gearbox(),
                    sys,
                    b,
                    fr.hypot(ft),
                )
                .map(|(_, f)| f)
            })
            .collect();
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
                OutputId::LoadSharing(k) => sys.load_sharing(view.forces, StageId::ALL[k]),
                OutputId::LoadSharingFactor(k) => {
                    self.stats.load_sharing_factor(sys, StageId::ALL[k])
                }
                OutputId::DynamicDeviation(g) => deviation(&self.stats, sys, g),
                OutputId::MeshForce(j) => view.forces[j],
                OutputId::Dte(j) => sys.transmission_error(j, view.deflections[j]),
                OutputId::BearingRadial(b) => bearing_force(sys, &view, b)[0],
                OutputId::BearingTangential(b) => bearing_force(sys, &view, b)[1],
                OutputId::MeshForceRms(j) => self.stats.rms(j),
                OutputId::MeshForceMax(j) => run.stepper.record.force_max[j],
                OutputId::MeshForceMin(j) => run.stepper.record.force_min[j],
                OutputId::BearingMinFilm(b) => films[b].map_or(0.0, |f| f.min_film_thickness),
                // + 0.0: an empty sum is −0.0.
                OutputId::BearingFrictionPowerTotal => {
                    let carrier = crate::model::film::carrier_film(
                        run.stepper.sim().gearbox(),
                        sys,
                        crate::model::film::carrier_force(sys, view.d, view.v),
                    );
                    films
                        .iter()
                        .flatten()
                        .chain(carrier.as_ref().map(|c| &c.film))
                        .map(|f| f.friction_power)
                        .sum::<f64>()
                        + 0.0
                }
            };
        }
        self.outputs_fresh = true;
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            values: self.values.clone(),
            outputs_fresh: self.outputs_fresh,
            start_time: self.start_time,
            stop_time: self.stop_time,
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
            last_successful_time: self.last_successful_time,
            envelope: self
                .run
                .as_ref()
                .filter(|_| !self.provisional)
                .and_then(|r| {
                    r.envelope.attempted().map(|p| {
                        (
                            [p.input_speed, p.input_torque, p.load_torque],
                            r.envelope_missing_reported,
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
        let mut numbers: Vec<f64> = vec![
            s.start_time,
            s.last_successful_time,
            stats.start,
            stats.weight,
            stats.deviation_weight,
        ];
        numbers.extend(s.stop_time);
        numbers.extend(&s.input_rates);
        numbers.extend(&stats.sum_sq);
        numbers.extend(&stats.deviation_sq);
        numbers.extend(&stats.sum);
        numbers.extend(s.envelope.iter().flat_map(|(p, _)| *p));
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
                if let Some(([input_speed, input_torque, load_torque], reported)) = s.envelope {
                    let point = OperatingPoint {
                        input_speed,
                        input_torque,
                        load_torque,
                    };
                    run.envelope.restore(
                        run.stepper.sim().gearbox(),
                        run.stepper.sim().config(),
                        Some(point),
                    );
                    run.envelope_missing_reported = reported;
                }
                Some(run)
            }
        };
        self.values = s.values.clone();
        self.outputs_fresh = s.outputs_fresh;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.run = run;
        self.provisional = false;
        self.stats = s.stats.clone();
        self.last_successful_time = s.last_successful_time;
        self.input_rates = s.input_rates;
        Ok(())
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
fn shaft_angles(sys: &System, view: &View) -> [f64; 2] {
    let [a, b] = sys.shaft_angles(view.carrier_angle, view.d);
    [a - view.transfer_angles[0], b - view.transfer_angles[1]]
}

/// rms dynamic deviation of mesh group g (metrics.rs definition), 0 without samples:
/// sqrt(Σ_j Σ w ((F_j − F_s)/F_s)² / (n Σ w)) over the n meshes of the group.
fn deviation(s: &Statistics, sys: &System, g: usize) -> f64 {
    let (stage, kind) = GROUPS[g];
    if s.deviation_weight <= 0.0 {
        return 0.0;
    }
    let group = sys.mesh_group(stage, kind);
    let sum: f64 = group.iter().map(|&j| s.deviation_sq[j]).sum();
    (sum / (group.len() as f64 * s.deviation_weight)).sqrt()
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
        output_torque: sys.output_torque(view.d, view.v),
        input_power: input_torque * input_speed,
    }
}

impl Model for Slave {
    fn guid(&self) -> &str {
        &self.desc.guid
    }

    fn variable_name(&self, vr: u32) -> Option<&str> {
        self.desc.table.by_vr(vr).map(|v| v.name.as_str())
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), SlaveError> {
        Slave::setup_experiment(self, start, stop)
    }

    fn start(&mut self) -> Result<(), SlaveError> {
        Slave::start(self)
    }

    fn reset(&mut self) {
        Slave::reset(self)
    }

    fn last_successful_time(&self) -> f64 {
        Slave::last_successful_time(self)
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64], ty: VarType) -> Result<(), SlaveError> {
        Slave::get(self, vrs, out, ty)
    }

    fn set(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        ty: VarType,
        before_run: bool,
        state: &str,
    ) -> Result<(), SlaveError> {
        Slave::set(self, vrs, values, ty, before_run, state)
    }

    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), SlaveError> {
        Slave::set_input_derivatives(self, vrs, orders, values)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError> {
        Slave::do_step(self, t, h)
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
