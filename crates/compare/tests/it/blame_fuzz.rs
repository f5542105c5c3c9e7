//! Two fuzz classes: errors blamed on what is at fault, and
//! fits that judge themselves.
//!
//! - **Deck blame.** Mutants of the bundled decks (the inline deck of
//!   `deck_rocket.toml`, the deck file and `[aero.deck.scale]` of
//!   `deck_cubic.toml`): an overflowing scale factor (named by its own rule
//!   or among the inputs of a quantity it overflows), a cell of the wrong
//!   type, an angle beyond 90 deg or a Mach number <= 0 in the file. Each is
//!   refused (exit 1) with an error that names what was changed: the scale
//!   `aero.deck.scale.<column>`, the cell `aero.deck.<column>[r][c]` on the
//!   line that holds it, the file's line and column.
//! - **Fit judgement.** Histories the tricyclic form may not represent (the
//!   limit-cycle shell's 6-DOF at several spins and launch angles, a random
//!   walk, the Table I 6-DOF with a growing bias): `fit` either passes its
//!   checks (exit 0, `"ok": true`, and no failed gyroscopic check among its
//!   warnings) or fails them (exit 1, `"ok": false` with its `failure`),
//!   never a value with only a warning.
//!
//! Sizes: `BLAME_FUZZ_MUTANTS` (default 40; with `FUZZ_FULL=1` 400) deck
//! mutants and `FIT_JUDGE_MUTANTS` (default 12; 60) histories.

use crate::common_fuzz::{Rng, case, mutants, process_problems, run_limited, scratch};
use std::path::Path;
use std::time::Duration;

const TIMEOUT: Duration = Duration::from_secs(60);

/// The inline deck columns of deck_rocket.toml, each 4 Mach rows of 9
/// angles.
const ROCKET_COLUMNS: [&str; 4] = ["cm", "cn", "cm_q_plus_alphadot", "cm_magnus"];

/// The text of `deck_rocket.toml` with cell (`r`, `c`) of `column` written
/// as `value`, and the line (from 1) that now holds it.
fn rocket_with_cell(column: &str, r: usize, c: usize, value: &str) -> (String, usize) {
    let text = std::fs::read_to_string(case("deck_rocket.toml")).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let start = lines
        .iter()
        .position(|l| l.starts_with(&format!("{column} = [")))
        .expect("the column's array");
    let row = start + 1 + r;
    let body = lines[row].clone();
    let open = body.find('[').unwrap();
    let close = body.find(']').unwrap();
    let mut cells: Vec<String> = body[open + 1..close]
        .split(',')
        .map(|x| x.trim().to_owned())
        .collect();
    cells[c] = value.to_owned();
    lines[row] = format!(
        "{}[{}]{}",
        &body[..open],
        cells.join(", "),
        &body[close + 1..]
    );
    (lines.join("\n") + "\n", row + 1)
}

/// Everything wrong with the refusal `stderr` of a mutant that must name
/// each of `needles`.
fn blame_problems(o: &crate::common_fuzz::Outcome, needles: &[String]) -> Vec<String> {
    let mut p = process_problems(o);
    if o.code() != Some(1) {
        p.push(format!("exit {:?}, want 1 (refused)", o.code()));
    }
    let err = o.stderr_text();
    for n in needles {
        if !err.contains(n.as_str()) {
            p.push(format!("the error does not say `{n}`: {}", err.trim_end()));
        }
    }
    p
}

#[test]
fn mutated_decks_are_refused_naming_the_scale_cell_or_line_at_fault() {
    let n = mutants("BLAME_FUZZ_MUTANTS", 40, 400);
    let dir = scratch("blame-fuzz");
    std::fs::create_dir_all(dir.join("decks")).unwrap();
    let cubic_file = std::fs::read_to_string(case("decks/cubic.csv")).unwrap();
    let cubic_case = std::fs::read_to_string(case("deck_cubic.toml")).unwrap();
    let mut failures = Vec::new();
    let mut classes = [0usize; 4];
    for k in 0..n {
        let mut rng = Rng(compare::sweep::points::SplitMix64(
            0xb1a3e ^ (k as u64) << 8,
        ));
        let m = dir.join(format!("m{k:04}"));
        std::fs::create_dir_all(m.join("decks")).unwrap();
        let class = rng.below(4);
        classes[class] += 1;
        let (path, needles): (std::path::PathBuf, Vec<String>) = match class {
            0 => {
                // An overflowing scale of the file's cm column.
                let exponent = rng.between(300, 308);
                let text = cubic_case.replace(
                    "file = \"decks/cubic.csv\"      # Cm against Mach and alpha_t, one Mach row",
                    &format!(
                        "file = \"decks/cubic.csv\"\n\n[aero.deck.scale]\ncm = {}e{exponent}",
                        rng.between(1, 9)
                    ),
                );
                std::fs::write(m.join("decks/cubic.csv"), &cubic_file).unwrap();
                let path = m.join("x.toml");
                std::fs::write(&path, &text).unwrap();
                (
                    path,
                    // Its value overflows (the scale's own rule), or a
                    // quantity made of it does (the scale among its inputs).
                    vec!["aero.deck.scale.cm".to_owned()],
                )
            }
            1 => {
                // A cell of the wrong type in the inline deck.
                let column = *rng.pick(&ROCKET_COLUMNS);
                let (r, c) = (rng.below(4), rng.below(9));
                let value = *rng.pick(&["\"x\"", "true", "[1.0]", "{ a = 1 }", "\"1e400\""]);
                let (text, line) = rocket_with_cell(column, r, c, value);
                let path = m.join("x.toml");
                std::fs::write(&path, &text).unwrap();
                (
                    path,
                    vec![format!(
                        "line {line}, in [aero.deck]: aero.deck.{column}[{r}][{c}]: invalid type"
                    )],
                )
            }
            _ => {
                // An angle beyond 90 deg, or a Mach number <= 0, in a row of
                // the file.
                let rows: Vec<(usize, &str)> = cubic_file
                    .lines()
                    .enumerate()
                    .filter(|(_, l)| !l.starts_with('#') && !l.starts_with("mach") && !l.is_empty())
                    .collect();
                let (at, row) = rows[rng.below(rows.len())];
                let mut cells: Vec<String> = row.split(',').map(str::to_owned).collect();
                let needle = if class == 2 {
                    cells[1] = rng.pick(&["90.5", "1e308", "1000", "4e3"]).to_string();
                    format!(
                        "decks/cubic.csv: line {}: column alpha_deg: must be at most 90 deg, got",
                        at + 1
                    )
                } else {
                    cells[0] = rng.pick(&["0", "-1", "-1e308", "0.0"]).to_string();
                    format!(
                        "decks/cubic.csv: line {}: column mach: must be > 0, got",
                        at + 1
                    )
                };
                let mut lines: Vec<String> = cubic_file.lines().map(str::to_owned).collect();
                lines[at] = cells.join(",");
                std::fs::write(m.join("decks/cubic.csv"), lines.join("\n") + "\n").unwrap();
                let path = m.join("x.toml");
                std::fs::write(&path, &cubic_case).unwrap();
                (path, vec![needle])
            }
        };
        let o = run_limited(&["theory", path.to_str().unwrap()], TIMEOUT, None);
        let p = blame_problems(&o, &needles);
        if !p.is_empty() {
            failures.push(format!(
                "mutant {k} (class {class}, {}): {}",
                path.display(),
                p.join(" | ")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {n} deck mutants blamed the wrong thing (classes scale/type/angle/mach: {classes:?}):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Writes a history (`t_s`, `alpha_deg`, `beta_deg`) to `path`.
fn write_history(path: &Path, rows: &[(f64, f64, f64)]) {
    let mut text = String::from("t_s,alpha_deg,beta_deg\n");
    for (t, a, b) in rows {
        text.push_str(&format!("{t},{a},{b}\n"));
    }
    std::fs::write(path, text).unwrap();
}

#[test]
fn fits_of_motions_the_tricyclic_form_may_not_hold_pass_their_checks_or_fail_in_words() {
    let n = mutants("FIT_JUDGE_MUTANTS", 12, 60);
    let dir = scratch("fit-judge-fuzz");
    let mut failures = Vec::new();
    let (mut passed, mut failed) = (0, 0);
    for k in 0..n {
        let mut rng = Rng(compare::sweep::points::SplitMix64(0xf17 ^ (k as u64) << 12));
        let m = dir.join(format!("h{k:03}"));
        std::fs::create_dir_all(&m).unwrap();
        let history = m.join("history.csv");
        let (case_file, kind) = match rng.below(3) {
            0 => {
                // The limit-cycle shell's own 6-DOF, at another spin and
                // launch angle (a changed copy of the case).
                let text = std::fs::read_to_string(case("limit_cycle_shell.toml")).unwrap();
                let spin = 1000.0 + 100.0 * rng.below(8) as f64;
                let alpha = 2.0 + rng.below(8) as f64;
                let text = text
                    .replace("spin_rad_s = 1570.8", &format!("spin_rad_s = {spin}"))
                    .replace("alpha_deg = 7.0", &format!("alpha_deg = {alpha}"));
                let c = m.join("case.toml");
                std::fs::write(&c, text).unwrap();
                let o = run_limited(
                    &[
                        "sixdof",
                        c.to_str().unwrap(),
                        "--csv",
                        m.join("six.csv").to_str().unwrap(),
                    ],
                    TIMEOUT,
                    None,
                );
                if o.code() != Some(0) {
                    // A spin at which the 6-DOF refuses the shell (a
                    // message, exit 1): no history to fit.
                    let p = process_problems(&o);
                    if !p.is_empty() {
                        failures.push(format!("sixdof of {}: {}", c.display(), p.join(" | ")));
                    }
                    continue;
                }
                // Its total-angle columns as the history's angles.
                let six = std::fs::read_to_string(m.join("six.csv")).unwrap();
                let mut lines = six.lines();
                let header: Vec<&str> = lines.next().unwrap().split(',').collect();
                let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
                let (t, a, b) = (col("t_s"), col("xi_alpha_deg"), col("xi_beta_deg"));
                let rows: Vec<(f64, f64, f64)> = lines
                    .map(|l| {
                        let c: Vec<&str> = l.split(',').collect();
                        (
                            c[t].parse().unwrap(),
                            c[a].parse().unwrap(),
                            c[b].parse().unwrap(),
                        )
                    })
                    .collect();
                write_history(&history, &rows);
                (c, "limit cycle")
            }
            1 => {
                // A random walk of both angles.
                let (mut a, mut b) = (0.0, 0.0);
                let rows: Vec<(f64, f64, f64)> = (0..200)
                    .map(|i| {
                        a += (rng.below(2001) as f64 - 1000.0) / 2000.0;
                        b += (rng.below(2001) as f64 - 1000.0) / 2000.0;
                        (i as f64 * 0.01, a, b)
                    })
                    .collect();
                write_history(&history, &rows);
                (case("vaughn1968_tricyclic_3s.toml"), "random walk")
            }
            _ => {
                // Table I's theory with a bias that grows in time: no
                // tricyclic motion of this body.
                let growth = 1.0 + rng.below(5) as f64;
                let rows: Vec<(f64, f64, f64)> = (0..301)
                    .map(|i| {
                        let t = i as f64 * 0.01;
                        let w: f64 = 6.9;
                        (t, 5.0 * (w * t).cos() + growth * t * t, 5.0 * (w * t).sin())
                    })
                    .collect();
                write_history(&history, &rows);
                (case("vaughn1968_tricyclic_3s.toml"), "growing bias")
            }
        };
        let o = run_limited(
            &[
                "fit",
                case_file.to_str().unwrap(),
                "--history",
                history.to_str().unwrap(),
                "--json",
            ],
            TIMEOUT,
            None,
        );
        let mut p = process_problems(&o);
        if o.code() == Some(0) || o.code() == Some(1) {
            match serde_json::from_slice::<serde_json::Value>(&o.stdout) {
                Ok(v) => {
                    let ok = v["ok"].as_bool();
                    let gyro_warned = v["warnings"].as_array().is_some_and(|w| {
                        w.iter()
                            .any(|x| x.as_str().is_some_and(|s| s.starts_with("Im(m1 + m2)")))
                    });
                    match (o.code(), ok) {
                        (Some(0), Some(true)) if !gyro_warned => passed += 1,
                        (Some(0), _) => p.push(format!(
                            "exit 0 with ok {ok:?}, gyroscopic warning {gyro_warned}"
                        )),
                        (Some(1), Some(false))
                            if v["failure"].as_str().is_some_and(|f| !f.is_empty()) =>
                        {
                            if !o.stderr_text().contains("the fit of") {
                                p.push(format!(
                                    "a failed fit without its words on stderr: {}",
                                    o.stderr_text()
                                ));
                            }
                            failed += 1;
                        }
                        _ => p.push(format!(
                            "exit {:?} with ok {ok:?} and failure {}",
                            o.code(),
                            v["failure"]
                        )),
                    }
                }
                // Refused before any fit (too few angles, ...): a message.
                Err(_) if o.code() == Some(1) && o.stderr_text().contains("error:") => failed += 1,
                Err(e) => p.push(format!("stdout is not the JSON: {e}")),
            }
        }
        if !p.is_empty() {
            failures.push(format!(
                "history {k} ({kind}, {}): {}",
                history.display(),
                p.join(" | ")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {n} histories were judged wrongly ({passed} passed, {failed} failed):\n{}",
        failures.len(),
        failures.join("\n")
    );
    println!(
        "fit judgement: {n} histories, {passed} passed their checks, {failed} failed in words"
    );
    // The class is not empty: some of these motions fail their checks.
    assert!(failed > 0, "no history failed its checks ({passed} passed)");
}
