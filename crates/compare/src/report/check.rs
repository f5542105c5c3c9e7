//! Regression checks: a compared case's error against the limits of its
//! `[check]` table ([`CheckSection`], part of the case schema).
//!
//! Each limit gives one verdict line, `PASS case method metric value <= limit`
//! or `FAIL ... >`. A check judges what is defined: where rel_max is
//! undefined (the 6-DOF stayed at xi = 0 throughout, to rounding, so there
//! is nothing to be relative to), the method's max_abs_deg is held to the
//! table's `max_abs_deg` limit, or without one to the same rounding level,
//! [`XI_ROUNDING_RAD`] (the 6-DOF did not move, so neither may the theory).
//! `max_rel_extended` limits the extended theory's rel_max (exact method)
//! the same way.

use super::metrics::{MethodError, XI_ROUNDING_RAD};
use case::{CheckSection, Limits, ReferenceLimits};
use flight::Num;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use tricyclic::Method;

/// A metric in a verdict: `{:.6e}`, or in [`Num`]'s words when not finite.
fn sci6(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.6e}")
    } else {
        Num(x).to_string()
    }
}

/// A limit in a verdict: `{:e}`, or in [`Num`]'s words when not finite.
fn sci(x: f64) -> String {
    if x.is_finite() {
        format!("{x:e}")
    } else {
        Num(x).to_string()
    }
}

/// One line of a check's outcome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct Verdict {
    /// Whether the limit holds.
    pub(crate) pass: bool,
    /// `PASS case method metric value <= limit` or `FAIL ...`.
    pub(crate) line: String,
}

/// What a check judges: a comparison's errors, by the names its verdicts
/// give them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Judged<'a> {
    /// The case's name.
    pub(crate) case: &'a str,
    /// The comparison's method.
    pub(crate) method: Method,
    /// Every method's error.
    pub(crate) error_by_method: &'a BTreeMap<Method, MethodError>,
    /// The extended theory's error.
    pub(crate) error_extended: &'a MethodError,
    /// The reference file, for a reference comparison.
    pub(crate) reference: Option<&'a str>,
}

/// Checks a comparison's summary against the limits of `check`.
pub(crate) fn verdicts(check: &CheckSection, summary: &Judged<'_>) -> Vec<Verdict> {
    let mut out = Vec::new();
    if let Some(max_rel) = check.max_rel_extended {
        let limits = Limits {
            max_rel,
            max_abs_deg: None,
        };
        judge(
            summary.case,
            "extended",
            Some(summary.error_extended),
            &limits,
            &mut out,
        );
    }
    for (method, limits) in check.all_limits(summary.method) {
        let label = method.to_string();
        let result = summary.error_by_method.get(&method);
        judge(summary.case, &label, result, &limits, &mut out);
    }
    out
}

/// The verdicts of one method's (or the extended theory's) error `result`
/// against `limits`.
fn judge(
    name: &str,
    label: &str,
    result: Option<&MethodError>,
    limits: &Limits,
    out: &mut Vec<Verdict>,
) {
    match result {
        Some(MethodError::Metrics(m)) => {
            let mut one = |metric: &str, value: f64, limit: f64, note: &str| {
                let pass = value <= limit;
                let word = if pass { "PASS" } else { "FAIL" };
                let op = if pass { "<=" } else { ">" };
                out.push(Verdict {
                    pass,
                    line: format!(
                        "{word} {name} {label} {metric} {} {op} {}{note}",
                        sci6(value),
                        sci(limit)
                    ),
                });
            };
            match m.rel_max {
                Some(rel) => {
                    one("rel_max", rel, limits.max_rel, "");
                    if let Some(limit) = limits.max_abs_deg {
                        one("max_abs_deg", m.max_abs_deg, limit, "");
                    }
                }
                None => one(
                    "max_abs_deg",
                    m.max_abs_deg,
                    limits.max_abs_deg.unwrap_or(XI_ROUNDING_RAD.to_degrees()),
                    " (rel_max undefined: the 6-DOF stayed at xi = 0)",
                ),
            }
        }
        Some(MethodError::NotApplicable { error }) => out.push(Verdict {
            pass: false,
            line: format!("FAIL {name} {label} has no solution: {error}"),
        }),
        None => out.push(Verdict {
            pass: false,
            line: format!("FAIL {name} {label} was not run"),
        }),
    }
}

/// Checks a reference comparison against `[check.reference]`: each given
/// limit on the method's error against the history (a rel_max that is
/// undefined fails its limit).
pub(crate) fn reference_verdicts(limits: &ReferenceLimits, summary: &Judged<'_>) -> Vec<Verdict> {
    let name = summary.case;
    let label = format!(
        "{} against {}",
        summary.method,
        summary.reference.unwrap_or_default()
    );
    let m = match summary.error_by_method.get(&summary.method) {
        Some(MethodError::Metrics(m)) => m,
        Some(MethodError::NotApplicable { error }) => {
            return vec![Verdict {
                pass: false,
                line: format!("FAIL {name} {label}: no error to check: {error}"),
            }];
        }
        None => {
            return vec![Verdict {
                pass: false,
                line: format!("FAIL {name} {label}: the method was not run"),
            }];
        }
    };
    let mut out = Vec::new();
    let mut one = |metric: &str, value: Option<f64>, limit: f64| {
        let pass = value.is_some_and(|v| v <= limit);
        let word = if pass { "PASS" } else { "FAIL" };
        let op = if pass { "<=" } else { ">" };
        let shown = value.map_or_else(|| "undefined".to_owned(), sci6);
        out.push(Verdict {
            pass,
            line: format!("{word} {name} {label} {metric} {shown} {op} {}", sci(limit)),
        });
    };
    if let Some(limit) = limits.max_abs_deg {
        one("max_abs_deg", Some(m.max_abs_deg), limit);
    }
    if let Some(limit) = limits.max_rel {
        one("rel_max", m.rel_max, limit);
    }
    out
}

/// A comparison against its case's limits, as `summary.json` records it
/// (key `check`, null for a case without a `[check]` table, or, against a
/// reference history, without `[check.reference]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct CheckOutcome {
    /// Whether every limit holds.
    pub(crate) pass: bool,
    /// The method the limits below hold (against a reference, the one
    /// `[check.reference]` names, or the comparison's).
    pub(crate) method: Method,
    /// Its rel_max limit (null where only max_abs_deg is limited).
    pub(crate) max_rel: Option<f64>,
    /// Its max_abs_deg limit (null where there is none).
    pub(crate) max_abs_deg: Option<f64>,
    /// One verdict per limit, as `check` prints them.
    pub(crate) verdicts: Vec<Verdict>,
}

/// The check of `judged` against `check` (the 6-DOF's limits, or with a
/// reference its `[check.reference]` limits); `None` without such limits.
pub(crate) fn outcome(check: Option<&CheckSection>, judged: &Judged<'_>) -> Option<CheckOutcome> {
    let check = check?;
    let (method, max_rel, max_abs_deg, verdicts) = if judged.reference.is_some() {
        let limits = check.reference.as_ref()?;
        // As `check --reference` judges: the method the limits name.
        let method = limits.method.unwrap_or(judged.method);
        let judged = Judged { method, ..*judged };
        let v = reference_verdicts(limits, &judged);
        (method, limits.max_rel, limits.max_abs_deg, v)
    } else {
        let v = verdicts(check, judged);
        (judged.method, Some(check.max_rel), check.max_abs_deg, v)
    };
    Some(CheckOutcome {
        pass: verdicts.iter().all(|v| v.pass),
        method,
        max_rel,
        max_abs_deg,
        verdicts,
    })
}
