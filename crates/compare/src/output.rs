//! Writing output files so that a failure never leaves a partial file and
//! two processes writing into one directory never collide: each file or
//! directory is written under a temporary name unique to the process and
//! the call (`.NAME.PID.N.tmp`, beside its destination) and renamed into
//! place when complete.
//!
//! A case directory that is replaced keeps every file the tool did not
//! write this time (a user's notes, another command's outputs): those are
//! carried over into the new directory before it takes the old one's place
//! (a symlink among them as a symlink, never followed). The files the
//! command owns are never carried over, so that one it could not write this
//! time (a figure that could not be drawn) is not left stale.
//!
//! The output tree is the tool's own: where a result folder or file goes,
//! a file of another kind or a symlink is refused with an error, never
//! renamed, removed or followed. Temporary names of processes that no longer
//! run (killed mid-write) are removed by the next write in that place.

use anyhow::{Context, Result, bail};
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
    if let Ok(meta) = fs::symlink_metadata(path)
        && !meta.is_file()
    {
        bail!(
            "{}: {} is there, where the tool writes a file; remove it, or write elsewhere",
            path.display(),
            what_is(&meta)
        );
    }
    remove_stale_temporaries(path);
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
    match drawn(file, make) {
        Some(svg) => write_text(file, &svg),
        None => remove_if_exists(file).context("the stale figure"),
    }
}

/// The figure `make` draws for `file`, or `None` after a note on stderr
/// saying why it could not be drawn: a figure never costs the data.
pub(crate) fn drawn(file: &Path, make: impl FnOnce() -> Result<String>) -> Option<String> {
    match make() {
        Ok(svg) => Some(svg),
        Err(e) => {
            eprintln!(
                "tricyclic-compare: note: {}: not drawn: {e:#}",
                file.display()
            );
            None
        }
    }
}

/// What is at a path that is not what the tool writes there, for a message.
fn what_is(meta: &fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_symlink() {
        "a symlink"
    } else if t.is_dir() {
        "a folder"
    } else if t.is_file() {
        "a file"
    } else {
        "something other than a file or folder"
    }
}

/// The most bytes of a destination's name kept in its temporary names, so
/// that `.NAME.PID.N.tmp` fits the 255 bytes of a file name whatever the
/// destination's name (the rest, at most 45 bytes, is the process id, the
/// counter and the dots).
const TEMPORARY_STEM_BYTES: usize = 200;

/// `.name.` for the destination `path`: the start of its temporary names,
/// `name` cut to [`TEMPORARY_STEM_BYTES`] at a character boundary.
fn temporary_prefix(path: &Path) -> String {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut end = name.len().min(TEMPORARY_STEM_BYTES);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    format!(".{}.", &name[..end])
}

/// `dir/.name.PID.N.tmp` for `dir/name`: unique to this process and call.
fn temporary_name(path: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    path.with_file_name(format!(
        "{}{}.{n}.tmp",
        temporary_prefix(path),
        std::process::id()
    ))
}

/// Removes `.name.PID.N.tmp` entries beside `path` left by processes that
/// no longer run (a crash or kill mid-write). Where process ids cannot be
/// checked (no /proc), nothing is removed.
fn remove_stale_temporaries(path: &Path) {
    let Some(parent) = path.parent() else {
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
    let prefix = temporary_prefix(path);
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
            let is_dir = entry.file_type().is_ok_and(|t| t.is_dir());
            let _ = if is_dir {
                fs::remove_dir_all(&p)
            } else {
                fs::remove_file(&p)
            };
        }
    }
}

/// Copies the entries of `from` that `to` lacks into `to` (recursively),
/// skipping this module's temporary names and, at the top, the names in
/// `owned`. A symlink is copied as a symlink. An entry that another process
/// removes meanwhile (it is replacing `from` too) is skipped.
fn carry_over(from: &Path, to: &Path, owned: &[&str]) -> Result<()> {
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
        let text = name.to_string_lossy();
        if fs::symlink_metadata(&target).is_ok()
            || text.ends_with(".tmp")
            || owned.contains(&text.as_ref())
        {
            continue;
        }
        let source = entry.path();
        let Ok(kind) = entry.file_type() else {
            continue;
        };
        if kind.is_symlink() {
            keep_symlink(&source, &target)?;
        } else if kind.is_dir() {
            fs::create_dir(&target)?;
            carry_over(&source, &target, &[])?;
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

/// The symlink `source` again at `target`, pointing where it points.
#[cfg(unix)]
fn keep_symlink(source: &Path, target: &Path) -> Result<()> {
    let to = fs::read_link(source)
        .with_context(|| format!("{}: cannot read the symlink", source.display()))?;
    std::os::unix::fs::symlink(&to, target)
        .with_context(|| format!("{}: cannot keep (the symlink)", source.display()))
}

/// Symlinks are left behind where they cannot be made again as they are.
#[cfg(not(unix))]
fn keep_symlink(_source: &Path, _target: &Path) -> Result<()> {
    Ok(())
}

/// Refuses a `dir` that is there but is not a folder (a file, a symlink,
/// even to a folder): the tool neither replaces nor follows it.
fn check_own_folder(dir: &Path) -> Result<bool> {
    match fs::symlink_metadata(dir) {
        Ok(meta) if meta.is_dir() => Ok(true),
        Ok(meta) => bail!(
            "{}: {} is there, where the tool writes a result folder; \
             remove it, or give another output folder",
            dir.display(),
            what_is(&meta)
        ),
        Err(_) => Ok(false),
    }
}

/// Builds the directory `dir` by calling `fill` on an empty temporary
/// directory beside it, carries over the files of an earlier `dir` that
/// `fill` did not write and that are not among the names it `owned`, then
/// puts it in the earlier one's place. On error the temporary directory is
/// removed and any earlier `dir` is left as it was.
pub(crate) fn write_dir_atomic(
    dir: &Path,
    owned: &[&str],
    fill: impl FnOnce(&Path) -> Result<()>,
) -> Result<()> {
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent)
            .with_context(|| format!("{}: cannot create", parent.display()))?;
    }
    check_own_folder(dir)?;
    remove_stale_temporaries(dir);
    let tmp = temporary_name(dir);
    let result = (|| {
        fs::create_dir(&tmp).with_context(|| format!("{}: cannot create", tmp.display()))?;
        fill(&tmp)?;
        if check_own_folder(dir)? {
            carry_over(dir, &tmp, owned)?;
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
        let moved_aside = check_own_folder(dir)? && fs::rename(dir, &old).is_ok();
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
        let e = write_dir_atomic(&dir, &[], |tmp| {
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
        write_dir_atomic(&dir, &[], |tmp| Ok(fs::write(tmp.join("x"), "done")?)).unwrap();
        write_atomic(&file, |w| Ok(w.write_all(b"done")?)).unwrap();
        assert_eq!(fs::read_to_string(dir.join("x")).unwrap(), "done");
        assert_eq!(fs::read_to_string(&file).unwrap(), "done");
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_rewrite_keeps_the_files_it_did_not_write() {
        let root = scratch("keep");
        let dir = root.join("case");
        write_dir_atomic(&dir, &[], |tmp| Ok(fs::write(tmp.join("x"), "one")?)).unwrap();
        fs::write(dir.join("notes.txt"), "mine").unwrap();
        fs::create_dir(dir.join("sub")).unwrap();
        fs::write(dir.join("sub/more.txt"), "also mine").unwrap();
        write_dir_atomic(&dir, &[], |tmp| Ok(fs::write(tmp.join("x"), "two")?)).unwrap();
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
                        write_dir_atomic(dir, &[], |tmp| {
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
