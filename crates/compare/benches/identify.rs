//! The cost of identification from flights (docs/model.md §22) against the
//! issue's speed target: three flights of 3 s sampled every 0.01 s (the
//! `cubic_static_moment` case's own 6-DOF at alpha0 = 5, 10 and 20 deg,
//! jittered times, 0.01 deg noise), three free coefficients (Cm_alpha,
//! Cm_alpha3, Cm_q + Cm_alphadot) and twelve initial-state parameters
//! (four per flight) must converge in under 1 s on the 2-core machine.
//! The fit starts off the truth: Cm_alpha3 = 0 in the fit's cases and each
//! flight's alpha0 1 deg high. Measured: loading the fit file (cases and
//! histories) and the whole fit; printed before the measurement, the
//! iterations and 6-DOF runs of the converged fit (measured: 59 ms). The
//! second measures the bundled range example (cases/range: three flights
//! with body-axis angles and positions, 23 unknowns) against its target of
//! 2 s (measured: 231 ms).

use case::ValidCase;
use compare::identify::synthetic::{self, Sampling};
use compare::identify::{Options, Spec, identify};
use criterion::{Criterion, SamplingMode, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

/// The flights' launch angles of attack (deg).
const ALPHAS_DEG: [f64; 3] = [5.0, 10.0, 20.0];
/// Each flight's length and mean sample spacing (s).
const T_END_S: f64 = 3.0;
const DT_S: f64 = 0.01;

/// The bundled case with `initial.alpha_deg`, `aero.cm_alpha3` and the run
/// set, as TOML text.
fn case_text(base: &toml::Table, alpha_deg: f64, cm_alpha3: f64) -> String {
    let mut case = base.clone();
    let mut set = |table: &str, key: &str, value: f64| {
        case.get_mut(table)
            .and_then(toml::Value::as_table_mut)
            .expect("a table of the bundled case")
            .insert(key.into(), value.into());
    };
    set("initial", "alpha_deg", alpha_deg);
    set("aero", "cm_alpha3", cm_alpha3);
    set("run", "t_end_s", T_END_S);
    set("run", "dt_s", DT_S);
    toml::to_string(&case).expect("a case serialises")
}

/// Writes the three flights (truth cases' synthetic histories, the fit's
/// cases off the truth) and the fit file into `dir`; returns the fit file.
fn write_fit(dir: &Path) -> std::path::PathBuf {
    let bundled =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/cubic_static_moment.toml");
    let text = std::fs::read_to_string(&bundled).expect("the bundled case");
    let base: toml::Table = toml::from_str(&text).expect("the bundled case parses");
    let truth_cm_alpha3 = base["aero"]["cm_alpha3"]
        .as_float()
        .expect("the bundled case's cm_alpha3");
    let mut fit = String::from(
        "name = \"bench-identify\"\n\
         description = \"three synthetic flights of the cubic static moment case\"\n\
         free = [\"aero.cm_alpha\", \"aero.cm_alpha3\", \"aero.cm_q_plus_alphadot\"]\n",
    );
    for (k, &alpha) in ALPHAS_DEG.iter().enumerate() {
        let truth = ValidCase::from_toml(&case_text(&base, alpha, truth_cm_alpha3))
            .expect("the truth case is valid");
        let sampling = Sampling::angles(T_END_S, DT_S, 0.5, 0.01, 0.0, k as u64);
        let csv = synthetic::history(&truth, &sampling).expect("the truth case runs");
        let history = format!("flight{k}.csv");
        std::fs::write(dir.join(&history), csv).expect("writes the history");
        let case = format!("flight{k}.toml");
        std::fs::write(dir.join(&case), case_text(&base, alpha, 0.0)).expect("writes the case");
        fit.push_str(&format!(
            "\n[[flight]]\ncase = \"{case}\"\nhistory = \"{history}\"\nset = {{ \"initial.alpha_deg\" = {:?} }}\n",
            alpha + 1.0
        ));
    }
    let path = dir.join("fit.toml");
    std::fs::write(&path, fit).expect("writes the fit file");
    path
}

fn bench(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("compare-bench-identify-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("creates the temporary folder");
    let fit = write_fit(&dir);
    let run = || {
        let spec = Spec::load(black_box(&fit)).expect("the fit file loads");
        identify(&spec, Options::default()).expect("the fit starts")
    };
    let report = run();
    assert!(
        report.converged,
        "the benchmark fit did not converge: {}",
        report.stop_reason
    );
    assert_eq!(
        report.unknowns, 15,
        "the benchmark fit has {} unknowns, not 3 + 12 ({})",
        report.unknowns, report.stop_reason
    );
    eprintln!(
        "identify, 3 flights x 3 s at 0.01 s, 3 coefficients + 12 initial: {} iterations, {} 6-DOF runs, {} angles, residual rms {:?} deg",
        report.iterations, report.sixdof_runs, report.observed_angles, report.residual_rms_deg
    );
    let mut group = c.benchmark_group("identify");
    // Flat sampling: the same few fits in each of the 10 samples, about
    // 10 s of measurement in all.
    group.sampling_mode(SamplingMode::Flat);
    group.sample_size(10);
    group.warm_up_time(Duration::from_secs(1));
    group.measurement_time(Duration::from_secs(10));
    group.bench_function("3_flights_3s_3_coefficients_12_initial", |b| b.iter(run));
    // The bundled range example: three flights of body-axis angles and
    // positions (1785 angles, 2700 position components), five coefficients
    // and six launch values per flight.
    let range = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/range/shell_fit.toml");
    let run_range = || {
        let spec = Spec::load(black_box(&range)).expect("the range example loads");
        identify(&spec, Options::default()).expect("the range fit starts")
    };
    let report = run_range();
    assert!(
        report.converged,
        "the range example: {}",
        report.stop_reason
    );
    eprintln!(
        "identify, the range example: {} iterations, {} 6-DOF runs, {} angles and {} position components",
        report.iterations, report.sixdof_runs, report.observed_angles, report.observed_positions
    );
    group.bench_function("range_example_3_flights_with_positions", |b| {
        b.iter(run_range)
    });
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench);
criterion_main!(benches);
