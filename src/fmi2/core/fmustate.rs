//! FMU states: the object behind an `fmi2FMUstate` pointer and its serialized form (the
//! handles handed to the master are `states`').

#![forbid(unsafe_code)]
//!
//! Serialized layout (little-endian):
//!
//! ```text
//! magic "EDGTFMUS" | format version u32 | layout u64 | GUID length u32 | GUID bytes |
//! payload length u64 | payload (postcard: mode, clock, snapshot) | SHA-256 of everything before
//!
//! The layout word is the model's (`Model::layout`: a hash of the format version and the
//! declared schema of its snapshot type, every field's name and type), so a state written by a
//! build with another data layout is refused by name rather than misread, and a build that only
//! changes code or comments reads it.
//! ```
//!
//! postcard writes every f64 as its 8 bytes, so a state round-trips bit for bit and stepping on
//! from it is bit-identical. A state from another GUID (another gearbox file or build), another
//! format version, or with a wrong checksum is refused with a message.

use super::state_machine::Mode;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

const MAGIC: &[u8; 8] = b"EDGTFMUS";
pub const FORMAT_VERSION: u32 = 7;

/// The instance's times, alike for every model: fmi2SetupExperiment's start and stop, and the
/// end of the last successful step (fmi2LastSuccessfulTime).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Clock {
    pub start: f64,
    pub stop: Option<f64>,
    pub last_successful: f64,
}

impl Clock {
    /// Every time finite (a state's clock is checked before it is restored).
    pub fn is_finite(&self) -> bool {
        self.start.is_finite()
            && self.last_successful.is_finite()
            && self.stop.is_none_or(f64::is_finite)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Payload {
    mode: Mode,
    clock: Clock,
    snapshot: Vec<u8>,
}

/// Why a serialized FMU state is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StateDecodeError {
    #[error("the serialized FMU state is corrupted or not from this FMU: {len} bytes is too short")]
    TooShort { len: usize },
    #[error(
        "the serialized FMU state is corrupted or not from this FMU: it does not start with the EDGTFMUS marker"
    )]
    NoMarker,
    #[error(
        "the serialized FMU state is corrupted or not from this FMU: the SHA-256 checksum does not match"
    )]
    Checksum,
    #[error(
        "the serialized FMU state has format version {found}; this binary reads version {expected}"
    )]
    Version { found: u32, expected: u32 },
    #[error(
        "the serialized FMU state was written by a build with another data layout ({theirs:016x}; this \
         binary has {ours:016x})"
    )]
    Layout { theirs: u64, ours: u64 },
    #[error(
        "the serialized FMU state is corrupted or not from this FMU: the GUID length is out of range"
    )]
    GuidLength,
    #[error("the serialized FMU state is corrupted or not from this FMU: the GUID is not UTF-8")]
    GuidNotUtf8 {
        #[source]
        source: std::str::Utf8Error,
    },
    #[error(
        "the serialized FMU state belongs to another model (GUID {theirs}; this instance has GUID {ours})"
    )]
    OtherModel { theirs: String, ours: String },
    #[error(
        "the serialized FMU state is corrupted or not from this FMU: the payload length does not match"
    )]
    PayloadLength,
    #[error(
        "the serialized FMU state is corrupted or not from this FMU: cannot decode it ({source})"
    )]
    Payload {
        #[source]
        source: postcard::Error,
    },
    #[error(
        "the serialized FMU state is corrupted or not from this FMU: it records an error state"
    )]
    ErrorState,
}

/// The object an `fmi2FMUstate` points to: the instance mode and clock and the model's
/// encoded snapshot.
#[derive(Debug, Clone)]
pub struct FmuState {
    pub guid: String,
    pub layout: u64,
    pub mode: Mode,
    pub clock: Clock,
    pub snapshot: Vec<u8>,
}

impl FmuState {
    pub fn new(guid: &str, layout: u64, mode: Mode, clock: Clock, snapshot: Vec<u8>) -> FmuState {
        FmuState {
            guid: guid.to_string(),
            layout,
            mode,
            clock,
            snapshot,
        }
    }

    pub fn encode(&self) -> Vec<u8> {
        let payload = postcard::to_stdvec(&Payload {
            mode: self.mode,
            clock: self.clock,
            snapshot: self.snapshot.clone(),
        })
        .expect("postcard encodes plain data into a Vec");
        let mut out = Vec::with_capacity(payload.len() + self.guid.len() + 64);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&self.layout.to_le_bytes());
        out.extend_from_slice(&(self.guid.len() as u32).to_le_bytes());
        out.extend_from_slice(self.guid.as_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let sum = Sha256::digest(&out);
        out.extend_from_slice(&sum);
        out
    }

    /// Reads a serialized state of the model with this GUID and layout word.
    pub fn decode(bytes: &[u8], guid: &str, layout: u64) -> Result<FmuState, StateDecodeError> {
        use StateDecodeError as E;
        const HEAD: usize = 8 + 4 + 8 + 4;
        if bytes.len() < HEAD + 8 + 32 {
            return Err(E::TooShort { len: bytes.len() });
        }
        if &bytes[..8] != MAGIC {
            return Err(E::NoMarker);
        }
        let (body, sum) = bytes.split_at(bytes.len() - 32);
        if Sha256::digest(body).as_slice() != sum {
            return Err(E::Checksum);
        }
        let u32_at = |i: usize| u32::from_le_bytes(body[i..i + 4].try_into().expect("4 bytes"));
        let version = u32_at(8);
        if version != FORMAT_VERSION {
            return Err(E::Version {
                found: version,
                expected: FORMAT_VERSION,
            });
        }
        let theirs = u64::from_le_bytes(body[12..20].try_into().expect("8 bytes"));
        if theirs != layout {
            return Err(E::Layout {
                theirs,
                ours: layout,
            });
        }
        let guid_len = u32_at(20) as usize;
        let guid_end = HEAD
            .checked_add(guid_len)
            .filter(|&e| e + 8 <= body.len())
            .ok_or(E::GuidLength)?;
        let their_guid = std::str::from_utf8(&body[HEAD..guid_end])
            .map_err(|source| E::GuidNotUtf8 { source })?;
        if their_guid != guid {
            return Err(E::OtherModel {
                theirs: their_guid.to_string(),
                ours: guid.to_string(),
            });
        }
        let len = u64::from_le_bytes(body[guid_end..guid_end + 8].try_into().expect("8 bytes"));
        let payload = &body[guid_end + 8..];
        if len != payload.len() as u64 {
            return Err(E::PayloadLength);
        }
        let p: Payload = postcard::from_bytes(payload).map_err(|source| E::Payload { source })?;
        if matches!(p.mode, Mode::Error | Mode::Fatal) {
            return Err(E::ErrorState);
        }
        Ok(FmuState::new(guid, layout, p.mode, p.clock, p.snapshot))
    }
}
