//! The variables of each partner: names, causality, units, ranges and start values.

use super::{Kind, RATED_POWER, RATED_SPEED, design_point, propeller_defaults, reference_ratio};
use crate::fmi2::variables::{Bound, Role, Row, Rows, Variability, Variable};

pub(super) fn table(kind: Kind) -> Vec<Variable> {
    use Bound::{Inclusive as In, Unbounded as Un};
    let mut rows = Rows {
        variables: Vec::new(),
    };
    let input =
        |name: &str, unit, text: &str| Row::real(name, unit, Role::PartnerInput, text.into());
    let output =
        |name: &str, unit, text: &str| Row::real(name, unit, Role::PartnerOutput, text.into());
    let parameter =
        |name: &str, unit, text: &str| Row::real(name, unit, Role::PartnerParameter, text.into());
    match kind {
        Kind::Engine => {
            let t_rated = RATED_POWER / RATED_SPEED;
            rows.push(
                input(
                    "shaft_speed",
                    "rad/s",
                    "Speed of the engine shaft (feed back the gearbox's input_speed_mean).",
                )
                .rpm()
                .range(In(-1e4), In(1e4))
                .start(RATED_SPEED),
            );
            rows.push(
                input(
                    "speed_set_point",
                    "rad/s",
                    "Governor speed set-point; negative: astern through the reversing gear.",
                )
                .rpm()
                .range(In(-1e4), In(1e4))
                .start(RATED_SPEED),
            );
            rows.push(
                Row::integer(
                    "run",
                    Role::PartnerInput,
                    "1 = fuel on (the starter cranks below the firing speed), 0 = stopped.".into(),
                )
                .variability(Variability::Discrete)
                .range(In(0.0), In(1.0))
                .start(1.0),
            );
            rows.push(
                output(
                    "torque",
                    "N.m",
                    "Torque the engine delivers to the shaft (positive ahead).",
                )
                .variability(Variability::Continuous),
            );
            rows.push(output("power", "W", "torque * shaft_speed."));
            rows.push(output(
                "torque_limit",
                "N.m",
                "Smoke/torque limit at the current shaft speed.",
            ));
            rows.push(output(
                "governor_integral",
                "N.m",
                "The governor's integral term.",
            ));
            rows.push(
                parameter("rated_power", "W", "Rated power.")
                    .range(In(1e3), In(1e8))
                    .start(RATED_POWER),
            );
            rows.push(
                parameter("rated_speed", "rad/s", "Rated speed.")
                    .rpm()
                    .range(In(1.0), In(1e4))
                    .start(RATED_SPEED),
            );
            rows.push(
                parameter(
                    "governor_gain",
                    "N.m.s/rad",
                    "Proportional gain K_p of the PI governor.",
                )
                .range(In(0.0), In(1e8))
                .start(200.0),
            );
            rows.push(
                parameter(
                    "governor_integral_time",
                    "s",
                    "Integral time T_i of the PI governor.",
                )
                .range(In(1e-3), In(1e3))
                .start(0.75),
            );
            rows.push(
                parameter(
                    "rack_time_constant",
                    "s",
                    "Fuel-rack (torque build-up) time constant.",
                )
                .range(In(1e-4), In(10.0))
                .start(0.05),
            );
            rows.push(
                parameter(
                    "torque_limit_standstill",
                    "1",
                    "Torque limit at zero speed as a fraction of the rated torque.",
                )
                .range(In(0.0), In(3.0))
                .start(0.4),
            );
            rows.push(
                parameter(
                    "torque_limit_60",
                    "1",
                    "Torque limit at 60 % of the rated speed, fraction of the rated torque.",
                )
                .range(In(0.0), In(3.0))
                .start(1.0),
            );
            rows.push(
                parameter(
                    "torque_limit_rated",
                    "1",
                    "Torque limit at and above the rated speed, fraction of the rated torque.",
                )
                .range(In(0.0), In(3.0))
                .start(1.1),
            );
            rows.push(
                parameter(
                    "starter_torque",
                    "N.m",
                    "Starter-motor torque below the firing speed.",
                )
                .range(In(0.0), In(1e7))
                .start(0.3 * t_rated),
            );
            rows.push(
                parameter(
                    "firing_speed",
                    "rad/s",
                    "Speed above which the engine fires.",
                )
                .rpm()
                .range(In(0.0), In(1e4))
                .start(0.12 * RATED_SPEED),
            );
        }
        Kind::Propeller => {
            let p = propeller_defaults();
            rows.push(
                input(
                    "shaft_speed",
                    "rad/s",
                    "Propeller shaft speed (feed back the gearbox's output_speed_mean).",
                )
                .rpm()
                .range(In(-1e4), In(1e4))
                .start(RATED_SPEED / reference_ratio()),
            );
            rows.push(
                input("ship_speed", "m/s", "Ship speed through the water.")
                    .range(In(-100.0), In(100.0))
                    .start(design_point().0),
            );
            rows.push(
                input(
                    "immersion",
                    "1",
                    "Immersed fraction: 1 fully immersed, 0 out of the water (emergence in waves).",
                )
                .range(In(0.0), In(1.0))
                .start(1.0),
            );
            rows.push(output(
                "torque",
                "N.m",
                "Torque the propeller takes from the shaft (positive against ahead rotation).",
            ));
            rows.push(output("thrust", "N", "Propeller thrust (positive ahead)."));
            rows.push(output(
                "hull_thrust",
                "N",
                "Thrust the hull sees, thrust*(1 - thrust_deduction).",
            ));
            rows.push(output("advance_ratio", "1", "Advance ratio J = V_a/(n D)."));
            rows.push(output("power", "W", "torque * shaft_speed."));
            rows.push(
                parameter("diameter", "m", "Propeller diameter D.")
                    .range(In(0.1), In(20.0))
                    .start(p.diameter),
            );
            rows.push(
                parameter(
                    "pitch_ratio",
                    "1",
                    "Pitch ratio P/D (B-series regression: 0.5 to 1.4).",
                )
                .range(In(0.5), In(1.4))
                .start(p.series.pitch_ratio),
            );
            rows.push(
                parameter(
                    "blade_area_ratio",
                    "1",
                    "Expanded blade-area ratio A_E/A_0 (0.30 to 1.05).",
                )
                .range(In(0.3), In(1.05))
                .start(p.series.blade_area_ratio),
            );
            rows.push(
                Row::integer(
                    "blades",
                    Role::PartnerParameter,
                    "Number of blades Z (2 to 7).".into(),
                )
                .range(In(2.0), In(7.0))
                .start(p.series.blades),
            );
            rows.push(
                parameter(
                    "wake_fraction",
                    "1",
                    "Taylor wake fraction w: V_a = V (1 - w).",
                )
                .range(In(0.0), In(0.6))
                .start(p.wake_fraction),
            );
            rows.push(
                parameter("thrust_deduction", "1", "Thrust deduction fraction t.")
                    .range(In(0.0), In(0.5))
                    .start(p.thrust_deduction),
            );
            rows.push(
                parameter(
                    "relative_rotative_efficiency",
                    "1",
                    "Relative rotative efficiency eta_R (torque = open-water torque / eta_R).",
                )
                .range(In(0.8), In(1.2))
                .start(p.relative_rotative_efficiency),
            );
            rows.push(
                parameter("water_density", "kg/m3", "Density of the water.")
                    .range(In(900.0), In(1100.0))
                    .start(p.water_density),
            );
            rows.push(
                parameter(
                    "astern_thrust",
                    "1",
                    "Bollard thrust astern as a fraction of ahead.",
                )
                .range(In(0.0), In(1.0))
                .start(p.astern_thrust),
            );
            rows.push(
                parameter(
                    "astern_torque",
                    "1",
                    "Bollard torque astern as a fraction of ahead.",
                )
                .range(In(0.0), In(1.0))
                .start(p.astern_torque),
            );
        }
        Kind::Hull => {
            let (v, r) = design_point();
            rows.push(
                input(
                    "thrust",
                    "N",
                    "Thrust on the hull (connect the propeller's hull_thrust).",
                )
                .range(In(-1e8), In(1e8))
                .start(r),
            );
            rows.push(output("ship_speed", "m/s", "Ship speed through the water."));
            rows.push(output("resistance", "N", "Calm-water resistance c V|V|."));
            rows.push(
                parameter(
                    "mass",
                    "kg",
                    "Displacement mass (default 300 t: a fast patrol or crew vessel that 1 MW drives at \
                     18 kn).",
                )
                .range(In(1e3), In(1e10))
                .start(3.0e5),
            );
            rows.push(
                parameter(
                    "added_mass_fraction",
                    "1",
                    "Added mass in surge as a fraction of the mass.",
                )
                .range(In(0.0), In(1.0))
                .start(0.07),
            );
            rows.push(
                parameter(
                    "design_speed",
                    "m/s",
                    "Speed of the resistance design point.",
                )
                .range(In(0.1), In(100.0))
                .start(v),
            );
            rows.push(
                parameter("design_resistance", "N", "Resistance at the design speed.")
                    .range(In(1.0), In(1e9))
                    .start(r),
            );
            rows.push(
                parameter("initial_ship_speed", "m/s", "Ship speed at the start.")
                    .range(In(-100.0), In(100.0))
                    .start(v),
            );
        }
    }
    let _ = Un;
    rows.variables
}
