//! The platforms an FMU carries (FMI 2.0 `binaries/<platform>/`) and how this Linux machine
//! builds them all from the one cdylib, without the CLI feature and with symbols stripped
//! (profile `fmu`):
//! - linux64: `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`, so the `.so` needs
//!   glibc 2.17 at most and loads on every maintained Linux;
//! - win64: `cargo build --target x86_64-pc-windows-gnu`, linked by Debian's MinGW-w64 gcc
//!   (rustc's default linker for that target), importing system DLLs only. Not zig: its
//!   linker ignores the export list rustc writes for a cdylib and exports every symbol;
//!   gcc exports just the fmi2 functions;
//! - darwin64: `x86_64-apple-darwin` and `aarch64-apple-darwin` linked by zig, merged into
//!   one universal `.dylib` by `llvm-lipo`.
//!
//! cargo-zigbuild and zig come from PyPI (`xtask/cross-requirements.txt`, pinned) into a
//! virtual environment in the target directory; the Rust targets come from `rustup target
//! add`; `llvm-lipo` from Debian's `llvm`, the MinGW linker from `gcc-mingw-w64-x86-64`. The
//! zig targets build in one cargo invocation so the two cores stay busy, win64 in a second;
//! one library serves every FMU.

use crate::workspace;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Debian packages of the cross builds and their tests (fmu-tests/test_platforms.py), for
/// the test command to install when missing: (package, what needs it).
pub const SYSTEM_PACKAGES: [(&str, &str); 4] = [
    ("llvm", "llvm-lipo of the darwin64 build, llvm-nm of its test"),
    ("wine64", "running the win64 binary in the platform tests"),
    ("gcc-mingw-w64-x86-64", "the win64 linker, and the Windows build of the platform tests' importer"),
    // not a platform tool, but installed here for the same reason: its download overlaps the compile
    ("chromium", "headless rendering of the drawings and documentation pages (fmu-tests/test_pictures_browser.py)"),
];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
}

pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Darwin64];

/// rustc's default linker of `x86_64-pc-windows-gnu`.
const MINGW_LINKER: &str = "x86_64-w64-mingw32-gcc";
/// The glibc the linux64 binary is linked against (RHEL/CentOS 7, the oldest in use).
pub const GLIBC_FLOOR: &str = "2.17";
/// The cargo profile of the FMU binaries (Cargo.toml: release, symbols stripped).
const PROFILE: &str = "fmu";
const CRATE_FILE: &str = "seated_human";

impl Platform {
    /// The folder name under `binaries/` (FMI 2.0 section 2.1).
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    /// The binary's file name in the archive for a model identifier.
    pub fn binary_name(self, model_identifier: &str) -> String {
        let extension = match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        };
        format!("{model_identifier}.{extension}")
    }

    /// The Rust targets whose libraries make up the binary.
    fn rust_targets(self) -> &'static [&'static str] {
        match self {
            Platform::Linux64 => &["x86_64-unknown-linux-gnu"],
            Platform::Win64 => &["x86_64-pc-windows-gnu"],
            Platform::Darwin64 => &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        }
    }

    /// Whether the platform is linked by its GNU toolchain instead of zig: win64, whose
    /// DLL must export the fmi2 functions only (zig exports every symbol).
    fn linked_by_gcc(self) -> bool {
        self == Platform::Win64
    }

    /// The library cargo writes for this platform's targets.
    fn cargo_output_name(self) -> String {
        match self {
            Platform::Linux64 => format!("lib{CRATE_FILE}.so"),
            Platform::Win64 => format!("{CRATE_FILE}.dll"),
            Platform::Darwin64 => format!("lib{CRATE_FILE}.dylib"),
        }
    }

    /// The platform of the machine xtask runs on.
    pub fn host() -> Platform {
        if cfg!(target_os = "windows") {
            Platform::Win64
        } else if cfg!(target_os = "macos") {
            Platform::Darwin64
        } else {
            Platform::Linux64
        }
    }
}

fn valid_names() -> String {
    ALL.iter().map(|p| p.folder()).collect::<Vec<_>>().join(", ")
}

/// `--platforms linux64,win64,darwin64`: the named platforms in the order given, without
/// repeats; an unknown or empty name is an error listing the valid ones.
pub fn parse(list: &str) -> crate::Result<Vec<Platform>> {
    let mut chosen = Vec::new();
    for name in list.split(',').map(str::trim) {
        let platform = ALL
            .into_iter()
            .find(|p| p.folder() == name)
            .ok_or_else(|| format!("--platforms: unknown platform {name:?}; valid: {}", valid_names()))?;
        if !chosen.contains(&platform) {
            chosen.push(platform);
        }
    }
    Ok(chosen)
}

/// How to build without a platform on purpose.
fn skip_hint(platforms: &[Platform], missing: Platform) -> String {
    let others: Vec<&str> = platforms.iter().filter(|p| **p != missing).map(|p| p.folder()).collect();
    if others.is_empty() {
        format!("{} is the only platform asked for", missing.folder())
    } else {
        format!("or build without it: cargo xtask fmu --platforms {}", others.join(","))
    }
}

/// The library of each platform, built for the FMUs.
pub fn build(platforms: &[Platform]) -> crate::Result<Vec<(Platform, Vec<u8>)>> {
    let zigbuild = prepare(platforms, true)?;
    let started = Instant::now();
    let (with_gcc, with_zig): (Vec<Platform>, Vec<Platform>) = platforms.iter().partition(|p| p.linked_by_gcc());
    // one cargo invocation per linker: zig's (targets with the glibc floor) and plain cargo's
    build_group(&with_zig, Some(&zigbuild))?;
    build_group(&with_gcc, None)?;
    eprintln!(
        "xtask: built {} in {:.0} s",
        platforms.iter().map(|p| p.folder()).collect::<Vec<_>>().join(", "),
        started.elapsed().as_secs_f64()
    );
    platforms.iter().map(|&p| Ok((p, collect(p)?))).collect()
}

/// The libraries of the zig-linked platforms among `platforms` (linux64, darwin64's two
/// slices), without the Debian tools that win64's link and darwin64's merge need: the test
/// command builds them while it installs those; [`build`] then finds them up to date.
pub fn build_zig_linked(platforms: &[Platform]) -> crate::Result<()> {
    let with_zig: Vec<Platform> = platforms.iter().copied().filter(|p| !p.linked_by_gcc()).collect();
    let zigbuild = prepare(&with_zig, false)?;
    build_group(&with_zig, Some(&zigbuild))
}

/// One cargo invocation for the targets of `group`: zig's linker, or the targets' own.
fn build_group(group: &[Platform], zigbuild: Option<&Zigbuild>) -> crate::Result<()> {
    if group.is_empty() {
        return Ok(());
    }
    let mut cargo = fmu_build_command(zigbuild);
    for target in group.iter().flat_map(|p| p.rust_targets()) {
        cargo.args(["--target", &if zigbuild.is_some() { zig_target(target) } else { target.to_string() }]);
    }
    workspace::run(&mut cargo, &workspace::root())
}

/// The library for the host only, with plain cargo (no cross tools): `cargo xtask demo`.
pub fn build_host() -> crate::Result<(Platform, Vec<u8>)> {
    let platform = Platform::host();
    workspace::run(&mut fmu_build_command(None), &workspace::root())?;
    let path = workspace::target_dir().join(PROFILE).join(platform.cargo_output_name());
    Ok((platform, read(&path)?))
}

/// `cargo build` (or `cargo zigbuild` from its virtual environment) of the FMU library.
fn fmu_build_command(zigbuild: Option<&Zigbuild>) -> Command {
    let mut command = match zigbuild {
        Some(tools) => {
            let mut c = Command::new(&tools.program);
            c.arg("zigbuild");
            // cargo-zigbuild finds zig as `python3 -m ziglang` of the venv
            c.env("PATH", prepend_path(tools.program.parent().unwrap_or(Path::new("."))));
            c.env("CARGO", workspace::cargo());
            c
        }
        None => {
            let mut c = Command::new(workspace::cargo());
            c.arg("build");
            c
        }
    };
    command.args(["--profile", PROFILE, "-p", "seated-human", "--lib", "--no-default-features"]);
    command
}

/// The target name cargo-zigbuild takes: linux with the glibc version appended.
fn zig_target(target: &str) -> String {
    if target.ends_with("-linux-gnu") {
        format!("{target}.{GLIBC_FLOOR}")
    } else {
        target.to_string()
    }
}

fn target_library(target: &str, platform: Platform) -> PathBuf {
    workspace::target_dir().join(target).join(PROFILE).join(platform.cargo_output_name())
}

/// The built file of a platform; for darwin64 the two slices merged by llvm-lipo.
fn collect(platform: Platform) -> crate::Result<Vec<u8>> {
    let targets = platform.rust_targets();
    if targets.len() == 1 {
        return read(&target_library(targets[0], platform));
    }
    let universal = workspace::target_dir().join("universal-apple-darwin").join(platform.cargo_output_name());
    std::fs::create_dir_all(universal.parent().unwrap_or(Path::new(".")))
        .map_err(|e| format!("cannot create the folder of {}: {e}", universal.display()))?;
    let lipo = llvm_tool("llvm-lipo").ok_or("llvm-lipo disappeared during the build")?;
    let mut merge = Command::new(lipo);
    merge.arg("-create").arg("-output").arg(&universal);
    for target in targets {
        merge.arg(target_library(target, platform));
    }
    workspace::run(&mut merge, &workspace::root())?;
    read(&universal)
}

pub fn read(path: &Path) -> crate::Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

fn prepend_path(dir: &Path) -> std::ffi::OsString {
    let mut paths = vec![dir.to_path_buf()];
    if let Some(old) = std::env::var_os("PATH") {
        paths.extend(std::env::split_paths(&old));
    }
    std::env::join_paths(paths).unwrap_or_default()
}

/// An LLVM tool on PATH or in Debian's versioned `/usr/lib/llvm-*/bin` (the `llvm`
/// package links only some tools into /usr/bin), newest version first.
pub fn llvm_tool(name: &str) -> Option<PathBuf> {
    if workspace::on_path(name) {
        return Some(PathBuf::from(name));
    }
    let mut found: Vec<(u32, PathBuf)> = std::fs::read_dir("/usr/lib")
        .ok()?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let version = e.file_name().to_str()?.strip_prefix("llvm-")?.parse::<u32>().ok()?;
            let tool = e.path().join("bin").join(name);
            tool.is_file().then_some((version, tool))
        })
        .collect();
    found.sort();
    found.pop().map(|(_, tool)| tool)
}

struct Zigbuild {
    /// `cargo-zigbuild` in the virtual environment
    program: PathBuf,
}

/// Everything the platforms need, installed where xtask may (Rust targets, the PyPI venv);
/// what is still missing is one error naming each platform, why, and the fixing command.
/// `debian_tools`: also require the MinGW linker and llvm-lipo of the platforms that use them.
fn prepare(platforms: &[Platform], debian_tools: bool) -> crate::Result<Zigbuild> {
    let mut problems = Vec::new();
    let zigbuild = zigbuild_env().map_err(|e| problems.push(format!("cargo-zigbuild: {e}"))).ok();
    let installed = installed_rust_targets();
    for &platform in platforms {
        let missing: Vec<&str> =
            platform.rust_targets().iter().copied().filter(|t| !installed.iter().any(|i| i == t)).collect();
        if !missing.is_empty() {
            let mut add = Command::new("rustup");
            add.args(["target", "add"]).args(&missing);
            if let Err(e) = workspace::run(&mut add, &workspace::root()) {
                problems.push(format!(
                    "{}: Rust target {} is not installed and {e}; fix: rustup target add {}, {}",
                    platform.folder(),
                    missing.join(" "),
                    missing.join(" "),
                    skip_hint(platforms, platform)
                ));
            }
        }
        if debian_tools && platform.linked_by_gcc() && !workspace::on_path(MINGW_LINKER) {
            problems.push(format!(
                "win64: {MINGW_LINKER} (links the DLL with the export list of the fmi2 functions) is not installed; fix: apt-get install gcc-mingw-w64-x86-64 (Debian), {}",
                skip_hint(platforms, platform)
            ));
        }
        if debian_tools && platform == Platform::Darwin64 && llvm_tool("llvm-lipo").is_none() {
            problems.push(format!(
                "darwin64: llvm-lipo (merges the x86_64 and arm64 slices) is not installed; fix: apt-get install llvm (Debian), {}",
                skip_hint(platforms, platform)
            ));
        }
    }
    match zigbuild {
        Some(tools) if problems.is_empty() => Ok(tools),
        _ => Err(format!("cannot build the FMU binaries:\n  {}", problems.join("\n  "))),
    }
}

fn installed_rust_targets() -> Vec<String> {
    Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).lines().map(|l| l.trim().to_string()).collect())
        .unwrap_or_default()
}

/// cargo-zigbuild and ziglang in `<target>/cross-venv`, from `xtask/cross-requirements.txt`;
/// a stamp of the installed requirements avoids reinstalling.
fn zigbuild_env() -> crate::Result<Zigbuild> {
    let requirements = workspace::root().join("xtask").join("cross-requirements.txt");
    let wanted = std::fs::read_to_string(&requirements).map_err(|e| format!("cannot read {}: {e}", requirements.display()))?;
    let venv = workspace::target_dir().join("cross-venv");
    let python = venv.join("bin").join("python");
    let tools = Zigbuild { program: venv.join("bin").join("cargo-zigbuild") };
    let stamp = venv.join("installed-requirements.txt");
    if std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) && tools.program.is_file() {
        return Ok(tools);
    }
    let fix = format!("needs python3 with venv and pip (Debian: apt-get install python3-venv) and PyPI; or run: python3 -m venv {0} && {0}/bin/pip install -r {1}", venv.display(), requirements.display());
    if !python.is_file() {
        let interpreter = std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string());
        workspace::run(Command::new(&interpreter).args(["-m", "venv"]).arg(&venv), &workspace::root())
            .map_err(|e| format!("{e}; {fix}"))?;
    }
    workspace::run(
        Command::new(&python).args(["-m", "pip", "install", "--disable-pip-version-check", "-q", "-r"]).arg(&requirements),
        &workspace::root(),
    )
    .map_err(|e| format!("{e}; {fix}"))?;
    std::fs::write(&stamp, &wanted).map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    Ok(tools)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_known_names_in_order_without_repeats() {
        assert_eq!(parse("win64,linux64,win64").unwrap(), vec![Platform::Win64, Platform::Linux64]);
        assert_eq!(parse(" darwin64 ").unwrap(), vec![Platform::Darwin64]);
    }

    #[test]
    fn unknown_name_lists_the_valid_ones() {
        let e = parse("linux64,win32").unwrap_err();
        assert!(e.contains("\"win32\"") && e.contains("linux64, win64, darwin64"), "{e}");
        assert!(parse("").unwrap_err().contains("valid: linux64, win64, darwin64"));
    }

    #[test]
    fn linux_target_carries_the_glibc_floor() {
        assert_eq!(zig_target("x86_64-unknown-linux-gnu"), "x86_64-unknown-linux-gnu.2.17");
        assert_eq!(zig_target("aarch64-apple-darwin"), "aarch64-apple-darwin");
    }

    #[test]
    fn skip_hint_names_the_other_platforms() {
        assert_eq!(skip_hint(&ALL, Platform::Darwin64), "or build without it: cargo xtask fmu --platforms linux64,win64");
    }
}
