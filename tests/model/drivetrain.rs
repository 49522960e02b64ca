//! The gearbox as a drivetrain component: torques that act continuously, speed-dependent terms
//! without steps, attached shaft-line inertias, start from rest, stop and reversal. Checks
//! against closed forms (linearity of the static solution, the quasi-static response, the
//! rigid-body torque and energy balance, Rayleigh's monotonicity) and, in `mod regression`,
//! against the values of the previous version for constant torques.

use edgt::model::dofs::THETA;
use edgt::model::{
    CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport, StageId, System, assemble,
    modes,
};
use edgt::solve::integrator::{Settings, Simulator, SpeedMode, StepView};
use std::f64::consts::PI;

fn reference() -> Gearbox {
    Gearbox::reference()
}

fn rated(gb: &Gearbox, rpm: f64) -> OperatingPoint {
    OperatingPoint::from_power(gb, rpm, 1.0e6)
}

fn free() -> Settings {
    Settings {
        speed_mode: SpeedMode::Free,
        ..Settings::default()
    }
}

/// Hann-weighted means over `window` of every mesh force and of the output torque.
fn means(sim: &mut Simulator, window: f64) -> (Vec<f64>, f64) {
    let t0 = sim.time();
    let sys = sim.system().clone();
    let m = sys.meshes.len();
    let (mut w, mut f, mut torque) = (0.0, vec![0.0; m], 0.0);
    sim.advance(window, |v| {
        let x = (PI * (v.time - t0) / window).sin().powi(2);
        w += x;
        for (s, fj) in f.iter_mut().zip(v.mesh_forces) {
            *s += x * fj;
        }
        torque += x * output_torque(&sys, v);
    })
    .unwrap();
    (f.iter().map(|s| s / w).collect(), torque / w)
}

fn output_torque(sys: &System, v: &StepView) -> f64 {
    sys.output_torque(v.displacement.as_slice(), v.velocity.as_slice())
}

/// (input, output) shaft speeds: rigid-body rotation plus the elastic part.
fn shaft_speeds(sys: &System, v: &StepView) -> [f64; 2] {
    let l = &sys.layout;
    [
        sys.ratios.overall * v.carrier_speed + v.velocity[l.sun1 + THETA],
        v.carrier_speed + v.velocity[l.carrier + THETA],
    ]
}

/// Shaft angles of the simulator now.
fn shaft_angles(sim: &Simulator) -> [f64; 2] {
    let sys = sim.system();
    let (l, d) = (&sys.layout, sim.displacement());
    [
        sys.ratios.overall * sim.carrier_angle() + d[l.sun1 + THETA],
        sim.carrier_angle() + d[l.carrier + THETA],
    ]
}

/// A master's explicit coupling: every `dt` the propeller torque k·ω|ω| from the step-mean
/// output speed, the input torque from `engine(t)`; `observe` sees every internal step.
fn propeller_loop(
    sim: &mut Simulator,
    k: f64,
    engine: impl Fn(f64) -> f64,
    dt: f64,
    steps: usize,
    mut observe: impl FnMut(&System, &StepView, f64, f64),
) {
    let mut omega_out = sim.carrier_speed();
    for _ in 0..steps {
        let (td, tl) = (engine(sim.time()), k * omega_out * omega_out.abs());
        sim.set_torques(td, tl).unwrap();
        let before = shaft_angles(sim);
        let sys = sim.system().clone();
        sim.advance(dt, |v| observe(&sys, v, td, tl)).unwrap();
        omega_out = (shaft_angles(sim)[1] - before[1]) / dt;
    }
}

/// A balanced +0.5 % torque step moves the mean output torque and every mean mesh force by
/// 0.5 %: the static solution is linear in the torques (F_s = T/(N r_b), docs/model.md §8), and
/// the step acts at once, without a re-assembly.
#[test]
fn a_small_torque_step_reaches_every_mesh() {
    let gb = reference();
    let op = rated(&gb, 3000.0);
    let mut sim = Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
    sim.advance(0.3, |_| {}).unwrap();
    let (before, torque_before) = means(&mut sim, 0.2);
    sim.set_torques(1.005 * op.input_torque, 1.005 * op.load_torque)
        .unwrap();
    sim.advance(0.3, |_| {}).unwrap();
    let (after, torque_after) = means(&mut sim, 0.2);
    assert_eq!(sim.reassemblies(), 0, "a 0.5 % step needs no re-assembly");
    eprintln!(
        "torque step: output torque ratio {}",
        torque_after / torque_before
    );
    assert!(
        (torque_after / torque_before - 1.005).abs() < 2e-4,
        "output torque ratio {}",
        torque_after / torque_before
    );
    for (j, (a, b)) in after.iter().zip(&before).enumerate() {
        assert!((a / b - 1.005).abs() < 2e-4, "mesh {j}: ratio {}", a / b);
    }
}

/// A balanced ±1.5 % torque ripple at 20 Hz appears in every mesh force with the quasi-static
/// amplitude 0.015·F_s: 20 Hz lies far below the lowest elastic mode (183 Hz at 3000 r/min),
/// where the dynamic amplification 1/(1 − (20/183)²) = 1.012 stays inside the ±5 % asked.
#[test]
fn a_torque_ripple_appears_quasi_statically_in_the_mesh_forces() {
    let gb = reference();
    let op = rated(&gb, 3000.0);
    let mut sim = Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
    let f = 20.0;
    let dt: f64 = 1e-4;
    let ripple = |t: f64| 1.0 + 0.015 * (2.0 * PI * f * t).sin();
    let sys = sim.system().clone();
    let m = sys.meshes.len();
    let (settle, window): (f64, f64) = (0.5, 0.5);
    let (mut s, mut c, mut torque_s) = (vec![0.0; m], vec![0.0; m], 0.0);
    let mut n = 0.0;
    for _ in 0..((settle + window) / dt).round() as usize {
        // Piecewise-linear torques between the control instants (exact ramps).
        let (t0, t1) = (sim.time(), sim.time() + dt);
        let (a0, a1) = (ripple(t0), ripple(t1));
        sim.set_torque_ramps(
            a0 * op.input_torque,
            a0 * op.load_torque,
            (a1 - a0) / dt * op.input_torque,
            (a1 - a0) / dt * op.load_torque,
        )
        .unwrap();
        sim.advance(dt, |v| {
            if v.time > settle {
                let (sn, cs) = (2.0 * PI * f * v.time).sin_cos();
                for j in 0..m {
                    s[j] += sn * v.mesh_forces[j];
                    c[j] += cs * v.mesh_forces[j];
                }
                torque_s += sn * output_torque(&sys, v);
                n += 1.0;
            }
        })
        .unwrap();
    }
    for (j, mesh) in sys.meshes.iter().enumerate() {
        let amplitude = 2.0 * (s[j] * s[j] + c[j] * c[j]).sqrt() / n;
        let expected = 0.015 * mesh.static_force;
        assert!(
            (amplitude / expected - 1.0).abs() < 0.05,
            "{}: {amplitude} N against {expected} N",
            mesh.name
        );
    }
    let torque_amplitude = 2.0 * torque_s / n;
    eprintln!(
        "ripple: output torque amplitude / quasi-static {}",
        torque_amplitude / (0.015 * op.load_torque)
    );
    assert!((torque_amplitude / (0.015 * op.load_torque) - 1.0).abs() < 0.05);
}

/// A run-up from 30 % to 100 % speed against a propeller (T_L = k·ω|ω|, explicit coupling at
/// 1e-4 s as a master would do) ends in power balance, P_in = P_out within 1e-4 (the model is
/// lossless in the mean), and the re-assemblies on the way leave no step in the output torque
/// beyond the step-to-step change of the run itself; a step-halved run agrees.
#[test]
fn a_run_up_ends_in_power_balance_without_steps_at_reassemblies() {
    let gb = reference();
    let op = rated(&gb, 3000.0);
    let omega = op.input_speed / edgt::model::kinematics::Ratios::new(&gb).overall;
    let k = op.load_torque / (omega * omega);
    let start = OperatingPoint {
        input_speed: 0.3 * op.input_speed,
        input_torque: op.input_torque,
        load_torque: 0.09 * op.load_torque,
    };
    let run = |steps_per_period: usize| {
        let settings = Settings {
            steps_per_period,
            ..free()
        };
        let mut sim = Simulator::new(&gb, &ModelConfig::default(), settings, &start).unwrap();
        let (mut jump, mut jump_at_reassembly, mut last) = (0.0_f64, 0.0_f64, None::<f64>);
        let mut samples = Vec::new();
        let mut next_sample = 0.0;
        propeller_loop(
            &mut sim,
            k,
            |_| op.input_torque,
            1e-4,
            4000,
            |sys, v, _, _| {
                let torque = output_torque(sys, v);
                if let Some(l) = last {
                    let step: f64 = (torque - l).abs();
                    if v.reassembled {
                        jump_at_reassembly = jump_at_reassembly.max(step);
                    } else {
                        jump = jump.max(step);
                    }
                }
                last = Some(torque);
                if v.time >= next_sample - 1e-12 {
                    samples.push(shaft_speeds(sys, v)[0]);
                    next_sample += 1e-3;
                }
            },
        );
        (sim, jump, jump_at_reassembly, samples)
    };
    let (mut sim, jump, jump_at_reassembly, samples) = run(16);
    assert!(sim.reassemblies() > 100, "{}", sim.reassemblies());
    assert!(
        jump_at_reassembly <= jump,
        "output torque steps by {jump_at_reassembly} N·m at a re-assembly, at most {jump} N·m otherwise"
    );
    let (_, _, _, fine) = run(32);
    for (a, b) in samples.iter().zip(&fine) {
        assert!((a - b).abs() < 1e-4 * op.input_speed, "{a} vs {b}");
    }
    // Settled at rated speed: power in = power out (Hann-weighted means over 0.1 s).
    let sys = sim.system().clone();
    let omega_end = sim.carrier_speed();
    assert!(
        (omega_end / omega - 1.0).abs() < 1e-3,
        "{omega_end} vs {omega}"
    );
    let tl = k * omega_end * omega_end;
    sim.set_torques(op.input_torque, tl).unwrap();
    let (t0, window) = (sim.time(), 0.1);
    let (mut p_in, mut p_out, mut w) = (0.0, 0.0, 0.0);
    sim.advance(window, |v| {
        let x = (PI * (v.time - t0) / window).sin().powi(2);
        let [w_in, w_out] = shaft_speeds(&sys, v);
        p_in += x * op.input_torque * w_in;
        p_out += x * output_torque(&sys, v) * w_out;
        w += x;
    })
    .unwrap();
    let balance = (p_in - p_out) / p_in;
    eprintln!(
        "run-up: {} re-assemblies, largest step {jump} N·m, at a re-assembly {jump_at_reassembly} N·m, power balance {balance:e}",
        sim.reassemblies()
    );
    assert!(balance.abs() < 1e-4, "|P_in − P_out|/P = {balance:e}");
}

/// From rest (initial speed 0) under a constant torque the train speeds up exactly as
/// J·Ω' = i·T_D − T_L (the trapezoidal rule is exact for constant torques) through the
/// low-speed hold of the oil film, and the sun's mean mesh forces carry the input torque less
/// the sun's own inertia torque: Σ F_sp·r_b = T_D − I_s1·i·Ω' (d'Alembert, quasi-static).
#[test]
fn a_start_from_rest_follows_the_torque_balance() {
    let gb = reference();
    let op = rated(&gb, 3000.0);
    let rest = OperatingPoint {
        input_speed: 0.0,
        input_torque: op.input_torque,
        load_torque: 0.0,
    };
    let mut sim = Simulator::new(&gb, &ModelConfig::default(), free(), &rest).unwrap();
    let sys = sim.system().clone();
    let j = sim.reduced_inertia();
    let ratio = sys.ratios.overall;
    let accel = ratio * op.input_torque / j;
    sim.advance(0.05, |_| {}).unwrap();
    let (forces, _) = means(&mut sim, 0.05);
    let expected = accel * 0.1;
    assert!(
        (sim.carrier_speed() - expected).abs() < 1e-9 * expected,
        "{} vs {expected}",
        sim.carrier_speed()
    );
    let sun = &sys.layout;
    let i_sun = sys.mass[(sun.sun1 + THETA, sun.sun1 + THETA)];
    let rb = sys.geometry[0].sun_base_radius;
    let sum: f64 = sys
        .mesh_group(StageId::Differential, edgt::model::MeshKind::External)
        .iter()
        .map(|&m| forces[m])
        .sum();
    let expected = (op.input_torque - i_sun * ratio * accel) / rb;
    eprintln!("from rest: Σ F_sp / expected = {}", sum / expected);
    assert!(
        (sum / expected - 1.0).abs() < 2e-3,
        "Σ F_sp = {sum} N, expected {expected} N"
    );
    assert!(sim.reassemblies() > 10);
}

/// Crash stop: full ahead against a propeller, then the engine torque reversed. The train
/// stops and runs astern without an error; the mean speeds keep the ratio i, the mean
/// mesh forces change sign with the torque, and the work of the shaft torques equals the
/// change of the rigid-body kinetic energy up to what the elastic motion stores and dissipates.
#[test]
fn a_crash_stop_reverses_the_train() {
    let gb = reference();
    let op = rated(&gb, 3000.0);
    let omega = op.input_speed / edgt::model::kinematics::Ratios::new(&gb).overall;
    let k = op.load_torque / (omega * omega);
    let mut sim = Simulator::new(&gb, &ModelConfig::default(), free(), &op).unwrap();
    let j = sim.reduced_inertia();
    let ratio = sim.system().ratios.overall;
    let omega0 = sim.carrier_speed();
    let (mut work, mut gross) = (0.0, 0.0);
    let mut previous = 0.0;
    let mut ext1 = Vec::new();
    let td_astern = -op.input_torque;
    let dt = 1e-4;
    let mut omega_out = omega0;
    let mut angles = vec![shaft_angles(&sim)];
    for step in 0..4000 {
        let td = if step < 500 {
            op.input_torque
        } else {
            td_astern
        };
        let tl = k * omega_out * omega_out.abs();
        sim.set_torques(td, tl).unwrap();
        let before = shaft_angles(&sim);
        let sys = sim.system().clone();
        let (mut sum, mut n) = (0.0, 0.0);
        sim.advance(dt, |v| {
            let [w_in, w_out] = shaft_speeds(&sys, v);
            let h = v.time - previous;
            previous = v.time;
            work += h * (td * w_in - tl * w_out);
            gross += h * (td * w_in).abs() + h * (tl * w_out).abs();
            sum += v.mesh_forces[0];
            n += 1.0;
        })
        .unwrap();
        let after = shaft_angles(&sim);
        omega_out = (after[1] - before[1]) / dt;
        angles.push(after);
        ext1.push((td, sum / n));
    }
    assert!(
        sim.carrier_speed() < -0.9 * omega,
        "astern: {}",
        sim.carrier_speed()
    );
    // The ratio holds for the mean speeds over 20 ms ahead and astern (the reversal excites the
    // lightly damped 183 Hz torsional mode, which shorter means would see).
    for (a, b) in [(300, 500), (3800, 4000)] {
        let [d_in, d_out] = [0, 1].map(|k| angles[b][k] - angles[a][k]);
        assert!(
            (d_in / d_out / ratio - 1.0).abs() < 1e-3,
            "{d_in} / {d_out}"
        );
    }
    // Quasi-static phases: the mean sun mesh force has the sign of the input torque.
    for (td, f) in &ext1[100..500] {
        assert!(td * f > 0.0);
    }
    for (td, f) in &ext1[3000..] {
        assert!(td * f > 0.0);
    }
    let kinetic = 0.5 * j * (sim.carrier_speed().powi(2) - omega0 * omega0);
    eprintln!("crash stop: work {work} J, kinetic {kinetic} J, gross {gross} J");
    // What the elastic motion stores (about 1 J at rated torque) or dissipates (never negative).
    let rest = work - kinetic;
    assert!(
        rest > -5.0 && rest < 1e-4 * gross,
        "work {work} J, kinetic energy change {kinetic} J (gross {gross} J)"
    );
}

/// Attached shaft-line inertias join the rigid-body rotation exactly (J = J_train + i²·J_in +
/// J_out) and can only lower the natural frequencies (Rayleigh's monotonicity: adding mass to a
/// conservative system lowers every eigenvalue in order; spring supports keep K symmetric).
#[test]
fn attached_inertias_join_the_rotation_and_lower_the_modes() {
    let gb = reference();
    let op = rated(&gb, 3000.0);
    let springs = ModelConfig {
        planet_support: PlanetSupport::Spring,
        carrier_support: CarrierSupport::Spring,
        ..ModelConfig::default()
    };
    let bare = assemble(&gb, &springs, &op).unwrap();
    let with = ModelConfig {
        input_inertia: 20.0,
        output_inertia: 5000.0,
        ..springs
    };
    let loaded = assemble(&gb, &with, &op).unwrap();
    let i = bare.ratios.overall;
    let expected = bare.rigid_body_inertia() + i * i * 20.0 + 5000.0;
    assert!((loaded.rigid_body_inertia() / expected - 1.0).abs() < 1e-12);
    let f0 = modes::natural_frequencies(&bare).unwrap();
    let f1 = modes::natural_frequencies(&loaded).unwrap();
    assert_eq!(f0.len(), f1.len());
    for (a, b) in f1.iter().zip(&f0).skip(1) {
        assert!(
            *a <= b * (1.0 + 1e-9),
            "{a} Hz with inertias, {b} Hz without"
        );
    }
    assert!(
        f1[1] < 0.9 * f0[1],
        "the lowest elastic mode drops: {} → {}",
        f0[1],
        f1[1]
    );
    // Damping of the gearbox itself is unchanged (it belongs to the gearbox, not the shaft line).
    assert_eq!(bare.damping, loaded.damping);
}

/// The oil-film coefficients pass continuously through a standstill and mirror for reversed
/// rotation (short-bearing theory: reversing the journal mirrors the film, docs/model.md §7.5).
#[test]
fn bearing_coefficients_are_continuous_through_zero_and_mirror_astern() {
    let gb = reference();
    let config = ModelConfig::default();
    let at = |rpm: f64, torque: f64| {
        assemble(
            &gb,
            &config,
            &OperatingPoint {
                input_speed: edgt::model::kinematics::rpm_to_rad_s(rpm),
                input_torque: torque,
                load_torque: 0.0,
            },
        )
        .unwrap()
    };
    let (a, b) = (at(1e-6, 1000.0), at(-1e-6, 1000.0));
    for (x, y) in a.planet_bearings.iter().zip(&b.planet_bearings) {
        let scale = x.k.abs().max();
        assert!((x.k - y.k).abs().max() < 1e-6 * scale);
        assert!((x.d - y.d).abs().max() < 1e-6 * x.d.abs().max());
    }
    assert!(
        (a.stiffness.clone() - b.stiffness.clone()).abs().max() < 1e-6 * a.stiffness.abs().max()
    );
    // Well above the hold, astern with astern torque mirrors ahead with ahead torque: the
    // rotation-invariant skew part of every planet bearing changes sign, the trace stays.
    let (ahead, astern) = (at(3000.0, 3183.0), at(-3000.0, -3183.0));
    for (x, y) in ahead.planet_bearings.iter().zip(&astern.planet_bearings) {
        let skew = |k: &nalgebra::Matrix2<f64>| 0.5 * (k[(1, 0)] - k[(0, 1)]);
        assert!((x.k.trace() - y.k.trace()).abs() < 1e-9 * x.k.trace().abs());
        assert!((skew(&x.k) + skew(&y.k)).abs() < 1e-9 * skew(&x.k).abs());
    }
}

/// Regression: for constant torques and a prescribed speed the results equal those of the
/// version before the drivetrain work (values from `edgt simulate --speed N --duration 0.3
/// --settle 0.1 --json` of that version; mean and RMS of the first three meshes).
mod regression {
    use super::*;
    use edgt::solve::metrics::Accumulator;

    #[test]
    fn constant_torque_results_are_unchanged() {
        let cases: [(f64, [[f64; 2]; 3]); 3] = include!("../data/prescribed_regression.in");
        let gb = reference();
        for (rpm, expected) in cases {
            let op = rated(&gb, rpm);
            let mut sim =
                Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
            let sys = sim.system().clone();
            let mut acc = Accumulator::new(&sys);
            let (settle, duration) = (0.1, 0.3);
            sim.advance(duration, |v| {
                if v.time >= settle {
                    let x = (v.time - settle) / (duration - settle);
                    acc.add(v.mesh_forces, (PI * x).sin().powi(2));
                }
            })
            .unwrap();
            let stats = acc.finish(&sys);
            for (s, [mean, rms]) in stats.iter().zip(expected) {
                assert!(
                    (s.mean / mean - 1.0).abs() < 1e-9,
                    "{rpm}: {} mean {} vs {mean}",
                    s.name,
                    s.mean
                );
                assert!(
                    (s.rms / rms - 1.0).abs() < 1e-9,
                    "{rpm}: {} rms {} vs {rms}",
                    s.name,
                    s.rms
                );
            }
        }
    }
}

/// Astern with astern torque is the mirror image of ahead: reflecting the plane turns the train
/// the other way, loads the other (coast) flank of every symmetric tooth, mirrors every
/// oil film and maps the planet at ψ to the one at −ψ. The model reproduces it: every mesh force
/// of the astern run is minus the ahead force of the mirrored planet, at every step.
#[test]
fn astern_is_the_mirror_image_of_ahead() {
    let gb = reference();
    let ahead = rated(&gb, 3000.0);
    let astern = OperatingPoint {
        input_speed: -ahead.input_speed,
        input_torque: -ahead.input_torque,
        load_torque: -ahead.load_torque,
    };
    let history = |op: &OperatingPoint| {
        let mut sim =
            Simulator::new(&gb, &ModelConfig::default(), Settings::default(), op).unwrap();
        let mut forces = Vec::new();
        sim.advance(0.05, |v| forces.push(v.mesh_forces.to_vec()))
            .unwrap();
        (forces, sim.system().clone())
    };
    let (a, sys) = history(&ahead);
    let (b, _) = history(&astern);
    assert_eq!(a.len(), b.len());
    let mirror = |j: usize| crate::common::mirror_mesh(&gb, j);
    let scale = a.iter().flatten().fold(0.0_f64, |m, f| m.max(f.abs()));
    let mut worst = 0.0_f64;
    for (fa, fb) in a.iter().zip(&b) {
        for j in 0..sys.meshes.len() {
            worst = worst.max((fb[mirror(j)] + fa[j]).abs());
        }
    }
    eprintln!("mirror: worst difference {worst:e} N of {scale:e} N");
    assert!(worst < 1e-9 * scale, "worst difference {worst} N");
}
