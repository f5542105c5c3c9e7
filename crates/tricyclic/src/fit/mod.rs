//! Fitting the tricyclic motion to an angle history: the modes and arms
//! that best explain measured angles (docs/model.md §19).
//!
//! The model is
//!
//! ```text
//! xi(t) = K1 e^{m1 tau} + K2 e^{m2 tau} + K3 e^{i p tau} + K0,
//! m_j = lambda_j + i w_j,    tau = t - t_epoch
//! ```
//!
//! (the arms are those at the epoch, the first time of the history). Each
//! observation gives beta = Re xi, alpha = Im xi or both, so a history in
//! which one angle is missing at some times is fitted on what is there.
//!
//! The arms enter linearly once the roots are fixed, so for given
//! theta = (lambda1, w1, lambda2, w2, p) they are the linear least-squares
//! solution (variable projection); only theta is iterated, by
//! Levenberg-Marquardt on the projected residual with Kaufman's Jacobian
//! -P(D) (the derivative of the model with the arms held, projected off the
//! arms' columns). Everything is written on fixed-size nalgebra matrices:
//! five nonlinear and eight linear unknowns do not need a least-squares
//! crate, and the fit allocates nothing per iteration. p is held at the
//! given spin unless [`FitOptions::fit_spin`]. The trim arm K3 and the
//! constant K0 can each be left out (but not the trim arm when the spin is
//! fitted: [`FitOptions::validate`]).
//!
//! Uncertainties: at the solution the covariance of all thirteen parameters
//! is s^2 (J^T J)^{-1} with the full Jacobian J = -[D, B] and the residual
//! variance s^2 = SSR / (angles - unknowns); its root block is the variable
//! projection's. The condition number is that of J with its columns scaled
//! to unit length.
//!
//! The fit's parts: `model` (the observations, the parameters and the
//! basis of the motion), `projection` (the arms at given roots, the
//! residual and the Jacobian's sums), `solver` (the checks of a history,
//! Levenberg-Marquardt and the choice of start), `start` (the noise level
//! and Prony's estimate of the roots) and `result` (the fitted motion, its
//! covariance and the errors it propagates).

mod model;
mod projection;
mod result;
mod solver;
mod start;
#[cfg(test)]
mod tests;

pub(crate) use model::PARAMETERS;
pub use model::{FitOptions, FitOptionsError, FitTerms, Observation, Parameter};
pub use projection::arms;
pub use result::{Fit, FitError, Start};
pub use solver::{fit, fit_from};
pub use start::noise_level;
