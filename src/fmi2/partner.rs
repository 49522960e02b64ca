//! The propulsion partners (`crate::propulsion`) as FMUs on the gearbox's FMI layer: the same
//! binary, state machine, checks, logging and FMU states, with a model side of their own. An
//! FMU is a partner when its resources hold `partner.toml` (`kind = "engine"`, `"propeller"` or
//! `"hull"`); its variables, modelDescription.xml and GUID come from here.

use super::MODEL_IDENTIFIER;
use super::description::{
    escape, guid_of, log_categories, real, scalar_variable, unit_definitions, unknown,
};
use super::model::{Model, SlaveError, layout_of};
use super::variables::{Bound, Causality, Role, Row, Rows, VarType, Variability, Variable};
use crate::propulsion::engine::{EngineParams, EngineState};
use crate::propulsion::hull::HullParams;
use crate::propulsion::propeller::PropellerParams;
use crate::propulsion::wageningen::BSeries;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::Path;

/// The file in an FMU's resources that makes it a partner.
pub const PARTNER_FILE: &str = "partner.toml";

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    Engine,
    Propeller,
    Hull,
}

impl Kind {
    pub const ALL: [Kind; 3] = [Kind::Engine, Kind::Propeller, Kind::Hull];

    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Engine => "Engine",
            Kind::Propeller => "Propeller",
            Kind::Hull => "Hull",
        }
    }

    /// The text of `resources/partner.toml`.
    pub fn resource_text(self) -> String {
        format!(
            "# Propulsion partner of the {MODEL_IDENTIFIER} FMU: which model this binary runs.\nkind = \"{}\"\n",
            self.key()
        )
    }

    fn key(self) -> &'static str {
        match self {
            Kind::Engine => "engine",
            Kind::Propeller => "propeller",
            Kind::Hull => "hull",
        }
    }

    fn summary(self) -> &'static str {
        match self {
            Kind::Engine => {
                "Four-stroke high-speed marine diesel with PI speed governor (anti-windup), smoke/torque limiter, \
                 fuel-rack lag and starter; a torque source on the shaft (1 MW at 3000 r/min by default)."
            }
            Kind::Propeller => {
                "Fixed-pitch Wageningen B-series propeller behind a hull: open-water KT/KQ polynomials \
                 (Oosterveld and van Oossanen 1975), wake fraction, thrust deduction, relative rotative \
                 efficiency, bilinear four-quadrant extension, immersion factor."
            }
            Kind::Hull => {
                "Ship in surge: (m + m_a) dV/dt = T(1 - t) - c V|V|, resistance through a design point."
            }
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PartnerFile {
    kind: Kind,
}

/// Parses `partner.toml` text.
pub fn parse_kind(text: &str) -> Result<Kind, String> {
    toml::from_str::<PartnerFile>(text)
        .map(|f| f.kind)
        .map_err(|e| format!("{PARTNER_FILE} is not valid: {e}"))
}

/// The partner of an FMU's resources directory.
pub fn load(dir: &Path) -> Result<PartnerSlave, String> {
    let path = dir.join(PARTNER_FILE);
    if !std::fs::metadata(&path).is_ok_and(|m| m.is_file()) {
        return Err(format!("{} is not a regular file", path.display()));
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    Ok(PartnerSlave::new(parse_kind(&text)?))
}

// -------------------------------------------------------------------------------------------
// Variables.

const RATED_POWER: f64 = 1.0e6;
const RATED_SPEED: f64 = 3000.0 * PI / 30.0;
/// The gearbox's overall ratio of the reference train: the propeller's design speed.
const REFERENCE_RATIO: f64 = 1.0 + 2.6 * (1.0 + 106.0 / 44.0);

/// Design point of the default propeller and hull: the B4-55 at P/D 0.9, D = 2.2 m, absorbs
/// the rated 1 MW at 3000/i r/min; the hull's resistance there is T(1 − t) at that ship speed.
fn propeller_defaults() -> PropellerParams {
    PropellerParams {
        diameter: 2.2,
        series: BSeries {
            pitch_ratio: 0.9,
            blade_area_ratio: 0.55,
            blades: 4.0,
        },
        wake_fraction: 0.2,
        thrust_deduction: 0.15,
        relative_rotative_efficiency: 1.0,
        water_density: 1025.0,
        astern_thrust: 0.65,
        astern_torque: 0.7,
    }
}

/// (ship speed, hull thrust) where the default propeller absorbs the rated torque at the rated
/// propeller speed.
pub fn design_point() -> (f64, f64) {
    let p = propeller_defaults();
    let omega = RATED_SPEED / REFERENCE_RATIO;
    let torque = RATED_POWER / omega;
    let (mut lo, mut hi) = (0.0, 30.0);
    for _ in 0..80 {
        let v = 0.5 * (lo + hi);
        // More ship speed, less torque.
        if p.forces(omega, v, 1.0).torque > torque {
            lo = v;
        } else {
            hi = v;
        }
    }
    let v = 0.5 * (lo + hi);
    (v, p.forces(omega, v, 1.0).hull_thrust)
}

fn table(kind: Kind) -> Vec<Variable> {
    use Bound::{Inclusive as In, Unbounded as Un};
    let mut rows = Rows {
        variables: Vec::new(),
    };
    let input =
        |name: &str, unit, text: &str| Row::real(name, unit, Role::PartnerInput, text.into());
    let output =
        |name: &str, unit, text: &str| Row::real(name, unit, Role::PartnerOutput, text.into());
    let parameter =
        |name: &str, unit, text: &str| Row::real(name, unit, Role::PartnerParameter, text.into());
    match kind {
        Kind::Engine => {
            let t_rated = RATED_POWER / RATED_SPEED;
            rows.push(
                input(
                    "shaft_speed",
                    "rad/s",
                    "Speed of the engine shaft (feed back the gearbox's input_speed_mean).",
                )
                .rpm()
                .range(In(-1e4), In(1e4))
                .start(RATED_SPEED),
            );
            rows.push(
                input(
                    "speed_set_point",
                    "rad/s",
                    "Governor speed set-point; negative: astern through the reversing gear.",
                )
                .rpm()
                .range(In(-1e4), In(1e4))
                .start(RATED_SPEED),
            );
            rows.push(
                Row::integer(
                    "run",
                    Role::PartnerInput,
                    "1 = fuel on (the starter cranks below the firing speed), 0 = stopped.".into(),
                )
                .variability(Variability::Discrete)
                .range(In(0.0), In(1.0))
                .start(1.0),
            );
            rows.push(
                output(
                    "torque",
                    "N.m",
                    "Torque the engine delivers to the shaft (positive ahead).",
                )
                .variability(Variability::Continuous),
            );
            rows.push(output("power", "W", "torque * shaft_speed."));
            rows.push(output(
                "torque_limit",
                "N.m",
                "Smoke/torque limit at the current shaft speed.",
            ));
            rows.push(output(
                "governor_integral",
                "N.m",
                "The governor's integral term.",
            ));
            rows.push(
                parameter("rated_power", "W", "Rated power.")
                    .range(In(1e3), In(1e8))
                    .start(RATED_POWER),
            );
            rows.push(
                parameter("rated_speed", "rad/s", "Rated speed.")
                    .rpm()
                    .range(In(1.0), In(1e4))
                    .start(RATED_SPEED),
            );
            rows.push(
                parameter(
                    "governor_gain",
                    "N.m.s/rad",
                    "Proportional gain K_p of the PI governor.",
                )
                .range(In(0.0), In(1e8))
                .start(200.0),
            );
            rows.push(
                parameter(
                    "governor_integral_time",
                    "s",
                    "Integral time T_i of the PI governor.",
                )
                .range(In(1e-3), In(1e3))
                .start(0.75),
            );
            rows.push(
                parameter(
                    "rack_time_constant",
                    "s",
                    "Fuel-rack (torque build-up) time constant.",
                )
                .range(In(1e-4), In(10.0))
                .start(0.05),
            );
            rows.push(
                parameter(
                    "torque_limit_standstill",
                    "1",
                    "Torque limit at zero speed as a fraction of the rated torque.",
                )
                .range(In(0.0), In(3.0))
                .start(0.4),
            );
            rows.push(
                parameter(
                    "torque_limit_60",
                    "1",
                    "Torque limit at 60 % of the rated speed, fraction of the rated torque.",
                )
                .range(In(0.0), In(3.0))
                .start(1.0),
            );
            rows.push(
                parameter(
                    "torque_limit_rated",
                    "1",
                    "Torque limit at and above the rated speed, fraction of the rated torque.",
                )
                .range(In(0.0), In(3.0))
                .start(1.1),
            );
            rows.push(
                parameter(
                    "starter_torque",
                    "N.m",
                    "Starter-motor torque below the firing speed.",
                )
                .range(In(0.0), In(1e7))
                .start(0.3 * t_rated),
            );
            rows.push(
                parameter(
                    "firing_speed",
                    "rad/s",
                    "Speed above which the engine fires.",
                )
                .rpm()
                .range(In(0.0), In(1e4))
                .start(0.12 * RATED_SPEED),
            );
        }
        Kind::Propeller => {
            let p = propeller_defaults();
            rows.push(
                input(
                    "shaft_speed",
                    "rad/s",
                    "Propeller shaft speed (feed back the gearbox's output_speed_mean).",
                )
                .rpm()
                .range(In(-1e4), In(1e4))
                .start(RATED_SPEED / REFERENCE_RATIO),
            );
            rows.push(
                input("ship_speed", "m/s", "Ship speed through the water.")
                    .range(In(-100.0), In(100.0))
                    .start(design_point().0),
            );
            rows.push(
                input(
                    "immersion",
                    "1",
                    "Immersed fraction: 1 fully immersed, 0 out of the water (emergence in waves).",
                )
                .range(In(0.0), In(1.0))
                .start(1.0),
            );
            rows.push(output(
                "torque",
                "N.m",
                "Torque the propeller takes from the shaft (positive against ahead rotation).",
            ));
            rows.push(output("thrust", "N", "Propeller thrust (positive ahead)."));
            rows.push(output(
                "hull_thrust",
                "N",
                "Thrust the hull sees, thrust*(1 - thrust_deduction).",
            ));
            rows.push(output("advance_ratio", "1", "Advance ratio J = V_a/(n D)."));
            rows.push(output("power", "W", "torque * shaft_speed."));
            rows.push(
                parameter("diameter", "m", "Propeller diameter D.")
                    .range(In(0.1), In(20.0))
                    .start(p.diameter),
            );
            rows.push(
                parameter(
                    "pitch_ratio",
                    "1",
                    "Pitch ratio P/D (B-series regression: 0.5 to 1.4).",
                )
                .range(In(0.5), In(1.4))
                .start(p.series.pitch_ratio),
            );
            rows.push(
                parameter(
                    "blade_area_ratio",
                    "1",
                    "Expanded blade-area ratio A_E/A_0 (0.30 to 1.05).",
                )
                .range(In(0.3), In(1.05))
                .start(p.series.blade_area_ratio),
            );
            rows.push(
                Row::integer(
                    "blades",
                    Role::PartnerParameter,
                    "Number of blades Z (2 to 7).".into(),
                )
                .range(In(2.0), In(7.0))
                .start(p.series.blades),
            );
            rows.push(
                parameter(
                    "wake_fraction",
                    "1",
                    "Taylor wake fraction w: V_a = V (1 - w).",
                )
                .range(In(0.0), In(0.6))
                .start(p.wake_fraction),
            );
            rows.push(
                parameter("thrust_deduction", "1", "Thrust deduction fraction t.")
                    .range(In(0.0), In(0.5))
                    .start(p.thrust_deduction),
            );
            rows.push(
                parameter(
                    "relative_rotative_efficiency",
                    "1",
                    "Relative rotative efficiency eta_R (torque = open-water torque / eta_R).",
                )
                .range(In(0.8), In(1.2))
                .start(p.relative_rotative_efficiency),
            );
            rows.push(
                parameter("water_density", "kg/m3", "Density of the water.")
                    .range(In(900.0), In(1100.0))
                    .start(p.water_density),
            );
            rows.push(
                parameter(
                    "astern_thrust",
                    "1",
                    "Bollard thrust astern as a fraction of ahead.",
                )
                .range(In(0.0), In(1.0))
                .start(p.astern_thrust),
            );
            rows.push(
                parameter(
                    "astern_torque",
                    "1",
                    "Bollard torque astern as a fraction of ahead.",
                )
                .range(In(0.0), In(1.0))
                .start(p.astern_torque),
            );
        }
        Kind::Hull => {
            let (v, r) = design_point();
            rows.push(
                input(
                    "thrust",
                    "N",
                    "Thrust on the hull (connect the propeller's hull_thrust).",
                )
                .range(In(-1e8), In(1e8))
                .start(r),
            );
            rows.push(output("ship_speed", "m/s", "Ship speed through the water."));
            rows.push(output("resistance", "N", "Calm-water resistance c V|V|."));
            rows.push(
                parameter("mass", "kg", "Displacement mass.")
                    .range(In(1e3), In(1e10))
                    .start(1.0e6),
            );
            rows.push(
                parameter(
                    "added_mass_fraction",
                    "1",
                    "Added mass in surge as a fraction of the mass.",
                )
                .range(In(0.0), In(1.0))
                .start(0.07),
            );
            rows.push(
                parameter(
                    "design_speed",
                    "m/s",
                    "Speed of the resistance design point.",
                )
                .range(In(0.1), In(100.0))
                .start(v),
            );
            rows.push(
                parameter("design_resistance", "N", "Resistance at the design speed.")
                    .range(In(1.0), In(1e9))
                    .start(r),
            );
            rows.push(
                parameter("initial_ship_speed", "m/s", "Ship speed at the start.")
                    .range(In(-100.0), In(100.0))
                    .start(v),
            );
        }
    }
    let _ = Un;
    rows.variables
}

// -------------------------------------------------------------------------------------------
// The model side.

/// What an FMU state holds of a partner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Snapshot {
    values: Vec<f64>,
    engine: EngineState,
    ship_speed: f64,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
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
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    /// After fmi2ExitInitializationMode.
    running: bool,
}

/// The largest internal step of the engine and hull integration [s].
const MAX_SUBSTEP: f64 = 1e-3;

impl PartnerSlave {
    pub fn new(kind: Kind) -> PartnerSlave {
        let vars = table(kind);
        let (xml, guid) = describe(kind);
        let _ = xml;
        let values = vars.iter().map(|v| v.start.unwrap_or(0.0)).collect();
        let mut s = PartnerSlave {
            kind,
            vars,
            guid,
            values,
            engine: EngineState::default(),
            ship_speed: 0.0,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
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

    /// The state at the start: the engine delivering the torque of its set-point at rated
    /// running (a steady start), the hull at its initial speed.
    fn initial_state(&mut self) {
        match self.kind {
            Kind::Engine => {
                let p = self.engine_params();
                let running = self.value("run") != 0.0;
                let omega = self.value("shaft_speed");
                // Start in equilibrium with a propeller at the set-point if turning, else at rest.
                let torque = if running && omega.abs() >= p.firing_speed {
                    let load = p.rated_torque() * (omega / p.rated_speed).powi(2) * omega.signum();
                    load.clamp(-p.torque_limit(omega), p.torque_limit(omega))
                } else {
                    0.0
                };
                self.engine = EngineState {
                    integral: torque,
                    torque,
                };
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
            starter_torque: self.value("starter_torque"),
            firing_speed: self.value("firing_speed"),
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
                let t = self.engine.torque;
                self.set_value("torque", t);
                self.set_value("power", t * omega);
                self.set_value("torque_limit", p.torque_limit(omega));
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

    fn variable(&self, vr: u32, ty: VarType) -> Result<&Variable, SlaveError> {
        let v = self.vars.get(vr as usize).ok_or_else(|| {
            SlaveError::Rejected(format!(
                "unknown value reference {vr}: this model has value references 0 to {}",
                self.vars.len() - 1
            ))
        })?;
        if v.var_type != ty {
            return Err(SlaveError::Rejected(format!(
                "{} (value reference {vr}) is {} variable",
                v.name,
                match v.var_type {
                    VarType::Real => "a Real",
                    VarType::Integer => "an Integer",
                }
            )));
        }
        Ok(v)
    }
}

impl Model for PartnerSlave {
    fn guid(&self) -> &str {
        &self.guid
    }

    fn variable_name(&self, vr: u32) -> Option<&str> {
        self.vars.get(vr as usize).map(|v| v.name.as_str())
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), SlaveError> {
        if !start.is_finite() || stop.is_some_and(|s| !(s.is_finite() && s >= start)) {
            return Err(SlaveError::Rejected(format!(
                "startTime = {start}, stopTime = {stop:?} are outside the allowed range: finite, stopTime >= startTime"
            )));
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        self.last_successful_time = start;
        Ok(())
    }

    fn start(&mut self) -> Result<(), SlaveError> {
        self.initial_state();
        self.update_outputs();
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.running = true;
        Ok(())
    }

    fn reset(&mut self) {
        *self = PartnerSlave::new(self.kind);
    }

    fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64], ty: VarType) -> Result<(), SlaveError> {
        for &vr in vrs {
            self.variable(vr, ty)?;
        }
        if !self.running {
            self.initial_state();
        }
        self.update_outputs();
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values[vr as usize];
        }
        Ok(())
    }

    fn set(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        ty: VarType,
        before_run: bool,
        state: &str,
    ) -> Result<(), SlaveError> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.variable(vr, ty)?;
            match v.causality {
                Causality::Output | Causality::CalculatedParameter => {
                    return Err(SlaveError::Rejected(format!(
                        "{} (value reference {vr}) is an output and cannot be set",
                        v.name
                    )));
                }
                Causality::Parameter if !before_run => {
                    return Err(SlaveError::Rejected(format!(
                        "{} (value reference {vr}) is a fixed parameter: it can only be set before \
                         fmi2ExitInitializationMode (the instance is in state {state}); the value was not applied",
                        v.name
                    )));
                }
                _ => {}
            }
            v.check(value).map_err(SlaveError::Rejected)?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.values[vr as usize] = value;
        }
        Ok(())
    }

    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        _: &[i32],
        _: &[f64],
    ) -> Result<(), SlaveError> {
        match vrs.first() {
            None => Ok(()),
            Some(_) => Err(SlaveError::Rejected(
                "this partner does not interpolate inputs (canInterpolateInputs = false)".into(),
            )),
        }
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError> {
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(SlaveError::Rejected(format!(
                "currentCommunicationPoint = {t}, communicationStepSize = {h} are outside the allowed range: finite, h > 0"
            )));
        }
        let tolerance = 0.1 * h + 64.0 * f64::EPSILON * t.abs().max(self.time.abs());
        if (t - self.time).abs() > tolerance {
            return Err(SlaveError::Rejected(format!(
                "currentCommunicationPoint = {t} s is outside the allowed range: the FMU's time {} s (within \
                 {tolerance:e} s); the step was not taken",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + tolerance {
                return Err(SlaveError::Rejected(format!(
                    "the step to t = {} s goes beyond stopTime = {stop} s; the step was not taken",
                    t + h
                )));
            }
        }
        let substeps = (h / MAX_SUBSTEP).ceil().max(1.0) as usize;
        let dt = h / substeps as f64;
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
                for _ in 0..substeps {
                    self.ship_speed = p.step(self.ship_speed, thrust, dt);
                }
            }
            Kind::Propeller => {}
        }
        self.time = t + h;
        self.update_outputs();
        if let Some(v) = self
            .vars
            .iter()
            .zip(&self.values)
            .find(|(_, x)| !x.is_finite())
        {
            return Err(SlaveError::Diverged(format!(
                "{} is not finite after the step from t = {t} s",
                v.0.name
            )));
        }
        self.last_successful_time = self.time;
        Ok(None)
    }

    fn snapshot(&self) -> Vec<u8> {
        postcard::to_stdvec(&Snapshot {
            values: self.values.clone(),
            engine: self.engine,
            ship_speed: self.ship_speed,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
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
            s.ship_speed,
            s.time,
            s.start_time,
            s.last_successful_time,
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
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.last_successful_time = s.last_successful_time;
        self.running = s.running;
        Ok(())
    }

    fn layout(&self) -> u64 {
        layout_of(&[
            include_str!("partner.rs"),
            include_str!("../propulsion/engine.rs"),
        ])
    }
}

// -------------------------------------------------------------------------------------------
// modelDescription.xml and documentation.

/// Outputs that follow an input at once (direct feedthrough at a communication point).
fn feedthrough(kind: Kind, output: &str) -> &'static [&'static str] {
    match (kind, output) {
        (Kind::Propeller, _) => &["shaft_speed", "ship_speed", "immersion"],
        (Kind::Engine, "power") | (Kind::Engine, "torque_limit") => &["shaft_speed"],
        _ => &[],
    }
}

/// The modelDescription.xml of a partner and its GUID (a hash of the text rendered without it).
pub fn describe(kind: Kind) -> (String, String) {
    let guid = guid_of(&render(kind, ""));
    (render(kind, &guid), guid)
}

fn render(kind: Kind, guid: &str) -> String {
    let vars = table(kind);
    let id = kind.model_identifier();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{id}\" guid=\"{guid}\" description=\"{}\" \
         version=\"{}\" license=\"{}\" generationTool=\"edgt {}\" variableNamingConvention=\"flat\">",
        escape(kind.summary()),
        env!("CARGO_PKG_VERSION"),
        escape(env!("CARGO_PKG_LICENSE")),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\" \
         canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" \
         maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
         canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>"
    );
    unit_definitions(&mut x, |u| vars.iter().any(|v| v.unit == Some(u)));
    log_categories(&mut x);
    x.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.001\"/>\n");
    x.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let _ = writeln!(x, "    <!-- index {} -->", i + 1);
        scalar_variable(&mut x, v);
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let position = |name: &str| {
        vars.iter()
            .position(|v| v.name == name)
            .expect("own variable")
            + 1
    };
    let knowns: Vec<usize> = (0..vars.len())
        .filter(|&i| matches!(vars[i].causality, Causality::Input | Causality::Parameter))
        .map(|i| i + 1)
        .collect();
    for (i, v) in vars.iter().enumerate().filter(|(_, v)| v.is_output()) {
        let deps: Vec<usize> = feedthrough(kind, &v.name)
            .iter()
            .map(|n| position(n))
            .collect();
        unknown(&mut x, i + 1, &deps);
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, _) in vars.iter().enumerate().filter(|(_, v)| v.is_output()) {
        unknown(&mut x, i + 1, &knowns);
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// documentation/index.html of a partner.
pub fn documentation_html(kind: Kind, guid: &str) -> String {
    let id = kind.model_identifier();
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{id}</title>\n</head>\n<body>\n\
         <h1>{id}</h1>\n<p>{}</p>\n<p>FMI 2.0 Co-Simulation FMU generated by edgt {} (GUID <code>{guid}</code>), a \
         partner of the {MODEL_IDENTIFIER} FMU in a propulsion chain (examples/propulsion in the edgt repository).</p>\n\
         <h2>Variables</h2>\n<table>\n<tr><th>name</th><th>causality</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n",
        escape(kind.summary()),
        env!("CARGO_PKG_VERSION")
    );
    for v in table(kind) {
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            super::description::causality(v.causality),
            v.unit.unwrap_or(""),
            v.start.map(real).unwrap_or_default(),
            if v.is_output() {
                String::new()
            } else {
                escape(&v.range_text())
            },
            escape(&v.description)
        );
    }
    h.push_str("</table>\n</body>\n</html>\n");
    h
}

/// The variable names of a partner (for the OSP interface file and tests).
pub fn variable_names(kind: Kind) -> Vec<String> {
    table(kind).into_iter().map(|v| v.name).collect()
}
