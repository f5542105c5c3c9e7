//! The figure of a fit (`fit --out DIR` writes it as fit.svg): alpha
//! against beta with the data as markers and the fitted motion as a line,
//! and beside it the residual of each angle against time.

use super::{
    COLORS, alpha_beta_panel, checked_range, legend, plot_err, residual_panel, square_window,
};
use crate::report::fit::Fitted;
use anyhow::Result;
use plotters::prelude::*;
use tricyclic::fit::Observation;

/// Points of the fitted line.
const LINE_POINTS: usize = 2000;

/// fit.svg for the history `obs` and its fit.
pub(crate) fn fit(fitted: &Fitted, obs: &[Observation]) -> Result<String> {
    let (report, motion) = (&fitted.report, &fitted.fit);
    let (t0, t1) = (report.t_start_s, report.t_end_s);
    let line: Vec<(f64, f64)> = (0..=LINE_POINTS)
        .map(|k| {
            let z = motion.xi(t0 + (t1 - t0) * k as f64 / LINE_POINTS as f64);
            (z.re.to_degrees(), z.im.to_degrees())
        })
        .collect();
    // A point with one angle is drawn on the fit's other angle.
    let data: Vec<(f64, f64)> = obs
        .iter()
        .map(|o| {
            let z = motion.xi(o.t_s);
            (
                o.beta_rad.unwrap_or(z.re).to_degrees(),
                o.alpha_rad.unwrap_or(z.im).to_degrees(),
            )
        })
        .collect();
    let residual = |pick: fn(&Observation) -> Option<f64>,
                    part: fn(num_complex::Complex64) -> f64| {
        obs.iter()
            .filter_map(|o| Some((o.t_s, (pick(o)? - part(motion.xi(o.t_s))).to_degrees())))
            .collect::<Vec<_>>()
    };
    let alpha_res = residual(|o| o.alpha_rad, |z| z.im);
    let beta_res = residual(|o| o.beta_rad, |z| z.re);
    let (xr, yr) = square_window(data.iter().chain(&line).copied());
    let (xr, yr) = (
        checked_range(xr.start, xr.end)?,
        checked_range(yr.start, yr.end)?,
    );
    let r_max = alpha_res
        .iter()
        .chain(&beta_res)
        .map(|p| p.1.abs())
        .fold(0.0_f64, f64::max)
        .max(1e-12)
        * 1.1;
    let rr = checked_range(-r_max, r_max)?;
    let tr = checked_range(t0, t1)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1320, 660)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let title = format!(
            "{}: fit of {} (residual rms {:.3e} deg)",
            report.case, report.history, report.residual_rms_deg
        );
        let root = root.titled(&title, ("sans-serif", 22)).map_err(plot_err)?;
        let (left, right) = root.split_horizontally(640);
        let mut chart = alpha_beta_panel(&left, xr, yr, ["alpha", "beta"])?;
        chart
            .draw_series(LineSeries::new(line, COLORS[0].stroke_width(2)))
            .map_err(plot_err)?
            .label("fit")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], COLORS[0].stroke_width(2))
            });
        chart
            .draw_series(data.iter().map(|&p| Circle::new(p, 3, COLORS[1].filled())))
            .map_err(plot_err)?
            .label("data")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, COLORS[1].filled()));
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        let mut chart = residual_panel(&right, tr, rr, "data - fit (deg)")?;
        for (i, (name, pts)) in [("alpha", alpha_res), ("beta", beta_res)]
            .into_iter()
            .enumerate()
        {
            let color = COLORS[2 + i];
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 2, color.filled())))
                .map_err(plot_err)?
                .label(name)
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
