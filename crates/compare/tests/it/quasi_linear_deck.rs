//! The quasi-linear theory of a deck's nonlinear coefficients
//! (docs/model.md §21) against the 6-DOF flying the same `[aero.deck]`: the
//! bundled `vaughn1968_tricyclic_nogravity` case (Table I, 2 deg trim,
//! gravity off, constant q' at Mach 4.48) with one coefficient at a time
//! from a deck nonlinear in the total angle, released at 10 and 20 deg. The
//! error budget's `nonlinear` step (each mode's average of the coefficient
//! over the motion) must meet the 6-DOF more closely than its linear
//! `varying` step (the deck's slope or value at 0), by a factor measured
//! here.
//!
//! rel_max on a 0-3 s grid of 0.01 s, as `quasi_linear.rs` measures it.
//! Every number quoted was measured on this file.

use case::{Case, ValidCase};
use compare::report::metrics::ErrorMetrics;
use num_complex::Complex64;
use std::path::Path;
use tricyclic::TimeGrid;
use tricyclic::budget::Step;

/// One coefficient nonlinear in the angle: the scalar line of the bundled
/// case it replaces (if any), its deck column's name and law (alpha_t in
/// rad), and the mass it needs (for a force).
struct Nonlinearity {
    replaces: Option<&'static str>,
    column: &'static str,
    law: fn(f64) -> f64,
    mass: Option<f64>,
}

/// The bundled case released at `alpha0_deg` with the column of `n` as an
/// inline `[aero.deck]`: one Mach row (the flight's 4.48 lies beyond it,
/// where the row holds), every 1 deg to 40 deg.
fn case_with(n: &Nonlinearity, alpha0_deg: f64) -> Case {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/vaughn1968_tricyclic_nogravity.toml");
    let mut text = std::fs::read_to_string(&file).expect("the bundled case");
    if let Some(line) = n.replaces {
        assert!(text.contains(line), "{line}");
        text = text.replace(line, "");
    }
    if let Some(m) = n.mass {
        // The last key of [vehicle], which comes before [aero].
        text = text.replacen("\n[aero]", &format!("mass = {m:?}\n\n[aero]"), 1);
    }
    let alpha: Vec<String> = (0..=40).map(|a| format!("{a}.0")).collect();
    let row: Vec<String> = (0..=40)
        .map(|a| format!("{:?}", (n.law)(f64::from(a).to_radians())))
        .collect();
    text.push_str(&format!(
        "\n[aero.deck]\nmach = [4.0]\nalpha_deg = [{}]\n{} = [[{}]]\n",
        alpha.join(", "),
        n.column,
        row.join(", ")
    ));
    let mut case = ValidCase::parse(&text, "deck.toml")
        .unwrap_or_else(|e| panic!("{}: {e}", n.column))
        .into_case();
    assert_eq!(case.vehicle.mass, n.mass);
    case.initial.alpha_deg = alpha0_deg;
    case
}

/// rel_max against the 6-DOF of the budget's `varying` (linear) and
/// `nonlinear` (quasi-linear) steps.
fn errors(case: &Case) -> (f64, f64) {
    let valid = ValidCase::new(case.clone()).expect("a valid case");
    assert!(Step::Nonlinear.applies(valid.theory()));
    let grid = TimeGrid::new(0.0, 3.0, 0.01).unwrap();
    let run = valid.simulator().run(&grid).expect("the 6-DOF run");
    let times: Vec<f64> = run.samples.iter().map(|s| s.t_s).collect();
    let six: Vec<Complex64> = run.samples.iter().map(|s| s.xi).collect();
    let budget = tricyclic::budget::budget(valid.theory(), &grid, valid.segments());
    let rel = |step: Step| {
        let (_, xi) = budget
            .iter()
            .find(|(s, _)| *s == step)
            .expect("every step is in the budget");
        let xi = xi.as_ref().expect("the step runs");
        ErrorMetrics::new(&times, xi, &six)
            .rel_max
            .expect("the 6-DOF moves")
    };
    (rel(Step::Varying), rel(Step::Nonlinear))
}

/// Checks that the quasi-linear theory beats the linear one by `factor` at
/// each release angle, printing the measurements.
fn check(name: &str, n: &Nonlinearity, factors: [(f64, f64); 2]) {
    for (alpha0, factor) in factors {
        let (linear, quasi) = errors(&case_with(n, alpha0));
        eprintln!(
            "{name} at {alpha0} deg: linear {linear:.4e}, quasi-linear {quasi:.4e}, factor {:.2}",
            linear / quasi
        );
        assert!(
            quasi * factor < linear,
            "{name} at {alpha0} deg: {quasi} x {factor} vs {linear}"
        );
    }
}

/// Damping growing with the square of the angle, cm_q_plus_alphadot =
/// -1400 (1 + 10 alpha_t^2). Measured: linear 1.061 %, quasi-linear
/// 0.105 % at 10 deg (factor 10.1); 4.06 % and 0.523 % at 20 deg (7.8).
/// The modes' frequency ratio in the damping's average is what makes it:
/// the Table I modes turn in opposite senses (w_k/w_j = -0.82, -1.22); with
/// the ratio taken as 1 (the static moment's average) the quasi-linear
/// theory missed by 1.97 % at 10 deg, worse than the linear one, with the
/// plain mean <H> (ratio 0) by 0.99 % and 3.38 %.
#[test]
fn quasi_linear_damping_meets_the_sixdof_closer_than_the_linear_theory() {
    let n = Nonlinearity {
        replaces: Some("cm_q_plus_alphadot = -1400.0"),
        column: "cm_q_plus_alphadot",
        law: |a| -1400.0 * (1.0 + 10.0 * a * a),
        mass: None,
    };
    check("damping", &n, [(10.0, 5.0), (20.0, 4.0)]);
}

/// A Magnus moment cubic in the angle, cm_magnus = 500 alpha_t^3 (per unit
/// p d/2V). Measured: linear 0.658 %, quasi-linear 0.0393 % at 10 deg
/// (factor 16.8); 2.60 % and 0.0999 % at 20 deg (26.1).
#[test]
fn quasi_linear_magnus_moment_meets_the_sixdof_closer_than_the_linear_theory() {
    let n = Nonlinearity {
        replaces: Some("cm_pbeta = 0.0"),
        column: "cm_magnus",
        law: |a| 500.0 * a * a * a,
        mass: None,
    };
    check("Magnus", &n, [(10.0, 8.0), (20.0, 12.0)]);
}

/// A normal force cubic in the angle, cn = 10 alpha_t + 100 alpha_t^3, on a
/// 10 slug body. Measured: linear 0.725 %, quasi-linear 0.105 % at 10 deg
/// (factor 6.9); 2.65 % and 0.391 % at 20 deg (6.8).
#[test]
fn quasi_linear_normal_force_meets_the_sixdof_closer_than_the_linear_theory() {
    let n = Nonlinearity {
        replaces: None,
        column: "cn",
        law: |a| 10.0 * a + 100.0 * a * a * a,
        mass: Some(10.0),
    };
    check("normal force", &n, [(10.0, 3.5), (20.0, 3.5)]);
}
