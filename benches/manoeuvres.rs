//! Manoeuvre benchmark: simulated seconds per wall second of the in-process simulator through
//! the manoeuvres a gearbox is sized by, in both mesh models; prints figures, asserts nothing.
//! Run with `cargo bench --bench manoeuvres` (one thread), or name manoeuvres to run only
//! those (`cargo bench --bench manoeuvres -- crash-stop`); `--averaged-only` leaves the
//! baselines out (for a profiler).
//!
//! The shaft line of the README's run-up (20 kg·m² on the input, 5000 kg·m² on the output), a
//! propeller law Q = k ω|ω| through the rated point, an engine governed by a proportional-
//! integral speed controller with its torque limited to ±1.1 × rated (the integral held while
//! the limit acts), all driven at a 1 ms control interval as a co-simulation master does. Manoeuvres: steady running at rated; a run-up from rest to
//! rated; a +30 % load step; a propeller emergence (load to 30 % for 0.5 s and back); a crash
//! stop from rated through zero to rated astern. The same-run baseline of each averaged figure
//! is the resolved model through the same manoeuvre (over a shorter stretch of it where the
//! resolved model would take minutes: its rate is per simulated second), and the averaged model
//! as it was before the speed work (`AveragedStep::Full`, the exact step of the whole system);
//! set-up (the simulator's construction) is timed apart.

use edgt::model::{Gearbox, ModelConfig, OperatingPoint};
use edgt::solve::integrator::{AveragedStep, MeshModel, Settings, Simulator, SpeedMode};
use std::time::Instant;

#[path = "shared/manoeuvres.rs"]
mod shared;
use shared::{CONTROL, Governor, MANOEUVRES, Manoeuvre};

struct Figures {
    simulated: f64,
    wall: f64,
    setup: f64,
    steps: u64,
    /// Of the steps, those of the averaged model in the axisymmetric subspace.
    subspace: u64,
    reassemblies: u64,
}

fn run(
    gb: &Gearbox,
    m: &Manoeuvre,
    mesh_model: MeshModel,
    averaged_step: AveragedStep,
    duration: f64,
) -> Figures {
    let rated = OperatingPoint::from_power(gb, 3000.0, 1.0e6);
    let ratio = edgt::model::kinematics::Ratios::new(gb).overall;
    let rated_carrier = rated.input_speed / ratio;
    let k = rated.load_torque / rated_carrier.powi(2);
    let config = ModelConfig {
        input_inertia: 20.0,
        output_inertia: 5000.0,
        // The file's own configuration (losses acting), as `edgt simulate` and the FMU run it.
        ..ModelConfig::of(gb)
    };
    let start = if m.from_rest {
        OperatingPoint {
            input_speed: 0.0,
            input_torque: rated.input_torque,
            load_torque: 0.0,
        }
    } else {
        rated
    };
    let settings = Settings {
        speed_mode: SpeedMode::Free,
        mesh_model,
        averaged_step,
        ..Settings::default()
    };
    let t0 = Instant::now();
    let mut sim = Simulator::new(gb, &config, settings, &start).unwrap();
    let setup = t0.elapsed().as_secs_f64();
    let mut governor = Governor::new(rated.input_torque, rated.input_speed, start.input_torque);
    let t1 = Instant::now();
    let (steps0, re0) = (sim.steps(), sim.reassemblies());
    let mut omega = sim.carrier_speed();
    while sim.time() < duration - 0.5 * CONTROL {
        let t = sim.time();
        let input_speed = omega * ratio;
        let wanted = (m.set_point)(t) * rated.input_speed;
        let engine = governor.torque(wanted - input_speed);
        let load = (m.load)(t) * k * omega * omega.abs();
        sim.set_torques(engine, load).unwrap();
        let before = sim.shaft_angles()[1];
        sim.advance(CONTROL, |_| {}).unwrap();
        omega = (sim.shaft_angles()[1] - before) / CONTROL;
    }
    Figures {
        simulated: duration,
        wall: t1.elapsed().as_secs_f64(),
        setup,
        steps: sim.steps() - steps0,
        subspace: sim.axisymmetric_steps(),
        reassemblies: sim.reassemblies() - re0,
    }
}

fn main() {
    let gb = Gearbox::reference();
    let averaged_only = std::env::args().any(|a| a == "--averaged-only");
    let chosen: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    println!(
        "{:<11} {:<9} {:>9} {:>9} {:>10} {:>9} {:>10} {:>8} {:>12} {:>9}",
        "manoeuvre",
        "model",
        "sim [s]",
        "wall [s]",
        "sim s/s",
        "setup [s]",
        "steps",
        "re-ass.",
        "vs resolved",
        "vs full"
    );
    for m in MANOEUVRES
        .iter()
        .filter(|m| chosen.is_empty() || chosen.iter().any(|c| c == m.name))
    {
        // The resolved model over the first 2 s (10 s for the run-up from rest, where the
        // train is slow): its rate per simulated second is the baseline.
        let resolved_span = f64::min(if m.from_rest { 10.0 } else { 2.0 }, m.duration);
        let averaged = run(
            &gb,
            m,
            MeshModel::Averaged,
            AveragedStep::default(),
            m.duration,
        );
        if averaged_only {
            println!(
                "{:<11} averaged {:>9.3} s wall, {} steps ({} in the subspace), {} re-assemblies",
                m.name, averaged.wall, averaged.steps, averaged.subspace, averaged.reassemblies
            );
            continue;
        }
        let resolved = run(
            &gb,
            m,
            MeshModel::Resolved,
            AveragedStep::Full,
            resolved_span,
        );
        let full = run(&gb, m, MeshModel::Averaged, AveragedStep::Full, m.duration);
        let rate = |f: &Figures| f.simulated / f.wall;
        for (model, f) in [
            ("resolved", &resolved),
            ("av. full", &full),
            ("averaged", &averaged),
        ] {
            println!(
                "{:<11} {:<9} {:>9.1} {:>9.3} {:>10.1} {:>9.3} {:>10} {:>8} {:>12.2} {:>9.2}",
                m.name,
                model,
                f.simulated,
                f.wall,
                rate(f),
                f.setup,
                f.steps,
                f.reassemblies,
                rate(f) / rate(&resolved),
                rate(f) / rate(&full)
            );
        }
    }
}
