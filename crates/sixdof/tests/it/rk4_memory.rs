//! Rk4 keeps only the current state: its memory does not grow with its
//! number of steps, and `max_steps` bounds its work. The largest single
//! allocation is recorded with the binary's global allocator, on the thread
//! under test only ([`crate::allocations`]).

use crate::allocations;
use nalgebra::SVector;
use sixdof::integrator::{
    Dynamics, IntegrationFailure, IntegrationMethod, IntegratorConfig, NonFinite, integrate,
};
use sixdof::{SixdofError, TimeGrid};

type Y2 = SVector<f64, 2>;

/// y'' = -y.
struct Oscillator;

impl Dynamics<2> for Oscillator {
    type Failure = NonFinite;

    fn derivative(&self, _t: f64, y: &Y2) -> Result<Y2, NonFinite> {
        Ok(Y2::new(y[1], -y[0]))
    }
}

fn rk4(steps_per_output: u32, max_steps: u32) -> IntegratorConfig {
    IntegratorConfig {
        method: IntegrationMethod::Rk4,
        rk4_steps_per_output: steps_per_output,
        max_steps,
        ..Default::default()
    }
}

/// One test, whose allocations are measured on its own thread.
#[test]
fn rk4_honours_max_steps_without_allocating() {
    // 100 intervals of 1e6 steps against a limit of 1e5: refused before
    // the first step (the old Rk4 stored all 1e8 steps, 1.6 GB).
    let grid = TimeGrid::with_len(0.0, 0.1, 101).unwrap();
    let (e, measured) = allocations::measure(|| {
        integrate(
            &rk4(1_000_000, 100_000),
            &Oscillator,
            &Y2::new(1.0, 0.0),
            &grid,
        )
    });
    let e = e.unwrap_err();
    assert_eq!(
        e,
        IntegrationFailure::Rk4Steps {
            needed: 100_000_000,
            max_steps: 100_000
        }
    );
    assert!(measured.largest < 64 * 1024);

    // 4e5 steps that are allowed: only the grid's states are stored (the
    // old Rk4 stored 4e5 states and times, 10 MB).
    let grid = TimeGrid::with_len(0.0, 0.5, 3).unwrap();
    let (traj, measured) = allocations::measure(|| {
        integrate(
            &rk4(200_000, 400_000),
            &Oscillator,
            &Y2::new(1.0, 0.0),
            &grid,
        )
    });
    let traj = traj.unwrap();
    assert!(measured.largest < 64 * 1024);
    assert_eq!(traj.stats.accepted_steps, 400_000);
    assert!((traj.states[2][0] - 1f64.cos()).abs() < 1e-9);

    // One step more than allowed.
    assert!(matches!(
        integrate(
            &rk4(200_000, 399_999),
            &Oscillator,
            &Y2::new(1.0, 0.0),
            &grid
        ),
        Err(IntegrationFailure::Rk4Steps {
            needed: 400_000,
            max_steps: 399_999
        })
    ));

    // The setting itself is bounded.
    assert!(matches!(
        rk4(1_000_001, 100).validate().map_err(SixdofError::from),
        Err(SixdofError::Input(flight::InputError::Invalid {
            quantity: flight::Quantity::Rk4StepsPerOutput,
            ..
        }))
    ));
    assert_eq!(
        rk4(u32::MAX, 100).validate().unwrap_err().to_string(),
        "rk4_steps_per_output must be between 1 and 1000000, got 4294967295"
    );
    assert!(rk4(1_000_000, 100).validate().is_ok());
}
