//! The quasi-linear theory of a deck's nonlinear coefficients
//! (docs/model.md §21) against the 6-DOF flying the same deck: the Table I
//! vehicle (2 deg trim, gravity off, constant q' = 400.35 psf at 5000 ft/s,
//! Mach 4.48), with one coefficient at a time nonlinear in the total angle,
//! released at 10 and 20 deg. The budget's `nonlinear` step (each mode's
//! average of the coefficient over the motion) must meet the 6-DOF more
//! closely than its linear `varying` step (the slope or value at 0).
//!
//! rel_max = max_k |xi_theory - xi_6dof| / max_k |xi_6dof| on a 0-3 s grid
//! of 0.01 s, as `crates/compare/tests/it/quasi_linear.rs` measures it.

use flight::{Deck, DeckColumn, DynamicPressure, TimeGrid, Units};
use num_complex::Complex64;
use tricyclic::budget::{self, Step};
use tricyclic::conditions::{Aerodynamics, Airframe, Conditions, Flight, Launch};
use tricyclic::quasilinear::StaticMoment;
use tricyclic::{InitialYaw, Trim};

const Q: f64 = 400.35;
const V: f64 = 5000.0;
const P: f64 = 37.7;

/// One coefficient nonlinear in the angle: its deck column (a function of
/// alpha_t in rad, at every Mach number) and the vehicle's mass (for a
/// force).
struct Nonlinearity {
    column: DeckColumn,
    law: fn(f64) -> f64,
    mass: Option<f64>,
}

/// The deck of `n`: one Mach row (the flight's 4.48 lies beyond it, where
/// the row holds), the column every 1 deg to 40 deg.
fn deck(n: &Nonlinearity) -> Deck {
    let alpha_deg: Vec<f64> = (0..=40).map(f64::from).collect();
    let row = alpha_deg.iter().map(|a| (n.law)(a.to_radians())).collect();
    Deck::new(vec![4.0], alpha_deg, vec![(n.column, vec![row])]).expect("a valid deck")
}

/// The theory's flight: Table I with the deck's column in place of its
/// scalar (the scalar 0, as the 6-DOF requires).
fn theory(n: &Nonlinearity, alpha0_deg: f64) -> Conditions {
    let zero_if = |column: DeckColumn, v: f64| if n.column == column { 0.0 } else { v };
    Conditions::new(Flight {
        airframe: Airframe {
            ix: 3.37,
            iyy: 101.0,
            izz: 101.0,
            ixy: 0.0,
            ixz: 0.0,
            reference_area: 0.442,
            reference_length: 0.75,
            mass: n.mass,
        },
        aero: Aerodynamics {
            cm_alpha: -30.0,
            cm_q_plus_alphadot: zero_if(DeckColumn::CmQPlusAlphadot, -1400.0),
            cm_pbeta: 0.0,
            cm_delta: 30.0,
            cn_alpha: 0.0,
            c_axial: 0.0,
            cl_p: 0.0,
            cl_delta: 0.0,
            mach_table: None,
            deck: Some(deck(n)),
            trim: Trim {
                delta_rad: 2f64.to_radians(),
                phi_delta_rad: 0.0,
            },
            fin_cant_rad: 0.0,
            static_moment: StaticMoment::default(),
        },
        units: Units::FtSlugS,
        air: air(),
        gravity: false,
        launch: Launch {
            speed: V,
            flight_path_rad: 1f64.to_radians(),
            spin_rad_s: P,
            yaw: InitialYaw::from_degrees(alpha0_deg, 0.0, 0.0, 0.0),
        },
    })
    .expect("a valid flight")
}

fn air() -> DynamicPressure {
    DynamicPressure::Constant {
        dynamic_pressure: Q,
        speed: V,
        launch_altitude: 0.0,
    }
}

/// The 6-DOF's run of the same vehicle and deck.
fn sixdof_xi(n: &Nonlinearity, alpha0_deg: f64, grid: &TimeGrid) -> Vec<Complex64> {
    let zero_if = |column: DeckColumn, v: f64| if n.column == column { 0.0 } else { v };
    let simulation = sixdof::Simulation {
        vehicle: sixdof::Body {
            mass: n.mass,
            inertia: sixdof::InertiaTensor {
                ixx: 3.37,
                iyy: 101.0,
                izz: 101.0,
                ixy: 0.0,
                ixz: 0.0,
                iyz: 0.0,
            },
            reference: sixdof::Reference {
                area: 0.442,
                length: 0.75,
            },
        },
        aero: sixdof::Aerodynamics {
            cm_alpha: -30.0,
            cm_alpha3: 0.0,
            cm_q_plus_alphadot: zero_if(DeckColumn::CmQPlusAlphadot, -1400.0),
            cm_pbeta: 0.0,
            cm_delta: 30.0,
            delta_rad: 2f64.to_radians(),
            phi_delta_rad: 0.0,
            cl_p: 0.0,
            cl_delta: 0.0,
            fin_cant_rad: 0.0,
            cn_alpha: 0.0,
            c_axial: 0.0,
            angle_law: sixdof::AngleLaw::LinearTotalAngle,
            mach_table: None,
            alpha_table: None,
            deck: Some(deck(n)),
        },
        environment: sixdof::Environment {
            units: Units::FtSlugS,
            gravity: false,
            dynamic_pressure: air(),
        },
        initial: sixdof::Launch {
            speed: V,
            flight_path_rad: 1f64.to_radians(),
            alpha_rad: alpha0_deg.to_radians(),
            beta_rad: 0.0,
            alpha_dot_rad_s: 0.0,
            beta_dot_rad_s: 0.0,
            spin_rad_s: P,
        },
        integrator: sixdof::IntegratorConfig::default(),
        frame: sixdof::Frame::default(),
    };
    let run = simulation.run(grid).expect("the 6-DOF run completes");
    run.samples.iter().map(|s| s.xi).collect()
}

/// max_k |a_k - b_k| / max_k |b_k|.
fn rel_max(a: &[Complex64], b: &[Complex64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max);
    d / b.iter().map(|y| y.norm()).fold(0.0, f64::max)
}

/// rel_max against the 6-DOF of the linear (`varying`) and quasi-linear
/// (`nonlinear`) steps of the budget, at release angle `alpha0_deg`.
fn errors(n: &Nonlinearity, alpha0_deg: f64) -> (f64, f64) {
    let grid = TimeGrid::new(0.0, 3.0, 0.01).expect("a valid grid");
    let c = theory(n, alpha0_deg);
    assert!(Step::Nonlinear.applies(&c));
    let six = sixdof_xi(n, alpha0_deg, &grid);
    let steps = budget::budget(&c, &grid, 4);
    let entry = |step: Step| {
        let (_, xi) = steps
            .iter()
            .find(|(s, _)| *s == step)
            .expect("every step is in the budget");
        xi.clone().expect("the step runs")
    };
    (
        rel_max(&entry(Step::Varying), &six),
        rel_max(&entry(Step::Nonlinear), &six),
    )
}

/// Checks that the quasi-linear theory beats the linear one by `factor` at
/// each release angle, printing the measurements.
fn check(name: &str, n: &Nonlinearity, factors: [(f64, f64); 2]) {
    for (alpha0, factor) in factors {
        let (linear, quasi) = errors(n, alpha0);
        eprintln!(
            "{name} at {alpha0} deg: linear {linear:.4e}, quasi-linear {quasi:.4e}, factor {:.2}",
            linear / quasi
        );
        assert!(
            quasi * factor < linear,
            "{name} at {alpha0} deg: {quasi} x {factor} vs {linear}"
        );
    }
}

/// Damping growing with the square of the angle, Cm_q + Cm_alphadot =
/// -1400 (1 + 10 alpha_t^2). Measured: linear 1.061 %, quasi-linear
/// 0.105 % at 10 deg (factor 10.1); 4.06 % and 0.523 % at 20 deg (7.8).
/// The modes' frequency ratio is what makes it: the Table I modes turn in
/// opposite senses (w_k/w_j = -0.82, -1.22), and with the ratio taken as 1
/// (the static moment's average A_j[H]) the quasi-linear theory misses by
/// 1.97 % at 10 deg, worse than the linear one; with the plain mean <H>
/// (ratio 0) by 0.99 % and 3.38 %.
#[test]
fn quasi_linear_damping_meets_the_sixdof_closer_than_the_linear_theory() {
    let n = Nonlinearity {
        column: DeckColumn::CmQPlusAlphadot,
        law: |a| -1400.0 * (1.0 + 10.0 * a * a),
        mass: None,
    };
    check("damping", &n, [(10.0, 5.0), (20.0, 4.0)]);
}

/// A Magnus moment cubic in the angle, cm_magnus = 500 alpha_t^3 (per unit
/// p d/2V). Measured: linear 0.658 %, quasi-linear 0.0393 % at 10 deg
/// (factor 16.8); 2.60 % and 0.0999 % at 20 deg (26.1).
#[test]
fn quasi_linear_magnus_moment_meets_the_sixdof_closer_than_the_linear_theory() {
    let n = Nonlinearity {
        column: DeckColumn::CmMagnus,
        law: |a| 500.0 * a * a * a,
        mass: None,
    };
    check("Magnus", &n, [(10.0, 8.0), (20.0, 12.0)]);
}

/// A normal force cubic in the angle, CN = 10 alpha_t + 100 alpha_t^3, on
/// a 10 slug body. Measured: linear 0.725 %, quasi-linear 0.105 % at
/// 10 deg (factor 6.9); 2.65 % and 0.391 % at 20 deg (6.8).
#[test]
fn quasi_linear_normal_force_meets_the_sixdof_closer_than_the_linear_theory() {
    let n = Nonlinearity {
        column: DeckColumn::Cn,
        law: |a| 10.0 * a + 100.0 * a * a * a,
        mass: Some(10.0),
    };
    check("normal force", &n, [(10.0, 3.5), (20.0, 3.5)]);
}
