//! A line plot of a sweep's points: its ranges (padded, a single value
//! shown about itself) and its axes, linear or logarithmic, with the curves
//! and the legend below.

use crate::plot::layout::{self, Area, Axes, Fit, linear_labels, mesh, with_legend};
use crate::plot::style::{AnyChart, draw_curves};
use crate::plot::{Curve, TickFormat, WIDTH, canvas, checked_range, entries, plot_err, short};
use anyhow::{Result, anyhow};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;
use std::ops::Range;

/// The least and largest of `values` that are finite, if any.
pub(super) fn bounds(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |b, v| match b {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// `lo..hi` with room at either end, 4 % of the span; a single value
/// (all equal) is shown about itself, 10 % of its size either side (1 about
/// 0).
pub(super) fn padded(lo: f64, hi: f64) -> Result<Range<f64>> {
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
pub(super) fn spread(values: impl Iterator<Item = f64>) -> Result<Range<f64>> {
    let (lo, hi) = bounds(values).ok_or_else(|| anyhow!("no axis values to plot"))?;
    padded(lo, hi)
}

/// A line plot of a sweep: its title, axes (the vertical one linear or
/// logarithmic) and curves, the legend below.
pub(super) struct Plot<'a> {
    pub(super) title: &'a str,
    pub(super) x_desc: &'a str,
    pub(super) y_desc: &'a str,
    pub(super) x: Range<f64>,
    pub(super) y: Range<f64>,
    pub(super) log: bool,
    pub(super) curves: Vec<Curve>,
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
    pub(super) fn draw(&self) -> Result<String> {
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
    pub(super) fn draw_log_log(&self) -> Result<String> {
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
