//! `NAME/index.html`: one case's own page, reached from its row of the
//! folder's index.
//!
//! It opens with what a reader came for, in words and before any
//! scrolling on a phone: whether the report's theory holds against the
//! truth at the agreement the report claims (and, where not, which
//! idealisation is responsible and from which step of the budget on the
//! theory holds), whether the extended theory holds, and the regression
//! check's verdict, kept apart. Then the error budget as bars that carry
//! their values as text, with the agreement marked; the motion and its
//! amplitude plane; the stability factors, roots and arms (report eqs.
//! (78)-(89)); every method's error; the check's lines; the warnings; the
//! coefficients fitted to the truth; the figures; the data files.

use super::folder::Shown;
use super::{Regression, contents, figure, href, number, page, percent, theory_badge};
use crate::files::FolderFile;
use crate::report::budget::BudgetEntry;
use crate::report::cells::signed_percent;
use crate::report::fit::FitOutcome;
use crate::report::metrics::MethodError;
use crate::report::summary::CaseSummary;
use crate::report::verdict::{TheoryVerdict, idealisation};
use maud::{Markup, html};
use tricyclic::Method;
use tricyclic::budget::Step;

/// The page of `shown`, a case of the folder one level up.
pub(crate) fn render(shown: &Shown<'_>) -> String {
    let name = &shown.name;
    let body = html! {
        p { a href={ "../" (FolderFile::Page.name()) } { "← every case" } }
        @match &shown.summary {
            Err(why) => {
                div data-case=(name) {
                    p data-verdict="theory" { "The theory's verdict is unknown: " (why) }
                    p data-verdict="regression" { "Regression: " (Regression::NotCompared.badge()) }
                }
            }
            Ok(s) => {
                (verdicts(name, s, shown.regression()))
                (contents(&[
                    ("budget", "error budget"),
                    ("motion", "motion"),
                    ("roots", "roots and arms"),
                    ("errors", "every method"),
                    ("check", "regression check"),
                    ("warnings", "warnings"),
                ].into_iter()
                    .chain(s.fit.is_some().then_some(("fit", "fitted coefficients")))
                    .chain((!shown.figures.is_empty()).then_some(("figures", "figures")))
                    .chain([("data", "data")])
                    .collect::<Vec<_>>()))
                @if !s.description.is_empty() { p { (s.description) } }
                (body(s))
            }
        }
        @if !shown.figures.is_empty() {
            h2 #figures { "Figures" }
            div.figures {
                @for f in &shown.figures {
                    @let what = shown.caption(f);
                    (figure(&href(&[f]), &format!("{name}: {what}"), what))
                }
            }
        }
        h2 #data { "Data" }
        p {
            @if shown.files.is_empty() { "none" }
            @for (i, f) in shown.files.iter().enumerate() {
                @if i > 0 { ", " }
                a href=(href(&[f])) { (f) }
            }
        }
    };
    page(name, body)
}

/// The two verdicts, apart, with the report's error.
fn verdicts(name: &str, s: &CaseSummary, regression: Regression) -> Markup {
    let v = &s.verdict;
    let truth = if s.reference.is_some() {
        "the reference history"
    } else {
        "the 6-DOF"
    };
    html! {
        div.verdicts data-case=(name) {
            p data-verdict="theory" {
                strong { "The report's theory" } " (" (s.method) " method, against " (truth) ", at "
                (flight::Num(v.agreement_percent)) " % of the peak angle): "
                // The badge says "holds" or "does not hold": the words after it.
                (theory_badge(v.holds)) " " (v.words.strip_prefix("does not hold ").or_else(|| v.words.strip_prefix("holds ")).unwrap_or(&v.words)) "."
            }
            p {
                strong { "The extended theory" } " (every term of the budget): "
                (theory_badge(v.extended_holds)) " (" (percent(v.extended_rel_max)) ")."
            }
            p data-verdict="regression" {
                strong { "Regression" } " (the case against its own [check] limits): "
                (regression.badge())
                @if let Some(c) = &s.check {
                    " " (c.verdicts.iter().filter(|l| l.pass).count()) " of " (c.verdicts.len()) " limits hold."
                }
            }
        }
    }
}

/// The budget's step as a row heads it.
pub(crate) fn step_words(step: Step) -> String {
    match step {
        Step::Vaughn1968 => "the report's theory".to_owned(),
        Step::Nonlinear => "+ the nonlinear coefficients (the extended theory)".to_owned(),
        other => format!("+ {}", idealisation(other).0),
    }
}

/// Where `rel_max` lies on the bars' logarithmic scale, 0.001 % to 100 %
/// of the peak angle, in percent of the track.
fn bar_position(rel_max: Option<f64>) -> f64 {
    rel_max
        .filter(|r| r.is_finite() && *r > 0.0)
        .map_or(0.0, |r| (100.0 * (r.log10() + 5.0) / 5.0).clamp(0.0, 100.0))
}

/// The budget as bars: one row per step, its value and verdict in words,
/// its bar on a logarithmic scale with the agreement marked.
fn budget(b: &[BudgetEntry], v: &TheoryVerdict) -> Markup {
    let agreement = v.agreement_percent / 100.0;
    let mark = format!("left:{:.1}%", bar_position(Some(agreement)));
    html! {
        p.muted {
            "rel_max of the theory as each term the report leaves out is added in turn (exact roots); "
            "the bars are on a logarithmic scale from 0.001 % to 100 % of the peak angle, "
            "the line marks the agreement, " (flight::Num(v.agreement_percent)) " %."
        }
        table.budget {
            thead { tr { th { "step" } th.num { "rel_max" } th { "verdict" } th.bar-cell { "on a log scale" } } }
            tbody {
                @for e in b {
                    @let holds = e.rel_max.filter(|r| r.is_finite()).map(|r| r <= agreement);
                    tr {
                        td { (step_words(e.step)) }
                        td.num { (percent(e.rel_max)) }
                        td {
                            @match (holds, &e.error) {
                                (_, Some(why)) => { "no solution: " (why) }
                                (Some(true), None) => "holds",
                                (Some(false), None) => "does not hold",
                                (None, None) => "undefined",
                            }
                        }
                        td.bar-cell {
                            span.track {
                                span class=(if holds == Some(true) { "fill holds" } else { "fill fails" })
                                    style=(format!("width:{:.1}%", bar_position(e.rel_max).max(0.5))) {}
                                span.mark style=(mark) {}
                            }
                        }
                    }
                }
            }
        }
    }
}

fn body(s: &CaseSummary) -> Markup {
    let t = &s.theory;
    html! {
        h2 #budget { "Error budget" }
        @if s.error_budget.is_empty() {
            p.muted { "No budget: the truth is a reference history." }
        } @else {
            (budget(&s.error_budget, &s.verdict))
        }
        h2 #motion { "Motion" }
        dl.facts {
            dt { "motion" } dd { (s.motion_words()) }
            @if let Some(a) = &s.amplitude_plane {
                dt { "amplitude plane" } dd { (a.launch.verdict) }
                @if let Some(k) = a.limit_cycle_deg {
                    dt { "limit cycle" } dd { (number(Some(k), 3)) " deg" }
                }
            }
            @if let Some(words) = s.extended_error_words() {
                dt { "extended theory" } dd { (words) }
            }
            @if let Some(r) = &s.reference { dt { "truth" } dd { "the history " code { (r) } } }
            @else { dt { "truth" } dd { "the 6-DOF" } }
            @if let Some(steps) = &s.sixdof {
                dt { "6-DOF" } dd { (steps.accepted_steps) " steps (" (steps.rejected_steps) " rejected), " (steps.rhs_evals) " right-hand sides" }
            }
        }
        h2 #roots { "Stability, roots and arms" }
        dl.facts {
            dt { "method" } dd { (s.method) " (report eqs. " (t.equations) ")" }
            dt { "gyroscopic S_g" } dd { (number(t.s_g, 4)) }
            dt { "dynamic S_d" } dd { (number(t.s_d, 4)) }
            dt { "tau" } dd { (number(t.tau, 4)) }
            dt { "spin p" } dd { (number(Some(t.p_rad_s), 4)) " rad/s" }
        }
        div.tables {
            div {
                table {
                    tr { th { "mode" } th.num { "lambda (1/s)" } th.num { "omega (rad/s)" } }
                    tr { td { "nutation" } td.num { (number(Some(t.lambda1_per_s), 5)) } td.num { (number(Some(t.omega1_rad_s), 5)) } }
                    tr { td { "precession" } td.num { (number(Some(t.lambda2_per_s), 5)) } td.num { (number(Some(t.omega2_rad_s), 5)) } }
                }
            }
            div {
                table {
                    tr { th { "arm" } th.num { "size (deg)" } th.num { "phase (deg)" } }
                    // In the order of the keys of summary.json's arms.
                    @for (k, arm) in [("K0", &t.arms.K0), ("K1", &t.arms.K1), ("K2", &t.arms.K2), ("K3", &t.arms.K3)] {
                        tr { td { (k) } td.num { (number(Some(arm.magnitude_deg), 5)) } td.num { (number(Some(arm.phase_deg), 5)) } }
                    }
                }
            }
        }
        h2 #errors { "Every method's error" }
        div.scroll {
            table {
                tr { th { "method" } th.num { "rel_max" } th.num { "largest (deg)" } th.num { "rms (deg)" } th.num { "at (s)" } th.num { "total angle alone" } th.num { "nutation frequency" } th.num { "precession frequency" } }
                @for (m, e) in Method::ALL.iter().filter_map(|m| s.error_by_method.get(m).map(|e| (m.name(), e))).chain([("extended", &s.error_extended)]) {
                    tr {
                        td { (m) @if m == s.method.name() { " (the case's)" } }
                        @match e {
                            MethodError::Metrics(e) => {
                                td.num { (percent(e.rel_max)) }
                                td.num { (number(Some(e.max_abs_deg), 4)) }
                                td.num { (number(Some(e.rms_deg), 4)) }
                                td.num { (number(Some(e.t_at_max_s), 4)) }
                                td.num { (percent(e.rel_envelope_max)) }
                                td.num { (signed_percent(e.omega1_rel_error)) }
                                td.num { (signed_percent(e.omega2_rel_error)) }
                            }
                            MethodError::NotApplicable { error } => td colspan="7" { "not applicable: " (error) },
                        }
                    }
                }
            }
        }
        h2 #check { "Regression check" }
        @match &s.check {
            Some(c) => ul.verdicts {
                @for v in &c.verdicts {
                    // The badge says which: the line without its PASS or FAIL.
                    @let line = v.line.strip_prefix("PASS ").or_else(|| v.line.strip_prefix("FAIL ")).unwrap_or(&v.line);
                    li { (if v.pass { Regression::Within } else { Regression::Outside }.badge()) " " (line) }
                }
            },
            None => p.muted { "The case has no [check] table." },
        }
        h2 #warnings { "Warnings" }
        @if s.warnings.is_empty() {
            p.muted { "None." }
        } @else {
            ul { @for w in &s.warnings { li.warning { (w) } } }
        }
        @if let Some(fit) = &s.fit {
            h2 #fit { "Coefficients fitted to the truth" }
            @match fit {
                FitOutcome::Fitted(f) => {
                    div.scroll {
                        table {
                            tr { th { "coefficient" } th.num { "fitted" } th.num { "standard error" } th.num { "the case's" } }
                            @for (name, c) in f.coefficients.by_name() {
                                @if let Some(c) = c {
                                    tr { td { (name) } td.num { (number(Some(c.value), 5)) } td.num { (number(c.se, 3)) } td.num { (number(c.case, 5)) } }
                                } @else {
                                    tr { td { (name) } td colspan="3" { "not fitted" } }
                                }
                            }
                        }
                    }
                    p.muted { "Residual rms " (number(Some(f.residual_rms_deg), 3)) " deg." }
                }
                FitOutcome::Failed { error } => p { "No fit: " (error) },
            }
        }
    }
}
