//! `run`: the cases compared with the 6-DOF into a folder, or with
//! `--reference` one case compared with a history; then the folder's
//! `summary.csv` and `index.html`.

use super::common::{exit_code, in_file, reference_case};
use super::compared::{
    case_entries, compare_all, read_summary_csv, write_case_dir, write_page, write_summary_csv,
};
use super::plan::{Comparing, HistoryFile, RunPlan, RunTruth};
use crate::lock::{Busy, lock_folder};
use crate::output::create_folder;
use crate::report::batch;
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use anyhow::Result;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use tricyclic::Method;

/// `run`, against the truth its plan names.
pub(super) fn run(plan: &RunPlan) -> Result<ExitCode> {
    match &plan.truth {
        RunTruth::Sixdof(comparing) => run_sixdof(&plan.cases, &plan.out, comparing),
        RunTruth::Reference {
            case,
            method,
            history,
        } => run_reference(case, &plan.out, *method, history),
    }
}

/// Compares each case with the 6-DOF, writes its directory, then
/// `summary.csv` (the rows of the cases compared now replace theirs in an
/// existing file, whose other rows are kept: [`batch::merged_rows`]) and
/// `index.html` of every case in it. A failing case is reported and the
/// others go on.
fn run_sixdof(cases: &[PathBuf], out: &Path, comparing: &Comparing) -> Result<ExitCode> {
    let (_lock, outcome) = compare_all(cases, out, comparing)?;
    let summaries = outcome.summaries();
    if summaries.is_empty() {
        // Nothing compared: summary.csv, if there is one, still holds
        // exactly what it held.
        return Ok(exit_code(outcome.failed.len()));
    }
    let existing = read_summary_csv(out)?;
    let rows = batch::merged_rows(existing.as_deref(), out, &summaries);
    // The page shows every case of summary.csv, then the files that failed.
    let mut entries = case_entries(&rows);
    entries.extend(
        outcome
            .failed
            .iter()
            .map(|(path, why)| super::compared::Entry::Failed(path, why)),
    );
    write_summary_csv(out, &rows)?;
    write_page(out, &entries, &summaries)?;
    Ok(exit_code(outcome.failed.len()))
}

/// `run --reference FILE`: the theory against that history, into
/// `DIR/<case name>/` (formats in [`crate::report::summary`] and
/// [`crate::report::history_csv`]), and the folder's index.html.
fn run_reference(
    path: &Path,
    out: &Path,
    method: Method,
    history: &HistoryFile,
) -> Result<ExitCode> {
    let (case, reference) = reference_case(path, history)?;
    let rc = Comparison::reference(&case, reference, method).map_err(in_file(path))?;
    let summary = CaseSummary::with_fit(&rc);
    create_folder(out)?;
    let _lock = lock_folder(out, Busy::Wait, "run --reference")?;
    write_case_dir(&rc, &summary, &out.join(case.name()))?;
    // The page: the cases of summary.csv, then this and the folder's other
    // reference comparisons.
    let existing = read_summary_csv(out)?;
    let rows = batch::merged_rows(existing.as_deref(), out, &[]);
    write_page(out, &case_entries(&rows), std::slice::from_ref(&summary))?;
    crate::terminal::print(&summary.table())?;
    Ok(ExitCode::SUCCESS)
}
