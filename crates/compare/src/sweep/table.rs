//! A sweep's `points.csv` read back as text columns, for its figures.

use anyhow::{Context, Result};
use std::path::Path;

/// `points.csv` as columns of text.
pub(super) struct Table {
    pub(super) header: Vec<String>,
    pub(super) rows: Vec<Vec<String>>,
}

impl Table {
    pub(super) fn read(file: &Path) -> Result<Self> {
        let mut r = csv::Reader::from_path(file)
            .with_context(|| format!("{}: cannot read", file.display()))?;
        let header = r.headers()?.iter().map(str::to_owned).collect();
        let rows = r
            .records()
            .map(|rec| rec.map(|r| r.iter().map(str::to_owned).collect()))
            .collect::<Result<_, _>>()?;
        Ok(Self { header, rows })
    }

    pub(super) fn col(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    pub(super) fn num(&self, row: &[String], col: usize) -> Option<f64> {
        row[col].parse::<f64>().ok().filter(|x| x.is_finite())
    }

    /// Whether the point of `row` failed (its `status` is `failed`).
    pub(super) fn failed(&self, row: &[String]) -> bool {
        self.col("status").is_some_and(|c| row[c] == "failed")
    }
}

/// The distinct values of a numeric column, ascending.
pub(super) fn levels(table: &Table, col: usize) -> Vec<f64> {
    let mut v: Vec<f64> = table
        .rows
        .iter()
        .filter_map(|r| table.num(r, col))
        .collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}
