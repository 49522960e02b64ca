//! A four-stroke high-speed marine diesel with its speed governor and reversing gear, as a
//! torque source on the propeller-side shaft:
//!
//! * governor: PI on the speed error, demand T_d = K_p·e + I, with anti-windup (the integral
//!   stops while the demand is limited and the error drives further into the limit);
//! * torque limiter (smoke limit): |T| ≤ T_lim(ω), a piecewise-linear curve over |ω|/ω_rated;
//! * fuel-rack lag: the delivered torque follows the limited demand with a first-order lag τ;
//! * start/stop: stopped, no fuel (zero torque); a start cranks with the starter motor's
//!   constant torque until the shaft reaches the firing speed, then the engine fires and the
//!   governor takes over; it keeps running until stopped.
//!
//! A negative set-point means astern through the reversing gear: a crash stop is a set-point
//! reversal. The running engine then brakes the shaft and drives it astern through zero speed
//! with the governor's torque, within the limiter's curve at the shaft speed (the clutch
//! changeover is lumped into that curve; the engine does not stall).

#[derive(Debug, Clone, PartialEq)]
pub struct EngineParams {
    pub rated_power: f64,
    pub rated_speed: f64,
    /// Governor gain [N·m·s/rad] and integral time [s].
    pub gain: f64,
    pub integral_time: f64,
    /// Fuel-rack time constant [s].
    pub rack_time_constant: f64,
    /// Torque-limit curve: (|ω|/ω_rated, T_lim/T_rated) points, linear between, held beyond.
    pub torque_limit: Vec<(f64, f64)>,
    pub starter_torque: f64,
    pub firing_speed: f64,
}

/// The engine's state: governor integral and delivered torque (rack) [N·m], and whether it
/// has fired since the last start.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct EngineState {
    pub integral: f64,
    pub torque: f64,
    pub fired: bool,
}

impl EngineParams {
    pub fn rated_torque(&self) -> f64 {
        self.rated_power / self.rated_speed
    }

    /// The torque limit at shaft speed ω [N·m].
    pub fn torque_limit(&self, omega: f64) -> f64 {
        let x = omega.abs() / self.rated_speed;
        let c = &self.torque_limit;
        let fraction = match c.iter().position(|p| p.0 >= x) {
            None => c.last().map_or(1.0, |p| p.1),
            Some(0) => c[0].1,
            Some(k) => {
                let (a, b) = (c[k - 1], c[k]);
                a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
            }
        };
        fraction * self.rated_torque()
    }

    /// Advances the engine over `dt` at shaft speed ω toward the set-point; returns the state
    /// at the end (its `torque` is what the shaft gets).
    pub fn step(
        &self,
        s: EngineState,
        omega: f64,
        set_point: f64,
        running: bool,
        dt: f64,
    ) -> EngineState {
        if !running {
            return EngineState::default();
        }
        if !s.fired && omega.abs() < self.firing_speed {
            // Cranking: the starter turns the shaft toward the set-point's sense (no start for
            // a set-point below the firing speed).
            let torque = if set_point.abs() > self.firing_speed {
                self.starter_torque * set_point.signum()
            } else {
                0.0
            };
            return EngineState {
                integral: 0.0,
                torque,
                fired: false,
            };
        }
        let error = set_point - omega;
        let limit = self.torque_limit(omega);
        let demand = self.gain * error + s.integral;
        let limited = demand.clamp(-limit, limit);
        // Anti-windup: integrate unless limited and the error pushes further out.
        let saturated = limited != demand && error.signum() == demand.signum();
        let integral = if saturated {
            s.integral
        } else {
            s.integral + self.gain / self.integral_time * error * dt
        };
        let lag = 1.0 - (-dt / self.rack_time_constant).exp();
        EngineState {
            integral,
            torque: s.torque + (limited - s.torque) * lag,
            fired: true,
        }
    }
}
