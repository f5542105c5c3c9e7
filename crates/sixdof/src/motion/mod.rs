//! The equations of motion of a rigid body over a flat, non-rotating earth
//! (docs/model.md §10; the report's (37)-(39)), in two frames: body axes
//! (`body_axes`, the reference form, `impl Dynamics for RigidBody`) and
//! the non-rolling frame (`non_rolling`, [`NonRolling`], docs/model.md
//! §10.1, the default). Both give the same motion.
//!
//! Equations (the state is [`crate::state`]'s):
//!
//! ```text
//! X'   = V
//! m V' = R(e) F_aero + m g (0, 0, 1)           (gravity optional)
//! e'   = 1/2 e (x) (0, w) + k (1 - |e|^2) e
//! J w' = M_aero - w x (J w)                     (39), full tensor J (38)
//! phi' = p
//! ```
//!
//! The last term of e' pulls |e| back to 1 at the rate 2k, with
//! k = `NORM_GAIN` = 10 1/s, without changing the attitude that e represents (R is
//! built from e/|e|); the exact solution has |e| = 1 and is unchanged by it.
//!
//! A run fails ([`crate::failure::MotionFailure`]) when the state stops
//! being finite, the speed is zero, the altitude leaves the atmosphere model
//! or the total angle exceeds 90 deg.

mod body_axes;
mod non_rolling;

pub use non_rolling::NonRolling;

use crate::frames::quaternion_rate;
use crate::state::State;
use nalgebra::{Vector3, Vector4};

/// k in the quaternion-norm correction k (1 - |e|^2) e (1/s): fast enough
/// to hold |e| to the local truncation error, slow against any step the
/// error control takes (2k h << 1).
pub(crate) const NORM_GAIN: f64 = 10.0;

/// The rate that `into` writes, as a new state: [`Dynamics::derivative`]
/// of a right-hand side written in place.
///
/// [`Dynamics::derivative`]: crate::integrator::Dynamics::derivative
#[inline]
fn written<F>(into: impl FnOnce(&mut State) -> Result<(), F>) -> Result<State, F> {
    let mut dy = State::zeros();
    into(&mut dy)?;
    Ok(dy)
}

/// The state's rate from its parts: X' = V, V' = `accel`, the quaternion
/// rate of a frame with attitude `e` (|e|^2 = `e_norm_squared`) turning at
/// `frame_rate` (with the norm correction), the rates' `w_dot`, and
/// phi' = p, in the layout of [`crate::state`].
#[inline]
fn state_rate(
    v_i: &Vector3<f64>,
    accel: &Vector3<f64>,
    (e, e_norm_squared): (&Vector4<f64>, f64),
    frame_rate: &Vector3<f64>,
    w_dot: &Vector3<f64>,
    p: f64,
) -> State {
    let e_dot = quaternion_rate(e, frame_rate) + NORM_GAIN * (1.0 - e_norm_squared) * e;
    State::from([
        v_i[0], v_i[1], v_i[2], accel[0], accel[1], accel[2], e_dot[0], e_dot[1], e_dot[2],
        e_dot[3], w_dot[0], w_dot[1], w_dot[2], p,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{ATTITUDE, POSITION, RATES, ROLL_ANGLE, VELOCITY};

    /// The rate's components sit where the state's layout puts them.
    #[test]
    fn state_rate_follows_the_state_layout() {
        let e = Vector4::new(1.0, 0.0, 0.0, 0.0);
        let dy = state_rate(
            &Vector3::new(1.0, 2.0, 3.0),
            &Vector3::new(4.0, 5.0, 6.0),
            (&e, 1.0),
            &Vector3::new(2.0, 4.0, 6.0),
            &Vector3::new(7.0, 8.0, 9.0),
            10.0,
        );
        assert_eq!(dy.fixed_rows::<3>(POSITION), Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(dy.fixed_rows::<3>(VELOCITY), Vector3::new(4.0, 5.0, 6.0));
        // e' = 1/2 (1, 0, 0, 0) (x) (0, w) = (0, w/2).
        assert_eq!(
            dy.fixed_rows::<4>(ATTITUDE),
            Vector4::new(0.0, 1.0, 2.0, 3.0)
        );
        assert_eq!(dy.fixed_rows::<3>(RATES), Vector3::new(7.0, 8.0, 9.0));
        assert_eq!(dy[ROLL_ANGLE], 10.0);
    }
}
