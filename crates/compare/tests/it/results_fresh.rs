//! `results/` is committed; it must be what the tool makes from `cases/`
//! today. Every number of every committed summary.json is compared with a
//! fresh run, to a relative 1e-9 (absolute 1e-12): floating-point noise from a
//! different libm may pass, a changed model or case may not. The README's
//! results table must be the generated one.

use crate::common::{run, scratch};
use serde_json::Value;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Compares two JSON values, numbers to tolerance, and lists the differences.
fn diff(path: &str, a: &Value, b: &Value, out: &mut Vec<String>) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            if (x - y).abs() > 1e-12 + 1e-9 * x.abs().max(y.abs()) {
                out.push(format!("{path}: committed {x}, now {y}"));
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                match y.get(k) {
                    Some(w) => diff(&format!("{path}.{k}"), v, w, out),
                    None => out.push(format!("{path}.{k}: missing now")),
                }
            }
            for k in y.keys().filter(|k| !x.contains_key(*k)) {
                out.push(format!("{path}.{k}: new"));
            }
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            for (i, (v, w)) in x.iter().zip(y).enumerate() {
                diff(&format!("{path}[{i}]"), v, w, out);
            }
        }
        _ if a == b => {}
        _ => out.push(format!("{path}: committed {a}, now {b}")),
    }
}

#[test]
fn committed_results_match_a_fresh_run_all() {
    let dir = scratch("fresh");
    let cases = root().join("cases");
    let out = run(&[
        "run-all",
        "--cases",
        cases.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let committed = root().join("results");
    let mut problems = Vec::new();
    let mut compared = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let fresh = entry.unwrap().path().join("summary.json");
        if !fresh.exists() {
            continue;
        }
        let name = fresh.parent().unwrap().file_name().unwrap();
        let old = committed.join(name).join("summary.json");
        let Ok(old_text) = std::fs::read_to_string(&old) else {
            problems.push(format!(
                "{}: not committed; run the main job",
                old.display()
            ));
            continue;
        };
        let a: Value = serde_json::from_str(&old_text).unwrap();
        let b: Value = serde_json::from_str(&std::fs::read_to_string(&fresh).unwrap()).unwrap();
        diff(&name.to_string_lossy(), &a, &b, &mut problems);
        compared += 1;
    }
    assert!(compared >= 14, "only {compared} cases compared");
    assert!(
        problems.is_empty(),
        "results/ is stale; rerun the main job:\n{}",
        problems.join("\n")
    );

    let table = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let regenerated = compare::report::batch::replace_readme_table(&readme, &table)
        .expect("README has the table markers");
    assert!(
        regenerated == readme,
        "README.md's results table is stale: run `tricyclic-compare run-all --readme README.md`"
    );
    std::fs::remove_dir_all(dir).unwrap();
}
