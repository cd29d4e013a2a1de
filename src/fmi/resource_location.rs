//! `fmuResourceLocation` of `fmi2Instantiate` → path of the unpacked `resources/` folder.
//!
//! The standard asks for a `file:` URI, but importers differ: `file:///p` (RFC 8089),
//! `file:/p` (Java's `File.toURI`), `file:////p` (OMSimulator), `file://localhost/p`, with
//! or without a trailing slash, percent-encoded or not; some pass NULL when the FMU has no
//! resources, and some a plain path.

use std::path::PathBuf;

/// Why an `fmuResourceLocation` names no local folder (fmi2Instantiate fails). `location`
/// is the text given, trimmed; `Display` gives the message logged.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ResourceLocationError {
    /// A `file://host/…` URI whose host is neither empty nor `localhost`.
    RemoteHost { location: String, host: String },
    /// A `%` not followed by two hex digits.
    BadPercentEncoding { location: String, error: PercentDecodeError },
    /// A URI of another scheme than `file:`.
    NotFileUri { location: String },
    /// A `file:` URI without a path.
    NoPath { location: String },
}

impl std::fmt::Display for ResourceLocationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ResourceLocationError::RemoteHost { location, host } => {
                write!(f, "fmuResourceLocation \"{location}\": host \"{host}\" is not local")
            }
            ResourceLocationError::BadPercentEncoding { location, error } => {
                write!(f, "fmuResourceLocation \"{location}\": {error}")
            }
            ResourceLocationError::NotFileUri { location } => {
                write!(f, "fmuResourceLocation \"{location}\": only file: URIs are supported")
            }
            ResourceLocationError::NoPath { location } => write!(f, "fmuResourceLocation \"{location}\" has no path"),
        }
    }
}

impl std::error::Error for ResourceLocationError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ResourceLocationError::BadPercentEncoding { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// A `%` at byte `at` of the path is not followed by two hex digits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PercentDecodeError {
    pub at: usize,
}

impl std::fmt::Display for PercentDecodeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "bad percent-encoding at byte {}", self.at)
    }
}

impl std::error::Error for PercentDecodeError {}

/// Parses a resource location; `None` in, `None` out (the FMU then has no resources).
pub fn parse_resource_location(location: Option<&str>) -> Result<Option<PathBuf>, ResourceLocationError> {
    let Some(location) = location else { return Ok(None) };
    let location = location.trim();
    if location.is_empty() {
        return Ok(None);
    }
    let path = match strip_prefix_ignore_case(location, "file:") {
        Some(rest) => {
            let rest = match rest.strip_prefix("//") {
                // `file://authority/path`: an authority other than empty or localhost is a
                // remote host, which a local library cannot read.
                Some(after) if !after.starts_with('/') => {
                    let (authority, path) = after.split_at(after.find('/').unwrap_or(after.len()));
                    if !authority.eq_ignore_ascii_case("localhost") {
                        return Err(ResourceLocationError::RemoteHost {
                            location: location.to_string(),
                            host: authority.to_string(),
                        });
                    }
                    path
                }
                _ => rest,
            };
            percent_decode(rest).map_err(|error| ResourceLocationError::BadPercentEncoding {
                location: location.to_string(),
                error,
            })?
        }
        None if location.contains("://") => {
            return Err(ResourceLocationError::NotFileUri { location: location.to_string() });
        }
        None => location.as_bytes().to_vec(),
    };
    let path = normalise_leading_slashes(path);
    if path.is_empty() {
        return Err(ResourceLocationError::NoPath { location: location.to_string() });
    }
    Ok(Some(bytes_to_path(strip_trailing_slashes(path))))
}

fn strip_prefix_ignore_case<'a>(text: &'a str, prefix: &str) -> Option<&'a str> {
    let head = text.get(..prefix.len())?;
    head.eq_ignore_ascii_case(prefix).then(|| &text[prefix.len()..])
}

/// `%41` → `A`; a `%` not followed by two hex digits is an error.
fn percent_decode(text: &str) -> Result<Vec<u8>, PercentDecodeError> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let value = hex.and_then(|h| u8::from_str_radix(h, 16).ok());
            match value {
                Some(v) => out.push(v),
                None => return Err(PercentDecodeError { at: i }),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// `////p` (OMSimulator) → `/p`; on Windows `/C:/p` → `C:/p`.
fn normalise_leading_slashes(mut path: Vec<u8>) -> Vec<u8> {
    while path.starts_with(b"//") {
        path.remove(0);
    }
    if cfg!(windows) && path.len() >= 3 && path[0] == b'/' && path[1].is_ascii_alphabetic() && path[2] == b':' {
        path.remove(0);
    }
    path
}

fn strip_trailing_slashes(mut path: Vec<u8>) -> Vec<u8> {
    while path.len() > 1 && (path.ends_with(b"/") || (cfg!(windows) && path.ends_with(b"\\"))) {
        path.pop();
    }
    path
}

#[cfg(unix)]
fn bytes_to_path(bytes: Vec<u8>) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(bytes))
}

#[cfg(not(unix))]
fn bytes_to_path(bytes: Vec<u8>) -> PathBuf {
    PathBuf::from(String::from_utf8_lossy(&bytes).into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parsed(location: &str) -> PathBuf {
        parse_resource_location(Some(location)).unwrap().unwrap()
    }

    #[test]
    fn every_form_importers_send_gives_the_same_path() {
        let expected = PathBuf::from("/tmp/fmu x/resources");
        for location in [
            "file:///tmp/fmu%20x/resources",
            "file:///tmp/fmu%20x/resources/",
            "file:/tmp/fmu%20x/resources",
            "file:/tmp/fmu%20x/resources/",
            "file:////tmp/fmu%20x/resources",
            "file:////tmp/fmu%20x/resources/",
            "file://localhost/tmp/fmu%20x/resources/",
            "FILE://LOCALHOST/tmp/fmu%20x/resources",
            "file:///tmp/fmu x/resources",
            "/tmp/fmu x/resources/",
        ] {
            assert_eq!(parsed(location), expected, "{location}");
        }
    }

    #[test]
    fn percent_encoded_utf8_is_decoded() {
        assert_eq!(parsed("file:///tmp/M%C3%BCller/resources"), PathBuf::from("/tmp/Müller/resources"));
    }

    #[test]
    fn root_keeps_its_slash() {
        assert_eq!(parsed("file:///"), PathBuf::from("/"));
    }

    #[test]
    fn null_or_empty_means_no_resources() {
        assert_eq!(parse_resource_location(None), Ok(None));
        assert_eq!(parse_resource_location(Some("")), Ok(None));
    }

    #[test]
    fn remote_hosts_other_schemes_and_bad_encoding_are_refused() {
        assert!(parse_resource_location(Some("file://server/share/resources")).is_err());
        assert!(parse_resource_location(Some("http://example.org/resources")).is_err());
        assert!(parse_resource_location(Some("file:///tmp/%zz")).is_err());
        assert!(parse_resource_location(Some("file:///tmp/%4")).is_err());
    }
}
