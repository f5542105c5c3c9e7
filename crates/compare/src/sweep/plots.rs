//! Figures of a finished sweep, from its `points.csv`.
//!
//! - One numeric axis (and any number of text axes, such as the angle law):
//!   `rel_max.svg`, `max_abs_deg.svg` and `rms_deg.svg` against the axis, one
//!   line per method, or, with a text axis, one line per text value for the
//!   sweep's method; the rel_max figure marks the report's 1.5 % on a
//!   logarithmic scale.
//! - Two numeric axes: `rel_max_map.svg`, a heat map of the method's rel_max
//!   (log colour scale) with the 1.5 % contour drawn between the cells on
//!   either side of it.
//!
//! - Whenever the coefficients change along the runs:
//!   `rel_max_vs_coefficient_change.svg`, the method's rel_max against the
//!   relative change of the coefficients per nutation period (log-log), for
//!   the points where it exceeds 1e-9 (rounding in a constant flight).
//!
//! - Where the static moment is nonlinear somewhere in the sweep (the
//!   quasi-linear step changes the extended theory, docs/model.md §21): for
//!   one numeric axis `rel_max_quasi_linear.svg`, the linear extended
//!   theory's and the quasi-linear theory's rel_max against the axis, per
//!   text value; for two, `rel_max_map_quasi_linear.svg`, the heat map of the
//!   quasi-linear theory's.
//! - One numeric axis, with the fit of every point's 6-DOF history
//!   (docs/model.md §19): `fit_coefficients.svg`, the effective Cm_alpha
//!   and Cm_q + Cm_alphadot relative to the case's (percent) against the
//!   axis, one line per coefficient and text value: how far the 6-DOF's
//!   motion is from the linear coefficients it was given.
//!
//! Failed points are left out (gaps in a line, grey cells in a map).

use super::table::{REPORT_AGREEMENT, Table};
use crate::files::SweepOutput;
use crate::output::write_figure;
use crate::plot::{COLORS, checked_log_range, checked_range, legend, plot_err, short};
use crate::report::columns::method_stem;
use anyhow::{Result, anyhow};
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;
use tricyclic::Method;

/// Draws the figures of the sweep in `dir` for `method`; writes nothing when
/// the axes are neither of the two forms above. The axes are the columns
/// named by `dir/sweep.json`'s `axes`.
pub(crate) fn draw(dir: &Path, method: &Method) -> Result<()> {
    let info = super::journal::read_info(dir)?;
    let file = dir.join(SweepOutput::Points.name());
    let table = Table::read(&file)?;
    let axes: Vec<usize> = info
        .axes
        .iter()
        .map(|a| {
            table.col(a).ok_or_else(|| {
                anyhow!(
                    "{}: no column `{a}`, an axis of {}",
                    file.display(),
                    dir.join(SweepOutput::Info.name()).display()
                )
            })
        })
        .collect::<Result<_>>()?;
    let numeric: Vec<usize> = axes
        .iter()
        .copied()
        .filter(|&c| table.rows.iter().all(|r| r[c].parse::<f64>().is_ok()))
        .collect();
    let text: Vec<usize> = axes
        .iter()
        .copied()
        .filter(|c| !numeric.contains(c))
        .collect();
    let m = method_stem(*method);
    match numeric.as_slice() {
        [x] => {
            for (figure, metric, mark) in [
                (SweepOutput::RelMax, "rel_max", true),
                (SweepOutput::MaxAbsDeg, "max_abs_deg", false),
                (SweepOutput::RmsDeg, "rms_deg", false),
            ] {
                let series = one_axis_series(&table, *x, &text, m, metric)?;
                write_figure(&dir.join(figure.name()), || {
                    line_plot(&table.header[*x], metric, &series, mark)
                })?;
            }
            if let Some(nl) = quasi_linear_column(&table) {
                let series = quasi_linear_series(&table, *x, &text, nl);
                write_figure(&dir.join(SweepOutput::RelMaxQuasiLinear.name()), || {
                    line_plot(&table.header[*x], "rel_max", &series, true)
                })?;
            }
            let fitted = fit_series(&table, *x, &text);
            if fitted.iter().any(|(_, p)| p.iter().any(|q| q.1.is_some())) {
                write_figure(&dir.join(SweepOutput::FitCoefficients.name()), || {
                    fit_plot(&table.header[*x], &fitted)
                })?;
            }
        }
        [x, y] if text.is_empty() => {
            let col = table
                .col(&format!("{m}_rel_max"))
                .ok_or_else(|| anyhow!("no {m}_rel_max column"))?;
            write_figure(&dir.join(SweepOutput::RelMaxMap.name()), || {
                super::heat_map::heat_map(&table, *x, *y, col, &method.to_string())
            })?;
            if let Some(col) = quasi_linear_column(&table) {
                write_figure(&dir.join(SweepOutput::RelMaxMapQuasiLinear.name()), || {
                    super::heat_map::heat_map(
                        &table,
                        *x,
                        *y,
                        col,
                        "extended theory with the quasi-linear static moment:",
                    )
                })?;
            }
        }
        _ => {}
    }
    if let Some(c) = table.col("coefficient_change_per_period") {
        let col = table
            .col(&format!("{m}_rel_max"))
            .ok_or_else(|| anyhow!("no {m}_rel_max column"))?;
        let pts: Vec<(f64, Option<f64>)> = table
            .rows
            .iter()
            .filter_map(|r| {
                table
                    .num(r, c)
                    .filter(|x| *x > 1e-9)
                    .map(|x| (x, table.num(r, col)))
            })
            .collect();
        if pts.len() >= 2 {
            let mut sorted = pts;
            sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
            write_figure(
                &dir.join(SweepOutput::RelMaxVsCoefficientChange.name()),
                || {
                    scatter_log(
                        "relative coefficient change per nutation period",
                        &format!("{} rel_max", method.name()),
                        &sorted,
                    )
                },
            )?;
        }
    }
    Ok(())
}

/// Points on log-log axes, with the 1.5 % line.
fn scatter_log(x_name: &str, y_name: &str, pts: &[(f64, Option<f64>)]) -> Result<String> {
    let xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let ys: Vec<f64> = pts
        .iter()
        .filter_map(|p| p.1)
        .filter(|y| *y > 0.0)
        .collect();
    let (x0, x1) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let (y0, y1) = ys
        .iter()
        .fold((REPORT_AGREEMENT, REPORT_AGREEMENT), |(a, b), &y| {
            (a.min(y), b.max(y))
        });
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{y_name} against {x_name}"), ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(
                checked_log_range(x0 / 1.5, x1 * 1.5)?.log_scale(),
                checked_log_range(y0 / 1.5, y1 * 1.5)?.log_scale(),
            )
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(x_name)
            .y_desc(y_name)
            .x_label_formatter(&short)
            .y_label_formatter(&short)
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(pts.iter().filter_map(|&(x, y)| {
                y.filter(|y| *y > 0.0)
                    .map(|y| Circle::new((x, y), 4, COLORS[0].filled()))
            }))
            .map_err(plot_err)?;
        chart
            .draw_series(LineSeries::new(
                vec![(x0 / 1.5, REPORT_AGREEMENT), (x1 * 1.5, REPORT_AGREEMENT)],
                BLACK.stroke_width(1),
            ))
            .map_err(plot_err)?
            .label("1.5 % (Vaughn 1968)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

type Series = Vec<(String, Vec<(f64, Option<f64>)>)>;

/// Column `col` (times `scale`) against column `x`, one line per value of
/// the text axes, each sorted by x and named `label (value)` (`label` alone
/// without text axes).
fn grouped(table: &Table, x: usize, text: &[usize], col: usize, scale: f64, label: &str) -> Series {
    let mut groups: BTreeMap<String, Vec<(f64, Option<f64>)>> = BTreeMap::new();
    for r in &table.rows {
        let key = text
            .iter()
            .map(|&c| r[c].clone())
            .collect::<Vec<_>>()
            .join(", ");
        groups.entry(key).or_default().push((
            table.num(r, x).unwrap_or(f64::NAN),
            table.num(r, col).map(|v| scale * v),
        ));
    }
    groups
        .into_iter()
        .map(|(k, mut v)| {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            let name = if k.is_empty() {
                label.to_owned()
            } else {
                format!("{label} ({k})")
            };
            (name, v)
        })
        .collect()
}

/// Lines of `metric` against column `x`: per method, or per text-axis value.
fn one_axis_series(
    table: &Table,
    x: usize,
    text: &[usize],
    method: &str,
    metric: &str,
) -> Result<Series> {
    let mut series: Series = Vec::new();
    if text.is_empty() {
        for m in Method::ALL {
            let name = method_stem(m);
            let col = table
                .col(&format!("{name}_{metric}"))
                .ok_or_else(|| anyhow!("no {name}_{metric}"))?;
            let pts = table
                .rows
                .iter()
                .map(|r| (table.num(r, x).unwrap_or(f64::NAN), table.num(r, col)))
                .collect();
            series.push((m.name().to_owned(), pts));
        }
    } else {
        let col = table
            .col(&format!("{method}_{metric}"))
            .ok_or_else(|| anyhow!("no {method}_{metric}"))?;
        series = grouped(table, x, text, col, 1.0, &method.replace('_', "-"));
    }
    Ok(series)
}

fn line_plot(x_name: &str, metric: &str, series: &Series, mark_report: bool) -> Result<String> {
    let xs = series
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.0))
        .filter(|x| x.is_finite());
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|(_, p)| p.iter().filter_map(|q| q.1))
        .filter(|y| *y > 0.0)
        .collect();
    let (mut y0, mut y1) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
            (a.min(y), b.max(y))
        });
    if mark_report {
        y0 = y0.min(REPORT_AGREEMENT);
        y1 = y1.max(REPORT_AGREEMENT);
    }
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less)
        || y0.is_nan()
        || y1.is_nan()
        || y0 > y1
        || y0 <= 0.0
    {
        return Err(anyhow!("no finite, positive values of {metric} to plot"));
    }
    let (y0, y1) = (y0 / 1.5, y1 * 1.5);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{metric} against {x_name}"), ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(
                checked_range(x0, x1)?,
                checked_log_range(y0, y1)?.log_scale(),
            )
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(x_name)
            .y_desc(metric)
            .y_label_formatter(&short)
            .draw()
            .map_err(plot_err)?;
        for (i, (name, pts)) in series.iter().enumerate() {
            let color = COLORS[i % COLORS.len()];
            // Split at failed points, so that a gap shows them.
            for run in pts.split(|p| p.1.is_none_or(|y| y <= 0.0)) {
                let line: Vec<(f64, f64)> = run
                    .iter()
                    .map(|&(x, y)| (x, y.unwrap_or(f64::NAN)))
                    .collect();
                chart
                    .draw_series(LineSeries::new(line, color.stroke_width(2)))
                    .map_err(plot_err)?;
            }
            chart
                .draw_series(pts.iter().filter_map(|&(x, y)| {
                    y.filter(|y| *y > 0.0)
                        .map(|y| Circle::new((x, y), 3, color.filled()))
                }))
                .map_err(plot_err)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        if mark_report {
            chart
                .draw_series(LineSeries::new(
                    vec![(x0, REPORT_AGREEMENT), (x1, REPORT_AGREEMENT)],
                    BLACK.stroke_width(1),
                ))
                .map_err(plot_err)?
                .label("1.5 % (Vaughn 1968)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        }
        legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// The quasi-linear theory's rel_max column, when the sweep has one whose
/// values differ from the linear extended theory's somewhere (a sweep of
/// linear static moments has nothing to show).
fn quasi_linear_column(table: &Table) -> Option<usize> {
    let nl = table.col("budget_nonlinear_rel_max")?;
    let lin = table.col("budget_varying_rel_max")?;
    table.rows.iter().any(|r| r[nl] != r[lin]).then_some(nl)
}

/// The linear extended theory's and the quasi-linear theory's rel_max
/// against column `x`: one line of each per text-axis value.
fn quasi_linear_series(table: &Table, x: usize, text: &[usize], nl: usize) -> Series {
    let Some(lin) = table.col("budget_varying_rel_max") else {
        return Vec::new();
    };
    [(lin, "linear extended"), (nl, "quasi-linear")]
        .into_iter()
        .flat_map(|(col, label)| grouped(table, x, text, col, 1.0, label))
        .collect()
}

/// The fitted coefficients' relative differences (percent) against column
/// `x`: one line per coefficient and text-axis value.
fn fit_series(table: &Table, x: usize, text: &[usize]) -> Series {
    [
        ("fit_cm_alpha_rel", "Cm_alpha"),
        ("fit_cm_q_plus_alphadot_rel", "Cm_q + Cm_alphadot"),
    ]
    .into_iter()
    .filter_map(|(column, label)| Some(grouped(table, x, text, table.col(column)?, 100.0, label)))
    .flatten()
    .collect()
}

/// The effective coefficients' relative differences against the axis, on a
/// linear scale (they change sign).
fn fit_plot(x_name: &str, series: &Series) -> Result<String> {
    let pts = || series.iter().flat_map(|(_, p)| p.iter());
    let (x0, x1) = pts()
        .map(|q| q.0)
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    let (y0, y1) = pts()
        .filter_map(|q| q.1)
        .fold((0.0_f64, 0.0_f64), |(a, b), y| (a.min(y), b.max(y)));
    let pad = 0.06 * (y1 - y0).max(1e-9);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("fitted coefficients of the 6-DOF against {x_name}"),
                ("sans-serif", 22),
            )
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(checked_range(x0, x1)?, checked_range(y0 - pad, y1 + pad)?)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(x_name)
            .y_desc("fitted / case - 1 (%)")
            .y_label_formatter(&short)
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(LineSeries::new(
                vec![(x0, 0.0), (x1, 0.0)],
                BLACK.stroke_width(1),
            ))
            .map_err(plot_err)?;
        for (i, (name, pts)) in series.iter().enumerate() {
            let color = COLORS[i % COLORS.len()];
            for run in pts.split(|p| p.1.is_none()) {
                let line: Vec<(f64, f64)> = run
                    .iter()
                    .map(|&(x, y)| (x, y.unwrap_or(f64::NAN)))
                    .collect();
                chart
                    .draw_series(LineSeries::new(line, color.stroke_width(2)))
                    .map_err(plot_err)?;
            }
            chart
                .draw_series(
                    pts.iter()
                        .filter_map(|&(x, y)| y.map(|y| Circle::new((x, y), 3, color.filled()))),
                )
                .map_err(plot_err)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use crate::plot::short;

    #[test]
    fn short_labels_have_at_most_four_significant_digits() {
        let cases = [
            (200.0, "200"),
            (-175.0, "-175"),
            (0.015, "0.015"),
            (2.0, "2"),
            (12346.0, "1.235e4"),
            (9999.9, "1e4"),
            (0.123456, "0.1235"),
            (2.5e-5, "2.5e-5"),
            (0.0, "0"),
        ];
        for (v, text) in cases {
            assert_eq!(short(&v), text, "{v}");
        }
    }
}
