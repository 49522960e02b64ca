//! The model side of a partner FMU: state, stepping, FMU states.

use super::Kind;
use super::describe::describe;
use super::table::{MAX_SHIP_SPEED, Variable, table};
use crate::fmi2::core::model::{Model, SlaveError, VariableTable, layout_of};
use crate::fmi2::core::variable::Causality;
use crate::numbers::number;
use crate::propulsion::engine::{EngineParams, EngineState, Gear};
use crate::propulsion::hull::HullParams;
use crate::propulsion::propeller::PropellerParams;
use crate::propulsion::wageningen::BSeries;
use serde::{Deserialize, Serialize};

/// What an FMU state holds of a partner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, postcard_schema::Schema)]
struct Snapshot {
    values: Vec<f64>,
    engine: EngineState,
    ship_speed: f64,
    time: f64,
    running: bool,
}

pub struct PartnerSlave {
    kind: Kind,
    vars: Vec<Variable>,
    guid: String,
    values: Vec<f64>,
    engine: EngineState,
    ship_speed: f64,
    time: f64,
    /// After fmi2ExitInitializationMode.
    running: bool,
}

/// The largest internal step of the engine and hull integration [s].
const MAX_SUBSTEP: f64 = 1e-3;

impl PartnerSlave {
    pub fn new(kind: Kind) -> PartnerSlave {
        let vars = table(kind);
        let guid = describe(kind).1;
        let values = vars.iter().map(|v| v.start.unwrap_or(0.0)).collect();
        let mut s = PartnerSlave {
            kind,
            vars,
            guid,
            values,
            engine: EngineState::default(),
            ship_speed: 0.0,
            time: 0.0,
            running: false,
        };
        s.initial_state();
        s.update_outputs();
        s
    }

    fn index(&self, name: &str) -> usize {
        self.vars
            .iter()
            .position(|v| v.name == name)
            .expect("the partner's own variable")
    }

    fn value(&self, name: &str) -> f64 {
        self.values[self.index(name)]
    }

    fn set_value(&mut self, name: &str, v: f64) {
        let i = self.index(name);
        self.values[i] = v;
    }

    /// The state at the start: the engine running steadily on a propeller law at the shaft
    /// speed if it turns (at rest otherwise), the hull at its initial speed.
    fn initial_state(&mut self) {
        match self.kind {
            Kind::Engine => {
                self.engine = self.engine_params().steady_start(
                    self.value("shaft_speed"),
                    self.value("speed_set_point"),
                    self.value("run") != 0.0,
                );
            }
            Kind::Hull => self.ship_speed = self.value("initial_ship_speed"),
            Kind::Propeller => {}
        }
    }

    fn engine_params(&self) -> EngineParams {
        EngineParams {
            rated_power: self.value("rated_power"),
            rated_speed: self.value("rated_speed"),
            gain: self.value("governor_gain"),
            integral_time: self.value("governor_integral_time"),
            rack_time_constant: self.value("rack_time_constant"),
            torque_limit: vec![
                (0.0, self.value("torque_limit_standstill")),
                (0.6, self.value("torque_limit_60")),
                (1.0, self.value("torque_limit_rated")),
            ],
            friction_torque: self.value("friction_torque"),
            starter_torque: self.value("starter_torque"),
            firing_speed: self.value("firing_speed"),
            reversing_speed: self.value("reversing_speed"),
            reversing_delay: self.value("reversing_delay"),
        }
    }

    fn propeller_params(&self) -> PropellerParams {
        PropellerParams {
            diameter: self.value("diameter"),
            series: BSeries {
                pitch_ratio: self.value("pitch_ratio"),
                blade_area_ratio: self.value("blade_area_ratio"),
                blades: self.value("blades"),
            },
            wake_fraction: self.value("wake_fraction"),
            thrust_deduction: self.value("thrust_deduction"),
            relative_rotative_efficiency: self.value("relative_rotative_efficiency"),
            water_density: self.value("water_density"),
            astern_thrust: self.value("astern_thrust"),
            astern_torque: self.value("astern_torque"),
        }
    }

    fn hull_params(&self) -> HullParams {
        HullParams {
            mass: self.value("mass"),
            added_mass_fraction: self.value("added_mass_fraction"),
            design_speed: self.value("design_speed"),
            design_resistance: self.value("design_resistance"),
        }
    }

    /// Outputs from the state and the current inputs (the propeller is algebraic: its outputs
    /// follow the inputs at once).
    fn update_outputs(&mut self) {
        match self.kind {
            Kind::Engine => {
                let p = self.engine_params();
                let omega = self.value("shaft_speed");
                let (t, gear) = (self.engine.torque, self.engine.gear);
                let braking = match gear {
                    Gear::Neutral => 0.0,
                    _ => p.braking_limit(gear.sense() * omega),
                };
                self.set_value("torque", t);
                self.set_value("power", t * omega);
                self.set_value("torque_limit", p.torque_limit(omega));
                self.set_value("braking_limit", braking);
                self.set_value("gear", gear.sense());
                self.set_value("governor_integral", self.engine.integral);
            }
            Kind::Propeller => {
                let f = self.propeller_params().forces(
                    self.value("shaft_speed"),
                    self.value("ship_speed"),
                    self.value("immersion"),
                );
                self.set_value("torque", f.torque);
                self.set_value("thrust", f.thrust);
                self.set_value("hull_thrust", f.hull_thrust);
                self.set_value("advance_ratio", f.advance_ratio);
                self.set_value("power", f.torque * self.value("shaft_speed"));
            }
            Kind::Hull => {
                let v = self.ship_speed;
                self.set_value("ship_speed", v);
                self.set_value("resistance", self.hull_params().resistance(v));
            }
        }
    }

    /// Why the outputs cannot be given, if one is not finite or outside its declared range
    /// (what the partner promises the input it feeds): the output, its range and the inputs
    /// of the operating point.
    fn outputs_outside_range(&self) -> Option<String> {
        let (v, value) = self
            .vars
            .iter()
            .zip(&self.values)
            .find(|(v, x)| v.is_output() && v.check(**x).is_err())?;
        let inputs: Vec<String> = self
            .vars
            .iter()
            .zip(&self.values)
            .filter(|(v, _)| v.causality == Causality::Input)
            .map(|(v, x)| format!("{} = {}", v.name, number(*x)))
            .collect();
        Some(format!(
            "{} = {}{} is not finite or outside its range {} at {}: the operating point is beyond the \
             model's range",
            v.name,
            number(*value),
            v.unit.map(|u| format!(" [{u}]")).unwrap_or_default(),
            v.range_text(),
            inputs.join(", ")
        ))
    }

    /// The cap on the internal steps of one fmi2DoStep of a partner that integrates.
    fn max_internal_steps(&self) -> f64 {
        self.value("max_internal_steps")
    }
}

impl Model for PartnerSlave {
    fn guid(&self) -> &str {
        &self.guid
    }

    fn variables(&self) -> &dyn VariableTable {
        &self.vars
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn start(&mut self, start_time: f64) -> Result<(), SlaveError> {
        self.initial_state();
        self.update_outputs();
        if let Some(why) = self.outputs_outside_range() {
            return Err(SlaveError::Rejected(why));
        }
        self.time = start_time;
        self.running = true;
        Ok(())
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), SlaveError> {
        if !self.running {
            self.initial_state();
        }
        self.update_outputs();
        if let Some(why) = self.outputs_outside_range() {
            return Err(SlaveError::Rejected(why));
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values[vr as usize];
        }
        Ok(())
    }

    fn set(&mut self, vrs: &[u32], values: &[f64], _before_run: bool) -> Result<(), SlaveError> {
        for (&vr, &value) in vrs.iter().zip(values) {
            self.values[vr as usize] = value;
        }
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError> {
        // Bounded work (the gearbox's rule): refused before anything changes.
        let needed = (h / MAX_SUBSTEP).ceil().max(1.0);
        if self.kind != Kind::Propeller && needed > self.max_internal_steps() {
            return Err(SlaveError::Rejected(format!(
                "communicationStepSize = {} s needs {} internal steps of at most {MAX_SUBSTEP} s, more \
                 than max_internal_steps = {}; the step was not taken: use a shorter communication step or \
                 raise max_internal_steps",
                number(h),
                number(needed),
                number(self.max_internal_steps())
            )));
        }
        let substeps = needed as usize;
        let dt = h / substeps as f64;
        let before = (self.engine, self.ship_speed);
        match self.kind {
            Kind::Engine => {
                let p = self.engine_params();
                let (omega, set_point) = (self.value("shaft_speed"), self.value("speed_set_point"));
                let running = self.value("run") != 0.0;
                for _ in 0..substeps {
                    self.engine = p.step(self.engine, omega, set_point, running, dt);
                }
            }
            Kind::Hull => {
                let p = self.hull_params();
                let thrust = self.value("thrust");
                for k in 0..substeps {
                    let next = p.step(self.ship_speed, thrust, dt);
                    if next.is_nan() || next.abs() > MAX_SHIP_SPEED {
                        // A runaway, as the gearbox's overspeed: stop at the last good substep.
                        let good = t + k as f64 * dt;
                        self.time = good;
                        self.update_outputs();
                        return Err(SlaveError::diverged(
                            good,
                            format!(
                                "the thrust {} N drives the ship beyond its speed range {MAX_SHIP_SPEED} m/s \
                             (the propeller's ship_speed range; this hull's equilibrium speed at that thrust is {} \
                             m/s); the last good internal step ended at t = {} s, the outputs hold its values",
                                number(thrust),
                                number(p.equilibrium_speed(thrust)),
                                number(good)
                            ),
                        ));
                    }
                    self.ship_speed = next;
                }
            }
            Kind::Propeller => {}
        }
        self.update_outputs();
        if let Some(why) = self.outputs_outside_range() {
            // Nothing changed: back to the start of the step.
            (self.engine, self.ship_speed) = before;
            self.update_outputs();
            return Err(SlaveError::Rejected(format!(
                "{why}; the step from t = {} s was not taken",
                number(t)
            )));
        }
        self.time = t + h;
        Ok(None)
    }

    fn snapshot(&self) -> Vec<u8> {
        postcard::to_stdvec(&Snapshot {
            values: self.values.clone(),
            engine: self.engine,
            ship_speed: self.ship_speed,
            time: self.time,
            running: self.running,
        })
        .expect("postcard encodes plain data")
    }

    fn restore(&mut self, bytes: &[u8]) -> Result<(), SlaveError> {
        let s: Snapshot = postcard::from_bytes(bytes)
            .map_err(|e| SlaveError::Rejected(format!("the FMU state cannot be decoded ({e})")))?;
        let numbers = [
            s.engine.integral,
            s.engine.torque,
            s.engine.neutral_time,
            s.ship_speed,
            s.time,
        ];
        if s.values.len() != self.vars.len()
            || numbers.iter().chain(&s.values).any(|x| !x.is_finite())
        {
            return Err(SlaveError::Rejected(
                "the FMU state does not fit this model (its size or a value that is not finite)"
                    .into(),
            ));
        }
        for (v, &x) in self.vars.iter().zip(&s.values) {
            if v.causality != Causality::Output {
                v.check(x).map_err(|e| {
                    SlaveError::Rejected(format!("the FMU state is not valid: {e}"))
                })?;
            }
        }
        self.values = s.values;
        self.engine = s.engine;
        self.ship_speed = s.ship_speed;
        self.time = s.time;
        self.running = s.running;
        Ok(())
    }

    fn layout(&self) -> u64 {
        layout_of::<Snapshot>()
    }
}
