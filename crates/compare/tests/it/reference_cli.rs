//! `run --reference` and `check --reference` end to end, through the
//! binary: the report's printed Appendix A table against the epicyclic
//! case, the files written, the refused combinations, points with one angle,
//! irregular times, bad cells, and the 6-DOF's own history as the reference
//! (which must give the built-in comparison's numbers).

use crate::common::s;
use crate::common::{case, refused, run, scratch, stderr, stdout};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

const EPICYCLIC: &str = "vaughn1968_epicyclic.toml";
/// Its case name, the directory `run` writes.
const EPICYCLIC_NAME: &str = "vaughn1968-epicyclic";

/// The report's Appendix A theory table (22 rows).
fn appendix_a() -> PathBuf {
    case("reference/vaughn1968_appendix_a_theory.csv")
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

fn num(v: &Value, path: &str) -> f64 {
    let mut x = v;
    for k in path.split('.') {
        x = &x[k];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number: {x}"))
}

/// `run CASE --reference FILE EXTRA... --out OUT`, asserted to succeed.
fn run_reference(case_file: &Path, file: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["run", s(case_file), "--reference", s(file), "--out", s(out)];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.status.success(), "run --reference failed: {}", stderr(&o));
    o
}

/// The reference table with each line `edit`ed (comments and header kept).
fn edited_appendix_a(dir: &Path, name: &str, edit: impl Fn(usize, &str) -> String) -> PathBuf {
    let text = std::fs::read_to_string(appendix_a()).unwrap();
    let mut row = 0;
    let mut out = String::new();
    for line in text.lines() {
        if line.starts_with('#') || line.starts_with("t_s") {
            out += line;
        } else {
            out += &edit(row, line);
            row += 1;
        }
        out.push('\n');
    }
    assert_eq!(row, 22);
    let file = dir.join(name);
    std::fs::write(&file, out).unwrap();
    file
}

/// Data rows of a CSV file (the header left out).
fn data_rows(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(str::to_owned)
        .collect()
}

#[test]
fn check_of_the_appendix_a_table_passes_with_max_abs_deg_near_the_measured_0_0492() {
    let o = run(&[
        "check",
        s(&case(EPICYCLIC)),
        "--reference",
        s(&appendix_a()),
    ]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{}", stderr(&o));
    let pass: Vec<&str> = out.lines().filter(|l| l.starts_with("PASS")).collect();
    assert_eq!(pass.len(), 1, "{out}");
    assert!(!out.contains("FAIL"), "{out}");
    let line = pass[0];
    assert!(
        line.contains(EPICYCLIC_NAME) && line.contains("epicyclic"),
        "{line}"
    );
    let words: Vec<&str> = line.split_whitespace().collect();
    let k = words
        .iter()
        .position(|w| *w == "max_abs_deg")
        .unwrap_or_else(|| panic!("no max_abs_deg in {line}"));
    let value: f64 = words[k + 1].parse().unwrap();
    assert!(value > 0.01 && value < 0.07, "max_abs_deg {value}: {line}");
    assert!((value - 0.0492).abs() < 1e-3, "max_abs_deg {value}: {line}");
}

#[test]
fn check_reference_fails_when_its_limit_is_below_the_error() {
    let dir = scratch("ref-check-tight");
    let text = std::fs::read_to_string(case(EPICYCLIC)).unwrap();
    let from = "max_abs_deg = 0.07 ";
    assert!(text.contains(from));
    let tight = dir.join("tight.toml");
    std::fs::write(&tight, text.replacen(from, "max_abs_deg = 0.04 ", 1)).unwrap();
    let o = run(&["check", s(&tight), "--reference", s(&appendix_a())]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{out}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("FAIL") && l.contains("max_abs_deg") && l.contains("> 4e-2")),
        "{out}"
    );
    assert!(!out.contains("PASS"), "{out}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_with_the_appendix_a_reference_writes_summary_history_and_figure() {
    let dir = scratch("ref-run");
    let o = run_reference(
        &case(EPICYCLIC),
        &appendix_a(),
        &dir,
        &["--method", "epicyclic"],
    );
    assert!(stdout(&o).contains("(22 points)"), "{}", stdout(&o));
    let out = dir.join(EPICYCLIC_NAME);
    for f in ["summary.json", "history.csv", "alpha_beta.svg"] {
        assert!(out.join(f).is_file(), "{f} not written");
    }
    assert!(
        !dir.join("summary.csv").exists(),
        "summary.csv written for a reference run"
    );
    let v = read_json(&out.join("summary.json"));
    let keys = [
        "case",
        "description",
        "reference",
        "method",
        "points",
        "skipped",
        "theory",
        "error",
        "error_by_method",
        "error_extended",
        "error_budget",
        "fit",
        "warnings",
        "check",
        "amplitude_plane",
        "settled_yaw_6dof_deg",
        "verdict",
    ];
    for k in keys {
        assert!(v.get(k).is_some(), "no key {k}");
    }
    assert_eq!(v.as_object().unwrap().len(), keys.len());
    assert_eq!(v["case"].as_str(), Some(EPICYCLIC_NAME));
    assert_eq!(v["reference"].as_str(), Some(s(&appendix_a())));
    assert_eq!(v["method"].as_str(), Some("epicyclic"));
    assert_eq!(v["points"].as_u64(), Some(22));
    assert_eq!(v["skipped"].as_u64(), Some(0));
    let max_abs = num(&v, "error.max_abs_deg");
    assert!(max_abs < 0.07 && max_abs > 0.01, "{max_abs}");
    assert_eq!(
        max_abs,
        num(&v, "error_by_method.epicyclic.max_abs_deg"),
        "error is not the chosen method's"
    );
    // The report computed its table with the simplified arms: the exact
    // arms are further from it.
    let exact = num(&v, "error_by_method.exact.max_abs_deg");
    assert!(exact > max_abs, "exact {exact} <= epicyclic {max_abs}");
    // The table's times (0.05 k, one row left out) lie on one grid from 0.
    assert!(
        v["error_extended"]["max_abs_deg"].is_number(),
        "{}",
        v["error_extended"]
    );

    let rows = data_rows(&out.join("history.csv"));
    assert_eq!(rows.len(), 22);
    let header = std::fs::read_to_string(out.join("history.csv")).unwrap();
    assert!(
        header.starts_with(
            "t_s,alpha_theory_deg,beta_theory_deg,alpha_reference_deg,beta_reference_deg,err_deg"
        ),
        "{}",
        header.lines().next().unwrap()
    );
    let svg = std::fs::read_to_string(out.join("alpha_beta.svg")).unwrap();
    let head = svg.trim_start();
    assert!(head.starts_with("<svg") || head.starts_with("<?xml"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_reference_refuses_two_cases_and_grid_options() {
    let dir = scratch("ref-refused");
    let reference = appendix_a();
    let o = run(&[
        "run",
        s(&case(EPICYCLIC)),
        s(&case("vaughn1968_tricyclic.toml")),
        "--reference",
        s(&reference),
        "--out",
        s(&dir),
    ]);
    refused(&o, &["--reference", "one case", "got 2"]);
    for grid in [["--t-end", "0.5"], ["--dt", "0.01"]] {
        let o = run(&[
            "run",
            s(&case(EPICYCLIC)),
            "--reference",
            s(&reference),
            grid[0],
            grid[1],
            "--out",
            s(&dir),
        ]);
        refused(&o, &[grid[0], "--reference"]);
    }
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "a refused run wrote files"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn check_reference_on_a_case_without_check_reference_fails_naming_the_table() {
    let tricyclic = case("vaughn1968_tricyclic.toml");
    let o = run(&["check", s(&tricyclic), "--reference", s(&appendix_a())]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    let err = stderr(&o);
    assert!(err.contains("[check.reference]"), "{err}");
    assert!(err.contains(s(&tricyclic)), "{err}");
    assert!(
        stdout(&o).lines().any(|l| l.starts_with("FAIL")),
        "{}",
        stdout(&o)
    );
}

#[test]
fn reference_rows_with_one_angle_are_skipped_and_counted() {
    let dir = scratch("ref-one-angle");
    // Blank the beta of data row 3 and the alpha of row 7.
    let file = edited_appendix_a(&dir, "blanks.csv", |k, line| {
        let mut cells: Vec<&str> = line.split(',').collect();
        match k {
            3 => cells[2] = "",
            7 => cells[1] = "",
            _ => {}
        }
        cells.join(",")
    });
    let out = dir.join("out");
    run_reference(&case(EPICYCLIC), &file, &out, &["--method", "epicyclic"]);
    let v = read_json(&out.join(EPICYCLIC_NAME).join("summary.json"));
    assert_eq!(v["points"].as_u64(), Some(20));
    assert_eq!(v["skipped"].as_u64(), Some(2));
    let warnings = v["warnings"].to_string();
    assert!(warnings.contains("2 points"), "{warnings}");
    assert_eq!(
        data_rows(&out.join(EPICYCLIC_NAME).join("history.csv")).len(),
        20
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn non_uniform_reference_times_make_the_extended_theory_not_applicable() {
    let dir = scratch("ref-irregular-times");
    let file = edited_appendix_a(&dir, "moved.csv", |k, line| {
        if k == 6 {
            assert!(line.starts_with("0.35,"), "{line}");
            line.replacen("0.35,", "0.351,", 1)
        } else {
            line.to_owned()
        }
    });
    let out = dir.join("out");
    run_reference(&case(EPICYCLIC), &file, &out, &["--method", "epicyclic"]);
    let v = read_json(&out.join(EPICYCLIC_NAME).join("summary.json"));
    assert_eq!(v["points"].as_u64(), Some(22));
    let why = v["error_extended"]["error"].as_str().unwrap_or_else(|| {
        panic!(
            "error_extended is not 'not applicable': {}",
            v["error_extended"]
        )
    });
    assert!(why.contains("uniform grid"), "{why}");
    assert!(v["error_by_method"]["exact"]["max_abs_deg"].is_number());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn reference_columns_are_named_by_option_and_a_bad_cell_names_file_line_and_column() {
    let dir = scratch("ref-columns");
    let text = std::fs::read_to_string(appendix_a()).unwrap();
    let renamed = dir.join("renamed.csv");
    std::fs::write(
        &renamed,
        text.replacen("t_s,alpha_deg,beta_deg", "time,a,b", 1),
    )
    .unwrap();
    let out = dir.join("out");
    run_reference(
        &case(EPICYCLIC),
        &renamed,
        &out,
        &[
            "--method",
            "epicyclic",
            "--t-column",
            "time",
            "--alpha-column",
            "a",
            "--beta-column",
            "b",
        ],
    );
    let v = read_json(&out.join(EPICYCLIC_NAME).join("summary.json"));
    assert_eq!(v["points"].as_u64(), Some(22));
    // Without the options the header has no t_s.
    let o = run(&[
        "run",
        s(&case(EPICYCLIC)),
        "--reference",
        s(&renamed),
        "--out",
        s(&dir.join("out2")),
    ]);
    refused(
        &o,
        &[
            &format!("{}:1: no column \"t_s\"", renamed.display()),
            "--t-column",
        ],
    );

    // A text alpha on data row 4: the header is line 9 (8 comment lines).
    let header_line = text.lines().position(|l| l.starts_with("t_s")).unwrap() + 1;
    let bad = edited_appendix_a(&dir, "bad.csv", |k, line| {
        if k == 4 {
            let cells: Vec<&str> = line.split(',').collect();
            format!("{},x,{}", cells[0], cells[2])
        } else {
            line.to_owned()
        }
    });
    let epicyclic = case(EPICYCLIC);
    let out3 = dir.join("out3");
    for command in ["run", "check"] {
        let mut args = vec![command, s(&epicyclic), "--reference", s(&bad)];
        if command == "run" {
            args.extend(["--out", s(&out3)]);
        }
        refused(
            &run(&args),
            &[&format!(
                "{}:{}: column alpha_deg: a number",
                bad.display(),
                header_line + 5
            )],
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// The cases whose own 6-DOF history is used as the reference.
const SELF_CASES: [(&str, &str); 3] = [
    ("vaughn1968_tricyclic.toml", "vaughn1968-tricyclic"),
    ("vaughn1968_epicyclic.toml", "vaughn1968-epicyclic"),
    (
        "vaughn1968_tricyclic_nogravity.toml",
        "vaughn1968-tricyclic-nogravity",
    ),
];

/// For each of `SELF_CASES`: `sixdof --csv`, then `run --reference` of that
/// CSV (read with `columns`) and a plain `run`, both `--method exact`.
/// Returns (case name, reference summary, built-in summary).
fn own_history_as_reference(tag: &str, columns: &[&str]) -> Vec<(String, Value, Value)> {
    let dir = scratch(tag);
    let mut out = Vec::new();
    for (file, name) in SELF_CASES {
        let case_file = case(file);
        let csv = dir.join(format!("{name}.csv"));
        let o = run(&["sixdof", s(&case_file), "--csv", s(&csv)]);
        assert!(o.status.success(), "{}", stderr(&o));
        let mut extra = vec!["--method", "exact"];
        extra.extend_from_slice(columns);
        let reference = dir.join("reference");
        run_reference(&case_file, &csv, &reference, &extra);
        let builtin = dir.join("builtin");
        let o = run(&[
            "run",
            s(&case_file),
            "--method",
            "exact",
            "--out",
            s(&builtin),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        out.push((
            name.to_owned(),
            read_json(&reference.join(name).join("summary.json")),
            read_json(&builtin.join(name).join("summary.json")),
        ));
    }
    std::fs::remove_dir_all(dir).unwrap();
    out
}

/// Compares `keys` of the two summaries to 1e-9 relative; returns the
/// disagreements as text.
fn disagreements(results: &[(String, Value, Value)], keys: &[&str]) -> Vec<String> {
    let mut bad = Vec::new();
    for (name, reference, builtin) in results {
        assert_eq!(reference["points"], builtin["theory"]["grid"]["points"]);
        for key in keys {
            let (a, b) = (num(reference, key), num(builtin, key));
            if ((a - b) / b).abs() > 1e-9 {
                bad.push(format!(
                    "{name} {key}: reference {a:e}, run {b:e} (ratio {:.6})",
                    a / b
                ));
            }
        }
    }
    bad
}

/// The history `sixdof --csv` writes, read with the default columns
/// (alpha_deg, beta_deg), as the reference of its own case: the summary
/// warns that the file's total-angle columns are the ones the built-in
/// comparison uses.
#[test]
fn sixdof_history_default_columns_as_reference_warn_of_the_total_angle_form() {
    let results = own_history_as_reference("ref-self-default", &[]);
    for (name, reference, _) in &results {
        let warnings = reference["warnings"].as_array().unwrap();
        assert!(
            warnings
                .iter()
                .any(|w| w.as_str().unwrap().contains("xi_alpha_deg")),
            "{name}: {warnings:?}"
        );
    }
}

/// The same with the total-angle columns xi_alpha_deg, xi_beta_deg (the
/// 6-DOF's xi_6, which `run` compares with): every method's error and the
/// extended theory's are the plain `run`'s.
#[test]
fn sixdof_total_angle_columns_as_reference_give_the_builtin_errors_of_every_method() {
    let results = own_history_as_reference(
        "ref-self-xi",
        &[
            "--alpha-column",
            "xi_alpha_deg",
            "--beta-column",
            "xi_beta_deg",
        ],
    );
    let mut keys = Vec::new();
    for m in ["exact", "vaughn-full", "vaughn-simplified", "epicyclic"] {
        for metric in ["rel_max", "max_abs_deg", "rms_deg"] {
            keys.push(format!("error_by_method.{m}.{metric}"));
        }
    }
    keys.push("error_extended.rel_max".to_owned());
    keys.push("error_extended.max_abs_deg".to_owned());
    let keys: Vec<&str> = keys.iter().map(String::as_str).collect();
    let bad = disagreements(&results, &keys);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The report's own 6-DOF columns of Appendix A (22 rows from its scan),
/// fitted with the tricyclic motion: Cm_alpha is Table I's -30 within its
/// standard error's few times (-29.99 +- 0.035), but the damping comes out
/// near -1927 +- 44, more than ten standard errors above Table I's -1400:
/// the report's 6-DOF held something Table I does not list.
#[test]
fn appendix_a_6dof_columns_fit_to_a_damping_above_table_i() {
    let history = case("reference/vaughn1968_appendix_a_6dof.csv");
    let o = run(&[
        "fit",
        s(&case(EPICYCLIC)),
        "--history",
        s(&history),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let (cm, cm_se) = (
        num(&v, "coefficients.cm_alpha.value"),
        num(&v, "coefficients.cm_alpha.se"),
    );
    assert!((cm + 30.0).abs() < 3.0 * cm_se, "Cm_alpha {cm} +- {cm_se}");
    let (damping, se) = (
        num(&v, "coefficients.cm_q_plus_alphadot.value"),
        num(&v, "coefficients.cm_q_plus_alphadot.se"),
    );
    eprintln!("Appendix A 6-DOF: Cm_q + Cm_alphadot = {damping} +- {se}");
    assert!((damping + 1927.0).abs() < 10.0, "{damping}");
    assert!((damping + 1400.0).abs() > 10.0 * se, "{damping} +- {se}");
}

/// `identify` on a fit file of the Appendix A 6-DOF columns with `free`
/// (and a 5 slug mass), as JSON.
fn identify_appendix_a(free: &[&str]) -> Value {
    let dir = scratch("identify-appendix-a");
    let fit = dir.join(format!("fit-{}.toml", free.len()));
    let list: Vec<String> = free.iter().map(|p| format!("\"{p}\"")).collect();
    std::fs::write(
        &fit,
        format!(
            "name = \"a\"\nfree = [{}]\n[[flight]]\ncase = \"{}\"\nhistory = \"{}\"\nset = {{ \"vehicle.mass\" = 5.0 }}\n",
            list.join(", "),
            case(EPICYCLIC).display(),
            case("reference/vaughn1968_appendix_a_6dof.csv").display()
        ),
    )
    .unwrap();
    let o = run(&["identify", s(&fit), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["converged"], true, "{}", v["stop_reason"]);
    v
}

/// The coefficient `path` of an identification: value and se.
fn coefficient(v: &Value, path: &str) -> (f64, f64) {
    let c = v["coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["path"] == path)
        .unwrap_or_else(|| panic!("no {path}"));
    (num(c, "value"), num(c, "se"))
}

/// The report's 6-DOF damps faster than Table I's damping alone: this
/// tool's 6-DOF fitted to its Appendix A columns needs a damping 39 %
/// larger, or Table I's damping and a normal force, which fits better; with
/// both free the 1.1 s cannot separate them, and a warning says so (the
/// bundled fit file; docs/guide.md, Identification).
#[test]
fn appendix_a_6dof_is_table_i_damping_with_a_normal_force() {
    let damping = identify_appendix_a(&["aero.cm_alpha", "aero.cm_q_plus_alphadot"]);
    let (cm, cm_se) = coefficient(&damping, "aero.cm_alpha");
    assert!((cm + 30.0).abs() < 3.0 * cm_se, "Cm_alpha {cm} +- {cm_se}");
    let (h, h_se) = coefficient(&damping, "aero.cm_q_plus_alphadot");
    eprintln!(
        "damping alone: {h} +- {h_se}, rms {}",
        damping["residual_rms_deg"]
    );
    assert!((h + 1400.0).abs() > 8.0 * h_se, "{h} +- {h_se}");

    let lift = identify_appendix_a(&["aero.cm_alpha", "aero.cn_alpha"]);
    let (cn, cn_se) = coefficient(&lift, "aero.cn_alpha");
    eprintln!(
        "normal force with Table I's damping: {cn} +- {cn_se}, rms {}",
        lift["residual_rms_deg"]
    );
    assert!(cn > 10.0 * cn_se, "{cn} +- {cn_se}");
    assert!(num(&lift, "residual_rms_deg") < 0.95 * num(&damping, "residual_rms_deg"));

    let o = run(&[
        "identify",
        s(&case("reference/vaughn1968_appendix_a_fit.toml")),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let both: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let (h, h_se) = coefficient(&both, "aero.cm_q_plus_alphadot");
    let (cn3, cn3_se) = coefficient(&both, "aero.cn_alpha");
    eprintln!("both: damping {h} +- {h_se}, normal force {cn3} +- {cn3_se}");
    assert!((h + 1400.0).abs() < 3.0 * h_se, "{h} +- {h_se}");
    assert!(h_se > 5.0 * coefficient(&damping, "aero.cm_q_plus_alphadot").1);
    let warned = both["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("aero.cm_q_plus_alphadot") && w.contains("aero.cn_alpha")
    });
    assert!(warned, "{}", both["warnings"]);
}
