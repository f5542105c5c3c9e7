//! The 6-DOF against the exact tricyclic solution in the small-angle limit,
//! both built from one case by the bridge (`case::bridge`): the
//! test that proves the two models use the same signs and read the same
//! case fields the same way.

use case::{Case, ValidCase, bridge};
use num_complex::Complex64;
use std::path::Path;
use tricyclic::{Method, Solution, TimeGrid};

/// The report's Table I vehicle at alpha0 = 0.1 deg, without gravity (the
/// theory's straight flight path), with the given asymmetry and Magnus
/// coefficient.
fn table1(delta_deg: f64, cm_pbeta: f64) -> Case {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/vaughn1968_tricyclic_nogravity.toml");
    let mut case = ValidCase::load(&file)
        .expect("the bundled case loads")
        .into_case();
    case.initial.alpha_deg = 0.1;
    case.aero.delta_deg = delta_deg;
    case.aero.cm_pbeta = cm_pbeta;
    ValidCase::new(case.clone()).expect("a valid case");
    case
}

/// The case validated and built.
fn valid(case: &Case) -> ValidCase {
    ValidCase::new(case.clone()).expect("a valid case")
}

/// rel_max = max |xi_theory - xi_6| / max |xi_6| over 0 to 3 s, both from
/// the bridge; `with_tilt = false` drops the equivalent trim of the products
/// of inertia from the theory, to show that it matters.
fn rel_max(case: &Case, with_tilt: bool) -> f64 {
    let grid = TimeGrid::new(0.0, 3.0, 0.01).unwrap();
    let run = valid(case)
        .simulator()
        .run(&grid)
        .expect("the run completes");
    let coefficients = if with_tilt {
        *valid(case).theory().coefficients()
    } else {
        let mut symmetric = case.clone();
        (symmetric.vehicle.ixy, symmetric.vehicle.ixz) = (0.0, 0.0);
        *valid(&symmetric).theory().coefficients()
    };
    let theory = Solution::new(&coefficients, &bridge::initial_yaw(case), Method::Exact).unwrap();
    let (mut max_err, mut max_xi) = (0.0_f64, 0.0_f64);
    for s in &run.samples {
        max_err = max_err.max((theory.xi(s.t_s) - s.xi).norm());
        max_xi = max_xi.max(s.xi.norm());
    }
    max_err / max_xi
}

#[test]
fn small_angle_limit_matches_exact_tricyclic() {
    for (delta_deg, cm_pbeta) in [(0.0, 0.0), (2.0, 0.0), (0.0, 4.0), (2.0, -4.0)] {
        let rel = rel_max(&table1(delta_deg, cm_pbeta), true);
        eprintln!("delta = {delta_deg} deg, Cm_pbeta = {cm_pbeta}: rel_max = {rel:e}");
        assert!(
            rel < 1e-3,
            "delta = {delta_deg}, Cm_pbeta = {cm_pbeta}: rel_max = {rel}"
        );
    }
}

/// A principal-axis tilt (products of inertia Ixz, Ixy) is a body-fixed
/// moment p^2 (-Ixz + i Ixy) (docs/model.md §15): the theory with that trim
/// and no aerodynamic asymmetry matches the 6-DOF, and misses it without.
#[test]
fn products_of_inertia_equal_an_equivalent_trim() {
    for (ixy, ixz) in [(0.0, 0.0978), (0.06, -0.04)] {
        let mut case = table1(0.0, 0.0);
        (case.vehicle.ixy, case.vehicle.ixz) = (ixy, ixz);
        let tilt = bridge::flight(&case)
            .airframe
            .equivalent_trim_moment(case.flight.spin_rad_s);
        assert_ne!(tilt, Complex64::new(0.0, 0.0));
        let rel = rel_max(&case, true);
        let rel_without = rel_max(&case, false);
        eprintln!(
            "Ixy = {ixy}, Ixz = {ixz}: rel_max {rel:e} with the equivalent trim, {rel_without:e} without"
        );
        assert!(rel < 1e-3, "with the equivalent trim: rel_max = {rel}");
        assert!(
            rel_without > 0.1,
            "the tilt must matter: rel_max without it = {rel_without}"
        );
    }
}

/// The theory reads the transverse inertia of the 6-DOF's own tensor: with
/// Iyy != Izz it takes their mean, not `vehicle.i`.
#[test]
fn theory_and_6dof_read_the_same_transverse_inertia() {
    let mut case = table1(0.0, 0.0);
    (case.vehicle.iyy, case.vehicle.izz) = (Some(100.0), Some(104.0));
    let tensor = bridge::inertia(&case);
    assert_eq!((tensor.iyy, tensor.izz), (100.0, 104.0));
    assert_eq!(bridge::flight(&case).airframe.transverse(), 102.0);
    // The theory alone: this tensor breaks the 6-DOF's triangle inequality.
    let theory = tricyclic::conditions::Conditions::new(bridge::flight(&case)).unwrap();
    let c = *theory.coefficients();
    assert_eq!(c.derivatives().i, 102.0);
    assert_eq!(c.derivatives().ix, tensor.ixx);
}
