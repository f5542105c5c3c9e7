//! Diagrams of the closed-form solution alone: the characteristic-motion
//! families (the report's Figures 10 and 11), one square panel each down
//! the canvas, and the arm diagram (Figure 9).

use super::style::{BLUE, Dash, GREEN, GREY, Look, Marker, PURPLE, VERMILION};
use super::{ALPHA_DESC, BETA_DESC, Curve, Frame, Panel, Shape, deg, square_window, stacked};
use anyhow::Result;
use num_complex::Complex64;
use tricyclic::Solution;

/// A family of alpha-beta curves, one square panel each, titled with its
/// label, stacked down the canvas under `title`: the report's Figures 10
/// and 11.
pub(crate) fn families(title: &str, panels: &[(String, Vec<Complex64>)]) -> Result<String> {
    let panels: Vec<Panel> = panels
        .iter()
        .map(|(label, xi)| {
            let pts: Vec<(f64, f64)> = xi.iter().copied().map(deg).collect();
            let (x, y) = square_window(pts.iter().copied().chain(std::iter::once((0.0, 0.0))));
            Panel {
                title: label.clone(),
                x_desc: BETA_DESC.to_owned(),
                y_desc: ALPHA_DESC.to_owned(),
                shape: Shape::Square,
                x,
                y,
                curves: vec![Curve::new("", Look::line(BLUE, Dash::Solid), pts)],
            }
        })
        .collect();
    stacked(title, &panels)
}

/// The arm diagram (Figure 9): K1 e^{m1 t}, K2 e^{m2 t}, K3 e^{ipt} head to
/// tail from the origin to xi(t), over the path of xi up to t.
pub(crate) fn arms(
    title: &str,
    solution: &Solution,
    t_s: f64,
    path: &[Complex64],
) -> Result<String> {
    let vectors = solution.arm_vectors(t_s);
    let tips = [
        Complex64::new(0.0, 0.0),
        vectors[0],
        vectors[0] + vectors[1],
        vectors[0] + vectors[1] + vectors[2],
    ];
    let pts: Vec<(f64, f64)> = path.iter().copied().map(deg).collect();
    let (xr, yr) = square_window(pts.iter().copied().chain(tips.iter().copied().map(deg)));
    let mut curves = vec![Curve::new(
        "xi up to t",
        Look::line(GREY, Dash::Solid).width(1),
        pts,
    )];
    let arms = [
        ("K1 (nutation)", VERMILION, Dash::Solid, Marker::Dot),
        ("K2 (precession)", GREEN, Dash::Long, Marker::Triangle),
        ("K3 (trim)", PURPLE, Dash::Short, Marker::Square),
    ];
    for (j, (name, color, dash, marker)) in arms.into_iter().enumerate() {
        let look = Look::line(color, dash).width(3).with_marker(marker);
        // The arm's line, and its marker at its tip alone.
        let (tail, tip) = (deg(tips[j]), deg(tips[j + 1]));
        curves.push(Curve::new(name, look, vec![tail, tip]).without_marks());
        curves.push(Curve::new("", look.without_line(), vec![tip]));
    }
    Frame::alpha_beta(title).draw(xr, yr, curves)
}
