//! Angle histories from CSV: what `fit --history` fits and what
//! `run --reference` and `check --reference` compare the theory with.
//!
//! # Format
//!
//! A header row, then one row per time; lines starting with `#` are
//! comments (for provenance). Three columns are read, by name (the others
//! are ignored): the time in seconds (default `t_s`), alpha and beta in
//! degrees in the non-rolling frame (defaults `alpha_deg`, `beta_deg`; the
//! report's convention, xi = beta + i alpha). Times must increase but need
//! not be uniform (range stations are not); an empty alpha or beta cell
//! means that angle was not measured at that time, and the row counts with
//! the angle it has (a row with neither is skipped). Any other cell that is
//! not a finite number is an error naming the file, the line and the
//! column.
//!
//! A `sixdof --csv` file holds two forms of the angles: `alpha_deg`,
//! `beta_deg` (atan2(w, u), asin(v / V)) and the total-angle form
//! `xi_alpha_deg`, `xi_beta_deg` that the theory describes and the built-in
//! comparison uses (docs/model.md §14). They differ at large angles, so
//! reading a file that has both with other columns gives a note.

mod range;
mod table;

pub use range::{AngleForm, POSITION_COLUMNS, POSITION_COLUMNS_IN, RangeHistory, RangeRecord};
use table::{Table, Wanted};

use flight::Num;
use num_complex::Complex64;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Most characters of a cell quoted in an error.
const QUOTED_CHARS: usize = 40;

/// A cell as an error quotes it: whole up to [`QUOTED_CHARS`] characters,
/// cut with an ellipsis beyond.
pub(crate) fn quoted(text: &str) -> String {
    if text.chars().count() <= QUOTED_CHARS {
        text.to_owned()
    } else {
        let head: String = text.chars().take(QUOTED_CHARS).collect();
        format!("{head}... ({} characters)", text.chars().count())
    }
}
use tricyclic::fit::Observation;

/// The names of the three columns read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Columns {
    /// Time (s).
    pub t: String,
    /// alpha (deg).
    pub alpha: String,
    /// beta (deg).
    pub beta: String,
}

impl Columns {
    /// Each of the three options names its own column.
    pub(crate) fn check(&self) -> Result<(), HistoryError> {
        let named = [
            ("--t-column", &self.t),
            ("--alpha-column", &self.alpha),
            ("--beta-column", &self.beta),
        ];
        for (i, (first_option, a)) in named.iter().enumerate() {
            if let Some((second_option, _)) = named[i + 1..].iter().find(|(_, b)| b == a) {
                return Err(HistoryError::SameColumn {
                    first_option,
                    second_option,
                    column: (*a).clone(),
                });
            }
        }
        Ok(())
    }
}

impl Default for Columns {
    fn default() -> Self {
        Self {
            t: "t_s".to_owned(),
            alpha: "alpha_deg".to_owned(),
            beta: "beta_deg".to_owned(),
        }
    }
}

/// The part of a history to read: times in `[t_start, t_end]`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Window {
    /// First time kept (s) [default: the first].
    pub t_start_s: Option<f64>,
    /// Last time kept (s) [default: the last].
    pub t_end_s: Option<f64>,
}

/// Why a history cannot be read. Every message starts with the file and,
/// for a cell, its line and column.
#[derive(Debug, Error)]
pub enum HistoryError {
    /// The file could not be read.
    #[error("{}: cannot read the history: {reason}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why: the I/O error, or the file is not a regular file, too
        /// large (`crate::input::HISTORY_MAX_BYTES`) or not UTF-8.
        reason: crate::input::InputError,
    },
    /// The text is not UTF-8 (a binary or Latin-1 file).
    #[error("{}:{}: column {column}: {}", path.display(), reason.line, reason.what())]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// The header's name of the column the byte is in (or `field N`).
        column: String,
        /// Where.
        reason: crate::input::NotUtf8,
    },
    /// The file has no header line.
    #[error("{}: empty: a history needs a header line naming its columns", path.display())]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// The header names a column twice, so which one is meant is unclear.
    #[error("{}:{line}: the header names column {column:?} twice (fields {first} and {second}); name each column once", path.display())]
    DuplicateColumn {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: u64,
        column: String,
        /// Its first field, from 1.
        first: usize,
        /// Its second field, from 1.
        second: usize,
    },
    /// Two of the three columns read are one.
    #[error(
        "{first_option} and {second_option} both name column {column:?}; each must name its own column"
    )]
    SameColumn {
        first_option: &'static str,
        second_option: &'static str,
        /// The column both name.
        column: String,
    },
    /// The CSV is malformed (e.g. a row of another length).
    #[error("{}:{line}: not a CSV row of the header's {width} fields: {reason}", path.display())]
    Malformed {
        /// The file.
        path: PathBuf,
        /// The line (from 1).
        line: u64,
        /// Fields in the header.
        width: usize,
        /// The CSV reader's reason.
        reason: String,
    },
    /// A column is missing from the header.
    #[error("{}:{line}: no column {column:?} in the header (it has {available}); name another with {option}", path.display())]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: u64,
        /// The column sought.
        column: String,
        /// The header's columns.
        available: String,
        /// The option that names it.
        option: &'static str,
    },
    /// A cell is not a finite number.
    #[error("{}:{line}: column {column}: {rule}, got {text:?}", path.display())]
    Cell {
        /// The file.
        path: PathBuf,
        line: u64,
        column: String,
        /// What the cell must be.
        rule: &'static str,
        /// The cell.
        text: String,
    },
    /// Times that do not increase.
    #[error("{}:{line}: column {column}: times must increase, got {} after {}", path.display(), Num(*t), Num(*previous))]
    NotIncreasing {
        /// The file.
        path: PathBuf,
        line: u64,
        /// The time column.
        column: String,
        /// This row's time.
        t: f64,
        /// The previous row's.
        previous: f64,
    },
    /// The header's angle columns do not say which angles the history
    /// holds (see [`RangeHistory`]).
    #[error("{}:{line}: {reason}", path.display())]
    Form {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: u64,
        /// What is wrong and what to do.
        reason: String,
    },
    /// A window that holds nothing.
    #[error("{}: {reason}", path.display())]
    Window {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
}

/// An angle history read from CSV.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    /// The file.
    pub path: PathBuf,
    /// The columns read.
    pub(crate) columns: Columns,
    /// The points (angles in rad), in time order.
    pub observations: Vec<Observation>,
    /// Each point's line in the file.
    pub lines: Vec<u64>,
    /// Notes on the columns read (see `TOTAL_ANGLE_COLUMNS`).
    pub notes: Vec<String>,
}

/// The columns of the total-angle form xi_6 of a `sixdof --csv` file, which
/// the built-in comparison uses (docs/model.md §14). Its `alpha_deg`,
/// `beta_deg` (atan2(w, u), asin(v / V)) differ from them at large angles.
pub(crate) const TOTAL_ANGLE_COLUMNS: [&str; 2] = ["xi_alpha_deg", "xi_beta_deg"];

impl History {
    /// Reads the history in `path`.
    pub fn read(path: &Path, columns: &Columns, window: Window) -> Result<Self, HistoryError> {
        let text = crate::input::read_bytes(path, crate::input::HISTORY_MAX_BYTES, "a history")
            .map_err(|reason| HistoryError::Read {
                path: path.to_owned(),
                reason,
            })?;
        Self::parse(&text, path, columns, window)
    }

    /// Parses history text; `path` names it in errors.
    pub fn parse(
        text: &[u8],
        path: &Path,
        columns: &Columns,
        window: Window,
    ) -> Result<Self, HistoryError> {
        columns.check()?;
        if let (Some(a), Some(b)) = (window.t_start_s, window.t_end_s)
            && a > b
        {
            return Err(HistoryError::Window {
                path: path.to_owned(),
                reason: format!("--t-start {a} is after --t-end {b}"),
            });
        }
        let wanted = [
            Wanted::angle(&columns.alpha, "--alpha-column"),
            Wanted::angle(&columns.beta, "--beta-column"),
        ];
        let table = Table::read(text, path, (&columns.t, "--t-column"), &wanted)?;
        let mut notes = Vec::new();
        if table.has(TOTAL_ANGLE_COLUMNS[0])
            && table.has(TOTAL_ANGLE_COLUMNS[1])
            && (columns.alpha != TOTAL_ANGLE_COLUMNS[0] || columns.beta != TOTAL_ANGLE_COLUMNS[1])
        {
            notes.push(format!(
                "{}: the file also has xi_alpha_deg and xi_beta_deg, the total-angle form of a 6-DOF history that the theory and the built-in comparison use (docs/model.md §14); {} and {} differ from it at large angles: to use it, give --alpha-column xi_alpha_deg --beta-column xi_beta_deg",
                path.display(),
                columns.alpha,
                columns.beta
            ));
        }
        let mut observations = Vec::new();
        let mut lines = Vec::new();
        for row in &table.rows {
            let t = row.t_s;
            let inside =
                window.t_start_s.is_none_or(|a| t >= a) && window.t_end_s.is_none_or(|b| t <= b);
            let (alpha, beta) = (row.values[0], row.values[1]);
            if !inside || (alpha.is_none() && beta.is_none()) {
                continue;
            }
            observations.push(Observation {
                t_s: t,
                beta_rad: beta.map(f64::to_radians),
                alpha_rad: alpha.map(f64::to_radians),
            });
            lines.push(row.line);
        }
        if observations.is_empty() {
            return Err(HistoryError::Window {
                path: path.to_owned(),
                reason: format!(
                    "no row with an angle in columns {} or {}{}",
                    columns.alpha,
                    columns.beta,
                    if window == Window::default() {
                        String::new()
                    } else {
                        " between --t-start and --t-end".to_owned()
                    }
                ),
            });
        }
        Ok(Self {
            path: path.to_owned(),
            columns: columns.clone(),
            observations,
            lines,
            notes,
        })
    }

    /// The times and xi = beta + i alpha (rad) of the points that have both
    /// angles, which an error |xi_theory - xi| needs; an error naming the
    /// file when there is none.
    pub fn complete_points(&self) -> Result<(Vec<f64>, Vec<Complex64>), HistoryError> {
        let (times, xi): (Vec<f64>, Vec<Complex64>) = self
            .observations
            .iter()
            .filter_map(|o| Some((o.t_s, Complex64::new(o.beta_rad?, o.alpha_rad?))))
            .unzip();
        if times.is_empty() {
            return Err(HistoryError::Window {
                path: self.path.clone(),
                reason: format!(
                    "no row has both {} and {}: the error needs both angles",
                    self.columns.alpha, self.columns.beta
                ),
            });
        }
        Ok((times, xi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<History, HistoryError> {
        History::parse(
            text.as_bytes(),
            Path::new("h.csv"),
            &Columns::default(),
            Window::default(),
        )
    }

    #[test]
    fn irregular_times_gaps_comments_and_empty_cells_are_read() {
        let h = parse(
            "# provenance\nt_s,alpha_deg,beta_deg,other\n0,1.5,0.5,x\n0.013,, 0.25,y\n0.5,2,,z\n0.6,,,\n",
        )
        .unwrap();
        assert_eq!(h.observations.len(), 3);
        assert_eq!(h.lines, vec![3, 4, 5]);
        assert_eq!(h.observations[1].alpha_rad, None);
        assert_eq!(h.observations[2].beta_rad, None);
        assert!((h.observations[0].alpha_rad.unwrap() - 1.5f64.to_radians()).abs() < 1e-15);
        assert_eq!(h.observations.iter().map(|o| o.angles()).sum::<usize>(), 4);
    }

    #[test]
    fn every_bad_cell_names_the_file_line_and_column() {
        let cases = [
            (
                "t_s,alpha_deg,beta_deg\n0,1,1\n0.1,nan,1\n",
                "h.csv:3: column alpha_deg: finite",
            ),
            (
                "t_s,alpha_deg,beta_deg\n0,1,1\n0.1,abc,1\n",
                "h.csv:3: column alpha_deg: a number",
            ),
            (
                "t_s,alpha_deg,beta_deg\n0,1,1\n,1,1\n",
                "h.csv:3: column t_s: a time is required",
            ),
            (
                "t_s,alpha_deg,beta_deg\n0,1,1\n0,1,1\n",
                "h.csv:3: column t_s: times must increase",
            ),
            ("t_s,alpha_deg\n0,1\n", "h.csv:1: no column \"beta_deg\""),
            (
                "t_s,alpha_deg,beta_deg\n0,1,1\n0.1,1\n",
                "h.csv:3: not a CSV row",
            ),
            (
                "t_s,alpha_deg,beta_deg\n0,inf,1\n",
                "h.csv:2: column alpha_deg: finite",
            ),
        ];
        for (text, want) in cases {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.starts_with(want), "{text:?}: {e}");
        }
    }

    #[test]
    fn a_window_keeps_its_times_and_an_empty_one_is_an_error() {
        let text = b"t_s,alpha_deg,beta_deg\n0,1,1\n1,1,1\n2,1,1\n";
        let cols = Columns::default();
        let w = Window {
            t_start_s: Some(0.5),
            t_end_s: Some(2.0),
        };
        let h = History::parse(text, Path::new("h.csv"), &cols, w).unwrap();
        let times = |h: &History| h.observations.iter().map(|o| o.t_s).collect::<Vec<_>>();
        assert_eq!(times(&h), [1.0, 2.0]);
        let w = Window {
            t_start_s: Some(5.0),
            t_end_s: None,
        };
        let e = History::parse(text, Path::new("h.csv"), &cols, w).unwrap_err();
        assert!(
            e.to_string().contains("between --t-start and --t-end"),
            "{e}"
        );
    }
}
