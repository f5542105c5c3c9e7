//! What several commands share: a case error as an error of its file, the
//! exit code of a batch, an error's first line for a verdict or a table
//! row, a batch of cases printed one by one (`theory`, `sixdof`), and the
//! case and history of a comparison with a history (`run --reference`,
//! `check --reference`).

use super::is_broken_pipe;
use super::plan::{CasesPlan, HistoryFile, Print};
use crate::guard::guarded;
use crate::report::truth::Reference;
use anyhow::Result;
use case::history::History;
use case::{CaseError, ValidCase};
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

/// A case error as an error of the case file `path`.
pub(super) fn in_file(path: &Path) -> impl FnOnce(CaseError) -> anyhow::Error + '_ {
    move |e| e.in_file(path).into()
}

/// Exit code 1 when anything failed.
pub(super) fn exit_code(failures: usize) -> ExitCode {
    if failures == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// The error's message without the file it names first (which the verdict
/// line gives already).
pub(super) fn first_line(e: &anyhow::Error) -> String {
    let text = format!("{e:#}");
    let line = text.lines().next().unwrap_or_default();
    line.split_once(": ")
        .map_or(line, |(_, rest)| rest)
        .to_owned()
}

/// Runs `one` on every case of `plan` and prints what it returns; a case
/// that fails is reported on stderr and the others go on (exit code 1 at
/// the end).
pub(super) fn each_case(
    plan: &CasesPlan,
    one: impl Fn(&Path) -> Result<String>,
) -> Result<ExitCode> {
    let stdout = std::io::stdout();
    let mut failures = 0;
    for (n, path) in plan.cases.iter().enumerate() {
        match guarded(&path.display().to_string(), || one(path)) {
            Ok(output) => {
                let mut out = stdout.lock();
                if n > 0 && plan.print == Print::Table {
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
    Ok(exit_code(failures))
}

/// The case `path`, and the history `file` as its reference.
pub(super) fn reference_case(path: &Path, file: &HistoryFile) -> Result<(ValidCase, Reference)> {
    let case = ValidCase::load(path)?;
    let history = History::read(&file.path, &file.columns, Default::default())?;
    Ok((case, Reference::new(history)?))
}
