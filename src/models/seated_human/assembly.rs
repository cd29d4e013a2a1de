//! Builds the multibody assembly of Pankoke et al. for one subject and posture: bodies of
//! Table 1 (scaled by equations 1–2), springs of Table 2, rigid joints as constraints,
//! static muscle force F and pelvis moment M (equations 3–4, Table 4).

use super::geometry::{
    direction_from_vertical, pitch_of, ReconstructedGeometry, Segment, DEMPSTER_LEG_RATIO,
    DEMPSTER_UPPER_ARM_RATIO, LUMBAR_SPINE_MASS_KG, VERTEBRA_INERTIA_PER_KG_M2, VISCERA_MASSES,
    VISCERA_MASS_KG,
};
use super::parameters::{Posture, SeatedHumanParameters, Stiffnesses};
use crate::mechanics::multibody::{Anchor, Assembly, Body, BushingGeometry, Joint, Load, Spring};
use nalgebra::Vector2;

/// Equations (1)–(2) of Pankoke et al.: the model parameters BH and BM [%] of a subject.
pub fn bh_bm(body_height_m: f64, body_mass_kg: f64) -> (f64, f64) {
    let bh = body_height_m / 1.742 * 50.0;
    let bm = body_mass_kg / 74.97 * (50.0f64.powi(3) / (bh * bh));
    (bh, bm)
}

/// Sum of the Table 1 part masses [kg] (printed total: 74.97).
pub const TABLE1_MASS_SUM_KG: f64 = 74.98;

/// Scale factors implied by BH and BM: lengths ∝ BH/50, masses ∝ (BH/50)²·(BM/50) (so that
/// the total mass equals the body mass, and F of equation (3) scales as a weight),
/// moments of inertia ∝ mass·length².
#[derive(Debug, Clone, Copy)]
pub struct Scaling {
    pub length: f64,
    pub mass: f64,
}

impl Scaling {
    pub fn of(body_height_m: f64, body_mass_kg: f64) -> Scaling {
        let (bh, _bm) = bh_bm(body_height_m, body_mass_kg);
        // (BH/50)²(BM/50) = body mass / 74.97 kg; Table 1's parts add up to 74.98 kg, so
        // the parts are scaled by body mass / 74.98 kg to sum to the body mass exactly.
        Scaling { length: bh / 50.0, mass: body_mass_kg / TABLE1_MASS_SUM_KG }
    }
    pub fn inertia(&self) -> f64 {
        self.mass * self.length * self.length
    }
    /// Equation (3): F = (BH/50)²(BM/50) F₀ (= body mass / 74.97 kg).
    pub fn force(&self) -> f64 {
        self.mass * TABLE1_MASS_SUM_KG / 74.97
    }
    /// Equation (4): M = (BH/50)³(BM/50) M₀.
    pub fn moment(&self) -> f64 {
        self.force() * self.length
    }
}

/// Indices of the bodies in the assembly, and of the springs whose forces are outputs.
#[derive(Debug, Clone)]
pub struct Layout {
    pub head: usize,
    pub neck: usize,
    pub torso: usize,
    pub upper_arm: usize,
    pub forearm: usize,
    /// L3, L4, L5.
    pub vertebrae: [usize; 3],
    pub pelvis: usize,
    pub thigh: usize,
    pub lower_leg: usize,
    pub viscera: [usize; VISCERA_MASSES],
    /// Disc springs L3/L4, L4/L5, L5/S1 (lower body first, upper second).
    pub disc_springs: [usize; 3],
    /// The torso/L3 disc spring (no force output, but damped with the lumbar discs).
    pub torso_l3_disc_spring: usize,
    /// The pelvis–seat spring (Table 2).
    pub seat_spring: usize,
    /// The backrest/hand contact of the seat frame with the torso, when present.
    pub support_contact_spring: Option<usize>,
    /// The foot moves with its support; its mass enters the feet force.
    pub foot_mass_kg: f64,
    pub foot_cog_m: Vector2<f64>,
    /// Reference geometry kept for reporting and the static checks.
    pub points: KeyPoints,
}

/// Key points of the reference configuration (scaled), for reports and checks.
#[derive(Debug, Clone)]
pub struct KeyPoints {
    pub l5s1_m: Vector2<f64>,
    pub seat_contact_m: Vector2<f64>,
    pub hip_m: Vector2<f64>,
    pub knee_m: Vector2<f64>,
    pub ankle_m: Vector2<f64>,
    pub shoulder_m: Vector2<f64>,
    pub elbow_m: Vector2<f64>,
    /// Centres of L3, L4, L5.
    pub vertebra_centres_m: [Vector2<f64>; 3],
    /// Spine axis (unit, pointing up) at the discs torso/L3, L3/L4, L4/L5, L5/S1.
    pub disc_axes: [Vector2<f64>; 4],
}

/// Rotation of the upper body (head, neck, torso) of a posture against the standard
/// posture, from Table 1: the pitch change of the torso→head line (bent forward ≈ 19.7°,
/// relaxed ≈ 4.9°; the line keeps its length within 0.1 mm, so the upper body moves rigidly).
pub fn upper_body_rotation_rad(posture: Posture) -> f64 {
    let line = |p| Segment::Head.cog_m(p) - Segment::Torso.cog_m(p);
    pitch_of(&line(posture)) - pitch_of(&line(Posture::Standard))
}

fn rotate(v: &Vector2<f64>, angle_rad: f64) -> Vector2<f64> {
    let (s, c) = angle_rad.sin_cos();
    Vector2::new(c * v.x + s * v.y, -s * v.x + c * v.y)
}

/// Build the assembly. All points are global positions in the reference configuration.
pub fn build(parameters: &SeatedHumanParameters, geometry: &ReconstructedGeometry) -> (Assembly, Layout) {
    let posture = parameters.posture;
    let scale = Scaling::of(parameters.body_height_m, parameters.body_mass_kg);
    let k = &parameters.stiffness;
    let frame = Frame {
        posture,
        scale,
        s: scale.length,
        geometry,
        upper_rotation: upper_body_rotation_rad(posture),
        pelvis_rotation: geometry.pelvis_rotation_rad(posture),
    };
    let mut a = Assembly::default();
    let spine = frame.spine();
    let bodies = frame.add_bodies(&mut a, &spine);
    frame.add_neck(&mut a, &bodies, k);
    let (shoulder, elbow) = frame.add_arms(&mut a, &bodies, k);
    let (disc_springs, torso_l3_disc_spring) = frame.add_lumbar_springs(&mut a, &bodies, &spine, k);
    let (muscle_torso, muscle_pelvis, muscle_axis) = frame.add_back_muscle(&mut a, &bodies, k);
    frame.add_viscera_chain(&mut a, &bodies, &spine, k);

    // Pelvis on the seat: at the ischial tuberosities, axial = seat normal (z).
    let pelvis_std = Segment::Pelvis.cog_m(Posture::Standard);
    let seat_contact = frame.pelvis_point(pelvis_std + geometry.seat_contact_from_pelvis_m);
    a.springs.push(spring("pelvis-seat", Anchor::Seat, seat_contact, Anchor::Body(bodies.pelvis), seat_contact, Vector2::new(0.0, 1.0), k.pelvis_seat_axial_n_per_m, k.pelvis_seat_perpendicular_n_per_m, k.pelvis_seat_torsional_nm_per_rad));
    let seat_spring = a.springs.len() - 1;
    // Optional backrest / hand contact (off unless its stiffness is positive): added after
    // the seat spring so the paper's spring numbering is unchanged.
    let contact_k = parameters.extensions.support_contact_n_per_m;
    let support_contact_spring = (contact_k > 0.0).then(|| {
        let p = frame.cog(Segment::Torso);
        a.springs.push(spring("support contact", Anchor::Seat, p, Anchor::Body(bodies.torso), p, Vector2::new(1.0, 0.0), contact_k, contact_k, 0.0));
        a.springs.len() - 1
    });

    // Legs: hip carried with the pelvis; knee and ankle from the Table 1 centres of gravity
    // (Dempster); pin joints at hip and knee (Table 2: ∞, ∞, 0), ankle pinned to the
    // footrest (the foot rests on its support and moves with it).
    let hip = frame.pelvis_point(pelvis_std + geometry.hip_from_pelvis_m);
    let knee = hip + (frame.cog(Segment::Thigh) - hip) / DEMPSTER_LEG_RATIO;
    let ankle = knee + (frame.cog(Segment::LowerLeg) - knee) / DEMPSTER_LEG_RATIO;
    a.joints.push(Joint::pin("hip", Anchor::Body(bodies.pelvis), Anchor::Body(bodies.thigh), hip));
    a.joints.push(Joint::pin("knee", Anchor::Body(bodies.thigh), Anchor::Body(bodies.lower_leg), knee));
    a.joints.push(Joint::pin("ankle", Anchor::Floor, Anchor::Body(bodies.lower_leg), ankle));

    // Static loads: muscle force F along the back muscle (pulls torso and pelvis together),
    // pelvis moment M with its reaction on the thighs (muscles caudal of the pelvis),
    // equations (3)–(4). M is positive backwards (extension), opposing the forward pitch
    // that the anterior upper-body weight gives the pelvis.
    let (f0, m0) = parameters.static_loads.for_posture(posture);
    let f = f0 * scale.force();
    let m = m0 * scale.moment();
    a.loads.push(Load { body: bodies.torso, point_m: muscle_torso, force_n: -muscle_axis * f, moment_nm: 0.0 });
    a.loads.push(Load { body: bodies.pelvis, point_m: muscle_pelvis, force_n: muscle_axis * f, moment_nm: -m });
    a.loads.push(Load { body: bodies.thigh, point_m: hip, force_n: Vector2::zeros(), moment_nm: m });

    let (vert, centres) = (bodies.vertebrae, spine.vertebra_centres);
    let layout = Layout {
        head: bodies.head,
        neck: bodies.neck,
        torso: bodies.torso,
        upper_arm: bodies.upper_arm,
        forearm: bodies.forearm,
        vertebrae: [vert[2], vert[1], vert[0]],
        pelvis: bodies.pelvis,
        thigh: bodies.thigh,
        lower_leg: bodies.lower_leg,
        viscera: bodies.viscera,
        disc_springs: [disc_springs[2], disc_springs[1], disc_springs[0]],
        torso_l3_disc_spring,
        seat_spring,
        support_contact_spring,
        foot_mass_kg: Segment::Foot.mass_kg() * scale.mass,
        foot_cog_m: frame.cog(Segment::Foot),
        points: KeyPoints {
            l5s1_m: spine.l5s1,
            seat_contact_m: seat_contact,
            hip_m: hip,
            knee_m: knee,
            ankle_m: ankle,
            shoulder_m: shoulder,
            elbow_m: elbow,
            vertebra_centres_m: [centres[2], centres[1], centres[0]],
            disc_axes: [frame.axis(3.0), frame.axis(2.0), frame.axis(1.0), frame.axis(0.0)],
        },
    };
    (a, layout)
}

/// A spring of the assembly (the axis is normalised here).
#[allow(clippy::too_many_arguments)]
fn spring(name: &str, a: Anchor, point_a_m: Vector2<f64>, b: Anchor, point_b_m: Vector2<f64>, axis: Vector2<f64>, ka: f64, kp: f64, kt: f64) -> Spring {
    let geometry = BushingGeometry { name: name.to_string(), a, point_a_m, b, point_b_m, axis: axis.normalize() };
    Spring { geometry, axial_n_per_m: ka, perpendicular_n_per_m: kp, torsional_nm_per_rad: kt }
}

/// Unit vector from `pa` to `pb`.
fn line(pa: Vector2<f64>, pb: Vector2<f64>) -> Vector2<f64> {
    (pb - pa).normalize()
}

/// The axis turned by +90° in the (x, z) plane: (−n_z, n_x), backwards for a spine axis.
fn across(axis: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-axis.y, axis.x)
}

/// One subject in one posture, scaled: what every part of [`build`] places its bodies and
/// springs with.
struct Frame<'a> {
    posture: Posture,
    scale: Scaling,
    /// Length scale.
    s: f64,
    geometry: &'a ReconstructedGeometry,
    upper_rotation: f64,
    pelvis_rotation: f64,
}

/// The lumbar spine of the reference configuration, L5 (index 0), L4, L3.
struct Spine {
    l5s1: Vector2<f64>,
    disc: f64,
    body_h: f64,
    vertebra_centres: [Vector2<f64>; 3],
    lower_endplates: [Vector2<f64>; 3],
    upper_endplates: [Vector2<f64>; 3],
    torso_lower_plate: Vector2<f64>,
}

/// Indices of the bodies, and the viscera positions their springs attach to.
struct Bodies {
    head: usize,
    neck: usize,
    torso: usize,
    upper_arm: usize,
    forearm: usize,
    /// L5, L4, L3.
    vertebrae: [usize; 3],
    pelvis: usize,
    thigh: usize,
    lower_leg: usize,
    /// Upper, middle, lower.
    viscera: [usize; VISCERA_MASSES],
    viscera_pos: [Vector2<f64>; VISCERA_MASSES],
}

impl Frame<'_> {
    fn cog(&self, seg: Segment) -> Vector2<f64> {
        seg.cog_m(self.posture) * self.s
    }

    /// A pelvis-fixed point: carried with the pelvis from the standard posture.
    fn pelvis_point(&self, p_std: Vector2<f64>) -> Vector2<f64> {
        let pelvis_std = Segment::Pelvis.cog_m(Posture::Standard);
        (self.cog(Segment::Pelvis) / self.s + rotate(&(p_std - pelvis_std), self.pelvis_rotation)) * self.s
    }

    /// A torso-fixed point: carried with the upper body.
    fn torso_point(&self, p_std: Vector2<f64>) -> Vector2<f64> {
        let torso_std = Segment::Torso.cog_m(Posture::Standard);
        (self.cog(Segment::Torso) / self.s + rotate(&(p_std - torso_std), self.upper_rotation)) * self.s
    }

    /// Tilt at disc level i (0 = L5/S1, 1 = L4/L5, 2 = L3/L4, 3 = torso/L3) and at vertebra
    /// i (0 = L5, 1 = L4, 2 = L3, half-way between its discs): the posture's rotation is
    /// distributed linearly from the pelvis to the torso.
    fn tilt(&self, level: f64) -> f64 {
        let g = self.geometry;
        let std_tilt = g.spine_tilt_l5s1_rad - g.lordosis_per_level_rad * level;
        std_tilt + self.pelvis_rotation + (self.upper_rotation - self.pelvis_rotation) * (level / 3.0)
    }

    /// The spine axis (unit, pointing up) at `level` (see [`Frame::tilt`]).
    fn axis(&self, level: f64) -> Vector2<f64> {
        direction_from_vertical(self.tilt(level))
    }

    /// Lumbar spine: a chain from the L5/S1 disc centre upwards.
    fn spine(&self) -> Spine {
        let s = self.s;
        let l5s1 = self.pelvis_point(self.geometry.l5s1_centre_m);
        let disc = self.geometry.disc_height_m * s;
        let body_h = self.geometry.vertebra_height_m * s;
        let mut point = l5s1;
        let mut vertebra_centres = [Vector2::zeros(); 3];
        let mut lower_endplates = [Vector2::zeros(); 3];
        let mut upper_endplates = [Vector2::zeros(); 3];
        // Walk L5 (i=0), L4, L3.
        for i in 0..3 {
            let level = i as f64;
            let disc_axis = self.axis(level);
            let lower_plate = point + disc_axis * (disc / 2.0);
            let body_axis = self.axis(level + 0.5);
            let centre = lower_plate + body_axis * (body_h / 2.0);
            let upper_plate = lower_plate + body_axis * body_h;
            lower_endplates[i] = lower_plate;
            vertebra_centres[i] = centre;
            upper_endplates[i] = upper_plate;
            let next_axis = self.axis(level + 1.0);
            point = upper_plate + next_axis * (disc / 2.0);
        }
        let torso_l3_disc_centre = point;
        let torso_lower_plate = torso_l3_disc_centre + self.axis(3.0) * (disc / 2.0);
        Spine { l5s1, disc, body_h, vertebra_centres, lower_endplates, upper_endplates, torso_lower_plate }
    }

    fn body(&self, a: &mut Assembly, seg: Segment) -> usize {
        a.add_body(Body {
            name: seg.name().to_string(),
            mass_kg: seg.mass_kg() * self.scale.mass,
            inertia_kg_m2: Some(seg.inertia_kg_m2() * self.scale.inertia()),
            cog_m: self.cog(seg),
        })
    }

    /// The bodies in the paper's order: upper body and arms, L5–L3, pelvis and legs, viscera.
    fn add_bodies(&self, a: &mut Assembly, spine: &Spine) -> Bodies {
        let s = self.s;
        let head = self.body(a, Segment::Head);
        let neck = self.body(a, Segment::Neck);
        let torso = self.body(a, Segment::Torso);
        let upper_arm = self.body(a, Segment::UpperArm);
        let forearm = self.body(a, Segment::Forearm);
        let vertebra_mass = LUMBAR_SPINE_MASS_KG / 3.0 * self.scale.mass;
        let vertebra_inertia = vertebra_mass * VERTEBRA_INERTIA_PER_KG_M2 * s * s;
        let names = ["L5", "L4", "L3"];
        let mut vertebrae = [0usize; 3];
        for i in 0..3 {
            vertebrae[i] = a.add_body(Body {
                name: names[i].to_string(),
                mass_kg: vertebra_mass,
                inertia_kg_m2: Some(vertebra_inertia),
                cog_m: spine.vertebra_centres[i],
            });
        }
        let pelvis = self.body(a, Segment::Pelvis);
        let thigh = self.body(a, Segment::Thigh);
        let lower_leg = self.body(a, Segment::LowerLeg);

        // Viscera: one mass in front of each vertebral body (anterior along the local normal).
        let viscera_names = ["viscera_upper", "viscera_middle", "viscera_lower"];
        let mut viscera = [0usize; 3];
        let mut viscera_pos = [Vector2::zeros(); 3];
        for j in 0..3 {
            // j = 0 is the upper mass, in front of L3.
            let vi = 2 - j;
            let axis = self.axis(vi as f64 + 0.5);
            let anterior = Vector2::new(axis.y, -axis.x);
            viscera_pos[j] = spine.vertebra_centres[vi] + anterior * (self.geometry.viscera_offset_m * s);
            viscera[j] = a.add_body(Body {
                name: viscera_names[j].to_string(),
                mass_kg: VISCERA_MASS_KG / VISCERA_MASSES as f64 * self.scale.mass,
                inertia_kg_m2: None,
                cog_m: viscera_pos[j],
            });
        }
        Bodies { head, neck, torso, upper_arm, forearm, vertebrae, pelvis, thigh, lower_leg, viscera, viscera_pos }
    }

    /// Head and neck: joints at mid-distance between the centres of gravity, rigid across
    /// the neck axis (Table 2: perpendicular ∞), axial and torsional springs.
    fn add_neck(&self, a: &mut Assembly, b: &Bodies, k: &Stiffnesses) {
        let neck_axis = line(self.cog(Segment::Neck), self.cog(Segment::Head));
        let half_neck = (self.cog(Segment::Head) - self.cog(Segment::Neck)) / 2.0;
        let head_neck_point = self.cog(Segment::Neck) + half_neck;
        let neck_torso_point = self.cog(Segment::Neck) - half_neck;
        for (name, lower, upper, p, ka, kt) in [
            ("head-neck", Anchor::Body(b.neck), Anchor::Body(b.head), head_neck_point, k.head_neck_axial_n_per_m, k.head_neck_torsional_nm_per_rad),
            ("neck-torso", Anchor::Body(b.torso), Anchor::Body(b.neck), neck_torso_point, k.neck_torso_axial_n_per_m, k.neck_torso_torsional_nm_per_rad),
        ] {
            a.joints.push(Joint { name: name.to_string(), a: lower, b: upper, point_m: p, locked_directions: vec![across(neck_axis)], lock_rotation: false });
            a.springs.push(spring(name, lower, p, upper, p, neck_axis, ka, 0.0, kt));
        }
    }

    /// Arms: shoulder carried with the torso; elbow on the shoulder→upper-arm line
    /// (Dempster); elbow locked (hands grip the other arm: folded arms are one rigid body).
    /// Returns the shoulder and the elbow.
    fn add_arms(&self, a: &mut Assembly, b: &Bodies, k: &Stiffnesses) -> (Vector2<f64>, Vector2<f64>) {
        let shoulder = self.torso_point(Segment::UpperArm.cog_m(Posture::Standard) + self.geometry.shoulder_from_upper_arm_m);
        let elbow = shoulder + (self.cog(Segment::UpperArm) - shoulder) / DEMPSTER_UPPER_ARM_RATIO;
        let arm_axis = line(shoulder, elbow);
        a.springs.push(spring("torso-upper arm", Anchor::Body(b.torso), shoulder, Anchor::Body(b.upper_arm), shoulder, arm_axis, k.torso_upper_arm_axial_n_per_m, k.torso_upper_arm_perpendicular_n_per_m, 0.0));
        let mut elbow_joint = Joint::pin("elbow", Anchor::Body(b.upper_arm), Anchor::Body(b.forearm), elbow);
        elbow_joint.lock_rotation = true;
        a.joints.push(elbow_joint);
        // Folded arms: the forearms lie against the front of the trunk. The same contact is
        // kept in the other postures (the paper keeps the Table 2 springs for all postures).
        let contact_point = self.cog(Segment::Forearm);
        let contact_axis = direction_from_vertical(self.geometry.forearm_contact_angle_rad + self.upper_rotation);
        a.springs.push(spring("torso-forearm contact", Anchor::Body(b.torso), contact_point, Anchor::Body(b.forearm), contact_point, contact_axis, k.torso_forearm_contact_n_per_m, 0.0, 0.0));
        (shoulder, elbow)
    }

    /// Lumbar discs between endplate midpoints, posterior springs between spinous tips.
    /// Returns the disc springs L5/S1, L4/L5, L3/L4 and the torso/L3 disc spring.
    fn add_lumbar_springs(&self, a: &mut Assembly, b: &Bodies, spine: &Spine, k: &Stiffnesses) -> ([usize; 3], usize) {
        let (vert, centres) = (b.vertebrae, spine.vertebra_centres);
        let tip = |centre: Vector2<f64>, level: f64| centre + across(self.axis(level)) * (self.geometry.spinous_offset_m * self.s);
        let pitch = spine.disc + spine.body_h;
        let vertebra_tips: Vec<Vector2<f64>> = (0..3).map(|i| tip(centres[i], i as f64 + 0.5)).collect();
        let sacral_tip = vertebra_tips[0] - self.axis(0.0) * pitch;
        let torso_tip = vertebra_tips[2] + self.axis(3.0) * pitch;
        let mut disc_springs = [0usize; 3];
        // L5/S1: pelvis → L5.
        let lower_anchor = [Anchor::Body(b.pelvis), Anchor::Body(vert[0]), Anchor::Body(vert[1])];
        let lower_plate_points = [spine.l5s1 - self.axis(0.0) * (spine.disc / 2.0), spine.upper_endplates[0], spine.upper_endplates[1]];
        let disc_names = ["L5/S1 disc", "L4/L5 disc", "L3/L4 disc"];
        let post_names = ["L5/S1 posterior", "L4/L5 posterior", "L3/L4 posterior"];
        let lower_tips = [sacral_tip, vertebra_tips[0], vertebra_tips[1]];
        for i in 0..3 {
            let axis = self.axis(i as f64);
            a.springs.push(spring(disc_names[i], lower_anchor[i], lower_plate_points[i], Anchor::Body(vert[i]), spine.lower_endplates[i], axis, k.lumbar_disc_axial_n_per_m, k.lumbar_disc_perpendicular_n_per_m, 0.0));
            disc_springs[i] = a.springs.len() - 1;
            a.springs.push(spring(post_names[i], lower_anchor[i], lower_tips[i], Anchor::Body(vert[i]), vertebra_tips[i], line(lower_tips[i], vertebra_tips[i]), k.lumbar_posterior_n_per_m, 0.0, 0.0));
        }
        let axis_top = self.axis(3.0);
        a.springs.push(spring("torso/L3 disc", Anchor::Body(vert[2]), spine.upper_endplates[2], Anchor::Body(b.torso), spine.torso_lower_plate, axis_top, k.torso_l3_disc_axial_n_per_m, k.torso_l3_disc_perpendicular_n_per_m, 0.0));
        let torso_l3_disc = a.springs.len() - 1;
        a.springs.push(spring("torso/L3 posterior", Anchor::Body(vert[2]), vertebra_tips[2], Anchor::Body(b.torso), torso_tip, line(vertebra_tips[2], torso_tip), k.torso_l3_posterior_n_per_m, 0.0, 0.0));
        (disc_springs, torso_l3_disc)
    }

    /// Back muscle: torso to pelvis, behind the disc line. Returns its torso and pelvis
    /// points and its axis (pelvis → torso), where the static muscle force acts.
    fn add_back_muscle(&self, a: &mut Assembly, b: &Bodies, k: &Stiffnesses) -> (Vector2<f64>, Vector2<f64>, Vector2<f64>) {
        let g = self.geometry;
        let muscle_torso = self.torso_point(g.l5s1_centre_m + Vector2::new(-g.back_muscle_offset_m, g.back_muscle_torso_height_m));
        let muscle_pelvis = self.pelvis_point(g.l5s1_centre_m + Vector2::new(-g.back_muscle_offset_m, g.back_muscle_pelvis_height_m));
        let muscle_axis = line(muscle_pelvis, muscle_torso);
        a.springs.push(spring("back muscle", Anchor::Body(b.pelvis), muscle_pelvis, Anchor::Body(b.torso), muscle_torso, muscle_axis, k.back_muscle_n_per_m, 0.0, 0.0));
        (muscle_torso, muscle_pelvis, muscle_axis)
    }

    /// Viscera chain: torso – upper – middle – lower – pelvis along the spine, each mass
    /// tied to its vertebra across.
    fn add_viscera_chain(&self, a: &mut Assembly, b: &Bodies, spine: &Spine, k: &Stiffnesses) {
        let (viscera, pos) = (b.viscera, b.viscera_pos);
        let pitch = spine.disc + spine.body_h;
        let chain_top = pos[0] + self.axis(3.0) * pitch;
        let chain_bottom = pos[2] - self.axis(0.0) * pitch;
        a.springs.push(spring("viscera-torso", Anchor::Body(viscera[0]), pos[0], Anchor::Body(b.torso), chain_top, line(pos[0], chain_top), k.viscera_torso_axial_n_per_m, k.viscera_torso_perpendicular_n_per_m, 0.0));
        for j in 0..2 {
            a.springs.push(spring("viscera internal", Anchor::Body(viscera[j + 1]), pos[j + 1], Anchor::Body(viscera[j]), pos[j], line(pos[j + 1], pos[j]), k.viscera_internal_axial_n_per_m, k.viscera_internal_perpendicular_n_per_m, 0.0));
        }
        for j in 0..3 {
            let vi = 2 - j;
            let (vertebra, centre) = (b.vertebrae[vi], spine.vertebra_centres[vi]);
            a.springs.push(spring("viscera-lumbar spine", Anchor::Body(vertebra), centre, Anchor::Body(viscera[j]), pos[j], line(centre, pos[j]), k.viscera_spine_axial_n_per_m, k.viscera_spine_perpendicular_n_per_m, 0.0));
        }
        a.springs.push(spring("viscera-pelvis", Anchor::Body(b.pelvis), chain_bottom, Anchor::Body(viscera[2]), pos[2], line(chain_bottom, pos[2]), k.viscera_pelvis_axial_n_per_m, k.viscera_pelvis_perpendicular_n_per_m, 0.0));
    }
}
