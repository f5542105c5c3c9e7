//! What a run's folder holds, as its page shows it: each case's summary
//! and the files beside it. A case the run compared is shown from the
//! summary it computed, in memory; only a case of an earlier run (whose
//! folder is there, but which this run did not compare) is read back from
//! its `summary.json`, through the type that writes it ([`CaseSummary`]).
//! Nothing here trusts the folder: a summary.json that cannot be read, is
//! not one the tool wrote, or is another case's, is a reason shown on the
//! page, never a failure of the command.

use super::{Regression, files_in, folders_in};
use crate::files::{Against, CaseFile, FolderFile, case_figures};
use crate::report::summary::CaseSummary;
use case::input;
use std::borrow::Cow;
use std::path::Path;

/// A case as the page shows it: its summary (or why it cannot be read) and
/// the files of its folder.
pub(crate) struct Shown<'a> {
    pub(crate) name: String,
    pub(crate) summary: std::result::Result<Cow<'a, CaseSummary>, String>,
    /// The SVG files, in [`case_figures`] order then by name.
    pub(crate) figures: Vec<String>,
    /// The other files, by name.
    pub(crate) files: Vec<String>,
}

impl<'a> Shown<'a> {
    /// The case `name` of `dir`: from `fresh`, the summaries this run
    /// computed, when it is one of them, else read back from its folder.
    pub(crate) fn of(dir: &Path, name: &str, fresh: &'a [CaseSummary]) -> Self {
        match fresh.iter().find(|s| s.case == name) {
            Some(s) => Self::with(dir, name, Ok(Cow::Borrowed(s))),
            None => Self::read(dir, name),
        }
    }

    /// The case `name` of an earlier run: its `summary.json`, read back.
    fn read(dir: &Path, name: &str) -> Self {
        let file = dir.join(name).join(CaseFile::Summary.name());
        let summary = input::read_text(&file, input::DOCUMENT_MAX_BYTES, "a summary.json")
            .map_err(|e| e.to_string())
            .and_then(|text| {
                serde_json::from_str::<CaseSummary>(&text)
                    .map_err(|e| format!("summary.json is not a summary the tool wrote: {e}"))
            })
            .and_then(|s| {
                if s.case == name {
                    Ok(Cow::Owned(s))
                } else {
                    Err(format!(
                        "summary.json is of the case {:?}, not of its folder's",
                        s.case
                    ))
                }
            });
        Self::with(dir, name, summary)
    }

    /// The case `name` with `summary` and the files of its folder.
    fn with(
        dir: &Path,
        name: &str,
        summary: std::result::Result<Cow<'a, CaseSummary>, String>,
    ) -> Self {
        let all = files_in(&dir.join(name));
        let against = summary.as_ref().map_or(Against::Sixdof, |s| s.against());
        let mut figures: Vec<String> = case_figures(against)
            .iter()
            .map(|(f, _)| (*f).to_owned())
            .filter(|f| all.contains(f))
            .collect();
        figures.extend(
            all.iter()
                .filter(|f| f.ends_with(".svg") && !figures.contains(f))
                .cloned()
                .collect::<Vec<_>>(),
        );
        // The case's own page is where the files are listed, not one of them.
        let files = all
            .into_iter()
            .filter(|f| !f.ends_with(".svg") && f != FolderFile::Page.name())
            .collect();
        Self {
            name: name.to_owned(),
            summary,
            figures,
            files,
        }
    }

    /// The regression verdict: the case against its `[check]` limits.
    pub(crate) fn regression(&self) -> Regression {
        match &self.summary {
            Ok(s) => match &s.check {
                Some(c) if c.pass => Regression::Within,
                Some(_) => Regression::Outside,
                None => Regression::NoLimits,
            },
            Err(_) => Regression::NotCompared,
        }
    }

    /// What the case was compared with (the 6-DOF where its summary
    /// cannot be read).
    pub(crate) fn against(&self) -> Against {
        self.summary
            .as_ref()
            .map_or(Against::Sixdof, |s| s.against())
    }

    /// What the figure `file` of the case shows.
    pub(crate) fn caption(&self, file: &str) -> &'static str {
        case_figures(self.against())
            .iter()
            .find(|(n, _)| *n == file)
            .map_or("a figure of the case", |(_, w)| w)
    }
}

/// The case folders of `dir` that hold a comparison against a reference
/// history (`run --reference`) and are not among `listed`, by name: they
/// have no row in summary.csv, and the page lists them after its rows.
/// A folder of this run's (in `fresh`) is known without reading it.
pub(crate) fn reference_cases<'a>(
    dir: &Path,
    listed: &[&str],
    fresh: &'a [CaseSummary],
) -> Vec<Shown<'a>> {
    folders_in(dir)
        .into_iter()
        .filter(|name| !listed.contains(&name.as_str()))
        .map(|name| Shown::of(dir, &name, fresh))
        .filter(|s| s.summary.as_ref().is_ok_and(|s| s.reference.is_some()))
        .collect()
}
