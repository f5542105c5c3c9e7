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
//!
//! A write that fails (a full disk, a file-size limit) is an
//! [`Unwritten`] error naming the file as the user will look for it (the
//! destination, not its temporary name), and leaves no temporary behind.
//! A file-size limit (`ulimit -f`) fails the write with `EFBIG` like any
//! other failure: the signal that would kill the process mid-write
//! (`SIGXFSZ`) is ignored from the start ([`ignore_file_size_signal`]).

use crate::terminal::{self, Kind, Unwritten};
use anyhow::{Context, Result, bail};
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Makes a write past a file-size limit (`ulimit -f`) fail with `EFBIG`,
/// which the tool reports naming the file, instead of killing the process
/// with `SIGXFSZ` in the middle of it (with no message, and a temporary
/// left behind).
#[cfg(unix)]
pub(crate) fn ignore_file_size_signal() {
    // SAFETY: setting a signal's disposition to SIG_IGN installs no handler
    // (no code runs on the signal) and touches no memory of the program;
    // it is called once, at the start of `main`.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}

/// No such signal where there is no Unix.
#[cfg(not(unix))]
pub(crate) fn ignore_file_size_signal() {}

/// A copy of an I/O error (its operating-system code, or its kind and
/// words), to keep while the original goes back to the writer's caller.
fn copy_of(e: &io::Error) -> io::Error {
    match e.raw_os_error() {
        Some(code) => io::Error::from_raw_os_error(code),
        None => io::Error::new(e.kind(), e.to_string()),
    }
}

/// A file being written that remembers how it failed, so that the failure
/// is reported as the file's, whatever the writer above it (a CSV or JSON
/// writer) made of it.
struct Recorded<W> {
    inner: W,
    failure: Option<io::Error>,
}

impl<W: Write> Recorded<W> {
    fn note<T>(&mut self, r: io::Result<T>) -> io::Result<T> {
        if let Err(e) = &r
            && self.failure.is_none()
            && e.kind() != io::ErrorKind::Interrupted
        {
            self.failure = Some(copy_of(e));
        }
        r
    }
}

impl<W: Write> Write for Recorded<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let r = self.inner.write(buf);
        self.note(r)
    }

    fn flush(&mut self) -> io::Result<()> {
        let r = self.inner.flush();
        self.note(r)
    }
}

/// Writes the new file `tmp` by calling `write` on it, buffered; a failure
/// of the file is an [`Unwritten`] error of `dest`, where the file goes.
fn write_file(
    tmp: &Path,
    dest: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let file = fs::File::create(tmp)
        .map_err(|e| Unwritten::new(dest.display().to_string(), "cannot create", e))?;
    let mut out = BufWriter::new(Recorded {
        inner: file,
        failure: None,
    });
    let written = write(&mut out).and_then(|()| Ok(out.flush()?));
    match written {
        Ok(()) => Ok(()),
        Err(e) => match out.get_mut().failure.take() {
            Some(failure) => Err(Unwritten::file(dest, failure).into()),
            None => Err(e),
        },
    }
}

/// Creates the folder `dir` and its parents, as an output. A path that
/// cannot name a folder (a file there or on the way, a name too long) is
/// the user's to change, an error as a refused option is; any other
/// failure (no room, no permission, a read-only disk) is an output not
/// written ([`Unwritten`]).
pub(crate) fn create_folder(dir: &Path) -> Result<()> {
    use io::ErrorKind::{AlreadyExists, InvalidFilename, NotADirectory};
    fs::create_dir_all(dir).map_err(|e| match e.kind() {
        AlreadyExists | NotADirectory | InvalidFilename => {
            anyhow::Error::new(e).context(format!("{}: cannot create", dir.display()))
        }
        _ => Unwritten::new(dir.display().to_string(), "cannot create", e).into(),
    })
}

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
        write_file(&tmp, path, write)?;
        fs::rename(&tmp, path).map_err(|e| {
            let doing = format!("cannot rename to {}", path.display());
            Unwritten::new(tmp.display().to_string(), doing, e).into()
        })
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Writes `text` to `path` atomically.
pub(crate) fn write_text(path: &Path, text: &str) -> Result<()> {
    write_atomic(path, |w| Ok(w.write_all(text.as_bytes())?))
}

/// Removes `file` if it is there.
pub(crate) fn remove_if_exists(file: &Path) -> Result<()> {
    match fs::remove_file(file) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(Unwritten::new(file.display().to_string(), "cannot remove", e).into())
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
            let why = crate::text::error_line(&e);
            terminal::message(Kind::Note, &format!("{}: not drawn: {why}", file.display()));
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
        let cannot_keep = |e| Unwritten::new(source.display().to_string(), KEEP, e);
        if kind.is_symlink() {
            keep_symlink(&source, &target)?;
        } else if kind.is_dir() {
            fs::create_dir(&target).map_err(cannot_keep)?;
            carry_over(&source, &target, &[])?;
        } else {
            match fs::copy(&source, &target) {
                Ok(_) => {}
                Err(e) if gone(&e) => {}
                Err(e) => return Err(cannot_keep(e).into()),
            }
        }
    }
    Ok(())
}

/// What a file of an earlier folder could not be, in a message.
const KEEP: &str = "cannot keep (copy to the new folder)";

/// The symlink `source` again at `target`, pointing where it points.
#[cfg(unix)]
fn keep_symlink(source: &Path, target: &Path) -> Result<()> {
    let to = fs::read_link(source)
        .with_context(|| format!("{}: cannot read the symlink", source.display()))?;
    std::os::unix::fs::symlink(&to, target).map_err(|e| {
        Unwritten::new(source.display().to_string(), "cannot keep (the symlink)", e).into()
    })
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

/// A folder being built by [`write_dir_atomic`]: its files are written
/// into the temporary folder, and named in errors where they go.
pub(crate) struct Staging<'a> {
    tmp: &'a Path,
    dir: &'a Path,
}

impl Staging<'_> {
    /// Writes the file `name` of the folder by calling `write` on it.
    pub(crate) fn write_with(
        &self,
        name: &str,
        write: impl FnOnce(&mut dyn Write) -> Result<()>,
    ) -> Result<()> {
        write_file(&self.tmp.join(name), &self.dir.join(name), write)
    }

    /// Writes the file `name` of the folder with `bytes`.
    pub(crate) fn write(&self, name: &str, bytes: &[u8]) -> Result<()> {
        self.write_with(name, |w| Ok(w.write_all(bytes)?))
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
    fill: impl FnOnce(&Staging<'_>) -> Result<()>,
) -> Result<()> {
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        create_folder(parent)?;
    }
    check_own_folder(dir)?;
    remove_stale_temporaries(dir);
    let tmp = temporary_name(dir);
    let result = (|| {
        fs::create_dir(&tmp)
            .map_err(|e| Unwritten::new(dir.display().to_string(), "cannot create", e))?;
        fill(&Staging { tmp: &tmp, dir })?;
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
    let doing = format!("cannot rename to {}", dir.display());
    Err(Unwritten::new(tmp.display().to_string(), doing, e).into())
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
            tmp.write("x", b"partial")?;
            anyhow::bail!("boom")
        });
        assert!(e.is_err());
        assert_eq!(
            fs::read_dir(&root).unwrap().count(),
            0,
            "nothing is left in {}",
            root.display()
        );
        write_dir_atomic(&dir, &[], |tmp| tmp.write("x", b"done")).unwrap();
        write_atomic(&file, |w| Ok(w.write_all(b"done")?)).unwrap();
        assert_eq!(fs::read_to_string(dir.join("x")).unwrap(), "done");
        assert_eq!(fs::read_to_string(&file).unwrap(), "done");
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_rewrite_keeps_the_files_it_did_not_write() {
        let root = scratch("keep");
        let dir = root.join("case");
        write_dir_atomic(&dir, &[], |tmp| tmp.write("x", b"one")).unwrap();
        fs::write(dir.join("notes.txt"), "mine").unwrap();
        fs::create_dir(dir.join("sub")).unwrap();
        fs::write(dir.join("sub/more.txt"), "also mine").unwrap();
        write_dir_atomic(&dir, &[], |tmp| tmp.write("x", b"two")).unwrap();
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
                            tmp.write("a", format!("{t} {k}").as_bytes())?;
                            tmp.write("b", format!("{t} {k}").as_bytes())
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
