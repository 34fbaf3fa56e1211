//! The platforms an FMU's binary is built for, and where each one goes.
//!
//! FMI 2.0 names `linux64`, `win64` and `darwin64` folders but no ARM
//! platform, and an importer on aarch64 Linux looks in `linux64/`. So the
//! x86_64 Linux `.so` and the Windows `.dll` share one archive, and the
//! aarch64 `.so` goes into its own archive under `target/fmu/aarch64/`,
//! in a `linux64/` folder of its own.

use std::fmt;

/// One binary of an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    /// x86_64 Linux: the host build, `binaries/linux64/<id>.so`.
    Linux64,
    /// x86_64 Windows (mingw-w64), `binaries/win64/<id>.dll`.
    Win64,
    /// aarch64 Linux, `binaries/linux64/<id>.so` of the aarch64 archive.
    Aarch64,
}

impl Platform {
    /// Every platform (`--platforms all`), in archive order.
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Aarch64];

    /// The name `--platforms` takes.
    pub fn name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Aarch64 => "aarch64",
        }
    }

    /// The folder under `binaries/` in the archive.
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64 => "linux64",
            Platform::Win64 => "win64",
        }
    }

    /// The subfolder of `target/fmu/` whose archive holds this binary
    /// (`""`: `target/fmu/` itself).
    pub fn archive_dir(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Win64 => "",
            Platform::Aarch64 => "aarch64",
        }
    }

    /// The file extension of the shared library.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64 => "so",
            Platform::Win64 => "dll",
        }
    }

    /// The archive path of the binary of model `identifier`.
    pub fn binary_path(self, identifier: &str) -> String {
        format!(
            "binaries/{}/{identifier}.{}",
            self.folder(),
            self.extension()
        )
    }

    /// The Rust target triple of a cross build; `None` for the host build.
    pub fn triple(self) -> Option<&'static str> {
        match self {
            Platform::Linux64 => None,
            Platform::Win64 => Some("x86_64-pc-windows-gnu"),
            Platform::Aarch64 => Some("aarch64-unknown-linux-gnu"),
        }
    }

    /// The cross linker of a cross build and the Debian package that has it.
    pub fn linker(self) -> Option<(&'static str, &'static str)> {
        match self {
            Platform::Linux64 => None,
            Platform::Win64 => Some(("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")),
            Platform::Aarch64 => Some(("aarch64-linux-gnu-gcc", "gcc-aarch64-linux-gnu")),
        }
    }

    /// Extra `rustc` flags of the platform's build: a PE header carries the
    /// link time unless told not to, and the archive must be the same
    /// bytes for the same sources.
    pub fn rustflags(self) -> Option<&'static str> {
        match self {
            Platform::Win64 => Some("-C link-arg=-Wl,--no-insert-timestamp"),
            Platform::Linux64 | Platform::Aarch64 => None,
        }
    }

    /// What the binary runs on, for the FMU's documentation (the floors
    /// `tests/fmpy/test_platforms.py` checks).
    pub fn runs_on(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64 Linux, glibc 2.34 or newer",
            Platform::Win64 => "x86_64 Windows 10 or newer",
            Platform::Aarch64 => "aarch64 Linux, glibc 2.34 or newer",
        }
    }

    /// `--platforms linux64,win64`: each name once, in [`Platform::ALL`] order;
    /// `all` is every platform.
    pub fn parse_list(list: &str) -> Result<Vec<Platform>, String> {
        if list.trim() == "all" {
            return Ok(Platform::ALL.to_vec());
        }
        let mut chosen = Vec::new();
        for name in list.split(',').map(str::trim) {
            let p = Platform::ALL
                .into_iter()
                .find(|p| p.name() == name)
                .ok_or_else(|| {
                    format!(
                        "unknown platform `{name}` in --platforms (choose from {}, or all)",
                        Platform::ALL.map(Platform::name).join(", ")
                    )
                })?;
            if !chosen.contains(&p) {
                chosen.push(p);
            }
        }
        chosen.sort_by_key(|p| Platform::ALL.iter().position(|q| q == p));
        Ok(chosen)
    }
}

impl fmt::Display for Platform {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_aarch64_binary_keeps_the_linux64_folder_in_its_own_archive() {
        assert_eq!(Platform::Aarch64.binary_path("M"), "binaries/linux64/M.so");
        assert_eq!(Platform::Win64.binary_path("M"), "binaries/win64/M.dll");
        assert_eq!(
            Platform::Linux64.archive_dir(),
            Platform::Win64.archive_dir()
        );
        assert_ne!(
            Platform::Linux64.archive_dir(),
            Platform::Aarch64.archive_dir()
        );
    }

    #[test]
    fn platform_lists_parse_in_archive_order_and_refuse_unknown_names() {
        assert_eq!(
            Platform::parse_list("aarch64,linux64,aarch64"),
            Ok(vec![Platform::Linux64, Platform::Aarch64])
        );
        let err = Platform::parse_list("linux64,darwin64").unwrap_err();
        assert!(err.contains("darwin64") && err.contains("win64"), "{err}");
    }
}
