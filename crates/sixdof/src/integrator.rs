//! The project's integrator: ode_solvers behind one small interface that
//! handles its limits in one place.
//!
//! | ode_solvers limit | how it is handled here |
//! |---|---|
//! | the right-hand side `System::system` cannot fail | [`Dynamics::derivative`] returns a `Result`; a failure is recorded with its time, and the derivative handed to the solver is NaN, so the adaptive methods reject the step and retry with a third of the step. A failure that persists ends in a step-size underflow, reported with the recorded reason; one that a smaller step avoids (a trial stage that overshot) is forgotten when the next step is accepted |
//! | no events | [`Dynamics::check_state`] runs after every accepted step (through `solout`) and stops the run with its reason (e.g. tumbling) |
//! | one scalar rtol and atol for all components | the solver integrates the scaled state y_i / s_i with [`Dynamics::scales`] s_i, so the error of component i is held to about atol s_i + rtol \|y_i\| |
//! | the dense output of Dop853 and Dopri5 is inaccurate (in ode_solvers 0.6.2 it stays near 1e-6 relative whatever the tolerance, while the step end points follow it: see the test `adaptive_methods_follow_their_tolerance_on_the_grid`), and its grid is built by repeated addition of dx | Dop853 runs as one solve over the whole grid with step-end output, and the grid points t_k = t0 + k dt (by multiplication) are filled from DOP853's own continuous extension of order 7, rebuilt in [`dense`] from the stages the solver evaluates (they pass through the right-hand side here) and three more evaluations, for the steps that hold a grid point only; a run is solved in pieces of at most 8192 steps, since ode_solvers keeps every step's state. Dopri5 integrates each output interval [t_k, t_k+1] as its own solve ending exactly on the grid point, each starting with the mean step of the one before |
//! | Dop853's nodes c12 and c13 are 0 instead of 1 in ode_solvers 0.6.2, so a right-hand side that depends on t explicitly is evaluated at the wrong time in stage 12 | the rigid body's equations are autonomous (flat earth, steady atmosphere): their derivative ignores t, which the solver passes only to stages; a non-autonomous [`Dynamics`] should use Dopri5 or Rk4 |
//! | Rk4 stores every step, at x advanced by repeated addition, and has no step limit | the classical RK4 step is done here, one output interval at a time in units of its own step h = dt / steps_per_output from t_k = t0 + k dt, keeping only the current state; its (len - 1) steps_per_output steps count against `max_steps` |
//!
//! The state is a fixed-size `SVector<f64, N>`, so no step allocates for
//! the state; the right-hand side is the caller's and must not allocate.
//!
//! (Over 500 lines, on purpose: every limit of ode_solvers is handled here
//! and nowhere else, as the table above says; split, the workarounds would be
//! spread over files.)

use flight::atmosphere::AtmosphereError;
use flight::{Num, TimeGrid};
use nalgebra::SVector;
use ode_solvers::dop_shared::{IntegrationError, OutputType, Stats, System};
use ode_solvers::{Dop853, Dopri5};
use serde::{Deserialize, Serialize};
use std::cell::{Cell, RefCell};

mod dense;
use dense::{GridOutput, Stop};
use std::fmt;

/// Why the equations of motion could not be evaluated or continued.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
pub enum Failure {
    /// A state component is NaN or infinite.
    #[error("the state is not finite (component {component})")]
    NonFinite {
        /// Index of the first non-finite component.
        component: usize,
    },
    /// The total angle of attack passed 90 degrees.
    #[error("the body tumbled: total angle of attack {total_angle_deg:.3} deg > 90 deg")]
    Tumbling {
        /// The total angle when detected (deg).
        total_angle_deg: f64,
    },
    /// The air speed is zero.
    #[error("the air speed is zero")]
    ZeroSpeed,
    /// The altitude left the range of the atmosphere model.
    #[error(
        "altitude {:.1} m is outside the ISA 1976 model's -1000 m to 20000 m",
        Num(*.altitude_m)
    )]
    AtmosphereRange {
        /// Altitude (m).
        altitude_m: f64,
    },
}

impl From<AtmosphereError> for Failure {
    fn from(e: AtmosphereError) -> Self {
        match e {
            AtmosphereError::OutOfRange { altitude_m } => Failure::AtmosphereRange { altitude_m },
        }
    }
}

/// A system of ordinary differential equations y' = f(t, y) that can fail.
///
/// With [`IntegrationMethod::Dop853`] f must not depend on t explicitly (see the module
/// docs: a node of ode_solvers 0.6.2's tableau is wrong).
pub trait Dynamics<const N: usize> {
    /// The derivative f(t, y). Must not allocate.
    fn derivative(&self, t: f64, y: &SVector<f64, N>) -> Result<SVector<f64, N>, Failure>;

    /// Checks an accepted state; an error stops the run. It should reject
    /// every state at which [`Self::derivative`] fails, so that a failure at
    /// the end of an accepted step is reported with its reason. Defaults to
    /// a finiteness check.
    fn check_state(&self, _t: f64, y: &SVector<f64, N>) -> Result<(), Failure> {
        match y.iter().position(|v| !v.is_finite()) {
            Some(component) => Err(Failure::NonFinite { component }),
            None => Ok(()),
        }
    }

    /// Characteristic size of each component, for the error control (see the
    /// module docs). Defaults to 1.
    fn scales(&self, _y0: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::repeat(1.0)
    }
}

/// Integration method.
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
    /// Most steps before giving up (Rk4: checked before the first step).
    pub max_steps: u32,
    /// Rk4 steps per output interval dt, 1 to [`RK4_STEPS_PER_OUTPUT_MAX`].
    pub rk4_steps_per_output: u32,
    /// The frame of the equations of motion (the non-rolling one by default).
    #[serde(default)]
    pub frame: crate::rigid_body::Frame,
}

impl Default for IntegratorConfig {
    fn default() -> Self {
        Self {
            method: IntegrationMethod::Dop853,
            rtol: 1e-10,
            atol: 1e-10,
            max_steps: 100_000,
            rk4_steps_per_output: 16,
            frame: crate::rigid_body::Frame::NonRolling,
        }
    }
}

/// The smallest relative tolerance accepted: a few hundred rounding errors,
/// below which the step-size control of DOP853 only chases rounding noise.
pub const RTOL_MIN: f64 = 1e-14;

/// The most Rk4 steps per output interval accepted.
pub const RK4_STEPS_PER_OUTPUT_MAX: u32 = 1_000_000;

impl IntegratorConfig {
    /// Checks the settings: rtol in [1e-14, 0.1], atol in (0, 1],
    /// max_steps >= 1, rk4_steps_per_output in 1 ..= 1e6.
    pub fn validate(&self) -> Result<(), crate::error::SixdofError> {
        use crate::error::{Quantity, invalid};
        if !(self.rtol.is_finite() && (RTOL_MIN..=0.1).contains(&self.rtol)) {
            return Err(invalid(Quantity::Rtol, "between 1e-14 and 0.1", self.rtol));
        }
        if !(self.atol.is_finite() && self.atol > 0.0 && self.atol <= 1.0) {
            return Err(invalid(Quantity::Atol, "> 0 and <= 1", self.atol));
        }
        if self.max_steps == 0 {
            return Err(invalid(Quantity::MaxSteps, ">= 1", 0.0));
        }
        if !(1..=RK4_STEPS_PER_OUTPUT_MAX).contains(&self.rk4_steps_per_output) {
            return Err(invalid(
                Quantity::Rk4StepsPerOutput,
                "between 1 and 1000000",
                f64::from(self.rk4_steps_per_output),
            ));
        }
        Ok(())
    }
}

/// Right-hand-side evaluations and steps taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct StepStats {
    /// Right-hand-side evaluations.
    pub rhs_evals: u64,
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
}

impl From<Stats> for StepStats {
    fn from(s: Stats) -> Self {
        Self {
            rhs_evals: s.num_eval.into(),
            accepted_steps: s.accepted_steps.into(),
            rejected_steps: s.rejected_steps.into(),
        }
    }
}

/// The states on the output grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<const N: usize> {
    /// The grid.
    pub grid: TimeGrid,
    /// One state per grid point.
    pub states: Vec<SVector<f64, N>>,
    /// Step statistics.
    pub stats: StepStats,
}

/// Why an integration ended early.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IntegrationFailure {
    /// The equations of motion failed or a state check stopped the run.
    #[error("at t = {:.6} s: {failure}", Num(*.t_s))]
    Dynamics {
        /// Time of the failure (s).
        t_s: f64,
        /// Why.
        failure: Failure,
        /// Step statistics up to then.
        stats: StepStats,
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
    /// The solver did not evaluate DOP853's stages in the order the grid
    /// output was written for (a changed ode_solvers version), so the grid
    /// cannot be filled from its steps.
    #[error(
        "at t = {:.6} s: ode_solvers did not evaluate DOP853's stages in the order the \
         grid output expects (a changed ode_solvers version?); sixdof.method = \"dopri5\" \
         does not depend on it",
        Num(*.t_s)
    )]
    SolverStages {
        /// Time of the last accepted step (s).
        t_s: f64,
    },
    /// DOP853's stiffness test fired.
    #[error("at t = {:.6} s: the problem appears stiff", Num(*.t_s))]
    Stiff {
        /// Time (s).
        t_s: f64,
    },
}

/// The ode_solvers system: the scaled state z = y / s in time units of
/// `time_unit` seconds from `t0`.
struct Scaled<'a, D, const N: usize> {
    dynamics: &'a D,
    t0: f64,
    time_unit: f64,
    scale: SVector<f64, N>,
    /// time_unit / scale, the factor from dy/dt to dz/dtau.
    rate_factor: SVector<f64, N>,
    /// The last failure of the right-hand side or of a state check.
    failure: &'a Cell<Option<(f64, Failure)>>,
    /// Set when a state check failed: the run stops.
    stopped: &'a Cell<bool>,
    /// The grid output of a single-solve Dop853 run (see [`dense`]), fed
    /// by every evaluation and every accepted step; `None` for the other
    /// methods.
    output: Option<&'a RefCell<GridOutput<N>>>,
    /// Set when the stages did not come in the order [`dense`] expects.
    stage_order: &'a Cell<bool>,
}

// Manual impls: every field is Copy whatever D is.
impl<D, const N: usize> Clone for Scaled<'_, D, N> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<D, const N: usize> Copy for Scaled<'_, D, N> {}

impl<D: Dynamics<N>, const N: usize> Scaled<'_, D, N> {
    fn time(&self, tau: f64) -> f64 {
        self.t0 + tau * self.time_unit
    }

    fn unscale(&self, z: &SVector<f64, N>) -> SVector<f64, N> {
        z.component_mul(&self.scale)
    }

    /// dz/dtau at (tau, z).
    fn rate(&self, tau: f64, z: &SVector<f64, N>) -> Result<SVector<f64, N>, Failure> {
        let dy = self.dynamics.derivative(self.time(tau), &self.unscale(z))?;
        Ok(dy.component_mul(&self.rate_factor))
    }
}

impl<D: Dynamics<N>, const N: usize> System<f64, SVector<f64, N>> for Scaled<'_, D, N> {
    fn system(&self, tau: f64, z: &SVector<f64, N>, dz: &mut SVector<f64, N>) {
        match self.rate(tau, z) {
            Ok(rate) => *dz = rate,
            Err(failure) => {
                // Keep the first failure since the last accepted step: later
                // ones follow from the NaN handed back here.
                if self.failure.get().is_none() {
                    self.failure.set(Some((self.time(tau), failure)));
                }
                // NaN makes the error estimate NaN, which ode_solvers'
                // controller rejects, retrying with a third of the step.
                dz.fill(f64::NAN);
            }
        }
        if let Some(output) = self.output {
            output.borrow_mut().log.push(tau, dz);
        }
    }

    fn solout(&mut self, tau: f64, z: &SVector<f64, N>, dz: &SVector<f64, N>) -> bool {
        let t = self.time(tau);
        if let Some(component) = z.iter().position(|v| !v.is_finite()) {
            // A fixed-step method carried a failed evaluation into the state:
            // stop, keeping the failure that caused it.
            if self.failure.get().is_none() {
                self.failure
                    .set(Some((t, Failure::NonFinite { component })));
            }
            self.stopped.set(true);
            return true;
        }
        match self.dynamics.check_state(t, &self.unscale(z)) {
            Ok(()) => {
                // The step was accepted: a failure recorded in one of its
                // rejected trials was avoided by the smaller step.
                self.failure.set(None);
                let Some(output) = self.output else {
                    return false;
                };
                let mut output = output.borrow_mut();
                match output.accept((tau, z, dz), |tau, z| self.rate(tau, z)) {
                    Ok(()) => output.steps_in_solve >= dense::STEPS_PER_SOLVE,
                    Err(Stop::StageOrder) => {
                        self.stage_order.set(true);
                        true
                    }
                    Err(Stop::Rate(tau, failure)) => {
                        self.failure.set(Some((self.time(tau), failure)));
                        self.stopped.set(true);
                        true
                    }
                }
            }
            Err(failure) => {
                self.failure.set(Some((t, failure)));
                self.stopped.set(true);
                true
            }
        }
    }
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
) -> Result<Trajectory<N>, IntegrationFailure> {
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
    let solved = match config.method {
        IntegrationMethod::Dop853 => {
            let output = RefCell::new(GridOutput::new(grid, z0));
            single_solve(config, system(0.0, 1.0, Some(&output)), z0, grid, &output)
        }
        IntegrationMethod::Dopri5 => per_interval(config, system(0.0, 1.0, None), z0, grid),
        IntegrationMethod::Rk4 => {
            let n = config.rk4_steps_per_output.max(1);
            fixed_step(
                config,
                system(grid.t0_s(), grid.dt_s() / f64::from(n), None),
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
            failure: recorded.map_or(Failure::NonFinite { component }, |(_, f)| f),
            stats,
        });
    }
    debug_assert_eq!(states.len(), grid.len());
    Ok(Trajectory {
        grid: *grid,
        states,
        stats,
    })
}

/// The scaled states reached, the statistics, and how the solver ended.
struct Solved<const N: usize> {
    zs: Vec<SVector<f64, N>>,
    stats: StepStats,
    error: Result<(), IntegrationFailure>,
}

fn add(stats: &mut StepStats, s: Stats) {
    stats.rhs_evals += u64::from(s.num_eval);
    stats.accepted_steps += u64::from(s.accepted_steps);
    stats.rejected_steps += u64::from(s.rejected_steps);
}

fn solver_failure(e: IntegrationError, max_steps: u32) -> IntegrationFailure {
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

/// Dop853 as one solve over the whole grid (in pieces of at most
/// [`dense::STEPS_PER_SOLVE`] steps), the grid points filled from DOP853's
/// continuous extension after each accepted step (see [`dense`]), in
/// seconds.
fn single_solve<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &TimeGrid,
    output: &RefCell<GridOutput<N>>,
) -> Solved<N> {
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
            Ok(s) => add(&mut stats, s),
            Err(e) => break Err(solver_failure(e, config.max_steps)),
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

/// Dopri5, one solve per output interval, in seconds.
fn per_interval<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &TimeGrid,
) -> Solved<N> {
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
                add(&mut stats, s);
                h = (b - a) / f64::from(s.accepted_steps.max(1));
            }
            Err(e) => {
                let error = Err(solver_failure(e, config.max_steps));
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

/// Classical RK4, one output interval at a time, in units of its step
/// h = dt / n from the interval's start t_k (so the stage times within an
/// interval are exact, and each interval starts at t_k = t0 + k dt by
/// multiplication). Only the current state is kept; the
/// (len - 1) n steps are checked against `max_steps` before the first.
fn fixed_step<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &TimeGrid,
) -> Solved<N> {
    let n = config.rk4_steps_per_output.max(1);
    let mut zs = Vec::with_capacity(grid.len());
    zs.push(z0);
    let mut stats = StepStats::default();
    let steps = (grid.len() as u64 - 1) * u64::from(n);
    if steps > u64::from(config.max_steps) {
        let error = Err(IntegrationFailure::Rk4Steps {
            needed: steps,
            max_steps: config.max_steps,
        });
        return Solved { zs, stats, error };
    }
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
