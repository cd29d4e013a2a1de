//! `seated-human bake`: a copy of the SeatedHuman FMU whose start values are a calibration's
//! parameters, so they travel with the FMU to any importer.
//!
//! The new FMU differs from the given one in three files: `modelDescription.xml` (the start
//! attributes of every parameter, and the model description's `description`),
//! `resources/start_values.json` (the same values, which the binary takes as its start
//! values at fmi2Instantiate) and `documentation/calibration.html` (where the values came
//! from: the calibration result and, when it lies beside it, its summary.json). The GUID
//! stays: the variables are the same, only their start values changed.

use super::CliError;
use crate::cosim::generated::seated_human::DESCRIPTION;
use crate::cosim::Value;
use crate::cosim::bindings::seated_human::parameter_values;
use crate::models::seated_human::SeatedHumanParameters;
use quick_xml::events::{BytesStart, Event};
use std::collections::HashMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct BakeArgs {
    /// Calibration result (calibrated.json of `seated-human calibrate`) or a parameter JSON.
    pub calibrated: PathBuf,
    /// The SeatedHuman FMU to start from (as `cargo xtask fmu` packages it).
    #[arg(long, value_name = "FMU")]
    pub fmu: PathBuf,
    /// The FMU to write (e.g. Subject17.fmu); refused if it is the --fmu file itself.
    #[arg(long, value_name = "FMU")]
    pub out: PathBuf,
}

fn err(message: impl Into<String>) -> CliError {
    CliError::Failed(message.into())
}

/// The files the baked FMU replaces or adds.
const MODEL_DESCRIPTION: &str = "modelDescription.xml";
const DOCUMENTATION: &str = "documentation/calibration.html";
const INDEX: &str = "documentation/index.html";

/// Start value attribute text of a parameter value.
fn start_text(value: &Value) -> String {
    match value {
        Value::Real(x) => format!("{x:?}"),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

pub fn run(args: &BakeArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let parameters = SeatedHumanParameters::from_file(&args.calibrated).map_err(CliError::Parameters)?;
    if args.out.canonicalize().ok().is_some_and(|o| args.fmu.canonicalize().ok() == Some(o)) {
        return Err(CliError::Usage(format!("--out {} is the --fmu file itself: give another name", args.out.display())));
    }
    let fmu = |e: &dyn std::fmt::Display| CliError::content(&args.fmu, e);
    let file = std::fs::File::open(&args.fmu).map_err(|e| fmu(&e))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| fmu(&e))?;
    let description_xml = read_entry(&mut archive, MODEL_DESCRIPTION).map_err(|e| fmu(&e))?;
    let description_xml = String::from_utf8(description_xml).map_err(|e| fmu(&e))?;
    let starts: HashMap<&str, String> = parameter_values(&parameters).iter().map(|(spec, v)| (spec.name, start_text(v))).collect();
    let provenance = Provenance::read(&args.calibrated)?;
    let baked_xml = rewrite_start_values(&description_xml, &starts, &provenance.one_line()).map_err(|e| fmu(&e))?;
    let index = read_entry(&mut archive, INDEX).ok().and_then(|b| String::from_utf8(b).ok());

    let mut added: Vec<(String, Vec<u8>)> = vec![
        (MODEL_DESCRIPTION.into(), baked_xml.into_bytes()),
        (format!("resources/{}", crate::fmi::start_values::START_VALUES_FILE), start_values_json(&parameters).into_bytes()),
        (DOCUMENTATION.into(), provenance.html(&parameters).into_bytes()),
    ];
    if let Some(index) = index {
        let link = "<p><a href=\"calibration.html\">Start values of this FMU: calibrated parameters and where they came from</a></p>\n";
        let linked = match index.rfind("</body>") {
            Some(i) => format!("{}{link}{}", &index[..i], &index[i..]),
            None => format!("{index}{link}"),
        };
        added.push((INDEX.into(), linked.into_bytes()));
    }
    // Written beside the target and renamed: never a half-written FMU.
    let partial = args.out.with_extension("fmu.partial");
    let written = write_archive(&mut archive, &added, &partial).map_err(|e| CliError::content(&args.out, e));
    if let Err(e) = written.and_then(|_| std::fs::rename(&partial, &args.out).map_err(|e| CliError::file(&args.out, e))) {
        let _ = std::fs::remove_file(&partial);
        return Err(e);
    }
    writeln!(stdout, "{} written: {} start values from {}", args.out.display(), starts.len(), args.calibrated.display()).map_err(CliError::Io)
}

fn read_entry<R: Read + std::io::Seek>(archive: &mut zip::ZipArchive<R>, name: &str) -> Result<Vec<u8>, CliError> {
    let mut entry = archive.by_name(name).map_err(|e| err(format!("{name}: {e}")))?;
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).map_err(|e| err(format!("{name}: {e}")))?;
    Ok(bytes)
}

/// Copies every entry except those in `added` (unchanged, not recompressed), then adds them.
fn write_archive<R: Read + std::io::Seek>(archive: &mut zip::ZipArchive<R>, added: &[(String, Vec<u8>)], path: &Path) -> Result<(), CliError> {
    let file = std::fs::File::create(path).map_err(CliError::Io)?;
    let mut out = zip::ZipWriter::new(file);
    for i in 0..archive.len() {
        let entry = archive.by_index_raw(i).map_err(|e| err(e.to_string()))?;
        let name = entry.name().map_err(|e| err(e.to_string()))?.to_string();
        if added.iter().any(|(n, _)| *n == name) {
            continue;
        }
        out.raw_copy_file(entry).map_err(|e| err(format!("{name}: {e}")))?;
    }
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in added {
        out.start_file(name.as_str(), options).map_err(|e| err(format!("{name}: {e}")))?;
        out.write_all(bytes).map_err(|e| err(format!("{name}: {e}")))?;
    }
    out.finish().map_err(|e| err(e.to_string()))?;
    Ok(())
}

/// The model description with the start attribute of each named variable replaced and the
/// provenance appended to the model's description. Refuses a description of another model
/// (GUID) or one that lacks a parameter.
pub fn rewrite_start_values(xml: &str, starts: &HashMap<&str, String>, provenance: &str) -> Result<String, CliError> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut writer = quick_xml::Writer::new(Vec::new());
    let mut variable: Option<String> = None;
    let mut replaced = 0;
    let attribute = |e: &BytesStart, name: &str| -> Result<Option<String>, CliError> {
        let a = e.try_get_attribute(name).map_err(|x| err(x.to_string()))?;
        a.map(|a| a.normalized_value(quick_xml::XmlVersion::default()).map(|v| v.into_owned()).map_err(|x| err(x.to_string()))).transpose()
    };
    loop {
        let event = reader.read_event().map_err(|e| err(format!("modelDescription.xml at byte {}: {e}", reader.buffer_position())))?;
        let event = match event {
            Event::Eof => break,
            Event::Start(e) if e.name().as_ref() == "fmiModelDescription" => {
                let guid = attribute(&e, "guid")?.unwrap_or_default();
                if guid != DESCRIPTION.guid {
                    return Err(err(format!(
                        "its model description has GUID {guid}; this tool bakes the SeatedHuman FMU of its own version (GUID {})",
                        DESCRIPTION.guid
                    )));
                }
                let text = format!("{} {provenance}", attribute(&e, "description")?.unwrap_or_default());
                Event::Start(with_attribute(&e, "description", text.trim())?)
            }
            Event::Start(e) if e.name().as_ref() == "ScalarVariable" => {
                variable = attribute(&e, "name")?;
                Event::Start(e)
            }
            Event::End(e) if e.name().as_ref() == "ScalarVariable" => {
                variable = None;
                Event::End(e)
            }
            Event::Empty(e) if variable.is_some() && matches!(e.name().as_ref(), "Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                match variable.as_deref().and_then(|v| starts.get(v)) {
                    Some(start) => {
                        replaced += 1;
                        Event::Empty(with_attribute(&e, "start", start)?)
                    }
                    None => Event::Empty(e),
                }
            }
            other => other,
        };
        writer.write_event(event).map_err(|e| err(e.to_string()))?;
    }
    if replaced != starts.len() {
        return Err(err(format!("{replaced} of the {} parameters found in its model description", starts.len())));
    }
    String::from_utf8(writer.into_inner()).map_err(|e| err(e.to_string()))
}

/// `e` with attribute `name` set to `value` (added if absent), the others unchanged.
fn with_attribute(e: &BytesStart, name: &str, value: &str) -> Result<BytesStart<'static>, CliError> {
    let mut changed = BytesStart::new(e.name().as_ref().to_string());
    let mut found = false;
    for a in e.attributes() {
        let a = a.map_err(|x| err(x.to_string()))?;
        if a.key.as_ref() == name {
            changed.push_attribute((name, value));
            found = true;
        } else {
            changed.push_attribute(a);
        }
    }
    if !found {
        changed.push_attribute((name, value));
    }
    Ok(changed.into_owned())
}

/// `resources/start_values.json`: every parameter by its FMU name.
fn start_values_json(parameters: &SeatedHumanParameters) -> String {
    let mut object = serde_json::Map::new();
    for (spec, value) in parameter_values(parameters) {
        let v = match value {
            Value::Real(x) => serde_json::json!(x),
            Value::Integer(i) => serde_json::json!(i),
            Value::Boolean(b) => serde_json::json!(b),
            Value::String(s) => serde_json::json!(s),
        };
        object.insert(spec.name.to_string(), v);
    }
    serde_json::to_string_pretty(&serde_json::Value::Object(object)).unwrap_or_default()
}

/// Where the parameters came from: what calibrated.json carries, and its summary.json when
/// it lies beside it.
struct Provenance {
    source: String,
    calibrated: serde_json::Value,
    summary: Option<serde_json::Value>,
}

impl Provenance {
    fn read(path: &Path) -> Result<Provenance, CliError> {
        let text = std::fs::read_to_string(path).map_err(|e| CliError::file(path, e))?;
        let calibrated: serde_json::Value = serde_json::from_str(&text).map_err(|e| CliError::content(path, e))?;
        let summary = path
            .parent()
            .map(|d| d.join("summary.json"))
            .and_then(|p| std::fs::read_to_string(p).ok())
            .and_then(|t| serde_json::from_str(&t).ok());
        let source = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()).display().to_string();
        Ok(Provenance { source, calibrated, summary })
    }

    fn field(&self, name: &str) -> Option<String> {
        let v = self.summary.as_ref().and_then(|s| s.get(name)).or_else(|| self.calibrated.get(name))?;
        Some(match v {
            serde_json::Value::String(s) => s.clone(),
            other => other.to_string(),
        })
    }

    fn one_line(&self) -> String {
        let effect = self.field("effect_class").map(|e| format!(", effect class {e}")).unwrap_or_default();
        let name = Path::new(&self.source).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        format!("Start values baked from the calibration result {name}{effect} (documentation/calibration.html).")
    }

    fn html(&self, parameters: &SeatedHumanParameters) -> String {
        let escape = |s: &str| s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
        let mut rows = String::new();
        let mut facts = vec![("calibration result", self.source.clone())];
        for (label, key) in [
            ("format", "format"),
            ("effect class", "effect_class"),
            ("decision", "decision"),
            ("records", "records"),
            ("subject of the dataset", "subject"),
            ("error of the default model", "error_default"),
            ("error of the base fit", "error_before"),
            ("error of the selected model", "error_after"),
            ("noise level", "noise_error"),
            ("error metric", "metric"),
            ("measurement chain (not part of the FMU)", "measurement_model"),
        ] {
            if let Some(v) = self.field(key).filter(|v| v != "null") {
                facts.push((label, v));
            }
        }
        if self.summary.is_none() {
            facts.push(("summary", "no summary.json beside the calibration result: dataset and fit errors unknown".into()));
        }
        for (label, value) in &facts {
            rows += &format!("<tr><th>{}</th><td>{}</td></tr>\n", escape(label), escape(value));
        }
        let mut values = String::new();
        for (spec, value) in parameter_values(parameters) {
            values += &format!("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", spec.name, escape(&start_text(&value)), spec.unit.unwrap_or(""));
        }
        format!(
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Calibrated start values</title></head><body>\n\
<h1>Calibrated start values</h1>\n<p>The start values of this FMU's parameters are the parameters of a calibration \
(<code>seated-human calibrate</code>), written by <code>seated-human bake</code>. They are also in \
<code>resources/start_values.json</code>, which the binary applies at fmi2Instantiate.</p>\n\
<h2>Where they came from</h2>\n<table>\n{rows}</table>\n<h2>Values</h2>\n<table>\n<tr><th>parameter</th><th>start</th><th>unit</th></tr>\n{values}</table>\n</body></html>\n"
        )
    }
}
