//! The failure classes of the hostile run over the bundled cases
//! (`tools/hostile/mutate_cases.py`), one test each, through the binary:
//! a panic in a table lookup at a non-finite state, NaN/inf/300-digit text
//! in a message, a message that blames a field that was not changed, and a
//! grid or step budget that would allocate gigabytes.

use crate::common::{case, run, scratch, stderr, stdout, sweep};
use crate::common::{s, variant};

/// No NaN or inf as a word, no run of more than 20 digits.
fn assert_no_bad_numbers(text: &str, what: &str) {
    for word in text.split(|c: char| !c.is_ascii_alphanumeric()) {
        let w = word.to_ascii_lowercase();
        assert!(
            !matches!(w.as_str(), "nan" | "inf" | "infinity"),
            "{what}: `{word}` in {text}"
        );
    }
    let mut run_len = 0;
    for c in text.chars() {
        run_len = if c.is_ascii_digit() { run_len + 1 } else { 0 };
        assert!(run_len <= 20, "{what}: a run of digits in {text}");
    }
}

#[test]
fn alpha_table_body_whose_state_goes_non_finite_fails_cleanly_without_a_panic() {
    let dir = scratch("hostile-alpha-lookup");
    let file = variant(
        &dir,
        "slow.toml",
        "alpha_table_cubic.toml",
        &[("speed = 5000.0", "speed = 0.005")],
    );
    for args in [vec!["sixdof", s(&file), "--json"], vec!["check", s(&file)]] {
        let o = run(&args);
        let text = stdout(&o) + &stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {text}");
        assert!(!text.contains("internal error"), "{args:?}: {text}");
        assert!(!text.contains("panicked"), "{args:?}: {text}");
        assert!(
            text.contains("the 6-DOF run: stopped at t = "),
            "{args:?}: {text}"
        );
        assert_no_bad_numbers(&text, &args.join(" "));
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// A body released at rest (no angle, no rate, no trim) stays at rest: the
/// extended theory has that solution under every angle law, and `check`
/// judges it (max_abs_deg 0), rather than erroring with NaN.
#[test]
fn body_at_rest_sine_law_extended_theory_stays_at_rest() {
    let dir = scratch("hostile-rest");
    let rest = [("alpha_deg = 20.0", "alpha_deg = 0.0")];
    let sine = variant(&dir, "sine.toml", "large_angle_20deg_sine.toml", &rest);
    let table = variant(
        &dir,
        "table.toml",
        "alpha_table_cubic.toml",
        &[("alpha_deg = 10.0", "alpha_deg = 0.0")],
    );
    for file in [&sine, &table] {
        let o = run(&["check", s(file)]);
        let out = stdout(&o) + &stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{out}");
        assert!(out.contains("extended max_abs_deg 0.000000e0"), "{out}");
        assert_no_bad_numbers(&out, "check");
        let dest = dir.join("out");
        let o = run(&["run", s(file), "--out", s(&dest)]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let name = if file == &sine {
            "large-angle-20deg-sine"
        } else {
            "alpha-table-cubic"
        };
        let summary = std::fs::read_to_string(dest.join(name).join("summary.json")).unwrap();
        let json: serde_json::Value = serde_json::from_str(&summary).unwrap();
        assert!(
            json["error_extended"].get("error").is_none(),
            "{}",
            json["error_extended"]
        );
        assert_no_bad_numbers(&summary, "summary.json");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// Every number in a message goes through one rule: NaN and inf as words,
/// never more than 17 digits, and a grid limit that says what it counts.
#[test]
fn messages_never_print_nan_inf_or_long_numbers() {
    let dir = scratch("hostile-words");
    let cases = [
        (
            "ix = 3.37",
            "ix = nan",
            "vehicle.ix must be finite and > 0, got not a number",
        ),
        (
            "ix = 3.37",
            "ix = inf",
            "vehicle.ix must be finite and > 0, got beyond the range of a double",
        ),
        (
            "alpha_deg = 10.0",
            "alpha_deg = -inf",
            "got negative beyond the range of a double",
        ),
    ];
    for (k, (from, to, want)) in cases.into_iter().enumerate() {
        let file = variant(
            &dir,
            &format!("w{k}.toml"),
            "vaughn1968_tricyclic.toml",
            &[(from, to)],
        );
        for args in [vec!["theory", s(&file), "--json"], vec!["check", s(&file)]] {
            let o = run(&args);
            let text = stdout(&o) + &stderr(&o);
            assert!(text.contains(want), "{args:?}: {text}");
            assert_no_bad_numbers(&text, &args.join(" "));
        }
    }
    // The --dt rule names what it counts: the two numbers never print alike.
    let o = run(&[
        "theory",
        s(&case("vaughn1968_tricyclic.toml")),
        "--dt",
        "1.1e-7",
    ]);
    let err = stderr(&o);
    assert!(
        err.contains(
            "--dt = 1.1e-7 makes 10000001 grid points over run.t_end_s = 1.1; at most 1000000 are allowed"
        ),
        "{err}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// A derived quantity out of range names itself, its formula's inputs by
/// their fields and its own value; a boolean is never blamed as a number.
#[test]
fn derived_quantity_out_of_range_is_blamed_on_its_inputs_by_name() {
    let dir = scratch("hostile-derived");
    let cases: [(&str, (&str, &str), &[&str]); 4] = [
        (
            // The trim of the products of inertia over an M_delta that
            // underflows: the theory has its solution (no error at all).
            "mass_asymmetry.toml",
            ("reference_area = 0.442", "reference_area = 5e-324"),
            &[],
        ),
        (
            "vaughn1968_tricyclic.toml",
            (
                "cm_q_plus_alphadot = -1400.0",
                "cm_q_plus_alphadot = -1e300",
            ),
            &["aero.cm_q_plus_alphadot", "(from ", "got -"],
        ),
        (
            "vaughn1968_tricyclic.toml",
            ("i = 101.0", "i = 1e-300"),
            &["vehicle.i"],
        ),
        (
            "vaughn1968_tricyclic.toml",
            ("reference_length = 0.75", "reference_length = 1e300"),
            &["vehicle.reference_length", "(from "],
        ),
    ];
    for (k, (base, edit, needles)) in cases.into_iter().enumerate() {
        let file = variant(&dir, &format!("d{k}.toml"), base, &[edit]);
        for args in [vec!["theory", s(&file), "--json"], vec!["check", s(&file)]] {
            let o = run(&args);
            let text = stdout(&o) + &stderr(&o);
            assert!(!text.contains("flight.gravity must"), "{args:?}: {text}");
            assert!(!text.contains("aero.delta_deg must"), "{args:?}: {text}");
            assert!(!text.contains("initial.alpha_deg must"), "{args:?}: {text}");
            for n in needles {
                assert!(text.contains(n), "{args:?}: `{n}` not in {text}");
            }
            assert_no_bad_numbers(&text, &args.join(" "));
        }
    }
    // The extended theory's yaw of repose: derived from the path turn and
    // the static stiffness, never "flight.gravity must be 0" or the initial
    // angle blamed for it.
    let extended: [(&str, (&str, &str), &[&str]); 2] = [
        (
            "vaughn1968_epicyclic.toml",
            ("cm_alpha = -30.0", "cm_alpha = 0.0"),
            &[
                "the yaw of repose K0",
                "(from flight.gravity, ",
                "aero.cm_alpha",
            ],
        ),
        (
            "alpha_table_cubic.toml",
            ("cm_pbeta = 0.0", "cm_pbeta = 1e150"),
            &[
                "the arms K1, K2 of the quasi-linear theory along the flight (from initial.alpha_deg",
                "aero.cm_pbeta",
            ],
        ),
    ];
    for (k, (base, edit, needles)) in extended.into_iter().enumerate() {
        let file = variant(&dir, &format!("e{k}.toml"), base, &[edit]);
        let o = run(&["theory", "--model", "extended", s(&file), "--json"]);
        let text = stdout(&o) + &stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{text}");
        assert!(!text.contains("flight.gravity must"), "{text}");
        assert!(!text.contains("initial.alpha_deg must"), "{text}");
        for n in needles {
            assert!(text.contains(n), "`{n}` not in {text}");
        }
        assert_no_bad_numbers(&text, "theory --model extended");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// The grid's size is checked in validation, before any buffer is made:
/// for a case, for the --dt flag, and for each sweep point (recorded as
/// failed with the reason while the sweep goes on).
#[test]
fn grid_over_the_point_limit_is_refused_before_allocating() {
    let dir = scratch("hostile-grid");
    let file = variant(
        &dir,
        "fine.toml",
        "vaughn1968_tricyclic.toml",
        &[("dt_s = 0.05", "dt_s = 1.2e-7")],
    );
    let want = "run.dt_s = 1.2e-7 makes 9166667 grid points over run.t_end_s = 1.1; \
                at most 1000000 are allowed";
    for args in [
        vec!["run", s(&file), "--out", s(&dir)],
        vec!["sixdof", s(&file)],
    ] {
        let start = std::time::Instant::now();
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(want), "{}", stderr(&o));
        assert!(
            start.elapsed().as_secs() < 10,
            "{args:?} took {:?}",
            start.elapsed()
        );
    }
    // Rk4's steps are counted against max_steps before the run.
    let rk4 = variant(
        &dir,
        "rk4.toml",
        "vaughn1968_tricyclic.toml",
        &[("dt_s = 0.05", "dt_s = 1e-5\n\n[sixdof]\nmethod = \"rk4\"")],
    );
    let o = run(&["sixdof", s(&rk4)]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("sixdof.rk4_steps_per_output = 16 and sixdof.max_steps = 100000"),
        "{err}"
    );
    // A sweep over the spacing: the fine point fails with the reason, the
    // others run.
    let sweep_file = dir.join("dt.toml");
    std::fs::write(
        &sweep_file,
        format!(
            "name = \"dt\"\nbase = {:?}\n[[axes]]\npath = \"run.dt_s\"\nvalues = [0.05, 1.2e-7, 0.1]\n",
            case("vaughn1968_tricyclic.toml").display().to_string()
        ),
    )
    .unwrap();
    let out = dir.join("sweep");
    let o = sweep(&sweep_file, &out, &[]);
    assert!(o.status.signal_free(), "{}", stderr(&o));
    let points = std::fs::read_to_string(out.join("points.csv")).unwrap();
    let rows: Vec<&str> = points.lines().skip(1).collect();
    assert_eq!(rows.len(), 3, "{points}");
    assert!(rows[0].contains(",ok,"), "{}", rows[0]);
    assert!(rows[1].contains(",failed,"), "{}", rows[1]);
    assert!(
        rows[1].contains("makes 9166667 grid points over run.t_end_s = 1.1"),
        "{}",
        rows[1]
    );
    assert!(rows[2].contains(",ok,"), "{}", rows[2]);
    std::fs::remove_dir_all(dir).unwrap();
}

trait SignalFree {
    fn signal_free(&self) -> bool;
}

impl SignalFree for std::process::ExitStatus {
    fn signal_free(&self) -> bool {
        self.code().is_some()
    }
}

/// 11,000 output intervals of the alpha-table case: the quasi-linear theory
/// once took 16 s of table quadrature for them and was capped at 20,000
/// segments; its steps are now set by the motion, not by the grid, and
/// the run needs no cap.
#[test]
fn alpha_table_extended_theory_on_a_fine_grid_runs_without_a_segment_cap() {
    let table = case("alpha_table_cubic.toml");
    let o = run(&[
        "theory",
        s(&table),
        "--model",
        "extended",
        "--dt",
        "1e-4",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_no_bad_numbers(&stdout(&o), "theory --model extended --dt 1e-4");
}
