//! The report of an identification: `identify --json` prints it,
//! `identify --out DIR` writes it as identify.json with identify.csv and one
//! figure per flight.
//!
//! # JSON (identify.json)
//!
//! | key | meaning |
//! |---|---|
//! | `name`, `description`, `fit_file` | the fit file |
//! | `converged`, `stop_reason` | whether and why the iteration stopped |
//! | `iterations`, `rejected_steps`, `failed_trials`, `first_failed_trial`, `sixdof_runs` | what it took: accepted steps, rejected trial steps, trial points at which a flight's 6-DOF failed (and the first reason), 6-DOF runs |
//! | `observed_angles`, `unknowns` | m and n |
//! | `residual_rms_deg`, `start_residual_rms_deg` | the residual rms at the solution and at the start |
//! | `condition_number` | of the unit-column sensitivities (null when singular) |
//! | `coefficients` | per free coefficient: `path`, `value`, `se`, `start`, `start_from` ("linear fit" or "case"), `determined`, and `linear_fit`: each flight's linear-theory value and se (null where the linear fit does not give it) |
//! | `flights` | per flight: `case`, `history`, `points`, `angles`, `residual_rms_deg`, `initial` (per fitted initial value: `name`, `path`, `value`, `se`, `start`), `linear_fit` (`residual_rms_deg`, or `error` when it failed; the other null) |
//! | `correlation` | `unknowns` (names) and `matrix` (null where undefined) |
//! | `warnings` | unknowns the flights do not determine, pairs they do not separate, failed linear fits |
//!
//! # CSV (identify.csv)
//!
//! `flight,t_s,alpha_deg,beta_deg,alpha_6dof_deg,beta_6dof_deg,alpha_linear_deg,beta_linear_deg`:
//! one row per observation of every flight, the measured angles (empty
//! where missing), the identified 6-DOF's and the flight's linear fit's
//! (empty where that fit failed).

use crate::report::cells::{cell, opt_cell, text};
use flight::Num;
use num_complex::Complex64;
use serde::Serialize;
use std::fmt::Write as _;
use std::io::Write;
use tricyclic::fit::Observation;

/// A free coefficient's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoefficientReport {
    /// Its case path.
    pub path: String,
    /// The identified value.
    pub value: f64,
    /// Its standard error (null: undetermined).
    pub se: Option<f64>,
    /// Where the iteration started.
    pub start: f64,
    /// Where the start came from.
    pub start_from: &'static str,
    /// Whether the flights determine it: it has a standard error and lies
    /// more than two of them from 0 (two coefficients the flights hardly
    /// separate are named in a warning too).
    pub determined: bool,
    /// Each flight's linear-theory estimate.
    pub linear_fit: Vec<Option<Estimate>>,
}

/// A value and its standard error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    pub value: f64,
    /// Its standard error.
    pub se: Option<f64>,
}

/// A fitted initial value of a flight.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct InitialReport {
    /// Its name in `free_initial`.
    pub(crate) name: &'static str,
    /// The case path.
    pub(crate) path: String,
    /// The identified value.
    pub(crate) value: f64,
    /// Its standard error.
    pub(crate) se: Option<f64>,
    /// Where the iteration started (the case's).
    pub(crate) start: f64,
}

/// A flight's linear fit in brief.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct LinearSummary {
    /// Its residual rms (deg; null when it failed).
    pub(crate) residual_rms_deg: Option<f64>,
    /// Why it failed (null when it did not).
    pub(crate) error: Option<String>,
}

/// A flight's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightReport {
    /// The case file, as the fit file names it.
    pub(crate) case: String,
    /// The history, as the fit file names it.
    pub(crate) history: String,
    /// Observations.
    pub(crate) points: usize,
    /// Observed angles.
    pub angles: usize,
    /// Its residual rms at the solution (deg).
    pub(crate) residual_rms_deg: f64,
    /// Its fitted initial state.
    pub(crate) initial: Vec<InitialReport>,
    pub(crate) linear_fit: LinearSummary,
    /// Its figure's curves (not serialized).
    #[serde(skip)]
    pub(crate) curves: Curves,
}

/// A flight's observations and the two models' angles, for identify.csv
/// and the figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Curves {
    /// The observations.
    pub(crate) data: Vec<Observation>,
    /// The identified 6-DOF at each observation (xi = beta + i alpha, rad).
    pub(crate) sixdof_at_data: Vec<Complex64>,
    /// The linear fit at each observation, when it exists.
    pub(crate) linear_at_data: Option<Vec<Complex64>>,
    /// The identified 6-DOF, densely.
    pub(crate) sixdof: Vec<(f64, Complex64)>,
    /// The linear fit, densely.
    pub(crate) linear: Option<Vec<(f64, Complex64)>>,
}

/// The correlations of the unknowns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CorrelationReport {
    /// The unknowns' names, in the matrix's order.
    pub(crate) unknowns: Vec<String>,
    pub matrix: Vec<Vec<Option<f64>>>,
}

/// The whole report (module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IdentifyReport {
    /// The fit file's name.
    pub(crate) name: String,
    pub(crate) description: String,
    pub(crate) fit_file: String,
    /// Whether the iteration converged.
    pub converged: bool,
    /// Why it stopped.
    pub stop_reason: String,
    /// Accepted steps.
    pub iterations: usize,
    /// Rejected trial steps.
    pub(crate) rejected_steps: usize,
    /// Trial points at which a flight's 6-DOF failed.
    pub(crate) failed_trials: usize,
    /// The first such failure.
    pub(crate) first_failed_trial: Option<String>,
    /// 6-DOF runs made.
    pub sixdof_runs: usize,
    /// Observed angles (m).
    pub observed_angles: usize,
    /// Unknowns (n).
    pub unknowns: usize,
    /// The residual rms at the solution (deg).
    pub residual_rms_deg: f64,
    /// The residual rms at the start (deg).
    pub(crate) start_residual_rms_deg: f64,
    pub(crate) condition_number: Option<f64>,
    /// The free coefficients.
    pub coefficients: Vec<CoefficientReport>,
    pub flights: Vec<FlightReport>,
    /// The correlations.
    pub correlation: CorrelationReport,
    /// What the reader must know.
    pub warnings: Vec<String>,
}

impl IdentifyReport {
    /// The report as a readable table.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let se = |v: Option<f64>| text(v, |x| format!("{:.6}", Num(x)));
        // Writing to a String cannot fail.
        let _ = writeln!(
            s,
            "{}: identification from {} flight{}, {} angles, {} unknowns",
            self.name,
            self.flights.len(),
            if self.flights.len() == 1 { "" } else { "s" },
            self.observed_angles,
            self.unknowns
        );
        let _ = writeln!(
            s,
            "  {} after {} iterations ({} rejected steps, {} 6-DOF runs)",
            self.stop_reason, self.iterations, self.rejected_steps, self.sixdof_runs
        );
        let _ = writeln!(
            s,
            "  residual rms {:.6} deg (start {:.6} deg), condition number {}",
            Num(self.residual_rms_deg),
            Num(self.start_residual_rms_deg),
            text(self.condition_number, |v| format!("{v:.4e}"))
        );
        let _ = writeln!(
            s,
            "  {:<28} {:>14} {:>12} {:>14} {:<11} linear fit per flight",
            "coefficient", "value", "+-", "start", "from"
        );
        for c in &self.coefficients {
            let linear: Vec<String> = c
                .linear_fit
                .iter()
                .map(|e| {
                    e.map_or_else(
                        || "n/a".to_owned(),
                        |e| format!("{:.6} +- {}", Num(e.value), se(e.se)),
                    )
                })
                .collect();
            let _ = writeln!(
                s,
                "  {:<28} {:>14.6} {:>12} {:>14.6} {:<11} {}{}",
                c.path,
                Num(c.value),
                se(c.se),
                Num(c.start),
                c.start_from,
                linear.join(", "),
                if c.determined { "" } else { "  (undetermined)" }
            );
        }
        for (k, f) in self.flights.iter().enumerate() {
            let _ = writeln!(
                s,
                "  flight[{k}] {} with {}: {} points, {} angles, rms {:.6} deg (linear fit {})",
                f.case,
                f.history,
                f.points,
                f.angles,
                Num(f.residual_rms_deg),
                f.linear_fit
                    .residual_rms_deg
                    .map_or_else(|| "failed".to_owned(), |v| format!("{:.6} deg", Num(v)))
            );
            for i in &f.initial {
                let _ = writeln!(
                    s,
                    "    {:<26} {:>14.6} {:>12} {:>14.6}",
                    i.name,
                    Num(i.value),
                    se(i.se),
                    Num(i.start)
                );
            }
        }
        for w in &self.warnings {
            let _ = writeln!(s, "  warning: {w}");
        }
        s
    }

    /// Writes identify.csv (module docs).
    pub(crate) fn write_csv(&self, out: impl Write) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        w.write_record([
            "flight",
            "t_s",
            "alpha_deg",
            "beta_deg",
            "alpha_6dof_deg",
            "beta_6dof_deg",
            "alpha_linear_deg",
            "beta_linear_deg",
        ])?;
        for (k, f) in self.flights.iter().enumerate() {
            let c = &f.curves;
            for (i, o) in c.data.iter().enumerate() {
                let six = c.sixdof_at_data.get(i);
                let lin = c.linear_at_data.as_ref().and_then(|l| l.get(i));
                let deg = |v: Option<f64>| opt_cell(v.map(f64::to_degrees));
                w.write_record([
                    k.to_string(),
                    cell(o.t_s),
                    deg(o.alpha_rad),
                    deg(o.beta_rad),
                    deg(six.map(|z| z.im)),
                    deg(six.map(|z| z.re)),
                    deg(lin.map(|z| z.im)),
                    deg(lin.map(|z| z.re)),
                ])?;
            }
        }
        w.flush()
    }
}
