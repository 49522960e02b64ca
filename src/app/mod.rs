//! The application API: one typed request per analysis, answered by a report that renders as
//! text and as the JSON object of `--json`.
//!
//! The command line (`cli`) parses its arguments into a request and prints the report; the
//! Python extension builds the same requests from keyword arguments and hands the same report
//! over, so both give the same JSON for the same arguments. A request holds the design itself
//! ([`Design`]: the text of a gearbox file and its overrides), never a command line. The policy
//! of an analysis (default settle time, free-speed limits, the bounds of every argument) lives
//! here with the request, not in the command line.

mod bearing;
mod campbell;
mod dynamics;
mod losses;
mod modes;
pub use losses::LossReport;
mod rate;
mod report;
mod simulate;
mod statics;
mod steady;
mod study;

pub use bearing::{BearingRequest, DimensionalReport, DimensionlessReport, bearing};
pub use campbell::{CampbellReport, CampbellRequest, campbell, speed_grid};
pub use modes::{
    MatricesReport, MatricesRequest, ModesReport, ModesRequest, matrices, modes, modes_report,
};
pub use rate::{RateReport, RateRequest, rate};
pub use report::{Failure, INTERRUPTED, Progress, Report};
pub use simulate::{
    DivergedReport, History, HistoryTarget, RunawayReport, SimulateReport, SimulateRequest,
    simulate,
};
pub use statics::{StaticsReport, StaticsRequest, statics, statics_report};
pub use steady::{SteadyReport, SteadyRequest, UnstableReport, steady};
pub use study::{StudyReport, StudyRequest, StudySummary, study};

use crate::fmi2::chain::MAX_TORQUE;
use crate::model::params::REFERENCE_TOML;
use crate::model::schema::number;
use crate::model::{
    self, CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport, System, kinematics,
};
use serde::Serialize;
use serde_json::Value;
use std::path::PathBuf;

fn fail(message: impl Into<String>) -> Failure {
    Failure {
        message: message.into(),
        status: 1,
    }
}

/// Where a design's text comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignSource {
    /// The text of a gearbox file (TOML).
    Text(String),
    /// A gearbox file, read when the request runs (after the arguments are checked).
    File(PathBuf),
}

/// A gearbox design: a parameter file's text (or the file) and its overrides (`path=value`,
/// values in TOML syntax), parsed and validated when a request runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub source: DesignSource,
    pub overrides: Vec<String>,
}

impl Design {
    /// The built-in reference gearbox.
    pub fn reference() -> Design {
        Design::text(REFERENCE_TOML)
    }

    /// A design from a gearbox file's text.
    pub fn text(text: impl Into<String>) -> Design {
        Design {
            source: DesignSource::Text(text.into()),
            overrides: vec![],
        }
    }

    /// The design with these overrides (`path=value`) added.
    pub fn with_overrides(mut self, overrides: impl IntoIterator<Item = String>) -> Design {
        self.overrides.extend(overrides);
        self
    }

    /// The parsed and validated gearbox.
    pub fn gearbox(&self) -> Result<Gearbox, Failure> {
        Ok(match &self.source {
            DesignSource::Text(text) => Gearbox::from_toml_str(text, &self.overrides)?,
            DesignSource::File(path) => Gearbox::load(path, &self.overrides)?,
        })
    }
}

/// The operating point and model options every model analysis takes.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelOptions {
    /// Input (sun s1) speed [r/min]; default: the design's rating.
    pub speed_rpm: Option<f64>,
    /// Transmitted power [kW]; default: the design's rating.
    pub power_kw: Option<f64>,
    /// Planet bearings of both stages; default: the design's `model.planet_support`.
    pub planet_support: Option<PlanetSupport>,
    pub carrier_support: CarrierSupport,
    /// The carrier frame's Coriolis and centripetal terms (also on when the design asks).
    pub gyroscopic: bool,
    /// Shaft-line inertias on s1 and H [kg·m²].
    pub input_inertia: f64,
    pub output_inertia: f64,
}

impl Default for ModelOptions {
    fn default() -> Self {
        ModelOptions {
            speed_rpm: None,
            power_kw: None,
            planet_support: None,
            carrier_support: CarrierSupport::Journal,
            gyroscopic: false,
            input_inertia: 0.0,
            output_inertia: 0.0,
        }
    }
}

/// Gearbox, configuration and assembled system of a model analysis.
pub struct Prepared {
    /// Input speed [r/min] and power [kW]: the options, or the gearbox file's rating.
    pub speed_rpm: f64,
    pub power_kw: f64,
    pub gearbox: Gearbox,
    pub config: ModelConfig,
    pub operating_point: OperatingPoint,
    pub system: System,
}

/// Bounds of the analyses: far beyond any marine gearbox, but finite (the torques' is the FMU's).
const MAX_SPEED_RPM: f64 = 1e5;
const MAX_POWER_KW: f64 = 1e6;

fn finite_positive(name: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(fail(format!(
            "--{name} = {} is outside the allowed range: finite and > 0",
            number(v)
        )))
    }
}

/// The gearbox and system at the options' constant-power operating point (speed > 0).
pub fn prepare(design: &Design, a: &ModelOptions) -> Result<Prepared, Failure> {
    prepare_with(design, a, None, true)
}

/// Like `prepare`, at any finite speed (zero: from rest, negative: astern) and, if given, with
/// explicit (input, load) torques instead of the constant-power ones.
pub fn prepare_at(
    design: &Design,
    a: &ModelOptions,
    torques: Option<(f64, f64)>,
) -> Result<Prepared, Failure> {
    prepare_with(design, a, torques, false)
}

fn prepare_with(
    design: &Design,
    a: &ModelOptions,
    torques: Option<(f64, f64)>,
    positive_speed: bool,
) -> Result<Prepared, Failure> {
    // A speed given is checked before the design is read.
    if positive_speed && let Some(speed) = a.speed_rpm {
        finite_positive("speed", speed)?;
    }
    let gearbox = design.gearbox()?;
    let rating = gearbox.rating();
    let speed_rpm = a.speed_rpm.unwrap_or(rating.input_speed_rpm);
    let power_kw = a.power_kw.unwrap_or(rating.power / 1e3);
    if !(speed_rpm.is_finite() && speed_rpm.abs() <= MAX_SPEED_RPM) {
        return Err(fail(format!(
            "--speed = {} is outside the allowed range -{MAX_SPEED_RPM} <= value <= {MAX_SPEED_RPM} r/min",
            number(speed_rpm)
        )));
    }
    if !(power_kw.abs() <= MAX_POWER_KW) {
        return Err(fail(format!(
            "--power = {} is outside the allowed range: at most {MAX_POWER_KW} kW",
            number(power_kw)
        )));
    }
    if let Some((td, tl)) = torques {
        for (name, v) in [("input torque", td), ("load torque", tl)] {
            if !(v.abs() <= MAX_TORQUE) {
                return Err(fail(format!(
                    "{name} = {} N·m is outside the allowed range -{MAX_TORQUE:e} <= value <= {MAX_TORQUE:e}",
                    number(v)
                )));
            }
        }
    }
    for (name, v) in [
        ("input-inertia", a.input_inertia),
        ("output-inertia", a.output_inertia),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(fail(format!(
                "--{name} = {} kg·m² is outside the allowed range: finite and >= 0",
                number(v)
            )));
        }
    }
    let config = ModelConfig {
        planet_support: a.planet_support.unwrap_or(gearbox.model.planet_support),
        carrier_support: a.carrier_support,
        gyroscopic: a.gyroscopic || gearbox.model.gyroscopic,
        input_inertia: a.input_inertia,
        output_inertia: a.output_inertia,
        losses: gearbox.losses().enabled,
    };
    let op = match torques {
        Some((input_torque, load_torque)) => OperatingPoint {
            input_speed: model::kinematics::rpm_to_rad_s(speed_rpm),
            input_torque,
            load_torque,
        },
        None => {
            finite_positive("power", power_kw)?;
            if speed_rpm == 0.0 {
                return Err(fail(
                    "--speed = 0 needs explicit torques (--input-torque, --load-torque or --schedule): \
                     constant power has no torque at rest"
                        .to_string(),
                ));
            }
            OperatingPoint::balanced(&gearbox, &config, speed_rpm, power_kw * 1e3)
        }
    };
    let mut system = model::assemble(&gearbox, &config, &op)?;
    if let Some(note) = default_rating_note(&gearbox, a.speed_rpm.is_none() || a.power_kw.is_none())
    {
        system.notes.insert(0, note);
    }
    Ok(Prepared {
        speed_rpm,
        power_kw,
        gearbox,
        config,
        operating_point: op,
        system,
    })
}

/// The note that a gearbox file without `[rating]` runs at the default rating, when a default
/// of the rating is used (`uses_rating`).
pub fn default_rating_note(gearbox: &Gearbox, uses_rating: bool) -> Option<String> {
    (gearbox.rating.is_none() && uses_rating).then(|| {
        let r = gearbox.rating();
        format!(
            "the gearbox file has no [rating]: the default rating {} kW at {} r/min is used \
             (give [rating] power and input_speed_rpm for the design's own)",
            r.power / 1e3,
            r.input_speed_rpm
        )
    })
}

/// A value per stage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PerStage<T> {
    pub differential: T,
    pub encased: T,
}

impl<T: Copy> PerStage<T> {
    pub fn of(values: [T; 2]) -> Self {
        PerStage {
            differential: values[0],
            encased: values[1],
        }
    }
}

/// The shaft speeds of an operating point [r/min].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShaftSpeeds {
    pub s1: f64,
    #[serde(rename = "H")]
    pub carrier: f64,
    pub r1: f64,
    #[serde(rename = "planet_relative_to_H")]
    pub planet_relative_to_carrier: f64,
    pub s2: f64,
    pub r2: f64,
    pub star_planet: f64,
}

/// The operating point of a report: shaft speeds [r/min] and mesh frequencies [Hz].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperatingPointReport {
    pub input_speed_rpm: f64,
    pub output_speed_rpm: f64,
    pub mesh_frequency_hz: PerStage<f64>,
    pub speeds_rpm: ShaftSpeeds,
}

/// The operating point of a prepared analysis.
pub fn operating_point(p: &Prepared) -> OperatingPointReport {
    let s = &p.system;
    let (f1, f2) = kinematics::mesh_frequencies(&p.gearbox, s.operating_point.input_speed);
    let rpm = |w: f64| w * 30.0 / std::f64::consts::PI;
    OperatingPointReport {
        input_speed_rpm: rpm(s.speeds.sun1),
        output_speed_rpm: rpm(s.speeds.carrier),
        mesh_frequency_hz: PerStage::of([f1, f2]),
        speeds_rpm: ShaftSpeeds {
            s1: rpm(s.speeds.sun1),
            carrier: rpm(s.speeds.carrier),
            r1: rpm(s.speeds.ring1),
            planet_relative_to_carrier: rpm(s.speeds.planet_relative),
            s2: rpm(s.speeds.sun2),
            r2: rpm(s.speeds.ring2),
            star_planet: rpm(s.speeds.star_planet),
        },
    }
}

/// A typed report's JSON object.
pub fn to_json(report: &impl Serialize) -> Value {
    serde_json::to_value(report).expect("a report serializes to JSON (string keys, no maps)")
}

/// `v` with `decimals` decimals, and no "-0.00": a value that rounds to zero prints as 0.
pub fn fixed(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        format!("{:.decimals$}", 0.0)
    } else {
        text
    }
}
