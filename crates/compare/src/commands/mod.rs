//! The commands of `tricyclic-compare`, as library functions that `main`
//! dispatches to and tests can call in-process.
//!
//! Every per-case command goes on past a case that fails: the failure is
//! reported on stderr with its file, field and reason, and the exit code is
//! 1 at the end. A panic inside one case (a bug, never an expected outcome)
//! is caught and reported the same way, so that one case cannot take a
//! batch down with it.

pub mod args;
mod cases;
mod check;
mod fit;
mod identify;

pub use args::Cli;
use args::Command;
use cases::{arms, run, run_all, run_reference, sixdof, theory};
use check::check;
use fit::fit;
use identify::identify;

use crate::{plot, sweep};
use anyhow::Result;
use args::{MergeArgs, SweepArgs};
use std::process::ExitCode;

/// Runs one parsed command line.
pub fn execute(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Theory(a) => theory(&a),
        Command::Sixdof(a) => sixdof(&a),
        Command::Run(a) => match &a.reference.reference {
            Some(file) => run_reference(&a, file),
            None => run(&a.cases, &a.out, a.method, a.t_end, a.dt),
        },
        Command::RunAll(a) => run_all(&a),
        Command::Check(a) => check(&a),
        Command::Fit(a) => fit(&a),
        Command::Identify(a) => identify(&a),
        Command::Patterns(a) => plot::patterns::draw(&a.out).map(|()| ExitCode::SUCCESS),
        Command::Arms(a) => arms(&a),
        Command::Sweep(a) => run_sweep(&a),
        Command::Merge(a) => merge(&a),
    }
}

/// Whether an error is a closed stdout (`... | head`), which ends a command
/// quietly.
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain()
        .filter_map(|c| c.downcast_ref::<std::io::Error>())
        .any(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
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
