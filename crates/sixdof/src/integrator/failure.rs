//! Why an integration ended early: the dynamics' own failure with its time,
//! a non-finite state the integrator found itself, or a limit of the solver.

use flight::Num;
use nalgebra::SVector;
use ode_solvers::dop_shared::IntegrationError;
use serde::Serialize;

/// A state component is NaN or infinite: found by the integrator itself (a
/// fixed-step method carried a failed evaluation into the state, or a grid
/// state is not finite), so every [`super::Dynamics::Failure`] must be able
/// to hold it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, thiserror::Error)]
#[error("the state is not finite (component {component})")]
pub struct NonFinite {
    /// Index of the first non-finite component.
    pub(crate) component: usize,
}

impl NonFinite {
    /// The first non-finite component of `y`, as the failure.
    #[inline]
    pub fn check<const N: usize>(y: &SVector<f64, N>) -> Result<(), NonFinite> {
        if y.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            // Only on failure: find which component.
            let component = y.iter().position(|v| !v.is_finite()).unwrap_or(0);
            Err(NonFinite { component })
        }
    }
}

/// Why an integration ended early; `F` is the dynamics' failure
/// ([`super::Dynamics::Failure`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IntegrationFailure<F> {
    /// The equations of motion failed or a state check stopped the run.
    #[error("at t = {:.6} s: {failure}", Num(*.t_s))]
    Dynamics {
        /// Time of the failure (s).
        t_s: f64,
        /// Why.
        failure: F,
        /// Step statistics up to then.
        stats: super::StepStats,
    },
    /// The step size became too small for the time (the solution is
    /// singular or the tolerance unreachable).
    #[error("at t = {:.6} s: step size underflow", Num(*.t_s))]
    StepSizeUnderflow {
        /// Time (s).
        t_s: f64,
    },
    /// More steps were needed than allowed.
    #[error("at t = {:.6} s: more than {max_steps} steps needed (raise sixdof.max_steps)", Num(*.t_s))]
    MaxSteps {
        /// Time (s).
        t_s: f64,
        /// The limit.
        max_steps: u32,
    },
    /// Rk4's fixed steps over the whole grid are more than allowed (checked
    /// before the first step).
    #[error(
        "rk4 needs (grid points - 1) x rk4_steps_per_output = {needed} steps, more than \
         max_steps = {max_steps} (lower rk4_steps_per_output or raise max_steps)"
    )]
    Rk4Steps {
        /// (len - 1) times the steps per output interval.
        needed: u64,
        /// The limit.
        max_steps: u32,
    },
    /// The steps ended before the last output time: a run along the steps
    /// of another run that does not reach this run's last output time (or
    /// an adaptive run whose last step missed it, which rounding cannot do).
    #[error(
        "at t = {:.6} s: the step sequence ends before the last output time (a run along the steps of another run must have its output times)",
        Num(*.t_s)
    )]
    StepsEnded {
        /// The last step's end (s).
        t_s: f64,
    },
    /// DOP853's stiffness test fired.
    #[error("at t = {:.6} s: the problem appears stiff", Num(*.t_s))]
    Stiff {
        /// Time (s).
        t_s: f64,
    },
}

impl<F> IntegrationFailure<F> {
    /// The failure of an ode_solvers solve that ended in error.
    pub(super) fn of_solver(e: IntegrationError, max_steps: u32) -> Self {
        match e {
            IntegrationError::StepSizeUnderflow { x } => {
                IntegrationFailure::StepSizeUnderflow { t_s: x }
            }
            IntegrationError::MaxNumStepReached { x, .. } => {
                IntegrationFailure::MaxSteps { t_s: x, max_steps }
            }
            IntegrationError::StiffnessDetected { x } => IntegrationFailure::Stiff { t_s: x },
        }
    }
}
