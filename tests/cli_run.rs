//! The command-line tool on a hand-built two-mass model with the seated-human signal
//! names, and the binary's error handling (which needs no assembled model).

use clap::Parser;
use nalgebra::{DMatrix, DVector};
use seated_human::cli::csv_input::parse_input_table;
use seated_human::cli::{run, simulate, Cli, CliError, LinearModel};
use seated_human::models::seated_human::{LinearSubject, Mode, SeatedHumanParameters, INPUTS, OUTPUTS};
use seated_human::numerics::modal::{modal_damping_matrix, undamped_modes};
use seated_human::numerics::state_space::{Signal, StateSpace};
use std::f64::consts::PI;
use std::process::Command;

const G: f64 = 9.81;

/// Pelvis m1 on the seat (k1), torso+head m2 on the pelvis (k2), modal damping; relative
/// coordinates z to the seat. Outputs with the seated-human names: seat_Fz (support force
/// on the body incl. weight), head_az / torso_az / pelvis_az (absolute), L5S1_Fc
/// (compression of spring 2, incl. static m2·g); the rest zero.
fn two_mass_model(parameters: &SeatedHumanParameters) -> Result<LinearModel, CliError> {
    let (m1, m2) = (0.4 * parameters.body_mass_kg, 0.6 * parameters.body_mass_kg);
    let (k1, k2) = (6.0e4, 4.0e4);
    let mass = DMatrix::from_row_slice(2, 2, &[m1, 0.0, 0.0, m2]);
    let stiffness = DMatrix::from_row_slice(2, 2, &[k1 + k2, -k2, -k2, k2]);
    let modes = undamped_modes(&mass, &stiffness).unwrap();
    let ratios = [0.2, 0.3];
    let damping = modal_damping_matrix(&mass, &modes.shapes, &modes.angular_frequencies_rad_s, &ratios).unwrap();
    let minv = mass.clone().try_inverse().unwrap();
    let mut a = DMatrix::zeros(4, 4);
    a.view_mut((0, 2), (2, 2)).fill_with_identity();
    a.view_mut((2, 0), (2, 2)).copy_from(&(-&minv * &stiffness));
    a.view_mut((2, 2), (2, 2)).copy_from(&(-&minv * &damping));
    let seat_az = INPUTS.iter().position(|n| *n == "seat_az").unwrap();
    let mut b = DMatrix::zeros(4, 4);
    b[(2, seat_az)] = -1.0;
    b[(3, seat_az)] = -1.0;
    let mut c = DMatrix::zeros(14, 4);
    let mut d = DMatrix::zeros(14, 4);
    let mut y0 = DVector::zeros(14);
    let row = |name: &str| OUTPUTS.iter().position(|n| *n == name).unwrap();
    // Support force on the body = Σ m (absolute acceleration) = Σ m (z̈ + a).
    let accel = |i: usize| a.row(2 + i).into_owned();
    c.set_row(row("seat_Fz"), &(accel(0) * m1 + accel(1) * m2));
    d[(row("seat_Fz"), seat_az)] = m1 + m2 + (b[(2, seat_az)] * m1 + b[(3, seat_az)] * m2);
    y0[row("seat_Fz")] = (m1 + m2) * G;
    for (name, i) in [("pelvis_az", 0), ("head_az", 1), ("torso_az", 1)] {
        c.set_row(row(name), &accel(i));
        d[(row(name), seat_az)] = 1.0 + b[(2 + i, seat_az)];
    }
    c[(row("L5S1_Fc"), 0)] = k2;
    c[(row("L5S1_Fc"), 1)] = -k2;
    y0[row("L5S1_Fc")] = m2 * G;
    let signals = |names: &[&str], unit: &str| names.iter().map(|n| Signal::new(*n, unit, "")).collect::<Vec<_>>();
    let state_space = StateSpace {
        a,
        b,
        c,
        d,
        output_offset: y0,
        states: signals(&["pelvis_z", "torso_z", "pelvis_vz", "torso_vz"], "m"),
        inputs: signals(&INPUTS, "m/s2"),
        outputs: signals(&OUTPUTS, "1"),
    };
    let modes = (0..2)
        .map(|i| Mode {
            index: i + 1,
            frequency_hz: modes.natural_frequencies_hz[i],
            damping_ratio: ratios[i],
            description: format!("test mode {}", i + 1),
            kinetic_energy_shares: vec![],
        })
        .collect();
    let linear = LinearSubject {
        parameters: parameters.clone(),
        total_mass_kg: m1 + m2,
        coordinate_names: vec!["pelvis_z".into(), "torso_z".into()],
        mass,
        stiffness,
        damping,
        modes,
        state_space,
    };
    Ok(LinearModel { linear, feedback: None })
}

fn run_args(args: &[&str]) -> Result<String, CliError> {
    let cli = Cli::try_parse_from(std::iter::once("seated-human").chain(args.iter().copied())).map_err(|e| CliError::Usage(e.to_string()))?;
    let mut out = Vec::new();
    run(&cli, &two_mass_model, &mut out)?;
    Ok(String::from_utf8(out).unwrap())
}

fn temp_path(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("seated-human-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn modes_json_has_the_contract_shape() {
    let text = run_args(&["--mass", "80", "modes", "--json"]).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2);
    let keys: Vec<&str> = modes[0].as_object().unwrap().keys().map(|k| k.as_str()).collect();
    assert_eq!(keys.len(), 4);
    for key in ["index", "frequency_hz", "damping_ratio", "description"] {
        assert!(keys.contains(&key), "{key}");
    }
    assert_eq!(modes[0]["index"], 1);
    assert!(modes[0]["frequency_hz"].as_f64().unwrap() < modes[1]["frequency_hz"].as_f64().unwrap());
    let table = run_args(&["modes"]).unwrap();
    assert!(table.contains("test mode 2"));
}

#[test]
fn frf_writes_csv_json_and_plot() {
    let (csv, json, svg) = (temp_path("frf.csv"), temp_path("frf.json"), temp_path("frf.svg"));
    let summary = run_args(&["frf", "--points", "50", "--csv", csv.to_str().unwrap(), "--plot", svg.to_str().unwrap()]).unwrap();
    assert!(summary.contains("apparent_mass"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("frequency_hz,apparent_mass_modulus,apparent_mass_phase_deg,impedance_modulus"));
    assert!(header.contains("head_z_transmissibility_modulus") && header.contains("head_x_transmissibility_modulus"));
    assert!(header.contains("L5S1_Fc_transfer_modulus"));
    let first: Vec<f64> = lines.next().unwrap().split(',').map(|s| s.parse().unwrap()).collect();
    assert!((first[0] - 0.1).abs() < 1e-12);
    // Apparent mass → total mass at 0.1 Hz.
    assert!((first[1] - 74.97).abs() < 0.01 * 74.97, "{}", first[1]);
    assert_eq!(text.lines().count(), 51);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));

    run_args(&["frf", "--points", "20", "--fmax", "20", "--json", json.to_str().unwrap()]).unwrap();
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["frequency_hz"].as_array().unwrap().len(), 20);
    let impedance = &v["frfs"][1];
    assert_eq!(impedance["name"], "impedance");
    // |Z| = |M|·ω.
    let f = v["frequency_hz"][5].as_f64().unwrap();
    let m = v["frfs"][0]["modulus"][5].as_f64().unwrap();
    assert!((impedance["modulus"][5].as_f64().unwrap() - m * 2.0 * PI * f).abs() < 1e-9 * m * f);
    assert!(v["frfs"][0]["peak"]["frequency_hz"].as_f64().unwrap() > 1.0);
}

#[test]
fn simulate_reproduces_the_frequency_response_of_a_sine() {
    // Steady-state response to a 3 Hz sine sampled at 1 kHz equals the FRF at 3 Hz.
    let model = two_mass_model(&SeatedHumanParameters::default()).unwrap();
    let f = 3.0;
    let mut text = String::from("time,seat_az\n");
    let n = 6001;
    for k in 0..n {
        let t = k as f64 * 1e-3;
        text += &format!("{t},{}\n", (2.0 * PI * f * t).sin());
    }
    let table = parse_input_table("sine.csv", &text).unwrap();
    let result = simulate(&model.linear.state_space, None, &table).unwrap();
    let h = model.linear.state_space.frequency_response(f).unwrap();
    let out = model.linear.state_space.output_index("L5S1_Fc").unwrap();
    let inp = model.linear.state_space.input_index("seat_az").unwrap();
    let expected = h[(out, inp)];
    let y = result.column("L5S1_Fc").unwrap();
    let static_part = model.linear.state_space.output_offset[out];
    // Fit amplitude and phase over the last 3 s (whole periods).
    let (mut s, mut c) = (0.0, 0.0);
    let start = n - 1 - 3000;
    for (k, y_k) in y.iter().enumerate().take(n - 1).skip(start) {
        let t = k as f64 * 1e-3;
        let w = 2.0 * PI * f * t;
        s += (y_k - static_part) * w.sin();
        c += (y_k - static_part) * w.cos();
    }
    let count = (n - 1 - start) as f64;
    let (re, im) = (2.0 * s / count, 2.0 * c / count);
    // Linear interpolation of the sampled sine at 1 kHz is within (ωh)²/8 ≈ 4e-5 of it.
    assert!((re - expected.re).abs() < 1e-3 * expected.norm(), "{re} vs {}", expected.re);
    assert!((im - expected.im).abs() < 1e-3 * expected.norm(), "{im} vs {}", expected.im);
    assert!(result.to_csv().lines().next().unwrap().starts_with("time,L3L4_Fc,L3L4_Fs"));
}

#[test]
fn simulate_writes_all_outputs_and_starts_at_equilibrium() {
    let (input, output, svg) = (temp_path("in.csv"), temp_path("out.csv"), temp_path("sim.svg"));
    std::fs::write(&input, "time,seat_az,seat_ax\n0,0,0\n0.01,0.5,0\n0.03,1.0,0.1\n0.1,0.0,0\n").unwrap();
    let message = run_args(&["simulate", "--input", input.to_str().unwrap(), "--output", output.to_str().unwrap(), "--plot", svg.to_str().unwrap()]).unwrap();
    assert!(message.contains("4 samples"));
    let text = std::fs::read_to_string(&output).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(header.len(), 15);
    assert_eq!(&header[1..], &OUTPUTS[..]);
    let first: Vec<f64> = text.lines().nth(1).unwrap().split(',').map(|s| s.parse().unwrap()).collect();
    assert!((first[1 + 7] - 74.97 * G).abs() < 1e-9, "seat_Fz at rest");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

#[test]
fn export_has_named_matrices() {
    let text = run_args(&["export"]).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["coordinates"].as_array().unwrap().len(), 2);
    assert_eq!(v["mass_matrix"].as_array().unwrap().len(), 2);
    let ss = &v["state_space"];
    assert_eq!(ss["a"].as_array().unwrap().len(), 4);
    assert_eq!(ss["b"][0].as_array().unwrap().len(), 4);
    assert_eq!(ss["c"].as_array().unwrap().len(), 14);
    assert_eq!(ss["inputs"][1]["name"], "seat_az");
    assert_eq!(ss["inputs"][1]["unit"], "m/s2");
    assert_eq!(ss["y0"].as_array().unwrap().len(), 14);
    assert_eq!(v["natural_frequencies_hz"].as_array().unwrap().len(), 2);
}

#[test]
fn malformed_input_tables_name_line_and_column() {
    let cases = [
        ("", "empty file"),
        ("time,seat_az\n", "no data rows"),
        ("time,seat_ay\n0,1\n", "column 2: unknown column 'seat_ay'"),
        ("seat_az\n1\n", "no 'time' column"),
        ("time,seat_ax\n0,1\n", "no 'seat_az' column"),
        ("time,seat_az\n0,1\n0.1\n", "f.csv:3: 1 fields, the header has 2"),
        ("time,seat_az\n0,1\n0.1,x\n", "f.csv:3: column 2 (seat_az): 'x' is not a number"),
        ("time,seat_az\n0,1\n0.1,NaN\n", "f.csv:3: column 2 (seat_az): 'NaN' is not finite"),
        ("time,seat_az\n0,1\n0.2,1\n\n0.1,1\n", "f.csv:5: column 1 (time): 0.1 s does not increase"),
        ("time,seat_az,time\n", "duplicate column 'time'"),
    ];
    for (text, expected) in cases {
        let e = parse_input_table("f.csv", text).unwrap_err();
        assert!(e.to_string().contains(expected), "{text:?}: {e}");
    }
    let t = parse_input_table("f.csv", "time, seat_az ,floor_az\n0,1,2\n0.5,3,4\n").unwrap();
    assert_eq!(t.times_s, vec![0.0, 0.5]);
    assert_eq!(t.column("floor_az").unwrap(), &[2.0, 4.0]);
}

fn binary(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_seated-human")).args(args).output().unwrap()
}

#[test]
fn binary_reports_errors_with_exit_code_2() {
    let bad = temp_path("bad.csv");
    std::fs::write(&bad, "time,seat_az\n0,1\nzero,2\n").unwrap();
    let out = binary(&["simulate", "--input", bad.to_str().unwrap(), "--output", temp_path("x.csv").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("bad.csv:3: column 1 (time): 'zero' is not a number"), "{stderr}");
    assert!(!stderr.contains("panicked"));

    let out = binary(&["simulate", "--input", "/nonexistent/in.csv", "--output", "x.csv"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/in.csv"));

    for args in [&["--posture", "slouched", "modes"][..], &["frf", "--fmin", "-1"], &["frf", "--points", "1"], &["nonsense"]] {
        let out = binary(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
    }
    assert_eq!(binary(&["--help"]).status.code(), Some(0));
}

/// `simulate` with a parameter file that sets the nonlinear pelvis tissue integrates the law
/// (not the small-amplitude model): its seat force equals the model's own time response with
/// the law and differs from the linear run.
#[test]
fn simulate_integrates_the_pelvis_tissue_law_of_a_parameter_file() {
    use seated_human::models::seated_human::{SeatedHuman, PELVIS_TISSUE_SUBSTEP_S};
    let (input, linear, tissue, params) = (temp_path("tissue_in.csv"), temp_path("tissue_lin.csv"), temp_path("tissue_nl.csv"), temp_path("tissue.json"));
    let fs = 1000.0;
    let drive: Vec<f64> = (0..1500).map(|i| 2.8 * (2.0 * std::f64::consts::PI * 4.0 * i as f64 / fs).sin()).collect();
    let mut text = String::from("time,seat_az\n");
    for (i, a) in drive.iter().enumerate() {
        text += &format!("{},{a:.17e}\n", i as f64 / fs);
    }
    std::fs::write(&input, text).unwrap();
    std::fs::write(&params, r#"{"extensions": {"pelvis_tissue_softening_per_m": 150}}"#).unwrap();
    for (out, extra) in [(&linear, vec![]), (&tissue, vec!["--parameters", params.to_str().unwrap()])] {
        let mut args = extra.clone();
        args.extend(["simulate", "--input", input.to_str().unwrap(), "--output", out.to_str().unwrap()]);
        let run = binary(&args);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    }
    let seat_fz = |path: &std::path::Path| -> Vec<f64> {
        std::fs::read_to_string(path).unwrap().lines().skip(1).map(|l| l.split(',').nth(1 + 7).unwrap().parse().unwrap()).collect()
    };
    let (lin, nl) = (seat_fz(&linear), seat_fz(&tissue));
    let mut p = SeatedHumanParameters::default();
    p.extensions.pelvis_tissue_softening_per_m = 150.0;
    let model = SeatedHuman::new(&p).unwrap();
    let fz = OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap();
    let expected = model.vertical_seat_response(&drive, fs, &[fz], PELVIS_TISSUE_SUBSTEP_S).unwrap().remove(0);
    let static_fz = model.static_output("seat_Fz").unwrap();
    let dynamic_peak = lin.iter().map(|v| (v - static_fz).abs()).fold(0.0, f64::max);
    let worst = nl.iter().zip(&expected).map(|(a, b)| (a - static_fz - b).abs()).fold(0.0, f64::max);
    let change = nl.iter().zip(&lin).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-6 * dynamic_peak, "CLI vs model: {worst} N of {dynamic_peak} N");
    assert!(change > 0.1 * dynamic_peak, "the law changes the seat force: {change} N of {dynamic_peak} N");
}
