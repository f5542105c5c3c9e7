//! Why the rigid body's equations of motion could not be evaluated or its
//! motion continued (docs/model.md §10): the state is not finite, the air
//! speed is zero, the altitude left the atmosphere model (§12), or the body
//! tumbled. The failure of both forms of the equations of motion
//! ([`crate::motion`]), which the integrator reports with its time.

use crate::integrator::NonFinite;
use flight::Num;
use flight::atmosphere::AtmosphereError;
use serde::Serialize;

/// Why the equations of motion could not be evaluated or continued.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
pub enum MotionFailure {
    /// A state component is NaN or infinite.
    #[error(transparent)]
    NonFinite(#[from] NonFinite),
    /// The total angle of attack passed 90 degrees.
    #[error("the body tumbled: total angle of attack {total_angle_deg:.3} deg > 90 deg")]
    Tumbling {
        /// The total angle when detected (deg).
        total_angle_deg: f64,
    },
    /// The air speed is zero.
    #[error("the air speed is zero")]
    ZeroSpeed,
    /// The altitude left the range of the atmosphere model.
    #[error(
        "altitude {:.1} m is outside the ISA 1976 model's -1000 m to 20000 m",
        Num(*.altitude_m)
    )]
    AtmosphereRange {
        /// Altitude (m).
        altitude_m: f64,
    },
}

impl From<AtmosphereError> for MotionFailure {
    fn from(e: AtmosphereError) -> Self {
        match e {
            AtmosphereError::OutOfRange { altitude_m } => {
                MotionFailure::AtmosphereRange { altitude_m }
            }
        }
    }
}
