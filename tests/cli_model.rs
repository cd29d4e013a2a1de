//! The command-line tool on the assembled seated-human model.

use std::process::Command;

fn binary(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_seated-human")).args(args).output().unwrap()
}

#[test]

fn modes_json_lists_the_table3_modes() {
    let out = binary(&["--height", "1.76", "--mass", "82", "modes", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert!(modes.len() >= 8);
    for (i, m) in modes.iter().enumerate() {
        assert_eq!(m["index"], i + 1);
        assert!(m["frequency_hz"].as_f64().unwrap() > 0.0);
        assert!(m["description"].as_str().unwrap().len() > 3);
    }
}

#[test]

fn apparent_mass_tends_to_total_mass_and_peaks_near_4_hz() {
    let dir = std::env::temp_dir().join(format!("seated-human-cli-model-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("frf.json");
    let out = binary(&["--height", "1.76", "--mass", "82", "frf", "--json", json.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let apparent_mass = &v["frfs"][0];
    assert_eq!(apparent_mass["name"], "apparent_mass");
    let low = apparent_mass["modulus"][0].as_f64().unwrap();
    assert!((low - 82.0).abs() < 0.01 * 82.0, "{low}");
    let peak = apparent_mass["peak"]["frequency_hz"].as_f64().unwrap();
    assert!((3.0..6.0).contains(&peak), "{peak}");
}

#[test]

fn export_and_simulate_run_on_the_model() {
    let dir = std::env::temp_dir().join(format!("seated-human-cli-model-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = binary(&["export"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["state_space"]["outputs"].as_array().unwrap().len(), 14);
    let input = dir.join("in.csv");
    let mut text = String::from("time,seat_az\n");
    for k in 0..=1000 {
        let t = k as f64 * 1e-3;
        text += &format!("{t},{}\n", (2.0 * std::f64::consts::PI * 4.0 * t).sin());
    }
    std::fs::write(&input, text).unwrap();
    let output = dir.join("out.csv");
    let out = binary(&["simulate", "--input", input.to_str().unwrap(), "--output", output.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_to_string(&output).unwrap().lines().count(), 1002);
}
