//! A stage's manifest, `<run>/.stages/<stage>.json`: the SHA-256 of every
//! file the stage read and the value of every option that changes what it
//! writes, and the SHA-256 of every file it wrote.
//!
//! A stage is up to date when its manifest records the same inputs and its
//! outputs are still there with the recorded contents. Content hashes, not
//! modification times: a stage upstream that re-runs and writes the same
//! bytes leaves everything downstream up to date, and an output edited by
//! hand is rewritten.

use std::collections::BTreeMap;
use std::fmt::Display;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// A manifest file or a recorded file could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum ManifestError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ManifestError + '_ {
    move |source| ManifestError::Io {
        path: path.to_owned(),
        source,
    }
}

/// Lower-case hex SHA-256 of a file's bytes.
pub fn sha256_file(path: &Path) -> Result<String, ManifestError> {
    let bytes = std::fs::read(path).map_err(io(path))?;
    Ok(Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect())
}

/// What a stage reads: files by content, options by value, each under a
/// name of its role (so a file that moves but keeps its bytes is the same
/// input).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Inputs(BTreeMap<String, String>);

impl Inputs {
    pub fn new() -> Self {
        Self::default()
    }

    /// The file at `path`, by its SHA-256.
    pub fn file(mut self, role: &str, path: &Path) -> Result<Self, ManifestError> {
        self.0.insert(format!("file {role}"), sha256_file(path)?);
        Ok(self)
    }

    /// An option, by its displayed value.
    pub fn option(mut self, name: &str, value: impl Display) -> Self {
        self.0.insert(format!("option {name}"), value.to_string());
        self
    }

    /// The names whose value differs between `self` and `other`, or that
    /// only one of them has.
    fn changed(&self, other: &Inputs) -> Vec<String> {
        let mut names: Vec<&String> = self.0.keys().chain(other.0.keys()).collect();
        names.sort();
        names.dedup();
        names
            .into_iter()
            .filter(|n| self.0.get(*n) != other.0.get(*n))
            .cloned()
            .collect()
    }
}

/// The record of one stage run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Manifest {
    pub stage: String,
    pub inputs: Inputs,
    /// Output path relative to the run directory -> SHA-256.
    pub outputs: BTreeMap<String, String>,
}

/// Whether a stage has to run, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Status {
    UpToDate,
    /// The reason, for the user: what changed or is missing.
    Stale(String),
}

/// Where `stage`'s manifest lives in run directory `run`.
pub fn path_of(run: &Path, stage: &str) -> PathBuf {
    run.join(".stages").join(format!("{stage}.json"))
}

/// Compare `stage`'s manifest with the `inputs` it would read now and the
/// `outputs` (relative to `run`) it must have written.
pub fn status(
    run: &Path,
    stage: &str,
    inputs: &Inputs,
    outputs: &[PathBuf],
) -> Result<Status, ManifestError> {
    let path = path_of(run, stage);
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Ok(Status::Stale("not run yet".into()))
        }
        Err(e) => return Err(io(&path)(e)),
    };
    let Ok(recorded) = serde_json::from_str::<Manifest>(&text) else {
        return Ok(Status::Stale(format!("{} is unreadable", path.display())));
    };
    let changed = recorded.inputs.changed(inputs);
    if !changed.is_empty() {
        return Ok(Status::Stale(format!("changed: {}", changed.join(", "))));
    }
    let mut wanted: Vec<String> = outputs.iter().map(|p| key(p)).collect();
    wanted.sort();
    if recorded.outputs.keys().ne(wanted.iter()) {
        return Ok(Status::Stale("the recorded outputs are other files".into()));
    }
    for (rel, sha) in &recorded.outputs {
        let file = run.join(rel);
        if !file.is_file() {
            return Ok(Status::Stale(format!("{rel} is missing")));
        }
        if &sha256_file(&file)? != sha {
            return Ok(Status::Stale(format!("{rel} was changed")));
        }
    }
    Ok(Status::UpToDate)
}

/// Forget `stage`'s record before it runs, so a run that fails half way
/// leaves the stage to run again.
pub fn forget(run: &Path, stage: &str) -> Result<(), ManifestError> {
    let path = path_of(run, stage);
    match std::fs::remove_file(&path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(io(&path)(e)),
        _ => Ok(()),
    }
}

/// Record that `stage` ran on `inputs` and wrote `outputs` (relative to
/// `run`, which must all exist).
pub fn record(
    run: &Path,
    stage: &str,
    inputs: &Inputs,
    outputs: &[PathBuf],
) -> Result<(), ManifestError> {
    let outputs = outputs
        .iter()
        .map(|rel| Ok((key(rel), sha256_file(&run.join(rel))?)))
        .collect::<Result<_, ManifestError>>()?;
    let manifest = Manifest {
        stage: stage.to_string(),
        inputs: inputs.clone(),
        outputs,
    };
    let path = path_of(run, stage);
    let dir = path.parent().expect("a manifest path has a directory");
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let text = serde_json::to_string_pretty(&manifest).expect("a manifest serializes") + "\n";
    std::fs::write(&path, text).map_err(io(&path))
}

/// A relative path as the manifest spells it, `/`-separated on every OS.
fn key(rel: &Path) -> String {
    rel.components()
        .map(|c| c.as_os_str().to_string_lossy())
        .collect::<Vec<_>>()
        .join("/")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stage_is_up_to_date_until_an_input_or_an_output_changes() {
        let run = std::env::temp_dir().join(format!("wishbone-manifest-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&run);
        std::fs::create_dir_all(run.join("in")).unwrap();
        std::fs::write(run.join("in/a.txt"), "a").unwrap();
        std::fs::write(run.join("out.txt"), "out").unwrap();
        std::fs::write(run.join("b.txt"), "b").unwrap();
        // Not in name order: the manifest sorts them.
        let outputs = [PathBuf::from("out.txt"), PathBuf::from("b.txt")];
        let inputs = |seed: u64| {
            Inputs::new()
                .file("a", &run.join("in/a.txt"))
                .unwrap()
                .option("seed", seed)
        };
        let state = |seed| status(&run, "s", &inputs(seed), &outputs).unwrap();
        assert_eq!(state(1), Status::Stale("not run yet".into()));
        record(&run, "s", &inputs(1), &outputs).unwrap();
        assert_eq!(state(1), Status::UpToDate);
        assert_eq!(state(2), Status::Stale("changed: option seed".into()));
        std::fs::write(run.join("in/a.txt"), "b").unwrap();
        assert_eq!(state(1), Status::Stale("changed: file a".into()));
        std::fs::write(run.join("in/a.txt"), "a").unwrap();
        std::fs::write(run.join("out.txt"), "edited").unwrap();
        assert_eq!(state(1), Status::Stale("out.txt was changed".into()));
        std::fs::remove_file(run.join("out.txt")).unwrap();
        assert_eq!(state(1), Status::Stale("out.txt is missing".into()));
        forget(&run, "s").unwrap();
        assert_eq!(state(1), Status::Stale("not run yet".into()));
        std::fs::remove_dir_all(&run).unwrap();
    }
}
