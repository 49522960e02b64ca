//! What a model side gives the FMI layer. The instance (state machine, logging, FMU states)
//! and the 34 C functions are shared; the model behind them is the gearbox
//! (`simulation::Slave`) or one of the propulsion partners (`partner::PartnerSlave`), chosen by
//! the parameter file in the FMU's resources. Nothing here knows C.

#![forbid(unsafe_code)]

use super::variables::VarType;

/// Why a value or a step was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum SlaveError {
    /// The request was refused; nothing changed.
    Rejected(String),
    /// The step could not be completed: the outputs hold the last good internal step.
    Diverged(String),
    /// The model failed half-way; the instance cannot go on.
    Failed(String),
}

impl SlaveError {
    /// A fixed parameter set after fmi2ExitInitializationMode (`state`: the instance state).
    pub fn fixed_parameter(name: &str, vr: u32, state: &str) -> SlaveError {
        SlaveError::Rejected(format!(
            "{name} (value reference {vr}) is a fixed parameter: it can only be set before \
             fmi2ExitInitializationMode (the instance is in state {state}); the value was not applied"
        ))
    }
}

pub trait Model: Send {
    /// The GUID of the rendered model description.
    fn guid(&self) -> &str;
    /// The name of the variable with this value reference (for messages).
    fn variable_name(&self, vr: u32) -> Option<&str>;
    fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), SlaveError>;
    /// fmi2ExitInitializationMode.
    fn start(&mut self) -> Result<(), SlaveError>;
    /// fmi2Reset: start values and start time.
    fn reset(&mut self);
    fn last_successful_time(&self) -> f64;
    fn get(&mut self, vrs: &[u32], out: &mut [f64], ty: VarType) -> Result<(), SlaveError>;
    /// Checks and applies a batch (nothing is applied if one value is refused); `before_run`:
    /// fixed parameters may still be set; `state`: the instance state, for messages.
    fn set(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        ty: VarType,
        before_run: bool,
        state: &str,
    ) -> Result<(), SlaveError>;
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), SlaveError>;
    /// One communication step; Ok(Some(text)): done with a warning.
    fn do_step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError>;
    /// Everything an FMU state must hold, encoded.
    fn snapshot(&self) -> Vec<u8>;
    /// Restores a snapshot (checked first: nothing changes if it does not fit).
    fn restore(&mut self, bytes: &[u8]) -> Result<(), SlaveError>;
    /// A word that changes with the encoding of the snapshot (a serialized state of another
    /// build's layout is refused by name, not misread).
    fn layout(&self) -> u64;
}

/// First 8 bytes of SHA-256 over the given sources: a layout word.
pub fn layout_of(sources: &[&str]) -> u64 {
    use sha2::{Digest, Sha256};
    let mut h = Sha256::new();
    for s in sources {
        h.update(s.as_bytes());
    }
    u64::from_le_bytes(h.finalize()[..8].try_into().expect("8 bytes"))
}
