//! Parameter sweeps: where the theory holds.
//!
//! A sweep file names a base case and axes; each axis sets one case field by
//! its dotted path over a list, a linear or logarithmic range, or random or
//! Latin-hypercube samples:
//!
//! ```toml
//! name = "small-angle"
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
//! The points are the product of the list and range axes, in file order with
//! the last axis varying fastest, times the `sampling.num` samples of the
//! random and Latin-hypercube axes (drawn jointly, one sample index per
//! point, varying fastest of all). A wrong path or a value of the wrong type
//! is an error before any point runs; a value that breaks a case rule, or a
//! run that fails (tumbling, step-size underflow), is a failed point, recorded
//! with its reason while the sweep goes on.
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
//! Rows are appended and flushed to `DIR/points.journal.csv` as points
//! finish; `points.csv` is written from it, sorted, when the sweep is
//! complete, and the journal removed. After a crash or kill, `--resume` runs
//! only the points missing from the journal (and from an earlier complete
//! `points.csv` of the same sweep); the final `points.csv` is
//! byte-identical to an uninterrupted run's. `--shard K/N` runs the points
//! whose index is K modulo N, and [`merge`] combines shard directories into
//! the `points.csv` of the whole sweep. `DIR/sweep.json` records the sweep's
//! name, point count, shard and columns.

use crate::batch;
use crate::case::Case;
use crate::comparison::Comparison;
use crate::output::write_atomic;
use anyhow::{Context, Result, anyhow, bail};
use num_complex::Complex64;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use tricyclic::Method;

/// One axis of a sweep file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AxisSpec {
    /// Dotted path of the case field, e.g. `initial.alpha_deg`.
    pub path: String,
    /// Explicit values (numbers, strings or booleans).
    #[serde(default)]
    pub values: Option<Vec<toml::Value>>,
    /// [start, stop, num]: evenly spaced.
    #[serde(default)]
    pub linspace: Option<(f64, f64, usize)>,
    /// [start, stop, num]: geometrically spaced.
    #[serde(default)]
    pub logspace: Option<(f64, f64, usize)>,
    /// [low, high]: uniform random samples.
    #[serde(default)]
    pub random: Option<(f64, f64)>,
    /// [low, high]: Latin-hypercube samples.
    #[serde(default)]
    pub latin: Option<(f64, f64)>,
}

/// `[sampling]`: how many random or Latin-hypercube samples, from which seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Sampling {
    /// Number of samples.
    pub num: usize,
    /// Seed of the generator.
    pub seed: u64,
}

/// A sweep file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Short name.
    pub name: String,
    /// What the sweep maps.
    #[serde(default)]
    pub description: String,
    /// The base case, relative to the sweep file.
    pub base: PathBuf,
    /// The method whose error the plots show.
    #[serde(default = "default_method")]
    pub method: Method,
    /// The axes.
    pub axes: Vec<AxisSpec>,
    /// Sampling of random and Latin-hypercube axes.
    #[serde(default)]
    pub sampling: Option<Sampling>,
}

fn default_method() -> Method {
    Method::Exact
}

/// A sweep ready to run: the base case as TOML and every point's values.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The sweep file's contents.
    pub file: SweepFile,
    /// Where it was read from.
    pub path: PathBuf,
    /// The base case as a TOML table.
    pub base: toml::Value,
    /// Axis paths, in column order.
    pub paths: Vec<String>,
    /// Every point's axis values, in point order.
    pub points: Vec<Vec<toml::Value>>,
}

/// SplitMix64: a tiny generator with a fixed, documented sequence, so that a
/// seed gives the same samples on every machine and in every version (the
/// `rand` crate does not promise that across releases).
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// n evenly spaced values from a to b inclusive, each computed from its index.
fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    match n {
        0 => vec![],
        1 => vec![a],
        _ => (0..n)
            .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
            .collect(),
    }
}

impl Sweep {
    /// Reads a sweep file and its base case, and builds every point. Checks
    /// every axis path and value type against the case schema.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("{}: cannot read the sweep file", path.display()))?;
        let file: SweepFile = toml::from_str(&text)
            .map_err(|e| anyhow!("{}: {}", path.display(), e.message().trim()))?;
        let base_path = path.parent().unwrap_or(Path::new(".")).join(&file.base);
        // The base must itself be a valid case.
        Case::load(&base_path).with_context(|| format!("{}: the base case", path.display()))?;
        let base_text = std::fs::read_to_string(&base_path)?;
        let base: toml::Value =
            toml::from_str(&base_text).map_err(|e| anyhow!("{}: {}", base_path.display(), e))?;

        if file.axes.is_empty() {
            bail!("{}: axes must have at least one axis", path.display());
        }
        let mut grid_axes: Vec<Vec<toml::Value>> = Vec::new();
        let mut sampled: Vec<(usize, bool, f64, f64)> = Vec::new();
        for (i, axis) in file.axes.iter().enumerate() {
            let where_ = format!("{}: axes[{i}] ({})", path.display(), axis.path);
            let kinds = [
                axis.values.is_some(),
                axis.linspace.is_some(),
                axis.logspace.is_some(),
                axis.random.is_some(),
                axis.latin.is_some(),
            ];
            if kinds.iter().filter(|k| **k).count() != 1 {
                bail!("{where_}: give exactly one of values, linspace, logspace, random, latin");
            }
            let values: Option<Vec<toml::Value>> = if let Some(v) = &axis.values {
                Some(v.clone())
            } else if let Some((a, b, n)) = axis.linspace {
                Some(
                    linspace(a, b, n)
                        .into_iter()
                        .map(toml::Value::Float)
                        .collect(),
                )
            } else if let Some((a, b, n)) = axis.logspace {
                if !(a > 0.0 && b > 0.0) {
                    bail!("{where_}: logspace start and stop must be > 0, got {a} and {b}");
                }
                Some(
                    linspace(a.ln(), b.ln(), n)
                        .into_iter()
                        .map(|x| toml::Value::Float(x.exp()))
                        .collect(),
                )
            } else {
                let (latin, (lo, hi)) = match (axis.random, axis.latin) {
                    (Some(r), _) => (false, r),
                    (_, Some(l)) => (true, l),
                    _ => unreachable!("one kind is set"),
                };
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    bail!("{where_}: the range must be finite with low < high, got [{lo}, {hi}]");
                }
                sampled.push((i, latin, lo, hi));
                None
            };
            if let Some(v) = values {
                if v.is_empty() {
                    bail!("{where_}: the axis has no values");
                }
                // Path and type: set the first value on the base and parse.
                let mut probe = base.clone();
                set_path(&mut probe, &axis.path).with_context(|| where_.clone())?;
                *get_path_mut(&mut probe, &axis.path).expect("just set") = v[0].clone();
                schema_check(probe).with_context(|| format!("{where_} = {}", v[0]))?;
                grid_axes.push(v);
            }
        }
        let samples = sample(&file, &sampled, path)?;
        for &(i, ..) in &sampled {
            let mut probe = base.clone();
            let axis = &file.axes[i];
            set_path(&mut probe, &axis.path)
                .with_context(|| format!("{}: axes[{i}] ({})", path.display(), axis.path))?;
            *get_path_mut(&mut probe, &axis.path).expect("just set") =
                toml::Value::Float(samples[0][0]);
            schema_check(probe)
                .with_context(|| format!("{}: axes[{i}] ({})", path.display(), axis.path))?;
        }

        // Column order: the grid axes in file order, then the sampled ones.
        let grid_index: Vec<usize> = (0..file.axes.len())
            .filter(|i| !sampled.iter().any(|s| s.0 == *i))
            .collect();
        let mut paths: Vec<String> = grid_index
            .iter()
            .map(|&i| file.axes[i].path.clone())
            .collect();
        paths.extend(sampled.iter().map(|s| file.axes[s.0].path.clone()));
        let mut points: Vec<Vec<toml::Value>> = vec![vec![]];
        for values in &grid_axes {
            points = points
                .into_iter()
                .flat_map(|p| {
                    values.iter().map(move |v| {
                        let mut q = p.clone();
                        q.push(v.clone());
                        q
                    })
                })
                .collect();
        }
        if !sampled.is_empty() {
            points = points
                .into_iter()
                .flat_map(|p| {
                    samples.iter().map(move |s| {
                        let mut q = p.clone();
                        q.extend(s.iter().map(|&x| toml::Value::Float(x)));
                        q
                    })
                })
                .collect();
        }
        Ok(Self {
            file,
            path: path.to_owned(),
            base,
            paths,
            points,
        })
    }

    /// The case of point `k`, or why it is not a valid case.
    pub fn case(&self, k: usize) -> Result<Case> {
        let mut v = self.base.clone();
        for (path, value) in self.paths.iter().zip(&self.points[k]) {
            set_path(&mut v, path)?;
            *get_path_mut(&mut v, path).expect("just set") = value.clone();
        }
        let case: Case = v
            .try_into()
            .map_err(|e: toml::de::Error| anyhow!("{}", e.message().trim()))?;
        case.validate(Path::new(&format!("point {k}")))?;
        Ok(case)
    }
}

/// Checks a modified base against the case schema (unknown keys, types).
fn schema_check(v: toml::Value) -> Result<()> {
    let _: Case = v
        .try_into()
        .map_err(|e: toml::de::Error| anyhow!("{}", e.message().trim()))?;
    Ok(())
}

/// Makes sure every table on `path` exists, inserting a placeholder at the end.
fn set_path(v: &mut toml::Value, path: &str) -> Result<()> {
    let mut cur = v;
    let parts: Vec<&str> = path.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        bail!("the path `{path}` has an empty part");
    }
    for (i, part) in parts.iter().enumerate() {
        let table = cur.as_table_mut().ok_or_else(|| {
            anyhow!(
                "the path `{path}`: `{}` is not a table",
                parts[..i].join(".")
            )
        })?;
        let last = i + 1 == parts.len();
        cur = table.entry(part.to_string()).or_insert_with(|| {
            if last {
                toml::Value::Boolean(false)
            } else {
                toml::Value::Table(toml::Table::new())
            }
        });
    }
    Ok(())
}

fn get_path_mut<'a>(v: &'a mut toml::Value, path: &str) -> Option<&'a mut toml::Value> {
    path.split('.').try_fold(v, |cur, part| cur.get_mut(part))
}

/// The samples of the random and Latin-hypercube axes: `num` rows, one
/// column per sampled axis.
fn sample(
    file: &SweepFile,
    sampled: &[(usize, bool, f64, f64)],
    path: &Path,
) -> Result<Vec<Vec<f64>>> {
    if sampled.is_empty() {
        return Ok(vec![]);
    }
    let Some(Sampling { num, seed }) = file.sampling else {
        bail!(
            "{}: random and latin axes need a [sampling] table with num and seed",
            path.display()
        );
    };
    if num == 0 {
        bail!("{}: sampling.num must be >= 1, got 0", path.display());
    }
    let mut rng = SplitMix64(seed);
    let mut columns = Vec::new();
    for &(_, latin, lo, hi) in sampled {
        let col: Vec<f64> = if latin {
            // One sample in each of num equal strata, in a shuffled order.
            let mut strata: Vec<usize> = (0..num).collect();
            for i in (1..num).rev() {
                let j = (rng.next_u64() % (i as u64 + 1)) as usize;
                strata.swap(i, j);
            }
            strata
                .into_iter()
                .map(|s| lo + (hi - lo) * (s as f64 + rng.next_f64()) / num as f64)
                .collect()
        } else {
            (0..num).map(|_| lo + (hi - lo) * rng.next_f64()).collect()
        };
        columns.push(col);
    }
    Ok((0..num)
        .map(|k| columns.iter().map(|c| c[k]).collect())
        .collect())
}

/// `--shard K/N`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 0-based.
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let bad = || format!("a shard is K/N with 0 <= K < N, got `{s}`");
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

/// `DIR/sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepInfo {
    /// Sweep name.
    pub name: String,
    /// Points in the whole sweep.
    pub points: usize,
    /// The shard this directory holds (`0/1` for a whole sweep).
    pub shard: String,
    /// The CSV header.
    pub columns: Vec<String>,
}

/// Columns after the validity indicators.
const TAIL: [&str; 8] = [
    "trim_arm_theory_deg",
    "trim_arm_6dof_deg",
    "coefficient_change_per_period",
    "rhs_evals",
    "accepted_steps",
    "rejected_steps",
    "status",
    "message",
];

impl Sweep {
    /// The header of `points.csv`.
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["index".to_owned()];
        c.extend(self.paths.iter().cloned());
        c.extend(batch::method_columns());
        c.extend(batch::VALIDITY_COLUMNS.map(String::from));
        c.extend(TAIL.map(String::from));
        c
    }

    /// Point `k`'s CSV row (one line, with its newline).
    pub fn row(&self, k: usize) -> String {
        let mut fields: Vec<String> = vec![k.to_string()];
        fields.extend(self.points[k].iter().map(value_text));
        // Every field but status and message.
        let width = batch::method_columns().len() + batch::VALIDITY_COLUMNS.len() + TAIL.len() - 2;
        match self.evaluate(k) {
            Ok(values) => {
                fields.extend(values);
                fields.push("ok".to_owned());
                fields.push(String::new());
            }
            Err(e) => {
                fields.extend(std::iter::repeat_n(String::new(), width));
                fields.push("failed".to_owned());
                fields.push(format!("{e:#}"));
            }
        }
        csv_line(&fields)
    }

    /// The metric, indicator and statistics fields of point `k`.
    fn evaluate(&self, k: usize) -> Result<Vec<String>> {
        let case = self.case(k)?;
        let path = PathBuf::from(format!("point {k}"));
        let cmp = Comparison::run(&case, &path, self.file.method, None, None)?;
        let summary = cmp.summary();
        let mut out = batch::method_fields(&summary);
        out.extend(batch::validity_fields(&summary));
        out.extend([
            cmp.solution().arms().k3.norm().to_degrees().to_string(),
            fitted_trim_arm(&cmp).map_or(String::new(), |k3| k3.norm().to_degrees().to_string()),
            coefficient_change_per_period(&cmp).to_string(),
            summary.sixdof.rhs_evals.to_string(),
            summary.sixdof.accepted_steps.to_string(),
            summary.sixdof.rejected_steps.to_string(),
        ]);
        Ok(out)
    }
}

/// The trim arm of the 6-DOF: K1, K2, K3 fitted by least squares to xi_6 on
/// the grid with the theory's exponents m1, m2 and ip fixed.
fn fitted_trim_arm(cmp: &Comparison) -> Option<Complex64> {
    use nalgebra::{Matrix3, Vector3};
    let exps = cmp.solution().exponents();
    let mut ata = Matrix3::<Complex64>::zeros();
    let mut atb = Vector3::<Complex64>::zeros();
    for (k, s) in cmp.sixdof.samples.iter().enumerate() {
        let t = cmp.grid.time(k);
        let row: [Complex64; 3] = exps.map(|m| (m * t).exp());
        for i in 0..3 {
            for j in 0..3 {
                ata[(i, j)] += row[i].conj() * row[j];
            }
            atb[i] += row[i].conj() * s.xi;
        }
    }
    ata.lu().solve(&atb).map(|x| x[2])
}

/// How much the coefficients change along the 6-DOF run, per nutation
/// period: the larger of the relative changes of q' (which scales M_alpha)
/// and of p, divided by the run's length in periods 2 pi / |w1|.
fn coefficient_change_per_period(cmp: &Comparison) -> f64 {
    let (first, last) = (
        &cmp.sixdof.samples[0],
        &cmp.sixdof.samples[cmp.sixdof.samples.len() - 1],
    );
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
        toml::Value::Float(x) => x.to_string(),
        other => other.to_string(),
    }
}

fn csv_line(fields: &[String]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to memory cannot fail.
    w.write_record(fields)
        .expect("writing a CSV record to memory");
    String::from_utf8(w.into_inner().expect("flushing to memory"))
        .expect("CSV of UTF-8 fields is UTF-8")
}

/// The journal's complete rows by index. A last line without its newline
/// (a kill mid-write) is cut off the file, and any row of the wrong width
/// ignored, so that appending can go on.
fn read_journal(file: &Path, width: usize) -> Result<BTreeMap<usize, String>> {
    let mut rows = BTreeMap::new();
    let Ok(bytes) = std::fs::read(file) else {
        return Ok(rows);
    };
    let end = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    if end < bytes.len() {
        std::fs::OpenOptions::new()
            .write(true)
            .open(file)?
            .set_len(end as u64)?;
    }
    rows.extend(parse_rows(&bytes[..end], width));
    Ok(rows)
}

/// CSV rows of `width` fields by their index (the first field).
fn parse_rows(bytes: &[u8], width: usize) -> BTreeMap<usize, String> {
    let mut rows = BTreeMap::new();
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(bytes);
    for record in reader.records().flatten() {
        if record.len() != width {
            continue;
        }
        if let Ok(k) = record[0].parse::<usize>() {
            let fields: Vec<String> = record.iter().map(str::to_owned).collect();
            rows.insert(k, csv_line(&fields));
        }
    }
    rows
}

/// The rows of a complete CSV file by index (its header is skipped: `index`
/// is not a number).
fn read_rows(file: &Path, width: usize) -> Result<BTreeMap<usize, String>> {
    let bytes = std::fs::read(file).with_context(|| format!("{}: cannot read", file.display()))?;
    Ok(parse_rows(&bytes, width))
}

/// Whether a row's `status` (the second-to-last field) is `failed`.
fn is_failed(row: &str) -> bool {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(row.as_bytes());
    reader
        .records()
        .flatten()
        .next()
        .is_some_and(|r| r.len() >= 2 && &r[r.len() - 2] == "failed")
}

/// How a sweep runs.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Worker threads (None: rayon's default, one per core).
    pub threads: Option<usize>,
    /// Only this shard's points.
    pub shard: Shard,
    /// Continue from the journal.
    pub resume: bool,
    /// Show a progress bar (when stderr is a terminal).
    pub progress: bool,
}

/// Runs a sweep (or its shard) into `options.out`, returning the number of
/// failed points.
pub fn run(sweep: &Sweep, options: &RunOptions) -> Result<usize> {
    let out = &options.out;
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create", out.display()))?;
    let columns = sweep.columns();
    let info = SweepInfo {
        name: sweep.file.name.clone(),
        points: sweep.points.len(),
        shard: options.shard.to_string(),
        columns: columns.clone(),
    };
    let journal_path = out.join("points.journal.csv");
    let points_path = out.join("points.csv");
    let info_path = out.join("sweep.json");
    let mine: Vec<usize> = (0..sweep.points.len())
        .filter(|k| k % options.shard.n == options.shard.k)
        .collect();
    if journal_path.exists() && !options.resume {
        bail!(
            "{}: a sweep was interrupted here; give --resume to finish it, or remove the directory",
            journal_path.display()
        );
    }
    if options.resume && info_path.exists() {
        let old: SweepInfo = serde_json::from_str(&std::fs::read_to_string(&info_path)?)?;
        if old != info {
            bail!(
                "{}: --resume of a different sweep or shard ({} points, shard {})",
                out.display(),
                old.points,
                old.shard
            );
        }
    }
    let mut info_json = serde_json::to_string_pretty(&info)?;
    info_json.push('\n');
    write_atomic(&info_path, |w| Ok(w.write_all(info_json.as_bytes())?))?;

    // On --resume, the points of an earlier complete points.csv of the same
    // sweep (already checked against sweep.json) count as done too.
    let finished = if options.resume && points_path.exists() {
        read_rows(&points_path, columns.len())?
    } else {
        BTreeMap::new()
    };
    let mut done = if options.resume {
        read_journal(&journal_path, columns.len())?
    } else {
        BTreeMap::new()
    };
    let journaled = done.len();
    done.extend(finished.clone());
    let pending: Vec<usize> = mine
        .iter()
        .copied()
        .filter(|k| !done.contains_key(k))
        .collect();
    let journal = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&journal_path)?;
    if journaled == 0 {
        // Nothing usable in it: start the journal afresh.
        journal.set_len(0)?;
    }
    let journal = Mutex::new(journal);
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(pending.len() as u64),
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
        pending.par_iter().try_for_each(|&k| -> Result<()> {
            let line = sweep.row(k);
            let mut j = journal
                .lock()
                .map_err(|_| anyhow!("a worker panicked while writing the journal"))?;
            j.write_all(line.as_bytes())?;
            j.flush()?;
            bar.inc(1);
            Ok(())
        })
    };
    match options.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()?
            .install(work)?,
        None => work()?,
    }
    bar.finish_and_clear();
    let mut rows = read_journal(&journal_path, columns.len())?;
    rows.extend(finished);
    if rows.len() != mine.len() || !mine.iter().all(|k| rows.contains_key(k)) {
        bail!(
            "{}: the journal lacks points after the run",
            journal_path.display()
        );
    }
    let failed = rows.values().filter(|r| is_failed(r)).count();
    write_points(&points_path, &columns, rows.values())?;
    std::fs::remove_file(&journal_path)?;
    Ok(failed)
}

fn write_points<'a>(
    file: &Path,
    columns: &[String],
    rows: impl Iterator<Item = &'a String>,
) -> Result<()> {
    let header = csv_line(columns);
    write_atomic(file, |w| {
        w.write_all(header.as_bytes())?;
        for r in rows {
            w.write_all(r.as_bytes())?;
        }
        Ok(())
    })
}

/// Combines shard directories into `out/points.csv` (and `sweep.json`), the
/// file the unsharded run writes: every point exactly once, in order.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let mut info: Option<SweepInfo> = None;
    let mut rows = BTreeMap::new();
    for dir in dirs {
        let i: SweepInfo = serde_json::from_str(
            &std::fs::read_to_string(dir.join("sweep.json"))
                .with_context(|| format!("{}: no sweep.json", dir.display()))?,
        )?;
        if let Some(first) = &info
            && (&first.name, first.points, &first.columns) != (&i.name, i.points, &i.columns)
        {
            bail!(
                "{}: a shard of another sweep ({} with {} points)",
                dir.display(),
                i.name,
                i.points
            );
        }
        let file = dir.join("points.csv");
        let mut reader = csv::Reader::from_path(&file)
            .with_context(|| format!("{}: cannot read", file.display()))?;
        for record in reader.records() {
            let record = record?;
            let k: usize = record[0]
                .parse()
                .with_context(|| format!("{}: bad index", file.display()))?;
            let fields: Vec<String> = record.iter().map(str::to_owned).collect();
            if rows.insert(k, csv_line(&fields)).is_some() {
                bail!("{}: point {k} is in more than one shard", file.display());
            }
        }
        info = Some(i);
    }
    let Some(mut info) = info else {
        bail!("merge needs at least one directory");
    };
    if rows.len() != info.points || rows.keys().last().is_some_and(|&k| k + 1 != info.points) {
        bail!(
            "the shards hold {} of the sweep's {} points",
            rows.len(),
            info.points
        );
    }
    std::fs::create_dir_all(out)?;
    write_points(&out.join("points.csv"), &info.columns, rows.values())?;
    info.shard = "0/1".to_owned();
    let mut json = serde_json::to_string_pretty(&info)?;
    json.push('\n');
    write_atomic(&out.join("sweep.json"), |w| {
        Ok(w.write_all(json.as_bytes())?)
    })?;
    Ok(())
}
