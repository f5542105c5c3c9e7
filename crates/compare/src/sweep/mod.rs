//! Parameter sweeps: where the theory holds.
//!
//! A sweep file names a base case and axes; each axis sets one case field by
//! its dotted path over a list, a linear or logarithmic range, or random or
//! Latin-hypercube samples:
//!
//! ```toml
//! name = "small-angle"              # letters, digits, '.', '_', '-'
//! description = "..."
//! base = "../cases/vaughn1968_tricyclic_nogravity.toml"   # relative to this file
//! method = "exact"                  # the method of the plots [default exact]
//!
//! [[axes]]
//! path = "initial.alpha_deg"
//! linspace = [1.0, 40.0, 40]        # start, stop, number of values
//! [[axes]]
//! path = "sixdof.angle_law"
//! values = ["linear-total-angle", "sine"]
//! # logspace = [1e-3, 1.0, 7]       geometric, start and stop > 0
//! # random = [-100.0, 0.0]          uniform samples
//! # latin = [0.5, 1.5]              Latin-hypercube samples
//!
//! [sampling]                        # needed by random and latin axes
//! num = 64
//! seed = 1
//! ```
//!
//! Each axis table has a `path` and exactly one of `values`, `linspace`,
//! `logspace`, `random` and `latin` (`Axis`). The points are the product of
//! the list and range axes, in file order with the last axis varying fastest,
//! times the `sampling.num` samples of the random and Latin-hypercube axes
//! (drawn jointly, one sample index per point, varying fastest of all). They
//! are generated from their index when run ([`points`]), never all held.
//! An axis in rad/s may also say `per = "omega1"`: the figures then draw it
//! over the base case's nutation frequency w1 (a spin as p/w1, with roll
//! resonance at 1); points.csv and sweep.json keep its own values, and the
//! fingerprint leaves it out (it changes no point).
//!
//! Refused before any point runs: a name that is not one plain file name
//! (it names `results/sweeps/<name>`), no axes, an axis path given twice or
//! inside another's, a wrong path or a value of the wrong type (every value
//! of a `values` axis is checked against the case schema), a range with a
//! non-finite bound, `num` = 0, a logspace bound <= 0, random or latin with
//! low >= high, `per` other than `"omega1"` or on an axis not in rad/s (or
//! over a base case without a nutation frequency), and sweeps beyond the
//! caps:
//!
//! - `MAX_POINTS` = 10,000,000 points in a sweep, and so values on an axis;
//! - `MAX_SAMPLES` = 1,000,000 for `sampling.num`, and `MAX_SAMPLE_VALUES`
//!   = 10,000,000 samples over all sampled axes (they are held, 8 bytes each);
//! - `MAX_THREADS` = 256 for `--threads`.
//!
//! A value that breaks a case rule, or a run that fails (tumbling, step-size
//! underflow), is a failed point, recorded with its reason while the sweep
//! goes on; `sweep.json`'s `failed_points` counts them, and a sweep whose
//! every point failed has no result ([`Outcome::check`]: `sweep` exits 1).
//!
//! Every value a point sets reaches the case its models run
//! ([`case::table::Files`]): a value that names a file (`aero.deck.file`)
//! is read relative to the base case's folder, when the sweep is loaded
//! (each file once; one that cannot be read, or breaks a deck rule,
//! refuses the sweep), and its deck replaces the base's; the fingerprint
//! holds what was read.
//!
//! # Output (`DIR/points.csv`)
//!
//! One row per point, in point order whatever the thread count: `index`, each
//! axis value (column named by its path), then for every method M (`-` as
//! `_`) `M_rel_max`, `M_max_abs_deg`, `M_rms_deg`, `M_t_at_max_s`,
//! `M_alpha_max_abs_deg`, `M_beta_max_abs_deg`; the validity indicators
//! `s_g`, `tau`, `lambda_over_omega`, `damping_in_radical`, `binomial`,
//! `p_over_omega1`, `trim_amplification`; the trim arm of the theory and as
//! fitted to the 6-DOF, `trim_arm_theory_deg`, `trim_arm_6dof_deg`; the
//! coefficients' change along the run, `coefficient_change_per_period`; the
//! 6-DOF's `rhs_evals`, `accepted_steps`, `rejected_steps`; `status` (`ok` or
//! `failed`) and `message`.
//!
//! `DIR/sweep.json` (`SweepInfo`) records the sweep's name, its
//! `fingerprint`, point count, how many failed (`failed_points`, once
//! `points.csv` is written), shard, axis paths and columns.
//! Rows are appended and flushed to `DIR/points.journal.csv` as points
//! finish, after a first line `fingerprint,<16 hex digits>`; `points.csv` is
//! written from it, sorted, when the sweep is complete, and the journal
//! removed. After a crash or kill, `--resume` runs only the points missing
//! from the journal (and from an earlier complete `points.csv` of the same
//! sweep); the final `points.csv` is byte-identical to an uninterrupted
//! run's. `--resume` adopts a journal or `points.csv` only beside a readable
//! `sweep.json` of the same fingerprint and shard, and a journal only of that
//! fingerprint. `--shard K/N` runs the points whose index is K modulo N, and
//! `merge` combines shard directories of one fingerprint into the
//! `points.csv` of the whole sweep. Every file is written under a temporary
//! name unique to the process, then renamed. The figures are drawn by
//! `plots`.

mod axis_names;
pub(crate) mod fingerprint;
mod heat_map;
mod journal;
pub(crate) mod page;
pub(crate) mod plots;
pub mod points;
mod rows;
mod runner;
pub(crate) mod spec;
mod table;

pub(crate) use journal::merge;
pub(crate) use points::Points;
pub use runner::{Outcome, RunOptions, Shard, run};
pub(crate) use spec::{Axis, SweepFile};

use anyhow::{Context, Result, anyhow, bail};
use case::input;
use case::table::{Files, case_table, names_a_file, schema_check};
use case::{ValidCase, describe_toml_error, shorten_numbers};
use std::path::{Path, PathBuf};

/// The most points of a sweep (and so values of one axis): the harness's
/// bound on one sweep, well above what a day on a cluster runs.
pub(crate) const MAX_POINTS: usize = 10_000_000;
/// The most random or Latin-hypercube samples (`sampling.num`).
pub(crate) const MAX_SAMPLES: usize = 1_000_000;
/// The most sample values over all sampled axes (`sampling.num` times their
/// number), which are held in memory.
pub(crate) const MAX_SAMPLE_VALUES: usize = 10_000_000;
/// The most worker threads (`--threads`).
pub(crate) const MAX_THREADS: usize = 256;

/// A sweep ready to run: the base case as TOML and its points by index.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The sweep file's contents.
    pub(crate) file: SweepFile,
    /// The base case as a TOML table.
    pub(crate) base: toml::Value,
    /// The files the axes' values name, read once, when the sweep is
    /// loaded, relative to the base case's folder.
    pub(crate) files: Files,
    pub(crate) points: Points,
    /// The [fingerprint] of the base case and axes, 16 hex digits.
    pub(crate) fingerprint: String,
    /// What the figures take from the base case.
    pub(crate) facts: BaseFacts,
}

/// What a sweep's figures take from its base case: the units its axes are
/// in, the agreement its errors are drawn against, and the nutation
/// frequency an axis with `per = "omega1"` is drawn over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BaseFacts {
    pub(crate) units: case::Units,
    /// `[check] agreement_percent`, else the report's 1.5 %.
    pub(crate) agreement_percent: f64,
    /// w1 = |Im m1| of the base case's exact roots at its own spin (rad/s).
    pub(crate) omega1_rad_s: f64,
}

impl BaseFacts {
    fn of(valid: &ValidCase) -> Self {
        let roots = tricyclic::Roots::exact(valid.theory().coefficients());
        Self {
            units: valid.units,
            agreement_percent: valid.agreement_percent(),
            omega1_rad_s: roots.m1.im.abs(),
        }
    }
}

impl Sweep {
    /// Reads a sweep file and its base case. Checks the file, the caps, and
    /// every axis path and value type against the case schema.
    pub fn load(path: &Path) -> Result<Self> {
        let text = input::read_text(path, input::CASE_MAX_BYTES, "a sweep file")
            .with_context(|| format!("{}: cannot read the sweep file", path.display()))?;
        Self::parse(&text, path)
    }

    /// Reads and checks the sweep file text `text`, named `path` in
    /// messages, whose base case is found relative to `path`'s folder.
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let at = path.display().to_string();
        let file: SweepFile =
            toml::from_str(text).map_err(|e| anyhow!("{at}: {}", describe_toml_error(text, &e)))?;
        file.check().map_err(|e| match spec::line_of(text, &e) {
            Some(line) => anyhow!("{at}: line {line}: {e}"),
            None => anyhow!("{at}: {e}"),
        })?;
        if file.base.as_os_str().is_empty() {
            bail!("{at}: base must name the base case file");
        }
        let base_path = path.parent().unwrap_or(Path::new(".")).join(&file.base);
        // The base must itself be a valid case.
        let valid = ValidCase::load(&base_path).with_context(|| format!("{at}: the base case"))?;
        let base = case_table(&base_path, &valid)?;
        let folder = base_path.parent().unwrap_or(Path::new(""));
        Self::build(file, &at, &valid, base, Files::in_folder(folder))
    }

    /// A sweep given as a table of the sweep file's keys rather than as a
    /// file (the Python package's dict), named `at` in messages, a value
    /// that does not fit named by its dotted path (`sweep: axes[0].values[1]:
    /// ...`). Its base case is `base_case` where given (the table then has
    /// no `base`), else the case file its `base` names, relative to
    /// `folder`.
    pub fn from_table(
        table: toml::Value,
        base_case: Option<&ValidCase>,
        folder: &Path,
        at: &str,
    ) -> Result<Self> {
        let file: SweepFile = case::table::schema_value(table).map_err(|e| anyhow!("{at}: {e}"))?;
        file.check().map_err(|e| anyhow!("{at}: {e}"))?;
        match (base_case, file.base.as_os_str().is_empty()) {
            (Some(valid), true) => {
                // Every default filled in and any deck inline, as the
                // case's own file would give it.
                let base = toml::Value::try_from(valid.case())
                    .with_context(|| format!("{at}: the base case as a table"))?;
                Self::build(file, at, valid, base, Files::in_folder(valid.folder()))
            }
            (Some(_), false) => bail!("{at}: base is given twice, as a case and as a path"),
            (None, true) => bail!("{at}: base must be given (a case, or a case file's path)"),
            (None, false) => {
                let base_path = folder.join(&file.base);
                let valid =
                    ValidCase::load(&base_path).with_context(|| format!("{at}: the base case"))?;
                let base = case_table(&base_path, &valid)?;
                let folder = base_path.parent().unwrap_or(Path::new(""));
                Self::build(file, at, &valid, base, Files::in_folder(folder))
            }
        }
    }

    /// The sweep of `file` over the base case `valid` (as the table
    /// `base`), its axes probed against the schema and every file their
    /// values name read into `files`; `at` names it in messages.
    fn build(
        file: SweepFile,
        at: &str,
        valid: &ValidCase,
        base: toml::Value,
        mut files: Files,
    ) -> Result<Self> {
        let points = Points::new(&file).with_context(|| at.to_owned())?;
        let facts = BaseFacts::of(valid);
        if let Some(a) = file.axes.iter().find(|a| a.per.is_some())
            && !(facts.omega1_rad_s > 0.0 && facts.omega1_rad_s.is_finite())
        {
            bail!(
                "{at}: axis `{}`: per = \"omega1\" needs the base case's nutation frequency w1, \
                 and its roots give none (w1 = {})",
                a.path,
                flight::Num(facts.omega1_rad_s)
            );
        }
        let probes_of = |a: &spec::AxisSpec| match &a.axis {
            Axis::Values(v) => v.clone(),
            Axis::Linspace { start, .. } | Axis::Logspace { start, .. } => {
                vec![toml::Value::Float(*start)]
            }
            Axis::Random { low, .. } | Axis::Latin { low, .. } => {
                vec![toml::Value::Float(*low)]
            }
        };
        // The axes that name a file are probed first, every value read (a
        // file that cannot be, or breaks a deck rule, refuses the sweep
        // here); each other axis is probed with their first values set, on
        // the deck its points will have.
        let mut first_files = Vec::new();
        for pass in [true, false] {
            for (i, a) in file.axes.iter().enumerate() {
                if names_a_file(&a.path) != pass {
                    continue;
                }
                let probes = probes_of(a);
                for v in &probes {
                    let mut probe = base.clone();
                    let before = if pass { &[][..] } else { &first_files[..] };
                    let values = before.iter().cloned().chain([(a.path.clone(), v.clone())]);
                    files.set(&mut probe, values).map_err(|e| {
                        anyhow!(shorten_numbers(&format!(
                            "{at}: axes[{i}] ({}) = {v}: {e}",
                            a.path
                        )))
                    })?;
                    // The schema's message names the field at fault.
                    schema_check(probe).map_err(|e| {
                        anyhow!(shorten_numbers(&format!("{at}: axes[{i}] = {v}: {e}")))
                    })?;
                }
                if pass && let Some(v) = probes.into_iter().next() {
                    first_files.push((a.path.clone(), v));
                }
            }
        }
        let fingerprint = fingerprint::fingerprint(&file, &base, &files);
        Ok(Self {
            file,
            base,
            files,
            points,
            fingerprint,
            facts,
        })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the sweep has no points (never, once loaded).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Axis paths, in column order.
    pub(crate) fn paths(&self) -> &[String] {
        self.points.paths()
    }

    /// The default output directory, `results/sweeps/<name>`.
    pub(crate) fn default_out(&self) -> PathBuf {
        PathBuf::from("results/sweeps").join(&self.file.name)
    }

    /// The case of point `k`, validated and built, or why it is not a
    /// valid case (named `point k`).
    pub fn case(&self, k: usize) -> Result<ValidCase> {
        let mut v = self.base.clone();
        // Files named by the values were read when the sweep was loaded.
        self.files
            .set_read(&mut v, self.paths().iter().zip(self.points.values(k)))?;
        let case = schema_check(v)?;
        let case = ValidCase::new(case).with_context(|| format!("point {k}"))?;
        Ok(case.in_folder(self.files.folder()))
    }
}
