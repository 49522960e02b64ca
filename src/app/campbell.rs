//! `campbell`: the Campbell (interference) diagram over a speed range, with its crossings;
//! CSV and PNG/SVG into a folder if asked.

use super::{Design, Failure, PerStage, Progress, Report, to_json};
use crate::model::ModelConfig;
use crate::model::params::PlanetSupport;
use crate::study::campbell::{
    CampbellError, CampbellMode, Crossing, MIN_MAC, ModePoint, campbell_with as diagram,
};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;

/// `edgt campbell`: the diagram of a design over a grid of input speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellRequest {
    pub design: Design,
    /// The input speeds [r/min], as [`speed_grid`] makes them.
    pub speeds_rpm: Vec<f64>,
    /// Transmitted power [kW]; default: the design's rating.
    pub power_kw: Option<f64>,
    /// Planet bearings; default: the design's `model.planet_support`.
    pub planet_support: Option<PlanetSupport>,
    /// Harmonic orders of each mesh frequency drawn and crossed (1 to 10).
    pub orders: usize,
    /// A folder for campbell.csv, campbell.png and campbell.svg.
    pub out: Option<PathBuf>,
}

/// The diagram: what `campbell --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CampbellReport {
    pub speeds_rpm: Vec<f64>,
    /// Mesh frequencies [Hz] of each stage at each speed.
    pub mesh_frequency_hz: PerStage<Vec<f64>>,
    pub orders: usize,
    /// How modes are followed from speed to speed.
    pub tracking: String,
    pub min_mac: f64,
    pub modes: Vec<ModeCurves>,
    pub crossings: Vec<CrossingReport>,
    pub notes: Vec<String>,
}

/// One mode over the speeds: one entry per speed, null where the mode does not live.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeCurves {
    pub frequency_hz: Vec<Option<f64>>,
    pub natural_frequency_hz: Vec<Option<f64>>,
    pub damping_ratio: Vec<Option<f64>>,
    pub class: Vec<Option<&'static str>>,
    /// Also null at the mode's first speed.
    pub mac_to_previous: Vec<Option<f64>>,
}

impl ModeCurves {
    fn of(m: &CampbellMode) -> ModeCurves {
        fn column<T>(m: &CampbellMode, f: impl Fn(&ModePoint) -> Option<T>) -> Vec<Option<T>> {
            m.points.iter().map(|p| p.as_ref().and_then(&f)).collect()
        }
        ModeCurves {
            frequency_hz: column(m, |p| Some(p.frequency_hz)),
            natural_frequency_hz: column(m, |p| Some(p.natural_frequency_hz)),
            damping_ratio: column(m, |p| Some(p.damping_ratio)),
            class: column(m, |p| Some(p.class)),
            mac_to_previous: column(m, |p| p.mac_to_previous),
        }
    }
}

/// A mode's frequency meeting an excitation line (`order` × a stage's mesh frequency).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrossingReport {
    pub speed_rpm: f64,
    pub frequency_hz: f64,
    pub order: usize,
    pub stage: &'static str,
    pub mode: usize,
    pub class: &'static str,
    pub damping_ratio: f64,
}

impl CrossingReport {
    fn of(x: &Crossing) -> CrossingReport {
        CrossingReport {
            speed_rpm: x.speed_rpm,
            frequency_hz: x.frequency_hz,
            order: x.order,
            stage: x.stage,
            mode: x.mode,
            class: x.class,
            damping_ratio: x.damping_ratio,
        }
    }
}

fn fail(message: impl Into<String>) -> Failure {
    Failure {
        message: message.into(),
        status: 1,
    }
}

/// Highest speed [r/min] (the command line's bound).
const MAX_SPEED_RPM: f64 = 1e5;

/// Most speeds of one diagram (each is an assembly and an eigen-decomposition).
const MAX_SPEEDS: usize = 2000;

/// `FROM:TO:STEP` in r/min, ascending, positive: the speeds of a diagram.
pub fn speed_grid(text: &str) -> Result<Vec<f64>, Failure> {
    let parts: Vec<f64> = text
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            fail(format!(
                "--speeds = '{text}' is not FROM:TO:STEP in r/min, e.g. 300:3000:25"
            ))
        })?;
    let [from, to, step] = parts[..] else {
        return Err(fail(format!(
            "--speeds = '{text}' is not FROM:TO:STEP in r/min, e.g. 300:3000:25"
        )));
    };
    if !(from.is_finite()
        && to.is_finite()
        && step.is_finite()
        && from > 0.0
        && to > from
        && to <= MAX_SPEED_RPM
        && step > 0.0)
    {
        return Err(fail(format!(
            "--speeds = '{text}' is outside the allowed range: 0 < FROM < TO <= {MAX_SPEED_RPM}, STEP > 0 (r/min)"
        )));
    }
    let n = ((to - from) / step + 1e-9).floor() as usize + 1;
    if n > MAX_SPEEDS {
        return Err(fail(format!(
            "--speeds = '{text}' gives {n} speeds, more than {MAX_SPEEDS}: take a larger STEP"
        )));
    }
    if n < 2 {
        return Err(fail(format!(
            "--speeds = '{text}' gives fewer than two speeds"
        )));
    }
    Ok((0..n).map(|k| from + k as f64 * step).collect())
}

/// Draws the diagram; `progress`, if given, hears the fraction of the speeds done and may stop
/// it.
pub fn campbell(a: &CampbellRequest, progress: Option<Progress<'_>>) -> Result<Report, Failure> {
    let speeds = &a.speeds_rpm;
    if !(1..=10).contains(&a.orders) {
        return Err(fail(format!(
            "--orders = {} is outside the allowed range 1 to 10",
            a.orders
        )));
    }
    let gb = a.design.gearbox()?;
    let power = match a.power_kw {
        Some(kw) if kw.is_finite() && kw > 0.0 => kw * 1e3,
        Some(kw) => {
            return Err(fail(format!(
                "--power = {} kW is outside the allowed range: finite and > 0",
                crate::model::schema::number(kw)
            )));
        }
        None => gb.rating().power,
    };
    let config = ModelConfig {
        planet_support: a.planet_support.unwrap_or(gb.model.planet_support),
        gyroscopic: gb.model.gyroscopic,
        ..ModelConfig::default()
    };
    let mut go_on = |_: f64| true;
    let mut c = match diagram(
        &gb,
        &config,
        speeds,
        power,
        a.orders,
        progress.unwrap_or(&mut go_on),
    ) {
        Ok(c) => c,
        Err(e @ CampbellError::Interrupted { .. }) => {
            return Err(Failure {
                message: e.to_string(),
                status: super::INTERRUPTED,
            });
        }
        Err(e) => return Err(e.into()),
    };
    if let Some(note) = super::default_rating_note(&gb, a.power_kw.is_none()) {
        c.notes.insert(0, note);
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| fail(format!("cannot create {}: {e}", dir.display())))?;
        let csv = dir.join("campbell.csv");
        std::fs::write(&csv, c.csv())
            .map_err(|e| fail(format!("cannot write {}: {e}", csv.display())))?;
        let title = format!(
            "Campbell diagram, {} planet bearings, {} kW",
            match config.planet_support {
                PlanetSupport::Journal => "journal",
                PlanetSupport::Spring => "spring",
            },
            power / 1e3
        );
        c.plot(&dir.join("campbell"), &title)?;
    }
    let mut text = format!(
        "{} speeds {}..{} r/min, {} modes (oscillatory damped roots followed by the MAC of their \
         shapes, >= {MIN_MAC} between neighbouring speeds), mesh-frequency orders 1..{}; {} crossings:\n  \
         speed [r/min]  frequency [Hz]  excitation            mode  class          damping ratio\n",
        speeds.len(),
        speeds[0],
        speeds[speeds.len() - 1],
        c.modes.len(),
        c.orders,
        c.crossings.len()
    );
    for x in &c.crossings {
        let _ = writeln!(
            text,
            "  {:>13.1} {:>15.1}  {:<12} × {}  {:>6}  {:<14} {:.4}",
            x.speed_rpm, x.frequency_hz, x.stage, x.order, x.mode, x.class, x.damping_ratio
        );
    }
    let report = CampbellReport {
        speeds_rpm: c.speeds_rpm,
        mesh_frequency_hz: PerStage {
            differential: c.mesh_frequency_hz[0].clone(),
            encased: c.mesh_frequency_hz[1].clone(),
        },
        orders: c.orders,
        tracking: format!(
            "modes are the oscillatory damped roots (edgt modes: damped_oscillatory), followed from \
             speed to speed by the mass-weighted MAC of their shapes with a one-to-one assignment \
             maximising the summed MAC; a MAC below {MIN_MAC} ends a mode and begins a new one"
        ),
        min_mac: MIN_MAC,
        modes: c.modes.iter().map(ModeCurves::of).collect(),
        crossings: c.crossings.iter().map(CrossingReport::of).collect(),
        notes: c.notes,
    };
    Ok(Report {
        text,
        json: to_json(&report),
        notes: report.notes,
        status: 0,
    })
}
