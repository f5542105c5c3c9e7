//! `tricyclic-compare`: the closed-form tricyclic theory of a rolling
//! missile's angular motion (Vaughn 1968), on case files.

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use compare::case::Case;
use compare::output::{write_atomic, write_dir_atomic};
use compare::simulation::{self, SixdofReport};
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
  tricyclic-compare theory cases/*.toml --out results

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
