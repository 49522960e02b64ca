//! Reading a gearbox parameter file: TOML text (with `path=value` overrides) through the schema
//! of the declared fields (`model::params`), the values the file leaves out (`model::derive`),
//! then the conditions between fields (`model::checks`). Every problem of a pass is reported, in
//! file order, with its line. `Gearbox::set` writes one field of a read gearbox by its typed
//! path, with the same check and message as an override of that field.

use super::declare::{FieldPath, FieldValue, Slot, Table};
use super::params::{Gearbox, ParamError, Problems, REFERENCE_TOML};
use super::schema::{self, Locator, Problem};
use std::path::Path;

/// A study file given where a gearbox file belongs: none of a gearbox's tables, and a study's
/// keys. One problem that says what the file is, in place of a line for every field.
fn study_file_problem(tree: &toml::Value, at: &Locator) -> Option<Problem> {
    let table = tree.as_table()?;
    let gearbox_keys = ["model", "differential", "encased", "carrier", "couplings"];
    let study_keys = [
        "vary", "speed", "grid", "sample", "metrics", "solver", "gearbox", "plot",
    ];
    if gearbox_keys.iter().any(|k| table.contains_key(*k)) {
        return None;
    }
    let found: Vec<&str> = study_keys
        .iter()
        .copied()
        .filter(|k| table.contains_key(*k))
        .collect();
    (found.len() >= 2).then(|| {
        at.problem(
            "",
            format!(
                "this is a study file (it has {}), not a gearbox parameter file: run it with `edgt study FILE`; \
                 a study names its gearbox in `gearbox = \"...\"`",
                found.join(", ")
            ),
        )
    })
}

/// Parses an override value the way TOML would: integer, float, boolean, or else a string.
fn parse_override_value(text: &str) -> toml::Value {
    let text = text.trim();
    if let Ok(i) = text.parse::<i64>() {
        return toml::Value::Integer(i);
    }
    if let Ok(f) = text.parse::<f64>() {
        return toml::Value::Float(f);
    }
    // A list or an inline table, written as in the file: [1e-5, 0, 0].
    if (text.starts_with('[') || text.starts_with('{'))
        && let Ok(mut table) = toml::from_str::<toml::Table>(&format!("v = {text}"))
        && let Some(v) = table.remove("v")
    {
        return v;
    }
    match text {
        "true" => toml::Value::Boolean(true),
        "false" => toml::Value::Boolean(false),
        _ => toml::Value::String(text.trim_matches('"').to_string()),
    }
}

fn unknown_path(path: &str) -> ParamError {
    ParamError::UnknownPath {
        path: path.to_string(),
        suggestion: schema::nearest_path(Gearbox::FIELDS, path).filter(|best| best != path),
    }
}

/// Applies `path.to.field=value` to a parsed TOML tree; the path must exist in the tree or be a
/// field of the schema (e.g. an optional field the file leaves out).
pub fn apply_override(tree: &mut toml::Value, assignment: &str) -> Result<(), ParamError> {
    let (path, value) = assignment
        .split_once('=')
        .ok_or_else(|| ParamError::BadOverride(assignment.to_string()))?;
    let path = path.trim();
    if path.is_empty() {
        return Err(ParamError::BadOverride(assignment.to_string()));
    }
    // A field the file leaves out (an optional one, or one derived when absent) may be set when
    // the schema knows its path; its tables are created as needed.
    let known = schema::field_paths(Gearbox::FIELDS)
        .iter()
        .any(|p| p == path);
    let mut node = tree;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, key) in parts.iter().enumerate() {
        let table = node.as_table_mut().ok_or_else(|| unknown_path(path))?;
        if known && !table.contains_key(*key) {
            // A placeholder that the value replaces as typed (no float conversion).
            let empty = if i + 1 == parts.len() {
                toml::Value::Boolean(false)
            } else {
                toml::Value::Table(Default::default())
            };
            table.insert(key.to_string(), empty);
        }
        let child = table.get_mut(*key).ok_or_else(|| unknown_path(path))?;
        if i + 1 == parts.len() {
            if child.is_table() {
                return Err(ParamError::UnknownPath {
                    path: format!("{path} (a table, not a field)"),
                    suggestion: None,
                });
            }
            let mut new = parse_override_value(value);
            // An integer typed where the file holds a float stays a float.
            if let (toml::Value::Float(_), toml::Value::Integer(i)) = (&*child, &new) {
                new = toml::Value::Float(*i as f64);
            }
            *child = new;
            return Ok(());
        }
        node = child;
    }
    unreachable!("loop returns on the last path element")
}

impl Gearbox {
    /// Parses TOML text, applies overrides, validates: first every field (type and range, unknown
    /// and missing keys), then, if they are all valid, the conditions between fields. Every
    /// problem of a pass is reported, in file order, with its line.
    pub fn from_toml_str(text: &str, overrides: &[String]) -> Result<Gearbox, ParamError> {
        let mut tree: toml::Value =
            toml::from_str(text).map_err(|e| ParamError::Parse(e.to_string()))?;
        let mut at = Locator::of_text(text);
        for o in overrides {
            apply_override(&mut tree, o)?;
            if let Some((path, _)) = o.split_once('=') {
                at.mark_overridden(path.trim());
            }
        }
        Self::from_tree(tree, &at)
    }

    fn from_tree(mut tree: toml::Value, at: &Locator) -> Result<Gearbox, ParamError> {
        if let Some(problem) = study_file_problem(&tree, at) {
            return Err(ParamError::Invalid(Problems(vec![problem])));
        }
        let mut problems = vec![];
        schema::check(&tree, Gearbox::FIELDS, "", at, &mut problems);
        let derived = if problems.is_empty() {
            super::derive::fill(&mut tree, at, &mut problems)
        } else {
            vec![]
        };
        if problems.is_empty() {
            let mut gearbox: Gearbox = tree
                .try_into()
                .map_err(|e: toml::de::Error| ParamError::Parse(e.to_string()))?;
            gearbox.derived = derived;
            problems = gearbox.conditions(at);
            if problems.is_empty() {
                return Ok(gearbox);
            }
        }
        // File order: lines ascending, then overrides, then anything without a place.
        problems.sort_by_key(|p| p.origin);
        Err(ParamError::Invalid(Problems(problems)))
    }

    /// Reads a parameter file, applies overrides, validates.
    pub fn load(path: &Path, overrides: &[String]) -> Result<Gearbox, ParamError> {
        // A regular file only: reading a FIFO of that name would block.
        if let Ok(m) = std::fs::metadata(path)
            && !m.is_file()
        {
            return Err(ParamError::Io {
                path: path.display().to_string(),
                reason: "not a regular file".into(),
            });
        }
        let text = std::fs::read_to_string(path).map_err(|e| ParamError::Io {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::from_toml_str(&text, overrides)
    }

    /// The reference gearbox compiled into the library (identical to `gearboxes/reference.toml`).
    pub fn reference() -> Gearbox {
        Self::from_toml_str(REFERENCE_TOML, &[]).expect("the shipped reference gearbox is valid")
    }

    /// Checks every field against its range, then the conditions between fields.
    pub fn validate(&self) -> Result<(), ParamError> {
        let tree = toml::Value::try_from(self).map_err(|e| ParamError::Parse(e.to_string()))?;
        Self::from_tree(tree, &Locator::default()).map(|_| ())
    }

    /// Sets fields of a read gearbox by their typed paths (the FMU's parameters): each value is
    /// checked as an override of its field would be (type and range, the same messages), then
    /// the conditions between fields. On a problem the gearbox is left as it was. Values the
    /// load derived from the geometry (`derived`) stay as they were: a change of the geometry
    /// itself belongs in an override of the file (`from_toml_str`), which derives them anew.
    pub fn set_fields(&mut self, values: &[(FieldPath, FieldValue)]) -> Result<(), ParamError> {
        let mut at = Locator::default();
        let mut problems = vec![];
        for (path, value) in values {
            let dotted = path.dotted();
            at.mark_overridden(&dotted);
            let field = schema::field_at(Gearbox::FIELDS, path.keys())
                .ok_or_else(|| unknown_path(&dotted))?;
            schema::check_value(&value.to_toml(), field, &dotted, &at, &mut problems);
        }
        if !problems.is_empty() {
            return Err(ParamError::Invalid(Problems(problems)));
        }
        let mut changed = self.clone();
        for (path, value) in values {
            changed.write(*path, value)?;
        }
        let mut problems = changed.conditions(&at);
        if !problems.is_empty() {
            problems.sort_by_key(|p| p.origin);
            return Err(ParamError::Invalid(Problems(problems)));
        }
        *self = changed;
        Ok(())
    }

    /// Sets one field by its typed path, as `set_fields` does.
    pub fn set(&mut self, path: FieldPath, value: FieldValue) -> Result<(), ParamError> {
        self.set_fields(&[(path, value)])
    }

    /// Writes a checked value into the field at `path`.
    fn write(&mut self, path: FieldPath, value: &FieldValue) -> Result<(), ParamError> {
        let dotted = path.dotted();
        let Some((last, tables)) = path.keys().split_last() else {
            return Err(unknown_path(&dotted));
        };
        let mut table: &mut dyn Table = self;
        for key in tables {
            table = match table.slot(key) {
                Some(Slot::Table(inner)) => inner,
                _ => return Err(unknown_path(&dotted)),
            };
        }
        match (table.slot(last), value) {
            (Some(Slot::Real(field)), FieldValue::Real(v)) => *field = *v,
            (Some(Slot::OptionalReal(field)), FieldValue::Real(v)) => *field = Some(*v),
            (Some(Slot::Reals(field)), FieldValue::Reals(v)) => *field = Some(v.clone()),
            // The schema's check refuses a value of another type first.
            _ => {
                return Err(ParamError::Parse(format!(
                    "{dotted} does not take the value {value:?}"
                )));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::declare::FieldValue::{Real, Reals};

    /// The fields the FMU sets and others that feed no derived value, with a value in range
    /// (1 % off the reference's) and one outside every range.
    fn settable() -> Vec<FieldPath> {
        let p = &Gearbox::PATHS;
        let mut paths = vec![
            p.model.mesh_damping_ratio,
            p.model.support_damping_ratio,
            p.model.planet_spring_stiffness,
            p.model.carrier_spring_stiffness,
            p.model.min_journal_speed,
            p.model.max_eccentricity,
            p.carrier.mass,
            p.carrier.bearing.eccentricity,
            p.couplings.g2_inertia,
            p.couplings.r2_g2.tangential_stiffness,
            p.couplings.f2_h_shaft_stiffness,
        ];
        for s in [&p.differential, &p.encased] {
            paths.extend([
                s.error_amplitude,
                s.error_phase_deg,
                s.apex_stagger,
                s.sun.support_stiffness,
                s.ring.support_stiffness,
                s.planet_bearing.eccentricity,
                s.planet_bearing.clearance_ratio,
                s.planet_bearing.viscosity,
                s.planet_bearing.width,
            ]);
        }
        paths
    }

    /// A field's value in a gearbox, read through its `Table` view.
    fn real(gb: &mut Gearbox, path: FieldPath) -> f64 {
        let (last, tables) = path.keys().split_last().unwrap();
        let mut table: &mut dyn Table = gb;
        for key in tables {
            table = match table.slot(key) {
                Some(Slot::Table(t)) => t,
                _ => panic!("{path}"),
            };
        }
        match table.slot(last) {
            Some(Slot::Real(v)) => *v,
            _ => panic!("{path} is not a number"),
        }
    }

    #[test]
    fn setting_a_field_by_path_equals_the_override_of_its_text() {
        // The FMU's way (typed path) against the command line's (`--set path=value` text),
        // for values inside and outside the ranges: the same gearbox or the same message.
        let reference = Gearbox::reference();
        for path in settable() {
            let current = real(&mut reference.clone(), path);
            let nudged = if current == 0.0 { 1e-7 } else { current * 1.01 };
            for v in [nudged, -1e30, f64::NAN] {
                let by_text = Gearbox::from_toml_str(REFERENCE_TOML, &[format!("{path}={v:?}")]);
                let mut by_path = reference.clone();
                let set = by_path.set(path, Real(v));
                match (by_text, set) {
                    (Ok(a), Ok(())) => {
                        assert_eq!(a, by_path, "{path} = {v}");
                        assert_eq!(real(&mut by_path, path).to_bits(), v.to_bits());
                    }
                    (Err(a), Err(b)) => {
                        assert_eq!(a.to_string(), b.to_string(), "{path} = {v}");
                        // Left as it was.
                        assert_eq!(by_path, reference);
                    }
                    (a, b) => panic!("{path} = {v}: by text {a:?}, by path {b:?}"),
                }
            }
        }
    }

    #[test]
    fn a_list_is_set_whole_and_checked_like_the_file() {
        let paths = &Gearbox::PATHS.differential;
        let mut gb = Gearbox::reference();
        let planets = gb.differential.planets as usize;
        gb.set(paths.pin_radial_errors, Reals(vec![1e-5; planets]))
            .unwrap();
        assert_eq!(gb.differential.pin_radial_errors, Some(vec![1e-5; planets]));
        // One value too many: the file's condition between fields, named as an override.
        let e = gb
            .set(paths.pin_radial_errors, Reals(vec![0.0; planets + 1]))
            .unwrap_err()
            .to_string();
        let by_text = Gearbox::from_toml_str(
            REFERENCE_TOML,
            &[format!(
                "differential.pin_radial_errors=[{}]",
                vec!["0.0"; planets + 1].join(", ")
            )],
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, by_text);
        assert!(
            e.starts_with("override: differential.pin_radial_errors has"),
            "{e}"
        );
        // A number where a list belongs: the schema's message.
        let e = gb.set(paths.pin_radial_errors, Real(0.0)).unwrap_err();
        assert!(e.to_string().contains("is not a list"), "{e}");
        assert_eq!(gb.differential.pin_radial_errors, Some(vec![1e-5; planets]));
    }

    #[test]
    fn paths_name_the_fields_of_the_file() {
        let p = &Gearbox::PATHS;
        assert_eq!(
            p.encased.planet_bearing.viscosity.dotted(),
            "encased.planet_bearing.viscosity"
        );
        assert_eq!(p.model.gyroscopic.keys(), ["model", "gyroscopic"]);
        assert_ne!(p.differential.error_amplitude, p.encased.error_amplitude);
        // Every declared leaf is a field of the schema, and no other path is.
        let dotted = schema::field_paths(Gearbox::FIELDS);
        for path in settable() {
            assert!(dotted.contains(&path.dotted()), "{path}");
        }
        // name, rating 2, material 2, losses 5, model 9, two stages of 22 + 4 (sun) + 3
        // (planet) + 4 (ring) + 6 (bearing), carrier 2 + 6, couplings 6 + 4 × 2.
        assert_eq!(dotted.len(), 1 + 2 + 2 + 5 + 9 + 2 * 39 + 8 + 14);
    }
}
