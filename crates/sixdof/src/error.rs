//! Errors of the 6-DOF: bad configuration, or a run that could not finish.

use crate::integrator::IntegrationFailure;
use flight::Num;
use thiserror::Error;

/// Why a 6-DOF simulation could not be set up or run.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SixdofError {
    /// An input quantity broke a rule.
    #[error("{quantity} must be {rule}, got {}", Num(*.value))]
    InvalidInput {
        /// The quantity (`mass`, `rtol`, `Ixx`, ...).
        quantity: &'static str,
        /// The rule, phrased to follow "must be".
        rule: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The inertia tensor has a non-positive principal moment.
    #[error(
        "the inertia tensor must be positive definite, but its principal moments are \
         {0:?} (products of inertia too large for the moments)"
    )]
    NotPositiveDefinite([f64; 3]),
    /// The principal moments break the triangle inequality A + B >= C that
    /// every real mass distribution satisfies.
    #[error(
        "the inertia tensor's principal moments {0:?} break the triangle inequality \
         (each must be <= the sum of the other two)"
    )]
    TriangleInequality([f64; 3]),
    /// The run ended early.
    #[error("the 6-DOF run failed {0}")]
    Run(#[from] IntegrationFailure),
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, SixdofError>;

/// An [`SixdofError::InvalidInput`].
pub(crate) fn invalid(quantity: &'static str, rule: &'static str, value: f64) -> SixdofError {
    SixdofError::InvalidInput {
        quantity,
        rule,
        value,
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(quantity: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(quantity, "finite", value))
    }
}

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(quantity: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(quantity, "finite and > 0", value))
    }
}
