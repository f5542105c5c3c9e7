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
    #[error(
        "the body tumbled: total angle of attack {:.3} deg > 90 deg",
        Num(*.total_angle_deg)
    )]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::SixdofError;
    use crate::integrator::{IntegrationFailure, StepStats};

    /// The messages are those the results and the CLI tests hold, byte for
    /// byte, whichever layer the failure comes from.
    #[test]
    fn messages_are_unchanged() {
        let cases = [
            (
                MotionFailure::from(NonFinite { component: 3 }),
                "the state is not finite (component 3)",
            ),
            (
                MotionFailure::Tumbling {
                    total_angle_deg: 99.7534,
                },
                "the body tumbled: total angle of attack 99.753 deg > 90 deg",
            ),
            (MotionFailure::ZeroSpeed, "the air speed is zero"),
            (
                MotionFailure::from(AtmosphereError::OutOfRange {
                    altitude_m: 20001.04,
                }),
                "altitude 20001.0 m is outside the ISA 1976 model's -1000 m to 20000 m",
            ),
        ];
        for (failure, message) in cases {
            assert_eq!(failure.to_string(), message);
        }
        let run = SixdofError::Run(IntegrationFailure::Dynamics {
            t_s: 0.597341,
            failure: MotionFailure::Tumbling {
                total_angle_deg: 99.753,
            },
            stats: StepStats::default(),
        });
        assert_eq!(
            run.to_string(),
            "stopped at t = 0.597341 s: the body tumbled: total angle of attack 99.753 deg > 90 deg"
        );
        let non_finite = IntegrationFailure::Dynamics {
            t_s: 1.25,
            failure: MotionFailure::from(NonFinite { component: 3 }),
            stats: StepStats::default(),
        };
        assert_eq!(
            non_finite.to_string(),
            "at t = 1.250000 s: the state is not finite (component 3)"
        );
        let underflow = IntegrationFailure::<MotionFailure>::StepSizeUnderflow { t_s: 0.5 };
        assert_eq!(
            underflow.to_string(),
            "at t = 0.500000 s: step size underflow"
        );
    }
}
