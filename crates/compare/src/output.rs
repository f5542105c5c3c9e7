//! Writing output files so that a failure never leaves a partial file and
//! two processes writing into one directory never collide: each file or
//! directory is written under a temporary name unique to the process and
//! the call (`.NAME.PID.N.tmp`, beside its destination) and renamed into
//! place when complete.
//!
//! A case directory that is replaced keeps every file the tool did not
//! write this time (a user's notes, another command's outputs): those are
//! carried over into the new directory before it takes the old one's place.

use anyhow::{Context, Result};
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `path` by calling `write` on a buffered temporary file, then
/// renaming it to `path`. On error the temporary file is removed.
pub(crate) fn write_atomic(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let tmp = temporary_name(path);
    let result = (|| {
        let file =
            fs::File::create(&tmp).with_context(|| format!("{}: cannot create", tmp.display()))?;
        let mut out = BufWriter::new(file);
        write(&mut out)?;
        out.flush()
            .with_context(|| format!("{}: cannot write", tmp.display()))?;
        fs::rename(&tmp, path)
            .with_context(|| format!("{}: cannot rename to {}", tmp.display(), path.display()))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Writes `text` to `path` atomically.
pub(crate) fn write_text(path: &Path, text: &str) -> Result<()> {
    write_atomic(path, |w| Ok(w.write_all(text.as_bytes())?))
        .with_context(|| format!("{}: cannot write", path.display()))
}

/// Removes `file` if it is there.
pub(crate) fn remove_if_exists(file: &Path) -> Result<()> {
    match fs::remove_file(file) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("{}: cannot remove", file.display()))
        }
        _ => Ok(()),
    }
}

/// Writes the figure `make` draws to `file`. A figure that cannot be drawn
/// (values beyond what an axis can show, nothing defined to draw) is a note
/// on stderr, not a failure of the command, whose data files are complete;
/// an earlier figure of that name is removed, so that none is left stale.
pub(crate) fn write_figure(file: &Path, make: impl FnOnce() -> Result<String>) -> Result<()> {
    match make() {
        Ok(svg) => write_text(file, &svg),
        Err(e) => {
            eprintln!(
                "tricyclic-compare: note: {}: not drawn: {e:#}",
                file.display()
            );
            remove_if_exists(file).context("the stale figure")
        }
    }
}

/// `dir/.name.PID.N.tmp` for `dir/name`: unique to this process and call.
fn temporary_name(path: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.{n}.tmp", std::process::id()))
}

/// Removes `.name.PID.N.tmp` entries beside `path` left by processes that
/// no longer run (a crash or kill mid-write). Where process ids cannot be
/// checked (no /proc), nothing is removed.
fn remove_stale_temporaries(path: &Path) {
    let (Some(parent), Some(name)) = (path.parent(), path.file_name()) else {
        return;
    };
    let parent = if parent.as_os_str().is_empty() {
        Path::new(".")
    } else {
        parent
    };
    if !Path::new("/proc/self").exists() {
        return;
    }
    let prefix = format!(".{}.", name.to_string_lossy());
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name().to_string_lossy().into_owned();
        let Some(rest) = file
            .strip_prefix(&prefix)
            .and_then(|r| r.strip_suffix(".tmp"))
        else {
            continue;
        };
        let Some(pid) = rest.split('.').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists() {
            let p = entry.path();
            let _ = if p.is_dir() {
                fs::remove_dir_all(&p)
            } else {
                fs::remove_file(&p)
            };
        }
    }
}

/// Copies the entries of `from` that `to` lacks into `to` (recursively),
/// skipping this module's temporary names. An entry that another process
/// removes meanwhile (it is replacing `from` too) is skipped.
fn carry_over(from: &Path, to: &Path) -> Result<()> {
    let gone = |e: &std::io::Error| e.kind() == std::io::ErrorKind::NotFound;
    let entries = match fs::read_dir(from) {
        Ok(entries) => entries,
        Err(e) if gone(&e) => return Ok(()),
        Err(e) => return Err(e).with_context(|| format!("{}: cannot read", from.display())),
    };
    for entry in entries {
        let Ok(entry) = entry else { continue };
        let name = entry.file_name();
        let target = to.join(&name);
        if target.exists() || name.to_string_lossy().ends_with(".tmp") {
            continue;
        }
        let source = entry.path();
        let Ok(kind) = entry.file_type() else {
            continue;
        };
        if kind.is_dir() {
            fs::create_dir(&target)?;
            carry_over(&source, &target)?;
        } else {
            match fs::copy(&source, &target) {
                Ok(_) => {}
                Err(e) if gone(&e) => {}
                Err(e) => {
                    return Err(e).with_context(|| {
                        format!("{}: cannot keep (copy to the new folder)", source.display())
                    });
                }
            }
        }
    }
    Ok(())
}

/// Builds the directory `dir` by calling `fill` on an empty temporary
/// directory beside it, carries over the files of an earlier `dir` that
/// `fill` did not write, then puts it in the earlier one's place. On error
/// the temporary directory is removed and any earlier `dir` is left as it
/// was.
pub(crate) fn write_dir_atomic(dir: &Path, fill: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent)
            .with_context(|| format!("{}: cannot create", parent.display()))?;
    }
    remove_stale_temporaries(dir);
    let tmp = temporary_name(dir);
    let result = (|| {
        fs::create_dir(&tmp).with_context(|| format!("{}: cannot create", tmp.display()))?;
        fill(&tmp)?;
        if dir.is_dir() {
            carry_over(dir, &tmp)?;
        }
        replace_dir(&tmp, dir)
    })();
    if result.is_err() {
        let _ = fs::remove_dir_all(&tmp);
    }
    result
}

/// Renames the complete directory `tmp` to `dir`, moving an existing `dir`
/// aside first. Another process may put its own `dir` in place between the
/// two renames; then the rename is retried, so one complete directory wins.
fn replace_dir(tmp: &Path, dir: &Path) -> Result<()> {
    let mut last = None;
    for _ in 0..16 {
        let old = temporary_name(dir);
        let moved_aside = fs::rename(dir, &old).is_ok();
        let renamed = fs::rename(tmp, dir);
        if moved_aside {
            let _ = fs::remove_dir_all(&old);
        }
        match renamed {
            Ok(()) => return Ok(()),
            Err(e) => last = Some(e),
        }
    }
    let e = last.unwrap_or_else(|| std::io::Error::other("no attempt"));
    Err(e).with_context(|| format!("{}: cannot rename to {}", tmp.display(), dir.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect()
    }

    fn scratch(name: &str) -> PathBuf {
        let root =
            std::env::temp_dir().join(format!("compare-output-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        fs::create_dir_all(&root).unwrap();
        root
    }

    #[test]
    fn failed_writes_leave_nothing_behind() {
        let root = scratch("failed");
        let file = root.join("a.csv");
        let e = write_atomic(&file, |w| {
            w.write_all(b"partial")?;
            anyhow::bail!("boom")
        });
        assert!(e.is_err());
        let dir = root.join("case");
        let e = write_dir_atomic(&dir, |tmp| {
            fs::write(tmp.join("x"), "partial")?;
            anyhow::bail!("boom")
        });
        assert!(e.is_err());
        assert_eq!(
            fs::read_dir(&root).unwrap().count(),
            0,
            "nothing is left in {}",
            root.display()
        );
        write_dir_atomic(&dir, |tmp| Ok(fs::write(tmp.join("x"), "done")?)).unwrap();
        write_atomic(&file, |w| Ok(w.write_all(b"done")?)).unwrap();
        assert_eq!(fs::read_to_string(dir.join("x")).unwrap(), "done");
        assert_eq!(fs::read_to_string(&file).unwrap(), "done");
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_rewrite_keeps_the_files_it_did_not_write() {
        let root = scratch("keep");
        let dir = root.join("case");
        write_dir_atomic(&dir, |tmp| Ok(fs::write(tmp.join("x"), "one")?)).unwrap();
        fs::write(dir.join("notes.txt"), "mine").unwrap();
        fs::create_dir(dir.join("sub")).unwrap();
        fs::write(dir.join("sub/more.txt"), "also mine").unwrap();
        write_dir_atomic(&dir, |tmp| Ok(fs::write(tmp.join("x"), "two")?)).unwrap();
        assert_eq!(fs::read_to_string(dir.join("x")).unwrap(), "two");
        assert_eq!(fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
        assert_eq!(
            fs::read_to_string(dir.join("sub/more.txt")).unwrap(),
            "also mine"
        );
        assert_eq!(names(&root), ["case"], "no temporary is left");
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn concurrent_rewrites_leave_one_complete_directory() {
        let root = scratch("concurrent");
        let dir = root.join("case");
        std::thread::scope(|s| {
            for t in 0..4 {
                let dir = &dir;
                s.spawn(move || {
                    for k in 0..20 {
                        write_dir_atomic(dir, |tmp| {
                            fs::write(tmp.join("a"), format!("{t} {k}"))?;
                            fs::write(tmp.join("b"), format!("{t} {k}"))?;
                            Ok(())
                        })
                        .unwrap();
                    }
                });
            }
        });
        let a = fs::read_to_string(dir.join("a")).unwrap();
        assert_eq!(a, fs::read_to_string(dir.join("b")).unwrap());
        assert_eq!(names(&root), ["case"], "no temporary is left");
        fs::remove_dir_all(&root).unwrap();
    }
}
