//! ISO 6336 rating against published values: ISO/TR 6336-30 Example 1 through `edgt rate`
//! (the shipped pair file examples/rating/iso-tr-6336-30-example-1.toml), and the factor
//! formulas of ISO 6336-2:2019 and 6336-3:2019 against the standards' own closed forms.
//!
//! Where the printed values come from: ISO/TR 6336-30:2017 Annex A (Example 1's flank results
//! and load factors: σ_H0 1206.58207, σ_H 1301.35343 N/mm², Z_H 2.39533, Z_E 189.8117,
//! Z_ε 0.803, Z_β 1.01944, z_n 18.905 / 114.543, F_t 127 352 N, S_H 1.02853 / 1.08696) and
//! ISO/TR 6336-30:2022 Table 4 (σ_F0 350 / 339, σ_F 395 / 382 N/mm², σ_H0 1207, σ_H 1299),
//! as quoted by open gear-rating code that reproduces the report.

use serde_json::Value;
use std::f64::consts::PI;
use std::process::Command;

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/rating/iso-tr-6336-30-example-1.toml"
);

fn rate(path: &str) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_edgt"))
        .args(["rate", "--pair", path, "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `x` equals a value printed with `decimals` decimals (half a unit of the last digit).
fn assert_printed(x: f64, printed: f64, decimals: i32, what: &str) {
    let half = 0.5 * 10f64.powi(-decimals) + 1e-12;
    assert!(
        (x - printed).abs() <= half,
        "{what}: computed {x}, printed {printed} ({decimals} decimals)"
    );
}

fn mpa(v: &Value) -> f64 {
    v.as_f64().unwrap() * 1e-6
}

/// The example file with the dynamic factor replaced.
fn with_dynamic_factor(kv: f64) -> String {
    let text = std::fs::read_to_string(EXAMPLE).unwrap();
    let changed = text.replace(
        "dynamic_factor = 1.003 ",
        &format!("dynamic_factor = {kv} "),
    );
    assert_ne!(text, changed, "the example's K_v line");
    let path = std::env::temp_dir().join(format!("edgt-tr30-kv-{}.toml", std::process::id()));
    std::fs::write(&path, changed).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn tr_6336_30_example_1_flank_factors_and_nominal_stresses() {
    let r = rate(EXAMPLE);
    assert!(r["edition"].as_str().unwrap().contains("ISO 6336-2:2019"));
    assert!(
        r["edition"]
            .as_str()
            .unwrap()
            .contains("ISO 6336-3:2019 method B")
    );
    // 2017 Annex A, to the printed digits.
    assert_printed(r["Z_H"].as_f64().unwrap(), 2.39533, 5, "Z_H");
    assert_printed(r["Z_E"].as_f64().unwrap() * 1e-3, 189.8117, 4, "Z_E");
    assert_printed(r["Z_epsilon"].as_f64().unwrap(), 0.803, 3, "Z_epsilon");
    assert_printed(r["Z_beta"].as_f64().unwrap(), 1.01944, 5, "Z_beta");
    assert_printed(
        mpa(&r["contact_stress_nominal"]),
        1206.58,
        2,
        "sigma_H0 2017",
    );
    assert_printed(
        mpa(&r["contact_stress_nominal"]),
        1207.0,
        0,
        "sigma_H0 2022",
    );
    assert_printed(r["tangential_force"].as_f64().unwrap(), 127352.0, 0, "F_t");
    assert_printed(r["pitch_line_velocity"].as_f64().unwrap(), 2.664, 3, "v");
    let gears = r["gears"].as_array().unwrap();
    for (g, zn) in gears.iter().zip([18.905, 114.543]) {
        assert_printed(
            g["root_geometry"]["virtual_teeth"].as_f64().unwrap(),
            zn,
            3,
            "z_n",
        );
        // ε_β > 1 here, so Z_B = Z_D = 1 and Y_DT = Y_B = 1 (solid gears, ε_αn < 2.05).
        assert_eq!(g["Y_DT"].as_f64(), Some(1.0));
        assert_eq!(g["Y_B"].as_f64(), Some(1.0));
    }
    // 2022 Table 4: the nominal root stresses of the 2019 method B (with its f_ε and Y_β) and
    // the generating shifts x_E. The 2006 method gave 401 / 389 here.
    assert_printed(mpa(&gears[0]["root_stress_nominal"]), 350.0, 0, "sigma_F01");
    assert_printed(mpa(&gears[1]["root_stress_nominal"]), 339.0, 0, "sigma_F02");
}

/// σ_H, σ_F and S_H with the example's load factors.
#[test]
fn tr_6336_30_example_1_stresses_with_load_factors() {
    let r = rate(EXAMPLE);
    let gears = r["gears"].as_array().unwrap();
    let sigma_h0 = mpa(&r["contact_stress_nominal"]);
    // σ_H = σ_H0 √(K_A K_v K_Hβ K_Hα) with the printed K_v = 1.003 and K_Hβ = 1.16.
    let sigma_h = mpa(&r["contact_stress"]);
    assert!((sigma_h / (sigma_h0 * (1.003f64 * 1.16).sqrt()) - 1.0).abs() < 1e-12);
    // It is not the printed 1301.35343 to two decimals (1301.48): the report computes with its
    // unrounded K_v. The printed σ_H over σ_H0 gives that K_v, and it rounds to the printed 1.003
    // (a check of the printed figures' consistency; σ_H with it then re-checks σ_H0 and the
    // K-factor path of the file).
    let implied_kv = (1301.35343f64 / 1206.58207).powi(2) / 1.16;
    assert_printed(implied_kv, 1.003, 3, "K_v implied by the printed sigma_H");
    let r = rate(&with_dynamic_factor(implied_kv));
    let gears_kv = r["gears"].as_array().unwrap();
    assert_printed(
        mpa(&r["contact_stress"]),
        1301.35,
        2,
        "sigma_H with the unrounded K_v",
    );
    // S_H = σ_Hlim Z_NT Z_L Z_v Z_R / σ_H (2017 Annex A: 1.02853 / 1.08696); to three decimals,
    // the report's factors being printed with fewer digits than it computes with (Z_NT1 = 0.91).
    assert_printed(
        gears_kv[0]["contact_safety_factor"].as_f64().unwrap(),
        1.02853,
        3,
        "S_H1",
    );
    assert_printed(
        gears_kv[1]["contact_safety_factor"].as_f64().unwrap(),
        1.08696,
        3,
        "S_H2",
    );
    // σ_F = σ_F0 K_A K_v K_Fβ K_Fα: with the 2017 factors 395.85 / 383.37, not the 2022 table's
    // 395 / 382, because the 2022 edition computes other load factors (its σ_H / σ_H0 =
    // 1299 / 1207 gives K_v K_Hβ ≈ 1.158 where the 2017 factors give 1.163). One product
    // K_v K_Fβ explains both printed root stresses of the 2022 table, and it is not the 2017
    // one: the difference lies in the K factors, not in the root factors.
    let f01 = mpa(&gears[0]["root_stress_nominal"]);
    let f02 = mpa(&gears[1]["root_stress_nominal"]);
    let (lo1, hi1) = (394.5 / f01, 395.5 / f01);
    let (lo2, hi2) = (381.5 / f02, 382.5 / f02);
    assert!(
        lo1.max(lo2) < hi1.min(hi2),
        "one K product for both gears: [{lo1}, {hi1}] and [{lo2}, {hi2}]"
    );
    let k2017 = 1.003 * 1.12803;
    assert!(k2017 > hi1.min(hi2), "2017 product {k2017}");
    assert!(
        (mpa(&gears[0]["root_stress"]) / (f01 * k2017) - 1.0).abs() < 1e-12,
        "σ_F = σ_F0 K_v K_Fβ"
    );
    // S_F (2022: 2.09 / 2.25) is not compared: the file gives no σ_Flim and none of the
    // example's Y_NT, Y_δrelT, Y_RrelT, Y_X, which the quoted results do not include.
    assert!(gears[0].get("root_safety_factor").is_none());
}

/// Z_B and Z_D (ISO 6336-2 §6): the curvature-ratio form the code uses equals the standard's
/// M_1 = tan α_wt / √{[√(d_a1²/d_b1² − 1) − 2π/z_1][√(d_a2²/d_b2² − 1) − (ε_α − 1) 2π/z_2]}
/// and M_2 (roles swapped), written out here from the standard's text, for an unshifted spur
/// pair; Z_B = M_1 for spur gears, 1 from ε_β = 1 on, M_1 − ε_β (M_1 − 1) between.
#[test]
fn single_pair_factors_equal_the_standards_closed_form() {
    use edgt::model::stress::PairSection;
    let (z1, z2, m, an) = (18.0, 41.0, 0.005, 20f64.to_radians());
    let (r1, r2) = (z1 * m / 2.0, z2 * m / 2.0);
    let (rb1, rb2) = (r1 * an.cos(), r2 * an.cos());
    let (ra1, ra2) = (r1 + m, r2 + m);
    let a = r1 + r2;
    let pb = PI * m * an.cos();
    let eps = ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - a * an.sin()) / pb;
    let section = |overlap: f64| PairSection {
        transverse_pressure_angle: an,
        working_pressure_angle: an,
        helix_angle: 0.0,
        base_helix_angle: 0.0,
        contact_ratio: eps,
        overlap_ratio: overlap,
        tip_radii: [ra1, ra2],
        base_radii: [rb1, rb2],
        centre_distance: a,
        base_pitch: pb,
        teeth: [z1, z2],
        internal: false,
    };
    let bracket =
        |ra: f64, rb: f64, z: f64, n: f64| ((ra / rb).powi(2) - 1.0).sqrt() - n * 2.0 * PI / z;
    let m1 = an.tan() / (bracket(ra1, rb1, z1, 1.0) * bracket(ra2, rb2, z2, eps - 1.0)).sqrt();
    let m2 = an.tan() / (bracket(ra2, rb2, z2, 1.0) * bracket(ra1, rb1, z1, eps - 1.0)).sqrt();
    let (c1, c2) = section(0.0).single_contact_ratios();
    assert!((c1 / m1 - 1.0).abs() < 1e-12, "M_1 {c1} vs {m1}");
    assert!((c2 / m2 - 1.0).abs() < 1e-12, "M_2 {c2} vs {m2}");
    assert!(m1 > 1.0, "a small spur pinion is worse at B: M_1 = {m1}");
    let (zb, zd) = section(0.0).single_pair_factors();
    assert!((zb - m1.max(1.0)).abs() < 1e-12 && (zd - m2.max(1.0)).abs() < 1e-12);
    assert_eq!(section(1.2).single_pair_factors(), (1.0, 1.0));
    let (zb_half, _) = section(0.4).single_pair_factors();
    assert!((zb_half - (m1 - 0.4 * (m1 - 1.0)).max(1.0)).abs() < 1e-15);
}

/// ISO 6336-3:2019 f_ε (§6.2.1, eqs. 10–14) and Y_β (§8.3, eq. 66), from the equations: spur
/// 1 below ε_αn = 2 and 0.7 from it; √(1 − ε_β + ε_β/ε_αn) and √((1 − ε_β)/2 + ε_β/ε_αn)
/// for 0 < ε_β < 1; 1/√ε_αn from ε_β = 1 (continuous there); Y_β = (1 − ε_β β/120°)/cos³β
/// with ε_β ≤ 1 and β ≤ 30° taken.
#[test]
fn root_factors_of_the_2019_edition() {
    use edgt::model::stress::{load_sharing_factor, root::helix_factor};
    assert_eq!(load_sharing_factor(1.7, 0.0), 1.0);
    assert_eq!(load_sharing_factor(2.1, 0.0), 0.7);
    assert_eq!(load_sharing_factor(1.7, 0.5), (0.5f64 + 0.5 / 1.7).sqrt());
    assert_eq!(load_sharing_factor(2.3, 0.5), (0.25f64 + 0.5 / 2.3).sqrt());
    assert_eq!(load_sharing_factor(1.6576, 1.08), 1.0 / 1.6576f64.sqrt());
    for eps_an in [1.3, 1.9, 2.2, 2.7] {
        let below = load_sharing_factor(eps_an, 1.0 - 1e-12);
        assert!((below - load_sharing_factor(eps_an, 1.0)).abs() < 1e-6);
    }
    let b = 15.8f64.to_radians();
    assert!((helix_factor(1.08, b) - (1.0 - 15.8 / 120.0) / b.cos().powi(3)).abs() < 1e-15);
    assert!((helix_factor(0.5, b) - (1.0 - 0.5 * 15.8 / 120.0) / b.cos().powi(3)).abs() < 1e-15);
    let cap = 30f64.to_radians();
    assert!(
        (helix_factor(2.0, 35f64.to_radians()) - (1.0 - 30.0 / 120.0) / cap.cos().powi(3)).abs()
            < 1e-15
    );
    assert_eq!(helix_factor(0.0, 0.0), 1.0);
}

/// Y_DT (ISO 6336-3:2019 §10.3) and Y_B (§9.3) from the equations.
#[test]
fn deep_tooth_and_rim_factors() {
    use edgt::model::stress::root::{deep_tooth_factor, rim_factor};
    assert_eq!(deep_tooth_factor(2.3, None), 1.0);
    assert_eq!(deep_tooth_factor(2.3, Some(5)), 1.0);
    assert!((deep_tooth_factor(2.3, Some(4)) - (2.366 - 0.666 * 2.3)).abs() < 1e-15);
    assert_eq!(deep_tooth_factor(2.6, Some(3)), 0.7);
    assert_eq!(deep_tooth_factor(2.0, Some(3)), 1.0);
    assert_eq!(rim_factor(0.02, 0.01), Some(1.0));
    assert!((rim_factor(0.008, 0.01).unwrap() - 1.6 * (2.242f64 / 0.8).ln()).abs() < 1e-15);
    assert_eq!(rim_factor(0.004, 0.01), None);
}
