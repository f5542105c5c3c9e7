//! The figure of the three angle forms of one flight
//! (`docs/figures/angle_forms.svg`, docs/guide.md, Identification): a
//! 6-DOF run drawn as each history form holds it, the non-rolling
//! aerodynamic angles (alpha against beta), the total-angle form xi_6 and
//! the body axis's pitch and yaw in the inertial axes (theta against psi),
//! each panel in its own degrees on one scale, stacked down the canvas.

use super::style::{BLUE, Dash, Look};
use super::{Curve, Panel, Shape, angle_desc, stacked};
use anyhow::Result;

/// A panel: its title, its angles' names (vertical, horizontal) and its
/// points (horizontal, vertical; deg).
type Form<'a> = (&'a str, [&'a str; 2], Vec<(f64, f64)>);

/// The SVG text of the figure of `samples` (one 6-DOF run), titled `title`.
fn figure(title: &str, samples: &[sixdof::Sample]) -> Result<String> {
    let forms: [Form; 3] = [
        (
            "aerodynamic: alpha_deg, beta_deg",
            ["alpha", "beta"],
            samples
                .iter()
                .map(|s| (s.beta_rad.to_degrees(), s.alpha_rad.to_degrees()))
                .collect(),
        ),
        (
            "total: xi_alpha_deg, xi_beta_deg",
            ["xi_alpha", "xi_beta"],
            samples
                .iter()
                .map(|s| (s.xi.re.to_degrees(), s.xi.im.to_degrees()))
                .collect(),
        ),
        (
            "body: theta_deg, psi_deg",
            ["theta", "psi"],
            samples
                .iter()
                .map(|s| (s.yaw_rad().to_degrees(), s.pitch_rad().to_degrees()))
                .collect(),
        ),
    ];
    // One scale for every panel: the largest span of any, about each
    // panel's own centre.
    let span = forms
        .iter()
        .flat_map(|(_, _, p)| {
            let (x0, x1, y0, y1) = p.iter().fold(
                (
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                ),
                |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
            );
            [x1 - x0, y1 - y0]
        })
        .fold(0.0_f64, f64::max)
        * 1.1;
    let panels: Vec<Panel> = forms
        .into_iter()
        .map(|(name, [a, b], points)| {
            let centre = |f: fn(&(f64, f64)) -> f64| {
                let (lo, hi) = points
                    .iter()
                    .map(f)
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                        (a.min(v), b.max(v))
                    });
                0.5 * (lo + hi)
            };
            let (cx, cy) = (centre(|p| p.0), centre(|p| p.1));
            Panel {
                title: name.to_owned(),
                x_desc: angle_desc(b),
                y_desc: angle_desc(a),
                shape: Shape::Square,
                x: cx - span / 2.0..cx + span / 2.0,
                y: cy - span / 2.0..cy + span / 2.0,
                curves: vec![Curve::new("", Look::line(BLUE, Dash::Solid), points)],
            }
        })
        .collect();
    stacked(title, &panels)
}

#[cfg(test)]
mod tests {
    use super::*;
    use case::ValidCase;
    use std::path::Path;

    /// docs/figures/angle_forms.svg is this figure of the bundled 30 deg
    /// case (`REGENERATE_FIGURES=1` rewrites it): the forms differ by a few
    /// percent of the angle at 30 deg, and the body form by the path too.
    #[test]
    fn the_angle_forms_figure_in_the_docs_is_fresh() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let case = ValidCase::load(root.join("cases/large_angle_30deg_sine.toml")).unwrap();
        // The case's 1.1 s on a grid fine enough for a smooth curve.
        let grid = flight::TimeGrid::with_len(0.0, 0.002, 551).unwrap();
        let run = crate::report::sixdof::run(&case, &grid).unwrap();
        let svg = figure(
            "One 6-DOF flight in the three history forms (the Table I vehicle at 30 deg)",
            &run.samples,
        )
        .unwrap();
        let path = root.join("docs/figures/angle_forms.svg");
        if std::env::var_os("REGENERATE_FIGURES").is_some() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &svg).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == svg,
            "{} is stale: REGENERATE_FIGURES=1 cargo test -p compare --lib rewrites it",
            path.display()
        );
    }
}
