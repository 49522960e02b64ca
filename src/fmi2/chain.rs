//! The ranges that connected variables of the propulsion chain share: the gearbox's torque
//! inputs and speed outputs and the partners' shaft variables declare the same bounds, so an
//! output of one never leaves the range of the input it feeds.

#![forbid(unsafe_code)]

/// Largest input or load torque the FMU accepts [N·m] (ten times the largest marine engines).
pub const MAX_TORQUE: f64 = 1e9;
/// Largest |initial_speed| and max_speed [rad/s] (about 95 000 r/min).
pub const MAX_SPEED: f64 = 1e4;
/// Declared range of the step-mean speeds, |input_speed_mean| and |output_speed_mean| [rad/s]:
/// the rigid-body speed stays within MAX_SPEED (prescribed, or the overspeed limit of the free
/// mode) and the elastic wind-up adds far less, so a step whose mean leaves it fails. The
/// partners' shaft-speed inputs take this range.
pub const MAX_MEAN_SPEED: f64 = 2.0 * MAX_SPEED;
