//! `fmu-build`: package the shipped FMUs into `target/fmu/`.
//!
//! ```text
//! cargo run --release -p fmu-build              build, write modelDescription/, zip target/fmu/*.fmu
//!                                               (linux64 + win64) and target/fmu/aarch64/*.fmu
//! cargo run --release -p fmu-build -- --platforms linux64,win64   only these binaries
//! cargo run --release -p fmu-build -- --fixture the test-only fixture (linux64) into target/fmu-fixture/
//! cargo run --release -p fmu-build -- --check   checked-in XML and README tables match the models
//! cargo run --release -p fmu-build -- --readme  rewrite the README's variables tables
//! ```

use std::path::Path;
use std::process::ExitCode;

use fmu_build::fmus::{Fmu, FIXTURE, SHIPPED};
use fmu_build::platform::Platform;
use fmu_build::toolchain::Toolchain;
use fmu_build::{check_checked_in, package, workspace_root, write_readme};

const USAGE: &str =
    "usage: fmu-build [--platforms linux64,win64,aarch64 | --fixture | --check | --readme]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root();
    let result = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] => package_shipped(&root, &Platform::ALL),
        ["--platforms", list] => {
            Platform::parse_list(list).and_then(|platforms| package_shipped(&root, &platforms))
        }
        ["--fixture"] => {
            let out_dir = root.join("target").join("fmu-fixture");
            package_into(&root, FIXTURE, &[Toolchain::host()], &out_dir, false)
        }
        ["--check"] => {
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
        ["--readme"] => write_readme(&root, SHIPPED).map_err(|e| e.to_string()),
        ["-h" | "--help"] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(format!("unknown arguments {args:?}\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fmu-build: error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The shipped FMUs for `platforms`, refreshing `modelDescription/`: one
/// archive per [`Platform::archive_dir`] (`target/fmu/` for linux64 and
/// win64, `target/fmu/aarch64/`). Every toolchain is found before anything
/// is built.
fn package_shipped(root: &Path, platforms: &[Platform]) -> Result<(), String> {
    let toolchains = Toolchain::find_all(platforms)?;
    let out = root.join("target").join("fmu");
    let mut dirs: Vec<&str> = platforms.iter().map(|p| p.archive_dir()).collect();
    dirs.dedup();
    for dir in dirs {
        let group: Vec<Toolchain> = toolchains
            .iter()
            .filter(|t| t.platform.archive_dir() == dir)
            .cloned()
            .collect();
        package_into(root, SHIPPED, &group, &out.join(dir), true)?;
    }
    Ok(())
}

/// Package every FMU of `fmus` with `toolchains` into `out_dir`; with
/// `check_in`, also refresh `modelDescription/`. Stops at the first
/// refusal; removes `.fmu` files in `out_dir` of FMUs no longer listed.
fn package_into(
    root: &Path,
    fmus: &[Fmu],
    toolchains: &[Toolchain],
    out_dir: &Path,
    check_in: bool,
) -> Result<(), String> {
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    for fmu in fmus {
        let path = package(root, fmu, toolchains, out_dir, check_in).map_err(|e| e.to_string())?;
        let platforms: Vec<&str> = toolchains.iter().map(|t| t.platform.name()).collect();
        println!(
            "fmu-build: wrote {} ({})",
            path.display(),
            platforms.join(", ")
        );
    }
    // An FMU dropped from the list must not linger for the harness to test.
    let listing = std::fs::read_dir(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    for entry in listing.filter_map(Result::ok) {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        let ours = fmus
            .iter()
            .any(|f| name == format!("{}.fmu", f.identifier()));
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
