//! Gągorowski, section 2: seat stiffness 7–24 kN/m at c = 980 N·s/m, the driver in the
//! vehicle on a random road, Wk-weighted r.m.s. of head, L3, L4, L5.

use seated_human::studies::sweep::Settings;
use seated_human::models::seat_vehicle::SeatVehicleParameters;
use seated_human::studies::driver_sweep::{self as sweep, seed_stiffnesses_n_per_m, SEED_DAMPING_N_S_PER_M};
use seated_human::models::suspended_driver::SuspendedDriverParameters;

#[test]
fn seat_stiffness_sweep_of_section_2() {
    let settings = Settings { step_s: 1e-3, duration_s: 20.0, settle_s: 3.0, threads: 2 };
    let k = seed_stiffnesses_n_per_m();
    assert_eq!(k.len(), 18);
    assert_eq!((k[0], k[17]), (7000.0, 24000.0));
    let rows = sweep::run(&k, SEED_DAMPING_N_S_PER_M, &SuspendedDriverParameters::default(), &SeatVehicleParameters::default(), &settings).unwrap();
    print!("{}", sweep::to_csv(&rows));
    // the cab floor motion hardly depends on the seat: the road and vehicle set it
    let floor: Vec<f64> = rows.iter().map(|r| r.floor_awz).collect();
    let (fmin, fmax) = (floor.iter().cloned().fold(f64::MAX, f64::min), floor.iter().cloned().fold(0.0, f64::max));
    assert!(fmax / fmin < 1.1, "floor a_wz {fmin} … {fmax}");
    for r in &rows {
        for (name, v) in [("head", r.head_awz), ("L3", r.l3_awz), ("L4", r.l4_awz), ("L5", r.l5_awz)] {
            assert!(v.is_finite() && v > 0.0, "{name} at k = {}", r.seat_stiffness_n_per_m);
        }
        // the response grows up the spine: L5 < L4 < L3 < head (vertical, every k)
        assert!(r.l5_awz < r.l4_awz && r.l4_awz < r.l3_awz && r.l3_awz < r.head_awz, "{r:?}");
    }
    // Gągorowski (Fig. 3(c), text): vertical head vibration has minima at k = 7000, 16000,
    // 19000, 21000 N/m and peaks at 15000, 20000, 24000 N/m. This linear model reproduces
    // the lowest level at 7000 N/m and the highest at 24000 N/m (within 1 %: no other
    // stiffness is lower / higher); the intermediate extrema are not reproduced — its head
    // a_wz rises monotonically with k (docs/models/suspended_driver.md).
    let head: Vec<f64> = rows.iter().map(|r| r.head_awz).collect();
    let argmin = (0..head.len()).min_by(|&a, &b| head[a].total_cmp(&head[b])).unwrap();
    let argmax = (0..head.len()).max_by(|&a, &b| head[a].total_cmp(&head[b])).unwrap();
    assert_eq!(k[argmin], 7000.0, "head a_wz lowest at {} N/m", k[argmin]);
    assert_eq!(k[argmax], 24000.0, "head a_wz highest at {} N/m", k[argmax]);
    let rising = head.windows(2).filter(|w| w[1] > w[0]).count();
    println!("head a_wz rises on {rising} of 17 stiffness steps; {:.3} → {:.3} m/s² (+{:.0} %)", head[0], head[17], 100.0 * (head[17] / head[0] - 1.0));
    // a softer suspension isolates: from 24 to 7 kN/m the head level drops by more than 15 %
    assert!(head[0] < 0.85 * head[17]);
}

/// `seated-human driver-sweep` writes the tidy table of the same sweep.
#[test]
fn driver_sweep_command_writes_the_table() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_seated-human"))
        .args(["driver-sweep", "--k", "8000,20000", "--duration", "8", "--settle", "2", "--threads", "1"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert_eq!(lines[0], sweep::COLUMNS.join(","));
    let head = |line: &str| line.split(',').last().unwrap().parse::<f64>().unwrap();
    assert!(head(lines[2]) > head(lines[1]), "{text}");
}
