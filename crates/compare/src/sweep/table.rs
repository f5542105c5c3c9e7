//! A sweep's `points.csv` read back as text columns, for its figures and
//! its page.

use anyhow::{Context, Result};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// `points.csv` as columns of text.
pub(super) struct Table {
    pub(super) header: Vec<String>,
    pub(super) rows: Vec<Vec<String>>,
}

/// The last table parsed and the bytes it was parsed from: a sweep's
/// figures and then its page read the same `points.csv`, which is parsed
/// once. A file whose bytes differ in any way is parsed again, so the
/// table is never stale.
static LAST_PARSED: Mutex<Option<(Vec<u8>, Arc<Table>)>> = Mutex::new(None);

impl Table {
    pub(super) fn read(file: &Path) -> Result<Arc<Table>> {
        let bytes =
            std::fs::read(file).with_context(|| format!("{}: cannot read", file.display()))?;
        // A poisoned lock only held a finished table or none.
        let mut last = LAST_PARSED.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((parsed, table)) = last.as_ref()
            && *parsed == bytes
        {
            return Ok(Arc::clone(table));
        }
        let mut r = csv::Reader::from_reader(bytes.as_slice());
        let header = r.headers()?.iter().map(str::to_owned).collect();
        let rows = r
            .records()
            .map(|rec| rec.map(|r| r.iter().map(str::to_owned).collect()))
            .collect::<Result<_, _>>()?;
        let table = Arc::new(Self { header, rows });
        *last = Some((bytes, Arc::clone(&table)));
        Ok(table)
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
