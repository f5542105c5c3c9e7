//! An output folder and its page: whatever `run`, `run-all`, `sweep` and
//! `identify --out` wrote into one folder, its `index.html` lists together,
//! whichever wrote last.
//!
//! The page is a view of the folder, rebuilt in full by each writer under
//! the folder's lock ([`crate::lock`]), so that none replaces another's
//! entry:
//!
//! - the cases are those of its summary.csv (and its comparisons against
//!   reference histories), each read back from its summary.json where this
//!   run did not compute it, each with its own page `NAME/index.html`;
//! - a sweep whose files are in the folder itself (its sweep.json) and an
//!   identification whose files are (its identify.json);
//! - the sweeps and identifications in its subfolders (`X/` and, one level
//!   deeper, `sweeps/X/`, `identify/X/`), each with its own page there.
//!
//! A folder that holds one sweep and nothing else has the sweep's page as
//! its index (`results/sweeps/NAME/index.html`), likewise one
//! identification; a folder that holds more has the summary
//! ([`crate::page::index`]) as its index, and the sweep's and the
//! identification's own pages as `sweep.html` and `identify.html`. A page
//! that the folder no longer calls for is removed: nothing stale is kept.

use crate::files::{CaseFile, FolderFile, IdentifyFile, SweepOutput};
use crate::output::{remove_if_exists, write_text};
use crate::page::folder::{Shown, reference_cases};
use crate::page::identify::IdentifyShown;
use crate::page::index::{Folder, Item, Row, patterns_in};
use crate::page::{case as case_page, files_in, folders_in, href, identify, index, sweep};
use crate::report::batch;
use crate::report::summary::CaseSummary;
use anyhow::{Context, Result};
use case::input;
use std::path::{Path, PathBuf};

/// The title of a folder's summary page.
pub(crate) const PAGE_TITLE: &str = "The tricyclic theory against the 6-DOF";

/// A case the page lists, in the order a run gives them.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Entry<'a> {
    /// A case with its folder `DIR/<name>/`.
    Case(&'a str),
    /// A case file that could not be compared this time, and the first
    /// line of why.
    Failed(&'a Path, &'a str),
}

/// The text of `dir`'s summary.csv (None when there is none).
pub(crate) fn read_summary_csv(dir: &Path) -> Result<Option<String>> {
    let csv = dir.join(FolderFile::SummaryCsv.name());
    if std::fs::symlink_metadata(&csv).is_err() {
        return Ok(None);
    }
    let text = input::read_text(&csv, input::DOCUMENT_MAX_BYTES, "a summary.csv")
        .with_context(|| format!("{}: cannot read", csv.display()))?;
    Ok(Some(text))
}

/// The cases of summary.csv's `rows`, in their order.
pub(crate) fn case_entries(rows: &[Vec<String>]) -> Vec<Entry<'_>> {
    rows.iter()
        .filter_map(|r| r.first())
        .map(|name| Entry::Case(name))
        .collect()
}

/// Writes `dir`'s pages after a command other than a run wrote into it
/// (a sweep, an identification): the cases are its summary.csv's. The
/// caller holds the folder's lock.
pub(crate) fn write_pages_kept(dir: &Path) -> Result<()> {
    let existing = read_summary_csv(dir)?;
    let rows = batch::merged_rows(existing.as_deref(), dir, &[]);
    write_pages(dir, &case_entries(&rows), &[])
}

/// Writes `dir`'s index.html and the pages it calls for (module docs):
/// `entries` are the cases listed (then the folder's reference
/// comparisons), `fresh` the summaries this run computed. The caller holds
/// the folder's lock.
pub(crate) fn write_pages(dir: &Path, entries: &[Entry<'_>], fresh: &[CaseSummary]) -> Result<()> {
    let mut cases: Vec<Row<'_>> = entries
        .iter()
        .map(|e| match *e {
            Entry::Case(name) => Row::Case(Box::new(Shown::of(dir, name, fresh))),
            Entry::Failed(file, why) => Row::Failed(file.display().to_string(), why.to_owned()),
        })
        .collect();
    let listed: Vec<&str> = entries
        .iter()
        .filter_map(|e| match *e {
            Entry::Case(name) => Some(name),
            Entry::Failed(..) => None,
        })
        .collect();
    cases.extend(
        reference_cases(dir, &listed, fresh)
            .into_iter()
            .map(|s| Row::Case(Box::new(s))),
    );
    for row in &cases {
        if let Row::Case(shown) = row
            && shown.summary.is_ok()
        {
            let page = dir.join(&shown.name).join(CaseFile::Page.name());
            write_text(&page, &case_page::render(shown))?;
        }
    }
    let sweep_here = dir.join(SweepOutput::Info.name()).is_file()
        && dir.join(SweepOutput::Points.name()).is_file();
    let identify_here = dir.join(IdentifyFile::Json.name()).is_file();
    let (sweeps_below, identifications_below) = below(dir);
    let others = !cases.is_empty() || !sweeps_below.is_empty() || !identifications_below.is_empty();
    let index = dir.join(FolderFile::Page.name());
    let sweep_page = dir.join(FolderFile::SweepPage.name());
    let identify_page = dir.join(FolderFile::IdentifyPage.name());
    // One sweep or one identification alone: its page is the index.
    if sweep_here && !identify_here && !others {
        remove_if_exists(&sweep_page)?;
        remove_if_exists(&identify_page)?;
        let page = crate::sweep::page::read(dir)?;
        return write_text(&index, &sweep::render(&page));
    }
    if identify_here && !sweep_here && !others {
        remove_if_exists(&sweep_page)?;
        remove_if_exists(&identify_page)?;
        let page = IdentifyShown::read(dir)?;
        return write_text(&index, &identify::render(&page));
    }
    let sweeps = items_of_kind(
        &sweep_page,
        sweep_here,
        sweeps_below,
        crate::sweep::page::read,
        sweep::render,
    )?;
    let identifications = items_of_kind(
        &identify_page,
        identify_here,
        identifications_below,
        IdentifyShown::read,
        identify::render,
    )?;
    let files = files_in(dir)
        .into_iter()
        .filter(|f| f == FolderFile::SummaryCsv.name() || f == FolderFile::SummaryMd.name())
        .collect();
    let folder = Folder {
        cases,
        sweeps,
        identifications,
        patterns: patterns_in(dir),
        files,
        peers: index::peers_in(dir),
    };
    write_text(&index, &index::render(PAGE_TITLE, folder))
}

/// The items of one kind for the index: where `here`, the one whose files
/// are in the folder itself, its own page `page` beside the index written
/// with `render` (else `page` is removed, stale); then those `below`, each
/// read with `read`.
fn items_of_kind<T>(
    page: &Path,
    here: bool,
    below: Found,
    read: impl Fn(&Path) -> Result<T>,
    render: fn(&T) -> String,
) -> Result<Vec<Item<T>>> {
    let mut items = Vec::new();
    if here {
        // The page lies in the folder it shows.
        let shown = read(page.parent().unwrap_or(Path::new(".")));
        if let Ok(s) = &shown {
            write_text(page, &render(s))?;
        }
        items.push(Item {
            page: page
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            shown: shown.map_err(|e| format!("{e:#}")),
        });
    } else {
        remove_if_exists(page)?;
    }
    items.extend(below.into_iter().map(|(segments, d)| Item {
        page: page_of(&segments),
        shown: read(&d).map_err(|e| format!("{e:#}")),
    }));
    Ok(items)
}

/// The page of the folder at `segments` below the index.
fn page_of(segments: &[String]) -> String {
    let mut all: Vec<&str> = segments.iter().map(String::as_str).collect();
    all.push(FolderFile::Page.name());
    href(&all)
}

/// The sweeps and the identifications in `dir`'s subfolders, `X/` and one
/// level deeper below a subfolder that is neither a case, a sweep nor an
/// identification (`sweeps/X/`), each as its path's segments and folder,
/// by name.
type Found = Vec<(Vec<String>, PathBuf)>;
fn below(dir: &Path) -> (Found, Found) {
    let (mut sweeps, mut identifications) = (Vec::new(), Vec::new());
    let mut visit = |segments: Vec<String>, d: PathBuf, deeper: bool| {
        if d.join(SweepOutput::Info.name()).is_file() {
            sweeps.push((segments, d));
            return None;
        }
        if d.join(IdentifyFile::Json.name()).is_file() {
            identifications.push((segments, d));
            return None;
        }
        let grouping = deeper
            && !d.join(CaseFile::Summary.name()).is_file()
            && d.file_name()
                .is_some_and(|n| n != FolderFile::Patterns.name());
        grouping.then_some((segments, d))
    };
    let mut groups = Vec::new();
    for name in folders_in(dir) {
        if let Some(g) = visit(vec![name.clone()], dir.join(&name), true) {
            groups.push(g);
        }
    }
    for (segments, d) in groups {
        for name in folders_in(&d) {
            let mut s = segments.clone();
            s.push(name.clone());
            visit(s, d.join(&name), false);
        }
    }
    (sweeps, identifications)
}
