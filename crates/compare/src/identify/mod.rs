//! Identification from flights: the 6-DOF fitted to several measured
//! histories at once, the aerodynamic coefficients shared by every flight
//! and each flight with its own initial state (Chapman and Kirk's
//! output-error method; docs/model.md §22).
//!
//! | module | holds |
//! |---|---|
//! | `spec` | the fit file: the free coefficients, the flights (a case, a history, values set on the case, the free initial state), loaded and checked |
//! | `start` | each flight's linear-theory fit, and the start values it gives |
//! | `problem` | the unknowns and the 6-DOF's prediction of each flight's angles |
//! | `solver` | Gauss-Newton with Levenberg-Marquardt damping, sensitivities by central differences |
//! | `statistics` | standard errors, correlations, condition number, undetermined unknowns |
//! | [`report`] | identify.json, identify.csv and the table |
//! | [`synthetic`] | a case's own 6-DOF as range data: irregular times, seeded noise, missing angles |

pub(crate) mod problem;
pub mod report;
pub(crate) mod solver;
pub(crate) mod spec;
pub(crate) mod start;
pub(crate) mod statistics;
pub mod synthetic;

pub use report::IdentifyReport;
pub use solver::Options;
pub use spec::{FitFile, FlightEntry, InitialParameter, LoadedFlight, Spec};

use anyhow::{Result, anyhow};
use flight::{OutputTimes, TimeGrid};
use num_complex::Complex64;
use problem::Problem;
use report::{
    CoefficientReport, CorrelationReport, Curves, Estimate, FlightReport, InitialReport,
    LinearSummary,
};
use solver::Solution;
use statistics::Statistics;

/// Correlation above which two shared coefficients are reported as not
/// separated (their standard errors are then more than 3 times what each
/// would have alone).
pub(crate) const SEPARATION: f64 = 0.95;

/// Points of a figure's dense curves.
const CURVE_POINTS: usize = 2000;

/// Identifies the free coefficients and initial states of `spec`. An
/// error means the fit could not start (too few angles, a start that does
/// not run); a fit that does not converge is a report whose `converged` is
/// false.
pub fn identify(spec: &Spec, options: Options) -> Result<IdentifyReport> {
    let fits = start::linear_fits(spec);
    let starts = start::shared_starts(spec, &fits);
    let problem = Problem::new(spec, &starts)?;
    let mut notes = Vec::new();
    let (problem, sol) = match solver::solve(&problem, options) {
        Ok(sol) => (problem, sol),
        // The linear fits' values may be ones the 6-DOF cannot fly (a
        // static moment of the wrong sign from a poor fit): the cases'
        // values are the start then.
        Err(f) if starts.iter().any(Option::is_some) => {
            let from_cases = Problem::new(spec, &vec![None; starts.len()])?;
            let sol = solver::solve(&from_cases, options)
                .map_err(|f| anyhow!("the start cannot be run by the 6-DOF: {f}"))?;
            notes.push(format!(
                "the linear fits' start cannot be run by the 6-DOF ({f}): the fit started from the cases' values"
            ));
            (from_cases, sol)
        }
        Err(f) => return Err(anyhow!("the start cannot be run by the 6-DOF: {f}")),
    };
    let stats = statistics::statistics(&sol.jacobian, sol.ssr);
    let mut report = assemble(spec, &problem, &sol, &stats, &fits);
    report.warnings.splice(0..0, notes);
    Ok(report)
}

/// Whether a value with standard error `se` is determined: more than two
/// standard errors from 0 (a coefficient the flights cannot tell from 0 is
/// not reported as a confident number).
fn determined(value: f64, se: f64) -> bool {
    2.0 * se < value.abs()
}

fn rms_deg(data: &[f64], predicted: &[f64]) -> f64 {
    let ssr: f64 = data
        .iter()
        .zip(predicted)
        .map(|(d, p)| (d - p) * (d - p))
        .sum();
    (ssr / data.len().max(1) as f64).sqrt().to_degrees()
}

fn assemble(
    spec: &Spec,
    problem: &Problem,
    sol: &Solution,
    stats: &Statistics,
    fits: &[start::LinearFit],
) -> IdentifyReport {
    let mut warnings = Vec::new();
    let names: Vec<String> = problem.unknowns.iter().map(|u| u.name.clone()).collect();
    let coefficients: Vec<CoefficientReport> = (0..problem.shared)
        .map(|j| {
            let u = &problem.unknowns[j];
            let value = sol.x[j];
            let se = stats.se[j];
            if stats.undetermined[j] {
                warnings.push(format!(
                    "{} cannot be determined from these flights: the angles do not change with it, or change with it only as they change with the other unknowns; its value is the last iterate's, without a standard error",
                    u.name
                ));
            } else if let Some(e) = se.filter(|e| !determined(value, *e)) {
                warnings.push(format!(
                    "{} = {} +- {} is not determined by these flights: it lies within two standard errors of 0",
                    u.name,
                    flight::Num(value),
                    flight::Num(e)
                ));
            }
            CoefficientReport {
                path: u.name.clone(),
                value,
                se,
                start: u.start,
                start_from: u.start_from.name(),
                determined: !stats.undetermined[j] && se.is_some_and(|e| determined(value, e)),
                linear_fit: fits
                    .iter()
                    .map(|f| {
                        let c = start::fitted(&f.as_ref().ok()?.report, &u.name)?;
                        Some(Estimate {
                            value: c.value,
                            se: c.se,
                        })
                    })
                    .collect(),
            }
        })
        .collect();
    for a in 0..names.len() {
        for b in a + 1..names.len() {
            if b >= problem.shared {
                continue;
            }
            if let Some(r) = stats.correlation[a][b].filter(|r| r.abs() > SEPARATION) {
                warnings.push(format!(
                    "{} and {} are correlated {r:+.4}: these flights hardly separate them, and each one's value depends on the other's",
                    names[a], names[b]
                ));
            }
        }
    }
    let flights = spec
        .flights
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let entry = &spec.file.flights[k];
            let range = problem.range(k);
            let initial = problem
                .unknowns_of(k)
                .iter()
                .skip(problem.shared)
                .zip(&f.free_initial)
                .map(|(&j, q)| InitialReport {
                    name: q.name(),
                    path: q.path().to_owned(),
                    value: sol.x[j],
                    se: stats.se[j],
                    start: problem.unknowns[j].start,
                })
                .collect();
            let linear = &fits[k];
            if let Err(e) = linear {
                warnings.push(format!("flight[{k}]: the linear fit failed: {e}"));
            }
            warnings.extend(f.history.notes.iter().map(|n| format!("flight[{k}]: {n}")));
            let curves = curves(problem, k, &sol.x, linear.as_ref().ok().map(|b| &**b))
                .unwrap_or_else(|e| {
                    warnings.push(format!("flight[{k}]: no curves for the figure: {e}"));
                    Curves {
                        data: f.history.observations.clone(),
                        ..Curves::default()
                    }
                });
            FlightReport {
                case: entry.case.clone(),
                history: entry.history.clone(),
                points: f.history.observations.len(),
                angles: range.len(),
                residual_rms_deg: rms_deg(&problem.data()[range.clone()], &sol.predicted[range]),
                initial,
                linear_fit: match linear {
                    Ok(l) => LinearSummary {
                        residual_rms_deg: Some(l.report.residual_rms_deg),
                        error: None,
                    },
                    Err(e) => LinearSummary {
                        residual_rms_deg: None,
                        error: Some(e.clone()),
                    },
                },
                curves,
            }
        })
        .collect();
    IdentifyReport {
        name: spec.file.name.clone(),
        description: spec.file.description.clone(),
        fit_file: spec.path.display().to_string(),
        converged: sol.stop.converged(),
        stop_reason: sol.stop.reason(),
        iterations: sol.iterations,
        rejected_steps: sol.rejected_steps,
        failed_trials: sol.failed_trials.0,
        first_failed_trial: sol.failed_trials.1.as_ref().map(ToString::to_string),
        sixdof_runs: sol.runs,
        observed_angles: problem.data().len(),
        unknowns: names.len(),
        residual_rms_deg: rms_deg(problem.data(), &sol.predicted),
        start_residual_rms_deg: (sol.start_ssr / problem.data().len() as f64)
            .sqrt()
            .to_degrees(),
        condition_number: stats.condition_number,
        coefficients,
        flights,
        correlation: CorrelationReport {
            unknowns: names,
            matrix: stats.correlation.clone(),
        },
        warnings,
    }
}

/// Flight `k`'s curves at the solution `x`: the 6-DOF at its observations
/// and densely from launch to its last observation, and its linear fit.
fn curves(
    problem: &Problem,
    k: usize,
    x: &[f64],
    linear: Option<&crate::report::fit::Fitted>,
) -> Result<Curves> {
    let data = problem.spec.flights[k].history.observations.clone();
    let xi = |s: &sixdof::Sample| Complex64::new(s.beta_rad, s.alpha_rad);
    let at_data = problem.samples_at_data(k, x)?;
    let t_end = data.last().map_or(0.0, |o| o.t_s);
    let grid = TimeGrid::with_len(0.0, t_end / CURVE_POINTS as f64, CURVE_POINTS + 1)?;
    let dense = problem.samples_at(k, x, &OutputTimes::Grid(grid))?;
    let sixdof: Vec<(f64, Complex64)> = dense.iter().map(|s| (s.t_s, xi(s))).collect();
    Ok(Curves {
        sixdof_at_data: at_data.iter().map(xi).collect(),
        linear_at_data: linear.map(|l| data.iter().map(|o| l.fit.xi(o.t_s)).collect()),
        linear: linear.map(|l| {
            sixdof
                .iter()
                .map(|&(t, _)| (t, l.fit.xi(t)))
                .filter(|(t, _)| *t >= l.report.t_start_s)
                .collect()
        }),
        sixdof,
        data,
    })
}
