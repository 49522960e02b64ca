//! Running studies: every operating point (case × speed) is independent, so the points are laid
//! out once in a fixed order, solved in parallel on a local rayon pool, and collected into a
//! `Vec` indexed by point. The output therefore does not depend on the number of jobs or on
//! scheduling; each point's numbers are computed by the same single-threaded code either way.
//!
//! An operating point whose averaged system is unstable (decision 6) has no steady state: it is
//! kept with `PointStatus::Unstable` and NaN metrics, so that the CSV and the figure show it
//! rather than leaving a silent gap.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::definition::{Metric, SolverKind, Study};
use crate::model::{Gearbox, MeshKind, ModelConfig, OperatingPoint, StageId, System, assemble};
use crate::model::{modes, stress};
use crate::solve::drive::Drive;
use crate::solve::driven;
use crate::solve::harmonic;
use crate::solve::integrator::{self, SimError, Simulator};
use crate::solve::metrics::{self, Deviation, GROUPS, MeshStats};
use rayon::prelude::*;

use std::time::Instant;

/// Outcome of one operating point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PointStatus {
    /// Solved.
    Ok,
    /// The averaged system has a growing root: no steady state exists.
    Unstable,
    /// Time integration diverged although the averaged system is stable (parametric instability).
    Diverged,
    /// Assembly, eigen-analysis or the solver failed (message in `PointResult::message`).
    Failed,
}

impl PointStatus {
    pub fn as_str(&self) -> &'static str {
        match self {
            PointStatus::Ok => "ok",
            PointStatus::Unstable => "unstable",
            PointStatus::Diverged => "diverged",
            PointStatus::Failed => "failed",
        }
    }
}

/// Mean over the planets of a mesh group and the largest planet's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stat {
    pub mean: f64,
    pub max: f64,
}

impl Stat {
    pub const NAN: Stat = Stat {
        mean: f64::NAN,
        max: f64::NAN,
    };
}

/// Metrics of one mesh group (stage × kind) at one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroupResult {
    pub rms: Stat,
    pub rms_dynamic: Stat,
    /// `mean`: the group deviation S of docs/model.md §10 over all planets and samples;
    /// `max`: the largest single-planet deviation.
    pub deviation: Stat,
    /// σ_H and σ_F at each mesh's peak force [Pa].
    pub contact_stress: Stat,
    pub root_stress: Stat,
    /// Some mesh force of the group goes below zero (the linear model is outside its validity).
    pub contact_loss: bool,
}

impl GroupResult {
    pub const NAN: GroupResult = GroupResult {
        rms: Stat::NAN,
        rms_dynamic: Stat::NAN,
        deviation: Stat::NAN,
        contact_stress: Stat::NAN,
        root_stress: Stat::NAN,
        contact_loss: false,
    };

    pub fn metric(&self, m: Metric) -> Stat {
        match m {
            Metric::Rms => self.rms,
            Metric::RmsDynamic => self.rms_dynamic,
            Metric::Deviation => self.deviation,
            Metric::ContactStress => self.contact_stress,
            Metric::RootStress => self.root_stress,
        }
    }
}

/// One solved operating point.
#[derive(Debug, Clone)]
pub struct PointResult {
    /// Index into `Study::cases`.
    pub case: usize,
    pub speed_rpm: f64,
    pub status: PointStatus,
    /// In the order of `metrics::GROUPS`; NaN unless `status` is `Ok`.
    pub groups: [GroupResult; 4],
    /// Largest Re λ/|λ| of the averaged system (NaN if the analysis failed).
    pub max_relative_growth: f64,
    /// Why the point failed or diverged.
    pub message: Option<String>,
    /// Model-limit notes of the assembly (e.g. the low-speed hold of the film coefficients).
    pub notes: Vec<String>,
    /// The thinnest planet-bearing film at the static loads [m] (NaN: spring-supported planets,
    /// or the point failed before the assembly).
    pub min_film_thickness: f64,
    /// How many film warnings the point's planet bearings raise (part of `notes`).
    pub bearing_warnings: usize,
    /// Wall time of this point [s] (not written to the CSV: it differs run to run).
    pub seconds: f64,
}

impl PointResult {
    /// The `stable` column: the averaged system is stable and (time integration) the response
    /// did not diverge. A failed point counts as stable only if its eigen-analysis said so.
    pub fn stable(&self) -> bool {
        match self.status {
            PointStatus::Ok => true,
            PointStatus::Unstable | PointStatus::Diverged => false,
            PointStatus::Failed => self.max_relative_growth <= modes::INSTABILITY_THRESHOLD,
        }
    }
}

/// All points of one study, case-major then speed: `points[case * speeds.len() + k]`.
#[derive(Debug, Clone)]
pub struct StudyResult {
    pub points: Vec<PointResult>,
}

impl StudyResult {
    pub fn point(&self, study: &Study, case: usize, speed_index: usize) -> &PointResult {
        &self.points[case * study.speeds.len() + speed_index]
    }

    pub fn count(&self, status: PointStatus) -> usize {
        self.points.iter().filter(|p| p.status == status).count()
    }

    pub fn contact_loss_points(&self) -> usize {
        self.points
            .iter()
            .filter(|p| p.groups.iter().any(|g| g.contact_loss))
            .count()
    }

    /// Sum of the point wall times [s] (CPU time spent in the solver, all jobs).
    pub fn solver_seconds(&self) -> f64 {
        self.points.iter().map(|p| p.seconds).sum()
    }
}

/// Number of jobs meaning "all cores".
pub fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Most worker threads of one run (a pool starts all of them at once).
pub const MAX_JOBS: usize = 1024;

fn check_jobs(jobs: usize) -> Result<(), String> {
    if (1..=MAX_JOBS).contains(&jobs) {
        Ok(())
    } else {
        Err(format!(
            "jobs = {jobs} is outside the allowed range: 1 <= jobs <= {MAX_JOBS}"
        ))
    }
}

/// Solves every point of every study on `jobs` threads; `progress` is called once per point
/// as it finishes (from the worker threads).
pub fn run(
    studies: &[Study],
    jobs: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<StudyResult>, String> {
    let never = std::sync::atomic::AtomicBool::new(false);
    run_until(studies, jobs, progress, &never)
        .map(|results| results.expect("a run without a stop flag is never stopped"))
}

/// Like [`run`], stopped when `stop` turns true: the points not yet begun are left out and the
/// run gives `None` (no partial result).
pub fn run_until(
    studies: &[Study],
    jobs: usize,
    progress: &(dyn Fn() + Sync),
    stop: &std::sync::atomic::AtomicBool,
) -> Result<Option<Vec<StudyResult>>, String> {
    check_jobs(jobs)?;
    if let Some(s) = studies
        .iter()
        .find(|s| s.case_offset != 0 || s.cases.len() != s.case_count)
    {
        return Err(format!(
            "study {} was parsed for a chunk (cases {}..{} of {}): run_points runs chunks",
            s.name,
            s.case_offset,
            s.case_offset + s.cases.len(),
            s.case_count
        ));
    }
    // One flat list over all studies so that two cores stay busy across study boundaries.
    let tasks: Vec<(usize, usize, usize)> = studies
        .iter()
        .enumerate()
        .flat_map(|(s, st)| {
            (0..st.cases.len()).flat_map(move |c| (0..st.speeds.len()).map(move |k| (s, c, k)))
        })
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| format!("cannot start {jobs} worker threads: {e}"))?;
    let results: Option<Vec<PointResult>> = pool.install(|| {
        tasks
            .par_iter()
            .map(|&(s, c, k)| {
                if stop.load(std::sync::atomic::Ordering::Relaxed) {
                    return None;
                }
                let r = solve_point(&studies[s], c, studies[s].speeds[k]);
                progress();
                Some(r)
            })
            .collect()
    });
    let Some(mut results) = results else {
        return Ok(None);
    };
    // `collect` keeps the task order; split it back into studies.
    let mut out = Vec::with_capacity(studies.len());
    for st in studies.iter().rev() {
        let rest = results.len() - st.points();
        out.push(StudyResult {
            points: results.split_off(rest),
        });
    }
    out.reverse();
    Ok(Some(out))
}

/// Solves the points `range` of one study (indices in the order of `StudyResult::points`:
/// case-major, then speed) on `jobs` threads: a chunk of a distributed run. The results are
/// those of `run` for the same indices.
pub fn run_points(
    study: &Study,
    range: std::ops::Range<usize>,
    jobs: usize,
) -> Result<Vec<PointResult>, String> {
    check_jobs(jobs)?;
    let n = study.speeds.len();
    let built = study.case_offset * n..(study.case_offset + study.cases.len()) * n;
    if range.start > range.end
        || range.end > study.points()
        || (!range.is_empty() && (range.start < built.start || range.end > built.end))
    {
        return Err(format!(
            "points {}..{} are outside the study's 0..{} or the parsed cases' {}..{}",
            range.start,
            range.end,
            study.points(),
            built.start,
            built.end
        ));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| format!("cannot start {jobs} worker threads: {e}"))?;
    Ok(pool.install(|| {
        range
            .into_par_iter()
            .map(|i| solve_point(study, i / n, study.speeds[i % n]))
            .collect()
    }))
}

/// Solves one operating point of a study; never panics out (a panic becomes `Failed`).
pub fn solve_point(study: &Study, case: usize, speed_rpm: f64) -> PointResult {
    let start = Instant::now();
    let mut result = PointResult {
        case,
        speed_rpm,
        status: PointStatus::Failed,
        groups: [GroupResult::NAN; 4],
        max_relative_growth: f64::NAN,
        message: None,
        notes: vec![],
        min_film_thickness: f64::NAN,
        bearing_warnings: 0,
        seconds: 0.0,
    };
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        solve_inner(study, case, speed_rpm, &mut result)
    }));
    match outcome {
        Ok(Ok((stats, stresses))) => {
            result.status = PointStatus::Ok;
            result.groups = GROUPS
                .map(|(stage, kind)| group_result(&stats, &stresses, stage, kind, study.deviation));
        }
        Ok(Err((status, message))) => {
            result.status = status;
            result.message = message;
        }
        Err(_) => {
            result.status = PointStatus::Failed;
            result.message = Some("the solver panicked".into());
        }
    }
    result.seconds = start.elapsed().as_secs_f64();
    result
}

type PointError = (PointStatus, Option<String>);

fn failed(e: impl ToString) -> PointError {
    (PointStatus::Failed, Some(e.to_string()))
}

fn solve_inner(
    study: &Study,
    case: usize,
    speed_rpm: f64,
    result: &mut PointResult,
) -> Result<(Vec<MeshStats>, Vec<[f64; 2]>), PointError> {
    let c = study.case(case);
    let gb = &c.gearbox;
    let config = ModelConfig {
        planet_support: c.bearing.support(),
        gyroscopic: gb.model.gyroscopic,
        losses: gb.losses().enabled,
        ..ModelConfig::default()
    };
    let op = OperatingPoint::balanced(gb, &config, speed_rpm, c.power.unwrap_or(study.power));
    let sys = assemble(gb, &config, &op).map_err(failed)?;
    result.notes = sys.notes.clone();
    // The planet bearings' film warnings at the static loads (thin film, high ε, high specific load).
    let films = crate::model::film::static_films(gb, &sys);
    result.min_film_thickness = films.min_film_thickness.unwrap_or(f64::NAN);
    result.bearing_warnings = films.warnings.len();
    result.notes.extend(films.warnings);
    // A harmonic-balance answer for an unstable averaged system means nothing (docs/model.md §7.4).
    // The steady solver's modal path has the roots of that system already: no second eigen-solve.
    let steady = match study.solver {
        SolverKind::Steady => Some(harmonic::solve(&sys, study.orders)),
        SolverKind::Time => None,
    };
    let roots = steady
        .as_ref()
        .and_then(|hb| hb.as_ref().ok())
        .and_then(|ss| ss.mean_system_roots());
    let st = modes::stability_reusing(&sys, roots).map_err(failed)?;
    result.max_relative_growth = st.max_relative_growth;
    if st.max_relative_growth > modes::INSTABILITY_THRESHOLD {
        return Err((PointStatus::Unstable, None));
    }
    let stats = match steady {
        Some(hb) => hb
            .map(|ss| with_tooth_contact(&sys, study.orders, &ss, &mut result.notes))
            .map_err(failed),
        None => time_integrated(study, gb, &config, &op, &sys, st.slowest_decay),
    }?;
    // ISO 6336 stresses at each mesh's peak force over the cycle.
    let stresses = stats
        .iter()
        .enumerate()
        .map(|(j, s)| {
            let (contact, root) = stress::mesh_stresses(gb, &sys, j, s.max.abs().max(s.min.abs()));
            [contact, root]
        })
        .collect();
    Ok((stats, stresses))
}

/// The statistics of a linear steady state, or, where it leaves the loaded flank, of the
/// harmonic balance with tooth contact started from it (as `edgt steady`, docs/model.md §9.4);
/// the linear ones with a note where that finds no state.
fn with_tooth_contact(
    sys: &System,
    orders: harmonic::HarmonicOrders,
    linear: &harmonic::SteadyState,
    notes: &mut Vec<String>,
) -> Vec<MeshStats> {
    let stats = linear.mesh_stats(sys);
    if stats.iter().all(|s| s.min >= 0.0) {
        return stats;
    }
    match harmonic::solve_contact(
        sys,
        orders,
        &harmonic::ContactOptions::default(),
        Some(linear),
    ) {
        Ok(contact) => contact.mesh_stats(sys),
        Err(e) => {
            notes.push(format!(
                "{e}; the statistics are the linear steady state's (which leaves the loaded flank)"
            ));
            stats
        }
    }
}

/// Settled, Hann-windowed time integration (the recipe of tests/model/solver_crosscheck.rs).
fn time_integrated(
    study: &Study,
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
    sys: &System,
    decay: f64,
) -> Result<Vec<MeshStats>, PointError> {
    let t = &study.time;
    let settings = integrator::Settings {
        steps_per_period: t.steps_per_period,
        rho_inf: t.rho_inf,
        ..integrator::Settings::default()
    };
    let diverged = |e: SimError| match e {
        SimError::Diverged { time } => (
            PointStatus::Diverged,
            Some(format!("the response diverged at t = {time:.6} s")),
        ),
        other => failed(other),
    };
    let mut sim = Simulator::new(gb, config, settings, op).map_err(diverged)?;
    let settle = metrics::settle_time(decay, t.settle_decays);
    if !settle.is_finite() {
        return Err((
            PointStatus::Failed,
            Some("a mode of the averaged system does not decay: no settled window".into()),
        ));
    }
    if settle > 0.0 {
        sim.advance(settle, |_| {}).map_err(diverged)?;
    }
    let f2 = sys
        .meshes
        .iter()
        .find(|m| m.stage == StageId::Encased)
        .map_or(1.0, |m| m.frequency_hz);
    let window = metrics::HannWindow {
        start: settle,
        length: t.window_periods / f2,
    };
    let drive = Drive::constant([op.input_torque, op.load_torque]);
    driven::run(
        &mut crate::solve::cosim::Stepper::new(sim),
        &drive,
        settle + window.length,
        window,
        |_| {},
    )
    .map(|measured| measured.stats)
    .map_err(diverged)
}

fn group_result(
    stats: &[MeshStats],
    stresses: &[[f64; 2]],
    stage: StageId,
    kind: MeshKind,
    def: Deviation,
) -> GroupResult {
    let group: Vec<&MeshStats> = stats
        .iter()
        .filter(|s| s.stage == stage && s.kind == kind)
        .collect();
    let n = group.len() as f64;
    let stat = |f: &dyn Fn(&MeshStats) -> f64| Stat {
        mean: group.iter().map(|s| f(s)).sum::<f64>() / n,
        max: group.iter().map(|s| f(s)).fold(f64::NEG_INFINITY, f64::max),
    };
    let in_group: Vec<&[f64; 2]> = stats
        .iter()
        .zip(stresses)
        .filter(|(s, _)| s.stage == stage && s.kind == kind)
        .map(|(_, x)| x)
        .collect();
    let stress = |k: usize| Stat {
        mean: in_group.iter().map(|x| x[k]).sum::<f64>() / n,
        max: in_group
            .iter()
            .map(|x| x[k])
            .fold(f64::NEG_INFINITY, f64::max),
    };
    GroupResult {
        contact_stress: stress(0),
        root_stress: stress(1),
        rms: stat(&|s| s.rms),
        rms_dynamic: stat(&|s| s.rms_dynamic),
        deviation: Stat {
            mean: metrics::dynamic_deviation(stats, stage, kind, def),
            max: group
                .iter()
                .map(|s| metrics::dynamic_deviation(std::slice::from_ref(*s), stage, kind, def))
                .fold(f64::NEG_INFINITY, f64::max),
        },
        // Free flight reads 0 in the time integration and the contact balance, a pull < 0 in
        // the linear steady state.
        contact_loss: group.iter().any(|s| s.min <= 0.0),
    }
}
