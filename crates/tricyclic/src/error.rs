//! Errors of the closed-form solution.
//!
//! Every error names the quantity that is wrong and its value, so a caller
//! (for example the case-file loader) can pass it on unchanged. The theory
//! never returns NaN or panics on bad input: it returns one of these.

use flight::{GridError, InputError, Num, NumC, Quantity};
use num_complex::Complex64;
use thiserror::Error;

/// Why the tricyclic solution could not be formed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TricyclicError {
    /// An input quantity broke a rule (non-finite, non-positive, ...), or
    /// a quantity derived from the inputs did (its size beyond
    /// [`flight::check::DERIVED_MAX`], or not finite): the error names the
    /// quantity, or its formula and the inputs it comes from.
    #[error(transparent)]
    Input(#[from] InputError),

    /// The characteristic equation (77) has a double root, m1 = m2, so the
    /// arms (88), (89), which divide by m1 - m2, do not exist (the solution
    /// then has a secular t e^{mt} term that the tricyclic form lacks).
    #[error(
        "double root of the characteristic equation (77): m1 = {} and m2 = {} 1/s \
         (|m1 - m2| = {} 1/s); the arms (88), (89) divide by m1 - m2",
        NumC(.m1.re, .m1.im),
        NumC(.m2.re, .m2.im),
        Num(*.separation)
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
         {} 1/s, so the trim arm K3 (83) is unbounded (|ip - m| = {} 1/s)",
        Num(*.p_rad_s),
        NumC(.root.re, .root.im),
        Num(*.distance)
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

/// Checks that `value` is finite (the rule is `flight`'s, shared with the
/// 6-DOF).
pub fn finite(quantity: Quantity, value: f64) -> Result<f64> {
    Ok(InputError::finite(quantity, value)?)
}

/// Checks that `value` is finite and strictly positive.
pub fn positive(quantity: Quantity, value: f64) -> Result<f64> {
    Ok(InputError::positive(quantity, value)?)
}

/// An [`InputError::Invalid`].
pub fn invalid(quantity: Quantity, rule: &'static str, value: f64) -> TricyclicError {
    InputError::invalid(quantity, rule, value).into()
}

/// An [`InputError::Derived`] of size beyond [`flight::check::DERIVED_MAX`].
pub fn too_large(formula: &'static str, inputs: &[Quantity], value: f64) -> TricyclicError {
    InputError::too_large(formula, inputs, value).into()
}
