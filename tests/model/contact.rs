//! Tooth contact with backlash (docs/model.md §15.3): separation, free flight through the
//! backlash and impact on the other flank, located inside the time step. Closed forms first
//! (`mod closed_form`: one mass between the two flanks of a mesh), then the gearbox through a
//! torque reversal.

use edgt::solve::galpha::{Contact, GeneralizedAlpha, LinearModel, MeshTerm, OtherTerm};
use nalgebra::{DMatrix, DVector};

/// One mass m on one mesh: the drive flank (w = +1) touches at x = 0, the coast flank (w = −1)
/// a backlash b away, at x = −b; both with stiffness k and damping c while in contact.
fn single_mass(m: f64, k: f64, c: f64, b: f64) -> LinearModel {
    LinearModel {
        mass: DVector::from_element(1, m),
        damping: DMatrix::from_element(1, 1, c),
        stiffness: DMatrix::from_element(1, 1, k),
        force: DVector::zeros(1),
        meshes: vec![MeshTerm {
            w: vec![(0, 1.0)],
            k0: k,
            damping: c,
            a: vec![0.0],
            b: vec![0.0],
            phase: 0.0,
            stage: 0,
            error_amplitude: 0.0,
            error_phase: 0.0,
            output_scale: 1.0,
            gap: 0.0,
            other: Some(OtherTerm {
                w: vec![(0, -1.0)],
                phase: 0.0,
                gap: b,
                output_scale: -1.0,
            }),
        }],
        cycles: [1.0, 1.0],
    }
}

/// What a run of the single mass leaving the drive flank at speed v0 shows.
struct Flight {
    /// Times and positions at the step ends.
    history: Vec<(f64, f64, f64, Contact)>,
}

fn fly(model: LinearModel, v0: f64, h: f64, duration: f64, rho: f64) -> Flight {
    let mut ga = GeneralizedAlpha::new(model, rho);
    ga.set_state(&DVector::zeros(1), &DVector::from_element(1, -v0), 0.0, 0.0);
    let steps = (duration / h).ceil() as usize;
    let mut history = Vec::with_capacity(steps);
    for k in 1..=steps {
        ga.step(h, 0.0, 0.0, 1.0).unwrap();
        history.push((
            k as f64 * h,
            ga.displacement()[0],
            ga.mesh_forces()[0],
            ga.contact_states()[0],
        ));
    }
    Flight { history }
}

mod closed_form {
    use super::*;

    const M: f64 = 2.0;
    const K: f64 = 2.0e8;
    const B: f64 = 1.0e-4;
    const V0: f64 = 0.05;

    /// Damped single-degree-of-freedom impact on a Kelvin–Voigt contact (any vibration text,
    /// e.g. Meirovitch, Fundamentals of Vibrations §2.5, the free response from x = 0, ẋ = v0):
    /// penetration p(τ) = v0/ω_d e^{−ζωτ} sin ω_d τ, contact force F = k p + c ṗ, released when
    /// F falls to zero. Returns (peak force, release time, release speed), by dense evaluation.
    fn impact(k: f64, c: f64, m: f64, v0: f64) -> (f64, f64, f64) {
        let omega = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let p = |t: f64| v0 / wd * (-zeta * omega * t).exp() * (wd * t).sin();
        let pd = |t: f64| {
            v0 / wd
                * (-zeta * omega * t).exp()
                * (wd * (wd * t).cos() - zeta * omega * (wd * t).sin())
        };
        let (mut peak, mut t) = (0.0f64, 0.0);
        let dt = 1e-4 / omega;
        loop {
            t += dt;
            let f = k * p(t) + c * pd(t);
            if f <= 0.0 {
                // Bisect the release inside the last interval.
                let (mut lo, mut hi) = (t - dt, t);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if k * p(mid) + c * pd(mid) > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                return (peak, lo, pd(lo));
            }
            peak = peak.max(f);
        }
    }

    /// Free flight through the backlash is exact: no force, x = −v0 t, the coast flank struck
    /// after b/v0 (the mass leaves the drive flank at once: its force c·ẋ is negative).
    #[test]
    fn free_flight_crosses_the_backlash_in_b_over_v() {
        let f = fly(single_mass(M, K, 0.0, B), V0, 0.7e-5, 3e-3, 1.0);
        let impact = B / V0;
        for &(t, x, force, state) in &f.history {
            if t < impact * (1.0 - 1e-9) {
                assert_eq!(state, Contact::Free, "t = {t}");
                assert_eq!(force, 0.0);
                assert!((x + V0 * t).abs() < 1e-12 * B, "t = {t}: x = {x}");
            }
        }
        let first = f
            .history
            .iter()
            .find(|s| s.3 == Contact::Other)
            .expect("an impact");
        assert!(first.0 >= impact && first.0 < impact + 0.7e-5);
    }

    /// The impact on the coast flank against the closed form: peak force, contact duration and
    /// rebound speed, with and without damping (elastic: the rebound speed is v0, energy is
    /// kept), and the same within a stated tolerance for steps h and h/4 that place the impact
    /// at other instants inside a step.
    #[test]
    fn an_impact_follows_the_single_degree_of_freedom_solution() {
        let omega = (K / M).sqrt();
        for zeta in [0.0, 0.05] {
            let c = 2.0 * zeta * (K * M).sqrt();
            let (peak, duration, release) = impact(K, c, M, V0);
            let mut measured = Vec::new();
            // Steps of about 1/60 and 1/240 of the contact time, not commensurate with it.
            for h in [0.0523 / omega, 0.0523 / omega / 4.0] {
                let f = fly(single_mass(M, K, c, B), V0, h, B / V0 + 3.0 * duration, 1.0);
                let contact: Vec<_> = f.history.iter().filter(|s| s.3 == Contact::Other).collect();
                let peak_h = contact.iter().map(|s| -s.2).fold(0.0, f64::max);
                let duration_h = contact.len() as f64 * h;
                // After the release the mass flies back freely: its speed is the rebound speed.
                let after: Vec<_> = f
                    .history
                    .iter()
                    .skip_while(|s| s.3 != Contact::Other)
                    .skip_while(|s| s.3 == Contact::Other)
                    .collect();
                let rebound = (after[2].1 - after[1].1) / h;
                eprintln!(
                    "zeta {zeta}, h {h:e}: peak {peak_h:.6e} vs {peak:.6e}, duration {duration_h:.4e} vs \
                     {duration:.4e}, rebound {rebound:.6e} vs {release:.6e}"
                );
                assert!(
                    (peak_h - peak).abs() < 2e-3 * peak,
                    "peak {peak_h} vs {peak}"
                );
                assert!(
                    (duration_h - duration).abs() <= h * 1.0001,
                    "duration {duration_h}"
                );
                assert!(
                    (rebound + release).abs() < 2e-3 * V0,
                    "rebound {rebound} vs {release}"
                );
                measured.push((peak_h, rebound));
            }
            // h and h/4 agree (the impact instant is located inside the step).
            let (a, b) = (measured[0], measured[1]);
            assert!((a.0 - b.0).abs() < 2e-3 * peak);
            assert!((a.1 - b.1).abs() < 2e-3 * V0);
            if zeta == 0.0 {
                assert!((release.abs() - V0).abs() < 1e-9 * V0, "elastic: {release}");
            }
        }
    }
}

mod gearbox {
    use super::*;
    use edgt::model::{Gearbox, ModelConfig, OperatingPoint, StageId};
    use edgt::solve::integrator::{Settings, Simulator, SpeedMode, StepView};

    fn rated(gb: &Gearbox) -> OperatingPoint {
        OperatingPoint::from_power(gb, 3000.0, 1.0e6)
    }

    /// The flank mesh j is on in a step view: 1 drive, 0 free, −1 coast.
    fn flank(v: &StepView, j: usize) -> f64 {
        let loaded = v.system.meshes[j].flank;
        match v.contact[j] {
            Contact::Loaded => loaded,
            Contact::Free => 0.0,
            Contact::Other => -loaded,
        }
    }

    /// While every mesh stays on the flank its assembly loads, the contact model is the linear
    /// model: the kernel with the other flanks and the one without step bit for bit alike
    /// (rated load, 3000 r/min, 2000 steps).
    #[test]
    fn in_contact_the_contact_model_is_the_linear_model() {
        let gb = Gearbox::reference();
        let op = rated(&gb);
        let sim = Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
        let contact = edgt::solve::integrator::linear_model(sim.system());
        let mut linear = contact.clone();
        linear.meshes.iter_mut().for_each(|m| m.other = None);
        let (h, omega) = (sim.nominal_step(), sim.carrier_speed());
        let n = contact.mass.len();
        let mut a = GeneralizedAlpha::new(contact, 0.9);
        let mut b = GeneralizedAlpha::new(linear, 0.9);
        for ga in [&mut a, &mut b] {
            ga.set_state(sim.displacement(), &DVector::zeros(n), 0.0, omega);
        }
        for k in 1..=2000 {
            let phi = omega * h * k as f64;
            a.step(h, phi, omega, 1.0).unwrap();
            b.step(h, phi, omega, 1.0).unwrap();
            assert!(a.contact_states().iter().all(|c| *c == Contact::Loaded));
            for (x, y) in a.mesh_forces().iter().zip(b.mesh_forces()) {
                assert_eq!(x.to_bits(), y.to_bits(), "step {k}");
            }
        }
    }

    /// Rated torque stepped to −100 N·m at 3000 r/min (prescribed speed, both torques scaled):
    /// the teeth leave the drive flank, fly through the backlash and strike the coast flank.
    /// No flank pulls and none pushes while free: every mesh force is positive on the drive
    /// flank, zero in free flight, negative on the coast flank; no coast force before a
    /// separation; and the first impact of every mesh is a property of the motion, not of the
    /// step: its peak within 1 % of the largest for 16 and 48 steps per period (the largest,
    /// about 60 kN: the energy stored in the meshes at rated load comes back as an impact).
    #[test]
    fn a_torque_reversal_crosses_the_backlash_before_the_coast_flank_carries() {
        let gb = Gearbox::reference();
        let op = rated(&gb);
        let m = 2 * (gb.differential.planets + gb.encased.planets) as usize;
        let mut first_peaks = vec![];
        for steps_per_period in [16, 48] {
            let settings = Settings {
                steps_per_period,
                ..Settings::default()
            };
            let mut sim = Simulator::new(&gb, &ModelConfig::default(), settings, &op).unwrap();
            sim.advance(0.005, |_| {}).unwrap();
            let to = -100.0;
            sim.set_torques(to, op.load_torque * to / op.input_torque)
                .unwrap();
            let (mut first_free, mut first_coast) = (None, None);
            let mut peak = vec![0.0f64; m];
            let mut done = vec![false; m];
            sim.advance(0.005, |v| {
                for (j, &f) in v.mesh_forces.iter().enumerate() {
                    let side = flank(v, j);
                    assert!(
                        (side > 0.0 && f > 0.0)
                            || (side == 0.0 && f == 0.0)
                            || (side < 0.0 && f < 0.0),
                        "t = {}: mesh {j} on flank {side} with force {f}",
                        v.time
                    );
                    if side == 0.0 {
                        first_free.get_or_insert(v.time);
                    }
                    if side < 0.0 {
                        first_coast.get_or_insert(v.time);
                        if !done[j] {
                            peak[j] = peak[j].max(-f);
                        }
                    } else if peak[j] > 0.0 {
                        done[j] = true;
                    }
                }
            })
            .unwrap();
            let (free, coast) = (first_free.unwrap(), first_coast.expect("a coast impact"));
            assert!(
                free < coast,
                "separation at {free} s, coast contact at {coast} s"
            );
            assert!(sim.impacts().iter().sum::<u64>() >= m as u64);
            first_peaks.push(peak);
        }
        let largest = first_peaks[0].iter().fold(0.0f64, |x, y| x.max(*y));
        eprintln!("reversal: largest first impact {largest:.0} N");
        for (j, (a, b)) in first_peaks[0].iter().zip(&first_peaks[1]).enumerate() {
            assert!(*a > 0.0, "mesh {j} struck the coast flank");
            assert!((a - b).abs() < 0.01 * largest, "mesh {j}: {a} N vs {b} N");
        }
    }

    /// Through a crash stop the averaged model runs resolved (the torque's flank changes, the
    /// meshes separate), so its mesh-force peaks after the reversal are the resolved model's
    /// within 10 % (same loop as below; measured: −8 % differential, +9 % encased — the
    /// resolved stretch starts the mesh excitation from the averaged state, with its own start
    /// transient and phase).
    #[test]
    fn the_averaged_model_resolves_a_crash_stop() {
        use edgt::solve::integrator::MeshModel;
        let gb = Gearbox::reference();
        let op = rated(&gb);
        let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
        let k = op.load_torque / (op.input_speed / ratio).powi(2);
        let config = ModelConfig {
            input_inertia: 20.0,
            output_inertia: 400.0,
            ..ModelConfig::default()
        };
        let run = |mesh_model: MeshModel| {
            let settings = Settings {
                speed_mode: SpeedMode::Free,
                mesh_model,
                ..Settings::default()
            };
            let mut sim = Simulator::new(&gb, &config, settings, &op).unwrap();
            let mut omega = sim.carrier_speed();
            let mut peak = [0.0f64; 2];
            for _ in 0..100 {
                let after = sim.time() >= 0.01;
                let engine = if after {
                    -op.input_torque
                } else {
                    op.input_torque
                };
                sim.set_torques(engine, k * omega * omega.abs()).unwrap();
                let before = sim.shaft_angles()[1];
                sim.advance(1e-3, |v| {
                    for (j, f) in v.mesh_forces.iter().enumerate() {
                        let s = v.system.meshes[j].stage.index();
                        if after {
                            peak[s] = peak[s].max(f.abs());
                        }
                    }
                })
                .unwrap();
                omega = (sim.shaft_angles()[1] - before) / 1e-3;
            }
            peak
        };
        let (resolved, averaged) = (run(MeshModel::Resolved), run(MeshModel::Averaged));
        eprintln!(
            "crash stop peaks after the reversal: resolved {resolved:?} N, averaged {averaged:?} N"
        );
        for s in 0..2 {
            let (r, a) = (resolved[s], averaged[s]);
            assert!(
                (a - r).abs() < 0.1 * r,
                "stage {s}: averaged {a} N, resolved {r} N"
            );
        }
    }

    /// A crash stop in the loop (engine rated → −rated torque at 10 ms, 20 / 400 kg·m² shaft
    /// line, propeller law, coupling every 1 ms): the teeth cross the backlash and rattle (over
    /// 200 impacts in 90 ms), and the peak mesh force of each stage and the number of impacts
    /// converge under step refinement: 16 and 48 steps per period within 1 % (measured 0.03 %).
    /// Without the shaft line's torque arriving at once, the reversal puts no more into the
    /// encased meshes than the ahead running's own peak (about 16 kN; the linear model with a
    /// flank remapped at the torque's sign reached 47 kN).
    #[test]
    fn a_crash_stop_converges_under_step_refinement() {
        let gb = Gearbox::reference();
        let op = rated(&gb);
        let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
        let k = op.load_torque / (op.input_speed / ratio).powi(2);
        let config = ModelConfig {
            input_inertia: 20.0,
            output_inertia: 400.0,
            ..ModelConfig::default()
        };
        let mut runs = vec![];
        for steps_per_period in [16, 48] {
            let settings = Settings {
                speed_mode: SpeedMode::Free,
                steps_per_period,
                ..Settings::default()
            };
            let mut sim = Simulator::new(&gb, &config, settings, &op).unwrap();
            let mut omega = sim.carrier_speed();
            let mut peak = [0.0f64; 2];
            for _ in 0..100 {
                let engine = if sim.time() < 0.01 {
                    op.input_torque
                } else {
                    -op.input_torque
                };
                sim.set_torques(engine, k * omega * omega.abs()).unwrap();
                let before = sim.shaft_angles()[1];
                sim.advance(1e-3, |v| {
                    for (j, f) in v.mesh_forces.iter().enumerate() {
                        let s = v.system.meshes[j].stage.index();
                        peak[s] = peak[s].max(f.abs());
                    }
                })
                .unwrap();
                omega = (sim.shaft_angles()[1] - before) / 1e-3;
            }
            runs.push((peak, sim.impacts().iter().sum::<u64>()));
        }
        let ((a, na), (b, nb)) = (runs[0], runs[1]);
        eprintln!("crash stop: peaks {a:?} N / {b:?} N, impacts {na} / {nb}");
        assert!(na > 200 && (na as f64 - nb as f64).abs() <= 0.01 * na as f64);
        for s in [StageId::Differential, StageId::Encased] {
            let (x, y) = (a[s.index()], b[s.index()]);
            assert!((x - y).abs() < 0.01 * x, "{s:?}: {x} N vs {y} N");
        }
    }
}

mod continuity {
    use edgt::model::{Gearbox, ModelConfig, OperatingPoint};
    use edgt::solve::integrator::{Settings, Simulator};

    fn largest_bearing_force(v: &edgt::solve::integrator::StepView) -> Vec<f64> {
        (0..v.system.planet_bearings.len())
            .map(|b| {
                let f = v
                    .system
                    .bearing_force(b, v.displacement.as_slice(), v.velocity.as_slice());
                f.norm()
            })
            .collect()
    }

    /// The flank change of a reversal re-orients the journal bearings; their films' change is
    /// carried over quasi-statically under the present force, with the old flank's meshes (the
    /// teeth stay where they are). A torque step is not quasi-static: right after the
    /// re-assembly (one step of 1 ns) the bearing forces of rated → −100 N·m at 3000 r/min
    /// have moved by 12 kN of 38 kN — the films are linearised along the new static load while
    /// the planets still carry the old one (as before the contact model) — and by 27 kN
    /// without the transfer. Regression bound: a third of the largest.
    #[test]
    fn bearing_forces_are_continuous_through_the_flank_change() {
        let gb = Gearbox::reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let mut sim =
            Simulator::new(&gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
        let mut before: Vec<f64> = vec![];
        sim.advance(0.005, |v| before = largest_bearing_force(v))
            .unwrap();
        sim.set_torques(-100.0, -100.0 * op.load_torque / op.input_torque)
            .unwrap();
        let mut after: Vec<f64> = vec![];
        sim.advance(1e-9, |v| {
            assert!(v.reassembled);
            after = largest_bearing_force(v);
        })
        .unwrap();
        let largest = before.iter().fold(0.0f64, |m, f| m.max(*f));
        let jump = before
            .iter()
            .zip(&after)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!("bearing forces across the flank change: {jump:.1} N of {largest:.0} N");
        assert!(jump < 0.34 * largest, "{jump} N of {largest} N");
    }

    /// A state saved in rattle (torque −50 N·m, far from the assembled point, contact changes
    /// in most steps) and restored steps on bit for bit like the run it was taken from.
    #[test]
    fn a_restored_state_steps_on_bit_for_bit_through_contact_changes() {
        let gb = Gearbox::reference();
        let op = OperatingPoint::from_power(&gb, 3000.0, 1.0e6);
        let config = ModelConfig::default();
        let mut sim = Simulator::new(&gb, &config, Settings::default(), &op).unwrap();
        sim.set_torques(-100.0, -100.0 * op.load_torque / op.input_torque)
            .unwrap();
        sim.advance(0.003, |_| {}).unwrap();
        sim.set_torques(-50.0, -50.0 * op.load_torque / op.input_torque)
            .unwrap();
        let mut changes = 0;
        for _ in 0..40 {
            let saved = sim.state();
            let mut copy = Simulator::from_state(&gb, &config, Settings::default(), saved).unwrap();
            let before = sim.impacts().iter().sum::<u64>();
            sim.advance(5e-5, |_| {}).unwrap();
            copy.advance(5e-5, |_| {}).unwrap();
            changes += sim.impacts().iter().sum::<u64>() - before;
            for (a, b) in sim.mesh_forces().iter().zip(copy.mesh_forces()) {
                assert_eq!(a.to_bits(), b.to_bits());
            }
            assert_eq!(sim.displacement(), copy.displacement());
        }
        assert!(changes > 0, "no contact change in the window");
    }
}

mod per_mesh {
    use edgt::model::{ModelConfig, OperatingPoint, StageId, assemble, statics};

    /// A mesh with more backlash than its neighbours (a worn tooth pair): ahead, where the drive
    /// flanks touch, nothing changes; astern its coast flank is further away, so the other
    /// planets' coast flanks take more of the load — the planet with 34 µm of extra play
    /// carries the least (1.8 % below the uniform share), the sun meshes together still the
    /// input torque (the static solution's gap force, docs/model.md §15.3).
    #[test]
    fn a_mesh_with_more_backlash_carries_less_astern() {
        let base = crate::common::gearbox_with(&[]);
        let worn = crate::common::gearbox_with(&[
            "differential.sun_mesh_backlash=[2.0e-4, 1.6634e-4, 1.6634e-4]",
        ]);
        let ahead = OperatingPoint::from_power(&base, 3000.0, 1.0e6);
        let astern = OperatingPoint {
            input_speed: -ahead.input_speed,
            input_torque: -ahead.input_torque,
            load_torque: -ahead.load_torque,
        };
        let forces = |gb: &edgt::model::Gearbox, op: &OperatingPoint| {
            let sys = assemble(gb, &ModelConfig::default(), op).unwrap();
            let s = statics::solve(&sys).unwrap();
            (
                s.meshes.iter().map(|m| m.force).collect::<Vec<_>>(),
                s.load_sharing[StageId::Differential.index()],
            )
        };
        let (a, _) = forces(&base, &ahead);
        let (b, _) = forces(&worn, &ahead);
        assert_eq!(a, b, "ahead the coast flanks are free: nothing changes");
        let (c, sharing_base) = forces(&base, &astern);
        let (d, sharing_worn) = forces(&worn, &astern);
        // Meshes in the order planet 1 sun, planet 1 ring, planet 2 sun, …; astern negative.
        assert!((sharing_base - 1.0).abs() < 1e-6, "{sharing_base}");
        assert!(sharing_worn > 1.0 + 1e-3, "{sharing_worn}");
        // The worn mesh carries the least, the others (through the floating sun) the rest:
        // the three sun meshes still carry the input torque.
        let (worn_sun, others) = (-d[0], [-d[2], -d[4]]);
        assert!(
            worn_sun < -c[0] && others.iter().all(|f| *f > worn_sun),
            "{d:?} vs {c:?}"
        );
        let sum = |f: &[f64]| f[0] + f[2] + f[4];
        assert!((sum(&d) - sum(&c)).abs() < 1e-9 * sum(&c).abs());
        eprintln!(
            "astern differential sun meshes: {:?} N (uniform: {:?} N)",
            [d[0], d[2], d[4]],
            [c[0], c[2], c[4]]
        );
    }
}

/// A per-mesh backlash list is checked like any field: one value per planet, each at least
/// 10 µm (one flank touches at a time); every problem reported at once.
#[test]
fn per_mesh_backlash_is_validated() {
    use edgt::model::Gearbox;
    use edgt::model::params::REFERENCE_TOML;
    let e = Gearbox::from_toml_str(
        REFERENCE_TOML,
        &["differential.sun_mesh_backlash=[2e-4, 1e-6]".into()],
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("at least 1e-5 m") && e.contains("one per planet (3)"),
        "{e}"
    );
    let e = Gearbox::from_toml_str(REFERENCE_TOML, &["encased.backlash=0".into()])
        .unwrap_err()
        .to_string();
    assert!(e.contains("encased.backlash") && e.contains("1e-5"), "{e}");
}

/// The softening jump of a gear pair with backlash (Kahraman & Singh 1990, "Non-linear
/// dynamics of a spur gear pair", J. Sound Vib. 142(1), 49–75; the qualitative result: under a
/// mean load and harmonic excitation the clearance nonlinearity softens the resonance, the
/// response has two stable branches below the linear natural frequency — one in contact, one
/// that loses contact — and a slow sweep jumps between them at different frequencies up and
/// down, both below ω_n). One mass on the mesh of `single_mass` (ζ = 0.05), a mean force that
/// compresses the drive flank by δ_m = F_m/k, a harmonic force of amplitude 0.25 F_m, a
/// backlash of 5 δ_m, swept from 0.6 ω_n to 1.2 ω_n and back in steps of 0.02 ω_n, 150 periods
/// per frequency from the previous state. Measured: the up-sweep jumps onto the separating
/// branch between 0.86 and 0.88 ω_n, the down-sweep leaves it between 0.78 and 0.76 ω_n (the
/// forcing's phase restarts with each frequency here; the harmonic balance with contact, the
/// other half of the literature check, is `contact_balance::it_finds_the_jumps_of_the_time_integration`
/// below, with Kahraman & Singh's damping law and a phase-continuous sweep).
#[test]
fn a_gear_pair_with_backlash_softens_and_jumps() {
    let (m, k, zeta): (f64, f64, f64) = (1.0, 1.0e8, 0.05);
    let c = 2.0 * zeta * (k * m).sqrt();
    let wn = (k / m).sqrt();
    let mean = 100.0; // δ_m = 1 µm
    let backlash = 5.0e-6;
    let model = single_mass(m, k, c, backlash);
    let frequencies: Vec<f64> = (0..=30).map(|i| (0.6 + 0.02 * i as f64) * wn).collect();
    let mut ga = GeneralizedAlpha::new(model, 1.0);
    ga.set_force(&DVector::from_element(1, mean));
    ga.set_state(
        &DVector::from_element(1, mean / k),
        &DVector::zeros(1),
        0.0,
        0.0,
    );
    let mut t = 0.0;
    // Steady amplitude (peak-to-peak/2) of the displacement over the last 50 periods, and
    // whether the mesh left the drive flank there.
    let mut sweep = |ga: &mut GeneralizedAlpha, order: &[f64]| -> Vec<(f64, f64, bool)> {
        order
            .iter()
            .map(|&w| {
                let period = 2.0 * std::f64::consts::PI / w;
                let h = period / 64.0;
                let (mut lo, mut hi, mut free) = (f64::INFINITY, f64::NEG_INFINITY, false);
                for k in 0..150 * 64 {
                    t += h;
                    let f = mean * (1.0 + 0.25 * (w * t).cos());
                    ga.set_force(&DVector::from_element(1, f));
                    ga.step(h, 0.0, 0.0, 1.0).unwrap();
                    if k >= 100 * 64 {
                        let x = ga.displacement()[0];
                        lo = lo.min(x);
                        hi = hi.max(x);
                        free |= ga.contact_states()[0] != Contact::Loaded;
                    }
                }
                (w / wn, 0.5 * (hi - lo), free)
            })
            .collect()
    };
    let up = sweep(&mut ga, &frequencies);
    let down: Vec<_> = {
        let reversed: Vec<f64> = frequencies.iter().rev().copied().collect();
        let mut d = sweep(&mut ga, &reversed);
        d.reverse();
        d
    };
    for (u, d) in up.iter().zip(&down) {
        eprintln!(
            "{:.2}: up {:.3e} {}  down {:.3e} {}",
            u.0, u.1, u.2, d.1, d.2
        );
    }
    // Two branches coexist somewhere below ω_n: one sweep is in contact, the other separates
    // and has a much larger amplitude.
    let split: Vec<_> = up
        .iter()
        .zip(&down)
        .filter(|(u, d)| u.1 > 1.5 * d.1 || d.1 > 1.5 * u.1)
        .map(|(u, _)| u.0)
        .collect();
    assert!(!split.is_empty(), "no hysteresis");
    assert!(
        split.iter().all(|r| *r < 1.0),
        "the jumps lie below ω_n: {split:?}"
    );
    assert!(
        up.iter().zip(&down).any(|(u, d)| u.2 != d.2),
        "one branch separates"
    );
    // Far from resonance both sweeps agree and stay in contact (linear response).
    let (u, d) = (up[0], down[0]);
    assert!((u.1 - d.1).abs() < 1e-3 * u.1 && !u.2 && !d.2);
}

/// The harmonic balance with tooth contact (`solve::contact_balance`, AFT) on the gear pair of
/// the test above.
mod contact_balance {
    use edgt::solve::contact_balance::{
        BalanceOptions, ContactMesh, ContactSystem, Excitation, PeriodicState,
    };
    use nalgebra::{DMatrix, DVector};

    fn pair(m: f64, k: f64, c: f64, b: f64) -> ContactSystem {
        ContactSystem {
            mass: DMatrix::from_element(1, 1, m),
            damping: DMatrix::zeros(1, 1),
            stiffness: DMatrix::zeros(1, 1),
            meshes: vec![ContactMesh {
                w: DVector::from_element(1, 1.0),
                stiffness: k,
                damping: c,
                backlash: b,
            }],
        }
    }

    fn force(mean: f64, amplitude: f64) -> Excitation {
        Excitation {
            mean: DVector::from_element(1, mean),
            cos: DVector::from_element(1, amplitude),
            sin: DVector::zeros(1),
        }
    }

    /// Closed form: while the flank never leaves contact the law is linear, and the response is
    /// the single-degree-of-freedom one, x = F_m/k + F_1 cos(ωt − φ)/|k − mω² + icω|.
    #[test]
    fn in_contact_it_is_the_linear_response() {
        let (m, k, c) = (1.0, 1.0e8, 1.0e3);
        let sys = pair(m, k, c, 5e-6);
        let w = 0.5 * (k / m).sqrt();
        let s = sys
            .solve(&force(100.0, 10.0), w, &BalanceOptions::default(), None)
            .unwrap();
        assert!(!s.separates);
        let x = &s.coefficients;
        assert!((x[0][0] - 1e-6).abs() < 1e-15);
        let amplitude = x[1][0].hypot(x[2][0]);
        let exact = 10.0 / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
        assert!(
            (amplitude / exact - 1.0).abs() < 1e-9,
            "{amplitude} vs {exact}"
        );
        for (h, c) in x.iter().enumerate().skip(3) {
            assert!(c[0].abs() < 1e-12 * amplitude, "coefficient {h}");
        }
    }

    /// A sweep of the pair by an independent time integration of the same law (classical
    /// Runge–Kutta, 256 steps per period, 150 periods per frequency from the previous state, the
    /// forcing's phase continuous across the frequency changes as in a slow sweep; the amplitude
    /// (max − min)/2 over the last 50 periods): (ratio, amplitude, separates).
    fn integrate_sweep(
        m: f64,
        k: f64,
        c: f64,
        b: f64,
        mean: f64,
        amplitude: f64,
        ratios: &[f64],
    ) -> Vec<(f64, f64, bool)> {
        let wn = (k / m).sqrt();
        let g = |x: f64| {
            if x > 0.0 {
                x
            } else if x < -b {
                x + b
            } else {
                0.0
            }
        };
        // t counts from the start of each frequency; `phase` carries the forcing's phase over.
        let (mut x, mut v, mut phase) = (mean / k, 0.0, 0.0);
        ratios
            .iter()
            .map(|&r| {
                let w = r * wn;
                let h = 2.0 * std::f64::consts::PI / w / 256.0;
                let start = phase;
                let accel = |t: f64, x: f64, v: f64| {
                    (mean + amplitude * (start + w * t).cos() - c * v - k * g(x)) / m
                };
                let mut t = 0.0;
                let (mut lo, mut hi, mut free) = (f64::INFINITY, f64::NEG_INFINITY, false);
                for step in 0..150 * 256 {
                    let k1 = (v, accel(t, x, v));
                    let k2 = (
                        v + 0.5 * h * k1.1,
                        accel(t + 0.5 * h, x + 0.5 * h * k1.0, v + 0.5 * h * k1.1),
                    );
                    let k3 = (
                        v + 0.5 * h * k2.1,
                        accel(t + 0.5 * h, x + 0.5 * h * k2.0, v + 0.5 * h * k2.1),
                    );
                    let k4 = (v + h * k3.1, accel(t + h, x + h * k3.0, v + h * k3.1));
                    x += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                    v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
                    t += h;
                    if step >= 100 * 256 {
                        lo = lo.min(x);
                        hi = hi.max(x);
                        free |= x <= 0.0 && x >= -b;
                    }
                }
                phase = start + w * t;
                (r, 0.5 * (hi - lo), free)
            })
            .collect()
    }

    /// Kahraman & Singh's softening jump (1990; see `a_gear_pair_with_backlash_softens_and_jumps`
    /// for the finding), the same pair, load and sweep, by the harmonic balance with continuation
    /// up and down against an independent time integration of the same clearance law
    /// (Runge–Kutta, phase-continuous sweep): on the same branch every point of both sweeps
    /// within 1 % in amplitude, stable by its Floquet multipliers; the down-sweep leaves the
    /// separating branch at the same frequency, the up-sweep jumps onto it at most one step
    /// (0.02 ω_n) later (measured: HB 0.90, RK 0.88 up; both leave it below 0.72 down); both
    /// jumps below ω_n, with the hysteresis between them.
    #[test]
    fn it_finds_the_jumps_of_the_time_integration() {
        let (m, k, zeta): (f64, f64, f64) = (1.0, 1.0e8, 0.05);
        let c = 2.0 * zeta * (k * m).sqrt();
        let wn = (k / m).sqrt();
        let (mean, amplitude, backlash) = (100.0, 25.0, 5e-6);
        let sys = pair(m, k, c, backlash);
        let excitation = force(mean, amplitude);
        let ratios: Vec<f64> = (0..=30).map(|i| 0.6 + 0.02 * i as f64).collect();
        let omegas: Vec<f64> = ratios.iter().map(|r| r * wn).collect();
        let options = BalanceOptions::default();
        let solve = |order: &[f64]| -> Vec<PeriodicState> {
            sys.sweep(&excitation, order, &options)
                .into_iter()
                .map(Result::unwrap)
                .collect()
        };
        let up = solve(&omegas);
        let reversed: Vec<f64> = omegas.iter().rev().copied().collect();
        let mut down = solve(&reversed);
        down.reverse();
        let reversed_ratios: Vec<f64> = ratios.iter().rev().copied().collect();
        let rk_up = integrate_sweep(m, k, c, backlash, mean, amplitude, &ratios);
        let mut rk_down = integrate_sweep(m, k, c, backlash, mean, amplitude, &reversed_ratios);
        rk_down.reverse();
        for i in 0..ratios.len() {
            let (hu, hd) = (up[i].amplitude(0, 2048), down[i].amplitude(0, 2048));
            eprintln!(
                "{:.2}: HB up {hu:.4e} {} {:.4} down {hd:.4e} {} {:.4} | RK up {:.4e} {} down {:.4e} {}",
                ratios[i],
                up[i].separates,
                up[i].floquet,
                down[i].separates,
                down[i].floquet,
                rk_up[i].1,
                rk_up[i].2,
                rk_down[i].1,
                rk_down[i].2
            );
        }
        // The branch of an orbit: the large (separating) one where its amplitude exceeds the
        // linear response in contact, F_1/|k − mω² + icω|, by 30 %.
        let large = |r: f64, a: f64| {
            let w = r * wn;
            a > 1.3 * amplitude / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt()
        };
        // On the same branch the same orbit; a point where they sit on different coexisting
        // branches can only be next to the up-jump (the harmonic balance follows the contact
        // branch to its fold, the integration's sweep may leave it a step earlier).
        let mut elsewhere = Vec::new();
        for i in 0..ratios.len() {
            for (hb, rk, sweep) in [(&up[i], rk_up[i], "up"), (&down[i], rk_down[i], "down")] {
                if large(ratios[i], hb.amplitude(0, 2048)) != large(ratios[i], rk.1) {
                    elsewhere.push((sweep, ratios[i]));
                    continue;
                }
                let a = hb.amplitude(0, 2048);
                assert!(
                    (a / rk.1 - 1.0).abs() < 1e-2,
                    "{sweep} at {:.2} ω_n: HB {a:e}, RK {:e}",
                    ratios[i],
                    rk.1
                );
                assert!(hb.stable(), "{sweep} at {:.2}: {}", ratios[i], hb.floquet);
            }
        }
        // The lowest frequency on the large branch.
        let first = |amplitudes: Vec<f64>| {
            ratios[(0..ratios.len())
                .position(|i| large(ratios[i], amplitudes[i]))
                .unwrap()]
        };
        let jump_up = first(up.iter().map(|s| s.amplitude(0, 2048)).collect());
        let rk_jump_up = first(rk_up.iter().map(|s| s.1).collect());
        let drop = first(down.iter().map(|s| s.amplitude(0, 2048)).collect());
        let rk_drop = first(rk_down.iter().map(|s| s.1).collect());
        eprintln!(
            "up-jump HB {jump_up}, RK {rk_jump_up}; down-sweep separates down to HB {drop}, RK {rk_drop}"
        );
        assert!(elsewhere.len() <= 1, "{elsewhere:?}");
        assert!(
            elsewhere
                .iter()
                .all(|(s, r)| *s == "up" && (r - rk_jump_up).abs() < 1e-9)
        );
        assert!(jump_up >= rk_jump_up && jump_up <= rk_jump_up + 0.02 + 1e-9);
        assert!((drop - rk_drop).abs() < 1e-9);
        // Kahraman & Singh's finding: both jumps below ω_n, the down-sweep stays on the
        // separating branch far below where the up-sweep jumped onto it.
        assert!(drop + 0.1 < jump_up && jump_up < 1.0, "{drop} {jump_up}");
    }
}
