//! The manoeuvres a gearbox is sized by, shared by the in-process benches (`manoeuvres.rs`,
//! the library's simulator; `fmu_steps.rs`, the FMU's exported functions): a governed engine and
//! a propeller through steady running, a run-up from rest, a load step, an emergence and a crash
//! stop, at a 1 ms control interval.
#![allow(dead_code)]

pub const CONTROL: f64 = 1e-3;

/// The engine's torque limit as a share of the rated input torque: 10 % above it, so that the
/// governor holds rated speed against the propeller's rated load and the gearbox's losses
/// (limited to the rated torque, the losses make the speed sag: no steady state at rated).
pub const TORQUE_LIMIT: f64 = 1.1;

/// A manoeuvre: its name, duration [s], the governor's set-point [fraction of rated speed] and
/// the propeller's load factor over time, and where it starts.
pub struct Manoeuvre {
    pub name: &'static str,
    pub duration: f64,
    pub set_point: fn(f64) -> f64,
    pub load: fn(f64) -> f64,
    pub from_rest: bool,
}

pub const MANOEUVRES: [Manoeuvre; 5] = [
    Manoeuvre {
        name: "steady",
        duration: 20.0,
        set_point: |_| 1.0,
        load: |_| 1.0,
        from_rest: false,
    },
    Manoeuvre {
        name: "run-up",
        duration: 60.0,
        set_point: |_| 1.0,
        load: |_| 1.0,
        from_rest: true,
    },
    Manoeuvre {
        name: "load-step",
        duration: 20.0,
        set_point: |_| 1.0,
        load: |t| if t < 1.0 { 1.0 } else { 1.3 },
        from_rest: false,
    },
    Manoeuvre {
        name: "emergence",
        duration: 20.0,
        set_point: |_| 1.0,
        load: |t| if (1.0..1.5).contains(&t) { 0.3 } else { 1.0 },
        from_rest: false,
    },
    Manoeuvre {
        name: "crash-stop",
        duration: 60.0,
        set_point: |t| if t < 1.0 { 1.0 } else { -1.0 },
        load: |_| 1.0,
        from_rest: false,
    },
];

/// The engine's proportional-integral speed governor: full torque at 5 % speed error, the
/// integral's time constant 2 s, the torque limited to ±`TORQUE_LIMIT` × rated, the integral
/// held while the limit acts; called every `CONTROL`.
pub struct Governor {
    gain: f64,
    limit: f64,
    integral: f64,
}

impl Governor {
    /// For the rated input torque and speed, the integral starting at `start_torque`.
    pub fn new(rated_torque: f64, rated_speed: f64, start_torque: f64) -> Governor {
        Governor {
            gain: rated_torque / (0.05 * rated_speed),
            limit: TORQUE_LIMIT * rated_torque,
            integral: start_torque,
        }
    }

    /// The engine torque for the input speed error (wanted − actual) [rad/s].
    pub fn torque(&mut self, error: f64) -> f64 {
        let demand = self.integral + self.gain * error;
        let engine = demand.clamp(-self.limit, self.limit);
        if demand == engine {
            self.integral += self.gain / 2.0 * error * CONTROL;
        }
        engine
    }
}
