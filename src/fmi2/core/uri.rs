//! `fmuResourceLocation`: the URI fmi2Instantiate is given, as a directory of this machine.

use std::path::PathBuf;

/// Why a resource location is not a directory of this machine.
#[derive(Debug, thiserror::Error)]
pub enum UriError {
    #[error(
        "fmuResourceLocation = '{uri}' is not usable: not a file: URI (expected a file URI such as file:///path/to/resources)"
    )]
    NotFileUri { uri: String },
    #[error(
        "fmuResourceLocation = '{uri}' is not usable: the host '{host}' is not this machine (expected a file URI such as file:///path/to/resources)"
    )]
    ForeignHost { uri: String, host: String },
    #[error(
        "fmuResourceLocation = '{uri}' is not usable: the path is not absolute (expected a file URI such as file:///path/to/resources)"
    )]
    RelativePath { uri: String },
    #[error(
        "fmuResourceLocation = '{uri}' is not usable: the decoded path is not UTF-8 (expected a file URI such as file:///path/to/resources)"
    )]
    NotUtf8 {
        uri: String,
        #[source]
        source: std::string::FromUtf8Error,
    },
}

/// `fmuResourceLocation` → directory: `file:///abs`, `file:/abs` or `file://localhost/abs`,
/// percent-decoded.
pub fn resource_directory(uri: &str) -> Result<PathBuf, UriError> {
    let rest = match uri.get(..5) {
        Some(s) if s.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(UriError::NotFileUri { uri: uri.into() }),
    };
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority: empty or localhost.
        let (host, path) = after.split_at(after.find('/').unwrap_or(after.len()));
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(UriError::ForeignHost {
                uri: uri.into(),
                host: host.into(),
            });
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(UriError::RelativePath { uri: uri.into() });
    }
    let mut bytes = Vec::with_capacity(path.len());
    let raw = path.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        // %XX is decoded; a '%' not followed by two hex digits is taken literally (masters
        // that do not encode the path pass it so).
        let hex = (raw[i] == b'%')
            .then(|| raw.get(i + 1..i + 3))
            .flatten()
            .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
            .and_then(|h| u8::from_str_radix(std::str::from_utf8(h).ok()?, 16).ok());
        if let Some(byte) = hex {
            bytes.push(byte);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    let text = String::from_utf8(bytes).map_err(|source| UriError::NotUtf8 {
        uri: uri.into(),
        source,
    })?;
    // file:///C:/dir on Windows.
    #[cfg(windows)]
    let text = match text.as_bytes() {
        [b'/', d, b':', ..] if d.is_ascii_alphabetic() => text[1..].to_string(),
        _ => text,
    };
    Ok(PathBuf::from(text))
}
