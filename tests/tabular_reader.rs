//! The one CSV reader (`seated_human::tabular`): what a spreadsheet writes is read, and
//! what cannot be read is named by file, line and column.

use seated_human::tabular::{self, read, Options, TabularError};

const PLAIN: Options = Options { comments: false };

#[test]
fn a_byte_order_mark_is_not_part_of_the_first_name() {
    let t = read("x.csv", "\u{feff}time,seat_az\r\n0,1\r\n0.1,2\r\n", PLAIN).unwrap();
    assert_eq!(t.header, ["time", "seat_az"]);
    assert_eq!(t.rows.len(), 2);
    assert_eq!(t.number(1, 1).unwrap(), 2.0);
}

#[test]
fn quoted_fields_keep_their_delimiters() {
    let t = read("x.csv", "\"time\",\"seat, az\"\n\"0\",\" 1.5 \"\n", PLAIN).unwrap();
    assert_eq!(t.header, ["time", "seat, az"]);
    assert_eq!(t.rows[0].fields, ["0", "1.5"]);
    assert_eq!(t.number(0, 1).unwrap(), 1.5);
}

#[test]
fn semicolon_and_tab_files_are_detected_from_the_header() {
    for (delimiter, text) in [(b';', "time;seat_az\n0;1\n0.5;-2e-3\n"), (b'\t', "time\tseat_az\n0\t1\n0.5\t-2e-3\n")] {
        let t = read("x.csv", text, PLAIN).unwrap();
        assert_eq!(t.delimiter, delimiter);
        assert_eq!(t.header, ["time", "seat_az"]);
        assert_eq!(t.number(1, 1).unwrap(), -2e-3);
    }
    // a quoted ';' in a comma file does not decide the delimiter
    assert_eq!(read("x.csv", "time,\"a;b;c\"\n0,1\n", PLAIN).unwrap().delimiter, b',');
}

#[test]
fn numbers_parse_as_str_parse_does() {
    let samples = ["0.1", "1e-310", "-0", "3.141592653589793238", "  7  ", "NaN", "inf"];
    let text = format!("a\n{}\n", samples.join("\n"));
    let t = read("x.csv", &text, PLAIN).unwrap();
    for (i, s) in samples.iter().enumerate() {
        let expected: f64 = s.trim().parse().unwrap();
        assert_eq!(t.number(i, 0).unwrap().to_bits(), expected.to_bits(), "{s}");
    }
}

#[test]
fn a_bad_number_names_file_line_and_column() {
    let t = read("bad.csv", "time,seat_az\n\n0,1\n0.1,abc\n", PLAIN).unwrap();
    let e = t.number(1, 1).unwrap_err();
    assert_eq!(e, TabularError::NotANumber { source: "bad.csv".into(), line: 4, column: 2, name: "seat_az".into(), text: "abc".into() });
    assert_eq!(e.to_string(), "bad.csv: line 4, column 2 ('seat_az'): 'abc' is not a number");
}

#[test]
fn a_ragged_row_names_its_line_and_first_missing_column() {
    let e = read("r.csv", "a,b,c\n1,2,3\n# note\n1,2\n", PLAIN).unwrap_err();
    // without comments, the '#' line is a row of one field
    assert_eq!(e.to_string(), "r.csv: line 3, column 2: 1 fields, the header has 3");
    let e = read("r.csv", "a,b,c\n1,2,3\n  # note, with \"a quote\"\n1,2\n", Options { comments: true }).unwrap_err();
    assert_eq!(e, TabularError::Ragged { source: "r.csv".into(), line: 4, column: 3, fields: 2, expected: 3 });
}

#[test]
fn comments_are_skipped_only_when_allowed() {
    let text = "# rig 3\ntime,seat_az\n# calibrated\n0,1\n\n0.1,2\n";
    let t = read("c.csv", text, Options { comments: true }).unwrap();
    assert_eq!(t.header_line, 2);
    assert_eq!(t.rows.iter().map(|r| r.line).collect::<Vec<_>>(), [4, 6]);
    let t = read("c.csv", text, PLAIN).unwrap_err();
    assert!(matches!(t, TabularError::Ragged { line: 2, .. }), "{t}");
}

#[test]
fn an_empty_file_is_named() {
    for text in ["", "\u{feff}", "\n \n", "\u{feff}\r\n"] {
        assert_eq!(read("e.csv", text, PLAIN).unwrap_err().to_string(), "e.csv: empty file (expected a header row)");
    }
    assert!(matches!(read("e.csv", "# only a note\n", Options { comments: true }), Err(TabularError::Empty { .. })));
    let t = read("h.csv", "time,seat_az\n", PLAIN).unwrap();
    assert!(t.rows.is_empty());
}

/// A scratch folder of this test binary under the build's target directory.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("tabular-reader-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn binary(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_seated-human")).args(args).output().unwrap()
}

/// The same samples as a plain comma file and as Excel writes them (BOM, `;`, quoted
/// header, CRLF).
fn both_files(stem: &str, header: &[&str], rows: &[Vec<f64>]) -> (String, String) {
    let plain = scratch(&format!("{stem}-plain.csv"));
    let excel = scratch(&format!("{stem}-excel.csv"));
    let mut a = header.join(",") + "\n";
    let mut b = String::from("\u{feff}") + &header.iter().map(|h| format!("\"{h}\"")).collect::<Vec<_>>().join(";") + "\r\n";
    for r in rows {
        let fields: Vec<String> = r.iter().map(|v| format!("{v:?}")).collect();
        a += &(fields.join(",") + "\n");
        b += &(fields.join(";") + "\r\n");
    }
    std::fs::write(&plain, a).unwrap();
    std::fs::write(&excel, b).unwrap();
    (plain.display().to_string(), excel.display().to_string())
}

#[test]
fn simulate_reads_an_excel_file_as_the_plain_one() {
    let rows: Vec<Vec<f64>> = (0..200).map(|i| i as f64 * 1e-3).map(|t| vec![t, (40.0 * t).sin(), 0.1 * (7.0 * t).cos()]).collect();
    let (plain, excel) = both_files("simulate", &["time", "seat_az", "seat_ax"], &rows);
    let mut outputs = Vec::new();
    for (input, name) in [(&plain, "plain-out.csv"), (&excel, "excel-out.csv")] {
        let output = scratch(name);
        let out = binary(&["simulate", "--input", input, "--output", output.to_str().unwrap()]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        outputs.push(std::fs::read(&output).unwrap());
    }
    assert!(outputs[0].len() > 1000);
    assert_eq!(outputs[0], outputs[1], "the Excel file simulates bit for bit as the plain one");

    let bad = scratch("bad-excel.csv");
    std::fs::write(&bad, "\u{feff}time;seat_az\r\n0;1\r\n0,1;2\r\n").unwrap();
    let out = binary(&["simulate", "--input", bad.to_str().unwrap(), "--output", scratch("bad-out.csv").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("bad-excel.csv:3: column 1 (time): '0,1' is not a number"), "{stderr}");
}

#[test]
fn assess_reads_an_excel_file_as_the_plain_one() {
    let rows: Vec<Vec<f64>> = (0..2000).map(|i| i as f64 * 1e-3).map(|t| vec![t, 2.0 * (31.4 * t).sin()]).collect();
    let (plain, excel) = both_files("assess", &["time", "az"], &rows);
    let json = |input: &str| {
        let out = binary(&["assess", "--input", input, "--weighting", "Wk", "--z", "az"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["source"] = serde_json::Value::Null;
        v
    };
    assert_eq!(json(&plain), json(&excel));
}

/// The header alone, as `read` finds it (byte-order mark, comment and blank lines before it),
/// whatever the rows after it hold.
#[test]
fn the_header_reads_alone_before_a_broken_row() {
    let text = "\u{feff}# rig notes\n\ntime;seat_az\n1;2;3\n";
    let header = tabular::read_header("t.csv", text, Options { comments: true }).unwrap();
    assert_eq!((header.header_line, header.header.clone(), header.rows.len()), (3, vec!["time".to_string(), "seat_az".to_string()], 0));
    assert!(tabular::read("t.csv", text, Options { comments: true }).is_err());
    assert!(matches!(tabular::read_header("t.csv", "# only a note\n", Options { comments: true }), Err(TabularError::Empty { .. })));
}
