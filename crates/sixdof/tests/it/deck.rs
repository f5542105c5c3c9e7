//! Decks in the 6-DOF: coefficients against Mach number and total angle.
//! A deck linear in alpha_t flies as the Mach table of its slopes, one
//! Mach row of `cm` as the alpha table of that row, and a deck column
//! refuses a second source of its coefficient.

use crate::common;
use flight::{Coefficient, TabledCoefficients};
use sixdof::{
    Aerodynamics, Body, Deck, DeckColumn as C, DynamicPressure, Environment, Frame, InertiaTensor,
    IntegratorConfig, Launch, MachTable, Reference, Sample, Simulation, SixdofError, Units,
};

const MACH: [f64; 3] = [1.0, 2.0, 3.0];
const ALPHA_DEG: [f64; 5] = [0.0, 5.0, 10.0, 20.0, 40.0];

/// A spinning body climbing through Mach 2.1 to 1.3 in the atmosphere, with
/// `aero`.
fn climb(aero: Aerodynamics) -> Simulation {
    Simulation {
        vehicle: Body {
            mass: Some(10.0),
            inertia: InertiaTensor::axisymmetric(0.1, 1.0),
            reference: Reference {
                area: 0.01,
                length: 0.1,
            },
        },
        aero,
        environment: Environment {
            units: Units::MKgS,
            gravity: true,
            dynamic_pressure: DynamicPressure::Atmosphere {
                launch_altitude: 0.0,
            },
        },
        initial: Launch {
            speed: 715.0,
            flight_path_rad: 45f64.to_radians(),
            alpha_rad: 8f64.to_radians(),
            spin_rad_s: 40.0,
            ..Default::default()
        },
        integrator: IntegratorConfig::default(),
        frame: Frame::default(),
    }
}

#[test]
fn a_deck_linear_in_alpha_flies_as_the_mach_table_of_its_slopes() {
    let cm_alpha = [-3.0, -6.0, -7.0];
    let cn_alpha = [2.0, 3.0, 3.5];
    let cm_pbeta = [0.1, 0.2, 0.3];
    let damping = [-5.0, -6.0, -7.0];
    let c_axial = [0.3, 0.35, 0.4];
    let table = MachTable::new(
        MACH.to_vec(),
        vec![
            (Coefficient::CmAlpha, cm_alpha.to_vec()),
            (Coefficient::CnAlpha, cn_alpha.to_vec()),
            (Coefficient::CmPbeta, cm_pbeta.to_vec()),
            (Coefficient::CmQPlusAlphadot, damping.to_vec()),
            (Coefficient::CAxial, c_axial.to_vec()),
        ],
    )
    .unwrap();
    let linear = |slope: [f64; 3]| -> Vec<Vec<f64>> {
        slope
            .iter()
            .map(|s| ALPHA_DEG.iter().map(|a| s * a.to_radians()).collect())
            .collect()
    };
    let constant =
        |c: [f64; 3]| -> Vec<Vec<f64>> { c.iter().map(|v| vec![*v; ALPHA_DEG.len()]).collect() };
    let deck = Deck::new(
        MACH.to_vec(),
        ALPHA_DEG.to_vec(),
        vec![
            (C::Cm, linear(cm_alpha)),
            (C::Cn, linear(cn_alpha)),
            (C::CmMagnus, linear(cm_pbeta)),
            (C::CmQPlusAlphadot, constant(damping)),
            (C::CAxial, constant(c_axial)),
        ],
    )
    .unwrap();
    let grid = common::grid(3.0, 0.01);
    let tabled = climb(Aerodynamics {
        tabled: TabledCoefficients {
            mach_table: Some(table),
            ..Default::default()
        },
        ..Default::default()
    });
    let decked = climb(Aerodynamics {
        tabled: TabledCoefficients {
            deck: Some(deck),
            ..Default::default()
        },
        ..Default::default()
    });
    let a = tabled.run(&grid).unwrap().samples;
    let b = decked.run(&grid).unwrap().samples;
    let diff = common::largest_difference(&a, &b);
    eprintln!("deck against Mach table: {diff:e}");
    assert!(diff <= 1e-9, "{diff:e}");
    // The flight went through the table.
    let speed = |s: &Sample| s.speed;
    assert!(speed(&a[0]) > 700.0 && speed(&a[a.len() - 1]) < 550.0);
}

#[test]
fn one_mach_row_of_cm_flies_as_the_alpha_table_of_that_row() {
    let cm = vec![0.0, -2.6, -5.3, -11.0, -20.0];
    let table = flight::AlphaTable::new(ALPHA_DEG.to_vec(), cm.clone()).unwrap();
    let deck = Deck::new(vec![2.0], ALPHA_DEG.to_vec(), vec![(C::Cm, vec![cm])]).unwrap();
    let mut with_table = common::table1(2.0, 10.0, true);
    with_table.aero.tabled.scalars.cm_alpha = 0.0;
    with_table.aero.alpha_table = Some(table);
    let mut with_deck = with_table.clone();
    with_deck.aero.alpha_table = None;
    with_deck.aero.tabled.deck = Some(deck);
    let grid = common::grid(1.1, 0.01);
    let a = with_table.run(&grid).unwrap().samples;
    let b = with_deck.run(&grid).unwrap().samples;
    assert_eq!(common::largest_difference(&a, &b), 0.0);
}

#[test]
fn a_deck_column_refuses_a_second_source_of_its_coefficient() {
    let cm = vec![vec![0.0, -2.6, -5.3, -11.0, -20.0]];
    let deck = Deck::new(vec![2.0], ALPHA_DEG.to_vec(), vec![(C::Cm, cm)]).unwrap();
    let mut sim = common::table1(2.0, 10.0, true);
    sim.aero.tabled.deck = Some(deck);
    let e = sim.validate().unwrap_err();
    assert!(
        matches!(e, SixdofError::DeckConflict { column: "cm", .. }),
        "{e}"
    );
    assert!(e.to_string().contains("cm_alpha"), "{e}");
}
