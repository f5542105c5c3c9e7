//! The fitted motion and what it is known to (docs/model.md §19): the
//! roots, spin and arms ([`Fit`]), their covariance s^2 (J^T J)^{-1} at the
//! solution with the full Jacobian J = -[D, B], the standard errors and
//! correlations it gives, the error it propagates to a function of the
//! parameters, and why a history cannot be fitted ([`FitError`]).

use super::model::{FitOptionsError, Observation, PARAMETERS, Parameter, Theta, basis};
use super::projection::{Evaluation, Problem};
use nalgebra::{SMatrix, SVector, SymmetricEigen};
use num_complex::Complex64;
use thiserror::Error;

/// Where the iteration started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The roots the caller gave (the case's theory).
    Given,
    /// The roots estimated from the data (Prony's method,
    /// `estimate_roots`).
    Data,
}

/// Why a history cannot be fitted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// Fewer angles than unknowns.
    #[error(
        "{angles} measured angles cannot determine the fit's {unknowns} unknowns: give more points than half that"
    )]
    TooFew {
        /// Angles (beta and alpha values) in the history.
        angles: usize,
        /// Unknowns of the fit.
        unknowns: usize,
    },
    /// A time or angle is NaN or infinite.
    #[error("point {index} of the history is not finite")]
    NotFinite {
        /// Index of the point (from 0).
        index: usize,
    },
    /// Times do not increase.
    #[error("the history's times must increase: point {index} is not later than the one before")]
    NotIncreasing {
        /// Index of the point (from 0).
        index: usize,
    },
    /// The spin is not finite.
    #[error("the spin p must be finite, got {0}")]
    Spin(f64),
    /// No start: none given and none estimated from the data.
    #[error(
        "no start for the roots: none was given and the data are too few or too irregular for a frequency estimate"
    )]
    NoStart,
    /// The options contradict each other ([`super::FitOptions::validate`]).
    #[error(transparent)]
    Options(#[from] FitOptionsError),
    /// The arms are not determined.
    #[error(
        "the history does not determine the arms (their least squares is singular: two modes at one frequency, or with p = 0 the trim and repose arms are one constant; leave one out)"
    )]
    Degenerate,
}

/// The fitted motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// m1 = lambda1 + i w1 (1/s): the faster mode, nutation.
    pub m1: Complex64,
    /// m2 = lambda2 + i w2 (1/s): the slower mode, precession.
    pub m2: Complex64,
    /// p (rad/s): fitted or as given.
    pub p_rad_s: f64,
    /// The arms K1, K2, K3, K0 at the epoch (rad; 0 where left out).
    pub arms: [Complex64; 4],
    /// The epoch t_epoch (s): the first time of the history.
    pub epoch_s: f64,
    /// Covariance of the parameters in [`Parameter`] order (zero rows for
    /// those held or left out); `None` when J^T J is singular.
    pub covariance: Option<SMatrix<f64, PARAMETERS, PARAMETERS>>,
    /// Which parameters were fitted.
    pub free: [bool; PARAMETERS],
    /// Root mean square over the points of |xi_data - xi_fit| (rad).
    pub residual_rms: f64,
    /// Points fitted.
    pub points: usize,
    /// Angles fitted (two per complete point).
    pub angles: usize,
    /// Condition number of the column-scaled Jacobian (`None`: singular).
    pub condition_number: Option<f64>,
    /// Levenberg-Marquardt iterations taken.
    pub iterations: usize,
    /// Where the iteration started.
    pub start: Start,
    /// Sum of squared residuals (rad^2).
    pub(crate) ssr: f64,
}

impl Fit {
    /// Every parameter's value, in [`Parameter`] order.
    pub(crate) fn values(&self) -> [f64; PARAMETERS] {
        let [k1, k2, k3, k0] = self.arms;
        [
            self.m1.re,
            self.m1.im,
            self.m2.re,
            self.m2.im,
            self.p_rad_s,
            k1.re,
            k1.im,
            k2.re,
            k2.im,
            k3.re,
            k3.im,
            k0.re,
            k0.im,
        ]
    }

    /// A parameter's standard error (0 for one held; `None` when the
    /// covariance is undefined).
    pub fn se(&self, p: Parameter) -> Option<f64> {
        let c = self.covariance.as_ref()?;
        let v = c[(p.index(), p.index())];
        (v >= 0.0 && v.is_finite()).then(|| v.sqrt())
    }

    /// Standard errors of (lambda1, w1, lambda2, w2) (NaN when undefined).
    #[cfg(test)]
    pub(crate) fn root_se(&self) -> [f64; 4] {
        [
            Parameter::Lambda1,
            Parameter::Omega1,
            Parameter::Lambda2,
            Parameter::Omega2,
        ]
        .map(|p| self.se(p).unwrap_or(f64::NAN))
    }

    /// The correlation of two fitted parameters.
    pub(crate) fn correlation(&self, a: Parameter, b: Parameter) -> Option<f64> {
        let c = self.covariance.as_ref()?;
        let (i, j) = (a.index(), b.index());
        let den = (c[(i, i)] * c[(j, j)]).sqrt();
        (self.free[i] && self.free[j] && den > 0.0 && den.is_finite()).then(|| c[(i, j)] / den)
    }

    /// The pairs of fitted parameters correlated beyond `threshold` in
    /// size, with their correlation, in index order.
    pub fn correlated(&self, threshold: f64) -> Vec<(Parameter, Parameter, f64)> {
        let mut out = Vec::new();
        for (n, &a) in Parameter::ALL.iter().enumerate() {
            for &b in &Parameter::ALL[n + 1..] {
                if let Some(r) = self.correlation(a, b)
                    && r.abs() > threshold
                {
                    out.push((a, b, r));
                }
            }
        }
        out
    }

    /// The fitted xi at time t (rad).
    pub fn xi(&self, t_s: f64) -> Complex64 {
        let b = basis(t_s - self.epoch_s, self.m1, self.m2, self.p_rad_s);
        (0..4).map(|j| b[j] * self.arms[j]).sum()
    }

    /// The propagated standard error of a function `f` of the parameters:
    /// sqrt(g^T C g) with g its gradient by central differences (`None`
    /// when the covariance or f is undefined).
    pub fn propagate(&self, f: impl Fn(&[f64; PARAMETERS]) -> f64) -> Option<f64> {
        let c = self.covariance.as_ref()?;
        let x = self.values();
        let mut g = SVector::<f64, PARAMETERS>::zeros();
        for i in 0..PARAMETERS {
            if !self.free[i] {
                continue;
            }
            let se = c[(i, i)].max(0.0).sqrt();
            let h = (1e-4 * se).max(1e-9 * x[i].abs()).max(1e-300);
            let (mut up, mut down) = (x, x);
            up[i] += h;
            down[i] -= h;
            g[i] = (f(&up) - f(&down)) / (2.0 * h);
        }
        let v = (g.transpose() * c * g)[(0, 0)];
        (v.is_finite() && v >= 0.0).then(|| v.sqrt())
    }
}

impl Fit {
    /// The fit's report at the solution `theta` of `problem`, with the
    /// modes in order (the faster first): `e` is the evaluation at theta,
    /// `iterations` the Levenberg-Marquardt iterations it took.
    pub(super) fn at_solution(
        problem: &Problem<'_>,
        theta: Theta,
        e: &Evaluation,
        iterations: usize,
        start: Start,
    ) -> Self {
        let free = problem.free();
        let n = PARAMETERS;
        // The full J^T J = [[D^T D, D^T B], [B^T D, B^T B]].
        let mut m = SMatrix::<f64, PARAMETERS, PARAMETERS>::zeros();
        m.fixed_view_mut::<5, 5>(0, 0).copy_from(&e.dd);
        m.fixed_view_mut::<8, 5>(5, 0).copy_from(&e.bd);
        m.fixed_view_mut::<5, 8>(0, 5).copy_from(&e.bd.transpose());
        m.fixed_view_mut::<8, 8>(5, 5).copy_from(&e.gram);
        for i in 0..n {
            if !free[i] {
                m.row_mut(i).fill(0.0);
                m.column_mut(i).fill(0.0);
                m[(i, i)] = 1.0;
            }
        }
        let scale = SVector::<f64, PARAMETERS>::from_fn(|i, _| {
            let d = m[(i, i)];
            if d > 0.0 { 1.0 / d.sqrt() } else { 1.0 }
        });
        let scaled =
            SMatrix::<f64, PARAMETERS, PARAMETERS>::from_fn(|i, j| m[(i, j)] * scale[i] * scale[j]);
        let eigen = SymmetricEigen::new(scaled);
        let (lo, hi) = eigen
            .eigenvalues
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        let regular = lo > 1e-14 * hi && lo.is_finite() && hi.is_finite();
        let points = problem.obs.iter().filter(|o| o.angles() > 0).count();
        let angles: usize = problem.obs.iter().map(Observation::angles).sum();
        let dof = angles.saturating_sub(problem.unknowns()).max(1) as f64;
        let variance = e.ssr / dof;
        let covariance = regular.then(|| {
            let inv_diag = eigen.eigenvalues.map(|v| 1.0 / v);
            let inv = eigen.eigenvectors
                * SMatrix::<f64, PARAMETERS, PARAMETERS>::from_diagonal(&inv_diag)
                * eigen.eigenvectors.transpose();
            SMatrix::<f64, PARAMETERS, PARAMETERS>::from_fn(|i, j| {
                if free[i] && free[j] {
                    variance * inv[(i, j)] * scale[i] * scale[j]
                } else {
                    0.0
                }
            })
        });
        let k = problem.arms_of(&e.c);
        let mut fit = Fit {
            m1: Complex64::new(theta[0], theta[1]),
            m2: Complex64::new(theta[2], theta[3]),
            p_rad_s: theta[4],
            arms: k,
            epoch_s: problem.epoch,
            covariance,
            free,
            residual_rms: (e.ssr / points.max(1) as f64).sqrt(),
            points,
            angles,
            condition_number: regular.then(|| (hi / lo).sqrt()),
            iterations,
            start,
            ssr: e.ssr,
        };
        if fit.m2.im.abs() > fit.m1.im.abs() {
            swap_modes(&mut fit);
        }
        fit
    }
}

/// Relabels the modes: m1 <-> m2, K1 <-> K2, and their covariance.
fn swap_modes(fit: &mut Fit) {
    std::mem::swap(&mut fit.m1, &mut fit.m2);
    fit.arms.swap(0, 1);
    let perm = |i: usize| match i {
        0 => 2,
        1 => 3,
        2 => 0,
        3 => 1,
        5 => 7,
        6 => 8,
        7 => 5,
        8 => 6,
        other => other,
    };
    if let Some(c) = fit.covariance {
        fit.covariance = Some(SMatrix::from_fn(|i, j| c[(perm(i), perm(j))]));
    }
}
