//! The FMU's own share of a communication step: the exported FMI 2.0 functions called in-process
//! through the rlib (no importer, no dlopen, no Python), driven every 1 ms through the manoeuvres
//! of `manoeuvres.rs` by the same governor and propeller, with the averaged mesh model. Prints
//! µs per `fmi2DoStep` and per `fmi2GetReal`/`fmi2SetReal` round of the master, and the
//! library's simulator through the same manoeuvre in the same run as the baseline (the FMI layer's
//! overhead is the ratio); asserts nothing. Run with `cargo bench --bench fmu_steps`, or name
//! manoeuvres to run only those.

#[path = "shared/manoeuvres.rs"]
mod shared;

use edgt::fmi2::exports::*;
use edgt::fmi2::gearbox::description::describe;
use edgt::fmi2::gearbox::variables::table;
use edgt::fmi2::types::*;
use edgt::model::params::REFERENCE_TOML;
use edgt::model::{Gearbox, ModelConfig, OperatingPoint};
use edgt::solve::integrator::{MeshModel, Settings, Simulator, SpeedMode};
use shared::{CONTROL, Governor, MANOEUVRES, Manoeuvre};
use std::ffi::CString;
use std::time::{Duration, Instant};

const INPUT_INERTIA: f64 = 20.0;
const OUTPUT_INERTIA: f64 = 5000.0;

/// The host logger: `fmi-sys`'s C shim (a variadic callback cannot be written in stable Rust),
/// which forwards to the `log` crate; nothing is installed behind it, so messages are dropped.
fn callbacks() -> fmi2CallbackFunctions {
    // SAFETY: the shim has the fmi2CallbackLogger signature (status as a C int).
    let logger = unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(
                fmi::fmi2::binding::fmi2ComponentEnvironment,
                fmi::fmi2::binding::fmi2String,
                fmi::fmi2::binding::fmi2Status,
                fmi::fmi2::binding::fmi2String,
                fmi::fmi2::binding::fmi2String,
                ...
            ),
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(fmi::fmi2::binding::logger::callback_logger_handler)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

struct Figures {
    /// Wall time inside fmi2DoStep (the FMU) or `Simulator::advance` (the library).
    stepping: Duration,
    /// Wall time of the master's get/set calls around the steps (the FMU only).
    exchange: Duration,
    /// fmi2Instantiate to fmi2ExitInitializationMode (the FMU) or the simulator's construction.
    setup: Duration,
    steps: u64,
}

fn check(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status::fmi2OK, "{what}");
}

/// The averaged FMU through manoeuvre `m`.
fn run_fmu(gb: &Gearbox, m: &Manoeuvre) -> Figures {
    let t = table(gb).unwrap();
    let vr = |n: &str| t.by_name(n).unwrap().value_reference;
    let resources = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmu_steps/resources");
    std::fs::create_dir_all(&resources).unwrap();
    std::fs::write(resources.join("gearbox.toml"), REFERENCE_TOML).unwrap();
    let cb = callbacks();
    let name = CString::new("bench").unwrap();
    let guid = CString::new(describe(gb).unwrap().guid).unwrap();
    let uri = CString::new(format!("file://{}", resources.display())).unwrap();
    let rated = OperatingPoint::from_power(gb, 3000.0, 1.0e6);
    let ratio = edgt::model::kinematics::Ratios::new(gb).overall;
    let k = rated.load_torque / (rated.input_speed / ratio).powi(2);
    let t0 = Instant::now();
    // SAFETY: every pointer passed lives through the call; the component is freed at the end.
    let c = unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        assert!(!c.is_null());
        check(
            fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            "setup",
        );
        check(fmi2EnterInitializationMode(c), "initialization");
        let ints = [vr("mesh_model"), vr("speed_mode")];
        check(
            fmi2SetInteger(c, ints.as_ptr(), 2, [1, 1].as_ptr()),
            "models",
        );
        let reals = [
            vr("input_inertia"),
            vr("output_inertia"),
            vr("initial_speed"),
        ];
        let start_speed = if m.from_rest { 0.0 } else { rated.input_speed };
        let values = [INPUT_INERTIA, OUTPUT_INERTIA, start_speed];
        check(
            fmi2SetReal(c, reals.as_ptr(), 3, values.as_ptr()),
            "shaft line",
        );
        check(fmi2ExitInitializationMode(c), "start");
        c
    };
    let setup = t0.elapsed();
    // The governor and the propeller of benches/manoeuvres.rs, on the FMU's outputs.
    let start_torque = if m.from_rest { 0.0 } else { rated.input_torque };
    let mut governor = Governor::new(rated.input_torque, rated.input_speed, start_torque);
    let inputs = [vr("input_torque"), vr("load_torque")];
    let speeds = [vr("input_speed"), vr("output_speed_mean")];
    let (mut stepping, mut exchange) = (Duration::ZERO, Duration::ZERO);
    let mut steps = 0u64;
    let mut time = 0.0;
    while time < m.duration - 0.5 * CONTROL {
        let e0 = Instant::now();
        let mut w = [0.0; 2];
        // SAFETY: as above.
        unsafe { check(fmi2GetReal(c, speeds.as_ptr(), 2, w.as_mut_ptr()), "speeds") };
        let engine = governor.torque((m.set_point)(time) * rated.input_speed - w[0]);
        let torques = [engine, (m.load)(time) * k * w[1] * w[1].abs()];
        unsafe {
            check(
                fmi2SetReal(c, inputs.as_ptr(), 2, torques.as_ptr()),
                "torques",
            )
        };
        let s0 = Instant::now();
        exchange += s0 - e0;
        let status = unsafe { fmi2DoStep(c, time, CONTROL, FMI2_TRUE) };
        stepping += s0.elapsed();
        // A warning (e.g. the averaged model's standstill notice) is fine.
        assert!(
            matches!(status, fmi2Status::fmi2OK | fmi2Status::fmi2Warning),
            "{} at t = {time}: {status:?}",
            m.name
        );
        time += CONTROL;
        steps += 1;
    }
    unsafe {
        fmi2Terminate(c);
        fmi2FreeInstance(c);
    }
    Figures {
        stepping,
        exchange,
        setup,
        steps,
    }
}

/// The library's averaged simulator through manoeuvre `m` (the baseline: what the FMU wraps).
fn run_library(gb: &Gearbox, m: &Manoeuvre) -> Figures {
    let rated = OperatingPoint::from_power(gb, 3000.0, 1.0e6);
    let ratio = edgt::model::kinematics::Ratios::new(gb).overall;
    let k = rated.load_torque / (rated.input_speed / ratio).powi(2);
    let config = ModelConfig {
        input_inertia: INPUT_INERTIA,
        output_inertia: OUTPUT_INERTIA,
        ..ModelConfig::of(gb)
    };
    let start = OperatingPoint {
        input_speed: if m.from_rest { 0.0 } else { rated.input_speed },
        ..rated
    };
    let settings = Settings {
        speed_mode: SpeedMode::Free,
        mesh_model: MeshModel::Averaged,
        ..Settings::default()
    };
    let t0 = Instant::now();
    let mut sim = Simulator::new(gb, &config, settings, &start).unwrap();
    let setup = t0.elapsed();
    let start_torque = if m.from_rest { 0.0 } else { rated.input_torque };
    let mut governor = Governor::new(rated.input_torque, rated.input_speed, start_torque);
    let mut output_speed = sim.carrier_speed();
    let mut stepping = Duration::ZERO;
    let mut steps = 0u64;
    while sim.time() < m.duration - 0.5 * CONTROL {
        let error = (m.set_point)(sim.time()) * rated.input_speed - sim.carrier_speed() * ratio;
        let engine = governor.torque(error);
        let load = (m.load)(sim.time()) * k * output_speed * output_speed.abs();
        let s0 = Instant::now();
        sim.set_torques(engine, load).unwrap();
        let before = sim.shaft_angles()[1];
        sim.advance(CONTROL, |_| {}).unwrap();
        output_speed = (sim.shaft_angles()[1] - before) / CONTROL;
        stepping += s0.elapsed();
        steps += 1;
    }
    Figures {
        stepping,
        exchange: Duration::ZERO,
        setup,
        steps,
    }
}

fn main() {
    let gb = Gearbox::reference();
    let chosen: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    println!(
        "{:<11} {:>8} {:>13} {:>13} {:>9} {:>13} {:>12} {:>12}",
        "manoeuvre",
        "sim [s]",
        "FMU µs/step",
        "get+set µs",
        "setup [s]",
        "library µs",
        "lib. setup",
        "FMU/library"
    );
    let us = |d: Duration, n: u64| d.as_secs_f64() * 1e6 / n as f64;
    for m in MANOEUVRES
        .iter()
        .filter(|m| chosen.is_empty() || chosen.iter().any(|c| c == m.name))
    {
        let fmu = run_fmu(&gb, m);
        let library = run_library(&gb, m);
        let (f, l) = (
            us(fmu.stepping, fmu.steps),
            us(library.stepping, library.steps),
        );
        println!(
            "{:<11} {:>8.1} {:>13.2} {:>13.3} {:>9.3} {:>13.2} {:>12.4} {:>12.2}",
            m.name,
            m.duration,
            f,
            us(fmu.exchange, fmu.steps),
            fmu.setup.as_secs_f64(),
            l,
            library.setup.as_secs_f64(),
            f / l
        );
    }
}
