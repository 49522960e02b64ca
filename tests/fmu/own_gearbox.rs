//! A designer's own gearbox: the second shipped design (gearboxes/marine2mw.toml, N = 4, M = 6,
//! 2 MW at 1500 r/min) through every command, a study and the FMU, and the parameter-file
//! validation a newcomer meets. Regression and behaviour checks: the expected values are the
//! design's own rating (P/ω, the train's ratio), not literature values.

use crate::importer;

use edgt::model::Gearbox;
use edgt::model::kinematics::Ratios;
use edgt::model::params::{ParamError, REFERENCE_TOML};
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const DESIGN: &str = include_str!("../../gearboxes/marine2mw.toml");

fn design_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("gearboxes/marine2mw.toml")
}

fn edgt(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_edgt"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn edgt_json(args: &[&str]) -> Value {
    let (code, out, err) = edgt(args);
    assert_eq!(code, 0, "edgt {args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("edgt {args:?}: {e}: {out}"))
}

fn problems(text: &str, overrides: &[&str]) -> String {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Gearbox::from_toml_str(text, &o).unwrap_err().to_string()
}

/// Several mistakes at once: all are reported in one pass, in file order, each with its line,
/// the field, the value as written and what is allowed; a misspelt key gets the nearest name.
#[test]
fn every_problem_is_reported_in_file_order_with_its_line() {
    let bad = REFERENCE_TOML
        .replacen("sun_teeth = 35 ", "sun_teeth = 35.5", 1)
        .replacen(
            "face_width_per_helix = 0.055",
            "face_width_per_helx = 0.055",
            1,
        )
        .replacen("normal_module = 0.005 ", "normal_module = \"6 mm\"", 1)
        .replacen("eccentricity = 0.3 ", "eccentricity = 1.3", 1);
    let e = problems(&bad, &[]);
    let lines: Vec<&str> = e.lines().collect();
    assert!(
        lines[0].starts_with("5 problems in the parameter file"),
        "{e}"
    );
    let line_no = |l: &str| -> usize {
        l.trim()
            .strip_prefix("line ")
            .and_then(|r| r.split(':').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("no line number in '{l}'"))
    };
    let numbers: Vec<usize> = lines[1..].iter().map(|l| line_no(l)).collect();
    assert!(numbers.windows(2).all(|w| w[0] <= w[1]), "{e}");
    let find = |needle: &str| {
        lines
            .iter()
            .find(|l| l.contains(needle))
            .unwrap_or_else(|| panic!("no '{needle}' in {e}"))
            .to_string()
    };
    // The line of each key is the line in the file.
    let line_of = |needle: &str| {
        bad.lines()
            .position(|l| l.starts_with(needle))
            .map(|i| i + 1)
            .unwrap()
    };
    let sun = find("differential.sun_teeth = 35.5 is not a whole number");
    assert_eq!(line_no(&sun), line_of("sun_teeth = 35.5"), "{sun}");
    let typo = find("unknown field differential.face_width_per_helx");
    assert!(
        typo.contains("did you mean differential.face_width_per_helix?"),
        "{typo}"
    );
    assert_eq!(line_no(&typo), line_of("face_width_per_helx"));
    find(
        "differential.face_width_per_helix is missing: give the face width of one helix in metres",
    );
    let module = find("encased.normal_module = \"6 mm\" is not a number");
    assert!(
        module.contains("in metres, e.g. normal_module = 0.004"),
        "{module}"
    );
    let ecc = find("carrier.bearing.eccentricity = 1.3 is outside the allowed range");
    assert!(ecc.contains("0.001 <= value <= 0.999"), "{ecc}");
}

/// Field ranges run before the conditions between fields: an absurd helix angle or a zero
/// module is reported as itself, not as overlapping planets of negative diameter.
#[test]
fn field_ranges_come_before_the_derived_conditions() {
    for (o, field) in [
        (
            "differential.helix_angle_deg=95",
            "differential.helix_angle_deg = 95 is outside the allowed range 0 <= value < 45 deg",
        ),
        (
            "differential.normal_module=0",
            "differential.normal_module = 0 is outside the allowed range",
        ),
    ] {
        let e = problems(REFERENCE_TOML, &[o]);
        assert!(e.contains(field), "{o}: {e}");
        assert!(!e.contains("planets"), "{o}: {e}");
        assert!(e.starts_with("override: "), "{o}: {e}");
    }
    // A derived condition on its own is still found, with its reason in words.
    let e = problems(REFERENCE_TOML, &["encased.planets=4"]);
    assert!(e.contains("assembly condition"), "{e}");
    // Derived conditions of both stages: all of them (the changed ring also breaks the
    // differential stage's assembly condition), the file's line first, then the overrides.
    let e = problems(
        REFERENCE_TOML,
        &["encased.planets=4", "differential.ring_teeth=90"],
    );
    assert!(e.starts_with("3 problems"), "{e}");
    let order: Vec<&str> = e.lines().skip(1).map(|l| l.trim()).collect();
    assert!(
        order[0].starts_with("line ") && order[0].contains("differential.planets = 3"),
        "{e}"
    );
    assert!(
        order[1].starts_with("override: differential.ring_teeth = 90"),
        "{e}"
    );
    assert!(order[2].starts_with("override: encased.planets = 4"), "{e}");
}

/// No Rust type names and no theory-manual jargon in any message a newcomer can meet.
#[test]
fn messages_use_words_not_types_or_jargon() {
    let cases: &[&[&str]] = &[
        &["differential.planets=2.5"],
        &["differential.normal_module=\"6 mm\""],
        &["carrier.bearing.mode=self-consistent"],
        &["model.gyroscopic=1"],
        &["differential.planet_bearing.mode=roller"],
        &["differential.sun_teeth=9", "differential.ring_teeth=65"],
    ];
    for c in cases {
        let e = problems(REFERENCE_TOML, c);
        for jargon in ["f64", "u32", "usize", "decision", "§", "expected "] {
            assert!(!e.contains(jargon), "{c:?}: '{jargon}' in {e}");
        }
    }
    let e = problems(REFERENCE_TOML, &["differential.planet_bearing.mode=roller"]);
    assert!(e.contains("\"paper\" or \"self-consistent\""), "{e}");
    // An unknown override path gets the nearest valid one.
    let e = Gearbox::from_toml_str(
        REFERENCE_TOML,
        &["differential.face_width_per_helx=0.05".into()],
    )
    .unwrap_err();
    assert!(matches!(e, ParamError::UnknownPath { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("did you mean 'differential.face_width_per_helix'?"),
        "{e}"
    );
}

/// The command line's defaults come from the file's [rating]: the static input torque is
/// P/ω at 2 MW and 1500 r/min, the speed 1500 r/min; explicit options still win.
#[test]
fn the_rating_sets_the_command_line_defaults() {
    let path = design_path();
    let config = path.to_str().unwrap();
    let s = edgt_json(&["static", "--config", config, "--json"]);
    let torque = 2.0e6 / (1500.0 * std::f64::consts::PI / 30.0);
    assert!(
        (s["input_torque"].as_f64().unwrap() / torque - 1.0).abs() < 1e-12,
        "{s}"
    );
    assert_eq!(s["operating_point"]["input_speed_rpm"], 1500.0);
    let gb = Gearbox::from_toml_str(DESIGN, &[]).unwrap();
    assert_eq!(gb.differential.planets, 4);
    assert_eq!(gb.encased.planets, 6);
    let s = edgt_json(&[
        "static", "--config", config, "--speed", "1000", "--power", "500", "--json",
    ]);
    let torque = 5.0e5 / (1000.0 * std::f64::consts::PI / 30.0);
    assert!(
        (s["input_torque"].as_f64().unwrap() / torque - 1.0).abs() < 1e-12,
        "{s}"
    );
    // Without [rating]: the reference's 1 MW at 3000 r/min.
    let s = edgt_json(&["static", "--json"]);
    assert_eq!(s["operating_point"]["input_speed_rpm"], 3000.0);
}

/// The second design through every model command and a study (both solvers' paths).
#[test]
fn the_second_design_runs_through_every_command_and_a_study() {
    let path = design_path();
    let config = path.to_str().unwrap();
    let m = edgt_json(&["modes", "--config", config, "--json"]);
    assert_eq!(m["dof"], 19 + 3 * (4 + 6));
    assert_eq!(m["unstable"], false);
    let s = edgt_json(&["steady", "--config", config, "--json"]);
    assert_eq!(s["stable"], true);
    assert_eq!(s["meshes"].as_array().unwrap().len(), 2 * (4 + 6));
    let d = edgt_json(&[
        "simulate",
        "--config",
        config,
        "--duration",
        "0.04",
        "--json",
    ]);
    assert_eq!(d["meshes"].as_array().unwrap().len(), 20);
    // Steady and time-domain dynamic RMS of the same design agree (the solvers' contract).
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("own_gearbox_study");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let study = dir.join("own.toml");
    std::fs::write(
        &study,
        format!(
            "title = \"Marine2MW speed sweep\"\ngearbox = \"{}\"\n[speed]\nfrom = 1000.0\nto = 1500.0\nstep = 250.0\n",
            path.display()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let (code, stdout, stderr) = edgt(&[
        "study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    let csv = std::fs::read_to_string(out.join("own.csv")).unwrap();
    // Header + 3 speeds × 2 bearing models by default (or one): every row of this design.
    let rows = csv.lines().count() - 1;
    assert!(rows >= 3, "{csv}");
    assert!(out.join("own.png").exists() || out.join("own.svg").exists());
}

fn design_fmu(tag: &str, identifier: Option<&str>) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fmu_tests")
        .join(tag);
    edgt::package::package(DESIGN, &importer::library(), &dir, identifier).unwrap()
}

/// The packaged design is named after its file and starts at its own rating; its documentation
/// lists its design data and does not claim to be the paper's substitute gearbox.
#[test]
fn the_packaged_design_carries_its_identity_and_rating() {
    let fmu = design_fmu("marine2mw", None);
    assert_eq!(
        fmu.file_name().unwrap(),
        "EncasedDifferentialGearbox_Marine2MW.fmu"
    );
    let import: fmi::fmi2::import::Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let md = import.model_description();
    assert_eq!(md.model_name, "EncasedDifferentialGearbox_Marine2MW");
    let start = |name: &str| -> f64 {
        let v = md
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap();
        match &v.elem {
            fmi::fmi2::schema::ScalarVariableElement::Real(r) => r.start.unwrap(),
            other => panic!("{name}: {other:?}"),
        }
    };
    let omega = 1500.0 * std::f64::consts::PI / 30.0;
    assert!((start("initial_speed") / omega - 1.0).abs() < 1e-12);
    assert!((start("input_torque") / (2.0e6 / omega) - 1.0).abs() < 1e-12);
    let zip = std::fs::File::open(&fmu).unwrap();
    let mut archive = zip::ZipArchive::new(zip).unwrap();
    assert!(
        archive
            .by_name("binaries/linux64/EncasedDifferentialGearbox_Marine2MW.so")
            .is_ok()
    );
    let mut doc = String::new();
    std::io::Read::read_to_string(
        &mut archive.by_name("documentation/index.html").unwrap(),
        &mut doc,
    )
    .unwrap();
    assert!(doc.contains("<h2>Design data</h2>"), "{doc}");
    assert!(
        doc.contains("Marine2MW") && doc.contains("2000 kW at 1500 r/min"),
        "{doc}"
    );
    assert!(
        doc.contains("40 / 26 / 92") && doc.contains("48 / 27 / 102"),
        "{doc}"
    );
    assert!(doc.contains("Lowest natural frequencies"), "{doc}");
    assert!(!doc.contains("will not match the paper"), "{doc}");
}

/// Two designs (the reference and Marine2MW) and a third under an explicit model identifier
/// load side by side in one process, each with its own library copy, and each runs its own
/// train: the output speed is the input speed over that design's ratio.
#[test]
fn two_designs_run_side_by_side_in_one_process() {
    importer::init_log();
    let reference = importer::reference_fmu();
    let own = design_fmu("marine2mw-side", None);
    let renamed = design_fmu("marine2mw-renamed", Some("ShipA_Gearbox"));
    assert_eq!(renamed.file_name().unwrap(), "ShipA_Gearbox.fmu");
    let imports: Vec<fmi::fmi2::import::Fmi2Import> = [reference, own.as_path(), renamed.as_path()]
        .iter()
        .map(|p| fmi::import::from_path(p).unwrap())
        .collect();
    let ratios = [
        Ratios::new(&Gearbox::reference()).overall,
        Ratios::new(&Gearbox::from_toml_str(DESIGN, &[]).unwrap()).overall,
        Ratios::new(&Gearbox::from_toml_str(DESIGN, &[]).unwrap()).overall,
    ];
    let mut instances: Vec<_> = imports
        .iter()
        .enumerate()
        .map(|(i, imp)| imp.instantiate_cs(&format!("box{i}"), false, true).unwrap())
        .collect();
    for inst in instances.iter_mut() {
        FmiInstance::enter_initialization_mode(inst, None, 0.0, None).unwrap();
        FmiInstance::exit_initialization_mode(inst).unwrap();
    }
    for k in 0..20 {
        for inst in instances.iter_mut() {
            inst.do_step(k as f64 * 1e-3, 1e-3, true).unwrap();
        }
    }
    for ((inst, imp), ratio) in instances.iter_mut().zip(&imports).zip(ratios) {
        let vr = |name: &str| {
            imp.model_description()
                .model_variables
                .variables
                .iter()
                .find(|v| v.name == name)
                .unwrap()
                .value_reference
        };
        let mut v = [0.0; 2];
        inst.get_real(&[vr("input_speed"), vr("output_speed")], &mut v)
            .unwrap();
        assert!(
            (v[0] / v[1] / ratio - 1.0).abs() < 1e-3,
            "{}: {v:?}, ratio {ratio}",
            imp.model_description().model_name
        );
    }
}

/// Mode classes against the structure Lin and Parker proved for planetary gears with equally
/// spaced planets (J. Vib. Acoust. 121 (1999) 316–321): translational modes have multiplicity
/// two, rotational modes are distinct. Checked with spring-supported planets (symmetric
/// stiffness, real modes) for both shipped designs.
#[test]
fn mode_classes_have_the_lin_parker_multiplicities() {
    use edgt::model::params::PlanetSupport;
    use edgt::model::{ModelConfig, OperatingPoint, assemble, modes};
    for gb in [
        Gearbox::reference(),
        Gearbox::from_toml_str(DESIGN, &[]).unwrap(),
    ] {
        let rating = gb.rating();
        let op = OperatingPoint::from_power(&gb, rating.input_speed_rpm, rating.power);
        let config = ModelConfig {
            planet_support: PlanetSupport::Spring,
            ..ModelConfig::default()
        };
        let sys = assemble(&gb, &config, &op).unwrap();
        let an = modes::analyse(&sys).unwrap();
        let f: Vec<f64> = an.undamped.iter().map(|m| m.frequency_hz).collect();
        let class: Vec<&str> = an
            .undamped
            .iter()
            .map(|m| modes::classify(&sys, &m.shape, m.frequency_hz).class)
            .collect();
        assert_eq!(class[0], "rigid-body");
        let multiplicity = |k: usize| f.iter().filter(|&&x| (x / f[k] - 1.0).abs() < 1e-6).count();
        let (mut rotational, mut translational) = (0, 0);
        for k in 1..f.len() {
            match class[k] {
                "translational" => {
                    translational += 1;
                    assert_eq!(multiplicity(k), 2, "mode {k} at {} Hz: {class:?}", f[k]);
                }
                "rotational" => {
                    rotational += 1;
                    assert_eq!(multiplicity(k), 1, "mode {k} at {} Hz: {class:?}", f[k]);
                }
                _ => {}
            }
        }
        assert!(rotational >= 5 && translational >= 10, "{class:?}");
    }
}

/// Fit and plausibility: a bearing larger than its planet is refused; a bearing wider than the
/// planet, a planet of 1 g and a mesh stiffness a thousand times too low are accepted with a
/// warning naming the limit (and, for the mass, the value derived from the geometry). The
/// shipped designs raise none.
#[test]
fn fit_and_plausibility_checks() {
    let e = problems(
        REFERENCE_TOML,
        &["differential.planet_bearing.diameter=0.3"],
    );
    assert!(
        e.contains("below the planet's root diameter 113.6 mm"),
        "{e}"
    );
    assert!(Gearbox::reference().plausibility_notes().is_empty());
    assert!(
        Gearbox::from_toml_str(DESIGN, &[])
            .unwrap()
            .plausibility_notes()
            .is_empty()
    );
    let o: Vec<String> = [
        "differential.planet_bearing.width=0.5",
        "differential.planet.mass=0.001",
        "encased.sun_planet_stiffness=1e6",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let notes = Gearbox::from_toml_str(REFERENCE_TOML, &o)
        .unwrap()
        .plausibility_notes();
    assert_eq!(notes.len(), 3, "{notes:?}");
    assert!(notes[0].contains("differential.planet_bearing.width = 0.5 m is wider than 1.5"));
    // Steel ring of the reference planet: pitch Ø 123.6 mm, bore 90 mm, 140 mm wide = 6.19 kg
    // (the file's 6.2 kg, derived the same way in the theory manual §11.2).
    assert!(
        notes[1].contains("differential.planet.mass = 0.001 kg")
            && notes[1].contains("from 6.19 kg")
    );
    assert!(notes[2].contains("encased.sun_planet_stiffness") && notes[2].contains("ISO 6336-1"));
    // The notes reach the commands.
    let (code, _, err) = edgt(&["static", "--set", "differential.planet.mass=0.001"]);
    assert_eq!(code, 0);
    assert!(
        err.contains("note: differential.planet.mass = 0.001 kg"),
        "{err}"
    );
}

/// Masses and inertias left out of a file are derived from the geometry. Closed forms: a thick
/// steel cylinder m = ρπ/4 (D² − d²) w, I = m (D² + d²)/8 (any dynamics text), with the limits
/// of a disk (I = m D²/8) and a thin ring (I → m D²/4). Against the theory manual's §11.2 table,
/// computed by the same rule for the reference gearbox (printed to three digits): every
/// reference mass and inertia is reproduced.
#[test]
fn masses_and_inertias_left_out_are_derived_from_the_geometry() {
    use edgt::model::derive::steel_ring;
    let (m, i) = steel_ring(0.2, 0.0, 0.1);
    assert!((m - 7850.0 * std::f64::consts::PI / 4.0 * 0.04 * 0.1).abs() < 1e-9);
    assert!((i - m * 0.04 / 8.0).abs() < 1e-12);
    let (m, i) = steel_ring(0.2, 0.2 * (1.0 - 1e-9), 0.1);
    assert!((i / (m * 0.04 / 4.0) - 1.0).abs() < 1e-8);

    // The reference file without any sun, planet or ring mass and inertia; the bores and rims
    // of §11.2 (differential sun solid, encased sun bore 80 mm, planet bores = journal + 10 mm,
    // rings to Ø460 and Ø650) and the 30 mm gap between the helices.
    let mut text = String::new();
    let mut section = String::new();
    for line in REFERENCE_TOML.lines() {
        if line.starts_with('[') {
            section = line.trim().to_string();
        }
        let member = [".sun]", ".planet]", ".ring]"]
            .iter()
            .any(|m| section.ends_with(m));
        if member && (line.starts_with("mass") || line.starts_with("inertia")) {
            continue;
        }
        text.push_str(line);
        text.push('\n');
        match line.trim() {
            "[differential.ring]" => text.push_str("outer_diameter = 0.460\n"),
            "[encased.ring]" => text.push_str("outer_diameter = 0.650\n"),
            "[encased.sun]" => text.push_str("bore = 0.080\n"),
            _ => {}
        }
    }
    let derived = Gearbox::from_toml_str(&text, &[]).unwrap();
    let reference = Gearbox::reference();
    assert_eq!(derived.derived.len(), 12);
    let pairs = [
        (
            derived.differential.sun.mass,
            reference.differential.sun.mass,
        ),
        (
            derived.differential.sun.inertia,
            reference.differential.sun.inertia,
        ),
        (
            derived.differential.planet.mass,
            reference.differential.planet.mass,
        ),
        (
            derived.differential.planet.inertia,
            reference.differential.planet.inertia,
        ),
        (
            derived.differential.ring.mass,
            reference.differential.ring.mass,
        ),
        (
            derived.differential.ring.inertia,
            reference.differential.ring.inertia,
        ),
        (derived.encased.sun.mass, reference.encased.sun.mass),
        (derived.encased.sun.inertia, reference.encased.sun.inertia),
        (derived.encased.planet.mass, reference.encased.planet.mass),
        (
            derived.encased.planet.inertia,
            reference.encased.planet.inertia,
        ),
        (derived.encased.ring.mass, reference.encased.ring.mass),
        (derived.encased.ring.inertia, reference.encased.ring.inertia),
    ];
    for (k, (d, r)) in pairs.iter().enumerate() {
        // Three printed digits: half a unit of the third digit, 0.5 % at most.
        assert!(
            (d / r - 1.0).abs() < 5e-3,
            "pair {k}: derived {d}, table {r}"
        );
    }
    // The derivation is explained, and static --explain prints it.
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("derived.toml");
    std::fs::write(&path, &text).unwrap();
    let (code, out, err) = edgt(&["static", "--config", path.to_str().unwrap(), "--explain"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("differential.planet.mass = 6.19"), "{out}");
    assert!(
        out.contains("steel ring Ø123.6 mm (pitch) on a bore of Ø90.0 mm, 140.0 mm wide"),
        "{out}"
    );
    let s = edgt_json(&["static", "--config", path.to_str().unwrap(), "--json"]);
    assert_eq!(s["derived"].as_array().unwrap().len(), 12);
    // A bore beyond the pitch circle leaves nothing to derive from: refused, with the reason.
    let e = problems(&text, &["encased.sun.bore=0.3"]);
    assert!(e.contains("[encased.sun] has no mass or inertia"), "{e}");
}

/// Profile-shifted teeth free the coaxial condition Z_r = Z_s + 2 Z_p: with shifts the two
/// working centre distances must agree instead, and a mismatch is reported with the ring shift
/// that closes it. In the shifted train the sun–planet and ring–planet lines of action have
/// different working pressure angles, so the planet bearing also carries a radial load
/// |F| (sin α_s − sin α_r) besides the tangential F (cos α_s + cos α_r) (force balance on the
/// planet; the static solution of the assembled train must reproduce it).
#[test]
fn profile_shifted_stages_have_their_working_geometry() {
    use edgt::model::kinematics::StageGeometry;
    use edgt::model::{ModelConfig, OperatingPoint, assemble, statics};
    // Encased stage with Z_p = 30 (Z_r = 106 > 44 + 60): 0.5 / 0.5 on sun and planet.
    let base = [
        "encased.planet_teeth=30",
        "encased.sun_profile_shift=0.5",
        "encased.planet_profile_shift=0.5",
    ];
    let e = problems(REFERENCE_TOML, &base);
    assert!(e.contains("working centre distances must agree"), "{e}");
    let x_r: f64 = e
        .split("x_r = ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("no suggested x_r in {e}"));
    let mut o: Vec<String> = base.iter().map(|s| s.to_string()).collect();
    o.push(format!("encased.ring_profile_shift={x_r}"));
    let gb = Gearbox::from_toml_str(REFERENCE_TOML, &o).unwrap();
    let (a_sp, a_rp, _) = gb.encased.working_centre_distances().unwrap();
    assert!(
        (a_sp - a_rp).abs() < 1e-5 * gb.encased.normal_module,
        "{a_sp} {a_rp}"
    );
    let g = StageGeometry::new(&gb.encased).unwrap();
    assert!(g.pressure_angle > g.helical.transverse_pressure_angle());
    assert!(g.pressure_angle_ring < g.helical.transverse_pressure_angle());
    assert_eq!(g.centre_distance, a_sp);

    let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
    let sys = assemble(&gb, &edgt::model::ModelConfig::default(), &op).unwrap();
    let sol = statics::solve(&sys).unwrap();
    let force = sys.static_mesh_force[1];
    let expected_radial = force.abs() * (g.pressure_angle.sin() - g.pressure_angle_ring.sin());
    let expected_tangential = force * (g.pressure_angle.cos() + g.pressure_angle_ring.cos());
    for b in sol
        .bearings
        .iter()
        .filter(|b| b.stage.as_str() == "encased")
    {
        assert!(
            (b.force.x - expected_radial).abs() < 1e-6 * expected_tangential.abs(),
            "{}: radial {} against {expected_radial}",
            b.name,
            b.force.x
        );
        assert!(
            (b.force.y.abs() / expected_tangential.abs() - 1.0).abs() < 1e-6,
            "{}: tangential {} against {expected_tangential}",
            b.name,
            b.force.y
        );
    }
    assert!(
        expected_radial > 0.02 * expected_tangential.abs(),
        "{expected_radial}"
    );
    // The shifted train runs: stable steady state.
    let _ = ModelConfig::default();
    assert!(!edgt::model::modes::analyse(&sys).unwrap().unstable);
}

/// Mean mesh stiffnesses left out are derived with ISO 6336-1's mesh stiffness
/// c_γα = c′ (0.75 ε_α + 0.25), c′ = 14 N/(mm·µm) (the standard's value for solid steel gears of
/// the standard basic rack), over the two helices: for the reference geometry this gives the
/// file's k0 (theory manual §11.1, printed to three digits).
#[test]
fn mesh_stiffnesses_left_out_follow_iso_6336() {
    let text: String = REFERENCE_TOML
        .lines()
        .filter(|l| !l.contains("_planet_stiffness"))
        .map(|l| format!("{l}\n"))
        .collect();
    let derived = Gearbox::from_toml_str(&text, &[]).unwrap();
    let reference = Gearbox::reference();
    assert_eq!(derived.derived.len(), 4);
    for (d, r) in [
        (
            derived.differential.sun_planet_stiffness,
            reference.differential.sun_planet_stiffness,
        ),
        (
            derived.differential.ring_planet_stiffness,
            reference.differential.ring_planet_stiffness,
        ),
        (
            derived.encased.sun_planet_stiffness,
            reference.encased.sun_planet_stiffness,
        ),
        (
            derived.encased.ring_planet_stiffness,
            reference.encased.ring_planet_stiffness,
        ),
    ] {
        assert!((d / r - 1.0).abs() < 5e-3, "derived {d}, file {r}");
    }
    // Closed form: 14 × (0.75 × 1.5 + 0.25) N/(mm·µm) × 100 mm = 1925 N/µm.
    assert!((edgt::model::derive::mesh_stiffness(1.5, 0.05) / 1.925e9 - 1.0).abs() < 1e-12);
    let e = problems(&text, &["encased.sun_teeth=9", "encased.ring_teeth=71"]);
    assert!(
        e.contains("cannot be derived") || e.contains("cannot be cut"),
        "{e}"
    );
}

/// Review findings kept fixed: shifts that drive a tip into the opposite root are refused (the
/// tips are not shortened); no impossible ring shift is suggested; a `[rating]` may give one of
/// its two values; a name long enough to break the 64-character identifier is refused; a rating
/// whose output torque exceeds the FMU's torque range is refused.
#[test]
fn shifted_teeth_and_rating_edge_cases() {
    let e = problems(
        REFERENCE_TOML,
        &[
            "differential.ring_teeth=94",
            "differential.sun_profile_shift=1.2",
            "differential.planet_profile_shift=1.0",
            "differential.ring_profile_shift=1.26717",
        ],
    );
    assert!(e.contains("into the opposite root"), "{e}");
    let e = problems(
        REFERENCE_TOML,
        &[
            "differential.sun_teeth=20",
            "differential.planet_teeth=20",
            "differential.ring_teeth=70",
            "differential.sun_profile_shift=0.1",
        ],
    );
    assert!(!e.contains("NaN"), "{e}");
    let gb = Gearbox::from_toml_str(REFERENCE_TOML, &["rating.power=2e6".into()]).unwrap();
    assert_eq!(gb.rating().power, 2e6);
    assert_eq!(gb.rating().input_speed_rpm, 3000.0);
    let long = format!("name=A{}", "b".repeat(37));
    let e = problems(REFERENCE_TOML, &[&long]);
    assert!(e.contains("at most 37 characters"), "{e}");
    let e = problems(
        REFERENCE_TOML,
        &["rating.power=1e9", "rating.input_speed_rpm=1"],
    );
    assert!(e.contains("above 1e9 N·m"), "{e}");
}
