//! `simulate`: time integration from the static state, at a held speed or driven by torques
//! (constant, a schedule, a propeller law), with a Hann-window summary and CSV histories.

use super::LossReport;
use super::dynamics::{
    MeshSummary, Separation, contact_loss_note, deviations, mesh_summaries, stability, summary_text,
};
use super::{
    Design, Failure, INTERRUPTED, ModelOptions, OperatingPointReport, Prepared, Progress, Report,
    operating_point, prepare_at, to_json,
};
use crate::model::System;
use crate::model::assembly::loaded_flank;
use crate::model::dofs::THETA;
use crate::model::kinematics;
use crate::solve::cosim::{PowerMeans, PowerSums, Stepper};
use crate::solve::drive::{Drive, Schedule};
use crate::solve::driven::{self, Measured};
use crate::solve::integrator::{MeshModel, Settings, SimError, Simulator, SpeedMode, StepView};
use crate::solve::metrics::{Deviation, HannWindow};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::PathBuf;

fn fail(message: String) -> Failure {
    Failure { message, status: 1 }
}

/// `edgt simulate`: a time integration of a design from its static state.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulateRequest {
    pub design: Design,
    /// The start's operating point and the model options (any finite speed: 0 from rest,
    /// negative astern).
    pub model: ModelOptions,
    /// Simulated time [s]: the run covers [0, duration].
    pub duration: f64,
    /// Start of the summary window [s]; default: ten decay times of the slowest mode, at most
    /// half the duration.
    pub settle: Option<f64>,
    pub steps_per_period: usize,
    pub rho_inf: f64,
    pub speed_mode: SpeedMode,
    pub mesh_model: MeshModel,
    pub deviation: Deviation,
    /// Where the time histories go.
    pub history: HistoryTarget,
    /// Interval between history rows [s]; default: every integrator step.
    pub history_interval: Option<f64>,
    /// Constant torques [N·m] (default: the power at the speed, balanced load).
    pub input_torque: Option<f64>,
    pub load_torque: Option<f64>,
    /// A torque schedule: CSV of time, input and load torque.
    pub schedule: Option<PathBuf>,
    /// Propeller law K of Q = K·ω|ω| on the output [N·m·s²/rad²].
    pub propeller: f64,
    pub control_interval: f64,
    /// Free speed mode: the runaway limit [r/min]; default three times the rated input speed.
    pub max_speed_rpm: Option<f64>,
}

impl SimulateRequest {
    /// A run of `duration` seconds with the command line's defaults.
    pub fn new(design: Design, duration: f64) -> SimulateRequest {
        SimulateRequest {
            design,
            model: ModelOptions::default(),
            duration,
            settle: None,
            steps_per_period: 16,
            rho_inf: 0.9,
            speed_mode: SpeedMode::Prescribed,
            mesh_model: MeshModel::Resolved,
            deviation: Deviation::Rms,
            history: HistoryTarget::None,
            history_interval: None,
            input_torque: None,
            load_torque: None,
            schedule: None,
            propeller: 0.0,
            control_interval: 1e-4,
            max_speed_rpm: None,
        }
    }
}

/// A completed simulation's summary: what `simulate --json` prints for a stable run (a diverged
/// run or a runaway reports its error, status 3).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulateReport {
    pub stable: bool,
    /// Mesh-force statistics over the Hann window [N].
    pub meshes: Vec<MeshSummary>,
    pub dynamic_deviation: BTreeMap<String, f64>,
    pub deviation: &'static str,
    pub contact_loss: bool,
    /// Entries of each stage's meshes into contact from free flight inside the backlash over
    /// the run (`differential`, `encased`).
    pub impacts: BTreeMap<String, u64>,
    /// Mean loss powers and efficiency over the summary window.
    #[serde(flatten)]
    pub losses: LossReport,
    /// The planned steps and their size [s], the steps taken and the re-assemblies.
    pub steps: u64,
    pub step_size: f64,
    pub steps_taken: u64,
    pub reassemblies: u64,
    pub resolved_frequency_hz: f64,
    pub duration: f64,
    pub settle: f64,
    pub window: &'static str,
    /// Wall time of the stepping [s].
    pub wall_seconds: f64,
    /// Wall time from the command's start to its first step [s]: the gearbox, the assembly,
    /// the settle time and everything the simulator precomputes.
    pub setup_seconds: f64,
    pub speed_mode: &'static str,
    pub mesh_model: &'static str,
    pub final_input_speed_rpm: f64,
    pub final_output_speed_rpm: f64,
    pub input_speed_range_rpm: [f64; 2],
    pub final_input_torque: f64,
    pub final_load_torque: f64,
    pub final_output_torque: f64,
    pub operating_point: OperatingPointReport,
    pub notes: Vec<String>,
}

/// Where a simulation's time histories go.
#[derive(Debug, Clone, PartialEq)]
pub enum HistoryTarget {
    None,
    /// A CSV file (header row, SI units), written while the run goes.
    Csv(PathBuf),
    /// Kept in memory and returned as the report's [`History`].
    Columns,
}

/// Time histories: one column of samples per output, SI units (`time` [s], speeds [rad/s],
/// torques [N·m], mesh forces [N], transmission errors [m], bearing forces [N]).
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

/// Where the rows of the history go.
enum Rows {
    Csv {
        out: std::io::BufWriter<std::fs::File>,
        row: String,
    },
    Columns(Vec<Vec<f64>>),
}

struct HistoryWriter {
    rows: Rows,
    interval: Option<f64>,
    next: f64,
    values: Vec<f64>,
}

fn csv_header(sys: &System) -> String {
    let mut h = String::from("time,input_speed,output_speed");
    for m in &sys.meshes {
        write!(h, ",{}", m.force_output()).unwrap();
    }
    for m in &sys.meshes {
        write!(h, ",{}", m.dte_output()).unwrap();
    }
    for b in &sys.planet_bearings {
        let [radial, tangential] = b.force_outputs();
        write!(h, ",{radial},{tangential}").unwrap();
    }
    h.push_str(",input_torque,load_torque,output_torque");
    h
}

impl HistoryWriter {
    fn row(&mut self, v: &StepView) -> std::io::Result<()> {
        if !self.interval.is_none_or(|_| v.time + 1e-12 >= self.next) {
            return Ok(());
        }
        if let Some(dt) = self.interval {
            self.next += dt;
        }
        let sys = v.system;
        let [input_speed, output_speed] = sys.shaft_speeds(v.carrier_speed, v.velocity.as_slice());
        let x = &mut self.values;
        x.clear();
        x.extend([v.time, input_speed, output_speed]);
        x.extend_from_slice(v.mesh_forces);
        x.extend(
            v.mesh_deflections
                .iter()
                .enumerate()
                .map(|(j, &d)| sys.transmission_error(j, d)),
        );
        let (q, rate) = (v.displacement.as_slice(), v.velocity.as_slice());
        for b in 0..sys.planet_bearings.len() {
            let f = sys.bearing_force(b, q, rate);
            x.extend([f.x, f.y]);
        }
        x.extend([
            v.input_torque,
            v.load_torque,
            sys.output_torque_at(q, rate, v.carrier_speed, v.input_torque),
        ]);
        match &mut self.rows {
            Rows::Columns(columns) => {
                columns.resize_with(x.len(), Vec::new);
                for (column, &value) in columns.iter_mut().zip(x.iter()) {
                    column.push(value);
                }
                Ok(())
            }
            Rows::Csv { out, row } => {
                row.clear();
                for (k, value) in x.iter().enumerate() {
                    if k > 0 {
                        row.push(',');
                    }
                    write!(row, "{value:.9e}").unwrap();
                }
                writeln!(out, "{row}")
            }
        }
    }
}

/// What drives the run: the schedule, or constant torques (input: --input-torque or --power at
/// --speed; load: --load-torque, or balanced, i × input, without a propeller law and 0 with one).
/// The drive of a run: the schedule, the constant torques (the load by default the one that
/// holds the start speed, `balancing` of the input torque) and the propeller.
fn drive(
    a: &SimulateRequest,
    power_torque: Option<f64>,
    balancing: impl Fn(f64) -> f64,
) -> Result<Drive, Failure> {
    let schedule = a.schedule.as_deref().map(Schedule::load).transpose()?;
    if !(a.propeller.is_finite() && a.propeller >= 0.0) {
        return Err(fail(format!(
            "--propeller = {} is outside the allowed range: finite and >= 0 [N·m·s²/rad²] (a propeller \
             absorbs power ahead and astern)",
            a.propeller
        )));
    }
    if !(a.control_interval.is_finite() && a.control_interval > 0.0) {
        return Err(fail(format!(
            "--control-interval = {} is outside the allowed range: finite and > 0 [s]",
            a.control_interval
        )));
    }
    for (name, v) in [
        ("input-torque", a.input_torque),
        ("load-torque", a.load_torque),
    ] {
        if let Some(v) = v.filter(|v| !v.is_finite()) {
            return Err(fail(format!(
                "--{name} = {} is outside the allowed range: a finite value [N·m]",
                crate::model::schema::number(v)
            )));
        }
    }
    let input = match (a.input_torque, power_torque) {
        (Some(t), _) | (None, Some(t)) => t,
        (None, None) if schedule.is_some() => 0.0,
        (None, None) => {
            return Err(fail(
                "--speed = 0 needs explicit torques (--input-torque, --load-torque or --schedule): \
                 constant power has no torque at rest"
                    .into(),
            ));
        }
    };
    // Without a propeller: the load that holds the start speed (the losses included).
    let balanced = if a.propeller != 0.0 {
        0.0
    } else {
        balancing(input)
    };
    Ok(Drive {
        schedule,
        constant: [input, a.load_torque.unwrap_or(balanced)],
        propeller: a.propeller,
        control_interval: a.control_interval,
    })
}

/// A run that gave no summary (status 3): the response diverged.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DivergedReport {
    pub error: String,
    /// Simulated time of the divergence [s].
    pub diverged_at: f64,
    pub stable: bool,
    pub notes: Vec<String>,
}

/// A run that gave no summary (status 3): the free-speed train ran away.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunawayReport {
    pub error: String,
    pub stable: bool,
    /// The runaway limit and the input speeds the run reached [r/min].
    pub max_speed_rpm: f64,
    pub input_speed_range_rpm: [f64; 2],
    pub notes: Vec<String>,
}

/// Runs the simulation; `progress`, if given, hears the fraction of the simulated time done and
/// may stop the run.
pub fn simulate(
    a: &SimulateRequest,
    progress: Option<Progress<'_>>,
) -> Result<(Report, Option<History>), Failure> {
    let started = std::time::Instant::now();
    check_duration(a)?;
    let set_up = set_up(a)?;
    let run = run(a, &set_up, progress, started)?;
    report(a, set_up, run)
}

fn check_duration(a: &SimulateRequest) -> Result<(), Failure> {
    if !(a.duration.is_finite() && a.duration > 0.0) {
        return Err(fail(format!(
            "--duration = {} is outside the allowed range: finite and > 0",
            a.duration
        )));
    }
    Ok(())
}

/// `--max-speed`: for the free speed mode only, and a finite speed > 0.
fn check_max_speed(a: &SimulateRequest) -> Result<(), Failure> {
    let free = a.speed_mode == SpeedMode::Free;
    if let Some(v) = a.max_speed_rpm
        && !(v.is_finite() && v > 0.0 && free)
    {
        if !free {
            return Err(
                "--max-speed applies to --speed-mode free only (a prescribed speed is held)"
                    .to_string()
                    .into(),
            );
        }
        return Err(format!(
            "--max-speed = {} is outside the allowed range: a finite speed > 0 r/min",
            crate::model::schema::number(v)
        )
        .into());
    }
    Ok(())
}

/// The free-speed runaway limit [r/min]: `--max-speed`, or three times the rated input speed.
fn speed_limit(a: &SimulateRequest, p: &Prepared) -> f64 {
    a.max_speed_rpm
        .unwrap_or(3.0 * p.gearbox.rating().input_speed_rpm)
}

/// What a run starts from: the design at the start torques, the drive, the integrator's
/// settings, the start of the summary window and the notes so far.
struct SetUp {
    p: Prepared,
    ratio: f64,
    drive: Drive,
    settings: Settings,
    settle: f64,
    free: bool,
    notes: Vec<String>,
}

fn set_up(a: &SimulateRequest) -> Result<SetUp, Failure> {
    // Gearbox, ratio and options first (an assembly at zero torque), then the start torques.
    let p0 = prepare_at(&a.design, &a.model, Some((0.0, 0.0)))?;
    let ratio = p0.system.ratios.overall;
    let input_speed = kinematics::rpm_to_rad_s(p0.speed_rpm);
    let power_torque = (input_speed != 0.0)
        .then(|| kinematics::input_torque(p0.power_kw * 1e3, input_speed))
        .filter(|t| t.is_finite());
    let balancing = |input: f64| {
        crate::model::OperatingPoint::balancing_load(&p0.gearbox, &p0.config, input_speed, input)
    };
    let drive = drive(a, power_torque, balancing)?;
    let ([td0, tl0], _) = drive.base(0.0);
    let p = prepare_at(
        &a.design,
        &a.model,
        Some((td0, tl0 + drive.propeller_torque(input_speed / ratio))),
    )?;
    let free = a.speed_mode == SpeedMode::Free;
    check_max_speed(a)?;
    let settings = Settings {
        steps_per_period: a.steps_per_period,
        rho_inf: a.rho_inf,
        speed_mode: a.speed_mode,
        mesh_model: a.mesh_model,
        ..Settings::default()
    };
    let mut notes = p.system.notes.clone();
    notes.extend(crate::model::film::static_film_notes(&p.gearbox, &p.system));
    let settle = settle_time(a, &p, &mut notes)?;
    if free {
        let limit = speed_limit(a, &p);
        let start = p.operating_point.input_speed.abs() * 30.0 / std::f64::consts::PI;
        if start > limit {
            return Err(format!(
                "--speed {start:.0} r/min is above --max-speed {limit:.0} r/min (the free-speed \
                 runaway limit; raise --max-speed to start there)"
            )
            .into());
        }
    }
    Ok(SetUp {
        p,
        ratio,
        drive,
        settings,
        settle,
        free,
        notes,
    })
}

/// The start of the summary window: `--settle`, or ten decay times of the slowest mode of the
/// averaged system, at most half the duration (with a note when limited or unstable).
fn settle_time(a: &SimulateRequest, p: &Prepared, notes: &mut Vec<String>) -> Result<f64, Failure> {
    match a.settle {
        Some(s) if s.is_finite() && s >= 0.0 && s < a.duration => Ok(s),
        Some(s) => Err(fail(format!(
            "--settle = {s} is outside the allowed range 0 <= settle < duration"
        ))),
        None => {
            let an = stability(&p.system)?;
            if an.unstable {
                notes.push(format!(
                    "the averaged system is unstable (Re(lambda)/|lambda| = {:.3e}): expect divergence",
                    an.max_relative_growth
                ));
            }
            let wanted = crate::solve::metrics::settle_time(an.slowest_decay, 10.0);
            if wanted > 0.5 * a.duration {
                notes.push(format!(
                    "settle time limited to half the duration ({:.3} s); ten decay times of the slowest mode are {:.3} s",
                    0.5 * a.duration,
                    wanted
                ));
            }
            Ok(wanted.min(0.5 * a.duration))
        }
    }
}

/// What a run leaves: the simulator at its end, the assembled system, the outcome, the wall
/// time [s], the planned steps and their size [s], and the histories kept in memory.
struct Run {
    sim: Simulator,
    sys: System,
    result: Result<Measured, SimError>,
    seconds: f64,
    setup_seconds: f64,
    steps: u64,
    h: f64,
    history: Option<History>,
    /// Mean powers over the summary window.
    powers: Option<PowerMeans>,
}

fn run(
    a: &SimulateRequest,
    set_up: &SetUp,
    progress: Option<Progress<'_>>,
    started: std::time::Instant,
) -> Result<Run, Failure> {
    let p = &set_up.p;
    let sim = Simulator::new(&p.gearbox, &p.config, set_up.settings, &p.operating_point)?;
    let sys = sim.system().clone();
    let mut history = match &a.history {
        HistoryTarget::None => None,
        HistoryTarget::Csv(path) => {
            let file = std::fs::File::create(path)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            let mut out = std::io::BufWriter::new(file);
            writeln!(out, "{}", csv_header(&sys)).map_err(|e| e.to_string())?;
            Some(Rows::Csv {
                out,
                row: String::new(),
            })
        }
        HistoryTarget::Columns => Some(Rows::Columns(Vec::new())),
    }
    .map(|rows| HistoryWriter {
        rows,
        interval: a.history_interval,
        next: 0.0,
        values: Vec::new(),
    });
    let window = HannWindow {
        start: set_up.settle,
        length: a.duration - set_up.settle,
    };
    let mut io_error = None;
    let (steps, h) = sim.step_plan(a.duration);
    let setup_seconds = started.elapsed().as_secs_f64();
    let start = std::time::Instant::now();
    let mut stepper = Stepper::new(sim);
    let mut progress = progress.map(|report| Reporter::new(report, a.duration));
    let mut powers = PowerSums::from(set_up.settle);
    let result = driven::run_while(&mut stepper, &set_up.drive, a.duration, window, |v| {
        if v.time > set_up.settle {
            powers.add(v);
        }
        if let Some(c) = history.as_mut()
            && let Err(e) = c.row(v)
        {
            io_error.get_or_insert(e.to_string());
        }
        progress.as_mut().is_none_or(|p| p.step(v.time))
    });
    let sim = stepper.into_simulator();
    let seconds = start.elapsed().as_secs_f64();
    if let Some(HistoryWriter {
        rows: Rows::Csv { out, .. },
        ..
    }) = history.as_mut()
    {
        out.flush().map_err(|e| e.to_string())?;
    }
    if let Some(e) = io_error {
        return Err(e.into());
    }
    if let Err(SimError::Interrupted { time }) = result {
        return Err(Failure {
            message: format!("the simulation was interrupted at t = {time:.6} s"),
            status: INTERRUPTED,
        });
    }
    if let Some(p) = progress.as_mut() {
        p.finish();
    }
    let history = history.and_then(|h| match h.rows {
        Rows::Columns(columns) => Some(History {
            names: csv_header(&sys).split(',').map(str::to_string).collect(),
            columns: if columns.is_empty() {
                vec![Vec::new(); csv_header(&sys).split(',').count()]
            } else {
                columns
            },
        }),
        Rows::Csv { .. } => None,
    });
    Ok(Run {
        sim,
        sys,
        result,
        seconds,
        setup_seconds,
        steps,
        h,
        history,
        powers: powers.mean(),
    })
}

/// A run that gave no summary: its message as the text, status 3.
fn no_summary(msg: &str, json: serde_json::Value, notes: Vec<String>) -> Report {
    Report {
        text: format!("{msg}\n"),
        json,
        notes,
        status: 3,
    }
}

fn report(
    a: &SimulateRequest,
    set_up: SetUp,
    run: Run,
) -> Result<(Report, Option<History>), Failure> {
    let SetUp {
        p,
        ratio,
        settings,
        settle,
        free,
        mut notes,
        ..
    } = set_up;
    let Run {
        sim,
        sys,
        result,
        seconds,
        setup_seconds,
        steps,
        h,
        history,
        powers,
    } = run;
    let def = a.deviation;
    if let Err(SimError::Diverged { time }) = result {
        let msg = if free {
            format!(
                "the response diverged at t = {time:.6} s: an unstable operating point, or a runaway \
                 of the free-speed train (check that the torques balance)"
            )
        } else {
            format!("the response diverged at t = {time:.6} s: unstable operating point")
        };
        notes.push(msg.clone());
        let json = to_json(&DivergedReport {
            error: msg.clone(),
            diverged_at: time,
            stable: false,
            notes: notes.clone(),
        });
        return Ok((no_summary(&msg, json, notes), None));
    }
    let Measured {
        mut stats,
        contact_loss: mut loss,
        input_speed_range: speed_range,
    } = result?;
    let rpm = |w: f64| w * 30.0 / std::f64::consts::PI;
    // A free-speed runaway is no result: refuse it as the FMU's max_speed does.
    if free {
        let limit = speed_limit(a, &p);
        let reached = rpm(speed_range[0]).abs().max(rpm(speed_range[1]).abs());
        if reached > limit {
            let msg = format!(
                "the input speed reached {reached:.0} r/min, beyond --max-speed {limit:.0} r/min: a \
                 runaway of the free-speed train (the input and load torques do not balance)"
            );
            notes.push(msg.clone());
            let json = to_json(&RunawayReport {
                error: msg.clone(),
                stable: false,
                max_speed_rpm: limit,
                input_speed_range_rpm: [rpm(speed_range[0]), rpm(speed_range[1])],
                notes: notes.clone(),
            });
            return Ok((no_summary(&msg, json, notes), None));
        }
    }
    if settings.mesh_model == MeshModel::Averaged {
        // The averaged run has no mesh dynamics: the statistics come from the harmonic balance
        // at the final operating point.
        match final_point_statistics(&sim) {
            Ok(steady) => {
                // The extreme towards zero (the minimum on the drive flank, the maximum on the
                // coast flank) across zero: the teeth would separate.
                let flank = loaded_flank(sim.input_torque());
                loss |= steady.iter().any(|m| {
                    let towards_zero = if flank < 0.0 { m.max } else { m.min };
                    towards_zero * flank < 0.0
                });
                stats = steady;
                notes.push(
                    "averaged mesh model: the mesh-force statistics are the harmonic-balance steady state at the \
                     final speed and torques"
                        .into(),
                );
            }
            Err(e) => notes.push(format!(
                "averaged mesh model: no harmonic-balance statistics at the final operating point ({e}); the \
                 statistics shown are of the averaged run and carry no mesh dynamics"
            )),
        }
    }
    contact_loss_note(loss, Separation::Simulated, &mut notes);
    let final_input_speed = ratio * sim.carrier_speed() + sim.velocity()[sys.layout.sun1 + THETA];
    let final_output_speed = sim.carrier_speed() + sim.velocity()[sys.layout.carrier + THETA];
    let mut text = summary_text(&stats, def);
    writeln!(
        text,
        "{steps} steps of {h:.4e} s planned over [0, {}] s ({} taken, {} re-assemblies), summary over [{settle:.4}, {}] s \
         (Hann window); final input speed {:.3} r/min; {:.2} s wall, {:.2} simulated s per wall s (set-up {:.2} s)",
        a.duration,
        sim.steps(),
        sim.reassemblies(),
        a.duration,
        rpm(final_input_speed),
        seconds,
        a.duration / seconds,
        setup_seconds
    )
    .unwrap();
    let losses = LossReport::of_means(&powers.unwrap_or_default());
    writeln!(text, "{} (means over the summary window)", losses.line()).unwrap();
    let summary = SimulateReport {
        stable: true,
        meshes: mesh_summaries(&stats),
        dynamic_deviation: deviations(&stats, def),
        deviation: def.as_str(),
        contact_loss: loss,
        impacts: {
            let mut by_stage = BTreeMap::new();
            for (m, n) in sim.system().meshes.iter().zip(sim.impacts()) {
                *by_stage.entry(m.stage.as_str().to_string()).or_insert(0) += n;
            }
            by_stage
        },
        losses,
        steps,
        step_size: h,
        steps_taken: sim.steps(),
        reassemblies: sim.reassemblies(),
        resolved_frequency_hz: sim.resolved_frequency(),
        duration: a.duration,
        settle,
        window: "hann",
        wall_seconds: seconds,
        setup_seconds,
        speed_mode: if free { "free" } else { "prescribed" },
        mesh_model: match settings.mesh_model {
            MeshModel::Resolved => "resolved",
            MeshModel::Averaged => "averaged",
        },
        final_input_speed_rpm: rpm(final_input_speed),
        final_output_speed_rpm: rpm(final_output_speed),
        input_speed_range_rpm: [rpm(speed_range[0]), rpm(speed_range[1])],
        final_input_torque: sim.input_torque(),
        final_load_torque: sim.load_torque(),
        final_output_torque: sys_output_torque(&sim),
        operating_point: operating_point(&p),
        notes,
    };
    let report = Report {
        text,
        json: to_json(&summary),
        notes: summary.notes.clone(),
        status: 0,
    };
    Ok((report, history))
}

/// Reports the fraction of the simulated time done, every hundredth of the duration.
struct Reporter<'a> {
    report: Progress<'a>,
    duration: f64,
    next: f64,
}

impl<'a> Reporter<'a> {
    const STEP: f64 = 0.01;

    fn new(report: Progress<'a>, duration: f64) -> Self {
        Reporter {
            report,
            duration,
            next: Self::STEP,
        }
    }

    /// After the step that reached `time`: whether to go on.
    fn step(&mut self, time: f64) -> bool {
        let done = time / self.duration;
        if done < self.next || done >= 1.0 {
            return true;
        }
        self.next = (done / Self::STEP).floor() * Self::STEP + Self::STEP;
        (self.report)(done)
    }

    fn finish(&mut self) {
        (self.report)(1.0);
    }
}

/// Harmonic-balance mesh statistics at the simulator's final speed and torques (stable points
/// only).
fn final_point_statistics(
    sim: &Simulator,
) -> Result<Vec<crate::solve::metrics::MeshStats>, crate::solve::envelope::EnvelopeError> {
    let op = crate::model::OperatingPoint {
        input_speed: sim.carrier_speed() * sim.system().ratios.overall,
        input_torque: sim.input_torque(),
        load_torque: sim.load_torque(),
    };
    crate::solve::envelope::steady_statistics(sim.gearbox(), sim.config(), &op)
}

fn sys_output_torque(sim: &Simulator) -> f64 {
    sim.system().output_torque_at(
        sim.displacement().as_slice(),
        sim.velocity().as_slice(),
        sim.carrier_speed(),
        sim.input_torque(),
    )
}
