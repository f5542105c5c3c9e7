//! Unit systems: every input of a case is in one consistent system.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Standard gravity (m/s^2).
pub(crate) const G_SI: f64 = 9.806_65;
/// One foot in metres.
pub(crate) const FOOT_M: f64 = 0.3048;
/// One slug in kilograms.
pub(crate) const SLUG_KG: f64 = 14.593_902_937_206_364;

/// A consistent unit system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Units {
    /// Feet, slugs, seconds (lbf, psf): the report's.
    #[serde(rename = "ft-slug-s")]
    FtSlugS,
    /// Metres, kilograms, seconds (N, Pa).
    #[serde(rename = "m-kg-s")]
    MKgS,
}

impl Units {
    /// Standard gravity: 9.80665 m/s^2 or 32.174 ft/s^2.
    pub fn gravity(self) -> f64 {
        G_SI / self.metres_per_length()
    }

    /// Metres per unit of length.
    pub fn metres_per_length(self) -> f64 {
        match self {
            Units::FtSlugS => FOOT_M,
            Units::MKgS => 1.0,
        }
    }

    /// Units of density per kg/m^3 (1 for SI, slug/ft^3 per kg/m^3 otherwise).
    pub(crate) fn density_per_si(self) -> f64 {
        match self {
            Units::FtSlugS => FOOT_M.powi(3) / SLUG_KG,
            Units::MKgS => 1.0,
        }
    }
}

impl fmt::Display for Units {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Units::FtSlugS => "ft-slug-s",
            Units::MKgS => "m-kg-s",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_gravity_and_sea_level_density_in_both_systems() {
        assert!((Units::FtSlugS.gravity() - 32.174_048_6).abs() < 1e-6);
        assert_eq!(Units::MKgS.gravity(), 9.806_65);
        // ISA sea level 1.225 kg/m^3 = 0.0023769 slug/ft^3.
        assert!((1.225 * Units::FtSlugS.density_per_si() - 0.002_376_9).abs() < 1e-7);
    }
}
