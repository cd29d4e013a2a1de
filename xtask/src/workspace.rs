//! Where things are: workspace root, cargo's target directory, and running commands.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Root of the workspace (the parent of the xtask crate).
pub fn root() -> PathBuf {
    let manifest_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest_dir
        .parent()
        .expect("xtask lives one level below the workspace root")
        .to_path_buf()
}

/// The program to call for cargo (the one that runs us, when known).
pub fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string())
}

/// cargo for a build that is made once and not edited: without the incremental compilation
/// state (`CARGO_INCREMENTAL=0`, unless set by the caller). From a fresh clone that state
/// costs a quarter of the compile time of the optimised library (measured: 204 s → 154 s of
/// CPU); a later incremental `cargo test` reuses the artifacts all the same.
pub fn cargo_without_incremental_state() -> Command {
    let mut command = Command::new(cargo());
    if std::env::var_os("CARGO_INCREMENTAL").is_none() {
        command.env("CARGO_INCREMENTAL", "0");
    }
    command
}

/// Cargo's target directory as cargo itself resolves it (honours `CARGO_TARGET_DIR`
/// and `build.target-dir`), falling back to `<root>/target`.
pub fn target_dir() -> PathBuf {
    if let Ok(dir) = std::env::var("CARGO_TARGET_DIR") {
        let dir = PathBuf::from(dir);
        return if dir.is_absolute() { dir } else { root().join(dir) };
    }
    let output = Command::new(cargo())
        .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
        .current_dir(root())
        .output();
    if let Ok(output) = output {
        if output.status.success() {
            if let Ok(json) = serde_json::from_slice::<serde_json::Value>(&output.stdout) {
                if let Some(dir) = json.get("target_directory").and_then(|d| d.as_str()) {
                    return PathBuf::from(dir);
                }
            }
        }
    }
    root().join("target")
}

/// Run a command in `dir`, echoing it; an error if it cannot start or exits non-zero.
pub fn run(command: &mut Command, dir: &Path) -> crate::Result<()> {
    command.current_dir(dir);
    eprintln!("xtask: running {}", describe(command));
    let status = command
        .status()
        .map_err(|e| format!("cannot run {}: {e}", describe(command)))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{} failed ({status})", describe(command)))
    }
}

pub fn describe(command: &Command) -> String {
    let mut s = command.get_program().to_string_lossy().into_owned();
    for arg in command.get_args() {
        s.push(' ');
        s.push_str(&arg.to_string_lossy());
    }
    s
}

/// Whether `program` is found on PATH.
pub fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .map(|paths| std::env::split_paths(&paths).any(|p| p.join(program).is_file()))
        .unwrap_or(false)
}
