//! `tricyclic-compare identify` end to end, through the binary: the bundled
//! Appendix A fit file with `--json` and `--out` (files, stale figures,
//! reproducibility), every broken input's message, a fit that does not
//! converge, and trial steps the 6-DOF cannot run.

use crate::common::{case, refused, run, s, scratch, stderr, stdout, variant};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

/// The bundled fit file of the report's Appendix A 6-DOF columns.
fn appendix_a() -> PathBuf {
    case("reference/vaughn1968_appendix_a_fit.toml")
}

/// The Appendix A history.
fn appendix_a_history() -> PathBuf {
    case("reference/vaughn1968_appendix_a_6dof.csv")
}

/// stdout as the one JSON object of `--json` (whatever the exit code).
fn json(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not one JSON object ({e}): {}\nstderr: {}",
            stdout(o),
            stderr(o)
        )
    })
}

/// Asserts that no number in `v` is missing for a non-finite one: JSON
/// has no NaN or infinity, so serde_json parsing the text is the check of
/// the text; here every number must also be finite as f64.
fn all_finite(v: &Value, at: &str) {
    match v {
        Value::Number(n) => {
            let x = n.as_f64().unwrap();
            assert!(x.is_finite(), "{at} = {x}");
        }
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| all_finite(x, &format!("{at}[{i}]"))),
        Value::Object(o) => o
            .iter()
            .for_each(|(k, x)| all_finite(x, &format!("{at}.{k}"))),
        _ => {}
    }
}

/// Asserts every cell of identify.csv below its header is empty or a
/// finite number; returns the rows.
fn finite_csv(path: &Path) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(path).unwrap();
    let rows: Vec<Vec<String>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    for (i, r) in rows.iter().enumerate() {
        for c in r.iter().filter(|c| !c.is_empty()) {
            let x: f64 = c
                .parse()
                .unwrap_or_else(|_| panic!("{}: row {i}: {c:?} is not a number", s(path)));
            assert!(x.is_finite(), "{}: row {i}: {c}", s(path));
        }
    }
    rows
}

/// `identify FIT EXTRA...`.
fn identify(fit: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["identify", s(fit)];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn the_appendix_a_fit_file_writes_its_report_csv_and_figure_and_removes_stale_figures() {
    let o = identify(&appendix_a(), &["--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    all_finite(&v, "stdout");
    assert_eq!(v["converged"], true);
    assert_eq!(v["flights"].as_array().unwrap().len(), 1);
    assert_eq!(v["observed_angles"], 46);
    let paths: Vec<&str> = v["coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["path"].as_str().unwrap())
        .collect();
    assert_eq!(
        paths,
        ["aero.cm_alpha", "aero.cm_q_plus_alphadot", "aero.cn_alpha"]
    );

    let dir = scratch("identify_cli_out");
    std::fs::write(dir.join("flight-3.svg"), "<svg/>").unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let read = |name: &str| std::fs::read(dir.join(name)).unwrap();
    let o = identify(&appendix_a(), &["--out", s(&dir)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("aero.cm_alpha"), "{}", stdout(&o));
    assert!(!dir.join("flight-3.svg").exists(), "a stale figure is kept");
    assert_eq!(read("notes.txt"), b"mine");
    let svg = String::from_utf8(read("flight-0.svg")).unwrap();
    assert!(svg.contains("<svg"), "flight-0.svg is not an SVG");
    let file: Value = serde_json::from_slice(&read("identify.json")).unwrap();
    all_finite(&file, "identify.json");
    // The file is the report --json prints.
    assert_eq!(file, v);
    let csv = String::from_utf8(read("identify.csv")).unwrap();
    assert_eq!(
        csv.lines().next().unwrap(),
        "flight,t_s,alpha_deg,beta_deg,xi_alpha_deg,xi_beta_deg,theta_deg,psi_deg,x,y,z,alpha_6dof_deg,beta_6dof_deg,xi_alpha_6dof_deg,xi_beta_6dof_deg,theta_6dof_deg,psi_6dof_deg,x_6dof,y_6dof,z_6dof,alpha_linear_deg,beta_linear_deg"
    );
    let rows = finite_csv(&dir.join("identify.csv"));
    assert_eq!(rows.len(), 23);
    assert!(rows.iter().all(|r| r.len() == 22 && r[0] == "0"), "{csv}");
    // The aerodynamic angles measured, the other forms' and the positions'
    // columns empty; the 6-DOF in every form and both fits there.
    let empty: Vec<usize> = (4..11).collect();
    assert!(
        rows.iter().all(|r| r
            .iter()
            .enumerate()
            .all(|(i, c)| c.is_empty() == empty.contains(&i))),
        "every angle of the Appendix A table and both fits are there:\n{csv}"
    );

    let (json1, csv1) = (read("identify.json"), read("identify.csv"));
    let o = identify(&appendix_a(), &["--out", s(&dir)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        read("identify.json") == json1,
        "identify.json differs run to run"
    );
    assert!(
        read("identify.csv") == csv1,
        "identify.csv differs run to run"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// A fit file `dir/fit.toml` over the bundled epicyclic case with
/// `history` freeing `free` (TOML array text).
fn fit_file(dir: &Path, free: &str, history: &str) -> PathBuf {
    let path = dir.join("fit.toml");
    std::fs::write(
        &path,
        format!(
            "name = \"cli\"\nfree = {free}\n\n[[flight]]\ncase = \"{}\"\nhistory = \"{history}\"\n",
            s(&case("vaughn1968_epicyclic.toml"))
        ),
    )
    .unwrap();
    path
}

#[test]
fn broken_inputs_name_the_fit_file_the_flight_and_the_field() {
    let dir = scratch("identify_cli_errors");
    let history = s(&appendix_a_history()).to_owned();
    std::fs::write(
        dir.join("few.csv"),
        "t_s,alpha_deg,beta_deg\n0.05,9,1\n0.1,8,2\n0.2,7,\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("ragged.csv"),
        "t_s,alpha_deg,beta_deg\n0,1,2\n0.1,2\n",
    )
    .unwrap();
    let mut binary = b"t_s,alpha_deg,beta_deg\n0,1,".to_vec();
    binary.extend([0xF0, 0x9F, 0x00, 0xFF, b'\n']);
    std::fs::write(dir.join("binary.csv"), binary).unwrap();
    let cases: [(&str, &str, &[&str]); 6] = [
        (
            "[\"aero.cm_alpha\"]",
            "nowhere.csv",
            &["flight[0]", "nowhere.csv", "cannot read the history"],
        ),
        (
            "[\"aero.nonsense\"]",
            &history,
            &["flight[0]", "free path aero.nonsense is not a number field"],
        ),
        (
            "[\"name\"]",
            &history,
            &["flight[0]", "free path name is not a number field"],
        ),
        (
            "[\"aero.cm_alpha\"]",
            "few.csv",
            &[
                "5 measured values (5 angles, 0 position components), too few for the fit's 5 unknowns",
            ],
        ),
        (
            "[\"aero.cm_alpha\"]",
            "ragged.csv",
            &["flight[0]", "ragged.csv:3", "not a CSV row"],
        ),
        (
            "[\"aero.cm_alpha\"]",
            "binary.csv",
            &["flight[0]", "binary.csv:2", "not UTF-8"],
        ),
    ];
    for (free, history, needles) in cases {
        let fit = fit_file(&dir, free, history);
        let o = identify(&fit, &["--json"]);
        let e = refused(&o, needles);
        assert!(e.contains(s(&fit)), "the fit file is not named: {e}");
        assert!(!e.contains("panicked"), "{e}");
        assert!(
            stdout(&o).is_empty(),
            "a report after an error: {}",
            stdout(&o)
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_history_time_before_launch_names_the_fit_file_the_flight_and_the_time() {
    let dir = scratch("identify_cli_before_launch");
    std::fs::write(
        dir.join("early.csv"),
        "t_s,alpha_deg,beta_deg\n-0.1,10,0\n0.05,9,1\n0.1,8,2\n0.2,7,2\n0.3,5,3\n0.4,1,1\n",
    )
    .unwrap();
    let fit = fit_file(&dir, "[\"aero.cm_alpha\"]", "early.csv");
    let e = refused(
        &identify(&fit, &[]),
        &["early.csv", "-0.1 s is before launch", "flight[0]"],
    );
    assert!(e.contains(s(&fit)), "the fit file is not named: {e}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_fit_that_does_not_converge_exits_non_zero_with_the_last_iterate() {
    // The Appendix A fit takes 3 iterations from its linear-fit start.
    let fit = appendix_a();
    let o = identify(&fit, &["--json", "--max-iterations", "1"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v = json(&o);
    all_finite(&v, "stdout");
    assert_eq!(v["converged"], false);
    assert_eq!(v["iterations"], 1);
    assert!(v["coefficients"][0]["value"].is_f64(), "{v}");
    let e = stderr(&o);
    assert!(e.contains(s(&fit)), "{e}");
    assert!(e.contains("not converged"), "{e}");
    assert!(e.contains("iteration limit of 1"), "{e}");
    assert!(!e.contains("panicked"), "{e}");
    // The table says it too, and the exit code is the same.
    let o = identify(&fit, &["--max-iterations", "1"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("not converged"), "{}", stdout(&o));
}

#[test]
fn a_trial_whose_6dof_fails_rejects_the_step_not_the_fit() {
    // The transverse inertia free and started at 10 times the report's
    // 101 slug ft^2: the angles go as 1/I, so the first Gauss-Newton steps
    // overshoot to a negative inertia, a case the 6-DOF cannot run. Those
    // trials are rejected and the fit goes on to the report's value.
    let dir = scratch("identify_cli_failed_trial");
    variant(
        &dir,
        "case.toml",
        "vaughn1968_epicyclic.toml",
        &[("i = 101.0 ", "i = 1010.0 ")],
    );
    let fit = dir.join("fit.toml");
    std::fs::write(
        &fit,
        format!(
            "name = \"inertia\"\nfree = [\"vehicle.i\"]\n\n[[flight]]\ncase = \"case.toml\"\nhistory = \"{}\"\n",
            s(&appendix_a_history())
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let o = identify(&fit, &["--json", "--out", s(&out)]);
    let v = json(&o);
    eprintln!(
        "{} after {} iterations, {} rejected steps, {} failed trials (first: {})",
        v["stop_reason"],
        v["iterations"],
        v["rejected_steps"],
        v["failed_trials"],
        v["first_failed_trial"]
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(v["converged"], true);
    let failed = v["failed_trials"].as_u64().unwrap();
    assert!(failed > 0, "no trial failed: {v}");
    assert!(v["rejected_steps"].as_u64().unwrap() >= failed);
    let first = v["first_failed_trial"].as_str().unwrap();
    assert!(first.starts_with("flight[0]: vehicle.i"), "{first}");
    let i = v["coefficients"][0]["value"].as_f64().unwrap();
    assert!((i / 101.0 - 1.0).abs() < 0.01, "vehicle.i = {i}");
    all_finite(&v, "stdout");
    let file: Value =
        serde_json::from_slice(&std::fs::read(out.join("identify.json")).unwrap()).unwrap();
    all_finite(&file, "identify.json");
    assert_eq!(file["failed_trials"].as_u64(), Some(failed));
    assert_eq!(finite_csv(&out.join("identify.csv")).len(), 23);
    std::fs::remove_dir_all(dir).unwrap();
}
