//! Modal exact stepping against the dense path: for every linear FMU (and every SeatedHuman
//! posture, with the cushion, the disc damping, the feet on the seat and the nonlinear
//! pelvis tissue), a 60 s random ride at 1 ms and at 10 ms steps gives the same outputs
//! within 1e-10 of each output's dynamic range; the modal path is the one taken, except
//! where the static-gain check sends a model to the dense path (SemiSupineHuman). A
//! classically damped SeatedHuman takes its modal form from its undamped modes (no Schur
//! decomposition), and the test checks that this form is the one taken.

use seated_human::cosim::ValueReference;
use seated_human::cosim::bindings;
use seated_human::cosim::generated::{seated_human as human, semi_supine_human, standing_human, suspended_driver};
use seated_human::cosim::linear_fmu::LinearDefinition;
use seated_human::cosim::{ModelContext, Value, Values};
use seated_human::numerics::feedback::FeedbackSimulator;
use seated_human::numerics::modal_stepping::{ModalSimulator, NoModalForm};
use seated_human::numerics::state_space::StateSpace;
use nalgebra::DMatrix;

/// Piecewise-linear random signals in [−1, 1], a knot every 20 ms (a deterministic
/// generator, so a failure repeats).
struct RandomRide {
    seed: u64,
    knots: Vec<Vec<f64>>,
}

impl RandomRide {
    fn new(inputs: usize, duration_s: f64) -> Self {
        let mut ride = RandomRide { seed: 0x2545_f491_4f6c_dd1d, knots: Vec::new() };
        let count = (duration_s / 0.02).ceil() as usize + 2;
        ride.knots = (0..count).map(|_| (0..inputs).map(|_| ride.next_uniform()).collect()).collect();
        ride
    }

    fn next_uniform(&mut self) -> f64 {
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 7;
        self.seed ^= self.seed << 17;
        (self.seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    /// Value and slope of input `i` at time `t`.
    fn at(&self, i: usize, t: f64) -> (f64, f64) {
        let k = (t / 0.02 + 1e-9).floor() as usize;
        let (a, b) = (self.knots[k][i], self.knots[k + 1][i]);
        let slope = (b - a) / 0.02;
        (a + slope * (t - k as f64 * 0.02), slope)
    }
}

/// Largest difference of each output over the run, relative to the dense output's largest
/// departure from its static value; the modal path as the FMU takes it (in the form of the
/// undamped modes where the model is classically damped).
fn largest_relative_difference(definition: &LinearDefinition, step_s: f64) -> (f64, String) {
    let ss = &definition.state_space;
    let modal = FeedbackSimulator::with_modes(ss.clone(), definition.feedback.clone(), definition.modes.as_ref()).unwrap();
    let dense = FeedbackSimulator::dense(ss.clone(), definition.feedback.clone()).unwrap();
    assert!(modal.is_modal(), "the modal path is taken");
    assert!(!dense.is_modal());
    compare(definition, modal, dense, step_s, 1)
}

/// The dense path against itself with each step split in two: the roundoff floor of the
/// reference.
fn dense_split_difference(definition: &LinearDefinition, step_s: f64) -> (f64, String) {
    let ss = &definition.state_space;
    let dense = FeedbackSimulator::dense(ss.clone(), definition.feedback.clone()).unwrap();
    let split = FeedbackSimulator::dense(ss.clone(), definition.feedback.clone()).unwrap();
    compare(definition, split, dense, step_s, 2)
}

fn compare(definition: &LinearDefinition, mut modal: FeedbackSimulator, mut dense: FeedbackSimulator, step_s: f64, split: usize) -> (f64, String) {
    let ss = &definition.state_space;
    let (nu, ny) = (ss.input_count(), ss.output_count());
    let ride = RandomRide::new(nu, 60.0);
    let steps = (60.0 / step_s).round() as usize;
    let (mut difference, mut range) = (vec![0.0f64; ny], vec![0.0f64; ny]);
    let (mut u0, mut u1) = (vec![0.0; nu], vec![0.0; nu]);
    let (mut ym, mut yd) = (vec![0.0; ny], vec![0.0; ny]);
    for k in 0..steps {
        let t = k as f64 * step_s;
        for i in 0..nu {
            (u0[i], u1[i]) = ride.at(i, t);
        }
        modal.output_into(&u0, &mut ym).unwrap();
        dense.output_into(&u0, &mut yd).unwrap();
        for o in 0..ny {
            difference[o] = difference[o].max((ym[o] - yd[o]).abs());
            range[o] = range[o].max((yd[o] - ss.output_offset[o]).abs());
        }
        for j in 0..split {
            let tau = j as f64 * step_s / split as f64;
            let start: Vec<f64> = (0..nu).map(|i| u0[i] + u1[i] * tau).collect();
            modal.step(&start, &u1, &vec![0.0; nu], step_s / split as f64).unwrap();
        }
        dense.step(&u0, &u1, &vec![0.0; nu], step_s).unwrap();
    }
    (0..ny)
        .filter(|&o| range[o] > 0.0)
        .map(|o| (difference[o] / range[o], ss.outputs[o].name.clone()))
        .fold((0.0, String::new()), |a, b| if b.0 > a.0 { b } else { a })
}

fn human_values(changes: &[(ValueReference, Value)]) -> Values {
    let mut values = Values::new(&human::DESCRIPTION);
    for (vr, value) in changes {
        values.set(*vr, value.clone()).unwrap();
    }
    values
}

#[test]
fn modal_steps_agree_with_dense_steps_on_every_linear_fmu() {
    let context = ModelContext::default();
    let mut cases: Vec<(String, LinearDefinition)> = Vec::new();
    for posture in 1..=3 {
        let values = human_values(&[(human::vr::POSTURE, Value::Integer(posture))]);
        cases.push((format!("SeatedHuman posture {posture}"), bindings::seated_human::definition(&values, &context).unwrap()));
    }
    let variants: [(&str, Vec<(ValueReference, Value)>); 4] = [
        ("feet on the seat", vec![(human::vr::FEET_ON_SEAT, Value::Boolean(true))]),
        ("cushion 1.2e5 N/m, 600 N·s/m", vec![(human::vr::CUSHION_STIFFNESS, Value::Real(1.2e5)), (human::vr::CUSHION_DAMPING, Value::Real(600.0))]),
        ("disc damping 400 N·s/m", vec![(human::vr::DISC_DAMPING, Value::Real(400.0))]),
        ("pelvis tissue softening 150 1/m", vec![(human::vr::PELVIS_TISSUE_SOFTENING, Value::Real(150.0))]),
    ];
    for (name, changes) in variants {
        let definition = bindings::seated_human::definition(&human_values(&changes), &context).unwrap();
        cases.push((format!("SeatedHuman {name}"), definition));
    }
    let semi_supine = Values::new(&semi_supine_human::DESCRIPTION);
    cases.push(("SemiSupineHuman".into(), bindings::semi_supine::definition(&semi_supine, &context).unwrap()));
    let standing = Values::new(&standing_human::DESCRIPTION);
    cases.push(("StandingHuman".into(), bindings::standing::definition(&standing, &context).unwrap()));
    let driver = Values::new(&suspended_driver::DESCRIPTION);
    cases.push(("SuspendedDriver".into(), bindings::suspended_driver::definition(&driver, &context).unwrap()));

    let mut failures = Vec::new();
    for (name, definition) in &cases {
        if name.starts_with("SemiSupineHuman") {
            // Its head and pelvis accelerations are small differences of the forces of very
            // stiff contact elements (eigenvalues to −2.4e8 1/s): in modal coordinates they
            // cancel to 5e-8 of their static gain, so the model keeps the dense path.
            match ModalSimulator::new(definition.state_space.clone()) {
                Err(NoModalForm::OutputCancellation { relative_difference }) => {
                    eprintln!("{name}: dense path (static gains differ by {relative_difference:.2e} in modal coordinates)");
                    assert!(!FeedbackSimulator::new(definition.state_space.clone(), None).unwrap().is_modal());
                    continue;
                }
                other => panic!("{name}: expected the dense path, got {:?}", other.map(|s| s.condition_number)),
            }
        }
        if let Some(modes) = &definition.modes {
            let taken = ModalSimulator::with_second_order_modes(definition.state_space.clone(), modes);
            eprintln!("{name}: classically damped, modal form from the undamped modes: {:?}", taken.as_ref().map(|s| s.condition_number));
            assert!(taken.is_ok(), "{name}: the undamped modes' form is refused: {:?}", taken.err());
        }
        for step_s in [1e-3, 1e-2] {
            let (difference, output) = largest_relative_difference(definition, step_s);
            let (floor, floor_output) = dense_split_difference(definition, step_s);
            eprintln!("{name}, h = {step_s} s: largest relative difference {difference:.2e} ({output}); dense h vs h/2 twice {floor:.2e} ({floor_output})");
            if difference > 1e-10 {
                failures.push(format!("{name}, h = {step_s} s: {output} differs by {difference:e} of its range"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// A small model of real and oscillating modes (overdamped and underdamped pairs of
/// coupled masses) and five inputs: the modal step over blocks of 1 and 2 states, with
/// more driven inputs than the step over pairs adds in one pass.
fn mixed_modes() -> StateSpace {
    let (k, c) = ([400.0, 900.0, 2500.0], [90.0, 4.0, 12.0]);
    let mut a = DMatrix::zeros(6, 6);
    for i in 0..3 {
        a[(2 * i, 2 * i + 1)] = 1.0;
        a[(2 * i + 1, 2 * i)] = -k[i];
        a[(2 * i + 1, 2 * i + 1)] = -c[i];
    }
    a[(3, 0)] = 30.0;
    a[(5, 2)] = 20.0;
    let b = DMatrix::from_fn(6, 5, |i, j| if i % 2 == 1 { 1.0 + 0.1 * ((i + j) % 3) as f64 } else { 0.0 });
    let cm = DMatrix::from_fn(2, 6, |i, j| ((i + 2 * j) % 5) as f64 - 1.5);
    StateSpace::unnamed(a, b, cm, DMatrix::from_fn(2, 5, |i, j| 0.01 * (i + j) as f64))
}

/// A held input (no rates) steps as the full step with zero rates, bit for bit, on every
/// path: modal over pairs (SeatedHuman), modal over blocks of 1 and 2 states with more
/// columns than one pass adds, dense (SemiSupineHuman), and with the nonlinear pelvis
/// tissue's feedback.
#[test]
fn a_held_input_steps_as_zero_rates_bit_for_bit() {
    let context = ModelContext::default();
    let human = bindings::seated_human::definition(&human_values(&[]), &context).unwrap();
    let tissue = bindings::seated_human::definition(&human_values(&[(human::vr::PELVIS_TISSUE_SOFTENING, Value::Real(150.0))]), &context).unwrap();
    let semi_supine = bindings::semi_supine::definition(&Values::new(&semi_supine_human::DESCRIPTION), &context).unwrap();
    let cases: [(&str, StateSpace, Option<seated_human::numerics::feedback::Feedback>); 4] = [
        ("SeatedHuman", human.state_space.clone(), None),
        ("mixed real and oscillating modes", mixed_modes(), None),
        ("SemiSupineHuman (dense)", semi_supine.state_space.clone(), None),
        ("SeatedHuman with the nonlinear tissue", tissue.state_space.clone(), tissue.feedback.clone()),
    ];
    for (name, ss, feedback) in cases {
        let nu = ss.input_count();
        let mut held = FeedbackSimulator::new(ss.clone(), feedback.clone()).unwrap();
        let mut full = held.clone();
        let ride = RandomRide::new(nu, 1.0);
        let zeros = vec![0.0; nu];
        let (mut yh, mut yf) = (vec![0.0; ss.output_count()], vec![0.0; ss.output_count()]);
        for k in 0..400 {
            let step_s = if k % 3 == 2 { 2.5e-3 } else { 1e-3 };
            // Some inputs at zero now and then: the columns driven change from step to step.
            let u: Vec<f64> = (0..nu).map(|i| if (k + i) % 5 == 0 { 0.0 } else { 50.0 * ride.at(i, 0.002 * k as f64).0 }).collect();
            held.step_zero_order_hold(&u, step_s).unwrap();
            full.step(&u, &zeros, &zeros, step_s).unwrap();
            held.output_into(&u, &mut yh).unwrap();
            full.output_into(&u, &mut yf).unwrap();
            assert_eq!(held.state(), full.state(), "{name}: step {k}");
            assert_eq!(yh, yf, "{name}: step {k}");
        }
        assert!(held.state().iter().any(|&x| x != 0.0), "{name}: the ride moved the state");
        eprintln!("{name}: {} path, 400 held steps equal to zero-rate steps", if held.is_modal() { "modal" } else { "dense" });
    }
}

/// A held step refuses what the full step refuses, named as it names it, and changes
/// nothing then; a zero step is no step.
#[test]
fn a_held_step_refuses_bad_input() {
    use seated_human::numerics::discretisation::DiscretisationError;
    let mut modal = ModalSimulator::new(mixed_modes()).unwrap();
    let good = [0.5, -1.0, 0.0, 2.0, 1.0];
    modal.step_zero_order_hold(&good, 1e-3).unwrap();
    let before = modal.state();
    let mut nan = good;
    nan[3] = f64::NAN;
    let err = modal.step_zero_order_hold(&nan, 1e-3).unwrap_err();
    assert_eq!(err, DiscretisationError::NonFiniteInput { argument: "input", index: 3 });
    let mut rate = [0.0; 5];
    rate[1] = f64::INFINITY;
    let err = modal.step(&good, &rate, &[0.0; 5], 1e-3).unwrap_err();
    assert_eq!(err, DiscretisationError::NonFiniteInput { argument: "first input derivative", index: 1 });
    assert!(matches!(modal.step_zero_order_hold(&good[..4], 1e-3), Err(DiscretisationError::InputLength { expected: 5, actual: 4, .. })));
    assert!(matches!(modal.step_zero_order_hold(&good, -1e-3), Err(DiscretisationError::InvalidStepSize(_))));
    assert!(matches!(modal.step_zero_order_hold(&good, f64::NAN), Err(DiscretisationError::InvalidStepSize(_))));
    modal.step_zero_order_hold(&good, 0.0).unwrap();
    assert_eq!(modal.state(), before, "refused steps and a zero step leave the state as it was");
}
