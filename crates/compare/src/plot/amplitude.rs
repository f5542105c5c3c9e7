//! The figures of the quasi-linear theory's amplitudes (docs/model.md §23):
//! the amplitude plane, K2 against K1, with the theory's path, the 6-DOF's
//! arm sizes from windowed fits, the equilibria with their stability and a
//! few flow lines of the amplitude equations; and the arm sizes against
//! time with the 6-DOF's total angle, whose envelope they bound.

use super::{COLORS, Frame, plot_err};
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use anyhow::{Result, anyhow};
use plotters::prelude::*;
use tricyclic::amplitude::AmplitudeRun;
use tricyclic::budget;

/// The flow lines' starts, as fractions of the plane's window in K1 and K2.
const FLOW_STARTS: [(f64, f64); 10] = [
    (0.05, 0.3),
    (0.05, 0.9),
    (0.3, 0.05),
    (0.9, 0.05),
    (0.3, 0.3),
    (0.6, 0.6),
    (0.9, 0.9),
    (0.3, 0.9),
    (0.9, 0.3),
    (0.6, 0.15),
];

/// Steps of each flow line.
const FLOW_STEPS: usize = 400;

/// The grey of the flow lines and of the 6-DOF's total angle.
const GREY: RGBColor = RGBColor(170, 170, 170);

/// The colour and the legend of an equilibrium of `stability`.
fn point_style(stability: &str) -> (RGBColor, bool) {
    match stability {
        "stable" => (COLORS[2], true),
        "unstable" => (COLORS[1], false),
        "saddle" => (COLORS[4], true),
        _ => (BLACK, false),
    }
}

/// The amplitude plane of `summary`'s case (module docs). `run` is the
/// theory's run of the amplitude equations.
pub(crate) fn plane(
    cmp: &Comparison<'_>,
    summary: &CaseSummary,
    run: &AmplitudeRun,
) -> Result<String> {
    let report = summary
        .amplitude_plane
        .as_ref()
        .ok_or_else(|| anyhow!("the case has no amplitude plane"))?;
    let plane = report.end.as_ref().unwrap_or(&report.launch);
    let path: Vec<(f64, f64)> = run
        .arms
        .iter()
        .map(|a| (a.k1_rad.to_degrees(), a.k2_rad.to_degrees()))
        .collect();
    let windows: Vec<(f64, f64)> = summary
        .mode_windows_6dof
        .iter()
        .map(|w| (w.k1_deg.unwrap_or(0.0), w.k2_deg.unwrap_or(0.0)))
        .collect();
    // The window: the path, the fits and the equilibria inside the plane
    // examined, with room around them.
    let extent = path
        .iter()
        .chain(&windows)
        .map(|&(a, b)| a.max(b))
        .chain(
            plane
                .critical_points
                .iter()
                .map(|p| p.k1_deg.max(p.k2_deg))
                .filter(|&k| k < plane.k_max_deg),
        )
        .filter(|k| k.is_finite())
        .fold(0.0_f64, f64::max);
    let r = (1.2 * extent).min(plane.k_max_deg).max(1e-6);
    // Flow lines at the launch conditions (the end's where they vary).
    let t = cmp.case.theory();
    let state = if report.end.is_some() {
        run.end
    } else {
        t.launch_state()
    };
    let rates = [summary.theory.lambda1_per_s, summary.theory.lambda2_per_s];
    let fastest = rates.iter().fold(0.0_f64, |m, l| m.max(l.abs())).max(1e-3);
    let starts: Vec<(f64, f64)> = FLOW_STARTS
        .iter()
        .map(|&(a, b)| ((a * r).to_radians(), (b * r).to_radians()))
        .collect();
    let flow = budget::amplitude_flow(
        t,
        &state,
        &starts,
        0.1 / fastest,
        FLOW_STEPS,
        (2.0 * r).to_radians(),
    )
    .unwrap_or_default();
    let title = format!("{}: the amplitude plane", cmp.case.name());
    let frame = Frame {
        size: (760, 720),
        title: &title,
        title_px: 22,
        x_desc: "K1, the nutation arm (deg)",
        y_desc: "K2, the precession arm (deg)",
        y_area: 64,
        legend: SeriesLabelPosition::UpperRight,
    };
    frame.draw(0.0..r, 0.0..r, |chart| {
        for (i, line) in flow.iter().enumerate() {
            let pts: Vec<(f64, f64)> = line
                .iter()
                .map(|&(a, b)| (a.to_degrees(), b.to_degrees()))
                .filter(|&(a, b)| a <= r && b <= r)
                .collect();
            let end = pts.last().copied();
            let s = chart
                .draw_series(LineSeries::new(pts, GREY.stroke_width(1)))
                .map_err(plot_err)?;
            if i == 0 {
                s.label("flow of the amplitude equations").legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], GREY.stroke_width(1))
                });
            }
            // A marker at each line's end shows which way it flows.
            if let Some(end) = end {
                chart
                    .draw_series([TriangleMarker::new(end, 4, GREY.filled())])
                    .map_err(plot_err)?;
            }
        }
        chart
            .draw_series(LineSeries::new(path, COLORS[0].stroke_width(2)))
            .map_err(plot_err)?
            .label("theory (amplitude equations)")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], COLORS[0].stroke_width(2))
            });
        if !windows.is_empty() {
            chart
                .draw_series(
                    windows
                        .iter()
                        .map(|&p| Circle::new(p, 4, COLORS[3].stroke_width(2))),
                )
                .map_err(plot_err)?
                .label("6-DOF, windowed fits")
                .legend(|(x, y)| Circle::new((x + 10, y), 4, COLORS[3].stroke_width(2)));
        }
        let mut labelled: Vec<&str> = Vec::new();
        for p in &plane.critical_points {
            if p.k1_deg > r || p.k2_deg > r {
                continue;
            }
            let (color, filled) = point_style(&p.stability);
            let style = if filled {
                color.filled()
            } else {
                color.stroke_width(2)
            };
            let s = chart
                .draw_series([Circle::new((p.k1_deg, p.k2_deg), 7, style)])
                .map_err(plot_err)?;
            if !labelled.contains(&p.stability.as_str()) {
                labelled.push(&p.stability);
                s.label(format!("{} equilibrium", p.stability))
                    .legend(move |(x, y)| Circle::new((x + 10, y), 6, style));
            }
        }
        Ok(())
    })
}

/// The arm sizes against time (module docs): the theory's K1 and K2 and its
/// envelope K1 + K2, |K1 - K2|; the 6-DOF's total angle and its windowed
/// fits' arm sizes.
pub(crate) fn arms(
    cmp: &Comparison<'_>,
    summary: &CaseSummary,
    run: &AmplitudeRun,
) -> Result<String> {
    let deg = f64::to_degrees;
    let k1: Vec<(f64, f64)> = run.arms.iter().map(|a| (a.t_s, deg(a.k1_rad))).collect();
    let k2: Vec<(f64, f64)> = run.arms.iter().map(|a| (a.t_s, deg(a.k2_rad))).collect();
    let outer: Vec<(f64, f64)> = run
        .arms
        .iter()
        .map(|a| (a.t_s, deg(a.k1_rad + a.k2_rad)))
        .collect();
    let inner: Vec<(f64, f64)> = run
        .arms
        .iter()
        .map(|a| (a.t_s, deg((a.k1_rad - a.k2_rad).abs())))
        .collect();
    let total: Vec<(f64, f64)> = cmp
        .times
        .iter()
        .zip(&cmp.truth_xi)
        .map(|(&t, z)| (t, deg(z.norm())))
        .collect();
    let y_max = outer
        .iter()
        .chain(&total)
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-9)
        * 1.08;
    let title = format!("{}: the arms against time", cmp.case.name());
    let frame = Frame {
        size: (900, 520),
        title: &title,
        title_px: 22,
        x_desc: "t (s)",
        y_desc: "angle (deg)",
        y_area: 64,
        legend: SeriesLabelPosition::UpperRight,
    };
    frame.draw(cmp.grid.t0_s()..cmp.grid.t_end_s(), 0.0..y_max, |chart| {
        chart
            .draw_series(LineSeries::new(total, GREY.stroke_width(1)))
            .map_err(plot_err)?
            .label("6-DOF total angle |xi|")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY.stroke_width(1)));
        for (i, (line, name)) in [(outer, "theory K1 + K2"), (inner, "theory |K1 - K2|")]
            .into_iter()
            .enumerate()
        {
            let s = chart
                .draw_series(DashedLineSeries::new(line, 6, 4, COLORS[0].stroke_width(1)))
                .map_err(plot_err)?;
            if i == 0 {
                s.label(format!("{name}, the envelope")).legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], COLORS[0].stroke_width(1))
                });
            }
        }
        for (j, (line, name)) in [(k1, "K1"), (k2, "K2")].into_iter().enumerate() {
            let color = COLORS[1 + j];
            chart
                .draw_series(LineSeries::new(line, color.stroke_width(2)))
                .map_err(plot_err)?
                .label(format!("theory {name}"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            let fits: Vec<(f64, f64)> = summary
                .mode_windows_6dof
                .iter()
                .filter_map(|w| [w.k1_deg, w.k2_deg][j].map(|k| (w.t_s, k)))
                .collect();
            if !fits.is_empty() {
                chart
                    .draw_series(
                        fits.into_iter()
                            .map(|p| Circle::new(p, 4, color.stroke_width(2))),
                    )
                    .map_err(plot_err)?
                    .label(format!("6-DOF {name}, windowed fits"))
                    .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.stroke_width(2)));
            }
        }
        Ok(())
    })
}
