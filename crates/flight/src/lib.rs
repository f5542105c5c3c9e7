//! # flight: what the tricyclic theory and the 6-DOF share
//!
//! | module | provides |
//! |---|---|
//! | [`units`] | unit systems, g |
//! | [`atmosphere`] | ISA 1976 density from -1 km to 20 km |
//! | [`grid`] | the validated uniform time grid t0 + k dt |
//! | [`fmt`](mod@fmt) | numbers in error messages |

pub mod atmosphere;
pub mod fmt;
pub mod grid;
pub mod units;

pub use atmosphere::AtmosphereError;
pub use fmt::{Num, NumC};
pub use grid::{GridError, GridQuantity, MAX_POINTS, TimeGrid};
pub use units::Units;
