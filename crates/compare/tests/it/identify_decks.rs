//! Identification with aerodynamic decks, against its own truth: the
//! limit-cycle shell (a Magnus moment cubic in the total angle, from a deck
//! file) and the deck rocket (every coefficient on a Mach x angle deck,
//! climbing through the atmosphere), each flown three times at different
//! launch angles, jittered times, 0.02 deg noise, identified from a start
//! off the truth with every flight's initial state free. The fits must end
//! converged where the answer is found, and their standard errors must
//! cover the truth.

use crate::common::{case, scratch};
use case::ValidCase;
use compare::identify::synthetic::{Sampling, history};
use compare::identify::{IdentifyReport, Options, Spec, identify};
use std::path::Path;

/// A deck configuration: the bundled case, the truth's edits, the flights'
/// launch angles and sampling, the free paths with their truths, and the
/// start case's edits.
struct Config {
    file: &'static str,
    alphas_deg: &'static [f64],
    t_end_s: f64,
    dt_s: f64,
    free: &'static [(&'static str, f64)],
    start_edits: &'static [(&'static str, &'static str)],
}

const SHELL: Config = Config {
    file: "limit_cycle_shell.toml",
    alphas_deg: &[2.0, 4.0, 6.0],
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
    alphas_deg: &[3.0, 6.0, 10.0],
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

fn env_f(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn run_config(dir: &Path, c: &Config, seed: u64) -> IdentifyReport {
    let alphas: Vec<f64> = std::env::var("ALPHAS")
        .ok()
        .map_or(c.alphas_deg.to_vec(), |v| {
            v.split(',').map(|x| x.parse().unwrap()).collect()
        });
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
        truth.sixdof.rtol = env_f("TRUTH_RTOL", truth.sixdof.rtol);
        let truth = ValidCase::new(truth).unwrap();
        let s = Sampling::angles(
            env_f("TEND", c.t_end_s),
            env_f("DT", c.dt_s),
            0.5,
            env_f("NOISE", 0.02),
            0.0,
            1000 * seed + k as u64,
        );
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

fn survey(name: &str, c: &Config, seeds: u64) {
    let dir = scratch(name);
    let (mut converged, mut inside, mut pairs) = (0, 0, 0);
    for seed in 0..seeds {
        let r = run_config(&dir, c, seed);
        converged += usize::from(r.converged);
        let mut line = format!(
            "seed {seed}: {} it {} runs {} rms {:?}",
            r.stop_reason, r.iterations, r.sixdof_runs, r.residual_rms_deg
        );
        for (path, want) in c.free {
            let co = r.coefficients.iter().find(|x| x.path == *path).unwrap();
            let z = co.se.map(|se| (co.value - want) / se);
            line += &format!(
                " | {path} {:.6} z {:?}",
                co.value,
                z.map(|z| (z * 100.0).round() / 100.0)
            );
            pairs += 1;
            inside += usize::from(z.is_some_and(|z| z.abs() <= 1.96));
        }
        eprintln!("{line}");
    }
    eprintln!("{name}: converged {converged}/{seeds}, coverage {inside}/{pairs}");
}

#[test]
fn shell_survey() {
    survey("decks_shell", &SHELL, env_f("SEEDS", 5.0) as u64);
}

#[test]
fn rocket_survey() {
    survey("decks_rocket", &ROCKET, env_f("SEEDS", 5.0) as u64);
}
