//! `index.html` of a `run` or `run-all` folder.
//!
//! The page is a view of the folder, read back from the files the run
//! wrote: each case's `summary.json` (the keys documented in the README,
//! of which only those shown are read) and the files beside it, so that a
//! `run` that adds one case to a folder gives the same page as a `run-all`
//! of the same cases. It has:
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

use super::folder::{
    BudgetEntry, Check, FIGURES, Fit, MethodError, Shown, Summary, reference_cases,
};
use super::{Verdict, figure, files_in, folders_in, href, number, page, percent};
use anyhow::Result;
use maud::{Markup, html};
use std::path::{Path, PathBuf};

/// One row of the page, in the run's order.
#[derive(Debug, Clone)]
pub(crate) enum Entry {
    /// A case with its folder `DIR/<name>/`.
    Case(String),
    /// A case file that could not be compared this time, and the first
    /// line of why.
    Failed(PathBuf, String),
}

/// The methods in the table's order.
const METHODS: [&str; 4] = ["exact", "vaughn-full", "vaughn-simplified", "epicyclic"];

/// The budget's steps as the table heads them.
fn step_label(step: &str) -> String {
    match step {
        "vaughn1968" => "report".to_owned(),
        other => format!("+{other}"),
    }
}

/// `entries`, then the reference comparisons of `dir` that are not among
/// them ([`reference_cases`]).
pub(crate) fn with_references(dir: &Path, mut entries: Vec<Entry>) -> Vec<Entry> {
    let listed: Vec<String> = entries
        .iter()
        .filter_map(|e| match e {
            Entry::Case(name) => Some(name.clone()),
            Entry::Failed(..) => None,
        })
        .collect();
    entries.extend(
        reference_cases(dir)
            .into_iter()
            .filter(|n| !listed.contains(n))
            .map(Entry::Case),
    );
    entries
}

/// Writes `dir/index.html` for `entries`.
pub(crate) fn write(dir: &Path, title: &str, entries: &[Entry]) -> Result<()> {
    crate::output::write_text(&dir.join("index.html"), &render(dir, title, entries))
}

/// The page of `dir` for `entries` (module docs).
pub(crate) fn render(dir: &Path, title: &str, entries: &[Entry]) -> String {
    let rows: Vec<Row> = entries
        .iter()
        .map(|e| match e {
            Entry::Case(name) => Row::Case(Box::new(Shown::read(dir, name))),
            Entry::Failed(file, why) => Row::Failed(file.display().to_string(), why.clone()),
        })
        .collect();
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
enum Row {
    Case(Box<Shown>),
    Failed(String, String),
}

impl Row {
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

fn cases_table(rows: &[Row]) -> Markup {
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
                        @for m in METHODS { th.num { (m) } }
                        th.num { "extended" }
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

fn table_row(row: &Row) -> Markup {
    let shown = match row {
        Row::Case(shown) => shown,
        Row::Failed(file, why) => {
            return html! {
                tr {
                    td { (file) }
                    td { (Verdict::NotCompared.badge()) }
                    td colspan="10" { (why) }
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
                td colspan="10" { (why) }
            }
        },
        Ok(s) => html! {
            tr class=(class) {
                td { a href={ "#" (anchor(&shown.name)) } { (shown.name) } }
                td { (verdict.badge()) }
                td { (s.theory.classification.shape) ", " (s.theory.classification.trend) }
                td.num { (number(s.theory.s_g, 4)) }
                td.num { (number(s.theory.s_d, 4)) }
                @for m in METHODS {
                    td.num { (percent(s.error_by_method.get(m).and_then(MethodError::rel_max))) }
                }
                td.num { (percent(s.error_extended.rel_max())) }
                td { (budget_bars(&s.error_budget)) }
                td.num { (limit(s.check.as_ref(), &s.method)) }
            }
        },
    }
}

/// A check's limit on its method's error as the case gives it: rel_max
/// in percent (`1.5%`), else max_abs_deg (`0.07 deg`), or `-` without a
/// check (as in `summary.md`); the method is named where it is not the
/// comparison's.
fn limit(check: Option<&Check>, method: &str) -> String {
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
                @let label = format!("{} {}", step_label(&b.step), percent(b.rel_max));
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
    let patterns: Vec<String> = files_in(&dir.join("patterns"))
        .into_iter()
        .filter(|f| f.ends_with(".svg"))
        .collect();
    let sweeps: Vec<String> = folders_in(&dir.join("sweeps"))
        .into_iter()
        .filter(|s| dir.join("sweeps").join(s).join("index.html").is_file())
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
                    li { a href=(href(&["sweeps", s, "index.html"])) { (s) } }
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
                        &href(&["patterns", f]),
                        &format!("{f}: a characteristic motion pattern of the tricyclic theory"),
                        f,
                    ))
                }
            }
        }
    }
}

/// What the figure `file` of a case shows.
fn figure_caption<'a>(shown: &Shown, file: &str) -> &'a str {
    let reference = matches!(
        &shown.summary,
        Ok(Summary {
            reference: Some(_),
            ..
        })
    );
    if reference && file == "alpha_beta.svg" {
        return "alpha against beta: the theory (line) and the reference history (markers)";
    }
    FIGURES
        .iter()
        .find(|(n, _)| *n == file)
        .map_or("a figure of the case", |(_, w)| w)
}

fn case_section(shown: &Shown) -> Markup {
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
                        @let what = figure_caption(shown, f);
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

fn case_body(s: &Summary) -> Markup {
    let t = &s.theory;
    html! {
        @if !s.description.is_empty() { p { (s.description) } }
        dl.facts {
            dt { "motion" } dd { (t.classification.shape) ", " (t.classification.trend) }
            dt { "method" } dd { (s.method) " (report eqs. " (t.equations) ")" }
            @if let Some(r) = &s.reference { dt { "truth" } dd { "the history " code { (r) } } }
            @else { dt { "truth" } dd { "the 6-DOF" } }
            dt { "S_g, S_d, tau" } dd { (number(t.s_g, 4)) ", " (number(t.s_d, 4)) ", " (number(t.tau, 4)) }
            dt { "spin p" } dd { (number(t.p_rad_s, 4)) " rad/s" }
            @if let Some(steps) = &s.sixdof {
                dt { "6-DOF" } dd { (steps.accepted_steps) " steps (" (steps.rejected_steps) " rejected), " (steps.rhs_evals) " right-hand sides" }
            }
        }
        div.tables {
            div {
                h3 { "Roots" }
                table {
                    tr { th { "mode" } th.num { "lambda (1/s)" } th.num { "omega (rad/s)" } }
                    tr { td { "nutation" } td.num { (number(t.lambda1_per_s, 5)) } td.num { (number(t.omega1_rad_s, 5)) } }
                    tr { td { "precession" } td.num { (number(t.lambda2_per_s, 5)) } td.num { (number(t.omega2_rad_s, 5)) } }
                }
            }
            div {
                h3 { "Arms" }
                table {
                    tr { th { "arm" } th.num { "magnitude (deg)" } th.num { "phase (deg)" } }
                    @for (k, arm) in &t.arms {
                        tr { td { (k) } td.num { (number(arm.magnitude_deg, 5)) } td.num { (number(arm.phase_deg, 5)) } }
                    }
                }
            }
        }
        div.tables {
            div {
                h3 { "Error of each method" }
                div.scroll {
                    table {
                        tr { th { "method" } th.num { "rel_max" } th.num { "max_abs_deg" } th.num { "rms_deg" } th.num { "t_at_max_s" } }
                        @for (m, e) in METHODS.iter().filter_map(|m| s.error_by_method.get(*m).map(|e| (*m, e))).chain([("extended", &s.error_extended)]) {
                            tr {
                                td { (m) @if m == s.method { " (chosen)" } }
                                @match e {
                                    MethodError::Metrics { rel_max, max_abs_deg, rms_deg, t_at_max_s } => {
                                        td.num { (percent(*rel_max)) }
                                        td.num { (number(*max_abs_deg, 4)) }
                                        td.num { (number(*rms_deg, 4)) }
                                        td.num { (number(*t_at_max_s, 4)) }
                                    }
                                    MethodError::NotApplicable { error } => td colspan="4" { "not applicable: " (error) },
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
                                td { (step_label(&b.step)) }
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
                Fit::Fitted { coefficients, residual_rms_deg } => {
                    div.scroll {
                        table {
                            tr { th { "coefficient" } th.num { "fitted" } th.num { "se" } th.num { "case" } }
                            @for (name, c) in coefficients {
                                @if let Some(c) = c {
                                    tr { td { (name) } td.num { (number(c.value, 5)) } td.num { (number(c.se, 3)) } td.num { (number(c.case, 5)) } }
                                } @else {
                                    tr { td { (name) } td colspan="3" { "not fitted" } }
                                }
                            }
                        }
                    }
                    p.muted { "Residual rms " (number(*residual_rms_deg, 3)) " deg." }
                }
                Fit::Failed { error } => p { "No fit: " (error) },
            }
        }
    }
}
