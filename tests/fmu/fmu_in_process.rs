//! The exported functions called in-process through the rlib (no dlopen): what an importer
//! cannot provoke — a panic inside a call (it must become fmi2Fatal, logged, never unwind into
//! C) — plus the state-machine table, resource-location forms and the serialized-state checks.
//!
//! The host logger is `fmi-sys`'s C shim (it formats the variadic call with vsnprintf and
//! forwards to the `log` crate), the same one tests/fmu/fmu_importer.rs uses.

use crate::inprocess;

use edgt::fmi2::core::fmustate::FmuState;
use edgt::fmi2::core::instance::Done;
use edgt::fmi2::core::state_machine::{Call, Mode};
use edgt::fmi2::core::uri::resource_directory;
use edgt::fmi2::exports::*;
use edgt::fmi2::ffi::component::guard;
use edgt::fmi2::gearbox::description::describe;
use edgt::fmi2::types::*;
use edgt::model::Gearbox;
use inprocess::*;
use std::path::PathBuf;

#[test]
fn a_panic_becomes_fatal_and_is_logged() {
    let c = instantiate("panics");
    start(&c);
    let status = unsafe {
        guard(c.0, Call::DoStep, |_| -> Result<Done, _> {
            panic!("injected failure")
        })
    };
    assert_eq!(status, fmi2Status::fmi2Fatal);
    let log = messages("panics");
    assert!(
        log.iter()
            .any(|m| m.contains("panic") && m.contains("injected failure")),
        "{log:?}"
    );
    // Fatal: everything but fmi2FreeInstance (and freeing states) is refused.
    unsafe {
        assert_eq!(fmi2DoStep(c.0, 0.0, 1e-3, FMI2_TRUE), fmi2Status::fmi2Error);
        assert_eq!(fmi2Reset(c.0), fmi2Status::fmi2Error);
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c.0, &mut st), fmi2Status::fmi2Error);
        assert_eq!(fmi2FreeFMUstate(c.0, &mut st), fmi2Status::fmi2OK);
    }
    assert!(messages("panics").last().unwrap().contains("fatal"));
}

#[test]
fn null_pointers_are_refused_without_crashing() {
    unsafe {
        assert_eq!(
            fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, FMI2_TRUE),
            fmi2Status::fmi2Error
        );
        fmi2FreeInstance(std::ptr::null_mut());
        let c = instantiate("nulls");
        start(&c);
        assert_eq!(
            fmi2GetReal(c.0, std::ptr::null(), 1, std::ptr::null_mut()),
            fmi2Status::fmi2Error
        );
        assert!(messages("nulls").last().unwrap().contains("vr is NULL"));
        assert_eq!(
            fmi2GetReal(c.0, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2GetFMUstate(c.0, std::ptr::null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            fmi2SetFMUstate(c.0, std::ptr::null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            fmi2FreeFMUstate(c.0, std::ptr::null_mut()),
            fmi2Status::fmi2OK
        );
        let mut size = 0usize;
        assert_eq!(
            fmi2SerializedFMUstateSize(c.0, std::ptr::null_mut(), &mut size),
            fmi2Status::fmi2Error
        );
        let mut t = 0.0;
        assert_eq!(
            fmi2GetRealStatus(c.0, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2GetRealStatus(c.0, FMI2_LAST_SUCCESSFUL_TIME, std::ptr::null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(fmi2DoStep(c.0, 0.0, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
        // Input derivatives: an empty list is fine, NULL arrays with entries are refused.
        assert_eq!(
            fmi2SetRealInputDerivatives(
                c.0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null()
            ),
            fmi2Status::fmi2OK
        );
        let vr = [0u32];
        assert_eq!(
            fmi2SetRealInputDerivatives(c.0, vr.as_ptr(), 1, std::ptr::null(), std::ptr::null()),
            fmi2Status::fmi2Error
        );
        // Unsupported functions: fmi2Error with a message; the instance goes on.
        assert_eq!(
            fmi2GetRealOutputDerivatives(
                c.0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            fmi2Status::fmi2Error
        );
        // A status the slave cannot provide: fmi2Discard (FMI 2.0 §4.2.3), state unchanged.
        let mut k = 0;
        assert_eq!(
            fmi2GetIntegerStatus(c.0, FMI2_DO_STEP_STATUS, &mut k),
            fmi2Status::fmi2Discard
        );
        assert_eq!(fmi2DoStep(c.0, 1e-3, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi2GetTypesPlatform())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn the_state_table_matches_the_standard() {
    use Mode::*;
    let allowed = |call: Call| -> Vec<Mode> {
        Mode::ALL
            .iter()
            .copied()
            .filter(|m| call.allowed().contains(*m))
            .collect()
    };
    assert_eq!(allowed(Call::DoStep), [StepComplete]);
    assert_eq!(allowed(Call::Terminate), [StepComplete, StepFailed]);
    assert_eq!(allowed(Call::EnterInitializationMode), [Instantiated]);
    assert_eq!(allowed(Call::SetupExperiment), [Instantiated]);
    assert_eq!(allowed(Call::ExitInitializationMode), [InitializationMode]);
    assert_eq!(
        allowed(Call::Reset),
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error
        ]
    );
    assert_eq!(
        allowed(Call::GetReal),
        [
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error
        ]
    );
    assert_eq!(
        allowed(Call::SetReal),
        [Instantiated, InitializationMode, StepComplete]
    );
    assert!(allowed(Call::CancelStep).is_empty());
    assert!(allowed(Call::SetFMUstate).contains(&Error));
    // The Reference FMUs' MASK_fmi2GetFMUstate includes the error state.
    assert!(allowed(Call::GetFMUstate).contains(&Error));
    for call in [
        Call::DoStep,
        Call::Reset,
        Call::GetReal,
        Call::SetReal,
        Call::GetFMUstate,
    ] {
        assert!(!call.allowed().contains(Fatal), "{call:?}");
    }
}

#[test]
fn resource_locations() {
    let ok = [
        ("file:///tmp/a/resources", "/tmp/a/resources"),
        ("file:/tmp/a/resources/", "/tmp/a/resources/"),
        ("file://localhost/tmp/a", "/tmp/a"),
        ("FILE:///tmp/a%20b/%7Bguid%7D", "/tmp/a b/{guid}"),
    ];
    for (uri, path) in ok {
        assert_eq!(
            resource_directory(uri).unwrap(),
            PathBuf::from(path),
            "{uri}"
        );
    }
    for bad in [
        "",
        "/tmp/a",
        "http://x/y",
        "file:relative",
        "file://host/tmp",
    ] {
        let e = resource_directory(bad).unwrap_err().to_string();
        assert!(e.contains("fmuResourceLocation"), "{bad}: {e}");
    }
    // A '%' that is not an escape is taken literally (masters that do not encode the path).
    for (uri, path) in [
        ("file:///a%2", "/a%2"),
        ("file:///a%zz", "/a%zz"),
        ("file:///a%25b", "/a%b"),
    ] {
        assert_eq!(
            resource_directory(uri).unwrap(),
            PathBuf::from(path),
            "{uri}"
        );
    }
}

#[test]
fn serialized_states_are_checked_byte_by_byte() {
    let c = instantiate("bytes");
    start(&c);
    unsafe {
        assert_eq!(fmi2DoStep(c.0, 0.0, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c.0, &mut st), fmi2Status::fmi2OK);
        let mut size = 0usize;
        assert_eq!(
            fmi2SerializedFMUstateSize(c.0, st, &mut size),
            fmi2Status::fmi2OK
        );
        let mut buf = vec![0 as fmi2Byte; size];
        // Too small a buffer.
        assert_eq!(
            fmi2SerializeFMUstate(c.0, st, buf.as_mut_ptr(), size - 1),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            fmi2SerializeFMUstate(c.0, st, buf.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        let bytes: Vec<u8> = buf.iter().map(|&b| b as u8).collect();
        let guid = describe(&Gearbox::reference()).unwrap().guid;
        // The layout word is the header's bytes 12..20 (magic, version, layout).
        let layout = u64::from_le_bytes(bytes[12..20].try_into().unwrap());
        FmuState::decode(&bytes, &guid, layout).unwrap();
        let e = FmuState::decode(&bytes, &guid, layout ^ 1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("another data layout"), "{e}");
        // Every single-byte change anywhere is caught.
        for i in (0..bytes.len()).step_by(7) {
            let mut b = bytes.clone();
            b[i] ^= 0x01;
            assert!(FmuState::decode(&b, &guid, layout).is_err(), "byte {i}");
        }
        // Another GUID.
        let other = "{00000000-0000-8000-8000-000000000000}";
        assert!(
            FmuState::decode(&bytes, other, layout)
                .unwrap_err()
                .to_string()
                .contains("another model")
        );
        // Deserializing into an existing state object reuses it; freeing sets it to NULL.
        assert_eq!(
            fmi2DeSerializeFMUstate(c.0, buf.as_ptr(), size, &mut st),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(c.0, st), fmi2Status::fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c.0, &mut st), fmi2Status::fmi2OK);
        assert!(st.is_null());
        assert_eq!(fmi2DoStep(c.0, 1e-3, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
    }
}

#[test]
fn instances_on_many_threads() {
    // Raw pointers are plain addresses here; each thread owns its instance.
    let results: Vec<Vec<u64>> = std::thread::scope(|s| {
        (0..4)
            .map(|k| {
                s.spawn(move || {
                    let c = instantiate(&format!("thread-{k}"));
                    start(&c);
                    let mut t = 0.0;
                    for _ in 0..5 {
                        assert_eq!(
                            unsafe { fmi2DoStep(c.0, t, 1e-3, FMI2_TRUE) },
                            fmi2Status::fmi2OK
                        );
                        t += 1e-3;
                    }
                    let vr: Vec<u32> = describe(&Gearbox::reference())
                        .unwrap()
                        .table
                        .variables
                        .iter()
                        .filter(|v| v.var_type == edgt::fmi2::core::variable::VarType::Real)
                        .map(|v| v.value_reference)
                        .collect();
                    let mut y = vec![0.0; vr.len()];
                    assert_eq!(
                        unsafe { fmi2GetReal(c.0, vr.as_ptr(), vr.len(), y.as_mut_ptr()) },
                        fmi2Status::fmi2OK
                    );
                    y.iter().map(|x| x.to_bits()).collect()
                })
            })
            .collect::<Vec<_>>()
            .into_iter()
            .map(|h| h.join().unwrap())
            .collect()
    });
    assert!(results.windows(2).all(|w| w[0] == w[1]));
}

/// FMI 2.0 requires a non-empty instance name: an empty one is refused (NULL component).
#[test]
fn empty_instance_name_is_refused() {
    assert!(instantiate_raw("", FMI2_FALSE).is_null());
}

/// fmi2SetRealInputDerivatives ramps the torques linearly inside the next communication step
/// (FMI 2.0 §4.2.1: derivatives refer to the start of the step) and only in that step: the FMU
/// equals the library's simulator with `set_torque_ramps` for the first step and with constant
/// torques for the next. Wrong orders and variables are refused, the instance goes on.
#[test]
fn input_derivatives_ramp_the_torques_inside_one_step() {
    use edgt::fmi2::gearbox::variables::table;
    use edgt::model::{ModelConfig, OperatingPoint};
    use edgt::solve::integrator::{Settings, Simulator};
    let gb = Gearbox::reference();
    let t = table(&gb).unwrap();
    let vr = |n: &str| t.by_name(n).unwrap().value_reference;
    let c = instantiate("ramps");
    start(&c);
    let op = edgt::fmi2::gearbox::variables::default_operating_point(&gb);
    let (rate_in, rate_load) = (2.0e5, -1.0e6);
    let h = 1e-3;
    let force = vr("mesh_force_differential_external_1");
    let mut value = 0.0;
    unsafe {
        let refs = [vr("input_torque"), vr("load_torque")];
        let order = [1, 1];
        let rates = [rate_in, rate_load];
        assert_eq!(
            fmi2SetRealInputDerivatives(c.0, refs.as_ptr(), 2, order.as_ptr(), rates.as_ptr()),
            fmi2Status::fmi2OK
        );
        // Second order and a non-input are refused; the rates above stay.
        let order2 = [2];
        assert_eq!(
            fmi2SetRealInputDerivatives(c.0, refs.as_ptr(), 1, order2.as_ptr(), rates.as_ptr()),
            fmi2Status::fmi2Error
        );
        assert!(messages("ramps").last().unwrap().contains("order = 2"));
        let other = [vr("rho_inf")];
        assert_eq!(
            fmi2SetRealInputDerivatives(c.0, other.as_ptr(), 1, order.as_ptr(), rates.as_ptr()),
            fmi2Status::fmi2Error
        );
        assert!(messages("ramps").last().unwrap().contains("rho_inf"));
        assert_eq!(fmi2DoStep(c.0, 0.0, h, FMI2_TRUE), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetReal(c.0, &force, 1, &mut value), fmi2Status::fmi2OK);
    }
    // The library: start as the FMU does (static start, restarted through from_state), ramp.
    let config = ModelConfig::of(&gb);
    let first =
        Simulator::new(&gb, &config, Settings::default(), &OperatingPoint { ..op }).unwrap();
    let mut sim = Simulator::from_state(&gb, &config, Settings::default(), first.state()).unwrap();
    sim.set_torque_ramps(op.input_torque, op.load_torque, rate_in, rate_load)
        .unwrap();
    sim.advance(h, |_| {}).unwrap();
    let expected = sim.mesh_forces()[0];
    assert!(
        (value - expected).abs() < 1e-9 * expected.abs(),
        "{value} vs {expected}"
    );
    // The next step has no derivatives: constant torques again (the set values).
    unsafe {
        assert_eq!(fmi2DoStep(c.0, h, h, FMI2_TRUE), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetReal(c.0, &force, 1, &mut value), fmi2Status::fmi2OK);
    }
    sim.set_torques(op.input_torque, op.load_torque).unwrap();
    sim.advance(h, |_| {}).unwrap();
    let expected = sim.mesh_forces()[0];
    assert!(
        (value - expected).abs() < 1e-9 * expected.abs(),
        "{value} vs {expected}"
    );
}

/// Derivatives set in initialization mode apply to the first step (they are not cleared by
/// fmi2ExitInitializationMode).
#[test]
fn input_derivatives_set_before_the_start_apply_to_the_first_step() {
    use edgt::fmi2::gearbox::variables::table;
    use edgt::model::ModelConfig;
    use edgt::solve::integrator::{Settings, Simulator};
    let gb = Gearbox::reference();
    let t = table(&gb).unwrap();
    let vr = |n: &str| t.by_name(n).unwrap().value_reference;
    let c = instantiate("ramps-init");
    let force = vr("mesh_force_differential_external_1");
    let rate = 5.0e5;
    let mut value = 0.0;
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c.0, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c.0), fmi2Status::fmi2OK);
        let (refs, order, rates) = ([vr("input_torque")], [1], [rate]);
        assert_eq!(
            fmi2SetRealInputDerivatives(c.0, refs.as_ptr(), 1, order.as_ptr(), rates.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2ExitInitializationMode(c.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c.0, 0.0, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetReal(c.0, &force, 1, &mut value), fmi2Status::fmi2OK);
    }
    let op = edgt::fmi2::gearbox::variables::default_operating_point(&gb);
    let config = ModelConfig::of(&gb);
    let first = Simulator::new(&gb, &config, Settings::default(), &op).unwrap();
    let mut sim = Simulator::from_state(&gb, &config, Settings::default(), first.state()).unwrap();
    sim.set_torque_ramps(op.input_torque, op.load_torque, rate, 0.0)
        .unwrap();
    sim.advance(1e-3, |_| {}).unwrap();
    let expected = sim.mesh_forces()[0];
    assert!(
        (value - expected).abs() < 1e-9 * expected.abs(),
        "{value} vs {expected}"
    );
}

/// The film outputs are computed when read, not at every step: read after any number of
/// steps they are those of the last step, and a state saved before they were read carries
/// them — a restored instance reads what the uninterrupted one does, bit for bit, in either
/// mesh model.
#[test]
fn film_outputs_read_late_or_after_a_restore_are_the_last_steps() {
    use edgt::fmi2::gearbox::variables::table;
    let gb = Gearbox::reference();
    let t = table(&gb).unwrap();
    let vr = |n: &str| t.by_name(n).unwrap().value_reference;
    let films = [
        vr("bearing_min_film_differential_1"),
        vr("bearing_min_film_encased_2"),
        vr("bearing_friction_power_total"),
    ];
    for mesh_model in [0, 1] {
        let c = instantiate(&format!("films {mesh_model}"));
        let read = |c: &Component| {
            let mut v = [0.0; 3];
            unsafe {
                assert_eq!(
                    fmi2GetReal(c.0, films.as_ptr(), 3, v.as_mut_ptr()),
                    fmi2Status::fmi2OK
                );
            }
            v
        };
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c.0, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(c.0), fmi2Status::fmi2OK);
            let mm = [vr("mesh_model"), vr("speed_mode")];
            assert_eq!(
                fmi2SetInteger(c.0, mm.as_ptr(), 2, [mesh_model, 1].as_ptr()),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2ExitInitializationMode(c.0), fmi2Status::fmi2OK);
            // A load step, so that the films change from step to step.
            let load = [vr("load_torque")];
            let mut value = 0.0;
            assert_eq!(
                fmi2GetReal(c.0, load.as_ptr(), 1, &mut value),
                fmi2Status::fmi2OK
            );
            assert_eq!(
                fmi2SetReal(c.0, load.as_ptr(), 1, [0.9 * value].as_ptr()),
                fmi2Status::fmi2OK
            );
            let mut time = 0.0;
            for _ in 0..3 {
                assert_eq!(fmi2DoStep(c.0, time, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
                time += 1e-3;
            }
            let mut saved: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c.0, &mut saved), fmi2Status::fmi2OK);
            let late = read(&c);
            assert!(late.iter().all(|x| x.is_finite() && *x > 0.0), "{late:?}");
            // Another step moves them; the saved state gives back the earlier ones.
            assert_eq!(fmi2DoStep(c.0, time, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
            let next = read(&c);
            assert_ne!(
                next, late,
                "mesh model {mesh_model}: the films follow the steps"
            );
            assert_eq!(fmi2SetFMUstate(c.0, saved), fmi2Status::fmi2OK);
            let restored = read(&c);
            assert_eq!(
                restored.map(f64::to_bits),
                late.map(f64::to_bits),
                "mesh model {mesh_model}"
            );
            // Stepping on from the restored state reads what the uninterrupted run read.
            assert_eq!(fmi2DoStep(c.0, time, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
            assert_eq!(read(&c).map(f64::to_bits), next.map(f64::to_bits));
            assert_eq!(fmi2FreeFMUstate(c.0, &mut saved), fmi2Status::fmi2OK);
        }
    }
}
