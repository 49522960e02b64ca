//! Surge of a ship: (m + m_a)·dV/dt = T(1 − t) − R(V), with a quadratic resistance
//! R = c·V|V|, c = R_design / V_design² (a fair model of the calm-water resistance of a
//! displacement hull below its hump speed; a resistance table can replace it later).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullParams {
    pub mass: f64,
    /// Added mass in surge as a fraction of the mass (typically 0.05–0.10).
    pub added_mass_fraction: f64,
    pub design_speed: f64,
    pub design_resistance: f64,
}

impl HullParams {
    pub fn resistance(&self, v: f64) -> f64 {
        self.design_resistance / (self.design_speed * self.design_speed) * v * v.abs()
    }

    /// The speed at which the resistance equals `thrust` [m/s].
    pub fn equilibrium_speed(&self, thrust: f64) -> f64 {
        let c = self.design_resistance / (self.design_speed * self.design_speed);
        thrust.signum() * (thrust.abs() / c).sqrt()
    }

    /// Advances the speed over `dt` under a constant hull thrust: the quadratic resistance is
    /// taken implicitly (one Newton step on the backward Euler equation), stable for any dt.
    pub fn step(&self, v: f64, hull_thrust: f64, dt: f64) -> f64 {
        let m = self.mass * (1.0 + self.added_mass_fraction);
        let c = self.design_resistance / (self.design_speed * self.design_speed);
        // m (v1 − v)/dt = T − c v1|v1|, linearised at v: v1 = v + dt (T − c v|v|)/(m + 2 c |v| dt).
        v + dt * (hull_thrust - c * v * v.abs()) / (m + 2.0 * c * v.abs() * dt)
    }
}
