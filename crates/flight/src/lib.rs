//! # flight: what the tricyclic theory and the 6-DOF share
//!
//! | module | provides |
//! |---|---|
//! | [`units`] | unit systems, g |
//! | [`check`] | the rules of a number both models apply (finite, > 0, the bound on derived quantities) |
//! | `quantity` | the models' input quantities and the errors about them ([`Quantity`], [`InputError`]) |
//! | [`coefficient`] | the tabled coefficients, declared once: their names, symbols and one value per coefficient |
//! | [`air`] | where q', V and the Mach number of a flight state come from |
//! | [`angles`] | sin, cos, atan and atan2 as each evaluation takes them: fdlibm's polynomials, the same bits on every machine |
//! | [`atmosphere`] | ISA 1976 density and speed of sound from -1 km to 20 km |
//! | [`mach`] | coefficients tabulated against the Mach number |
//! | `pchip` | the monotone cubic interpolant the angle tables read by |
//! | `alpha` | the static moment coefficient tabulated against the total angle (PCHIP) |
//! | [`deck`] | coefficients tabulated against Mach number and total angle (an aerodynamic deck) |
//! | `tabled` | a vehicle's tabled coefficients as scalars, Mach-table and deck columns, and the one lookup both models read them by |
//! | [`grid`] | the validated uniform time grid t0 + k dt |
//! | `times` | output times: a grid or any strictly increasing list (a measured history's instants) |
//! | `fmt` | numbers in error messages |
//!
//! The ISA 1976 atmosphere, in either unit system, at the tropopause
//! (the 1976 standard's table: 0.36392 kg/m^3, 295.07 m/s at 11 km):
//!
//! ```
//! use flight::{Units, atmosphere};
//!
//! let rho = atmosphere::density(Units::MKgS, 11_000.0)?;
//! let a = atmosphere::speed_of_sound(Units::MKgS, 11_000.0)?;
//! assert!((rho - 0.36392).abs() < 1e-5);
//! assert!((a - 295.07).abs() < 0.01);
//! // The same air in the report's units: slug/ft^3 at 36 089 ft.
//! let rho_ft = atmosphere::density(Units::FtSlugS, 11_000.0 / 0.3048)?;
//! assert!((rho_ft - 7.0612e-4).abs() < 1e-7);
//! // Above 20 km the model has no air.
//! let e = atmosphere::density(Units::MKgS, 25_000.0).unwrap_err();
//! assert_eq!(
//!     e.to_string(),
//!     "altitude 25000.0 m is outside the ISA 1976 model's -1000 m to 20000 m"
//! );
//! # Ok::<(), flight::AtmosphereError>(())
//! ```

pub mod air;
pub(crate) mod alpha;
pub mod angles;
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
