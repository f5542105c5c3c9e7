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
//! Failed points are left out (gaps in a line, grey cells in a map).

use crate::plots::{COLORS, legend, plot_err};
use anyhow::{Context, Result, anyhow};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::collections::BTreeMap;
use std::path::Path;
use tricyclic::Method;

/// The report's "approximately 1.5%".
pub const REPORT_AGREEMENT: f64 = 0.015;

/// `points.csv` as columns of text.
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn read(file: &Path) -> Result<Self> {
        let mut r = csv::Reader::from_path(file)
            .with_context(|| format!("{}: cannot read", file.display()))?;
        let header = r.headers()?.iter().map(str::to_owned).collect();
        let rows = r
            .records()
            .map(|rec| rec.map(|r| r.iter().map(str::to_owned).collect()))
            .collect::<Result<_, _>>()?;
        Ok(Self { header, rows })
    }

    fn col(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    fn num(&self, row: &[String], col: usize) -> Option<f64> {
        row[col].parse::<f64>().ok().filter(|x| x.is_finite())
    }
}

fn write_svg(file: &Path, svg: &str) -> Result<()> {
    super::journal::write_atomic(file, |w| Ok(w.write_all(svg.as_bytes())?))
}

/// Draws the figures of the sweep in `dir` for `method`; writes nothing when
/// the axes are neither of the two forms above. The axes are the columns
/// named by `dir/sweep.json`'s `axes`.
pub fn draw(dir: &Path, method: &Method) -> Result<()> {
    let info = super::journal::read_info(dir)?;
    let file = dir.join("points.csv");
    let table = Table::read(&file)?;
    let axes: Vec<usize> = info
        .axes
        .iter()
        .map(|a| {
            table.col(a).ok_or_else(|| {
                anyhow!(
                    "{}: no column `{a}`, an axis of {}",
                    file.display(),
                    dir.join("sweep.json").display()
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
    let m = method.name().replace('-', "_");
    match numeric.as_slice() {
        [x] => {
            for (metric, mark) in [
                ("rel_max", true),
                ("max_abs_deg", false),
                ("rms_deg", false),
            ] {
                let series = one_axis_series(&table, *x, &text, &m, metric)?;
                let svg = line_plot(&table.header[*x], metric, &series, mark)?;
                write_svg(&dir.join(format!("{metric}.svg")), &svg)?;
            }
        }
        [x, y] if text.is_empty() => {
            let col = table
                .col(&format!("{m}_rel_max"))
                .ok_or_else(|| anyhow!("no {m}_rel_max column"))?;
            let svg = heat_map(&table, *x, *y, col, method)?;
            write_svg(&dir.join("rel_max_map.svg"), &svg)?;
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
            let svg = scatter_log(
                "relative coefficient change per nutation period",
                &format!("{} rel_max", method.name()),
                &sorted,
            )?;
            write_svg(&dir.join("rel_max_vs_coefficient_change.svg"), &svg)?;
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
                (x0 / 1.5..x1 * 1.5).log_scale(),
                (y0 / 1.5..y1 * 1.5).log_scale(),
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
            let name = m.name().replace('-', "_");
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
        let mut groups: BTreeMap<String, Vec<(f64, Option<f64>)>> = BTreeMap::new();
        for r in &table.rows {
            let key = text
                .iter()
                .map(|&c| r[c].clone())
                .collect::<Vec<_>>()
                .join(", ");
            groups
                .entry(key)
                .or_default()
                .push((table.num(r, x).unwrap_or(f64::NAN), table.num(r, col)));
        }
        series.extend(groups.into_iter().map(|(k, mut v)| {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            (format!("{} ({k})", method.replace('_', "-")), v)
        }));
    }
    Ok(series)
}

/// A tick label of at most four significant digits, without trailing zeros:
/// `200`, `0.015`, `1.235e5`, `2.5e-5`.
pub fn short(v: &f64) -> String {
    if *v == 0.0 || !v.is_finite() {
        return if *v == 0.0 {
            "0".to_owned()
        } else {
            v.to_string()
        };
    }
    let trim = |t: &str| -> String {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            t.to_owned()
        }
    };
    // Rounded to four significant digits first, so that the exponent is the
    // rounded value's (9999.9 is 1.000e4).
    let sci = format!("{v:.3e}");
    let (mantissa, exp) = sci.split_once('e').expect("{:e} has an exponent");
    let exp: i32 = exp.parse().expect("an integer exponent");
    if (-4..4).contains(&exp) {
        let rounded: f64 = sci.parse().expect("a number");
        trim(&format!("{rounded:.*}", (3 - exp).max(0) as usize))
    } else {
        format!("{}e{exp}", trim(mantissa))
    }
}

/// A rel_max as a percentage of at most four significant digits: `1.5%`.
fn percent(v: &f64) -> String {
    format!("{}%", short(&(v * 100.0)))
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
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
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

/// The distinct values of a numeric column, ascending.
fn levels(table: &Table, col: usize) -> Vec<f64> {
    let mut v: Vec<f64> = table
        .rows
        .iter()
        .filter_map(|r| table.num(r, col))
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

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
fn heat_map(table: &Table, xc: usize, yc: usize, zc: usize, method: &Method) -> Result<String> {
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
                format!("{method} rel_max, with the 1.5 % contour in black"),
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
        .build_cartesian_2d(0.0..1.0, (v0..v1).log_scale())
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

#[cfg(test)]
mod tests {
    use super::short;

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
