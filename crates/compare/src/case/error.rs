//! Why a case could not be loaded or used. Every message starts with the
//! file.

use std::path::PathBuf;
use thiserror::Error;
use tricyclic::TricyclicError;

/// Why a case could not be loaded or used. Every message starts with the file.
#[derive(Debug, Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("{}: cannot read the case file: {reason}", path.display())]
    Read {
        /// The case file.
        path: PathBuf,
        /// The I/O error.
        reason: std::io::Error,
    },
    /// The TOML is malformed or does not fit the schema.
    #[error("{}: {message}", path.display())]
    Parse {
        /// The case file.
        path: PathBuf,
        /// Where and what.
        message: String,
    },
    /// A value breaks a rule.
    #[error("{}: {field} must be {rule}, got {value}", path.display())]
    Invalid {
        /// The case file.
        path: PathBuf,
        /// Dotted field path, e.g. `vehicle.ix`.
        field: String,
        /// The rule, phrased to follow "must be".
        rule: String,
        /// The offending value.
        value: String,
    },
    /// Two fields give the same thing (a coefficient as a scalar and as a
    /// Mach-table column).
    #[error("{}: {first} and {second}: give one, got {first} = {value} and a column", path.display())]
    Conflict {
        /// The case file.
        path: PathBuf,
        /// The first field, e.g. `aero.cm_alpha`.
        first: String,
        /// The second field, e.g. `aero.mach_table.cm_alpha`.
        second: String,
        /// The first field's value.
        value: String,
    },
    /// The 6-DOF model rejected the case or its run failed. The message
    /// says why: the library's error is part of it, not a separate
    /// `source()` (hence the field name `reason`), so that a printed error
    /// chain states it once.
    #[error("{}: {context}: {reason}", path.display())]
    Sixdof {
        /// The case file.
        path: PathBuf,
        /// What was being done.
        context: &'static str,
        /// Why.
        reason: sixdof::SixdofError,
    },
    /// The values are each valid but the theory has no solution for them.
    #[error("{}: the tricyclic theory has no solution for this case: {reason}", path.display())]
    Theory {
        /// The case file.
        path: PathBuf,
        /// Why.
        reason: TricyclicError,
    },
    /// The time grid cannot be built.
    #[error("{}: {reason}", path.display())]
    Grid {
        /// The case file.
        path: PathBuf,
        /// Why.
        reason: tricyclic::GridError,
    },
}
