//! The cost of the extended theory against the 6-DOF it is compared with:
//! the report's Table I tricyclic case from 0 to 3 s (61 grid points),
//! one whole comparison (both models, every method and the budget), and the
//! fit of the 6-DOF's history that every comparison's summary makes, and
//! the quasi-linear extended theory of the same run (sine law, cubic).

use compare::case::{Case, bridge};
use compare::report::comparison::Comparison;
use compare::report::extended;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use tricyclic::{Method, TimeGrid};

fn bench(c: &mut Criterion) {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/vaughn1968_tricyclic_3s.toml");
    let case = Case::load(&file).expect("the bundled case loads");
    let grid = TimeGrid::new(0.0, 3.0, 0.05).expect("a valid grid");
    c.bench_function("extended_theory_table1_0_to_3s_piecewise_4", |b| {
        b.iter(|| extended::solve(black_box(&case), &grid, Method::Exact).expect("solves"))
    });
    // The quasi-linear static moment on the same run: the sine law, and a
    // cubic term (docs/model.md §21).
    let mut sine = case.clone();
    sine.sixdof.angle_law = sixdof::AngleLaw::Sine;
    c.bench_function("extended_theory_table1_0_to_3s_quasi_linear_sine", |b| {
        b.iter(|| extended::solve(black_box(&sine), &grid, Method::Exact).expect("solves"))
    });
    let mut cubic = case.clone();
    cubic.aero.cm_alpha3 = -100.0;
    c.bench_function("extended_theory_table1_0_to_3s_quasi_linear_cubic", |b| {
        b.iter(|| extended::solve(black_box(&cubic), &grid, Method::Exact).expect("solves"))
    });
    c.bench_function("sixdof_table1_0_to_3s_sine", |b| {
        let sim = bridge::simulation(&sine);
        b.iter(|| sim.run(black_box(&grid)).expect("runs"))
    });
    let sim = bridge::simulation(&case);
    c.bench_function("sixdof_table1_0_to_3s", |b| {
        b.iter(|| sim.run(black_box(&grid)).expect("runs"))
    });
    c.bench_function("comparison_table1_0_to_3s_both_models", |b| {
        b.iter(|| {
            Comparison::run(black_box(&case), &file, Method::Exact, None, None).expect("runs")
        })
    });
    let cmp = Comparison::run(&case, &file, Method::Exact, None, None).expect("runs");
    c.bench_function("fit_of_the_6dof_history_table1_0_to_3s", |b| {
        b.iter(|| black_box(&cmp).fit())
    });
    c.bench_function("summary_table1_0_to_3s_with_the_fit", |b| {
        b.iter(|| black_box(&cmp).summary())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
