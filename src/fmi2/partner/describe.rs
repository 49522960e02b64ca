//! modelDescription.xml and documentation/index.html of a partner.

use super::Kind;
use super::table::{Variable, table};
use crate::fmi2::core::description::{
    default_experiment, guid_of, header, log_categories, model_variables, unit_definitions, unknown,
};
use crate::fmi2::core::variable::Causality;
use crate::fmi2::core::xml::{Document, Tag};

/// Outputs that follow an input at once (direct feedthrough at a communication point).
fn feedthrough(kind: Kind, output: &str) -> &'static [&'static str] {
    match (kind, output) {
        (Kind::Propeller, _) => &["shaft_speed", "ship_speed", "immersion"],
        (Kind::Engine, "power" | "torque_limit" | "braking_limit") => &["shaft_speed"],
        _ => &[],
    }
}

/// The modelDescription.xml of a partner and its GUID (a hash of the text rendered without it).
pub fn describe(kind: Kind) -> (String, String) {
    // Rendered once per kind (every instantiation checks the GUID).
    static DESCRIPTIONS: super::PerKind<(String, String)> = super::PerKind::new();
    DESCRIPTIONS
        .get(kind, || {
            let guid = guid_of(&render(kind, ""));
            (render(kind, &guid), guid)
        })
        .clone()
}

fn render(kind: Kind, guid: &str) -> String {
    let vars = table(kind);
    let mut x = Document::new();
    header(&mut x, kind.model_identifier(), guid, kind.summary(), false);
    unit_definitions(&mut x, &vars);
    log_categories(&mut x);
    default_experiment(&mut x, 10.0, 0.001);
    model_variables(&mut x, &vars);
    let position = |name: &str| {
        vars.iter()
            .position(|v| v.name == name)
            .expect("own variable")
            + 1
    };
    let knowns: Vec<usize> = (0..vars.len())
        .filter(|&i| matches!(vars[i].causality, Causality::Input | Causality::Parameter))
        .map(|i| i + 1)
        .collect();
    x.open(Tag::new("ModelStructure"));
    x.open(Tag::new("Outputs"));
    for (i, v) in vars.iter().enumerate().filter(|(_, v)| v.is_output()) {
        let deps: Vec<usize> = feedthrough(kind, &v.name)
            .iter()
            .map(|n| position(n))
            .collect();
        unknown(&mut x, i + 1, &deps);
    }
    x.close();
    x.open(Tag::new("InitialUnknowns"));
    for (i, _) in vars.iter().enumerate().filter(|(_, v)| v.is_output()) {
        unknown(&mut x, i + 1, &knowns);
    }
    x.finish()
}

/// The variable names of a partner (for the OSP interface file and tests).
pub fn variable_names(kind: Kind) -> Vec<String> {
    table(kind).into_iter().map(|v| v.name).collect()
}

/// The variable table of a partner (value references are the positions).
pub fn variables(kind: Kind) -> Vec<Variable> {
    table(kind)
}
