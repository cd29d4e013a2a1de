//! Govindan et al.: natural frequencies, effective modal masses (section 5, Fig. 8), vertical
//! apparent mass (section 3, Fig. 3a) and transmissibilities (Fig. 5) of the model with
//! the published parameters, against the numbers the paper prints. Each test prints the
//! comparison it makes (`cargo test --test semi_supine_response -- --nocapture`), for the
//! default posture reading of the Table 1 signs and, side by side, the all-positive one.

use seated_human::analysis::frf::{self, FrfSpec};
use seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
use seated_human::models::semi_supine::{Geometry, GeometryReading, LeverArmUnit, SemiSupineHuman, SemiSupineParameters};

fn published() -> SemiSupineHuman {
    SemiSupineHuman::new(&SemiSupineParameters::default()).unwrap()
}

fn reading(reading: GeometryReading) -> SemiSupineHuman {
    SemiSupineHuman::new(&SemiSupineParameters { geometry: Geometry::of_reading(reading), ..SemiSupineParameters::default() }).unwrap()
}

const READINGS: [GeometryReading; 2] = [GeometryReading::Posture, GeometryReading::AllPositive];

fn relative_error(model: f64, paper: f64) -> f64 {
    (model - paper) / paper
}

/// Local maxima of |H| of each spec on a linear 0.01 Hz grid within 0.5–20 Hz: (frequency,
/// modulus), one factorisation per frequency for all specs.
fn local_maxima(model: &SemiSupineHuman, specs: &[FrfSpec]) -> Vec<Vec<(f64, f64)>> {
    let grid = frf::linear_grid(0.5, 20.0, 1951).unwrap();
    let responses = frf::frequency_responses(&model.state_space, specs, &grid).unwrap();
    responses
        .iter()
        .map(|r| {
            let m = r.modulus();
            (1..m.len() - 1).filter(|&i| m[i] > m[i - 1] && m[i] >= m[i + 1]).map(|i| (grid[i], m[i])).collect()
        })
        .collect()
}

fn highest(maxima: &[(f64, f64)]) -> (f64, f64) {
    maxima.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap()
}

/// Section 3: "The primary resonance peak in the predicted normalized modulus of vertical
/// apparent mass is obtained at 7.85 Hz". Tolerance 1 %. Section 2.2: the normalised
/// apparent mass rises from 1 (static) to "nearly 1.5 at resonance" (the model slightly
/// under-predicts the target peak): the peak must lie within 1.3–1.5.
#[test]
fn vertical_apparent_mass_peaks_at_7_85_hz() {
    for r in READINGS {
        let model = reading(r);
        let peak = model.vertical_apparent_mass_peak().unwrap();
        let normalised = peak.modulus / model.total_mass_kg();
        let error = relative_error(peak.frequency_hz, 7.85);
        println!("{r:?}: apparent-mass peak {:.3} Hz (paper 7.85 Hz, error {:+.2} %), normalised modulus {normalised:.3}", peak.frequency_hz, 100.0 * error);
        assert!(error.abs() < 0.01, "{r:?}: peak at {} Hz", peak.frequency_hz);
        assert!((1.3..1.5).contains(&normalised), "{r:?}: normalised peak {normalised}");
    }

    // the literal SI reading of the tables does not give the published peak
    let metre = SemiSupineHuman::new(&SemiSupineParameters { lever_arm_unit: LeverArmUnit::Metre, ..SemiSupineParameters::default() }).unwrap();
    let peak_si = metre.vertical_apparent_mass_peak().unwrap();
    println!("lever arms in metres: peak {:.3} Hz (error {:+.2} %)", peak_si.frequency_hz, 100.0 * relative_error(peak_si.frequency_hz, 7.85));
    assert!(relative_error(peak_si.frequency_hz, 7.85).abs() > 0.05);
}

/// At low frequency the body moves with the support: apparent mass = supported mass (the
/// normalised apparent mass is 1 "at the static condition", section 2.2); the static
/// support force is the weight. Tolerance 0.1 % at 0.05 Hz.
#[test]
fn low_frequency_apparent_mass_is_the_supported_mass() {
    let model = published();
    let h = model.state_space.frequency_response(0.05).unwrap();
    let fz = model.state_space.output_index("support_Fz").unwrap();
    let am = h[(fz, 1)];
    let m = model.total_mass_kg();
    println!("apparent mass at 0.05 Hz: {:.4} kg ({:+.4} % of {m:.3} kg), phase {:.3}°", am.norm(), 100.0 * (am.norm() / m - 1.0), am.im.atan2(am.re).to_degrees());
    assert!((am.norm() / m - 1.0).abs() < 1e-3, "{am}");
    assert!((model.total_mass_kg() - 66.4).abs() < 0.01);
    let weight = m * GRAVITY_M_PER_S2;
    let static_fz = model.static_output("support_Fz").unwrap();
    assert!((static_fz / weight - 1.0).abs() < 1e-9, "{static_fz} vs {weight}");
    let contacts: f64 = ["head", "torso", "pelvis", "thighs", "legs"].iter().map(|s| model.static_output(&format!("{s}_contact_Fz")).unwrap()).sum();
    assert!((contacts / weight - 1.0).abs() < 1e-9, "tissue forces {contacts} vs weight {weight}");
}

/// Section 5: "ten low frequencies (0.1–20 Hz) vibration modes"; "The first vertical mode is
/// witnessed at 8.611 Hz with an in-phase motion of the torso and head. The second resonance
/// mode is obtained at 8.822 Hz involve vertical motion of leg". The first vertical mode is
/// the first mode whose largest effective mass (equation 31, per coordinate) is vertical.
/// Tolerances: 1 % for 8.611 Hz, 3 % for 8.822 Hz. The legs' vertical motion lies in these
/// two modes (at least 80 % of its per-coordinate effective mass within 20 Hz): in the
/// all-positive reading the second is a legs mode, in the posture reading the legs and torso
/// modes, 37 mHz apart, mix and both are torso-dominated. The first horizontal modes (paper
/// 1.586, 3.347, 5.327 Hz) are printed for the record; neither reading reproduces all three
/// (see docs/models/semi_supine.md).
#[test]
fn ten_modes_below_20_hz_and_the_first_vertical_modes() {
    for r in READINGS {
        let model = reading(r);
        println!("{r:?}:");
        for m in &model.modes {
            println!(
                "mode {:2} {:9.3} Hz  Meff x {:6.2} kg  z {:6.2} kg  {}",
                m.index, m.frequency_hz, m.effective_mass_x_kg, m.effective_mass_z_kg, m.description
            );
        }
        let in_range = model.modes_in_analysis_range().count();
        assert_eq!(in_range, 10, "{r:?}: modes within 0.1–20 Hz");
        let vertical: Vec<_> = model.modes.iter().filter(|m| m.description.starts_with("vertical")).collect();
        let (first, second) = (vertical[0], vertical[1]);
        println!(
            "first vertical mode {:.3} Hz (paper 8.611, {:+.2} %), second {:.3} Hz (paper 8.822, {:+.2} %)",
            first.frequency_hz,
            100.0 * relative_error(first.frequency_hz, 8.611),
            second.frequency_hz,
            100.0 * relative_error(second.frequency_hz, 8.822)
        );
        assert!(relative_error(first.frequency_hz, 8.611).abs() < 0.01, "{r:?}");
        assert!(first.description.ends_with("torso"), "{r:?}: {}", first.description);
        let head_z = first.effective_mass_per_coordinate[1];
        assert!(head_z > 0.0, "head moves with the torso in the first vertical mode");
        assert!(relative_error(second.frequency_hz, 8.822).abs() < 0.03, "{r:?}");
        const LEGS_Z: usize = 13;
        let legs_z = |m: &seated_human::models::semi_supine::Mode| m.effective_mass_per_coordinate[LEGS_Z];
        let legs_total: f64 = model.modes_in_analysis_range().map(legs_z).sum();
        let legs_share = (legs_z(first) + legs_z(second)) / legs_total;
        println!("legs vertical effective mass in these two modes: {:.0} %", 100.0 * legs_share);
        assert!(legs_share > 0.8, "{r:?}: {legs_share}");
        for (i, paper) in [1.586, 3.347, 5.327].iter().enumerate() {
            let f = model.modes[i].frequency_hz;
            println!("mode {} {:.3} Hz vs paper {paper} Hz ({:+.1} %)", i + 1, f, 100.0 * relative_error(f, *paper));
        }
    }
}

/// Section 5 / Fig. 8: "The horizontal DOF (xi) has higher contribution up to the fourth
/// mode and later vertical DOF (zi)"; "In the first four horizontal modes, thigh, torso, leg,
/// and pelvis, respectively have a major contribution". The effective masses of all modes add
/// up to the mass moved by a rigid support translation (the body mass, each direction).
#[test]
fn effective_modal_masses() {
    for r in READINGS {
        println!("{r:?}:");
        effective_modal_masses_of(&reading(r));
    }
}

fn effective_modal_masses_of(model: &SemiSupineHuman) {
    let m = model.total_mass_kg();
    let sum_x: f64 = model.modes.iter().map(|m| m.effective_mass_x_kg).sum();
    let sum_z: f64 = model.modes.iter().map(|m| m.effective_mass_z_kg).sum();
    assert!((sum_x / m - 1.0).abs() < 1e-9 && (sum_z / m - 1.0).abs() < 1e-9, "{sum_x} {sum_z} vs {m}");
    let first_vertical = model.modes.iter().position(|m| m.description.starts_with("vertical")).unwrap();
    for mode in &model.modes[..first_vertical] {
        assert!(mode.description.starts_with("horizontal"), "{}", mode.description);
        assert!(mode.effective_mass_x_kg > mode.effective_mass_z_kg, "mode {}", mode.index);
    }
    println!("horizontal modes below the first vertical one: {first_vertical} (paper: 4)");
    assert!(first_vertical >= 3);
    assert!(model.modes[0].description.ends_with("thighs"), "{}", model.modes[0].description);
    assert!(model.modes[1].description.ends_with("torso"), "{}", model.modes[1].description);
    // the mode with the largest vertical effective mass is a torso mode at the paper's first
    // vertical frequency 8.611 Hz (1 %): the first (all-positive) or second (posture, the
    // legs and torso modes mixed) vertical mode
    let largest_z = model.modes.iter().max_by(|a, b| a.effective_mass_z_kg.total_cmp(&b.effective_mass_z_kg)).unwrap();
    println!("largest vertical effective mass: mode {} at {:.3} Hz ({:.2} kg)", largest_z.index, largest_z.frequency_hz, largest_z.effective_mass_z_kg);
    assert!(largest_z.description == "vertical: torso", "{}", largest_z.description);
    assert!(relative_error(largest_z.frequency_hz, 8.611).abs() < 0.01, "{}", largest_z.frequency_hz);
    // ten modes carry (nearly) all the vertical mass: the pitch modes above 20 Hz next to nothing
    let z_in_range: f64 = model.modes_in_analysis_range().map(|m| m.effective_mass_z_kg).sum();
    println!("vertical effective mass of the ten modes within 20 Hz: {:.2} kg of {m:.2} kg", z_in_range);
    assert!(z_in_range / m > 0.99);
}

/// Fig. 5 as described in section 3: the torso's vertical transmissibility peaks "around
/// 8.0 Hz" (7.5–8.5 Hz accepted); the head's horizontal transmissibility is the highest, with
/// "one [peak] below 5.0 Hz and second around 10.0 Hz" (9–11 Hz accepted); the torso's
/// horizontal peak "at 10.0 Hz" (9–11 Hz accepted). "The pelvis and thigh represented quite
/// similar vertical transmissibility with a peak around 13.0–15.0 Hz": the all-positive
/// reading has a pelvis peak there, the posture reading at 11.85 Hz (thighs 10.72 Hz; not
/// asserted, see docs/models/semi_supine.md).
#[test]
fn transmissibility_peaks() {
    for r in READINGS {
        let model = reading(r);
        let names = ["torso_az", "pelvis_az", "head_ax", "torso_ax", "pelvis_ax", "thighs_ax", "legs_ax", "thighs_az"];
        let specs: Vec<FrfSpec> = names.iter().map(|o| FrfSpec::new(o, "1", "", &[o], "support_az")).collect();
        let maxima = local_maxima(&model, &specs);
        let (torso_z, pelvis_z, head_x, torso_x) = (highest(&maxima[0]), &maxima[1], &maxima[2], highest(&maxima[3]));
        println!("{r:?}: torso z {torso_z:?}, pelvis z {pelvis_z:?}, thighs z {:?}, head x {head_x:?}, torso x {torso_x:?}", maxima[7]);
        assert!((7.5..8.5).contains(&torso_z.0), "{r:?}: {torso_z:?}");
        assert!(head_x.iter().any(|p| p.0 < 5.0) && head_x.iter().any(|p| (9.0..11.0).contains(&p.0)), "{r:?}: {head_x:?}");
        assert!((9.0..11.0).contains(&torso_x.0), "{r:?}: {torso_x:?}");
        let head_x_max = highest(head_x).1;
        for (name, m) in names.iter().zip(&maxima).skip(3).take(4) {
            assert!(head_x_max > highest(m).1, "{r:?}: head {head_x_max} vs {name} {:?}", highest(m));
        }
        if r == GeometryReading::AllPositive {
            assert!(pelvis_z.iter().any(|p| (13.0..15.0).contains(&p.0)), "{pelvis_z:?}");
        }
    }
}

/// Section 3, cross-axis apparent mass (Fig. 3b): the model "has precisely captured the first
/// two peaks": the primary at 9.11 Hz, a secondary at 4.42 Hz (the experiment's third peak
/// near 14–16 Hz came from the platform and is "not acquired in the simulated response").
/// The posture reading has exactly these two maxima within 0.5–20 Hz, the higher one in
/// frequency the larger, the secondary within 5 % of 4.42 Hz (4.26 Hz, −3.6 %; the primary
/// at 8.09 Hz, −11 %, is printed). The all-positive reading has three maxima, the largest
/// at 3.49 Hz: it does not show the paper's shape.
#[test]
fn cross_axis_apparent_mass_peaks() {
    let spec = [SemiSupineHuman::cross_axis_apparent_mass_spec()];
    for r in READINGS {
        let maxima = local_maxima(&reading(r), &spec).remove(0);
        println!("{r:?}: cross-axis apparent mass maxima {maxima:?} (paper 4.42 Hz secondary, 9.11 Hz primary)");
        let paper_shape = maxima.len() == 2 && maxima[1].1 > maxima[0].1;
        match r {
            GeometryReading::Posture => {
                assert!(paper_shape, "{maxima:?}");
                let (secondary, primary) = (maxima[0].0, maxima[1].0);
                println!("secondary {:+.1} %, primary {:+.1} %", 100.0 * relative_error(secondary, 4.42), 100.0 * relative_error(primary, 9.11));
                assert!(relative_error(secondary, 4.42).abs() < 0.05, "{secondary}");
            }
            GeometryReading::AllPositive => assert!(!paper_shape, "{maxima:?}"),
        }
    }
}

/// No output depends directly on an input (the modelDescription declares no dependencies).
#[test]
fn outputs_have_no_direct_feedthrough() {
    let model = published();
    assert!(model.state_space.d.amax() == 0.0, "{}", model.state_space.d);
}
