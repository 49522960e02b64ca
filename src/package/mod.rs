//! The `.fmu` writer: one zip archive with
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/<id>.so                 (a copy of the built cdylib libedgt.so)
//! documentation/index.html                 (with the design data of the packaged gearbox)
//! documentation/model.md                   (the theory manual, docs/model.md)
//! resources/gearbox.toml                   (the parameter file, verbatim)
//! resources/model_identifier.txt           (only for an explicit --model-identifier)
//! ```
//!
//! and beside it `<id>_OspModelDescription.xml` (OSP-IS ports). The model identifier `<id>` is
//! `EncasedDifferentialGearbox` for an unnamed design (the reference gearbox) and
//! `EncasedDifferentialGearbox_<name>` for a file with `name = "<name>"`. The
//! propulsion partners (`Engine.fmu`, `Propeller.fmu`, `Hull.fmu`) are the same library under
//! their own model identifier with `resources/partner.toml` naming the model.
//!
//! Deterministic: the same gearbox text and library give the same bytes (fixed entry order,
//! timestamps 1980-01-01 00:00, permissions 0644/0755, deflate).

pub mod documentation;
pub mod elf;
#[allow(unsafe_code, reason = "dlopen of the library the packager ships")]
pub mod smoke;

use crate::fmi2::core::description::valid_identifier;
use crate::fmi2::core::osp;
use crate::fmi2::gearbox::description::{Description, describe, describe_as};
use crate::fmi2::partner::{self, Kind, PARTNER_FILE};
use crate::fmi2::resources::{GEARBOX_FILE, IDENTIFIER_FILE};
use crate::model::Gearbox;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The theory manual, shipped in every FMU's documentation folder.
pub const THEORY_MANUAL: &str = include_str!("../../docs/model.md");

/// File name of the reference gearbox's archive (a named design's is `<model identifier>.fmu`).
pub const FMU_FILE: &str = "EncasedDifferentialGearbox.fmu";

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PackageError {
    #[error("gearbox parameter file: {0}")]
    Gearbox(String),
    #[error(
        "--model-identifier = '{0}' is not a C identifier: letters, digits and '_', not starting with a digit, at most 64 characters"
    )]
    Identifier(String),
    #[error("library {path}: {reason}")]
    Library { path: String, reason: String },
    #[error("cannot write {path}: {reason}")]
    Io { path: String, reason: String },
}

/// The interface (table, GUID, XML) of a gearbox parameter text, under its design's model
/// identifier or the one given.
pub fn describe_gearbox(
    gearbox_toml: &str,
    model_identifier: Option<&str>,
) -> Result<(Gearbox, Description), PackageError> {
    let gb = Gearbox::from_toml_str(gearbox_toml, &[])
        .map_err(|e| PackageError::Gearbox(e.to_string()))?;
    let id = match model_identifier {
        Some(id) if !valid_identifier(id) => {
            return Err(PackageError::Identifier(id.to_string()));
        }
        Some(id) => id.to_string(),
        None => gb.model_identifier(),
    };
    let desc = describe_as(&gb, &id).map_err(|e| PackageError::Gearbox(e.to_string()))?;
    Ok((gb, desc))
}

/// Reads the cdylib and checks that it is an ELF shared object carrying the FMI functions.
fn read_library(library: &Path) -> Result<Vec<u8>, PackageError> {
    let err = |reason: String| PackageError::Library {
        path: library.display().to_string(),
        reason,
    };
    let bytes = std::fs::read(library).map_err(|e| err(format!("{e}")))?;
    if !bytes.starts_with(b"\x7fELF") {
        return Err(err("not an ELF shared library".into()));
    }
    if let Some(python) = elf::dynamic_symbols(&bytes)
        .as_deref()
        .and_then(elf::python_extension)
    {
        return Err(err(python.to_string()));
    }
    let needle = b"fmi2Instantiate";
    if !bytes.windows(needle.len()).any(|w| w == needle) {
        return Err(err(
            "does not contain fmi2Instantiate: not the edgt cdylib (build it with cargo build --release)".into(),
        ));
    }
    Ok(bytes)
}

/// The library must render the same interface: the GUID it computes for this resource text
/// (a gearbox file or a partner file) equals ours.
fn check_library_guid(
    library: &Path,
    file_name: &str,
    text: &str,
    guid: &str,
) -> Result<(), PackageError> {
    let err = |reason: String| PackageError::Library {
        path: library.display().to_string(),
        reason,
    };
    // PackageError::Library carries its reason as text.
    let theirs = smoke::library_guid(library, file_name, text).map_err(|e| err(e.to_string()))?;
    if theirs != guid {
        return Err(err(format!(
            "it computes the GUID {theirs} for this resource file, this packager {guid}: it was built from \
             other sources (rebuild both with cargo build --release)"
        )));
    }
    Ok(())
}

fn io_error(path: &Path, e: &dyn std::fmt::Display) -> PackageError {
    PackageError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}

/// Writes `out_dir/<model_identifier>.fmu` (through a `.partial` file, renamed when complete)
/// and the OSP-IS description beside it.
fn write_fmu(
    out_dir: &Path,
    model_identifier: &str,
    entries: &[(String, &[u8], u32)],
    osp_text: &str,
) -> Result<PathBuf, PackageError> {
    std::fs::create_dir_all(out_dir).map_err(|e| io_error(out_dir, &e))?;
    let target = out_dir.join(format!("{model_identifier}.fmu"));
    let partial = out_dir.join(format!("{model_identifier}.fmu.partial"));
    let write = || -> Result<(), Box<dyn std::error::Error>> {
        let file = std::fs::File::create(&partial)?;
        let mut zip = ZipWriter::new(std::io::BufWriter::new(file));
        for (name, data, mode) in entries {
            let options = SimpleFileOptions::default()
                .compression_method(CompressionMethod::Deflated)
                .last_modified_time(DateTime::default())
                .unix_permissions(*mode);
            zip.start_file(name.as_str(), options)?;
            zip.write_all(data)?;
        }
        zip.finish()?.flush()?;
        Ok(())
    };
    if let Err(e) = write() {
        let _ = std::fs::remove_file(&partial);
        return Err(io_error(&target, &e));
    }
    std::fs::rename(&partial, &target).map_err(|e| io_error(&target, &e))?;
    let osp_path = out_dir.join(osp::file_name(model_identifier));
    std::fs::write(&osp_path, osp_text).map_err(|e| io_error(&osp_path, &e))?;
    Ok(target)
}

/// Writes `out_dir/<model identifier>.fmu` (`EncasedDifferentialGearbox.fmu` for the reference
/// gearbox, `EncasedDifferentialGearbox_<name>.fmu` for a named design, or the identifier given)
/// and its `<model identifier>_OspModelDescription.xml`; returns the path of the `.fmu`.
pub fn package(
    gearbox_toml: &str,
    library: &Path,
    out_dir: &Path,
    model_identifier: Option<&str>,
) -> Result<PathBuf, PackageError> {
    let (gb, desc) = describe_gearbox(gearbox_toml, model_identifier)?;
    let so = read_library(library)?;
    // The library renders the design's own identifier; an explicit one is recorded in the
    // resources, where the library reads it at fmi2Instantiate.
    let own = describe(&gb).map_err(|e| PackageError::Gearbox(e.to_string()))?;
    check_library_guid(library, GEARBOX_FILE, gearbox_toml, &own.guid)?;
    let id = desc.model_identifier.clone();
    let doc = documentation::gearbox_html(&desc, &gb);
    let mut entries: Vec<(String, &[u8], u32)> = vec![
        ("modelDescription.xml".into(), desc.xml.as_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), &so, 0o755),
        ("documentation/index.html".into(), doc.as_bytes(), 0o644),
        (
            "documentation/model.md".into(),
            THEORY_MANUAL.as_bytes(),
            0o644,
        ),
        (
            format!("resources/{GEARBOX_FILE}"),
            gearbox_toml.as_bytes(),
            0o644,
        ),
    ];
    let id_line = format!("{id}\n");
    if id != gb.model_identifier() {
        entries.push((
            format!("resources/{IDENTIFIER_FILE}"),
            id_line.as_bytes(),
            0o644,
        ));
    }
    write_fmu(
        out_dir,
        &id,
        &entries,
        &osp::render(&crate::fmi2::gearbox::PORTS),
    )
}

/// Writes the propulsion partner `out_dir/<Engine|Propeller|Hull>.fmu` and its OSP-IS
/// description; returns the path of the `.fmu`.
pub fn package_partner(
    kind: Kind,
    library: &Path,
    out_dir: &Path,
) -> Result<PathBuf, PackageError> {
    let so = read_library(library)?;
    let text = kind.resource_text();
    let (xml, guid) = partner::describe(kind);
    check_library_guid(library, PARTNER_FILE, &text, &guid)?;
    let id = kind.model_identifier();
    let doc = documentation::partner_html(kind, &guid);
    let entries: [(String, &[u8], u32); 5] = [
        ("modelDescription.xml".into(), xml.as_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), &so, 0o755),
        ("documentation/index.html".into(), doc.as_bytes(), 0o644),
        (
            "documentation/model.md".into(),
            THEORY_MANUAL.as_bytes(),
            0o644,
        ),
        (format!("resources/{PARTNER_FILE}"), text.as_bytes(), 0o644),
    ];
    write_fmu(out_dir, id, &entries, &osp::render(partner::ports(kind)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_python_extension_module_is_refused_before_it_is_loaded() {
        let dir = std::env::temp_dir().join(format!("edgt-package-python-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let library = dir.join("libedgt.so");
        let symbols = [
            ("fmi2Instantiate", true),
            ("PyInit__native", true),
            ("PyExc_TypeError", false),
        ];
        std::fs::write(&library, elf::tests::elf_with(&symbols)).unwrap();
        let e = package(crate::model::params::REFERENCE_TOML, &library, &dir, None).unwrap_err();
        std::fs::remove_dir_all(&dir).unwrap();
        let PackageError::Library { reason, .. } = &e else {
            panic!("{e}")
        };
        assert!(
            reason.starts_with("a Python extension module")
                && reason.contains("cargo build --release"),
            "{e}"
        );
    }
}
