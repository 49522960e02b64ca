//! The command-line contract of the model-core commands (`bearing`, `static`, `modes`, `matrices`).

use crate::common;

use common::edgt;
use serde_json::Value;

fn f(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

/// docs/model.md §7.3 regression table, ε = 0.37 (derived there from the short-bearing closed forms).
#[test]
fn bearing_dimensionless() {
    let (code, j, _) = edgt(&["bearing", "--eps", "0.37", "--json"]);
    assert_eq!(code, 0);
    let k = &j["K"];
    assert!((f(&k[0][0]) - 3.8178).abs() < 1e-3);
    assert!((f(&k[0][1]) - 2.9895).abs() < 1e-3);
    assert!((f(&k[1][0]) + 6.7108).abs() < 1e-3);
    assert!((f(&k[1][1]) - 3.4029).abs() < 1e-3);
    assert!((f(&j["D"][1][1]) - 11.804).abs() < 1e-2);
    assert!((f(&j["f"]) - 1.62537).abs() < 1e-4);
    assert!(j["attitude_deg"].is_number());
    assert!(j["frame"].as_str().unwrap().contains("along the load"));
}

/// Dimensional mode: the load relation W = μωB³f(ε)/(2ψ²d) (docs/model.md §7.2) holds for the
/// returned ε, and the Sommerfeld number equals (d/B)²/(π f(ε)).
#[test]
fn bearing_dimensional_is_consistent() {
    let (code, j, _) = edgt(&[
        "bearing",
        "--diameter",
        "0.08",
        "--width",
        "0.06",
        "--clearance-ratio",
        "0.001",
        "--viscosity",
        "0.04",
        "--speed",
        "6740",
        "--load",
        "14200",
        "--json",
    ]);
    assert_eq!(code, 0, "{j}");
    let eps = f(&j["eps"]);
    let (_, jd, _) = edgt(&["bearing", "--eps", &eps.to_string(), "--json"]);
    let fe = f(&jd["f"]);
    let omega = 6740.0 * std::f64::consts::PI / 30.0;
    let w = 0.04 * omega * 0.06f64.powi(3) * fe / (2.0 * 1e-6 * 0.08);
    assert!((w - 14200.0).abs() < 1e-6 * 14200.0, "{w}");
    let s = (0.08f64 / 0.06).powi(2) / (std::f64::consts::PI * fe);
    assert!((f(&j["sommerfeld"]) - s).abs() < 1e-9 * s);
    let scale = 0.04 * omega * 0.06f64.powi(3) / (1e-9 * 0.08 * 0.08);
    assert!((f(&j["K"][1][0]) - scale * f(&jd["K"][1][0])).abs() < 1e-9 * scale * 10.0);
}

/// Lossless: every static mesh force equals T/(N r_b) of its stage; output torque = i × input
/// torque. With the losses (the default): the output torque is the load torque that balances
/// the input torque less the losses, (i·T_D − T_out)·Ω = P_loss, and the efficiency is the
/// output over the input power.
#[test]
fn static_contract() {
    let (code, j, _) = edgt(&["static", "--speed", "3000", "--power", "1000", "--json"]);
    assert_eq!(code, 0, "{j}");
    let ratio = f(&j["ratio"]);
    let tin = f(&j["input_torque"]);
    let omega_in = 3000.0 * std::f64::consts::PI / 30.0;
    let loss = f(&j["power_loss_total"]);
    let tout = f(&j["output_torque"]);
    assert!((tout - f(&j["load_torque"])).abs() < 1e-6 * tout);
    assert!(((ratio * tin - tout) * omega_in / ratio - loss).abs() < 1e-6 * loss);
    assert!((f(&j["efficiency"]) - (1.0 - loss / 1.0e6)).abs() < 1e-12);
    assert!(
        (f(&j["power_loss_differential"]) + f(&j["power_loss_encased"]) - loss).abs() < 0.05 * loss,
        "the carrier bearing is the rest"
    );
    let (code, j, _) = edgt(&[
        "static",
        "--speed",
        "3000",
        "--power",
        "1000",
        "--set",
        "losses.enabled=false",
        "--json",
    ]);
    assert_eq!(code, 0, "{j}");
    assert_eq!(f(&j["power_loss_total"]), 0.0);
    assert_eq!(f(&j["efficiency"]), 1.0);
    assert!((tin - 1.0e6 / (3000.0 * std::f64::consts::PI / 30.0)).abs() < 1e-6);
    assert!((f(&j["output_torque"]) - ratio * tin).abs() < 1e-9 * ratio * tin);
    let meshes = j["meshes"].as_array().unwrap();
    assert_eq!(meshes.len(), 16);
    for m in meshes {
        let stage = m["stage"].as_str().unwrap();
        let fs = f(&j["static_mesh_force"][stage]);
        assert!((f(&m["force"]) - fs).abs() < 1e-9 * fs);
        let name = format!("{}_{}_{}", stage, m["kind"].as_str().unwrap(), m["planet"]);
        assert_eq!(m["name"].as_str().unwrap(), name);
    }
}

#[test]
fn modes_contract() {
    let (code, j, _) = edgt(&["modes", "--speed", "3000", "--json"]);
    assert_eq!(code, 0, "{j}");
    assert_eq!(j["dof"], 43);
    assert_eq!(j["dof_names"].as_array().unwrap().len(), 43);
    let fr: Vec<f64> = j["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    assert_eq!(fr.len(), 43);
    assert_eq!(fr[0], 0.0);
    assert!(fr.windows(2).all(|w| w[0] <= w[1]));
    assert!(j["damped"][0]["damping_ratio"].is_number());
    assert!(j["unstable"].is_boolean());
    let (code, j, _) = edgt(&["modes", "--gyroscopic", "--bearing", "spring", "--json"]);
    assert_eq!(code, 0, "{j}");
    // Without --bearing the gearbox file's model.planet_support decides; --bearing overrides it.
    let spring_file = ["modes", "--set", "model.planet_support=spring", "--json"];
    let (_, by_file, _) = edgt(&spring_file);
    let (_, by_flag, _) = edgt(&["modes", "--bearing", "spring", "--json"]);
    assert_eq!(by_file["frequencies_hz"], by_flag["frequencies_hz"]);
    let (_, journal, _) = edgt(&[&spring_file[..3], &["--bearing", "journal", "--json"]].concat());
    let (_, reference, _) = edgt(&["modes", "--json"]);
    assert_eq!(journal["frequencies_hz"], reference["frequencies_hz"]);
    assert_ne!(journal["frequencies_hz"], by_file["frequencies_hz"]);
}

/// Re-solving the statics from the exported matrices alone (K, M, F, r, and each mesh's w, k0,
/// cos_base_helix) gives back T/(N r_b) on every mesh: the export is complete.
#[test]
fn matrices_are_self_contained() {
    // Lossless: with the losses the planets' two meshes differ by their loss torque (a test of
    // its own in tests/model/losses.rs) and the static force is not T/(N r_b).
    let (code, j, _) = edgt(&[
        "matrices",
        "--speed",
        "2000",
        "--set",
        "losses.enabled=false",
        "--json",
    ]);
    assert_eq!(code, 0);
    let n = j["dof"].as_u64().unwrap() as usize;
    let m = |key: &str| nalgebra::DMatrix::from_fn(n, n, |r, c| f(&j[key][r][c]));
    let k = m("K");
    let mass = m("M");
    let fvec = nalgebra::DVector::from_fn(n, |r, _| f(&j["F"][r]));
    let r = nalgebra::DVector::from_fn(n, |i, _| f(&j["rigid_body"][i]));
    let mr = &mass * &r;
    let mut a = nalgebra::DMatrix::zeros(n + 1, n + 1);
    a.view_mut((0, 0), (n, n)).copy_from(&k);
    let s = k.amax() / mr.amax();
    for i in 0..n {
        a[(i, n)] = mr[i] * s;
        a[(n, i)] = mr[i] * s;
    }
    let mut rhs = nalgebra::DVector::zeros(n + 1);
    rhs.rows_mut(0, n).copy_from(&fvec);
    let x = a.lu().solve(&rhs).unwrap();
    for mesh in j["meshes"].as_array().unwrap() {
        let w = nalgebra::DVector::from_fn(n, |i, _| f(&mesh["w"][i]));
        let force = f(&mesh["cos_base_helix"]) * f(&mesh["k0"]) * w.dot(&x.rows(0, n));
        let fs = f(&j["static_mesh_force"][mesh["stage"].as_str().unwrap()]);
        assert!(
            (force - fs).abs() < 1e-8 * fs,
            "{} {force} {fs}",
            mesh["name"]
        );
        assert_eq!(mesh["fourier_a"].as_array().unwrap().len(), 5);
    }
    assert!(
        j["conventions"]
            .as_str()
            .unwrap()
            .contains("delta_j = w_j^T q + e_j(t)")
    );
}

#[test]
fn errors_are_one_clear_json_object() {
    let (code, j, _) = edgt(&[
        "static",
        "--set",
        "differential.planet_bearing.eccentricity=1.5",
        "--json",
    ]);
    assert_ne!(code, 0);
    let e = j["error"].as_str().unwrap();
    assert!(
        e.contains("differential.planet_bearing.eccentricity")
            && e.contains("0.001 <= value <= 0.999"),
        "{e}"
    );
    let (code, j, _) = edgt(&["static", "--speed", "-5", "--json"]);
    assert_ne!(code, 0);
    assert!(j["error"].as_str().unwrap().contains("speed"));
    let (code, j, _) = edgt(&["bearing", "--eps", "nan", "--json"]);
    assert_ne!(code, 0);
    assert!(j["error"].as_str().is_some());
    let (code, _, stderr) = edgt(&["static", "--config", "/nonexistent.toml"]);
    assert_ne!(code, 0);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("/nonexistent.toml"));
}

#[test]
fn low_speed_is_reported() {
    let (code, j, stderr) = edgt(&["static", "--speed", "10", "--power", "1", "--json"]);
    assert_eq!(code, 0, "{j}");
    assert!(stderr.contains("min_journal_speed"), "{stderr}");
    assert!(!j["notes"].as_array().unwrap().is_empty());
}

/// `edgt rate` refuses a bad pair file with every problem named (field, value, allowed range,
/// line), a whole number written as a float with how to write it, and a swapped pinion/wheel.
#[test]
fn rate_refuses_bad_pair_files() {
    let example = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/rating/iso-tr-6336-30-example-1.toml"
    ))
    .unwrap();
    let dir = std::env::temp_dir().join(format!("edgt-rate-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let bad = write(
        "bad.toml",
        &example
            .replace("teeth = 17", "teeth = 17.0")
            .replace("helix_angle_deg = 15.8", "helix_angle_deg = 50.0")
            .replace(
                "face_width = 0.100                 # b_1",
                "face_width = 0.100\nfacewidth = 1",
            ),
    );
    let (code, j, _) = edgt(&["rate", "--pair", &bad, "--json"]);
    assert_eq!(code, 1);
    let e = j["error"].as_str().unwrap();
    assert!(e.contains("3 problems"), "{e}");
    assert!(
        e.contains("pinion.teeth = 17.0 is not a whole number: write it as an integer, teeth = 17"),
        "{e}"
    );
    assert!(
        e.contains("pair.helix_angle_deg = 50 is outside the allowed range 0 <= value < 45 deg"),
        "{e}"
    );
    assert!(
        e.contains("unknown field pinion.facewidth: did you mean pinion.face_width?"),
        "{e}"
    );
    assert!(e.contains("line "), "{e}");
    let swapped = write(
        "swapped.toml",
        &example
            .replace("teeth = 17", "teeth = 170")
            .replace("tip_diameter = 0.15966", "tip_diameter = 1.4"),
    );
    let (code, j, _) = edgt(&["rate", "--pair", &swapped, "--json"]);
    assert_eq!(code, 1);
    assert!(
        j["error"]
            .as_str()
            .unwrap()
            .contains("the pinion is the smaller gear"),
        "{j}"
    );
    // Teeth the rating does not cover: undercut, pointed, or meshing inside the mate's base circle.
    for (name, text, expected) in [
        (
            "undercut.toml",
            example
                .replace("teeth = 17", "teeth = 9")
                .replace("tip_diameter = 0.15966", "tip_diameter = 0.095"),
            "undercuts the teeth",
        ),
        (
            "pointed.toml",
            example.replace("tip_diameter = 0.15966", "tip_diameter = 0.1700"),
            "come to a point",
        ),
        (
            "interference.toml",
            example.replace("tip_diameter = 0.87235", "tip_diameter = 0.8800"),
            "involute interference",
        ),
    ] {
        let path = write(name, &text);
        let (code, j, _) = edgt(&["rate", "--pair", &path, "--json"]);
        assert_eq!(code, 1, "{name}: {j}");
        assert!(
            j["error"].as_str().unwrap().contains(expected),
            "{name}: {j}"
        );
    }
    let (code, j, _) = edgt(&["rate", "--pair", "/nonexistent.toml", "--json"]);
    assert_eq!(code, 1);
    assert!(
        j["error"].as_str().unwrap().contains("/nonexistent.toml"),
        "{j}"
    );
}

/// A study file given as a gearbox file is named as such, with the command to run it.
#[test]
fn a_study_file_given_as_a_gearbox_says_so() {
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/fig6.toml");
    let (code, j, _) = edgt(&["static", "--config", study, "--json"]);
    assert_eq!(code, 1);
    let e = j["error"].as_str().unwrap();
    assert!(
        e.contains("this is a study file") && e.contains("edgt study"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
}
