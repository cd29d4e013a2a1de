//! The floors of the library (ARCHITECTURE.md): each top-level module of `src/` sits on one
//! floor, and a module imports only from its own module or from floors below. This test
//! reads every `src/**/*.rs`, collects the `crate::…` paths (in `use` lines, grouped
//! `use crate::{a, b::c}` lines and paths written inline in code; comments and string
//! literals do not count) and the uses of the front-end crates (clap, plotters), and fails
//! naming file and line of each import against the floors.

use std::path::{Path, PathBuf};

/// The floors, lowest first: (name, top-level modules of `src/`). A module may import from
/// any module on a lower floor, never from a higher floor nor sideways from another module
/// of its own floor. `bin` is `src/bin/` (the `seated-human` executable).
const FLOORS: &[(&str, &[&str])] = &[
    // The leaves: numerics, the one CSV reader and the modelDescription.xml schema that
    // build.rs and xtask include (not a module of the library).
    ("numerics, tabular, model_description_schema", &["numerics", "tabular", "model_description_schema"]),
    ("mechanics", &["mechanics"]),
    ("analysis, assessment", &["analysis", "assessment"]),
    ("models", &["models"]),
    ("calibration", &["calibration"]),
    ("cosim", &["cosim"]),
    ("fmi, studies", &["fmi", "studies"]),
    ("pictures", &["pictures"]),
    ("cli", &["cli", "bin"]),
];

/// Imports from a lower floor that are still forbidden: (importing module, imported
/// module, why).
const FORBIDDEN: &[(&str, &str, &str)] = &[("models", "assessment", "the models are physics only: assessing a run is a study (src/studies/)")];

/// Crates only the front end may use: command-line parsing and plots.
const FRONT_END_CRATES: &[&str] = &["clap", "plotters"];
/// The floor from which [`FRONT_END_CRATES`] may be used.
const FRONT_END_FLOOR: &str = "cli";

/// Known crossings still to be removed, each with its reason: (file, what it uses). None now.
const PENDING: &[(&str, &str)] = &[];

/// The floor index of a top-level module, `None` if no floor holds it.
fn floor_of(module: &str) -> Option<usize> {
    FLOORS.iter().position(|(_, modules)| modules.contains(&module))
}

/// The top-level module of a file: `src/models/seated_human/mod.rs` → `models`,
/// `src/lib.rs` → `lib` (the crate root, which only declares the modules).
fn module_of(path: &str) -> String {
    let rest = path.strip_prefix("src/").unwrap_or(path);
    let first = rest.split('/').next().unwrap_or(rest);
    first.strip_suffix(".rs").unwrap_or(first).to_string()
}

/// The text with comments and the contents of string and character literals replaced by
/// spaces (newlines kept, so byte offsets keep their line).
fn code_only(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = b.to_vec();
    let blank = |out: &mut Vec<u8>, from: usize, to: usize| {
        for c in &mut out[from..to] {
            if *c != b'\n' {
                *c = b' ';
            }
        }
    };
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            let end = b[i..].iter().position(|&c| c == b'\n').map_or(b.len(), |p| i + p);
            blank(&mut out, i, end);
            i = end;
        } else if b[i..].starts_with(b"/*") {
            let (mut depth, mut j) = (1, i + 2);
            while j < b.len() && depth > 0 {
                if b[j..].starts_with(b"/*") {
                    depth += 1;
                    j += 2;
                } else if b[j..].starts_with(b"*/") {
                    depth -= 1;
                    j += 2;
                } else {
                    j += 1;
                }
            }
            blank(&mut out, i, j);
            i = j;
        } else if b[i] == b'r' && (b.get(i + 1) == Some(&b'"') || b.get(i + 1) == Some(&b'#')) && (i == 0 || !is_ident(b[i - 1])) {
            let hashes = b[i + 1..].iter().take_while(|&&c| c == b'#').count();
            if b.get(i + 1 + hashes) != Some(&b'"') {
                i += 1;
                continue;
            }
            let close: Vec<u8> = std::iter::once(b'"').chain(std::iter::repeat_n(b'#', hashes)).collect();
            let start = i + 2 + hashes;
            let end = b[start..].windows(close.len()).position(|w| w == close.as_slice()).map_or(b.len(), |p| start + p + close.len());
            blank(&mut out, start, end.saturating_sub(close.len()).max(start));
            i = end;
        } else if b[i] == b'"' {
            let mut j = i + 1;
            while j < b.len() && b[j] != b'"' {
                j += if b[j] == b'\\' { 2 } else { 1 };
            }
            blank(&mut out, i + 1, j.min(b.len()));
            i = j + 1;
        } else if b[i] == b'\'' {
            // a character literal ('x', '\n', '"', 'é'), else a lifetime or label
            let len = if b.get(i + 1) == Some(&b'\\') {
                b[i + 2..].iter().position(|&c| c == b'\'').map(|p| p + 2)
            } else {
                text[i + 1..].chars().next().map(|c| c.len_utf8()).filter(|&n| b.get(i + 1 + n) == Some(&b'\''))
            };
            match len {
                Some(n) => {
                    blank(&mut out, i + 1, i + 1 + n);
                    i += n + 2;
                }
                None => i += 1,
            }
        } else {
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn is_ident(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// Every `crate::…` path of the code: (byte offset, top-level module). A group
/// `crate::{a, b::{c, d}}` gives `a` and `b`.
fn crate_paths(code: &str) -> Vec<(usize, String)> {
    let b = code.as_bytes();
    let mut found = Vec::new();
    for (at, _) in code.match_indices("crate::") {
        if at > 0 && (is_ident(b[at - 1]) || b[at - 1] == b'$') {
            continue; // `seated_human_crate::`, `$crate::`
        }
        let rest = &code[at + "crate::".len()..];
        let rest_at = at + "crate::".len();
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 0;
            let mut item_start = 0;
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        push_segment(&mut found, rest_at + 1 + item_start, &group[item_start..k]);
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        push_segment(&mut found, rest_at + 1 + item_start, &group[item_start..k]);
                        item_start = k + 1;
                    }
                    _ => {}
                }
            }
        } else {
            push_segment(&mut found, rest_at, rest);
        }
    }
    found
}

fn push_segment(found: &mut Vec<(usize, String)>, at: usize, item: &str) {
    let lead = item.len() - item.trim_start().len();
    let name: String = item.trim_start().chars().take_while(|&c| c.is_ascii_alphanumeric() || c == '_').collect();
    if !name.is_empty() && name != "self" {
        found.push((at + lead, name));
    }
}

/// Uses of the front-end crates: (byte offset, crate) for `clap::…`, `use clap`, and the
/// same for plotters.
fn front_end_uses(code: &str) -> Vec<(usize, String)> {
    let b = code.as_bytes();
    let mut found = Vec::new();
    for name in FRONT_END_CRATES {
        for (at, _) in code.match_indices(name) {
            let before_ok = at == 0 || !(is_ident(b[at - 1]) || b[at - 1] == b':');
            let after = &code[at + name.len()..];
            let used = after.starts_with("::") || (after.starts_with(|c: char| c == ';' || c.is_whitespace()) && code[..at].trim_end().ends_with("use"));
            if before_ok && used {
                found.push((at, name.to_string()));
            }
        }
    }
    found
}

fn line_of(text: &str, at: usize) -> usize {
    text[..at].bytes().filter(|&c| c == b'\n').count() + 1
}

/// What is wrong with one file (`path` relative to the repository, `/`-separated).
fn violations(path: &str, text: &str) -> Vec<String> {
    let module = module_of(path);
    if module == "lib" {
        return Vec::new();
    }
    let Some(floor) = floor_of(&module) else {
        return vec![format!("{path}:1: module `{module}` is on no floor (add it to FLOORS in tests/architecture.rs and to ARCHITECTURE.md)")];
    };
    let code = code_only(text);
    let mut found = Vec::new();
    for (at, target) in crate_paths(&code) {
        if target == module {
            continue;
        }
        let line = line_of(&code, at);
        match floor_of(&target) {
            None => found.push(format!("{path}:{line}: `crate::{target}` is on no floor")),
            Some(t) if t > floor => found.push(format!(
                "{path}:{line}: `{module}` (floor {}) imports `crate::{target}` from the higher floor {}",
                FLOORS[floor].0, FLOORS[t].0
            )),
            Some(t) if t == floor => found.push(format!(
                "{path}:{line}: `{module}` imports `crate::{target}` sideways (both on floor {})",
                FLOORS[floor].0
            )),
            Some(_) => {
                if let Some((_, _, why)) = FORBIDDEN.iter().find(|(from, to, _)| *from == module && *to == target) {
                    found.push(format!("{path}:{line}: `{module}` imports `crate::{target}`: {why}"));
                }
            }
        }
    }
    if FLOORS[floor].0 != FRONT_END_FLOOR {
        for (at, krate) in front_end_uses(&code) {
            if PENDING.contains(&(path, krate.as_str())) {
                continue;
            }
            found.push(format!("{path}:{}: `{module}` (floor {}) uses the front-end crate `{krate}`, which only the {FRONT_END_FLOOR} floor may use", line_of(&code, at), FLOORS[floor].0));
        }
    }
    found
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn every_import_looks_down() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    assert!(files.len() > 50, "found only {} files under src/", files.len());
    let mut all = Vec::new();
    for file in &files {
        let relative = file.strip_prefix(root).unwrap().to_string_lossy().replace('\\', "/");
        let text = std::fs::read_to_string(file).unwrap();
        all.extend(violations(&relative, &text));
    }
    assert!(all.is_empty(), "imports against the floors (ARCHITECTURE.md):\n{}", all.join("\n"));
}

/// `unsafe` outside `src/fmi/` (the C API, the only floor that may hold it), as file:line.
fn unsafe_outside_fmi(path: &str, text: &str) -> Vec<String> {
    if path.starts_with("src/fmi/") {
        return Vec::new();
    }
    let code = code_only(text);
    let b = code.as_bytes();
    code.match_indices("unsafe")
        .filter(|(at, _)| (*at == 0 || !is_ident(b[at - 1])) && b.get(at + 6).is_none_or(|c| !is_ident(*c)))
        .map(|(at, _)| format!("{path}:{}: `unsafe` outside src/fmi/", line_of(&code, at)))
        .collect()
}

#[test]
fn unsafe_code_lives_in_the_fmi_floor_only() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    let mut all = Vec::new();
    for file in &files {
        let relative = file.strip_prefix(root).unwrap().to_string_lossy().replace('\\', "/");
        all.extend(unsafe_outside_fmi(&relative, &std::fs::read_to_string(file).unwrap()));
    }
    assert!(all.is_empty(), "{}", all.join("\n"));
    // The check itself: it finds an unsafe block outside the C API, not a word in a comment
    // or a string, nor one inside src/fmi/.
    assert_eq!(unsafe_outside_fmi("src/cosim/x.rs", "fn f() {}\nfn g() { unsafe { h() } }\n"), ["src/cosim/x.rs:2: `unsafe` outside src/fmi/"]);
    assert!(unsafe_outside_fmi("src/cosim/x.rs", "// unsafe\nconst S: &str = \"unsafe\";\nfn unsafe_name() {}\n").is_empty());
    assert!(unsafe_outside_fmi("src/fmi/x.rs", "fn g() { unsafe { h() } }\n").is_empty());
}

#[test]
fn the_pending_crossings_still_exist() {
    // an entry of PENDING that no longer applies must go, so the list stays true
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (path, krate) in PENDING {
        let text = std::fs::read_to_string(root.join(path)).unwrap_or_default();
        let uses = front_end_uses(&code_only(&text));
        assert!(uses.iter().any(|(_, k)| k == krate), "{path} no longer uses {krate}: remove it from PENDING");
    }
}

#[test]
fn the_floors_are_written_in_architecture_md() {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md")).unwrap();
    for (name, modules) in FLOORS {
        for module in *modules {
            let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
            let shown = match *module {
                "bin" => "src/bin/".to_string(),
                m if root.join(format!("{m}.rs")).is_file() => format!("src/{m}.rs"),
                m => format!("src/{m}/"),
            };
            assert!(text.contains(&shown), "ARCHITECTURE.md does not show {shown} (floor {name})");
        }
    }
    // the floors in the picture appear in the order of FLOORS
    let positions: Vec<usize> = FLOORS.iter().map(|(_, m)| text.find(&format!("src/{}/", m[0])).unwrap()).collect();
    let mut descending = positions.clone();
    descending.sort_by(|a, b| b.cmp(a));
    assert_eq!(positions, descending, "ARCHITECTURE.md draws the floors top (cli) to bottom (numerics) in another order than FLOORS");
}

/// The crossings the floors removed, as they were written in the code before: each would fail the test.
mod the_removed_cycles_fail {
    use super::violations;

    fn fails(path: &str, text: &str, expected: &str) {
        let v = violations(path, text);
        assert!(v.iter().any(|m| m.contains(expected)), "{path} should fail with `{expected}`, got {v:?}");
        assert!(v.iter().all(|m| m.starts_with(&format!("{path}:"))), "{v:?}");
    }

    #[test]
    fn models_implementing_the_cosimulation_trait() {
        let fmu = "//! The SeatVehicle FMU\n\nuse crate::cosim::generated::seat_vehicle::vr;\nuse crate::cosim::{CoSimulation, InputDerivatives, ModelError, Values};\n";
        fails("src/models/seat_vehicle/fmu.rs", fmu, "src/models/seat_vehicle/fmu.rs:3: `models` (floor models) imports `crate::cosim`");
        fails("src/models/seated_human/fmu.rs", "pub fn create(values: &Values, _context: &crate::cosim::ModelContext) {}\n", ":1: `models`");
    }

    #[test]
    fn physics_returning_the_cosimulation_error() {
        fails("src/models/seated_human/parameters.rs", "use std::fmt;\nuse crate::cosim::ModelError;\n", "parameters.rs:2:");
        fails("src/models/seated_human/mod.rs", "impl X {\n    pub fn new(p: &P) -> Result<Self, crate::cosim::ModelError> {\n", "mod.rs:2:");
    }

    #[test]
    fn registry_naming_models_is_allowed_but_cosim_calling_fmi_is_not() {
        let registry = "RegisteredModel { factory: crate::cosim::bindings::seated_human::create },\nuse crate::models::seated_human::Posture;\n";
        assert!(violations("src/cosim/registry.rs", registry).is_empty());
        fails("src/cosim/registry.rs", "fn t() { unsafe { crate::fmi::instantiate_registered(m) } }\n", "imports `crate::fmi` from the higher floor");
    }

    #[test]
    fn models_and_assessment_each_way() {
        fails("src/models/seat_vehicle/sweep.rs", "use crate::assessment::report::{assess, Exposure};\n", "imports `crate::assessment`");
        fails("src/assessment/cli.rs", "use crate::model::seat_vehicle::sweep::{grid, run};\n", "`crate::model` is on no floor");
        fails("src/assessment/cli.rs", "use crate::models::seat_vehicle::SeatVehicleParameters;\n", "imports `crate::models` from the higher floor");
        fails("src/assessment/cli.rs", "use crate::cli::options::RoadClass;\n", "imports `crate::cli`");
    }

    #[test]
    fn front_end_code_in_the_physics() {
        let driver = "#[derive(Debug, Clone, clap::Args)]\npub struct DriverSweepArgs {\n    pub road_class: crate::cli::options::RoadClass,\n}\n";
        fails("src/models/suspended_driver/sweep.rs", driver, "sweep.rs:1: `models` (floor models) uses the front-end crate `clap`");
        fails("src/models/suspended_driver/sweep.rs", driver, "sweep.rs:3: `models` (floor models) imports `crate::cli`");
        fails("src/models/seat_vehicle/sweep.rs", "fn plot() {\n    use plotters::prelude::*;\n}\n", "sweep.rs:2: `models` (floor models) uses the front-end crate `plotters`");
        fails("src/assessment/cli.rs", "use clap::Args;\n", "uses the front-end crate `clap`");
        fails("src/models/seated_human/parameters.rs", "#[cfg_attr(feature = \"cli\", derive(clap::ValueEnum))]\npub enum Posture {}\n", "`clap`");
        fails("src/studies/sweep.rs", "use crate::cli::options::RoadClass;\n", "imports `crate::cli`");
    }

    #[test]
    fn grouped_and_sideways_imports() {
        fails("src/models/standing/mod.rs", "use crate::{numerics::modal, mechanics::multibody::{Body, Spring}, cosim::Values};\n", "imports `crate::cosim`");
        assert!(violations("src/models/standing/mod.rs", "use crate::{numerics::modal, mechanics::multibody::{Body, Spring}};\n").is_empty());
        fails("src/studies/coupled.rs", "use crate::fmi::exports;\n", "sideways");
        fails("src/analysis/frf.rs", "use crate::assessment::weight;\n", "sideways");
    }

    #[test]
    fn comments_and_strings_do_not_count() {
        let text = "//! see [`crate::cli::run`]\n/* crate::fmi */\nconst S: &str = \"crate::cosim and clap::Parser\";\nconst R: &str = r#\"crate::cli \"quoted\"\"#;\nconst C: char = '\"';\nfn f<'a>(x: &'a str) -> &'a str { x }\nuse crate::numerics::modal;\n";
        assert!(violations("src/models/standing/mod.rs", text).is_empty(), "{:?}", violations("src/models/standing/mod.rs", text));
        fails("src/models/standing/mod.rs", &format!("{text}use crate::studies::coupled;\n"), "mod.rs:8:");
    }

    #[test]
    fn a_new_top_level_module_needs_a_floor() {
        fails("src/vehicles/mod.rs", "pub mod road;\n", "module `vehicles` is on no floor");
    }
}
