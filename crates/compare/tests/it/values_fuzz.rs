//! A seeded fuzzer of the values sweeps and fit files set on a case by
//! dotted path (no path accepted and ignored), judged against
//! the case file that gives the same values itself.
//!
//! Each trial is one of three classes, in a scratch folder holding a base
//! case whose Cm comes from a deck file (`cases/deck_cubic.toml`, 0.5 s),
//! one without a deck, deck files good (`cubic.csv`, `half.csv`) and bad
//! (a deck rule broken, not CSV, Latin-1, empty, larger than the 16 MiB
//! limit, a folder, a FIFO, `/dev/zero`, missing, absolute, `../`), and a
//! 6-DOF history of the base:
//!
//! - `sweep`: one to three axes over any path of the schema (every field
//!   of `common_fuzz::CASE_FIELDS` and those it lacks, deck cells in and
//!   past range, deck scale factors and added terms, `aero.deck.file`,
//!   `aero.deck` as a table), each with one to three values: near the
//!   base's, extreme, of the wrong type, file names;
//! - `all-failing`: sweeps whose every point breaks a rule (a deck's lists
//!   over the case with none, a negative inertia, a spacing past the
//!   window), with a good value added to half of them;
//! - `fit-set`: a fit file whose flight sets one to three such values,
//!   against the fit file of the case file that gives them.
//!
//! Whatever the trial, every run must finish, not panic, exit 0 or 1 and
//! say why on 1, and write no non-finite number; and:
//!
//! - a sweep refused at load runs no point; one that ran has `failed_points`
//!   in sweep.json equal to its failed rows, exits 1 exactly when every
//!   point failed (saying so, with the first reason), and otherwise says on
//!   stderr how many failed;
//! - a point's label is the value set, and its status and every result
//!   column are those of `run` of the case file with that value written in
//!   (the deck file named in place of the base's lists; up to three points
//!   a trial): a point that runs where its case file is refused, or fails
//!   where its case file runs, or differs in a number, is a value accepted
//!   and not applied;
//! - `identify --json --max-iterations 1` of the fit file with `set` and of
//!   the fit file of the case that holds those values give the same exit
//!   code and the same numbers.
//!
//! The trials are fixed by their seeds (`VALUES_FUZZ_SEED`, default
//! 0x5E7FA1, and the trial's index); `VALUES_FUZZ_CASES` sets how many
//! (default 30; with `FUZZ_FULL=1`, 150), `VALUES_FUZZ_ONLY=3,7` runs only
//! those, `VALUES_FUZZ_VERBOSE=1` prints each. The counts by class and
//! outcome are printed; every problem is reported together at the end.

use crate::common_fuzz::{
    CASE_FIELDS, ENUM_SWAPS, EXTREME_INTS, EXTREME_NUMBERS, Kind, NAMES, Outcome, Rng, WRONG_TYPES,
    case, mutants, only_from_env, output_problems, printed_problems, process_problems,
    run_limited_in, scratch, seed_from_env,
};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

/// The schema's fields that `CASE_FIELDS` does not list.
const EXTRA_FIELDS: &[(&str, &str, Kind)] = &[
    ("sixdof", "frame", Kind::Str),
    ("theory", "segments_per_output", Kind::Int),
    ("check", "agreement_percent", Kind::Num),
    ("check", "max_rel_extended", Kind::Num),
];

/// The keys of a deck table that a deck file gives.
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

/// Deck file names a value may give (relative to `cases/`), good and bad.
fn deck_files(root: &Path) -> Vec<String> {
    let mut v: Vec<String> = [
        "decks/cubic.csv",
        "decks/half.csv",
        "decks/half.csv",
        "decks/bad_rule.csv",
        "decks/not_csv.csv",
        "decks/latin1.csv",
        "decks/empty.csv",
        "decks/big.csv",
        "decks",
        "decks/fifo",
        "/dev/zero",
        "decks/missing.csv",
        "../cases/decks/half.csv",
        "",
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    v.push(s(&root.join("cases/decks/cubic.csv")).to_owned());
    v
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The shared folder: cases, decks, a history (module docs).
fn fixture(root: &Path) {
    let cases = root.join("cases");
    std::fs::create_dir_all(cases.join("decks")).unwrap();
    std::fs::create_dir_all(root.join("trials")).unwrap();
    let text = std::fs::read_to_string(case("deck_cubic.toml")).unwrap();
    assert!(text.contains("t_end_s = 1.1 "));
    std::fs::write(
        cases.join("base.toml"),
        text.replacen("t_end_s = 1.1 ", "t_end_s = 0.5 ", 1),
    )
    .unwrap();
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic_nogravity.toml")).unwrap();
    std::fs::write(
        cases.join("nodeck.toml"),
        text.replacen("t_end_s = 1.1 ", "t_end_s = 0.5 ", 1),
    )
    .unwrap();
    let cubic = std::fs::read_to_string(case("decks/cubic.csv")).unwrap();
    std::fs::write(cases.join("decks/cubic.csv"), &cubic).unwrap();
    let half: String = cubic
        .lines()
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            match c.get(2).and_then(|x| x.parse::<f64>().ok()) {
                Some(cm) => format!("{},{},{:?}\n", c[0], c[1], cm * 0.5),
                None => format!("{l}\n"),
            }
        })
        .collect();
    std::fs::write(cases.join("decks/half.csv"), half).unwrap();
    std::fs::write(
        cases.join("decks/bad_rule.csv"),
        "mach,alpha_deg,cm\n4.0,0.0,0.5\n4.0,1.0,-0.5\n",
    )
    .unwrap();
    std::fs::write(cases.join("decks/not_csv.csv"), "\"unclosed,\n[vehicle]\n").unwrap();
    std::fs::write(
        cases.join("decks/latin1.csv"),
        b"mach,alpha_deg,cm\n4,0,caf\xe9\n",
    )
    .unwrap();
    std::fs::write(cases.join("decks/empty.csv"), "").unwrap();
    let big = std::fs::File::create(cases.join("decks/big.csv")).unwrap();
    big.set_len(17 << 20).unwrap();
    let _ = std::process::Command::new("mkfifo")
        .arg(cases.join("decks/fifo"))
        .status();
    // The history every fit-set trial fits.
    let o = run_limited_in(
        &[
            "sixdof",
            s(&cases.join("base.toml")),
            "--csv",
            s(&root.join("shot.csv")),
        ],
        Duration::from_secs(60),
        None,
        None,
    );
    assert_eq!(o.code(), Some(0), "{}", o.stderr_text());
}

/// A value for the field of `kind` at `path`, as a TOML literal: near the
/// base's own, extreme, of the wrong type, a name.
fn value_for(rng: &mut Rng, path: &str, kind: Kind, base: &toml::Value) -> String {
    let roll = rng.below(100);
    match kind {
        Kind::Num if roll < 60 => {
            let v = value_at(base, path).unwrap_or(1.0);
            let v = if v == 0.0 { 1.0 } else { v };
            let factor = *rng.pick(&[0.5, 0.9, 1.1, 1.5, 2.0, -1.0, 0.0]);
            format!("{:?}", v * factor)
        }
        Kind::Num if roll < 85 => (*rng.pick(EXTREME_NUMBERS)).to_owned(),
        Kind::Int if roll < 70 => (*rng.pick(&["1", "2", "4", "8", "16", "32", "1000"])).to_owned(),
        Kind::Int if roll < 90 => (*rng.pick(EXTREME_INTS)).to_owned(),
        Kind::Bool if roll < 85 => (*rng.pick(&["true", "false"])).to_owned(),
        Kind::Str if roll < 85 => {
            let key = path.rsplit('.').next().unwrap_or("");
            let table = path.rsplit_once('.').map_or("", |(t, _)| t);
            if let Some((_, _, values)) =
                ENUM_SWAPS.iter().find(|(t, k, _)| *t == table && *k == key)
            {
                (*rng.pick(values)).to_owned()
            } else if path == "sixdof.frame" {
                (*rng.pick(&["\"non-rolling\"", "\"body\"", "\"Body\"", "\"\""])).to_owned()
            } else if path == "name" {
                let odd = NAMES[rng.below(NAMES.len())];
                (*rng.pick(&[odd, "\"point\"", "\"a.b-c_d\""])).to_owned()
            } else {
                (*rng.pick(&["\"a description\"", "\"\"", "\"\\u00e9\""])).to_owned()
            }
        }
        _ => (*rng.pick(WRONG_TYPES)).to_owned(),
    }
}

/// The number at the dotted path `path` of `v`, if it holds one.
fn value_at(v: &toml::Value, path: &str) -> Option<f64> {
    let mut cur = v;
    for part in path.split('.') {
        let (key, rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        cur = cur.get(key)?;
        for i in rest.split(['[', ']']).filter(|s| !s.is_empty()) {
            cur = cur.get(i.parse::<usize>().ok()?)?;
        }
    }
    cur.as_float()
        .or_else(|| cur.as_integer().map(|i| i as f64))
}

/// A path of the schema and a value for it (module docs).
fn path_and_values(rng: &mut Rng, base: &toml::Value, files: &[String]) -> (String, Vec<String>) {
    let n = rng.between(1, 3);
    let roll = rng.below(100);
    let fields: Vec<&(&str, &str, Kind)> = CASE_FIELDS.iter().chain(EXTRA_FIELDS).collect();
    if roll < 45 {
        let &&(table, key, kind) = rng.pick(&fields);
        let path = if table.is_empty() {
            key.to_owned()
        } else {
            format!("{table}.{key}")
        };
        let values = (0..n).map(|_| value_for(rng, &path, kind, base)).collect();
        return (path, values);
    }
    if roll < 65 {
        let values = (0..n)
            .map(|_| {
                if rng.chance(90) {
                    format!("{:?}", rng.pick(files))
                } else {
                    (*rng.pick(WRONG_TYPES)).to_owned()
                }
            })
            .collect();
        return ("aero.deck.file".to_owned(), values);
    }
    if roll < 80 {
        let j = rng.between(0, 24);
        let path = format!("aero.deck.cm[{}][{j}]", rng.below(3) / 2);
        let values = (0..n)
            .map(|_| {
                let v = value_at(base, &path).unwrap_or(-1.0);
                match rng.below(10) {
                    0 => (*rng.pick(EXTREME_NUMBERS)).to_owned(),
                    1 => (*rng.pick(WRONG_TYPES)).to_owned(),
                    _ => format!("{:?}", v * *rng.pick(&[0.5, 0.9, 1.2, 2.0]) - 0.1),
                }
            })
            .collect();
        return (path, values);
    }
    let (path, pool): (&str, &[&str]) = *rng.pick(&[
        (
            "aero.deck.scale.cm",
            &["0.5", "1.0", "1.5", "-1.0", "nan", "\"x\""][..],
        ),
        ("aero.deck.scale.cn", &["1.0", "2.0"][..]),
        (
            "aero.deck.add.cm",
            &["[0.0, -50.0]", "[-1.0]", "[]", "[nan]"][..],
        ),
        ("aero.deck.add.cm[0]", &["-1.0", "0.0"][..]),
        ("aero.deck.mach", &["[4.0]", "[3.0]", "[-1.0]", "[]"][..]),
        ("aero.deck.alpha_deg", &["[0.0, 10.0]", "[0.0]"][..]),
        (
            "aero.deck",
            &[
                "{ file = \"decks/half.csv\" }",
                "{ file = \"decks/cubic.csv\", scale = { cm = 2.0 } }",
                "{ file = \"decks/half.csv\", mach = [4.0] }",
                "{ file = 3 }",
                "{ mach = [4.0], alpha_deg = [0.0, 10.0], cm = [[0.0, -5.0]] }",
                "{}",
            ][..],
        ),
    ]);
    let values = (0..n).map(|_| (*rng.pick(pool)).to_owned()).collect();
    (path.to_owned(), values)
}

/// Whether setting `path` may name a file (the order the tool sets values
/// in: these first).
fn names_a_file(path: &str) -> bool {
    ["aero", "aero.deck", "aero.deck.file"].contains(&path)
}

/// The grid and Cm of a deck file as the test reads the fixture's (a
/// header `mach,alpha_deg,cm`, one Mach number, every cell a number), as a
/// deck table's keys; `None` for any other file.
fn deck_lists(file: &Path) -> Option<toml::Table> {
    // Never a FIFO (which blocks) or a device (which never ends).
    let meta = std::fs::metadata(file).ok()?;
    if !meta.is_file() || meta.len() > 1 << 20 {
        return None;
    }
    let text = std::fs::read_to_string(file).ok()?;
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    if lines.next()? != "mach,alpha_deg,cm" {
        return None;
    }
    let (mut mach, mut alpha, mut cm) = (Vec::new(), Vec::new(), Vec::new());
    for line in lines {
        let c: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().ok())
            .collect::<Option<_>>()?;
        if c.len() != 3 || mach.first().is_some_and(|m| *m != toml::Value::Float(c[0])) {
            return None;
        }
        if mach.is_empty() {
            mach.push(toml::Value::Float(c[0]));
        }
        alpha.push(toml::Value::Float(c[1]));
        cm.push(toml::Value::Float(c[2]));
    }
    if alpha.is_empty() {
        return None;
    }
    let mut t = toml::Table::new();
    t.insert("mach".into(), toml::Value::Array(mach));
    t.insert("alpha_deg".into(), toml::Value::Array(alpha));
    t.insert(
        "cm".into(),
        toml::Value::Array(vec![toml::Value::Array(cm)]),
    );
    Some(t)
}

/// Whether the dotted path `p` is inside `q` (a part or an element of it).
fn inside(p: &str, q: &str) -> bool {
    p.strip_prefix(q)
        .is_some_and(|r| r.starts_with('.') || r.starts_with('['))
}

/// `values` set on the case table `v` as the case file that gives them
/// would hold them (a deck file named in place of the deck's lists: its
/// contents inline where the test can read it, so that a cell set beside
/// it changes it, else its name), or `None` where no case file can (an
/// index past a list, a value through one that is not a table, one path
/// twice or inside another, whose outcome would be their order). Deck
/// files are found in `cases`.
fn set_all(v: &mut toml::Value, values: &[(String, toml::Value)], cases: &Path) -> Option<()> {
    for (i, (p, _)) in values.iter().enumerate() {
        if values[..i]
            .iter()
            .any(|(q, _)| p == q || inside(p, q) || inside(q, p))
        {
            return None;
        }
    }
    let mut ordered: Vec<&(String, toml::Value)> = values.iter().collect();
    ordered.sort_by_key(|(p, _)| !names_a_file(p));
    for (path, value) in ordered {
        if path == "aero.deck.file" {
            let lists = value
                .as_str()
                .filter(|f| !f.is_empty())
                .and_then(|f| deck_lists(&cases.join(f)));
            let aero = v
                .as_table_mut()?
                .entry("aero")
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            let deck = aero
                .as_table_mut()?
                .entry("deck")
                .or_insert_with(|| toml::Value::Table(toml::Table::new()))
                .as_table_mut()?;
            deck.retain(|k, _| !DECK_LISTS.contains(&k) && k != "file");
            match lists {
                Some(lists) => deck.extend(lists),
                None => {
                    deck.insert("file".into(), value.clone());
                }
            }
            continue;
        }
        let mut cur = &mut *v;
        let parts: Vec<&str> = path.split('.').collect();
        for (i, part) in parts.iter().enumerate() {
            let (key, rest) = part.split_at(part.find('[').unwrap_or(part.len()));
            let indices: Vec<usize> = rest
                .split(['[', ']'])
                .filter(|s| !s.is_empty())
                .map(|s| s.parse().ok())
                .collect::<Option<_>>()?;
            let last = i + 1 == parts.len();
            let table = cur.as_table_mut()?;
            if last && indices.is_empty() {
                table.insert(key.to_owned(), value.clone());
                break;
            }
            cur = if indices.is_empty() {
                table
                    .entry(key.to_owned())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            } else {
                table.get_mut(key)?
            };
            for &index in &indices {
                cur = cur.as_array_mut()?.get_mut(index)?;
            }
            if last {
                *cur = value.clone();
            }
        }
    }
    Some(())
}

/// The case file `cases/<name>` as a table, a deck file it names written
/// inline (one Mach number, columns mach, alpha_deg, cm, as the test reads
/// it), so that a path can index its cells: the form the tool documents
/// as giving the file's results to the byte.
fn equivalent_base(root: &Path, name: &str) -> toml::Value {
    let cases = root.join("cases");
    let mut v: toml::Value =
        toml::from_str(&std::fs::read_to_string(cases.join(name)).unwrap()).unwrap();
    let Some(file) = v
        .get("aero")
        .and_then(|a| a.get("deck"))
        .and_then(|d| d.get("file"))
        .and_then(toml::Value::as_str)
        .map(str::to_owned)
    else {
        return v;
    };
    let csv = std::fs::read_to_string(cases.join(file)).unwrap();
    crate::sweep_values::inline_deck(&mut v, &csv);
    v
}

/// A TOML literal as a value (`None`: not one a sweep file can hold).
fn literal(text: &str) -> Option<toml::Value> {
    toml::from_str::<toml::Table>(&format!("x = {text}"))
        .ok()?
        .remove("x")
}

/// A CSV file's rows as maps from column to cell.
fn rows(file: &Path) -> Option<Vec<BTreeMap<String, String>>> {
    let mut r = csv::Reader::from_path(file).ok()?;
    let header: Vec<String> = r.headers().ok()?.iter().map(String::from).collect();
    Some(
        r.records()
            .filter_map(Result::ok)
            .map(|x| {
                header
                    .iter()
                    .cloned()
                    .zip(x.iter().map(String::from))
                    .collect()
            })
            .collect(),
    )
}

/// The problems of a run whatever its input (common_fuzz).
fn run_problems(o: &Outcome, out: Option<&Path>) -> Vec<String> {
    let mut p = process_problems(o);
    p.extend(printed_problems(o));
    if let Some(dir) = out.filter(|d| d.exists()) {
        p.extend(output_problems(dir));
    }
    p
}

/// What the trials found: counts by class and outcome, and problems.
#[derive(Default)]
struct Tally {
    counts: BTreeMap<String, usize>,
    problems: Vec<String>,
}

impl Tally {
    fn count(&mut self, what: impl Into<String>) {
        *self.counts.entry(what.into()).or_default() += 1;
    }
}

const TIMEOUT: Duration = Duration::from_secs(60);
const MEM: Option<u64> = Some(3_000_000_000);

/// Runs the binary with `args` in `cwd`.
fn tool(args: &[&str], cwd: &Path) -> Outcome {
    run_limited_in(args, TIMEOUT, MEM, Some(cwd))
}

/// A sweep trial of `axes` over `cases/<base>`: its invariants, and up to
/// three points against `run` of their case files.
fn sweep_trial(
    root: &Path,
    t: usize,
    class: &str,
    base: &str,
    axes: &[(String, Vec<String>)],
    tally: &mut Tally,
) {
    let dir = root.join("trials").join(format!("t{t}"));
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = format!("name = \"t{t}\"\nbase = \"../../cases/{base}\"\n");
    for (path, values) in axes {
        text += &format!(
            "[[axes]]\npath = {path:?}\nvalues = [{}]\n",
            values.join(", ")
        );
    }
    let file = dir.join("sweep.toml");
    std::fs::write(&file, &text).unwrap();
    let out = dir.join("out");
    let o = tool(
        &["sweep", s(&file), "--out", s(&out), "--threads", "2"],
        &dir,
    );
    let at = format!("trial {t} ({class}): {}", text.replace('\n', " | "));
    let mut problems: Vec<String> = run_problems(&o, Some(&out))
        .into_iter()
        .map(|p| format!("{at}: {p}"))
        .collect();
    let err = o.stderr_text();
    let points = out.join("points.csv");
    match (o.code(), points.exists()) {
        (Some(1), false) => {
            tally.count(format!("{class}: refused at load"));
            if !err.contains("sweep.toml") {
                problems.push(format!(
                    "{at}: a refusal that does not name the sweep file: {err}"
                ));
            }
        }
        (Some(code @ (0 | 1)), true) => {
            let rows = rows(&points).unwrap_or_default();
            let failed = rows.iter().filter(|r| r["status"] == "failed").count();
            let info: serde_json::Value = std::fs::read_to_string(out.join("sweep.json"))
                .ok()
                .and_then(|t| serde_json::from_str(&t).ok())
                .unwrap_or_default();
            if info["failed_points"] != failed {
                problems.push(format!(
                    "{at}: sweep.json failed_points {} for {failed} failed rows",
                    info["failed_points"]
                ));
            }
            let all = failed == rows.len() && !rows.is_empty();
            tally.count(format!(
                "{class}: ran, {}",
                match (all, failed) {
                    (true, _) => "every point failed (exit 1)",
                    (false, 0) => "every point ok",
                    _ => "some points failed",
                }
            ));
            if all != (code == 1) {
                problems.push(format!(
                    "{at}: exit {code} with {failed} of {} failed",
                    rows.len()
                ));
            }
            if all && !err.contains(&format!("every point failed, {failed} of {failed}")) {
                problems.push(format!("{at}: every point failed, and stderr says: {err}"));
            }
            if !all
                && failed > 0
                && !err.contains(&format!("{failed} of {} points failed: see", rows.len()))
            {
                problems.push(format!("{at}: {failed} failed, and stderr says: {err}"));
            }
            let ran = Ran {
                root,
                dir: &dir,
                base,
                axes,
                at: &at,
            };
            compare_points(ran, &rows, tally, &mut problems);
        }
        _ => problems.push(format!("{at}: {} ({err})", o.describe())),
    }
    if std::env::var("VALUES_FUZZ_VERBOSE").is_ok() {
        eprintln!(
            "{at}: {} {}",
            o.describe(),
            err.lines().last().unwrap_or("")
        );
    }
    tally.problems.extend(problems);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A sweep that ran: the repository `root`, its folder `dir`, its base case
/// file and axes, and `at`, how its findings name it.
#[derive(Clone, Copy)]
struct Ran<'a> {
    root: &'a Path,
    dir: &'a Path,
    base: &'a str,
    axes: &'a [(String, Vec<String>)],
    at: &'a str,
}

/// Up to three points of a sweep that ran (the first ok ones and a failed
/// one) against `run` of the case file with their values.
fn compare_points(
    ran: Ran<'_>,
    rows: &[BTreeMap<String, String>],
    tally: &mut Tally,
    problems: &mut Vec<String>,
) {
    let Ran {
        root,
        dir,
        base,
        axes,
        at,
    } = ran;
    let base_value = equivalent_base(root, base);
    let ok: Vec<&BTreeMap<String, String>> = rows.iter().filter(|r| r["status"] == "ok").collect();
    let failed = rows.iter().find(|r| r["status"] == "failed");
    let chosen = ok.iter().take(2).copied().chain(failed);
    // The values of point k: the last axis varies fastest.
    let sizes: Vec<usize> = axes.iter().map(|(_, v)| v.len()).collect();
    for row in chosen {
        let k: usize = row["index"].parse().unwrap();
        let mut rest = k;
        let mut index = vec![0; axes.len()];
        for (a, n) in sizes.iter().enumerate().rev() {
            index[a] = rest % n;
            rest /= n;
        }
        let Some(values) = axes
            .iter()
            .zip(&index)
            .map(|((p, v), &i)| literal(&v[i]).map(|x| (p.clone(), x)))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        // The label is the value set.
        for (path, value) in &values {
            let label = match value {
                toml::Value::String(s) => s.clone(),
                other => other.to_string(),
            };
            let cell = &row[path];
            // A non-finite number is an empty cell, as every CSV cell
            // the tool writes.
            let non_finite = matches!(value, toml::Value::Float(x) if !x.is_finite());
            let same = cell == &label
                || (non_finite && cell.is_empty())
                || matches!((cell.parse::<f64>(), label.parse::<f64>()), (Ok(a), Ok(b)) if a == b);
            if !same {
                problems.push(format!(
                    "{at}: point {k}: label {cell:?} for {path} = {label}"
                ));
            }
        }
        let mut case = base_value.clone();
        let point_ok = row["status"] == "ok";
        if set_all(&mut case, &values, &root.join("cases")).is_none() {
            tally.count("point: no case file can hold its values");
            if point_ok {
                problems.push(format!(
                    "{at}: point {k} ran with values no case file holds"
                ));
            }
            continue;
        }
        let eq = root.join("cases").join(format!(
            "eq-{}-{k}.toml",
            dir.file_name().unwrap().to_string_lossy()
        ));
        std::fs::write(&eq, toml::to_string(&case).unwrap()).unwrap();
        let run_out = dir.join(format!("run-{k}"));
        let o = tool(&["run", s(&eq), "--out", s(&run_out)], dir);
        problems.extend(
            run_problems(&o, Some(&run_out))
                .into_iter()
                .map(|p| format!("{at}: run of point {k}: {p}")),
        );
        let _ = std::fs::remove_file(&eq);
        match (point_ok, o.code()) {
            (true, Some(0)) => {
                let ran = rows_of(&run_out.join("summary.csv"));
                let mut differ = Vec::new();
                for (column, cell) in &ran {
                    if matches!(column.as_str(), "case" | "method" | "shape" | "trend") {
                        continue;
                    }
                    if let Some(p) = row.get(column).filter(|p| *p != cell) {
                        differ.push(format!("{column}: point {p}, run {cell}"));
                    }
                }
                if differ.is_empty() {
                    tally.count("point ok: the same numbers as run of its case file");
                } else {
                    tally.count("point ok: numbers differ from its case file (not applied)");
                    problems.push(format!(
                        "{at}: point {k}: not the numbers of its case file: {}",
                        differ.into_iter().take(3).collect::<Vec<_>>().join("; ")
                    ));
                }
            }
            (false, Some(1)) => tally.count("point failed: its case file fails too"),
            // `run` cannot write its output (a case named `summary.csv`):
            // no verdict on the case.
            (true, Some(1)) if !o.stderr_text().contains(s(&eq)) => {
                tally.count("point ok: its case file's run cannot write its output");
            }
            (true, Some(1)) => {
                tally.count("point ok: its case file is refused");
                problems.push(format!(
                    "{at}: point {k} ran, its case file is refused: {}",
                    o.stderr_text().trim()
                ));
            }
            (false, Some(0)) => {
                tally.count("point failed: its case file runs");
                problems.push(format!(
                    "{at}: point {k} failed ({}), its case file runs",
                    row["message"]
                ));
            }
            _ => {}
        }
    }
}

/// The first row of a summary.csv, as a map.
fn rows_of(file: &Path) -> BTreeMap<String, String> {
    rows(file)
        .and_then(|mut r| r.drain(..).next())
        .unwrap_or_default()
}

/// An all-failing (or, with `good`, partly failing) sweep trial.
fn all_failing_trial(root: &Path, t: usize, rng: &mut Rng, tally: &mut Tally) {
    let (base, path, bad): (&str, &str, &[&str]) = *rng.pick(&[
        (
            "nodeck.toml",
            "aero.deck.alpha_deg",
            &["[0.0, 5.0]", "[0.0, 10.0]", "[0.0]"][..],
        ),
        ("nodeck.toml", "aero.deck.scale.cm", &["1.0", "2.0"][..]),
        (
            "base.toml",
            "vehicle.ix",
            &["-1.0", "0.0", "-3.37", "nan"][..],
        ),
        ("base.toml", "run.dt_s", &["2.0", "5.0"][..]),
        ("base.toml", "aero.cm_alpha", &["-30.0", "-10.0"][..]),
        ("base.toml", "aero.deck.cm[0][0]", &["0.5", "-0.5"][..]),
    ]);
    let good: Option<&str> = match path {
        "vehicle.ix" => Some("3.37"),
        "run.dt_s" => Some("0.05"),
        "aero.deck.cm[0][0]" => Some("0.0"),
        _ => None,
    };
    let n = rng.between(1, bad.len());
    let mut values: Vec<String> = bad[..n].iter().map(|s| (*s).to_owned()).collect();
    let class = match good.filter(|_| rng.chance(50)) {
        Some(g) => {
            values.insert(rng.below(values.len() + 1), g.to_owned());
            "partly-failing"
        }
        None => "all-failing",
    };
    sweep_trial(root, t, class, base, &[(path.to_owned(), values)], tally);
}

/// A fit-set trial: `set` against the case file that holds its values.
fn fit_trial(root: &Path, t: usize, rng: &mut Rng, files: &[String], tally: &mut Tally) {
    let base = equivalent_base(root, "base.toml");
    let mut set: Vec<(String, String)> = Vec::new();
    for _ in 0..rng.between(1, 3) {
        let (path, values) = path_and_values(rng, &base, files);
        if path != "aero.cm_q_plus_alphadot" && !set.iter().any(|(p, _)| *p == path) {
            set.push((path, values[0].clone()));
        }
    }
    // A fit file's `set` is a table: its values in key order.
    set.sort();
    let dir = root.join("trials").join(format!("t{t}"));
    std::fs::create_dir_all(&dir).unwrap();
    let fit = |case: &str, set: &str| {
        format!(
            "name = \"t{t}\"\nfree = [\"aero.cm_q_plus_alphadot\"]\n[[flight]]\ncase = \"../../cases/{case}\"\n\
             history = \"../../shot.csv\"\nangles = \"total\"\nsigma = {{ angles_deg = 0.05 }}\n{set}"
        )
    };
    let set_line = format!(
        "set = {{ {} }}\n",
        set.iter()
            .map(|(p, v)| format!("{p:?} = {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let at = format!("trial {t} (fit-set): {}", set_line.trim());
    let with_set = dir.join("set.toml");
    std::fs::write(&with_set, fit("base.toml", &set_line)).unwrap();
    let identify = |file: &Path| {
        tool(
            &["identify", s(file), "--json", "--max-iterations", "1"],
            &dir,
        )
    };
    let a = identify(&with_set);
    let mut problems: Vec<String> = run_problems(&a, None)
        .into_iter()
        .map(|p| format!("{at}: {p}"))
        .collect();
    let values: Option<Vec<(String, toml::Value)>> = set
        .iter()
        .map(|(p, v)| literal(v).map(|x| (p.clone(), x)))
        .collect();
    let mut case = base.clone();
    let held = values
        .as_ref()
        .and_then(|v| set_all(&mut case, v, &root.join("cases")));
    let report =
        |o: &Outcome| -> Option<serde_json::Value> { serde_json::from_slice(&o.stdout).ok() };
    match held {
        None => {
            tally.count("fit-set: no case file can hold the values");
            if report(&a).is_some() {
                problems.push(format!("{at}: identified with values no case file holds"));
            }
        }
        Some(()) => {
            let eq = root.join("cases").join(format!("eqfit-{t}.toml"));
            std::fs::write(&eq, toml::to_string(&case).unwrap()).unwrap();
            let plain = dir.join("plain.toml");
            std::fs::write(&plain, fit(&format!("eqfit-{t}.toml"), "")).unwrap();
            let b = identify(&plain);
            let _ = std::fs::remove_file(&eq);
            problems.extend(
                run_problems(&b, None)
                    .into_iter()
                    .map(|p| format!("{at}: the case file's fit: {p}")),
            );
            match (report(&a), report(&b)) {
                (Some(ra), Some(rb)) => {
                    let (mut na, mut nb) = (Vec::new(), Vec::new());
                    numbers(&ra, "", &mut na);
                    numbers(&rb, "", &mut nb);
                    if na == nb && a.code() == b.code() {
                        tally.count("fit-set: the same report as the case file's");
                    } else {
                        tally.count(
                            "fit-set: a report that differs from the case file's (not applied)",
                        );
                        let d = na.iter().zip(&nb).find(|(x, y)| x != y);
                        problems.push(format!("{at}: set and case file differ: {d:?}"));
                    }
                }
                (None, None) => tally.count("fit-set: refused, as its case file is"),
                (ra, rb) => {
                    tally.count("fit-set: one refused, the other identified");
                    problems.push(format!(
                        "{at}: with set {}, with the case file {} ({} | {})",
                        if ra.is_some() {
                            "identified"
                        } else {
                            "refused"
                        },
                        if rb.is_some() {
                            "identified"
                        } else {
                            "refused"
                        },
                        a.stderr_head(1),
                        b.stderr_head(1)
                    ));
                }
            }
        }
    }
    if std::env::var("VALUES_FUZZ_VERBOSE").is_ok() {
        eprintln!("{at}: {} {}", a.describe(), a.stderr_head(1));
    }
    tally.problems.extend(problems);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The numbers and booleans of a JSON value with their paths, in order.
fn numbers(v: &serde_json::Value, at: &str, out: &mut Vec<(String, String)>) {
    match v {
        serde_json::Value::Number(n) => out.push((at.to_owned(), n.to_string())),
        serde_json::Value::Bool(b) => out.push((at.to_owned(), b.to_string())),
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                numbers(x, &format!("{at}[{i}]"), out);
            }
        }
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                numbers(x, &format!("{at}.{k}"), out);
            }
        }
        _ => {}
    }
}

#[test]
fn values_set_by_path_reach_the_models_as_their_case_files_give_them() {
    let root = scratch("values-fuzz");
    fixture(&root);
    let files = deck_files(&root);
    let base = equivalent_base(&root, "base.toml");
    let seed = seed_from_env("VALUES_FUZZ_SEED", 0x5E_7FA1);
    let n = mutants("VALUES_FUZZ_CASES", 30, 150);
    let only = only_from_env("VALUES_FUZZ_ONLY");
    let next = AtomicUsize::new(0);
    let tally = Mutex::new(Tally::default());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                loop {
                    let t = next.fetch_add(1, Ordering::Relaxed);
                    if t >= n {
                        break;
                    }
                    if only.as_ref().is_some_and(|o| !o.contains(&t)) {
                        continue;
                    }
                    let mut rng = Rng(compare::sweep::points::SplitMix64(
                        seed ^ (t as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15),
                    ));
                    let mut mine = Tally::default();
                    match t % 5 {
                        0..=2 => {
                            let axes: Vec<(String, Vec<String>)> = (0..rng.between(1, 3))
                                .map(|_| path_and_values(&mut rng, &base, &files))
                                .collect();
                            sweep_trial(&root, t, "sweep", "base.toml", &axes, &mut mine);
                        }
                        3 => all_failing_trial(&root, t, &mut rng, &mut mine),
                        _ => fit_trial(&root, t, &mut rng, &files, &mut mine),
                    }
                    let mut all = tally.lock().unwrap();
                    for (k, v) in mine.counts {
                        *all.counts.entry(k).or_default() += v;
                    }
                    all.problems.extend(mine.problems);
                }
            });
        }
    });
    let tally = tally.into_inner().unwrap();
    eprintln!("values fuzz: {n} trials (seed {seed:#x}):");
    for (what, count) in &tally.counts {
        eprintln!("  {count:5} x {what}");
    }
    assert!(
        tally.problems.is_empty(),
        "{} problems:\n{}",
        tally.problems.len(),
        tally.problems.join("\n")
    );
    let _ = std::fs::remove_dir_all(root);
}
