//! SVG figures. Each function returns the SVG text, for the caller to write
//! atomically.
//!
//! | module | figures |
//! |---|---|
//! | [`comparison`] | the report's alpha-beta comparison (Figures 5 and 6), the error history and the error budget |
//! | [`amplitude`] | the amplitude plane and the arms against time (the quasi-linear step) |
//! | [`fit`] | a fitted motion against its data, and the residual |
//! | [`diagrams`] | the characteristic-motion families (Figures 10 and 11) and the arm diagram (Figure 9) |
//! | [`patterns`] | the data of Figures 10 and 11, and the `patterns` command's files |
//! | [`identify`] | an identification's flights: the fitted 6-DOF against each flight's data, and the residuals |
//!
//! What they share: [`style`] (the 600 px canvas, the text sizes, colours,
//! and each curve's [`Look`], the 6-DOF solid and each theory its own dash
//! and marker), [`layout`] (the title, the legend below each chart, the
//! label areas), [`ticks`] (labels without rounding noise) and
//! [`readable`] (the rule they are held to: every text at least 12 CSS px
//! where the pages show the figure, on a phone too).
//!
//! Every single-panel figure is drawn in one [`Frame`]: title, labelled
//! axes, its curves and their legend; a figure of several charts stacks
//! its [`Panel`]s down the canvas ([`stacked`]). Their axis ranges pass
//! [`checked_range`] first, so a motion that has grown without bound, or a
//! range too narrow for its magnitude, is an error ("nothing meaningful to
//! draw") instead of a hang in the plotting library's tick computation.

pub(crate) mod amplitude;
pub(crate) mod comparison;
pub(crate) mod diagrams;
pub(crate) mod fit;
// The docs figure of the angle forms, made and kept fresh by its test.
#[cfg(test)]
mod forms;
pub(crate) mod identify;
pub(crate) mod layout;
pub(crate) mod patterns;
pub mod readable;
pub(crate) mod style;
#[cfg(test)]
pub(crate) mod tests_readable;
pub(crate) mod ticks;

pub(crate) use layout::{Area, canvas, entries, with_legend};
pub(crate) use style::{Curve, Look, TEXT_PX, WIDTH, draw_curves};
pub(crate) use ticks::{TickFormat, short};

use anyhow::{Result, anyhow, bail};
use flight::Num;
use num_complex::Complex64;
use std::ops::Range;

/// Plotters' errors carry the backend type; this flattens them.
pub(crate) fn plot_err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("drawing failed: {e:?}")
}

/// The largest coordinate a figure draws (in its units, degrees or seconds):
/// beyond it a motion has grown without bound and a figure shows nothing.
pub(crate) const MAX_COORDINATE: f64 = 1e12;

/// `lo..hi` if it can be drawn: finite, within [`MAX_COORDINATE`], and wide
/// enough against its magnitude for distinct tick marks (a narrower range is
/// widened about its centre to a relative 1e-9).
pub(crate) fn checked_range(lo: f64, hi: f64) -> Result<Range<f64>> {
    if !(lo.is_finite() && hi.is_finite()) {
        bail!(
            "nothing meaningful to draw: an axis range is not finite ({} to {})",
            Num(lo),
            Num(hi)
        );
    }
    let size = lo.abs().max(hi.abs());
    if size > MAX_COORDINATE {
        bail!(
            "nothing meaningful to draw: the values reach {}, beyond {}, more than a figure can show",
            Num(size),
            Num(MAX_COORDINATE)
        );
    }
    let min_half = 1e-9 * size;
    if hi - lo < 2.0 * min_half || hi <= lo {
        let c = 0.5 * (lo + hi);
        let half = min_half.max(1e-12);
        return Ok(c - half..c + half);
    }
    Ok(lo..hi)
}

/// `lo..hi` for a logarithmic axis, if it can be drawn: finite, positive,
/// within 1e-300 to 1e300, and at least a factor 1.01 wide (a narrower
/// range is widened about its geometric centre).
pub(crate) fn checked_log_range(lo: f64, hi: f64) -> Result<Range<f64>> {
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > 0.0) {
        bail!(
            "nothing meaningful to draw: a logarithmic axis needs finite values > 0, got {} to {}",
            Num(lo),
            Num(hi)
        );
    }
    if lo < 1e-300 || hi > 1e300 {
        bail!(
            "nothing meaningful to draw: a logarithmic axis from {} to {} is beyond 1e-300 to 1e300",
            Num(lo),
            Num(hi)
        );
    }
    if hi / lo < 1.01 {
        let c = (lo * hi).sqrt();
        return Ok(c / 1.005..c * 1.005);
    }
    Ok(lo..hi)
}

/// The height of a line plot's chart, its axes' labels included (px).
pub(crate) const LINE_CHART_HEIGHT: u32 = 440;

/// The axis description of the angle `name` (as a history names it).
pub(crate) fn angle_desc(name: &str) -> String {
    let words = match name {
        "alpha" => "angle of attack, alpha",
        "beta" => "sideslip, beta",
        "xi_alpha" => "total angle, alpha part xi_alpha",
        "xi_beta" => "total angle, beta part xi_beta",
        "theta" => "pitch, theta",
        "psi" => "yaw, psi",
        other => other,
    };
    format!("{words} (deg)")
}

/// The time axis's description.
pub(crate) const TIME_DESC: &str = "time (s)";

/// The shape of a chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    /// A square plotting area, for equal scales (an alpha-beta diagram).
    Square,
    /// A line plot, [`LINE_CHART_HEIGHT`] tall.
    Wide,
}

/// A chart of curves over two linear axes, with its legend below it: a
/// figure's panel.
pub(crate) struct Panel {
    /// The panel's own title (none when empty), above its chart.
    pub(crate) title: String,
    /// The horizontal axis's description.
    pub(crate) x_desc: String,
    /// The vertical axis's description.
    pub(crate) y_desc: String,
    pub(crate) shape: Shape,
    /// The horizontal axis's range (through [`checked_range`]).
    pub(crate) x: Range<f64>,
    /// The vertical axis's range (through [`checked_range`]).
    pub(crate) y: Range<f64>,
    pub(crate) curves: Vec<Curve>,
}

impl Panel {
    /// The panel's axis ranges, checked.
    fn ranges(&self) -> Result<(Range<f64>, Range<f64>)> {
        Ok((
            checked_range(self.x.start, self.x.end)?,
            checked_range(self.y.start, self.y.end)?,
        ))
    }

    /// The layout of the panel's axes for its vertical range `y`.
    fn axes(&self, y: &Range<f64>) -> layout::Axes {
        let fit = match self.shape {
            Shape::Square => layout::Fit::Square,
            Shape::Wide => layout::Fit::Height(LINE_CHART_HEIGHT),
        };
        let descs = [self.x_desc.as_str(), self.y_desc.as_str()];
        layout::Axes::new(WIDTH, fit, descs, &layout::linear_labels(y))
    }

    /// The height the panel takes across the canvas.
    pub(crate) fn height(&self) -> Result<u32> {
        let (_, y) = self.ranges()?;
        let title = layout::wrapped_height(&self.title, TEXT_PX);
        let legend = layout::legend_height(&entries(&self.curves), WIDTH);
        Ok(title + self.axes(&y).height + legend)
    }

    /// Draws the panel on `area` (as tall as [`Panel::height`]).
    pub(crate) fn draw(&self, area: &Area<'_>) -> Result<()> {
        let (x, y) = self.ranges()?;
        let area = layout::titled(area, &self.title, TEXT_PX)?;
        let area = with_legend(&area, &entries(&self.curves))?;
        let mut chart = self.axes(&y).chart(&area, x.clone(), y.clone())?;
        let (xt, yt) = (
            TickFormat::new(x.start, x.end, 5),
            TickFormat::new(y.start, y.end, 5),
        );
        layout::mesh(&mut chart)
            .x_label_formatter(&|v| xt.label(*v))
            .y_label_formatter(&|v| yt.label(*v))
            .draw()
            .map_err(plot_err)?;
        draw_curves(&mut chart, &self.curves)
    }
}

/// Panels stacked down a canvas under `title`: the SVG text.
pub(crate) fn stacked(title: &str, panels: &[Panel]) -> Result<String> {
    let heights: Vec<u32> = panels.iter().map(Panel::height).collect::<Result<_>>()?;
    let total = layout::title_height(title) + heights.iter().sum::<u32>();
    canvas(total, title, |body| {
        let mut rest = body.clone();
        for (panel, h) in panels.iter().zip(&heights) {
            let (top, below) = rest.split_vertically(*h);
            panel.draw(&top)?;
            rest = below;
        }
        Ok(())
    })
}

/// The frame of a single-panel figure: its title and axes.
pub(crate) struct Frame<'t> {
    pub(crate) title: &'t str,
    /// Horizontal axis description.
    pub(crate) x_desc: &'t str,
    /// Vertical axis description.
    pub(crate) y_desc: &'t str,
    pub(crate) shape: Shape,
}

impl<'t> Frame<'t> {
    /// The square frame of an alpha-beta diagram (alpha up, beta across,
    /// equal scales).
    pub(crate) fn alpha_beta(title: &'t str) -> Self {
        Self {
            title,
            x_desc: BETA_DESC,
            y_desc: ALPHA_DESC,
            shape: Shape::Square,
        }
    }

    /// Draws the frame over `x` by `y` (both through [`checked_range`]) with
    /// `curves` and their legend; returns the SVG.
    pub(crate) fn draw(self, x: Range<f64>, y: Range<f64>, curves: Vec<Curve>) -> Result<String> {
        let panel = Panel {
            title: String::new(),
            x_desc: self.x_desc.to_owned(),
            y_desc: self.y_desc.to_owned(),
            shape: self.shape,
            x,
            y,
            curves,
        };
        stacked(self.title, &[panel])
    }
}

/// The alpha axis's description.
pub(crate) const ALPHA_DESC: &str = "angle of attack, alpha (deg)";
/// The beta axis's description.
pub(crate) const BETA_DESC: &str = "sideslip, beta (deg)";

/// A horizontal line at `y` across `x`, labelled `label`, in `look`.
pub(crate) fn level(label: impl Into<String>, look: Look, x: &Range<f64>, y: f64) -> Curve {
    Curve::new(label, look, vec![(x.start, y), (x.end, y)])
}

/// A square window (deg) that holds every finite point, for equal scales.
pub(crate) fn square_window(points: impl Iterator<Item = (f64, f64)>) -> (Range<f64>, Range<f64>) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if !x0.is_finite() {
        return (-1.0..1.0, -1.0..1.0);
    }
    let half = (0.5 * (x1 - x0).max(y1 - y0) * 1.08).max(1e-6);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    (cx - half..cx + half, cy - half..cy + half)
}

/// The label of the agreement's line at `percent`: "the report's 1.5 %"
/// for the report's own, else "agreement N %".
pub(crate) fn agreement_label(percent: f64) -> String {
    if percent == case::REPORT_AGREEMENT_PERCENT {
        "the report's 1.5 %".to_owned()
    } else {
        format!("agreement {} %", short(&percent))
    }
}

/// `lo..hi` (both > 0, through [`checked_log_range`]) widened to whole
/// decades, for a logarithmic axis ticked at its powers of ten (0.01, 0.1,
/// 1, 10): at least one decade, its ends a hair beyond the powers so that
/// both are ticked.
pub(crate) fn decade_range(lo: f64, hi: f64) -> Result<Range<f64>> {
    let r = checked_log_range(lo, hi)?;
    let low = r.start.log10().floor();
    let high = r.end.log10().ceil().max(low + 1.0);
    checked_log_range(
        10f64.powf(low) * (1.0 - 1e-9),
        10f64.powf(high) * (1.0 + 1e-9),
    )
}

/// A complex angle (rad) as (beta, alpha) in degrees.
pub(crate) fn deg(z: Complex64) -> (f64, f64) {
    (z.re.to_degrees(), z.im.to_degrees())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_that_cannot_be_drawn_are_errors() {
        assert!(checked_range(0.0, f64::INFINITY).is_err());
        assert!(checked_range(f64::NAN, 1.0).is_err());
        assert!(checked_range(-1e300, 1e300).is_err());
        let r = checked_range(1e10, 1e10).unwrap();
        assert!(r.end - r.start >= 1.0 && r.start < 1e10 && r.end > 1e10);
        assert_eq!(checked_range(-1.0, 2.0).unwrap(), -1.0..2.0);
        assert!(checked_log_range(0.0, 1.0).is_err());
        assert!(checked_log_range(1e-310, 1.0).is_err());
        assert!(checked_log_range(1.0, f64::INFINITY).is_err());
        let r = checked_log_range(2.0, 2.0).unwrap();
        assert!(r.start < 2.0 && r.end > 2.0);
        assert_eq!(checked_log_range(1e-3, 10.0).unwrap(), 1e-3..10.0);
    }
}
