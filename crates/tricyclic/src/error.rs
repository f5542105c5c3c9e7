//! Errors of the closed-form solution.
//!
//! Every error names the quantity that is wrong and its value, so a caller
//! (for example the case-file loader) can pass it on unchanged. The theory
//! never returns NaN or panics on bad input: it returns one of these.

use flight::{GridError, Num};
use num_complex::Complex64;
use thiserror::Error;

/// Why the tricyclic solution could not be formed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TricyclicError {
    /// An input quantity broke a rule (non-finite, non-positive, ...).
    #[error("{quantity} must be {rule}, got {}", Num(*.value))]
    InvalidInput {
        /// The quantity, in the report's notation (`Ix`, `M_alpha`, ...).
        quantity: &'static str,
        /// The rule broken, phrased to follow "must be".
        rule: &'static str,
        /// The offending value.
        value: f64,
    },

    /// The characteristic equation (77) has a double root, m1 = m2, so the
    /// arms (88), (89), which divide by m1 - m2, do not exist (the solution
    /// then has a secular t e^{mt} term that the tricyclic form lacks).
    #[error(
        "double root of the characteristic equation (77): m1 = {m1} and m2 = {m2} 1/s \
         (|m1 - m2| = {separation:e} 1/s); the arms (88), (89) divide by m1 - m2"
    )]
    DoubleRoot {
        /// Nutation root.
        m1: Complex64,
        /// Precession root.
        m2: Complex64,
        /// |m1 - m2|.
        separation: f64,
    },

    /// The body-fixed trim forcing at the roll rate coincides with a natural
    /// mode, so the trim arm K3 of (83) (or A3 of (131)) is unbounded.
    #[error(
        "roll resonance: the spin i*p = i*{} rad/s coincides with the {mode} root \
         {root} 1/s, so the trim arm K3 (83) is unbounded (|ip - m| = {distance:e} 1/s)",
        Num(*.p_rad_s)
    )]
    RollResonance {
        /// Roll rate.
        p_rad_s: f64,
        /// `"nutation (m1)"` or `"precession (m2)"`.
        mode: &'static str,
        /// The root it meets.
        root: Complex64,
        /// |ip - m|.
        distance: f64,
    },

    /// Vaughn's approximations (129), (130) need a real radical R, i.e. a
    /// gyroscopically stable body.
    #[error(
        "Vaughn's approximations (129), (130) need R^2 = (p Ix/2I)^2 - M_alpha/I > 0 \
         (gyroscopic stability), got R^2 = {} 1/s^2; use the exact method",
        Num(*.r_squared)
    )]
    ImaginaryRadical {
        /// (p Ix / 2I)^2 - M_alpha / I.
        r_squared: f64,
    },

    /// A time grid that cannot be built.
    #[error(transparent)]
    Grid(#[from] GridError),

    /// An output buffer of the wrong length was passed to a grid evaluation.
    #[error("output buffer has {got} points but the grid has {expected}")]
    BufferLength {
        /// Grid length.
        expected: usize,
        /// Buffer length.
        got: usize,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, TricyclicError>;

/// Checks that `value` is finite.
pub(crate) fn finite(quantity: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(TricyclicError::InvalidInput {
            quantity,
            rule: "finite",
            value,
        })
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(quantity: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(TricyclicError::InvalidInput {
            quantity,
            rule: "finite and > 0",
            value,
        })
    }
}
