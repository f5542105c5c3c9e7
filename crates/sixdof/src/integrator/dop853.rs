//! Dop853 as one solve over the whole output grid, with step-end output,
//! the grid points filled from DOP853's continuous extension (see
//! [`super::dense`]) and the solve cut into pieces of at most
//! [`dense::STEPS_PER_SOLVE`] steps (ode_solvers keeps every step's state).

use super::dense::{self, GridOutput};
use super::failure::IntegrationFailure;
use super::scaled::Scaled;
use super::{Dynamics, IntegratorConfig, Solved, StepStats};
use flight::OutputTimes;
use nalgebra::SVector;
use ode_solvers::Dop853;
use ode_solvers::dop_shared::OutputType;
use std::cell::RefCell;

/// Dop853 as one solve over the whole grid (in pieces of at most
/// [`dense::STEPS_PER_SOLVE`] steps), the grid points filled from DOP853's
/// continuous extension after each accepted step (see [`dense`]), in
/// seconds.
pub(super) fn single_solve<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &OutputTimes,
    output: &RefCell<GridOutput<N>>,
) -> Solved<N, D::Failure> {
    let mut stats = StepStats::default();
    let t0 = grid.t0_s();
    let t_end = grid.time(grid.len() - 1);
    if grid.len() == 1 {
        return Solved {
            zs: vec![z0],
            stats,
            error: Ok(()),
        };
    }
    let rate0 = match system.rate(t0, &z0) {
        Ok(rate) => rate,
        Err(failure) => {
            let error = Err(IntegrationFailure::Dynamics {
                t_s: t0,
                failure,
                stats,
            });
            return Solved {
                zs: vec![z0],
                stats,
                error,
            };
        }
    };
    stats.rhs_evals += 1;
    output.borrow_mut().start(rate0);
    // 0 lets the solver choose the first step.
    let mut h = 0.0;
    let error = loop {
        let (t, z) = output.borrow().last();
        let used = u32::try_from(stats.accepted_steps + stats.rejected_steps).unwrap_or(u32::MAX);
        let budget = config.max_steps.saturating_sub(used);
        if budget == 0 {
            break Err(IntegrationFailure::MaxSteps {
                t_s: t,
                max_steps: config.max_steps,
            });
        }
        let mut solver = Dop853::from_param(
            system,
            t,
            t_end,
            t_end - t,
            z,
            config.rtol,
            config.atol,
            0.9,
            0.0,
            0.333,
            6.0,
            t_end - t,
            h,
            budget,
            1000,
            OutputType::Sparse,
        );
        match solver.integrate() {
            Ok(s) => stats.add(s),
            Err(e) => break Err(IntegrationFailure::of_solver(e, config.max_steps)),
        }
        if system.stopped.get() {
            break Ok(());
        }
        let (t_last, _) = output.borrow().last();
        if system.stage_order.get() {
            break Err(IntegrationFailure::SolverStages { t_s: t_last });
        }
        let mut out = output.borrow_mut();
        if out.complete() {
            break Ok(());
        }
        if out.steps_in_solve < dense::STEPS_PER_SOLVE {
            // The solver ended at t_end without the output reaching it: the
            // end was more than rounding away from the grid's last point.
            break Err(IntegrationFailure::SolverStages { t_s: t_last });
        }
        // The piece's step limit: go on from its end with its last step.
        out.steps_in_solve = 0;
        h = out.last_h;
    };
    let mut out = output.borrow_mut();
    stats.rhs_evals += out.extra_evals;
    let zs = std::mem::take(&mut out.zs);
    let error = error.map_err(|e| match e {
        IntegrationFailure::Dynamics { t_s, failure, .. } => IntegrationFailure::Dynamics {
            t_s,
            failure,
            stats,
        },
        other => other,
    });
    Solved { zs, stats, error }
}
