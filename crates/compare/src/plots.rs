//! SVG figures: the report's alpha-beta comparison (its Figures 5 and 6), the
//! error history, the characteristic-motion families (Figures 10 and 11) and
//! the arm diagram (Figure 9). Each function returns the SVG text, for the
//! caller to write atomically.

use crate::comparison::Comparison;
use anyhow::{Result, anyhow};
use num_complex::Complex64;
use plotters::prelude::*;
use tricyclic::{Method, Solution, TimeGrid};

/// The line colours of every figure.
pub(crate) const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// Plotters' errors carry the backend type; this flattens them.
pub(crate) fn plot_err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("drawing failed: {e:?}")
}

/// Draws the series labels of `chart` in a framed box at `position`.
pub(crate) fn legend<'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'a>, CT>,
    position: SeriesLabelPosition,
) -> Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(position)
        .draw()
        .map_err(plot_err)
}

/// A square window (deg) that holds every point, for equal scales.
fn square_window(
    points: impl Iterator<Item = (f64, f64)>,
) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if !x0.is_finite() {
        return (-1.0..1.0, -1.0..1.0);
    }
    let half = (0.5 * (x1 - x0).max(y1 - y0) * 1.08).max(1e-6);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    (cx - half..cx + half, cy - half..cy + half)
}

fn deg(z: Complex64) -> (f64, f64) {
    (z.re.to_degrees(), z.im.to_degrees())
}

/// alpha (vertical) against beta (horizontal): the theory as markers at the
/// grid points, the 6-DOF as a line, equal scales, degrees.
pub fn alpha_beta(cmp: &Comparison, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let mut svg = String::new();
    {
        let theory: Vec<(f64, f64)> = cmp.theory_xi(cmp.solution()).into_iter().map(deg).collect();
        let line: Vec<(f64, f64)> = fine.1.samples.iter().map(|s| deg(s.xi)).collect();
        let (xr, yr) = square_window(theory.iter().chain(&line).copied());
        let root = SVGBackend::with_string(&mut svg, (720, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let title = format!("{}: alpha against beta", cmp.case.name);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(xr, yr)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc("beta (deg)")
            .y_desc("alpha (deg)")
            .draw()
            .map_err(plot_err)?;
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
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// err_deg = |xi_theory - xi_6| against time, one line per method, on the
/// finer grid of the 6-DOF line.
pub fn error(cmp: &Comparison, fine: &(TimeGrid, sixdof::Run)) -> Result<String> {
    let mut svg = String::new();
    {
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
        let root = SVGBackend::with_string(&mut svg, (900, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("{}: |xi_theory - xi_6dof|", cmp.case.name),
                ("sans-serif", 22),
            )
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(72)
            .build_cartesian_2d(grid.t0_s()..grid.t_end_s(), 0.0..y_max)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc("error (deg)")
            .draw()
            .map_err(plot_err)?;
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
        legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// A family of alpha-beta curves in one square panel each, laid out in a row:
/// the report's Figures 10 and 11.
pub fn families(title: &str, panels: &[(String, Vec<Complex64>)]) -> Result<String> {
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
pub fn arms(title: &str, solution: &Solution, t_s: f64, path: &[Complex64]) -> Result<String> {
    let mut svg = String::new();
    {
        let vectors = solution.arm_vectors(t_s);
        let tips = [
            Complex64::new(0.0, 0.0),
            vectors[0],
            vectors[0] + vectors[1],
            vectors[0] + vectors[1] + vectors[2],
        ];
        let pts: Vec<(f64, f64)> = path.iter().copied().map(deg).collect();
        let (xr, yr) = square_window(pts.iter().copied().chain(tips.iter().copied().map(deg)));
        let root = SVGBackend::with_string(&mut svg, (720, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(xr, yr)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc("beta (deg)")
            .y_desc("alpha (deg)")
            .draw()
            .map_err(plot_err)?;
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
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}
