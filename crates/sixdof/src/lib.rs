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
//! | [`integrator`] | DOP853 (the project's own, steps as ode_solvers takes them), Dopri5 (ode_solvers) and Rk4 behind a fallible, generic interface |
//! | `launch` | the initial state from the aeroballistic initial conditions (§13) |
//! | `simulation` | a run: its inputs, checked and built once, integrated on the grid |
//! | `output` | the output samples: angles in the non-rolling frame, xi_6 (§14) |
//! | [`units`] | unit systems, g (from the `flight` crate) |
//! | `error` | bad configuration, or a run that could not finish |
//!
//! The modules depend on each other in one direction only: the integrator
//! on none of them, the equations of motion on the body, the run on both.
//!
//! The report's Table I tricyclic case (`cases/vaughn1968_tricyclic.toml`)
//! flown for 1.1 s: released at 10 deg, the motion is damped, and the
//! total angle is 7.5428 deg at the end (the `sixdof` command's final
//! state, docs/reference/outputs.md):
//!
//! ```
//! use flight::{PerCoefficient, TabledCoefficients};
//! use sixdof::{Aerodynamics, Body, DynamicPressure, Environment, InertiaTensor, Launch};
//! use sixdof::{Reference, Simulation, TimeGrid, Units};
//!
//! let sim = Simulation {
//!     vehicle: Body {
//!         mass: None, // no aerodynamic forces: the mass does not enter
//!         inertia: InertiaTensor::axisymmetric(3.37, 101.0),
//!         reference: Reference { area: 0.442, length: 0.75 },
//!     },
//!     aero: Aerodynamics {
//!         tabled: TabledCoefficients {
//!             scalars: PerCoefficient {
//!                 cm_alpha: -30.0, cm_q_plus_alphadot: -1400.0, cm_delta: 30.0,
//!                 ..Default::default()
//!             },
//!             ..Default::default()
//!         },
//!         delta_rad: 2f64.to_radians(),
//!         ..Default::default()
//!     },
//!     environment: Environment {
//!         units: Units::FtSlugS,
//!         gravity: true,
//!         dynamic_pressure: DynamicPressure::Constant {
//!             dynamic_pressure: 400.35, speed: 5000.0, launch_altitude: 0.0,
//!         },
//!     },
//!     initial: Launch {
//!         speed: 5000.0, flight_path_rad: 1f64.to_radians(),
//!         alpha_rad: 10f64.to_radians(), spin_rad_s: 37.7,
//!         ..Default::default()
//!     },
//!     integrator: Default::default(), // Dop853, rtol = atol = 1e-10
//!     frame: Default::default(),      // the non-rolling frame
//! };
//! let grid = TimeGrid::with_len(0.0, 0.05, 23)?; // t = 0 .. 1.1 s
//! let run = sim.run(&grid)?;
//!
//! let last = run.samples.last().unwrap();
//! assert_eq!(last.t_s, 1.1);
//! assert!((last.total_angle_rad.to_degrees() - 7.542786).abs() < 1e-5);
//! // Damped: the largest angle is the release's, and the spin holds.
//! let peak = run.samples.iter().map(|s| s.total_angle_rad).fold(0.0, f64::max);
//! assert!((peak.to_degrees() - 10.0).abs() < 1e-9);
//! assert!((last.rates_rad_s[0] - 37.7).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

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
