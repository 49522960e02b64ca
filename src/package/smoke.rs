//! The packager's smoke test of the library it ships: load it (dlopen, in this process) and ask
//! its `edgt_guid` for the GUID of the parameter file; it must equal the GUID of the rendered
//! description, or the FMU would pair a description with a binary built from other sources
//! (fmi2Instantiate would then refuse every instance).

use std::ffi::{CStr, CString, c_char, c_int};
use std::path::Path;

type GuidFn = unsafe extern "C" fn(*const c_char, *mut c_char, usize) -> c_int;

/// The GUID the library at `library` computes for `gearbox_toml`.
pub fn library_guid(library: &Path, gearbox_toml: &str) -> Result<String, String> {
    let path = CString::new(library.as_os_str().as_encoded_bytes())
        .map_err(|_| "the library path contains a NUL byte".to_string())?;
    let toml = CString::new(gearbox_toml)
        .map_err(|_| "the parameter text contains a NUL byte".to_string())?;
    // SAFETY: dlopen/dlsym/dlclose with valid C strings; the symbol is called with the
    // signature `edgt_guid` is exported with, and the handle outlives the call.
    unsafe {
        let handle = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        if handle.is_null() {
            let why = libc::dlerror();
            let why = if why.is_null() {
                "unknown error".to_string()
            } else {
                CStr::from_ptr(why).to_string_lossy().into_owned()
            };
            return Err(format!("cannot load it: {why}"));
        }
        let symbol = libc::dlsym(handle, c"edgt_guid".as_ptr());
        let result = if symbol.is_null() {
            Err("it does not export edgt_guid (a library of another version)".to_string())
        } else {
            let f: GuidFn = std::mem::transmute(symbol);
            let mut buffer = [0 as c_char; 64];
            let n = f(toml.as_ptr(), buffer.as_mut_ptr(), buffer.len());
            if n < 0 {
                Err("its edgt_guid refused the parameter file".to_string())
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
