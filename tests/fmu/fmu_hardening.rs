//! Hostile inputs that once hung the FMU or let NaN pass behind fmi2OK (through the `fmi`
//! importer and the library): extreme parameter files, a FIFO as the parameter file, a runaway
//! free speed, a communication step that needs too many internal steps, a subnormal initial
//! speed.

use crate::importer;

use edgt::model::Gearbox;
use edgt::model::params::REFERENCE_TOML;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiInstance;
use importer::*;
use std::time::{Duration, Instant};

/// Extreme values that overflowed or hung the modal balancing are refused by the parameter
/// ranges at once, with the field and the range.
#[test]
fn extreme_parameter_files_are_refused_quickly() {
    for (field, value) in [
        ("differential.sun.mass", "1e-300"),
        ("carrier.inertia", "1e-300"),
        ("differential.sun_planet_stiffness", "1e300"),
        ("encased.planet_bearing.viscosity", "1e-30"),
        ("couplings.f1_s2_shaft_stiffness", "1e30"),
    ] {
        let started = Instant::now();
        let e = Gearbox::from_toml_str(REFERENCE_TOML, &[format!("{field}={value}")])
            .unwrap_err()
            .to_string();
        assert!(started.elapsed() < Duration::from_secs(10));
        assert!(e.contains(field) && e.contains("<= value <="), "{e}");
    }
}

/// A FIFO named gearbox.toml would block a reader forever: refused as "not a regular file".
#[test]
fn a_fifo_as_the_parameter_file_is_refused() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fifo-resources");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("gearbox.toml");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("SKIPPED: mkfifo is not available");
        return;
    }
    let started = Instant::now();
    let e = edgt::fmi2::resources::load_model(&format!("file://{}", dir.display()))
        .err()
        .expect("a FIFO is refused");
    assert!(started.elapsed() < Duration::from_secs(10));
    assert!(e.contains("not a regular file"), "{e}");
    let e = Gearbox::load(&fifo, &[]).unwrap_err().to_string();
    assert!(e.contains("not a regular file"), "{e}");
}

/// Free speed without load runs away: the step ends with fmi2Discard at max_speed, with the
/// time of the last good internal step, and the outputs stay finite.
#[test]
fn a_runaway_ends_at_max_speed_with_discard() {
    let name = "runaway";
    let mut inst = new_instance(name);
    inst.set_integer(&[vr("speed_mode")], &[1]).unwrap();
    // A one-second step: more internal steps than the default cap allows (raised as the
    // variable's description says).
    inst.set_integer(&[vr("max_internal_steps")], &[5_000_000])
        .unwrap();
    set(&mut inst, "load_torque", 0.0).unwrap();
    init(&mut inst);
    let max = get(&mut inst, "max_speed");
    let result = inst.do_step(0.0, 1.0, true);
    assert!(
        matches!(result, Err(fmi::fmi2::Fmi2Error::Discard)),
        "{result:?}"
    );
    let m = last_message(name);
    assert!(m.contains("max_speed"), "{m}");
    let last = inst.last_successful_time().unwrap();
    assert!(last > 0.0 && last < 1.0, "{last}");
    let w = get(&mut inst, "input_speed");
    assert!(
        w.is_finite() && w <= max * 1.001 && w > 0.9 * max,
        "{w} vs {max}"
    );
}

/// A communication step that needs more internal steps than max_internal_steps is refused
/// before it starts (fmi2Error, the instance unchanged and usable).
#[test]
fn too_long_a_step_is_refused_before_it_starts() {
    let name = "too-long";
    let mut inst = new_instance(name);
    init(&mut inst);
    let before = get(&mut inst, "mesh_force_differential_external_1");
    let started = Instant::now();
    assert!(is_error(inst.do_step(0.0, 100.0, true)));
    assert!(started.elapsed() < Duration::from_secs(10));
    let m = last_message(name);
    assert!(m.contains("max_internal_steps"), "{m}");
    assert_eq!(get(&mut inst, "mesh_force_differential_external_1"), before);
    inst.do_step(0.0, 1e-3, true).unwrap();
    // A refused call changes nothing, the clock included: a too-long step whose start is off
    // by 5 % of a step (within what a step may be off) leaves the time where it was, and the
    // correct next step is taken.
    let h = 1e-3;
    assert!(is_error(inst.do_step(h + 0.05 * h, 100.0, true)));
    assert_eq!(inst.last_successful_time().unwrap(), h);
    inst.do_step(h, h, true).unwrap();
    assert_eq!(inst.last_successful_time().unwrap(), 2.0 * h);
}

/// FMI 2.0 §4.2.2: currentCommunicationPoint is the FMU's time. Round-off of a master that
/// adds up its steps passes silently (fmi2OK); a larger mismatch up to a tenth of the step is
/// taken from the master's time with fmi2Warning and a logged message; beyond it the step is
/// refused with fmi2Error.
#[test]
fn a_communication_point_off_the_fmu_time_is_warned_or_refused() {
    let name = "time-mismatch";
    let mut inst = new_instance(name);
    init(&mut inst);
    let h = 1e-3;
    let mut t = 0.0;
    for _ in 0..10 {
        t += h;
    }
    // Ten added steps are not exactly 10 h: round-off.
    let mut now = 0.0;
    for _ in 0..10 {
        assert!(matches!(
            inst.do_step(now, h, true),
            Ok(fmi::fmi2::Fmi2Res::OK)
        ));
        now += h;
    }
    assert_eq!(now, t);
    let warned = inst.do_step(t + 0.05 * h, h, true);
    assert!(
        matches!(warned, Ok(fmi::fmi2::Fmi2Res::Warning)),
        "{warned:?}"
    );
    let m = last_message(name);
    assert!(
        m.contains("currentCommunicationPoint") && m.contains("more than round-off"),
        "{m}"
    );
    let t = t + 0.05 * h + h;
    assert!(is_error(inst.do_step(t + 0.2 * h, h, true)));
    assert!(last_message(name).contains("the step was not taken"));
    assert!(matches!(
        inst.do_step(t, h, true),
        Ok(fmi::fmi2::Fmi2Res::OK)
    ));
}

/// The smallest positive initial speed starts and steps with finite outputs.
#[test]
fn a_subnormal_initial_speed_runs() {
    let mut inst = new_instance("subnormal");
    set(&mut inst, "initial_speed", 5e-324).unwrap();
    init(&mut inst);
    let mut t = 0.0;
    for _ in 0..3 {
        inst.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
    }
    let names = [
        "input_speed",
        "mesh_force_differential_external_1",
        "bearing_force_differential_1_radial",
        "output_torque",
    ];
    for n in names {
        assert!(get(&mut inst, n).is_finite(), "{n}");
    }
    FmiInstance::terminate(&mut inst).unwrap();
}

/// The packager asks the library it ships for the GUID of the parameter file
/// (`edgt_resource_guid`): the test run's library agrees; a library without it is named as such.
#[test]
fn the_packager_checks_the_library_it_ships() {
    let (_, desc) = edgt::package::describe_gearbox(REFERENCE_TOML, None).unwrap();
    use edgt::package::smoke::{SmokeError, library_guid};
    assert_eq!(
        library_guid(&library(), "gearbox.toml", REFERENCE_TOML).unwrap(),
        desc.guid
    );
    // The same dispatch as fmi2Instantiate's: by the resource file's name.
    let propeller = edgt::fmi2::partner::Kind::Propeller;
    assert_eq!(
        library_guid(&library(), "partner.toml", &propeller.resource_text()).unwrap(),
        edgt::fmi2::partner::describe(propeller).1
    );
    for (name, text) in [
        ("gearbox.toml", propeller.resource_text()),
        ("partner.toml", REFERENCE_TOML.to_string()),
        ("other.toml", REFERENCE_TOML.to_string()),
    ] {
        assert_eq!(
            library_guid(&library(), name, &text),
            Err(SmokeError::Refused),
            "{name}"
        );
    }
    // Its dynamic symbols read as the FMU's library's, without the marks of a Python extension
    // (the packager's check, src/package/elf.rs; tests/python runs it on the wheel's extension).
    use edgt::package::elf::{dynamic_symbols, python_extension};
    let symbols = dynamic_symbols(&std::fs::read(library()).unwrap()).expect("an ELF64 library");
    assert!(
        symbols
            .iter()
            .any(|s| s.defined && s.name == "fmi2Instantiate")
    );
    assert!(symbols.iter().any(|s| !s.defined && s.name == "malloc"));
    assert_eq!(python_extension(&symbols), None);
    let libm = std::path::Path::new("/lib/x86_64-linux-gnu/libm.so.6");
    if libm.exists() {
        let symbols = dynamic_symbols(&std::fs::read(libm).unwrap()).expect("an ELF64 library");
        assert!(symbols.iter().any(|s| s.defined && s.name == "cos"));
        assert_eq!(python_extension(&symbols), None);
        let e = library_guid(libm, "gearbox.toml", REFERENCE_TOML)
            .unwrap_err()
            .to_string();
        assert!(e.contains("does not export edgt_resource_guid"), "{e}");
    }
    let e = library_guid(
        std::path::Path::new("/nonexistent.so"),
        "gearbox.toml",
        REFERENCE_TOML,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("cannot load it"), "{e}");
}
