//! The input quantities of the two models and the errors about them, one
//! vocabulary for both: a [`Quantity`] names an input (or a dimensional
//! derivative the theory forms from inputs), an [`InputError`] says which
//! rule of [`crate::check`] it broke, or which derived quantity grew beyond
//! [`crate::check::DERIVED_MAX`] and from which inputs. A caller maps a
//! quantity to its own field names with one exhaustive `match`.

use crate::check::{self, Derived};
use crate::coefficient::Coefficient;
use crate::fmt::Num;
use serde::Serialize;
use std::fmt;

/// An input quantity of the theory or the 6-DOF, in the report's notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Quantity {
    /// The body's mass.
    Mass,
    /// Roll moment of inertia Ix (= Ixx).
    Ix,
    /// Transverse moment of inertia I of the symmetric body (the theory's).
    I,
    /// Moment of inertia Iyy.
    Iyy,
    /// Moment of inertia Izz.
    Izz,
    /// Product of inertia Ixy.
    Ixy,
    /// Product of inertia Ixz.
    Ixz,
    /// Product of inertia Iyz.
    Iyz,
    /// Reference area S.
    ReferenceArea,
    /// Reference length d.
    ReferenceLength,
    /// The dynamic pressure q'.
    DynamicPressure,
    /// The speed V.
    Speed,
    /// The initial air speed V0 (6-DOF).
    InitialSpeed,
    /// The altitude at Z = 0 (atmosphere mode).
    LaunchAltitude,
    /// The roll rate p.
    Spin,
    /// A tabled coefficient.
    Coefficient(Coefficient),
    /// Cm_alpha3, the cubic term of the static moment (6-DOF).
    CmAlpha3,
    /// Static moment derivative M_alpha.
    MAlpha,
    /// Damping derivative M_qa.
    MQa,
    /// Magnus derivative M_pb.
    MPb,
    /// Trim moment derivative M_delta.
    MDelta,
    /// The asymmetry angle delta.
    Delta,
    /// The asymmetry orientation phi_delta.
    PhiDelta,
    /// Fin cant delta_f.
    FinCant,
    /// Real part of an added body-fixed moment.
    ExtraMomentRe,
    /// Imaginary part of an added body-fixed moment.
    ExtraMomentIm,
    /// The initial flight-path angle.
    FlightPathAngle,
    Alpha0,
    Beta0,
    /// alpha0'.
    Alpha0Dot,
    /// beta0'.
    Beta0Dot,
    /// G = g cos(gamma)/V, gravity's turn of the flight path.
    Gravity,
    /// L = (Cn_alpha - C_axial) q'S/(m V), the forces' turn of the flight path.
    Lift,
    /// The integrator's relative tolerance.
    Rtol,
    /// The integrator's absolute tolerance.
    Atol,
    /// The integrator's step limit.
    MaxSteps,
    /// Rk4 steps per output interval.
    Rk4StepsPerOutput,
}

impl Quantity {
    /// The name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Mass => "mass",
            Quantity::Ix => "Ix",
            Quantity::I => "I",
            Quantity::Iyy => "Iyy",
            Quantity::Izz => "Izz",
            Quantity::Ixy => "Ixy",
            Quantity::Ixz => "Ixz",
            Quantity::Iyz => "Iyz",
            Quantity::ReferenceArea => "reference area S",
            Quantity::ReferenceLength => "reference length d",
            Quantity::DynamicPressure => "dynamic pressure q'",
            Quantity::Speed => "speed V",
            Quantity::InitialSpeed => "initial speed",
            Quantity::LaunchAltitude => "launch altitude",
            Quantity::Spin => "p",
            Quantity::Coefficient(c) => c.symbol(),
            Quantity::CmAlpha3 => "cm_alpha3",
            Quantity::MAlpha => "M_alpha",
            Quantity::MQa => "M_qa",
            Quantity::MPb => "M_pb",
            Quantity::MDelta => "M_delta",
            Quantity::Delta => "delta",
            Quantity::PhiDelta => "phi_delta",
            Quantity::FinCant => "fin cant",
            Quantity::ExtraMomentRe => "extra moment (real part)",
            Quantity::ExtraMomentIm => "extra moment (imaginary part)",
            Quantity::FlightPathAngle => "flight path angle",
            Quantity::Alpha0 => "alpha0",
            Quantity::Beta0 => "beta0",
            Quantity::Alpha0Dot => "alpha0'",
            Quantity::Beta0Dot => "beta0'",
            Quantity::Gravity => "G = g cos(gamma)/V",
            Quantity::Lift => "L = (Cn_alpha - C_axial) q'S/(m V)",
            Quantity::Rtol => "rtol",
            Quantity::Atol => "atol",
            Quantity::MaxSteps => "max_steps",
            Quantity::Rk4StepsPerOutput => "rk4_steps_per_output",
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl From<Coefficient> for Quantity {
    fn from(c: Coefficient) -> Self {
        Quantity::Coefficient(c)
    }
}

/// An input that breaks a rule, as either model reports it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    /// An input quantity broke a rule (non-finite, non-positive, ...).
    #[error("{quantity} must be {rule}, got {}", Num(*.value))]
    Invalid {
        quantity: Quantity,
        /// The rule, phrased to follow "must be".
        rule: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A quantity derived from the inputs (M_alpha/I, a moment over the
    /// inertia, a force over the mass) broke its rule: the error names the
    /// quantity, its formula and the inputs it comes from.
    #[error("{derived} must be {rule}, got {}", Num(*.value))]
    Derived {
        /// The quantity and its inputs.
        derived: Derived<Quantity>,
        /// The rule, phrased to follow "must be".
        rule: &'static str,
        /// The quantity's value.
        value: f64,
    },
}

impl InputError {
    /// `quantity` broke `rule` with `value`.
    pub fn invalid(quantity: Quantity, rule: &'static str, value: f64) -> Self {
        InputError::Invalid {
            quantity,
            rule,
            value,
        }
    }

    /// The quantity `formula` of `inputs` is beyond
    /// [`check::DERIVED_MAX`] in size.
    pub fn too_large(formula: &'static str, inputs: &[Quantity], value: f64) -> Self {
        InputError::Derived {
            derived: Derived::new(formula, inputs),
            rule: check::DERIVED_RULE,
            value,
        }
    }

    /// `value` if it is finite ([`check::finite`]).
    pub fn finite(quantity: Quantity, value: f64) -> Result<f64, Self> {
        check::finite(value).map_err(|b| Self::invalid(quantity, b.rule, b.value))
    }

    /// `value` if it is finite and > 0 ([`check::positive`]).
    pub fn positive(quantity: Quantity, value: f64) -> Result<f64, Self> {
        check::positive(value).map_err(|b| Self::invalid(quantity, b.rule, b.value))
    }
}
