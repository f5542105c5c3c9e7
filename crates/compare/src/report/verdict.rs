//! Does the theory hold? The verdict a case's page and summary give
//! (docs/model.md §16, §17), kept apart from the regression check
//! ([`super::check`]): the check holds the case to the limits of its own
//! `[check]` table, so that a change of the code is noticed; the verdict
//! answers the question the report asks, whether its theory agrees with the
//! 6-DOF to about 1.5 % of the peak angle (rel_max; `[check]
//! agreement_percent` changes it).
//!
//! The verdict judges, against the agreement:
//!
//! - the report's theory, in the method the case runs (the exact roots by
//!   default): "holds (0.624%)", "does not hold (46.4%)";
//! - the extended theory, the error budget's last step;
//! - where the report's theory does not hold, the budget's step from which
//!   on every later step holds too (its idealisation is the one
//!   responsible: "the varying coefficients: 0.037% once followed"), and a
//!   step before it that took away most of the rest on its way;
//! - where the exact roots hold but the case's approximate method does not,
//!   Vaughn's approximation is responsible;
//! - where even the extended theory does not hold, its error in the total
//!   angle alone (whether the theory is right in amplitude and off in
//!   phase), and the amplitude plane's limit cycle where it has one.
//!
//! A rel_max that is undefined (the truth did not move) gives no verdict:
//! "undefined", and `holds` null in summary.json.

use super::budget::BudgetEntry;
use super::cells::percent;
use super::metrics::MethodError;
use serde::{Deserialize, Serialize};
use tricyclic::Method;
use tricyclic::budget::Step;

/// A step of the budget that takes away at least this share of the error
/// it starts from is named on the way to the step that decides.
const NAMED_STEP_REDUCTION: f64 = 1.0 / 3.0;

/// The extended theory is right in amplitude and off in phase where its
/// error in the total angle alone is below this share of its rel_max.
const PHASE_SHARE: f64 = 0.25;

/// Whether the theory holds, as `summary.json`'s `verdict` writes it
/// (module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct TheoryVerdict {
    /// The agreement judged against (rel_max, percent of the peak angle).
    pub(crate) agreement_percent: f64,
    /// The method of the report's theory judged (the case's).
    pub(crate) method: Method,
    /// Its rel_max (null where undefined).
    pub(crate) rel_max: Option<f64>,
    /// Whether the report's theory holds (null where rel_max is undefined).
    pub(crate) holds: Option<bool>,
    /// The extended theory's rel_max (null where undefined).
    pub(crate) extended_rel_max: Option<f64>,
    /// Whether the extended theory holds (null where undefined).
    pub(crate) extended_holds: Option<bool>,
    /// The budget's step from which on the theory holds, where the report's
    /// does not (null where it holds, or no step does).
    #[serde(deserialize_with = "super::foreign::optional_step")]
    pub(crate) holds_from: Option<Step>,
    /// The verdict in words: "holds (0.624%)", "does not hold (46.4%): the
    /// varying coefficients: 0.037% once followed".
    pub(crate) words: String,
}

/// What a step adds to the report's theory, and how it is said that the
/// theory has it: "the varying coefficients", "followed".
pub(crate) fn idealisation(step: Step) -> (&'static str, &'static str) {
    match step {
        Step::Vaughn1968 => ("the report's theory", "used"),
        Step::Gravity => ("gravity", "included"),
        Step::Forces => ("the aerodynamic forces", "included"),
        Step::Varying => ("the varying coefficients", "followed"),
        Step::Nonlinear => ("the nonlinear coefficients", "followed"),
    }
}

/// What the verdict is given.
pub(crate) struct Judged<'a> {
    pub(crate) agreement_percent: f64,
    pub(crate) method: Method,
    /// The case's method's error.
    pub(crate) error: Option<&'a MethodError>,
    pub(crate) error_extended: &'a MethodError,
    pub(crate) budget: &'a [BudgetEntry],
    /// The amplitude plane's limit cycle (deg), where it has one.
    pub(crate) limit_cycle_deg: Option<f64>,
}

/// `Some(holds)` where `rel` is defined.
fn holds(rel: Option<f64>, agreement: f64) -> Option<bool> {
    rel.filter(|r| r.is_finite())
        .map(|r| 100.0 * r <= agreement)
}

impl TheoryVerdict {
    /// The verdict on `j` (module docs).
    pub(crate) fn of(j: &Judged<'_>) -> Self {
        let agreement = j.agreement_percent;
        let rel_max = j.error.and_then(|e| e.metrics()).and_then(|m| m.rel_max);
        let extended = j.error_extended.metrics();
        let extended_rel_max = extended.and_then(|m| m.rel_max);
        let report_holds = holds(rel_max, agreement);
        let extended_holds = holds(extended_rel_max, agreement);
        let holds_from = (report_holds == Some(false))
            .then(|| from_step(j.budget, agreement))
            .flatten();
        let words = match report_holds {
            None => "undefined: the truth did not move".to_owned(),
            Some(true) => format!("holds ({})", percent(rel_max)),
            Some(false) => {
                let mut why = Vec::new();
                match holds_from {
                    Some(Step::Vaughn1968) => why.push(format!(
                        "Vaughn's approximation of the roots ({}): the exact roots give {}",
                        j.method,
                        percent(j.budget[0].rel_max)
                    )),
                    Some(step) => why.push(responsible(j.budget, step)),
                    None => {
                        why.push(format!(
                            "not even the extended theory holds ({} with every term)",
                            percent(extended_rel_max)
                        ));
                        if let Some(e) = extended
                            && let (Some(rel), Some(env)) = (e.rel_max, e.rel_envelope_max)
                            && env < PHASE_SHARE * rel
                        {
                            why.push(format!(
                                "it is right in amplitude (the total angle within {}) and off in phase",
                                percent(Some(env))
                            ));
                        }
                    }
                }
                if let Some(k) = j.limit_cycle_deg {
                    why.push(format!(
                        "the amplitude plane has a limit cycle at {} deg",
                        flight::Num(round3(k))
                    ));
                }
                format!("does not hold ({}): {}", percent(rel_max), why.join("; "))
            }
        };
        Self {
            agreement_percent: agreement,
            method: j.method,
            rel_max,
            holds: report_holds,
            extended_rel_max,
            extended_holds,
            holds_from,
            words,
        }
    }

    /// The extended theory's verdict in words: "holds (0.037%)".
    pub(crate) fn extended_words(&self) -> String {
        match self.extended_holds {
            None => "undefined".to_owned(),
            Some(true) => format!("holds ({})", percent(self.extended_rel_max)),
            Some(false) => format!("does not hold ({})", percent(self.extended_rel_max)),
        }
    }
}

/// `x` to three significant digits.
fn round3(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(2 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// The first step of `budget` from which on every step holds (a step
/// without a solution does not hold).
fn from_step(budget: &[BudgetEntry], agreement: f64) -> Option<Step> {
    let last_failing = budget
        .iter()
        .rposition(|b| holds(b.rel_max, agreement) != Some(true));
    match last_failing {
        None => budget.first().map(|b| b.step),
        Some(k) => budget.get(k + 1).map(|b| b.step),
    }
}

/// The words for the step `from` that makes the theory hold, and a step
/// before it that took away most of the error on its way.
fn responsible(budget: &[BudgetEntry], from: Step) -> String {
    let k = budget
        .iter()
        .position(|b| b.step == from)
        .expect("the step is the budget's");
    let (what, done) = idealisation(from);
    let mut s = format!("{what}: {} once {done}", percent(budget[k].rel_max));
    let helped: Vec<String> = budget[..k]
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0].rel_max?, w[1].rel_max?);
            (b < (1.0 - NAMED_STEP_REDUCTION) * a).then(|| {
                let (what, _) = idealisation(w[1].step);
                format!("{what} {}", percent(Some(b)))
            })
        })
        .collect();
    if !helped.is_empty() {
        s.push_str(&format!(" (on the way: {})", helped.join(", ")));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::metrics::ErrorMetrics;

    fn entry(step: Step, rel: f64) -> BudgetEntry {
        BudgetEntry {
            step,
            rel_max: Some(rel),
            max_abs_deg: None,
            rms_deg: None,
            error: None,
        }
    }

    fn metrics(rel: f64, env: f64) -> MethodError {
        MethodError::Metrics(ErrorMetrics {
            max_abs_deg: 0.0,
            rel_max: Some(rel),
            rms_deg: 0.0,
            t_at_max_s: 0.0,
            alpha_max_abs_deg: 0.0,
            beta_max_abs_deg: 0.0,
            rel_envelope_max: Some(env),
            omega1_rel_error: None,
            omega2_rel_error: None,
        })
    }

    /// The verdict at `agreement` on a case run in `method` whose budget
    /// steps have rel_max `rels`, its own `rel` (and `env`, the total
    /// angle's), the extended theory's `extended`.
    fn judge(
        agreement: f64,
        method: Method,
        (rel, env): (f64, f64),
        extended: (f64, f64),
        rels: [f64; 5],
        limit_cycle_deg: Option<f64>,
    ) -> TheoryVerdict {
        let (e, x, b) = (
            metrics(rel, env),
            metrics(extended.0, extended.1),
            budget(rels),
        );
        TheoryVerdict::of(&Judged {
            agreement_percent: agreement,
            method,
            error: Some(&e),
            error_extended: &x,
            budget: &b,
            limit_cycle_deg,
        })
    }

    fn budget(rels: [f64; 5]) -> Vec<BudgetEntry> {
        Step::ALL
            .into_iter()
            .zip(rels)
            .map(|(s, r)| entry(s, r))
            .collect()
    }

    #[test]
    fn mach_table_climb_is_the_varying_coefficients() {
        // results/summary.md: mach-table-climb's budget.
        let rels = [0.46423, 0.44563, 0.44640, 0.00037, 0.00037];
        let v = judge(
            1.5,
            Method::Exact,
            (0.46423, 0.3),
            (0.00037, 0.00009),
            rels,
            None,
        );
        assert_eq!(v.holds, Some(false));
        assert_eq!(v.extended_holds, Some(true));
        assert_eq!(v.holds_from, Some(Step::Varying));
        assert_eq!(
            v.words,
            "does not hold (46.423%): the varying coefficients: 0.037% once followed"
        );
    }

    #[test]
    fn table_one_holds_and_a_tighter_agreement_does_not() {
        let rels = [0.00624, 0.00025, 0.00025, 0.00025, 0.00025];
        let at = |a| {
            judge(
                a,
                Method::Exact,
                (0.00624, 0.001),
                (0.00025, 0.0001),
                rels,
                None,
            )
        };
        let v = at(1.5);
        assert_eq!(v.words, "holds (0.624%)");
        assert_eq!(v.holds_from, None);
        let v = at(0.5);
        assert_eq!(v.holds_from, Some(Step::Gravity));
        assert_eq!(
            v.words,
            "does not hold (0.624%): gravity: 0.025% once included"
        );
    }

    #[test]
    fn a_limit_cycle_right_in_amplitude_is_said_so() {
        let rels = [368.9, 368.9, 368.9, 368.9, 0.49];
        let v = judge(
            1.5,
            Method::Exact,
            (368.9, 300.0),
            (0.49021, 0.01034),
            rels,
            Some(4.1666),
        );
        assert_eq!(v.holds_from, None);
        assert_eq!(v.extended_holds, Some(false));
        assert_eq!(
            v.words,
            "does not hold (36890.000%): not even the extended theory holds (49.021% with every term); \
             it is right in amplitude (the total angle within 1.034%) and off in phase; \
             the amplitude plane has a limit cycle at 4.17 deg"
        );
    }

    #[test]
    fn a_step_that_takes_most_of_the_error_on_the_way_is_named() {
        // deck-rocket: the varying coefficients take 42 %, the nonlinear ones decide.
        let rels = [0.27526, 0.26581, 0.25965, 0.14958, 0.01126];
        let v = judge(
            1.5,
            Method::Exact,
            (0.27526, 0.2),
            (0.01126, 0.0101),
            rels,
            None,
        );
        assert_eq!(v.holds_from, Some(Step::Nonlinear));
        assert_eq!(
            v.words,
            "does not hold (27.526%): the nonlinear coefficients: 1.126% once followed \
             (on the way: the varying coefficients 14.958%)"
        );
    }

    #[test]
    fn an_approximate_method_is_blamed_where_the_exact_roots_hold() {
        let rels = [0.00021; 5];
        let v = judge(
            1.5,
            Method::Epicyclic,
            (0.631, 0.5),
            (0.00021, 0.0001),
            rels,
            None,
        );
        assert_eq!(v.holds_from, Some(Step::Vaughn1968));
        assert_eq!(
            v.words,
            "does not hold (63.100%): Vaughn's approximation of the roots (epicyclic): the exact roots give 0.021%"
        );
    }

    #[test]
    fn an_undefined_error_gives_no_verdict() {
        let mut v = judge(1.5, Method::Exact, (0.1, 0.1), (0.1, 0.1), [0.1; 5], None);
        assert_eq!(v.holds, Some(false));
        let none = MethodError::Metrics(ErrorMetrics {
            rel_max: None,
            rel_envelope_max: None,
            ..match metrics(0.0, 0.0) {
                MethodError::Metrics(m) => m,
                MethodError::NotApplicable { .. } => unreachable!(),
            }
        });
        v = TheoryVerdict::of(&Judged {
            agreement_percent: 1.5,
            method: Method::Exact,
            error: Some(&none),
            error_extended: &none,
            budget: &budget([0.1; 5]),
            limit_cycle_deg: None,
        });
        assert_eq!(
            (v.holds, v.extended_holds, v.holds_from),
            (None, None, None)
        );
        assert_eq!(v.words, "undefined: the truth did not move");
    }
}
