//! Extreme but finite values in every input field give a result or an
//! error, never a panic (nor a run without end).

use crate::common;
use sixdof::{DynamicPressure, Simulation, Units};

type Setter = fn(&mut Simulation, f64);

fn fields() -> Vec<(&'static str, Setter)> {
    vec![
        ("mass", |s, x| s.vehicle.mass = Some(x)),
        ("ixx", |s, x| s.vehicle.inertia.ixx = x),
        ("iyy", |s, x| s.vehicle.inertia.iyy = x),
        ("izz", |s, x| s.vehicle.inertia.izz = x),
        ("ixy", |s, x| s.vehicle.inertia.ixy = x),
        ("ixz", |s, x| s.vehicle.inertia.ixz = x),
        ("iyz", |s, x| s.vehicle.inertia.iyz = x),
        ("all moments", |s, x| {
            s.vehicle.inertia = sixdof::InertiaTensor::axisymmetric(x, x)
        }),
        ("area", |s, x| s.vehicle.reference.area = x),
        ("length", |s, x| s.vehicle.reference.length = x),
        ("cm_alpha", |s, x| s.aero.tabled.scalars.cm_alpha = x),
        ("cm_alpha3", |s, x| s.aero.cm_alpha3 = x),
        ("cm_q_plus_alphadot", |s, x| {
            s.aero.tabled.scalars.cm_q_plus_alphadot = x
        }),
        ("cm_pbeta", |s, x| s.aero.tabled.scalars.cm_pbeta = x),
        ("cm_delta", |s, x| s.aero.tabled.scalars.cm_delta = x),
        ("delta", |s, x| s.aero.delta_rad = x),
        ("phi_delta", |s, x| s.aero.phi_delta_rad = x),
        ("cl_p", |s, x| s.aero.tabled.scalars.cl_p = x),
        ("cl_delta", |s, x| s.aero.tabled.scalars.cl_delta = x),
        ("fin_cant", |s, x| s.aero.fin_cant_rad = x),
        ("cn_alpha", |s, x| s.aero.tabled.scalars.cn_alpha = x),
        ("c_axial", |s, x| s.aero.tabled.scalars.c_axial = x),
        ("dynamic pressure", |s, x| {
            s.environment.dynamic_pressure = DynamicPressure::Constant {
                dynamic_pressure: x,
                speed: common::V,
                launch_altitude: 0.0,
            }
        }),
        ("speed", |s, x| {
            s.environment.dynamic_pressure = DynamicPressure::Constant {
                dynamic_pressure: common::Q,
                speed: x,
                launch_altitude: 0.0,
            }
        }),
        ("launch altitude", |s, x| {
            s.environment.units = Units::MKgS;
            s.environment.dynamic_pressure = DynamicPressure::Atmosphere { launch_altitude: x }
        }),
        ("initial speed", |s, x| s.initial.speed = x),
        ("initial speed, atmosphere", |s, x| {
            s.environment.units = Units::MKgS;
            s.environment.dynamic_pressure = DynamicPressure::Atmosphere {
                launch_altitude: 1000.0,
            };
            s.initial.speed = x;
        }),
        ("flight path", |s, x| s.initial.flight_path_rad = x),
        ("alpha0", |s, x| s.initial.alpha_rad = x),
        ("beta0", |s, x| s.initial.beta_rad = x),
        ("alpha0'", |s, x| s.initial.alpha_dot_rad_s = x),
        ("beta0'", |s, x| s.initial.beta_dot_rad_s = x),
        ("spin", |s, x| s.initial.spin_rad_s = x),
        ("rtol", |s, x| s.integrator.rtol = x),
        ("atol", |s, x| s.integrator.atol = x),
    ]
}

#[test]
fn extreme_inputs_give_a_result_or_an_error_never_a_panic() {
    let grid = common::grid(0.1, 0.05);
    let mut panicked = Vec::new();
    for (name, set) in fields() {
        for x in [1e-300, -1e-300, 1e300, -1e300, f64::MAX, f64::MIN_POSITIVE] {
            for method in [
                sixdof::IntegrationMethod::Dop853,
                sixdof::IntegrationMethod::Dopri5,
                sixdof::IntegrationMethod::Rk4,
            ] {
                let mut sim = common::table1(2.0, 10.0, true);
                sim.aero.tabled.scalars.cn_alpha = 5.0;
                sim.aero.tabled.scalars.c_axial = 0.2;
                sim.integrator.method = method;
                sim.integrator.max_steps = 5_000;
                set(&mut sim, x);
                let outcome = std::panic::catch_unwind(|| sim.run(&grid));
                match outcome {
                    Err(_) => panicked.push(format!("{name} = {x:e} ({method})")),
                    Ok(Ok(run)) => assert!(
                        run.samples.len() == grid.len()
                            && run.final_state.iter().all(|v| v.is_finite()),
                        "{name} = {x:e} ({method}): a run with non-finite output"
                    ),
                    Ok(Err(_)) => {}
                }
            }
        }
    }
    assert!(panicked.is_empty(), "panicked: {panicked:#?}");
}
