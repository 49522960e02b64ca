//! The variables of each partner as data: one static list of rows per kind, in value-reference
//! order. A row's description is a template (`{cap_seconds}`) filled in when the table is built;
//! its start value is a small function (the defaults come from the reference gearbox and the
//! design point). `table` expands the rows of one kind.
//!
//! Ranges of connected variables agree: every output that feeds an input of the chain
//! (OspSystemStructure.xml) declares a range inside that input's, and the partner keeps it (by
//! construction for the engine, by a refusal where the physics could leave it: the propeller's
//! forces at an extreme operating point, the hull's speed under an extreme thrust).

use super::{Kind, RATED_POWER, RATED_SPEED, design_point, propeller_defaults, reference_ratio};
use crate::fmi2::chain::{MAX_MEAN_SPEED, MAX_TORQUE};
use crate::fmi2::core::variable::{self, Bound, Causality, Variability, fill};
use Bound::{Inclusive as In, Unbounded as Un};

/// What a partner variable is: the partners read and write their variables by name, so the
/// role is the causality alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PartnerRole {
    Input,
    Parameter,
    Output,
}

impl variable::Role for PartnerRole {
    fn causality(&self) -> (Causality, Variability) {
        match self {
            PartnerRole::Input => (Causality::Input, Variability::Continuous),
            PartnerRole::Parameter => (Causality::Parameter, Variability::Fixed),
            PartnerRole::Output => (Causality::Output, Variability::Continuous),
        }
    }
}

/// A variable of a partner's table.
pub type Variable = variable::Variable<PartnerRole>;
type Rows = variable::Rows<PartnerRole>;
type Row = variable::Row<PartnerRole>;

/// Largest |ship speed| [m/s] (about 190 kn): the hull's output and the propeller's input.
pub const MAX_SHIP_SPEED: f64 = 100.0;
/// Largest |thrust| [N]: the propeller's outputs and the hull's input.
pub const MAX_THRUST: f64 = 1e8;
/// Default most internal steps of 1 ms per fmi2DoStep of the engine and the hull (10⁴ s of
/// simulated time, a fraction of a second of computing).
pub const DEFAULT_MAX_INTERNAL_STEPS: f64 = 1e7;

// The engine's parameter ranges that bound its torque.
const MAX_RATED_POWER: f64 = 1e8;
const MIN_RATED_SPEED: f64 = 1.0;
const MAX_LIMIT_FRACTION: f64 = 3.0;
const MAX_FRICTION_FRACTION: f64 = 0.5;
const MAX_STARTER_TORQUE: f64 = 1e7;

/// The largest torque any in-range engine delivers [N·m]: its limit curve at most 3 × the
/// largest rated torque, 1e8 W at 1 rad/s (inside the gearbox's input_torque range).
const ENGINE_MAX_TORQUE: f64 = {
    let rated = MAX_RATED_POWER / MIN_RATED_SPEED;
    (MAX_LIMIT_FRACTION * rated)
        .max(MAX_FRICTION_FRACTION * rated)
        .max(MAX_STARTER_TORQUE)
};

/// [`ENGINE_MAX_TORQUE`]: the engine's torque range.
pub fn engine_max_torque() -> f64 {
    ENGINE_MAX_TORQUE
}

pub(super) fn table(kind: Kind) -> Vec<Variable> {
    // Built once per kind: the defaults come from the reference gearbox and a bisection for
    // the design point, and every instantiation needs the table.
    static TABLES: super::PerKind<Vec<Variable>> = super::PerKind::new();
    TABLES.get(kind, || expand(specs(kind))).clone()
}

/// The rows of a kind, in value-reference order. New variables go at the end, so that every
/// earlier value reference stays.
fn specs(kind: Kind) -> &'static [Spec] {
    match kind {
        Kind::Engine => ENGINE,
        Kind::Propeller => PROPELLER,
        Kind::Hull => HULL,
    }
}

/// Rows made into variables, value references in order.
fn expand(specs: &[Spec]) -> Vec<Variable> {
    let words = words();
    let mut rows = Rows::default();
    for spec in specs {
        let text = fill(spec.text, &words);
        let mut row = match spec.unit {
            Some(unit) => Row::real(spec.name, unit, spec.role, text),
            None => Row::integer(spec.name, spec.role, text),
        };
        row = row.range(spec.range.0, spec.range.1);
        if let Some(start) = spec.start {
            row = row.start(start());
        }
        if spec.rpm {
            row = row.rpm();
        }
        if let Some(v) = spec.variability {
            row = row.variability(v);
        }
        rows.push(row);
    }
    rows.variables
}

/// The words a description may use.
fn words() -> [(&'static str, String); 1] {
    [(
        "cap_seconds",
        format!("{}", DEFAULT_MAX_INTERNAL_STEPS * 1e-3),
    )]
}

/// One variable of a partner, as data.
struct Spec {
    name: &'static str,
    /// `None`: an Integer variable.
    unit: Option<&'static str>,
    role: PartnerRole,
    /// A template: its `{word}`s are filled in from [`words`].
    text: &'static str,
    range: (Bound, Bound),
    /// Inputs and parameters.
    start: Option<fn() -> f64>,
    /// Shown in r/min.
    rpm: bool,
    /// Other than the role's default (continuous for inputs and outputs, fixed for parameters).
    variability: Option<Variability>,
}

/// A Real variable without range or start.
const fn real(
    role: PartnerRole,
    name: &'static str,
    unit: &'static str,
    text: &'static str,
) -> Spec {
    Spec {
        name,
        unit: Some(unit),
        role,
        text,
        range: (Un, Un),
        start: None,
        rpm: false,
        variability: None,
    }
}

const fn input(name: &'static str, unit: &'static str, text: &'static str) -> Spec {
    real(PartnerRole::Input, name, unit, text)
}

const fn output(name: &'static str, unit: &'static str, text: &'static str) -> Spec {
    real(PartnerRole::Output, name, unit, text)
}

const fn parameter(name: &'static str, unit: &'static str, text: &'static str) -> Spec {
    real(PartnerRole::Parameter, name, unit, text)
}

/// An Integer variable without range or start.
const fn integer(role: PartnerRole, name: &'static str, text: &'static str) -> Spec {
    Spec {
        unit: None,
        ..real(role, name, "1", text)
    }
}

impl Spec {
    const fn range(self, lo: Bound, hi: Bound) -> Spec {
        Spec {
            range: (lo, hi),
            ..self
        }
    }

    const fn start(self, start: fn() -> f64) -> Spec {
        Spec {
            start: Some(start),
            ..self
        }
    }

    const fn rpm(self) -> Spec {
        Spec { rpm: true, ..self }
    }

    const fn discrete(self) -> Spec {
        Spec {
            variability: Some(Variability::Discrete),
            ..self
        }
    }
}

/// The cap on the work of one fmi2DoStep (the gearbox's rule): a step needing more internal
/// steps is refused before it starts.
const MAX_INTERNAL_STEPS: Spec = integer(
    PartnerRole::Parameter,
    "max_internal_steps",
    "Most internal steps (of at most 1 ms) one fmi2DoStep may take: a longer communication \
     step is refused with fmi2Error before it starts (the default allows {cap_seconds} s).",
)
.range(In(1.0), In(1e8))
.start(|| DEFAULT_MAX_INTERNAL_STEPS);

static ENGINE: &[Spec] = &[
    input(
        "shaft_speed",
        "rad/s",
        "Speed of the shaft behind the reversing gear (feed back the gearbox's input_speed_mean).",
    )
    .rpm()
    .range(In(-MAX_MEAN_SPEED), In(MAX_MEAN_SPEED))
    .start(|| RATED_SPEED),
    input(
        "speed_set_point",
        "rad/s",
        "Governor speed set-point: positive ahead, negative astern (the reversing gear \
         engages the other clutch once the shaft has slowed below reversing_speed), 0 neutral.",
    )
    .rpm()
    .range(In(-1e4), In(1e4))
    .start(|| RATED_SPEED),
    integer(
        PartnerRole::Input,
        "run",
        "1 = fuel on (the starter cranks below the firing speed), 0 = stopped.",
    )
    .discrete()
    .range(In(0.0), In(1.0))
    .start(|| 1.0),
    output(
        "torque",
        "N.m",
        "Torque the engine delivers to the shaft (positive ahead): between the braking and \
         the torque limit in the engaged gear's sense, 0 in neutral.",
    )
    .range(In(-ENGINE_MAX_TORQUE), In(ENGINE_MAX_TORQUE)),
    output("power", "W", "torque * shaft_speed.").range(
        In(-ENGINE_MAX_TORQUE * MAX_MEAN_SPEED),
        In(ENGINE_MAX_TORQUE * MAX_MEAN_SPEED),
    ),
    output(
        "torque_limit",
        "N.m",
        "Smoke/torque limit at the current shaft speed.",
    )
    .range(In(0.0), In(ENGINE_MAX_TORQUE)),
    output(
        "braking_limit",
        "N.m",
        "Largest braking torque through the engaged gear with the fuel cut (friction and \
         pumping of the motored engine; 0 in neutral).",
    )
    .range(In(0.0), In(ENGINE_MAX_TORQUE)),
    integer(
        PartnerRole::Output,
        "gear",
        "Reversing gear: 1 ahead, 0 neutral (declutched), -1 astern.",
    )
    .discrete()
    .range(In(-1.0), In(1.0)),
    output(
        "governor_integral",
        "N.m",
        "The governor's integral term (in the engaged gear's sense; 0 in neutral).",
    ),
    parameter("rated_power", "W", "Rated power.")
        .range(In(1e3), In(MAX_RATED_POWER))
        .start(|| RATED_POWER),
    parameter("rated_speed", "rad/s", "Rated speed.")
        .rpm()
        .range(In(MIN_RATED_SPEED), In(1e4))
        .start(|| RATED_SPEED),
    parameter(
        "governor_gain",
        "N.m.s/rad",
        "Proportional gain K_p of the PI governor.",
    )
    .range(In(0.0), In(1e8))
    .start(|| 200.0),
    parameter(
        "governor_integral_time",
        "s",
        "Integral time T_i of the PI governor.",
    )
    .range(In(1e-3), In(1e3))
    .start(|| 0.75),
    parameter(
        "rack_time_constant",
        "s",
        "Fuel-rack (torque build-up) time constant.",
    )
    .range(In(1e-4), In(10.0))
    .start(|| 0.05),
    parameter(
        "torque_limit_standstill",
        "1",
        "Torque limit at zero speed as a fraction of the rated torque.",
    )
    .range(In(0.0), In(MAX_LIMIT_FRACTION))
    .start(|| 0.4),
    parameter(
        "torque_limit_60",
        "1",
        "Torque limit at 60 % of the rated speed, fraction of the rated torque.",
    )
    .range(In(0.0), In(MAX_LIMIT_FRACTION))
    .start(|| 1.0),
    parameter(
        "torque_limit_rated",
        "1",
        "Torque limit at and above the rated speed, fraction of the rated torque.",
    )
    .range(In(0.0), In(MAX_LIMIT_FRACTION))
    .start(|| 1.1),
    parameter(
        "friction_torque",
        "1",
        "Braking torque of the motored engine with the fuel cut (friction and pumping), \
         fraction of the rated torque: the most a diesel brakes the shaft (reached at the \
         firing speed, zero at standstill).",
    )
    .range(In(0.0), In(MAX_FRICTION_FRACTION))
    .start(|| super::FRICTION_TORQUE),
    parameter(
        "starter_torque",
        "N.m",
        "Starter-motor torque below the firing speed.",
    )
    .range(In(0.0), In(MAX_STARTER_TORQUE))
    .start(|| 0.3 * (RATED_POWER / RATED_SPEED)),
    parameter(
        "firing_speed",
        "rad/s",
        "Speed above which the engine fires.",
    )
    .rpm()
    .range(In(0.0), In(1e4))
    .start(|| 0.12 * RATED_SPEED),
    parameter(
        "reversing_speed",
        "rad/s",
        "Shaft speed below which the reversing gear engages the clutch against the shaft's \
         rotation (above it a reversal waits in neutral while the propeller slows the shaft).",
    )
    .rpm()
    .range(In(0.0), In(1e4))
    .start(|| super::REVERSING_SPEED_FRACTION * RATED_SPEED),
    parameter(
        "reversing_delay",
        "s",
        "Longest time the reversing gear waits in neutral before it engages the set-point's \
         clutch against a shaft still turning faster than reversing_speed (the clutch then slips \
         and brakes the shaft).",
    )
    .range(In(0.0), In(1e3))
    .start(|| super::REVERSING_DELAY),
    MAX_INTERNAL_STEPS,
];

static PROPELLER: &[Spec] = &[
    input(
        "shaft_speed",
        "rad/s",
        "Propeller shaft speed (feed back the gearbox's output_speed_mean).",
    )
    .rpm()
    .range(In(-MAX_MEAN_SPEED), In(MAX_MEAN_SPEED))
    .start(|| RATED_SPEED / reference_ratio()),
    input("ship_speed", "m/s", "Ship speed through the water.")
        .range(In(-MAX_SHIP_SPEED), In(MAX_SHIP_SPEED))
        .start(|| design_point().0),
    input(
        "immersion",
        "1",
        "Immersed fraction: 1 fully immersed, 0 out of the water (emergence in waves).",
    )
    .range(In(0.0), In(1.0))
    .start(|| 1.0),
    output(
        "torque",
        "N.m",
        "Torque the propeller takes from the shaft (positive against ahead rotation); an \
         operating point beyond the range (the gearbox's load_torque range) is refused.",
    )
    .range(In(-MAX_TORQUE), In(MAX_TORQUE)),
    output(
        "thrust",
        "N",
        "Propeller thrust (positive ahead); an operating point beyond the range is refused.",
    )
    .range(In(-MAX_THRUST), In(MAX_THRUST)),
    output(
        "hull_thrust",
        "N",
        "Thrust the hull sees, thrust*(1 - thrust_deduction).",
    )
    .range(In(-MAX_THRUST), In(MAX_THRUST)),
    output("advance_ratio", "1", "Advance ratio J = V_a/(n D)."),
    output("power", "W", "torque * shaft_speed."),
    parameter("diameter", "m", "Propeller diameter D.")
        .range(In(0.1), In(20.0))
        .start(|| propeller_defaults().diameter),
    parameter(
        "pitch_ratio",
        "1",
        "Pitch ratio P/D (B-series regression: 0.5 to 1.4).",
    )
    .range(In(0.5), In(1.4))
    .start(|| propeller_defaults().series.pitch_ratio),
    parameter(
        "blade_area_ratio",
        "1",
        "Expanded blade-area ratio A_E/A_0 (0.30 to 1.05).",
    )
    .range(In(0.3), In(1.05))
    .start(|| propeller_defaults().series.blade_area_ratio),
    integer(
        PartnerRole::Parameter,
        "blades",
        "Number of blades Z (2 to 7).",
    )
    .range(In(2.0), In(7.0))
    .start(|| propeller_defaults().series.blades),
    parameter(
        "wake_fraction",
        "1",
        "Taylor wake fraction w: V_a = V (1 - w).",
    )
    .range(In(0.0), In(0.6))
    .start(|| propeller_defaults().wake_fraction),
    parameter("thrust_deduction", "1", "Thrust deduction fraction t.")
        .range(In(0.0), In(0.5))
        .start(|| propeller_defaults().thrust_deduction),
    parameter(
        "relative_rotative_efficiency",
        "1",
        "Relative rotative efficiency eta_R (torque = open-water torque / eta_R).",
    )
    .range(In(0.8), In(1.2))
    .start(|| propeller_defaults().relative_rotative_efficiency),
    parameter("water_density", "kg/m3", "Density of the water.")
        .range(In(900.0), In(1100.0))
        .start(|| propeller_defaults().water_density),
    parameter(
        "astern_thrust",
        "1",
        "Bollard thrust astern as a fraction of ahead.",
    )
    .range(In(0.0), In(1.0))
    .start(|| propeller_defaults().astern_thrust),
    parameter(
        "astern_torque",
        "1",
        "Bollard torque astern as a fraction of ahead.",
    )
    .range(In(0.0), In(1.0))
    .start(|| propeller_defaults().astern_torque),
];

static HULL: &[Spec] = &[
    input(
        "thrust",
        "N",
        "Thrust on the hull (connect the propeller's hull_thrust).",
    )
    .range(In(-MAX_THRUST), In(MAX_THRUST))
    .start(|| design_point().1),
    output(
        "ship_speed",
        "m/s",
        "Ship speed through the water; a step that would take it beyond the range (the \
         propeller's ship_speed range) fails.",
    )
    .range(In(-MAX_SHIP_SPEED), In(MAX_SHIP_SPEED)),
    output("resistance", "N", "Calm-water resistance c V|V|."),
    parameter(
        "mass",
        "kg",
        "Displacement mass (default 300 t: a fast patrol or crew vessel that 1 MW drives at \
         18 kn).",
    )
    .range(In(1e3), In(1e10))
    .start(|| 3.0e5),
    parameter(
        "added_mass_fraction",
        "1",
        "Added mass in surge as a fraction of the mass.",
    )
    .range(In(0.0), In(1.0))
    .start(|| 0.07),
    parameter(
        "design_speed",
        "m/s",
        "Speed of the resistance design point.",
    )
    .range(In(0.1), In(MAX_SHIP_SPEED))
    .start(|| design_point().0),
    parameter("design_resistance", "N", "Resistance at the design speed.")
        .range(In(1.0), In(1e9))
        .start(|| design_point().1),
    parameter("initial_ship_speed", "m/s", "Ship speed at the start.")
        .range(In(-MAX_SHIP_SPEED), In(MAX_SHIP_SPEED))
        .start(|| design_point().0),
    MAX_INTERNAL_STEPS,
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Every template word of every kind's rows is filled in (a word `fill` does not know stays
    /// visible, so the check can fail), and each name is a kind's once.
    #[test]
    fn every_template_is_filled() {
        assert!(fill("{no_such_word}", &words()).contains('{'));
        for kind in Kind::ALL {
            let vars = table(kind);
            assert_eq!(vars.len(), specs(kind).len());
            for (i, v) in vars.iter().enumerate() {
                assert!(
                    !v.name.contains(['{', '}']) && !v.description.contains(['{', '}']),
                    "{kind:?} {}: {}",
                    v.name,
                    v.description
                );
                assert_eq!(v.value_reference as usize, i);
                assert_eq!(
                    vars.iter().filter(|w| w.name == v.name).count(),
                    1,
                    "{kind:?} {}",
                    v.name
                );
            }
        }
    }
}
