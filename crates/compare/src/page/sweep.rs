//! A sweep's page, and its headline on the index of a folder that holds
//! it: what was swept and where the theory holds over it.
//!
//! The page gives the sweep's name and description, the method judged,
//! its axes (each with the range of values it took), how many points ran
//! and failed, where the report's theory and the extended theory hold at
//! the agreement the report claims (the share of points, and the boundary
//! in words along the sweep's first axis of three values or more), the
//! method's rel_max over the points (least, median, largest), every figure
//! the sweep drew, the failed points with their reasons (the first
//! [`MAX_FAILED_SHOWN`]; all are in points.csv) and links to points.csv
//! and sweep.json. The headline is the first paragraphs of it.

use super::{figure, href, number, page, percent};
use maud::{Markup, html};

/// The most failed points listed on the page.
pub(crate) const MAX_FAILED_SHOWN: usize = 200;

/// The most groups of the other axes' values whose boundaries are told one
/// by one; beyond, the boundary's range over them is told.
const MAX_GROUPS_TOLD: usize = 4;

/// One axis as the page shows it.
#[derive(Debug, Clone)]
pub(crate) struct AxisShown {
    /// The dotted path.
    pub(crate) path: String,
    /// Its name and unit in words.
    pub(crate) words: String,
    /// The values it took, in words (`1 to 40, 40 values`).
    pub(crate) values: String,
}

/// One point of the sweep as the page judges it.
#[derive(Debug, Clone)]
pub(crate) struct PointShown {
    /// Its index in the sweep.
    pub(crate) index: String,
    /// Its value on each axis, as points.csv gives it, in axis order.
    pub(crate) values: Vec<String>,
    /// The sweep's method's rel_max (None where undefined or failed).
    pub(crate) rel_max: Option<f64>,
    /// The extended theory's rel_max.
    pub(crate) extended_rel_max: Option<f64>,
    /// Why it failed, if it did.
    pub(crate) failed: Option<String>,
}

/// What the sweep page shows (module docs).
#[derive(Debug, Clone)]
pub(crate) struct SweepPage {
    pub(crate) name: String,
    pub(crate) description: String,
    /// The method of the figures and of the verdicts.
    pub(crate) method: String,
    /// The agreement judged against (percent of the peak angle).
    pub(crate) agreement_percent: f64,
    pub(crate) axes: Vec<AxisShown>,
    /// Every point of points.csv.
    pub(crate) points: Vec<PointShown>,
    /// The figures in the folder, each with what it shows.
    pub(crate) figures: Vec<(String, String)>,
    /// The data files in the folder (points.csv, sweep.json).
    pub(crate) files: Vec<String>,
}

/// How many of `points` hold, of those where `rel` is defined.
fn share(points: &[PointShown], agreement: f64, rel: fn(&PointShown) -> Option<f64>) -> Markup {
    let defined: Vec<f64> = points.iter().filter_map(rel).collect();
    let holding = defined.iter().filter(|r| 100.0 * **r <= agreement).count();
    html! {
        @if defined.is_empty() {
            "nowhere defined"
        } @else {
            "holds at " (holding) " of " (defined.len()) " points ("
            (number(Some(100.0 * holding as f64 / defined.len() as f64), 3)) " %)"
        }
    }
}

impl SweepPage {
    fn failed(&self) -> usize {
        self.points.iter().filter(|p| p.failed.is_some()).count()
    }

    /// The sweep's headline: the shares of points where each theory holds
    /// and the boundary in words.
    pub(crate) fn headline(&self) -> Markup {
        let agreement = self.agreement_percent;
        html! {
            p {
                "At " (flight::Num(agreement)) " % of the peak angle, the report's theory (" (self.method) ") "
                (share(&self.points, agreement, |p| p.rel_max))
                "; the extended theory " (share(&self.points, agreement, |p| p.extended_rel_max)) "."
                @if self.failed() > 0 {
                    " " (self.failed()) " of " (self.points.len()) " points failed (their reasons are on the sweep's page)."
                }
            }
            @for line in self.boundary() {
                p { (line) }
            }
        }
    }

    /// Where along the sweep's first axis of three values or more the
    /// report's theory stops holding, in words (module docs).
    fn boundary(&self) -> Vec<String> {
        let agreement = self.agreement_percent / 100.0;
        // The number of distinct values of axis k, where every point has a
        // number on it.
        let levels = |k: usize| -> Option<usize> {
            let mut v: Vec<f64> = self
                .points
                .iter()
                .map(|p| p.values[k].parse::<f64>().ok())
                .collect::<Option<_>>()?;
            v.sort_by(f64::total_cmp);
            v.dedup();
            Some(v.len())
        };
        let Some(along) = (0..self.axes.len()).find(|&k| levels(k).is_some_and(|n| n >= 3)) else {
            return Vec::new();
        };
        // The points grouped by their values on the other axes, in order.
        let mut groups: Vec<(String, Group)> = Vec::new();
        for p in &self.points {
            let key: Vec<String> = (0..self.axes.len())
                .filter(|&k| k != along)
                .map(|k| format!("{} = {}", self.axes[k].words, p.values[k]))
                .collect();
            let key = key.join(", ");
            let x = p.values[along].parse::<f64>().unwrap_or(f64::NAN);
            let holds = p
                .failed
                .is_none()
                .then_some(p.rel_max)
                .flatten()
                .map(|r| r <= agreement);
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, g)) => g.push((x, holds)),
                None => groups.push((key, vec![(x, holds)])),
            }
        }
        for (_, g) in &mut groups {
            g.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let axis = &self.axes[along].words;
        if groups.len() <= MAX_GROUPS_TOLD {
            return groups
                .iter()
                .map(|(key, g)| {
                    let runs = runs(g);
                    if key.is_empty() {
                        format!("Along the {axis}: {runs}.")
                    } else {
                        format!("With {key}, along the {axis}: {runs}.")
                    }
                })
                .collect();
        }
        // Many groups: where each holds from the axis's start up to a last
        // value, the range of that value over the groups.
        let limits: Option<Vec<(f64, &str)>> = groups
            .iter()
            .map(|(key, g)| holds_up_to(g).map(|x| (x, key.as_str())))
            .collect();
        match limits {
            Some(l) if !l.is_empty() => {
                let lo = l
                    .iter()
                    .min_by(|a, b| a.0.total_cmp(&b.0))
                    .expect("not empty");
                let hi = l
                    .iter()
                    .max_by(|a, b| a.0.total_cmp(&b.0))
                    .expect("not empty");
                vec![format!(
                    "Along the {axis}, the report's theory holds from the first value up to a last one that \
                     runs from {} (with {}) to {} (with {}).",
                    flight::Num(lo.0),
                    lo.1,
                    flight::Num(hi.0),
                    hi.1
                )]
            }
            _ => vec![format!(
                "Along the {axis}, where the report's theory holds depends on the other axes in no simple way: the figures show it."
            )],
        }
    }
}

/// One group's points along the axis: the axis's value and whether the
/// report's theory holds there (None where undefined or failed).
type Group = Vec<(f64, Option<bool>)>;

/// The runs of one group along the axis: "holds from 1 to 12, does not
/// hold from 13 to 40".
fn runs(g: &[(f64, Option<bool>)]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut k = 0;
    while k < g.len() {
        let state = g[k].1;
        let mut j = k;
        while j + 1 < g.len() && g[j + 1].1 == state {
            j += 1;
        }
        let word = match state {
            Some(true) => "holds",
            Some(false) => "does not hold",
            None => "undefined or failed",
        };
        if j == k {
            out.push(format!("{word} at {}", flight::Num(g[k].0)));
        } else {
            out.push(format!(
                "{word} from {} to {}",
                flight::Num(g[k].0),
                flight::Num(g[j].0)
            ));
        }
        k = j + 1;
    }
    out.join(", ")
}

/// The last value of the axis up to which a group holds from its first,
/// where it holds nowhere after it; None where it does not begin holding
/// or holds again after.
fn holds_up_to(g: &[(f64, Option<bool>)]) -> Option<f64> {
    let first_not = g.iter().position(|(_, h)| *h != Some(true));
    match first_not {
        None => g.last().map(|(x, _)| *x),
        Some(0) => None,
        Some(k) => g[k..]
            .iter()
            .all(|(_, h)| *h != Some(true))
            .then(|| g[k - 1].0),
    }
}

/// The page of a sweep.
pub(crate) fn render(s: &SweepPage) -> String {
    let mut sorted: Vec<f64> = s.points.iter().filter_map(|p| p.rel_max).collect();
    sorted.sort_by(f64::total_cmp);
    let median = (!sorted.is_empty()).then(|| sorted[sorted.len() / 2]);
    let failed: Vec<&PointShown> = s.points.iter().filter(|p| p.failed.is_some()).collect();
    let body = html! {
        @if !s.description.is_empty() { p { (s.description) } }
        p.summary-line {
            (s.points.len()) " points, " (s.points.len() - failed.len()) " ran, " (failed.len()) " failed."
        }
        (s.headline())
        (super::contents(&[("axes", "axes"), ("agreement", "the error")].into_iter()
            .chain((!s.figures.is_empty()).then_some(("figures", "figures")))
            .chain([("failed", "failed points"), ("data", "data")])
            .collect::<Vec<_>>()))
        h2 #axes { "Axes" }
        div.scroll {
            table {
                tr { th { "axis" } th { "case field" } th { "values" } }
                @for a in &s.axes { tr { td { (a.words) } td { code { (a.path) } } td { (a.values) } } }
            }
        }
        h2 #agreement { "The error over the points" }
        @if sorted.is_empty() {
            p { "No point that ran has a defined rel_max for the " (s.method) " method." }
        } @else {
            p {
                "The " (s.method) " method's rel_max over the " (sorted.len()) " points where it is defined: least "
                (percent(sorted.first().copied())) ", median " (percent(median)) ", largest "
                (percent(sorted.last().copied())) "."
            }
        }
        @if !s.figures.is_empty() {
            h2 #figures { "Figures" }
            div.figures {
                @for (f, what) in &s.figures {
                    (figure(&href(&[f]), &format!("{}: {what}", s.name), what))
                }
            }
        }
        h2 #failed { "Failed points" }
        @if failed.is_empty() {
            p.muted { "None: every point ran." }
        } @else {
            @if failed.len() > MAX_FAILED_SHOWN {
                p { "The first " (MAX_FAILED_SHOWN) " of " (failed.len()) "; points.csv has them all." }
            }
            div.scroll {
                table.failed {
                    tr {
                        th.num { "index" }
                        @for a in &s.axes { th { (a.words) } }
                        th { "why" }
                    }
                    @for p in failed.iter().take(MAX_FAILED_SHOWN) {
                        tr {
                            td.num { (p.index) }
                            @for v in &p.values { td { (v) } }
                            td { (p.failed.as_deref().unwrap_or_default()) }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_say_where_the_theory_holds() {
        let g = [
            (1.0, Some(true)),
            (2.0, Some(true)),
            (3.0, Some(false)),
            (4.0, None),
        ];
        assert_eq!(
            runs(&g),
            "holds from 1 to 2, does not hold at 3, undefined or failed at 4"
        );
        assert_eq!(holds_up_to(&g), Some(2.0));
        assert_eq!(holds_up_to(&[(1.0, Some(false))]), None);
        assert_eq!(
            holds_up_to(&[(1.0, Some(true)), (2.0, Some(false)), (3.0, Some(true))]),
            None
        );
        assert_eq!(holds_up_to(&[(1.0, Some(true))]), Some(1.0));
    }
}
