//! The output of a run: one [`Sample`] per grid point, the angles in the
//! non-rolling frame (docs/model.md §2, §14), sampled from a state of either
//! frame of the equations of motion.
//!
//! With the air velocity (u, v, w) in body axes and its transverse part
//! turned into the non-rolling frame, v_nr + i w_nr = (v + i w) e^{i phi}:
//!
//! - alpha = atan2(w_nr, u), beta = asin(v_nr / V): the aerodynamic angles in
//!   the non-rolling frame;
//! - the total angle alpha_t = atan2(sqrt(v^2 + w^2), u);
//! - the complex yaw in total-angle form xi_6 = alpha_t e^{i arg(v_nr + i w_nr)},
//!   which is what the theory's xi = beta + i alpha is compared with.

use crate::body::RigidBody;
use crate::frames::{rotation_matrix, to_non_rolling};
use crate::state::{POSITION, RATES, ROLL_ANGLE, State, attitude, velocity};
use flight::angles;
use nalgebra::Matrix3;
use num_complex::Complex64;
use serde::Serialize;

/// One output point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// t (s).
    pub t_s: f64,
    /// alpha in the non-rolling frame (rad).
    pub alpha_rad: f64,
    /// beta in the non-rolling frame (rad).
    pub beta_rad: f64,
    /// Total angle of attack (rad).
    pub total_angle_rad: f64,
    /// xi_6 = alpha_t e^{i arg(v_nr + i w_nr)} (rad).
    pub xi: Complex64,
    /// Body rates (p, q, r) (rad/s).
    pub rates_rad_s: [f64; 3],
    /// Air speed.
    pub speed: f64,
    /// Dynamic pressure in use.
    pub dynamic_pressure: f64,
    /// Position (X, Y, Z), inertial, Z down.
    pub position: [f64; 3],
    /// Non-rolling roll angle phi (rad).
    pub phi_rad: f64,
    /// The body's x axis (its nose) as a unit vector in the inertial axes
    /// (X, Y, Z), Z down.
    pub body_axis: [f64; 3],
}

impl Sample {
    /// The body axis's pitch in the inertial axes, theta = asin(-e_Z), nose
    /// up positive (rad): what a spark range reports with [`Self::yaw_rad`].
    pub fn pitch_rad(&self) -> f64 {
        (-self.body_axis[2]).clamp(-1.0, 1.0).asin()
    }

    /// The body axis's yaw in the inertial axes, psi = atan2(e_Y, e_X),
    /// nose right positive (rad).
    pub fn yaw_rad(&self) -> f64 {
        self.body_axis[1].atan2(self.body_axis[0])
    }
}

/// The output quantities of a (body-frame) state.
pub(crate) fn sample(body: &RigidBody, t_s: f64, y: &State) -> Sample {
    let r = rotation_matrix(&attitude(y));
    let v_b = r.tr_mul(&velocity(y));
    let c_nr = to_non_rolling(v_b[1], v_b[2], y[ROLL_ANGLE]);
    let rates = [y[RATES], y[RATES + 1], y[RATES + 2]];
    sample_with(body, t_s, y, &r, (v_b[0], c_nr), rates)
}

/// The output quantities of a non-rolling state (docs/model.md §10.1): its
/// quaternion gives the air velocity in the non-rolling frame directly, and
/// the body rates are its rates turned back by phi.
pub(crate) fn sample_non_rolling(body: &RigidBody, t_s: f64, y_n: &State) -> Sample {
    // The same formula on e_N gives the non-rolling frame's components.
    let attitude_n = rotation_matrix(&attitude(y_n));
    let v_n = attitude_n.tr_mul(&velocity(y_n));
    let (sf, cf) = angles::sin_cos(y_n[ROLL_ANGLE]);
    let (q, r) = (y_n[RATES + 1], y_n[RATES + 2]);
    let rates = [y_n[RATES], cf * q + sf * r, cf * r - sf * q];
    sample_with(
        body,
        t_s,
        y_n,
        &attitude_n,
        (v_n[0], Complex64::new(v_n[1], v_n[2])),
        rates,
    )
}

/// The output quantities from the state's attitude matrix `r` (whose first
/// column is the body's nose in the inertial axes in either form of the
/// state: the non-rolling frame shares the body's x axis), the axial air
/// velocity u and the transverse one in the non-rolling frame,
/// v_nr + i w_nr.
fn sample_with(
    body: &RigidBody,
    t_s: f64,
    y: &State,
    r: &Matrix3<f64>,
    (u, c_nr): (f64, Complex64),
    rates_rad_s: [f64; 3],
) -> Sample {
    let speed = (u * u + c_nr.norm_sqr()).sqrt();
    // sqrt, not hypot: air-velocity components are far from overflow.
    let transverse = c_nr.norm_sqr().sqrt();
    let total_angle = angles::atan2(transverse, u);
    let env = body.environment();
    let dynamic_pressure = env
        .dynamic_pressure(speed, env.altitude(y[POSITION + 2]))
        .map_or(f64::NAN, |(q, _)| q);
    Sample {
        t_s,
        alpha_rad: angles::atan2(c_nr.im, u),
        beta_rad: (c_nr.re / speed).asin(),
        total_angle_rad: total_angle,
        // alpha_t along the transverse velocity's direction.
        xi: if transverse > 0.0 {
            c_nr * (total_angle / transverse)
        } else {
            Complex64::new(total_angle, 0.0)
        },
        rates_rad_s,
        speed,
        dynamic_pressure,
        position: [y[POSITION], y[POSITION + 1], y[POSITION + 2]],
        phi_rad: y[ROLL_ANGLE],
        body_axis: [r[(0, 0)], r[(1, 0)], r[(2, 0)]],
    }
}
