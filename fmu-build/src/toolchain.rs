//! Whether this machine can build a platform, and how: Rust's standard
//! library for the target (prebuilt by `rustup target add`, or built from
//! source with `-Zbuild-std` where only a source tree is installed, as
//! Debian's `rust-web-src` gives) and a cross linker on `PATH`.
//!
//! Checked for every chosen platform before anything is built, so a
//! machine without a cross toolchain learns at once everything it lacks.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::platform::Platform;

/// How cargo builds one platform.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Toolchain {
    pub platform: Platform,
    /// `Some((CARGO_TARGET_<TRIPLE>_LINKER, linker))` for a cross build.
    pub linker: Option<(String, OsString)>,
    /// Build `std` from source (`RUSTC_BOOTSTRAP=1 cargo -Zbuild-std`).
    pub build_std: bool,
}

impl Toolchain {
    /// The host build (`linux64`): nothing to find.
    pub fn host() -> Toolchain {
        Toolchain {
            platform: Platform::Linux64,
            linker: None,
            build_std: false,
        }
    }

    /// The toolchain of each platform, or one message naming every piece
    /// that is missing and what to install.
    pub fn find_all(platforms: &[Platform]) -> Result<Vec<Toolchain>, String> {
        summarize(platforms.iter().map(|&p| Toolchain::find(p)).collect())
    }

    /// The platforms of `platforms` this machine can build, and a warning
    /// naming what each other one lacks (`None` when all build): the
    /// default build's choice, so that the README's first command builds
    /// on any machine and says what a cross build would need.
    pub fn available(platforms: &[Platform]) -> (Vec<Platform>, Option<String>) {
        choose(platforms.iter().map(|&p| Toolchain::find(p)).collect())
    }

    fn find(platform: Platform) -> Result<Toolchain, Vec<String>> {
        let (Some(triple), Some((linker, _))) = (platform.triple(), platform.linker()) else {
            return if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
                Ok(Toolchain::host())
            } else {
                Err(vec![
                    "linux64 is the host build and needs an x86_64 Linux host".to_owned(),
                ])
            };
        };
        let variable = target_variable(triple, "LINKER");
        let linker = std::env::var_os(&variable).unwrap_or_else(|| linker.into());
        let linker_found = on_path(&linker).is_some();
        verdict(platform, std_of(triple), linker, linker_found)
    }

    /// Add `--target`, the linker and `-Zbuild-std` to a `cargo build`.
    pub fn apply(&self, command: &mut Command) {
        if let Some(triple) = self.platform.triple() {
            command.args(["--target", triple]);
        }
        if let Some((variable, linker)) = &self.linker {
            command.env(variable, linker);
        }
        if let (Some(triple), Some(flags)) = (self.platform.triple(), self.platform.rustflags()) {
            command.env(target_variable(triple, "RUSTFLAGS"), flags);
        }
        if self.build_std {
            command.arg("-Zbuild-std").env("RUSTC_BOOTSTRAP", "1");
        }
    }

    /// The command line to show, e.g. `cargo build --release -p X --target T -Zbuild-std`.
    pub fn describe(&self, package: &str) -> String {
        let mut s = format!("cargo build --release -p {package}");
        if let Some(triple) = self.platform.triple() {
            s += &format!(" --target {triple}");
        }
        if self.build_std {
            s += " -Zbuild-std (RUSTC_BOOTSTRAP=1)";
        }
        s
    }
}

/// The toolchain of a cross `platform` from what was found, or what is
/// missing, each with what to install.
fn verdict(
    platform: Platform,
    std: Std,
    linker: OsString,
    linker_found: bool,
) -> Result<Toolchain, Vec<String>> {
    let (Some(triple), Some((_, package))) = (platform.triple(), platform.linker()) else {
        return Ok(Toolchain::host());
    };
    let mut missing = Vec::new();
    if std == Std::Missing {
        missing.push(format!(
            "{platform}: Rust's standard library for {triple}: `rustup target add {triple}` \
             (where rustup cannot download: Debian's rustc-web and rust-web-src, and RUSTC=/usr/bin/rustc)"
        ));
    }
    if !linker_found {
        missing.push(format!(
            "{platform}: the linker {}: `apt-get install {package}`",
            linker.to_string_lossy()
        ));
    }
    if !missing.is_empty() {
        return Err(missing);
    }
    Ok(Toolchain {
        platform,
        linker: Some((target_variable(triple, "LINKER"), linker)),
        build_std: std == Std::Source,
    })
}

/// The platforms that were found, and a warning with what the others lack.
fn choose(results: Vec<Result<Toolchain, Vec<String>>>) -> (Vec<Platform>, Option<String>) {
    let found: Vec<Platform> = results
        .iter()
        .filter_map(|r| r.as_ref().ok().map(|t| t.platform))
        .collect();
    let missing: Vec<String> = results
        .into_iter()
        .filter_map(Result::err)
        .flatten()
        .collect();
    let warning = (!missing.is_empty()).then(|| {
        format!(
            "building {} only; this machine cannot build the rest:\n  {}\n\
             install that and build again, or insist on every platform with --platforms all",
            if found.is_empty() {
                "nothing".to_owned()
            } else {
                found
                    .iter()
                    .map(|p| p.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            },
            missing.join("\n  ")
        )
    });
    (found, warning)
}

/// Every toolchain, or one message with everything missing and the
/// `--platforms` that would build now.
fn summarize(results: Vec<Result<Toolchain, Vec<String>>>) -> Result<Vec<Toolchain>, String> {
    let (found, missing): (Vec<_>, Vec<_>) = results.into_iter().partition(Result::is_ok);
    let found: Vec<Toolchain> = found.into_iter().filter_map(Result::ok).collect();
    let missing: Vec<String> = missing
        .into_iter()
        .filter_map(Result::err)
        .flatten()
        .collect();
    if missing.is_empty() {
        return Ok(found);
    }
    let buildable: Vec<&str> = found.iter().map(|t| t.platform.name()).collect();
    Err(format!(
        "this machine cannot build every chosen platform:\n  {}\n\
         install that, or choose with --platforms (e.g. --platforms {}; all is {})",
        missing.join("\n  "),
        if buildable.is_empty() {
            "linux64".to_owned()
        } else {
            buildable.join(",")
        },
        Platform::ALL.map(Platform::name).join(",")
    ))
}

/// Cargo's per-target setting `key` (`LINKER`, `RUSTFLAGS`) for `triple`.
fn target_variable(triple: &str, key: &str) -> String {
    format!(
        "CARGO_TARGET_{}_{key}",
        triple.to_uppercase().replace('-', "_")
    )
}

/// Where a target's `std` would come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Std {
    /// `rustup target add` installed it.
    Prebuilt,
    /// Only the library source is there: `-Zbuild-std`.
    Source,
    Missing,
}

/// The `rustc` cargo runs: `RUSTC`, else the one beside `CARGO` (the same
/// toolchain as the cargo that runs us), else `rustc` on `PATH`.
fn rustc() -> OsString {
    if let Some(r) = std::env::var_os("RUSTC") {
        return r;
    }
    std::env::var_os("CARGO")
        .map(PathBuf::from)
        .and_then(|c| c.parent().map(|d| d.join("rustc")))
        .filter(|r| r.is_file())
        .map_or_else(|| "rustc".into(), PathBuf::into_os_string)
}

fn std_of(triple: &str) -> Std {
    let sysroot = Command::new(rustc())
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let Some(sysroot) = sysroot else {
        return Std::Missing;
    };
    let rustlib = sysroot.join("lib").join("rustlib");
    if has_libstd(&rustlib.join(triple).join("lib")) {
        Std::Prebuilt
    } else if rustlib.join("src/rust/library/std/Cargo.toml").is_file() {
        Std::Source
    } else {
        Std::Missing
    }
}

fn has_libstd(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|listing| {
        listing
            .filter_map(Result::ok)
            .any(|e| e.file_name().to_string_lossy().starts_with("libstd-"))
    })
}

/// `program` itself if it is a path to a file, else the first match on `PATH`.
fn on_path(program: &OsString) -> Option<PathBuf> {
    let p = Path::new(program);
    if p.components().count() > 1 {
        return p.is_file().then(|| p.to_owned());
    }
    std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|dir| dir.join(p))
        .find(|candidate| candidate.is_file())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_machine_without_a_cross_toolchain_is_told_what_to_install() {
        let err = summarize(vec![
            Ok(Toolchain::host()),
            verdict(
                Platform::Win64,
                Std::Missing,
                "x86_64-w64-mingw32-gcc".into(),
                false,
            ),
        ])
        .unwrap_err();
        for needed in [
            "rustup target add x86_64-pc-windows-gnu",
            "rust-web-src",
            "apt-get install gcc-mingw-w64-x86-64",
            "--platforms linux64",
        ] {
            assert!(err.contains(needed), "{needed} not in: {err}");
        }
    }

    #[test]
    fn the_default_builds_what_it_can_and_names_what_a_cross_build_lacks() {
        let (found, warning) = choose(vec![
            Ok(Toolchain::host()),
            verdict(
                Platform::Win64,
                Std::Prebuilt,
                "x86_64-w64-mingw32-gcc".into(),
                false,
            ),
            verdict(
                Platform::Aarch64,
                Std::Missing,
                "aarch64-linux-gnu-gcc".into(),
                true,
            ),
        ]);
        assert_eq!(found, [Platform::Linux64]);
        let warning = warning.expect("two platforms cannot build");
        for needed in [
            "building linux64 only",
            "apt-get install gcc-mingw-w64-x86-64",
            "rustup target add aarch64-unknown-linux-gnu",
            "--platforms all",
        ] {
            assert!(warning.contains(needed), "{needed} not in: {warning}");
        }
        let (all, none) = choose(vec![Ok(Toolchain::host())]);
        assert_eq!((all, none), (vec![Platform::Linux64], None));
    }

    #[test]
    fn only_a_std_source_tree_builds_std_with_the_cross_linker() {
        let t = verdict(
            Platform::Aarch64,
            Std::Source,
            "aarch64-linux-gnu-gcc".into(),
            true,
        )
        .unwrap();
        assert!(t.build_std);
        assert_eq!(
            t.linker,
            Some((
                "CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER".to_owned(),
                "aarch64-linux-gnu-gcc".into()
            ))
        );
        assert_eq!(
            t.describe("p"),
            "cargo build --release -p p --target aarch64-unknown-linux-gnu -Zbuild-std (RUSTC_BOOTSTRAP=1)"
        );
    }
}
