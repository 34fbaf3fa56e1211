//! The resource location of `fmi2Instantiate`: a `file` URI of the FMU's
//! unpacked `resources/` directory, turned into a path, and the check that
//! a model only names files inside it.
//!
//! The URI's path is bytes after percent-decoding; Unix takes them as
//! they are, Windows needs them to be UTF-8 and names a drive path
//! `file:///C:/dir` as `C:/dir`, so one FMU archive works on both.

use std::path::{Component, Path, PathBuf};

use thiserror::Error;

use super::model::Resource;

#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum UriError {
    #[error("resource location {0:?} is not a file URI (expected file:///absolute/path)")]
    NotFile(String),
    #[error("resource location {0:?} names host {1:?}; only local files (file:/// or file://localhost/) are supported")]
    RemoteHost(String, String),
    #[error("resource location {0:?} is not an absolute path")]
    Relative(String),
    #[error("resource location {0:?} has an invalid percent-encoding at byte {1}")]
    BadEscape(String, usize),
    #[error("resource location {0:?} does not decode to UTF-8, which a Windows path must be")]
    NotUtf8(String),
}

/// The path of a `file` URI: `file:///abs`, `file://localhost/abs` and
/// `file:/abs`, percent-encoded or not (`%20` for a space). A trailing `/`
/// is kept; it does not change what the path names. On Windows
/// `file:///C:/abs` is `C:/abs`.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, UriError> {
    let rest = match uri.get(..5) {
        Some(scheme) if scheme.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(UriError::NotFile(uri.to_owned())),
    };
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority form: file://host/path
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(UriError::RemoteHost(uri.to_owned(), host.to_owned()));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(UriError::Relative(uri.to_owned()));
    }
    let path = native_path(path, cfg!(windows));
    let offset = uri.len() - path.len();
    let bytes =
        percent_decode(path).map_err(|at| UriError::BadEscape(uri.to_owned(), offset + at))?;
    path_from_bytes(bytes).ok_or_else(|| UriError::NotUtf8(uri.to_owned()))
}

/// The URI path as the platform writes it: on Windows (`windows`) the
/// drive path `/C:/dir` loses its leading `/` (RFC 8089, appendix E.2);
/// elsewhere `/C:/dir` is an ordinary absolute path and stays.
fn native_path(path: &str, windows: bool) -> &str {
    let b = path.as_bytes();
    let drive = b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':';
    if windows && drive && b.get(3).is_none_or(|&c| c == b'/') {
        &path[1..]
    } else {
        path
    }
}

/// A path from decoded URI bytes: any bytes on Unix, where a path is bytes.
#[cfg(unix)]
fn path_from_bytes(bytes: Vec<u8>) -> Option<PathBuf> {
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

/// A path from decoded URI bytes: UTF-8 only where paths are UTF-16
/// (Windows), since a byte string has no lossless meaning there.
#[cfg(not(unix))]
fn path_from_bytes(bytes: Vec<u8>) -> Option<PathBuf> {
    String::from_utf8(bytes).ok().map(PathBuf::from)
}

/// Decode `%XX` escapes; the error is the byte index of a bad escape
/// (including an escaped NUL, which no path can contain).
fn percent_decode(s: &str) -> Result<Vec<u8>, usize> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = |c: u8| (c as char).to_digit(16);
            match (
                b.get(i + 1).and_then(|&c| hex(c)),
                b.get(i + 2).and_then(|&c| hex(c)),
            ) {
                (Some(hi), Some(lo)) if hi * 16 + lo != 0 => out.push((hi * 16 + lo) as u8),
                _ => return Err(i),
            }
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// Why a model's resources cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ResourceError {
    #[error("resource directory {0} does not exist or is not a directory")]
    NoDirectory(PathBuf),
    #[error("resource {name:?} is not a plain relative path inside resources/")]
    Escapes { name: &'static str },
    #[error("resource file {0} is missing")]
    Missing(PathBuf),
}

/// Check that `dir` is a directory holding every declared resource, each
/// named by a relative path that stays inside it (no `..`, no absolute
/// path), so a model never reads outside `resources/`.
pub fn check_resources(dir: &Path, resources: &[Resource]) -> Result<(), ResourceError> {
    if !dir.is_dir() {
        return Err(ResourceError::NoDirectory(dir.to_owned()));
    }
    for r in resources {
        let plain = Path::new(r.name)
            .components()
            .all(|c| matches!(c, Component::Normal(_)));
        if !plain || r.name.is_empty() {
            return Err(ResourceError::Escapes { name: r.name });
        }
        let file = dir.join(r.name);
        if !file.is_file() {
            return Err(ResourceError::Missing(file));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_three_file_uri_forms_name_the_same_path() {
        for uri in [
            "file:///tmp/fmu/resources",
            "file:/tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources",
            "FILE:///tmp/fmu/resources",
        ] {
            assert_eq!(
                file_uri_to_path(uri).unwrap(),
                Path::new("/tmp/fmu/resources"),
                "{uri}"
            );
        }
    }

    #[test]
    fn a_drive_path_loses_its_leading_slash_on_windows_only() {
        assert_eq!(native_path("/C:/Users/a b/r", true), "C:/Users/a b/r");
        assert_eq!(native_path("/z:", true), "z:");
        assert_eq!(native_path("/C:/Users/r", false), "/C:/Users/r");
        for not_a_drive in ["/tmp/r", "/CD:/r", "/1:/r", "/C:x"] {
            assert_eq!(native_path(not_a_drive, true), not_a_drive);
        }
    }

    #[test]
    fn percent_encoding_decodes_spaces_and_utf8() {
        assert_eq!(
            file_uri_to_path("file:///tmp/my%20fmu/r%C3%A9sources/").unwrap(),
            Path::new("/tmp/my fmu/résources/")
        );
        assert_eq!(
            file_uri_to_path("file:///tmp/a%2fb").unwrap(),
            Path::new("/tmp/a/b")
        );
    }

    #[test]
    fn other_schemes_hosts_relative_paths_and_bad_escapes_are_refused() {
        assert!(matches!(
            file_uri_to_path("http://x/r"),
            Err(UriError::NotFile(_))
        ));
        assert!(matches!(
            file_uri_to_path("/tmp/r"),
            Err(UriError::NotFile(_))
        ));
        assert!(
            matches!(file_uri_to_path("file://server/r"), Err(UriError::RemoteHost(_, h)) if h == "server")
        );
        assert!(matches!(
            file_uri_to_path("file:tmp/r"),
            Err(UriError::Relative(_))
        ));
        assert_eq!(
            file_uri_to_path("file:///tmp/a%2"),
            Err(UriError::BadEscape("file:///tmp/a%2".into(), 13))
        );
        assert!(matches!(
            file_uri_to_path("file:///tmp/%00"),
            Err(UriError::BadEscape(..))
        ));
        assert!(matches!(
            file_uri_to_path("file:///tmp/%zz"),
            Err(UriError::BadEscape(..))
        ));
    }

    #[test]
    fn resource_names_that_leave_the_directory_are_refused() {
        let dir = std::env::temp_dir();
        for name in ["../etc/passwd", "/etc/passwd", "", "a/../../b"] {
            let r = [Resource { name, source: "x" }];
            assert!(
                matches!(
                    check_resources(&dir, &r),
                    Err(ResourceError::Escapes { .. })
                ),
                "{name}"
            );
        }
        let r = [Resource {
            name: "wishbone-surely-missing.json",
            source: "x",
        }];
        assert!(matches!(
            check_resources(&dir, &r),
            Err(ResourceError::Missing(_))
        ));
        assert!(matches!(
            check_resources(Path::new("/nonexistent/wishbone"), &[]),
            Err(ResourceError::NoDirectory(_))
        ));
    }
}
