//! The report's Table I vehicle as a 6-DOF simulation, shared by the tests.

#![allow(dead_code)]

use flight::{PerCoefficient, TabledCoefficients};
use sixdof::{
    Aerodynamics, Body, DynamicPressure, Environment, Frame, InertiaTensor, IntegratorConfig,
    Launch, Reference, Sample, Simulation, TimeGrid, Units,
};

pub const Q: f64 = 400.35;
pub const V: f64 = 5000.0;
pub const P: f64 = 37.7;

/// Table I: tricyclic case when `delta_deg` = 2, epicyclic when 0.
pub fn table1(delta_deg: f64, alpha0_deg: f64, gravity: bool) -> Simulation {
    Simulation {
        vehicle: Body {
            mass: Some(1.0),
            inertia: InertiaTensor::axisymmetric(3.37, 101.0),
            reference: Reference {
                area: 0.442,
                length: 0.75,
            },
        },
        aero: Aerodynamics {
            tabled: TabledCoefficients {
                scalars: PerCoefficient {
                    cm_alpha: -30.0,
                    cm_q_plus_alphadot: -1400.0,
                    cm_delta: 30.0,
                    ..Default::default()
                },
                ..Default::default()
            },
            delta_rad: delta_deg.to_radians(),
            ..Default::default()
        },
        environment: Environment {
            units: Units::FtSlugS,
            gravity,
            dynamic_pressure: DynamicPressure::Constant {
                dynamic_pressure: Q,
                speed: V,
                launch_altitude: 0.0,
            },
        },
        initial: Launch {
            speed: V,
            flight_path_rad: 1f64.to_radians(),
            alpha_rad: alpha0_deg.to_radians(),
            spin_rad_s: P,
            ..Default::default()
        },
        integrator: IntegratorConfig::default(),
        frame: Frame::default(),
    }
}

/// A body with no aerodynamics and no gravity.
pub fn torque_free(inertia: InertiaTensor, rates: [f64; 3], rtol: f64) -> Simulation {
    let mut sim = table1(0.0, 0.0, false);
    sim.vehicle.inertia = inertia;
    sim.aero = Aerodynamics::default();
    sim.initial.spin_rad_s = rates[0];
    sim.initial.alpha_dot_rad_s = rates[1];
    sim.initial.beta_dot_rad_s = -rates[2];
    sim.integrator.rtol = rtol;
    sim.integrator.atol = rtol * 1e-2;
    sim
}

pub fn grid(t_end_s: f64, dt_s: f64) -> TimeGrid {
    TimeGrid::with_len(0.0, dt_s, (t_end_s / dt_s).round() as usize + 1).expect("a valid test grid")
}

/// The largest difference of alpha, beta and the pitch rate between two
/// runs on one grid.
pub fn largest_difference(a: &[Sample], b: &[Sample]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            (x.alpha_rad - y.alpha_rad)
                .abs()
                .max((x.beta_rad - y.beta_rad).abs())
                .max((x.rates_rad_s[1] - y.rates_rad_s[1]).abs())
        })
        .fold(0.0, f64::max)
}
