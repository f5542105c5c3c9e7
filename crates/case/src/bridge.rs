//! The one bridge between a case and the two models: which case field each
//! model's input types read, here and nowhere else. The physics (what the
//! theory makes of the fields along the flight, what the 6-DOF integrates)
//! is the libraries'; this module only maps fields (docs/model.md §3 for
//! the theory, §9-§14 for the 6-DOF, §15 for products of inertia).
//!
//! | case field | 6-DOF ([`simulation`]) | theory ([`flight()`]) |
//! |---|---|---|
//! | `vehicle.ix`, `i`, `iyy`, `izz` | the inertia tensor (38) with Iyy, Izz defaulting to `i` | Ix and I = (Iyy + Izz)/2 of the same moments |
//! | `vehicle.ixy`, `ixz`, `iyz` | products of inertia in (38) | Ixy, Ixz as their equivalent body-fixed trim |
//! | `aero.*` | the nonlinear moments and forces | the linear derivatives (73)-(75) |
//! | `aero.mach_table` | coefficients at the current Mach number | the same table, read at the flight's Mach number |
//! | `aero.alpha_table`, `aero.cm_alpha3`, `sixdof.angle_law` | the static moment against the total angle | its slope at 0, and the quasi-linear theory's law |
//! | `aero.deck` (inline or from its file, scaled) | each column at the current Mach number and total angle | the slopes or values at alpha_t = 0 at the current Mach number, and the quasi-linear averages |
//! | `flight.dynamic_pressure`, `speed`, `altitude`, `sixdof.dynamic_pressure` | q', V, or the ISA 1976 atmosphere (both through `flight::DynamicPressure`) | the same |
//! | `initial.*` | the initial attitude and body rates | xi0, xi0' |
//! | `flight.gravity`, `flight_path_deg`, `spin_rad_s`, `vehicle.mass` | gravity, the launch, the forces | the path turn G, L and the point-mass flight |
//!
//! The two models stay independent crates; only this module knows both.

use crate::{Case, DynamicPressureMode};
use flight::{
    AlphaTable, Deck, DynamicPressure, MachTable, MachTableError, PerCoefficient,
    TabledCoefficients,
};
use sixdof::{Aerodynamics, Environment, InertiaTensor, IntegratorConfig, Reference, Simulation};
use tricyclic::conditions::{self, Airframe, Flight, Launch};
use tricyclic::quasilinear::StaticMoment;
use tricyclic::{InitialYaw, Trim};

/// Where both models take q', V and the Mach number from: `flight.dynamic_pressure`
/// and `flight.speed`, or in atmosphere mode ISA 1976 from `flight.altitude`.
pub(crate) fn dynamic_pressure(case: &Case) -> DynamicPressure {
    let f = &case.flight;
    match (case.sixdof.dynamic_pressure, f.dynamic_pressure) {
        (DynamicPressureMode::Constant, Some(q)) => DynamicPressure::Constant {
            dynamic_pressure: q,
            speed: f.speed,
            launch_altitude: f.altitude,
        },
        // Validation refuses a constant mode without q' first.
        (DynamicPressureMode::Constant, None) => DynamicPressure::Constant {
            dynamic_pressure: f64::NAN,
            speed: f.speed,
            launch_altitude: f.altitude,
        },
        (DynamicPressureMode::Atmosphere, _) => DynamicPressure::Atmosphere {
            launch_altitude: f.altitude,
        },
    }
}

/// The case's `[aero.mach_table]` as a [`MachTable`] (none without one).
pub(crate) fn mach_table(case: &Case) -> Result<Option<MachTable>, MachTableError> {
    let Some(t) = &case.aero.mach_table else {
        return Ok(None);
    };
    let columns = t
        .columns
        .iter()
        .filter_map(|(c, v)| v.as_ref().map(|v| (c, v.clone())))
        .collect();
    MachTable::new(t.mach.clone(), columns).map(Some)
}

/// The case's `[aero.deck]` with its scale factors applied, if given and
/// valid (validation refuses an invalid one first).
pub(crate) fn deck(case: &Case) -> Option<Deck> {
    case.aero.deck.as_ref().and_then(|d| d.deck().ok())
}

/// The case's `[aero.alpha_table]`, if given and valid.
pub fn alpha_table(case: &Case) -> Option<AlphaTable> {
    case.aero.alpha_table()
}

/// The tabled coefficients with `scalars`: the Mach table and the deck
/// (each left out when invalid: validation refuses it first, through
/// [`mach_table`] and [`deck`]).
fn tabled(case: &Case, scalars: PerCoefficient<f64>) -> TabledCoefficients {
    TabledCoefficients {
        scalars,
        mach_table: mach_table(case).ok().flatten(),
        deck: deck(case),
    }
}

/// The inertia tensor the 6-DOF integrates: ix, iyy (default i), izz
/// (default i) and the products of inertia.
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

/// The `[sixdof]` integrator settings.
pub(crate) fn integrator(case: &Case) -> IntegratorConfig {
    let s = &case.sixdof;
    IntegratorConfig {
        method: s.method,
        rtol: s.rtol,
        atol: s.atol,
        max_steps: s.max_steps,
        rk4_steps_per_output: s.rk4_steps_per_output,
    }
}

/// The 6-DOF simulation of a case (docs/model.md §9-§14). Without forces
/// the mass does not enter, and `vehicle.mass` may be left out. A Mach
/// table that breaks a rule is left out (validation refuses it first,
/// through `mach_table`).
pub fn simulation(case: &Case) -> Simulation {
    let (a, f, i) = (&case.aero, &case.flight, &case.initial);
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
            tabled: tabled(case, a.scalars()),
            cm_alpha3: a.cm_alpha3,
            delta_rad: a.delta_deg.to_radians(),
            phi_delta_rad: a.phi_delta_deg.to_radians(),
            fin_cant_rad: a.fin_cant_deg.to_radians(),
            angle_law: case.sixdof.angle_law,
            alpha_table: alpha_table(case),
        },
        environment: Environment {
            units: case.units,
            gravity: f.gravity,
            dynamic_pressure: dynamic_pressure(case),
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

/// How the static slope varies with the total angle, as the quasi-linear
/// theory reads it (docs/model.md §21): the 6-DOF's cubic term and angle
/// law, or its alpha table (which replaces both).
pub(crate) fn static_moment(case: &Case) -> StaticMoment {
    if case
        .aero
        .deck
        .as_ref()
        .is_some_and(|d| d.has(flight::DeckColumn::Cm))
    {
        // The deck's cm gives the static moment (and the theory reads it
        // there); the law of the scalars does not apply.
        return StaticMoment::default();
    }
    match alpha_table(case) {
        Some(table) => StaticMoment {
            cm_alpha3: 0.0,
            sine: false,
            table: Some(table),
        },
        None => StaticMoment {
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

/// The theory's view of the case's flight ([`tricyclic::conditions`]): the
/// same moments, coefficients, table, air and launch the 6-DOF reads.
pub fn flight(case: &Case) -> Flight {
    let (ve, a, f) = (&case.vehicle, &case.aero, &case.flight);
    let j = inertia(case);
    Flight {
        airframe: Airframe {
            ix: j.ixx,
            iyy: j.iyy,
            izz: j.izz,
            ixy: j.ixy,
            ixz: j.ixz,
            reference_area: ve.reference_area,
            reference_length: ve.reference_length,
            mass: ve.mass,
        },
        aero: conditions::Aerodynamics {
            tabled: tabled(case, a.linear_scalars()),
            trim: Trim {
                delta_rad: a.delta_deg.to_radians(),
                phi_delta_rad: a.phi_delta_deg.to_radians(),
            },
            fin_cant_rad: a.fin_cant_deg.to_radians(),
            static_moment: static_moment(case),
        },
        units: case.units,
        air: dynamic_pressure(case),
        gravity: f.gravity,
        launch: Launch {
            speed: f.speed,
            flight_path_rad: f.flight_path_deg.to_radians(),
            spin_rad_s: f.spin_rad_s,
            yaw: initial_yaw(case),
        },
    }
}
