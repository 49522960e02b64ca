//! What a model side gives the FMI layer. The instance (state machine, logging, FMU states)
//! and the 34 C functions are shared; the model behind them is the gearbox
//! (`gearbox::simulation::Slave`) or one of the propulsion partners (`partner::PartnerSlave`),
//! chosen by `fmi2::resources`. Nothing here knows C.

#![forbid(unsafe_code)]

use super::variable::{Causality, VarType, Variability, Variable};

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

/// The layout word of a snapshot type: the first 8 bytes of SHA-256 over the FMU-state format
/// version and the type's declared schema (every field's name and type, recursively, as the
/// `Schema` derive gives it). A comment or a code change leaves it; a changed field changes it,
/// so a state of another build's layout is refused by name, not misread.
pub fn layout_of<T: postcard_schema::Schema>() -> u64 {
    use sha2::{Digest, Sha256};
    let mut h = Sha256::new();
    h.update(super::fmustate::FORMAT_VERSION.to_le_bytes());
    h.update(format!("{:?}", T::SCHEMA).as_bytes());
    u64::from_le_bytes(h.finalize()[..8].try_into().expect("8 bytes"))
}

/// The FMI-generic checks of fmi2DoStep's arguments against the model's time `now` and the
/// experiment's `stop` time (FMI 2.0 §4.2.2: currentCommunicationPoint is the FMU's time):
/// finite t and h > 0; a mismatch within round-off (a few ulps of t, a tiny fraction of h: a
/// master that adds up its steps) passes silently, up to a tenth of a step it passes with a
/// warning (the returned text; the step then runs from the master's t), beyond it, or ending
/// past stopTime by more than round-off, the step is refused. Nothing changes in either case.
pub fn check_communication_point(
    t: f64,
    h: f64,
    now: f64,
    stop: Option<f64>,
) -> Result<Option<String>, SlaveError> {
    use crate::numbers::number;
    if !t.is_finite() {
        return Err(SlaveError::Rejected(format!(
            "currentCommunicationPoint = {} is outside the allowed range: a finite time [s]",
            number(t)
        )));
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(SlaveError::Rejected(format!(
            "communicationStepSize = {} is outside the allowed range: finite and > 0 [s]",
            number(h)
        )));
    }
    let round_off = 64.0 * f64::EPSILON * t.abs().max(now.abs()) + 1e-9 * h;
    let tolerance = 0.1 * h + round_off;
    let mismatch = t - now;
    if mismatch.abs() > tolerance {
        return Err(SlaveError::Rejected(format!(
            "currentCommunicationPoint = {} s is outside the allowed range: the FMU's time {} s \
             (within {} s); the step was not taken",
            number(t),
            number(now),
            number(tolerance)
        )));
    }
    // The end of the step may pass stopTime by round-off only.
    if let Some(stop) = stop
        && t + h > stop + round_off
    {
        return Err(SlaveError::Rejected(format!(
            "the step to t = {} s goes beyond stopTime = {} s (fmi2SetupExperiment); the step was \
             not taken",
            number(t + h),
            number(stop)
        )));
    }
    Ok((mismatch.abs() > round_off).then(|| {
        format!(
            "currentCommunicationPoint = {} s differs from the FMU's time {} s by {} s, more than \
             round-off: the step was taken from the master's time",
            number(t),
            number(now),
            number(mismatch)
        )
    }))
}

/// fmi2SetupExperiment's times: a finite start, a stop (when defined) finite and not before it.
pub fn check_experiment(start: f64, stop: Option<f64>) -> Result<(), SlaveError> {
    use crate::numbers::number;
    if !start.is_finite() {
        return Err(SlaveError::Rejected(format!(
            "startTime = {} is outside the allowed range: a finite time [s]",
            number(start)
        )));
    }
    if let Some(stop) = stop
        && !(stop.is_finite() && stop >= start)
    {
        return Err(SlaveError::Rejected(format!(
            "stopTime = {} is outside the allowed range: finite and >= startTime = {}",
            number(stop),
            number(start)
        )));
    }
    Ok(())
}

/// The variable with value reference `vr` of a table, if it has type `ty`; the message names it
/// and the functions that take it.
pub fn variable_of<R>(
    variables: &[Variable<R>],
    vr: u32,
    ty: VarType,
) -> Result<&Variable<R>, SlaveError> {
    let v = variables.get(vr as usize).ok_or_else(|| {
        SlaveError::Rejected(format!(
            "unknown value reference {vr}: this model has value references 0 to {}",
            variables.len().saturating_sub(1)
        ))
    })?;
    if v.var_type != ty {
        let (article, is) = match v.var_type {
            VarType::Real => ("a", "Real"),
            VarType::Integer => ("an", "Integer"),
        };
        return Err(SlaveError::Rejected(format!(
            "{} (value reference {vr}) is {article} {is} variable: use fmi2Get{is}/fmi2Set{is}",
            v.name
        )));
    }
    Ok(v)
}

/// Checks a batch of values before any is applied: each variable exists with type `ty`, may be
/// set now (`check_settable`) and takes the value (its range).
pub fn check_values<R>(
    variables: &[Variable<R>],
    vrs: &[u32],
    values: &[f64],
    ty: VarType,
    before_run: bool,
    state: &str,
) -> Result<(), SlaveError> {
    for (&vr, &value) in vrs.iter().zip(values) {
        let v = variable_of(variables, vr, ty)?;
        check_settable(v, vr, before_run, state)?;
        v.check(value)
            .map_err(|e| SlaveError::Rejected(e.to_string()))?;
    }
    Ok(())
}

/// Whether variable `v` (value reference `vr`) may be set now (FMI 2.0 §4.2.4): never an output
/// or a calculated parameter; a fixed parameter only before fmi2ExitInitializationMode
/// (`before_run`; `state` names the instance state for the message). The range is checked apart.
pub fn check_settable<R>(
    v: &Variable<R>,
    vr: u32,
    before_run: bool,
    state: &str,
) -> Result<(), SlaveError> {
    match v.causality {
        Causality::Output => Err(SlaveError::Rejected(format!(
            "{} (value reference {vr}) is an output and cannot be set",
            v.name
        ))),
        Causality::CalculatedParameter => Err(SlaveError::Rejected(format!(
            "{} (value reference {vr}) is a calculated parameter (a constant of the model's parameter \
             file) and cannot be set",
            v.name
        ))),
        _ if !before_run && v.variability == Variability::Fixed => {
            Err(SlaveError::fixed_parameter(&v.name, vr, state))
        }
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::layout_of;

    #[derive(postcard_schema::Schema)]
    #[allow(dead_code)]
    struct A {
        x: f64,
        v: Vec<f64>,
    }

    #[derive(postcard_schema::Schema)]
    #[allow(dead_code)]
    struct B {
        x: f64,
        v: Vec<f64>,
        extra: Option<bool>,
    }

    /// The layout word follows the declared fields, not the source text.
    #[test]
    fn the_layout_word_is_the_declared_schema() {
        assert_eq!(layout_of::<A>(), layout_of::<A>());
        assert_ne!(layout_of::<A>(), layout_of::<B>());
    }
}
