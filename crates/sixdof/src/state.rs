//! The 6-DOF state vector and its layout (docs/model.md §9, §10).
//!
//! State (14 components, [`State`]):
//!
//! | index | quantity | frame |
//! |---|---|---|
//! | 0..3 | position X, Y, Z (Z down) | inertial |
//! | 3..6 | velocity | inertial |
//! | 6..10 | attitude quaternion e (scalar first), body to inertial | - |
//! | 10..13 | angular velocity (p, q, r) | body |
//! | 13 | non-rolling roll angle phi, phi' = p | - |
//!
//! The non-rolling form of the equations of motion (docs/model.md §10.1)
//! uses the same layout with the quaternion of the non-rolling frame and the
//! angular velocity in its components (see [`crate::frames`]).

use nalgebra::{SVector, Vector3, Vector4};

/// The 6-DOF state vector (see the module docs for the layout).
pub type State = SVector<f64, 14>;

/// Index of the first position component.
pub const POSITION: usize = 0;
/// Index of the first velocity component.
pub(crate) const VELOCITY: usize = 3;
/// Index of the quaternion's scalar component.
pub const ATTITUDE: usize = 6;
/// Index of the roll rate p.
pub const RATES: usize = 10;
/// Index of the non-rolling roll angle phi.
pub(crate) const ROLL_ANGLE: usize = 13;

/// The velocity (inertial).
#[inline]
pub(crate) fn velocity(y: &State) -> Vector3<f64> {
    y.fixed_rows::<3>(VELOCITY).into_owned()
}

/// The attitude quaternion (scalar first).
#[inline]
pub(crate) fn attitude(y: &State) -> Vector4<f64> {
    y.fixed_rows::<4>(ATTITUDE).into_owned()
}

/// The angular velocity.
#[inline]
pub(crate) fn rates(y: &State) -> Vector3<f64> {
    y.fixed_rows::<3>(RATES).into_owned()
}
