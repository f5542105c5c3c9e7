//! The layout every figure shares: a canvas [`WIDTH`] wide, its title on
//! top (broken into lines that fit), its chart or panels, and each legend
//! below its chart, never over the data, one or two columns of entries,
//! each a glyph drawn from the curve's own [`Look`]. A chart's axis
//! descriptions ([`Axes`]) are broken into lines that fit beside its
//! plotting area too, and its label areas sized to hold them and the tick
//! labels; text widths are estimated generously ([`text_width`]), since the
//! SVG leaves the typeface to the viewer.

use super::plot_err;
use super::style::{Curve, Look, TEXT_PX, TITLE_PX, WIDTH, draw_glyph, font, text};
use super::ticks::TickFormat;
use anyhow::Result;
use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::coord::ranged1d::AsRangedCoord;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// A part of a canvas, in pixels.
pub(crate) type Area<'s> = DrawingArea<SVGBackend<'s>, Shift>;

/// The estimated width (px) of `text` at `px`: 0.6 of the size a character,
/// a generous average for sans-serif faces (the SVG leaves the face to the
/// viewer), so that what is laid out to fit does.
pub(crate) fn text_width(text: &str, px: u32) -> u32 {
    (text.chars().count() as f64 * 0.6 * f64::from(px)).ceil() as u32
}

/// The words of `text` at its spaces, a bracketed group such as a unit,
/// `(per rad^3)`, kept as one.
fn words(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut depth = 0usize;
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        match out.last_mut() {
            Some(last) if depth > 0 => {
                last.push(' ');
                last.push_str(word);
            }
            _ => out.push(word.to_owned()),
        }
        depth = (depth + word.matches('(').count()).saturating_sub(word.matches(')').count());
    }
    out
}

/// `text` broken at spaces into lines of at most `width` px at `px` (a
/// word or bracketed group longer than that is a line of its own).
pub(crate) fn wrap(text: &str, px: u32, width: u32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in words(text) {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line} {word}"), px) <= width => {
                line.push(' ');
                line.push_str(&word);
            }
            _ => lines.push(word),
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_wraps_at_spaces_keeping_brackets_whole() {
        let label = "spin over the nutation frequency, p/ω1 (ω1 = 6.38 rad/s)";
        let lines = wrap(label, 20, 500);
        assert_eq!(
            lines,
            [
                "spin over the nutation frequency, p/ω1",
                "(ω1 = 6.38 rad/s)"
            ]
        );
        assert_eq!(wrap("a  b", 20, 500), ["a b"]);
        assert!(wrap("", 20, 500).is_empty());
        assert_eq!(wrap("x (unclosed y", 20, 10), ["x", "(unclosed y"]);
    }
}

/// The height of a line of text of `px`.
const fn line_height(px: u32) -> u32 {
    px + 8
}

/// The room around a title, a legend and the canvas's edge (px).
const PAD: u32 = 10;

/// The height a title of `title` takes at the top of a canvas (0 without
/// one).
pub(crate) fn title_height(title: &str) -> u32 {
    wrapped_height(title, TITLE_PX)
}

/// The height `text` takes as lines of `px` across the canvas, as
/// [`titled`] draws it (0 for no text).
pub(crate) fn wrapped_height(text: &str, px: u32) -> u32 {
    let lines = wrap(text, px, WIDTH - 2 * PAD).len() as u32;
    if lines == 0 {
        0
    } else {
        lines * line_height(px) + PAD
    }
}

/// Draws `title` (lines of `px`) centred at the top of `area`, and returns
/// the area below it.
pub(crate) fn titled<'s>(area: &Area<'s>, title: &str, px: u32) -> Result<Area<'s>> {
    let (width, _) = area.dim_in_pixel();
    let lines = wrap(title, px, width.saturating_sub(2 * PAD));
    if lines.is_empty() {
        return Ok(area.clone());
    }
    let style = font(px).pos(Pos::new(HPos::Center, VPos::Top));
    for (k, line) in lines.iter().enumerate() {
        let y = PAD / 2 + k as u32 * line_height(px);
        area.draw(&Text::new(
            line.as_str(),
            (width as i32 / 2, y as i32),
            style.clone(),
        ))
        .map_err(plot_err)?;
    }
    let used = lines.len() as u32 * line_height(px) + PAD;
    Ok(area.split_vertically(used).1)
}

/// One entry of a legend: a label and the look of its glyph.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry {
    pub(crate) label: String,
    pub(crate) look: Look,
}

impl Entry {
    pub(crate) fn new(label: impl Into<String>, look: Look) -> Self {
        Self {
            label: label.into(),
            look,
        }
    }
}

/// The legend of `curves`: one entry per label, in order; those without a
/// label, or without a point to draw, left out.
pub(crate) fn entries(curves: &[Curve]) -> Vec<Entry> {
    let mut out: Vec<Entry> = Vec::new();
    let drawn = |c: &&Curve| c.points.iter().any(|p| p.0.is_finite() && p.1.is_finite());
    for c in curves.iter().filter(|c| !c.label.is_empty()).filter(drawn) {
        if !out.iter().any(|e| e.label == c.label) {
            out.push(Entry::new(c.label.clone(), c.look));
        }
    }
    out
}

/// The length of a legend's glyph (px).
const GLYPH: u32 = 40;
/// The gap between a glyph and its label (px).
const GAP: u32 = 8;

/// Where each entry of a legend goes: (column, first line), in lines from
/// the legend's top, and its label's lines.
struct LegendLayout {
    columns: u32,
    places: Vec<(u32, u32, Vec<String>)>,
    lines: u32,
}

/// Lays out `entries` across `width`: two columns when every label fits
/// on one line of half the width, else one, each label broken into lines.
fn layout(entries: &[Entry], width: u32) -> LegendLayout {
    let inner = width.saturating_sub(2 * PAD);
    let label_room = |columns: u32| (inner / columns).saturating_sub(GLYPH + 2 * GAP);
    let fits = |columns: u32| {
        entries
            .iter()
            .all(|e| text_width(&e.label, TEXT_PX) <= label_room(columns))
    };
    let columns = if entries.len() > 1 && fits(2) { 2 } else { 1 };
    let mut places = Vec::with_capacity(entries.len());
    let mut line = 0;
    for row in entries.chunks(columns as usize) {
        let wrapped: Vec<Vec<String>> = row
            .iter()
            .map(|e| wrap(&e.label, TEXT_PX, label_room(columns)))
            .collect();
        let tallest = wrapped.iter().map(Vec::len).max().unwrap_or(1).max(1) as u32;
        for (column, lines) in wrapped.into_iter().enumerate() {
            places.push((column as u32, line, lines));
        }
        line += tallest;
    }
    LegendLayout {
        columns,
        places,
        lines: line,
    }
}

/// The height a legend of `entries` takes below a chart `width` wide (0
/// without entries).
pub(crate) fn legend_height(entries: &[Entry], width: u32) -> u32 {
    if entries.is_empty() {
        return 0;
    }
    layout(entries, width).lines * line_height(TEXT_PX) + 2 * PAD
}

/// Draws the legend of `entries` at the bottom of `area` (framed, below
/// the chart), and returns the area above it.
pub(crate) fn with_legend<'s>(area: &Area<'s>, entries: &[Entry]) -> Result<Area<'s>> {
    if entries.is_empty() {
        return Ok(area.clone());
    }
    let (width, height) = area.dim_in_pixel();
    let used = legend_height(entries, width);
    let (above, legend) = area.split_vertically(height.saturating_sub(used));
    let plan = layout(entries, width);
    let column_width = width.saturating_sub(2 * PAD) / plan.columns;
    let style = text().pos(Pos::new(HPos::Left, VPos::Center));
    let row = line_height(TEXT_PX) as i32;
    let frame_bottom = used as i32 - PAD as i32 / 2;
    legend
        .draw(&Rectangle::new(
            [
                (PAD as i32 / 2, PAD as i32 / 2),
                (width as i32 - PAD as i32 / 2, frame_bottom),
            ],
            BLACK.mix(0.4).stroke_width(1),
        ))
        .map_err(plot_err)?;
    for (entry, (column, first, lines)) in entries.iter().zip(&plan.places) {
        let x = (PAD + column * column_width + GAP) as i32;
        let y = PAD as i32 + *first as i32 * row + row / 2;
        draw_glyph(&legend, entry.look, (x, y), GLYPH as i32)?;
        for (k, line) in lines.iter().enumerate() {
            let at = (x + (GLYPH + GAP) as i32, y + k as i32 * row);
            legend
                .draw(&Text::new(line.as_str(), at, style.clone()))
                .map_err(plot_err)?;
        }
    }
    Ok(above)
}

/// A canvas [`WIDTH`] by `height` px, white, with `title` on top; `draw`
/// draws the rest on the area below the title. Returns the SVG text.
pub(crate) fn canvas(
    height: u32,
    title: &str,
    draw: impl FnOnce(&Area<'_>) -> Result<()>,
) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let body = titled(&root, title, TITLE_PX)?;
        draw(&body)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// The margins of a chart in its area (px): top, right, bottom, left. The
/// right one holds half of the last tick label (six characters).
pub(crate) const MARGINS: [u32; 4] = [12, 38, 6, 8];

/// The gap between an axis and its tick labels (px), as plotters leaves it.
const TICK_GAP: u32 = 10;

/// The widest of `labels` at [`TEXT_PX`] (px).
fn widest(labels: &[String]) -> u32 {
    labels
        .iter()
        .map(|l| text_width(l, TEXT_PX))
        .max()
        .unwrap_or(0)
}

/// How a chart's axes are laid out: the descriptions broken into lines
/// that fit beside the plotting area, and the label areas that hold them
/// and the tick labels.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axes {
    x_lines: Vec<String>,
    y_lines: Vec<String>,
    /// The room below the plotting area (px).
    x_area: u32,
    /// The room left of the plotting area (px).
    pub(crate) y_area: u32,
    /// The chart's height, margins and label areas included (px).
    pub(crate) height: u32,
}

/// The size of a chart's plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fit {
    /// Square, across the width given.
    Square,
    /// In a chart of this height (px).
    Height(u32),
}

impl Axes {
    /// The axes of a chart `width` wide, its plotting area as `fit` says,
    /// with the descriptions `descs` (horizontal, vertical) and vertical
    /// tick labels like `y_labels`. Laid out twice: the vertical
    /// description's lines set the plotting area's width, which sets the
    /// horizontal one's lines and so the plotting area's height.
    pub(crate) fn new(width: u32, fit: Fit, descs: [&str; 2], y_labels: &[String]) -> Self {
        let first = Self::with_lines(width, fit, descs, y_labels, 1);
        Self::with_lines(width, fit, descs, y_labels, first.y_lines.len())
    }

    /// The layout when the vertical description takes `y_count` lines.
    fn with_lines(
        width: u32,
        fit: Fit,
        [x_desc, y_desc]: [&str; 2],
        y_labels: &[String],
        y_count: usize,
    ) -> Self {
        let [top, right, bottom, left] = MARGINS;
        let line = line_height(TEXT_PX);
        let y_area = TICK_GAP + widest(y_labels) + 12 + line * y_count as u32;
        let plot_width = width.saturating_sub(left + right + y_area).max(40);
        // Centred under the plotting area, it may reach into the margin.
        let x_lines = wrap(x_desc, TEXT_PX, plot_width + 2 * right - 8);
        let x_area = TICK_GAP + line + 4 + line * x_lines.len() as u32;
        let (plot_height, height) = match fit {
            Fit::Square => (plot_width, plot_width + top + bottom + x_area),
            Fit::Height(h) => (h.saturating_sub(top + bottom + x_area).max(40), h),
        };
        let y_lines = wrap(y_desc, TEXT_PX, plot_height.saturating_sub(8));
        Self {
            x_lines,
            y_lines,
            x_area,
            y_area,
            height,
        }
    }

    /// Builds the chart over `x` by `y` on `area` (as tall as
    /// [`Axes::height`]) and draws the axis descriptions; the caller draws
    /// the mesh (without descriptions) and the rest.
    pub(crate) fn chart<'a, 's, X, Y>(
        &self,
        area: &'a Area<'s>,
        x: X,
        y: Y,
    ) -> Result<Built<'a, 's, X, Y>>
    where
        X: AsRangedCoord,
        Y: AsRangedCoord,
    {
        let [top, right, bottom, left] = MARGINS;
        let chart = ChartBuilder::on(area)
            .margin_top(top)
            .margin_right(right)
            .margin_bottom(bottom)
            .margin_left(left)
            .x_label_area_size(self.x_area)
            .y_label_area_size(self.y_area)
            .build_cartesian_2d(x, y)
            .map_err(plot_err)?;
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let base = area.get_base_pixel();
        let (x0, x1) = (xs.start - base.0, xs.end - base.0);
        let (y0, y1) = (ys.start - base.1, ys.end - base.1);
        let line = line_height(TEXT_PX) as i32;
        let across = text().pos(Pos::new(HPos::Center, VPos::Top));
        let first = y1 + (TICK_GAP + 4) as i32 + line;
        for (k, text) in self.x_lines.iter().enumerate() {
            let at = ((x0 + x1) / 2, first + k as i32 * line);
            area.draw(&Text::new(text.as_str(), at, across.clone()))
                .map_err(plot_err)?;
        }
        let up = text()
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Center, VPos::Top));
        for (k, text) in self.y_lines.iter().enumerate() {
            let at = (left as i32 + 2 + k as i32 * line, (y0 + y1) / 2);
            area.draw(&Text::new(text.as_str(), at, up.clone()))
                .map_err(plot_err)?;
        }
        Ok(chart)
    }
}

/// The chart [`Axes::chart`] builds over `X` by `Y`.
pub(crate) type Built<'a, 's, X, Y> = ChartContext<
    'a,
    SVGBackend<'s>,
    Cartesian2d<<X as AsRangedCoord>::CoordDescType, <Y as AsRangedCoord>::CoordDescType>,
>;

/// The labels of a linear axis over `range` with about five ticks, as
/// [`TickFormat`] writes the ticks plotters chooses.
pub(crate) fn linear_labels(range: &Range<f64>) -> Vec<String> {
    let ticks = TickFormat::new(range.start, range.end, 5);
    let coord: RangedCoordf64 = range.clone().into();
    coord
        .key_points(5)
        .into_iter()
        .map(|v| ticks.label(v))
        .collect()
}

/// The mesh of `chart` with the shared text sizes, about five labels on
/// each axis and faint grid lines; the caller adds the formatters, then
/// draws it (the axis descriptions are [`Axes`]'s).
pub(crate) fn mesh<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
) -> MeshStyle<'a, 'b, X, Y, DB>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut mesh = chart.configure_mesh();
    mesh.label_style(text())
        .x_labels(5)
        .y_labels(5)
        .light_line_style(TRANSPARENT)
        .bold_line_style(BLACK.mix(0.12));
    mesh
}
