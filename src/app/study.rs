//! `study`: parameter studies (`studies/*.toml`, schema in studies/README.md) → one tidy table
//! per study, and where asked its CSV file and four-panel figure (PNG and SVG).

use super::{Failure, Report, to_json};
use crate::study::{self, PointStatus, Study, run};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// `edgt study`: parsed studies (each with its design), run together.
#[derive(Debug, Clone)]
pub struct StudyRequest {
    pub studies: Vec<Study>,
    /// Worker threads; default: all cores. The results do not depend on it.
    pub jobs: Option<usize>,
    /// A folder for {study}.csv, {study}.png and {study}.svg (created if missing); None
    /// writes nothing.
    pub out: Option<PathBuf>,
}

/// The summary report and every study's table (the CSV text, header included).
#[derive(Debug, Clone)]
pub struct StudyReport {
    pub report: Report,
    pub tables: Vec<String>,
}

/// The run of the studies: what `study --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudySummary {
    pub studies: Vec<StudyRun>,
    /// Points of all studies, worker threads, wall time [s] and points per wall second.
    pub points: usize,
    pub jobs: usize,
    pub wall_seconds: f64,
    pub points_per_second: f64,
    /// The folder the files went to (null: none written).
    pub out: Option<String>,
    pub notes: Vec<String>,
}

/// One study's run: what it is, how its points ended, and its files (null: none written).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyRun {
    pub name: String,
    pub file: String,
    pub title: String,
    pub gearbox: String,
    pub solver: &'static str,
    /// The varied design parameter (null: none).
    pub parameter: Option<String>,
    pub cases: Vec<CaseReport>,
    pub speeds: usize,
    pub points: usize,
    pub unstable: usize,
    pub diverged: usize,
    pub failed: usize,
    pub contact_loss_points: usize,
    pub solver_seconds: f64,
    pub csv: Option<String>,
    pub png: Option<String>,
    pub svg: Option<String>,
}

/// One case of a study: its planet bearings and the parameter's value (null: not varied).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseReport {
    pub bearing: &'static str,
    pub value: Option<String>,
    pub label: String,
}

/// Runs the studies; `tick` hears every point as it is solved (from the worker threads), and
/// when `stop` turns true the run ends before its next points with status
/// [`super::INTERRUPTED`] (no partial result).
pub fn study(
    a: &StudyRequest,
    tick: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Result<StudyReport, Failure> {
    let studies = &a.studies;
    for (i, s) in studies.iter().enumerate() {
        if let Some(other) = studies[..i].iter().find(|o| o.name == s.name) {
            return Err(format!(
                "{} and {} would both write {}.csv: give study files with distinct names",
                other.source, s.source, s.name
            )
            .into());
        }
    }
    let jobs = a.jobs.unwrap_or_else(run::default_jobs);
    if jobs == 0 {
        return Err("--jobs = 0 is outside the allowed range: at least 1".into());
    }
    if let Some(out) = &a.out {
        std::fs::create_dir_all(out)
            .map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    }

    let total: usize = studies.iter().map(Study::points).sum();
    let start = Instant::now();
    let Some(results) = run::run_until(studies, jobs, tick, stop)? else {
        return Err(Failure {
            message: "the study was interrupted".into(),
            status: super::INTERRUPTED,
        });
    };
    let wall = start.elapsed().as_secs_f64();

    let mut text = String::new();
    let mut summaries = Vec::new();
    let mut tables = Vec::new();
    let mut notes = Vec::new();
    for (s, r) in studies.iter().zip(&results) {
        if s.default_power {
            notes.push(format!(
                "{}: no power_kw, and the gearbox file has no [rating]: the default rating's {} kW is used",
                s.name,
                s.power / 1e3
            ));
        }
        let table = study::csv::render(s, r);
        // Written where the request asks for files: the CSV and the figures.
        let files = match &a.out {
            Some(out) => {
                let stem = out.join(&s.name);
                let csv = stem.with_extension("csv");
                std::fs::write(&csv, &table).map_err(|source| study::csv::CsvError::Write {
                    path: csv.clone(),
                    source,
                })?;
                study::plot::write(&stem, s, r)?;
                Some([csv, stem.with_extension("png"), stem.with_extension("svg")])
            }
            None => None,
        };
        tables.push(table);
        let unstable = r.count(PointStatus::Unstable);
        let diverged = r.count(PointStatus::Diverged);
        let failed = r.count(PointStatus::Failed);
        let contact = r.contact_loss_points();
        match &files {
            Some([csv, png, svg]) => writeln!(
                text,
                "{}: {} points ({unstable} unstable, {diverged} diverged, {failed} failed, {contact} with contact loss) -> {}, {}, {}",
                s.name,
                s.points(),
                csv.display(),
                png.display(),
                svg.display()
            ),
            None => writeln!(
                text,
                "{}: {} points ({unstable} unstable, {diverged} diverged, {failed} failed, {contact} with contact loss)",
                s.name,
                s.points(),
            ),
        }
        .unwrap();
        for p in r.points.iter().filter(|p| p.message.is_some()).take(5) {
            notes.push(format!(
                "{} ({}, {} r/min): {} — {}",
                s.name,
                s.cases[p.case].label,
                p.speed_rpm,
                p.status.as_str(),
                p.message.as_deref().unwrap_or("")
            ));
        }
        let mut model_notes: Vec<&String> = r.points.iter().flat_map(|p| &p.notes).collect();
        model_notes.sort();
        model_notes.dedup();
        if let Some(first) = model_notes.first() {
            notes.push(format!(
                "{}: {} distinct model notes, e.g. {first}",
                s.name,
                model_notes.len()
            ));
        }
        summaries.push(StudyRun {
            name: s.name.clone(),
            file: s.source.clone(),
            title: s.title.clone(),
            gearbox: s.gearbox_file.display().to_string(),
            solver: s.solver.as_str(),
            parameter: (!s.parameter.is_empty()).then(|| s.parameter.clone()),
            cases: s
                .cases
                .iter()
                .map(|c| CaseReport {
                    bearing: c.bearing.as_str(),
                    value: c.value.clone(),
                    label: c.label.clone(),
                })
                .collect(),
            speeds: s.speeds.len(),
            points: s.points(),
            unstable,
            diverged,
            failed,
            contact_loss_points: contact,
            solver_seconds: r.solver_seconds(),
            csv: files.as_ref().map(|f| f[0].display().to_string()),
            png: files.as_ref().map(|f| f[1].display().to_string()),
            svg: files.as_ref().map(|f| f[2].display().to_string()),
        });
    }
    let rate = total as f64 / wall;
    writeln!(
        text,
        "{total} points in {wall:.2} s ({rate:.1} points/s) on {jobs} job{}",
        if jobs == 1 { "" } else { "s" }
    )
    .unwrap();
    let summary = StudySummary {
        studies: summaries,
        points: total,
        jobs,
        wall_seconds: wall,
        points_per_second: rate,
        out: a.out.as_ref().map(|out| out.display().to_string()),
        notes,
    };
    let report = Report {
        text,
        json: to_json(&summary),
        notes: summary.notes,
        status: 0,
    };
    Ok(StudyReport { report, tables })
}
