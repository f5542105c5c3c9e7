//! The cost of fitting the tricyclic motion to a history: 1,000 points of
//! the Table I motion with seeded noise of 0.01 deg (the target is
//! under 5 ms), started from the theory's roots and from the data's own
//! frequency estimate.

use criterion::{Criterion, criterion_group, criterion_main};
use num_complex::Complex64;
use std::hint::black_box;
use tricyclic::fit::{FitOptions, FitTerms, Observation, fit, fit_from};
use tricyclic::identify::{Scales, identify};
use tricyclic::reference::{table1, table1_initial};
use tricyclic::{FlightCondition, Method, Solution, SymmetricBody};

fn history() -> (Vec<Observation>, Solution, f64) {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let mut state: u64 = 7;
    let mut noise = move || {
        // A small linear congruential sequence: enough for benchmark noise.
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.02f64.to_radians()
    };
    let obs = (0..1000)
        .map(|k| {
            let t = 0.003 * k as f64;
            Observation::complete(t, s.xi(t) + Complex64::new(noise(), noise()))
        })
        .collect();
    (obs, s, c.p())
}

fn bench(c: &mut Criterion) {
    let (obs, s, p) = history();
    let r = *s.roots();
    let options = FitOptions {
        terms: FitTerms {
            trim: true,
            repose: true,
        },
        fit_spin: false,
    };
    c.bench_function("fit_1000_points_from_theory", |b| {
        b.iter(|| fit(black_box(&obs), p, (r.m1, r.m2), options).unwrap())
    });
    c.bench_function("fit_1000_points_from_data", |b| {
        b.iter(|| fit_from(black_box(&obs), p, None, options).unwrap())
    });
    let f = fit(&obs, p, (r.m1, r.m2), options).unwrap();
    let scales = Scales {
        body: SymmetricBody {
            ix: 3.37,
            i: 101.0,
            reference_area: 1.0,
            reference_length: 1.0,
        },
        flight: FlightCondition {
            dynamic_pressure: 132.7,
            speed: 1000.0,
            spin_rad_s: p,
        },
        lift_per_s: 0.0,
    };
    c.bench_function("identify_coefficients", |b| {
        b.iter(|| identify(black_box(&f), &scales))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
