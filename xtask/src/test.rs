//! `cargo xtask test [--full]`: every test of the project, as one list of stages ([`stages`]).
//! The stages run one after another; the steps of one stage run at the same time, so that
//! both cores of a CI machine stay busy. The steps:
//! 1. on Debian as root, install `libclang-dev` (bindgen of the `fmi` importer crate, a
//!    dev-dependency, needs it) and `valgrind` when missing;
//! 2. at the same time: build every cargo test binary and the `seated-human` CLI (test
//!    profile, `cargo test --workspace --no-run`); package the FMUs for every platform
//!    (`cargo xtask fmu`: linux64, win64, darwin64, after installing `llvm`, `wine64`,
//!    `gcc-mingw-w64-x86-64` and `chromium` for the rendering test), so that `fmu-tests/test_platforms.py` checks all three;
//!    create and fill the virtual environment `fmu-tests/.venv` from
//!    `fmu-tests/requirements.txt` (then `requirements-ignore-requires-python.txt` with
//!    `--no-deps --ignore-requires-python`: phonometry declares Python ≥ 3.13 but its
//!    vibration modules run on 3.11) when missing or when the requirements changed;
//! 3. the Rust master's coupled ride (`tests/coupling_fmi_rs.rs`), which the fmpy and
//!    OMSimulator coupling tests compare with;
//! 4. the cargo test binaries, two at a time, longest first (`crate::test_binaries`; the
//!    Rust importer tests drive the packaged FMU), and the doc tests, while the fmpy tests
//!    in `fmu-tests/` run; among them the memcheck pass: a C importer runs every packaged FMU
//!    binary under valgrind (`fmu-tests/test_valgrind.py`);
//! 5. with `--full` only: the whole fmu-tests suite runs once more with the interpreter
//!    under valgrind memcheck (`scripts/memcheck.py`, about 20 minutes on 2 cores).
//!
//! Every step runs even when an earlier one failed (so one run shows all failures; a step
//! whose input is missing fails saying so); the exit code is non-zero if any failed. The
//! output of the first step of a stage is shown as it comes, that of the others (in
//! `<target>/xtask-test/<step>.log`) when the stage is over. At the end: the wall time of
//! every step and of the whole run.

use crate::workspace;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// What earlier steps made for later ones.
#[derive(Default)]
struct Products {
    /// The packaged SeatedHuman FMU (the others lie beside it).
    fmu: OnceLock<PathBuf>,
    /// The `seated-human` CLI of the test build.
    cli: OnceLock<PathBuf>,
    /// The cargo test binaries.
    tests: OnceLock<Vec<crate::test_binaries::TestBinary>>,
    /// The fmu-tests venv's interpreter.
    python: OnceLock<PathBuf>,
}

impl Products {
    fn needed<'a, T>(item: &'a OnceLock<T>, what: &str) -> crate::Result<&'a T> {
        item.get().ok_or_else(|| format!("not run: {what} is missing (an earlier step failed)"))
    }
}

/// Where a step's commands write: the terminal, or a log shown when its stage is over.
pub enum Output {
    Terminal,
    Log(PathBuf),
}

fn open_log(path: &Path) -> crate::Result<File> {
    File::options().create(true).append(true).open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))
}

impl Output {
    /// Sends the command's stderr to the log (or leaves it on the terminal).
    pub fn redirect_stderr(&self, command: &mut Command) -> crate::Result<()> {
        if let Output::Log(path) = self {
            command.stdin(Stdio::null()).stderr(open_log(path)?);
        }
        Ok(())
    }

    fn run(&self, command: &mut Command) -> crate::Result<()> {
        if let Output::Log(path) = self {
            let log = open_log(path)?;
            let copy = log.try_clone().map_err(|e| format!("cannot open {}: {e}", path.display()))?;
            command.stdin(Stdio::null()).stdout(log).stderr(copy);
        }
        workspace::run(command, &workspace::root())
    }
}

struct Step {
    name: &'static str,
    run: fn(&Products, &Output) -> crate::Result<()>,
}

/// The whole test run; see the module documentation.
fn stages(full: bool) -> Vec<Vec<Step>> {
    let mut stages = vec![
        vec![Step { name: "system packages", run: |_, _| ensure_system_packages() }],
        vec![
            Step { name: "build test binaries and CLI", run: build_tests },
            Step { name: "package FMUs", run: package },
            Step { name: "Python environment", run: python_env },
        ],
        // the fmpy and OMSimulator coupling tests compare with the Rust master's recorded ride
        vec![Step { name: "Rust master ride (coupling_fmi_rs)", run: rust_master_ride }],
        vec![Step { name: "cargo test binaries", run: cargo_test }, Step { name: "fmu-tests (pytest, C driver memcheck)", run: pytest }],
    ];
    if full {
        stages.push(vec![Step { name: "fmu-tests under valgrind (scripts/memcheck.py)", run: memcheck_whole_suite }]);
    }
    stages
}

pub fn run(full: bool) -> crate::Result<()> {
    let logs = workspace::target_dir().join("xtask-test");
    std::fs::create_dir_all(&logs).map_err(|e| format!("cannot create {}: {e}", logs.display()))?;
    let products = Products::default();
    let started = Instant::now();
    let mut times: Vec<(&str, Duration, Option<String>)> = Vec::new();
    let mut stage_cpu: Vec<String> = Vec::new();
    for stage in stages(full) {
        let cpu_before = children_cpu_seconds();
        let outputs: Vec<Output> = stage
            .iter()
            .enumerate()
            .map(|(i, step)| if i == 0 { Output::Terminal } else { Output::Log(logs.join(log_name(step.name))) })
            .collect();
        for output in &outputs {
            if let Output::Log(path) = output {
                let _ = std::fs::remove_file(path);
            }
        }
        let results: Vec<(Duration, crate::Result<()>)> = std::thread::scope(|scope| {
            let handles: Vec<_> = stage
                .iter()
                .zip(&outputs)
                .map(|(step, output)| {
                    let products = &products;
                    scope.spawn(move || {
                        let t = Instant::now();
                        let result = (step.run)(products, output);
                        (t.elapsed(), result)
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap_or_else(|_| (Duration::ZERO, Err("panicked".into())))).collect()
        });
        for ((step, output), (elapsed, result)) in stage.iter().zip(&outputs).zip(results) {
            if let Output::Log(path) = output {
                show_log(step.name, path);
            }
            eprintln!("xtask: step '{}' {} after {:.0} s", step.name, if result.is_ok() { "passed" } else { "FAILED" }, elapsed.as_secs_f64());
            times.push((step.name, elapsed, result.err()));
        }
        if let (Some(before), Some(after)) = (cpu_before, children_cpu_seconds()) {
            let names: Vec<&str> = stage.iter().map(|s| s.name).collect();
            stage_cpu.push(format!("{:>7.1} s  {}", after - before, names.join(" + ")));
        }
    }
    eprintln!("xtask: wall time per step (steps of one stage ran at the same time):");
    for (name, elapsed, error) in &times {
        eprintln!("xtask:   {:>7.1} s  {name}{}", elapsed.as_secs_f64(), if error.is_some() { "  FAILED" } else { "" });
    }
    eprintln!("xtask:   {:>7.1} s  total", started.elapsed().as_secs_f64());
    // on a shared machine the wall time says little; the CPU time says what the run costs
    eprintln!("xtask: CPU time (user + system) of the commands per stage:");
    for line in &stage_cpu {
        eprintln!("xtask:   {line}");
    }
    let failures: Vec<String> = times.into_iter().filter_map(|(name, _, e)| e.map(|e| format!("{name}: {e}"))).collect();
    if failures.is_empty() {
        eprintln!("xtask: all tests passed");
        Ok(())
    } else {
        Err(format!("{} step(s) failed:\n  {}", failures.len(), failures.join("\n  ")))
    }
}

/// CPU seconds (user + system) used so far by the finished child processes and the
/// descendants they waited for.
#[cfg(unix)]
fn children_cpu_seconds() -> Option<f64> {
    // SAFETY: rusage is plain data; getrusage fills the struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage) } != 0 {
        return None;
    }
    let seconds = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    Some(seconds(usage.ru_utime) + seconds(usage.ru_stime))
}

#[cfg(not(unix))]
fn children_cpu_seconds() -> Option<f64> {
    None
}

fn log_name(step: &str) -> String {
    let name: String = step.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '-' }).collect();
    format!("{name}.log")
}

fn show_log(step: &str, path: &Path) {
    // a step that ran no command through its log (e.g. packaging, which prints as it goes)
    if !path.exists() {
        return;
    }
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| format!("(no output: {e})\n"));
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "xtask: ---- output of '{step}' ({}) ----\n{text}xtask: ---- end of '{step}' ----", path.display());
    let _ = out.flush();
}

/// The platforms the test command packages and checks: all three (linux64, win64 under
/// Wine, darwin64 by its symbols).
fn tested_platform_names() -> String {
    crate::platforms::ALL.iter().map(|p| p.folder()).collect::<Vec<_>>().join(",")
}

fn package(products: &Products, output: &Output) -> crate::Result<()> {
    use crate::platforms::{self, ALL};
    // The cross linkers, llvm-lipo and Wine of the platform tests install while the zig-linked
    // platforms compile (they need none of them): on a bare machine the download and the
    // compile overlap instead of adding up.
    let (installed, zig_linked) = std::thread::scope(|scope| {
        let install = scope.spawn(|| ensure_debian_packages(&platforms::SYSTEM_PACKAGES, output));
        let zig_linked = platforms::build_zig_linked(&ALL);
        (install.join().unwrap_or_else(|_| Err("the package installation panicked".into())), zig_linked)
    });
    installed?;
    zig_linked?;
    let fmus = crate::package::build_fmus_with(crate::package::Binaries::Platforms(&ALL))?;
    if let Some(fmu) = fmus.into_iter().find(|f| f.info.model_identifier == "SeatedHuman") {
        let _ = products.fmu.set(fmu.path);
    }
    Ok(())
}

/// Every cargo test binary, and the CLI they and the fmpy tests run.
fn build_tests(products: &Products, output: &Output) -> crate::Result<()> {
    let (binaries, cli) = crate::test_binaries::build(output)?;
    eprintln!("xtask: {} test binaries built", binaries.len());
    let _ = products.tests.set(binaries);
    let _ = products.cli.set(cli.ok_or("the test build made no seated-human executable")?);
    Ok(())
}

/// The test binary that records the Rust master's ride.
const RUST_MASTER_RIDE: &str = "coupling_fmi_rs";

fn test_environment(products: &Products) -> Vec<(&'static str, PathBuf)> {
    // without a packaged FMU the tests that need it fail, saying so; the others still run
    let mut env = Vec::new();
    if let Some(fmu) = products.fmu.get() {
        env.push(("SEATED_HUMAN_FMU", fmu.clone()));
    }
    if let Some(cli) = products.cli.get() {
        env.push(("SEATED_HUMAN_CLI", cli.clone()));
    }
    env
}

fn outcomes_result(outcomes: &[crate::test_binaries::Outcome]) -> crate::Result<()> {
    let failed: Vec<&str> = outcomes.iter().filter(|o| !o.passed).map(|o| o.label.as_str()).collect();
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("failed: {}", failed.join(", ")))
    }
}

/// `tests/coupling_fmi_rs.rs`: the Rust master drives the packaged FMUs and writes the ride
/// (and the monolithic reference) that fmu-tests/test_coupling.py and test_omsimulator.py
/// compare with, before pytest starts beside the other Rust tests.
fn rust_master_ride(products: &Products, _: &Output) -> crate::Result<()> {
    Products::needed(&products.fmu, "the packaged FMU")?;
    let binaries = Products::needed(&products.tests, "the list of test binaries")?;
    let ride: Vec<_> = binaries.iter().filter(|b| b.name == RUST_MASTER_RIDE).cloned().collect();
    if ride.is_empty() {
        return Err(format!("no test binary {RUST_MASTER_RIDE}"));
    }
    outcomes_result(&crate::test_binaries::run_all(&ride, &[], 1, &test_environment(products)))
}

/// The other test binaries, two at a time, then the doc tests.
fn cargo_test(products: &Products, output: &Output) -> crate::Result<()> {
    let binaries = Products::needed(&products.tests, "the list of test binaries")?;
    let workers = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(2).min(2);
    let outcomes = crate::test_binaries::run_all(binaries, &[RUST_MASTER_RIDE], workers, &test_environment(products));
    let mut slowest: Vec<&crate::test_binaries::Outcome> = outcomes.iter().collect();
    slowest.sort_by(|a, b| b.elapsed.cmp(&a.elapsed));
    eprintln!("xtask: slowest test binaries:");
    for o in slowest.iter().take(8) {
        eprintln!("xtask:   {:>7.1} s  {}", o.elapsed.as_secs_f64(), o.label);
    }
    let mut doc = workspace::cargo_without_incremental_state();
    doc.args(["test", "--workspace", "--doc"]);
    let doc_result = output.run(&mut doc).map_err(|e| format!("doc tests: {e}"));
    outcomes_result(&outcomes).and(doc_result)
}

/// A command of the fmu-tests venv's python, told where the FMU and the CLI are.
fn python_command(products: &Products) -> crate::Result<Command> {
    let mut command = Command::new(Products::needed(&products.python, "the Python environment")?);
    command.env("CARGO_TARGET_DIR", workspace::target_dir());
    command.env("SEATED_HUMAN_FMU", Products::needed(&products.fmu, "the packaged FMU")?);
    command.env("SEATED_HUMAN_CLI", Products::needed(&products.cli, "the seated-human CLI")?);
    command.env("SEATED_HUMAN_PLATFORMS", tested_platform_names());
    Ok(command)
}

/// pytest with two workers (pytest-xdist), each taking whole files (`--dist loadfile`: a
/// file's module fixtures are made once): with the cargo test binaries' two workers ending
/// first, one pytest process alone left a core idle for the last third of the stage.
fn pytest(products: &Products, output: &Output) -> crate::Result<()> {
    let mut pytest = python_command(products)?;
    let workers = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(2).min(2).to_string();
    pytest.args(["-m", "pytest", "fmu-tests", "-q", "-p", "no:cacheprovider", "--durations=15", "-n", &workers, "--dist", "loadfile"]);
    output.run(&mut pytest)
}

fn memcheck_whole_suite(products: &Products, output: &Output) -> crate::Result<()> {
    let mut memcheck = python_command(products)?;
    memcheck.arg("scripts/memcheck.py");
    output.run(&mut memcheck).map_err(|e| format!("memcheck: {e}"))
}

/// The venv's python, created and installed from the pinned requirements if needed.
/// A stamp file holding the requirements it was installed from avoids reinstalling.
fn python_env(products: &Products, output: &Output) -> crate::Result<()> {
    let root = workspace::root();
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
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) || !python.is_file() {
        if !python.is_file() {
            let interpreter = std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string());
            output
                .run(Command::new(&interpreter).args(["-m", "venv"]).arg(&venv))
                .map_err(|e| format!("{e} (needs python3 with the venv module; Debian: python3-venv)"))?;
        }
        // --no-compile: Python compiles a module when it is first imported (into
        // __pycache__), not every module of numpy, scipy, pandas and dask at install time
        // (half of pip's CPU time, in the stage where the builds need both cores).
        output.run(Command::new(&python).args(["-m", "pip", "install", "--disable-pip-version-check", "-q", "--no-compile", "-r"]).arg(&requirements))?;
        output.run(
            Command::new(&python)
                .args(["-m", "pip", "install", "--disable-pip-version-check", "-q", "--no-compile", "--no-deps", "--ignore-requires-python", "-r"])
                .arg(&unchecked),
        )?;
        std::fs::write(&stamp, &wanted).map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    }
    let _ = products.python.set(python);
    Ok(())
}

/// Debian packages the tests need: `libclang-dev` for the bindings of the `fmi` importer
/// crate (a dev-dependency, tests/importer_fmi_crate.rs; bindgen needs libclang) and
/// `valgrind` for the memcheck tests of the FMU binaries.
fn ensure_system_packages() -> crate::Result<()> {
    let packages = [("libclang-dev", "bindgen of the fmi importer crate"), ("valgrind", "the memcheck tests of the FMU binaries")];
    ensure_debian_packages(&packages, &Output::Terminal)
}

/// Installs the (package, what needs it) that are missing, when this runs as root with
/// apt-get; otherwise says what is missing (the steps needing them fail, saying why).
fn ensure_debian_packages(packages: &[(&str, &str)], output: &Output) -> crate::Result<()> {
    let missing: Vec<&str> = packages
        .iter()
        .filter(|(package, _)| {
            !Command::new("dpkg-query")
                .args(["-W", "-f=${Status}", package])
                .output()
                .map(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
                .unwrap_or(false)
        })
        .map(|&(package, why)| {
            eprintln!("xtask: {package} is not installed ({why})");
            package
        })
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let root_user = Command::new("id").arg("-u").output().map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0").unwrap_or(false);
    let apt = Command::new("apt-get").arg("--version").output().is_ok();
    if !(root_user && apt) {
        eprintln!("xtask: cannot install {} here (needs apt-get as root)", missing.join(", "));
        return Ok(());
    }
    eprintln!("xtask: installing {}", missing.join(", "));
    let mut install = vec!["install", "-y", "-qq"];
    install.extend(&missing);
    for args in [&["update", "-qq"][..], &install[..]] {
        let mut apt_get = Command::new("apt-get");
        apt_get.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        output.run(&mut apt_get)?;
    }
    Ok(())
}
