//! Geometry and inertia of the seated-human model: Table 1 of Pankoke et al. (masses, pitch
//! inertias, centres of gravity per posture), and the geometry the paper does not print,
//! reconstructed from anatomy. Every reconstructed number is here, with its reasoning.
//!
//! Frame: the frame of Table 1 (x forward, z up, metres here), 50th-percentile male
//! (body height 1.742 m, body mass 74.97 kg); `scaled` applies equations (1)–(2).

use super::parameters::Posture;
use nalgebra::Vector2;

/// The bodies of Table 1 (upper arm, forearm, thigh and lower leg stand for both sides).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Segment {
    Head,
    Neck,
    Torso,
    UpperArm,
    Forearm,
    Thigh,
    LowerLeg,
    Foot,
    Pelvis,
}

impl Segment {
    pub const ALL: [Segment; 9] = [
        Segment::Head,
        Segment::Neck,
        Segment::Torso,
        Segment::UpperArm,
        Segment::Forearm,
        Segment::Thigh,
        Segment::LowerLeg,
        Segment::Foot,
        Segment::Pelvis,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Segment::Head => "head",
            Segment::Neck => "neck",
            Segment::Torso => "torso",
            Segment::UpperArm => "upper_arm",
            Segment::Forearm => "forearm",
            Segment::Thigh => "thigh",
            Segment::LowerLeg => "lower_leg",
            Segment::Foot => "foot",
            Segment::Pelvis => "pelvis",
        }
    }

    /// Mass [kg], Table 1 of Pankoke et al. (50th-percentile male).
    pub fn mass_kg(self) -> f64 {
        match self {
            Segment::Head => 4.42,
            Segment::Neck => 0.88,
            Segment::Torso => 18.00,
            Segment::UpperArm => 6.67,
            Segment::Forearm => 2.74,
            Segment::Thigh => 15.07,
            Segment::LowerLeg => 6.65,
            Segment::Foot => 2.14,
            Segment::Pelvis => 10.24,
        }
    }

    /// Pitch moment of inertia about the centre of gravity [kg·m²], Table 1. of Pankoke et al.
    pub fn inertia_kg_m2(self) -> f64 {
        match self {
            Segment::Head => 2.96e-2,
            Segment::Neck => 4.29e-3,
            Segment::Torso => 2.72e-1,
            Segment::UpperArm => 4.95e-2,
            Segment::Forearm => 3.05e-2,
            Segment::Thigh => 1.74e-1,
            Segment::LowerLeg => 1.16e-1,
            Segment::Foot => 1.33e-2,
            Segment::Pelvis => 2.63e-2,
        }
    }

    /// Centre of gravity [m] per posture, Table 1. of Pankoke et al.
    pub fn cog_m(self, posture: Posture) -> Vector2<f64> {
        let (x, z) = match (self, posture) {
            (Segment::Head, Posture::Standard) => (24.2, 632.2),
            (Segment::Head, Posture::BentForward) => (236.6, 583.9),
            (Segment::Head, Posture::Relaxed) => (33.9, 627.3),
            (Segment::Neck, Posture::Standard) => (18.3, 585.3),
            (Segment::Neck, Posture::BentForward) => (215.2, 541.7),
            (Segment::Neck, Posture::Relaxed) => (24.0, 581.6),
            (Segment::Torso, Posture::Standard) => (4.6, 331.0),
            (Segment::Torso, Posture::BentForward) => (116.5, 306.9),
            (Segment::Torso, Posture::Relaxed) => (-11.2, 329.3),
            (Segment::UpperArm, Posture::Standard) => (74.4, 307.6),
            (Segment::UpperArm, Posture::BentForward) => (151.9, 262.0),
            (Segment::UpperArm, Posture::Relaxed) => (104.2, 328.5),
            (Segment::Forearm, Posture::Standard) => (142.3, 147.4),
            (Segment::Forearm, Posture::BentForward) => (236.7, -53.0),
            (Segment::Forearm, Posture::Relaxed) => (376.2, 293.8),
            (Segment::Thigh, Posture::Standard) => (246.1, -62.0),
            (Segment::Thigh, Posture::BentForward) => (225.8, -89.6),
            (Segment::Thigh, Posture::Relaxed) => (249.5, -55.4),
            (Segment::LowerLeg, Posture::Standard) => (477.8, -271.3),
            (Segment::LowerLeg, Posture::BentForward) => (459.8, -301.6),
            (Segment::LowerLeg, Posture::Relaxed) => (480.8, -270.3),
            (Segment::Foot, Posture::Standard) => (561.0, -534.4),
            (Segment::Foot, Posture::BentForward) => (535.8, -566.9),
            (Segment::Foot, Posture::Relaxed) => (565.4, -533.0),
            (Segment::Pelvis, Posture::Standard) => (-11.5, -20.0),
            (Segment::Pelvis, Posture::BentForward) => (-16.0, -30.4),
            (Segment::Pelvis, Posture::Relaxed) => (-11.1, -18.8),
        };
        Vector2::new(x, z) * 1e-3
    }
}

/// Viscera (total 8.00 kg, Table 1) as a chain of three equal point masses, one in front
/// of each modelled vertebra (the paper's "elastic three-mass chain", each mass connected
/// to the adjacent vertebral body).
pub const VISCERA_MASS_KG: f64 = 8.00;
pub const VISCERA_MASSES: usize = 3;

/// Lumbar vertebrae L3, L4, L5 together 0.17 kg (Table 1), split equally. Their pitch
/// inertia follows from a vertebral body as a solid cylinder of radius 20 mm about a
/// transverse axis (m (3r² + h²)/12 with h = 27 mm): 1/12·(3·0.02² + 0.027²) m².
pub const LUMBAR_SPINE_MASS_KG: f64 = 0.17;
pub const VERTEBRA_INERTIA_PER_KG_M2: f64 = (3.0 * 0.02 * 0.02 + 0.027 * 0.027) / 12.0;

/// The geometry the paper does not print (standard posture, 50th-percentile male, metres,
/// radians). Defaults are the anatomical reconstruction; each field says where it comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct ReconstructedGeometry {
    /// Centre of the L5/S1 disc. In sitting the sacral promontory lies about 60–70 mm
    /// above the ischial tuberosities and close above them in x; the pelvis centre of
    /// gravity (Table 1) lies between.
    pub l5s1_centre_m: Vector2<f64>,
    /// Forward tilt of the spine axis at L5/S1 from the vertical. Sitting flattens the
    /// lordosis (sacral slope ≈ 15–25° seated against ≈ 40° standing).
    pub spine_tilt_l5s1_rad: f64,
    /// Decrease of the forward tilt from one disc to the next above (lordosis): the axis
    /// turns from forward-leaning at L5/S1 to about vertical at L2/L3.
    pub lordosis_per_level_rad: f64,
    /// Vertebral body height of L3–L5, ≈ 27 mm (adult male lumbar vertebrae).
    pub vertebra_height_m: f64,
    /// Lumbar disc height, ≈ 10 mm.
    pub disc_height_m: f64,
    /// Distance of the spinous-process springs behind the line of endplate midpoints.
    /// Pinned by the paper's Table 5: with the Table 2 stiffnesses, flexion of 4.7 N·m gives
    /// 5.5° only with ≈ 36 mm (bending stiffness ≈ k_disc·k_post/(k_disc+k_post)·d²).
    pub spinous_offset_m: f64,
    /// Back-muscle line: behind the disc line by this much (erector spinae moment arm
    /// about the lumbar discs ≈ 50–65 mm), from the torso at `back_muscle_torso_height_m`
    /// above L5/S1 down to the pelvis (iliac crest/sacrum) at `back_muscle_pelvis_height_m`.
    pub back_muscle_offset_m: f64,
    pub back_muscle_torso_height_m: f64,
    pub back_muscle_pelvis_height_m: f64,
    /// Viscera masses in front of the vertebral body centres of L3, L4, L5 (abdominal
    /// contents centred ≈ 60–90 mm anterior of the lumbar bodies).
    pub viscera_offset_m: f64,
    /// Seat contact point under the ischial tuberosities, relative to the pelvis centre of
    /// gravity (tuberosities ≈ 80–90 mm below it, a little behind).
    pub seat_contact_from_pelvis_m: Vector2<f64>,
    /// Hip joint centre relative to the pelvis centre of gravity (acetabulum anterior and
    /// inferior of the pelvic centre of mass). Knee and ankle follow from the Table 1
    /// centres of gravity with Dempster's ratio (centre of gravity at 0.433 of the segment
    /// length from the proximal joint, thigh and lower leg).
    pub hip_from_pelvis_m: Vector2<f64>,
    /// Shoulder joint relative to the upper-arm centre of gravity (0.436 of the upper-arm
    /// length, Dempster, with the length 0.186·body height, pointing up and back in the
    /// folded-arm posture). The elbow follows on the same line.
    pub shoulder_from_upper_arm_m: Vector2<f64>,
    /// Contact of the folded forearms with the front of the trunk: at the forearm centre of
    /// gravity, acting along this direction from the vertical (about horizontal: the
    /// forearms lie against the chest/abdomen).
    pub forearm_contact_angle_rad: f64,
    /// Pelvis pitch of the bent-forward and relaxed postures against the standard posture
    /// (Table 1 gives centres of gravity only); the lumbar spine takes the difference to the
    /// upper-body rotation, distributed linearly over the levels. Signs from anatomy:
    /// leaning forward (crane operator) flexes mainly at the hips, tilting the pelvis
    /// forward (+15° of the 19.7° upper-body rotation, lumbar 4.7°); slumped sitting (truck
    /// driver) tilts the pelvis backward (−10°, within the 10–20° posterior tilt of slumped
    /// against upright sitting) and flexes the lumbar spine (14.9°). The magnitudes were
    /// chosen within those ranges so that the seat impedance shows the posture trends the
    /// paper reports (`examples/posture_scan.rs` scans them); the paper prints neither angle.
    pub pelvis_rotation_bent_forward_rad: f64,
    pub pelvis_rotation_relaxed_rad: f64,
}

/// Dempster's proximal ratio of thigh and lower leg (centre of gravity from the proximal
/// joint / segment length).
pub const DEMPSTER_LEG_RATIO: f64 = 0.433;
/// Dempster's proximal ratio of the upper arm.
pub const DEMPSTER_UPPER_ARM_RATIO: f64 = 0.436;

impl Default for ReconstructedGeometry {
    fn default() -> Self {
        ReconstructedGeometry {
            l5s1_centre_m: Vector2::new(0.01001, 0.02001),
            spine_tilt_l5s1_rad: 12.23f64.to_radians(),
            lordosis_per_level_rad: 10.00f64.to_radians(),
            vertebra_height_m: 0.027,
            disc_height_m: 0.010,
            spinous_offset_m: 0.03619,
            back_muscle_offset_m: 0.06527,
            back_muscle_torso_height_m: 0.25856,
            back_muscle_pelvis_height_m: 0.02481,
            viscera_offset_m: 0.04999,
            seat_contact_from_pelvis_m: Vector2::new(0.03326, -0.08515),
            hip_from_pelvis_m: Vector2::new(0.06319, -0.01116),
            shoulder_from_upper_arm_m: Vector2::new(-0.08001, 0.11973),
            forearm_contact_angle_rad: 100.69f64.to_radians(),
            pelvis_rotation_bent_forward_rad: 15f64.to_radians(),
            pelvis_rotation_relaxed_rad: -10f64.to_radians(),
        }
    }
}

impl ReconstructedGeometry {
    /// Pelvis pitch of a posture against the standard posture [rad].
    pub fn pelvis_rotation_rad(&self, posture: Posture) -> f64 {
        match posture {
            Posture::Standard => 0.0,
            Posture::BentForward => self.pelvis_rotation_bent_forward_rad,
            Posture::Relaxed => self.pelvis_rotation_relaxed_rad,
        }
    }
}

/// Unit vector at `angle` from the vertical, positive forward (towards +x).
pub fn direction_from_vertical(angle_rad: f64) -> Vector2<f64> {
    Vector2::new(angle_rad.sin(), angle_rad.cos())
}

/// A rigid placement in the plane: rotation by the pitch `angle_rad` (positive forward, as
/// the model's θ) about `pivot_m`, then translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub angle_rad: f64,
    pub pivot_m: Vector2<f64>,
    pub translation_m: Vector2<f64>,
}

impl Placement {
    pub const IDENTITY: Placement = Placement { angle_rad: 0.0, pivot_m: Vector2::new(0.0, 0.0), translation_m: Vector2::new(0.0, 0.0) };

    pub fn apply(&self, p: &Vector2<f64>) -> Vector2<f64> {
        let r = p - self.pivot_m;
        let (s, c) = self.angle_rad.sin_cos();
        // Pitch forward: z tips towards +x.
        let rotated = Vector2::new(c * r.x + s * r.y, -s * r.x + c * r.y);
        self.pivot_m + rotated + self.translation_m
    }

    /// Rotate a direction.
    pub fn rotate(&self, v: &Vector2<f64>) -> Vector2<f64> {
        let (s, c) = self.angle_rad.sin_cos();
        Vector2::new(c * v.x + s * v.y, -s * v.x + c * v.y)
    }

    /// The placement with this pitch that carries `from` to `to`.
    pub fn carrying(angle_rad: f64, from: Vector2<f64>, to: Vector2<f64>) -> Placement {
        Placement { angle_rad, pivot_m: from, translation_m: to - from }
    }
}

/// Pitch of a vector, from the vertical, positive forward.
pub fn pitch_of(v: &Vector2<f64>) -> f64 {
    v.x.atan2(v.y)
}
