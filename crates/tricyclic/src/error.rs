//! Errors of the closed-form solution.
//!
//! Every error names the quantity that is wrong and its value, so a caller
//! (for example the case-file loader) can pass it on unchanged. The theory
//! never returns NaN or panics on bad input: it returns one of these.

use flight::check::Derived;
use flight::{GridError, Num, NumC};
use num_complex::Complex64;
use serde::Serialize;
use std::fmt;
use thiserror::Error;

/// An input quantity of the theory, in the report's notation.
///
/// `Display` gives the name used in messages; a caller maps a quantity to
/// its own field names with an exhaustive `match`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Quantity {
    /// Roll moment of inertia Ix.
    Ix,
    /// Transverse moment of inertia I.
    I,
    /// Static moment derivative M_alpha.
    MAlpha,
    /// Damping derivative M_qa.
    MQa,
    /// Magnus derivative M_pb.
    MPb,
    /// Trim moment derivative M_delta.
    MDelta,
    /// Roll rate p.
    P,
    /// Asymmetry angle delta.
    Delta,
    /// Asymmetry orientation phi_delta.
    PhiDelta,
    /// Dynamic pressure q'.
    DynamicPressure,
    /// Speed V.
    Speed,
    /// Reference area S.
    ReferenceArea,
    /// Reference length d.
    ReferenceLength,
    /// Cm_alpha.
    CmAlpha,
    /// Cm_q + Cm_alphadot.
    CmQPlusAlphadot,
    /// Cm_pbeta.
    CmPbeta,
    /// Cm_delta.
    CmDelta,
    /// Real part of an added body-fixed moment.
    ExtraMomentRe,
    /// Imaginary part of an added body-fixed moment.
    ExtraMomentIm,
    /// alpha0.
    Alpha0,
    /// beta0.
    Beta0,
    /// alpha0'.
    Alpha0Dot,
    /// beta0'.
    Beta0Dot,
    /// G = g cos(gamma)/V, gravity's turn of the flight path.
    Gravity,
    /// L = (Cn_alpha - C_axial) q'S/(m V), the forces' turn of the flight path.
    Lift,
    /// Cl_p, roll damping (the point-mass flight's spin).
    ClP,
    /// Cl_delta, roll driving per fin cant (the point-mass flight's spin).
    ClDelta,
    /// Fin cant delta_f (the point-mass flight's spin).
    FinCant,
    /// C_axial, the axial force (the point-mass flight's drag).
    CAxial,
    /// The body's mass (the point-mass flight's drag).
    Mass,
}

impl Quantity {
    /// The name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Ix => "Ix",
            Quantity::I => "I",
            Quantity::MAlpha => "M_alpha",
            Quantity::MQa => "M_qa",
            Quantity::MPb => "M_pb",
            Quantity::MDelta => "M_delta",
            Quantity::P => "p",
            Quantity::Delta => "delta",
            Quantity::PhiDelta => "phi_delta",
            Quantity::DynamicPressure => "dynamic pressure q'",
            Quantity::Speed => "speed V",
            Quantity::ReferenceArea => "reference area S",
            Quantity::ReferenceLength => "reference length d",
            Quantity::CmAlpha => "Cm_alpha",
            Quantity::CmQPlusAlphadot => "Cm_q + Cm_alphadot",
            Quantity::CmPbeta => "Cm_pbeta",
            Quantity::CmDelta => "Cm_delta",
            Quantity::ExtraMomentRe => "extra moment (real part)",
            Quantity::ExtraMomentIm => "extra moment (imaginary part)",
            Quantity::Alpha0 => "alpha0",
            Quantity::Beta0 => "beta0",
            Quantity::Alpha0Dot => "alpha0'",
            Quantity::Beta0Dot => "beta0'",
            Quantity::Gravity => "G = g cos(gamma)/V",
            Quantity::Lift => "L = (Cn_alpha - C_axial) q'S/(m V)",
            Quantity::ClP => "Cl_p",
            Quantity::ClDelta => "Cl_delta",
            Quantity::FinCant => "fin cant",
            Quantity::CAxial => "C_axial",
            Quantity::Mass => "mass",
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why the tricyclic solution could not be formed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TricyclicError {
    /// An input quantity broke a rule (non-finite, non-positive, ...).
    #[error("{quantity} must be {rule}, got {}", Num(*.value))]
    InvalidInput {
        /// The quantity.
        quantity: Quantity,
        /// The rule broken, phrased to follow "must be".
        rule: &'static str,
        /// The offending value.
        value: f64,
    },

    /// A quantity derived from the inputs broke its rule (its size beyond
    /// [`flight::check::DERIVED_MAX`], or not finite): the error names the
    /// quantity, its formula and the inputs it comes from.
    #[error("{derived} must be {rule}, got {}", Num(*.value))]
    Derived {
        /// The quantity and its inputs.
        derived: Derived<Quantity>,
        /// The rule broken, phrased to follow "must be".
        rule: &'static str,
        /// The quantity's value.
        value: f64,
    },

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

    /// A quasi-linear run over a table of Cm with more segments than
    /// [`crate::piecewise::MAX_TABLE_SEGMENTS`] (each averages the table at
    /// up to 4096 angles).
    #[error(
        "the quasi-linear theory over a table of Cm takes {segments} segments (output \
         intervals times segments per interval), more than the {max} it allows: each \
         averages the table at up to 4096 angles"
    )]
    TableSegments {
        /// The segments the run would take.
        segments: usize,
        /// The most allowed.
        max: usize,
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
pub(crate) fn finite(quantity: Quantity, value: f64) -> Result<f64> {
    flight::check::finite(value).map_err(|b| invalid(quantity, b.rule, b.value))
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(quantity: Quantity, value: f64) -> Result<f64> {
    flight::check::positive(value).map_err(|b| invalid(quantity, b.rule, b.value))
}

/// An [`TricyclicError::InvalidInput`].
pub(crate) fn invalid(quantity: Quantity, rule: &'static str, value: f64) -> TricyclicError {
    TricyclicError::InvalidInput {
        quantity,
        rule,
        value,
    }
}

/// A [`TricyclicError::Derived`] of size beyond [`flight::check::DERIVED_MAX`].
pub(crate) fn too_large(formula: &'static str, inputs: &[Quantity], value: f64) -> TricyclicError {
    TricyclicError::Derived {
        derived: Derived::new(formula, inputs),
        rule: flight::check::DERIVED_RULE,
        value,
    }
}
