//! Outputs that cannot be written, and `merge` into its own shard: a
//! stderr or stdout that fails (`/dev/full`) and a file-size limit
//! (`ulimit -f`) end with a message where one can still be written and
//! the exit code of an output not written (3), never a panic or a signal,
//! and leave no temporary behind; `merge` refuses an output folder that is
//! one of its shards (or inside one), and says each reason of a failure
//! once.

use crate::common::{bin, case, refused, run, s, scratch, stderr, sweep};
use std::fs::{File, OpenOptions};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The exit code of an output that could not be written
/// (docs/reference/command-line.md).
const OUTPUT_FAILED: i32 = 3;

/// `/dev/full`, opened for writing: every write fails with ENOSPC.
fn full() -> File {
    OpenOptions::new().write(true).open("/dev/full").unwrap()
}

/// Asserts that `o` ended by itself (no signal) and without a panic.
fn no_panic_nor_signal(o: &Output) {
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(
        o.status.signal(),
        None,
        "killed by a signal: {:?}",
        o.status
    );
    assert_ne!(o.status.code(), Some(101), "a panic: {}", stderr(o));
    assert!(!stderr(o).contains("panicked"), "{}", stderr(o));
}

/// The binary with `args` under `sh -c 'ulimit -f BLOCKS; exec ...'`: a
/// file-size limit of `blocks` 512-byte blocks.
fn limited(blocks: u32, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -f {blocks}; exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_tricyclic-compare"))
        .args(args)
        .output()
        .expect("sh runs")
}

/// Every entry under `dir` (recursively) that is a temporary of the
/// tool's writers (`.NAME.PID.N.tmp`) or its lock file.
fn leftovers(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            let name = e.file_name().to_string_lossy().into_owned();
            if name.ends_with(".tmp") || name == ".tricyclic-compare.lock" {
                found.push(p.clone());
            }
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                stack.push(p);
            }
        }
    }
    found
}

#[test]
fn stderr_to_dev_full_gives_no_panic_and_the_output_exit_code() {
    let dir = scratch("stderr-full");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "name = \"bad\"\n[vehicle]\nix = -1.0\n").unwrap();
    let out = dir.join("out");
    for args in [
        vec!["run", s(&bad), "--out", s(&out)],
        vec!["theory", s(&bad)],
        vec!["check", s(&bad)],
        vec!["run", "/nonexistent/case.toml", "--out", s(&out)],
        vec!["no-such-command"],
    ] {
        let o = bin().args(&args).stderr(full()).output().unwrap();
        no_panic_nor_signal(&o);
        assert_eq!(
            o.status.code(),
            Some(OUTPUT_FAILED),
            "{args:?}: the error could not be said, and the code says so"
        );
    }
    // Nothing to say on stderr: nothing lost, the run's own code.
    let good = case("vaughn1968_tricyclic.toml");
    let o = bin()
        .args(["run", s(&good), "--out", s(&out)])
        .stdout(Stdio::null())
        .stderr(full())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn stdout_to_dev_full_is_an_error_naming_stdout() {
    let good = case("vaughn1968_tricyclic.toml");
    for args in [
        vec!["theory", s(&good)],
        vec!["theory", s(&good), "--json"],
        vec!["check", s(&good)],
        vec!["--help"],
    ] {
        let o = bin().args(&args).stdout(full()).output().unwrap();
        no_panic_nor_signal(&o);
        assert_eq!(o.status.code(), Some(OUTPUT_FAILED), "{args:?}");
        let err = stderr(&o);
        assert!(
            err.starts_with("tricyclic-compare: error: stdout: cannot write: "),
            "{args:?}: {err}"
        );
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

#[test]
fn a_closed_stdout_still_ends_quietly() {
    let good = case("vaughn1968_tricyclic.toml");
    let mut child = bin()
        .args(["check", s(&good), s(&good), s(&good)])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The reader goes away before the first line.
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    no_panic_nor_signal(&o);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
}

#[test]
fn a_file_size_limit_names_the_file_and_leaves_no_temporary() {
    let dir = scratch("ulimit");
    let out = dir.join("run");
    let good = case("vaughn1968_tricyclic.toml");
    // 10 blocks of 512 bytes: less than a case's summary.json.
    let o = limited(10, &["run", s(&good), "--out", s(&out)]);
    no_panic_nor_signal(&o);
    assert_eq!(o.status.code(), Some(OUTPUT_FAILED), "{}", stderr(&o));
    let err = stderr(&o);
    let file = out.join("vaughn1968-tricyclic").join("summary.json");
    assert!(
        err.contains(&format!("{}: cannot write: ", file.display())),
        "the message names the file: {err}"
    );
    assert!(err.contains("(os error 27)"), "EFBIG, in words: {err}");
    assert_eq!(leftovers(&out), Vec::<PathBuf>::new());
    // What the limit stopped is written in full once there is room.
    let o = run(&["run", s(&good), "--out", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(file.exists());

    // A sweep: stopped at sweep.json (1 block), at its journal (6 blocks),
    // or at points.csv (16 blocks), whichever the limit reaches first.
    let sweep_file = dir.join("small.toml");
    std::fs::write(
        &sweep_file,
        format!(
            "name = \"small\"\nbase = {:?}\n[[axes]]\npath = \"initial.alpha_deg\"\n\
             linspace = [1.0, 20.0, 6]\n",
            case("vaughn1968_epicyclic_nogravity.toml")
                .display()
                .to_string()
        ),
    )
    .unwrap();
    let whole = dir.join("whole");
    assert!(sweep(&sweep_file, &whole, &[]).status.success());
    for (blocks, file) in [
        (1, "sweep.json"),
        (6, "points.journal.csv"),
        (16, "points.csv"),
    ] {
        let out = dir.join(format!("sweep-{blocks}"));
        let o = limited(blocks, &["sweep", s(&sweep_file), "--out", s(&out)]);
        no_panic_nor_signal(&o);
        assert_eq!(o.status.code(), Some(OUTPUT_FAILED), "{}", stderr(&o));
        let err = stderr(&o);
        assert!(
            err.contains(&format!("{}: cannot write", out.join(file).display())),
            "{blocks} blocks: the message names {file}: {err}"
        );
        assert_eq!(leftovers(&out), Vec::<PathBuf>::new(), "{blocks} blocks");
        if file == "points.journal.csv" {
            assert!(err.contains("--resume finishes the sweep"), "{err}");
        }
        // The journal the limit stopped is finished by --resume, to the
        // points of the sweep that was never stopped.
        if out.join("points.journal.csv").exists() {
            let o = sweep(&sweep_file, &out, &["--resume"]);
            assert!(o.status.success(), "{}", stderr(&o));
            assert_eq!(
                std::fs::read(out.join("points.csv")).unwrap(),
                std::fs::read(whole.join("points.csv")).unwrap()
            );
        }
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// Two shards of a small sweep in `dir/s0` and `dir/s1`.
fn shards(dir: &Path) -> (PathBuf, PathBuf) {
    let file = dir.join("grid.toml");
    std::fs::write(
        &file,
        format!(
            "name = \"grid\"\nbase = {:?}\n[[axes]]\npath = \"initial.alpha_deg\"\n\
             values = [1.0, 2.0, 3.0]\n",
            case("vaughn1968_epicyclic_nogravity.toml")
                .display()
                .to_string()
        ),
    )
    .unwrap();
    let (s0, s1) = (dir.join("s0"), dir.join("s1"));
    for (k, out) in [("0/2", &s0), ("1/2", &s1)] {
        let o = sweep(&file, out, &["--shard", k]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    (s0, s1)
}

/// The files of a shard folder, by name, with their bytes.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let bytes = std::fs::read(e.path()).unwrap_or_default();
            (e.file_name().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    files.sort();
    files
}

#[test]
fn merge_into_one_of_its_shards_is_refused_naming_both() {
    let dir = scratch("merge-into-shard");
    let (s0, s1) = shards(&dir);
    let before = contents(&s0);
    let link = dir.join("link-to-s0");
    std::os::unix::fs::symlink(&s0, &link).unwrap();
    let inside = s0.join("merged");
    let dotted = dir.join("s1/../s0");
    for (out, place) in [
        (&s0, "is the shard"),
        (&dotted, "is the shard"),
        (&link, "is the shard"),
        (&inside, "is inside the shard"),
    ] {
        let o = run(&["merge", s(&s0), s(&s1), "--out", s(out)]);
        let err = refused(&o, &[&format!("--out {}", out.display()), place, s(&s0)]);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert_eq!(contents(&s0), before, "the shard is left as it was");
        assert!(!inside.exists());
    }
    // Beside the shards, the merge goes through.
    let o = run(&["merge", s(&s0), s(&s1), "--out", s(&dir.join("merged"))]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn merge_of_a_shard_without_sweep_json_says_its_reason_once() {
    let dir = scratch("merge-no-info");
    let (s0, s1) = (dir.join("s0"), dir.join("s1"));
    std::fs::create_dir_all(&s0).unwrap();
    std::fs::create_dir_all(&s1).unwrap();
    let o = run(&["merge", s(&s0), s(&s1), "--out", s(&dir.join("m"))]);
    let err = refused(
        &o,
        &[&format!("{}: cannot read", s0.join("sweep.json").display())],
    );
    let reason = std::io::Error::from_raw_os_error(2).to_string();
    assert_eq!(err.matches(&reason).count(), 1, "said once: {err}");
    std::fs::remove_dir_all(dir).unwrap();
}
