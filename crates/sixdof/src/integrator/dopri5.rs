//! Dopri5, one solve per output interval [t_k, t_k+1] ending exactly on the
//! grid point, each starting with the mean step of the one before.

use super::failure::IntegrationFailure;
use super::scaled::Scaled;
use super::{Dynamics, IntegratorConfig, Solved, StepStats};
use flight::OutputTimes;
use nalgebra::SVector;
use ode_solvers::Dopri5;
use ode_solvers::dop_shared::OutputType;

/// Dopri5, one solve per output interval, in seconds.
pub(super) fn per_interval<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &OutputTimes,
) -> Solved<N, D::Failure> {
    let mut zs = Vec::with_capacity(grid.len());
    zs.push(z0);
    let mut stats = StepStats::default();
    let mut z = z0;
    // 0 lets the solver choose the first step.
    let mut h = 0.0;
    for k in 1..grid.len() {
        let (a, b) = (grid.time(k - 1), grid.time(k));
        let used = u32::try_from(stats.accepted_steps + stats.rejected_steps).unwrap_or(u32::MAX);
        let budget = config.max_steps.saturating_sub(used);
        if budget == 0 {
            let error = Err(IntegrationFailure::MaxSteps {
                t_s: a,
                max_steps: config.max_steps,
            });
            return Solved { zs, stats, error };
        }
        let mut solver = Dopri5::from_param(
            system,
            a,
            b,
            b - a,
            z,
            config.rtol,
            config.atol,
            0.9,
            0.04,
            0.2,
            10.0,
            b - a,
            h,
            budget,
            1000,
            OutputType::Sparse,
        );
        let result = solver.integrate();
        let end = solver.y_out().last().copied();
        match result {
            Ok(s) => {
                stats.add(s);
                h = (b - a) / f64::from(s.accepted_steps.max(1));
            }
            Err(e) => {
                let error = Err(IntegrationFailure::of_solver(e, config.max_steps));
                return Solved { zs, stats, error };
            }
        }
        if system.stopped.get() {
            break;
        }
        // The solver's output ends at b: its last step is cut to land there.
        z = end.unwrap_or(z);
        zs.push(z);
    }
    Solved {
        zs,
        stats,
        error: Ok(()),
    }
}
