//! Where a model's dynamic pressure q', the speed V of its coefficients and
//! their Mach number come from (docs/model.md §11.1, §18): the one rule
//! that the 6-DOF and the theory's flight both follow.
//!
//! | mode | q', V | Mach number |
//! |---|---|---|
//! | [`DynamicPressure::Constant`] | the given q' and V, whatever the state (the report's run) | the fixed V / a(launch altitude), so that tabled coefficients stay constant too |
//! | [`DynamicPressure::Atmosphere`] | rho(h) V_s^2 / 2 and V_s, at the state's altitude h and air speed V_s | V_s / a(h) |
//!
//! Altitudes are geometric, in the units' length, measured from the
//! [datum](DynamicPressure::datum): the launch altitude in the atmosphere,
//! 0 (a relative altitude that no quantity reads) with constant q'.

use crate::atmosphere::{self, AtmosphereError};
use crate::units::Units;
use serde::{Deserialize, Serialize};

/// Where the dynamic pressure, the coefficients' speed and their Mach
/// number come from (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum DynamicPressure {
    /// Fixed q' and V in every coefficient; the state's own speed gives
    /// only the direction of the air velocity (and, for the theory's
    /// flight, turns the path).
    Constant {
        /// q'.
        dynamic_pressure: f64,
        /// V.
        speed: f64,
        /// Altitude whose ISA 1976 speed of sound sets the fixed Mach
        /// number, in the units' length; read only for a Mach table.
        #[serde(default)]
        launch_altitude: f64,
    },
    /// q' = rho(h) V^2 / 2 from the ISA 1976 atmosphere at the current
    /// altitude h, and V the current speed.
    Atmosphere {
        /// Altitude at launch, in the units' length.
        launch_altitude: f64,
    },
}

impl DynamicPressure {
    /// The altitude of the launch point in the altitudes this mode reads:
    /// the launch altitude in the atmosphere, 0 with constant q'.
    #[inline]
    pub fn datum(&self) -> f64 {
        match *self {
            DynamicPressure::Atmosphere { launch_altitude } => launch_altitude,
            DynamicPressure::Constant { .. } => 0.0,
        }
    }

    /// (q', V) for air speed `speed` at altitude `altitude`.
    #[inline]
    pub fn at(
        &self,
        units: Units,
        speed: f64,
        altitude: f64,
    ) -> Result<(f64, f64), AtmosphereError> {
        match *self {
            DynamicPressure::Constant {
                dynamic_pressure,
                speed,
                ..
            } => Ok((dynamic_pressure, speed)),
            DynamicPressure::Atmosphere { .. } => {
                let rho = atmosphere::density(units, altitude)?;
                Ok((0.5 * rho * speed * speed, speed))
            }
        }
    }

    /// The Mach number the coefficients are read at, for air speed `speed`
    /// at altitude `altitude` (module docs).
    #[inline]
    pub fn mach(&self, units: Units, speed: f64, altitude: f64) -> Result<f64, AtmosphereError> {
        match *self {
            DynamicPressure::Constant {
                speed,
                launch_altitude,
                ..
            } => Ok(speed / atmosphere::speed_of_sound(units, launch_altitude)?),
            DynamicPressure::Atmosphere { .. } => {
                Ok(speed / atmosphere::speed_of_sound(units, altitude)?)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_pressure_ignores_the_state_and_fixes_the_mach_number() {
        let air = DynamicPressure::Constant {
            dynamic_pressure: 400.35,
            speed: 5000.0,
            launch_altitude: 0.0,
        };
        assert_eq!(air.at(Units::FtSlugS, 1.0, 9e9), Ok((400.35, 5000.0)));
        let a0 = atmosphere::speed_of_sound(Units::FtSlugS, 0.0).unwrap();
        assert_eq!(air.mach(Units::FtSlugS, 1.0, 30_000.0), Ok(5000.0 / a0));
        assert_eq!(air.datum(), 0.0);
    }

    #[test]
    fn the_atmosphere_follows_the_state() {
        let air = DynamicPressure::Atmosphere {
            launch_altitude: 1000.0,
        };
        let rho = atmosphere::density(Units::MKgS, 5000.0).unwrap();
        assert_eq!(
            air.at(Units::MKgS, 600.0, 5000.0),
            Ok((0.5 * rho * 600.0 * 600.0, 600.0))
        );
        let a = atmosphere::speed_of_sound(Units::MKgS, 5000.0).unwrap();
        assert_eq!(air.mach(Units::MKgS, 600.0, 5000.0), Ok(600.0 / a));
        assert_eq!(air.datum(), 1000.0);
        assert!(air.at(Units::MKgS, 600.0, 30_000.0).is_err());
    }
}
