//! `tricyclic-compare`: the closed-form tricyclic theory of a rolling
//! missile's angular motion (Vaughn 1968), on case files.

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use compare::batch;
use compare::case::Case;
use compare::comparison::{Comparison, Summary};
use compare::output::{write_atomic, write_dir_atomic};
use compare::patterns;
use compare::simulation::{self, SixdofReport};
use compare::sweep;
use compare::theory::{TheoryReport, write_history_csv};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use tricyclic::Method;

/// The tricyclic theory of a rolling missile's angular motion, on case files.
///
/// The theory (H. R. Vaughn, "A Detailed Development of the Tricyclic Theory",
/// Sandia Laboratories SC-M-67-2933, 1968) writes the complex angle of attack
/// xi = beta + i alpha of a rolling, slightly asymmetric missile as three
/// rotating arms: nutation K1, precession K2 and trim K3.
#[derive(Debug, Parser)]
#[command(name = "tricyclic-compare", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Solve case files in closed form: roots, arms, stability, motion class.
    #[command(after_help = THEORY_EXAMPLES)]
    Theory(TheoryArgs),
    /// Run case files through the nonlinear rigid-body 6-DOF.
    #[command(after_help = SIXDOF_EXAMPLES)]
    Sixdof(SixdofArgs),
    /// Compare theory and 6-DOF on case files: errors, figures, batch report.
    #[command(after_help = RUN_EXAMPLES)]
    Run(RunArgs),
    /// Compare every case in a directory (default cases/) into results/: the main job.
    RunAll(RunAllArgs),
    /// Check each case's error against the limits in its [check] table.
    Check(CheckArgs),
    /// Draw the report's characteristic-motion families (its Figures 10 and 11).
    Patterns(PatternsArgs),
    /// Draw the arm diagram of a case at one time (the report's Figure 9).
    Arms(ArmsArgs),
    /// Run a parameter sweep: where the theory holds (parallel, resumable, shardable).
    #[command(after_help = SWEEP_HELP)]
    Sweep(SweepArgs),
    /// Combine the output directories of a sharded sweep into one points.csv.
    Merge(MergeArgs),
}

const SWEEP_HELP: &str = "\
A sweep file names a base case and axes, each setting one case field by its
dotted path (initial.alpha_deg, aero.cm_alpha3, flight.spin_rad_s,
sixdof.angle_law, ...) over values = [...], linspace = [start, stop, num],
logspace = [start, stop, num], random = [low, high] or latin = [low, high]
(with [sampling] num and seed). The points are the product of the axes.

Writes DIR/points.csv (one row per point, in point order), DIR/sweep.json and,
for a whole sweep, the figures. Rows are journaled as points finish: after a
crash or kill, rerun with --resume to run only the missing points.

Examples:
  tricyclic-compare sweep sweeps/small_angle.toml
  tricyclic-compare sweep sweeps/envelope.toml --threads 2 --out /tmp/env
  tricyclic-compare sweep big.toml --shard 3/16 --out shards/3
  tricyclic-compare merge shards/* --out big";

#[derive(Debug, Args)]
struct SweepArgs {
    /// The sweep file (TOML).
    #[arg(value_name = "SWEEP.toml")]
    sweep: PathBuf,

    /// Output directory [default: results/sweeps/<sweep name>].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Worker threads, 1 to 256 [default: one per core].
    #[arg(long, value_name = "N")]
    threads: Option<usize>,

    /// Run only the points whose index is K modulo N (0 <= K < N).
    #[arg(long, value_name = "K/N")]
    shard: Option<sweep::Shard>,

    /// Finish an interrupted sweep: run only the points not yet journaled.
    #[arg(long)]
    resume: bool,
}

#[derive(Debug, Args)]
struct MergeArgs {
    /// Shard output directories.
    #[arg(required = true, value_name = "DIR")]
    dirs: Vec<PathBuf>,

    /// Output directory of the merged sweep.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

const RUN_EXAMPLES: &str = "\
For each case, writes DIR/<case name>/:
  history.csv     theory and 6-DOF angles and the error of every method on the grid
  summary.json    the theory report, 6-DOF step statistics, error metrics per method
  alpha_beta.svg  alpha against beta: theory markers, 6-DOF line (Figures 5 and 6)
  error.svg       |xi_theory - xi_6dof| against time, one line per method
and DIR/summary.csv, one row per case. The error is measured as in the report:
rel_max = max |xi_theory - xi_6dof| / max |xi_6dof| over the grid.

Examples:
  tricyclic-compare run cases/vaughn1968_tricyclic.toml --out /tmp/tri
  tricyclic-compare run cases/*.toml --method vaughn-simplified --t-end 3";

#[derive(Debug, Args)]
struct RunArgs {
    /// Case files (TOML).
    #[arg(required = true, value_name = "CASE.toml")]
    cases: Vec<PathBuf>,

    /// Output directory.
    #[arg(long, default_value = "results", value_name = "DIR")]
    out: PathBuf,

    /// The theory method whose error is `error` in summary.json.
    #[arg(long, short, default_value = "exact", value_parser = parse_method, value_name = "M")]
    method: Method,

    /// End of the time grid in seconds [default: the case's run.t_end_s].
    #[arg(long, value_name = "S")]
    t_end: Option<f64>,

    /// Spacing of the time grid in seconds [default: the case's run.dt_s].
    #[arg(long, value_name = "S")]
    dt: Option<f64>,
}

#[derive(Debug, Args)]
struct RunAllArgs {
    /// Directory of case files; every *.toml in it is run, in name order.
    #[arg(long, default_value = "cases", value_name = "DIR")]
    cases: PathBuf,

    /// Output directory.
    #[arg(long, default_value = "results", value_name = "DIR")]
    out: PathBuf,

    /// Also replace the results table between the markers in this README.
    #[arg(long, value_name = "FILE")]
    readme: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct CheckArgs {
    /// Case files (TOML), each with a [check] table.
    #[arg(required = true, value_name = "CASE.toml")]
    cases: Vec<PathBuf>,

    /// The method the [check] table's top-level limits apply to.
    #[arg(long, short, default_value = "exact", value_parser = parse_method, value_name = "M")]
    method: Method,
}

#[derive(Debug, Args)]
struct PatternsArgs {
    /// Output directory for figure10_zero_roll.svg and figure11_rolling.svg.
    #[arg(long, default_value = "results/patterns", value_name = "DIR")]
    out: PathBuf,
}

#[derive(Debug, Args)]
struct ArmsArgs {
    /// Case file (TOML).
    #[arg(value_name = "CASE.toml")]
    case: PathBuf,

    /// The time of the diagram (s).
    #[arg(long, value_name = "T")]
    at: f64,

    /// Form of the solution.
    #[arg(long, short, default_value = "exact", value_parser = parse_method, value_name = "M")]
    method: Method,

    /// Output file [default: arms_<case name>_t<T>.svg].
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

const SIXDOF_EXAMPLES: &str = "\
The 6-DOF integrates the full Euler equations with the complete inertia tensor,
nonlinear aerodynamics, gravity and constant or atmospheric dynamic pressure,
as set by the case's [vehicle], [aero], [flight] and [sixdof] tables. Output
angles are in the non-rolling (aeroballistic) frame.

Examples:
  tricyclic-compare sixdof cases/vaughn1968_tricyclic.toml
  tricyclic-compare sixdof cases/vaughn1968_tricyclic.toml --t-end 3 --csv tri.csv
  tricyclic-compare sixdof cases/*.toml --json

The case-file format is described in README.md.";

#[derive(Debug, Args)]
struct SixdofArgs {
    #[command(flatten)]
    common: CaseArgs,
}

const THEORY_EXAMPLES: &str = "\
Methods (report equation numbers):
  exact              exact roots and arms: (78), (83), (88), (89)
  vaughn-full        Vaughn's roots (129), (130) in the exact arms: (123)-(128)
  vaughn-simplified  Vaughn's roots, damping dropped in the arms: (131)-(136)
  epicyclic          as vaughn-simplified without the trim arm: (137)-(140)

Examples:
  tricyclic-compare theory cases/vaughn1968_tricyclic.toml
  tricyclic-compare theory cases/vaughn1968_tricyclic.toml --method vaughn-simplified --json
  tricyclic-compare theory cases/vaughn1968_epicyclic.toml --t-end 3 --dt 0.01 --csv epi.csv
  tricyclic-compare theory cases/*.toml --out /tmp/theory

The case-file format is described in README.md.";

/// What every per-case command takes: the cases, the grid, the output form.
#[derive(Debug, Args)]
struct CaseArgs {
    /// Case files (TOML).
    #[arg(required = true, value_name = "CASE.toml")]
    cases: Vec<PathBuf>,

    /// End of the time grid in seconds [default: the case's run.t_end_s].
    #[arg(long, value_name = "S")]
    t_end: Option<f64>,

    /// Spacing of the time grid in seconds [default: the case's run.dt_s].
    #[arg(long, value_name = "S")]
    dt: Option<f64>,

    /// Write the time history to FILE (columns in README.md); one case only.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,

    /// Print one JSON object per case (one per line) instead of the table.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
struct TheoryArgs {
    #[command(flatten)]
    common: CaseArgs,

    /// Form of the solution: exact, vaughn-full, vaughn-simplified or epicyclic.
    #[arg(long, short, default_value = "exact", value_parser = parse_method, value_name = "M")]
    method: Method,

    /// Also write DIR/<case name>/theory.json and theory.csv for each case.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

fn parse_method(s: &str) -> Result<Method, String> {
    s.parse::<Method>().map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Theory(args) => each_case(&args.common, |p| theory_one(&args, p)),
        Command::Sixdof(args) => each_case(&args.common, |p| sixdof_one(&args.common, p)),
        Command::Run(args) => {
            run(&args.cases, &args.out, args.method, args.t_end, args.dt).map(|(code, _)| code)
        }
        Command::RunAll(args) => run_all(&args),
        Command::Check(args) => check(&args),
        Command::Patterns(args) => patterns::draw(&args.out).map(|()| ExitCode::SUCCESS),
        Command::Arms(args) => arms(&args),
        Command::Sweep(args) => run_sweep(&args),
        Command::Merge(args) => merge(&args),
    };
    match result {
        Ok(code) => code,
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tricyclic-compare: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain()
        .filter_map(|c| c.downcast_ref::<std::io::Error>())
        .any(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
}

/// Runs `one` on every case and prints what it returns; a case that fails
/// is reported on stderr and the others go on (exit code 1 at the end).
fn each_case(args: &CaseArgs, one: impl Fn(&Path) -> Result<String>) -> Result<ExitCode> {
    let CaseArgs {
        cases, csv, json, ..
    } = args;
    if csv.is_some() && cases.len() > 1 {
        bail!(
            "--csv writes one history: give one case file (theory --out DIR writes one per case)"
        );
    }
    let stdout = std::io::stdout();
    let mut failures = 0;
    for (n, path) in cases.iter().enumerate() {
        match one(path) {
            Ok(output) => {
                let mut out = stdout.lock();
                if n > 0 && !*json {
                    writeln!(out)?;
                }
                out.write_all(output.as_bytes())?;
            }
            Err(e) if is_broken_pipe(&e) => return Err(e),
            Err(e) => {
                eprintln!("tricyclic-compare: error: {e:#}");
                failures += 1;
            }
        }
    }
    Ok(if failures == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// Runs one case through the 6-DOF, writes its history, and returns what to print.
fn sixdof_one(args: &CaseArgs, path: &Path) -> Result<String> {
    let case = Case::load(path)?;
    let grid = case.grid_with(path, args.t_end, args.dt)?;
    let run = case.run_sixdof(path, &grid)?;
    let report = SixdofReport::new(&case, &run, &grid);
    if let Some(csv) = &args.csv {
        write_atomic(csv, |w| Ok(simulation::write_history_csv(&run, w)?))
            .with_context(|| format!("{}: cannot write the history", csv.display()))?;
    }
    Ok(if args.json {
        serde_json::to_string(&report)? + "\n"
    } else {
        report.table()
    })
}

/// Solves one case, writes its files, and returns what to print.
fn theory_one(args: &TheoryArgs, path: &Path) -> Result<String> {
    let common = &args.common;
    let case = Case::load(path)?;
    let grid = case.grid_with(path, common.t_end, common.dt)?;
    let (coefficients, solution) = case.solve(path, args.method)?;
    let report = TheoryReport::new(&case, &coefficients, &solution, &grid);
    let json = serde_json::to_string(&report)?;

    if let Some(csv) = &common.csv {
        write_atomic(csv, |w| Ok(write_history_csv(&solution, &grid, w)?))
            .with_context(|| format!("{}: cannot write the history", csv.display()))?;
    }
    if let Some(dir) = &args.out {
        let case_dir = dir.join(&case.name);
        write_dir_atomic(&case_dir, |tmp| {
            let mut pretty = serde_json::to_string_pretty(&report)?;
            pretty.push('\n');
            std::fs::write(tmp.join("theory.json"), pretty)?;
            let file = std::fs::File::create(tmp.join("theory.csv"))?;
            write_history_csv(&solution, &grid, std::io::BufWriter::new(file))?;
            Ok(())
        })
        .with_context(|| format!("{}: cannot write the results", case_dir.display()))?;
    }
    Ok(if common.json {
        json + "\n"
    } else {
        report.table()
    })
}

/// A compared case: its summary and its `[check]` rel_max limit, if any.
type Compared = (Summary, Option<f64>);

/// Compares each case, writes its directory, then `summary.csv` of those that
/// succeeded; a failing case is reported and the others go on.
fn run(
    cases: &[PathBuf],
    out: &Path,
    method: Method,
    t_end: Option<f64>,
    dt: Option<f64>,
) -> Result<(ExitCode, Vec<Compared>)> {
    let mut summaries = Vec::new();
    let mut limits = Vec::new();
    let mut seen = std::collections::BTreeMap::new();
    let mut failures = 0;
    let stdout = std::io::stdout();
    for path in cases {
        let one = |seen: &mut std::collections::BTreeMap<String, PathBuf>| -> Result<(Summary, Option<f64>)> {
            let case = Case::load(path)?;
            if let Some(first) = seen.insert(case.name.clone(), path.clone()) {
                bail!(
                    "{}: name {:?} is also the name of {}; each case writes DIR/<name>/",
                    path.display(),
                    case.name,
                    first.display()
                );
            }
            let cmp = Comparison::run(&case, path, method, t_end, dt)?;
            let dir = out.join(&case.name);
            write_dir_atomic(&dir, |tmp| cmp.write_files(tmp, path))
                .with_context(|| format!("{}: cannot write the results", dir.display()))?;
            Ok((cmp.summary(), case.check.map(|c| c.max_rel)))
        };
        match one(&mut seen) {
            Ok((summary, limit)) => {
                let mut o = stdout.lock();
                writeln!(o, "{}", summary.table())?;
                summaries.push(summary);
                limits.push(limit);
            }
            Err(e) => {
                eprintln!("tricyclic-compare: error: {e:#}");
                failures += 1;
            }
        }
    }
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create", out.display()))?;
    let csv = out.join("summary.csv");
    write_atomic(&csv, |w| Ok(batch::write_summary_csv(&summaries, w)?))
        .with_context(|| format!("{}: cannot write", csv.display()))?;
    let code = if failures == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    };
    Ok((code, summaries.into_iter().zip(limits).collect()))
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

/// The main job: every case into `out`, the batch table `summary.md`, the
/// characteristic-motion figures, and optionally the README's table.
fn run_all(args: &RunAllArgs) -> Result<ExitCode> {
    let (code, done) = run(
        &case_files(&args.cases)?,
        &args.out,
        Method::Exact,
        None,
        None,
    )?;
    let (summaries, limits): (Vec<Summary>, Vec<Option<f64>>) = done.into_iter().unzip();
    let table = batch::markdown_table(&summaries, &limits);
    let md = args.out.join("summary.md");
    write_atomic(&md, |w| Ok(w.write_all(table.as_bytes())?))
        .with_context(|| format!("{}: cannot write", md.display()))?;
    patterns::draw(&args.out.join("patterns"))?;
    if let Some(readme) = &args.readme {
        let text = std::fs::read_to_string(readme)
            .with_context(|| format!("{}: cannot read", readme.display()))?;
        let Some(updated) = batch::replace_readme_table(&text, &table) else {
            bail!(
                "{}: no results-table markers ({})",
                readme.display(),
                batch::README_START
            );
        };
        write_atomic(readme, |w| Ok(w.write_all(updated.as_bytes())?))
            .with_context(|| format!("{}: cannot write", readme.display()))?;
    }
    Ok(code)
}

/// Compares each case and checks it against its [check] table.
fn check(args: &CheckArgs) -> Result<ExitCode> {
    let mut failed = 0;
    for path in &args.cases {
        let one = || -> Result<bool> {
            let case = Case::load(path)?;
            let Some(limits) = case.check.clone() else {
                bail!("{}: no [check] table to check against", path.display());
            };
            let summary = Comparison::run(&case, path, args.method, None, None)?.summary();
            let mut pass = true;
            for v in limits.verdicts(&summary) {
                println!("{}", v.line);
                pass &= v.pass;
            }
            Ok(pass)
        };
        match one() {
            Ok(true) => {}
            Ok(false) => failed += 1,
            Err(e) => {
                println!("FAIL {}: {e:#}", path.display());
                failed += 1;
            }
        }
    }
    if failed == 0 {
        println!("all {} cases pass", args.cases.len());
        Ok(ExitCode::SUCCESS)
    } else {
        println!("{failed} of {} cases fail", args.cases.len());
        Ok(ExitCode::FAILURE)
    }
}

/// The arm diagram of one case at one time.
fn arms(args: &ArmsArgs) -> Result<ExitCode> {
    let case = Case::load(&args.case)?;
    let (_, solution) = case.solve(&args.case, args.method)?;
    if !(args.at.is_finite() && args.at >= 0.0) {
        bail!("--at must be a finite time >= 0, got {}", args.at);
    }
    let n = 400;
    let path: Vec<num_complex::Complex64> = (0..=n)
        .map(|k| solution.xi(args.at * k as f64 / n as f64))
        .collect();
    let file = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("arms_{}_t{}.svg", case.name, args.at)));
    let title = format!("{}: arms at t = {} s ({})", case.name, args.at, args.method);
    let svg = compare::plots::arms(&title, &solution, args.at, &path)?;
    write_atomic(&file, |w| Ok(w.write_all(svg.as_bytes())?))
        .with_context(|| format!("{}: cannot write the arm diagram", file.display()))?;
    println!("{}", file.display());
    Ok(ExitCode::SUCCESS)
}

fn run_sweep(args: &SweepArgs) -> Result<ExitCode> {
    use std::io::IsTerminal;
    let sweep = sweep::Sweep::load(&args.sweep)?;
    let options = sweep::RunOptions {
        out: args.out.clone().unwrap_or_else(|| sweep.default_out()),
        threads: args.threads,
        shard: args.shard.unwrap_or_default(),
        resume: args.resume,
        progress: std::io::stderr().is_terminal(),
    };
    eprintln!("{}", sweep::run(&sweep, &options)?);
    Ok(ExitCode::SUCCESS)
}

fn merge(args: &MergeArgs) -> Result<ExitCode> {
    sweep::merge(&args.dirs, &args.out)?;
    eprintln!("{}", args.out.join("points.csv").display());
    Ok(ExitCode::SUCCESS)
}
