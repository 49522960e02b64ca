//! The FMI 2.0 Co-Simulation state machine as data: the states, the calls, and for each call
//! the mask of states it is allowed in (checked once, in `Instance::begin`).

#![forbid(unsafe_code)]

/// The FMI 2.0 Co-Simulation states this FMU can be in (no stepInProgress/stepCanceled: it
/// never returns fmi2Pending).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl Mode {
    pub const ALL: [Mode; 7] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepComplete,
        Mode::StepFailed,
        Mode::Terminated,
        Mode::Error,
        Mode::Fatal,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "instantiated",
            Mode::InitializationMode => "initializationMode",
            Mode::StepComplete => "stepComplete",
            Mode::StepFailed => "stepFailed",
            Mode::Terminated => "terminated",
            Mode::Error => "error",
            Mode::Fatal => "fatal",
        }
    }

    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// A set of states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mask(u8);

impl Mask {
    const fn of(modes: &[Mode]) -> Mask {
        let mut bits = 0;
        let mut i = 0;
        while i < modes.len() {
            bits |= modes[i].bit();
            i += 1;
        }
        Mask(bits)
    }

    pub fn contains(self, m: Mode) -> bool {
        self.0 & m.bit() != 0
    }

    pub(crate) fn names(self) -> String {
        let v: Vec<&str> = Mode::ALL
            .iter()
            .filter(|m| self.contains(**m))
            .map(|m| m.name())
            .collect();
        if v.is_empty() {
            "none".into()
        } else {
            v.join(", ")
        }
    }
}

/// The functions that act on an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use Mode::{
    Error as Err_, Fatal, InitializationMode as Init, Instantiated as Inst,
    StepComplete as Complete, StepFailed as Failed, Terminated as Term,
};

impl Call {
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The states a call is allowed in (FMI 2.0.4 §4.2.4 state table for Co-Simulation, as the
    /// Reference FMUs implement it). Which variables Set* may change in a state is checked per
    /// variable (`Slave::set`).
    /// Whether the call writes its own logCalls line with its arguments.
    pub const fn traces_itself(self) -> bool {
        matches!(
            self,
            Call::SetupExperiment
                | Call::SetReal
                | Call::SetInteger
                | Call::SetRealInputDerivatives
                | Call::DoStep
        )
    }

    pub const fn allowed(self) -> Mask {
        match self {
            Call::SetDebugLogging => Mask::of(&[Inst, Init, Complete, Failed, Term, Err_]),
            Call::SetupExperiment | Call::EnterInitializationMode => Mask::of(&[Inst]),
            Call::ExitInitializationMode => Mask::of(&[Init]),
            Call::Terminate => Mask::of(&[Complete, Failed]),
            Call::Reset => Mask::of(&[Inst, Init, Complete, Failed, Term, Err_]),
            Call::GetReal
            | Call::GetInteger
            | Call::GetBoolean
            | Call::GetString
            | Call::GetDirectionalDerivative => Mask::of(&[Init, Complete, Failed, Term, Err_]),
            Call::SetReal
            | Call::SetInteger
            | Call::SetBoolean
            | Call::SetString
            | Call::SetRealInputDerivatives => Mask::of(&[Inst, Init, Complete]),
            Call::GetFMUstate => Mask::of(&[Inst, Init, Complete, Failed, Term, Err_]),
            Call::SetFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => Mask::of(&[Inst, Init, Complete, Failed, Term, Err_]),
            // Freeing memory is always possible (also before fmi2FreeInstance in fatal).
            Call::FreeFMUstate => Mask::of(&[Inst, Init, Complete, Failed, Term, Err_, Fatal]),
            Call::GetRealOutputDerivatives => Mask::of(&[Complete, Failed, Term, Err_]),
            Call::DoStep => Mask::of(&[Complete]),
            // Only meaningful in stepInProgress, which this FMU never enters.
            Call::CancelStep => Mask::of(&[]),
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => Mask::of(&[Complete, Failed, Term]),
        }
    }
}
