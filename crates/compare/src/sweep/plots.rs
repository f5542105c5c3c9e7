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
use crate::plot::layout::{self, Area, Axes, Fit, linear_labels, mesh, with_legend};
use crate::plot::style::{
    AGREEMENT, AnyChart, Dash, FAILED, FAILED_LABEL, GREY, Look, draw_curves, method_look,
    series_look,
};
use crate::plot::{
    Curve, TickFormat, WIDTH, agreement_label, canvas, checked_range, decade_range, entries,
    plot_err, short,
};
use crate::report::columns::method_stem;
use anyhow::{Result, anyhow};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;
use tricyclic::Method;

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

/// The least and largest of `values` that are finite, if any.
fn bounds(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |b, v| match b {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// `lo..hi` with room at either end, 4 % of the span; a single value
/// (all equal) is shown about itself, 10 % of its size either side (1 about
/// 0).
fn padded(lo: f64, hi: f64) -> Result<Range<f64>> {
    let span = hi - lo;
    let size = lo.abs().max(hi.abs());
    // All equal (or not a number): no span to draw.
    if span.is_nan() || span <= 1e-9 * size {
        let c = 0.5 * (lo + hi);
        let half = if size > 0.0 { 0.1 * size } else { 1.0 };
        return checked_range(c - half, c + half);
    }
    checked_range(lo - 0.04 * span, hi + 0.04 * span)
}

/// The drawn range of the horizontal `values` ([`padded`]); an error when
/// there are none.
fn spread(values: impl Iterator<Item = f64>) -> Result<Range<f64>> {
    let (lo, hi) = bounds(values).ok_or_else(|| anyhow!("no axis values to plot"))?;
    padded(lo, hi)
}

/// A line plot of a sweep: its title, axes (the vertical one linear or
/// logarithmic) and curves, the legend below.
struct Plot<'a> {
    title: &'a str,
    x_desc: &'a str,
    y_desc: &'a str,
    x: Range<f64>,
    y: Range<f64>,
    log: bool,
    curves: Vec<Curve>,
}

impl Plot<'_> {
    /// The layout of the plot's axes, its vertical tick labels like
    /// `y_labels`.
    fn axes(&self, y_labels: &[String]) -> Axes {
        let fit = Fit::Height(crate::plot::LINE_CHART_HEIGHT);
        Axes::new(WIDTH, fit, [self.x_desc, self.y_desc], y_labels)
    }

    /// The canvas of the plot, `chart` drawing the chart in the area above
    /// the legend.
    fn canvas(&self, chart: impl FnOnce(&Area<'_>) -> Result<()>) -> Result<String> {
        let legend = entries(&self.curves);
        let height = layout::title_height(self.title)
            + crate::plot::LINE_CHART_HEIGHT
            + layout::legend_height(&legend, WIDTH);
        canvas(height, self.title, |body| {
            chart(&with_legend(body, &legend)?)
        })
    }

    /// Draws the plot over a linear horizontal axis.
    fn draw(&self) -> Result<String> {
        let xt = TickFormat::new(self.x.start, self.x.end, 5);
        let x_fmt = |v: &f64| xt.label(*v);
        self.canvas(|area| {
            if self.log {
                let axes = self.axes(&log_labels(&self.y));
                let mut chart = axes.chart(area, self.x.clone(), self.y.clone().log_scale())?;
                self.finish(&mut chart, &x_fmt, &short)
            } else {
                let yt = TickFormat::new(self.y.start, self.y.end, 5);
                let axes = self.axes(&linear_labels(&self.y));
                let mut chart = axes.chart(area, self.x.clone(), self.y.clone())?;
                self.finish(&mut chart, &x_fmt, &|v: &f64| yt.label(*v))
            }
        })
    }

    /// Draws the plot over two logarithmic axes.
    fn draw_log_log(&self) -> Result<String> {
        self.canvas(|area| {
            let axes = self.axes(&log_labels(&self.y));
            let (x, y) = (self.x.clone().log_scale(), self.y.clone().log_scale());
            let mut chart = axes.chart(area, x, y)?;
            self.finish(&mut chart, &short, &short)
        })
    }

    /// The mesh, labelled with `x_fmt` and `y_fmt`, then the curves.
    fn finish<X, Y>(
        &self,
        chart: &mut AnyChart<'_, '_, X, Y>,
        x_fmt: &dyn Fn(&f64) -> String,
        y_fmt: &dyn Fn(&f64) -> String,
    ) -> Result<()>
    where
        X: Ranged<ValueType = f64> + ValueFormatter<f64>,
        Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        // A logarithmic axis ticks its decades: every one of up to eight.
        let y_labels = if self.log { 8 } else { 5 };
        mesh(chart)
            .y_labels(y_labels)
            .x_label_formatter(x_fmt)
            .y_label_formatter(y_fmt)
            .draw()
            .map_err(plot_err)?;
        draw_curves(chart, &self.curves)
    }
}

/// The labels a logarithmic axis over `range` may show (its decades).
fn log_labels(range: &Range<f64>) -> Vec<String> {
    let (lo, hi) = (range.start.log10().ceil(), range.end.log10().floor());
    let n = (hi - lo).clamp(0.0, 60.0) as i32;
    (0..=n)
        .map(|k| short(&10f64.powf(lo + f64::from(k))))
        .collect()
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
mod tests {
    use super::*;
    use crate::plot::tests_readable::{assert_readable, shows};

    /// The base case's facts of the roll-resonance sweep.
    const FACTS: BaseFacts = BaseFacts {
        units: case::Units::FtSlugS,
        agreement_percent: case::REPORT_AGREEMENT_PERCENT,
        omega1_rad_s: 6.38,
    };

    /// A points.csv of `axes` (paths) and rows of their values, every
    /// method's metrics `metric(k)` at row k, `failed` rows failed.
    fn table(axes: &[&str], values: &[Vec<f64>], metric: impl Fn(usize) -> f64) -> Table {
        let mut header = vec!["index".to_owned()];
        header.extend(axes.iter().map(|a| (*a).to_owned()));
        for m in Method::ALL {
            for metric in ["rel_max", "max_abs_deg", "rms_deg"] {
                header.push(format!("{}_{metric}", method_stem(m)));
            }
        }
        header.extend(["status".to_owned(), "message".to_owned()]);
        let rows = values
            .iter()
            .enumerate()
            .map(|(k, v)| {
                let mut row = vec![k.to_string()];
                row.extend(v.iter().map(|x| x.to_string()));
                let value = metric(k);
                let failed = value.is_nan();
                for _ in 0..3 * Method::ALL.len() {
                    row.push(if failed {
                        String::new()
                    } else {
                        value.to_string()
                    });
                }
                row.push(if failed { "failed" } else { "ok" }.to_owned());
                row.push(if failed { "tumbling" } else { "" }.to_owned());
                row
            })
            .collect();
        Table { header, rows }
    }

    fn spin_axis() -> Vec<crate::sweep::spec::AxisSpec> {
        let spec = "path = \"flight.spin_rad_s\"\nlinspace = [3.0, 9.0, 7]\nper = \"omega1\"";
        // A valid axis table.
        vec![toml::from_str(spec).unwrap()]
    }

    /// The line plot of rel_max over one axis of `table`.
    fn rel_max_plot(table: &Table) -> Result<String> {
        let specs = spin_axis();
        let view = View {
            table,
            facts: FACTS,
            title: "roll-resonance",
            text: &[],
        };
        let x = XAxis::of(table, 1, &specs, &FACTS);
        let lines = view.metric_lines(&x, "exact", Metric::RelMax)?;
        view.line_plot(&x, Metric::RelMax, &lines)
    }

    #[test]
    fn a_spin_over_w1_is_drawn_with_resonance_failed_points_and_the_agreement() {
        let spins: Vec<Vec<f64>> = (3..=9).map(|p| vec![f64::from(p)]).collect();
        let rel = |k: usize| {
            if k == 3 {
                f64::NAN
            } else {
                1e-3 * (k + 1) as f64
            }
        };
        let svg = rel_max_plot(&table(&["flight.spin_rad_s"], &spins, rel)).unwrap();
        assert_readable("rel_max", &svg);
        for text in [
            "spin over the nutation frequency, p/ω1",
            "(ω1 = 6.38 rad/s)",
            "p = ω1, roll resonance",
            FAILED_LABEL,
            "the report's 1.5 %",
            PERCENT_DESC,
        ] {
            assert!(shows(&svg, text), "no {text:?}");
        }
    }

    #[test]
    fn sweeps_whose_points_all_failed_or_are_all_equal_are_still_drawn() {
        let spins: Vec<Vec<f64>> = (3..=9).map(|p| vec![f64::from(p)]).collect();
        let failed = table(&["flight.spin_rad_s"], &spins, |_| f64::NAN);
        assert_readable("all failed", &rel_max_plot(&failed).unwrap());
        let equal = table(&["flight.spin_rad_s"], &spins, |_| 0.01);
        assert_readable("all equal", &rel_max_plot(&equal).unwrap());
        let one = table(&["flight.spin_rad_s"], &spins[..1], |_| 0.01);
        assert_readable("one point", &rel_max_plot(&one).unwrap());
    }

    #[test]
    fn a_heat_map_shows_failed_points_apart_and_the_agreement_contour() {
        let cells: Vec<Vec<f64>> = (0..15)
            .flat_map(|i| {
                (0..17).map(move |j| vec![2.0 + 2.0 * f64::from(i), -200.0 + 25.0 * f64::from(j)])
            })
            .collect();
        let rel = |k: usize| {
            if k % 40 == 7 {
                f64::NAN
            } else {
                1e-4 * (1 + k) as f64
            }
        };
        let axes = ["initial.alpha_deg", "aero.cm_alpha3"];
        for (name, t) in [
            ("map", table(&axes, &cells, rel)),
            ("all failed", table(&axes, &cells, |_| f64::NAN)),
            ("all equal", table(&axes, &cells, |_| 0.02)),
        ] {
            let (x, y) = (XAxis::of(&t, 1, &[], &FACTS), XAxis::of(&t, 2, &[], &FACTS));
            let col = t.col("exact_rel_max").unwrap();
            let map = super::super::heat_map::Map {
                table: &t,
                x: &x,
                y: &y,
                z: col,
                title: "envelope: exact".to_owned(),
                agreement_percent: 1.5,
            };
            let svg = super::super::heat_map::heat_map(&map).unwrap();
            assert_readable(name, &svg);
            assert!(shows(&svg, "initial angle of attack (deg)"), "{name}");
            if name != "all equal" {
                assert!(shows(&svg, FAILED_LABEL), "{name}");
            }
        }
    }

    #[test]
    fn the_log_log_and_fit_figures_are_readable() {
        let spins: Vec<Vec<f64>> = (3..=9).map(|p| vec![f64::from(p)]).collect();
        let t = table(&["flight.spin_rad_s"], &spins, |k| 0.01 * k as f64 - 0.02);
        let view = View {
            table: &t,
            facts: FACTS,
            title: "constant-coefficient",
            text: &[],
        };
        let pts = [(0.1, Some(0.5)), (1.0, None), (10.0, Some(20.0))];
        assert_readable("scatter", &view.scatter_log(Method::Exact, &pts).unwrap());
        let x = XAxis::of(&t, 1, &[], &FACTS);
        let col = t.col("exact_rel_max").unwrap();
        let lines = view.grouped(&x, col, 100.0, "Cm_alpha", 0);
        let svg = view.line_plot(&x, Metric::FitPercent, &lines).unwrap();
        assert_readable("fit coefficients", &svg);
        assert!(svg.contains("spin (rad/s)"));
    }
}
