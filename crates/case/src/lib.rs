//! # case: the case format
//!
//! Case files: one vehicle, flight condition, initial state and run window,
//! in TOML. This crate reads, validates and changes them and builds both
//! models from them; it knows the two models and nothing of the comparison
//! above it.
//!
//! ```toml
//! name = "vaughn1968-tricyclic"          # letters, digits, '.', '_', '-'
//! description = "Vaughn 1968, Table I, tricyclic case"
//! units = "ft-slug-s"                    # or "m-kg-s"; sets g and atmosphere units
//! [vehicle]
//! ix = 3.37                              # roll moment of inertia (> 0)
//! i = 101.0                              # transverse moment of inertia Iyy = Izz (> 0, >= ix/2)
//! reference_area = 0.442                 # S (> 0)
//! reference_length = 0.75                # d (> 0)
//! [aero]
//! cm_alpha = -30.0                       # per rad
//! cm_q_plus_alphadot = -1400.0           # per unit (q d / 2V); default 0
//! cm_pbeta = 0.0                         # Magnus, per rad per unit (p d / 2V); default 0
//! cm_delta = 30.0                        # per rad of delta; default 0
//! delta_deg = 2.0                        # body-fixed asymmetry; default 0
//! phi_delta_deg = 0.0                    # its roll orientation; default 0
//! [aero.alpha_table]                     # optional: Cm against alpha_t, in place of cm_alpha
//! alpha_deg = [0.0, 10.0, 20.0]          # from 0, strictly increasing, at most 90
//! cm = [0.0, -5.8, -14.7]                # Cm(0) = 0
//! [aero.mach_table]                      # optional, 6-DOF: coefficients against Mach
//! mach = [3.0, 4.5, 6.0]                 # strictly increasing, >= 0, at least 2
//! cm_q_plus_alphadot = [-1300.0, -1400.0, -1500.0]  # then not also in [aero]
//! [flight]
//! dynamic_pressure = 400.35              # q' (> 0)
//! speed = 5000.0                         # V (> 0)
//! spin_rad_s = 37.7                      # p; default 0
//! flight_path_deg = 1.0                  # launch angle above horizontal (6-DOF); default 0
//! gravity = true                         # (6-DOF); default true
//! [initial]                              # all default 0
//! alpha_deg = 10.0
//! beta_deg = 0.0
//! alpha_dot_deg_s = 0.0
//! beta_dot_deg_s = 0.0
//! [run]
//! t_end_s = 1.1                          # (> 0)
//! dt_s = 0.05                            # output grid spacing (> 0, <= t_end_s)
//! ```
//!
//! Every table rejects unknown keys, so a misspelt key is an error that names
//! it. [`ValidCase::load`] reads, parses and validates a file and builds
//! both models from it, once: the 6-DOF's simulation and the theory's
//! conditions, which every command and every sweep point then uses. Each
//! error names the field and the rule it breaks, and the file it is in
//! ([`FileError`]).
//!
//! | module | holds |
//! |---|---|
//! | `schema` | the tables of a case file, their defaults, `[check]` |
//! | `validate` | the rules of each field |
//! | `blame` | the libraries' errors mapped to the fields they came from |
//! | [`bridge`] | the case fields each model's input types read |
//! | `deck` | `[aero.deck]`, inline or from its CSV file, and its scale factors |
//! | [`history`] | angle histories from CSV (fit, reference) |
//! | [`table`] | a case as a TOML table, values set on it by dotted path (a value that names a file read as the case file would read it), the schema check |
//! | [`input`] | the bounded readers of every input file (size limits, regular files, UTF-8) |
//! | `toml_error` | TOML errors as messages with the line and the key |
//! | `error` | [`CaseError`], [`FileError`] |
//!
//! A bundled case, loaded and built once; then the same text with a bad
//! value, whose error names the file, the line, the field and the rule:
//!
//! ```
//! use case::ValidCase;
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases/vaughn1968_tricyclic.toml");
//! let case = ValidCase::load(path)?;
//! assert_eq!(case.name(), "vaughn1968-tricyclic");
//! assert_eq!(case.grid().len(), 23); // t = 0, 0.05, ... 1.1 s
//! // The theory's M_alpha = q' S d Cm_alpha = 400.35 0.442 0.75 (-30).
//! let m_alpha = case.theory().coefficients().derivatives().m_alpha;
//! assert!((m_alpha - -3981.48075).abs() < 1e-9);
//!
//! let text = std::fs::read_to_string(path).unwrap().replace("ix = 3.37", "ix = -3.37");
//! let e = ValidCase::parse(&text, "x.toml").unwrap_err();
//! assert_eq!(e.error.field(), Some("vehicle.ix"));
//! assert_eq!(e.to_string(), "x.toml: line 9: vehicle.ix must be finite and > 0, got -3.37");
//! # Ok::<(), case::FileError>(())
//! ```

mod blame;
pub mod bridge;
pub(crate) mod deck;
pub(crate) mod error;
pub mod history;
pub mod input;
pub(crate) mod schema;
pub mod table;
mod toml_error;

pub use toml_error::{describe as describe_toml_error, plain as plain_message, shorten_numbers};
mod validate;

pub use deck::DeckSection;
pub use error::{CaseError, FileError};
pub use schema::{
    AeroSection, Case, CheckSection, DynamicPressureMode, FlightSection, InitialSection, Limits,
    MachTableSection, REPORT_AGREEMENT_PERCENT, ReferenceLimits, RunSection, SixdofSection,
    TheorySection, VehicleSection,
};
pub use sixdof::Units;

use blame::Validator;
use flight::{GridQuantity, Num};
use std::path::{Path, PathBuf};
use tricyclic::TimeGrid;
use tricyclic::conditions::Conditions;

/// Most output points a run's grid may have (docs/reference/case-file.md): a tenth
/// of the time grid's own limit, so that the grid-sized buffers of one run
/// (the 6-DOF's states, the theory's history, the CSV rows) stay within
/// a few hundred MB; the bundled cases use at most 1201. Checked in
/// validation, before anything is allocated for the grid, for a single run
/// as for every sweep point.
pub(crate) const MAX_GRID_POINTS: usize = 1_000_000;

/// What validation builds: both models and the case's grid.
pub(crate) struct Built {
    simulation: sixdof::Simulation,
    simulator: sixdof::Simulator,
    theory: Conditions,
    grid: TimeGrid,
}

/// A case that passed every rule, with both models built from it once: the
/// 6-DOF's simulator (its rigid body and launch state built), the theory's
/// conditions (its coefficients at launch solved) and the case's time grid.
#[derive(Debug, Clone)]
pub struct ValidCase {
    case: Case,
    simulation: sixdof::Simulation,
    simulator: sixdof::Simulator,
    theory: Conditions,
    grid: TimeGrid,
    /// The folder its input files are found relative to ([`Self::folder`]).
    folder: PathBuf,
}

impl ValidCase {
    /// Reads, parses and validates a case file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, FileError> {
        let path = path.as_ref();
        let text = crate::input::read_text(path, crate::input::CASE_MAX_BYTES, "a case file")
            .map_err(|reason| CaseError::Read { reason }.in_file(path))?;
        Self::parse(&text, path)
    }

    /// Parses and validates the text of the case file `path` (a deck file
    /// it names is found relative to the file's folder).
    pub fn parse(text: &str, path: impl AsRef<Path>) -> Result<Self, FileError> {
        let folder = path.as_ref().parent().unwrap_or(Path::new(""));
        Self::from_toml_in(text, folder).map_err(|e| {
            let line = e.field().and_then(|f| toml_error::line_of(text, f));
            FileError {
                line,
                ..e.in_file(path)
            }
        })
    }

    /// Parses and validates case text (a deck file it names is found
    /// relative to the current folder).
    pub fn from_toml(text: &str) -> Result<Self, CaseError> {
        Self::from_toml_in(text, Path::new(""))
    }

    /// Parses and validates case text whose deck file, if it names one, is
    /// found relative to `folder`.
    pub fn from_toml_in(text: &str, folder: &Path) -> Result<Self, CaseError> {
        let mut case: Case = toml::from_str(text).map_err(|e| CaseError::Parse {
            message: toml_error::describe(text, &e),
        })?;
        case.read_files(folder)?;
        Ok(Self::new(case)?.in_folder(folder))
    }

    /// Validates the case of the table `value` (a case file's tables as
    /// values, from a program rather than a file: Python's dicts), whose
    /// deck file, if it names one, is found relative to `folder`. A value
    /// that does not fit the schema is named by its dotted path.
    pub fn from_table_in(value: toml::Value, folder: &Path) -> Result<Self, CaseError> {
        let mut case: Case = crate::table::schema_value(value).map_err(|e| CaseError::Parse {
            message: e.to_string(),
        })?;
        case.read_files(folder)?;
        Ok(Self::new(case)?.in_folder(folder))
    }

    /// Validates a case and builds its models. Its files, were it to name
    /// any more ([`Self::folder`]), are found relative to the current
    /// folder: [`Self::in_folder`] says otherwise.
    pub fn new(case: Case) -> Result<Self, CaseError> {
        let Built {
            simulation,
            simulator,
            theory,
            grid,
        } = case.build()?;
        Ok(Self {
            case,
            simulation,
            simulator,
            theory,
            grid,
            folder: PathBuf::new(),
        })
    }

    /// The case, its input files found relative to `folder`.
    pub fn in_folder(mut self, folder: impl Into<PathBuf>) -> Self {
        self.folder = folder.into();
        self
    }

    /// The folder the case's input files are found relative to, and so a
    /// value that names a file when the case is changed
    /// ([`table::Files`]): a loaded case's file's folder, the folder a case
    /// from text or a table was given, else (empty) the current folder. It
    /// is kept as given: a relative folder is relative to the current
    /// folder when a file is read.
    pub fn folder(&self) -> &Path {
        &self.folder
    }

    /// The case as written (with its defaults).
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// The case, to change and validate again.
    pub fn into_case(self) -> Case {
        self.case
    }

    /// The case's name.
    pub fn name(&self) -> &str {
        &self.case.name
    }

    /// The 6-DOF's inputs, as the case gives them (to vary and build
    /// again: a run takes [`Self::simulator`]).
    pub fn simulation(&self) -> &sixdof::Simulation {
        &self.simulation
    }

    /// The 6-DOF, built once: every run of the case uses it.
    pub fn simulator(&self) -> &sixdof::Simulator {
        &self.simulator
    }

    /// The theory's conditions.
    pub fn theory(&self) -> &Conditions {
        &self.theory
    }

    /// The case's grid 0, dt, 2 dt, ... t_end.
    pub fn grid(&self) -> &TimeGrid {
        &self.grid
    }

    /// Segments of constant coefficients per output interval of the
    /// piecewise theory (`[theory] segments_per_output`).
    pub fn segments(&self) -> usize {
        self.case.theory.segments_per_output as usize
    }

    /// The run grid with optional overrides of t_end and dt (named
    /// `--t-end`, `--dt` in errors); the case's own without them.
    pub fn grid_with(
        &self,
        t_end_s: Option<f64>,
        dt_s: Option<f64>,
    ) -> Result<TimeGrid, CaseError> {
        match (t_end_s, dt_s) {
            (None, None) => Ok(self.grid),
            _ => self.case.grid_with(t_end_s, dt_s),
        }
    }

    /// The closed-form solution by `method`, or why the theory has none for
    /// the case by that method.
    pub fn solve(
        &self,
        method: tricyclic::Method,
    ) -> Result<tricyclic::Solution, tricyclic::TricyclicError> {
        let t = &self.theory;
        tricyclic::Solution::new(t.coefficients(), t.initial_yaw(), method)
    }

    /// A theory error as a case error: an input rule names its field; any
    /// other (double root, resonance) says the theory has no solution.
    pub fn theory_error(&self, e: tricyclic::TricyclicError) -> CaseError {
        self.case.theory_error(e)
    }
}

/// A valid case reads as the case it holds (its fields cannot be changed:
/// [`ValidCase::into_case`] and [`ValidCase::new`] make a changed one).
impl std::ops::Deref for ValidCase {
    type Target = Case;

    fn deref(&self) -> &Case {
        &self.case
    }
}

impl Case {
    /// Reads the files the case names (a deck file, relative to `folder`)
    /// into the case, so that the case holds every value it runs with.
    pub(crate) fn read_files(&mut self, folder: &Path) -> Result<(), CaseError> {
        match &mut self.aero.deck {
            Some(deck) => deck.read_file(folder),
            None => Ok(()),
        }
    }

    /// The run grid 0, dt, 2 dt, ... t_end, with optional overrides of
    /// t_end and dt (named `--t-end`, `--dt` in errors).
    pub fn grid_with(
        &self,
        t_end_s: Option<f64>,
        dt_s: Option<f64>,
    ) -> Result<TimeGrid, CaseError> {
        let v = Validator;
        let (t_end_name, t_end) = match t_end_s {
            Some(t) => ("--t-end", t),
            None => ("run.t_end_s", self.run.t_end_s),
        };
        let (dt_name, dt) = match dt_s {
            Some(d) => ("--dt", d),
            None => ("run.dt_s", self.run.dt_s),
        };
        v.positive(t_end_name, t_end)?;
        v.positive(dt_name, dt)?;
        if dt > t_end {
            return Err(CaseError::Together {
                fields: format!("{dt_name} = {} and {t_end_name} = {}", Num(dt), Num(t_end)),
                rule: format!("the spacing must be at most the window ({dt_name} <= {t_end_name})"),
            });
        }
        // The grid's own rules (finite, at most flight::MAX_POINTS points)
        // are flight's; the run's limit is the case's. Building a grid
        // allocates nothing: its points are counted here, before any buffer
        // is made for them.
        let points = match TimeGrid::new(0.0, t_end, dt) {
            Ok(grid) if grid.len() <= MAX_GRID_POINTS => return Ok(grid),
            Ok(grid) => grid.len() as f64,
            Err(e) => match e.quantity {
                // Beyond flight::MAX_POINTS: the count the two make.
                GridQuantity::Len | GridQuantity::Dt => (t_end / dt).floor() + 1.0,
                GridQuantity::TEnd | GridQuantity::T0 => return Err(CaseError::Grid { reason: e }),
            },
        };
        Err(CaseError::GridPoints {
            dt_field: dt_name,
            dt,
            t_end_field: t_end_name,
            t_end,
            points,
        })
    }
}
