//! The study file (TOML) and its validation.
//!
//! A study names a gearbox file, a speed grid, the power, the planet-bearing model(s), at most one
//! parameter to vary (a dotted path of the gearbox file, values in that file's units), the
//! metrics and the solver. Everything is checked before any point is solved: the parameter path
//! must exist in the gearbox file (checked with `apply_override` on the parsed TOML, the same
//! function `--set` uses) and every value must give a valid gearbox, so a typo fails in
//! milliseconds with the field named instead of after minutes of solving.
//!
//! The schema is documented in `studies/README.md`.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use crate::model::load::apply_override;
use crate::model::params::{Gearbox, ParamError, Rating};
use crate::model::{MeshKind, PlanetSupport};
use crate::solve::harmonic::{HarmonicOrders, MAX_ORDER};
use crate::solve::metrics::Deviation;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Most operating points one study may have (a guard against a mistyped step).
pub const MAX_POINTS: usize = 100_000;

/// A study that cannot be used, with the file it came from.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {error}")]
pub struct StudyError {
    pub file: String,
    #[source]
    pub error: DefinitionError,
}

/// What is wrong with a study file (`StudyError` adds the file's name).
#[derive(Debug, thiserror::Error)]
pub enum DefinitionError {
    /// Every problem the schema check found (fields, types, ranges), in file order.
    #[error("{}", problems_text(.0))]
    Schema(Vec<crate::model::schema::Problem>),
    #[error("cannot read the study file: {source}")]
    ReadStudy {
        #[source]
        source: std::io::Error,
    },
    /// Not TOML, or not the study schema (unknown or missing fields, wrong types).
    #[error("{source}")]
    Syntax {
        #[source]
        source: toml::de::Error,
    },
    #[error(
        "gearbox = '{name}' not found (looked for {}); a relative path starts at the study \
         file's folder, then at the package root",
        and_list(.tried)
    )]
    GearboxNotFound { name: String, tried: Vec<PathBuf> },
    #[error("cannot read the gearbox file {path}: {source}")]
    ReadGearbox {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("gearbox file {path}: {source}")]
    GearboxSyntax {
        path: PathBuf,
        #[source]
        source: toml::de::Error,
    },
    #[error("power_kw = {value} is outside the allowed range: finite and > 0")]
    Power { value: f64 },
    #[error("speed.from = {from} r/min is outside the allowed range: finite and > 0")]
    SpeedFrom { from: f64 },
    #[error(
        "speed.to = {to} r/min is outside the allowed range: finite and >= speed.from = {from}"
    )]
    SpeedTo { to: f64, from: f64 },
    #[error("speed.step = {step} r/min is outside the allowed range: finite and > 0")]
    SpeedStep { step: f64 },
    /// `speeds` is the number of grid points (as computed, a whole number).
    #[error(
        "speed range {from} to {to} r/min in steps of {step} has {speeds} speeds, more than {MAX_POINTS}"
    )]
    TooManySpeeds {
        from: f64,
        to: f64,
        step: f64,
        speeds: f64,
    },
    #[error("{field} is empty: give at least one")]
    EmptyList { field: &'static str },
    #[error("{field} lists '{name}' twice")]
    Duplicate { field: &'static str, name: String },
    #[error("deviation = '{value}' is not one of 'rms', 'mean-abs', 'absolute'")]
    Deviation { value: String },
    #[error("harmonics = [{p}, {q}] is outside the allowed range 1 to {MAX_ORDER} each")]
    Harmonics { p: usize, q: usize },
    #[error("time.steps_per_period = {value} is outside the allowed range 2 to 10000")]
    StepsPerPeriod { value: usize },
    #[error("time.rho_inf = {value} is outside the allowed range 0 to 1")]
    RhoInf { value: f64 },
    #[error("time.settle_decays = {value} is outside the allowed range: finite and >= 0")]
    SettleDecays { value: f64 },
    #[error("time.window_periods = {value} is outside the allowed range: finite and >= 1")]
    WindowPeriods { value: f64 },
    #[error("plot.metric = '{}' is not in metrics", .metric.as_str())]
    PlotMetric { metric: Metric },
    #[error("set[{index}] = '{assignment}': {source} in {gearbox}")]
    Set {
        index: usize,
        assignment: String,
        gearbox: PathBuf,
        #[source]
        source: ParamError,
    },
    #[error(
        "vary.path is empty: give a dotted parameter path such as \
         differential.planet_bearing.clearance_ratio"
    )]
    VaryPathEmpty,
    #[error("vary.values is empty: give at least one value of {path}")]
    VaryValuesEmpty { path: String },
    #[error("vary.values[{index}] = {value} is not a finite number, a boolean or a string")]
    VaryValue { index: usize, value: toml::Value },
    #[error("vary.values lists {value} twice")]
    VaryDuplicate { value: String },
    #[error(
        "vary.path = '{path}': {source} in {gearbox} (paths are dotted TOML keys, e.g. \
         differential.planet_bearing.clearance_ratio)"
    )]
    VaryPath {
        path: String,
        gearbox: PathBuf,
        #[source]
        source: ParamError,
    },
    #[error("vary.scale = {scale} is outside the allowed range: finite and non-zero")]
    VaryScale { scale: f64 },
    #[error("give at most one of [vary], [grid] and [sample]")]
    DesignConflict,
    #[error("{source}")]
    Design {
        #[source]
        source: super::design::DesignError,
    },
    /// A design path that is not a field of the gearbox file.
    #[error("{what}.\"{path}\" is not a parameter of {gearbox}: {source}")]
    DesignPath {
        what: &'static str,
        path: String,
        gearbox: PathBuf,
        #[source]
        source: ParamError,
    },
    #[error("design point {index} ({assignments}) gives an invalid gearbox: {source}")]
    InvalidDesignPoint {
        index: usize,
        assignments: String,
        #[source]
        source: ParamError,
    },
    #[error(
        "design point {index}: power_kw = {value} is outside the allowed range: a finite power > 0"
    )]
    DesignPower { index: usize, value: String },
    /// The gearbox with the fixed overrides and one value of `[vary]` is not valid.
    #[error("vary.values[{index}] = {value} gives an invalid gearbox: {source}")]
    InvalidCase {
        index: usize,
        value: String,
        #[source]
        source: ParamError,
    },
    /// The gearbox with the fixed overrides is not valid.
    #[error("gearbox {gearbox}: {source}")]
    InvalidGearbox {
        gearbox: PathBuf,
        #[source]
        source: ParamError,
    },
}

/// `a and b and c`.
fn and_list(paths: &[PathBuf]) -> String {
    let list: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    list.join(" and ")
}

/// Why the study files of a folder cannot be listed.
#[derive(Debug, thiserror::Error)]
pub enum StudyFilesError {
    #[error("cannot list {dir}: {source}")]
    List {
        dir: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("no study files (*.toml) in {dir}")]
    Empty { dir: PathBuf },
}

/// Planet-bearing model of both stages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Bearing {
    /// Oil-film journal bearings (the paper's model).
    Journal,
    /// Isotropic springs `model.planet_spring_stiffness` (the paper's comparison model).
    Spring,
}

impl Bearing {
    pub fn as_str(&self) -> &'static str {
        match self {
            Bearing::Journal => "journal",
            Bearing::Spring => "spring",
        }
    }

    pub fn support(&self) -> PlanetSupport {
        match self {
            Bearing::Journal => PlanetSupport::Journal,
            Bearing::Spring => PlanetSupport::Spring,
        }
    }
}

/// A metric of one mesh group (stage × kind); each has a `mean` and a `max` statistic (CSV).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// RMS mesh force sqrt(mean(F²)) [N]: mean over the planets, largest planet.
    Rms,
    /// RMS of the dynamic part sqrt(mean((F − F̄)²)) [N]: mean over the planets, largest planet.
    RmsDynamic,
    /// Dynamic deviation S_e / S_i (docs/model.md §10): the group value over all planets, and the
    /// largest single-planet value.
    Deviation,
    /// ISO 6336-2 contact stress at each mesh's peak force over the cycle [Pa]: mean over the
    /// planets, largest planet.
    ContactStress,
    /// ISO 6336-3 root stress (the larger of the mesh's external gears) at the peak force [Pa].
    RootStress,
}

impl Metric {
    pub fn as_str(&self) -> &'static str {
        match self {
            Metric::Rms => "rms",
            Metric::RmsDynamic => "rms_dynamic",
            Metric::Deviation => "deviation",
            Metric::ContactStress => "contact_stress",
            Metric::RootStress => "root_stress",
        }
    }

    /// Unit written to the CSV (`1` = dimensionless).
    pub fn unit(&self, deviation: Deviation) -> &'static str {
        match (self, deviation) {
            (Metric::Deviation, Deviation::Rms | Deviation::MeanAbs) => "1",
            (Metric::ContactStress | Metric::RootStress, _) => "Pa",
            _ => "N",
        }
    }

    /// Words for a figure's subtitle.
    pub fn description(&self) -> &'static str {
        match self {
            Metric::Rms => "RMS mesh force",
            Metric::RmsDynamic => "dynamic RMS mesh force (RMS of F minus its mean)",
            Metric::Deviation => "dynamic deviation S_e / S_i (docs/model.md §10)",
            Metric::ContactStress => "ISO 6336-2 contact stress at the peak mesh force",
            Metric::RootStress => "ISO 6336-3 root stress at the peak mesh force",
        }
    }

    /// Axis label of a plot panel.
    pub fn axis_label(&self, kind: MeshKind, deviation: Deviation) -> String {
        match self {
            Metric::Rms => "RMS mesh force [N]".into(),
            Metric::RmsDynamic => "dynamic RMS mesh force [N]".into(),
            Metric::ContactStress => "contact stress [Pa]".into(),
            Metric::RootStress => "root stress [Pa]".into(),
            Metric::Deviation => {
                let s = match kind {
                    MeshKind::External => "S_e",
                    MeshKind::Internal => "S_i",
                };
                match deviation {
                    Deviation::Absolute => format!("dynamic deviation {s} [N]"),
                    _ => format!("dynamic deviation {s} [-]"),
                }
            }
        }
    }
}

/// The solver of every operating point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverKind {
    /// Harmonic-balance steady state (`solve::harmonic`), the paper's Fourier-series method.
    #[default]
    Steady,
    /// Time integration (`solve::integrator`) from the static state, settled, Hann window.
    Time,
}

impl SolverKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            SolverKind::Steady => "steady",
            SolverKind::Time => "time",
        }
    }
}

/// Which statistic of a metric the figure shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Statistic {
    #[default]
    Mean,
    Max,
}

impl Statistic {
    pub fn as_str(&self) -> &'static str {
        match self {
            Statistic::Mean => "mean",
            Statistic::Max => "max",
        }
    }
}

/// Time-integration settings (`solver = "time"`), the recipe of tests/model/solver_crosscheck.rs.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TimeSettings {
    /// Integrator steps per period of the resolved frequency.
    pub steps_per_period: usize,
    /// High-frequency spectral radius of generalized-α.
    pub rho_inf: f64,
    /// Settling time in decay times of the slowest damped mode (decision 11: ≥ 10).
    pub settle_decays: f64,
    /// Length of the Hann-weighted averaging window in encased mesh periods.
    pub window_periods: f64,
}

impl Default for TimeSettings {
    fn default() -> Self {
        TimeSettings {
            steps_per_period: 16,
            rho_inf: 0.9,
            settle_decays: 10.0,
            window_periods: 200.0,
        }
    }
}

/// What the figure shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotSpec {
    pub metric: Metric,
    pub statistic: Statistic,
}

/// The varied parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// Dotted path in the gearbox file, e.g. `differential.planet_bearing.clearance_ratio`.
    pub path: String,
    /// Legend symbol (default: the last path element).
    pub label: String,
    /// Legend unit after scaling (default: none).
    pub unit: String,
    /// Legend value = file value × scale (e.g. 1000 to show a clearance ratio in ‰).
    pub scale: f64,
}

/// One curve: a bearing model and, if the study varies a parameter, one of its values.
#[derive(Debug, Clone)]
pub struct Case {
    pub bearing: Bearing,
    /// The value as written to the CSV, in the gearbox file's units (None without `[vary]`,
    /// `[grid]` or `[sample]`; a design point's values joined by `;` in the order of its paths).
    pub value: Option<String>,
    /// Legend text, e.g. `ψ = 0.5 ‰` or `ψ = 0.5 ‰, spring`.
    pub label: String,
    /// The validated gearbox of this case (fixed overrides and the value applied).
    pub gearbox: Gearbox,
    /// The case's own transmitted power [W] (a design axis `power_kw`), else the study's.
    pub power: Option<f64>,
}

/// A validated study, ready to run.
#[derive(Debug, Clone)]
pub struct Study {
    /// File stem: output files are `{name}.csv`, `{name}.png`, `{name}.svg`.
    pub name: String,
    /// The study file as given.
    pub source: String,
    pub title: String,
    /// The gearbox file used.
    pub gearbox_file: PathBuf,
    /// Transmitted power [W].
    pub power: f64,
    /// Whether `power` is the default rating (no `power_kw`, a gearbox file without `[rating]`).
    pub default_power: bool,
    /// Input speeds [r/min], ascending.
    pub speeds: Vec<f64>,
    pub vary: Option<Vary>,
    /// The CSV's `parameter` column: the varied path, or the design's paths joined by `;`
    /// (empty without either).
    pub parameter: String,
    /// Global index of `cases[0]` and the number of all cases: 0 and `cases.len()` unless
    /// parsed for a chunk (`parse_with_gearbox` with `cases`).
    pub case_offset: usize,
    pub case_count: usize,
    /// Curves, bearing-major then value order as listed in the file.
    pub cases: Vec<Case>,
    pub metrics: Vec<Metric>,
    pub deviation: Deviation,
    pub solver: SolverKind,
    pub orders: HarmonicOrders,
    pub time: TimeSettings,
    pub plot: PlotSpec,
    /// The study file's fixed overrides (`set`), in order.
    pub set: Vec<String>,
}

// --- The file as written -------------------------------------------------------------------

fn default_bearings() -> Vec<Bearing> {
    vec![Bearing::Journal]
}

fn default_metrics() -> Vec<Metric> {
    vec![Metric::RmsDynamic, Metric::Rms, Metric::Deviation]
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    title: Option<String>,
    gearbox: String,
    /// Absent: the gearbox file's rated power.
    power_kw: Option<f64>,
    #[serde(default = "default_bearings")]
    bearings: Vec<Bearing>,
    #[serde(default)]
    set: Vec<String>,
    speed: SpeedFile,
    vary: Option<VaryFile>,
    /// Full factorial over several paths (path → values).
    grid: Option<toml::Table>,
    /// Sampled design points (Latin hypercube or Monte Carlo) in ranges.
    sample: Option<super::design::SampleFile>,
    #[serde(default = "default_metrics")]
    metrics: Vec<Metric>,
    deviation: Option<String>,
    #[serde(default)]
    solver: SolverKind,
    harmonics: Option<[usize; 2]>,
    #[serde(default)]
    time: TimeSettings,
    #[serde(default)]
    plot: PlotFile,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpeedFile {
    from: f64,
    to: f64,
    step: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct VaryFile {
    path: String,
    values: Vec<toml::Value>,
    label: Option<String>,
    unit: Option<String>,
    scale: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlotFile {
    metric: Option<Metric>,
    #[serde(default)]
    statistic: Statistic,
}

/// One problem, or all of them under a count.
fn problems_text(problems: &[crate::model::schema::Problem]) -> String {
    match problems {
        [one] => one.to_string(),
        many => {
            let mut text = format!("{} problems in the study file:", many.len());
            for p in many {
                text.push_str(&format!("\n  {p}"));
            }
            text
        }
    }
}

// --- Validation ----------------------------------------------------------------------------

impl Study {
    /// Reads and validates a study file; a relative `gearbox` path is looked up next to the study
    /// file, then in the package root (the nearest folder above it holding a `Cargo.toml`).
    pub fn load(path: &Path) -> Result<Study, StudyError> {
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| StudyError {
            file: source.clone(),
            error: DefinitionError::ReadStudy { source: e },
        })?;
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("study")
            .to_string();
        let dir = path.parent().unwrap_or(Path::new("."));
        Study::parse(&text, &name, &source, dir)
    }

    /// Validates study text; `dir` is where relative gearbox paths start.
    pub fn parse(text: &str, name: &str, source: &str, dir: &Path) -> Result<Study, StudyError> {
        Study::validate(text, name, source, dir, None, None).map_err(|error| StudyError {
            file: source.to_string(),
            error,
        })
    }

    /// As `parse`, with the gearbox file's text given (a worker without the files: the study
    /// is the same as where the files are, `gearbox_file` only names it).
    ///
    /// `cases`: build only these cases (a chunk of a distributed run; `case_offset` and
    /// `case_count` then place them among all), unchecked the others.
    pub fn parse_with_gearbox(
        text: &str,
        name: &str,
        source: &str,
        gearbox_file: &Path,
        gearbox_text: &str,
        cases: Option<std::ops::Range<usize>>,
    ) -> Result<Study, StudyError> {
        Study::validate(
            text,
            name,
            source,
            Path::new(""),
            Some((gearbox_file, gearbox_text)),
            cases,
        )
        .map_err(|error| StudyError {
            file: source.to_string(),
            error,
        })
    }

    /// The number of speeds of a study text (without building its cases).
    pub fn speed_count(text: &str) -> Result<usize, DefinitionError> {
        let file: StudyFile =
            toml::from_str(text).map_err(|e| DefinitionError::Syntax { source: e })?;
        Ok(speed_grid(&file.speed)?.len())
    }

    /// The gearbox file a study file names, resolved as `parse` does.
    pub fn gearbox_path(text: &str, source: &str, dir: &Path) -> Result<PathBuf, StudyError> {
        let wrap = |error| StudyError {
            file: source.to_string(),
            error,
        };
        let file: StudyFile =
            toml::from_str(text).map_err(|e| wrap(DefinitionError::Syntax { source: e }))?;
        resolve_gearbox(dir, &file.gearbox).map_err(wrap)
    }

    fn validate(
        text: &str,
        name: &str,
        source: &str,
        dir: &Path,
        given: Option<(&Path, &str)>,
        only: Option<std::ops::Range<usize>>,
    ) -> Result<Study, DefinitionError> {
        use DefinitionError as E;
        let tree: toml::Value = toml::from_str(text).map_err(|e| E::Syntax { source: e })?;
        let mut problems = vec![];
        crate::model::schema::check(
            &tree,
            super::schema::STUDY,
            "",
            &crate::model::schema::Locator::of_text(text),
            &mut problems,
        );
        if !problems.is_empty() {
            problems.sort_by_key(|p| p.origin);
            return Err(E::Schema(problems));
        }
        let file: StudyFile = toml::from_str(text).map_err(|e| E::Syntax { source: e })?;
        let (gearbox_file, gearbox_text) = match given {
            Some((path, text)) => (path.to_path_buf(), text.to_string()),
            None => {
                let gearbox_file = resolve_gearbox(dir, &file.gearbox)?;
                match std::fs::read_to_string(&gearbox_file) {
                    Ok(t) => (gearbox_file, t),
                    Err(e) => {
                        return Err(E::ReadGearbox {
                            path: gearbox_file,
                            source: e,
                        });
                    }
                }
            }
        };
        let tree: toml::Value = toml::from_str(&gearbox_text).map_err(|e| E::GearboxSyntax {
            path: gearbox_file.clone(),
            source: e,
        })?;

        if let Some(power_kw) = file.power_kw
            && !(power_kw.is_finite() && power_kw > 0.0)
        {
            return Err(E::Power { value: power_kw });
        }
        let speeds = speed_grid(&file.speed)?;
        check_unique("bearings", &file.bearings, |b| b.as_str())?;
        check_unique("metrics", &file.metrics, |m| m.as_str())?;
        let deviation = match &file.deviation {
            None => Deviation::Rms,
            Some(d) => Deviation::parse(d).ok_or_else(|| E::Deviation { value: d.clone() })?,
        };
        let orders = match file.harmonics {
            None => HarmonicOrders::default(),
            Some([p, q]) => {
                if !(1..=MAX_ORDER).contains(&p) || !(1..=MAX_ORDER).contains(&q) {
                    return Err(E::Harmonics { p, q });
                }
                HarmonicOrders { p, q }
            }
        };
        check_time(&file.time)?;
        let plot_metric = file.plot.metric.unwrap_or(file.metrics[0]);
        if !file.metrics.contains(&plot_metric) {
            return Err(E::PlotMetric {
                metric: plot_metric,
            });
        }

        // Fixed overrides first: each path must exist (apply_override refuses unknown paths).
        let mut probe = tree.clone();
        for (i, o) in file.set.iter().enumerate() {
            apply_override(&mut probe, o).map_err(|e| E::Set {
                index: i,
                assignment: o.clone(),
                gearbox: gearbox_file.clone(),
                source: e,
            })?;
        }
        let build = |extra: &[String]| -> Result<Gearbox, ParamError> {
            let mut overrides = file.set.clone();
            overrides.extend(extra.iter().cloned());
            Gearbox::from_toml_str(&gearbox_text, &overrides)
        };

        let designs = usize::from(file.vary.is_some())
            + usize::from(file.grid.is_some())
            + usize::from(file.sample.is_some());
        if designs > 1 {
            return Err(E::DesignConflict);
        }
        let mut cases = Vec::new();
        let mut parameter = String::new();
        // Cases are numbered bearing-major; a worker builds only its chunk's (`only`).
        let mut total = 0usize;
        let wanted = |g: usize| only.as_ref().is_none_or(|r| r.contains(&g));
        let vary = match (&file.vary, &file.grid, &file.sample) {
            (Some(v), _, _) => {
                let (vary, values) = check_vary(v, &probe, &gearbox_file)?;
                parameter = vary.path.clone();
                for &bearing in &file.bearings {
                    for (i, val) in values.iter().enumerate() {
                        let global = total;
                        total += 1;
                        if !wanted(global) {
                            continue;
                        }
                        let gearbox = build(&[format!("{}={}", vary.path, val)]).map_err(|e| {
                            E::InvalidCase {
                                index: i,
                                value: val.clone(),
                                source: e,
                            }
                        })?;
                        let label = case_label(Some(&vary), Some(val), bearing, &file.bearings);
                        cases.push(Case {
                            bearing,
                            value: Some(val.clone()),
                            label,
                            gearbox,
                            power: None,
                        });
                    }
                }
                Some(vary)
            }
            (None, Some(_), _) | (None, None, Some(_)) => {
                let (what, design) = match (&file.grid, &file.sample) {
                    (Some(g), _) => ("grid", super::design::grid(g)),
                    (None, Some(smp)) => ("sample.ranges", super::design::sample(smp)),
                    _ => unreachable!("one design table is given"),
                };
                let design = design.map_err(|source| E::Design { source })?;
                for path in design
                    .paths
                    .iter()
                    .filter(|p| *p != super::design::POWER_PATH)
                {
                    let mut check = probe.clone();
                    let first =
                        &design.points[0][design.paths.iter().position(|p| p == path).unwrap()];
                    apply_override(&mut check, &format!("{path}={first}")).map_err(|source| {
                        E::DesignPath {
                            what,
                            path: path.clone(),
                            gearbox: gearbox_file.clone(),
                            source,
                        }
                    })?;
                }
                parameter = design.paths.join(";");
                for &bearing in &file.bearings {
                    for (i, point) in design.points.iter().enumerate() {
                        let global = total;
                        total += 1;
                        if !wanted(global) {
                            continue;
                        }
                        let mut overrides = Vec::new();
                        let mut power = None;
                        for (path, value) in design.paths.iter().zip(point) {
                            if path == super::design::POWER_PATH {
                                let kw: f64 = value.parse().unwrap_or(f64::NAN);
                                if !(kw.is_finite() && kw > 0.0) {
                                    return Err(E::DesignPower {
                                        index: i,
                                        value: value.clone(),
                                    });
                                }
                                power = Some(kw * 1e3);
                            } else {
                                overrides.push(format!("{path}={value}"));
                            }
                        }
                        let gearbox =
                            build(&overrides).map_err(|source| E::InvalidDesignPoint {
                                index: i,
                                assignments: design
                                    .paths
                                    .iter()
                                    .zip(point)
                                    .map(|(p, v)| format!("{p} = {v}"))
                                    .collect::<Vec<_>>()
                                    .join(", "),
                                source,
                            })?;
                        let mut label = design
                            .paths
                            .iter()
                            .zip(point)
                            .map(|(p, v)| {
                                format!("{} = {}", p.rsplit('.').next().unwrap_or(p), short(v))
                            })
                            .collect::<Vec<_>>()
                            .join(", ");
                        if file.bearings.len() > 1 {
                            label.push_str(&format!(", {} bearings", bearing.as_str()));
                        }
                        cases.push(Case {
                            bearing,
                            value: Some(point.join(";")),
                            label,
                            gearbox,
                            power,
                        });
                    }
                }
                None
            }
            (None, None, None) => {
                for &bearing in &file.bearings {
                    let global = total;
                    total += 1;
                    if !wanted(global) {
                        continue;
                    }
                    let gearbox = build(&[]).map_err(|e| E::InvalidGearbox {
                        gearbox: gearbox_file.clone(),
                        source: e,
                    })?;
                    let label = case_label(None, None, bearing, &file.bearings);
                    cases.push(Case {
                        bearing,
                        value: None,
                        label,
                        gearbox,
                        power: None,
                    });
                }
                None
            }
        };
        // Without power_kw the rating of the gearbox file with the fixed overrides, or the
        // default rating where that alone is no valid gearbox: never a case's own, so that every
        // chunk of a distributed run agrees.
        let (power, default_power) = match file.power_kw {
            Some(kw) => (kw * 1e3, false),
            None => build(&[]).map_or((Rating::default().power, true), |g| {
                (g.rating().power, g.rating.is_none())
            }),
        };
        Ok(Study {
            name: name.to_string(),
            source: source.to_string(),
            title: file.title.unwrap_or_else(|| name.to_string()),
            gearbox_file,
            power,
            default_power,
            speeds,
            vary,
            parameter,
            case_offset: only.as_ref().map_or(0, |r| r.start.min(total)),
            case_count: total,
            cases,
            metrics: file.metrics,
            deviation,
            solver: file.solver,
            orders,
            time: file.time,
            set: file.set.clone(),
            plot: PlotSpec {
                metric: plot_metric,
                statistic: file.plot.statistic,
            },
        })
    }

    /// Number of operating points (cases × speeds).
    pub fn points(&self) -> usize {
        self.case_count * self.speeds.len()
    }

    /// The case of global index `c` (a chunk's study holds only its cases).
    pub fn case(&self, c: usize) -> &Case {
        &self.cases[c - self.case_offset]
    }
}

/// `*.toml` files of a folder, sorted by name (the shipped studies are `studies/*.toml`).
pub fn study_files(dir: &Path) -> Result<Vec<PathBuf>, StudyFilesError> {
    let entries = std::fs::read_dir(dir).map_err(|source| StudyFilesError::List {
        dir: dir.to_path_buf(),
        source,
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(StudyFilesError::Empty {
            dir: dir.to_path_buf(),
        });
    }
    Ok(files)
}

fn resolve_gearbox(dir: &Path, name: &str) -> Result<PathBuf, DefinitionError> {
    let given = Path::new(name);
    let mut tried = Vec::new();
    if given.is_absolute() {
        tried.push(given.to_path_buf());
    } else {
        tried.push(dir.join(given));
        let start = if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        };
        if let Some(root) = start.canonicalize().ok().and_then(|d| {
            d.ancestors()
                .find(|a| a.join("Cargo.toml").is_file())
                .map(Path::to_path_buf)
        }) {
            tried.push(root.join(given));
        }
    }
    match tried.iter().find(|p| p.is_file()) {
        Some(p) => Ok(p.clone()),
        None => Err(DefinitionError::GearboxNotFound {
            name: name.to_string(),
            tried,
        }),
    }
}

fn speed_grid(s: &SpeedFile) -> Result<Vec<f64>, DefinitionError> {
    let SpeedFile { from, to, step } = *s;
    if !(from.is_finite() && from > 0.0) {
        return Err(DefinitionError::SpeedFrom { from });
    }
    if !(to.is_finite() && to >= from) {
        return Err(DefinitionError::SpeedTo { to, from });
    }
    if !(step.is_finite() && step > 0.0) {
        return Err(DefinitionError::SpeedStep { step });
    }
    // The grid is from + k·step (never accumulated); `to` is included when it lies on it.
    let intervals = ((to - from) / step + 1e-9).floor();
    if intervals + 1.0 > MAX_POINTS as f64 {
        return Err(DefinitionError::TooManySpeeds {
            from,
            to,
            step,
            speeds: intervals + 1.0,
        });
    }
    Ok((0..=intervals as usize)
        .map(|k| from + k as f64 * step)
        .collect())
}

fn check_unique<T: PartialEq>(
    field: &'static str,
    items: &[T],
    name: impl Fn(&T) -> &str,
) -> Result<(), DefinitionError> {
    if items.is_empty() {
        return Err(DefinitionError::EmptyList { field });
    }
    for (i, a) in items.iter().enumerate() {
        if items[..i].contains(a) {
            return Err(DefinitionError::Duplicate {
                field,
                name: name(a).to_string(),
            });
        }
    }
    Ok(())
}

fn check_time(t: &TimeSettings) -> Result<(), DefinitionError> {
    if !(2..=10_000).contains(&t.steps_per_period) {
        return Err(DefinitionError::StepsPerPeriod {
            value: t.steps_per_period,
        });
    }
    if !(t.rho_inf >= 0.0 && t.rho_inf <= 1.0) {
        return Err(DefinitionError::RhoInf { value: t.rho_inf });
    }
    if !(t.settle_decays.is_finite() && t.settle_decays >= 0.0) {
        return Err(DefinitionError::SettleDecays {
            value: t.settle_decays,
        });
    }
    if !(t.window_periods.is_finite() && t.window_periods >= 1.0) {
        return Err(DefinitionError::WindowPeriods {
            value: t.window_periods,
        });
    }
    Ok(())
}

/// Checks `[vary]`: the path exists in the gearbox file, values are non-empty scalars, distinct.
/// Returns the values in their override (and CSV) form.
fn check_vary(
    v: &VaryFile,
    tree: &toml::Value,
    gearbox: &Path,
) -> Result<(Vary, Vec<String>), DefinitionError> {
    if v.path.trim().is_empty() {
        return Err(DefinitionError::VaryPathEmpty);
    }
    if v.values.is_empty() {
        return Err(DefinitionError::VaryValuesEmpty {
            path: v.path.clone(),
        });
    }
    let mut values = Vec::with_capacity(v.values.len());
    for (i, x) in v.values.iter().enumerate() {
        let text = match x {
            // Display of f64 is the shortest text that reads back to the same number.
            toml::Value::Float(f) if f.is_finite() => f.to_string(),
            toml::Value::Integer(n) => n.to_string(),
            toml::Value::Boolean(b) => b.to_string(),
            toml::Value::String(s) => s.clone(),
            other => {
                return Err(DefinitionError::VaryValue {
                    index: i,
                    value: other.clone(),
                });
            }
        };
        if values.contains(&text) {
            return Err(DefinitionError::VaryDuplicate { value: text });
        }
        values.push(text);
    }
    let mut probe = tree.clone();
    apply_override(&mut probe, &format!("{}={}", v.path, values[0])).map_err(|e| {
        DefinitionError::VaryPath {
            path: v.path.clone(),
            gearbox: gearbox.to_path_buf(),
            source: e,
        }
    })?;
    let scale = v.scale.unwrap_or(1.0);
    if !(scale.is_finite() && scale != 0.0) {
        return Err(DefinitionError::VaryScale { scale });
    }
    let label = v.label.clone().unwrap_or_else(|| {
        v.path
            .rsplit('.')
            .next()
            .unwrap_or(v.path.as_str())
            .to_string()
    });
    Ok((
        Vary {
            path: v.path.clone(),
            label,
            unit: v.unit.clone().unwrap_or_default(),
            scale,
        },
        values,
    ))
}

/// Legend value: file value × scale, at most 6 decimals, trailing zeros dropped.
pub fn display_value(value: &str, scale: f64) -> String {
    match value.parse::<f64>() {
        Ok(x) => {
            let s = format!("{:.6}", x * scale);
            let s = s.trim_end_matches('0').trim_end_matches('.');
            if s == "-0" { "0".into() } else { s.into() }
        }
        Err(_) => value.to_string(),
    }
}

/// A legend value: numbers to 4 significant digits (the CSV keeps every digit).
fn short(v: &str) -> String {
    match v.parse::<f64>() {
        Ok(x) if x.is_finite() && x != 0.0 => {
            let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
            let t = format!("{x:.digits$}");
            if t.contains('.') {
                t.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                t
            }
        }
        _ => v.to_string(),
    }
}

fn case_label(
    vary: Option<&Vary>,
    value: Option<&str>,
    bearing: Bearing,
    bearings: &[Bearing],
) -> String {
    let model = format!("{} bearings", bearing.as_str());
    match (vary, value) {
        (Some(v), Some(x)) => {
            let mut s = format!("{} = {}", v.label, display_value(x, v.scale));
            if !v.unit.is_empty() {
                s.push(' ');
                s.push_str(&v.unit);
            }
            if bearings.len() > 1 {
                s.push_str(", ");
                s.push_str(&model);
            }
            s
        }
        _ => model,
    }
}
