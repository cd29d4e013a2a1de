//! Pictures of the models, drawn from the code: the assembly of every model in the sagittal
//! plane, the mode shapes, and the FMU icon `model.png`. `seated-human modes --plot DIR`
//! writes SeatedHuman's; `cargo xtask fmu` puts them into each archive's documentation page
//! and `cargo xtask docs` writes the README's drawing (`docs/images/seated_human.svg`).
//!
//! The scenes come from the assemblies the FMUs run (`models`), so a drawing cannot drift
//! from its model; `svg` renders them.

pub mod error;
pub mod models;
pub mod scene;
pub mod svg;

pub use error::PictureError;
use crate::models::seated_human::{Posture, SeatedHumanParameters};
use models::{DrawnAssembly, ModeShape};
use scene::Scene;
use svg::Drawing;

/// Scale of the SeatedHuman drawings, the same for every subject so that body sizes
/// compare [px/m].
pub const SEATED_HUMAN_PX_PER_M: f64 = 500.0;
/// The two subjects drawn besides the default one: (body mass [kg], body height [m]).
pub const SUBJECTS: [(f64, f64); 2] = [(47.0, 1.55), (103.0, 1.90)];
/// Largest drawn displacement of a mode shape, as a share of the drawing's extent.
const MODE_AMPLITUDE_SHARE: f64 = 0.09;
/// SeatedHuman modes drawn (the eight of Table 3 of Pankoke et al.).
pub const SEATED_HUMAN_MODES: usize = 8;

/// One picture: a file stem, a caption and the SVG document.
#[derive(Debug, Clone)]
pub struct Figure {
    pub name: String,
    pub caption: String,
    pub svg: String,
}

fn subject_title(p: &SeatedHumanParameters) -> String {
    format!("SeatedHuman, {} posture, {} m, {} kg", p.posture.name(), p.body_height_m, p.body_mass_kg)
}

fn subject(mass_kg: f64, height_m: f64, posture: Posture) -> SeatedHumanParameters {
    SeatedHumanParameters { body_mass_kg: mass_kg, body_height_m: height_m, posture, ..SeatedHumanParameters::default() }
}

/// The labelled drawing of one SeatedHuman subject at [`SEATED_HUMAN_PX_PER_M`].
pub fn seated_human_drawing(p: &SeatedHumanParameters) -> Result<String, PictureError> {
    let scene = models::seated_human(p)?.scene();
    let title = vec![subject_title(p), "bodies (outline through their joints and spring anchors, ⊕ centre of gravity), springs, joints, seat and footrest".to_string()];
    Ok(svg::render(&Drawing { title, scene: &scene, ghost: None, px_per_m: SEATED_HUMAN_PX_PER_M, labels: true, icon: false }))
}

/// Scale of the lumbar detail [px/m].
pub const LUMBAR_DETAIL_PX_PER_M: f64 = 2400.0;

/// The lumbar spine enlarged: L3–L5 with discs, posterior elements, viscera and their
/// springs, which the whole-body drawing shows only a few pixels long.
pub fn seated_human_lumbar_detail(p: &SeatedHumanParameters) -> Result<String, PictureError> {
    let scene = models::seated_human(p)?.scene();
    let l4 = scene.bodies.iter().find(|b| b.name == "L4").ok_or(PictureError::MissingBody("L4"))?.cog_m;
    let half = nalgebra::Vector2::new(0.085, 0.075);
    let detail = scene.within(l4 - half, l4 + half);
    let title = vec![format!("{}: lumbar spine and viscera", subject_title(p)), "zero-length bushings drawn along their axis".to_string()];
    Ok(svg::render(&Drawing { title, scene: &detail, ghost: None, px_per_m: LUMBAR_DETAIL_PX_PER_M, labels: true, icon: false }))
}

/// The README's drawing: the default subject in the standard posture.
pub fn readme_drawing() -> Result<String, PictureError> {
    seated_human_drawing(&SeatedHumanParameters::default())
}

/// Scale that draws a scene about `target_px` across [px/m].
fn fit_scale(scene: &Scene, target_px: f64) -> f64 {
    let points = scene.bodies.iter().map(|b| b.cog_m).chain(scene.elements.iter().flat_map(|e| [e.a_m, e.b_m]));
    let (mut min, mut max) = (nalgebra::Vector2::repeat(f64::INFINITY), nalgebra::Vector2::repeat(f64::NEG_INFINITY));
    for p in points {
        min = min.inf(&p);
        max = max.sup(&p);
    }
    let extent = (max - min).amax().max(0.05);
    target_px / extent
}

fn drawing_figure(name: &str, title: Vec<String>, scene: &Scene, px_per_m: f64) -> Figure {
    let caption = title.join(" — ");
    Figure { name: name.to_string(), caption, svg: svg::render(&Drawing { title, scene, ghost: None, px_per_m, labels: true, icon: false }) }
}

/// The undeformed (grey) and deformed assembly of each mode.
fn mode_figures(model: &str, drawn: &DrawnAssembly, modes: &[ModeShape], px_per_m: f64) -> Result<Vec<Figure>, PictureError> {
    let base = drawn.scene();
    let extent_m = fit_scale(&base, 1.0).recip();
    let mut figures = Vec::new();
    for mode in modes {
        let (undeformed, deformed) = models::mode_scenes(drawn, mode, MODE_AMPLITUDE_SHARE * extent_m)?;
        let mut title = vec![
            format!("{model} mode {}: {:.3} Hz, damping ratio {:.3}", mode.index, mode.frequency_hz, mode.damping_ratio),
            mode.character.clone(),
            "grey: static configuration; colour: mode shape (arbitrary amplitude)".to_string(),
        ];
        if model != "SeatedHuman" {
            title.push("damping ratio of the undamped mode from the discrete dampers (diagonal of ΦᵀCΦ; above 1: overdamped)".to_string());
        }
        let svg = svg::render(&Drawing { title: title.clone(), scene: &deformed, ghost: Some(&undeformed), px_per_m, labels: false, icon: false });
        figures.push(Figure { name: format!("{}_mode{}", snake(model), mode.index), caption: title[..2].join(" — "), svg });
    }
    Ok(figures)
}

fn snake(model: &str) -> String {
    let mut s = String::new();
    for (i, c) in model.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            s.push('_');
        }
        s.push(c.to_ascii_lowercase());
    }
    s
}

/// SeatedHuman's drawings: three postures for each of the two [`SUBJECTS`].
pub fn seated_human_drawings() -> Result<Vec<Figure>, PictureError> {
    let mut figures = Vec::new();
    for (mass_kg, height_m) in SUBJECTS {
        for posture in Posture::ALL {
            let p = subject(mass_kg, height_m, posture);
            let name = format!("seated_human_{}_{:.0}kg_{:.0}cm", posture.name().replace('-', "_"), mass_kg, height_m * 100.0);
            figures.push(Figure { name, caption: subject_title(&p), svg: seated_human_drawing(&p)? });
        }
    }
    Ok(figures)
}

/// SeatedHuman's first [`SEATED_HUMAN_MODES`] mode shapes for one subject.
pub fn seated_human_mode_figures(p: &SeatedHumanParameters) -> Result<Vec<Figure>, PictureError> {
    let modes = models::seated_human_modes(p, SEATED_HUMAN_MODES)?;
    mode_figures("SeatedHuman", &models::seated_human(p)?, &modes, SEATED_HUMAN_PX_PER_M)
}

/// Every figure of a model's documentation page: its drawings, then its mode shapes.
pub fn figures(model_identifier: &str) -> Result<Vec<Figure>, PictureError> {
    let target = 420.0;
    match model_identifier {
        "SeatedHuman" => {
            let mut all = seated_human_drawings()?;
            let p = SeatedHumanParameters::default();
            all.push(Figure { name: "seated_human_lumbar_detail".into(), caption: format!("{}: lumbar spine", subject_title(&p)), svg: seated_human_lumbar_detail(&p)? });
            all.extend(seated_human_mode_figures(&SeatedHumanParameters::default())?);
            Ok(all)
        }
        "SemiSupineHuman" => {
            let drawn = models::semi_supine()?;
            let human = crate::models::semi_supine::SemiSupineHuman::new(&Default::default())?;
            let scene = drawn.scene();
            let s = fit_scale(&scene, 560.0);
            let mut modes = models::lumped_modes(&drawn, &human.model.damping, crate::models::semi_supine::ANALYSIS_RANGE_HZ.1, usize::MAX)?;
            for m in &mut modes {
                if let Some(own) = human.modes.iter().find(|o| o.index == m.index) {
                    m.character = own.description.clone();
                }
            }
            let mut all = vec![drawing_figure("semi_supine_human", vec!["SemiSupineHuman (Govindan et al.): five segments on the support".into()], &scene, s)];
            all.extend(mode_figures("SemiSupineHuman", &drawn, &modes, s)?);
            Ok(all)
        }
        "StandingHuman" | "SuspendedDriver" => {
            let drawn = if model_identifier == "StandingHuman" { models::standing() } else { models::suspended_driver() };
            let scene = drawn.scene();
            // the chains are tall and narrow: more pixels per metre keep their lanes apart
            let s = fit_scale(&scene, 600.0);
            let damping = drawn.assembly.reduce()?.damping;
            let modes = models::lumped_modes(&drawn, &damping, 30.0, 8)?;
            let title = vec![format!("{model_identifier}: lumped masses (heights of the model; masses at one height drawn side by side), springs and dampers")];
            let mut all = vec![drawing_figure(&snake(model_identifier), title, &scene, s)];
            all.extend(mode_figures(model_identifier, &drawn, &modes, s)?);
            Ok(all)
        }
        "SagittalSpine" => {
            let scene = models::sagittal_spine()?;
            let title = vec!["SagittalSpine: rest posture, bodies between their disc interfaces, all-DOF compliances and the cushion".into()];
            Ok(vec![drawing_figure("sagittal_spine", title, &scene, fit_scale(&scene, target))])
        }
        "SeatVehicle" => {
            let scene = models::seat_vehicle();
            let title = vec!["SeatVehicle: half-car, cab on mounts, suspension seat (x positions of the model, heights schematic)".into()];
            Ok(vec![drawing_figure("seat_vehicle", title, &scene, fit_scale(&scene, 520.0))])
        }
        other => Err(PictureError::NoDrawing(other.to_string())),
    }
}

/// The icon's scene of a model (SeatedHuman: the default subject, standard posture).
fn icon_scene(model_identifier: &str) -> Result<Scene, PictureError> {
    Ok(match model_identifier {
        "SeatedHuman" => models::seated_human(&SeatedHumanParameters::default())?.scene(),
        "SemiSupineHuman" => models::semi_supine()?.scene(),
        "StandingHuman" => models::standing().scene(),
        "SuspendedDriver" => models::suspended_driver().scene(),
        "SagittalSpine" => models::sagittal_spine()?,
        "SeatVehicle" => models::seat_vehicle(),
        other => return Err(PictureError::NoIcon(other.to_string())),
    })
}

/// Side of the icon `model.png` [px].
pub const ICON_PX: u32 = 256;

/// The icon as SVG: the drawing without text, square.
pub fn icon_svg(model_identifier: &str) -> Result<String, PictureError> {
    let scene = icon_scene(model_identifier)?;
    // drawn as large as a documentation drawing, then shrunk: the symbols stay in proportion
    let s = fit_scale(&scene, 450.0);
    Ok(svg::render(&Drawing { title: Vec::new(), scene: &scene, ghost: None, px_per_m: s, labels: false, icon: true }))
}

/// The icon `model.png` (FMI 2.0 section 2.3), [`ICON_PX`] square, rasterised from
/// [`icon_svg`].
pub fn icon_png(model_identifier: &str) -> Result<Vec<u8>, PictureError> {
    let svg = icon_svg(model_identifier)?;
    let tree = resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default(), &resvg::usvg::Resolvers::default()).map_err(|e| PictureError::Icon { model: model_identifier.to_string(), message: e.to_string() })?;
    let mut pixmap = resvg::tiny_skia::Pixmap::new(ICON_PX, ICON_PX).ok_or(PictureError::NoPixmap)?;
    let size = tree.size();
    let transform = resvg::tiny_skia::Transform::from_scale(ICON_PX as f32 / size.width(), ICON_PX as f32 / size.height());
    resvg::render(&tree, transform, &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| PictureError::Icon { model: model_identifier.to_string(), message: e.to_string() })
}

/// Write figures as `<dir>/<name>.svg`; returns the paths.
pub fn write_figures(dir: &std::path::Path, figures: &[Figure]) -> Result<Vec<std::path::PathBuf>, PictureError> {
    std::fs::create_dir_all(dir).map_err(|e| PictureError::Io { path: dir.to_path_buf(), message: e.to_string() })?;
    let mut paths = Vec::new();
    for f in figures {
        let path = dir.join(format!("{}.svg", f.name));
        std::fs::write(&path, &f.svg).map_err(|e| PictureError::Io { path: path.clone(), message: e.to_string() })?;
        paths.push(path);
    }
    Ok(paths)
}
