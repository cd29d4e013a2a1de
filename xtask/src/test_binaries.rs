//! The cargo test binaries of the workspace, built once and run side by side.
//!
//! `cargo test` runs its test binaries one after another, and most of ours hold one long
//! test, so one of the two cores of a CI machine idles. `cargo test --no-run
//! --message-format=json` builds them and names each executable; [`run_all`] then runs them
//! as `cargo test` would (working directory the package's, no arguments) on a few worker
//! threads, the longest first, and prints each binary's whole output when it ends.
//! (cargo-nextest does this too, but is not served prebuilt by a package registry, and
//! building it would cost more than it saves here.)

use crate::workspace;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// One test executable and where cargo would run it.
#[derive(Clone)]
pub struct TestBinary {
    /// `tests/<name>.rs`, `<crate>: unit tests` or `bin <name>: unit tests`, for the report.
    pub label: String,
    pub name: String,
    pub executable: PathBuf,
    /// The package folder: cargo runs a package's tests there.
    pub package_dir: PathBuf,
}

/// The binaries that take longest, longest first (measured in `cargo xtask test` on 2 cores); they
/// start first so that the short ones fill the other core while they run.
const LONGEST_FIRST: &[&str] = &[
    "calibration_compound",
    "calibration_loop",
    "cli_docs_commands",
    "suspended_driver_sweep",
    "calibration_iso2631_5",
    "vehicle_model",
    "numerics_modal_stepping",
    "calibration_fmu_postures",
];

/// The CLI, which the integration tests run and the build makes with them.
const CLI: &str = "seated-human";

/// `cargo test --workspace --no-run`: builds every test binary and the binaries the
/// integration tests run; returns the test binaries and the CLI executable. cargo's
/// diagnostics go to `log`.
pub fn build(log: &crate::test::Output) -> crate::Result<(Vec<TestBinary>, Option<PathBuf>)> {
    let mut cargo = workspace::cargo_without_incremental_state();
    cargo.args(["test", "--workspace", "--no-run", "--message-format=json-render-diagnostics"]);
    cargo.current_dir(workspace::root()).stdout(Stdio::piped());
    log.redirect_stderr(&mut cargo)?;
    eprintln!("xtask: running {}", workspace::describe(&cargo));
    let output = cargo.output().map_err(|e| format!("cannot run {}: {e}", workspace::describe(&cargo)))?;
    if !output.status.success() {
        return Err(format!("{} failed ({})", workspace::describe(&cargo), output.status));
    }
    let messages = String::from_utf8_lossy(&output.stdout);
    let mut binaries: Vec<TestBinary> = messages.lines().filter_map(test_artifact).collect();
    binaries.sort_by_key(|b| (LONGEST_FIRST.iter().position(|n| *n == b.name).unwrap_or(LONGEST_FIRST.len()), b.label.clone()));
    let cli = messages.lines().find_map(|line| {
        let message: serde_json::Value = serde_json::from_str(line).ok()?;
        let is_cli = message.pointer("/target/name")?.as_str()? == CLI && message.pointer("/target/kind/0")?.as_str()? == "bin";
        if !is_cli || message.pointer("/profile/test")?.as_bool()? {
            return None;
        }
        Some(PathBuf::from(message.get("executable")?.as_str()?))
    });
    Ok((binaries, cli))
}

/// A test executable from one line of cargo's JSON messages, if the line names one.
fn test_artifact(line: &str) -> Option<TestBinary> {
    let message: serde_json::Value = serde_json::from_str(line).ok()?;
    if message.get("reason")?.as_str()? != "compiler-artifact" || !message.pointer("/profile/test")?.as_bool()? {
        return None;
    }
    let executable = PathBuf::from(message.get("executable")?.as_str()?);
    let name = message.pointer("/target/name")?.as_str()?.to_string();
    let kind = message.pointer("/target/kind/0")?.as_str()?;
    let package_dir = PathBuf::from(message.get("manifest_path")?.as_str()?).parent()?.to_path_buf();
    let label = match kind {
        "test" => format!("tests/{name}.rs"),
        "lib" => format!("{name}: unit tests"),
        other => format!("{other} {name}: unit tests"),
    };
    Some(TestBinary { label, name, executable, package_dir })
}

/// The outcome of one binary.
pub struct Outcome {
    pub label: String,
    pub elapsed: Duration,
    pub passed: bool,
}

/// Runs `binaries` (those named in `skip` excepted) on `workers` threads, with `env` set,
/// printing each one's output as it ends; the outcomes in the order they ended.
pub fn run_all(binaries: &[TestBinary], skip: &[&str], workers: usize, env: &[(&str, PathBuf)]) -> Vec<Outcome> {
    let queue = Mutex::new(binaries.iter().filter(|b| !skip.contains(&b.name.as_str())));
    let outcomes = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..workers.max(1) {
            scope.spawn(|| loop {
                let Some(binary) = queue.lock().map(|mut q| q.next()).unwrap_or(None) else { break };
                let outcome = run_one(binary, env);
                if let Ok(mut list) = outcomes.lock() {
                    list.push(outcome);
                }
            });
        }
    });
    outcomes.into_inner().unwrap_or_default()
}

fn run_one(binary: &TestBinary, env: &[(&str, PathBuf)]) -> Outcome {
    let started = Instant::now();
    let mut command = Command::new(&binary.executable);
    command.current_dir(&binary.package_dir).stdin(Stdio::null());
    for (key, value) in env {
        command.env(key, value);
    }
    let (passed, text) = match command.output() {
        Ok(out) => (out.status.success(), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))),
        Err(e) => (false, format!("cannot run {}: {e}\n", binary.executable.display())),
    };
    let elapsed = started.elapsed();
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let verdict = if passed { "passed" } else { "FAILED" };
    let _ = writeln!(out, "xtask: ---- {} ({}) ----\n{text}xtask: ---- {} {verdict} after {:.1} s ----", binary.label, binary.executable.display(), binary.label, elapsed.as_secs_f64());
    let _ = out.flush();
    Outcome { label: binary.label.clone(), elapsed, passed }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn artifact(kind: &str, name: &str, test: bool) -> String {
        format!(
            r#"{{"reason":"compiler-artifact","manifest_path":"/w/Cargo.toml","target":{{"kind":["{kind}"],"name":"{name}"}},"profile":{{"test":{test}}},"executable":"/w/target/debug/deps/{name}-1","fresh":true}}"#
        )
    }

    #[test]
    fn reads_test_executables_and_where_to_run_them() {
        let b = test_artifact(&artifact("test", "calibration_loop", true)).unwrap();
        assert_eq!((b.label.as_str(), b.name.as_str()), ("tests/calibration_loop.rs", "calibration_loop"));
        assert_eq!(b.executable, PathBuf::from("/w/target/debug/deps/calibration_loop-1"));
        assert_eq!(b.package_dir, PathBuf::from("/w"));
        assert_eq!(test_artifact(&artifact("lib", "seated_human", true)).unwrap().label, "seated_human: unit tests");
        assert_eq!(test_artifact(&artifact("bin", "xtask", true)).unwrap().label, "bin xtask: unit tests");
    }

    #[test]
    fn other_messages_are_not_tests() {
        assert!(test_artifact(&artifact("bin", "seated-human", false)).is_none());
        assert!(test_artifact(r#"{"reason":"build-finished","success":true}"#).is_none());
        assert!(test_artifact("warning: not json").is_none());
    }
}
