//! The classical fourth-order Runge-Kutta method with a fixed step, done
//! here rather than by ode_solvers (whose Rk4 stores every step, at times
//! advanced by repeated addition, and has no step limit).

use super::failure::IntegrationFailure;
use super::scaled::Scaled;
use super::{Dynamics, IntegratorConfig, Solved, StepStats};
use flight::OutputTimes;
use nalgebra::SVector;
use ode_solvers::dop_shared::System;

/// Classical RK4, one output interval at a time, in units of its step
/// h = dt / n from the interval's start t_k (so the stage times within an
/// interval are exact, and each interval starts at t_k = t0 + k dt by
/// multiplication; at a list of times, h is each interval's own 1/n). Only the current state is kept; the
/// (len - 1) n steps are checked against `max_steps` before the first.
pub(super) fn fixed_step<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &OutputTimes,
) -> Solved<N, D::Failure> {
    let n = config.rk4_steps_per_output.max(1);
    let stats = StepStats::default();
    let steps = (grid.len() as u64 - 1) * u64::from(n);
    // The budget before the grid's buffer: a run it refuses allocates
    // nothing for its grid.
    if steps > u64::from(config.max_steps) {
        let error = Err(IntegrationFailure::Rk4Steps {
            needed: steps,
            max_steps: config.max_steps,
        });
        return Solved {
            zs: vec![z0],
            stats,
            error,
        };
    }
    let mut stats = stats;
    let mut zs = Vec::with_capacity(grid.len());
    zs.push(z0);
    let mut z = z0;
    let (mut k1, mut k2, mut k3, mut k4) = (
        SVector::zeros(),
        SVector::zeros(),
        SVector::zeros(),
        SVector::zeros(),
    );
    for k in 1..grid.len() {
        let mut interval = system;
        interval.t0 = grid.time(k - 1);
        if grid.uniform_dt_s().is_none() {
            // A list's intervals differ: the step is this interval's 1/n.
            interval.time_unit = (grid.time(k) - interval.t0) / f64::from(n);
            interval.rate_factor = system.scale.map(|s| interval.time_unit / s);
        }
        for i in 0..n {
            let tau = f64::from(i);
            interval.system(tau, &z, &mut k1);
            interval.system(tau + 0.5, &(z + k1 * 0.5), &mut k2);
            interval.system(tau + 0.5, &(z + k2 * 0.5), &mut k3);
            interval.system(tau + 1.0, &(z + k3), &mut k4);
            z += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (1.0 / 6.0);
            stats.rhs_evals += 4;
            stats.accepted_steps += 1;
            if interval.solout(tau + 1.0, &z, &k1) {
                return Solved {
                    zs,
                    stats,
                    error: Ok(()),
                };
            }
        }
        zs.push(z);
    }
    Solved {
        zs,
        stats,
        error: Ok(()),
    }
}
