//! The sweep's `index.html` ([`crate::page::sweep`]), from the folder's
//! sweep.json and points.csv and the figures [`super::plots`] drew.

use super::SweepFile;
use super::table::{Table, levels};
use crate::files::SweepOutput;
use crate::page::sweep::{AxisShown, FailedPoint, MAX_FAILED_SHOWN, SweepPage, render};
use crate::report::columns::method_stem;
use anyhow::Result;
use std::path::Path;

/// The values a column took, in words.
fn values_of(table: &Table, col: usize) -> String {
    let numeric = table.rows.iter().all(|r| table.num(r, col).is_some());
    if numeric {
        let v = levels(table, col);
        match v.as_slice() {
            [] => "none".to_owned(),
            [x] => format!("{x}"),
            [x, .., y] => format!("{x} to {y}, {} values", v.len()),
        }
    } else {
        let mut v: Vec<&str> = table.rows.iter().map(|r| r[col].as_str()).collect();
        v.sort_unstable();
        v.dedup();
        let shown: Vec<&str> = v.iter().take(12).copied().collect();
        let more = v.len().saturating_sub(shown.len());
        if more > 0 {
            format!("{} and {more} more", shown.join(", "))
        } else {
            shown.join(", ")
        }
    }
}

/// Writes `dir/index.html` for the sweep of `file`, whose points.csv and
/// figures are in `dir`.
pub(crate) fn write(dir: &Path, file: &SweepFile) -> Result<()> {
    let info = super::journal::read_info(dir)?;
    let table = Table::read(&dir.join(SweepOutput::Points.name()))?;
    let axis_cols: Vec<(String, Option<usize>)> = info
        .axes
        .iter()
        .map(|a| (a.clone(), table.col(a)))
        .collect();
    let status = table.col("status");
    let message = table.col("message");
    let rel = table.col(&format!("{}_rel_max", method_stem(file.method)));
    let failed_rows: Vec<&Vec<String>> = table
        .rows
        .iter()
        .filter(|r| status.is_some_and(|c| r[c] == "failed"))
        .collect();
    let failed = failed_rows
        .iter()
        .take(MAX_FAILED_SHOWN)
        .map(|r| FailedPoint {
            index: r[0].clone(),
            values: axis_cols
                .iter()
                .map(|(_, c)| c.map_or_else(String::new, |c| r[c].clone()))
                .collect(),
            message: message.map_or_else(String::new, |c| r[c].clone()),
        })
        .collect();
    let files = crate::page::files_in(dir);
    let page = SweepPage {
        name: info.name.clone(),
        description: file.description.clone(),
        method: file.method.to_string(),
        axes: axis_cols
            .iter()
            .map(|(path, c)| AxisShown {
                path: path.clone(),
                values: c.map_or_else(|| "n/a".to_owned(), |c| values_of(&table, c)),
            })
            .collect(),
        points: table.rows.len(),
        rel_max: rel.map_or_else(Vec::new, |c| {
            table.rows.iter().filter_map(|r| table.num(r, c)).collect()
        }),
        failed,
        failed_total: failed_rows.len(),
        figures: SweepOutput::FIGURES
            .into_iter()
            .filter(|f| files.iter().any(|x| x == f.name()))
            .map(|f| {
                (
                    f.name().to_owned(),
                    f.caption().unwrap_or_default().to_owned(),
                )
            })
            .collect(),
        files: SweepOutput::DATA
            .into_iter()
            .filter(|f| files.iter().any(|x| x == f.name()))
            .map(|f| f.name().to_owned())
            .collect(),
    };
    crate::output::write_text(&dir.join(SweepOutput::Page.name()), &render(&page))
}
