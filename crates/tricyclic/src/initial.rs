//! Initial conditions of the motion.
//!
//! The complex yaw is xi = beta + i alpha (docs/model.md §2), so
//! xi0 = beta0 + i alpha0 and xi0' = beta0' + i alpha0'. These two numbers fix
//! the free arms K1, K2 through (88), (89).

use crate::error::{Result, finite};
use flight::Quantity;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Aeroballistic angles and their rates at t = 0, in radians and rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct InitialYaw {
    /// alpha0 (rad).
    pub alpha_rad: f64,
    /// beta0 (rad).
    pub beta_rad: f64,
    /// alpha0' (rad/s).
    pub alpha_dot_rad_s: f64,
    /// beta0' (rad/s).
    pub beta_dot_rad_s: f64,
}

impl InitialYaw {
    /// Builds the initial conditions from degrees and degrees per second.
    pub fn from_degrees(
        alpha_deg: f64,
        beta_deg: f64,
        alpha_dot_deg_s: f64,
        beta_dot_deg_s: f64,
    ) -> Self {
        Self {
            alpha_rad: alpha_deg.to_radians(),
            beta_rad: beta_deg.to_radians(),
            alpha_dot_rad_s: alpha_dot_deg_s.to_radians(),
            beta_dot_rad_s: beta_dot_deg_s.to_radians(),
        }
    }

    /// Checks that every value is finite.
    pub fn validate(&self) -> Result<()> {
        finite(Quantity::Alpha0, self.alpha_rad)?;
        finite(Quantity::Beta0, self.beta_rad)?;
        finite(Quantity::Alpha0Dot, self.alpha_dot_rad_s)?;
        finite(Quantity::Beta0Dot, self.beta_dot_rad_s)?;
        Ok(())
    }

    /// xi0 = beta0 + i alpha0 (rad).
    pub fn xi0(&self) -> Complex64 {
        Complex64::new(self.beta_rad, self.alpha_rad)
    }

    /// xi0' = beta0' + i alpha0' (rad/s).
    pub fn xi0_dot(&self) -> Complex64 {
        Complex64::new(self.beta_dot_rad_s, self.alpha_dot_rad_s)
    }
}
