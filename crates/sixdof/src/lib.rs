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
//! | [`rigid_body`] | the state and the equations of motion, (37)-(39) |
//! | [`inertia`] | the inertia tensor (38), its checks, the equivalent trim of a principal-axis tilt |
//! | [`aero`] | aerodynamic moments and forces, the angle laws, Mach tables |
//! | [`atmosphere`] | ISA 1976 density to 20 km (from the `flight` crate) |
//! | [`frames`] | attitude quaternion, initial attitude, the non-rolling frame |
//! | [`integrator`] | ode_solvers (Dop853, Dopri5, Rk4) behind a fallible interface |
//! | [`simulation`] | a run: initial state, output samples |
//! | [`units`] | unit systems, g (from the `flight` crate) |

pub mod aero;
pub mod error;
pub mod frames;
pub mod inertia;
pub mod integrator;
pub mod rigid_body;
pub mod simulation;

pub use aero::{Aerodynamics, AngleLaw, CoefficientValues, Reference};
pub use error::{Quantity, Result, SixdofError};
pub use flight::Units;
pub use flight::mach::{Coefficient, MachTable, MachTableError};
pub use flight::{GridError, TimeGrid, atmosphere, mach, units};
pub use inertia::InertiaTensor;
pub use integrator::{
    Dynamics, Failure, IntegrationFailure, IntegrationMethod, IntegratorConfig, StepStats,
};
pub use rigid_body::{Body, DynamicPressure, Environment, Frame, RigidBody, State};
pub use simulation::{Launch, Run, Sample, Simulation};
