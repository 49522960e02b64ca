//! The gearbox's harmonic balance with tooth contact (`solve_contact`, docs/model.md §9.4).
//!
//! Expected values: the linear harmonic balance where no flank leaves contact (the two solve the
//! same equations then), and the time integration of the same assembled system — an independent
//! solver of the same contact law (tests/model/contact.rs checks it against closed forms) — where
//! the teeth separate, settled and Hann-weighted as tests/model/solver_crosscheck.rs does for the
//! linear model (`common::settled_statistics`).

use edgt::model::{Gearbox, ModelConfig, OperatingPoint, StageId, System, assemble};
use edgt::solve::harmonic::{self, ContactOptions, HarmonicOrders};

fn system(rpm: f64, power: f64) -> (Gearbox, OperatingPoint, System) {
    let gb = Gearbox::reference();
    let op = OperatingPoint::from_power(&gb, rpm, power);
    let sys = assemble(&gb, &ModelConfig::default(), &op).unwrap();
    (gb, op, sys)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// At rated load no flank leaves contact: the contact solution is the linear one (its start),
/// Newton takes no step, and the statistics agree to the sampling of the two grids.
#[test]
fn without_separation_it_is_the_linear_steady_state() {
    let (_, _, sys) = system(3000.0, 1.0e6);
    let orders = HarmonicOrders::default();
    let linear = harmonic::solve(&sys, orders).unwrap();
    let contact =
        harmonic::solve_contact(&sys, orders, &ContactOptions::default(), Some(&linear)).unwrap();
    assert!(contact.has_contact() && !linear.has_contact());
    assert_eq!(contact.newton_iterations(), Some(0));
    for (a, b) in contact.mesh_stats(&sys).iter().zip(linear.mesh_stats(&sys)) {
        assert!(relative(a.mean, b.mean) < 1e-9, "{}", a.name);
        assert!(relative(a.rms_dynamic, b.rms_dynamic) < 1e-6, "{}", a.name);
        // Max and min from two different grids of the torus.
        assert!(
            relative(a.max, b.max) < 1e-3 && relative(a.min, b.min) < 1e-3,
            "{}",
            a.name
        );
    }
}

/// Light load at 3000 r/min (the linear steady state swings the differential mesh forces to
/// −5 kN about 3 kN) and 300 kW at 4800 r/min (just below zero): with the teeth separating, the
/// contact solution's means, dynamic RMS and peaks are the time integration's. The linear
/// steady state is far off at the first point, so the comparison tells them apart.
#[test]
fn with_separation_it_matches_the_time_integration() {
    for (rpm, power) in [(3000.0, 200e3), (4800.0, 300e3)] {
        let (gb, op, sys) = system(rpm, power);
        let orders = HarmonicOrders::default();
        let linear = harmonic::solve(&sys, orders).unwrap();
        let contact = harmonic::solve_contact(&sys, orders, &ContactOptions::default(), None)
            .unwrap()
            .mesh_stats(&sys);
        let lin = linear.mesh_stats(&sys);
        let ti = crate::common::settled_statistics(&gb, &ModelConfig::default(), &op, &sys);
        for ((c, t), l) in contact.iter().zip(&ti).zip(&lin) {
            let (dm, dd, dx) = (
                relative(c.mean, t.mean),
                relative(c.rms_dynamic, t.rms_dynamic),
                relative(c.max, t.max),
            );
            eprintln!(
                "{rpm} r/min {} kW {}: mean {dm:.1e}, dynamic rms {dd:.1e} (linear {:.1e}), max {dx:.1e}",
                power / 1e3,
                c.name,
                relative(l.rms_dynamic, t.rms_dynamic)
            );
            assert!(dm < 2e-3, "{}: mean {} vs {}", c.name, c.mean, t.mean);
            assert!(
                dd < 0.01,
                "{}: dynamic rms {} vs {}",
                c.name,
                c.rms_dynamic,
                t.rms_dynamic
            );
            assert!(dx < 0.10, "{}: max {} vs {}", c.name, c.max, t.max);
            // No coast-flank impact at these points: the reported forces stay ≥ 0.
            assert!(c.min >= 0.0, "{}: {}", c.name, c.min);
            if c.stage == StageId::Differential {
                assert_eq!(t.min, 0.0, "{}: the time integration separates", c.name);
                assert!(
                    c.min < 1e-6 * c.static_force,
                    "{}: so does the contact solution ({})",
                    c.name,
                    c.min
                );
            }
        }
        if rpm == 3000.0 {
            let worst_linear = lin
                .iter()
                .zip(&ti)
                .map(|(l, t)| relative(l.rms_dynamic, t.rms_dynamic))
                .fold(0.0, f64::max);
            assert!(
                worst_linear > 0.5,
                "the linear steady state: {worst_linear}"
            );
        }
    }
}

/// The force of a mesh at any instant follows the contact law (no coast impact here: never
/// negative) and its time
/// average over many mesh periods is the grid mean.
#[test]
fn the_force_history_is_the_contact_law() {
    let (_, _, sys) = system(3000.0, 200e3);
    let orders = HarmonicOrders::default();
    let contact = harmonic::solve_contact(&sys, orders, &ContactOptions::default(), None).unwrap();
    let stats = contact.mesh_stats(&sys);
    let f2 = sys.meshes.last().unwrap().frequency_hz;
    let samples = 40_000;
    let span = 500.0 / f2;
    for j in [0, 1, 6, 7] {
        let forces: Vec<f64> = (0..samples)
            .map(|k| contact.mesh_force(&sys, j, span * k as f64 / samples as f64))
            .collect();
        assert!(forces.iter().all(|f| *f >= 0.0), "{}", stats[j].name);
        let mean = forces.iter().sum::<f64>() / samples as f64;
        assert!(
            relative(mean, stats[j].mean) < 0.01,
            "{}: {mean} vs {}",
            stats[j].name,
            stats[j].mean
        );
        let max = forces.iter().copied().fold(f64::MIN, f64::max);
        assert!(max <= stats[j].max * 1.02, "{}", stats[j].name);
    }
}

/// Continuation in speed: each point of a sweep starts from the last one's solution and lands
/// on the same state as a solve from the linear steady state (a single branch here), in fewer
/// Newton iterations.
#[test]
fn a_sweep_in_speed_continues_from_the_last_point() {
    let orders = HarmonicOrders::default();
    let options = ContactOptions::default();
    let (_, _, sys) = system(4700.0, 300e3);
    let mut previous = harmonic::solve_contact(&sys, orders, &options, None).unwrap();
    for rpm in [4750.0, 4800.0] {
        let (_, _, sys) = system(rpm, 300e3);
        let continued = harmonic::solve_contact(&sys, orders, &options, Some(&previous)).unwrap();
        let fresh = harmonic::solve_contact(&sys, orders, &options, None).unwrap();
        for (a, b) in continued
            .mesh_stats(&sys)
            .iter()
            .zip(fresh.mesh_stats(&sys))
        {
            assert!(
                relative(a.rms_dynamic, b.rms_dynamic) < 1e-6,
                "{rpm} {}",
                a.name
            );
        }
        let (nc, nf) = (continued.newton_iterations(), fresh.newton_iterations());
        eprintln!("{rpm} r/min: Newton iterations continued {nc:?}, from the linear state {nf:?}");
        assert!(nc < nf, "{rpm} r/min: {nc:?} vs {nf:?}");
        previous = continued;
    }
}

/// Limits of 0 and a tolerance outside (0, 1) are refused with the error that names them.
#[test]
fn invalid_options_are_refused() {
    let (_, _, sys) = system(3000.0, 1.0e6);
    let orders = HarmonicOrders::default();
    let bad = ContactOptions {
        max_newton: 0,
        ..ContactOptions::default()
    };
    let e = harmonic::solve_contact(&sys, orders, &bad, None).unwrap_err();
    assert!(
        matches!(
            e,
            harmonic::HarmonicError::ContactLimits { max_newton: 0, .. }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("max_newton (0)"), "{e}");
    let bad = ContactOptions {
        tolerance: 1.5,
        ..ContactOptions::default()
    };
    let e = harmonic::solve_contact(&sys, orders, &bad, None).unwrap_err();
    assert!(
        matches!(e, harmonic::HarmonicError::Tolerance { .. }),
        "{e}"
    );
}
