//! # sixdof: a rigid-body six-degree-of-freedom simulation
//!
//! The nonlinear reference against which the tricyclic theory is checked: a
//! rigid body over a flat, non-rotating earth with the full Euler equations
//! and the complete inertia tensor (products of inertia model mass
//! asymmetry), nonlinear aerodynamic moments and optional forces, constant or
//! atmospheric dynamic pressure, and gravity. It makes none of the theory's
//! assumptions (small angles, constant coefficients and spin, straight flight
//! path, no products of inertia). Equation numbers such as (39) are those of
//! Vaughn (1968); docs/model.md §9-§15 defines the model.
//!
//! | module | computes |
//! |---|---|
//! | [`state`] | the state vector and its layout (§9) |
//! | [`body`] | the rigid body: mass properties, geometry, the checks and constants of its equations of motion |
//! | `inertia` | the inertia tensor (38), its checks, the equivalent trim of a principal-axis tilt |
//! | [`aero`] | aerodynamic moments and forces, the angle laws, Mach tables (§11) |
//! | `environment` | gravity, units, the dynamic-pressure model (§12) |
//! | [`atmosphere`] | ISA 1976 density to 20 km (from the `flight` crate) |
//! | `motion` | the equations of motion (37)-(39) in body axes and in the non-rolling frame (§10, §10.1) |
//! | `failure` | why the equations of motion could not be continued (tumbling, zero speed, atmosphere range) |
//! | [`frames`] | attitude quaternion, initial attitude, the non-rolling frame, the frame of the equations of motion |
//! | [`integrator`] | ode_solvers (Dop853, Dopri5, Rk4) behind a fallible, generic interface |
//! | `launch` | the initial state from the aeroballistic initial conditions (§13) |
//! | `simulation` | a run: its inputs, checked and built once, integrated on the grid |
//! | `output` | the output samples: angles in the non-rolling frame, xi_6 (§14) |
//! | [`units`] | unit systems, g (from the `flight` crate) |
//! | `error` | bad configuration, or a run that could not finish |
//!
//! The modules depend on each other in one direction only: the integrator
//! on none of them, the equations of motion on the body, the run on both.

pub mod aero;
pub mod body;
pub(crate) mod environment;
pub(crate) mod error;
pub(crate) mod failure;
pub mod frames;
pub(crate) mod inertia;
pub mod integrator;
pub(crate) mod launch;
pub(crate) mod motion;
pub(crate) mod output;
pub(crate) mod simulation;
pub mod state;

pub use aero::{Aerodynamics, AngleLaw, Reference};
pub use body::{Body, RigidBody};
pub use environment::{DynamicPressure, Environment};
pub use error::{Result, SixdofError};
pub use failure::MotionFailure;
pub use flight::Units;
pub use flight::{
    Deck, DeckColumn, GridError, OutputTimes, TimeGrid, TimeList, TimeListError, atmosphere, deck,
    mach, units,
};
pub use flight::{MachTable, MachTableError};
pub use frames::Frame;
pub use inertia::InertiaTensor;
pub use integrator::{
    Dynamics, GridStates, IntegrationFailure, IntegrationMethod, IntegratorConfig, MAX_STEPS,
    NonFinite, StepSequence, StepStats, Steps,
};
pub use launch::Launch;
pub use motion::NonRolling;
pub use output::Sample;
pub use simulation::{Run, Simulation, Simulator};
pub use state::State;
