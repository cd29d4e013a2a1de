//! The one CSV reader: every table of numbers the tool reads (the inputs of `simulate`,
//! `assess` and `calibrate`) goes through [`read`], so they all accept what a spreadsheet
//! writes: a UTF-8 byte-order mark (Excel's "CSV UTF-8"), quoted fields, and `,`, `;` or
//! tab as the delimiter (taken from the header line). Errors name file, line and column.
//!
//! This module knows nothing of the rest of the crate: it gives header names and rows of
//! trimmed text with their line numbers; what a column means is the caller's business.
//! Numbers are `str::parse::<f64>` of the trimmed field, so a value reads the same as it
//! did before this reader existed.

use std::fmt;

/// What a file may contain besides the header and the rows.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Options {
    /// Skip lines whose first non-blank character is `#` (the calibration records allow
    /// notes from the rig; the simulation inputs do not).
    pub comments: bool,
}

/// One data row: its line in the file (1-based, where the row starts) and its fields.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub line: usize,
    pub fields: Vec<String>,
}

/// A read table: every row has as many fields as the header.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// File name, for messages.
    pub source: String,
    /// Column names, trimmed and unquoted.
    pub header: Vec<String>,
    /// Line of the header (1-based).
    pub header_line: usize,
    pub rows: Vec<Row>,
    /// The delimiter found in the header line.
    pub delimiter: u8,
}

/// Why a table could not be read; `Display` names file, line and column.
#[derive(Debug, Clone, PartialEq)]
pub enum TabularError {
    /// No header line (nothing but blank or comment lines).
    Empty { source: String },
    /// A row with another number of fields than the header; `column` is the first
    /// missing or extra one.
    Ragged { source: String, line: usize, column: usize, fields: usize, expected: usize },
    /// A field that `str::parse::<f64>` rejects.
    NotANumber { source: String, line: usize, column: usize, name: String, text: String },
    /// The `csv` crate's own rejection (not expected on text input; kept, not hidden).
    Malformed { source: String, line: usize, message: String },
}

impl fmt::Display for TabularError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TabularError::Empty { source } => write!(f, "{source}: empty file (expected a header row)"),
            TabularError::Ragged { source, line, column, fields, expected } => {
                write!(f, "{source}: line {line}, column {column}: {fields} fields, the header has {expected}")
            }
            TabularError::NotANumber { source, line, column, name, text } => {
                write!(f, "{source}: line {line}, column {column} ('{name}'): '{text}' is not a number")
            }
            TabularError::Malformed { source, line, message } => write!(f, "{source}: line {line}: {message}"),
        }
    }
}

impl std::error::Error for TabularError {}

impl Table {
    /// The field of data row `row`, column `column` (0-based) as a number, or the error
    /// naming its line and column.
    pub fn number(&self, row: usize, column: usize) -> Result<f64, TabularError> {
        let r = &self.rows[row];
        let text = &r.fields[column];
        text.parse::<f64>().map_err(|_| TabularError::NotANumber {
            source: self.source.clone(),
            line: r.line,
            column: column + 1,
            name: self.header[column].clone(),
            text: text.clone(),
        })
    }
}

/// Whether a line holds nothing to read: blank, or a comment where comments are allowed.
fn skipped(line: &str, options: Options) -> bool {
    let t = line.trim();
    t.is_empty() || (options.comments && t.starts_with('#'))
}

/// The text with each comment line emptied (its line break kept, so the line numbers stay
/// those of the file; the `csv` crate's own comment option does not count them). A quote
/// in a comment thus cannot open a field.
fn without_comments(text: &str, options: Options) -> std::borrow::Cow<'_, str> {
    if !options.comments || !text.lines().any(|l| skipped(l, options)) {
        return text.into();
    }
    let mut out = String::with_capacity(text.len());
    for piece in text.split_inclusive('\n') {
        let body = piece.trim_end_matches(['\n', '\r']);
        out.push_str(if skipped(body, options) { &piece[body.len()..] } else { piece });
    }
    out.into()
}

/// The line a record starts on: the `csv` crate's position is where it began looking, before
/// the empty lines it skipped.
fn record_line(bytes: &[u8], position: &csv::Position) -> usize {
    let rest = bytes.get(position.byte() as usize..).unwrap_or_default();
    let skipped = rest.iter().take_while(|b| matches!(b, b'\n' | b'\r')).filter(|b| **b == b'\n').count();
    position.line() as usize + skipped
}

/// The delimiter of a header line: the most frequent of `,` `;` tab outside quotes
/// (`,` when there is none, a one-column file).
pub fn detect_delimiter(header: &str) -> u8 {
    let mut counts = [(b',', 0usize), (b';', 0), (b'\t', 0)];
    let mut quoted = false;
    for b in header.bytes() {
        if b == b'"' {
            quoted = !quoted;
        } else if !quoted {
            if let Some(c) = counts.iter_mut().find(|(d, _)| *d == b) {
                c.1 += 1;
            }
        }
    }
    counts.iter().fold((b',', 0), |best, c| if c.1 > best.1 { *c } else { best }).0
}

/// The header of CSV text alone, as [`read`] finds it (the table it returns has no rows):
/// a caller that tells the kind of file by its header reports a wrong header before an
/// error in a row.
pub fn read_header(source: &str, text: &str, options: Options) -> Result<Table, TabularError> {
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut end = 0;
    for piece in body.split_inclusive('\n') {
        end += piece.len();
        if !skipped(piece, options) {
            return read(source, &body[..end], options);
        }
    }
    read(source, body, options)
}

/// Read CSV text: an optional BOM, blank lines (and `#` lines with
/// [`Options::comments`]) skipped anywhere, a header line, then rows with exactly as many
/// fields as the header. Fields are trimmed; header names also lose stray quotes, as the
/// hand parsers before this one did.
pub fn read(source: &str, text: &str, options: Options) -> Result<Table, TabularError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let empty = || TabularError::Empty { source: source.to_string() };
    let header_text = text.lines().find(|l| !skipped(l, options)).ok_or_else(empty)?;
    let delimiter = detect_delimiter(header_text);
    let text = without_comments(text, options);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .delimiter(delimiter)
        .from_reader(text.as_bytes());
    let mut header: Option<(usize, Vec<String>)> = None;
    let mut rows = Vec::new();
    let mut record = csv::StringRecord::new();
    loop {
        let line = reader.position().line() as usize;
        let more = reader.read_record(&mut record).map_err(|e| TabularError::Malformed {
            source: source.to_string(),
            line: e.position().map_or(line, |p| p.line() as usize),
            message: e.to_string(),
        })?;
        if !more {
            break;
        }
        let line = record.position().map_or(line, |p| record_line(text.as_bytes(), p));
        let fields: Vec<String> = record.iter().map(|f| f.trim().to_string()).collect();
        if fields.len() == 1 && fields[0].is_empty() {
            continue;
        }
        match &header {
            None => header = Some((line, fields.iter().map(|f| f.trim_matches('"').to_string()).collect())),
            Some((_, names)) if fields.len() != names.len() => {
                return Err(TabularError::Ragged {
                    source: source.to_string(),
                    line,
                    column: fields.len().min(names.len()) + 1,
                    fields: fields.len(),
                    expected: names.len(),
                });
            }
            Some(_) => rows.push(Row { line, fields }),
        }
    }
    let (header_line, header) = header.ok_or_else(empty)?;
    Ok(Table { source: source.to_string(), header, header_line, rows, delimiter })
}
