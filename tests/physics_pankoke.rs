//! Physics of the seated-human model against Pankoke et al. (tables and trends it prints) and
//! against mechanics (equilibrium, low-frequency limit).

use seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
use seated_human::models::seated_human::linear::{TABLE3_FREQUENCIES_HZ, Character, TABLE3_CHARACTERS};
use seated_human::models::seated_human::verification::{segment_response, TABLE5};
use seated_human::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters, OUTPUTS};

fn subject(mass_kg: f64, height_m: f64, posture: Posture) -> SeatedHuman {
    let p = SeatedHumanParameters { body_height_m: height_m, body_mass_kg: mass_kg, posture, ..Default::default() };
    SeatedHuman::new(&p).expect("model assembles")
}

fn output(name: &str) -> usize {
    OUTPUTS.iter().position(|n| *n == name).unwrap()
}

/// Apparent mass (seat + feet vertical force per vertical seat acceleration, feet on the
/// seat) at a frequency, complex.
fn apparent_mass(model: &SeatedHuman, f_hz: f64) -> nalgebra::Complex<f64> {
    let h = model.linear.state_space.frequency_response(f_hz).expect("regular at this frequency");
    h[(output("seat_Fz"), 1)] + h[(output("feet_Fz"), 1)]
}

fn peak(model: &SeatedHuman, f: impl Fn(&SeatedHuman, f64) -> f64) -> (f64, f64) {
    let mut best = (0.0, 0.0);
    let mut freq = 1.0;
    while freq < 15.0 {
        let v = f(model, freq);
        if v > best.1 {
            best = (freq, v);
        }
        freq *= 1.002;
    }
    best
}

#[test]
fn static_support_forces_carry_the_body_weight() {
    for posture in Posture::ALL {
        let m = subject(82.0, 1.76, posture);
        let total = m.static_output("seat_Fz").unwrap() + m.static_output("feet_Fz").unwrap();
        let weight = m.linear.total_mass_kg * GRAVITY_M_PER_S2;
        assert!((total / weight - 1.0).abs() < 1e-3, "{posture:?}: {total} N vs weight {weight} N");
        let fx = m.static_output("seat_Fx").unwrap() + m.static_output("feet_Fx").unwrap();
        assert!(fx.abs() < 1e-6 * weight, "horizontal support forces balance: {fx}");
        assert!((m.linear.total_mass_kg - 82.0).abs() < 1e-9, "scaled masses add up to the body mass");
    }
}

#[test]
fn static_lumbar_compression_is_the_upper_body_weight_plus_the_muscle_force() {
    // Physically plausible: more than the weight above L5/S1, less than weight + 2 F.
    let m = subject(82.0, 1.76, Posture::Standard);
    let fc = m.static_output("L5S1_Fc").unwrap();
    let scale = seated_human::models::seated_human::assembly::Scaling::of(1.76, 82.0);
    let muscle = 218.0 * scale.force();
    let upper_mass: f64 = (4.42 + 0.88 + 18.0 + 6.67 + 2.74 + 0.17) * scale.mass; // without viscera
    let upper_weight = upper_mass * GRAVITY_M_PER_S2;
    assert!(fc > upper_weight && fc < upper_weight + 8.0 * scale.mass * GRAVITY_M_PER_S2 + 2.0 * muscle, "L5/S1 compression {fc} N");
    // The upper levels carry the weight above them plus the muscle force too.
    for level in ["L3L4_Fc", "L4L5_Fc"] {
        let f = m.static_output(level).unwrap();
        assert!(f > 0.6 * upper_weight && f < upper_weight + 8.0 * scale.mass * GRAVITY_M_PER_S2 + 2.0 * muscle, "{level} {f} N");
    }
    // F and M hold torso and pelvis level (section 2.2 of Pankoke et al.).
    assert!(m.diagnostics.static_torso_pitch_rad.abs() < 1f64.to_radians());
    assert!(m.diagnostics.static_pelvis_pitch_rad.abs() < 1f64.to_radians());
}

#[test]
fn modes_match_table3_by_character_within_ten_percent() {
    let m = subject(82.0, 1.76, Posture::Standard);
    let mut report = String::new();
    let mut worst: f64 = 0.0;
    for (t, f_ref) in TABLE3_FREQUENCIES_HZ.iter().enumerate() {
        let i = m.diagnostics.table3_match[t].unwrap_or_else(|| panic!("no mode of the character of Table 3 mode {}", t + 1));
        assert_eq!(m.diagnostics.characters[i], TABLE3_CHARACTERS[t].0);
        let err = m.linear.modes[i].frequency_hz / f_ref - 1.0;
        worst = worst.max(err.abs());
        report += &format!("mode {}: {:.3} Hz vs {f_ref} Hz ({:+.1} %) {}\n", t + 1, m.linear.modes[i].frequency_hz, err * 100.0, m.linear.modes[i].description);
    }
    println!("{report}");
    assert!(worst <= 0.10, "worst Table 3 error {:.1} %\n{report}", worst * 100.0);
    // The matched modes carry the Table 3 damping ratios.
    for t in 0..8 {
        let i = m.diagnostics.table3_match[t].unwrap();
        assert_eq!(m.linear.modes[i].damping_ratio, SeatedHumanParameters::default().damping.table3[t]);
    }
    // Character checks on where the kinetic energy sits.
    let share = |i: usize, names: &[&str]| m.linear.modes[i].kinetic_energy_shares.iter().filter(|(n, _)| names.contains(&n.as_str())).map(|(_, s)| s).sum::<f64>();
    let shoulder = m.diagnostics.table3_match[4].unwrap();
    assert!(share(shoulder, &["upper_arm", "forearm"]) > 0.45);
    for t in [5, 6] {
        let i = m.diagnostics.table3_match[t].unwrap();
        assert!(share(i, &["viscera_upper", "viscera_middle", "viscera_lower"]) > 0.45, "mode {}", t + 1);
    }
    let first = m.diagnostics.table3_match[0].unwrap();
    assert!(share(first, &["torso", "head", "neck", "upper_arm", "forearm"]) > 0.8, "first spinal bending mode moves the upper body");
    assert!(matches!(m.diagnostics.characters[first], Character::SpinalBending));
}

#[test]
fn apparent_mass_tends_to_the_total_mass_at_low_frequency() {
    for posture in Posture::ALL {
        let m = subject(82.0, 1.76, posture);
        let am = apparent_mass(&m, 0.1).norm();
        assert!((am / m.linear.total_mass_kg - 1.0).abs() < 0.01, "{posture:?}: |M(0.1 Hz)| = {am} kg vs {} kg", m.linear.total_mass_kg);
    }
}

#[test]
fn table5_spinal_segment_main_movements_within_twenty_percent() {
    for row in TABLE5 {
        let r = segment_response(row.case, &SeatedHumanParameters::default(), &Default::default());
        let model = [r.0, r.1, r.2];
        let measured = [row.measured.0, row.measured.1, row.measured.2];
        let err = model[row.main] / measured[row.main] - 1.0;
        println!("{:?} ({}): z {:.3} mm, x {:.3} mm, pitch {:.2}°; measured {:?}; main error {:+.1} %", row.case, row.source, r.0, r.1, r.2, row.measured, err * 100.0);
        assert!(err.abs() <= 0.20, "{:?}: main movement {} vs {}", row.case, model[row.main], measured[row.main]);
    }
}

#[test]
fn heavier_subject_has_lower_and_higher_apparent_mass_peak() {
    // Figure 10 of Pankoke et al.: persons 403 (47.2 kg), 176 (82.0 kg), 402 (103.0 kg).
    let peaks: Vec<(f64, f64)> = [47.2, 82.0, 103.0].iter().map(|&kg| peak(&subject(kg, 1.76, Posture::Standard), |m, f| apparent_mass(m, f).norm())).collect();
    println!("apparent-mass peaks (Hz, kg): {peaks:?}");
    assert!(peaks[0].0 > peaks[1].0 && peaks[1].0 > peaks[2].0, "peak frequency falls with mass");
    assert!(peaks[0].1 < peaks[1].1 && peaks[1].1 < peaks[2].1, "peak modulus rises with mass");
    // Main resonance of the seated human, about 4–6 Hz, peak 1.2–1.8 × the static mass.
    assert!(peaks[1].0 > 3.5 && peaks[1].0 < 6.0, "{:?}", peaks[1]);
}

/// Driving-point impedance at the seat pan (seat force per seat velocity): the input
/// impedance the paper compares with measurements (force plate under the buttocks).
fn impedance_peak(m: &SeatedHuman) -> (f64, f64) {
    peak(m, |m, f| {
        let h = m.linear.state_space.frequency_response(f).expect("regular");
        h[(output("seat_Fz"), 1)].norm() * 2.0 * std::f64::consts::PI * f
    })
}

#[test]
fn posture_trends_of_the_impedance_peak() {
    let standard = impedance_peak(&subject(82.0, 1.76, Posture::Standard));
    let bent = impedance_peak(&subject(82.0, 1.76, Posture::BentForward));
    let relaxed = impedance_peak(&subject(82.0, 1.76, Posture::Relaxed));
    println!("impedance peaks (Hz, N·s/m): standard {standard:?}, bent forward {bent:?}, relaxed {relaxed:?}");
    assert!(bent.0 > standard.0, "bent forward: higher in frequency");
    assert!(bent.1 > standard.1, "bent forward: higher in modulus");
    assert!(relaxed.1 < standard.1, "relaxed: lower modulus");
}
