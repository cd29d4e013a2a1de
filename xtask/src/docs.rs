//! `documentation/index.html` of the FMU, generated from the model description (variables)
//! and the model's documentation file (see [`documentation_file`]). SeatedHuman's sign
//! conventions, assumptions and references are listed here; the other models carry theirs
//! in their own documentation file.

use crate::markdown::{escape, inline, to_html};
use crate::model_description::{ModelInfo, Variable};
use seated_human::pictures::Figure;

const STYLE: &str = "body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em;line-height:1.4}\
table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #bbb;padding:.2em .5em;text-align:left;vertical-align:top}\
th{background:#eee}code{background:#f4f4f4;padding:0 .2em}pre{background:#f4f4f4;padding:.5em;overflow:auto}\
figure{margin:1em 0}figure svg{max-width:100%;height:auto;display:block}figcaption{font-size:.9em;color:#444}";

const SIGN_CONVENTIONS: &[&str] = &[
    "Sagittal plane: `x` points forward (anterior), `z` points up.",
    "Disc compression forces (`*_Fc`) are positive in compression.",
    "Disc shear forces (`*_Fs`) are positive for anterior shear of the upper vertebra relative to the lower one.",
    "Support forces (`seat_*`, `feet_*`) are the forces from the support acting on the body, `z` up: at rest `seat_Fz + feet_Fz` equals the body weight.",
    "Accelerations (inputs `seat_*`, `floor_*` and outputs `head_*`, `pelvis_az`, `torso_az`) are absolute accelerations, without gravity: a body at rest reads 0.",
    "Disc forces and support forces are totals: static part (gravity preload, static muscle force and pelvis moment) plus dynamic part.",
];

const ASSUMPTIONS: &[&str] = &[
    "Two-dimensional (sagittal) model of rigid bodies connected by linear springs: head, neck, upper torso, upper arm, forearm, pelvis, thigh, lower leg, foot, lumbar vertebrae L3, L4, L5 and a three-mass viscera chain.",
    "Linear, time-invariant: small motions about the static seated posture. Gravity acts as a preload only (it sets the static forces, not the stiffness).",
    "Rigid joints of the paper's stiffness table (\"∞\") are exact constraints, not penalty springs.",
    "Energy dissipation by modal damping: the paper's damping ratios are assigned to the undamped modes; modes above mode 8 use `damping_ratio_higher_modes`.",
    "Body height and mass adaptation by the paper's scaling equations; three postures (standard, bent forward, relaxed) with their static muscle force and pelvis moment.",
    "With `feet_on_seat = true` (default) the footrest moves with the seat and the floor inputs are not used; with `false` the feet follow the floor inputs.",
    "Time stepping by exact discretisation of the state-space model (first-order hold when input derivatives are given, zero-order hold otherwise): the result does not depend on the communication step size.",
];

const REFERENCES: &[&str] = &[
    "S. Pankoke, B. Buck, H. P. Wölfel 1998, Journal of Sound and Vibration 215 (4), 827–839: Dynamic FE model of sitting man adjustable to body height, body mass and posture used for calculating internal forces in the lumbar vertebral disks. Tables 1–5 (inertia, stiffness, modal damping, static forces, spinal-segment verification).",
    "M. H. Berkson, A. Nachemson, A. B. Schultz 1979, Journal of Biomechanical Engineering 101, 53–57: mechanical properties of human lumbar spine motion segments, part II: response in compression and shear.",
    "A. B. Schultz, D. N. Warwick, M. H. Berkson, A. L. Nachemson 1979, Journal of Biomechanical Engineering 101, 46–52: mechanical properties of human lumbar spine motion segments, part I: flexion, extension, lateral bending and torsion.",
    "H. Seidel 1995, Schriftenreihe der Bundesanstalt für Arbeitsmedizin Berlin: Belastung der Lendenwirbelsäule durch stoßhaltige Ganzkörperschwingungen (measurements used for identification).",
    "FMI 2.0 standard (Functional Mock-up Interface for Model Exchange and Co-Simulation, Modelica Association).",
];

fn cell(text: &str) -> String {
    if text.is_empty() {
        "".to_string()
    } else {
        escape(text)
    }
}

fn type_label(v: &Variable, info: &ModelInfo) -> String {
    if v.type_name == "Enumeration" {
        let items = info
            .enumerations
            .iter()
            .find(|(name, _)| *name == v.declared_type)
            .map(|(_, items)| {
                items.iter().map(|(n, val)| format!("{n}={val}")).collect::<Vec<_>>().join(", ")
            })
            .unwrap_or_default();
        format!("Enumeration {} ({})", v.declared_type, items)
    } else {
        v.type_name.clone()
    }
}

fn variable_rows(info: &ModelInfo, causality: &str) -> String {
    let mut rows = String::new();
    for v in info.variables.iter().filter(|v| v.causality == causality) {
        let range = match (v.min.as_str(), v.max.as_str()) {
            ("", "") => String::new(),
            (min, max) => format!("{min} … {max}"),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            cell(&v.value_reference),
            escape(&type_label(v, info)),
            cell(&v.causality),
            cell(&v.variability),
            cell(&v.initial),
            cell(&v.unit),
            cell(&v.start),
            escape(&range),
            escape(&v.description),
        ));
    }
    rows
}

/// The documentation file of a model, relative to the repository root: `docs/model.md` for
/// SeatedHuman, otherwise `docs/models/<name>.md` with the modelIdentifier in snake case
/// without a trailing `_human` (SemiSupineHuman → `docs/models/semi_supine.md`).
pub fn documentation_file(model_identifier: &str) -> std::path::PathBuf {
    if model_identifier == "SeatedHuman" {
        return std::path::PathBuf::from("docs/model.md");
    }
    let mut snake = String::new();
    for (i, c) in model_identifier.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            snake.push('_');
        }
        snake.push(c.to_ascii_lowercase());
    }
    let name = snake.strip_suffix("_human").unwrap_or(&snake);
    std::path::Path::new("docs").join("models").join(format!("{name}.md"))
}

/// The README's drawing, relative to the repository root.
pub const README_DRAWING: &str = "docs/images/seated_human.svg";

/// `cargo xtask docs`: (re)write the README's drawing from the model's assembly.
pub fn write_readme_drawing() -> crate::Result<()> {
    let path = crate::workspace::root().join(README_DRAWING);
    let svg = seated_human::pictures::readme_drawing().map_err(|e| e.to_string())?;
    if std::fs::read_to_string(&path).ok().as_deref() == Some(svg.as_str()) {
        eprintln!("xtask: {} is current", path.display());
        return Ok(());
    }
    std::fs::write(&path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    eprintln!("xtask: wrote {}", path.display());
    Ok(())
}

/// The drawings and mode shapes, inline (the page needs no other file).
fn figures_section(figures: &[Figure]) -> String {
    let mut h = String::from("<h2>Drawings and mode shapes</h2>\n<p>Drawn from the assembly the FMU runs (<code>seated-human modes --plot DIR</code> writes SeatedHuman's for any subject). Names are the model's own.</p>\n");
    for f in figures {
        let svg = f.svg.trim_start_matches(|c| c != '<');
        h.push_str(&format!("<figure class=\"model-figure\" data-figure=\"{}\">\n{svg}<figcaption>{}</figcaption>\n</figure>\n", escape(&f.name), escape(&f.caption)));
    }
    h
}

/// The HTML page. `model_md` is the content of the model's documentation file, if present;
/// `platforms` the binaries in the archive (`linux64`, `win64`, `darwin64`); `figures` the
/// model's drawings and mode shapes.
pub fn index_html(info: &ModelInfo, model_md: Option<&str>, platforms: &[&str], figures: &[Figure]) -> String {
    let seated_human = info.model_identifier == "SeatedHuman";
    let mut h = String::new();
    let title = format!("{} — FMI 2.0 Co-Simulation FMU", info.model_name);
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
        escape(&title),
        escape(&title)
    ));
    h.push_str(&format!("<p>{}</p>\n", escape(&info.description)));
    h.push_str("<h2>Summary</h2>\n<table>\n");
    let count = |c: &str| info.variables.iter().filter(|v| v.causality == c).count();
    let mut summary = vec![
        ("FMI version", info.fmi_version.clone()),
        ("Interface", "Co-Simulation".to_string()),
        ("Model identifier", info.model_identifier.clone()),
        ("GUID", info.guid.clone()),
        (
            "Variables",
            format!(
                "{} ({} parameters, {} calculated parameters, {} inputs, {} outputs)",
                info.variables.len(),
                count("parameter"),
                count("calculatedParameter"),
                count("input"),
                count("output")
            ),
        ),
    ];
    if !info.default_experiment.is_empty() {
        let de = info
            .default_experiment
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect::<Vec<_>>()
            .join(", ");
        summary.push(("Default experiment", de));
    }
    let caps = info
        .co_simulation
        .iter()
        .filter(|(k, v)| k.as_str() != "modelIdentifier" && v.as_str() == "true")
        .map(|(k, _)| k.clone())
        .collect::<Vec<_>>()
        .join(", ");
    summary.push(("Capabilities", caps));
    summary.push(("Platforms", platforms.join(", ")));
    for (k, v) in summary {
        h.push_str(&format!("<tr><th>{}</th><td>{}</td></tr>\n", escape(k), escape(&v)));
    }
    h.push_str("</table>\n");
    if !figures.is_empty() {
        h.push_str(&figures_section(figures));
    }

    if seated_human {
        h.push_str("<h2>Sign conventions</h2>\n<ul>\n");
        for s in SIGN_CONVENTIONS {
            h.push_str(&format!("<li>{}</li>\n", inline(s)));
        }
        h.push_str("</ul>\n");
    }

    h.push_str("<h2>Variables</h2>\n<p>All variables of <code>modelDescription.xml</code>, SI units.</p>\n");
    let groups = [
        ("input", "Inputs"),
        ("output", "Outputs"),
        ("parameter", "Parameters"),
        ("calculatedParameter", "Calculated parameters"),
        ("local", "Local variables"),
        ("independent", "Independent variable"),
    ];
    for (causality, heading) in groups {
        if count(causality) == 0 {
            continue;
        }
        h.push_str(&format!("<h3>{heading}</h3>\n<table>\n<thead><tr><th>Name</th><th>VR</th><th>Type</th><th>Causality</th><th>Variability</th><th>Initial</th><th>Unit</th><th>Start</th><th>Range</th><th>Description</th></tr></thead>\n<tbody>\n"));
        h.push_str(&variable_rows(info, causality));
        h.push_str("</tbody>\n</table>\n");
    }

    if seated_human {
        h.push_str("<h2>Assumptions</h2>\n<ul>\n");
        for s in ASSUMPTIONS {
            h.push_str(&format!("<li>{}</li>\n", inline(s)));
        }
        h.push_str("</ul>\n");
    }

    if let Some(md) = model_md {
        h.push_str("<h2>Model documentation</h2>\n<div class=\"model-md\">\n");
        h.push_str(&to_html(md, 2));
        h.push_str("</div>\n");
    }

    if seated_human {
        h.push_str("<h2>References</h2>\n<ol>\n");
        for s in REFERENCES {
            h.push_str(&format!("<li>{}</li>\n", inline(s)));
        }
        h.push_str("</ol>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_every_variable_and_includes_model_md() {
        let path = crate::package::model_descriptions().unwrap().into_iter().find(|p| p.ends_with("SeatedHuman.xml")).unwrap();
        let info = ModelInfo::from_path(&path).unwrap();
        let html = index_html(&info, Some("# Geometry\n\n| a | b |\n|---|---|\n| 1 | 2 |\n"), &["linux64"], &[]);
        for v in &info.variables {
            assert!(html.contains(&format!("<code>{}</code>", v.name)), "{} missing", v.name);
        }
        assert!(html.contains("<h3>Geometry</h3>"));
        assert!(html.contains("compression"));
    }

    /// The drawings are in the page itself: no file beside it is needed to show them.
    #[test]
    fn figures_are_inline() {
        let path = crate::package::model_descriptions().unwrap().into_iter().find(|p| p.ends_with("StandingHuman.xml")).unwrap();
        let info = ModelInfo::from_path(&path).unwrap();
        let figures = seated_human::pictures::figures(&info.model_identifier).unwrap();
        let html = index_html(&info, None, &["linux64"], &figures);
        assert_eq!(html.matches("<figure class=\"model-figure\"").count(), figures.len());
        assert_eq!(html.matches("<svg xmlns=").count(), figures.len());
        assert!(!html.contains("<img") && !html.contains(".svg\""), "the page refers to a file");
    }

    /// Each model's page comes from its own file; SeatedHuman's conventions stay on its page.
    #[test]
    fn every_model_has_its_own_documentation_file() {
        assert_eq!(documentation_file("SeatedHuman"), std::path::PathBuf::from("docs/model.md"));
        assert_eq!(documentation_file("SemiSupineHuman"), std::path::PathBuf::from("docs/models/semi_supine.md"));
        assert_eq!(documentation_file("SeatVehicle"), std::path::PathBuf::from("docs/models/seat_vehicle.md"));
        for path in crate::package::model_descriptions().unwrap() {
            let info = ModelInfo::from_path(&path).unwrap();
            let file = crate::workspace::root().join(documentation_file(&info.model_identifier));
            assert!(file.is_file(), "{}: no documentation file {}", info.model_identifier, file.display());
            let html = index_html(&info, Some("text"), &["linux64"], &[]);
            assert_eq!(html.contains("Disc compression forces"), info.model_identifier == "SeatedHuman", "{}", info.model_identifier);
        }
    }
}
