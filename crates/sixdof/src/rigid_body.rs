//! The equations of motion of a rigid body over a flat, non-rotating earth
//! (docs/model.md §9, §10; the report's (37)-(39)).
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
//! Equations:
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
//! k = [`NORM_GAIN`], without changing the attitude that e represents (R is
//! built from e/|e|); the exact solution has |e| = 1 and is unchanged by it.

use crate::aero::{Aerodynamics, Pressure, Reference};
use crate::error::{Quantity, Result, SixdofError, finite, positive};
use crate::frames::{quaternion_rate, rotation_matrix};
use crate::inertia::InertiaTensor;
use crate::integrator::{Dynamics, Failure};
use flight::Units;
use flight::atmosphere::{self, AtmosphereError};
use flight::mach::Coefficient;
use nalgebra::{Matrix3, SVector, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// k in the quaternion-norm correction k (1 - |e|^2) e (1/s): fast enough
/// to hold |e| to the local truncation error, slow against any step the
/// error control takes (2k h << 1).
pub const NORM_GAIN: f64 = 10.0;

/// The 6-DOF state vector (see the module docs for the layout).
pub type State = SVector<f64, 14>;

/// Index of the first position component.
pub const POSITION: usize = 0;
/// Index of the first velocity component.
pub const VELOCITY: usize = 3;
/// Index of the quaternion's scalar component.
pub const ATTITUDE: usize = 6;
/// Index of the roll rate p.
pub const RATES: usize = 10;
/// Index of the non-rolling roll angle phi.
pub const ROLL_ANGLE: usize = 13;

/// Mass properties and reference geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Mass (> 0). Enters only through aerodynamic forces, and is needed
    /// only when there are any ([`Aerodynamics::has_forces`]).
    pub mass: Option<f64>,
    /// Inertia tensor in body axes.
    pub inertia: InertiaTensor,
    /// Reference area S and length d.
    pub reference: Reference,
}

impl Body {
    /// Checks the mass (when given), the inertia tensor and the reference
    /// geometry.
    pub fn validate(&self) -> Result<()> {
        if let Some(mass) = self.mass {
            positive(Quantity::Mass, mass)?;
        }
        self.inertia.validate()?;
        positive(Quantity::ReferenceArea, self.reference.area)?;
        positive(Quantity::ReferenceLength, self.reference.length)?;
        Ok(())
    }
}

pub use flight::DynamicPressure;

/// Gravity, units and the dynamic-pressure model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    /// Unit system (sets g and the atmosphere's units).
    pub units: Units,
    /// Gravity on or off.
    pub gravity: bool,
    /// Dynamic pressure model.
    pub dynamic_pressure: DynamicPressure,
}

impl Environment {
    /// Checks the constants of the dynamic-pressure model.
    pub fn validate(&self) -> Result<()> {
        match self.dynamic_pressure {
            DynamicPressure::Constant {
                dynamic_pressure,
                speed,
                ..
            } => {
                positive(Quantity::DynamicPressure, dynamic_pressure)?;
                positive(Quantity::Speed, speed)?;
            }
            DynamicPressure::Atmosphere { launch_altitude } => {
                finite(Quantity::LaunchAltitude, launch_altitude)?;
                let metres = launch_altitude * self.units.metres_per_length();
                if let Err(AtmosphereError::OutOfRange { altitude_m }) =
                    atmosphere::check_altitude_si(metres)
                {
                    return Err(SixdofError::LaunchAltitude {
                        launch_altitude,
                        altitude_m,
                    });
                }
            }
        }
        Ok(())
    }

    /// (q', V) for air velocity of magnitude `speed` at altitude `altitude`.
    #[inline]
    pub fn dynamic_pressure(
        &self,
        speed: f64,
        altitude: f64,
    ) -> std::result::Result<(f64, f64), Failure> {
        Ok(self.dynamic_pressure.at(self.units, speed, altitude)?)
    }

    /// The Mach number the coefficients are read at for air speed `speed`
    /// at altitude `altitude` (the rule is `flight::air`'s): V / a(h) in
    /// atmosphere mode, the constant V / a(launch altitude) with constant
    /// dynamic pressure.
    #[inline]
    pub fn mach(&self, speed: f64, altitude: f64) -> std::result::Result<f64, Failure> {
        Ok(self.dynamic_pressure.mach(self.units, speed, altitude)?)
    }

    /// Altitude above the model's datum for inertial Z (down).
    #[inline]
    pub fn altitude(&self, z: f64) -> f64 {
        self.dynamic_pressure.datum() - z
    }
}

/// A rigid body in its environment: the [`Dynamics`] the integrator solves.
#[derive(Debug, Clone)]
pub struct RigidBody {
    vehicle: Body,
    aero: Aerodynamics,
    environment: Environment,
    j: Matrix3<f64>,
    j_inv: Matrix3<f64>,
    gravity: Vector3<f64>,
    inverse_mass: f64,
    /// The fixed Mach number of a constant-q' run with a Mach table.
    constant_mach: Option<f64>,
    /// The loads' pressure products of a constant-q' run (taken once).
    constant_pressure: Option<Pressure>,
}

impl RigidBody {
    /// Validates the parts and precomputes J, J^-1 and g. Refuses forces
    /// without a mass ([`SixdofError::ForcesNeedMass`]) and inputs whose
    /// derived constants are not finite (see [`check_derived`]).
    pub fn new(vehicle: Body, aero: Aerodynamics, environment: Environment) -> Result<Self> {
        vehicle.validate()?;
        validate_aero(&aero)?;
        environment.validate()?;
        let j = vehicle.inertia.matrix();
        let j_inv = vehicle.inertia.inverse()?;
        let inverse_mass = match (aero.has_forces(), vehicle.mass) {
            (false, _) => 0.0,
            (true, Some(mass)) => 1.0 / mass,
            (true, None) => {
                return Err(SixdofError::ForcesNeedMass {
                    cn_alpha: aero.cn_alpha,
                    c_axial: aero.c_axial,
                });
            }
        };
        if !inverse_mass.is_finite() {
            return Err(crate::error::invalid(
                Quantity::Mass,
                "large enough that 1/mass is finite",
                vehicle.mass.unwrap_or(0.0),
            ));
        }
        check_derived(&vehicle, &aero, &environment, &j_inv, inverse_mass)?;
        let constant_mach = match environment.dynamic_pressure {
            DynamicPressure::Constant {
                launch_altitude, ..
            } if aero.mach_table.is_some() => {
                finite(Quantity::LaunchAltitude, launch_altitude)?;
                let mach = environment
                    .dynamic_pressure
                    .mach(environment.units, 0.0, launch_altitude)
                    .map_err(|AtmosphereError::OutOfRange { altitude_m }| {
                        SixdofError::LaunchAltitude {
                            launch_altitude,
                            altitude_m,
                        }
                    })?;
                Some(mach)
            }
            _ => None,
        };
        let g = if environment.gravity {
            environment.units.gravity()
        } else {
            0.0
        };
        Ok(Self {
            j,
            j_inv,
            gravity: Vector3::new(0.0, 0.0, g),
            inverse_mass,
            constant_mach,
            constant_pressure: match environment.dynamic_pressure {
                DynamicPressure::Constant {
                    dynamic_pressure,
                    speed,
                    ..
                } => Some(Pressure::new(dynamic_pressure, speed, &vehicle.reference)),
                DynamicPressure::Atmosphere { .. } => None,
            },
            vehicle,
            aero,
            environment,
        })
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Body {
        &self.vehicle
    }

    /// The aerodynamics.
    pub fn aero(&self) -> &Aerodynamics {
        &self.aero
    }

    /// The environment.
    pub fn environment(&self) -> &Environment {
        &self.environment
    }

    /// The Mach number the coefficients are read at (NaN without a Mach
    /// table, where none is needed; see [`Environment::mach`]).
    #[inline]
    pub fn mach(&self, speed: f64, altitude: f64) -> std::result::Result<f64, Failure> {
        match (&self.aero.mach_table, self.constant_mach) {
            (None, _) => Ok(f64::NAN),
            (Some(_), Some(m)) => Ok(m),
            (Some(_), None) => self.environment.mach(speed, altitude),
        }
    }

    /// Air velocity in body axes (no wind: the inertial velocity).
    #[inline]
    pub fn air_velocity_body(y: &State) -> Vector3<f64> {
        rotation_matrix(&attitude(y)).tr_mul(&velocity(y))
    }
}

fn validate_aero(a: &Aerodynamics) -> Result<()> {
    for (name, v) in [
        (Quantity::CmAlpha, a.cm_alpha),
        (Quantity::CmAlpha3, a.cm_alpha3),
        (Quantity::CmQPlusAlphadot, a.cm_q_plus_alphadot),
        (Quantity::CmPbeta, a.cm_pbeta),
        (Quantity::CmDelta, a.cm_delta),
        (Quantity::Delta, a.delta_rad),
        (Quantity::PhiDelta, a.phi_delta_rad),
        (Quantity::ClP, a.cl_p),
        (Quantity::ClDelta, a.cl_delta),
        (Quantity::FinCant, a.fin_cant_rad),
        (Quantity::CnAlpha, a.cn_alpha),
        (Quantity::CAxial, a.c_axial),
    ] {
        finite(name, v)?;
    }
    // A tabled coefficient takes the table's value: its scalar must be 0.
    for coef in Coefficient::ALL {
        let v = a.scalar(coef);
        if a.has_column(coef) && v != 0.0 {
            return Err(crate::error::invalid(
                quantity(coef),
                "0 when the Mach table has its column",
                v,
            ));
        }
    }
    // A body-fixed asymmetry or a fin cant of 90 deg or more is not a small
    // deflection of a body that flies nose first.
    for (name, angle) in [
        (Quantity::Delta, a.delta_rad),
        (Quantity::FinCant, a.fin_cant_rad),
    ] {
        if angle.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(crate::error::invalid(
                name,
                "finite and within +-90 deg",
                angle,
            ));
        }
    }
    Ok(())
}

/// The 6-DOF quantity of a tabled coefficient.
pub fn quantity(coef: Coefficient) -> Quantity {
    match coef {
        Coefficient::CmAlpha => Quantity::CmAlpha,
        Coefficient::CmQPlusAlphadot => Quantity::CmQPlusAlphadot,
        Coefficient::CmPbeta => Quantity::CmPbeta,
        Coefficient::CmDelta => Quantity::CmDelta,
        Coefficient::CnAlpha => Quantity::CnAlpha,
        Coefficient::CAxial => Quantity::CAxial,
        Coefficient::ClP => Quantity::ClP,
        Coefficient::ClDelta => Quantity::ClDelta,
    }
}

pub use flight::check::DERIVED_MAX;

/// Checks the constant factors of the loads, so that a body whose
/// equations of motion overflow is refused before it runs.
///
/// Each coefficient times its dimensional factor (q'S d, q'S d^2/(2V) or
/// q'S; with constant dynamic pressure its q' and V, in atmosphere mode
/// per unit q' and V, which then vary with the state), and for the moments
/// times the largest element of J^-1 and for the forces times 1/mass, must
/// be at most [`DERIVED_MAX`] in size. A tabled coefficient is checked at
/// its column's largest size. The error names the coefficient (or the
/// geometry, when the factor itself is too large).
pub fn check_derived(
    vehicle: &Body,
    aero: &Aerodynamics,
    environment: &Environment,
    j_inv: &Matrix3<f64>,
    inverse_mass: f64,
) -> Result<()> {
    let (qbar, v_ref) = match environment.dynamic_pressure {
        DynamicPressure::Constant {
            dynamic_pressure,
            speed,
            ..
        } => (dynamic_pressure, speed),
        DynamicPressure::Atmosphere { .. } => (1.0, 1.0),
    };
    // Each coefficient at its largest size: the scalar, or the column's.
    let largest = |coef| {
        aero.mach_table
            .as_ref()
            .and_then(|t| t.max_abs(coef))
            .unwrap_or_else(|| aero.scalar(coef))
    };
    // An alpha table's largest slope Cm/alpha_t stands for Cm_alpha.
    let table_slope = aero.alpha_table.as_ref().map_or(0.0, |t| {
        t.alpha_deg()
            .iter()
            .map(|a| t.cm_over_alpha(a.to_radians()).abs())
            .fold(t.slope_at_zero().abs(), f64::max)
    });
    let aero = &Aerodynamics {
        cm_alpha: largest(Coefficient::CmAlpha).abs().max(table_slope),
        cm_q_plus_alphadot: largest(Coefficient::CmQPlusAlphadot),
        cm_pbeta: largest(Coefficient::CmPbeta),
        cm_delta: largest(Coefficient::CmDelta),
        cn_alpha: largest(Coefficient::CnAlpha),
        c_axial: largest(Coefficient::CAxial),
        cl_p: largest(Coefficient::ClP),
        cl_delta: largest(Coefficient::ClDelta),
        mach_table: None,
        alpha_table: None,
        ..aero.clone()
    };
    let (s, d) = (vehicle.reference.area, vehicle.reference.length);
    let too_large = |quantity, rule, value| Err(crate::error::invalid(quantity, rule, value));
    let within = flight::check::within_derived_max;
    let qs = qbar * s;
    if !within(qs) {
        return if qbar >= s {
            too_large(
                Quantity::DynamicPressure,
                "small enough that q'S is at most 1e150",
                qbar,
            )
        } else {
            too_large(
                Quantity::ReferenceArea,
                "small enough that q'S is at most 1e150",
                s,
            )
        };
    }
    let qsd = qs * d;
    let d_over_2v = 0.5 * d / v_ref;
    if !within(d_over_2v) {
        return too_large(
            Quantity::Speed,
            "large enough that d/(2V) is at most 1e150",
            v_ref,
        );
    }
    let rate = qsd * d_over_2v;
    if !(within(qsd) && within(rate)) {
        return too_large(
            Quantity::ReferenceLength,
            "small enough that q'S d and q'S d^2/(2V) are at most 1e150",
            d,
        );
    }
    let j_max = j_inv.amax();
    let moments = [
        (Quantity::CmAlpha, aero.cm_alpha, aero.cm_alpha * qsd),
        (Quantity::CmAlpha3, aero.cm_alpha3, aero.cm_alpha3 * qsd),
        (
            Quantity::CmQPlusAlphadot,
            aero.cm_q_plus_alphadot,
            aero.cm_q_plus_alphadot * rate,
        ),
        (Quantity::CmPbeta, aero.cm_pbeta, aero.cm_pbeta * rate),
        (
            Quantity::CmDelta,
            aero.cm_delta,
            aero.cm_delta * aero.delta_rad * qsd,
        ),
        (Quantity::ClP, aero.cl_p, aero.cl_p * d_over_2v * qsd),
        (
            Quantity::ClDelta,
            aero.cl_delta,
            aero.cl_delta * aero.fin_cant_rad * qsd,
        ),
    ];
    for (quantity, value, moment) in moments {
        if !within(moment * j_max) {
            return too_large(
                quantity,
                "small enough that its moment over the inertia is at most 1e150",
                value,
            );
        }
    }
    for (quantity, value) in [
        (Quantity::CnAlpha, aero.cn_alpha),
        (Quantity::CAxial, aero.c_axial),
    ] {
        if !within(value * qs * inverse_mass) {
            return too_large(
                quantity,
                "small enough that its force over the mass is at most 1e150",
                value,
            );
        }
    }
    Ok(())
}

#[inline]
fn velocity(y: &State) -> Vector3<f64> {
    y.fixed_rows::<3>(VELOCITY).into_owned()
}

#[inline]
fn attitude(y: &State) -> Vector4<f64> {
    y.fixed_rows::<4>(ATTITUDE).into_owned()
}

#[inline]
fn rates(y: &State) -> Vector3<f64> {
    y.fixed_rows::<3>(RATES).into_owned()
}

impl RigidBody {
    /// The body-axis part of the equations of motion, shared by both frames:
    /// for the air velocity `v_b` and the rates `w` in body axes at inertial
    /// Z = `z`, the aerodynamic force F (body axes) and w' from (39),
    /// J w' = M_aero - w x (J w).
    #[inline(always)]
    fn body_axes(
        &self,
        z: f64,
        v_b: &Vector3<f64>,
        w: &Vector3<f64>,
    ) -> std::result::Result<(Vector3<f64>, Vector3<f64>), Failure> {
        let speed = v_b.norm();
        if speed == 0.0 {
            return Err(Failure::ZeroSpeed);
        }
        let altitude = self.environment.altitude(z);
        let pressure = match self.constant_pressure {
            Some(p) => p,
            None => {
                let (qbar, v_ref) = self.environment.dynamic_pressure(speed, altitude)?;
                Pressure::new(qbar, v_ref, &self.vehicle.reference)
            }
        };
        let mach = self.mach(speed, altitude)?;
        let loads = self.aero.loads_at(v_b, w, &pressure, mach);
        let w_dot = self.j_inv * (loads.moment - w.cross(&(self.j * w)));
        Ok((loads.force, w_dot))
    }
}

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

/// The first non-finite component of a state, as the failure.
#[inline]
fn finite_state(y: &State) -> std::result::Result<(), Failure> {
    if y.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        // Only on failure: find which component.
        let component = y.iter().position(|v| !v.is_finite()).unwrap_or(0);
        Err(Failure::NonFinite { component })
    }
}

impl Dynamics<14> for RigidBody {
    fn derivative(&self, _t: f64, y: &State) -> std::result::Result<State, Failure> {
        finite_state(y)?;
        let v_i = velocity(y);
        let e_raw = attitude(y);
        let w = rates(y);
        let r = rotation_matrix(&e_raw);
        let v_b = r.tr_mul(&v_i);
        let (force, w_dot) = self.body_axes(y[POSITION + 2], &v_b, &w)?;
        let accel = r * force * self.inverse_mass + self.gravity;
        Ok(state_rate(&v_i, &accel, &e_raw, &w, &w_dot, w[0]))
    }

    fn check_state(&self, _t: f64, y: &State) -> std::result::Result<(), Failure> {
        finite_state(y)?;
        let v_b = Self::air_velocity_body(y);
        let speed = v_b.norm();
        if speed == 0.0 {
            return Err(Failure::ZeroSpeed);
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
                return Err(Failure::Tumbling {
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
pub fn to_body_state(y_n: &State) -> State {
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

/// The equations of motion with the attitude and the transverse rates in
/// the non-rolling frame N, which does not turn at the spin p: the body
/// equations evaluated at the body state, their rates turned into N,
/// w_N' = R_x(phi) w_b' + p x (x) w_N, and e_N' = 1/2 e_N (x) (0, 0, q_N, r_N).
#[derive(Debug, Clone, Copy)]
pub struct NonRolling<'a> {
    /// The body.
    pub body: &'a RigidBody,
}

impl Dynamics<14> for NonRolling<'_> {
    /// R_b = R_N R_x(phi): the body-axis air velocity and rates are those of
    /// N turned by -phi about x, the body-axis force and w' turn back by phi.
    fn derivative(&self, _t: f64, y: &State) -> std::result::Result<State, Failure> {
        finite_state(y)?;
        let body = self.body;
        let (sf, cf) = y[ROLL_ANGLE].sin_cos();
        // R_x(-phi) u and R_x(phi) u.
        let to_body =
            |u: Vector3<f64>| Vector3::new(u[0], cf * u[1] + sf * u[2], cf * u[2] - sf * u[1]);
        let to_frame =
            |u: Vector3<f64>| Vector3::new(u[0], cf * u[1] - sf * u[2], sf * u[1] + cf * u[2]);
        let v_i = velocity(y);
        let e = attitude(y);
        let w = rates(y);
        let r_n = rotation_matrix(&e);
        let v_b = to_body(r_n.tr_mul(&v_i));
        let (force, w_dot_b) = body.body_axes(y[POSITION + 2], &v_b, &to_body(w))?;
        let accel = r_n * to_frame(force) * body.inverse_mass + body.gravity;
        // w_N' = R_x(phi) w_b' + p x (x) w_N.
        let w_dot = to_frame(w_dot_b) + Vector3::new(0.0, -w[0] * w[2], w[0] * w[1]);
        // N turns at (0, q_N, r_N).
        let frame = Vector3::new(0.0, w[1], w[2]);
        Ok(state_rate(&v_i, &accel, &e, &frame, &w_dot, w[0]))
    }

    /// The body's checks read only the speed, the total angle (both the same
    /// in N, which differs from the body axes by a roll about x) and the
    /// altitude: the non-rolling state passes to them as it is.
    fn check_state(&self, t: f64, y: &State) -> std::result::Result<(), Failure> {
        self.body.check_state(t, y)
    }

    fn scales(&self, y0: &State) -> State {
        self.body.scales(y0)
    }
}
