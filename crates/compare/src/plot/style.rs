//! The look of every figure: the canvas width, the text sizes and colours,
//! and how a curve is drawn ([`Look`]: its colour, dash pattern and
//! marker), so that a legend's glyph is drawn from the same description as
//! the curve it names.
//!
//! The pages show a figure at most two to a row on a laptop (about 650 CSS
//! px wide) and one to a row on a phone (368 CSS px): every canvas is
//! [`WIDTH`] = 600 px wide and every text at least [`TEXT_PX`] = 20 px, so
//! that it is at least 12 CSS px wherever it is shown ([`super::readable`]).

use super::plot_err;
use anyhow::Result;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// The width of every figure's canvas (px).
pub(crate) const WIDTH: u32 = 600;
/// The size of every text but the titles (px, as the SVG gives it).
pub(crate) const TEXT_PX: u32 = 20;
/// The size of a figure's title (px, as the SVG gives it).
pub(crate) const TITLE_PX: u32 = 22;

/// plotters' SVG backend writes a font of size `s` as `font-size = s / 1.24`:
/// the size asked of it for a text of [`TEXT_PX`] in the SVG.
const SVG_FONT_SCALE: f64 = 1.24;

/// The sans-serif font of `px` pixels (as the SVG gives it), in black.
pub(crate) fn font(px: u32) -> TextStyle<'static> {
    // For the sizes used, px * 1.24 / 1.24 is px exactly (the tests check
    // the SVG's sizes).
    ("sans-serif", f64::from(px) * SVG_FONT_SCALE)
        .into_font()
        .color(&BLACK)
}

/// The text font ([`TEXT_PX`]).
pub(crate) fn text() -> TextStyle<'static> {
    font(TEXT_PX)
}

/// Colours that people with any common colour vision tell apart
/// (Okabe and Ito's), for the curves.
pub(crate) const BLUE: RGBColor = RGBColor(0, 114, 178);
pub(crate) const VERMILION: RGBColor = RGBColor(213, 94, 0);
pub(crate) const GREEN: RGBColor = RGBColor(0, 158, 115);
pub(crate) const PURPLE: RGBColor = RGBColor(204, 121, 167);
pub(crate) const ORANGE: RGBColor = RGBColor(230, 159, 0);
pub(crate) const SKY: RGBColor = RGBColor(86, 180, 233);
/// A dark red: failed points.
pub(crate) const WINE: RGBColor = RGBColor(136, 34, 85);
/// An olive, the eighth colour of a sweep's lines.
pub(crate) const OLIVE: RGBColor = RGBColor(128, 128, 0);
/// The grey of context: flow lines, a path up to a time.
pub(crate) const GREY: RGBColor = RGBColor(150, 150, 150);

/// How a line is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Dash {
    /// Unbroken: the 6-DOF, the truth.
    Solid,
    /// Long dashes.
    Long,
    /// Short dashes.
    Short,
    /// Dots.
    Dotted,
}

impl Dash {
    /// The dash and gap lengths (px), or `None` for a solid line.
    fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Dash::Solid => None,
            Dash::Long => Some((14, 6)),
            Dash::Short => Some((6, 5)),
            Dash::Dotted => Some((2, 5)),
        }
    }
}

/// The mark drawn at a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Marker {
    /// A filled circle.
    Dot,
    /// An open circle.
    Ring,
    /// A filled triangle, point up.
    Triangle,
    /// An open triangle, point up.
    OpenTriangle,
    /// A filled square.
    Square,
    /// A diagonal cross, ×.
    Cross,
}

/// How a curve is drawn: its colour, its line (if any) and its marker (if
/// any), the line's width and the marker's size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Look {
    pub(crate) color: RGBColor,
    pub(crate) dash: Option<Dash>,
    pub(crate) marker: Option<Marker>,
    pub(crate) width: u32,
    /// The marker's half-size (px).
    pub(crate) size: i32,
}

impl Look {
    /// A line of `dash`, 2 px wide, without markers.
    pub(crate) const fn line(color: RGBColor, dash: Dash) -> Self {
        Self {
            color,
            dash: Some(dash),
            marker: None,
            width: 2,
            size: 5,
        }
    }

    /// Markers alone, no line.
    pub(crate) const fn marks(color: RGBColor, marker: Marker) -> Self {
        Self {
            color,
            dash: None,
            marker: Some(marker),
            width: 2,
            size: 5,
        }
    }

    /// The same look with `marker` too.
    pub(crate) const fn with_marker(self, marker: Marker) -> Self {
        Self {
            marker: Some(marker),
            ..self
        }
    }

    /// The same look with a line `width` px wide.
    pub(crate) const fn width(self, width: u32) -> Self {
        Self { width, ..self }
    }

    /// The same look with markers of half-size `size` px (small ones for
    /// thousands of data points).
    pub(crate) const fn marker_size(self, size: i32) -> Self {
        Self { size, ..self }
    }

    /// The same look without its line (its markers alone).
    pub(crate) const fn without_line(self) -> Self {
        Self { dash: None, ..self }
    }

    /// The line's stroke: dots a pixel wider, so that they show.
    fn stroke(&self) -> ShapeStyle {
        let extra = u32::from(self.dash == Some(Dash::Dotted));
        self.color.stroke_width(self.width + extra)
    }
}

/// The 6-DOF's look: the truth, a solid line.
pub(crate) const SIXDOF: Look = Look::line(BLUE, Dash::Solid);

/// The look of the theory by `method`: each its own colour, dash and
/// marker (the marker where its points are few, as in a sweep).
pub(crate) fn method_look(method: tricyclic::Method) -> Look {
    use tricyclic::Method;
    match method {
        Method::Exact => Look::line(VERMILION, Dash::Long).with_marker(Marker::Dot),
        Method::VaughnFull => Look::line(GREEN, Dash::Short).with_marker(Marker::Triangle),
        Method::VaughnSimplified => Look::line(PURPLE, Dash::Dotted).with_marker(Marker::Square),
        Method::Epicyclic => Look::line(ORANGE, Dash::Long).with_marker(Marker::Cross),
    }
}

/// Looks for the `i`-th of several lines of one kind (a sweep's lines per
/// text value): a colour, dash and marker each, repeating after eight.
pub(crate) fn series_look(i: usize) -> Look {
    const LOOKS: [Look; 8] = [
        Look::line(BLUE, Dash::Solid).with_marker(Marker::Dot),
        Look::line(VERMILION, Dash::Long).with_marker(Marker::Triangle),
        Look::line(GREEN, Dash::Short).with_marker(Marker::Square),
        Look::line(PURPLE, Dash::Dotted).with_marker(Marker::Ring),
        Look::line(ORANGE, Dash::Long).with_marker(Marker::Cross),
        Look::line(SKY, Dash::Short).with_marker(Marker::OpenTriangle),
        Look::line(OLIVE, Dash::Dotted).with_marker(Marker::Dot),
        Look::line(GREY, Dash::Long).with_marker(Marker::Square),
    ];
    LOOKS[i % LOOKS.len()]
}

/// The look of a point that failed: a dark red cross, apart from the black
/// of the agreement and from every curve's colour.
pub(crate) const FAILED: Look = Look::marks(WINE, Marker::Cross);
/// The legend's label of a point that failed.
pub(crate) const FAILED_LABEL: &str = "point failed (reason in the page's table)";

/// The look of the agreement's line: black, unbroken, thin.
pub(crate) const AGREEMENT: Look = Look::line(BLACK, Dash::Solid).width(1);

/// Where a curve's markers go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Marks {
    /// At every point (data, a sweep's points).
    Every,
    /// At a dozen points spread along it (a dense line, to tell it apart).
    Spread,
    /// Nowhere on the chart (its legend's glyph still shows its marker).
    None,
}

/// A curve to draw: its legend label (none when empty), look and points.
/// A point that is not finite breaks the line (a gap).
#[derive(Debug, Clone)]
pub(crate) struct Curve {
    pub(crate) label: String,
    pub(crate) look: Look,
    pub(crate) points: Vec<(f64, f64)>,
    pub(crate) marks: Marks,
}

impl Curve {
    /// A curve with markers at every point.
    pub(crate) fn new(label: impl Into<String>, look: Look, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            look,
            points,
            marks: Marks::Every,
        }
    }

    /// A dense curve, its markers (if its look has them) spread along it.
    pub(crate) fn dense(label: impl Into<String>, look: Look, points: Vec<(f64, f64)>) -> Self {
        Self {
            marks: Marks::Spread,
            ..Self::new(label, look, points)
        }
    }

    /// The same curve with no markers on the chart.
    pub(crate) fn without_marks(self) -> Self {
        Self {
            marks: Marks::None,
            ..self
        }
    }

    /// The points its markers go at.
    fn marked(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let (step, take) = match self.marks {
            Marks::Every => (1, self.points.len()),
            Marks::Spread => ((self.points.len() / 12).max(1), self.points.len()),
            Marks::None => (1, 0),
        };
        self.points
            .iter()
            .skip(step / 2)
            .step_by(step)
            .take(take)
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
    }
}

/// A mark of `look`'s marker at `at` (in any coordinates), in its colour
/// and size (`r`, about a circle's radius).
pub(crate) fn marker_at<'a, DB, C>(marker: Marker, at: C, look: &Look) -> DynElement<'a, DB, C>
where
    DB: DrawingBackend + 'a,
    C: Clone + 'a,
{
    let (origin, color, r) = (EmptyElement::at(at), look.color, look.size);
    let open = color.stroke_width(if r > 3 { 2 } else { 1 });
    // A triangle of about a circle's area: its corners at 1.4 r.
    let (top, side, base) = (-(7 * r) / 5, (6 * r) / 5, (4 * r) / 5);
    match marker {
        Marker::Dot => (origin + Circle::new((0, 0), r, color.filled())).into_dyn(),
        Marker::Ring => (origin + Circle::new((0, 0), r, open)).into_dyn(),
        Marker::Triangle => {
            (origin + TriangleMarker::new((0, 0), (7 * r) / 5, color.filled())).into_dyn()
        }
        Marker::OpenTriangle => {
            let corners = vec![(0, top), (side, base), (-side, base), (0, top)];
            (origin + PathElement::new(corners, open)).into_dyn()
        }
        Marker::Square => {
            let half = (4 * r) / 5;
            (origin + Rectangle::new([(-half, -half), (half, half)], color.filled())).into_dyn()
        }
        Marker::Cross => (origin + Cross::new((0, 0), r, open)).into_dyn(),
    }
}

/// A chart with two f64 axes, each linear or logarithmic.
pub(crate) type AnyChart<'a, 's, X, Y> = ChartContext<'a, SVGBackend<'s>, Cartesian2d<X, Y>>;

/// Draws `curve` on `chart`: its line (broken where a point is not finite)
/// in its dash pattern, then its markers.
pub(crate) fn draw_curve<X, Y>(chart: &mut AnyChart<'_, '_, X, Y>, curve: &Curve) -> Result<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let look = curve.look;
    if let Some(dash) = look.dash {
        let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        for run in curve.points.split(|p| !finite(p)).filter(|r| r.len() > 1) {
            match dash.pattern() {
                None => chart
                    .draw_series(LineSeries::new(run.iter().copied(), look.stroke()))
                    .map(|_| ()),
                Some((on, off)) => chart
                    .draw_series(DashedLineSeries::new(
                        run.iter().copied(),
                        on,
                        off,
                        look.stroke(),
                    ))
                    .map(|_| ()),
            }
            .map_err(plot_err)?;
        }
    }
    if let Some(marker) = look.marker {
        // One at a time: a series of dynamic elements needs them 'static.
        let area = chart.plotting_area();
        for p in curve.marked() {
            area.draw(&marker_at(marker, p, &look)).map_err(plot_err)?;
        }
    }
    Ok(())
}

/// Draws every curve of `curves` on `chart`, in order.
pub(crate) fn draw_curves<X, Y>(chart: &mut AnyChart<'_, '_, X, Y>, curves: &[Curve]) -> Result<()>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    curves.iter().try_for_each(|c| draw_curve(chart, c))
}

/// The legend's glyph of `look`, `length` px long, its left end at `(x, y)`
/// of `area`: a stretch of its line with its marker in the middle.
pub(crate) fn draw_glyph<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    look: Look,
    (x, y): (i32, i32),
    length: i32,
) -> Result<()> {
    let ends = vec![(x, y), (x + length, y)];
    match look.dash.map(Dash::pattern) {
        None => {}
        Some(None) => area
            .draw(&PathElement::new(ends, look.stroke()))
            .map_err(plot_err)?,
        Some(Some((on, off))) => area
            .draw(&DashedPathElement::new(ends, on, off, look.stroke()))
            .map_err(plot_err)?,
    }
    if let Some(marker) = look.marker {
        // At least the usual size, so that a legend shows it plainly, and
        // at most what fits its row.
        let shown = look.marker_size(look.size.clamp(5, 8));
        area.draw(&marker_at(marker, (x + length / 2, y), &shown))
            .map_err(plot_err)?;
    }
    Ok(())
}
