//! What a fit is made of (docs/model.md §19): the measured points
//! ([`Observation`]), the arms besides the modes and whether p is fitted
//! ([`FitTerms`], [`FitOptions`], and the rule they keep,
//! [`FitOptions::validate`]), the parameters in their order
//! ([`Parameter`]), and the basis functions e^{m1 tau}, e^{m2 tau},
//! e^{i p tau}, 1 of the model xi(tau) = K1 e^{m1 tau} + K2 e^{m2 tau} +
//! K3 e^{i p tau} + K0.

use nalgebra::SVector;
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

/// How to fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FitOptions {
    /// The arms besides the modes.
    pub terms: FitTerms,
    /// Fit the spin p too (with the trim arm only: p enters nothing else).
    pub fit_spin: bool,
}

/// Fit options that contradict each other.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum FitOptionsError {
    /// The spin is to be fitted without the trim arm K3 e^{ipt}, the only
    /// term p enters.
    #[error("fitting the spin needs the trim arm (p enters only K3 e^{{ipt}})")]
    SpinWithoutTrim,
}

impl FitOptions {
    /// These options, if they hold together: fitting the spin needs the
    /// trim arm, the only term of the motion the spin enters.
    pub fn validate(self) -> Result<Self, FitOptionsError> {
        if self.fit_spin && !self.terms.trim {
            return Err(FitOptionsError::SpinWithoutTrim);
        }
        Ok(self)
    }
}

/// One measured point of an angle history: the time and whichever of the
/// two angles were measured (rad, non-rolling frame, xi = beta + i alpha).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// t (s).
    pub t_s: f64,
    /// beta = Re xi (rad), if measured.
    pub beta_rad: Option<f64>,
    /// alpha = Im xi (rad), if measured.
    pub alpha_rad: Option<f64>,
}

impl Observation {
    /// Both angles of xi at t.
    pub fn complete(t_s: f64, xi: Complex64) -> Self {
        Self {
            t_s,
            beta_rad: Some(xi.re),
            alpha_rad: Some(xi.im),
        }
    }

    /// How many angles the point holds (0 to 2).
    pub fn angles(&self) -> usize {
        usize::from(self.beta_rad.is_some()) + usize::from(self.alpha_rad.is_some())
    }
}

/// Number of fitted parameters when everything is free.
pub(crate) const PARAMETERS: usize = 13;

/// A fitted parameter, in the order of `Fit::values` and
/// `Fit::covariance`: the root parameters, the spin, then each arm's
/// beta (real) and alpha (imaginary) part.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Parameter {
    /// lambda1 = Re m1 (1/s).
    Lambda1,
    /// w1 = Im m1 (rad/s).
    Omega1,
    /// lambda2 = Re m2 (1/s).
    Lambda2,
    /// w2 = Im m2 (rad/s).
    Omega2,
    /// p (rad/s).
    Spin,
    /// Re K1 (rad).
    K1Beta,
    /// Im K1 (rad).
    K1Alpha,
    /// Re K2 (rad).
    K2Beta,
    /// Im K2 (rad).
    K2Alpha,
    /// Re K3 (rad).
    K3Beta,
    /// Im K3 (rad).
    K3Alpha,
    /// Re K0 (rad).
    K0Beta,
    /// Im K0 (rad).
    K0Alpha,
}

impl Parameter {
    /// Every parameter, in index order.
    pub(crate) const ALL: [Parameter; PARAMETERS] = [
        Parameter::Lambda1,
        Parameter::Omega1,
        Parameter::Lambda2,
        Parameter::Omega2,
        Parameter::Spin,
        Parameter::K1Beta,
        Parameter::K1Alpha,
        Parameter::K2Beta,
        Parameter::K2Alpha,
        Parameter::K3Beta,
        Parameter::K3Alpha,
        Parameter::K0Beta,
        Parameter::K0Alpha,
    ];

    /// The index in `Fit::values`.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Lambda1 => "lambda1",
            Parameter::Omega1 => "w1",
            Parameter::Lambda2 => "lambda2",
            Parameter::Omega2 => "w2",
            Parameter::Spin => "p",
            Parameter::K1Beta => "Re K1",
            Parameter::K1Alpha => "Im K1",
            Parameter::K2Beta => "Re K2",
            Parameter::K2Alpha => "Im K2",
            Parameter::K3Beta => "Re K3",
            Parameter::K3Alpha => "Im K3",
            Parameter::K0Beta => "Re K0",
            Parameter::K0Alpha => "Im K0",
        }
    }
}

/// The basis functions at tau = t - t_epoch: e^{m1 tau}, e^{m2 tau},
/// e^{i p tau}, 1.
pub(super) fn basis(tau: f64, m1: Complex64, m2: Complex64, p: f64) -> [Complex64; 4] {
    [
        (m1 * tau).exp(),
        (m2 * tau).exp(),
        Complex64::from_polar(1.0, p * tau),
        Complex64::new(1.0, 0.0),
    ]
}

/// theta = (lambda1, w1, lambda2, w2, p).
pub(super) type Theta = SVector<f64, 5>;
/// The arms as eight reals: (Re K1, Im K1, ..., Re K0, Im K0).
pub(super) type Linear = SVector<f64, 8>;
