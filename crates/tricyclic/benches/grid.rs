//! Evaluating (alpha, beta) on a 10,000-point grid for the report's Table I
//! tricyclic case: the recurrence against three complex exponentials per point.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use tricyclic::{Method, Solution, TimeGrid, reference};

fn table1() -> Solution {
    Solution::new(
        &reference::table1(2.0),
        &reference::table1_initial(),
        Method::Exact,
    )
    .expect("Table I has a solution")
}

fn grid_evaluation(c: &mut Criterion) {
    let sol = table1();
    let grid = TimeGrid::with_len(0.0, 3.0 / 9_999.0, 10_000).expect("valid grid");
    let mut alpha = vec![0.0; grid.len()];
    let mut beta = vec![0.0; grid.len()];
    let mut group = c.benchmark_group("table1_10000_points");
    group.throughput(Throughput::Elements(grid.len() as u64));
    group.bench_function("angles_on_grid (recurrence)", |b| {
        b.iter(|| {
            sol.angles_on_grid(black_box(&grid), &mut alpha, &mut beta)
                .expect("buffers match the grid");
            black_box((&alpha, &beta));
        })
    });
    group.bench_function("direct (three exponentials per point)", |b| {
        b.iter(|| {
            for k in 0..grid.len() {
                let a = sol.angles(black_box(grid.time(k)));
                alpha[k] = a.alpha_rad;
                beta[k] = a.beta_rad;
            }
            black_box((&alpha, &beta));
        })
    });
    group.finish();
}

fn solve(c: &mut Criterion) {
    let coeffs = reference::table1(2.0);
    let ic = reference::table1_initial();
    c.bench_function("solve_exact_table1", |b| {
        b.iter(|| Solution::new(black_box(&coeffs), black_box(&ic), Method::Exact))
    });
}

criterion_group!(benches, grid_evaluation, solve);
criterion_main!(benches);
