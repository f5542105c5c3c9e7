//! Errors of the 6-DOF: bad configuration, or a run that could not finish.

use crate::failure::MotionFailure;
use crate::integrator::{IntegrationFailure, InvalidSetting, Setting};
use flight::Num;
use serde::Serialize;
use std::fmt;
use thiserror::Error;

/// An input quantity of the 6-DOF.
///
/// `Display` gives the name used in messages; a caller maps a quantity to
/// its own field names with an exhaustive `match`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Quantity {
    /// Body mass.
    Mass,
    /// Roll moment of inertia Ixx.
    Ixx,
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
    /// The constant dynamic pressure q'.
    DynamicPressure,
    /// The constant reference speed V.
    Speed,
    /// Altitude at Z = 0 (atmosphere mode).
    LaunchAltitude,
    /// Cm_alpha.
    CmAlpha,
    /// Cm_alpha3.
    CmAlpha3,
    /// Cm_q + Cm_alphadot.
    CmQPlusAlphadot,
    /// Cm_pbeta (Magnus).
    CmPbeta,
    /// Cm_delta.
    CmDelta,
    /// The asymmetry angle delta.
    Delta,
    /// The asymmetry orientation phi_delta.
    PhiDelta,
    /// Cl_p, roll damping.
    ClP,
    /// Cl_delta, roll moment per fin cant.
    ClDelta,
    /// Fin cant delta_f.
    FinCant,
    /// Cn_alpha, normal force.
    CnAlpha,
    /// C_axial, axial force.
    CAxial,
    /// Initial air speed V0.
    InitialSpeed,
    /// Initial flight-path angle.
    FlightPathAngle,
    /// alpha0.
    Alpha0,
    /// beta0.
    Beta0,
    /// alpha0'.
    Alpha0Dot,
    /// beta0'.
    Beta0Dot,
    /// Initial spin p0.
    Spin,
    /// Relative tolerance.
    Rtol,
    /// Absolute tolerance.
    Atol,
    /// Step limit.
    MaxSteps,
    /// Rk4 steps per output interval.
    Rk4StepsPerOutput,
}

impl Quantity {
    /// The name used in messages.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Quantity::Mass => "mass",
            Quantity::Ixx => "Ixx",
            Quantity::Iyy => "Iyy",
            Quantity::Izz => "Izz",
            Quantity::Ixy => "Ixy",
            Quantity::Ixz => "Ixz",
            Quantity::Iyz => "Iyz",
            Quantity::ReferenceArea => "reference area",
            Quantity::ReferenceLength => "reference length",
            Quantity::DynamicPressure => "dynamic pressure",
            Quantity::Speed => "speed",
            Quantity::LaunchAltitude => "launch altitude",
            Quantity::CmAlpha => "cm_alpha",
            Quantity::CmAlpha3 => "cm_alpha3",
            Quantity::CmQPlusAlphadot => "cm_q_plus_alphadot",
            Quantity::CmPbeta => "cm_pbeta",
            Quantity::CmDelta => "cm_delta",
            Quantity::Delta => "delta",
            Quantity::PhiDelta => "phi_delta",
            Quantity::ClP => "cl_p",
            Quantity::ClDelta => "cl_delta",
            Quantity::FinCant => "fin_cant",
            Quantity::CnAlpha => "cn_alpha",
            Quantity::CAxial => "c_axial",
            Quantity::InitialSpeed => "initial speed",
            Quantity::FlightPathAngle => "flight path angle",
            Quantity::Alpha0 => "alpha0",
            Quantity::Beta0 => "beta0",
            Quantity::Alpha0Dot => "alpha0'",
            Quantity::Beta0Dot => "beta0'",
            Quantity::Spin => "spin",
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

/// Why a 6-DOF simulation could not be set up or run.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SixdofError {
    /// An input quantity broke a rule.
    #[error("{quantity} must be {rule}, got {}", Num(*.value))]
    InvalidInput {
        /// The quantity.
        quantity: Quantity,
        /// The rule, phrased to follow "must be".
        rule: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A quantity derived from the inputs (a moment over the inertia, a
    /// force over the mass, the dynamic pressure's products) broke its
    /// rule: the error names the quantity and the inputs it comes from.
    #[error("{derived} must be {rule}, got {}", Num(*.value))]
    Derived {
        /// The quantity and its inputs.
        derived: flight::check::Derived<Quantity>,
        /// The rule, phrased to follow "must be".
        rule: &'static str,
        /// The quantity's value.
        value: f64,
    },
    /// The inertia tensor has a non-positive principal moment.
    #[error(
        "the inertia tensor must be positive definite, but its principal moments are \
         {} (products of inertia too large for the moments)", Moments(*.0)
    )]
    NotPositiveDefinite([f64; 3]),
    /// The principal moments break the triangle inequality A + B >= C that
    /// every real mass distribution satisfies.
    #[error(
        "the inertia tensor's principal moments {} break the triangle inequality \
         (each must be <= the sum of the other two)",
        Moments(*.0)
    )]
    TriangleInequality([f64; 3]),
    /// In atmosphere mode the launch altitude is outside the ISA 1976 model.
    #[error("launch altitude must be within -1000 m to 20000 m, got {}", Num(*.launch_altitude))]
    LaunchAltitude {
        /// The launch altitude, in the case's length unit.
        launch_altitude: f64,
        /// The same in metres.
        altitude_m: f64,
    },
    /// The inertia tensor is positive definite but too close to singular to
    /// be used: its smallest principal moment is below a relative 1e-12 of
    /// the largest (where rounding decides its sign), or its inverse
    /// underflows or overflows.
    #[error(
        "the inertia tensor is too close to singular, principal moments {}: the smallest \
         must be at least 1e-12 of the largest and the inverse tensor must be finite",
        Moments(*.0)
    )]
    NearSingularInertia([f64; 3]),
    /// Aerodynamic forces are modelled (cn_alpha or c_axial non-zero) but
    /// the body has no mass.
    #[error("aerodynamic forces (cn_alpha = {}, c_axial = {}) need a mass", Num(*.cn_alpha), Num(*.c_axial))]
    ForcesNeedMass {
        /// Cn_alpha.
        cn_alpha: f64,
        /// C_axial.
        c_axial: f64,
    },
    /// A deck column and another source of the same coefficient (its
    /// scalar, its Mach-table column, or for `cm` the cubic term or the
    /// alpha table).
    #[error("the deck's {column} column and {other} give one coefficient: give one")]
    DeckConflict {
        /// The deck column.
        column: &'static str,
        /// The other source.
        other: &'static str,
    },
    /// The run ended early. The message is the failure alone ("stopped at
    /// t = ... s: why"): the caller says which run it was. The failure is
    /// not also given as the error's `source()`, so that a printed error
    /// chain says it once.
    #[error("stopped {0}")]
    Run(IntegrationFailure<MotionFailure>),
}

impl From<IntegrationFailure<MotionFailure>> for SixdofError {
    fn from(failure: IntegrationFailure<MotionFailure>) -> Self {
        SixdofError::Run(failure)
    }
}

/// An integrator setting that breaks its rule, as the input quantity it is.
impl From<InvalidSetting> for SixdofError {
    fn from(e: InvalidSetting) -> Self {
        let quantity = match e.setting {
            Setting::Rtol => Quantity::Rtol,
            Setting::Atol => Quantity::Atol,
            Setting::MaxSteps => Quantity::MaxSteps,
            Setting::Rk4StepsPerOutput => Quantity::Rk4StepsPerOutput,
        };
        invalid(quantity, e.rule, e.value)
    }
}

/// Three principal moments for a message, `[a, b, c]`, each as [`Num`].
struct Moments([f64; 3]);

impl fmt::Display for Moments {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.0;
        write!(f, "[{}, {}, {}]", Num(a), Num(b), Num(c))
    }
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, SixdofError>;

/// An [`SixdofError::InvalidInput`].
pub(crate) fn invalid(quantity: Quantity, rule: &'static str, value: f64) -> SixdofError {
    SixdofError::InvalidInput {
        quantity,
        rule,
        value,
    }
}

/// Checks that `value` is finite (the rule is `flight`'s, shared with the
/// theory).
pub(crate) fn finite(quantity: Quantity, value: f64) -> Result<f64> {
    flight::check::finite(value).map_err(|b| invalid(quantity, b.rule, b.value))
}

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(quantity: Quantity, value: f64) -> Result<f64> {
    flight::check::positive(value).map_err(|b| invalid(quantity, b.rule, b.value))
}

/// A [`SixdofError::Derived`] of size beyond [`flight::check::DERIVED_MAX`].
pub(crate) fn too_large(formula: &'static str, inputs: &[Quantity], value: f64) -> SixdofError {
    SixdofError::Derived {
        derived: flight::check::Derived::new(formula, inputs),
        rule: flight::check::DERIVED_RULE,
        value,
    }
}
