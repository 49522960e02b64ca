//! FMU states: the object behind an `fmi2FMUstate` pointer and its serialized form (the
//! pointers themselves are `ffi::registry`'s).

#![forbid(unsafe_code)]
//!
//! Serialized layout (little-endian):
//!
//! ```text
//! magic "EDGTFMUS" | format version u32 | layout u64 | GUID length u32 | GUID bytes |
//! payload length u64 | payload (postcard: mode + Snapshot) | SHA-256 of everything before
//!
//! The layout word is the model's (`Model::layout`, a hash of the sources that define its saved
//! types), so a state written by a build with another data layout is refused by name rather
//! than misread.
//! ```
//!
//! postcard writes every f64 as its 8 bytes, so a state round-trips bit for bit and stepping on
//! from it is bit-identical. A state from another GUID (another gearbox file or build), another
//! format version, or with a wrong checksum is refused with a message.

use super::state_machine::Mode;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

const MAGIC: &[u8; 8] = b"EDGTFMUS";
pub const FORMAT_VERSION: u32 = 3;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Payload {
    mode: Mode,
    snapshot: Vec<u8>,
}

/// The object an `fmi2FMUstate` points to: the instance mode and the model's encoded snapshot.
#[derive(Debug, Clone)]
pub struct FmuState {
    pub guid: String,
    pub layout: u64,
    pub mode: Mode,
    pub snapshot: Vec<u8>,
}

impl FmuState {
    pub fn new(guid: &str, layout: u64, mode: Mode, snapshot: Vec<u8>) -> FmuState {
        FmuState {
            guid: guid.to_string(),
            layout,
            mode,
            snapshot,
        }
    }

    pub fn encode(&self) -> Vec<u8> {
        let payload = postcard::to_stdvec(&Payload {
            mode: self.mode,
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
    pub fn decode(bytes: &[u8], guid: &str, layout: u64) -> Result<FmuState, String> {
        const HEAD: usize = 8 + 4 + 8 + 4;
        let corrupted = |why: &str| {
            format!("the serialized FMU state is corrupted or not from this FMU: {why}")
        };
        if bytes.len() < HEAD + 8 + 32 {
            return Err(corrupted(&format!("{} bytes is too short", bytes.len())));
        }
        if &bytes[..8] != MAGIC {
            return Err(corrupted("it does not start with the EDGTFMUS marker"));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 32);
        if Sha256::digest(body).as_slice() != sum {
            return Err(corrupted("the SHA-256 checksum does not match"));
        }
        let u32_at = |i: usize| u32::from_le_bytes(body[i..i + 4].try_into().expect("4 bytes"));
        let version = u32_at(8);
        if version != FORMAT_VERSION {
            return Err(format!(
                "the serialized FMU state has format version {version}; this binary reads version {FORMAT_VERSION}"
            ));
        }
        let theirs = u64::from_le_bytes(body[12..20].try_into().expect("8 bytes"));
        if theirs != layout {
            return Err(format!(
                "the serialized FMU state was written by a build with another data layout ({theirs:016x}; this \
                 binary has {layout:016x})"
            ));
        }
        let guid_len = u32_at(20) as usize;
        let guid_end = HEAD
            .checked_add(guid_len)
            .filter(|&e| e + 8 <= body.len())
            .ok_or_else(|| corrupted("the GUID length is out of range"))?;
        let their_guid = std::str::from_utf8(&body[HEAD..guid_end])
            .map_err(|_| corrupted("the GUID is not UTF-8"))?;
        if their_guid != guid {
            return Err(format!(
                "the serialized FMU state belongs to another model (GUID {their_guid}; this instance has GUID {guid})"
            ));
        }
        let len = u64::from_le_bytes(body[guid_end..guid_end + 8].try_into().expect("8 bytes"));
        let payload = &body[guid_end + 8..];
        if len != payload.len() as u64 {
            return Err(corrupted("the payload length does not match"));
        }
        let p: Payload = postcard::from_bytes(payload)
            .map_err(|e| corrupted(&format!("cannot decode it ({e})")))?;
        if matches!(p.mode, Mode::Error | Mode::Fatal) {
            return Err(corrupted("it records an error state"));
        }
        Ok(FmuState::new(guid, layout, p.mode, p.snapshot))
    }
}
