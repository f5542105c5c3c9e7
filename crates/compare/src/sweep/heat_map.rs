//! The heat map of a two-axis sweep (`rel_max_map.svg`): one cell per point,
//! labelled at the cell centres, the 1.5 % contour between the cells on
//! either side of it, and a colour bar in rel_max values.

use super::table::{REPORT_AGREEMENT, Table, levels};
use crate::plot::{checked_log_range, plot_err};
use crate::plot::{percent, short};
use anyhow::Result;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Blue (small error) to red (large), for `t` in [0, 1].
fn ramp(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    RGBColor(
        (40.0 + 215.0 * t) as u8,
        (90.0 + 60.0 * (1.0 - (2.0 * t - 1.0).abs())) as u8,
        (255.0 * (1.0 - t)) as u8,
    )
}

/// The heat map of column `zc` over the levels of columns `xc` and `yc`,
/// one cell per point (labelled at the cell centres), with the 1.5 % contour
/// and a colour bar in rel_max values.
pub(super) fn heat_map(
    table: &Table,
    xc: usize,
    yc: usize,
    zc: usize,
    label: &str,
) -> Result<String> {
    let (xs, ys) = (levels(table, xc), levels(table, yc));
    let index = |v: &[f64], x: f64| v.iter().position(|&u| u == x);
    let mut z = vec![vec![None; ys.len()]; xs.len()];
    for r in &table.rows {
        if let (Some(x), Some(y)) = (table.num(r, xc), table.num(r, yc))
            && let (Some(i), Some(j)) = (index(&xs, x), index(&ys, y))
        {
            z[i][j] = table.num(r, zc).filter(|v| *v > 0.0);
        }
    }
    let logs: Vec<f64> = z.iter().flatten().flatten().map(|v| v.log10()).collect();
    let (mut lo, mut hi) = logs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if logs.is_empty() {
        (lo, hi) = (REPORT_AGREEMENT.log10(), REPORT_AGREEMENT.log10());
    }
    let span = (hi - lo).max(1e-9);
    let colour = |v: f64| ramp((v.log10() - lo) / span);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (920, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (main, bar) = root.split_horizontally(800);
        let (nx, ny) = (xs.len(), ys.len());
        let mut chart = ChartBuilder::on(&main)
            .caption(
                format!("{label} rel_max, with the 1.5 % contour in black"),
                ("sans-serif", 18),
            )
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
            .map_err(plot_err)?;
        // Cell i spans i - 0.5 to i + 0.5: a label only at a centre.
        let fmt = |v: &[f64], t: &f64| {
            let i = t.round();
            if (t - i).abs() > 1e-6 || i < 0.0 {
                return String::new();
            }
            v.get(i as usize).map_or(String::new(), short)
        };
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(nx.clamp(2, 10))
            .y_labels(ny.clamp(2, 16))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .x_desc(table.header[xc].as_str())
            .y_desc(table.header[yc].as_str())
            .x_label_formatter(&|t| fmt(&xs, t))
            .y_label_formatter(&|t| fmt(&ys, t))
            .draw()
            .map_err(plot_err)?;
        let cell = |i: usize, j: usize| {
            let (x, y) = (i as f64, j as f64);
            [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)]
        };
        let cells = (0..nx).flat_map(|i| (0..ny).map(move |j| (i, j)));
        chart
            .draw_series(cells.map(|(i, j)| {
                let fill = z[i][j].map_or(RGBColor(200, 200, 200), colour);
                Rectangle::new(cell(i, j), fill.filled())
            }))
            .map_err(plot_err)?;
        // The contour: cell edges between a value below and one at or above 1.5 %.
        let above = |i: usize, j: usize| z[i][j].map(|v| v >= REPORT_AGREEMENT);
        let mut edges = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                let [(x0, y0), (x1, y1)] = cell(i, j);
                if i + 1 < nx
                    && let (Some(a), Some(b)) = (above(i, j), above(i + 1, j))
                    && a != b
                {
                    edges.push(vec![(x1, y0), (x1, y1)]);
                }
                if j + 1 < ny
                    && let (Some(a), Some(b)) = (above(i, j), above(i, j + 1))
                    && a != b
                {
                    edges.push(vec![(x0, y1), (x1, y1)]);
                }
            }
        }
        chart
            .draw_series(
                edges
                    .into_iter()
                    .map(|e| PathElement::new(e, BLACK.stroke_width(3))),
            )
            .map_err(plot_err)?;
        colour_bar(&bar, lo, hi, &colour)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// A vertical colour bar from 10^lo to 10^hi on a logarithmic scale,
/// labelled in rel_max values (percent), with the 1.5 % mark.
fn colour_bar(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    lo: f64,
    hi: f64,
    colour: &dyn Fn(f64) -> RGBColor,
) -> Result<()> {
    // A bar of at least a factor 1.5 either side of a single value.
    let (lo, hi) = if hi - lo < 0.2 {
        (lo - 0.18, hi + 0.18)
    } else {
        (lo, hi)
    };
    let (v0, v1) = (10f64.powf(lo), 10f64.powf(hi));
    let mut chart = ChartBuilder::on(area)
        .margin_top(50)
        .margin_bottom(60)
        .margin_left(8)
        .margin_right(72)
        .build_cartesian_2d(0.0..1.0, checked_log_range(v0, v1)?.log_scale())
        .map_err(plot_err)?;
    const STEPS: usize = 200;
    let at = |k: usize| 10f64.powf(lo + (hi - lo) * k as f64 / STEPS as f64);
    chart
        .draw_series((0..STEPS).map(|k| {
            let mid = (at(k) * at(k + 1)).sqrt();
            Rectangle::new([(0.0, at(k)), (1.0, at(k + 1))], colour(mid).filled())
        }))
        .map_err(plot_err)?;
    if (v0..=v1).contains(&REPORT_AGREEMENT) {
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, REPORT_AGREEMENT), (1.0, REPORT_AGREEMENT)],
                BLACK.stroke_width(3),
            ))
            .map_err(plot_err)?;
    }
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(0.0, v0), (1.0, v1)],
            BLACK.stroke_width(1),
        )))
        .map_err(plot_err)?;
    // Ticks and labels right of the bar, all left-aligned.
    let base = area.get_base_pixel();
    let style = ("sans-serif", 14)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for v in bar_ticks(lo, hi) {
        let (x, y) = chart.backend_coord(&(1.0, v));
        let (x, y) = (x - base.0, y - base.1);
        area.draw(&PathElement::new(vec![(x, y), (x + 5, y)], BLACK))
            .map_err(plot_err)?;
        area.draw(&Text::new(percent(&v), (x + 8, y), style.clone()))
            .map_err(plot_err)?;
    }
    let (x, y) = chart.backend_coord(&(0.0, v1));
    area.draw(&Text::new(
        "rel_max",
        (x - base.0, y - base.1 - 22),
        ("sans-serif", 15).into_font().color(&BLACK),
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
