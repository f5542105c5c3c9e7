//! Runs of the 6-DOF along the steps of another run (`sixdof::Steps`):
//! along its own recorded steps a run is the adaptive run itself, and
//! along one step sequence the solution is a smooth function of the case's
//! parameters where the adaptive solution is not. The limit-cycle shell at
//! 20 deg reads its Magnus moment from a deck (a PCHIP in the angle, C1 at
//! every tabulated angle): a difference quotient of two adaptive runs is
//! noise there, and one along a fixed sequence converges as the step
//! shrinks. This is why identification differences runs along recorded
//! steps (docs/model.md §22).

use crate::common::{case, scratch};
use case::ValidCase;
use flight::{OutputTimes, TimeList};
use sixdof::{Run, StepSequence, Steps};
use std::path::Path;

/// The limit-cycle shell at 20 deg with its Magnus column scaled by
/// `scale`, written into `dir` (with its deck file) and loaded.
fn shell(dir: &Path, scale: f64) -> ValidCase {
    let from = case("limit_cycle_shell.toml");
    let text = std::fs::read_to_string(&from)
        .unwrap()
        .replacen("alpha_deg = 7.0", "alpha_deg = 20.0", 1)
        .replacen(
            "file = \"decks/cubic_magnus.csv\"",
            &format!("file = \"decks/cubic_magnus.csv\"\nscale = {{ cm_magnus = {scale:?} }}"),
            1,
        );
    std::fs::create_dir_all(dir.join("decks")).unwrap();
    std::fs::copy(
        case("decks/cubic_magnus.csv"),
        dir.join("decks/cubic_magnus.csv"),
    )
    .unwrap();
    let path = dir.join(format!("shell-{scale}.toml"));
    std::fs::write(&path, text).unwrap();
    ValidCase::load(&path).unwrap()
}

/// Irregular times over 1.5 s, as a range's stations.
fn times() -> OutputTimes {
    let t: Vec<f64> = (0..500)
        .map(|k| 0.003 * (f64::from(k) + 0.37 * (f64::from(k) * 1.7).sin().abs()))
        .collect();
    OutputTimes::List(TimeList::new(t).unwrap())
}

fn run(c: &ValidCase, steps: Steps<'_>) -> Run {
    c.simulator().run_with_steps(&times(), steps).unwrap()
}

fn alphas(r: &Run) -> Vec<f64> {
    r.samples.iter().map(|s| s.alpha_rad).collect()
}

/// The central difference of alpha over `scale` = 1 +- h, along `steps`
/// (adaptive when `None`).
fn difference(dir: &Path, h: f64, along: Option<&StepSequence>) -> Vec<f64> {
    let steps = along.map_or(Steps::Adaptive, Steps::Along);
    let plus = alphas(&run(&shell(dir, 1.0 + h), steps));
    let minus = alphas(&run(&shell(dir, 1.0 - h), steps));
    plus.iter()
        .zip(&minus)
        .map(|(p, m)| (p - m) / (2.0 * h))
        .collect()
}

/// The largest difference of `a` and `b`, relative to the largest of `b`.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let top = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
        / top
}

#[test]
fn a_run_along_its_own_recorded_steps_is_the_adaptive_run() {
    let dir = scratch("steps_own");
    let c = shell(&dir, 1.0);
    let recorded = run(&c, Steps::Record);
    let steps = recorded.steps.clone().expect("DOP853 records its steps");
    assert!(steps.len() > 100, "{} steps", steps.len());
    let along = run(&c, Steps::Along(&steps));
    assert_eq!(along.samples.len(), recorded.samples.len());
    let worst = alphas(&along)
        .iter()
        .zip(alphas(&recorded))
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    // The same steps by the same formula: rounding apart, the same run.
    assert!(
        worst < 1e-12,
        "along differs from recorded by {worst:e} rad"
    );
    assert_eq!(along.stats.accepted_steps, recorded.stats.accepted_steps);
    assert_eq!(along.stats.rejected_steps, 0);
    assert!(along.steps.is_none());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn differences_along_one_step_sequence_converge_where_adaptive_ones_are_noise() {
    let dir = scratch("steps_smooth");
    let steps = run(&shell(&dir, 1.0), Steps::Record)
        .steps
        .expect("DOP853 records its steps");
    // Along one sequence: the quotient at h = 1e-5 and 1e-6 agree to the
    // h^2 of a central difference and rounding.
    let coarse = difference(&dir, 1e-5, Some(&steps));
    let fine = difference(&dir, 1e-6, Some(&steps));
    let along = relative(&coarse, &fine);
    // Adaptive: each run has its own steps, and the quotient is noise of
    // the 6-DOF's error over h.
    let coarse = difference(&dir, 1e-5, None);
    let fine = difference(&dir, 1e-6, None);
    let adaptive = relative(&coarse, &fine);
    eprintln!(
        "relative change of the quotient from h = 1e-5 to 1e-6: along {along:e}, adaptive {adaptive:e}"
    );
    assert!(along < 1e-6, "along one sequence: {along:e}");
    assert!(
        adaptive > 1e3 * along,
        "adaptive {adaptive:e}, along {along:e}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}
