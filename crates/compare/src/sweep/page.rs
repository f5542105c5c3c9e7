//! What a sweep's page shows ([`crate::page::sweep`]), read back from the
//! folder's sweep.json and points.csv and the figures [`super::plots`]
//! drew, so that any command writing the folder's index can show it.

use super::table::{Table, levels};
use crate::files::SweepOutput;
use crate::page::sweep::{AxisShown, PointShown, SweepPage};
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

/// What the page of the sweep in `dir` shows, from the folder's
/// sweep.json, points.csv and the figures beside them.
pub(crate) fn read(dir: &Path) -> Result<SweepPage> {
    let info = super::journal::read_info(dir)?;
    let table = Table::read(&dir.join(SweepOutput::Points.name()))?;
    let axis_cols: Vec<(String, Option<usize>)> = info
        .axes
        .iter()
        .map(|a| (a.clone(), table.col(a)))
        .collect();
    let status = table.col("status");
    let message = table.col("message");
    let rel = table.col(&format!("{}_rel_max", method_stem(info.method)));
    let extended = table.col("extended_rel_max");
    let num = |r: &[String], c: Option<usize>| c.and_then(|c| table.num(r, c));
    let points = table
        .rows
        .iter()
        .map(|r| PointShown {
            index: r[0].clone(),
            values: axis_cols
                .iter()
                .map(|(_, c)| c.map_or_else(String::new, |c| r[c].clone()))
                .collect(),
            rel_max: num(r, rel),
            extended_rel_max: num(r, extended),
            failed: status
                .is_some_and(|c| r[c] == "failed")
                .then(|| message.map_or_else(String::new, |c| r[c].clone())),
        })
        .collect();
    let files = crate::page::files_in(dir);
    Ok(SweepPage {
        name: info.name.clone(),
        description: info.description.clone(),
        method: info.method.to_string(),
        agreement_percent: info.agreement_percent,
        axes: axis_cols
            .iter()
            .enumerate()
            .map(|(k, (path, c))| AxisShown {
                path: path.clone(),
                // Older sweep.json files have no words: the path.
                words: info.axis_words.get(k).unwrap_or(path).clone(),
                values: c.map_or_else(|| "n/a".to_owned(), |c| values_of(&table, c)),
            })
            .collect(),
        points,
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
    })
}
