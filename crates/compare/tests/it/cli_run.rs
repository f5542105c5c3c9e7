//! `run` and `check` end to end: the files and their columns, and bad input
//! that fails with one message, a non-zero exit and no partial output.

use crate::common::{case, run, scratch};

#[test]
fn run_writes_the_documented_files() {
    let dir = scratch("run-files");
    let out = run(&[
        "run",
        case("vaughn1968_tricyclic.toml").to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let case_dir = dir.join("vaughn1968-tricyclic");
    for f in ["history.csv", "summary.json", "alpha_beta.svg", "error.svg"] {
        assert!(case_dir.join(f).exists(), "{f} missing");
    }
    let history = std::fs::read_to_string(case_dir.join("history.csv")).unwrap();
    assert!(history.starts_with(
        "t_s,alpha_theory_deg,beta_theory_deg,alpha_6dof_deg,beta_6dof_deg,total_angle_6dof_deg,err_deg"
    ));
    assert_eq!(history.lines().count(), 24);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(case_dir.join("summary.json")).unwrap())
            .unwrap();
    for key in [
        "case",
        "method",
        "theory",
        "sixdof",
        "error",
        "error_by_method",
    ] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}");
    }
    for key in [
        "max_abs_deg",
        "rel_max",
        "rms_deg",
        "t_at_max_s",
        "alpha_max_abs_deg",
        "beta_max_abs_deg",
    ] {
        assert!(s["error"][key].is_f64(), "error.{key}");
    }
    for m in ["exact", "vaughn-full", "vaughn-simplified", "epicyclic"] {
        assert!(
            s["error_by_method"][m]["rel_max"].is_f64(),
            "error_by_method.{m}"
        );
    }
    // The report's "approximately 1.5%".
    assert!(s["error"]["rel_max"].as_f64().unwrap() <= 0.015);
    assert!(s["sixdof"]["rhs_evals"].as_u64().unwrap() > 0);
    let svg = std::fs::read_to_string(case_dir.join("alpha_beta.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("alpha (deg)") && svg.contains("beta (deg)"));
    let summary_csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    assert!(summary_csv.starts_with("case,method,shape,trend,s_g,tau,"));
    assert_eq!(summary_csv.lines().count(), 2);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn bad_input_fails_with_one_message_and_no_partial_output() {
    let dir = scratch("run-bad");
    let out_dir = dir.join("out");
    let good = std::fs::read_to_string(case("vaughn1968_epicyclic.toml")).unwrap();
    let cases = [
        (
            "missing.toml",
            None,
            "missing.toml: cannot read the case file",
        ),
        (
            "malformed.toml",
            Some("name = \"x\"\n[vehicle\n"),
            "malformed.toml: line 2",
        ),
        (
            "unknown_key.toml",
            Some(good.replace("speed = 5000.0", "sped = 5000.0").leak() as &str),
            "unknown field `sped`",
        ),
        (
            "invalid.toml",
            Some(
                good.replace("reference_length = 0.75", "reference_length = -0.75")
                    .leak() as &str,
            ),
            "invalid.toml: line 12: vehicle.reference_length must be finite and > 0, got -0.75",
        ),
    ];
    for (name, text, message) in cases {
        let file = dir.join(name);
        if let Some(text) = text {
            std::fs::write(&file, text).unwrap();
        }
        let out = run(&[
            "run",
            file.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(1), "{name}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{name}: one message, got {err}");
        assert!(err.contains(message), "{name}: {err}");
        let entries: Vec<String> = std::fs::read_dir(&out_dir)
            .map(|d| {
                d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        assert!(
            entries.iter().all(|e| e == "summary.csv"),
            "{name}: partial output left behind: {entries:?}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn check_passes_and_fails_on_the_limits() {
    let dir = scratch("check");
    let out = run(&["check", case("vaughn1968_tricyclic.toml").to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("PASS vaughn1968-tricyclic exact rel_max"),
        "{text}"
    );
    let strict = dir.join("strict.toml");
    let body = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    std::fs::write(
        &strict,
        body.replace("max_rel = 0.015 ", "max_rel = 0.001 "),
    )
    .unwrap();
    let out = run(&["check", strict.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("FAIL vaughn1968-tricyclic exact rel_max"),
        "{text}"
    );
    assert!(text.contains("1 of 1 cases fail"), "{text}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn patterns_draw_the_report_families_with_their_classes() {
    let dir = scratch("patterns");
    let out = run(&["patterns", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let fig10 = std::fs::read_to_string(dir.join("figure10_zero_roll.svg")).unwrap();
    for class in ["planar", "elliptical", "circular"] {
        assert!(
            fig10.contains(&format!(": {class}")),
            "Figure 10 lacks a {class} panel"
        );
    }
    let fig11 = std::fs::read_to_string(dir.join("figure11_rolling.svg")).unwrap();
    assert!(
        fig11.contains("|K1 w1| = |K2 w2|"),
        "Figure 11 lacks the cusp panel"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn arms_draws_the_three_arms_head_to_tail() {
    let dir = scratch("arms");
    let file = dir.join("arms.svg");
    let out = run(&[
        "arms",
        case("vaughn1968_tricyclic.toml").to_str().unwrap(),
        "--at",
        "0.5",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&file).unwrap();
    for label in ["K1 (nutation)", "K2 (precession)", "K3 (trim)", "t = 0.5 s"] {
        assert!(svg.contains(label), "arm diagram lacks {label}");
    }
    let out = run(&[
        "arms",
        case("vaughn1968_tricyclic.toml").to_str().unwrap(),
        "--at=-1",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("--at must be a finite time >= 0, got -1")
    );
    std::fs::remove_dir_all(dir).unwrap();
}
