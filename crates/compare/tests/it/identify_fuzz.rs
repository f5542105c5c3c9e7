//! A seeded mutation fuzzer of `identify FIT.toml` (docs/reference/sweep-and-fit-files.md,
//! "Fit files"; `compare::identify::spec`).
//!
//! Each mutant is a scratch directory with copies of the bundled fit file
//! (`cases/reference/vaughn1968_appendix_a_fit.toml`, its flight pointed at
//! the copies), the epicyclic case, the deck case with its deck file, and
//! the Appendix A history; then one to three mutations of:
//!
//! - the free list: unknown paths, fields that are not numbers (`name`,
//!   `units`, `sixdof.method`, a table), a path twice, an initial-state path,
//!   deck paths, an empty list, 300 entries, every number field of the case
//!   (21 unknowns), a value of the wrong type;
//! - the `[[flight]]` entries: keys missing or unknown; case and history
//!   paths absolute, missing, a directory, a FIFO, a device, empty, too long,
//!   with a NUL, the wrong kind of file; `set` values extreme (1e308, -0.0,
//!   1e-308, huge integers, nan, inf), of the wrong type, on bad paths, on a
//!   free path, and the case's own extremes (`vehicle.i = 1e-300`,
//!   `flight.speed = 1e300`, `sixdof.rtol` at both ends, `run.t_end_s` huge);
//!   `free_initial` with unknown names, twice, empty, of the wrong type;
//!   many flights (2 to 100 copies); no flight at all;
//! - the history: truncated, NaN/inf and malformed cells, negative,
//!   decreasing and duplicate times, 0 to 3 rows, 10^4 and 10^5 rows, times
//!   of 1e9 s and more, tiny times, empty angles everywhere, huge angles, a
//!   bad header, random bytes;
//! - the name and description: empty, 255 and 300 characters, path
//!   separators, `..`, a NUL, the wrong type, missing; unknown top keys;
//! - the whole file: truncated, bytes inserted, invalid UTF-8, empty, over
//!   its size limit; the fit file argument a directory, a FIFO, missing;
//!   `--out` an existing file.
//!
//! Every mutant runs `identify FIT --json --out DIR` (with `--max-iterations
//! 1` or `0` for three in ten of them, and `1` always for the 10^4 and 10^5
//! rows of angles, whose sensitivities take seconds per iteration in the
//! debug build: a history of 10^5 rows with every angle takes 9 s with
//! `--max-iterations 0` and 90 s to converge there, so it is not a mutant),
//! and a fifth also `identify FIT --max-iterations 1` (the table), each under
//! a wall-clock timeout and `prlimit --as=3000000000` (when prlimit exists).
//! Whatever the input, every run must:
//!
//! - finish before the timeout and not be killed by a signal;
//! - not panic (exit code 101, or "panicked" on stderr);
//! - exit with 0 or 1, and on 1 say why on stderr, naming the fit file (or
//!   the `--out` path it cannot write);
//! - for a mutant with one mutation that breaks a rule, refuse it (exit 1,
//!   no report) with a message that names the field, path or file broken;
//! - say nothing twice in a message (`X: X`, an error and its own source)
//!   and print no control character in one (a NUL of a path, as it is);
//! - print one JSON object with `--json` whenever it prints a report,
//!   `converged` true on exit 0 and false on exit 1; write identify.json and
//!   identify.csv (its documented header) on exit 0;
//! - write no non-finite number (no `NaN`, `inf`, `Infinity` in a CSV cell
//!   or JSON, no null for a number the report always has: a NaN that serde
//!   wrote as null) and print none in words outside quotes, nor a run of
//!   more than 40 digits;
//! - write nothing outside its output directory.
//!
//! The mutants are fixed by their seeds (`IDENTIFY_FUZZ_SEED`, default
//! 0x1D3A71F, and the mutant's index); `IDENTIFY_FUZZ_CASES` sets how many
//! (default 60; with `FUZZ_FULL=1`, as `.ci/run` sets, 300),
//! `IDENTIFY_FUZZ_TIMEOUT_S` the timeout of one run (default 20),
//! `IDENTIFY_FUZZ_THREADS` how many mutants run at a time (default 2);
//! `IDENTIFY_FUZZ_ONLY=6,62` runs only those mutants, and
//! `IDENTIFY_FUZZ_VERBOSE=1` prints every mutant and how each run ended.
//! The counts of mutants tried and failing by mutation class, and of
//! failing runs by failure class, are printed; all failures are reported
//! together, by class with one reproducer each, then one by one; each
//! failing mutant's directory is kept
//! (`$TMPDIR/compare-fuzz-PID-identify-fuzz/failures/`).

use crate::common_fuzz::{
    CASE_FIELDS, ENUM_SWAPS, EXTREME_INTS, EXTREME_NUMBERS, Failure, INSERTS, Kind, NAMES, Outcome,
    Rng, WRONG_TYPES, case, failure_classes, failure_report, files_under, json_lines_problems,
    mutants, only_from_env, output_problems, printed_problems, problem_kind, process_problems,
    run_limited_in, scratch, seed_from_env,
};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The bundled fit file every mutant starts from, its history, and the case
/// its flight names.
const FIT: &str = "reference/vaughn1968_appendix_a_fit.toml";
const HISTORY: &str = "reference/vaughn1968_appendix_a_6dof.csv";
const CASE: &str = "vaughn1968_epicyclic.toml";
/// A case with a deck file (deck paths are number fields there).
const DECK_CASE: &str = "deck_cubic.toml";
const DECK: &str = "decks/cubic.csv";

/// The address-space limit of one run (as fuzz.rs).
const MEM: u64 = 3_000_000_000;

/// identify.csv's header (docs/reference/outputs.md).
const CSV_HEADER: &str = "flight,t_s,alpha_deg,beta_deg,xi_alpha_deg,xi_beta_deg,theta_deg,psi_deg,x,y,z,alpha_6dof_deg,beta_6dof_deg,xi_alpha_6dof_deg,xi_beta_6dof_deg,theta_6dof_deg,psi_6dof_deg,x_6dof,y_6dof,z_6dof,alpha_linear_deg,beta_linear_deg";

/// The names of the mutant directory's files, as the fit file names them.
const FIT_NAME: &str = "fit.toml";
const CASE_NAME: &str = "case.toml";
const DECK_CASE_NAME: &str = "deck.toml";
const HISTORY_NAME: &str = "history.csv";
/// An empty directory, a FIFO (made when a mutant names it) and a regular
/// file given as `--out`.
const SUB: &str = "sub";
const FIFO: &str = "fifo";
const OUT_FILE: &str = "outfile";
const OUT: &str = "out";

// ---------------------------------------------------------------------------
// The generator (`Rng`) and the case fields and values (`CASE_FIELDS`,
// `EXTREME_NUMBERS`, ...) are common_fuzz's.

/// A TOML basic string of `s`.
fn q(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

/// `table.key`, or `key` at the top level.
fn dotted(table: &str, key: &str) -> String {
    if table.is_empty() {
        key.to_owned()
    } else {
        format!("{table}.{key}")
    }
}

/// The case's fields of `kind`, as dotted paths.
fn case_paths(kind: Kind) -> Vec<String> {
    CASE_FIELDS
        .iter()
        .filter(|f| f.2 == kind)
        .map(|f| dotted(f.0, f.1))
        .collect()
}

// ---------------------------------------------------------------------------
// A fit file as keys and values, edited by table and key.

/// A value as TOML text: a literal, an array of literals, an inline table
/// of (key, literal).
#[derive(Clone, Debug)]
enum Lit {
    Raw(String),
    List(Vec<String>),
    Table(Vec<(String, String)>),
}

impl Lit {
    fn of(v: &toml::Value) -> Self {
        match v {
            toml::Value::Array(a) => Lit::List(a.iter().map(ToString::to_string).collect()),
            toml::Value::Table(t) => {
                Lit::Table(t.iter().map(|(k, x)| (q(k), x.to_string())).collect())
            }
            _ => Lit::Raw(v.to_string()),
        }
    }

    fn render(&self) -> String {
        match self {
            Lit::Raw(s) => s.clone(),
            Lit::List(v) => format!("[{}]", v.join(", ")),
            Lit::Table(kv) if kv.is_empty() => "{}".to_owned(),
            Lit::Table(kv) => {
                let items: Vec<String> = kv.iter().map(|(k, v)| format!("{k} = {v}")).collect();
                format!("{{ {} }}", items.join(", "))
            }
        }
    }
}

/// The keys of one table, in order.
type Keys = Vec<(String, Lit)>;

fn find<'a>(keys: &'a mut Keys, key: &str) -> Option<&'a mut Lit> {
    keys.iter_mut().find(|(k, _)| k == key).map(|(_, v)| v)
}

/// Sets `key`, adding it if absent.
fn put(keys: &mut Keys, key: &str, v: Lit) {
    match find(keys, key) {
        Some(slot) => *slot = v,
        None => keys.push((key.to_owned(), v)),
    }
}

fn remove(keys: &mut Keys, key: &str) -> bool {
    let before = keys.len();
    keys.retain(|(k, _)| k != key);
    keys.len() != before
}

#[derive(Clone)]
struct Fit {
    top: Keys,
    flights: Vec<Keys>,
    /// Raw lines after the flights.
    tail: Vec<String>,
    /// The file's bytes instead, once a mutation made it bytes.
    bytes: Option<Vec<u8>>,
}

impl Fit {
    /// The bundled fit file, its flight's case and history the mutant
    /// directory's copies.
    fn bundled() -> Self {
        let text = std::fs::read_to_string(case(FIT)).unwrap();
        let table: toml::Table = toml::from_str(&text).unwrap();
        let mut top = Keys::new();
        let mut flights = Vec::new();
        for (k, v) in &table {
            if k == "flight" {
                for f in v.as_array().expect("[[flight]] tables") {
                    let mut keys: Keys = f
                        .as_table()
                        .unwrap()
                        .iter()
                        .map(|(k, x)| (k.clone(), Lit::of(x)))
                        .collect();
                    put(&mut keys, "case", Lit::Raw(q(CASE_NAME)));
                    put(&mut keys, "history", Lit::Raw(q(HISTORY_NAME)));
                    flights.push(keys);
                }
            } else {
                top.push((k.clone(), Lit::of(v)));
            }
        }
        assert_eq!(flights.len(), 1, "the bundled fit file's flights");
        Fit {
            top,
            flights,
            tail: Vec::new(),
            bytes: None,
        }
    }

    fn text(&self) -> String {
        let mut s = String::new();
        let line = |s: &mut String, (k, v): &(String, Lit)| {
            s.push_str(&format!("{k} = {}\n", v.render()));
        };
        for kv in &self.top {
            line(&mut s, kv);
        }
        for f in &self.flights {
            s.push_str("\n[[flight]]\n");
            for kv in f {
                line(&mut s, kv);
            }
        }
        for l in &self.tail {
            s.push_str(l);
            s.push('\n');
        }
        s
    }

    fn render(&self) -> Vec<u8> {
        self.bytes
            .clone()
            .unwrap_or_else(|| self.text().into_bytes())
    }

    /// The free list's paths, when it is a list of strings.
    fn free_paths(&mut self) -> Option<Vec<String>> {
        match find(&mut self.top, "free")? {
            Lit::List(v) => Some(
                v.iter()
                    .filter_map(|s| toml::from_str::<toml::Table>(&format!("x = {s}")).ok())
                    .filter_map(|t| t.get("x")?.as_str().map(str::to_owned))
                    .collect(),
            ),
            _ => None,
        }
    }
}

// ---------------------------------------------------------------------------
// A history as cells.

#[derive(Clone)]
struct Hist {
    /// Comment lines before the header.
    pre: Vec<String>,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
    bytes: Option<Vec<u8>>,
}

impl Hist {
    fn bundled() -> Self {
        let text = std::fs::read_to_string(case(HISTORY)).unwrap();
        let mut pre = Vec::new();
        let mut lines = text.lines();
        let header = loop {
            let l = lines.next().expect("a header");
            if l.starts_with('#') {
                pre.push(l.to_owned());
            } else {
                break l.split(',').map(str::to_owned).collect::<Vec<_>>();
            }
        };
        assert_eq!(
            header,
            ["t_s", "alpha_deg", "beta_deg"],
            "the history's header"
        );
        let rows: Vec<Vec<String>> = lines
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect();
        assert_eq!(rows.len(), 23, "the history's rows");
        Hist {
            pre,
            header,
            rows,
            bytes: None,
        }
    }

    fn render(&self) -> Vec<u8> {
        if let Some(b) = &self.bytes {
            return b.clone();
        }
        let mut s = String::new();
        for l in &self.pre {
            s.push_str(l);
            s.push('\n');
        }
        s.push_str(&self.header.join(","));
        s.push('\n');
        for r in &self.rows {
            s.push_str(&r.join(","));
            s.push('\n');
        }
        s.into_bytes()
    }

    /// The rows as numbers (a cell that is not one is NaN).
    fn numbers(&self) -> Vec<[f64; 3]> {
        self.rows
            .iter()
            .map(|r| {
                let x = |j: usize| {
                    r.get(j)
                        .and_then(|c| c.trim().parse().ok())
                        .unwrap_or(f64::NAN)
                };
                [x(0), x(1), x(2)]
            })
            .collect()
    }

    /// Maps every time cell that is a number.
    fn map_times(&mut self, f: impl Fn(f64) -> f64) {
        for r in &mut self.rows {
            if let Some(t) = r.first().and_then(|c| c.trim().parse::<f64>().ok()) {
                r[0] = format!("{:e}", f(t));
            }
        }
    }
}

/// `n` rows over the seed's 1.1 s, angles interpolated, on every `every`-th
/// row only (the others empty).
fn dense_rows(seed: &[[f64; 3]], n: usize, every: usize) -> Vec<Vec<String>> {
    let end = seed.last().map_or(1.1, |r| r[0]);
    (0..n)
        .map(|k| {
            let t = end * k as f64 / n as f64;
            if k % every != 0 {
                return vec![format!("{t:.9}"), String::new(), String::new()];
            }
            let i = seed
                .windows(2)
                .position(|w| w[1][0] > t)
                .unwrap_or(seed.len().saturating_sub(2));
            let (a, b) = (seed[i], seed[(i + 1).min(seed.len() - 1)]);
            let s = if b[0] > a[0] {
                (t - a[0]) / (b[0] - a[0])
            } else {
                0.0
            };
            let lerp = |j: usize| a[j] + s * (b[j] - a[j]);
            vec![
                format!("{t:.9}"),
                format!("{:.5}", lerp(1)),
                format!("{:.5}", lerp(2)),
            ]
        })
        .collect()
}

// ---------------------------------------------------------------------------
// The mutations.

/// What a mutant with this one mutation must do: be refused (exit 1, no
/// report), with a message naming one of `names`.
#[derive(Clone, Debug)]
struct Expect {
    names: Vec<String>,
    /// Only for the runs with `--out`.
    with_out: bool,
}

/// [`refused`] when `cond` holds.
fn refused_if(cond: bool, names: &[&str]) -> Option<Expect> {
    refused(names).filter(|_| cond)
}

fn refused(names: &[&str]) -> Option<Expect> {
    Some(Expect {
        names: names.iter().map(|s| s.to_string()).collect(),
        with_out: false,
    })
}

/// One mutation: its class, what it did, what it must give.
struct Mutation {
    class: &'static str,
    what: String,
    expect: Option<Expect>,
}

fn mutation(class: &'static str, what: String, expect: Option<Expect>) -> Option<Mutation> {
    Some(Mutation {
        class,
        what,
        expect,
    })
}

/// A mutant being made.
struct Work {
    fit: Fit,
    hist: Hist,
    seed_rows: Vec<[f64; 3]>,
    /// The fit file argument and `--out`, names in the mutant directory.
    fit_arg: &'static str,
    out_arg: &'static str,
    /// A FIFO is named.
    fifo: bool,
    /// A mutation that takes seconds (many rows, many flights): no second.
    heavy: bool,
    /// `--max-iterations` forced by a mutation.
    iterations: Option<&'static str>,
}

/// Paths that are no case or history: (TOML literal, whether a FIFO is
/// needed).
fn bad_paths(rng: &mut Rng, ext: &str) -> (String, bool) {
    let long = format!("{}.{ext}", "a".repeat(rng.between(256, 5000)));
    let items: Vec<(String, bool)> = vec![
        (q(&format!("/nonexistent-dir/x.{ext}")), false),
        (q(&format!("missing.{ext}")), false),
        (q("."), false),
        (q(SUB), false),
        (q(&format!("{SUB}/")), false),
        (q(FIFO), true),
        (q("/dev/null"), false),
        (q("/dev/zero"), false),
        (q("/dev/urandom"), false),
        (q(""), false),
        (q(&long), false),
        (q(&format!("x\u{0}y.{ext}")), false),
        (q(&format!("{CASE_NAME}/x.{ext}")), false),
        (
            q(&format!("../../../../../../../nonexistent/x.{ext}")),
            false,
        ),
        (q(&format!("~/x.{ext}")), false),
    ];
    rng.pick(&items).clone()
}

/// The number fields the epicyclic case gives, but its initial state.
fn given_paths() -> &'static [String] {
    static PATHS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    PATHS.get_or_init(|| {
        let text = std::fs::read_to_string(case(CASE)).unwrap();
        let table: toml::Table = toml::from_str(&text).unwrap();
        case_paths(Kind::Num)
            .into_iter()
            .filter(|p| !p.starts_with("initial.") && p != "flight.spin_rad_s")
            .filter(|p| {
                let (t, k) = p.split_once('.').unwrap_or(("", p));
                let section = if t.is_empty() {
                    Some(&table)
                } else {
                    table.get(t).and_then(toml::Value::as_table)
                };
                section.is_some_and(|s| s.get(k).is_some_and(toml::Value::is_float))
            })
            .collect()
    })
}

/// The free list (when [`Fit::free_paths`] gave its paths, a list).
fn free_list(w: &mut Work) -> &mut Vec<String> {
    match find(&mut w.fit.top, "free") {
        Some(Lit::List(list)) => list,
        _ => unreachable!("free is a list"),
    }
}

fn mutate_free(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    let paths = w.fit.free_paths()?;
    const CLASS: &str = "free list";
    match rng.below(10) {
        0 => {
            let p = *rng.pick(&[
                "aero.cm_bogus",
                "bogus",
                "vehicle.i.x",
                "aero..cm_alpha",
                "",
                ".",
                "aero.",
                ".aero",
                "aero.cm_alpha.x",
                "AERO.CM_ALPHA",
                " aero.cm_alpha",
                "aero.cm_alpha ",
                "aero.deck.x",
                "vehicle.ix\u{0}",
                "caf\u{e9}.x",
            ]);
            free_list(w).push(q(p));
            let names = if p.trim().is_empty() || p == "." {
                vec!["free"]
            } else {
                vec![p.trim_end_matches('\u{0}')]
            };
            mutation(CLASS, format!("free += {p:?} (unknown)"), refused(&names))
        }
        1 => {
            let p = *rng.pick(&[
                "name",
                "units",
                "description",
                "sixdof.method",
                "sixdof.angle_law",
                "sixdof.dynamic_pressure",
                "flight.gravity",
                "aero",
                "vehicle",
                "initial",
                "sixdof.max_steps",
                "sixdof.rk4_steps_per_output",
                "check",
                "aero.deck",
            ]);
            free_list(w).push(q(p));
            mutation(
                CLASS,
                format!("free += {p:?} (not a number)"),
                refused(&[p]),
            )
        }
        2 => {
            let p = rng.pick(&paths).clone();
            free_list(w).push(q(&p));
            mutation(CLASS, format!("free += {p:?} (twice)"), refused(&[&p]))
        }
        3 => {
            let p = *rng.pick(&[
                "initial.alpha_deg",
                "initial.beta_deg",
                "initial.alpha_dot_deg_s",
                "initial.beta_dot_deg_s",
                "flight.spin_rad_s",
            ]);
            free_list(w).push(q(p));
            mutation(
                CLASS,
                format!("free += {p:?} (an initial state)"),
                refused(&[p]),
            )
        }
        4 => {
            let p = *rng.pick(&[
                "aero.deck.scale.cm",
                "aero.deck.scale.cn",
                "aero.deck.cm",
                "aero.deck.mach",
                "aero.deck.file",
            ]);
            free_list(w).push(q(p));
            mutation(CLASS, format!("free += {p:?} (a deck path)"), None)
        }
        5 => {
            free_list(w).clear();
            mutation(CLASS, "free = []".into(), refused(&["free"]))
        }
        6 => {
            let how = rng.below(3);
            if how == 2 && w.heavy {
                return None;
            }
            let list = free_list(w);
            let what = match how {
                0 => {
                    list.extend((0..300 - list.len().min(300)).map(|k| q(&format!("aero.c{k}"))));
                    "free: 300 entries, unknown paths aero.c0, ..."
                }
                1 => {
                    list.resize(300, q("aero.cm_alpha"));
                    "free: 300 entries, aero.cm_alpha repeated"
                }
                _ => {
                    *list = given_paths().iter().map(|p| q(p)).collect();
                    list.push(q("aero.cn_alpha"));
                    w.heavy = true;
                    "free: every number field the case gives but the initial state, and aero.cn_alpha"
                }
            };
            let expect = match how {
                0 => refused(&["aero.c0"]),
                1 => refused(&["aero.cm_alpha"]),
                _ => None,
            };
            mutation(CLASS, what.into(), expect)
        }
        7 => {
            let v = *rng.pick(&[
                "\"aero.cm_alpha\"",
                "[1.0, 2.0]",
                "[[\"aero.cm_alpha\"]]",
                "{}",
                "true",
                "[\"aero.cm_alpha\", 1]",
            ]);
            put(&mut w.fit.top, "free", Lit::Raw(v.to_owned()));
            mutation(CLASS, format!("free = {v}"), refused(&["free"]))
        }
        8 => {
            remove(&mut w.fit.top, "free");
            mutation(CLASS, "free deleted".into(), refused(&["free"]))
        }
        _ => {
            // A number field: valid, though it may not change the angles.
            let mut fields = case_paths(Kind::Num);
            fields.retain(|p| !p.starts_with("initial.") && p != "flight.spin_rad_s");
            let p = rng.pick(&fields).clone();
            if paths.contains(&p) {
                return None;
            }
            free_list(w).push(q(&p));
            mutation(CLASS, format!("free += {p:?}"), None)
        }
    }
}

/// A flight to mutate.
fn some_flight<'a>(rng: &mut Rng, w: &'a mut Work) -> Option<(usize, &'a mut Keys)> {
    if w.fit.flights.is_empty() {
        return None;
    }
    let k = rng.below(w.fit.flights.len());
    Some((k, &mut w.fit.flights[k]))
}

fn mutate_flight(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    const CLASS: &str = "flight entry";
    match rng.below(6) {
        0 => {
            let (k, f) = some_flight(rng, w)?;
            let key = *rng.pick(&["case", "history", "set", "free_initial"]);
            if !remove(f, key) {
                return None;
            }
            let expect = refused_if(matches!(key, "case" | "history"), &[key]);
            mutation(CLASS, format!("flight[{k}].{key} deleted"), expect)
        }
        1 => {
            let (k, f) = some_flight(rng, w)?;
            let (key, v) = *rng.pick(&[
                ("bogus", "1"),
                ("Case", "\"case.toml\""),
                ("histories", "\"history.csv\""),
                ("free", "[]"),
                ("sets", "{}"),
                ("spin_rad_s", "1.0"),
            ]);
            if find(f, key).is_some() {
                return None;
            }
            f.push((key.to_owned(), Lit::Raw(v.to_owned())));
            mutation(
                CLASS,
                format!("flight[{k}].{key} = {v} (unknown)"),
                refused(&[key]),
            )
        }
        2 | 3 => {
            let which = if rng.chance(50) { "case" } else { "history" };
            let ext = if which == "case" { "toml" } else { "csv" };
            let what = rng.below(4);
            let (v, fifo, expect) = match what {
                0 => {
                    let (v, fifo) = bad_paths(rng, ext);
                    (v, fifo, refused(&["flight["]))
                }
                1 => {
                    // The wrong kind of file.
                    let other = if which == "case" {
                        *rng.pick(&[HISTORY_NAME, FIT_NAME, DECK])
                    } else {
                        *rng.pick(&[CASE_NAME, FIT_NAME])
                    };
                    (q(other), false, refused(&["flight[", other]))
                }
                2 => {
                    let v = *rng.pick(&["5", "[\"case.toml\"]", "{}", "true"]);
                    (v.to_owned(), false, refused(&[which]))
                }
                _ => {
                    // Valid: an absolute path, or the deck case.
                    let v = if which == "case" && rng.chance(50) {
                        q(DECK_CASE_NAME)
                    } else {
                        // The runner makes {DIR} the mutant directory.
                        q(&format!(
                            "{{DIR}}/{}",
                            if which == "case" {
                                CASE_NAME
                            } else {
                                HISTORY_NAME
                            }
                        ))
                    };
                    (v, false, None)
                }
            };
            let (k, f) = some_flight(rng, w)?;
            put(f, which, Lit::Raw(v.clone()));
            w.fifo |= fifo;
            let shown: String = v.chars().take(60).collect();
            mutation(CLASS, format!("flight[{k}].{which} = {shown}"), expect)
        }
        4 => {
            if w.heavy || w.fit.flights.is_empty() {
                return None;
            }
            let (count, none_initial) = *rng.pick(&[
                (2, false),
                (3, false),
                (10, false),
                (60, false),
                (60, true),
                (100, true),
            ]);
            let mut first = w.fit.flights[0].clone();
            if none_initial {
                put(&mut first, "free_initial", Lit::List(Vec::new()));
            }
            w.fit.flights = vec![first; count];
            w.heavy = true;
            mutation(
                "many flights",
                format!(
                    "{count} copies of flight[0]{}",
                    if none_initial {
                        ", free_initial = []"
                    } else {
                        ""
                    }
                ),
                None,
            )
        }
        _ => {
            let how = rng.below(4);
            let (what, expect) = match how {
                0 => {
                    w.fit.flights.clear();
                    ("no [[flight]]", refused(&["flight"]))
                }
                1 => {
                    w.fit.flights.clear();
                    w.fit.tail.push("flight = 5".into());
                    ("flight = 5", refused(&["flight"]))
                }
                2 => {
                    w.fit.flights.clear();
                    w.fit.tail.push("flight = []".into());
                    ("flight = []", refused(&["flight"]))
                }
                _ => {
                    w.fit.flights.push(Keys::new());
                    ("an empty [[flight]] added", refused(&["case"]))
                }
            };
            mutation(CLASS, what.into(), expect)
        }
    }
}

/// Extreme values of the case: its inertia, speed, tolerances and window at
/// both ends, and a few more.
const SET_EXTREMES: &[(&str, &str)] = &[
    ("vehicle.i", "1e-300"),
    ("vehicle.i", "1e300"),
    ("vehicle.ix", "1e-300"),
    ("flight.speed", "1e300"),
    ("flight.speed", "1e-300"),
    ("flight.dynamic_pressure", "1e300"),
    ("sixdof.rtol", "1e-300"),
    ("sixdof.rtol", "0.0"),
    ("sixdof.rtol", "1e300"),
    ("sixdof.rtol", "5e-324"),
    ("sixdof.rtol", "1e-14"),
    ("sixdof.rtol", "0.1"),
    ("sixdof.rtol", "0.5"),
    ("sixdof.atol", "1e-300"),
    ("run.t_end_s", "1e300"),
    ("run.t_end_s", "1e9"),
    ("run.t_end_s", "5e-324"),
    ("run.t_end_s", "0.01"),
    ("run.dt_s", "1e-9"),
    ("initial.alpha_deg", "89.9"),
    ("initial.alpha_deg", "1e300"),
    ("initial.alpha_dot_deg_s", "1e9"),
    ("flight.spin_rad_s", "1e9"),
    ("aero.cm_alpha", "1e308"),
    ("aero.cm_alpha", "-1e308"),
    ("aero.cm_alpha", "0.0"),
    ("aero.cn_alpha", "1e300"),
    ("vehicle.mass", "1e-300"),
    ("vehicle.mass", "0.0"),
    ("sixdof.max_steps", "1"),
    ("sixdof.max_steps", "9223372036854775807"),
];

/// Extremes beside common_fuzz's.
const MORE_EXTREMES: &[&str] = &["1e-308", "-1e-308", "-0.0", "1e308"];

fn mutate_set(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    const CLASS: &str = "case via set";
    let free = w.fit.free_paths().unwrap_or_default();
    let (k, f) = some_flight(rng, w)?;
    let mut entries = match find(f, "set") {
        Some(Lit::Table(t)) => t.clone(),
        Some(_) => return None,
        None => Vec::new(),
    };
    let mut entry = |path: &str, v: &str| {
        let key = q(path);
        entries.retain(|(k, _)| *k != key);
        entries.push((key, v.to_owned()));
    };
    let (what, expect) = match rng.below(9) {
        0 | 1 => {
            let (p, v) = *rng.pick(SET_EXTREMES);
            entry(p, v);
            (format!("{p} = {v}"), None)
        }
        2 | 3 => {
            let ints = case_paths(Kind::Int);
            let mut nums = case_paths(Kind::Num);
            nums.retain(|p| !free.contains(p));
            let int = rng.chance(15);
            let p = rng.pick(if int { &ints } else { &nums }).clone();
            let v = if int {
                *rng.pick(EXTREME_INTS)
            } else if rng.chance(20) {
                *rng.pick(MORE_EXTREMES)
            } else {
                *rng.pick(EXTREME_NUMBERS)
            };
            entry(&p, v);
            (format!("{p} = {v}"), None)
        }
        4 => {
            let mut nums = case_paths(Kind::Num);
            nums.retain(|p| !free.contains(p));
            let p = rng.pick(&nums).clone();
            let v = *rng.pick(WRONG_TYPES);
            entry(&p, v);
            (format!("{p} = {v} (the wrong type)"), refused(&[&p]))
        }
        5 => {
            if free.is_empty() {
                return None;
            }
            let p = rng.pick(&free).clone();
            entry(&p, "1.0");
            (format!("{p} = 1.0 (a free path)"), refused(&[&p]))
        }
        6 => {
            let (p, v, name) = *rng.pick(&[
                ("", "1.0", "set"),
                ("a..b", "1.0", "a..b"),
                ("name.x", "1.0", "name.x"),
                ("aero.bogus", "1.0", "bogus"),
                ("aero", "1.0", "aero"),
                ("vehicle.i.x", "1.0", "vehicle.i.x"),
                (".", "1.0", "set"),
                ("vehicle.", "1.0", "vehicle."),
            ]);
            entry(p, v);
            (format!("{p:?} = {v} (a bad path)"), refused(&[name]))
        }
        7 => {
            let (p, v) = if rng.chance(50) {
                let (t, key, vs) = *rng.pick(ENUM_SWAPS);
                (dotted(t, key), *rng.pick(vs))
            } else {
                let v = *rng.pick(&[
                    "\"decks/cubic.csv\"",
                    "\"/dev/zero\"",
                    "\"fifo\"",
                    "\"missing.csv\"",
                    "\"sub\"",
                    "\"\"",
                    "\"../../../../../../etc/passwd\"",
                ]);
                w.fifo |= v == "\"fifo\"";
                ("aero.deck.file".to_owned(), v)
            };
            entry(&p, v);
            (format!("{p} = {v}"), None)
        }
        _ => {
            let v = *rng.pick(&["5", "[1.0]", "\"x\"", "true"]);
            let (k, f) = some_flight(rng, w)?;
            put(f, "set", Lit::Raw(v.to_owned()));
            return mutation(CLASS, format!("flight[{k}].set = {v}"), refused(&["set"]));
        }
    };
    put(&mut w.fit.flights[k], "set", Lit::Table(entries));
    mutation(CLASS, format!("flight[{k}].set: {what}"), expect)
}

fn mutate_free_initial(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    const CLASS: &str = "free_initial";
    let (k, f) = some_flight(rng, w)?;
    let list = |v: &[&str]| Lit::List(v.iter().map(|s| q(s)).collect());
    let (v, expect) = match rng.below(7) {
        0 => {
            let bad = *rng.pick(&["gamma", "ALPHA_DEG", "alpha", "spin", "alpha_deg "]);
            (list(&["alpha_deg", bad]), refused(&[bad.trim_end()]))
        }
        1 => (list(&[""]), refused(&["free_initial"])),
        2 => (
            list(&["alpha_deg", "beta_deg", "alpha_deg"]),
            refused(&["free_initial"]),
        ),
        3 => (Lit::List(Vec::new()), None),
        4 => (
            list(&[
                "alpha_deg",
                "beta_deg",
                "alpha_dot_deg_s",
                "beta_dot_deg_s",
                "spin_rad_s",
            ]),
            None,
        ),
        5 => {
            let v = *rng.pick(&["\"alpha_deg\"", "[1]", "{}", "[[\"alpha_deg\"]]"]);
            (Lit::Raw(v.to_owned()), refused(&["free_initial"]))
        }
        _ => (list(&["beta_deg"; 300]), refused(&["free_initial"])),
    };
    let shown: String = v.render().chars().take(80).collect();
    put(f, "free_initial", v);
    mutation(CLASS, format!("flight[{k}].free_initial = {shown}"), expect)
}

fn mutate_name(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    const CLASS: &str = "name and description";
    let top = &mut w.fit.top;
    match rng.below(7) {
        0 | 1 => {
            let n = *rng.pick(&[0usize, 1, 255, 256, 300, 5000]);
            put(top, "name", Lit::Raw(q(&"n".repeat(n))));
            let expect = refused_if(n == 0 || n > 255, &["name"]);
            mutation(CLASS, format!("name = {n} characters"), expect)
        }
        2 => {
            let v = *rng.pick(NAMES);
            put(top, "name", Lit::Raw(v.to_owned()));
            let valid = v == "\"summary.csv\"";
            let expect = refused_if(!valid, &["name"]);
            mutation(CLASS, format!("name = {v}"), expect)
        }
        3 => {
            let (v, expect) = *rng.pick(&[
                ("\"a\\\\b\"", true),
                ("\"x y\"", true),
                ("\"name\\n\"", true),
                ("5", true),
                ("[\"x\"]", true),
                ("\"-x\"", false),
                ("\"x.toml\"", false),
            ]);
            put(top, "name", Lit::Raw(v.to_owned()));
            let expect = refused_if(expect, &["name"]);
            mutation(CLASS, format!("name = {v}"), expect)
        }
        4 => {
            let key = *rng.pick(&["name", "description"]);
            remove(top, key);
            let expect = refused_if(key == "name", &["name"]);
            mutation(CLASS, format!("{key} deleted"), expect)
        }
        5 => {
            let (v, what, expect): (String, &str, bool) = match rng.below(5) {
                0 => (q(&"d".repeat(300)), "300 characters", false),
                1 => (q(&"d".repeat(100_000)), "100000 characters", false),
                2 => (
                    q("two\nlines\u{0}and NaN inf"),
                    "a newline, a NUL, NaN",
                    false,
                ),
                3 => ("5".to_owned(), "5", true),
                _ => (
                    q(&"d".repeat(2 << 20)),
                    "2 MiB (the file over its limit)",
                    true,
                ),
            };
            put(top, "description", Lit::Raw(v));
            let expect = refused_if(expect, &["description", "MiB", "bytes"]);
            mutation(CLASS, format!("description = {what}"), expect)
        }
        _ => {
            let (key, v) = *rng.pick(&[
                ("bogus", "1"),
                ("units", "\"ft-slug-s\""),
                ("Name", "\"x\""),
                ("flights", "[]"),
                ("seed", "3"),
            ]);
            if find(top, key).is_some() {
                return None;
            }
            top.push((key.to_owned(), Lit::Raw(v.to_owned())));
            mutation(CLASS, format!("{key} = {v} (unknown)"), refused(&[key]))
        }
    }
}

/// A change of every number of a column, and its description.
type NumberMap = (&'static str, fn(f64) -> f64);

/// Huge and tiny times.
const TIME_MAPS: &[NumberMap] = &[
    ("times x 1e9", |t| t * 1e9),
    ("times + 1e9 s", |t| t + 1e9),
    ("times x 1e300", |t| t * 1e300),
    ("times x 1e-300", |t| t * 1e-300),
    ("times x 5e-324", |t| t * 5e-324),
    ("times x 1e-9", |t| t * 1e-9),
];

/// Huge, tiny and constant angles.
const ANGLE_MAPS: &[NumberMap] = &[
    ("angles x 1e4", |a| a * 1e4),
    ("angles 0", |_| 0.0),
    ("angles x 1e-300", |a| a * 1e-300),
    ("angles 90 deg", |_| 90.0),
];

fn mutate_history(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    const CLASS: &str = "history";
    let at = refused(&[HISTORY_NAME]);
    let h = &mut w.hist;
    if h.bytes.is_some() {
        return None;
    }
    let n = h.rows.len();
    let (what, expect): (String, Option<Expect>) = match rng.below(15) {
        0 => {
            let mut b = h.render();
            let cut = rng.below(b.len() + 1);
            b.truncate(cut);
            h.bytes = Some(b);
            (format!("truncated at byte {cut}"), None)
        }
        1 | 2 => {
            if n == 0 {
                return None;
            }
            let (r, c) = (rng.below(n), rng.below(3));
            let (v, bad) = *rng.pick(&[
                ("nan", true),
                ("NaN", true),
                ("inf", true),
                ("-inf", true),
                ("1e400", true),
                ("abc", true),
                ("0x10", true),
                ("1,5", true),
                ("1e308", false),
                ("-1e308", false),
                ("5e-324", false),
                ("", false),
                ("-0", false),
            ]);
            if c >= h.rows[r].len() {
                return None;
            }
            h.rows[r][c] = v.to_owned();
            let expect = refused_if(bad || (c == 0 && v.is_empty()), &[HISTORY_NAME]);
            (format!("row {r} {} = {v:?}", h.header[c]), expect)
        }
        3 => {
            let (what, shift): (&str, f64) =
                *rng.pick(&[("-0.5", -0.5), ("-0.05", -0.05), ("-1e-300", -1e-300)]);
            h.map_times(|t| t + shift);
            (format!("times shifted by {what} (before launch)"), at)
        }
        4 => {
            if n < 2 {
                return None;
            }
            if rng.chance(50) {
                let r = rng.below(n - 1);
                let (t0, t1) = (h.rows[r][0].clone(), h.rows[r + 1][0].clone());
                h.rows[r][0] = t1;
                h.rows[r + 1][0] = t0;
                (format!("rows {r} and {} swap times", r + 1), at)
            } else {
                h.rows.reverse();
                ("rows reversed (decreasing times)".into(), at)
            }
        }
        5 => {
            if n == 0 {
                return None;
            }
            let r = rng.below(n);
            let row = h.rows[r].clone();
            h.rows.insert(r, row);
            (format!("row {r} twice (a duplicate time)"), at)
        }
        6 => {
            let keep = rng.below(4).min(n);
            h.rows.truncate(keep);
            let expect = refused_if(keep <= 1, &[HISTORY_NAME, "angles"]);
            (format!("{keep} rows kept"), expect)
        }
        7 | 8 => {
            if w.heavy {
                return None;
            }
            let seed = w.seed_rows.clone();
            let (what, rows, iterations): (&str, Vec<Vec<String>>, Option<&'static str>) =
                match rng.below(4) {
                    0 => (
                        "100000 rows 0.05 s apart (to 5000 s)",
                        (0..100_000)
                            .map(|k| {
                                let s = seed[k % seed.len()];
                                vec![
                                    format!("{:.2}", k as f64 * 0.05),
                                    format!("{}", s[1]),
                                    format!("{}", s[2]),
                                ]
                            })
                            .collect(),
                        None,
                    ),
                    1 => (
                        "100000 rows in 1.1 s, angles on every 1000th",
                        dense_rows(&seed, 100_000, 1000),
                        None,
                    ),
                    2 => (
                        "100000 rows in 1.1 s, angles on every 10th",
                        dense_rows(&seed, 100_000, 10),
                        Some("1"),
                    ),
                    _ => (
                        "10000 rows in 1.1 s, every angle",
                        dense_rows(&seed, 10_000, 1),
                        Some("1"),
                    ),
                };
            h.rows = rows;
            w.heavy = true;
            w.iterations = iterations;
            (what.to_owned(), None)
        }
        9 => {
            let (what, f) = *rng.pick(TIME_MAPS);
            h.map_times(f);
            (what.to_owned(), None)
        }
        10 => {
            let which = rng.below(4);
            for r in h.rows.iter_mut() {
                for (c, cell) in r.iter_mut().enumerate().skip(1).take(2) {
                    if which == 2 || which + 1 == c {
                        cell.clear();
                    }
                }
            }
            if which == 3 {
                // Every angle empty but the first row's.
                for r in h.rows.iter_mut().skip(1) {
                    r[1].clear();
                    r[2].clear();
                }
            }
            let expect = refused_if(which >= 2, &[HISTORY_NAME, "angles"]);
            (
                [
                    "every alpha empty",
                    "every beta empty",
                    "every angle empty",
                    "every angle empty but row 0's",
                ][which]
                    .to_owned(),
                expect,
            )
        }
        11 => {
            let (what, f) = *rng.pick(ANGLE_MAPS);
            for r in h.rows.iter_mut() {
                for cell in r.iter_mut().skip(1).take(2) {
                    if let Ok(a) = cell.trim().parse::<f64>() {
                        *cell = format!("{:e}", f(a));
                    }
                }
            }
            (what.to_owned(), None)
        }
        12 => {
            let (what, expect) = match rng.below(4) {
                0 => {
                    h.header[1] = "alpha".into();
                    ("header alpha_deg renamed alpha", true)
                }
                1 => {
                    h.header.truncate(2);
                    for r in h.rows.iter_mut() {
                        r.truncate(2);
                    }
                    ("column beta_deg deleted", true)
                }
                2 => {
                    h.header.push("extra".into());
                    for r in h.rows.iter_mut() {
                        r.push("nan".into());
                    }
                    ("an extra column of nan", false)
                }
                _ => {
                    h.header = vec!["t_s".into(), "t_s".into(), "beta_deg".into()];
                    ("header t_s,t_s,beta_deg", true)
                }
            };
            let expect = refused_if(expect, &[HISTORY_NAME]);
            (what.to_owned(), expect)
        }
        _ => {
            let (what, bytes, expect): (&str, Vec<u8>, bool) = match rng.below(6) {
                0 => ("an empty file", Vec::new(), true),
                1 => ("a BOM only", "\u{feff}".into(), true),
                2 => {
                    let len = rng.between(1, 300);
                    let b = (0..len).map(|_| rng.next_u64() as u8).collect();
                    ("random bytes", b, false)
                }
                3 => (
                    "the header only",
                    b"t_s,alpha_deg,beta_deg\n".to_vec(),
                    true,
                ),
                4 => {
                    let mut b = h.render();
                    let len = b.len();
                    b.insert(len / 2, 0xff);
                    ("a 0xff byte in the middle", b, true)
                }
                _ => {
                    let text = String::from_utf8(h.render()).unwrap();
                    (
                        "CRLF line endings",
                        text.replace('\n', "\r\n").into_bytes(),
                        false,
                    )
                }
            };
            h.bytes = Some(bytes);
            let expect = refused_if(expect, &[HISTORY_NAME, "angles"]);
            (format!("whole history: {what}"), expect)
        }
    };
    mutation(CLASS, what, expect)
}

fn mutate_file(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    const CLASS: &str = "whole file and arguments";
    let fit_text = || w.fit.render();
    match rng.below(7) {
        0 => {
            let mut b = fit_text();
            let cut = rng.below(b.len() + 1);
            b.truncate(cut);
            w.fit.bytes = Some(b);
            mutation(CLASS, format!("fit file truncated at byte {cut}"), None)
        }
        1 => {
            let mut b = fit_text();
            let at = rng.below(b.len() + 1);
            let ins: Vec<u8> = if rng.chance(50) {
                (0..rng.between(1, 8))
                    .map(|_| rng.next_u64() as u8)
                    .collect()
            } else {
                rng.pick(INSERTS).as_bytes().to_vec()
            };
            b.splice(at..at, ins.iter().copied());
            w.fit.bytes = Some(b);
            mutation(
                CLASS,
                format!("bytes {ins:02x?} inserted at byte {at}"),
                None,
            )
        }
        2 => {
            let (what, b, expect): (&str, Vec<u8>, bool) = match rng.below(4) {
                0 => ("empty", Vec::new(), true),
                1 => (
                    "invalid UTF-8",
                    [b"\xff\xfe".as_slice(), &fit_text()].concat(),
                    true,
                ),
                2 => (
                    "a BOM first",
                    ["\u{feff}".as_bytes(), &fit_text()].concat(),
                    false,
                ),
                _ => {
                    let t = String::from_utf8(fit_text()).unwrap_or_default();
                    (
                        "CRLF line endings",
                        t.replace('\n', "\r\n").into_bytes(),
                        false,
                    )
                }
            };
            w.fit.bytes = Some(b);
            let expect = refused_if(expect, &[]);
            mutation(CLASS, format!("fit file: {what}"), expect)
        }
        3 => {
            let (arg, fifo) = *rng.pick(&[(SUB, false), (FIFO, true), ("missing.toml", false)]);
            w.fit_arg = arg;
            w.fifo |= fifo;
            mutation(
                CLASS,
                format!("the fit file argument is {arg}"),
                refused(&[]),
            )
        }
        4 => {
            w.out_arg = OUT_FILE;
            let expect = Expect {
                names: vec![OUT_FILE.into()],
                with_out: true,
            };
            mutation(CLASS, "--out names an existing file".into(), Some(expect))
        }
        5 => {
            let key = rng.pick(&["name", "free"]).to_owned();
            let v = find(&mut w.fit.top, key)?.render();
            // A key given twice, at the top (before the first table).
            w.fit.top.push((key.to_owned(), Lit::Raw(v)));
            mutation(CLASS, format!("{key} given twice"), refused(&[key]))
        }
        _ => {
            let key = *rng.pick(&["case", "history"]);
            let f = w.fit.flights.first_mut()?;
            let v = find(f, key)?.clone();
            f.push((key.to_owned(), v));
            mutation(
                CLASS,
                format!("flight[0].{key} given twice"),
                refused(&[key]),
            )
        }
    }
}

fn mutate(rng: &mut Rng, w: &mut Work) -> Option<Mutation> {
    if w.fit.bytes.is_some() {
        // The fit file is bytes now: only the history or the arguments.
        return if rng.chance(50) {
            mutate_history(rng, w)
        } else {
            None
        };
    }
    match rng.below(22) {
        0..=3 => mutate_free(rng, w),
        4..=7 => mutate_flight(rng, w),
        8..=11 => mutate_set(rng, w),
        12 | 13 => mutate_free_initial(rng, w),
        14..=17 => mutate_history(rng, w),
        18 | 19 => mutate_name(rng, w),
        _ => mutate_file(rng, w),
    }
}

// ---------------------------------------------------------------------------
// Running a mutant.

struct Mutant {
    index: usize,
    seed: u64,
    description: Vec<String>,
    classes: Vec<&'static str>,
    expect: Option<Expect>,
    fit: Vec<u8>,
    history: Vec<u8>,
    fit_arg: &'static str,
    out_arg: &'static str,
    fifo: bool,
    /// `--max-iterations` of the JSON run.
    iterations: Option<&'static str>,
    /// Also the table run.
    table: bool,
}

fn make_mutant(index: usize, base_seed: u64, fit: &Fit, hist: &Hist) -> Mutant {
    let seed = base_seed.wrapping_add((index as u64).wrapping_mul(0x2545_F491_4F6C_DD1D));
    let mut rng = Rng(compare::sweep::points::SplitMix64(seed));
    let mut w = Work {
        fit: fit.clone(),
        hist: hist.clone(),
        seed_rows: hist.numbers(),
        fit_arg: FIT_NAME,
        out_arg: OUT,
        fifo: false,
        heavy: false,
        iterations: None,
    };
    let count = match rng.below(10) {
        0..=5 => 1,
        6..=8 => 2,
        _ => 3,
    };
    let mut done: Vec<Mutation> = Vec::new();
    let mut tries = 0;
    while done.len() < count && tries < 30 {
        tries += 1;
        done.extend(mutate(&mut rng, &mut w));
    }
    let expect = match done.as_slice() {
        [one] => one.expect.clone(),
        _ => None,
    };
    let iterations = w.iterations.or_else(|| match rng.below(10) {
        0 | 1 => Some("1"),
        2 => Some("0"),
        _ => None,
    });
    let table = !w.heavy && rng.chance(20);
    Mutant {
        index,
        seed,
        description: done.iter().map(|m| m.what.clone()).collect(),
        classes: done.iter().map(|m| m.class).collect(),
        expect,
        fit: w.fit.render(),
        history: w.hist.render(),
        fit_arg: w.fit_arg,
        out_arg: w.out_arg,
        fifo: w.fifo,
        iterations,
        table,
    }
}

/// `bytes` with every `from` replaced by `to`.
fn replace_bytes(bytes: &[u8], from: &[u8], to: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i..].starts_with(from) {
            out.extend_from_slice(to);
            i += from.len();
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    out
}

/// Writes the mutant's directory: returns the files that are its inputs.
fn write_inputs(m: &Mutant, dir: &Path) -> Vec<PathBuf> {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir.join(SUB)).unwrap();
    std::fs::create_dir_all(dir.join("decks")).unwrap();
    // The absolute paths a mutation gave.
    let fit = replace_bytes(&m.fit, b"{DIR}", dir.to_str().unwrap().as_bytes());
    let files: Vec<(PathBuf, Vec<u8>)> = vec![
        (dir.join(FIT_NAME), fit),
        (dir.join(CASE_NAME), std::fs::read(case(CASE)).unwrap()),
        (
            dir.join(DECK_CASE_NAME),
            std::fs::read(case(DECK_CASE)).unwrap(),
        ),
        (dir.join(DECK), std::fs::read(case(DECK)).unwrap()),
        (dir.join(HISTORY_NAME), m.history.clone()),
        (dir.join(OUT_FILE), b"not a directory\n".to_vec()),
    ];
    for (p, b) in &files {
        std::fs::write(p, b).unwrap();
    }
    let mut inputs: Vec<PathBuf> = files.into_iter().map(|(p, _)| p).collect();
    if m.fifo {
        let fifo = dir.join(FIFO);
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|s| s.success());
        if made {
            inputs.push(fifo);
        }
    }
    inputs
}

/// The report's numbers that are always defined but are null: a NaN or an
/// infinity that serde wrote as null.
fn null_values(v: &serde_json::Value) -> Vec<String> {
    let mut found = Vec::new();
    let mut check = |x: Option<&serde_json::Value>, at: String| {
        if x.is_some_and(serde_json::Value::is_null) {
            found.push(format!("{at} is null in the report (a non-finite number)"));
        }
    };
    for key in ["residual_rms_deg", "start_residual_rms_deg"] {
        check(v.get(key), key.to_owned());
    }
    let list = |key: &str| {
        v.get(key)
            .and_then(serde_json::Value::as_array)
            .cloned()
            .unwrap_or_default()
    };
    for (i, c) in list("coefficients").iter().enumerate() {
        for key in ["value", "start"] {
            check(c.get(key), format!("coefficients[{i}].{key}"));
        }
    }
    for (i, f) in list("flights").iter().enumerate() {
        check(
            f.get("residual_rms_deg"),
            format!("flights[{i}].residual_rms_deg"),
        );
        let initial = f.get("initial").and_then(serde_json::Value::as_array);
        for (j, q) in initial.into_iter().flatten().enumerate() {
            for key in ["value", "start"] {
                check(q.get(key), format!("flights[{i}].initial[{j}].{key}"));
            }
        }
    }
    found
}

/// Problems of an error message as text: a part said twice in a row
/// (`X: X`, an error and its own source), a control character (a NUL or an
/// escape of the user's text printed as it is).
fn message_problems(err: &str) -> Vec<String> {
    let mut p = Vec::new();
    for line in err.lines() {
        let parts: Vec<&str> = line.split(": ").collect();
        let repeated = (1..=parts.len() / 2).find_map(|k| {
            (0..=parts.len() - 2 * k).find_map(|i| {
                let (a, b) = (&parts[i..i + k], &parts[i + k..i + 2 * k]);
                (a == b && a.join(": ").len() >= 12).then(|| a.join(": "))
            })
        });
        if let Some(r) = repeated {
            let r: String = r.chars().take(80).collect();
            p.push(format!("the error repeats itself: `{r}` twice"));
            break;
        }
    }
    if let Some(c) = err
        .chars()
        .find(|c| c.is_control() && !matches!(c, '\n' | '\t'))
    {
        p.push(format!("the error holds the control character {c:?}"));
    }
    p
}

/// The problems of identify's report and files after a run.
fn report_problems(o: &Outcome, json: bool, out: &Path, wrote: bool) -> Vec<String> {
    let mut p = Vec::new();
    let stdout = o.stdout_text();
    let code = o.code();
    if json && !o.timed_out {
        p.extend(
            json_lines_problems(&stdout)
                .into_iter()
                .take(3)
                .map(|s| format!("stdout: {s}")),
        );
        if code == Some(0) && stdout.trim().is_empty() {
            p.push("exit 0 but --json printed nothing".into());
        }
        if !stdout.trim().is_empty() {
            match serde_json::from_str::<serde_json::Value>(stdout.trim()) {
                Ok(v) => {
                    p.extend(null_values(&v).into_iter().take(3));
                    let converged = v.get("converged").and_then(serde_json::Value::as_bool);
                    if code == Some(0) && converged != Some(true) {
                        p.push(format!("exit 0 but converged is {converged:?}"));
                    }
                    if code == Some(1) && converged != Some(false) {
                        p.push(format!(
                            "exit 1 with a report whose converged is {converged:?}"
                        ));
                    }
                }
                Err(_) if stdout.lines().filter(|l| !l.trim().is_empty()).count() > 1 => {
                    p.push("--json printed more than one line".into());
                }
                Err(_) => {}
            }
        }
    }
    if wrote && code == Some(0) {
        for name in ["identify.json", "identify.csv"] {
            if !out.join(name).is_file() {
                p.push(format!("exit 0 but no {name} under --out"));
            }
        }
        if let Ok(csv) = std::fs::read_to_string(out.join("identify.csv"))
            && csv.lines().next() != Some(CSV_HEADER)
        {
            p.push(format!(
                "identify.csv's header is {:?}",
                csv.lines().next().unwrap_or("")
            ));
        }
    }
    if wrote {
        p.extend(output_problems(out));
    }
    p
}

/// `text` with its control characters but newlines escaped (a NUL of a
/// path quoted back would make the report binary).
fn visible(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() && c != '\n' {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// Runs one mutant through its commands; returns its failures, and how
/// each run ended (the status and stderr's first line).
fn run_mutant(m: &Mutant, root: &Path, timeout: Duration) -> (Vec<Failure>, Vec<String>) {
    let dir = root.join(format!("m{:05}", m.index));
    let inputs = write_inputs(m, &dir);
    let fit = dir.join(m.fit_arg);
    let f = fit.to_str().unwrap().to_owned();
    let out = dir.join(m.out_arg);
    let o = out.to_str().unwrap().to_owned();
    let mut json_run: Vec<String> = ["identify", &f, "--json", "--out", &o]
        .map(String::from)
        .to_vec();
    if let Some(n) = m.iterations {
        json_run.extend(["--max-iterations".into(), n.into()]);
    }
    let mut commands = vec![json_run];
    if m.table {
        commands.push(
            ["identify", &f, "--max-iterations", "1"]
                .map(String::from)
                .to_vec(),
        );
    }
    let mut failures = Vec::new();
    let mut ended = Vec::new();
    for args in commands {
        let _ = std::fs::remove_dir_all(dir.join(OUT));
        let outcome = run_limited_in(&args, timeout, Some(MEM), Some(&dir));
        let mut problems = process_problems(&outcome);
        problems.extend(printed_problems(&outcome));
        let err = outcome.stderr_text();
        problems.extend(message_problems(&err));
        let json = args.iter().any(|a| a == "--json");
        let wrote = args.iter().any(|a| a == "--out") && m.out_arg == OUT;
        if outcome.code() == Some(1) {
            if err.trim().is_empty() {
                problems.push("exit code 1 with nothing on stderr".into());
            } else if !(err.contains(&f) || m.out_arg == OUT_FILE && err.contains(&o)) {
                problems.push(format!("the error does not name the fit file {f}"));
            }
        }
        if let Some(e) = &m.expect
            && (!e.with_out || args.iter().any(|a| a == "--out"))
            && !outcome.timed_out
            && outcome.signal().is_none()
        {
            let reported = !outcome.stdout_text().trim().is_empty();
            let want = if e.names.is_empty() {
                String::new()
            } else {
                format!(" naming one of {:?}", e.names)
            };
            if outcome.code() == Some(0) || reported {
                problems.push(format!("accepted: want it refused{want}"));
            } else if outcome.code() == Some(1)
                && !e.names.is_empty()
                && !e.names.iter().any(|n| err.contains(n.as_str()))
            {
                problems.push(format!(
                    "the refusal misses the field: want one of {:?}",
                    e.names
                ));
            }
        }
        problems.extend(report_problems(&outcome, json, &out, wrote));
        // Nothing may appear outside the output directory.
        let stray: Vec<String> = files_under(&dir)
            .into_iter()
            .filter(|p| !inputs.contains(p) && !p.starts_with(dir.join(OUT)))
            .map(|p| p.strip_prefix(&dir).unwrap().display().to_string())
            .collect();
        if !stray.is_empty() {
            problems.push(format!("wrote outside --out: {stray:?}"));
        }
        let hung = outcome.timed_out;
        ended.push(format!(
            "{} after {:.2} s: {}",
            outcome.describe(),
            outcome.elapsed.as_secs_f64(),
            visible(&outcome.stderr_head(1))
        ));
        if !problems.is_empty() {
            failures.push(Failure {
                index: m.index,
                seed: m.seed,
                source: m.classes.join(" + "),
                description: m.description.join("; "),
                command: format!("tricyclic-compare {}", args.join(" ")),
                status: outcome.describe(),
                problems,
                stderr_head: visible(&outcome.stderr_head(3)),
                saved: PathBuf::new(),
                elapsed: outcome.elapsed,
            });
        }
        if hung {
            break;
        }
    }
    if failures.is_empty() {
        let _ = std::fs::remove_dir_all(&dir);
    }
    (failures, ended)
}

/// The failure class of a run: its first problem's kind (common_fuzz's),
/// or one of identify's own.
fn class_of(f: &Failure) -> String {
    let first = f.problems[0].as_str();
    let kind = if first.starts_with("accepted") {
        "a broken input accepted".to_owned()
    } else if first.starts_with("the refusal misses") {
        "the refusal does not name the field".to_owned()
    } else if first.starts_with("the error repeats itself") {
        "the error repeats itself (an error and its source)".to_owned()
    } else if first.starts_with("the error holds the control") {
        "the error holds a control character".to_owned()
    } else if first.contains("is null in the report") {
        "a number of the report is null (non-finite)".to_owned()
    } else if first.contains("converged is") {
        "the exit code and the report's converged disagree".to_owned()
    } else {
        problem_kind(first, &f.stderr_head)
    };
    let table = if f.command.contains("--json") {
        ""
    } else {
        " (table)"
    };
    format!("identify{table}: {kind}")
}

fn env<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::var(name).ok().and_then(|s| s.parse().ok())
}

#[test]
fn mutated_fit_files_flights_and_histories_never_crash_hang_or_print_non_finite_numbers() {
    let n = mutants("IDENTIFY_FUZZ_CASES", 60, 300);
    let base_seed = seed_from_env("IDENTIFY_FUZZ_SEED", 0x1D3A71F);
    let timeout = Duration::from_secs_f64(env("IDENTIFY_FUZZ_TIMEOUT_S").unwrap_or(20.0));
    let threads: usize = env("IDENTIFY_FUZZ_THREADS").unwrap_or(2).max(1);
    let only = only_from_env("IDENTIFY_FUZZ_ONLY");
    let verbose = std::env::var("IDENTIFY_FUZZ_VERBOSE").is_ok_and(|v| v == "1");

    let fit = Fit::bundled();
    let hist = Hist::bundled();
    let root = scratch("identify-fuzz");
    let saved_dir = root.join("failures");

    let start = Instant::now();
    let next = AtomicUsize::new(0);
    let runs = AtomicUsize::new(0);
    // Per mutation class: mutants tried, and failing.
    let tried: Mutex<BTreeMap<&'static str, (usize, usize)>> = Mutex::new(BTreeMap::new());
    let failures: Mutex<Vec<Failure>> = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    if k >= n {
                        break;
                    }
                    if only.as_ref().is_some_and(|o| !o.contains(&k)) {
                        continue;
                    }
                    let m = make_mutant(k, base_seed, &fit, &hist);
                    runs.fetch_add(1 + usize::from(m.table), Ordering::SeqCst);
                    let (mut fs, ended) = run_mutant(&m, &root, timeout);
                    if verbose {
                        eprintln!(
                            "mutant {k} ({}): {}{}\n  {}",
                            if fs.is_empty() { "ok" } else { "FAILS" },
                            m.description.join("; "),
                            m.expect
                                .as_ref()
                                .map(|e| format!(" [refused, naming one of {:?}]", e.names))
                                .unwrap_or_default(),
                            ended.join("\n  ")
                        );
                    }
                    {
                        let mut t = tried.lock().unwrap();
                        let mut classes = m.classes.clone();
                        classes.sort();
                        classes.dedup();
                        for c in classes {
                            let e = t.entry(c).or_insert((0, 0));
                            e.0 += 1;
                            e.1 += usize::from(!fs.is_empty());
                        }
                    }
                    if fs.is_empty() {
                        continue;
                    }
                    // The mutant's directory stays, moved beside the others.
                    std::fs::create_dir_all(&saved_dir).unwrap();
                    let saved = saved_dir.join(format!("{:05}-{:016x}", m.index, m.seed));
                    let _ = std::fs::remove_dir_all(&saved);
                    let _ = std::fs::rename(root.join(format!("m{:05}", m.index)), &saved);
                    for f in fs.iter_mut() {
                        f.saved = saved.clone();
                    }
                    failures.lock().unwrap().extend(fs);
                }
            });
        }
    });
    let elapsed = start.elapsed();
    let mut failures = failures.into_inner().unwrap();
    failures.sort_by_key(|f| f.index);
    let classes = failure_classes(&failures, class_of);
    let mut counts = format!(
        "identify_fuzz: {n} mutants (seed {base_seed:#x}), {} runs in {:.1} s, {} failing runs\n  mutation class: mutants tried, failing\n",
        runs.load(Ordering::SeqCst),
        elapsed.as_secs_f64(),
        failures.len(),
    );
    for (c, (t, f)) in tried.into_inner().unwrap() {
        counts += &format!("    {c:28} {t:4} {f:4}\n");
    }
    if !classes.is_empty() {
        counts += "  failure class: failing runs\n";
        for (c, (count, _)) in &classes {
            counts += &format!("    {count:4} x {c}\n");
        }
    }
    eprint!("{counts}");
    if failures.is_empty() {
        let _ = std::fs::remove_dir_all(&root);
        return;
    }
    let msg = failure_report(
        &failures,
        &classes,
        "IDENTIFY_FUZZ_CASES",
        n,
        base_seed,
        &saved_dir,
    );
    panic!("{msg}");
}
