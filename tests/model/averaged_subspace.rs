//! The averaged model's step in the axisymmetric subspace (`AveragedStep::Axisymmetric`, the
//! default): against the whole system's exact step where the two are the same model, and
//! against re-assembled films in the limit of small re-assembly steps where the films follow
//! the speed and the load; the fall-back for trains that are not cyclically symmetric; saved
//! states through a reversal.

use edgt::model::params::BearingMode;
use edgt::model::{CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport};
use edgt::solve::integrator::{AveragedStep, MeshModel, Settings, Simulator, SpeedMode};

fn settings(step: AveragedStep) -> Settings {
    Settings {
        speed_mode: SpeedMode::Free,
        mesh_model: MeshModel::Averaged,
        averaged_step: step,
        ..Settings::default()
    }
}

fn rated(gb: &Gearbox) -> OperatingPoint {
    OperatingPoint::from_power(gb, 3000.0, 1.0e6)
}

/// Per coupling step of 1 ms: (step-mean output torque, mesh forces at its end), the engine
/// at `engine(t)` and a propeller k ω|ω| on the output from the carrier speed.
type Run = Vec<(f64, Vec<f64>)>;

fn propeller_run(sim: &mut Simulator, k: f64, engine: impl Fn(f64) -> f64, steps: usize) -> Run {
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        let omega = sim.carrier_speed();
        sim.set_torques(engine(sim.time()), k * omega * omega.abs())
            .unwrap();
        let (mut n, mut torque) = (0.0, 0.0);
        for _ in 0..4 {
            sim.advance(2.5e-4, |v| {
                n += 1.0;
                torque += v
                    .system
                    .output_torque(v.displacement.as_slice(), v.velocity.as_slice());
            })
            .unwrap();
        }
        out.push((torque / n, sim.mesh_forces().to_vec()));
    }
    out
}

/// Largest difference of the step-mean output torques and of the mesh forces, each relative
/// to the largest magnitude of `reference`'s.
fn difference(run: &Run, reference: &Run) -> (f64, f64) {
    let peak_torque = reference.iter().map(|s| s.0.abs()).fold(0.0, f64::max);
    let peak_force = reference
        .iter()
        .flat_map(|s| s.1.iter().map(|f| f.abs()))
        .fold(0.0, f64::max);
    let mut worst = (0.0f64, 0.0f64);
    for (a, b) in run.iter().zip(reference) {
        worst.0 = worst.0.max((a.0 - b.0).abs() / peak_torque);
        for (x, y) in a.1.iter().zip(&b.1) {
            worst.1 = worst.1.max((x - y).abs() / peak_force);
        }
    }
    worst
}

/// The propeller constant through the rated point: k Ω² = T_L at the rated carrier speed.
fn propeller(gb: &Gearbox) -> f64 {
    let op = rated(gb);
    let ratio = edgt::model::kinematics::Ratios::new(gb).overall;
    op.load_torque / (op.input_speed / ratio).powi(2)
}

/// Start in propeller equilibrium at a share of the rated speed.
fn at_share(gb: &Gearbox, share: f64) -> OperatingPoint {
    let op = rated(gb);
    OperatingPoint {
        input_speed: share * op.input_speed,
        input_torque: share * share * op.input_torque,
        load_torque: share * share * op.load_torque,
    }
}

mod literature {
    use super::*;

    /// Where nothing depends on the speed or the load (spring-supported planets, no
    /// gyroscopic terms), the subspace step and the whole system's step are the same exact
    /// step of the same linear system: the axisymmetric subspace of a cyclically symmetric
    /// train is invariant (Lin & Parker 1999, J. Vib. Acoust. 121: the rotational modes of
    /// equally spaced planets), and the torques and the centrifugal force act in it. Through a
    /// run-up with a torque step and a ramp, both agree to round-off, and every step was
    /// taken in the subspace.
    #[test]
    fn the_subspace_step_is_the_whole_systems_step() {
        let gb = Gearbox::reference();
        let config = ModelConfig {
            planet_support: PlanetSupport::Spring,
            carrier_support: CarrierSupport::Spring,
            input_inertia: 20.0,
            output_inertia: 400.0,
            ..ModelConfig::default()
        };
        let start = at_share(&gb, 0.6);
        let rated_torque = rated(&gb).input_torque;
        let engine = |t: f64| {
            if t < 0.1 {
                rated_torque
            } else {
                rated_torque * (0.8 + (t - 0.1))
            }
        };
        let run = |step: AveragedStep| {
            let mut sim = Simulator::new(&gb, &config, settings(step), &start).unwrap();
            let out = propeller_run(&mut sim, propeller(&gb), engine, 300);
            (out, sim.axisymmetric_steps(), sim.steps())
        };
        let (sub, in_subspace, steps) = run(AveragedStep::Axisymmetric);
        let (full, in_full, _) = run(AveragedStep::Full);
        assert_eq!(in_subspace, steps, "every step in the subspace");
        assert_eq!(in_full, 0);
        let (torque, forces) = difference(&sub, &full);
        eprintln!("subspace against whole: torque {torque:.2e}, mesh forces {forces:.2e}");
        assert!(torque < 1e-10 && forces < 1e-10, "{torque}, {forces}");
    }

    /// Journal bearings: the films follow the speed and the load in the subspace step. The
    /// whole system re-assembled every `speed_tolerance` of speed change (and twice that in
    /// load direction), its state kept as it is at each re-assembly, steps the same films
    /// piecewise constant: as its steps shrink it converges to the subspace step (first order
    /// in the re-assembly step, the reference of this test). A run-up from 60 % speed at rated
    /// torque against a propeller, paper-mode films and self-consistent films with the
    /// gyroscopic terms; measured: torque 1.1e-5 and 1.1e-6 of the peak at 5e-4 and 5e-5
    /// (paper mode).
    #[test]
    fn films_that_follow_the_speed_are_the_limit_of_reassembled_ones() {
        let mut self_consistent = Gearbox::reference();
        self_consistent.differential.planet_bearing.mode = BearingMode::SelfConsistent;
        self_consistent.encased.planet_bearing.mode = BearingMode::SelfConsistent;
        for (gb, gyroscopic, steps) in [
            (Gearbox::reference(), false, 300),
            (self_consistent, true, 150),
        ] {
            let config = ModelConfig {
                input_inertia: 20.0,
                output_inertia: 400.0,
                gyroscopic,
                ..ModelConfig::default()
            };
            let start = at_share(&gb, 0.6);
            let torque = rated(&gb).input_torque;
            let run = |s: Settings| {
                let mut sim = Simulator::new(&gb, &config, s, &start).unwrap();
                let out = propeller_run(&mut sim, propeller(&gb), |_| torque, steps);
                (out, sim.reassemblies())
            };
            let (sub, reference_renewals) = run(settings(AveragedStep::Axisymmetric));
            let piecewise = |tolerance: f64| {
                run(Settings {
                    speed_tolerance: tolerance,
                    load_tolerance: 2.0 * tolerance,
                    quasi_static_transfer: false,
                    ..settings(AveragedStep::Full)
                })
            };
            let (coarse, coarse_count) = piecewise(5e-4);
            let (fine, fine_count) = piecewise(5e-5);
            let e_coarse = difference(&coarse, &sub);
            let e_fine = difference(&fine, &sub);
            eprintln!(
                "{:?}, gyroscopic {gyroscopic}: subspace ({reference_renewals} renewals) against \
                 re-assembled films, {coarse_count} re-assemblies: torque {:.2e}, forces {:.2e}; \
                 {fine_count}: torque {:.2e}, forces {:.2e}",
                gb.differential.planet_bearing.mode, e_coarse.0, e_coarse.1, e_fine.0, e_fine.1
            );
            assert!(e_fine.0 < 0.5 * e_coarse.0 && e_fine.0 < 5e-6, "torque");
            assert!(e_fine.1 < 0.5 * e_coarse.1 && e_fine.1 < 3e-5, "forces");
        }
    }
}

mod structure {
    use super::*;
    use edgt::model::StageId;
    use edgt::model::assembly::FilmModel;

    /// The films the subspace step evaluates between assemblies are the assembly's: at speeds
    /// through the low-speed hold, a standstill and astern, and torques of either sign and
    /// zero, paper-mode and self-consistent films agree with every planet bearing of the
    /// assembled system to round-off.
    #[test]
    fn the_films_between_assemblies_are_the_assemblys() {
        let mut self_consistent = Gearbox::reference();
        self_consistent.differential.planet_bearing.mode = BearingMode::SelfConsistent;
        self_consistent.encased.planet_bearing.mode = BearingMode::SelfConsistent;
        for gb in [Gearbox::reference(), self_consistent] {
            let rated = rated(&gb);
            let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
            let config = ModelConfig::default();
            let sys = edgt::model::assemble(&gb, &config, &rated).unwrap();
            let model = FilmModel::new(&gb, &sys.geometry).unwrap();
            for speed_share in [-1.2, -0.3, -0.004, 0.0, 0.002, 0.01, 0.3, 1.0, 2.0] {
                for torque_share in [-1.5, -0.2, 0.0, 0.05, 1.0, 1.7] {
                    let op = OperatingPoint {
                        input_speed: speed_share * rated.input_speed,
                        input_torque: torque_share * rated.input_torque,
                        load_torque: torque_share * rated.load_torque,
                    };
                    let sys = edgt::model::assemble(&gb, &config, &op).unwrap();
                    let films = model
                        .films(op.input_speed / ratio, op.input_torque)
                        .unwrap();
                    for pb in &sys.planet_bearings {
                        let f = &films[usize::from(pb.stage == StageId::Encased)];
                        let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-12 * scale;
                        let (k, d) = (pb.k.norm(), pb.d.norm());
                        let what = format!("{} at {speed_share}, {torque_share}", pb.name);
                        for i in 0..4 {
                            assert!(close(f.k[i], pb.k[i], k), "{what}: k {} {}", f.k, pb.k);
                            assert!(close(f.d[i], pb.d[i], d), "{what}: d {} {}", f.d, pb.d);
                        }
                        assert!(
                            close(f.eccentricity, pb.eccentricity.unwrap(), 1.0),
                            "{what}: eccentricity"
                        );
                    }
                }
            }
        }
    }
}

mod regression {
    use super::*;

    /// A pin-position error breaks the cyclic symmetry: the subspace is not invariant and
    /// every step is the whole system's, bit for bit the `Full` step's.
    #[test]
    fn asymmetric_trains_take_the_whole_step() {
        let mut gb = Gearbox::reference();
        gb.differential.pin_radial_errors = Some(vec![2e-5, 0.0, 0.0]);
        let config = ModelConfig::default();
        let start = at_share(&gb, 0.8);
        let torque = rated(&gb).input_torque;
        let run = |step: AveragedStep| {
            let mut sim = Simulator::new(&gb, &config, settings(step), &start).unwrap();
            let out = propeller_run(&mut sim, propeller(&gb), |_| torque, 100);
            (out, sim.axisymmetric_steps())
        };
        let (a, in_subspace) = run(AveragedStep::Axisymmetric);
        let (b, _) = run(AveragedStep::Full);
        assert_eq!(in_subspace, 0);
        assert_eq!(a, b);
    }

    /// Through a torque reversal (a resolved stretch, then free vibration outside the subspace
    /// that decays while the subspace step goes on), a state saved at any coupling step and
    /// restored into a new simulator continues bit for bit.
    #[test]
    fn saved_states_continue_bit_for_bit_through_a_reversal() {
        let gb = Gearbox::reference();
        let config = ModelConfig {
            input_inertia: 20.0,
            output_inertia: 5000.0,
            ..ModelConfig::default()
        };
        let start = at_share(&gb, 0.7);
        let torque = rated(&gb).input_torque;
        // From ahead to astern torque in 40 ms.
        let engine = move |t: f64| 0.49 * torque * (1.0 - (t - 0.02).clamp(0.0, 0.04) / 0.02);
        let s = settings(AveragedStep::Axisymmetric);
        let mut sim = Simulator::new(&gb, &config, s, &start).unwrap();
        let k = propeller(&gb);
        let mut saved = Vec::new();
        let mut forces = Vec::new();
        let total = 300;
        let mut was_resolving = false;
        for step in 0..total {
            // Saved before the reversal, in the resolved stretch and after it.
            if step == 5 || step == 100 || (was_resolving && !sim.resolving()) || step == 280 {
                saved.push((step, sim.state()));
            }
            was_resolving = sim.resolving();
            forces.push(propeller_run(&mut sim, k, engine, 1).remove(0));
        }
        eprintln!(
            "{} steps, {} in the subspace, {} with motion outside, resolving {}",
            sim.steps(),
            sim.axisymmetric_steps(),
            sim.complement_steps(),
            sim.resolving()
        );
        assert!(
            sim.complement_steps() > 0,
            "the reversal leaves motion outside the subspace"
        );
        eprintln!(
            "saved at {:?}",
            saved.iter().map(|s| s.0).collect::<Vec<_>>()
        );
        for (step, state) in saved {
            let mut restored = Simulator::from_state(&gb, &config, s, state).unwrap();
            let rest = propeller_run(&mut restored, k, engine, total - step);
            assert_eq!(rest, forces[step..], "restored at coupling step {step}");
        }
    }

    /// With the losses, whose friction and films the subspace step renews at the moment
    /// (between re-assemblies, `State::losses_renewed`): a run-up at full torque from 60 %
    /// speed renews them every 0.5 % of speed, and a state saved after a renewal and restored
    /// into a new simulator continues bit for bit (the restored simulator renews the same loss
    /// model, not the assembly's).
    #[test]
    fn saved_states_continue_bit_for_bit_with_renewed_losses() {
        let gb = Gearbox::reference();
        let config = ModelConfig {
            input_inertia: 20.0,
            output_inertia: 400.0,
            losses: true,
            ..ModelConfig::default()
        };
        let start = at_share(&gb, 0.6);
        let torque = rated(&gb).input_torque;
        let s = settings(AveragedStep::Axisymmetric);
        let mut sim = Simulator::new(&gb, &config, s, &start).unwrap();
        let k = propeller(&gb);
        let engine = move |_| torque;
        let mut saved = Vec::new();
        let mut forces = Vec::new();
        let total = 200;
        for step in 0..total {
            if [30, 90, 150].contains(&step) {
                let state = sim.state();
                assert!(state.losses_renewed, "renewed by coupling step {step}");
                saved.push((step, state));
            }
            forces.push(propeller_run(&mut sim, k, engine, 1).remove(0));
        }
        assert!(sim.axisymmetric_steps() > 0);
        for (step, state) in saved {
            let mut restored = Simulator::from_state(&gb, &config, s, state).unwrap();
            let rest = propeller_run(&mut restored, k, engine, total - step);
            assert_eq!(rest, forces[step..], "restored at coupling step {step}");
        }
    }
}
