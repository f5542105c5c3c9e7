//! The report's Table I tricyclic case from 0 to 3 s at rtol = 1e-10, and the
//! cost of one right-hand-side evaluation.

use criterion::{Criterion, criterion_group, criterion_main};
use sixdof::{
    Aerodynamics, DynamicPressure, Dynamics, Environment, InertiaTensor, InitialConditions,
    IntegratorConfig, OutputGrid, Reference, RigidBody, Simulation, Units, Vehicle,
};
use std::hint::black_box;

fn table1() -> Simulation {
    Simulation {
        vehicle: Vehicle {
            mass: 1.0,
            inertia: InertiaTensor::axisymmetric(3.37, 101.0),
            reference: Reference {
                area: 0.442,
                length: 0.75,
            },
        },
        aero: Aerodynamics {
            cm_alpha: -30.0,
            cm_q_plus_alphadot: -1400.0,
            cm_delta: 30.0,
            delta_rad: 2f64.to_radians(),
            ..Default::default()
        },
        environment: Environment {
            units: Units::FtSlugS,
            gravity: true,
            dynamic_pressure: DynamicPressure::Constant {
                dynamic_pressure: 400.35,
                speed: 5000.0,
            },
        },
        initial: InitialConditions {
            speed: 5000.0,
            flight_path_rad: 1f64.to_radians(),
            alpha_rad: 10f64.to_radians(),
            spin_rad_s: 37.7,
            ..Default::default()
        },
        integrator: IntegratorConfig {
            rtol: 1e-10,
            ..Default::default()
        },
    }
}

fn run(c: &mut Criterion) {
    let sim = table1();
    let grid = OutputGrid {
        t0_s: 0.0,
        dt_s: 0.05,
        len: 61,
    };
    let stats = sim.run(&grid).expect("Table I runs").stats;
    eprintln!("table1 0-3 s, rtol 1e-10: {stats:?}");
    c.bench_function("table1_tricyclic_0_to_3s_rtol_1e-10", |b| {
        b.iter(|| sim.run(black_box(&grid)).expect("Table I runs"))
    });
    let body = RigidBody::new(sim.vehicle, sim.aero, sim.environment).expect("valid");
    let y = sim.initial.state();
    c.bench_function("rigid_body_derivative", |b| {
        b.iter(|| body.derivative(0.0, black_box(&y)))
    });
}

criterion_group!(benches, run);
criterion_main!(benches);
