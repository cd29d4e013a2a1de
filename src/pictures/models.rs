//! The scenes of the six models, built from the same assemblies and parameters the FMUs run,
//! and their undamped mode shapes.

use super::error::PictureError;
use super::scene::{displaced, largest_point_motion, spread_coincident_masses, BodyShape, Element, ElementKind, Scene, SupportNames};
use crate::mechanics::multibody::{Assembly, ReducedSystem};
use crate::models::seated_human::{assembly, geometry::ReconstructedGeometry, SeatedHuman, SeatedHumanParameters};
use crate::numerics::modal::undamped_modes;
use nalgebra::{DMatrix, DVector, Vector2};

pub const SEATED_HUMAN_SUPPORTS: SupportNames = SupportNames { seat: "seat", floor: "footrest" };
/// Lumped masses at one point are drawn this far apart [m].
const SPREAD_M: f64 = 0.16;

/// A model's assembly with the names of its supports, as drawn.
pub struct DrawnAssembly {
    pub assembly: Assembly,
    pub supports: SupportNames,
}

impl DrawnAssembly {
    pub fn scene(&self) -> Scene {
        Scene::from_assembly(&self.assembly, self.supports)
    }
}

/// SeatedHuman's assembly for one subject, exactly as the FMU builds it (default
/// reconstructed geometry); rejects invalid parameters as the model does.
pub fn seated_human(parameters: &SeatedHumanParameters) -> Result<DrawnAssembly, PictureError> {
    parameters.validate()?;
    let (assembly, _) = assembly::build(parameters, &ReconstructedGeometry::default());
    Ok(DrawnAssembly { assembly, supports: SEATED_HUMAN_SUPPORTS })
}

pub fn semi_supine() -> Result<DrawnAssembly, PictureError> {
    let human = crate::models::semi_supine::SemiSupineHuman::new(&Default::default())?;
    Ok(DrawnAssembly { assembly: human.model.assembly, supports: SupportNames { seat: "support surface", floor: "floor" } })
}

pub fn standing() -> DrawnAssembly {
    let a = crate::models::standing::assembly(&Default::default());
    DrawnAssembly { assembly: spread_coincident_masses(&a, SPREAD_M), supports: SupportNames { seat: "seat", floor: "ground" } }
}

pub fn suspended_driver() -> DrawnAssembly {
    let a = crate::models::suspended_driver::assembly(&Default::default());
    DrawnAssembly { assembly: spread_coincident_masses(&a, SPREAD_M), supports: SupportNames { seat: "seat", floor: "cab floor" } }
}

fn rigid(name: &str, cog: Vector2<f64>, outline: Vec<Vector2<f64>>) -> BodyShape {
    BodyShape { index: 0, name: name.to_string(), cog_m: cog, outline_m: outline, point_mass: false }
}

fn rigid_at(index: usize, name: &str, cog: Vector2<f64>, outline: Vec<Vector2<f64>>) -> BodyShape {
    BodyShape { index, ..rigid(name, cog, outline) }
}

fn pair(name: &str, index: usize, a: Vector2<f64>, b: Vector2<f64>, support: Option<&str>) -> [Element; 2] {
    let axis = if (b - a).norm() > 0.0 { (b - a).normalize() } else { Vector2::new(0.0, 1.0) };
    let make = |kind| Element {
        name: name.to_string(),
        kind,
        index,
        a_m: a,
        b_m: b,
        axis,
        support_end: support.map(|_| 0),
        support: support.map(str::to_string),
    };
    [make(ElementKind::Spring), make(ElementKind::Damper)]
}

/// SagittalSpine (not a multibody assembly): each body a line through its centre of mass
/// between its disc interfaces, one all-DOF compliance (spring and damper) per joint from
/// the upper interface of the body below to the lower interface of the body above, and the
/// cushion under the pelvis.
pub fn sagittal_spine() -> Result<Scene, PictureError> {
    use crate::models::sagittal_spine::parameters::{BODIES, BODY_NAMES, JOINT_NAMES};
    let spine = crate::models::sagittal_spine::SagittalSpine::new(Default::default())?;
    let interfaces: Vec<(Vector2<f64>, Vector2<f64>, Vector2<f64>)> = (0..BODIES)
        .map(|b| {
            let cog = Vector2::new(spine.rest_x_m[b], spine.rest_z_m[b]);
            let t = Vector2::new(spine.rest_theta_rad[b].cos(), spine.rest_theta_rad[b].sin());
            let body = &spine.p.bodies[b];
            (cog - t * body.half_thickness_below_m, cog, cog + t * body.half_thickness_above_m)
        })
        .collect();
    let bodies = (0..BODIES).map(|b| rigid_at(b, BODY_NAMES[b], interfaces[b].1, vec![interfaces[b].0, interfaces[b].1, interfaces[b].2])).collect();
    let mut elements: Vec<Element> = Vec::new();
    for (j, name) in JOINT_NAMES.iter().enumerate() {
        elements.extend(pair(&format!("{name} compliance"), j, interfaces[j].2, interfaces[j + 1].0, None));
    }
    let seat = interfaces[0].0;
    elements.extend(pair("cushion", JOINT_NAMES.len(), seat, seat, Some("seat")));
    Ok(Scene { bodies, elements, joints: Vec::new(), mass_blocks: false })
}

/// SeatVehicle: half-car, cab on mounts, suspension seat. The model has x positions (axles,
/// cab) but no heights: the heights here are schematic.
pub fn seat_vehicle() -> Scene {
    let p = crate::models::seat_vehicle::SeatVehicleParameters::default();
    let (z_wheel, z_chassis) = (0.45, 0.95);
    let (z_cab, z_seat) = (z_chassis + 0.4, z_chassis + 0.4 + p.cab_floor_height * 0.45);
    let (front, rear, cab) = (p.front_axle_distance, -p.rear_axle_distance, p.cab_position);
    let v = |x: f64, z: f64| Vector2::new(x, z);
    let mut bodies = vec![
        rigid("chassis", v(0.0, z_chassis), vec![v(rear, z_chassis), v(front, z_chassis), v(cab, z_chassis)]),
        BodyShape { index: 0, name: "front wheel".into(), cog_m: v(front, z_wheel), outline_m: vec![], point_mass: true },
        BodyShape { index: 0, name: "rear wheel".into(), cog_m: v(rear, z_wheel), outline_m: vec![], point_mass: true },
        rigid("cab", v(cab, z_cab), vec![v(cab - 0.45, z_cab), v(cab + 0.45, z_cab)]),
        BodyShape { index: 0, name: "seat".into(), cog_m: v(cab, z_seat), outline_m: vec![], point_mass: true },
    ];
    bodies.iter_mut().enumerate().for_each(|(i, b)| b.index = i);
    let mut elements = Vec::new();
    for (i, (name, a, b, support)) in [
        ("front tyre", v(front, 0.0), v(front, z_wheel), Some("road")),
        ("rear tyre", v(rear, 0.0), v(rear, z_wheel), Some("road")),
        ("front suspension", v(front, z_wheel), v(front, z_chassis), None),
        ("rear suspension", v(rear, z_wheel), v(rear, z_chassis), None),
        ("cab mount", v(cab, z_chassis), v(cab, z_cab), None),
        ("seat suspension (end stops)", v(cab, z_cab), v(cab, z_seat), None),
    ]
    .into_iter()
    .enumerate()
    {
        elements.extend(pair(name, i, a, b, support));
    }
    Scene { bodies, elements, joints: Vec::new(), mass_blocks: false }
}

/// One undamped mode as drawn: frequency, damping ratio, character and the shape in the
/// assembly's full coordinates (supports at rest).
pub struct ModeShape {
    pub index: usize,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    pub character: String,
    pub full_shape: DVector<f64>,
}

/// Undamped modes of an assembly's reduced system: (ω [rad/s], reduced shape, full shape).
fn assembly_modes(reduced: &ReducedSystem) -> Result<Vec<(f64, DVector<f64>, DVector<f64>)>, PictureError> {
    let modes = undamped_modes(&reduced.kinematics.mass, &reduced.stiffness)?;
    Ok((0..modes.len()).map(|i| (modes.angular_frequencies_rad_s[i], modes.shape(i), &reduced.kinematics.basis * modes.shape(i))).collect())
}

/// The body holding the largest share of a mode's kinetic energy, as "mostly head (82 %)".
fn energy_character(assembly: &Assembly, reduced: &ReducedSystem, full: &DVector<f64>) -> String {
    let energy = |i: usize| {
        let o = reduced.kinematics.coordinate_offsets[i];
        let n = if assembly.bodies[i].inertia_kg_m2.is_some() { 3 } else { 2 };
        (o..o + n).map(|k| reduced.kinematics.full_mass[(k, k)] * full[k] * full[k]).sum::<f64>()
    };
    let total: f64 = (0..assembly.bodies.len()).map(energy).sum();
    let (best, e) = (0..assembly.bodies.len()).map(|i| (i, energy(i))).max_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or((0, 0.0));
    format!("kinetic energy mostly in {} ({:.0} %)", assembly.bodies[best].name, 100.0 * e / total.max(f64::MIN_POSITIVE))
}

/// SeatedHuman's first `count` modes with the model's own damping ratios and Table 3
/// classification; the shapes are recomputed from the same assembly, and their frequencies
/// must equal the model's.
pub fn seated_human_modes(parameters: &SeatedHumanParameters, count: usize) -> Result<Vec<ModeShape>, PictureError> {
    let model = SeatedHuman::new(parameters)?;
    let drawn = seated_human(parameters)?;
    let reduced = drawn.assembly.reduce()?;
    let shapes = assembly_modes(&reduced)?;
    let mut result = Vec::new();
    for (mode, (omega, _, full)) in model.linear.modes.iter().zip(shapes).take(count) {
        let f = omega / (2.0 * std::f64::consts::PI);
        if (f - mode.frequency_hz).abs() > 1e-6 * mode.frequency_hz {
            return Err(PictureError::ModeFrequency { index: mode.index, shape_hz: f, model_hz: mode.frequency_hz });
        }
        result.push(ModeShape { index: mode.index, frequency_hz: mode.frequency_hz, damping_ratio: mode.damping_ratio, character: mode.description.clone(), full_shape: full });
    }
    Ok(result)
}

/// Modes of a model with discrete dampers: the damping ratio of each undamped mode from the
/// diagonal of ΦᵀCΦ (ζ = φᵀCφ / 2ω, mass-normalised φ; the off-diagonal coupling is not shown).
pub fn lumped_modes(drawn: &DrawnAssembly, damping: &DMatrix<f64>, below_hz: f64, count: usize) -> Result<Vec<ModeShape>, PictureError> {
    let reduced = drawn.assembly.reduce()?;
    let mut result = Vec::new();
    for (i, (omega, shape, full)) in assembly_modes(&reduced)?.into_iter().enumerate() {
        let frequency_hz = omega / (2.0 * std::f64::consts::PI);
        if frequency_hz > below_hz || result.len() == count {
            break;
        }
        let zeta = shape.dot(&(damping * &shape)) / (2.0 * omega);
        let character = energy_character(&drawn.assembly, &reduced, &full);
        result.push(ModeShape { index: i + 1, frequency_hz, damping_ratio: zeta, character, full_shape: full });
    }
    Ok(result)
}

/// The undeformed and the deformed scene of a mode, the largest point motion `amplitude_m`.
pub fn mode_scenes(drawn: &DrawnAssembly, mode: &ModeShape, amplitude_m: f64) -> Result<(Scene, Scene), PictureError> {
    let reduced = drawn.assembly.reduce()?;
    let largest = largest_point_motion(&drawn.assembly, &reduced.kinematics.coordinate_offsets, &mode.full_shape);
    let factor = amplitude_m / largest.max(f64::MIN_POSITIVE);
    let moved = displaced(&drawn.assembly, &reduced.kinematics.coordinate_offsets, &mode.full_shape, factor);
    Ok((drawn.scene(), Scene::from_assembly(&moved, drawn.supports)))
}
