//! The equations of motion in body axes: the Euler equations (39) as
//! written, with the full inertia tensor (38) (docs/model.md §10), the
//! reference form; and their body-axis part, shared with the non-rolling
//! form (the loads and w' at the body-axis air velocity and rates).

use super::{state_rate, written};
use crate::aero::Pressure;
use crate::body::RigidBody;
use crate::failure::MotionFailure;
use crate::frames::rotation_matrix_with;
use crate::integrator::{Dynamics, NonFinite};
use crate::state::{POSITION, RATES, State, VELOCITY, attitude, rates, velocity};
use nalgebra::Vector3;

impl RigidBody {
    /// The body-axis part of the equations of motion, shared by both frames:
    /// for the air velocity `v_b` and the rates `w` in body axes at the
    /// state `y`, the aerodynamic force F (body axes) and w' from (39),
    /// J w' = M_aero - w x (J w).
    ///
    /// The tables and the atmosphere are read at the speed, the total angle
    /// and the altitude: a state whose speed or altitude is not finite stops
    /// here, with the component at fault. Nothing else is checked per
    /// evaluation: the integrator checks each accepted state, and a rate
    /// that is not finite fails its step.
    #[inline(always)]
    pub(super) fn body_axes(
        &self,
        y: &State,
        v_b: &Vector3<f64>,
        w: &Vector3<f64>,
    ) -> Result<(Vector3<f64>, Vector3<f64>), MotionFailure> {
        let speed = v_b.norm();
        let z = y[POSITION + 2];
        if !(speed.is_finite() && speed > 0.0 && z.is_finite()) {
            NonFinite::check(y)?;
            return Err(if speed == 0.0 {
                MotionFailure::ZeroSpeed
            } else {
                // Finite components whose speed overflows.
                NonFinite {
                    component: VELOCITY,
                }
                .into()
            });
        }
        let altitude = self.environment.altitude(z);
        let at_altitude;
        let pressure = match &self.constant_pressure {
            Some(p) => p,
            None => {
                let (qbar, v_ref) = self.environment.dynamic_pressure(speed, altitude)?;
                at_altitude = Pressure::new(qbar, v_ref, &self.vehicle.reference);
                &at_altitude
            }
        };
        let mach = self.mach(speed, altitude)?;
        let loads = self
            .aero
            .loads_at((v_b, speed), w, self.trim_direction, pressure, mach);
        let w_dot = self.euler(&loads.moment, w);
        Ok((loads.force, w_dot))
    }
}

impl Dynamics<14> for RigidBody {
    type Failure = MotionFailure;

    fn derivative(&self, t: f64, y: &State) -> Result<State, MotionFailure> {
        written(|dy| self.derivative_into(t, y, dy))
    }

    // Not inlined into the integrator: one call per evaluation, so that a
    // profile shows what the equations of motion cost.
    #[inline(never)]
    fn derivative_into(&self, _t: f64, y: &State, dy: &mut State) -> Result<(), MotionFailure> {
        let v_i = velocity(y);
        let e_raw = attitude(y);
        let w = rates(y);
        let e_norm_squared = e_raw.norm_squared();
        let r = rotation_matrix_with(&e_raw, e_norm_squared);
        let v_b = r.tr_mul(&v_i);
        let (force, w_dot) = self.body_axes(y, &v_b, &w)?;
        let accel = r * force * self.inverse_mass + self.gravity;
        *dy = state_rate(&v_i, &accel, (&e_raw, e_norm_squared), &w, &w_dot, w[0]);
        Ok(())
    }

    fn check_state(&self, _t: f64, y: &State) -> Result<(), MotionFailure> {
        NonFinite::check(y)?;
        let v_b = Self::air_velocity_body(y);
        let speed = v_b.norm();
        if speed == 0.0 {
            return Err(MotionFailure::ZeroSpeed);
        }
        // The state must be one the equations of motion can be evaluated at.
        let altitude = self.environment.altitude(y[POSITION + 2]);
        self.environment.dynamic_pressure(speed, altitude)?;
        self.mach(speed, altitude)?;
        // The total angle atan2(|(v, w)|, u) is below 90 deg whenever u > 0,
        // so it is taken only when u <= 0.
        if v_b[0] <= 0.0 {
            let total_angle = v_b[1].hypot(v_b[2]).atan2(v_b[0]);
            if total_angle > std::f64::consts::FRAC_PI_2 {
                return Err(MotionFailure::Tumbling {
                    total_angle_deg: total_angle.to_degrees(),
                });
            }
        }
        Ok(())
    }

    /// Position in units of (initial speed x 1 s), velocity in units of the
    /// initial speed, the quaternion in units of 1, rates in units of
    /// max(|w0|, 1 rad/s), phi in radians.
    fn scales(&self, y0: &State) -> State {
        let speed = velocity(y0).norm().max(f64::MIN_POSITIVE);
        let rate = rates(y0).norm().max(1.0);
        let mut s = State::repeat(1.0);
        s.fixed_rows_mut::<3>(POSITION).fill(speed);
        s.fixed_rows_mut::<3>(VELOCITY).fill(speed);
        s.fixed_rows_mut::<3>(RATES).fill(rate);
        s
    }
}
