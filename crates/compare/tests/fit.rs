//! Fitting the tricyclic motion to the 6-DOF's own history recovers the
//! coefficients the case put in (tricyclic::fit; docs/model.md §19).

use compare::case::{Case, bridge};
use std::path::Path;
use tricyclic::fit::{FitOptions, FitTerms, Observation, fit};
use tricyclic::{Method, Solution, TimeGrid};

/// The Table I vehicle at 0.5 deg, gravity off, 0-3 s: M_alpha = -I Re(m1 m2)
/// and M_qa = I Re(m1 + m2) of the fitted roots give Cm_alpha and
/// Cm_q + Cm_alphadot to 1e-3.
#[test]
fn fitting_the_6dof_history_recovers_cm_alpha_and_the_damping() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/vaughn1968_tricyclic_nogravity.toml");
    let mut case = Case::load(&file).unwrap();
    case.initial.alpha_deg = 0.5;
    let grid = TimeGrid::new(0.0, 3.0, 0.01).unwrap();
    let run = bridge::simulation(&case).run(&grid).unwrap();
    let obs: Vec<Observation> = run
        .samples
        .iter()
        .map(|s| Observation::complete(s.t_s, s.xi))
        .collect();
    let c = bridge::coefficients(&case).unwrap();
    let start = *Solution::new(&c, &bridge::initial_yaw(&case), Method::VaughnSimplified)
        .unwrap()
        .roots();
    let options = FitOptions {
        terms: FitTerms {
            trim: true,
            repose: false,
        },
        fit_spin: false,
    };
    let f = fit(&obs, case.flight.spin_rad_s, (start.m1, start.m2), options).unwrap();
    let i = bridge::transverse_inertia(&case);
    let q = bridge::launch_dynamic_pressure(&case);
    let (s, d, v) = (
        case.vehicle.reference_area,
        case.vehicle.reference_length,
        case.flight.speed,
    );
    let cm_alpha = -i * (f.m1 * f.m2).re / (q * s * d);
    let cm_qa = i * (f.m1 + f.m2).re / (q * s * d * d / (2.0 * v));
    eprintln!(
        "fit: Cm_alpha {cm_alpha}, Cm_q + Cm_alphadot {cm_qa}, {} iterations, rms {:e} rad",
        f.iterations, f.residual_rms
    );
    assert!((cm_alpha / -30.0 - 1.0).abs() < 1e-3, "{cm_alpha}");
    assert!((cm_qa / -1400.0 - 1.0).abs() < 1e-3, "{cm_qa}");
}
