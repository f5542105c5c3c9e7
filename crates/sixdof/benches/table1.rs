//! The report's Table I tricyclic case from 0 to 3 s at rtol = 1e-10, and the
//! cost of one right-hand-side evaluation, without and with an aerodynamic
//! deck (every coefficient against Mach number and total angle).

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
    // The same body with every coefficient from a deck of 4 Mach numbers and
    // 8 angles: what the lookups cost per right-hand side.
    let deck = {
        use sixdof::DeckColumn as C;
        let mach = vec![1.0, 2.0, 4.0, 6.0];
        let alpha: Vec<f64> = vec![0.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0];
        let rows = |at_zero: f64, per_rad: f64| -> Vec<Vec<f64>> {
            mach.iter()
                .map(|m: &f64| {
                    alpha
                        .iter()
                        .map(|a: &f64| at_zero + per_rad * (1.0 + 0.05 * m) * a.to_radians())
                        .collect()
                })
                .collect()
        };
        sixdof::Deck::new(
            mach.clone(),
            alpha.clone(),
            vec![
                (C::Cm, rows(0.0, -30.0)),
                (C::Cn, rows(0.0, 10.0)),
                (C::CmMagnus, rows(0.0, 1.0)),
                (C::CmQPlusAlphadot, rows(-1400.0, -100.0)),
                (C::CAxial, rows(0.3, 0.1)),
                (C::ClP, rows(-0.1, 0.0)),
                (C::ClDelta, rows(0.0, 0.0)),
                (C::CmDelta, rows(30.0, 0.0)),
            ],
        )
        .expect("a valid deck")
    };
    let mut decked = sixdof::Aerodynamics { ..sim.aero.clone() };
    let scalars = &mut decked.tabled.scalars;
    (
        scalars.cm_alpha,
        scalars.cm_q_plus_alphadot,
        scalars.cm_delta,
    ) = (0.0, 0.0, 0.0);
    decked.tabled.deck = Some(deck);
    let deck_body = RigidBody::new(sim.vehicle, decked, sim.environment).expect("valid");
    let y = sim.initial.state();
    c.bench_function("rigid_body_derivative_with_a_deck", |b| {
        b.iter(|| deck_body.derivative(0.0, black_box(&y)))
    });
    let body = RigidBody::new(sim.vehicle, sim.aero.clone(), sim.environment).expect("valid");
    let y = sim.initial.state();
    c.bench_function("rigid_body_derivative", |b| {
        b.iter(|| body.derivative(0.0, black_box(&y)))
    });
    let non_rolling = sixdof::NonRolling { body: &body };
    let y_n = sixdof::frames::to_non_rolling_state(&y);
    c.bench_function("non_rolling_derivative", |b| {
        b.iter(|| non_rolling.derivative(0.0, black_box(&y_n)))
    });
    // The run over its right-hand sides, in time (the instruction counts of
    // tools/perf/callgrind.sh do not depend on the machine's load): the
    // best of 15 batches of each.
    let best = |batch: &mut dyn FnMut()| {
        (0..15)
            .map(|_| {
                let start = std::time::Instant::now();
                batch();
                start.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min)
    };
    let runs = 100;
    let run_s = best(&mut || {
        for _ in 0..runs {
            black_box(sim.run(black_box(&grid)).expect("Table I runs"));
        }
    }) / f64::from(runs);
    let evals = 100_000;
    let mut dy = sixdof::State::zeros();
    let rhs_s = best(&mut || {
        for _ in 0..evals {
            non_rolling
                .derivative_into(0.0, black_box(&y_n), &mut dy)
                .expect("a valid state");
            black_box(&dy);
        }
    }) / f64::from(evals);
    eprintln!(
        "table1 0-3 s: run {:.1} us, {} right-hand sides of {:.1} ns: the run {:.2} times its right-hand sides",
        run_s * 1e6,
        stats.rhs_evals,
        rhs_s * 1e9,
        run_s / (stats.rhs_evals as f64 * rhs_s)
    );
}

criterion_group!(benches, run);
criterion_main!(benches);
