//! The project's integrator: ode_solvers behind one small interface that
//! handles its limits in one place.
//!
//! | ode_solvers limit | how it is handled here |
//! |---|---|
//! | the right-hand side `System::system` cannot fail | [`Dynamics::derivative`] returns a `Result`; a failure is recorded with its time, and the derivative handed to the solver is NaN, so the adaptive methods reject the step and retry with a third of the step. A failure that persists ends in a step-size underflow, reported with the recorded reason; one that a smaller step avoids (a trial stage that overshot) is forgotten when the next step is accepted |
//! | no events | [`Dynamics::check_state`] runs after every accepted step (through `solout`) and stops the run with its reason (e.g. tumbling) |
//! | one scalar rtol and atol for all components | the solver integrates the scaled state y_i / s_i with [`Dynamics::scales`] s_i, so the error of component i is held to about atol s_i + rtol \|y_i\| |
//! | the dense output of Dop853 and Dopri5 is inaccurate (in ode_solvers 0.6.2 it stays near 1e-6 relative whatever the tolerance, while the step end points follow it: see the test `adaptive_methods_follow_their_tolerance_on_the_grid`), and its grid is built by repeated addition of dx | Dop853 runs as one solve over the whole grid with step-end output, and the grid points t_k = t0 + k dt (by multiplication) are filled from DOP853's own continuous extension of order 7, rebuilt in `dense` from the stages the solver evaluates (they pass through the right-hand side here) and three more evaluations, for the steps that hold a grid point only; a run is solved in pieces of at most 8192 steps, since ode_solvers keeps every step's state. Dopri5 integrates each output interval [t_k, t_k+1] as its own solve ending exactly on the grid point, each starting with the mean step of the one before |
//! | Dop853's nodes c12 and c13 are 0 instead of 1 in ode_solvers 0.6.2, so a right-hand side that depends on t explicitly is evaluated at the wrong time in stage 12 | the rigid body's equations are autonomous (flat earth, steady atmosphere): their derivative ignores t, which the solver passes only to stages; a non-autonomous [`Dynamics`] should use Dopri5 or Rk4 |
//! | Rk4 stores every step, at x advanced by repeated addition, and has no step limit | the classical RK4 step is done here, one output interval at a time in units of its own step h = dt / steps_per_output from t_k = t0 + k dt, keeping only the current state; its (len - 1) steps_per_output steps count against `max_steps` |
//!
//! The state is a fixed-size `SVector<f64, N>`, so no step allocates for
//! the state; the right-hand side is the caller's and must not allocate.
//!
//! Every limit of ode_solvers is handled in this module and its files and
//! nowhere else, as the table above says:
//!
//! | file | holds |
//! |---|---|
//! | `mod.rs` | the [`Dynamics`] trait, the [`IntegrationMethod`], the settings [`IntegratorConfig`] and their rules ([`InvalidSetting`]), [`StepStats`], the output [`GridStates`], [`integrate`] |
//! | `failure` | [`IntegrationFailure`], and [`NonFinite`], the failure the integrator finds itself |
//! | `scaled` | the ode_solvers system of the scaled state, which records failures and runs the state checks |
//! | `dop853` | Dop853 as one solve over the grid, filled from `dense` |
//! | `dense` | DOP853's continuous extension of order 7 |
//! | `dopri5` | Dopri5, one solve per output interval |
//! | `replay` | DOP853 along the steps another run accepted ([`Steps::Along`]), smooth in the parameters |
//! | `rk4` | the fixed-step RK4 |
//!
//! The integrator is generic: it knows nothing of the rigid body. A
//! [`Dynamics`] brings its own failure type ([`Dynamics::Failure`]), which
//! must also be able to hold a [`NonFinite`] state.

use flight::{Num, OutputTimes, TimeGrid};
use nalgebra::SVector;
use ode_solvers::dop_shared::Stats;
use serde::{Deserialize, Serialize};
use std::cell::{Cell, RefCell};
use std::fmt;

mod dense;
mod dop853;
mod dopri5;
mod failure;
mod replay;
mod rk4;
mod scaled;

use dense::GridOutput;
pub use failure::{IntegrationFailure, NonFinite};
use scaled::Scaled;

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
    let failure = Cell::new(None);
    let stopped = Cell::new(false);
    let stage_order = Cell::new(false);
    let z0 = y0.component_div(&scale);
    let system = |t0: f64, time_unit: f64, output| Scaled {
        dynamics,
        t0,
        time_unit,
        scale,
        rate_factor: scale.map(|s| time_unit / s),
        failure: &failure,
        stopped: &stopped,
        output,
        stage_order: &stage_order,
    };
    let mut recorded_steps = None;
    let solved = match config.method {
        IntegrationMethod::Dop853 => {
            let mut out = GridOutput::new(grid, z0);
            if steps == Steps::Record {
                out.record = Some(Vec::new());
            }
            let output = RefCell::new(out);
            let system = system(0.0, 1.0, Some(&output));
            let solved = match steps {
                Steps::Along(sequence) => {
                    replay::along(system, z0, grid, &output, &sequence.ends_s)
                }
                Steps::Adaptive | Steps::Record => {
                    dop853::single_solve(config, system, z0, grid, &output)
                }
            };
            recorded_steps = output
                .borrow_mut()
                .record
                .take()
                .map(|ends_s| StepSequence { ends_s });
            solved
        }
        IntegrationMethod::Dopri5 => dopri5::per_interval(config, system(0.0, 1.0, None), z0, grid),
        IntegrationMethod::Rk4 => {
            let n = config.rk4_steps_per_output.max(1);
            rk4::fixed_step(
                config,
                // A list's first interval sets the unit; rk4 takes each
                // interval's own.
                system(
                    grid.t0_s(),
                    grid.uniform_dt_s().unwrap_or_else(|| first_interval(grid)) / f64::from(n),
                    None,
                ),
                z0,
                grid,
            )
        }
    };
    let recorded = failure.get();
    let stats = solved.stats;
    if let Err(e) = solved.error {
        // A failure recorded by the right-hand side explains an underflow.
        return Err(match recorded {
            Some((t_s, failure)) => IntegrationFailure::Dynamics {
                t_s,
                failure,
                stats,
            },
            None => e,
        });
    }
    if let (true, Some((t_s, failure))) = (stopped.get(), recorded) {
        return Err(IntegrationFailure::Dynamics {
            t_s,
            failure,
            stats,
        });
    }
    let states: Vec<SVector<f64, N>> = solved.zs.iter().map(|z| z.component_mul(&scale)).collect();
    if let Some((k, component)) = states
        .iter()
        .enumerate()
        .find_map(|(k, y)| y.iter().position(|v| !v.is_finite()).map(|c| (k, c)))
    {
        return Err(IntegrationFailure::Dynamics {
            t_s: grid.time(k),
            failure: recorded.map_or_else(|| NonFinite { component }.into(), |(_, f)| f),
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

/// The scaled states reached, the statistics, and how the solver ended.
struct Solved<const N: usize, F> {
    zs: Vec<SVector<f64, N>>,
    stats: StepStats,
    error: Result<(), IntegrationFailure<F>>,
}
