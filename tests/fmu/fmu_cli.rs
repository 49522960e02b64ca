//! `edgt package`: the command-line contract (paths, JSON, the default library next to the
//! executable, clear errors).

use crate::common;
use common::library;

use edgt::fmi2::gearbox::description::describe;
use edgt::model::Gearbox;
use edgt::model::params::REFERENCE_TOML;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(tag: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fmu_cli")
        .join(tag);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(exe: &Path, args: &[&str]) -> (i32, Value) {
    // A freshly copied executable can be "busy" for a moment: another test thread may fork
    // while the copy's write descriptor is still open, and the child inherits it (ETXTBSY).
    let mut attempt = 0;
    let out = loop {
        match Command::new(exe).args(args).output() {
            Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy && attempt < 100 => {
                attempt += 1;
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
            other => break other.unwrap(),
        }
    };
    let text = String::from_utf8_lossy(&out.stdout);
    let json = serde_json::from_str(text.trim()).unwrap_or(Value::Null);
    (out.status.code().unwrap_or(-1), json)
}

fn edgt() -> &'static Path {
    Path::new(env!("CARGO_BIN_EXE_edgt"))
}

#[test]
fn description_only_writes_the_design_card() {
    let out = tmp("description");
    let (code, j) = run(
        edgt(),
        &[
            "package",
            "--description-only",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ],
    );
    assert_eq!(code, 0, "{j}");
    let d = describe(&Gearbox::reference()).unwrap();
    assert_eq!(j["guid"], d.guid.as_str());
    assert_eq!(j["model_identifier"], "EncasedDifferentialGearbox");
    let path = PathBuf::from(j["model_description"].as_str().unwrap());
    assert_eq!(std::fs::read_to_string(path).unwrap(), d.xml);
}

#[test]
fn package_with_an_explicit_library_and_config() {
    let out = tmp("explicit");
    let config = out.join("gearbox.toml");
    let toml = REFERENCE_TOML.replacen("viscosity = 0.04", "viscosity = 0.045", 1);
    std::fs::write(&config, &toml).unwrap();
    let lib = library();
    let (code, j) = run(
        edgt(),
        &[
            "package",
            "--config",
            config.to_str().unwrap(),
            "--out",
            out.join("fmu").to_str().unwrap(),
            "--library",
            lib.to_str().unwrap(),
            "--json",
        ],
    );
    assert_eq!(code, 0, "{j}");
    let fmu = PathBuf::from(j["fmu"].as_str().unwrap());
    assert!(fmu.ends_with("EncasedDifferentialGearbox.fmu") && fmu.exists());
    let gb = Gearbox::from_toml_str(&toml, &[]).unwrap();
    assert_eq!(j["guid"], describe(&gb).unwrap().guid.as_str());
    // The text form prints the path.
    let text = Command::new(edgt())
        .args(["package", "--config", config.to_str().unwrap(), "--out"])
        .arg(out.join("fmu"))
        .arg("--library")
        .arg(&lib)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&text.stdout).into_owned();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines,
        [
            fmu.to_str().unwrap(),
            out.join("fmu/EncasedDifferentialGearbox_OspModelDescription.xml")
                .to_str()
                .unwrap()
        ]
    );
}

/// `--partners` adds Engine.fmu, Propeller.fmu and Hull.fmu with their OSP files, named in the
/// JSON with their GUIDs; packaging twice gives the same bytes (deterministic build).
#[test]
fn package_with_the_propulsion_partners() {
    let out = tmp("partners");
    let lib = library();
    let args = |dir: &Path| {
        vec![
            "package".to_string(),
            "--partners".into(),
            "--out".into(),
            dir.to_str().unwrap().into(),
            "--library".into(),
            lib.to_str().unwrap().into(),
            "--json".into(),
        ]
    };
    let a: Vec<String> = args(&out.join("a"));
    let (code, j) = run(edgt(), &a.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(code, 0, "{j}");
    assert!(PathBuf::from(j["osp_model_description"].as_str().unwrap()).exists());
    let partners = j["partners"].as_array().unwrap();
    let ids: Vec<&str> = partners
        .iter()
        .map(|p| p["model_identifier"].as_str().unwrap())
        .collect();
    assert_eq!(ids, ["Engine", "Propeller", "Hull"]);
    for p in partners {
        let id = p["model_identifier"].as_str().unwrap();
        let fmu = PathBuf::from(p["fmu"].as_str().unwrap());
        assert!(fmu.ends_with(format!("{id}.fmu")) && fmu.exists());
        assert!(PathBuf::from(p["osp_model_description"].as_str().unwrap()).exists());
        assert_eq!(p["guid"].as_str().unwrap().len(), 38);
    }
    let b: Vec<String> = args(&out.join("b"));
    let (code, _) = run(edgt(), &b.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(code, 0);
    for name in ["EncasedDifferentialGearbox", "Engine", "Propeller", "Hull"] {
        for file in [
            format!("{name}.fmu"),
            format!("{name}_OspModelDescription.xml"),
        ] {
            let x = std::fs::read(out.join("a").join(&file)).unwrap();
            let y = std::fs::read(out.join("b").join(&file)).unwrap();
            assert!(x == y, "{file} differs between two runs");
        }
    }
    // --partners and --description-only exclude each other.
    let (code, _) = run(
        edgt(),
        &[
            "package",
            "--partners",
            "--description-only",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_ne!(code, 0);
}

#[test]
fn default_library_is_next_to_the_executable() {
    // A copy of the executable alone: the error says how to build the library.
    let alone = tmp("alone");
    let exe = alone.join("edgt");
    std::fs::copy(edgt(), &exe).unwrap();
    let (code, j) = run(
        &exe,
        &["package", "--out", alone.to_str().unwrap(), "--json"],
    );
    assert_ne!(code, 0);
    let e = j["error"].as_str().unwrap();
    assert!(
        e.contains("libedgt.so") && e.contains("cargo build --release"),
        "{e}"
    );
    // With libedgt.so beside it, the default works.
    std::fs::copy(library(), alone.join("libedgt.so")).unwrap();
    let (code, j) = run(
        &exe,
        &[
            "package",
            "--out",
            alone.join("out").to_str().unwrap(),
            "--json",
        ],
    );
    assert_eq!(code, 0, "{j}");
    assert!(Path::new(j["fmu"].as_str().unwrap()).exists());
}

#[test]
fn bad_inputs_fail_with_one_line() {
    let out = tmp("bad");
    let (code, j) = run(
        edgt(),
        &[
            "package",
            "--config",
            "/nonexistent.toml",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ],
    );
    assert_ne!(code, 0);
    assert!(
        j["error"].as_str().unwrap().contains("/nonexistent.toml"),
        "{j}"
    );
    let config = out.join("bad.toml");
    std::fs::write(
        &config,
        REFERENCE_TOML.replacen("planets = 3 ", "planets = 4 ", 1),
    )
    .unwrap();
    let (code, j) = run(
        edgt(),
        &[
            "package",
            "--config",
            config.to_str().unwrap(),
            "--description-only",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ],
    );
    assert_ne!(code, 0);
    assert!(j["error"].as_str().unwrap().contains("planets"), "{j}");
}

/// `edgt package` warns about a design's defaults that the FMU then carries (no `[rating]`, no
/// `name`), and refuses to replace the FMU of another design with the same model identifier
/// (names that differ only by '-' and '_').
#[test]
fn package_warns_about_defaults_and_refuses_a_clashing_identifier() {
    let out = tmp("defaults");
    let lib = library();
    let unnamed: String = REFERENCE_TOML
        .lines()
        .filter(|l| {
            !l.starts_with("power =")
                && !l.starts_with("input_speed_rpm =")
                && !l.starts_with("[rating]")
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let write = |name: &str, text: &str| {
        let p = out.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let package = |config: &Path| {
        Command::new(edgt())
            .args(["package", "--config"])
            .arg(config)
            .args(["--library", lib.to_str().unwrap(), "--out"])
            .arg(&out)
            .output()
            .unwrap()
    };
    let o = package(&write("unnamed.toml", &unnamed));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("no [rating]") && err.contains("1000 kW at 3000 r/min"),
        "{err}"
    );
    assert!(
        err.contains("no name") && err.contains("name = \"MyDesign\""),
        "{err}"
    );
    let o = package(&write(
        "dash.toml",
        &format!("name = \"MyBox-1\"\n{REFERENCE_TOML}"),
    ));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("has '-'") && err.contains("\"MyBox_1\""),
        "{err}"
    );
    assert!(
        !err.contains("no name") && !err.contains("no [rating]"),
        "{err}"
    );
    // The same design again replaces its own FMU; the other spelling is refused.
    let o = package(&write(
        "dash.toml",
        &format!("name = \"MyBox-1\"\n{REFERENCE_TOML}"),
    ));
    assert!(o.status.success());
    let o = package(&write(
        "underscore.toml",
        &format!("name = \"MyBox_1\"\n{REFERENCE_TOML}"),
    ));
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("\"MyBox-1\"")
            && err.contains("EncasedDifferentialGearbox_MyBox_1")
            && err.contains("rename"),
        "{err}"
    );
}
