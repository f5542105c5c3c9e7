//! The sweep figures drawn from small tables: readable, with failed points,
//! the agreement and roll resonance where they belong.

use super::*;
use crate::plot::tests_readable::{assert_readable, shows};

/// The base case's facts of the roll-resonance sweep.
const FACTS: BaseFacts = BaseFacts {
    units: case::Units::FtSlugS,
    agreement_percent: case::REPORT_AGREEMENT_PERCENT,
    omega1_rad_s: 6.38,
};

/// A points.csv of `axes` (paths) and rows of their values, every
/// method's metrics `metric(k)` at row k, `failed` rows failed.
fn table(axes: &[&str], values: &[Vec<f64>], metric: impl Fn(usize) -> f64) -> Table {
    let mut header = vec!["index".to_owned()];
    header.extend(axes.iter().map(|a| (*a).to_owned()));
    for m in Method::ALL {
        for metric in ["rel_max", "max_abs_deg", "rms_deg"] {
            header.push(format!("{}_{metric}", method_stem(m)));
        }
    }
    header.extend(["status".to_owned(), "message".to_owned()]);
    let rows = values
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let mut row = vec![k.to_string()];
            row.extend(v.iter().map(|x| x.to_string()));
            let value = metric(k);
            let failed = value.is_nan();
            for _ in 0..3 * Method::ALL.len() {
                row.push(if failed {
                    String::new()
                } else {
                    value.to_string()
                });
            }
            row.push(if failed { "failed" } else { "ok" }.to_owned());
            row.push(if failed { "tumbling" } else { "" }.to_owned());
            row
        })
        .collect();
    Table { header, rows }
}

fn spin_axis() -> Vec<crate::sweep::spec::AxisSpec> {
    let spec = "path = \"flight.spin_rad_s\"\nlinspace = [3.0, 9.0, 7]\nper = \"omega1\"";
    // A valid axis table.
    vec![toml::from_str(spec).unwrap()]
}

/// The line plot of rel_max over one axis of `table`.
fn rel_max_plot(table: &Table) -> Result<String> {
    let specs = spin_axis();
    let view = View {
        table,
        facts: FACTS,
        title: "roll-resonance",
        text: &[],
    };
    let x = XAxis::of(table, 1, &specs, &FACTS);
    let lines = view.metric_lines(&x, "exact", Metric::RelMax)?;
    view.line_plot(&x, Metric::RelMax, &lines)
}

#[test]
fn a_spin_over_w1_is_drawn_with_resonance_failed_points_and_the_agreement() {
    let spins: Vec<Vec<f64>> = (3..=9).map(|p| vec![f64::from(p)]).collect();
    let rel = |k: usize| {
        if k == 3 {
            f64::NAN
        } else {
            1e-3 * (k + 1) as f64
        }
    };
    let svg = rel_max_plot(&table(&["flight.spin_rad_s"], &spins, rel)).unwrap();
    assert_readable("rel_max", &svg);
    for text in [
        "spin over the nutation frequency, p/ω1",
        "(ω1 = 6.38 rad/s)",
        "p = ω1, roll resonance",
        FAILED_LABEL,
        "the report's 1.5 %",
        PERCENT_DESC,
    ] {
        assert!(shows(&svg, text), "no {text:?}");
    }
}

#[test]
fn sweeps_whose_points_all_failed_or_are_all_equal_are_still_drawn() {
    let spins: Vec<Vec<f64>> = (3..=9).map(|p| vec![f64::from(p)]).collect();
    let failed = table(&["flight.spin_rad_s"], &spins, |_| f64::NAN);
    assert_readable("all failed", &rel_max_plot(&failed).unwrap());
    let equal = table(&["flight.spin_rad_s"], &spins, |_| 0.01);
    assert_readable("all equal", &rel_max_plot(&equal).unwrap());
    let one = table(&["flight.spin_rad_s"], &spins[..1], |_| 0.01);
    assert_readable("one point", &rel_max_plot(&one).unwrap());
}

#[test]
fn a_heat_map_shows_failed_points_apart_and_the_agreement_contour() {
    let cells: Vec<Vec<f64>> = (0..15)
        .flat_map(|i| {
            (0..17).map(move |j| vec![2.0 + 2.0 * f64::from(i), -200.0 + 25.0 * f64::from(j)])
        })
        .collect();
    let rel = |k: usize| {
        if k % 40 == 7 {
            f64::NAN
        } else {
            1e-4 * (1 + k) as f64
        }
    };
    let axes = ["initial.alpha_deg", "aero.cm_alpha3"];
    for (name, t) in [
        ("map", table(&axes, &cells, rel)),
        ("all failed", table(&axes, &cells, |_| f64::NAN)),
        ("all equal", table(&axes, &cells, |_| 0.02)),
    ] {
        let (x, y) = (XAxis::of(&t, 1, &[], &FACTS), XAxis::of(&t, 2, &[], &FACTS));
        let col = t.col("exact_rel_max").unwrap();
        let map = super::super::heat_map::Map {
            table: &t,
            x: &x,
            y: &y,
            z: col,
            title: "envelope: exact".to_owned(),
            agreement_percent: 1.5,
        };
        let svg = super::super::heat_map::heat_map(&map).unwrap();
        assert_readable(name, &svg);
        assert!(shows(&svg, "initial angle of attack (deg)"), "{name}");
        if name != "all equal" {
            assert!(shows(&svg, FAILED_LABEL), "{name}");
        }
    }
}

#[test]
fn the_log_log_and_fit_figures_are_readable() {
    let spins: Vec<Vec<f64>> = (3..=9).map(|p| vec![f64::from(p)]).collect();
    let t = table(&["flight.spin_rad_s"], &spins, |k| 0.01 * k as f64 - 0.02);
    let view = View {
        table: &t,
        facts: FACTS,
        title: "constant-coefficient",
        text: &[],
    };
    let pts = [(0.1, Some(0.5)), (1.0, None), (10.0, Some(20.0))];
    assert_readable("scatter", &view.scatter_log(Method::Exact, &pts).unwrap());
    let x = XAxis::of(&t, 1, &[], &FACTS);
    let col = t.col("exact_rel_max").unwrap();
    let lines = view.grouped(&x, col, 100.0, "Cm_alpha", 0);
    let svg = view.line_plot(&x, Metric::FitPercent, &lines).unwrap();
    assert_readable("fit coefficients", &svg);
    assert!(svg.contains("spin (rad/s)"));
}
