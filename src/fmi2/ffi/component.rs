//! The `fmi2Component` pointer: a boxed `Instance` with a marker. Everything that turns the
//! master's pointer back into the instance — and every panic into fmi2Fatal — is here; what the
//! instance does is safe code in `core::instance`.

use super::logger::MasterLogger;
use super::types::*;
use crate::fmi2::core::instance::{FmiError, Instance, Instantiation, Outcome};
use crate::fmi2::core::state_machine::Call;
use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Marks a live component (cleared on free), to catch some stale or foreign pointers.
const COMPONENT_MAGIC: u64 = 0x4544_4754_494e_5354; // "EDGTINST"

/// What an `fmi2Component` points to.
struct Component {
    magic: u64,
    instance: Instance,
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        format!("internal error (panic): {s}")
    } else if let Some(s) = payload.downcast_ref::<String>() {
        format!("internal error (panic): {s}")
    } else {
        "internal error (panic)".into()
    }
}

/// Runs one call on an instance: pointer check, call-sequence check, the body, and the
/// conclusion, all behind `catch_unwind` (a panic becomes fmi2Fatal and is logged; it never
/// unwinds into the master).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `instantiate_guarded` that has not been freed.
#[doc(hidden)] // public for the in-process tests; the exports are its callers
pub unsafe fn guard(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    let ptr = c as *mut Component;
    // SAFETY: per the contract above `ptr` points to a live Component; the marker catches some
    // stale pointers (without a valid instance there is no logger to report to).
    if unsafe { (*ptr).magic } != COMPONENT_MAGIC {
        return fmi2Status::fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as above; the master calls one instance from one thread at a time.
        let inst = unsafe { &mut (*ptr).instance };
        inst.begin(call)?;
        body(inst)
    }));
    let outcome = match result {
        Ok(o) => o,
        Err(payload) => Err(FmiError::Fatal(panic_text(payload.as_ref()))),
    };
    catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as above; the body's borrow has ended.
        let inst = unsafe { &mut (*ptr).instance };
        inst.conclude(call, outcome).into()
    }))
    .unwrap_or(fmi2Status::fmi2Fatal)
}

/// fmi2FreeInstance.
///
/// # Safety
/// As `guard`.
pub unsafe fn free(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let ptr = c as *mut Component;
    // SAFETY: as `guard`; ownership returns to Rust exactly once (the marker is cleared).
    unsafe {
        if (*ptr).magic != COMPONENT_MAGIC {
            return;
        }
        (*ptr).magic = 0;
        drop(Box::from_raw(ptr));
    }
}

/// The text of a C string argument, `None` for NULL.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string (what FMI 2.0 asks of the master).
pub(super) unsafe fn c_text(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: per this function's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// fmi2Instantiate behind `catch_unwind`: NULL (after logging why) unless everything fits.
///
/// # Safety
/// The pointers must be NULL or valid as the FMI 2.0 standard defines them.
pub unsafe fn instantiate_guarded(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: checked non-NULL; the struct is copied, the master may free its own.
    let callbacks = unsafe { *functions };
    if callbacks.logger.is_none() {
        return std::ptr::null_mut();
    }
    // SAFETY (the c_text calls): the master's strings are NULL or NUL-terminated, which this
    // function's contract passes on.
    let given = unsafe {
        Instantiation {
            instance_name: c_text(instance_name),
            fmu_type,
            guid: c_text(fmu_guid),
            resource_location: c_text(resource_location),
            logging_on,
        }
    };
    let name = given.instance_name.clone().unwrap_or_default();
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        Instance::instantiate(
            given,
            Box::new(MasterLogger(callbacks)),
            crate::fmi2::resources::load_model,
        )
    }));
    match outcome {
        Ok(Some(instance)) => Box::into_raw(Box::new(Component {
            magic: COMPONENT_MAGIC,
            instance,
        })) as fmi2Component,
        Ok(None) => std::ptr::null_mut(),
        Err(panic) => {
            let text = format!(
                "fmi2Instantiate: internal error ({}); no instance was created",
                panic_text(&*panic)
            );
            let _ = catch_unwind(|| {
                Instance::report_to(&MasterLogger(callbacks), &name, &text);
            });
            std::ptr::null_mut()
        }
    }
}
