//! The file system as a hostile user leaves it: inputs that are not regular
//! files or are far too large, text that is not UTF-8, files and symlinks
//! where a result folder goes, temporaries of killed processes, names at
//! the length limit, figures that cannot be drawn, and writers that run at
//! once into one folder. Each test failed on the code before these rules
//! and names the rule it checks.

use crate::common::s;
use crate::common::{bin, case, refused, run, scratch, stderr, sweep};
use std::path::{Path, PathBuf};
use std::process::{Child, Output, Stdio};
use std::time::{Duration, Instant};

/// `child`'s output, or a failure when it runs past `limit` (it is killed).
fn finish_within(mut child: Child, limit: Duration, what: &str) -> Output {
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Runs the binary with `args`, failing the test if it does not finish in
/// 20 s.
fn run_bounded(args: &[&str]) -> Output {
    let child = bin()
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    finish_within(child, Duration::from_secs(20), &args.join(" "))
}

/// A FIFO at `path` (by `mkfifo`, which every Linux has).
fn fifo(path: &Path) {
    let ok = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap();
    assert!(ok.success());
}

#[test]
fn a_fifo_as_a_case_history_or_sweep_file_is_refused_without_blocking() {
    let dir = scratch("hostile-fifo");
    let pipe = dir.join("pipe.toml");
    fifo(&pipe);
    let tricyclic = case("vaughn1968_tricyclic.toml");
    for args in [
        vec!["theory", s(&pipe)],
        vec!["fit", s(&tricyclic), "--history", s(&pipe)],
        vec!["sweep", s(&pipe), "--out", s(&dir)],
    ] {
        let o = run_bounded(&args);
        refused(&o, &[s(&pipe), "not a regular file (it is a FIFO)"]);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn dev_zero_as_a_case_history_or_sweep_file_is_refused_without_reading_it() {
    let zero = Path::new("/dev/zero");
    let tricyclic = case("vaughn1968_tricyclic.toml");
    let dir = scratch("hostile-zero");
    for args in [
        vec!["theory", "/dev/zero"],
        vec!["fit", s(&tricyclic), "--history", "/dev/zero"],
        vec!["sweep", "/dev/zero", "--out", s(&dir)],
    ] {
        let o = run_bounded(&args);
        refused(&o, &[s(zero), "not a regular file (it is a device)"]);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_case_file_over_one_mebibyte_is_refused_naming_the_limit() {
    let dir = scratch("hostile-large");
    let file = dir.join("large.toml");
    let mut text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    while text.len() <= 1 << 20 {
        text.push_str("# padding padding padding padding padding padding padding\n");
    }
    std::fs::write(&file, text).unwrap();
    let o = run(&["theory", s(&file)]);
    refused(
        &o,
        &[s(&file), "larger than the 1 MiB limit for a case file"],
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_latin1_history_is_refused_at_its_line_and_column() {
    let dir = scratch("hostile-latin1");
    let file = dir.join("h.csv");
    std::fs::write(&file, b"t_s,alpha_deg,beta_deg\n0,1,0\n0.1,0.5\xe9,0\n").unwrap();
    let o = run(&[
        "fit",
        s(&case("vaughn1968_tricyclic.toml")),
        "--history",
        s(&file),
    ]);
    let e = refused(
        &o,
        &[&format!("{}:3: column alpha_deg: not UTF-8", s(&file))],
    );
    assert!(!e.contains("header's 0 fields"), "{e}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_history_naming_a_column_twice_or_one_column_for_two_angles_is_refused() {
    let dir = scratch("hostile-columns");
    let file = dir.join("h.csv");
    std::fs::write(
        &file,
        "t_s,alpha_deg,beta_deg,alpha_deg\n0,1,0,2\n0.1,0.5,0,3\n",
    )
    .unwrap();
    let tricyclic = case("vaughn1968_tricyclic.toml");
    let o = run(&["fit", s(&tricyclic), "--history", s(&file)]);
    refused(
        &o,
        &[
            &format!("{}:1:", s(&file)),
            "\"alpha_deg\" twice (fields 2 and 4)",
        ],
    );
    std::fs::write(&file, "t_s,alpha_deg,beta_deg\n0,1,0\n0.1,0.5,0\n").unwrap();
    let o = run(&[
        "fit",
        s(&tricyclic),
        "--history",
        s(&file),
        "--alpha-column",
        "beta_deg",
        "--beta-column",
        "beta_deg",
    ]);
    refused(
        &o,
        &["--alpha-column and --beta-column both name column \"beta_deg\""],
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// A sweep file over the Table I case with `rest` after its name and base.
fn sweep_with(dir: &Path, rest: &str) -> PathBuf {
    let file = dir.join("s.toml");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    std::fs::write(
        &file,
        format!(
            "name = \"s\"\nbase = {:?}\n{rest}",
            base.display().to_string()
        ),
    )
    .unwrap();
    file
}

#[test]
fn sweep_ranges_of_the_wrong_shape_and_unused_sampling_are_refused() {
    let dir = scratch("hostile-spec");
    let out = dir.join("out");
    for (rest, needle) in [
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 2.0, 3, 4]\n",
            "axis `initial.alpha_deg`: linspace must be [start, stop, num], got 4 values",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 2.0]\n",
            "linspace must be [start, stop, num], got 2 values",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nlogspace = [1.0, 2.0, 3.5]\n",
            "logspace num must be a whole number >= 1, got 3.5",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nrandom = [1.0, \"x\"]\n",
            "random high must be a number, got \"x\"",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0, 2.0]\n\
             [sampling]\nnum = 10\nseed = 1\n",
            "line 6: [sampling] is given but no axis is random or latin",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0]\n\
             [[axes]]\npath = \"initial.alpha_deg\"\nvalues = [2.0]\n",
            "line 7: axis `initial.alpha_deg` is given twice",
        ),
    ] {
        let file = sweep_with(&dir, rest);
        let o = sweep(&file, &out, &[]);
        let e = refused(&o, &[s(&file), needle]);
        assert!(!e.contains("tuple"), "{e}");
        assert!(!out.join("points.csv").exists());
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn sweep_file_parse_errors_name_the_line_and_key_and_no_rust_type() {
    let dir = scratch("hostile-sweep-parse");
    let out = dir.join("out");
    let file = sweep_with(
        &dir,
        "[[axes]]\npath = \"initial.alpha_deg\"\npath = \"initial.beta_deg\"\nvalues = [1.0]\n",
    );
    let o = sweep(&file, &out, &[]);
    refused(&o, &[s(&file), "line 5", "duplicate key"]);
    // A case whose table is a number: no `struct InitialSection`.
    let case_file = dir.join("c.toml");
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    let start = text.find("[initial]").unwrap();
    let end = start + text[start..].find("\n[run]").unwrap();
    let broken = format!("initial = 5\n{}{}", &text[..start], &text[end..]);
    std::fs::write(&case_file, broken).unwrap();
    let o = run(&["theory", s(&case_file)]);
    let e = refused(&o, &[s(&case_file), "line 1", "expected a table"]);
    assert!(!e.contains("struct"), "{e}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_file_or_symlink_where_a_case_folder_goes_is_refused_and_left_alone() {
    let dir = scratch("hostile-tree");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let case_dir = out.join("vaughn1968-tricyclic");
    std::fs::write(&case_dir, "mine").unwrap();
    let tricyclic = case("vaughn1968_tricyclic.toml");
    for _ in 0..2 {
        let o = run(&["run", s(&tricyclic), "--out", s(&out)]);
        refused(&o, &[s(&case_dir), "a file is there"]);
        assert_eq!(std::fs::read_to_string(&case_dir).unwrap(), "mine");
    }
    // A symlink to a tree of someone else's: neither followed nor copied.
    std::fs::remove_file(&case_dir).unwrap();
    let elsewhere = dir.join("elsewhere");
    std::fs::create_dir_all(elsewhere.join("deep")).unwrap();
    std::fs::write(elsewhere.join("deep/file"), "theirs").unwrap();
    std::os::unix::fs::symlink(&elsewhere, &case_dir).unwrap();
    let o = run(&["run", s(&tricyclic), "--out", s(&out)]);
    refused(&o, &[s(&case_dir), "a symlink is there"]);
    assert!(std::fs::symlink_metadata(&case_dir).unwrap().is_symlink());
    let theirs: Vec<_> = std::fs::read_dir(&elsewhere).unwrap().collect();
    assert_eq!(theirs.len(), 1, "nothing written into the symlink's target");
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["vaughn1968-tricyclic"], "no temporary is left");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_symlink_inside_a_case_folder_is_kept_as_a_symlink() {
    let dir = scratch("hostile-inner-link");
    let out = dir.join("out");
    let tricyclic = case("vaughn1968_tricyclic.toml");
    let args = ["run", s(&tricyclic), "--out", s(&out), "--t-end", "0.2"];
    assert!(run(&args).status.success());
    let elsewhere = dir.join("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    std::fs::write(elsewhere.join("big"), "theirs").unwrap();
    let link = out.join("vaughn1968-tricyclic/notes");
    std::os::unix::fs::symlink(&elsewhere, &link).unwrap();
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
    assert_eq!(std::fs::read_link(&link).unwrap(), elsewhere);
    std::fs::remove_dir_all(dir).unwrap();
}

/// The id of a process that has ended.
fn dead_pid() -> u32 {
    let mut child = std::process::Command::new("true").spawn().unwrap();
    let pid = child.id();
    child.wait().unwrap();
    pid
}

#[test]
fn temporaries_of_dead_processes_are_removed_by_the_next_write() {
    let dir = scratch("hostile-stale");
    let csv = dir.join("h.csv");
    let stale = dir.join(format!(".h.csv.{}.0.tmp", dead_pid()));
    std::fs::write(&stale, "a killed sixdof --csv's partial history").unwrap();
    let o = run(&[
        "sixdof",
        s(&case("vaughn1968_tricyclic.toml")),
        "--csv",
        s(&csv),
        "--t-end",
        "0.1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(csv.is_file());
    assert!(!stale.exists(), "the dead process's temporary is removed");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_case_name_of_245_characters_is_written() {
    let dir = scratch("hostile-long-name");
    let name = "n".repeat(245);
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    let text = text.replacen(
        "name = \"vaughn1968-tricyclic\"",
        &format!("name = \"{name}\""),
        1,
    );
    let file = dir.join("long.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("out");
    let o = run(&["run", s(&file), "--out", s(&out), "--t-end", "0.2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join(&name).join("summary.json").is_file());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn arms_at_a_huge_time_gets_a_short_default_file_name() {
    let dir = scratch("hostile-arms");
    let o = bin()
        .current_dir(&dir)
        .args([
            "arms",
            s(&case("vaughn1968_tricyclic.toml")),
            "--at",
            "1e300",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let printed = String::from_utf8_lossy(&o.stdout);
    let name = printed.lines().next().unwrap_or_default();
    assert!(name.len() < 60, "{name}");
    assert!(!name.contains("0000000000"), "{name}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_figure_that_cannot_be_drawn_costs_no_data() {
    let dir = scratch("hostile-figure");
    // The shell with a huge Magnus moment: a motion growing past what any
    // figure shows, which the comparison still computes.
    let text = std::fs::read_to_string(case("spin_stabilised_shell.toml")).unwrap();
    let start = text.find("\ncm_pbeta = ").unwrap() + 1;
    let end = start + text[start..].find('\n').unwrap();
    let file = dir.join("shell.toml");
    std::fs::write(
        &file,
        format!("{}cm_pbeta = 100.0{}", &text[..start], &text[end..]),
    )
    .unwrap();
    let out = dir.join("out");
    let o = run(&["run", s(&file), "--out", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("not drawn"), "{}", stderr(&o));
    let case_dir = out.join("spin-stabilised-shell");
    for f in ["summary.json", "history.csv"] {
        assert!(case_dir.join(f).is_file(), "{f} is written");
    }
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 2, "the case's row: {summary}");
    // A figure that was drawn before is not left stale beside new data.
    std::fs::write(case_dir.join("alpha_beta.svg"), "<svg/>").unwrap();
    assert!(run(&["run", s(&file), "--out", s(&out)]).status.success());
    assert!(!case_dir.join("alpha_beta.svg").exists());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_all_keeps_the_row_of_a_failed_case_in_every_table() {
    let dir = scratch("hostile-rows");
    let cases = dir.join("cases");
    std::fs::create_dir_all(&cases).unwrap();
    std::fs::copy(case("vaughn1968_tricyclic.toml"), cases.join("a.toml")).unwrap();
    std::fs::write(cases.join("b.toml"), "name = 3\n").unwrap();
    let readme = dir.join("README.md");
    std::fs::write(
        &readme,
        "# x\n<!-- results table: generated by `tricyclic-compare run-all --readme README.md` -->\n\
         <!-- end of results table -->\n",
    )
    .unwrap();
    let out = dir.join("out");
    let o = run(&[
        "run-all",
        "--cases",
        s(&cases),
        "--out",
        s(&out),
        "--readme",
        s(&readme),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    for table in [out.join("summary.md"), readme] {
        let text = std::fs::read_to_string(&table).unwrap();
        assert!(text.contains("| vaughn1968-tricyclic |"), "{text}");
        assert!(
            text.contains(&format!("| {} | not compared: ", s(&cases.join("b.toml")))),
            "{}: {text}",
            table.display()
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_run_whose_only_case_fails_writes_no_summary_csv() {
    let dir = scratch("hostile-empty-summary");
    let file = dir.join("bad.toml");
    std::fs::write(&file, "name = 3\n").unwrap();
    let out = dir.join("out");
    let o = run(&["run", s(&file), "--out", s(&out)]);
    refused(&o, &[s(&file)]);
    assert!(!out.join("summary.csv").exists());
    std::fs::remove_dir_all(dir).unwrap();
}

/// The bundled case files, as many as `n`.
fn some_cases(n: usize) -> Vec<PathBuf> {
    let mut all: Vec<PathBuf> = std::fs::read_dir(case(""))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    all.sort();
    all.truncate(n);
    all
}

#[test]
fn concurrent_runs_into_one_folder_lose_no_summary_row() {
    let dir = scratch("hostile-concurrent-runs");
    let out = dir.join("out");
    // Every bundled case at once: on the code before the locks, 16 runs
    // lost 4 or 5 rows in each of 3 trials.
    let cases = some_cases(16);
    let children: Vec<Child> = cases
        .iter()
        .map(|c| {
            bin()
                .args(["run", s(c), "--out", s(&out), "--t-end", "0.3"])
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for child in children {
        let o = finish_within(child, Duration::from_secs(120), "run");
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(
        summary.lines().count(),
        1 + cases.len(),
        "one row per case: {summary}"
    );
    assert!(!out.join(".tricyclic-compare.lock").exists());
    std::fs::remove_dir_all(dir).unwrap();
}

/// A sweep of 200 points of 3 s runs: long enough to be caught running.
fn slow_sweep(dir: &Path, name: &str) -> PathBuf {
    let file = dir.join(format!("{name}.toml"));
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    std::fs::write(
        &file,
        format!(
            "name = \"{name}\"\nbase = {:?}\n[[axes]]\npath = \"initial.alpha_deg\"\n\
             linspace = [1.0, 30.0, 200]\n[[axes]]\npath = \"run.t_end_s\"\nvalues = [3.0]\n",
            base.display().to_string()
        ),
    )
    .unwrap();
    file
}

/// Waits until `file` exists (the first sweep has started writing).
fn wait_for(file: &Path) {
    let start = Instant::now();
    while !file.exists() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{} never came",
            file.display()
        );
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn a_second_sweep_into_a_busy_folder_is_refused_naming_the_holder() {
    let dir = scratch("hostile-sweep-lock");
    let out = dir.join("out");
    let first_file = slow_sweep(&dir, "first");
    let second_file = slow_sweep(&dir, "second");
    let mut first = bin()
        .args(["sweep", s(&first_file), "--out", s(&out), "--threads", "1"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_for(&out.join("points.journal.csv"));
    for (file, resume) in [
        (&first_file, true),
        (&second_file, true),
        (&second_file, false),
    ] {
        let mut args = vec!["sweep", s(file), "--out", s(&out)];
        if resume {
            args.push("--resume");
        }
        let o = run(&args);
        refused(
            &o,
            &[s(&out), &format!("process {}", first.id()), "sweep first"],
        );
    }
    // Killed, the first loses its lock, and a resume takes over.
    first.kill().unwrap();
    first.wait().unwrap();
    let info = std::fs::read_to_string(out.join("sweep.json")).unwrap();
    assert!(info.contains("\"name\": \"first\""), "{info}");
    let o = run(&["sweep", s(&second_file), "--out", s(&out), "--resume"]);
    let e = refused(&o, &["--resume of another sweep"]);
    assert!(!e.contains("is writing into this folder"), "{e}");
    std::fs::remove_dir_all(dir).unwrap();
}
