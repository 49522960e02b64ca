//! The gearbox's modelDescription.xml, rendered from its variable table (no empty lists, no time
//! variable, no timestamps; the parts every description shares are `core::description`).
//! VendorAnnotations carries a SHA-256 of the whole parameter set, so the GUID also covers the
//! gearbox fields that are not variables.
//!
//! The GUID is a hash of the description itself: SHA-256 of the XML rendered with `guid=""`,
//! its first 16 bytes formatted as a version-8 UUID `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}`.
//! fmi2Instantiate renders the description again from `resources/gearbox.toml` with the code
//! of the binary and compares the GUIDs, so an XML that does not belong to this binary and
//! parameter file is refused.

#![forbid(unsafe_code)]

use super::variables::{Table, Variable, table};
use crate::fmi2::core::description::{
    default_experiment, guid_of, header, log_categories, model_variables, unit_definitions, unknown,
};
use crate::fmi2::core::variable::{Causality, Initial, Variability};
use crate::fmi2::core::xml::{Document, Tag};
use crate::model::Gearbox;
use crate::model::kinematics::Ratios;
use sha2::{Digest, Sha256};

/// Default experiment written into the description [s].
pub const DEFAULT_STOP_TIME: f64 = 0.2;
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

/// A rendered interface: the table, its GUID and the XML text.
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    /// The model identifier: shared-library name, modelName and archive name.
    pub model_identifier: String,
    pub table: Table,
    pub guid: String,
    pub xml: String,
}

/// Table, XML and GUID of a gearbox (the table names the meshes and bearings of the assembled
/// train, so a gearbox that cannot be assembled has no description).
pub fn describe(gb: &Gearbox) -> Result<Description, crate::model::assembly::AssemblyError> {
    describe_as(gb, &gb.model_identifier())
}

/// Like `describe`, under an explicit model identifier (`edgt package --model-identifier`).
pub fn describe_as(
    gb: &Gearbox,
    model_identifier: &str,
) -> Result<Description, crate::model::assembly::AssemblyError> {
    let table = table(gb)?;
    let unsigned = render(&table, gb, "", model_identifier);
    let guid = guid_of(&unsigned);
    let xml = render(&table, gb, &guid, model_identifier);
    Ok(Description {
        model_identifier: model_identifier.to_string(),
        table,
        guid,
        xml,
    })
}

/// SHA-256 (hex) of the parsed parameter set in canonical form (JSON, fields in declaration
/// order, shortest round-trip floats): comments and layout of the file do not count.
pub fn gearbox_fingerprint(gb: &Gearbox) -> String {
    let canonical = serde_json::to_string(gb).expect("the gearbox serializes");
    Sha256::digest(canonical.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The model description text for a table (with the given GUID, empty for hashing).
pub fn render(table: &Table, gb: &Gearbox, guid: &str, model_identifier: &str) -> String {
    let vars = &table.variables;
    let ratio = Ratios::new(gb).overall;
    let summary = format!(
        "Marine encased differential gear train with journal-bearing planets: lumped-parameter dynamics \
         ({} DOF, N = {} differential planets, M = {} encased planets, overall ratio i = {:.6}), \
         generalized-alpha time integration.",
        19 + 3 * (gb.differential.planets + gb.encased.planets),
        gb.differential.planets,
        gb.encased.planets,
        ratio
    );
    let mut x = Document::new();
    header(&mut x, model_identifier, guid, &summary, true);
    unit_definitions(&mut x, vars);
    log_categories(&mut x);
    default_experiment(&mut x, DEFAULT_STOP_TIME, DEFAULT_STEP_SIZE);

    // The whole parameter set, also the fields that are not variables, so that the GUID changes
    // with any change of resources/gearbox.toml (comments aside).
    x.open(Tag::new("VendorAnnotations"));
    x.open(Tag::new("Tool").attr("name", "edgt"));
    x.empty(
        Tag::new("Gearbox")
            .attr("file", "resources/gearbox.toml")
            .attr("sha256", &gearbox_fingerprint(gb)),
    );
    x.close();
    x.close();
    model_variables(&mut x, vars);

    // Co-simulation dependencies are the direct feedthrough at a communication point: inputs
    // act on the state only through the next step, so only input_power (= input_torque ×
    // input_speed) and the static mesh forces (∝ input_torque) depend on an input there.
    let input_torque: Vec<usize> = positions(vars, |v| v.name == "input_torque");
    // Initial values: the static solution at t = 0 from the inputs and the parameters that
    // shape it; the running statistics start at 0 and depend on nothing.
    let initial_knowns: Vec<usize> = positions(vars, |v| {
        v.causality == Causality::Input
            || (v.causality == Causality::Parameter && v.affects_initial_outputs)
    });
    x.open(Tag::new("ModelStructure"));
    x.open(Tag::new("Outputs"));
    for i in positions(vars, Variable::is_output) {
        let direct: &[usize] = if direct_feedthrough(&vars[i - 1]) {
            &input_torque
        } else {
            &[]
        };
        unknown(&mut x, i, direct);
    }
    x.close();
    x.open(Tag::new("InitialUnknowns"));
    let named = |names: &[&str]| positions(vars, |v| names.contains(&v.name.as_str()));
    let speed = named(&["initial_speed"]);
    let torque = named(&["input_torque"]);
    let power = named(&["input_torque", "initial_speed"]);
    for i in positions(vars, |v| {
        v.initial == Some(Initial::Calculated)
            && (v.is_output() || v.causality == Causality::CalculatedParameter)
    }) {
        let v = &vars[i - 1];
        let deps: &[usize] = match v.name.as_str() {
            // The start has no elastic velocity, and the angles count from 0.
            "input_speed" | "output_speed" | "input_speed_mean" | "output_speed_mean" => &speed,
            "input_angle" | "output_angle" => &[],
            "input_power" => &power,
            n if n.starts_with("static_mesh_force_") => &torque,
            // Statistics and flags start at 0; calculated parameters are constants of the file.
            _ if v.variability == Variability::Discrete
                || v.causality == Causality::CalculatedParameter =>
            {
                &[]
            }
            // Everything else is the static solution.
            _ => &initial_knowns,
        };
        unknown(&mut x, i, deps);
    }
    x.finish()
}

/// Outputs computed from the current input torque itself, not only through the state.
fn direct_feedthrough(v: &Variable) -> bool {
    v.name == "input_power" || v.name.starts_with("static_mesh_force_")
}

/// 1-based positions (ModelStructure indices) of the variables that match.
fn positions(vars: &[Variable], keep: impl Fn(&Variable) -> bool) -> Vec<usize> {
    vars.iter()
        .enumerate()
        .filter(|(_, v)| keep(v))
        .map(|(i, _)| i + 1)
        .collect()
}
