//! Fitting the tricyclic motion to an angle history: the modes and arms
//! that best explain measured xi(t_k) (docs/model.md §19).
//!
//! The model is
//!
//! ```text
//! xi(t) = K1 e^{m1 t} + K2 e^{m2 t} + K3 e^{ipt} + K0,    m_j = lambda_j + i w_j
//! ```
//!
//! with p known. The arms enter linearly once the roots are fixed, so for
//! given (lambda1, w1, lambda2, w2) they are the complex linear least-squares
//! solution (variable projection); only the four real root parameters are
//! iterated, by Levenberg-Marquardt on the projected residual (written here
//! on fixed-size nalgebra matrices: four unknowns do not need a
//! least-squares crate). The trim arm K3 and the constant K0 can each be
//! left out. Standard errors of the roots come from the Jacobian of the
//! projected residual and the residual variance.

use crate::error::{Quantity, Result, TricyclicError};
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;

/// What the fit includes besides the two modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FitTerms {
    /// The trim arm K3 e^{ipt}.
    pub trim: bool,
    /// The constant arm K0 (yaw of repose).
    pub repose: bool,
}

impl Default for FitTerms {
    fn default() -> Self {
        Self {
            trim: true,
            repose: true,
        }
    }
}

/// The fitted motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// m1 = lambda1 + i w1 (1/s).
    pub m1: Complex64,
    /// m2 = lambda2 + i w2 (1/s).
    pub m2: Complex64,
    /// Standard errors of (lambda1, w1, lambda2, w2).
    pub root_se: [f64; 4],
    /// The arms K1, K2, K3, K0 (rad; 0 where left out).
    pub arms: [Complex64; 4],
    /// Root mean square of |xi_data - xi_fit| (rad).
    pub residual_rms: f64,
    /// Levenberg-Marquardt iterations taken.
    pub iterations: usize,
}

/// The basis functions at time t for roots (m1, m2), spin p and `terms`.
fn basis(t: f64, m1: Complex64, m2: Complex64, p: f64, terms: FitTerms) -> [Complex64; 4] {
    let zero = Complex64::new(0.0, 0.0);
    [
        (m1 * t).exp(),
        (m2 * t).exp(),
        if terms.trim {
            Complex64::from_polar(1.0, p * t)
        } else {
            zero
        },
        if terms.repose {
            Complex64::new(1.0, 0.0)
        } else {
            zero
        },
    ]
}

/// The linear least-squares arms K1, K2, K3, K0 of `xi` at `times` for
/// fixed roots `m1`, `m2` and spin `p` (0 where `terms` leaves an arm
/// out), or `None` when they are not determined.
pub fn arms(
    times: &[f64],
    xi: &[Complex64],
    (m1, m2): (Complex64, Complex64),
    p: f64,
    terms: FitTerms,
) -> Option<[Complex64; 4]> {
    let mut ata = Matrix4::<Complex64>::zeros();
    let mut atb = Vector4::<Complex64>::zeros();
    for (&t, &y) in times.iter().zip(xi) {
        let row = basis(t, m1, m2, p, terms);
        for i in 0..4 {
            for j in 0..4 {
                ata[(i, j)] += row[i].conj() * row[j];
            }
            atb[i] += row[i].conj() * y;
        }
    }
    // Left-out terms: a unit diagonal keeps the system regular, their arm 0.
    for (i, used) in [(2, terms.trim), (3, terms.repose)] {
        if !used {
            ata[(i, i)] = Complex64::new(1.0, 0.0);
        }
    }
    let c = ata.lu().solve(&atb)?;
    Some([c[0], c[1], c[2], c[3]])
}

/// The linear least-squares arms for fixed roots, and the residual.
fn project(
    times: &[f64],
    xi: &[Complex64],
    theta: &Vector4<f64>,
    p: f64,
    terms: FitTerms,
    residual: &mut Vec<f64>,
) -> Option<[Complex64; 4]> {
    let (m1, m2) = (
        Complex64::new(theta[0], theta[1]),
        Complex64::new(theta[2], theta[3]),
    );
    let arms = arms(times, xi, (m1, m2), p, terms)?;
    residual.clear();
    for (&t, &y) in times.iter().zip(xi) {
        let row = basis(t, m1, m2, p, terms);
        let r = y - (0..4).map(|i| row[i] * arms[i]).sum::<Complex64>();
        residual.push(r.re);
        residual.push(r.im);
    }
    residual.iter().all(|v| v.is_finite()).then_some(arms)
}

fn sum_sq(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Fits the motion to `xi` at `times` (rad, s) with spin `p`, starting from
/// the roots `m1`, `m2`.
pub fn fit(
    times: &[f64],
    xi: &[Complex64],
    p: f64,
    start: (Complex64, Complex64),
    terms: FitTerms,
) -> Result<Fit> {
    let unknowns = 4 + 2 * (2 + usize::from(terms.trim) + usize::from(terms.repose));
    if times.len() != xi.len() || 2 * times.len() <= unknowns {
        return Err(TricyclicError::InvalidInput {
            quantity: Quantity::Alpha0,
            rule: "a history of more points than half the fit's unknowns, with one angle per time",
            value: times.len() as f64,
        });
    }
    let mut theta = Vector4::new(start.0.re, start.0.im, start.1.re, start.1.im);
    let (mut r, mut trial) = (Vec::new(), Vec::new());
    let bad = || TricyclicError::InvalidInput {
        quantity: Quantity::Alpha0,
        rule: "a history the tricyclic motion can be fitted to (finite, not degenerate)",
        value: f64::NAN,
    };
    let mut arms = project(times, xi, &theta, p, terms, &mut r).ok_or_else(bad)?;
    let mut cost = sum_sq(&r);
    let mut mu = 1e-3;
    let mut iterations = 0;
    let mut jac = vec![[0.0; 4]; r.len()];
    let jacobian =
        |theta: &Vector4<f64>, r: &[f64], jac: &mut [[f64; 4]], scratch: &mut Vec<f64>| {
            for k in 0..4 {
                let h = 1e-7 * theta[k].abs().max(1e-3);
                let mut shifted = *theta;
                shifted[k] += h;
                if project(times, xi, &shifted, p, terms, scratch).is_none() {
                    return false;
                }
                for (row, (a, b)) in jac.iter_mut().zip(scratch.iter().zip(r)) {
                    row[k] = (a - b) / h;
                }
            }
            true
        };
    for _ in 0..200 {
        iterations += 1;
        if !jacobian(&theta, &r, &mut jac, &mut trial) {
            return Err(bad());
        }
        let mut jtj = Matrix4::<f64>::zeros();
        let mut jtr = Vector4::<f64>::zeros();
        for (row, &ri) in jac.iter().zip(&r) {
            for i in 0..4 {
                for j in 0..4 {
                    jtj[(i, j)] += row[i] * row[j];
                }
                jtr[i] += row[i] * ri;
            }
        }
        let mut improved = false;
        for _ in 0..30 {
            let mut a = jtj;
            for i in 0..4 {
                a[(i, i)] += mu * jtj[(i, i)].max(1e-30);
            }
            let Some(step) = a.lu().solve(&(-jtr)) else {
                mu *= 10.0;
                continue;
            };
            let next = theta + step;
            if let Some(next_arms) = project(times, xi, &next, p, terms, &mut trial) {
                let next_cost = sum_sq(&trial);
                if next_cost < cost {
                    let converged = (cost - next_cost) <= 1e-15 * cost.max(1e-300)
                        || step.norm() <= 1e-13 * theta.norm().max(1e-12);
                    theta = next;
                    arms = next_arms;
                    std::mem::swap(&mut r, &mut trial);
                    cost = next_cost;
                    mu = (mu / 10.0).max(1e-12);
                    improved = true;
                    if converged {
                        return Ok(finish(times, theta, arms, &r, &jac, unknowns, iterations));
                    }
                    break;
                }
            }
            mu *= 10.0;
        }
        if !improved {
            break;
        }
    }
    if !jacobian(&theta, &r, &mut jac, &mut trial) {
        return Err(bad());
    }
    Ok(finish(times, theta, arms, &r, &jac, unknowns, iterations))
}

/// The fit's report: roots, their standard errors, arms, residual.
fn finish(
    times: &[f64],
    theta: Vector4<f64>,
    arms: [Complex64; 4],
    r: &[f64],
    jac: &[[f64; 4]],
    unknowns: usize,
    iterations: usize,
) -> Fit {
    let ssr = sum_sq(r);
    let dof = (r.len() - unknowns).max(1) as f64;
    let variance = ssr / dof;
    let mut jtj = Matrix4::<f64>::zeros();
    for row in jac {
        for i in 0..4 {
            for j in 0..4 {
                jtj[(i, j)] += row[i] * row[j];
            }
        }
    }
    let root_se = jtj.try_inverse().map_or([f64::NAN; 4], |inv| {
        std::array::from_fn(|i| (variance * inv[(i, i)]).sqrt())
    });
    Fit {
        m1: Complex64::new(theta[0], theta[1]),
        m2: Complex64::new(theta[2], theta[3]),
        root_se,
        arms,
        residual_rms: (ssr / times.len() as f64).sqrt(),
        iterations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::method::Method;
    use crate::reference::{table1, table1_initial};
    use crate::solution::Solution;

    /// The theory's own noiseless history, fitted from roots 5 % off,
    /// gives back its roots and arms to 1e-8 relative.
    #[test]
    fn round_trip_recovers_the_theorys_roots_and_arms() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let times: Vec<f64> = (0..200).map(|k| 0.015 * k as f64).collect();
        let xi: Vec<Complex64> = times.iter().map(|&t| s.xi(t)).collect();
        let r = s.roots();
        let start = (r.m1 * 1.05, r.m2 * 0.95);
        let terms = FitTerms {
            trim: true,
            repose: false,
        };
        let f = fit(&times, &xi, c.p(), start, terms).unwrap();
        let rel = |a: Complex64, b: Complex64| (a - b).norm() / b.norm();
        assert!(rel(f.m1, r.m1) < 1e-8, "m1 {} vs {}", f.m1, r.m1);
        assert!(rel(f.m2, r.m2) < 1e-8, "m2 {} vs {}", f.m2, r.m2);
        let arms = s.arms();
        assert!(rel(f.arms[0], arms.k1) < 1e-8 && rel(f.arms[1], arms.k2) < 1e-8);
        assert!(
            rel(f.arms[2], arms.k3) < 1e-7,
            "K3 {} vs {}",
            f.arms[2],
            arms.k3
        );
        assert!(f.residual_rms < 1e-12, "{}", f.residual_rms);
    }

    /// The standard errors mean what they say: with Gaussian noise of
    /// 0.01 deg on each angle of 200 points over 3 s, the true roots lie
    /// within one standard error in about 68 % of 200 seeded fits and within
    /// two in about 95 %.
    #[test]
    fn standard_errors_cover_the_truth_as_often_as_they_should() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let r = *s.roots();
        let truth = [r.m1.re, r.m1.im, r.m2.re, r.m2.im];
        let times: Vec<f64> = (0..200).map(|k| 0.015 * k as f64).collect();
        let sigma = 0.01f64.to_radians();
        let mut state: u64 = 0x5EED;
        let mut uniform = move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut within1, mut within2, mut total) = ([0usize; 4], [0usize; 4], 0);
        for _ in 0..200 {
            let xi: Vec<Complex64> = times
                .iter()
                .map(|&t| {
                    // Box-Muller: two independent normal deviates.
                    let (u1, u2) = (uniform().max(1e-300), uniform());
                    let radius = (-2.0 * u1.ln()).sqrt() * sigma;
                    let angle = 2.0 * std::f64::consts::PI * u2;
                    s.xi(t) + Complex64::from_polar(radius, angle)
                })
                .collect();
            let terms = FitTerms {
                trim: true,
                repose: false,
            };
            let f = fit(&times, &xi, c.p(), (r.m1, r.m2), terms).unwrap();
            let got = [f.m1.re, f.m1.im, f.m2.re, f.m2.im];
            for i in 0..4 {
                let z = ((got[i] - truth[i]) / f.root_se[i]).abs();
                within1[i] += usize::from(z <= 1.0);
                within2[i] += usize::from(z <= 2.0);
            }
            total += 1;
        }
        for i in 0..4 {
            let (p1, p2) = (
                within1[i] as f64 / total as f64,
                within2[i] as f64 / total as f64,
            );
            assert!(
                (0.60..=0.76).contains(&p1),
                "parameter {i}: {p1} within 1 SE"
            );
            assert!(
                (0.90..=0.99).contains(&p2),
                "parameter {i}: {p2} within 2 SE"
            );
        }
    }

    /// Too short a history is an error, not a fit.
    #[test]
    fn too_few_points_are_refused() {
        let t = [0.0, 0.1, 0.2];
        let xi = [Complex64::new(0.1, 0.0); 3];
        let start = (Complex64::new(-0.1, 7.0), Complex64::new(-0.1, -5.0));
        assert!(fit(&t, &xi, 37.7, start, FitTerms::default()).is_err());
    }
}
