//! The behaviour a restructuring must keep, bit for bit (a regression check, not physics): every
//! FMU variable over scripted runs of the packaged FMUs (torque steps and a reversal in free
//! speed, both mesh models, prescribed speed, a second design, the three partners through their
//! own manoeuvres), every modelDescription.xml and documentation page, and the `edgt` JSON of static, modes, matrices,
//! steady, simulate, campbell, rate and study (timings left out), against tests/data/golden.json.
//!
//! Each entry is a digest: the SHA-256 of the exact bits, and of the numbers their count, sum,
//! sum of magnitudes, sum of squares and index-weighted sum. The test requires the numbers'
//! digest to 1e-9 and the text around them exactly; `EDGT_GOLDEN_EXACT=1` requires every bit
//! (the check while restructuring, on the machine that wrote the file: another CPU's libm may
//! round a last bit differently). A deliberate change of behaviour regenerates the file:
//! `EDGT_GOLDEN_WRITE=1 cargo test --release --test golden`, and the commit says why.

#[path = "common/capture.rs"]
mod capture;
mod common;
mod importer;

use edgt::fmi2::partner::Kind;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::{FmiImport, FmiInstance};
use importer::{init_log, package, partner_fmu};
use serde_json::Value;
use sha2::{Digest as _, Sha256};
use std::collections::BTreeMap;
use std::path::Path;

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/golden.json");

fn hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// What is kept of one series of numbers (or of a JSON text and its numbers).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Digest {
    /// SHA-256 of the exact bits (numbers) or text.
    exact: String,
    /// SHA-256 of the text with every number replaced by '#' (empty for a plain series).
    text: String,
    count: usize,
    /// Numbers that are NaN or infinite (left out of the sums).
    non_finite: usize,
    sum: f64,
    sum_abs: f64,
    sum_sq: f64,
    weighted: f64,
}

impl Digest {
    fn of(numbers: &[f64], exact: String, text: String) -> Digest {
        let mut d = Digest {
            exact,
            text,
            count: numbers.len(),
            non_finite: 0,
            sum: 0.0,
            sum_abs: 0.0,
            sum_sq: 0.0,
            weighted: 0.0,
        };
        for (i, &x) in numbers.iter().enumerate() {
            if !x.is_finite() {
                d.non_finite += 1;
                continue;
            }
            d.sum += x;
            d.sum_abs += x.abs();
            d.sum_sq += x * x;
            d.weighted += (i + 1) as f64 * x;
        }
        d
    }

    /// The same numbers to 1e-9 of their magnitude and the same text.
    fn close(&self, other: &Digest) -> bool {
        let scale = self.sum_abs.max(other.sum_abs).max(1e-300);
        let near = |a: f64, b: f64, s: f64| a == b || (a - b).abs() <= 1e-9 * s;
        self.count == other.count
            && self.non_finite == other.non_finite
            && self.text == other.text
            && near(self.sum, other.sum, scale)
            && near(self.sum_abs, other.sum_abs, scale)
            && near(
                self.sum_sq,
                other.sum_sq,
                self.sum_sq.max(other.sum_sq).max(1e-300),
            )
            && near(
                self.weighted,
                other.weighted,
                scale * self.count.max(1) as f64,
            )
    }
}

/// An input change before a step: (step index, variable, value).
type Event = (usize, &'static str, f64);

/// One scripted run: start values (reals, integers), events, steps of `h`.
struct Script {
    name: &'static str,
    reals: &'static [(&'static str, f64)],
    integers: &'static [(&'static str, i32)],
    events: &'static [Event],
    steps: usize,
    h: f64,
}

/// Every Real and Integer variable that the FMU computes (outputs, calculated parameters),
/// after every step, hashed per variable; the statuses of the steps too.
fn record(import: &Fmi2Import, s: &Script) -> BTreeMap<String, Digest> {
    let md = import.model_description();
    let mut reals = vec![];
    let mut integers = vec![];
    for v in &md.model_variables.variables {
        let computed = matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        );
        match &v.elem {
            ScalarVariableElement::Real(_) if computed => {
                reals.push((v.name.clone(), v.value_reference))
            }
            ScalarVariableElement::Integer(_) if computed => {
                integers.push((v.name.clone(), v.value_reference))
            }
            _ => {}
        }
    }
    let vr = |name: &str| {
        md.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", s.name))
            .value_reference
    };
    let mut inst: InstanceCS = import.instantiate_cs(s.name, false, true).unwrap();
    for &(name, value) in s.integers {
        inst.set_integer(&[vr(name)], &[value]).unwrap();
    }
    for &(name, value) in s.reals {
        inst.set_real(&[vr(name)], &[value]).unwrap();
    }
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut series: Vec<Vec<f64>> = vec![vec![]; reals.len() + integers.len()];
    let mut statuses = String::new();
    let mut t = 0.0;
    let sample = |inst: &mut InstanceCS, series: &mut Vec<Vec<f64>>| {
        for (k, (_, r)) in reals.iter().enumerate() {
            let mut v = [0.0];
            inst.get_real(&[*r], &mut v).unwrap();
            series[k].push(v[0]);
        }
        for (k, (_, r)) in integers.iter().enumerate() {
            let mut v = [0];
            inst.get_integer(&[*r], &mut v).unwrap();
            series[reals.len() + k].push(f64::from(v[0]));
        }
    };
    sample(&mut inst, &mut series);
    for step in 0..s.steps {
        for &(at, name, value) in s.events {
            if at == step {
                let r = vr(name);
                let is_integer = integers.iter().any(|(n, _)| n == name)
                    || md.model_variables.variables.iter().any(|v| {
                        v.name == name && matches!(v.elem, ScalarVariableElement::Integer(_))
                    });
                if is_integer {
                    inst.set_integer(&[r], &[value as i32]).unwrap();
                } else {
                    inst.set_real(&[r], &[value]).unwrap();
                }
            }
        }
        let status = inst.do_step(t, s.h, true);
        statuses.push_str(&format!("{status:?};"));
        if status.is_err() {
            break;
        }
        t += s.h;
        sample(&mut inst, &mut series);
    }
    let mut out: BTreeMap<String, Digest> = reals
        .iter()
        .chain(&integers)
        .zip(&series)
        .map(|((name, _), values)| {
            let bits: Vec<u8> = values
                .iter()
                .flat_map(|x| x.to_bits().to_le_bytes())
                .collect();
            (
                format!("{}/{name}", s.name),
                Digest::of(values, hex(&bits), String::new()),
            )
        })
        .collect();
    out.insert(format!("{}/statuses", s.name), text_digest(&statuses));
    out
}

/// A text without numbers to compare: exact.
fn text_digest(text: &str) -> Digest {
    Digest::of(&[], hex(text.as_bytes()), hex(text.as_bytes()))
}

/// A JSON value: its numbers in order, and its text with every number as '#'.
fn json_digest(v: &Value) -> Digest {
    fn walk(v: &Value, numbers: &mut Vec<f64>) -> Value {
        match v {
            Value::Number(n) => {
                numbers.push(n.as_f64().unwrap_or(f64::NAN));
                Value::String("#".into())
            }
            Value::Array(items) => Value::Array(items.iter().map(|x| walk(x, numbers)).collect()),
            Value::Object(map) => Value::Object(
                map.iter()
                    .map(|(k, x)| (k.clone(), walk(x, numbers)))
                    .collect(),
            ),
            other => other.clone(),
        }
    }
    let mut numbers = vec![];
    let shape = walk(v, &mut numbers);
    Digest::of(
        &numbers,
        hex(v.to_string().as_bytes()),
        hex(shape.to_string().as_bytes()),
    )
}

/// A CSV text: its numeric cells in order, and the text with every numeric cell as '#'.
fn csv_digest(text: &str) -> Digest {
    let mut numbers = vec![];
    let mut shape = String::new();
    for line in text.lines() {
        let cells: Vec<String> = line
            .split(',')
            .map(|c| match c.parse::<f64>() {
                Ok(x) if x.is_finite() => {
                    numbers.push(x);
                    "#".to_string()
                }
                _ => c.to_string(),
            })
            .collect();
        shape.push_str(&cells.join(","));
        shape.push('\n');
    }
    Digest::of(&numbers, hex(text.as_bytes()), hex(shape.as_bytes()))
}

/// A text file inside an FMU.
fn entry_hash(fmu: &Path, entry: &str) -> Digest {
    let file = std::fs::File::open(fmu).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut text = String::new();
    std::io::Read::read_to_string(&mut zip.by_name(entry).unwrap(), &mut text).unwrap();
    text_digest(&text)
}

/// The model description and the documentation page of an FMU, under `name`.
fn description_hash(fmu: &Path, name: &str) -> [(String, Digest); 2] {
    [
        (
            format!("xml/{name}"),
            entry_hash(fmu, "modelDescription.xml"),
        ),
        (
            format!("doc/{name}"),
            entry_hash(fmu, "documentation/index.html"),
        ),
    ]
}

const RATIO_LOAD: f64 = 3183.0 * 9.863636363636363;

const GEARBOX_RUNS: &[Script] = &[
    // Free speed through a torque drop, a reversal to astern torque and back (resolved).
    Script {
        name: "free_resolved",
        reals: &[
            ("initial_speed", 314.159),
            ("input_inertia", 12.0),
            ("output_inertia", 2500.0),
            ("input_torque", 3183.0),
            ("load_torque", RATIO_LOAD),
        ],
        integers: &[("speed_mode", 1)],
        events: &[
            (10, "input_torque", 2000.0),
            (20, "input_torque", -100.0),
            (30, "input_torque", 3183.0),
        ],
        steps: 40,
        h: 1e-3,
    },
    // The same manoeuvre in the averaged mesh model, with longer steps.
    Script {
        name: "free_averaged",
        reals: &[
            ("initial_speed", 314.159),
            ("input_inertia", 12.0),
            ("output_inertia", 2500.0),
            ("input_torque", 3183.0),
            ("load_torque", RATIO_LOAD),
        ],
        integers: &[("speed_mode", 1), ("mesh_model", 1)],
        events: &[
            (10, "input_torque", 2000.0),
            (20, "input_torque", -100.0),
            (30, "input_torque", 3183.0),
        ],
        steps: 40,
        h: 5e-3,
    },
    // Prescribed speed at the start values, a statistics window and spring planets.
    Script {
        name: "prescribed",
        reals: &[("statistics_start_time", 1e-3)],
        integers: &[],
        events: &[(10, "load_torque", 0.5 * RATIO_LOAD)],
        steps: 20,
        h: 2e-4,
    },
    Script {
        name: "prescribed_springs",
        reals: &[],
        integers: &[("planet_bearing_model", 1)],
        events: &[],
        steps: 10,
        h: 2e-4,
    },
    // From rest.
    Script {
        name: "from_rest",
        reals: &[
            ("initial_speed", 0.0),
            ("input_inertia", 20.0),
            ("output_inertia", 500.0),
            ("input_torque", 3183.0),
            ("load_torque", 0.0),
        ],
        integers: &[("speed_mode", 1)],
        events: &[],
        steps: 30,
        h: 1e-3,
    },
];

const MARINE_RUN: Script = Script {
    name: "marine2mw",
    reals: &[],
    integers: &[],
    events: &[],
    steps: 10,
    h: 2e-4,
};

const ENGINE_RUN: Script = Script {
    name: "engine",
    reals: &[("shaft_speed", 314.159)],
    integers: &[],
    events: &[
        (5, "speed_set_point", 280.0),
        (15, "speed_set_point", -200.0),
        (25, "shaft_speed", 100.0),
        (30, "shaft_speed", -50.0),
    ],
    steps: 40,
    h: 0.05,
};

const PROPELLER_RUN: Script = Script {
    name: "propeller",
    reals: &[("shaft_speed", 31.8), ("ship_speed", 6.0)],
    integers: &[],
    events: &[
        (3, "immersion", 0.3),
        (6, "shaft_speed", -20.0),
        (9, "ship_speed", -1.0),
    ],
    steps: 12,
    h: 0.1,
};

const HULL_RUN: Script = Script {
    name: "hull",
    reals: &[("thrust", 2e5)],
    integers: &[],
    events: &[(10, "thrust", -1e5)],
    steps: 20,
    h: 0.5,
};

fn cli(args: &[&str]) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_edgt"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let mut v: Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|_| panic!("{args:?}: {}", String::from_utf8_lossy(&out.stderr)));
    strip_timings(&mut v);
    v
}

/// Wall-clock fields vary from run to run.
fn strip_timings(v: &mut Value) {
    match v {
        Value::Object(map) => {
            map.retain(|k, _| !k.ends_with("_seconds"));
            map.values_mut().for_each(strip_timings);
        }
        Value::Array(items) => items.iter_mut().for_each(strip_timings),
        _ => {}
    }
}

fn cli_hashes() -> BTreeMap<String, Digest> {
    let dir = std::env::temp_dir().join(format!("edgt-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let study = dir.join("golden.toml");
    std::fs::write(
        &study,
        format!(
            "title = \"golden\"\ngearbox = '{}/gearboxes/reference.toml'\npower_kw = 1000\n\
             bearings = [\"journal\", \"spring\"]\nmetrics = [\"rms_dynamic\", \"rms\", \"deviation\", \
             \"contact_stress\", \"root_stress\"]\n[speed]\nfrom = 1000\nto = 5000\nstep = 2000\n\
             [vary]\npath = \"differential.planet_bearing.clearance_ratio\"\nvalues = [0.0005, 0.002]\n",
            env!("CARGO_MANIFEST_DIR")
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let (study, out) = (study.to_str().unwrap(), out.to_str().unwrap());
    let commands: Vec<(&str, Vec<&str>)> = vec![
        ("static", vec!["static", "--json"]),
        (
            "static_marine2mw",
            vec!["static", "--config", "gearboxes/marine2mw.toml", "--json"],
        ),
        ("modes", vec!["modes", "--speed", "3000", "--json"]),
        ("matrices", vec!["matrices", "--speed", "2000", "--json"]),
        ("steady", vec!["steady", "--speed", "3000", "--json"]),
        (
            "steady_marine2mw",
            vec!["steady", "--config", "gearboxes/marine2mw.toml", "--json"],
        ),
        (
            "simulate",
            vec![
                "simulate",
                "--speed",
                "3000",
                "--duration",
                "0.02",
                "--settle",
                "0.01",
                "--json",
            ],
        ),
        (
            "simulate_free",
            vec![
                "simulate",
                "--speed",
                "0",
                "--speed-mode",
                "free",
                "--input-torque",
                "3183",
                "--propeller",
                "30.95",
                "--input-inertia",
                "20",
                "--output-inertia",
                "5000",
                "--duration",
                "0.2",
                "--json",
            ],
        ),
        (
            "simulate_averaged",
            vec![
                "simulate",
                "--speed",
                "3000",
                "--duration",
                "0.05",
                "--settle",
                "0.02",
                "--mesh-model",
                "averaged",
                "--json",
            ],
        ),
        (
            "campbell",
            vec!["campbell", "--speeds", "1000:3000:500", "--json"],
        ),
        (
            "rate",
            vec![
                "rate",
                "--pair",
                "examples/rating/iso-tr-6336-30-example-1.toml",
                "--json",
            ],
        ),
        (
            "study",
            vec!["study", study, "--out", out, "--jobs", "1", "--json"],
        ),
    ];
    let mut hashes = BTreeMap::new();
    for (name, args) in commands {
        let v = cli(&args);
        // The study's JSON holds the scratch folder's paths: its CSV is the result.
        let digest = if name == "study" {
            csv_digest(&std::fs::read_to_string(format!("{out}/golden.csv")).unwrap())
        } else {
            json_digest(&v)
        };
        hashes.insert(format!("cli/{name}"), digest);
    }
    hashes
}

#[test]
fn behaviour_is_the_golden_one() {
    init_log();
    let mut now: BTreeMap<String, Digest> = BTreeMap::new();
    let reference = importer::reference_fmu();
    let gearbox = fmi::import::from_path(reference).unwrap();
    for s in GEARBOX_RUNS {
        now.extend(record(&gearbox, s));
    }
    now.extend(description_hash(reference, "reference"));
    let marine = package(
        "golden-marine2mw",
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/gearboxes/marine2mw.toml"
        ))
        .unwrap(),
    );
    now.extend(record(
        &fmi::import::from_path(&marine).unwrap(),
        &MARINE_RUN,
    ));
    now.extend(description_hash(&marine, "marine2mw"));
    for (kind, script) in [
        (Kind::Engine, &ENGINE_RUN),
        (Kind::Propeller, &PROPELLER_RUN),
        (Kind::Hull, &HULL_RUN),
    ] {
        let fmu = partner_fmu(kind);
        now.extend(record(&fmi::import::from_path(fmu).unwrap(), script));
        now.extend(description_hash(fmu, kind.model_identifier()));
    }
    now.extend(cli_hashes());
    if std::env::var_os("EDGT_GOLDEN_WRITE").is_some() {
        std::fs::write(GOLDEN, serde_json::to_string_pretty(&now).unwrap() + "\n").unwrap();
        eprintln!("wrote {GOLDEN} ({} entries)", now.len());
        return;
    }
    let golden: BTreeMap<String, Digest> =
        serde_json::from_str(&std::fs::read_to_string(GOLDEN).unwrap()).unwrap();
    let exact = std::env::var_os("EDGT_GOLDEN_EXACT").is_some();
    let keys: std::collections::BTreeSet<&String> = now.keys().chain(golden.keys()).collect();
    let mut differ = vec![];
    let mut not_bitwise = 0;
    for k in keys {
        match (now.get(k), golden.get(k)) {
            (Some(a), Some(b)) if a.exact == b.exact => {}
            (Some(a), Some(b)) if !exact && a.close(b) => not_bitwise += 1,
            _ => differ.push(k),
        }
    }
    assert!(
        differ.is_empty(),
        "{} of {} entries differ from tests/data/golden.json{}: {differ:?}",
        differ.len(),
        golden.len(),
        if exact { " (bit for bit)" } else { "" }
    );
    eprintln!(
        "golden: {} entries, {} bit for bit, {not_bitwise} within 1e-9 only",
        golden.len(),
        golden.len() - not_bitwise
    );
}
