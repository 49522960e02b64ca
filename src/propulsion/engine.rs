//! A four-stroke high-speed diesel with its speed governor, as a torque source on the shaft:
//!
//! * governor: PI on the speed error, demand T_d = K_p·e + I, with anti-windup (the integral
//!   stops while the demand is limited and the error drives further into the limit);
//! * torque limiter (smoke limit): |T| ≤ T_lim(ω), a piecewise-linear curve over |ω|/ω_rated;
//! * fuel-rack lag: the delivered torque follows the limited demand with a first-order lag τ;
//! * start/stop: stopped, no fuel (zero torque); starting below the firing speed, the starter
//!   motor turns the shaft with a constant torque; above it the engine fires and the governor
//!   takes over.
//!
//! A negative set-point reverses the torque (the engine with a reversing gear ahead of the
//! gearbox, lumped into one torque source): a crash stop is a set-point reversal.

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

/// The engine's state: governor integral and delivered torque (rack) [N·m].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct EngineState {
    pub integral: f64,
    pub torque: f64,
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
        if omega.abs() < self.firing_speed && set_point.abs() > self.firing_speed {
            // Cranking: the starter turns the shaft toward the set-point's sense.
            return EngineState {
                integral: 0.0,
                torque: self.starter_torque * set_point.signum(),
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
        }
    }
}
