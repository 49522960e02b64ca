//! The packaged FMU as a drivetrain component (through the `fmi` importer): from rest, through
//! a stop, astern; step-mean speeds; per-step mesh extremes; static forces; the calculated
//! ratio and train inertias.

use crate::importer;

use edgt::model::{Gearbox, ModelConfig, assemble};
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiInstance;
use importer::*;

fn free_start(inst: &mut InstanceCS, input_torque: f64) {
    inst.set_integer(&[vr("speed_mode")], &[1]).unwrap();
    for (name, value) in [
        ("initial_speed", 0.0),
        ("input_inertia", 20.0),
        ("output_inertia", 500.0),
        ("input_torque", input_torque),
        ("load_torque", 0.0),
    ] {
        set(inst, name, value).unwrap();
    }
    init(inst);
}

/// From rest (initial_speed = 0) the train runs up; with the torque reversed it stops and runs
/// astern — every step fmi2OK. The step-mean speeds are the angle increments over the step,
/// and the mean speeds keep the ratio once the wind-up has settled. Lossless (`losses` = 0), so
/// that J Ω' = i T_D is the closed form (the losses' energy balance through the same manoeuvre
/// is tests/model/losses.rs).
#[test]
fn from_rest_through_a_stop_to_astern() {
    let mut inst = new_instance("reversal");
    inst.set_integer(&[vr("losses")], &[0]).unwrap();
    let rated =
        edgt::fmi2::gearbox::variables::rated_input_torque(&edgt::model::Gearbox::reference());
    free_start(&mut inst, rated);
    let ratio = get(&mut inst, "ratio");
    let j = get(&mut inst, "train_inertia_output") + 500.0 + ratio * ratio * 20.0;
    let h = 1e-3;
    let mut t = 0.0;
    let mut previous = [
        get(&mut inst, "input_angle"),
        get(&mut inst, "output_angle"),
    ];
    let mut speeds = Vec::new();
    let mut history = vec![previous];
    for k in 0..600 {
        if k == 200 {
            set(&mut inst, "input_torque", -rated).unwrap();
        }
        inst.do_step(t, h, true).unwrap();
        t += h;
        let angles = [
            get(&mut inst, "input_angle"),
            get(&mut inst, "output_angle"),
        ];
        let means = [
            get(&mut inst, "input_speed_mean"),
            get(&mut inst, "output_speed_mean"),
        ];
        for i in 0..2 {
            let increment = (angles[i] - previous[i]) / h;
            assert!((means[i] - increment).abs() <= 1e-9 * increment.abs().max(1.0));
        }
        previous = angles;
        history.push(angles);
        speeds.push(means);
    }
    // The mean over the step ending at 0.2 s is the speed at 0.1995 s: J Ω' = i T_D exactly
    // (plus the elastic wind-up); then decelerating through zero.
    let peak = speeds[199][1];
    assert!(
        (peak / (ratio * rated / j * 0.1995) - 1.0).abs() < 1e-3,
        "{peak}"
    );
    assert!(speeds[599][1] < -0.9 * peak, "astern: {}", speeds[599][1]);
    // Over 50 ms the torsional ringing that the reversal excites averages out.
    for (a, b) in [(150, 200), (550, 600)] {
        let [d_in, d_out] = [0, 1].map(|i| history[b][i] - history[a][i]);
        assert!(
            (d_in / d_out / ratio - 1.0).abs() < 1e-3,
            "{d_in} / {d_out}"
        );
    }
    // The loaded flank follows the torque: negative static and mean forces astern.
    assert!(get(&mut inst, "static_mesh_force_differential") < 0.0);
    assert!(get(&mut inst, "mesh_force_max_differential_external_1") < 0.0);
    FmiInstance::terminate(&mut inst).unwrap();
}

/// Per-step extremes bracket the instantaneous force; the static forces are T/(N·r_b) at the
/// current input torque (set, not yet stepped: direct feedthrough).
#[test]
fn per_step_extremes_and_static_forces() {
    let mut inst = new_instance("extremes");
    init(&mut inst);
    let gb = Gearbox::reference();
    let sys = assemble(
        &gb,
        &ModelConfig::default(),
        &edgt::fmi2::gearbox::variables::default_operating_point(&gb),
    )
    .unwrap();
    let mut t = 0.0;
    for _ in 0..20 {
        inst.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
        for m in &sys.meshes {
            let f = get(&mut inst, &format!("mesh_force_{}", m.name));
            let max = get(&mut inst, &format!("mesh_force_max_{}", m.name));
            let min = get(&mut inst, &format!("mesh_force_min_{}", m.name));
            assert!(
                min <= f && f <= max && max > min,
                "{}: {min} {f} {max}",
                m.name
            );
        }
    }
    set(&mut inst, "input_torque", 1234.0).unwrap();
    let (fs1, fs2) = edgt::model::kinematics::static_mesh_forces(
        &gb,
        &sys.geometry[0],
        &sys.geometry[1],
        1234.0,
    );
    assert!((get(&mut inst, "static_mesh_force_differential") - fs1).abs() < 1e-9 * fs1);
    assert!((get(&mut inst, "static_mesh_force_encased") - fs2).abs() < 1e-9 * fs2);
    let mut loss = [7];
    inst.get_integer(&[vr("contact_loss")], &mut loss).unwrap();
    assert_eq!(loss, [0], "no contact loss at rated load and speed");
    FmiInstance::terminate(&mut inst).unwrap();
}

/// At zero torque the transmission error shakes the unloaded teeth apart (rattle inside the
/// backlash): contact_loss says so, the teeth fly free (contact_state 0) and strike again
/// (impacts), and no flank pulls: the drive flank's force is never negative, and the coast
/// flank, a backlash away, is not reached by the 1 µm error.
#[test]
fn rattle_at_zero_torque_is_contact_loss() {
    let mut inst = new_instance("rattle");
    // Lossless: the rattle of the error alone (with the losses the films' drag needs a driving
    // torque at zero torque and leans the teeth on the flank that gives it).
    inst.set_integer(&[vr("losses")], &[0]).unwrap();
    set(&mut inst, "input_torque", 0.0).unwrap();
    set(&mut inst, "load_torque", 0.0).unwrap();
    init(&mut inst);
    let meshes: Vec<String> = output_names()
        .into_iter()
        .filter_map(|n| n.strip_prefix("mesh_force_rms_").map(str::to_string))
        .collect();
    assert_eq!(meshes.len(), 16);
    let (mut loss, mut free, mut t) = ([0], 0, 0.0);
    for _ in 0..10 {
        inst.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
        let mut any = [0];
        inst.get_integer(&[vr("contact_loss")], &mut any).unwrap();
        loss[0] |= any[0];
        for m in &meshes {
            let mut state = [7];
            inst.get_integer(&[vr(&format!("contact_state_{m}"))], &mut state)
                .unwrap();
            assert!((0..=1).contains(&state[0]), "{m}: {}", state[0]);
            free += usize::from(state[0] == 0);
            assert!(get(&mut inst, &format!("mesh_force_min_{m}")) >= 0.0, "{m}");
        }
    }
    assert_eq!(loss, [1]);
    assert!(free > 0, "no mesh was free at a step end");
    let mut impacts = [0, 0];
    inst.get_integer(
        &[vr("impacts_differential"), vr("impacts_encased")],
        &mut impacts,
    )
    .unwrap();
    assert!(impacts[0] > 0 && impacts[1] > 0, "{impacts:?}");
    FmiInstance::terminate(&mut inst).unwrap();
}

/// ratio, train_inertia_input and train_inertia_output are calculated parameters: the
/// library's values, readable, not settable.
#[test]
fn calculated_parameters() {
    let mut inst = new_instance("calculated");
    let gb = Gearbox::reference();
    let sys = assemble(
        &gb,
        &ModelConfig::default(),
        &edgt::fmi2::gearbox::variables::default_operating_point(&gb),
    )
    .unwrap();
    let i = sys.ratios.overall;
    let j = sys.rigid_body_inertia();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    assert_eq!(get(&mut inst, "ratio"), i);
    assert_eq!(get(&mut inst, "train_inertia_output"), j);
    assert!((get(&mut inst, "train_inertia_input") - j / (i * i)).abs() < 1e-15 * j);
    assert!(is_error(set(&mut inst, "ratio", 2.0)));
    assert!(last_message("calculated").contains("calculated parameter"));
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
}

/// A start astern: negative initial_speed with astern torques (prescribed speed) runs with the
/// mirrored model; the speeds and the loaded-flank forces are negative.
#[test]
fn a_start_astern() {
    let mut inst = new_instance("astern");
    let rated =
        edgt::fmi2::gearbox::variables::rated_input_torque(&edgt::model::Gearbox::reference());
    let ratio = edgt::model::kinematics::Ratios::new(&Gearbox::reference()).overall;
    let omega = -3000.0 * std::f64::consts::PI / 30.0;
    for (name, value) in [
        ("initial_speed", omega),
        ("input_torque", -rated),
        ("load_torque", -ratio * rated),
    ] {
        set(&mut inst, name, value).unwrap();
    }
    init(&mut inst);
    let mut t = 0.0;
    for _ in 0..20 {
        inst.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
    }
    assert!((get(&mut inst, "input_speed_mean") / omega - 1.0).abs() < 1e-3);
    assert!((get(&mut inst, "output_torque") / (-ratio * rated) - 1.0).abs() < 0.05);
    assert!(get(&mut inst, "mesh_force_max_differential_external_1") < 0.0);
    FmiInstance::terminate(&mut inst).unwrap();
}

/// A torque step moves the step-mean input speed in the torque's sense from the first step on,
/// both ways, at communication steps of 1e-4 and 1e-3 s, in both mesh models, also through a
/// reversal of the loaded flank. (The re-assembly that a step triggers moves the elastic state
/// quasi-statically; that shift is not shaft rotation and was once read as a wrong-way speed
/// spike of the first step.) Expected values: in the first 1e-4 s the input inertia alone takes
/// the torque step — the torsional mode behind it (the 12 kg·m² on the sun's mesh stiffness)
/// has a period of about 4 ms — so the mean speed of that step moves by ΔT h / (2 J_in)
/// (within 10 %).
#[test]
fn a_torque_step_moves_the_step_mean_speed_its_own_way() {
    let ratio = edgt::model::kinematics::Ratios::new(&Gearbox::reference()).overall;
    let (j_in, rated_speed) = (12.0, 100.0 * std::f64::consts::PI);
    for mesh_model in [0, 1] {
        for h in [1e-4, 1e-3] {
            for (before, after) in [(3183.0, 2000.0), (2000.0, 3183.0), (3183.0, -100.0)] {
                let mut inst = new_instance("torque-step");
                inst.set_integer(&[vr("speed_mode"), vr("mesh_model")], &[1, mesh_model])
                    .unwrap();
                for (name, value) in [
                    ("initial_speed", rated_speed),
                    ("input_inertia", j_in),
                    ("output_inertia", 2500.0),
                    ("input_torque", before),
                    ("load_torque", before * ratio),
                ] {
                    set(&mut inst, name, value).unwrap();
                }
                init(&mut inst);
                let mut t = 0.0;
                run(&mut inst, &mut t, h, 3);
                let mut previous = get(&mut inst, "input_speed_mean");
                set(&mut inst, "input_torque", after).unwrap();
                let sense = (after - before).signum();
                let case = format!("mesh_model {mesh_model}, h {h}, {before} -> {after} N·m");
                for k in 0..5 {
                    inst.do_step(t, h, true).unwrap();
                    t += h;
                    let mean = get(&mut inst, "input_speed_mean");
                    assert!(
                        (mean - previous) * sense > 0.0,
                        "{case}: step {k} moved the mean speed by {}",
                        mean - previous
                    );
                    // Not through the reversal: there the model's coast flank takes over the
                    // mesh deflection at once (docs/model.md §15.3), a jolt of its own.
                    if k == 0 && h == 1e-4 && after > 0.0 {
                        let expected = (after - before) * h / (2.0 * j_in);
                        assert!(
                            ((mean - previous) / expected - 1.0).abs() < 0.1,
                            "{case}: {} against ΔT h/(2 J_in) = {expected}",
                            mean - previous
                        );
                    }
                    previous = mean;
                }
            }
        }
    }
}

/// A worn mesh (`mesh_backlash_{mesh}`): in a reversal of both torques from rated to −rated at
/// the rated speed (prescribed), the teeth of every mesh cross their backlash before the coast
/// flank carries; with 3 µm more backlash than the stage's (less than the meshes' deflection
/// under the load, about 5.5 µm, so it comes to carry too) the worn mesh reaches its coast flank
/// later than without, the others of its group at most one communication step apart from their
/// own times without (0 = the stage's backlash). A value below 10 µm is refused at the start.
#[test]
fn a_worn_mesh_crosses_its_larger_backlash_later() {
    let group: Vec<String> = output_names()
        .into_iter()
        .filter_map(|n| n.strip_prefix("mesh_force_rms_").map(str::to_string))
        .filter(|m| m.starts_with("encased_internal_"))
        .collect();
    assert_eq!(group.len(), 5);
    let worn = "encased_internal_3";
    let arrivals = |extra: f64| {
        let mut inst = new_instance("worn");
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
        let stage = get(&mut inst, "backlash_encased");
        assert_eq!(get(&mut inst, &format!("mesh_backlash_{worn}")), 0.0);
        if extra > 0.0 {
            set(&mut inst, &format!("mesh_backlash_{worn}"), stage + extra).unwrap();
        }
        FmiInstance::exit_initialization_mode(&mut inst).unwrap();
        let (rated, load) = (
            get(&mut inst, "input_torque"),
            get(&mut inst, "load_torque"),
        );
        let mut t = 0.0;
        for _ in 0..20 {
            inst.do_step(t, 1e-4, true).unwrap();
            t += 1e-4;
        }
        set(&mut inst, "input_torque", -rated).unwrap();
        set(&mut inst, "load_torque", -load).unwrap();
        // Communication steps of 10 µs: the extra 3 µm take a few tens of µs to cross.
        let h = 1e-5;
        let mut arrival = vec![f64::NAN; group.len()];
        for _ in 0..1000 {
            inst.do_step(t, h, true).unwrap();
            t += h;
            for (m, a) in group.iter().zip(arrival.iter_mut()) {
                let mut state = [7];
                inst.get_integer(&[vr(&format!("contact_state_{m}"))], &mut state)
                    .unwrap();
                if state[0] == -1 && a.is_nan() {
                    *a = t;
                }
            }
            if arrival.iter().all(|a| !a.is_nan()) {
                break;
            }
        }
        assert!(arrival.iter().all(|a| !a.is_nan()), "{arrival:?}");
        FmiInstance::terminate(&mut inst).unwrap();
        arrival
    };
    let (base, with) = (arrivals(0.0), arrivals(3e-6));
    let k = group.iter().position(|m| m == worn).unwrap();
    assert!(
        with[k] > base[k] + 1.5e-5,
        "worn: {} s, before {} s",
        with[k],
        base[k]
    );
    for j in (0..group.len()).filter(|&j| j != k) {
        assert!(
            (with[j] - base[j]).abs() < 1.5e-5,
            "{}: {base:?} {with:?}",
            group[j]
        );
    }
    let mut bad = new_instance("worn-bad");
    FmiInstance::enter_initialization_mode(&mut bad, None, 0.0, None).unwrap();
    set(&mut bad, &format!("mesh_backlash_{worn}"), 1e-6).unwrap();
    assert!(FmiInstance::exit_initialization_mode(&mut bad).is_err());
}
