//! Errors of the 6-DOF: bad configuration, or a run that could not finish.

use crate::failure::MotionFailure;
use crate::integrator::{IntegrationFailure, InvalidSetting, Setting};
use flight::{InputError, Num, Quantity};
use std::fmt;
use thiserror::Error;

/// Why a 6-DOF simulation could not be set up or run.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SixdofError {
    /// An input quantity, or a quantity derived from the inputs (a
    /// moment over the inertia, a force over the mass, the dynamic
    /// pressure's products), broke its rule.
    #[error(transparent)]
    Input(#[from] InputError),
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
    ForcesNeedMass { cn_alpha: f64, c_axial: f64 },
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

/// An [`InputError::Invalid`].
pub fn invalid(quantity: Quantity, rule: &'static str, value: f64) -> SixdofError {
    InputError::invalid(quantity, rule, value).into()
}

/// Checks that `value` is finite (the rule is `flight`'s, shared with the
/// theory).
pub fn finite(quantity: Quantity, value: f64) -> Result<f64> {
    Ok(InputError::finite(quantity, value)?)
}

/// Checks that `value` is finite and > 0.
pub fn positive(quantity: Quantity, value: f64) -> Result<f64> {
    Ok(InputError::positive(quantity, value)?)
}

/// An [`InputError::Derived`] of size beyond [`flight::check::DERIVED_MAX`].
pub fn too_large(formula: &'static str, inputs: &[Quantity], value: f64) -> SixdofError {
    InputError::too_large(formula, inputs, value).into()
}
