//! Frames and attitude (docs/model.md §2, §9, §10).
//!
//! - Inertial axes: X downrange (horizontal), Y right, Z down.
//! - Body axes: x along the symmetry axis to the nose, y right, z down.
//! - The attitude is the unit quaternion e = (e0, e1, e2, e3) taking body
//!   components to inertial ones, v_i = R(e) v_b, with kinematics
//!   e' = 1/2 e (x) (0, w) (w the body angular velocity).
//! - The non-rolling (aeroballistic) frame shares the body x axis and does not
//!   roll; the body is it turned by phi about x, phi' = p. Transverse body
//!   components y + i z become (y + i z) e^{i phi} in it.
//! - The equations of motion are integrated in either frame ([`Frame`],
//!   docs/model.md §10.1); [`to_non_rolling_state`] and `to_body_state`
//!   turn a state from one to the other.

use crate::state::{ATTITUDE, RATES, ROLL_ANGLE, State, attitude, rates};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3, Vector4};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The initial attitude: the velocity `flight_path_rad` above the horizontal,
/// the body pitched up from it by `alpha_rad` and then yawed by `-beta_rad`
/// (docs/model.md §13), so that the air velocity in body axes is
/// V (cos alpha cos beta, cos alpha sin beta, sin alpha): u = V cos alpha,
/// w = V sin alpha when beta = 0, and v > 0 for beta > 0.
pub(crate) fn initial_attitude(
    flight_path_rad: f64,
    alpha_rad: f64,
    beta_rad: f64,
) -> UnitQuaternion<f64> {
    let pitch = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), flight_path_rad + alpha_rad);
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -beta_rad);
    pitch * yaw
}

/// e' = 1/2 e (x) (0, w) for e = (e0, e1, e2, e3) scalar first.
#[inline]
pub(crate) fn quaternion_rate(e: &Vector4<f64>, w: &Vector3<f64>) -> Vector4<f64> {
    let (e0, e1, e2, e3) = (e[0], e[1], e[2], e[3]);
    let (p, q, r) = (w[0], w[1], w[2]);
    0.5 * Vector4::new(
        -e1 * p - e2 * q - e3 * r,
        e0 * p + e2 * r - e3 * q,
        e0 * q + e3 * p - e1 * r,
        e0 * r + e1 * q - e2 * p,
    )
}

/// R(e), body to inertial, for the quaternion e/|e| (e need not be unit):
/// the usual quadratic form divided by |e|^2, without a square root.
#[inline]
pub(crate) fn rotation_matrix(e: &Vector4<f64>) -> Matrix3<f64> {
    rotation_matrix_with(e, e.norm_squared())
}

/// [`rotation_matrix`] given |e|^2 = `norm_squared`.
#[inline]
pub(crate) fn rotation_matrix_with(e: &Vector4<f64>, norm_squared: f64) -> Matrix3<f64> {
    let (e0, e1, e2, e3) = (e[0], e[1], e[2], e[3]);
    let s = 1.0 / norm_squared;
    let (s2, e00, e11, e22, e33) = (2.0 * s, e0 * e0, e1 * e1, e2 * e2, e3 * e3);
    Matrix3::new(
        (e00 + e11 - e22 - e33) * s,
        (e1 * e2 - e0 * e3) * s2,
        (e1 * e3 + e0 * e2) * s2,
        (e1 * e2 + e0 * e3) * s2,
        (e00 - e11 + e22 - e33) * s,
        (e2 * e3 - e0 * e1) * s2,
        (e1 * e3 - e0 * e2) * s2,
        (e2 * e3 + e0 * e1) * s2,
        (e00 - e11 - e22 + e33) * s,
    )
}

/// The unit quaternion of scalar-first components (normalised).
#[inline]
pub fn unit_quaternion(e: &Vector4<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(e[0], e[1], e[2], e[3]))
}

/// Scalar-first components of a unit quaternion.
#[inline]
pub(crate) fn components(q: &UnitQuaternion<f64>) -> Vector4<f64> {
    Vector4::new(q.w, q.i, q.j, q.k)
}

/// Transverse components y + i z of a body vector, in the non-rolling frame.
#[inline]
pub(crate) fn to_non_rolling(y_body: f64, z_body: f64, phi_rad: f64) -> Complex64 {
    Complex64::new(y_body, z_body) * Complex64::from_polar(1.0, phi_rad)
}

/// The frame the equations of motion are integrated in (docs/model.md
/// §10.1). Both give the same motion; the non-rolling form's state does not
/// turn at the spin p, so the step-size control takes fewer steps, and it is
/// the default (faster on every bundled case).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Frame {
    /// Body axes: the Euler equations (39) as written, the reference form.
    Body,
    /// The attitude and the transverse rates in the non-rolling frame.
    #[default]
    NonRolling,
}

impl std::fmt::Display for Frame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Frame::Body => "body",
            Frame::NonRolling => "non-rolling",
        })
    }
}

/// The state in the non-rolling frame (docs/model.md §10.1): the same
/// layout, with the quaternion of the non-rolling frame N (N to inertial)
/// and the angular velocity in N components; phi turns N into the body.
pub fn to_non_rolling_state(y_b: &State) -> State {
    let phi = y_b[ROLL_ANGLE];
    let (s, c) = (-0.5 * phi).sin_cos();
    let e = attitude(y_b);
    let (sf, cf) = phi.sin_cos();
    let w = rates(y_b);
    let mut y = *y_b;
    // e_N = e_b (x) q_x(-phi).
    y[ATTITUDE] = e[0] * c - e[1] * s;
    y[ATTITUDE + 1] = e[0] * s + e[1] * c;
    y[ATTITUDE + 2] = e[2] * c + e[3] * s;
    y[ATTITUDE + 3] = e[3] * c - e[2] * s;
    // w_N = R_x(phi) w_b.
    y[RATES + 1] = cf * w[1] - sf * w[2];
    y[RATES + 2] = sf * w[1] + cf * w[2];
    y
}

/// The body state of a non-rolling one ([`to_non_rolling_state`] inverted).
pub(crate) fn to_body_state(y_n: &State) -> State {
    body_state(y_n, y_n[ROLL_ANGLE].sin_cos())
}

/// [`to_body_state`] with (sin phi, cos phi) given.
#[inline]
fn body_state(y_n: &State, (sf, cf): (f64, f64)) -> State {
    let (s, c) = (0.5 * y_n[ROLL_ANGLE]).sin_cos();
    let e = attitude(y_n);
    let w = rates(y_n);
    let mut y = *y_n;
    // e_b = e_N (x) q_x(phi).
    y[ATTITUDE] = e[0] * c - e[1] * s;
    y[ATTITUDE + 1] = e[0] * s + e[1] * c;
    y[ATTITUDE + 2] = e[2] * c + e[3] * s;
    y[ATTITUDE + 3] = e[3] * c - e[2] * s;
    // w_b = R_x(-phi) w_N.
    y[RATES + 1] = cf * w[1] + sf * w[2];
    y[RATES + 2] = -sf * w[1] + cf * w[2];
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_attitude_gives_the_model_md_section_13_velocity_components() {
        let (gamma, alpha, beta) = (1f64.to_radians(), 10f64.to_radians(), 4f64.to_radians());
        let q = initial_attitude(gamma, alpha, beta);
        let v_i = Vector3::new(gamma.cos(), 0.0, -gamma.sin()) * 5000.0;
        let v_b = q.inverse_transform_vector(&v_i);
        let want = Vector3::new(
            alpha.cos() * beta.cos(),
            alpha.cos() * beta.sin(),
            alpha.sin(),
        ) * 5000.0;
        assert!((v_b - want).norm() < 1e-9, "{v_b} vs {want}");
    }

    #[test]
    fn quaternion_rate_matches_nalgebra_composition() {
        let q = initial_attitude(0.3, 0.2, -0.1);
        let w = Vector3::new(37.7, 1.2, -0.7);
        let h = 1e-6;
        let ahead = q * UnitQuaternion::from_scaled_axis(w * h);
        let behind = q * UnitQuaternion::from_scaled_axis(-w * h);
        let numeric = (components(&ahead) - components(&behind)) / (2.0 * h);
        assert!((numeric - quaternion_rate(&components(&q), &w)).norm() < 1e-7);
    }

    #[test]
    fn rotation_matrix_matches_nalgebra_for_unnormalised_quaternions() {
        let q = initial_attitude(0.3, 0.2, -0.1)
            * UnitQuaternion::from_scaled_axis(Vector3::new(1.1, -0.4, 0.25));
        let want = q.to_rotation_matrix().into_inner();
        let got = rotation_matrix(&(components(&q) * 1.7));
        assert!((got - want).norm() < 1e-15);
    }

    #[test]
    fn non_rolling_frame_turns_by_phi() {
        let c = to_non_rolling(1.0, 0.0, std::f64::consts::FRAC_PI_2);
        assert!((c - Complex64::new(0.0, 1.0)).norm() < 1e-15);
    }
}
