//! What a drawing shows, in metres of the sagittal plane (x forward, z up): bodies, springs,
//! dampers, joints and supports with the assembly's own names. Built from a multibody
//! [`Assembly`] (the one the FMU runs) or, for the models not built on it, from their own
//! geometry; [`super::svg`] turns it into a picture.

use crate::mechanics::multibody::{Anchor, Assembly};
use nalgebra::{DVector, Vector2};

/// A rigid body (outline through its attachment points) or a point mass.
#[derive(Debug, Clone)]
pub struct BodyShape {
    /// Index in the assembly's bodies.
    pub index: usize,
    pub name: String,
    pub cog_m: Vector2<f64>,
    /// The points where joints, springs and dampers attach (with the centre of gravity).
    pub outline_m: Vec<Vector2<f64>>,
    pub point_mass: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    Spring,
    Damper,
}

/// A spring or damper between two attachment points; `support_end` says which end (0 = a,
/// 1 = b) sits on a support, so a zero-length bushing is drawn from the support surface.
#[derive(Debug, Clone)]
pub struct Element {
    pub name: String,
    pub kind: ElementKind,
    /// Index in the assembly's springs or dampers.
    pub index: usize,
    pub a_m: Vector2<f64>,
    pub b_m: Vector2<f64>,
    /// Axial direction (unit) of the bushing.
    pub axis: Vector2<f64>,
    pub support_end: Option<usize>,
    /// The support's name when an end sits on one.
    pub support: Option<String>,
}

/// A rigid joint: a pin, a locked (welded) joint or a slider.
#[derive(Debug, Clone)]
pub struct JointMark {
    pub name: String,
    pub point_m: Vector2<f64>,
    pub locks_rotation: bool,
    /// Locks one direction only and ties a body to a support (a slider on a guide).
    pub slider: bool,
    /// The support's name when the joint ties a body to a support.
    pub support: Option<String>,
}

/// Everything one picture shows.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    pub bodies: Vec<BodyShape>,
    pub elements: Vec<Element>,
    pub joints: Vec<JointMark>,
    /// Point masses drawn as blocks (lumped chains) rather than dots (anatomical models).
    pub mass_blocks: bool,
}

/// Names of the two supports of an assembly (seat pan, floor).
#[derive(Debug, Clone, Copy)]
pub struct SupportNames {
    pub seat: &'static str,
    pub floor: &'static str,
}

fn support_name(anchor: Anchor, names: SupportNames) -> Option<String> {
    match anchor {
        Anchor::Seat => Some(names.seat.to_string()),
        Anchor::Floor => Some(names.floor.to_string()),
        Anchor::Body(_) => None,
    }
}

impl Scene {
    /// The scene of an assembly in its reference configuration.
    pub fn from_assembly(assembly: &Assembly, names: SupportNames) -> Scene {
        let mut bodies: Vec<BodyShape> = assembly
            .bodies
            .iter()
            .enumerate()
            .map(|(index, b)| BodyShape { index, name: b.name.clone(), cog_m: b.cog_m, outline_m: vec![b.cog_m], point_mass: b.inertia_kg_m2.is_none() })
            .collect();
        let mut attach = |anchor: Anchor, p: Vector2<f64>| {
            if let Anchor::Body(i) = anchor {
                bodies[i].outline_m.push(p);
            }
        };
        let mut elements = Vec::new();
        let springs = assembly.springs.iter().map(|s| (ElementKind::Spring, &s.geometry)).enumerate();
        let dampers = assembly.dampers.iter().map(|d| (ElementKind::Damper, &d.geometry)).enumerate();
        for (index, (kind, g)) in springs.chain(dampers) {
            attach(g.a, g.point_a_m);
            attach(g.b, g.point_b_m);
            elements.push(element(&g.name, kind, index, (g.a, g.point_a_m), (g.b, g.point_b_m), g.axis, names));
        }
        let mut joints = Vec::new();
        for j in &assembly.joints {
            attach(j.a, j.point_m);
            attach(j.b, j.point_m);
            let support = support_name(j.a, names).or_else(|| support_name(j.b, names));
            joints.push(JointMark { name: j.name.clone(), point_m: j.point_m, locks_rotation: j.lock_rotation, slider: j.locked_directions.len() == 1 && support.is_some(), support });
        }
        let mass_blocks = assembly.bodies.iter().all(|b| b.inertia_kg_m2.is_none());
        Scene { bodies, elements, joints, mass_blocks }
    }
}

impl Scene {
    /// The part of the scene inside a window [m]: bodies whose centre of gravity lies in
    /// it (with their attachment points in it), elements and joints wholly in it. For a
    /// detail at a larger scale (the lumbar spine).
    pub fn within(&self, min_m: Vector2<f64>, max_m: Vector2<f64>) -> Scene {
        let inside = |p: &Vector2<f64>| p.x >= min_m.x && p.y >= min_m.y && p.x <= max_m.x && p.y <= max_m.y;
        let bodies = self
            .bodies
            .iter()
            .filter(|b| inside(&b.cog_m))
            .map(|b| BodyShape { outline_m: b.outline_m.iter().copied().filter(|p| inside(p)).collect(), ..b.clone() })
            .collect();
        let elements = self.elements.iter().filter(|e| inside(&e.a_m) && inside(&e.b_m)).cloned().collect();
        let joints = self.joints.iter().filter(|j| inside(&j.point_m)).cloned().collect();
        Scene { bodies, elements, joints, mass_blocks: self.mass_blocks }
    }
}

fn element(name: &str, kind: ElementKind, index: usize, a: (Anchor, Vector2<f64>), b: (Anchor, Vector2<f64>), axis: Vector2<f64>, names: SupportNames) -> Element {
    let (support_end, support) = match (support_name(a.0, names), support_name(b.0, names)) {
        (Some(s), _) => (Some(0), Some(s)),
        (None, Some(s)) => (Some(1), Some(s)),
        _ => (None, None),
    };
    Element { name: name.to_string(), kind, index, a_m: a.1, b_m: b.1, axis, support_end, support }
}

/// Displacement of a point attached to `anchor` under full coordinates `q` (supports at
/// rest): (x + θ r_z, z − θ r_x) for a rigid body, as the assembly's linearisation.
fn point_motion(assembly: &Assembly, offsets: &[usize], q: &DVector<f64>, anchor: Anchor, p: &Vector2<f64>) -> Vector2<f64> {
    match anchor {
        Anchor::Body(i) => {
            let o = offsets[i];
            let mut d = Vector2::new(q[o], q[o + 1]);
            if assembly.bodies[i].inertia_kg_m2.is_some() {
                let r = p - assembly.bodies[i].cog_m;
                d += Vector2::new(q[o + 2] * r.y, -q[o + 2] * r.x);
            }
            d
        }
        Anchor::Seat | Anchor::Floor => Vector2::zeros(),
    }
}

/// The assembly moved by `factor`·`q` (q: full coordinates of a mode shape, supports at rest),
/// every attachment point with its body: the deformed configuration of a mode plot.
pub fn displaced(assembly: &Assembly, offsets: &[usize], q: &DVector<f64>, factor: f64) -> Assembly {
    let mut moved = assembly.clone();
    let motion = |anchor: Anchor, p: &Vector2<f64>| point_motion(assembly, offsets, q, anchor, p) * factor;
    for (i, b) in moved.bodies.iter_mut().enumerate() {
        b.cog_m += motion(Anchor::Body(i), &assembly.bodies[i].cog_m);
    }
    for g in moved.bushings_mut() {
        g.point_a_m += motion(g.a, &g.point_a_m.clone());
        g.point_b_m += motion(g.b, &g.point_b_m.clone());
    }
    for j in &mut moved.joints {
        let anchor = if matches!(j.b, Anchor::Body(_)) { j.b } else { j.a };
        j.point_m += motion(anchor, &j.point_m.clone());
    }
    moved
}

/// Largest displacement of any attachment point under `q` [per unit of q].
pub fn largest_point_motion(assembly: &Assembly, offsets: &[usize], q: &DVector<f64>) -> f64 {
    let mut largest: f64 = 0.0;
    let mut see = |anchor: Anchor, p: &Vector2<f64>| largest = largest.max(point_motion(assembly, offsets, q, anchor, p).norm());
    for (i, b) in assembly.bodies.iter().enumerate() {
        see(Anchor::Body(i), &b.cog_m);
    }
    for s in &assembly.springs {
        see(s.geometry.a, &s.geometry.point_a_m);
        see(s.geometry.b, &s.geometry.point_b_m);
    }
    largest
}

/// Lumped chains put several masses at one point (the papers give heights only): each
/// further mass at the same place is drawn beside the first, `spacing_m` apart, with its
/// attachment points. Only the drawing moves; the model is unchanged.
pub fn spread_coincident_masses(assembly: &Assembly, spacing_m: f64) -> Assembly {
    let mut moved = assembly.clone();
    let mut shift = vec![Vector2::zeros(); assembly.bodies.len()];
    for i in 0..assembly.bodies.len() {
        let same = (0..i).filter(|&k| (assembly.bodies[k].cog_m - assembly.bodies[i].cog_m).norm() < 1e-3).count();
        if same > 0 {
            // alternate sides: +1, −1, +2, −2, …
            let step = same.div_ceil(2) as f64 * if same % 2 == 1 { 1.0 } else { -1.0 };
            shift[i] = Vector2::new(step * spacing_m, 0.0);
        }
    }
    let moved_point = |anchor: Anchor, p: Vector2<f64>| match anchor {
        Anchor::Body(i) => p + shift[i],
        _ => p,
    };
    for (i, b) in moved.bodies.iter_mut().enumerate() {
        b.cog_m += shift[i];
    }
    for g in moved.bushings_mut() {
        g.point_a_m = moved_point(g.a, g.point_a_m);
        g.point_b_m = moved_point(g.b, g.point_b_m);
    }
    for j in &mut moved.joints {
        let anchor = if matches!(j.b, Anchor::Body(_)) { j.b } else { j.a };
        j.point_m = moved_point(anchor, j.point_m);
    }
    moved
}
