//! Design outputs of `edgt static`: the planet bearings' oil-film operating data at the film
//! that carries the static load, and their warnings. Expected values: the closed forms of the
//! short-bearing film (theory manual §7.7; the closed forms themselves are checked against a
//! quadrature of Ocvirk's field and Petroff's law in tests/model/literature_bearing.rs).

use serde_json::Value;
use std::process::Command;

/// Runs `edgt` and requires success.
fn edgt_ok(args: &[&str]) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_edgt"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn edgt_json(args: &[&str]) -> (Value, String) {
    let out = edgt_ok(args);
    (
        serde_json::from_slice(&out.stdout).unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Each journal-bearing entry carries its film: h_min = c (1 − ε_film) with ε_film the
/// eccentricity that carries the entry's static load (self-consistent; paper mode keeps its own
/// ε for the coefficients), side flow ε ω R c L, and the total friction power is the sum.
#[test]
fn static_reports_the_load_carrying_film_of_every_planet_bearing() {
    use edgt::model::bearing::JournalBearing;
    let (s, _) = edgt_json(&["static", "--json"]);
    let gb = edgt::model::Gearbox::reference();
    let mut total = 0.0;
    for b in s["bearings"].as_array().unwrap() {
        let p = if b["stage"] == "differential" {
            gb.differential.planet_bearing
        } else {
            gb.encased.planet_bearing
        };
        let jb = JournalBearing {
            diameter: p.diameter,
            width: p.width,
            viscosity: p.viscosity,
            clearance_ratio: p.clearance_ratio,
        };
        let eps = b["film_eccentricity"].as_f64().unwrap();
        let omega = b["journal_speed_rad_s"].as_f64().unwrap().abs();
        let load = b["magnitude"].as_f64().unwrap();
        // The film ε carries the load.
        assert!((jb.load_capacity(eps, omega).unwrap() / load - 1.0).abs() < 1e-9);
        let c = p.clearance_ratio * p.diameter / 2.0;
        let h_min = b["min_film_thickness"].as_f64().unwrap();
        assert!((h_min / (c * (1.0 - eps)) - 1.0).abs() < 1e-12, "{b}");
        let q = b["side_flow"].as_f64().unwrap();
        assert!((q / (eps * omega * p.diameter / 2.0 * c * p.width) - 1.0).abs() < 1e-12);
        assert!(b["max_pressure"].as_f64().unwrap() > load / (p.width * p.diameter));
        assert_eq!(b["eccentricity"], 0.37, "paper mode keeps its own ε");
        total += b["friction_power"].as_f64().unwrap();
    }
    // The total holds the carrier bearing's friction too.
    total += s["carrier_bearing"]["friction_power"].as_f64().unwrap();
    let reported = s["bearing_friction_power_total"].as_f64().unwrap();
    assert!((reported / total - 1.0).abs() < 1e-12);
    // Rated reference: no film warning; one note, that the encased stage's paper-mode films
    // carry their loads at ε 0.47 (0.48 without the losses, which lighten the encased stage),
    // not at the file's 0.37 (the differential's 0.34 is near it).
    let notes = s["notes"].as_array().unwrap();
    assert_eq!(notes.len(), 1, "{}", s["notes"]);
    let note = notes[0].as_str().unwrap();
    assert!(
        note.starts_with("encased planet bearings (mode = \"paper\")")
            && note.contains("eps = 0.47"),
        "{note}"
    );
}

/// Constant power at low speed loads the film beyond the documented limits: ε above 0.9 and the
/// specific load above 10 MPa are warned about in the notes (and on stderr), per bearing.
#[test]
fn a_heavily_loaded_film_is_warned_about() {
    let design = concat!(env!("CARGO_MANIFEST_DIR"), "/gearboxes/marine2mw.toml");
    let (s, err) = edgt_json(&["static", "--config", design, "--speed", "300", "--json"]);
    let notes: Vec<&str> = s["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert!(
        notes.iter().any(
            |n| n.starts_with("encased planet bearing 1: eccentricity ratio")
                && n.contains("above 0.9")
        ),
        "{notes:?}"
    );
    assert!(
        notes
            .iter()
            .any(|n| n.contains("specific load W/(B d) =") && n.contains("above 10 MPa")),
        "{notes:?}"
    );
    assert!(
        err.contains("note: encased planet bearing 1: eccentricity ratio"),
        "{err}"
    );
}

/// The Campbell diagram explains the Fig. 5 study: every resonance peak (local maximum over the
/// speed grid) of the dynamic RMS mesh force of either bearing model lies within one speed step
/// (50 r/min) of a crossing the diagram lists for that bearing model (default orders 1–3 of both
/// mesh frequencies; the steady-state response carries the stiffness harmonics).
#[test]
fn every_fig5_resonance_peak_is_at_a_campbell_crossing() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("campbell_fig5");
    let _ = std::fs::remove_dir_all(&dir);
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/studies/fig5.toml");
    let out = edgt_ok(&["study", study, "--out", dir.to_str().unwrap(), "--json"]);
    // The studies carry the film warnings too (1 MW at 500 r/min loads the planet films beyond
    // 10 MPa).
    let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        summary["notes"]
            .to_string()
            .contains("specific load W/(B d)"),
        "{}",
        summary["notes"]
    );
    let csv = std::fs::read_to_string(dir.join("fig5.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (cb, cg, cm, cs, cv, cst) = (
        col("bearing"),
        col("group"),
        col("metric"),
        col("speed_rpm"),
        col("mean"),
        col("status"),
    );
    let mut peaks = 0;
    for bearing in ["spring", "journal"] {
        let (c, _) = edgt_json(&[
            "campbell",
            "--speeds",
            "500:6000:50",
            "--bearing",
            bearing,
            "--json",
        ]);
        let crossings: Vec<f64> = c["crossings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x["speed_rpm"].as_f64().unwrap())
            .collect();
        for group in [
            "differential_external",
            "differential_internal",
            "encased_external",
            "encased_internal",
        ] {
            let mut curve: Vec<(f64, f64)> = csv
                .lines()
                .skip(1)
                .map(|l| l.split(',').collect::<Vec<_>>())
                .filter(|r| {
                    r[cb] == bearing && r[cg] == group && r[cm] == "rms_dynamic" && r[cst] == "ok"
                })
                .map(|r| (r[cs].parse().unwrap(), r[cv].parse().unwrap()))
                .collect();
            curve.sort_by(|a, b| a.0.total_cmp(&b.0));
            for k in 1..curve.len() - 1 {
                let (n, v) = curve[k];
                if v > curve[k - 1].1 && v > curve[k + 1].1 {
                    peaks += 1;
                    let nearest = crossings
                        .iter()
                        .map(|x| (x - n).abs())
                        .fold(f64::INFINITY, f64::min);
                    assert!(
                        nearest <= 50.0,
                        "{bearing} {group}: peak at {n} r/min, nearest crossing {nearest} r/min away"
                    );
                }
            }
        }
    }
    assert!(peaks >= 20, "{peaks} peaks");
}

/// The Campbell diagram's modes are `edgt modes`' damped roots: at every speed of the grid, the
/// modes that live there are one to one the `damped_oscillatory` roots of `edgt modes --speed S`
/// (the same damped frequency, natural frequency, damping ratio −Re λ/|λ| and class, to the
/// last digit: the same computation); damping ratios lie in [−1, 1]; every crossing names its
/// mode by its index (from 0) in `modes`, whose damped frequency meets the excitation line
/// between the neighbouring grid speeds, with the damping ratio interpolated between them and
/// the class of the nearer one. The grid passes 4475 r/min, where a pair of overdamped roots of
/// the reference design turns oscillatory and begins two modes.
#[test]
fn campbell_modes_are_the_damped_roots_of_modes() {
    let (c, _) = edgt_json(&["campbell", "--speeds", "500:6000:250", "--json"]);
    let speeds: Vec<f64> = c["speeds_rpm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let modes = c["modes"].as_array().unwrap();
    for (j, speed) in speeds.iter().enumerate() {
        let (m, _) = edgt_json(&["modes", "--speed", &speed.to_string(), "--json"]);
        let mut roots: Vec<(f64, f64, f64, String)> = m["damped_oscillatory"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                (
                    r["frequency_hz"].as_f64().unwrap(),
                    r["natural_frequency_hz"].as_f64().unwrap(),
                    r["damping_ratio"].as_f64().unwrap(),
                    r["class"].as_str().unwrap().to_string(),
                )
            })
            .collect();
        for mode in modes
            .iter()
            .filter(|mode| !mode["frequency_hz"][j].is_null())
        {
            let point = (
                mode["frequency_hz"][j].as_f64().unwrap(),
                mode["natural_frequency_hz"][j].as_f64().unwrap(),
                mode["damping_ratio"][j].as_f64().unwrap(),
                mode["class"][j].as_str().unwrap().to_string(),
            );
            assert!((-1.0..=1.0).contains(&point.2), "{speed} r/min: {point:?}");
            let found = roots
                .iter()
                .position(|r| *r == point)
                .unwrap_or_else(|| panic!("{speed} r/min: {point:?} is no root of edgt modes"));
            roots.remove(found);
        }
        assert!(
            roots.is_empty(),
            "{speed} r/min: roots without a mode: {roots:?}"
        );
    }
    let value = |k: usize, field: &str, j: usize| modes[k][field][j].as_f64().unwrap();
    let crossings = c["crossings"].as_array().unwrap();
    assert!(crossings.len() > 20, "{}", crossings.len());
    for x in crossings {
        let k = x["mode"].as_u64().unwrap() as usize;
        let speed = x["speed_rpm"].as_f64().unwrap();
        let j = speeds
            .iter()
            .rposition(|s| *s <= speed)
            .unwrap()
            .min(speeds.len() - 2);
        let (f, zeta) = (
            x["frequency_hz"].as_f64().unwrap(),
            x["damping_ratio"].as_f64().unwrap(),
        );
        let (f0, f1) = (value(k, "frequency_hz", j), value(k, "frequency_hz", j + 1));
        assert!(
            f0.min(f1) - 1e-9 <= f && f <= f0.max(f1) + 1e-9,
            "{x}: mode {k} runs {f0}..{f1} Hz"
        );
        let t = (speed - speeds[j]) / (speeds[j + 1] - speeds[j]);
        let (z0, z1) = (
            value(k, "damping_ratio", j),
            value(k, "damping_ratio", j + 1),
        );
        assert!((zeta - (z0 + t * (z1 - z0))).abs() <= 1e-12, "{x}");
        let nearer = if t <= 0.5 { j } else { j + 1 };
        assert_eq!(x["class"], modes[k]["class"][nearer], "{x}");
    }
    let begun = (0..modes.len())
        .filter(|&k| modes[k]["frequency_hz"][0].is_null())
        .count();
    assert_eq!(begun, 2);
    let notes = c["notes"].to_string();
    assert!(notes.contains("begins at 4500 r/min"), "{notes}");
}

/// Modes are followed by their shapes, not their rank: on the 2 MW design a planet mode of the
/// oil films (its frequency rising with the speed) crosses the rotational and translational film
/// modes; each line keeps its own class at every speed and a MAC near 1 from speed to speed
/// through the crossing, while the rank order of the frequencies changes (a rank-followed line
/// would change class there). Expected behaviour of shape tracking, from the eigenvectors.
#[test]
fn campbell_lines_cross_and_stay_themselves() {
    let config = concat!(env!("CARGO_MANIFEST_DIR"), "/gearboxes/marine2mw.toml");
    let (c, _) = edgt_json(&[
        "campbell",
        "--config",
        config,
        "--speeds",
        "500:6000:50",
        "--json",
    ]);
    let modes = c["modes"].as_array().unwrap();
    let n = c["speeds_rpm"].as_array().unwrap().len();
    let freq = |k: usize, j: usize| modes[k]["frequency_hz"][j].as_f64();
    let mut crossings = 0;
    for a in 0..modes.len() {
        for b in 0..modes.len() {
            if modes[a]["class"][n - 1] == modes[b]["class"][n - 1] {
                continue;
            }
            for j in 0..n - 1 {
                let (Some(fa0), Some(fb0), Some(fa1), Some(fb1)) =
                    (freq(a, j), freq(b, j), freq(a, j + 1), freq(b, j + 1))
                else {
                    continue;
                };
                if fa0 < fb0 && fa1 > fb1 {
                    crossings += 1;
                    for k in [a, b] {
                        assert!(modes[k]["mac_to_previous"][j + 1].as_f64().unwrap() > 0.99);
                        assert_eq!(modes[k]["class"][j], modes[k]["class"][j + 1]);
                    }
                }
            }
        }
    }
    assert!(
        crossings >= 3,
        "{crossings} crossings of modes of different classes"
    );
}

/// `edgt campbell` writes its CSV and figure, and refuses a malformed speed grid naming it.
#[test]
fn campbell_writes_its_files_and_refuses_bad_grids() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("campbell_files");
    let _ = std::fs::remove_dir_all(&dir);
    let (c, _) = edgt_json(&[
        "campbell",
        "--speeds",
        "1000:1200:100",
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(c["speeds_rpm"].as_array().unwrap().len(), 3);
    // The diagram's modes are the oscillatory damped roots of `edgt modes` (no root begins or
    // ends between 1000 and 1200 r/min on the reference design: every mode lives at all three).
    let (m, _) = edgt_json(&["modes", "--speed", "1000", "--json"]);
    let modes = c["modes"].as_array().unwrap();
    assert_eq!(
        modes.len(),
        m["damped_oscillatory"].as_array().unwrap().len()
    );
    for mode in modes {
        for field in ["frequency_hz", "damping_ratio", "class", "mac_to_previous"] {
            let values = mode[field].as_array().unwrap();
            assert_eq!(values.len(), 3, "{field}");
            assert_eq!(
                values.iter().filter(|v| v.is_null()).count(),
                usize::from(field == "mac_to_previous"),
                "{field}"
            );
        }
    }
    for f in ["campbell.csv", "campbell.png", "campbell.svg"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    // The CSV carries the JSON's numbers: mode k's row at 1100 r/min is modes[k] at index 1.
    let csv = std::fs::read_to_string(dir.join("campbell.csv")).unwrap();
    assert!(csv.starts_with(
        "kind,name,class,speed_rpm,frequency_hz,natural_frequency_hz,damping_ratio,mac_to_previous\n"
    ));
    for (k, mode) in modes.iter().enumerate() {
        let row: Vec<&str> = csv
            .lines()
            .find(|l| {
                l.starts_with(&format!("mode,mode_{k},")) && l.split(',').nth(3) == Some("1100")
            })
            .unwrap_or_else(|| panic!("no row for mode {k} at 1100 r/min"))
            .split(',')
            .collect();
        assert_eq!(row[2], mode["class"][1].as_str().unwrap());
        // (serde_json reads floats to within an ulp, not always to the nearest.)
        let same = |csv: &str, json: &Value| {
            let (a, b) = (csv.parse::<f64>().unwrap(), json.as_f64().unwrap());
            (a - b).abs() <= 1e-15 * b.abs()
        };
        assert!(same(row[4], &mode["frequency_hz"][1]), "{row:?}");
        assert!(same(row[6], &mode["damping_ratio"][1]), "{row:?}");
    }
    assert_eq!(
        csv.lines().filter(|l| l.starts_with("crossing,")).count(),
        c["crossings"].as_array().unwrap().len()
    );
    for bad in ["5:1", "100:50:10", "a:b:c", "100:200:0"] {
        let out = Command::new(env!("CARGO_BIN_EXE_edgt"))
            .args(["campbell", "--speeds", bad])
            .output()
            .unwrap();
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--speeds"), "{bad}: {err}");
    }
}

/// Planet pin-position errors and the load-sharing factor K_γ (ISO 6336-1 / AGMA 6123: the
/// largest planet's share over the mean). Expected behaviour from the mechanics, not from a
/// table: without errors K_γ = 1; equal tangential errors on every pin are a rotation of the
/// whole pin circle, which the train follows without loading one planet more (K_γ = 1); one
/// displaced pin loads its planet more while the sum of the planet loads stays the torque's
/// (torque balance of the sun); a floating sun (soft support) equalises the load (lower K_γ).
#[test]
fn pin_position_errors_and_the_load_sharing_factor() {
    use edgt::model::{Gearbox, ModelConfig, OperatingPoint, StageId, assemble, statics};
    let k_gamma = |o: &[&str]| {
        let o: Vec<String> = o.iter().map(|s| s.to_string()).collect();
        let gb = Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &o).unwrap();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1e6);
        let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
        let st = statics::solve(&sys).unwrap();
        let sun_sum: f64 = st
            .meshes
            .iter()
            .filter(|m| m.stage == StageId::Encased && m.kind == edgt::model::MeshKind::External)
            .map(|m| m.force)
            .sum();
        (st.load_sharing[1], sun_sum, sys.static_mesh_force[1] * 5.0)
    };
    let (k0, sum0, nominal) = k_gamma(&[]);
    assert!((k0 - 1.0).abs() < 1e-12);
    assert!((sum0 / nominal - 1.0).abs() < 1e-9);
    let (k_equal, _, _) =
        k_gamma(&["encased.pin_tangential_errors=[2e-5, 2e-5, 2e-5, 2e-5, 2e-5]"]);
    assert!((k_equal - 1.0).abs() < 1e-9, "{k_equal}");
    let (k_one, sum_one, _) = k_gamma(&["encased.pin_tangential_errors=[2e-5, 0, 0, 0, 0]"]);
    assert!(k_one > 1.05, "{k_one}");
    assert!(
        (sum_one / nominal - 1.0).abs() < 1e-9,
        "{sum_one} vs {nominal}"
    );
    let (k_floating, _, _) = k_gamma(&[
        "encased.pin_tangential_errors=[2e-5, 0, 0, 0, 0]",
        "encased.sun.support_stiffness=1e6",
    ]);
    let (k_stiff, _, _) = k_gamma(&[
        "encased.pin_tangential_errors=[2e-5, 0, 0, 0, 0]",
        "encased.sun.support_stiffness=1e11",
    ]);
    assert!(
        k_floating < k_stiff,
        "floating {k_floating}, stiff {k_stiff}"
    );
    // The steady state reports K_γ of its time-mean forces (lossless, as k_one).
    let (s, _) = edgt_json(&[
        "steady",
        "--set",
        "encased.pin_tangential_errors=[2e-5, 0, 0, 0, 0]",
        "--set",
        "losses.enabled=false",
        "--json",
    ]);
    let steady = s["load_sharing_factor"]["encased"].as_f64().unwrap();
    assert!((steady / k_one - 1.0).abs() < 1e-3, "{steady} vs {k_one}");
    // One value per planet.
    let e = Gearbox::from_toml_str(
        edgt::model::params::REFERENCE_TOML,
        &["encased.pin_tangential_errors=[2e-5, 0]".into()],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("has 2 values: give one per planet (5)"), "{e}");
}

/// `steady` reports per mesh the ISO 6336-2 contact stress at the cycle's peak force, at the
/// static force, and the model's dynamic factor K_v = peak / static force: σ_H ∝ √F, so
/// σ_H,peak / σ_H,static = √K_v exactly; K_v ≥ 1; the ring–planet (concave–convex) contact is
/// less stressed than the sun–planet one. Lossless: K_v is over the nominal T/(N r_b), and the
/// losses move a mesh's mean by its share of them (the encased stage's by −0.6 % at rated, more
/// than its dynamic excursion).
#[test]
fn steady_reports_contact_stresses_and_the_dynamic_factor() {
    let (s, _) = edgt_json(&["steady", "--set", "losses.enabled=false", "--json"]);
    let meshes = s["meshes"].as_array().unwrap();
    for m in meshes {
        let (peak, stat, kv) = (
            m["contact_stress"].as_f64().unwrap(),
            m["static_contact_stress"].as_f64().unwrap(),
            m["dynamic_factor"].as_f64().unwrap(),
        );
        assert!(kv >= 1.0, "{m}");
        assert!((peak / stat - kv.sqrt()).abs() < 1e-12, "{m}");
        assert!((2e8..2e9).contains(&peak), "{m}");
    }
    let stat = |name: &str| {
        meshes.iter().find(|m| m["name"] == name).unwrap()["static_contact_stress"]
            .as_f64()
            .unwrap()
    };
    assert!(stat("differential_internal_1") < stat("differential_external_1"));
    assert!(stat("encased_internal_1") < stat("encased_external_1"));
}

/// `steady` reports per mesh the ISO 6336-3 root stresses of its external gears (sun and planet
/// in a sun mesh, the planet in a ring mesh): σ_F ∝ F, so peak / static = K_v exactly; the
/// static value is F_t/(b m_n) Y_F Y_S Y_β with F_t = T/(N r) from the torque (closed form: the
/// static force of a balanced train, ISO 6336-3 §5); with `[material]` allowables the safety
/// factors are σ_Hlim/σ_H and σ_Flim Y_ST Y_M/σ_F (Y_ST = 2, Y_M = 0.7 for the planets'
/// two-way bending), and a bad allowable is refused with its path.
#[test]
fn steady_reports_root_stresses_and_safety_factors() {
    use edgt::model::Gearbox;
    let (s, _) = edgt_json(&[
        "steady",
        "--set",
        "material.contact_stress_limit=1.5e9",
        "--set",
        "material.bending_stress_limit=5e8",
        "--json",
    ]);
    let gb = Gearbox::reference();
    let omega = 3000.0 * std::f64::consts::PI / 30.0;
    let torque = 1e6 / omega;
    let stage = &gb.differential;
    let beta = stage.helix_angle_deg.to_radians();
    let m_n = stage.normal_module;
    let r_sun = f64::from(stage.sun_teeth) * m_n / beta.cos() / 2.0;
    let f_t = torque / (f64::from(stage.planets) * r_sun);
    let b = 2.0 * stage.face_width_per_helix;
    for m in s["meshes"].as_array().unwrap() {
        let kv = m["dynamic_factor"].as_f64().unwrap();
        let (peak, stat) = (
            m["root_stress"].as_f64().unwrap(),
            m["static_root_stress"].as_f64().unwrap(),
        );
        assert!((peak / stat - kv).abs() < 1e-12, "{m}");
        assert!((2e7..5e8).contains(&peak), "{m}");
        let gears = m["root_stresses"].as_object().unwrap();
        let internal = m["name"].as_str().unwrap().contains("internal");
        assert_eq!(gears.len(), if internal { 1 } else { 2 }, "{m}");
        let mut safety = f64::INFINITY;
        for (gear, r) in gears {
            let y = |k: &str| r[k].as_f64().unwrap();
            // Y_F carries the 2019 edition's f_ε (about 0.76 here).
            assert!((0.5..3.0).contains(&y("form_factor")), "{m}");
            assert!((0.6..1.0).contains(&y("f_epsilon")), "{m}");
            assert!((1.2..3.0).contains(&y("stress_correction_factor")), "{m}");
            if m["name"] == "differential_external_1" {
                let expected = f_t / (b * m_n)
                    * y("form_factor")
                    * y("stress_correction_factor")
                    * y("helix_factor")
                    * y("rim_factor");
                assert!(
                    (y("static_root_stress") / expected - 1.0).abs() < 1e-6,
                    "{gear}: {} vs {expected}",
                    y("static_root_stress")
                );
            }
            let y_m = if gear == "planet" { 0.7 } else { 1.0 };
            safety = safety.min(5e8 * 2.0 * y_m / y("root_stress"));
        }
        assert!((m["root_safety_factor"].as_f64().unwrap() / safety - 1.0).abs() < 1e-12);
        let sh = 1.5e9 / m["contact_stress"].as_f64().unwrap();
        assert!((m["contact_safety_factor"].as_f64().unwrap() / sh - 1.0).abs() < 1e-12);
    }
    // Without allowables: stresses but no safety factors.
    let (plain, _) = edgt_json(&["steady", "--json"]);
    let first = &plain["meshes"][0];
    assert!(first.get("root_stress").is_some() && first.get("root_safety_factor").is_none());
    let e = Gearbox::from_toml_str(
        edgt::model::params::REFERENCE_TOML,
        &["material.bending_stress_limit=-1".into()],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("material.bending_stress_limit"), "{e}");
}

/// Review findings kept fixed: a pin error enters the reported bearing forces (K (Δ − e)), so the
/// torque balance holds (output = load torque); the film data use the planet's actual speed
/// relative to its pin, not the low-speed hold of the coefficients (at rest: no film).
#[test]
fn pin_errors_keep_the_torque_balance_and_films_use_the_actual_speed() {
    use edgt::model::{Gearbox, ModelConfig, OperatingPoint, assemble, film, statics};
    let o = vec![
        "differential.pin_radial_errors=[2e-5, 0, 0]".to_string(),
        "encased.pin_tangential_errors=[1e-5, -1e-5, 0, 2e-5, 0]".to_string(),
    ];
    let gb = Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &o).unwrap();
    let op = OperatingPoint::from_power(&gb, 3000.0, 1e6);
    let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
    let st = statics::solve(&sys).unwrap();
    assert!(
        (st.output_torque / op.load_torque - 1.0).abs() < 1e-9,
        "{} vs {}",
        st.output_torque,
        op.load_torque
    );
    // At rest the films have no speed: every journal bearing reports that no film carries it.
    let rest = OperatingPoint {
        input_speed: 0.0,
        ..op
    };
    let sys = assemble(&Gearbox::reference(), &ModelConfig::default(), &rest).unwrap();
    let loads: Vec<f64> = sys
        .planet_bearings
        .iter()
        .map(|b| b.static_load.norm())
        .collect();
    for f in film::planet_films(&Gearbox::reference(), &sys, &loads) {
        assert!(matches!(f, Err(ref m) if m.contains("at rest")), "{f:?}");
    }
    for b in 0..sys.planet_bearings.len() {
        assert!(film::instantaneous_film(&Gearbox::reference(), &sys, b, 1e4).is_none());
    }
}

/// The thinnest film over the steady-state cycle: the bearing-force spectrum evaluated at the
/// sample times gives the same largest force as the bearing force of the sampled response
/// q(t), q'(t) (an independent evaluation through `SteadyState::displacement`), and the film
/// over the cycle is thinner than the static one; `steady` reports it per bearing.
#[test]
fn the_cycle_minimum_film_matches_the_sampled_response() {
    use edgt::model::{Gearbox, ModelConfig, OperatingPoint, assemble, film};
    use edgt::solve::harmonic::{self, HarmonicOrders};
    let gb = Gearbox::reference();
    let op = OperatingPoint::from_power(&gb, 3000.0, 1e6);
    let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
    let ss = harmonic::solve(&sys, HarmonicOrders::default()).unwrap();
    let slow = ss.omega()[0].min(ss.omega()[1]);
    let times: Vec<f64> = (0..512)
        .map(|k| 8.0 * 2.0 * std::f64::consts::PI / slow * k as f64 / 512.0)
        .collect();
    let films = film::cycle_min_films(
        &gb,
        &sys,
        (ss.orders().p, ss.orders().q),
        ss.omega(),
        |p, q| ss.coefficient(p, q),
        &times,
    );
    let mean = ss.coefficient(0, 0).unwrap().map(|c| c.re);
    for (b, f) in films.iter().enumerate() {
        let cycle = f.unwrap();
        let pb = &sys.planet_bearings[b];
        let (mut direct, mut orbit) = (0.0f64, 0.0f64);
        for &t in &times {
            let (q, v) = (ss.displacement(t), ss.velocity(t));
            direct = direct.max(sys.bearing_force(b, q.as_slice(), v.as_slice()).norm());
            orbit = orbit.max((&pb.b * (&q - &mean)).norm());
        }
        assert!(
            (cycle.max_force / direct - 1.0).abs() < 1e-9,
            "bearing {b}: {} vs {direct}",
            cycle.max_force
        );
        assert!(
            (cycle.max_displacement / orbit - 1.0).abs() < 1e-9,
            "bearing {b}: {} vs {orbit}",
            cycle.max_displacement
        );
        // The static film thinned by the orbit.
        let load = pb.static_load.norm();
        let (_, stat) = film::instantaneous_film(&gb, &sys, b, load).unwrap();
        let h = stat.min_film_thickness - orbit;
        assert!((cycle.film.min_film_thickness / h - 1.0).abs() < 1e-9);
    }
    // The carrier bearing likewise: its concentric static film thinned by the carrier centre's
    // orbit; its peak force K δ + D δ̇ (carrier frame) from the sampled response.
    let cycle = film::carrier_cycle_min_film(
        &gb,
        &sys,
        0.0,
        (ss.orders().p, ss.orders().q),
        ss.omega(),
        |p, q| ss.coefficient(p, q),
        &times,
    )
    .unwrap();
    let l = sys.layout.carrier;
    let (mut direct, mut orbit) = (0.0f64, 0.0f64);
    for &t in &times {
        let (q, v) = (ss.displacement(t), ss.velocity(t));
        let (k, d) = sys.carrier_bearing;
        let delta = nalgebra::Vector2::new(q[l], q[l + 1]);
        let rate = nalgebra::Vector2::new(v[l], v[l + 1]);
        direct = direct.max((k * delta + d * rate).norm());
        orbit = orbit.max((delta - nalgebra::Vector2::new(mean[l], mean[l + 1])).norm());
    }
    assert!((cycle.max_force / direct - 1.0).abs() < 1e-9);
    assert!((cycle.max_displacement / orbit - 1.0).abs() < 1e-9);
    let c = gb.carrier.bearing.clearance_ratio * gb.carrier.bearing.diameter / 2.0;
    // (The unloaded film sits at ε = 1e-9.)
    assert!((cycle.film.min_film_thickness - (c - orbit)).abs() < 1e-8 * c);
    let (s, _) = edgt_json(&["steady", "--json"]);
    let b = &s["bearings"].as_array().unwrap()[0];
    assert!(b["min_film_thickness"].as_f64().unwrap() > 1e-6, "{b}");
    let c = &s["carrier_bearing"];
    assert!(c["max_force"].as_f64().unwrap() > 0.0, "{c}");
}

/// The carrier bearing of a balanced train carries no static load: `static` reports its
/// concentric film, h_min = c = ψ d/2, and the Petroff (1883) friction torque
/// T = 2π μ ω R³ L / c at the carrier speed (closed form), with the file's ε beside it.
#[test]
fn static_reports_the_carrier_bearing_film() {
    let (s, _) = edgt_json(&["static", "--json"]);
    let c = &s["carrier_bearing"];
    let gb = edgt::model::Gearbox::reference();
    let p = gb.carrier.bearing;
    let omega = c["journal_speed_rad_s"].as_f64().unwrap();
    let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
    assert!((omega - 3000.0 * std::f64::consts::PI / 30.0 / ratio).abs() < 1e-9 * omega);
    let (r, cl) = (p.diameter / 2.0, p.clearance_ratio * p.diameter / 2.0);
    assert!(c["load"].as_f64().unwrap() < 1e-3, "{c}");
    let h = c["min_film_thickness"].as_f64().unwrap();
    assert!((h / cl - 1.0).abs() < 1e-9, "{h} vs {cl}");
    let petroff = 2.0 * std::f64::consts::PI * p.viscosity * omega * r.powi(3) * p.width / cl;
    let t = c["friction_torque"].as_f64().unwrap();
    assert!((t / petroff - 1.0).abs() < 1e-9, "{t} vs {petroff}");
    assert!((c["friction_power"].as_f64().unwrap() - t * omega).abs() < 1e-9 * t * omega);
    assert_eq!(c["eccentricity"].as_f64().unwrap(), p.eccentricity);
}

/// Closed form for one tangential pin error e on a star stage whose pins, sun and ring centres
/// are held (support and planet springs at 1e13 N/m): every planet sees the same sun and ring
/// rotations, so with its free spin F_i = k (Θ + c e_i), k = k_s k_r/(k_s + k_r) the series
/// transverse mesh stiffness (k_t = k0 cos²β_b) and c = cos α_ws + cos α_wr the projection of a
/// tangential pin offset on the two lines of action; Σ F_i is fixed by the torque, so
/// F_1 = F̄ + k c e (M − 1)/M and F_j = F̄ − k c e/M (Kahraman-type stiffness network; ISO
/// 6336-1 / AGMA 6123 K_γ = max F/F̄). Depending on the sign of e the loaded planet is the one
/// with the error or the others: both candidates are checked, to 1e-3 (measured 2e-4 and 5e-6:
/// the held members are 1e13 N/m, not rigid).
#[test]
fn one_pin_error_on_held_members_matches_the_closed_form() {
    use edgt::model::{
        Gearbox, MeshKind, ModelConfig, OperatingPoint, PlanetSupport, StageId, assemble, statics,
    };
    let e = 5e-6;
    let k_gamma = |error: f64| {
        let o: Vec<String> = [
            format!("encased.pin_tangential_errors=[{error:e}, 0, 0, 0, 0]"),
            "encased.sun.support_stiffness=1e13".into(),
            "encased.ring.support_stiffness=1e13".into(),
            "model.planet_spring_stiffness=1e13".into(),
        ]
        .into();
        let gb = Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &o).unwrap();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1e6);
        let config = ModelConfig {
            planet_support: PlanetSupport::Spring,
            ..ModelConfig::default()
        };
        let sys = assemble(&gb, &config, &op).unwrap();
        let st = statics::solve(&sys).unwrap();
        let stiffness = |kind: MeshKind| {
            let m = sys
                .meshes
                .iter()
                .find(|m| m.stage == StageId::Encased && m.kind == kind)
                .unwrap();
            m.k0 * m.cos_base_helix.powi(2)
        };
        let (ks, kr) = (stiffness(MeshKind::External), stiffness(MeshKind::Internal));
        let g = &sys.geometry[1];
        let c = g.pressure_angle.cos() + g.pressure_angle_ring.cos();
        let shift = ks * kr / (ks + kr) * c * e / sys.static_mesh_force[1].abs();
        (st.load_sharing[1], shift)
    };
    let m = 5.0;
    let (plus, shift) = k_gamma(e);
    let (minus, _) = k_gamma(-e);
    let (loaded, others) = (1.0 + shift * (m - 1.0) / m, 1.0 + shift / m);
    let (big, small) = (plus.max(minus), plus.min(minus));
    assert!(
        (big / loaded - 1.0).abs() < 1e-3,
        "K_gamma {big} vs closed form {loaded}"
    );
    assert!(
        (small / others - 1.0).abs() < 1e-3,
        "K_gamma {small} vs closed form {others}"
    );
}

/// `edgt rate` and the planetary meshes use the same factors: the reference differential
/// stage's sun–planet pair written as a double-helical pair file (planet 28 as the pinion, sun
/// 35 as the wheel, m_n 4 mm, α_n 20°, β 25°, 55 mm per helix, unshifted) gives `steady`'s Y_F,
/// Y_S, Y_β, f_ε of both gears, and at the mesh's static force (F_t = F_bt cos α_t, the torque
/// F_t d_1/2 on the planet) its static σ_H and σ_F.
#[test]
fn rate_gives_the_factors_of_the_planetary_meshes() {
    let (s, _) = edgt_json(&["steady", "--json"]);
    let mesh = s["meshes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "differential_external_1")
        .unwrap()
        .clone();
    let f_bt = mesh["static_force"].as_f64().unwrap();
    let (an, beta, m) = (20f64.to_radians(), 25f64.to_radians(), 0.004);
    let alpha_t = (an.tan() / beta.cos()).atan();
    let d1 = 28.0 * m / beta.cos();
    let torque = f_bt * alpha_t.cos() * d1 / 2.0;
    let file = std::env::temp_dir().join(format!("edgt-rate-diff-{}.toml", std::process::id()));
    std::fs::write(
        &file,
        format!(
            "[pair]\nnormal_module = 0.004\nnormal_pressure_angle_deg = 20.0\nhelix_angle_deg = 25.0\n\
             double_helical = true\n\
             [pinion]\nteeth = 28\nprofile_shift = 0.0\nface_width = 0.055\n\
             [wheel]\nteeth = 35\nprofile_shift = 0.0\nface_width = 0.055\n\
             [load]\ntorque = {torque:e}\nspeed_rpm = 1000.0\n"
        ),
    )
    .unwrap();
    let (r, _) = edgt_json(&["rate", "--pair", file.to_str().unwrap(), "--json"]);
    let close = |a: f64, b: f64, what: &str| {
        assert!((a / b - 1.0).abs() < 1e-9, "{what}: rate {a}, steady {b}");
    };
    for (gear, member) in [(0, "planet"), (1, "sun")] {
        let g = &r["gears"][gear];
        let p = &mesh["root_stresses"][member];
        let v = |x: &Value, k: &str| x[k].as_f64().unwrap();
        close(v(g, "Y_F"), v(p, "form_factor"), "Y_F");
        close(v(g, "Y_S"), v(p, "stress_correction_factor"), "Y_S");
        close(v(g, "Y_beta"), v(p, "helix_factor"), "Y_beta");
        close(v(g, "f_epsilon"), v(p, "f_epsilon"), "f_epsilon");
        close(
            v(g, "root_stress_nominal"),
            v(p, "static_root_stress"),
            "sigma_F0",
        );
    }
    close(
        r["contact_stress_nominal"].as_f64().unwrap(),
        mesh["static_contact_stress"].as_f64().unwrap(),
        "sigma_H0",
    );
}

/// Through ε_αn = 2 the root stress does not drop: below it the load sits at the outer point of
/// single contact with the whole load (f_ε = 1), above it at the outer point of double contact,
/// nearer the tip, with the two-pair share f_ε = 0.7 (ISO 6336-3:2019 §6.2). Loading the
/// single-contact point with 0.7 instead would drop σ_F0 by about a third as a tip diameter grows
/// by 0.2 mm. A spur pair z 40/80, α_n 16°, whose pinion tip diameter takes ε_αn across 2.
#[test]
fn root_stress_does_not_drop_through_a_contact_ratio_of_two() {
    let dir = std::env::temp_dir().join(format!("edgt-eps2-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rate = |tip: f64| {
        let path = dir.join(format!("tip-{tip}.toml"));
        std::fs::write(
            &path,
            format!(
                "[pair]\nnormal_module = 0.004\nnormal_pressure_angle_deg = 16.0\nhelix_angle_deg = 0.0\n\
                 [pinion]\nteeth = 40\nprofile_shift = 0.0\ntip_diameter = {tip}\nface_width = 0.05\n\
                 [wheel]\nteeth = 80\nprofile_shift = 0.0\nface_width = 0.05\n\
                 [load]\ntorque = 1000.0\nspeed_rpm = 1000.0\n"
            ),
        )
        .unwrap();
        let (r, _) = edgt_json(&["rate", "--pair", path.to_str().unwrap(), "--json"]);
        (
            r["geometry"]["virtual_contact_ratio"].as_f64().unwrap(),
            r["gears"][0]["root_stress_nominal"].as_f64().unwrap(),
        )
    };
    let (below, above) = (rate(0.1676), rate(0.1678));
    assert!(below.0 < 2.0 && above.0 > 2.0, "{below:?} {above:?}");
    assert!(
        above.1 >= below.1 && above.1 < 1.25 * below.1,
        "σ_F0 {} below, {} above ε_αn = 2",
        below.1,
        above.1
    );
}
