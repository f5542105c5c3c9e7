//! The error budget of a comparison: each step of the extended theory
//! ([`tricyclic::budget`]: the report's theory, then gravity, the forces,
//! varying coefficients and the quasi-linear static moment, added in turn)
//! against the truth, as `summary.json` writes it (docs/model.md §17, §18,
//! §21).

use super::metrics::ErrorMetrics;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use tricyclic::budget::Step;

/// One step's xi at the compared times, or why it has none.
pub(crate) type StepHistory = Result<Vec<Complex64>, String>;

/// One step's error against the truth, as `summary.json` writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct BudgetEntry {
    #[serde(deserialize_with = "super::foreign::step")]
    pub(crate) step: Step,
    /// rel_max (null where undefined or the step has no solution).
    pub(crate) rel_max: Option<f64>,
    pub(crate) max_abs_deg: Option<f64>,
    pub(crate) rms_deg: Option<f64>,
    /// Why the step has no solution, if it has none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) error: Option<String>,
}

/// The metrics of every step against `truth` at `times`.
pub(crate) fn entries(
    budget: &[(Step, StepHistory)],
    times: &[f64],
    truth: &[Complex64],
) -> Vec<(BudgetEntry, Option<ErrorMetrics>)> {
    // A step whose term does not apply repeats the previous step's xi: its
    // metrics are the previous step's, not taken again.
    let mut previous: Option<(&StepHistory, Result<ErrorMetrics, String>)> = None;
    budget
        .iter()
        .map(|(step, r)| {
            let metrics = match &previous {
                Some((p, m)) if *p == r => m.clone(),
                _ => r
                    .as_ref()
                    .map_err(String::clone)
                    .and_then(|xi| ErrorMetrics::checked(times, xi, truth)),
            };
            previous = Some((r, metrics.clone()));
            match metrics {
                Ok(m) => (
                    BudgetEntry {
                        step: *step,
                        rel_max: m.rel_max,
                        max_abs_deg: Some(m.max_abs_deg),
                        rms_deg: Some(m.rms_deg),
                        error: None,
                    },
                    Some(m),
                ),
                Err(e) => (
                    BudgetEntry {
                        step: *step,
                        rel_max: None,
                        max_abs_deg: None,
                        rms_deg: None,
                        error: Some(e),
                    },
                    None,
                ),
            }
        })
        .collect()
}
