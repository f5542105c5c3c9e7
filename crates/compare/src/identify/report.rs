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
//! | `observed_angles`, `observed_positions`, `unknowns` | the measured angles and position components (m is their sum) and n |
//! | `residual_rms_deg`, `start_residual_rms_deg` | the angles' residual rms at the solution and at the start (null without angles) |
//! | `position_rms`, `start_position_rms` | the positions' residual rms (the case's length unit; null without positions) |
//! | `condition_number` | of the unit-column sensitivities (null when singular) |
//! | `coefficients` | per free coefficient: `path`, `value`, `se`, `start`, `start_from` ("linear fit" or "case"), `determined`, and `linear_fit`: each flight's linear-theory value and se (null where the linear fit does not give it) |
//! | `flights` | per flight: `case`, `history`, `form` (the history's angles: "aerodynamic", "total" or "body"), `points`, `angles`, `positions`, `residual_rms_deg`, `position_rms`, `sigma` (`angles_deg`, `position`: the noise that weighs each channel, and `angles_from`, `position_from`: "fit file" or "residuals"; null for a channel the history lacks), `initial` (per fitted initial value: `name`, `path`, `value`, `se`, `start`), `linear_fit` (`residual_rms_deg`, or `error` when it failed; the other null) |
//! | `correlation` | `unknowns` (names) and `matrix` (null where undefined) |
//! | `warnings` | flights left out of the start (with their history files), a restart from the cases' values, unknowns the flights do not determine, pairs they do not separate, failed linear fits |
//!
//! # CSV (identify.csv)
//!
//! `flight,t_s,alpha_deg,beta_deg,xi_alpha_deg,xi_beta_deg,theta_deg,psi_deg,x,y,z,`
//! `alpha_6dof_deg,beta_6dof_deg,xi_alpha_6dof_deg,xi_beta_6dof_deg,theta_6dof_deg,psi_6dof_deg,x_6dof,y_6dof,z_6dof,`
//! `alpha_linear_deg,beta_linear_deg`: one row per station of every
//! flight; the measured values in the columns of the history's form and
//! the positions (empty where not measured, and in the other forms'
//! columns), the identified 6-DOF in every form, and the flight's linear
//! fit, xi = beta + i alpha against the flight path (empty where that fit
//! failed).

use crate::report::cells::{cell, opt_cell, text};
use crate::text::Shown;
use case::history::{AngleForm, RangeRecord};
use flight::Num;
use num_complex::Complex64;
use serde::Serialize;
use std::fmt::Write as _;
use std::io::Write;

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

/// The noise that weighs a flight's channels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) struct SigmaReport {
    /// The angles' (deg; null without angles).
    pub(crate) angles_deg: Option<f64>,
    /// "fit file" or "residuals".
    pub(crate) angles_from: Option<&'static str>,
    /// The positions' (the case's length unit; null without positions).
    pub(crate) position: Option<f64>,
    /// "fit file" or "residuals".
    pub(crate) position_from: Option<&'static str>,
}

/// A flight's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlightReport {
    /// The case file, as the fit file names it.
    pub(crate) case: String,
    /// The history, as the fit file names it.
    pub(crate) history: String,
    /// The history's angles.
    pub(crate) form: &'static str,
    /// Stations.
    pub(crate) points: usize,
    /// Measured angles.
    pub angles: usize,
    /// Measured position components.
    pub positions: usize,
    /// Its angles' residual rms at the solution (deg).
    pub(crate) residual_rms_deg: Option<f64>,
    /// Its positions' residual rms at the solution.
    pub(crate) position_rms: Option<f64>,
    /// The noise of its channels.
    pub(crate) sigma: SigmaReport,
    /// Its fitted initial state.
    pub(crate) initial: Vec<InitialReport>,
    pub(crate) linear_fit: LinearSummary,
    /// Its figure's curves (not serialized).
    #[serde(skip)]
    pub(crate) curves: Curves,
}

impl FlightReport {
    /// The name of its history's angles ("aerodynamic", "total", "body").
    pub fn form_name(&self) -> &'static str {
        self.form
    }
}

/// A flight's stations and the two models at them, for identify.csv and
/// the figure. A pair of angles in the history's form is one complex
/// number, second + i first (beta + i alpha, xi_6, psi + i theta; rad).
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Curves {
    /// The stations.
    pub(crate) data: Vec<RangeRecord>,
    /// The identified 6-DOF at each station.
    pub(crate) sixdof_at_data: Vec<sixdof::Sample>,
    /// The linear fit's xi = beta + i alpha (against the path) at each
    /// station, when it exists.
    pub(crate) linear_at_data: Option<Vec<Complex64>>,
    /// The linear fit in the history's form at each station.
    pub(crate) linear_in_form_at_data: Option<Vec<Complex64>>,
    /// The identified 6-DOF in the history's form, densely.
    pub(crate) sixdof: Vec<(f64, Complex64)>,
    /// The linear fit in the history's form, densely.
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
    /// Measured angles.
    pub observed_angles: usize,
    /// Measured position components.
    pub observed_positions: usize,
    /// Unknowns (n).
    pub unknowns: usize,
    /// The angles' residual rms at the solution (deg).
    pub residual_rms_deg: Option<f64>,
    /// The angles' residual rms at the start (deg).
    pub(crate) start_residual_rms_deg: Option<f64>,
    /// The positions' residual rms at the solution.
    pub position_rms: Option<f64>,
    /// The positions' residual rms at the start.
    pub(crate) start_position_rms: Option<f64>,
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
            "{}: identification from {} flight{}, {} angles{}, {} unknowns",
            Shown(&self.name),
            self.flights.len(),
            if self.flights.len() == 1 { "" } else { "s" },
            self.observed_angles,
            if self.observed_positions > 0 {
                format!(", {} position components", self.observed_positions)
            } else {
                String::new()
            },
            self.unknowns
        );
        let _ = writeln!(
            s,
            "  {} after {} iterations ({} rejected steps, {} 6-DOF runs)",
            Shown(&self.stop_reason),
            self.iterations,
            self.rejected_steps,
            self.sixdof_runs
        );
        let deg = |v: Option<f64>| text(v, |x| format!("{:.6} deg", Num(x)));
        let length = |v: Option<f64>| text(v, |x| format!("{:.6}", Num(x)));
        let _ = writeln!(
            s,
            "  residual rms {} (start {}){}, condition number {}",
            deg(self.residual_rms_deg),
            deg(self.start_residual_rms_deg),
            if self.observed_positions > 0 {
                format!(
                    ", positions {} (start {})",
                    length(self.position_rms),
                    length(self.start_position_rms)
                )
            } else {
                String::new()
            },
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
                Shown(&c.path).to_string(),
                Num(c.value),
                se(c.se),
                Num(c.start),
                c.start_from,
                linear.join(", "),
                if c.determined { "" } else { "  (undetermined)" }
            );
        }
        for (k, f) in self.flights.iter().enumerate() {
            let sigma = |v: Option<f64>, from: Option<&str>, unit: &str| {
                v.map_or_else(String::new, |v| {
                    format!(", sigma {:.6}{unit} ({})", Num(v), from.unwrap_or(""))
                })
            };
            let _ = writeln!(
                s,
                "  flight[{k}] {} with {} ({} angles): {} points, {} angles, rms {}{}{} (linear fit {})",
                Shown(&f.case),
                Shown(&f.history),
                f.form,
                f.points,
                f.angles,
                deg(f.residual_rms_deg),
                sigma(f.sigma.angles_deg, f.sigma.angles_from, " deg"),
                if f.positions > 0 {
                    format!(
                        "; {} position components, rms {}{}",
                        f.positions,
                        length(f.position_rms),
                        sigma(f.sigma.position, f.sigma.position_from, "")
                    )
                } else {
                    String::new()
                },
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
            let _ = writeln!(s, "  warning: {}", Shown(w));
        }
        s
    }

    /// Writes identify.csv (module docs).
    pub(crate) fn write_csv(&self, out: impl Write) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        let forms = AngleForm::ALL.map(AngleForm::columns);
        let mut header = vec!["flight".to_owned(), "t_s".to_owned()];
        header.extend(forms.iter().flatten().map(|c| (*c).to_owned()));
        header.extend(["x", "y", "z"].map(str::to_owned));
        header.extend(
            forms
                .iter()
                .flatten()
                .map(|c| c.replace("_deg", "_6dof_deg")),
        );
        header.extend(["x_6dof", "y_6dof", "z_6dof"].map(str::to_owned));
        header.extend(["alpha_linear_deg", "beta_linear_deg"].map(str::to_owned));
        w.write_record(&header)?;
        let deg = |v: Option<f64>| opt_cell(v.map(f64::to_degrees));
        for (k, f) in self.flights.iter().enumerate() {
            let c = &f.curves;
            for (i, r) in c.data.iter().enumerate() {
                let mut row = vec![k.to_string(), cell(r.t_s)];
                for form in AngleForm::ALL {
                    let held = form.name() == f.form;
                    row.extend(r.angles_rad.map(|v| deg(v.filter(|_| held))));
                }
                row.extend(r.position.map(opt_cell));
                let six = c.sixdof_at_data.get(i);
                let angles = |s: &sixdof::Sample| {
                    [
                        s.alpha_rad,
                        s.beta_rad,
                        s.xi.im,
                        s.xi.re,
                        s.pitch_rad(),
                        s.yaw_rad(),
                    ]
                };
                row.extend(six.map_or([None; 6], |s| angles(s).map(Some)).map(deg));
                row.extend(
                    six.map_or([None; 3], |s| s.position.map(Some))
                        .map(opt_cell),
                );
                let lin = c.linear_at_data.as_ref().and_then(|l| l.get(i));
                row.push(deg(lin.map(|z| z.im)));
                row.push(deg(lin.map(|z| z.re)));
                w.write_record(&row)?;
            }
        }
        w.flush()
    }
}
