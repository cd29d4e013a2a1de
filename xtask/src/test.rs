//! `cargo xtask test`: every test of the project, in the order that lets each part use the
//! freshly packaged FMU:
//! 0. on Debian as root, install `libclang-dev` (bindgen of the `fmi` importer crate, a
//!    dev-dependency, needs it) and `valgrind` (step 4) when missing;
//! 1. package the FMU (`cargo xtask fmu`) and build the `seated-human` CLI in release;
//! 2. `cargo test --workspace --no-fail-fast` (the Rust importer test then drives the packaged FMU);
//! 3. the fmpy tests in `fmu-tests/`, in a virtual environment `fmu-tests/.venv` created and
//!    filled from `fmu-tests/requirements.txt` (then `requirements-ignore-requires-python.txt`
//!    with `--no-deps --ignore-requires-python`: phonometry declares Python ≥ 3.13 but its
//!    vibration modules run on 3.11) when missing or when the requirements changed;
//! 4. the same fmpy tests with the interpreter under valgrind memcheck (`scripts/memcheck.py`:
//!    any invalid access, uninitialised use or definite leak in an FMU binary fails).
//!
//! Every step runs even when an earlier one failed (so one run shows all failures); the
//! exit code is non-zero if any failed.

use crate::workspace;
use std::path::Path;
use std::process::Command;

pub fn run() -> crate::Result<()> {
    let root = workspace::root();
    let mut failures: Vec<String> = Vec::new();
    ensure_system_packages();

    let fmu = match crate::package::build_fmus() {
        Ok(fmus) => fmus.into_iter().find(|f| f.info.model_identifier == "SeatedHuman").map(|f| f.path),
        Err(e) => {
            failures.push(format!("packaging: {e}"));
            None
        }
    };

    // the command-line tool, whose `export --json` is the reference of the FRF test
    let mut cli_build = Command::new(workspace::cargo());
    cli_build.args(["build", "--release", "-p", "seated-human", "--bin", "seated-human"]);
    let cli = match workspace::run(&mut cli_build, &root) {
        Ok(()) => Some(workspace::target_dir().join("release").join("seated-human")),
        Err(e) => {
            failures.push(e);
            None
        }
    };

    let mut cargo_test = Command::new(workspace::cargo());
    cargo_test.args(["test", "--workspace", "--no-fail-fast"]);
    if let Some(path) = &fmu {
        cargo_test.env("SEATED_HUMAN_FMU", path);
    }
    if let Err(e) = workspace::run(&mut cargo_test, &root) {
        failures.push(e);
    }

    match python_env(&root) {
        Ok(python) => {
            let mut pytest = Command::new(&python);
            pytest.args(["-m", "pytest", "fmu-tests", "-q"]);
            pytest.env("CARGO_TARGET_DIR", workspace::target_dir());
            if let Some(path) = &fmu {
                pytest.env("SEATED_HUMAN_FMU", path);
            }
            if let Some(path) = &cli {
                pytest.env("SEATED_HUMAN_CLI", path);
            }
            if let Err(e) = workspace::run(&mut pytest, &root) {
                failures.push(e);
            }
            // 4. the same fmu-tests once more, the interpreter under valgrind memcheck
            let mut memcheck = Command::new(&python);
            memcheck.arg("scripts/memcheck.py");
            memcheck.env("CARGO_TARGET_DIR", workspace::target_dir());
            if let Some(path) = &fmu {
                memcheck.env("SEATED_HUMAN_FMU", path);
            }
            if let Some(path) = &cli {
                memcheck.env("SEATED_HUMAN_CLI", path);
            }
            if let Err(e) = workspace::run(&mut memcheck, &root) {
                failures.push(format!("memcheck: {e}"));
            }
        }
        Err(e) => failures.push(format!("Python environment: {e}")),
    }

    if failures.is_empty() {
        eprintln!("xtask: all tests passed");
        Ok(())
    } else {
        Err(format!("{} step(s) failed:\n  {}", failures.len(), failures.join("\n  ")))
    }
}

/// The venv's python, created and installed from the pinned requirements if needed.
/// A stamp file holding the requirements it was installed from avoids reinstalling.
fn python_env(root: &Path) -> crate::Result<std::path::PathBuf> {
    let tests = root.join("fmu-tests");
    let venv = tests.join(".venv");
    let python = venv.join("bin").join("python");
    let requirements = tests.join("requirements.txt");
    // packages whose declared Requires-Python excludes the 3.11 interpreter although the
    // parts the tests use run on it: installed without their dependencies and that check
    let unchecked = tests.join("requirements-ignore-requires-python.txt");
    let read = |path: &Path| std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()));
    let wanted = read(&requirements)? + &read(&unchecked)?;
    let stamp = venv.join("installed-requirements.txt");
    if std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) && python.is_file() {
        return Ok(python);
    }
    if !python.is_file() {
        let interpreter = std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string());
        workspace::run(Command::new(&interpreter).args(["-m", "venv"]).arg(&venv), root)
            .map_err(|e| format!("{e} (needs python3 with the venv module; Debian: python3-venv)"))?;
    }
    workspace::run(
        Command::new(&python)
            .args(["-m", "pip", "install", "--disable-pip-version-check", "-q", "-r"])
            .arg(&requirements),
        root,
    )?;
    workspace::run(
        Command::new(&python)
            .args(["-m", "pip", "install", "--disable-pip-version-check", "-q", "--no-deps", "--ignore-requires-python", "-r"])
            .arg(&unchecked),
        root,
    )?;
    std::fs::write(&stamp, &wanted).map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    Ok(python)
}

/// Debian packages the tests need: `libclang-dev` for the bindings of the `fmi` importer
/// crate (a dev-dependency, tests/importer_fmi_crate.rs; bindgen needs libclang) and
/// `valgrind` for the memcheck run of the fmu-tests. Installed when missing and this runs
/// as root with apt-get; otherwise says what is missing.
fn ensure_system_packages() {
    let missing: Vec<&str> = [("libclang-dev", "bindgen of the fmi importer crate"), ("valgrind", "the memcheck run of the fmu-tests")]
        .into_iter()
        .chain(crate::platforms::SYSTEM_PACKAGES)
        .filter(|(package, _)| {
            !Command::new("dpkg-query")
                .args(["-W", "-f=${Status}", package])
                .output()
                .map(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
                .unwrap_or(false)
        })
        .map(|(package, why)| {
            eprintln!("xtask: {package} is not installed ({why})");
            package
        })
        .collect();
    if missing.is_empty() {
        return;
    }
    let root_user = Command::new("id").arg("-u").output().map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0").unwrap_or(false);
    let apt = Command::new("apt-get").arg("--version").output().is_ok();
    if !(root_user && apt) {
        eprintln!("xtask: cannot install {} here (needs apt-get as root)", missing.join(", "));
        return;
    }
    eprintln!("xtask: installing {}", missing.join(", "));
    let mut install = vec!["install", "-y", "-qq"];
    install.extend(&missing);
    for args in [&["update", "-qq"][..], &install[..]] {
        match Command::new("apt-get").args(args).env("DEBIAN_FRONTEND", "noninteractive").status() {
            Ok(status) if status.success() => {}
            other => {
                eprintln!("xtask: apt-get {} failed: {other:?}", args.join(" "));
                return;
            }
        }
    }
}
