//! The assessment of a coupled run and a small seat-stiffness sweep (Gągorowski).

use seated_human::assessment::report::{assess, Exposure};
use seated_human::studies::coupled::cosimulate;
use seated_human::cli::sweep_plot::plot_svg;
use seated_human::studies::sweep::{grid, run, to_csv, Settings, COLUMNS};
use seated_human::models::seat_vehicle::SeatVehicleParameters;
use seated_human::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters};

#[test]
fn assessment_of_a_class_c_road_reports_both_doses() {
    let human = SeatedHumanParameters { feet_on_seat: false, body_mass_kg: 82.0, body_height_m: 1.76, ..Default::default() };
    let run = cosimulate(&human, &SeatVehicleParameters::default(), 1e-3, 6.0).unwrap();
    let skip = 1000; // road fade-in
    let static_fc = SeatedHuman::new(&human).unwrap().static_output("L5S1_Fc").unwrap();
    let a = assess(1000.0, &run.column("seat_ax")[skip..], &run.column("seat_az")[skip..], &run.column("L5S1_Fc")[skip..], static_fc, Exposure::default());
    println!(
        "class C, 15 m/s, k 15 kN/m: a_wz {:.3} a_wx {:.3} m/s², VDV_z {:.3}, A(8) {:.3} ({:?}), D_z seat {:.2} vs L5/S1 {:.2} m/s², R {:.3} vs {:.3}; crossings {:?}; {} rainflow cycles",
        a.seat_z.rms, a.seat_x.rms, a.seat_z.vdv, a.daily.a8, a.daily.a8_level, a.dz_seat, a.dz_l5s1, a.risk_seat.r, a.risk_l5s1.r, a.crossings, a.rainflow.len()
    );
    assert!(a.seat_z.rms > 0.05 && a.seat_z.rms < 3.0, "a_wz {}", a.seat_z.rms);
    assert!(a.seat_z.crest_factor > 1.0);
    assert!(a.dz_seat > 0.0 && a.dz_l5s1 > 0.0);
    assert!(a.risk_l5s1.p >= 0.0 && a.risk_l5s1.p <= 1.0);
    assert_eq!(a.crossings.len(), 11);
    assert!(a.crossings[1..10].iter().all(|&n| n > 0));
    let half: f64 = a.rainflow.iter().map(|c| c.count).sum();
    assert!(half > 5.0);
}

#[test]
fn seat_stiffness_sweep_writes_a_tidy_table_and_a_plot() {
    let points = grid(&[7000.0, 15000.0, 24000.0], &[980.0], &[3], &[15.0], &[85.0], &[1.76], &[Posture::Standard]);
    let settings = Settings { step_s: 2e-3, duration_s: 4.0, settle_s: 1.0, threads: 2 };
    let rows = run(&points, &SeatVehicleParameters::default(), &settings, &|done, total| eprintln!("sweep {done}/{total}")).unwrap();
    assert_eq!(rows.len(), 3);
    let csv = to_csv(&rows);
    assert_eq!(csv.lines().next().unwrap().split(',').count(), COLUMNS.len());
    assert_eq!(csv.lines().count(), 4);
    print!("{csv}");
    // a softer seat isolates the higher frequencies: weighted seat acceleration differs across k
    assert!(rows.iter().all(|r| r.seat_awz.is_finite() && r.head_awz > 0.0));
    assert!(rows[0].seat_awz != rows[2].seat_awz);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("sweep");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("sweep.csv"), &csv).unwrap();
    plot_svg(&rows, &dir.join("weighted_rms_vs_k.svg")).unwrap();
    assert!(std::fs::metadata(dir.join("weighted_rms_vs_k.svg")).unwrap().len() > 1000);
}

#[test]
fn sweep_subcommand_parses_and_runs() {
    use clap::Parser;
    #[derive(clap::Parser)]
    struct Cli {
        #[command(subcommand)]
        command: Command,
    }
    #[derive(clap::Subcommand)]
    enum Command {
        Sweep(seated_human::cli::assessment::SweepArgs),
    }
    let cli = Cli::try_parse_from(["seated-human", "sweep", "--k", "9000,18000", "--duration", "2", "--step", "0.002", "--threads", "1"]).unwrap();
    let Command::Sweep(args) = cli.command;
    let mut out = Vec::new();
    let subjects = seated_human::cli::assessment::SweepSubjects {
        mass_kg: vec![85.0],
        height_m: vec![1.76],
        postures: vec![seated_human::models::seated_human::Posture::Standard],
    };
    seated_human::cli::assessment::sweep(&args, &subjects, &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert_eq!(text.lines().count(), 3, "{text}");
    assert!(text.lines().nth(1).unwrap().starts_with("9000,980,3,15,85,1.76,standard,"));
}
