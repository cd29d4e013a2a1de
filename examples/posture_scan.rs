//! Seat input-impedance peak of the bent-forward and relaxed postures against their pelvis
//! pitch (the one posture unknown Table 1 leaves open), next to the standard posture.
use seated_human::models::seated_human::geometry::ReconstructedGeometry;
use seated_human::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters, OUTPUTS};

fn peak(m: &SeatedHuman) -> (f64, f64) {
    let row = OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap();
    let mut best = (0.0, 0.0);
    let mut f = 1.0;
    while f < 15.0 {
        let h = m.linear.state_space.frequency_response(f).unwrap();
        let z = h[(row, 1)].norm() * 2.0 * std::f64::consts::PI * f;
        if z > best.1 {
            best = (f, z);
        }
        f *= 1.003;
    }
    best
}

fn main() {
    let params = |p| SeatedHumanParameters { body_height_m: 1.76, body_mass_kg: 82.0, posture: p, ..Default::default() };
    let standard = peak(&SeatedHuman::new(&params(Posture::Standard)).unwrap());
    println!("standard: {:.2} Hz {:.0} N·s/m", standard.0, standard.1);
    for deg in [-20.0f64, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0] {
        let g = ReconstructedGeometry { pelvis_rotation_bent_forward_rad: deg.to_radians(), pelvis_rotation_relaxed_rad: deg.to_radians(), ..Default::default() };
        let bent = peak(&SeatedHuman::with_geometry(&params(Posture::BentForward), &g).unwrap());
        let relaxed = peak(&SeatedHuman::with_geometry(&params(Posture::Relaxed), &g).unwrap());
        println!("pelvis {deg:+5.1}°: bent forward {:.2} Hz {:.0} N·s/m | relaxed {:.2} Hz {:.0} N·s/m", bent.0, bent.1, relaxed.0, relaxed.1);
    }
}
