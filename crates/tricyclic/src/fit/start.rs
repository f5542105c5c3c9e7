//! Where the data put the roots, for a fit without a start (docs/model.md
//! §19): the noise level of a history's angles, and the two modes'
//! frequencies and damping by Prony's method at several lags.

use super::model::{FitOptions, FitTerms, Observation, Theta};
use super::projection::Problem;
use num_complex::Complex64;

/// The noise of a history's angles, per angle (rad): each complete point
/// against the straight line through its neighbours, whose difference is,
/// for white noise of deviation s and a smooth motion sampled finely,
/// s^2 (1 + w^2 + (1 - w)^2) per angle (w the interpolation weight). An
/// upper bound when the sampling is coarse. `None` with fewer than three
/// complete points.
pub fn noise_level(obs: &[Observation]) -> Option<f64> {
    let pts: Vec<(f64, Complex64)> = obs
        .iter()
        .filter_map(|o| Some((o.t_s, Complex64::new(o.beta_rad?, o.alpha_rad?))))
        .collect();
    let mut sum = 0.0;
    let mut n = 0usize;
    for w in pts.windows(3) {
        let (t0, z0) = w[0];
        let (t1, z1) = w[1];
        let (t2, z2) = w[2];
        let span = t2 - t0;
        if span <= 0.0 || span.is_nan() {
            continue;
        }
        let a = (t2 - t1) / span;
        let d = z1 - (z0 * a + z2 * (1.0 - a));
        sum += d.norm_sqr() / (2.0 * (1.0 + a * a + (1.0 - a) * (1.0 - a)));
        n += 1;
    }
    (n > 0).then(|| (sum / n as f64).sqrt())
}

/// Most points of the uniform resampling behind [`estimate_roots`].
const ESTIMATE_MAX_POINTS: usize = 20_000;

/// The two modes' roots as the data show them (Prony's method): the
/// complete points resampled on a uniform grid at their median spacing dt,
/// the trim (e^{ip L dt}) and constant arms filtered out by differences at
/// a lag of L samples, and the two-term linear recurrence of what remains
/// fitted by least squares; its characteristic roots z give
/// m = ln(z) / (L dt). Differences amplify noise most at short lags and
/// alias fast modes at long ones, so the lags L = 1, 2, 4, ... (up to a
/// sixth of the history) are each tried and the pair whose fitted arms
/// leave the smallest residual is kept. `None` when there are too few
/// points or every recurrence is degenerate.
pub(crate) fn estimate_roots(
    obs: &[Observation],
    p: f64,
    terms: FitTerms,
) -> Option<(Complex64, Complex64)> {
    let pts: Vec<(f64, Complex64)> = obs
        .iter()
        .filter_map(|o| Some((o.t_s, Complex64::new(o.beta_rad?, o.alpha_rad?))))
        .filter(|(t, z)| t.is_finite() && z.re.is_finite() && z.im.is_finite())
        .collect();
    if pts.len() < 8 {
        return None;
    }
    let mut gaps: Vec<f64> = pts.windows(2).map(|w| w[1].0 - w[0].0).collect();
    gaps.sort_by(f64::total_cmp);
    let span = pts[pts.len() - 1].0 - pts[0].0;
    let dt = gaps[gaps.len() / 2].max(span / ESTIMATE_MAX_POINTS as f64);
    if !(dt > 0.0 && span > 0.0) {
        return None;
    }
    let n = ((span / dt).floor() as usize + 1).min(ESTIMATE_MAX_POINTS);
    if n < 8 {
        return None;
    }
    // Linear interpolation on the uniform grid.
    let mut x = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let t = pts[0].0 + k as f64 * dt;
        while j + 2 < pts.len() && pts[j + 1].0 < t {
            j += 1;
        }
        let (t0, z0) = pts[j];
        let (t1, z1) = pts[j + 1];
        let w = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        x.push(z0 + (z1 - z0) * w);
    }
    let problem = Problem::new(
        obs,
        FitOptions {
            terms,
            fit_spin: false,
        },
    );
    let mut basis = Vec::with_capacity(obs.len());
    let mut best: Option<((Complex64, Complex64), f64)> = None;
    let mut lag = 1;
    while 6 * lag < n {
        if let Some(roots) = prony(&x, lag, dt, p, terms) {
            let theta = Theta::new(roots.0.re, roots.0.im, roots.1.re, roots.1.im, p);
            if let Some(e) = problem.evaluate(&theta, &mut basis)
                && best.is_none_or(|(_, ssr)| e.ssr < ssr)
            {
                best = Some((roots, e.ssr));
            }
        }
        lag *= 2;
    }
    best.map(|(roots, _)| roots)
}

/// Prony's estimate at one lag (see [`estimate_roots`]), the faster mode
/// first.
fn prony(
    x: &[Complex64],
    lag: usize,
    dt: f64,
    p: f64,
    terms: FitTerms,
) -> Option<(Complex64, Complex64)> {
    let h = lag as f64 * dt;
    let mut y: Vec<Complex64> = x.to_vec();
    if terms.trim {
        let zp = Complex64::from_polar(1.0, p * h);
        y = (lag..y.len()).map(|k| y[k] - zp * y[k - lag]).collect();
    }
    if terms.repose {
        y = (lag..y.len()).map(|k| y[k] - y[k - lag]).collect();
    }
    // y[k + 2 lag] = c1 y[k + lag] + c0 y[k] by least squares.
    let zero = Complex64::new(0.0, 0.0);
    let (mut a11, mut a12, mut a22) = (0.0, zero, 0.0);
    let (mut b1, mut b2) = (zero, zero);
    for k in 2 * lag..y.len() {
        let (u, v, target) = (y[k - lag], y[k - 2 * lag], y[k]);
        a11 += u.norm_sqr();
        a12 += u.conj() * v;
        a22 += v.norm_sqr();
        b1 += u.conj() * target;
        b2 += v.conj() * target;
    }
    let det = a11 * a22 - a12.norm_sqr();
    if !(det > 1e-12 * a11 * a22 && det.is_finite()) {
        return None;
    }
    let c1 = (b1 * a22 - a12 * b2) / det;
    let c0 = (b2 * a11 - a12.conj() * b1) / det;
    // z^2 - c1 z - c0 = 0.
    let disc = (c1 * c1 + 4.0 * c0).sqrt();
    let (z1, z2) = ((c1 + disc) / 2.0, (c1 - disc) / 2.0);
    if z1.norm() == 0.0 || z2.norm() == 0.0 {
        return None;
    }
    let (m1, m2) = (z1.ln() / h, z2.ln() / h);
    let ok = |m: Complex64| m.re.is_finite() && m.im.is_finite();
    (ok(m1) && ok(m2)).then(|| {
        if m1.im.abs() >= m2.im.abs() {
            (m1, m2)
        } else {
            (m2, m1)
        }
    })
}
