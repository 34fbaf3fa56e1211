//! What a packaged model is made of (the geometry, the weights, the side
//! and the identifier prefix), where each resource file comes from, and
//! the identity derived from the result.
//!
//! A model's [`Resource::source`] is its file of the default build,
//! relative to the workspace root; that path is the one mapping from
//! resource to input: `src/physics/suspension.json` is the geometry
//! (`--geometry`), a file under `weights/` is that file of the weights
//! directory (`--weights`, so `a_wc.json` still comes from
//! `a_wc_s_rack.json`, as `narx::fmu` declares), anything else is fixed.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use sha2::{Digest, Sha256};
use wishbone::fmi::identity::{self, Identity};
use wishbone::fmi::model::Resource;
pub use wishbone::interface::Side;

use crate::archive::Entry;
use crate::fmus::{Fmu, DEFAULT_PREFIX};
use crate::PackError;

/// The geometry of the default build, relative to the workspace root.
pub const DEFAULT_GEOMETRY: &str = "src/physics/suspension.json";
/// The weights directory of the default build, relative to the workspace root.
pub const DEFAULT_WEIGHTS: &str = "weights";

/// The inputs of one packaging: what `--geometry`, `--weights`, `--side`
/// and `--identifier` say.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Inputs {
    /// The suspension JSON (`wishbone::physics::Suspension`).
    pub geometry: PathBuf,
    /// The directory of the NARX weights and the envelope.
    pub weights: PathBuf,
    /// `None`: as the geometry says. `Some(side)` writes `"side"` into the
    /// packaged geometry when the file says otherwise, so a left geometry
    /// packaged as left keeps its bytes.
    pub side: Option<Side>,
    /// The identifier prefix (`Wishbone` gives `WishboneNarx`).
    pub prefix: String,
}

impl Inputs {
    /// The default build's inputs, the files shipped in `root`.
    pub fn defaults(root: &Path) -> Inputs {
        Inputs {
            geometry: root.join(DEFAULT_GEOMETRY),
            weights: root.join(DEFAULT_WEIGHTS),
            side: None,
            prefix: DEFAULT_PREFIX.to_owned(),
        }
    }

    /// The file resource `r` is read from.
    pub fn source(&self, root: &Path, r: &Resource) -> PathBuf {
        if r.source == DEFAULT_GEOMETRY {
            self.geometry.clone()
        } else if let Some(file) = r.source.strip_prefix("weights/") {
            self.weights.join(file)
        } else {
            root.join(r.source)
        }
    }
}

/// Where resource `r` of the default build comes from, for the FMU's
/// documentation (never a user's path, which would put the packaging
/// machine's directories into the archive).
pub fn origin(r: &Resource) -> String {
    if r.source == DEFAULT_GEOMETRY {
        format!("the geometry, --geometry (default {DEFAULT_GEOMETRY})")
    } else if let Some(file) = r.source.strip_prefix("weights/") {
        format!("{file} of the weights directory, --weights (default {DEFAULT_WEIGHTS}/)")
    } else {
        r.source.to_owned()
    }
}

/// `bytes` of a geometry as `side`: unchanged when the file already is
/// that side (its `side` field, `left` when absent), else the JSON with
/// `"side"` set.
fn with_side(bytes: Vec<u8>, side: Option<Side>, path: &Path) -> Result<Vec<u8>, PackError> {
    let Some(side) = side else {
        return Ok(bytes);
    };
    let fault = |fault: String| PackError::Geometry {
        path: path.to_owned(),
        fault,
    };
    let mut json: serde_json::Value =
        serde_json::from_slice(&bytes).map_err(|e| fault(e.to_string()))?;
    let object = json
        .as_object_mut()
        .ok_or_else(|| fault("not a JSON object".into()))?;
    let now = object
        .get("side")
        .map_or(Some("left"), serde_json::Value::as_str);
    if now == Some(side.name()) {
        return Ok(bytes);
    }
    object.insert("side".into(), side.name().into());
    let mut out = serde_json::to_string_pretty(&json).map_err(|e| fault(e.to_string()))?;
    out.push('\n');
    Ok(out.into_bytes())
}

/// Whether `name` is a plain file name inside `resources/` that the
/// packager does not write itself.
fn plain(name: &str) -> bool {
    !name.is_empty()
        && !name.contains(['/', '\\'])
        && name != "."
        && name != ".."
        && name != identity::FILE
}

/// The model resources of `fmu` for `inputs`, in declaration order: each
/// file read from its source (the geometry with the side applied),
/// refused when missing, and then loaded by the model itself from a
/// staging copy, so a corrupt or unsuitable file stops the packaging with
/// the model's own message, naming the source file.
pub fn resources(root: &Path, fmu: &Fmu, inputs: &Inputs) -> Result<Vec<Entry>, PackError> {
    let identifier = fmu.identifier(&inputs.prefix);
    let mut files = Vec::new();
    for r in fmu.resources {
        if !plain(r.name) {
            return Err(PackError::ResourceName {
                identifier,
                name: r.name.to_owned(),
            });
        }
        let path = inputs.source(root, r);
        if !path.is_file() {
            return Err(PackError::MissingResource {
                identifier,
                name: r.name.to_owned(),
                path,
            });
        }
        let mut bytes = std::fs::read(&path).map_err(crate::io(&path))?;
        if r.source == DEFAULT_GEOMETRY {
            bytes = with_side(bytes, inputs.side, &path)?;
        }
        files.push((
            path,
            Entry {
                path: format!("resources/{}", r.name),
                bytes,
                mode: 0o644,
            },
        ));
    }
    load_staged(fmu, &identifier, &files)?;
    Ok(files.into_iter().map(|(_, e)| e).collect())
}

/// Run the model's loader on `files` written to a scratch directory of
/// its own (one per call: packagings may run on several threads); in its
/// message, each staged file's path is replaced by its source's.
fn load_staged(fmu: &Fmu, identifier: &str, files: &[(PathBuf, Entry)]) -> Result<(), PackError> {
    static CALLS: AtomicUsize = AtomicUsize::new(0);
    let stage = std::env::temp_dir().join(format!(
        "fmu-build-{}-{}-{identifier}-resources",
        std::process::id(),
        CALLS.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&stage);
    std::fs::create_dir_all(&stage).map_err(crate::io(&stage))?;
    let mut staged = Vec::new();
    for (source, e) in files {
        let name = e.path.trim_start_matches("resources/");
        let at = stage.join(name);
        std::fs::write(&at, &e.bytes).map_err(crate::io(&at))?;
        staged.push((at.display().to_string(), source.display().to_string()));
    }
    let loaded = (fmu.load)(&stage);
    let _ = std::fs::remove_dir_all(&stage);
    loaded.map_err(|mut fault| {
        for (at, source) in &staged {
            fault = fault.replace(at.as_str(), source);
        }
        fault = fault.replace(&stage.display().to_string(), "resources");
        PackError::Refused {
            identifier: identifier.to_owned(),
            fault,
        }
    })
}

/// The GUID of an FMU whose `modelDescription.xml`, written with an empty
/// GUID, is `xml`, and whose model resources are `resources`: SHA-256 of
/// a versioned tag, the XML and each resource's name and bytes (lengths
/// prefixed, so no two contents hash the same stream), its first 16 bytes
/// as a version-5-style UUID in braces. The binaries and the
/// documentation are left out: the cross builds (and the list of
/// platforms the documentation names) do not change the model, so every
/// archive of one model carries one GUID. A different geometry, weights
/// file, identifier or variable table is a different GUID; the same
/// inputs are the same GUID, on any machine.
pub fn content_guid(xml: &str, resources: &[Entry]) -> String {
    let mut h = Sha256::new();
    let mut field = |bytes: &[u8]| {
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(bytes);
    };
    field(b"wishbone fmu guid v1");
    field(xml.as_bytes());
    for e in resources {
        field(e.path.as_bytes());
        field(&e.bytes);
    }
    let d = h.finalize();
    let mut b = [0u8; 16];
    b.copy_from_slice(&d[..16]);
    b[6] = (b[6] & 0x0f) | 0x50;
    b[8] = (b[8] & 0x3f) | 0x80;
    let hex =
        |r: std::ops::Range<usize>| b[r].iter().map(|x| format!("{x:02x}")).collect::<String>();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        hex(0..4),
        hex(4..6),
        hex(6..8),
        hex(8..10),
        hex(10..16)
    )
}

/// The identity of `fmu` built with `prefix` from `resources`: the
/// identifier checked as a C identifier, the GUID from the content.
pub fn identity(fmu: &Fmu, prefix: &str, resources: &[Entry]) -> Result<Identity, PackError> {
    let mut id = Identity {
        model_identifier: fmu.identifier(prefix),
        guid: String::new(),
    };
    if !identity::is_c_identifier(&id.model_identifier) {
        return Err(PackError::Identifier {
            prefix: prefix.to_owned(),
            identifier: id.model_identifier,
        });
    }
    id.guid = content_guid(&wishbone::fmi::xml::write(&fmu.table, &id), resources);
    Ok(id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_a_version_5_uuid_that_changes_with_any_byte() {
        let r = |b: &[u8]| {
            vec![Entry {
                path: "resources/a.json".into(),
                bytes: b.to_vec(),
                mode: 0o644,
            }]
        };
        let g = content_guid("<x/>", &r(b"1"));
        assert_eq!(g.len(), 38);
        assert_eq!(&g[15..16], "5");
        assert!("89ab".contains(&g[20..21]), "{g}");
        assert_eq!(g, content_guid("<x/>", &r(b"1")));
        assert_ne!(g, content_guid("<x/>", &r(b"2")));
        assert_ne!(g, content_guid("<y/>", &r(b"1")));
        // The boundary between XML and resources is part of the hash.
        assert_ne!(
            content_guid("<x/>1", &r(b"")),
            content_guid("<x/>", &r(b"1"))
        );
    }

    #[test]
    fn side_is_written_only_when_the_file_says_otherwise() {
        let p = Path::new("g.json");
        let left = b"{\"b\": 1, \"a\": 2}".to_vec();
        assert_eq!(with_side(left.clone(), None, p).ok(), Some(left.clone()));
        assert_eq!(
            with_side(left.clone(), Some(Side::Left), p).ok(),
            Some(left.clone())
        );
        let right = with_side(left.clone(), Some(Side::Right), p).expect("json");
        let v: serde_json::Value = serde_json::from_slice(&right).expect("json");
        assert_eq!(v, serde_json::json!({"a": 2, "b": 1, "side": "right"}));
        assert_eq!(
            with_side(right.clone(), Some(Side::Right), p).ok(),
            Some(right)
        );
        let m = with_side(b"[1]".to_vec(), Some(Side::Right), p)
            .unwrap_err()
            .to_string();
        assert!(
            m.contains("g.json") && m.contains("not a JSON object"),
            "{m}"
        );
        assert_eq!(Side::parse("right"), Ok(Side::Right));
        assert!(Side::parse("up").is_err());
    }
}
