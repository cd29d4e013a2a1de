//! Reading the acceleration input table of `simulate`, with errors that name file, line
//! and column.

use super::CliError;
use crate::tabular::{self, TabularError};
use std::path::Path;

/// Input columns the tool accepts besides `time`.
pub const INPUT_COLUMNS: [&str; 4] = ["seat_ax", "seat_az", "floor_ax", "floor_az"];

/// Samples of the input accelerations.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    /// File name, for messages.
    pub source: String,
    /// Strictly increasing sample times [s].
    pub times_s: Vec<f64>,
    /// (input name, values at the sample times) in header order; missing inputs are zero.
    pub columns: Vec<(String, Vec<f64>)>,
}

impl InputTable {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.columns.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_slice())
    }
}

/// Read and check an input CSV file.
pub fn read_input_table(path: &Path) -> Result<InputTable, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| CliError::file(path, e))?;
    parse_input_table(&path.display().to_string(), &text)
}

/// Parse CSV text: a header `time,seat_az[,seat_ax,floor_ax,floor_az]` (any order,
/// `time` and `seat_az` required), then one row of numbers per sample, read by
/// [`crate::tabular`] (BOM, quoting, `,`/`;`/tab). Blank lines are skipped. Time must be
/// finite and strictly increasing, values finite.
pub fn parse_input_table(source: &str, text: &str) -> Result<InputTable, CliError> {
    let fail = |line: usize, message: String| CliError::Input(format!("{source}:{line}: {message}"));
    let table = tabular::read(source, text, tabular::Options::default()).map_err(|e| match e {
        TabularError::Empty { .. } => CliError::Input(format!("{source}: empty file, expected a header line")),
        TabularError::Ragged { line, fields, expected, .. } => fail(line, format!("{fields} fields, the header has {expected}")),
        other => CliError::Input(other.to_string()),
    })?;
    let (header_line, names) = (table.header_line, &table.header);
    let mut time_column = None;
    let mut input_columns: Vec<(usize, String)> = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let column = i + 1;
        if name == "time" {
            if time_column.is_some() {
                return Err(fail(header_line, format!("column {column}: duplicate column 'time'")));
            }
            time_column = Some(i);
        } else if INPUT_COLUMNS.contains(&name.as_str()) {
            if input_columns.iter().any(|(_, n)| n == name) {
                return Err(fail(header_line, format!("column {column}: duplicate column '{name}'")));
            }
            input_columns.push((i, name.clone()));
        } else {
            return Err(fail(
                header_line,
                format!("column {column}: unknown column '{name}' (expected time, {})", INPUT_COLUMNS.join(", ")),
            ));
        }
    }
    let time_column = time_column.ok_or_else(|| fail(header_line, "header has no 'time' column".to_string()))?;
    if !input_columns.iter().any(|(_, n)| n == "seat_az") {
        return Err(fail(header_line, "header has no 'seat_az' column".to_string()));
    }

    let mut times_s: Vec<f64> = Vec::new();
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); input_columns.len()];
    for (row, tabular::Row { line, fields }) in table.rows.iter().enumerate() {
        let line = *line;
        let number = |i: usize| -> Result<f64, CliError> {
            let field = &fields[i];
            let v = table
                .number(row, i)
                .map_err(|_| fail(line, format!("column {} ({}): '{field}' is not a number", i + 1, names[i])))?;
            if !v.is_finite() {
                return Err(fail(line, format!("column {} ({}): '{field}' is not finite", i + 1, names[i])));
            }
            Ok(v)
        };
        let t = number(time_column)?;
        if let Some(&previous) = times_s.last() {
            if t <= previous {
                return Err(fail(
                    line,
                    format!("column {} (time): {t} s does not increase (previous sample {previous} s)", time_column + 1),
                ));
            }
        }
        times_s.push(t);
        for (slot, (i, _)) in values.iter_mut().zip(&input_columns) {
            slot.push(number(*i)?);
        }
    }
    if times_s.is_empty() {
        return Err(CliError::Input(format!("{source}: no data rows after the header")));
    }
    Ok(InputTable {
        source: source.to_string(),
        times_s,
        columns: input_columns.into_iter().map(|(_, n)| n).zip(values).collect(),
    })
}
