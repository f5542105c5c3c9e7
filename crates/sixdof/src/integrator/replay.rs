//! DOP853 along a given sequence of steps, without error control: the
//! steps an adaptive run of nearby parameters accepted (its
//! [`super::StepSequence`]), taken again with the same Runge-Kutta formula
//! and the same continuous extension ([`super::dense`]).
//!
//! An adaptive integrator's step sequence changes with the parameters in
//! jumps (a step rejected or not), so its solution is a function of the
//! parameters with noise at the level of its tolerance and, where the
//! right-hand side is only C1 (a deck's PCHIP at every tabulated angle, its
//! linear Mach interpolation, the end of a table), far above it: the
//! solution jumps each time a node falls into another step. Along one fixed
//! sequence the solution is a smooth function of the parameters, so a
//! difference quotient of two runs on it is the derivative of the
//! discretised solution to rounding (Bock's internal numerical
//! differentiation), whatever the right-hand side's smoothness. The
//! sequence is that of an adaptive run near by: a run on it is as accurate
//! as that run for parameters close to its own.
//!
//! The step is the adaptive run's ([`super::dop853::Stepper`]), its error
//! estimate unused.

use super::dense::GridOutput;
use super::dop853::{Attempt, Stepper, accept};
use super::failure::{IntegrationFailure, NonFinite};
use super::{Dynamics, IntegratorConfig, Solved};
use flight::OutputTimes;
use nalgebra::SVector;

/// DOP853 from `y0` at the grid's first time along the step ends `ends`,
/// filling the grid from the continuous extension after each step. A
/// failed evaluation or state check ends the run with its reason (no step
/// is retried); steps that end before the grid's last time leave the rest
/// of it unfilled, which is an error.
pub(super) fn along<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    dynamics: &D,
    scale: &SVector<f64, N>,
    y0: SVector<f64, N>,
    grid: &OutputTimes,
    ends: &[f64],
) -> Solved<N, D::Failure> {
    let mut output = GridOutput::new(grid, y0, false);
    let mut st = Stepper::new(config, dynamics, scale);
    let error = run(&mut st, y0, grid, &mut output, ends);
    output.finish(st.stats, error)
}

fn run<D: Dynamics<N>, const N: usize>(
    st: &mut Stepper<'_, D, N>,
    y0: SVector<f64, N>,
    grid: &OutputTimes,
    output: &mut GridOutput<N>,
    ends: &[f64],
) -> Result<(), IntegrationFailure<D::Failure>> {
    if grid.len() == 1 {
        return Ok(());
    }
    let failed = |st: &mut Stepper<'_, D, N>| {
        let (t_s, failure) = st.recorded();
        IntegrationFailure::Dynamics {
            t_s,
            failure,
            stats: st.stats,
        }
    };
    let (mut t, mut y) = (grid.t0_s(), y0);
    st.rate(0, t, &y).ok_or_else(|| failed(st))?;
    let t0 = t;
    for &t1 in ends.iter().skip_while(|&&e| e <= t0) {
        let h = t1 - t;
        let Attempt { y1, err } = st.attempt(t, &y, h);
        st.stats.accepted_steps += 1;
        if !err.is_finite() {
            st.record_non_finite(t, h);
        }
        if st.failure.is_some() {
            // No smaller step is tried: the run along these steps fails.
            return Err(failed(st));
        }
        if let Err(failure) = st.dynamics().check_state(t1, &y1) {
            return Err(IntegrationFailure::Dynamics {
                t_s: t1,
                failure,
                stats: st.stats,
            });
        }
        st.rate(12, t1, &y1).ok_or_else(|| failed(st))?;
        if let Err(e) = NonFinite::check(&st.k[12]) {
            return Err(IntegrationFailure::Dynamics {
                t_s: t1,
                failure: e.into(),
                stats: st.stats,
            });
        }
        accept(st, output, (t, &y), (t1, &y1))?;
        if output.complete() {
            return Ok(());
        }
        (t, y) = (t1, y1);
        st.k[0] = st.k[12];
    }
    Err(IntegrationFailure::StepsEnded { t_s: t })
}
