//! The 6-DOF against the exact tricyclic solution in the small-angle limit:
//! the test that proves both crates use the same signs.

mod common;

use num_complex::Complex64;
use sixdof::Simulation;
use tricyclic::{Coefficients, DimensionalDerivatives, InitialYaw, Method, Solution};

/// rel_max = max |xi_theory - xi_6| / max |xi_6| over the run.
fn rel_max(sim: &Simulation, theory: &Solution, t_end: f64) -> f64 {
    let run = sim
        .run(&common::grid(t_end, 0.01))
        .expect("the run completes");
    let mut max_err: f64 = 0.0;
    let mut max_xi: f64 = 0.0;
    for s in &run.samples {
        max_err = max_err.max((theory.xi(s.t_s) - s.xi).norm());
        max_xi = max_xi.max(s.xi.norm());
    }
    max_err / max_xi
}

fn theory_of(sim: &Simulation, extra_trim: Complex64) -> Solution {
    let a = &sim.aero;
    let r = &sim.vehicle.reference;
    let qsd = common::Q * r.area * r.length;
    let rate = qsd * r.length / (2.0 * common::V);
    let trim = Complex64::from_polar(a.cm_delta * a.delta_rad * qsd, a.phi_delta_rad) + extra_trim;
    let c = Coefficients::new(DimensionalDerivatives {
        m_alpha: a.cm_alpha * qsd,
        m_qa: a.cm_q_plus_alphadot * rate,
        m_pb: a.cm_pbeta * rate,
        m_delta: trim.norm(),
        ix: sim.vehicle.inertia.ixx,
        i: sim.vehicle.inertia.iyy,
        p_rad_s: sim.initial.spin_rad_s,
        delta_rad: 1.0,
        phi_delta_rad: trim.arg(),
    })
    .unwrap();
    let i = &sim.initial;
    let ic = InitialYaw {
        alpha_rad: i.alpha_rad,
        beta_rad: i.beta_rad,
        alpha_dot_rad_s: i.alpha_dot_rad_s,
        beta_dot_rad_s: i.beta_dot_rad_s,
    };
    Solution::new(&c, &ic, Method::Exact).unwrap()
}

#[test]
fn small_angle_limit_matches_exact_tricyclic() {
    for (delta_deg, cm_pbeta) in [(0.0, 0.0), (2.0, 0.0), (0.0, 4.0), (2.0, -4.0)] {
        let mut sim = common::table1(delta_deg, 0.1, false);
        sim.aero.cm_pbeta = cm_pbeta;
        let theory = theory_of(&sim, Complex64::new(0.0, 0.0));
        let rel = rel_max(&sim, &theory, 3.0);
        eprintln!("delta = {delta_deg} deg, Cm_pbeta = {cm_pbeta}: rel_max = {rel:e}");
        assert!(
            rel < 1e-3,
            "delta = {delta_deg}, Cm_pbeta = {cm_pbeta}: rel_max = {rel}"
        );
    }
}

/// A principal-axis tilt (products of inertia Ixz, Ixy) is a body-fixed
/// moment p^2 (-Ixz + i Ixy) (see `sixdof::inertia`): the theory with that
/// trim and no aerodynamic asymmetry matches the 6-DOF.
#[test]
fn products_of_inertia_equal_an_equivalent_trim() {
    for (ixy, ixz) in [(0.0, 0.0978), (0.06, -0.04)] {
        let mut sim = common::table1(0.0, 0.1, false);
        sim.vehicle.inertia.ixy = ixy;
        sim.vehicle.inertia.ixz = ixz;
        let trim = sim
            .vehicle
            .inertia
            .equivalent_trim_moment(sim.initial.spin_rad_s);
        let with_trim = theory_of(&sim, trim);
        let rel = rel_max(&sim, &with_trim, 3.0);
        // Without the equivalent trim the theory misses the forced arm.
        let without = theory_of(&sim, Complex64::new(0.0, 0.0));
        let rel_without = rel_max(&sim, &without, 3.0);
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
