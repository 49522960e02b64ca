//! What an FMU's resources hold, and the one place that tells a gearbox FMU from a partner's:
//! `partner.toml` makes a propulsion partner, `gearbox.toml` (with an optional
//! `model_identifier.txt`) the gearbox. fmi2Instantiate (through `load_model`), the packager and
//! the library's `edgt_resource_guid` all go through `Resources`.

#![forbid(unsafe_code)]

use super::core::description::valid_identifier;
use super::core::model::Model;
use super::core::uri::{UriError, resource_directory};
use super::gearbox::description::{Description, describe_as};
use super::gearbox::simulation::Slave;
use super::partner::{self, Kind, PARTNER_FILE, PartnerLoadError, PartnerSlave};
use crate::model::Gearbox;
use crate::model::assembly::AssemblyError;
use crate::model::params::ParamError;
use std::path::{Path, PathBuf};

/// Name of the gearbox parameter file inside `resources/`.
pub const GEARBOX_FILE: &str = "gearbox.toml";

/// Optional file inside `resources/` with the model identifier the FMU was packaged under when
/// it is not the one its design name gives (`edgt package --model-identifier`).
pub const IDENTIFIER_FILE: &str = "model_identifier.txt";

/// Why the resources of an FMU cannot be used: the location URI, the gearbox parameter file or
/// the partner file it holds.
#[derive(Debug, thiserror::Error)]
pub enum ResourceError {
    #[error(transparent)]
    Location(#[from] UriError),
    #[error("the {what} {path} is not a regular file")]
    NotRegularFile { what: &'static str, path: PathBuf },
    #[error("cannot read the {what} {path}: {source}")]
    Read {
        what: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("the gearbox parameter file {path} is not valid: {source}")]
    InvalidGearbox {
        path: PathBuf,
        #[source]
        source: ParamError,
    },
    #[error(
        "resources/{IDENTIFIER_FILE} holds '{identifier}', which is not a C identifier (letters, digits and '_', not starting with a digit, at most 64 characters)"
    )]
    InvalidIdentifier { identifier: String },
    #[error("the gearbox in {path} cannot be modelled: {source}")]
    Unmodellable {
        path: PathBuf,
        #[source]
        source: AssemblyError,
    },
    /// The resources hold `partner.toml` and it cannot be used.
    #[error(transparent)]
    Partner(#[from] PartnerLoadError),
    #[error(
        "'{name}' is not a resource file of this FMU (expected {GEARBOX_FILE} or {PARTNER_FILE})"
    )]
    UnknownFile { name: String },
}

/// The model an FMU's resources configure.
#[derive(Debug, Clone, PartialEq)]
pub enum Resources {
    /// `gearbox.toml` and the identifier of `model_identifier.txt`, if there is one.
    Gearbox {
        text: String,
        identifier: Option<String>,
    },
    /// `partner.toml`.
    Partner(Kind),
}

/// A regular file only: a FIFO or a device of that name would block fmi2Instantiate.
fn read_file(what: &'static str, path: PathBuf) -> Result<String, ResourceError> {
    match std::fs::metadata(&path) {
        Ok(m) if !m.is_file() => return Err(ResourceError::NotRegularFile { what, path }),
        _ => {}
    }
    std::fs::read_to_string(&path).map_err(|source| ResourceError::Read { what, path, source })
}

impl Resources {
    /// The resources of a directory: a partner if it holds `partner.toml`, the gearbox of
    /// `gearbox.toml` otherwise.
    pub fn read(dir: &Path) -> Result<Resources, ResourceError> {
        let partner_file = dir.join(PARTNER_FILE);
        if partner_file.exists() {
            let text = read_file("partner file", partner_file)?;
            return Resources::from_file(PARTNER_FILE, &text);
        }
        let text = read_file("gearbox parameter file", dir.join(GEARBOX_FILE))?;
        // Optional; when present it is read like the others (a FIFO of that name is refused).
        let identifier_file = dir.join(IDENTIFIER_FILE);
        let identifier = if identifier_file.exists() {
            Some(
                read_file("model identifier file", identifier_file)?
                    .trim()
                    .to_string(),
            )
        } else {
            None
        };
        Ok(Resources::Gearbox { text, identifier })
    }

    /// The resources one file makes, by its name (`gearbox.toml` or `partner.toml`).
    pub fn from_file(name: &str, text: &str) -> Result<Resources, ResourceError> {
        match name {
            GEARBOX_FILE => Ok(Resources::Gearbox {
                text: text.to_string(),
                identifier: None,
            }),
            PARTNER_FILE => Ok(Resources::Partner(partner::parse_kind(text)?)),
            _ => Err(ResourceError::UnknownFile { name: name.into() }),
        }
    }

    /// The model side of these resources (`path`: the gearbox file, for messages).
    pub fn model(&self, path: &Path) -> Result<Box<dyn Model>, ResourceError> {
        match self {
            Resources::Partner(kind) => Ok(Box::new(PartnerSlave::new(*kind))),
            Resources::Gearbox { text, identifier } => {
                let desc = describe_gearbox(text, identifier.as_deref(), path)?;
                Ok(Box::new(Slave::new(desc, text.clone())))
            }
        }
    }

    /// The GUID of the interface these resources give.
    pub fn guid(&self) -> Result<String, ResourceError> {
        match self {
            Resources::Partner(kind) => Ok(partner::describe(*kind).1),
            Resources::Gearbox { text, identifier } => {
                describe_gearbox(text, identifier.as_deref(), Path::new(GEARBOX_FILE))
                    .map(|d| d.guid)
            }
        }
    }
}

/// The interface of a gearbox parameter file under its identifier (`path`: for messages).
fn describe_gearbox(
    text: &str,
    identifier: Option<&str>,
    path: &Path,
) -> Result<Description, ResourceError> {
    let gb = Gearbox::from_toml_str(text, &[]).map_err(|source| ResourceError::InvalidGearbox {
        path: path.into(),
        source,
    })?;
    let identifier = match identifier {
        Some(id) if !valid_identifier(id) => {
            return Err(ResourceError::InvalidIdentifier {
                identifier: id.to_string(),
            });
        }
        Some(id) => id.to_string(),
        None => gb.model_identifier(),
    };
    describe_as(&gb, &identifier).map_err(|source| ResourceError::Unmodellable {
        path: path.into(),
        source,
    })
}

/// The model of an FMU's resources (fmi2Instantiate's loader): the message says why not.
pub fn load_model(resource_location: &str) -> Result<Box<dyn Model>, String> {
    let load = || -> Result<Box<dyn Model>, ResourceError> {
        let dir = resource_directory(resource_location)?;
        Resources::read(&dir)?.model(&dir.join(GEARBOX_FILE))
    };
    load().map_err(|e| e.to_string())
}
