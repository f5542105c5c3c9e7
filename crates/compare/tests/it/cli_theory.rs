//! `tricyclic-compare theory` end to end: JSON keys and the report's numbers,
//! the CSV history, output directories, and errors with non-zero exits.

use crate::common::{bin, case, history, run, scratch};
use std::path::Path;

fn json(args: &[&str]) -> serde_json::Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

#[test]
fn theory_json_has_the_documented_keys_and_table1_values() {
    let tri = case("vaughn1968_tricyclic.toml");
    let v = json(&["theory", tri.to_str().unwrap(), "--json"]);
    for key in [
        "method",
        "lambda1_per_s",
        "lambda2_per_s",
        "omega1_rad_s",
        "omega2_rad_s",
        "s_g",
        "tau",
        "classification",
        "arms",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    assert_eq!(v["method"], "exact");
    assert_eq!(v["classification"]["shape"], "tricyclic");
    assert_eq!(v["classification"]["trend"], "decaying");
    let f = |x: &serde_json::Value| x.as_f64().unwrap();
    assert!((f(&v["tau"]) - 0.0997).abs() < 5e-5);
    assert!((f(&v["omega1_rad_s"]) - 6.9386).abs() < 5e-5);
    assert!((f(&v["arms"]["K1"]["a_deg"]) - 4.705).abs() < 5e-4);
    assert!((f(&v["arms"]["K2"]["a_deg"]) - 5.354).abs() < 5e-4);
    assert!((f(&v["arms"]["K3"]["a_deg"]) - (-0.0591)).abs() < 5e-5);
    for arm in ["K1", "K2", "K3"] {
        for key in ["a_deg", "b_deg", "magnitude_deg", "phase_deg"] {
            assert!(v["arms"][arm][key].is_f64(), "arms.{arm}.{key}");
        }
    }

    let epi = case("vaughn1968_epicyclic.toml");
    let v = json(&[
        "theory",
        epi.to_str().unwrap(),
        "--json",
        "--method",
        "epicyclic",
    ]);
    assert_eq!(v["method"], "epicyclic");
    assert_eq!(v["classification"]["shape"], "epicyclic");
    assert!((f(&v["omega1_rad_s"]) - 6.9390).abs() < 5e-5);
    assert!((f(&v["arms"]["K1"]["a_deg"]) - 4.5016).abs() < 5e-5);
    assert_eq!(f(&v["arms"]["K3"]["magnitude_deg"]), 0.0);
}

#[test]
fn theory_table_names_every_section() {
    let out = run(&[
        "theory",
        case("vaughn1968_tricyclic.toml").to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "nutation   m1",
        "precession m2",
        "K1",
        "K3",
        "S_g = -0.010035",
        "tau = 0.099676",
        "p/w1 = 5.4334",
        "lambda/w",
        "motion      tricyclic, decaying",
    ] {
        assert!(text.contains(needle), "table lacks {needle:?}:\n{text}");
    }
}

#[test]
fn theory_csv_is_on_the_run_grid() {
    let (header, rows) = history("theory", "vaughn1968_tricyclic.toml", "3", "0.01");
    assert_eq!(header, "t_s,alpha_deg,beta_deg,total_angle_deg");
    assert_eq!(rows.len(), 301);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], k as f64 * 0.01, "t_{k} = k dt");
        assert!((row[3] - row[1].hypot(row[2])).abs() < 1e-12);
    }
    assert!((rows[0][1] - 10.0).abs() < 1e-12 && rows[0][2].abs() < 1e-12);
}

#[test]
fn theory_out_writes_each_case_deterministically() {
    let dir = scratch("theory-out");
    let args = |d: &Path| {
        vec![
            "theory".to_owned(),
            case("vaughn1968_tricyclic.toml").display().to_string(),
            case("vaughn1968_epicyclic.toml").display().to_string(),
            "--out".to_owned(),
            d.display().to_string(),
        ]
    };
    let first = bin().args(args(&dir.join("a"))).output().unwrap();
    let second = bin().args(args(&dir.join("b"))).output().unwrap();
    assert!(first.status.success() && second.status.success());
    assert_eq!(first.stdout, second.stdout);
    for name in ["vaughn1968-tricyclic", "vaughn1968-epicyclic"] {
        for file in ["theory.json", "theory.csv"] {
            let a = std::fs::read(dir.join("a").join(name).join(file)).unwrap();
            let b = std::fs::read(dir.join("b").join(name).join(file)).unwrap();
            assert_eq!(a, b, "{name}/{file} differs between runs");
        }
    }
    let leftovers: Vec<_> = std::fs::read_dir(dir.join("a"))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| n.to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn missing_case_file_fails_with_its_name() {
    let out = run(&["theory", "cases/no_such_case.toml"]);
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        err.trim(),
        "tricyclic-compare: error: cases/no_such_case.toml: cannot read the case file: No such file or directory (os error 2)"
    );
}

#[test]
fn bad_case_fails_but_the_others_still_run() {
    let dir = scratch("theory-bad");
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    std::fs::write(&bad, text.replace("ix = 3.37 ", "ix = -3.37")).unwrap();
    let good = case("vaughn1968_epicyclic.toml");
    let out = run(&[
        "theory",
        bad.to_str().unwrap(),
        good.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("bad.toml: line 9: vehicle.ix must be finite and > 0, got -3.37"),
        "{err}"
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(stdout.lines().count(), 1, "the good case is still reported");
    assert!(stdout.contains("vaughn1968-epicyclic"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn csv_with_several_cases_is_refused() {
    let tri = case("vaughn1968_tricyclic.toml");
    let out = run(&[
        "theory",
        tri.to_str().unwrap(),
        tri.to_str().unwrap(),
        "--csv",
        "x.csv",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--csv writes one history"));
    assert!(!Path::new("x.csv").exists());
}

#[test]
fn unknown_method_lists_the_methods() {
    let out = run(&[
        "theory",
        case("vaughn1968_tricyclic.toml").to_str().unwrap(),
        "--method",
        "nicolaides",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("unknown method `nicolaides`; expected one of exact, vaughn-full, vaughn-simplified, epicyclic"));
}
