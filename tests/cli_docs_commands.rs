//! Every `seated-human` command line in the fenced code blocks of README.md and docs/**/*.md
//! runs and exits 0.
//!
//! The lines of one document run in order in one fresh temporary folder (so a `synth --out
//! lab` feeds a later `calibrate lab`). A line continued with `\` is joined; a trailing
//! `# comment` is dropped. Lines with a placeholder are skipped and listed: `...` or `…`,
//! an optional part `[--json]`, alternatives `a|b`, `<name>`, or an upper-case word such as
//! `DIR`, `CSV` or `FILE`.
//! Names the commands read are resolved like this:
//! - a relative path that exists in the repository (e.g. `docs/data/iso2631-5`) is read
//!   from there;
//! - the small inputs `input.csv` (time,seat_az: 2 s of a 4 Hz sine at 500 Hz),
//!   `signals.csv` (time,seat_ax,seat_az,L5S1_Fc: 20 s at 200 Hz), `calibrated.json`
//!   (a calibration result of a 80 kg subject) and `SeatedHuman.fmu` (the model description
//!   of the repository with the library this test run built) are provided when a line
//!   names them and no earlier line made them;
//! - the folders of relative output paths are created; the value of an output option
//!   (`--out`, `--output`, `--csv`, `--json`, `--plot`, `--plot-svg`) is always written in
//!   the temporary folder, never into the repository.
//! The CLI is `$SEATED_HUMAN_CLI` when set (`cargo xtask test` sets the test build's own),
//! else the binary of this build.
//! The test prints what it ran and what it skipped (`cargo test --test cli_docs_commands --
//! --nocapture`).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

const REPO: &str = env!("CARGO_MANIFEST_DIR");

/// The CLI under test: `$SEATED_HUMAN_CLI` (e.g. a release build), else the binary of
/// this test build.
fn cli() -> PathBuf {
    std::env::var_os("SEATED_HUMAN_CLI").map(PathBuf::from).unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_seated-human")))
}

/// The documents: README.md and every .md under docs/, sorted.
fn documents() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "md") {
                out.push(path);
            }
        }
    }
    let mut docs = Vec::new();
    walk(&Path::new(REPO).join("docs"), &mut docs);
    docs.sort();
    docs.insert(0, Path::new(REPO).join("README.md"));
    docs
}

/// (line number, command line) of every `seated-human` line inside fenced code blocks.
fn command_lines(markdown: &str) -> Vec<(usize, String)> {
    let mut commands = Vec::new();
    let mut fence: Option<&str> = None;
    let mut pending: Option<(usize, String)> = None;
    for (i, raw) in markdown.lines().enumerate() {
        let line = raw.trim();
        let marker = if line.starts_with("```") { Some("```") } else if line.starts_with("~~~") { Some("~~~") } else { None };
        match (fence, marker) {
            (None, Some(m)) => {
                fence = Some(m);
                continue;
            }
            (Some(f), Some(m)) if f == m => {
                fence = None;
                continue;
            }
            (None, _) => continue,
            _ => {}
        }
        let text = strip_comment(line.strip_prefix("$ ").unwrap_or(line));
        if let Some((start, mut joined)) = pending.take() {
            joined.push(' ');
            joined.push_str(text.trim_end_matches('\\').trim());
            if text.ends_with('\\') {
                pending = Some((start, joined));
            } else {
                commands.push((start, joined));
            }
            continue;
        }
        if text == "seated-human" || text.starts_with("seated-human ") {
            if text.ends_with('\\') {
                pending = Some((i + 1, text.trim_end_matches('\\').trim().to_string()));
            } else {
                commands.push((i + 1, text.to_string()));
            }
        }
    }
    commands
}

/// The line without a shell comment (` #` outside quotes).
fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    let bytes = line.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        match (quote, b) {
            (None, b'\'' | b'"') => quote = Some(b),
            (Some(q), _) if q == b => quote = None,
            (None, b'#') if i > 0 && bytes[i - 1].is_ascii_whitespace() => return line[..i].trim_end(),
            _ => {}
        }
    }
    line.trim_end()
}

/// Shell-like words: whitespace separated, single and double quotes group.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut quote = None;
    let mut in_word = false;
    for c in line.chars() {
        match (quote, c) {
            (None, '\'' | '"') => {
                quote = Some(c);
                in_word = true;
            }
            (Some(q), _) if q == c => quote = None,
            (None, c) if c.is_whitespace() => {
                if in_word {
                    out.push(std::mem::take(&mut word));
                    in_word = false;
                }
            }
            (_, c) => {
                word.push(c);
                in_word = true;
            }
        }
    }
    if in_word {
        out.push(word);
    }
    out
}

fn write_input_csv(path: &Path) {
    let mut text = String::from("time,seat_az\n");
    for i in 0..1000 {
        let t = i as f64 / 500.0;
        text += &format!("{t},{}\n", (2.0 * std::f64::consts::PI * 4.0 * t).sin());
    }
    std::fs::write(path, text).unwrap();
}

fn write_signals_csv(path: &Path) {
    let mut text = String::from("time,seat_ax,seat_az,L5S1_Fc\n");
    for i in 0..4000 {
        let t = i as f64 / 200.0;
        let w = 2.0 * std::f64::consts::PI * t;
        text += &format!("{t},{},{},{}\n", 0.3 * (1.5 * w).sin(), (4.0 * w).sin() + 0.2 * (9.0 * w).sin(), 500.0 + 80.0 * (4.0 * w).sin());
    }
    std::fs::write(path, text).unwrap();
}

fn write_calibrated_json(path: &Path) {
    let text = r#"{"format": "seated-human-calibration/1", "effect_class": "none",
 "parameters": {"body_mass_kg": 80.0, "body_height_m": 1.78, "stiffness": {"pelvis_seat_axial_n_per_m": 70000.0}},
 "measurement_model": null, "seat_cushion": null}"#;
    std::fs::write(path, text).unwrap();
}

/// The SeatedHuman FMU: the repository's model description and the library of this build.
fn write_fmu(path: &Path) {
    let bin_dir = cli().parent().unwrap().to_path_buf();
    let library = std::fs::read(bin_dir.join("libseated_human.so")).unwrap_or_default();
    let description = std::fs::read(Path::new(REPO).join("modelDescription/SeatedHuman.xml")).unwrap();
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(&description).unwrap();
    if !library.is_empty() {
        zip.start_file("binaries/linux64/SeatedHuman.so", options).unwrap();
        zip.write_all(&library).unwrap();
    }
    zip.finish().unwrap();
}

/// Provides a small input the line names, if no earlier line made it.
fn provide(dir: &Path, word: &str) {
    let path = dir.join(word);
    if path.exists() {
        return;
    }
    match word {
        "input.csv" => write_input_csv(&path),
        "signals.csv" => write_signals_csv(&path),
        "calibrated.json" => write_calibrated_json(&path),
        "SeatedHuman.fmu" => write_fmu(&path),
        _ => {}
    }
}

/// The placeholder a command line shows instead of a value, if any.
fn placeholder(line: &str) -> Option<String> {
    for marker in ["...", "…", "[", "<", "|"] {
        if line.contains(marker) {
            return Some(marker.to_string());
        }
    }
    words(line).into_iter().find(|w| w.len() >= 2 && w.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_') && w.chars().next().is_some_and(|c| c.is_ascii_uppercase()))
}

/// The arguments of a command line, run in `dir`.
/// Options whose value is a file or folder the command writes: never resolved into the
/// repository, their folders are created in the temporary folder.
const OUTPUT_OPTIONS: [&str; 6] = ["--out", "--output", "--csv", "--json", "--plot", "--plot-svg"];

fn arguments(dir: &Path, line: &str) -> Vec<String> {
    let mut args = words(line);
    args.remove(0);
    for i in 0..args.len() {
        let word = args[i].clone();
        if word.starts_with('-') || word.is_empty() || Path::new(&word).is_absolute() {
            continue;
        }
        let output = i > 0 && OUTPUT_OPTIONS.contains(&args[i - 1].as_str());
        if !output {
            provide(dir, &word);
        }
        let in_repo = Path::new(REPO).join(&word);
        if !output && !dir.join(&word).exists() && in_repo.exists() {
            args[i] = in_repo.display().to_string();
        } else if let Some(parent) = Path::new(&word).parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir.join(parent)).unwrap();
        }
    }
    args
}

#[test]
fn every_documented_command_line_runs() {
    let base = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("docs-commands-{}", std::process::id()));
    let (mut ran, mut skipped, mut failed) = (Vec::new(), Vec::new(), Vec::new());
    for (d, document) in documents().iter().enumerate() {
        let text = std::fs::read_to_string(document).unwrap();
        let name = document.strip_prefix(REPO).unwrap().display().to_string();
        let dir = base.join(d.to_string());
        std::fs::create_dir_all(&dir).unwrap();
        for (line_number, line) in command_lines(&text) {
            let place = format!("{name}:{line_number}: {line}");
            if let Some(placeholder) = placeholder(&line) {
                skipped.push(format!("{place}  (placeholder {placeholder})"));
                continue;
            }
            let start = std::time::Instant::now();
            let out = Command::new(cli()).args(arguments(&dir, &line)).current_dir(&dir).output().unwrap();
            let seconds = start.elapsed().as_secs_f64();
            if out.status.success() {
                ran.push(format!("{place}  ({seconds:.2} s)"));
            } else {
                failed.push(format!("{place}\n  exit {:?}: {}", out.status.code(), String::from_utf8_lossy(&out.stderr).trim()));
            }
        }
    }
    println!("ran {} command lines:\n  {}", ran.len(), ran.join("\n  "));
    println!("skipped {} with a placeholder:\n  {}", skipped.len(), skipped.join("\n  "));
    std::fs::remove_dir_all(&base).ok();
    assert!(failed.is_empty(), "documented command lines that fail:\n{}", failed.join("\n"));
}

#[test]
fn the_extractor_finds_joins_and_cleans_command_lines() {
    let markdown = "text seated-human modes\n```sh\n$ seated-human modes --json   # table as JSON\nls\nseated-human frf \\\n  --points 20\n```\n\
seated-human export\n~~~\nseated-human assess --input 'a b.csv'\n~~~\n";
    let lines = command_lines(markdown);
    assert_eq!(
        lines,
        vec![(3, "seated-human modes --json".to_string()), (5, "seated-human frf --points 20".to_string()), (10, "seated-human assess --input 'a b.csv'".to_string())]
    );
    assert_eq!(words(&lines[2].1), vec!["seated-human", "assess", "--input", "a b.csv"]);
    assert_eq!(placeholder("seated-human calibrate DATA --out lab-out").as_deref(), Some("DATA"));
    assert_eq!(placeholder("seated-human modes [--json]").as_deref(), Some("["));
    assert_eq!(placeholder("seated-human sweep --road-class C --k 9000"), None);
}
