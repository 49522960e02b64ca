//! Harmonic balance against the time-integrated steady state on the full reference gearbox
//! (issue contract: RMS of every mesh force within 1 %, dynamic RMS — of F − mean, which the mean
//! does not hide — within 2 %), journal and spring planet bearings, 500 / 3000 / 6000 r/min.
//! The two solvers share only the assembled matrices.

use crate::common;

use edgt::model::{Gearbox, ModelConfig, OperatingPoint, PlanetSupport, assemble, modes};
use edgt::solve::harmonic::{self, HarmonicOrders};

fn crosscheck(support: PlanetSupport, rpm: f64) {
    let gb = Gearbox::reference();
    let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
    let config = ModelConfig {
        planet_support: support,
        ..ModelConfig::default()
    };
    let sys = assemble(&gb, &config, &op).unwrap();
    let hb = harmonic::solve(&sys, HarmonicOrders::default())
        .unwrap()
        .mesh_stats(&sys);

    let ti = common::settled_statistics(&gb, &config, &op, &sys);
    let worst = |f: fn(&edgt::solve::metrics::MeshStats) -> f64| {
        hb.iter()
            .zip(&ti)
            .map(|(a, b)| (f(a) - f(b)).abs() / f(b))
            .fold(0.0, f64::max)
    };
    eprintln!(
        "{support:?} {rpm} r/min: worst relative difference rms {:.2e}, dynamic rms {:.2e}",
        worst(|s| s.rms),
        worst(|s| s.rms_dynamic)
    );
    for (a, b) in hb.iter().zip(&ti) {
        assert_eq!(a.name, b.name);
        let rms = (a.rms - b.rms).abs() / b.rms;
        let dynamic = (a.rms_dynamic - b.rms_dynamic).abs() / b.rms_dynamic;
        assert!(
            rms < 0.01,
            "{support:?} {rpm} {}: rms {} vs {}",
            a.name,
            a.rms,
            b.rms
        );
        assert!(
            dynamic < 0.02,
            "{support:?} {rpm} {}: dynamic rms {} (HB) vs {} (time integration)",
            a.name,
            a.rms_dynamic,
            b.rms_dynamic
        );
    }
}

#[test]
fn journal_500() {
    crosscheck(PlanetSupport::Journal, 500.0);
}

#[test]
fn journal_3000() {
    crosscheck(PlanetSupport::Journal, 3000.0);
}

#[test]
fn journal_6000() {
    crosscheck(PlanetSupport::Journal, 6000.0);
}

#[test]
fn spring_500() {
    crosscheck(PlanetSupport::Spring, 500.0);
}

#[test]
fn spring_3000() {
    crosscheck(PlanetSupport::Spring, 3000.0);
}

#[test]
fn spring_6000() {
    crosscheck(PlanetSupport::Spring, 6000.0);
}

/// The deliberately unstable set (ε = 0.01, ψ = 5 ‰ at 6000 r/min) is unstable for the averaged
/// system that guards the steady state; the time integrator diverges on it (tests/model/integrator.rs).
#[test]
fn unstable_set_is_flagged_before_harmonic_balance() {
    let gb = common::gearbox_with(&common::UNSTABLE_OVERRIDES);
    let sys = assemble(
        &gb,
        &ModelConfig::default(),
        &OperatingPoint::from_power(&gb, 6000.0, 1.0e6),
    )
    .unwrap();
    assert!(modes::analyse(&sys).unwrap().unstable);
}

/// Astern: the coast flank loaded (negative speed and torque), the backlash entering the
/// harmonic balance as a constant error of −gap. Same contract as ahead, against the time
/// integration of the same astern point (which carries the gap in its mesh law, `galpha`).
fn crosscheck_astern(support: PlanetSupport, rpm: f64) {
    let gb = Gearbox::reference();
    let op = OperatingPoint::from_power(&gb, -rpm, 1.0e6);
    assert!(op.input_torque < 0.0);
    let config = ModelConfig {
        planet_support: support,
        ..ModelConfig::default()
    };
    let sys = assemble(&gb, &config, &op).unwrap();
    assert!(sys.meshes.iter().all(|m| m.flank < 0.0 && m.gap > 0.0));
    let hb = harmonic::solve(&sys, HarmonicOrders::default())
        .unwrap()
        .mesh_stats(&sys);
    let ti = common::settled_statistics(&gb, &config, &op, &sys);
    for (a, b) in hb.iter().zip(&ti) {
        eprintln!(
            "{support:?} -{rpm} {}: mean {:.1} / {:.1}, rms_dyn {:.2} / {:.2}, max {:.1} / {:.1}, min {:.1} / {:.1}",
            a.name, a.mean, b.mean, a.rms_dynamic, b.rms_dynamic, a.max, b.max, a.min, b.min
        );
    }
    for (a, b) in hb.iter().zip(&ti) {
        assert_eq!(a.name, b.name);
        assert!(
            a.mean < 0.0 && a.max < 0.0,
            "{}: the coast flank stays loaded",
            a.name
        );
        let rms = (a.rms - b.rms).abs() / b.rms;
        let dynamic = (a.rms_dynamic - b.rms_dynamic).abs() / b.rms_dynamic;
        assert!(
            rms < 0.01,
            "{support:?} -{rpm} {}: rms {} vs {}",
            a.name,
            a.rms,
            b.rms
        );
        assert!(
            dynamic < 0.02,
            "{support:?} -{rpm} {}: dynamic rms {} (HB) vs {} (time integration)",
            a.name,
            a.rms_dynamic,
            b.rms_dynamic
        );
    }
}

#[test]
fn journal_3000_astern() {
    crosscheck_astern(PlanetSupport::Journal, 3000.0);
}

#[test]
fn spring_500_astern() {
    crosscheck_astern(PlanetSupport::Spring, 500.0);
}

/// Braking: the coast flank loaded at a positive speed (and the drive flank at a negative
/// one): the loaded flank's mesh angle runs backwards in time. Same contract as ahead, against
/// the time integration of the same point.
fn crosscheck_reversed_sense(support: PlanetSupport, rpm: f64, torque_sign: f64) {
    let gb = Gearbox::reference();
    let mut op = OperatingPoint::from_power(&gb, rpm.abs(), 1.0e6);
    op.input_speed *= rpm.signum();
    op.input_torque *= torque_sign;
    op.load_torque *= torque_sign;
    let config = ModelConfig {
        planet_support: support,
        ..ModelConfig::default()
    };
    let sys = assemble(&gb, &config, &op).unwrap();
    let hb = harmonic::solve(&sys, HarmonicOrders::default())
        .unwrap()
        .mesh_stats(&sys);
    let ti = common::settled_statistics(&gb, &config, &op, &sys);
    for (a, b) in hb.iter().zip(&ti).step_by(5) {
        eprintln!(
            "{support:?} {rpm} {torque_sign} {}: mean {:.1} / {:.1}, rms_dyn {:.2} / {:.2}, max {:.1} / {:.1}",
            a.name, a.mean, b.mean, a.rms_dynamic, b.rms_dynamic, a.max, b.max
        );
    }
    for (a, b) in hb.iter().zip(&ti) {
        let dynamic = (a.rms_dynamic - b.rms_dynamic).abs() / b.rms_dynamic;
        assert!(
            dynamic < 0.02,
            "{support:?} {rpm} {}: dynamic rms {} (HB) vs {} (time integration)",
            a.name,
            a.rms_dynamic,
            b.rms_dynamic
        );
    }
}

#[test]
fn journal_3000_braking() {
    crosscheck_reversed_sense(PlanetSupport::Journal, 3000.0, -1.0);
}

#[test]
fn journal_3000_drive_flank_astern() {
    crosscheck_reversed_sense(PlanetSupport::Journal, -3000.0, 1.0);
}
