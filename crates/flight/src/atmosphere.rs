//! The ISA 1976 standard atmosphere: the troposphere to 11 km and the
//! isothermal lower stratosphere to 20 km.
//!
//! ```text
//! h <= 11 km:  T = 288.15 K - 0.0065 K/m h,  p = 101325 Pa (T/288.15)^5.25588
//! h <= 20 km:  T = 216.65 K,                 p = 22632.1 Pa e^{-(h - 11000)/6341.62}
//! rho = p / (287.053 T)
//! a   = sqrt(1.4 287.053 T)                      (speed of sound)
//! ```
//!
//! These are the formulas in geopotential altitude; the 6-DOF feeds them the
//! geometric altitude, as the model's documentation does, which differs from the
//! geopotential one by h^2/R_earth (63 m, 0.6 % in density, at 20 km).

use crate::fmt::Num;
use crate::units::Units;
use serde::Serialize;

/// Lowest altitude accepted (m).
pub(crate) const H_MIN_M: f64 = -1000.0;
/// Highest altitude accepted (m).
pub(crate) const H_MAX_M: f64 = 20_000.0;

/// Why the atmosphere has no density for an altitude.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
pub enum AtmosphereError {
    /// The altitude is outside `H_MIN_M`..=`H_MAX_M` (or NaN).
    #[error(
        "altitude {:.1} m is outside the ISA 1976 model's -1000 m to 20000 m",
        Num(*.altitude_m)
    )]
    OutOfRange {
        /// Geometric altitude (m).
        altitude_m: f64,
    },
}

/// Checks that the geometric altitude `h_m` (m) is inside the model.
#[inline]
pub fn check_altitude_si(h_m: f64) -> Result<f64, AtmosphereError> {
    if (H_MIN_M..=H_MAX_M).contains(&h_m) {
        Ok(h_m)
    } else {
        Err(AtmosphereError::OutOfRange { altitude_m: h_m })
    }
}

/// Ratio of specific heats of air.
pub(crate) const GAMMA_AIR: f64 = 1.4;
/// Specific gas constant of air (J/(kg K)).
pub(crate) const R_AIR: f64 = 287.053;

/// Temperature (K) at geometric altitude `h_m` (m).
#[inline]
pub(crate) fn temperature_si(h_m: f64) -> Result<f64, AtmosphereError> {
    check_altitude_si(h_m)?;
    Ok(if h_m <= 11_000.0 {
        288.15 - 0.0065 * h_m
    } else {
        216.65
    })
}

/// Speed of sound (m/s) at geometric altitude `h_m` (m): sqrt(1.4 R T(h)).
#[inline]
pub(crate) fn speed_of_sound_si(h_m: f64) -> Result<f64, AtmosphereError> {
    Ok((GAMMA_AIR * R_AIR * temperature_si(h_m)?).sqrt())
}

/// Speed of sound in the case's units (length unit per second) at altitude
/// `h` in its length unit.
#[inline]
pub fn speed_of_sound(units: Units, h: f64) -> Result<f64, AtmosphereError> {
    let m = units.metres_per_length();
    Ok(speed_of_sound_si(h * m)? / m)
}

/// Air density (kg/m^3) at geometric altitude `h_m` (m).
#[inline]
pub(crate) fn density_si(h_m: f64) -> Result<f64, AtmosphereError> {
    check_altitude_si(h_m)?;
    let (t, p) = if h_m <= 11_000.0 {
        let t = 288.15 - 0.0065 * h_m;
        (t, 101_325.0 * (t / 288.15).powf(5.255_88))
    } else {
        (216.65, 22_632.1 * (-(h_m - 11_000.0) / 6_341.62).exp())
    };
    Ok(p / (287.053 * t))
}

/// Air density in the case's units at altitude `h` in its length unit.
#[inline]
pub fn density(units: Units, h: f64) -> Result<f64, AtmosphereError> {
    Ok(density_si(h * units.metres_per_length())? * units.density_per_si())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values of the U.S. Standard Atmosphere 1976 tables by geopotential
    /// altitude, the altitude the formulas take.
    #[test]
    fn isa1976_table_densities() {
        for (h, rho) in [
            (0.0, 1.2250),
            (5_000.0, 0.736_43),
            (11_000.0, 0.363_92),
            (15_000.0, 0.193_67),
            (20_000.0, 0.088_035),
        ] {
            let got = density_si(h).unwrap();
            assert!((got / rho - 1.0).abs() < 5e-4, "h = {h}: {got} vs {rho}");
        }
        // Continuous at the tropopause, to the 6 digits of the constants.
        let below = density_si(11_000.0).unwrap();
        let above = density_si(11_000.0 + 1e-6).unwrap();
        assert!((below / above - 1.0).abs() < 1e-5);
    }

    #[test]
    fn isa1976_speed_of_sound_at_sea_level_and_in_the_stratosphere() {
        assert!((speed_of_sound_si(0.0).unwrap() - 340.29).abs() < 0.01);
        for h in [11_000.0, 15_000.0, 20_000.0] {
            let a = speed_of_sound_si(h).unwrap();
            assert!((a - 295.07).abs() < 0.01, "h = {h}: {a}");
        }
        let ft = speed_of_sound(Units::FtSlugS, 0.0).unwrap();
        assert!((ft * 0.3048 - 340.29).abs() < 0.01, "{ft}");
        assert!(speed_of_sound_si(20_001.0).is_err());
        assert!(speed_of_sound(Units::MKgS, f64::NAN).is_err());
    }

    #[test]
    fn outside_the_model_is_a_failure() {
        assert_eq!(
            density_si(20_001.0),
            Err(AtmosphereError::OutOfRange {
                altitude_m: 20_001.0
            })
        );
        assert!(density(Units::FtSlugS, 70_000.0).is_err());
        assert_eq!(
            density(Units::MKgS, 1e308).unwrap_err().to_string(),
            "altitude 1.0e308 m is outside the ISA 1976 model's -1000 m to 20000 m"
        );
        assert!((density(Units::FtSlugS, 0.0).unwrap() - 0.002_376_9).abs() < 1e-7);
    }
}
