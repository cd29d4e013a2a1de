//! The SeatVehicle model: static equilibrium, road statistics, end stops, and the FMU
//! adapter through the registry (same FMI layer as SeatedHuman).

use seated_human::cosim::generated::seat_vehicle::{self, vr};
use seated_human::cosim::registry;
use seated_human::cosim::{InputDerivatives, Values};
use seated_human::models::seat_vehicle::road::Road;
use seated_human::models::seat_vehicle::{rk4_step, SeatVehicle, SeatVehicleParameters, DOF, Z_C, Z_S};
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters};

#[test]
fn default_static_loads_are_those_of_the_default_occupant_with_feet_on_the_floor() {
    let human = SeatedHuman::new(&SeatedHumanParameters { feet_on_seat: false, ..Default::default() }).unwrap();
    let seat = human.static_output("seat_Fz").unwrap();
    let feet = human.static_output("feet_Fz").unwrap();
    let p = SeatVehicleParameters::default();
    println!("default occupant: seat_Fz {seat:.3} N, feet_Fz {feet:.3} N");
    assert!((p.seat_static_load - seat).abs() < 0.5, "seat_static_load {} vs {seat}", p.seat_static_load);
    assert!((p.feet_static_load - feet).abs() < 0.5, "feet_static_load {} vs {feet}", p.feet_static_load);
}

fn run(values: &Values, steps: usize, h: f64, mut each: impl FnMut(f64, &Values)) {
    let model = registry::find_by_guid(seat_vehicle::GUID).expect("SeatVehicle is registered");
    let mut instance = (model.factory)(values, &Default::default()).unwrap();
    let mut v = values.clone();
    for k in 0..steps {
        instance.do_step(k as f64 * h, h, &v, &InputDerivatives::default()).unwrap();
        instance.write_outputs(&mut v);
        each((k + 1) as f64 * h, &v);
    }
}

#[test]
fn at_rest_on_a_smooth_road_with_the_static_loads_nothing_moves() {
    let mut values = Values::new(&seat_vehicle::DESCRIPTION);
    values.set_integer(vr::ROAD_CLASS, 0);
    run(&values, 500, 1e-3, |_, v| {
        for r in [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ, vr::SEAT_DEFLECTION] {
            assert!(v.real(r).abs() < 1e-12);
        }
    });
}

#[test]
fn a_static_overload_settles_at_load_over_stiffness() {
    let mut values = Values::new(&seat_vehicle::DESCRIPTION);
    values.set_integer(vr::ROAD_CLASS, 0);
    let extra = 100.0;
    values.set_real(vr::SEAT_FZ, values.real(vr::SEAT_STATIC_LOAD) + extra);
    let k = values.real(vr::SEAT_STIFFNESS);
    let mut last = 0.0;
    run(&values, 8000, 1e-3, |_, v| last = v.real(vr::SEAT_DEFLECTION));
    // the seat spring and the cab mounts / axles in series carry the extra load; the seat
    // deflection alone is −extra/k
    assert!((last + extra / k).abs() < 1e-4 * extra / k + 1e-7, "deflection {last}, expected {}", -extra / k);
}

#[test]
fn end_stops_carry_a_load_beyond_the_travel() {
    let mut values = Values::new(&seat_vehicle::DESCRIPTION);
    values.set_integer(vr::ROAD_CLASS, 0);
    values.set_real(vr::SEAT_STIFFNESS, 7000.0);
    let extra = 600.0; // 86 mm on the spring alone, beyond the 50 mm travel
    values.set_real(vr::SEAT_FZ, values.real(vr::SEAT_STATIC_LOAD) + extra);
    let (k, travel, k_stop) = (7000.0, values.real(vr::SEAT_TRAVEL), values.real(vr::SEAT_STOP_STIFFNESS));
    let mut last = 0.0;
    run(&values, 8000, 1e-3, |_, v| last = v.real(vr::SEAT_DEFLECTION));
    let expected = -(travel + (extra - k * travel) / (k + k_stop));
    println!("seat deflection under +{extra} N: {last:.5} m (end stops: {expected:.5} m, spring alone {:.5} m)", -extra / k);
    assert!((last - expected).abs() < 1e-5, "{last} vs {expected}");
}

#[test]
fn step_size_independence_of_the_rk4_substepping() {
    // 1 ms and 10 ms communication steps give the same trajectory (the sub-steps are the
    // integration; the communication step only samples it).
    let values = Values::new(&seat_vehicle::DESCRIPTION);
    let mut a = Vec::new();
    run(&values, 2000, 1e-3, |t, v| if ((t * 100.0).round() - t * 100.0).abs() < 1e-9 { a.push(v.real(vr::SEAT_AZ)) });
    let mut b = Vec::new();
    run(&values, 200, 1e-2, |_, v| b.push(v.real(vr::SEAT_AZ)));
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-6 * scale, "{x} vs {y}");
    }
}

/// The FMU samples the road at the RK4 stages by rotating each cosine from an anchor
/// (`Road::sample`); integrated with the road evaluated pointwise at every stage instead,
/// the 20 s ride on the default road (class and speed of the XML) is the same to 1e-10 of
/// the largest value, at 1 ms and at 10 ms steps.
#[test]
fn the_sampled_road_gives_the_ride_of_the_pointwise_road() {
    let values = Values::new(&seat_vehicle::DESCRIPTION);
    let p = SeatVehicleParameters::default();
    let vehicle = SeatVehicle::new(p.clone()).unwrap();
    let force = [0.0, p.seat_static_load, 0.0, p.feet_static_load];
    for step_s in [1e-3, 1e-2] {
        let n = (step_s / p.integration_step).ceil() as usize;
        let h = step_s / n as f64;
        let mut x = [0.0; 2 * DOF];
        let (mut largest, mut worst, mut steps) = ([0.0f64; 2], [0.0f64; 2], 0);
        run(&values, (20.0 / step_s).round() as usize, step_s, |t, v| {
            let t0 = steps as f64 * step_s;
            for j in 0..n {
                let t = t0 + j as f64 * h;
                let road = [vehicle.road_at(t), vehicle.road_at(t + h / 2.0), vehicle.road_at(t + h)];
                rk4_step(&vehicle, &mut x, t, h, &road, |_| force);
            }
            steps += 1;
            let (q, qd) = (x[..DOF].try_into().unwrap(), x[DOF..].try_into().unwrap());
            let floor_az = vehicle.occupant_accelerations(&vehicle.accelerations(&q, &qd, &vehicle.road_at(t), &force))[3];
            for (i, (fmu, pointwise)) in [(v.real(vr::SEAT_DEFLECTION), x[Z_S] - x[Z_C]), (v.real(vr::FLOOR_AZ), floor_az)].into_iter().enumerate() {
                largest[i] = largest[i].max(pointwise.abs());
                worst[i] = worst[i].max((fmu - pointwise).abs());
            }
        });
        println!("{step_s} s steps: seat deflection off by {:.1e} of {:.3e} m, floor a_z by {:.1e} of {:.3e} m/s²", worst[0], largest[0], worst[1], largest[1]);
        for i in 0..2 {
            assert!(largest[i] > 0.0 && worst[i] <= 1e-10 * largest[i], "{step_s} s steps, output {i}: {} of {}", worst[i], largest[i]);
        }
    }
}

#[test]
fn road_class_c_has_the_iso_8608_displacement_rms() {
    let road = Road::new(3, 42, None).unwrap();
    // sample 2 km at 5 cm; beyond the fade-in
    let z: Vec<f64> = (0..40000).map(|i| road.height_and_slope(10.0 + 0.05 * i as f64).0).collect();
    let rms = (z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64).sqrt();
    let expected = road.variance().sqrt();
    println!("class C road rms {rms:.5} m, from the PSD {expected:.5} m");
    assert!((rms / expected - 1.0).abs() < 0.25, "{rms} vs {expected}");
    let vehicle = SeatVehicle::new(SeatVehicleParameters::default()).unwrap();
    assert!(vehicle.seat_natural_frequency() > 1.0 && vehicle.seat_natural_frequency() < 3.0);
}

#[test]
fn xml_start_values_are_the_rust_defaults() {
    use seated_human::studies::coupled::coupled_values;
    use seated_human::models::seated_human::SeatedHumanParameters;
    let p = SeatVehicleParameters::default();
    let (_, from_rust) = coupled_values(&SeatedHumanParameters { feet_on_seat: false, ..Default::default() }, &p).unwrap();
    let xml = Values::new(&seat_vehicle::DESCRIPTION);
    for ((spec, a), (_, b)) in from_rust.iter().zip(xml.iter()) {
        if spec.name.ends_with("_static_load") {
            continue; // the XML holds them rounded to 0.1 N
        }
        assert_eq!(a, b, "{}: Rust default {a:?}, XML start {b:?}", spec.name);
    }
    let loads = (xml.real(vr::SEAT_STATIC_LOAD), xml.real(vr::FEET_STATIC_LOAD));
    assert_eq!(loads, (p.seat_static_load, p.feet_static_load));
}
