//! How far the paper's L3/L4 peak-to-peak values (section 3) are reachable with the lumbar
//! disc stiffnesses of the literature it cites: the L3 impulse over the corners and middle
//! of the documented ranges (parameters.rs) of axial 0.7–2.5 MN/m, shear 100–200 N/mm and
//! rotary 1.5–3 N·m/deg stiffness. the paper's shear lies inside the range spanned; its
//! axial and rotation values do not (docs/models/sagittal_spine.md discusses why).

use seated_human::models::sagittal_spine::parameters::*;
use seated_human::models::sagittal_spine::*;
use seated_human::numerics::dormand_prince::Tolerances;

fn peak_to_peak(v: impl Iterator<Item = f64>) -> f64 {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)));
    hi - lo
}

#[test]
fn the_seeds_shear_is_within_the_literature_range_its_axial_and_rotation_are_not() {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for axial in [0.7e6, 1.5e6, 2.5e6] {
        for shear in [1.0e5, 1.5e5, 2.0e5] {
            for rotary_deg in [1.5, 2.0, 3.0] {
                let mut p = SagittalSpineParameters::default();
                for j in 0..JOINTS - 1 {
                    p.joints[j] = JointParameters::stiffness_proportional(axial, shear, rotary_deg * 180.0 / std::f64::consts::PI, DISC_DAMPING_TIME_CONSTANT_S);
                }
                let model = SagittalSpine::new(p).unwrap();
                let start = model.with_anterior_velocity(L3, 1.8414);
                let tolerances = Tolerances { relative: 1e-7, absolute: 1e-9, max_step_s: 1e-3 };
                let (states, _) = simulate(&model, &start, 0.3, 1e-4, tolerances, |_| VehicleMotion::default()).unwrap();
                let q = JOINT_Q + 3 * L3L4;
                let pp = [
                    peak_to_peak(states.iter().map(|s| s[q])) * 1e3,
                    peak_to_peak(states.iter().map(|s| s[q + 1])) * 1e3,
                    peak_to_peak(states.iter().map(|s| s[q + 2])).to_degrees(),
                ];
                eprintln!("k_a {axial:e} N/m, k_s {shear:e} N/m, k_r {rotary_deg} N·m/deg: axial {:.3} mm, shear {:.3} mm, rotation {:.3}°", pp[0], pp[1], pp[2]);
                for i in 0..3 {
                    lo[i] = lo[i].min(pp[i]);
                    hi[i] = hi[i].max(pp[i]);
                }
            }
        }
    }
    eprintln!("ranges: axial {:.3}–{:.3} mm (seed 0.7), shear {:.3}–{:.3} mm (seed 3.5), rotation {:.3}–{:.3}° (seed 1.8)", lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
    assert!(lo[1] <= 3.5 && 3.5 <= hi[1], "paper shear 3.5 mm outside {:.3}–{:.3} mm", lo[1], hi[1]);
    assert!(hi[0] < 0.7, "the paper's axial 0.7 mm is now reachable (max {:.3} mm): update the documentation", hi[0]);
    assert!(lo[2] > 1.8, "the paper's rotation 1.8° is now reachable (min {:.3}°): update the documentation", lo[2]);
}
