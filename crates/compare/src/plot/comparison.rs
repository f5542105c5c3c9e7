//! The figures of one compared case: alpha against beta (the report's
//! Figures 5 and 6), the error history and the error budget. They read the
//! comparison's histories; the 6-DOF's lines are drawn from its run on a
//! finer grid ([`Comparison::fine_run`], docs/model.md §16), computed once
//! by the caller for both figures. The errors are drawn in percent of the
//! 6-DOF's peak angle (rel_max's measure), against the case's agreement.

use super::layout::{self, Axes, Entry, Fit, mesh, with_legend};
use super::style::{self, AGREEMENT, BLUE, Look, Marker, SIXDOF, method_look};
use super::{
    Curve, Frame, Shape, TIME_DESC, agreement_label, canvas, decade_range, deg, level, plot_err,
    short, square_window,
};
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use anyhow::Result;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use tricyclic::{Method, TimeGrid};

/// The vertical axis of an error in percent of the peak angle.
pub(crate) const PERCENT_DESC: &str = "error, % of the peak angle";

/// The largest |xi| below which a motion has no peak to measure against
/// (rad), as rel_max's rounding.
const XI_ROUNDING_RAD: f64 = 1e-12;

/// alpha (vertical) against beta (horizontal): the theory as markers at the
/// grid points, the 6-DOF as a solid line, equal scales, degrees.
pub(crate) fn alpha_beta(cmp: &Comparison<'_>, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let theory: Vec<(f64, f64)> = cmp.chosen().xi.iter().map(|&z| deg(z)).collect();
    let line: Vec<(f64, f64)> = fine.1.samples.iter().map(|s| deg(s.xi)).collect();
    let (xr, yr) = square_window(theory.iter().chain(&line).copied());
    let theory_label = format!("theory ({}), every {} s", cmp.method, cmp.grid.dt_s());
    let curves = vec![
        Curve::new("6-DOF", SIXDOF, line),
        Curve::new(theory_label, method_look(cmp.method).without_line(), theory),
    ];
    Frame::alpha_beta(cmp.case.name()).draw(xr, yr, curves)
}

/// err = |xi_theory - xi_6| against time, one line per method, on the
/// finer grid of the 6-DOF line, in percent of the 6-DOF's peak angle,
/// with the case's agreement; in degrees for a motion with no peak.
pub(crate) fn error(cmp: &Comparison<'_>, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let (grid, run) = fine;
    let peak = cmp.truth_xi.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let percent = peak > XI_ROUNDING_RAD;
    let scale = if percent {
        100.0 / peak
    } else {
        1f64.to_degrees()
    };
    let mut curves: Vec<Curve> = Vec::new();
    for m in Method::ALL {
        if let Some(Ok(h)) = cmp.methods.get(&m) {
            let mut pts = Vec::with_capacity(grid.len());
            h.solution.for_each_on_grid(grid, |k, z| {
                pts.push((grid.time(k), scale * (z - run.samples[k].xi).norm()))
            });
            curves.push(Curve::dense(m.name(), method_look(m), pts));
        }
    }
    let largest = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.1))
        .filter(|e| e.is_finite())
        .fold(0.0_f64, f64::max);
    let t = grid.t0_s()..grid.t_end_s();
    let agreement = cmp.case.agreement_percent();
    let y_max = if percent {
        curves.push(level(agreement_label(agreement), AGREEMENT, &t, agreement));
        largest.max(agreement)
    } else {
        largest
    };
    let frame = Frame {
        title: cmp.case.name(),
        x_desc: TIME_DESC,
        y_desc: if percent { PERCENT_DESC } else { "error (deg)" },
        shape: Shape::Wide,
    };
    frame.draw(t, 0.0..y_max.max(1e-12) * 1.08, curves)
}

/// The look of the error budget's bars.
const BAR: Look = Look::marks(BLUE, Marker::Square).marker_size(8);

/// The error budget (docs/model.md §17, §18): the cumulative rel_max (%)
/// of the report's theory and of each term added to it, as horizontal bars
/// on a logarithmic scale, with the case's agreement `agreement_percent`
/// marked. Steps without a defined rel_max have no bar.
pub(crate) fn error_budget(summary: &CaseSummary, agreement_percent: f64) -> Result<String> {
    let names: Vec<String> = summary
        .error_budget
        .iter()
        .enumerate()
        .map(|(i, b)| {
            if i == 0 {
                "report's theory".to_owned()
            } else {
                format!("+ {}", b.step.name())
            }
        })
        .collect();
    let bars: Vec<(usize, f64)> = summary
        .error_budget
        .iter()
        .enumerate()
        .filter_map(|(i, b)| b.rel_max.map(|v| (i, 100.0 * v)).filter(|(_, v)| *v > 0.0))
        .collect();
    let (lo, hi) = bars
        .iter()
        .fold((agreement_percent, agreement_percent), |(a, b), &(_, v)| {
            (a.min(v), b.max(v))
        });
    let x = decade_range(lo, hi)?;
    let n = names.len().max(1);
    let legend = [
        Entry::new("rel_max with the terms down to the bar", BAR),
        Entry::new(agreement_label(agreement_percent), AGREEMENT),
    ];
    let axes = Axes::new(
        super::WIDTH,
        Fit::Height(90 + 44 * n as u32),
        [PERCENT_DESC, ""],
        &names,
    );
    let height = layout::title_height(&summary.case)
        + axes.height
        + layout::legend_height(&legend, super::WIDTH);
    canvas(height, &summary.case, |body| {
        let area = with_legend(body, &legend)?;
        let mut chart = axes.chart(&area, x.clone().log_scale(), -0.5..n as f64 - 0.5)?;
        // Step i's bar is at n - 1 - i, the report's theory on top.
        let row = |i: usize| (n - 1 - i) as f64;
        let label = |y: &f64| {
            let k = y.round();
            if (y - k).abs() > 1e-6 || k < 0.0 {
                return String::new();
            }
            (n - 1)
                .checked_sub(k as usize)
                .and_then(|i| names.get(i))
                .cloned()
                .unwrap_or_default()
        };
        mesh(&mut chart)
            .disable_y_mesh()
            // Ticks at every half row: the rows' own are labelled.
            .y_labels(2 * n + 1)
            .x_label_formatter(&short)
            .y_label_formatter(&label)
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(bars.iter().map(|&(i, v)| {
                let y = row(i);
                Rectangle::new([(x.start, y - 0.3), (v, y + 0.3)], BAR.color.filled())
            }))
            .map_err(plot_err)?;
        // Each bar's value as text: beyond its end where it fits, else
        // inside it, in white.
        let right = chart.plotting_area().get_pixel_range().0.end;
        let placed: Vec<(f64, f64, String, bool)> = bars
            .iter()
            .map(|&(i, v)| {
                let value = format!("{}%", short(&v));
                let end = chart.backend_coord(&(v, row(i))).0;
                let width = (0.6 * f64::from(style::TEXT_PX) * value.len() as f64).ceil() as i32;
                (v, row(i), value, end + 8 + width <= right)
            })
            .collect();
        chart
            .draw_series(placed.into_iter().map(|(v, y, value, beyond)| {
                let (dx, anchor, color) = if beyond {
                    (8, HPos::Left, &BLACK)
                } else {
                    (-8, HPos::Right, &WHITE)
                };
                let font = style::text()
                    .color(color)
                    .pos(Pos::new(anchor, VPos::Center));
                EmptyElement::at((v, y)) + Text::new(value, (dx, 0), font)
            }))
            .map_err(plot_err)?;
        let line = Curve::new(
            "",
            AGREEMENT,
            vec![
                (agreement_percent, -0.5),
                (agreement_percent, n as f64 - 0.5),
            ],
        );
        style::draw_curve(&mut chart, &line)
    })
}

/// alpha against beta for a reference comparison: the theory as a line from
/// t = 0 to the history's last time, the reference (the truth here) as
/// markers.
pub(crate) fn reference_alpha_beta(rc: &Comparison<'_>) -> Result<String> {
    let t_last = rc.times.last().copied().unwrap_or(0.0);
    let n = 2000;
    let sol = rc.solution();
    let line: Vec<(f64, f64)> = (0..=n)
        .map(|k| deg(sol.xi(t_last * k as f64 / n as f64)))
        .collect();
    let marks: Vec<(f64, f64)> = rc.truth_xi.iter().map(|&z| deg(z)).collect();
    let (xr, yr) = square_window(line.iter().chain(&marks).copied());
    let curves = vec![
        Curve::new("reference", Look::marks(BLUE, Marker::Dot), marks),
        Curve::dense(
            format!("theory ({})", rc.method),
            method_look(rc.method),
            line,
        ),
    ];
    Frame::alpha_beta(rc.case.name()).draw(xr, yr, curves)
}
