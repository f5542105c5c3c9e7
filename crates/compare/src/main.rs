//! `tricyclic-compare`: the closed-form tricyclic theory of a rolling
//! missile's angular motion (Vaughn 1968) against a nonlinear 6-DOF, on case
//! files. This file only parses the command line and reports the outcome;
//! the commands are in `compare::commands`.

use clap::Parser;
use compare::commands::{Cli, execute, is_broken_pipe};
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match execute(cli) {
        Ok(code) => code,
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tricyclic-compare: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
