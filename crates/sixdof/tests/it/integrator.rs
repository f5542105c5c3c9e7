//! The integrator wrapper on test problems with known solutions: output on
//! the exact grid at the requested accuracy, and failures reported with their
//! time and reason.

use nalgebra::SVector;
use sixdof::integrator::{
    Dynamics, IntegrationFailure, IntegrationMethod, IntegratorConfig, NonFinite, integrate,
};
use sixdof::{MotionFailure, TimeGrid};

type Y2 = SVector<f64, 2>;

/// y'' = -25 y, y(0) = 1, y'(0) = 0: y = cos 5t.
struct Oscillator;

impl Dynamics<2> for Oscillator {
    type Failure = NonFinite;

    fn derivative(&self, _t: f64, y: &Y2) -> Result<Y2, NonFinite> {
        Ok(Y2::new(y[1], -25.0 * y[0]))
    }
}

/// The oscillator, whose right-hand side fails once y < `floor`.
struct FailsBelow {
    floor: f64,
}

impl Dynamics<2> for FailsBelow {
    type Failure = MotionFailure;

    fn derivative(&self, t: f64, y: &Y2) -> Result<Y2, MotionFailure> {
        if y[0] < self.floor {
            Err(MotionFailure::ZeroSpeed)
        } else {
            Ok(Oscillator.derivative(t, y)?)
        }
    }

    fn check_state(&self, _t: f64, y: &Y2) -> Result<(), MotionFailure> {
        if y[0] < self.floor {
            Err(MotionFailure::ZeroSpeed)
        } else {
            Ok(())
        }
    }
}

/// The oscillator, stopped by a state check once y < 0.
struct StopsAtZero;

impl Dynamics<2> for StopsAtZero {
    type Failure = MotionFailure;

    fn derivative(&self, t: f64, y: &Y2) -> Result<Y2, MotionFailure> {
        Ok(Oscillator.derivative(t, y)?)
    }

    fn check_state(&self, _t: f64, y: &Y2) -> Result<(), MotionFailure> {
        if y[0] < 0.0 {
            Err(MotionFailure::Tumbling {
                total_angle_deg: 91.0,
            })
        } else {
            Ok(())
        }
    }
}

/// 0 to 10 s by 0.1 s.
fn grid() -> TimeGrid {
    TimeGrid::with_len(0.0, 0.1, 101).expect("a valid grid")
}

fn max_error(config: &IntegratorConfig) -> f64 {
    let traj = integrate(config, &Oscillator, &Y2::new(1.0, 0.0), &grid()).unwrap();
    assert_eq!(traj.states.len(), grid().len());
    traj.states
        .iter()
        .enumerate()
        .map(|(k, y)| (y[0] - (5.0 * grid().time(k)).cos()).abs())
        .fold(0.0, f64::max)
}

/// ode_solvers' own dense output stays near 1e-6 here whatever the
/// tolerance; DOP853's continuous extension and Dopri5's per-interval
/// solves follow the tolerance on the grid.
#[test]
fn adaptive_methods_follow_their_tolerance_on_the_grid() {
    for method in [IntegrationMethod::Dop853, IntegrationMethod::Dopri5] {
        for rtol in [1e-6, 1e-9, 1e-12] {
            let err = max_error(&IntegratorConfig {
                method,
                rtol,
                atol: rtol,
                ..Default::default()
            });
            assert!(
                err < 10.0 * rtol,
                "{method} rtol {rtol:e}: error {err:e} over 8 periods"
            );
        }
    }
}

#[test]
fn rk4_on_its_own_grid_converges_at_fourth_order() {
    let errs: Vec<f64> = [8, 16, 32]
        .iter()
        .map(|&n| {
            max_error(&IntegratorConfig {
                method: IntegrationMethod::Rk4,
                rk4_steps_per_output: n,
                ..Default::default()
            })
        })
        .collect();
    for pair in errs.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!((3.9..4.1).contains(&order), "order {order} from {errs:?}");
    }
}

#[test]
fn a_persistent_right_hand_side_failure_is_reported_with_its_time() {
    // cos 5t falls below 0.5 at t = acos(0.5)/5 = 0.2094 s.
    for method in [
        IntegrationMethod::Dop853,
        IntegrationMethod::Dopri5,
        IntegrationMethod::Rk4,
    ] {
        let config = IntegratorConfig {
            method,
            ..Default::default()
        };
        let e = integrate(
            &config,
            &FailsBelow { floor: 0.5 },
            &Y2::new(1.0, 0.0),
            &grid(),
        )
        .unwrap_err();
        let IntegrationFailure::Dynamics { t_s, failure, .. } = e else {
            panic!("{method}: expected a dynamics failure, got {e}");
        };
        assert_eq!(failure, MotionFailure::ZeroSpeed, "{method}");
        let t_cross = 0.5f64.acos() / 5.0;
        assert!(
            t_s >= t_cross - 1e-3 && t_s < t_cross + 0.1,
            "{method}: t = {t_s}"
        );
    }
}

/// The oscillator whose right-hand side turns NaN (as a table read at a
/// state gone wrong once did) once y < 0.5, without a failure of its own.
struct NanBelowHalf;

impl Dynamics<2> for NanBelowHalf {
    type Failure = MotionFailure;

    fn derivative(&self, t: f64, y: &Y2) -> Result<Y2, MotionFailure> {
        if y[0] < 0.5 {
            Ok(Y2::repeat(f64::NAN))
        } else {
            Ok(Oscillator.derivative(t, y)?)
        }
    }
}

#[test]
fn a_non_finite_right_hand_side_is_reported_as_a_non_finite_state() {
    for method in [
        IntegrationMethod::Dop853,
        IntegrationMethod::Dopri5,
        IntegrationMethod::Rk4,
    ] {
        let config = IntegratorConfig {
            method,
            ..Default::default()
        };
        let e = integrate(&config, &NanBelowHalf, &Y2::new(1.0, 0.0), &grid()).unwrap_err();
        let IntegrationFailure::Dynamics { t_s, failure, .. } = e else {
            panic!("{method}: expected a dynamics failure, got {e}");
        };
        assert!(
            matches!(failure, MotionFailure::NonFinite(_)),
            "{method}: {failure}"
        );
        let t_cross = 0.5f64.acos() / 5.0;
        assert!(
            t_s >= t_cross - 1e-3 && t_s < t_cross + 0.1,
            "{method}: t = {t_s}"
        );
    }
}

#[test]
fn a_state_check_stops_the_run_with_its_reason() {
    let e = integrate(
        &IntegratorConfig::default(),
        &StopsAtZero,
        &Y2::new(1.0, 0.0),
        &grid(),
    )
    .unwrap_err();
    let IntegrationFailure::Dynamics {
        t_s,
        failure,
        stats,
    } = e
    else {
        panic!("expected a dynamics failure, got {e}");
    };
    assert_eq!(
        failure,
        MotionFailure::Tumbling {
            total_angle_deg: 91.0
        }
    );
    // y = cos 5t crosses zero at pi/10; the check sees the first accepted
    // step past it, within one output interval.
    let t_cross = std::f64::consts::PI / 10.0;
    assert!(t_s > t_cross && t_s <= t_cross + grid().dt_s(), "t = {t_s}");
    assert!(stats.accepted_steps > 0);
    let msg = IntegrationFailure::Dynamics {
        t_s,
        failure,
        stats,
    }
    .to_string();
    assert!(msg.starts_with("at t = 0.3"), "{msg}");
}

#[test]
fn a_single_point_grid_returns_the_initial_state() {
    let grid = TimeGrid::with_len(2.0, 0.1, 1).unwrap();
    let traj = integrate(
        &IntegratorConfig::default(),
        &Oscillator,
        &Y2::new(1.0, 0.0),
        &grid,
    )
    .unwrap();
    assert_eq!(traj.states, vec![Y2::new(1.0, 0.0)]);
}

/// A run of more than 16,000 steps (DOP853 keeps no step's state, only the
/// grid's) follows its tolerance to the end: the grid stays on the exact
/// solution cos 5t of the oscillator.
#[test]
fn a_run_of_many_thousand_steps_stays_on_the_exact_solution() {
    let grid = TimeGrid::with_len(0.0, 0.5, 4001).expect("a valid grid");
    let config = IntegratorConfig {
        rtol: 1e-12,
        atol: 1e-12,
        ..Default::default()
    };
    let traj = integrate(&config, &Oscillator, &Y2::new(1.0, 0.0), &grid).unwrap();
    assert!(
        traj.stats.accepted_steps > 2 * 8192,
        "{} steps: not a long run",
        traj.stats.accepted_steps
    );
    let err = traj
        .states
        .iter()
        .enumerate()
        .map(|(k, y)| (y[0] - (5.0 * grid.time(k)).cos()).abs())
        .fold(0.0, f64::max);
    // 320 periods: the global error grows about linearly from 1e-12 per period.
    assert!(err < 1e-8, "error {err:e}");
}
