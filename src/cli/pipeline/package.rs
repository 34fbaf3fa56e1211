//! The packaging stage: `fmu-build` packs the run's geometry, networks and
//! envelope into the two FMUs. All the pipeline knows of the packager is
//! in this module.
//!
//! The packager is found next to the `wishbone` binary (`fmu-build` in the
//! same `target/<profile>/`), else run by `cargo run --release -p
//! fmu-build` in the source tree this binary was built from. It is given
//! `--geometry FILE --weights DIR --identifier PREFIX --side SIDE --out DIR
//! --platforms LIST`; it validates every file by instantiating the models
//! on them and names the file at fault.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::Context;
use wishbone::fmi::model::Model;
use wishbone::interface::Side;
use wishbone::narx::fmu::NarxFmu;

/// The model identifiers' default prefix: `WishboneNarx`, `WishbonePhysics`.
pub const DEFAULT_IDENTIFIER: &str = "Wishbone";

/// The source tree this binary was built from.
pub const SOURCE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// What to package.
pub struct Request<'a> {
    pub geometry: &'a Path,
    /// Holds the networks and `envelope.json` under the names of the
    /// repository's `weights/` ([`weights_stem`]).
    pub weights: &'a Path,
    pub identifier: &'a str,
    pub side: Side,
    pub platforms: &'a str,
    pub out: &'a Path,
}

/// The two FMUs under `dir`: `<PREFIX>Narx.fmu`, `<PREFIX>Physics.fmu`.
pub fn fmu_files(dir: &Path, identifier: &str) -> Vec<PathBuf> {
    ["Narx", "Physics"]
        .iter()
        .map(|m| dir.join(format!("{identifier}{m}.fmu")))
        .collect()
}

pub fn run(req: &Request) -> anyhow::Result<()> {
    let mut command = fmu_build();
    command
        .arg("--geometry")
        .arg(req.geometry)
        .arg("--weights")
        .arg(req.weights)
        .args(["--identifier", req.identifier, "--side", req.side.name()])
        .args(["--platforms", req.platforms])
        .arg("--out")
        .arg(req.out);
    status(command)
}

/// The stem of the file in a weights directory that the NARX FMU's
/// resource `<resource>.json` is packaged from (`a_wc` comes from
/// `a_wc_s_rack`): the FMU's own resource table, which the packager reads
/// too.
pub fn weights_stem(resource: &str) -> anyhow::Result<&'static str> {
    let name = format!("{resource}.json");
    NarxFmu::RESOURCES
        .iter()
        .find(|r| r.name == name)
        .and_then(|r| r.source.strip_prefix("weights/")?.strip_suffix(".json"))
        .with_context(|| format!("the NARX FMU has no resource {name} from weights/"))
}

/// `fmu-build` beside this binary, or through cargo in the source tree.
fn fmu_build() -> Command {
    let sibling = std::env::current_exe().ok().and_then(|exe| {
        let path = exe
            .parent()?
            .join(format!("fmu-build{}", std::env::consts::EXE_SUFFIX));
        path.is_file().then_some(path)
    });
    match sibling {
        Some(path) => Command::new(path),
        None => {
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            let mut command = Command::new(cargo);
            command.current_dir(SOURCE_ROOT).args([
                "run",
                "--release",
                "-q",
                "-p",
                "fmu-build",
                "--",
            ]);
            command
        }
    }
}

fn status(mut command: Command) -> anyhow::Result<()> {
    // fmu-build's progress goes to the terminal; its stdout is one line per FMU.
    let status = command
        .stdout(Stdio::inherit())
        .stderr(Stdio::inherit())
        .status()
        .with_context(|| format!("running {command:?}"))?;
    anyhow::ensure!(status.success(), "{command:?} failed ({status})");
    Ok(())
}
