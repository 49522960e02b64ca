//! The FMU states one instance handed out. A state reaches the master as an opaque handle, a
//! number drawn once per process and never again: the registry looks it up among the states it
//! holds and never reads memory through it, so a freed, foreign (another instance's) or made-up
//! pointer is refused, even when a new state has since been made, and nothing here needs
//! `unsafe`.

use super::fmustate::FmuState;
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The next handle, for every instance of the process (a handle names one state only).
static NEXT_HANDLE: AtomicUsize = AtomicUsize::new(1);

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
    live: HashMap<Handle, FmuState>,
}

impl Registry {
    /// The state behind a handle, if this instance handed it out.
    pub fn borrow(&self, handle: Handle) -> Result<&FmuState, RegistryError> {
        if handle == 0 {
            return Err(RegistryError::Null);
        }
        self.live
            .get(&handle)
            .ok_or(RegistryError::NotLive { address: handle })
    }

    /// Writes a state into `*slot`: a new one if it is NULL, otherwise the registered state it
    /// names is overwritten (FMI 2.0: "*FMUstate points to a previously returned FMUstate").
    pub fn store(&mut self, slot: &mut Handle, state: FmuState) -> Result<(), RegistryError> {
        if *slot == 0 {
            let handle = NEXT_HANDLE.fetch_add(1, Ordering::Relaxed);
            self.live.insert(handle, state);
            *slot = handle;
            return Ok(());
        }
        match self.live.get_mut(slot) {
            Some(existing) => {
                *existing = state;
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::core::state_machine::Mode;

    fn state() -> FmuState {
        FmuState::new(
            "{guid}",
            1,
            Mode::StepComplete,
            Default::default(),
            vec![1, 2, 3],
        )
    }

    /// A freed handle stays refused after new states are made, and one instance does not
    /// accept another's.
    #[test]
    fn handles_are_never_reused() {
        let (mut a, mut b) = (Registry::default(), Registry::default());
        let mut first = 0;
        a.store(&mut first, state()).unwrap();
        let freed = first;
        a.free(&mut first).unwrap();
        assert_eq!(first, 0);
        let mut second = 0;
        a.store(&mut second, state()).unwrap();
        assert_ne!(second, freed);
        assert_eq!(
            a.borrow(freed).unwrap_err(),
            RegistryError::NotLive { address: freed }
        );
        let mut theirs = 0;
        b.store(&mut theirs, state()).unwrap();
        assert!(a.borrow(theirs).is_err());
        assert_eq!(a.borrow(0).unwrap_err(), RegistryError::Null);
        let mut stale = freed;
        assert!(a.free(&mut stale).is_err());
        assert!(a.store(&mut stale, state()).is_err());
    }
}
