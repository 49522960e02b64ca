//! In-process harness: the exported functions called through the rlib (no dlopen), with
//! `fmi-sys`'s C logger shim as the host logger (it formats the variadic call and forwards to
//! the `log` crate, captured here).
#![allow(dead_code)]

use edgt::fmi2::exports::*;
use edgt::fmi2::gearbox::description::describe;
use edgt::fmi2::types::*;
use edgt::model::Gearbox;
use edgt::model::params::REFERENCE_TOML;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use crate::capture;
pub use crate::capture::messages;

pub fn callbacks() -> fmi2CallbackFunctions {
    capture::install();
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

/// A resources/ directory holding the reference gearbox file.
pub fn resources() -> &'static Path {
    static D: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    D.get_or_init(|| {
        let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmu_in_process/resources");
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("gearbox.toml"), REFERENCE_TOML).unwrap();
        d
    })
}

pub struct Component(pub fmi2Component);

impl Drop for Component {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}

/// fmi2Instantiate of the reference gearbox; NULL when refused.
pub fn instantiate_raw(name: &str, logging_on: fmi2Boolean) -> fmi2Component {
    let cb = callbacks();
    let name = CString::new(name).unwrap();
    let guid = CString::new(describe(&Gearbox::reference()).unwrap().guid).unwrap();
    let uri = CString::new(format!("file://{}", resources().display())).unwrap();
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            FMI2_FALSE,
            logging_on,
        )
    }
}

pub fn instantiate(name: &str) -> Component {
    let c = instantiate_raw(name, FMI2_TRUE);
    assert!(!c.is_null());
    Component(c)
}

pub fn start(c: &Component) {
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c.0, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c.0), fmi2Status::fmi2OK);
    }
}
