//! `summary.json`: what a comparison of one case with its truth found
//! (docs/model.md §16, §20), and the short table `run` prints.
//!
//! # Keys
//!
//! `case`, `description`; for a reference, `reference` (the file),
//! `points` (compared) and `skipped` (points with one angle); `method`,
//! `theory` (as `theory --json`); for the 6-DOF, `sixdof` (`rhs_evals`,
//! `accepted_steps`, `rejected_steps`); `error` (the chosen method's
//! [`ErrorMetrics`], null where undefined), `error_by_method` (the metrics
//! of every method, or `{"error": why}` for a method that does not apply,
//! e.g. Vaughn's forms for a gyroscopically unstable body),
//! `error_extended` (the extended theory's metrics, exact method),
//! `error_budget` (`[{step, rel_max, max_abs_deg, rms_deg}]` for the steps
//! `vaughn1968`, `gravity`, `forces`, `varying`, `nonlinear`, cumulative);
//! for the 6-DOF, `mach_range_flown` (`[lowest, highest]` with a Mach
//! table or a deck, else null); `warnings`; `check` (the comparison
//! against the case's `[check]` limits, against a reference its
//! `[check.reference]` limits: `{pass, method, max_rel, max_abs_deg,
//! verdicts: [{pass, line}]}`,
//! null without them); and `fit` (the tricyclic motion fitted to
//! the truth, as `fit --json`, where the fit was run).

use super::budget::BudgetEntry;
use super::cells::{present, text};
use super::check::{self, CheckOutcome, Judged};
use super::comparison::Comparison;
use super::fit::FitOutcome;
use super::metrics::{ErrorMetrics, MethodError};
use super::theory::TheoryReport;
use super::truth::Truth;
use super::verdict::{self, TheoryVerdict};
use super::windows::{self, WindowFit};
use crate::files::Against;
use crate::text::Shown;
use serde::{Deserialize, Serialize};
use sixdof::StepStats;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use tricyclic::{Method, Roots};

/// `summary.json` of a comparison (module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    /// Case name.
    pub(crate) case: String,
    /// Case description.
    pub(crate) description: String,
    /// The reference file (a reference comparison only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) reference: Option<String>,
    /// Points compared (a reference comparison only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) points: Option<usize>,
    /// Points left out, with one angle only (a reference comparison only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) skipped: Option<usize>,
    /// The chosen method.
    pub(crate) method: Method,
    /// The chosen method's theory report.
    pub(crate) theory: TheoryReport,
    /// 6-DOF step statistics (a 6-DOF comparison only).
    #[serde(
        skip_serializing_if = "Option::is_none",
        default,
        deserialize_with = "super::foreign::step_stats"
    )]
    pub(crate) sixdof: Option<StepStats>,
    /// The chosen method's error (null where it is not defined).
    pub(crate) error: Option<ErrorMetrics>,
    /// Every method's error, keyed by method name.
    pub(crate) error_by_method: BTreeMap<Method, MethodError>,
    /// The extended theory's error (exact method; docs/model.md §17, §18).
    pub(crate) error_extended: MethodError,
    /// The error budget: each term the report left out, added in turn.
    pub(crate) error_budget: Vec<BudgetEntry>,
    /// The Mach numbers the 6-DOF flew, `[lowest, highest]`, for a case
    /// with a Mach table (null without one; a 6-DOF comparison only).
    #[serde(
        skip_serializing_if = "Option::is_none",
        default,
        deserialize_with = "present"
    )]
    pub(crate) mach_range_flown: Option<Option<[f64; 2]>>,
    /// What the reader should know, e.g. that the flight left the Mach table.
    pub warnings: Vec<String>,
    /// The comparison against the case's `[check]` limits (against a
    /// reference, its `[check.reference]` limits); null without them.
    pub(crate) check: Option<CheckOutcome>,
    /// Whether the report's theory and the extended theory hold at the
    /// agreement the report claims, and why not (`super::verdict`).
    pub(crate) verdict: TheoryVerdict,
    /// The tricyclic motion fitted to the truth, and the effective
    /// coefficients it implies beside the case's (extended model;
    /// docs/model.md §19); absent where the fit was not run (`check`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) fit: Option<FitOutcome>,
    /// The amplitude plane and the stability at the amplitude flown
    /// (docs/model.md §23; `report::amplitude`); null where the theory has
    /// none (the reason is in `warnings`).
    #[serde(default)]
    pub(crate) amplitude_plane: Option<super::amplitude::AmplitudeReport>,
    /// The 6-DOF's total angle averaged over the last tenth of the run
    /// (deg): where a limit cycle holds it, its yaw (a 6-DOF comparison
    /// only).
    #[serde(default)]
    pub(crate) settled_yaw_6dof_deg: Option<f64>,
    /// The 6-DOF's modes along the flight by windowed fits
    /// (`super::windows`; a 6-DOF comparison with the fit only).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub(crate) mode_windows_6dof: Vec<WindowFit>,
}

/// The mean total angle over the last tenth of `xi` (deg).
fn settled_yaw_deg(xi: &[num_complex::Complex64]) -> f64 {
    let n = xi.len();
    let tail = &xi[n - (n / 10).max(1).min(n)..];
    if tail.is_empty() {
        return 0.0;
    }
    tail.iter().map(|z| z.norm()).sum::<f64>().to_degrees() / tail.len() as f64
}

impl CaseSummary {
    /// The summary of `cmp` with the fit of its truth ([`Comparison::fit`]):
    /// what `run` writes and a sweep's point reports.
    pub fn with_fit(cmp: &Comparison<'_>) -> Self {
        let fitted = cmp.fitted();
        let mut s = Self::new(cmp);
        if let Some((windows, failures)) = cmp.mode_windows(fitted.as_ref().ok()) {
            s.warnings.extend(failures);
            s.frequency_errors(cmp, &windows);
            s.mode_windows_6dof = windows;
        }
        s.fit = Some(Comparison::outcome(fitted));
        s
    }

    /// Each method's and the extended theory's frequency errors against the
    /// 6-DOF's `windows` (`super::windows`).
    fn frequency_errors(&mut self, cmp: &Comparison<'_>, windows: &[WindowFit]) {
        let (methods, extended) = cmp.window_roots(windows);
        let set = |m: &mut ErrorMetrics, roots: &[Roots]| {
            [m.omega1_rel_error, m.omega2_rel_error] = windows::frequency_errors(windows, roots);
        };
        for (method, e) in self.error_by_method.iter_mut() {
            if let MethodError::Metrics(m) = e
                && let Some(roots) = methods.get(method)
            {
                set(m, roots);
            }
        }
        self.error = self.error_by_method[&self.method].metrics().copied();
        if let MethodError::Metrics(m) = &mut self.error_extended
            && let Some(roots) = &extended
        {
            set(m, roots);
        }
    }

    /// The summary of `cmp` without the fit of its truth, which is not run:
    /// what `check` judges.
    pub fn new(cmp: &Comparison<'_>) -> Self {
        let case = cmp.case.case();
        let error_by_method = cmp.error_by_method();
        let error = error_by_method[&cmp.method].metrics().copied();
        let entries = cmp.budget_entries();
        // The extended theory is the budget's last step.
        let error_extended = match entries.last() {
            Some((_, Some(m))) => MethodError::Metrics(*m),
            Some((entry, None)) => MethodError::NotApplicable {
                error: entry.error.clone().unwrap_or_default(),
            },
            None => unreachable!("the budget has every step"),
        };
        let range = cmp.mach_range_flown();
        let mut warnings = cmp.warnings(range);
        let amplitude_plane = match super::amplitude::AmplitudeReport::of(cmp.case, &cmp.grid) {
            Ok(a) => Some(a),
            Err(e) => {
                warnings.push(format!("the amplitude plane has no answer: {e}"));
                None
            }
        };
        let (truth, sixdof) = match &cmp.truth {
            Truth::Reference(r) => (Some(r), None),
            Truth::Sixdof(run) => (None, Some(run.stats)),
        };
        let reference = truth.map(|r| r.history.path.display().to_string());
        let check = check::outcome(
            case.check.as_ref(),
            &Judged {
                case: &case.name,
                method: cmp.method,
                error_by_method: &error_by_method,
                error_extended: &error_extended,
                reference: reference.as_deref(),
            },
        );
        let error_budget: Vec<BudgetEntry> = entries.into_iter().map(|(entry, _)| entry).collect();
        let verdict = TheoryVerdict::of(&verdict::Judged {
            agreement_percent: case.agreement_percent(),
            method: cmp.method,
            error: error_by_method.get(&cmp.method),
            error_extended: &error_extended,
            budget: &error_budget,
            limit_cycle_deg: amplitude_plane.as_ref().and_then(|a| a.limit_cycle_deg),
        });
        Self {
            case: case.name.clone(),
            description: case.description.clone(),
            points: truth.map(|r| r.times.len()),
            skipped: truth.map(|r| r.skipped()),
            reference,
            method: cmp.method,
            theory: TheoryReport::new(
                cmp.case,
                cmp.case.theory().coefficients(),
                cmp.solution(),
                &cmp.grid,
            ),
            sixdof,
            error,
            error_by_method,
            error_extended,
            error_budget,
            mach_range_flown: sixdof.map(|_| range),
            warnings,
            check,
            verdict,
            fit: None,
            amplitude_plane,
            settled_yaw_6dof_deg: sixdof.map(|_| settled_yaw_deg(&cmp.truth_xi)),
            mode_windows_6dof: Vec::new(),
        }
    }

    /// The motion in words: the class from the zero-amplitude roots and,
    /// where the amplitude equations follow the arms (docs/model.md §23),
    /// the trend at the amplitudes flown, at the start and at the end ("a
    /// limit cycle" where the motion ends at one).
    pub(crate) fn motion_words(&self) -> String {
        let class = self.theory.classification.to_string();
        match self.amplitude_plane.as_ref().and_then(|a| a.flown.as_ref()) {
            Some(f) => format!(
                "{class} at zero amplitude; flown: {} at the start, {} at the end",
                f.start.motion, f.end.motion
            ),
            None => class,
        }
    }

    /// The extended theory's error in words: rel_max, the total angle's
    /// error alone and each mode's frequency error, and which of amplitude
    /// and phase it is where they differ (docs/model.md §16).
    pub(crate) fn extended_error_words(&self) -> Option<String> {
        let MethodError::Metrics(e) = &self.error_extended else {
            return None;
        };
        let rel = e.rel_max?;
        let envelope = e.rel_envelope_max?;
        let (pct, signed) = (super::cells::percent, super::cells::signed_percent);
        let mut s = format!(
            "rel_max {}; the total angle alone {}; frequencies against the 6-DOF's windowed fits: nutation {}, precession {}",
            pct(Some(rel)),
            pct(Some(envelope)),
            signed(e.omega1_rel_error),
            signed(e.omega2_rel_error)
        );
        if envelope < 0.25 * rel {
            s.push_str(": right in amplitude, off in phase");
        }
        Some(s)
    }

    /// What the theory was compared with.
    pub(crate) fn against(&self) -> Against {
        match self.reference {
            Some(_) => Against::Reference,
            None => Against::Sixdof,
        }
    }

    /// The short table `run` prints for a case.
    pub fn table(&self) -> String {
        let mut s = String::new();
        // Writing to a String cannot fail.
        let _ = match (&self.reference, &self.sixdof) {
            (Some(reference), _) => writeln!(
                s,
                "{} against {} ({} points)",
                Shown(&self.case),
                Shown(reference),
                self.points.unwrap_or(0)
            ),
            (None, Some(steps)) => writeln!(
                s,
                "{}  ({}; 6-DOF {} steps, {} right-hand sides)",
                Shown(&self.case),
                self.theory.classification,
                steps.accepted_steps,
                steps.rhs_evals
            ),
            (None, None) => writeln!(s, "{}", Shown(&self.case)),
        };
        let _ = writeln!(
            s,
            "  {:<18} {:>10} {:>13} {:>11} {:>11}",
            "method", "rel_max", "max_abs_deg", "rms_deg", "t_at_max_s"
        );
        let rows = self
            .error_by_method
            .iter()
            .map(|(m, e)| (m.name(), *m == self.method, e));
        // A reference comparison lists the extended theory as a row; a
        // 6-DOF comparison gives its whole budget below.
        let extended =
            self.reference
                .is_some()
                .then_some(("extended", false, &self.error_extended));
        for (name, chosen, e) in rows.chain(extended) {
            let mark = if chosen { "*" } else { " " };
            match e {
                MethodError::Metrics(e) => {
                    let _ = writeln!(
                        s,
                        "{mark} {:<18} {:>10} {:>13} {:>11} {:>11}",
                        name,
                        text(e.rel_max, |v| format!("{:.4}%", flight::Num(100.0 * v))),
                        text(Some(e.max_abs_deg), |v| format!("{:.6}", flight::Num(v))),
                        text(Some(e.rms_deg), |v| format!("{:.6}", flight::Num(v))),
                        text(Some(e.t_at_max_s), |v| format!("{:.4}", flight::Num(v)))
                    );
                }
                MethodError::NotApplicable { error } => {
                    let _ = writeln!(s, "{mark} {name:<18} not applicable: {}", Shown(error));
                }
            }
        }
        if self.sixdof.is_some() {
            let budget: Vec<String> = self
                .error_budget
                .iter()
                .map(|b| {
                    format!(
                        "{} {}",
                        b.step.name(),
                        text(b.rel_max, |v| format!("{:.4}%", flight::Num(100.0 * v)))
                    )
                })
                .collect();
            let _ = writeln!(s, "  error budget (exact, rel_max): {}", budget.join(", "));
        }
        let _ = writeln!(
            s,
            "  at {}% of the peak angle, the report's theory {}; the extended theory {}",
            flight::Num(self.verdict.agreement_percent),
            self.verdict.words,
            self.verdict.extended_words()
        );
        for w in &self.warnings {
            let _ = writeln!(s, "  warning: {}", Shown(w));
        }
        s
    }
}
