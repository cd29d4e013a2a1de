//! Builds the multibody assembly of Pankoke et al. for one subject and posture: bodies of
//! Table 1 (scaled by equations 1–2), springs of Table 2, rigid joints as constraints,
//! static muscle force F and pelvis moment M (equations 3–4, Table 4).

use super::geometry::{
    direction_from_vertical, pitch_of, ReconstructedGeometry, Segment, DEMPSTER_LEG_RATIO,
    DEMPSTER_UPPER_ARM_RATIO, LUMBAR_SPINE_MASS_KG, VERTEBRA_INERTIA_PER_KG_M2, VISCERA_MASSES,
    VISCERA_MASS_KG,
};
use super::parameters::{Posture, SeatedHumanParameters};
use crate::mechanics::multibody::{Anchor, Assembly, Body, Joint, Load, Spring};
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
    pub seat_spring: usize,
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
    let s = scale.length;
    let k = &parameters.stiffness;
    let mut a = Assembly::default();

    let cog = |seg: Segment| seg.cog_m(posture) * s;
    let body = |a: &mut Assembly, seg: Segment| {
        a.add_body(Body {
            name: seg.name().to_string(),
            mass_kg: seg.mass_kg() * scale.mass,
            inertia_kg_m2: Some(seg.inertia_kg_m2() * scale.inertia()),
            cog_m: cog(seg),
        })
    };

    let upper_rotation = upper_body_rotation_rad(posture);
    let pelvis_rotation = geometry.pelvis_rotation_rad(posture);

    // Pelvis-fixed points: carried with the pelvis from the standard posture.
    let pelvis_std = Segment::Pelvis.cog_m(Posture::Standard);
    let pelvis_point = |p_std: Vector2<f64>| (cog(Segment::Pelvis) / s + rotate(&(p_std - pelvis_std), pelvis_rotation)) * s;
    // Torso-fixed points: carried with the upper body.
    let torso_std = Segment::Torso.cog_m(Posture::Standard);
    let torso_point = |p_std: Vector2<f64>| (cog(Segment::Torso) / s + rotate(&(p_std - torso_std), upper_rotation)) * s;

    let head = body(&mut a, Segment::Head);
    let neck = body(&mut a, Segment::Neck);
    let torso = body(&mut a, Segment::Torso);
    let upper_arm = body(&mut a, Segment::UpperArm);
    let forearm = body(&mut a, Segment::Forearm);

    // Lumbar spine: a chain from the L5/S1 disc centre upwards; the axis tilts forward by
    // the posture's rotation, distributed linearly from the pelvis to the torso.
    let l5s1 = pelvis_point(geometry.l5s1_centre_m);
    let disc = geometry.disc_height_m * s;
    let body_h = geometry.vertebra_height_m * s;
    // Tilt at disc level i (0 = L5/S1, 1 = L4/L5, 2 = L3/L4, 3 = torso/L3) and at vertebra
    // i (0 = L5, 1 = L4, 2 = L3, half-way between its discs).
    let tilt = |level: f64| {
        let std_tilt = geometry.spine_tilt_l5s1_rad - geometry.lordosis_per_level_rad * level;
        std_tilt + pelvis_rotation + (upper_rotation - pelvis_rotation) * (level / 3.0)
    };
    let mut point = l5s1;
    let mut vertebra_centres = [Vector2::zeros(); 3];
    let mut lower_endplates = [Vector2::zeros(); 3];
    let mut upper_endplates = [Vector2::zeros(); 3];
    // Walk L5 (i=0), L4, L3.
    for i in 0..3 {
        let level = i as f64;
        let disc_axis = direction_from_vertical(tilt(level));
        let lower_plate = point + disc_axis * (disc / 2.0);
        let body_axis = direction_from_vertical(tilt(level + 0.5));
        let centre = lower_plate + body_axis * (body_h / 2.0);
        let upper_plate = lower_plate + body_axis * body_h;
        lower_endplates[i] = lower_plate;
        vertebra_centres[i] = centre;
        upper_endplates[i] = upper_plate;
        let next_axis = direction_from_vertical(tilt(level + 1.0));
        point = upper_plate + next_axis * (disc / 2.0);
    }
    let torso_l3_disc_centre = point;
    let torso_lower_plate = torso_l3_disc_centre + direction_from_vertical(tilt(3.0)) * (disc / 2.0);
    let vertebra_mass = LUMBAR_SPINE_MASS_KG / 3.0 * scale.mass;
    let vertebra_inertia = vertebra_mass * VERTEBRA_INERTIA_PER_KG_M2 * s * s;
    let names = ["L5", "L4", "L3"];
    let mut vert = [0usize; 3];
    for i in 0..3 {
        vert[i] = a.add_body(Body {
            name: names[i].to_string(),
            mass_kg: vertebra_mass,
            inertia_kg_m2: Some(vertebra_inertia),
            cog_m: vertebra_centres[i],
        });
    }
    let pelvis = body(&mut a, Segment::Pelvis);
    let thigh = body(&mut a, Segment::Thigh);
    let lower_leg = body(&mut a, Segment::LowerLeg);

    // Viscera: one mass in front of each vertebral body (anterior along the local normal).
    let viscera_names = ["viscera_upper", "viscera_middle", "viscera_lower"];
    let mut viscera = [0usize; 3];
    let mut viscera_pos = [Vector2::zeros(); 3];
    for j in 0..3 {
        // j = 0 is the upper mass, in front of L3.
        let vi = 2 - j;
        let axis = direction_from_vertical(tilt(vi as f64 + 0.5));
        let anterior = Vector2::new(axis.y, -axis.x);
        viscera_pos[j] = vertebra_centres[vi] + anterior * (geometry.viscera_offset_m * s);
        viscera[j] = a.add_body(Body {
            name: viscera_names[j].to_string(),
            mass_kg: VISCERA_MASS_KG / VISCERA_MASSES as f64 * scale.mass,
            inertia_kg_m2: None,
            cog_m: viscera_pos[j],
        });
    }

    let spring = |name: &str, a_: Anchor, pa: Vector2<f64>, b_: Anchor, pb: Vector2<f64>, axis: Vector2<f64>, ka: f64, kp: f64, kt: f64| Spring {
        name: name.to_string(),
        a: a_,
        point_a_m: pa,
        b: b_,
        point_b_m: pb,
        axis: axis.normalize(),
        axial_n_per_m: ka,
        perpendicular_n_per_m: kp,
        torsional_nm_per_rad: kt,
    };
    let line = |pa: Vector2<f64>, pb: Vector2<f64>| (pb - pa).normalize();

    // Head and neck: joints at mid-distance between the centres of gravity, rigid across
    // the neck axis (Table 2: perpendicular ∞), axial and torsional springs.
    let neck_axis = line(cog(Segment::Neck), cog(Segment::Head));
    let half_neck = (cog(Segment::Head) - cog(Segment::Neck)) / 2.0;
    let head_neck_point = cog(Segment::Neck) + half_neck;
    let neck_torso_point = cog(Segment::Neck) - half_neck;
    let across = |axis: Vector2<f64>| Vector2::new(-axis.y, axis.x);
    for (name, lower, upper, p, ka, kt) in [
        ("head-neck", Anchor::Body(neck), Anchor::Body(head), head_neck_point, k.head_neck_axial_n_per_m, k.head_neck_torsional_nm_per_rad),
        ("neck-torso", Anchor::Body(torso), Anchor::Body(neck), neck_torso_point, k.neck_torso_axial_n_per_m, k.neck_torso_torsional_nm_per_rad),
    ] {
        a.joints.push(Joint { name: name.to_string(), a: lower, b: upper, point_m: p, locked_directions: vec![across(neck_axis)], lock_rotation: false });
        a.springs.push(spring(name, lower, p, upper, p, neck_axis, ka, 0.0, kt));
    }

    // Arms: shoulder carried with the torso; elbow on the shoulder→upper-arm line
    // (Dempster); elbow locked (hands grip the other arm: folded arms are one rigid body).
    let shoulder = torso_point(Segment::UpperArm.cog_m(Posture::Standard) + geometry.shoulder_from_upper_arm_m);
    let elbow = shoulder + (cog(Segment::UpperArm) - shoulder) / DEMPSTER_UPPER_ARM_RATIO;
    let arm_axis = line(shoulder, elbow);
    a.springs.push(spring("torso-upper arm", Anchor::Body(torso), shoulder, Anchor::Body(upper_arm), shoulder, arm_axis, k.torso_upper_arm_axial_n_per_m, k.torso_upper_arm_perpendicular_n_per_m, 0.0));
    let mut elbow_joint = Joint::pin("elbow", Anchor::Body(upper_arm), Anchor::Body(forearm), elbow);
    elbow_joint.lock_rotation = true;
    a.joints.push(elbow_joint);
    // Folded arms: the forearms lie against the front of the trunk. The same contact is
    // kept in the other postures (the paper keeps the Table 2 springs for all postures).
    let contact_point = cog(Segment::Forearm);
    let contact_axis = direction_from_vertical(geometry.forearm_contact_angle_rad + upper_rotation);
    a.springs.push(spring("torso-forearm contact", Anchor::Body(torso), contact_point, Anchor::Body(forearm), contact_point, contact_axis, k.torso_forearm_contact_n_per_m, 0.0, 0.0));

    // Lumbar discs between endplate midpoints, posterior springs between spinous tips.
    let posterior = |axis: Vector2<f64>| Vector2::new(-axis.y, axis.x); // (−cos, sin): backwards
    let tip = |centre: Vector2<f64>, level: f64| centre + posterior(direction_from_vertical(tilt(level))) * (geometry.spinous_offset_m * s);
    let pitch = disc + body_h;
    let vertebra_tips: Vec<Vector2<f64>> = (0..3).map(|i| tip(vertebra_centres[i], i as f64 + 0.5)).collect();
    let sacral_tip = vertebra_tips[0] - direction_from_vertical(tilt(0.0)) * pitch;
    let torso_tip = vertebra_tips[2] + direction_from_vertical(tilt(3.0)) * pitch;
    let mut disc_springs = [0usize; 3];
    // L5/S1: pelvis → L5.
    let lower_anchor = [Anchor::Body(pelvis), Anchor::Body(vert[0]), Anchor::Body(vert[1])];
    let lower_plate_points = [l5s1 - direction_from_vertical(tilt(0.0)) * (disc / 2.0), upper_endplates[0], upper_endplates[1]];
    let disc_names = ["L5/S1 disc", "L4/L5 disc", "L3/L4 disc"];
    let post_names = ["L5/S1 posterior", "L4/L5 posterior", "L3/L4 posterior"];
    let lower_tips = [sacral_tip, vertebra_tips[0], vertebra_tips[1]];
    for i in 0..3 {
        let axis = direction_from_vertical(tilt(i as f64));
        a.springs.push(spring(disc_names[i], lower_anchor[i], lower_plate_points[i], Anchor::Body(vert[i]), lower_endplates[i], axis, k.lumbar_disc_axial_n_per_m, k.lumbar_disc_perpendicular_n_per_m, 0.0));
        disc_springs[i] = a.springs.len() - 1;
        a.springs.push(spring(post_names[i], lower_anchor[i], lower_tips[i], Anchor::Body(vert[i]), vertebra_tips[i], line(lower_tips[i], vertebra_tips[i]), k.lumbar_posterior_n_per_m, 0.0, 0.0));
    }
    let axis_top = direction_from_vertical(tilt(3.0));
    a.springs.push(spring("torso/L3 disc", Anchor::Body(vert[2]), upper_endplates[2], Anchor::Body(torso), torso_lower_plate, axis_top, k.torso_l3_disc_axial_n_per_m, k.torso_l3_disc_perpendicular_n_per_m, 0.0));
    a.springs.push(spring("torso/L3 posterior", Anchor::Body(vert[2]), vertebra_tips[2], Anchor::Body(torso), torso_tip, line(vertebra_tips[2], torso_tip), k.torso_l3_posterior_n_per_m, 0.0, 0.0));

    // Back muscle: torso to pelvis, behind the disc line.
    let muscle_torso = torso_point(geometry.l5s1_centre_m + Vector2::new(-geometry.back_muscle_offset_m, geometry.back_muscle_torso_height_m));
    let muscle_pelvis = pelvis_point(geometry.l5s1_centre_m + Vector2::new(-geometry.back_muscle_offset_m, geometry.back_muscle_pelvis_height_m));
    let muscle_axis = line(muscle_pelvis, muscle_torso);
    a.springs.push(spring("back muscle", Anchor::Body(pelvis), muscle_pelvis, Anchor::Body(torso), muscle_torso, muscle_axis, k.back_muscle_n_per_m, 0.0, 0.0));

    // Viscera chain: torso – upper – middle – lower – pelvis along the spine, each mass tied
    // to its vertebra across.
    let chain_top = viscera_pos[0] + direction_from_vertical(tilt(3.0)) * pitch;
    let chain_bottom = viscera_pos[2] - direction_from_vertical(tilt(0.0)) * pitch;
    a.springs.push(spring("viscera-torso", Anchor::Body(viscera[0]), viscera_pos[0], Anchor::Body(torso), chain_top, line(viscera_pos[0], chain_top), k.viscera_torso_axial_n_per_m, k.viscera_torso_perpendicular_n_per_m, 0.0));
    for j in 0..2 {
        a.springs.push(spring("viscera internal", Anchor::Body(viscera[j + 1]), viscera_pos[j + 1], Anchor::Body(viscera[j]), viscera_pos[j], line(viscera_pos[j + 1], viscera_pos[j]), k.viscera_internal_axial_n_per_m, k.viscera_internal_perpendicular_n_per_m, 0.0));
    }
    for j in 0..3 {
        let vi = 2 - j;
        a.springs.push(spring("viscera-lumbar spine", Anchor::Body(vert[vi]), vertebra_centres[vi], Anchor::Body(viscera[j]), viscera_pos[j], line(vertebra_centres[vi], viscera_pos[j]), k.viscera_spine_axial_n_per_m, k.viscera_spine_perpendicular_n_per_m, 0.0));
    }
    a.springs.push(spring("viscera-pelvis", Anchor::Body(pelvis), chain_bottom, Anchor::Body(viscera[2]), viscera_pos[2], line(chain_bottom, viscera_pos[2]), k.viscera_pelvis_axial_n_per_m, k.viscera_pelvis_perpendicular_n_per_m, 0.0));

    // Pelvis on the seat: at the ischial tuberosities, axial = seat normal (z).
    let seat_contact = pelvis_point(pelvis_std + geometry.seat_contact_from_pelvis_m);
    a.springs.push(spring("pelvis-seat", Anchor::Seat, seat_contact, Anchor::Body(pelvis), seat_contact, Vector2::new(0.0, 1.0), k.pelvis_seat_axial_n_per_m, k.pelvis_seat_perpendicular_n_per_m, k.pelvis_seat_torsional_nm_per_rad));
    let seat_spring = a.springs.len() - 1;
    // Optional backrest / hand contact (off unless its stiffness is positive): added after
    // the seat spring so the paper's spring numbering is unchanged.
    let contact_k = parameters.extensions.support_contact_n_per_m;
    if contact_k > 0.0 {
        let p = cog(Segment::Torso);
        a.springs.push(spring("support contact", Anchor::Seat, p, Anchor::Body(torso), p, Vector2::new(1.0, 0.0), contact_k, contact_k, 0.0));
    }

    // Legs: hip carried with the pelvis; knee and ankle from the Table 1 centres of gravity
    // (Dempster); pin joints at hip and knee (Table 2: ∞, ∞, 0), ankle pinned to the
    // footrest (the foot rests on its support and moves with it).
    let hip = pelvis_point(pelvis_std + geometry.hip_from_pelvis_m);
    let knee = hip + (cog(Segment::Thigh) - hip) / DEMPSTER_LEG_RATIO;
    let ankle = knee + (cog(Segment::LowerLeg) - knee) / DEMPSTER_LEG_RATIO;
    a.joints.push(Joint::pin("hip", Anchor::Body(pelvis), Anchor::Body(thigh), hip));
    a.joints.push(Joint::pin("knee", Anchor::Body(thigh), Anchor::Body(lower_leg), knee));
    a.joints.push(Joint::pin("ankle", Anchor::Floor, Anchor::Body(lower_leg), ankle));

    // Static loads: muscle force F along the back muscle (pulls torso and pelvis together),
    // pelvis moment M with its reaction on the thighs (muscles caudal of the pelvis),
    // equations (3)–(4). M is positive backwards (extension), opposing the forward pitch
    // that the anterior upper-body weight gives the pelvis.
    let (f0, m0) = parameters.static_loads.for_posture(posture);
    let f = f0 * scale.force();
    let m = m0 * scale.moment();
    a.loads.push(Load { body: torso, point_m: muscle_torso, force_n: -muscle_axis * f, moment_nm: 0.0 });
    a.loads.push(Load { body: pelvis, point_m: muscle_pelvis, force_n: muscle_axis * f, moment_nm: -m });
    a.loads.push(Load { body: thigh, point_m: hip, force_n: Vector2::zeros(), moment_nm: m });

    let layout = Layout {
        head,
        neck,
        torso,
        upper_arm,
        forearm,
        vertebrae: [vert[2], vert[1], vert[0]],
        pelvis,
        thigh,
        lower_leg,
        viscera,
        disc_springs: [disc_springs[2], disc_springs[1], disc_springs[0]],
        seat_spring,
        foot_mass_kg: Segment::Foot.mass_kg() * scale.mass,
        foot_cog_m: cog(Segment::Foot),
        points: KeyPoints {
            l5s1_m: l5s1,
            seat_contact_m: seat_contact,
            hip_m: hip,
            knee_m: knee,
            ankle_m: ankle,
            shoulder_m: shoulder,
            elbow_m: elbow,
            vertebra_centres_m: [vertebra_centres[2], vertebra_centres[1], vertebra_centres[0]],
            disc_axes: [axis_top, direction_from_vertical(tilt(2.0)), direction_from_vertical(tilt(1.0)), direction_from_vertical(tilt(0.0))],
        },
    };
    (a, layout)
}
