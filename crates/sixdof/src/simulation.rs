//! A 6-DOF run: the initial state from the aeroballistic initial conditions,
//! integration on the output grid, and the output in the non-rolling frame.
//!
//! # Initial state (docs/model.md §13)
//!
//! The velocity points `flight_path` above the horizontal; the body is pitched
//! up from it by alpha0 and then yawed by -beta0; phi = 0; the body rates are
//! p0 = spin, q0 = alpha0', r0 = -beta0' (from mu = -i xi', the slow turn of
//! the flight path by gravity not added).
//!
//! # Output (docs/model.md §2, §14)
//!
//! With the air velocity (u, v, w) in body axes and its transverse part
//! turned into the non-rolling frame, v_nr + i w_nr = (v + i w) e^{i phi}:
//!
//! - alpha = atan2(w_nr, u), beta = asin(v_nr / V): the aerodynamic angles in
//!   the non-rolling frame;
//! - the total angle alpha_t = atan2(sqrt(v^2 + w^2), u);
//! - the complex yaw in total-angle form xi_6 = alpha_t e^{i arg(v_nr + i w_nr)},
//!   which is what the theory's xi = beta + i alpha is compared with.

use crate::aero::Aerodynamics;
use crate::error::{Quantity, Result, finite};
use crate::frames::{components, initial_attitude, to_non_rolling};
use crate::integrator::{IntegratorConfig, StepStats, integrate};
use crate::rigid_body::{
    ATTITUDE, Body, Environment, Frame, NonRolling, POSITION, RATES, ROLL_ANGLE, RigidBody, State,
    VELOCITY, to_body_state, to_non_rolling_state,
};
use flight::TimeGrid;
use nalgebra::Vector3;
use num_complex::Complex64;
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

/// Everything a run needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulation {
    /// Mass properties and geometry.
    pub vehicle: Body,
    /// Aerodynamics.
    pub aero: Aerodynamics,
    /// Gravity, units, dynamic pressure.
    pub environment: Environment,
    /// Initial conditions.
    pub initial: Launch,
    /// Integrator settings.
    pub integrator: IntegratorConfig,
}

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
}

/// A finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// One sample per grid point.
    pub samples: Vec<Sample>,
    /// The final state.
    pub final_state: State,
    /// Step statistics.
    pub stats: StepStats,
}

impl Simulation {
    /// Checks every part and every rule between them (forces need a mass,
    /// the launch altitude must be inside the atmosphere, the derived
    /// constants must be finite): what [`Self::run`] checks before it
    /// integrates.
    pub fn validate(&self) -> Result<()> {
        self.body().map(|_| ())
    }

    /// The validated rigid body.
    fn body(&self) -> Result<RigidBody> {
        self.integrator.validate()?;
        self.initial.validate()?;
        RigidBody::new(self.vehicle, self.aero.clone(), self.environment)
    }

    /// Validates everything ([`Self::validate`]), integrates over `grid`,
    /// and returns the samples.
    pub fn run(&self, grid: &TimeGrid) -> Result<Run> {
        let body = self.body()?;
        let y0 = self.initial.state();
        // The states, how to sample one, and how to make one a body state.
        type Sampler = fn(&RigidBody, f64, &State) -> Sample;
        let (trajectory, sample_of, to_body): (_, Sampler, fn(&State) -> State) =
            match self.integrator.frame {
                Frame::Body => (
                    integrate(&self.integrator, &body, &y0, grid)?,
                    sample,
                    |y| *y,
                ),
                Frame::NonRolling => {
                    let nr = NonRolling { body: &body };
                    let y0_n = to_non_rolling_state(&y0);
                    let t = integrate(&self.integrator, &nr, &y0_n, grid)?;
                    (t, sample_non_rolling, to_body_state)
                }
            };
        let samples = trajectory
            .states
            .iter()
            .enumerate()
            .map(|(k, y)| sample_of(&body, grid.time(k), y))
            .collect();
        Ok(Run {
            samples,
            // The trajectory has grid.len() >= 1 states.
            final_state: to_body(
                trajectory
                    .states
                    .last()
                    .expect("a trajectory has at least one state"),
            ),
            stats: trajectory.stats,
        })
    }
}

/// The output quantities of a (body-frame) state.
pub fn sample(body: &RigidBody, t_s: f64, y: &State) -> Sample {
    let v_b = RigidBody::air_velocity_body(y);
    let c_nr = to_non_rolling(v_b[1], v_b[2], y[ROLL_ANGLE]);
    let rates = [y[RATES], y[RATES + 1], y[RATES + 2]];
    sample_with(body, t_s, y, (v_b[0], c_nr), rates)
}

/// The output quantities of a non-rolling state (docs/model.md §10.1): its
/// quaternion gives the air velocity in the non-rolling frame directly, and
/// the body rates are its rates turned back by phi.
pub fn sample_non_rolling(body: &RigidBody, t_s: f64, y_n: &State) -> Sample {
    // The same formula on e_N gives the non-rolling frame's components.
    let v_n = RigidBody::air_velocity_body(y_n);
    let (sf, cf) = y_n[ROLL_ANGLE].sin_cos();
    let (q, r) = (y_n[RATES + 1], y_n[RATES + 2]);
    let rates = [y_n[RATES], cf * q + sf * r, cf * r - sf * q];
    sample_with(
        body,
        t_s,
        y_n,
        (v_n[0], Complex64::new(v_n[1], v_n[2])),
        rates,
    )
}

/// The output quantities from the axial air velocity u and the transverse
/// one in the non-rolling frame, v_nr + i w_nr.
fn sample_with(
    body: &RigidBody,
    t_s: f64,
    y: &State,
    (u, c_nr): (f64, Complex64),
    rates_rad_s: [f64; 3],
) -> Sample {
    let speed = (u * u + c_nr.norm_sqr()).sqrt();
    let transverse = c_nr.norm();
    let total_angle = transverse.atan2(u);
    let env = body.environment();
    let dynamic_pressure = env
        .dynamic_pressure(speed, env.altitude(y[POSITION + 2]))
        .map_or(f64::NAN, |(q, _)| q);
    Sample {
        t_s,
        alpha_rad: c_nr.im.atan2(u),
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
    }
}
