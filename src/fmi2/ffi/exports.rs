//! The 34 exported FMI 2.0 Co-Simulation functions. Each one turns its C arguments into checked
//! Rust values (NULL pointers become an fmi2Error with a message) and makes one guarded call
//! into `core::instance`; `component::guard` does the call-sequence check, `catch_unwind` and
//! the status.
//!
//! # Safety
//! Every function expects the arguments the FMI 2.0 standard defines: `c` NULL or a component
//! returned by fmi2Instantiate and not yet freed, arrays of the stated length, NUL-terminated
//! strings. NULL where a value is required is refused with fmi2Error.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::component::{self, guard};
use super::types::*;
use crate::fmi2::core::instance::{Done, FmiError, Instance, Outcome};
use crate::fmi2::core::state_machine::Call;
use crate::fmi2::core::states::Handle;
use crate::fmi2::resources::Resources;
use std::ffi::CStr;
use std::panic::catch_unwind;

/// An array length no slice can have (more than `isize::MAX` bytes) is refused.
fn check_length<T>(n: usize, what: &str) -> Result<(), FmiError> {
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        Err(FmiError::Rejected(format!(
            "{what} has {n} elements, more than any array can hold"
        )))
    } else {
        Ok(())
    }
}

/// `n` values from the master; NULL is only allowed with n = 0.
///
/// # Safety
/// A non-NULL `p` must point to `n` readable values.
unsafe fn slice_in<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], FmiError> {
    check_length::<T>(n, what)?;
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(FmiError::Rejected(format!(
            "{what} is NULL (with {n} elements)"
        )))
    } else {
        // SAFETY: per the contract.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// `n` values to fill in for the master.
///
/// # Safety
/// A non-NULL `p` must point to `n` writable values.
unsafe fn slice_out<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], FmiError> {
    check_length::<T>(n, what)?;
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(FmiError::Rejected(format!(
            "{what} is NULL (with {n} elements)"
        )))
    } else {
        // SAFETY: per the contract.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// One value to fill in for the master.
///
/// # Safety
/// A non-NULL `p` must be writable.
unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, FmiError> {
    // SAFETY: per the contract.
    unsafe { p.as_mut() }.ok_or_else(|| FmiError::Rejected(format!("{what} is NULL")))
}

/// Runs `f` on the handle in `*slot` (an `fmi2FMUstate` is a handle to the instance) and writes
/// the handle back.
fn with_slot(slot: &mut fmi2FMUstate, f: impl FnOnce(&mut Handle) -> Outcome) -> Outcome {
    let mut handle = *slot as Handle;
    let outcome = f(&mut handle);
    *slot = handle as fmi2FMUstate;
    outcome
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
    catch_unwind(|| TYPES_PLATFORM.as_ptr()).unwrap_or(TYPES_PLATFORM.as_ptr())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> *const fmi2Char {
    catch_unwind(|| VERSION.as_ptr()).unwrap_or(VERSION.as_ptr())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY (all exports): pointers as the FMI 2.0 standard defines them; `guard` checks `c`.
    unsafe {
        guard(c, Call::SetDebugLogging, |i| {
            let names = slice_in(categories, nCategories, "categories")?
                .iter()
                .map(|&p| {
                    if p.is_null() {
                        Err(FmiError::Rejected("a category name is NULL".into()))
                    } else {
                        Ok(CStr::from_ptr(p).to_string_lossy().into_owned())
                    }
                })
                .collect::<Result<Vec<_>, _>>()?;
            i.set_debug_logging(loggingOn != FMI2_FALSE, &names)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    unsafe {
        component::instantiate_guarded(
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            loggingOn != FMI2_FALSE,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(|| unsafe { component::free(c) });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let tolerance = (toleranceDefined != FMI2_FALSE).then_some(tolerance);
    let stop = (stopTimeDefined != FMI2_FALSE).then_some(stopTime);
    unsafe {
        guard(c, Call::SetupExperiment, |i| {
            i.setup_experiment(tolerance, startTime, stop)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::EnterInitializationMode,
            Instance::enter_initialization_mode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard(
            c,
            Call::ExitInitializationMode,
            Instance::exit_initialization_mode,
        )
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { guard(c, Call::Terminate, Instance::terminate) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { guard(c, Call::Reset, Instance::reset) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetReal, |i| {
            i.get_real(slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetInteger, |i| {
            i.get_integer(slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetBoolean, |i| {
            slice_out(value, nvr, "value")?;
            i.no_variables_of("Boolean", slice_in(vr, nvr, "vr")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetString, |i| {
            slice_out(value, nvr, "value")?;
            i.no_variables_of("String", slice_in(vr, nvr, "vr")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SetReal, |i| {
            i.set_real(slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SetInteger, |i| {
            i.set_integer(slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SetBoolean, |i| {
            slice_in(value, nvr, "value")?;
            i.no_variables_of("Boolean", slice_in(vr, nvr, "vr")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SetString, |i| {
            slice_in(value, nvr, "value")?;
            i.no_variables_of("String", slice_in(vr, nvr, "vr")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetFMUstate, |i| {
            with_slot(out(FMUstate, "FMUstate")?, |h| i.get_fmu_state(h))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        guard(c, Call::SetFMUstate, |i| {
            i.set_fmu_state(FMUstate as Handle)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard(c, Call::FreeFMUstate, |i| match FMUstate.as_mut() {
            None => Ok(Done::Ok),
            Some(slot) => with_slot(slot, |h| i.free_fmu_state(h)),
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SerializedFMUstateSize, |i| {
            i.serialized_size(FMUstate as Handle, out(size, "size")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SerializeFMUstate, |i| {
            let buffer = slice_out(serializedState as *mut u8, size, "serializedState")?;
            i.serialize(FMUstate as Handle, buffer)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard(c, Call::DeSerializeFMUstate, |i| {
            let bytes = slice_in(serializedState as *const u8, size, "serializedState")?;
            // *FMUstate may be uninitialised here: it is written, never read.
            let slot = out(FMUstate, "FMUstate")?;
            let mut handle = 0;
            let outcome = i.deserialize(bytes, &mut handle);
            if handle != 0 {
                *slot = handle as fmi2FMUstate;
            }
            outcome
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetDirectionalDerivative, |i| {
            i.unsupported(
                Call::GetDirectionalDerivative,
                "providesDirectionalDerivative = false",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(c, Call::SetRealInputDerivatives, |i| {
            i.set_real_input_derivatives(
                slice_in(vr, nvr, "vr")?,
                slice_in(order, nvr, "order")?,
                slice_in(value, nvr, "value")?,
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetRealOutputDerivatives, |i| {
            i.unsupported(
                Call::GetRealOutputDerivatives,
                "maxOutputDerivativeOrder = 0",
            )
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(c, Call::DoStep, |i| {
            i.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // The mask of fmi2CancelStep is empty: `guard` refuses it in every state.
    unsafe { guard(c, Call::CancelStep, |_| Ok(Done::Ok)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetStatus, |i| {
            out(value, "value")?;
            i.get_status(s)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetRealStatus, |i| {
            i.get_real_status(s, out(value, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetIntegerStatus, |i| {
            out(value, "value")?;
            i.get_integer_status(s)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetBooleanStatus, |i| {
            let value = out(value, "value")?;
            let mut terminated = false;
            let outcome = i.get_boolean_status(s, &mut terminated);
            if outcome == Ok(Done::Ok) {
                *value = if terminated { FMI2_TRUE } else { FMI2_FALSE };
            }
            outcome
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guard(c, Call::GetStringStatus, |i| {
            out(value, "value")?;
            i.get_string_status(s)
        })
    }
}

/// The names of the 34 FMI 2.0 Co-Simulation functions this library exports (a test checks
/// the library's dynamic symbols against it).
#[doc(hidden)]
pub const EXPORTED: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Not an FMI function: the GUID this binary computes for a resource file (`gearbox.toml` or
/// `partner.toml`, by name, as the FMU's resources choose their model). The packager calls it
/// on the library it is about to ship, so that an FMU never pairs a description with a binary
/// built from other sources. Writes the NUL-terminated GUID into `out` (`len` bytes) and
/// returns its length, or −1 for a NULL argument, an invalid file or too small a buffer.
///
/// # Safety
/// `name` and `text` must be NUL-terminated strings and `out` point to `len` writable bytes
/// (or be NULL).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn edgt_resource_guid(
    name: *const std::ffi::c_char,
    text: *const std::ffi::c_char,
    out: *mut std::ffi::c_char,
    len: usize,
) -> i32 {
    catch_unwind(|| {
        if name.is_null() || text.is_null() || out.is_null() {
            return -1;
        }
        // SAFETY: per the contract.
        let (name, text) = unsafe {
            (
                std::ffi::CStr::from_ptr(name).to_string_lossy(),
                std::ffi::CStr::from_ptr(text).to_string_lossy(),
            )
        };
        let Ok(guid) = Resources::from_file(&name, &text).and_then(|r| r.guid()) else {
            return -1;
        };
        let bytes = guid.as_bytes();
        if bytes.len() + 1 > len {
            return -1;
        }
        // SAFETY: `out` has `len` bytes, checked above.
        unsafe {
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), out as *mut u8, bytes.len());
            *out.add(bytes.len()) = 0;
        }
        bytes.len() as i32
    })
    .unwrap_or(-1)
}
