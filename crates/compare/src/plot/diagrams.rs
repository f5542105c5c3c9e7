//! Diagrams of the closed-form solution alone: the characteristic-motion
//! families (the report's Figures 10 and 11) and the arm diagram (Figure 9).

use super::{COLORS, Frame, checked_range, deg, plot_err, square_window};
use anyhow::Result;
use num_complex::Complex64;
use plotters::prelude::*;
use tricyclic::Solution;

/// A family of alpha-beta curves in one square panel each, laid out in a row:
/// the report's Figures 10 and 11.
pub(crate) fn families(title: &str, panels: &[(String, Vec<Complex64>)]) -> Result<String> {
    let mut svg = String::new();
    {
        let width = 320 * panels.len().max(1) as u32;
        let outer = SVGBackend::with_string(&mut svg, (width, 380)).into_drawing_area();
        outer.fill(&WHITE).map_err(plot_err)?;
        let root = outer.titled(title, ("sans-serif", 22)).map_err(plot_err)?;
        let areas = root.split_evenly((1, panels.len().max(1)));
        for (area, (label, xi)) in areas.iter().zip(panels) {
            let pts: Vec<(f64, f64)> = xi.iter().copied().map(deg).collect();
            let (xr, yr) = square_window(pts.iter().copied().chain(std::iter::once((0.0, 0.0))));
            let (xr, yr) = (
                checked_range(xr.start, xr.end)?,
                checked_range(yr.start, yr.end)?,
            );
            let mut chart = ChartBuilder::on(area)
                .caption(label, ("sans-serif", 15))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(40)
                .build_cartesian_2d(xr, yr)
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .x_desc("beta (deg)")
                .y_desc("alpha (deg)")
                .x_labels(5)
                .y_labels(5)
                .draw()
                .map_err(plot_err)?;
            chart
                .draw_series(LineSeries::new(pts, COLORS[0].stroke_width(2)))
                .map_err(plot_err)?;
        }
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// The arm diagram (Figure 9): K1 e^{m1 t}, K2 e^{m2 t}, K3 e^{ipt} head to
/// tail from the origin to xi(t), over the path of xi up to t.
pub(crate) fn arms(
    title: &str,
    solution: &Solution,
    t_s: f64,
    path: &[Complex64],
) -> Result<String> {
    let vectors = solution.arm_vectors(t_s);
    let tips = [
        Complex64::new(0.0, 0.0),
        vectors[0],
        vectors[0] + vectors[1],
        vectors[0] + vectors[1] + vectors[2],
    ];
    let pts: Vec<(f64, f64)> = path.iter().copied().map(deg).collect();
    let (xr, yr) = square_window(pts.iter().copied().chain(tips.iter().copied().map(deg)));
    let frame = Frame::alpha_beta(title, 20);
    frame.draw(xr, yr, |chart| {
        chart
            .draw_series(LineSeries::new(
                pts,
                RGBColor(160, 160, 160).stroke_width(1),
            ))
            .map_err(plot_err)?
            .label("xi up to t")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(160, 160, 160)));
        for (j, name) in ["K1 (nutation)", "K2 (precession)", "K3 (trim)"]
            .iter()
            .enumerate()
        {
            let color = COLORS[j + 1];
            let seg = vec![deg(tips[j]), deg(tips[j + 1])];
            chart
                .draw_series(LineSeries::new(seg, color.stroke_width(3)))
                .map_err(plot_err)?
                .label(*name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                });
            chart
                .draw_series(std::iter::once(Circle::new(
                    deg(tips[j + 1]),
                    4,
                    color.filled(),
                )))
                .map_err(plot_err)?;
        }
        Ok(())
    })
}
