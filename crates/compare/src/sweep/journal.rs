//! The files of a sweep directory: `sweep.json`, the journal
//! `points.journal.csv`, `points.csv`, and [`merge`] of shard directories.
//! Every error names the file.

use super::Shard;
use super::rows::locate;
pub(crate) use super::rows::{RowAt, write_rows};
use crate::files::SweepOutput;
use crate::output::{create_folder, write_atomic};
use crate::terminal::Unwritten;
use anyhow::{Context, Result, bail};
use serde::{Deserialize, Serialize};
use std::fs;
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// `DIR/sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct SweepInfo {
    /// Sweep name.
    pub(crate) name: String,
    /// The sweep's fingerprint ([`super::fingerprint`]), 16 hex digits.
    pub(crate) fingerprint: String,
    /// Points in the whole sweep.
    pub(crate) points: usize,
    /// How many of the directory's points failed, once its `points.csv` is
    /// written (null while the sweep runs).
    #[serde(default)]
    pub(crate) failed_points: Option<usize>,
    /// The shard this directory holds (`0/1` for a whole sweep).
    pub(crate) shard: String,
    /// The axis paths, in column order (columns 1 to the number of axes).
    pub(crate) axes: Vec<String>,
    /// The CSV header.
    pub(crate) columns: Vec<String>,
    /// The sweep file's description.
    #[serde(default)]
    pub(crate) description: String,
    /// Each axis's name and unit in words, in axis order.
    #[serde(default)]
    pub(crate) axis_words: Vec<String>,
    /// The method its figures and page judge.
    #[serde(default = "exact")]
    pub(crate) method: tricyclic::Method,
    /// The agreement (rel_max, percent of the peak angle) at which its
    /// page says the theory holds: the base case's.
    #[serde(default = "report_agreement")]
    pub(crate) agreement_percent: f64,
}

fn exact() -> tricyclic::Method {
    tricyclic::Method::Exact
}

fn report_agreement() -> f64 {
    case::REPORT_AGREEMENT_PERCENT
}

/// Reads `dir/sweep.json`.
pub(super) fn read_info(dir: &Path) -> Result<SweepInfo> {
    let file = dir.join(SweepOutput::Info.name());
    let text = case::input::read_text(&file, case::input::CASE_MAX_BYTES, "a sweep.json")
        .with_context(|| format!("{}: cannot read", file.display()))?;
    serde_json::from_str(&text)
        .with_context(|| format!("{}: not the sweep.json of a sweep", file.display()))
}

/// Writes `dir/sweep.json`.
pub(crate) fn write_info(dir: &Path, info: &SweepInfo) -> Result<()> {
    let mut json = serde_json::to_string_pretty(info)?;
    json.push('\n');
    write_atomic(&dir.join(SweepOutput::Info.name()), |w| {
        Ok(w.write_all(json.as_bytes())?)
    })
}

/// The journal's first line: two fields, where a row has dozens.
fn journal_header(fingerprint: &str) -> String {
    format!("fingerprint,{fingerprint}\n")
}

/// What a journal that could not be written says: the points it holds are
/// kept, for `--resume`.
pub(crate) const JOURNAL_KEPT: &str =
    "cannot write (the points it holds are kept: --resume finishes the sweep)";

/// Opens the journal for appending; `fresh` empties it and writes its first
/// line.
pub(crate) fn open_journal(file: &Path, fresh: bool, fingerprint: &str) -> Result<fs::File> {
    let mut journal = fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(file)
        .map_err(|e| Unwritten::new(file.display().to_string(), "cannot open", e))?;
    if fresh {
        journal
            .set_len(0)
            .and_then(|()| journal.write_all(journal_header(fingerprint).as_bytes()))
            .and_then(|()| journal.flush())
            .map_err(|e| Unwritten::file(file, e))?;
    }
    Ok(journal)
}

/// The journal's complete rows ([`RowAt`], source 0), refusing a journal
/// of another fingerprint. A last line without its newline (a kill
/// mid-write) is cut off the file, and any row of the wrong width ignored,
/// so that appending can go on. The file is read in a stream, never held.
pub(crate) fn read_journal(file: &Path, width: usize, fingerprint: &str) -> Result<Vec<RowAt>> {
    let cannot = || format!("{}: cannot read", file.display());
    let mut f = match fs::File::open(file) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(e).with_context(cannot),
    };
    let header = journal_header(fingerprint);
    let mut head = Vec::with_capacity(header.len());
    (&mut f)
        .take(header.len() as u64)
        .read_to_end(&mut head)
        .with_context(cannot)?;
    let end = end_of_last_line(&mut f).with_context(cannot)?;
    let ours = if end == 0 {
        header.as_bytes().starts_with(&head)
    } else {
        head == header.as_bytes()
    };
    if !ours {
        let first = String::from_utf8_lossy(&head);
        bail!(
            "{}: not the journal of this sweep (fingerprint {fingerprint}): it begins `{}`; \
             remove it, or the directory, to start afresh",
            file.display(),
            first.lines().next().unwrap_or("")
        );
    }
    let len = f.metadata().with_context(cannot)?.len();
    if end < len {
        fs::OpenOptions::new()
            .write(true)
            .open(file)
            .and_then(|f| f.set_len(end))
            .with_context(|| format!("{}: cannot cut off a partial last line", file.display()))?;
    }
    if end == 0 {
        return Ok(Vec::new());
    }
    locate(file, header.len() as u64, width, 0)
}

/// The byte just past the file's last newline (0 when it has none), read
/// backwards from the end in blocks.
fn end_of_last_line(f: &mut fs::File) -> std::io::Result<u64> {
    let mut pos = f.seek(SeekFrom::End(0))?;
    let mut block = vec![0u8; 64 * 1024];
    while pos > 0 {
        let n = (pos as usize).min(block.len());
        pos -= n as u64;
        f.seek(SeekFrom::Start(pos))?;
        f.read_exact(&mut block[..n])?;
        if let Some(i) = block[..n].iter().rposition(|&b| b == b'\n') {
            return Ok(pos + i as u64 + 1);
        }
    }
    Ok(0)
}

/// The rows of a complete `points.csv` ([`RowAt`] of `source`); its header
/// is passed over (`index` is not a number).
pub(crate) fn read_rows(file: &Path, width: usize, source: usize) -> Result<Vec<RowAt>> {
    locate(file, 0, width, source)
}

/// The rows of one shard directory's `points.csv`, checked against its
/// `sweep.json`, located into `rows`.
fn merge_shard(
    dirs: &[PathBuf],
    which: usize,
    info: &SweepInfo,
    rows: &mut Vec<RowAt>,
) -> Result<()> {
    let dir = &dirs[which];
    let shard: Shard = info
        .shard
        .parse()
        .map_err(|e| anyhow::anyhow!("{}: {e}", dir.join(SweepOutput::Info.name()).display()))?;
    let file = dir.join(SweepOutput::Points.name());
    let mut reader = csv::Reader::from_path(&file)
        .with_context(|| format!("{}: cannot read", file.display()))?;
    let header = reader
        .headers()
        .with_context(|| format!("{}: cannot read the header", file.display()))?;
    if !header.iter().eq(info.columns.iter()) {
        bail!(
            "{}: the header is not the columns of {}",
            file.display(),
            dir.join(SweepOutput::Info.name()).display()
        );
    }
    let mut record = csv::StringRecord::new();
    let mut i = 0;
    loop {
        let start = reader.position().byte();
        let more = reader
            .read_record(&mut record)
            .with_context(|| format!("{}: row {}", file.display(), i + 1))?;
        if !more {
            break;
        }
        i += 1;
        if record.len() != info.columns.len() {
            bail!(
                "{}: row {} has {} fields, not {}",
                file.display(),
                i,
                record.len(),
                info.columns.len()
            );
        }
        let k: usize = record[0]
            .parse()
            .with_context(|| format!("{}: bad index `{}`", file.display(), &record[0]))?;
        if k >= info.points || !shard.holds(k) {
            bail!(
                "{}: point {k} is not one of shard {shard} of {} points",
                file.display(),
                info.points
            );
        }
        let len = (reader.position().byte() - start) as usize;
        let failed = &record[record.len() - 2] == "failed";
        rows.push(RowAt::new(k, which, start, len, failed));
    }
    Ok(())
}

/// `path` as the operating system resolves it (symlinks and `..`
/// followed), for the part of it that exists; the rest, which does not yet,
/// appended with its `.` and `..` taken lexically.
fn resolved(path: &Path) -> Option<PathBuf> {
    use std::path::Component;
    let absolute = std::path::absolute(path).ok()?;
    let mut existing = absolute.as_path();
    let mut rest = Vec::new();
    loop {
        if let Ok(real) = existing.canonicalize() {
            let mut out = real;
            for part in rest.iter().rev() {
                match part {
                    Component::ParentDir => {
                        out.pop();
                    }
                    Component::Normal(name) => out.push(name),
                    _ => {}
                }
            }
            return Some(out);
        }
        rest.push(existing.components().next_back()?);
        existing = existing.parent()?;
    }
}

/// Refuses an output folder of `merge` that is one of its shards or inside
/// one: the merged `points.csv` and `sweep.json` would replace the shard's
/// own (or sit in its folder), leaving a shard that can neither be merged
/// again nor resumed.
fn check_merge_out(dirs: &[PathBuf], out: &Path) -> Result<()> {
    let Some(target) = resolved(out) else {
        return Ok(());
    };
    for dir in dirs {
        let Some(shard) = resolved(dir) else { continue };
        let place = if target == shard {
            "is the shard"
        } else if target.starts_with(&shard) {
            "is inside the shard"
        } else {
            continue;
        };
        bail!(
            "--out {}: the output folder {place} {}; merge into a folder of its own, \
             beside the shards",
            out.display(),
            dir.display()
        );
    }
    Ok(())
}

/// Combines shard directories into `out/points.csv` (and `sweep.json`), the
/// file the unsharded run writes: every point exactly once, in order. The
/// shards must be of one sweep: one name, fingerprint, point count, axes and
/// columns; `out` is none of them, nor inside one. Returns what the
/// unsharded run's outcome would say: the points, how many failed and the
/// first failure.
pub(crate) fn merge(dirs: &[PathBuf], out: &Path) -> Result<super::Outcome> {
    check_merge_out(dirs, out)?;
    let mut first: Option<(SweepInfo, &Path)> = None;
    let mut rows = Vec::new();
    for (which, dir) in dirs.iter().enumerate() {
        let info = read_info(dir)?;
        if let Some((f, f_dir)) = &first {
            let key = |i: &SweepInfo| {
                (
                    i.name.clone(),
                    i.fingerprint.clone(),
                    i.points,
                    i.axes.clone(),
                    i.columns.clone(),
                )
            };
            if key(f) != key(&info) {
                bail!(
                    "{}: a shard of another sweep: `{}` (fingerprint {}, {} points), \
                     where {} holds `{}` (fingerprint {}, {} points)",
                    dir.join(SweepOutput::Info.name()).display(),
                    info.name,
                    info.fingerprint,
                    info.points,
                    f_dir.join(SweepOutput::Info.name()).display(),
                    f.name,
                    f.fingerprint,
                    f.points
                );
            }
        }
        merge_shard(dirs, which, &info, &mut rows)?;
        if first.is_none() {
            first = Some((info, dir));
        }
    }
    let Some((mut info, _)) = first else {
        bail!("merge needs at least one directory");
    };
    rows.sort_by_key(|r| (r.k, r.source));
    if let Some(w) = rows.windows(2).find(|w| w[0].k == w[1].k) {
        bail!(
            "{}: point {} is also in {}",
            dirs[w[1].source].join(SweepOutput::Points.name()).display(),
            w[0].k,
            dirs[w[0].source].join(SweepOutput::Points.name()).display()
        );
    }
    if rows.len() != info.points {
        bail!(
            "the shards hold {} of the sweep's {} points",
            rows.len(),
            info.points
        );
    }
    create_folder(out)?;
    let _lock = crate::lock::lock_folder(out, crate::lock::Busy::Refuse, "merge")?;
    let files: Vec<PathBuf> = dirs
        .iter()
        .map(|d| d.join(SweepOutput::Points.name()))
        .collect();
    let sources: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let points_csv = out.join(SweepOutput::Points.name());
    let failed = write_rows(&points_csv, &info.columns, &sources, &rows)?;
    info.shard = Shard::default().to_string();
    info.failed_points = Some(failed);
    write_info(out, &info)?;
    super::Outcome::of(points_csv, info.points, failed)
}
