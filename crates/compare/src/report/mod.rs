//! The report layer: what the tool computes from a case and how it is
//! written. Nothing here is read from a case file that the case layer has
//! not validated; nothing in the case layer depends on this one.
//!
//! | module | does |
//! |---|---|
//! | [`theory`] | the closed-form solution of a case as a table, JSON and CSV |
//! | [`sixdof`] | the 6-DOF run of a case as a table, JSON and CSV |
//! | [`metrics`] | the error of the theory against the 6-DOF |
//! | [`comparison`] | theory and 6-DOF on one case, and the files `run` writes |
//! | [`reference`] | the theory against an external history (`--reference`) |
//! | [`extended`] | the extended theory and its error budget: gravity, forces, varying coefficients |
//! | [`fit`] | the motion fitted to an angle history and the coefficients it implies |
//! | [`columns`] | the typed column list of summary.csv and points.csv; undefined numbers |
//! | [`summary`] | the batch report `summary.csv`, `summary.md` and the README table |
//! | [`check`] | verdicts against a case's `[check]` limits |

pub mod check;
pub mod columns;
pub mod comparison;
pub mod extended;
pub mod fit;
pub mod metrics;
pub mod reference;
pub mod sixdof;
pub mod summary;
pub mod theory;
