//! How far the theory is from the 6-DOF: the comparison metrics
//! (docs/model.md §16).
//!
//! On one time grid, d(t_k) = |xi_theory(t_k) - xi_6(t_k)| with xi_6 the
//! 6-DOF's complex yaw in total-angle form. Then
//!
//! | metric | definition |
//! |---|---|
//! | `max_abs_deg` | max_k d |
//! | `rel_max` | max_k d / max_k \|xi_6\| (the report's "approximately 1.5%"); undefined (`None`) when xi_6 stays within rounding (1e-12 rad) of 0 |
//! | `rms_deg` | sqrt(mean_k d^2) |
//! | `t_at_max_s` | the first t_k where d is largest |
//! | `alpha_max_abs_deg` | max_k \|Im xi_theory - Im xi_6\| |
//! | `beta_max_abs_deg` | max_k \|Re xi_theory - Re xi_6\| |
//! | `rel_envelope_max` | max_k \|\|xi_theory\| - \|xi_6\|\| / max_k \|xi_6\|: the total angle's error alone |
//! | `omega1_rel_error`, `omega2_rel_error` | the nutation's and the precession's frequency error against the 6-DOF's windowed fits (`super::windows`), signed, where largest; undefined where no window determines the mode |

use super::cells::{percent, real, signed_percent};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The largest |xi_6| (rad) that is still rounding rather than motion: a
/// 6-DOF released at rest carries attitude rounding of order 1e-16 rad.
/// When max |xi_6| stays at or below it, rel_max is undefined (a ratio of
/// two rounding errors), and only the absolute error means something.
pub(crate) const XI_ROUNDING_RAD: f64 = 1e-12;

/// The error of one theory method against the 6-DOF.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorMetrics {
    /// Largest |xi_theory - xi_6| (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) max_abs_deg: f64,
    /// max |xi_theory - xi_6| / max |xi_6|; `None` when xi_6 stays within
    /// `XI_ROUNDING_RAD` of 0 throughout (a body at rest), where only the
    /// absolute error means something.
    pub rel_max: Option<f64>,
    /// Root mean square of |xi_theory - xi_6| (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) rms_deg: f64,
    /// Time of the largest difference (s).
    #[serde(deserialize_with = "real")]
    pub(crate) t_at_max_s: f64,
    /// Largest alpha difference (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) alpha_max_abs_deg: f64,
    /// Largest beta difference (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) beta_max_abs_deg: f64,
    /// max ||xi_theory| - |xi_6|| / max |xi_6|: the error in the total
    /// angle alone, whatever the phase (docs/model.md §16); `None` where
    /// `rel_max` is.
    #[serde(default)]
    pub rel_envelope_max: Option<f64>,
    /// The nutation's frequency error (w_theory - w_6)/|w_6| where largest
    /// over the 6-DOF's windowed fits (`super::windows`); `None` where no
    /// window determines the mode, or where the windows were not fitted.
    #[serde(default)]
    pub omega1_rel_error: Option<f64>,
    /// The precession's, likewise.
    #[serde(default)]
    pub omega2_rel_error: Option<f64>,
}

impl ErrorMetrics {
    /// [`Self::new`], or why the metrics are undefined: a theory that is not
    /// finite at some time (it grows without bound within the window, or is
    /// taken before t = 0), where a maximum or a mean would mean nothing.
    pub(crate) fn checked(
        times: &[f64],
        theory: &[Complex64],
        sixdof: &[Complex64],
    ) -> Result<Self, String> {
        match theory
            .iter()
            .position(|z| !(z.re.is_finite() && z.im.is_finite()))
        {
            Some(k) => Err(format!(
                "the theory is not finite at t = {} s",
                flight::Num(times[k])
            )),
            None => Ok(Self::new(times, theory, sixdof)),
        }
    }

    /// The metrics of `theory` against `sixdof` (both rad) at `times`.
    /// The three slices have the same, non-zero length.
    pub fn new(times: &[f64], theory: &[Complex64], sixdof: &[Complex64]) -> Self {
        debug_assert!(
            times.len() == theory.len() && theory.len() == sixdof.len() && !times.is_empty()
        );
        let mut max_d = 0.0_f64;
        let mut max_envelope = 0.0_f64;
        let mut t_at_max = times.first().copied().unwrap_or(0.0);
        let mut max_xi = 0.0_f64;
        let mut sum_sq = 0.0;
        let (mut max_alpha, mut max_beta) = (0.0_f64, 0.0_f64);
        // |z| as sqrt(re^2 + im^2), not hypot: angles in radians are far
        // from overflow, and hypot costs several times as much.
        let size = |z: Complex64| z.norm_sqr().sqrt();
        for ((&t, th), six) in times.iter().zip(theory).zip(sixdof) {
            let diff = th - six;
            let d = size(diff);
            if d > max_d {
                max_d = d;
                t_at_max = t;
            }
            let six_size = size(*six);
            max_xi = max_xi.max(six_size);
            max_envelope = max_envelope.max((size(*th) - six_size).abs());
            sum_sq += d * d;
            max_alpha = max_alpha.max(diff.im.abs());
            max_beta = max_beta.max(diff.re.abs());
        }
        Self {
            max_abs_deg: max_d.to_degrees(),
            rel_max: (max_xi > XI_ROUNDING_RAD).then(|| max_d / max_xi),
            rms_deg: (sum_sq / times.len() as f64).sqrt().to_degrees(),
            t_at_max_s: t_at_max,
            alpha_max_abs_deg: max_alpha.to_degrees(),
            beta_max_abs_deg: max_beta.to_degrees(),
            rel_envelope_max: (max_xi > XI_ROUNDING_RAD).then(|| max_envelope / max_xi),
            omega1_rel_error: None,
            omega2_rel_error: None,
        }
    }
}

/// One method's error, or why the method does not apply.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub(crate) enum MethodError {
    Metrics(ErrorMetrics),
    /// The method has no solution for this case, or its metrics are
    /// undefined ([`ErrorMetrics::checked`]).
    NotApplicable {
        /// Why.
        error: String,
    },
}

impl MethodError {
    /// The metrics of `theory` against `truth` at `times`, or why there are
    /// none ([`ErrorMetrics::checked`]).
    pub(crate) fn of(times: &[f64], theory: &[Complex64], truth: &[Complex64]) -> Self {
        match ErrorMetrics::checked(times, theory, truth) {
            Ok(m) => MethodError::Metrics(m),
            Err(error) => MethodError::NotApplicable { error },
        }
    }

    /// The error in the total angle alone and in each mode's frequency, in
    /// percent (`1.034%, -0.021%, +0.581%`; `n/a` where the method does not
    /// apply), as summary.md and the page show them.
    pub(crate) fn amplitude_and_phase(&self) -> String {
        match self {
            MethodError::Metrics(e) => format!(
                "{}, {}, {}",
                percent(e.rel_envelope_max),
                signed_percent(e.omega1_rel_error),
                signed_percent(e.omega2_rel_error)
            ),
            MethodError::NotApplicable { .. } => "n/a".to_owned(),
        }
    }

    /// The metrics, if the method applies.
    pub(crate) fn metrics(&self) -> Option<&ErrorMetrics> {
        match self {
            MethodError::Metrics(m) => Some(m),
            MethodError::NotApplicable { .. } => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_of_a_known_difference() {
        let times = [0.0, 1.0, 2.0];
        let six = [
            Complex64::new(0.0, 0.1),
            Complex64::new(0.0, 0.2),
            Complex64::new(0.0, 0.1),
        ];
        let th = [six[0], six[1] + Complex64::new(0.003, 0.004), six[2]];
        let m = ErrorMetrics::new(&times, &th, &six);
        assert!((m.max_abs_deg - 0.005f64.to_degrees()).abs() < 1e-12);
        assert!((m.rel_max.unwrap() - 0.025).abs() < 1e-12);
        assert!((m.rms_deg - (0.005f64 / 3f64.sqrt()).to_degrees()).abs() < 1e-12);
        assert_eq!(m.t_at_max_s, 1.0);
        assert!((m.alpha_max_abs_deg - 0.004f64.to_degrees()).abs() < 1e-12);
        assert!((m.beta_max_abs_deg - 0.003f64.to_degrees()).abs() < 1e-12);
    }

    #[test]
    fn rel_max_of_a_body_at_rest_is_undefined() {
        let zero = [Complex64::new(0.0, 0.0); 3];
        let m = ErrorMetrics::new(&[0.0, 1.0, 2.0], &zero, &zero);
        assert_eq!(m.rel_max, None);
        assert_eq!(m.max_abs_deg, 0.0);
        // Rounding of the initial attitude is not motion either.
        let noise = [Complex64::new(6e-17, 0.0); 3];
        assert_eq!(
            ErrorMetrics::new(&[0.0, 1.0, 2.0], &zero, &noise).rel_max,
            None
        );
    }
}
