//! # tricyclic: the closed-form tricyclic theory
//!
//! The angular motion of a rolling, rotationally symmetric missile with a
//! small body-fixed asymmetry, in the closed form of H. R. Vaughn, *A
//! Detailed Development of the Tricyclic Theory*, Sandia Laboratories
//! SC-M-67-2933 (1968), after J. D. Nicolaides (BRL Report 858, 1953).
//! Equation numbers such as (76) are the report's.
//!
//! The complex yaw xi = beta + i alpha obeys the linear equation (76)
//!
//! ```text
//! xi'' + N1 xi' + N2 xi = N3 e^{ipt}
//! ```
//!
//! and is a sum of three rotating arms (84): the nutation arm K1 e^{m1 t},
//! the precession arm K2 e^{m2 t} and the trim arm K3 e^{ipt}.
//!
//! | module | computes | report equations |
//! |---|---|---|
//! | [`coefficients`] | N1, N2, N3 from derivatives or aerodynamic coefficients | (66), (73)-(75) |
//! | `initial` | xi0, xi0' | - |
//! | [`roots`] | m1, m2: exact and Vaughn's | (78), (92)-(97), (129), (130) |
//! | [`arms`] | K1, K2, K3: exact and simplified | (83), (88), (89), (131)-(140) |
//! | `memo` | the roots, the arms' checks and the exponentials that repeat along a run of solutions at constant N1, N2 | (78), (83) |
//! | `solution` | xi(t), (alpha, beta)(t), arm vectors, grid evaluation | (84), (121), (122) |
//! | `stability` | S, tau, mode damping, resonance, neglected-term sizes | (102), (103) |
//! | `motion` | planar / elliptical / circular / epicyclic / tricyclic | Characteristic Motion |
//! | [`extended`] | the path turned by gravity and the forces: the yaw of repose K0, modified (76) | beyond the report |
//! | [`trajectory`] | the point-mass flight the coefficients follow: drag, gravity, ISA, roll damping | beyond the report |
//! | [`piecewise`] | the report's remedy for varying coefficients: short segments of constant ones | beyond the report |
//! | [`conditions`] | a vehicle, its aerodynamics (scalars or Mach tables), the air and the launch: the coefficients and path turn at launch and at any state of the flight; products of inertia as their equivalent trim | (73)-(75), beyond the report |
//! | [`budget`] | the extended theory step by step: gravity, forces, varying coefficients, the quasi-linear static moment | beyond the report |
//! | [`amplitude`] | the quasi-linear theory as equations for the arms' sizes and phases, stepped as fast as they change; the amplitude plane's equilibria (limit cycles) and their stability | beyond the report |
//! | [`quasilinear`] | beyond the small-angle limit: the static moment each mode feels at the motion's amplitude (Murphy) | beyond the report |
//! | [`fit`] | the modes and arms that best explain a measured angle history (variable projection) | beyond the report |
//! | [`identify`] | the coefficients a fitted motion implies, with propagated standard errors | (73)-(75) read backwards |
//! | [`grid`] | uniform time grids t0 + k dt (from the `flight` crate) | - |
//! | [`reference`](mod@reference) | the report's Table I example | Table I |
//!
//! ```
//! use tricyclic::{Coefficients, DimensionalDerivatives, InitialYaw, Method, Solution};
//!
//! // The report's Table I vehicle, tricyclic case, as dimensional derivatives.
//! let c = Coefficients::new(DimensionalDerivatives {
//!     m_alpha: -3981.5, m_qa: -13.935, m_pb: 0.0, m_delta: 3981.5,
//!     ix: 3.37, i: 101.0, p_rad_s: 37.7,
//!     delta_rad: 2f64.to_radians(), phi_delta_rad: 0.0,
//! })?;
//! let ic = InitialYaw::from_degrees(10.0, 0.0, 0.0, 0.0);
//! let sol = Solution::new(&c, &ic, Method::VaughnSimplified)?;
//! assert!((sol.arms().k1.im.to_degrees() - 4.705).abs() < 5e-4);
//! assert!((sol.angles(0.0).alpha_rad.to_degrees() - 10.0).abs() < 1e-12);
//! # Ok::<(), tricyclic::TricyclicError>(())
//! ```
//!
//! The same vehicle from its aerodynamic coefficients, as the case file
//! `cases/vaughn1968_tricyclic.toml` gives them: the modes of the table
//! `tricyclic-compare theory` prints (docs/reference/outputs.md), the nutation
//! w1 = 6.938589 rad/s and the precession w2 = -5.680678 rad/s, both
//! damped, and the trim arm turning at the spin, 37.7 rad/s:
//!
//! ```
//! use tricyclic::{AeroCoefficients, Coefficients, FlightCondition, InitialYaw};
//! use tricyclic::{Method, Roots, Solution, SymmetricBody, Trim};
//!
//! let body = SymmetricBody {
//!     ix: 3.37, i: 101.0, reference_area: 0.442, reference_length: 0.75,
//! };
//! let aero = AeroCoefficients {
//!     cm_alpha: -30.0, cm_q_plus_alphadot: -1400.0, cm_delta: 30.0,
//!     ..Default::default()
//! };
//! let flight = FlightCondition { dynamic_pressure: 400.35, speed: 5000.0, spin_rad_s: 37.7 };
//! let trim = Trim { delta_rad: 2f64.to_radians(), phi_delta_rad: 0.0 };
//! let c = Coefficients::from_aero(&body, &aero, &flight, &trim)?;
//!
//! let [w1, w2] = Roots::exact(&c).omegas();
//! let [l1, l2] = Roots::exact(&c).lambdas();
//! assert!((w1 - 6.938589).abs() < 5e-7 && (w2 - -5.680678).abs() < 5e-7);
//! assert!((l1 - -0.075863).abs() < 5e-7 && (l2 - -0.062109).abs() < 5e-7);
//!
//! let ic = InitialYaw::from_degrees(10.0, 0.0, 0.0, 0.0);
//! let sol = Solution::new(&c, &ic, Method::Exact)?;
//! let [_, _, trim_exponent] = sol.exponents();
//! assert_eq!(trim_exponent.im, 37.7);
//! assert!((sol.arms().k3.norm().to_degrees() - 0.059081).abs() < 5e-7);
//! # Ok::<(), tricyclic::TricyclicError>(())
//! ```

pub mod amplitude;
pub mod arms;
pub mod budget;
mod characteristic;
pub mod coefficients;
pub mod conditions;
pub(crate) mod error;
pub mod extended;
pub mod fit;
pub mod identify;
pub(crate) mod initial;
pub(crate) mod memo;
pub mod method;
pub(crate) mod motion;
pub mod piecewise;
pub mod quasilinear;
pub mod reference;
pub mod roots;
pub(crate) mod solution;
pub(crate) mod stability;
#[cfg(test)]
pub(crate) mod test_support;
pub mod trajectory;

pub use arms::Arms;
pub use coefficients::{
    AeroCoefficients, Coefficients, DimensionalDerivatives, FlightCondition, SymmetricBody, Trim,
};
pub use error::{Result, TricyclicError};
pub use extended::{PathTurn, TurningSolution};
pub use flight::{GridError, GridQuantity, TimeGrid, grid};
pub use initial::InitialYaw;
pub use method::{Method, UnknownMethod};
pub use motion::{Classification, Shape, Trend};
pub use roots::Roots;
pub use solution::{Angles, Solution};
pub use stability::{ModeStability, Resonance, Stability, Validity};
