//! The comparison stage: `tests/fmpy/compare.py`, the script that scores
//! the shipped FMUs, run on the run's FMUs and maneuvers, so the pipeline's
//! figures come from the FMUs as an importer runs them (fmpy,
//! Co-Simulation, 1 ms), not from the library.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use anyhow::Context;
use indicatif::ProgressBar;

use super::package::SOURCE_ROOT;

/// What to compare.
pub struct Request<'a> {
    /// Interpreter; `None`: the source tree's `.venv/bin/python`, else `python3`.
    pub python: Option<&'a Path>,
    pub script: &'a Path,
    pub data: &'a Path,
    pub fmu: &'a Path,
    pub identifier: &'a str,
    pub out: &'a Path,
    pub maneuvers: &'a [String],
    /// `--reference`: `physics` (the physics FMU) or `targets` (each
    /// maneuver's targets CSV, a user's data).
    pub reference: &'a str,
}

/// `compare.py` in the source tree this binary was built from.
pub fn script() -> anyhow::Result<PathBuf> {
    let path = Path::new(SOURCE_ROOT).join("tests/fmpy/compare.py");
    anyhow::ensure!(
        path.is_file(),
        "{} is missing: the comparison needs the source tree `wishbone` was built from",
        path.display()
    );
    Ok(path)
}

pub fn run(req: &Request) -> anyhow::Result<()> {
    let venv = Path::new(SOURCE_ROOT).join(".venv/bin/python");
    let python = match req.python {
        Some(p) => p.to_owned(),
        None if venv.is_file() => venv,
        None => PathBuf::from("python3"),
    };
    let mut command = Command::new(&python);
    command
        .arg(req.script)
        .arg("--data")
        .arg(req.data)
        .arg("--fmu")
        .arg(req.fmu)
        .args(["--prefix", req.identifier])
        .arg("--out")
        .arg(req.out)
        .args(["--reference", req.reference])
        .args(req.maneuvers);
    let spinner = ProgressBar::new_spinner();
    spinner.set_message(format!(
        "compare.py: both FMUs on {} maneuvers",
        req.maneuvers.len()
    ));
    spinner.enable_steady_tick(Duration::from_millis(200));
    // The table it prints is report/table.md; only its errors are shown.
    let output = command
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .with_context(|| format!("running {}", python.display()))?;
    spinner.finish_and_clear();
    anyhow::ensure!(
        output.status.success(),
        "{command:?} failed ({}); it needs fmpy, numpy and matplotlib \
         (tests/fmpy/requirements.txt; --python names the interpreter):\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
    Ok(())
}
