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
