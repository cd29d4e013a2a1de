//! Compares the two sign readings of Table 1 of Govindan et al. (posture and all-positive)
//! with the numbers the paper prints: modes, vertical and cross-axis apparent-mass peaks,
//! transmissibility peaks. `cargo run --example semi_supine_geometry_readings`

use seated_human::analysis::frf::{self, FrfSpec};
use seated_human::models::semi_supine::{Geometry, GeometryReading, SemiSupineHuman, SemiSupineParameters};

fn main() {
    for reading in [GeometryReading::Posture, GeometryReading::AllPositive] {
        let p = SemiSupineParameters { geometry: Geometry::of_reading(reading), ..SemiSupineParameters::default() };
        let model = SemiSupineHuman::new(&p).unwrap();
        println!("== {reading:?}");
        for m in &model.modes {
            println!("mode {:2} {:9.3} Hz  Meff x {:6.2} z {:6.2}  {}", m.index, m.frequency_hz, m.effective_mass_x_kg, m.effective_mass_z_kg, m.description);
        }
        let peak = model.vertical_apparent_mass_peak().unwrap();
        println!("AM peak {:.3} Hz, normalised {:.3}", peak.frequency_hz, peak.modulus / model.total_mass_kg());
        let names = ["torso_az", "pelvis_az", "thighs_az", "head_az", "legs_az", "head_ax", "torso_ax", "pelvis_ax", "thighs_ax", "legs_ax"];
        let mut specs: Vec<FrfSpec> = names.iter().map(|o| FrfSpec::new(o, "1", "", &[o], "support_az")).collect();
        specs.push(SemiSupineHuman::cross_axis_apparent_mass_spec());
        specs.push(SemiSupineHuman::vertical_apparent_mass_spec());
        let grid = frf::linear_grid(0.5, 20.0, 1951).unwrap();
        let responses = frf::frequency_responses(&model.state_space, &specs, &grid).unwrap();
        for (s, r) in specs.iter().zip(&responses) {
            let m = r.modulus();
            let maxima: Vec<String> = (1..m.len() - 1).filter(|&i| m[i] > m[i - 1] && m[i] >= m[i + 1]).map(|i| format!("{:.2} Hz ({:.3})", grid[i], m[i])).collect();
            println!("{:28} {}", s.name, maxima.join(", "));
        }
    }
}
