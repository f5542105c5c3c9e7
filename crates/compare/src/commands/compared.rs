//! Cases compared into a run's folder (`run`, `run-all`): each case's
//! folder `DIR/<case name>/` with the files of [`CaseFile`] (each written
//! here, by [`CaseDir::write`]), the batch of cases compared one by one
//! under the folder's lock, the folder's `summary.csv` (read and written),
//! and its page, drawn from the summaries just computed.

use super::common::{first_line, in_file};
use super::plan::Comparing;
use crate::files::{CaseFile, FolderFile};
pub(super) use crate::folder::{Entry, case_entries, read_summary_csv};
use crate::guard::guarded;
use crate::lock::{Busy, FolderLock, lock_folder};
use crate::output::{Staging, create_folder, drawn, write_atomic, write_dir_atomic};
use crate::plot;
use crate::report::batch;
use crate::report::comparison::Comparison;
use crate::report::history_csv;
use crate::report::summary::CaseSummary;
use crate::report::truth::Truth;
use crate::terminal::{self, Kind};
use anyhow::{Context, Result, bail};
use case::ValidCase;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use tricyclic::TimeGrid;

/// A compared case's folder, being written: the comparison, its summary,
/// and the finer 6-DOF run that the figures against the 6-DOF share,
/// made when the first of them is drawn.
struct CaseDir<'a> {
    cmp: &'a Comparison<'a>,
    summary: &'a CaseSummary,
    /// Where the folder goes (named in notes).
    dir: &'a Path,
    fine: Option<Option<(TimeGrid, sixdof::Run)>>,
}

impl CaseDir<'_> {
    /// The finer 6-DOF run, or `None` after a note (once) that the figures
    /// that need it are not drawn.
    fn fine(&mut self) -> Option<&(TimeGrid, sixdof::Run)> {
        let (cmp, dir) = (self.cmp, self.dir);
        self.fine
            .get_or_insert_with(|| match cmp.fine_run() {
                Ok(fine) => Some(fine),
                Err(e) => {
                    terminal::message(
                        Kind::Note,
                        &format!(
                            "{}: {} and {} not drawn: the finer 6-DOF run they need failed: {e}",
                            dir.display(),
                            CaseFile::AlphaBeta.name(),
                            CaseFile::Error.name()
                        ),
                    );
                    None
                }
            })
            .as_ref()
    }

    /// Writes `file` into the folder being built, `tmp`. A figure that
    /// cannot be drawn is a note on stderr (naming it in the folder, where
    /// it would have gone), never the loss of the data.
    fn write(&mut self, file: CaseFile, tmp: &Staging<'_>) -> Result<()> {
        let name = file.name();
        let (cmp, summary, dir) = (self.cmp, self.summary, self.dir);
        let figure = |make: &dyn Fn() -> Result<String>| -> Result<()> {
            if let Some(svg) = drawn(&dir.join(name), make) {
                tmp.write(name, svg.as_bytes())?;
            }
            Ok(())
        };
        match file {
            CaseFile::Summary => {
                let mut json = serde_json::to_string_pretty(summary)?;
                json.push('\n');
                tmp.write(name, json.as_bytes())?;
            }
            CaseFile::History => tmp.write_with(name, |w| Ok(history_csv::write(cmp, w)?))?,
            // Written with the folder's pages (crate::folder), not here.
            CaseFile::Page => {}
            CaseFile::ErrorBudget => {
                let agreement = cmp.case.agreement_percent();
                figure(&|| plot::comparison::error_budget(summary, agreement))?
            }
            CaseFile::AlphaBeta => match &cmp.truth {
                Truth::Reference(_) => figure(&|| plot::comparison::reference_alpha_beta(cmp))?,
                Truth::Sixdof(_) => {
                    if let Some(fine) = self.fine() {
                        figure(&|| plot::comparison::alpha_beta(cmp, fine))?;
                    }
                }
            },
            CaseFile::Error => {
                if let Some(fine) = self.fine() {
                    figure(&|| plot::comparison::error(cmp, fine))?;
                }
            }
            CaseFile::AmplitudePlane | CaseFile::Arms => {
                // Where the amplitude equations follow the arms (the
                // quasi-linear step): their run is the conditions' own.
                let flown = summary
                    .amplitude_plane
                    .as_ref()
                    .is_some_and(|a| a.flown.is_some());
                let theory = cmp.case.theory();
                if flown
                    && let Ok(run) =
                        tricyclic::budget::amplitude(theory, &cmp.grid, cmp.case.segments())
                {
                    if file == CaseFile::AmplitudePlane {
                        figure(&|| plot::amplitude::plane(cmp, summary, &run))?;
                    } else {
                        figure(&|| plot::amplitude::arms(cmp, summary, &run))?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// Writes the folder of the compared case `cmp`, whose summary is
/// `summary`, at `dir`: the files of [`CaseFile::written`] in their order,
/// the data files first, built aside and put in place when complete.
pub(super) fn write_case_dir(
    cmp: &Comparison<'_>,
    summary: &CaseSummary,
    dir: &Path,
) -> Result<()> {
    let files = CaseFile::written(summary.against());
    let names: Vec<&str> = files.iter().map(|f| f.name()).collect();
    write_dir_atomic(dir, &names, |tmp| {
        let mut case_dir = CaseDir {
            cmp,
            summary,
            dir,
            fine: None,
        };
        files.iter().try_for_each(|&f| case_dir.write(f, tmp))
    })
    .with_context(|| format!("{}: cannot write the results", dir.display()))
}

/// A compared case: its summary and its `[check]` rel_max limit, if any.
pub(super) type Compared = (CaseSummary, Option<f64>);

/// What [`compare_all`] did: the compared cases and the case files that
/// failed with why, in the order given.
pub(super) struct Outcome {
    pub(super) compared: Vec<Compared>,
    pub(super) failed: Vec<(PathBuf, String)>,
    /// Each case file's place: `Ok(i)`, `compared[i]`, or `Err(i)`,
    /// `failed[i]`.
    order: Vec<Result<usize, usize>>,
}

impl Outcome {
    /// The summaries computed.
    pub(super) fn summaries(&self) -> Vec<CaseSummary> {
        self.compared.iter().map(|(s, _)| s.clone()).collect()
    }

    /// The rows of index.html, one per case file, in order.
    pub(super) fn page_entries(&self) -> Vec<Entry<'_>> {
        self.order
            .iter()
            .map(|o| match *o {
                Ok(i) => Entry::Case(&self.compared[i].0.case),
                Err(i) => Entry::Failed(&self.failed[i].0, &self.failed[i].1),
            })
            .collect()
    }

    /// The rows of the Markdown table, one per case file, in order.
    pub(super) fn table_rows(&self) -> Vec<batch::TableRow<'_>> {
        self.order
            .iter()
            .map(|o| match *o {
                Ok(i) => batch::TableRow::Compared(&self.compared[i].0, self.compared[i].1),
                Err(i) => batch::TableRow::Failed(&self.failed[i].0, &self.failed[i].1),
            })
            .collect()
    }
}

/// Compares one case as `comparing` says and writes its folder in `out`;
/// `seen` holds the names taken so far, with their files.
fn compare_one(
    path: &Path,
    out: &Path,
    comparing: &Comparing,
    seen: &mut BTreeMap<String, PathBuf>,
) -> Result<Compared> {
    let case = ValidCase::load(path)?;
    if let Some(first) = seen.insert(case.name().to_owned(), path.to_owned()) {
        bail!(
            "{}: name {:?} is also the name of {}; each case writes DIR/<name>/",
            path.display(),
            case.name(),
            first.display()
        );
    }
    let grid = comparing.grid.of(&case).map_err(in_file(path))?;
    let cmp = Comparison::sixdof(&case, comparing.method, grid).map_err(in_file(path))?;
    let summary = CaseSummary::with_fit(&cmp);
    write_case_dir(&cmp, &summary, &out.join(case.name()))?;
    Ok((summary, case.case().check.as_ref().map(|c| c.max_rel)))
}

/// Compares every case into `out` as `comparing` says, holding the
/// folder's lock (which the caller keeps while it writes the folder's
/// summaries); prints each case's table, and reports a case that fails on
/// stderr while the others go on.
pub(super) fn compare_all(
    cases: &[PathBuf],
    out: &Path,
    comparing: &Comparing,
) -> Result<(FolderLock, Outcome)> {
    create_folder(out)?;
    let lock = lock_folder(out, Busy::Wait, "a run")?;
    let mut compared = Vec::new();
    let mut failed = Vec::new();
    let mut order = Vec::new();
    let mut seen = BTreeMap::new();
    for path in cases {
        let one = guarded(&path.display().to_string(), || {
            compare_one(path, out, comparing, &mut seen)
        });
        match one {
            Ok((summary, limit)) => {
                terminal::print_line(&summary.table())?;
                order.push(Ok(compared.len()));
                compared.push((summary, limit));
            }
            Err(e) => {
                terminal::error(&e);
                order.push(Err(failed.len()));
                failed.push((path.clone(), first_line(&e)));
            }
        }
    }
    Ok((
        lock,
        Outcome {
            compared,
            failed,
            order,
        },
    ))
}

/// Writes `out`'s summary.csv with `rows` ([`batch::write_rows`]).
pub(super) fn write_summary_csv(out: &Path, rows: &[Vec<String>]) -> Result<()> {
    let csv = out.join(FolderFile::SummaryCsv.name());
    write_atomic(&csv, |w| Ok(batch::write_rows(rows.iter().cloned(), w)?))
        .with_context(|| format!("{}: cannot write", csv.display()))
}

/// Writes the folder's pages (`crate::folder`): `entries`, then the
/// folder's reference comparisons; `fresh` are the summaries this run
/// computed, which the pages show as they are (only an earlier run's case
/// is read back).
pub(super) fn write_page(out: &Path, entries: &[Entry<'_>], fresh: &[CaseSummary]) -> Result<()> {
    crate::folder::write_pages(out, entries, fresh)
}
