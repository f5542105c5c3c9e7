//! Fitting a history (docs/model.md §19): the checks of the history, the
//! Levenberg-Marquardt iteration of the roots on the projected residual,
//! and the choice of its start: the roots given (the case's theory) and,
//! when their fit leaves more than the data's noise, the data's own
//! estimate.

use super::model::{FitOptions, Observation, Theta};
use super::projection::Problem;
use super::result::{Fit, FitError, Start};
use super::start::{estimate_roots, noise_level};
use num_complex::Complex64;

impl Problem<'_> {
    /// Levenberg-Marquardt from `start`.
    fn solve(&self, start: Theta, origin: Start) -> Result<Fit, FitError> {
        let mut theta = start;
        let mut basis = Vec::with_capacity(self.obs.len());
        let mut e = self
            .evaluate(&theta, &mut basis)
            .ok_or(FitError::Degenerate)?;
        let mut mu = 1e-3;
        let mut iterations = 0;
        'outer: for _ in 0..MAX_ITERATIONS {
            iterations += 1;
            let Some((jtj, g)) = self.normal(&e) else {
                break;
            };
            if e.ssr == 0.0 || g.iter().all(|&v| v == 0.0) {
                break;
            }
            for _ in 0..40 {
                let mut a = jtj;
                for n in 0..5 {
                    a[(n, n)] += mu * jtj[(n, n)].max(1e-300);
                }
                let Some(step) = a.cholesky().map(|ch| ch.solve(&g)) else {
                    mu *= 10.0;
                    continue;
                };
                // The decrease the linearised model predicts for this step:
                // once it is below 1e-10 of the cost, the cost is at its
                // minimum to well within the standard errors.
                let predicted = 2.0 * step.dot(&g) - (step.transpose() * jtj * step)[(0, 0)];
                if predicted <= 1e-10 * e.ssr.max(1e-30 * self.scale) {
                    break 'outer;
                }
                let next = theta + step;
                if let Some(next_e) = self.evaluate(&next, &mut basis)
                    && next_e.ssr < e.ssr
                {
                    let converged = (e.ssr - next_e.ssr) <= 1e-15 * e.ssr
                        || step.norm() <= 1e-14 * (1.0 + theta.norm());
                    theta = next;
                    e = next_e;
                    mu = (mu / 10.0).max(1e-15);
                    if converged {
                        break 'outer;
                    }
                    continue 'outer;
                }
                mu *= 10.0;
                if mu > 1e30 {
                    break;
                }
            }
            // No step lowers the cost: a minimum to rounding.
            break;
        }
        Ok(Fit::at_solution(self, theta, &e, iterations, origin))
    }
}

/// Most Levenberg-Marquardt iterations.
const MAX_ITERATIONS: usize = 200;

/// Checks a history: finite times and angles, increasing times, more
/// angles than the fit's unknowns.
fn check(obs: &[Observation], unknowns: usize) -> Result<(), FitError> {
    for (index, o) in obs.iter().enumerate() {
        let finite = o.t_s.is_finite()
            && o.beta_rad.is_none_or(f64::is_finite)
            && o.alpha_rad.is_none_or(f64::is_finite);
        if !finite {
            return Err(FitError::NotFinite { index });
        }
        if index > 0 && o.t_s <= obs[index - 1].t_s {
            return Err(FitError::NotIncreasing { index });
        }
    }
    let angles: usize = obs.iter().map(Observation::angles).sum();
    if angles <= unknowns {
        return Err(FitError::TooFew { angles, unknowns });
    }
    Ok(())
}

/// Fits the motion to a history with spin `p` (rad/s; the start when it is
/// fitted), from the roots `start`.
pub fn fit(
    obs: &[Observation],
    p: f64,
    start: (Complex64, Complex64),
    options: FitOptions,
) -> Result<Fit, FitError> {
    fit_from(obs, p, Some(start), options)
}

/// Fits the motion to a history, from the roots `given` (the case's theory)
/// and, when none are given or their fit leaves a residual well above the
/// data's noise ([`noise_level`]: more than three times it, and more than
/// 1 % of the angles' RMS), also from the data's own estimate (Prony's
/// method, `estimate_roots`), keeping the better fit. Options that
/// contradict each other ([`FitOptions::validate`]) are refused.
pub fn fit_from(
    obs: &[Observation],
    p: f64,
    given: Option<(Complex64, Complex64)>,
    options: FitOptions,
) -> Result<Fit, FitError> {
    let options = options.validate()?;
    if !p.is_finite() {
        return Err(FitError::Spin(p));
    }
    let problem = Problem::new(obs, options);
    check(obs, problem.unknowns())?;
    let theta = |(m1, m2): (Complex64, Complex64)| Theta::new(m1.re, m1.im, m2.re, m2.im, p);
    let first = given.map(|g| problem.solve(theta(g), Start::Given));
    if let Some(Ok(f)) = &first {
        let angles = f.angles.max(1) as f64;
        let rms = (f.ssr / angles).sqrt();
        let data_rms = (problem.scale / angles).sqrt();
        let noise = noise_level(obs).unwrap_or(0.0);
        if rms <= (3.0 * noise).max(0.01 * data_rms) {
            return Ok(f.clone());
        }
    }
    let second = estimate_roots(obs, p, options.terms)
        .filter(|&e| given.is_none_or(|g| far(g, e)))
        .map(|e| problem.solve(theta(e), Start::Data));
    match (first, second) {
        (Some(Ok(a)), Some(Ok(b))) => Ok(if b.ssr < a.ssr { b } else { a }),
        (Some(Ok(a)), _) => Ok(a),
        (_, Some(Ok(b))) => Ok(b),
        (Some(Err(e)), _) => Err(e),
        (None, Some(Err(e))) => Err(e),
        (None, None) => Err(FitError::NoStart),
    }
}

/// Whether two pairs of roots are far apart: either mode's frequency (the
/// modes ordered by |w|) off by more than 25 % of the larger.
pub(super) fn far(a: (Complex64, Complex64), b: (Complex64, Complex64)) -> bool {
    let order = |(x, y): (Complex64, Complex64)| {
        if x.im.abs() >= y.im.abs() {
            (x, y)
        } else {
            (y, x)
        }
    };
    let (a, b) = (order(a), order(b));
    let off = |u: Complex64, v: Complex64| (u.im - v.im).abs() > 0.25 * u.im.abs().max(v.im.abs());
    off(a.0, b.0) || off(a.1, b.1)
}
