//! Project tasks: `cargo xtask fmu | demo | test | docs` (alias in `.cargo/config.toml`).

mod coupled_demo;
mod demo;
mod docs;
mod markdown;
mod model_description;
mod package;
mod platforms;
mod ssp;
mod test;
mod test_binaries;
mod workspace;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Build, package, demonstrate and test the SeatedHuman FMU")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build the library in release for linux64, win64 and darwin64 and package every
    /// modelDescription/*.xml as <target>/fmu/<modelIdentifier>.fmu, plus the coupled system
    /// SeatedHumanInVehicle.ssp.
    Fmu {
        /// Comma-separated platforms to build, of linux64, win64, darwin64 (default: all).
        #[arg(long, value_name = "LIST")]
        platforms: Option<String>,
    },
    /// Build the FMUs, run SeatedHuman through an FMI importer with a seat excitation
    /// (<target>/demo/demo.csv, demo.svg), then SeatedHuman and SeatVehicle coupled over a
    /// road with the ISO 2631 assessment (<target>/demo/coupled.csv, report.html).
    Demo {
        /// Run this SeatedHuman FMU (and the SeatVehicle.fmu next to it) instead of
        /// building and packaging them.
        #[arg(long)]
        fmu: Option<std::path::PathBuf>,
    },
    /// Run all tests: packaging for linux64, win64 and darwin64, cargo tests, and the fmpy
    /// tests in fmu-tests/ with every packaged FMU binary under valgrind memcheck through a
    /// C importer and the win64 binaries under Wine (installs libclang-dev, valgrind, llvm,
    /// wine64 and gcc-mingw-w64-x86-64 on Debian as root, the Rust cross targets, and the
    /// Python virtual environments on first use). Prints the wall time of every step.
    /// Write the README's drawing of SeatedHuman (docs/images/seated_human.svg) from the
    /// model's assembly; `tests/pictures.rs` checks that the committed one is current.
    Docs,
    Test {
        /// Also run the whole fmu-tests suite with the Python interpreter under valgrind
        /// memcheck (scripts/memcheck.py; about 20 more minutes on 2 cores).
        #[arg(long)]
        full: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Fmu { platforms } => fmu(platforms.as_deref()),
        Command::Demo { fmu } => demo::run(fmu),
        Command::Test { full } => test::run(full),
        Command::Docs => docs::write_readme_drawing(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn fmu(platforms: Option<&str>) -> Result<()> {
    let chosen = match platforms {
        Some(list) => platforms::parse(list)?,
        None => platforms::ALL.to_vec(),
    };
    package::build_fmus_with(package::Binaries::Platforms(&chosen)).map(|_| ())
}

/// Error type of all tasks: a message for the user.
pub type Result<T> = std::result::Result<T, String>;
