//! `edgt package`: writes the FMI 2.0 Co-Simulation FMU `<model identifier>.fmu` (e.g.
//! `EncasedDifferentialGearbox.fmu` for the reference gearbox) and its OSP-IS
//! `<model identifier>_OspModelDescription.xml`, with `--partners` also the
//! propulsion partners `Engine.fmu`, `Propeller.fmu`, `Hull.fmu` (each with its OSP file), or
//! with `--description-only` just `modelDescription.xml` (how the checked-in design card at the
//! top of the repository is regenerated: `edgt package --description-only --out .`).

use crate::cli::Failure;
use crate::cli::options::{DEFAULT_CONFIG, PackageArgs};
use crate::cli::output::Output;
use crate::fmi2::core::osp;
use crate::fmi2::partner::Kind;
use crate::model::Gearbox;
use crate::model::params::REFERENCE_TOML;
use crate::package::{describe_gearbox, package as write_fmu, package_partner};
use serde_json::json;
use std::path::{Path, PathBuf};

fn fail(message: String) -> Failure {
    Failure { message, status: 1 }
}

/// The parameter text: the file, or the built-in reference when the default path is absent.
fn gearbox_text(config: &Path) -> Result<String, Failure> {
    if config.as_os_str() == DEFAULT_CONFIG && !config.exists() {
        return Ok(REFERENCE_TOML.to_string());
    }
    std::fs::read_to_string(config).map_err(|e| {
        fail(format!(
            "cannot read parameter file {}: {e}",
            config.display()
        ))
    })
}

/// `libedgt.so` next to the running executable (target/release/edgt → target/release/libedgt.so).
fn default_library() -> Result<PathBuf, Failure> {
    let exe = std::env::current_exe()
        .map_err(|e| fail(format!("cannot locate the edgt executable: {e}")))?;
    Ok(exe
        .parent()
        .map(|d| d.join("libedgt.so"))
        .unwrap_or_else(|| PathBuf::from("libedgt.so")))
}

/// Warnings for what a design leaves to the defaults that the FMU then carries: no `[rating]`
/// (its start values and documentation), no `name` (the reference's model identifier).
fn default_warnings(toml: &str, gb: &Gearbox, explicit_identifier: bool) -> Vec<String> {
    let mut notes = vec![];
    if gb.rating.is_none() {
        let r = gb.rating();
        notes.push(format!(
            "the gearbox file has no [rating]: the FMU starts at and documents the default rating {} kW at {} r/min \
             (initial_speed, the torques' start values, max_speed); give [rating] power and input_speed_rpm",
            r.power / 1e3,
            r.input_speed_rpm
        ));
    }
    if let Some(name) = gb.name.as_deref().filter(|n| n.contains('-'))
        && !explicit_identifier
    {
        notes.push(format!(
            "the design name \"{name}\" has '-', which the model identifier {} writes as '_': a design named \
             \"{}\" would get the same identifier and its FMU could not be loaded beside this one",
            gb.model_identifier(),
            name.replace('-', "_")
        ));
    }
    if gb.name.is_none() && !explicit_identifier && toml != REFERENCE_TOML {
        notes.push(format!(
            "the gearbox file has no name: the FMU takes the reference gearbox's model identifier {}, so it cannot \
             be loaded beside another unnamed design; add name = \"MyDesign\" at the top of the file (model \
             identifier {}_MyDesign) or pass --model-identifier",
            gb.model_identifier(),
            gb.model_identifier()
        ));
    }
    notes
}

/// The design name in an FMU that `edgt package` wrote (its resources/gearbox.toml), if any.
fn packaged_design_name(fmu: &Path) -> Option<Option<String>> {
    let file = std::fs::File::open(fmu).ok()?;
    let mut zip = zip::ZipArchive::new(file).ok()?;
    let mut entry = zip
        .by_name(&format!(
            "resources/{}",
            crate::fmi2::resources::GEARBOX_FILE
        ))
        .ok()?;
    let mut text = String::new();
    std::io::Read::read_to_string(&mut entry, &mut text).ok()?;
    let tree: toml::Value = toml::from_str(&text).ok()?;
    Some(
        tree.get("name")
            .and_then(|n| n.as_str())
            .map(str::to_string),
    )
}

/// Refuses to overwrite the FMU of another design that has the same model identifier (names
/// that differ only by '-' and '_').
fn check_identifier_clash(out: &Path, id: &str, gb: &Gearbox) -> Result<(), Failure> {
    let existing = out.join(format!("{id}.fmu"));
    match packaged_design_name(&existing) {
        Some(Some(other)) if Some(&other) != gb.name.as_ref() => Err(fail(format!(
            "{} holds the design \"{other}\", whose model identifier {id} is also this design's (\"{}\"): names \
             that differ only by '-' and '_' are the same identifier, and the FMUs could not be loaded side by side; \
             rename one of the designs (or pass --model-identifier)",
            existing.display(),
            gb.name.as_deref().unwrap_or("")
        ))),
        _ => Ok(()),
    }
}

pub fn package(a: &PackageArgs) -> Result<Output, Failure> {
    let toml = gearbox_text(&a.config)?;
    let (gb, desc) = describe_gearbox(&toml, a.model_identifier.as_deref())?;
    let id = desc.model_identifier.clone();
    let notes = default_warnings(&toml, &gb, a.model_identifier.is_some());
    if a.description_only {
        std::fs::create_dir_all(&a.out)
            .map_err(|e| fail(format!("cannot create {}: {e}", a.out.display())))?;
        let path = a.out.join("modelDescription.xml");
        std::fs::write(&path, &desc.xml)
            .map_err(|e| fail(format!("cannot write {}: {e}", path.display())))?;
        return Ok(Output {
            text: format!("{}\n", path.display()),
            json: json!({
                "model_description": path.display().to_string(),
                "guid": desc.guid,
                "model_identifier": id,
            }),
            notes,
            status: 0,
        });
    }
    let library = match &a.library {
        Some(p) => p.clone(),
        None => default_library()?,
    };
    if !library.exists() {
        return Err(fail(format!(
            "the FMU library {} does not exist: build it with cargo build --release (or pass --library PATH)",
            library.display()
        )));
    }
    if a.model_identifier.is_none() {
        check_identifier_clash(&a.out, &id, &gb)?;
    }
    let fmu = write_fmu(&toml, &library, &a.out, a.model_identifier.as_deref())?;
    let osp_of = |fmu: &Path, id: &str| fmu.with_file_name(osp::file_name(id));
    let mut text = format!("{}\n{}\n", fmu.display(), osp_of(&fmu, &id).display());
    let mut partners = Vec::new();
    if a.partners {
        for kind in Kind::ALL {
            let id = kind.model_identifier();
            let path = package_partner(kind, &library, &a.out)?;
            let osp_path = osp_of(&path, id);
            text.push_str(&format!("{}\n{}\n", path.display(), osp_path.display()));
            partners.push(json!({
                "fmu": path.display().to_string(),
                "osp_model_description": osp_path.display().to_string(),
                "guid": crate::fmi2::partner::describe(kind).1,
                "model_identifier": id,
            }));
        }
    }
    Ok(Output {
        text,
        json: json!({
            "fmu": fmu.display().to_string(),
            "osp_model_description": osp_of(&fmu, &id).display().to_string(),
            "guid": desc.guid,
            "model_identifier": id,
            "partners": partners,
        }),
        notes,
        status: 0,
    })
}
