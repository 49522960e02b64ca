//! Command-line contract of `simulate` and `steady`.

use crate::common;

use common::edgt;
use serde_json::Value;

fn check_summary(j: &Value) {
    let meshes = j["meshes"].as_array().expect("meshes");
    assert_eq!(meshes.len(), 16);
    for m in meshes {
        for key in ["mean", "rms", "rms_dynamic", "max", "min"] {
            assert!(m[key].is_number(), "{key} in {m}");
        }
        let (mean, rms, dynamic) = (
            m["mean"].as_f64().unwrap(),
            m["rms"].as_f64().unwrap(),
            m["rms_dynamic"].as_f64().unwrap(),
        );
        assert!((rms * rms - mean * mean - dynamic * dynamic).abs() < 1e-6 * rms * rms);
        assert!(m["max"].as_f64().unwrap() >= m["min"].as_f64().unwrap());
    }
    for g in [
        "differential_external",
        "differential_internal",
        "encased_external",
        "encased_internal",
    ] {
        assert!(j["dynamic_deviation"][g].as_f64().unwrap() >= 0.0);
    }
    assert!(j["contact_loss"].is_boolean());
    assert_eq!(j["stable"], true);
}

#[test]
fn simulate_contract_and_csv() {
    let dir = std::env::temp_dir().join(format!("edgt-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let (code, j, stderr) = edgt(&[
        "simulate",
        "--speed",
        "4000",
        "--duration",
        "0.05",
        "--settle",
        "0.02",
        "--csv",
        csv.to_str().unwrap(),
        "--csv-interval",
        "0.001",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    check_summary(&j);
    assert!(j["steps"].as_u64().unwrap() > 1000);
    let h = j["step_size"].as_f64().unwrap();
    assert!((h * j["steps"].as_f64().unwrap() - 0.05).abs() < 1e-12);
    assert!(j["wall_seconds"].as_f64().unwrap() > 0.0);
    assert!(j["setup_seconds"].as_f64().unwrap() > 0.0);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    assert!(header.contains(&"mesh_force_encased_internal_5"));
    assert!(header.contains(&"dte_differential_external_1"));
    assert!(header.contains(&"bearing_force_differential_3_tangential"));
    let rows: Vec<&str> = lines.collect();
    assert!((49..=51).contains(&rows.len()), "{} rows", rows.len());
    assert!(rows.iter().all(|r| r.split(',').count() == header.len()));
}

#[test]
fn simulate_divergence_exits_3_with_time() {
    let mut args = vec!["simulate", "--speed", "6000", "--duration", "1.0", "--json"];
    args.extend(common::divergent_args());
    let (code, j, _) = edgt(&args);
    assert_eq!(code, 3, "{j}");
    let t = j["diverged_at"].as_f64().unwrap();
    assert!(t > 0.0 && t < 1.0);
}

#[test]
fn simulate_rejects_bad_controls() {
    let (code, j, _) = edgt(&[
        "simulate",
        "--duration",
        "0.01",
        "--rho-inf",
        "1.5",
        "--json",
    ]);
    assert_ne!(code, 0);
    assert!(j["error"].as_str().unwrap().contains("rho_inf"), "{j}");
    let (code, j, _) = edgt(&["simulate", "--duration", "-1", "--json"]);
    assert_ne!(code, 0);
    assert!(j["error"].as_str().unwrap().contains("duration"), "{j}");
}

#[test]
fn steady_contract() {
    let (code, j, stderr) = edgt(&["steady", "--speed", "3000", "--harmonics", "8,8", "--json"]);
    assert_eq!(code, 0, "{stderr}");
    check_summary(&j);
    assert_eq!(j["harmonics"], serde_json::json!([8, 8]));
    let (code, j2, _) = edgt(&[
        "steady",
        "--speed",
        "3000",
        "--deviation",
        "absolute",
        "--json",
    ]);
    assert_eq!(code, 0);
    // absolute = rms deviation × F_s
    let fs = j["meshes"][0]["static_force"].as_f64().unwrap();
    let rel = j["dynamic_deviation"]["differential_external"]
        .as_f64()
        .unwrap();
    let abs = j2["dynamic_deviation"]["differential_external"]
        .as_f64()
        .unwrap();
    assert!((abs - rel * fs).abs() < 1e-9 * abs);
    let (code, j, _) = edgt(&["steady", "--harmonics", "0,8", "--json"]);
    assert_ne!(code, 0);
    assert!(j["error"].as_str().unwrap().contains("--harmonics"));
}

/// Where the linear steady state takes the differential mesh forces below zero (200 kW at
/// 3000 r/min), `steady` solves the harmonic balance with tooth contact: the teeth separate
/// (minimum force 0, never negative), the means stay the static forces (lossless: the losses
/// take their share along the power path), and the JSON says how it was solved. At rated
/// load there is no contact loss and no contact solve.
#[test]
fn steady_with_contact_loss_solves_the_tooth_contact() {
    let (code, j, stderr) = edgt(&[
        "steady",
        "--speed",
        "3000",
        "--power",
        "200",
        "--set",
        "losses.enabled=false",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(j["contact_loss"], true, "{j}");
    let tc = &j["tooth_contact"];
    assert_eq!(tc["solved"], true, "{tc}");
    assert!(tc["newton_iterations"].as_u64().unwrap() > 0, "{tc}");
    assert!(tc["residual"].as_f64().unwrap() <= 1e-8, "{tc}");
    for m in j["meshes"].as_array().unwrap() {
        let (min, mean, fs) = (
            m["min"].as_f64().unwrap(),
            m["mean"].as_f64().unwrap(),
            m["static_force"].as_f64().unwrap(),
        );
        assert!(min >= 0.0, "{m}");
        assert!((mean - fs).abs() < 2e-3 * fs, "{m}");
        if m["name"].as_str().unwrap().starts_with("differential") {
            assert_eq!(min, 0.0, "{m}");
        }
    }
    assert!(
        j["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("tooth contact")),
        "{j}"
    );
    assert!(
        !j["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("strong rattle")),
        "{j}"
    );
    // 100 kW: strong rattle, solved through the homotopy, with the note that the time
    // integration's peaks exceed the quasi-periodic state's.
    let (code, j, _) = edgt(&[
        "steady",
        "--speed",
        "3000",
        "--power",
        "100",
        "--set",
        "losses.enabled=false",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(j["tooth_contact"]["solved"], true, "{j}");
    assert!(
        j["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("strong rattle")),
        "{j}"
    );
    let (code, j, _) = edgt(&["steady", "--speed", "3000", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(j["contact_loss"], false);
    assert!(j["tooth_contact"].is_null(), "{j}");
}

/// Where the harmonic balance with tooth contact finds no quasi-periodic state (here 100 kW at
/// 3000 r/min with only two harmonics of each mesh frequency), `steady` says so in
/// `tooth_contact` and a note, and keeps the linear statistics (which leave the flank).
#[test]
fn steady_keeps_the_linear_statistics_where_tooth_contact_finds_no_state() {
    let (code, j, stderr) = edgt(&[
        "steady",
        "--speed",
        "3000",
        "--harmonics",
        "2,2",
        "--power",
        "100",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(j["contact_loss"], true);
    let tc = &j["tooth_contact"];
    assert_eq!(tc["solved"], false, "{tc}");
    assert!(
        tc["newton_iterations"].is_null() && tc["residual"].is_null(),
        "{tc}"
    );
    assert!(
        tc["error"].as_str().unwrap().contains("did not converge"),
        "{tc}"
    );
    let min = j["meshes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["min"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!(min < 0.0, "the linear statistics: {min}");
    assert!(
        j["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("statistics are the linear")),
        "{j}"
    );
}

#[test]
fn steady_unstable_exits_3_with_null_metrics() {
    let mut args = vec!["steady", "--speed", "6000", "--json"];
    args.extend(common::unstable_args());
    let (code, j, stderr) = edgt(&args);
    assert_eq!(code, 3);
    assert_eq!(j["stable"], false);
    assert!(j["meshes"].is_null() && j["dynamic_deviation"].is_null());
    assert!(stderr.contains("unstable"), "{stderr}");
}

/// Propeller constant that balances 1 MW at 3000 r/min: K·ω_out² = i·T_D [N·m·s²/rad²].
fn rated_propeller() -> (f64, f64) {
    let ratio = 1.0 + 2.6 * (1.0 + 106.0 / 44.0);
    let omega_in = 3000.0 * std::f64::consts::PI / 30.0;
    let td = 1.0e6 / omega_in;
    (td, ratio * td / (omega_in / ratio).powi(2))
}

/// Free speed from rest: a constant engine torque against a propeller runs the train up to the
/// speed where K·ω² = i·T_D (3000 r/min here); from rated speed with the engine off the
/// propeller brakes it (coast-down); every scenario completes with exit status 0.
#[test]
fn simulate_runs_up_from_rest_and_coasts_down() {
    let (td, k) = rated_propeller();
    let (td, k) = (td.to_string(), k.to_string());
    let (code, j, stderr) = edgt(&[
        "simulate",
        "--speed",
        "0",
        "--speed-mode",
        "free",
        "--input-torque",
        &td,
        "--propeller",
        &k,
        "--duration",
        "0.6",
        // The closed form K·ω² = i·T_D is the lossless equilibrium.
        "--set",
        "losses.enabled=false",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let end = j["final_input_speed_rpm"].as_f64().unwrap();
    assert!((end / 3000.0 - 1.0).abs() < 2e-3, "{end} r/min");
    assert!(j["input_speed_range_rpm"][0].as_f64().unwrap() < 10.0);
    assert!(j["reassemblies"].as_u64().unwrap() > 100);
    // The coast-down from 3000 r/min with the engine off, its final input speed [r/min].
    let coast = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "--speed",
            "3000",
            "--speed-mode",
            "free",
            "--input-torque",
            "0",
            "--propeller",
            &k,
            "--duration",
            "0.5",
            "--json",
        ];
        args.extend_from_slice(extra);
        let (code, j, stderr) = edgt(&args);
        assert_eq!(code, 0, "{stderr}");
        j["final_input_speed_rpm"].as_f64().unwrap()
    };
    let lossy = coast(&[]);
    // Coasting against K·ω²: J ω' = −K ω², so ω(t) = ω0/(1 + K·ω0·t/J), J = rᵀMr of the train
    // (from `edgt matrices`).
    let (_, m, _) = edgt(&["matrices", "--json"]);
    let r: Vec<f64> = m["rigid_body"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let j_train: f64 = (0..r.len())
        .map(|i| m["M"][i][i].as_f64().unwrap() * r[i] * r[i])
        .sum();
    let omega0 = 3000.0 * std::f64::consts::PI / 30.0 / (1.0 + 2.6 * (1.0 + 106.0 / 44.0));
    let k_value: f64 = k.parse().unwrap();
    let expected = 3000.0 / (1.0 + k_value * omega0 * 0.5 / j_train);
    // With the losses (the default) the train coasts down faster than the closed form;
    // without them it follows it.
    assert!(
        lossy < 0.99 * expected,
        "{lossy} r/min, lossless {expected}"
    );
    let end = coast(&["--set", "losses.enabled=false"]);
    assert!(
        (end / expected - 1.0).abs() < 5e-3,
        "{end} r/min, expected {expected}"
    );
}

/// A crash stop from a schedule file: full ahead, engine reversed at 0.05 s; the train stops,
/// runs astern and the propeller (K·ω|ω|) brakes it there; the CSV carries the torques.
#[test]
fn simulate_crash_stop_from_a_schedule() {
    let dir = std::env::temp_dir().join(format!("edgt-crash-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (td, k) = rated_propeller();
    let schedule = dir.join("crash.csv");
    std::fs::write(
        &schedule,
        format!("# engine torque reversed in 10 ms\ntime,input_torque,load_torque\n0,{td},0\n0.05,{td},0\n0.06,{},0\n", -td),
    )
    .unwrap();
    let csv = dir.join("crash_run.csv");
    let (code, j, stderr) = edgt(&[
        "simulate",
        "--speed",
        "3000",
        "--speed-mode",
        "free",
        "--schedule",
        schedule.to_str().unwrap(),
        "--propeller",
        &k.to_string(),
        "--duration",
        "0.4",
        "--csv",
        csv.to_str().unwrap(),
        "--csv-interval",
        "0.001",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let end = j["final_input_speed_rpm"].as_f64().unwrap();
    assert!(end < -2500.0, "astern: {end} r/min");
    assert_eq!(j["final_input_torque"].as_f64().unwrap(), -td);
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(
        &header[header.len() - 3..],
        ["input_torque", "load_torque", "output_torque"]
    );
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert!((last[header.len() - 3] + td).abs() < 1e-6 * td);
    assert!(last[header.len() - 2] < 0.0, "the propeller brakes astern");
}

#[test]
fn simulate_refuses_what_it_cannot_run() {
    let (code, j, _) = edgt(&["simulate", "--speed", "0", "--duration", "0.01", "--json"]);
    assert_eq!(code, 1);
    assert!(
        j["error"]
            .as_str()
            .unwrap()
            .contains("needs explicit torques"),
        "{j}"
    );
    let dir = std::env::temp_dir().join(format!("edgt-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "time,input_torque,load_torque\n0,1,1\n0.5,x,1\n").unwrap();
    let (code, j, _) = edgt(&[
        "simulate",
        "--speed",
        "100",
        "--duration",
        "0.01",
        "--schedule",
        bad.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 1);
    let e = j["error"].as_str().unwrap();
    assert!(
        e.contains("line 3") && e.contains("input_torque = 'x'"),
        "{e}"
    );
    let (code, j, _) = edgt(&[
        "simulate",
        "--speed",
        "100",
        "--duration",
        "0.01",
        "--input-inertia",
        "-1",
        "--json",
    ]);
    assert_eq!(code, 1);
    assert!(
        j["error"].as_str().unwrap().contains("--input-inertia"),
        "{j}"
    );
    let (code, j, _) = edgt(&[
        "simulate",
        "--speed",
        "100",
        "--duration",
        "0.01",
        "--propeller",
        "-5",
        "--json",
    ]);
    assert_eq!(code, 1);
    assert!(
        j["error"].as_str().unwrap().contains("--propeller = -5"),
        "{j}"
    );
}

/// Astern at rated power is the mirror of ahead in the summary too: the same dynamic
/// deviations (positive: RMS measures), static forces of the astern sign; after a crash stop the
/// window is measured against the astern static force.
#[test]
fn astern_summaries_mirror_ahead() {
    let summary = |speed: &str| {
        let (code, j, stderr) = edgt(&[
            "simulate",
            "--speed",
            speed,
            "--duration",
            "0.1",
            "--settle",
            "0.05",
            "--json",
        ]);
        assert_eq!(code, 0, "{stderr}");
        j
    };
    let (ahead, astern) = (summary("3000"), summary("-3000"));
    for g in [
        "differential_external",
        "differential_internal",
        "encased_external",
        "encased_internal",
    ] {
        let (a, b) = (
            ahead["dynamic_deviation"][g].as_f64().unwrap(),
            astern["dynamic_deviation"][g].as_f64().unwrap(),
        );
        assert!(
            a > 0.0 && (a - b).abs() < 1e-9 * a,
            "{g}: {a} ahead, {b} astern"
        );
    }
    let fs = |j: &serde_json::Value| j["meshes"][0]["static_force"].as_f64().unwrap();
    assert!((fs(&ahead) + fs(&astern)).abs() < 1e-9 * fs(&ahead));
    assert_eq!(astern["contact_loss"], false);
    // A crash stop: the summary window (0.3–0.4 s) is astern under −T.
    let dir = std::env::temp_dir().join(format!("edgt-mirror-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (td, k) = rated_propeller();
    let schedule = dir.join("crash.csv");
    std::fs::write(
        &schedule,
        format!(
            "time,input_torque,load_torque\n0,{td},0\n0.05,{td},0\n0.1,{},0\n",
            -td
        ),
    )
    .unwrap();
    let (code, j, stderr) = edgt(&[
        "simulate",
        "--speed",
        "3000",
        "--speed-mode",
        "free",
        "--schedule",
        schedule.to_str().unwrap(),
        "--propeller",
        &k.to_string(),
        "--duration",
        "0.4",
        "--settle",
        "0.3",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        (fs(&j) + fs(&ahead)).abs() < 1e-6 * fs(&ahead),
        "{}",
        fs(&j)
    );
    let d = j["dynamic_deviation"]["differential_external"]
        .as_f64()
        .unwrap();
    assert!(d > 0.0 && d < 1.0, "{d}");
}

/// `--mesh-model averaged`: exact 1 ms steps of the mean-stiffness model, and the summary's
/// mesh-force statistics are the harmonic-balance steady state at the final point — at a held
/// speed and constant power exactly `edgt steady`'s (expected values: `edgt steady` itself).
#[test]
fn simulate_averaged_takes_its_statistics_from_the_steady_state() {
    let (code, j, stderr) = edgt(&[
        "simulate",
        "--speed",
        "3000",
        "--duration",
        "2",
        "--mesh-model",
        "averaged",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    check_summary(&j);
    assert_eq!(j["mesh_model"], "averaged");
    assert_eq!(j["steps"], 2000, "1 ms steps");
    assert!(
        j["notes"].as_array().unwrap().iter().any(|n| n
            .as_str()
            .unwrap()
            .contains("harmonic-balance steady state")),
        "{}",
        j["notes"]
    );
    let (code, steady, stderr) = edgt(&["steady", "--speed", "3000", "--json"]);
    assert_eq!(code, 0, "{stderr}");
    for (a, b) in j["meshes"]
        .as_array()
        .unwrap()
        .iter()
        .zip(steady["meshes"].as_array().unwrap())
    {
        for key in ["mean", "rms", "rms_dynamic", "max", "min"] {
            let (x, y) = (a[key].as_f64().unwrap(), b[key].as_f64().unwrap());
            assert!((x - y).abs() <= 1e-9 * y.abs(), "{key}: {x} vs {y}");
        }
    }
}

/// A free-speed runaway (1e6 N·m on the input, no load) is refused with exit status 3, the
/// speed reached and the limit (three times the rated input speed by default, as the FMU's
/// max_speed), not reported as a result; a start above the limit, a limit in prescribed mode
/// and a bad limit are refused.
#[test]
fn a_free_speed_runaway_is_refused() {
    let (code, j, _) = edgt(&[
        "simulate",
        "--duration",
        "0.05",
        "--speed-mode",
        "free",
        "--input-torque",
        "1e6",
        "--load-torque",
        "0",
        "--json",
    ]);
    assert_eq!(code, 3, "{j}");
    let msg = j["error"].as_str().unwrap();
    assert!(
        msg.contains("runaway") && msg.contains("9000 r/min"),
        "{msg}"
    );
    assert_eq!(j["max_speed_rpm"], 9000.0);
    let (code, j, _) = edgt(&[
        "simulate",
        "--duration",
        "0.005",
        "--speed-mode",
        "free",
        "--max-speed",
        "2000",
        "--json",
    ]);
    assert_eq!(code, 1, "{j}");
    // Starting above the limit is refused before the run, not reported as a runaway.
    assert!(
        j["error"]
            .as_str()
            .unwrap()
            .contains("above --max-speed 2000"),
        "{j}"
    );
    let (code, j, _) = edgt(&[
        "simulate",
        "--duration",
        "0.005",
        "--speed-mode",
        "free",
        "--max-speed=-1",
        "--json",
    ]);
    assert_eq!(code, 1, "{j}");
    assert!(j["error"].as_str().unwrap().contains("--max-speed"), "{j}");
}

/// At zero torque the transmission error shakes the teeth apart (rattle inside the backlash):
/// `simulate` reports the contact loss and counts the impacts per stage; at rated load there
/// are none.
#[test]
fn simulate_counts_the_impacts_of_rattle() {
    let (code, j, _) = edgt(&[
        "simulate",
        "--speed",
        "3000",
        "--input-torque",
        "0",
        "--duration",
        "0.05",
        "--json",
    ]);
    assert_eq!(code, 0, "{j}");
    assert_eq!(j["contact_loss"], true);
    for stage in ["differential", "encased"] {
        assert!(j["impacts"][stage].as_u64().unwrap() > 0, "{j}");
    }
    let (code, j, _) = edgt(&[
        "simulate",
        "--speed",
        "3000",
        "--duration",
        "0.05",
        "--json",
    ]);
    assert_eq!(code, 0, "{j}");
    assert_eq!(j["contact_loss"], false);
    assert_eq!(j["impacts"]["differential"], 0);
    assert_eq!(j["impacts"]["encased"], 0);
}
