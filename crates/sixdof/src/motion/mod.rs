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
use crate::state::{ATTITUDE, POSITION, RATES, ROLL_ANGLE, State, VELOCITY};
use nalgebra::{Vector3, Vector4};

/// k in the quaternion-norm correction k (1 - |e|^2) e (1/s): fast enough
/// to hold |e| to the local truncation error, slow against any step the
/// error control takes (2k h << 1).
pub(crate) const NORM_GAIN: f64 = 10.0;

/// The state's rate from its parts: X' = V, V' = `accel`, the quaternion
/// rate of a frame with attitude `e` turning at `frame_rate` (with the norm
/// correction), the rates' `w_dot`, and phi' = p.
#[inline]
fn state_rate(
    v_i: &Vector3<f64>,
    accel: &Vector3<f64>,
    e: &Vector4<f64>,
    frame_rate: &Vector3<f64>,
    w_dot: &Vector3<f64>,
    p: f64,
) -> State {
    let e_dot = quaternion_rate(e, frame_rate) + NORM_GAIN * (1.0 - e.norm_squared()) * e;
    let mut dy = State::zeros();
    dy.fixed_rows_mut::<3>(POSITION).copy_from(v_i);
    dy.fixed_rows_mut::<3>(VELOCITY).copy_from(accel);
    dy.fixed_rows_mut::<4>(ATTITUDE).copy_from(&e_dot);
    dy.fixed_rows_mut::<3>(RATES).copy_from(w_dot);
    dy[ROLL_ANGLE] = p;
    dy
}
