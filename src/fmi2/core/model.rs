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
    /// The step could not be completed: the outputs hold the last good internal step, which
    /// ended at `last_good` (`None`: at the start of the step, the time reported before it).
    Diverged { why: String, last_good: Option<f64> },
    /// The model failed half-way; the instance cannot go on.
    Failed(String),
}

impl SlaveError {
    /// A step that diverged after its last good internal step ended at `last_good`.
    pub fn diverged(last_good: f64, why: String) -> SlaveError {
        SlaveError::Diverged {
            why,
            last_good: Some(last_good),
        }
    }

    /// A fixed parameter set after fmi2ExitInitializationMode (`state`: the instance state).
    pub fn fixed_parameter(name: &str, vr: u32, state: &str) -> SlaveError {
        SlaveError::Rejected(format!(
            "{name} (value reference {vr}) is a fixed parameter: it can only be set before \
             fmi2ExitInitializationMode (the instance is in state {state}); the value was not applied"
        ))
    }
}

/// A model side: its identity, its variables and what it does with values and time. What
/// every FMU does alike — the experiment's times, the communication-point and stopTime
/// checks, the checks of a batch of values against the variable table, the last successful
/// time, fmi2Reset (back to the state taken at instantiation) and the FMU-state envelope — is
/// the instance's (`core::instance`); value references arrive here already checked.
pub trait Model: Send {
    /// The GUID of the rendered model description.
    fn guid(&self) -> &str;
    /// The variable table, by value reference (for the instance's checks and messages).
    fn variables(&self) -> &dyn VariableTable;
    /// The model's time: the start time before the first step, then the end of the last one.
    fn time(&self) -> f64;
    /// Reads values of variables the instance has checked (outputs computed first if needed).
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), SlaveError>;
    /// Applies values the instance has checked (type, causality, variability, range);
    /// `before_run`: before fmi2ExitInitializationMode.
    fn set(&mut self, vrs: &[u32], values: &[f64], before_run: bool) -> Result<(), SlaveError>;
    /// fmi2SetRealInputDerivatives; a model that does not interpolate its inputs refuses them.
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        _orders: &[i32],
        _values: &[f64],
    ) -> Result<(), SlaveError> {
        match vrs.first() {
            None => Ok(()),
            Some(_) => Err(SlaveError::Rejected(
                "this model does not interpolate inputs (canInterpolateInputs = false)".into(),
            )),
        }
    }
    /// fmi2ExitInitializationMode: the run starts at `start_time` (fmi2SetupExperiment's).
    fn start(&mut self, start_time: f64) -> Result<(), SlaveError>;
    /// One communication step from the master's time `t` (checked against `time()` within
    /// tolerance); Ok(Some(text)): done with a warning.
    fn step(&mut self, t: f64, h: f64) -> Result<Option<String>, SlaveError>;
    /// Everything of the model an FMU state must hold, encoded.
    fn snapshot(&self) -> Vec<u8>;
    /// Restores a snapshot (checked first: nothing changes if it does not fit).
    fn restore(&mut self, bytes: &[u8]) -> Result<(), SlaveError>;
    /// A word that changes with the encoding of the snapshot (a serialized state of another
    /// build's layout is refused by name, not misread).
    fn layout(&self) -> u64;
}

/// A variable table seen without the model's role column: what the instance checks a batch
/// against and names in its messages.
pub trait VariableTable {
    /// The name of the variable with this value reference.
    fn name_of(&self, vr: u32) -> Option<&str>;
    /// Every value reference exists with type `ty` (fmi2Get*).
    fn check_readable(&self, vrs: &[u32], ty: VarType) -> Result<(), SlaveError>;
    /// Every value may be set now and lies in its variable's range (fmi2Set*); `before_run`:
    /// before fmi2ExitInitializationMode, `state`: the instance state, for messages.
    fn check_settable(
        &self,
        vrs: &[u32],
        values: &[f64],
        ty: VarType,
        before_run: bool,
        state: &str,
    ) -> Result<(), SlaveError>;
}

impl<R> VariableTable for Vec<Variable<R>> {
    fn name_of(&self, vr: u32) -> Option<&str> {
        self.get(vr as usize).map(|v| v.name.as_str())
    }

    fn check_readable(&self, vrs: &[u32], ty: VarType) -> Result<(), SlaveError> {
        for &vr in vrs {
            variable_of(self, vr, ty)?;
        }
        Ok(())
    }

    fn check_settable(
        &self,
        vrs: &[u32],
        values: &[f64],
        ty: VarType,
        before_run: bool,
        state: &str,
    ) -> Result<(), SlaveError> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = variable_of(self, vr, ty)?;
            settable(v, vr, before_run, state)?;
            v.check(value)
                .map_err(|e| SlaveError::Rejected(e.to_string()))?;
        }
        Ok(())
    }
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

/// Whether variable `v` (value reference `vr`) may be set now (FMI 2.0 §4.2.4): never an output
/// or a calculated parameter; a fixed parameter only before fmi2ExitInitializationMode
/// (`before_run`; `state` names the instance state for the message). The range is checked apart.
fn settable<R>(v: &Variable<R>, vr: u32, before_run: bool, state: &str) -> Result<(), SlaveError> {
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
