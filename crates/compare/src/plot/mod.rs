//! SVG figures. Each function returns the SVG text, for the caller to write
//! atomically.
//!
//! | module | figures |
//! |---|---|
//! | [`comparison`] | the report's alpha-beta comparison (Figures 5 and 6) and the error history |
//! | [`amplitude`] | the amplitude plane and the arms against time (the quasi-linear step) |
//! | [`fit`] | a fitted motion against its data, and the residual |
//! | [`diagrams`] | the characteristic-motion families (Figures 10 and 11) and the arm diagram (Figure 9) |
//! | [`patterns`] | the data of Figures 10 and 11, and the `patterns` command's files |
//! | [`identify`] | an identification's flights: the fitted 6-DOF against each flight's data, and the residuals |
//!
//! Every single-panel figure is drawn in one `Frame`: title, margins,
//! labelled axes, white background. Its axis ranges pass [`checked_range`]
//! first, so a motion that has grown without bound, or a range too narrow
//! for its magnitude, is an error ("nothing meaningful to draw") instead of
//! a hang in the plotting library's tick computation.

pub(crate) mod amplitude;
pub(crate) mod comparison;
pub(crate) mod diagrams;
pub(crate) mod fit;
// The docs figure of the angle forms, made and kept fresh by its test.
#[cfg(test)]
mod forms;
pub(crate) mod identify;
pub(crate) mod patterns;

use anyhow::{Result, anyhow, bail};
use flight::Num;
use num_complex::Complex64;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::ops::Range;

/// The line colours of every figure.
pub(crate) const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// Plotters' errors carry the backend type; this flattens them.
pub(crate) fn plot_err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("drawing failed: {e:?}")
}

/// Draws the series labels of `chart` in a framed box at `position`.
pub(crate) fn legend<'a, 's: 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'s>, CT>,
    position: SeriesLabelPosition,
) -> Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(position)
        .draw()
        .map_err(plot_err)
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

/// A chart with two linear f64 axes, as every single-panel figure uses.
pub(crate) type Chart<'a, 's> =
    ChartContext<'a, SVGBackend<'s>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The left panel of a fit's figure (fit.svg, an identification's
/// flight-K.svg): an angle against another (deg) over `x` by `y`, alpha
/// against beta unless `names` (the vertical's, the horizontal's) says
/// otherwise, its mesh drawn.
pub(crate) fn alpha_beta_panel<'a, 's>(
    area: &'a DrawingArea<SVGBackend<'s>, plotters::coord::Shift>,
    x: Range<f64>,
    y: Range<f64>,
    names: [&str; 2],
) -> Result<Chart<'a, 's>> {
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(x, y)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc(format!("{} (deg)", names[1]))
        .y_desc(format!("{} (deg)", names[0]))
        .draw()
        .map_err(plot_err)?;
    Ok(chart)
}

/// The right panel of a fit's figure: residuals (deg, labelled `y_desc`)
/// against time over `t` by `r`, its mesh drawn.
pub(crate) fn residual_panel<'a, 's>(
    area: &'a DrawingArea<SVGBackend<'s>, plotters::coord::Shift>,
    t: Range<f64>,
    r: Range<f64>,
    y_desc: &str,
) -> Result<Chart<'a, 's>> {
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(72)
        .build_cartesian_2d(t, r)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc(y_desc)
        .draw()
        .map_err(plot_err)?;
    Ok(chart)
}

/// The frame of a single-panel figure: canvas, title and axis labels.
pub(crate) struct Frame<'t> {
    /// Canvas size in pixels.
    pub(crate) size: (u32, u32),
    pub(crate) title: &'t str,
    /// Title font size (px).
    pub(crate) title_px: u32,
    /// Horizontal axis label.
    pub(crate) x_desc: &'t str,
    /// Vertical axis label.
    pub(crate) y_desc: &'t str,
    /// Width of the vertical axis's label area (px).
    pub(crate) y_area: u32,
    /// Where the series labels go.
    pub(crate) legend: SeriesLabelPosition,
}

impl<'t> Frame<'t> {
    /// The square frame of an alpha-beta diagram (alpha up, beta across,
    /// equal scales), with the legend in the upper right.
    pub(crate) fn alpha_beta(title: &'t str, title_px: u32) -> Self {
        Self {
            size: (720, 720),
            title,
            title_px,
            x_desc: "beta (deg)",
            y_desc: "alpha (deg)",
            y_area: 56,
            legend: SeriesLabelPosition::UpperRight,
        }
    }

    /// Draws the frame over `x` by `y` (both through [`checked_range`]),
    /// then `body` in it, then the legend; returns the SVG.
    pub(crate) fn draw(
        self,
        x: Range<f64>,
        y: Range<f64>,
        body: impl FnOnce(&mut Chart<'_, '_>) -> Result<()>,
    ) -> Result<String> {
        let (x, y) = (
            checked_range(x.start, x.end)?,
            checked_range(y.start, y.end)?,
        );
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(plot_err)?;
            let mut chart = ChartBuilder::on(&root)
                .caption(self.title, ("sans-serif", self.title_px))
                .margin(16)
                .x_label_area_size(44)
                .y_label_area_size(self.y_area)
                .build_cartesian_2d(x, y)
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .x_desc(self.x_desc)
                .y_desc(self.y_desc)
                .draw()
                .map_err(plot_err)?;
            body(&mut chart)?;
            legend(&mut chart, self.legend)?;
            root.present().map_err(plot_err)?;
        }
        Ok(svg)
    }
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

/// A tick label of at most four significant digits, without trailing zeros:
/// `200`, `0.015`, `1.235e5`, `2.5e-5`.
pub(crate) fn short(v: &f64) -> String {
    if *v == 0.0 || !v.is_finite() {
        return if *v == 0.0 {
            "0".to_owned()
        } else {
            v.to_string()
        };
    }
    let trim = |t: &str| -> String {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            t.to_owned()
        }
    };
    // Rounded to four significant digits first, so that the exponent is the
    // rounded value's (9999.9 is 1.000e4).
    let sci = format!("{v:.3e}");
    let (mantissa, exp) = sci.split_once('e').expect("{:e} has an exponent");
    let exp: i32 = exp.parse().expect("an integer exponent");
    if (-4..4).contains(&exp) {
        let rounded: f64 = sci.parse().expect("a number");
        trim(&format!("{rounded:.*}", (3 - exp).max(0) as usize))
    } else {
        format!("{}e{exp}", trim(mantissa))
    }
}

/// A rel_max as a percentage of at most four significant digits: `1.5%`.
pub(crate) fn percent(v: &f64) -> String {
    format!("{}%", short(&(v * 100.0)))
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
