//! The heat map of a two-axis sweep (`rel_max_map.svg`): one cell per
//! point, labelled at the cell centres, coloured by rel_max (percent of the
//! peak angle, logarithmic) on a viridis-like scale, which has no grey,
//! black or white; the contour at the base case's agreement between the
//! cells on either side of it; a colour bar below the map; and the cells
//! that have no value apart from every colour: a failed point white with a
//! dark red cross, a point without rel_max white with an orange ring, each
//! in the legend.

use super::axis_names::XAxis;
use super::table::{Table, levels};
use crate::plot::layout::{self, Area, Axes, Entry, Fit, mesh, text_width, with_legend};
use crate::plot::style::{
    AGREEMENT, FAILED, FAILED_LABEL, Look, Marker, ORANGE, TEXT_PX, marker_at, text,
};
use crate::plot::{agreement_label, canvas, checked_log_range, plot_err, short};
use anyhow::Result;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The viridis scale at nine evenly spaced points, dark blue-violet to
/// yellow.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// The scale's colour at `t` in [0, 1] (clamped), linearly between its
/// points.
fn viridis(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: u8, q: u8| (f64::from(p) + f * (f64::from(q) - f64::from(p))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// What a cell shows.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Cell {
    /// rel_max (percent).
    Value(f64),
    /// The point failed.
    Failed,
    /// The point ran but has no rel_max (no solution by the method).
    NoValue,
    /// No point at these levels.
    Empty,
}

/// The look of a cell whose point ran without a rel_max.
const NO_VALUE: Look = Look::marks(ORANGE, Marker::Ring);

/// A heat map to draw: column `z` of `table` over the levels of the axes
/// `x` and `y`.
pub(super) struct Map<'a> {
    pub(super) table: &'a Table,
    pub(super) x: &'a XAxis,
    pub(super) y: &'a XAxis,
    pub(super) z: usize,
    pub(super) title: String,
    pub(super) agreement_percent: f64,
}

/// The cells of `map`, `[x level][y level]`, with the levels (as drawn).
fn cells(map: &Map<'_>) -> (Vec<f64>, Vec<f64>, Vec<Vec<Cell>>) {
    let t = map.table;
    let drawn = |axis: &XAxis| -> Vec<f64> {
        levels(t, axis.col)
            .into_iter()
            .map(|v| v / axis.divisor)
            .collect()
    };
    let (xs, ys) = (drawn(map.x), drawn(map.y));
    let index = |v: &[f64], x: f64| v.iter().position(|&u| u == x);
    let mut z = vec![vec![Cell::Empty; ys.len()]; xs.len()];
    for r in &t.rows {
        if let (Some(x), Some(y)) = (map.x.value(t, r), map.y.value(t, r))
            && let (Some(i), Some(j)) = (index(&xs, x), index(&ys, y))
        {
            z[i][j] = if t.failed(r) {
                Cell::Failed
            } else {
                match t.num(r, map.z).map(|v| 100.0 * v) {
                    Some(v) if v > 0.0 => Cell::Value(v),
                    _ => Cell::NoValue,
                }
            };
        }
    }
    (xs, ys, z)
}

/// The decimal logarithms of the lowest and highest values, or about the
/// agreement when no cell has one.
fn log_span(z: &[Vec<Cell>], agreement: f64) -> (f64, f64) {
    let logs = z.iter().flatten().filter_map(|c| match c {
        Cell::Value(v) => Some(v.log10()),
        _ => None,
    });
    let (lo, hi) = logs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if lo.is_finite() {
        // At least a factor 1.5 either side of a single value.
        if hi - lo < 0.2 {
            (lo - 0.18, hi + 0.18)
        } else {
            (lo, hi)
        }
    } else {
        let a = agreement.log10();
        (a - 1.0, a + 1.0)
    }
}

/// The height of the colour bar's strip below the map (px).
const BAR_STRIP: u32 = 110;
/// The height of the map's chart (px).
const MAP_HEIGHT: u32 = 470;

/// The heat map (module docs): the SVG text.
pub(super) fn heat_map(map: &Map<'_>) -> Result<String> {
    let (xs, ys, z) = cells(map);
    let (lo, hi) = log_span(&z, map.agreement_percent);
    let mut legend = vec![Entry::new(
        format!("{} contour", agreement_label(map.agreement_percent)),
        AGREEMENT.width(3),
    )];
    let has = |c: Cell| z.iter().flatten().any(|d| *d == c);
    if has(Cell::Failed) {
        legend.push(Entry::new(FAILED_LABEL, FAILED));
    }
    if has(Cell::NoValue) {
        legend.push(Entry::new("no rel_max (no solution there)", NO_VALUE));
    }
    let height = layout::title_height(&map.title)
        + MAP_HEIGHT
        + BAR_STRIP
        + layout::legend_height(&legend, crate::plot::WIDTH);
    canvas(height, &map.title, |body| {
        let rest = with_legend(body, &legend)?;
        let (chart_area, bar_area) = rest.split_vertically(MAP_HEIGHT);
        let y_labels: Vec<String> = ys.iter().map(short).collect();
        let descs = [map.x.label.as_str(), map.y.label.as_str()];
        let axes = Axes::new(
            crate::plot::WIDTH,
            Fit::Height(MAP_HEIGHT),
            descs,
            &y_labels,
        );
        draw_map(
            &chart_area,
            &axes,
            (&xs, &ys),
            &z,
            (lo, hi),
            map.agreement_percent,
        )?;
        colour_bar(&bar_area, axes.y_area, (lo, hi), map.agreement_percent)
    })
}

/// Every `stride`-th level's label, so that labels of `widest` px (along
/// the axis) stay apart over `cells` cells of `room` px in all.
fn stride(widest: u32, cells: usize, room: u32) -> usize {
    let cell = f64::from(room) / cells.max(1) as f64;
    ((f64::from(widest + 12) / cell).ceil() as usize).max(1)
}

/// The map's chart: cells, their labels, the agreement's contour.
fn draw_map(
    area: &Area<'_>,
    axes: &Axes,
    (xs, ys): (&[f64], &[f64]),
    z: &[Vec<Cell>],
    (lo, hi): (f64, f64),
    agreement: f64,
) -> Result<()> {
    let (nx, ny) = (xs.len(), ys.len());
    let cells = |n: usize| -0.5..n.max(1) as f64 - 0.5;
    let mut chart = axes.chart(area, cells(nx), cells(ny))?;
    let plot = chart.plotting_area().dim_in_pixel();
    let widest = xs.iter().map(|v| text_width(&short(v), TEXT_PX)).max();
    let (sx, sy) = (
        stride(widest.unwrap_or(0), nx, plot.0),
        stride(TEXT_PX, ny, plot.1),
    );
    // Cell i spans i - 0.5 to i + 0.5: a label only at a centre.
    let fmt = |v: &[f64], every: usize, t: &f64| {
        let i = t.round();
        if (t - i).abs() > 1e-6 || i < 0.0 || !(i as usize).is_multiple_of(every) {
            return String::new();
        }
        v.get(i as usize).map_or(String::new(), short)
    };
    mesh(&mut chart)
        .disable_mesh()
        .x_labels(nx.max(2))
        .y_labels(ny.max(2))
        .x_label_formatter(&|t| fmt(xs, sx, t))
        .y_label_formatter(&|t| fmt(ys, sy, t))
        .draw()
        .map_err(plot_err)?;
    let span = (hi - lo).max(1e-9);
    let colour = |v: f64| viridis((v.log10() - lo) / span);
    let cell = |i: usize, j: usize| {
        let (x, y) = (i as f64, j as f64);
        [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)]
    };
    let all = || (0..nx).flat_map(|i| (0..ny).map(move |j| (i, j)));
    chart
        .draw_series(all().map(|(i, j)| {
            let fill = match z[i][j] {
                Cell::Value(v) => colour(v),
                _ => WHITE,
            };
            Rectangle::new(cell(i, j), fill.filled())
        }))
        .map_err(plot_err)?;
    let marked = all().filter_map(|(i, j)| match z[i][j] {
        Cell::Failed => Some((i, j, FAILED)),
        Cell::NoValue => Some((i, j, NO_VALUE)),
        _ => None,
    });
    for (i, j, look) in marked {
        let at = (i as f64, j as f64);
        if let Some(m) = look.marker {
            chart
                .plotting_area()
                .draw(&marker_at(m, at, &look.marker_size(7)))
                .map_err(plot_err)?;
        }
    }
    let edges = contour(z, agreement);
    // White under black, so that the contour shows on every colour.
    for style in [WHITE.stroke_width(6), BLACK.stroke_width(3)] {
        chart
            .draw_series(edges.iter().map(|e| PathElement::new(e.clone(), style)))
            .map_err(plot_err)?;
    }
    Ok(())
}

/// The contour at `agreement` (percent): the cell edges between a value
/// below it and one at or above it.
fn contour(z: &[Vec<Cell>], agreement: f64) -> Vec<Vec<(f64, f64)>> {
    let above = |i: usize, j: usize| match z[i][j] {
        Cell::Value(v) => Some(v >= agreement),
        _ => None,
    };
    let (nx, ny) = (z.len(), z.first().map_or(0, Vec::len));
    let mut edges = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            let (x, y) = (i as f64, j as f64);
            if i + 1 < nx
                && let (Some(a), Some(b)) = (above(i, j), above(i + 1, j))
                && a != b
            {
                edges.push(vec![(x + 0.5, y - 0.5), (x + 0.5, y + 0.5)]);
            }
            if j + 1 < ny
                && let (Some(a), Some(b)) = (above(i, j), above(i, j + 1))
                && a != b
            {
                edges.push(vec![(x - 0.5, y + 0.5), (x + 0.5, y + 0.5)]);
            }
        }
    }
    edges
}

/// A horizontal colour bar under the map, aligned with its plotting area,
/// from 10^lo to 10^hi percent on a logarithmic scale, ticked and labelled
/// below, with the agreement marked.
fn colour_bar(area: &Area<'_>, y_area: u32, (lo, hi): (f64, f64), agreement: f64) -> Result<()> {
    let [_, right, _, left] = layout::MARGINS;
    let (v0, v1) = (10f64.powf(lo), 10f64.powf(hi));
    let mut chart = ChartBuilder::on(area)
        .margin_top(8)
        .margin_bottom(BAR_STRIP - 8 - 24)
        .margin_left(left + y_area)
        .margin_right(right)
        .build_cartesian_2d(checked_log_range(v0, v1)?.log_scale(), 0.0..1.0)
        .map_err(plot_err)?;
    const STEPS: usize = 200;
    let at = |k: usize| 10f64.powf(lo + (hi - lo) * k as f64 / STEPS as f64);
    let span = (hi - lo).max(1e-9);
    chart
        .draw_series((0..STEPS).map(|k| {
            let mid = (at(k) * at(k + 1)).sqrt();
            let fill = viridis((mid.log10() - lo) / span);
            Rectangle::new([(at(k), 0.0), (at(k + 1), 1.0)], fill.filled())
        }))
        .map_err(plot_err)?;
    if (v0..=v1).contains(&agreement) {
        for style in [WHITE.stroke_width(6), BLACK.stroke_width(3)] {
            let line = PathElement::new(vec![(agreement, 0.0), (agreement, 1.0)], style);
            chart.draw_series([line]).map_err(plot_err)?;
        }
    }
    chart
        .draw_series([Rectangle::new(
            [(v0, 0.0), (v1, 1.0)],
            BLACK.stroke_width(1),
        )])
        .map_err(plot_err)?;
    // Ticks and labels below the bar, then what it measures.
    let base = area.get_base_pixel();
    let style = text().pos(Pos::new(HPos::Center, VPos::Top));
    let mut last_right = i32::MIN;
    for v in bar_ticks(lo, hi) {
        let (x, y) = chart.backend_coord(&(v, 0.0));
        let (x, y) = (x - base.0, y - base.1);
        area.draw(&PathElement::new(vec![(x, y), (x, y + 5)], BLACK))
            .map_err(plot_err)?;
        let label = short(&v);
        let half = text_width(&label, TEXT_PX) as i32 / 2;
        if x - half > last_right + 8 {
            area.draw(&Text::new(label, (x, y + 7), style.clone()))
                .map_err(plot_err)?;
            last_right = x + half;
        }
    }
    let (x0, _) = chart.backend_coord(&(v0, 0.0));
    let (x1, y) = chart.backend_coord(&(v1, 0.0));
    area.draw(&Text::new(
        "rel_max, % of the peak angle",
        ((x0 + x1) / 2 - base.0, y - base.1 + 7 + TEXT_PX as i32 + 8),
        style,
    ))
    .map_err(plot_err)?;
    Ok(())
}

/// The colour bar's ticks from 10^lo to 10^hi: the decades, and 2 and 5
/// times each when fewer than three decades show.
fn bar_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let decades: Vec<i32> = ((lo.floor() as i32)..=(hi.ceil() as i32)).collect();
    let within = |v: &f64| (lo - 1e-9..=hi + 1e-9).contains(&v.log10());
    let pure: Vec<f64> = decades
        .iter()
        .map(|&e| 10f64.powi(e))
        .filter(within)
        .collect();
    if pure.len() >= 3 {
        return pure;
    }
    decades
        .iter()
        .flat_map(|&e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e)))
        .filter(within)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scale has no grey, black or white: every colour's channels
    /// differ, and none is near black or white.
    #[test]
    fn the_colour_scale_has_no_grey_black_or_white() {
        for k in 0..=100 {
            let RGBColor(r, g, b) = viridis(f64::from(k) / 100.0);
            let (hi, lo) = (r.max(g).max(b), r.min(g).min(b));
            assert!(hi - lo > 60, "{k}: ({r}, {g}, {b}) is greyish");
            assert!(hi > 80 && lo < 200, "{k}: ({r}, {g}, {b})");
        }
        assert_eq!(viridis(f64::NAN), viridis(0.0));
    }
}
