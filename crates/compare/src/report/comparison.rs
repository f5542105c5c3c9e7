//! Theory against 6-DOF on one case: both on the case's time grid, the error
//! of every theory method (docs/model.md §16), and the
//! files `run` writes.
//!
//! # Files, in `DIR/<case name>/`
//!
//! - `history.csv`: `t_s,alpha_theory_deg,beta_theory_deg,alpha_6dof_deg,beta_6dof_deg,total_angle_6dof_deg,err_deg`,
//!   then `xi_beta_6dof_deg,xi_alpha_6dof_deg`, `err_<method>_deg` for every
//!   method, and `alpha_extended_deg,beta_extended_deg,err_extended_deg` (the
//!   extended theory). The theory columns are the chosen method's; the 6-DOF angles are
//!   alpha = atan2(w_nr, u), beta = asin(v_nr/V) in the non-rolling frame;
//!   `err_deg` = |xi_theory - xi_6| with xi_6 in total-angle form.
//! - `summary.json`: `case`, `description`, `method`, `theory` (as
//!   `theory --json`), `sixdof` (`rhs_evals`, `accepted_steps`,
//!   `rejected_steps`), `error` (the chosen method's [`ErrorMetrics`]) and
//!   `error_by_method` (the metrics of every method, or `{"error": why}` for a
//!   method that does not apply, e.g. Vaughn's forms for a gyroscopically
//!   unstable body), `error_extended` (the extended theory's metrics, exact
//!   method) and `error_budget` (`[{step, rel_max, max_abs_deg, rms_deg}]`
//!   for the steps `vaughn1968`, `gravity`, `forces`, `varying`, `nonlinear`, cumulative).
//! - `alpha_beta.svg`: the report's Figures 5 and 6, alpha against beta.
//! - `error.svg`: err_deg against time, one line per method.
//!
//! (The figures are drawn by `plot::comparison`, which reads a
//! [`Comparison`]; `commands` writes the four files.)

use super::columns::{defined, text};
use super::extended::{self, BudgetEntry, Model, Step, StepResult};
use super::fit::{self, FitReport};
use super::metrics::ErrorMetrics;
use super::sixdof::run_sixdof;
use super::theory::{TheoryReport, solve};
use crate::case::{Case, CaseError, bridge};
use num_complex::Complex64;
use serde::Serialize;
use sixdof::StepStats;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;
use tricyclic::{Coefficients, Method, Solution, TimeGrid, TricyclicError};

/// One method's error, or why the method does not apply.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MethodError {
    /// The metrics.
    Metrics(ErrorMetrics),
    /// The method has no solution for this case.
    NotApplicable {
        /// Why.
        error: String,
    },
}

impl MethodError {
    /// The metrics, if the method applies.
    pub fn metrics(&self) -> Option<&ErrorMetrics> {
        match self {
            MethodError::Metrics(m) => Some(m),
            MethodError::NotApplicable { .. } => None,
        }
    }
}

/// The fit of the 6-DOF's own history, or why it failed.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum FitOutcome {
    /// The fit.
    Fitted(Box<FitReport>),
    /// Why there is none.
    Failed {
        /// Why.
        error: String,
    },
}

/// `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Case name.
    pub case: String,
    /// Case description.
    pub description: String,
    /// The chosen method.
    pub method: Method,
    /// The chosen method's theory report.
    pub theory: TheoryReport,
    /// 6-DOF step statistics.
    pub sixdof: StepStats,
    /// The chosen method's error.
    pub error: ErrorMetrics,
    /// Every method's error, keyed by method name.
    pub error_by_method: BTreeMap<Method, MethodError>,
    /// The extended theory's error (exact method; docs/model.md §17, §18).
    pub error_extended: MethodError,
    /// The error budget: each term the report left out, added in turn.
    pub error_budget: Vec<BudgetEntry>,
    /// The Mach numbers the 6-DOF flew, `[lowest, highest]`, for a case with
    /// a Mach table (null without one).
    pub mach_range_flown: Option<[f64; 2]>,
    /// What the reader should know, e.g. that the flight left the Mach table.
    pub warnings: Vec<String>,
    /// The tricyclic motion fitted to the 6-DOF's history, and the
    /// effective coefficients it implies beside the case's (extended model;
    /// docs/model.md §19).
    pub fit: FitOutcome,
}

/// A finished comparison of one case.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The case.
    pub case: Case,
    /// The grid both models were evaluated on.
    pub grid: TimeGrid,
    /// The theory's coefficients.
    pub coefficients: Coefficients,
    /// The chosen method.
    pub method: Method,
    /// Every method's solution, or why it has none.
    pub solutions: BTreeMap<Method, Result<Solution, TricyclicError>>,
    /// The 6-DOF samples on the grid.
    pub sixdof: sixdof::Run,
    /// The extended theory, step by step ([`extended::budget`]).
    pub budget: Vec<(Step, StepResult)>,
}

/// Points of the finer grid used for the figures' 6-DOF lines, per grid step.
const PLOT_REFINEMENT: usize = 10;
/// Most points in a figure's line.
const PLOT_MAX_POINTS: usize = 20_000;

impl Comparison {
    /// Runs the theory (every method) and the 6-DOF on the case's grid, or on
    /// one with `t_end_s` and `dt_s` overridden. Fails when the chosen method
    /// or the 6-DOF fails.
    pub fn run(
        case: &Case,
        path: &Path,
        method: Method,
        t_end_s: Option<f64>,
        dt_s: Option<f64>,
    ) -> Result<Self, CaseError> {
        let grid = case.grid_with(path, t_end_s, dt_s)?;
        let (coefficients, _) = solve(case, path, method)?;
        let yaw = bridge::initial_yaw(case);
        let solutions = Method::ALL
            .into_iter()
            .map(|m| (m, Solution::new(&coefficients, &yaw, m)))
            .collect();
        let sixdof = run_sixdof(case, path, &grid)?;
        let budget = extended::budget(case, &grid);
        Ok(Self {
            case: case.clone(),
            grid,
            coefficients,
            method,
            solutions,
            sixdof,
            budget,
        })
    }

    /// The chosen method's solution (it exists: [`Self::run`] checked it).
    pub fn solution(&self) -> &Solution {
        match self.solutions.get(&self.method) {
            Some(Ok(s)) => s,
            _ => unreachable!("Comparison::run fails when the chosen method has no solution"),
        }
    }

    /// xi_6 on the grid (rad).
    pub fn sixdof_xi(&self) -> Vec<Complex64> {
        self.sixdof.samples.iter().map(|s| s.xi).collect()
    }

    /// A method's xi on the grid (rad).
    pub fn theory_xi(&self, solution: &Solution) -> Vec<Complex64> {
        let mut xi = vec![Complex64::new(0.0, 0.0); self.grid.len()];
        solution.for_each_on_grid(&self.grid, |k, z| xi[k] = z);
        xi
    }

    /// Every method's error.
    pub fn error_by_method(&self) -> BTreeMap<Method, MethodError> {
        let times: Vec<f64> = self.grid.times().collect();
        let six = self.sixdof_xi();
        self.solutions
            .iter()
            .map(|(&m, s)| {
                let e = match s {
                    Ok(sol) => {
                        MethodError::Metrics(ErrorMetrics::new(&times, &self.theory_xi(sol), &six))
                    }
                    Err(why) => MethodError::NotApplicable {
                        error: why.to_string(),
                    },
                };
                (m, e)
            })
            .collect()
    }

    /// The contents of `summary.json`.
    pub fn summary(&self) -> Summary {
        let error_by_method = self.error_by_method();
        // The chosen method has a solution: Self::run fails otherwise.
        let error = *error_by_method[&self.method]
            .metrics()
            .expect("the chosen method has a solution");
        let times: Vec<f64> = self.grid.times().collect();
        let entries = extended::entries(&self.budget, &times, &self.sixdof_xi());
        // The extended theory is the budget's last step.
        let error_extended = match entries.last() {
            Some((_, Some(m))) => MethodError::Metrics(*m),
            Some((entry, None)) => MethodError::NotApplicable {
                error: entry.error.clone().unwrap_or_default(),
            },
            None => unreachable!("the budget has every step"),
        };
        let mach_range_flown = self.mach_range_flown();
        Summary {
            case: self.case.name.clone(),
            description: self.case.description.clone(),
            method: self.method,
            theory: TheoryReport::new(&self.case, &self.coefficients, self.solution(), &self.grid),
            sixdof: self.sixdof.stats,
            error,
            error_by_method,
            error_extended,
            error_budget: entries.into_iter().map(|(entry, _)| entry).collect(),
            mach_range_flown,
            warnings: self.warnings(mach_range_flown),
            fit: self.fit(),
        }
    }

    /// The fit of the 6-DOF's history ([`fit::harness_options`]).
    pub fn fit(&self) -> FitOutcome {
        let obs = fit::sixdof_observations(&self.sixdof);
        let has_trim = self.solution().arms().k3.norm() > 0.0;
        let options = fit::harness_options(&self.case, has_trim);
        match fit::fit_case(&self.case, "6-DOF", &obs, Model::Extended, options) {
            Ok(report) => FitOutcome::Fitted(Box::new(report)),
            Err(e) => FitOutcome::Failed {
                error: e.to_string(),
            },
        }
    }

    /// The Mach numbers the 6-DOF flew (with a Mach table): V/a(h) at each
    /// grid point in the atmosphere, the fixed launch Mach number with
    /// constant q'.
    pub fn mach_range_flown(&self) -> Option<[f64; 2]> {
        let case = &self.case;
        case.aero.mach_table.as_ref()?;
        let machs = self
            .sixdof
            .samples
            .iter()
            .map(|s| match case.sixdof.dynamic_pressure {
                crate::case::DynamicPressureMode::Atmosphere => {
                    let h = case.flight.altitude - s.position[2];
                    sixdof::atmosphere::speed_of_sound(case.units, h)
                        .map_or(f64::NAN, |a| s.speed / a)
                }
                crate::case::DynamicPressureMode::Constant => bridge::launch_mach(case),
            });
        let (lo, hi) = machs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), m| {
            (a.min(m), b.max(m))
        });
        (lo.is_finite() && hi.is_finite()).then_some([lo, hi])
    }

    /// Warnings about the comparison: a flight (its Mach numbers `range`)
    /// that leaves its Mach table, whose end values then hold, or whose total
    /// angle goes beyond its alpha table's last angle.
    pub fn warnings(&self, range: Option<[f64; 2]>) -> Vec<String> {
        let mut out = Vec::new();
        if let (Some([lo, hi]), Some(t)) = (range, &self.case.aero.mach_table)
            && let (Some(first), Some(last)) = (t.mach.first(), t.mach.last())
            && (lo < *first || hi > *last)
        {
            out.push(format!(
                "the flight's Mach number, {lo:.3} to {hi:.3}, leaves the Mach table's {first} to {last}: beyond its ends the coefficients are held at the end values"
            ));
        }
        if let Some(t) = self.case.aero.alpha_table() {
            let top = self
                .sixdof
                .samples
                .iter()
                .map(|s| s.total_angle_rad)
                .fold(0.0_f64, f64::max);
            if top > t.alpha_max_rad() {
                out.push(format!(
                    "the flight's total angle reaches {:.3} deg, beyond the alpha table's last angle {} deg: Cm is held at its last value there",
                    top.to_degrees(),
                    flight::Num(t.alpha_max_rad().to_degrees())
                ));
            }
        }
        out
    }

    /// The extended theory's xi on the grid: the budget's last step.
    pub fn extended(&self) -> &StepResult {
        // The budget has every step (extended::budget).
        &self.budget[self.budget.len() - 1].1
    }

    /// Writes `history.csv` (columns in the module docs).
    pub fn write_history_csv(&self, out: impl Write) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        let mut header: Vec<String> = [
            "t_s",
            "alpha_theory_deg",
            "beta_theory_deg",
            "alpha_6dof_deg",
            "beta_6dof_deg",
            "total_angle_6dof_deg",
            "err_deg",
            "xi_beta_6dof_deg",
            "xi_alpha_6dof_deg",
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
        let extended = self.extended().as_ref().ok();
        let chosen = self.theory_xi(self.solution());
        let others: Vec<Option<Vec<Complex64>>> = Method::ALL
            .iter()
            .map(|m| self.solutions[m].as_ref().ok().map(|s| self.theory_xi(s)))
            .collect();
        for (k, s) in self.sixdof.samples.iter().enumerate() {
            let th = chosen[k];
            let mut row: Vec<f64> = vec![
                self.grid.time(k),
                th.im.to_degrees(),
                th.re.to_degrees(),
                s.alpha_rad.to_degrees(),
                s.beta_rad.to_degrees(),
                s.total_angle_rad.to_degrees(),
                (th - s.xi).norm().to_degrees(),
                s.xi.re.to_degrees(),
                s.xi.im.to_degrees(),
            ];
            row.extend(others.iter().map(|xi| {
                xi.as_ref()
                    .map_or(f64::NAN, |xi| (xi[k] - s.xi).norm().to_degrees())
            }));
            let ext = extended.map_or(Complex64::new(f64::NAN, f64::NAN), |xi| xi[k]);
            row.extend([
                ext.im.to_degrees(),
                ext.re.to_degrees(),
                (ext - s.xi).norm().to_degrees(),
            ]);
            let row: Vec<Option<f64>> = row.into_iter().map(defined).collect();
            w.serialize(row)?;
        }
        w.flush()
    }

    /// The 6-DOF on a grid ten times finer (at most 20,000 points), for smooth lines.
    pub fn fine_run(&self, path: &Path) -> Result<(TimeGrid, sixdof::Run), CaseError> {
        let n = ((self.grid.len() - 1) * PLOT_REFINEMENT).clamp(1, PLOT_MAX_POINTS - 1);
        let fine = TimeGrid::with_len(
            self.grid.t0_s(),
            (self.grid.t_end_s() - self.grid.t0_s()) / n as f64,
            n + 1,
        )
        .map_err(|source| CaseError::Theory {
            path: path.to_owned(),
            reason: source.into(),
        })?;
        let run = run_sixdof(&self.case, path, &fine)?;
        Ok((fine, run))
    }
}

impl Summary {
    /// The short table `run` prints for a case.
    pub fn table(&self) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        // Writing to a String cannot fail.
        let _ = writeln!(
            s,
            "{}  ({}; 6-DOF {} steps, {} right-hand sides)",
            self.case,
            self.theory.classification,
            self.sixdof.accepted_steps,
            self.sixdof.rhs_evals
        );
        let _ = writeln!(
            s,
            "  {:<18} {:>10} {:>13} {:>11} {:>11}",
            "method", "rel_max", "max_abs_deg", "rms_deg", "t_at_max_s"
        );
        for (m, e) in &self.error_by_method {
            let mark = if *m == self.method { "*" } else { " " };
            match e {
                MethodError::Metrics(e) => {
                    let _ = writeln!(
                        s,
                        "{mark} {:<18} {:>10} {:>13.6} {:>11.6} {:>11.4}",
                        m.name(),
                        text(e.rel_max, |v| format!("{:.4}%", 100.0 * v)),
                        e.max_abs_deg,
                        e.rms_deg,
                        e.t_at_max_s
                    );
                }
                MethodError::NotApplicable { error } => {
                    let _ = writeln!(s, "{mark} {:<18} not applicable: {error}", m.name());
                }
            }
        }
        let budget: Vec<String> = self
            .error_budget
            .iter()
            .map(|b| {
                format!(
                    "{} {}",
                    b.step.name(),
                    text(b.rel_max, |v| format!("{:.4}%", 100.0 * v))
                )
            })
            .collect();
        let _ = writeln!(s, "  error budget (exact, rel_max): {}", budget.join(", "));
        for w in &self.warnings {
            let _ = writeln!(s, "  warning: {w}");
        }
        s
    }
}
