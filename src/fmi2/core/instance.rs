//! One FMU instance, without a pointer in sight: the state machine as data, the single place
//! where outcomes become a `Status` (and where errors escalate), instantiation, FMU states. The
//! C shell (`ffi/`) turns the master's pointers into these calls and the statuses back.
//!
//! Every call has a mask of the states it is allowed in (`Call::allowed`), checked once in
//! `begin` before the call's body runs. An illegal call is logged with the call and the state and
//! answered with fmi2Error; the instance stays where it was, so whatever the standard allows next
//! (e.g. fmi2Reset) still works. Refused values and unsupported functions do the same. Only a
//! failure that leaves the model half-done moves the instance to `error`, and a panic to `fatal`.
//!
//! There is no global mutable state: everything lives in the `Instance` behind the
//! `fmi2Component` pointer, so several instances can run in one process and on different threads.

use super::fmustate::{Clock, FmuState, StateDecodeError};
use super::logging::{CATEGORIES, Category, Host, Status, Switches};
use super::model::{Model, SlaveError, check_communication_point, check_experiment};
use super::state_machine::{Call, Mode};
use super::states::{Handle, Registry, RegistryError};
use super::variable::VarType;

/// `fmi2Type` of a Co-Simulation instance (`fmi2CoSimulation`).
pub const CO_SIMULATION: i32 = 1;

/// `fmi2StatusKind`, as the master passes it (an integer: any value is answered, none trusted).
pub mod status_kind {
    pub const DO_STEP_STATUS: i32 = 0;
    pub const PENDING_STATUS: i32 = 1;
    pub const LAST_SUCCESSFUL_TIME: i32 = 2;
    pub const TERMINATED: i32 = 3;
}
use status_kind::*;

/// How a call ended, short of success.
#[derive(Debug, Clone, PartialEq)]
pub enum FmiError {
    /// Not allowed in the current state; nothing changed.
    IllegalCall { call: Call, mode: Mode },
    /// An argument or value was refused; nothing changed.
    Rejected(String),
    /// The function is not provided by this FMU.
    Unsupported(String),
    /// The step could not be completed (→ stepFailed, fmi2Discard).
    Discard(String),
    /// The model failed half-way (→ error).
    Failed(String),
    /// A panic or a broken invariant (→ fatal).
    Fatal(String),
}

impl From<SlaveError> for FmiError {
    fn from(e: SlaveError) -> FmiError {
        match e {
            SlaveError::Rejected(m) => FmiError::Rejected(m),
            SlaveError::Diverged { why, .. } => FmiError::Discard(why),
            SlaveError::Failed(m) => FmiError::Failed(m),
        }
    }
}

/// A pointer that is not one of this instance's states is refused; its message is logged.
impl From<RegistryError> for FmiError {
    fn from(e: RegistryError) -> FmiError {
        FmiError::Rejected(e.to_string())
    }
}

/// A serialized state that does not fit is refused; its message is logged.
impl From<StateDecodeError> for FmiError {
    fn from(e: StateDecodeError) -> FmiError {
        FmiError::Rejected(e.to_string())
    }
}

/// A successful call, possibly with a warning for the log.
#[derive(Debug, Clone, PartialEq)]
pub enum Done {
    Ok,
    Warning(String),
    /// A status the slave cannot provide: fmi2Discard without a change of state (FMI 2.0
    /// §4.2.3, "If a status is required which cannot be retrieved by the slave it returns
    /// fmi2Discard").
    Unavailable(String),
}

pub type Outcome = Result<Done, FmiError>;

/// What fmi2Instantiate was given, as text (`None` for a NULL string).
#[derive(Debug, Clone, PartialEq)]
pub struct Instantiation {
    pub instance_name: Option<String>,
    pub fmu_type: i32,
    pub guid: Option<String>,
    pub resource_location: Option<String>,
    pub logging_on: bool,
}

pub struct Instance {
    name: String,
    host: Box<dyn Host>,
    log: Switches,
    mode: Mode,
    model: Box<dyn Model>,
    /// fmi2SetupExperiment's times and the last successful time.
    clock: Clock,
    /// The model as instantiated, encoded: fmi2Reset restores it.
    initial: Vec<u8>,
    /// The FMU states this instance handed out (freed with it).
    states: Registry,
}

impl Instance {
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// fmi2Instantiate: `None` (after telling the host why) unless everything fits. `load` makes
    /// the model of the resource location (the FMU's one dispatch, `fmi2::resources`).
    pub fn instantiate(
        given: Instantiation,
        host: Box<dyn Host>,
        load: impl FnOnce(&str) -> Result<Box<dyn Model>, String>,
    ) -> Option<Instance> {
        let name = given.instance_name.clone().unwrap_or_default();
        let refuse = |message: String| {
            host.log(
                &name,
                Status::Error,
                Category::Error,
                &format!("fmi2Instantiate: {message}"),
            );
            None
        };
        if name.is_empty() {
            return refuse(
                "instanceName is NULL or empty (FMI 2.0 requires a non-empty name)".into(),
            );
        }
        if given.fmu_type != CO_SIMULATION {
            return refuse(format!(
                "fmuType = {} is not supported: this FMU implements Co-Simulation only (fmi2CoSimulation = 1)",
                given.fmu_type
            ));
        }
        let Some(guid) = given.guid else {
            return refuse("fmuGUID is NULL".into());
        };
        let Some(location) = given.resource_location else {
            return refuse(
                "fmuResourceLocation is NULL; the FMU reads its parameter file from its resources"
                    .into(),
            );
        };
        let model = match load(&location) {
            Ok(m) => m,
            Err(e) => return refuse(e),
        };
        if guid != model.guid() {
            return refuse(format!(
                "fmuGUID = {guid} does not match this binary and its resources (GUID {}): \
                 the modelDescription.xml belongs to another build or parameter file",
                model.guid()
            ));
        }
        let instance = Instance {
            name: name.clone(),
            host,
            log: Switches::initial(given.logging_on),
            mode: Mode::Instantiated,
            initial: model.snapshot(),
            model,
            clock: Clock::default(),
            states: Registry::default(),
        };
        instance.trace(|| format!("fmi2Instantiate(guid={guid}, fmuResourceLocation={location})"));
        Some(instance)
    }

    /// The start of every call: the call trace and the call-sequence check (an illegal call
    /// changes nothing).
    pub fn begin(&mut self, call: Call) -> Result<(), FmiError> {
        let allowed = call.allowed().contains(self.mode);
        // Calls with arguments worth reading trace themselves (once) when they run.
        if !allowed || !call.traces_itself() {
            self.trace(|| format!("{} (state {})", call.name(), self.mode.name()));
        }
        if allowed {
            Ok(())
        } else {
            Err(FmiError::IllegalCall {
                call,
                mode: self.mode,
            })
        }
    }

    /// Tells the host about a failure outside any instance state (a panic in fmi2Instantiate).
    pub fn report_to(host: &dyn Host, instance_name: &str, message: &str) {
        host.log(instance_name, Status::Fatal, Category::Fatal, message);
    }

    pub fn guid(&self) -> &str {
        self.model.guid()
    }

    /// Every non-OK status is reported (as the LogCategories descriptions say): a master sees
    /// why a call failed even with logging off; only the call traces follow fmi2SetDebugLogging.
    fn log(&self, status: Status, category: Category, message: &str) {
        if category != Category::Calls || self.log.is_on(category) {
            self.host.log(&self.name, status, category, message);
        }
    }

    /// A logCalls line, built only when that category is on.
    pub fn trace(&self, text: impl FnOnce() -> String) {
        if self.log.is_on(Category::Calls) {
            self.host
                .log(&self.name, Status::Ok, Category::Calls, &text());
        }
    }

    /// The one place where outcomes become statuses: logs through the host logger and moves
    /// the instance to stepFailed, error or fatal where the outcome demands it.
    pub fn conclude(&mut self, call: Call, outcome: Outcome) -> Status {
        let name = call.name();
        match outcome {
            Ok(Done::Ok) => Status::Ok,
            Ok(Done::Warning(m)) => {
                self.log(Status::Warning, Category::Warning, &format!("{name}: {m}"));
                Status::Warning
            }
            Ok(Done::Unavailable(m)) => {
                self.log(Status::Discard, Category::Discard, &format!("{name}: {m}"));
                Status::Discard
            }
            Err(e) => {
                let (status, category, next, text) = match e {
                    FmiError::IllegalCall { call, mode } => (
                        Status::Error,
                        Category::Error,
                        None,
                        format!(
                            "illegal call sequence: {} is not allowed in state {} (allowed in: {})",
                            call.name(),
                            mode.name(),
                            call.allowed().names()
                        ),
                    ),
                    FmiError::Rejected(m) => (Status::Error, Category::Error, None, m),
                    FmiError::Unsupported(m) => (Status::Error, Category::Error, None, m),
                    FmiError::Discard(m) => (
                        Status::Discard,
                        Category::Discard,
                        Some(Mode::StepFailed),
                        m,
                    ),
                    FmiError::Failed(m) => (
                        Status::Error,
                        Category::Error,
                        Some(Mode::Error),
                        format!(
                            "{m}; the instance is now in state error (fmi2Reset or fmi2SetFMUstate to go on)"
                        ),
                    ),
                    FmiError::Fatal(m) => (
                        Status::Fatal,
                        Category::Fatal,
                        Some(Mode::Fatal),
                        format!("{m}; the instance is unusable (only fmi2FreeInstance)"),
                    ),
                };
                if let Some(m) = next {
                    self.mode = m;
                }
                self.log(status, category, &format!("{name}: {text}"));
                status
            }
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Outcome {
        if categories.is_empty() {
            self.log.set_all(on);
            return Ok(Done::Ok);
        }
        let mut parsed = Vec::new();
        for c in categories {
            parsed.push(Category::parse(c).ok_or_else(|| {
                let known: Vec<&str> = CATEGORIES.iter().map(|c| c.name()).collect();
                FmiError::Rejected(format!(
                    "unknown log category '{c}': this FMU has {}",
                    known.join(", ")
                ))
            })?);
        }
        for c in parsed {
            self.log.set(c, on);
        }
        Ok(Done::Ok)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome {
        self.trace(|| {
            format!(
                "fmi2SetupExperiment(tolerance={tolerance:?}, startTime={start}, stopTime={stop:?})"
            )
        });
        check_experiment(start, stop)?;
        self.clock = Clock {
            start,
            stop,
            last_successful: start,
        };
        Ok(Done::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.mode = Mode::InitializationMode;
        Ok(Done::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.model.start(self.clock.start)?;
        self.clock.last_successful = self.model.time();
        self.mode = Mode::StepComplete;
        Ok(Done::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.mode = Mode::Terminated;
        Ok(Done::Ok)
    }

    pub fn reset(&mut self) -> Outcome {
        self.model.restore(&self.initial).map_err(|e| {
            FmiError::Failed(format!("the model cannot be reset (internal error: {e:?})"))
        })?;
        self.clock = Clock::default();
        self.mode = Mode::Instantiated;
        Ok(Done::Ok)
    }

    fn before_run(&self) -> bool {
        matches!(self.mode, Mode::Instantiated | Mode::InitializationMode)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.model.variables().check_readable(vrs, VarType::Real)?;
        self.model.get(vrs, out)?;
        Ok(Done::Ok)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        let mut tmp = vec![0.0; vrs.len()];
        self.model
            .variables()
            .check_readable(vrs, VarType::Integer)?;
        self.model.get(vrs, &mut tmp)?;
        for (o, v) in out.iter_mut().zip(tmp) {
            *o = v as i32;
        }
        Ok(Done::Ok)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        self.trace(|| format!("fmi2SetReal(vr={vrs:?}, value={values:?})"));
        let before = self.before_run();
        self.model.variables().check_settable(
            vrs,
            values,
            VarType::Real,
            before,
            self.mode.name(),
        )?;
        self.model.set(vrs, values, before)?;
        Ok(Done::Ok)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        self.trace(|| format!("fmi2SetInteger(vr={vrs:?}, value={values:?})"));
        let before = self.before_run();
        let v: Vec<f64> = values.iter().map(|&x| f64::from(x)).collect();
        self.model.variables().check_settable(
            vrs,
            &v,
            VarType::Integer,
            before,
            self.mode.name(),
        )?;
        self.model.set(vrs, &v, before)?;
        Ok(Done::Ok)
    }

    /// Boolean and String: this model has no such variables.
    pub fn no_variables_of(&self, type_name: &str, vrs: &[u32]) -> Outcome {
        match vrs.first() {
            None => Ok(Done::Ok),
            Some(&vr) => Err(FmiError::Rejected(
                match self.model.variables().name_of(vr) {
                    Some(name) => format!(
                        "{name} (value reference {vr}) is not a {type_name} variable (this model has no {type_name} variables)"
                    ),
                    None => {
                        format!(
                            "unknown value reference {vr}: this model has no {type_name} variables"
                        )
                    }
                },
            )),
        }
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Outcome {
        self.trace(|| {
            format!("fmi2SetRealInputDerivatives(vr={vrs:?}, order={orders:?}, value={values:?})")
        });
        self.model.set_input_derivatives(vrs, orders, values)?;
        Ok(Done::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.trace(|| {
            format!("fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})")
        });
        let late = check_communication_point(t, h, self.model.time(), self.clock.stop)?;
        match self.model.step(t, h) {
            Ok(warning) => {
                self.clock.last_successful = self.model.time();
                let text: Vec<String> = late.into_iter().chain(warning).collect();
                Ok(match text.is_empty() {
                    true => Done::Ok,
                    false => Done::Warning(text.join("; ")),
                })
            }
            Err(e) => {
                if let SlaveError::Diverged {
                    last_good: Some(t), ..
                } = e
                {
                    self.clock.last_successful = t;
                }
                Err(e.into())
            }
        }
    }

    pub fn get_fmu_state(&mut self, slot: &mut Handle) -> Outcome {
        let state = FmuState::new(
            self.guid(),
            self.model.layout(),
            self.mode,
            self.clock,
            self.model.snapshot(),
        );
        self.states.store(slot, state)?;
        Ok(Done::Ok)
    }

    /// Restores a state and its mode (a rollback after fmi2Discard returns to stepComplete; a
    /// fresh instance continues a serialized run). A state taken before initialization cannot
    /// be set after it: that would leave the instance without a simulation.
    pub fn set_fmu_state(&mut self, ptr: Handle) -> Outcome {
        let state = self.states.borrow(ptr)?;
        let (mode, clock, snapshot) = (state.mode, state.clock, state.snapshot.clone());
        let before = |m: Mode| matches!(m, Mode::Instantiated | Mode::InitializationMode);
        if matches!(mode, Mode::Error | Mode::Fatal) {
            return Err(FmiError::Rejected(format!(
                "the FMU state was taken in state {}: it cannot be restored",
                mode.name()
            )));
        }
        if before(mode) && !before(self.mode) {
            return Err(FmiError::Rejected(format!(
                "the FMU state was taken in state {} and this instance is in state {}: a state from before \
                 fmi2ExitInitializationMode cannot be restored after it (the instance would be left \
                 without a simulation); use fmi2Reset",
                mode.name(),
                self.mode.name()
            )));
        }
        if !clock.is_finite() {
            return Err(FmiError::Rejected(
                "the FMU state is not valid: a start, stop or last successful time is NaN or infinite"
                    .into(),
            ));
        }
        self.model.restore(&snapshot)?;
        self.clock = clock;
        self.mode = mode;
        Ok(Done::Ok)
    }

    pub fn free_fmu_state(&mut self, slot: &mut Handle) -> Outcome {
        self.states.free(slot)?;
        Ok(Done::Ok)
    }

    pub fn serialized_size(&mut self, ptr: Handle, size: &mut usize) -> Outcome {
        let state = self.states.borrow(ptr)?;
        *size = state.encode().len();
        Ok(Done::Ok)
    }

    pub fn serialize(&mut self, ptr: Handle, buffer: &mut [u8]) -> Outcome {
        let state = self.states.borrow(ptr)?;
        let bytes = state.encode();
        if buffer.len() < bytes.len() {
            return Err(FmiError::Rejected(format!(
                "size = {} is outside the allowed range: at least {} bytes (fmi2SerializedFMUstateSize)",
                buffer.len(),
                bytes.len()
            )));
        }
        buffer[..bytes.len()].copy_from_slice(&bytes);
        Ok(Done::Ok)
    }

    pub fn deserialize(&mut self, bytes: &[u8], slot: &mut Handle) -> Outcome {
        let state = FmuState::decode(bytes, self.guid(), self.model.layout())?;
        // Its fit to this model (sizes, ranges, integrator state) is checked by fmi2SetFMUstate.
        // Deserialize always makes a new state (the master's *FMUstate may be uninitialised).
        *slot = 0;
        self.states.store(slot, state)?;
        Ok(Done::Ok)
    }

    pub fn get_status(&mut self, kind: i32) -> Outcome {
        Ok(Done::Unavailable(match kind {
            DO_STEP_STATUS => {
                "fmi2DoStepStatus is only defined after fmi2DoStep returned fmi2Pending, \
                                    and this FMU steps synchronously (it never returns fmi2Pending)"
                    .into()
            }
            k => format!(
                "status kind {k} is not available through fmi2GetStatus (only fmi2DoStepStatus is, and only after fmi2Pending)"
            ),
        }))
    }

    pub fn get_real_status(&mut self, kind: i32, out: &mut f64) -> Outcome {
        match kind {
            LAST_SUCCESSFUL_TIME => {
                *out = self.clock.last_successful;
                Ok(Done::Ok)
            }
            k => Ok(Done::Unavailable(format!(
                "status kind {k} is not available through fmi2GetRealStatus (only fmi2LastSuccessfulTime = 2)"
            ))),
        }
    }

    pub fn get_integer_status(&mut self, kind: i32) -> Outcome {
        Ok(Done::Unavailable(format!(
            "status kind {kind} is not available through fmi2GetIntegerStatus (FMI 2.0 defines no integer status)"
        )))
    }

    pub fn get_boolean_status(&mut self, kind: i32, out: &mut bool) -> Outcome {
        match kind {
            TERMINATED => {
                // After a divergence the response cannot be continued: the slave wants to stop.
                *out = matches!(self.mode, Mode::StepFailed | Mode::Terminated);
                Ok(Done::Ok)
            }
            k => Ok(Done::Unavailable(format!(
                "status kind {k} is not available through fmi2GetBooleanStatus (only fmi2Terminated = 3)"
            ))),
        }
    }

    pub fn get_string_status(&mut self, kind: i32) -> Outcome {
        Ok(Done::Unavailable(match kind {
            PENDING_STATUS => {
                "fmi2PendingStatus is only defined while a step is pending, and this FMU \
                                    steps synchronously (it never returns fmi2Pending)"
                    .into()
            }
            k => format!("status kind {k} is not available through fmi2GetStringStatus"),
        }))
    }

    pub fn unsupported(&mut self, call: Call, why: &str) -> Outcome {
        Err(FmiError::Unsupported(format!(
            "{} is not supported by this FMU ({why})",
            call.name()
        )))
    }
}
