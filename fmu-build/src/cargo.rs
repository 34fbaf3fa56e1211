//! Building an FMU's cdylib in release mode with the cargo that runs us,
//! for the host or a cross target.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::toolchain::Toolchain;
use crate::PackError;

/// `cargo build --release -p <package>` in `root` with `toolchain`'s
/// target; the path of the shared library it produced, read from cargo's
/// JSON messages (so `CARGO_TARGET_DIR`, the target folder and `[lib]
/// name` need no guessing).
pub fn build_cdylib(
    root: &Path,
    package: &str,
    toolchain: &Toolchain,
) -> Result<PathBuf, PackError> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let command = toolchain.describe(package);
    eprintln!("fmu-build: {command}");
    let mut build = Command::new(cargo);
    build.current_dir(root).args([
        "build",
        "--release",
        "--message-format=json-render-diagnostics",
        "-p",
        package,
    ]);
    toolchain.apply(&mut build);
    let output = build
        .stderr(Stdio::inherit())
        .output()
        .map_err(|source| PackError::Spawn {
            command: command.clone(),
            source,
        })?;
    if !output.status.success() {
        return Err(PackError::Build {
            command,
            status: output.status.to_string(),
        });
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    let libraries = cdylibs(&stdout, toolchain.platform.extension());
    match libraries.as_slice() {
        [one] => Ok(one.clone()),
        _ => Err(PackError::Artifact {
            package: package.to_owned(),
            found: libraries,
        }),
    }
}

/// The `.<extension>` files (`so`, `dll`) of every `cdylib` artifact in
/// cargo's JSON message stream; a Windows build also lists the import
/// library `.dll.a`, which is not the DLL.
fn cdylibs(messages: &str, extension: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for line in messages.lines() {
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(line) else {
            continue;
        };
        if msg["reason"] != "compiler-artifact" {
            continue;
        }
        let is_cdylib = msg["target"]["kind"]
            .as_array()
            .is_some_and(|kinds| kinds.iter().any(|k| k == "cdylib"));
        if !is_cdylib {
            continue;
        }
        for file in msg["filenames"].as_array().into_iter().flatten() {
            let path = file.as_str().map(PathBuf::from);
            if let Some(f) = path.filter(|f| f.extension().is_some_and(|e| e == extension)) {
                out.push(f);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cdylib_is_found_among_cargo_messages() {
        let messages = r#"{"reason":"compiler-artifact","target":{"kind":["lib"],"name":"wishbone"},"filenames":["/t/release/libwishbone.rlib"]}
not json at all
{"reason":"compiler-artifact","target":{"kind":["cdylib","rlib"],"name":"fx"},"filenames":["/t/release/libfx.so","/t/release/libfx.rlib"]}
{"reason":"compiler-artifact","target":{"kind":["cdylib"],"name":"fx"},"filenames":["/t/w/release/fx.dll","/t/w/release/libfx.dll.a"]}
{"reason":"build-finished","success":true}"#;
        assert_eq!(
            cdylibs(messages, "so"),
            [PathBuf::from("/t/release/libfx.so")]
        );
        assert_eq!(
            cdylibs(messages, "dll"),
            [PathBuf::from("/t/w/release/fx.dll")]
        );
    }
}
