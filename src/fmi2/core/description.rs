//! What every modelDescription.xml of this FMU family shares, written through the typed writer:
//! the root element, the CoSimulation capabilities, unit definitions, log categories, a
//! ScalarVariable from a table row, a ModelStructure entry, and the GUID (a hash of the
//! description itself). FMI 2.0 XSD element order: CoSimulation, UnitDefinitions,
//! LogCategories, DefaultExperiment, VendorAnnotations, ModelVariables, ModelStructure.

use super::logging::CATEGORIES;
use super::variable::{Causality, Initial, UNITS, VarType, Variability, Variable};
use super::xml::{Document, Tag};
use sha2::{Digest, Sha256};

/// A valid C identifier (the FMI standard requires one for modelIdentifier), at most 64 bytes.
pub fn valid_identifier(id: &str) -> bool {
    id.len() <= 64
        && id
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `{8-4-4-4-12}` from SHA-256 of the text (RFC 9562 version 8, variant 10).
pub fn guid_of(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let mut b = [0u8; 16];
    b.copy_from_slice(&digest[..16]);
    b[6] = (b[6] & 0x0f) | 0x80;
    b[8] = (b[8] & 0x3f) | 0x80;
    let h: String = b.iter().map(|x| format!("{x:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// A real number as xs:double, shortest text that reads back to the same bits.
pub fn real(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

pub fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

pub fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

/// `<fmiModelDescription ...>` (opened) and its `<CoSimulation .../>`.
pub fn header(
    doc: &mut Document,
    model_identifier: &str,
    guid: &str,
    description: &str,
    can_interpolate_inputs: bool,
) {
    let tool = format!("edgt {}", env!("CARGO_PKG_VERSION"));
    doc.open(
        Tag::new("fmiModelDescription")
            .attr("fmiVersion", "2.0")
            .attr("modelName", model_identifier)
            .attr("guid", guid)
            .attr("description", description)
            .attr("version", env!("CARGO_PKG_VERSION"))
            .attr("license", env!("CARGO_PKG_LICENSE"))
            .attr("generationTool", &tool)
            .attr("variableNamingConvention", "flat"),
    );
    let flag = |b: bool| if b { "true" } else { "false" };
    doc.empty(
        Tag::new("CoSimulation")
            .attr("modelIdentifier", model_identifier)
            .attr("needsExecutionTool", "false")
            .attr("canHandleVariableCommunicationStepSize", "true")
            .attr("canInterpolateInputs", flag(can_interpolate_inputs))
            .attr("maxOutputDerivativeOrder", "0")
            .attr("canRunAsynchronuously", "false")
            .attr("canBeInstantiatedOnlyOncePerProcess", "false")
            .attr("canNotUseMemoryManagementFunctions", "true")
            .attr("canGetAndSetFMUstate", "true")
            .attr("canSerializeFMUstate", "true")
            .attr("providesDirectionalDerivative", "false"),
    );
}

/// `<UnitDefinitions>` with the units of `UNITS` that the variables use.
pub fn unit_definitions<R>(doc: &mut Document, variables: &[Variable<R>]) {
    doc.open(Tag::new("UnitDefinitions"));
    for (name, exponents, displays) in UNITS
        .iter()
        .filter(|u| variables.iter().any(|v| v.unit == Some(u.0)))
    {
        doc.open(Tag::new("Unit").attr("name", name));
        let mut base = Tag::new("BaseUnit");
        for (label, e) in ["kg", "m", "s", "rad"].iter().zip(exponents) {
            if *e != 0 {
                base = base.attr(label, &e.to_string());
            }
        }
        doc.empty(base);
        for (d, factor) in displays.iter() {
            doc.empty(
                Tag::new("DisplayUnit")
                    .attr("name", d)
                    .attr("factor", &real(*factor)),
            );
        }
        doc.close();
    }
    doc.close();
}

/// `<LogCategories>` of the shared FMI layer.
pub fn log_categories(doc: &mut Document) {
    doc.open(Tag::new("LogCategories"));
    for c in CATEGORIES {
        doc.empty(
            Tag::new("Category")
                .attr("name", c.name())
                .attr("description", c.description()),
        );
    }
    doc.close();
}

/// `<DefaultExperiment startTime="0" .../>`.
pub fn default_experiment(doc: &mut Document, stop_time: f64, step_size: f64) {
    doc.empty(
        Tag::new("DefaultExperiment")
            .attr("startTime", "0")
            .attr("stopTime", &real(stop_time))
            .attr("stepSize", &real(step_size)),
    );
}

/// `<ModelVariables>`, each variable after a comment with its 1-based index.
pub fn model_variables<R>(doc: &mut Document, variables: &[Variable<R>]) {
    doc.open(Tag::new("ModelVariables"));
    for (i, v) in variables.iter().enumerate() {
        doc.comment(&format!(" index {} ", i + 1));
        scalar_variable(doc, v);
    }
    doc.close();
}

fn scalar_variable<R>(doc: &mut Document, v: &Variable<R>) {
    doc.open(
        Tag::new("ScalarVariable")
            .attr("name", &v.name)
            .attr("valueReference", &v.value_reference.to_string())
            .attr("description", &v.description)
            .attr("causality", causality(v.causality))
            .attr("variability", variability(v.variability))
            .attr_if("initial", v.initial.map(initial)),
    );
    let text = |x: Option<f64>, write: fn(f64) -> String| x.map(write);
    let element = match v.var_type {
        VarType::Real => Tag::new("Real")
            .attr_if("unit", v.unit)
            .attr_if("displayUnit", v.display_unit)
            .attr_if("min", text(v.min.value(), real).as_deref())
            .attr_if("max", text(v.max.value(), real).as_deref())
            .attr_if("start", text(v.start, real).as_deref()),
        VarType::Integer => {
            let whole = |x: f64| (x as i64).to_string();
            Tag::new("Integer")
                .attr_if("min", text(v.min.value(), whole).as_deref())
                .attr_if("max", text(v.max.value(), whole).as_deref())
                .attr_if("start", text(v.start, whole).as_deref())
        }
    };
    doc.empty(element);
    doc.close();
}

/// One `<Unknown>` of the ModelStructure: a 1-based index and the indices it depends on.
pub fn unknown(doc: &mut Document, index: usize, dependencies: &[usize]) {
    let list: Vec<String> = dependencies.iter().map(|d| d.to_string()).collect();
    let kinds = vec!["dependent"; dependencies.len()];
    doc.empty(
        Tag::new("Unknown")
            .attr("index", &index.to_string())
            .attr("dependencies", &list.join(" "))
            .attr("dependenciesKind", &kinds.join(" ")),
    );
}
