//! Optional model elements found by the calibration, in the model core: the support contact
//! (backrest/hands) books its elastic and damping forces with the support it acts on, not
//! with the seat pan; with it the support forces still balance inertia and weight.

use nalgebra::Complex;
use seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters, OUTPUTS};

fn output(name: &str) -> usize {
    OUTPUTS.iter().position(|n| *n == name).unwrap()
}

fn frf(m: &SeatedHuman, f_hz: f64, out: &str) -> Complex<f64> {
    m.linear.state_space.frequency_response(f_hz).unwrap()[(output(out), 1)]
}

/// A body held almost only by the support contact: the pelvis–seat tissue is made 10⁴ times
/// softer. The pan then carries (elastically and through damping) almost nothing.
#[test]
fn support_contact_damping_is_not_in_the_seat_pan_force() {
    let mut p = SeatedHumanParameters::default();
    p.stiffness.pelvis_seat_axial_n_per_m *= 1e-4;
    p.stiffness.pelvis_seat_perpendicular_n_per_m *= 1e-4;
    p.stiffness.pelvis_seat_torsional_nm_per_rad *= 1e-4;
    p.extensions.support_contact_n_per_m = 2.0e5;
    let m = SeatedHuman::new(&p).unwrap();
    for f in [1.0, 2.0, 4.0, 6.0, 10.0, 15.0] {
        let pan = frf(&m, f, "seat_Fz");
        let total = pan + frf(&m, f, "feet_Fz");
        // 1 % of the total: the pan spring is 1e-4 of its default, so its elastic force is
        // far smaller; a damping share of the contact booked with the pan would be of the
        // order of the total's imaginary part.
        assert!(pan.norm() < 0.01 * total.norm(), "{f} Hz: pan {pan}, total {total}");
    }
    // Static: the pan carries nothing beyond the soft tissue's share; seat + feet = weight.
    let w = m.linear.total_mass_kg * GRAVITY_M_PER_S2;
    let seat = m.static_output("seat_Fz").unwrap();
    let feet = m.static_output("feet_Fz").unwrap();
    assert!(((seat + feet) - w).abs() < 1e-3 * w, "{seat} + {feet} vs {w}");
}

/// Seat + feet (which includes the support contact) = Σ m·a + weight: at low frequency the
/// dynamic part tends to the total mass, with and without the contact, and the contact
/// leaves the static forces' sum unchanged.
#[test]
fn support_forces_balance_with_the_contact() {
    for k in [0.0, 5.0e3, 2.0e4] {
        let mut p = SeatedHumanParameters::default();
        p.extensions.support_contact_n_per_m = k;
        let m = SeatedHuman::new(&p).unwrap();
        let total = frf(&m, 0.05, "seat_Fz") + frf(&m, 0.05, "feet_Fz");
        assert!((total.re - m.linear.total_mass_kg).abs() < 2e-3 * m.linear.total_mass_kg && total.im.abs() < 0.02 * m.linear.total_mass_kg, "k {k}: {total}");
        let w = m.linear.total_mass_kg * GRAVITY_M_PER_S2;
        let sum = m.static_output("seat_Fz").unwrap() + m.static_output("feet_Fz").unwrap();
        assert!((sum - w).abs() < 1e-6 * w, "k {k}: {sum} vs {w}");
    }
}

fn with_cushion(kc: f64, cc: f64) -> SeatedHumanParameters {
    let mut p = SeatedHumanParameters::default();
    p.extensions.cushion_stiffness_n_per_m = kc;
    p.extensions.cushion_damping_ns_per_m = cc;
    p
}

/// Cushion off (stiffness 0) is the rigid-seat model, bit for bit, whatever the damping.
#[test]
fn cushion_off_is_the_rigid_seat_model() {
    let rigid = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap().linear.state_space;
    let off = SeatedHuman::new(&with_cushion(0.0, 600.0)).unwrap().linear.state_space;
    assert_eq!(rigid.a, off.a);
    assert_eq!(rigid.b, off.b);
    assert_eq!(rigid.c, off.c);
    assert_eq!(rigid.d, off.d);
    assert_eq!(rigid.output_offset, off.output_offset);
    let on = SeatedHuman::new(&with_cushion(1.2e5, 600.0)).unwrap().linear.state_space;
    assert_eq!(on.a.nrows(), rigid.a.nrows() + 1);
    // A cushion needs its damper (the top's deflection is a first-order state).
    assert!(SeatedHuman::new(&with_cushion(1.2e5, 0.0)).is_err());
}

/// Static forces are unchanged by the cushion (the loaded top sits where the rigid seat was).
#[test]
fn cushion_leaves_the_static_forces_unchanged() {
    let rigid = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let on = SeatedHuman::new(&with_cushion(1.2e5, 600.0)).unwrap();
    for name in OUTPUTS {
        assert_eq!(rigid.static_output(name), on.static_output(name), "{name}");
    }
}

/// Without modal damping, the cushion element is exactly the series connection of a massless
/// spring ∥ damper between the shaker and a rigid seat pan under the same body (whose feet
/// stay on the footrest, moving with the shaker): the pan acceleration a_t follows from
/// F(a_t, a_0) = (k_c + jωc_c)(a_t − a_0)/ω², an independent closed form.
#[test]
fn cushion_frf_is_the_series_connection() {
    let (kc, cc) = (1.2e5, 600.0);
    let mut undamped = SeatedHumanParameters::default();
    undamped.damping.table3 = [0.0; 8];
    undamped.damping.higher_modes = 0.0;
    let mut element = undamped.clone();
    element.extensions.cushion_stiffness_n_per_m = kc;
    element.extensions.cushion_damping_ns_per_m = cc;
    let mut split = undamped.clone();
    split.feet_on_seat = false;
    let element = SeatedHuman::new(&element).unwrap();
    let split = SeatedHuman::new(&split).unwrap();
    for f in [0.8, 1.7, 3.3, 5.1, 6.9, 9.3, 13.1, 17.7] {
        let w = 2.0 * std::f64::consts::PI * f;
        let kw = Complex::new(kc, w * cc) / (w * w);
        let h = split.linear.state_space.frequency_response(f).unwrap();
        let e = element.linear.state_space.frequency_response(f).unwrap();
        let fz = output("seat_Fz");
        let rho = -(kw + h[(fz, 3)]) / (h[(fz, 1)] - kw);
        for name in ["seat_Fz", "feet_Fz", "head_az", "L5S1_Fc", "pelvis_az"] {
            let o = output(name);
            let expected = h[(o, 1)] * rho + h[(o, 3)];
            let got = e[(o, 1)];
            assert!((got - expected).norm() <= 1e-7 * expected.norm().max(1e-3), "{f} Hz {name}: element {got}, series {expected}");
        }
    }
}

/// The calibration's fast FRF (extra states eliminated per frequency) equals the full
/// state-space FRF with the cushion and feet on a separate floor.
#[test]
fn fast_frf_handles_the_coupled_cushion_state() {
    for (feet_on_seat, top_mass_kg) in [(true, 0.0), (false, 0.0), (true, 3.0), (false, 3.0)] {
        let mut p = with_cushion(2.0e5, 900.0);
        p.feet_on_seat = feet_on_seat;
        p.extensions.cushion_mass_kg = top_mass_kg;
        let m = SeatedHuman::new(&p).unwrap();
        let ss = &m.linear.state_space;
        let outs: Vec<usize> = (0..OUTPUTS.len()).collect();
        let freqs = [0.5, 2.0, 4.5, 9.0, 20.0];
        let fast = seated_human::calibration::model::fast_frf(&m, &outs, &[1, 3], &freqs).unwrap();
        for (f, h) in freqs.iter().zip(&fast) {
            let full = ss.frequency_response(*f).unwrap();
            for o in outs.iter().copied() {
                for (c, i) in [1usize, 3].iter().enumerate() {
                    let (a, b) = (h[(o, c)], full[(o, *i)]);
                    assert!((a - b).norm() <= 1e-8 * b.norm().max(1e-6), "{f} Hz {} / input {i}: {a} vs {b}", OUTPUTS[o]);
                }
            }
        }
    }
}

/// The time response with the cushion (exact discretisation, as in the FMU) matches the FRF
/// of the model with the cushion: steady sine at 2, 4.5 and 9 Hz.
#[test]
fn cushion_time_response_matches_its_frf() {
    assert_time_response_matches_frf(&with_cushion(1.2e5, 600.0));
}

/// Steady sine at 2, 4.5 and 9 Hz on the seat, simulated by exact discretisation (as in the
/// FMU): the first harmonic of the dynamic outputs equals the FRF within 1 %.
fn assert_time_response_matches_frf(p: &SeatedHumanParameters) {
    use seated_human::numerics::discretisation::Simulator;
    let m = SeatedHuman::new(p).unwrap();
    for f in [2.0, 4.5, 9.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        let mut sim = Simulator::new(m.linear.state_space.clone()).unwrap();
        let h = 1e-3;
        let (t_settle, t_end) = (12.0, 16.0);
        let n = (t_end / h) as usize;
        let (mut s_sin, mut s_cos) = (vec![0.0; OUTPUTS.len()], vec![0.0; OUTPUTS.len()]);
        let mut count = 0.0;
        for i in 0..n {
            let t = i as f64 * h;
            let u0 = [0.0, (w * t).sin(), 0.0, 0.0];
            if t >= t_settle {
                let y = sim.output(&u0).unwrap();
                for o in 0..OUTPUTS.len() {
                    let dynamic = y[o] - m.static_output(OUTPUTS[o]).unwrap();
                    s_sin[o] += dynamic * (w * t).sin();
                    s_cos[o] += dynamic * (w * t).cos();
                }
                count += 1.0;
            }
            let u1 = [0.0, w * (w * t).cos(), 0.0, 0.0];
            let u2 = [0.0, -w * w * (w * t).sin(), 0.0, 0.0];
            sim.step(&u0, &u1, &u2, h).unwrap();
        }
        let frf = m.linear.state_space.frequency_response(f).unwrap();
        for name in ["seat_Fz", "feet_Fz", "head_az", "L5S1_Fc"] {
            let o = output(name);
            // y = Re(H e^{jωt}) = Re H sin… for a sine input: y = |H| sin(ωt + φ) = H.re sin + H.im cos.
            let measured = Complex::new(2.0 * s_sin[o] / count, 2.0 * s_cos[o] / count);
            let expected = frf[(o, 1)];
            eprintln!("{f} Hz {name}: time vs FRF {:.2e}", (measured - expected).norm() / expected.norm());
            assert!((measured - expected).norm() <= 0.01 * expected.norm(), "{f} Hz {name}: time {measured}, FRF {expected}");
        }
    }
}

/// With many frequencies the calibration's FRF comes from one Hessenberg reduction of the
/// state matrix; it equals the state space's own LU solve per frequency for every
/// posture, both foot supports and every optional element (cushion, disc dampers, support
/// contact) within 1e-9 of each output's largest response, from 0.05 Hz to beyond the hold's
/// highest image (4·500 Hz).
#[test]
fn fast_frf_from_the_hessenberg_sweep_equals_the_state_space_frf() {
    use seated_human::calibration::model::{fast_frf, SWEEP_FROM_FREQUENCIES};
    use seated_human::models::seated_human::Posture;
    // 0.05 Hz to 2.5 kHz, log-spaced, enough points for the sweep path
    let count = SWEEP_FROM_FREQUENCIES.max(100);
    let freqs: Vec<f64> = (0..count).map(|k| 0.05 * 5.0e4f64.powf(k as f64 / (count - 1) as f64)).collect();
    let outs: Vec<usize> = (0..OUTPUTS.len()).collect();
    for posture in [Posture::Standard, Posture::BentForward, Posture::Relaxed] {
        for feet_on_seat in [true, false] {
            let mut p = with_cushion(1.5e5, 700.0);
            p.posture = posture;
            p.feet_on_seat = feet_on_seat;
            p.extensions.disc_damping_ns_per_m = 300.0;
            p.extensions.support_contact_n_per_m = 4.0e4;
            let mut with_top_mass = p.clone();
            with_top_mass.extensions.cushion_mass_kg = 3.0;
            for p in [SeatedHumanParameters { posture, feet_on_seat, ..Default::default() }, p, with_top_mass] {
                let m = SeatedHuman::new(&p).unwrap();
                let inputs: Vec<usize> = (0..m.linear.state_space.input_count()).collect();
                let fast = fast_frf(&m, &outs, &inputs, &freqs).unwrap();
                let full: Vec<_> = freqs.iter().map(|&f| m.linear.state_space.frequency_response(f).unwrap()).collect();
                for o in outs.iter().copied() {
                    let scale = full.iter().flat_map(|h| inputs.iter().map(move |&i| h[(o, i)].norm())).fold(1e-12, f64::max);
                    for ((f, h), reference) in freqs.iter().zip(&fast).zip(&full) {
                        for i in inputs.iter().copied() {
                            let (a, b) = (h[(o, i)], reference[(o, i)]);
                            assert!((a - b).norm() <= 1e-9 * scale, "{posture:?}, feet on seat {feet_on_seat}, {f} Hz, {} / input {i}: {a} vs {b}", OUTPUTS[o]);
                        }
                    }
                }
            }
        }
    }
}

fn with_cushion_mass(kc: f64, cc: f64, mc: f64) -> SeatedHumanParameters {
    let mut p = with_cushion(kc, cc);
    p.extensions.cushion_mass_kg = mc;
    p
}

/// Without modal damping, the cushion with a top mass m_c is exactly a rigid-seat body on a
/// top plate m_c carried by the spring ∥ damper from the shaker (the feet on the footrest,
/// moving with the shaker). Shaker a_0 = 1, top a_t, body force on the rigid pan
/// F(a_t, a_0) = H₁ a_t + H₃ a_0; cushion force on the top (k_c + jωc_c)(a_t − a_0)/ω² =
/// k_w (a_t − a_0); top: m_c a_t = k_w (a_t − a_0) − F, so
/// a_t = −(k_w + H₃)/(H₁ − k_w + m_c); the body outputs are H₁ a_t + H₃, the plate force
/// k_w (a_t − 1) = F + m_c a_t.
#[test]
fn cushion_mass_frf_is_the_series_connection_with_the_top_mass() {
    let (kc, cc, mc) = (1.2e5, 600.0, 3.0);
    let mut undamped = SeatedHumanParameters::default();
    undamped.damping.table3 = [0.0; 8];
    undamped.damping.higher_modes = 0.0;
    let mut element = undamped.clone();
    element.extensions = with_cushion_mass(kc, cc, mc).extensions;
    let mut split = undamped.clone();
    split.feet_on_seat = false;
    let element = SeatedHuman::new(&element).unwrap();
    let split = SeatedHuman::new(&split).unwrap();
    let fz = output("seat_Fz");
    let mut worst = 0.0f64;
    for f in [0.8, 1.7, 3.3, 5.1, 6.9, 9.3, 13.1, 17.7, 31.0, 55.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        let kw = Complex::new(kc, w * cc) / (w * w);
        let h = split.linear.state_space.frequency_response(f).unwrap();
        let e = element.linear.state_space.frequency_response(f).unwrap();
        let top = -(kw + h[(fz, 3)]) / (h[(fz, 1)] - kw + mc);
        let plate = kw * (top - 1.0);
        for name in ["seat_Fz", "feet_Fz", "head_az", "L5S1_Fc", "pelvis_az"] {
            let o = output(name);
            let expected = if name == "seat_Fz" { plate } else { h[(o, 1)] * top + h[(o, 3)] };
            let got = e[(o, 1)];
            let deviation = (got - expected).norm() / expected.norm().max(1e-3);
            worst = worst.max(deviation);
            assert!(deviation <= 1e-7, "{f} Hz {name}: element {got}, closed form {expected}");
        }
        // The plate force is the force on the body plus the top's inertia.
        let body = h[(fz, 1)] * top + h[(fz, 3)];
        assert!((plate - (body + mc * top)).norm() <= 1e-9 * plate.norm());
    }
    eprintln!("cushion mass: largest relative deviation from the closed form {worst:.2e}");
}

/// The time response with the cushion top mass (exact discretisation, as in the FMU)
/// matches its FRF within 1 % at 2, 4.5 and 9 Hz.
#[test]
fn cushion_mass_time_response_matches_its_frf() {
    assert_time_response_matches_frf(&with_cushion_mass(1.2e5, 600.0, 3.0));
}

/// The top mass leaves the body's statics unchanged (disc forces, feet force); the plate
/// under the cushion carries the top's weight in addition.
#[test]
fn cushion_mass_leaves_the_body_statics_unchanged() {
    let massless = SeatedHuman::new(&with_cushion(1.2e5, 600.0)).unwrap();
    let mc = 3.0;
    let with_mass = SeatedHuman::new(&with_cushion_mass(1.2e5, 600.0, mc)).unwrap();
    for name in OUTPUTS {
        let (a, b) = (massless.static_output(name).unwrap(), with_mass.static_output(name).unwrap());
        if name == "seat_Fz" {
            assert!((b - (a + mc * GRAVITY_M_PER_S2)).abs() <= 1e-12 * a.abs(), "{name}: {b} vs {a} + m_c g");
        } else {
            assert_eq!(a, b, "{name}");
        }
    }
    assert_eq!(massless.linear.total_mass_kg, with_mass.linear.total_mass_kg);
}

/// Top mass 0 is the massless cushion, bit for bit; a small mass converges to it; a mass
/// adds one state. Bad values are refused naming `cushion_mass`.
#[test]
fn cushion_mass_zero_is_the_massless_cushion() {
    let massless = SeatedHuman::new(&with_cushion(1.2e5, 600.0)).unwrap().linear.state_space;
    let zero = SeatedHuman::new(&with_cushion_mass(1.2e5, 600.0, 0.0)).unwrap().linear.state_space;
    assert_eq!(massless.a, zero.a);
    assert_eq!(massless.b, zero.b);
    assert_eq!(massless.c, zero.c);
    assert_eq!(massless.d, zero.d);
    assert_eq!(massless.output_offset, zero.output_offset);
    let heavy = SeatedHuman::new(&with_cushion_mass(1.2e5, 600.0, 3.0)).unwrap().linear.state_space;
    assert_eq!(heavy.a.nrows(), massless.a.nrows() + 1);
    assert_eq!(heavy.states.last().unwrap().name, "cushion_vz");
    // A tiny top (1 g: its own mode at c_c/m_c = 6·10⁵ rad/s) is the massless cushion within 1e-4.
    let light = SeatedHuman::new(&with_cushion_mass(1.2e5, 600.0, 1e-3)).unwrap().linear.state_space;
    for f in [1.0, 4.5, 12.0] {
        let (a, b) = (light.frequency_response(f).unwrap(), massless.frequency_response(f).unwrap());
        for name in ["seat_Fz", "feet_Fz", "L5S1_Fc"] {
            let o = output(name);
            assert!((a[(o, 1)] - b[(o, 1)]).norm() <= 1e-4 * b[(o, 1)].norm(), "{f} Hz {name}: {} vs {}", a[(o, 1)], b[(o, 1)]);
        }
    }
    for (kc, mc) in [(1.2e5, f64::NAN), (1.2e5, -1.0), (1.2e5, 5.5), (1.2e5, f64::INFINITY), (0.0, 3.0)] {
        let mut p = with_cushion_mass(kc, 600.0, mc);
        if kc == 0.0 {
            p.extensions.cushion_damping_ns_per_m = 0.0;
        }
        let error = SeatedHuman::new(&p).err().unwrap_or_else(|| panic!("k_c {kc}, m_c {mc} accepted"));
        assert!(error.to_string().contains("cushion_mass"), "{error}");
    }
}

/// Physical limits. A cushion much stiffer than the tissue is a rigid seat whose top plate
/// rides on the pan: every output is the rigid-seat one and the plate force adds m_c·a_seat.
/// At low frequency the plate and feet forces sum to (body + top mass)·a_seat.
#[test]
fn cushion_mass_limits() {
    let mc = 3.0;
    let rigid = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let stiff = SeatedHuman::new(&with_cushion_mass(1.0e9, 1.0e4, mc)).unwrap();
    let mut worst = 0.0f64;
    for f in [1.0, 2.0, 4.5, 9.0, 15.0] {
        let (r, s) = (rigid.linear.state_space.frequency_response(f).unwrap(), stiff.linear.state_space.frequency_response(f).unwrap());
        for name in ["seat_Fz", "feet_Fz", "head_az", "L5S1_Fc", "pelvis_az"] {
            let o = output(name);
            let expected = if name == "seat_Fz" { r[(o, 1)] + mc } else { r[(o, 1)] };
            let deviation = (s[(o, 1)] - expected).norm() / expected.norm();
            worst = worst.max(deviation);
            assert!(deviation <= 2e-3, "{f} Hz {name}: stiff cushion {}, rigid seat + top {expected}", s[(o, 1)]);
        }
    }
    eprintln!("stiff cushion with top mass vs rigid seat + m_c: largest relative deviation {worst:.2e}");
    let soft = SeatedHuman::new(&with_cushion_mass(1.2e5, 600.0, mc)).unwrap();
    let total = frf(&soft, 0.02, "seat_Fz") + frf(&soft, 0.02, "feet_Fz");
    let expected = soft.linear.total_mass_kg + mc;
    assert!((total.re - expected).abs() < 2e-3 * expected && total.im.abs() < 0.02 * expected, "{total} vs {expected}");
    let sum = soft.static_output("seat_Fz").unwrap() + soft.static_output("feet_Fz").unwrap();
    assert!((sum - expected * GRAVITY_M_PER_S2).abs() < 1e-6 * sum, "{sum} vs {}", expected * GRAVITY_M_PER_S2);
}
