//! Measured data: a dataset folder (`dataset.json` + CSV records) or a single CSV file.
//! Every rejection names the file, and where it applies the line and column (1-based).

use super::error::CalibrationError;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The subject of a dataset; body mass and height are fixed in the fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Subject {
    pub mass_kg: f64,
    pub height_m: f64,
    #[serde(default = "default_posture")]
    pub posture: String,
    #[serde(default = "default_true")]
    pub feet_on_seat: bool,
}

fn default_posture() -> String {
    "standard".into()
}
fn default_true() -> bool {
    true
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RecordKind {
    TimeSeries,
    Frf,
}

/// One entry of `dataset.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordEntry {
    pub file: String,
    pub kind: RecordKind,
    /// Seat acceleration rms [m/s²]; computed from the data when absent (time series).
    #[serde(default)]
    pub excitation_rms: Option<f64>,
    #[serde(default)]
    pub labels: serde_json::Value,
    /// The record's own subject, where a rig writes it per record: it must be the
    /// dataset's (one calibration fits one person).
    #[serde(default)]
    pub subject: Option<Subject>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DatasetFile {
    pub subject: Subject,
    pub records: Vec<RecordEntry>,
}

/// A CSV table: header names and columns of numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub source: String,
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
    /// Line of the file (1-based) of each data row; blank and `#` lines are skipped.
    pub row_lines: Vec<usize>,
    /// Line of the header (1-based).
    pub header_line: usize,
}

impl Table {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|i| self.columns[i].as_slice())
    }
    /// 1-based column number of a header name.
    pub fn column_number(&self, name: &str) -> usize {
        self.names.iter().position(|n| n == name).map_or(0, |i| i + 1)
    }
    /// `source: line L, column C ('name')` of data row `row` and column `name`.
    pub fn at(&self, row: usize, name: &str) -> String {
        format!("{}: line {}, column {} ('{name}')", self.source, self.row_lines.get(row).copied().unwrap_or(0), self.column_number(name))
    }
    /// The error of data row `row` in column `name`, at [`Table::at`].
    pub fn cell_error(&self, row: usize, name: &str, problem: impl Into<String>) -> CalibrationError {
        CalibrationError::Cell {
            source: self.source.clone(),
            line: self.row_lines.get(row).copied().unwrap_or(0),
            column: self.column_number(name),
            name: Some(name.to_string()),
            problem: problem.into(),
        }
    }
    /// The error of this table's header field in 1-based column `column`.
    fn header_error(&self, column: usize, problem: impl Into<String>) -> CalibrationError {
        CalibrationError::header(&self.source, self.header_line, column, problem)
    }
    /// The error of the table as a whole.
    fn error(&self, problem: impl Into<String>) -> CalibrationError {
        CalibrationError::record(self.source.clone(), problem)
    }
}

/// A loaded record.
#[derive(Debug, Clone)]
pub struct Record {
    pub name: String,
    pub kind: RecordKind,
    pub excitation_rms: Option<f64>,
    pub labels: serde_json::Value,
    pub table: Table,
}

#[derive(Debug, Clone)]
pub struct Dataset {
    pub source: PathBuf,
    pub subject: Subject,
    pub records: Vec<Record>,
    /// Findings about the data (NaN runs, gaps) that did not stop the analysis.
    pub notes: Vec<String>,
}

pub const TIME_SERIES_CHANNELS: [&str; 7] = ["seat_az", "seat_ax", "seat_Fz", "seat_Fx", "feet_Fz", "head_az", "head_ax"];

/// Parse a CSV with a header row (read by [`crate::tabular`]: BOM, quoting, `,`/`;`/tab,
/// `#` comment lines). Empty cells and `nan` are kept as NaN (reported by the caller);
/// anything else that is not a number is an error naming line and column.
pub fn parse_csv(source: &str, text: &str) -> Result<Table, CalibrationError> {
    let table = crate::tabular::read(source, text, crate::tabular::Options { comments: true }).map_err(CalibrationError::Table)?;
    let header_line = table.header_line;
    let names = table.header.clone();
    for (c, n) in names.iter().enumerate() {
        if n.is_empty() {
            return Err(CalibrationError::header(source, header_line, c + 1, "empty column name"));
        }
        if n.parse::<f64>().is_ok() {
            return Err(CalibrationError::header(source, header_line, c + 1, format!("'{n}' is a number, expected a header row of column names")));
        }
        if names[..c].contains(n) {
            return Err(CalibrationError::header(source, header_line, c + 1, format!("duplicate column '{n}'")));
        }
    }
    let mut columns = vec![Vec::new(); names.len()];
    let mut row_lines = Vec::new();
    for (row, r) in table.rows.iter().enumerate() {
        row_lines.push(r.line);
        for (c, cell) in r.fields.iter().enumerate() {
            let v = if cell.is_empty() || cell.eq_ignore_ascii_case("nan") { f64::NAN } else { table.number(row, c).map_err(CalibrationError::Table)? };
            if v.is_infinite() {
                let name = Some(names[c].clone());
                return Err(CalibrationError::Cell { source: source.to_string(), line: r.line, column: c + 1, name, problem: "infinite value".into() });
            }
            columns[c].push(v);
        }
    }
    if columns[0].len() < 4 {
        return Err(CalibrationError::record(source, format!("{} data rows, need at least 4", columns[0].len())));
    }
    Ok(Table { source: source.to_string(), names, columns, row_lines, header_line })
}

/// Check a time-series table: `time` uniform and increasing, known channels, NaN runs.
/// Returns notes; hard problems are errors. A NaN anywhere is an error naming the first
/// line and column and the number of bad samples (no silent interpolation).
pub fn check_time_series(t: &Table) -> Result<Vec<String>, CalibrationError> {
    let time = t.column("time").ok_or_else(|| t.error(format!("no 'time' column (header: {})", t.names.join(","))))?;
    for n in &t.names {
        if n != "time" && !TIME_SERIES_CHANNELS.contains(&n.as_str()) {
            return Err(t.header_error(t.column_number(n), format!("unknown column '{n}' (known: time, {})", TIME_SERIES_CHANNELS.join(", "))));
        }
    }
    if t.column("seat_az").is_none() {
        return Err(t.error("no 'seat_az' column: the excitation is needed"));
    }
    if t.column("seat_Fz").is_none() && t.column("head_az").is_none() {
        return Err(t.error("neither 'seat_Fz' nor 'head_az': nothing to calibrate against"));
    }
    for (c, (name, col)) in t.names.iter().zip(&t.columns).enumerate() {
        let bad: Vec<usize> = col.iter().enumerate().filter(|(_, v)| v.is_nan()).map(|(i, _)| i).collect();
        if let Some(first) = bad.first() {
            let _ = c;
            return Err(t.cell_error(
                *first,
                name,
                format!("missing/NaN value ({} such samples in this column); gaps are not interpolated — cut the record or fill it explicitly", bad.len()),
            ));
        }
    }
    let dt0 = time[1] - time[0];
    if !(dt0 > 0.0) {
        return Err(t.cell_error(1, "time", "time does not increase"));
    }
    for i in 1..time.len() {
        let dt = time[i] - time[i - 1];
        if (dt - dt0).abs() > 1e-3 * dt0 + 1e-12 {
            return Err(t.cell_error(i, "time", format!("step {dt} s differs from the first step {dt0} s (a gap or non-uniform sampling; resample first)")));
        }
    }
    Ok(Vec::new())
}

/// Check an FRF table: `frequency_hz` increasing and positive; `X_mod*`/`X_phase_deg` pairs.
pub fn check_frf(t: &Table) -> Result<Vec<String>, CalibrationError> {
    let f = t.column("frequency_hz").ok_or_else(|| t.error("no 'frequency_hz' column"))?;
    for i in 0..f.len() {
        if !(f[i] > 0.0) || (i > 0 && f[i] <= f[i - 1]) {
            return Err(t.cell_error(i, "frequency_hz", format!("{} Hz: frequencies must be positive and increasing", f[i])));
        }
    }
    let mut notes = Vec::new();
    let mut any = false;
    for (c, name) in t.names.iter().enumerate() {
        if name == "frequency_hz" {
            continue;
        }
        let channel = frf_channel_of(name).ok_or_else(|| {
            t.header_error(c + 1, format!("unknown column '{name}' (expected apparent_mass_mod_kg, apparent_mass_phase_deg, sth_mod, sth_phase_deg, spine_transfer_mod, spine_transfer_phase_deg)"))
        })?;
        any = true;
        let col = &t.columns[c];
        if let Some(i) = col.iter().position(|v| v.is_nan()) {
            let count = col.iter().filter(|v| v.is_nan()).count();
            return Err(t.cell_error(i, name, format!("missing/NaN value ({count} such values in this column; not interpolated)")));
        }
        if name.contains("_mod") {
            if let Some(i) = col.iter().position(|v| *v < 0.0) {
                return Err(t.cell_error(i, name, format!("negative modulus {}", col[i])));
            }
            if phase_column(t, channel).is_none() {
                return Err(t.header_error(c + 1, format!("'{name}' has no matching phase column '{channel}_phase_deg'")));
            }
        } else if modulus_column(t, channel).is_none() {
            return Err(t.header_error(c + 1, format!("'{name}' has no matching modulus column '{channel}_mod…'")));
        }
    }
    if !any {
        notes.push(format!("{}: no FRF columns", t.source));
        return Err(t.error("no FRF columns besides frequency_hz"));
    }
    Ok(notes)
}

/// Channels of an FRF table: apparent mass seat_Fz/seat_az [kg], seat-to-head
/// transmissibility head_az/seat_az [1], spine transfer L5/S1 compression per seat
/// acceleration normalised to 1 at low frequency [1] (`model::QUASI_STATIC_HZ`).
pub const FRF_CHANNELS: [&str; 3] = ["apparent_mass", "sth", "spine_transfer"];

/// `apparent_mass_mod_kg` → `apparent_mass`, `sth_phase_deg` → `sth`.
pub fn frf_channel_of(name: &str) -> Option<&'static str> {
    for ch in FRF_CHANNELS {
        if let Some(rest) = name.strip_prefix(ch) {
            if rest.starts_with("_mod") || rest == "_phase_deg" {
                return Some(ch);
            }
        }
    }
    None
}

pub fn modulus_column<'a>(t: &'a Table, channel: &str) -> Option<&'a [f64]> {
    t.names.iter().position(|n| n.starts_with(&format!("{channel}_mod"))).map(|i| t.columns[i].as_slice())
}

pub fn phase_column<'a>(t: &'a Table, channel: &str) -> Option<&'a [f64]> {
    t.column(&format!("{channel}_phase_deg"))
}

fn read(path: &Path) -> Result<String, CalibrationError> {
    std::fs::read_to_string(path).map_err(|e| CalibrationError::io(path, e))
}

/// Load a dataset folder (with `dataset.json`) or a single CSV (`subject` then comes from
/// the caller, e.g. the CLI's --mass/--height/--posture).
pub fn load(path: &Path, subject_for_csv: Option<Subject>) -> Result<Dataset, CalibrationError> {
    if path.is_dir() {
        let json_path = path.join("dataset.json");
        let text = read(&json_path)?;
        let file: DatasetFile = serde_json::from_str(&text)
            .map_err(|e| CalibrationError::Json { path: json_path.clone(), line: e.line(), column: e.column(), message: e.to_string() })?;
        if file.records.is_empty() {
            return Err(CalibrationError::record(json_path.display().to_string(), "'records' is empty"));
        }
        let s = &file.subject;
        if !(s.mass_kg > 0.0) || !(s.height_m > 0.0) {
            return Err(CalibrationError::record(json_path.display().to_string(), "subject mass_kg and height_m must be positive"));
        }
        if crate::models::seated_human::Posture::from_name(&s.posture).is_none() {
            let problem = format!("subject.posture '{}' is not a posture (standard, bent-forward, relaxed)", s.posture);
            return Err(CalibrationError::record(json_path.display().to_string(), problem));
        }
        let mut records = Vec::new();
        let mut notes = Vec::new();
        for (i, r) in file.records.iter().enumerate() {
            if let Some(own) = r.subject.as_ref().filter(|own| *own != s) {
                let problem = format!(
                    "records[{i}] ('{}') is of another subject ({} kg, {} m, {}) than the dataset ({} kg, {} m, {}): calibrate one subject at a time",
                    r.file, own.mass_kg, own.height_m, own.posture, s.mass_kg, s.height_m, s.posture
                );
                return Err(CalibrationError::record(json_path.display().to_string(), problem));
            }
            if let Some(level) = r.excitation_rms {
                if !(level > 0.0) || !level.is_finite() {
                    return Err(CalibrationError::record(json_path.display().to_string(), format!("records[{i}].excitation_rms {level} must be positive")));
                }
            }
            let p = path.join(&r.file);
            let text = std::fs::read_to_string(&p)
                .map_err(|e| CalibrationError::record(json_path.display().to_string(), format!("records[{i}].file '{}': {}: {e}", r.file, p.display())))?;
            let table = parse_csv(&p.display().to_string(), &text)?;
            notes.extend(match r.kind {
                RecordKind::TimeSeries => check_time_series(&table)?,
                RecordKind::Frf => check_frf(&table)?,
            });
            records.push(Record { name: r.file.clone(), kind: r.kind, excitation_rms: r.excitation_rms, labels: r.labels.clone(), table });
        }
        Ok(Dataset { source: path.to_path_buf(), subject: file.subject, records, notes })
    } else {
        let subject = subject_for_csv.ok_or_else(|| CalibrationError::record(path.display().to_string(), "a single CSV needs the subject (--mass, --height, --posture)"))?;
        let table = parse_csv(&path.display().to_string(), &read(path)?)?;
        let kind = if table.column("time").is_some() { RecordKind::TimeSeries } else { RecordKind::Frf };
        let notes = match kind {
            RecordKind::TimeSeries => check_time_series(&table)?,
            RecordKind::Frf => check_frf(&table)?,
        };
        let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        Ok(Dataset { source: path.to_path_buf(), subject, records: vec![Record { name, kind, excitation_rms: None, labels: serde_json::Value::Null, table }], notes })
    }
}
