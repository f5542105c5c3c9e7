//! The theory against an external angle history instead of the built-in
//! 6-DOF: another simulation, flight data or a published table
//! (`run --reference`, `check --reference`). The same metrics
//! (docs/model.md §16), on the history's own times.
//!
//! Points with one angle missing are left out of the metrics (the error
//! |xi_theory - xi_ref| needs both). The extended theory is evaluated when
//! the history's times lie on one uniform grid from t = 0 (gaps allowed: the
//! piecewise scheme steps on a grid); otherwise it is reported as not
//! applicable, with the reason.
//!
//! # Files, in `DIR/<case name>/`
//!
//! - `summary.json`: `case`, `description`, `reference` (the file),
//!   `method`, `points` (compared), `skipped` (points with one angle),
//!   `theory` (as `theory --json`), `error`, `error_by_method`,
//!   `error_extended` (as in a 6-DOF comparison), `fit` (the tricyclic
//!   motion fitted to the reference, as `fit --json`) and `warnings`.
//! - `history.csv`: `t_s,alpha_theory_deg,beta_theory_deg,alpha_reference_deg,beta_reference_deg,err_deg`,
//!   then `err_<method>_deg` for every method and
//!   `alpha_extended_deg,beta_extended_deg,err_extended_deg`.
//! - `alpha_beta.svg`: alpha against beta, the theory as a line and the
//!   reference as markers.
//!
//! `run --reference` writes no summary.csv: its rows are 6-DOF comparisons.

use super::columns::defined;
use super::comparison::{FitOutcome, MethodError};
use super::extended::{self, Model};
use super::fit::{self, fit_case};
use super::metrics::ErrorMetrics;
use super::theory::{TheoryReport, solve};
use crate::case::history::History;
use crate::case::{Case, CaseError, bridge};
use num_complex::Complex64;
use serde::Serialize;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;
use tricyclic::{Coefficients, Method, Solution, TimeGrid, TricyclicError};

/// A finished comparison of the theory with a reference history.
#[derive(Debug, Clone)]
pub struct ReferenceComparison {
    /// The case.
    pub case: Case,
    /// The reference history.
    pub history: History,
    /// The chosen method.
    pub method: Method,
    /// The theory's coefficients.
    pub coefficients: Coefficients,
    /// Every method's solution, or why it has none.
    pub solutions: BTreeMap<Method, Result<Solution, TricyclicError>>,
    /// The times of the complete points.
    pub times: Vec<f64>,
    /// The reference's xi at those times (rad).
    pub reference_xi: Vec<Complex64>,
    /// The extended theory at those times, or why not.
    pub extended: Result<Vec<Complex64>, String>,
}

/// `summary.json` of a reference comparison (module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReferenceSummary {
    /// Case name.
    pub case: String,
    /// Case description.
    pub description: String,
    /// The reference file.
    pub reference: String,
    /// The chosen method.
    pub method: Method,
    /// Points compared.
    pub points: usize,
    /// Points left out (one angle missing).
    pub skipped: usize,
    /// The chosen method's theory report.
    pub theory: TheoryReport,
    /// The chosen method's error (null where it is not defined: the theory
    /// overflows at the history's times).
    pub error: Option<ErrorMetrics>,
    /// Every method's error.
    pub error_by_method: BTreeMap<Method, MethodError>,
    /// The extended theory's error.
    pub error_extended: MethodError,
    /// The motion fitted to the reference.
    pub fit: FitOutcome,
    /// What the reader should know.
    pub warnings: Vec<String>,
}

/// The metrics of `theory` against `reference`, or why there are none
/// ([`ErrorMetrics::checked`]).
fn metrics(times: &[f64], theory: &[Complex64], reference: &[Complex64]) -> MethodError {
    match ErrorMetrics::checked(times, theory, reference) {
        Ok(m) => MethodError::Metrics(m),
        Err(error) => MethodError::NotApplicable { error },
    }
}

/// The uniform grid from 0 that holds every time in `times`, and each
/// time's index on it; `None` when there is none (spacing: the smallest gap,
/// or the first time when there is one point).
fn common_grid(times: &[f64]) -> Option<(TimeGrid, Vec<usize>)> {
    let mut dt = times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if let Some(&first) = times.first()
        && first > 0.0
    {
        dt = dt.min(first);
    }
    if !(dt.is_finite() && dt > 0.0) {
        return None;
    }
    let mut index = Vec::with_capacity(times.len());
    for &t in times {
        if t < 0.0 {
            return None;
        }
        let k = (t / dt).round();
        if (k * dt - t).abs() > 1e-6 * dt || k > flight::MAX_POINTS as f64 {
            return None;
        }
        index.push(k as usize);
    }
    let last = *index.last()?;
    let grid = TimeGrid::with_len(0.0, dt, last + 1).ok()?;
    Some((grid, index))
}

impl ReferenceComparison {
    /// Compares the case's theory (every method, and the extended theory)
    /// with `history`. Fails when the chosen method has no solution or the
    /// history has no complete point.
    pub fn run(
        case: &Case,
        path: &Path,
        history: History,
        method: Method,
    ) -> Result<Self, CaseError> {
        let (coefficients, _) = solve(case, path, method)?;
        let yaw = bridge::initial_yaw(case);
        let solutions = Method::ALL
            .into_iter()
            .map(|m| (m, Solution::new(&coefficients, &yaw, m)))
            .collect();
        let (times, reference_xi): (Vec<f64>, Vec<Complex64>) = history
            .observations
            .iter()
            .filter_map(|o| Some((o.t_s, Complex64::new(o.beta_rad?, o.alpha_rad?))))
            .unzip();
        if times.is_empty() {
            return Err(CaseError::Parse {
                path: history.path.clone(),
                message: format!(
                    "no row has both {} and {}: the error needs both angles",
                    history.columns.alpha, history.columns.beta
                ),
            });
        }
        let extended = match common_grid(&times) {
            Some((grid, index)) => extended::solve(case, &grid, Method::Exact)
                .map(|xi| index.iter().map(|&k| xi[k]).collect())
                .map_err(|e| e.to_string()),
            None => Err(
                "the reference's times are not on one uniform grid from t = 0, which the extended theory's piecewise scheme steps on"
                    .to_owned(),
            ),
        };
        Ok(Self {
            case: case.clone(),
            history,
            method,
            coefficients,
            solutions,
            times,
            reference_xi,
            extended,
        })
    }

    /// A method's xi at the compared times.
    pub fn theory_xi(&self, solution: &Solution) -> Vec<Complex64> {
        self.times.iter().map(|&t| solution.xi(t)).collect()
    }

    /// The chosen method's solution ([`Self::run`] checked it exists).
    pub fn solution(&self) -> &Solution {
        match self.solutions.get(&self.method) {
            Some(Ok(s)) => s,
            _ => unreachable!(
                "ReferenceComparison::run fails when the chosen method has no solution"
            ),
        }
    }

    /// The contents of `summary.json`.
    pub fn summary(&self, grid: &TimeGrid) -> ReferenceSummary {
        let error_by_method: BTreeMap<Method, MethodError> = self
            .solutions
            .iter()
            .map(|(&m, s)| {
                let e = match s {
                    Ok(sol) => metrics(&self.times, &self.theory_xi(sol), &self.reference_xi),
                    Err(why) => MethodError::NotApplicable {
                        error: why.to_string(),
                    },
                };
                (m, e)
            })
            .collect();
        let error = error_by_method[&self.method].metrics().copied();
        let error_extended = match &self.extended {
            Ok(xi) => metrics(&self.times, xi, &self.reference_xi),
            Err(e) => MethodError::NotApplicable { error: e.clone() },
        };
        let name = self.history.path.display().to_string();
        let has_trim = self.solution().arms().k3.norm() > 0.0;
        let options = fit::harness_options(&self.case, has_trim);
        let fit = match fit_case(
            &self.case,
            &name,
            &self.history.observations,
            Model::Extended,
            options,
        ) {
            Ok(r) => FitOutcome::Fitted(Box::new(r)),
            Err(e) => FitOutcome::Failed {
                error: e.to_string(),
            },
        };
        let skipped = self.history.observations.len() - self.times.len();
        let mut warnings = self.history.notes.clone();
        if skipped > 0 {
            warnings.push(format!(
                "{skipped} points of the reference have one angle only and are left out of the error"
            ));
        }
        ReferenceSummary {
            case: self.case.name.clone(),
            description: self.case.description.clone(),
            reference: name,
            method: self.method,
            points: self.times.len(),
            skipped,
            theory: TheoryReport::new(&self.case, &self.coefficients, self.solution(), grid),
            error,
            error_by_method,
            error_extended,
            fit,
            warnings,
        }
    }

    /// Writes `history.csv` (module docs).
    pub fn write_history_csv(&self, out: impl Write) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        let mut header: Vec<String> = [
            "t_s",
            "alpha_theory_deg",
            "beta_theory_deg",
            "alpha_reference_deg",
            "beta_reference_deg",
            "err_deg",
        ]
        .map(String::from)
        .to_vec();
        header.extend(Method::ALL.map(|m| format!("err_{}_deg", m.name().replace('-', "_"))));
        header.extend(
            [
                "alpha_extended_deg",
                "beta_extended_deg",
                "err_extended_deg",
            ]
            .map(String::from),
        );
        w.write_record(&header)?;
        let chosen = self.theory_xi(self.solution());
        let others: Vec<Option<Vec<Complex64>>> = Method::ALL
            .iter()
            .map(|m| self.solutions[m].as_ref().ok().map(|s| self.theory_xi(s)))
            .collect();
        for (k, (&t, &r)) in self.times.iter().zip(&self.reference_xi).enumerate() {
            let th = chosen[k];
            let mut row = vec![
                t,
                th.im.to_degrees(),
                th.re.to_degrees(),
                r.im.to_degrees(),
                r.re.to_degrees(),
                (th - r).norm().to_degrees(),
            ];
            row.extend(others.iter().map(|xi| {
                xi.as_ref()
                    .map_or(f64::NAN, |xi| (xi[k] - r).norm().to_degrees())
            }));
            let ext = self
                .extended
                .as_ref()
                .map_or(Complex64::new(f64::NAN, f64::NAN), |xi| xi[k]);
            row.extend([
                ext.im.to_degrees(),
                ext.re.to_degrees(),
                (ext - r).norm().to_degrees(),
            ]);
            let row: Vec<Option<f64>> = row.into_iter().map(defined).collect();
            w.serialize(row)?;
        }
        w.flush()
    }
}

impl ReferenceSummary {
    /// The short table `run --reference` prints.
    pub fn table(&self) -> String {
        use super::columns::text;
        use std::fmt::Write as _;
        let mut s = String::new();
        // Writing to a String cannot fail.
        let _ = writeln!(
            s,
            "{} against {} ({} points)",
            self.case, self.reference, self.points
        );
        let _ = writeln!(
            s,
            "  {:<18} {:>10} {:>13} {:>11} {:>11}",
            "method", "rel_max", "max_abs_deg", "rms_deg", "t_at_max_s"
        );
        let rows = self
            .error_by_method
            .iter()
            .map(|(m, e)| (m.name().to_owned(), *m == self.method, e))
            .chain(std::iter::once((
                "extended".to_owned(),
                false,
                &self.error_extended,
            )));
        for (name, chosen, e) in rows {
            let mark = if chosen { "*" } else { " " };
            match e {
                MethodError::Metrics(e) => {
                    let _ = writeln!(
                        s,
                        "{mark} {:<18} {:>10} {:>13} {:>11} {:>11}",
                        name,
                        text(e.rel_max, |v| format!("{:.4}%", 100.0 * v)),
                        text(Some(e.max_abs_deg), |v| format!("{:.6}", flight::Num(v))),
                        text(Some(e.rms_deg), |v| format!("{:.6}", flight::Num(v))),
                        text(Some(e.t_at_max_s), |v| format!("{:.4}", flight::Num(v)))
                    );
                }
                MethodError::NotApplicable { error } => {
                    let _ = writeln!(s, "{mark} {name:<18} not applicable: {error}");
                }
            }
        }
        for w in &self.warnings {
            let _ = writeln!(s, "  warning: {w}");
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_with_a_gap_is_found_and_irregular_times_have_none() {
        let times = [0.0, 0.05, 0.15, 0.2, 1.1];
        let (grid, index) = common_grid(&times).unwrap();
        assert_eq!(index, vec![0, 1, 3, 4, 22]);
        assert!((grid.dt_s() - 0.05).abs() < 1e-15);
        assert!(common_grid(&[0.0, 0.05, 0.12]).is_none());
        let (_, index) = common_grid(&[0.3, 0.6]).unwrap();
        assert_eq!(index, vec![1, 2]);
    }
}
