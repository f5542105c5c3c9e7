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
            eprintln!("tricyclic-compare: error: {}", visible(&format!("{e:#}")));
            ExitCode::FAILURE
        }
    }
}

/// A message with its control characters (a NUL in a file name, an escape
/// in a fuzzed key) written as escapes, so that what the terminal shows is
/// what the message holds; line breaks and tabs stay.
fn visible(message: &str) -> String {
    message
        .chars()
        .map(|c| match c {
            '\n' | '\t' => c.to_string(),
            c if c.is_control() => c.escape_unicode().to_string(),
            c => c.to_string(),
        })
        .collect()
}
