//! `study`: parameter studies (`studies/*.toml`, schema in studies/README.md) → one tidy CSV and
//! one four-panel figure (PNG and SVG) per study, with a progress bar on a terminal.

use crate::app;
use crate::cli::Failure;
use crate::cli::options::StudyArgs;
use crate::cli::output::Output;
use crate::study::{Study, definition};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// `studies/` of the current folder, else of the package this binary was built from.
fn shipped() -> Result<Vec<PathBuf>, Failure> {
    let here = PathBuf::from("studies");
    let dir = if here.is_dir() {
        here
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("studies")
    };
    Ok(definition::study_files(&dir)?)
}

fn progress_bar(total: usize) -> Option<indicatif::ProgressBar> {
    // Only for a person watching: logs and pipes stay clean.
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(total as u64);
    let style = indicatif::ProgressStyle::with_template(
        "{elapsed_precise} [{bar:30}] {pos}/{len} points, {rate}, {eta} left",
    )
    .ok()?
    .with_key(
        "rate",
        |s: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.0}/s", s.per_sec());
        },
    )
    .progress_chars("=> ");
    bar.set_style(style);
    Some(bar)
}

pub fn study(a: &StudyArgs) -> Result<Output, Failure> {
    let files = if a.all { shipped()? } else { a.files.clone() };
    // Every study is validated before any point is solved.
    let studies = files
        .iter()
        .map(|f| Study::load(f))
        .collect::<Result<Vec<_>, _>>()?;
    let total: usize = studies.iter().map(Study::points).sum();
    let bar = progress_bar(total);
    let request = app::StudyRequest {
        studies,
        jobs: a.jobs,
        out: Some(a.out.clone()),
    };
    let tick = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    let outcome = app::study(&request, &tick, &AtomicBool::new(false));
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    outcome.map(|r| r.report)
}
