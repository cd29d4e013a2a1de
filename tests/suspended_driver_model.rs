//! SuspendedDriver (Gągorowski): the assembled driver against the paper's Tables 1–8, its
//! static loads, modes and seat transmissibility.

use seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
use seated_human::models::suspended_driver::{self as driver, SuspendedDriverParameters, ELEMENT_ENDS, MASSES_KG};
use seated_human::numerics::modal::undamped_modes;

/// Gągorowski, Table 1: "Total mass M = 85" kg.
#[test]
fn table_1_masses_sum_to_the_printed_total() {
    let total = driver::driver_mass_kg();
    println!("Σ Table 1 = {total} kg (printed 85)");
    assert!((total - 85.0).abs() < 1e-9, "{total}");
    let a = driver::assembly(&SuspendedDriverParameters::default());
    assert_eq!(a.bodies.len(), 15, "14 human masses and the seat frame");
    for (b, m) in a.bodies.iter().zip(MASSES_KG) {
        assert_eq!(b.mass_kg, m);
    }
}

/// Every table element is in the assembly with its printed value, between the masses its
/// table names (a few spot checks of the printed rows, typed from the paper here).
#[test]
fn tables_3_to_8_elements_are_in_the_assembly() {
    let a = driver::assembly(&SuspendedDriverParameters::default());
    assert_eq!(a.springs.len(), 27 + 2, "k1 … k27, suspension, cushion");
    assert_eq!(a.dampers.len(), 27 + 2);
    // (index, k, c, lower, upper) from Tables 3–8
    let printed = [
        (1, 86520.0, 217.0, "L3", "upper_torso"),
        (4, 92000.0, 102.0, "L4", "L3"),
        (6, 70000.0, 111.0, "L5", "L4"),
        (8, 55760.0, 126.0, "sacrum", "L5"),
        (9, 106120.0, 70.0, "L3", "upper_torso"),
        (10, 72540.0, 90.0, "abdominal_3", "upper_torso"),
        (14, 24000.0, 95.0, "abdominal_5", "abdominal_4"),
        (16, 33000.0, 72.0, "pelvis_thigh", "abdominal_5"),
        (19, 89940.0, 275.0, "abdominal_3", "upper_torso"),
        (24, 67966.0, 150.0, "abdominal_5", "abdominal_4"),
        (27, 58000.0, 240.0, "pelvis_thigh", "abdominal_5"),
    ];
    let name = |anchor| match anchor {
        seated_human::mechanics::multibody::Anchor::Body(i) => a.bodies[i].name.clone(),
        other => format!("{other:?}"),
    };
    for (i, k, c, lower, upper) in printed {
        let s = &a.springs[i - 1];
        let d = &a.dampers[i - 1];
        assert_eq!((s.axial_n_per_m, d.axial_n_s_per_m), (k, c), "k{i}/c{i}");
        assert_eq!((name(s.geometry.a), name(s.geometry.b)), (lower.to_string(), upper.to_string()), "k{i} ends");
        assert_eq!((name(d.geometry.a), name(d.geometry.b)), (lower.to_string(), upper.to_string()), "c{i} ends");
    }
    // the summed vertical stiffness across each level equals the table sums
    let level = |lower: usize, upper: usize| -> f64 {
        (0..27).filter(|&e| ELEMENT_ENDS[e] == (lower, upper)).map(|e| driver::STIFFNESSES_N_PER_M[e]).sum()
    };
    assert_eq!(level(driver::L3, driver::UPPER_TORSO), 86520.0 * 2.0 + 106120.0);
    assert_eq!(level(driver::ABDOMINAL_3, driver::UPPER_TORSO), 72540.0 + 54600.0 + 2.0 * 89940.0);
    assert_eq!(level(driver::PELVIS, driver::ABDOMINAL_5), 33000.0 + 28800.0 + 58000.0);
}

#[test]
fn static_loads_are_the_weights_carried() {
    let p = SuspendedDriverParameters::default();
    let ss = driver::state_space(&p).unwrap();
    let floor = ss.output_offset[ss.output_index("floor_Fz").unwrap()];
    let cushion = ss.output_offset[ss.output_index("cushion_Fz").unwrap()];
    let expected_floor = (85.0 + p.seat_mass_kg) * GRAVITY_M_PER_S2;
    let expected_cushion = (85.0 - 9.69) * GRAVITY_M_PER_S2;
    assert!((floor / expected_floor - 1.0).abs() < 1e-10, "floor {floor} vs {expected_floor}");
    assert!((cushion / expected_cushion - 1.0).abs() < 1e-10, "cushion {cushion} vs {expected_cushion}");
    // a rigid floor motion at very low frequency carries everything along (transmissibility 1)
    let h = ss.frequency_response(0.01).unwrap();
    for name in ["seat_az", "pelvis_az", "L5_az", "L4_az", "L3_az", "head_az"] {
        let t = h[(ss.output_index(name).unwrap(), 0)].norm();
        assert!((t - 1.0).abs() < 1e-3, "{name}: |T(0.01 Hz)| = {t}");
    }
    // floor force per floor acceleration at low frequency: all the moving mass
    let am = h[(ss.output_index("floor_Fz").unwrap(), 0)].norm();
    assert!((am / (85.0 + p.seat_mass_kg) - 1.0).abs() < 1e-3, "apparent mass {am}");
}

/// Natural frequencies of driver and seat (the paper prints none): the seat mode on the
/// suspension lies a little below √(k / m_carried) (a rigid driver); the body modes are
/// well above it. Values reported in docs/models/suspended_driver.md.
#[test]
fn modes_of_driver_and_seat() {
    for k in [7000.0, 15000.0, 24000.0] {
        let p = SuspendedDriverParameters { seat_stiffness_n_per_m: k, ..Default::default() };
        let r = driver::assembly(&p).reduce().unwrap();
        assert_eq!(r.kinematics.mass.nrows(), 6, "six vertical degrees of freedom");
        let modes = undamped_modes(&r.kinematics.mass, &r.stiffness).unwrap();
        let rigid = (k / (driver::seated_mass_kg() + p.seat_mass_kg)).sqrt() / std::f64::consts::TAU;
        println!("k = {k} N/m: f = {:?} Hz (rigid driver on the spring {rigid:.3} Hz)", modes.natural_frequencies_hz);
        // the cushion and spine in series lower the seat mode below the rigid-driver value
        let ratio = modes.natural_frequencies_hz[0] / rigid;
        assert!(ratio > 0.85 && ratio < 1.0, "f1 / rigid = {ratio}");
        assert!(modes.natural_frequencies_hz[1] > 2.0 * modes.natural_frequencies_hz[0]);
    }
    let p = SuspendedDriverParameters::default();
    let ss = driver::state_space(&p).unwrap();
    let grid = seated_human::analysis::frf::log_grid(0.5, 20.0, 400).unwrap();
    for name in ["seat_az", "pelvis_az", "L3_az", "head_az"] {
        let o = ss.output_index(name).unwrap();
        let (mut fmax, mut tmax) = (0.0, 0.0);
        for &f in &grid {
            let t = ss.frequency_response(f).unwrap()[(o, 0)].norm();
            if t > tmax {
                (fmax, tmax) = (f, t);
            }
        }
        println!("{name}: transmissibility peak {tmax:.3} at {fmax:.2} Hz");
        assert!(tmax > 1.0 && fmax < 3.0, "{name}: the suspension resonance dominates");
    }
}
