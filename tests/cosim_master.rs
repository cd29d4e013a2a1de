//! The co-simulation master (`cosim::master`) against hand-written exchanges of two small
//! discrete models, its errors, and the connection tables of the repository.

use seated_human::cosim::ValueReference;
use seated_human::cosim::master::{
    ConnectionTable, Exchange, Master, MasterError, ModelInstance, Participant, Scheme, Signal,
};
use seated_human::cosim::ModelError;

/// A first-order low-pass, stepped exactly for a held input: x' = (u + slope·τ − x)/τ;
/// output y = x + feedthrough·u (direct feedthrough when `feedthrough` ≠ 0).
struct Lag {
    time_constant_s: f64,
    feedthrough: f64,
    x: f64,
    u: f64,
    slope: f64,
}

const U: ValueReference = ValueReference::new(0);
const Y: ValueReference = ValueReference::new(1);

impl Lag {
    fn new(time_constant_s: f64, feedthrough: f64, x: f64) -> Lag {
        Lag { time_constant_s, feedthrough, x, u: 0.0, slope: 0.0 }
    }

    fn output(&self) -> f64 {
        self.x + self.feedthrough * self.u
    }

    fn advance(&mut self, h: f64) {
        let decay = (-h / self.time_constant_s).exp();
        // exact response to u(t) = u + slope·t
        let steady = self.u - self.slope * self.time_constant_s;
        self.x = steady + (self.x - steady) * decay + self.slope * h;
    }
}

impl Participant for Lag {
    fn value_reference(&self, variable: &str) -> Option<ValueReference> {
        match variable {
            "u" => Some(U),
            "y" => Some(Y),
            _ => None,
        }
    }

    fn set_reals(&mut self, value_references: &[ValueReference], values: &[f64]) -> Result<(), ModelError> {
        for (r, v) in value_references.iter().zip(values) {
            match *r {
                U => self.u = *v,
                other => return Err(ModelError::Failed(format!("{other} is not an input"))),
            }
        }
        Ok(())
    }

    fn get_reals(&mut self, value_references: &[ValueReference], values: &mut [f64]) -> Result<(), ModelError> {
        for (r, v) in value_references.iter().zip(values) {
            *v = if *r == Y { self.output() } else { self.u };
        }
        Ok(())
    }

    fn do_step(&mut self, _current_time_s: f64, step_size_s: f64) -> Result<(), ModelError> {
        if self.u.abs() > 10.0 {
            return Err(ModelError::InvalidValue { variable: "u".into(), message: format!("{} is beyond ±10", self.u) });
        }
        self.advance(step_size_s);
        Ok(())
    }

    fn takes_input_derivatives(&self) -> bool {
        true
    }

    fn set_first_derivatives(&mut self, _value_references: &[ValueReference], derivatives: &[f64]) -> Result<(), ModelError> {
        self.slope = derivatives[0];
        Ok(())
    }
}

/// `a.y → b.u` and `b.y → a.u`, with a minus sign through b's gain so the loop settles.
fn table() -> ConnectionTable {
    ConnectionTable::parse(
        "two lags",
        "# two lags in a loop\nfrom_instance,from_variable,to_instance,to_variable\na,y,b,u\nb,y,a,u\n",
    )
    .unwrap()
}

fn pair() -> (Lag, Lag) {
    (Lag::new(0.05, 0.3, 1.0), Lag::new(0.02, -0.5, -0.2))
}

const STEP_S: f64 = 0.01;
const STOP_S: f64 = 0.5;

fn signals() -> [Signal<'static>; 2] {
    [Signal { instance: "a", variable: "y" }, Signal { instance: "b", variable: "y" }]
}

fn run(a: &mut Lag, b: &mut Lag, scheme: Scheme) -> Result<Vec<Vec<f64>>, MasterError> {
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("a", a), ("b", b)];
    Ok(Master::new(instances, &table(), scheme)?.run(STEP_S, STOP_S, &signals())?.columns)
}

/// The exchange written out by hand: `sequential` re-reads b's output after setting its
/// input from a's new output; `extrapolate` passes the slope of the last two values.
fn by_hand(sequential: bool, extrapolate: bool) -> Vec<Vec<f64>> {
    let (mut a, mut b) = pair();
    let (mut a_to_b, mut b_to_a) = (a.output(), b.output());
    let mut previous: Option<(f64, f64)> = None;
    let mut columns = vec![vec![a.output()], vec![b.output()]];
    for _ in 0..(STOP_S / STEP_S).round() as usize {
        b.u = a_to_b;
        a.u = b_to_a;
        if let (true, Some((ab, ba))) = (extrapolate, previous) {
            b.slope = (a_to_b - ab) / STEP_S;
            a.slope = (b_to_a - ba) / STEP_S;
        }
        previous = Some((a_to_b, b_to_a));
        a.advance(STEP_S);
        b.advance(STEP_S);
        a_to_b = a.output();
        if sequential {
            b.u = a_to_b;
        }
        b_to_a = b.output();
        columns[0].push(a.output());
        columns[1].push(b.output());
    }
    columns
}

#[test]
fn the_master_reproduces_the_hand_written_exchanges_exactly() {
    for (exchange, extrapolate_inputs) in [(Exchange::Jacobi, false), (Exchange::Sequential, false), (Exchange::Jacobi, true)] {
        let (mut a, mut b) = pair();
        let columns = run(&mut a, &mut b, Scheme { exchange, extrapolate_inputs }).unwrap();
        assert_eq!(columns, by_hand(exchange == Exchange::Sequential, extrapolate_inputs), "{exchange:?}, extrapolation {extrapolate_inputs}");
        assert_eq!(columns[0].len(), 51);
        if exchange == Exchange::Sequential || extrapolate_inputs {
            // b's direct feedthrough, or the input slopes: the scheme changes the run
            assert_ne!(columns, by_hand(false, false), "{exchange:?}, extrapolation {extrapolate_inputs}");
        }
    }
}

/// The error of wiring the pair by the connections `rows` (the table after its header).
fn wiring_error(rows: &str) -> MasterError {
    let (mut a, mut b) = pair();
    let table = ConnectionTable::parse("t.csv", &format!("from_instance,from_variable,to_instance,to_variable\n{rows}")).unwrap();
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("a", &mut a), ("b", &mut b)];
    Master::new(instances, &table, Scheme::default()).err().expect("a wiring error")
}

#[test]
fn a_connection_naming_an_unknown_variable_fails_naming_instance_and_variable() {
    let error = wiring_error("a,y,b,u\nb,force,a,u\n");
    assert_eq!(error, MasterError::UnknownVariable { instance: "b".into(), variable: "force".into() });
    assert_eq!(error.to_string(), "instance b has no Real variable force");
}

#[test]
fn unknown_instances_inputs_driven_twice_and_unknown_recorded_signals_fail() {
    assert_eq!(wiring_error("a,y,c,u\n").to_string(), "no instance named c");
    assert_eq!(wiring_error("a,y,b,u\nb,y,b,u\n").to_string(), "input u of b is connected twice");
    let (mut a, mut b) = pair();
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("a", &mut a), ("b", &mut b)];
    let mut master = Master::new(instances, &table_of_one(), Scheme::default()).unwrap();
    let error = master.run(STEP_S, STOP_S, &[Signal { instance: "a", variable: "x" }]).err().expect("unknown signal");
    assert_eq!(error, MasterError::UnknownVariable { instance: "a".into(), variable: "x".into() });
}

fn table_of_one() -> ConnectionTable {
    ConnectionTable::parse("t.csv", "from_instance,from_variable,to_instance,to_variable\na,y,b,u\n").unwrap()
}

#[test]
fn a_failing_step_names_the_instance_and_time() {
    let (mut a, mut b) = pair();
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("a", &mut a), ("b", &mut b)];
    let run = Master::new(instances, &table(), Scheme::default()).unwrap().run(STEP_S, 0.0, &signals()).unwrap();
    assert_eq!(run.columns[0].len(), 1, "no step: only the initial sample");
    // b's output rises from 4.5 towards 13.5 and drives a beyond the ±10 it accepts
    let (mut a, mut b) = (Lag::new(0.05, 0.3, 1.0), Lag::new(0.02, 0.5, 0.0));
    b.u = 9.0;
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("a", &mut a), ("b", &mut b)];
    let table = ConnectionTable::parse("t.csv", "from_instance,from_variable,to_instance,to_variable
b,y,a,u
").unwrap();
    let error = Master::new(instances, &table, Scheme::default()).unwrap().run(STEP_S, STOP_S, &signals()).err().expect("out of range");
    match &error {
        MasterError::Model { instance, time_s, error: ModelError::InvalidValue { variable, .. } } => {
            assert_eq!((instance.as_str(), variable.as_str()), ("a", "u"));
            assert!(*time_s > 0.0 && *time_s < STOP_S, "{error}");
        }
        other => panic!("{other:?}"),
    }
    assert!(error.to_string().starts_with("a at t = "), "{error}");
}

#[test]
fn table_files_that_are_not_connection_tables_fail_naming_file_and_line() {
    let error = ConnectionTable::parse("t.csv", "from,to\na,y,b,u\n").unwrap_err();
    assert_eq!(error.to_string(), "t.csv, line 1: expected the header from_instance,from_variable,to_instance,to_variable, found from,to");
    let error = ConnectionTable::parse("t.csv", "# note\nfrom_instance,from_variable,to_instance,to_variable\na,y,b\n").unwrap_err();
    assert_eq!(error.to_string(), "t.csv: line 3, column 4: 3 fields, the header has 4");
    let error = ConnectionTable::parse("t.csv", "from_instance,from_variable,to_instance,to_variable\na,,b,u\n").unwrap_err();
    assert_eq!(error.to_string(), "t.csv, line 2: column 2 (from_variable) is empty");
    // What a spreadsheet writes: a byte-order mark, `;`, quoted names.
    let table = ConnectionTable::parse("t.csv", "\u{feff}from_instance;from_variable;to_instance;to_variable\r\n\"a\";\"y\";b;u\r\n").unwrap();
    assert_eq!(table.connections.len(), 1);
    assert_eq!((table.connections[0].from_instance.as_str(), table.connections[0].from_variable.as_str()), ("a", "y"));
}

#[test]
fn the_repository_tables_wire_the_registered_models_by_name() {
    use seated_human::cosim::bindings;
    use seated_human::cosim::{generated, ModelFactory, Values};
    let instance = |factory: ModelFactory, values: Values| ModelInstance::new(factory(&values, &Default::default()).unwrap(), values);
    let mut human = instance(bindings::seated_human::create, Values::new(&generated::seated_human::DESCRIPTION));
    let mut vehicle = instance(bindings::seat_vehicle::create, Values::new(&generated::seat_vehicle::DESCRIPTION));
    let mut driver = instance(bindings::suspended_driver::create, Values::new(&generated::suspended_driver::DESCRIPTION));
    let table = ConnectionTable::seated_human_in_vehicle();
    assert_eq!(table.connections.len(), 8);
    assert!(table.connections.iter().all(|c| c.from_variable == c.to_variable), "connected by the same names");
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("human", &mut human), ("vehicle", &mut vehicle)];
    Master::new(instances, &table, Scheme::default()).unwrap();
    let table = ConnectionTable::suspended_driver_in_vehicle();
    assert_eq!(table.connections.len(), 2);
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("vehicle", &mut vehicle), ("driver", &mut driver)];
    Master::new(instances, &table, Scheme::default()).unwrap();
}
