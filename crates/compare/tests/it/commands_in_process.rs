//! The commands are library functions: they run in-process, without the
//! binary, and give the same files.

use clap::Parser;
use compare::commands::{Cli, execute};
use std::path::Path;
use std::process::ExitCode;

#[test]
fn run_and_theory_run_in_process() {
    let dir = std::env::temp_dir().join(format!("compare-in-process-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/vaughn1968_tricyclic.toml");
    let (case, out) = (case.to_str().unwrap(), dir.to_str().unwrap());

    let cli = Cli::parse_from(["tricyclic-compare", "run", case, "--out", out]);
    assert_eq!(execute(cli).unwrap(), ExitCode::SUCCESS);
    for file in ["history.csv", "summary.json", "alpha_beta.svg", "error.svg"] {
        assert!(
            dir.join("vaughn1968-tricyclic").join(file).is_file(),
            "{file}"
        );
    }
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("vaughn1968-tricyclic/summary.json")).unwrap(),
    )
    .unwrap();
    let rel = summary["error"]["rel_max"].as_f64().unwrap();
    // The report's "approximately 1.5%"; measured 0.62%.
    assert!(rel > 0.005 && rel < 0.015, "rel_max = {rel}");

    // theory --out writes beside run's files and keeps them.
    let cli = Cli::parse_from(["tricyclic-compare", "theory", case, "--out", out]);
    assert_eq!(execute(cli).unwrap(), ExitCode::SUCCESS);
    assert!(dir.join("vaughn1968-tricyclic/theory.json").is_file());
    assert!(dir.join("vaughn1968-tricyclic/summary.json").is_file());

    // A missing case is an error of that case: exit code 1, not an Err.
    let missing = dir.join("missing.toml");
    let cli = Cli::parse_from(["tricyclic-compare", "theory", missing.to_str().unwrap()]);
    assert_eq!(execute(cli).unwrap(), ExitCode::FAILURE);
    std::fs::remove_dir_all(&dir).unwrap();
}
