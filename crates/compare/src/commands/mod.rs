//! The commands of `tricyclic-compare`, as library functions that `main`
//! dispatches to and tests can call in-process. The command line is
//! parsed by clap (`args`), turned once into the command's plan, every
//! option checked (`plan`), and the plan run by its command's function.
//!
//! | module | does |
//! |---|---|
//! | `args` | the command line: every subcommand's arguments and help |
//! | `plan` | each command's options as the validated plan its function takes |
//! | `common` | what several commands share: errors of a case file, exit codes, a batch of cases |
//! | `compared` | cases compared into a run's folder: each case's files, the batch, the page |
//! | `theory` | `theory` |
//! | `sixdof` | `sixdof` |
//! | `run` | `run`, and `run --reference` |
//! | `run_all` | `run-all`, the main job |
//! | `check` | `check`, and `check --reference` |
//! | `fit` | `fit` |
//! | `identify` | `identify` |
//! | `arms` | `arms` |
//! | `sweep` | `sweep` and `merge` |
//!
//! Every per-case command goes on past a case that fails: the failure is
//! reported on stderr with its file, field and reason, and the exit code is
//! 1 at the end. A panic inside one case (a bug, never an expected outcome)
//! is caught and reported the same way, so that one case cannot take a
//! batch down with it.

pub(crate) mod args;
mod arms;
mod check;
mod common;
mod compared;
mod fit;
mod identify;
mod plan;
mod run;
mod run_all;
mod sixdof;
mod sweep;
mod theory;

pub use args::Cli;
use plan::Plan;

use anyhow::Result;
use std::process::ExitCode;

/// Runs one parsed command line: plans it, then runs the plan.
pub fn execute(cli: Cli) -> Result<ExitCode> {
    match Plan::new(cli.command)? {
        Plan::Theory(p) => theory::theory(&p),
        Plan::Sixdof(p) => sixdof::sixdof(&p),
        Plan::Run(p) => run::run(&p),
        Plan::RunAll(p) => run_all::run_all(&p),
        Plan::Check(p) => check::check(&p),
        Plan::Fit(p) => fit::fit(&p),
        Plan::Identify(p) => identify::identify(&p),
        Plan::Patterns(out) => crate::plot::patterns::draw(&out).map(|()| ExitCode::SUCCESS),
        Plan::Arms(p) => arms::arms(&p),
        Plan::Sweep(p) => sweep::run_sweep(&p),
        Plan::Merge(p) => sweep::merge(&p),
    }
}

/// Whether an error is a closed stdout (`... | head`), which ends a command
/// quietly.
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain()
        .filter_map(|c| c.downcast_ref::<std::io::Error>())
        .any(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
}
