//! Every value a sweep, a fit file's `set` or `with_values` sets reaches the
//! case both models run, and a point's label is what was set (no path accepted
//! and ignored): one sweep per kind of case field (a float,
//! an integer, a boolean, an enumerated string, a cell of a deck's table
//! and a file path), each point's numbers against `run` of the case file
//! that gives the value itself; a deck file named by a value read relative
//! to the base case's folder, replacing the base's deck, and refused at
//! load when it cannot be read or breaks a deck rule; a fit file's `set`
//! of a deck file read relative to the flight's case, and identified on
//! it; `with_values` of a deck file relative to the case's own folder;
//! values at a path inside another's refused, by each of the three, where
//! the one set last would silently undo the other.

use crate::common::{run, s, scratch, sweep};
use case::ValidCase;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The columns of a deck table that a deck file gives.
const DECK_LISTS: &[&str] = &[
    "mach",
    "alpha_deg",
    "cm",
    "cn",
    "cm_q_plus_alphadot",
    "cm_magnus",
    "c_axial",
    "cl_p",
    "cl_delta",
    "cm_delta",
];

/// A scratch folder `dir` with `cases/base.toml` (the deck case, its Cm
/// from `decks/cubic.csv`, flown by Rk4 so that an integer field of the
/// 6-DOF counts), `cases/decks/cubic.csv`, `cases/decks/half.csv` (Cm
/// halved) and an empty `sweeps/`.
fn fixture(name: &str) -> PathBuf {
    let dir = scratch(name);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    std::fs::create_dir_all(dir.join("cases/decks")).unwrap();
    std::fs::create_dir_all(dir.join("sweeps")).unwrap();
    let base = std::fs::read_to_string(root.join("deck_cubic.toml")).unwrap();
    std::fs::write(
        dir.join("cases/base.toml"),
        base + "\n[sixdof]\nmethod = \"rk4\"\n",
    )
    .unwrap();
    let cubic = std::fs::read_to_string(root.join("decks/cubic.csv")).unwrap();
    std::fs::write(dir.join("cases/decks/cubic.csv"), &cubic).unwrap();
    std::fs::write(
        dir.join("cases/decks/half.csv"),
        edit_deck(&cubic, |_, cm| cm * 0.5),
    )
    .unwrap();
    dir
}

/// A deck file's text with each cm changed by `f(alpha_deg, cm)`.
fn edit_deck(text: &str, f: impl Fn(f64, f64) -> f64) -> String {
    let mut out = String::new();
    for line in text.lines() {
        let cells: Vec<&str> = line.split(',').collect();
        match (cells.len(), cells[0].parse::<f64>()) {
            (3, Ok(_)) => {
                let alpha: f64 = cells[1].parse().unwrap();
                let cm: f64 = cells[2].parse().unwrap();
                out += &format!("{},{},{:?}\n", cells[0], cells[1], f(alpha, cm));
            }
            _ => out += &format!("{line}\n"),
        }
    }
    out
}

/// Sets `path` (dotted, with list indices) in `v` to `value`, as a case
/// file would give it: `aero.deck.file` in place of the deck's lists.
fn set_in(v: &mut toml::Value, path: &str, value: toml::Value) {
    if path == "aero.deck.file" {
        let deck = v["aero"]["deck"].as_table_mut().unwrap();
        deck.retain(|k, _| !DECK_LISTS.contains(&k));
        deck.insert("file".into(), value);
        return;
    }
    let mut cur = v;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        let (key, rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        let indices: Vec<usize> = rest
            .split(['[', ']'])
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect();
        let table = cur.as_table_mut().unwrap();
        if i + 1 == parts.len() && indices.is_empty() {
            table.insert(key.to_owned(), value);
            return;
        }
        cur = table
            .entry(key.to_owned())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        for (n, &index) in indices.iter().enumerate() {
            cur = &mut cur.as_array_mut().unwrap()[index];
            if i + 1 == parts.len() && n + 1 == indices.len() {
                *cur = value;
                return;
            }
        }
    }
}

/// The case table `v` with its deck file `csv` (one Mach number, columns
/// mach, alpha_deg, cm) written inline in place of `file`, as the test
/// reads it: a case file whose cells a path can index.
pub(crate) fn inline_deck(v: &mut toml::Value, csv: &str) {
    let (mut mach, mut alpha, mut cm) = (Vec::new(), Vec::new(), Vec::new());
    for line in csv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("mach"))
    {
        let c: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        if mach.is_empty() {
            mach.push(toml::Value::Float(c[0]));
        }
        alpha.push(toml::Value::Float(c[1]));
        cm.push(toml::Value::Float(c[2]));
    }
    let deck = v["aero"]["deck"].as_table_mut().unwrap();
    deck.remove("file");
    deck.insert("mach".into(), toml::Value::Array(mach));
    deck.insert("alpha_deg".into(), toml::Value::Array(alpha));
    deck.insert(
        "cm".into(),
        toml::Value::Array(vec![toml::Value::Array(cm)]),
    );
}

/// A CSV file as its header and rows of cells.
fn csv_rows(file: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(file).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// Each row of a CSV as a map from column to cell.
fn row_maps(file: &Path) -> Vec<BTreeMap<String, String>> {
    let (header, rows) = csv_rows(file);
    rows.into_iter()
        .map(|r| header.iter().cloned().zip(r).collect())
        .collect()
}

/// `run` of the case text `text`, written beside the base case (its deck
/// files relative to the same folder): its summary.csv row.
fn run_case(dir: &Path, name: &str, text: &str) -> BTreeMap<String, String> {
    let file = dir.join("cases").join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap();
    let out = dir.join(format!("run-{name}"));
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert!(
        o.status.success(),
        "run {name}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    row_maps(&out.join("summary.csv")).remove(0)
}

/// The sweep file `sweeps/<name>.toml` over `../cases/base.toml` with the
/// axes `axes`, run; its points.csv rows.
fn run_sweep(dir: &Path, name: &str, axes: &str) -> Vec<BTreeMap<String, String>> {
    let file = dir.join("sweeps").join(format!("{name}.toml"));
    std::fs::write(
        &file,
        format!("name = \"{name}\"\nbase = \"../cases/base.toml\"\n{axes}"),
    )
    .unwrap();
    let out = dir.join(format!("sweep-{name}"));
    let o = sweep(&file, &out, &["--threads", "2"]);
    assert!(
        o.status.success(),
        "sweep {name}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    row_maps(&out.join("points.csv"))
}

/// The columns of a point's row that `run`'s summary.csv has too (every
/// result; not the case's name, the method or the point's index), which
/// must hold the same cells, and how many of them are numbers.
fn same_results(point: &BTreeMap<String, String>, run: &BTreeMap<String, String>, at: &str) {
    let mut numbers = 0;
    for (column, cell) in run {
        if matches!(column.as_str(), "case" | "method" | "shape" | "trend") {
            continue;
        }
        if let Some(p) = point.get(column) {
            assert_eq!(p, cell, "{at}: column {column}: the sweep's point and run");
            numbers += usize::from(cell.parse::<f64>().is_ok());
        }
    }
    assert!(numbers > 50, "{at}: only {numbers} shared numeric columns");
}

/// One path per kind of case field, and two values of it that change what
/// the models compute (the base: cases/deck_cubic.toml flown by Rk4).
const KINDS: &[(&str, &str, &str, &str)] = &[
    ("a float", "initial.alpha_deg", "5.0", "12.0"),
    ("an integer", "sixdof.rk4_steps_per_output", "4", "32"),
    ("a boolean", "flight.gravity", "false", "true"),
    (
        "an enumerated string",
        "sixdof.frame",
        "\"non-rolling\"",
        "\"body\"",
    ),
    ("a deck cell", "aero.deck.cm[0][10]", "-5.0", "-7.0"),
    (
        "a file path",
        "aero.deck.file",
        "\"decks/cubic.csv\"",
        "\"decks/half.csv\"",
    ),
];

#[test]
fn every_kind_of_field_a_sweep_sets_reaches_both_models_and_labels_its_point() {
    let dir = fixture("values-kinds");
    let mut base: toml::Value =
        toml::from_str(&std::fs::read_to_string(dir.join("cases/base.toml")).unwrap()).unwrap();
    inline_deck(
        &mut base,
        &std::fs::read_to_string(dir.join("cases/decks/cubic.csv")).unwrap(),
    );
    for (k, &(kind, path, a, b)) in KINDS.iter().enumerate() {
        let rows = run_sweep(
            &dir,
            &format!("kind{k}"),
            &format!("[[axes]]\npath = \"{path}\"\nvalues = [{a}, {b}]\n"),
        );
        assert_eq!(rows.len(), 2, "{kind}");
        for (row, literal) in rows.iter().zip([a, b]) {
            let at = format!("{kind} ({path} = {literal})");
            assert_eq!(row["status"], "ok", "{at}: {}", row["message"]);
            // The label is the value set.
            let value: toml::Value = toml::from_str::<toml::Table>(&format!("x = {literal}"))
                .unwrap()
                .remove("x")
                .unwrap();
            let label = match &value {
                toml::Value::String(s) => s.clone(),
                other => other.to_string(),
            };
            assert_eq!(
                row[path].parse::<f64>().ok(),
                label.parse::<f64>().ok(),
                "{at}: label"
            );
            if label.parse::<f64>().is_err() {
                assert_eq!(row[path], label, "{at}: label");
            }
            // The numbers are those of the case file that gives the value.
            let mut case = base.clone();
            set_in(&mut case, path, value);
            let ran = run_case(
                &dir,
                &format!("kind{k}-{}", row["index"]),
                &toml::to_string(&case).unwrap(),
            );
            same_results(row, &ran, &at);
        }
        // And the value moves them.
        let moved = rows[0]
            .iter()
            .filter(|(c, v)| c.as_str() != path && c.as_str() != "index" && rows[1][*c] != **v)
            .count();
        assert!(moved > 0, "{kind}: {path} changed no number");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_deck_file_set_with_a_cell_of_it_replaces_the_base_deck_in_either_order() {
    let dir = fixture("values-file-and-cell");
    let base = std::fs::read_to_string(dir.join("cases/base.toml")).unwrap();
    let half = std::fs::read_to_string(dir.join("cases/decks/half.csv")).unwrap();
    // The half deck with its 10 deg cell at -4.0, as a file of its own.
    std::fs::write(
        dir.join("cases/decks/half_cell.csv"),
        edit_deck(&half, |a, cm| if a == 10.0 { -4.0 } else { cm }),
    )
    .unwrap();
    let mut case: toml::Value = toml::from_str(&base).unwrap();
    set_in(&mut case, "aero.deck.file", "decks/half_cell.csv".into());
    let want = run_case(&dir, "half-cell", &toml::to_string(&case).unwrap());
    let file_axis = "[[axes]]\npath = \"aero.deck.file\"\nvalues = [\"decks/half.csv\"]\n";
    let cell_axis = "[[axes]]\npath = \"aero.deck.cm[0][10]\"\nvalues = [-4.0]\n";
    for (name, axes) in [
        ("file-first", format!("{file_axis}{cell_axis}")),
        ("cell-first", format!("{cell_axis}{file_axis}")),
    ] {
        let rows = run_sweep(&dir, name, &axes);
        assert_eq!(rows[0]["status"], "ok", "{name}: {}", rows[0]["message"]);
        assert_eq!(rows[0]["aero.deck.file"], "decks/half.csv");
        same_results(&rows[0], &want, name);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_deck_file_a_value_names_is_refused_at_load_when_it_cannot_be_read_or_breaks_a_rule() {
    let dir = fixture("values-file-refused");
    std::fs::write(
        dir.join("cases/decks/bad.csv"),
        "mach,alpha_deg,cm\n4.0,0.0,0.5\n4.0,1.0,-0.5\n",
    )
    .unwrap();
    std::fs::copy(
        dir.join("cases/decks/half.csv"),
        dir.join("sweeps/beside_the_sweep.csv"),
    )
    .unwrap();
    let cases = [
        (
            "missing",
            "path = \"aero.deck.file\"\nvalues = [\"decks/cubic.csv\", \"decks/none.csv\"]",
            vec![
                "axes[0] (aero.deck.file)",
                "aero.deck.file:",
                "none.csv",
                "cannot read the deck",
            ],
        ),
        (
            "folder",
            "path = \"aero.deck.file\"\nvalues = [\"decks\"]",
            vec!["aero.deck.file:", "not a regular file (it is a directory)"],
        ),
        (
            "rule",
            "path = \"aero.deck.file\"\nvalues = [\"decks/bad.csv\"]",
            vec![
                "aero.deck.file:",
                "bad.csv: line 2: column cm: must be 0 at alpha_t = 0",
            ],
        ),
        (
            "number",
            "path = \"aero.deck.file\"\nlinspace = [1.0, 2.0, 2]",
            vec!["aero.deck.file: expected a file name in quotes, got float"],
        ),
        (
            "both",
            "path = \"aero.deck\"\nvalues = [{ file = \"decks/half.csv\", mach = [4.0] }]",
            vec![
                "aero.deck.file and aero.deck.mach: give the deck inline or from a file, not both",
            ],
        ),
        // Relative to the base case's folder, not the sweep file's.
        (
            "sweep-folder",
            "path = \"aero.deck.file\"\nvalues = [\"beside_the_sweep.csv\"]",
            vec!["cases/beside_the_sweep.csv: cannot read the deck"],
        ),
    ];
    for (name, axis, needles) in cases {
        let file = dir.join("sweeps").join(format!("{name}.toml"));
        std::fs::write(
            &file,
            format!("name = \"{name}\"\nbase = \"../cases/base.toml\"\n[[axes]]\n{axis}\n"),
        )
        .unwrap();
        let out = dir.join(format!("out-{name}"));
        let o = sweep(&file, &out, &[]);
        let mut needles = needles;
        needles.push("sweeps/");
        crate::common::refused(&o, &needles);
        assert!(
            !out.join("points.csv").exists(),
            "{name}: no point runs when a file is refused"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_fit_files_set_deck_file_is_read_beside_the_flights_case_and_identified_on() {
    use compare::identify::synthetic::{Sampling, history};
    use compare::identify::{Options, Spec, identify};
    let dir = fixture("values-fit-set");
    let cases = dir.join("cases");
    // The truth: the half deck, Cm_q + Cm_alphadot = -1400; the flight's
    // case starts at -1300 with the base's deck, and sets the half deck.
    let base = std::fs::read_to_string(cases.join("base.toml")).unwrap();
    let mut truth: toml::Value = toml::from_str(&base).unwrap();
    set_in(&mut truth, "aero.deck.file", "decks/half.csv".into());
    std::fs::write(cases.join("truth.toml"), toml::to_string(&truth).unwrap()).unwrap();
    std::fs::write(
        cases.join("start.toml"),
        base.replacen(
            "cm_q_plus_alphadot = -1400.0",
            "cm_q_plus_alphadot = -1300.0",
            1,
        ),
    )
    .unwrap();
    let truth = ValidCase::load(cases.join("truth.toml")).unwrap();
    let sampling = Sampling::angles(1.1, 0.01, 0.5, 0.0, 0.0, 7);
    std::fs::write(dir.join("shot.csv"), history(&truth, &sampling).unwrap()).unwrap();
    std::fs::write(
        dir.join("fit.toml"),
        "name = \"set-deck\"\nfree = [\"aero.cm_q_plus_alphadot\"]\n\n[[flight]]\n\
         case = \"cases/start.toml\"\nhistory = \"shot.csv\"\n\
         set = { \"aero.deck.file\" = \"decks/half.csv\" }\nsigma = { angles_deg = 0.01 }\n",
    )
    .unwrap();
    let spec = Spec::load(&dir.join("fit.toml")).unwrap();
    assert_eq!(
        spec.flights[0].case.aero.deck.as_ref().map(|d| &d.data),
        truth.aero.deck.as_ref().map(|d| &d.data),
        "the flight's case has the deck its set names"
    );
    let report = identify(&spec, Options::default()).unwrap();
    assert!(report.converged, "{}", report.stop_reason);
    let c = &report.coefficients[0];
    assert!(
        (c.value - -1400.0).abs() < 1.0,
        "identified on the set deck: {} (the base deck gives another)",
        c.value
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn with_values_reads_a_deck_file_beside_the_cases_own_file_and_replaces_its_deck() {
    use compare::api::with_values;
    let dir = fixture("values-with-values");
    let base = ValidCase::load(dir.join("cases/base.toml")).unwrap();
    let half = std::fs::read_to_string(dir.join("cases/base.toml"))
        .unwrap()
        .replacen("file = \"decks/cubic.csv\"", "file = \"decks/half.csv\"", 1);
    let half = ValidCase::parse(&half, dir.join("cases/half.toml")).unwrap();
    let set =
        |v: &ValidCase, path: &str, value: toml::Value| with_values(v, &[(path.to_owned(), value)]);
    let changed = set(&base, "aero.deck.file", "decks/half.csv".into()).unwrap();
    assert_eq!(
        changed.aero.deck.as_ref().unwrap().data,
        half.aero.deck.as_ref().unwrap().data
    );
    assert_eq!(changed.folder(), base.folder());
    assert_ne!(
        changed.theory().coefficients().derivatives().m_alpha,
        base.theory().coefficients().derivatives().m_alpha
    );
    // A case from text reads relative to the folder it was given.
    let text = std::fs::read_to_string(dir.join("cases/base.toml")).unwrap();
    let from_text = ValidCase::from_toml_in(&text, &dir.join("cases")).unwrap();
    let again = set(&from_text, "aero.deck.file", "decks/half.csv".into()).unwrap();
    assert_eq!(
        again.aero.deck.as_ref().unwrap().data,
        half.aero.deck.as_ref().unwrap().data
    );
    // Refused, naming the path and the file.
    let e = set(&base, "aero.deck.file", "decks/none.csv".into()).unwrap_err();
    let e = format!("{e:#}");
    assert!(e.starts_with("with_values: aero.deck.file: "), "{e}");
    assert!(e.contains("none.csv: cannot read the deck"), "{e}");
    let e = format!("{:#}", set(&base, "aero.deck.file", 3.into()).unwrap_err());
    assert!(
        e.contains("aero.deck.file: expected a file name in quotes"),
        "{e}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn values_at_a_path_inside_another_are_refused_not_left_to_their_order() {
    let dir = fixture("values-nested");
    // A sweep: a cell of a list, then the list (the list would undo the
    // cell's values, labelled all the same).
    let file = dir.join("sweeps/nested.toml");
    std::fs::write(
        &file,
        "name = \"nested\"\nbase = \"../cases/base.toml\"\n\
         [[axes]]\npath = \"aero.deck.cm[0][10]\"\nvalues = [-4.0, -6.0]\n\
         [[axes]]\npath = \"aero.deck.cm\"\nvalues = [[[0.0, -1.0]]]\n",
    )
    .unwrap();
    crate::common::refused(
        &sweep(&file, &dir.join("out"), &[]),
        &["axes `aero.deck.cm[0][10]` and `aero.deck.cm`: one is inside the other"],
    );
    // A fit file's set: a deck table and its file.
    std::fs::write(
        dir.join("shot.csv"),
        "t_s,alpha_deg,beta_deg\n0,10,0\n0.1,9,1\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("fit.toml"),
        "name = \"nested\"\nfree = [\"aero.cm_q_plus_alphadot\"]\n\n[[flight]]\n\
         case = \"cases/base.toml\"\nhistory = \"shot.csv\"\n\
         set = { \"aero.deck\" = { scale = { cm = 2.0 } }, \"aero.deck.file\" = \"decks/half.csv\" }\n",
    )
    .unwrap();
    crate::common::refused(
        &run(&["identify", s(&dir.join("fit.toml"))]),
        &[
            "flight[0]",
            "`aero.deck` and `aero.deck.file`: one is inside the other; give one",
        ],
    );
    // with_values: a list and its cell.
    let base = ValidCase::load(dir.join("cases/base.toml")).unwrap();
    let e = compare::api::with_values(
        &base,
        &[
            ("vehicle.ix".to_owned(), 3.0.into()),
            ("vehicle.ix".to_owned(), 3.5.into()),
        ],
    )
    .unwrap_err();
    assert_eq!(format!("{e:#}"), "with_values: `vehicle.ix` is given twice");
    let e = compare::api::with_values(
        &base,
        &[
            ("aero.deck.cm[0][1]".to_owned(), (-1.0).into()),
            ("aero.deck.cm".to_owned(), toml::Value::Array(vec![])),
        ],
    )
    .unwrap_err();
    assert_eq!(
        format!("{e:#}"),
        "with_values: `aero.deck.cm` and `aero.deck.cm[0][1]`: one is inside the other; give one"
    );
    std::fs::remove_dir_all(dir).unwrap();
}
