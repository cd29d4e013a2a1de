//! Govindan et al., section 4: the sensitivity (tornado) analysis of the peak vertical apparent mass
//! (R1) and its frequency (R2) to ±10 % perturbations of the parameters χ of equation (28).

use seated_human::analysis::frf;
use seated_human::models::semi_supine::sensitivity::{self, Group};
use seated_human::models::semi_supine::sensitivity::Tornado;
use seated_human::models::semi_supine::{SemiSupineHuman, SemiSupineParameters};
use std::sync::OnceLock;

/// The ±10 % analysis of the published parameters, computed once for all tests.
fn published_tornado() -> &'static Tornado {
    static TORNADO: OnceLock<Tornado> = OnceLock::new();
    TORNADO.get_or_init(|| sensitivity::analyse(&SemiSupineParameters::default(), sensitivity::PAPER_PERTURBATION, |_, _| {}).unwrap())
}

/// The fast apparent mass of the sensitivity analysis (Σ m_i z_i / z₀) equals the support
/// force output of the state-space model (equation 16), and its peak the FRF peak.
#[test]
fn fast_apparent_mass_equals_the_support_force_output() {
    let p = SemiSupineParameters::default();
    let model = SemiSupineHuman::new(&p).unwrap();
    let spec = SemiSupineHuman::vertical_apparent_mass_spec();
    for f in [0.3, 2.0, 7.85, 12.0, 19.0] {
        let fast = sensitivity::vertical_apparent_mass(&model.model.reduced, &p.segment_mass_kg, f).unwrap();
        let full = frf::frequency_response(&model.state_space, &spec, &[f]).unwrap().values[0];
        assert!((fast - full).norm() < 1e-9 * full.norm(), "{f} Hz: {fast} vs {full}");
    }
    let r = sensitivity::responses(&p).unwrap();
    let peak = model.vertical_apparent_mass_peak().unwrap();
    assert!((r.peak_frequency_hz - peak.frequency_hz).abs() < 1e-3, "{r:?} vs {peak:?}");
    assert!((r.peak_apparent_mass_kg / peak.modulus - 1.0).abs() < 1e-6);
}

/// The statements of section 4 on Fig. 6, checked on one ±10 % analysis (second-order
/// interactions). Statements the model does not reproduce are listed in
/// docs/models/semi_supine.md and printed here.
#[test]
fn sensitivity_ranking_and_directions_of_section_4() {
    let tornado = published_tornado();
    let (r1, r2) = (0, 1);
    let top = |group: Group, r: usize, n: usize| -> Vec<String> { tornado.ranked(group, r).iter().take(n).map(|p| p.symbol.clone()).collect() };
    let p = |s: &str| tornado.parameter(s).unwrap();
    for (r, name) in [(r1, "R1"), (r2, "R2")] {
        for g in [Group::Mass, Group::Stiffness, Group::Damping] {
            println!("{name} {}: {:?}", g.name(), top(g, r, 5));
        }
    }

    // 4.1: R1 "most sensitive to m2 and m4 and least sensitive to m1"; "the vertical apparent
    // mass increases as any mass parameter increases and vice-versa"; "The interaction effect
    // of m2 was found to be most significant", negative for both signs.
    // With the posture geometry m1 (+0.40 %) and m5 (+0.38 %) are nearly equal and m5 ranks
    // last: m1 is asserted among the two least sensitive.
    let masses = top(Group::Mass, r1, 5);
    assert_eq!(&masses[..2], &["m2", "m4"], "{masses:?}");
    assert!(masses[3..].contains(&"m1".to_string()), "{masses:?}");
    for m in ["m1", "m2", "m3", "m4", "m5"] {
        assert!(p(m).increase.individual[r1] > 0.0 && p(m).decrease.individual[r1] < 0.0, "{m}");
    }
    let largest_interaction = tornado
        .ranked(Group::Mass, r1)
        .into_iter()
        .max_by(|a, b| a.increase.interaction[r1].abs().total_cmp(&b.increase.interaction[r1].abs()))
        .unwrap();
    assert_eq!(largest_interaction.symbol, "m2");
    assert!(p("m2").increase.interaction[r1] < 0.0 && p("m2").decrease.interaction[r1] < 0.0);
    // R2 "is most affected by m2"
    assert_eq!(top(Group::Mass, r2, 1), ["m2"]);

    // 4.2: R1 "highly responsive to perturbation in kv2"; increases with kv2, kh1, k2,
    // decreases with kv4 and kv3 (the five shown in Fig. 6b); interaction positive with kv2,
    // kh1, k2 and negative with kv4.
    let stiff = top(Group::Stiffness, r1, 5);
    assert_eq!(stiff[0], "kv2");
    let mut five = stiff.clone();
    five.sort();
    assert_eq!(five, ["k2", "kh1", "kv2", "kv3", "kv4"]);
    for s in ["kv2", "kh1", "k2"] {
        assert!(p(s).increase.individual[r1] > 0.0 && p(s).decrease.individual[r1] < 0.0, "{s}");
        assert!(p(s).increase.interaction[r1] > 0.0 && p(s).decrease.interaction[r1] > 0.0, "{s} interaction");
    }
    for s in ["kv4", "kv3"] {
        assert!(p(s).increase.individual[r1] < 0.0 && p(s).decrease.individual[r1] > 0.0, "{s}");
    }
    assert!(p("kv4").increase.interaction[r1] < 0.0 && p("kv4").decrease.interaction[r1] < 0.0);
    // R2 "most sensitive to kv2 and k1"; with the rise of kv2 the interaction lowers the
    // frequency, with the rise of k1 it raises it.
    let mut two = top(Group::Stiffness, r2, 2);
    two.sort();
    assert_eq!(two, ["k1", "kv2"]);
    assert!(p("kv2").increase.interaction[r2] < 0.0 && p("k1").increase.interaction[r2] > 0.0);
    // "The influence of horizontal and rotational stiffness observed marginal"
    for k in ["kr1", "kr2", "kr3", "kr4"] {
        for r in [r1, r2] {
            assert!(p(k).total_magnitude(r) < 0.05 * p("kv2").total_magnitude(r), "{k}");
        }
    }

    // 4.3: cv2 has "a significant influence on peak modulus"; "The vertical apparent mass
    // reduces with the rise in damping parameters"; "the interaction effect of cv2 is most
    // significant".
    let damping = tornado.ranked(Group::Damping, r1);
    assert_eq!(damping[0].symbol, "cv2");
    for d in damping.iter().take(5) {
        assert!(d.increase.individual[r1] < 0.0 && d.decrease.individual[r1] > 0.0, "{}", d.symbol);
    }
    let largest_damping_interaction = damping.iter().max_by(|a, b| a.increase.interaction[r1].abs().total_cmp(&b.increase.interaction[r1].abs())).unwrap();
    assert_eq!(largest_damping_interaction.symbol, "cv2");
    // Not reproduced (documented): "Due to interaction, a positive shift in damping
    // parameters would result in an increase of peak apparent mass".
    println!("cv2 R1 interaction for +δ: {:+.3} % (paper: positive)", 100.0 * p("cv2").increase.interaction[r1]);
}

/// The CLI writes the table and the plot.
#[test]
fn tornado_outputs_are_written() {
    let tornado = published_tornado();
    let dir = std::env::temp_dir().join(format!("semi_supine_tornado_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    seated_human::cli::semi_supine::write_outputs(tornado, &dir, 5).unwrap();
    let csv = std::fs::read_to_string(dir.join("tornado.csv")).unwrap();
    assert_eq!(csv.lines().count(), 42, "header + 41 parameters");
    assert!(csv.lines().nth(1).unwrap().starts_with("m1,mass_head,mass,"));
    let svg = std::fs::read_to_string(dir.join("tornado.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("kv2") && svg.contains("R2: peak frequency"));
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("tornado.json")).unwrap()).unwrap();
    assert_eq!(json["parameters"].as_array().unwrap().len(), 41);
    std::fs::remove_dir_all(&dir).ok();
}
