//! The cost of the extended theory against the 6-DOF it is compared with:
//! the report's Table I tricyclic case from 0 to 3 s (61 grid points),
//! one whole comparison (both models, every method and the budget), the
//! fit of the 6-DOF's history that a written summary holds, and the
//! quasi-linear extended theory of the same run (sine law, cubic), and
//! the call the Python package's `compare` makes (`compare::api::compare`);
//! and the limit-cycle shell's 30 s: its extended theory (the amplitude
//! equations), its 6-DOF and its amplitude plane.

use case::ValidCase;
use compare::report::comparison::Comparison;
use compare::report::summary::CaseSummary;
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use tricyclic::budget;
use tricyclic::{Method, TimeGrid};

fn bench(c: &mut Criterion) {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/vaughn1968_tricyclic_3s.toml");
    let case = ValidCase::load(&file).expect("the bundled case loads");
    let grid = TimeGrid::new(0.0, 3.0, 0.05).expect("a valid grid");
    // Each iteration on a fresh copy of the conditions: they keep their
    // last run of the amplitude equations (the quasi-linear step), which a
    // clone does not.
    let extended = |b: &mut criterion::Bencher<'_>, case: &ValidCase| {
        b.iter_batched(
            || case.theory().clone(),
            |t| budget::extended(&t, &grid, Method::Exact, case.segments()).expect("solves"),
            BatchSize::SmallInput,
        )
    };
    c.bench_function("extended_theory_table1_0_to_3s_piecewise_4", |b| {
        extended(b, black_box(&case))
    });
    // The quasi-linear static moment on the same run: the sine law, and a
    // cubic term (docs/model.md §21).
    let mut sine = case.case().clone();
    sine.sixdof.angle_law = sixdof::AngleLaw::Sine;
    let sine = ValidCase::new(sine).expect("valid");
    c.bench_function("extended_theory_table1_0_to_3s_quasi_linear_sine", |b| {
        extended(b, black_box(&sine))
    });
    let mut cubic = case.case().clone();
    cubic.aero.cm_alpha3 = -100.0;
    let cubic = ValidCase::new(cubic).expect("valid");
    c.bench_function("extended_theory_table1_0_to_3s_quasi_linear_cubic", |b| {
        extended(b, black_box(&cubic))
    });
    // The limit-cycle shell (docs/model.md §23): 30 s on its 0.005 s grid
    // (6,001 points), the quasi-linear theory as amplitude equations
    // against the 6-DOF on the same grid.
    let shell = ValidCase::load(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/limit_cycle_shell.toml"),
    )
    .expect("the bundled case loads");
    let shell_grid = *shell.grid();
    // Each iteration on a fresh copy of the conditions (as above).
    c.bench_function("extended_theory_limit_cycle_shell_0_to_30s", |b| {
        b.iter_batched(
            || shell.theory().clone(),
            |t| budget::extended(&t, black_box(&shell_grid), Method::Exact, 4).expect("solves"),
            BatchSize::SmallInput,
        )
    });
    c.bench_function("sixdof_limit_cycle_shell_0_to_30s", |b| {
        b.iter(|| shell.simulator().run(black_box(&shell_grid)).expect("runs"))
    });
    c.bench_function("amplitude_plane_limit_cycle_shell", |b| {
        b.iter(|| {
            let t = shell.theory();
            budget::amplitude_plane(t, black_box(&t.launch_state())).expect("the plane")
        })
    });
    c.bench_function("sixdof_table1_0_to_3s_sine", |b| {
        b.iter(|| sine.simulator().run(black_box(&grid)).expect("runs"))
    });
    c.bench_function("sixdof_table1_0_to_3s", |b| {
        b.iter(|| case.simulator().run(black_box(&grid)).expect("runs"))
    });
    c.bench_function("comparison_table1_0_to_3s_both_models", |b| {
        b.iter(|| Comparison::sixdof(black_box(&case), Method::Exact, grid).expect("runs"))
    });
    // What the Python package's `compare` calls: the comparison, its
    // summary with the fit, as JSON, and history.csv's columns.
    c.bench_function("api_compare_table1_0_to_3s", |b| {
        b.iter(|| compare::api::compare(black_box(&case), Method::Exact).expect("runs"))
    });
    let cmp = Comparison::sixdof(&case, Method::Exact, grid).expect("runs");
    c.bench_function("fit_of_the_6dof_history_table1_0_to_3s", |b| {
        b.iter(|| black_box(&cmp).fit())
    });
    c.bench_function("summary_table1_0_to_3s_without_the_fit", |b| {
        b.iter(|| CaseSummary::new(black_box(&cmp)))
    });
    c.bench_function("loading_a_case_both_models_built", |b| {
        let text = std::fs::read_to_string(&file).expect("the case file");
        b.iter(|| ValidCase::from_toml(black_box(&text)).expect("valid"))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
