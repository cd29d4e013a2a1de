//! `seated-human semi-supine …` through the command-line parser.

use clap::Parser;
use seated_human::cli::{build_seated_human, run, Cli};

fn run_args(args: &[&str]) -> String {
    let cli = Cli::try_parse_from(std::iter::once("seated-human").chain(args.iter().copied())).unwrap();
    let mut out = Vec::new();
    run(&cli, &build_seated_human, &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

/// `modes --json` lists the 15 modes with effective masses; ten lie below 20 Hz with the
/// millimetre lever arms (Govindan et al., section 5), fourteen with `--lever-arms-in-metres`.
#[test]
fn modes_in_both_lever_arm_units() {
    let count_below_20 = |text: &str| {
        let json: serde_json::Value = serde_json::from_str(text).unwrap();
        let modes = json["modes"].as_array().unwrap();
        assert_eq!(modes.len(), 15);
        assert!(modes[0]["effective_mass_z_kg"].is_number());
        modes.iter().filter(|m| m["frequency_hz"].as_f64().unwrap() <= 20.0).count()
    };
    assert_eq!(count_below_20(&run_args(&["semi-supine", "modes", "--json"])), 10);
    assert_eq!(count_below_20(&run_args(&["semi-supine", "--lever-arms-in-metres", "modes", "--json"])), 14);
    let table = run_args(&["semi-supine", "modes"]);
    assert!(table.contains("vertical: torso"), "{table}");
}

/// A bad perturbation factor is refused with a message.
#[test]
fn tornado_rejects_a_perturbation_outside_0_1() {
    let cli = Cli::try_parse_from(["seated-human", "semi-supine", "tornado", "--out", "/tmp/unused-semi-supine", "--delta", "1.5", "--quiet"]).unwrap();
    let mut out = Vec::new();
    let err = run(&cli, &build_seated_human, &mut out).unwrap_err();
    assert!(err.to_string().contains("perturbation"), "{err}");
}

/// `--all-positive-geometry` reads Table 1 as printed: its first horizontal mode is the
/// all-positive model's (2.21 Hz), not the posture reading's (1.45 Hz).
#[test]
fn all_positive_geometry_flag_selects_the_printed_signs() {
    use seated_human::models::semi_supine::{Geometry, GeometryReading, SemiSupineHuman, SemiSupineParameters};
    let first = |text: &str| {
        let json: serde_json::Value = serde_json::from_str(text).unwrap();
        json["modes"][0]["frequency_hz"].as_f64().unwrap()
    };
    let printed = SemiSupineParameters { geometry: Geometry::of_reading(GeometryReading::AllPositive), ..SemiSupineParameters::default() };
    let expected = SemiSupineHuman::new(&printed).unwrap().modes[0].frequency_hz;
    let default = SemiSupineHuman::new(&SemiSupineParameters::default()).unwrap().modes[0].frequency_hz;
    assert!((first(&run_args(&["semi-supine", "--all-positive-geometry", "modes", "--json"])) - expected).abs() < 1e-12);
    assert!((first(&run_args(&["semi-supine", "modes", "--json"])) - default).abs() < 1e-12);
    assert!((expected - default).abs() > 0.5, "{expected} vs {default}");
}
