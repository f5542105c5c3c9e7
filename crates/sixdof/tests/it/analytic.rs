//! The 6-DOF against solutions known in closed form: the torque-free
//! axisymmetric body, conservation of angular momentum and energy with a full
//! inertia tensor, the gravity parabola; and the integrators' convergence.

use crate::common;
use nalgebra::{Matrix3, Vector3};
use sixdof::frames::unit_quaternion;
use sixdof::integrator::{GridStates, integrate};
use sixdof::state::{ATTITUDE, POSITION, RATES};
use sixdof::{InertiaTensor, IntegrationMethod, IntegratorConfig, RigidBody, Simulation, State};

fn trajectory(sim: &Simulation, t_end: f64, dt: f64) -> (RigidBody, GridStates<14>) {
    let body = RigidBody::new(sim.vehicle, sim.aero.clone(), sim.environment).unwrap();
    let y0 = sim.initial.state();
    let traj = integrate(&sim.integrator, &body, &y0, &common::grid(t_end, dt)).unwrap();
    (body, traj)
}

fn rates(y: &State) -> Vector3<f64> {
    Vector3::new(y[RATES], y[RATES + 1], y[RATES + 2])
}

fn attitude(y: &State) -> nalgebra::UnitQuaternion<f64> {
    unit_quaternion(&y.fixed_rows::<4>(ATTITUDE).into_owned())
}

/// Inertial angular momentum R(e) J w.
fn momentum(j: &Matrix3<f64>, y: &State) -> Vector3<f64> {
    attitude(y).transform_vector(&(j * rates(y)))
}

#[test]
fn torque_free_axisymmetric_precession() {
    let (ix, i, p) = (3.37, 101.0, 37.7);
    let (q0, r0) = (0.5, -0.2);
    let sim = common::torque_free(InertiaTensor::axisymmetric(ix, i), [p, q0, r0], 1e-13);
    // In body axes q + i r turns at -Omega, Omega = (I - Ix) p / I; p stays.
    let omega = (i - ix) * p / i;
    let period = 2.0 * std::f64::consts::PI / omega;
    let (_, traj) = trajectory(&sim, 100.0 * period, period / 8.0);
    let transverse0 = num_complex::Complex64::new(q0, r0);
    let h0 = momentum(
        &InertiaTensor::axisymmetric(ix, i).matrix(),
        &traj.states[0],
    );
    let cone0 = (i * transverse0.norm()).atan2(ix * p);
    let mut worst_rate: f64 = 0.0;
    let mut worst_cone: f64 = 0.0;
    for (k, y) in traj.states.iter().enumerate() {
        let t = traj.grid.time(k);
        let want = transverse0 * num_complex::Complex64::new(0.0, -omega * t).exp();
        let got = num_complex::Complex64::new(y[RATES + 1], y[RATES + 2]);
        worst_rate = worst_rate.max((got - want).norm() / transverse0.norm());
        assert!((y[RATES] - p).abs() < 1e-12 * p, "p drifted at t = {t}");
        // The cone angle between the body axis and the fixed angular momentum.
        let axis = attitude(y).transform_vector(&Vector3::x());
        let cone = axis.angle(&h0);
        worst_cone = worst_cone.max((cone - cone0).abs());
    }
    eprintln!("worst relative rate error {worst_rate:e}, cone-angle error {worst_cone:e} rad");
    assert!(worst_rate < 1e-9, "transverse rate error {worst_rate:e}");
    assert!(worst_cone < 1e-9, "cone angle error {worst_cone:e}");
}

#[test]
fn torque_free_full_tensor_conserves_momentum_and_energy() {
    let inertia = InertiaTensor {
        ixx: 3.37,
        iyy: 100.0,
        izz: 102.0,
        ixy: 0.5,
        ixz: -0.8,
        iyz: 0.3,
    };
    let sim = common::torque_free(inertia, [37.7, 0.5, -0.3], 1e-13);
    let omega = (101.0 - 3.37) * 37.7 / 101.0;
    let period = 2.0 * std::f64::consts::PI / omega;
    let (_, traj) = trajectory(&sim, 100.0 * period, period / 8.0);
    let j = inertia.matrix();
    let h0 = momentum(&j, &traj.states[0]);
    let energy = |y: &State| 0.5 * rates(y).dot(&(j * rates(y)));
    let t0 = energy(&traj.states[0]);
    let (mut dh, mut de, mut dn): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for y in &traj.states {
        dh = dh.max((momentum(&j, y) - h0).norm() / h0.norm());
        de = de.max((energy(y) - t0).abs() / t0);
        dn = dn.max((y.fixed_rows::<4>(ATTITUDE).norm() - 1.0).abs());
    }
    eprintln!("momentum {dh:e}, energy {de:e}, |e| - 1 {dn:e}");
    assert!(dh < 1e-10, "angular momentum drift {dh:e}");
    assert!(de < 1e-10, "kinetic energy drift {de:e}");
    assert!(dn < 1e-12, "quaternion norm error {dn:e}");
}

#[test]
fn gravity_only_exact_parabola() {
    let mut sim = common::torque_free(
        InertiaTensor::axisymmetric(3.37, 101.0),
        [37.7, 0.0, 0.0],
        1e-12,
    );
    sim.environment.gravity = true;
    let (_, traj) = trajectory(&sim, 10.0, 0.5);
    let gamma = 1f64.to_radians();
    let v0 = Vector3::new(gamma.cos(), 0.0, -gamma.sin()) * common::V;
    let g = sixdof::Units::FtSlugS.gravity();
    for (k, y) in traj.states.iter().enumerate() {
        let t = traj.grid.time(k);
        let want = v0 * t + Vector3::new(0.0, 0.0, 0.5 * g * t * t);
        let got = Vector3::new(y[POSITION], y[POSITION + 1], y[POSITION + 2]);
        let scale = want.norm().max(1.0);
        assert!(
            (got - want).norm() < 1e-12 * scale,
            "t = {t}: {got} vs {want}"
        );
    }
}

/// Largest difference of the transverse rates (rad/s) over a run, against a
/// reference run.
fn rate_error(a: &GridStates<14>, b: &GridStates<14>) -> f64 {
    a.states
        .iter()
        .zip(&b.states)
        .map(|(x, y)| (rates(x) - rates(y)).norm())
        .fold(0.0, f64::max)
}

fn table1_with(config: IntegratorConfig) -> GridStates<14> {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.integrator = config;
    trajectory(&sim, 1.0, 0.05).1
}

#[test]
fn rk4_converges_at_fourth_order() {
    let reference = table1_with(IntegratorConfig {
        rtol: 1e-13,
        atol: 1e-15,
        ..Default::default()
    });
    let errors: Vec<f64> = [8, 16, 32, 64]
        .iter()
        .map(|&n| {
            let rk4 = table1_with(IntegratorConfig {
                method: IntegrationMethod::Rk4,
                rk4_steps_per_output: n,
                ..Default::default()
            });
            rate_error(&rk4, &reference)
        })
        .collect();
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        eprintln!(
            "RK4 errors {:e} -> {:e}: order {order:.3}",
            pair[0], pair[1]
        );
        assert!(
            (3.8..4.2).contains(&order),
            "observed order {order} from {errors:?}"
        );
    }
}

#[test]
fn dop853_error_follows_its_tolerance() {
    let reference = table1_with(IntegratorConfig {
        rtol: 1e-13,
        atol: 1e-15,
        ..Default::default()
    });
    let mut previous = f64::INFINITY;
    for rtol in [1e-6, 1e-8, 1e-10] {
        let run = table1_with(IntegratorConfig {
            rtol,
            atol: rtol * 1e-2,
            ..Default::default()
        });
        // Relative to the size of the transverse rates (~ 1 rad/s).
        let err = rate_error(&run, &reference);
        eprintln!(
            "DOP853 rtol {rtol:e}: error {err:e}, {} steps",
            run.stats.accepted_steps
        );
        assert!(err < 100.0 * rtol, "rtol {rtol:e}: error {err:e}");
        assert!(
            err < previous / 10.0,
            "rtol {rtol:e}: error {err:e} did not fall from {previous:e}"
        );
        previous = err;
    }
}

#[test]
fn dopri5_agrees_with_dop853() {
    let reference = table1_with(IntegratorConfig::default());
    let dopri5 = table1_with(IntegratorConfig {
        method: IntegrationMethod::Dopri5,
        rtol: 1e-10,
        atol: 1e-12,
        ..Default::default()
    });
    let err = rate_error(&dopri5, &reference);
    assert!(err < 1e-7, "Dopri5 against DOP853: {err:e}");
    assert!(dopri5.stats.accepted_steps > reference.stats.accepted_steps);
}
