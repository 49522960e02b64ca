//! The `fmi2Component` pointer: a boxed `Instance`. Everything that turns the master's pointer
//! back into the instance — and every panic into fmi2Fatal — is here; what the instance does is
//! safe code in `core::instance`. The live components of the process are kept by address, so a
//! freed, foreign or made-up pointer is refused before it is dereferenced.

use super::logger::MasterLogger;
use super::types::*;
use crate::fmi2::core::instance::{FmiError, Instance, Instantiation, Outcome};
use crate::fmi2::core::state_machine::Call;
use std::collections::HashSet;
use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Mutex, MutexGuard};

/// What an `fmi2Component` points to.
struct Component {
    instance: Instance,
}

/// The addresses of the components this library handed out and has not freed.
static LIVE: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

/// The live set (a panic elsewhere while it was held does not make it unusable).
fn live() -> MutexGuard<'static, Option<HashSet<usize>>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn is_live(c: fmi2Component) -> bool {
    live().as_ref().is_some_and(|s| s.contains(&(c as usize)))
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
    // A pointer that is not a live component is refused unread (without a valid instance
    // there is no logger to report to).
    if c.is_null() || !is_live(c) {
        return fmi2Status::fmi2Error;
    }
    let ptr = c as *mut Component;
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `ptr` is a live component (checked above, and only `free` ends one); the
        // master calls one instance from one thread at a time.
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

/// fmi2FreeInstance: a pointer that is not a live component is ignored.
///
/// # Safety
/// As `guard`.
pub unsafe fn free(c: fmi2Component) {
    let was_live = {
        let mut live = live();
        let removed = live.as_mut().is_some_and(|s| s.remove(&(c as usize)));
        // The set's memory goes with the last instance: nothing of it is left when the master
        // unloads the library.
        if live.as_ref().is_some_and(HashSet::is_empty) {
            *live = None;
        }
        removed
    };
    if was_live {
        // SAFETY: it was live, so it came from `Box::into_raw` in `instantiate_guarded`; it is
        // no longer registered, so ownership returns to Rust exactly once.
        drop(unsafe { Box::from_raw(c as *mut Component) });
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
        Ok(Some(instance)) => {
            let c = Box::into_raw(Box::new(Component { instance })) as fmi2Component;
            live().get_or_insert_with(HashSet::new).insert(c as usize);
            c
        }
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
