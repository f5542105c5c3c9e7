//! The theory's conditions along a flight: what the linear theory needs of a
//! vehicle, its aerodynamics, the air and the launch, and the coefficients
//! of (76) and the path turn they give at any state of the point-mass
//! flight (docs/model.md §3, §11.1, §15, §17, §18).
//!
//! | input | the theory reads |
//! |---|---|
//! | [`Airframe`] | Ix, I = (Iyy + Izz)/2, S, d, the mass (for the forces' turn and the drag), and the products of inertia as their equivalent trim (below) |
//! | [`Aerodynamics`] | each coefficient as a scalar, a Mach-table column (`flight::mach::tabled_or`) or a deck's slope or value at alpha_t = 0 (`flight::Deck::linear`), the trim delta, phi_delta, the fin cant, and how the static slope varies with the total angle (the deck's columns against the angle for the quasi-linear theory, `crate::quasilinear::modes`) |
//! | [`DynamicPressure`] and [`Units`] | q', V and the Mach number of a flight state (`flight::air`) |
//! | [`Launch`] | the launch speed, flight-path angle and spin, and the initial yaw |
//!
//! [`Flight`] holds them; [`Conditions::new`] validates a flight and solves
//! what its launch gives once:
//! the coefficients of (76) at the launch condition ([`Conditions::coefficients`]),
//! the path turn G, L at launch ([`Conditions::path_turn`]) and the point-mass
//! flight the coefficients follow ([`Conditions::point_mass`], and with its
//! tabled C_axial, Cl_p, Cl_delta at each state's Mach number,
//! [`Conditions::trajectory`]).
//! [`Conditions::along`] gives them at any state of that flight, for the
//! piecewise theory ([`crate::budget`]).
//!
//! # Equivalent trim of tilted principal axes (docs/model.md §15)
//!
//! Take Iyy = Izz = I, Ixx = Ix, and small products Ixy = sum(m x y),
//! Ixz = sum(m x z) (a principal axis tilted from the body x axis by about
//! Ixz/(I - Ix) in the x-z plane and Ixy/(I - Ix) in the x-y plane). With
//! w = (p, q, r), p large and q, r small, the transverse rows of the Euler
//! equations J w' + w x (J w) = M are, to first order in q, r and the
//! products,
//!
//! ```text
//! y:  I q' - (I - Ix) p r + Ixz p^2 = M_y      (J w)_z = -Ixz p + I r, (J w)_x = Ix p - Ixz r - Ixy q
//! z:  I r' + (I - Ix) p q - Ixy p^2 = M_z      (J w)_y = -Ixy p + I q
//! ```
//!
//! (the dropped terms are Ixz r^2, Ixy q^2, Ixz q r, Ixy q r and -Ixy p',
//! -Ixz p'; p' is itself of the order of the products times q, r). These are
//! the axisymmetric equations (44), (45) with an extra moment fixed in the
//! body,
//!
//! ```text
//! M_y + i M_z  (extra)  =  p^2 (-Ixz + i Ixy),
//! ```
//!
//! which is exactly the form of the aerodynamic trim M_delta delta
//! e^{i phi_delta}. So a body with products of inertia behaves, in the
//! linear theory, like a symmetric body with M_delta delta =
//! p^2 sqrt(Ixy^2 + Ixz^2) and phi_delta = atan2(Ixy, -Ixz):
//! [`Airframe::equivalent_trim_moment`], added to the aerodynamic trim by
//! `Coefficients::with_body_fixed_moment`.

use crate::amplitude::{AmplitudeRun, StepControl};
use crate::coefficients::{Coefficients, FlightCondition, SymmetricBody, Trim};
use crate::error::{Result, TricyclicError};
use crate::extended::PathTurn;
use crate::initial::InitialYaw;
use crate::memo::RunMemo;
use crate::method::Method;
use crate::piecewise::PiecewiseRun;
use crate::quasilinear::StaticMoment;
use crate::quasilinear::modes::Linear;
use crate::trajectory::{FlightState, MachCoefficients, PointMass, Trajectory};
use flight::{
    Coefficient, DynamicPressure, InputError, PerCoefficient, TabledCoefficients, TimeGrid, Units,
};
use num_complex::Complex64;
use std::cell::Cell;

/// The vehicle's mass properties and reference geometry, as the theory
/// reads them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Airframe {
    /// Ix, the roll moment of inertia.
    pub ix: f64,
    pub iyy: f64,
    pub izz: f64,
    /// Ixy = sum(m x y) (module docs).
    pub ixy: f64,
    /// Ixz = sum(m x z).
    pub ixz: f64,
    /// S, the reference area.
    pub reference_area: f64,
    /// d, the reference length.
    pub reference_length: f64,
    /// The mass; `None` without aerodynamic forces (then the path turns by
    /// gravity alone and the flight has no drag).
    pub mass: Option<f64>,
}

impl Airframe {
    /// The theory's transverse moment of inertia I: the mean of Iyy and Izz
    /// (exactly Iyy for a symmetric body).
    pub fn transverse(&self) -> f64 {
        if self.iyy == self.izz {
            self.iyy
        } else {
            0.5 * self.iyy + 0.5 * self.izz
        }
    }

    /// The symmetric body of (76): Ix, I, S and d.
    pub fn symmetric_body(&self) -> SymmetricBody {
        SymmetricBody {
            ix: self.ix,
            i: self.transverse(),
            reference_area: self.reference_area,
            reference_length: self.reference_length,
        }
    }

    /// The body-fixed transverse moment M_y + i M_z that the products Ixy,
    /// Ixz exert on a body spinning at `p_rad_s`: p^2 (-Ixz + i Ixy) (module
    /// docs). Compare with M_delta delta e^{i phi_delta}.
    pub fn equivalent_trim_moment(&self, p_rad_s: f64) -> Complex64 {
        p_rad_s * p_rad_s * Complex64::new(-self.ixz, self.ixy)
    }
}

/// The aerodynamics as the theory reads them: the tabled coefficients, the
/// trim, the fin cant and how the static slope varies with the total angle.
#[derive(Debug, Clone, PartialEq)]
pub struct Aerodynamics {
    /// The tabled coefficients: each a scalar, a Mach-table column (at the
    /// flight's Mach number) or a deck column, which replaces its scalar and
    /// Mach-table column (the caller must leave them out), the linear
    /// theories taking its slope or value at alpha_t = 0
    /// ([`flight::TabledCoefficients::linear`]). With an alpha table, Cm_alpha is
    /// its slope at 0.
    pub tabled: TabledCoefficients,
    /// The body-fixed asymmetry delta and its orientation phi_delta.
    pub trim: Trim,
    /// The fin cant delta_f (rad).
    pub fin_cant_rad: f64,
    /// How the static slope varies with the total angle (the quasi-linear
    /// theory's, docs/model.md §21).
    pub static_moment: StaticMoment,
}

impl MachCoefficients for Aerodynamics {
    fn at(&self, coef: Coefficient, mach: f64) -> f64 {
        self.tabled.linear(coef, mach)
    }

    fn tabulates(&self, coef: Coefficient) -> bool {
        self.tabled.tabulates(coef)
    }
}

/// The launch: speed, flight-path angle, spin and the initial yaw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Launch {
    /// V0.
    pub speed: f64,
    /// The flight-path angle above the horizontal (rad).
    pub flight_path_rad: f64,
    /// p0 (rad/s).
    pub spin_rad_s: f64,
    /// xi0 and xi0'.
    pub yaw: InitialYaw,
}

/// One flight as the theory reads it: the vehicle, the air it flies
/// through and its launch (the inputs of [`Conditions::new`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Flight {
    /// Mass properties and reference geometry.
    pub airframe: Airframe,
    /// The aerodynamic coefficients and the trim.
    pub aero: Aerodynamics,
    /// The unit system (g, the atmosphere's units).
    pub units: Units,
    /// Where q', V and the Mach number come from.
    pub air: DynamicPressure,
    /// Whether gravity turns the path.
    pub gravity: bool,
    /// The launch and the initial yaw.
    pub launch: Launch,
}

impl Flight {
    /// The Mach number the coefficients take at launch (NaN when the launch
    /// altitude is outside the atmosphere model).
    pub fn launch_mach(&self) -> f64 {
        self.air
            .mach(self.units, self.launch.speed, self.air.datum())
            .unwrap_or(f64::NAN)
    }

    /// q' at launch (NaN when the launch altitude is outside the atmosphere
    /// model).
    pub fn launch_dynamic_pressure(&self) -> f64 {
        self.air
            .at(self.units, self.launch.speed, self.air.datum())
            .map_or(f64::NAN, |(q, _)| q)
    }

    /// A coefficient at the launch Mach number, as the theory takes it.
    pub fn coefficient(&self, coef: Coefficient) -> f64 {
        self.aero.tabled.linear(coef, self.launch_mach())
    }

    /// g, or 0 with gravity off.
    fn g(&self) -> f64 {
        if self.gravity {
            self.units.gravity()
        } else {
            0.0
        }
    }

    /// The path turn at launch (docs/model.md §17): G = g cos(gamma)/V with
    /// gravity on, and L = (Cn_alpha - C_axial) q'S/(m V) with a mass,
    /// tabled coefficients at the launch Mach number.
    pub fn path_turn(&self) -> PathTurn {
        let l = &self.launch;
        let gravity = if self.gravity {
            PathTurn::gravity(self.g(), l.flight_path_rad, l.speed)
        } else {
            PathTurn::default()
        };
        let mach = self.launch_mach();
        PathTurn {
            lift_per_s: lift(
                &self.airframe,
                &|k| self.aero.tabled.linear(k, mach),
                self.launch_dynamic_pressure(),
                l.speed,
            ),
            ..gravity
        }
    }
}

/// A validated flight and what its launch gives (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Conditions {
    flight: Flight,
    launch_mach: f64,
    coefficients: Coefficients,
    path_turn: PathTurn,
    point_mass: PointMass,
    /// The last run of the piecewise theory ([`crate::budget::piecewise`]),
    /// by grid, segments per output interval and method.
    piecewise: RunMemo<(TimeGrid, usize, Method), PiecewiseRun>,
    /// The last run of the amplitude equations ([`crate::budget::amplitude`]),
    /// by grid, segments per output interval and step control.
    amplitude: RunMemo<(TimeGrid, usize, StepControl), AmplitudeRun>,
}

impl Conditions {
    /// Validates `flight` and solves what its launch gives: the coefficients
    /// of (76) at the launch condition (an error names the quantity that
    /// breaks a rule, as [`Coefficients::from_aero`] does), then the initial
    /// yaw's rules.
    pub fn new(flight: Flight) -> Result<Self> {
        let launch_mach = flight.launch_mach();
        let at_launch = |coef| flight.aero.tabled.linear(coef, launch_mach);
        let (airframe, aero) = (&flight.airframe, &flight.aero);
        let point_mass = PointMass {
            mass: airframe.mass,
            reference_area: airframe.reference_area,
            reference_length: airframe.reference_length,
            ix: airframe.ix,
            // The launch values; a tabled one is read along the flight
            // ([`Conditions::trajectory`]).
            coefficients: PerCoefficient::from_fn(at_launch),
            fin_cant_rad: aero.fin_cant_rad,
            g: flight.g(),
            units: flight.units,
            air: flight.air,
        };
        let coefficients = coefficients_at(
            airframe,
            aero,
            &at_launch,
            FlightCondition {
                dynamic_pressure: flight.launch_dynamic_pressure(),
                speed: flight.launch.speed,
                spin_rad_s: flight.launch.spin_rad_s,
            },
        )?;
        flight.launch.yaw.validate()?;
        Ok(Self {
            path_turn: flight.path_turn(),
            flight,
            launch_mach,
            coefficients,
            point_mass,
            piecewise: RunMemo::default(),
            amplitude: RunMemo::default(),
        })
    }

    /// The last run of the piecewise theory.
    pub(crate) fn piecewise_memo(&self) -> &RunMemo<(TimeGrid, usize, Method), PiecewiseRun> {
        &self.piecewise
    }

    /// The last run of the amplitude equations.
    pub(crate) fn amplitude_memo(&self) -> &RunMemo<(TimeGrid, usize, StepControl), AmplitudeRun> {
        &self.amplitude
    }

    pub fn flight(&self) -> &Flight {
        &self.flight
    }

    pub fn airframe(&self) -> &Airframe {
        &self.flight.airframe
    }

    /// The aerodynamics.
    pub fn aero(&self) -> &Aerodynamics {
        &self.flight.aero
    }

    /// Where q', V and the Mach number come from.
    pub fn air(&self) -> &DynamicPressure {
        &self.flight.air
    }

    /// Whether gravity turns the path.
    pub fn gravity(&self) -> bool {
        self.flight.gravity
    }

    /// The initial yaw xi0, xi0'.
    pub fn initial_yaw(&self) -> &InitialYaw {
        &self.flight.launch.yaw
    }

    /// The spin at launch (rad/s).
    pub fn spin_rad_s(&self) -> f64 {
        self.flight.launch.spin_rad_s
    }

    /// A coefficient at the launch Mach number, as the theory takes it.
    pub fn coefficient(&self, coef: Coefficient) -> f64 {
        self.flight.aero.tabled.linear(coef, self.launch_mach)
    }

    /// The coefficients of (76) at the launch condition: the aerodynamic
    /// ones at the launch Mach number, q' and V at launch, and the products
    /// of inertia as their equivalent trim (module docs).
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
    }

    /// The path turn at launch ([`Flight::path_turn`]).
    pub fn path_turn(&self) -> PathTurn {
        self.path_turn
    }

    /// The point-mass flight the coefficients follow (docs/model.md §18),
    /// with C_axial, Cl_p and Cl_delta at launch.
    pub fn point_mass(&self) -> &PointMass {
        &self.point_mass
    }

    /// The point-mass flight with its coefficients: those a Mach table or
    /// deck gives at the Mach number of each state, as the 6-DOF flies them
    /// (docs/model.md §18), the others the constants.
    pub fn trajectory(&self) -> Trajectory<'_> {
        let aero = &self.flight.aero;
        let tabled = [Coefficient::CAxial, Coefficient::ClP, Coefficient::ClDelta]
            .into_iter()
            .any(|k| aero.tabled.tabulates(k));
        Trajectory {
            point_mass: &self.point_mass,
            aero: tabled.then_some(aero as &dyn MachCoefficients),
        }
    }

    /// The point-mass flight's state at t = 0.
    pub fn launch_state(&self) -> FlightState {
        let l = &self.flight.launch;
        self.point_mass
            .launch(l.speed, l.flight_path_rad, l.spin_rad_s)
    }

    /// How the static slope varies with the total angle.
    pub(crate) fn static_moment(&self) -> &StaticMoment {
        &self.flight.aero.static_moment
    }

    /// The conditions at the states of the flight, for one run of the
    /// piecewise theory.
    pub fn along(&self) -> Along<'_> {
        Along {
            conditions: self,
            last: Cell::new(None),
        }
    }

    /// The Mach number the coefficients take at flight state `s`: V/a(h) in
    /// the atmosphere, the launch Mach number with constant q', as the 6-DOF
    /// takes them (NaN without a Mach table or deck, where none is read, and outside
    /// the atmosphere model).
    fn mach(&self, s: &FlightState) -> f64 {
        let f = &self.flight;
        if !f.aero.tabled.needs_mach() {
            return f64::NAN;
        }
        f.air.mach(f.units, s.speed, s.altitude).unwrap_or(f64::NAN)
    }
}

/// L = (Cn_alpha - C_axial) q'S/(m V) with a mass, 0 without.
fn lift(airframe: &Airframe, coef: &dyn Fn(Coefficient) -> f64, q: f64, speed: f64) -> f64 {
    match airframe.mass {
        Some(m) => {
            (coef(Coefficient::CnAlpha) - coef(Coefficient::CAxial)) * q * airframe.reference_area
                / (m * speed)
        }
        None => 0.0,
    }
}

/// The coefficients of (76) for the aerodynamic coefficients `coef` at the
/// flight condition `flight`, with the products of inertia's equivalent
/// trim at its spin added to the aerodynamic one.
fn coefficients_at(
    airframe: &Airframe,
    aero: &Aerodynamics,
    coef: &dyn Fn(Coefficient) -> f64,
    flight: FlightCondition,
) -> Result<Coefficients> {
    let c = Coefficients::from_aero(
        &airframe.symmetric_body(),
        &PerCoefficient::from_fn(coef),
        &flight,
        &aero.trim,
    )?;
    let tilt = airframe.equivalent_trim_moment(flight.spin_rad_s);
    if tilt == Complex64::new(0.0, 0.0) {
        Ok(c)
    } else {
        c.with_body_fixed_moment(tilt).map_err(|e| match e {
            // The derivatives' coefficients and flight condition, by name.
            TricyclicError::Input(InputError::Derived {
                derived,
                rule,
                value,
            }) => TricyclicError::Input(InputError::Derived {
                derived: derived.expanded(Coefficients::aero_inputs),
                rule,
                value,
            }),
            other => other,
        })
    }
}

/// The conditions at the states of the flight (one piecewise run).
#[derive(Debug)]
pub struct Along<'a> {
    conditions: &'a Conditions,
    /// The last coefficients built and the (q', V, p, Mach) they were built
    /// at, bit for bit: at constant coefficients the segments of the
    /// piecewise theory ask for the same ones again.
    last: Cell<Option<([u64; 4], Coefficients)>>,
}

impl Along<'_> {
    /// The coefficients and path turn at flight state `s`: q', V and p of
    /// `s`, tabled coefficients at its Mach number, G and L from its speed
    /// and flight-path angle, the products of inertia's trim at its p.
    pub fn at(&self, s: &FlightState) -> Result<(Coefficients, PathTurn)> {
        let c = self.conditions;
        let (q, v_c) = c.point_mass.air(s)?;
        let mach = c.mach(s);
        let coef = |k| c.flight.aero.tabled.linear(k, mach);
        // The coefficients depend on the conditions and these four alone.
        let key = [q, v_c, s.p_rad_s, mach].map(f64::to_bits);
        let coefficients = match self.last.get() {
            Some((k, coefficients)) if k == key => coefficients,
            _ => {
                let flight = FlightCondition {
                    dynamic_pressure: q,
                    speed: v_c,
                    spin_rad_s: s.p_rad_s,
                };
                let coefficients =
                    coefficients_at(&c.flight.airframe, &c.flight.aero, &coef, flight)?;
                self.last.set(Some((key, coefficients)));
                coefficients
            }
        };
        Ok((coefficients, self.turn_with(s, q, &coef)))
    }

    /// The path turn alone at flight state `s` (as [`Self::at`] gives it).
    pub fn turn(&self, s: &FlightState) -> Result<PathTurn> {
        let c = self.conditions;
        let (q, _) = c.point_mass.air(s)?;
        let mach = c.mach(s);
        Ok(self.turn_with(s, q, &|k| c.flight.aero.tabled.linear(k, mach)))
    }

    /// The linear coefficients at flight state `s` as [`Self::at`] takes
    /// them, its Mach number and the scales from a coefficient to its
    /// derivative: the quasi-linear theory's base (docs/model.md §21).
    pub(crate) fn linear(&self, s: &FlightState) -> Result<Linear> {
        let c = self.conditions;
        let (q, v_c) = c.point_mass.air(s)?;
        let a = &c.flight.airframe;
        let mach = c.mach(s);
        let coef = |k| c.flight.aero.tabled.linear(k, mach);
        let qsd = q * a.reference_area * a.reference_length;
        Ok(Linear {
            mach,
            qsd,
            rate: qsd * a.reference_length / (2.0 * v_c),
            lift: a.mass.map_or(0.0, |m| q * a.reference_area / (m * s.speed)),
            coefficients: PerCoefficient::from_fn(coef),
        })
    }

    fn turn_with(&self, s: &FlightState, q: f64, coef: &dyn Fn(Coefficient) -> f64) -> PathTurn {
        let c = self.conditions;
        PathTurn {
            gravity_rad_s: c.point_mass.g * s.gamma_rad.cos() / s.speed,
            lift_per_s: lift(&c.flight.airframe, coef, q, s.speed),
            ..PathTurn::default()
        }
    }
}
