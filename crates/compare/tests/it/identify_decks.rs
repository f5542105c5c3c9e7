//! Identification with aerodynamic decks, against its own truth: the
//! limit-cycle shell (a Magnus moment cubic in the total angle, from a deck
//! file) and the deck rocket (every coefficient on a Mach x angle deck,
//! climbing through the atmosphere), each flown three times at different
//! launch angles (5, 10 and 20 deg), jittered times, 0.02 deg noise, identified from a start
//! off the truth with every flight's initial state free. The fits must end
//! converged where the answer is found, and their standard errors must
//! cover the truth.

use crate::common::{case, scratch};
use case::ValidCase;
use compare::identify::synthetic::{Sampling, history};
use compare::identify::{IdentifyReport, Options, Spec, identify};
use std::path::Path;

/// A deck configuration: the bundled case (the truth), the flights'
/// sampling, the free paths with their truths, and the edits that make the
/// start case.
struct Config {
    file: &'static str,
    t_end_s: f64,
    dt_s: f64,
    free: &'static [(&'static str, f64)],
    start_edits: &'static [(&'static str, &'static str)],
}

const SHELL: Config = Config {
    file: "limit_cycle_shell.toml",
    t_end_s: 1.5,
    dt_s: 0.003,
    free: &[
        ("aero.cm_alpha", 3.0),
        ("aero.cm_q_plus_alphadot", -16.0),
        ("aero.deck.scale.cm_magnus", 1.0),
    ],
    start_edits: &[
        ("cm_alpha = 3.0 ", "cm_alpha = 2.8 "),
        (
            "file = \"decks/cubic_magnus.csv\"",
            "file = \"decks/cubic_magnus.csv\"\nscale = { cm_magnus = 1.2 }",
        ),
    ],
};

const ROCKET: Config = Config {
    file: "deck_rocket.toml",
    t_end_s: 2.0,
    dt_s: 0.01,
    free: &[
        ("aero.deck.scale.cm", 1.0),
        ("aero.deck.scale.cm_q_plus_alphadot", 1.0),
        ("aero.deck.scale.cm_magnus", 1.0),
    ],
    start_edits: &[(
        "[aero.deck]                   # representative (see above)",
        "[aero.deck]\nscale = { cm = 0.95, cm_q_plus_alphadot = 1.1, cm_magnus = 0.8 }",
    )],
};

/// Configuration `c`'s flights at `alphas` (deg), noise seed `seed`,
/// written into `dir` and identified.
fn run_config(dir: &Path, c: &Config, alphas: &[f64], seed: u64) -> IdentifyReport {
    let from = case(c.file);
    let mut text = std::fs::read_to_string(&from).unwrap();
    for (a, b) in c.start_edits {
        assert!(text.contains(a), "{} has no {a:?}", c.file);
        text = text.replacen(a, b, 1);
    }
    std::fs::write(dir.join("case.toml"), text).unwrap();
    if let Some(decks) = from.parent().map(|p| p.join("decks")) {
        let _ = std::fs::create_dir_all(dir.join("decks"));
        for e in std::fs::read_dir(decks).unwrap() {
            let e = e.unwrap();
            std::fs::copy(e.path(), dir.join("decks").join(e.file_name())).unwrap();
        }
    }
    let free: Vec<String> = c.free.iter().map(|(p, _)| format!("{p:?}")).collect();
    let mut fit = format!("name = \"decks\"\nfree = [{}]\n", free.join(", "));
    for (k, &a) in alphas.iter().enumerate() {
        let mut truth = ValidCase::load(&from).unwrap().into_case();
        truth.initial.alpha_deg = a;
        let truth = ValidCase::new(truth).unwrap();
        let s = Sampling::angles(c.t_end_s, c.dt_s, 0.5, 0.02, 0.0, 1000 * seed + k as u64);
        let csv = history(&truth, &s).unwrap();
        let h = format!("flight{k}.csv");
        std::fs::write(dir.join(&h), csv).unwrap();
        fit += &format!(
            "\n[[flight]]\ncase = \"case.toml\"\nhistory = \"{h}\"\nset = {{ \"initial.alpha_deg\" = {:?} }}\n",
            a + 0.5
        );
    }
    std::fs::write(dir.join("fit.toml"), fit).unwrap();
    let spec = Spec::load(&dir.join("fit.toml")).unwrap();
    identify(&spec, Options::default()).unwrap()
}

/// Ten seeds of configuration `c` at launch angles `alphas`: how many
/// converged, and the z of every coefficient of every seed.
fn seeds(name: &str, c: &Config, alphas: &[f64]) -> (usize, Vec<f64>, Vec<IdentifyReport>) {
    let dir = scratch(name);
    let (mut converged, mut z, mut reports) = (0, Vec::new(), Vec::new());
    for seed in 0..SEEDS {
        let r = run_config(&dir, c, alphas, seed);
        converged += usize::from(r.converged);
        let mut line = format!(
            "{name} seed {seed}: {} ({} iterations)",
            r.stop_reason, r.iterations
        );
        for (path, want) in c.free {
            let co = r.coefficients.iter().find(|x| x.path == *path).unwrap();
            let se = co
                .se
                .unwrap_or_else(|| panic!("{name} seed {seed}: {path} has no se"));
            z.push((co.value - want) / se);
            line += &format!(" | {path} {:.6} +- {se:.2e}", co.value);
        }
        eprintln!("{line}");
        reports.push(r);
    }
    std::fs::remove_dir_all(dir).unwrap();
    (converged, z, reports)
}

/// Converged on 9 of 10 seeds, the truth within 1.96 se of 85-100 % of the
/// estimates, and the errors not inflated (mean z^2 not far below 1).
fn check(name: &str, c: &Config, alphas: &[f64]) -> Vec<IdentifyReport> {
    let (converged, z, reports) = seeds(name, c, alphas);
    let inside = z.iter().filter(|z| z.abs() <= 1.96).count() as f64 / z.len() as f64;
    let mean_z2 = z.iter().map(|z| z * z).sum::<f64>() / z.len() as f64;
    eprintln!("{name}: converged {converged}/{SEEDS}, coverage {inside:.3}, mean z^2 {mean_z2:.3}");
    assert!(
        converged >= 9,
        "{name}: converged on {converged} of {SEEDS} seeds"
    );
    assert!((0.85..=1.0).contains(&inside), "{name}: coverage {inside}");
    assert!((0.4..=1.8).contains(&mean_z2), "{name}: mean z^2 {mean_z2}");
    reports
}

/// The noise seeds of each configuration.
const SEEDS: u64 = 10;

#[test]
fn limit_cycle_shell_deck_flights_at_5_10_20_deg_converge_and_cover_the_truth() {
    check("decks_shell", &SHELL, &[5.0, 10.0, 20.0]);
}

#[test]
fn deck_rocket_flights_at_5_10_20_deg_converge_and_cover_the_truth() {
    check("decks_rocket", &ROCKET, &[5.0, 10.0, 20.0]);
}

/// The rocket's flight at 20 deg flies past the end of its deck's angles:
/// its linear fit is poor and judged so, and the fit converges without it
/// in the start, naming its history file.
#[test]
fn a_flight_whose_linear_fit_fails_is_named_and_left_out_of_the_start() {
    let reports = check("decks_poisoned", &ROCKET, &[3.0, 6.0, 20.0]);
    for r in &reports {
        assert!(
            r.warnings
                .iter()
                .any(|w| w.contains("flight2.csv") && w.contains("left out of the start")),
            "{:?}",
            r.warnings
        );
    }
}

/// Deck cells are free by their index: the limit-cycle shell's Magnus
/// cell at 25 deg (index 100 of its 0.25 deg rows) beside Cm_alpha, from
/// flights at 2, 4 and 6 deg, which never reach it: it has no effect on any
/// angle and is reported as undetermined, while the fit converges and finds
/// Cm_alpha.
#[test]
fn a_deck_cell_the_flights_never_reach_is_reported_as_undetermined() {
    let cells = Config {
        free: &[("aero.cm_alpha", 3.0), ("aero.deck.cm_magnus[0][100]", 0.0)],
        // Unscaled: a free cell is a value of the table itself.
        start_edits: &[("cm_alpha = 3.0 ", "cm_alpha = 2.8 ")],
        ..SHELL
    };
    let dir = scratch("decks_cells");
    let r = run_config(&dir, &cells, &[2.0, 4.0, 6.0], 1);
    eprintln!("{}", r.table());
    assert!(r.converged, "{}", r.stop_reason);
    let c = &r.coefficients[0];
    let se = c.se.expect("Cm_alpha's standard error");
    assert!((c.value - 3.0).abs() <= 3.0 * se, "{c:?}");
    let far = &r.coefficients[1];
    assert_eq!(far.path, "aero.deck.cm_magnus[0][100]");
    assert!(far.se.is_none() && !far.determined, "{far:?}");
    assert!(
        r.warnings.iter().any(
            |w| w.contains("aero.deck.cm_magnus[0][100]") && w.contains("cannot be determined")
        ),
        "{:?}",
        r.warnings
    );
    std::fs::remove_dir_all(dir).unwrap();
}
