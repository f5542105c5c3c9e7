//! A range history's angles in the theory's form, and back (docs/model.md
//! §19, "Range angles").
//!
//! The theory's xi = beta + i alpha is the nose's angle from the flight
//! path. The aerodynamic and total-angle forms of a history
//! (`case::history::AngleForm`) are taken as they are; the body form, the
//! nose's pitch theta and yaw psi in the inertial axes (X downrange, Y
//! right, Z down), is reduced against the path's own turn: the point-mass
//! flight of the case (docs/model.md §18) gives the path's angle gamma(t)
//! above the horizontal, in the vertical plane of X (the 6-DOF's launch
//! plane). With e the nose's unit vector and the path's axes
//!
//! ```text
//! x_p = (cos g, 0, -sin g),   y_p = (0, 1, 0),   z_p = x_p x y_p = (sin g, 0, cos g)
//! e   = (cos theta cos psi, cos theta sin psi, -sin theta)
//! e2  = e . y_p,   e3 = e . z_p,   delta = atan2(sqrt(e2^2 + e3^2), e . x_p)
//! xi  = -(e2 + i e3) delta / sqrt(e2^2 + e3^2)
//! ```
//!
//! the total-angle form against the path: its size the angle between the
//! nose and the path, its direction that of the air's transverse velocity
//! (a nose above the path has alpha > 0, one to its right beta < 0). A
//! station with one angle gives its first-order part, alpha = theta - gamma
//! or beta = -psi cos(gamma) (a yaw psi of the nose turns it by psi cos
//! theta about the path, and theta is gamma to first order). The inverse takes xi back to theta and psi the same way.
//! The path is the point-mass one, not the 6-DOF's: the swerve (the path's
//! own small oscillation under the normal force) is left in the angles, as
//! a range reduction without position data leaves it.

use case::ValidCase;
use case::history::{AngleForm, RangeHistory};
use num_complex::Complex64;
use tricyclic::fit::Observation;

/// The longest step of the point-mass flight between two stations (s).
const PATH_STEP_S: f64 = 0.01;

/// The path's angle above the horizontal gamma (rad) at each of `times`
/// (increasing, from launch at t = 0), from the case's point-mass flight.
pub(crate) fn path_angles(case: &ValidCase, times: &[f64]) -> Result<Vec<f64>, String> {
    let conditions = case.theory();
    let trajectory = conditions.trajectory();
    let mut state = conditions.launch_state();
    let mut t = 0.0;
    let mut out = Vec::with_capacity(times.len());
    for &target in times {
        while t < target {
            let h = (target - t).min(PATH_STEP_S);
            state = trajectory
                .step(&state, h)
                .map_err(|e| format!("the point-mass flight at t = {t} s: {e}"))?;
            t = if h == PATH_STEP_S { t + h } else { target };
        }
        out.push(state.gamma_rad);
    }
    Ok(out)
}

/// The total-angle xi of a nose at pitch `theta`, yaw `psi` (rad) against a
/// path at `gamma` (module docs).
pub(crate) fn total_from_body(theta: f64, psi: f64, gamma: f64) -> Complex64 {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let (sg, cg) = gamma.sin_cos();
    let e = [ct * cp, ct * sp, -st];
    let e1 = e[0] * cg - e[2] * sg;
    let e2 = e[1];
    let e3 = e[0] * sg + e[2] * cg;
    let transverse = e2.hypot(e3);
    let delta = transverse.atan2(e1);
    if transverse > 0.0 {
        -Complex64::new(e2, e3) * (delta / transverse)
    } else {
        Complex64::new(0.0, 0.0)
    }
}

/// The pitch and yaw (rad) of the nose whose total-angle xi against a path
/// at `gamma` is `xi` (the inverse of [`total_from_body`]).
pub(crate) fn body_from_total(xi: Complex64, gamma: f64) -> (f64, f64) {
    let delta = xi.norm();
    let (e2, e3) = if delta > 0.0 {
        let s = -delta.sin() / delta;
        (xi.re * s, xi.im * s)
    } else {
        (0.0, 0.0)
    };
    let e1 = delta.cos();
    let (sg, cg) = gamma.sin_cos();
    // e = e1 x_p + e2 y_p + e3 z_p in the inertial axes.
    let e = [e1 * cg + e3 * sg, e2, -e1 * sg + e3 * cg];
    ((-e[2]).clamp(-1.0, 1.0).asin(), e[1].atan2(e[0]))
}

/// The history's stations with an angle, in the theory's form (module
/// docs); each keeps its index in the history's records.
pub(crate) fn theory_observations(
    case: &ValidCase,
    h: &RangeHistory,
) -> Result<Vec<(usize, Observation)>, String> {
    let with_angle: Vec<usize> = (0..h.records.len())
        .filter(|&i| h.records[i].angles_rad.iter().any(Option::is_some))
        .collect();
    if with_angle.is_empty() {
        return Err(format!("{}: no station has an angle", h.path.display()));
    }
    let gammas = match h.form {
        AngleForm::Body => {
            let times: Vec<f64> = with_angle.iter().map(|&i| h.records[i].t_s).collect();
            Some(path_angles(case, &times)?)
        }
        AngleForm::Aerodynamic | AngleForm::Total => None,
    };
    Ok(with_angle
        .iter()
        .enumerate()
        .map(|(j, &i)| {
            let r = &h.records[i];
            let [a, b] = r.angles_rad;
            let (alpha_rad, beta_rad) = match &gammas {
                None => (a, b),
                Some(g) => {
                    let g = g[j];
                    match (a, b) {
                        (Some(theta), Some(psi)) => {
                            let xi = total_from_body(theta, psi, g);
                            (Some(xi.im), Some(xi.re))
                        }
                        (theta, psi) => (theta.map(|t| t - g), psi.map(|p| -p * g.cos())),
                    }
                }
            };
            (
                i,
                Observation {
                    t_s: r.t_s,
                    beta_rad,
                    alpha_rad,
                },
            )
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_angles_and_the_total_angle_are_inverse_and_first_order_right() {
        for &(theta, psi, gamma) in &[
            (0.3, -0.2, 0.25),
            (0.01, 0.0, 0.0),
            (-0.4, 0.5, -0.1),
            (0.25, 0.0, 0.25),
        ] {
            let xi = total_from_body(theta, psi, gamma);
            let (t, p) = body_from_total(xi, gamma);
            assert!(
                (t - theta).abs() < 1e-14 && (p - psi).abs() < 1e-14,
                "{theta} {psi}"
            );
        }
        // Small angles: alpha = theta - gamma, beta = -psi cos(gamma), to
        // second order.
        let xi = total_from_body(0.2 + 1e-4, -2e-4, 0.2);
        let beta = 2e-4 * 0.2f64.cos();
        assert!(
            (xi.im - 1e-4).abs() < 1e-8 && (xi.re - beta).abs() < 1e-8,
            "{xi}"
        );
        // In the pitch plane the total angle is theta - gamma exactly.
        let xi = total_from_body(0.5, 0.0, 0.1);
        assert!((xi.im - 0.4).abs() < 1e-15 && xi.re.abs() < 1e-15, "{xi}");
    }
}
