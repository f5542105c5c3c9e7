//! Each command's options, turned once into the plan its function takes
//! ([`Plan::new`]): every option is checked, and every combination the
//! command refuses refused, before any work, so that the command functions
//! read settled values and never meet a bad option halfway.
//!
//! What a plan does not check is what only the work can tell: the case
//! files and histories themselves (read, validated and built by the case
//! layer as each command reaches them).

use super::args::{
    AnglesArg, ArmsArgs, CaseArgs, CheckArgs, ColumnArgs, Command, FitArgs, IdentifyArgs,
    MergeArgs, PatternsArgs, RunAllArgs, RunArgs, SixdofArgs, SweepArgs, TheoryArgs,
};
use crate::identify;
use crate::sweep::Shard;
use anyhow::{Context, Result, bail};
use case::history::{Columns, Window};
use case::{CaseError, ValidCase};
use std::path::{Path, PathBuf};
use tricyclic::budget::Model;
use tricyclic::fit::{FitOptions, FitOptionsError, FitTerms};
use tricyclic::{Method, TimeGrid};

/// One command line, planned.
#[derive(Debug, Clone)]
pub(crate) enum Plan {
    Theory(TheoryPlan),
    Sixdof(CasesPlan),
    Run(RunPlan),
    RunAll(RunAllPlan),
    Check(CheckPlan),
    Fit(FitPlan),
    Identify(IdentifyPlan),
    /// `patterns`: the folder of the figures.
    Patterns(PathBuf),
    Arms(ArmsPlan),
    Sweep(SweepPlan),
    Merge(MergePlan),
}

impl Plan {
    /// The plan of `command`, or why its options cannot be run.
    pub(crate) fn new(command: Command) -> Result<Self> {
        Ok(match command {
            Command::Theory(a) => Plan::Theory(TheoryPlan::new(a)?),
            Command::Sixdof(SixdofArgs { common }) => Plan::Sixdof(CasesPlan::new(common)?),
            Command::Run(a) => Plan::Run(RunPlan::new(a)?),
            Command::RunAll(a) => Plan::RunAll(RunAllPlan::new(a)?),
            Command::Check(a) => Plan::Check(CheckPlan::new(a)),
            Command::Fit(a) => Plan::Fit(FitPlan::new(a)?),
            Command::Identify(a) => Plan::Identify(IdentifyPlan::new(a)),
            Command::Patterns(PatternsArgs { out }) => Plan::Patterns(out),
            Command::Arms(a) => Plan::Arms(ArmsPlan::new(a)?),
            Command::Sweep(a) => Plan::Sweep(SweepPlan::new(a)),
            Command::Merge(MergeArgs { dirs, out }) => Plan::Merge(MergePlan { dirs, out }),
        })
    }
}

/// How a command prints what it found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Print {
    /// Its readable table.
    Table,
    /// One JSON object (per case, one per line).
    Json,
}

impl Print {
    fn json_if(json: bool) -> Self {
        if json { Print::Json } else { Print::Table }
    }
}

/// The time grid a case runs on: its own, with `--t-end` and `--dt` where
/// given.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct GridChoice {
    /// `--t-end` (s).
    pub(crate) t_end_s: Option<f64>,
    /// `--dt` (s).
    pub(crate) dt_s: Option<f64>,
}

impl GridChoice {
    /// The grid of `case`.
    pub(crate) fn of(&self, case: &ValidCase) -> Result<TimeGrid, CaseError> {
        case.grid_with(self.t_end_s, self.dt_s)
    }
}

/// `theory` and `sixdof`: the cases, their grid, and what is printed and
/// written of each.
#[derive(Debug, Clone)]
pub(crate) struct CasesPlan {
    /// The case files, in order.
    pub(crate) cases: Vec<PathBuf>,
    /// Their grid.
    pub(crate) grid: GridChoice,
    /// Table or JSON.
    pub(crate) print: Print,
    /// `--csv FILE`: the history of the one case.
    pub(crate) csv: Option<PathBuf>,
}

impl CasesPlan {
    fn new(args: CaseArgs) -> Result<Self> {
        let CaseArgs {
            cases,
            t_end,
            dt,
            csv,
            json,
        } = args;
        if csv.is_some() && cases.len() > 1 {
            bail!(
                "--csv writes one history: give one case file (theory --out DIR writes one per case)"
            );
        }
        Ok(Self {
            cases,
            grid: GridChoice {
                t_end_s: t_end,
                dt_s: dt,
            },
            print: Print::json_if(json),
            csv,
        })
    }
}

/// `theory`.
#[derive(Debug, Clone)]
pub(crate) struct TheoryPlan {
    /// The cases and their output.
    pub(crate) cases: CasesPlan,
    /// The form of the solution.
    pub(crate) method: Method,
    /// The theory.
    pub(crate) model: Model,
    /// `--out DIR`: `DIR/<case name>/theory.json` and `theory.csv`.
    pub(crate) out: Option<PathBuf>,
}

impl TheoryPlan {
    fn new(args: TheoryArgs) -> Result<Self> {
        Ok(Self {
            cases: CasesPlan::new(args.common)?,
            method: args.method,
            model: args.model,
            out: args.out,
        })
    }
}

/// An external history that the theory is compared with.
#[derive(Debug, Clone)]
pub(crate) struct HistoryFile {
    /// The file.
    pub(crate) path: PathBuf,
    pub(crate) columns: Columns,
    /// The angles' form, when given by name (`fit --angles`) instead of by
    /// columns.
    pub(crate) form: Option<case::history::AngleForm>,
}

impl HistoryFile {
    fn new(path: PathBuf, columns: &ColumnArgs) -> Self {
        Self {
            path,
            columns: columns.columns(),
            form: None,
        }
    }
}

/// The 6-DOF comparisons of `run` and `run-all`: the method whose error is
/// summary.json's `error`, and the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Comparing {
    /// The chosen method.
    pub(crate) method: Method,
    /// The grid of each case.
    pub(crate) grid: GridChoice,
}

/// What `run` compares the theory with.
#[derive(Debug, Clone)]
pub(crate) enum RunTruth {
    /// Each case's 6-DOF run.
    Sixdof(Comparing),
    /// `--reference`: the history, for the one case.
    Reference {
        /// The case file.
        case: PathBuf,
        /// The method whose error is summary.json's `error`.
        method: Method,
        history: HistoryFile,
    },
}

/// `run`.
#[derive(Debug, Clone)]
pub(crate) struct RunPlan {
    /// The case files, in order (one with `--reference`).
    pub(crate) cases: Vec<PathBuf>,
    /// The output folder.
    pub(crate) out: PathBuf,
    pub(crate) truth: RunTruth,
}

impl RunPlan {
    fn new(args: RunArgs) -> Result<Self> {
        let RunArgs {
            cases,
            out,
            method,
            t_end,
            dt,
            reference,
        } = args;
        let truth = match reference.reference {
            None => RunTruth::Sixdof(Comparing {
                method,
                grid: GridChoice {
                    t_end_s: t_end,
                    dt_s: dt,
                },
            }),
            Some(path) => {
                if t_end.is_some() || dt.is_some() {
                    bail!(
                        "--t-end and --dt set the 6-DOF's grid: with --reference the history's own times are used"
                    );
                }
                RunTruth::Reference {
                    case: one_case(&cases)?.to_owned(),
                    method,
                    history: HistoryFile::new(path, &reference.columns),
                }
            }
        };
        Ok(Self { cases, out, truth })
    }
}

/// The one case file of a comparison with a history.
pub(crate) fn one_case(cases: &[PathBuf]) -> Result<&Path> {
    let [path] = cases else {
        bail!(
            "--reference compares one case with one history: give one case file, got {}",
            cases.len()
        );
    };
    Ok(path)
}

/// `run-all`.
#[derive(Debug, Clone)]
pub(crate) struct RunAllPlan {
    /// Every `*.toml` of the case folder, in name order.
    pub(crate) cases: Vec<PathBuf>,
    /// The output folder.
    pub(crate) out: PathBuf,
    /// `--readme FILE`: the README whose results table is replaced.
    pub(crate) readme: Option<PathBuf>,
}

impl RunAllPlan {
    /// The comparisons of the main job: the exact method on each case's
    /// own grid.
    pub(crate) const COMPARING: Comparing = Comparing {
        method: Method::Exact,
        grid: GridChoice {
            t_end_s: None,
            dt_s: None,
        },
    };

    fn new(args: RunAllArgs) -> Result<Self> {
        Ok(Self {
            cases: case_files(&args.cases)?,
            out: args.out,
            readme: args.readme,
        })
    }
}

/// Every `*.toml` in a directory, in name order.
fn case_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("{}: cannot read the case directory", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    if files.is_empty() {
        bail!("{}: no *.toml case files", dir.display());
    }
    Ok(files)
}

/// What `check` holds each case to.
#[derive(Debug, Clone)]
pub(crate) enum CheckAgainst {
    /// Its `[check]` limits, against the 6-DOF.
    Limits,
    /// Its `[check.reference]` limits, against this history (one case; a
    /// count of cases other than one is that case's failure, as any other).
    Reference(HistoryFile),
}

/// `check`.
#[derive(Debug, Clone)]
pub(crate) struct CheckPlan {
    /// The case files, in order.
    pub(crate) cases: Vec<PathBuf>,
    /// The method the limits apply to (unless `[check.reference]` names one).
    pub(crate) method: Method,
    /// The limits and the truth.
    pub(crate) against: CheckAgainst,
}

impl CheckPlan {
    fn new(args: CheckArgs) -> Self {
        let against = match args.reference.reference {
            None => CheckAgainst::Limits,
            Some(path) => CheckAgainst::Reference(HistoryFile::new(path, &args.reference.columns)),
        };
        Self {
            cases: args.cases,
            method: args.method,
            against,
        }
    }
}

/// The history `fit` fits.
#[derive(Debug, Clone)]
pub(crate) enum FitData {
    /// The case's own 6-DOF history on its grid.
    Sixdof,
    /// `--history FILE`.
    History(HistoryFile),
}

/// `fit`.
#[derive(Debug, Clone)]
pub(crate) struct FitPlan {
    /// The case file.
    pub(crate) case: PathBuf,
    /// The history.
    pub(crate) data: FitData,
    /// The part of it fitted.
    pub(crate) window: Window,
    /// The model inverted.
    pub(crate) model: Model,
    /// The arms and whether the spin is fitted, checked.
    pub(crate) options: FitOptions,
    /// Table or JSON.
    pub(crate) print: Print,
    /// `--out DIR`: fit.json, fit.csv and fit.svg.
    pub(crate) out: Option<PathBuf>,
}

impl FitPlan {
    fn new(args: FitArgs) -> Result<Self> {
        let options = FitOptions {
            terms: FitTerms {
                trim: !args.no_trim,
                repose: !args.no_repose,
            },
            fit_spin: args.fit_spin,
        }
        .validate()
        .map_err(|e| match e {
            FitOptionsError::SpinWithoutTrim => anyhow::anyhow!(
                "--fit-spin needs the trim arm (p enters only K3 e^{{ipt}}): drop --no-trim"
            ),
        })?;
        Ok(Self {
            window: window(args.t_start, args.t_end)?,
            data: match args.history {
                None => FitData::Sixdof,
                Some(path) => FitData::History(HistoryFile {
                    form: args.angles.map(AnglesArg::form),
                    ..HistoryFile::new(path, &args.columns)
                }),
            },
            case: args.case,
            model: args.model,
            options,
            print: Print::json_if(args.json),
            out: args.out,
        })
    }
}

/// The window `--t-start`, `--t-end`: finite times, in order.
fn window(t_start: Option<f64>, t_end: Option<f64>) -> Result<Window> {
    for (name, v) in [("--t-start", t_start), ("--t-end", t_end)] {
        if let Some(v) = v
            && !v.is_finite()
        {
            bail!("{name} must be a finite time in s, got {v}");
        }
    }
    if let (Some(a), Some(b)) = (t_start, t_end)
        && a > b
    {
        bail!("--t-start {a} is after --t-end {b}");
    }
    Ok(Window {
        t_start_s: t_start,
        t_end_s: t_end,
    })
}

/// `identify`.
#[derive(Debug, Clone)]
pub(crate) struct IdentifyPlan {
    /// The fit file.
    pub(crate) fit: PathBuf,
    /// The iteration's bounds.
    pub(crate) options: identify::Options,
    /// Table or JSON.
    pub(crate) print: Print,
    /// `--out DIR`: identify.json, identify.csv and flight-K.svg.
    pub(crate) out: Option<PathBuf>,
}

impl IdentifyPlan {
    fn new(args: IdentifyArgs) -> Self {
        Self {
            fit: args.fit,
            options: identify::Options {
                max_iterations: args.max_iterations,
                ..identify::Options::default()
            },
            print: Print::json_if(args.json),
            out: args.out,
        }
    }
}

/// `arms`.
#[derive(Debug, Clone)]
pub(crate) struct ArmsPlan {
    /// The case file.
    pub(crate) case: PathBuf,
    /// The time of the diagram (s), finite and >= 0.
    pub(crate) at: f64,
    /// The form of the solution.
    pub(crate) method: Method,
    /// `--out FILE` (default `arms_<case name>_t<T>.svg`).
    pub(crate) out: Option<PathBuf>,
}

impl ArmsPlan {
    fn new(args: ArmsArgs) -> Result<Self> {
        if !(args.at.is_finite() && args.at >= 0.0) {
            bail!("--at must be a finite time >= 0, got {}", args.at);
        }
        Ok(Self {
            case: args.case,
            at: args.at,
            method: args.method,
            out: args.out,
        })
    }
}

/// `sweep`.
#[derive(Debug, Clone)]
pub(crate) struct SweepPlan {
    /// The sweep file.
    pub(crate) file: PathBuf,
    /// `--out DIR` (default `results/sweeps/<sweep name>`).
    pub(crate) out: Option<PathBuf>,
    /// `--threads N` (checked with the sweep's other bounds when it runs).
    pub(crate) threads: Option<usize>,
    /// `--shard K/N`.
    pub(crate) shard: Shard,
    pub(crate) resume: bool,
    /// Whether to show a progress bar: stderr is a terminal.
    pub(crate) progress: bool,
}

impl SweepPlan {
    fn new(args: SweepArgs) -> Self {
        use std::io::IsTerminal;
        Self {
            file: args.sweep,
            out: args.out,
            threads: args.threads,
            shard: args.shard.unwrap_or_default(),
            resume: args.resume,
            progress: std::io::stderr().is_terminal(),
        }
    }
}

/// `merge`.
#[derive(Debug, Clone)]
pub(crate) struct MergePlan {
    /// The shard folders.
    pub(crate) dirs: Vec<PathBuf>,
    /// The merged sweep's folder.
    pub(crate) out: PathBuf,
}
