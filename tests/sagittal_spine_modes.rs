//! Small-motion modes of SagittalSpine about its static equilibrium: the linearised state
//! matrix (central differences of the nonlinear right-hand side) must be stable with the
//! damping on, and purely oscillatory with it off (the bond graph is conservative).

use nalgebra::DMatrix;
use seated_human::models::sagittal_spine::parameters::*;
use seated_human::models::sagittal_spine::*;

/// Eigenvalues of ∂f/∂x at the equilibrium, without the zero ones (the seat integrals and
/// the redundancy between positions and compliance displacements).
fn eigenvalues(model: &SagittalSpine) -> Vec<nalgebra::Complex<f64>> {
    let u = VehicleMotion::default();
    let mut a = DMatrix::<f64>::zeros(STATE_SIZE, STATE_SIZE);
    for j in 0..STATE_SIZE {
        let h = 1e-7 * (1.0 + model.equilibrium[j].abs());
        let (mut plus, mut minus) = (model.equilibrium, model.equilibrium);
        plus[j] += h;
        minus[j] -= h;
        let (mut fp, mut fm) = ([0.0; STATE_SIZE], [0.0; STATE_SIZE]);
        model.derivatives(&plus, &u, &mut fp);
        model.derivatives(&minus, &u, &mut fm);
        for i in 0..STATE_SIZE {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let mut ev: Vec<_> = a.complex_eigenvalues().iter().copied().filter(|l| l.norm() > 1e-3).collect();
    ev.sort_by(|x, y| x.im.abs().partial_cmp(&y.im.abs()).unwrap());
    ev
}

#[test]
fn the_equilibrium_is_stable_and_the_undamped_modes_are_oscillatory() {
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let ev = eigenvalues(&model);
    // 22 DOF: 44 non-zero eigenvalues.
    assert_eq!(ev.len(), 44, "{ev:?}");
    for l in &ev {
        assert!(l.re < 0.0, "unstable or undamped eigenvalue {l}");
    }
    let mut modes: Vec<(f64, f64)> = ev.iter().filter(|l| l.im > 0.0).map(|l| (l.norm() / (2.0 * std::f64::consts::PI), -l.re / l.norm())).collect();
    modes.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    for (f, zeta) in &modes {
        eprintln!("mode {f:8.2} Hz, damping ratio {zeta:.3}");
    }
    let undamped = SagittalSpine::new(SagittalSpineParameters::default().without_damping()).unwrap();
    for l in eigenvalues(&undamped) {
        assert!(l.re.abs() < 1e-6 * l.norm(), "undamped eigenvalue {l} has a real part");
    }
    // Without enough soft-tissue restraint on the thorax the passive column buckles.
    let mut weak = SagittalSpineParameters::default();
    weak.bodies[THORAX].soft_tissue_stiffness_nm_per_rad = 20.0;
    let weak = SagittalSpine::new(weak).unwrap();
    assert!(eigenvalues(&weak).iter().any(|l| l.re > 0.0), "a thorax on 20 N·m/rad should buckle");
}
