//! Bad input gives a named error; a run that cannot go on says when and why.

use crate::common;
use sixdof::{DynamicPressure, IntegrationFailure, MotionFailure, SixdofError, Units};

fn err(sim: &sixdof::Simulation) -> SixdofError {
    sim.run(&common::grid(1.0, 0.05)).unwrap_err()
}

#[test]
fn non_positive_definite_inertia_is_named() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.inertia.ixz = 30.0;
    let e = err(&sim);
    assert!(matches!(e, SixdofError::NotPositiveDefinite(_)), "{e}");
    assert!(e.to_string().contains("must be positive definite"), "{e}");
}

#[test]
fn triangle_inequality_is_checked() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.inertia.ixx = 250.0;
    assert!(matches!(err(&sim), SixdofError::TriangleInequality(_)));
}

#[test]
fn negative_mass_is_named() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.mass = Some(-1.0);
    assert_eq!(err(&sim).to_string(), "mass must be finite and > 0, got -1");
}

#[test]
fn nan_fields_are_named() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.aero.tabled.scalars.cm_alpha = f64::NAN;
    assert_eq!(
        err(&sim).to_string(),
        "Cm_alpha must be finite, got not a number"
    );
    let mut sim = common::table1(2.0, 10.0, true);
    sim.initial.alpha_rad = f64::NAN;
    assert_eq!(
        err(&sim).to_string(),
        "alpha0 must be finite and within +-90 deg, got not a number"
    );
    let mut sim = common::table1(2.0, 10.0, true);
    sim.environment.dynamic_pressure = DynamicPressure::Constant {
        dynamic_pressure: f64::NAN,
        speed: 5000.0,
        launch_altitude: 0.0,
    };
    assert_eq!(
        err(&sim).to_string(),
        "dynamic pressure q' must be finite and > 0, got not a number"
    );
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.inertia.iyz = f64::INFINITY;
    assert_eq!(
        err(&sim).to_string(),
        "Iyz must be finite, got beyond the range of a double"
    );
}

#[test]
fn tolerances_out_of_range_are_named() {
    type Setter = fn(&mut sixdof::IntegratorConfig);
    let cases: [(Setter, &str); 4] = [
        (
            |c| c.rtol = 0.0,
            "rtol must be between 1e-14 and 0.1, got 0",
        ),
        (
            |c| c.rtol = 0.5,
            "rtol must be between 1e-14 and 0.1, got 0.5",
        ),
        (|c| c.atol = -1e-12, "atol must be > 0 and <= 1, got -1e-12"),
        (
            |c| c.max_steps = 0,
            "max_steps must be between 1 and 10000000 (sixdof::MAX_STEPS), got 0",
        ),
    ];
    for (set, message) in cases {
        let mut sim = common::table1(2.0, 10.0, true);
        set(&mut sim.integrator);
        assert_eq!(err(&sim).to_string(), message);
    }
}

#[test]
fn tumbling_ends_the_run_with_its_time() {
    // Statically unstable and not spinning: the angle diverges past 90 deg.
    let mut sim = common::table1(0.0, 10.0, false);
    sim.aero.tabled.scalars.cm_alpha = 30.0;
    sim.initial.spin_rad_s = 0.0;
    let e = sim.run(&common::grid(3.0, 0.01)).unwrap_err();
    let SixdofError::Run(IntegrationFailure::Dynamics { t_s, failure, .. }) = e.clone() else {
        panic!("expected a dynamics failure, got {e}");
    };
    assert!(
        matches!(failure, MotionFailure::Tumbling { total_angle_deg } if total_angle_deg > 90.0)
    );
    assert!(t_s > 0.1 && t_s < 3.0, "t = {t_s}");
    let msg = e.to_string();
    assert!(msg.starts_with("stopped at t = "), "{msg}");
    assert!(!msg.contains("6-DOF"), "{msg}");
    // Said once: the failure is not also the error's source.
    assert!(std::error::Error::source(&e).is_none());
    assert!(
        msg.contains("the body tumbled: total angle of attack"),
        "{msg}"
    );
}

#[test]
fn leaving_the_atmosphere_model_is_reported_with_its_time() {
    let mut sim = common::table1(0.0, 1.0, true);
    sim.environment.units = Units::MKgS;
    sim.environment.dynamic_pressure = DynamicPressure::Atmosphere {
        launch_altitude: 19_990.0,
    };
    sim.initial.speed = 300.0;
    sim.initial.flight_path_rad = 80f64.to_radians();
    let e = sim.run(&common::grid(1.0, 0.01)).unwrap_err();
    let SixdofError::Run(IntegrationFailure::Dynamics { t_s, failure, .. }) = e.clone() else {
        panic!("expected a dynamics failure, got {e}");
    };
    assert!(
        matches!(failure, MotionFailure::AtmosphereRange { .. }),
        "{e}"
    );
    // 10 m at 300 sin(80 deg) = 295 m/s: 0.034 s.
    assert!(
        (t_s - 10.0 / (300.0 * 80f64.to_radians().sin())).abs() < 2e-3,
        "t = {t_s}"
    );
}

#[test]
fn too_few_steps_is_named() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.integrator.max_steps = 5;
    let e = err(&sim);
    assert!(
        matches!(e, SixdofError::Run(IntegrationFailure::MaxSteps { .. })),
        "{e}"
    );
    assert!(e.to_string().contains("more than 5 steps needed"), "{e}");
}

#[test]
fn invalid_input_names_a_typed_quantity() {
    use flight::{InputError, Quantity};
    let mut sim = common::table1(2.0, 10.0, true);
    sim.integrator.atol = 2.0;
    let e = err(&sim);
    assert!(
        matches!(
            e,
            SixdofError::Input(InputError::Invalid {
                quantity: Quantity::Atol,
                ..
            })
        ),
        "{e:?}"
    );
}

#[test]
fn launch_altitude_outside_the_atmosphere_is_a_typed_error() {
    let mut sim = common::table1(0.0, 1.0, true);
    sim.environment.units = Units::FtSlugS;
    sim.environment.dynamic_pressure = DynamicPressure::Atmosphere {
        launch_altitude: 70_000.0,
    };
    let e = err(&sim);
    let SixdofError::LaunchAltitude {
        launch_altitude,
        altitude_m,
    } = e
    else {
        panic!("expected a launch-altitude error, got {e:?}");
    };
    assert_eq!(launch_altitude, 70_000.0);
    assert!((altitude_m - 70_000.0 * 0.3048).abs() < 1e-9);
    assert_eq!(
        e.to_string(),
        "launch altitude must be within -1000 m to 20000 m, got 70000"
    );
}

#[test]
fn forces_without_mass_are_refused() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.mass = None;
    sim.aero.tabled.scalars.cn_alpha = 10.0;
    let e = err(&sim);
    assert_eq!(
        e,
        SixdofError::ForcesNeedMass {
            cn_alpha: 10.0,
            c_axial: 0.0
        }
    );
    assert_eq!(sim.validate(), Err(e.clone()));
    assert_eq!(
        e.to_string(),
        "aerodynamic forces (cn_alpha = 10, c_axial = 0) need a mass"
    );
    sim.aero.tabled.scalars.cn_alpha = 0.0;
    sim.aero.tabled.scalars.c_axial = 0.3;
    assert!(matches!(err(&sim), SixdofError::ForcesNeedMass { .. }));
}

#[test]
fn without_forces_a_missing_mass_changes_nothing() {
    let with = common::table1(2.0, 10.0, true);
    let mut without = with.clone();
    without.vehicle.mass = None;
    assert_eq!(without.validate(), Ok(()));
    let grid = common::grid(0.5, 0.05);
    assert_eq!(with.run(&grid).unwrap(), without.run(&grid).unwrap());
}

#[test]
fn overflowing_magnus_coefficient_is_refused() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.aero.tabled.scalars.cm_pbeta = 1e308;
    let e = err(&sim);
    // A derived quantity: named with the inputs it comes from.
    assert!(
        matches!(
            &e,
            SixdofError::Input(flight::InputError::Derived { derived, .. })
                if derived.inputs.contains(&flight::Quantity::Coefficient(flight::Coefficient::CmPbeta))
        ),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "Cm_pbeta q'S d^2/(2V) |J^-1| (the Magnus moment over the inertia) (from Cm_pbeta, \
         dynamic pressure q', reference area S, reference length d, speed V, Ix, Iyy, Izz) must \
         be at most 1e150 in size (flight::check::DERIVED_MAX), got 2.9536207344213646e305"
    );
}

#[test]
fn near_singular_inertia_is_an_error_not_a_panic() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.inertia = sixdof::InertiaTensor::axisymmetric(1e-110, 1e-110);
    let e = err(&sim);
    assert!(matches!(e, SixdofError::NearSingularInertia(_)), "{e}");
    assert!(
        e.to_string()
            .starts_with("the inertia tensor is too close to singular"),
        "{e}"
    );
}
