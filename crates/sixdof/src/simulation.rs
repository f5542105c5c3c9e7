//! A 6-DOF run: everything it needs ([`Simulation`]), checked and built once
//! ([`Simulator`]: the rigid body and the launch state), integrated on the
//! output grid in the chosen frame of the equations of motion
//! (docs/model.md §10.1), and sampled ([`crate::output`], docs/model.md
//! §14) into a [`Run`].

use crate::aero::Aerodynamics;
use crate::body::{Body, RigidBody};
use crate::environment::Environment;
use crate::error::Result;
use crate::frames::{Frame, to_body_state, to_non_rolling_state};
use crate::integrator::{IntegratorConfig, StepSequence, StepStats, Steps, integrate_on};
use crate::launch::Launch;
use crate::motion::NonRolling;
use crate::output::{Sample, sample, sample_non_rolling};
use crate::state::State;
use flight::{OutputTimes, TimeGrid};
use serde::{Deserialize, Serialize};

/// Everything a run needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulation {
    /// Mass properties and geometry.
    pub vehicle: Body,
    /// Aerodynamics.
    pub aero: Aerodynamics,
    /// Gravity, units, dynamic pressure.
    pub environment: Environment,
    /// Initial conditions.
    pub initial: Launch,
    /// Integrator settings.
    pub integrator: IntegratorConfig,
    /// The frame of the equations of motion (the non-rolling one by default).
    #[serde(default)]
    pub frame: Frame,
}

/// A finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// One sample per grid point.
    pub samples: Vec<Sample>,
    pub final_state: State,
    /// Step statistics.
    pub stats: StepStats,
    /// The steps taken, when the run was asked to record them
    /// ([`Simulator::run_with_steps`]).
    pub steps: Option<StepSequence>,
}

impl Simulation {
    /// Checks every part and every rule between them (forces need a mass,
    /// the launch altitude must be inside the atmosphere, the derived
    /// constants must be finite) and builds the rigid body and the launch
    /// state, once: the [`Simulator`] then runs on any grid.
    pub fn prepare(&self) -> Result<Simulator> {
        self.integrator.validate()?;
        self.initial.validate()?;
        let body = RigidBody::new(self.vehicle, self.aero.clone(), self.environment)?;
        Ok(Simulator {
            body,
            launch: self.initial.state(),
            integrator: self.integrator,
            frame: self.frame,
        })
    }

    /// Checks everything [`Self::prepare`] checks.
    pub fn validate(&self) -> Result<()> {
        self.prepare().map(|_| ())
    }

    /// Validates everything ([`Self::prepare`]), integrates over `grid`,
    /// and returns the samples.
    pub fn run(&self, grid: &TimeGrid) -> Result<Run> {
        self.prepare()?.run(grid)
    }
}

/// A validated [`Simulation`], built once: the rigid body, the launch state,
/// the integrator settings and the frame of the equations of motion.
#[derive(Debug, Clone)]
pub struct Simulator {
    body: RigidBody,
    /// The state at t = 0 (body axes).
    launch: State,
    integrator: IntegratorConfig,
    frame: Frame,
}

impl Simulator {
    /// The rigid body.
    pub fn body(&self) -> &RigidBody {
        &self.body
    }

    /// The state at t = 0, in body axes.
    pub fn launch_state(&self) -> &State {
        &self.launch
    }

    /// The integrator settings.
    pub fn integrator(&self) -> &IntegratorConfig {
        &self.integrator
    }

    /// The frame the equations of motion are integrated in.
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// Integrates over `grid` and returns the samples.
    pub fn run(&self, grid: &TimeGrid) -> Result<Run> {
        self.run_on(&OutputTimes::Grid(*grid))
    }

    /// Integrates from the launch at the first of `times` and returns the
    /// samples at each: a grid, or a list of times as a measured history
    /// has them (each as accurate as a grid point: DOP853's continuous
    /// extension is of the step's own order).
    pub fn run_on(&self, grid: &OutputTimes) -> Result<Run> {
        self.run_with_steps(grid, Steps::Adaptive)
    }

    /// [`Self::run_on`] with the steps chosen as `steps` says: adaptive,
    /// adaptive and recorded (the run's [`Run::steps`]), or along the steps
    /// another run recorded, without error control. Runs along one
    /// sequence are smooth functions of the case's parameters (the
    /// integrator's `replay` module): what a difference quotient of two
    /// runs needs. Only DOP853 records or follows steps.
    pub fn run_with_steps(&self, grid: &OutputTimes, steps: Steps<'_>) -> Result<Run> {
        let body = &self.body;
        let y0 = &self.launch;
        // The states, how to sample one, and how to make one a body state.
        type Sampler = fn(&RigidBody, f64, &State) -> Sample;
        let (grid_states, sample_of, to_body): (_, Sampler, fn(&State) -> State) = match self.frame
        {
            Frame::Body => (
                integrate_on(&self.integrator, body, y0, grid, steps)?,
                sample,
                |y| *y,
            ),
            Frame::NonRolling => {
                let nr = NonRolling { body };
                let y0_n = to_non_rolling_state(y0);
                let t = integrate_on(&self.integrator, &nr, &y0_n, grid, steps)?;
                (t, sample_non_rolling, to_body_state)
            }
        };
        let crate::integrator::OutputStates {
            states,
            stats,
            steps,
        } = grid_states;
        let samples = states
            .iter()
            .enumerate()
            .map(|(k, y)| sample_of(body, grid.time(k), y))
            .collect();
        Ok(Run {
            samples,
            // The grid states have grid.len() >= 1 states.
            final_state: to_body(
                states
                    .last()
                    .expect("the grid states have at least one state"),
            ),
            stats,
            steps,
        })
    }
}
