//! The `assess` and `sweep` subcommands: argument parsing (no clash with the global
//! subject options) and `assess` on signals whose ISO 2631 values are known in closed form.

use clap::{CommandFactory, Parser};
use seated_human::cli::{build_seated_human, run, Cli, Command};
use std::f64::consts::PI;

#[test]
fn the_command_line_definition_is_consistent() {
    // clap's own checks, e.g. a subcommand option that shadows a global one
    Cli::command().debug_assert();
    // The subject options have one name in every command; `sweep` takes them as lists.
    use seated_human::models::seated_human::Posture;
    let cli = Cli::try_parse_from(["seated-human", "sweep", "--k", "7000,15000", "--mass", "60,90", "--posture", "standard,relaxed", "--road-class", "B,4"])
        .unwrap();
    assert_eq!(cli.mass, Some(vec![60.0, 90.0]));
    assert_eq!(cli.posture, Some(vec![Posture::Standard, Posture::Relaxed]));
    match &cli.command {
        Command::Sweep(args) => {
            assert_eq!(args.k, Some(vec![7000.0, 15000.0]));
            assert_eq!(args.road_class.iter().map(|c| c.number()).collect::<Vec<_>>(), vec![2, 4]);
        }
        other => panic!("parsed as {other:?}"),
    }
    // A list where one subject is meant, a subject option for a command without one, and
    // --parameters with --mass are refused, not ignored.
    let refused = |args: &[&str]| {
        let cli = Cli::try_parse_from(args).unwrap();
        let mut out = Vec::new();
        run(&cli, &build_seated_human, &mut out).unwrap_err().to_string()
    };
    assert!(refused(&["seated-human", "--mass", "60,90", "modes"]).contains("--mass takes one value"));
    assert!(refused(&["seated-human", "assess", "--input", "x.csv", "--mass", "80"]).contains("--mass would be ignored"));
    let both = refused(&["seated-human", "--parameters", "p.json", "--mass", "80", "modes"]);
    assert!(both.contains("--parameters p.json") && both.contains("--mass"), "{both}");
    // Closed sets list their choices.
    let e = Cli::try_parse_from(["seated-human", "assess", "--input", "x.csv", "--weighting", "Wq"]).unwrap_err().to_string();
    assert!(e.contains("Wk") && e.contains("Wb"), "{e}");
    assert!(Cli::try_parse_from(["seated-human", "assess", "--input", "x.csv", "--weighting", "wk", "--sex", "Female"]).is_ok());
    let e = Cli::try_parse_from(["seated-human", "--posture", "slouched", "modes"]).unwrap_err().to_string();
    assert!(e.contains("bent-forward"), "{e}");
    // Plots are SVG: another extension is refused at parsing.
    let e = Cli::try_parse_from(["seated-human", "frf", "--plot", "x.png"]).unwrap_err().to_string();
    assert!(e.contains(".svg"), "{e}");
    assert!(Cli::try_parse_from(["seated-human", "assess", "--input", "x.csv", "--l5s1", "L5S1_Fc"]).is_err(), "--l5s1 needs --l5s1-static");
}

#[test]
fn assess_reports_the_weighted_values_of_a_sine() {
    // 5 Hz sine of amplitude 2 m/s² at 1 kHz for 30 s; the first 10 s settle the filters.
    // Wk(5 Hz) = 1.039 (ISO 2631-1 Table 3), so a_w = 2·1.039/√2; VDV over T = 20 s of a
    // sine of amplitude A: (3/8·A⁴·T)^¼; crest factor √2.
    let fs = 1000.0;
    let dir = std::env::temp_dir().join(format!("seated-human-assess-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("sine.csv");
    let mut text = String::from("time,az,ax\n");
    for i in 0..(30.0 * fs) as usize {
        let t = i as f64 / fs;
        text += &format!("{t},{},{}\n", 2.0 * (2.0 * PI * 5.0 * t).sin(), 0.0);
    }
    std::fs::write(&input, text).unwrap();
    let cli = Cli::try_parse_from([
        "seated-human", "assess", "--input", input.to_str().unwrap(), "--settle", "10", "--weighting", "Wk", "--x", "ax", "--z", "az",
        "--exposure-hours", "2",
    ])
    .unwrap();
    let mut out = Vec::new();
    run(&cli, &build_seated_human, &mut out).unwrap();
    let json: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let wk = &json["signals"]["az"]["Wk"];
    let aw = wk["rms"].as_f64().unwrap();
    let expected = 2.0 * 1.039 / 2f64.sqrt();
    println!("a_w {aw:.5} vs {expected:.5}; VDV {}; crest factor {}", wk["vdv"], wk["crest_factor"]);
    assert!((aw / expected - 1.0).abs() < 2e-3, "a_w {aw}");
    let amplitude = aw * 2f64.sqrt();
    let vdv = (3.0 / 8.0 * amplitude.powi(4) * 20.0).powf(0.25);
    assert!((wk["vdv"].as_f64().unwrap() / vdv - 1.0).abs() < 1e-3);
    assert!((wk["crest_factor"].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-3);
    assert!((wk["mtvv"].as_f64().unwrap() / aw - 1.0).abs() < 1e-3);
    // A(8) = a_wz·√(2 h / 8 h); the vector sum is a_wz alone (no x motion)
    let vs = &json["vector_sum"];
    assert!((vs["a8"].as_f64().unwrap() - aw * 0.5).abs() < 1e-9);
    assert!((vs["a_v"].as_f64().unwrap() - aw).abs() < 1e-9);
    assert_eq!(json["sample_rate_hz"].as_f64().unwrap(), fs);
    assert_eq!(json["samples"].as_u64().unwrap(), 30_000);
    assert!(json["iso2631_5"]["dz"].as_f64().unwrap() > 0.0);
    std::fs::remove_dir_all(&dir).ok();
}
