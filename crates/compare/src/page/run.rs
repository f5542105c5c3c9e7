//! `index.html` of a `run` or `run-all` folder.
//!
//! The page is a view of the folder: every case of it, each from its
//! summary, and the files beside it, so that a `run` that adds one case to
//! a folder gives the same page as a `run-all` of the same cases. A case
//! this run compared is shown from the summary it computed (in memory); a
//! case of an earlier run from its `summary.json`, read back
//! ([`super::folder`]). It has:
//!
//! - one line saying how many cases pass, fail, have no `[check]` or could
//!   not be compared;
//! - the cases' table, one row per case in the run's order: the check's
//!   verdict (in words and colour), the motion, S_g and S_d, the rel_max of
//!   each method and of the extended theory, the error budget as bars (on a
//!   logarithmic scale from 0.001 % to 100 %, the same in every row), and
//!   the `[check]` limit of the run's method;
//! - a section per case: its description, stability factors, roots and
//!   arms (report eqs. (78)-(89)), every method's error, the budget, the
//!   check's verdicts, the warnings, the fitted coefficients, its figures
//!   and links to its data files;
//! - what else the folder holds: summary.csv, summary.md, the
//!   characteristic-motion figures, and the pages of sweeps and the files
//!   of identifications below it.
//!
//! A case whose `summary.json` cannot be read keeps its row, saying why.
//! The rows are the cases of summary.csv (or of the run), then the
//! comparisons against reference histories in the folder, which have no
//! row in summary.csv.

use super::folder::{Shown, reference_cases};
use super::{Verdict, figure, files_in, folders_in, href, number, page, percent};
use crate::files::{FolderFile, SweepOutput};
use crate::report::budget::BudgetEntry;
use crate::report::cells::signed_percent;
use crate::report::check::CheckOutcome;
use crate::report::fit::FitOutcome;
use crate::report::metrics::MethodError;
use crate::report::summary::CaseSummary;
use anyhow::Result;
use maud::{Markup, html};
use std::path::Path;
use tricyclic::Method;
use tricyclic::budget::Step;

/// One row of the page, in the run's order.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Entry<'a> {
    /// A case with its folder `DIR/<name>/`.
    Case(&'a str),
    /// A case file that could not be compared this time, and the first
    /// line of why.
    Failed(&'a Path, &'a str),
}

/// The budget's steps as the table heads them.
fn step_label(step: Step) -> String {
    match step {
        Step::Vaughn1968 => "report".to_owned(),
        other => format!("+{}", other.name()),
    }
}

/// A method's rel_max, where it applies and is defined.
fn rel_max(e: &MethodError) -> Option<f64> {
    e.metrics().and_then(|m| m.rel_max)
}

/// Writes `dir/index.html` for `entries`, the folder's reference
/// comparisons after them; `fresh` are the summaries this run computed.
pub(crate) fn write(
    dir: &Path,
    title: &str,
    entries: &[Entry<'_>],
    fresh: &[CaseSummary],
) -> Result<()> {
    crate::output::write_text(
        &dir.join(FolderFile::Page.name()),
        &render(dir, title, entries, fresh),
    )
}

/// The page of `dir` for `entries`, then the folder's reference
/// comparisons that are not among them (module docs): each case from
/// `fresh`, the summaries this run computed, when it is one of them, else
/// from its folder.
pub(crate) fn render(
    dir: &Path,
    title: &str,
    entries: &[Entry<'_>],
    fresh: &[CaseSummary],
) -> String {
    let mut rows: Vec<Row<'_>> = entries
        .iter()
        .map(|e| match *e {
            Entry::Case(name) => Row::Case(Box::new(Shown::of(dir, name, fresh))),
            Entry::Failed(file, why) => Row::Failed(file.display().to_string(), why.to_owned()),
        })
        .collect();
    let listed: Vec<&str> = entries
        .iter()
        .filter_map(|e| match *e {
            Entry::Case(name) => Some(name),
            Entry::Failed(..) => None,
        })
        .collect();
    rows.extend(
        reference_cases(dir, &listed, fresh)
            .into_iter()
            .map(|s| Row::Case(Box::new(s))),
    );
    let count = |v: Verdict| rows.iter().filter(|r| r.verdict() == v).count();
    let body = html! {
        p.summary-line {
            (rows.len()) " cases: "
            @for (i, v) in [Verdict::Pass, Verdict::Fail, Verdict::Unchecked, Verdict::NotCompared].into_iter().enumerate() {
                @if i > 0 { ", " }
                (count(v)) " " (v.badge())
            }
            "."
        }
        p.muted {
            "rel_max is the largest distance between the theory's and the 6-DOF's angles, "
            "relative to the largest angle the 6-DOF reached. The error budget adds, in turn, each "
            "term the report's theory leaves out: gravity, the forces, varying coefficients and "
            "the nonlinear static moment (the last is the extended theory). A check holds the case "
            "to the limits of its [check] table."
        }
        h2 #cases { "Cases" }
        (cases_table(&rows))
        (folder_section(dir))
        @for row in &rows {
            @if let Row::Case(shown) = row {
                (case_section(shown))
            }
        }
    };
    page(title, body)
}

/// A row of the cases' table.
enum Row<'a> {
    Case(Box<Shown<'a>>),
    Failed(String, String),
}

impl Row<'_> {
    fn verdict(&self) -> Verdict {
        match self {
            Self::Case(s) => s.verdict(),
            Self::Failed(..) => Verdict::NotCompared,
        }
    }
}

/// The fragment of a case's section.
fn anchor(name: &str) -> String {
    format!("case-{name}")
}

fn cases_table(rows: &[Row<'_>]) -> Markup {
    html! {
        div.scroll {
            table.cases {
                thead {
                    tr {
                        th { "case" }
                        th { "check" }
                        th { "motion" }
                        th.num { "S_g" }
                        th.num { "S_d" }
                        @for m in Method::ALL { th.num { (m) } }
                        th.num { "extended" }
                        th.num title="the extended theory's error in the total angle alone (rel_envelope_max), and in each mode's frequency against the 6-DOF's windowed fits (omega1_rel_error, omega2_rel_error)" {
                            "extended: amplitude," br; "frequency 1, 2"
                        }
                        th title="rel_max of the report's theory, then with gravity, the forces, varying coefficients and the nonlinear static moment added in turn; logarithmic, 0.001 % to 100 %" {
                            "budget" br; span.muted.small { "report → +nonlinear" }
                        }
                        th.num { "limit" }
                    }
                }
                tbody {
                    @for row in rows {
                        (table_row(row))
                    }
                }
            }
        }
    }
}

fn table_row(row: &Row<'_>) -> Markup {
    let shown = match row {
        Row::Case(shown) => shown,
        Row::Failed(file, why) => {
            return html! {
                tr {
                    td { (file) }
                    td { (Verdict::NotCompared.badge()) }
                    td colspan="11" { (why) }
                }
            };
        }
    };
    let verdict = shown.verdict();
    let class = if verdict == Verdict::Fail { "fail" } else { "" };
    match &shown.summary {
        Err(why) => html! {
            tr {
                td { (shown.name) }
                td { (verdict.badge()) }
                td colspan="11" { (why) }
            }
        },
        Ok(s) => html! {
            tr class=(class) {
                td { a href={ "#" (anchor(&shown.name)) } { (shown.name) } }
                td { (verdict.badge()) }
                td { (s.motion_words()) }
                td.num { (number(s.theory.s_g, 4)) }
                td.num { (number(s.theory.s_d, 4)) }
                @for m in Method::ALL {
                    td.num { (percent(s.error_by_method.get(&m).and_then(rel_max))) }
                }
                td.num { (percent(rel_max(&s.error_extended))) }
                td.num { (s.error_extended.amplitude_and_phase()) }
                td { (budget_bars(&s.error_budget)) }
                td.num { (limit(s.check.as_ref(), s.method)) }
            }
        },
    }
}

/// A check's limit on its method's error as the case gives it: rel_max
/// in percent (`1.5%`), else max_abs_deg (`0.07 deg`), or `-` without a
/// check (as in `summary.md`); the method is named where it is not the
/// comparison's.
fn limit(check: Option<&CheckOutcome>, method: Method) -> String {
    let Some(c) = check else {
        return "-".to_owned();
    };
    let value = match (c.max_rel, c.max_abs_deg) {
        (Some(l), _) => format!("{}%", flight::Num(100.0 * l)),
        (None, Some(d)) => format!("{} deg", flight::Num(d)),
        (None, None) => return "-".to_owned(),
    };
    if c.method == method {
        value
    } else {
        format!("{value} ({})", c.method)
    }
}

/// The height of a rel_max's bar, in percent of the track: logarithmic
/// from 0.001 % (none) to 100 % (full).
fn bar_height(rel_max: Option<f64>) -> f64 {
    rel_max
        .filter(|r| r.is_finite() && *r > 0.0)
        .map_or(0.0, |r| (100.0 * (r.log10() + 5.0) / 5.0).clamp(0.0, 100.0))
}

/// The budget as a row of small bars, one per step in the header's order,
/// each with its value as a tooltip and as text for screen readers.
fn budget_bars(budget: &[BudgetEntry]) -> Markup {
    html! {
        span.spark {
            @for b in budget {
                @let label = format!("{} {}", step_label(b.step), percent(b.rel_max));
                span.bar title=(label) style=(format!("height:{:.1}%", bar_height(b.rel_max).max(2.0))) {
                    span.sr { (label) }
                }
            }
        }
    }
}

/// summary.csv, summary.md, the pattern figures, sweeps and identifications
/// found in `dir`.
fn folder_section(dir: &Path) -> Markup {
    let files: Vec<String> = files_in(dir)
        .into_iter()
        .filter(|f| f.ends_with(".csv") || f.ends_with(".md"))
        .collect();
    let patterns: Vec<String> = files_in(&dir.join(FolderFile::Patterns.name()))
        .into_iter()
        .filter(|f| f.ends_with(".svg"))
        .collect();
    let sweeps: Vec<String> = folders_in(&dir.join("sweeps"))
        .into_iter()
        .filter(|s| {
            dir.join("sweeps")
                .join(s)
                .join(SweepOutput::Page.name())
                .is_file()
        })
        .collect();
    let identified: Vec<(String, Vec<String>)> = folders_in(&dir.join("identify"))
        .into_iter()
        .map(|n| {
            let files = files_in(&dir.join("identify").join(&n));
            (n, files)
        })
        .filter(|(_, f)| !f.is_empty())
        .collect();
    html! {
        @if !files.is_empty() {
            p {
                "Every case's numbers in one file: "
                @for (i, f) in files.iter().enumerate() {
                    @if i > 0 { ", " }
                    a href=(href(&[f])) { (f) }
                }
                "."
            }
        }
        @if !sweeps.is_empty() {
            h2 #sweeps { "Sweeps" }
            ul {
                @for s in &sweeps {
                    li { a href=(href(&["sweeps", s, SweepOutput::Page.name()])) { (s) } }
                }
            }
        }
        @if !identified.is_empty() {
            h2 #identify { "Identifications" }
            ul {
                @for (name, files) in &identified {
                    li {
                        (name) ": "
                        @for (i, f) in files.iter().enumerate() {
                            @if i > 0 { ", " }
                            a href=(href(&["identify", name, f])) { (f) }
                        }
                    }
                }
            }
        }
        @if !patterns.is_empty() {
            h2 #patterns { "Characteristic motions" }
            div.figures {
                @for f in &patterns {
                    (figure(
                        &href(&[FolderFile::Patterns.name(), f]),
                        &format!("{f}: a characteristic motion pattern of the tricyclic theory"),
                        f,
                    ))
                }
            }
        }
    }
}

fn case_section(shown: &Shown<'_>) -> Markup {
    let name = &shown.name;
    html! {
        section.case id=(anchor(name)) {
            h2 { (name) " " (shown.verdict().badge()) }
            @match &shown.summary {
                Err(why) => p { (why) },
                Ok(s) => (case_body(s)),
            }
            @if !shown.figures.is_empty() {
                h3 { "Figures" }
                div.figures {
                    @for f in &shown.figures {
                        @let what = shown.caption(f);
                        (figure(&href(&[name, f]), &format!("{name}, {f}: {what}"), &format!("{f}: {what}")))
                    }
                }
            }
            @if !shown.files.is_empty() {
                p {
                    "Data: "
                    @for (i, f) in shown.files.iter().enumerate() {
                        @if i > 0 { ", " }
                        a href=(href(&[name, f])) { (f) }
                    }
                }
            }
            p { a href="#cases" { "back to the table" } }
        }
    }
}

fn case_body(s: &CaseSummary) -> Markup {
    let t = &s.theory;
    html! {
        @if !s.description.is_empty() { p { (s.description) } }
        dl.facts {
            dt { "motion" } dd { (s.motion_words()) }
            @if let Some(a) = &s.amplitude_plane {
                @if a.flown.is_some() {
                    dt { "amplitude plane" } dd { (a.launch.verdict) }
                }
            }
            @if let Some(words) = s.extended_error_words() {
                dt { "extended theory" } dd { (words) }
            }
            dt { "method" } dd { (s.method) " (report eqs. " (t.equations) ")" }
            @if let Some(r) = &s.reference { dt { "truth" } dd { "the history " code { (r) } } }
            @else { dt { "truth" } dd { "the 6-DOF" } }
            dt { "S_g, S_d, tau" } dd { (number(t.s_g, 4)) ", " (number(t.s_d, 4)) ", " (number(t.tau, 4)) }
            dt { "spin p" } dd { (number(Some(t.p_rad_s), 4)) " rad/s" }
            @if let Some(steps) = &s.sixdof {
                dt { "6-DOF" } dd { (steps.accepted_steps) " steps (" (steps.rejected_steps) " rejected), " (steps.rhs_evals) " right-hand sides" }
            }
        }
        div.tables {
            div {
                h3 { "Roots" }
                table {
                    tr { th { "mode" } th.num { "lambda (1/s)" } th.num { "omega (rad/s)" } }
                    tr { td { "nutation" } td.num { (number(Some(t.lambda1_per_s), 5)) } td.num { (number(Some(t.omega1_rad_s), 5)) } }
                    tr { td { "precession" } td.num { (number(Some(t.lambda2_per_s), 5)) } td.num { (number(Some(t.omega2_rad_s), 5)) } }
                }
            }
            div {
                h3 { "Arms" }
                table {
                    tr { th { "arm" } th.num { "magnitude (deg)" } th.num { "phase (deg)" } }
                    // In the order of the keys of summary.json's arms.
                    @for (k, arm) in [("K0", &t.arms.K0), ("K1", &t.arms.K1), ("K2", &t.arms.K2), ("K3", &t.arms.K3)] {
                        tr { td { (k) } td.num { (number(Some(arm.magnitude_deg), 5)) } td.num { (number(Some(arm.phase_deg), 5)) } }
                    }
                }
            }
        }
        div.tables {
            div {
                h3 { "Error of each method" }
                div.scroll {
                    table {
                        tr { th { "method" } th.num { "rel_max" } th.num { "max_abs_deg" } th.num { "rms_deg" } th.num { "t_at_max_s" } th.num { "rel_envelope_max" } th.num { "omega1_rel_error" } th.num { "omega2_rel_error" } }
                        @for (m, e) in Method::ALL.iter().filter_map(|m| s.error_by_method.get(m).map(|e| (m.name(), e))).chain([("extended", &s.error_extended)]) {
                            tr {
                                td { (m) @if m == s.method.name() { " (chosen)" } }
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
            }
            @if !s.error_budget.is_empty() {
                div {
                    h3 { "Error budget" }
                    table {
                        tr { th { "step" } th.num { "rel_max" } th.num { "max_abs_deg" } th.num { "rms_deg" } }
                        @for b in &s.error_budget {
                            tr {
                                td { (step_label(b.step)) }
                                td.num { (percent(b.rel_max)) }
                                td.num { (number(b.max_abs_deg, 4)) }
                                td.num { (number(b.rms_deg, 4)) }
                            }
                        }
                    }
                }
            }
        }
        h3 { "Check" }
        @match &s.check {
            Some(c) => ul.verdicts {
                @for v in &c.verdicts {
                    // The badge says PASS or FAIL: the line without it.
                    @let line = v.line.strip_prefix("PASS ").or_else(|| v.line.strip_prefix("FAIL ")).unwrap_or(&v.line);
                    li { (if v.pass { Verdict::Pass } else { Verdict::Fail }.badge()) " " (line) }
                }
            },
            None => p.muted { "The case has no [check] table." },
        }
        h3 { "Warnings" }
        @if s.warnings.is_empty() {
            p.muted { "None." }
        } @else {
            ul { @for w in &s.warnings { li.warning { (w) } } }
        }
        @if let Some(fit) = &s.fit {
            h3 { "Coefficients fitted to the truth" }
            @match fit {
                FitOutcome::Fitted(f) => {
                    div.scroll {
                        table {
                            tr { th { "coefficient" } th.num { "fitted" } th.num { "se" } th.num { "case" } }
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
