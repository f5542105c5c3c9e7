//! A seeded fuzzer of hostile user text and failing outputs: the bundled
//! cases with a description, a name, a file name, a deck path, a history
//! path or an output folder made of control characters (C0, DEL, C1),
//! bidirectional overrides and isolates, line separators, forged message
//! lines and ordinary non-ASCII text; each run through one command
//! (`theory`, `theory --json`, `sixdof`, `run`, `run-all`, `check`, `fit`,
//! `run --reference`) with its output in one of the ways it can fail:
//! as it is, stdout or stderr to `/dev/full`, under a file-size limit
//! (`ulimit -f`), or killed part-way and run again.
//!
//! Whatever the mutant, every run must:
//!
//! - finish before its timeout, and not be killed by a signal (but the
//!   kill the fuzzer sends) nor panic;
//! - exit with 0 or 1, or 3 (an output not written) only where an output
//!   was made to fail, and on 1 or 3 say why on stderr where stderr is
//!   kept (on 3, which output could not be written);
//! - show no hidden character (`hostile_text::is_hidden`: control
//!   characters but the newline, bidirectional characters, separators)
//!   on stdout, on stderr or on a page, and forge no line of stderr (every
//!   line is one of the tool's messages);
//! - print valid JSON for `--json`;
//! - leave no temporary (`.NAME.PID.N.tmp`) nor lock file in its output
//!   folder when it ends by itself, nor after the run that follows a kill.
//!
//! The mutants are fixed by their seeds (`TEXT_FUZZ_SEED`, default
//! 0x7E47, and the mutant's index); `TEXT_FUZZ_CASES` sets how many
//! (default 40, about 20 s on 2 cores; 300 with `FUZZ_FULL=1`), and
//! `TEXT_FUZZ_ONLY=3,17` runs only those. The tried and failed counts by
//! class (what was made hostile, and how the output failed) are printed;
//! every failure is reported with its class and mutant.

use crate::common_fuzz::{Outcome, Rng, head, json_lines_problems, mutants, repo, seed_from_env};
use crate::hostile_text::hidden_in;
use std::collections::BTreeMap;
use std::ffi::OsString;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The pieces hostile text is made of.
const PIECES: &[&str] = &[
    "\n",
    "\r",
    "\t",
    "\u{1b}[31m",
    "\u{1b}]0;title\u{7}",
    "\u{1b}[2J",
    "\0",
    "\u{7f}",
    "\u{85}",
    "\u{9b}31m",
    "\u{202a}",
    "\u{202b}",
    "\u{202c}",
    "\u{202d}",
    "\u{202e}",
    "\u{2066}",
    "\u{2067}",
    "\u{2068}",
    "\u{2069}",
    "\u{200e}",
    "\u{200f}",
    "\u{61c}",
    "\u{2028}",
    "\u{2029}",
    "\ntricyclic-compare: error: forged",
    "\u{feff}",
    "é",
    "αβγ",
    "中文",
    "plain",
    " ",
    "\"",
    "\\",
];

/// What a mutant makes hostile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Target {
    Description,
    Name,
    FileName,
    DeckPath,
    HistoryPath,
    OutFolder,
    SweepDescription,
}

/// How the run's output is made to fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Mode {
    AsItIs,
    StdoutFull,
    StderrFull,
    FileSizeLimit(u32),
    KilledAfterMs(u64),
}

impl Mode {
    /// Whether an output of the run is made to fail (exit code 3 allowed).
    fn fails_an_output(self) -> bool {
        !matches!(self, Mode::AsItIs | Mode::KilledAfterMs(_))
    }

    /// The mode's class, without its number.
    fn class(self) -> &'static str {
        match self {
            Mode::AsItIs => "as it is",
            Mode::StdoutFull => "stdout to /dev/full",
            Mode::StderrFull => "stderr to /dev/full",
            Mode::FileSizeLimit(_) => "ulimit -f",
            Mode::KilledAfterMs(_) => "killed, run again",
        }
    }
}

/// A hostile text of 1 to 6 pieces.
fn hostile(rng: &mut Rng) -> String {
    (0..rng.between(1, 6)).map(|_| *rng.pick(PIECES)).collect()
}

/// `text` as a TOML basic string (every control character as `\uXXXX`).
fn toml_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A file or folder name of hostile text: no NUL, no `/`, not empty, not
/// too long.
fn file_name(rng: &mut Rng) -> String {
    let name: String = hostile(rng)
        .chars()
        .filter(|&c| c != '\0' && c != '/')
        .collect();
    format!("x{}", name.chars().take(40).collect::<String>())
}

/// One mutant: its case text, file name, command, and output mode.
struct Mutant {
    index: usize,
    seed: u64,
    source: String,
    target: Target,
    mode: Mode,
    command: &'static str,
    case_text: String,
    /// A sweep over the case (`sweep`), with its description.
    sweep_text: String,
    file: String,
    /// The history of `fit --history`, `run --reference` and `check
    /// --reference`: `h.csv`, or a hostile name (then `fit` reads it).
    history: String,
    hostile_history: bool,
    out: String,
    description: String,
}

const COMMANDS: &[&str] = &[
    "theory",
    "theory --json",
    "sixdof",
    "run",
    "run-all",
    "check",
    "fit",
    "run --reference",
];

fn make_mutant(index: usize, base_seed: u64, cases: &[PathBuf]) -> Mutant {
    let seed = base_seed.wrapping_add((index as u64).wrapping_mul(0x2545_F491_4F6C_DD1D));
    let mut rng = Rng(compare::sweep::points::SplitMix64(seed));
    let source = rng.pick(cases).clone();
    let mut text = std::fs::read_to_string(&source).unwrap();
    // A deck file named relative to the case stays found from the scratch
    // folder the mutant is written to.
    let cases_dir = source.parent().unwrap().display().to_string();
    text = text.replace("file = \"decks/", &format!("file = \"{cases_dir}/decks/"));
    let target = *rng.pick(&[
        Target::Description,
        Target::Description,
        Target::Name,
        Target::FileName,
        Target::DeckPath,
        Target::HistoryPath,
        Target::OutFolder,
        Target::SweepDescription,
    ]);
    let mut command = *rng.pick(COMMANDS);
    let mut file = "case.toml".to_owned();
    let mut history = "h.csv".to_owned();
    let mut hostile_history = false;
    let mut out = "out".to_owned();
    let hostile_text = hostile(&mut rng);
    let set_line = |text: &mut String, key: &str, value: &str| {
        let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
        match lines
            .iter()
            .position(|l| l.starts_with(&format!("{key} =")))
        {
            Some(i) => lines[i] = format!("{key} = {value}"),
            None => lines.insert(0, format!("{key} = {value}")),
        }
        *text = lines.join("\n") + "\n";
    };
    let description = match target {
        Target::Description => {
            set_line(&mut text, "description", &toml_string(&hostile_text));
            format!("description = {hostile_text:?}")
        }
        Target::Name => {
            set_line(&mut text, "name", &toml_string(&hostile_text));
            format!("name = {hostile_text:?}")
        }
        Target::FileName => {
            file = format!("{}.toml", file_name(&mut rng));
            format!("case file {file:?}")
        }
        Target::DeckPath => {
            text.push_str(&format!(
                "\n[aero.deck]\nfile = {}\n",
                toml_string(&hostile_text)
            ));
            format!("aero.deck.file = {hostile_text:?}")
        }
        Target::HistoryPath => {
            command = *rng.pick(&["fit", "run --reference", "check --reference"]);
            let name = file_name(&mut rng);
            history = format!("{name}.csv");
            hostile_history = true;
            format!("history {name:?}.csv")
        }
        Target::OutFolder => {
            command = *rng.pick(&["run", "run-all", "theory --out", "sweep"]);
            out = file_name(&mut rng);
            format!("--out {out:?}")
        }
        Target::SweepDescription => {
            command = "sweep";
            format!("sweep description = {hostile_text:?}")
        }
    };
    let sweep_text = format!(
        "name = \"s\"\ndescription = {}\nbase = {}\n[[axes]]\npath = \"initial.alpha_deg\"\n\
         linspace = [1.0, 10.0, {}]\n",
        toml_string(if target == Target::SweepDescription {
            &hostile_text
        } else {
            "a sweep"
        }),
        toml_string(&file),
        rng.between(2, 12)
    );
    let mode = match rng.below(10) {
        0..=3 => Mode::AsItIs,
        4 => Mode::StdoutFull,
        5 => Mode::StderrFull,
        6 | 7 => Mode::FileSizeLimit(*rng.pick(&[1, 4, 10, 40, 200])),
        // Most runs take tens of milliseconds: the kill comes early.
        _ => Mode::KilledAfterMs(rng.between(1, 30) as u64),
    };
    Mutant {
        index,
        seed,
        source: source.file_name().unwrap().to_string_lossy().into_owned(),
        target,
        mode,
        command,
        case_text: text,
        sweep_text,
        file,
        history,
        hostile_history,
        out,
        description,
    }
}

/// Where a stream goes.
fn stream(full: bool) -> Stdio {
    if full {
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap()
            .into()
    } else {
        Stdio::piped()
    }
}

/// Runs the binary with `args` in `cwd` as `mode` says, killed after its
/// timeout (or after `mode`'s kill).
fn run_as(args: &[OsString], cwd: &Path, mode: Mode, timeout: Duration) -> Outcome {
    let bin = env!("CARGO_BIN_EXE_tricyclic-compare");
    let mut cmd = match mode {
        Mode::FileSizeLimit(blocks) => {
            let mut c = Command::new("sh");
            c.arg("-c")
                .arg(format!("ulimit -f {blocks}; exec \"$0\" \"$@\""))
                .arg(bin);
            c
        }
        _ => Command::new(bin),
    };
    cmd.args(args)
        .current_dir(cwd)
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .stdout(stream(mode == Mode::StdoutFull))
        .stderr(stream(mode == Mode::StderrFull));
    let start = Instant::now();
    let mut child = cmd.spawn().expect("the binary starts");
    let reader = |r: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut kept = Vec::new();
            if let Some(mut r) = r {
                let _ = r.read_to_end(&mut kept);
            }
            kept
        })
    };
    let out = reader(
        child
            .stdout
            .take()
            .map(|r| Box::new(r) as Box<dyn Read + Send>),
    );
    let err = reader(
        child
            .stderr
            .take()
            .map(|r| Box::new(r) as Box<dyn Read + Send>),
    );
    let kill_at = match mode {
        Mode::KilledAfterMs(ms) => Duration::from_millis(ms),
        _ => timeout,
    };
    let mut timed_out = false;
    let status = loop {
        match child.try_wait().expect("wait for the binary") {
            Some(status) => break Some(status),
            None if start.elapsed() >= kill_at => {
                let _ = child.kill();
                let status = child.wait().ok();
                timed_out = kill_at == timeout;
                break if timed_out { None } else { status };
            }
            None => std::thread::sleep(Duration::from_millis(2)),
        }
    };
    Outcome {
        status,
        timed_out,
        elapsed: start.elapsed(),
        stdout: out.join().unwrap_or_default(),
        stderr: err.join().unwrap_or_default(),
    }
}

/// The temporaries and lock files under `dir`.
fn leftovers(dir: &Path) -> Vec<String> {
    crate::common_fuzz::files_under(dir)
        .into_iter()
        .chain(dirs_under(dir))
        .filter_map(|p| {
            let name = p.file_name()?.to_string_lossy().into_owned();
            (name.ends_with(".tmp") || name == ".tricyclic-compare.lock")
                .then(|| p.strip_prefix(dir).unwrap_or(&p).display().to_string())
        })
        .collect()
}

/// Every folder under `dir`, recursively.
fn dirs_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                out.push(e.path());
                stack.push(e.path());
            }
        }
    }
    out
}

/// The problems of one run of `m` (as `mode` ran it), its output folder
/// `out` and its command `args`.
fn problems_of(m: &Mutant, mode: Mode, o: &Outcome, out: &Path, args: &[OsString]) -> Vec<String> {
    use std::os::unix::process::ExitStatusExt;
    let mut p = Vec::new();
    let killed = matches!(mode, Mode::KilledAfterMs(_));
    if o.timed_out {
        p.push("hang (timeout)".to_owned());
        return p;
    }
    let code = o.status.and_then(|s| s.code());
    if let Some(sig) = o.status.and_then(|s| s.signal())
        && !killed
    {
        p.push(format!("killed by signal {sig}"));
    }
    let err = o.stderr_text();
    if code == Some(101) || err.contains("panicked") {
        p.push("panic".to_owned());
    }
    match code {
        None | Some(0) | Some(1) => {}
        Some(3) if mode.fails_an_output() => {}
        Some(c) => p.push(format!("exit code {c}")),
    }
    let stderr_kept = mode != Mode::StderrFull;
    if stderr_kept && matches!(code, Some(1) | Some(3)) && err.trim().is_empty() {
        let verdict = m.command.starts_with("check") && o.stdout_text().contains("cases fail");
        if !verdict {
            p.push(format!("exit code {code:?} with nothing on stderr"));
        }
    }
    if stderr_kept && code == Some(3) && !err.contains(": cannot ") {
        p.push("exit code 3 without saying what could not be written".to_owned());
    }
    let hidden = hidden_in(&o.stdout);
    if !hidden.is_empty() {
        p.push(format!("stdout shows {hidden:?}"));
    }
    let hidden = hidden_in(&o.stderr);
    if !hidden.is_empty() {
        p.push(format!("stderr shows {hidden:?}"));
    }
    // A sweep's lines of what it wrote start with its folder.
    let sweep = m.command == "sweep";
    for line in err.lines() {
        if (!sweep && !line.starts_with("tricyclic-compare: "))
            || line.starts_with("tricyclic-compare: error: forged")
        {
            p.push(format!("a forged line on stderr: {:?}", head(line, 1)));
            break;
        }
    }
    if args.iter().any(|a| a == "--json") && code == Some(0) && mode == Mode::AsItIs {
        p.extend(json_lines_problems(&o.stdout_text()).into_iter().take(2));
    }
    for page in crate::common_fuzz::files_under(out)
        .into_iter()
        .filter(|f| f.extension().is_some_and(|e| e == "html"))
    {
        let hidden = hidden_in(&std::fs::read(&page).unwrap_or_default());
        if !hidden.is_empty() {
            p.push(format!("a page shows {hidden:?}"));
            break;
        }
    }
    if !killed {
        let left = leftovers(out);
        if !left.is_empty() {
            p.push(format!("left behind: {left:?}"));
        }
    }
    p
}

/// The command line of `m`'s command, in its folder.
fn args_of(m: &Mutant, dir: &Path) -> Vec<OsString> {
    let file: OsString = m.file.clone().into();
    let out: OsString = m.out.clone().into();
    let history: OsString = m.history.clone().into();
    let words: Vec<OsString> = match m.command {
        "theory" => vec!["theory".into(), file],
        "theory --json" => vec!["theory".into(), file, "--json".into()],
        "theory --out" => vec!["theory".into(), file, "--out".into(), out],
        "sixdof" => vec!["sixdof".into(), file],
        "run" => vec!["run".into(), file, "--out".into(), out],
        "run-all" => vec![
            "run-all".into(),
            "--cases".into(),
            dir.join("cases").into(),
            "--out".into(),
            out,
        ],
        "check" => vec!["check".into(), file],
        "sweep" => vec![
            "sweep".into(),
            "sweep.toml".into(),
            "--out".into(),
            out,
            "--threads".into(),
            "2".into(),
        ],
        "check --reference" => vec!["check".into(), file, "--reference".into(), history],
        "fit" if m.hostile_history => vec!["fit".into(), file, "--history".into(), history],
        "fit" => vec!["fit".into(), file],
        "run --reference" => vec![
            "run".into(),
            file,
            "--reference".into(),
            history,
            "--out".into(),
            out,
        ],
        other => panic!("no command {other}"),
    };
    words
}

/// Runs one mutant; its problems, with the mode each was found in, and
/// its (first) run's exit code (`None` when killed).
fn run_mutant(m: &Mutant, root: &Path, timeout: Duration) -> (Vec<String>, Option<i32>) {
    let dir = root.join(format!("m{:05}", m.index));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("cases")).unwrap();
    std::fs::write(dir.join(&m.file), &m.case_text).unwrap();
    std::fs::write(dir.join("sweep.toml"), &m.sweep_text).unwrap();
    std::fs::write(dir.join("cases").join("case.toml"), &m.case_text).unwrap();
    // A real history, but under a hostile name half the time not there.
    if !m.hostile_history || m.index.is_multiple_of(2) {
        let text = "t_s,alpha_deg,beta_deg\n0,1,0\n0.05,0.9,0.2\n0.1,0.7,0.3\n0.15,0.5,0.3\n\
                    0.2,0.3,0.2\n0.25,0.1,0.1\n0.3,0,0\n";
        std::fs::write(dir.join(&m.history), text).unwrap();
    }
    let out = dir.join(&m.out);
    let args = args_of(m, &dir);
    let o = run_as(&args, &dir, m.mode, timeout);
    let mut problems: Vec<String> = problems_of(m, m.mode, &o, &out, &args)
        .into_iter()
        .map(|p| format!("{}: {p}", m.mode.class()))
        .collect();
    if matches!(m.mode, Mode::KilledAfterMs(_)) {
        // Run again: it must finish as an untouched run would, and leave
        // nothing of the killed one behind.
        // (A sweep finishes what its journal holds.)
        let mut args = args.clone();
        if m.command == "sweep" {
            args.push("--resume".into());
        }
        let again = run_as(&args, &dir, Mode::AsItIs, timeout);
        problems.extend(
            problems_of(m, Mode::AsItIs, &again, &out, &args)
                .into_iter()
                .map(|p| format!("the run after the kill: {p}")),
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
    (problems, o.code())
}

#[test]
fn hostile_text_and_failing_outputs_never_reach_the_terminal_raw_nor_crash() {
    let n = mutants("TEXT_FUZZ_CASES", 40, 300);
    let base_seed = seed_from_env("TEXT_FUZZ_SEED", 0x7E47);
    let only = crate::common_fuzz::only_from_env("TEXT_FUZZ_ONLY");
    let timeout = Duration::from_secs(60);
    let mut cases: Vec<PathBuf> = std::fs::read_dir(repo().join("cases"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    cases.sort();
    let root = std::env::temp_dir().join(format!("compare-text-fuzz-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    let next = AtomicUsize::new(0);
    // (target, mode class) -> tried, failed, and exit codes 0, 1, 3 and
    // none (killed); the failures in words.
    let tally: Mutex<BTreeMap<(String, &str), [usize; 6]>> = Mutex::new(BTreeMap::new());
    let failures: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let start = Instant::now();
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
                    let m = make_mutant(k, base_seed, &cases);
                    let (problems, code) = run_mutant(&m, &root, timeout);
                    let class = (format!("{:?}", m.target), m.mode.class());
                    {
                        let mut t = tally.lock().unwrap();
                        let entry = t.entry(class).or_default();
                        entry[0] += 1;
                        entry[1] += usize::from(!problems.is_empty());
                        match code {
                            Some(0) => entry[2] += 1,
                            Some(1) => entry[3] += 1,
                            Some(3) => entry[4] += 1,
                            _ => entry[5] += 1,
                        }
                    }
                    if !problems.is_empty() {
                        failures.lock().unwrap().push(format!(
                            "mutant {k} (seed {:#018x}) from {}: {} [{}, {:?}]: {}",
                            m.seed,
                            m.source,
                            m.description,
                            m.command,
                            m.mode,
                            problems.join(" | ")
                        ));
                    }
                }
            });
        }
    });
    let _ = std::fs::remove_dir_all(&root);
    let tally = tally.into_inner().unwrap();
    let mut report = format!(
        "text fuzz: {n} mutants (seed {base_seed:#x}) in {:.1} s; by class:\n  \
         {:<16} {:<20} tried failed exit-0 exit-1 exit-3 killed\n",
        start.elapsed().as_secs_f64(),
        "target",
        "output"
    );
    for ((target, mode), [tried, failed, ok, one, three, killed]) in &tally {
        report += &format!(
            "  {target:<16} {mode:<20} {tried:5} {failed:6} {ok:6} {one:6} {three:6} {killed:6}\n"
        );
    }
    eprintln!("{report}");
    let mut failures = failures.into_inner().unwrap();
    failures.sort();
    assert!(failures.is_empty(), "{report}\n{}", failures.join("\n"));
}
