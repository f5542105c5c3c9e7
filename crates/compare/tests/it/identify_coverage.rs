//! Identification from flights against its own truth
//! (`compare::identify`, in process): synthetic range data from a case's
//! 6-DOF (`compare::identify::synthetic`), fitted from a start that is not
//! the truth, must give back the case's coefficients within the standard
//! errors the fit reports; those errors must be calibrated (seeded
//! coverage); what the data cannot determine or separate must be said; and
//! the result must not depend on the number of threads.

use crate::common::{case, s, scratch};
use case::ValidCase;
use compare::identify::synthetic::{Sampling, history};
use compare::identify::{IdentifyReport, Options, Spec, identify};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The cubic case's truth: Cm_alpha, Cm_alpha3, Cm_q + Cm_alphadot.
const TRUTH: [(&str, f64); 3] = [
    ("aero.cm_alpha", -30.0),
    ("aero.cm_alpha3", -100.0),
    ("aero.cm_q_plus_alphadot", -1400.0),
];

/// The bundled case `file` with launch alpha `alpha0_deg` (and
/// `edit(case)`), validated: the truth a synthetic flight is made of.
fn truth(file: &str, alpha0_deg: f64, edit: impl FnOnce(&mut case::Case)) -> ValidCase {
    let mut c = ValidCase::load(case(file)).unwrap().into_case();
    c.initial.alpha_deg = alpha0_deg;
    edit(&mut c);
    ValidCase::new(c).unwrap()
}

/// The sampling of the tests: 0.5 jitter, 5 % missing angles.
fn sampling(t_end_s: f64, dt_s: f64, noise_deg: f64, seed: u64) -> Sampling {
    Sampling::angles(t_end_s, dt_s, 0.5, noise_deg, 0.05, seed)
}

/// The bundled case `from` with textual edits, as `dir/case.toml` (the
/// identification's start, not the truth).
fn start_case(dir: &Path, from: &str, edits: &[(&str, &str)]) {
    let mut text = std::fs::read_to_string(case(from)).unwrap();
    for (a, b) in edits {
        assert!(text.contains(a), "{from} has no {a:?}");
        text = text.replacen(a, b, 1);
    }
    std::fs::write(dir.join("case.toml"), text).unwrap();
}

/// Writes the histories `flights` (CSV text, and the flight's `set` table
/// body) and a fit file over `dir/case.toml` freeing `free`; loads it.
fn spec(dir: &Path, free: &[&str], flights: &[(String, String)]) -> Spec {
    let free: Vec<String> = free.iter().map(|p| format!("{p:?}")).collect();
    let mut fit = format!("name = \"coverage\"\nfree = [{}]\n", free.join(", "));
    for (k, (csv, set)) in flights.iter().enumerate() {
        let h = format!("flight{k}.csv");
        std::fs::write(dir.join(&h), csv).unwrap();
        fit +=
            &format!("\n[[flight]]\ncase = \"case.toml\"\nhistory = \"{h}\"\nset = {{ {set} }}\n");
    }
    let path: PathBuf = dir.join("fit.toml");
    std::fs::write(&path, fit).unwrap();
    Spec::load(&path).unwrap_or_else(|e| panic!("{}: {e:#}", s(&path)))
}

/// The report's coefficient `path`: its value and standard error.
fn coefficient(r: &IdentifyReport, path: &str) -> (f64, Option<f64>) {
    let c = r.coefficients.iter().find(|c| c.path == path).unwrap();
    (c.value, c.se)
}

/// The identification of the cubic case's flights at `alphas` (deg), each
/// started 1 deg off, from a case without the cubic term.
fn cubic_identification(
    dir: &Path,
    alphas: &[f64],
    sampling: impl Fn(usize) -> Sampling,
) -> IdentifyReport {
    start_case(
        dir,
        "cubic_static_moment.toml",
        &[("cm_alpha3 = -100.0", "cm_alpha3 = 0.0")],
    );
    let flights: Vec<(String, String)> = alphas
        .iter()
        .enumerate()
        .map(|(k, &a)| {
            let csv = history(&truth("cubic_static_moment.toml", a, |_| {}), &sampling(k)).unwrap();
            (csv, format!("\"initial.alpha_deg\" = {:?}", a + 1.0))
        })
        .collect();
    let free: Vec<&str> = TRUTH.iter().map(|(p, _)| *p).collect();
    identify(&spec(dir, &free, &flights), Options::default()).unwrap()
}

#[test]
fn cubic_static_moment_from_flights_at_5_10_20_deg_is_recovered_within_its_standard_errors() {
    let dir = scratch("identify_coverage_cubic");
    let t0 = Instant::now();
    let r = cubic_identification(&dir, &[5.0, 10.0, 20.0], |k| {
        sampling(3.0, 0.01, 0.01, 11 + k as u64)
    });
    eprintln!("{} (took {:.2?})", r.table(), t0.elapsed());
    assert!(r.converged, "{}", r.stop_reason);
    // Not started at the truth: the cubic term from the case's 0, the
    // others from the (biased) linear fits.
    assert_eq!(
        (r.coefficients[1].start, r.coefficients[1].start_from),
        (0.0, "case")
    );
    // Cm_alpha from the kept linear fits (the 5 deg flight's: the others'
    // gyroscopic checks fail at their amplitudes), biased by the cubic term.
    assert!(
        (r.coefficients[0].start + 30.0).abs() > 0.3,
        "{:?}",
        r.coefficients[0]
    );
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("flight2.csv") && w.contains("left out of the start")),
        "{:?}",
        r.warnings
    );
    for (path, want) in TRUTH {
        let (value, se) = coefficient(&r, path);
        let se = se.unwrap_or_else(|| panic!("{path} has no standard error"));
        assert!(se.is_finite() && se > 0.0, "{path}: se {se}");
        assert!(
            (value - want).abs() <= 3.0 * se,
            "{path} = {value} +- {se}, truth {want}"
        );
    }
    let (_, se3) = coefficient(&r, "aero.cm_alpha3");
    assert!(se3.unwrap() < 5.0, "cm_alpha3 se {se3:?}");
    // The linear theory at 20 deg sees the cubic term as a stiffer
    // Cm_alpha: its estimate is far outside its own standard error.
    assert_eq!(r.coefficients[0].path, "aero.cm_alpha");
    let lin = r.coefficients[0].linear_fit[2].expect("the 20 deg flight's linear fit");
    let lin_se = lin.se.expect("its standard error");
    assert!(
        (lin.value + 30.0).abs() > 10.0 * lin_se,
        "linear cm_alpha at 20 deg = {} +- {lin_se}: not biased",
        lin.value
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn standard_errors_are_calibrated_by_seeded_coverage() {
    let dir = scratch("identify_coverage_seeds");
    let t0 = Instant::now();
    let (mut inside, mut pairs, mut z2) = (0, 0, 0.0);
    for seed in 0..20_u64 {
        let r = cubic_identification(&dir, &[5.0, 10.0, 20.0], |k| {
            sampling(1.5, 0.02, 0.05, 1000 * seed + k as u64)
        });
        assert!(r.converged, "seed {seed}: {}", r.stop_reason);
        for (path, want) in TRUTH {
            let (value, se) = coefficient(&r, path);
            let se = se.unwrap_or_else(|| panic!("seed {seed}: {path} has no standard error"));
            let z = (value - want) / se;
            eprintln!("seed {seed} {path}: {value} +- {se} (z {z:+.2})");
            pairs += 1;
            inside += usize::from(z.abs() <= 1.96);
            z2 += z * z;
        }
    }
    let coverage = inside as f64 / pairs as f64;
    let mean_z2 = z2 / pairs as f64;
    eprintln!(
        "coverage of 1.96 se: {inside}/{pairs} = {coverage:.3}; mean z^2 {mean_z2:.3} (took {:.2?})",
        t0.elapsed()
    );
    assert!((0.85..=1.0).contains(&coverage), "coverage {coverage}");
    assert!((0.5..=1.6).contains(&mean_z2), "mean z^2 {mean_z2}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// A flight of the truth of a bundled case: its file, its launch alpha
/// (deg), an edit of the case, and how its history is sampled.
struct Flight<'a, E: FnOnce(&mut case::Case)> {
    file: &'a str,
    alpha0_deg: f64,
    edit: E,
    sampling: Sampling,
}

/// The fit of `dir/case.toml` (started 1 deg off, with the case values
/// `set`) to one `flight`, freeing `free`.
fn one_flight<E: FnOnce(&mut case::Case)>(
    dir: &Path,
    flight: Flight<'_, E>,
    free: &[&str],
    set: &str,
) -> IdentifyReport {
    let Flight {
        file,
        alpha0_deg,
        edit,
        sampling,
    } = flight;
    let csv = history(&truth(file, alpha0_deg, edit), &sampling).unwrap();
    let set = format!("\"initial.alpha_deg\" = {:?}{set}", alpha0_deg + 1.0);
    let spec = spec(dir, free, &[(csv, set)]);
    identify(&spec, Options::default()).unwrap()
}

/// Whether a warning of `r` names `path`.
fn warned(r: &IdentifyReport, path: &str) -> bool {
    r.warnings.iter().any(|w| w.contains(path))
}

#[test]
fn cm_alpha3_from_one_small_angle_flight_is_reported_as_undetermined() {
    // At 1 deg the cubic term changes the static moment by 0.03 % (-100
    // alpha^2): one such flight cannot tell Cm_alpha3 = -100 from 0, nor
    // separate it from Cm_alpha. Several seeds, so that the verdict does not
    // depend on which way the noise pushed the estimate.
    let dir = scratch("identify_coverage_small");
    start_case(
        &dir,
        "cubic_static_moment.toml",
        &[("cm_alpha3 = -100.0", "cm_alpha3 = 0.0")],
    );
    let mut wrong = Vec::new();
    for seed in 0..4 {
        let flight = Flight {
            file: "cubic_static_moment.toml",
            alpha0_deg: 1.0,
            edit: |_: &mut case::Case| {},
            sampling: sampling(3.0, 0.01, 0.01, seed),
        };
        let r = one_flight(&dir, flight, &["aero.cm_alpha", "aero.cm_alpha3"], "");
        // The iteration converges here; what it cannot do is determine the
        // cubic term, and the report must say so.
        assert!(r.converged, "seed {seed}: {}", r.stop_reason);
        let c3 = r
            .coefficients
            .iter()
            .find(|c| c.path == "aero.cm_alpha3")
            .unwrap();
        eprintln!(
            "seed {seed}: cm_alpha3 = {} +- {:?}, determined {}, warnings {:?}",
            c3.value, c3.se, c3.determined, r.warnings
        );
        // Its uncertainty is larger than the truth: no flight of this size
        // can see -100.
        assert!(c3.se.is_none_or(|se| se > 100.0), "seed {seed}: {c3:?}");
        assert!(
            warned(&r, "aero.cm_alpha3"),
            "seed {seed}: {:?}",
            r.warnings
        );
        if c3.determined {
            wrong.push((seed, c3.value, c3.se));
        }
    }
    assert!(
        wrong.is_empty(),
        "cm_alpha3 from one 1 deg flight reported as determined (seed, value, se): {wrong:?}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn two_coefficients_the_data_cannot_separate_are_named_in_a_warning() {
    // The Table I flight over 1.1 s: the damping and the normal force's
    // share of it (C_N_alpha / m) change the angles almost alike.
    let dir = scratch("identify_coverage_separate");
    start_case(&dir, "vaughn1968_epicyclic.toml", &[]);
    let flight = Flight {
        file: "vaughn1968_epicyclic.toml",
        alpha0_deg: 10.0,
        edit: |c: &mut case::Case| {
            c.vehicle.mass = Some(5.0);
            c.aero.cn_alpha = 10.0;
        },
        sampling: sampling(1.1, 0.05, 0.01, 3),
    };
    let r = one_flight(
        &dir,
        flight,
        &["aero.cm_q_plus_alphadot", "aero.cn_alpha"],
        ", \"vehicle.mass\" = 5.0",
    );
    eprintln!("{}", r.table());
    let r01 = r.correlation.matrix[0][1].expect("a correlation");
    assert!(r01.abs() > 0.95, "correlation {r01}");
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("aero.cm_q_plus_alphadot")
                && w.contains("aero.cn_alpha")
                && w.contains("correlated")),
        "no warning names both: {:?}",
        r.warnings
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_flight_with_only_alpha_observed_is_fitted() {
    let dir = scratch("identify_coverage_alpha_only");
    // Started off the truth: the linear fit needs beta, so the start is
    // the case's.
    start_case(
        &dir,
        "cubic_static_moment.toml",
        &[
            ("cm_alpha = -30.0", "cm_alpha = -27.0"),
            (
                "cm_q_plus_alphadot = -1400.0",
                "cm_q_plus_alphadot = -1200.0",
            ),
        ],
    );
    let s = Sampling {
        missing: 0.0,
        ..sampling(2.0, 0.01, 0.01, 5)
    };
    let full = history(&truth("cubic_static_moment.toml", 10.0, |_| {}), &s).unwrap();
    let mut lines = full.lines();
    let mut csv = format!("{}\n", lines.next().unwrap());
    let mut rows = 0;
    for l in lines {
        let cells: Vec<&str> = l.split(',').collect();
        assert_eq!(cells.len(), 3, "{l}");
        csv += &format!("{},{},\n", cells[0], cells[1]);
        rows += 1;
    }
    let free = ["aero.cm_alpha", "aero.cm_q_plus_alphadot"];
    let spec = spec(
        &dir,
        &free,
        &[(csv, "\"initial.alpha_deg\" = 11.0".to_owned())],
    );
    assert!(
        spec.flights[0]
            .history
            .records
            .iter()
            .all(|r| r.angles_rad[1].is_none())
    );
    let r = identify(&spec, Options::default()).unwrap();
    eprintln!("{}", r.table());
    assert!(r.converged, "{}", r.stop_reason);
    assert_eq!(r.observed_angles, rows);
    assert_eq!(r.flights[0].angles, rows);
    let (value, se) = coefficient(&r, "aero.cm_alpha");
    let se = se.expect("cm_alpha's standard error");
    assert!(
        (value + 30.0).abs() <= 3.0 * se,
        "cm_alpha = {value} +- {se}"
    );
    assert!(se < 0.1, "cm_alpha se {se}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn identification_is_the_same_with_one_thread_and_many() {
    let dir = scratch("identify_coverage_threads");
    start_case(
        &dir,
        "cubic_static_moment.toml",
        &[("cm_alpha3 = -100.0", "cm_alpha3 = 0.0")],
    );
    let flights: Vec<(String, String)> = [5.0, 20.0]
        .iter()
        .enumerate()
        .map(|(k, &a)| {
            let csv = history(
                &truth("cubic_static_moment.toml", a, |_| {}),
                &sampling(1.5, 0.02, 0.05, 40 + k as u64),
            )
            .unwrap();
            (csv, format!("\"initial.alpha_deg\" = {:?}", a + 1.0))
        })
        .collect();
    let free: Vec<&str> = TRUTH.iter().map(|(p, _)| *p).collect();
    let spec = spec(&dir, &free, &flights);
    let json = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let r = pool
            .install(|| identify(&spec, Options::default()))
            .unwrap();
        assert!(r.converged, "{threads} threads: {}", r.stop_reason);
        serde_json::to_string(&r).unwrap()
    };
    let one = json(1);
    let four = json(4);
    assert!(one == four, "1 thread:\n{one}\n4 threads:\n{four}");
    std::fs::remove_dir_all(dir).unwrap();
}
