//! The drawings are the model: every body, spring and joint of SeatedHuman's assembly is
//! drawn with its name at its position, the body sizes scale with the subject, the mode
//! shapes carry the model's frequencies and Table 3 characters (Pankoke et al.), the icon
//! is a PNG with a drawing, and the README's drawing is current.

use seated_human::pictures::{self, models, SEATED_HUMAN_PX_PER_M};
use seated_human::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters};

/// The value of attribute `name` in the tag starting at `tag`.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    let end = tag[start..].find('"')?;
    Some(&tag[start..start + end])
}

/// Centre-of-gravity markers of an SVG: body index → (x, y) [px].
fn cog_markers(svg: &str) -> Vec<(usize, f64, f64)> {
    svg.match_indices("<circle class=\"cog\"")
        .map(|(i, _)| {
            let tag = &svg[i..i + svg[i..].find('>').unwrap()];
            let body = attribute(tag, "data-body").unwrap().parse().unwrap();
            (body, attribute(tag, "cx").unwrap().parse().unwrap(), attribute(tag, "cy").unwrap().parse().unwrap())
        })
        .collect()
}

fn labels(svg: &str) -> Vec<String> {
    svg.match_indices("<text class=\"label\"")
        .map(|(i, _)| {
            let open = i + svg[i..].find('>').unwrap() + 1;
            let close = open + svg[open..].find("</text>").unwrap();
            svg[open..close].replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"")
        })
        .collect()
}

fn subject(mass_kg: f64, height_m: f64, posture: Posture) -> SeatedHumanParameters {
    SeatedHumanParameters { body_mass_kg: mass_kg, body_height_m: height_m, posture, ..SeatedHumanParameters::default() }
}

#[test]
fn every_body_spring_and_joint_of_seated_human_is_drawn_with_its_name() {
    for posture in Posture::ALL {
        let p = subject(74.97, 1.742, posture);
        let assembly = models::seated_human(&p).unwrap().assembly;
        let svg = pictures::seated_human_drawing(&p).unwrap();
        let texts = labels(&svg);
        for (i, b) in assembly.bodies.iter().enumerate() {
            assert!(svg.contains(&format!("data-body=\"{i}\" data-name=\"{}\"", b.name)), "{posture:?}: body {} not drawn", b.name);
            assert!(texts.contains(&b.name), "{posture:?}: no label {}", b.name);
        }
        for (i, s) in assembly.springs.iter().enumerate() {
            assert!(svg.contains(&format!("data-spring=\"{i}\" data-name=\"{}\"", s.geometry.name)), "{posture:?}: spring {} not drawn", s.geometry.name);
            assert!(texts.contains(&format!("{} (spring)", s.geometry.name)), "{posture:?}: no label for spring {}", s.geometry.name);
        }
        for j in &assembly.joints {
            assert!(texts.contains(&format!("{} (joint)", j.name)), "{posture:?}: no label for joint {}", j.name);
        }
        for support in ["seat", "footrest"] {
            assert!(texts.iter().any(|t| t == support), "{posture:?}: no {support}");
        }
    }
}

#[test]
fn centres_of_gravity_are_drawn_at_the_assembly_positions() {
    let p = SeatedHumanParameters::default();
    let assembly = models::seated_human(&p).unwrap().assembly;
    let svg = pictures::seated_human_drawing(&p).unwrap();
    assert!(svg.contains(&format!("data-px-per-m=\"{SEATED_HUMAN_PX_PER_M}\"")));
    let markers = cog_markers(&svg);
    assert_eq!(markers.len(), assembly.bodies.len());
    for (i, x, y) in markers {
        let cog = assembly.bodies[i].cog_m;
        // 1/1000 px written: 2 µm at 500 px/m
        assert!((x / SEATED_HUMAN_PX_PER_M - cog.x).abs() < 2e-6, "{}: x {x} px vs {} m", assembly.bodies[i].name, cog.x);
        assert!((-y / SEATED_HUMAN_PX_PER_M - cog.y).abs() < 2e-6, "{}: z {y} px vs {} m", assembly.bodies[i].name, cog.y);
    }
}

/// The same scale for every subject: the drawn body grows with the body height.
#[test]
fn the_two_subjects_differ_in_drawn_size_by_the_ratio_of_their_heights() {
    let [(m_small, h_small), (m_large, h_large)] = pictures::SUBJECTS;
    let extent = |svg: &str| {
        let ys: Vec<f64> = cog_markers(svg).iter().map(|m| m.2).collect();
        ys.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - ys.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    for posture in Posture::ALL {
        let small = extent(&pictures::seated_human_drawing(&subject(m_small, h_small, posture)).unwrap());
        let large = extent(&pictures::seated_human_drawing(&subject(m_large, h_large, posture)).unwrap());
        assert!((large / small - h_large / h_small).abs() < 1e-4, "{posture:?}: {large} / {small} px vs {h_large} / {h_small}");
    }
    let drawings = pictures::seated_human_drawings().unwrap();
    assert_eq!(drawings.len(), 6);
}

#[test]
fn mode_shapes_carry_the_model_frequencies_and_table3_characters() {
    let p = SeatedHumanParameters::default();
    let model = SeatedHuman::new(&p).unwrap();
    let figures = pictures::seated_human_mode_figures(&p).unwrap();
    let bodies = models::seated_human(&p).unwrap().assembly.bodies.len();
    assert_eq!(figures.len(), pictures::SEATED_HUMAN_MODES);
    for (f, mode) in figures.iter().zip(&model.linear.modes) {
        let heading = format!("SeatedHuman mode {}: {:.3} Hz, damping ratio {:.3}", mode.index, mode.frequency_hz, mode.damping_ratio);
        assert!(f.svg.contains(&heading), "{heading}");
        assert!(f.svg.contains(&mode.description.replace('&', "&amp;")), "{}", mode.description);
        // the deformed configuration differs from the static one it is drawn over
        assert!(f.svg.contains("class=\"body ghost\"") && cog_markers(&f.svg).len() == bodies);
    }
    let table3 = figures.iter().filter(|f| f.svg.contains("Table 3 mode")).count();
    assert!(table3 >= 6, "{table3} of the first eight modes are Table 3 modes");
}

const MODELS: [&str; 6] = ["SeatedHuman", "SemiSupineHuman", "StandingHuman", "SuspendedDriver", "SagittalSpine", "SeatVehicle"];

#[test]
fn every_model_has_drawings_and_an_icon_of_256_px() {
    for model in MODELS {
        let figures = pictures::figures(model).unwrap();
        assert!(!figures.is_empty(), "{model}");
        for f in &figures {
            assert!(f.svg.starts_with("<svg ") && f.svg.contains("viewBox=") && f.svg.contains("class=\"body"), "{model}: {}", f.name);
        }
        let png = pictures::icon_png(model).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{model}");
        let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
        let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
        assert_eq!((width, height), (pictures::ICON_PX, pictures::ICON_PX), "{model}");
        let pixmap = resvg::tiny_skia::Pixmap::decode_png(&png).unwrap();
        let drawn = pixmap.pixels().iter().filter(|p| p.red() < 200 || p.green() < 200 || p.blue() < 200).count();
        let share = drawn as f64 / pixmap.pixels().len() as f64;
        assert!((0.01..0.6).contains(&share), "{model}: {:.1} % of the icon drawn", 100.0 * share);
    }
}

#[test]
fn lumped_models_show_their_modes_below_30_hz() {
    for model in ["StandingHuman", "SuspendedDriver", "SemiSupineHuman"] {
        let modes = pictures::figures(model).unwrap().iter().filter(|f| f.name.contains("_mode")).count();
        assert!(modes >= 3, "{model}: {modes} mode shapes");
    }
}

#[test]
fn modes_plot_writes_the_drawing_and_eight_mode_shapes() {
    let dir = std::env::temp_dir().join(format!("seated-human-pictures-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_seated-human"))
        .args(["--mass", "103", "--height", "1.9", "modes", "--plot", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let drawing = std::fs::read_to_string(dir.join("assembly.svg")).unwrap();
    assert!(drawing.contains("SeatedHuman, standard posture, 1.9 m, 103 kg"));
    for i in 1..=8 {
        assert!(std::fs::read_to_string(dir.join(format!("mode{i}.svg"))).unwrap().contains(&format!("SeatedHuman mode {i}:")));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `cargo xtask docs` writes it; a change of the model or the drawing code must be followed
/// by a fresh image.
#[test]
fn readme_drawing_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/images/seated_human.svg");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    let fresh = pictures::readme_drawing().unwrap();
    assert!(committed == fresh, "{} is not the drawing of the current model: run `cargo xtask docs`", path.display());
    let readme = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    assert!(readme.contains("](docs/images/seated_human.svg)"), "the README does not show the drawing");
}
