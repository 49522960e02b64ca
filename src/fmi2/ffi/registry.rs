//! The FMU states one instance handed out, as C pointers: the only place an `fmi2FMUstate` is
//! created, dereferenced or freed.

use super::types::fmi2FMUstate;
use crate::fmi2::fmustate::FmuState;

/// Why a pointer is not one of this instance's FMU states.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RegistryError {
    /// fmi2SetFMUstate and the serializing functions were given NULL.
    #[error("FMUstate is NULL")]
    Null,
    /// The state pointer given to read was not handed out by this instance, or is freed.
    #[error(
        "FMUstate is not a live FMU state of this instance (freed, foreign or from another instance)"
    )]
    NotLive { address: usize },
    /// `*FMUstate` to overwrite is not NULL and not one of this instance's states.
    #[error("*FMUstate is neither NULL nor a live FMU state of this instance")]
    SlotNotLive { address: usize },
    /// `*FMUstate` to free is not one of this instance's live states.
    #[error("*FMUstate is not a live FMU state of this instance (already freed or foreign)")]
    FreeNotLive { address: usize },
}

/// The FMU states one instance has handed out: it owns them, recognises its own pointers
/// without reading memory it does not own, and frees what is left with the instance (FMI 2.0
/// §2.1.5: fmi2FreeInstance frees everything the instance allocated).
#[derive(Debug, Default)]
pub struct Registry {
    live: std::collections::HashSet<usize>,
}

impl Registry {
    /// The state behind a pointer, if this instance handed it out.
    pub(crate) fn borrow(&self, ptr: fmi2FMUstate) -> Result<&FmuState, RegistryError> {
        if ptr.is_null() {
            return Err(RegistryError::Null);
        }
        if !self.live.contains(&(ptr as usize)) {
            return Err(RegistryError::NotLive {
                address: ptr as usize,
            });
        }
        // SAFETY: the pointer came from `Box::into_raw` in `store` and is still registered, so
        // it points to a live `FmuState` that this registry owns.
        Ok(unsafe { &*(ptr as *const FmuState) })
    }

    /// Writes a state into `*slot`: a new allocation if it is NULL, otherwise the registered
    /// state it points to is overwritten (FMI 2.0: "*FMUstate points to a previously returned
    /// FMUstate").
    pub(crate) fn store(
        &mut self,
        slot: &mut fmi2FMUstate,
        state: FmuState,
    ) -> Result<(), RegistryError> {
        if slot.is_null() {
            let ptr = Box::into_raw(Box::new(state));
            self.live.insert(ptr as usize);
            *slot = ptr as fmi2FMUstate;
            return Ok(());
        }
        if !self.live.contains(&(*slot as usize)) {
            return Err(RegistryError::SlotNotLive {
                address: *slot as usize,
            });
        }
        // SAFETY: registered, see `borrow`; this registry holds the only ownership.
        unsafe { *(*slot as *mut FmuState) = state };
        Ok(())
    }

    /// fmi2FreeFMUstate: NULL is ignored; `*slot` becomes NULL.
    pub(crate) fn free(&mut self, slot: &mut fmi2FMUstate) -> Result<(), RegistryError> {
        if slot.is_null() {
            return Ok(());
        }
        if !self.live.remove(&(*slot as usize)) {
            return Err(RegistryError::FreeNotLive {
                address: *slot as usize,
            });
        }
        // SAFETY: it was registered, so it came from `Box::into_raw`; it is unregistered now,
        // so ownership returns to Rust exactly once.
        unsafe { drop(Box::from_raw(*slot as *mut FmuState)) };
        *slot = std::ptr::null_mut();
        Ok(())
    }

    /// Number of live states.
    pub fn len(&self) -> usize {
        self.live.len()
    }

    pub fn is_empty(&self) -> bool {
        self.live.is_empty()
    }
}

impl Drop for Registry {
    fn drop(&mut self) {
        for ptr in self.live.drain() {
            // SAFETY: every registered pointer came from `Box::into_raw` and is dropped once.
            unsafe { drop(Box::from_raw(ptr as *mut FmuState)) };
        }
    }
}
