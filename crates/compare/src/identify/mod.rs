//! Identification from flights (under way): the 6-DOF fitted to several
//! measured histories at once, the aerodynamic coefficients shared by every
//! flight and each flight with its own initial state (Chapman and Kirk's
//! output-error method).
//!
//! | module | holds |
//! |---|---|
//! | [`spec`] | the fit file: the free coefficients, the flights (a case, a history, values set on the case, the free initial state), loaded and checked |

pub mod spec;

pub use spec::{FitFile, FlightEntry, InitialParameter, LoadedFlight, Spec};
