//! The FMI Compliance Checker (the Modelica Association's fmuCheck) on every packaged variant:
//! the reference gearbox, self-consistent planet bearings, spring-supported planets, and other
//! planet counts (N = 2, M = 3), each with an input file that steps the torques; and on the
//! propulsion partners (engine, propeller, hull), each with an input file that moves its
//! inputs. Every run must report 0 warnings and 0 errors from the checker and from the FMU, and
//! write finite outputs.
//!
//! The checker is the one build/fmucheck builds from third_party/ into target/fmucheck, or the
//! one the environment variable FMUCHECK names. build/test builds it and exports FMUCHECK, so
//! there a missing checker fails the run; a bare `cargo test` without a build says SKIPPED.

use crate::importer;

use edgt::fmi2::partner::Kind;
use edgt::model::params::REFERENCE_TOML;
use importer::{package, partner_fmu};
use std::path::Path;
use std::path::PathBuf;
use std::process::Command;

/// FMUCHECK when set (then it must be there), else build/fmucheck's build when present.
fn checker() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("FMUCHECK") {
        let p = PathBuf::from(p);
        assert!(
            p.is_file(),
            "FMUCHECK={} is not a file (build/fmucheck builds the checker)",
            p.display()
        );
        return Some(p);
    }
    let built = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmucheck/fmuCheck.linux64");
    built.is_file().then_some(built)
}

const SKIPPED: &str = "SKIPPED: no FMI Compliance Checker: build/fmucheck builds it from \
                       third_party/ into target/fmucheck (build/test does), or set FMUCHECK";

#[test]
fn the_compliance_checker_passes_every_variant() {
    let Some(fmucheck) = checker() else {
        eprintln!("{SKIPPED}");
        return;
    };
    let variants = [
        ("reference", REFERENCE_TOML.to_string()),
        (
            "self-consistent",
            REFERENCE_TOML.replacen("mode = \"paper\"", "mode = \"self-consistent\"", 2),
        ),
        (
            "spring",
            REFERENCE_TOML.replacen(
                "planet_support = \"journal\"",
                "planet_support = \"spring\"",
                1,
            ),
        ),
        (
            "n2-m3",
            REFERENCE_TOML
                .replacen("planets = 3 ", "planets = 2 ", 1)
                .replacen("planets = 5 ", "planets = 3 ", 1),
        ),
    ];
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("compliance");
    std::fs::create_dir_all(&dir).unwrap();
    // Rated torques, then a +10 % input torque step (the checker re-applies them every step).
    let td = edgt::fmi2::gearbox::variables::rated_input_torque(&edgt::model::Gearbox::reference());
    let tl = edgt::model::kinematics::Ratios::new(&edgt::model::Gearbox::reference()).overall * td;
    let inputs = dir.join("inputs.csv");
    std::fs::write(
        &inputs,
        format!(
            "time,input_torque,load_torque\n0,{td},{tl}\n0.02,{td},{tl}\n0.021,{},{tl}\n0.05,{},{tl}\n",
            1.1 * td,
            1.1 * td
        ),
    )
    .unwrap();
    for (tag, toml) in variants {
        assert_ne!(
            tag == "reference",
            toml != REFERENCE_TOML,
            "{tag} is a variant"
        );
        let fmu = package(&format!("compliance-{tag}"), &toml);
        check(&fmucheck, &fmu, &inputs, &dir, tag, 52);
    }
}

/// Runs the checker on `fmu` for 0.05 s at 1 ms with `inputs`; 0 warnings, 0 errors, finite
/// output rows (`rows` including the header).
fn check(fmucheck: &Path, fmu: &Path, inputs: &Path, dir: &Path, tag: &str, rows: usize) {
    let (log, csv) = (
        dir.join(format!("{tag}.log")),
        dir.join(format!("{tag}.csv")),
    );
    let out = Command::new(fmucheck)
        .args(["-k", "cs", "-h", "1e-3", "-s", "0.05", "-l", "3", "-i"])
        .arg(inputs)
        .arg("-e")
        .arg(&log)
        .arg("-o")
        .arg(&csv)
        .arg(fmu)
        .output()
        .expect("run fmuCheck");
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(out.status.success(), "{tag}: fmuCheck failed\n{text}");
    for wanted in ["0 Warning(s)", "0 Error(s)", "0 warning(s) and error(s)"] {
        assert!(text.contains(wanted), "{tag}: '{wanted}' missing\n{text}");
    }
    let table = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(
        table.lines().count(),
        rows,
        "{tag}: header and {} rows",
        rows - 1
    );
    for row in &lines[1..] {
        for cell in row.split(',') {
            let v: f64 = cell.parse().unwrap_or(f64::NAN);
            assert!(v.is_finite(), "{tag}: '{cell}' in {row}");
        }
    }
}

#[test]
fn the_compliance_checker_passes_the_propulsion_partners() {
    let Some(fmucheck) = checker() else {
        eprintln!("{SKIPPED}");
        return;
    };
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("compliance-partners");
    std::fs::create_dir_all(&dir).unwrap();
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    let inputs = [
        (
            Kind::Engine,
            format!("time,shaft_speed,speed_set_point\n0,{w},{w}\n0.02,{w},{w}\n0.021,{},{}\n0.05,{},{}\n", 0.95 * w, 0.9 * w, 0.95 * w, 0.9 * w),
        ),
        (
            Kind::Propeller,
            "time,shaft_speed,ship_speed,immersion\n0,31.85,9.47,1\n0.02,31.85,9.47,1\n0.021,-20,9,0.5\n0.05,-20,9,0.5\n".to_string(),
        ),
        (
            Kind::Hull,
            "time,thrust\n0,74000\n0.02,74000\n0.021,-50000\n0.05,-50000\n".to_string(),
        ),
    ];
    for (kind, text) in inputs {
        let tag = kind.model_identifier();
        let path = dir.join(format!("{tag}-inputs.csv"));
        std::fs::write(&path, text).unwrap();
        check(&fmucheck, partner_fmu(kind), &path, &dir, tag, 52);
    }
}
