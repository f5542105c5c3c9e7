//! A sweep's failed points: a sweep whose every point failed
//! exits 1, naming the first point's reason, after its files are written;
//! with some failed it says how many on stderr and exits 0; `sweep.json`
//! records the count (`failed_points`); a shard never fails for its
//! points (the merge that depends on it would never run), and `merge`
//! judges the whole sweep as the unsharded run does.

use crate::common::{case, refused, run, s, scratch, stderr, sweep};
use std::path::{Path, PathBuf};

/// A sweep file over the Table I case (which has no deck) with `axes`.
fn sweep_file(dir: &Path, name: &str, axes: &str) -> PathBuf {
    let file = dir.join(format!("{name}.toml"));
    let base = case("vaughn1968_tricyclic_nogravity.toml");
    std::fs::write(
        &file,
        format!("name = \"{name}\"\nbase = {:?}\n{axes}", s(&base)),
    )
    .unwrap();
    file
}

/// Every point fails: a deck's angles over a base with no deck.
const ALL_FAIL: &str =
    "[[axes]]\npath = \"aero.deck.alpha_deg\"\nvalues = [[0.0, 5.0], [0.0, 10.0]]\n";

/// One point of three fails: a negative roll inertia.
const ONE_FAILS: &str = "[[axes]]\npath = \"vehicle.ix\"\nvalues = [3.37, -1.0, 2.0]\n";

/// `failed_points` of `dir/sweep.json`.
fn failed_points(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("sweep.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["failed_points"].clone()
}

/// The `status` column of `dir/points.csv`.
fn statuses(dir: &Path) -> Vec<String> {
    let mut r = csv::Reader::from_path(dir.join("points.csv")).unwrap();
    let at = r
        .headers()
        .unwrap()
        .iter()
        .position(|h| h == "status")
        .unwrap();
    r.records().map(|x| x.unwrap()[at].to_owned()).collect()
}

#[test]
fn a_sweep_whose_every_point_failed_exits_1_with_the_first_reason_and_its_files() {
    let dir = scratch("failures-all");
    let file = sweep_file(&dir, "all-fail", ALL_FAIL);
    let out = dir.join("out");
    let o = sweep(&file, &out, &["--threads", "1"]);
    refused(
        &o,
        &[
            "every point failed, 2 of 2",
            "(the first: point 0: aero.deck.mach must be given (or aero.deck.file), got nothing)",
            "see the status and message columns of",
            "points.csv",
        ],
    );
    // Written all the same: the points say why, and the page shows them.
    assert_eq!(statuses(&out), ["failed", "failed"]);
    assert_eq!(failed_points(&out), 2);
    assert!(out.join("index.html").exists());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_sweep_with_some_failed_points_says_how_many_and_exits_0() {
    let dir = scratch("failures-some");
    let file = sweep_file(&dir, "one-fails", ONE_FAILS);
    let out = dir.join("out");
    let o = sweep(&file, &out, &["--threads", "1"]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains(&format!(
            "1 of 3 points failed: see the status and message columns of {}",
            out.join("points.csv").display()
        )),
        "{err}"
    );
    assert_eq!(statuses(&out), ["ok", "failed", "ok"]);
    assert_eq!(failed_points(&out), 1);
    // A sweep with none says nothing of failures, and records 0.
    let clean = sweep_file(
        &dir,
        "clean",
        "[[axes]]\npath = \"vehicle.ix\"\nvalues = [3.37]\n",
    );
    let o = sweep(&clean, &dir.join("clean"), &[]);
    assert!(o.status.success());
    assert!(!stderr(&o).contains("points failed"), "{}", stderr(&o));
    assert_eq!(failed_points(&dir.join("clean")), 0);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_shard_of_failed_points_exits_0_and_merge_judges_the_whole_sweep() {
    let dir = scratch("failures-shards");
    for (name, axes, all) in [
        ("all-fail", ALL_FAIL, true),
        ("one-fails", ONE_FAILS, false),
    ] {
        let file = sweep_file(&dir, name, axes);
        let shards: Vec<PathBuf> = (0..2).map(|k| dir.join(format!("{name}-{k}"))).collect();
        for (k, shard) in shards.iter().enumerate() {
            let o = sweep(&file, shard, &["--shard", &format!("{k}/2")]);
            assert!(o.status.success(), "{name} shard {k}: {}", stderr(&o));
        }
        assert_eq!(failed_points(&shards[0]), if all { 1 } else { 0 }, "{name}");
        assert_eq!(failed_points(&shards[1]), 1, "{name}");
        let merged = dir.join(format!("{name}-merged"));
        let o = run(&["merge", s(&shards[0]), s(&shards[1]), "--out", s(&merged)]);
        if all {
            refused(
                &o,
                &["every point failed, 2 of 2", "aero.deck.mach must be given"],
            );
        } else {
            assert!(o.status.success(), "{}", stderr(&o));
            assert!(
                stderr(&o).contains("1 of 3 points failed"),
                "{}",
                stderr(&o)
            );
        }
        assert_eq!(failed_points(&merged), if all { 2 } else { 1 }, "{name}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}
