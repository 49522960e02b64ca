//! Harmonic-balance steady state (src/solve/harmonic/, docs/model.md §9, decisions 6 and 10).
//!
//! `mod independent`: checks against results obtained without the solver (closed-form frequency
//! response by a dense complex solve, the torque balance of the suns, the static solution of
//! `model::statics`, the time-domain equations evaluated from the matrices and mesh formulas).
//! `mod structure`: convergence, consistency between paths and outputs, and regression values.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use crate::common;
use common::rel;

use edgt::model::assembly::{MeshKind, StageId};
use edgt::model::{
    Gearbox, ModelConfig, OperatingPoint, PlanetSupport, System, assemble, params, statics,
};
use edgt::solve::harmonic::{
    self, BlockSolver, HarmonicError, HarmonicOrders, SolverOptions, SteadyState,
};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

type C = Complex64;

fn gearbox(overrides: &[&str]) -> Gearbox {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Gearbox::from_toml_str(params::REFERENCE_TOML, &o).expect("valid overrides")
}

fn system(gb: &Gearbox, support: PlanetSupport, rpm: f64) -> System {
    let config = ModelConfig {
        planet_support: support,
        ..ModelConfig::default()
    };
    let op = OperatingPoint::from_power(gb, rpm, 1.0e6);
    assemble(gb, &config, &op).expect("reference gearbox assembles")
}

fn reference(support: PlanetSupport, rpm: f64) -> System {
    system(&Gearbox::reference(), support, rpm)
}

/// Constant mesh stiffness (all Fourier coefficients of k/k0 set to zero).
fn without_fluctuation(mut sys: System) -> System {
    for m in &mut sys.meshes {
        m.series.a.iter_mut().for_each(|v| *v = 0.0);
        m.series.b.iter_mut().for_each(|v| *v = 0.0);
    }
    sys
}

/// Deterministic pseudo-random numbers in [0, 1) (no dev-dependencies).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Time-domain residual M q'' + (C+G) q' + K(t) q − F − F_e(t) at time t, built from the
/// matrices and the mesh formulas of `System::conventions()` (not from the solver).
fn time_residual(
    sys: &System,
    q: &DVector<f64>,
    v: &DVector<f64>,
    a: &DVector<f64>,
    t: f64,
) -> DVector<f64> {
    let mut r =
        &sys.mass * a + (&sys.damping + &sys.gyroscopic) * v + &sys.stiffness * q - &sys.force;
    for m in &sys.meshes {
        let phi = 2.0 * PI * (m.frequency_hz * t - m.phase);
        let d: f64 = (0..m.series.a.len())
            .map(|s| {
                let sf = (s + 1) as f64;
                m.series.a[s] * (sf * phi).cos() + m.series.b[s] * (sf * phi).sin()
            })
            .sum();
        let k = m.k0 * (1.0 + d);
        let e = m.error_amplitude * (phi + m.error_phase).sin();
        let ed = m.error_amplitude * 2.0 * PI * m.frequency_hz * (phi + m.error_phase).cos();
        // Time-varying part of K(t) q (K̄ holds k0) and the error excitation −F_e.
        let coef = m.k0 * d * m.w.dot(q) + k * e + m.damping * ed;
        r += &m.w * coef;
    }
    r
}

mod independent {
    use super::*;

    /// Closed form (docs/model.md §6, §9 with κ_s = 0): with constant stiffness the only excitation is
    /// the first error harmonic of each stage, F_e = −Σ_j w_j (k0_j + iω c_j) ê_j e^{iωt} + c.c.,
    /// ê_j = E_j/(2i)·e^{i(φ0 − 2πγ_j)}, and the response is that of the mean system at ±ω1 and
    /// ±ω2 alone: X = [K̄ + iω(C+G) − ω²M]⁻¹ F̂, solved here with nalgebra's dense complex LU of the
    /// full 43 × 43 matrix (an independent path: no modal form, no GMRES, no reduction). The mesh
    /// force coefficient is cosβ_b·(k0 + iωc)(w_jᵀX + ê_j) (the ê_j only for the mesh's own
    /// stage). Every other coefficient of the 2-D spectrum, combination tones included, is zero.
    /// The mean (0,0) is the static solution of `model::statics`.
    #[test]
    fn constant_stiffness_matches_dense_frequency_response() {
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            for rpm in [500.0, 3000.0] {
                let sys = without_fluctuation(reference(support, rpm));
                let ss = harmonic::solve(&sys, HarmonicOrders::default()).unwrap();
                let stat = statics::solve(&sys).unwrap();
                let n = sys.dof();
                let mut worst: f64 = 0.0;
                for (stage, p, q) in [(StageId::Differential, 1, 0), (StageId::Encased, 0, 1)] {
                    let f_hz = sys
                        .meshes
                        .iter()
                        .find(|m| m.stage == stage)
                        .unwrap()
                        .frequency_hz;
                    let w = 2.0 * PI * f_hz;
                    let err = |m: &edgt::model::Mesh| {
                        C::from_polar(m.error_amplitude, m.error_phase - 2.0 * PI * m.phase)
                            / C::new(0.0, 2.0)
                    };
                    let mut rhs = DVector::from_element(n, C::new(0.0, 0.0));
                    for m in sys.meshes.iter().filter(|m| m.stage == stage) {
                        let c = -(C::new(m.k0, w * m.damping)) * err(m);
                        for i in 0..n {
                            rhs[i] += c * m.w[i];
                        }
                    }
                    let d = DMatrix::from_fn(n, n, |i, j| {
                        C::new(
                            sys.stiffness[(i, j)] - w * w * sys.mass[(i, j)],
                            w * (sys.damping[(i, j)] + sys.gyroscopic[(i, j)]),
                        )
                    });
                    let x = d.lu().solve(&rhs).expect("regular at ω ≠ 0");
                    let amp_scale = sys
                        .meshes
                        .iter()
                        .map(|m| m.k0 * m.error_amplitude)
                        .fold(0.0, f64::max);
                    for (j, m) in sys.meshes.iter().enumerate() {
                        let wx: C = (0..n).map(|i| x[i] * m.w[i]).sum();
                        let u = if m.stage == stage { wx + err(m) } else { wx };
                        let expected = C::new(m.k0, w * m.damping) * u * m.cos_base_helix;
                        let got = ss.mesh_force_spectrum(j).get(p, q);
                        let got_neg = ss.mesh_force_spectrum(j).get(-p, -q);
                        let e1 = (got - expected).norm() / amp_scale;
                        let e2 = (got_neg - expected.conj()).norm() / amp_scale;
                        worst = worst.max(e1).max(e2);
                        assert!(
                            e1 < 1e-9 && e2 < 1e-9,
                            "{support:?} {rpm} {} ({p},{q}): {got} vs {expected}",
                            m.name
                        );
                    }
                }
                let stats = ss.mesh_stats(&sys);
                for (j, m) in sys.meshes.iter().enumerate() {
                    let sp = ss.mesh_force_spectrum(j);
                    // Mean = static mesh force.
                    assert!(
                        rel(stats[j].mean, stat.meshes[j].force) < 1e-9,
                        "{}",
                        m.name
                    );
                    // Nothing else in the spectrum (combination tones vanish without fluctuation).
                    let mut other: f64 = 0.0;
                    for p in -(sp.p_max() as i32)..=sp.p_max() as i32 {
                        for q in -(sp.q_max() as i32)..=sp.q_max() as i32 {
                            if (p, q) != (0, 0) && p.abs() + q.abs() != 1 {
                                other = other.max(sp.get(p, q).norm());
                            }
                        }
                    }
                    assert!(
                        other < 1e-9 * m.k0 * m.error_amplitude,
                        "{}: {other}",
                        m.name
                    );
                    // Closed-form RMS: 2(|F̂_10|² + |F̂_01|²).
                    let rms = (2.0 * (sp.get(1, 0).norm_sqr() + sp.get(0, 1).norm_sqr())).sqrt();
                    assert!(rel(stats[j].rms_dynamic, rms) < 1e-9);
                }
                eprintln!(
                    "constant stiffness {support:?} {rpm} r/min: max error {worst:.2e} of k0·E"
                );
            }
        }
    }

    /// docs/model.md §13 item 8: the period mean of Σ_i F_sp,i (transverse) equals T_s1/r_bs1 for any
    /// error amplitude. Reason: the sun angle θ_s1 has no stiffness or damping other than its
    /// meshes (its support acts on translations only), so its equation reads
    /// I θ'' + Σ_i r_bs1·F_sp,i(t) = T_s1; the mean of I θ'' over a (quasi-)period is zero, hence
    /// r_bs1·mean(Σ F_sp,i) = T_s1 exactly — in the harmonic balance this is the θ_s1 row of the
    /// (0,0) block, which holds to the solver tolerance whatever the truncation. The same holds
    /// per planet (θ_p: mean F_sp = mean F_rp), for the chain r1–g1–f1–s2 (only couplings act on
    /// the floating members) and so for the encased sun: Σ_j mean F_sm,j = T_s2/r_bs2 with
    /// T_s2 = u1·T_s1.
    #[test]
    fn sun_torque_balance_in_the_mean() {
        for e in ["1.0e-6", "1.0e-5"] {
            let gb = gearbox(&[
                &format!("differential.error_amplitude = {e}"),
                &format!("encased.error_amplitude = {e}"),
            ]);
            for rpm in [500.0, 3000.0, 6000.0] {
                let sys = system(&gb, PlanetSupport::Journal, rpm);
                let ss = harmonic::solve(&sys, HarmonicOrders::default()).unwrap();
                let stats = ss.mesh_stats(&sys);
                let t1 = sys.operating_point.input_torque;
                let sum = |stage, kind| -> f64 {
                    stats
                        .iter()
                        .filter(|s| s.stage == stage && s.kind == kind)
                        .map(|s| s.mean)
                        .sum()
                };
                let rbs1 = sys.geometry[0].sun_base_radius;
                let rbs2 = sys.geometry[1].sun_base_radius;
                let checks = [
                    (sum(StageId::Differential, MeshKind::External), t1 / rbs1),
                    (sum(StageId::Differential, MeshKind::Internal), t1 / rbs1),
                    (
                        sum(StageId::Encased, MeshKind::External),
                        sys.ratios.u1 * t1 / rbs2,
                    ),
                ];
                let mut worst: f64 = 0.0;
                for (got, expected) in checks {
                    worst = worst.max(rel(got, expected));
                    assert!(
                        rel(got, expected) < 1e-6,
                        "E = {e}, {rpm} r/min: {got} vs {expected}"
                    );
                }
                eprintln!(
                    "sun torque balance, E = {e} m, {rpm} r/min: max relative error {worst:.1e}"
                );
                // The fluctuation is real (the check is not trivially static).
                assert!(stats.iter().all(|s| s.rms_dynamic > 1e-3 * s.static_force));
            }
        }
    }

    /// model::statics (docs/model.md §8): without stiffness fluctuation and without errors the steady
    /// state is the static solution — every mesh force equals the static one, there is no
    /// fluctuation, and q(t) = q_static.
    #[test]
    fn no_fluctuation_no_error_gives_the_static_solution() {
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            let mut sys = without_fluctuation(reference(support, 3000.0));
            for m in &mut sys.meshes {
                m.error_amplitude = 0.0;
            }
            let stat = statics::solve(&sys).unwrap();
            let ss = harmonic::solve(&sys, HarmonicOrders::default()).unwrap();
            let mut worst: f64 = 0.0;
            for (j, s) in ss.mesh_stats(&sys).iter().enumerate() {
                let f = stat.meshes[j].force;
                worst = worst
                    .max(rel(s.mean, f))
                    .max(rel(s.max, f))
                    .max(rel(s.min, f));
                assert!(rel(s.mean, f) < 1e-9, "{}: {} vs {f}", s.name, s.mean);
                assert!(rel(s.max, f) < 1e-9 && rel(s.min, f) < 1e-9);
                assert!(s.rms_dynamic < 1e-9 * f);
                assert!(rel(ss.mesh_force(&sys, j, 0.0123), f) < 1e-9);
            }
            let q = ss.displacement(0.37);
            assert!((&q - &stat.q).norm() < 1e-9 * stat.q.norm());
            eprintln!(
                "static limit {support:?}: mesh forces within {worst:.1e}, q within {:.1e} (relative)",
                (&q - &stat.q).norm() / stat.q.norm()
            );
        }
    }

    /// The time-domain equations (System::conventions) evaluated at random times from the
    /// returned series with the matrices and mesh formulas directly (`time_residual` above):
    /// the harmonic balance leaves only the harmonics beyond the box (orders P+1..P+S of
    /// K(t)·q), so the residual is small against the dynamic force scale k0·E and shrinks with
    /// the orders.
    #[test]
    fn time_domain_residual_is_small() {
        let sys = reference(PlanetSupport::Journal, 3000.0);
        let scale = sys
            .meshes
            .iter()
            .map(|m| m.k0 * m.error_amplitude * m.w.norm())
            .fold(0.0, f64::max);
        let mut rng = Lcg(7);
        let times: Vec<f64> = (0..8).map(|_| rng.next() * 0.5).collect();
        let mut worst = Vec::new();
        for o in [4, 8] {
            let ss = harmonic::solve(&sys, HarmonicOrders { p: o, q: o }).unwrap();
            let mut w: f64 = 0.0;
            for &t in &times {
                let r = time_residual(
                    &sys,
                    &ss.displacement(t),
                    &ss.velocity(t),
                    &ss.acceleration(t),
                    t,
                );
                w = w.max(r.norm() / scale);
            }
            eprintln!("time-domain residual, P = Q = {o}: {w:.2e} of k0·E·|w|");
            worst.push(w);
        }
        assert!(worst[1] < 1e-4, "{worst:?}");
        assert!(worst[1] < worst[0]);

        // Velocity and acceleration are the derivatives of the displacement (central differences).
        let ss = harmonic::solve(&sys, HarmonicOrders::default()).unwrap();
        let (t, h) = (0.0123, 1e-7);
        let fd_v = (ss.displacement(t + h) - ss.displacement(t - h)) / (2.0 * h);
        let v = ss.velocity(t);
        assert!((&fd_v - &v).norm() < 1e-4 * v.norm());
    }

    /// The harmonic-balance equations themselves: the residual of the time-domain equations
    /// (built from the matrices and mesh formulas on the 2-torus, q from the coefficients X_pq) has
    /// no component inside the retained box. Its in-box Fourier coefficients are taken by a
    /// direct DFT on a 24 × 24 torus grid (no aliasing: residual orders ≤ P+S = 9 < 24 − P).
    #[test]
    fn residual_has_no_in_box_harmonics() {
        let sys = reference(PlanetSupport::Journal, 3000.0);
        let (pm, qm) = (4i32, 4i32);
        let ss = harmonic::solve(&sys, HarmonicOrders { p: 4, q: 4 }).unwrap();
        let n = sys.dof();
        let om = ss.omega();
        let ng = 24;
        let mut coeffs = Vec::new();
        for p in -pm..=pm {
            for q in -qm..=qm {
                coeffs.push((p, q, ss.coefficient(p, q).unwrap()));
            }
        }
        let mut acc: Vec<DVector<C>> =
            vec![DVector::from_element(n, C::new(0.0, 0.0)); coeffs.len()];
        for a in 0..ng {
            for b in 0..ng {
                let (t1, t2) = (
                    2.0 * PI * a as f64 / ng as f64,
                    2.0 * PI * b as f64 / ng as f64,
                );
                let mut q = DVector::zeros(n);
                let mut v = DVector::zeros(n);
                let mut ac = DVector::zeros(n);
                for (p, qq, x) in &coeffs {
                    let e = C::from_polar(1.0, *p as f64 * t1 + *qq as f64 * t2);
                    let w = *p as f64 * om[0] + *qq as f64 * om[1];
                    for i in 0..n {
                        let z = x[i] * e;
                        q[i] += z.re;
                        v[i] += (z * C::new(0.0, w)).re;
                        ac[i] -= w * w * z.re;
                    }
                }
                // Torus version of time_residual: mesh angles φ_j = θ_stage − 2πγ_j.
                let mut r =
                    &sys.mass * &ac + (&sys.damping + &sys.gyroscopic) * &v + &sys.stiffness * &q
                        - &sys.force;
                for m in &sys.meshes {
                    let th = if m.stage == StageId::Differential {
                        t1
                    } else {
                        t2
                    };
                    let phi = th - 2.0 * PI * m.phase;
                    let d = m.relative_stiffness(phi) - 1.0;
                    let (e, ed) = m.error(phi, 2.0 * PI * m.frequency_hz);
                    r += &m.w * (m.k0 * d * m.w.dot(&q) + m.k0 * (1.0 + d) * e + m.damping * ed);
                }
                for (k, (p, qq, _)) in coeffs.iter().enumerate() {
                    let e =
                        C::from_polar(1.0 / (ng * ng) as f64, -(*p as f64 * t1 + *qq as f64 * t2));
                    for i in 0..n {
                        acc[k][i] += e * r[i];
                    }
                }
            }
        }
        let fscale = sys.force.norm();
        let worst = acc.iter().map(|c| c.norm()).fold(0.0, f64::max) / fscale;
        eprintln!("in-box residual harmonics: {worst:.2e} of |F|");
        assert!(worst < 1e-10, "{worst}");
    }

    /// Decision 10 and the API: orders below 1 (or above the documented limit) are refused.
    #[test]
    fn invalid_orders_are_refused() {
        let sys = reference(PlanetSupport::Journal, 3000.0);
        for (p, q) in [(0, 8), (8, 0), (0, 0), (harmonic::MAX_ORDER + 1, 8)] {
            match harmonic::solve(&sys, HarmonicOrders { p, q }) {
                Err(e @ HarmonicError::Orders { .. }) => {
                    let msg = e.to_string();
                    assert!(msg.contains("orders"), "{msg}");
                }
                other => panic!("({p}, {q}): {:?}", other.map(|s| s.iterations())),
            }
        }
        let bad = SolverOptions {
            tolerance: 0.0,
            ..SolverOptions::default()
        };
        assert!(matches!(
            harmonic::solve_with(&sys, HarmonicOrders::default(), &bad),
            Err(HarmonicError::Tolerance { .. })
        ));
    }

    /// Mirror symmetry (as the time integration's `drivetrain::astern_is_the_mirror_image_of_ahead`):
    /// reflecting the plane turns the train the other way and loads the coast flank of every
    /// symmetric tooth, so the astern steady state's mesh forces are minus the ahead ones of the
    /// mirrored planet: mean and extremes negated and swapped, RMS values equal. The astern
    /// solve carries the backlash as a constant error (−gap) and the mirrored phases; the
    /// ahead solve has neither, so the two share no input but the gearbox.
    #[test]
    fn astern_steady_state_is_the_mirror_image_of_ahead() {
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            for rpm in [500.0, 3000.0, 6000.0] {
                let gb = Gearbox::reference();
                let config = ModelConfig {
                    planet_support: support,
                    ..ModelConfig::default()
                };
                let stats = |rpm: f64| {
                    let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
                    let sys = assemble(&gb, &config, &op).unwrap();
                    harmonic::solve(&sys, HarmonicOrders::default())
                        .unwrap()
                        .mesh_stats(&sys)
                };
                let (ahead, astern) = (stats(rpm), stats(-rpm));
                for (j, a) in ahead.iter().enumerate() {
                    let b = &astern[common::mirror_mesh(&gb, j)];
                    let scale = a.mean.abs();
                    for (x, y, what) in [
                        (a.mean, -b.mean, "mean"),
                        (a.max, -b.min, "max"),
                        (a.min, -b.max, "min"),
                        (a.rms, b.rms, "rms"),
                        (a.rms_dynamic, b.rms_dynamic, "dynamic rms"),
                    ] {
                        assert!(
                            (x - y).abs() <= 1e-8 * scale,
                            "{support:?} {rpm} r/min {}: {what} ahead {x}, mirrored astern {y}",
                            a.name
                        );
                    }
                }
            }
        }
    }
}

mod structure {
    use super::*;

    fn solve(sys: &System, o: usize) -> SteadyState {
        harmonic::solve(sys, HarmonicOrders { p: o, q: o }).unwrap()
    }

    /// Decision 10: 8 against 10 orders agree in dynamic RMS (the notes quote ≤ 1e-4); required
    /// here within 0.5 %, the measured value is printed.
    #[test]
    fn orders_8_and_10_agree() {
        for rpm in [500.0, 3000.0, 6000.0] {
            let sys = reference(PlanetSupport::Journal, rpm);
            let a = solve(&sys, 8).mesh_stats(&sys);
            let b = solve(&sys, 10).mesh_stats(&sys);
            let worst = a
                .iter()
                .zip(&b)
                .map(|(x, y)| rel(x.rms_dynamic, y.rms_dynamic))
                .fold(0.0, f64::max);
            eprintln!(
                "{rpm} r/min: P = Q = 8 vs 10, max relative change in dynamic RMS {worst:.2e}"
            );
            assert!(worst < 5e-3, "{rpm}: {worst}");
        }
    }

    /// Reported residual, iteration count and the path used; modal and direct block inverses give
    /// the same steady state (two different computations of D_pq⁻¹).
    #[test]
    fn modal_and_direct_paths_agree() {
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            let sys = reference(support, 3000.0);
            let o = HarmonicOrders::default();
            let m = harmonic::solve(&sys, o).unwrap();
            let d = harmonic::solve_with(
                &sys,
                o,
                &SolverOptions {
                    block_solver: BlockSolver::Direct,
                    ..SolverOptions::default()
                },
            )
            .unwrap();
            assert_eq!(m.block_solver(), BlockSolver::Modal);
            assert_eq!(d.block_solver(), BlockSolver::Direct);
            for s in [&m, &d] {
                assert!(s.residual() <= 1e-10, "{}", s.residual());
                assert!(s.iterations() > 0 && s.iterations() < 100);
            }
            let mut worst: f64 = 0.0;
            for (x, y) in m.mesh_stats(&sys).iter().zip(d.mesh_stats(&sys).iter()) {
                worst = worst.max(rel(x.rms_dynamic, y.rms_dynamic));
                assert!(rel(x.rms_dynamic, y.rms_dynamic) < 1e-8, "{}", x.name);
                assert!(rel(x.mean, y.mean) < 1e-10);
                assert!((x.max - y.max).abs() < 1e-8 * x.mean);
            }
            eprintln!(
                "{support:?}: modal vs direct dynamic RMS within {worst:.1e}; residuals {:.1e} / {:.1e}, iterations {} / {}",
                m.residual(),
                d.residual(),
                m.iterations(),
                d.iterations()
            );
            let (qm, qd) = (m.displacement(0.01), d.displacement(0.01));
            assert!((&qm - &qd).norm() < 1e-8 * qd.norm());
        }
    }

    /// With gyroscopic terms K̄ r ≠ 0 (centripetal softening of the planets): the modal path does
    /// not apply, `Auto` takes the direct one, and forcing `Modal` is refused.
    #[test]
    fn gyroscopic_system_uses_the_direct_path() {
        let gb = Gearbox::reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let config = ModelConfig {
            gyroscopic: true,
            ..ModelConfig::default()
        };
        let sys = assemble(&gb, &config, &op).unwrap();
        let ss = harmonic::solve(&sys, HarmonicOrders { p: 4, q: 4 }).unwrap();
        assert_eq!(ss.block_solver(), BlockSolver::Direct);
        assert!(ss.residual() <= 1e-10);
        let forced = harmonic::solve_with(
            &sys,
            HarmonicOrders { p: 4, q: 4 },
            &SolverOptions {
                block_solver: BlockSolver::Modal,
                ..SolverOptions::default()
            },
        );
        assert!(matches!(forced, Err(HarmonicError::ModalNotApplicable)));
    }

    /// Real response: X_{−p,−q} = conj(X_pq); the mean displacement is M-orthogonal to r
    /// (decision 6) and so is every harmonic (rᵀK̄ = rᵀC = 0, rᵀw_j = 0).
    #[test]
    fn spectra_are_conjugate_symmetric_and_m_orthogonal() {
        let sys = reference(PlanetSupport::Journal, 3000.0);
        let ss = solve(&sys, 8);
        let mr = &sys.mass * &sys.rigid_body;
        for (p, q) in [(0, 0), (1, 0), (0, 1), (3, -2), (8, 8), (-5, 7)] {
            let a = ss.coefficient(p, q).unwrap();
            let b = ss.coefficient(-p, -q).unwrap();
            assert!((&a - b.map(|z| z.conj())).norm() <= 1e-14 * a.norm().max(1e-300));
            let proj: C = (0..sys.dof()).map(|i| a[i] * mr[i]).sum();
            assert!(proj.norm() < 1e-10 * a.norm() * mr.norm(), "({p},{q})");
        }
        assert!(ss.coefficient(9, 0).is_none());
    }

    /// mesh_force(t) (k_j and e_j from the mesh itself, δ from the series) lies inside the torus
    /// [min, max] of mesh_stats, whose grid extremes are approached by random samples; the long
    /// time average of mesh_force approaches the Parseval mean and RMS (quasi-periodic: slowly).
    #[test]
    fn sampled_forces_agree_with_the_statistics() {
        let sys = reference(PlanetSupport::Journal, 3000.0);
        let ss = solve(&sys, 8);
        let stats = ss.mesh_stats(&sys);
        let mut rng = Lcg(11);
        for j in [0, 1, 6, 7] {
            let s = &stats[j];
            let span = s.max - s.min;
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for _ in 0..4000 {
                let f = ss.mesh_force(&sys, j, rng.next() * 10.0);
                lo = lo.min(f);
                hi = hi.max(f);
            }
            assert!(
                lo >= s.min - 1e-3 * span && hi <= s.max + 1e-3 * span,
                "{}",
                s.name
            );
            assert!(
                hi > s.max - 0.1 * span && lo < s.min + 0.1 * span,
                "{}",
                s.name
            );
            // Uniform samples over 2 s (≥ 78 beat periods of the slowest tone |f1 − 3f2| ≈ 39 Hz).
            let k = 200_000;
            let (mut sum, mut sq) = (0.0, 0.0);
            for i in 0..k {
                let f = ss.mesh_force(&sys, j, 2.0 * (i as f64 + 0.5) / k as f64);
                sum += f;
                sq += f * f;
            }
            let mean = sum / k as f64;
            let dyn_rms = (sq / k as f64 - mean * mean).sqrt();
            assert!(rel(mean, s.mean) < 1e-3, "{}: {mean} vs {}", s.name, s.mean);
            assert!(
                rel(dyn_rms, s.rms_dynamic) < 2e-2,
                "{}: {dyn_rms} vs {}",
                s.name,
                s.rms_dynamic
            );
            // Parseval identities inside MeshStats.
            assert!(
                rel(
                    s.rms * s.rms,
                    s.mean * s.mean + s.rms_dynamic * s.rms_dynamic
                ) < 1e-12
            );
            let msd = (s.mean - s.static_force).powi(2) + s.rms_dynamic.powi(2);
            assert!(rel(s.mean_square_deviation, msd) < 1e-12);
            assert!(s.mean_abs_deviation <= s.mean_square_deviation.sqrt() * (1.0 + 1e-9));
        }
        let names: Vec<&str> = stats.iter().map(|s| s.name.as_str()).collect();
        let expected: Vec<&str> = sys.meshes.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, expected);
    }

    /// Cyclic symmetry (decision 4 keeps it): planets of a stage carry the same dynamic RMS.
    #[test]
    fn planets_of_a_stage_share_their_rms() {
        let sys = reference(PlanetSupport::Journal, 6000.0);
        let stats = solve(&sys, 8).mesh_stats(&sys);
        for (stage, kind) in edgt::solve::metrics::GROUPS {
            let g: Vec<f64> = stats
                .iter()
                .filter(|s| s.stage == stage && s.kind == kind)
                .map(|s| s.rms_dynamic)
                .collect();
            for v in &g {
                assert!(rel(*v, g[0]) < 1e-8, "{stage:?} {kind:?}: {g:?}");
            }
        }
    }

    /// Regression values (this implementation, P = Q = 8, reference gearbox as shipped with
    /// model.min_journal_speed = 1 rad/s, journal bearings, 1 MW): dynamic RMS of
    /// differential_external_1 and encased_external_1 [N]. Not independent; guards against
    /// unintended changes of the model or the solver (update them when the reference changes).
    #[test]
    fn regression_dynamic_rms() {
        for (rpm, d1, e1) in [
            (500.0, 128.00194374, 338.87961576),
            (3000.0, 4621.40361005, 125.96831805),
            (6000.0, 1473.72306493, 1213.03255671),
        ] {
            let sys = reference(PlanetSupport::Journal, rpm);
            let stats = solve(&sys, 8).mesh_stats(&sys);
            assert!(
                rel(stats[0].rms_dynamic, d1) < 1e-6,
                "{rpm}: {}",
                stats[0].rms_dynamic
            );
            assert!(
                rel(stats[6].rms_dynamic, e1) < 1e-6,
                "{rpm}: {}",
                stats[6].rms_dynamic
            );
        }
    }
}
