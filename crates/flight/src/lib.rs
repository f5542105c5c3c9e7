//! # flight: what the tricyclic theory and the 6-DOF share
//!
//! | module | provides |
//! |---|---|
//! | [`units`] | unit systems, g |
//! | [`check`] | the rules of a number both models apply (finite, > 0, the bound on derived quantities) |
//! | `quantity` | the models' input quantities and the errors about them ([`Quantity`], [`InputError`]) |
//! | [`coefficient`] | the tabled coefficients, declared once: their names, symbols and one value per coefficient |
//! | [`air`] | where q', V and the Mach number of a flight state come from |
//! | [`atmosphere`] | ISA 1976 density and speed of sound from -1 km to 20 km |
//! | [`mach`] | coefficients tabulated against the Mach number |
//! | `pchip` | the monotone cubic interpolant the angle tables read by |
//! | `alpha` | the static moment coefficient tabulated against the total angle (PCHIP) |
//! | [`deck`] | coefficients tabulated against Mach number and total angle (an aerodynamic deck) |
//! | `tabled` | a vehicle's tabled coefficients as scalars, Mach-table and deck columns, and the one lookup both models read them by |
//! | [`grid`] | the validated uniform time grid t0 + k dt |
//! | `times` | output times: a grid or any strictly increasing list (a measured history's instants) |
//! | `fmt` | numbers in error messages |

pub mod air;
pub(crate) mod alpha;
pub mod atmosphere;
pub mod check;
pub mod coefficient;
pub mod deck;
pub(crate) mod fmt;
pub mod grid;
pub mod mach;
pub(crate) mod pchip;
pub(crate) mod quantity;
pub(crate) mod tabled;
pub(crate) mod times;
pub mod units;

pub use air::DynamicPressure;
pub use alpha::{AlphaColumn, AlphaRule, AlphaTable, AlphaTableError};
pub use atmosphere::AtmosphereError;
pub use coefficient::{Coefficient, PerCoefficient};
pub use deck::{
    AddedTerms, Deck, DeckAtMach, DeckColumn, DeckData, DeckError, DeckPoint, DeckRule,
    MAX_ADDED_TERMS,
};
pub use fmt::{Num, NumC};
pub use grid::{GridError, GridQuantity, MAX_POINTS, TimeGrid};
pub use mach::{MachColumn, MachRule, MachTable, MachTableError};
pub use quantity::{InputError, Quantity};
pub use tabled::TabledCoefficients;
pub use times::{OutputTimes, TimeList, TimeListError};
pub use units::Units;
