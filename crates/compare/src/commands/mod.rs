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

pub use args::{Cli, Command};
pub use cases::{arms, check, run, run_all, sixdof, theory};

use crate::{plot, sweep};
use anyhow::{Result, bail};
use args::{MergeArgs, SweepArgs};
use std::path::PathBuf;
use std::process::ExitCode;

/// Runs one parsed command.
pub fn execute(command: Command) -> Result<ExitCode> {
    match command {
        Command::Theory(a) => theory(&a),
        Command::Sixdof(a) => sixdof(&a),
        Command::Run(a) => run(&a.cases, &a.out, a.method, a.t_end, a.dt).map(|r| r.code),
        Command::RunAll(a) => run_all(&a),
        Command::Check(a) => check(&a),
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

/// `f()`, with a panic turned into an error that says it is a bug.
pub(crate) fn guarded<T>(what: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let why = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown cause".to_owned());
            bail!("{what}: internal error (a bug, please report it): {why}")
        }
    }
}

/// The most worker threads `sweep --threads` accepts.
pub const MAX_THREADS: usize = 256;

fn run_sweep(args: &SweepArgs) -> Result<ExitCode> {
    use std::io::IsTerminal;
    let sweep = sweep::Sweep::load(&args.sweep)?;
    if let Some(n) = args.threads
        && !(1..=MAX_THREADS).contains(&n)
    {
        bail!("--threads must be between 1 and {MAX_THREADS}, got {n}");
    }
    let shard = args.shard.unwrap_or(sweep::Shard { k: 0, n: 1 });
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results/sweeps").join(&sweep.file.name));
    let options = sweep::RunOptions {
        out: out.clone(),
        threads: args.threads,
        shard,
        resume: args.resume,
        progress: std::io::stderr().is_terminal(),
    };
    let failed = sweep::run(&sweep, &options)?;
    if shard.n == 1 {
        crate::sweep_plots::draw(&out, &sweep.file.method)?;
    }
    eprintln!(
        "{}: {} points, {failed} failed",
        out.join("points.csv").display(),
        (0..sweep.points.len())
            .filter(|k| k % shard.n == shard.k)
            .count()
    );
    Ok(ExitCode::SUCCESS)
}

fn merge(args: &MergeArgs) -> Result<ExitCode> {
    sweep::merge(&args.dirs, &args.out)?;
    eprintln!("{}", args.out.join("points.csv").display());
    Ok(ExitCode::SUCCESS)
}
