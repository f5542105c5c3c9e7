//! Figures of a finished sweep, from its `points.csv`.
//!
//! - One numeric axis (and any number of text axes, such as the angle law):
//!   `rel_max.svg`, `max_abs_deg.svg` and `rms_deg.svg` against the axis, one
//!   line per method, or, with a text axis, one line per text value for the
//!   sweep's method, on a logarithmic scale; rel_max in percent of the peak
//!   angle, with the base case's agreement marked.
//! - Two numeric axes: `rel_max_map.svg`, a heat map of the method's rel_max
//!   (log colour scale) with the agreement's contour drawn between the cells
//!   on either side of it ([`super::heat_map`]).
//!
//! - Whenever the coefficients change along the runs:
//!   `rel_max_vs_coefficient_change.svg`, the method's rel_max against the
//!   relative change of the coefficients per nutation period (log-log, both
//!   in percent), for the points where it exceeds 1e-9 (rounding in a
//!   constant flight).
//!
//! - Where the static moment is nonlinear somewhere in the sweep (the
//!   quasi-linear step changes the extended theory, docs/model.md §21): for
//!   one numeric axis `rel_max_quasi_linear.svg`, the linear extended
//!   theory's and the quasi-linear theory's rel_max against the axis, per
//!   text value; for two, `rel_max_map_quasi_linear.svg`, the heat map of the
//!   quasi-linear theory's.
//! - One numeric axis, with the fit of every point's 6-DOF history
//!   (docs/model.md §19): `fit_coefficients.svg`, the effective Cm_alpha
//!   and Cm_q + Cm_alphadot relative to the case's (percent) against the
//!   axis, one line per coefficient and text value: how far the 6-DOF's
//!   motion is from the linear coefficients it was given.
//!
//! The axes are named in words with their units ([`super::axis_names`]);
//! an axis with `per = "omega1"` is drawn over the base case's nutation
//! frequency, with roll resonance marked at 1. A failed point is drawn
//! apart from every value: a cross on the horizontal axis in a line plot, a
//! crossed white cell in a heat map, each in the legend. A sweep whose
//! points all failed, or whose values are all equal, is still drawn.

use super::axis_names::XAxis;
use super::table::Table;
use super::{BaseFacts, Sweep};
use crate::files::SweepOutput;
use crate::output::write_figure;
use crate::plot::comparison::PERCENT_DESC;
use crate::plot::style::{
    AGREEMENT, Dash, FAILED, FAILED_LABEL, GREY, Look, method_look, series_look,
};
use crate::plot::{Curve, agreement_label, decade_range};
use crate::report::columns::method_stem;
use anyhow::{Result, anyhow};
use std::collections::BTreeMap;
use std::path::Path;
use tricyclic::Method;

mod line;
use line::{Plot, bounds, padded, spread};

/// Draws the figures of `sweep` in `dir`; writes nothing when the axes are
/// neither of the two forms above. The axes are the columns named by
/// `dir/sweep.json`'s `axes`.
pub(crate) fn draw(dir: &Path, sweep: &Sweep) -> Result<()> {
    let method = &sweep.file.method;
    let info = super::journal::read_info(dir)?;
    let file = dir.join(SweepOutput::Points.name());
    let table = Table::read(&file)?;
    let axes: Vec<usize> = info
        .axes
        .iter()
        .map(|a| {
            table.col(a).ok_or_else(|| {
                anyhow!(
                    "{}: no column `{a}`, an axis of {}",
                    file.display(),
                    dir.join(SweepOutput::Info.name()).display()
                )
            })
        })
        .collect::<Result<_>>()?;
    let numeric: Vec<usize> = axes
        .iter()
        .copied()
        .filter(|&c| table.rows.iter().all(|r| r[c].parse::<f64>().is_ok()))
        .collect();
    let text: Vec<usize> = axes
        .iter()
        .copied()
        .filter(|c| !numeric.contains(c))
        .collect();
    let view = View {
        table: &table,
        facts: sweep.facts,
        title: &info.name,
        text: &text,
    };
    let m = method_stem(*method);
    let axis_of = |col: usize| XAxis::of(&table, col, &sweep.file.axes, &sweep.facts);
    match numeric.as_slice() {
        [x] => {
            let x = axis_of(*x);
            for (figure, metric) in [
                (SweepOutput::RelMax, Metric::RelMax),
                (SweepOutput::MaxAbsDeg, Metric::MaxAbsDeg),
                (SweepOutput::RmsDeg, Metric::RmsDeg),
            ] {
                let lines = view.metric_lines(&x, m, metric)?;
                write_figure(&dir.join(figure.name()), || {
                    view.line_plot(&x, metric, &lines)
                })?;
            }
            if let Some(nl) = quasi_linear_column(&table) {
                let lines = view.quasi_linear_lines(&x, nl);
                write_figure(&dir.join(SweepOutput::RelMaxQuasiLinear.name()), || {
                    view.line_plot(&x, Metric::RelMax, &lines)
                })?;
            }
            let fitted = view.fit_lines(&x);
            if fitted
                .iter()
                .any(|l| l.points.iter().any(|q| q.1.is_some()))
            {
                write_figure(&dir.join(SweepOutput::FitCoefficients.name()), || {
                    view.line_plot(&x, Metric::FitPercent, &fitted)
                })?;
            }
        }
        [x, y] if text.is_empty() => {
            let (x, y) = (axis_of(*x), axis_of(*y));
            let col = table
                .col(&format!("{m}_rel_max"))
                .ok_or_else(|| anyhow!("no {m}_rel_max column"))?;
            let map = |col: usize, what: &str| super::heat_map::Map {
                table: &table,
                x: &x,
                y: &y,
                z: col,
                title: format!("{}: {what}", info.name),
                agreement_percent: sweep.facts.agreement_percent,
            };
            write_figure(&dir.join(SweepOutput::RelMaxMap.name()), || {
                super::heat_map::heat_map(&map(col, method.name()))
            })?;
            if let Some(col) = quasi_linear_column(&table) {
                write_figure(&dir.join(SweepOutput::RelMaxMapQuasiLinear.name()), || {
                    super::heat_map::heat_map(&map(col, "quasi-linear"))
                })?;
            }
        }
        _ => {}
    }
    if let Some(c) = table.col("coefficient_change_per_period") {
        let col = table
            .col(&format!("{m}_rel_max"))
            .ok_or_else(|| anyhow!("no {m}_rel_max column"))?;
        let pts: Vec<(f64, Option<f64>)> = table
            .rows
            .iter()
            .filter_map(|r| {
                table
                    .num(r, c)
                    .filter(|x| *x > 1e-9)
                    .map(|x| (100.0 * x, table.num(r, col).map(|v| 100.0 * v)))
            })
            .collect();
        if pts.len() >= 2 {
            write_figure(
                &dir.join(SweepOutput::RelMaxVsCoefficientChange.name()),
                || view.scatter_log(*method, &pts),
            )?;
        }
    }
    Ok(())
}

/// The measure a line plot draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Metric {
    /// rel_max, in percent of the peak angle.
    RelMax,
    /// max_abs_deg.
    MaxAbsDeg,
    /// rms_deg.
    RmsDeg,
    /// A fitted coefficient over the case's, minus 1, in percent.
    FitPercent,
}

impl Metric {
    /// The column's suffix.
    fn column(self) -> &'static str {
        match self {
            Metric::RelMax => "rel_max",
            Metric::MaxAbsDeg => "max_abs_deg",
            Metric::RmsDeg => "rms_deg",
            Metric::FitPercent => "",
        }
    }

    /// What the column's values are multiplied by to be drawn.
    fn scale(self) -> f64 {
        match self {
            Metric::RelMax | Metric::FitPercent => 100.0,
            Metric::MaxAbsDeg | Metric::RmsDeg => 1.0,
        }
    }

    /// The vertical axis's description.
    fn desc(self) -> &'static str {
        match self {
            Metric::RelMax => PERCENT_DESC,
            Metric::MaxAbsDeg => "largest angle error (deg)",
            Metric::RmsDeg => "rms angle error (deg)",
            Metric::FitPercent => "fitted coefficient, % from the case's",
        }
    }

    /// Whether it is drawn on a logarithmic scale (the errors; the fitted
    /// coefficients change sign).
    fn log(self) -> bool {
        self != Metric::FitPercent
    }
}

/// One line of a sweep's figure: its name, look, and (x, value) points in
/// the axis's order, a value missing where the point has none.
struct Line {
    name: String,
    look: Look,
    points: Vec<(f64, Option<f64>)>,
}

/// What every figure of one sweep reads: the table, the base case's facts,
/// the title and the text axes.
struct View<'a> {
    table: &'a Table,
    facts: BaseFacts,
    title: &'a str,
    text: &'a [usize],
}

impl View<'_> {
    /// Column `col` (times `scale`) against `x`, one line per value of the
    /// text axes, each sorted by x and named `label (value)` (`label` alone
    /// without text axes); the `k`-th line in [`series_look`]`(first + k)`.
    fn grouped(&self, x: &XAxis, col: usize, scale: f64, label: &str, first: usize) -> Vec<Line> {
        let t = self.table;
        let mut groups: BTreeMap<String, Vec<(f64, Option<f64>)>> = BTreeMap::new();
        for r in &t.rows {
            let key = self
                .text
                .iter()
                .map(|&c| r[c].clone())
                .collect::<Vec<_>>()
                .join(", ");
            groups.entry(key).or_default().push((
                x.value(t, r).unwrap_or(f64::NAN),
                t.num(r, col).map(|v| scale * v),
            ));
        }
        groups
            .into_iter()
            .enumerate()
            .map(|(k, (key, mut points))| {
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                let name = if key.is_empty() {
                    label.to_owned()
                } else {
                    format!("{label} ({key})")
                };
                let look = series_look(first + k);
                Line { name, look, points }
            })
            .collect()
    }

    /// Lines of `metric` against `x`: per method, or per text-axis value for
    /// the sweep's `method`.
    fn metric_lines(&self, x: &XAxis, method: &str, metric: Metric) -> Result<Vec<Line>> {
        let t = self.table;
        let column = |stem: &str| {
            let name = format!("{stem}_{}", metric.column());
            t.col(&name).ok_or_else(|| anyhow!("no {name} column"))
        };
        if !self.text.is_empty() {
            let col = column(method)?;
            return Ok(self.grouped(x, col, metric.scale(), &method.replace('_', "-"), 0));
        }
        Method::ALL
            .into_iter()
            .map(|m| {
                let col = column(method_stem(m))?;
                let mut points: Vec<(f64, Option<f64>)> = t
                    .rows
                    .iter()
                    .map(|r| {
                        let v = t.num(r, col).map(|v| metric.scale() * v);
                        (x.value(t, r).unwrap_or(f64::NAN), v)
                    })
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                let (name, look) = (m.name().to_owned(), method_look(m));
                Ok(Line { name, look, points })
            })
            .collect()
    }

    /// The linear extended theory's and the quasi-linear theory's rel_max
    /// against `x`: one line of each per text-axis value.
    fn quasi_linear_lines(&self, x: &XAxis, nl: usize) -> Vec<Line> {
        let Some(lin) = self.table.col("budget_varying_rel_max") else {
            return Vec::new();
        };
        let groups = self.text_values().max(1);
        [(lin, "linear extended"), (nl, "quasi-linear")]
            .into_iter()
            .enumerate()
            .flat_map(|(i, (col, label))| self.grouped(x, col, 100.0, label, i * groups))
            .collect()
    }

    /// The fitted coefficients' relative differences (percent) against
    /// `x`: one line per coefficient and text-axis value.
    fn fit_lines(&self, x: &XAxis) -> Vec<Line> {
        let groups = self.text_values().max(1);
        [
            ("fit_cm_alpha_rel", "Cm_alpha"),
            ("fit_cm_q_plus_alphadot_rel", "Cm_q + Cm_alphadot"),
        ]
        .into_iter()
        .enumerate()
        .filter_map(|(i, (column, label))| {
            let col = self.table.col(column)?;
            Some(self.grouped(x, col, 100.0, label, i * groups))
        })
        .flatten()
        .collect()
    }

    /// How many distinct values the text axes take together.
    fn text_values(&self) -> usize {
        let mut keys: Vec<Vec<&str>> = self
            .table
            .rows
            .iter()
            .map(|r| self.text.iter().map(|&c| r[c].as_str()).collect())
            .collect();
        keys.sort_unstable();
        keys.dedup();
        keys.len()
    }

    /// The drawn x of every failed point.
    fn failed_at(&self, x: &XAxis) -> Vec<f64> {
        let t = self.table;
        let mut at: Vec<f64> = t
            .rows
            .iter()
            .filter(|r| t.failed(r))
            .filter_map(|r| x.value(t, r))
            .collect();
        at.sort_by(f64::total_cmp);
        at.dedup();
        at
    }

    /// `lines` of `metric` against `x` (module docs): the values, the
    /// failed points on the horizontal axis, the agreement for rel_max, and
    /// roll resonance for a spin over w1.
    fn line_plot(&self, x: &XAxis, metric: Metric, lines: &[Line]) -> Result<String> {
        let xs = lines
            .iter()
            .flat_map(|l| l.points.iter().map(|p| p.0))
            .filter(|v| v.is_finite());
        let xr = spread(xs)?;
        let values = || {
            lines
                .iter()
                .flat_map(|l| l.points.iter().filter_map(|p| p.1))
        };
        let agreement = (metric == Metric::RelMax).then_some(self.facts.agreement_percent);
        let yr = if metric.log() {
            let positive = values().filter(|v| *v > 0.0).chain(agreement);
            let (lo, hi) = bounds(positive).unwrap_or((0.1, 10.0));
            decade_range(lo, hi)?
        } else {
            let (lo, hi) = bounds(values().chain([0.0])).unwrap_or((-1.0, 1.0));
            padded(lo, hi)?
        };
        let mut curves: Vec<Curve> = lines
            .iter()
            .map(|l| {
                let points = l.points.iter().map(|&(x, y)| (x, y.unwrap_or(f64::NAN)));
                Curve::new(l.name.as_str(), l.look, points.collect())
            })
            .collect();
        if !metric.log() {
            let zero = vec![(xr.start, 0.0), (xr.end, 0.0)];
            curves.insert(0, Curve::new("", AGREEMENT, zero));
        }
        if let Some(a) = agreement {
            let line = vec![(xr.start, a), (xr.end, a)];
            curves.push(Curve::new(agreement_label(a), AGREEMENT, line));
        }
        if x.resonance && xr.contains(&1.0) {
            let line = vec![(1.0, yr.start), (1.0, yr.end)];
            let look = Look::line(GREY, Dash::Long);
            curves.push(Curve::new("p = ω1, roll resonance", look, line));
        }
        let failed = self.failed_at(x).into_iter().map(|v| (v, yr.start));
        curves.push(Curve::new(FAILED_LABEL, FAILED, failed.collect()));
        let plot = Plot {
            title: self.title,
            x_desc: &x.label,
            y_desc: metric.desc(),
            x: xr,
            y: yr,
            log: metric.log(),
            curves,
        };
        plot.draw()
    }

    /// `pts` (change per period, rel_max; percent) on log-log axes, with
    /// the agreement; a point without rel_max as a cross on the horizontal
    /// axis.
    fn scatter_log(&self, method: Method, pts: &[(f64, Option<f64>)]) -> Result<String> {
        let agreement = self.facts.agreement_percent;
        let (x0, x1) = bounds(pts.iter().map(|p| p.0)).unwrap_or((0.1, 10.0));
        let values = pts.iter().filter_map(|p| p.1).filter(|y| *y > 0.0);
        let (y0, y1) = bounds(values.chain([agreement])).unwrap_or((0.1, 10.0));
        let (xr, yr) = (decade_range(x0, x1)?, decade_range(y0, y1)?);
        let shown: Vec<(f64, f64)> = pts
            .iter()
            .filter_map(|&(x, y)| y.filter(|y| *y > 0.0).map(|y| (x, y)))
            .collect();
        let missing: Vec<(f64, f64)> = pts
            .iter()
            .filter(|p| p.1.is_none_or(|y| y <= 0.0))
            .map(|p| (p.0, yr.start))
            .collect();
        let line = vec![(xr.start, agreement), (xr.end, agreement)];
        let curves = vec![
            Curve::new(method.name(), method_look(method).without_line(), shown),
            Curve::new(agreement_label(agreement), AGREEMENT, line),
            Curve::new(FAILED_LABEL, FAILED, missing),
        ];
        let plot = Plot {
            title: self.title,
            x_desc: "coefficient change per nutation period (%)",
            y_desc: PERCENT_DESC,
            x: xr,
            y: yr,
            log: true,
            curves,
        };
        plot.draw_log_log()
    }
}

/// The quasi-linear theory's rel_max column, when the sweep has one whose
/// values differ from the linear extended theory's somewhere (a sweep of
/// linear static moments has nothing to show).
fn quasi_linear_column(table: &Table) -> Option<usize> {
    let nl = table.col("budget_nonlinear_rel_max")?;
    let lin = table.col("budget_varying_rel_max")?;
    table.rows.iter().any(|r| r[nl] != r[lin]).then_some(nl)
}

#[cfg(test)]
mod tests;
