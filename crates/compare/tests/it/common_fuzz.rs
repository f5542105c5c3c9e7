//! Helpers of the black-box robustness tests (`fuzz.rs`, `fit_fuzz.rs`,
//! `identify_fuzz.rs`, `reliability.rs`) and their generator:
//! run the binary with a wall-clock timeout and an address-space limit, and
//! scan what it writes for numbers that mean nothing (NaN, inf, runs of
//! hundreds of digits); the case fields and the extreme values, wrong types
//! and names the mutations set them to; the fuzzers' settings and their
//! failure reports.
//!
//! Everything here goes through the command line only, so these tests keep
//! working while the libraries behind it are rewritten.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::ffi::OsString;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// The sweeps' own generator (SplitMix64), with the draws a mutation needs.
pub struct Rng(pub compare::sweep::points::SplitMix64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// Uniform in lo..=hi.
    pub fn between(&mut self, lo: usize, hi: usize) -> usize {
        lo + self.below(hi - lo + 1)
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    pub fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }
}

/// The binary under test.
pub fn bin_path() -> &'static str {
    env!("CARGO_BIN_EXE_tricyclic-compare")
}

/// The repository root (cases/ and sweeps/ are under it).
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A bundled case file.
pub fn case(name: &str) -> PathBuf {
    repo().join("cases").join(name)
}

/// An empty scratch directory unique to this process and `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("compare-fuzz-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `prlimit`, when the machine has it.
pub fn prlimit() -> Option<&'static str> {
    ["/usr/bin/prlimit", "/bin/prlimit"]
        .into_iter()
        .find(|p| Path::new(p).exists())
}

/// What one run of the binary did.
#[derive(Debug)]
pub struct Outcome {
    /// The exit status; `None` when the run was killed for its timeout.
    pub status: Option<ExitStatus>,
    /// The run outlived its timeout and was killed.
    pub timed_out: bool,
    /// Wall-clock time.
    pub elapsed: Duration,
    /// Standard output (at most the first 4 MB).
    pub stdout: Vec<u8>,
    /// Standard error (at most the first 4 MB).
    pub stderr: Vec<u8>,
}

impl Outcome {
    /// The exit code, if the process exited (not killed by a signal).
    pub fn code(&self) -> Option<i32> {
        self.status.and_then(|s| s.code())
    }

    /// The signal that killed the process, if one did (and not our timeout).
    pub fn signal(&self) -> Option<i32> {
        use std::os::unix::process::ExitStatusExt;
        self.status.and_then(|s| s.signal())
    }

    pub fn stdout_text(&self) -> String {
        String::from_utf8_lossy(&self.stdout).into_owned()
    }

    pub fn stderr_text(&self) -> String {
        String::from_utf8_lossy(&self.stderr).into_owned()
    }

    /// The first `lines` lines of stderr, each cut at 300 characters.
    pub fn stderr_head(&self, lines: usize) -> String {
        head(&self.stderr_text(), lines)
    }

    /// How the run ended, in words.
    pub fn describe(&self) -> String {
        if self.timed_out {
            format!(
                "killed after the {:.0} s timeout",
                self.elapsed.as_secs_f64()
            )
        } else if let Some(sig) = self.signal() {
            format!("killed by signal {sig}")
        } else {
            format!("exit code {:?}", self.code())
        }
    }
}

/// The first `lines` lines of `text`, each cut at 300 characters.
pub fn head(text: &str, lines: usize) -> String {
    text.lines()
        .take(lines)
        .map(|l| {
            if l.chars().count() > 300 {
                format!("{}...", l.chars().take(300).collect::<String>())
            } else {
                l.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Runs the binary with `args`, killing it after `timeout`, and under
/// `prlimit --as=MEM` when `mem` is given and prlimit exists. The child gets
/// RUST_BACKTRACE=0 so that a panic prints its one message.
pub fn run_limited<S: AsRef<std::ffi::OsStr>>(
    args: &[S],
    timeout: Duration,
    mem: Option<u64>,
) -> Outcome {
    run_limited_in(args, timeout, mem, None)
}

/// As [`run_limited`], in the working directory `cwd` when given.
pub fn run_limited_in<S: AsRef<std::ffi::OsStr>>(
    args: &[S],
    timeout: Duration,
    mem: Option<u64>,
    cwd: Option<&Path>,
) -> Outcome {
    let mut argv: Vec<OsString> = Vec::new();
    let program: OsString = match (mem, prlimit()) {
        (Some(bytes), Some(pl)) => {
            argv.push(format!("--as={bytes}").into());
            argv.push("--".into());
            argv.push(bin_path().into());
            pl.into()
        }
        _ => bin_path().into(),
    };
    argv.extend(args.iter().map(|a| a.as_ref().to_owned()));
    let mut cmd = Command::new(program);
    cmd.args(&argv)
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if let Some(dir) = cwd {
        cmd.current_dir(dir);
    }
    let start = Instant::now();
    let mut child = cmd.spawn().expect("the binary starts");
    let reader = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut kept = Vec::new();
            let mut buf = [0u8; 65536];
            loop {
                match r.read(&mut buf) {
                    Ok(0) | Err(_) => break,
                    Ok(n) => {
                        let room = (4usize << 20).saturating_sub(kept.len());
                        kept.extend_from_slice(&buf[..n.min(room)]);
                    }
                }
            }
            kept
        })
    };
    let out = reader(Box::new(child.stdout.take().unwrap()));
    let err = reader(Box::new(child.stderr.take().unwrap()));
    let mut timed_out = false;
    let status = loop {
        match child.try_wait().expect("wait for the binary") {
            Some(status) => break Some(status),
            None if start.elapsed() >= timeout => {
                let _ = child.kill();
                let _ = child.wait();
                timed_out = true;
                break None;
            }
            None => std::thread::sleep(Duration::from_millis(10)),
        }
    };
    let elapsed = start.elapsed();
    Outcome {
        status,
        timed_out,
        elapsed,
        stdout: out.join().unwrap_or_default(),
        stderr: err.join().unwrap_or_default(),
    }
}

/// Problems of a run that must never happen, whatever the input: a timeout,
/// death by a signal (panic abort, failed allocation, OOM kill), a panic
/// (exit code 101 or "panicked" on stderr), an exit code other than 0 or 1,
/// or a failure with nothing on stderr.
pub fn process_problems(o: &Outcome) -> Vec<String> {
    let mut p = Vec::new();
    let err = o.stderr_text();
    if o.timed_out {
        p.push(format!("hang: {}", o.describe()));
        return p;
    }
    if let Some(sig) = o.signal() {
        p.push(format!("killed by signal {sig} (abort or out of memory)"));
    }
    match o.code() {
        Some(101) => p.push("panic: exit code 101".to_owned()),
        Some(0) | Some(1) | None => {}
        Some(c) => p.push(format!("exit code {c}, want 0 or 1")),
    }
    if err.contains("panicked") && o.code() != Some(101) {
        p.push("panic: stderr says panicked".to_owned());
    }
    if err.contains("memory allocation of") {
        p.push("failed allocation".to_owned());
    }
    p
}

/// CSV cells and JSON values that are not finite numbers: `NaN`, `inf`,
/// `-inf`, `Infinity` and their spellings.
pub fn is_non_finite_token(s: &str) -> bool {
    let t = s.trim().trim_start_matches(['+', '-']).to_ascii_lowercase();
    matches!(t.as_str(), "nan" | "inf" | "infinity")
}

/// The cells of one CSV line (double-quoted cells may hold commas).
pub fn csv_cells(line: &str) -> Vec<String> {
    let mut cells = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => cells.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    cells.push(cur);
    cells
}

/// Every non-finite cell of a CSV text, as "line L, column NAME: VALUE".
pub fn non_finite_csv(text: &str) -> Vec<String> {
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().map(csv_cells).unwrap_or_default();
    let mut found = Vec::new();
    for (n, line) in lines.enumerate() {
        for (j, cell) in csv_cells(line).iter().enumerate() {
            if is_non_finite_token(cell) {
                let col = header.get(j).cloned().unwrap_or_else(|| j.to_string());
                found.push(format!("line {}, column {col}: {cell}", n + 2));
            }
        }
    }
    found
}

/// Problems of a JSON text: not valid JSON (NaN and Infinity are not JSON),
/// or a string value spelling a non-finite number.
pub fn json_problems(text: &str) -> Vec<String> {
    match serde_json::from_str::<serde_json::Value>(text) {
        Ok(v) => {
            let mut found = Vec::new();
            walk_json(&v, "", &mut found);
            found
        }
        Err(e) => vec![format!("not valid JSON ({e}): {}", head(text, 1))],
    }
}

/// The first word of `text` that names a non-finite number (`NaN`, `inf`,
/// `-inf`, `infinity`, any case) outside backticks and double quotes, which
/// quote the user's own text back; with its surroundings.
pub fn non_finite_word(text: &str) -> Option<String> {
    let mut outside = String::with_capacity(text.len());
    let mut quote: Option<char> = None;
    for c in text.chars() {
        match (quote, c) {
            (None, '`' | '"') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, c) => outside.push(c),
            _ => {}
        }
        if c == '\n' {
            quote = None;
        }
    }
    let words = outside.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'));
    for w in words {
        if is_non_finite_token(w) {
            let at = outside.find(w).unwrap_or(0);
            let from = outside[..at]
                .char_indices()
                .rev()
                .nth(40)
                .map_or(0, |(i, _)| i);
            let excerpt: String = outside[from..].chars().take(80).collect();
            return Some(format!("the word `{w}`: ...{excerpt}..."));
        }
    }
    None
}

fn walk_json(v: &serde_json::Value, at: &str, found: &mut Vec<String>) {
    match v {
        serde_json::Value::String(s) if is_non_finite_token(s) => {
            found.push(format!("{at}: \"{s}\""))
        }
        // A message (an error, a warning, a note) in words: the case's own
        // name and description are the user's text.
        serde_json::Value::String(s)
            if !at.ends_with(".case")
                && !at.ends_with(".name")
                && !at.ends_with(".description") =>
        {
            if let Some(w) = non_finite_word(s) {
                found.push(format!("{at}: {w}"));
            }
        }
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                walk_json(x, &format!("{at}[{i}]"), found);
            }
        }
        serde_json::Value::Object(o) => {
            for (k, x) in o {
                walk_json(x, &format!("{at}.{k}"), found);
            }
        }
        _ => {}
    }
}

/// Problems of `--json` output: one JSON object per non-empty line.
pub fn json_lines_problems(text: &str) -> Vec<String> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .flat_map(json_problems)
        .collect()
}

/// The first run of more than 40 digits in `text`, with its surroundings:
/// an extreme value printed without an exponent.
pub fn long_digit_run(text: &str) -> Option<String> {
    let b = text.as_bytes();
    let mut start = 0;
    let mut run = 0;
    for (i, c) in b.iter().enumerate() {
        if c.is_ascii_digit() {
            if run == 0 {
                start = i;
            }
            run += 1;
        } else {
            if run > 40 {
                break;
            }
            run = 0;
        }
    }
    if run > 40 {
        let from = start.saturating_sub(40);
        let excerpt: String =
            String::from_utf8_lossy(&b[from..(start + 60).min(b.len())]).into_owned();
        Some(format!("a run of {run} digits: ...{excerpt}..."))
    } else {
        None
    }
}

/// Every file under `dir`, recursively (none if it does not exist).
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Problems of the files a run wrote under `dir`: non-finite numbers in CSV
/// and JSON files, runs of more than 40 digits in CSV, JSON and SVG files.
pub fn output_problems(dir: &Path) -> Vec<String> {
    let mut found = Vec::new();
    for file in files_under(dir) {
        let name = file
            .strip_prefix(dir)
            .unwrap_or(&file)
            .display()
            .to_string();
        let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !matches!(ext, "csv" | "json" | "svg") {
            continue;
        }
        let Ok(bytes) = std::fs::read(&file) else {
            continue;
        };
        let text = String::from_utf8_lossy(&bytes);
        let mut here = match ext {
            "csv" => non_finite_csv(&text)
                .into_iter()
                .take(3)
                .map(|s| format!("non-finite number: {s}"))
                .collect(),
            "json" => json_problems(&text)
                .into_iter()
                .take(3)
                .map(|s| format!("non-finite number or bad JSON: {s}"))
                .collect(),
            _ => Vec::new(),
        };
        if let Some(run) = long_digit_run(&text) {
            here.push(run);
        }
        found.extend(here.into_iter().map(|s| format!("{name}: {s}")));
    }
    found
}

/// Finite-number checks of the text a run printed (stdout and stderr).
pub fn printed_problems(o: &Outcome) -> Vec<String> {
    let mut found = Vec::new();
    if let Some(run) = long_digit_run(&o.stdout_text()) {
        found.push(format!("stdout: {run}"));
    }
    if let Some(run) = long_digit_run(&o.stderr_text()) {
        found.push(format!("stderr: {run}"));
    }
    for (name, text) in [("stdout", o.stdout_text()), ("stderr", o.stderr_text())] {
        if let Some(w) = non_finite_word(&text) {
            found.push(format!("{name}: non-finite number in words, {w}"));
        }
    }
    found
}

// ---------------------------------------------------------------------------
// What a case file's fields can be set to (fuzz.rs's case mutations, and the
// `set` values of identify_fuzz.rs).

/// The kind of a case field's value.
#[derive(Clone, Copy, PartialEq)]
pub enum Kind {
    Num,
    Int,
    Bool,
    Str,
}

/// Every field of a case file (docs/reference/case-file.md), with its kind.
pub const CASE_FIELDS: &[(&str, &str, Kind)] = &[
    ("", "name", Kind::Str),
    ("", "description", Kind::Str),
    ("", "units", Kind::Str),
    ("vehicle", "ix", Kind::Num),
    ("vehicle", "i", Kind::Num),
    ("vehicle", "reference_area", Kind::Num),
    ("vehicle", "reference_length", Kind::Num),
    ("vehicle", "mass", Kind::Num),
    ("vehicle", "iyy", Kind::Num),
    ("vehicle", "izz", Kind::Num),
    ("vehicle", "ixy", Kind::Num),
    ("vehicle", "ixz", Kind::Num),
    ("vehicle", "iyz", Kind::Num),
    ("aero", "cm_alpha", Kind::Num),
    ("aero", "cm_q_plus_alphadot", Kind::Num),
    ("aero", "cm_pbeta", Kind::Num),
    ("aero", "cm_delta", Kind::Num),
    ("aero", "delta_deg", Kind::Num),
    ("aero", "phi_delta_deg", Kind::Num),
    ("aero", "cm_alpha3", Kind::Num),
    ("aero", "cl_p", Kind::Num),
    ("aero", "cl_delta", Kind::Num),
    ("aero", "fin_cant_deg", Kind::Num),
    ("aero", "cn_alpha", Kind::Num),
    ("aero", "c_axial", Kind::Num),
    ("flight", "dynamic_pressure", Kind::Num),
    ("flight", "speed", Kind::Num),
    ("flight", "spin_rad_s", Kind::Num),
    ("flight", "flight_path_deg", Kind::Num),
    ("flight", "gravity", Kind::Bool),
    ("flight", "altitude", Kind::Num),
    ("initial", "alpha_deg", Kind::Num),
    ("initial", "beta_deg", Kind::Num),
    ("initial", "alpha_dot_deg_s", Kind::Num),
    ("initial", "beta_dot_deg_s", Kind::Num),
    ("run", "t_end_s", Kind::Num),
    ("run", "dt_s", Kind::Num),
    ("sixdof", "method", Kind::Str),
    ("sixdof", "rtol", Kind::Num),
    ("sixdof", "atol", Kind::Num),
    ("sixdof", "max_steps", Kind::Int),
    ("sixdof", "rk4_steps_per_output", Kind::Int),
    ("sixdof", "angle_law", Kind::Str),
    ("sixdof", "dynamic_pressure", Kind::Str),
    ("check", "max_rel", Kind::Num),
    ("check", "max_abs_deg", Kind::Num),
];

/// Extreme values of a numeric field (TOML literals).
pub const EXTREME_NUMBERS: &[&str] = &[
    "0.0",
    "-0.0",
    "0",
    "1e-300",
    "-1e-300",
    "1e300",
    "-1e300",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "5e-324",
    "-5e-324",
    "2.2250738585072014e-308",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551615",
    "nan",
    "inf",
    "-inf",
    "-1.0",
    "1e-9",
    "1e9",
    "1e12",
];

/// Extreme values of an integer field (TOML literals).
pub const EXTREME_INTS: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "1000000",
    "4294967296",
    "9223372036854775807",
    "18446744073709551615",
    "-9223372036854775808",
    "1.5",
    "1e300",
];

/// Values of the wrong type for a numeric field (TOML literals).
pub const WRONG_TYPES: &[&str] = &[
    "\"x\"",
    "\"\"",
    "\"1.0\"",
    "true",
    "false",
    "[1.0, 2.0]",
    "[]",
    "{ a = 1 }",
    "{}",
    "1979-05-27T07:32:00Z",
    "07:32:00",
];

/// Wrong (and right) values of the case's string fields: (table, key, values).
pub const ENUM_SWAPS: &[(&str, &str, &[&str])] = &[
    (
        "sixdof",
        "method",
        &[
            "\"rk5\"",
            "\"DOP853\"",
            "\"\"",
            "\"rk4\"",
            "\"dopri5\"",
            "\"dop853 \"",
            "\"euler\"",
        ],
    ),
    (
        "sixdof",
        "angle_law",
        &["\"cosine\"", "\"Sine\"", "\"sine\"", "\"linear\"", "\"\""],
    ),
    (
        "sixdof",
        "dynamic_pressure",
        &[
            "\"vacuum\"",
            "\"atmosphere\"",
            "\"constant\"",
            "\"Constant\"",
        ],
    ),
    (
        "",
        "units",
        &[
            "\"furlong\"",
            "\"m-kg-s\"",
            "\"ft-slug-s\"",
            "\"SI\"",
            "\"\"",
        ],
    ),
];

/// Names that are not file names (and a few that are), as TOML literals.
pub const NAMES: &[&str] = &[
    "\"../../x\"",
    "\"\"",
    "\"a/b\"",
    "\".hidden\"",
    "\".\"",
    "\"..\"",
    "\"caf\u{e9}\"",
    "\"summary.csv\"",
    "\"x\\u0000y\"",
];

/// Texts inserted into a TOML file to break it.
pub const INSERTS: &[&str] = &[
    "\u{feff}",
    "\u{e9}",
    "\u{202e}",
    "\u{1f680}",
    "\0",
    "\"",
    "[",
    "]",
    "=",
    "\n[vehicle]\n",
    "\n=\n",
    "'''",
    "\\",
];

// ---------------------------------------------------------------------------
// The fuzzers' settings and their failure reports.

/// A seed from the variable `var` (decimal, or hexadecimal after `0x`), else
/// `default`.
pub fn seed_from_env(var: &str, default: u64) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|s| {
            s.strip_prefix("0x")
                .map(|h| u64::from_str_radix(h, 16).ok())
                .unwrap_or_else(|| s.parse().ok())
        })
        .unwrap_or(default)
}

/// The mutants the variable `var` lists (`6,62`): run only those, to
/// reproduce a report.
pub fn only_from_env(var: &str) -> Option<Vec<usize>> {
    std::env::var(var)
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
}

/// One failing run of a mutant.
pub struct Failure {
    pub index: usize,
    pub seed: u64,
    /// What the mutant was made from.
    pub source: String,
    /// Its mutations.
    pub description: String,
    pub command: String,
    pub status: String,
    pub problems: Vec<String>,
    pub stderr_head: String,
    /// Where the mutant was kept.
    pub saved: PathBuf,
    pub elapsed: Duration,
}

/// The kind of one problem of a run, for the failure classes: a hang, a
/// panic with its location (from `stderr_head`), a signal, a long number,
/// a non-finite number with its file and column, an error that does not
/// name the file, a failure with nothing on stderr, a write outside the
/// output directory; else the problem's first 60 characters.
pub fn problem_kind(problem: &str, stderr_head: &str) -> String {
    if problem.starts_with("hang") {
        "hang (timeout)".to_owned()
    } else if problem.starts_with("panic") {
        let at = stderr_head
            .split("panicked at ")
            .nth(1)
            .map(|s| s.split(':').take(2).collect::<Vec<_>>().join(":"))
            .unwrap_or_default();
        format!("panic at {at}")
    } else if problem.contains("signal") || problem.contains("allocation") {
        "killed by a signal (abort, failed allocation)".to_owned()
    } else if problem.contains("digits") {
        format!(
            "a number of more than 40 digits in {}",
            problem.split(':').next().unwrap_or("")
        )
    } else if problem.contains("non-finite") || problem.contains("not valid JSON") {
        // "FILE: non-finite number: line L, column C: V"
        let file = problem.split(':').next().unwrap_or("");
        let col = problem
            .split("column ")
            .nth(1)
            .and_then(|s| s.split(':').next())
            .unwrap_or("");
        format!("non-finite number in {file} {col}")
    } else if problem.contains("does not name") {
        "the error does not name the file".to_owned()
    } else if problem.contains("nothing on stderr") {
        "exit 1 with nothing on stderr".to_owned()
    } else if problem.contains("wrote outside") {
        "wrote outside --out".to_owned()
    } else {
        problem.chars().take(60).collect()
    }
}

/// The failure classes of `failures` by `class_of`: each class's count and
/// its first failure's index in `failures`.
pub fn failure_classes(
    failures: &[Failure],
    class_of: impl Fn(&Failure) -> String,
) -> BTreeMap<String, (usize, usize)> {
    let mut classes: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    for (i, f) in failures.iter().enumerate() {
        classes.entry(class_of(f)).or_insert((0, i)).0 += 1;
    }
    classes
}

/// The report of a fuzzer's failing runs: the classes first, with one
/// reproducer each, then every failure (`cases_var` is the variable that
/// sets the number of mutants, `n`).
pub fn failure_report(
    failures: &[Failure],
    classes: &BTreeMap<String, (usize, usize)>,
    cases_var: &str,
    n: usize,
    base_seed: u64,
    saved_dir: &Path,
) -> String {
    let mut msg = format!(
        "{} failing runs of {n} mutants (seed {base_seed:#x}, {cases_var}={n}); the mutants are in {}\n\n\
         failure classes (count, first reproducer):\n",
        failures.len(),
        saved_dir.display()
    );
    for (class, (count, i)) in classes {
        let f = &failures[*i];
        msg += &format!(
            "  {count:4} x {class}\n         e.g. mutant {} ({}: {}): {}\n",
            f.index,
            f.source,
            f.description,
            head(&f.stderr_head, 1)
        );
    }
    msg += "\nevery failing run:\n";
    for f in failures {
        msg += &format!(
            "- mutant {} seed {:#018x} from {}: {}\n  command: {}\n  status: {} after {:.1} s\n  problems: {}\n  saved: {}\n  stderr: {}\n",
            f.index,
            f.seed,
            f.source,
            f.description,
            f.command,
            f.status,
            f.elapsed.as_secs_f64(),
            f.problems.join(" | "),
            f.saved.display(),
            f.stderr_head.replace('\n', "\n          "),
        );
    }
    msg
}

/// How many mutants a fuzzer runs: the variable `var` when set; else its
/// full size `full` when `FUZZ_FULL=1` (as `.ci/run` sets), else `quick`,
/// a few hundred, so that `cargo test` stays short.
pub fn mutants(var: &str, quick: usize, full: usize) -> usize {
    if let Some(n) = std::env::var(var).ok().and_then(|s| s.parse().ok()) {
        return n;
    }
    if std::env::var("FUZZ_FULL").is_ok_and(|v| v == "1") {
        full
    } else {
        quick
    }
}
