//! The figures of one compared case: alpha against beta (the report's
//! Figures 5 and 6) and the error history.

use super::{COLORS, Frame, deg, plot_err, square_window};
use crate::report::comparison::Comparison;
use anyhow::Result;
use plotters::prelude::*;
use tricyclic::{Method, TimeGrid};

/// alpha (vertical) against beta (horizontal): the theory as markers at the
/// grid points, the 6-DOF as a line, equal scales, degrees.
pub fn alpha_beta(cmp: &Comparison, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let theory: Vec<(f64, f64)> = cmp.theory_xi(cmp.solution()).into_iter().map(deg).collect();
    let line: Vec<(f64, f64)> = fine.1.samples.iter().map(|s| deg(s.xi)).collect();
    let (xr, yr) = square_window(theory.iter().chain(&line).copied());
    let title = format!("{}: alpha against beta", cmp.case.name);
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
pub fn error(cmp: &Comparison, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let (grid, run) = fine;
    let mut lines: Vec<(Method, Vec<(f64, f64)>)> = Vec::new();
    for m in Method::ALL {
        if let Some(Ok(sol)) = cmp.solutions.get(&m) {
            let mut pts = Vec::with_capacity(grid.len());
            sol.for_each_on_grid(grid, |k, z| {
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
    let title = format!("{}: |xi_theory - xi_6dof|", cmp.case.name);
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
