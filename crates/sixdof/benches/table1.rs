//! The report's Table I tricyclic case from 0 to 3 s at rtol = 1e-10, and the
//! cost of one right-hand-side evaluation.

use criterion::{Criterion, criterion_group, criterion_main};
use sixdof::{Dynamics, RigidBody, TimeGrid};
use std::hint::black_box;

#[path = "../tests/it/common.rs"]
mod common;

fn run(c: &mut Criterion) {
    // Table I tricyclic case as the report ran it, at the default rtol = 1e-10
    // (in the default, non-rolling frame).
    let sim = common::table1(2.0, 10.0, true);
    assert_eq!(sim.integrator.rtol, 1e-10);
    let grid = TimeGrid::with_len(0.0, 0.05, 61).expect("a valid grid");
    let stats = sim.run(&grid).expect("Table I runs").stats;
    eprintln!("table1 0-3 s, rtol 1e-10: {stats:?}");
    c.bench_function("table1_tricyclic_0_to_3s_rtol_1e-10", |b| {
        b.iter(|| sim.run(black_box(&grid)).expect("Table I runs"))
    });
    let mut body_form = sim.clone();
    body_form.frame = sixdof::Frame::Body;
    let body_stats = body_form.run(&grid).expect("Table I runs").stats;
    eprintln!("table1 0-3 s, rtol 1e-10, body frame: {body_stats:?}");
    c.bench_function("table1_tricyclic_0_to_3s_rtol_1e-10_body_frame", |b| {
        b.iter(|| body_form.run(black_box(&grid)).expect("Table I runs"))
    });
    let body = RigidBody::new(sim.vehicle, sim.aero, sim.environment).expect("valid");
    let y = sim.initial.state();
    c.bench_function("rigid_body_derivative", |b| {
        b.iter(|| body.derivative(0.0, black_box(&y)))
    });
    let non_rolling = sixdof::NonRolling { body: &body };
    let y_n = sixdof::frames::to_non_rolling_state(&y);
    c.bench_function("non_rolling_derivative", |b| {
        b.iter(|| non_rolling.derivative(0.0, black_box(&y_n)))
    });
}

criterion_group!(benches, run);
criterion_main!(benches);
