//! The FMU states one instance handed out. A state is handed to the master as an opaque handle:
//! the address of its own allocation, which the registry owns. The registry never reads memory
//! through a handle — it looks the handle up among the states it holds — so a freed, foreign or
//! made-up pointer is recognised without being dereferenced, and nothing here needs `unsafe`.

use super::fmustate::FmuState;
use std::collections::HashMap;

/// An `fmi2FMUstate` as a number; 0 is NULL.
pub type Handle = usize;

/// Why a handle is not one of this instance's FMU states.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RegistryError {
    /// fmi2SetFMUstate and the serializing functions were given NULL.
    #[error("FMUstate is NULL")]
    Null,
    /// The state to read was not handed out by this instance, or is freed.
    #[error(
        "FMUstate is not a live FMU state of this instance (freed, foreign or from another instance)"
    )]
    NotLive { address: Handle },
    /// `*FMUstate` to overwrite is not NULL and not one of this instance's states.
    #[error("*FMUstate is neither NULL nor a live FMU state of this instance")]
    SlotNotLive { address: Handle },
    /// `*FMUstate` to free is not one of this instance's live states.
    #[error("*FMUstate is not a live FMU state of this instance (already freed or foreign)")]
    FreeNotLive { address: Handle },
}

/// The FMU states one instance has handed out; they are dropped with it (FMI 2.0 §2.1.5:
/// fmi2FreeInstance frees everything the instance allocated).
#[derive(Debug, Default)]
pub struct Registry {
    /// Boxed, so that a state's address — its handle — stays put while the map grows.
    live: HashMap<Handle, Box<FmuState>>,
}

impl Registry {
    /// The state behind a handle, if this instance handed it out.
    pub fn borrow(&self, handle: Handle) -> Result<&FmuState, RegistryError> {
        if handle == 0 {
            return Err(RegistryError::Null);
        }
        self.live
            .get(&handle)
            .map(|b| &**b)
            .ok_or(RegistryError::NotLive { address: handle })
    }

    /// Writes a state into `*slot`: a new one if it is NULL, otherwise the registered state it
    /// names is overwritten (FMI 2.0: "*FMUstate points to a previously returned FMUstate").
    pub fn store(&mut self, slot: &mut Handle, state: FmuState) -> Result<(), RegistryError> {
        if *slot == 0 {
            let boxed = Box::new(state);
            let handle = &*boxed as *const FmuState as Handle;
            self.live.insert(handle, boxed);
            *slot = handle;
            return Ok(());
        }
        match self.live.get_mut(slot) {
            Some(existing) => {
                **existing = state;
                Ok(())
            }
            None => Err(RegistryError::SlotNotLive { address: *slot }),
        }
    }

    /// fmi2FreeFMUstate: NULL is ignored; `*slot` becomes NULL.
    pub fn free(&mut self, slot: &mut Handle) -> Result<(), RegistryError> {
        if *slot == 0 {
            return Ok(());
        }
        if self.live.remove(slot).is_none() {
            return Err(RegistryError::FreeNotLive { address: *slot });
        }
        *slot = 0;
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
