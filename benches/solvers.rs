//! Solver benchmark: prints figures, asserts nothing. Run with `cargo bench --bench solvers`
//! (every figure on one thread).
//!
//! * Time integrator at the default accuracy (default steps per period), journal bearings,
//!   500 / 3000 / 6000 r/min: µs per internal step and simulated seconds per wall second; the
//!   baseline measured in the same run is the per-step cost of re-forming and LU-factorizing the
//!   full effective matrix (what the low-rank Woodbury update avoids).
//! * The generalized-α kernel alone: µs per step with the Neumann-series capacitance solve and,
//!   as the baseline in the same run, with Gaussian elimination at every step (the earlier kernel).
//! * Harmonic balance at the default orders: ms per operating point (mesh statistics included),
//!   against the direct block solver (one complex LU per harmonic block) as the baseline.
//! * The averaged mesh model against the resolved one at rated speed, stepped every 1 ms.
//! * The drivetrain in a loop (explicit coupling every 1 ms, as a master does): a prescribed-speed
//!   run at rated speed (the baseline), a free-speed run-up 30 → 100 % against a propeller and a
//!   crash stop through zero to astern, each 0.5 simulated s: wall time, steps, re-assemblies and
//!   the ratio to the baseline.

use edgt::model::{Gearbox, ModelConfig, OperatingPoint, assemble};
use edgt::solve::galpha::{Alpha, CapacitanceSolver, GeneralizedAlpha};
use edgt::solve::harmonic::{self, BlockSolver, HarmonicOrders, SolverOptions};
use edgt::solve::integrator::{MeshModel, Settings, Simulator, SpeedMode};
use nalgebra::{DMatrix, DVector};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Per-step cost of the refactorizing alternative: form S(t) = (1−αm)M + (1−αf)(γhC + βh²K(t))
/// with the current mesh stiffness, LU-factorize and solve once.
fn dense_step_cost(sys: &edgt::model::System, h: f64, steps: usize) -> f64 {
    let al = Alpha::new(Settings::default().rho_inf);
    let c = &sys.damping + &sys.gyroscopic;
    let base = &sys.mass * (1.0 - al.am) + &c * ((1.0 - al.af) * al.gamma * h);
    let rhs = DVector::from_element(sys.dof(), 1.0);
    let t = Instant::now();
    let mut sink = 0.0;
    for k in 0..steps {
        let mut k_t: DMatrix<f64> = sys.stiffness.clone();
        for m in &sys.meshes {
            let rel = m.relative_stiffness(m.angle(k as f64 * h)) - 1.0;
            k_t += &m.w * m.w.transpose() * (m.k0 * rel);
        }
        let s = &base + k_t * ((1.0 - al.af) * al.beta * h * h);
        sink += s.lu().solve(&rhs).map(|x| x[0]).unwrap_or(0.0);
    }
    std::hint::black_box(sink);
    t.elapsed().as_secs_f64() / steps as f64
}

/// Per-step cost of the bare generalized-α kernel on the assembled model at the simulator's
/// speed and step, with the given capacitance solver (the elimination of every step is the
/// earlier kernel, the baseline of the Neumann series).
fn kernel_cost(
    sim: &Simulator,
    h: f64,
    solver: CapacitanceSolver,
    contact: bool,
    steps: usize,
) -> f64 {
    let mut model = edgt::solve::integrator::linear_model(sim.system());
    if !contact {
        // Linear meshes that never separate: the kernel without the contact bookkeeping.
        model.meshes.iter_mut().for_each(|m| m.other = None);
    }
    let n = model.mass.len();
    let omega = sim.carrier_speed();
    let mut ga = GeneralizedAlpha::new(model, Settings::default().rho_inf);
    ga.set_capacitance_solver(solver);
    ga.set_state(sim.displacement(), &DVector::zeros(n), 0.0, omega);
    let mut times = vec![];
    for rep in 0..5 {
        let t = Instant::now();
        for k in 0..steps {
            let phi = omega * h * (rep * steps + k + 1) as f64;
            ga.step(h, phi, omega, 1.0).unwrap();
        }
        times.push(t.elapsed().as_secs_f64() / steps as f64);
    }
    median(times)
}

fn hb_time(sys: &edgt::model::System, block_solver: BlockSolver) -> f64 {
    let options = SolverOptions {
        block_solver,
        ..SolverOptions::default()
    };
    let mut times = vec![];
    for _ in 0..21 {
        let t = Instant::now();
        let ss = harmonic::solve_with(sys, HarmonicOrders::default(), &options).unwrap();
        std::hint::black_box(ss.mesh_stats(sys));
        times.push(t.elapsed().as_secs_f64());
    }
    median(times)
}

fn main() {
    let gb = Gearbox::reference();
    // `cargo bench --bench solvers -- losses`: that section alone.
    if std::env::args().any(|a| a == "losses") {
        losses(&gb);
        return;
    }
    // `cargo bench --bench solvers -- contact`: the harmonic balance with tooth contact alone.
    if std::env::args().any(|a| a == "contact") {
        contact_steady(&gb);
        return;
    }
    println!(
        "{} logical cores; every figure on one thread; reference gearbox, journal bearings, 1 MW",
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    );
    println!(
        "{:>6} {:>9} {:>9} {:>10} {:>12} {:>9} {:>9} {:>10} {:>9}",
        "r/min",
        "h [µs]",
        "µs/step",
        "sim s/s",
        "dense µs/st",
        "ratio",
        "HB [ms]",
        "direct[ms]",
        "ratio"
    );
    for rpm in [500.0, 3000.0, 6000.0] {
        let op = OperatingPoint::from_power(&gb, rpm, 1.0e6);
        let config = ModelConfig::default();
        let mut sim = Simulator::new(&gb, &config, Settings::default(), &op).unwrap();
        let duration = 0.25;
        sim.advance(0.01, |_| {}).unwrap(); // warm-up
        let steps0 = sim.steps();
        let t = Instant::now();
        sim.advance(duration, |_| {}).unwrap();
        let wall = t.elapsed().as_secs_f64();
        let steps = (sim.steps() - steps0) as f64;
        let h = duration / steps;
        let sys = assemble(&gb, &config, &op).unwrap();
        let dense = dense_step_cost(&sys, h, 5000);
        let modal = hb_time(&sys, BlockSolver::Auto);
        let direct = hb_time(&sys, BlockSolver::Direct);
        println!(
            "{:>6.0} {:>9.3} {:>9.3} {:>10.3} {:>12.3} {:>9.1} {:>9.2} {:>10.2} {:>9.1}",
            rpm,
            h * 1e6,
            wall / steps * 1e6,
            duration / wall,
            dense * 1e6,
            dense / (wall / steps),
            modal * 1e3,
            direct * 1e3,
            direct / modal
        );
    }
    kernels(&gb);
    drivetrain(&gb);
    averaged(&gb);
    losses(&gb);
}

/// The harmonic balance with tooth contact at operating points where the teeth separate,
/// against the linear harmonic balance (the baseline) and against the time integration that
/// finds the same state (settled for ten decay times of the slowest mode, then 200 encased
/// mesh periods), each the median of 3.
fn contact_steady(gb: &Gearbox) {
    use edgt::model::modes;
    use edgt::solve::harmonic::ContactOptions;
    println!("\nharmonic balance with tooth contact (median of 3):");
    println!(
        "{:>6} {:>6} {:>11} {:>12} {:>8} {:>7} {:>14} {:>9}",
        "r/min", "kW", "linear [ms]", "contact [ms]", "ratio", "Newton", "time int. [s]", "ratio"
    );
    for (rpm, power) in [(3000.0, 200e3), (3000.0, 300e3), (4800.0, 300e3)] {
        let op = OperatingPoint::from_power(gb, rpm, power);
        let config = ModelConfig::default();
        let sys = assemble(gb, &config, &op).unwrap();
        let orders = HarmonicOrders::default();
        let (mut lin, mut con, mut ti, mut newton) = (vec![], vec![], vec![], 0);
        for _ in 0..3 {
            let t = Instant::now();
            let ss = harmonic::solve(&sys, orders).unwrap();
            std::hint::black_box(ss.mesh_stats(&sys));
            lin.push(t.elapsed().as_secs_f64());
            let t = Instant::now();
            let c =
                harmonic::solve_contact(&sys, orders, &ContactOptions::default(), None).unwrap();
            std::hint::black_box(c.mesh_stats(&sys));
            con.push(t.elapsed().as_secs_f64());
            newton = c.newton_iterations().unwrap_or(0);
            let t = Instant::now();
            let mut sim = Simulator::new(gb, &config, Settings::default(), &op).unwrap();
            let settle = 10.0 / modes::slowest_decay_rate(&modes::analyse(&sys).unwrap());
            let window = 200.0 / sys.meshes.last().unwrap().frequency_hz;
            sim.advance(settle + window, |_| {}).unwrap();
            ti.push(t.elapsed().as_secs_f64());
        }
        let (l, c, t) = (median(lin), median(con), median(ti));
        println!(
            "{:>6} {:>6} {:>11.1} {:>12.1} {:>8.1} {:>7} {:>14.2} {:>9.2}",
            rpm,
            power / 1e3,
            l * 1e3,
            c * 1e3,
            c / l,
            newton,
            t,
            c / t
        );
    }
}

/// The cost of the losses acting (docs/model.md §20): free speed at rated under the balancing
/// load, 0.25 simulated s, both mesh models, lossless (baseline, same run) against lossy; the
/// median of five runs each, the two interleaved.
fn losses(gb: &Gearbox) {
    println!("\nlosses acting, free speed at rated (0.25 simulated s, median of 5, interleaved):");
    println!(
        "{:<10} {:>18} {:>18} {:>9} {:>14}",
        "mesh model", "lossless µs/step", "with losses µs/step", "ratio", "reassemblies"
    );
    for mesh_model in [MeshModel::Resolved, MeshModel::Averaged] {
        let run = |losses: bool| {
            let config = ModelConfig {
                losses,
                ..ModelConfig::default()
            };
            let op = OperatingPoint::balanced(gb, &config, 3000.0, 1.0e6);
            let settings = Settings {
                speed_mode: SpeedMode::Free,
                mesh_model,
                ..Settings::default()
            };
            let mut sim = Simulator::new(gb, &config, settings, &op).unwrap();
            sim.advance(0.01, |_| {}).unwrap();
            let (steps0, re0) = (sim.steps(), sim.reassemblies());
            let t = Instant::now();
            for _ in 0..250 {
                sim.advance(1e-3, |_| {}).unwrap();
            }
            (
                t.elapsed().as_secs_f64() / (sim.steps() - steps0) as f64,
                sim.reassemblies() - re0,
            )
        };
        let (mut without, mut with, mut re) = (Vec::new(), Vec::new(), [0; 2]);
        for _ in 0..5 {
            let (a, ra) = run(false);
            let (b, rb) = run(true);
            without.push(a);
            with.push(b);
            re = [ra, rb];
        }
        let (lossless, lossy) = (median(without), median(with));
        println!(
            "{:<10} {:>18.3} {:>18.3} {:>9.3} {:>7} {:>6}",
            format!("{mesh_model:?}"),
            lossless * 1e6,
            lossy * 1e6,
            lossy / lossless,
            re[0],
            re[1]
        );
    }
}

/// The averaged mesh model against the resolved one: 2 simulated s at rated 3000 r/min in free
/// speed mode with balanced torques set every 1 ms (as a master steps the FMU), one thread.
fn averaged(gb: &Gearbox) {
    println!("\nmesh models, 2 simulated s at 3000 r/min, torques set every 1 ms:");
    println!(
        "{:<10} {:>9} {:>12} {:>12} {:>9}",
        "model", "wall [s]", "µs per 1 ms", "sim s/s", "ratio"
    );
    let op = OperatingPoint::from_power(gb, 3000.0, 1.0e6);
    let mut base = None;
    for (name, mesh_model) in [
        ("resolved", MeshModel::Resolved),
        ("averaged", MeshModel::Averaged),
    ] {
        let settings = Settings {
            speed_mode: SpeedMode::Free,
            mesh_model,
            ..Settings::default()
        };
        let mut sim = Simulator::new(gb, &ModelConfig::default(), settings, &op).unwrap();
        sim.advance(1e-3, |_| {}).unwrap();
        let t = Instant::now();
        for _ in 0..2000 {
            sim.set_torques(op.input_torque, op.load_torque).unwrap();
            sim.advance(1e-3, |_| {}).unwrap();
        }
        let wall = t.elapsed().as_secs_f64();
        let b = *base.get_or_insert(wall);
        println!(
            "{name:<10} {wall:>9.4} {:>12.2} {:>12.0} {:>9.4}",
            wall / 2000.0 * 1e6,
            2.0 / wall,
            wall / b
        );
    }
}

/// The generalized-α kernel alone: the Neumann-series capacitance solve against elimination at
/// every step (the earlier kernel), same model, step and speed; and the meshes as contacts
/// (two flanks, the backlash, the check for a contact change after every step) against linear
/// meshes that never separate, in loaded running (no change happens).
fn kernels(gb: &Gearbox) {
    println!("\ngeneralized-alpha kernel alone (median of 5 x 50 000 steps):");
    println!(
        "{:>6} {:>9} {:>14} {:>17} {:>9} {:>15} {:>9}",
        "r/min",
        "h [µs]",
        "series µs/st",
        "elimination µs/st",
        "ratio",
        "linear µs/st",
        "contact/linear"
    );
    for rpm in [500.0, 3000.0, 6000.0] {
        let op = OperatingPoint::from_power(gb, rpm, 1.0e6);
        let sim = Simulator::new(gb, &ModelConfig::default(), Settings::default(), &op).unwrap();
        let h = sim.nominal_step();
        let series = kernel_cost(&sim, h, CapacitanceSolver::Auto, true, 50_000);
        let elimination = kernel_cost(&sim, h, CapacitanceSolver::Elimination, true, 50_000);
        let linear = kernel_cost(&sim, h, CapacitanceSolver::Auto, false, 50_000);
        println!(
            "{:>6.0} {:>9.3} {:>14.3} {:>17.3} {:>9.2} {:>15.3} {:>9.2}",
            rpm,
            h * 1e6,
            series * 1e6,
            elimination * 1e6,
            elimination / series,
            linear * 1e6,
            series / linear
        );
    }
}

/// One drivetrain scenario: `engine(t, ω_out)` and `load(ω_out)` every `dt` from the step-mean
/// output speed; returns (wall s, steps, re-assemblies).
fn scenario(
    gb: &Gearbox,
    mode: SpeedMode,
    start: OperatingPoint,
    engine: impl Fn(f64) -> f64,
    load: impl Fn(f64) -> f64,
) -> (f64, u64, u64) {
    let settings = Settings {
        speed_mode: mode,
        ..Settings::default()
    };
    let mut sim = Simulator::new(gb, &ModelConfig::default(), settings, &start).unwrap();
    let (dt, duration) = (1e-3, 0.5);
    let mut omega = sim.carrier_speed();
    let t = Instant::now();
    for _ in 0..(duration / dt) as usize {
        sim.set_torques(engine(sim.time()), load(omega)).unwrap();
        let phi = sim.carrier_angle();
        sim.advance(dt, |_| {}).unwrap();
        omega = (sim.carrier_angle() - phi) / dt;
    }
    (t.elapsed().as_secs_f64(), sim.steps(), sim.reassemblies())
}

fn drivetrain(gb: &Gearbox) {
    let op = OperatingPoint::from_power(gb, 3000.0, 1.0e6);
    let ratio = edgt::model::kinematics::Ratios::new(gb).overall;
    let k = op.load_torque / (op.input_speed / ratio).powi(2);
    let propeller = |w: f64| k * w * w.abs();
    let rated = op.input_torque;
    let runup = OperatingPoint {
        input_speed: 0.3 * op.input_speed,
        load_torque: 0.09 * op.load_torque,
        ..op
    };
    let runs = [
        ("prescribed, rated", SpeedMode::Prescribed, op, 0.0),
        ("free, run-up 30-100 %", SpeedMode::Free, runup, 0.0),
        ("free, crash stop", SpeedMode::Free, op, 0.05),
    ];
    println!("\ndrivetrain in a loop (coupling every 1 ms, 0.5 simulated s each):");
    println!(
        "{:<24} {:>9} {:>9} {:>13} {:>10} {:>9}",
        "scenario", "wall [s]", "steps", "reassemblies", "µs/step", "ratio"
    );
    let mut base = None;
    for (name, mode, start, reverse_at) in runs {
        let engine = |t: f64| {
            if reverse_at > 0.0 && t >= reverse_at {
                -rated
            } else {
                rated
            }
        };
        let (wall, steps, re) = scenario(gb, mode, start, engine, propeller);
        let b = *base.get_or_insert(wall);
        println!(
            "{name:<24} {wall:>9.3} {steps:>9} {re:>13} {:>10.3} {:>9.2}",
            wall / steps as f64 * 1e6,
            wall / b
        );
    }
}
