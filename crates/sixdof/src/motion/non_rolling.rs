//! The equations of motion in the non-rolling frame N (docs/model.md
//! §10.1): the attitude and the transverse rates in N, which does not turn
//! at the spin p, so that the step-size control takes fewer steps than in
//! body axes. The body-axis equations (39) are evaluated at the body state
//! (exactly, not an approximation) and their rates turned into N:
//!
//! ```text
//! e_N' = 1/2 e_N (x) (0, 0, q_N, r_N) + k (1 - |e_N|^2) e_N
//! w_N' = R_x(phi) w_b' + p x^ x w_N = R_x(phi) w_b' + p (0, -r_N, q_N)
//! ```
//!
//! The state's layout is the body form's ([`crate::state`]), with the
//! quaternion of N and the rates in N components
//! ([`crate::frames::to_non_rolling_state`]).

use super::{state_rate, written};
use crate::body::RigidBody;
use crate::failure::MotionFailure;
use crate::frames::rotation_matrix_with;
use crate::integrator::Dynamics;
use crate::state::{ROLL_ANGLE, State, attitude, rates, velocity};
use flight::angles;
use nalgebra::Vector3;

/// The equations of motion with the attitude and the transverse rates in
/// the non-rolling frame N, which does not turn at the spin p: the body
/// equations evaluated at the body state, their rates turned into N,
/// w_N' = R_x(phi) w_b' + p x (x) w_N, and e_N' = 1/2 e_N (x) (0, 0, q_N, r_N).
#[derive(Debug, Clone, Copy)]
pub struct NonRolling<'a> {
    pub body: &'a RigidBody,
}

impl Dynamics<14> for NonRolling<'_> {
    type Failure = MotionFailure;

    /// R_b = R_N R_x(phi): the body-axis air velocity and rates are those of
    /// N turned by -phi about x, the body-axis force and w' turn back by phi.
    fn derivative(&self, t: f64, y: &State) -> Result<State, MotionFailure> {
        written(|dy| self.derivative_into(t, y, dy))
    }

    // Not inlined into the integrator: one call per evaluation, so that a
    // profile shows what the equations of motion cost.
    #[inline(never)]
    fn derivative_into(&self, _t: f64, y: &State, dy: &mut State) -> Result<(), MotionFailure> {
        let body = self.body;
        let (sf, cf) = angles::sin_cos(y[ROLL_ANGLE]);
        // R_x(-phi) u and R_x(phi) u.
        let to_body =
            |u: Vector3<f64>| Vector3::new(u[0], cf * u[1] + sf * u[2], cf * u[2] - sf * u[1]);
        let to_frame =
            |u: Vector3<f64>| Vector3::new(u[0], cf * u[1] - sf * u[2], sf * u[1] + cf * u[2]);
        let v_i = velocity(y);
        let e = attitude(y);
        let w = rates(y);
        let e_norm_squared = e.norm_squared();
        let r_n = rotation_matrix_with(&e, e_norm_squared);
        let v_b = to_body(r_n.tr_mul(&v_i));
        let (force, w_dot_b) = body.body_axes(y, &v_b, &to_body(w))?;
        let accel = r_n * to_frame(force) * body.inverse_mass + body.gravity;
        // w_N' = R_x(phi) w_b' + p x (x) w_N.
        let w_dot = to_frame(w_dot_b) + Vector3::new(0.0, -w[0] * w[2], w[0] * w[1]);
        // N turns at (0, q_N, r_N).
        let frame = Vector3::new(0.0, w[1], w[2]);
        *dy = state_rate(&v_i, &accel, (&e, e_norm_squared), &frame, &w_dot, w[0]);
        Ok(())
    }

    /// The body's checks read only the speed, the total angle (both the same
    /// in N, which differs from the body axes by a roll about x) and the
    /// altitude: the non-rolling state passes to them as it is.
    fn check_state(&self, t: f64, y: &State) -> Result<(), MotionFailure> {
        self.body.check_state(t, y)
    }

    fn scales(&self, y0: &State) -> State {
        self.body.scales(y0)
    }
}
