//! `tricyclic-compare fit` end to end, through the binary: the coefficients
//! recovered from the 6-DOF's own CSV history (regular and made irregular),
//! the JSON keys, custom column names, every bad history's message, the
//! refused option combinations, `--out` and the `--t-start`/`--t-end` window.

use crate::common::s;
use crate::common::{case, refused, run, scratch, stderr};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

/// The case whose coefficients are recovered: no gravity, so the path stays
/// straight and the theory's motion is the 6-DOF's up to the small-angle
/// linearisation.
const CASE: &str = "vaughn1968_tricyclic_nogravity.toml";

/// Asserts success and parses stdout as the one JSON object of `--json`.
fn json(o: &Output) -> Value {
    assert!(o.status.success(), "failed: {}", stderr(o));
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not one JSON object ({e}): {}",
            String::from_utf8_lossy(&o.stdout)
        )
    })
}

/// A CSV as its header and rows of cells (text kept as written).
#[derive(Clone)]
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(path: &Path) -> Self {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let split = |l: &str| l.split(',').map(str::to_owned).collect::<Vec<_>>();
        let header = split(lines.next().unwrap());
        let rows = lines.map(split).collect();
        Self { header, rows }
    }

    fn write(&self, path: &Path) {
        let mut text = self.header.join(",") + "\n";
        for r in &self.rows {
            text += &(r.join(",") + "\n");
        }
        std::fs::write(path, text).unwrap();
    }

    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    fn time(&self, row: usize) -> f64 {
        self.rows[row][self.col("t_s")].parse().unwrap()
    }
}

/// Writes the 6-DOF history of the bundled `CASE` with `sixdof --csv` into
/// `dir/name` (`grid`: extra `--t-end`/`--dt` options).
fn sixdof_csv(dir: &Path, name: &str, grid: &[&str]) -> PathBuf {
    let csv = dir.join(name);
    let case = case(CASE);
    let mut args = vec!["sixdof", s(&case), "--csv", s(&csv)];
    args.extend_from_slice(grid);
    let o = run(&args);
    assert!(o.status.success(), "sixdof --csv failed: {}", stderr(&o));
    csv
}

/// `fit CASE --history FILE EXTRA... --json`, parsed.
fn fit_json(history: &Path, extra: &[&str]) -> Value {
    let case = case(CASE);
    let mut args = vec!["fit", s(&case), "--history", s(history), "--json"];
    args.extend_from_slice(extra);
    json(&run(&args))
}

fn num(v: &Value, path: &str) -> f64 {
    let mut x = v;
    for k in path.split('.') {
        x = &x[k];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number: {x}"))
}

/// Asserts |value / want - 1| < tol.
fn close(what: &str, value: f64, want: f64, tol: f64) {
    assert!(
        (value / want - 1.0).abs() < tol,
        "{what} = {value}, want {want} to {tol} relative (off by {:e})",
        value / want - 1.0
    );
}

/// Asserts the fit recovered the case's Cm_alpha, Cm_q + Cm_alphadot and
/// p Ix / I to 1e-3.
fn recovers_the_case(v: &Value) {
    let c = &v["coefficients"];
    assert_eq!(num(c, "cm_alpha.case"), -30.0);
    assert_eq!(num(c, "cm_q_plus_alphadot.case"), -1400.0);
    close("cm_alpha", num(c, "cm_alpha.value"), -30.0, 1e-3);
    close(
        "cm_q_plus_alphadot",
        num(c, "cm_q_plus_alphadot.value"),
        -1400.0,
        1e-3,
    );
    let g = &v["gyroscopic_check"];
    close(
        "gyroscopic_check.fitted",
        num(g, "fitted"),
        num(g, "case"),
        1e-3,
    );
}

/// The history `sixdof --csv` writes, read with the default columns
/// (alpha_deg, beta_deg: atan2(w, u), asin(v/V)), is not the total-angle
/// form the theory describes: the fit warns and names the columns to use;
/// Cm_alpha still comes back to 1e-3 (the kinematic difference shows in the
/// damping).
#[test]
fn fit_of_the_sixdof_csv_default_columns_warns_of_the_total_angle_form() {
    let dir = scratch("fit-sixdof-csv");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let v = fit_json(&csv, &[]);
    assert_eq!(v["history"].as_str(), Some(s(&csv)));
    assert_eq!(v["points"].as_u64(), Some(23));
    assert_eq!(v["angles"].as_u64(), Some(46));
    close(
        "cm_alpha",
        num(&v["coefficients"], "cm_alpha.value"),
        -30.0,
        1e-3,
    );
    let warnings = v["warnings"].as_array().unwrap();
    assert!(
        warnings.iter().any(|w| w
            .as_str()
            .unwrap()
            .contains("--alpha-column xi_alpha_deg --beta-column xi_beta_deg")),
        "{warnings:?}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// The same history read from its total-angle columns xi_alpha_deg,
/// xi_beta_deg (what `run` compares the theory with) recovers the case and
/// is the fit `fit` makes of the 6-DOF without --history.
#[test]
fn fit_of_the_sixdof_total_angle_columns_is_the_fit_without_history() {
    let dir = scratch("fit-sixdof-xi");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let v = fit_json(
        &csv,
        &[
            "--alpha-column",
            "xi_alpha_deg",
            "--beta-column",
            "xi_beta_deg",
        ],
    );
    recovers_the_case(&v);
    let own = json(&run(&["fit", s(&case(CASE)), "--json"]));
    assert_eq!(own["history"].as_str(), Some("6-DOF"));
    assert_eq!(own["points"], v["points"]);
    for key in [
        "coefficients.cm_alpha.value",
        "coefficients.cm_q_plus_alphadot.value",
        "gyroscopic_check.fitted",
        "modes.nutation.omega_rad_s",
        "modes.precession.omega_rad_s",
    ] {
        close(key, num(&v, key), num(&own, key), 1e-9);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// `--angles total` reads the total-angle columns (the fit above), and
/// `--angles body` the body axis's pitch and yaw of the same 6-DOF run,
/// reduced against the case's flight path: the three forms fit alike (the
/// body form differs from the total-angle one by the swerve and by the
/// non-rolling frame's slow turn about the nose against the path's axes,
/// both of second order: 0.3 % in Im(m1 + m2) at 10 deg).
#[test]
fn the_angle_forms_of_one_6dof_history_fit_alike_and_angles_excludes_the_columns() {
    let dir = scratch("fit-sixdof-forms");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let total = fit_json(&csv, &["--angles", "total"]);
    let by_columns = fit_json(
        &csv,
        &[
            "--alpha-column",
            "xi_alpha_deg",
            "--beta-column",
            "xi_beta_deg",
        ],
    );
    let body = fit_json(&csv, &["--angles", "body"]);
    for key in [
        "coefficients.cm_alpha.value",
        "coefficients.cm_q_plus_alphadot.value",
    ] {
        close(key, num(&total, key), num(&by_columns, key), 1e-12);
        close(key, num(&body, key), num(&total, key), 1e-3);
    }
    let o = run(&[
        "fit",
        s(&case(CASE)),
        "--history",
        s(&csv),
        "--angles",
        "body",
        "--alpha-column",
        "a",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--angles"), "{}", stderr(&o));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn fit_json_has_every_documented_key() {
    let dir = scratch("fit-keys");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let v = fit_json(&csv, &[]);
    let keys = [
        "case",
        "history",
        "model",
        "points",
        "angles",
        "t_start_s",
        "t_end_s",
        "epoch_s",
        "spin",
        "modes",
        "arms",
        "coefficients",
        "gyroscopic_check",
        "residual_rms_deg",
        "noise_deg",
        "condition_number",
        "iterations",
        "start",
        "warnings",
        "ok",
        "failure",
    ];
    let obj = v.as_object().unwrap();
    for k in keys {
        assert!(obj.contains_key(k), "no key {k} in {v}");
    }
    assert_eq!(obj.len(), keys.len(), "keys: {:?}", obj.keys());
    assert_eq!(v["case"].as_str(), Some("vaughn1968-tricyclic-nogravity"));
    assert_eq!(v["model"].as_str(), Some("vaughn1968"));
    for mode in ["nutation", "precession"] {
        for k in [
            "lambda_per_s",
            "lambda_per_s_se",
            "omega_rad_s",
            "omega_rad_s_se",
        ] {
            assert!(v["modes"][mode][k].is_number(), "modes.{mode}.{k}: {v}");
        }
    }
    // The case has a trim (delta = 2 deg) and a spin: all four arms fitted.
    for arm in ["K1", "K2", "K3", "K0"] {
        for k in [
            "a_deg",
            "a_deg_se",
            "b_deg",
            "b_deg_se",
            "magnitude_deg",
            "magnitude_deg_se",
            "phase_deg",
            "phase_deg_se",
        ] {
            assert!(v["arms"][arm][k].is_number(), "arms.{arm}.{k}: {v}");
        }
    }
    for c in [
        "cm_alpha",
        "cm_q_plus_alphadot",
        "cm_pbeta",
        "cm_delta_times_delta",
        "phi_delta_deg",
        "path_turn_rad_s",
    ] {
        let x = &v["coefficients"][c];
        assert!(x.is_object(), "coefficients.{c}: {x}");
        for k in ["value", "se", "case"] {
            assert!(x.get(k).is_some(), "coefficients.{c}.{k}: {x}");
        }
    }
    for k in ["fitted", "se", "case"] {
        assert!(v["gyroscopic_check"][k].is_number(), "gyroscopic_check.{k}");
    }
    assert!(v["warnings"].is_array());
    assert_eq!(v["spin"]["fitted"].as_bool(), Some(false));
    assert_eq!(v["spin"]["value_rad_s"].as_f64(), Some(37.7));

    // Without the trim and repose arms, K3 and K0 and what they determine are null.
    let v = fit_json(&csv, &["--no-trim", "--no-repose"]);
    for arm in ["K3", "K0"] {
        assert!(v["arms"][arm].is_null(), "arms.{arm}: {}", v["arms"][arm]);
    }
    for c in ["cm_delta_times_delta", "phi_delta_deg", "path_turn_rad_s"] {
        assert!(v["coefficients"][c].is_null(), "coefficients.{c}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// A 0-3 s history with every third row dropped, a gap 1.0 < t < 1.5,
/// some beta cells and some alpha cells blank and one row with neither.
/// Returns the file, the number of rows with an angle and of angles.
fn irregular_history(dir: &Path) -> (PathBuf, usize, usize, Csv) {
    let csv = sixdof_csv(dir, "regular.csv", &["--t-end", "3", "--dt", "0.02"]);
    let full = Csv::read(&csv);
    assert_eq!(full.rows.len(), 151);
    let (ia, ib) = (full.col("alpha_deg"), full.col("beta_deg"));
    let mut h = full.clone();
    h.rows = full
        .rows
        .iter()
        .enumerate()
        .filter(|(k, _)| {
            let t = full.time(*k);
            k % 3 != 2 && !(t > 1.0 && t < 1.5)
        })
        .map(|(_, r)| r.clone())
        .collect();
    for (n, r) in h.rows.iter_mut().enumerate() {
        match n % 7 {
            2 => r[ib].clear(),
            5 => r[ia].clear(),
            _ => {}
        }
        if n == 10 {
            r[ia].clear();
            r[ib].clear();
        }
    }
    let points = h
        .rows
        .iter()
        .filter(|r| !r[ia].is_empty() || !r[ib].is_empty())
        .count();
    let angles = h
        .rows
        .iter()
        .map(|r| usize::from(!r[ia].is_empty()) + usize::from(!r[ib].is_empty()))
        .sum();
    assert!(points < h.rows.len() && angles < 2 * points);
    let file = dir.join("irregular.csv");
    h.write(&file);
    (file, points, angles, h)
}

#[test]
fn irregular_history_with_a_gap_and_missing_angles_still_recovers_cm_alpha() {
    let dir = scratch("fit-irregular");
    let (file, points, angles, _) = irregular_history(&dir);
    let v = fit_json(&file, &[]);
    assert_eq!(v["points"].as_u64(), Some(points as u64), "{v}");
    assert_eq!(v["angles"].as_u64(), Some(angles as u64), "{v}");
    assert!(angles < 2 * points);
    close(
        "cm_alpha",
        num(&v, "coefficients.cm_alpha.value"),
        -30.0,
        1e-3,
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn custom_column_names_are_read_and_a_missing_column_names_the_file_line_and_option() {
    let dir = scratch("fit-columns");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let mut h = Csv::read(&csv);
    for (from, to) in [("t_s", "time"), ("alpha_deg", "a"), ("beta_deg", "b")] {
        let i = h.col(from);
        h.header[i] = to.to_owned();
    }
    let renamed = dir.join("renamed.csv");
    h.write(&renamed);

    let default = fit_json(&csv, &[]);
    let v = fit_json(
        &renamed,
        &[
            "--t-column",
            "time",
            "--alpha-column",
            "a",
            "--beta-column",
            "b",
        ],
    );
    assert_eq!(v["points"], default["points"]);
    assert_eq!(v["angles"], default["angles"]);
    assert_eq!(v["coefficients"], default["coefficients"]);

    let case = case(CASE);
    let base = ["fit", s(&case), "--history", s(&renamed)];
    for (extra, column, option) in [
        (&[][..], "t_s", "--t-column"),
        (&["--t-column", "time"][..], "alpha_deg", "--alpha-column"),
        (
            &["--t-column", "time", "--alpha-column", "a"][..],
            "beta_deg",
            "--beta-column",
        ),
    ] {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        refused(
            &run(&args),
            &[
                &format!("{}:1: no column \"{column}\"", renamed.display()),
                option,
            ],
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn each_bad_history_cell_is_one_error_naming_the_file_line_and_column() {
    let dir = scratch("fit-bad-cells");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let good = Csv::read(&csv);
    let (it, ia, ib) = (good.col("t_s"), good.col("alpha_deg"), good.col("beta_deg"));
    // Data row 4 is line 6 (the header is line 1); row 3's time repeated
    // does not increase.
    let repeated = good.rows[3][it].clone();
    let edits = [
        ("nan_alpha", ia, "NaN", "alpha_deg", "finite"),
        ("text_beta", ib, "abc", "beta_deg", "a number"),
        (
            "repeated_time",
            it,
            repeated.as_str(),
            "t_s",
            "times must increase",
        ),
        ("empty_time", it, "", "t_s", "a time is required"),
    ];
    for (name, col, cell, column, rule) in edits {
        let mut h = good.clone();
        h.rows[4][col] = cell.to_owned();
        let file = dir.join(format!("{name}.csv"));
        h.write(&file);
        let o = run(&["fit", s(&case(CASE)), "--history", s(&file), "--json"]);
        let err = refused(
            &o,
            &[&format!(
                "tricyclic-compare: error: {}:6: column {column}: {rule}",
                file.display()
            )],
        );
        assert!(o.stdout.is_empty(), "{name}: output on stdout");
        assert_eq!(err.lines().count(), 1, "{name}: not one error: {err}");
    }

    // Four complete rows: 8 angles for 12 unknowns.
    let mut h = good.clone();
    h.rows.truncate(4);
    let file = dir.join("short.csv");
    h.write(&file);
    refused(
        &run(&["fit", s(&case(CASE)), "--history", s(&file)]),
        &[
            &format!("{}:", file.display()),
            "columns alpha_deg, beta_deg",
            "8 angles",
            "12 unknowns",
        ],
    );

    let missing = dir.join("missing.csv");
    refused(
        &run(&["fit", s(&case(CASE)), "--history", s(&missing)]),
        &[&format!("{}: cannot read the history", missing.display())],
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn fit_spin_without_the_trim_arm_is_refused() {
    refused(
        &run(&["fit", s(&case(CASE)), "--fit-spin", "--no-trim"]),
        &["--fit-spin", "--no-trim"],
    );
    // With the trim arm the spin is fitted, near the case's.
    let v = json(&run(&["fit", s(&case(CASE)), "--fit-spin", "--json"]));
    assert_eq!(v["spin"]["fitted"].as_bool(), Some(true));
    close("spin", num(&v, "spin.value_rad_s"), 37.7, 1e-3);
}

#[test]
fn t_start_after_t_end_is_refused_naming_both() {
    let dir = scratch("fit-window-order");
    let csv = sixdof_csv(&dir, "h.csv", &[]);
    let case = case(CASE);
    let window = ["--t-start", "0.8", "--t-end", "0.4"];
    let mut args = vec!["fit", s(&case), "--history", s(&csv)];
    args.extend_from_slice(&window);
    refused(&run(&args), &["--t-start 0.8 is after --t-end 0.4"]);
    // Fitting the case's own 6-DOF: refused the same way, before it runs.
    let mut args = vec!["fit", s(&case)];
    args.extend_from_slice(&window);
    refused(&run(&args), &["--t-start 0.8 is after --t-end 0.4"]);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn out_writes_fit_json_csv_with_one_row_per_point_and_svg() {
    let dir = scratch("fit-out");
    let (file, points, _, history) = irregular_history(&dir);
    let out = dir.join("out");
    let o = run(&[
        "fit",
        s(&case(CASE)),
        "--history",
        s(&file),
        "--out",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!o.stdout.is_empty(), "no table printed");

    let written: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).unwrap()).unwrap();
    assert_eq!(written["points"].as_u64(), Some(points as u64));
    assert_eq!(written["history"].as_str(), Some(s(&file)));

    let csv = Csv::read(&out.join("fit.csv"));
    assert_eq!(
        csv.header.join(","),
        "t_s,alpha_deg,beta_deg,alpha_fit_deg,beta_fit_deg,alpha_residual_deg,beta_residual_deg"
    );
    assert_eq!(csv.rows.len(), points, "one row per history point");
    // The rows are the history's points, in order, with the fit everywhere
    // and a residual only where the data has the angle.
    let (ha, hb) = (history.col("alpha_deg"), history.col("beta_deg"));
    let kept: Vec<&Vec<String>> = history
        .rows
        .iter()
        .filter(|r| !r[ha].is_empty() || !r[hb].is_empty())
        .collect();
    for (row, h) in csv.rows.iter().zip(kept) {
        let t: f64 = row[0].parse().unwrap();
        let ht: f64 = h[history.col("t_s")].parse().unwrap();
        assert!((t - ht).abs() <= 1e-12 * ht.abs().max(1.0), "{t} != {ht}");
        assert_eq!(row[1].is_empty(), h[ha].is_empty(), "alpha at t = {t}");
        assert_eq!(row[2].is_empty(), h[hb].is_empty(), "beta at t = {t}");
        assert!(!row[3].is_empty() && !row[4].is_empty(), "fit at t = {t}");
        assert_eq!(row[5].is_empty(), h[ha].is_empty(), "alpha residual");
        assert_eq!(row[6].is_empty(), h[hb].is_empty(), "beta residual");
        if !row[5].is_empty() {
            let (a, fit, r): (f64, f64, f64) = (
                row[1].parse().unwrap(),
                row[3].parse().unwrap(),
                row[5].parse().unwrap(),
            );
            assert!((a - fit - r).abs() < 1e-9, "residual at t = {t}");
            assert!(r.abs() < 0.05, "alpha residual {r} deg at t = {t}");
        }
    }

    let svg = std::fs::read_to_string(out.join("fit.svg")).unwrap();
    let head = svg.trim_start();
    assert!(
        head.starts_with("<svg") || head.starts_with("<?xml"),
        "fit.svg starts with {:?}",
        &head[..head.len().min(40)]
    );
    assert!(svg.trim_end().ends_with("</svg>"), "fit.svg is cut short");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn t_start_and_t_end_restrict_the_fitted_points() {
    let dir = scratch("fit-window");
    let csv = sixdof_csv(&dir, "h.csv", &["--t-end", "3", "--dt", "0.02"]);
    let h = Csv::read(&csv);
    let (a, b) = (0.51, 2.03);
    let inside: Vec<f64> = (0..h.rows.len())
        .map(|k| h.time(k))
        .filter(|&t| t >= a && t <= b)
        .collect();
    let v = fit_json(&csv, &["--t-start", "0.51", "--t-end", "2.03"]);
    assert_eq!(v["points"].as_u64(), Some(inside.len() as u64));
    assert_eq!(v["t_start_s"].as_f64(), inside.first().copied());
    assert_eq!(v["t_end_s"].as_f64(), inside.last().copied());
    assert_eq!(v["epoch_s"].as_f64(), inside.first().copied());

    // The case's own 6-DOF (grid 0 .. 1.1 s, dt 0.05): 0.3 .. 0.9 s is 13 points.
    let v = json(&run(&[
        "fit",
        s(&case(CASE)),
        "--t-start",
        "0.29",
        "--t-end",
        "0.91",
        "--json",
    ]));
    assert_eq!(v["points"].as_u64(), Some(13));
    assert!((num(&v, "t_start_s") - 0.3).abs() < 1e-12, "{v}");
    assert!((num(&v, "t_end_s") - 0.9).abs() < 1e-12, "{v}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// The limit-cycle shell (cases/limit_cycle_shell.toml: a cubic Magnus
/// moment holds its yaw at 4.2 deg) fitted by the tricyclic motion, which
/// has no limit cycle: before, `fit` returned Cm_alpha = 0.34 for the
/// case's 3.0 with a warning and exit 0; it is a failed fit now.
#[test]
fn a_limit_cycle_history_is_a_failed_fit_with_its_reasons() {
    let dir = scratch("fit-limit-cycle");
    let history = dir.join("limit_cycle.csv");
    let c = case("limit_cycle_shell.toml");
    let o = run(&["sixdof", s(&c), "--csv", s(&history)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&[
        "fit",
        s(&c),
        "--history",
        s(&history),
        "--angles",
        "total",
        "--json",
        "--out",
        s(&dir.join("fit")),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["ok"], Value::Bool(false));
    let why = v["failure"].as_str().unwrap();
    assert!(why.contains("the gyroscopic check fails"), "{why}");
    assert!(why.contains("times the data's noise"), "{why}");
    assert!(
        stderr(&o).contains(&format!(
            "tricyclic-compare: error: {}: the fit of {} failed: {why}",
            s(&c),
            s(&history)
        )),
        "{}",
        stderr(&o)
    );
    // fit.json says so too.
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fit/fit.json")).unwrap()).unwrap();
    assert_eq!(file["ok"], Value::Bool(false));
    assert_eq!(file["failure"], v["failure"]);
}

#[test]
fn a_fit_that_passes_its_checks_says_ok() {
    let history = sixdof_csv(&scratch("fit-ok"), "h.csv", &["--t-end", "3"]);
    let v = fit_json(&history, &["--angles", "total"]);
    assert_eq!(v["ok"], Value::Bool(true));
    assert_eq!(v["failure"], Value::Null);
}
