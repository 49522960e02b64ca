//! The packager's smoke test of the library it ships: load it (dlopen, in this process) and ask
//! its `edgt_resource_guid` for the GUID of the resource file; it must equal the GUID of the rendered
//! description, or the FMU would pair a description with a binary built from other sources
//! (fmi2Instantiate would then refuse every instance).

use std::ffi::{CStr, CString, NulError, c_char, c_int};
use std::path::Path;

type GuidFn = unsafe extern "C" fn(*const c_char, *const c_char, *mut c_char, usize) -> c_int;

/// Why the library could not be asked for its GUID (the messages say "it" for the library,
/// which the caller names).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SmokeError {
    #[error("the library path contains a NUL byte")]
    PathHasNul {
        #[source]
        source: NulError,
    },
    #[error("the resource file's name or text contains a NUL byte")]
    TextHasNul {
        #[source]
        source: NulError,
    },
    /// dlopen failed; `reason` is dlerror's text.
    #[error("cannot load it: {reason}")]
    Load { reason: String },
    #[error("it does not export edgt_resource_guid (a library of another version)")]
    NoGuidSymbol,
    #[error("its edgt_resource_guid refused the resource file")]
    Refused,
}

/// The GUID the library at `library` computes for the resource file `file_name` holding `text`.
pub fn library_guid(library: &Path, file_name: &str, text: &str) -> Result<String, SmokeError> {
    let path = CString::new(library.as_os_str().as_encoded_bytes())
        .map_err(|source| SmokeError::PathHasNul { source })?;
    let name = CString::new(file_name).map_err(|source| SmokeError::TextHasNul { source })?;
    let toml = CString::new(text).map_err(|source| SmokeError::TextHasNul { source })?;
    // SAFETY: dlopen/dlsym/dlclose with valid C strings; the symbol is called with the
    // signature `edgt_resource_guid` is exported with, and the handle outlives the call.
    unsafe {
        let handle = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        if handle.is_null() {
            let why = libc::dlerror();
            let reason = if why.is_null() {
                "unknown error".to_string()
            } else {
                CStr::from_ptr(why).to_string_lossy().into_owned()
            };
            return Err(SmokeError::Load { reason });
        }
        let symbol = libc::dlsym(handle, c"edgt_resource_guid".as_ptr());
        let result = if symbol.is_null() {
            Err(SmokeError::NoGuidSymbol)
        } else {
            let f: GuidFn = std::mem::transmute(symbol);
            let mut buffer = [0 as c_char; 64];
            let n = f(
                name.as_ptr(),
                toml.as_ptr(),
                buffer.as_mut_ptr(),
                buffer.len(),
            );
            if n < 0 {
                Err(SmokeError::Refused)
            } else {
                Ok(CStr::from_ptr(buffer.as_ptr())
                    .to_string_lossy()
                    .into_owned())
            }
        };
        libc::dlclose(handle);
        result
    }
}
