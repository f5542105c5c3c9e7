//! `index.html` of a sweep's folder: what was swept and how far the theory
//! held over it.
//!
//! The page gives the sweep's name and description, the method of its
//! figures, its axes (each with the range of values it took), how many
//! points ran and failed, the method's rel_max over the points that ran
//! (least, median, largest, and how many stay within the report's 1.5 %),
//! every figure the sweep drew, the failed points with their reasons (the
//! first [`MAX_FAILED_SHOWN`]; all are in points.csv) and links to
//! points.csv and sweep.json.

use super::{figure, href, number, page, percent};
use maud::html;

/// The most failed points listed on the page.
pub(crate) const MAX_FAILED_SHOWN: usize = 200;

/// One axis as the page shows it.
#[derive(Debug, Clone)]
pub(crate) struct AxisShown {
    /// The dotted path.
    pub(crate) path: String,
    /// The values it took, in words (`1 to 40, 40 values`).
    pub(crate) values: String,
}

#[derive(Debug, Clone)]
pub(crate) struct FailedPoint {
    /// Its index in the sweep.
    pub(crate) index: String,
    /// Its value on each axis, in axis order.
    pub(crate) values: Vec<String>,
    /// Why it failed.
    pub(crate) message: String,
}

/// What the sweep page shows (module docs).
#[derive(Debug, Clone)]
pub(crate) struct SweepPage {
    pub(crate) name: String,
    pub(crate) description: String,
    /// The method of the figures and of the rel_max statistics.
    pub(crate) method: String,
    pub(crate) axes: Vec<AxisShown>,
    /// Points in the folder's points.csv.
    pub(crate) points: usize,
    /// The method's rel_max at each point that ran and where it is defined.
    pub(crate) rel_max: Vec<f64>,
    /// The failed points, at most [`MAX_FAILED_SHOWN`].
    pub(crate) failed: Vec<FailedPoint>,
    /// How many points failed.
    pub(crate) failed_total: usize,
    /// The figures in the folder, each with what it shows.
    pub(crate) figures: Vec<(String, String)>,
    /// The data files in the folder (points.csv, sweep.json).
    pub(crate) files: Vec<String>,
}

/// The report's "approximately 1.5 %".
const REPORT_AGREEMENT: f64 = 0.015;

/// The page of a sweep.
pub(crate) fn render(s: &SweepPage) -> String {
    let mut sorted = s.rel_max.clone();
    sorted.sort_by(f64::total_cmp);
    let median = (!sorted.is_empty()).then(|| sorted[sorted.len() / 2]);
    let within = sorted.iter().filter(|r| **r <= REPORT_AGREEMENT).count();
    let body = html! {
        @if !s.description.is_empty() { p { (s.description) } }
        p.summary-line {
            (s.points) " points, " (s.points - s.failed_total) " ran, " (s.failed_total) " failed."
        }
        h2 #axes { "Axes" }
        table {
            tr { th { "case field" } th { "values" } }
            @for a in &s.axes { tr { td { code { (a.path) } } td { (a.values) } } }
        }
        h2 #agreement { "How far the theory holds" }
        @if sorted.is_empty() {
            p { "No point that ran has a defined rel_max for the " (s.method) " method." }
        } @else {
            p {
                "The " (s.method) " method's rel_max over the " (sorted.len()) " points where it is defined: least "
                (percent(sorted.first().copied())) ", median " (percent(median)) ", largest "
                (percent(sorted.last().copied())) "; " (within) " of " (sorted.len())
                " (" (number(Some(100.0 * within as f64 / sorted.len() as f64), 3)) " %) within the report's 1.5 %."
            }
        }
        @if !s.figures.is_empty() {
            h2 #figures { "Figures" }
            div.figures {
                @for (f, what) in &s.figures {
                    (figure(&href(&[f]), &format!("{}, {f}: {what}", s.name), &format!("{f}: {what}")))
                }
            }
        }
        h2 #failed { "Failed points" }
        @if s.failed_total == 0 {
            p.muted { "None: every point ran." }
        } @else {
            @if s.failed_total > s.failed.len() {
                p { "The first " (s.failed.len()) " of " (s.failed_total) "; points.csv has them all." }
            }
            div.scroll {
                table.failed {
                    tr {
                        th.num { "index" }
                        @for a in &s.axes { th { (a.path) } }
                        th { "why" }
                    }
                    @for p in &s.failed {
                        tr {
                            td.num { (p.index) }
                            @for v in &p.values { td { (v) } }
                            td { (p.message) }
                        }
                    }
                }
            }
        }
        h2 #data { "Data" }
        p {
            @for (i, f) in s.files.iter().enumerate() {
                @if i > 0 { ", " }
                a href=(href(&[f])) { (f) }
            }
            @if s.files.is_empty() { "none" }
        }
    };
    page(&format!("Sweep {}", s.name), body)
}
