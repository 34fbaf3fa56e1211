//! Who an FMU is: its model identifier and GUID, read at
//! `fmi2Instantiate` from `resources/identity.json`.
//!
//! The binary is the same for every packaging of a model (FMI 2.0
//! function names carry no prefix, so one cdylib serves under any
//! `binaries/<platform>/<modelIdentifier>.so`); the packager derives the
//! GUID from the archive's content and writes it both into
//! `modelDescription.xml` and into this file. The binary checks the
//! importer's GUID against the file, and FMU states carry both fields, so
//! a state never moves between two packagings of different models.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The file in `resources/` that holds the identity.
pub const FILE: &str = "identity.json";

/// The identity of one packaged FMU.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub struct Identity {
    /// `modelIdentifier` of the XML: the name of the binary.
    pub model_identifier: String,
    /// `guid` of the XML.
    pub guid: String,
}

#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum IdentityError {
    #[error("{0}: cannot read the FMU's identity: {1}")]
    Read(PathBuf, String),
    #[error("{0}: not an FMU identity {{\"modelIdentifier\", \"guid\"}}: {1}")]
    Parse(PathBuf, String),
    #[error("{0}: {1}")]
    Invalid(PathBuf, String),
}

/// Whether `s` can name the binary and prefix C symbols: a C identifier.
pub fn is_c_identifier(s: &str) -> bool {
    !s.is_empty()
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !s.starts_with(|c: char| c.is_ascii_digit())
}

impl Identity {
    /// `dir/identity.json`, checked (see [`Identity::check`]); every
    /// error names the file.
    pub fn read(dir: &Path) -> Result<Identity, IdentityError> {
        let path = dir.join(FILE);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| IdentityError::Read(path.clone(), e.to_string()))?;
        let identity: Identity = serde_json::from_str(&text)
            .map_err(|e| IdentityError::Parse(path.clone(), e.to_string()))?;
        identity
            .check()
            .map_err(|m| IdentityError::Invalid(path, m))?;
        Ok(identity)
    }

    /// The reasons this identity cannot be an FMU's: an identifier that is
    /// not a C identifier (it names the binary), an empty GUID.
    pub fn check(&self) -> Result<(), String> {
        if !is_c_identifier(&self.model_identifier) {
            return Err(format!(
                "model identifier `{}` is not a C identifier",
                self.model_identifier
            ));
        }
        if self.guid.trim().is_empty() {
            return Err("empty GUID".into());
        }
        Ok(())
    }

    /// The file's bytes as the packager writes them (fixed field order, a
    /// final newline), so the same identity gives the same archive.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("wishbone-identity-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn written_identity_reads_back() {
        let d = dir("roundtrip");
        let id = Identity {
            model_identifier: "AcmeNarx".into(),
            guid: "{g}".into(),
        };
        std::fs::write(d.join(FILE), id.to_json()).unwrap();
        assert_eq!(Identity::read(&d), Ok(id));
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn missing_corrupt_or_invalid_identity_names_the_file() {
        let d = dir("bad");
        let path = d.join(FILE).display().to_string();
        for (bytes, fault) in [
            (None, "cannot read"),
            (Some("{\"modelIdentifier\": \"X\""), "EOF while parsing"),
            (
                Some("{\"modelIdentifier\": \"X\", \"guid\": \"\"}"),
                "empty GUID",
            ),
            (
                Some("{\"modelIdentifier\": \"1X\", \"guid\": \"{g}\"}"),
                "not a C identifier",
            ),
            (
                Some("{\"guid\": \"{g}\"}"),
                "missing field `modelIdentifier`",
            ),
        ] {
            if let Some(b) = bytes {
                std::fs::write(d.join(FILE), b).unwrap();
            }
            let m = Identity::read(&d).unwrap_err().to_string();
            assert!(m.starts_with(&path) && m.contains(fault), "{m}");
        }
        std::fs::remove_dir_all(d).unwrap();
    }
}
