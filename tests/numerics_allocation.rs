//! A step with a cached step size must not allocate (it runs inside fmi2DoStep), nor may
//! fmi2GetDirectionalDerivative on a built model (a master may call it every step), nor the
//! fmi2SetReal, fmi2DoStep, fmi2GetReal calls of a step after the first.

mod common;

use nalgebra::DMatrix;
use seated_human::numerics::discretisation::Simulator;
use seated_human::numerics::state_space::StateSpace;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct CountingAllocator;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

#[test]
fn cached_step_and_output_do_not_allocate() {
    let n = 12;
    let a = DMatrix::from_fn(n, n, |i, j| if i == j { -10.0 - i as f64 } else { 0.1 * ((i + 2 * j) % 5) as f64 - 0.2 });
    let b = DMatrix::from_fn(n, 3, |i, j| ((i + j) % 3) as f64);
    let c = DMatrix::from_fn(4, n, |i, j| ((i * j) % 4) as f64);
    let mut sim = Simulator::new(StateSpace::unnamed(a, b, c, DMatrix::zeros(4, 3))).unwrap();
    let (u0, u1, u2) = ([1.0, 2.0, 3.0], [0.1, 0.2, 0.3], [0.0, 1.0, 0.0]);
    let mut y = [0.0; 4];
    sim.step(&u0, &u1, &u2, 1e-3).unwrap();
    sim.step(&u0, &u1, &u2, 2e-3).unwrap();

    COUNTING.with(|c| c.set(true));
    for i in 0..100 {
        let h = if i % 2 == 0 { 1e-3 } else { 2e-3 };
        sim.step(&u0, &u1, &u2, h).unwrap();
        sim.step_zero_order_hold(&u0, h).unwrap();
        sim.output_into(&u0, &mut y).unwrap();
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.with(|a| a.get()), 0);
}

#[test]
fn directional_derivative_does_not_allocate() {
    use seated_human::cosim::generated::seated_human::{vr, GUID};
    use seated_human::fmi::{fmi2FreeInstance, fmi2GetDirectionalDerivative, types::fmi2Status};
    let log = common::Log::default();
    let c = common::initialized_fmu(&log, GUID, &[(vr::PELVIS_TISSUE_SOFTENING, 2000.0)]);
    let unknowns = [vr::FEET_FX, vr::FEET_FZ, vr::PELVIS_AZ, vr::L5S1_FC];
    let knowns = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
    let (dv, mut out) = ([1.0, -1.0, 0.5, 2.0], [0.0; 4]);
    COUNTING.with(|c| c.set(true));
    for _ in 0..100 {
        let status = fmi2GetDirectionalDerivative(c, unknowns.as_ptr().cast(), 4, knowns.as_ptr().cast(), 4, dv.as_ptr(), out.as_mut_ptr());
        assert_eq!(status, fmi2Status::fmi2OK);
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.with(|a| a.get()), 0);
    assert!(out[1] != 0.0, "{out:?}");
    fmi2FreeInstance(c);
}

#[test]
fn set_step_get_calls_do_not_allocate_after_the_first() {
    use seated_human::cosim::generated::seated_human::{vr, GUID, OUTPUT_VRS};
    use seated_human::fmi::{fmi2DoStep, fmi2FreeInstance, fmi2GetReal, fmi2SetReal, types::fmi2Status};
    let log = common::Log::default();
    let c = common::initialized_fmu(&log, GUID, &[]);
    let inputs = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ].map(|r| r.get());
    let outputs = OUTPUT_VRS.map(|r| r.get());
    let (mut y, mut t) = ([0.0; OUTPUT_VRS.len()], 0.0);
    let mut calls = |k: usize| {
        let u = [0.1, 0.2 * (k % 5) as f64, 0.0, -0.1];
        assert_eq!(fmi2SetReal(c, inputs.as_ptr(), inputs.len(), u.as_ptr()), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2Status::fmi2OK);
        t += 1e-3;
        assert_eq!(fmi2GetReal(c, &outputs[4], 1, &mut y[4]), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetReal(c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()), fmi2Status::fmi2OK);
    };
    calls(0);
    COUNTING.with(|c| c.set(true));
    for k in 1..100 {
        calls(k);
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.with(|a| a.get()), 0);
    assert!(y[4] > 100.0, "{y:?}");
    fmi2FreeInstance(c);
}
