//! The environment of the flight: gravity, the unit system, and the
//! dynamic-pressure model, constant or from the ISA 1976 atmosphere at the
//! current altitude (docs/model.md §9, §12).
//!
//! The model itself, q' and V of a flight state and the Mach number the
//! coefficients are read at, is [`flight::DynamicPressure`]'s (shared with
//! the theory's point-mass flight); here it is checked and evaluated at the
//! 6-DOF's altitude h = datum - Z (Z down).

use crate::error::{Result, SixdofError, finite, positive};
use flight::Quantity;
use flight::Units;
use flight::atmosphere::{self, AtmosphereError};
use serde::{Deserialize, Serialize};

pub use flight::DynamicPressure;

/// Gravity, units and the dynamic-pressure model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    /// Unit system (sets g and the atmosphere's units).
    pub units: Units,
    /// Gravity on or off.
    pub gravity: bool,
    /// Dynamic pressure model.
    pub dynamic_pressure: DynamicPressure,
}

impl Environment {
    /// Checks the constants of the dynamic-pressure model.
    pub fn validate(&self) -> Result<()> {
        match self.dynamic_pressure {
            DynamicPressure::Constant {
                dynamic_pressure,
                speed,
                ..
            } => {
                positive(Quantity::DynamicPressure, dynamic_pressure)?;
                positive(Quantity::Speed, speed)?;
            }
            DynamicPressure::Atmosphere { launch_altitude } => {
                finite(Quantity::LaunchAltitude, launch_altitude)?;
                let metres = launch_altitude * self.units.metres_per_length();
                if let Err(AtmosphereError::OutOfRange { altitude_m }) =
                    atmosphere::check_altitude_si(metres)
                {
                    return Err(SixdofError::LaunchAltitude {
                        launch_altitude,
                        altitude_m,
                    });
                }
            }
        }
        Ok(())
    }

    /// (q', V) for air velocity of magnitude `speed` at altitude `altitude`.
    #[inline]
    pub(crate) fn dynamic_pressure(
        &self,
        speed: f64,
        altitude: f64,
    ) -> std::result::Result<(f64, f64), AtmosphereError> {
        self.dynamic_pressure.at(self.units, speed, altitude)
    }

    /// The Mach number the coefficients are read at for air speed `speed`
    /// at altitude `altitude` (the rule is `flight::air`'s): V / a(h) in
    /// atmosphere mode, the constant V / a(launch altitude) with constant
    /// dynamic pressure.
    #[inline]
    pub fn mach(&self, speed: f64, altitude: f64) -> std::result::Result<f64, AtmosphereError> {
        self.dynamic_pressure.mach(self.units, speed, altitude)
    }

    /// Altitude above the model's datum for inertial Z (down).
    #[inline]
    pub(crate) fn altitude(&self, z: f64) -> f64 {
        self.dynamic_pressure.datum() - z
    }
}
