//! The averaged mesh model (`MeshModel::Averaged`): mean mesh stiffness, no mesh-frequency
//! excitation, advanced exactly by the matrix exponential. Checks against closed forms (the
//! static solution, the rigid-body torque balance, exactness in the step size) in `mod
//! literature`, and against the resolved model in the drivetrain scenarios in `mod resolved`
//! (the accuracy contract: speeds and output torque within 0.2 %, mean mesh forces within
//! 0.5 %).

use edgt::model::{CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport};
use edgt::solve::integrator::{MeshModel, Settings, Simulator, SpeedMode};

fn averaged(speed_mode: SpeedMode) -> Settings {
    Settings {
        speed_mode,
        mesh_model: MeshModel::Averaged,
        ..Settings::default()
    }
}

fn rated(gb: &Gearbox, rpm: f64) -> OperatingPoint {
    OperatingPoint::from_power(gb, rpm, 1.0e6)
}

/// A master's explicit coupling every `dt`: the input torque from `engine(t)`, the propeller
/// torque k·ω|ω| from the step-mean output speed. Per step: (mean output-shaft speed, mean
/// output torque, mean mesh forces over the step's internal steps).
type StepMeans = (f64, f64, Vec<f64>);

fn propeller_run(
    sim: &mut Simulator,
    k: f64,
    engine: impl Fn(f64) -> f64,
    dt: f64,
    steps: usize,
) -> Vec<StepMeans> {
    // The output shaft's rotation, the re-assembly transfers left out (the FMU's step-mean
    // speed): at a flank change the averaged model's transfer moves the shafts by the backlash.
    let output_angle = |sim: &Simulator| sim.shaft_angles()[1];
    let torque_now = |sim: &Simulator| {
        sim.system().output_torque_at(
            sim.displacement().as_slice(),
            sim.velocity().as_slice(),
            sim.carrier_speed(),
            sim.input_torque(),
        )
    };
    let mut omega = sim.carrier_speed();
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        sim.set_torques(engine(sim.time()), k * omega * omega.abs())
            .unwrap();
        let phi = output_angle(sim);
        let m = sim.system().meshes.len();
        let (mut n, mut forces) = (0.0, vec![0.0; m]);
        // The output torque's time mean over the step by the trapezoidal rule over the internal
        // steps, from the value at the step's start: the two models step at different
        // intervals (the averaged model ten times per coupling step, the resolved one hundreds),
        // and a mean of the step-end values alone lags by half an internal step — 0.05 ms,
        // which against the 45 Hz torsional swing of a run-up reads as 0.25 % of the peak.
        let t0 = sim.time();
        let mut last = (t0, torque_now(sim));
        let mut torque = 0.0;
        // Ten pieces per coupling step, so that the averaged model (one internal step per
        // piece) is sampled often enough for a step mean; the torques stay those of the step.
        for _ in 0..10 {
            sim.advance(dt / 10.0, |v| {
                n += 1.0;
                let x = v.system.output_torque_at(
                    v.displacement.as_slice(),
                    v.velocity.as_slice(),
                    v.carrier_speed,
                    v.input_torque,
                );
                torque += 0.5 * (x + last.1) * (v.time - last.0);
                last = (v.time, x);
                for (s, f) in forces.iter_mut().zip(v.mesh_forces) {
                    *s += f;
                }
            })
            .unwrap();
        }
        omega = (output_angle(sim) - phi) / dt;
        forces.iter_mut().for_each(|f| *f /= n);
        out.push((omega, torque / (sim.time() - t0), forces));
    }
    out
}

mod literature {
    use super::*;

    /// From the static solution at balanced constant torques the averaged model stays there:
    /// every mesh force equals its static value F_s = T/(N r_b) (docs/model.md §8: the static
    /// solution is the equilibrium of the mean system, which is exactly the averaged model).
    #[test]
    fn it_rests_at_the_static_solution() {
        let gb = Gearbox::reference();
        for rpm in [500.0, 3000.0, 6000.0] {
            let op = rated(&gb, rpm);
            let mut sim = Simulator::new(
                &gb,
                &ModelConfig::default(),
                averaged(SpeedMode::Prescribed),
                &op,
            )
            .unwrap();
            sim.advance(0.5, |_| {}).unwrap();
            let sys = sim.system();
            for (m, f) in sys.meshes.iter().zip(sim.mesh_forces()) {
                assert!(
                    (f / m.static_force - 1.0).abs() < 1e-9,
                    "{rpm} r/min, {}: {f} against {}",
                    m.name,
                    m.static_force
                );
            }
        }
    }

    /// The step is exact for torques linear in time (first-order hold): one advance of 0.2 s in
    /// steps of 1 ms and the same interval in 50 advances of 4 ms (each in four 1 ms steps) or
    /// in 800 advances of 0.25 ms agree to round-off, through a torque ramp of ±30 %.
    #[test]
    fn the_step_size_does_not_change_the_answer() {
        let gb = Gearbox::reference();
        let op = rated(&gb, 3000.0);
        let run = |pieces: usize| {
            let mut sim = Simulator::new(
                &gb,
                &ModelConfig::default(),
                averaged(SpeedMode::Prescribed),
                &op,
            )
            .unwrap();
            let rate = 0.3 * op.input_torque / 0.2;
            sim.set_torque_ramps(op.input_torque, op.load_torque, rate, 0.0)
                .unwrap();
            let dt = 0.2 / pieces as f64;
            for _ in 0..pieces {
                sim.advance(dt, |_| {}).unwrap();
            }
            sim.mesh_forces().to_vec()
        };
        let one = run(1);
        for pieces in [50, 800] {
            for (a, b) in run(pieces).iter().zip(&one) {
                assert!((a - b).abs() < 1e-9 * b.abs(), "{pieces}: {a} vs {b}");
            }
        }
    }

    /// Free speed under unbalanced constant torques: the rigid body follows
    /// J Ω' = i T_D − T_L exactly (Newton's second law for the reduced rotation), and after
    /// the transient the mesh forces are the static ones of the accelerating train.
    #[test]
    fn the_rigid_body_follows_the_torque_balance() {
        let gb = Gearbox::reference();
        let op = rated(&gb, 3000.0);
        let mut sim =
            Simulator::new(&gb, &ModelConfig::default(), averaged(SpeedMode::Free), &op).unwrap();
        let (td, tl) = (op.input_torque, 0.9 * op.load_torque);
        sim.set_torques(td, tl).unwrap();
        let omega0 = sim.carrier_speed();
        let j = sim.reduced_inertia();
        let i = sim.system().ratios.overall;
        sim.advance(0.1, |_| {}).unwrap();
        let wanted = omega0 + (i * td - tl) / j * 0.1;
        assert!(
            (sim.carrier_speed() / wanted - 1.0).abs() < 1e-12,
            "{} against {wanted}",
            sim.carrier_speed()
        );
    }
}

/// A reversal of the loaded flank with the losses acting: the re-assembly at the start of the
/// averaged model's resolved stretch carries over the static response to the change of the
/// losses' split only, not to the change of the gap force (the teeth stay where they are and
/// cross the backlash, §16.8); a kick of the backlash's static deflection once sent the
/// step-mean input speed the wrong way. Expected value, as the FMU's
/// `a_torque_step_moves_the_step_mean_speed_its_own_way`: in the first 1e-4 s the input
/// inertia alone takes the torque step, so the shaft's mean speed falls.
#[test]
fn a_flank_reversal_with_losses_moves_the_input_shaft_with_the_torque() {
    let gb = Gearbox::reference();
    let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
    let config = ModelConfig {
        input_inertia: 12.0,
        output_inertia: 2500.0,
        losses: true,
        ..ModelConfig::default()
    };
    let op = OperatingPoint {
        input_speed: 100.0 * std::f64::consts::PI,
        input_torque: 3183.0,
        load_torque: 3183.0 * ratio,
    };
    let mut sim = Simulator::new(&gb, &config, averaged(SpeedMode::Free), &op).unwrap();
    let h = 1e-4;
    sim.advance(3.0 * h, |_| {}).unwrap();
    let before = sim.shaft_angles()[0];
    sim.advance(h, |_| {}).unwrap();
    let speed_before = (sim.shaft_angles()[0] - before) / h;
    sim.set_torques(-100.0, 3183.0 * ratio).unwrap();
    let start = sim.shaft_angles()[0];
    sim.advance(h, |_| {}).unwrap();
    let speed_after = (sim.shaft_angles()[0] - start) / h;
    assert!(sim.resolving(), "the reversal runs resolved");
    let expected = (-100.0 - 3183.0) * h / (2.0 * 12.0);
    eprintln!(
        "step-mean input speed change {:.4e} rad/s (input inertia alone: {expected:.4e})",
        speed_after - speed_before
    );
    assert!(((speed_after - speed_before) / expected - 1.0).abs() < 0.1);
}

mod resolved {
    use super::*;

    /// Three drivetrain scenarios with a propeller coupled every 1 ms (shaft-line inertias
    /// 20 / 400 kg·m²): a +10 % engine-torque step from 90 % speed, a run-up from 60 % speed,
    /// and an engine reversal, with journal bearings (lossless and with the losses acting) and
    /// with spring supports. Averaged against resolved, the contracts of the speed issue: the
    /// step-mean output-shaft speed within 1e-4, the mean mesh forces over the last 100 ms
    /// within 0.2 % (the resolved forces carry the mesh-frequency ripple, which the window
    /// averages out) and the step-mean output torque within 0.2 % of its peak. Through the
    /// reversal the teeth leave their flank, cross the backlash and strike the other (docs/
    /// model.md §15.3), and the averaged model runs resolved there (here from the start: at 9 %
    /// torque the steady state's dip already reaches the backlash). Both models then rattle, and
    /// impacts are chaotic: the same integrator from states that differ by round-off strikes at
    /// other instants after about 0.1 s, so there only the shaft line's time scale is compared —
    /// the speed to 2e-3, the output torque over 50 ms windows to 1 % of its peak, the mean
    /// mesh forces to 0.5 % (measured: 8.7e-4, 0.47 %, 0.20 %; with the losses 3.9e-4, 0.14 %,
    /// 0.15 %; any change of round-off reshuffles the impacts and these figures); its 1 ms
    /// means are printed (8.5 % and 3.2 %). The springs' reversal both models run identically.
    #[test]
    fn averaged_agrees_with_resolved_in_the_loop() {
        let gb = Gearbox::reference();
        let op = rated(&gb, 3000.0);
        let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
        let k = op.load_torque / (op.input_speed / ratio).powi(2);
        for (support, carrier, losses) in [
            (PlanetSupport::Journal, CarrierSupport::Journal, false),
            (PlanetSupport::Journal, CarrierSupport::Journal, true),
            (PlanetSupport::Spring, CarrierSupport::Spring, false),
        ] {
            let config = ModelConfig {
                input_inertia: 20.0,
                output_inertia: 400.0,
                planet_support: support,
                carrier_support: carrier,
                losses,
                ..ModelConfig::default()
            };
            check_scenarios(&gb, &op, k, &config);
        }
    }

    fn check_scenarios(gb: &Gearbox, op: &OperatingPoint, k: f64, config: &ModelConfig) {
        let op = *op;
        let rated_torque = op.input_torque;
        // Start in propeller equilibrium at a share of the rated speed.
        let at = |share: f64| OperatingPoint {
            input_speed: share * op.input_speed,
            input_torque: share * share * op.input_torque,
            load_torque: share * share * op.load_torque,
        };
        // (name, start, engine torque, coupling steps, whether the teeth rattle)
        type Scenario<'a> = (
            &'a str,
            OperatingPoint,
            Box<dyn Fn(f64) -> f64>,
            usize,
            bool,
        );
        let scenarios: [Scenario; 3] = [
            (
                "torque step",
                at(0.9),
                Box::new(move |t| {
                    if t < 0.2 {
                        0.81 * rated_torque
                    } else {
                        0.891 * rated_torque
                    }
                }),
                700,
                false,
            ),
            (
                "run-up",
                at(0.6),
                Box::new(move |_| rated_torque),
                700,
                false,
            ),
            (
                "reversal",
                at(0.3),
                Box::new(move |t| {
                    if t < 0.05 {
                        0.09 * rated_torque
                    } else {
                        -rated_torque
                    }
                }),
                600,
                true,
            ),
        ];
        for (name, start, engine, steps, rattles) in scenarios {
            let run = |mesh_model: MeshModel| {
                let settings = Settings {
                    speed_mode: SpeedMode::Free,
                    mesh_model,
                    ..Settings::default()
                };
                let mut sim = Simulator::new(gb, config, settings, &start).unwrap();
                let t = std::time::Instant::now();
                let out = propeller_run(&mut sim, k, &engine, 1e-3, steps);
                (out, t.elapsed().as_secs_f64(), sim.reassemblies())
            };
            let (a, wall_a, re_a) = run(MeshModel::Averaged);
            let (r, wall_r, re_r) = run(MeshModel::Resolved);
            let name = format!(
                "{name}, {}{}",
                match config.planet_support {
                    PlanetSupport::Spring => "springs",
                    PlanetSupport::Journal => "journals",
                },
                if config.losses { ", losses" } else { "" }
            );
            eprintln!(
                "{name}: averaged {wall_a:.3} s wall ({re_a} re-assemblies), resolved {wall_r:.3} s ({re_r})"
            );
            let scale_speed = r.iter().map(|s| s.0.abs()).fold(0.0, f64::max);
            let scale_torque = r.iter().map(|s| s.1.abs()).fold(0.0, f64::max);
            let (mut worst_speed, mut worst_torque) = (0.0f64, 0.0f64);
            for (x, y) in a.iter().zip(&r) {
                worst_speed = worst_speed.max((x.0 - y.0).abs() / scale_speed);
                let e = (x.1 - y.1).abs() / scale_torque;
                worst_torque = worst_torque.max(e);
            }
            let window = |o: &[StepMeans]| {
                let tail = &o[o.len() - 100..];
                let mut f = vec![0.0; tail[0].2.len()];
                for s in tail {
                    for (m, x) in f.iter_mut().zip(&s.2) {
                        *m += x / tail.len() as f64;
                    }
                }
                f
            };
            let (fa, fr) = (window(&a), window(&r));
            let scale_force = fr.iter().map(|f| f.abs()).fold(0.0, f64::max);
            let worst_force = fa
                .iter()
                .zip(&fr)
                .map(|(x, y)| (x - y).abs() / scale_force)
                .fold(0.0, f64::max);
            // The output torque over 50 ms windows: the shaft line's time scale.
            let windowed = |o: &[StepMeans]| -> Vec<f64> {
                o.chunks(50)
                    .map(|w| w.iter().map(|s| s.1).sum::<f64>() / w.len() as f64)
                    .collect()
            };
            let worst_windowed = windowed(&a)
                .iter()
                .zip(windowed(&r))
                .map(|(x, y)| (x - y).abs() / scale_torque)
                .fold(0.0, f64::max);
            eprintln!(
                "{name}: speed {worst_speed:.2e}, output torque {worst_torque:.2e} (50 ms windows \
                 {worst_windowed:.2e}), mean mesh forces {worst_force:.2e} (of the largest)"
            );
            if rattles {
                assert!(worst_speed < 2e-3, "{name}: speed {worst_speed}");
                assert!(worst_force < 5e-3, "{name}: mean mesh forces {worst_force}");
                assert!(
                    worst_windowed < 1e-2,
                    "{name}: output torque over 50 ms {worst_windowed}"
                );
            } else {
                assert!(worst_speed < 1e-4, "{name}: speed {worst_speed}");
                assert!(worst_force < 2e-3, "{name}: mean mesh forces {worst_force}");
                assert!(worst_torque < 2e-3, "{name}: output torque {worst_torque}");
            }
        }
    }
}
