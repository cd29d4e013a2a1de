//! Compare the model's normalised seat_az → L5S1_Fc transfer with ISO 2631-5:2018 clause 5
//! H(s) (`tests/data/iso2631-5-2018-clause5-H.csv`); prints the normalised RMS complex error.
//! Usage: cargo run --release --example iso2631_5_compare [-- PATH/iso2631-5-2018-clause5-H.csv]
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters};

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/iso2631-5-2018-clause5-H.csv").into());
    let text = std::fs::read_to_string(&path).expect("reading the ISO table");
    let rows: Vec<(f64, f64, f64)> = text.lines().skip(1).filter(|l| !l.trim().is_empty()).map(|l| {
        let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
        (v[0], v[1], v[2])
    }).collect();
    let m = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let ss = &m.linear.state_space;
    let (o, i) = (ss.output_index("L5S1_Fc").unwrap(), ss.input_index("seat_az").unwrap());
    let h0 = ss.frequency_response(0.01).unwrap()[(o, i)];
    let (mut num, mut den) = (0.0, 0.0);
    println!("frequency_hz,iso_mod,iso_phase_deg,model_mod,model_phase_deg");
    for (f, im, ip) in &rows {
        let h = ss.frequency_response(*f).unwrap()[(o, i)] / h0;
        let iso = nalgebra::Complex::from_polar(*im, ip.to_radians());
        num += (h - iso).norm_sqr();
        den += iso.norm_sqr();
        println!("{f},{im},{ip},{:.4},{:.2}", h.norm(), h.arg().to_degrees());
    }
    println!("normalised RMS complex error (default model vs ISO H): {:.4}", (num / den).sqrt());
}
