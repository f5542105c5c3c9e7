//! # compare: the tricyclic theory against a 6-DOF, on the same case files
//!
//! The library behind the `tricyclic-compare` command, in layers that
//! depend only downwards:
//!
//! | layer | does |
//! |---|---|
//! | [`commands`] | the commands, as functions (`main` only parses and dispatches) |
//! | [`sweep`], [`sweep_plots`] | parameter sweeps: parallel, resumable, shardable; their figures |
//! | [`plot`] | SVG figures in one shared frame |
//! | [`report`] | theory and 6-DOF reports, the comparison, metrics, summary.csv, checks |
//! | [`case`] | case files: schema, validation, and the bridge to the two models |
//! | [`output`] | writes files atomically (unique temporary name, then rename) |

pub mod case;
pub mod commands;
pub mod output;
pub mod plot;
pub mod report;
pub mod sweep;
pub mod sweep_plots;

/// The figures' shared helpers, where the sweep's figures read them.
pub use plot as plots;
/// The per-method metric and validity columns, where the sweep reads them.
pub use report::columns as batch;
/// The comparison of one case, where the sweep reads it.
pub use report::comparison;
