//! Malformed calibration inputs are rejected with a message naming the file and, where it
//! applies, line and column — through the library (`calibration::data::load`) and through
//! the CLI (`seated-human calibrate`, exit code 2) — never a panic, never a silent skip.

use seated_human::calibration::data;
use std::path::{Path, PathBuf};
use std::process::Command;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seated-human-input-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Time series of a 1 Hz sine, 16 rows at 10 Hz, with the header given.
fn series(header: &str) -> String {
    let n = header.split(',').count();
    let mut s = format!("{header}\n");
    for i in 0..16 {
        let t = i as f64 * 0.1;
        let mut row = vec![format!("{t:.1}")];
        for c in 1..n {
            row.push(format!("{:.4}", (c as f64 + (6.283 * t).sin())));
        }
        s += &row.join(",");
        s.push('\n');
    }
    s
}

const FRF: &str = "frequency_hz,apparent_mass_mod_kg,apparent_mass_phase_deg\n1,60,-1\n2,65,-5\n4,90,-30\n6,70,-60\n8,50,-80\n";

/// Write `file` into a fresh dataset folder with a valid dataset.json naming it, load it.
fn load_single(name: &str, file: &str, kind: &str, text: &str) -> (PathBuf, Result<data::Dataset, String>) {
    let d = dir(name);
    std::fs::write(d.join(file), text).unwrap();
    std::fs::write(d.join("dataset.json"), format!(r#"{{"subject": {{"mass_kg": 75, "height_m": 1.75, "posture": "standard"}}, "records": [{{"file": "{file}", "kind": "{kind}"}}]}}"#)).unwrap();
    let r = data::load(&d, None).map_err(|e| e.to_string());
    (d, r)
}

fn rejected(name: &str, file: &str, kind: &str, text: &str, parts: &[&str]) {
    let (d, r) = load_single(name, file, kind, text);
    assert_rejected(name, d, r, file, parts);
}

/// A load of folder `d` was refused with a message naming `file` and every one of `parts`;
/// the folder is removed.
fn assert_rejected<T>(name: &str, d: PathBuf, result: Result<T, String>, file: &str, parts: &[&str]) {
    let e = result.err().unwrap_or_else(|| panic!("{name}: accepted"));
    assert!(e.contains(file), "{name}: no file name in: {e}");
    for p in parts {
        assert!(e.contains(p), "{name}: '{p}' missing in: {e}");
    }
    eprintln!("{name}: {e}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn valid_files_load() {
    let (_, r) = load_single("valid-ts", "a.csv", "time_series", &series("time,seat_az,seat_Fz"));
    assert_eq!(r.unwrap().records[0].table.columns[0].len(), 16);
    let (_, r) = load_single("valid-frf", "b.csv", "frf", FRF);
    assert_eq!(r.unwrap().records[0].table.columns[0].len(), 5);
}

#[test]
fn header_errors() {
    rejected("unknown-column", "a.csv", "time_series", &series("time,seat_az,seat_Fz,seat_Fy"), &["line 1", "column 4", "unknown column 'seat_Fy'"]);
    rejected("duplicate-column", "a.csv", "time_series", &series("time,seat_az,seat_Fz,seat_az"), &["line 1", "column 4", "duplicate column 'seat_az'"]);
    rejected("empty-column-name", "a.csv", "time_series", &series("time,seat_az,,seat_Fz"), &["line 1", "column 3", "empty column name"]);
    rejected("no-header", "a.csv", "time_series", "0.0,1.0,2.0\n0.1,1.0,2.0\n0.2,1,2\n0.3,1,2\n0.4,1,2\n", &["line 1", "column 1", "header"]);
    rejected("no-time", "a.csv", "time_series", &series("seat_az,seat_Fz,head_az").replacen("seat_az", "seat_ax", 1), &["no 'time' column"]);
    rejected("unknown-frf-column", "b.csv", "frf", "frequency_hz,phase,sth_mod,sth_phase_deg\n1,0,1,0\n2,0,1,0\n3,0,1,0\n4,0,1,0\n", &["line 1", "column 2", "unknown column 'phase'"]);
    rejected("frf-modulus-without-phase", "b.csv", "frf", "frequency_hz,sth_mod\n1,1\n2,1.1\n3,1.2\n4,1.3\n", &["line 1", "column 2", "no matching phase column"]);
    rejected("frf-phase-without-modulus", "b.csv", "frf", "frequency_hz,sth_phase_deg\n1,1\n2,1.1\n3,1.2\n4,1.3\n", &["line 1", "column 2", "no matching modulus column"]);
}

#[test]
fn cell_errors() {
    let good = series("time,seat_az,seat_Fz");
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[5] = "0.4,abc,2.0".into();
    rejected("not-a-number", "a.csv", "time_series", &(lines.join("\n") + "\n"), &["line 6", "column 2", "'seat_az'", "'abc' is not a number"]);
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[7] = "0.6,1.0".into();
    rejected("field-count", "a.csv", "time_series", &(lines.join("\n") + "\n"), &["line 8", "column 3", "2 fields, the header has 3"]);
    // NaN and empty cells: reported with the count of bad samples, never interpolated.
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[4] = "0.3,1.0,".into();
    lines[9] = "0.8,1.0,NaN".into();
    lines[10] = "0.9,1.0,nan".into();
    rejected("nan-cells", "a.csv", "time_series", &(lines.join("\n") + "\n"), &["line 5", "column 3", "'seat_Fz'", "3 such samples"]);
    // Comment lines do not shift the reported line numbers.
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines.insert(1, "# a comment".into());
    lines[6] = "0.4,x,2.0".into();
    rejected("line-after-comment", "a.csv", "time_series", &(lines.join("\n") + "\n"), &["line 7", "column 2"]);
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[3] = "0.2,inf,2.0".into();
    rejected("infinite", "a.csv", "time_series", &(lines.join("\n") + "\n"), &["line 4", "column 2", "infinite"]);
}

#[test]
fn sampling_and_frequency_errors() {
    // A gap: the row of 0.5 s is missing.
    let good = series("time,seat_az,seat_Fz");
    let gap: Vec<&str> = good.lines().enumerate().filter(|(i, _)| *i != 6).map(|(_, l)| l).collect();
    rejected("time-gap", "a.csv", "time_series", &(gap.join("\n") + "\n"), &["line 7", "column 1", "'time'", "gap"]);
    let swapped = good.replacen("time,seat_az,seat_Fz", "seat_az,time,seat_Fz", 1);
    let mut lines: Vec<String> = swapped.lines().map(String::from).collect();
    lines[2] = "1.0,0.0,2.0".into(); // time goes back to 0.0 in the second column
    rejected("time-not-increasing", "a.csv", "time_series", &(lines.join("\n") + "\n"), &["line 3", "column 2", "'time'"]);
    rejected("frequency-not-increasing", "b.csv", "frf", &FRF.replacen("\n4,90", "\n1.5,90", 1), &["line 4", "column 1", "'frequency_hz'", "increasing"]);
    rejected("negative-modulus", "b.csv", "frf", &FRF.replacen("\n6,70", "\n6,-70", 1), &["line 5", "column 2", "'apparent_mass_mod_kg'", "negative modulus"]);
    rejected("frf-nan", "b.csv", "frf", &FRF.replacen("\n6,70,-60", "\n6,,-60", 1), &["line 5", "column 2", "1 such value"]);
}

fn dataset_error(name: &str, json: &str, with_file: bool, parts: &[&str]) {
    let d = dir(name);
    if with_file {
        std::fs::write(d.join("a.csv"), series("time,seat_az,seat_Fz")).unwrap();
    }
    std::fs::write(d.join("dataset.json"), json).unwrap();
    let result = data::load(&d, None).map_err(|e| e.to_string());
    assert_rejected(name, d, result, "dataset.json", parts);
}

#[test]
fn dataset_json_errors() {
    dataset_error("missing-field", r#"{"subject": {"height_m": 1.75}, "records": [{"file": "a.csv", "kind": "time_series"}]}"#, true, &["missing field `mass_kg`", "line 1, column"]);
    dataset_error("unknown-kind", "{\"subject\": {\"mass_kg\": 75, \"height_m\": 1.75},\n \"records\": [{\"file\": \"a.csv\", \"kind\": \"spectrum\"}]}", true, &["unknown variant `spectrum`", "line 2, column"]);
    dataset_error("missing-file", r#"{"subject": {"mass_kg": 75, "height_m": 1.75}, "records": [{"file": "b.csv", "kind": "time_series"}]}"#, true, &["records[0].file 'b.csv'"]);
    dataset_error("bad-posture", r#"{"subject": {"mass_kg": 75, "height_m": 1.75, "posture": "lying"}, "records": [{"file": "a.csv", "kind": "time_series"}]}"#, true, &["posture 'lying'"]);
    dataset_error("bad-json", "{\"subject\": {\"mass_kg\": 75,, \"height_m\": 1.75}}", false, &["line 1, column"]);
    dataset_error("no-records", r#"{"subject": {"mass_kg": 75, "height_m": 1.75}, "records": []}"#, false, &["'records' is empty"]);
    dataset_error(
        "other-subject",
        r#"{"subject": {"mass_kg": 75, "height_m": 1.75}, "records": [{"file": "a.csv", "kind": "time_series", "subject": {"mass_kg": 62, "height_m": 1.75}}]}"#,
        true,
        &["records[0] ('a.csv') is of another subject", "62 kg"],
    );
    dataset_error("bad-level", r#"{"subject": {"mass_kg": 75, "height_m": 1.75}, "records": [{"file": "a.csv", "kind": "time_series", "excitation_rms": -1}]}"#, true, &["records[0].excitation_rms"]);
}

fn cli(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seated-human")).args(args).output().unwrap();
    (out.status.code(), String::from_utf8_lossy(&out.stderr).to_string())
}

#[test]
fn cli_exits_with_code_2_and_names_the_place() {
    let d = dir("cli");
    let csv = d.join("bad.csv");
    let good = series("time,seat_az,seat_Fz");
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[3] = "0.2,1.0,two".into();
    std::fs::write(&csv, lines.join("\n") + "\n").unwrap();
    let out = d.join("out");
    let (code, err) = cli(&["calibrate", csv.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("bad.csv: line 4, column 3 ('seat_Fz'): 'two' is not a number"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out.join("summary.json").exists());
    // A dataset folder whose record is missing.
    std::fs::write(d.join("dataset.json"), r#"{"subject": {"mass_kg": 75, "height_m": 1.75}, "records": [{"file": "gone.csv", "kind": "frf"}]}"#).unwrap();
    let (code, err) = cli(&["calibrate", d.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("dataset.json") && err.contains("gone.csv"), "{err}");
    // A missing path altogether.
    let (code, err) = cli(&["calibrate", Path::new("/nonexistent/data.csv").to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("/nonexistent/data.csv"), "{err}");
    let _ = std::fs::remove_dir_all(d);
}

/// Unknown effects and channels are refused with the list of choices; option values that
/// do not fit an effect are refused naming it; a failed run writes nothing into its folder.
#[test]
fn synth_and_calibrate_options_name_the_choices() {
    let d = dir("options");
    let out = d.join("lab");
    let (code, err) = cli(&["synth", "--out", out.to_str().unwrap(), "--effect", "cushion"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("invalid value 'cushion'") && err.contains("seat_contact_compliance") && err.contains("measurement_gain"), "{err}");
    let (code, err) = cli(&["synth", "--out", out.to_str().unwrap(), "--effect", "measurement_delay", "--effect-values", "0.004", "--channel", "head"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("invalid value 'head'") && err.contains("force") && err.contains("acceleration"), "{err}");
    let (code, err) = cli(&["calibrate", d.to_str().unwrap(), "--out", out.to_str().unwrap(), "--effects", "delay"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("invalid value 'delay'") && err.contains("measurement_delay"), "{err}");
    let (code, err) = cli(&["synth", "--out", out.to_str().unwrap(), "--effect", "measurement_mass", "--effect-values", "6", "--channel", "acceleration"]);
    assert_ne!(code, Some(0), "{err}");
    assert!(err.contains("more --channel than delays, low-passes and gains"), "{err}");
    let (code, err) = cli(&["synth", "--out", out.to_str().unwrap(), "--effect", "measurement_gain", "--effect-values", "2.0"]);
    assert_ne!(code, Some(0), "{err}");
    assert!(err.contains("measurement_gain takes 1 value(s): force_gain [1] in 0.8–1.25"), "{err}");
    let (code, err) = cli(&["synth", "--out", out.to_str().unwrap(), "--effect", "measurement_gain", "--effect", "measurement_mass", "--effect-values", "1.05"]);
    assert_ne!(code, Some(0), "{err}");
    assert!(err.contains("2 --effect given with 1 --effect-values"), "{err}");
    assert!(!out.exists(), "a refused run left {}", out.display());
    // A run that fails after it started writes nothing either.
    std::fs::write(d.join("dataset.json"), r#"{"subject": {"mass_kg": 75, "height_m": 1.75}, "records": [{"file": "gone.csv", "kind": "frf"}]}"#).unwrap();
    let (code, _) = cli(&["calibrate", d.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(2));
    assert!(!out.exists() && std::fs::read_dir(&d).unwrap().flatten().all(|e| !e.file_name().to_string_lossy().contains("partial")));
    let _ = std::fs::remove_dir_all(d);
}
