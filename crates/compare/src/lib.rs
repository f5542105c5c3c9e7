//! # compare: the tricyclic theory against a 6-DOF, on the same case files
//!
//! The library behind the `tricyclic-compare` command.
//!
//! | module | does |
//! |---|---|
//! | [`case`] | reads and validates TOML case files |
//! | [`theory`] | the closed-form solution of a case as a table, JSON and CSV |
//! | [`simulation`] | the 6-DOF run of a case as a table, JSON and CSV |
//! | [`output`] | writes files atomically (temporary name, then rename) |

pub mod case;
pub mod output;
pub mod simulation;
pub mod theory;
