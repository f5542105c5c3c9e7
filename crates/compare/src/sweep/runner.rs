//! Running a sweep or one shard of it: the points in parallel, each row
//! journaled as it finishes, then `points.csv` in point order.

use super::journal::{self, SweepInfo};
use super::rows::csv_line;
use super::{MAX_THREADS, Sweep};
use crate::files::SweepOutput;
use crate::lock::{Busy, lock_folder};
use crate::report::cells::{cell, opt_cell};
use crate::report::columns::Group;
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use anyhow::{Context, Result, anyhow, bail};
use num_complex::Complex64;
use rayon::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// `--shard K/N`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 0-based.
    pub(crate) k: usize,
    /// Number of shards.
    pub(crate) n: usize,
}

impl Default for Shard {
    /// The whole sweep, `0/1`.
    fn default() -> Self {
        Self { k: 0, n: 1 }
    }
}

impl Shard {
    /// How many of `len` points are this shard's.
    pub(crate) fn count(&self, len: usize) -> usize {
        if self.k < len {
            (len - self.k - 1) / self.n + 1
        } else {
            0
        }
    }

    /// Whether point `k` is this shard's.
    pub(crate) fn holds(&self, k: usize) -> bool {
        k % self.n == self.k
    }
}

/// A `--shard` that is not K/N with 0 <= K < N.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("a shard is K/N with 0 <= K < N, got `{0}`")]
pub struct ShardError(pub String);

impl std::str::FromStr for Shard {
    type Err = ShardError;

    fn from_str(s: &str) -> std::result::Result<Self, ShardError> {
        let bad = || ShardError(s.to_owned());
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if n == 0 || k >= n {
            return Err(bad());
        }
        Ok(Self { k, n })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// How a sweep runs.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads, 1 to `MAX_THREADS` (None: rayon's default, one per
    /// core).
    pub threads: Option<usize>,
    /// Only this shard's points.
    pub shard: Shard,
    /// Continue from the journal.
    pub resume: bool,
    /// Show a progress bar (when stderr is a terminal).
    pub progress: bool,
    /// Stops the sweep between points when set: the points already
    /// computed stay in the journal, for `--resume` ([`run`] then ends
    /// with [`crate::cancel::Interrupted`]).
    pub cancel: crate::cancel::Cancel,
}

/// What [`run`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Outcome {
    /// The `points.csv` written.
    pub(crate) points_csv: PathBuf,
    /// The points in it (this shard's).
    pub(crate) points: usize,
    /// How many of them failed.
    pub(crate) failed: usize,
    /// The message of the first failed point, in point order (read back
    /// only when every point failed, to say why).
    pub(crate) first_failure: Option<String>,
}

impl Outcome {
    /// The outcome of the `points.csv` at `points_csv`, with `points`
    /// rows of which `failed` failed.
    pub(crate) fn of(points_csv: PathBuf, points: usize, failed: usize) -> Result<Self> {
        let first_failure = if points > 0 && failed == points {
            super::rows::first_failure(&points_csv)?
        } else {
            None
        };
        Ok(Self {
            points_csv,
            points,
            failed,
            first_failure,
        })
    }

    /// Whether every point failed (a sweep of no use: its base, or every
    /// value, breaks a rule, or every run fails).
    pub fn all_failed(&self) -> bool {
        self.points > 0 && self.failed == self.points
    }

    /// The failed points in words, when there are any: `3 of 200 points
    /// failed: see ...`; when every one failed, with the first's reason.
    pub fn failures(&self) -> Option<String> {
        let see = format!(
            "see the status and message columns of {}",
            self.points_csv.display()
        );
        if self.all_failed() {
            let why = self
                .first_failure
                .as_deref()
                .map_or_else(String::new, |m| format!(" (the first: {m})"));
            Some(format!(
                "every point failed, {} of {}{why}: {see}",
                self.failed, self.points
            ))
        } else if self.failed > 0 {
            Some(format!(
                "{} of {} points failed: {see}",
                self.failed, self.points
            ))
        } else {
            None
        }
    }

    /// An error when every point failed ([`Self::failures`]): a sweep
    /// with no result is not a sweep done.
    pub fn check(&self) -> Result<()> {
        match self.failures() {
            Some(message) if self.all_failed() => Err(anyhow!(message)),
            _ => Ok(()),
        }
    }
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: {} points, {} failed",
            self.points_csv.display(),
            self.points,
            self.failed
        )
    }
}

/// A part of a point's result in `points.csv`: a column group shared with
/// `summary.csv`, or a column of the sweep's own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    /// A shared group.
    Group(Group),
    /// `trim_arm_theory_deg`: |K3| of the chosen method.
    TrimArmTheory,
    /// `trim_arm_6dof_deg`: |K3| fitted to the 6-DOF with the theory's
    /// exponents ([`fitted_trim_arm`]).
    TrimArm6dof,
    /// `coefficient_change_per_period` ([`coefficient_change_per_period`]).
    CoefficientChange,
}

/// A point's result columns, between the axes and `status`, `message`: the
/// one list the header, the rows and the failed rows' width are built from.
const PARTS: [Part; 9] = [
    Part::Group(Group::Methods),
    Part::Group(Group::Extended),
    Part::Group(Group::Amplitude),
    Part::Group(Group::Fit),
    Part::Group(Group::Indicators),
    Part::TrimArmTheory,
    Part::TrimArm6dof,
    Part::CoefficientChange,
    Part::Group(Group::Steps),
];

impl Part {
    fn names(self) -> Vec<String> {
        match self {
            Part::Group(g) => g.names(),
            Part::TrimArmTheory => vec!["trim_arm_theory_deg".to_owned()],
            Part::TrimArm6dof => vec!["trim_arm_6dof_deg".to_owned()],
            Part::CoefficientChange => vec!["coefficient_change_per_period".to_owned()],
        }
    }

    fn width(self) -> usize {
        match self {
            Part::Group(g) => g.width(),
            _ => 1,
        }
    }
}

impl Sweep {
    /// The header of `points.csv`.
    pub(crate) fn columns(&self) -> Vec<String> {
        let mut c = vec!["index".to_owned()];
        c.extend(self.paths().iter().cloned());
        for part in PARTS {
            c.extend(part.names());
        }
        c.extend(["status", "message"].map(String::from));
        c
    }

    /// The `sweep.json` of `shard` of this sweep.
    pub(crate) fn info(&self, shard: Shard) -> SweepInfo {
        SweepInfo {
            name: self.file.name.clone(),
            fingerprint: self.fingerprint.clone(),
            points: self.len(),
            failed_points: None,
            shard: shard.to_string(),
            axes: self.paths().to_vec(),
            columns: self.columns(),
            description: self.file.description.clone(),
            axis_words: self
                .paths()
                .iter()
                .map(|p| super::axis_names::axis_label(p, self.facts.units))
                .collect(),
            method: self.file.method,
            agreement_percent: self.facts.agreement_percent,
        }
    }

    /// Point `k`'s CSV row (one line, with its newline).
    pub fn row(&self, k: usize) -> String {
        let mut fields: Vec<String> = vec![k.to_string()];
        fields.extend(self.points.values(k).iter().map(value_text));
        match crate::guard::guarded(&format!("point {k}"), || self.evaluate(k)) {
            Ok(values) => {
                fields.extend(values);
                fields.push("ok".to_owned());
                fields.push(String::new());
            }
            Err(e) => {
                let width = PARTS.iter().map(|p| p.width()).sum();
                fields.extend(std::iter::repeat_n(String::new(), width));
                fields.push("failed".to_owned());
                fields.push(format!("{e:#}"));
            }
        }
        csv_line(&fields)
    }

    /// The result fields of point `k` ([`PARTS`]).
    fn evaluate(&self, k: usize) -> Result<Vec<String>> {
        let case = self.case(k)?;
        let cmp = Comparison::sixdof(&case, self.file.method, *case.grid())
            .with_context(|| format!("point {k}"))?;
        let summary = CaseSummary::with_fit(&cmp);
        let mut out = Vec::new();
        for part in PARTS {
            match part {
                Part::Group(g) => g.fields(&summary, &mut out),
                Part::TrimArmTheory => {
                    out.push(cell(cmp.solution().arms().k3.norm().to_degrees()));
                }
                Part::TrimArm6dof => out.push(opt_cell(
                    fitted_trim_arm(&cmp).map(|k3| k3.norm().to_degrees()),
                )),
                Part::CoefficientChange => out.push(cell(coefficient_change_per_period(&cmp))),
            }
        }
        Ok(out)
    }
}

/// The trim arm of the 6-DOF: K1, K2, K3 fitted by least squares to xi_6 on
/// the grid with the theory's exponents m1, m2 and ip fixed.
fn fitted_trim_arm(cmp: &Comparison<'_>) -> Option<Complex64> {
    let roots = cmp.solution().roots();
    let terms = tricyclic::fit::FitTerms {
        trim: true,
        repose: false,
    };
    let arms = tricyclic::fit::arms(
        &cmp.times,
        &cmp.truth_xi,
        (roots.m1, roots.m2),
        cmp.solution().p(),
        terms,
    )?;
    Some(arms[2])
}

/// How much the coefficients change along the 6-DOF run, per nutation
/// period: the larger of the relative changes of q' (which scales M_alpha)
/// and of p, divided by the run's length in periods 2 pi / |w1|.
fn coefficient_change_per_period(cmp: &Comparison<'_>) -> f64 {
    let Some(run) = cmp.truth.run() else {
        return f64::NAN;
    };
    let (first, last) = (&run.samples[0], &run.samples[run.samples.len() - 1]);
    let dq = (last.dynamic_pressure / first.dynamic_pressure - 1.0).abs();
    let dp = if first.rates_rad_s[0] != 0.0 {
        (last.rates_rad_s[0] / first.rates_rad_s[0] - 1.0).abs()
    } else {
        0.0
    };
    let w1 = cmp.solution().roots().m1.im.abs();
    let periods = (last.t_s - first.t_s) * w1 / (2.0 * std::f64::consts::PI);
    if periods > 0.0 {
        dq.max(dp) / periods
    } else {
        0.0
    }
}

fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(x) => cell(*x),
        other => other.to_string(),
    }
}

/// `--threads N` within 1 to [`MAX_THREADS`].
pub(super) fn check_threads(threads: Option<usize>) -> Result<()> {
    match threads {
        Some(n) if !(1..=MAX_THREADS).contains(&n) => {
            bail!("--threads must be between 1 and {MAX_THREADS}, got {n}")
        }
        _ => Ok(()),
    }
}

/// Before `--resume` adopts anything in `out`: the directory's `sweep.json`
/// must be this one (same fingerprint, shard and columns), or, when there is
/// none, there must be nothing to adopt.
fn check_resume(out: &Path, info: &SweepInfo) -> Result<()> {
    let info_path = out.join(SweepOutput::Info.name());
    let adoptable: Vec<PathBuf> = [SweepOutput::Journal, SweepOutput::Points]
        .iter()
        .map(|f| out.join(f.name()))
        .filter(|f| f.exists())
        .collect();
    if !info_path.exists() {
        if let Some(f) = adoptable.first() {
            bail!(
                "{}: missing, so --resume will not adopt {} (it may be another sweep's); \
                 remove it, or the directory, to start afresh",
                info_path.display(),
                f.display()
            );
        }
        return Ok(());
    }
    let old = journal::read_info(out).context("--resume needs the sweep.json of this sweep")?;
    // What the page says of it (description, method, agreement) may change
    // between the runs; the points may not.
    fn points_of(i: &SweepInfo) -> (&str, &str, usize, &str, &[String], &[String]) {
        (
            &i.name,
            &i.fingerprint,
            i.points,
            &i.shard,
            &i.axes,
            &i.columns,
        )
    }
    if points_of(&old) != points_of(info) {
        bail!(
            "{}: --resume of another sweep or shard: it records `{}` (fingerprint {}, {} points, \
             shard {}), this is `{}` (fingerprint {}, {} points, shard {}); \
             remove the directory to start afresh",
            info_path.display(),
            old.name,
            old.fingerprint,
            old.points,
            old.shard,
            info.name,
            info.fingerprint,
            info.points,
            info.shard
        );
    }
    Ok(())
}

/// Runs a sweep (or its shard) into `options.out`, then, for a whole sweep,
/// draws its figures (`super::plots::draw`); the caller writes the
/// folder's page, which reads the sweep back
/// (`super::page::read`).
pub fn run(sweep: &Sweep, options: &RunOptions) -> Result<Outcome> {
    check_threads(options.threads)?;
    let out = &options.out;
    let shard = options.shard;
    let mut info = sweep.info(shard);
    let width = info.columns.len();
    let journal_path = out.join(SweepOutput::Journal.name());
    let points_path = out.join(SweepOutput::Points.name());
    // One sweep at a time in a folder: a second would compute every point
    // again, or mix two sweeps' files.
    crate::output::create_folder(out)?;
    let _lock = lock_folder(out, Busy::Refuse, &format!("sweep {}", sweep.file.name))?;
    if options.resume {
        check_resume(out, &info)?;
    } else if journal_path.exists() {
        bail!(
            "{}: a sweep was interrupted here; give --resume to finish it, or remove the directory",
            journal_path.display()
        );
    }
    if !options.resume {
        // An earlier points.csv must not outlive the sweep.json it belonged to.
        crate::output::remove_if_exists(&points_path)?;
    }
    journal::write_info(out, &info)?;

    // On --resume, the points of an earlier complete points.csv of this
    // sweep (checked against sweep.json) count as done too. Only which of
    // the shard's points are done is held while the points run, one flag
    // each; the rows are read again at the end.
    let mine = shard.count(sweep.len());
    let mut done = vec![false; mine];
    let mut mark = |rows: Vec<journal::RowAt>| {
        for k in rows.into_iter().map(|r| r.k) {
            if k < sweep.len() && shard.holds(k) {
                done[(k - shard.k) / shard.n] = true;
            }
        }
    };
    let adopt_points = options.resume && points_path.exists();
    if adopt_points {
        mark(journal::read_rows(&points_path, width, 1)?);
    }
    let journaled = if options.resume {
        journal::read_journal(&journal_path, width, &sweep.fingerprint)?
    } else {
        Default::default()
    };
    let fresh = journaled.is_empty();
    mark(journaled);
    let pending = done.iter().filter(|d| !**d).count();
    let journal = journal::open_journal(&journal_path, fresh, &sweep.fingerprint)?;
    let journal = Mutex::new(journal);
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(pending as u64),
        if options.progress {
            indicatif::ProgressDrawTarget::stderr()
        } else {
            indicatif::ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} points, {per_sec}, ETA {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let work = || -> Result<()> {
        (0..mine)
            .into_par_iter()
            .filter(|&i| !done[i])
            .map(|i| shard.k + i * shard.n)
            .try_for_each(|k| -> Result<()> {
                options.cancel.check()?;
                let line = sweep.row(k);
                let mut j = journal
                    .lock()
                    .map_err(|_| anyhow!("a worker panicked while writing the journal"))?;
                j.write_all(line.as_bytes())
                    .and_then(|()| j.flush())
                    .map_err(|e| {
                        let path = journal_path.display().to_string();
                        crate::terminal::Unwritten::new(path, journal::JOURNAL_KEPT, e)
                    })?;
                bar.inc(1);
                Ok(())
            })
    };
    match options.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .context("cannot start the worker threads")?
            .install(work)?,
        None => work()?,
    }
    bar.finish_and_clear();
    drop(journal);
    drop(done);
    // The rows by where they lie, not held: the journal's (source 0), and
    // an adopted points.csv's (source 1), which wins for a point in both.
    let mut rows = journal::read_journal(&journal_path, width, &sweep.fingerprint)?;
    if adopt_points {
        rows.extend(journal::read_rows(&points_path, width, 1)?);
    }
    rows.retain(|r| r.k < sweep.len() && shard.holds(r.k));
    rows.sort_by_key(|r| (r.k, std::cmp::Reverse(r.source)));
    rows.dedup_by_key(|r| r.k);
    if rows.len() != mine {
        bail!(
            "{}: the journal lacks {} of the shard's {mine} points after the run",
            journal_path.display(),
            mine - rows.len()
        );
    }
    // Written beside points.csv and renamed over it: the adopted file is
    // read until the new one is complete.
    let failed = journal::write_rows(
        &points_path,
        &info.columns,
        &[&journal_path, &points_path],
        &rows,
    )?;
    info.failed_points = Some(failed);
    journal::write_info(out, &info)?;
    std::fs::remove_file(&journal_path)
        .with_context(|| format!("{}: cannot remove", journal_path.display()))?;
    if shard.n == 1 {
        super::plots::draw(out, sweep)?;
    }
    Outcome::of(points_path, mine, failed)
}
