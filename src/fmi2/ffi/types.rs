//! The FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h), written by hand.
//!
//! Enumerations that arrive *from* the master (`fmi2Type`, `fmi2StatusKind`) are plain
//! integers with named constants: a Rust `enum` receiving an out-of-range value from C would be
//! undefined behaviour. `fmi2Status` is only produced by the FMU (return values and logger
//! calls), so it is a `#[repr(C)]` enum.

#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_double, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = c_double;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const FMI2_TRUE: fmi2Boolean = 1;
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2Status`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

/// `fmi2Type` as received from the master (`fmi2ModelExchange` = 0, `fmi2CoSimulation` = 1).
pub type fmi2Type = c_int;
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2StatusKind` as received from the master.
pub type fmi2StatusKind = c_int;
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

// The safe instance reads these integers with its own names; they are the same numbers.
const _: () = {
    use crate::fmi2::core::instance::{CO_SIMULATION, status_kind};
    assert!(FMI2_CO_SIMULATION == CO_SIMULATION);
    assert!(FMI2_DO_STEP_STATUS == status_kind::DO_STEP_STATUS);
    assert!(FMI2_PENDING_STATUS == status_kind::PENDING_STATUS);
    assert!(FMI2_LAST_SUCCESSFUL_TIME == status_kind::LAST_SUCCESSFUL_TIME);
    assert!(FMI2_TERMINATED == status_kind::TERMINATED);
};

/// `fmi2CallbackLogger`: C-variadic. Calling a variadic function pointer is stable Rust; the
/// FMU always calls it with the format `"%s"` and one string argument.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// `fmi2CallbackFunctions`. The FMU keeps a copy (the master may free its struct after
/// fmi2Instantiate returns).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2TypesPlatform` returned by fmi2GetTypesPlatform.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version` returned by fmi2GetVersion.
pub const VERSION: &std::ffi::CStr = c"2.0";
