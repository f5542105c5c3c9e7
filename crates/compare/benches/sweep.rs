//! The README's 10,000-point sweep (`benches/sweep_10k.toml`: the Table I
//! tricyclic case from 0 to 3 s, alpha0 from 1 to 10 deg by p from 30 to
//! 45 rad/s; both models, every method, the budget and the fit per point):
//! one point's row, as a worker computes it, and the whole sweep on two
//! threads, journal, points.csv and figures included, as the command runs it.

use compare::sweep::{RunOptions, Shard, Sweep};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/sweep_10k.toml");
    let sweep = Sweep::load(&file).expect("the benchmark sweep loads");
    let mut k = 0;
    c.bench_function("sweep_10k_one_point", |b| {
        b.iter(|| {
            // A different point each time, across the sweep.
            k = (k + 7919) % sweep.len();
            sweep.row(black_box(k))
        })
    });
    let out = std::env::temp_dir().join(format!("compare-bench-sweep-{}", std::process::id()));
    let mut group = c.benchmark_group("sweep_10k");
    group.sample_size(10);
    group.bench_function("whole_sweep_2_threads", |b| {
        b.iter(|| {
            let _ = std::fs::remove_dir_all(&out);
            let options = RunOptions {
                out: out.clone(),
                threads: Some(2),
                shard: Shard::default(),
                resume: false,
                progress: false,
                cancel: Default::default(),
            };
            compare::sweep::run(black_box(&sweep), &options).expect("the sweep runs")
        })
    });
    group.finish();
    let _ = std::fs::remove_dir_all(&out);
}

criterion_group!(benches, bench);
criterion_main!(benches);
