//! Evaluating (alpha, beta) on a 10,000-point grid for the report's Table I
//! tricyclic case: the recurrence against three complex exponentials per point.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use tricyclic::{
    Coefficients, DimensionalDerivatives, InitialConditions, Method, Solution, TimeGrid,
};

fn table1_coefficients() -> Coefficients {
    Coefficients::new(DimensionalDerivatives {
        m_alpha: -3_981.480_75,
        m_qa: -13.935_182_625,
        m_pb: 0.0,
        m_delta: 3_981.480_75,
        ix: 3.37,
        i: 101.0,
        p_rad_s: 37.7,
        delta_rad: 2f64.to_radians(),
        phi_delta_rad: 0.0,
    })
    .expect("Table I data are valid")
}

fn table1() -> Solution {
    let ic = InitialConditions::from_degrees(10.0, 0.0, 0.0, 0.0);
    Solution::new(&table1_coefficients(), &ic, Method::Exact).expect("Table I has a solution")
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
    let coeffs = table1_coefficients();
    let ic = InitialConditions::from_degrees(10.0, 0.0, 0.0, 0.0);
    c.bench_function("solve_exact_table1", |b| {
        b.iter(|| Solution::new(black_box(&coeffs), black_box(&ic), Method::Exact))
    });
}

criterion_group!(benches, grid_evaluation, solve);
criterion_main!(benches);
