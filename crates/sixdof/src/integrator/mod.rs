//! The project's integrator: three methods behind one small interface
//! that handles their limits in one place. DOP853, the default, is the
//! project's own (`dop853`): the step, error estimate and step-size control
//! of Hairer's `dop853.f` as ode_solvers 0.6.2 takes them, with what
//! ode_solvers cannot do (below) built in, a run taking 1.36 times its
//! right-hand sides' instructions on Table I. Dopri5 is ode_solvers'; Rk4 the classical step.
//!
//! | limit of ode_solvers 0.6.2 | how it is handled here |
//! |---|---|
//! | the right-hand side `System::system` cannot fail | [`Dynamics::derivative`] returns a `Result`. DOP853: a failed evaluation ends its step, whose error estimate is then not finite, and the step is retried with a third of its size; a rate that is not finite does the same (the error estimate is the one check per step, and only a failed step is searched for the stage at fault). Dopri5 and Rk4: the failure is recorded and the derivative handed to the solver is NaN, to the same effect. A failure that persists ends in a step-size underflow, reported with the recorded reason; one that a smaller step avoids (a trial stage that overshot) is forgotten when the next step is accepted |
//! | no events | [`Dynamics::check_state`] runs after every accepted step and stops the run with its reason (e.g. tumbling) |
//! | one scalar rtol and atol for all components | DOP853 weighs component i in its error norm by atol s_i + rtol max(\|y0_i\|, \|y1_i\|) with [`Dynamics::scales`] s_i, the norm of y_i / s_i under one tolerance; Dopri5 and Rk4 integrate the scaled state y_i / s_i (`scaled`) |
//! | the dense output of Dop853 and Dopri5 is inaccurate (it stays near 1e-6 relative whatever the tolerance, while the step end points follow it: see the test `adaptive_methods_follow_their_tolerance_on_the_grid`), its grid is built by repeated addition of dx, and every step's state is kept | DOP853 fills the grid points t_k = t0 + k dt (by multiplication) from its own continuous extension of order 7 (`dense`), evaluated only for the steps that hold a grid point, and keeps nothing else. Dopri5 integrates each output interval [t_k, t_k+1] as its own solve ending exactly on the grid point, each starting with the mean step of the one before |
//! | Dop853's nodes c12 and c13 are 0 instead of 1 | the project's DOP853 has them right; Dopri5 and Rk4 are unaffected |
//! | Rk4 stores every step, at x advanced by repeated addition, and has no step limit | the classical RK4 step is done here, one output interval at a time in units of its own step h = dt / steps_per_output from t_k = t0 + k dt, keeping only the current state; its (len - 1) steps_per_output steps count against `max_steps` |
//!
//! The state is a fixed-size `SVector<f64, N>`, so no step allocates for
//! the state; the right-hand side is the caller's and must not allocate.
//! DOP853 calls [`Dynamics::derivative_into`], which writes each stage in
//! place.
//!
//! Every limit is handled in this module and its files and nowhere else:
//!
//! | file | holds |
//! |---|---|
//! | `mod.rs` | the [`Dynamics`] trait, the [`IntegrationMethod`], the settings [`IntegratorConfig`] and their rules ([`InvalidSetting`]), [`StepStats`], the output [`GridStates`], [`integrate`] |
//! | `failure` | [`IntegrationFailure`], and [`NonFinite`], the failure the integrator finds itself |
//! | `tableau` | DOP853's coefficients and the stages each stage combines |
//! | `dop853` | DOP853: the stages, the error estimate, the controller, the run over the grid |
//! | `simd` | the width of the steps' vector arithmetic (AVX where the processor has it, the same bits) |
//! | `dense` | DOP853's continuous extension of order 7 and the grid output it fills |
//! | `replay` | DOP853 along the steps another run accepted ([`Steps::Along`]), smooth in the parameters |
//! | `scaled` | the ode_solvers system of the scaled state (Dopri5, Rk4), which records failures and runs the state checks |
//! | `dopri5` | Dopri5, one solve per output interval |
//! | `rk4` | the fixed-step RK4 |
//!
//! The integrator is generic: it knows nothing of the rigid body. A
//! [`Dynamics`] brings its own failure type ([`Dynamics::Failure`]), which
//! must also be able to hold a [`NonFinite`] state.

use flight::{Num, OutputTimes, TimeGrid};
use nalgebra::SVector;
use ode_solvers::dop_shared::Stats;
use serde::{Deserialize, Serialize};
use std::fmt;

mod dense;
mod dop853;
mod dopri5;
mod failure;
mod replay;
mod rk4;
mod scaled;
mod simd;
mod tableau;

pub use failure::{IntegrationFailure, NonFinite};

/// A system of ordinary differential equations y' = f(t, y) that can fail.
///
/// With [`IntegrationMethod::Dop853`] f must not depend on t explicitly (see the module
/// docs: a node of ode_solvers 0.6.2's tableau is wrong).
pub trait Dynamics<const N: usize> {
    /// Why f could not be evaluated or the run continued. It holds the
    /// integrator's own [`NonFinite`] too (a non-finite state it finds).
    type Failure: From<NonFinite> + Copy + fmt::Debug + fmt::Display;

    /// The derivative f(t, y). Must not allocate.
    fn derivative(&self, t: f64, y: &SVector<f64, N>) -> Result<SVector<f64, N>, Self::Failure>;

    /// f(t, y) written into `dy`: what DOP853 calls, straight into its
    /// stage. Defaults to [`Self::derivative`]; a right-hand side written in
    /// place saves a copy of the state per evaluation (the rigid body's is).
    #[inline(always)]
    fn derivative_into(
        &self,
        t: f64,
        y: &SVector<f64, N>,
        dy: &mut SVector<f64, N>,
    ) -> Result<(), Self::Failure> {
        *dy = self.derivative(t, y)?;
        Ok(())
    }

    /// Checks an accepted state; an error stops the run. It should reject
    /// every state at which [`Self::derivative`] fails, so that a failure at
    /// the end of an accepted step is reported with its reason. Defaults to
    /// a finiteness check.
    fn check_state(&self, _t: f64, y: &SVector<f64, N>) -> Result<(), Self::Failure> {
        NonFinite::check(y).map_err(Into::into)
    }

    /// Characteristic size of each component, for the error control (see the
    /// module docs). Defaults to 1.
    fn scales(&self, _y0: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::repeat(1.0)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum IntegrationMethod {
    /// Dormand-Prince 8(5,3), adaptive, dense output of order 7.
    #[default]
    Dop853,
    /// Dormand-Prince 5(4), adaptive, dense output of order 4.
    Dopri5,
    /// Classical fourth-order Runge-Kutta with a fixed step.
    Rk4,
}

impl fmt::Display for IntegrationMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            IntegrationMethod::Dop853 => "dop853",
            IntegrationMethod::Dopri5 => "dopri5",
            IntegrationMethod::Rk4 => "rk4",
        })
    }
}

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntegratorConfig {
    /// IntegrationMethod.
    pub method: IntegrationMethod,
    /// Relative tolerance (adaptive methods).
    pub rtol: f64,
    /// Absolute tolerance on the scaled state (adaptive methods).
    pub atol: f64,
    /// Most steps before giving up, 1 to [`MAX_STEPS`] (Rk4: checked
    /// before the first step, and before its grid's buffer is allocated).
    pub max_steps: u32,
    /// Rk4 steps per output interval dt, 1 to 1000000.
    pub rk4_steps_per_output: u32,
}

impl Default for IntegratorConfig {
    fn default() -> Self {
        Self {
            method: IntegrationMethod::Dop853,
            rtol: 1e-10,
            atol: 1e-10,
            max_steps: 100_000,
            rk4_steps_per_output: 16,
        }
    }
}

/// The smallest relative tolerance accepted: a few hundred rounding errors,
/// below which the step-size control of DOP853 only chases rounding noise.
pub(crate) const RTOL_MIN: f64 = 1e-14;

/// The most Rk4 steps per output interval accepted.
pub(crate) const RK4_STEPS_PER_OUTPUT_MAX: u32 = 1_000_000;

/// The largest step budget `max_steps` accepted: ten million steps, about
/// ten seconds of DOP853 on the development machine (a run is a few hundred
/// steps; the default budget is 100000), so that no setting lets one run
/// take hours.
pub const MAX_STEPS: u32 = 10_000_000;

/// A setting of [`IntegratorConfig`] that has a rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Setting {
    /// [`IntegratorConfig::rtol`].
    Rtol,
    /// [`IntegratorConfig::atol`].
    Atol,
    /// [`IntegratorConfig::max_steps`].
    MaxSteps,
    /// [`IntegratorConfig::rk4_steps_per_output`].
    Rk4StepsPerOutput,
}

impl fmt::Display for Setting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Setting::Rtol => "rtol",
            Setting::Atol => "atol",
            Setting::MaxSteps => "max_steps",
            Setting::Rk4StepsPerOutput => "rk4_steps_per_output",
        })
    }
}

/// An integrator setting that breaks its rule.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{setting} must be {rule}, got {}", Num(*.value))]
pub struct InvalidSetting {
    pub(crate) setting: Setting,
    /// The rule, phrased to follow "must be".
    pub(crate) rule: &'static str,
    /// The offending value.
    pub(crate) value: f64,
}

impl IntegratorConfig {
    /// Checks the settings: rtol in [1e-14, 0.1], atol in (0, 1],
    /// max_steps in 1 ..= [`MAX_STEPS`], rk4_steps_per_output in 1 ..= 1e6.
    pub fn validate(&self) -> Result<(), InvalidSetting> {
        let invalid = |setting, rule, value| {
            Err(InvalidSetting {
                setting,
                rule,
                value,
            })
        };
        if !(self.rtol.is_finite() && (RTOL_MIN..=0.1).contains(&self.rtol)) {
            return invalid(Setting::Rtol, "between 1e-14 and 0.1", self.rtol);
        }
        if !(self.atol.is_finite() && self.atol > 0.0 && self.atol <= 1.0) {
            return invalid(Setting::Atol, "> 0 and <= 1", self.atol);
        }
        if !(1..=MAX_STEPS).contains(&self.max_steps) {
            return invalid(
                Setting::MaxSteps,
                "between 1 and 10000000 (sixdof::MAX_STEPS)",
                f64::from(self.max_steps),
            );
        }
        if !(1..=RK4_STEPS_PER_OUTPUT_MAX).contains(&self.rk4_steps_per_output) {
            return invalid(
                Setting::Rk4StepsPerOutput,
                "between 1 and 1000000",
                f64::from(self.rk4_steps_per_output),
            );
        }
        Ok(())
    }
}

/// Right-hand-side evaluations and steps taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct StepStats {
    /// Right-hand-side evaluations.
    pub rhs_evals: u64,
    pub accepted_steps: u64,
    pub rejected_steps: u64,
}

impl StepStats {
    /// Adds the statistics of one ode_solvers solve.
    fn add(&mut self, s: Stats) {
        self.rhs_evals += u64::from(s.num_eval);
        self.accepted_steps += u64::from(s.accepted_steps);
        self.rejected_steps += u64::from(s.rejected_steps);
    }
}

/// The states on the output grid.
#[derive(Debug, Clone, PartialEq)]
pub struct GridStates<const N: usize> {
    pub grid: TimeGrid,
    /// One state per grid point.
    pub states: Vec<SVector<f64, N>>,
    /// Step statistics.
    pub stats: StepStats,
}

/// The states at a run's output times ([`integrate_on`]).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct OutputStates<const N: usize> {
    /// One state per output time.
    pub(crate) states: Vec<SVector<f64, N>>,
    /// Step statistics.
    pub(crate) stats: StepStats,
    /// The steps taken, when [`Steps::Record`] asked for them.
    pub(crate) steps: Option<StepSequence>,
}

/// The steps a DOP853 run accepted: each step's end time (s), in order.
/// Runs along it ([`Steps::Along`]) take exactly these steps, so that they
/// are smooth functions of their parameters (see `replay`).
#[derive(Debug, Clone, PartialEq)]
pub struct StepSequence {
    ends_s: Vec<f64>,
}

impl StepSequence {
    /// The number of steps.
    pub fn len(&self) -> usize {
        self.ends_s.len()
    }

    /// Whether it has no step.
    pub fn is_empty(&self) -> bool {
        self.ends_s.is_empty()
    }
}

/// How a run chooses its steps. Only DOP853 records its steps or runs
/// along given ones; Dopri5 and Rk4 choose theirs as always (Rk4's are
/// fixed anyway) and record none.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Steps<'a> {
    /// Adaptive, by the error control.
    #[default]
    Adaptive,
    /// Adaptive, and the accepted steps are kept.
    Record,
    /// Along the steps of another run, without error control.
    Along(&'a StepSequence),
}

/// Integrates `dynamics` from `y0` at `grid.t0_s()` over `grid`.
///
/// Returns the state at every grid point, or the reason and time of the
/// failure that ended the run.
pub fn integrate<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    dynamics: &D,
    y0: &SVector<f64, N>,
    grid: &TimeGrid,
) -> Result<GridStates<N>, IntegrationFailure<D::Failure>> {
    let OutputStates { states, stats, .. } = integrate_on(
        config,
        dynamics,
        y0,
        &OutputTimes::Grid(*grid),
        Steps::Adaptive,
    )?;
    Ok(GridStates {
        grid: *grid,
        states,
        stats,
    })
}

/// Integrates `dynamics` from `y0` at the first of `times` and returns the
/// state at each of them (DOP853 from its continuous extension, Dopri5
/// ending a solve on each, Rk4 in `rk4_steps_per_output` steps of each
/// interval), with the step statistics, or the reason and time of the
/// failure that ended the run. `steps` says how DOP853 chooses its steps.
pub(crate) fn integrate_on<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    dynamics: &D,
    y0: &SVector<f64, N>,
    grid: &OutputTimes,
    steps: Steps<'_>,
) -> Result<OutputStates<N>, IntegrationFailure<D::Failure>> {
    if let Err(failure) = dynamics.check_state(grid.t0_s(), y0) {
        return Err(IntegrationFailure::Dynamics {
            t_s: grid.t0_s(),
            failure,
            stats: StepStats::default(),
        });
    }
    let scale = dynamics.scales(y0);
    let mut recorded_steps = None;
    // The failure a scaled method recorded: the reason for a state that is
    // not finite.
    let mut reason = None;
    let solved = match config.method {
        IntegrationMethod::Dop853 => match steps {
            Steps::Along(sequence) => {
                replay::along(config, dynamics, &scale, *y0, grid, &sequence.ends_s)
            }
            Steps::Adaptive | Steps::Record => {
                let (solved, ends_s) = dop853::adaptive(
                    config,
                    dynamics,
                    &scale,
                    *y0,
                    grid,
                    (steps, simd::Width::Widest),
                );
                recorded_steps = ends_s.map(|ends_s| StepSequence { ends_s });
                solved
            }
        },
        IntegrationMethod::Dopri5 => {
            let (solved, recorded) =
                scaled::solve(dynamics, &scale, y0, (0.0, 1.0), |system, z0| {
                    dopri5::per_interval(config, system, z0, grid)
                });
            reason = recorded;
            solved
        }
        IntegrationMethod::Rk4 => {
            let n = config.rk4_steps_per_output.max(1);
            // A list's first interval sets the unit; rk4 takes each
            // interval's own.
            let unit = grid.uniform_dt_s().unwrap_or_else(|| first_interval(grid)) / f64::from(n);
            let (solved, recorded) =
                scaled::solve(dynamics, &scale, y0, (grid.t0_s(), unit), |system, z0| {
                    rk4::fixed_step(config, system, z0, grid)
                });
            reason = recorded;
            solved
        }
    };
    let Solved {
        zs: states,
        stats,
        error,
    } = solved;
    error?;
    if let Some((k, component)) = states
        .iter()
        .enumerate()
        .find_map(|(k, y)| y.iter().position(|v| !v.is_finite()).map(|c| (k, c)))
    {
        return Err(IntegrationFailure::Dynamics {
            t_s: grid.time(k),
            failure: reason.unwrap_or_else(|| NonFinite { component }.into()),
            stats,
        });
    }
    debug_assert_eq!(states.len(), grid.len());
    Ok(OutputStates {
        states,
        stats,
        steps: recorded_steps,
    })
}

/// The first interval of output times (1 for a single time, which no step
/// uses).
fn first_interval(times: &OutputTimes) -> f64 {
    if times.len() > 1 {
        times.time(1) - times.time(0)
    } else {
        1.0
    }
}

/// The states reached, the statistics, and how the solver ended.
struct Solved<const N: usize, F> {
    zs: Vec<SVector<f64, N>>,
    stats: StepStats,
    error: Result<(), IntegrationFailure<F>>,
}
