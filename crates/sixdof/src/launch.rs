//! The launch: the aeroballistic initial conditions and the 6-DOF state at
//! t = 0 they give (docs/model.md §13).
//!
//! The velocity points `flight_path` above the horizontal; the body is pitched
//! up from it by alpha0 and then yawed by -beta0; phi = 0; the body rates are
//! p0 = spin, q0 = alpha0', r0 = -beta0' (from mu = -i xi', the slow turn of
//! the flight path by gravity not added).

use crate::error::{Result, finite};
use crate::frames::{components, initial_attitude};
use crate::state::{ATTITUDE, RATES, ROLL_ANGLE, State, VELOCITY};
use flight::Quantity;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The aeroballistic initial conditions and the launch.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Launch {
    /// Air speed V0.
    pub speed: f64,
    /// Flight-path angle above the horizontal (rad).
    pub flight_path_rad: f64,
    /// alpha0 (rad).
    pub alpha_rad: f64,
    /// beta0 (rad).
    pub beta_rad: f64,
    /// alpha0' (rad/s).
    pub alpha_dot_rad_s: f64,
    /// beta0' (rad/s).
    pub beta_dot_rad_s: f64,
    /// p0 (rad/s).
    pub spin_rad_s: f64,
}

impl Launch {
    /// Checks the values: V0 > 0, finite angles with |angle| < 90 deg.
    pub fn validate(&self) -> Result<()> {
        crate::error::positive(Quantity::InitialSpeed, self.speed)?;
        for (name, angle) in [
            (Quantity::FlightPathAngle, self.flight_path_rad),
            (Quantity::Alpha0, self.alpha_rad),
            (Quantity::Beta0, self.beta_rad),
        ] {
            if !(angle.is_finite() && angle.abs() < std::f64::consts::FRAC_PI_2) {
                return Err(crate::error::invalid(
                    name,
                    "finite and within +-90 deg",
                    angle,
                ));
            }
        }
        finite(Quantity::Alpha0Dot, self.alpha_dot_rad_s)?;
        finite(Quantity::Beta0Dot, self.beta_dot_rad_s)?;
        finite(Quantity::Spin, self.spin_rad_s)?;
        Ok(())
    }

    /// The 6-DOF state at t = 0 (position at the origin).
    pub fn state(&self) -> State {
        let gamma = self.flight_path_rad;
        let attitude = initial_attitude(gamma, self.alpha_rad, self.beta_rad);
        let velocity = Vector3::new(gamma.cos(), 0.0, -gamma.sin()) * self.speed;
        let rates = Vector3::new(self.spin_rad_s, self.alpha_dot_rad_s, -self.beta_dot_rad_s);
        let mut y = State::zeros();
        y.fixed_rows_mut::<3>(VELOCITY).copy_from(&velocity);
        y.fixed_rows_mut::<4>(ATTITUDE)
            .copy_from(&components(&attitude));
        y.fixed_rows_mut::<3>(RATES).copy_from(&rates);
        y[ROLL_ANGLE] = 0.0;
        y
    }
}
