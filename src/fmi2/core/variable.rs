//! What an FMI variable is, whatever the model: type, causality, variability, initial, unit,
//! range, start and the model's own `role` (what the variable reads or writes), a builder that
//! hands out value references in order, the range check whose message names the variable and
//! the allowed range, and the units the models use. The gearbox's and the partners' tables
//! (`gearbox::variables`, `partner::table`) are rows of this.

use crate::numbers::number;

/// A model's own column of its variable table: what a variable reads or writes. Its causality
/// and default variability follow from it.
pub trait Role: Copy + PartialEq + std::fmt::Debug {
    fn causality(&self) -> (Causality, Variability);
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    /// Fixed by the gearbox file; computed, not set.
    CalculatedParameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// One end of the allowed range: what the XML's `min`/`max` say (inclusive, as FMI 2.0 defines
/// them) is exactly what `Variable::check` accepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    Unbounded,
    Inclusive(f64),
}

impl Bound {
    pub fn value(&self) -> Option<f64> {
        match *self {
            Bound::Unbounded => None,
            Bound::Inclusive(v) => Some(v),
        }
    }
}

/// A value refused by [`Variable::check`]: not finite or outside the variable's range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{name} = {}{} is outside the allowed range {range}; the value was not applied",
    number(*.value),
    unit_suffix(*.unit)
)]
pub struct RangeError {
    /// The variable's name.
    pub name: String,
    pub value: f64,
    /// The variable's unit, shown as " [unit]" after the value.
    pub unit: Option<&'static str>,
    /// The allowed range as [`Variable::range_text`] gives it ("0 <= value <= 1", ...).
    pub range: String,
}

fn unit_suffix(unit: Option<&'static str>) -> String {
    unit.map(|u| format!(" [{u}]")).unwrap_or_default()
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable<R> {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` for inputs (the schema forbids the attribute there).
    pub initial: Option<Initial>,
    pub var_type: VarType,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Bound,
    pub max: Bound,
    /// Start value (inputs and parameters); Integer starts are whole numbers.
    pub start: Option<f64>,
    /// What the model reads or writes for it.
    pub role: R,
    /// Whether the initial values of the outputs depend on this parameter (InitialUnknowns).
    pub affects_initial_outputs: bool,
}

impl<R> Variable<R> {
    /// "0 <= value <= 1", "value >= 0", "a finite value", …
    pub fn range_text(&self) -> String {
        let lo = match self.min {
            Bound::Unbounded => None,
            Bound::Inclusive(v) => Some(format!("{} <=", number(v))),
        };
        let hi = match self.max {
            Bound::Unbounded => None,
            Bound::Inclusive(v) => Some(format!("<= {}", number(v))),
        };
        let kind = match self.var_type {
            VarType::Real => "a finite value",
            VarType::Integer => "an integer",
        };
        match (lo, hi) {
            (None, None) => kind.to_string(),
            (Some(l), None) => format!("{l} value ({kind})"),
            (None, Some(h)) => format!("value {h} ({kind})"),
            (Some(l), Some(h)) => format!("{l} value {h}"),
        }
    }

    /// Checks a value against the type and range; the message names the variable and the
    /// allowed range.
    pub fn check(&self, value: f64) -> Result<(), RangeError> {
        let inside_lo = match self.min {
            Bound::Unbounded => true,
            Bound::Inclusive(v) => value >= v,
        };
        let inside_hi = match self.max {
            Bound::Unbounded => true,
            Bound::Inclusive(v) => value <= v,
        };
        if value.is_finite() && inside_lo && inside_hi {
            Ok(())
        } else {
            Err(RangeError {
                name: self.name.clone(),
                value,
                unit: self.unit,
                range: self.range_text(),
            })
        }
    }

    pub fn is_output(&self) -> bool {
        self.causality == Causality::Output
    }
}

/// Builder that hands out value references in order.
pub struct Rows<R> {
    pub variables: Vec<Variable<R>>,
}

pub struct Row<R> {
    name: String,
    description: String,
    causality: Causality,
    variability: Variability,
    var_type: VarType,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    min: Bound,
    max: Bound,
    start: Option<f64>,
    role: R,
    affects_initial_outputs: bool,
}

impl<R: Role> Row<R> {
    pub fn real(
        name: impl Into<String>,
        unit: &'static str,
        role: R,
        description: String,
    ) -> Row<R> {
        let (causality, variability) = role.causality();
        Row {
            name: name.into(),
            description,
            causality,
            variability,
            var_type: VarType::Real,
            unit: Some(unit),
            display_unit: None,
            min: Bound::Unbounded,
            max: Bound::Unbounded,
            start: None,
            role,
            affects_initial_outputs: true,
        }
    }

    pub fn integer(name: &str, role: R, description: String) -> Row<R> {
        Row {
            var_type: VarType::Integer,
            unit: None,
            ..Row::real(name, "1", role, description)
        }
    }

    pub fn range(mut self, min: Bound, max: Bound) -> Row<R> {
        self.min = min;
        self.max = max;
        self
    }

    pub fn start(mut self, v: f64) -> Row<R> {
        self.start = Some(v);
        self
    }

    pub fn rpm(mut self) -> Row<R> {
        self.display_unit = Some("rpm");
        self
    }

    pub fn variability(mut self, v: Variability) -> Row<R> {
        self.variability = v;
        self
    }

    /// Parameters that only steer the integration or the statistics: the initial outputs (the
    /// static solution at t = 0) do not depend on them.
    pub fn not_initial(mut self) -> Row<R> {
        self.affects_initial_outputs = false;
        self
    }
}

impl<R: Role> Default for Rows<R> {
    fn default() -> Rows<R> {
        Rows {
            variables: Vec::new(),
        }
    }
}

impl<R: Role> Rows<R> {
    pub fn push(&mut self, r: Row<R>) {
        let initial = match r.causality {
            Causality::Input => None,
            Causality::Parameter => Some(Initial::Exact),
            Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
        };
        let value_reference = self.variables.len() as u32;
        self.variables.push(Variable {
            name: r.name,
            value_reference,
            description: r.description,
            causality: r.causality,
            variability: r.variability,
            initial,
            var_type: r.var_type,
            unit: r.unit,
            display_unit: r.display_unit,
            min: r.min,
            max: r.max,
            start: r.start,
            role: r.role,
            affects_initial_outputs: r.affects_initial_outputs,
        });
    }
}

/// A row template (name or description) with its `{word}`s filled in from `words`; a word not
/// among them stays as written, for the tables' tests to find.
pub fn fill(template: &str, words: &[(&'static str, String)]) -> String {
    let mut s = template.to_string();
    for (key, value) in words {
        s = s.replace(&format!("{{{key}}}"), value);
    }
    s
}

/// A unit: name, base-unit exponents (kg, m, s, rad), display units (name, factor).
pub type UnitDefinition = (&'static str, [i32; 4], &'static [(&'static str, f64)]);

/// Every unit the variables use.
pub const UNITS: &[UnitDefinition] = &[
    ("1", [0, 0, 0, 0], &[]),
    ("m", [0, 1, 0, 0], &[]),
    ("s", [0, 0, 1, 0], &[]),
    ("rad", [0, 0, 0, 1], &[]),
    ("rad/s", [0, 0, -1, 1], &[("rpm", 9.549296585513721)]),
    ("N", [1, 1, -2, 0], &[]),
    ("N.m", [1, 2, -2, 0], &[]),
    ("N/m", [1, 0, -2, 0], &[]),
    ("W", [1, 2, -3, 0], &[]),
    ("Pa.s", [1, -1, -1, 0], &[]),
    ("kg.m2", [1, 2, 0, 0], &[]),
    ("kg", [1, 0, 0, 0], &[]),
    ("m/s", [0, 1, -1, 0], &[]),
    ("kg/m3", [1, -3, 0, 0], &[]),
    ("N.m.s/rad", [1, 2, -1, -1], &[]),
];
