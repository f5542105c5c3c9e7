//! # compare: the tricyclic theory against a 6-DOF, on the same case files
//!
//! The library behind the `tricyclic-compare` command.
//!
//! | module | does |
//! |---|---|
//! | [`case`] | reads and validates TOML case files |
//! | [`theory`] | the closed-form solution of a case as a table, JSON and CSV |
//! | [`simulation`] | the 6-DOF run of a case as a table, JSON and CSV |
//! | [`metrics`] | the error of the theory against the 6-DOF (SPEC section 7) |
//! | [`comparison`] | theory and 6-DOF on one case, and the files `run` writes |
//! | [`batch`] | the batch report `summary.csv` |
//! | [`check`] | regression limits from a case's `[check]` table |
//! | [`sweep`] | parameter sweeps: parallel, resumable, shardable, and their figures |
//! | [`plots`] | SVG figures |
//! | [`patterns`] | the report's characteristic-motion families (Figures 10, 11) |
//! | [`output`] | writes files atomically (temporary name, then rename) |

pub mod batch;
pub mod case;
pub mod check;
pub mod comparison;
pub mod metrics;
pub mod output;
pub mod patterns;
pub mod plots;
pub mod simulation;
pub mod sweep;
pub mod theory;
