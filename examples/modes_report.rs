//! Prints the modes of the 82 kg / 1.76 m subject against Table 3. of Pankoke et al.
use seated_human::models::seated_human::{linear::TABLE3_FREQUENCIES_HZ, Posture, SeatedHuman, SeatedHumanParameters};

fn main() {
    for posture in [Posture::BentForward, Posture::Relaxed] {
        let p = SeatedHumanParameters { body_height_m: 1.76, body_mass_kg: 82.0, posture, ..Default::default() };
        let m = SeatedHuman::new(&p).unwrap();
        println!("{posture:?}: static torso pitch {:.2}°, pelvis {:.2}°, L5S1 Fc {:.0} N, Fs {:.0} N, seat_Fz {:.0} N", m.diagnostics.static_torso_pitch_rad.to_degrees(), m.diagnostics.static_pelvis_pitch_rad.to_degrees(), m.static_output("L5S1_Fc").unwrap(), m.static_output("L5S1_Fs").unwrap(), m.static_output("seat_Fz").unwrap());
    }
    let p = SeatedHumanParameters { body_height_m: 1.76, body_mass_kg: 82.0, posture: Posture::Standard, ..Default::default() };
    let m = SeatedHuman::new(&p).unwrap();
    for mode in m.linear.modes.iter().take(14) {
        println!("{:2} {:8.3} Hz  ζ={:.2}  {}", mode.index, mode.frequency_hz, mode.damping_ratio, mode.description);
    }
    for (t, f) in TABLE3_FREQUENCIES_HZ.iter().enumerate() {
        match m.diagnostics.table3_match[t] {
            Some(i) => println!("T3 mode {}: {:.3} Hz vs {:.3} ({:+.1} %)", t + 1, m.linear.modes[i].frequency_hz, f, (m.linear.modes[i].frequency_hz / f - 1.0) * 100.0),
            None => println!("T3 mode {}: no match", t + 1),
        }
    }
    println!("static torso pitch {:.2}°, pelvis {:.2}°", m.diagnostics.static_torso_pitch_rad.to_degrees(), m.diagnostics.static_pelvis_pitch_rad.to_degrees());
    for n in ["L5S1_Fc", "L5S1_Fs", "L4L5_Fc", "L3L4_Fc", "seat_Fz", "feet_Fz", "seat_Fx", "feet_Fx"] {
        println!("{n} = {:.1}", m.static_output(n).unwrap());
    }
    println!("total mass {:.2}, weight {:.1}", m.linear.total_mass_kg, m.linear.total_mass_kg * 9.80665);
    use seated_human::models::seated_human::verification::{segment_response, TABLE5};
    for row in TABLE5 {
        let r = segment_response(row.case, &SeatedHumanParameters::default(), &Default::default());
        println!("Table 5 {:?}: model z {:.3} mm x {:.3} mm pitch {:.2}° | measured {:?}", row.case, r.0, r.1, r.2, row.measured);
    }
}

#[allow(dead_code)]
fn table5() {}
