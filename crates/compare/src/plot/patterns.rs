//! The report's characteristic-motion families, drawn from the closed-form
//! solution (its Characteristic Motion section).
//!
//! - Figure 10, zero roll: an undamped, non-rolling body (w1 = -w2 = 2 pi
//!   rad/s) released at alpha0 = 10 deg with the sideslip rate beta0' = 0,
//!   w alpha0 / 2 and w alpha0: planar, elliptical and circular motion.
//! - Figure 11, a rolling body with w1 = -1.182 w2 (Ix/I = 0.5, p = 2 rad/s,
//!   M_alpha/I = -35.684 1/s^2, undamped): the arms K1 = i A1, K2 = i A2 with
//!   |K1 w1| > |K2 w2|, = (cusps, the motion stops at the outer points) and <.
//!
//! Each panel is titled with the motion class that [`tricyclic::Classification`]
//! gives it, so the figure also checks the classifier.

use super::diagrams;
use crate::output::write_atomic;
use anyhow::Result;
use num_complex::Complex64;
use std::path::Path;
use tricyclic::{
    Classification, Coefficients, DimensionalDerivatives, InitialYaw, Method, Solution,
};

fn undamped(m_alpha: f64, ix: f64, p: f64) -> Result<Coefficients> {
    Ok(Coefficients::new(DimensionalDerivatives {
        m_alpha,
        m_qa: 0.0,
        m_pb: 0.0,
        m_delta: 0.0,
        ix,
        i: 1.0,
        p_rad_s: p,
        delta_rad: 0.0,
        phi_delta_rad: 0.0,
    })?)
}

fn path(sol: &Solution, t_end: f64, n: usize) -> Vec<Complex64> {
    (0..=n)
        .map(|k| sol.xi(t_end * k as f64 / n as f64))
        .collect()
}

/// Figure 10's panels: (label, xi over one period).
pub(crate) fn figure10() -> Result<Vec<(String, Vec<Complex64>)>> {
    let w = 2.0 * std::f64::consts::PI;
    let c = undamped(-w * w, 0.5, 0.0)?;
    let mut panels = Vec::new();
    for fraction in [0.0, 0.5, 1.0] {
        let beta_dot = fraction * w * 10.0;
        let ic = InitialYaw::from_degrees(10.0, 0.0, 0.0, beta_dot);
        let sol = Solution::new(&c, &ic, Method::Exact)?;
        let class = Classification::of(&sol);
        panels.push((
            format!("beta0' = {beta_dot:.1} deg/s: {}", class.shape),
            path(&sol, 1.0, 400),
        ));
    }
    Ok(panels)
}

/// Figure 11's panels: (label, xi over 3 s).
pub(crate) fn figure11() -> Result<Vec<(String, Vec<Complex64>)>> {
    let c = undamped(-35.684, 0.5, 2.0)?;
    let roots = tricyclic::Roots::exact(&c);
    let (w1, w2) = (roots.m1.im, roots.m2.im);
    let mut panels = Vec::new();
    for (ratio, relation) in [(0.5, ">"), (w1 / -w2, "="), (3.0, "<")] {
        // K1 = i A1, K2 = i A2: xi0 = i (A1 + A2), xi0' = -(w1 A1 + w2 A2).
        let a1 = 10.0 / (1.0 + ratio);
        let a2 = 10.0 - a1;
        let ic = InitialYaw::from_degrees(a1 + a2, 0.0, 0.0, -(w1 * a1 + w2 * a2));
        let sol = Solution::new(&c, &ic, Method::Exact)?;
        let class = Classification::of(&sol);
        panels.push((
            format!(
                "A2/A1 = {ratio:.3}: |K1 w1| {relation} |K2 w2|, {}",
                class.shape
            ),
            path(&sol, 3.0, 1500),
        ));
    }
    Ok(panels)
}

/// Writes `figure10_zero_roll.svg` and `figure11_rolling.svg` into `dir`.
pub(crate) fn draw(dir: &Path) -> Result<()> {
    crate::output::create_folder(dir)?;
    let figures = [
        (
            "figure10_zero_roll.svg",
            diagrams::families("Figure 10: zero roll, w1 = -w2", &figure10()?)?,
        ),
        (
            "figure11_rolling.svg",
            diagrams::families("Figure 11: rolling, w1 = -1.182 w2", &figure11()?)?,
        ),
    ];
    for (name, svg) in figures {
        let file = dir.join(name);
        write_atomic(&file, |w| Ok(w.write_all(svg.as_bytes())?))?;
        crate::terminal::print_line(&crate::text::shown(&file.display().to_string()))?;
    }
    Ok(())
}
