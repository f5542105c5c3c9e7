//! A deck linear in the total angle (docs/model.md §21): the quasi-linear
//! theory (the budget's `nonlinear` step, which averages every column over
//! the motion) is then the linear theory (its `varying` step), to rounding.

use flight::{
    Deck, DeckColumn, DynamicPressure, PerCoefficient, TabledCoefficients, TimeGrid, Units,
};
use tricyclic::budget::{self, Step};
use tricyclic::conditions::{Aerodynamics, Conditions, Flight, Launch};
use tricyclic::quasilinear::StaticMoment;
use tricyclic::{InitialYaw, Trim};

/// The Table I vehicle (12 slug) climbing at Mach 2.07 in the ISA
/// atmosphere with gravity, its static moment, normal force, Magnus moment
/// and damping from a deck linear in the angle whose slopes change with
/// the Mach number, released at 15 deg.
fn flight() -> Flight {
    let mach = vec![1.5, 2.0, 2.5];
    let alpha_deg: Vec<f64> = (0..=10).map(|k| 3.0 * f64::from(k)).collect();
    let linear = |slopes: [f64; 3], times_alpha: bool| {
        slopes
            .iter()
            .map(|s| {
                alpha_deg
                    .iter()
                    .map(|a| if times_alpha { s * a.to_radians() } else { *s })
                    .collect()
            })
            .collect()
    };
    let deck = Deck::new(
        mach,
        alpha_deg.clone(),
        vec![
            (DeckColumn::Cm, linear([-36.0, -30.5, -27.0], true)),
            (DeckColumn::Cn, linear([12.5, 11.5, 10.6], true)),
            (DeckColumn::CmMagnus, linear([0.9, 0.7, 0.55], true)),
            (
                DeckColumn::CmQPlusAlphadot,
                linear([-1500.0, -1400.0, -1300.0], false),
            ),
        ],
    )
    .expect("a valid deck");
    Flight {
        airframe: crate::point_mass::table1_airframe(12.0),
        aero: Aerodynamics {
            tabled: TabledCoefficients {
                scalars: PerCoefficient {
                    cm_delta: 30.0,
                    c_axial: 0.4,
                    cl_p: -1.0,
                    ..PerCoefficient::default()
                },
                mach_table: None,
                deck: Some(deck),
            },
            trim: Trim {
                delta_rad: 1f64.to_radians(),
                phi_delta_rad: 0.0,
            },
            fin_cant_rad: 0.0,
            static_moment: StaticMoment::default(),
        },
        units: Units::FtSlugS,
        air: DynamicPressure::Atmosphere {
            launch_altitude: 60_000.0,
        },
        gravity: true,
        launch: Launch {
            speed: 2000.0,
            flight_path_rad: 30f64.to_radians(),
            spin_rad_s: 37.7,
            yaw: InitialYaw::from_degrees(15.0, 0.0, 0.0, 0.0),
        },
    }
}

/// The two steps agree to 1e-4 of the motion over 3 s (measured 1.1e-5):
/// the averages of the deck's rows, constant over the angle, are the linear
/// coefficients to rounding, and the quasi-linear step's amplitude
/// equations solve the linear piecewise step's equation with the arms
/// carried to first order in the roots' rates (docs/model.md §23).
#[test]
fn a_linear_deck_gives_the_linear_theory_as_its_quasi_linear_one() {
    let c = Conditions::new(flight()).expect("a valid flight");
    assert!(Step::Nonlinear.applies(&c));
    let grid = TimeGrid::new(0.0, 3.0, 0.05).expect("a valid grid");
    let steps = budget::budget(&c, &grid, 4);
    let xi = |step: Step| {
        let (_, xi) = steps
            .iter()
            .find(|(s, _)| *s == step)
            .expect("every step is in the budget");
        xi.clone().expect("the step runs")
    };
    let (linear, quasi) = (xi(Step::Varying), xi(Step::Nonlinear));
    let size = linear.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let d = linear
        .iter()
        .zip(&quasi)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    eprintln!(
        "linear deck: |quasi-linear - linear| = {:.3e} of {size:.4}",
        d / size
    );
    assert!(size > 0.2, "{size}");
    assert!(d < 1e-4 * size, "{d} of {size}");
}
