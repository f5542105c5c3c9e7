//! Fitting the tricyclic motion to the 6-DOF's own history recovers the
//! coefficients the case put in (tricyclic::fit, tricyclic::identify;
//! docs/model.md §19), through the harness's own path
//! (`compare::report::fit::fit_case`).

use case::ValidCase;
use compare::report::fit::fit_case;
use compare::report::truth::sixdof_observations;
use std::path::Path;
use tricyclic::TimeGrid;
use tricyclic::budget::Model;
use tricyclic::fit::{FitOptions, FitTerms};

/// The Table I vehicle at 0.5 deg, gravity off, 0-3 s: the fitted roots
/// give Cm_alpha and Cm_q + Cm_alphadot to 1e-3 (measured: 4.4e-6 and
/// 1.3e-5), Im(m1 + m2) = p Ix/I to 1e-4, and a Magnus coefficient below
/// 0.01 in size (the case's is 0; measured -0.006, what the 6-DOF's
/// kinematics leave at 0.5 deg).
#[test]
fn fitting_the_6dof_history_recovers_cm_alpha_and_the_damping() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases/vaughn1968_tricyclic_nogravity.toml");
    let mut case = ValidCase::load(&file).unwrap().into_case();
    case.initial.alpha_deg = 0.5;
    let case = ValidCase::new(case).unwrap();
    let grid = TimeGrid::new(0.0, 3.0, 0.01).unwrap();
    let run = case.simulator().run(&grid).unwrap();
    let obs = sixdof_observations(&run);
    let options = FitOptions {
        terms: FitTerms {
            trim: true,
            repose: false,
        },
        fit_spin: false,
    };
    let f = fit_case(&case, "6-DOF", &obs, Model::Vaughn1968, options)
        .unwrap()
        .report;
    let c = &f.coefficients;
    let (cm_alpha, cm_qa) = (c.cm_alpha.unwrap(), c.cm_q_plus_alphadot.unwrap());
    eprintln!(
        "fit: Cm_alpha {} +- {:?}, Cm_q + Cm_alphadot {} +- {:?}, {} iterations, rms {:e} deg",
        cm_alpha.value, cm_alpha.se, cm_qa.value, cm_qa.se, f.iterations, f.residual_rms_deg
    );
    assert_eq!(cm_alpha.case, Some(-30.0));
    assert!(
        cm_alpha.relative_difference().unwrap().abs() < 1e-3,
        "{c:?}"
    );
    assert!(cm_qa.relative_difference().unwrap().abs() < 1e-3, "{c:?}");
    let g = &f.gyroscopic_check;
    assert!((g.fitted / g.case - 1.0).abs() < 1e-4, "{g:?}");
    let pb = c.cm_pbeta.unwrap();
    assert!(pb.value.abs() < 0.01, "{pb:?}");
    assert!(f.warnings.is_empty(), "{:?}", f.warnings);
}
