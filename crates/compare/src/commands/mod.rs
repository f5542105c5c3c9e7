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
//!
//! The process around them ([`start`], [`parse`], [`conclude`]): what is
//! printed goes through `crate::terminal`, never with a panic; an output
//! that could not be written (a file, stdout, stderr) ends the process with
//! exit code 3, after a message where stderr can still take one; a closed
//! stdout (`... | head`) ends it quietly.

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

use crate::terminal::{self, OUTPUT_FAILED, Unwritten};
use anyhow::Result;
use std::io::Write;
use std::process::ExitCode;

/// What the process does before anything else: a file-size limit fails a
/// write (reported) instead of killing the process
/// (`crate::output::ignore_file_size_signal`).
pub fn start() {
    crate::output::ignore_file_size_signal();
}

/// The command line, parsed; or, when it asks for help or is refused, the
/// exit code after clap's text (on stdout for help, on stderr for a usage
/// error), printed without a panic. An argument holding a hidden character
/// (a newline, an escape) is shown escaped (`crate::text`), the text then
/// without colour.
pub fn parse() -> Result<Cli, ExitCode> {
    use clap::Parser;
    let e = match Cli::try_parse() {
        Ok(cli) => return Ok(cli),
        Err(e) => e,
    };
    let code = ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(1));
    let hostile: Vec<String> = std::env::args_os()
        .map(|a| a.to_string_lossy().into_owned())
        .filter(|a| a.chars().any(crate::text::is_hidden))
        .collect();
    let printed = if hostile.is_empty() {
        match e.print().and_then(|()| std::io::stdout().flush()) {
            Err(io) if e.use_stderr() => {
                terminal::stderr_failed(&io);
                Ok(())
            }
            Err(io) => Err(Unwritten::new("stdout", "cannot write", io)),
            Ok(()) => Ok(()),
        }
    } else {
        let text = escaped_usage(&e, &hostile);
        if e.use_stderr() {
            terminal::say_lines(&text);
            Ok(())
        } else {
            terminal::print(&text)
        }
    };
    Err(conclude(
        printed.map(|()| code).map_err(anyhow::Error::from),
    ))
}

/// clap's text of `e` with the `hostile` arguments (and their values after
/// `=`) shown as the messages show user text: rendered without clap's
/// styles, so that every escape in it is the user's, each argument
/// replaced by its escaped form (the longest first), then every other
/// hidden character but the line breaks escaped as it is printed.
fn escaped_usage(e: &clap::Error, hostile: &[String]) -> String {
    use clap::CommandFactory;
    let plain = Cli::command()
        .styles(clap::builder::Styles::plain())
        .try_get_matches()
        .err();
    let mut text = plain.map_or_else(|| e.render().to_string(), |p| p.render().ansi().to_string());
    let mut parts: Vec<&str> = hostile
        .iter()
        .flat_map(|a| [a.as_str(), a.split_once('=').map_or("", |(_, v)| v)])
        .filter(|p| p.chars().any(crate::text::is_hidden))
        .collect();
    parts.sort_by_key(|p| std::cmp::Reverse(p.len()));
    for part in parts {
        text = text.replace(part, &crate::text::shown(part));
    }
    text
}

/// The exit code of a command's outcome, after its error (if any) on
/// stderr: the command's own code, 1 for an error, 0 for a closed stdout;
/// 3 (`terminal::OUTPUT_FAILED`) whenever an output could not be written.
pub fn conclude(outcome: Result<ExitCode>) -> ExitCode {
    let code = match outcome {
        Ok(code) => code,
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            terminal::error(&e);
            ExitCode::FAILURE
        }
    };
    if terminal::output_failed() {
        ExitCode::from(OUTPUT_FAILED)
    } else {
        code
    }
}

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
