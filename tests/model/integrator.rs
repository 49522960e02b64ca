//! Time integrator: closed-form checks on one- and two-DOF systems (`mod literature`), and the
//! behaviour of the gearbox simulator (`mod gearbox`).

use crate::common;

use edgt::model::{Gearbox, ModelConfig, OperatingPoint, PlanetSupport};
use edgt::solve::galpha::{GeneralizedAlpha, LinearModel, MeshTerm};
use edgt::solve::integrator::{Settings, SimError, Simulator, SpeedMode};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

/// A model without meshes: diag(m) x'' + C x' + K x = 0.
fn plain(mass: &[f64], c: DMatrix<f64>, k: DMatrix<f64>) -> LinearModel {
    LinearModel {
        mass: DVector::from_column_slice(mass),
        damping: c,
        stiffness: k,
        force: DVector::zeros(mass.len()),
        meshes: vec![],
        cycles: [1.0, 0.0],
    }
}

/// One "mesh" with constant stiffness k0, damping c and error E sin(ωt): the driving angle is
/// Φ = t and `cycles` = ω, so φ = ωt.
fn mesh(w: Vec<(usize, f64)>, k0: f64, c: f64, e: f64) -> MeshTerm {
    MeshTerm {
        w,
        k0,
        damping: c,
        a: vec![0.0],
        b: vec![0.0],
        phase: 0.0,
        stage: 0,
        error_amplitude: e,
        error_phase: 0.0,
        output_scale: 1.0,
        gap: 0.0,
        other: None,
    }
}

mod literature {
    use super::*;

    /// Trapezoidal rule (ρ∞ = 1) on x'' + ω²x = 0: the discrete solution is exactly
    /// x_n = cos(n Ω̃ h) with tan(Ω̃h/2) = ωh/2 and the energy is conserved (Hughes, The Finite
    /// Element Method, 1987, §9.3: the amplification matrix of the average-acceleration method
    /// has its eigenvalues on the unit circle, period elongation (ωh)²/12 to leading order).
    #[test]
    fn trapezoidal_rule_discrete_frequency_and_energy() {
        let omega: f64 = 2.0 * PI * 50.0;
        let m = 2.0;
        let k = m * omega * omega;
        let h = 1.0 / (50.0 * 40.0);
        let mut ga = GeneralizedAlpha::new(
            plain(&[m], DMatrix::zeros(1, 1), DMatrix::from_element(1, 1, k)),
            1.0,
        );
        ga.set_state(&DVector::from_element(1, 1.0), &DVector::zeros(1), 0.0, 1.0);
        let discrete = 2.0 / h * (omega * h / 2.0).atan();
        for n in 1..=400 {
            ga.step(h, n as f64 * h, 1.0, f64::INFINITY).unwrap();
            let x = ga.displacement()[0];
            let v = ga.velocity()[0];
            assert!(
                (x - (n as f64 * discrete * h).cos()).abs() < 1e-11,
                "step {n}"
            );
            let energy = 0.5 * m * v * v + 0.5 * k * x * x;
            assert!((energy - 0.5 * k).abs() < 1e-11 * k);
        }
        // Leading-order period elongation (ωh)²/12.
        let elongation = omega / discrete - 1.0;
        assert!((elongation / ((omega * h).powi(2) / 12.0) - 1.0).abs() < 0.01);
    }

    /// Damped free vibration x'' + 2ζωx' + ω²x = 0, x(0) = 1, x'(0) = 0, exact solution
    /// e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t): second order for every ρ∞ (Chung & Hulbert 1993,
    /// J. Appl. Mech. 60:371–375, the second-order condition γ = 1/2 − α_m + α_f).
    #[test]
    fn damped_free_vibration_is_second_order() {
        let omega: f64 = 2.0 * PI * 20.0;
        let zeta: f64 = 0.05;
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let exact = |t: f64| {
            (-zeta * omega * t).exp() * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin())
        };
        for rho in [1.0, 0.9, 0.6, 0.0] {
            let mut errors = vec![];
            // ρ∞ = 0 is still pre-asymptotic at 20 steps per period: start at 40.
            for steps_per_period in [40usize, 80, 160] {
                let h = 1.0 / (20.0 * steps_per_period as f64);
                let model = plain(
                    &[1.0],
                    DMatrix::from_element(1, 1, 2.0 * zeta * omega),
                    DMatrix::from_element(1, 1, omega * omega),
                );
                let mut ga = GeneralizedAlpha::new(model, rho);
                ga.set_state(&DVector::from_element(1, 1.0), &DVector::zeros(1), 0.0, 1.0);
                let n = 5 * steps_per_period; // five periods
                let mut worst: f64 = 0.0;
                for k in 1..=n {
                    ga.step(h, k as f64 * h, 1.0, f64::INFINITY).unwrap();
                    worst = worst.max((ga.displacement()[0] - exact(k as f64 * h)).abs());
                }
                errors.push(worst);
            }
            for pair in errors.windows(2) {
                let order = (pair[0] / pair[1]).log2();
                assert!(order > 1.85 && order < 2.3, "rho {rho}: errors {errors:?}");
            }
        }
    }

    /// Forced single-DOF mesh: m x'' + c(x' + e') + k(x + e) = 0 with e = E sin ωt, so the
    /// deflection δ = x + e obeys m δ'' + c δ' + k δ = m e'' and its steady state is the
    /// closed-form frequency response δ = Im[X e^{iωt}], X = −mω²E/(k − mω² + icω). The mesh force
    /// k δ + c δ' is compared in amplitude and phase; the errors fall as h².
    #[test]
    fn forced_mesh_response_amplitude_and_phase() {
        let (m, k, c, e): (f64, f64, f64, f64) = (5.0, 2.0e8, 2.0e3, 1.0e-6);
        let omega = 0.8 * (k / m).sqrt();
        let x = Complex64::new(-m * omega * omega * e, 0.0)
            / Complex64::new(k - m * omega * omega, c * omega);
        let force = x * Complex64::new(k, c * omega); // phasor of k δ + c δ'
        let mut amp_err = vec![];
        let mut phase_err = vec![];
        for spp in [32usize, 64, 128] {
            let period = 2.0 * PI / omega;
            let h = period / spp as f64;
            let model = LinearModel {
                mass: DVector::from_element(1, m),
                damping: DMatrix::from_element(1, 1, c),
                stiffness: DMatrix::from_element(1, 1, k),
                force: DVector::zeros(1),
                meshes: vec![mesh(vec![(0, 1.0)], k, c, e)],
                cycles: [omega, 0.0],
            };
            let mut ga = GeneralizedAlpha::new(model, 0.9);
            // Exact steady-state initial conditions: x = δ − e, x' = δ' − e' at t = 0.
            let d0 = x.im;
            let v0 = (x * Complex64::new(0.0, omega)).im - e * omega;
            ga.set_state(
                &DVector::from_element(1, d0),
                &DVector::from_element(1, v0),
                0.0,
                1.0,
            );
            // Fit amplitude and phase over the 20th period by projection on sin/cos.
            let (mut s, mut co) = (0.0, 0.0);
            for n in 1..=20 * spp {
                let t = n as f64 * h;
                ga.step(h, t, 1.0, f64::INFINITY).unwrap();
                if n > 19 * spp {
                    let f = ga.mesh_forces()[0];
                    s += f * (omega * t).sin() * h * 2.0 / period;
                    co += f * (omega * t).cos() * h * 2.0 / period;
                }
            }
            // f = Im[F e^{iωt}] = F.re sin + F.im cos
            let fitted = Complex64::new(s, co);
            amp_err.push((fitted.norm() / force.norm() - 1.0).abs());
            phase_err.push((fitted.arg() - force.arg()).abs());
        }
        // Leading error C·(ωh)², (ωh)² = 2.4e-3 at 128 steps per period.
        assert!(
            amp_err[2] < 2e-3 && phase_err[2] < 2e-3,
            "{amp_err:?} {phase_err:?}"
        );
        for errs in [&amp_err, &phase_err] {
            for pair in errs.windows(2) {
                let order = (pair[0] / pair[1]).log2();
                assert!(order > 1.7 && order < 2.4, "{errs:?}");
            }
        }
    }

    /// Two-DOF system: mass 1 grounded by k1, a mesh (k0, c, error E sin ωt) between masses 1 and 2.
    /// The steady state is the exact 2×2 complex frequency response; the time-integrated mesh force
    /// converges to it at second order in amplitude and phase.
    #[test]
    fn two_dof_frequency_response() {
        let (m1, m2, k1, k0, c, e) = (3.0, 1.5, 5.0e7, 1.0e8, 500.0, 1.0e-6);
        let omega = 2.0 * PI * 700.0;
        // Equations: M x'' + C x' + K x = −w (k0 e + c e'), w = (1, −1).
        let kmat = DMatrix::from_row_slice(2, 2, &[k1 + k0, -k0, -k0, k0]);
        let cmat = DMatrix::from_row_slice(2, 2, &[c, -c, -c, c]);
        let dyn_m = DMatrix::from_fn(2, 2, |i, j| {
            Complex64::new(kmat[(i, j)], omega * cmat[(i, j)])
                - if i == j {
                    Complex64::new([m1, m2][i] * omega * omega, 0.0)
                } else {
                    Complex64::new(0.0, 0.0)
                }
        });
        // e = Im[E e^{iωt}] → forcing phasor −w (k0 + icω) E.
        let rhs_scale = Complex64::new(k0, c * omega) * (-e);
        let rhs = nalgebra::DVector::from_column_slice(&[rhs_scale, -rhs_scale]);
        let xs = dyn_m.lu().solve(&rhs).unwrap();
        let delta = xs[0] - xs[1] + Complex64::new(e, 0.0);
        let force = delta * Complex64::new(k0, c * omega);
        let mut errors = vec![];
        for spp in [40usize, 80, 160] {
            let period = 2.0 * PI / omega;
            let h = period / spp as f64;
            let model = LinearModel {
                mass: DVector::from_column_slice(&[m1, m2]),
                damping: cmat.clone(),
                stiffness: kmat.clone(),
                force: DVector::zeros(2),
                meshes: vec![mesh(vec![(0, 1.0), (1, -1.0)], k0, c, e)],
                cycles: [omega, 0.0],
            };
            let mut ga = GeneralizedAlpha::new(model, 1.0);
            let d0 = DVector::from_column_slice(&[xs[0].im, xs[1].im]);
            let v0 = DVector::from_column_slice(&[(xs[0] * omega).re, (xs[1] * omega).re]);
            ga.set_state(&d0, &v0, 0.0, 1.0);
            let mut worst: f64 = 0.0;
            for n in 1..=10 * spp {
                let t = n as f64 * h;
                ga.step(h, t, 1.0, f64::INFINITY).unwrap();
                let exact = (force * Complex64::from_polar(1.0, omega * t)).im;
                worst = worst.max((ga.mesh_forces()[0] - exact).abs());
            }
            errors.push(worst / force.norm());
        }
        assert!(errors[2] < 5e-3, "{errors:?}");
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!(order > 1.8 && order < 2.3, "{errors:?}");
        }
    }
}

mod gearbox {
    use super::*;
    use edgt::solve::galpha::CapacitanceSolver;

    /// The Woodbury capacitance system solved by the Neumann series (the default kernel) and by
    /// Gaussian elimination gives the same trajectory to round-off over 20 000 steps, and the
    /// series is what the gearbox's resolving steps use (journal and spring planet bearings,
    /// 500 / 3000 / 6000 r/min). Expected values: the elimination run itself (two solvers of
    /// one linear system).
    #[test]
    fn capacitance_series_matches_elimination() {
        let gb = Gearbox::reference();
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            for rpm in [500.0, 3000.0, 6000.0] {
                let config = ModelConfig {
                    planet_support: support,
                    ..ModelConfig::default()
                };
                let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
                let sim = Simulator::new(&gb, &config, Settings::default(), &op).unwrap();
                let h = sim.nominal_step();
                let omega = sim.carrier_speed();
                let model = edgt::solve::integrator::linear_model(sim.system());
                let n = model.mass.len();
                let start = sim.displacement().clone();
                let run = |solver: CapacitanceSolver| {
                    let mut ga = GeneralizedAlpha::new(model.clone(), 0.9);
                    ga.set_capacitance_solver(solver);
                    ga.set_state(&start, &DVector::zeros(n), 0.0, omega);
                    let mut samples = vec![];
                    for k in 1..=20_000 {
                        ga.step(h, omega * h * k as f64, omega, 1.0).unwrap();
                        if k % 1000 == 0 {
                            samples.extend_from_slice(ga.mesh_forces());
                        }
                    }
                    (samples, ga.series_steps())
                };
                let (series, used) = run(CapacitanceSolver::Auto);
                let (elimination, none) = run(CapacitanceSolver::Elimination);
                assert_eq!(
                    used, 20_000,
                    "{support:?} {rpm}: the series was not always taken"
                );
                assert_eq!(none, 0);
                let scale = elimination.iter().fold(0.0f64, |a, f| a.max(f.abs()));
                for (a, b) in series.iter().zip(&elimination) {
                    assert!(
                        (a - b).abs() <= 1e-10 * scale,
                        "{support:?} {rpm}: {a} vs {b} (scale {scale})"
                    );
                }
            }
        }
    }

    fn reference_sim(rpm: f64, settings: Settings) -> Simulator {
        let gb = Gearbox::reference();
        let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
        Simulator::new(&gb, &ModelConfig::default(), settings, &op).unwrap()
    }

    /// Any interval is covered exactly, in any split, and a saved state continues bit-identically.
    #[test]
    fn exact_coverage_and_bit_identical_restart() {
        let mut a = reference_sim(3000.0, Settings::default());
        a.advance(0.0123, |_| {}).unwrap();
        assert_eq!(a.time(), 0.0123);
        let saved = a.state();
        a.advance(0.0051, |_| {}).unwrap();
        let gb = Gearbox::reference();
        let mut b = Simulator::from_state(&gb, &ModelConfig::default(), Settings::default(), saved)
            .unwrap();
        b.advance(0.0051, |_| {}).unwrap();
        assert_eq!(a.time(), b.time());
        assert_eq!(a.mesh_forces(), b.mesh_forces());
        assert_eq!(a.displacement(), b.displacement());
    }

    /// A state restored right after construction continues bit-identically, also at input speeds
    /// where carrier speed × ratio does not round back to the input speed (227.67… rad/s).
    #[test]
    fn restored_fresh_state_is_bit_identical() {
        let gb = Gearbox::reference();
        let mut op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        op.input_speed = 227.67261723707225;
        let config = ModelConfig::default();
        let mut a = Simulator::new(&gb, &config, Settings::default(), &op).unwrap();
        let mut b = Simulator::from_state(&gb, &config, Settings::default(), a.state()).unwrap();
        a.advance(0.002, |_| {}).unwrap();
        b.advance(0.002, |_| {}).unwrap();
        assert_eq!(a.mesh_forces(), b.mesh_forces());
        assert_eq!(a.displacement(), b.displacement());
    }

    /// Free speed mode: the rigid-body speed follows J Ω' = i T_D − T_L exactly (trapezoidal rule,
    /// constant torques), through the re-assemblies that the speed change triggers.
    #[test]
    fn free_speed_follows_the_torque_balance() {
        let gb = Gearbox::reference();
        let mut op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        op.load_torque *= 0.9;
        let settings = Settings {
            speed_mode: SpeedMode::Free,
            ..Settings::default()
        };
        let mut sim = Simulator::new(&gb, &ModelConfig::default(), settings, &op).unwrap();
        let omega0 = sim.carrier_speed();
        let j = sim.reduced_inertia();
        let net = sim.system().ratios.overall * op.input_torque - op.load_torque;
        sim.advance(0.05, |_| {}).unwrap();
        let expected = omega0 + net / j * 0.05;
        assert!(
            (sim.carrier_speed() - expected).abs() < 1e-9 * expected,
            "{} {expected}",
            sim.carrier_speed()
        );
        assert!(
            expected > omega0 * 1.005,
            "the test must cross the re-assembly tolerance"
        );
    }

    /// The mean of Σ_i F_sp,i (transverse) over a long Hann window equals T_s1/r_bs1 — the sun's
    /// torque balance in the mean (docs/model.md §13 item 8) — with the transmission errors on.
    #[test]
    fn mean_sun_mesh_force_balances_input_torque() {
        let gb = Gearbox::reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let mut sim =
            Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
        let sys = sim.system().clone();
        let rb = sys.geometry[0].sun_base_radius;
        let ext: Vec<usize> = sys.mesh_group(
            edgt::model::StageId::Differential,
            edgt::model::MeshKind::External,
        );
        let enc: Vec<usize> = sys.mesh_group(
            edgt::model::StageId::Encased,
            edgt::model::MeshKind::External,
        );
        let (t0, window) = (0.2, 0.4);
        sim.advance(t0, |_| {}).unwrap();
        let (mut sum, mut sum_enc, mut wsum) = (0.0, 0.0, 0.0);
        sim.advance(window, |v| {
            let w = (PI * (v.time - t0) / window).sin().powi(2);
            sum += w * ext.iter().map(|&j| v.mesh_forces[j]).sum::<f64>();
            sum_enc += w * enc.iter().map(|&j| v.mesh_forces[j]).sum::<f64>();
            wsum += w;
        })
        .unwrap();
        let expected = op.input_torque / rb;
        assert!(
            (sum / wsum - expected).abs() < 1e-6 * expected,
            "{} vs {expected}",
            sum / wsum
        );
        let expected2 = 2.6 * op.input_torque / sys.geometry[1].sun_base_radius;
        assert!((sum_enc / wsum - expected2).abs() < 1e-6 * expected2);
    }

    /// A deliberately unstable set (nearly centred, very loose planet bearings, ε = 0.01,
    /// ψ = 2 % at 6000 r/min: oil-whirl-like cross-coupling) diverges and says when.
    #[test]
    fn divergence_is_reported_with_its_time() {
        let gb = common::gearbox_with(&common::DIVERGENT_OVERRIDES);
        let op = OperatingPoint::from_power(&gb, 6000.0, 1.0e6);
        let mut sim =
            Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
        match sim.advance(1.0, |v| {
            assert!(v.mesh_forces.iter().all(|f| f.is_finite()))
        }) {
            Err(SimError::Diverged { time }) => assert!(time > 0.0 && time < 1.0),
            other => panic!("expected divergence, got {other:?}"),
        }
    }

    /// The default step meets the default accuracy: dynamic RMS of every mesh within 0.5 % of a
    /// step-halved run in steady state (journal and spring bearings, 500 / 3000 / 6000 r/min).
    /// Both runs continue from the same settled state (ten decay times of the slowest mode).
    #[test]
    fn default_step_accuracy() {
        let gb = Gearbox::reference();
        for support in [PlanetSupport::Journal, PlanetSupport::Spring] {
            for rpm in [500.0, 3000.0, 6000.0] {
                let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
                let config = ModelConfig {
                    planet_support: support,
                    ..ModelConfig::default()
                };
                let mut sim = Simulator::new(&gb, &config, Settings::default(), &op).unwrap();
                let an = edgt::model::modes::analyse(sim.system()).unwrap();
                let settle = 10.0 / edgt::model::modes::slowest_decay_rate(&an);
                sim.advance(settle, |_| {}).unwrap();
                let settled = sim.state();
                let window = 0.1;
                let dynamic = |spp: usize| {
                    let settings = Settings {
                        steps_per_period: spp,
                        ..Settings::default()
                    };
                    let mut s =
                        Simulator::from_state(&gb, &config, settings, settled.clone()).unwrap();
                    let sys = s.system().clone();
                    let mut acc = edgt::solve::metrics::Accumulator::new(&sys);
                    s.advance(window, |v| {
                        acc.add(
                            v.mesh_forces,
                            (PI * (v.time - settle) / window).sin().powi(2),
                        )
                    })
                    .unwrap();
                    acc.finish(&sys)
                        .iter()
                        .map(|s| s.rms_dynamic)
                        .collect::<Vec<f64>>()
                };
                let base = dynamic(Settings::default().steps_per_period);
                let fine = dynamic(2 * Settings::default().steps_per_period);
                for (a, b) in base.iter().zip(&fine) {
                    assert!((a - b).abs() < 5e-3 * b, "{support:?} {rpm}: {a} vs {b}");
                }
            }
        }
    }
}
