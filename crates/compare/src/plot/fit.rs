//! The figure of a fit (`fit --out DIR` writes it as fit.svg): alpha
//! against beta with the data as markers and the fitted motion as a line,
//! and below it the residual of each angle against time.

use super::style::{BLUE, GREEN, Look, Marker, PURPLE, VERMILION};
use super::{ALPHA_DESC, BETA_DESC, Curve, Panel, Shape, TIME_DESC, square_window, stacked};
use crate::report::fit::Fitted;
use anyhow::Result;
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
    let r_max = alpha_res
        .iter()
        .chain(&beta_res)
        .map(|p| p.1.abs())
        .filter(|r| r.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-12)
        * 1.1;
    let title = format!(
        "{}, residual rms {} deg",
        report.case,
        super::ticks::significant(report.residual_rms_deg, 2)
    );
    let motion = Panel {
        title: String::new(),
        x_desc: BETA_DESC.to_owned(),
        y_desc: ALPHA_DESC.to_owned(),
        shape: Shape::Square,
        x: xr,
        y: yr,
        curves: vec![
            Curve::new("data", Look::marks(BLUE, Marker::Dot).marker_size(3), data),
            Curve::new("fit", Look::line(VERMILION, super::style::Dash::Long), line),
        ],
    };
    let residuals = Panel {
        title: String::new(),
        x_desc: TIME_DESC.to_owned(),
        y_desc: "data - fit (deg)".to_owned(),
        shape: Shape::Wide,
        x: t0..t1,
        y: -r_max..r_max,
        curves: vec![
            Curve::new(
                "alpha residual",
                Look::marks(GREEN, Marker::Dot).marker_size(3),
                alpha_res,
            ),
            Curve::new(
                "beta residual",
                Look::marks(PURPLE, Marker::OpenTriangle).marker_size(3),
                beta_res,
            ),
        ],
    };
    stacked(&title, &[motion, residuals])
}
