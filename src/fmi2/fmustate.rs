//! FMU states: the in-memory object behind `fmi2FMUstate` and its serialized form.
//!
//! Serialized layout (little-endian):
//!
//! ```text
//! magic "EDGTFMUS" | format version u32 | GUID length u32 | GUID bytes |
//! payload length u64 | payload (postcard: mode + Snapshot) | SHA-256 of everything before
//! ```
//!
//! postcard writes every f64 as its 8 bytes, so a state round-trips bit for bit and stepping on
//! from it is bit-identical. A state from another GUID (another gearbox file or build), another
//! format version, or with a wrong checksum is refused with a message.

use super::instance::Mode;
use super::simulation::Snapshot;
use super::types::fmi2FMUstate;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

const MAGIC: &[u8; 8] = b"EDGTFMUS";
pub const FORMAT_VERSION: u32 = 2;
/// Marks a live in-memory state (cleared on free).
const STATE_MAGIC: u64 = 0x4544_4754_5354_4154; // "EDGTSTAT"

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Payload {
    mode: Mode,
    snapshot: Snapshot,
}

/// The object an `fmi2FMUstate` points to.
#[derive(Debug, Clone)]
pub struct FmuState {
    magic: u64,
    pub guid: String,
    pub mode: Mode,
    pub snapshot: Snapshot,
}

impl FmuState {
    pub fn new(guid: &str, mode: Mode, snapshot: Snapshot) -> FmuState {
        FmuState {
            magic: STATE_MAGIC,
            guid: guid.to_string(),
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
        out.extend_from_slice(&(self.guid.len() as u32).to_le_bytes());
        out.extend_from_slice(self.guid.as_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let sum = Sha256::digest(&out);
        out.extend_from_slice(&sum);
        out
    }

    /// Reads a serialized state of the model with this GUID.
    pub fn decode(bytes: &[u8], guid: &str) -> Result<FmuState, String> {
        const HEAD: usize = 8 + 4 + 4;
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
        let guid_len = u32_at(12) as usize;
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
        Ok(FmuState::new(guid, p.mode, p.snapshot))
    }
}

/// The state behind a pointer, after checking it is one of ours and of this model.
pub fn borrow<'a>(ptr: fmi2FMUstate, guid: &str) -> Result<&'a FmuState, String> {
    if ptr.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: a non-NULL FMUstate comes from fmi2GetFMUstate/fmi2DeSerializeFMUstate of this
    // library (the master's contract); the marker catches freed or foreign pointers.
    let state = unsafe { &*(ptr as *const FmuState) };
    if state.magic != STATE_MAGIC {
        return Err(
            "FMUstate does not point to an FMU state of this FMU (freed or foreign)".into(),
        );
    }
    if state.guid != guid {
        return Err(format!(
            "the FMU state belongs to another model (GUID {}; this instance has GUID {guid})",
            state.guid
        ));
    }
    Ok(state)
}

/// Writes a state into `*slot`: a new allocation if it is NULL, otherwise it reuses the state it
/// points to (FMI 2.0: "*FMUstate points to a previously returned FMUstate").
pub fn store(slot: &mut fmi2FMUstate, state: FmuState) -> Result<(), String> {
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(state)) as fmi2FMUstate;
        return Ok(());
    }
    // SAFETY: as in `borrow`.
    let existing = unsafe { &mut *(*slot as *mut FmuState) };
    if existing.magic != STATE_MAGIC {
        return Err("*FMUstate is neither NULL nor an FMU state of this FMU".into());
    }
    *existing = state;
    Ok(())
}

/// fmi2FreeFMUstate: NULL is ignored; `*slot` becomes NULL.
pub fn free(slot: &mut fmi2FMUstate) -> Result<(), String> {
    if slot.is_null() {
        return Ok(());
    }
    let ptr = *slot as *mut FmuState;
    // SAFETY: as in `borrow`; ownership returns to Rust once (the marker is cleared).
    unsafe {
        if (*ptr).magic != STATE_MAGIC {
            return Err(
                "*FMUstate is not an FMU state of this FMU (already freed or foreign)".into(),
            );
        }
        (*ptr).magic = 0;
        drop(Box::from_raw(ptr));
    }
    *slot = std::ptr::null_mut();
    Ok(())
}
