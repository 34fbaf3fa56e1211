//! The packager behind `cargo run --release -p fmu-build`: builds each
//! FMU's cdylib for every chosen platform, writes its `modelDescription.xml`
//! from the model's variable table (checked into `modelDescription/`), and
//! zips the `.fmu` files.
//!
//! Not for running FMUs: that is the fmpy harness in `tests/fmpy/`.

pub mod archive;
pub mod cargo;
pub mod doc;
pub mod fmus;
pub mod platform;
pub mod toolchain;

use std::path::{Path, PathBuf};

use archive::Entry;
use fmus::Fmu;
use platform::Platform;
use toolchain::Toolchain;

/// Why packaging stopped.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    #[error("{identifier}: the variable table is refused:\n  {}", errors.join("\n  "))]
    Check {
        identifier: String,
        errors: Vec<String>,
    },
    #[error("{identifier}: resource `{name}` is missing: {path} is not a file")]
    MissingResource {
        identifier: String,
        name: String,
        path: PathBuf,
    },
    #[error("{identifier}: resource name `{name}` is not a plain file name")]
    ResourceName { identifier: String, name: String },
    #[error("could not run `{command}`: {source}")]
    Spawn {
        command: String,
        source: std::io::Error,
    },
    #[error("`{command}` failed ({status})")]
    Build { command: String, status: String },
    #[error("cargo built {} cdylib files for `{package}`, expected one: {found:?}", found.len())]
    Artifact {
        package: String,
        found: Vec<PathBuf>,
    },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: {source}")]
    Zip {
        path: PathBuf,
        source: zip::result::ZipError,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PackError + '_ {
    move |source| PackError::Io {
        path: path.to_owned(),
        source,
    }
}

/// The workspace root (the parent of this crate's manifest directory).
pub fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_owned()
}

/// Where the checked-in XML of `fmu` lives.
pub fn checked_in_xml(root: &Path, fmu: &Fmu) -> PathBuf {
    root.join("modelDescription")
        .join(format!("{}.xml", fmu.identifier()))
}

/// Refuse a table that `wishbone::fmi::xml::check` rejects, or a resource
/// that is missing; the resource files' bytes otherwise.
pub fn validate(root: &Path, fmu: &Fmu) -> Result<Vec<Entry>, PackError> {
    let identifier = fmu.identifier().to_owned();
    wishbone::fmi::xml::check(&fmu.table).map_err(|errors| PackError::Check {
        identifier: identifier.clone(),
        errors,
    })?;
    let mut files = Vec::new();
    for r in fmu.resources {
        let plain =
            !r.name.is_empty() && !r.name.contains(['/', '\\']) && r.name != "." && r.name != "..";
        if !plain {
            return Err(PackError::ResourceName {
                identifier,
                name: r.name.to_owned(),
            });
        }
        let path = root.join(r.source);
        if !path.is_file() {
            return Err(PackError::MissingResource {
                identifier,
                name: r.name.to_owned(),
                path,
            });
        }
        let bytes = std::fs::read(&path).map_err(io(&path))?;
        files.push(Entry {
            path: format!("resources/{}", r.name),
            bytes,
            mode: 0o644,
        });
    }
    Ok(files)
}

/// The entries of `fmu`'s archive, in archive order, with one shared
/// library per platform.
pub fn entries(fmu: &Fmu, binaries: Vec<(Platform, Vec<u8>)>, resources: Vec<Entry>) -> Vec<Entry> {
    let platforms: Vec<Platform> = binaries.iter().map(|(p, _)| *p).collect();
    let mut e = vec![Entry {
        path: "modelDescription.xml".into(),
        bytes: fmu.model_description().into_bytes(),
        mode: 0o644,
    }];
    e.extend(binaries.into_iter().map(|(p, bytes)| Entry {
        path: p.binary_path(fmu.identifier()),
        bytes,
        mode: 0o755,
    }));
    e.extend([
        Entry {
            path: "documentation/index.html".into(),
            bytes: doc::index_html(fmu, &platforms).into_bytes(),
            mode: 0o644,
        },
        // The importer hands this directory to fmi2Instantiate even when it is empty.
        Entry {
            path: "resources/".into(),
            bytes: Vec::new(),
            mode: 0o755,
        },
    ]);
    e.extend(resources);
    e
}

/// Build `fmu` with each of `toolchains`, describe it and zip it into
/// `out_dir/<modelIdentifier>.fmu`, one binary per toolchain; with
/// `check_in`, also write `modelDescription/<modelIdentifier>.xml`.
pub fn package(
    root: &Path,
    fmu: &Fmu,
    toolchains: &[Toolchain],
    out_dir: &Path,
    check_in: bool,
) -> Result<PathBuf, PackError> {
    let resources = validate(root, fmu)?;
    let mut binaries = Vec::new();
    for t in toolchains {
        let library = cargo::build_cdylib(root, fmu.package, t)?;
        binaries.push((t.platform, std::fs::read(&library).map_err(io(&library))?));
    }
    if check_in {
        let xml_path = checked_in_xml(root, fmu);
        if let Some(dir) = xml_path.parent() {
            std::fs::create_dir_all(dir).map_err(io(dir))?;
        }
        std::fs::write(&xml_path, fmu.model_description()).map_err(io(&xml_path))?;
    }
    let out = out_dir.join(format!("{}.fmu", fmu.identifier()));
    let bytes =
        archive::zip(&entries(fmu, binaries, resources)).map_err(|source| PackError::Zip {
            path: out.clone(),
            source,
        })?;
    std::fs::create_dir_all(out_dir).map_err(io(out_dir))?;
    let tmp = out.with_extension("fmu.part");
    std::fs::write(&tmp, bytes).map_err(io(&tmp))?;
    std::fs::rename(&tmp, &out).map_err(io(&out))?;
    Ok(out)
}

/// Every difference between what `fmus` generate and what is checked in:
/// `modelDescription/*.xml` (byte-equal, no stray files) and the README's
/// variables block.
pub fn check_checked_in(root: &Path, fmus: &[Fmu]) -> Vec<String> {
    let mut problems = Vec::new();
    for fmu in fmus {
        if let Err(errors) = wishbone::fmi::xml::check(&fmu.table) {
            problems.extend(errors);
        }
        let path = checked_in_xml(root, fmu);
        match std::fs::read(&path) {
            Ok(bytes) if bytes == fmu.model_description().as_bytes() => {}
            Ok(_) => problems.push(format!(
                "{} differs from the XML generated from the {} table (run `cargo run --release -p fmu-build`)",
                path.display(),
                fmu.identifier()
            )),
            Err(e) => problems.push(format!("{}: {e}", path.display())),
        }
    }
    let dir = root.join("modelDescription");
    if let Ok(listing) = std::fs::read_dir(&dir) {
        let mut stray: Vec<String> = listing
            .filter_map(Result::ok)
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| {
                n.ends_with(".xml") && !fmus.iter().any(|f| format!("{}.xml", f.identifier()) == *n)
            })
            .collect();
        stray.sort();
        for name in stray {
            problems.push(format!(
                "{}: no shipped FMU generates this file",
                dir.join(name).display()
            ));
        }
    }
    let readme = root.join("README.md");
    match std::fs::read_to_string(&readme) {
        Ok(text) => match doc::splice_readme(&text, &doc::readme_tables(fmus)) {
            Some(fresh) if fresh == text => {}
            Some(_) => problems.push(format!(
                "{}: the variables tables differ from the models' tables (run `cargo run -p fmu-build -- --readme`)",
                readme.display()
            )),
            None => problems.push(format!("{}: the markers of the generated variables block are missing", readme.display())),
        },
        Err(e) => problems.push(format!("{}: {e}", readme.display())),
    }
    problems
}

/// Rewrite the README's generated variables block for `fmus`.
pub fn write_readme(root: &Path, fmus: &[Fmu]) -> Result<(), PackError> {
    let path = root.join("README.md");
    let text = std::fs::read_to_string(&path).map_err(io(&path))?;
    let fresh =
        doc::splice_readme(&text, &doc::readme_tables(fmus)).ok_or_else(|| PackError::Io {
            path: path.clone(),
            source: std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                "the generated-block markers are missing",
            ),
        })?;
    std::fs::write(&path, fresh).map_err(io(&path))
}
