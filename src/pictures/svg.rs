//! A [`Scene`] as SVG: bodies (outline through their attachment points, centre of gravity
//! marked), springs as zig-zags and dampers as dashpots between their anchor points,
//! joints, supports, the names in two label columns with leader lines, a scale bar and the
//! axes. The user unit is the pixel; a point (x, z) [m] sits at (x·s, −z·s) with s the
//! root's `data-px-per-m`, so tests can read the model's coordinates back.
//!
//! Written by hand rather than through plotters: the elements carry the assembly's names and
//! indices as attributes (`data-body`, `data-spring`, …), which the tests check.

use super::scene::{ElementKind, Scene};
use nalgebra::Vector2;
use std::fmt::Write;

type P = Vector2<f64>;

/// Length of the symbol of a zero-length bushing [px].
const BUSHING_PX: f64 = 26.0;
/// Distance between parallel elements drawn side by side [px].
const LANE_PX: f64 = 12.0;
const FONT_PX: f64 = 10.0;
/// Width of a character of the label font, generous (DejaVu Sans averages ≈ 0.6 em).
const CHAR_PX: f64 = 6.4;
const LINE_PX: f64 = 12.5;
const FONT: &str = "DejaVu Sans, Arial, Helvetica, sans-serif";

/// One picture to render.
pub struct Drawing<'a> {
    /// Title lines, the first in bold.
    pub title: Vec<String>,
    pub scene: &'a Scene,
    /// The undeformed configuration, drawn in grey under `scene` (mode shapes).
    pub ghost: Option<&'a Scene>,
    pub px_per_m: f64,
    /// Names of bodies, elements, joints and supports in label columns.
    pub labels: bool,
    /// A square picture without any text (the FMU icon).
    pub icon: bool,
}

/// Bounding box in user units.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    min: P,
    max: P,
}

impl Bounds {
    fn empty() -> Bounds {
        Bounds { min: P::new(f64::INFINITY, f64::INFINITY), max: P::new(f64::NEG_INFINITY, f64::NEG_INFINITY) }
    }
    fn add(&mut self, p: P, pad: f64) {
        self.min = self.min.inf(&(p - P::new(pad, pad)));
        self.max = self.max.sup(&(p + P::new(pad, pad)));
    }
}

/// A label to place: its text, the point it names, and what it names (`data-for`).
struct Label {
    text: String,
    anchor: P,
    what: String,
}

/// The SVG markup being written, with the box it covers and the labels still to place.
struct Canvas {
    s: f64,
    body: String,
    bounds: Bounds,
    labels: Vec<Label>,
    ghost: bool,
}

pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

impl Canvas {
    fn px(&self, p: &P) -> P {
        P::new(p.x * self.s, -p.y * self.s)
    }
    fn line(&mut self, a: P, b: P, attrs: &str) {
        self.bounds.add(a, 2.0);
        self.bounds.add(b, 2.0);
        let _ = writeln!(self.body, "<line x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" {attrs}/>", a.x, a.y, b.x, b.y);
    }
    fn polyline(&mut self, points: &[P], attrs: &str) {
        let mut list = String::new();
        for p in points {
            self.bounds.add(*p, 2.0);
            let _ = write!(list, "{:.2},{:.2} ", p.x, p.y);
        }
        let _ = writeln!(self.body, "<polyline points=\"{}\" {attrs}/>", list.trim_end());
    }
    fn label(&mut self, text: &str, anchor: P, what: String) {
        if !self.ghost {
            self.labels.push(Label { text: text.to_string(), anchor, what });
        }
    }
}

/// Convex hull (monotone chain), counter-clockwise; fewer than three distinct points are
/// returned as they are.
fn hull(points: &[P]) -> Vec<P> {
    let mut pts: Vec<P> = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup_by(|a, b| (*a - *b).norm() < 0.5);
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: &P, a: &P, b: &P| (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    let mut lower: Vec<P> = Vec::new();
    for p in &pts {
        while lower.len() >= 2 && cross(&lower[lower.len() - 2], &lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(*p);
    }
    let mut upper: Vec<P> = Vec::new();
    for p in pts.iter().rev() {
        while upper.len() >= 2 && cross(&upper[upper.len() - 2], &upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(*p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

fn draw_bodies(c: &mut Canvas, scene: &Scene) {
    let (fill, stroke) = if c.ghost { ("#e4e4e4", "#b0b0b0") } else { ("#cfe3f5", "#3a6d99") };
    for b in &scene.bodies {
        let (i, cog) = (b.index, c.px(&b.cog_m));
        let _ = write!(c.body, "<g class=\"body{}\" data-body=\"{i}\" data-name=\"{}\">", if c.ghost { " ghost" } else { "" }, escape(&b.name));
        if b.point_mass {
            if scene.mass_blocks {
                let (w, h) = (30.0, 16.0);
                c.bounds.add(cog, 16.0);
                let _ = write!(c.body, "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{w}\" height=\"{h}\" rx=\"2\" fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"1.2\"/>", cog.x - w / 2.0, cog.y - h / 2.0);
            } else {
                c.bounds.add(cog, 6.0);
                let _ = write!(c.body, "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"5\" fill=\"{stroke}\" fill-opacity=\"0.55\" stroke=\"{stroke}\"/>", cog.x, cog.y);
            }
        } else {
            let outline: Vec<P> = b.outline_m.iter().map(|p| c.px(p)).collect();
            let h = hull(&outline);
            if h.len() >= 3 {
                let pts: Vec<P> = h.iter().chain(h.first()).copied().collect();
                c.polyline(&pts, &format!("fill=\"{fill}\" fill-opacity=\"0.8\" stroke=\"{stroke}\" stroke-width=\"1.2\" stroke-linejoin=\"round\""));
            } else {
                let a = *h.first().unwrap_or(&cog);
                let z = *h.last().unwrap_or(&cog);
                let z = if (z - a).norm() < 1.0 { a + P::new(0.0, 0.01) } else { z };
                c.line(a, z, &format!("stroke=\"{fill}\" stroke-width=\"9\" stroke-linecap=\"round\""));
                c.line(a, z, &format!("stroke=\"{stroke}\" stroke-width=\"1\" stroke-linecap=\"round\""));
            }
        }
        if !c.ghost {
            c.bounds.add(cog, 5.0);
            let _ = write!(c.body, "<circle class=\"cog\" data-body=\"{i}\" cx=\"{:.3}\" cy=\"{:.3}\" r=\"3.2\" fill=\"#fff\" stroke=\"#000\" stroke-width=\"0.9\"/>\
<path d=\"M{:.2},{:.2}h6.4M{:.2},{:.2}v6.4\" stroke=\"#000\" stroke-width=\"0.7\"/>", cog.x, cog.y, cog.x - 3.2, cog.y, cog.x, cog.y - 3.2);
        }
        c.body.push_str("</g>\n");
        c.label(&b.name, cog, format!("body:{i}"));
    }
}

/// Distance of point p from segment a–b.
fn distance_to_segment(p: &P, a: &P, b: &P) -> f64 {
    let ab = b - a;
    let t = if ab.norm_squared() > 0.0 { ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0) } else { 0.0 };
    (p - (a + ab * t)).norm()
}

/// Ends of an element's symbol before any side-by-side shift: a zero-length bushing gets a
/// symbol along its axis, from the support surface when one end is on a support.
fn symbol_ends(c: &Canvas, e: &super::scene::Element) -> (P, P) {
    let (pa, pb) = (c.px(&e.a_m), c.px(&e.b_m));
    if (pb - pa).norm() >= 4.0 {
        return (pa, pb);
    }
    let dir = P::new(e.axis.x, -e.axis.y).normalize();
    match e.support_end {
        Some(0) => (pa - dir * BUSHING_PX, pa),
        Some(_) => (pa, pa + dir * BUSHING_PX),
        None => (pa - dir * (BUSHING_PX / 2.0), pa + dir * (BUSHING_PX / 2.0)),
    }
}

/// Where each element is drawn: the symbol's ends, shifted sideways in lanes of
/// [`LANE_PX`] when it would lie on an element already placed or across another body's
/// centre of gravity (parallel spring and damper, chains spanning several masses).
fn place_elements(c: &Canvas, scene: &Scene) -> Vec<(P, P, P)> {
    let mut placed: Vec<(P, P)> = Vec::new();
    let mut result = Vec::new();
    let cogs: Vec<P> = scene.bodies.iter().map(|b| c.px(&b.cog_m)).collect();
    for e in &scene.elements {
        let (a, b) = symbol_ends(c, e);
        let along = if (b - a).norm() > 0.0 { (b - a).normalize() } else { P::new(0.0, -1.0) };
        let normal = P::new(-along.y, along.x);
        let ends = [c.px(&e.a_m), c.px(&e.b_m)];
        let mut shift = P::zeros();
        for lane in 0..12usize {
            let k = lane.div_ceil(2) as f64 * if lane % 2 == 1 { 1.0 } else { -1.0 };
            shift = normal * (k * LANE_PX);
            let (sa, sb) = (a + shift, b + shift);
            let samples: Vec<P> = [0.2, 0.35, 0.5, 0.65, 0.8].iter().map(|t| sa + (sb - sa) * *t).collect();
            let on_element = samples.iter().any(|p| placed.iter().any(|(qa, qb)| distance_to_segment(p, qa, qb) < 5.0));
            let on_body = cogs.iter().any(|g| ends.iter().all(|end| (g - end).norm() > 1.0) && samples.iter().any(|p| (p - g).norm() < 7.0));
            if !on_element && !on_body {
                break;
            }
        }
        placed.push((a + shift, b + shift));
        result.push((a + shift, b + shift, shift));
    }
    result
}

fn zigzag(a: P, b: P) -> Vec<P> {
    let d = b - a;
    let n = P::new(-d.y, d.x).normalize() * 4.0;
    let mut pts = vec![a, a + d * 0.2];
    let peaks = 8;
    for i in 0..peaks {
        let t = 0.2 + 0.6 * (i as f64 + 0.5) / peaks as f64;
        pts.push(a + d * t + if i % 2 == 0 { n } else { -n });
    }
    pts.push(a + d * 0.8);
    pts.push(b);
    pts
}

/// Dashpot: a cup on the `a` side, a piston plate and rod to `b`.
fn dashpot(c: &mut Canvas, a: P, b: P, attrs: &str) {
    let d = b - a;
    let n = P::new(-d.y, d.x).normalize() * 4.5;
    let (m1, m2, mp) = (a + d * 0.3, a + d * 0.65, a + d * 0.55);
    c.polyline(&[a, m1], attrs);
    c.polyline(&[m2 + n, m1 + n, m1 - n, m2 - n], attrs);
    c.polyline(&[mp + n * 0.7, mp - n * 0.7], attrs);
    c.polyline(&[mp, b], attrs);
}

/// A support surface at `p`, facing along `dir` (towards the body), hatched behind.
fn ground(c: &mut Canvas, p: P, dir: P) {
    let t = P::new(-dir.y, dir.x) * 11.0;
    let attrs = "stroke=\"#555\" stroke-width=\"1.4\"";
    c.line(p - t, p + t, attrs);
    for i in 0..5 {
        let q = p - t + t * (0.45 * i as f64);
        c.line(q, q - dir * 5.0 - t * 0.35, "stroke=\"#777\" stroke-width=\"0.8\"");
    }
}

fn draw_elements(c: &mut Canvas, scene: &Scene) {
    let placement = place_elements(c, scene);
    for (e, (a, b, shift)) in scene.elements.iter().zip(placement) {
        let (kind, color) = match e.kind {
            ElementKind::Spring => ("spring", if c.ghost { "#bbb" } else { "#222" }),
            ElementKind::Damper => ("damper", if c.ghost { "#ccc" } else { "#8a4b08" }),
        };
        let attrs = format!("fill=\"none\" stroke=\"{color}\" stroke-width=\"1\" stroke-linejoin=\"round\"");
        let _ = write!(c.body, "<g class=\"{kind}{}\" data-{kind}=\"{}\" data-name=\"{}\">", if c.ghost { " ghost" } else { "" }, e.index, escape(&e.name));
        if shift.norm() > 0.0 {
            let lead = format!("stroke=\"{color}\" stroke-width=\"0.6\"");
            c.line(a - shift, a, &lead);
            c.line(b - shift, b, &lead);
        }
        match e.kind {
            ElementKind::Spring => c.polyline(&zigzag(a, b), &attrs),
            ElementKind::Damper => dashpot(c, a, b, &attrs),
        }
        if let Some(end) = e.support_end {
            let (surface, other) = if end == 0 { (a, b) } else { (b, a) };
            let dir = if (other - surface).norm() > 0.0 { (other - surface).normalize() } else { P::new(0.0, -1.0) };
            ground(c, surface, dir);
        }
        c.body.push_str("</g>\n");
        let label = format!("{} ({})", e.name, kind);
        c.label(&label, (a + b) / 2.0, format!("{kind}:{}", e.index));
        if let (Some(end), Some(name)) = (e.support_end, &e.support) {
            c.label(name, if end == 0 { a } else { b }, format!("support:{name}"));
        }
    }
}

fn draw_joints(c: &mut Canvas, scene: &Scene) {
    for (i, j) in scene.joints.iter().enumerate() {
        let p = c.px(&j.point_m);
        c.bounds.add(p, 6.0);
        if j.slider {
            // guides of the lumped chains: a short rail, no label (every mass has one)
            let _ = writeln!(c.body, "<g class=\"joint slider\" data-joint=\"{i}\"><path d=\"M{:.2},{:.2}v12M{:.2},{:.2}v12\" stroke=\"#aaa\" stroke-width=\"0.8\"/></g>", p.x - 17.0, p.y - 6.0, p.x + 17.0, p.y - 6.0);
            continue;
        }
        let stroke = if c.ghost { "#aaa" } else { "#000" };
        let _ = write!(c.body, "<g class=\"joint\" data-joint=\"{i}\" data-name=\"{}\">", escape(&j.name));
        if j.locks_rotation {
            let _ = write!(c.body, "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"6\" height=\"6\" fill=\"{stroke}\"/>", p.x - 3.0, p.y - 3.0);
        } else {
            let _ = write!(c.body, "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"3.5\" fill=\"#fff\" stroke=\"{stroke}\" stroke-width=\"1.1\"/>", p.x, p.y);
        }
        if j.support.is_some() {
            // pin on a support: a triangle standing on the support surface
            let (l, r, base) = (p + P::new(-7.0, 12.0), p + P::new(7.0, 12.0), p + P::new(0.0, 12.0));
            c.polyline(&[p + P::new(0.0, 3.5), l, r, p + P::new(0.0, 3.5)], &format!("fill=\"none\" stroke=\"{stroke}\" stroke-width=\"1\""));
            ground(c, base, P::new(0.0, -1.0));
        }
        c.body.push_str("</g>\n");
        c.label(&format!("{} (joint)", j.name), p, format!("joint:{i}"));
        if let Some(name) = &j.support {
            c.label(name, p + P::new(0.0, 12.0), format!("support:{name}"));
        }
    }
}

/// Place the labels in a column left and right of the drawing, at least a line apart, each
/// with a leader line to what it names. Labels of the same text at the same point merge.
fn draw_labels(c: &mut Canvas) {
    let mut labels: Vec<Label> = Vec::new();
    for l in std::mem::take(&mut c.labels) {
        if !labels.iter().any(|k| k.text == l.text && (k.anchor - l.anchor).norm() < 30.0) {
            labels.push(l);
        }
    }
    let drawing = c.bounds;
    // split at the median of the named points: columns of equal length
    let mut xs: Vec<f64> = labels.iter().map(|l| l.anchor.x).collect();
    xs.sort_by(f64::total_cmp);
    let centre = xs.get(xs.len() / 2).copied().unwrap_or(0.0) - 1e-9;
    for left in [true, false] {
        let mut column: Vec<&Label> = labels.iter().filter(|l| (l.anchor.x < centre) == left).collect();
        column.sort_by(|a, b| a.anchor.y.total_cmp(&b.anchor.y));
        let mut ys: Vec<f64> = column.iter().map(|l| l.anchor.y + FONT_PX * 0.35).collect();
        for i in 1..ys.len() {
            ys[i] = ys[i].max(ys[i - 1] + LINE_PX);
        }
        // keep the column centred on what it names
        if let (Some(first), Some(last)) = (ys.first().copied(), ys.last().copied()) {
            let wanted = (column[0].anchor.y + column[column.len() - 1].anchor.y) / 2.0;
            let offset = (wanted - (first + last) / 2.0).min(0.0).max(drawing.min.y - first);
            ys.iter_mut().for_each(|y| *y += offset);
        }
        let x = if left { drawing.min.x - 16.0 } else { drawing.max.x + 16.0 };
        for (l, y) in column.iter().zip(ys) {
            let width = l.text.chars().count() as f64 * CHAR_PX;
            let (anchor, x_end) = if left { ("end", x - width) } else { ("start", x + width) };
            c.bounds.add(P::new(x_end, y - FONT_PX), 3.0);
            c.bounds.add(P::new(x_end, y + 3.0), 3.0);
            let lead = P::new(if left { x + 3.0 } else { x - 3.0 }, y - FONT_PX * 0.35);
            let _ = writeln!(
                c.body,
                "<polyline class=\"leader\" points=\"{:.2},{:.2} {:.2},{:.2}\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"0.5\"/>\
<text class=\"label\" data-for=\"{}\" x=\"{x:.2}\" y=\"{y:.2}\" text-anchor=\"{anchor}\">{}</text>",
                l.anchor.x, l.anchor.y, lead.x, lead.y, escape(&l.what), escape(&l.text)
            );
        }
    }
}

/// A round scale-bar length [m] of about 100 px.
fn scale_bar_m(px_per_m: f64) -> f64 {
    [0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0].into_iter().find(|l| l * px_per_m >= 70.0).unwrap_or(5.0)
}

/// Scale bar and the x (forward), z (up) axes under the drawing.
fn draw_scale_and_axes(c: &mut Canvas) {
    let length_m = scale_bar_m(c.s);
    // below the drawing and its labels, with room for the z arrow
    let y = c.bounds.max.y + 40.0;
    let x0 = c.bounds.min.x + 4.0;
    let bar = length_m * c.s;
    let _ = writeln!(
        c.body,
        "<g class=\"scale-bar\" data-length-m=\"{length_m}\"><path d=\"M{x0:.2},{:.2}v6h{bar:.2}v-6\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.2\"/>\
<text class=\"label\" data-for=\"scale\" x=\"{:.2}\" y=\"{:.2}\" text-anchor=\"middle\">{} m</text></g>",
        y - 3.0, x0 + bar / 2.0, y + 16.0, length_m
    );
    let ax = x0 + bar + 40.0;
    let _ = writeln!(
        c.body,
        "<g class=\"axes\"><path d=\"M{ax:.2},{y:.2}h30M{:.2},{:.2}l-6,-3v6zM{ax:.2},{y:.2}v-30M{ax:.2},{:.2}l-3,6h6z\" stroke=\"#000\" stroke-width=\"1\" fill=\"#000\"/>\
<text class=\"label\" data-for=\"axis:x\" x=\"{:.2}\" y=\"{:.2}\">x forward</text><text class=\"label\" data-for=\"axis:z\" x=\"{:.2}\" y=\"{:.2}\">z up</text></g>",
        ax + 30.0, y, y - 30.0, ax + 34.0, y + 4.0, ax + 5.0, y - 26.0
    );
    c.bounds.add(P::new(x0, y + 20.0), 2.0);
    c.bounds.add(P::new(ax + 34.0 + 9.0 * CHAR_PX, y - 36.0), 2.0);
}

fn draw_scene(c: &mut Canvas, scene: &Scene) {
    draw_bodies(c, scene);
    draw_elements(c, scene);
    draw_joints(c, scene);
}

/// The SVG document of a drawing.
pub fn render(d: &Drawing) -> String {
    let mut c = Canvas { s: d.px_per_m, body: String::new(), bounds: Bounds::empty(), labels: Vec::new(), ghost: true };
    if let Some(ghost) = d.ghost {
        draw_scene(&mut c, ghost);
    }
    c.ghost = false;
    draw_scene(&mut c, d.scene);
    if d.icon {
        return icon_document(&c);
    }
    if d.labels {
        draw_labels(&mut c);
    } else {
        c.labels.clear();
    }
    draw_scale_and_axes(&mut c);
    let mut title = String::new();
    let top = c.bounds.min.y - 8.0 - LINE_PX * d.title.len() as f64;
    for (i, line) in d.title.iter().enumerate() {
        let y = top + LINE_PX * (i as f64 + 1.0);
        let weight = if i == 0 { " font-weight=\"bold\"" } else { "" };
        let _ = writeln!(title, "<text class=\"title\" x=\"{:.2}\" y=\"{y:.2}\"{weight}>{}</text>", c.bounds.min.x, escape(line));
        c.bounds.add(P::new(c.bounds.min.x + line.chars().count() as f64 * CHAR_PX * 1.05, y - FONT_PX), 0.0);
    }
    let b = c.bounds;
    let (x, y, w, h) = (b.min.x - 8.0, b.min.y - 8.0, b.max.x - b.min.x + 16.0, b.max.y - b.min.y + 16.0);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"model-drawing\" viewBox=\"{x:.1} {y:.1} {w:.1} {h:.1}\" width=\"{w:.0}\" height=\"{h:.0}\" data-px-per-m=\"{}\" font-family=\"{FONT}\" font-size=\"{FONT_PX}\">\n\
<rect class=\"background\" x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"#fff\"/>\n{title}{}</svg>\n",
        d.px_per_m, c.body
    )
}

/// The icon: the drawing alone, centred in a square with a white background.
fn icon_document(c: &Canvas) -> String {
    let b = c.bounds;
    let side = (b.max.x - b.min.x).max(b.max.y - b.min.y) * 1.08;
    let centre = (b.min + b.max) / 2.0;
    let (x, y) = (centre.x - side / 2.0, centre.y - side / 2.0);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{x:.1} {y:.1} {side:.1} {side:.1}\" width=\"256\" height=\"256\">\n\
<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{side:.1}\" height=\"{side:.1}\" fill=\"#fff\"/>\n{}</svg>\n",
        c.body
    )
}
