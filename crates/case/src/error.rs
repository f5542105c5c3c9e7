//! Why a case could not be loaded or used: [`CaseError`] says which field
//! broke which rule (or which model refused the case, or why a run failed);
//! [`FileError`] adds the file it came from, once, where the file is read.

use flight::Num;
use std::path::{Path, PathBuf};
use thiserror::Error;
use tricyclic::TricyclicError;

/// Why a case could not be loaded or used. The message names the field and
/// the rule (`vehicle.ix must be > 0, got -3.37`); the file is added by
/// whoever read it ([`FileError`], or an error's context in a command).
#[derive(Debug, Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("cannot read the case file: {reason}")]
    Read {
        /// Why: the I/O error, or the file is not a regular file, too
        /// large or not UTF-8.
        reason: crate::input::InputError,
    },
    /// The TOML is malformed or does not fit the schema.
    #[error("{message}")]
    Parse {
        /// Where and what.
        message: String,
    },
    /// A value breaks a rule.
    #[error("{field} must be {rule}, got {value}")]
    Invalid {
        /// Dotted field path, e.g. `vehicle.ix`.
        field: String,
        /// The rule, phrased to follow "must be".
        rule: String,
        /// The offending value.
        value: String,
    },
    /// Two fields give the same thing (a coefficient as a scalar and as a
    /// Mach-table column).
    #[error("{first} and {second}: give one, got {first} = {value} and a column")]
    Conflict {
        /// The first field, e.g. `aero.cm_alpha`.
        first: String,
        /// The second field, e.g. `aero.mach_table.cm_alpha`.
        second: String,
        /// The first field's value.
        value: String,
    },
    /// Two fields that are each valid break a rule together (which of them
    /// is at fault the case cannot say, so both are named with their
    /// values).
    #[error("{fields}: {rule}")]
    Together {
        /// The fields with their values, `run.dt_s = 2 and run.t_end_s = 1.1`.
        fields: String,
        /// The rule they break together.
        rule: String,
    },
    /// A run's grid has more output points than a run may have
    /// (`crate::MAX_GRID_POINTS`), refused before anything is
    /// allocated for it.
    #[error(
        "{dt_field} = {} makes {} grid points over {t_end_field} = {}; at most {} are allowed",
        Num(*.dt),
        Num(*.points),
        Num(*.t_end),
        crate::MAX_GRID_POINTS
    )]
    GridPoints {
        /// `run.dt_s` or `--dt`.
        dt_field: &'static str,
        /// Its value.
        dt: f64,
        /// `run.t_end_s` or `--t-end`.
        t_end_field: &'static str,
        /// Its value.
        t_end: f64,
        /// The number of points the two make.
        points: f64,
    },
    /// The 6-DOF model rejected the case or its run failed. The message
    /// says why: the library's error is part of it, not a separate
    /// `source()` (hence the field name `reason`), so that a printed error
    /// chain states it once.
    #[error("{context}: {reason}")]
    Sixdof {
        /// What was being done.
        context: &'static str,
        /// Why.
        reason: sixdof::SixdofError,
    },
    /// The values are each valid but the theory has no solution for them.
    #[error("the tricyclic theory has no solution for this case: {reason}")]
    Theory {
        /// Why.
        reason: TricyclicError,
    },
    /// The deck file (`aero.deck.file`) cannot be read or breaks a rule of
    /// the deck's CSV form or of a deck: the message names the file, the
    /// line and the column.
    #[error("aero.deck.file: {}: {}{what}", path.display(), line.map_or_else(String::new, |l| format!("line {l}: ")))]
    DeckFile {
        /// The deck file, as found from the case file.
        path: PathBuf,
        /// The line at fault, where there is one.
        line: Option<usize>,
        /// What is wrong.
        what: String,
    },
    /// The time grid cannot be built.
    #[error("{reason}")]
    Grid {
        /// Why.
        reason: tricyclic::GridError,
    },
}

impl CaseError {
    /// This error in the file `path`.
    pub fn in_file(self, path: impl AsRef<Path>) -> FileError {
        FileError {
            path: path.as_ref().to_owned(),
            line: None,
            error: self,
        }
    }

    /// The dotted field the error blames, if it blames one that a case file
    /// writes (`vehicle.ix`, `aero.alpha_table.cm[3]`).
    pub fn field(&self) -> Option<&str> {
        match self {
            CaseError::Invalid { field, .. } => Some(field),
            CaseError::Conflict { first, .. } => Some(first),
            CaseError::DeckFile { .. } => Some("aero.deck.file"),
            _ => None,
        }
    }
}

/// A [`CaseError`] in a case file: `cases/x.toml: line 12: vehicle.ix must
/// be > 0, got -3.37` (the line where the file gives the field, when it
/// does).
#[derive(Debug, Error)]
#[error("{}: {}{error}", path.display(), line.map_or_else(String::new, |l| format!("line {l}: ")))]
pub struct FileError {
    /// The case file.
    pub path: PathBuf,
    /// The line of the field at fault, where the file gives it.
    pub line: Option<usize>,
    /// What is wrong with it. (The message holds it: it is not also the
    /// `source()`, so that a printed error chain says it once.)
    pub error: CaseError,
}
