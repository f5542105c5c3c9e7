//! The static moment as a table of Cm against the total angle
//! (`[aero.alpha_table]`, docs/model.md §11.2): bad tables are one error
//! naming the file, the field and the rule; the bundled table case, sampled
//! from the cubic case's law, flies as the cubic case does in the 6-DOF and
//! in the quasi-linear theory.

use case::ValidCase;
use compare::report::comparison::Comparison;
use compare::report::summary::CaseSummary;
use std::path::{Path, PathBuf};
use tricyclic::TimeGrid;
use tricyclic::budget::{Step, budget};

fn cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases")
}

fn table_text() -> String {
    std::fs::read_to_string(cases_dir().join("alpha_table_cubic.toml")).unwrap()
}

/// The case text with the table's two lists replaced.
fn with_table(alpha: &str, cm: &str) -> String {
    table_text()
        .lines()
        .map(|l| {
            if l.starts_with("alpha_deg = [") {
                format!("alpha_deg = {alpha}")
            } else if l.starts_with("cm = [") {
                format!("cm = {cm}")
            } else {
                l.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn parse_err(text: &str) -> String {
    crate::common::case_error_without_line(text)
}

#[test]
fn bad_alpha_tables_name_the_file_the_field_and_the_rule() {
    let cases = [
        (
            "[1.0, 2.0]",
            "[0.0, -1.0]",
            "cases/x.toml: aero.alpha_table.alpha_deg[0] must be 0 at its first entry",
        ),
        (
            "[0.0, 5.0]",
            "[0.1, -1.0]",
            "cases/x.toml: aero.alpha_table.cm[0] must be 0 at alpha_t = 0",
        ),
        (
            "[0.0, 5.0, 4.0]",
            "[0.0, -1.0, -2.0]",
            "cases/x.toml: aero.alpha_table.alpha_deg[2] must be greater than the angle before it",
        ),
        (
            "[0.0, 5.0, 10.0]",
            "[0.0, -1.0]",
            "cases/x.toml: aero.alpha_table.cm must be as long as aero.alpha_table.alpha_deg (3 values), got 2",
        ),
        (
            "[0.0, 5.0]",
            "[0.0, nan]",
            "cases/x.toml: aero.alpha_table.cm[1] must be finite, got not a number",
        ),
        (
            "[0.0, 95.0]",
            "[0.0, -1.0]",
            "cases/x.toml: aero.alpha_table.alpha_deg[1] must be at most 90 deg, got 95",
        ),
        (
            "[0.0]",
            "[0.0]",
            "cases/x.toml: aero.alpha_table.alpha_deg must be at least 2 angles long",
        ),
    ];
    for (alpha, cm, want) in cases {
        let e = parse_err(&with_table(alpha, cm));
        assert!(e.starts_with(want), "{alpha} {cm}: {e}");
    }
}

#[test]
fn a_table_and_cm_alpha_or_cm_alpha3_is_an_error_naming_both() {
    let text = table_text().replace("[aero]\n", "[aero]\ncm_alpha = -30.0\n");
    let e = parse_err(&text);
    assert!(
        e.contains("aero.cm_alpha") && e.contains("aero.alpha_table"),
        "{e}"
    );
    let text = table_text().replace("[aero]\n", "[aero]\ncm_alpha3 = -100.0\n");
    let e = parse_err(&text);
    assert!(
        e.contains("aero.cm_alpha3") && e.contains("aero.alpha_table"),
        "{e}"
    );
}

/// The table samples the cubic case's law every degree: the two 6-DOF runs
/// agree to 1e-4 of the angle (the interpolation: measured 2.6e-6), and the
/// quasi-linear theories of the two to 1e-3 (measured 2.6e-6), while the
/// linear theory of the table, which takes its end slope -29.94, differs
/// from the cubic case's by its 0.2 % in Cm_alpha.
#[test]
fn the_table_case_flies_as_the_cubic_case_it_samples() {
    let table = ValidCase::load(cases_dir().join("alpha_table_cubic.toml")).unwrap();
    let cubic = ValidCase::load(cases_dir().join("cubic_static_moment.toml")).unwrap();
    let grid = TimeGrid::new(0.0, 1.1, 0.01).unwrap();
    let a = table.simulator().run(&grid).unwrap();
    let b = cubic.simulator().run(&grid).unwrap();
    let scale = b.samples.iter().map(|s| s.xi.norm()).fold(0.0, f64::max);
    let six = a
        .samples
        .iter()
        .zip(&b.samples)
        .map(|(x, y)| (x.xi - y.xi).norm())
        .fold(0.0, f64::max)
        / scale;
    let nonlinear = |case: &ValidCase| {
        budget(case.theory(), &grid, case.segments())
            .into_iter()
            .find(|(s, _)| *s == Step::Nonlinear)
            .unwrap()
            .1
            .unwrap()
    };
    let (qa, qb) = (nonlinear(&table), nonlinear(&cubic));
    let ql = qa
        .iter()
        .zip(&qb)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
        / scale;
    eprintln!("6-DOF table vs cubic: {six:e}; quasi-linear: {ql:e}");
    assert!(six < 1e-4, "{six}");
    assert!(ql < 1e-3, "{ql}");
    let slope = table.aero.alpha_table().unwrap().slope_at_zero();
    assert!((slope / -30.0 - 1.0).abs() < 3e-3, "{slope}");
}

/// A flight whose total angle goes beyond the table's last angle is warned
/// of; the bundled one, to 20 deg at 10 deg of motion, is not.
#[test]
fn leaving_the_alpha_table_is_a_warning() {
    let path = cases_dir().join("alpha_table_cubic.toml");
    let warnings = |case: &ValidCase| {
        let cmp = Comparison::sixdof(case, tricyclic::Method::Exact, *case.grid()).unwrap();
        CaseSummary::new(&cmp).warnings
    };
    let case = ValidCase::load(&path).unwrap();
    assert!(warnings(&case).is_empty());
    let text = with_table("[0.0, 4.0, 8.0]", "[0.0, -2.1, -4.4]");
    let short = ValidCase::parse(&text, &path).unwrap();
    let w = warnings(&short);
    assert!(
        w.iter()
            .any(|w| w.contains("beyond the alpha table's last angle 8 deg")),
        "{w:?}"
    );
}
