//! Identification from flights: the 6-DOF fitted to several measured
//! histories at once, the aerodynamic coefficients shared by every flight
//! and each flight with its own initial state (Chapman and Kirk's
//! output-error method; docs/model.md §22).
//!
//! | module | holds |
//! |---|---|
//! | `spec` | the fit file: the free coefficients, the flights (a case, a history, values set on the case, the free initial state), loaded and checked |
//! | `start` | each flight's linear-theory fit, judged, and the start values the kept ones give |
//! | `channels` | what is measured: the history's angles in its form and the position, station by station, measured and as the 6-DOF gives them |
//! | `problem` | the unknowns and the 6-DOF's prediction of each flight's measurements, in the history's own form, weighted by each channel's noise |
//! | `noise` | each flight's channels' noise: given, or estimated from the data and the residuals |
//! | `solver` | Gauss-Newton with Levenberg-Marquardt damping, sensitivities by central differences |
//! | `statistics` | standard errors, correlations, condition number, undetermined unknowns |
//! | [`report`] | identify.json, identify.csv and the table |
//! | [`synthetic`] | a case's own 6-DOF as range data: irregular times, seeded noise, missing angles |

pub(crate) mod channels;
pub(crate) mod noise;
pub(crate) mod problem;
pub mod report;
pub(crate) mod solver;
pub(crate) mod spec;
pub(crate) mod start;
pub(crate) mod statistics;
pub mod synthetic;

pub use report::IdentifyReport;
pub use solver::Options;
pub use spec::{FitFile, FlightEntry, InitialParameter, LoadedFlight, Sigma, Spec};

use anyhow::{Result, anyhow};
use case::history::AngleForm;
use channels::Channel;
use flight::{OutputTimes, TimeGrid};
use num_complex::Complex64;
use problem::Problem;
use report::{
    CoefficientReport, CorrelationReport, Curves, Estimate, FlightReport, InitialReport,
    LinearSummary, SigmaReport,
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
/// error means the fit could not start (too few values, a start that does
/// not run); a fit that does not converge is a report whose `converged` is
/// false.
pub fn identify(spec: &Spec, options: Options) -> Result<IdentifyReport> {
    let fits = start::linear_fits(spec);
    let left_out = start::judge(&fits);
    let mut notes = Vec::new();
    for (k, why) in left_out.iter().enumerate() {
        if let Some(why) = why {
            notes.push(format!(
                "flight[{k}] ({}) is left out of the start: {why}",
                spec.file.flights[k].history
            ));
        }
    }
    let starts = start::shared_starts(spec, &fits, &left_out);
    let given = noise::given(spec);
    let provisional = noise::provisional(spec, &given);
    let from_linear = starts.iter().any(Option::is_some);
    let from_cases = || Problem::new(spec, &vec![None; starts.len()], &provisional);
    let problem = Problem::new(spec, &starts, &provisional)?;
    let (problem, sol) = match solver::solve(&problem, options) {
        Ok(sol) if sol.stop.converged() || !from_linear => (problem, sol),
        // The linear fits' start may lie outside the basin of the answer
        // (a poor fit's static moment, a flight the linear theory does not
        // describe): the cases' values are tried too, and the better kept.
        Ok(sol) => {
            let cases = from_cases()?;
            match solver::solve(&cases, options) {
                Ok(again) if again.ssr < sol.ssr => {
                    notes.push(format!(
                        "the fit from the linear fits' start did not converge ({}): it restarted from the cases' values",
                        sol.stop.reason()
                    ));
                    (cases, again)
                }
                _ => {
                    notes.push(format!(
                        "the fit from the linear fits' start did not converge ({}), and a restart from the cases' values did no better",
                        sol.stop.reason()
                    ));
                    (problem, sol)
                }
            }
        }
        // The linear fits' values may be ones the 6-DOF cannot fly (a
        // static moment of the wrong sign from a poor fit): the cases'
        // values are the start then.
        Err(f) if from_linear => {
            let cases = from_cases()?;
            let sol = solver::solve(&cases, options)
                .map_err(|f| anyhow!("the start cannot be run by the 6-DOF: {f}"))?;
            notes.push(format!(
                "the linear fits' start cannot be run by the 6-DOF ({f}): the fit started from the cases' values"
            ));
            (cases, sol)
        }
        Err(f) => return Err(anyhow!("the start cannot be run by the 6-DOF: {f}")),
    };
    let (problem, sol) = noise::reestimated(problem, sol, &given, options);
    let stats = statistics::statistics(&sol.jacobian, sol.ssr);
    let mut report = assemble(spec, &problem, &sol, &stats, &fits, &given);
    report.warnings.splice(0..0, notes);
    Ok(report)
}

/// Whether a value with standard error `se` is determined: more than two
/// standard errors from 0 (a coefficient the flights cannot tell from 0 is
/// not reported as a confident number).
fn determined(value: f64, se: f64) -> bool {
    2.0 * se < value.abs()
}

/// The rms of `residuals`, `None` without any.
fn rms(residuals: &[f64]) -> Option<f64> {
    (!residuals.is_empty())
        .then(|| (residuals.iter().map(|r| r * r).sum::<f64>() / residuals.len() as f64).sqrt())
}

/// The rms of channel `c`'s residuals over every flight at `predicted`.
fn channel_rms(problem: &Problem, c: Channel, predicted: &[f64]) -> Option<f64> {
    let all: Vec<f64> = (0..problem.flights())
        .flat_map(|k| problem.residuals(k, c, predicted))
        .collect();
    rms(&all)
}

fn assemble(
    spec: &Spec,
    problem: &Problem,
    sol: &Solution,
    stats: &Statistics,
    fits: &[start::LinearFit],
    given: &[[Option<f64>; 2]],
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
                    "{} cannot be determined from these flights: the measurements do not change with it, or change with it only as they change with the other unknowns; its value is the last iterate's, without a standard error",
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
            let curves = curves(problem, k, &sol.x, linear.as_ref().ok().map(|b| &**b))
                .unwrap_or_else(|e| {
                    warnings.push(format!("flight[{k}]: no curves for the figure: {e}"));
                    Curves {
                        data: f.history.records.clone(),
                        ..Curves::default()
                    }
                });
            let angles = problem.residuals(k, Channel::Angle, &sol.predicted);
            let positions = problem.residuals(k, Channel::Position, &sol.predicted);
            let sigma = problem.sigmas()[k];
            let from = |c: Channel, n: usize| {
                (n > 0).then_some(if given[k][c.index()].is_some() {
                    "fit file"
                } else {
                    "residuals"
                })
            };
            FlightReport {
                case: entry.case.clone(),
                history: entry.history.clone(),
                form: f.history.form.name(),
                points: f.history.records.len(),
                angles: angles.len(),
                positions: positions.len(),
                residual_rms_deg: rms(&angles).map(f64::to_degrees),
                position_rms: rms(&positions),
                sigma: SigmaReport {
                    angles_deg: (!angles.is_empty()).then(|| sigma[0].to_degrees()),
                    angles_from: from(Channel::Angle, angles.len()),
                    position: (!positions.is_empty()).then_some(sigma[1]),
                    position_from: from(Channel::Position, positions.len()),
                },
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
        .collect::<Vec<FlightReport>>();
    let [start_angles, start_positions] = sol.start_rms;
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
        observed_angles: flights.iter().map(|f| f.angles).sum(),
        observed_positions: flights.iter().map(|f| f.positions).sum(),
        unknowns: names.len(),
        residual_rms_deg: channel_rms(problem, Channel::Angle, &sol.predicted).map(f64::to_degrees),
        start_residual_rms_deg: start_angles.map(f64::to_degrees),
        position_rms: channel_rms(problem, Channel::Position, &sol.predicted),
        start_position_rms: start_positions,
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

/// Flight `k`'s curves at the solution `x`: the 6-DOF at its stations and
/// densely from launch to its last station, and its linear fit.
fn curves(
    problem: &Problem,
    k: usize,
    x: &[f64],
    linear: Option<&crate::report::fit::Fitted>,
) -> Result<Curves> {
    let flight = &problem.spec.flights[k];
    let data = flight.history.records.clone();
    let form = flight.history.form;
    let at_data = problem.samples_at_data(k, x)?;
    let t_end = data.last().map_or(0.0, |r| r.t_s);
    let grid = TimeGrid::with_len(0.0, t_end / CURVE_POINTS as f64, CURVE_POINTS + 1)?;
    let dense = problem.samples_at(k, x, &OutputTimes::Grid(grid))?;
    let sixdof: Vec<(f64, Complex64)> = dense.iter().map(|s| (s.t_s, pair(form, s))).collect();
    // The linear fit in the history's form: the body form's against the
    // point-mass path (report::range).
    let linear_curve = |times: &[f64]| -> Result<Vec<Complex64>> {
        let l = linear.ok_or_else(|| anyhow!("no linear fit"))?;
        let xi: Vec<Complex64> = times.iter().map(|&t| l.fit.xi(t)).collect();
        Ok(match form {
            AngleForm::Aerodynamic | AngleForm::Total => xi,
            AngleForm::Body => {
                let gammas = crate::report::range::path_angles(&flight.case, times)
                    .map_err(|e| anyhow!(e))?;
                xi.iter()
                    .zip(gammas)
                    .map(|(&z, g)| {
                        let (theta, psi) = crate::report::range::body_from_total(z, g);
                        Complex64::new(psi, theta)
                    })
                    .collect()
            }
        })
    };
    let data_times: Vec<f64> = data.iter().map(|r| r.t_s).collect();
    let linear_dense = linear.and_then(|l| {
        let times: Vec<f64> = dense
            .iter()
            .map(|s| s.t_s)
            .filter(|t| *t >= l.report.t_start_s)
            .collect();
        let z = linear_curve(&times).ok()?;
        Some(times.into_iter().zip(z).collect())
    });
    Ok(Curves {
        sixdof_at_data: at_data,
        linear_at_data: linear.map(|l| data_times.iter().map(|&t| l.fit.xi(t)).collect()),
        linear_in_form_at_data: linear_curve(&data_times).ok(),
        linear: linear_dense,
        sixdof,
        data,
    })
}

/// A sample's two angles in `form` as one complex number, second + i first
/// (beta + i alpha, xi_6, psi + i theta): what the figure draws.
pub(crate) fn pair(form: AngleForm, s: &sixdof::Sample) -> Complex64 {
    match form {
        AngleForm::Aerodynamic => Complex64::new(s.beta_rad, s.alpha_rad),
        AngleForm::Total => s.xi,
        AngleForm::Body => Complex64::new(s.yaw_rad(), s.pitch_rad()),
    }
}
