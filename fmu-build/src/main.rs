//! `fmu-build`: package the shipped FMUs into `target/fmu/`, or a user's
//! model (its geometry, weights, side and identifier) anywhere.
//!
//! ```text
//! cargo run --release -p fmu-build              build, write modelDescription/, zip target/fmu/*.fmu
//!                                               (linux64 + win64) and target/fmu/aarch64/*.fmu: the
//!                                               platforms this machine can build, warning about the rest
//! cargo run --release -p fmu-build -- --platforms all   insist on all three
//! cargo run --release -p fmu-build -- --platforms linux64,win64   only these binaries
//! cargo run --release -p fmu-build -- --geometry my.json --weights my-weights/ \
//!     --identifier Acme --side right --out dist/   AcmeNarx.fmu and AcmePhysics.fmu in dist/
//! cargo run --release -p fmu-build -- --fixture the test-only fixture (linux64) into target/fmu-fixture/
//! cargo run --release -p fmu-build -- --check   checked-in XML and README tables match the models
//! cargo run --release -p fmu-build -- --readme  rewrite the README's variables tables
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmu_build::fmus::{Fmu, FIXTURE, SHIPPED};
use fmu_build::platform::Platform;
use fmu_build::toolchain::Toolchain;
use fmu_build::{
    check_checked_in, package, package_model, workspace_root, write_checked_in, write_readme,
    Inputs, PackageOptions, Side,
};

const USAGE: &str =
    "usage: fmu-build [--platforms linux64,win64,aarch64] [--geometry FILE] [--weights DIR]
                 [--identifier PREFIX] [--side left|right] [--out DIR]
       fmu-build --fixture | --check | --readme

  --platforms LIST     binaries to build, insisting on each (linux64,win64,aarch64
                       or all; default: those this machine can build, with a
                       warning naming what the others need)
  --geometry FILE      suspension JSON (default: src/physics/suspension.json)
  --weights DIR        NARX weights and envelope (default: weights/)
  --identifier PREFIX  model identifiers PREFIXNarx and PREFIXPhysics (default: Wishbone)
  --side left|right    write \"side\" into the packaged geometry (default: as the file says)
  --out DIR            where the .fmu files go (default: target/fmu)

The GUID is derived from each FMU's modelDescription.xml and resources, so
the same inputs give the same archives.";

/// What the command line asks for.
enum Command {
    Package(PackageOptions),
    Fixture,
    Check,
    Readme,
    Help,
}

fn parse(root: &Path, args: &[String]) -> Result<Command, String> {
    let mut options = PackageOptions::defaults(root);
    let mut it = args.iter().map(String::as_str);
    let mut seen: Vec<&str> = Vec::new();
    while let Some(flag) = it.next() {
        match flag {
            "--fixture" | "--check" | "--readme" | "-h" | "--help" if args.len() == 1 => {
                return Ok(match flag {
                    "--fixture" => Command::Fixture,
                    "--check" => Command::Check,
                    "--readme" => Command::Readme,
                    _ => Command::Help,
                });
            }
            "--platforms" | "--geometry" | "--weights" | "--identifier" | "--side" | "--out" => {
                if seen.contains(&flag) {
                    return Err(format!("{flag} given twice"));
                }
                seen.push(flag);
                let value = it
                    .next()
                    .filter(|v| !v.starts_with("--"))
                    .ok_or_else(|| format!("{flag} needs a value"))?;
                match flag {
                    "--platforms" => options.platforms = Platform::parse_list(value)?,
                    "--geometry" => options.inputs.geometry = PathBuf::from(value),
                    "--weights" => options.inputs.weights = PathBuf::from(value),
                    "--identifier" => options.inputs.prefix = value.to_owned(),
                    "--side" => options.inputs.side = Some(Side::parse(value)?),
                    _ => options.out_dir = PathBuf::from(value),
                }
            }
            _ => return Err(format!("unknown arguments {args:?}")),
        }
    }
    if !seen.contains(&"--platforms") {
        let (found, warning) = Toolchain::available(&options.platforms);
        if found.is_empty() {
            return Err(warning.unwrap_or_default());
        }
        if let Some(warning) = warning {
            eprintln!("fmu-build: warning: {warning}");
        }
        options.platforms = found;
    }
    Ok(Command::Package(options))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root();
    let result = match parse(&root, &args) {
        Err(message) => Err(format!("{message}\n{USAGE}")),
        Ok(Command::Package(options)) => package_options(&root, &options),
        Ok(Command::Fixture) => {
            let out_dir = root.join("target").join("fmu-fixture");
            package_fixture(&root, FIXTURE, &out_dir)
        }
        Ok(Command::Check) => {
            let problems = check_checked_in(&root, SHIPPED);
            if problems.is_empty() {
                println!(
                    "fmu-build: {} modelDescription file(s) and the README tables match the models",
                    SHIPPED.len()
                );
                Ok(())
            } else {
                Err(problems.join("\n"))
            }
        }
        Ok(Command::Readme) => write_readme(&root, SHIPPED).map_err(|e| e.to_string()),
        Ok(Command::Help) => {
            println!("{USAGE}");
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fmu-build: error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Package the shipped model as `options` say. The default model (the
/// shipped geometry and weights, prefix `Wishbone`) also refreshes
/// `modelDescription/`; into the default `target/fmu/` it also removes
/// the archives of FMUs no longer shipped, as the harness tests every
/// `.fmu` there.
fn package_options(root: &Path, options: &PackageOptions) -> Result<(), String> {
    let defaults = PackageOptions::defaults(root);
    let written = package_model(root, options).map_err(|e| e.to_string())?;
    for path in &written {
        println!("fmu-build: wrote {}", path.display());
    }
    if options.inputs == Inputs::defaults(root) {
        write_checked_in(root, SHIPPED).map_err(|e| e.to_string())?;
        if options.out_dir == defaults.out_dir {
            let mut dirs: Vec<&str> = options.platforms.iter().map(|p| p.archive_dir()).collect();
            dirs.dedup();
            for dir in dirs {
                remove_stale(&options.out_dir.join(dir), SHIPPED)?;
            }
        }
    }
    Ok(())
}

/// The fixture FMUs, linux64, into `out_dir`.
fn package_fixture(root: &Path, fmus: &[Fmu], out_dir: &Path) -> Result<(), String> {
    let inputs = Inputs::defaults(root);
    for fmu in fmus {
        let path = package(root, fmu, &inputs, &[Toolchain::host()], out_dir)
            .map_err(|e| e.to_string())?;
        println!("fmu-build: wrote {} (linux64)", path.display());
    }
    remove_stale(out_dir, fmus)
}

/// Remove `.fmu` files in `out_dir` of FMUs not in `fmus` (default
/// identifiers): an FMU dropped from the list must not linger for the
/// harness to test.
fn remove_stale(out_dir: &Path, fmus: &[Fmu]) -> Result<(), String> {
    let listing = std::fs::read_dir(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    for entry in listing.filter_map(Result::ok) {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        let ours = fmus
            .iter()
            .any(|f| name == format!("{}.fmu", f.table.identifier));
        if (name.ends_with(".fmu") || name.ends_with(".fmu.part")) && !ours {
            std::fs::remove_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("fmu-build: removed stale {}", path.display());
        }
    }
    if fmus.is_empty() {
        println!(
            "fmu-build: no FMU in the list; {} is empty",
            out_dir.display()
        );
    }
    Ok(())
}
