//! The right-hand side must not allocate: counted with the binary's global
//! allocator, on the thread under test only ([`crate::allocations`]).

use crate::allocations;
use flight::{Coefficient, PerCoefficient, TabledCoefficients};
use sixdof::{
    Aerodynamics, AngleLaw, Body, DynamicPressure, Dynamics, Environment, InertiaTensor, Launch,
    MachTable, Reference, RigidBody, Units,
};

/// Allocations on this thread during 1000 evaluations of the right-hand side
/// and the state check.
fn count_allocations(body: &RigidBody, y: &sixdof::State) -> usize {
    let (sum, measured) = allocations::measure(|| {
        let mut sum = 0.0;
        for k in 0..1000 {
            sum += body.derivative(k as f64 * 1e-3, y).unwrap()[10];
            body.check_state(0.0, y).unwrap();
        }
        sum
    });
    assert!(sum.is_finite());
    measured.allocations
}

/// Every coefficient tabled, in both dynamic-pressure modes.
#[test]
fn rigid_body_derivative_with_a_mach_table_does_not_allocate() {
    let mach = vec![0.5, 1.5, 2.5, 3.5, 4.5];
    let column = |c: f64| vec![c, 1.1 * c, 1.3 * c, 0.9 * c, 0.8 * c];
    let table = MachTable::new(
        mach,
        vec![
            (Coefficient::CmAlpha, column(-30.0)),
            (Coefficient::CmQPlusAlphadot, column(-1400.0)),
            (Coefficient::CmPbeta, column(2.0)),
            (Coefficient::CmDelta, column(30.0)),
            (Coefficient::CnAlpha, column(10.0)),
            (Coefficient::CAxial, column(0.3)),
            (Coefficient::ClP, column(-0.1)),
            (Coefficient::ClDelta, column(0.2)),
        ],
    )
    .unwrap();
    let vehicle = Body {
        mass: Some(50.0),
        inertia: InertiaTensor::axisymmetric(3.37, 101.0),
        reference: Reference {
            area: 0.442,
            length: 0.75,
        },
    };
    let aero = Aerodynamics {
        tabled: TabledCoefficients {
            mach_table: Some(table),
            ..Default::default()
        },
        cm_alpha3: -50.0,
        delta_rad: 0.03,
        fin_cant_rad: 0.01,
        ..Default::default()
    };
    let y = Launch {
        speed: 3000.0,
        flight_path_rad: 0.2,
        alpha_rad: 0.1,
        spin_rad_s: 30.0,
        ..Default::default()
    }
    .state();
    for dynamic_pressure in [
        DynamicPressure::Atmosphere {
            launch_altitude: 1000.0,
        },
        DynamicPressure::Constant {
            dynamic_pressure: 400.35,
            speed: 3000.0,
            launch_altitude: 1000.0,
        },
    ] {
        let environment = Environment {
            units: Units::FtSlugS,
            gravity: true,
            dynamic_pressure,
        };
        let body = RigidBody::new(vehicle, aero.clone(), environment).unwrap();
        assert_eq!(
            count_allocations(&body, &y),
            0,
            "the right-hand side allocated ({dynamic_pressure:?})"
        );
    }
}

#[test]
fn rigid_body_derivative_does_not_allocate() {
    let vehicle = Body {
        mass: Some(50.0),
        inertia: InertiaTensor {
            ixy: 0.05,
            ixz: -0.08,
            ..InertiaTensor::axisymmetric(3.37, 101.0)
        },
        reference: Reference {
            area: 0.442,
            length: 0.75,
        },
    };
    let aero = Aerodynamics {
        tabled: TabledCoefficients {
            scalars: PerCoefficient {
                cm_alpha: -30.0,
                cm_q_plus_alphadot: -1400.0,
                cm_pbeta: 2.0,
                cm_delta: 30.0,
                cl_p: -0.1,
                cl_delta: 0.2,
                cn_alpha: 10.0,
                c_axial: 0.3,
            },
            mach_table: None,
            deck: None,
        },
        cm_alpha3: -50.0,
        delta_rad: 0.03,
        phi_delta_rad: 0.4,
        fin_cant_rad: 0.01,
        angle_law: AngleLaw::LinearTotalAngle,
        alpha_table: None,
    };
    let environment = Environment {
        units: Units::FtSlugS,
        gravity: true,
        dynamic_pressure: DynamicPressure::Atmosphere {
            launch_altitude: 1000.0,
        },
    };
    let body = RigidBody::new(vehicle, aero, environment).unwrap();
    let y = Launch {
        speed: 3000.0,
        flight_path_rad: 0.2,
        alpha_rad: 0.1,
        beta_rad: -0.05,
        spin_rad_s: 30.0,
        ..Default::default()
    }
    .state();
    assert_eq!(
        count_allocations(&body, &y),
        0,
        "the right-hand side allocated"
    );
    // With the static moment from an alpha table too.
    let table = flight::AlphaTable::new(
        vec![0.0, 5.0, 10.0, 20.0, 40.0],
        vec![0.0, -2.6, -5.3, -11.0, -20.0],
    )
    .unwrap();
    let mut aero = Aerodynamics {
        cm_alpha3: 0.0,
        alpha_table: Some(table),
        ..body.aero().clone()
    };
    aero.tabled.scalars.cm_alpha = 0.0;
    let body = RigidBody::new(vehicle, aero, environment).unwrap();
    assert_eq!(
        count_allocations(&body, &y),
        0,
        "the right-hand side allocated with an alpha table"
    );
    // With every coefficient from a deck against Mach number and angle.
    let alpha = vec![0.0, 5.0, 10.0, 20.0, 40.0];
    let rows = |at_zero: f64, per_deg: f64| -> Vec<Vec<f64>> {
        [2.0, 3.0, 4.0]
            .iter()
            .map(|m| alpha.iter().map(|a| at_zero + per_deg * m * a).collect())
            .collect()
    };
    use flight::DeckColumn as C;
    let deck = flight::Deck::new(
        vec![2.0, 3.0, 4.0],
        alpha.clone(),
        vec![
            (C::Cm, rows(0.0, -0.15)),
            (C::Cn, rows(0.0, 0.05)),
            (C::CmMagnus, rows(0.0, 0.01)),
            (C::CmQPlusAlphadot, rows(-1400.0, -2.0)),
            (C::CAxial, rows(0.3, 0.001)),
            (C::ClP, rows(-0.1, 0.0)),
            (C::ClDelta, rows(0.2, 0.0)),
            (C::CmDelta, rows(30.0, 0.0)),
        ],
    )
    .unwrap();
    let aero = Aerodynamics {
        tabled: TabledCoefficients {
            scalars: PerCoefficient::default(),
            mach_table: None,
            deck: Some(deck),
        },
        cm_alpha3: 0.0,
        alpha_table: None,
        ..body.aero().clone()
    };
    let body = RigidBody::new(vehicle, aero, environment).unwrap();
    assert_eq!(
        count_allocations(&body, &y),
        0,
        "the right-hand side allocated with a deck"
    );
}
