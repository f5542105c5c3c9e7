//! The commands' results in memory, for programs that embed the tool (the
//! Python package): the same reports, as the JSON values the commands
//! print (`serde_json::Value`: the same numbers, without a text round
//! trip), and
//! the same histories, as the columns the commands' CSV files hold, read
//! back from the text those files would have (so that every number is the
//! command's to the bit).
//!
//! | function | the command it gives |
//! |---|---|
//! | [`theory()`] | `theory --json` and `theory --csv` |
//! | [`sixdof()`] | `sixdof --json` and `sixdof --csv` |
//! | [`compare()`] | `run`: `summary.json` and `history.csv` |
//! | [`fit()`] | `fit --json` |
//! | [`sweep()`] | `sweep`: `points.csv` |
//! | [`identify()`] | `identify --json` |
//!
//! [`sweep()`] and [`identify()`] take a [`Cancel`], which stops them
//! early (Ctrl-C in the Python package) with [`Interrupted`].

pub use crate::cancel::{Cancel, Interrupted};
use crate::identify::{self, Options, Spec};
use crate::report::comparison::Comparison;
use crate::report::fit::fit_case;
use crate::report::summary::CaseSummary;
use crate::report::theory::{TheoryReport, write_xi_csv};
use crate::sweep::{self, RunOptions, Sweep};
use anyhow::{Context, Result, anyhow, bail};
use num_complex::Complex64;
use std::path::Path;
use tricyclic::TimeGrid;
use tricyclic::fit::Observation;

/// The types an embedding program passes to these functions: a validated
/// case, the theory's method and model, and the fit's options.
pub use case::ValidCase;
pub use tricyclic::Method;
pub use tricyclic::budget::Model;
pub use tricyclic::fit::{Fit, FitOptions, FitOptionsError, FitTerms};

/// A column of a CSV the commands write: numbers (an empty cell is NaN)
/// or, where a cell is not a number, text.
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Every cell a number or empty.
    Numbers(Vec<f64>),
    /// Some cell is text.
    Text(Vec<String>),
}

/// A CSV's columns, in the file's order.
pub type Columns = Vec<(String, Column)>;

/// The columns of CSV text (a header and rows).
pub(crate) fn columns(csv_text: &[u8]) -> Result<Columns> {
    let mut reader = csv::Reader::from_reader(csv_text);
    let header: Vec<String> = reader.headers()?.iter().map(str::to_owned).collect();
    let mut cells: Vec<Vec<String>> = vec![Vec::new(); header.len()];
    for row in reader.records() {
        let row = row?;
        for (c, cell) in cells.iter_mut().zip(row.iter()) {
            c.push(cell.to_owned());
        }
    }
    Ok(header
        .into_iter()
        .zip(cells)
        .map(|(name, cells)| {
            let numbers: Option<Vec<f64>> = cells
                .iter()
                .map(|c| {
                    if c.is_empty() {
                        Some(f64::NAN)
                    } else {
                        c.parse::<f64>().ok()
                    }
                })
                .collect();
            let column = match numbers {
                Some(v) => Column::Numbers(v),
                None => Column::Text(cells),
            };
            (name, column)
        })
        .collect())
}

/// `theory --json` of `case` by `model` and `method` on its grid, with
/// the grid and xi on it (`theory --csv`'s columns).
pub fn theory(
    case: &ValidCase,
    model: Model,
    method: Method,
) -> Result<(serde_json::Value, TimeGrid, Columns)> {
    let grid = *case.grid();
    let (report, xi) = TheoryReport::with_history(case, model, method, &grid)?;
    let mut csv = Vec::new();
    write_xi_csv(&grid, &xi, &mut csv)?;
    Ok((serde_json::to_value(&report)?, grid, columns(&csv)?))
}

/// xi of `case` by `model` and `method` at `t_s`: the closed form at any
/// times for `vaughn1968`; the extended theory on the uniform grid from 0
/// that holds the times (an error where they lie on none).
pub fn theory_at(
    case: &ValidCase,
    model: Model,
    method: Method,
    t_s: &[f64],
) -> Result<Vec<Complex64>> {
    if let Some(t) = t_s.iter().find(|t| !t.is_finite()) {
        bail!("t_s: every time must be finite, got {}", flight::Num(*t));
    }
    match model {
        Model::Vaughn1968 => {
            let solution = case
                .solve(method)
                .map_err(|reason| case::CaseError::Theory { reason })?;
            Ok(t_s.iter().map(|&t| solution.xi(t)).collect())
        }
        Model::Extended => {
            let (grid, index) = crate::report::truth::common_grid(t_s).ok_or_else(|| {
                anyhow!(
                    "t_s: the extended theory is evaluated on a uniform grid from t = 0, and these times lie on none"
                )
            })?;
            let xi = tricyclic::budget::extended(case.theory(), &grid, method, case.segments())
                .map_err(|e| case.theory_error(e))?;
            Ok(index.iter().map(|&k| xi[k]).collect())
        }
    }
}

/// `sixdof --json` of `case` on its grid, and `sixdof --csv`'s columns.
pub fn sixdof(case: &ValidCase) -> Result<(serde_json::Value, Columns)> {
    let grid = *case.grid();
    let run = crate::report::sixdof::run(case, &grid)?;
    let report = crate::report::sixdof::SixdofReport::new(case, &run, &grid);
    let mut csv = Vec::new();
    crate::report::sixdof::write_history_csv(&run, case.units, &mut csv)?;
    Ok((serde_json::to_value(&report)?, columns(&csv)?))
}

/// `run`'s summary.json of `case` by `method` and its
/// history.csv's columns.
pub fn compare(case: &ValidCase, method: Method) -> Result<(serde_json::Value, Columns)> {
    let cmp = Comparison::sixdof(case, method, *case.grid())?;
    let summary = CaseSummary::with_fit(&cmp);
    let mut csv = Vec::new();
    crate::report::history_csv::write(&cmp, &mut csv)?;
    Ok((serde_json::to_value(&summary)?, columns(&csv)?))
}

/// A measured history of angles, as arrays: what [`fit()`] fits.
#[derive(Debug, Clone, Copy)]
pub struct Angles<'a> {
    /// What the report and its messages call it (the command line names
    /// the file).
    pub name: &'a str,
    /// The times (s), finite and increasing.
    pub t_s: &'a [f64],
    /// alpha (deg), NaN where not measured.
    pub alpha_deg: &'a [f64],
    /// beta (deg), NaN where not measured.
    pub beta_deg: &'a [f64],
}

/// `fit --json` of the history `angles` with `case`'s spin and starting
/// roots, and the fitted motion ([`Fit::xi`] at any time).
pub fn fit(
    case: &ValidCase,
    angles: Angles<'_>,
    model: Model,
    options: FitOptions,
) -> Result<(serde_json::Value, Fit)> {
    let Angles {
        name: history,
        t_s,
        alpha_deg,
        beta_deg,
    } = angles;
    if alpha_deg.len() != t_s.len() || beta_deg.len() != t_s.len() {
        bail!(
            "t_s, alpha_deg and beta_deg must have one length, got {}, {} and {}",
            t_s.len(),
            alpha_deg.len(),
            beta_deg.len()
        );
    }
    let mut obs = Vec::with_capacity(t_s.len());
    for (k, ((&t, &a), &b)) in t_s.iter().zip(alpha_deg).zip(beta_deg).enumerate() {
        if !t.is_finite() || (k > 0 && t <= t_s[k - 1]) {
            bail!(
                "t_s[{k}]: times must be finite and increasing, got {}",
                flight::Num(t)
            );
        }
        let angle = |name: &str, v: f64| -> Result<Option<f64>> {
            if v.is_nan() {
                Ok(None)
            } else if v.is_finite() {
                Ok(Some(v.to_radians()))
            } else {
                bail!("{name}[{k}]: an angle must be finite (NaN for a missing one), got {v}")
            }
        };
        let o = Observation {
            t_s: t,
            alpha_rad: angle("alpha_deg", a)?,
            beta_rad: angle("beta_deg", b)?,
        };
        if o.angles() > 0 {
            obs.push(o);
        }
    }
    let fitted = fit_case(case, history, &obs, model, options).map_err(|e| anyhow!("{e}"))?;
    let outcome = crate::report::fit::FitVerdict::of(&fitted.report);
    Ok((serde_json::to_value(&outcome)?, fitted.fit().clone()))
}

/// How [`sweep()`] runs: as `sweep --threads N [--resume]`, with a
/// progress bar on stderr or not, and a flag that stops it between points.
#[derive(Debug, Clone, Default)]
pub struct SweepRun {
    /// Worker threads (`None`: one per core).
    pub threads: Option<usize>,
    /// A progress bar on stderr.
    pub progress: bool,
    /// Continue from the journal of an interrupted run into the same
    /// folder (`--resume`).
    pub resume: bool,
    /// Set, it stops the sweep between points, the journal kept for
    /// `resume`; the sweep then ends with [`Interrupted`].
    pub cancel: Cancel,
}

/// The sweep `sweep` run into `out` as `how` says: its points.csv
/// columns, or, when every point failed, the error `sweep` exits 1 with
/// (its files written all the same).
pub fn sweep(sweep: &Sweep, out: &Path, how: &SweepRun) -> Result<Columns> {
    let options = RunOptions {
        out: out.to_owned(),
        threads: how.threads,
        shard: Default::default(),
        resume: how.resume,
        progress: how.progress,
        cancel: how.cancel.clone(),
    };
    let outcome = sweep::run(sweep, &options)?;
    {
        let _lock = crate::lock::lock_folder(out, crate::lock::Busy::Wait, "a sweep's page")?;
        crate::folder::write_pages_kept(out)?;
    }
    // As `sweep` exits 1: a sweep whose every point failed has no result.
    outcome.check()?;
    let bytes = std::fs::read(&outcome.points_csv)
        .with_context(|| format!("{}: cannot read", outcome.points_csv.display()))?;
    columns(&bytes)
}

/// `identify --json` of the fit file `path`, and whether it converged;
/// `cancel`, set, stops it before its next 6-DOF run, with [`Interrupted`].
pub fn identify(
    path: &Path,
    max_iterations: usize,
    cancel: &Cancel,
) -> Result<(serde_json::Value, bool)> {
    let mut spec = Spec::load(path)?;
    spec.cancel = cancel.clone();
    let report = identify::identify(
        &spec,
        Options {
            max_iterations,
            ..Options::default()
        },
    )
    .with_context(|| format!("{}: cannot identify", path.display()))?;
    // Its 6-DOF runs failed from the moment it was asked to stop: what it
    // returned is no answer.
    cancel.check()?;
    Ok((serde_json::to_value(&report)?, report.converged))
}

/// `case` as the table its file would hold, every default filled in and
/// its deck inline.
pub fn case_value(case: &ValidCase) -> Result<toml::Value> {
    Ok(toml::Value::try_from(case.case())?)
}

/// The case of the table `value` (a deck file it names is found relative
/// to `folder`), validated.
pub fn case_from_value(value: toml::Value, folder: &Path) -> Result<ValidCase> {
    Ok(ValidCase::from_table_in(value, folder)?)
}

/// `case` with the values at dotted paths (as a sweep sets them),
/// validated. A value that names a file (`aero.deck.file`) is read as the
/// case file would read it, relative to the case's folder
/// ([`ValidCase::folder`]: its file's, if it was loaded from one, else the
/// folder it was given, else the current folder), and its deck replaces
/// the case's ([`case::table`]); the new case keeps that folder.
pub fn with_values(case: &ValidCase, values: &[(String, toml::Value)]) -> Result<ValidCase> {
    let mut table = case_value(case)?;
    let mut files = case::table::Files::in_folder(case.folder());
    files
        .set(&mut table, values.iter().map(|(p, v)| (p, v.clone())))
        .map_err(|e| anyhow!("with_values: {e}"))?;
    let case = case::table::schema_check(table).map_err(|e| anyhow!("with_values: {e}"))?;
    Ok(ValidCase::new(case)?.in_folder(files.folder()))
}
