//! Every kind of figure of this module, drawn from the bundled cases and
//! small fixed data, meets the rule the pages hold them to
//! ([`super::readable`]): a change that breaks it is caught here, before
//! results/ is drawn again (tests/it/figures_readable.rs holds the
//! committed figures to it). The sweeps' figures have their own test
//! (`sweep::plots`).

use super::readable::problems;
use super::{amplitude, comparison, diagrams, fit, identify, patterns};
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use case::ValidCase;
use num_complex::Complex64;
use std::path::Path;
use tricyclic::Method;
use tricyclic::fit::Observation;

/// Fails naming `name` and every problem of `svg`.
pub(crate) fn assert_readable(name: &str, svg: &str) {
    let found = problems(svg);
    assert!(found.is_empty(), "{name}: {found:#?}");
}

/// Whether `svg` shows `text` (as the SVG escapes it).
pub(crate) fn shows(svg: &str, text: &str) -> bool {
    let escaped = text
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;");
    svg.contains(&escaped)
}

/// The bundled case `name`.
fn bundled(name: &str) -> ValidCase {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    // The bundled cases are valid (their own tests say so).
    ValidCase::load(root.join(name)).unwrap()
}

#[test]
fn a_comparisons_figures_are_readable_on_a_phone() {
    let case = bundled("vaughn1968_tricyclic.toml");
    let cmp = Comparison::sixdof(&case, Method::Exact, *case.grid()).unwrap();
    let summary = CaseSummary::new(&cmp);
    let fine = cmp.fine_run().unwrap();
    assert_readable("alpha_beta", &comparison::alpha_beta(&cmp, &fine).unwrap());
    assert_readable("error", &comparison::error(&cmp, &fine).unwrap());
    let budget = comparison::error_budget(&summary, 0.7).unwrap();
    assert!(budget.contains("agreement 0.7 %"), "the case's agreement");
    assert_readable("error_budget", &budget);
    let fitted = cmp.fitted().unwrap();
    let svg = fit::fit(&fitted, &cmp.truth.observations()).unwrap();
    assert_readable("fit", &svg);
}

#[test]
fn the_amplitude_figures_are_readable_on_a_phone() {
    let case = bundled("cubic_static_moment.toml");
    let cmp = Comparison::sixdof(&case, Method::Exact, *case.grid()).unwrap();
    let summary = CaseSummary::with_fit(&cmp);
    let run = tricyclic::budget::amplitude(case.theory(), &cmp.grid, case.segments()).unwrap();
    let plane = amplitude::plane(&cmp, &summary, &run).unwrap();
    assert_readable("amplitude_plane", &plane);
    assert_readable("arms", &amplitude::arms(&cmp, &summary, &run).unwrap());
}

#[test]
fn the_diagrams_are_readable_on_a_phone() {
    let ten = diagrams::families("Figure 10", &patterns::figure10().unwrap()).unwrap();
    assert_readable("figure 10", &ten);
    let eleven = diagrams::families("Figure 11", &patterns::figure11().unwrap()).unwrap();
    assert_readable("figure 11", &eleven);
    let case = bundled("vaughn1968_tricyclic.toml");
    let solution = case.solve(Method::Exact).unwrap();
    let path: Vec<Complex64> = (0..=100).map(|k| solution.xi(0.005 * k as f64)).collect();
    let title = "vaughn1968-tricyclic: t = 0.5 s, exact";
    let arms = diagrams::arms(title, &solution, 0.5, &path).unwrap();
    assert_readable("arm diagram", &arms);
}

#[test]
fn an_identifications_flight_is_readable_on_a_phone() {
    let dense = |amp: f64| -> Vec<(f64, Complex64)> {
        (0..=300)
            .map(|k| {
                let t = k as f64 * 0.01;
                (t, Complex64::from_polar(amp, 6.0 * t))
            })
            .collect()
    };
    let (sixdof, linear) = (dense(0.1), dense(0.102));
    let data: Vec<Observation> = (0..=60)
        .map(|k| {
            let t = k as f64 * 0.05;
            Observation::complete(t, Complex64::from_polar(0.1, 6.0 * t + 0.01))
        })
        .collect();
    let figure = identify::FlightFigure {
        title: "flight[1]: a-long-history-name.csv with range-shell.toml",
        names: ["theta", "psi"],
        data: &data,
        sixdof: &sixdof,
        linear: Some(&linear),
        sixdof_at_data: None,
        linear_at_data: None,
    };
    assert_readable("flight", &identify::flight(&figure).unwrap());
}
