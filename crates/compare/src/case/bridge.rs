//! The one bridge between a case and the two models: what the 6-DOF
//! simulates and what the closed-form theory solves, both read from the same
//! case fields here and nowhere else (docs/model.md §3 for the theory,
//! §9-§14 for the 6-DOF, §15 for products of inertia).
//!
//! | case field | 6-DOF ([`simulation`]) | theory ([`coefficients`], [`initial_yaw`]) |
//! |---|---|---|
//! | `vehicle.ix`, `i`, `iyy`, `izz` | the inertia tensor (38) with Iyy, Izz defaulting to `i` | Ix and I = (Iyy + Izz)/2 of the same tensor |
//! | `vehicle.ixy`, `ixz`, `iyz` | products of inertia in (38) | the equivalent body-fixed trim p^2 (-Ixz + i Ixy) |
//! | `aero.*` | the nonlinear moments and forces | the linear derivatives (73)-(75) |
//! | `aero.mach_table` | coefficients at the current Mach number ([`mach_table`]) | their values at the launch Mach number ([`launch_mach`], [`launch_coefficient`]) |
//! | `flight.dynamic_pressure`, `speed` | q' and V (or ISA 1976 along the flight) | q' at launch, V |
//! | `initial.*` | the initial attitude and body rates | xi0, xi0' |
//! | `flight.gravity`, `flight_path_deg`, `aero.cn_alpha`, `c_axial`, `vehicle.mass` | gravity, the forces | the extended theory's path turn G, L ([`path_turn`]) |
//!
//! The two models stay independent crates; only this module knows both.

use super::{Case, DynamicPressureMode};
use num_complex::Complex64;
use sixdof::{
    Aerodynamics, Coefficient, DynamicPressure, Environment, InertiaTensor, IntegratorConfig,
    MachTable, MachTableError, Reference, Simulation,
};
use std::cell::Cell;
use tricyclic::trajectory::{FlightState, PointMass};
use tricyclic::{
    AeroCoefficients, Coefficients, FlightCondition, InitialYaw, PathTurn, SymmetricBody,
    TricyclicError, Trim,
};

/// The dynamic pressure q' at launch: `flight.dynamic_pressure`, or in
/// atmosphere mode rho(flight.altitude) V^2 / 2 from ISA 1976 (NaN when the
/// altitude is outside the model, which validation refuses first).
pub fn launch_dynamic_pressure(case: &Case) -> f64 {
    match (case.sixdof.dynamic_pressure, case.flight.dynamic_pressure) {
        (DynamicPressureMode::Constant, Some(q)) => q,
        _ => {
            let rho =
                sixdof::atmosphere::density(case.units, case.flight.altitude).unwrap_or(f64::NAN);
            0.5 * rho * case.flight.speed * case.flight.speed
        }
    }
}

/// Where both models take q', V and the Mach number from.
pub fn dynamic_pressure(case: &Case) -> DynamicPressure {
    let f = &case.flight;
    match case.sixdof.dynamic_pressure {
        DynamicPressureMode::Constant => DynamicPressure::Constant {
            dynamic_pressure: launch_dynamic_pressure(case),
            speed: f.speed,
            launch_altitude: f.altitude,
        },
        DynamicPressureMode::Atmosphere => DynamicPressure::Atmosphere {
            launch_altitude: f.altitude,
        },
    }
}

/// The Mach number at launch: flight.speed over the ISA 1976 speed of sound
/// at flight.altitude, in either dynamic-pressure mode (NaN when the
/// altitude is outside the model, which validation refuses first when the
/// case has a Mach table). The 6-DOF reads a Mach table at this Mach number
/// throughout a constant-q' run (docs/model.md §11.1).
pub fn launch_mach(case: &Case) -> f64 {
    sixdof::atmosphere::speed_of_sound(case.units, case.flight.altitude)
        .map_or(f64::NAN, |a| case.flight.speed / a)
}

/// The case's `[aero.mach_table]` as the 6-DOF's [`MachTable`] (none
/// without one).
pub fn mach_table(case: &Case) -> Result<Option<MachTable>, MachTableError> {
    let Some(t) = &case.aero.mach_table else {
        return Ok(None);
    };
    let columns = Coefficient::ALL
        .iter()
        .filter_map(|&c| t.column(c).map(|v| (c, v.to_vec())))
        .collect();
    MachTable::new(t.mach.clone(), columns).map(Some)
}

/// A coefficient at launch, for the theory: its Mach-table column at
/// [`launch_mach`] when it has one, else the `[aero]` scalar.
pub fn launch_coefficient(case: &Case, coef: Coefficient) -> f64 {
    match mach_table(case) {
        Ok(Some(t)) if t.has(coef) => t.value(coef, launch_mach(case)).unwrap_or(f64::NAN),
        _ => case.aero.scalar(coef),
    }
}

/// The inertia tensor both models read: ix, iyy (default i), izz (default i)
/// and the products of inertia.
pub fn inertia(case: &Case) -> InertiaTensor {
    let ve = &case.vehicle;
    InertiaTensor {
        ixx: ve.ix,
        iyy: ve.iyy.unwrap_or(ve.i),
        izz: ve.izz.unwrap_or(ve.i),
        ixy: ve.ixy,
        ixz: ve.ixz,
        iyz: ve.iyz,
    }
}

/// The theory's transverse moment of inertia I: the mean of the tensor's Iyy
/// and Izz (exactly `vehicle.i` for a symmetric body).
pub fn transverse_inertia(case: &Case) -> f64 {
    let j = inertia(case);
    if j.iyy == j.izz {
        j.iyy
    } else {
        0.5 * j.iyy + 0.5 * j.izz
    }
}

/// The `[sixdof]` integrator settings.
pub fn integrator(case: &Case) -> IntegratorConfig {
    let s = &case.sixdof;
    IntegratorConfig {
        method: s.method,
        rtol: s.rtol,
        atol: s.atol,
        max_steps: s.max_steps,
        rk4_steps_per_output: s.rk4_steps_per_output,
    }
}

/// The 6-DOF simulation of a case (docs/model.md §9-§14). Without
/// forces the mass does not enter, and `vehicle.mass` may be left out. A
/// Mach table that breaks a rule is left out (validation refuses it first,
/// through [`mach_table`]).
pub fn simulation(case: &Case) -> Simulation {
    let (a, f, i) = (&case.aero, &case.flight, &case.initial);
    let dynamic_pressure = dynamic_pressure(case);
    Simulation {
        vehicle: sixdof::Body {
            mass: case.vehicle.mass,
            inertia: inertia(case),
            reference: Reference {
                area: case.vehicle.reference_area,
                length: case.vehicle.reference_length,
            },
        },
        aero: Aerodynamics {
            cm_alpha: a.cm_alpha.unwrap_or(0.0),
            cm_alpha3: a.cm_alpha3,
            cm_q_plus_alphadot: a.cm_q_plus_alphadot,
            cm_pbeta: a.cm_pbeta,
            cm_delta: a.cm_delta,
            delta_rad: a.delta_deg.to_radians(),
            phi_delta_rad: a.phi_delta_deg.to_radians(),
            cl_p: a.cl_p,
            cl_delta: a.cl_delta,
            fin_cant_rad: a.fin_cant_deg.to_radians(),
            cn_alpha: a.cn_alpha,
            c_axial: a.c_axial,
            angle_law: case.sixdof.angle_law,
            mach_table: mach_table(case).ok().flatten(),
            alpha_table: a.alpha_table(),
        },
        environment: Environment {
            units: case.units,
            gravity: f.gravity,
            dynamic_pressure,
        },
        initial: sixdof::Launch {
            speed: f.speed,
            flight_path_rad: f.flight_path_deg.to_radians(),
            alpha_rad: i.alpha_deg.to_radians(),
            beta_rad: i.beta_deg.to_radians(),
            alpha_dot_rad_s: i.alpha_dot_deg_s.to_radians(),
            beta_dot_rad_s: i.beta_dot_deg_s.to_radians(),
            spin_rad_s: f.spin_rad_s,
        },
        integrator: integrator(case),
        frame: case.sixdof.frame,
    }
}

/// How fast the flight path turns at launch, for the extended theory
/// (docs/model.md §17): G = g cos(gamma)/V with gravity on, and
/// L = (Cn_alpha - C_axial) q'S/(m V) with the forces on (a mass given),
/// tabled coefficients at the launch Mach number.
pub fn path_turn(case: &Case) -> PathTurn {
    let f = &case.flight;
    let gravity = if f.gravity {
        PathTurn::gravity(
            case.units.gravity(),
            f.flight_path_deg.to_radians(),
            f.speed,
        )
    } else {
        PathTurn::default()
    };
    let lift_per_s = match case.vehicle.mass {
        Some(m) => {
            let cn_alpha = launch_coefficient(case, Coefficient::CnAlpha);
            let c_axial = launch_coefficient(case, Coefficient::CAxial);
            (cn_alpha - c_axial) * launch_dynamic_pressure(case) * case.vehicle.reference_area
                / (m * f.speed)
        }
        None => 0.0,
    };
    PathTurn {
        lift_per_s,
        ..gravity
    }
}

/// The point-mass flight the piecewise theory takes its coefficients from
/// (docs/model.md §18): drag, gravity, the case's dynamic pressure, roll
/// damping and fin cant.
pub fn point_mass(case: &Case) -> PointMass {
    let (ve, a, f) = (&case.vehicle, &case.aero, &case.flight);
    let air = dynamic_pressure(case);
    PointMass {
        mass: ve.mass,
        reference_area: ve.reference_area,
        reference_length: ve.reference_length,
        ix: ve.ix,
        // A tabled drag or roll coefficient flies the point mass at its
        // launch-Mach value (the coefficients of the motion follow the Mach
        // number along the flight; the flight's own drag does not yet).
        c_axial: launch_coefficient(case, Coefficient::CAxial),
        cl_p: launch_coefficient(case, Coefficient::ClP),
        cl_delta: launch_coefficient(case, Coefficient::ClDelta),
        fin_cant_rad: a.fin_cant_deg.to_radians(),
        g: if f.gravity { case.units.gravity() } else { 0.0 },
        units: case.units,
        air,
    }
}

/// The launch state of [`point_mass`].
pub fn launch(case: &Case) -> FlightState {
    let f = &case.flight;
    point_mass(case).launch(f.speed, f.flight_path_deg.to_radians(), f.spin_rad_s)
}

/// The theory's coefficients and path turn along the flight, for the
/// piecewise theory: the case's, with q', V, p and the Mach number of a
/// flight state ([`Conditions::at`]). The Mach table is built once.
pub struct Conditions<'a> {
    case: &'a Case,
    table: Option<MachTable>,
    flight: PointMass,
    /// The last coefficients built and the (q', V, p, Mach) they were
    /// built at, bit for bit: at constant coefficients the segments of the
    /// piecewise theory ask for the same ones again.
    last: Cell<Option<([u64; 4], Coefficients)>>,
}

/// [`Conditions`] of a case.
pub fn conditions(case: &Case) -> Conditions<'_> {
    Conditions {
        case,
        table: mach_table(case).ok().flatten(),
        flight: point_mass(case),
        last: Cell::new(None),
    }
}

impl Conditions<'_> {
    /// The coefficients and path turn at flight state `s`: q', V and p of
    /// `s`, tabled coefficients at its Mach number (V/a(h) in the
    /// atmosphere, the launch Mach number with constant q', as the 6-DOF
    /// takes them), G and L from its speed and flight-path angle, the
    /// products of inertia's trim at its p.
    pub fn at(&self, s: &FlightState) -> Result<(Coefficients, PathTurn), TricyclicError> {
        let (q, v_c) = self.flight.air(s)?;
        let mach = self.mach(s);
        let coef = |c| coefficient(self.case, self.table.as_ref(), c, mach);
        // coefficients_at depends on the case and these four alone.
        let key = [q, v_c, s.p_rad_s, mach].map(f64::to_bits);
        let c = match self.last.get() {
            Some((k, c)) if k == key => c,
            _ => {
                let c = coefficients_at(self.case, &coef, q, v_c, s.p_rad_s)?;
                self.last.set(Some((key, c)));
                c
            }
        };
        Ok((c, self.turn_with(s, q, &coef)))
    }

    /// q'S d and the linear static slope Cm_alpha at flight state `s` (as
    /// [`Self::at`] takes them): the quasi-linear theory's scale.
    pub fn static_scale(&self, s: &FlightState) -> Result<(f64, f64), TricyclicError> {
        let (q, _) = self.flight.air(s)?;
        let mach = self.mach(s);
        let v = &self.case.vehicle;
        let cm_alpha = coefficient(self.case, self.table.as_ref(), Coefficient::CmAlpha, mach);
        Ok((q * v.reference_area * v.reference_length, cm_alpha))
    }

    /// The path turn alone at flight state `s` (as [`Self::at`] gives it).
    pub fn turn(&self, s: &FlightState) -> Result<PathTurn, TricyclicError> {
        let (q, _) = self.flight.air(s)?;
        let mach = self.mach(s);
        let coef = |c| coefficient(self.case, self.table.as_ref(), c, mach);
        Ok(self.turn_with(s, q, &coef))
    }

    /// The Mach number the coefficients take at `s`.
    fn mach(&self, s: &FlightState) -> f64 {
        let case = self.case;
        if self.table.is_none() {
            return f64::NAN;
        }
        match case.sixdof.dynamic_pressure {
            DynamicPressureMode::Atmosphere => {
                sixdof::atmosphere::speed_of_sound(case.units, s.altitude)
                    .map_or(f64::NAN, |a| s.speed / a)
            }
            DynamicPressureMode::Constant => launch_mach(case),
        }
    }

    fn turn_with(&self, s: &FlightState, q: f64, coef: &dyn Fn(Coefficient) -> f64) -> PathTurn {
        let case = self.case;
        let lift_per_s = match case.vehicle.mass {
            Some(m) => {
                (coef(Coefficient::CnAlpha) - coef(Coefficient::CAxial))
                    * q
                    * case.vehicle.reference_area
                    / (m * s.speed)
            }
            None => 0.0,
        };
        PathTurn {
            gravity_rad_s: self.flight.g * s.gamma_rad.cos() / s.speed,
            lift_per_s,
            ..PathTurn::default()
        }
    }
}

/// A coefficient at Mach number `mach`: its column of `table` when it has
/// one, else the `[aero]` scalar.
fn coefficient(case: &Case, table: Option<&MachTable>, coef: Coefficient, mach: f64) -> f64 {
    match table {
        Some(t) if t.has(coef) => t.value(coef, mach).unwrap_or(f64::NAN),
        _ => case.aero.scalar(coef),
    }
}

/// The theory's coefficients N1, N2, N3 of (76) (docs/model.md §3). Products of inertia enter
/// as their equivalent body-fixed trim moment p^2 (-Ixz + i Ixy), added to
/// the aerodynamic one (derived in docs/model.md §15), so that the linear
/// theory sees the same mass asymmetry as the 6-DOF.
pub fn coefficients(case: &Case) -> Result<Coefficients, TricyclicError> {
    let f = &case.flight;
    let coef = |c| launch_coefficient(case, c);
    coefficients_at(
        case,
        &coef,
        launch_dynamic_pressure(case),
        f.speed,
        f.spin_rad_s,
    )
}

/// [`coefficients`] with the aerodynamic coefficients of `coef`, at dynamic
/// pressure `q`, speed `speed` and spin `p` (the piecewise theory's segment
/// midpoints).
fn coefficients_at(
    case: &Case,
    coef: &dyn Fn(Coefficient) -> f64,
    q: f64,
    speed: f64,
    p: f64,
) -> Result<Coefficients, TricyclicError> {
    let c = Coefficients::from_aero(
        &SymmetricBody {
            ix: case.vehicle.ix,
            i: transverse_inertia(case),
            reference_area: case.vehicle.reference_area,
            reference_length: case.vehicle.reference_length,
        },
        &AeroCoefficients {
            cm_alpha: coef(Coefficient::CmAlpha),
            cm_q_plus_alphadot: coef(Coefficient::CmQPlusAlphadot),
            cm_pbeta: coef(Coefficient::CmPbeta),
            cm_delta: coef(Coefficient::CmDelta),
        },
        &FlightCondition {
            dynamic_pressure: q,
            speed,
            spin_rad_s: p,
        },
        &Trim {
            delta_rad: case.aero.delta_deg.to_radians(),
            phi_delta_rad: case.aero.phi_delta_deg.to_radians(),
        },
    )?;
    let tilt = inertia(case).equivalent_trim_moment(p);
    if tilt == Complex64::new(0.0, 0.0) {
        Ok(c)
    } else {
        c.with_body_fixed_moment(tilt)
    }
}

/// How the case's static slope varies with the total angle, as the
/// quasi-linear theory reads it (docs/model.md §21): the 6-DOF's cubic
/// term and angle law, or its alpha table (which replaces both).
pub fn static_moment(case: &Case) -> tricyclic::quasilinear::StaticMoment {
    match case.aero.alpha_table() {
        Some(table) => tricyclic::quasilinear::StaticMoment {
            cm_alpha3: 0.0,
            sine: false,
            table: Some(table),
        },
        None => tricyclic::quasilinear::StaticMoment {
            cm_alpha3: case.aero.cm_alpha3,
            sine: case.sixdof.angle_law == sixdof::AngleLaw::Sine,
            table: None,
        },
    }
}

/// The theory's initial conditions xi0 = beta0 + i alpha0 and xi0', in
/// radians.
pub fn initial_yaw(case: &Case) -> InitialYaw {
    let i = &case.initial;
    InitialYaw::from_degrees(i.alpha_deg, i.beta_deg, i.alpha_dot_deg_s, i.beta_dot_deg_s)
}
