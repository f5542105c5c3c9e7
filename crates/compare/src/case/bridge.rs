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
//! | `flight.dynamic_pressure`, `speed` | q' and V (or ISA 1976 along the flight) | q' at launch, V |
//! | `initial.*` | the initial attitude and body rates | xi0, xi0' |
//! | `flight.gravity`, `flight_path_deg`, `aero.cn_alpha`, `c_axial`, `vehicle.mass` | gravity, the forces | the extended theory's path turn G, L ([`path_turn`]) |
//!
//! The two models stay independent crates; only this module knows both.

use super::{Case, DynamicPressureMode};
use num_complex::Complex64;
use sixdof::{
    Aerodynamics, DynamicPressure, Environment, InertiaTensor, IntegratorConfig, Reference,
    Simulation,
};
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
/// forces the mass does not enter, and `vehicle.mass` may be left out.
pub fn simulation(case: &Case) -> Simulation {
    let (a, f, i) = (&case.aero, &case.flight, &case.initial);
    let dynamic_pressure = match case.sixdof.dynamic_pressure {
        DynamicPressureMode::Constant => DynamicPressure::Constant {
            dynamic_pressure: launch_dynamic_pressure(case),
            speed: f.speed,
            launch_altitude: f.altitude,
        },
        DynamicPressureMode::Atmosphere => DynamicPressure::Atmosphere {
            launch_altitude: f.altitude,
        },
    };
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
            cm_alpha: a.cm_alpha,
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
            mach_table: None,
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
    }
}

/// The theory's coefficients N1, N2, N3 of (76) (docs/model.md §3). Products of inertia enter as their equivalent
/// body-fixed trim moment p^2 (-Ixz + i Ixy), added to the aerodynamic one
/// (derived in `sixdof::inertia`), so that the linear theory sees the same
/// mass asymmetry as the 6-DOF.
pub fn coefficients(case: &Case) -> Result<Coefficients, TricyclicError> {
    let c = Coefficients::from_aero(
        &SymmetricBody {
            ix: case.vehicle.ix,
            i: transverse_inertia(case),
            reference_area: case.vehicle.reference_area,
            reference_length: case.vehicle.reference_length,
        },
        &AeroCoefficients {
            cm_alpha: case.aero.cm_alpha,
            cm_q_plus_alphadot: case.aero.cm_q_plus_alphadot,
            cm_pbeta: case.aero.cm_pbeta,
            cm_delta: case.aero.cm_delta,
        },
        &FlightCondition {
            dynamic_pressure: launch_dynamic_pressure(case),
            speed: case.flight.speed,
            spin_rad_s: case.flight.spin_rad_s,
        },
        &Trim {
            delta_rad: case.aero.delta_deg.to_radians(),
            phi_delta_rad: case.aero.phi_delta_deg.to_radians(),
        },
    )?;
    let tilt = inertia(case).equivalent_trim_moment(case.flight.spin_rad_s);
    if tilt == Complex64::new(0.0, 0.0) {
        Ok(c)
    } else {
        c.with_body_fixed_moment(tilt)
    }
}

/// How fast the flight path turns at launch, for the extended theory
/// (docs/model.md §17): G = g cos(gamma)/V with gravity on, and
/// L = (Cn_alpha - C_axial) q'S/(m V) with the forces on (a mass given).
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
            let a = &case.aero;
            (a.cn_alpha - a.c_axial) * launch_dynamic_pressure(case) * case.vehicle.reference_area
                / (m * f.speed)
        }
        None => 0.0,
    };
    PathTurn {
        lift_per_s,
        ..gravity
    }
}

/// The theory's initial conditions xi0 = beta0 + i alpha0 and xi0', in
/// radians.
pub fn initial_yaw(case: &Case) -> InitialYaw {
    let i = &case.initial;
    InitialYaw::from_degrees(i.alpha_deg, i.beta_deg, i.alpha_dot_deg_s, i.beta_dot_deg_s)
}
