//! The sign reading of Table 1 of Govindan et al. (its text lost every minus sign) against the
//! posture the paper describes: every joint lies between the centres of gravity of the two
//! segments it joins, head and torso lie on the other side of the lumbar joint from the
//! thighs and legs, and every contact point lies below (or level with) the centre of gravity
//! of its segment ("the contact points are assumed to be located below the center of
//! gravity", section 2.1). The default geometry must satisfy all three; the all-positive
//! reading breaks them, which shows that the checks can fail.

use nalgebra::Vector2;
use seated_human::models::semi_supine::{Geometry, GeometryReading, SemiSupineHuman, SemiSupineParameters};

const SEGMENTS: [&str; 5] = ["head", "torso", "pelvis", "thighs", "legs"];

/// Every way the geometry contradicts the posture, one line each (empty: consistent).
fn posture_violations(g: &Geometry) -> Vec<String> {
    let mut violations = Vec::new();
    // joint J_k between G_k and G_k+1: its projection on the line G_k → G_k+1 falls inside
    for k in 0..4 {
        let (a, b) = (g.cog_m[k], g.cog_m[k + 1]);
        let t = (g.joint_m[k] - a).dot(&(b - a)) / (b - a).norm_squared();
        if !(0.0 < t && t < 1.0) {
            violations.push(format!("J{} lies outside {}–{} (at {t:.3} of G{}→G{})", k + 1, SEGMENTS[k], SEGMENTS[k + 1], k + 1, k + 2));
        }
    }
    // head and torso on one side of the lumbar joint J2, the legs on the other
    let lumbar_x = g.joint_m[1].x;
    let side = |p: &Vector2<f64>| (p.x - lumbar_x).signum();
    let trunk = [("G1", g.cog_m[0]), ("G2", g.cog_m[1]), ("J1", g.joint_m[0]), ("C1", g.contact_m[0]), ("C2", g.contact_m[1])];
    let legs = [("G4", g.cog_m[3]), ("G5", g.cog_m[4]), ("J4", g.joint_m[3]), ("C4", g.contact_m[3]), ("C5", g.contact_m[4])];
    let trunk_side = side(&g.cog_m[1]);
    for (name, p) in trunk {
        if side(&p) != trunk_side {
            violations.push(format!("{name} of the trunk lies on the other side of the lumbar joint"));
        }
    }
    for (name, p) in legs {
        if side(&p) != -trunk_side {
            violations.push(format!("{name} of the legs lies over the trunk"));
        }
    }
    // contact points below (or level with) the centre of gravity
    for i in 0..5 {
        if g.contact_m[i].y > g.cog_m[i].y {
            violations.push(format!("C{} lies above the centre of gravity of the {}", i + 1, SEGMENTS[i]));
        }
    }
    violations
}

#[test]
fn default_geometry_follows_the_posture() {
    let g = SemiSupineParameters::default().geometry;
    assert_eq!(g, Geometry::of_reading(GeometryReading::Posture));
    let violations = posture_violations(&g);
    assert!(violations.is_empty(), "{violations:#?}");
}

/// The all-positive reading puts the lumbar joint beyond the pelvis, the thighs and legs over
/// the abdomen and the pelvis contact above its centre of gravity.
#[test]
fn all_positive_reading_contradicts_the_posture() {
    let violations = posture_violations(&Geometry::of_reading(GeometryReading::AllPositive));
    println!("{violations:#?}");
    assert!(violations.iter().any(|v| v.starts_with("J2 lies outside")), "{violations:#?}");
    assert!(violations.iter().any(|v| v.contains("of the legs lies over the trunk")), "{violations:#?}");
    assert!(violations.iter().any(|v| v.starts_with("C3 lies above")), "{violations:#?}");
}

/// The magnitudes are Table 1's in both readings: only signs differ.
#[test]
fn readings_differ_in_sign_only() {
    let (a, b) = (Geometry::of_reading(GeometryReading::Posture), Geometry::of_reading(GeometryReading::AllPositive));
    let points = |g: &Geometry| g.cog_m.iter().chain(&g.joint_m).chain(&g.contact_m).copied().collect::<Vec<_>>();
    for (p, q) in points(&a).iter().zip(points(&b)) {
        assert_eq!(p.abs(), q, "{p} vs {q}");
    }
    assert_eq!(b.cog_m[0], Vector2::new(0.610, 0.108));
}

/// The direction of x is a convention: the mirror image (head and torso on −x, legs on +x)
/// has the same modes and vertical apparent mass, and the cross-axis apparent mass changes
/// sign only.
#[test]
fn mirrored_posture_has_the_same_dynamics() {
    let p = SemiSupineParameters::default();
    let mirror = |v: &Vector2<f64>| Vector2::new(-v.x, v.y);
    let g = &p.geometry;
    let mirrored = Geometry {
        cog_m: g.cog_m.map(|v| mirror(&v)),
        joint_m: g.joint_m.map(|v| mirror(&v)),
        contact_m: g.contact_m.map(|v| mirror(&v)),
    };
    let a = SemiSupineHuman::new(&p).unwrap();
    let b = SemiSupineHuman::new(&SemiSupineParameters { geometry: mirrored, ..p.clone() }).unwrap();
    for (ma, mb) in a.modes.iter().zip(&b.modes) {
        assert!((ma.frequency_hz / mb.frequency_hz - 1.0).abs() < 1e-9, "{} vs {}", ma.frequency_hz, mb.frequency_hz);
    }
    let (fx, fz) = (a.state_space.output_index("support_Fx").unwrap(), a.state_space.output_index("support_Fz").unwrap());
    for f in [3.0, 7.85, 9.1] {
        let (ha, hb) = (a.state_space.frequency_response(f).unwrap(), b.state_space.frequency_response(f).unwrap());
        assert!((ha[(fz, 1)] - hb[(fz, 1)]).norm() < 1e-9 * ha[(fz, 1)].norm());
        assert!((ha[(fx, 1)] + hb[(fx, 1)]).norm() < 1e-9 * ha[(fx, 1)].norm());
    }
}
