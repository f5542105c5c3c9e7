//! The truth's modes along the flight by windowed fits, and each theory's
//! frequency error against them (docs/model.md §16, Frequencies).
//!
//! The history is cut into [`windows`] of equal length, each at least
//! [`WINDOW_PERIODS`] periods of the slower mode (the case's launch roots
//! say how long that is) and [`MIN_POINTS`] points, at most
//! [`MAX_WINDOWS`] of them; a history shorter than one window is one window.
//! Each is fitted with the tricyclic motion (docs/model.md §19), from the
//! window before's roots (the first from the case's), which gives the
//! truth's roots m_j = lambda_j + i w_j and its arm sizes at the window's
//! middle, |K_j| e^{lambda_j (t_mid - t_start)}.
//!
//! A fitted root is mode j's when its frequency lies within [`SAME_MODE`]
//! of that mode's before (the case's at launch, then the last window's that
//! determined it), and the window determines the mode when its arm is also
//! at least [`DETERMINED_ARM`] of the larger one: once an arm has decayed,
//! the fit spends its root on the other mode or on rounding. A theory's frequency error for mode j is then
//! (w_j,theory - w_j,truth)/|w_j,truth| at the window's middle, reported
//! where its size is largest over the windows that determine the mode
//! (signed: positive where the theory turns faster), undefined where none
//! does.
//!
//! # JSON (`mode_windows_6dof` in summary.json)
//!
//! | key | meaning |
//! |---|---|
//! | `t_start_s`, `t_end_s`, `t_s` | the window and its middle |
//! | `k1_deg`, `k2_deg` | the fitted arm sizes at the middle (deg); null where the fit found no root of the mode |
//! | `lambda1_per_s`, `omega1_rad_s`, `lambda2_per_s`, `omega2_rad_s` | the fitted roots of the nutation (1) and precession (2) modes; null where the window does not determine the mode |

use super::cells::real;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use tricyclic::Roots;
use tricyclic::fit::{Fit, FitOptions, Observation, fit_from};

/// The shortest window, in periods of the slower mode.
pub(crate) const WINDOW_PERIODS: f64 = 3.0;

/// The fewest points in a window.
pub(crate) const MIN_POINTS: usize = 40;

/// The most windows.
pub(crate) const MAX_WINDOWS: usize = 24;

/// The smallest arm, relative to the larger, whose mode's frequency a window
/// determines.
pub(crate) const DETERMINED_ARM: f64 = 0.01;

/// One window's fit: each mode's arm size at the middle where the fit found
/// the mode (a root within [`SAME_MODE`] of its frequency before), and its
/// root where the window determines it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct WindowFit {
    #[serde(deserialize_with = "real")]
    pub(crate) t_start_s: f64,
    #[serde(deserialize_with = "real")]
    pub(crate) t_end_s: f64,
    /// The window's middle (s).
    #[serde(deserialize_with = "real")]
    pub(crate) t_s: f64,
    pub(crate) k1_deg: Option<f64>,
    pub(crate) k2_deg: Option<f64>,
    pub(crate) lambda1_per_s: Option<f64>,
    pub(crate) omega1_rad_s: Option<f64>,
    pub(crate) lambda2_per_s: Option<f64>,
    pub(crate) omega2_rad_s: Option<f64>,
}

/// How far (relative) a fitted root's frequency may lie from a mode's
/// frequency before (the case's at launch, then the last window's that
/// determined it) and still be that mode: once an arm has decayed, the fit
/// spends its root on the other mode or on rounding.
pub(crate) const SAME_MODE: f64 = 0.25;

/// The windows of `obs` (module docs) fitted with spin `p` (rad/s) from the
/// case's launch roots `start`, and the reason of each window that could
/// not be fitted. Nothing when the history is empty. `whole`, the fit of
/// the whole history with the same start and options where the caller has
/// it, is the one window's fit of a history shorter than two.
pub(crate) fn windows(
    obs: &[Observation],
    p: f64,
    start: Option<(Complex64, Complex64)>,
    options: FitOptions,
    whole: Option<&Fit>,
) -> (Vec<WindowFit>, Vec<String>) {
    let (mut out, mut failures) = (Vec::new(), Vec::new());
    let (Some(first), Some(last)) = (obs.first(), obs.last()) else {
        return (out, failures);
    };
    let span = last.t_s - first.t_s;
    let slowest = start.map(|(a, b)| a.im.abs().min(b.im.abs()));
    let period = slowest
        .filter(|w| w.is_finite() && *w > 0.0)
        .map_or(span, |w| std::f64::consts::TAU / w);
    let by_length = if span > 0.0 {
        (span / (WINDOW_PERIODS * period)).floor()
    } else {
        1.0
    };
    let count = (by_length as usize)
        .min(obs.len() / MIN_POINTS)
        .clamp(1, MAX_WINDOWS);
    // Each mode's root before: the case's, then the last window's that
    // determined it.
    let mut modes = start.map(|(a, b)| [a, b]);
    for w in 0..count {
        let (a, b) = (w * obs.len() / count, (w + 1) * obs.len() / count);
        let window = &obs[a..b];
        let (Some(lo), Some(hi)) = (window.first(), window.last()) else {
            continue;
        };
        let fitted = match whole {
            Some(f) if count == 1 => Ok(f.clone()),
            _ => fit_from(window, p, modes.map(|[a, b]| (a, b)), options),
        };
        match fitted {
            Ok(f) => {
                let t_mid = 0.5 * (lo.t_s + hi.t_s);
                let fitted = [(f.m1, f.arms[0]), (f.m2, f.arms[1])].map(|(m, k)| {
                    (
                        m,
                        (k.norm() * (m.re * (t_mid - f.epoch_s)).exp()).to_degrees(),
                    )
                });
                let larger = fitted[0].1.max(fitted[1].1);
                let before = modes.unwrap_or([f.m1, f.m2]);
                // Mode j is the fitted root nearest its frequency before, if
                // within SAME_MODE of it.
                let found = [0, 1].map(|j| {
                    let w = before[j].im;
                    fitted
                        .iter()
                        .min_by(|x, y| (x.0.im - w).abs().total_cmp(&(y.0.im - w).abs()))
                        .copied()
                        .filter(|(m, _)| (m.im - w).abs() <= SAME_MODE * w.abs())
                });
                let determined = found.map(|x| {
                    x.filter(|(_, k)| *k > 0.0 && *k >= DETERMINED_ARM * larger)
                        .map(|(m, _)| m)
                });
                modes = Some([0, 1].map(|j| determined[j].unwrap_or(before[j])));
                out.push(WindowFit {
                    t_start_s: lo.t_s,
                    t_end_s: hi.t_s,
                    t_s: t_mid,
                    k1_deg: found[0].map(|x| x.1),
                    k2_deg: found[1].map(|x| x.1),
                    lambda1_per_s: determined[0].map(|m| m.re),
                    omega1_rad_s: determined[0].map(|m| m.im),
                    lambda2_per_s: determined[1].map(|m| m.re),
                    omega2_rad_s: determined[1].map(|m| m.im),
                });
            }
            Err(e) => failures.push(format!(
                "the fit of the 6-DOF's window {} to {} s failed: {e}",
                flight::Num(lo.t_s),
                flight::Num(hi.t_s)
            )),
        }
    }
    (out, failures)
}

/// Each mode's frequency error of a theory whose roots at each window's
/// middle are `roots` (module docs): (w_theory - w_truth)/|w_truth| where
/// its size is largest over the windows that determine the mode.
pub(crate) fn frequency_errors(windows: &[WindowFit], roots: &[Roots]) -> [Option<f64>; 2] {
    [0, 1].map(|j| {
        windows
            .iter()
            .zip(roots)
            .filter_map(|(w, r)| {
                let truth = [w.omega1_rad_s, w.omega2_rad_s][j]?;
                let theory = [r.m1, r.m2][j].im;
                let e = (theory - truth) / truth.abs();
                e.is_finite().then_some(e)
            })
            .max_by(|a, b| a.abs().total_cmp(&b.abs()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Windows of an exact two-mode motion return its roots and arm sizes,
    /// and a theory 0.2 % fast in the slow mode has that error there.
    #[test]
    fn windows_of_a_known_motion_give_its_modes() {
        let (m1, m2) = (Complex64::new(-0.3, 40.0), Complex64::new(-0.1, 6.0));
        let (k1, k2) = (Complex64::new(0.02, 0.01), Complex64::new(0.0, 0.05));
        let obs: Vec<Observation> = (0..=2000)
            .map(|k| {
                let t = 0.005 * k as f64;
                Observation::complete(t, k1 * (m1 * t).exp() + k2 * (m2 * t).exp())
            })
            .collect();
        let options = FitOptions {
            terms: tricyclic::fit::FitTerms {
                trim: false,
                repose: false,
            },
            fit_spin: false,
        };
        let start = Some((Complex64::new(-0.2, 41.0), Complex64::new(-0.12, 5.9)));
        let (w, failures) = windows(&obs, 0.0, start, options, None);
        assert!(failures.is_empty(), "{failures:?}");
        // 10 s over 3 periods of 6 rad/s (3.14 s): 3 windows.
        assert_eq!(w.len(), 3);
        for f in &w {
            assert!((f.omega1_rad_s.unwrap() - 40.0).abs() < 1e-8, "{f:?}");
            assert!((f.omega2_rad_s.unwrap() - 6.0).abs() < 1e-8, "{f:?}");
            let k2 = (0.05 * (-0.1 * f.t_s).exp()).to_degrees();
            assert!((f.k2_deg.unwrap() - k2).abs() < 1e-8 * k2, "{f:?}");
        }
        let theory = Roots {
            m1,
            m2: Complex64::new(-0.1, 6.0 * 1.002),
        };
        let e = frequency_errors(&w, &[theory; 3]);
        assert!(e[0].unwrap().abs() < 1e-9);
        assert!((e[1].unwrap() - 0.002).abs() < 1e-9);
    }
}
