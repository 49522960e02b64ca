//! One FMU instance: the state machine as data, the single place where outcomes become
//! `fmi2Status` (and where errors escalate), instantiation, FMU states.
//!
//! Every call has a mask of the states it is allowed in (`Call::allowed`), checked once in
//! `guard` before the call's body runs. An illegal call is logged with the call and the state and
//! answered with fmi2Error; the instance stays where it was, so whatever the standard allows next
//! (e.g. fmi2Reset) still works. Refused values and unsupported functions do the same. Only a
//! failure that leaves the model half-done moves the instance to `error`, and a panic to `fatal`.
//!
//! There is no global mutable state: everything lives in the `Instance` behind the
//! `fmi2Component` pointer, so several instances can run in one process and on different threads.

use super::logger::{self, CATEGORIES, Category, Switches};
use super::registry::{Registry, RegistryError};
use super::types::*;
use crate::fmi2::fmustate::{FmuState, StateDecodeError};
use crate::fmi2::model::{Model, SlaveError};
use crate::fmi2::resources::load_slave;
use crate::fmi2::state_machine::{Call, Mode};
use crate::fmi2::variables::VarType;
use std::ffi::{CStr, CString};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Marks a live `Instance` (cleared on free), to catch some stale or foreign pointers.
const INSTANCE_MAGIC: u64 = 0x4544_4754_494e_5354; // "EDGTINST"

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
            SlaveError::Diverged(m) => FmiError::Discard(m),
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

pub struct Instance {
    magic: u64,
    name: CString,
    callbacks: fmi2CallbackFunctions,
    log: Switches,
    mode: Mode,
    slave: Box<dyn Model>,
    /// The FMU states this instance handed out (freed with it).
    states: Registry,
}

impl Instance {
    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn guid(&self) -> &str {
        self.slave.guid()
    }

    /// Every non-OK status is reported (as the LogCategories descriptions say): a master sees
    /// why a call failed even with logging off; only the call traces follow fmi2SetDebugLogging.
    fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if category != Category::Calls || self.log.is_on(category) {
            logger::send(&self.callbacks, &self.name, status, category, message);
        }
    }

    /// A logCalls line, built only when that category is on.
    pub fn trace(&self, text: impl FnOnce() -> String) {
        if self.log.is_on(Category::Calls) {
            logger::send(
                &self.callbacks,
                &self.name,
                fmi2Status::fmi2OK,
                Category::Calls,
                &text(),
            );
        }
    }

    /// The one place where outcomes become statuses: logs through the host logger and moves
    /// the instance to stepFailed, error or fatal where the outcome demands it.
    fn conclude(&mut self, call: Call, outcome: Outcome) -> fmi2Status {
        let name = call.name();
        match outcome {
            Ok(Done::Ok) => fmi2Status::fmi2OK,
            Ok(Done::Warning(m)) => {
                self.log(
                    fmi2Status::fmi2Warning,
                    Category::Warning,
                    &format!("{name}: {m}"),
                );
                fmi2Status::fmi2Warning
            }
            Ok(Done::Unavailable(m)) => {
                self.log(
                    fmi2Status::fmi2Discard,
                    Category::Discard,
                    &format!("{name}: {m}"),
                );
                fmi2Status::fmi2Discard
            }
            Err(e) => {
                let (status, category, next, text) = match e {
                    FmiError::IllegalCall { call, mode } => (
                        fmi2Status::fmi2Error,
                        Category::Error,
                        None,
                        format!(
                            "illegal call sequence: {} is not allowed in state {} (allowed in: {})",
                            call.name(),
                            mode.name(),
                            call.allowed().names()
                        ),
                    ),
                    FmiError::Rejected(m) => (fmi2Status::fmi2Error, Category::Error, None, m),
                    FmiError::Unsupported(m) => (fmi2Status::fmi2Error, Category::Error, None, m),
                    FmiError::Discard(m) => (
                        fmi2Status::fmi2Discard,
                        Category::Discard,
                        Some(Mode::StepFailed),
                        m,
                    ),
                    FmiError::Failed(m) => (
                        fmi2Status::fmi2Error,
                        Category::Error,
                        Some(Mode::Error),
                        format!(
                            "{m}; the instance is now in state error (fmi2Reset or fmi2SetFMUstate to go on)"
                        ),
                    ),
                    FmiError::Fatal(m) => (
                        fmi2Status::fmi2Fatal,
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
        self.slave.setup_experiment(start, stop)?;
        Ok(Done::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.mode = Mode::InitializationMode;
        Ok(Done::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.slave.start()?;
        self.mode = Mode::StepComplete;
        Ok(Done::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.mode = Mode::Terminated;
        Ok(Done::Ok)
    }

    pub fn reset(&mut self) -> Outcome {
        self.slave.reset();
        self.mode = Mode::Instantiated;
        Ok(Done::Ok)
    }

    fn before_run(&self) -> bool {
        matches!(self.mode, Mode::Instantiated | Mode::InitializationMode)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.slave.get(vrs, out, VarType::Real)?;
        Ok(Done::Ok)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        let mut tmp = vec![0.0; vrs.len()];
        self.slave.get(vrs, &mut tmp, VarType::Integer)?;
        for (o, v) in out.iter_mut().zip(tmp) {
            *o = v as i32;
        }
        Ok(Done::Ok)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        self.trace(|| format!("fmi2SetReal(vr={vrs:?}, value={values:?})"));
        let before = self.before_run();
        self.slave
            .set(vrs, values, VarType::Real, before, self.mode.name())?;
        Ok(Done::Ok)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        self.trace(|| format!("fmi2SetInteger(vr={vrs:?}, value={values:?})"));
        let before = self.before_run();
        let v: Vec<f64> = values.iter().map(|&x| f64::from(x)).collect();
        self.slave
            .set(vrs, &v, VarType::Integer, before, self.mode.name())?;
        Ok(Done::Ok)
    }

    /// Boolean and String: this model has no such variables.
    pub fn no_variables_of(&self, type_name: &str, vrs: &[u32]) -> Outcome {
        match vrs.first() {
            None => Ok(Done::Ok),
            Some(&vr) => Err(FmiError::Rejected(match self.slave.variable_name(vr) {
                Some(name) => format!(
                    "{name} (value reference {vr}) is not a {type_name} variable (this model has no {type_name} variables)"
                ),
                None => {
                    format!("unknown value reference {vr}: this model has no {type_name} variables")
                }
            })),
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
        self.slave.set_input_derivatives(vrs, orders, values)?;
        Ok(Done::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.trace(|| {
            format!("fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})")
        });
        match self.slave.do_step(t, h)? {
            None => Ok(Done::Ok),
            Some(w) => Ok(Done::Warning(w)),
        }
    }

    pub fn get_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> Outcome {
        let state = FmuState::new(
            self.guid(),
            self.slave.layout(),
            self.mode,
            self.slave.snapshot(),
        );
        self.states.store(slot, state)?;
        Ok(Done::Ok)
    }

    /// Restores a state and its mode (a rollback after fmi2Discard returns to stepComplete; a
    /// fresh instance continues a serialized run). A state taken before initialization cannot
    /// be set after it: that would leave the instance without a simulation.
    pub fn set_fmu_state(&mut self, ptr: fmi2FMUstate) -> Outcome {
        let state = self.states.borrow(ptr)?;
        let (mode, snapshot) = (state.mode, state.snapshot.clone());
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
        self.slave.restore(&snapshot)?;
        self.mode = mode;
        Ok(Done::Ok)
    }

    pub fn free_fmu_state(&mut self, slot: &mut fmi2FMUstate) -> Outcome {
        self.states.free(slot)?;
        Ok(Done::Ok)
    }

    pub fn serialized_size(&mut self, ptr: fmi2FMUstate, size: &mut usize) -> Outcome {
        let state = self.states.borrow(ptr)?;
        *size = state.encode().len();
        Ok(Done::Ok)
    }

    pub fn serialize(&mut self, ptr: fmi2FMUstate, buffer: &mut [u8]) -> Outcome {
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

    pub fn deserialize(&mut self, bytes: &[u8], slot: &mut fmi2FMUstate) -> Outcome {
        let state = FmuState::decode(bytes, self.guid(), self.slave.layout())?;
        // Its fit to this model (sizes, ranges, integrator state) is checked by fmi2SetFMUstate.
        // Deserialize always constructs a new state: the incoming *FMUstate may be uninitialised.
        *slot = std::ptr::null_mut();
        self.states.store(slot, state)?;
        Ok(Done::Ok)
    }

    pub fn get_status(&mut self, kind: fmi2StatusKind, _out: &mut fmi2Status) -> Outcome {
        Ok(Done::Unavailable(match kind {
            FMI2_DO_STEP_STATUS => {
                "fmi2DoStepStatus is only defined after fmi2DoStep returned fmi2Pending, \
                                    and this FMU steps synchronously (it never returns fmi2Pending)"
                    .into()
            }
            k => format!(
                "status kind {k} is not available through fmi2GetStatus (only fmi2DoStepStatus is, and only after fmi2Pending)"
            ),
        }))
    }

    pub fn get_real_status(&mut self, kind: fmi2StatusKind, out: &mut f64) -> Outcome {
        match kind {
            FMI2_LAST_SUCCESSFUL_TIME => {
                *out = self.slave.last_successful_time();
                Ok(Done::Ok)
            }
            k => Ok(Done::Unavailable(format!(
                "status kind {k} is not available through fmi2GetRealStatus (only fmi2LastSuccessfulTime = 2)"
            ))),
        }
    }

    pub fn get_integer_status(&mut self, kind: fmi2StatusKind) -> Outcome {
        Ok(Done::Unavailable(format!(
            "status kind {kind} is not available through fmi2GetIntegerStatus (FMI 2.0 defines no integer status)"
        )))
    }

    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind, out: &mut fmi2Boolean) -> Outcome {
        match kind {
            FMI2_TERMINATED => {
                // After a divergence the response cannot be continued: the slave wants to stop.
                *out = if matches!(self.mode, Mode::StepFailed | Mode::Terminated) {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                };
                Ok(Done::Ok)
            }
            k => Ok(Done::Unavailable(format!(
                "status kind {k} is not available through fmi2GetBooleanStatus (only fmi2Terminated = 3)"
            ))),
        }
    }

    pub fn get_string_status(&mut self, kind: fmi2StatusKind) -> Outcome {
        Ok(Done::Unavailable(match kind {
            FMI2_PENDING_STATUS => {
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
/// `c` must be NULL or a pointer returned by `instantiate` that has not been freed.
#[doc(hidden)] // public for the in-process tests; the exports are its callers
pub unsafe fn guard(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    let ptr = c as *mut Instance;
    // SAFETY: per the contract above `ptr` points to a live Instance; the marker catches some
    // stale pointers (without a valid instance there is no logger to report to).
    if unsafe { (*ptr).magic } != INSTANCE_MAGIC {
        return fmi2Status::fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as above; the master calls one instance from one thread at a time.
        let inst = unsafe { &mut *ptr };
        let allowed = call.allowed().contains(inst.mode);
        // Calls with arguments worth reading trace themselves (once) when they run.
        if !allowed || !call.traces_itself() {
            inst.trace(|| format!("{} (state {})", call.name(), inst.mode.name()));
        }
        if !allowed {
            return Err(FmiError::IllegalCall {
                call,
                mode: inst.mode,
            });
        }
        body(inst)
    }));
    let outcome = match result {
        Ok(o) => o,
        Err(payload) => Err(FmiError::Fatal(panic_text(payload.as_ref()))),
    };
    catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as above; the body's borrow has ended.
        let inst = unsafe { &mut *ptr };
        inst.conclude(call, outcome)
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
    let ptr = c as *mut Instance;
    // SAFETY: as `guard`; ownership returns to Rust exactly once (the marker is cleared).
    unsafe {
        if (*ptr).magic != INSTANCE_MAGIC {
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
unsafe fn c_text(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: per this function's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// fmi2Instantiate: NULL (after logging why) unless everything fits.
///
/// # Safety
/// The pointers must be NULL or valid as the FMI 2.0 standard defines them.
pub unsafe fn instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> Option<Box<Instance>> {
    if functions.is_null() {
        return None;
    }
    // SAFETY: checked non-NULL; the struct is copied, the master may free its own.
    let callbacks = unsafe { *functions };
    callbacks.logger?;
    // SAFETY (this and the next c_text calls): the master's strings are NULL or NUL-terminated,
    // which this function's contract passes on.
    let name_text = unsafe { c_text(instance_name) };
    let name = CString::new(name_text.clone().unwrap_or_default()).unwrap_or_default();
    let refuse = |message: String| {
        logger::send(
            &callbacks,
            &name,
            fmi2Status::fmi2Error,
            Category::Error,
            &format!("fmi2Instantiate: {message}"),
        );
        None
    };
    if name_text.as_deref().is_none_or(str::is_empty) {
        return refuse("instanceName is NULL or empty (FMI 2.0 requires a non-empty name)".into());
    }
    if fmu_type != FMI2_CO_SIMULATION {
        return refuse(format!(
            "fmuType = {fmu_type} is not supported: this FMU implements Co-Simulation only (fmi2CoSimulation = 1)"
        ));
    }
    let Some(guid) = (unsafe { c_text(fmu_guid) }) else {
        return refuse("fmuGUID is NULL".into());
    };
    let Some(location) = (unsafe { c_text(resource_location) }) else {
        return refuse("fmuResourceLocation is NULL; the FMU needs resources/gearbox.toml".into());
    };
    let slave = match load_slave(&location) {
        Ok(x) => x,
        Err(e) => return refuse(e.to_string()),
    };
    if guid != slave.guid() {
        return refuse(format!(
            "fmuGUID = {guid} does not match this binary and its resources (GUID {}): \
             the modelDescription.xml belongs to another build or parameter file",
            slave.guid()
        ));
    }
    let inst = Box::new(Instance {
        magic: INSTANCE_MAGIC,
        name,
        callbacks,
        log: Switches::initial(logging_on),
        mode: Mode::Instantiated,
        slave,
        states: Registry::default(),
    });
    inst.trace(|| format!("fmi2Instantiate(guid={guid}, fmuResourceLocation={location})"));
    Some(inst)
}

/// Runs fmi2Instantiate behind `catch_unwind`.
///
/// # Safety
/// As `instantiate`.
pub unsafe fn instantiate_guarded(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    let outcome = catch_unwind(|| {
        // SAFETY: forwarded contract.
        unsafe {
            instantiate(
                instance_name,
                fmu_type,
                fmu_guid,
                resource_location,
                functions,
                logging_on,
            )
        }
    });
    match outcome {
        Ok(instance) => instance
            .map(|b| Box::into_raw(b) as fmi2Component)
            .unwrap_or(std::ptr::null_mut()),
        Err(panic) => {
            // SAFETY: as in `instantiate`: NULL checked, the struct is copied.
            if let Some(callbacks) = unsafe { functions.as_ref() }.copied() {
                let name =
                    // SAFETY: as above.
                    CString::new(unsafe { c_text(instance_name) }.unwrap_or_default())
                        .unwrap_or_default();
                let text = format!(
                    "fmi2Instantiate: internal error ({}); no instance was created",
                    panic_text(&*panic)
                );
                let _ = catch_unwind(|| {
                    logger::send(
                        &callbacks,
                        &name,
                        fmi2Status::fmi2Fatal,
                        Category::Fatal,
                        &text,
                    )
                });
            }
            std::ptr::null_mut()
        }
    }
}
