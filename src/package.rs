//! The `.fmu` writer: one zip archive with
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/EncasedDifferentialGearbox.so   (a copy of the built cdylib libedgt.so)
//! documentation/index.html
//! resources/gearbox.toml                           (the parameter file, verbatim)
//! ```
//!
//! Deterministic: the same gearbox text and library give the same bytes (fixed entry order,
//! timestamps 1980-01-01 00:00, permissions 0644/0755, deflate).

use crate::fmi2::MODEL_IDENTIFIER;
use crate::fmi2::description::{Description, describe, documentation_html};
use crate::fmi2::instance::GEARBOX_FILE;
use crate::model::Gearbox;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// File name of the archive written into the output directory.
pub const FMU_FILE: &str = "EncasedDifferentialGearbox.fmu";

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PackageError {
    #[error("gearbox parameter file: {0}")]
    Gearbox(String),
    #[error("library {path}: {reason}")]
    Library { path: String, reason: String },
    #[error("cannot write {path}: {reason}")]
    Io { path: String, reason: String },
}

/// The interface (table, GUID, XML) of a gearbox parameter text.
pub fn describe_gearbox(gearbox_toml: &str) -> Result<(Gearbox, Description), PackageError> {
    let gb = Gearbox::from_toml_str(gearbox_toml, &[])
        .map_err(|e| PackageError::Gearbox(e.to_string()))?;
    let desc = describe(&gb).map_err(PackageError::Gearbox)?;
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
    let needle = b"fmi2Instantiate";
    if !bytes.windows(needle.len()).any(|w| w == needle) {
        return Err(err(
            "does not contain fmi2Instantiate: not the edgt cdylib (build it with cargo build --release)".into(),
        ));
    }
    Ok(bytes)
}

/// Writes `out_dir/EncasedDifferentialGearbox.fmu` and returns its path.
pub fn package(
    gearbox_toml: &str,
    library: &Path,
    out_dir: &Path,
) -> Result<PathBuf, PackageError> {
    let (gb, desc) = describe_gearbox(gearbox_toml)?;
    let so = read_library(library)?;
    // The library must render the same interface: its GUID for this file equals ours.
    let theirs = crate::fmi2::smoke::library_guid(library, gearbox_toml).map_err(|reason| {
        PackageError::Library {
            path: library.display().to_string(),
            reason,
        }
    })?;
    if theirs != desc.guid {
        return Err(PackageError::Library {
            path: library.display().to_string(),
            reason: format!(
                "it computes the GUID {theirs} for this parameter file, this packager {}: it was built from \
                 other sources (rebuild both with cargo build --release)",
                desc.guid
            ),
        });
    }
    let io = |path: &Path, e: &dyn std::fmt::Display| PackageError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    std::fs::create_dir_all(out_dir).map_err(|e| io(out_dir, &e))?;
    let target = out_dir.join(FMU_FILE);
    let partial = out_dir.join(format!("{FMU_FILE}.partial"));
    let doc = documentation_html(&desc, &gb);
    let entries: [(String, &[u8], u32); 4] = [
        ("modelDescription.xml".into(), desc.xml.as_bytes(), 0o644),
        (
            format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
            &so,
            0o755,
        ),
        ("documentation/index.html".into(), doc.as_bytes(), 0o644),
        (
            format!("resources/{GEARBOX_FILE}"),
            gearbox_toml.as_bytes(),
            0o644,
        ),
    ];
    let write = || -> Result<(), Box<dyn std::error::Error>> {
        let file = std::fs::File::create(&partial)?;
        let mut zip = ZipWriter::new(std::io::BufWriter::new(file));
        for (name, data, mode) in &entries {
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
        return Err(io(&target, &e));
    }
    std::fs::rename(&partial, &target).map_err(|e| io(&target, &e))?;
    Ok(target)
}
