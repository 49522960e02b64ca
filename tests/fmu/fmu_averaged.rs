//! The packaged FMU with `mesh_model = 1` (averaged meshes) against `mesh_model = 0` (resolved),
//! through the `fmi` importer: the same operating point, the envelopes and RMS values with the
//! steady state's mesh dynamics added (ahead and astern), and a warning where there is no steady
//! state.

use crate::importer;

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;
use importer::*;

const MESHES: [&str; 4] = [
    "differential_external_1",
    "differential_internal_2",
    "encased_external_3",
    "encased_internal_5",
];

/// Steps a fresh instance 400 × 1 ms at rated input speed and torque, ahead or astern (both
/// negative: the coast flank loaded), prescribed speed, the statistics from 0.3 s; returns per
/// mesh (max of mesh_force_max over the last 100 steps, min of mesh_force_min, mesh_force_rms at
/// the end) and the dynamic deviations.
fn settled(mesh_model: i32, speed_sign: f64, torque_sign: f64) -> (Vec<[f64; 3]>, Vec<f64>, f64) {
    let mut inst = new_instance(&format!(
        "mesh-model-{mesh_model}-{speed_sign}-{torque_sign}"
    ));
    inst.set_integer(&[vr("mesh_model")], &[mesh_model])
        .unwrap();
    set(&mut inst, "statistics_start_time", 0.3).unwrap();
    let gb = edgt::model::Gearbox::reference();
    let rated = edgt::fmi2::gearbox::variables::rated_input_torque(&gb);
    let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
    let speed = edgt::fmi2::gearbox::variables::rated_input_speed(&gb);
    set(&mut inst, "initial_speed", speed_sign * speed).unwrap();
    set(&mut inst, "input_torque", torque_sign * rated).unwrap();
    set(&mut inst, "load_torque", torque_sign * ratio * rated).unwrap();
    init(&mut inst);
    let h = 1e-3;
    let mut t = 0.0;
    let mut extremes = vec![[f64::NEG_INFINITY, f64::INFINITY, 0.0]; MESHES.len()];
    let wall = std::time::Instant::now();
    for k in 0..400 {
        inst.do_step(t, h, true).unwrap();
        t += h;
        if k >= 300 {
            for (e, m) in extremes.iter_mut().zip(MESHES) {
                e[0] = e[0].max(get(&mut inst, &format!("mesh_force_max_{m}")));
                e[1] = e[1].min(get(&mut inst, &format!("mesh_force_min_{m}")));
            }
        }
    }
    let wall = wall.elapsed().as_secs_f64();
    for (e, m) in extremes.iter_mut().zip(MESHES) {
        e[2] = get(&mut inst, &format!("mesh_force_rms_{m}"));
    }
    let deviations = [
        "differential_external",
        "differential_internal",
        "encased_external",
        "encased_internal",
    ]
    .iter()
    .map(|g| get(&mut inst, &format!("dynamic_deviation_{g}")))
    .collect();
    (extremes, deviations, wall)
}

/// Settled at rated speed and torque, the averaged FMU's per-step envelopes, RMS values and
/// dynamic deviations agree with the resolved FMU's within 5 % of the resolved dynamic part
/// (the contract for the envelope statistics; expected values: the resolved FMU, whose
/// window of 100 ms sees most but not all of the quasi-periodic torus the steady state covers).
#[test]
fn averaged_envelopes_follow_the_resolved_model() {
    envelopes_follow_the_resolved_model(1.0, 1.0);
}

/// The same astern (rated speed and torque reversed, the coast flank loaded): the harmonic
/// balance carries the backlash, so the averaged FMU's envelopes have the mesh dynamics there
/// too (expected values: the resolved FMU astern).
#[test]
fn astern_averaged_envelopes_follow_the_resolved_model() {
    envelopes_follow_the_resolved_model(-1.0, -1.0);
}

/// And braking (rated speed ahead, the torque reversed: the coast flank loaded, its mesh angle
/// running backwards, a negative mesh frequency in the harmonic balance; expected values: the
/// resolved FMU at the same point).
#[test]
fn braking_averaged_envelopes_follow_the_resolved_model() {
    envelopes_follow_the_resolved_model(1.0, -1.0);
}

fn envelopes_follow_the_resolved_model(speed_sign: f64, torque_sign: f64) {
    let (resolved, dev_r, wall_r) = settled(0, speed_sign, torque_sign);
    let (averaged, dev_a, wall_a) = settled(1, speed_sign, torque_sign);
    eprintln!("wall: resolved {wall_r:.3} s, averaged {wall_a:.3} s for 0.4 simulated s");
    for ((r, a), m) in resolved.iter().zip(&averaged).zip(MESHES) {
        let span = r[0] - r[1];
        eprintln!(
            "{m}: max {:.1} / {:.1}, min {:.1} / {:.1}, rms {:.2} / {:.2} (resolved / averaged)",
            r[0], a[0], r[1], a[1], r[2], a[2]
        );
        assert!(
            (a[0] - r[0]).abs() <= 0.05 * span,
            "{m}: max {} vs {}",
            a[0],
            r[0]
        );
        assert!(
            (a[1] - r[1]).abs() <= 0.05 * span,
            "{m}: min {} vs {}",
            a[1],
            r[1]
        );
        assert!(
            (a[2] / r[2] - 1.0).abs() < 1e-3,
            "{m}: rms {} vs {}",
            a[2],
            r[2]
        );
    }
    for (r, a) in dev_r.iter().zip(&dev_a) {
        eprintln!("dynamic deviation {r:.5} / {a:.5}");
        assert!((a / r - 1.0).abs() < 0.05, "deviation {a} vs {r}");
    }
}

/// At a standstill there is no harmonic-balance steady state (no mesh frequency): the first
/// step ends with fmi2Warning and a logged message naming mesh_model, later steps with fmi2OK,
/// and every output stays finite.
#[test]
fn at_a_standstill_the_averaged_fmu_warns_once() {
    init_log();
    let name = "averaged-standstill";
    let mut inst = new_instance(name);
    inst.set_integer(&[vr("mesh_model")], &[1]).unwrap();
    set(&mut inst, "initial_speed", 0.0).unwrap();
    init(&mut inst);
    let first = inst.do_step(0.0, 1e-3, true).unwrap();
    assert!(matches!(first, fmi::fmi2::Fmi2Res::Warning), "{first:?}");
    assert!(
        messages(name)
            .iter()
            .any(|m| m.contains("mesh_model = 1") && m.contains("no harmonic-balance steady state")),
        "{:?}",
        messages(name)
    );
    let mut t = 1e-3;
    for _ in 0..20 {
        let r = inst.do_step(t, 1e-3, true).unwrap();
        assert!(matches!(r, fmi::fmi2::Fmi2Res::OK), "{r:?}");
        t += 1e-3;
    }
    assert!(outputs(&mut inst).iter().all(|v| v.is_finite()));
}

/// In averaged mode a saved state continues bit-identically, in the same instance and, from
/// its serialized bytes, in another one: the state records the envelope in use and its
/// operating point (nothing is solved again on restoring). The torque moves by 3 % after the
/// save, so the continuation computes a new envelope too.
#[test]
fn averaged_state_round_trip_continues_bit_identically() {
    let start = |name: &str| {
        let mut inst = new_instance(name);
        inst.set_integer(&[vr("mesh_model"), vr("speed_mode")], &[1, 1])
            .unwrap();
        init(&mut inst);
        inst
    };
    let mut inst = start("averaged-state");
    let mut t = 0.0;
    run(&mut inst, &mut t, 1e-3, 30);
    let saved = inst.get_fmu_state().unwrap();
    let t_saved = t;
    let rated =
        edgt::fmi2::gearbox::variables::rated_input_torque(&edgt::model::Gearbox::reference());
    let continue_from = |inst: &mut InstanceCS, t: &mut f64| {
        run(inst, t, 1e-3, 10);
        set(inst, "input_torque", 1.03 * rated).unwrap();
        run(inst, t, 1e-3, 10);
        outputs(inst)
    };
    let a = continue_from(&mut inst, &mut t);
    assert!(inst.set_fmu_state(&saved).ok().is_ok());
    set(&mut inst, "input_torque", rated).unwrap();
    let mut t = t_saved;
    assert_eq!(bits(&continue_from(&mut inst, &mut t)), bits(&a));
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let mut other = start("averaged-state-other");
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    assert!(other.set_fmu_state(&restored).ok().is_ok());
    set(&mut other, "input_torque", rated).unwrap();
    let mut t = t_saved;
    assert_eq!(bits(&continue_from(&mut other, &mut t)), bits(&a));
}

/// The last step's envelope of a differential mesh less a thousandth of its force [N]: the
/// averaged model's envelope is the mean force plus the steady state's excursions (without a
/// steady state only the mean force's change within the step).
fn envelope_spread(inst: &mut fmi::fmi2::instance::InstanceCS) -> f64 {
    let m = "differential_external_1";
    let spread =
        get(inst, &format!("mesh_force_max_{m}")) - get(inst, &format!("mesh_force_min_{m}"));
    let force = get(inst, &format!("mesh_force_{m}")).abs();
    eprintln!("envelope spread {spread} N at a mean force of {force} N");
    spread - 1e-3 * force
}

/// Steps `steps` × 1 ms from `t`; returns the number of steps that ended with fmi2Warning.
fn warnings_over(inst: &mut fmi::fmi2::instance::InstanceCS, t: &mut f64, steps: usize) -> usize {
    let mut warnings = 0;
    for _ in 0..steps {
        let r = inst.do_step(*t, 1e-3, true).unwrap();
        warnings += usize::from(matches!(r, fmi::fmi2::Fmi2Res::Warning));
        *t += 1e-3;
    }
    warnings
}

/// From rest there is no steady state and the averaged FMU warns once; once the train turns
/// (free speed, rated torque, no load) the envelope returns without another warning.
#[test]
fn from_rest_the_warning_comes_once_and_the_envelope_returns() {
    let mut inst = new_instance("averaged-from-rest");
    inst.set_integer(&[vr("mesh_model"), vr("speed_mode")], &[1, 1])
        .unwrap();
    set(&mut inst, "initial_speed", 0.0).unwrap();
    set(&mut inst, "input_inertia", 20.0).unwrap();
    set(&mut inst, "output_inertia", 5000.0).unwrap();
    set(&mut inst, "load_torque", 0.0).unwrap();
    init(&mut inst);
    let mut t = 0.0;
    assert_eq!(warnings_over(&mut inst, &mut t, 1), 1, "from rest");
    assert_eq!(
        warnings_over(&mut inst, &mut t, 200),
        0,
        "turning: the envelope returns"
    );
    assert!(get(&mut inst, "input_speed") > 0.0);
    assert!(
        envelope_spread(&mut inst) > 0.0,
        "the envelope's mesh dynamics"
    );
}

/// A reversed torque at speed (prescribed, rated) loads the coast flank: the harmonic balance
/// takes either flank, so after the reversal's resolved stretch (the teeth cross the backlash
/// and strike, §16.8) the averaged FMU has an envelope again, without a warning.
#[test]
fn a_reversed_torque_keeps_the_envelope() {
    let gb = edgt::model::Gearbox::reference();
    let rated = edgt::fmi2::gearbox::variables::rated_input_torque(&gb);
    let mut inst = new_instance("averaged-reversed-torque");
    inst.set_integer(&[vr("mesh_model")], &[1]).unwrap();
    init(&mut inst);
    let mut t = 0.0;
    assert_eq!(warnings_over(&mut inst, &mut t, 20), 0, "rated ahead");
    assert!(envelope_spread(&mut inst) > 0.0, "drive flank");
    set(&mut inst, "input_torque", -rated).unwrap();
    assert_eq!(
        warnings_over(&mut inst, &mut t, 400),
        0,
        "the coast flank loaded"
    );
    assert!(get(&mut inst, "mesh_force_differential_external_1") < 0.0);
    assert!(envelope_spread(&mut inst) > 0.0, "coast flank");
}

/// The averaged model never reports a contact-free envelope: through a torque ramp from rated
/// to −100 N·m in 50 ms (prescribed speed, both torques ramped) every mesh's envelope keeps the
/// sign of the flank its contact state names (drive: min ≥ 0, coast: max ≤ 0), also where the
/// steady state's excursion reaches below the mean force — it runs resolved there.
#[test]
fn the_averaged_envelopes_never_cross_the_flank_they_report() {
    let rated =
        edgt::fmi2::gearbox::variables::rated_input_torque(&edgt::model::Gearbox::reference());
    let mut inst = new_instance("averaged-envelope-flank");
    inst.set_integer(&[vr("mesh_model")], &[1]).unwrap();
    init(&mut inst);
    let ratio = get(&mut inst, "ratio");
    let meshes: Vec<String> = output_names()
        .into_iter()
        .filter_map(|n| n.strip_prefix("mesh_force_rms_").map(str::to_string))
        .collect();
    let mut t = 0.0;
    for k in 0..150 {
        let share = (k as f64 - 20.0).clamp(0.0, 50.0) / 50.0;
        let torque = rated + share * (-100.0 - rated);
        set(&mut inst, "input_torque", torque).unwrap();
        set(&mut inst, "load_torque", ratio * torque).unwrap();
        inst.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
        for m in &meshes {
            let mut state = [7];
            inst.get_integer(&[vr(&format!("contact_state_{m}"))], &mut state)
                .unwrap();
            let (lo, hi) = (
                get(&mut inst, &format!("mesh_force_min_{m}")),
                get(&mut inst, &format!("mesh_force_max_{m}")),
            );
            match state[0] {
                1 => assert!(lo >= 0.0, "t = {t}: {m} on the drive flank, min {lo} N"),
                -1 => assert!(hi <= 0.0, "t = {t}: {m} on the coast flank, max {hi} N"),
                _ => {}
            }
        }
    }
}
