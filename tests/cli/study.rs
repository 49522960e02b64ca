//! Parameter studies (`edgt study`, `edgt::study`): the CSV contract, independence of the number
//! of jobs, refusal of bad study files, unstable points kept, the shipped paper studies, and the
//! time-integration solver option against the steady state.
#![allow(
    clippy::result_large_err,
    reason = "the library's rich, cold-path study errors"
)]

use crate::common;

use common::edgt;
use edgt::study::{self, PointStatus, Study, csv};
use std::path::{Path, PathBuf};

/// The documented columns (studies/README.md), in order.
const COLUMNS: [&str; 17] = [
    "study",
    "bearing",
    "parameter",
    "value",
    "speed_rpm",
    "group",
    "stage",
    "kind",
    "metric",
    "unit",
    "mean",
    "max",
    "stable",
    "status",
    "contact_loss",
    "min_film_thickness",
    "bearing_warnings",
];

fn reference() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("gearboxes/reference.toml")
        .display()
        .to_string()
}

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("edgt-study-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A small study: three speeds, two values of the differential planet-bearing clearance ratio.
fn small_study(extra: &str) -> String {
    format!(
        r#"
title = "small test study"
gearbox = '{}'
power_kw = 1000
bearings = ["journal"]
metrics = ["rms_dynamic", "rms", "deviation"]
{extra}
[speed]
from = 1000
to = 5000
step = 2000

[vary]
path = "differential.planet_bearing.clearance_ratio"
values = [0.0005, 0.002]
label = "ψ"
unit = "‰"
scale = 1000
"#,
        reference()
    )
}

fn write_study(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn run_cli(study: &Path, out: &Path, jobs: &str) -> serde_json::Value {
    let (code, j, err) = edgt(&[
        "study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        jobs,
        "--json",
    ]);
    assert_eq!(code, 0, "{j} {err}");
    j
}

#[test]
fn small_study_writes_the_documented_csv_and_figures() {
    let dir = scratch("small");
    let file = write_study(&dir, "small", &small_study(""));
    let out = dir.join("out");
    let j = run_cli(&file, &out, "2");
    assert_eq!(j["points"], 6, "{j}");
    let s = &j["studies"][0];
    assert_eq!(s["name"], "small");
    assert_eq!(s["unstable"], 0);
    assert_eq!(s["cases"][1]["label"], "ψ = 2 ‰");

    let text = std::fs::read_to_string(out.join("small.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), COLUMNS.join(","));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // 2 values × 3 speeds × 3 metrics × 4 mesh groups.
    assert_eq!(rows.len(), 2 * 3 * 3 * 4);
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
    for r in &rows {
        assert_eq!(r.len(), COLUMNS.len());
        assert_eq!(r[col("study")], "small");
        assert_eq!(
            r[col("parameter")],
            "differential.planet_bearing.clearance_ratio"
        );
        assert!(["0.0005", "0.002"].contains(&r[col("value")]));
        assert!(["1000", "3000", "5000"].contains(&r[col("speed_rpm")]));
        assert_eq!(r[col("stable")], "true");
        assert_eq!(r[col("status")], "ok");
        let group = format!("{}_{}", r[col("stage")], r[col("kind")]);
        assert_eq!(r[col("group")], group);
        let unit = if r[col("metric")] == "deviation" {
            "1"
        } else {
            "N"
        };
        assert_eq!(r[col("unit")], unit);
        let mean: f64 = r[col("mean")].parse().unwrap();
        let max: f64 = r[col("max")].parse().unwrap();
        assert!(
            mean.is_finite() && mean > 0.0 && max >= mean * (1.0 - 1e-12),
            "{r:?}"
        );
        let film: f64 = r[col("min_film_thickness")].parse().unwrap();
        assert!(film > 0.0 && film < 1e-4, "{r:?}");
        r[col("bearing_warnings")].parse::<usize>().unwrap();
    }
    // The film columns are those of `edgt static` at the same point (another code path: the
    // static solve's bearing forces): the thinnest film to 1e-9 and as many film warnings as
    // its notes (here the specific load W/(B d) above 10 MPa at 1000 r/min, none at 5000).
    for speed in ["1000", "5000"] {
        let row = rows
            .iter()
            .find(|r| r[col("speed_rpm")] == speed && r[col("value")] == "0.002")
            .unwrap();
        let (code, st, err) = edgt(&[
            "static",
            "--speed",
            speed,
            "--set",
            "differential.planet_bearing.clearance_ratio=0.002",
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let thinnest = st["bearings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b["min_film_thickness"].as_f64().unwrap())
            .fold(f64::INFINITY, f64::min);
        let film: f64 = row[col("min_film_thickness")].parse().unwrap();
        assert!((film / thinnest - 1.0).abs() < 1e-9, "{film} vs {thinnest}");
        let warnings = st["notes"]
            .as_array()
            .unwrap()
            .iter()
            // Film warnings (not the note on paper-mode films running at another ε).
            .filter(|n| {
                let n = n.as_str().unwrap();
                n.contains("planet bearing") && !n.contains("(mode = \"paper\")")
            })
            .count();
        assert_eq!(
            row[col("bearing_warnings")],
            warnings.to_string(),
            "{speed}"
        );
        assert_eq!(warnings > 0, speed == "1000", "{speed}: {warnings}");
    }
    // The total RMS exceeds the dynamic RMS (it contains the mean force).
    let find = |metric: &str| {
        rows.iter()
            .find(|r| r[col("metric")] == metric)
            .map(|r| r[col("mean")].parse::<f64>().unwrap())
            .unwrap()
    };
    assert!(find("rms") > find("rms_dynamic"));

    let png = std::fs::read(out.join("small.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let svg = std::fs::read_to_string(out.join("small.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("input speed [r/min]"));
    assert!(svg.contains("ψ = 0.5 ‰"), "legend label missing");
}

#[test]
fn results_do_not_depend_on_the_number_of_jobs() {
    let dir = scratch("jobs");
    let file = write_study(&dir, "jobs", &small_study(""));
    run_cli(&file, &dir.join("one"), "1");
    run_cli(&file, &dir.join("two"), "2");
    for ext in ["csv", "svg"] {
        let a = std::fs::read(dir.join("one").join(format!("jobs.{ext}"))).unwrap();
        let b = std::fs::read(dir.join("two").join(format!("jobs.{ext}"))).unwrap();
        assert!(a == b, "jobs.{ext} differs between --jobs 1 and --jobs 2");
    }
}

fn refused(name: &str, text: &str) -> String {
    let dir = scratch(name);
    let file = write_study(&dir, name, text);
    let (code, j, _) = edgt(&[
        "study",
        file.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 1, "{j}");
    assert!(
        !dir.join("out").join(format!("{name}.csv")).exists(),
        "a refused study wrote output"
    );
    j["error"].as_str().expect("error message").to_string()
}

#[test]
fn unknown_parameter_path_is_refused() {
    let text = small_study("").replace("clearance_ratio\"", "clearence_ratio\"");
    let msg = refused("typo", &text);
    assert!(msg.contains("typo.toml"), "{msg}");
    assert!(
        msg.contains("unknown parameter path 'differential.planet_bearing.clearence_ratio'"),
        "{msg}"
    );
}

#[test]
fn empty_value_list_is_refused() {
    let text = small_study("").replace("values = [0.0005, 0.002]", "values = []");
    let msg = refused("empty", &text);
    assert!(msg.contains("vary.values is empty"), "{msg}");
}

#[test]
fn other_bad_study_files_are_refused_with_the_field_named() {
    let invalid = small_study("").replace("values = [0.0005, 0.002]", "values = [0.0005, 0.2]");
    let msg = refused("invalid", &invalid);
    assert!(
        msg.contains("vary.values[1] = 0.2")
            && msg.contains("differential.planet_bearing.clearance_ratio = 0.2 is outside"),
        "{msg}"
    );
    let msg = refused("unknown_field", &small_study("colour = \"red\""));
    // Every known key listed, no far-fetched "did you mean".
    assert!(
        msg.contains("unknown field colour: the top level holds title, gearbox")
            && !msg.contains("did you mean"),
        "{msg}"
    );
    let msg = refused(
        "misspelt",
        &small_study("").replace("step = 2000", "stpe = 2000"),
    );
    assert!(
        msg.contains("unknown field speed.stpe: did you mean speed.step?")
            && msg.contains("speed.step is missing"),
        "{msg}"
    );
    let msg = refused(
        "speeds",
        &small_study("").replace("step = 2000", "step = -5"),
    );
    assert!(msg.contains("speed.step = -5"), "{msg}");
    let msg = refused("set", &small_study("set = [\"carrier.mass.x=3\"]"));
    assert!(
        msg.contains("set[0]") && msg.contains("unknown parameter path"),
        "{msg}"
    );
    let msg = refused(
        "gearbox",
        &small_study("").replace(&reference(), "no/such/gearbox.toml"),
    );
    assert!(
        msg.contains("gearbox = 'no/such/gearbox.toml' not found"),
        "{msg}"
    );
}

#[test]
fn gearbox_path_falls_back_to_the_package_root() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = small_study("").replace(&reference(), "gearboxes/reference.toml");
    let s = Study::parse(&text, "rooted", "rooted.toml", &root.join("studies")).unwrap();
    assert_eq!(
        s.gearbox_file.canonicalize().unwrap(),
        root.join("gearboxes/reference.toml")
            .canonicalize()
            .unwrap()
    );
}

/// The deliberately unstable set of tests/common: every point at 6000 r/min is unstable; it stays
/// in the table with stable = false and NaN metrics.
#[test]
fn unstable_points_are_kept_and_marked() {
    let set: Vec<String> = common::UNSTABLE_OVERRIDES
        .iter()
        .map(|o| format!("\"{o}\""))
        .collect();
    let text = format!(
        "gearbox = '{}'\npower_kw = 1000\nbearings = [\"journal\", \"spring\"]\nset = [{}]\n\
         [speed]\nfrom = 6000\nto = 6000\nstep = 1\n",
        reference(),
        set.join(", ")
    );
    let s = Study::parse(&text, "unstable", "unstable.toml", Path::new(".")).unwrap();
    let r = study::run(std::slice::from_ref(&s), 2, &|| {})
        .unwrap()
        .remove(0);
    assert_eq!(r.points.len(), 2);
    let journal = &r.points[0];
    assert_eq!(journal.status, PointStatus::Unstable);
    assert!(!journal.stable() && journal.max_relative_growth > 1e-6);
    assert!(journal.groups.iter().all(|g| g.rms.mean.is_nan()));
    // The spring model does not see the bearing parameters: stable.
    assert_eq!(r.points[1].status, PointStatus::Ok);
    let table = csv::render(&s, &r);
    let journal_rows: Vec<&str> = table.lines().filter(|l| l.contains(",journal,")).collect();
    assert_eq!(journal_rows.len(), 3 * 4);
    // An unstable point still has its films (they come from the static loads).
    assert!(
        journal_rows
            .iter()
            .all(|l| l.contains(",NaN,NaN,false,unstable,false,")),
        "{journal_rows:?}"
    );
}

/// A point where nalgebra's Schur iteration stalls at the first deflation tolerance (encased
/// ε = 0.73 at 500 r/min) is still classified and solved (modes::eigenvalues retries).
#[test]
fn eigen_analysis_failure_does_not_lose_the_point() {
    let text = format!(
        "gearbox = '{}'\npower_kw = 1000\nset = [\"encased.planet_bearing.eccentricity=0.73\"]\n\
         [speed]\nfrom = 500\nto = 500\nstep = 1\n",
        reference()
    );
    let s = Study::parse(&text, "schur", "schur.toml", Path::new(".")).unwrap();
    let p = study::run::solve_point(&s, 0, 500.0);
    assert_eq!(p.status, PointStatus::Ok, "{:?}", p.message);
    assert!(p.max_relative_growth < 0.0);
}

#[test]
fn shipped_studies_are_the_papers_figures() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("studies");
    let files = study::definition::study_files(&dir).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|f| f.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["fig5", "fig6", "fig7", "fig8", "fig9"]);
    let psi = ["0.0001", "0.0005", "0.001", "0.0015", "0.002", "0.0025"];
    let eps = ["0.01", "0.19", "0.37", "0.55", "0.73", "0.91"];
    let mut points = 0;
    for f in &files {
        let s = Study::load(f).unwrap();
        assert_eq!(s.power, 1.0e6);
        assert_eq!(s.speeds.first(), Some(&500.0));
        assert_eq!(s.speeds.last(), Some(&6000.0));
        assert_eq!(s.speeds.len(), 111);
        assert_eq!(s.solver, study::SolverKind::Steady);
        for c in &s.cases {
            assert_eq!(c.gearbox.differential.planet_bearing.viscosity, 0.04);
            assert_eq!(c.gearbox.encased.planet_bearing.viscosity, 0.04);
        }
        let values: Vec<&str> = s.cases.iter().filter_map(|c| c.value.as_deref()).collect();
        let path = s.vary.as_ref().map(|v| v.path.as_str());
        match s.name.as_str() {
            "fig5" => {
                assert_eq!(path, None);
                let models: Vec<&str> = s.cases.iter().map(|c| c.bearing.as_str()).collect();
                assert_eq!(models, ["spring", "journal"]);
                assert_eq!(s.plot.metric, study::Metric::Deviation);
            }
            "fig6" => {
                assert_eq!(path, Some("differential.planet_bearing.clearance_ratio"));
                assert_eq!(values, psi);
            }
            "fig7" => {
                assert_eq!(path, Some("differential.planet_bearing.eccentricity"));
                assert_eq!(values, eps);
            }
            "fig8" => {
                assert_eq!(path, Some("encased.planet_bearing.clearance_ratio"));
                assert_eq!(values, psi);
            }
            "fig9" => {
                assert_eq!(path, Some("encased.planet_bearing.eccentricity"));
                assert_eq!(values, eps);
            }
            other => panic!("unexpected study {other}"),
        }
        points += s.points();
    }
    assert_eq!(points, 222 + 4 * 666);
}

/// `solver = "time"` (settled, Hann-windowed time integration) against the steady state at one
/// operating point: the same contract as tests/model/solver_crosscheck.rs (dynamic RMS within 2 %).
#[test]
fn time_integration_solver_agrees_with_the_steady_state() {
    let base = format!(
        "gearbox = '{}'\npower_kw = 1000\nbearings = [\"journal\"]\n\
         [speed]\nfrom = 3000\nto = 3000\nstep = 1\n",
        reference()
    );
    let steady = Study::parse(&base, "steady", "steady.toml", Path::new(".")).unwrap();
    let time = Study::parse(
        &format!("solver = \"time\"\n{base}"),
        "time",
        "time.toml",
        Path::new("."),
    )
    .unwrap();
    let r = study::run(&[steady, time], 2, &|| {}).unwrap();
    let (a, b) = (&r[0].points[0], &r[1].points[0]);
    assert_eq!(a.status, PointStatus::Ok);
    assert_eq!(b.status, PointStatus::Ok, "{:?}", b.message);
    for (ga, gb) in a.groups.iter().zip(&b.groups) {
        let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
        assert!(
            rel(ga.rms_dynamic.mean, gb.rms_dynamic.mean) < 0.02,
            "{ga:?} {gb:?}"
        );
        assert!(rel(ga.rms.max, gb.rms.max) < 0.01, "{ga:?} {gb:?}");
        assert!(
            rel(ga.deviation.mean, gb.deviation.mean) < 0.02,
            "{ga:?} {gb:?}"
        );
    }
}

/// A one-point study (`power_kw`, `speed` r/min, `metrics`) against `edgt steady` at the same
/// point (`steady_args` added): every row's mean and max equal the group's mean and largest
/// planet of `steady`'s per-mesh value of its metric to 1e-9; `check(row, steady)` looks at the
/// rest. Returns the rows.
fn study_rows_equal_steady(
    name: &str,
    power_kw: f64,
    speed: f64,
    metrics: &str,
    steady_args: &[&str],
    check: impl Fn(&[&str], &serde_json::Value),
) -> usize {
    let dir = scratch(name);
    let text = format!(
        "gearbox = '{}'\npower_kw = {power_kw}\nbearings = [\"journal\"]\n\
         metrics = [{metrics}]\n[speed]\nfrom = {speed}\nto = {speed}\nstep = 1\n",
        reference()
    );
    let file = write_study(&dir, name, &text);
    let out = dir.join("out");
    run_cli(&file, &out, "1");
    let table = std::fs::read_to_string(out.join(format!("{name}.csv"))).unwrap();
    let speed_arg = speed.to_string();
    let mut args = vec!["steady", "--speed", &speed_arg, "--json"];
    args.extend(steady_args);
    let (code, steady, err) = edgt(&args);
    assert_eq!(code, 0, "{err}");
    let meshes = steady["meshes"].as_array().unwrap();
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
    let mut rows = 0;
    for line in table.lines().skip(1) {
        let r: Vec<&str> = line.split(',').collect();
        let metric = r[col("metric")];
        let prefix = format!("{}_", r[col("group")]);
        let values: Vec<f64> = meshes
            .iter()
            .filter(|m| {
                let name = m["name"].as_str().unwrap();
                name.starts_with(&prefix) && name[prefix.len()..].parse::<u32>().is_ok()
            })
            .map(|m| m[metric].as_f64().unwrap())
            .collect();
        assert!(!values.is_empty(), "{line}");
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        let max = values.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let (m, x): (f64, f64) = (
            r[col("mean")].parse().unwrap(),
            r[col("max")].parse().unwrap(),
        );
        assert!((m / mean - 1.0).abs() < 1e-9, "{line}: {mean}");
        assert!((x / max - 1.0).abs() < 1e-9, "{line}: {max}");
        check(&r, &steady);
        rows += 1;
    }
    rows
}

/// The stress metrics of a study are those `edgt steady` reports at the same point (the peak
/// force of each mesh over the steady-state cycle): the group's mean and largest planet, in Pa.
#[test]
fn stress_metrics_equal_the_steady_command() {
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
    let metrics = "\"contact_stress\", \"root_stress\"";
    let rows = study_rows_equal_steady("stresses", 1000.0, 2000.0, metrics, &[], |r, _| {
        assert_eq!(r[col("unit")], "Pa");
    });
    assert_eq!(rows, 2 * 4);
}

/// A study point where the linear steady state loses contact (200 kW at 3000 r/min) takes the
/// harmonic balance with tooth contact, as `edgt steady` does: the same dynamic RMS per group
/// (the group's mean and largest planet) and the contact loss flagged.
#[test]
fn contact_loss_points_take_the_tooth_contact_as_steady_does() {
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
    let steady_args = ["--power", "200"];
    let rows = study_rows_equal_steady(
        "contact",
        200.0,
        3000.0,
        "\"rms_dynamic\"",
        &steady_args,
        |r, steady| {
            assert_eq!(steady["tooth_contact"]["solved"], true, "{steady}");
            // The differential stage separates; the encased stage stays in contact.
            let separates = r[col("stage")] == "differential";
            assert_eq!(r[col("contact_loss")], separates.to_string(), "{r:?}");
        },
    );
    assert_eq!(rows, 4);
}

/// `[grid]`: the full factorial of several paths (sorted by path, the last fastest), with
/// `power_kw` as a load axis; every design point gives exactly the result of a study that sets
/// the same values by `set` and `power_kw` (the same point solved another way).
#[test]
fn a_grid_is_the_full_factorial_and_each_point_equals_its_fixed_study() {
    let dir = scratch("grid");
    let grid = format!(
        "gearbox = '{}'\npower_kw = 1000\nbearings = [\"journal\"]\nmetrics = [\"rms_dynamic\", \"root_stress\"]\n\
         [speed]\nfrom = 1000\nto = 3000\nstep = 1000\n[grid]\n\
         \"differential.planet_bearing.eccentricity\" = [0.3, 0.5]\n\
         \"encased.planet_bearing.clearance_ratio\" = [0.001, 0.002]\npower_kw = [500, 1000]\n",
        reference()
    );
    let s = Study::parse(&grid, "grid", "grid.toml", Path::new(".")).unwrap();
    assert_eq!(s.cases.len(), 8);
    assert_eq!(
        s.parameter,
        "differential.planet_bearing.eccentricity;encased.planet_bearing.clearance_ratio;power_kw"
    );
    assert_eq!(s.cases[0].value.as_deref(), Some("0.3;0.001;500"));
    assert_eq!(s.cases[1].value.as_deref(), Some("0.3;0.001;1000"));
    assert_eq!(s.cases[7].value.as_deref(), Some("0.5;0.002;1000"));
    let r = study::run(std::slice::from_ref(&s), 2, &|| {})
        .unwrap()
        .remove(0);
    let table = csv::render(&s, &r);
    // Point (0.5, 0.002, 500 kW) as a fixed study.
    let fixed = format!(
        "gearbox = '{}'\npower_kw = 500\nbearings = [\"journal\"]\nmetrics = [\"rms_dynamic\", \"root_stress\"]\n\
         set = [\"differential.planet_bearing.eccentricity=0.5\", \"encased.planet_bearing.clearance_ratio=0.002\"]\n\
         [speed]\nfrom = 1000\nto = 3000\nstep = 1000\n",
        reference()
    );
    let f = Study::parse(&fixed, "grid", "fixed.toml", Path::new(".")).unwrap();
    let rf = study::run(std::slice::from_ref(&f), 1, &|| {})
        .unwrap()
        .remove(0);
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
    let numbers = |text: &str, filter: &dyn Fn(&[&str]) -> bool| -> Vec<(String, String)> {
        text.lines()
            .skip(1)
            .map(|l| l.split(',').collect::<Vec<_>>())
            .filter(|r| filter(r))
            .map(|r| (r[col("mean")].to_string(), r[col("max")].to_string()))
            .collect()
    };
    let from_grid = numbers(&table, &|r| r[col("value")] == "0.5;0.002;500");
    let from_fixed = numbers(&csv::render(&f, &rf), &|_| true);
    assert_eq!(from_grid.len(), 3 * 2 * 4);
    assert_eq!(from_grid, from_fixed);
    // The CLI writes the same table.
    let file = write_study(&dir, "grid", &grid);
    let out = dir.join("out");
    let j = run_cli(&file, &out, "2");
    assert_eq!(j["studies"][0]["points"], 24);
    assert_eq!(
        std::fs::read_to_string(out.join("grid.csv")).unwrap(),
        table
    );
}

/// `[sample]`: a seeded Latin hypercube (or Monte Carlo) in ranges, the same points on every
/// run; each point's values lie in their ranges; bad designs are refused with the path named.
#[test]
fn sampled_designs_are_seeded_and_bad_designs_refused() {
    let text = |method: &str, seed: u64| {
        format!(
            "gearbox = '{}'\npower_kw = 1000\nbearings = [\"journal\"]\n\
             [speed]\nfrom = 2000\nto = 2000\nstep = 1\n[sample]\nmethod = \"{method}\"\ncount = 12\nseed = {seed}\n\
             [sample.ranges]\n\"differential.planet_bearing.eccentricity\" = [0.3, 0.7]\npower_kw = [500, 1500]\n",
            reference()
        )
    };
    let parse = |t: &str| Study::parse(t, "s", "s.toml", Path::new("."));
    let a = parse(&text("latin-hypercube", 3)).unwrap();
    let b = parse(&text("latin-hypercube", 3)).unwrap();
    let c = parse(&text("latin-hypercube", 4)).unwrap();
    let values = |s: &Study| {
        s.cases
            .iter()
            .map(|c| c.value.clone().unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(values(&a), values(&b));
    assert_ne!(values(&a), values(&c));
    assert_eq!(a.cases.len(), 12);
    for case in &a.cases {
        let v: Vec<f64> = case
            .value
            .as_ref()
            .unwrap()
            .split(';')
            .map(|x| x.parse().unwrap())
            .collect();
        assert!(
            (0.3..0.7).contains(&v[0]) && (500.0..1500.0).contains(&v[1]),
            "{v:?}"
        );
        assert_eq!(case.power, Some(v[1] * 1e3));
        assert_eq!(case.gearbox.differential.planet_bearing.eccentricity, v[0]);
    }
    let mc = parse(&text("monte-carlo", 3)).unwrap();
    assert_eq!(mc.cases.len(), 12);
    assert_ne!(values(&mc), values(&a));
    // Refusals.
    let base = format!(
        "gearbox = '{}'\n[speed]\nfrom = 2000\nto = 2000\nstep = 1\n",
        reference()
    );
    for (extra, expected) in [
        (
            "[vary]\npath = \"differential.planet_bearing.eccentricity\"\nvalues = [0.3]\n[grid]\n\"encased.planet_bearing.eccentricity\" = [0.3]\n",
            "at most one of [vary], [grid] and [sample]",
        ),
        (
            "[grid]\n\"differential.planet_bearing.nonsense\" = [0.3]\n",
            "differential.planet_bearing.nonsense",
        ),
        (
            "[grid]\n\"differential.planet_bearing.eccentricity\" = [0.3, 1.5]\n",
            "1.5",
        ),
        ("[grid]\npower_kw = [0]\n", "power_kw = 0"),
        (
            "[sample]\nmethod = \"latin-hypercube\"\ncount = 0\n[sample.ranges]\nx = [0, 1]\n",
            "sample.count = 0",
        ),
        (
            "[sample]\nmethod = \"latin-hypercube\"\ncount = 4\n[sample.ranges]\n\"differential.planet_bearing.eccentricity\" = [0.7, 0.3]\n",
            "low < high",
        ),
        (
            "[sample]\nmethod = \"sobol\"\ncount = 4\n[sample.ranges]\nx = [0, 1]\n",
            "sobol",
        ),
    ] {
        let e = parse(&format!("{base}{extra}")).unwrap_err().to_string();
        assert!(e.contains(expected), "{extra}: {e}");
    }
}

/// A chunk of a distributed run: the study parsed with only some cases built, its points
/// solved apart, gives the same rows as the whole study (the rows of those points).
#[test]
fn a_chunk_parsed_alone_gives_the_rows_of_the_whole_study() {
    let text = format!(
        "gearbox = '{}'\npower_kw = 1000\nbearings = [\"journal\", \"spring\"]\n\
         [speed]\nfrom = 1000\nto = 3000\nstep = 1000\n[grid]\n\
         \"differential.planet_bearing.eccentricity\" = [0.3, 0.4, 0.5]\n",
        reference()
    );
    let whole = Study::parse(&text, "chunk", "chunk.toml", Path::new(".")).unwrap();
    assert_eq!(whole.points(), 6 * 3);
    let r = study::run(std::slice::from_ref(&whole), 2, &|| {})
        .unwrap()
        .remove(0);
    let all = csv::render(&whole, &r);
    let gearbox = std::fs::read_to_string(reference()).unwrap();
    // Points 7..13 are cases 2..5 (three speeds each).
    let part = Study::parse_with_gearbox(
        &text,
        "chunk",
        "chunk.toml",
        Path::new(&reference()),
        &gearbox,
        Some(2..5),
    )
    .unwrap();
    assert_eq!(
        (part.cases.len(), part.case_offset, part.points()),
        (3, 2, 18)
    );
    let points = study::run::run_points(&part, 7..13, 1).unwrap();
    let rows: String = points
        .iter()
        .enumerate()
        .map(|(k, p)| csv::point_rows(&part, 7 + k, p))
        .collect();
    let per_point = 3 * 4;
    let expected: Vec<&str> = all
        .lines()
        .skip(1 + 7 * per_point)
        .take(6 * per_point)
        .collect();
    assert_eq!(rows.lines().collect::<Vec<_>>(), expected);
}

/// A design with the time solver: each grid point of a time-integrated study equals the same
/// point set by `set` (time integration is deterministic, so the rows are identical).
#[test]
fn a_grid_with_the_time_solver_equals_its_fixed_points() {
    let head = format!(
        "gearbox = '{}'\npower_kw = 1000\nbearings = [\"spring\"]\nsolver = \"time\"\nmetrics = [\"rms\"]\n\
         [time]\nwindow_periods = 20\nsettle_decays = 2\n[speed]\nfrom = 3000\nto = 3000\nstep = 1\n",
        reference()
    );
    let grid = format!("{head}[grid]\n\"model.mesh_damping_ratio\" = [0.05, 0.1]\n");
    let s = Study::parse(&grid, "t", "t.toml", Path::new(".")).unwrap();
    let r = study::run(std::slice::from_ref(&s), 2, &|| {})
        .unwrap()
        .remove(0);
    let rows = csv::render(&s, &r);
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
    for (k, zeta) in ["0.05", "0.1"].iter().enumerate() {
        let fixed = format!("set = [\"model.mesh_damping_ratio={zeta}\"]\n{head}");
        let f = Study::parse(&fixed, "t", "f.toml", Path::new(".")).unwrap();
        let rf = study::run(std::slice::from_ref(&f), 1, &|| {})
            .unwrap()
            .remove(0);
        let want: Vec<String> = csv::render(&f, &rf)
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(col("mean")).unwrap().to_string())
            .collect();
        let got: Vec<String> = rows
            .lines()
            .skip(1 + k * 4)
            .take(4)
            .map(|l| l.split(',').nth(col("mean")).unwrap().to_string())
            .collect();
        assert_eq!(got, want, "ζ = {zeta}");
    }
}
