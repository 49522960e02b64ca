//! The Python extension module `edgt._native` (feature `python`, built by maturin from
//! pyproject.toml): the application's requests (`crate::app`) built from keyword arguments,
//! the command line's entry point and the chunked study runs. The `edgt` Python package
//! (python/edgt) builds the user-facing API on these; its results are the reports the command
//! line renders.
//!
//! Every function releases the GIL while it computes and turns a panic into a Python
//! `RuntimeError` instead of aborting the interpreter. A long run re-acquires the GIL briefly
//! every hundredth of its way to call the progress callback and to let Ctrl-C interrupt it.

use crate::app::{self, Design, HistoryTarget, ModelOptions, Report};
use crate::model::{CarrierSupport, PlanetSupport};
use crate::solve::integrator::{MeshModel, SpeedMode};
use crate::solve::metrics::Deviation;
use crate::study::{self, Study};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use std::path::Path;

/// Runs `f` without the GIL; a panic becomes a RuntimeError.
fn detached<T: Send>(py: Python<'_>, f: impl FnOnce() -> Result<T, String> + Send) -> PyResult<T> {
    let outcome = py.detach(|| std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)));
    match outcome {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(message)) => Err(PyValueError::new_err(message)),
        Err(panic) => {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "unknown panic".into());
            Err(PyRuntimeError::new_err(format!(
                "internal error in edgt: {what}"
            )))
        }
    }
}

/// What a command line or a report gives Python: (status, JSON text, text, notes, error).
type CliAnswer = (u8, Option<String>, String, Vec<String>, Option<String>);

/// [`CliAnswer`] and every study's table (CSV text).
type StudyAnswer = (
    u8,
    Option<String>,
    String,
    Vec<String>,
    Option<String>,
    Vec<String>,
);

/// invoke(args) -> (status, json, text, notes, error)
///
/// Runs one `edgt` command line (the arguments after the program name) exactly as the
/// command-line tool does. `json` is the JSON text of `--json` runs, else None.
#[pyfunction]
fn invoke(py: Python<'_>, args: Vec<String>) -> PyResult<CliAnswer> {
    detached(py, move || {
        let run = crate::cli::invoke(std::iter::once("edgt".to_string()).chain(args));
        Ok((
            run.status,
            run.json.map(|j| j.to_string()),
            run.text,
            run.notes,
            run.error,
        ))
    })
}

/// run_studies(files, jobs=None, out=None, progress=None) -> (status, json, text, notes, error,
/// tables)
///
/// Runs study files as `edgt study` does (the same points and tables; the CSV files and figures
/// only with `out`) and returns the summary report and each study's CSV text. The points are
/// solved on worker threads while this thread, every tenth of a second, re-acquires the GIL to
/// let Ctrl-C interrupt the run and to call `progress` with the fraction of points done (the
/// last call 1.0 when the run completes); an exception of either stops the run before its next
/// points and is raised here, no partial result kept.
#[pyfunction]
#[pyo3(signature = (files, jobs=None, out=None, progress=None))]
fn run_studies(
    py: Python<'_>,
    files: Vec<String>,
    jobs: Option<usize>,
    out: Option<String>,
    progress: Option<Py<PyAny>>,
) -> PyResult<StudyAnswer> {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let fail = |f: app::Failure| {
        let json = serde_json::json!({ "error": f.message }).to_string();
        (
            f.status,
            Some(json),
            String::new(),
            vec![],
            Some(f.message),
            vec![],
        )
    };
    let studies = match py.detach(|| {
        files
            .iter()
            .map(|f| Study::load(Path::new(f)))
            .collect::<Result<Vec<_>, _>>()
    }) {
        Ok(s) => s,
        Err(e) => return Ok(fail(e.into())),
    };
    let total: usize = studies.iter().map(Study::points).sum();
    let request = app::StudyRequest {
        studies,
        jobs,
        out: out.map(Into::into),
    };
    let (done, stop, finished) = (
        AtomicUsize::new(0),
        AtomicBool::new(false),
        AtomicBool::new(false),
    );
    let mut raised = None;
    let mut report = python_progress(progress, &mut raised);
    let outcome = detached(py, || {
        Ok(std::thread::scope(|scope| {
            let worker = scope.spawn(|| {
                let tick = || {
                    done.fetch_add(1, Ordering::Relaxed);
                };
                let outcome = app::study(&request, &tick, &stop);
                finished.store(true, Ordering::Release);
                outcome
            });
            while !finished.load(Ordering::Acquire) {
                std::thread::sleep(std::time::Duration::from_millis(100));
                let fraction = done.load(Ordering::Relaxed) as f64 / total.max(1) as f64;
                if !finished.load(Ordering::Acquire) && !report(fraction.min(1.0)) {
                    stop.store(true, Ordering::Relaxed);
                }
            }
            let outcome = worker.join();
            if matches!(outcome, Ok(Ok(_))) {
                report(1.0);
            }
            outcome
        }))
    })?;
    drop(report);
    if let Some(e) = raised {
        return Err(e);
    }
    match outcome {
        Ok(Ok(r)) => Ok((
            r.report.status,
            Some(r.report.json.to_string()),
            r.report.text,
            r.report.notes,
            None,
            r.tables,
        )),
        Ok(Err(f)) => Ok(fail(f)),
        Err(_) => Err(PyRuntimeError::new_err(
            "internal error in edgt: a study's worker thread panicked",
        )),
    }
}

/// bearing(arguments) -> (status, json, text, notes, error)
///
/// The short-bearing coefficients: `eps`, or all of `diameter`, `width`, `clearance_ratio`,
/// `viscosity`, `speed_rpm` and `load` in `arguments` (SI units, speed in r/min).
#[pyfunction]
fn bearing(py: Python<'_>, arguments: &Bound<'_, PyDict>) -> PyResult<CliAnswer> {
    let args = Arguments { dict: arguments };
    let request = (|| -> Result<app::BearingRequest, String> {
        Ok(app::BearingRequest {
            eps: args.number("eps")?,
            diameter: args.number("diameter")?,
            width: args.number("width")?,
            clearance_ratio: args.number("clearance_ratio")?,
            viscosity: args.number("viscosity")?,
            speed_rpm: args.number("speed_rpm")?,
            load: args.number("load")?,
        })
    })();
    let outcome = match request {
        Ok(r) => detached(py, move || Ok(answer(app::bearing(&r).map(|r| (r, None)))))?,
        Err(message) => answer(Err(app::Failure { message, status: 1 })),
    };
    let (status, json, text, notes, error, _) = outcome;
    Ok((status, json, text, notes, error))
}

/// study_gearbox_path(study_text, source, directory) -> str
///
/// The gearbox file a study file names, resolved as `edgt study` does.
#[pyfunction]
fn study_gearbox_path(
    py: Python<'_>,
    study_text: String,
    source: String,
    directory: String,
) -> PyResult<String> {
    detached(py, move || {
        Study::gearbox_path(&study_text, &source, Path::new(&directory))
            .map(|p| p.display().to_string())
            .map_err(|e| e.to_string())
    })
}

fn parse(
    study_text: &str,
    name: &str,
    source: &str,
    gearbox_file: &str,
    gearbox_text: &str,
    cases: Option<std::ops::Range<usize>>,
) -> Result<Study, String> {
    Study::parse_with_gearbox(
        study_text,
        name,
        source,
        Path::new(gearbox_file),
        gearbox_text,
        cases,
    )
    .map_err(|e| e.to_string())
}

/// study_points(study_text, name, source, gearbox_file, gearbox_text) -> int
///
/// The number of operating points (cases × speeds) of a study given as texts (the study is
/// validated whole: every case's gearbox is built).
#[pyfunction]
fn study_points(
    py: Python<'_>,
    study_text: String,
    name: String,
    source: String,
    gearbox_file: String,
    gearbox_text: String,
) -> PyResult<usize> {
    detached(py, move || {
        parse(
            &study_text,
            &name,
            &source,
            &gearbox_file,
            &gearbox_text,
            None,
        )
        .map(|s| s.points())
    })
}

/// study_rows(study_text, name, source, gearbox_file, gearbox_text, start, end, jobs) -> str
///
/// Solves points start..end of the study on `jobs` threads and returns their CSV rows (no
/// header): the header and every chunk's rows in index order give `edgt study`'s CSV.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn study_rows(
    py: Python<'_>,
    study_text: String,
    name: String,
    source: String,
    gearbox_file: String,
    gearbox_text: String,
    start: usize,
    end: usize,
    jobs: usize,
) -> PyResult<String> {
    detached(py, move || {
        // Only the chunk's cases are built: a chunk costs its points, not the whole design.
        let (first, speeds) = (start, study_speeds(&study_text)?);
        let cases = first / speeds..end.div_ceil(speeds).max(first / speeds + 1);
        let s = parse(
            &study_text,
            &name,
            &source,
            &gearbox_file,
            &gearbox_text,
            Some(cases),
        )?;
        let points = study::run::run_points(&s, start..end, jobs)?;
        Ok(points
            .iter()
            .enumerate()
            .map(|(k, p)| study::csv::point_rows(&s, start + k, p))
            .collect())
    })
}

/// The number of speeds of a study text (its points are case-major, then speed).
fn study_speeds(study_text: &str) -> Result<usize, String> {
    Study::speed_count(study_text).map_err(|e| e.to_string())
}

/// The built-in reference gearbox file (TOML text).
#[pyfunction]
fn reference_gearbox() -> &'static str {
    crate::model::params::REFERENCE_TOML
}

/// The CSV header of a study table.
#[pyfunction]
fn study_header() -> String {
    study::csv::COLUMNS.join(",")
}

/// The keyword arguments of a request, read by their Python names; a value of the wrong type
/// is refused by name.
struct Arguments<'a, 'py> {
    dict: &'a Bound<'py, PyDict>,
}

impl<'py> Arguments<'_, 'py> {
    fn get(&self, name: &str) -> Result<Option<Bound<'py, PyAny>>, String> {
        let value = self.dict.get_item(name).map_err(|e| e.to_string())?;
        Ok(value.filter(|v| !v.is_none()))
    }

    fn refuse(name: &str, value: &Bound<'py, PyAny>, wanted: &str) -> String {
        let shown = value
            .repr()
            .map(|r| r.to_string())
            .unwrap_or_else(|_| "?".into());
        format!("{name} = {shown} is outside the allowed range: {wanted}")
    }

    fn number(&self, name: &str) -> Result<Option<f64>, String> {
        self.get(name)?
            .map(|v| {
                if v.is_instance_of::<pyo3::types::PyBool>() {
                    return Err(Self::refuse(name, &v, "a number"));
                }
                v.extract::<f64>()
                    .map_err(|_| Self::refuse(name, &v, "a number"))
            })
            .transpose()
    }

    fn integer(&self, name: &str) -> Result<Option<i64>, String> {
        self.get(name)?
            .map(|v| {
                if v.is_instance_of::<pyo3::types::PyBool>() {
                    return Err(Self::refuse(name, &v, "an integer"));
                }
                v.extract::<i64>()
                    .map_err(|_| Self::refuse(name, &v, "an integer"))
            })
            .transpose()
    }

    fn flag(&self, name: &str) -> Result<Option<bool>, String> {
        self.get(name)?
            .map(|v| {
                v.extract::<bool>()
                    .map_err(|_| Self::refuse(name, &v, "True or False (a bool, not a string)"))
            })
            .transpose()
    }

    fn text(&self, name: &str) -> Result<Option<String>, String> {
        self.get(name)?
            .map(|v| {
                v.extract::<String>()
                    .map_err(|_| Self::refuse(name, &v, "a string"))
            })
            .transpose()
    }

    /// One of `choices` (by its name), if given.
    fn choice<T: Copy>(&self, name: &str, choices: &[(&str, T)]) -> Result<Option<T>, String> {
        let Some(word) = self.text(name)? else {
            return Ok(None);
        };
        choices
            .iter()
            .find(|(n, _)| *n == word)
            .map(|&(_, v)| Some(v))
            .ok_or_else(|| {
                let names: Vec<&str> = choices.iter().map(|(n, _)| *n).collect();
                format!(
                    "{name} = '{word}' is not one of the allowed values: {}",
                    names.join(", ")
                )
            })
    }

    fn model(&self) -> Result<ModelOptions, String> {
        let supports = [
            ("journal", PlanetSupport::Journal),
            ("spring", PlanetSupport::Spring),
        ];
        let carriers = [
            ("journal", CarrierSupport::Journal),
            ("spring", CarrierSupport::Spring),
        ];
        let defaults = ModelOptions::default();
        Ok(ModelOptions {
            speed_rpm: self.number("speed_rpm")?,
            power_kw: self.number("power_kw")?,
            planet_support: self.choice("bearing", &supports)?,
            carrier_support: self
                .choice("carrier_bearing", &carriers)?
                .unwrap_or(defaults.carrier_support),
            gyroscopic: self.flag("gyroscopic")?.unwrap_or(defaults.gyroscopic),
            input_inertia: self
                .number("input_inertia")?
                .unwrap_or(defaults.input_inertia),
            output_inertia: self
                .number("output_inertia")?
                .unwrap_or(defaults.output_inertia),
        })
    }

    fn deviation(&self) -> Result<Option<Deviation>, String> {
        self.choice(
            "deviation",
            &[
                ("rms", Deviation::Rms),
                ("mean-abs", Deviation::MeanAbs),
                ("absolute", Deviation::Absolute),
            ],
        )
    }
}

/// What a request gives Python: (status, JSON text, text, notes, error, history), the history
/// as (column names, the columns' samples as little-endian f64, column after column).
type Answer = (
    u8,
    Option<String>,
    String,
    Vec<String>,
    Option<String>,
    Option<(Vec<String>, Vec<u8>)>,
);

/// [`Answer`] with the history's samples as Python `bytes`.
type PyAnswer = (
    u8,
    Option<String>,
    String,
    Vec<String>,
    Option<String>,
    Option<(Vec<String>, Py<PyBytes>)>,
);

fn answer(outcome: Result<(Report, Option<app::History>), app::Failure>) -> Answer {
    match outcome {
        Ok((report, history)) => (
            report.status,
            Some(report.json.to_string()),
            report.text,
            report.notes,
            None,
            history.map(|h| {
                let bytes = h
                    .columns
                    .iter()
                    .flatten()
                    .flat_map(|v| v.to_le_bytes())
                    .collect();
                (h.names, bytes)
            }),
        ),
        Err(f) => (
            f.status,
            Some(serde_json::json!({ "error": f.message }).to_string()),
            String::new(),
            vec![],
            Some(f.message),
            None,
        ),
    }
}

/// A request built from Python's arguments.
enum Request {
    Statics(app::StaticsRequest),
    Modes(app::ModesRequest),
    Matrices(app::MatricesRequest),
    Steady(app::SteadyRequest),
    Simulate(Box<app::SimulateRequest>),
    Campbell(app::CampbellRequest),
}

fn request(command: &str, design: Design, args: &Arguments) -> Result<Request, String> {
    if command == "campbell" {
        return campbell_request(design, args).map(Request::Campbell);
    }
    let model = args.model()?;
    Ok(match command {
        "static" => Request::Statics(app::StaticsRequest {
            design,
            model,
            explain: false,
        }),
        "modes" => Request::Modes(app::ModesRequest { design, model }),
        "matrices" => Request::Matrices(app::MatricesRequest { design, model }),
        "steady" => {
            let harmonics = match args.get("harmonics")? {
                None => (8, 8),
                Some(v) => v.extract::<(i64, i64)>().map_err(|_| {
                    Arguments::refuse("harmonics", &v, "two integers (P, Q), each >= 1")
                })?,
            };
            Request::Steady(app::SteadyRequest {
                design,
                model,
                harmonics,
                deviation: args.deviation()?.unwrap_or_default(),
            })
        }
        "simulate" => {
            let duration = args.number("duration")?.unwrap_or(0.05);
            let mut r = app::SimulateRequest::new(design, duration);
            r.model = model;
            r.settle = args.number("settle")?;
            if let Some(n) = args.integer("steps_per_period")? {
                r.steps_per_period = usize::try_from(n).map_err(|_| {
                    format!("steps_per_period = {n} is outside the allowed range: at least 1")
                })?;
            }
            r.rho_inf = args.number("rho_inf")?.unwrap_or(r.rho_inf);
            r.speed_mode = args
                .choice(
                    "speed_mode",
                    &[
                        ("prescribed", SpeedMode::Prescribed),
                        ("free", SpeedMode::Free),
                    ],
                )?
                .unwrap_or(r.speed_mode);
            r.mesh_model = args
                .choice(
                    "mesh_model",
                    &[
                        ("resolved", MeshModel::Resolved),
                        ("averaged", MeshModel::Averaged),
                    ],
                )?
                .unwrap_or(r.mesh_model);
            r.deviation = args.deviation()?.unwrap_or(r.deviation);
            if args.flag("history")?.unwrap_or(true) {
                r.history = HistoryTarget::Columns;
            }
            r.history_interval = args.number("history_interval")?;
            r.input_torque = args.number("input_torque")?;
            r.load_torque = args.number("load_torque")?;
            r.schedule = args.text("schedule")?.map(Into::into);
            r.propeller = args.number("propeller")?.unwrap_or(r.propeller);
            r.control_interval = args
                .number("control_interval")?
                .unwrap_or(r.control_interval);
            r.max_speed_rpm = args.number("max_speed_rpm")?;
            Request::Simulate(Box::new(r))
        }
        other => return Err(format!("no analysis named {other:?}")),
    })
}

/// `campbell`'s arguments: `speeds_rpm` (from, to, step), `power_kw`, `bearing`, `orders`,
/// `out`.
fn campbell_request(design: Design, args: &Arguments) -> Result<app::CampbellRequest, String> {
    let grid = match args.get("speeds_rpm")? {
        None => "500:6000:25".to_string(),
        Some(v) => {
            let (from, to, step) = v.extract::<(f64, f64, f64)>().map_err(|_| {
                Arguments::refuse("speeds_rpm", &v, "three numbers (from, to, step) [r/min]")
            })?;
            // The grid's own syntax: Rust's shortest round-trip text of each number.
            format!("{from}:{to}:{step}")
        }
    };
    let orders = args.integer("orders")?.unwrap_or(3);
    Ok(app::CampbellRequest {
        design,
        speeds_rpm: app::speed_grid(&grid).map_err(|f| f.message)?,
        power_kw: args.number("power_kw")?,
        planet_support: args.choice(
            "bearing",
            &[
                ("journal", PlanetSupport::Journal),
                ("spring", PlanetSupport::Spring),
            ],
        )?,
        orders: usize::try_from(orders)
            .map_err(|_| format!("orders = {orders} is outside the allowed range 1 to 10"))?,
        out: args.text("out")?.map(Into::into),
    })
}

/// The progress callback of a run under Python: every call re-acquires the GIL, lets Python
/// handle its signals (Ctrl-C) and calls `callback`; an exception stops the run and is kept in
/// `raised` to be raised when the run is over.
fn python_progress(
    callback: Option<Py<PyAny>>,
    raised: &mut Option<PyErr>,
) -> impl FnMut(f64) -> bool + '_ {
    move |fraction| {
        if raised.is_some() {
            return false;
        }
        let outcome = Python::attach(|py| -> PyResult<()> {
            py.check_signals()?;
            if let Some(cb) = &callback {
                cb.call1(py, (fraction,))?;
            }
            Ok(())
        });
        match outcome {
            Ok(()) => true,
            Err(e) => {
                *raised = Some(e);
                false
            }
        }
    }
}

/// run(command, design_text, overrides, arguments, progress=None) -> (status, json, text,
/// notes, error, history)
///
/// Runs one analysis ("static", "modes", "matrices", "steady", "simulate", "campbell") of the
/// design given
/// as a gearbox file's text and its overrides (`path=value`), with the keyword arguments of
/// the Python API in `arguments`. `progress` (a callable, for `simulate` and `campbell`) is called with the
/// fraction done; an exception it raises (or Ctrl-C) stops the run and is raised here, the
/// partial result discarded. `history` is (column names, little-endian f64 bytes, column after
/// column) for a simulation that keeps its histories, else None.
#[pyfunction]
#[pyo3(signature = (command, design_text, overrides, arguments, progress=None))]
fn run(
    py: Python<'_>,
    command: &str,
    design_text: String,
    overrides: Vec<String>,
    arguments: &Bound<'_, PyDict>,
    progress: Option<Py<PyAny>>,
) -> PyResult<PyAnswer> {
    let design = Design::text(design_text).with_overrides(overrides);
    let request = match request(command, design, &Arguments { dict: arguments }) {
        Ok(r) => r,
        Err(message) => {
            let (status, json, text, notes, error, _) =
                answer(Err(app::Failure { message, status: 1 }));
            return Ok((status, json, text, notes, error, None));
        }
    };
    let mut raised = None;
    let outcome = detached(py, || {
        let outcome = match &request {
            Request::Statics(r) => app::statics(r).map(|r| (r, None)),
            Request::Modes(r) => app::modes(r).map(|r| (r, None)),
            Request::Matrices(r) => app::matrices(r).map(|r| (r, None)),
            Request::Steady(r) => app::steady(r).map(|r| (r, None)),
            Request::Simulate(r) => {
                let mut report = python_progress(progress, &mut raised);
                app::simulate(r, Some(&mut report))
            }
            Request::Campbell(r) => {
                let mut report = python_progress(progress, &mut raised);
                app::campbell(r, Some(&mut report)).map(|r| (r, None))
            }
        };
        Ok(answer(outcome))
    })?;
    if let Some(e) = raised {
        return Err(e);
    }
    let (status, json, text, notes, error, history) = outcome;
    let history = history.map(|(names, bytes)| (names, PyBytes::new(py, &bytes).unbind()));
    Ok((status, json, text, notes, error, history))
}

/// The extension module.
#[pymodule]
#[pyo3(name = "_native")]
fn native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(invoke, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(run_studies, m)?)?;
    m.add_function(wrap_pyfunction!(bearing, m)?)?;
    m.add_function(wrap_pyfunction!(study_gearbox_path, m)?)?;
    m.add_function(wrap_pyfunction!(study_points, m)?)?;
    m.add_function(wrap_pyfunction!(study_rows, m)?)?;
    m.add_function(wrap_pyfunction!(study_header, m)?)?;
    m.add_function(wrap_pyfunction!(reference_gearbox, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
