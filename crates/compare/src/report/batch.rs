//! The batch report of a run over many cases: `summary.csv` (one row per
//! case with every error metric of every method, the extended theory and
//! its budget, the fit, the theory's validity indicators and the 6-DOF's
//! step statistics: the file a batch user opens first), `summary.md` and the
//! README's results table.
//!
//! Columns of `summary.csv`: `case`, `method`, `shape`, `trend`, then the
//! groups of `SUMMARY_GROUPS` (`super::columns`: the validity
//! indicators, the step statistics, `M_<metric>` for each method M, the
//! extended theory and budget, the fit), empty where a value is undefined.

use super::cells::percent;
use super::columns::Group;
use super::metrics::MethodError;
use super::summary::CaseSummary;
use crate::files::CaseFile;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;
use tricyclic::Method;

/// The columns of `summary.csv` after `case`, `method`, `shape`, `trend`.
pub(crate) const SUMMARY_GROUPS: [Group; 6] = [
    Group::Indicators,
    Group::Steps,
    Group::Methods,
    Group::Extended,
    Group::Amplitude,
    Group::Fit,
];

/// The header of `summary.csv`.
pub(crate) fn header() -> Vec<String> {
    let mut h: Vec<String> = ["case", "method", "shape", "trend"]
        .map(String::from)
        .to_vec();
    for g in SUMMARY_GROUPS {
        h.extend(g.names());
    }
    h
}

/// One row of `summary.csv`.
pub fn row(s: &CaseSummary) -> Vec<String> {
    let mut r = vec![
        s.case.clone(),
        s.method.to_string(),
        s.theory.classification.shape.to_string(),
        s.theory.classification.trend.to_string(),
    ];
    for g in SUMMARY_GROUPS {
        g.fields(s, &mut r);
    }
    r
}

/// Writes `summary.csv` with `rows` under its header.
pub(crate) fn write_rows(
    rows: impl Iterator<Item = Vec<String>>,
    out: impl Write,
) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(header())?;
    for r in rows {
        w.write_record(r)?;
    }
    w.flush()
}

/// The rows of `summary.csv` after a `run` into `dir`: the existing file's
/// rows, with those of the cases just compared replaced in place and new
/// cases appended in the order given. A row is kept only while its case
/// folder `dir/<case>/summary.json` exists (a deleted folder's row would be
/// stale), and an existing file of another header (an older format) is
/// replaced. A case that failed in this run keeps its earlier row, which
/// still describes its untouched folder.
pub(crate) fn merged_rows(
    existing: Option<&str>,
    dir: &Path,
    summaries: &[CaseSummary],
) -> Vec<Vec<String>> {
    let mut fresh: BTreeMap<&str, Vec<String>> = summaries
        .iter()
        .map(|s| (s.case.as_str(), row(s)))
        .collect();
    let mut out = Vec::new();
    if let Some(text) = existing {
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let same_header = reader
            .headers()
            .is_ok_and(|h| h.iter().eq(header().iter().map(String::as_str)));
        if same_header {
            for record in reader.records().flatten() {
                let case = record.get(0).unwrap_or_default().to_owned();
                if let Some(r) = fresh.remove(case.as_str()) {
                    out.push(r);
                } else if !case.is_empty()
                    && dir.join(&case).join(CaseFile::Summary.name()).is_file()
                {
                    out.push(record.iter().map(str::to_owned).collect());
                }
            }
        }
    }
    for s in summaries {
        if let Some(r) = fresh.remove(s.case.as_str()) {
            out.push(r);
        }
    }
    out
}

/// A row of the Markdown table: a compared case with its `[check]` limit,
/// or a case file that could not be compared this time, with why.
pub(crate) enum TableRow<'a> {
    /// A compared case.
    Compared(&'a CaseSummary, Option<f64>),
    /// A case file that failed, and the first line of why.
    Failed(&'a Path, &'a str),
}

/// The number of columns of the Markdown table.
const TABLE_COLUMNS: usize = 13;

/// Text for a Markdown table cell: a `|` would end the cell.
fn md_cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// The Markdown table of `results/summary.md` (and of README.md): one row
/// per case file, in the order given, with the rel_max of every method in
/// percent, the error budget's steps after the report's theory (the exact
/// method with gravity, then the forces, then varying coefficients, then
/// the quasi-linear static moment: the extended theory), the extended
/// theory's error in the total angle alone (`rel_envelope_max`) and in
/// each mode's frequency (`omega1_rel_error`, `omega2_rel_error`), the exact
/// method's `[check]` limit, and the 6-DOF's steps; a case file that failed
/// keeps its row, saying so and why, with every other cell `n/a`.
pub(crate) fn markdown_table(rows: &[TableRow<'_>]) -> String {
    let mut s = String::from(
        "| case | motion | exact | vaughn-full | vaughn-simplified | epicyclic | +gravity | +forces | +varying | +nonlinear = extended | extended: amplitude, frequency 1, 2 | check (exact) | 6-DOF steps |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for row in rows {
        let (sum, limit) = match row {
            TableRow::Compared(sum, limit) => (sum, limit),
            TableRow::Failed(path, why) => {
                let rest = ["n/a"; TABLE_COLUMNS - 2].join(" | ");
                s.push_str(&format!(
                    "| {} | not compared: {} | {rest} |\n",
                    md_cell(&path.display().to_string()),
                    md_cell(why)
                ));
                continue;
            }
        };
        let cell = |m: Method| match sum.error_by_method.get(&m) {
            Some(MethodError::Metrics(e)) => percent(e.rel_max),
            _ => "n/a".to_owned(),
        };
        let limit = limit.map_or("-".to_owned(), |l| format!("{}%", 100.0 * l));
        // The budget after the report's theory: gravity, forces, varying,
        // nonlinear.
        let budget: Vec<String> = sum.error_budget[1..]
            .iter()
            .map(|b| percent(b.rel_max))
            .collect();
        let extended = budget.join(" | ");
        // The extended theory's error split: the total angle's alone, and
        // each mode's frequency against the 6-DOF's windowed fits.
        let split = sum.error_extended.amplitude_and_phase();
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            md_cell(&sum.case),
            md_cell(&sum.motion_words()),
            cell(Method::Exact),
            cell(Method::VaughnFull),
            cell(Method::VaughnSimplified),
            cell(Method::Epicyclic),
            extended,
            split,
            limit,
            sum.sixdof.map_or(0, |s| s.accepted_steps)
        ));
    }
    s
}

/// The markers between which README.md holds the generated table.
pub(crate) const README_START: &str =
    "<!-- results table: generated by `tricyclic-compare run-all --readme README.md` -->";
/// End marker.
pub(crate) const README_END: &str = "<!-- end of results table -->";

/// `readme` with the text between the markers replaced by `table`, or
/// `None` when the markers are missing.
pub fn replace_readme_table(readme: &str, table: &str) -> Option<String> {
    let start = readme.find(README_START)? + README_START.len();
    let end = start + readme[start..].find(README_END)?;
    Some(format!("{}\n{}{}", &readme[..start], table, &readme[end..]))
}
