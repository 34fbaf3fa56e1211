//! The packaging stage: `fmu-build` packs the run's geometry, networks and
//! envelope into the two FMUs. All the pipeline knows of the packager is
//! in this module.
//!
//! The packager is found next to the `wishbone` binary (`fmu-build` in the
//! same `target/<profile>/`), else run by `cargo run --release -p
//! fmu-build` in the source tree this binary was built from. It is given
//! `--geometry FILE --weights DIR --identifier PREFIX --side SIDE --out DIR
//! --platforms LIST`. A packager without those options (the one before
//! issue 13's packaging; its `--help` does not name `--weights`) can only
//! package the repository's own suspension and networks into the source
//! tree's `target/fmu/`: for the built-in geometry, left side and default
//! identifier that is run and its FMUs copied, with a warning that they
//! hold the repository's `weights/`, not the run's; anything else is
//! refused, since its FMUs would model another suspension.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::Context;
use wishbone::physics::params::DEFAULT_JSON;

/// The model identifiers' default prefix: `WishboneNarx`, `WishbonePhysics`.
pub const DEFAULT_IDENTIFIER: &str = "Wishbone";

/// The source tree this binary was built from.
pub const SOURCE_ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Which corner an FMU models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// What to package.
pub struct Request<'a> {
    pub geometry: &'a Path,
    /// Holds `a_wc.json`, `q_lca.json` and `envelope.json`, the names the
    /// NARX FMU reads them by.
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
    let help = fmu_build()
        .arg("--help")
        .stderr(Stdio::inherit())
        .output()
        .context("running fmu-build --help")?;
    if String::from_utf8_lossy(&help.stdout).contains("--weights") {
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
        return status(command);
    }
    let geometry = std::fs::read_to_string(req.geometry)
        .with_context(|| format!("reading {}", req.geometry.display()))?;
    let mut refused = Vec::new();
    if geometry != DEFAULT_JSON {
        refused.push(format!("--geometry {}", req.geometry.display()));
    }
    if req.side != Side::Left {
        refused.push(format!("--side {}", req.side.name()));
    }
    if req.identifier != DEFAULT_IDENTIFIER {
        refused.push(format!("--identifier {}", req.identifier));
    }
    anyhow::ensure!(
        refused.is_empty(),
        "this fmu-build has no --geometry, --weights, --identifier, --side or --out: it packages \
         only the repository's own suspension, so it cannot package {}",
        refused.join(", ")
    );
    eprintln!(
        "pipeline: warning: this fmu-build has no --weights: the FMUs in {} hold the \
         repository's weights/, not {}",
        req.out.display(),
        req.weights.display()
    );
    let mut command = fmu_build();
    command.args(["--platforms", req.platforms]);
    status(command)?;
    let built = Path::new(SOURCE_ROOT).join("target").join("fmu");
    for (from, to) in fmu_files(&built, DEFAULT_IDENTIFIER)
        .iter()
        .zip(fmu_files(req.out, DEFAULT_IDENTIFIER))
    {
        std::fs::copy(from, &to)
            .with_context(|| format!("copying {} to {}", from.display(), to.display()))?;
    }
    Ok(())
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
