//! The figures of one compared case: alpha against beta (the report's
//! Figures 5 and 6), the error history and the error budget. They read the
//! comparison's histories; the 6-DOF's lines are drawn from its run on a
//! finer grid ([`Comparison::fine_run`], docs/model.md §16), computed once
//! by the caller for both figures.

use super::{COLORS, Frame, deg, plot_err, square_window};
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use anyhow::Result;
use plotters::prelude::*;
use tricyclic::{Method, TimeGrid};

/// alpha (vertical) against beta (horizontal): the theory as markers at the
/// grid points, the 6-DOF as a line, equal scales, degrees.
pub(crate) fn alpha_beta(cmp: &Comparison<'_>, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let theory: Vec<(f64, f64)> = cmp.chosen().xi.iter().map(|&z| deg(z)).collect();
    let line: Vec<(f64, f64)> = fine.1.samples.iter().map(|s| deg(s.xi)).collect();
    let (xr, yr) = square_window(theory.iter().chain(&line).copied());
    let title = format!("{}: alpha against beta", cmp.case.name());
    let frame = Frame::alpha_beta(&title, 22);
    frame.draw(xr, yr, |chart| {
        chart
            .draw_series(LineSeries::new(line, COLORS[0].stroke_width(2)))
            .map_err(plot_err)?
            .label("6-DOF")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], COLORS[0].stroke_width(2))
            });
        chart
            .draw_series(
                theory
                    .iter()
                    .map(|&p| Circle::new(p, 4, COLORS[1].filled())),
            )
            .map_err(plot_err)?
            .label(format!(
                "theory ({}) at dt = {} s",
                cmp.method,
                cmp.grid.dt_s()
            ))
            .legend(|(x, y)| Circle::new((x + 10, y), 4, COLORS[1].filled()));
        Ok(())
    })
}

/// err_deg = |xi_theory - xi_6| against time, one line per method, on the
/// finer grid of the 6-DOF line.
pub(crate) fn error(cmp: &Comparison<'_>, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let (grid, run) = fine;
    let mut lines: Vec<(Method, Vec<(f64, f64)>)> = Vec::new();
    for m in Method::ALL {
        if let Some(Ok(h)) = cmp.methods.get(&m) {
            let mut pts = Vec::with_capacity(grid.len());
            h.solution.for_each_on_grid(grid, |k, z| {
                pts.push((grid.time(k), (z - run.samples[k].xi).norm().to_degrees()))
            });
            lines.push((m, pts));
        }
    }
    let y_max = lines
        .iter()
        .flat_map(|(_, p)| p.iter().map(|&(_, e)| e))
        .filter(|e| e.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-12)
        * 1.08;
    let title = format!("{}: |xi_theory - xi_6dof|", cmp.case.name());
    let frame = Frame {
        size: (900, 520),
        title: &title,
        title_px: 22,
        x_desc: "t (s)",
        y_desc: "error (deg)",
        y_area: 72,
        legend: SeriesLabelPosition::UpperLeft,
    };
    frame.draw(grid.t0_s()..grid.t_end_s(), 0.0..y_max, |chart| {
        for (i, (m, pts)) in lines.into_iter().enumerate() {
            let color = COLORS[i % COLORS.len()];
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(plot_err)?
                .label(m.name())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        Ok(())
    })
}

/// The error budget (docs/model.md §17, §18): the cumulative rel_max of the
/// report's theory and of each term added to it, as bars on a logarithmic
/// scale, with the report's 1.5 % marked. Steps without a defined rel_max
/// are left out.
pub(crate) fn error_budget(summary: &CaseSummary) -> Result<String> {
    use super::checked_log_range;
    const REPORT: f64 = 0.015;
    let bars: Vec<(usize, &str, f64)> = summary
        .error_budget
        .iter()
        .enumerate()
        .filter_map(|(i, b)| {
            b.rel_max
                .filter(|v| *v > 0.0)
                .map(|v| (i, b.step.name(), v))
        })
        .collect();
    let names: Vec<&str> = summary.error_budget.iter().map(|b| b.step.name()).collect();
    let (lo, hi) = bars
        .iter()
        .fold((REPORT, REPORT), |(a, b), &(_, _, v)| (a.min(v), b.max(v)));
    let y = checked_log_range(lo / 3.0, hi * 3.0)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("{}: error budget (exact method)", summary.case),
                ("sans-serif", 20),
            )
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(72)
            .build_cartesian_2d(-0.5..names.len() as f64 - 0.5, y.clone().log_scale())
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(names.len())
            .x_label_formatter(&|x| {
                let k = x.round();
                if (x - k).abs() < 1e-6 && k >= 0.0 {
                    match (k as usize, names.get(k as usize)) {
                        (0, Some(n)) => (*n).to_owned(),
                        (_, Some(n)) => format!("+{n}"),
                        _ => String::new(),
                    }
                } else {
                    String::new()
                }
            })
            .y_desc("rel_max, cumulative")
            .y_label_formatter(&|v| super::percent(v))
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(bars.iter().map(|&(i, _, v)| {
                let x = i as f64;
                Rectangle::new([(x - 0.3, y.start), (x + 0.3, v)], COLORS[0].filled())
            }))
            .map_err(plot_err)?;
        chart
            .draw_series(LineSeries::new(
                vec![(-0.5, REPORT), (names.len() as f64 - 0.5, REPORT)],
                BLACK.stroke_width(1),
            ))
            .map_err(plot_err)?
            .label("1.5 % (Vaughn 1968)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        super::legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// alpha against beta for a reference comparison: the theory as a line from
/// t = 0 to the history's last time, the reference as markers.
pub(crate) fn reference_alpha_beta(rc: &Comparison<'_>) -> Result<String> {
    let t_last = rc.times.last().copied().unwrap_or(0.0);
    let n = 2000;
    let sol = rc.solution();
    let line: Vec<(f64, f64)> = (0..=n)
        .map(|k| deg(sol.xi(t_last * k as f64 / n as f64)))
        .collect();
    let marks: Vec<(f64, f64)> = rc.truth_xi.iter().map(|&z| deg(z)).collect();
    let (xr, yr) = square_window(line.iter().chain(&marks).copied());
    let title = format!("{}: theory against the reference", rc.case.name());
    let frame = Frame::alpha_beta(&title, 22);
    frame.draw(xr, yr, |chart| {
        chart
            .draw_series(LineSeries::new(line, COLORS[0].stroke_width(2)))
            .map_err(plot_err)?
            .label(format!("theory ({})", rc.method))
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], COLORS[0].stroke_width(2))
            });
        chart
            .draw_series(marks.iter().map(|&p| Circle::new(p, 4, COLORS[1].filled())))
            .map_err(plot_err)?
            .label("reference")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, COLORS[1].filled()));
        Ok(())
    })
}
