//! Rows of a sweep's CSV files located by their byte range rather than held
//! in memory: a sweep of millions of points keeps a few words per point
//! (its index, which file, where) while it sorts them into `points.csv`,
//! and copies each row from its file as it writes.

use crate::output::write_atomic;
use anyhow::{Context, Result, bail};
use std::fs;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

/// Where one complete row lies: point `k`, in source file `source`, bytes
/// `start .. start + len` (the row's newline included).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct RowAt {
    /// The point's index (the row's first field).
    pub(crate) k: usize,
    /// Which of the caller's files.
    pub(crate) source: usize,
    start: u64,
    len: usize,
    /// Whether the row's `status` (its second-to-last field) is `failed`.
    pub(crate) failed: bool,
}

impl RowAt {
    /// Point `k`'s row in source `source`, at `start`, `len` bytes long.
    pub(crate) fn new(k: usize, source: usize, start: u64, len: usize, failed: bool) -> Self {
        Self {
            k,
            source,
            start,
            len,
            failed,
        }
    }
}

/// The complete rows of `width` fields in `file` from byte `from` on; a row
/// of another width, or whose first field is not an index (a header), is
/// passed over.
pub(crate) fn locate(file: &Path, from: u64, width: usize, source: usize) -> Result<Vec<RowAt>> {
    let mut f = fs::File::open(file).with_context(|| format!("{}: cannot read", file.display()))?;
    f.seek(SeekFrom::Start(from))
        .with_context(|| format!("{}: cannot read", file.display()))?;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(BufReader::new(f));
    let mut rows = Vec::new();
    let mut record = csv::StringRecord::new();
    loop {
        let start = reader.position().byte();
        match reader.read_record(&mut record) {
            Ok(true) => {}
            Ok(false) => break,
            // A row that is not UTF-8 or not CSV is no row of ours.
            Err(_) => continue,
        }
        let end = reader.position().byte();
        if record.len() != width {
            continue;
        }
        if let Ok(k) = record[0].parse::<usize>() {
            rows.push(RowAt {
                k,
                source,
                start: from + start,
                len: (end - start) as usize,
                failed: record.len() >= 2 && &record[record.len() - 2] == "failed",
            });
        }
    }
    Ok(rows)
}

/// Writes `out` (atomically): the header `columns`, then the rows in the
/// order given, each copied byte for byte from its source file (every row
/// was written by the sweep's own CSV writer). Returns how many of them are
/// failed points.
pub(crate) fn write_rows(
    out: &Path,
    columns: &[String],
    sources: &[&Path],
    rows: &[RowAt],
) -> Result<usize> {
    // Opened when first read from: a source no row comes from need not exist.
    let mut files: Vec<Option<fs::File>> = sources.iter().map(|_| None).collect();
    let mut failed = 0;
    let header = csv_line(columns);
    write_atomic(out, |w| {
        w.write_all(header.as_bytes())?;
        let mut buf = Vec::new();
        for r in rows {
            let path = sources[r.source];
            let f = match &mut files[r.source] {
                Some(f) => f,
                slot => slot.insert(
                    fs::File::open(path)
                        .with_context(|| format!("{}: cannot read", path.display()))?,
                ),
            };
            buf.resize(r.len, 0);
            f.seek(SeekFrom::Start(r.start))
                .and_then(|_| f.read_exact(&mut buf))
                .with_context(|| format!("{}: cannot read a row", sources[r.source].display()))?;
            if !buf.ends_with(b"\n") {
                bail!(
                    "{}: the row of point {} changed while the sweep ran",
                    sources[r.source].display(),
                    r.k
                );
            }
            if r.failed {
                failed += 1;
            }
            w.write_all(&buf)?;
        }
        Ok(())
    })?;
    Ok(failed)
}

/// The `message` of the first row of the `points.csv` `file` whose
/// `status` is `failed`, if any, read in a stream.
pub(crate) fn first_failure(file: &Path) -> Result<Option<String>> {
    let mut reader =
        csv::Reader::from_path(file).with_context(|| format!("{}: cannot read", file.display()))?;
    let mut record = csv::StringRecord::new();
    while reader
        .read_record(&mut record)
        .with_context(|| format!("{}: cannot read", file.display()))?
    {
        let n = record.len();
        if n >= 2 && &record[n - 2] == "failed" {
            return Ok(Some(record[n - 1].to_owned()));
        }
    }
    Ok(None)
}

/// One CSV line (with its newline) of `fields`.
pub(crate) fn csv_line(fields: &[String]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to memory cannot fail.
    w.write_record(fields)
        .expect("writing a CSV record to memory");
    String::from_utf8(w.into_inner().expect("flushing to memory"))
        .expect("CSV of UTF-8 fields is UTF-8")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_found_by_byte_range_and_copied_in_order() {
        let dir = std::env::temp_dir().join(format!("compare-rows-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        let a = dir.join("a.csv");
        fs::write(
            &a,
            "index,x,status,message\n2,\"b,c\",ok,\n0,a,failed,why\nshort\n",
        )
        .unwrap();
        let rows = locate(&a, 0, 4, 0).unwrap();
        assert_eq!(rows.iter().map(|r| r.k).collect::<Vec<_>>(), [2, 0]);
        let mut sorted = rows.clone();
        sorted.sort_by_key(|r| r.k);
        let out = dir.join("out.csv");
        let columns = ["index", "x", "status", "message"].map(String::from);
        assert_eq!(write_rows(&out, &columns, &[&a], &sorted).unwrap(), 1);
        assert_eq!(
            fs::read_to_string(&out).unwrap(),
            "index,x,status,message\n0,a,failed,why\n2,\"b,c\",ok,\n"
        );
        fs::remove_dir_all(&dir).unwrap();
    }
}
