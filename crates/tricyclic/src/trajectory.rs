//! The flight the coefficients follow: a point-mass trajectory with drag,
//! gravity, the ISA 1976 atmosphere, roll damping and fin cant
//! (docs/model.md §18). The piecewise theory ([`crate::piecewise`]) takes
//! its coefficients from this flight at each segment's midpoint.
//!
//! ```text
//! V'     = -C_axial q'S/m - g sin(gamma)
//! gamma' = -g cos(gamma)/V
//! h'     = V sin(gamma)
//! p'     = (Cl_p p d/(2 V_c) + Cl_delta delta_f) q'S d / Ix
//! phi'   = p
//! ```
//!
//! with q' and V_c the dynamic pressure and speed of the coefficients: the
//! given constants, or rho(h) V^2/2 and V in the atmosphere. C_axial, Cl_p
//! and Cl_delta are the [`PointMass`]'s constants, or, when a Mach table or
//! deck gives any of them ([`Trajectory`] with the aerodynamics), each at the
//! Mach number of the state the rates are taken at (every Runge-Kutta
//! stage): V/a(h) in the atmosphere, the launch Mach number with constant q'
//! (`flight::air::DynamicPressure::mach`, as the coefficients of the motion
//! and the 6-DOF take it). Integrated by the classical fourth-order
//! Runge-Kutta method in steps the caller chooses (the piecewise theory
//! takes two per segment); without drag and without a roll moment the
//! flight is the gravity arc, taken in closed form instead (V cos(gamma)
//! constant, V sin(gamma) falling at g).

use crate::error::{Result, TricyclicError};
use flight::{Coefficient, InputError, Quantity};
use flight::{PerCoefficient, Units, angles};
use serde::{Deserialize, Serialize};

pub use flight::DynamicPressure;

/// What the point-mass flight needs of the vehicle and its surroundings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PointMass {
    /// Mass; `None` without forces (then drag is 0 and the mass unused).
    pub(crate) mass: Option<f64>,
    /// Reference area S.
    pub(crate) reference_area: f64,
    /// Reference length d.
    pub(crate) reference_length: f64,
    /// Roll moment of inertia Ix.
    pub(crate) ix: f64,
    /// The coefficients, of which the flight reads C_axial (the drag),
    /// Cl_p and Cl_delta (the spin): their launch values when a Mach table
    /// or deck gives them (a [`Trajectory`] then reads them along the
    /// flight).
    pub(crate) coefficients: PerCoefficient<f64>,
    /// Fin cant delta_f (rad).
    pub(crate) fin_cant_rad: f64,
    /// Gravity g (0 with gravity off).
    pub(crate) g: f64,
    /// The case's unit system (lengths, densities).
    pub(crate) units: Units,
    /// Where q' and the coefficients' speed come from.
    pub(crate) air: DynamicPressure,
}

/// Coefficients against the Mach number, as a [`Trajectory`] reads them
/// (`crate::conditions::Aerodynamics`: a Mach table's or a deck's, else
/// the scalars).
pub trait MachCoefficients: std::fmt::Debug {
    /// `coef` at Mach number `mach`.
    fn at(&self, coef: Coefficient, mach: f64) -> f64;
    /// Whether `coef` depends on the Mach number (a table gives it).
    fn tabulates(&self, coef: Coefficient) -> bool;
}

/// The point-mass flight and where its coefficients come from: the
/// [`PointMass`]'s constants, or (with `aero`) each of C_axial, Cl_p and
/// Cl_delta at the Mach number of the state ([`MachCoefficients::at`]).
#[derive(Debug, Clone, Copy)]
pub struct Trajectory<'a> {
    /// The vehicle and its surroundings.
    pub(crate) point_mass: &'a PointMass,
    /// The coefficients against the Mach number (a Mach table or a deck),
    /// or `None`: the point mass's constants.
    pub aero: Option<&'a dyn MachCoefficients>,
}

/// The flight at one time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlightState {
    /// t (s).
    pub(crate) t_s: f64,
    /// Speed V.
    pub speed: f64,
    /// Flight-path angle above the horizontal (rad).
    pub gamma_rad: f64,
    /// Altitude above the launch point's datum (the units' length; in
    /// atmosphere mode the launch altitude plus the climb).
    pub altitude: f64,
    /// Roll rate p (rad/s).
    pub p_rad_s: f64,
    /// Roll angle phi (rad), 0 at t = 0.
    pub(crate) phi_rad: f64,
}

impl PointMass {
    /// q' and the coefficients' speed V_c at `s`.
    pub fn air(&self, s: &FlightState) -> Result<(f64, f64)> {
        self.air.at(self.units, s.speed, s.altitude).map_err(|_| {
            // The altitude the flight reached, in the case's length unit:
            // the bounds in that unit too.
            let rule = match self.units {
                Units::FtSlugS => {
                    "taken at an altitude the flight reaches inside the ISA 1976 model (-3281 ft to 65617 ft; altitude in ft)"
                }
                Units::MKgS => {
                    "taken at an altitude the flight reaches inside the ISA 1976 model (-1000 m to 20000 m; altitude in m)"
                }
            };
            crate::error::invalid(Quantity::DynamicPressure, rule, s.altitude)
        })
    }

    /// The state at t = 0 for a launch at `speed`, `gamma_rad`, spin `p`.
    pub(crate) fn launch(&self, speed: f64, gamma_rad: f64, p_rad_s: f64) -> FlightState {
        FlightState {
            t_s: 0.0,
            speed,
            gamma_rad,
            altitude: self.air.datum(),
            p_rad_s,
            phi_rad: 0.0,
        }
    }

    /// The flight with the constant coefficients.
    pub fn constant(&self) -> Trajectory<'_> {
        Trajectory {
            point_mass: self,
            aero: None,
        }
    }

    /// The constant coefficients.
    fn shaping(&self) -> PerCoefficient<f64> {
        self.coefficients
    }

    /// d/dt of (V, gamma, h, p, phi) at `s`, with the coefficients `k`.
    fn rates(&self, s: &FlightState, k: PerCoefficient<f64>) -> Result<[f64; 5]> {
        let (q, v_c) = self.air(s)?;
        let (sa, d) = (self.reference_area, self.reference_length);
        let drag = match self.mass {
            Some(m) => k.c_axial * q * sa / m,
            None => 0.0,
        };
        let (sin_g, cos_g) = angles::sin_cos(s.gamma_rad);
        let roll =
            (k.cl_p * s.p_rad_s * d / (2.0 * v_c) + k.cl_delta * self.fin_cant_rad) * q * sa * d
                / self.ix;
        Ok([
            -drag - self.g * sin_g,
            -self.g * cos_g / s.speed,
            s.speed * sin_g,
            roll,
            s.p_rad_s,
        ])
    }

    /// True without drag and without a roll moment: the flight is then the
    /// gravity arc, whose horizontal speed V cos(gamma) is constant and
    /// whose climb rate V sin(gamma) falls at g, with p constant.
    fn is_ballistic(&self) -> bool {
        let k = &self.coefficients;
        (self.mass.is_none() || k.c_axial == 0.0)
            && k.cl_p == 0.0
            && k.cl_delta * self.fin_cant_rad == 0.0
    }

    /// The state `h` seconds after `s` with the constant coefficients
    /// ([`Trajectory::step`]).
    pub fn step(&self, s: &FlightState, h: f64) -> Result<FlightState> {
        self.constant().step(s, h)
    }

    /// One classical Runge-Kutta step of the equations in the module docs,
    /// with the coefficients `shaping` gives at each stage's state.
    fn runge_kutta_step(
        &self,
        s: &FlightState,
        h: f64,
        shaping: &dyn Fn(&FlightState) -> PerCoefficient<f64>,
    ) -> Result<FlightState> {
        let rates = |s: &FlightState| self.rates(s, shaping(s));
        let add = |s: &FlightState, k: &[f64; 5], f: f64| FlightState {
            t_s: s.t_s + f,
            speed: s.speed + f * k[0],
            gamma_rad: s.gamma_rad + f * k[1],
            altitude: s.altitude + f * k[2],
            p_rad_s: s.p_rad_s + f * k[3],
            phi_rad: s.phi_rad + f * k[4],
        };
        let k1 = rates(s)?;
        let k2 = rates(&add(s, &k1, 0.5 * h))?;
        let k3 = rates(&add(s, &k2, 0.5 * h))?;
        let k4 = rates(&add(s, &k3, h))?;
        let k: [f64; 5] =
            std::array::from_fn(|i| (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0);
        let next = FlightState {
            t_s: s.t_s + h,
            ..add(s, &k, h)
        };
        if !(next.p_rad_s.is_finite() && next.phi_rad.is_finite()) {
            // The roll moment drove the spin beyond floating point.
            return Err(TricyclicError::Input(InputError::Derived {
                derived: flight::check::Derived::new(
                    "the spin p along the flight, p' = (Cl_p p d/(2V) + Cl_delta delta_f) q'S d/Ix",
                    &[
                        Quantity::Spin,
                        Quantity::Coefficient(Coefficient::ClP),
                        Quantity::Coefficient(Coefficient::ClDelta),
                        Quantity::FinCant,
                        Quantity::DynamicPressure,
                        Quantity::Speed,
                        Quantity::ReferenceArea,
                        Quantity::ReferenceLength,
                        Quantity::Ix,
                    ],
                ),
                rule: "finite",
                value: next.p_rad_s,
            }));
        }
        check_speed(next)
    }

    /// The gravity arc from `s` for `h` seconds: with u = V cos(gamma) and
    /// w = V sin(gamma) at `s`, w(h) = w - g h, V = |(u, w(h))|,
    /// gamma = atan2(w(h), u), altitude + w h - g h^2/2, phi + p h. The
    /// dynamic pressure is checked at the end, as the Runge-Kutta stages
    /// check it along the step.
    fn ballistic_step(&self, s: &FlightState, h: f64) -> Result<FlightState> {
        self.ballistic_arc(s, self.velocity(s), h)
    }

    /// The velocity (u, w) = V (cos gamma, sin gamma) of `s`.
    fn velocity(&self, s: &FlightState) -> (f64, f64) {
        let (sin_g, cos_g) = angles::sin_cos(s.gamma_rad);
        (s.speed * cos_g, s.speed * sin_g)
    }

    /// [`Self::ballistic_step`] from `s`, whose velocity is (u, w).
    fn ballistic_arc(&self, s: &FlightState, (u, w): (f64, f64), h: f64) -> Result<FlightState> {
        let w1 = w - self.g * h;
        let next = FlightState {
            t_s: s.t_s + h,
            speed: (u * u + w1 * w1).sqrt(),
            gamma_rad: angles::atan2(w1, u),
            altitude: s.altitude + (w - 0.5 * self.g * h) * h,
            p_rad_s: s.p_rad_s,
            phi_rad: s.phi_rad + s.p_rad_s * h,
        };
        let finite = [next.speed, next.gamma_rad, next.altitude, next.phi_rad]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            // A step beyond the range of floating point (a time of 1e300 s):
            // the Runge-Kutta step reports it as it always has (on the arc
            // the coefficients do not shape the flight).
            return self.runge_kutta_step(s, h, &|_| self.shaping());
        }
        self.air(&next)?;
        check_speed(next)
    }
}

impl Trajectory<'_> {
    /// The coefficients that shape the flight at `s`: the constants, or each
    /// at the state's Mach number.
    fn shaping(&self, s: &FlightState) -> PerCoefficient<f64> {
        let pm = self.point_mass;
        match self.aero {
            None => pm.shaping(),
            Some(aero) => {
                // Outside the atmosphere model the rates fail on q' first.
                let mach = pm
                    .air
                    .mach(pm.units, s.speed, s.altitude)
                    .unwrap_or(f64::NAN);
                PerCoefficient {
                    c_axial: aero.at(Coefficient::CAxial, mach),
                    cl_p: aero.at(Coefficient::ClP, mach),
                    cl_delta: aero.at(Coefficient::ClDelta, mach),
                    ..pm.coefficients
                }
            }
        }
    }

    /// True on the gravity arc: the point mass's constants give neither drag
    /// nor a roll moment ([`PointMass::is_ballistic`]), and no table gives a
    /// coefficient that could.
    fn is_ballistic(&self) -> bool {
        let pm = self.point_mass;
        pm.is_ballistic()
            && self.aero.is_none_or(|a| {
                let drag = pm.mass.is_some() && a.tabulates(Coefficient::CAxial);
                let roll = a.tabulates(Coefficient::ClP)
                    || (pm.fin_cant_rad != 0.0 && a.tabulates(Coefficient::ClDelta));
                !(drag || roll)
            })
    }

    /// The state `h` seconds after `s`: in closed form on the gravity arc
    /// (the constants give neither drag nor a roll moment, and no table
    /// gives a coefficient that could), else by one classical Runge-Kutta
    /// step, the coefficients at each stage's state.
    pub fn step(&self, s: &FlightState, h: f64) -> Result<FlightState> {
        let pm = self.point_mass;
        if self.is_ballistic() {
            pm.ballistic_step(s, h)
        } else {
            pm.runge_kutta_step(s, h, &|s| self.shaping(s))
        }
    }

    /// The states h/2 and h after `s`: on the gravity arc both in closed
    /// form from `s` (its velocity taken once), else two steps of h/2
    /// ([`Self::step`]), the second from the first.
    pub fn halves(&self, s: &FlightState, h: f64) -> Result<(FlightState, FlightState)> {
        let pm = self.point_mass;
        if self.is_ballistic() {
            let velocity = pm.velocity(s);
            Ok((
                pm.ballistic_arc(s, velocity, 0.5 * h)?,
                pm.ballistic_arc(s, velocity, h)?,
            ))
        } else {
            let mid = self.step(s, 0.5 * h)?;
            let end = self.step(&mid, 0.5 * h)?;
            Ok((mid, end))
        }
    }
}

/// The state, if its speed is positive and finite.
fn check_speed(next: FlightState) -> Result<FlightState> {
    if !(next.speed.is_finite() && next.speed > 0.0) {
        // Derived: the launch speed less what the drag and gravity took.
        return Err(TricyclicError::Input(InputError::Derived {
            derived: flight::check::Derived::new(
                "the speed V along the flight, V' = -C_axial q'S/m - g sin(gamma)",
                &[
                    Quantity::Speed,
                    Quantity::Coefficient(Coefficient::CAxial),
                    Quantity::DynamicPressure,
                    Quantity::ReferenceArea,
                    Quantity::Mass,
                ],
            ),
            rule: "finite and > 0 (the drag stopped the body)",
            value: next.speed,
        }));
    }
    Ok(next)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ballistic(g: f64) -> PointMass {
        PointMass {
            mass: None,
            reference_area: 0.442,
            reference_length: 0.75,
            ix: 3.37,
            coefficients: PerCoefficient::default(),
            fin_cant_rad: 0.0,
            g,
            units: Units::FtSlugS,
            air: DynamicPressure::Constant {
                dynamic_pressure: 400.35,
                speed: 5000.0,
                launch_altitude: 0.0,
            },
        }
    }

    /// Without drag the point mass flies the gravity parabola: speed and
    /// height follow from energy, and the horizontal speed is constant.
    #[test]
    fn drag_free_flight_is_the_gravity_parabola() {
        let f = ballistic(32.174);
        let mut s = f.launch(5000.0, 10f64.to_radians(), 0.0);
        let vx0 = s.speed * s.gamma_rad.cos();
        for _ in 0..300 {
            s = f.step(&s, 0.01).unwrap();
        }
        let vx = s.speed * s.gamma_rad.cos();
        assert!((vx / vx0 - 1.0).abs() < 1e-12, "{vx} vs {vx0}");
        let energy = 0.5 * s.speed * s.speed + 32.174 * s.altitude;
        assert!((energy / (0.5 * 5000.0 * 5000.0) - 1.0).abs() < 1e-12);
        assert!((s.t_s - 3.0).abs() < 1e-12);
    }

    /// The closed form of the gravity arc and a Runge-Kutta integration of
    /// the same equations agree to rounding along 3 s of flight, climbing
    /// and diving.
    #[test]
    fn gravity_arc_closed_form_matches_runge_kutta() {
        let f = ballistic(32.174);
        assert!(f.is_ballistic());
        for gamma_deg in [-30.0, 1.0, 45.0] {
            let launch = f.launch(5000.0, f64::to_radians(gamma_deg), 37.7);
            let (mut a, mut b) = (launch, launch);
            for _ in 0..480 {
                a = f.ballistic_step(&a, 0.00625).unwrap();
                b = f.runge_kutta_step(&b, 0.00625, &|_| f.shaping()).unwrap();
            }
            assert!((a.speed / b.speed - 1.0).abs() < 1e-13);
            assert!((a.gamma_rad - b.gamma_rad).abs() < 1e-13);
            assert!((a.altitude - b.altitude).abs() < 1e-9 * a.altitude.abs().max(1.0));
            assert!((a.phi_rad - b.phi_rad).abs() < 1e-12 * a.phi_rad);
            assert_eq!(a.p_rad_s, 37.7);
        }
    }

    /// Roll damping alone: p decays as e^{Cl_p q'S d^2 t/(2 V Ix)}.
    #[test]
    fn roll_damping_decays_the_spin_exponentially() {
        let mut f = ballistic(0.0);
        f.coefficients.cl_p = -5.0;
        let mut s = f.launch(5000.0, 0.0, 37.7);
        for _ in 0..100 {
            s = f.step(&s, 0.01).unwrap();
        }
        let rate: f64 = -5.0 * 400.35 * 0.442 * 0.75 * 0.75 / (2.0 * 5000.0 * 3.37);
        assert!((s.p_rad_s / (37.7 * rate.exp()) - 1.0).abs() < 1e-10);
    }
}
