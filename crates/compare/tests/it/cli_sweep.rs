//! `tricyclic-compare sweep` and `merge`: point order whatever the threads,
//! resuming a killed sweep, shards merging to the unsharded file, failed
//! points recorded, and bad sweep files refused before any run.

use crate::common::{bin, case, run, scratch, sweep};
use std::path::{Path, PathBuf};

/// Writes a sweep file over the epicyclic Table I case with `axes`.
fn sweep_file(dir: &Path, name: &str, axes: &str) -> PathBuf {
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let file = dir.join(format!("{name}.toml"));
    let text = format!(
        "name = \"{name}\"\nbase = {:?}\n{axes}\n",
        base.display().to_string()
    );
    std::fs::write(&file, text).unwrap();
    file
}

const GRID: &str = "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 20.0, 8]\n\
                    [[axes]]\npath = \"aero.cm_alpha3\"\nvalues = [0.0, -50.0, -100.0]\n";

fn points(dir: &Path) -> Vec<u8> {
    std::fs::read(dir.join("points.csv")).unwrap()
}

#[test]
fn points_are_in_order_and_identical_whatever_the_threads() {
    let dir = scratch("sweep-threads");
    let file = sweep_file(&dir, "grid", GRID);
    for (out, threads) in [("one", "1"), ("two", "2"), ("four", "4")] {
        let o = sweep(&file, &dir.join(out), &["--threads", threads]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let one = points(&dir.join("one"));
    assert_eq!(one, points(&dir.join("two")));
    assert_eq!(one, points(&dir.join("four")));
    let text = String::from_utf8(one).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("index,initial.alpha_deg,aero.cm_alpha3,exact_rel_max,"));
    assert_eq!(lines.len(), 1 + 24);
    for (k, line) in lines[1..].iter().enumerate() {
        assert!(line.starts_with(&format!("{k},")), "row {k}: {line}");
        assert!(line.ends_with(",ok,"), "row {k} failed: {line}");
    }
    // The last axis varies fastest.
    assert!(lines[1].starts_with("0,1,0,") && lines[2].starts_with("1,1,-50,"));
    // The two-axis map is drawn.
    assert!(dir.join("one/rel_max_map.svg").exists());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_killed_sweep_resumes_to_the_same_points() {
    let dir = scratch("sweep-kill");
    // 3 s runs of 60 points: long enough to kill part-way.
    let axes = "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 30.0, 60]\n\
                [[axes]]\npath = \"run.t_end_s\"\nvalues = [3.0]\n";
    let file = sweep_file(&dir, "kill", axes);
    let whole = dir.join("whole");
    assert!(sweep(&file, &whole, &["--threads", "1"]).status.success());

    let cut = dir.join("cut");
    let mut child = bin()
        .args([
            "sweep",
            file.to_str().unwrap(),
            "--out",
            cut.to_str().unwrap(),
            "--threads",
            "1",
        ])
        .spawn()
        .unwrap();
    let journal = cut.join("points.journal.csv");
    let start = std::time::Instant::now();
    // Kill once a few rows are journaled (or give up waiting after 20 s).
    while std::fs::read_to_string(&journal).map_or(0, |t| t.lines().count()) < 5 {
        if start.elapsed() > std::time::Duration::from_secs(20)
            || child.try_wait().unwrap().is_some()
        {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let killed = child.try_wait().unwrap().is_none();
    child.kill().ok();
    child.wait().unwrap();
    assert!(killed, "the sweep finished before it could be killed");
    let journaled = std::fs::read_to_string(&journal).unwrap().lines().count();
    assert!(
        (5..60).contains(&journaled),
        "{journaled} rows journaled at the kill"
    );
    assert!(
        !cut.join("points.csv").exists(),
        "points.csv exists before the sweep finished"
    );
    // Without --resume the interrupted sweep is protected.
    let o = sweep(&file, &cut, &[]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("give --resume"));
    let o = sweep(&file, &cut, &["--resume", "--threads", "2"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(points(&whole), points(&cut), "the resumed sweep differs");
    assert!(!journal.exists());
    // Resuming a finished sweep keeps its points.
    let o = sweep(&file, &cut, &["--resume"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(points(&whole), points(&cut));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn shards_merge_to_the_unsharded_points() {
    let dir = scratch("sweep-shards");
    let file = sweep_file(&dir, "grid", GRID);
    assert!(sweep(&file, &dir.join("whole"), &[]).status.success());
    let mut shards = Vec::new();
    for k in 0..3 {
        let out = dir.join(format!("shard{k}"));
        let o = sweep(&file, &out, &["--shard", &format!("{k}/3")]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        shards.push(out.to_str().unwrap().to_owned());
    }
    let merged = dir.join("merged");
    let mut args = vec!["merge".to_owned()];
    args.extend(shards.iter().cloned());
    args.extend(["--out".to_owned(), merged.to_str().unwrap().to_owned()]);
    let o = bin().args(&args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(points(&dir.join("whole")), points(&merged));
    // A missing shard is an error.
    let o = run(&[
        "merge",
        &shards[0],
        &shards[1],
        "--out",
        dir.join("partial").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("of the sweep's 24 points"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_failing_point_is_recorded_and_the_sweep_goes_on() {
    let dir = scratch("sweep-fail");
    let axes = "[[axes]]\npath = \"aero.cm_alpha\"\nvalues = [-30.0, 30.0, -20.0]\n\
                [[axes]]\npath = \"flight.spin_rad_s\"\nvalues = [0.0]\n\
                [[axes]]\npath = \"run.t_end_s\"\nvalues = [5.0]\n";
    let file = sweep_file(&dir, "fail", axes);
    let o = sweep(&file, &dir.join("out"), &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(points(&dir.join("out"))).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[1].ends_with(",ok,"));
    assert!(lines[2].contains(",failed,"), "{}", lines[2]);
    assert!(lines[2].contains("tumbled"), "{}", lines[2]);
    assert!(lines[3].ends_with(",ok,"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn bad_sweep_files_are_refused_before_any_run() {
    let dir = scratch("sweep-bad");
    let cases = [
        (
            "[[axes]]\npath = \"initial.alpha_degg\"\nvalues = [1.0]\n",
            "unknown field `alpha_degg`",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [\"ten\"]\n",
            "invalid type",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0]\nlinspace = [1.0, 2.0, 3]\n",
            "exactly one of",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nlatin = [1.0, 2.0]\n",
            "need a [sampling] table",
        ),
        (
            "[[axes]]\npath = \"initial.alpha_deg\"\nlogspace = [0.0, 2.0, 3]\n",
            "must be > 0",
        ),
    ];
    for (i, (axes, message)) in cases.iter().enumerate() {
        let file = sweep_file(&dir, &format!("bad{i}"), axes);
        let out = dir.join(format!("out{i}"));
        let o = sweep(&file, &out, &[]);
        assert!(!o.status.success(), "{axes}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(message), "{axes}: {err}");
        assert!(!out.exists(), "{axes}: output written before the error");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn latin_hypercube_puts_one_sample_in_each_stratum() {
    let dir = scratch("sweep-latin");
    let axes = "[[axes]]\npath = \"initial.alpha_deg\"\nlatin = [2.0, 12.0]\n\
                [[axes]]\npath = \"aero.cm_alpha3\"\nrandom = [-50.0, 0.0]\n\
                [sampling]\nnum = 10\nseed = 7\n";
    let file = sweep_file(&dir, "latin", axes);
    assert!(sweep(&file, &dir.join("a"), &[]).status.success());
    assert!(sweep(&file, &dir.join("b"), &[]).status.success());
    assert_eq!(
        points(&dir.join("a")),
        points(&dir.join("b")),
        "a seed gives the same samples"
    );
    let text = String::from_utf8(points(&dir.join("a"))).unwrap();
    let mut strata: Vec<usize> = text
        .lines()
        .skip(1)
        .map(|l| {
            let alpha: f64 = l.split(',').nth(1).unwrap().parse().unwrap();
            ((alpha - 2.0) / 1.0).floor() as usize
        })
        .collect();
    strata.sort();
    assert_eq!(strata, (0..10).collect::<Vec<_>>());
    std::fs::remove_dir_all(dir).unwrap();
}

/// `per = "omega1"` draws a spin over the base case's nutation frequency,
/// with roll resonance at 1, while points.csv keeps the spin in rad/s.
#[test]
fn a_spin_per_omega1_is_drawn_over_the_nutation_frequency() {
    let dir = scratch("sweep-per");
    let base = case("near_roll_resonance.toml");
    let file = dir.join("per.toml");
    let text = format!(
        "name = \"per\"\nbase = {:?}\n[[axes]]\npath = \"flight.spin_rad_s\"\n\
         values = [5.0, 6.0, 7.0]\nper = \"omega1\"\n",
        base.display().to_string()
    );
    std::fs::write(&file, text).unwrap();
    let out = dir.join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = String::from_utf8(points(&out)).unwrap();
    let spins: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(spins, ["5", "6", "7"]);
    let svg = std::fs::read_to_string(out.join("rel_max.svg")).unwrap();
    for text in ["p/ω1", "(ω1 = 6.", "rad/s)", "p = ω1, roll resonance"] {
        assert!(svg.contains(text), "rel_max.svg lacks {text:?}");
    }
    // sweep.json names the axis by its path alone.
    let info = std::fs::read_to_string(out.join("sweep.json")).unwrap();
    let info: serde_json::Value = serde_json::from_str(&info).unwrap();
    assert_eq!(info["axes"], serde_json::json!(["flight.spin_rad_s"]));
    std::fs::remove_dir_all(dir).unwrap();
}
