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
//! | [`identify`] | identification from flights: the fit file, its flights, the Gauss-Newton fit, its standard errors; synthetic range data |
//! | [`sweep`] | parameter sweeps: parallel, resumable, shardable, fingerprinted; their figures |
//! | `page` | HTML pages: a folder's summary, a case's, a sweep's, an identification's |
//! | `plot` | SVG figures in one shared frame |
//! | [`report`] | theory and 6-DOF reports, the comparison, metrics, summary.csv, checks |
//! | [`files`] | the files the tool writes, each named (and captioned) once |
//! | `guard` | a panic in one case or point is an error of that unit, not the batch's end |
//! | `lock` | one writer per output folder (an advisory file lock) |
//! | `output` | writes files atomically (unique temporary name, then rename) |
//! | [`cancel`] | a request to stop a sweep or an identification early, between units of work |
//! | `terminal` | what the tool prints on stdout and stderr, never with a panic, and the outputs it could not write |
//! | `text` | user text shown escaped on the terminal and the pages (control characters, bidirectional overrides) |
//!
//! The report's Table I tricyclic case, the theory against the 6-DOF as
//! `tricyclic-compare run` compares them: the report claims agreement to
//! about 1.5 %; the largest error of the closed form, relative to the
//! largest angle, is 0.62 %, and the extended theory (gravity's turn of
//! the path, which the report's 6-DOF flew) leaves 0.025 %:
//!
//! ```
//! use compare::api::{self, Column, Method, ValidCase};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases/vaughn1968_tricyclic.toml");
//! let case = ValidCase::load(path)?;
//! // `run`'s summary.json and history.csv, in memory.
//! let (summary, history) = api::compare(&case, Method::Exact)?;
//! let rel_max = summary["error"]["rel_max"].as_f64().unwrap();
//! assert!((rel_max - 0.0062).abs() < 2e-4 && rel_max < 0.015);
//! let extended = summary["error_extended"]["rel_max"].as_f64().unwrap();
//! assert!((extended - 0.00025).abs() < 5e-5);
//! // One row per point of the case's grid, t = 0 .. 1.1 s.
//! let Some((_, Column::Numbers(t))) = history.iter().find(|(name, _)| name == "t_s") else {
//!     panic!("history.csv has the times");
//! };
//! assert_eq!((t.len(), t[22]), (23, 1.1));
//! # Ok::<(), anyhow::Error>(())
//! ```

#![warn(unreachable_pub)]

pub mod api;
pub mod cancel;
pub mod commands;
pub mod files;
pub(crate) mod folder;
pub(crate) mod guard;
pub mod identify;
pub(crate) mod lock;
pub(crate) mod output;
pub(crate) mod page;
pub(crate) mod plot;
pub(crate) mod terminal;
pub(crate) mod text;
/// The rule every figure is held to (every text at least 12 CSS px where
/// the pages show it): for the tests of the committed figures.
pub use plot::readable;
pub mod report;
pub mod sweep;
