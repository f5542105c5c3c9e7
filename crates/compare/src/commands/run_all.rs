//! `run-all`, the main job: every case of a folder compared with the
//! 6-DOF, then `summary.csv` of exactly these cases, the batch table
//! `summary.md`, the characteristic-motion figures, the page `index.html`
//! and optionally the README's table.

use super::common::exit_code;
use super::compared::{compare_all, read_summary_csv, write_page, write_summary_csv};
use super::plan::RunAllPlan;
use crate::files::FolderFile;
use crate::output::write_text;
use crate::plot;
use crate::report::batch;
use anyhow::{Context, Result, bail};
use case::input;
use std::path::Path;
use std::process::ExitCode;

/// `run-all`: every case into the output folder, `summary.csv` of exactly
/// these cases (a case that failed keeps its earlier row), `summary.md`,
/// the pattern figures, the pages ([`crate::folder`]) and the README's
/// table with `--readme`.
pub(super) fn run_all(plan: &RunAllPlan) -> Result<ExitCode> {
    let out = &plan.out;
    let (_lock, outcome) = compare_all(&plan.cases, out, &RunAllPlan::COMPARING)?;
    let failures = outcome.failed.len();
    let summaries = outcome.summaries();
    // With every case compared, the file holds exactly these cases, in name
    // order (rows of cases no longer in the directory are stale); a case
    // that failed keeps its earlier row.
    let rows: Vec<Vec<String>> = if failures == 0 {
        summaries.iter().map(batch::row).collect()
    } else {
        let existing = read_summary_csv(out)?;
        batch::merged_rows(existing.as_deref(), out, &summaries)
    };
    write_summary_csv(out, &rows)?;
    let table = batch::markdown_table(&outcome.table_rows());
    write_text(&out.join(FolderFile::SummaryMd.name()), &table)?;
    plot::patterns::draw(&out.join(FolderFile::Patterns.name()))?;
    write_page(out, &outcome.page_entries(), &summaries)?;
    if let Some(readme) = &plan.readme {
        replace_readme_table(readme, &table)?;
    }
    Ok(exit_code(failures))
}

/// Replaces the results table between the markers of `readme` by `table`.
fn replace_readme_table(readme: &Path, table: &str) -> Result<()> {
    let text = input::read_text(readme, input::DOCUMENT_MAX_BYTES, "a README")
        .with_context(|| format!("{}: cannot read", readme.display()))?;
    let Some(updated) = batch::replace_readme_table(&text, table) else {
        bail!(
            "{}: no results-table markers ({})",
            readme.display(),
            batch::README_START
        );
    };
    write_text(readme, &updated)
}
