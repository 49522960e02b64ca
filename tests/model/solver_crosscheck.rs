//! Harmonic balance against the time-integrated steady state on the full reference gearbox
//! (issue contract: RMS of every mesh force within 1 %, dynamic RMS — of F − mean, which the mean
//! does not hide — within 2 %), journal and spring planet bearings, 500 / 3000 / 6000 r/min.
//! The two solvers share only the assembled matrices.

use crate::common;

use edgt::model::{Gearbox, ModelConfig, OperatingPoint, PlanetSupport, assemble, modes};
use edgt::solve::harmonic::{self, HarmonicOrders};

fn crosscheck(support: PlanetSupport, rpm: f64) {
    crosscheck_at(support, rpm, 1.0);
}

/// The cross-check at |rpm| with the speed's sign of `rpm` and the torques' sign
/// `torque_sign` (rated power), asserting the contract on every mesh and that its loaded flank
/// stays loaded in the linear steady state.
fn crosscheck_at(support: PlanetSupport, rpm: f64, torque_sign: f64) {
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
    // A negative torque loads the coast flank, a backlash away at q = 0.
    assert!(
        sys.meshes
            .iter()
            .all(|m| m.flank == torque_sign && (m.gap > 0.0) == (torque_sign < 0.0))
    );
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
    let case = format!("{support:?} {rpm} r/min, torque sign {torque_sign}");
    eprintln!(
        "{case}: worst relative difference rms {:.2e}, dynamic rms {:.2e}",
        worst(|s| s.rms),
        worst(|s| s.rms_dynamic)
    );
    for (a, b) in hb.iter().zip(&ti) {
        assert_eq!(a.name, b.name);
        // The extreme towards zero keeps the flank's sign.
        let towards_zero = if torque_sign < 0.0 { a.max } else { a.min };
        assert!(
            a.mean * torque_sign > 0.0 && towards_zero * torque_sign > 0.0,
            "{case} {}: the loaded flank stays loaded",
            a.name
        );
        let rms = (a.rms - b.rms).abs() / b.rms;
        let dynamic = (a.rms_dynamic - b.rms_dynamic).abs() / b.rms_dynamic;
        assert!(rms < 0.01, "{case} {}: rms {} vs {}", a.name, a.rms, b.rms);
        assert!(
            dynamic < 0.02,
            "{case} {}: dynamic rms {} (HB) vs {} (time integration)",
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

// Astern: the coast flank loaded (negative speed and torque), the backlash entering the
// harmonic balance as a constant error of −gap; braking: the coast flank at a positive speed
// (and the drive flank at a negative one), the loaded flank's mesh angle running backwards
// (negative mesh frequencies). Same contract as ahead, against the time integration of the same
// point (which carries the gap in its mesh law, `galpha`).

#[test]
fn journal_3000_astern() {
    crosscheck_at(PlanetSupport::Journal, -3000.0, -1.0);
}

#[test]
fn spring_500_astern() {
    crosscheck_at(PlanetSupport::Spring, -500.0, -1.0);
}

#[test]
fn journal_3000_braking() {
    crosscheck_at(PlanetSupport::Journal, 3000.0, -1.0);
}

#[test]
fn journal_3000_drive_flank_astern() {
    crosscheck_at(PlanetSupport::Journal, -3000.0, 1.0);
}
