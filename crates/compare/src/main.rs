//! `tricyclic-compare`: the closed-form tricyclic theory of a rolling
//! missile's angular motion (Vaughn 1968) against a nonlinear 6-DOF, on case
//! files. This file only parses the command line and reports the outcome;
//! the commands are in `compare::commands`, and what they print (the error
//! that ends one, with user text escaped, and the exit code: 1 for an
//! error, 3 for an output that could not be written) goes through
//! `compare::commands::conclude`.

use compare::commands::{conclude, execute, parse, start};
use std::process::ExitCode;

fn main() -> ExitCode {
    start();
    match parse() {
        Ok(cli) => conclude(execute(cli)),
        Err(code) => code,
    }
}
