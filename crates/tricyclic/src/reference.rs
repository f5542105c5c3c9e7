//! The report's worked example, Table I: a supersonic fin-stabilised rocket
//! (US customary units), run as a tricyclic case (delta = 2 deg) and an
//! epicyclic case (delta = 0), both from alpha0 = 10 deg, beta0 = 0, with
//! zero initial rates (docs/model.md §8).
//!
//! | quantity | value |
//! |---|---|
//! | q' | 400.35 psf |
//! | Ix, I | 3.37, 101 slug ft^2 |
//! | S, d | 0.442 ft^2, 0.75 ft |
//! | V, p | 5000 ft/s, 37.7 rad/s |
//! | Cm_alpha, Cm_q + Cm_alphadot, Cm_delta, Cm_pbeta | -30 /rad, -1400, +30 /rad, 0 |

use crate::coefficients::{AeroCoefficients, Coefficients, FlightCondition, SymmetricBody, Trim};
use crate::initial::InitialYaw;
use flight::PerCoefficient;

/// Table I vehicle.
pub const TABLE1_VEHICLE: SymmetricBody = SymmetricBody {
    ix: 3.37,
    i: 101.0,
    reference_area: 0.442,
    reference_length: 0.75,
};

/// Table I aerodynamic coefficients.
pub const TABLE1_AERO: AeroCoefficients = AeroCoefficients {
    cm_alpha: -30.0,
    cm_q_plus_alphadot: -1400.0,
    cm_pbeta: 0.0,
    cm_delta: 30.0,
    ..PerCoefficient::ZERO
};

/// Table I flight condition.
pub const TABLE1_FLIGHT: FlightCondition = FlightCondition {
    dynamic_pressure: 400.35,
    speed: 5000.0,
    spin_rad_s: 37.7,
};

/// Table I coefficients with the asymmetry `delta_deg` (2 for the tricyclic
/// case, 0 for the epicyclic one).
pub fn table1(delta_deg: f64) -> Coefficients {
    let trim = Trim {
        delta_rad: delta_deg.to_radians(),
        phi_delta_rad: 0.0,
    };
    // Table I data are valid: positive inertias, geometry, q' and V.
    Coefficients::from_aero(&TABLE1_VEHICLE, &TABLE1_AERO, &TABLE1_FLIGHT, &trim)
        .expect("Table I data are valid")
}

/// Table I initial conditions: alpha0 = 10 deg, beta0 = 0, rates zero.
pub fn table1_initial() -> InitialYaw {
    InitialYaw::from_degrees(10.0, 0.0, 0.0, 0.0)
}
