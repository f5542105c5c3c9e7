//! `tricyclic-compare sweep` and `merge` refuse what would abort, write
//! outside the results, or silently make a wrong sweep: huge sweeps, resuming
//! or merging another sweep's files, duplicate axes, bad values, unsafe names,
//! absurd thread counts.

use crate::common::{bin, case, refused, run, scratch, stderr, sweep};
use std::path::{Path, PathBuf};

/// Writes `dir/NAME.toml` over `base` with `body` (axes and more).
fn sweep_over(dir: &Path, file: &str, name: &str, base: &Path, body: &str) -> PathBuf {
    let path = dir.join(format!("{file}.toml"));
    let text = format!(
        "name = {name:?}\nbase = {:?}\n{body}\n",
        base.display().to_string()
    );
    std::fs::write(&path, text).unwrap();
    path
}

/// The bundled epicyclic case, copied to `dir` (so that a test may change it).
fn base_copy(dir: &Path) -> PathBuf {
    let file = dir.join("base.toml");
    std::fs::copy(case("vaughn1968_epicyclic_nogravity.toml"), &file).unwrap();
    file
}

const SMALL: &str = "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [2.0, 4.0]\n\
                     [[axes]]\npath = \"run.t_end_s\"\nvalues = [0.5]\n";

#[test]
fn huge_sweeps_are_an_error_not_an_abort() {
    let dir = scratch("checks-huge");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let cases = [
        (
            // 10^18 points.
            "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 2.0, 1000000]\n\
             [[axes]]\npath = \"aero.cm_alpha3\"\nlinspace = [1.0, 2.0, 1000000]\n\
             [[axes]]\npath = \"flight.spin_rad_s\"\nlinspace = [1.0, 2.0, 1000000]\n",
            "more than 10000000 points",
        ),
        (
            // 2^63 - 1 axis values.
            "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 2.0, 9223372036854775807]\n",
            "linspace num must be between 1 and 10000000",
        ),
        (
            // 2^63 - 1 samples.
            "[[axes]]\npath = \"initial.alpha_deg\"\nrandom = [1.0, 2.0]\n\
             [sampling]\nnum = 9223372036854775807\nseed = 1\n",
            "sampling.num must be between 1 and 1000000",
        ),
        (
            // Within each cap but 10^6 samples times 20 values: 2 * 10^7 points.
            "[[axes]]\npath = \"initial.alpha_deg\"\nlatin = [1.0, 2.0]\n\
             [[axes]]\npath = \"aero.cm_alpha3\"\nlinspace = [1.0, 2.0, 20]\n\
             [sampling]\nnum = 1000000\nseed = 1\n",
            "more than 10000000 points",
        ),
    ];
    for (i, (axes, message)) in cases.iter().enumerate() {
        let file = sweep_over(&dir, &format!("huge{i}"), "huge", &base, axes);
        let out = dir.join(format!("out{i}"));
        // Under a 2 GB address-space limit where prlimit exists: the old code
        // allocated every point up front and aborted.
        let start = std::time::Instant::now();
        let o = if Path::new("/usr/bin/prlimit").exists() {
            std::process::Command::new("/usr/bin/prlimit")
                .arg("--as=2000000000")
                .arg(env!("CARGO_BIN_EXE_tricyclic-compare"))
                .args([
                    "sweep",
                    file.to_str().unwrap(),
                    "--out",
                    out.to_str().unwrap(),
                ])
                .output()
                .unwrap()
        } else {
            sweep(&file, &out, &[])
        };
        refused(&o, &[message, file.to_str().unwrap()]);
        assert!(
            start.elapsed() < std::time::Duration::from_secs(20),
            "{axes}: took {:?}",
            start.elapsed()
        );
        assert!(!out.exists(), "{axes}: output written");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// Turns a finished sweep directory into an interrupted one: its rows back
/// into a journal (with sweep.json's fingerprint as the first line, when it
/// has one), points.csv gone.
fn unfinish(out: &Path) {
    let text = std::fs::read_to_string(out.join("points.csv")).unwrap();
    let rows: String = text.lines().skip(1).map(|l| format!("{l}\n")).collect();
    let header = std::fs::read_to_string(out.join("sweep.json"))
        .ok()
        .and_then(|j| serde_json::from_str::<serde_json::Value>(&j).ok())
        .and_then(|j| {
            j["fingerprint"]
                .as_str()
                .map(|f| format!("fingerprint,{f}\n"))
        })
        .unwrap_or_default();
    std::fs::write(out.join("points.journal.csv"), header + &rows).unwrap();
    std::fs::remove_file(out.join("points.csv")).unwrap();
}

#[test]
fn resume_after_the_base_case_changed_is_refused() {
    let dir = scratch("checks-base");
    let base = base_copy(&dir);
    let file = sweep_over(&dir, "s", "s", &base, SMALL);
    let out = dir.join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = std::fs::read(out.join("points.csv")).unwrap();
    // Resuming the same sweep keeps its points.
    let o = sweep(&file, &out, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(before, std::fs::read(out.join("points.csv")).unwrap());

    let text = std::fs::read_to_string(&base).unwrap();
    std::fs::write(&base, text.replace("cm_alpha = -30.0", "cm_alpha = -25.0")).unwrap();
    // A finished points.csv of the old base is not adopted...
    let o = sweep(&file, &out, &["--resume"]);
    refused(&o, &["another sweep", "sweep.json"]);
    assert_eq!(before, std::fs::read(out.join("points.csv")).unwrap());
    // ...nor a journal of it.
    unfinish(&out);
    let o = sweep(&file, &out, &["--resume"]);
    refused(&o, &["another sweep"]);
    // Nor after the axis values changed.
    let file = sweep_over(&dir, "s", "s", &base, &SMALL.replace("4.0]", "5.0]"));
    let o = sweep(&file, &out, &["--resume"]);
    refused(&o, &["another sweep"]);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn resume_without_sweep_json_adopts_nothing() {
    let dir = scratch("checks-nojson");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let a = sweep_over(&dir, "a", "s", &base, SMALL);
    let b = sweep_over(&dir, "b", "s", &base, &SMALL.replace("4.0]", "5.0]"));
    let out = dir.join("out");
    let o = sweep(&a, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    // A's finished points.csv, its sweep.json gone: B must not adopt it.
    std::fs::remove_file(out.join("sweep.json")).unwrap();
    let o = sweep(&b, &out, &["--resume"]);
    refused(&o, &["sweep.json: missing", "points.csv"]);
    // Nor A's journal.
    unfinish(&out);
    let o = sweep(&b, &out, &["--resume"]);
    refused(&o, &["sweep.json: missing", "points.journal.csv"]);
    // A journal of another fingerprint beside this sweep's sweep.json is
    // refused too.
    let out_b = dir.join("out-b");
    let o = sweep(&b, &out_b, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::write(
        out_b.join("points.journal.csv"),
        "fingerprint,0123456789abcdef\n",
    )
    .unwrap();
    let o = sweep(&b, &out_b, &["--resume"]);
    refused(&o, &["points.journal.csv: not the journal of this sweep"]);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn merge_refuses_shards_of_another_sweep_of_the_same_name() {
    let dir = scratch("checks-merge");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let a = sweep_over(&dir, "a", "same", &base, SMALL);
    let b = sweep_over(&dir, "b", "same", &base, &SMALL.replace("4.0]", "5.0]"));
    let (s0, s1) = (dir.join("a0"), dir.join("b1"));
    assert!(sweep(&a, &s0, &["--shard", "0/2"]).status.success());
    assert!(sweep(&b, &s1, &["--shard", "1/2"]).status.success());
    let merged = dir.join("merged");
    let args = |x: &Path, y: &Path| {
        run(&[
            "merge",
            x.to_str().unwrap(),
            y.to_str().unwrap(),
            "--out",
            merged.to_str().unwrap(),
        ])
    };
    let o = args(&s0, &s1);
    refused(&o, &["a shard of another sweep", "b1/sweep.json"]);
    assert!(!merged.join("points.csv").exists());
    // The right shards merge.
    let a1 = dir.join("a1");
    assert!(sweep(&a, &a1, &["--shard", "1/2"]).status.success());
    let o = args(&s0, &a1);
    assert!(o.status.success(), "{}", stderr(&o));
    // A shard directory without sweep.json is named.
    std::fs::remove_file(a1.join("sweep.json")).unwrap();
    let o = args(&s0, &a1);
    refused(&o, &["a1/sweep.json: cannot read"]);
    std::fs::remove_dir_all(dir).unwrap();
}

/// Each sweep body of `cases` (with its name) is refused with its message,
/// naming the sweep file, before any output.
fn refused_before_any_run(test: &str, cases: &[(&str, &str, &str)]) {
    let dir = scratch(test);
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    for (i, (name, axes, message)) in cases.iter().enumerate() {
        let file = sweep_over(&dir, &format!("bad{i}"), name, &base, axes);
        let out = dir.join(format!("out{i}"));
        let o = sweep(&file, &out, &[]);
        refused(&o, &[message, file.to_str().unwrap()]);
        assert!(!out.exists(), "{axes}: output written before the error");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn per_is_refused_off_an_axis_in_rad_s_and_for_any_value_but_omega1() {
    refused_before_any_run(
        "checks-per",
        &[
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0]\nper = \"omega1\"\n",
                "axis `initial.alpha_deg`: per = \"omega1\" draws the axis over the nutation \
                 frequency w1 (rad/s), so it needs an axis in rad/s",
            ),
            (
                "ok",
                "[[axes]]\npath = \"flight.spin_rad_s\"\nvalues = [1.0]\nper = \"omega2\"\n",
                "axis `flight.spin_rad_s`: per must be \"omega1\"",
            ),
            (
                "ok",
                "[[axes]]\npath = \"flight.spin_rad_s\"\nvalues = [1.0]\nper = 1.0\n",
                "per",
            ),
        ],
    );
}

#[test]
fn duplicate_axes_are_refused() {
    refused_before_any_run(
        "checks-duplicate",
        &[
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0]\n\
                 [[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [2.0, 3.0, 2]\n",
                "axis `initial.alpha_deg` is given twice",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0]\n\
                 [[axes]]\npath = \"initial\"\nvalues = [true]\n",
                "axes `initial.alpha_deg` and `initial`: one is inside the other",
            ),
        ],
    );
}

#[test]
fn every_value_of_an_axis_is_type_checked() {
    refused_before_any_run(
        "checks-second-value",
        &[
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0, \"ten\"]\n",
                "axes[0] = \"ten\": initial.alpha_deg: invalid type: string \"ten\", expected f64",
            ),
            (
                "ok",
                "[[axes]]\npath = \"sixdof.angle_law\"\nvalues = [\"sine\", \"cosine\"]\n",
                "axes[0] = \"cosine\": sixdof.angle_law: ",
            ),
        ],
    );
}

#[test]
fn non_finite_or_empty_ranges_are_refused() {
    refused_before_any_run(
        "checks-ranges",
        &[
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, inf, 3]\n",
                "axis `initial.alpha_deg`: linspace bounds and the span between them must be finite",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [nan, 2.0, 3]\n",
                "linspace bounds and the span between them must be finite",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nlogspace = [1.0, inf, 3]\n",
                "logspace bounds and the span between them must be finite",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 2.0, 0]\n",
                "linspace num must be between 1 and 10000000, got 0",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nlatin = [-inf, 2.0]\n\
                 [sampling]\nnum = 4\nseed = 1\n",
                "latin bounds and the span between them must be finite",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nrandom = [1.0, 2.0]\n\
                 [sampling]\nnum = 0\nseed = 1\n",
                "sampling.num must be between 1 and 1000000, got 0",
            ),
            (
                "ok",
                "[[axes]]\npath = \"aero.cm_alpha\"\nrandom = [-1e308, 1e308]\n\
                 [sampling]\nnum = 2\nseed = 1\n",
                "random bounds and the span between them must be finite, got -1e308 and 1e308",
            ),
            (
                "ok",
                "[[axes]]\npath = \"initial.alpha_deg\"\nvalues = [1.0, nan]\n",
                "every value must be finite, got not a number",
            ),
        ],
    );
}

#[test]
fn unsafe_names_are_refused() {
    refused_before_any_run(
        "checks-names",
        &[
            ("../../escaped", SMALL, "name `../../escaped` must be"),
            ("/tmp/absolute", SMALL, "name `/tmp/absolute` must be"),
            (".hidden", SMALL, "name `.hidden` must be"),
            ("", SMALL, "name `` must be"),
        ],
    );
}

#[test]
fn absurd_thread_counts_are_refused() {
    let dir = scratch("checks-threads");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let file = sweep_over(&dir, "t", "t", &base, SMALL);
    for n in ["100000", "0"] {
        let out = dir.join(format!("out{n}"));
        let o = sweep(&file, &out, &["--threads", n]);
        refused(&o, &["--threads must be between 1 and 256"]);
        assert!(!out.exists());
    }
    let o = bin()
        .args(["sweep", file.to_str().unwrap(), "--threads", "2", "--out"])
        .arg(dir.join("fine"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn the_heat_map_has_a_colour_bar_in_rel_max_and_short_labels() {
    let dir = scratch("checks-map");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let axes = "[[axes]]\npath = \"aero.cm_alpha3\"\nvalues = [-200.0, 0.0, 200.0]\n\
                [[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [2.0, 10.0, 3]\n";
    let file = sweep_over(&dir, "map", "map", &base, axes);
    let out = dir.join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(out.join("rel_max_map.svg")).unwrap();
    let labels: Vec<&str> = svg
        .split("</text>")
        .filter_map(|t| t.rsplit('>').next())
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .collect();
    // Cell labels are the axis values, the axis descriptions their paths
    // in words with their units (a long one broken into lines).
    for l in ["-200", "0", "200", "2", "6", "10"] {
        assert!(labels.contains(&l), "no label `{l}` in {labels:?}");
    }
    let words = labels.join(" ");
    for desc in [
        "cubic static-moment coefficient Cm_alpha3 (per rad^3)",
        "initial angle of attack (deg)",
    ] {
        assert!(words.contains(desc), "no `{desc}` in {labels:?}");
    }
    assert!(labels.iter().all(|l| !l.contains(".000")), "{labels:?}");
    assert!(
        labels.iter().all(|l| !l.contains("aero.")),
        "a bare path: {labels:?}"
    );
    // The colour bar's labels are rel_max values in percent.
    assert!(
        labels.contains(&"rel_max, % of the peak angle"),
        "{labels:?}"
    );
    let ticks = labels
        .iter()
        .filter(|l| ["0.01", "0.1", "1", "10", "100"].contains(l));
    assert!(ticks.count() >= 2, "{labels:?}");
    // The contour is at the base case's agreement, the report's here.
    assert!(
        words.contains("the report&apos;s 1.5 % contour"),
        "{labels:?}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}
