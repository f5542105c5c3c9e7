//! The documentation's description of the output formats (README.md,
//! docs/guide.md and every docs/reference/*.md in name order, read as one
//! text; the tables are in docs/reference/outputs.md) against what the tool
//! writes: the CSV headers (`history.csv`, `summary.csv`, `points.csv`,
//! `theory --csv`, `sixdof --csv`, `identify.csv`) and the JSON keys
//! (`summary.json`, `theory --json` and `theory.json`, `sixdof --json`,
//! `identify --json`, `sweep.json`), so that neither can
//! change without the other.
//!
//! The file names are the tool's own ([`compare::files`]), and the docs'
//! tables of the files `run` writes list exactly those.
//!
//! What is read from them:
//!
//! - a CSV's columns: the backticked, comma-separated list in the table row
//!   of the file (`| `history.csv` | ...`) or in the `--csv FILE` item of a
//!   command's section, with the placeholders of the placeholder table
//!   (`<method>`, `<metric>`, `<axis>`) expanded in order, the first
//!   placeholder of a column varying slowest;
//! - a JSON object's keys: the table after the line `Keys of `...`:`. The
//!   first cell of each row names keys of the object, in backticks; where a
//!   key holds an object (or objects in an array), the backticked names in
//!   the second cell must be exactly the keys found anywhere inside it. The
//!   `theory` of `summary.json`, documented "as `theory --json`", must have
//!   the structure of `theory --json`.
//!
//! Backticked spans that are not names (with spaces, braces or slashes)
//! are prose and ignored.

use crate::common::{case, run, scratch};
use compare::files::{CaseFile, FitFile, FolderFile, IdentifyFile, SweepOutput, TheoryFile};
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// README.md, docs/guide.md and every docs/reference/*.md (in name order),
/// one after the other: the documents that describe what the tool writes.
fn readme() -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut reference: Vec<PathBuf> = std::fs::read_dir(root.join("docs/reference"))
        .expect("docs/reference/")
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "md"))
        .collect();
    reference.sort();
    assert!(
        reference.iter().any(|p| p.ends_with("outputs.md")),
        "docs/reference/outputs.md holds the output tables"
    );
    [root.join("README.md"), root.join("docs/guide.md")]
        .into_iter()
        .chain(reference)
        .map(|f| std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display())))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The backticked spans of a line, in order.
fn spans(line: &str) -> Vec<&str> {
    line.split('`').skip(1).step_by(2).collect()
}

/// A span that names a key or a column: a letter, then letters, digits,
/// `_`, `.` or `-`.
fn is_name(span: &str) -> bool {
    let mut chars = span.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c))
}

fn names(text: &str) -> BTreeSet<String> {
    spans(text)
        .into_iter()
        .filter(|s| is_name(s))
        .map(String::from)
        .collect()
}

/// The cells of a Markdown table row (without the outer pipes).
fn cells(row: &str) -> Vec<&str> {
    let row = row.trim();
    let row = row.strip_prefix('|').unwrap_or(row);
    let row = row.strip_suffix('|').unwrap_or(row);
    row.split('|').map(str::trim).collect()
}

/// The body rows of the table whose header is the line `lines[at]`.
fn table_at<'a>(lines: &[&'a str], at: usize) -> Vec<Vec<&'a str>> {
    lines[at..]
        .iter()
        .take_while(|l| l.trim_start().starts_with('|'))
        .skip(2) // header and separator
        .map(|l| cells(l))
        .collect()
}

/// The body rows of the first table after the line equal to `marker`.
fn table_after<'a>(text: &'a str, marker: &str) -> Vec<Vec<&'a str>> {
    let lines: Vec<&str> = text.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.trim() == marker)
        .unwrap_or_else(|| panic!("the docs have no line `{marker}`"));
    let header = (at + 1..lines.len())
        .find(|&k| !lines[k].trim().is_empty())
        .unwrap_or(lines.len());
    let rows = if header < lines.len() {
        table_at(&lines, header)
    } else {
        Vec::new()
    };
    assert!(!rows.is_empty(), "no table after `{marker}` in the docs");
    rows
}

/// The lines of the README section under the heading `heading`, up to the
/// next heading of the same or a higher level (outside code blocks).
fn section<'a>(text: &'a str, heading: &str) -> Vec<&'a str> {
    let level = heading.chars().take_while(|&c| c == '#').count();
    let mut lines = text.lines().skip_while(|l| *l != heading);
    assert!(
        lines.next().is_some(),
        "the docs have no heading `{heading}`"
    );
    let mut in_code = false;
    lines
        .take_while(|l| {
            if l.starts_with("```") {
                in_code = !in_code;
            }
            let hashes = l.chars().take_while(|&c| c == '#').count();
            in_code || hashes == 0 || hashes > level || !l[hashes..].starts_with(' ')
        })
        .collect()
}

/// The values of each placeholder, from the README's placeholder table
/// (the table whose header starts `| placeholder |`).
fn placeholders(text: &str) -> Vec<(String, Vec<String>)> {
    let lines: Vec<&str> = text.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.starts_with("| placeholder |"))
        .expect("the docs have the placeholder table (docs/reference/outputs.md)");
    table_at(&lines, at)
        .iter()
        .map(|r| {
            let key = spans(r[0])[0].to_owned();
            let values = spans(r[1])
                .into_iter()
                .filter(|s| is_name(s))
                .map(String::from)
                .collect();
            (key, values)
        })
        .collect()
}

/// Expands the README's column list `list` (comma-separated, with
/// placeholders); `<axis>` takes `axes`.
fn expand(text: &str, list: &str, axes: &[String]) -> Vec<String> {
    let mut table = placeholders(text);
    for (key, values) in &mut table {
        if key == "<axis>" {
            assert!(values.is_empty(), "`<axis>` has no fixed values");
            *values = axes.to_vec();
        }
    }
    let mut out = Vec::new();
    for column in list.split(',') {
        let mut expanded = vec![column.to_owned()];
        // Placeholders in the order they appear in the column, the first slowest.
        let mut present: Vec<(usize, &(String, Vec<String>))> = table
            .iter()
            .filter_map(|p| column.find(&p.0).map(|at| (at, p)))
            .collect();
        present.sort_by_key(|(at, _)| *at);
        for (_, (key, values)) in present {
            assert!(!values.is_empty(), "placeholder {key} has no values");
            expanded = expanded
                .iter()
                .flat_map(|c| values.iter().map(move |v| c.replacen(key.as_str(), v, 1)))
                .collect();
        }
        assert!(
            expanded.iter().all(|c| !c.contains('<')),
            "unknown placeholder in the docs' column `{column}`"
        );
        out.extend(expanded);
    }
    out
}

/// The comma-separated column list in the README table row of `file`.
fn row_columns<'a>(text: &'a str, file: &str) -> &'a str {
    labelled_row_columns(text, file, "")
}

/// The columns of the table row of `file` whose first cell is `file`
/// followed by `label` (e.g. ` (with `--reference`)`).
fn labelled_row_columns<'a>(text: &'a str, file: &str, label: &str) -> &'a str {
    let prefix = format!("| `{file}`{label} |");
    let row = text
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("the docs have no table row for `{file}`"));
    comma_list(row, file)
}

fn comma_list<'a>(line: &'a str, what: &str) -> &'a str {
    let lists: Vec<&str> = spans(line)
        .into_iter()
        .filter(|s| s.contains(','))
        .collect();
    assert_eq!(
        lists.len(),
        1,
        "the docs must give the columns of {what} as one backticked, comma-separated list: {line}"
    );
    lists[0]
}

/// The `--csv FILE` column list of the section of `command`.
fn csv_option_columns<'a>(text: &'a str, command: &str) -> &'a str {
    let s = section(text, &format!("## `tricyclic-compare {command}`"));
    let line = s
        .into_iter()
        .find(|l| l.starts_with("- `--csv FILE`:"))
        .unwrap_or_else(|| panic!("the docs' `{command}` section has no `--csv FILE` item"));
    comma_list(line, &format!("`{command} --csv`"))
}

/// Every key anywhere inside `v` (objects, and objects in arrays).
fn nested_keys(v: &Value, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                out.insert(k.clone());
                nested_keys(x, out);
            }
        }
        Value::Array(items) => items.iter().for_each(|x| nested_keys(x, out)),
        _ => {}
    }
}

fn holds_objects(v: &Value) -> bool {
    match v {
        Value::Object(_) => true,
        Value::Array(items) => items.iter().any(holds_objects),
        _ => false,
    }
}

/// The keys of `v`, recursively, with their paths: the structure of an object.
fn structure(v: &Value, path: &str, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                let p = format!("{path}.{k}");
                out.insert(p.clone());
                structure(x, &p, out);
            }
        }
        Value::Array(items) => items
            .iter()
            .for_each(|x| structure(x, &format!("{path}[]"), out)),
        _ => {}
    }
}

fn structure_of(v: &Value) -> BTreeSet<String> {
    let mut s = BTreeSet::new();
    structure(v, "", &mut s);
    s
}

/// Checks `object` against the README's key table after `marker`; returns
/// the rows' second cells by key, for the caller's special cases.
fn check_keys(text: &str, marker: &str, object: &Value) -> Vec<(String, String)> {
    let map = object.as_object().expect("a JSON object");
    let rows = table_after(text, marker);
    let mut documented = BTreeSet::new();
    let mut contents = Vec::new();
    for row in &rows {
        assert!(row.len() >= 2, "{marker}: row {row:?} needs two cells");
        let keys = names(row[0]);
        assert!(!keys.is_empty(), "{marker}: row {row:?} names no key");
        for key in &keys {
            assert!(
                documented.insert(key.clone()),
                "{marker}: `{key}` is documented twice"
            );
            contents.push((key.clone(), row[1].to_owned()));
        }
        let inner: Vec<&Value> = keys.iter().filter_map(|k| map.get(k)).collect();
        if inner.iter().any(|v| holds_objects(v)) {
            let listed = names(row[1]);
            if listed.is_empty()
                && (row[1].contains("as `theory --json`") || row[1].contains("as `fit --json`"))
            {
                continue; // checked by the caller
            }
            let mut found = BTreeSet::new();
            inner.iter().for_each(|v| nested_keys(v, &mut found));
            assert_eq!(
                listed, found,
                "{marker}: the keys inside {keys:?} (docs: left, output: right)"
            );
        }
    }
    let actual: BTreeSet<String> = map.keys().cloned().collect();
    assert_eq!(
        documented, actual,
        "{marker}: the top-level keys (docs: left, output: right)"
    );
    contents
}

fn ok(out: &std::process::Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn header(file: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(file).unwrap();
    text.lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect()
}

fn json_line(stdout: &str) -> Value {
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 1, "one case, one JSON line: {stdout}");
    serde_json::from_str(lines[0]).unwrap()
}

const CASE: &str = "vaughn1968_tricyclic.toml";

#[test]
fn run_files_match_the_readme() {
    let text = readme();
    let dir = scratch("readme-run");
    ok(&run(&[
        "run",
        case(CASE).to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]));
    let case_dir = dir.join("vaughn1968-tricyclic");

    let history = CaseFile::History.name();
    let want = expand(&text, row_columns(&text, history), &[]);
    assert_eq!(want, header(&case_dir.join(history)), "{history}");
    let summary_csv = FolderFile::SummaryCsv.name();
    let want = expand(&text, row_columns(&text, summary_csv), &[]);
    assert_eq!(want, header(&dir.join(summary_csv)), "{summary_csv}");

    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(case_dir.join(CaseFile::Summary.name())).unwrap(),
    )
    .unwrap();
    let contents = check_keys(&text, "Keys of `summary.json`:", &summary);
    let theory_row = contents.iter().find(|(k, _)| k == "theory").unwrap();
    assert!(theory_row.1.contains("as `theory --json`"));
    let theory = json_line(&ok(&run(&[
        "theory",
        case(CASE).to_str().unwrap(),
        "--json",
    ])));
    assert_eq!(
        structure_of(&summary["theory"]),
        structure_of(&theory),
        "summary.json's theory against theory --json"
    );
    let fit_row = contents.iter().find(|(k, _)| k == "fit").unwrap();
    assert!(
        fit_row
            .1
            .contains("as `fit --json` without its ok and failure keys")
    );
    let fit_out = dir.join("fit-out");
    let fit = json_line(&ok(&run(&[
        "fit",
        case(CASE).to_str().unwrap(),
        "--json",
        "--out",
        fit_out.to_str().unwrap(),
    ])));
    check_keys(&text, "Keys of `fit --json`:", &fit);
    let top = |v: &Value| -> BTreeSet<String> { v.as_object().unwrap().keys().cloned().collect() };
    // The harness's fit keeps its warnings; only `fit` judges itself.
    let mut judged = top(&fit);
    assert!(judged.remove("ok") && judged.remove("failure"));
    assert_eq!(
        top(&summary["fit"]),
        judged,
        "summary.json's fit against fit --json"
    );
    let fit_csv = FitFile::Csv.name();
    let want = expand(&text, row_columns(&text, fit_csv), &[]);
    assert_eq!(want, header(&fit_out.join(fit_csv)), "{fit_csv}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn reference_files_match_the_readme() {
    let text = readme();
    let dir = scratch("readme-reference");
    let file = case("vaughn1968_epicyclic.toml");
    let reference = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/reference/vaughn1968_appendix_a_theory.csv");
    ok(&run(&[
        "run",
        file.to_str().unwrap(),
        "--reference",
        reference.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]));
    let case_dir = dir.join("vaughn1968-epicyclic");
    let label = " (with `--reference`)";
    let want = expand(
        &text,
        labelled_row_columns(&text, CaseFile::History.name(), label),
        &[],
    );
    assert_eq!(
        want,
        header(&case_dir.join(CaseFile::History.name())),
        "history.csv with --reference"
    );
    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(case_dir.join(CaseFile::Summary.name())).unwrap(),
    )
    .unwrap();
    check_keys(&text, "Keys of the reference `summary.json`:", &summary);
    assert!(!dir.join(FolderFile::SummaryCsv.name()).exists());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn theory_and_sixdof_outputs_match_the_readme() {
    let text = readme();
    let file = case(CASE);
    let file = file.to_str().unwrap();
    let dir = scratch("readme-commands");

    let theory = json_line(&ok(&run(&["theory", file, "--json"])));
    check_keys(
        &text,
        "Keys of `theory --json` (and of `theory.json`):",
        &theory,
    );
    let out = dir.join("theory-out");
    ok(&run(&["theory", file, "--out", out.to_str().unwrap()]));
    let pretty: Value = serde_json::from_str(
        &std::fs::read_to_string(
            out.join("vaughn1968-tricyclic")
                .join(TheoryFile::Json.name()),
        )
        .unwrap(),
    )
    .unwrap();
    assert_eq!(structure_of(&pretty), structure_of(&theory), "theory.json");
    let csv = dir.join("theory.csv");
    ok(&run(&["theory", file, "--csv", csv.to_str().unwrap()]));
    let want = expand(&text, csv_option_columns(&text, "theory"), &[]);
    assert_eq!(want, header(&csv), "theory --csv");

    let sixdof = json_line(&ok(&run(&["sixdof", file, "--json"])));
    check_keys(&text, "Keys of `sixdof --json`:", &sixdof);
    let csv = dir.join("sixdof.csv");
    ok(&run(&["sixdof", file, "--csv", csv.to_str().unwrap()]));
    let want = expand(&text, csv_option_columns(&text, "sixdof"), &[]);
    assert_eq!(want, header(&csv), "sixdof --csv");
    std::fs::remove_dir_all(dir).unwrap();
}

/// sweeps/small_angle.toml with an absolute base and two points per angle
/// law; returns the file and its axis paths.
fn small_sweep(dir: &Path) -> (PathBuf, Vec<String>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let original = std::fs::read_to_string(root.join("sweeps/small_angle.toml")).unwrap();
    let (mut based, mut shortened) = (false, false);
    let mut axes = Vec::new();
    let text: Vec<String> = original
        .lines()
        .map(|line| {
            if let Some(rest) = line.strip_prefix("base = ") {
                based = true;
                let relative = rest.split('"').nth(1).unwrap();
                let base = root.join("sweeps").join(relative);
                format!("base = {:?}", base.to_str().unwrap())
            } else if line.starts_with("linspace = ") {
                shortened = true;
                "linspace = [1.0, 2.0, 2]".to_owned()
            } else {
                if let Some(rest) = line.strip_prefix("path = ") {
                    axes.push(rest.trim_matches('"').to_owned());
                }
                line.to_owned()
            }
        })
        .collect();
    assert!(
        based && shortened,
        "sweeps/small_angle.toml has a base and a linspace axis"
    );
    let file = dir.join("small.toml");
    std::fs::write(&file, text.join("\n") + "\n").unwrap();
    (file, axes)
}

#[test]
fn sweep_points_match_the_readme() {
    let text = readme();
    let dir = scratch("readme-sweep");
    let (file, axes) = small_sweep(&dir);
    let out = dir.join("out");
    ok(&run(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        "1",
    ]));
    let points = SweepOutput::Points.name();
    let want = expand(&text, row_columns(&text, points), &axes);
    assert_eq!(want, header(&out.join(points)), "{points}");
    let rows = std::fs::read_to_string(out.join(points)).unwrap();
    assert_eq!(rows.lines().count(), 1 + 4);
    let info = out.join(SweepOutput::Info.name());
    let info: Value = serde_json::from_str(&std::fs::read_to_string(info).unwrap()).unwrap();
    check_keys(&text, "Keys of `sweep.json`:", &info);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn the_readers_catch_a_changed_readme() {
    // The parsing itself: a README with a renamed column or a missing key
    // must not pass.
    let text = readme();
    let history = CaseFile::History.name();
    let list = row_columns(&text, history);
    let renamed = text.replace(list, &list.replace("err_deg", "error_deg"));
    assert_ne!(
        expand(&renamed, row_columns(&renamed, history), &[]),
        expand(&text, list, &[])
    );
    let object: Value = serde_json::json!({"case": "x", "grid": {"t0_s": 0.0}});
    let table = "Keys of `x`:\n\n| key | contents |\n|---|---|\n| `case` | the name |\n| `grid` | `t0_s`, `dt_s` |\n";
    let mismatch = std::panic::catch_unwind(|| check_keys(table, "Keys of `x`:", &object));
    assert!(
        mismatch.is_err(),
        "a documented key the output lacks must fail"
    );
    let table = "Keys of `x`:\n\n| key | contents |\n|---|---|\n| `case` | the name |\n| `grid` | `t0_s` |\n";
    check_keys(table, "Keys of `x`:", &object);
    let missing = "Keys of `x`:\n\n| key | contents |\n|---|---|\n| `grid` | `t0_s` |\n";
    let mismatch = std::panic::catch_unwind(|| check_keys(missing, "Keys of `x`:", &object));
    assert!(mismatch.is_err(), "an undocumented key must fail");
}

#[test]
fn identify_files_match_the_readme() {
    let text = readme();
    let dir = scratch("readme-identify");
    let fit = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/reference/vaughn1968_appendix_a_fit.toml");
    ok(&run(&[
        "identify",
        fit.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]));
    let csv = IdentifyFile::Csv.name();
    let want = expand(&text, row_columns(&text, csv), &[]);
    assert_eq!(want, header(&dir.join(csv)), "{csv}");
    let report: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join(IdentifyFile::Json.name())).unwrap(),
    )
    .unwrap();
    check_keys(&text, "Keys of `identify --json`:", &report);
    std::fs::remove_dir_all(dir).unwrap();
}

/// The first cells' backticked names of the table after `marker`.
fn listed_files(text: &str, marker: &str) -> BTreeSet<String> {
    table_after(text, marker)
        .iter()
        .flat_map(|row| spans(row[0]))
        .map(|name| name.trim_end_matches('/').to_owned())
        .collect()
}

#[test]
fn the_readme_lists_the_files_run_writes() {
    let text = readme();
    let written: BTreeSet<String> = CaseFile::SIXDOF
        .iter()
        .chain([&CaseFile::Page])
        .map(|f| f.name().to_owned())
        .collect();
    assert_eq!(
        listed_files(&text, "What `run` writes, per case, in `DIR/<case name>/`:"),
        written,
        "a case's folder (docs: left, the tool: right)"
    );
    let folder: BTreeSet<String> = [
        FolderFile::SummaryCsv,
        FolderFile::SummaryMd,
        FolderFile::Patterns,
        FolderFile::Page,
        FolderFile::SweepPage,
        FolderFile::IdentifyPage,
    ]
    .iter()
    .map(|f| f.name().to_owned())
    .collect();
    assert_eq!(
        listed_files(&text, "and in `DIR/`:"),
        folder,
        "a run's folder (docs: left, the tool: right)"
    );
    // Every file of a case's folder against a reference is one of them.
    assert!(
        CaseFile::REFERENCE
            .iter()
            .all(|f| written.contains(f.name()))
    );
}
