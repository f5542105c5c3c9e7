//! A seeded mutation fuzzer of the command line, over the bundled case files
//! (`cases/*.toml`) and sweep files (`sweeps/*.toml`).
//!
//! Each mutant is a bundled file with one to three mutations of its text:
//! a numeric field set to an extreme value (0, -0, 1e-300, 1e308, 5e-324,
//! huge integers, nan, inf) or to just past one of its rules (ix just above
//! 2 i, delta_deg 89.999, alpha_deg 89.9, dt_s just above t_end_s, ...), a
//! value of another type, a key deleted, an unknown key, a table twice, the
//! file truncated, random bytes or unicode inserted, an enum string swapped
//! for a wrong one, a grid of 1e-9 s steps or a 1e9 s window, the 6-DOF's
//! tolerances and step limits at their extremes, Rk4 with millions of steps
//! per output, names up to and past the 255-byte limit of a file name; for
//! sweeps also extreme range counts, `[sampling] num =
//! 18446744073709551615`, ranges of the wrong length or type, a
//! `[sampling]` table no axis uses, a key given twice, duplicate axes, bad
//! paths and bases, and names such as `../../x`.
//!
//! Every mutant runs through `theory CASE --json`, `sixdof CASE --json`,
//! `run CASE --out DIR` and `check CASE` (a sweep through `sweep SWEEP --out
//! DIR --threads 2`), each under a wall-clock timeout and `prlimit
//! --as=3000000000` (when prlimit exists). Whatever the input, every run must:
//!
//! - finish before the timeout and not be killed by a signal;
//! - not panic (exit code 101, or "panicked" on stderr);
//! - exit with 0 or 1, and on 1 say why on stderr, naming the file (or
//!   its output directory); for `check`, a FAIL verdict on stdout is a
//!   reason too;
//! - write no non-finite number: no `NaN`, `inf`, `-inf` or `Infinity` in a
//!   CSV cell (an empty cell instead) or in JSON (`null` instead), in the
//!   files under the output directory and in `--json` output;
//! - print no run of more than 40 digits (extreme values in exponent form),
//!   and no non-finite number in words (`NaN`, `inf`) in a message, on
//!   stdout, stderr or in a JSON string, outside the quotes and backticks
//!   that give the user's own text back;
//! - write nothing outside its output directory.
//!
//! The mutants are fixed by their seeds (`FUZZ_SEED`, default 0x7121C1C,
//! and the mutant's index); `FUZZ_CASES` sets how many (default 300, about
//! 10 s on 2 cores; with `FUZZ_FULL=1`, as `.ci/run` sets, 1500, about 50 s;
//! a hang adds up to `FUZZ_TIMEOUT_S`,
//! default 20, so the run stays bounded whatever it finds; 3000 mutants of
//! each of the seeds 0x3039 and 0x3e7 ran clean too). `FUZZ_ONLY=6,62`
//! runs only those mutants.
//! Two mutants run at a time. All failing mutants are reported together,
//! with their failure classes, and each is written to
//! `target/fuzz-failures/` for reproduction (run it by hand, or with
//! `FUZZ_ONLY`).
//!
//! (Over 500 lines, on purpose: the mutations, the runner and the output
//! checks of one fuzzer are kept together, so that a failure report and the
//! mutation that caused it read side by side.)

use crate::common_fuzz::{
    CASE_FIELDS, ENUM_SWAPS, EXTREME_INTS, EXTREME_NUMBERS, Failure, INSERTS, Kind, NAMES, Outcome,
    Rng, WRONG_TYPES, failure_classes, failure_report, json_lines_problems, only_from_env,
    output_problems, printed_problems, problem_kind, process_problems, repo, run_limited_in,
    seed_from_env,
};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

// ---------------------------------------------------------------------------
// The generator.

// `Rng`, the sweeps' own generator, is common_fuzz's.

// ---------------------------------------------------------------------------
// A TOML file as lines, edited by table and key.

#[derive(Clone)]
struct Doc {
    lines: Vec<String>,
}

/// The table a header line opens (`[a.b]` or `[[a]]`), if it is one.
fn header_of(line: &str) -> Option<String> {
    let t = line.split('#').next().unwrap_or("").trim();
    if t.starts_with("[[") && t.ends_with("]]") {
        Some(t[2..t.len() - 2].trim().to_owned())
    } else if t.starts_with('[') && t.ends_with(']') {
        Some(t[1..t.len() - 1].trim().to_owned())
    } else {
        None
    }
}

/// The key of a `key = value` line, if it is one.
fn key_of(line: &str) -> Option<String> {
    let t = line.trim();
    if t.starts_with('#') || t.starts_with('[') {
        return None;
    }
    let (k, _) = t.split_once('=')?;
    let k = k.trim();
    (!k.is_empty()
        && k.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-'))
    .then(|| k.to_owned())
}

impl Doc {
    fn parse(text: &str) -> Self {
        Doc {
            lines: text.lines().map(str::to_owned).collect(),
        }
    }

    fn text(&self) -> String {
        let mut s = self.lines.join("\n");
        s.push('\n');
        s
    }

    /// (table, key, line index) of every key line; "" is the top level.
    fn keys(&self) -> Vec<(String, String, usize)> {
        let mut table = String::new();
        let mut out = Vec::new();
        for (i, l) in self.lines.iter().enumerate() {
            if let Some(h) = header_of(l) {
                table = h;
            } else if let Some(k) = key_of(l) {
                out.push((table.clone(), k, i));
            }
        }
        out
    }

    /// Line indices of the headers of `table`.
    fn headers(&self, table: &str) -> Vec<usize> {
        self.lines
            .iter()
            .enumerate()
            .filter(|(_, l)| header_of(l).as_deref() == Some(table))
            .map(|(i, _)| i)
            .collect()
    }

    /// The value text of `table.key` (without its comment), if present.
    fn get(&self, table: &str, key: &str) -> Option<String> {
        self.keys()
            .into_iter()
            .find(|(t, k, _)| t == table && k == key)
            .map(|(_, _, i)| {
                let v = self.lines[i].split_once('=').unwrap().1;
                v.split('#').next().unwrap_or("").trim().to_owned()
            })
    }

    fn get_f64(&self, table: &str, key: &str) -> Option<f64> {
        self.get(table, key)?.parse().ok()
    }

    /// Sets `table.key = value`, adding the key (and the table) if absent.
    fn set(&mut self, table: &str, key: &str, value: &str) {
        let line = format!("{key} = {value}");
        if let Some((_, _, i)) = self
            .keys()
            .into_iter()
            .find(|(t, k, _)| t == table && k == key)
        {
            self.lines[i] = line;
        } else if table.is_empty() {
            self.lines.insert(0, line);
        } else if let Some(&h) = self.headers(table).first() {
            self.lines.insert(h + 1, line);
        } else {
            self.lines.push(format!("[{table}]"));
            self.lines.push(line);
        }
    }

    fn delete_line(&mut self, i: usize) {
        self.lines.remove(i);
    }

    /// The lines of the table opened at header line `h`, header included.
    fn block(&self, h: usize) -> Vec<String> {
        let mut end = h + 1;
        while end < self.lines.len() && header_of(&self.lines[end]).is_none() {
            end += 1;
        }
        self.lines[h..end].to_vec()
    }

    /// Indices of every header line.
    fn all_headers(&self) -> Vec<usize> {
        (0..self.lines.len())
            .filter(|&i| header_of(&self.lines[i]).is_some())
            .collect()
    }
}

// ---------------------------------------------------------------------------
// What can be mutated.

// The fields of a case file and the extreme values, wrong types and names
// they are set to are common_fuzz's (`CASE_FIELDS`, `EXTREME_NUMBERS`, ...).

/// The numeric value just above `x` (for x > 0: the next float).
fn just_above(x: f64) -> f64 {
    if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        x + 1e-12
    }
}

/// A TOML float literal for `x` (exponent form keeps it short).
fn lit(x: f64) -> String {
    format!("{x:e}")
}

/// Values just past (or at) one of the case rules, given the file's values.
fn rule_edges(doc: &Doc) -> Vec<(&'static str, &'static str, String)> {
    let i = doc.get_f64("vehicle", "i").unwrap_or(101.0);
    let t_end = doc.get_f64("run", "t_end_s").unwrap_or(1.1);
    vec![
        ("vehicle", "ix", lit(just_above(2.0 * i))),
        ("vehicle", "ix", lit(2.0 * i)),
        ("vehicle", "ix", lit(2.0 * i * 1.000001)),
        ("vehicle", "ixz", lit(i * 0.999999)),
        ("vehicle", "ixy", lit(i)),
        ("vehicle", "iyy", lit(i * 1e-12)),
        ("vehicle", "ix", "1e-110".into()),
        ("aero", "delta_deg", "89.999".into()),
        ("aero", "delta_deg", "90.0".into()),
        ("aero", "delta_deg", "-89.999".into()),
        ("initial", "alpha_deg", "89.9".into()),
        ("initial", "alpha_deg", "90.0".into()),
        ("initial", "alpha_deg", lit(just_above(90.0))),
        ("initial", "beta_deg", "89.9".into()),
        ("initial", "beta_deg", "-90.0".into()),
        ("initial", "alpha_dot_deg_s", "1e9".into()),
        ("run", "dt_s", lit(just_above(t_end))),
        ("run", "dt_s", lit(t_end)),
        ("run", "dt_s", "1e-9".into()),
        ("run", "dt_s", "5e-324".into()),
        ("run", "t_end_s", "1e9".into()),
        ("run", "t_end_s", "1e300".into()),
        ("sixdof", "rtol", "1e-14".into()),
        ("sixdof", "rtol", "9.999999e-15".into()),
        ("sixdof", "rtol", "0.1".into()),
        ("sixdof", "rtol", "0.10000001".into()),
        ("sixdof", "atol", "1.0".into()),
        ("sixdof", "atol", "1.0000001".into()),
        ("sixdof", "atol", "5e-324".into()),
        ("sixdof", "max_steps", "0".into()),
        ("sixdof", "max_steps", "1".into()),
        ("sixdof", "max_steps", "9223372036854775807".into()),
        ("sixdof", "rk4_steps_per_output", "0".into()),
        ("sixdof", "rk4_steps_per_output", "1".into()),
        (
            "sixdof",
            "rk4_steps_per_output",
            "9223372036854775807".into(),
        ),
        ("flight", "speed", "1e-300".into()),
        ("flight", "dynamic_pressure", "1e12".into()),
        ("flight", "spin_rad_s", "1e9".into()),
        ("aero", "cm_alpha", "-1e9".into()),
        ("aero", "cm_alpha", "1e9".into()),
        ("aero", "cm_pbeta", "1e308".into()),
        ("flight", "altitude", "1e9".into()),
        ("flight", "altitude", "-1e6".into()),
        ("check", "max_rel", "0.0".into()),
        ("check", "max_abs_deg", "-1.0".into()),
    ]
}

/// Mutations that any TOML text can take: returns the description.
fn mutate_text(rng: &mut Rng, doc: &mut Doc, bytes: &mut Option<Vec<u8>>) -> Option<String> {
    match rng.below(6) {
        0 => {
            let keys = doc.keys();
            if keys.is_empty() {
                return None;
            }
            let (t, k, i) = rng.pick(&keys).clone();
            doc.delete_line(i);
            Some(format!("delete {}", dotted(&t, &k)))
        }
        1 => {
            let tables: Vec<String> = std::iter::once(String::new())
                .chain(
                    doc.all_headers()
                        .iter()
                        .filter_map(|&h| header_of(&doc.lines[h])),
                )
                .collect();
            let t = rng.pick(&tables).clone();
            let v = *rng.pick(&["1.0", "\"x\"", "true"]);
            doc.set(&t, "bogus_key", v);
            Some(format!("add unknown {} = {v}", dotted(&t, "bogus_key")))
        }
        2 => {
            let hs = doc.all_headers();
            if hs.is_empty() {
                return None;
            }
            let h = *rng.pick(&hs);
            let block = doc.block(h);
            let name = doc.lines[h].clone();
            doc.lines.extend(block);
            Some(format!("duplicate table {}", name.trim()))
        }
        3 => {
            let hs = doc.all_headers();
            if hs.is_empty() {
                return None;
            }
            let h = *rng.pick(&hs);
            let name = doc.lines[h].clone();
            doc.delete_line(h);
            Some(format!("delete header {}", name.trim()))
        }
        4 => {
            let mut b = bytes.take().unwrap_or_else(|| doc.text().into_bytes());
            let at = rng.below(b.len().max(1));
            b.truncate(at);
            *bytes = Some(b);
            Some(format!("truncate at byte {at}"))
        }
        _ => {
            let mut b = bytes.take().unwrap_or_else(|| doc.text().into_bytes());
            let at = rng.below(b.len() + 1);
            let (ins, what): (Vec<u8>, String) = if rng.chance(50) {
                let n = 1 + rng.below(8);
                let v: Vec<u8> = (0..n).map(|_| rng.below(256) as u8).collect();
                let d = format!("random bytes {v:02x?}");
                (v, d)
            } else {
                let s = *rng.pick(INSERTS);
                (s.as_bytes().to_vec(), format!("{s:?}"))
            };
            b.splice(at..at, ins);
            *bytes = Some(b);
            Some(format!("insert {what} at byte {at}"))
        }
    }
}

fn dotted(table: &str, key: &str) -> String {
    if table.is_empty() {
        key.to_owned()
    } else {
        format!("{table}.{key}")
    }
}

/// One mutation of a case file.
fn mutate_case(rng: &mut Rng, doc: &mut Doc, bytes: &mut Option<Vec<u8>>) -> Option<String> {
    if bytes.is_some() {
        // The text is already bytes (truncated or with bytes inserted):
        // only more of the same.
        return mutate_text(rng, doc, bytes);
    }
    let set = |doc: &mut Doc, t: &str, k: &str, v: &str| {
        doc.set(t, k, v);
        Some(format!("{} = {v}", dotted(t, k)))
    };
    match rng.below(10) {
        0 | 1 => {
            let numeric: Vec<_> = CASE_FIELDS
                .iter()
                .filter(|f| matches!(f.2, Kind::Num | Kind::Int))
                .collect();
            let (t, k, kind) = **rng.pick(&numeric);
            let v = if kind == Kind::Int {
                *rng.pick(EXTREME_INTS)
            } else {
                *rng.pick(EXTREME_NUMBERS)
            };
            set(doc, t, k, v)
        }
        2 | 3 => {
            let edges = rule_edges(doc);
            if edges.is_empty() {
                return None;
            }
            let (t, k, v) = rng.pick(&edges).clone();
            set(doc, t, k, &v)
        }
        4 => {
            let (t, k, _) = *rng.pick(CASE_FIELDS);
            let v = *rng.pick(WRONG_TYPES);
            set(doc, t, k, v)
        }
        5 => {
            let (t, k, vs) = *rng.pick(ENUM_SWAPS);
            let v = *rng.pick(vs);
            set(doc, t, k, v)
        }
        6 => {
            let steps = *rng.pick(&["100000", "1000000", "100000000", "4294967295"]);
            doc.set("sixdof", "method", "\"rk4\"");
            doc.set("sixdof", "rk4_steps_per_output", steps);
            Some(format!(
                "sixdof.method = \"rk4\", sixdof.rk4_steps_per_output = {steps}"
            ))
        }
        7 => {
            if rng.chance(40) {
                // Names at and past the 255-byte limit of a file name, with
                // room or none for the tool's temporary names.
                let n = *rng.pick(&[200, 245, 255, 256, 4000]);
                let v = format!("\"{}\"", "n".repeat(n));
                doc.set("", "name", &v);
                return Some(format!("name = {n} characters"));
            }
            let v = *rng.pick(NAMES);
            set(doc, "", "name", v)
        }
        _ => mutate_text(rng, doc, bytes),
    }
}

/// The bundled sweep at `path` as a Doc whose base is absolute and whose
/// axes are cut to at most 3 values each (so that a mutant stays quick).
fn prepared_sweep(path: &Path) -> Doc {
    let mut doc = Doc::parse(&std::fs::read_to_string(path).unwrap());
    let dir = path.parent().unwrap();
    for line in doc.lines.iter_mut() {
        let Some(k) = key_of(line) else { continue };
        let v = line
            .split_once('=')
            .unwrap()
            .1
            .split('#')
            .next()
            .unwrap()
            .trim()
            .to_owned();
        match k.as_str() {
            "base" => {
                let rel = v.trim_matches('"');
                let abs = dir.join(rel).canonicalize().unwrap();
                *line = format!("base = {:?}", abs.display().to_string());
            }
            "linspace" | "logspace" => {
                let inner: Vec<&str> = v
                    .trim_matches(['[', ']'])
                    .split(',')
                    .map(str::trim)
                    .collect();
                let n: usize = inner[2].parse().unwrap();
                *line = format!("{k} = [{}, {}, {}]", inner[0], inner[1], n.min(3));
            }
            "values" => {
                let inner: Vec<&str> = v
                    .trim_matches(['[', ']'])
                    .split(',')
                    .map(str::trim)
                    .collect();
                *line = format!("values = [{}]", inner[..inner.len().min(2)].join(", "));
            }
            _ => {}
        }
    }
    doc
}

const SWEEP_PATHS: &[&str] = &[
    "initial.nope",
    "nope",
    "",
    "initial",
    "initial.alpha_deg.x",
    "name",
    "run",
    "vehicle",
    "check.max_rel",
    "sixdof.method",
    "units",
    "..",
    "aero.",
    ".aero",
    "initial..alpha_deg",
];

const SWEEP_COUNTS: &[&str] = &[
    "0",
    "1",
    "2",
    "1000000000000000000",
    "18446744073709551615",
    "18446744073709551616",
    "-1",
    "2.5",
    "1e18",
];

/// One mutation of a sweep file.
fn mutate_sweep(rng: &mut Rng, doc: &mut Doc, bytes: &mut Option<Vec<u8>>) -> Option<String> {
    if bytes.is_some() {
        return mutate_text(rng, doc, bytes);
    }
    let axes = doc.headers("axes");
    if axes.is_empty() {
        // An earlier mutation removed every axis: mutate the text instead.
        return mutate_text(rng, doc, bytes);
    }
    let axis = *rng.pick(&axes);
    // The key lines of that axis.
    let axis_key = |doc: &Doc, key: &str| {
        let mut i = axis + 1;
        while i < doc.lines.len() && header_of(&doc.lines[i]).is_none() {
            if key_of(&doc.lines[i]).as_deref() == Some(key) {
                return Some(i);
            }
            i += 1;
        }
        None
    };
    let set_axis = |doc: &mut Doc, key: &str, v: &str| {
        match axis_key(doc, key) {
            Some(i) => doc.lines[i] = format!("{key} = {v}"),
            None => doc.lines.insert(axis + 1, format!("{key} = {v}")),
        }
        format!(
            "axes[{}].{key} = {v}",
            axes.iter().position(|&a| a == axis).unwrap()
        )
    };
    let range_kind = |doc: &Doc| {
        ["linspace", "logspace"]
            .into_iter()
            .find(|k| axis_key(doc, k).is_some())
    };
    match rng.below(17) {
        0 | 1 => {
            let n = *rng.pick(SWEEP_COUNTS);
            let kind = range_kind(doc).unwrap_or("linspace");
            if let Some(i) = axis_key(doc, "values") {
                doc.delete_line(i);
            }
            let (a, b) = ("1.0", "2.0");
            Some(set_axis(doc, kind, &format!("[{a}, {b}, {n}]")))
        }
        2 => {
            let num = *rng.pick(&[
                "0",
                "1",
                "3",
                "1000000000000000000",
                "18446744073709551615",
                "-1",
            ]);
            let kind = *rng.pick(&["random", "latin"]);
            let seed = rng.below(1000);
            doc.lines.push("[[axes]]".into());
            doc.lines.push("path = \"initial.beta_deg\"".into());
            doc.lines.push(format!("{kind} = [0.0, 1.0]"));
            doc.lines.push("[sampling]".into());
            doc.lines.push(format!("num = {num}"));
            doc.lines.push(format!("seed = {seed}"));
            Some(format!(
                "add axis initial.beta_deg {kind} = [0.0, 1.0] with [sampling] num = {num}, seed = {seed}"
            ))
        }
        3 => {
            let kind = *rng.pick(&["random", "latin"]);
            let bounds = *rng.pick(&[
                "[1.0, 0.0]",
                "[nan, 1.0]",
                "[-1e308, 1e308]",
                "[1e308, 1e308]",
                "[-inf, inf]",
                "[0.0]",
            ]);
            let path = *rng.pick(&["initial.alpha_deg", "aero.cm_alpha", "run.dt_s"]);
            doc.lines.push("[[axes]]".into());
            doc.lines.push(format!("path = \"{path}\""));
            doc.lines.push(format!("{kind} = {bounds}"));
            doc.lines.push("[sampling]".into());
            doc.lines.push("num = 2".into());
            doc.lines.push("seed = 7".into());
            Some(format!(
                "add axis {path} {kind} = {bounds}, [sampling] num = 2"
            ))
        }
        4 => {
            let block = doc.block(axis);
            doc.lines.extend(block);
            Some("duplicate an axis".into())
        }
        5 => {
            let p = *rng.pick(SWEEP_PATHS);
            Some(set_axis(doc, "path", &format!("{p:?}")))
        }
        6 => {
            let sweep_dir = repo().join("sweeps").canonicalize().unwrap();
            let b = rng
                .pick(&[
                    "\"/nonexistent/x.toml\"".to_owned(),
                    format!("{:?}", sweep_dir.display().to_string()),
                    format!(
                        "{:?}",
                        sweep_dir.join("small_angle.toml").display().to_string()
                    ),
                    "\"\"".to_owned(),
                    "\"../../../../../../../../etc/hostname\"".to_owned(),
                    "1.0".to_owned(),
                ])
                .clone();
            doc.set("", "base", &b);
            Some(format!("base = {b}"))
        }
        7 => {
            let n = *rng.pick(NAMES);
            doc.set("", "name", n);
            Some(format!("name = {n}"))
        }
        8 => {
            if let Some(i) = range_kind(doc).and_then(|k| axis_key(doc, k)) {
                doc.delete_line(i);
            }
            let v = *rng.pick(&[
                "[]",
                "[\"x\"]",
                "[1e308, -1e308, 5e-324]",
                "[nan, inf]",
                "[true]",
                "[[1.0]]",
                "[1.0, \"x\"]",
                "[{ a = 1 }]",
            ]);
            Some(set_axis(doc, "values", v))
        }
        9 => {
            // Two kinds on one axis.
            let extra = if axis_key(doc, "values").is_some() {
                ("linspace", "[1.0, 2.0, 2]")
            } else {
                ("values", "[1.0]")
            };
            Some(set_axis(doc, extra.0, extra.1))
        }
        10 => {
            let m = *rng.pick(&["\"bogus\"", "\"vaughn-full\"", "\"epicyclic\"", "1"]);
            doc.set("", "method", m);
            Some(format!("method = {m}"))
        }
        11 => {
            let kind = *rng.pick(&["logspace", "linspace"]);
            let v = *rng.pick(&[
                "[0.0, 1.0, 3]",
                "[-1.0, 1.0, 3]",
                "[1e-300, 1e300, 3]",
                "[1e300, 1e308, 3]",
                "[-1e308, 1e308, 3]",
                "[nan, 1.0, 2]",
                "[1.0, inf, 2]",
                // Ranges of the wrong shape or type.
                "[1.0, 2.0, 3, 4]",
                "[1.0, 2.0]",
                "[1.0, 2.0, 3.5]",
                "[\"a\", 2.0, 3]",
                "[1.0, 2.0, -3]",
            ]);
            for k in ["linspace", "logspace", "values"] {
                if let Some(i) = axis_key(doc, k) {
                    doc.delete_line(i);
                }
            }
            Some(set_axis(doc, kind, v))
        }
        12 => {
            // A case field over an extreme value, through the sweep.
            let numeric: Vec<_> = CASE_FIELDS
                .iter()
                .filter(|f| f.2 == Kind::Num && !f.0.is_empty())
                .collect();
            let (t, k, _) = **rng.pick(&numeric);
            let v = *rng.pick(&["1e308", "-1e308", "5e-324", "0.0", "1e-9", "1e9", "-1.0"]);
            for key in ["linspace", "logspace", "values"] {
                if let Some(i) = axis_key(doc, key) {
                    doc.delete_line(i);
                }
            }
            set_axis(doc, "path", &format!("\"{t}.{k}\""));
            Some(set_axis(doc, "values", &format!("[{v}]")))
        }
        13 => {
            // A [sampling] table that no axis uses, or one that does with
            // a range of the wrong length.
            if rng.chance(50) {
                doc.lines.push("[sampling]".into());
                doc.lines.push("num = 4".into());
                doc.lines.push("seed = 1".into());
                Some("[sampling] num = 4, seed = 1".to_owned())
            } else {
                let kind = *rng.pick(&["random", "latin"]);
                let v = *rng.pick(&["[1.0]", "[1.0, 2.0, 3.0]", "[1.0, true]"]);
                Some(set_axis(doc, kind, v))
            }
        }
        14 => {
            // A key given twice in an axis table (the error must name the
            // line).
            let line = doc.lines.get(axis + 1)?.clone();
            doc.lines.insert(axis + 1, line.clone());
            Some(format!("axes line `{line}` twice"))
        }
        _ => mutate_text(rng, doc, bytes),
    }
}

// ---------------------------------------------------------------------------
// Running a mutant.

struct Mutant {
    index: usize,
    seed: u64,
    source: PathBuf,
    is_sweep: bool,
    description: Vec<String>,
    bytes: Vec<u8>,
}

fn make_mutant(index: usize, base_seed: u64, cases: &[PathBuf], sweeps: &[PathBuf]) -> Mutant {
    let seed = base_seed.wrapping_add((index as u64).wrapping_mul(0x2545_F491_4F6C_DD1D));
    let mut rng = Rng(compare::sweep::points::SplitMix64(seed));
    let is_sweep = rng.chance(25);
    let source = if is_sweep {
        rng.pick(sweeps).clone()
    } else {
        rng.pick(cases).clone()
    };
    let mut doc = if is_sweep {
        prepared_sweep(&source)
    } else {
        Doc::parse(&std::fs::read_to_string(&source).unwrap())
    };
    let count = match rng.below(10) {
        0..=5 => 1,
        6..=8 => 2,
        _ => 3,
    };
    let mut description = Vec::new();
    let mut bytes = None;
    let mut tries = 0;
    while description.len() < count && tries < 20 {
        tries += 1;
        let d = if is_sweep {
            mutate_sweep(&mut rng, &mut doc, &mut bytes)
        } else {
            mutate_case(&mut rng, &mut doc, &mut bytes)
        };
        description.extend(d);
    }
    Mutant {
        index,
        seed,
        source,
        is_sweep,
        description,
        bytes: bytes.unwrap_or_else(|| doc.text().into_bytes()),
    }
}

// `Failure`, one failing run, is common_fuzz's.

/// Runs one mutant through its commands; returns its failures.
fn run_mutant(m: &Mutant, root: &Path, timeout: Duration) -> Vec<Failure> {
    let dir = root.join(format!("m{:05}", m.index));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(if m.is_sweep {
        "sweep.toml"
    } else {
        "case.toml"
    });
    std::fs::write(&file, &m.bytes).unwrap();
    // Deep, so that a name such as ../../x stays inside `dir`.
    let out = dir.join("a/b/c/out");
    let f = file.to_str().unwrap().to_owned();
    let o = out.to_str().unwrap().to_owned();
    let commands: Vec<Vec<String>> = if m.is_sweep {
        vec![vec![
            "sweep".into(),
            f.clone(),
            "--out".into(),
            o.clone(),
            "--threads".into(),
            "2".into(),
        ]]
    } else {
        vec![
            vec!["theory".into(), f.clone(), "--json".into()],
            vec!["sixdof".into(), f.clone(), "--json".into()],
            vec!["fit".into(), f.clone(), "--json".into()],
            vec!["run".into(), f.clone(), "--out".into(), o.clone()],
            vec!["check".into(), f.clone()],
        ]
    };
    let mut failures = Vec::new();
    for args in commands {
        let outcome: Outcome = run_limited_in(&args, timeout, Some(3_000_000_000), Some(&dir));
        let mut problems = process_problems(&outcome);
        problems.extend(printed_problems(&outcome));
        let err = outcome.stderr_text();
        if outcome.code() == Some(1) {
            let verdict = args[0] == "check" && outcome.stdout_text().contains("cases fail");
            if err.trim().is_empty() && !verdict {
                problems.push("exit code 1 with nothing on stderr".into());
            } else if !err.trim().is_empty()
                && !err.contains(&f)
                && !err.contains(dir.to_str().unwrap())
            {
                problems.push(format!("the error does not name the file {f}"));
            }
        }
        if args.iter().any(|a| a == "--json") && !outcome.timed_out {
            problems.extend(
                json_lines_problems(&outcome.stdout_text())
                    .into_iter()
                    .take(3)
                    .map(|p| format!("stdout: {p}")),
            );
        }
        if args[0] == "run" || args[0] == "sweep" {
            problems.extend(output_problems(&out));
        }
        // Nothing may appear outside the output directory.
        let stray: Vec<String> = crate::common_fuzz::files_under(&dir)
            .into_iter()
            .filter(|p| p != &file && !p.starts_with(&out))
            .map(|p| p.strip_prefix(&dir).unwrap().display().to_string())
            .collect();
        if !stray.is_empty() {
            problems.push(format!("wrote outside --out: {stray:?}"));
        }
        let hung = outcome.timed_out;
        if !problems.is_empty() {
            failures.push(Failure {
                index: m.index,
                seed: m.seed,
                source: m.source.file_name().unwrap().to_string_lossy().into_owned(),
                description: m.description.join("; "),
                command: format!("tricyclic-compare {}", args.join(" ")),
                status: outcome.describe(),
                problems,
                stderr_head: outcome.stderr_head(3),
                saved: PathBuf::new(),
                elapsed: outcome.elapsed,
            });
        }
        if hung {
            // The rest would hang as well (they run the same models).
            break;
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    failures
}

/// The failure class: the command and the kind of its first problem (with
/// the panic location, or the file and column of a non-finite number).
fn class_of(f: &Failure) -> String {
    let cmd = f.command.split_whitespace().nth(1).unwrap_or("").to_owned();
    format!("{cmd}: {}", problem_kind(&f.problems[0], &f.stderr_head))
}

#[test]
fn mutated_case_and_sweep_files_never_crash_hang_or_print_non_finite_numbers() {
    let n = crate::common_fuzz::mutants("FUZZ_CASES", 300, 1500);
    let base_seed = seed_from_env("FUZZ_SEED", 0x7121C1C);
    let timeout = Duration::from_secs_f64(
        std::env::var("FUZZ_TIMEOUT_S")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(20.0),
    );
    // FUZZ_ONLY=3,17 runs only those mutants (to reproduce a report).
    let only = only_from_env("FUZZ_ONLY");
    let list = |dir: &str| {
        let mut v: Vec<PathBuf> = std::fs::read_dir(repo().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        v.sort();
        v
    };
    let cases = list("cases");
    let sweeps = list("sweeps");
    assert!(!cases.is_empty() && !sweeps.is_empty());

    let root = std::env::temp_dir().join(format!("compare-fuzz-{}-fuzz", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    let saved_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .unwrap()
        .join("fuzz-failures");
    let _ = std::fs::remove_dir_all(&saved_dir);

    let start = Instant::now();
    let next = AtomicUsize::new(0);
    let failures: Mutex<Vec<Failure>> = Mutex::new(Vec::new());
    let hangs = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    if k >= n {
                        break;
                    }
                    if only.as_ref().is_some_and(|o| !o.contains(&k)) {
                        continue;
                    }
                    let m = make_mutant(k, base_seed, &cases, &sweeps);
                    let mut fs = run_mutant(&m, &root, timeout);
                    if fs.is_empty() {
                        continue;
                    }
                    if fs.iter().any(|f| f.status.contains("timeout")) {
                        hangs.fetch_add(1, Ordering::SeqCst);
                    }
                    std::fs::create_dir_all(&saved_dir).unwrap();
                    let ext = if m.is_sweep { "sweep.toml" } else { "toml" };
                    let saved = saved_dir.join(format!("{:05}-{:016x}.{ext}", m.index, m.seed));
                    std::fs::write(&saved, &m.bytes).unwrap();
                    for f in fs.iter_mut() {
                        f.saved = saved.clone();
                    }
                    failures.lock().unwrap().extend(fs);
                }
            });
        }
    });
    let _ = std::fs::remove_dir_all(&root);
    let elapsed = start.elapsed();
    let mut failures = failures.into_inner().unwrap();
    failures.sort_by_key(|f| f.index);
    eprintln!(
        "fuzz: {n} mutants (seed {base_seed:#x}) in {:.1} s, {} failing runs, {} mutants hung",
        elapsed.as_secs_f64(),
        failures.len(),
        hangs.load(Ordering::SeqCst)
    );
    if failures.is_empty() {
        return;
    }
    // The classes first, with one reproducer each, then every failure.
    let classes = failure_classes(&failures, class_of);
    let msg = failure_report(&failures, &classes, "FUZZ_CASES", n, base_seed, &saved_dir);
    panic!("{msg}");
}
