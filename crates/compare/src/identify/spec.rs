//! The fit file of identification from flights:
//!
//! ```toml
//! name = "range-cubic"
//! description = "..."
//! free = ["aero.cm_alpha", "aero.cm_alpha3", "aero.cm_q_plus_alphadot"]  # dotted paths, as in sweeps
//!
//! [[flight]]
//! case = "cases/x.toml"        # relative to the fit file
//! history = "data/shot1.csv"   # the fit command's history format
//! set = { "flight.speed" = 2800.0, "initial.alpha_deg" = 12.0 }   # optional, per flight
//! free_initial = ["alpha_deg", "beta_deg", "alpha_dot_deg_s", "beta_dot_deg_s"]  # the default; "spin_rad_s", "speed", "flight_path_deg" may be added
//! angles = "body"              # optional: which angle columns to read when the history has several pairs
//! sigma = { angles_deg = 0.02, position = 0.01 }   # optional: the noise of each channel (else estimated)
//! ```
//!
//! A history's header says which angles it holds and whether it has
//! positions (`case::history::RangeHistory`: `alpha_deg`, `beta_deg`;
//! `xi_alpha_deg`, `xi_beta_deg`; or `theta_deg`, `psi_deg`; and `x`, `y`,
//! `z`). `sigma` gives the standard deviation of the angles' noise (deg) and
//! of the positions' (the case's length unit); a channel without one has it
//! estimated from the residuals.
//!
//! The free coefficients are shared by every flight; each flight's case with
//! its `set` values gives everything else, and its initial state (the
//! `free_initial` fields) is its own. [`Spec::load`] reads and checks the
//! file, every flight's case (with its deck file read in) and history, and
//! that every free path is a numeric field of every flight's case; each
//! error names the fit file, the flight and the field. A `set` value that
//! names a file (`aero.deck.file`) is read relative to the flight's case
//! file's folder, as that case would read it, and its deck replaces the
//! case's (`case::table::Files`); values at a path inside another's are
//! refused.

use anyhow::{Context, Result, anyhow, bail};
use case::ValidCase;
use case::describe_toml_error;
use case::history::{AngleForm, RangeHistory};
use case::input;
use case::table::{Files, case_table, names_a_file, schema_check, set_path};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use tricyclic::fit::Observation;

/// The fit file as written (module docs).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitFile {
    /// A short name (letters, digits, '.', '_', '-').
    pub(crate) name: String,
    /// Where the flights come from.
    #[serde(default)]
    pub(crate) description: String,
    /// The coefficients every flight shares, by dotted case path.
    pub(crate) free: Vec<String>,
    #[serde(rename = "flight")]
    pub(crate) flights: Vec<FlightEntry>,
}

/// One `[[flight]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightEntry {
    /// The case file, relative to the fit file.
    pub(crate) case: String,
    /// The measured history, relative to the fit file.
    pub(crate) history: String,
    /// Case values of this flight, by dotted path.
    #[serde(default)]
    pub(crate) set: BTreeMap<String, toml::Value>,
    /// The initial state fitted for this flight.
    #[serde(default = "default_free_initial")]
    pub(crate) free_initial: Vec<InitialParameter>,
    /// Which angle columns to read, when the history has several pairs.
    #[serde(default)]
    pub(crate) angles: Option<AngleForm>,
    /// The noise of each channel.
    #[serde(default)]
    pub(crate) sigma: Sigma,
}

/// The noise of a flight's channels (`sigma = { ... }`): `None` where it is
/// to be estimated from the residuals.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sigma {
    /// The angles' standard deviation (deg).
    pub(crate) angles_deg: Option<f64>,
    /// The positions' standard deviation (the case's length unit).
    pub(crate) position: Option<f64>,
}

/// A part of a flight's initial state that is fitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialParameter {
    /// alpha0 (deg).
    AlphaDeg,
    /// beta0 (deg).
    BetaDeg,
    /// alpha0' (deg/s).
    AlphaDotDegS,
    /// beta0' (deg/s).
    BetaDotDegS,
    /// The launch spin (rad/s).
    SpinRadS,
    /// The launch speed (the case's speed unit).
    Speed,
    /// The launch flight-path angle (deg).
    FlightPathDeg,
}

impl InitialParameter {
    /// Its name in `free_initial`.
    pub fn name(self) -> &'static str {
        match self {
            InitialParameter::AlphaDeg => "alpha_deg",
            InitialParameter::BetaDeg => "beta_deg",
            InitialParameter::AlphaDotDegS => "alpha_dot_deg_s",
            InitialParameter::BetaDotDegS => "beta_dot_deg_s",
            InitialParameter::SpinRadS => "spin_rad_s",
            InitialParameter::Speed => "speed",
            InitialParameter::FlightPathDeg => "flight_path_deg",
        }
    }

    /// The case field it sets.
    pub(crate) fn path(self) -> &'static str {
        match self {
            InitialParameter::AlphaDeg => "initial.alpha_deg",
            InitialParameter::BetaDeg => "initial.beta_deg",
            InitialParameter::AlphaDotDegS => "initial.alpha_dot_deg_s",
            InitialParameter::BetaDotDegS => "initial.beta_dot_deg_s",
            InitialParameter::SpinRadS => "flight.spin_rad_s",
            InitialParameter::Speed => "flight.speed",
            InitialParameter::FlightPathDeg => "flight.flight_path_deg",
        }
    }

    /// Every parameter.
    pub(crate) const ALL: [InitialParameter; 7] = [
        InitialParameter::AlphaDeg,
        InitialParameter::BetaDeg,
        InitialParameter::AlphaDotDegS,
        InitialParameter::BetaDotDegS,
        InitialParameter::SpinRadS,
        InitialParameter::Speed,
        InitialParameter::FlightPathDeg,
    ];
}

fn default_free_initial() -> Vec<InitialParameter> {
    vec![
        InitialParameter::AlphaDeg,
        InitialParameter::BetaDeg,
        InitialParameter::AlphaDotDegS,
        InitialParameter::BetaDotDegS,
    ]
}

/// One flight, loaded: its case as a table with its `set` values (and its
/// deck file read in), that case validated, and its history.
#[derive(Debug, Clone)]
pub struct LoadedFlight {
    /// The case table every trial point of the fit starts from.
    pub(crate) base: toml::Value,
    /// The case with its `set` values, validated and built.
    pub case: ValidCase,
    /// The measured history.
    pub history: RangeHistory,
    /// Its stations with an angle in the theory's form, each with its index
    /// in the history (for the linear fit), or why there are none.
    pub(crate) theory_data: Result<Vec<(usize, Observation)>, String>,
    /// The initial state fitted.
    pub free_initial: Vec<InitialParameter>,
    /// The noise of its channels, as the fit file gives it.
    pub(crate) sigma: Sigma,
}

/// A fit file, read and checked, with its flights loaded.
#[derive(Debug, Clone)]
pub struct Spec {
    /// The file as written.
    pub(crate) file: FitFile,
    /// Where it was read from.
    pub(crate) path: PathBuf,
    /// The flights, in the file's order.
    pub flights: Vec<LoadedFlight>,
    /// Set, every later 6-DOF run of the identification fails at once
    /// (the caller was interrupted), so that it ends within a run.
    pub(crate) cancel: crate::cancel::Cancel,
}

impl Spec {
    /// Reads and checks the fit file `path` and loads its flights (module
    /// docs).
    pub fn load(path: &Path) -> Result<Self> {
        let at = path.display().to_string();
        // The reason's own text, not a chain: it already holds its cause.
        let text = input::read_text(path, input::CASE_MAX_BYTES, "a fit file")
            .map_err(|e| anyhow!("{at}: cannot read the fit file: {e}"))?;
        let file: FitFile = toml::from_str(&text)
            .map_err(|e| anyhow!("{at}: {}", describe_toml_error(&text, &e)))?;
        file.check().map_err(|e| anyhow!("{at}: {e}"))?;
        let folder = path.parent().unwrap_or(Path::new(""));
        let flights = file
            .flights
            .iter()
            .enumerate()
            .map(|(k, f)| {
                load_flight(folder, f, &file.free)
                    .with_context(|| format!("{at}: flight[{k}] ({})", f.case))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            file,
            path: path.to_owned(),
            flights,
            cancel: Default::default(),
        })
    }
}

impl FitFile {
    /// The file's own rules: a name, at least one free coefficient and one
    /// flight, nothing given twice, no initial state among the shared
    /// coefficients.
    fn check(&self) -> Result<()> {
        let name_ok = !self.name.is_empty()
            && self.name.len() <= 255
            && !self.name.starts_with('.')
            && self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'));
        if !name_ok {
            bail!(
                "name must be 1 to 255 letters, digits, '.', '_' and '-', not starting with '.', got {:?}",
                self.name
            );
        }
        if self.free.is_empty() {
            bail!(
                "free must name at least one coefficient (a dotted case path, e.g. \"aero.cm_alpha\")"
            );
        }
        for (i, p) in self.free.iter().enumerate() {
            if self.free[..i].contains(p) {
                bail!("free names {p} twice");
            }
            let initial = InitialParameter::ALL.into_iter().find(|q| q.path() == p);
            if let Some(q) = initial {
                bail!(
                    "free names {p}, which is each flight's own initial state: give it in the flights' free_initial (\"{}\")",
                    q.name()
                );
            }
        }
        if self.flights.is_empty() {
            bail!("no [[flight]]: give at least one flight (a case and its history)");
        }
        for (k, f) in self.flights.iter().enumerate() {
            for (i, q) in f.free_initial.iter().enumerate() {
                if f.free_initial[..i].contains(q) {
                    bail!("flight[{k}].free_initial names {} twice", q.path());
                }
            }
            for (name, v) in [
                ("angles_deg", f.sigma.angles_deg),
                ("position", f.sigma.position),
            ] {
                if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
                    bail!("flight[{k}].sigma.{name} must be > 0 and finite, got {v}");
                }
            }
            if let Some(p) = f.set.keys().find(|p| self.free.contains(p)) {
                bail!(
                    "flight[{k}].set sets {p}, which free shares between the flights: give it once, as a start in the case"
                );
            }
        }
        Ok(())
    }
}

pub(crate) use case::table::value_at;

/// Loads one flight: its case (deck file read in) with its `set` values,
/// validated; every free path probed as a number on it; its history.
fn load_flight(folder: &Path, f: &FlightEntry, free: &[String]) -> Result<LoadedFlight> {
    let case_path = folder.join(&f.case);
    let valid = ValidCase::load(&case_path)?;
    let file_table = case_table(&case_path, &valid)?;
    // A set value that names a file (`aero.deck.file`) is read relative to
    // the flight's case's folder, as that case file would read it.
    let mut files = Files::in_folder(case_path.parent().unwrap_or(Path::new("")));
    // Each value on its own (after those that name a file, which the
    // others may change), so that a wrong type names its path.
    let file_sets: Vec<(&String, toml::Value)> = f
        .set
        .iter()
        .filter(|(p, _)| names_a_file(p))
        .map(|(p, v)| (p, v.clone()))
        .collect();
    for (p, v) in &f.set {
        let mut probe = file_table.clone();
        let before = if names_a_file(p) {
            &[][..]
        } else {
            &file_sets[..]
        };
        files
            .set(&mut probe, before.iter().cloned().chain([(p, v.clone())]))
            .map_err(|e| anyhow!("set {p}: {e}"))?;
        schema_check(probe).with_context(|| format!("set {p}"))?;
    }
    let mut base = file_table.clone();
    files
        .set(&mut base, f.set.iter().map(|(p, v)| (p, v.clone())))
        .map_err(|e| anyhow!("set: {e}"))?;
    let case = schema_check(base.clone()).map_err(|e| anyhow!("set: {e}"))?;
    let case = ValidCase::new(case)
        .context("the case with its set values")?
        .in_folder(files.folder());
    let paths: Vec<&str> = free
        .iter()
        .map(String::as_str)
        .chain(f.free_initial.iter().map(|q| q.path()))
        .collect();
    for p in paths {
        let mut probe = base.clone();
        set_path(&mut probe, p, toml::Value::Float(1.0))
            .with_context(|| format!("free path {p}"))?;
        schema_check(probe)
            .with_context(|| format!("free path {p} is not a number field of the case"))?;
    }
    let filled = toml::Value::try_from(case.case()).context("the case as a table")?;
    for p in free {
        if value_at(&filled, p).is_none() {
            bail!("free path {p} has no value in the case: give the case a start value for it");
        }
    }
    let history_path = folder.join(&f.history);
    // Positions whose columns name ft or m (as `sixdof --csv` writes
    // them) in the case's length unit.
    let history = RangeHistory::read(&history_path, f.angles)?.in_units(case.units);
    if let Some((r, line)) = history
        .records
        .iter()
        .zip(&history.lines)
        .find(|(r, _)| r.t_s < 0.0)
    {
        bail!(
            "{}:{line}: column t_s: the time {} s is before launch: the 6-DOF starts at t = 0, so a history's times must be >= 0",
            history_path.display(),
            flight::Num(r.t_s)
        );
    }
    if f.sigma.position.is_some() && !history.has_positions {
        bail!(
            "sigma.position is given, but {} has no position column (x, y or z; x_ft or x_m, ...)",
            history_path.display()
        );
    }
    let theory_data = crate::report::range::theory_observations(&case, &history);
    Ok(LoadedFlight {
        base,
        case,
        history,
        theory_data,
        free_initial: f.free_initial.clone(),
        sigma: f.sigma,
    })
}
