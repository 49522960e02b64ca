//! The averaged model's steady-state envelopes from a basis (`solve::envelope::EnvelopeBasis`):
//! the harmonic balance at a base point and the responses to a unit input and a unit load torque
//! (one more solve with two right-hand sides), recombined at other torques. Expected values: the harmonic balance solved directly at
//! the other point (an independent solve: its own assembly, films and right-hand side).

use edgt::model::{Gearbox, ModelConfig, OperatingPoint, PlanetSupport};
use edgt::solve::envelope::{
    CHANGE_TARGET, Envelope, EnvelopeBasis, EnvelopeCache, FILM_BAND, MAX_SPEED_TOLERANCE,
    MIN_SPEED_TOLERANCE, MeshEnvelope, Rated, SETTLE_TIME, SPAN_FLOOR, SPEED_TOLERANCE,
};

/// max |T/(N r_b)| over the stages at `op`, from the gearbox's own kinematics.
fn largest_static_force(gb: &Gearbox, op: &OperatingPoint) -> f64 {
    use edgt::model::kinematics::{StageGeometry, static_mesh_forces};
    let (f1, f2) = static_mesh_forces(
        gb,
        &StageGeometry::new(&gb.differential).unwrap(),
        &StageGeometry::new(&gb.encased).unwrap(),
        op.input_torque,
    );
    f1.abs().max(f2.abs())
}

fn config(support: PlanetSupport, losses: bool) -> ModelConfig {
    ModelConfig {
        planet_support: support,
        losses,
        input_inertia: 20.0,
        output_inertia: 5000.0,
        ..ModelConfig::default()
    }
}

fn rated(gb: &Gearbox) -> OperatingPoint {
    OperatingPoint::from_power(gb, 3000.0, 1.0e6)
}

/// Largest difference of the dynamic RMS (relative) and of the excursions (relative to the
/// direct solve's span above − below) over the meshes.
fn worst(a: &[MeshEnvelope], b: &[MeshEnvelope]) -> (f64, f64) {
    a.iter().zip(b).fold((0.0_f64, 0.0_f64), |(r, e), (x, y)| {
        let span = y.above - y.below;
        (
            r.max((x.dynamic_mean_square.sqrt() / y.dynamic_mean_square.sqrt() - 1.0).abs()),
            e.max(((x.above - y.above).abs()).max((x.below - y.below).abs()) / span),
        )
    })
}

/// Recombined at the torques of `op` from a basis at `base`, and solved at `op` directly.
fn both(
    gb: &Gearbox,
    cfg: &ModelConfig,
    base: &OperatingPoint,
    op: &OperatingPoint,
) -> (Envelope, Envelope) {
    let mut basis = EnvelopeBasis::at(gb, cfg, base).unwrap();
    (
        basis.envelope(op.input_torque, op.load_torque).unwrap(),
        Envelope::at(gb, cfg, op).unwrap(),
    )
}

fn shifted(base: &OperatingPoint, input: f64, load: f64) -> OperatingPoint {
    OperatingPoint {
        input_torque: base.input_torque * (1.0 + input),
        load_torque: base.load_torque * (1.0 + load),
        ..*base
    }
}

/// Superposition, a limit check: with spring supports and no losses nothing in the model
/// depends on the torques but the right-hand side, so the recombined envelope is the direct
/// solve's at any torques, ahead and astern (the coast flank's basis), to round-off.
#[test]
fn with_springs_the_recombination_is_exact_at_any_torques() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Spring, false);
    for rpm in [500.0, 3000.0, -3000.0, 6000.0] {
        let base = OperatingPoint::from_power(&gb, rpm, 1.0e6);
        for (input, load) in [(0.6, 0.0), (-0.7, 0.0), (0.0, 0.8), (0.5, -0.4)] {
            let (a, b) = both(&gb, &cfg, &base, &shifted(&base, input, load));
            let (rms, excursion) = worst(&a.meshes, &b.meshes);
            assert!(
                rms < 1e-8 && excursion < 1e-8,
                "{rpm} r/min, {input} / {load}: rms {rms:e}, excursions {excursion:e}"
            );
        }
    }
}

/// The films follow the input torque only (the planet loads), not the load torque: with
/// journal bearings and the losses acting, any load torque at the base input torque is exact.
#[test]
fn the_load_torque_is_exact_with_films_and_losses() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    for rpm in [900.0, 3000.0, 4500.0] {
        let base = OperatingPoint::from_power(&gb, rpm, 1.0e6);
        for load in [-1.0, -0.5, 0.3] {
            let (a, b) = both(&gb, &cfg, &base, &shifted(&base, 0.0, load));
            let (rms, excursion) = worst(&a.meshes, &b.meshes);
            assert!(
                rms < 1e-9 && excursion < 1e-9,
                "{rpm} r/min, load {load}: rms {rms:e}, excursions {excursion:e}"
            );
        }
    }
}

/// Within the films' band the basis keeps the base point's films and losses: at its edge
/// (±`FILM_BAND` of the input torque) the recombination stays within 1 % of the direct solve in
/// dynamic RMS and within 0.5 % of the span in the excursions (measured: 0.52 % and 0.27 % at the
/// worst of 8 speeds from 300 to 6000 r/min and two base torques; the contract for the
/// averaged model's envelopes is 5 %).
#[test]
fn within_the_films_band_the_recombination_stays_within_a_percent() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    let r = rated(&gb);
    let (mut rms_worst, mut excursion_worst) = (0.0_f64, 0.0_f64);
    for rpm in [300.0, 900.0, 1500.0, 2400.0, 3000.0, 3150.0, 4500.0, 6000.0] {
        for share in [0.3, 1.0] {
            let base = OperatingPoint {
                input_speed: r.input_speed * rpm / 3000.0,
                input_torque: share * r.input_torque,
                load_torque: share * r.load_torque,
            };
            for (input, load) in [(FILM_BAND, 0.0), (-FILM_BAND, 0.0), (FILM_BAND, FILM_BAND)] {
                let (a, b) = both(&gb, &cfg, &base, &shifted(&base, input, load));
                let (rms, excursion) = worst(&a.meshes, &b.meshes);
                rms_worst = rms_worst.max(rms);
                excursion_worst = excursion_worst.max(excursion);
            }
        }
    }
    eprintln!("band edge: rms {rms_worst:.3e}, excursions {excursion_worst:.3e} of the span");
    assert!(rms_worst < 0.01 && excursion_worst < 0.005);
}

/// At the base point's own torques the basis is the plain harmonic balance there.
#[test]
fn at_its_base_the_basis_is_the_steady_state() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    let base = rated(&gb);
    let (a, b) = both(&gb, &cfg, &base, &base);
    let (rms, excursion) = worst(&a.meshes, &b.meshes);
    assert!(rms < 1e-12 && excursion < 1e-12, "{rms:e} {excursion:e}");
    assert_eq!(a.point, base);
}

/// The cache solves a new basis only where the speed moves beyond its tolerance (1 % at the
/// start), the input torque leaves the films' band or changes flank; a torque change inside the
/// band recombines (a new envelope point, the same base point), and one within the torque
/// tolerances changes nothing.
#[test]
fn the_cache_recombines_inside_the_band_and_solves_outside_it() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    let r = rated(&gb);
    let mut cache = EnvelopeCache::default();
    let mut time = 0.0;
    let mut refresh = |op: &OperatingPoint| {
        time += 1e-3;
        assert!(
            cache
                .refresh(&gb, &cfg, op, time, rated_floor(&r))
                .is_none()
        );
        (cache.attempted().unwrap(), cache.current().unwrap().point)
    };
    let (base, at) = refresh(&r);
    assert_eq!((base, at), (r, r));
    let small = shifted(&r, 0.01, 0.05);
    assert_eq!(
        refresh(&small),
        (r, r),
        "within the torque tolerances: nothing changes"
    );
    let inside = shifted(&r, 0.15, -0.3);
    assert_eq!(refresh(&inside), (r, inside), "inside the band: recombined");
    let outside = shifted(&r, 0.3, 0.0);
    assert_eq!(
        refresh(&outside),
        (outside, outside),
        "beyond the band: a new basis"
    );
    let faster = OperatingPoint {
        input_speed: 1.02 * outside.input_speed,
        ..outside
    };
    assert_eq!(
        refresh(&faster),
        (faster, faster),
        "a speed change: a new basis"
    );
    let reversed = shifted(&faster, -1.05, 0.0);
    assert_eq!(
        refresh(&reversed),
        (reversed, reversed),
        "the coast flank: a new basis"
    );
}

fn rated_floor(r: &OperatingPoint) -> Rated {
    Rated {
        input_speed: r.input_speed,
        input_torque: r.input_torque,
        load_torque: r.load_torque,
    }
}

/// The speed tolerance follows the envelope: after a basis the speed asked for it is the speed
/// step taken times `CHANGE_TARGET` over the change from the previous basis's envelope (by at
/// most 2 from the tolerance in use, within the limits), the change recomputed here from two
/// direct solves: a step control's rule, checked step by step.
#[test]
fn the_speed_tolerance_follows_the_envelopes_change() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    let r = rated(&gb);
    let mut cache = EnvelopeCache::default();
    let mut expected = SPEED_TOLERANCE;
    let mut previous: Option<Envelope> = None;
    let mut last_speed = r.input_speed;
    for (k, factor) in [1.0, 1.011, 1.04, 1.09, 1.2].iter().enumerate() {
        let op = OperatingPoint {
            input_speed: factor * r.input_speed,
            ..r
        };
        assert!(
            cache
                .refresh(&gb, &cfg, &op, k as f64 * 1e-3, rated_floor(&r))
                .is_none()
        );
        assert_eq!(
            cache.attempted(),
            Some(op),
            "each point is beyond the tolerance"
        );
        let direct = Envelope::at(&gb, &cfg, &op).unwrap();
        if let Some(before) = &previous {
            // The floor: SPAN_FLOOR times the largest static mesh force T/(N r_b), here the
            // differential stage's (three planets) at the rated torque.
            let floor = SPAN_FLOOR * largest_static_force(&gb, &op);
            let span = before
                .meshes
                .iter()
                .chain(&direct.meshes)
                .map(|m| m.above - m.below)
                .fold(floor, f64::max);
            let change = before
                .meshes
                .iter()
                .zip(&direct.meshes)
                .map(|(x, y)| {
                    (x.dynamic_mean_square.sqrt() - y.dynamic_mean_square.sqrt())
                        .abs()
                        .max((x.above - y.above).abs())
                        .max((x.below - y.below).abs())
                })
                .fold(0.0_f64, f64::max)
                / span;
            let step = (op.input_speed - last_speed).abs() / last_speed;
            expected = (step * CHANGE_TARGET / change)
                .clamp(0.5 * expected, 2.0 * expected)
                .clamp(MIN_SPEED_TOLERANCE, MAX_SPEED_TOLERANCE);
            eprintln!("speed x{factor}: change {change:.4}, tolerance {expected:.4}");
        }
        let tolerance = cache.rule().speed_tolerance;
        assert!(
            (tolerance / expected - 1.0).abs() < 1e-6,
            "{tolerance} vs {expected}"
        );
        previous = Some(direct);
        last_speed = op.input_speed;
    }
}

/// A speed that stays within the settling band for the settling time gets its own basis
/// (within `SETTLED_TOLERANCE`), though the speed tolerance would let the old one stand.
#[test]
fn a_settled_speed_gets_its_own_basis() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    let r = rated(&gb);
    let mut cache = EnvelopeCache::default();
    assert!(cache.refresh(&gb, &cfg, &r, 0.0, rated_floor(&r)).is_none());
    let near = OperatingPoint {
        input_speed: 1.004 * r.input_speed,
        ..r
    };
    let mut time = 0.0;
    while time < SETTLE_TIME - 1e-3 {
        time += 1e-3;
        assert!(
            cache
                .refresh(&gb, &cfg, &near, time, rated_floor(&r))
                .is_none()
        );
        assert_eq!(
            cache.attempted(),
            Some(r),
            "t = {time}: within the speed tolerance"
        );
    }
    for _ in 0..3 {
        time += 1e-3;
        assert!(
            cache
                .refresh(&gb, &cfg, &near, time, rated_floor(&r))
                .is_none()
        );
    }
    assert_eq!(cache.attempted(), Some(near), "settled: its own basis");
}

/// A cache restored from its record (base point, envelope, rule: what an FMU state holds)
/// continues bit for bit: a torque change after the restore solves the same basis again and
/// recombines it as the original cache does.
#[test]
fn a_restored_cache_recombines_as_the_original() {
    let gb = Gearbox::reference();
    let cfg = config(PlanetSupport::Journal, true);
    let r = rated(&gb);
    let mut original = EnvelopeCache::default();
    assert!(
        original
            .refresh(&gb, &cfg, &r, 0.0, rated_floor(&r))
            .is_none()
    );
    let mut restored = EnvelopeCache::default();
    restored.restore(
        original.attempted().unwrap(),
        original.current().cloned(),
        original.rule().clone(),
    );
    let later = shifted(&r, 0.05, -0.2);
    for cache in [&mut original, &mut restored] {
        assert!(
            cache
                .refresh(&gb, &cfg, &later, 1e-3, rated_floor(&r))
                .is_none()
        );
        assert_eq!(cache.attempted(), Some(r), "recombined, not re-based");
    }
    assert_eq!(original.current(), restored.current());
    assert_eq!(original.current().unwrap().point, later);
}
