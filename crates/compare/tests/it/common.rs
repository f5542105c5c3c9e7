//! Helpers shared by the command-line tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tricyclic-compare"))
}

/// A bundled case file.
pub fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(name)
}

/// Runs the binary with `args`.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

/// An empty scratch directory unique to this process and `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("compare-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `command CASE --csv FILE --t-end T --dt DT` and returns the CSV's
/// header line and its rows as numbers.
pub fn history(command: &str, case_file: &str, t_end: &str, dt: &str) -> (String, Vec<Vec<f64>>) {
    let dir = scratch(&format!("{command}-history"));
    let csv = dir.join("history.csv");
    let out = run(&[
        command,
        case(case_file).to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--t-end",
        t_end,
        "--dt",
        dt,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    std::fs::remove_dir_all(dir).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_owned();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Runs `sweep FILE --out OUT EXTRA...`.
pub fn sweep(file: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

/// What a command printed on stdout.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// What a command printed on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts a clean error: exit code 1 (not an abort or a panic) and one
/// error message, containing every one of `needles`; returns the message.
pub fn refused(o: &Output, needles: &[&str]) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(1), "not a clean error: {err}");
    assert!(
        err.starts_with("tricyclic-compare: error: "),
        "not an error message: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "`{n}` not in: {err}");
    }
    err
}

/// The error of the case `text` as the file `cases/x.toml`, without the line
/// it names, after checking that line: it must give the field the error
/// blames (`key =` of the field's last part), so that the tables of
/// expected messages need no line numbers.
pub fn case_error_without_line(text: &str) -> String {
    let e = case::ValidCase::parse(text, Path::new("cases/x.toml")).unwrap_err();
    if let Some(n) = e.line {
        let field = e.error.field().expect("a line only for a field");
        let key = field.split('[').next().unwrap().rsplit('.').next().unwrap();
        let line = text.lines().nth(n - 1).unwrap_or_default();
        assert!(
            line.trim_start().starts_with(key) || line.contains(&format!("{key} =")),
            "line {n} (`{line}`) does not give {field}"
        );
    }
    format!("{}: {}", e.path.display(), e.error)
}

/// A path as the `&str` an argument list takes (the tests' paths are UTF-8).
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A bundled case with textual replacements (each must match once at
/// least), written as `dir/file`.
pub fn variant(dir: &Path, file: &str, from: &str, edits: &[(&str, &str)]) -> PathBuf {
    let mut text = std::fs::read_to_string(case(from)).unwrap();
    for (a, b) in edits {
        assert!(text.contains(a), "{from} has no {a:?}");
        text = text.replacen(a, b, 1);
    }
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    path
}
