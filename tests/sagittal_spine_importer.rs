//! Drives the SagittalSpine FMU through an independent FMI 2.0 importer, the `fmi-rs` crate,
//! and compares the paper's L3 impulse with the pure-Rust model.
//!
//! Which FMU: `SagittalSpine.fmu` next to `$SEATED_HUMAN_FMU` when that is set (`cargo xtask
//! test` packages every FMU there); otherwise an unzipped FMU laid out from
//! `modelDescription/SagittalSpine.xml` and the cdylib cargo built for this test run.

mod packaged;

use fmi_rs::fmi2::log::DefaultLogger;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::model_description::fmi2::ModelDescription;
use seated_human::models::sagittal_spine::parameters::*;
use seated_human::models::sagittal_spine::*;
use seated_human::numerics::dormand_prince::Tolerances;
use std::path::PathBuf;
use std::sync::Arc;

fn unzipped_fmu() -> PathBuf {
    packaged::unzipped_fmu("SagittalSpine", "sagittal_spine_importer")
}

#[test]
fn the_l3_impulse_through_fmi_rs_matches_the_pure_rust_model() {
    let dir = unzipped_fmu();
    let md = ModelDescription::from_path(&dir.join("modelDescription.xml")).expect("modelDescription.xml");
    let id = md.coSimulation.as_ref().expect("a Co-Simulation FMU").modelIdentifier.clone();
    assert_eq!(id, "SagittalSpine");
    let fmu = FMU2::<CS>::new(&dir, &id, "spine", &md.guid, false, true, false, Arc::new(DefaultLogger::default()), true)
        .unwrap_or_else(|e| panic!("fmi-rs cannot load and instantiate the FMU: {e:?}"));
    let vr = |name: &str| md.variable_by_name(name).unwrap_or_else(|_| panic!("no variable {name}")).valueReference;
    assert_eq!(fmu.setReal(&[vr("l3_initial_anterior_velocity")], &[1.8414]), fmi2Status::Ok);
    assert_eq!(fmu.setupExperiment(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    let outputs = [vr("L3L4_axial_displacement"), vr("L3L4_shear_displacement"), vr("L3L4_rotation")];
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let h = 1e-3;
    for k in 0..=300 {
        if k > 0 {
            assert_eq!(fmu.doStep((k - 1) as f64 * h, h, 1), fmi2Status::Ok);
        }
        let mut y = [0.0; 3];
        assert_eq!(fmu.getReal(&outputs, &mut y), fmi2Status::Ok);
        for i in 0..3 {
            lo[i] = lo[i].min(y[i]);
            hi[i] = hi[i].max(y[i]);
        }
    }
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let start = model.with_anterior_velocity(L3, 1.8414);
    let tolerances = Tolerances { relative: 1e-8, absolute: 1e-10, max_step_s: 1e-3 };
    let (states, _) = simulate(&model, &start, 0.3, h, tolerances, |_| VehicleMotion::default()).unwrap();
    let q = JOINT_Q + 3 * L3L4;
    for i in 0..3 {
        let (a, b) = states.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| (a.min(s[q + i]), b.max(s[q + i])));
        let (fmu_pp, rust_pp) = (hi[i] - lo[i], b - a);
        assert!((fmu_pp / rust_pp - 1.0).abs() < 1e-9, "component {i}: FMU {fmu_pp:e}, Rust {rust_pp:e}");
    }
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
}
