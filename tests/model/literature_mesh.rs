//! Verification of `model::mesh_stiffness` (docs/model.md §4, §5, §11.1, §13 items 3–4).
//!
//! The file is split into three groups, and every test says where its expected values come from:
//! * **A. Independent checks**: brute-force plane-of-action geometry, closed-form identities derived in
//!   the comments, the claims printed in docs/model.md §5 about the series accuracy, Parker & Lin's
//!   assembly/phasing relations, and one published textbook-type number.
//! * **B. Values derived in docs/model.md §11.1**: proposed (not published) gear data; these check that the
//!   code reproduces the notes to the printed digits.
//! * **C. Regression checks**: numbers measured with this implementation (error levels), so that a
//!   later change that degrades them is noticed.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use edgt::model::mesh_stiffness::{
    HelicalGeometry, MeshError, StiffnessSeries, contact_length_exact, mesh_phases,
};
use std::f64::consts::PI;

/// (ε_α, ε_β) of the §5 check and of the four §11.1 meshes (sun–planet / ring–planet of both stages).
const CASES: [(f64, f64); 5] = [
    (1.62, 1.37),
    (1.452, 1.850),
    (1.612, 1.850),
    (1.477, 1.749),
    (1.611, 1.749),
];

fn frac(x: f64) -> f64 {
    x.rem_euclid(1.0)
}

/// τ grid: `n` cell midpoints plus the kinks of the exact function (u ∈ {0, ε_β, ε_α, ε_α+ε_β} mod 1),
/// where the truncation error of the series is largest.
fn tau_grid(ea: f64, eb: f64, n: usize) -> Vec<f64> {
    let mut g: Vec<f64> = (0..n).map(|i| (i as f64 + 0.5) / n as f64).collect();
    g.extend([0.0, frac(eb), frac(ea), frac(ea + eb)]);
    g
}

struct ErrorStats {
    max_rel: f64,
    max_abs: f64,
    rms: f64,
}

/// Error of the truncated series against the brute-force contact length. RMS over the uniform midpoint
/// part of the grid; maxima over the whole grid (kinks included).
fn series_error(ea: f64, eb: f64, harmonics: usize) -> ErrorStats {
    let s = StiffnessSeries::maatar_velex(ea, eb, harmonics).unwrap();
    let n = 20_000;
    let grid = tau_grid(ea, eb, n);
    let (mut max_rel, mut max_abs, mut ss) = (0.0f64, 0.0f64, 0.0);
    for (i, &tau) in grid.iter().enumerate() {
        let exact = contact_length_exact(ea, eb, tau);
        let e = s.relative_stiffness(tau) - exact;
        max_abs = max_abs.max(e.abs());
        max_rel = max_rel.max((e / exact).abs());
        if i < n {
            ss += e * e;
        }
    }
    ErrorStats {
        max_rel,
        max_abs,
        rms: (ss / n as f64).sqrt(),
    }
}

fn name_of<T: std::fmt::Debug>(r: Result<T, MeshError>) -> &'static str {
    match r {
        Err(MeshError::Invalid { name, .. }) => name,
        Ok(v) => panic!("expected an error, got Ok({v:?})"),
    }
}

fn geometry(m_n: f64, alpha_n_deg: f64, beta_deg: f64, b: f64) -> HelicalGeometry {
    HelicalGeometry {
        normal_module: m_n,
        normal_pressure_angle: alpha_n_deg.to_radians(),
        helix_angle: beta_deg.to_radians(),
        face_width: b,
    }
}

/// `x` rounded to `decimals` equals the printed value (half a unit of the last printed digit).
fn assert_printed(x: f64, printed: f64, decimals: i32, what: &str) {
    let half = 0.5 * 10f64.powi(-decimals) + 1e-12;
    assert!(
        (x - printed).abs() <= half,
        "{what}: computed {x}, printed {printed} ({decimals} decimals)"
    );
}

// =====================================================================================================
// A. Independent checks
// =====================================================================================================

/// Test 1 (§5, §13 item 3). Series against brute-force geometry with S = 200.
///
/// Source of the expectation: the exact contact length is computed directly from the plane of action
/// (`contact_length_exact`). For ε_β > 0 it is continuous and piecewise linear (a periodised trapezoid),
/// so its Fourier coefficients decay like 1/k² and the series converges *uniformly*: there is no Gibbs
/// overshoot, and the maximum norm (kinks included in the grid) is the right metric. A rigorous bound
/// follows from |C_k| ≤ 2/(π²k²ε_αε_β) and Σ_{k>S} 1/k² < 1/S: |error| < 2/(π² S ε_α ε_β). We check
/// that bound and the brief's requirement max relative error ≤ 2e-3. (docs/model.md §5 reports 1.3e-4 for
/// (1.62, 1.37); see the regression test C for the measured values.)
#[test]
fn series_matches_brute_force_200_harmonics() {
    let s = 200;
    for &(ea, eb) in &CASES {
        let e = series_error(ea, eb, s);
        let bound = 2.0 / (PI * PI * s as f64 * ea * eb);
        assert!(
            e.max_abs < bound,
            "({ea}, {eb}): {} >= bound {bound}",
            e.max_abs
        );
        assert!(e.max_rel <= 2e-3, "({ea}, {eb}): max rel {}", e.max_rel);
    }
}

/// Test 1, S = 5 (§5 claims "under 1% with S = 5"). Measured: RMS error ≤ 1.7e-3 and max relative
/// error ≤ 7.3e-3 over the five cases, so the claim holds even in the maximum norm. Tolerance: the
/// claimed 1% for both metrics (margin ≈ 1.4 on the max, ≈ 6 on the RMS). Note the error is relative
/// to k0: against the *fluctuating* part of k (RMS 2–6% of k0 here) the S = 5 RMS error is 3–4%.
#[test]
fn series_with_five_harmonics_within_one_percent() {
    for &(ea, eb) in &CASES {
        let e = series_error(ea, eb, 5);
        assert!(e.rms < 1e-2, "({ea}, {eb}): rms {}", e.rms);
        assert!(e.max_rel < 1e-2, "({ea}, {eb}): max rel {}", e.max_rel);
    }
}

/// Test 2 (§13 item 3: the mean of k(τ) equals k0). The series has no constant term beyond 1, so the
/// mean over a period is 1 for any S; an N-point uniform rule with N > 2S integrates the trigonometric
/// polynomial exactly (discrete orthogonality), leaving only round-off.
#[test]
fn series_mean_is_one_for_any_s() {
    for &(ea, eb) in &CASES {
        for s in [1usize, 2, 5, 17, 64, 200] {
            let ser = StiffnessSeries::maatar_velex(ea, eb, s).unwrap();
            let n = 2 * s + 7;
            let mean: f64 = (0..n)
                .map(|i| ser.relative_stiffness(i as f64 / n as f64))
                .sum::<f64>()
                / n as f64;
            assert!((mean - 1.0).abs() < 1e-12, "({ea},{eb}) S={s}: mean {mean}");
        }
    }
}

/// Test 2, exact geometry: the brute-force length is normalised by L̄ = ε_α B / cos β_b, so its mean
/// must be exactly 1 (area ε_α of the rectangle divided by the line spacing 1). Integrated exactly: the
/// function is linear between the kinks u ∈ {0, ε_β, ε_α, ε_α+ε_β} mod 1, so the trapezoid rule over
/// those breakpoints is exact.
#[test]
fn exact_length_mean_is_one() {
    let mut cases = CASES.to_vec();
    cases.extend([(1.0, 1.37), (2.3, 0.4), (0.7, 2.9), (3.25, 1.0)]);
    for &(ea, eb) in &cases {
        let mut pts = [0.0, 1.0, frac(eb), frac(ea), frac(ea + eb)];
        pts.sort_by(f64::total_cmp);
        let f = |t: f64| contact_length_exact(ea, eb, t);
        let mut integral = 0.0;
        for w in pts.windows(2) {
            let (t0, t1) = (w[0], w[1]);
            if t1 > t0 {
                // f is continuous for eb > 0 and 1-periodic, so f(1) = f(0)
                let f1 = if t1 >= 1.0 { f(0.0) } else { f(t1) };
                integral += 0.5 * (f(t0) + f1) * (t1 - t0);
            }
        }
        assert!((integral - 1.0).abs() < 1e-13, "({ea},{eb}): {integral}");
    }
}

/// Test 3 (§13 item 3: for integer ε_β the fluctuation vanishes; likewise integer ε_α). Both factors
/// sin(πkε) of C_k vanish at integers (evaluated with exact argument reduction, so exactly 0); in the
/// geometry, a band whose contact lines span a whole number of base pitches always holds the same total
/// line length.
#[test]
fn integer_ratios_give_constant_stiffness() {
    let grid: Vec<f64> = (0..2000).map(|i| f64::from(i) / 2000.0).collect();
    for &(ea, eb) in &[
        (1.452, 1.0),
        (1.612, 2.0),
        (1.62, 1.0),
        (1.0, 1.37),
        (2.0, 1.85),
        (1.0, 0.25),
    ] {
        let s = StiffnessSeries::maatar_velex(ea, eb, 50).unwrap();
        assert!(
            s.a.iter().chain(&s.b).all(|c| c.abs() <= 1e-12),
            "({ea},{eb})"
        );
        for &t in &grid {
            let l = contact_length_exact(ea, eb, t);
            assert!((l - 1.0).abs() <= 1e-12, "({ea},{eb}) tau={t}: {l}");
        }
    }
}

/// Test 4 (§5: "spur limit: ε_β → 0 gives the rectangular-wave series").
///
/// Derivation of the expected coefficients. For a spur pair with n = ⌊ε_α⌋ and φ = ε_α − n, the number
/// of pairs in contact is n + 1 for τ ∈ (0, φ) and n for τ ∈ (φ, 1) (length jumping between ⌈ε_α⌉ and
/// ⌊ε_α⌋ lines of length B), so L/L̄ = (n + χ_(0,φ)(τ))/ε_α and
///   a_k = (2/ε_α)∫_0^φ cos 2πkτ dτ = sin(2πkε_α)/(πkε_α),
///   b_k = (2/ε_α)∫_0^φ sin 2πkτ dτ = (1 − cos 2πkε_α)/(πkε_α).
/// The helical series tends to these with an error O(k ε_β) (phase πkε_β and sinc factor), so the
/// largest coefficient deviation over k ≤ 20 must shrink proportionally to ε_β.
#[test]
fn spur_limit_is_rectangular_wave() {
    for &ea in &[1.452, 1.62, 1.8, 2.35] {
        let spur_a = |k: f64| (2.0 * PI * k * ea).sin() / (PI * k * ea);
        let spur_b = |k: f64| (1.0 - (2.0 * PI * k * ea).cos()) / (PI * k * ea);
        let max_dev = |eb: f64| {
            let s = StiffnessSeries::maatar_velex(ea, eb, 20).unwrap();
            (1..=20)
                .map(|k| {
                    let kf = k as f64;
                    (s.a[k - 1] - spur_a(kf))
                        .abs()
                        .max((s.b[k - 1] - spur_b(kf)).abs())
                })
                .fold(0.0f64, f64::max)
        };
        // ε_β = 0 exactly is the spur case itself.
        assert!(max_dev(0.0) < 1e-13);
        let mut prev = f64::INFINITY;
        for eb in [1e-2, 1e-3, 1e-4, 1e-5] {
            let d = max_dev(eb);
            // deviation <= |dC/dε_β| bound: phase term ≤ πkε_β·|C_k| ≤ 2πkε_β/(πkε_α) = 2ε_β/ε_α per k,
            // plus a smaller sinc term; 4ε_β/ε_α covers both
            assert!(d <= 4.0 * eb / ea, "ea={ea} eb={eb}: {d}");
            assert!(d < prev);
            prev = d;
        }
        // Time domain: the exact length with tiny ε_β equals the rectangular wave away from the jumps.
        let n = ea.floor();
        let phi = ea - n;
        let eb = 1e-6;
        for i in 0..1000 {
            let t = (f64::from(i) + 0.5) / 1000.0;
            if (t - phi).abs() < 1e-4 {
                continue;
            }
            let rect = (n + if t < phi { 1.0 } else { 0.0 }) / ea;
            assert!((contact_length_exact(ea, eb, t) - rect).abs() < 1e-12);
            assert!((contact_length_exact(ea, 0.0, t) - rect).abs() < 1e-12);
        }
    }
}

/// Test 5, independent check of the external path-of-contact / contact-ratio formula (§5) against a
/// published number. Search result (stored copy of mcqs.tasdia.com, "The pressure angle of two gears
/// in a mesh is φ = 20°. The gear ratio is 3 and the number of teeth on the pinion is 20. The module is
/// given to be 8 mm. The addendum is one module. Find the path of contact", question 20005): the options
/// are 21.324 / 12.543 / 56.343 / 39.458 mm. The stored copy does not show the answer key; the formula
/// gives 39.4588 mm, agreeing with option D to its printed digits (truncated), and no other option is
/// close. This is a weak, textbook-exercise-level check (spur, standard teeth, the same assumptions as
/// decision 8). No published worked example was found for the internal formula or for a helical pair.
#[test]
fn external_path_of_contact_published_exercise() {
    let g = geometry(8e-3, 20.0, 0.0, 50e-3);
    let eps = g.contact_ratio_external(20, 60).unwrap();
    let path_mm = eps * g.transverse_base_pitch() * 1e3;
    assert!(
        (path_mm - 39.458).abs() < 1e-3,
        "path of contact {path_mm} mm"
    );
}

/// Test 6, Parker & Lin [PL04] / docs/model.md §4: with equally spaced planets and the assembly condition
/// (Z_s + Z_r)/N ∈ ℤ, γ_r ≡ γ_s (mod 1); with Z_s/N ∈ ℤ all phases vanish. Deterministic sweep over
/// N = 1..12, sun teeth 12..=80, three ring tooth numbers per sun satisfying the assembly condition,
/// both sun directions. Also checks the sweep is not vacuous: without the assembly condition the phases
/// do differ for some planet.
#[test]
fn mesh_phase_properties() {
    let wrap_dist = |x: f64, y: f64| {
        let d = (x - y).rem_euclid(1.0);
        d.min(1.0 - d)
    };
    let mut differing = 0;
    for n in 1u32..=12 {
        for zs in 12u32..=80 {
            // ring teeth with (zs + zr) % n == 0, the smallest above 2 zs + 10 and two further ones
            let base = 2 * zs + 10;
            let first = base + (n - (zs + base) % n) % n;
            for zr in [first, first + n, first + 7 * n] {
                assert_eq!((zs + zr) % n, 0);
                for ccw in [true, false] {
                    let ph = mesh_phases(zs, zr, n, ccw);
                    assert_eq!(ph.len(), n as usize);
                    assert_eq!(ph[0], (0.0, 0.0));
                    for &(gs, gr) in &ph {
                        assert!((0.0..1.0).contains(&gs) && (0.0..1.0).contains(&gr));
                        assert!(wrap_dist(gs, gr) < 1e-12, "zs={zs} zr={zr} n={n}");
                        if zs % n == 0 {
                            assert_eq!((gs, gr), (0.0, 0.0));
                        }
                    }
                }
            }
            if n > 1 && zs % n != 0 {
                let ph = mesh_phases(zs, first + 1, n, true);
                if ph.iter().any(|&(gs, gr)| wrap_dist(gs, gr) > 1e-9) {
                    differing += 1;
                }
            }
        }
    }
    assert!(differing > 100);
    // Reversing the sun direction mirrors every phase: γ → frac(−γ).
    let a = mesh_phases(35, 91, 3, true);
    let b = mesh_phases(35, 91, 3, false);
    for (x, y) in a.iter().zip(&b) {
        assert!(wrap_dist(x.0, -y.0) < 1e-12 && wrap_dist(x.1, -y.1) < 1e-12);
    }
    assert!(mesh_phases(35, 91, 0, true).is_empty());
}

/// Test 7 (§5 herringbone in parallel). Stagger 0 (and 1, by periodicity) is the single helix; stagger
/// ½ delays each harmonic s by πs, so odd harmonics cancel and even ones add; the mean stays 1. The
/// coefficient transform is also checked in the time domain against (L(τ) + L(τ − Δ))/2.
#[test]
fn herringbone_stagger() {
    for &(ea, eb) in &CASES {
        let single = StiffnessSeries::maatar_velex(ea, eb, 40).unwrap();
        assert_eq!(
            StiffnessSeries::herringbone(ea, eb, 40, 0.0).unwrap(),
            single
        );
        let one = StiffnessSeries::herringbone(ea, eb, 40, 1.0).unwrap();
        assert_eq!(one, single);
        let half = StiffnessSeries::herringbone(ea, eb, 40, 0.5).unwrap();
        for s in 1..=40 {
            let (a, b) = (half.a[s - 1], half.b[s - 1]);
            if s % 2 == 1 {
                assert!(a.abs() <= 1e-15 && b.abs() <= 1e-15, "s={s}: {a} {b}");
            } else {
                assert!((a - single.a[s - 1]).abs() <= 1e-15);
                assert!((b - single.b[s - 1]).abs() <= 1e-15);
            }
        }
        for delta in [0.5, 0.3, -0.21, 2.75] {
            let h = StiffnessSeries::herringbone(ea, eb, 40, delta).unwrap();
            let n = 97;
            let mut mean = 0.0;
            for i in 0..n {
                let t = f64::from(i) / f64::from(n);
                let expect =
                    0.5 * (single.relative_stiffness(t) + single.relative_stiffness(t - delta));
                let got = h.relative_stiffness(t);
                assert!((got - expect).abs() < 1e-12, "delta={delta} tau={t}");
                mean += got / f64::from(n);
            }
            assert!((mean - 1.0).abs() < 1e-12);
        }
    }
}

/// Test 8. Invalid inputs give `MeshError::Invalid` naming the quantity (API contract of the module).
#[test]
fn invalid_inputs_are_reported() {
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(0.0, 1.0, 5)),
        "eps_alpha"
    );
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(-1.0, 1.0, 5)),
        "eps_alpha"
    );
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(f64::NAN, 1.0, 5)),
        "eps_alpha"
    );
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(f64::INFINITY, 1.0, 5)),
        "eps_alpha"
    );
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(1.5, -0.1, 5)),
        "eps_beta"
    );
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(1.5, f64::NAN, 5)),
        "eps_beta"
    );
    assert_eq!(
        name_of(StiffnessSeries::maatar_velex(1.5, 1.0, 0)),
        "harmonics"
    );
    assert_eq!(
        name_of(StiffnessSeries::herringbone(1.5, 1.0, 0, 0.5)),
        "harmonics"
    );
    assert_eq!(
        name_of(StiffnessSeries::herringbone(1.5, 1.0, 5, f64::NAN)),
        "stagger"
    );
    assert_eq!(
        name_of(StiffnessSeries::herringbone(0.0, 1.0, 5, 0.5)),
        "eps_alpha"
    );
    assert!(contact_length_exact(f64::NAN, 1.0, 0.3).is_nan());
    assert!(contact_length_exact(1.5, -1.0, 0.3).is_nan());
    assert!(contact_length_exact(1.5, 1.0, f64::INFINITY).is_nan());
    assert!(
        StiffnessSeries::maatar_velex(1.5, 1.0, 3)
            .unwrap()
            .relative_stiffness(f64::NAN)
            .is_nan()
    );

    let good = geometry(4e-3, 20.0, 25.0, 55e-3);
    assert_eq!(good.validate(), Ok(()));
    let mut g = good;
    g.normal_module = 0.0;
    assert_eq!(name_of(g.validate()), "normal_module");
    assert_eq!(name_of(g.contact_ratio_external(35, 28)), "normal_module");
    g.normal_module = -4e-3;
    assert_eq!(name_of(g.contact_ratio_internal(28, 91)), "normal_module");
    let mut g = good;
    g.normal_pressure_angle = 45f64.to_radians();
    assert_eq!(name_of(g.validate()), "normal_pressure_angle");
    g.normal_pressure_angle = 0.0;
    assert_eq!(name_of(g.validate()), "normal_pressure_angle");
    let mut g = good;
    g.helix_angle = -0.1;
    assert_eq!(name_of(g.validate()), "helix_angle");
    g.helix_angle = f64::NAN;
    assert_eq!(name_of(g.validate()), "helix_angle");
    let mut g = good;
    g.face_width = 0.0;
    assert_eq!(name_of(g.validate()), "face_width");

    // Undercut: z_min = 2 cos β / sin² α_t = 13.05 for α_n = 20°, β = 25°.
    assert_eq!(name_of(good.contact_ratio_external(5, 28)), "z1");
    assert_eq!(name_of(good.contact_ratio_external(28, 12)), "z2");
    assert_eq!(name_of(good.contact_ratio_external(0, 28)), "z1");
    assert_eq!(name_of(good.contact_ratio_internal(12, 91)), "z_p");
    assert!(good.contact_ratio_external(14, 14).is_ok());
    // Ring not larger than the planet, and a ring too small for its tip to clear its base circle.
    assert_eq!(name_of(good.contact_ratio_internal(28, 28)), "z_r");
    assert_eq!(name_of(good.contact_ratio_internal(14, 20)), "z_r");
    // Absurd but undercut-free geometry whose contact ratio comes out below 1: α_n = 29°, β = 44°,
    // 4 + 4 teeth (z_min = 3.9, tips not pointed) gives ε_α = 0.795.
    let absurd = geometry(1e-3, 29.0, 44.0, 10e-3);
    assert_eq!(
        name_of(absurd.contact_ratio_external(4, 4)),
        "epsilon_alpha"
    );

    let msg = MeshError::Invalid {
        name: "eps_alpha",
        value: -1.0,
        range: "(0, 1000]",
    }
    .to_string();
    assert_eq!(msg, "eps_alpha = -1 is outside the allowed range (0, 1000]");
}

/// Hand calculation (independent of the series code): the first harmonic equals the closed form
/// C_1 = 2 sin(πε_α) sin(πε_β)/(π²ε_αε_β) at phase π(ε_α+ε_β) (§5 amplitude–phase form), and the
/// brute-force length at the entry instant τ = 0 equals a sum worked out by hand, for the differential
/// sun–planet mesh (ε_α = 1.452, ε_β = 1.850).
#[test]
fn first_harmonic_and_entry_length_by_hand() {
    let s = StiffnessSeries::maatar_velex(1.452, 1.850, 3).unwrap();
    let c1 = 2.0 * (PI * 1.452).sin() * (PI * 1.85).sin() / (PI * PI * 1.452 * 1.85);
    let ph = PI * (1.452 + 1.85);
    assert!((s.a[0] - c1 * ph.cos()).abs() < 1e-14);
    assert!((s.b[0] - c1 * ph.sin()).abs() < 1e-14);
    // Lines at u = 0, 1, 2, 3 (u = τ − j); f(u) = |[0, 1.85] ∩ [u − 1.452, u]| / 1.85:
    // f(0) = 0, f(1) = 1/1.85, f(2) = (1.85 − 0.548)/1.85, f(3) = (1.85 − 1.548)/1.85; L/L̄ = Σf/ε_α.
    let by_hand = (1.0 + (1.85 - 0.548) + (1.85 - 1.548)) / 1.85 / 1.452;
    assert!((contact_length_exact(1.452, 1.85, 0.0) - by_hand).abs() < 1e-14);
}

/// Independent re-implementation in physical units: contact lines of the §11.1 differential meshes
/// clipped to the plane-of-action rectangle (length ε_α·p_bt along the line of action, face width B),
/// inclined at β_b, one transverse base pitch apart, moving one base pitch per mesh period. Line j at
/// time τ is x(z) = (τ − j)·p_bt − z·tan β_b for 0 ≤ z ≤ B, of length Δz/cos β_b inside the rectangle.
/// The sum divided by L̄ = ε_α B/cos β_b must equal `contact_length_exact(ε_α, ε_β, τ)`; this also ties
/// ε_β = B tan β_b/p_bt (§5) to the geometry.
#[test]
fn physical_plane_of_action_clipping() {
    let g = geometry(4e-3, 20.0, 25.0, 55e-3);
    let (pbt, bw, bb) = (
        g.transverse_base_pitch(),
        g.face_width,
        g.base_helix_angle(),
    );
    for eps_a in [
        g.contact_ratio_external(35, 28).unwrap(),
        g.contact_ratio_internal(28, 91).unwrap(),
    ] {
        let len_x = eps_a * pbt;
        let l_bar = eps_a * bw / bb.cos();
        for i in 0..500 {
            let tau = -2.0 + f64::from(i) * 0.01237;
            let mut total = 0.0;
            for j in -10i32..=10 {
                let x0 = (tau - f64::from(j)) * pbt;
                // 0 <= x0 - z tan(bb) <= len_x  <=>  (x0 - len_x)/tan <= z <= x0/tan
                let t = bb.tan();
                let z_lo = ((x0 - len_x) / t).max(0.0);
                let z_hi = (x0 / t).min(bw);
                if z_hi > z_lo {
                    total += (z_hi - z_lo) / bb.cos();
                }
            }
            let exact = contact_length_exact(eps_a, g.overlap_ratio(), tau);
            assert!((total / l_bar - exact).abs() < 1e-12, "tau={tau}");
        }
    }
}

/// A. Profile-shifted spur pair, the worked example of the KHK Gear Technical Reference
/// ("Calculation of profile shifted spur gears"): m = 3 mm, α = 20°, z = 12 / 24,
/// x = +0.6 / +0.36 gives inv α_w = 0.034316, α_w = 26.0886°, a = 56.4999 mm; with the
/// example's tip diameters 44.840 / 79.400 mm (its tips are shortened to keep the standard
/// clearance) the transverse contact ratio is 1.202.
#[test]
fn profile_shifted_pair_matches_the_khk_worked_example() {
    use edgt::model::mesh_stiffness::inverse_involute;
    let g = geometry(0.003, 20.0, 0.0, 0.02);
    let alpha_w = g.working_pressure_angle(0.6 + 0.36, 36.0);
    let inv = alpha_w.tan() - alpha_w;
    assert_printed(inv, 0.034316, 6, "inv alpha_w");
    assert_printed(alpha_w.to_degrees(), 26.0886, 4, "alpha_w [deg]");
    let pair = g.external_pair(12, 24, 0.6, 0.36).unwrap();
    assert_eq!(pair.pressure_angle, alpha_w);
    assert_printed(pair.centre_distance * 1e3, 56.4999, 4, "a [mm]");
    let eps = g.contact_ratio_from_tips(
        [0.04484 / 2.0, 0.0794 / 2.0],
        [g.base_radius(12), g.base_radius(24)],
        pair.centre_distance,
        alpha_w,
    );
    assert_printed(eps, 1.202, 3, "epsilon_alpha");
    // Without shift the working angle is α_t exactly and the pair is the standard one.
    let g = geometry(0.004, 20.0, 25.0, 0.055);
    assert_eq!(
        g.working_pressure_angle(0.0, 63.0),
        g.transverse_pressure_angle()
    );
    assert_eq!(
        g.external_pair(35, 28, 0.0, 0.0).unwrap().contact_ratio,
        g.contact_ratio_external(35, 28).unwrap()
    );
    // The inverse involute inverts the involute over the range of working angles.
    for deg in [5.0f64, 14.5, 20.0, 26.0886, 35.0, 50.0] {
        let a = deg.to_radians();
        assert!((inverse_involute(a.tan() - a) - a).abs() < 1e-14, "{deg}");
    }
}

/// ISO 6336-2 factors to the printed digits: the elasticity factor of steel on steel
/// (E = 206 000 N/mm², ν = 0.3) is Z_E = 189.8 √(N/mm²), and the zone factor of an unshifted
/// spur pair with α_n = 20° is Z_H = 2.495 (ISO 6336-2, the standard's tabulated values); the
/// contact-ratio factor of a helical pair with ε_β ≥ 1 is 1/√ε_α and Z_β = 1/√cos β (2019
/// edition).
#[test]
fn iso_6336_contact_stress_factors() {
    use edgt::model::stress::{
        STEEL_E, STEEL_NU, contact_ratio_factor, elasticity_factor, helix_factor, zone_factor,
    };
    let z_e = elasticity_factor(STEEL_E, STEEL_NU, STEEL_E, STEEL_NU) / 1e3; // √Pa → √(N/mm²)
    assert_printed(z_e, 189.8, 1, "Z_E");
    let a = 20f64.to_radians();
    assert_printed(zone_factor(0.0, a, a), 2.495, 3, "Z_H");
    assert_eq!(contact_ratio_factor(1.6, 1.2), (1.0 / 1.6f64).sqrt());
    // Spur: Z_ε = √((4 − ε_α)/3).
    assert!((contact_ratio_factor(1.6, 0.0) - (2.4f64 / 3.0).sqrt()).abs() < 1e-15);
    assert!(
        (helix_factor(25f64.to_radians()) - 1.0 / 25f64.to_radians().cos().sqrt()).abs() < 1e-15
    );
}

/// ISO 6336-3 method B root geometry against a construction from first principles: the root
/// fillet of the virtual spur gear generated by the basic rack (tip circle ρ_fP of the cutter
/// rolled on the pitch circle; the fillet point is where the contact normal passes through the
/// pitch point), the point where its tangent makes 30° with the tooth centreline found by
/// bisection, its curvature by finite differences; the load line normal to the involute
/// (tabulated numerically) at the outer point of single contact. Expected: the standard's
/// closed forms for s_Fn, ρ_F and h_Fe give the same points (to 1e-6), so Y_F and Y_S follow.
/// Trends of ISO 6336-3's Y_F charts: Y_F falls with more teeth and with positive shift.
#[test]
fn iso_6336_3_root_geometry_by_construction() {
    use edgt::model::stress::{ExternalGear, external_root};
    let cases = [
        // (z, x, β°, ε_α)
        (17.0, 0.0, 0.0, 1.55),
        (19.0, 0.5, 0.0, 1.54),
        (35.0, 0.2, 25.0, 1.60),
        (56.0, -0.2, 15.0, 1.70),
        // ε_αn = 2.26 ≥ 2: the load at the outer point of double contact.
        (40.0, 0.0, 25.0, 1.90),
    ];
    for (z, x, beta_deg, eps_alpha) in cases {
        let m = 4e-3;
        let an = 20f64.to_radians();
        let beta = f64::to_radians(beta_deg);
        let d = z * m / beta.cos();
        let g = ExternalGear {
            teeth: z,
            profile_shift: x,
            normal_module: m,
            normal_pressure_angle: an,
            helix_angle: beta,
            tip_diameter: d + 2.0 * (1.0 + x) * m,
            rack_dedendum: 1.25,
            rack_root_radius: 0.38,
            rack_protuberance: 0.0,
        };
        let iso = external_root(&g, eps_alpha);
        // The virtual spur gear and its load point, from their definitions: z_n = z/(cos²β_b
        // cos β) with tan β_b = tan β cos α_t; ε_αn = ε_α/cos²β_b; on the virtual pair's line of
        // action the tip contact point lies √(r_an² − r_bn²) from the base tangent point
        // (addendum unchanged), the outer point of single contact (ε_αn − 1) normal base
        // pitches π m cos α_n nearer the root, of double contact (ε_αn − 2) when ε_αn ≥ 2 (where
        // no single contact is left: the outer end of the two-pair zone at the tip).
        let alpha_t = (an.tan() / beta.cos()).atan();
        let beta_b = (beta.tan() * alpha_t.cos()).atan();
        let zn = z / (beta_b.cos().powi(2) * beta.cos());
        assert!(
            (iso.virtual_teeth / zn - 1.0).abs() < 1e-12,
            "z_n {}",
            iso.virtual_teeth
        );
        let r = zn * m / 2.0;
        let eps_an = eps_alpha / beta_b.cos().powi(2);
        let pairs = if eps_an >= 2.0 { 2.0 } else { 1.0 };
        let (rbn, ran) = (r * an.cos(), r + (1.0 + x) * m);
        let roll = (ran * ran - rbn * rbn).sqrt() - (eps_an - pairs) * PI * m * an.cos();
        let re = (roll * roll + rbn * rbn).sqrt();
        assert!(
            (iso.load_diameter / (2.0 * re) - 1.0).abs() < 1e-12,
            "d_en {}",
            iso.load_diameter
        );
        let rho = 0.38 * m;
        // Cutter tip-circle centre at φ = 0 (tool tooth centred on the space at π m/2).
        let xc = PI * m / 4.0 + (1.25 * m - rho) * an.tan() + rho / an.cos();
        let yc = r + x * m - 1.25 * m + rho;
        let fillet = |phi: f64| -> [f64; 2] {
            // World frame: the rack moved by −r φ; the pitch point is (0, r).
            let c = [xc - r * phi, yc];
            let (ux, uy) = (0.0 - c[0], r - c[1]);
            let n = ux.hypot(uy);
            let p = [c[0] - rho * ux / n, c[1] - rho * uy / n];
            // Into the gear frame (rotated by −φ).
            let (s, co) = phi.sin_cos();
            [p[0] * co + p[1] * s, -p[0] * s + p[1] * co]
        };
        let tangent = |phi: f64| {
            let h = 1e-7;
            let (a, b) = (fillet(phi + h), fillet(phi - h));
            [(a[0] - b[0]) / (2.0 * h), (a[1] - b[1]) / (2.0 * h)]
        };
        // Angle of the tangent to the centreline (the y axis), in degrees.
        let angle = |phi: f64| {
            let t = tangent(phi);
            t[0].abs().atan2(t[1].abs()).to_degrees()
        };
        // Scan for the branch where the angle passes 30° on the right fillet of this tooth (between
        // its centreline and the space's, polar angle 0 .. π/z_n: the rest of the parallel curve
        // belongs to the cutter's other corner), then bisect.
        let on_this_fillet = |phi: f64| {
            let p = fillet(phi);
            let polar = p[0].atan2(p[1]);
            polar > 0.0 && polar < PI / zn
        };
        let mut bracket = None;
        let mut prev = (-0.5, angle(-0.5));
        for k in 1..10_000 {
            let phi = -0.5 + k as f64 * 1e-4;
            let a = angle(phi);
            if (prev.1 - 30.0) * (a - 30.0) <= 0.0 && on_this_fillet(phi) && on_this_fillet(prev.0)
            {
                bracket = Some((prev.0, phi));
                break;
            }
            prev = (phi, a);
        }
        let (mut lo, mut hi) = bracket.expect("a 30° tangent on the fillet");
        let side = (angle(lo) - 30.0).signum();
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if (angle(mid) - 30.0).signum() == side {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let phi = 0.5 * (lo + hi);
        let p = fillet(phi);
        let s_fn = 2.0 * p[0];
        // Curvature radius |P'|³ / |P' × P''|.
        let h = 1e-5;
        let (a, b, c) = (fillet(phi - h), p, fillet(phi + h));
        let d1 = [(c[0] - a[0]) / (2.0 * h), (c[1] - a[1]) / (2.0 * h)];
        let d2 = [
            (c[0] - 2.0 * b[0] + a[0]) / (h * h),
            (c[1] - 2.0 * b[1] + a[1]) / (h * h),
        ];
        let rho_f = d1[0].hypot(d1[1]).powi(3) / (d1[0] * d2[1] - d1[1] * d2[0]).abs();
        // Load line: normal to the involute of the right flank at the load diameter.
        let rb = r * an.cos();
        let flank = |radius: f64| {
            let ar = (rb / radius).acos();
            let psi = (PI / 2.0 + 2.0 * x * an.tan()) / zn + (an.tan() - an) - (ar.tan() - ar);
            [radius * psi.sin(), radius * psi.cos()]
        };
        let e = flank(re);
        let (u, v) = (flank(re + 1e-9), flank(re - 1e-9));
        let t = [u[0] - v[0], u[1] - v[1]];
        // The normal (−t_y, t_x) or its opposite, crossing x = 0.
        let y_cross = e[1] + (0.0 - e[0]) * (-t[0] / t[1]);
        let h_fe = y_cross - p[1];
        let close = |a: f64, b: f64, what: &str| {
            assert!(
                (a / b - 1.0).abs() < 1e-6,
                "z = {z}, x = {x}, β = {beta_deg}°: {what} ISO {a:e}, construction {b:e}"
            );
        };
        close(iso.root_chord, s_fn, "s_Fn");
        close(iso.fillet_radius, rho_f, "ρ_F");
        close(iso.bending_arm, h_fe, "h_Fe");
        // Y_F and Y_S from the constructed dimensions (the standard's definitions).
        let alpha_fen = (-t[0] / t[1]).atan();
        close(iso.load_angle, alpha_fen, "α_Fen");
        let y_f = 6.0 * h_fe / m * alpha_fen.cos() / ((s_fn / m).powi(2) * an.cos());
        close(iso.shape_factor, y_f, "Y_F (without f_ε)");
        let l = s_fn / h_fe;
        let y_s = (1.2 + 0.13 * l) * (s_fn / (2.0 * rho_f)).powf(1.0 / (1.21 + 2.3 / l));
        close(iso.stress_correction, y_s, "Y_S");
    }
    // Chart trends: more teeth and a positive shift lower Y_F.
    let y_f = |z: f64, x: f64| {
        let m = 4e-3;
        external_root(
            &ExternalGear {
                teeth: z,
                profile_shift: x,
                normal_module: m,
                normal_pressure_angle: 20f64.to_radians(),
                helix_angle: 0.0,
                tip_diameter: z * m + 2.0 * (1.0 + x) * m,
                rack_dedendum: 1.25,
                rack_root_radius: 0.38,
                rack_protuberance: 0.0,
            },
            1.6,
        )
        .shape_factor
    };
    assert!(y_f(17.0, 0.0) > y_f(40.0, 0.0) && y_f(40.0, 0.0) > y_f(100.0, 0.0));
    assert!(y_f(20.0, 0.5) < y_f(20.0, 0.0));
}

// =====================================================================================================
// B. Values derived in docs/model.md §11.1 (proposed gear set, not published data)
// =====================================================================================================

/// Test 5 (§11.1; values derived in docs/model.md, not published): α_n = 20°, β = 25° give
/// α_t = 21.880°, β_b = 23.399°; the differential and encased stages' radii, contact and overlap
/// ratios as printed in the §11.1 table (mm to 2 decimals, ratios to 3, m_t to 4).
#[test]
fn section_11_1_geometry() {
    let diff = geometry(4e-3, 20.0, 25.0, 55e-3);
    assert_printed(
        diff.transverse_pressure_angle().to_degrees(),
        21.880,
        3,
        "alpha_t",
    );
    assert_printed(diff.base_helix_angle().to_degrees(), 23.399, 3, "beta_b");
    assert_printed(diff.transverse_module() * 1e3, 4.4135, 4, "m_t diff");
    let mm = |x: f64| x * 1e3;
    for (z, r, rb) in [(35, 77.24, 71.67), (28, 61.79, 57.34), (91, 200.81, 186.35)] {
        assert_printed(mm(diff.pitch_radius(z)), r, 2, "diff pitch radius");
        assert_printed(mm(diff.base_radius(z)), rb, 2, "diff base radius");
    }
    assert_printed(
        mm(diff.pitch_radius(35) + diff.pitch_radius(28)),
        139.03,
        2,
        "r_c diff",
    );
    assert_printed(
        diff.contact_ratio_external(35, 28).unwrap(),
        1.452,
        3,
        "eps_a s-p diff",
    );
    assert_printed(
        diff.contact_ratio_internal(28, 91).unwrap(),
        1.612,
        3,
        "eps_a r-p diff",
    );
    assert_printed(diff.overlap_ratio(), 1.850, 3, "eps_b diff");

    let enc = geometry(5e-3, 20.0, 25.0, 65e-3);
    assert_printed(enc.transverse_module() * 1e3, 5.5169, 4, "m_t enc");
    for (z, r, rb) in [
        (44, 121.37, 112.63),
        (31, 85.51, 79.35),
        (106, 292.40, 271.33),
    ] {
        assert_printed(mm(enc.pitch_radius(z)), r, 2, "enc pitch radius");
        assert_printed(mm(enc.base_radius(z)), rb, 2, "enc base radius");
    }
    assert_printed(
        mm(enc.pitch_radius(44) + enc.pitch_radius(31)),
        206.88,
        2,
        "r_c enc",
    );
    assert_printed(
        enc.contact_ratio_external(44, 31).unwrap(),
        1.477,
        3,
        "eps_a s-p enc",
    );
    assert_printed(
        enc.contact_ratio_internal(31, 106).unwrap(),
        1.611,
        3,
        "eps_a r-p enc",
    );
    assert_printed(enc.overlap_ratio(), 1.749, 3, "eps_b enc");

    // Internal consistency of §5: ε_β = B tan β_b / p_bt.
    for g in [diff, enc] {
        let alt = g.face_width * g.base_helix_angle().tan() / g.transverse_base_pitch();
        assert!((alt - g.overlap_ratio()).abs() < 1e-12);
    }
}

/// Test 6 (§11.1 mesh-phasing row; derived in docs/model.md from [PL04], not published):
/// differential Z_s = 35, Z_r = 91, N = 3, sun CCW relative to the carrier → γ = 0, 2/3, 1/3 on both
/// meshes; encased Z_s = 44, Z_r = 106, M = 5, sun s2 clockwise → γ = 0, 0.2, 0.4, 0.6, 0.8.
#[test]
fn section_11_1_mesh_phases() {
    let d = mesh_phases(35, 91, 3, true);
    let expect = [0.0, 2.0 / 3.0, 1.0 / 3.0];
    assert_eq!(d.len(), 3);
    for (&(gs, gr), &e) in d.iter().zip(&expect) {
        assert!(
            (gs - e).abs() < 1e-12 && (gr - e).abs() < 1e-12,
            "{gs} {gr} {e}"
        );
    }
    let e = mesh_phases(44, 106, 5, false);
    assert_eq!(e.len(), 5);
    for (j, &(gs, gr)) in e.iter().enumerate() {
        let x = 0.2 * j as f64;
        assert!(
            (gs - x).abs() < 1e-12 && (gr - x).abs() < 1e-12,
            "{gs} {gr} {x}"
        );
    }
}

// =====================================================================================================
// C. Regression checks (error levels measured with this implementation, 20 000-point grid + kinks)
// =====================================================================================================

/// Measured: S = 200 max relative error 1.23e-4 for (1.62, 1.37) (docs/model.md §5 reports 1.3e-4, which
/// this reproduces) and 8.2e-5 … 9.8e-5 for the §11.1 pairs; S = 5 RMS error 8.0e-4 … 1.7e-3 and max
/// relative error 2.9e-3 … 7.3e-3. Tolerances are the measured values with a 1.5× margin.
#[test]
fn regression_measured_error_levels() {
    let e = series_error(1.62, 1.37, 200);
    assert!(e.max_rel < 1.3e-4 * 1.5, "{}", e.max_rel);
    for &(ea, eb) in &CASES[1..] {
        let e = series_error(ea, eb, 200);
        assert!(e.max_rel < 1.0e-4 * 1.5, "({ea},{eb}) {}", e.max_rel);
    }
    for &(ea, eb) in &CASES {
        let e = series_error(ea, eb, 5);
        assert!(e.rms < 1.7e-3 * 1.5, "({ea},{eb}) rms {}", e.rms);
        assert!(e.max_rel < 7.3e-3 * 1.5, "({ea},{eb}) max {}", e.max_rel);
    }
}

/// Snapshot of values computed with this implementation (no external source): the first three
/// coefficients of the differential sun–planet series, a staggered herringbone series, the exact length
/// at three instants, and the §11.1 differential contact ratios to full precision.
#[test]
fn regression_snapshot() {
    let close = |x: f64, y: f64| (x - y).abs() < 1e-12;
    let s = StiffnessSeries::maatar_velex(1.452, 1.850, 3).unwrap();
    let a = [
        -0.019729674934158847,
        0.0014545730620117,
        -0.007123705989920128,
    ];
    let b = [
        -0.027517511002192366,
        -0.004292416609727272,
        0.0021670638323619475,
    ];
    for k in 0..3 {
        assert!(close(s.a[k], a[k]) && close(s.b[k], b[k]), "k={k}");
    }
    assert!(close(s.relative_stiffness(0.25), 0.968860852103434));
    let h = StiffnessSeries::herringbone(1.612, 1.850, 2, 0.25).unwrap();
    assert!(close(h.a[0], 0.012651952173768785) && close(h.b[0], -0.01610088024433743));
    assert!(h.a[1].abs() < 1e-15 && h.b[1].abs() < 1e-15);
    assert!(close(
        contact_length_exact(1.612, 1.85, 0.0),
        0.980484206290658
    ));
    assert!(close(
        contact_length_exact(1.612, 1.85, 0.5),
        0.993226477097445
    ));
    let g = geometry(4e-3, 20.0, 25.0, 55e-3);
    assert!(close(
        g.contact_ratio_external(35, 28).unwrap(),
        1.452459102018368
    ));
    assert!(close(
        g.contact_ratio_internal(28, 91).unwrap(),
        1.612124294573822
    ));
    assert!(close(g.overlap_ratio(), 1.84969909841576));
}
