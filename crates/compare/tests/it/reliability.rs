//! The command line on inputs that once made it panic, run out of memory,
//! hang, print numbers that mean nothing, lose files or blame the wrong
//! field: one test per class, through the binary only.
//!
//! (Over 500 lines, on purpose: one test per failure class of the issue that
//! asked for them (panics, memory, hangs, undefined numbers, paths,
//! messages), each small, read as one list.)

use crate::common::{s, variant};
use crate::common_fuzz::{
    Outcome, case, csv_cells, is_non_finite_token, long_digit_run, non_finite_csv, output_problems,
    process_problems, run_limited, scratch,
};
use std::path::{Path, PathBuf};
use std::time::Duration;

const T: Duration = Duration::from_secs(60);

fn run(args: &[&str]) -> Outcome {
    run_limited(args, T, None)
}

/// A bundled case with `extra` appended.
fn appended(dir: &Path, file: &str, from: &str, extra: &str) -> PathBuf {
    let text = std::fs::read_to_string(case(from)).unwrap() + "\n" + extra;
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    path
}

/// Asserts the run neither panicked, aborted nor hung.
fn assert_sane(o: &Outcome, what: &str) {
    let p = process_problems(o);
    assert!(
        p.is_empty(),
        "{what}: {p:?}; {}\nstderr: {}",
        o.describe(),
        o.stderr_head(5)
    );
}

/// Asserts the run failed with exit code 1 and a message naming `file`.
fn assert_clean_error(o: &Outcome, file: &Path, what: &str) {
    assert_sane(o, what);
    assert_eq!(o.code(), Some(1), "{what}: stderr: {}", o.stderr_head(5));
    let err = o.stderr_text();
    assert!(
        err.contains(s(file)),
        "{what}: the error does not name {}: {}",
        file.display(),
        o.stderr_head(5)
    );
}

fn summary_json(out: &Path, name: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join(name).join("summary.json")).unwrap())
        .unwrap()
}

/// summary.csv as (header, first row).
fn summary_csv(out: &Path) -> (Vec<String>, Vec<String>) {
    let text = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let mut lines = text.lines();
    let header = csv_cells(lines.next().unwrap());
    let row = csv_cells(lines.next().expect("summary.csv has a row"));
    (header, row)
}

// ---------------------------------------------------------------------------
// Panics.

const SINGULAR: &[(&str, &str)] = &[
    ("ix = 3.37 ", "ix = 1e-110 "),
    ("i = 101.0 ", "i = 1e-110 "),
    (
        "name = \"vaughn1968-tricyclic\"",
        "name = \"singular-inertia\"",
    ),
];

#[test]
fn near_singular_inertia_is_an_error_naming_the_file_not_a_panic() {
    let dir = scratch("singular");
    let file = variant(&dir, "singular.toml", "vaughn1968_tricyclic.toml", SINGULAR);
    let out = dir.join("out");
    for args in [
        vec!["run", s(&file), "--out", s(&out)],
        vec!["sixdof", s(&file), "--json"],
        vec!["check", s(&file)],
    ] {
        let o = run(&args);
        assert_clean_error(&o, &file, &args.join(" "));
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_all_with_a_near_singular_case_still_writes_summary_csv_for_the_good_cases() {
    let dir = scratch("singular-run-all");
    let cases = dir.join("cases");
    std::fs::create_dir_all(&cases).unwrap();
    for good in ["vaughn1968_tricyclic.toml", "vaughn1968_epicyclic.toml"] {
        std::fs::copy(case(good), cases.join(good)).unwrap();
    }
    let bad = variant(
        &cases,
        "singular.toml",
        "vaughn1968_tricyclic.toml",
        SINGULAR,
    );
    let out = dir.join("out");
    let o = run(&["run-all", "--cases", s(&cases), "--out", s(&out)]);
    assert_clean_error(&o, &bad, "run-all");
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap_or_else(|e| {
        panic!(
            "summary.csv not written ({e}); stderr: {}",
            o.stderr_head(5)
        )
    });
    for name in ["vaughn1968-tricyclic,", "vaughn1968-epicyclic,"] {
        assert!(
            summary.lines().any(|l| l.starts_with(name)),
            "summary.csv lacks {name}: {summary}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

// ---------------------------------------------------------------------------
// Unbounded memory.

#[test]
fn rk4_with_a_million_steps_per_output_fails_cleanly_or_runs_in_bounded_memory() {
    // The case's own modest grid (23 points, 0 to 1.1 s): 22 million Rk4
    // steps, which today are all kept (2.5 GB) and the allocation aborts
    // under a 2 GB address-space limit. A run in bounded memory must also
    // finish within the 120 s timeout.
    let dir = scratch("rk4-huge");
    let file = appended(
        &dir,
        "rk4.toml",
        "vaughn1968_tricyclic_nogravity.toml",
        "[sixdof]\nmethod = \"rk4\"\nrk4_steps_per_output = 1000000\n",
    );
    let out = dir.join("out");
    for args in [
        vec!["sixdof", s(&file), "--json"],
        vec!["run", s(&file), "--out", s(&out)],
    ] {
        let o = run_limited(&args, Duration::from_secs(120), Some(2_000_000_000));
        assert_sane(&o, &args.join(" "));
        if o.code() == Some(1) {
            let err = o.stderr_text();
            assert!(
                err.contains(s(&file)) && err.contains("rk4_steps_per_output"),
                "{}: the error should name the file and sixdof.rk4_steps_per_output: {}",
                args[0],
                o.stderr_head(5)
            );
        } else {
            assert_eq!(o.code(), Some(0), "{}", o.stderr_head(5));
        }
    }
    std::fs::remove_dir_all(dir).unwrap();
}

fn sweep_file(dir: &Path, name: &str, axes: &str) -> PathBuf {
    let base = case("vaughn1968_tricyclic_nogravity.toml")
        .canonicalize()
        .unwrap();
    let text = format!(
        "name = \"{name}\"\nbase = {:?}\n{axes}",
        base.display().to_string()
    );
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn assert_sweep_refused(file: &Path, out: &Path, what: &str) {
    let o = run_limited(
        &["sweep", s(file), "--out", s(out), "--threads", "2"],
        T,
        Some(3_000_000_000),
    );
    assert_clean_error(&o, file, what);
}

#[test]
fn sweep_with_sampling_num_u64_max_exits_1_with_a_message() {
    let dir = scratch("sweep-num-max");
    let file = sweep_file(
        &dir,
        "num-max",
        "[[axes]]\npath = \"initial.alpha_deg\"\nrandom = [1.0, 2.0]\n\n\
         [sampling]\nnum = 18446744073709551615\nseed = 1\n",
    );
    assert_sweep_refused(&file, &dir.join("out"), "sampling.num = u64::MAX");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn sweep_with_a_linspace_of_1e18_points_exits_1_with_a_message() {
    let dir = scratch("sweep-linspace-1e18");
    let file = sweep_file(
        &dir,
        "huge-linspace",
        "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 2.0, 1000000000000000000]\n",
    );
    assert_sweep_refused(&file, &dir.join("out"), "linspace of 1e18 points");
    std::fs::remove_dir_all(dir).unwrap();
}

// ---------------------------------------------------------------------------
// Hangs.

#[test]
fn arms_on_a_very_stiff_case_at_a_late_time_finishes_within_30_s() {
    let dir = scratch("arms-stiff");
    let file = variant(
        &dir,
        "stiff.toml",
        "vaughn1968_tricyclic.toml",
        &[
            ("cm_alpha = -30.0 ", "cm_alpha = -1e9 "),
            ("dynamic_pressure = 400.35 ", "dynamic_pressure = 1e12 "),
        ],
    );
    for at in ["1e6", "1e9"] {
        let svg = dir.join(format!("arms-{at}.svg"));
        let o = run_limited(
            &["arms", s(&file), "--at", at, "--out", s(&svg)],
            Duration::from_secs(30),
            Some(3_000_000_000),
        );
        assert_sane(&o, &format!("arms --at {at}"));
        assert!(matches!(o.code(), Some(0 | 1)), "{}", o.stderr_head(5));
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// A statically unstable, non-rolling body grows as e^{6.3 t}: at 100 to
/// 118 s its path reaches 1e270 to 3e307 deg, a range no axis can show
/// (the diagram used to be drawn anyway, with tick labels of 300 digits;
/// a range of that size and a width too small for its magnitude are what
/// can make the plotting library's tick computation loop). The diagram is
/// refused, naming the file, at once.
#[test]
fn arms_of_a_motion_grown_beyond_any_axis_is_refused_at_once() {
    let dir = scratch("arms-unbounded");
    let file = variant(
        &dir,
        "unstable.toml",
        "vaughn1968_epicyclic_nogravity.toml",
        &[
            ("cm_alpha = -30.0 ", "cm_alpha = 30.0 "),
            ("spin_rad_s = 37.7", "spin_rad_s = 0.0"),
        ],
    );
    for at in ["100", "118"] {
        let svg = dir.join(format!("arms-{at}.svg"));
        let o = run_limited(
            &["arms", s(&file), "--at", at, "--out", s(&svg)],
            Duration::from_secs(30),
            Some(3_000_000_000),
        );
        assert_clean_error(&o, &file, &format!("arms --at {at}"));
        assert!(
            o.stderr_text().contains("nothing meaningful to draw"),
            "{}",
            o.stderr_head(5)
        );
        assert!(!svg.exists());
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn sweep_refuses_100000_threads_with_a_message() {
    let dir = scratch("sweep-threads");
    let file = sweep_file(
        &dir,
        "threads",
        "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0, 2.0]\n",
    );
    let o = run_limited(
        &[
            "sweep",
            s(&file),
            "--out",
            s(&dir.join("out")),
            "--threads",
            "100000",
        ],
        Duration::from_secs(30),
        Some(3_000_000_000),
    );
    assert_sane(&o, "sweep --threads 100000");
    assert_eq!(o.code(), Some(1), "{}", o.stderr_head(5));
    assert!(
        o.stderr_text().contains("--threads"),
        "the message should name --threads: {}",
        o.stderr_head(5)
    );
    std::fs::remove_dir_all(dir).unwrap();
}

// ---------------------------------------------------------------------------
// Numbers that mean nothing.

/// The Table I vehicle, gravity off, released at rest: no angle, no rate,
/// no trim, no spin. The 6-DOF stays exactly at zero.
fn at_rest(dir: &Path) -> PathBuf {
    variant(
        dir,
        "rest.toml",
        "vaughn1968_tricyclic_nogravity.toml",
        &[
            ("alpha_deg = 10.0", "alpha_deg = 0.0"),
            ("delta_deg = 2.0", "delta_deg = 0.0"),
            ("spin_rad_s = 37.7", "spin_rad_s = 0.0"),
        ],
    )
}

#[test]
fn run_of_a_body_at_rest_writes_rel_max_as_null_and_an_empty_cell() {
    let dir = scratch("rest-run");
    let file = at_rest(&dir);
    let out = dir.join("out");
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert_sane(&o, "run");
    assert_eq!(o.code(), Some(0), "{}", o.stderr_head(5));
    let j = summary_json(&out, "vaughn1968-tricyclic-nogravity");
    assert!(
        j["error"]["rel_max"].is_null(),
        "summary.json error.rel_max = {}",
        j["error"]["rel_max"]
    );
    let (header, row) = summary_csv(&out);
    let col = header.iter().position(|h| h == "exact_rel_max").unwrap();
    assert_eq!(row[col], "", "summary.csv exact_rel_max");
    let bad = non_finite_csv(&std::fs::read_to_string(out.join("summary.csv")).unwrap());
    assert!(bad.is_empty(), "summary.csv: {bad:?}");
    let problems = output_problems(&out);
    assert!(problems.is_empty(), "{problems:?}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn check_of_a_body_at_rest_judges_max_abs_deg_and_passes_a_perfect_match() {
    let dir = scratch("rest-check");
    let file = at_rest(&dir);
    let text = std::fs::read_to_string(&file).unwrap().replacen(
        "[check]\n",
        "[check]\nmax_abs_deg = 1e-6\n",
        1,
    );
    std::fs::write(&file, text).unwrap();
    let o = run(&["check", s(&file)]);
    assert_sane(&o, "check");
    let stdout = o.stdout_text();
    assert_eq!(
        o.code(),
        Some(0),
        "check should pass a perfect match: stdout: {stdout}\nstderr: {}",
        o.stderr_head(5)
    );
    assert!(
        stdout.contains("PASS") && stdout.contains("max_abs_deg") && !stdout.contains("FAIL"),
        "{stdout}"
    );
    assert!(!stdout.contains("inf"), "{stdout}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// The first value under a key named `key`, anywhere in `v`.
fn find_key<'a>(v: &'a serde_json::Value, key: &str) -> Option<&'a serde_json::Value> {
    match v {
        serde_json::Value::Object(o) => o
            .get(key)
            .or_else(|| o.values().find_map(|x| find_key(x, key))),
        serde_json::Value::Array(a) => a.iter().find_map(|x| find_key(x, key)),
        _ => None,
    }
}

#[test]
fn unstable_body_without_spin_writes_empty_cells_that_agree_with_json_nulls() {
    let dir = scratch("unstable-nospin");
    let file = variant(
        &dir,
        "unstable.toml",
        "vaughn1968_tricyclic_nogravity.toml",
        &[
            ("cm_alpha = -30.0", "cm_alpha = 30.0"),
            ("alpha_deg = 10.0", "alpha_deg = 1.0"),
            ("spin_rad_s = 37.7", "spin_rad_s = 0.0"),
            ("t_end_s = 1.1", "t_end_s = 0.2"),
        ],
    );
    let out = dir.join("out");
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert_sane(&o, "run");
    assert_eq!(o.code(), Some(0), "{}", o.stderr_head(5));
    let text = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let bad = non_finite_csv(&text);
    let j = summary_json(&out, "vaughn1968-tricyclic-nogravity");
    let (header, row) = summary_csv(&out);
    let mut disagree = Vec::new();
    let methods = [
        ("exact_", "exact"),
        ("vaughn_full_", "vaughn-full"),
        ("vaughn_simplified_", "vaughn-simplified"),
        ("epicyclic_", "epicyclic"),
    ];
    for (h, cell) in header.iter().zip(&row) {
        let json = methods
            .iter()
            .find_map(|(prefix, m)| {
                h.strip_prefix(prefix).map(|rest| {
                    j["error_by_method"][m]
                        .get(rest)
                        .cloned()
                        .unwrap_or(serde_json::Value::Null)
                })
            })
            .or_else(|| find_key(&j["theory"], h).cloned());
        let Some(json) = json else { continue };
        let agrees = match &json {
            serde_json::Value::Null => cell.is_empty(),
            serde_json::Value::Number(n) => cell.parse::<f64>().is_ok_and(|x| {
                let y = n.as_f64().unwrap();
                x == y || (x - y).abs() <= 1e-12 * y.abs()
            }),
            _ => true,
        };
        if !agrees {
            disagree.push(format!("{h}: csv {cell:?}, json {json}"));
        }
    }
    assert!(
        bad.is_empty() && disagree.is_empty(),
        "summary.csv non-finite cells: {bad:?}; csv and json disagree: {disagree:?}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn magnus_moment_of_1e308_is_refused_naming_aero_cm_pbeta_or_runs_finite() {
    let dir = scratch("magnus-1e308");
    let file = variant(
        &dir,
        "magnus.toml",
        "vaughn1968_tricyclic_nogravity.toml",
        &[("cm_pbeta = 0.0", "cm_pbeta = 1e308")],
    );
    let out = dir.join("out");
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert_sane(&o, "run");
    match o.code() {
        Some(1) => {
            let err = o.stderr_text();
            assert!(
                err.contains(s(&file)) && err.contains("aero.cm_pbeta"),
                "the error should name the file and aero.cm_pbeta: {}",
                o.stderr_head(5)
            );
        }
        _ => {
            let p = output_problems(&out);
            assert!(p.is_empty(), "{p:?}");
        }
    }
    std::fs::remove_dir_all(dir).unwrap();
}

// ---------------------------------------------------------------------------
// Paths and files.

const CASE_FILES: [&str; 4] = ["history.csv", "summary.json", "alpha_beta.svg", "error.svg"];

#[test]
fn concurrent_runs_into_one_out_dir_leave_complete_case_folders() {
    let dir = scratch("concurrent");
    let file = case("vaughn1968_tricyclic.toml");
    for round in 0..40 {
        let out = dir.join(format!("out{round}"));
        let spawn = || {
            std::process::Command::new(crate::common_fuzz::bin_path())
                .args(["run", s(&file), "--out", s(&out)])
                .env("RUST_BACKTRACE", "0")
                .stdout(std::process::Stdio::null())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        };
        let (a, b) = (spawn(), spawn());
        let results = [a.wait_with_output().unwrap(), b.wait_with_output().unwrap()];
        let mut ok = 0;
        for r in &results {
            let err = String::from_utf8_lossy(&r.stderr);
            match r.status.code() {
                Some(0) => ok += 1,
                Some(1) => assert!(!err.trim().is_empty(), "round {round}: exit 1, no message"),
                c => panic!("round {round}: {c:?}: {err}"),
            }
            assert!(!err.contains("panicked"), "round {round}: {err}");
        }
        let errors: Vec<String> = results
            .iter()
            .map(|r| String::from_utf8_lossy(&r.stderr).trim().to_owned())
            .filter(|e| !e.is_empty())
            .collect();
        assert!(ok >= 1, "round {round}: both runs failed: {errors:?}");
        let mut problems = Vec::new();
        for entry in std::fs::read_dir(&out).unwrap().flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') {
                problems.push(format!("leftover temporary entry {name}"));
            } else if entry.path().is_dir() {
                for f in CASE_FILES {
                    if !entry.path().join(f).exists() {
                        problems.push(format!("{name}/{f} missing"));
                    }
                }
                for inner in std::fs::read_dir(entry.path()).unwrap().flatten() {
                    let n = inner.file_name().to_string_lossy().into_owned();
                    if n.starts_with('.') {
                        problems.push(format!("leftover temporary entry {name}/{n}"));
                    }
                }
            }
        }
        if !out.join("vaughn1968-tricyclic").is_dir() {
            problems.push("no case folder vaughn1968-tricyclic".into());
        }
        if !out.join("summary.csv").is_file() {
            problems.push("no summary.csv".into());
        }
        assert!(
            problems.is_empty(),
            "round {round}: {problems:?}; messages: {errors:?}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_whose_cases_all_fail_keeps_the_existing_summary_csv() {
    let dir = scratch("keep-summary");
    let out = dir.join("out");
    let o = run(&[
        "run",
        s(&case("vaughn1968_tricyclic.toml")),
        "--out",
        s(&out),
    ]);
    assert_eq!(o.code(), Some(0), "{}", o.stderr_head(5));
    let before = std::fs::read(out.join("summary.csv")).unwrap();
    let bad = variant(
        &dir,
        "bad.toml",
        "vaughn1968_tricyclic.toml",
        &[("ix = 3.37 ", "ix = -1.0 ")],
    );
    let o = run(&["run", s(&bad), "--out", s(&out)]);
    assert_clean_error(&o, &bad, "run of a bad case");
    let after = std::fs::read(out.join("summary.csv")).unwrap_or_default();
    assert!(
        after == before,
        "summary.csv replaced:\nbefore: {}\nafter: {}",
        String::from_utf8_lossy(&before).lines().count(),
        String::from_utf8_lossy(&after).lines().count()
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn rerun_keeps_a_file_the_user_added_to_a_case_folder() {
    let dir = scratch("keep-notes");
    let out = dir.join("out");
    let file = case("vaughn1968_tricyclic.toml");
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert_eq!(o.code(), Some(0), "{}", o.stderr_head(5));
    let notes = out.join("vaughn1968-tricyclic").join("notes.txt");
    std::fs::write(&notes, "my notes\n").unwrap();
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert_eq!(o.code(), Some(0), "{}", o.stderr_head(5));
    assert_eq!(
        std::fs::read_to_string(&notes).ok().as_deref(),
        Some("my notes\n"),
        "the rerun removed {}",
        notes.display()
    );
    for f in CASE_FILES {
        assert!(out.join("vaughn1968-tricyclic").join(f).exists(), "{f}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

// ---------------------------------------------------------------------------
// Messages.

#[test]
fn missing_dt_s_is_blamed_on_the_run_table() {
    let dir = scratch("missing-dt");
    let file = variant(
        &dir,
        "nodt.toml",
        "vaughn1968_tricyclic.toml",
        &[("dt_s = 0.05\n", "\n")],
    );
    let o = run(&["theory", s(&file)]);
    assert_clean_error(&o, &file, "theory");
    let err = o.stderr_text();
    // Today: "FILE: line 35, column 1, in [initial]: missing field `dt_s`".
    assert!(
        !err.contains("[initial]") && (err.contains("[run]") || err.contains("run.dt_s")),
        "{err}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn sixdof_method_of_the_wrong_type_names_the_field_and_the_allowed_values() {
    let dir = scratch("method-3");
    let file = appended(
        &dir,
        "m3.toml",
        "vaughn1968_tricyclic.toml",
        "[sixdof]\nmethod = 3\n",
    );
    let o = run(&["sixdof", s(&file)]);
    assert_clean_error(&o, &file, "sixdof");
    let err = o.stderr_text();
    // Today: "FILE: line 51, column 10, in [sixdof]: wanted string or table".
    assert!(err.contains("method"), "the field is not named: {err}");
    for v in ["dop853", "dopri5", "rk4"] {
        assert!(
            err.contains(v),
            "the allowed value {v} is not listed: {err}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_6dof_failure_says_the_6dof_once_per_line() {
    let dir = scratch("tumble");
    let file = variant(
        &dir,
        "tumble.toml",
        "vaughn1968_tricyclic.toml",
        &[
            ("cm_alpha = -30.0", "cm_alpha = 30.0"),
            ("alpha_deg = 10.0", "alpha_deg = 80.0"),
        ],
    );
    for args in [
        vec!["sixdof", s(&file)],
        vec!["run", s(&file), "--out", s(&dir.join("out"))],
    ] {
        let o = run(&args);
        assert_clean_error(&o, &file, args[0]);
        for line in o.stderr_text().lines() {
            assert!(
                line.matches("the 6-DOF").count() <= 1,
                "{}: \"the 6-DOF\" twice: {line}",
                args[0]
            );
            // And each fact once: the reason is not repeated either.
            let tail = line.rsplit(": ").next().unwrap_or("");
            assert!(
                tail.is_empty() || line.matches(tail).count() == 1,
                "{}: the reason is repeated: {line}",
                args[0]
            );
        }
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn an_extreme_value_is_not_printed_with_hundreds_of_digits() {
    let dir = scratch("ix-1e308");
    let file = variant(
        &dir,
        "ix.toml",
        "vaughn1968_tricyclic.toml",
        &[("ix = 3.37 ", "ix = 1e308 ")],
    );
    for command in ["theory", "sixdof", "check"] {
        let o = run(&[command, s(&file)]);
        assert_sane(&o, command);
        assert_eq!(o.code(), Some(1), "{command}");
        let all = o.stderr_text() + &o.stdout_text();
        assert!(all.contains("vehicle.ix"), "{command}: {all}");
        assert!(
            long_digit_run(&all).is_none(),
            "{command}: {}",
            long_digit_run(&all).unwrap()
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn merge_names_the_directory_without_a_valid_sweep_json() {
    let dir = scratch("merge-no-info");
    let missing = dir.join("shard-without-info");
    std::fs::create_dir_all(&missing).unwrap();
    let broken = dir.join("shard-with-broken-info");
    std::fs::create_dir_all(&broken).unwrap();
    std::fs::write(broken.join("sweep.json"), "{}").unwrap();
    for shard in [&missing, &broken] {
        let o = run(&["merge", s(shard), "--out", s(&dir.join("merged"))]);
        assert_sane(&o, "merge");
        assert_eq!(o.code(), Some(1));
        assert!(
            o.stderr_text().contains(s(shard)),
            "the error does not name {}: {}",
            shard.display(),
            o.stderr_head(3)
        );
    }
    assert!(!is_non_finite_token("1.0"));
    std::fs::remove_dir_all(dir).unwrap();
}
