//! # compare: the tricyclic theory against a 6-DOF, on the same case files
//!
//! The library behind the `tricyclic-compare` command, above the case
//! format (the `case` crate), in layers that depend only downwards:
//!
//! | layer | does |
//! |---|---|
//! | [`commands`] | the commands, as functions (`main` only parses and dispatches) |
//! | [`api`] | the commands' results in memory, for embedding programs (the Python package) |
//! | `folder` | an output folder's pages: its cases, sweeps and identifications together, whichever command wrote last |
//! | [`identify`] | identification from flights: the fit file, its flights, the Gauss-Newton fit |
//! | [`sweep`] | parameter sweeps: parallel, resumable, shardable, fingerprinted; their figures |
//! | `page` | HTML pages: a folder's summary, a case's, a sweep's, an identification's |
//! | `plot` | SVG figures in one shared frame |
//! | [`report`] | theory and 6-DOF reports, the comparison, metrics, summary.csv, checks |
//! | [`files`] | the files the tool writes, each named (and captioned) once |
//! | `guard` | a panic in one case or point is an error of that unit, not the batch's end |
//! | `lock` | one writer per output folder (an advisory file lock) |
//! | `output` | writes files atomically (unique temporary name, then rename) |

#![warn(unreachable_pub)]

pub mod api;
pub mod commands;
pub mod files;
pub(crate) mod folder;
pub(crate) mod guard;
pub mod identify;
pub(crate) mod lock;
pub(crate) mod output;
pub(crate) mod page;
pub(crate) mod plot;
/// The rule every figure is held to (every text at least 12 CSS px where
/// the pages show it): for the tests of the committed figures.
pub use plot::readable;
pub mod report;
pub mod sweep;
