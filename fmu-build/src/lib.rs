//! The packager behind `cargo run --release -p fmu-build`: builds each
//! FMU's cdylib for every chosen platform, writes its `modelDescription.xml`
//! from the model's variable table (checked into `modelDescription/` for
//! the default build), and zips the `.fmu` files.
//!
//! A packaging is [`Inputs`]: the geometry, the weights directory, the side
//! and the identifier prefix. The binary is the same for every packaging
//! of a model (it reads its identity from `resources/identity.json`), so a
//! user's model is the default build's cdylib under another name with
//! other resources, and its GUID is derived from the content
//! ([`inputs::content_guid`]).
//!
//! Not for running FMUs: that is the fmpy harness in `tests/fmpy/`.

pub mod archive;
pub mod cargo;
pub mod doc;
pub mod fmus;
pub mod inputs;
pub mod platform;
pub mod toolchain;

use std::path::{Path, PathBuf};

use archive::Entry;
use fmus::{Fmu, SHIPPED};
pub use inputs::{Inputs, Side};
use platform::Platform;
use toolchain::Toolchain;
use wishbone::fmi::identity::{self, Identity};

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
    #[error("{identifier}: resource name `{name}` is not a plain file name (or is the packager's own {})", identity::FILE)]
    ResourceName { identifier: String, name: String },
    #[error("{identifier}: the model refuses its resources: {fault}")]
    Refused { identifier: String, fault: String },
    #[error("{path}: cannot set the side of this geometry: {fault}")]
    Geometry { path: PathBuf, fault: String },
    #[error("--identifier {prefix}: model identifier `{identifier}` is not a C identifier (letters, digits, `_`, not starting with a digit)")]
    Identifier { prefix: String, identifier: String },
    #[error("{0}")]
    Toolchain(String),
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

/// Where the checked-in XML of `fmu` (default build) lives.
pub fn checked_in_xml(root: &Path, fmu: &Fmu) -> PathBuf {
    root.join("modelDescription")
        .join(format!("{}.xml", fmu.table.identifier))
}

/// One FMU of a packaging, ready to zip but for its binaries: the
/// identity, the XML and the model resources.
#[derive(Debug, Clone)]
pub struct Described {
    pub identity: Identity,
    pub xml: String,
    pub resources: Vec<Entry>,
}

/// Refuse a table that `wishbone::fmi::xml::check` rejects, a resource
/// that is missing or that the model refuses, an identifier that is not a
/// C identifier; else `fmu` as packaged from `inputs`.
pub fn describe(root: &Path, fmu: &Fmu, inputs: &Inputs) -> Result<Described, PackError> {
    wishbone::fmi::xml::check(&fmu.table).map_err(|errors| PackError::Check {
        identifier: fmu.identifier(&inputs.prefix),
        errors,
    })?;
    let resources = inputs::resources(root, fmu, inputs)?;
    let identity = inputs::identity(fmu, &inputs.prefix, &resources)?;
    let xml = wishbone::fmi::xml::write(&fmu.table, &identity);
    Ok(Described {
        identity,
        xml,
        resources,
    })
}

/// The entries of `fmu`'s archive, in archive order, with one shared
/// library per platform: the same bytes under any identifier, since FMI
/// 2.0 function names carry no prefix.
pub fn entries(fmu: &Fmu, described: &Described, binaries: Vec<(Platform, Vec<u8>)>) -> Vec<Entry> {
    let platforms: Vec<Platform> = binaries.iter().map(|(p, _)| *p).collect();
    let id = &described.identity.model_identifier;
    let mut e = vec![Entry {
        path: "modelDescription.xml".into(),
        bytes: described.xml.clone().into_bytes(),
        mode: 0o644,
    }];
    e.extend(binaries.into_iter().map(|(p, bytes)| Entry {
        path: p.binary_path(id),
        bytes,
        mode: 0o755,
    }));
    e.extend([
        Entry {
            path: "documentation/index.html".into(),
            bytes: doc::index_html(fmu, id, &platforms).into_bytes(),
            mode: 0o644,
        },
        Entry {
            path: "resources/".into(),
            bytes: Vec::new(),
            mode: 0o755,
        },
    ]);
    e.extend(described.resources.iter().cloned());
    e.push(Entry {
        path: format!("resources/{}", identity::FILE),
        bytes: described.identity.to_json().into_bytes(),
        mode: 0o644,
    });
    e
}

/// Zip `entries` into `out_dir/<identifier>.fmu` (through a `.part` file,
/// so an importer never sees half an archive).
fn write_archive(
    out_dir: &Path,
    identifier: &str,
    entries: &[Entry],
) -> Result<PathBuf, PackError> {
    let out = out_dir.join(format!("{identifier}.fmu"));
    let bytes = archive::zip(entries).map_err(|source| PackError::Zip {
        path: out.clone(),
        source,
    })?;
    std::fs::create_dir_all(out_dir).map_err(io(out_dir))?;
    let tmp = out.with_extension("fmu.part");
    std::fs::write(&tmp, bytes).map_err(io(&tmp))?;
    std::fs::rename(&tmp, &out).map_err(io(&out))?;
    Ok(out)
}

/// Build `fmu` with each of `toolchains` and zip it, as packaged from
/// `inputs`, into `out_dir/<modelIdentifier>.fmu`, one binary per
/// toolchain. Everything is checked before anything is built.
pub fn package(
    root: &Path,
    fmu: &Fmu,
    inputs: &Inputs,
    toolchains: &[Toolchain],
    out_dir: &Path,
) -> Result<PathBuf, PackError> {
    let described = describe(root, fmu, inputs)?;
    let mut binaries = Vec::new();
    for t in toolchains {
        let library = cargo::build_cdylib(root, fmu.package, t)?;
        binaries.push((t.platform, std::fs::read(&library).map_err(io(&library))?));
    }
    let entries = entries(fmu, &described, binaries);
    write_archive(out_dir, &described.identity.model_identifier, &entries)
}

/// One packaging of the shipped model: what `fmu-build` takes on its
/// command line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PackageOptions {
    pub inputs: Inputs,
    /// The binaries to build; archives are grouped by
    /// [`Platform::archive_dir`] (linux64 + win64 in `out_dir`, aarch64 in
    /// `out_dir/aarch64/`).
    pub platforms: Vec<Platform>,
    pub out_dir: PathBuf,
}

impl PackageOptions {
    /// The default build: the shipped geometry and weights, identifiers
    /// `WishboneNarx` and `WishbonePhysics`, every platform, `target/fmu/`.
    pub fn defaults(root: &Path) -> PackageOptions {
        PackageOptions {
            inputs: Inputs::defaults(root),
            platforms: Platform::ALL.to_vec(),
            out_dir: root.join("target").join("fmu"),
        }
    }
}

/// Package every shipped FMU as `options` say; the archives written, in
/// [`SHIPPED`] order per archive directory. Every input is checked and
/// every toolchain found before anything is built; cargo rebuilds a
/// cdylib only when its sources changed, so packaging another model after
/// a build compiles nothing.
pub fn package_model(root: &Path, options: &PackageOptions) -> Result<Vec<PathBuf>, PackError> {
    for fmu in SHIPPED {
        describe(root, fmu, &options.inputs)?;
    }
    let toolchains = Toolchain::find_all(&options.platforms).map_err(PackError::Toolchain)?;
    let mut dirs: Vec<&str> = options.platforms.iter().map(|p| p.archive_dir()).collect();
    dirs.dedup();
    let mut written = Vec::new();
    for dir in dirs {
        let group: Vec<Toolchain> = toolchains
            .iter()
            .filter(|t| t.platform.archive_dir() == dir)
            .cloned()
            .collect();
        for fmu in SHIPPED {
            let out_dir = options.out_dir.join(dir);
            written.push(package(root, fmu, &options.inputs, &group, &out_dir)?);
        }
    }
    Ok(written)
}

/// Write `modelDescription/<identifier>.xml` of the default build of `fmus`.
pub fn write_checked_in(root: &Path, fmus: &[Fmu]) -> Result<(), PackError> {
    let inputs = Inputs::defaults(root);
    for fmu in fmus {
        let xml_path = checked_in_xml(root, fmu);
        if let Some(dir) = xml_path.parent() {
            std::fs::create_dir_all(dir).map_err(io(dir))?;
        }
        let described = describe(root, fmu, &inputs)?;
        std::fs::write(&xml_path, described.xml).map_err(io(&xml_path))?;
    }
    Ok(())
}

/// Every difference between what `fmus` generate and what is checked in:
/// `modelDescription/*.xml` (byte-equal to the default build's, content
/// GUID included, no stray files) and the README's variables block.
pub fn check_checked_in(root: &Path, fmus: &[Fmu]) -> Vec<String> {
    let mut problems = Vec::new();
    let inputs = Inputs::defaults(root);
    for fmu in fmus {
        let xml = match describe(root, fmu, &inputs) {
            Ok(d) => d.xml,
            Err(e) => {
                problems.push(e.to_string());
                continue;
            }
        };
        let path = checked_in_xml(root, fmu);
        match std::fs::read(&path) {
            Ok(bytes) if bytes == xml.as_bytes() => {}
            Ok(_) => problems.push(format!(
                "{} differs from the XML generated from the {} table and the default resources (run `cargo run --release -p fmu-build`)",
                path.display(),
                fmu.table.identifier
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
                n.ends_with(".xml")
                    && !fmus
                        .iter()
                        .any(|f| format!("{}.xml", f.table.identifier) == *n)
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
