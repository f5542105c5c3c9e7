//! What several commands share: a case error as an error of its file, the
//! exit code of a batch, an error's first line for a verdict or a table
//! row, a batch of cases printed one by one (`theory`, `sixdof`), and the
//! case and history of a comparison with a history (`run --reference`,
//! `check --reference`).

use super::is_broken_pipe;
use super::plan::{CasesPlan, HistoryFile, Print};
use crate::guard::guarded;
use crate::report::truth::Reference;
use crate::terminal;
use anyhow::Result;
use case::history::History;
use case::{CaseError, ValidCase};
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
/// line gives already), each reason once and as one line, user text shown
/// escaped ([`crate::text`]).
pub(super) fn first_line(e: &anyhow::Error) -> String {
    let text = crate::text::error_line(e);
    let line = crate::text::shown(&text);
    line.split_once(": ")
        .map_or(&*line, |(_, rest)| rest)
        .to_owned()
}

/// Runs `one` on every case of `plan` and prints what it returns; a case
/// that fails is reported on stderr and the others go on (exit code 1 at
/// the end).
pub(super) fn each_case(
    plan: &CasesPlan,
    one: impl Fn(&Path) -> Result<String>,
) -> Result<ExitCode> {
    let mut failures = 0;
    for (n, path) in plan.cases.iter().enumerate() {
        match guarded(&path.display().to_string(), || one(path)) {
            Ok(output) => match plan.print {
                Print::Table if n > 0 => terminal::print(&format!("\n{output}"))?,
                Print::Table => terminal::print(&output)?,
                Print::Json => terminal::print_json(&output)?,
            },
            Err(e) if is_broken_pipe(&e) => return Err(e),
            Err(e) => {
                terminal::error(&e);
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
