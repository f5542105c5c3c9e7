//! The 6-DOF's cost on every bundled case, on the case's own grid: the time
//! of a run (criterion) and, printed before the measurements, the step and
//! right-hand-side counts that set it (the baseline each lever of a faster
//! 6-DOF is measured against).

use case::ValidCase;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("the bundled cases")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    eprintln!(
        "{:<34} {:>7} {:>9} {:>9} {:>9}",
        "case", "points", "accepted", "rejected", "rhs"
    );
    for file in &files {
        let case = ValidCase::load(file).expect("a bundled case loads");
        let grid = *case.grid();
        let sim = case.simulator();
        let stats = sim.run(&grid).expect("a bundled case runs").stats;
        eprintln!(
            "{:<34} {:>7} {:>9} {:>9} {:>9}",
            case.name,
            grid.len(),
            stats.accepted_steps,
            stats.rejected_steps,
            stats.rhs_evals
        );
        c.bench_function(&format!("sixdof_{}", case.name), |b| {
            b.iter(|| sim.run(black_box(&grid)).expect("runs"))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
