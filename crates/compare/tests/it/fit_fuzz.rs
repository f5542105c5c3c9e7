//! A seeded mutation fuzzer of the angle-history CSV that `fit --history`
//! and `run --reference` read (docs/reference/sweep-and-fit-files.md,
//! "History files"; `case::history`).
//!
//! The seed is the 6-DOF history of `cases/vaughn1968_tricyclic_3s.toml`
//! written by `sixdof --csv` (61 rows, 0 to 3 s). Each mutant is the seed
//! with one to three mutations: a time, alpha or beta cell replaced by an
//! extreme or malformed text (empty, nan, inf, 1e308, 5e-324, 1e400, 0x10,
//! `1,5`, abc, a quoted word, hundreds of digits, invalid UTF-8, random
//! bytes, look-alike unicode digits); times made equal, decreasing, scaled
//! by 1e300 or 1e-300 (or to subnormals), shifted by 1e15, jittered off
//! their grid, with one tiny gap; rows deleted down to 0-5, duplicated,
//! truncated or densified; header columns deleted, renamed or duplicated,
//! extra columns; blank lines, `#` comments, a BOM, CRLF line endings,
//! trailing spaces; every angle constant, zero or missing, alpha and beta
//! missing on alternate rows, angles of 1e5 to 1e7 deg, one huge outlier;
//! or the whole file replaced (empty, a BOM, random bytes, one huge line).
//!
//! Every mutant runs through `fit CASE --history M.csv --json` and `run CASE
//! --reference M.csv --out DIR`, and one or two of: `fit` with
//! `--fit-spin`, with `--no-trim --no-repose`, with `--no-repose
//! --fit-spin`, with `--t-start 1 --t-end 0.5`, with the window `--t-start
//! 0.5 --t-end 2`, with the total-angle columns, as a table, with `--out
//! DIR` (as a table or `--json`). CASE is the seed's case, or for a fifth of
//! the mutants another bundled case. Each run has a wall-clock timeout and
//! `prlimit --as=3000000000` (when prlimit exists), as in `fuzz.rs`.
//! Whatever the input, every run must:
//!
//! - finish before the timeout and not be killed by a signal;
//! - not panic (exit code 101, or "panicked" on stderr);
//! - exit with 0 or 1, and on 1 say why on stderr, naming the CSV file or
//!   the case file (an option error such as `--t-start 1 is after --t-end
//!   0.5` may name the option instead);
//! - for a mutant with one mutation that makes one cell or row bad, fail
//!   with `FILE:LINE: column NAME:` (`FILE:LINE:` for a malformed row) at
//!   that cell's line;
//! - write no non-finite number (no `NaN`, `inf`, `Infinity` in a CSV cell,
//!   in JSON or in the printed tables) and print no run of more than 40
//!   digits (other than one copied from the input, in an error quoting a
//!   cell);
//! - give an error metric of summary.json (`max_abs_deg`, `rms_deg`) a
//!   value only when both are defined;
//! - write nothing outside its output directory.
//!
//! The mutants are fixed by their seeds (`FIT_FUZZ_SEED`, default
//! 0xF17F022, and the mutant's index); `FIT_FUZZ_CASES` sets how many
//! (default 150, about 5 s on 2 cores; with `FUZZ_FULL=1`, as `.ci/run`
//! sets, 600, about 20 s), `FIT_FUZZ_TIMEOUT_S` the timeout
//! of one run (default 20; the fits take milliseconds), `FIT_FUZZ_THREADS`
//! how many mutants run at a time (default 2), and `FIT_FUZZ_ONLY=6,62`
//! runs only those mutants. All failures are reported together, by class
//! with one reproducer each, then one by one with the mutations, the
//! command and the head of stderr; each failing mutant is kept in the
//! scratch directory (`$TMPDIR/compare-fuzz-PID-fit-fuzz/failures/`).

use crate::common_fuzz::{
    Outcome, Rng, case, files_under, head, is_non_finite_token, json_lines_problems,
    output_problems, process_problems, run_limited_in, scratch,
};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The case whose 6-DOF history is the seed, and that every mutant is
/// fitted with (most of the time).
const CASE: &str = "vaughn1968_tricyclic_3s.toml";

/// Other cases a mutant is sometimes fitted with: no trim, no gravity, a
/// fast spin, near resonance (other start roots and arms).
const OTHER_CASES: &[&str] = &[
    "vaughn1968_epicyclic_3s.toml",
    "vaughn1968_tricyclic_nogravity.toml",
    "spin_stabilised_shell.toml",
    "near_roll_resonance.toml",
];

/// The address-space limit of one run (as fuzz.rs).
const MEM: u64 = 3_000_000_000;

const T: &str = "t_s";
const ALPHA: &str = "alpha_deg";
const BETA: &str = "beta_deg";

// ---------------------------------------------------------------------------
// The generator.

// `Rng`, the sweeps' own generator, is common_fuzz's.

// ---------------------------------------------------------------------------
// A history CSV as cells, edited by column and row.

/// A line after the header: a row of cells, or raw text (a blank line, a
/// comment, anything).
#[derive(Clone)]
enum Line {
    Cells(Vec<Vec<u8>>),
    Raw(Vec<u8>),
}

/// Where a mutant with one mutation must fail: the line, and the column
/// the message names (`None`: a malformed row, `FILE:LINE:` only).
#[derive(Clone, Debug)]
struct Expect {
    line: usize,
    column: Option<&'static str>,
}

#[derive(Clone)]
struct Csv {
    /// Raw lines before the header (comments, blank lines).
    pre: Vec<Vec<u8>>,
    header: Vec<Vec<u8>>,
    body: Vec<Line>,
    bom: bool,
    crlf: bool,
    /// Appended to every line.
    trailing: &'static str,
    /// The text instead of all of the above.
    whole: Option<Vec<u8>>,
    expect: Option<Expect>,
}

fn b(s: &str) -> Vec<u8> {
    s.as_bytes().to_vec()
}

/// A number as the seed writes it (exponent form when it would be long).
fn num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn parse_num(cell: &[u8]) -> Option<f64> {
    std::str::from_utf8(cell).ok()?.trim().parse().ok()
}

impl Csv {
    fn parse(text: &str) -> Self {
        let mut lines = text.lines();
        let split = |l: &str| l.split(',').map(b).collect::<Vec<_>>();
        let header = split(lines.next().expect("a header"));
        let body = lines.map(|l| Line::Cells(split(l))).collect();
        Csv {
            pre: Vec::new(),
            header,
            body,
            bom: false,
            crlf: false,
            trailing: "",
            whole: None,
            expect: None,
        }
    }

    fn render(&self) -> Vec<u8> {
        if let Some(w) = &self.whole {
            return w.clone();
        }
        let eol: &[u8] = if self.crlf { b"\r\n" } else { b"\n" };
        let mut out = Vec::new();
        if self.bom {
            out.extend_from_slice("\u{feff}".as_bytes());
        }
        let mut push = |line: &[u8]| {
            out.extend_from_slice(line);
            out.extend_from_slice(self.trailing.as_bytes());
            out.extend_from_slice(eol);
        };
        for l in &self.pre {
            push(l);
        }
        push(&self.header.join(&b','));
        for l in &self.body {
            match l {
                Line::Cells(c) => push(&c.join(&b',')),
                Line::Raw(r) => push(r),
            }
        }
        out
    }

    /// The header position of a column.
    fn col(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name.as_bytes())
    }

    /// Body indices of the rows of cells.
    fn rows(&self) -> Vec<usize> {
        (0..self.body.len())
            .filter(|&i| matches!(self.body[i], Line::Cells(_)))
            .collect()
    }

    fn cells_mut(&mut self, i: usize) -> &mut Vec<Vec<u8>> {
        match &mut self.body[i] {
            Line::Cells(c) => c,
            Line::Raw(_) => unreachable!("rows() gives rows of cells"),
        }
    }

    fn cell(&self, i: usize, col: usize) -> Option<f64> {
        match &self.body[i] {
            Line::Cells(c) => c.get(col).and_then(|c| parse_num(c)),
            Line::Raw(_) => None,
        }
    }

    fn set(&mut self, i: usize, col: usize, text: Vec<u8>) {
        let cells = self.cells_mut(i);
        if col < cells.len() {
            cells[col] = text;
        }
    }

    /// Applies `f` to every numeric cell of column `name` (row index, value).
    fn map_col(&mut self, name: &str, mut f: impl FnMut(usize, f64) -> Option<String>) -> bool {
        let Some(c) = self.col(name) else {
            return false;
        };
        for (k, i) in self.rows().into_iter().enumerate() {
            if let Some(v) = self.cell(i, c)
                && let Some(new) = f(k, v)
            {
                self.set(i, c, b(&new));
            }
        }
        true
    }

    /// The file line of body line `i` (from 1), counting every line.
    fn line_of(&self, i: usize) -> usize {
        self.pre.len() + 2 + i
    }
}

// ---------------------------------------------------------------------------
// What can be mutated.

/// Cell texts, and whether each is an error wherever it is (`true`: not a
/// finite number) or may be read, depending on the column and the
/// neighbouring times (`false`).
fn cell_texts(rng: &mut Rng) -> (Vec<u8>, bool) {
    // 1e309 and up overflow to inf; 301 digits is a finite 1e300.
    let long9 = "9".repeat(rng.between(310, 400));
    let finite9 = "9".repeat(301);
    let tiny = format!("0.{}1", "0".repeat(rng.between(320, 400)));
    let near1 = format!("1{}e-300", "0".repeat(300));
    let texts: Vec<(String, bool)> = vec![
        (String::new(), false),
        ("nan".into(), true),
        ("NaN".into(), true),
        ("inf".into(), true),
        ("-inf".into(), true),
        ("+Infinity".into(), true),
        ("1e308".into(), false),
        ("-1e308".into(), false),
        ("5e-324".into(), false),
        ("1e400".into(), true),
        ("-1e400".into(), true),
        ("1e-400".into(), false),
        ("0x10".into(), true),
        ("abc".into(), true),
        ("\"quoted\"".into(), true),
        ("\"1.5\"".into(), false),
        ("1e".into(), true),
        ("--1".into(), true),
        ("1_000".into(), true),
        ("\u{ff11}".into(), true),
        ("\u{2212}1".into(), true),
        ("1\u{a0}".into(), false),
        ("  2.5  ".into(), false),
        ("+5".into(), false),
        (".5".into(), false),
        ("-0".into(), false),
        ("1e-300".into(), false),
        (long9, true),
        (finite9, false),
        (tiny, false),
        (near1, false),
    ];
    let (t, bad) = rng.pick(&texts).clone();
    (t.into_bytes(), bad)
}

/// Replacement angles that are past the reader's 1e6 deg rule.
const ANGLES_TOO_BIG: &[&str] = &["1e7", "-1e7", "1000000.1", "1e308", "-1e308"];

fn pick_column(rng: &mut Rng) -> &'static str {
    [T, ALPHA, BETA][rng.below(3)]
}

fn random_bytes(rng: &mut Rng, n: usize) -> Vec<u8> {
    (0..n).map(|_| rng.next_u64() as u8).collect()
}

/// One mutation of `csv`: returns its description, or `None` when it does
/// not apply (e.g. a column already deleted).
fn mutate(rng: &mut Rng, csv: &mut Csv) -> Option<String> {
    let rows = csv.rows();
    let n = rows.len();
    csv.expect = None;
    match rng.below(34) {
        // A cell replaced by an extreme or malformed text.
        0..=5 => {
            let name = pick_column(rng);
            let c = csv.col(name)?;
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            let (text, bad) = cell_texts(rng);
            let time = |j: usize| csv.cell(rows[j], c);
            let (prev, next) = (
                k.checked_sub(1).and_then(time),
                (k + 1 < n).then(|| time(k + 1)).flatten(),
            );
            // The line the reader must stop at, if any.
            let at = match parse_num(&text).filter(|v| v.is_finite()) {
                _ if bad => Some(k),
                None if name == T && text.iter().all(u8::is_ascii_whitespace) => Some(k),
                Some(v) if name != T && v.abs() > 1e6 => Some(k),
                Some(v) if name == T && prev.is_some_and(|p| v <= p) => Some(k),
                Some(v) if name == T && next.is_some_and(|x| v >= x) => Some(k + 1),
                _ => None,
            };
            csv.set(rows[k], c, text.clone());
            if let Some(j) = at {
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[j]),
                    column: Some(name),
                });
            }
            Some(format!(
                "row {k} {name} = {:?}",
                String::from_utf8_lossy(&text)
            ))
        }
        // `1,5`: a decimal comma, one field too many.
        6 => {
            let name = pick_column(rng);
            let c = csv.col(name)?;
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            csv.set(rows[k], c, b("1,5"));
            csv.expect = Some(Expect {
                line: csv.line_of(rows[k]),
                column: None,
            });
            Some(format!("row {k} {name} = \"1,5\""))
        }
        // Invalid UTF-8 or random bytes in a cell.
        7 => {
            let name = pick_column(rng);
            let c = csv.col(name)?;
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            let invalid = rng.chance(50);
            let text = if invalid {
                rng.pick(&[
                    &b"\xff"[..],
                    b"\xc3\x28",
                    b"1\x80",
                    b"\xed\xa0\x80",
                    b"2.5\xfe",
                ])
                .to_vec()
            } else {
                let len = rng.between(1, 8);
                random_bytes(rng, len)
            };
            csv.set(rows[k], c, text.clone());
            if invalid {
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[k]),
                    column: None,
                });
            }
            Some(format!("row {k} {name} = bytes {text:02x?}"))
        }
        // A time equal to the previous one.
        8 => {
            let c = csv.col(T)?;
            if n < 2 {
                return None;
            }
            let k = rng.between(1, n - 1);
            let prev = match &csv.body[rows[k - 1]] {
                Line::Cells(cells) => cells.get(c)?.clone(),
                Line::Raw(_) => return None,
            };
            csv.set(rows[k], c, prev);
            csv.expect = Some(Expect {
                line: csv.line_of(rows[k]),
                column: Some(T),
            });
            Some(format!("row {k} t_s = row {}'s", k - 1))
        }
        // Two times swapped (decreasing).
        9 => {
            let c = csv.col(T)?;
            if n < 2 {
                return None;
            }
            let k = rng.below(n - 1);
            let (i, j) = (rows[k], rows[k + 1]);
            let ti = csv.cell(i, c)?;
            let tj = csv.cell(j, c)?;
            csv.set(i, c, b(&num(tj)));
            csv.set(j, c, b(&num(ti)));
            csv.expect = Some(Expect {
                line: csv.line_of(j),
                column: Some(T),
            });
            Some(format!("rows {k} and {} swap times", k + 1))
        }
        // Every time the same, or reversed.
        10 => {
            let reverse = rng.chance(50);
            let done = csv.map_col(T, |_, v| Some(num(if reverse { 3.0 - v } else { 0.0 })));
            if done && n >= 2 {
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[1]),
                    column: Some(T),
                });
            }
            done.then(|| {
                if reverse {
                    "times reversed (3 - t)".to_owned()
                } else {
                    "every time 0".to_owned()
                }
            })
        }
        // Times scaled.
        11 => {
            let f = *rng.pick(&[1e300, 1e-300, 1e308, 1e-320, 1e15, -1.0, 1e-12]);
            csv.map_col(T, |_, v| Some(num(v * f)))
                .then(|| format!("times scaled by {f:e}"))
        }
        // Times shifted.
        12 => {
            let s = *rng.pick(&[1e15, 1e6, -1.5, 0.025, 1e300, -1e15]);
            csv.map_col(T, |_, v| Some(num(v + s)))
                .then(|| format!("times shifted by {s:e}"))
        }
        // Times jittered off their uniform grid.
        13 => {
            // (Within 5e-8 s the times stay on the extended theory's grid.)
            let scale = *rng.pick(&[1e-11, 1e-8, 1e-5]);
            let jitter: Vec<f64> = (0..n).map(|_| rng.below(1000) as f64 / 1000.0).collect();
            csv.map_col(T, |k, v| Some(num(v + scale * jitter[k])))
                .then(|| format!("times jittered by up to {scale:e} s"))
        }
        // One tiny gap (a grid of 1e-9 s steps for the extended theory).
        14 => {
            let c = csv.col(T)?;
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            let eps = *rng.pick(&[1e-9, 1e-7, 3e-7, 5e-7, 1e-12]);
            let t = csv.cell(rows[k], c)?;
            let mut row = match &csv.body[rows[k]] {
                Line::Cells(cells) => cells.clone(),
                Line::Raw(_) => return None,
            };
            row[c] = b(&num(t + eps));
            csv.body.insert(rows[k] + 1, Line::Cells(row));
            Some(format!("a row at row {k}'s time + {eps:e}"))
        }
        // Rows deleted down to 0-5.
        15 | 16 => {
            let keep = rng.between(0, 5).min(n);
            let mut kept: Vec<usize> = Vec::new();
            let contiguous = rng.chance(50);
            if contiguous {
                let from = rng.below(n - keep + 1);
                kept.extend(&rows[from..from + keep]);
            } else {
                let mut pool = rows.clone();
                for _ in 0..keep {
                    let j = rng.below(pool.len());
                    kept.push(pool.remove(j));
                }
                kept.sort();
            }
            let body = std::mem::take(&mut csv.body);
            csv.body = body
                .into_iter()
                .enumerate()
                .filter(|(i, l)| matches!(l, Line::Raw(_)) || kept.contains(i))
                .map(|(_, l)| l)
                .collect();
            Some(format!(
                "{keep} rows kept ({})",
                if contiguous {
                    "contiguous"
                } else {
                    "scattered"
                }
            ))
        }
        // A row duplicated.
        17 => {
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            let row = csv.body[rows[k]].clone();
            csv.body.insert(rows[k] + 1, row);
            if csv.col(T).is_some() {
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[k] + 1),
                    column: Some(T),
                });
            }
            Some(format!("row {k} twice"))
        }
        // A column deleted from the header (and the rows, or not).
        18 => {
            let name = if rng.chance(75) {
                pick_column(rng)
            } else {
                "total_angle_deg"
            };
            let c = csv.col(name)?;
            let from_rows = rng.chance(70);
            csv.header.remove(c);
            if from_rows {
                for i in csv.rows() {
                    let cells = csv.cells_mut(i);
                    if c < cells.len() {
                        cells.remove(c);
                    }
                }
            } else if !rows.is_empty() && ![T, ALPHA, BETA].contains(&name) {
                // (Without one of the three, the header is refused first.)
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[0]),
                    column: None,
                });
            }
            Some(format!(
                "column {name} deleted from the header{}",
                if from_rows { " and the rows" } else { " only" }
            ))
        }
        // A header column renamed.
        19 => {
            let name = if rng.chance(80) {
                pick_column(rng)
            } else {
                "xi_alpha_deg"
            };
            let c = csv.col(name)?;
            let new = *rng.pick(&[
                "T_S",
                " t_s ",
                "",
                "alpha",
                "beta_deg",
                "alpha_deg",
                "t_s",
                "\"alpha_deg\"",
                "alpha_deg\u{200b}",
                "#t_s",
                "\u{e9}",
            ]);
            csv.header[c] = b(new);
            Some(format!("header {name} renamed {new:?}"))
        }
        // Extra columns.
        20 => {
            let extra = rng.between(1, 3);
            let how = rng.below(3);
            if how != 2 {
                for k in 0..extra {
                    csv.header.push(b(&format!("extra{k}")));
                }
            }
            if how != 1 {
                for i in csv.rows() {
                    let cells = csv.cells_mut(i);
                    for _ in 0..extra {
                        cells.push(b("nan"));
                    }
                }
            }
            if how != 0 && !rows.is_empty() {
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[0]),
                    column: None,
                });
            }
            Some(format!(
                "{extra} extra columns ({})",
                ["header and rows", "header only", "rows only"][how]
            ))
        }
        // A row truncated.
        21 => {
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            let i = rows[k];
            let cells = csv.cells_mut(i);
            let keep = rng.below(cells.len());
            cells.truncate(keep);
            if keep == 0 {
                // An empty line is skipped.
                return Some(format!("row {k} emptied"));
            }
            csv.expect = Some(Expect {
                line: csv.line_of(i),
                column: None,
            });
            Some(format!("row {k} truncated to {keep} fields"))
        }
        // Blank lines and comments.
        22 | 23 => {
            let count = rng.between(1, 5);
            for _ in 0..count {
                let line = rng
                    .pick(&[
                        "",
                        "# a comment",
                        "#",
                        "# t_s,alpha_deg,beta_deg",
                        "   ",
                        "#nan,inf",
                        ",,,",
                    ])
                    .to_owned();
                if rng.chance(25) {
                    let at = rng.below(csv.pre.len() + 1);
                    csv.pre.insert(at, b(line));
                } else {
                    let at = rng.below(csv.body.len() + 1);
                    csv.body.insert(at, Line::Raw(b(line)));
                }
            }
            Some(format!("{count} blank or comment lines"))
        }
        // A BOM, CRLF, trailing spaces.
        24 => {
            csv.bom = true;
            Some("a BOM".into())
        }
        25 => {
            csv.crlf = true;
            Some("CRLF line endings".into())
        }
        26 => {
            csv.trailing = *rng.pick(&["  ", "\t", " \t "]);
            Some(format!("trailing {:?} on every line", csv.trailing))
        }
        // Degenerate angles: constant, zero, missing.
        27 => {
            let v = rng.pick(&["0", "5", "1e-300", "1e5", "-0"]).to_owned();
            let both = rng.chance(40);
            let a = csv.map_col(ALPHA, |_, _| Some(v.to_owned()));
            if both {
                csv.map_col(BETA, |_, _| Some(v.to_owned()));
            }
            a.then(|| {
                format!(
                    "every {} = {v}",
                    if both { "alpha and beta" } else { "alpha" }
                )
            })
        }
        28 => {
            let which = rng.below(3);
            let mut done = false;
            for (k, name) in [ALPHA, BETA].into_iter().enumerate() {
                if which == 2 || which == k {
                    done |= csv.map_col(name, |_, _| Some(String::new()));
                }
            }
            done.then(|| {
                format!(
                    "every {} cell empty",
                    ["alpha", "beta", "alpha and beta"][which]
                )
            })
        }
        // alpha and beta missing on alternate rows.
        29 => {
            let a = csv.map_col(ALPHA, |k, _| (k % 2 == 0).then(String::new));
            let bb = csv.map_col(BETA, |k, _| (k % 2 == 1).then(String::new));
            (a && bb).then(|| "alpha missing on even rows, beta on odd rows".to_owned())
        }
        // Huge angles, or tiny.
        30 => {
            let f = *rng.pick(&[1e4, 1e5, 1e6, 1e-300, 1e-10, -1.0]);
            let a = csv.map_col(ALPHA, |_, v| Some(num(v * f)));
            let bb = csv.map_col(BETA, |_, v| Some(num(v * f)));
            (a || bb).then(|| format!("angles scaled by {f:e}"))
        }
        // One outlier.
        31 => {
            let name = *rng.pick(&[ALPHA, BETA]);
            let c = csv.col(name)?;
            if n == 0 {
                return None;
            }
            let k = rng.below(n);
            let too_big = rng.chance(40);
            let v = if too_big {
                *rng.pick(ANGLES_TOO_BIG)
            } else {
                *rng.pick(&["1e5", "999999", "1e6", "-1e6", "1e4", "360"])
            };
            csv.set(rows[k], c, b(v));
            if too_big {
                csv.expect = Some(Expect {
                    line: csv.line_of(rows[k]),
                    column: Some(name),
                });
            }
            Some(format!("row {k} {name} = {v} (an outlier)"))
        }
        // Densified: 10 or 50 rows per step, angles interpolated.
        32 => {
            let (ct, ca, cb) = (csv.col(T)?, csv.col(ALPHA)?, csv.col(BETA)?);
            if n < 2 {
                return None;
            }
            let per = *rng.pick(&[10usize, 50]);
            let mut body = Vec::new();
            for w in rows.windows(2) {
                let (Line::Cells(r0), Line::Cells(r1)) = (&csv.body[w[0]], &csv.body[w[1]]) else {
                    return None;
                };
                let get = |r: &Vec<Vec<u8>>, c: usize| r.get(c).and_then(|x| parse_num(x));
                let (Some(t0), Some(t1)) = (get(r0, ct), get(r1, ct)) else {
                    return None;
                };
                for j in 0..per {
                    let s = j as f64 / per as f64;
                    let mut row = r0.clone();
                    row[ct] = b(&num(t0 + s * (t1 - t0)));
                    for c in [ca, cb] {
                        if let (Some(x0), Some(x1)) = (get(r0, c), get(r1, c)) {
                            row[c] = b(&num(x0 + s * (x1 - x0)));
                        }
                    }
                    body.push(Line::Cells(row));
                }
            }
            body.push(csv.body[*rows.last()?].clone());
            csv.body = body;
            Some(format!("densified to {per} rows per step"))
        }
        // The whole file replaced.
        _ => {
            let what = rng.below(7);
            let header = b"t_s,alpha_deg,beta_deg".to_vec();
            let (text, d): (Vec<u8>, String) = match what {
                0 => (Vec::new(), "an empty file".into()),
                1 => (b("\n\n"), "blank lines only".into()),
                2 => (b("\u{feff}"), "a BOM only".into()),
                3 => (header, "the header only, no newline".into()),
                4 => {
                    let len = rng.between(1, 300);
                    (random_bytes(rng, len), format!("{len} random bytes"))
                }
                5 => (b("# only\n# comments\n"), "comments only".into()),
                _ => {
                    let mut t = b("t_s,alpha_deg,beta_deg\n0,");
                    t.extend(std::iter::repeat_n(b'7', 200_000));
                    t.extend_from_slice(b",1\n");
                    (t, "one cell of 200000 digits".into())
                }
            };
            csv.whole = Some(text);
            Some(format!("whole file: {d}"))
        }
    }
}

// ---------------------------------------------------------------------------
// Running a mutant.

struct Mutant {
    index: usize,
    seed: u64,
    case: &'static str,
    description: Vec<String>,
    expect: Option<Expect>,
    bytes: Vec<u8>,
    /// The extra runs (option sets of `fit`), by index into `variants`.
    extra: Vec<usize>,
}

fn make_mutant(index: usize, base_seed: u64, seed_csv: &Csv) -> Mutant {
    let seed = base_seed.wrapping_add((index as u64).wrapping_mul(0x2545_F491_4F6C_DD1D));
    let mut rng = Rng(compare::sweep::points::SplitMix64(seed));
    let case = if rng.chance(20) {
        *rng.pick(OTHER_CASES)
    } else {
        CASE
    };
    let mut csv = seed_csv.clone();
    let count = match rng.below(10) {
        0..=4 => 1,
        5..=7 => 2,
        _ => 3,
    };
    let mut description = Vec::new();
    let mut tries = 0;
    while description.len() < count && tries < 20 {
        tries += 1;
        description.extend(mutate(&mut rng, &mut csv));
    }
    let expect = if description.len() == 1 {
        csv.expect.clone()
    } else {
        None
    };
    let nv = variants("", "", Path::new("")).len();
    let mut extra = vec![rng.below(nv)];
    if rng.chance(30) {
        extra.push(rng.below(nv));
        extra.dedup();
    }
    Mutant {
        index,
        seed,
        case,
        description,
        expect,
        bytes: csv.render(),
        extra,
    }
}

/// The extra `fit` runs: (arguments, whether a bad cell must still be
/// reported at its line).
fn variants(case: &str, csv: &str, out: &Path) -> Vec<(Vec<String>, bool)> {
    let o = out.to_str().unwrap();
    let fit = |extra: &[&str]| -> Vec<String> {
        ["fit", case, "--history", csv]
            .iter()
            .chain(extra)
            .map(|s| s.to_string())
            .collect()
    };
    vec![
        (fit(&["--fit-spin", "--json"]), true),
        (fit(&["--no-trim", "--no-repose", "--json"]), true),
        (fit(&["--no-repose", "--fit-spin", "--json"]), true),
        (fit(&["--t-start", "1", "--t-end", "0.5", "--json"]), false),
        (fit(&["--t-start", "0.5", "--t-end", "2", "--json"]), true),
        (
            fit(&[
                "--alpha-column",
                "xi_alpha_deg",
                "--beta-column",
                "xi_beta_deg",
                "--json",
            ]),
            false,
        ),
        (fit(&[]), true),
        (fit(&["--out", o]), true),
        (fit(&["--json", "--out", o]), true),
    ]
}

struct Failure {
    index: usize,
    seed: u64,
    case: String,
    description: String,
    command: String,
    status: String,
    problems: Vec<String>,
    stderr_head: String,
    saved: PathBuf,
    elapsed: Duration,
}

/// Runs of more than 40 digits in `text` that are not in `input` (an error
/// may quote a cell of the input as it is).
fn new_digit_runs(text: &str, input: &[u8]) -> Option<String> {
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i].is_ascii_digit() {
            let start = i;
            while i < bytes.len() && bytes[i].is_ascii_digit() {
                i += 1;
            }
            let run = &bytes[start..i];
            if run.len() > 40 && !input.windows(run.len()).any(|w| w == run) {
                let from = start.saturating_sub(40);
                let excerpt = String::from_utf8_lossy(&bytes[from..(start + 60).min(bytes.len())]);
                return Some(format!("a run of {} digits: ...{excerpt}...", run.len()));
            }
        } else {
            i += 1;
        }
    }
    None
}

/// Words of printed text (a table) that spell a non-finite number.
fn non_finite_words(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '+' | '-')))
        .filter(|w| is_non_finite_token(w))
        .map(str::to_owned)
        .take(3)
        .collect()
}

/// Error metrics in the JSON files under `dir` (summary.json) that are
/// defined in part: max_abs_deg a number while rms_deg is null, or the
/// reverse. Both are undefined when one point's error is (a theory that
/// overflows there); a number beside the null claims an error it does not
/// know.
fn metric_problems(dir: &Path) -> Vec<String> {
    fn walk(v: &serde_json::Value, at: &str, found: &mut Vec<String>) {
        match v {
            serde_json::Value::Object(o) => {
                if let (Some(max), Some(rms)) = (o.get("max_abs_deg"), o.get("rms_deg"))
                    && max.is_null() != rms.is_null()
                {
                    found.push(format!(
                        "{at}: max_abs_deg {max} but rms_deg {rms} (an undefined error given a value)"
                    ));
                }
                for (k, x) in o {
                    walk(x, &format!("{at}.{k}"), found);
                }
            }
            serde_json::Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    walk(x, &format!("{at}[{i}]"), found);
                }
            }
            _ => {}
        }
    }
    let mut found = Vec::new();
    for file in files_under(dir) {
        if file.extension().is_some_and(|e| e == "json")
            && let Ok(text) = std::fs::read_to_string(&file)
            && let Ok(v) = serde_json::from_str::<serde_json::Value>(&text)
        {
            let name = file
                .strip_prefix(dir)
                .unwrap_or(&file)
                .display()
                .to_string();
            let mut here = Vec::new();
            walk(&v, "", &mut here);
            found.extend(here.into_iter().take(2).map(|p| format!("{name}: {p}")));
        }
    }
    found
}

/// Runs one mutant through its commands; returns its failures.
fn run_mutant(m: &Mutant, root: &Path, timeout: Duration) -> Vec<Failure> {
    let dir = root.join(format!("m{:05}", m.index));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("history.csv");
    std::fs::write(&file, &m.bytes).unwrap();
    let f = file.to_str().unwrap().to_owned();
    let case_path = case(m.case);
    let c = case_path.to_str().unwrap().to_owned();
    let out = dir.join("out");
    let o = out.to_str().unwrap().to_owned();
    let mut commands: Vec<(Vec<String>, bool)> = vec![
        (
            ["fit", &c, "--history", &f, "--json"]
                .map(String::from)
                .to_vec(),
            true,
        ),
        (
            ["run", &c, "--reference", &f, "--out", &o]
                .map(String::from)
                .to_vec(),
            true,
        ),
    ];
    let all = variants(&c, &f, &out);
    commands.extend(m.extra.iter().map(|&k| all[k].clone()));
    let mut failures = Vec::new();
    for (args, located) in commands {
        let _ = std::fs::remove_dir_all(&out);
        let outcome: Outcome = run_limited_in(&args, timeout, Some(MEM), Some(&dir));
        let mut problems = process_problems(&outcome);
        let (stdout, err) = (outcome.stdout_text(), outcome.stderr_text());
        for (name, text) in [("stdout", &stdout), ("stderr", &err)] {
            if let Some(run) = new_digit_runs(text, &m.bytes) {
                problems.push(format!("{name}: {run}"));
            }
        }
        let json = args.iter().any(|a| a == "--json");
        match outcome.code() {
            Some(1) => {
                // `--t-start 1 --t-end 0.5` is refused naming the options.
                let option_error =
                    args.iter().any(|a| a == "--t-start") && err.contains("--t-start");
                if err.trim().is_empty() {
                    problems.push("exit code 1 with nothing on stderr".into());
                } else if !err.contains(&f) && !err.contains(&c) && !option_error {
                    problems.push(format!(
                        "the error names neither the history {f} nor the case"
                    ));
                }
                if let (Some(e), true) = (&m.expect, located) {
                    let want = match e.column {
                        Some(col) => format!("{f}:{}: column {col}:", e.line),
                        None => format!("{f}:{}:", e.line),
                    };
                    if !err.contains(&want) {
                        problems.push(format!("the error is not at `{want}`"));
                    }
                }
            }
            Some(0) => {
                if let (Some(e), true) = (&m.expect, located) {
                    problems.push(format!(
                        "accepted: want an error at line {}{}",
                        e.line,
                        e.column
                            .map(|c| format!(", column {c}"))
                            .unwrap_or_default()
                    ));
                }
                if json {
                    if stdout.trim().is_empty() {
                        problems.push("--json printed nothing".into());
                    }
                    problems.extend(
                        json_lines_problems(&stdout)
                            .into_iter()
                            .take(3)
                            .map(|p| format!("stdout: {p}")),
                    );
                } else {
                    problems.extend(
                        non_finite_words(&stdout)
                            .into_iter()
                            .map(|w| format!("stdout: non-finite number in the table: {w}")),
                    );
                }
            }
            _ => {}
        }
        problems.extend(output_problems(&out));
        problems.extend(metric_problems(&out));
        // Nothing may appear outside the output directory.
        let stray: Vec<String> = files_under(&dir)
            .into_iter()
            .filter(|p| p != &file && !p.starts_with(&out))
            .map(|p| p.strip_prefix(&dir).unwrap().display().to_string())
            .collect();
        if !stray.is_empty() {
            problems.push(format!("wrote outside --out: {stray:?}"));
        }
        if !problems.is_empty() {
            failures.push(Failure {
                index: m.index,
                seed: m.seed,
                case: m.case.to_owned(),
                description: m.description.join("; "),
                command: format!("tricyclic-compare {}", args.join(" ")),
                status: outcome.describe(),
                problems,
                stderr_head: outcome.stderr_head(3),
                saved: PathBuf::new(),
                elapsed: outcome.elapsed,
            });
        }
        if outcome.timed_out {
            // The rest would hang as well (they read the same history).
            break;
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    failures
}

/// The failure class of one problem of a run: the command and the kind of
/// problem.
fn class_of(f: &Failure, problem: &str) -> String {
    let words: Vec<&str> = f.command.split_whitespace().collect();
    let cmd = words.get(1).copied().unwrap_or("");
    // This fuzzer's own classes first; the shared ones (hangs, panics,
    // signals, long or non-finite numbers) as every fuzzer names them.
    let kind = if problem.contains("names neither") {
        "the error names neither the history nor the case".to_owned()
    } else if problem.contains("the error is not at") {
        "the error is not at the bad cell's line and column".to_owned()
    } else if problem.contains("an undefined error given a value") {
        "an error metric defined in part (max_abs_deg a number, rms_deg null)".to_owned()
    } else if problem.starts_with("accepted") {
        "a bad cell accepted".to_owned()
    } else {
        crate::common_fuzz::problem_kind(problem, &f.stderr_head)
    };
    format!("{cmd}: {kind}")
}

fn env<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::var(name).ok().and_then(|s| s.parse().ok())
}

#[test]
fn mutated_history_csv_files_never_crash_hang_or_print_non_finite_numbers() {
    let n = crate::common_fuzz::mutants("FIT_FUZZ_CASES", 150, 600);
    let base_seed: u64 = std::env::var("FIT_FUZZ_SEED")
        .ok()
        .and_then(|s| {
            s.strip_prefix("0x")
                .map(|h| u64::from_str_radix(h, 16).ok())
                .unwrap_or_else(|| s.parse().ok())
        })
        .unwrap_or(0xF17F022);
    let timeout = Duration::from_secs_f64(env("FIT_FUZZ_TIMEOUT_S").unwrap_or(20.0));
    let threads: usize = env("FIT_FUZZ_THREADS").unwrap_or(2).max(1);
    let only: Option<Vec<usize>> = std::env::var("FIT_FUZZ_ONLY")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect());

    let root = scratch("fit-fuzz");
    let seed_file = root.join("seed.csv");
    let o = run_limited_in(
        &[
            "sixdof",
            case(CASE).to_str().unwrap(),
            "--csv",
            seed_file.to_str().unwrap(),
        ],
        timeout,
        Some(MEM),
        None,
    );
    assert_eq!(o.code(), Some(0), "sixdof --csv: {}", o.stderr_text());
    let seed_csv = Csv::parse(&std::fs::read_to_string(&seed_file).unwrap());
    assert_eq!(seed_csv.rows().len(), 61, "the seed history's rows");
    for name in [T, ALPHA, BETA] {
        assert!(seed_csv.col(name).is_some(), "no column {name} in the seed");
    }
    let saved_dir = root.join("failures");

    let start = Instant::now();
    let next = AtomicUsize::new(0);
    let runs = AtomicUsize::new(0);
    let located = AtomicUsize::new(0);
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
                    let m = make_mutant(k, base_seed, &seed_csv);
                    runs.fetch_add(2 + m.extra.len(), Ordering::SeqCst);
                    if m.expect.is_some() {
                        located.fetch_add(1, Ordering::SeqCst);
                    }
                    let mut fs = run_mutant(&m, &root, timeout);
                    if fs.is_empty() {
                        continue;
                    }
                    std::fs::create_dir_all(&saved_dir).unwrap();
                    let saved = saved_dir.join(format!("{:05}-{:016x}.csv", m.index, m.seed));
                    std::fs::write(&saved, &m.bytes).unwrap();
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
    eprintln!(
        "fit_fuzz: {n} mutants (seed {base_seed:#x}; {} with one bad cell or row to locate), {} runs in {:.1} s, {} failing runs",
        located.load(Ordering::SeqCst),
        runs.load(Ordering::SeqCst),
        elapsed.as_secs_f64(),
        failures.len(),
    );
    if failures.is_empty() {
        let _ = std::fs::remove_dir_all(&root);
        return;
    }
    // The classes first, with one reproducer each, then every failure.
    // (A run counts once in every class of its problems.)
    let mut classes: BTreeMap<String, (usize, usize, usize)> = BTreeMap::new();
    for (i, f) in failures.iter().enumerate() {
        let mut seen = Vec::new();
        for (j, p) in f.problems.iter().enumerate() {
            let class = class_of(f, p);
            if !seen.contains(&class) {
                classes.entry(class.clone()).or_insert((0, i, j)).0 += 1;
                seen.push(class);
            }
        }
    }
    let mut msg = format!(
        "{} failing runs of {n} mutants (seed {base_seed:#x}, FIT_FUZZ_CASES={n}); the mutants are in {}\n\n\
         failure classes (count, first reproducer):\n",
        failures.len(),
        saved_dir.display()
    );
    for (class, (count, i, j)) in &classes {
        let f = &failures[*i];
        msg += &format!(
            "  {count:4} x {class}\n         e.g. mutant {} ({}): {}\n         {}\n",
            f.index,
            f.description,
            f.problems[*j],
            head(&f.stderr_head, 1)
        );
    }
    msg += "\nevery failing run:\n";
    for f in &failures {
        msg += &format!(
            "- mutant {} seed {:#018x} (case {}): {}\n  command: {}\n  status: {} after {:.2} s\n  problems: {}\n  saved: {}\n  stderr: {}\n",
            f.index,
            f.seed,
            f.case,
            f.description,
            f.command,
            f.status,
            f.elapsed.as_secs_f64(),
            f.problems.join(" | "),
            f.saved.display(),
            f.stderr_head.replace('\n', "\n          "),
        );
    }
    panic!("{msg}");
}
