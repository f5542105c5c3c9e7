//! `index.html` of an output folder that holds cases, or more than one
//! sweep or identification: a summary, each case on its own page
//! ([`super::case`]).
//!
//! The page answers, first, whether the theory holds:
//!
//! - one line that counts the cases where the report's theory holds at the
//!   agreement the report claims, those where the extended theory does,
//!   and the regression check's verdicts, which are a different question;
//! - a table of contents;
//! - the cases' table, ordered by the report's error (largest first): for
//!   each case whether the report's theory holds (in words and colour,
//!   with its rel_max), which idealisation is responsible where it does
//!   not and from which step of the budget on it holds, whether the
//!   extended theory holds, the regression verdict in its own column, and
//!   the motion; each row leads to the case's page;
//! - the sweeps' headlines (the share of points where each theory holds
//!   and the boundary in words), each leading to its page;
//! - the identifications' coefficients with their standard errors;
//! - the characteristic-motion figures, the data files, and how to read
//!   the page.
//!
//! On a phone the table's rows are cards: the case, both verdicts and the
//! report's error come first.

use super::folder::Shown;
use super::identify::IdentifyShown;
use super::sweep::SweepPage;
use super::{Regression, contents, figure, href, page, percent, theory_badge};
use crate::files::FolderFile;
use maud::{Markup, html};
use std::cmp::Ordering;
use std::path::Path;

/// One row of the cases' table.
pub(crate) enum Row<'a> {
    /// A case with its folder.
    Case(Box<Shown<'a>>),
    /// A case file that could not be compared this time, and the first
    /// line of why.
    Failed(String, String),
}

impl Row<'_> {
    fn regression(&self) -> Regression {
        match self {
            Self::Case(s) => s.regression(),
            Self::Failed(..) => Regression::NotCompared,
        }
    }

    /// The report's error, for the table's order.
    fn rel_max(&self) -> Option<f64> {
        match self {
            Self::Case(s) => s.summary.as_ref().ok().and_then(|s| s.verdict.rel_max),
            Self::Failed(..) => None,
        }
    }

    fn holds(&self) -> (Option<bool>, Option<bool>) {
        match self {
            Self::Case(s) => s.summary.as_ref().map_or((None, None), |s| {
                (s.verdict.holds, s.verdict.extended_holds)
            }),
            Self::Failed(..) => (None, None),
        }
    }
}

/// A sweep or identification of the folder: the path of its page from the
/// index, and what it shows (or why it cannot be read).
pub(crate) struct Item<T> {
    pub(crate) page: String,
    pub(crate) shown: Result<T, String>,
}

/// What the index shows (module docs).
pub(crate) struct Folder<'a> {
    pub(crate) cases: Vec<Row<'a>>,
    pub(crate) sweeps: Vec<Item<SweepPage>>,
    pub(crate) identifications: Vec<Item<IdentifyShown>>,
    /// The characteristic-motion figures (in `patterns/`).
    pub(crate) patterns: Vec<String>,
    /// summary.csv and summary.md, where the folder has them.
    pub(crate) files: Vec<String>,
    /// The cross-checks' tables in `peers/` ([`peers_in`]).
    pub(crate) peers: Vec<String>,
}

/// The folder's page, titled `title`.
pub(crate) fn render(title: &str, mut f: Folder<'_>) -> String {
    // Largest error first, undefined and failed last, then by name.
    f.cases.sort_by(|a, b| match (a.rel_max(), b.rel_max()) {
        (Some(x), Some(y)) => y.total_cmp(&x),
        (Some(_), None) => Ordering::Less,
        (None, Some(_)) => Ordering::Greater,
        (None, None) => Ordering::Equal,
    });
    let mut toc = Vec::new();
    if !f.cases.is_empty() {
        toc.push(("cases", "cases"));
    }
    if !f.sweeps.is_empty() {
        toc.push(("sweeps", "sweeps"));
    }
    if !f.identifications.is_empty() {
        toc.push(("identifications", "identifications"));
    }
    if !f.patterns.is_empty() {
        toc.push(("patterns", "characteristic motions"));
    }
    toc.push(("data", "data"));
    toc.push(("reading", "how to read this page"));
    let body = html! {
        @if !f.cases.is_empty() { (headline(&f.cases)) }
        (contents(&toc))
        @if !f.cases.is_empty() {
            h2 #cases { "Cases" }
            p.muted { "Ordered by the report's error, largest first. Each case's page has its budget, motion, roots, figures and data." }
            (cases_table(&f.cases))
        }
        @if !f.sweeps.is_empty() {
            h2 #sweeps { "Sweeps" }
            (items(&f.sweeps, |p| (&p.name, &p.description, p.headline())))
        }
        @if !f.identifications.is_empty() {
            h2 #identifications { "Identifications" }
            (items(&f.identifications, |p| (&p.name, &p.description, p.headline())))
        }
        @if !f.patterns.is_empty() {
            h2 #patterns { "Characteristic motions" }
            div.figures {
                @for p in &f.patterns {
                    (figure(
                        &href(&[FolderFile::Patterns.name(), p]),
                        &format!("{p}: a characteristic motion pattern of the tricyclic theory"),
                        p,
                    ))
                }
            }
        }
        h2 #data { "Data" }
        p {
            @if f.files.is_empty() { "No folder-wide file." }
            @else {
                "Every case's numbers in one file: "
                @for (i, file) in f.files.iter().enumerate() {
                    @if i > 0 { ", " }
                    a href=(href(&[file])) { (file) }
                }
                "."
            }
        }
        @if !f.peers.is_empty() {
            p {
                "The 6-DOF against another 6-DOF flying the same flights, difference by difference: "
                @for (i, file) in f.peers.iter().enumerate() {
                    @if i > 0 { ", " }
                    a href=(href(&[FolderFile::Peers.name(), file])) { (file) }
                }
                "."
            }
        }
        (reading())
    };
    page(title, body)
}

/// Each of `items` under its name, a link to its page: its description
/// and headline, as `shown` gives them, or why it cannot be read.
fn items<T>(items: &[Item<T>], shown: impl Fn(&T) -> (&str, &str, Markup)) -> Markup {
    html! {
        @for item in items {
            @match &item.shown {
                Ok(p) => {
                    @let (name, description, headline) = shown(p);
                    h3 { a href=(item.page) { (name) } }
                    @if !description.is_empty() { p { (description) } }
                    (headline)
                }
                Err(why) => { h3 { a href=(item.page) { (item.page) } } p { "Cannot be read: " (why) } }
            }
        }
    }
}

/// The headline: how many cases each theory holds for, and the regression.
fn headline(rows: &[Row<'_>]) -> Markup {
    let n = rows.len();
    let report = rows.iter().filter(|r| r.holds().0 == Some(true)).count();
    let extended = rows.iter().filter(|r| r.holds().1 == Some(true)).count();
    let agreements: Vec<f64> = rows
        .iter()
        .filter_map(|r| match r {
            Row::Case(s) => s.summary.as_ref().ok().map(|s| s.verdict.agreement_percent),
            Row::Failed(..) => None,
        })
        .collect();
    let at = match agreements.first() {
        Some(a) if agreements.iter().all(|b| b == a) => {
            format!("at {} % of the peak angle", flight::Num(*a))
        }
        _ => "at each case's agreement".to_owned(),
    };
    let count = |v: Regression| rows.iter().filter(|r| r.regression() == v).count();
    let regression: Vec<String> = [
        Regression::Within,
        Regression::Outside,
        Regression::NoLimits,
        Regression::NotCompared,
    ]
    .into_iter()
    .filter(|v| count(*v) > 0)
    .map(|v| format!("{} {}", count(v), v.word()))
    .collect();
    html! {
        p.summary-line {
            "The report's theory holds for " strong { (report) " of " (n) } " cases " (at)
            "; the extended theory for " strong { (extended) " of " (n) } "; regression: "
            (regression.join(", ")) "."
        }
    }
}

fn cases_table(rows: &[Row<'_>]) -> Markup {
    html! {
        div.scroll {
            table.cases {
                thead {
                    tr {
                        th { "case" }
                        th { "the report's theory" }
                        th { "where not: why, and from which step it holds" }
                        th { "the extended theory" }
                        th { "regression" }
                        th { "motion" }
                    }
                }
                tbody {
                    @for row in rows { (table_row(row)) }
                }
            }
        }
    }
}

fn table_row(row: &Row<'_>) -> Markup {
    let (name, shown) = match row {
        Row::Failed(file, why) => {
            return html! {
                tr data-case=(file) {
                    td data-label="case" { (file) }
                    td data-label="the report's theory" data-verdict="theory" { "not compared: " (why) }
                    td.wide {}
                    td.wide {}
                    td data-label="regression" data-verdict="regression" { (Regression::NotCompared.badge()) }
                    td.wide {}
                }
            };
        }
        Row::Case(shown) => (&shown.name, shown),
    };
    let link = href(&[name, FolderFile::Page.name()]);
    match &shown.summary {
        Err(why) => html! {
            tr data-case=(name) {
                td data-label="case" { a href=(link) { (name) } }
                td data-label="the report's theory" data-verdict="theory" { "unknown: " (why) }
                td.wide {}
                td.wide {}
                td data-label="regression" data-verdict="regression" { (shown.regression().badge()) }
                td.wide {}
            }
        },
        Ok(s) => {
            let v = &s.verdict;
            // The words after the verdict's own "does not hold (x%): ".
            let why = v.words.split_once("): ").map(|(_, w)| w);
            html! {
                tr data-case=(name) class=(if v.holds == Some(false) { "fails" } else { "" }) {
                    td data-label="case" { a href=(link) { (name) } }
                    td data-label="the report's theory" data-verdict="theory" {
                        (theory_badge(v.holds)) " " (percent(v.rel_max))
                    }
                    td data-label="why" { (why.unwrap_or("-")) }
                    td data-label="the extended theory" {
                        (theory_badge(v.extended_holds)) " " (percent(v.extended_rel_max))
                    }
                    td data-label="regression" data-verdict="regression" { (shown.regression().badge()) }
                    td.wide data-label="motion" { (s.theory.classification.to_string()) }
                }
            }
        }
    }
}

/// How to read the page.
fn reading() -> Markup {
    html! {
        h2 #reading { "How to read this page" }
        p {
            "rel_max is the largest distance between the theory's and the truth's angles (the 6-DOF's, "
            "or a reference history's), relative to the largest angle the truth reached. The report "
            "finds its theory within about 1.5 % of its 6-DOF; a case's [check] agreement_percent "
            "changes the agreement judged. The theory holds where rel_max is within it."
        }
        p {
            "The error budget adds, in turn, each term the report's theory leaves out: gravity, the "
            "aerodynamic forces, the varying coefficients and the nonlinear coefficients; with all of "
            "them it is the extended theory. Where the report's theory does not hold, the table names "
            "the step from which on the theory holds: its idealisation is the one responsible."
        }
        p {
            "Regression is another question: whether the case stays within the limits of its own "
            "[check] table, so that a change of the code that moves the numbers is noticed. A case "
            "whose theory does not hold can be within its limits, and is, when nothing moved."
        }
    }
}

/// The characteristic-motion figures in `dir/patterns/`.
/// The Markdown tables of the folder's `peers/` (what the cross-checks of
/// `tools/peers/` wrote), by name.
pub(crate) fn peers_in(dir: &Path) -> Vec<String> {
    super::files_in(&dir.join(FolderFile::Peers.name()))
        .into_iter()
        .filter(|f| f.ends_with(".md"))
        .collect()
}

pub(crate) fn patterns_in(dir: &Path) -> Vec<String> {
    super::files_in(&dir.join(FolderFile::Patterns.name()))
        .into_iter()
        .filter(|f| f.ends_with(".svg"))
        .collect()
}
