//! One writer per output folder: a command that writes into a folder
//! (`run`, `run-all`, `theory --out`, `sweep`, `merge`) holds an exclusive
//! lock on the file `.tricyclic-compare.lock` in it for as long as it
//! writes. The lock is the operating system's (`flock` on Unix, through the
//! `fs4` crate), so a process that is killed loses it at once and the next
//! writer takes over; the file holds the holder's process id, for the
//! message to a second writer.
//!
//! A second writer either waits ([`Busy::Wait`]: `run` and `run-all`, whose
//! rows of `summary.csv` must all arrive) or is refused ([`Busy::Refuse`]:
//! a sweep, which would compute every point a second time), and both are
//! told which folder and which process.
//!
//! The lock file is removed when the lock is released, so that a finished
//! run leaves only its results. Removing a file that others may have open
//! needs one check: after locking, the holder makes sure that the path
//! still names the file it locked (another may have removed it between the
//! open and the lock), and otherwise opens and locks afresh.

use crate::terminal::{self, Kind, Unwritten};
use anyhow::{Context, Result, bail};
use fs4::fs_std::FileExt;
use std::fs;
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

/// The lock file's name in a folder.
pub(crate) const LOCK_FILE: &str = ".tricyclic-compare.lock";

/// What a writer does when another holds the folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Busy {
    /// Say so on stderr and wait for it.
    Wait,
    /// Fail with a message naming the folder and the holder.
    Refuse,
}

/// The lock on a folder, released (and its file removed) on drop.
#[derive(Debug)]
pub(crate) struct FolderLock {
    file: fs::File,
    path: PathBuf,
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        // Removed while still locked, so that no one locks the old file
        // after this; a waiter that opened it notices (`same_file`).
        let _ = fs::remove_file(&self.path);
        let _ = FileExt::unlock(&self.file);
    }
}

/// The holder, as it wrote itself into the file (`process 1234, a sweep`),
/// or `another process` before it has.
fn holder(file: &mut fs::File) -> String {
    let mut text = String::new();
    let read = file
        .rewind()
        .and_then(|()| file.take(256).read_to_string(&mut text));
    let line = text.lines().next().unwrap_or_default();
    match line.split_once(' ') {
        Some((pid, what)) if read.is_ok() && pid.parse::<u32>().is_ok() => {
            format!("process {pid} ({what})")
        }
        _ => "another process".to_owned(),
    }
}

/// Whether `path` still names the open `file`.
#[cfg(unix)]
fn same_file(file: &fs::File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), fs::symlink_metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &fs::File, path: &Path) -> bool {
    path.is_file()
}

/// Locks the folder `dir` (which exists) for writing; `what` says what
/// writes there, for the messages (`a run`, `a sweep`).
pub(crate) fn lock_folder(dir: &Path, busy: Busy, what: &str) -> Result<FolderLock> {
    let path = dir.join(LOCK_FILE);
    let cannot = || format!("{}: cannot lock the folder", path.display());
    let mut told = false;
    loop {
        if fs::symlink_metadata(&path).is_ok_and(|m| !m.is_file()) {
            bail!(
                "{}: not the tool's lock file (a folder or a symlink is there); remove it",
                path.display()
            );
        }
        let mut file = fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(|e| Unwritten::new(path.display().to_string(), "cannot lock the folder", e))?;
        if !FileExt::try_lock_exclusive(&file).with_context(cannot)? {
            let who = holder(&mut file);
            match busy {
                Busy::Refuse => bail!(
                    "{}: {who} is writing into this folder (it holds {}); \
                     wait for it to finish, or give another output folder",
                    dir.display(),
                    path.display()
                ),
                Busy::Wait => {
                    if !told {
                        terminal::message(
                            Kind::Note,
                            &format!(
                                "{}: {who} is writing into this folder; waiting for it to finish",
                                dir.display()
                            ),
                        );
                        told = true;
                    }
                    FileExt::lock_exclusive(&file).with_context(cannot)?;
                }
            }
        }
        if !same_file(&file, &path) {
            // The holder removed it as it finished: lock the next one.
            continue;
        }
        file.set_len(0)
            .and_then(|()| file.rewind())
            .and_then(|()| writeln!(file, "{} {what}", std::process::id()))
            .and_then(|()| file.flush())
            .map_err(|e| Unwritten::new(path.display().to_string(), "cannot lock the folder", e))?;
        return Ok(FolderLock { file, path });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    fn scratch(name: &str) -> PathBuf {
        let root = std::env::temp_dir().join(format!("compare-lock-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        fs::create_dir_all(&root).unwrap();
        root
    }

    #[test]
    fn a_second_writer_is_refused_naming_the_folder_and_the_holder() {
        let dir = scratch("refuse");
        let held = lock_folder(&dir, Busy::Refuse, "a sweep").unwrap();
        // flock locks belong to the open file, so a second open in this
        // process contends as another process would.
        let e = lock_folder(&dir, Busy::Refuse, "a sweep").unwrap_err();
        let text = format!("{e:#}");
        assert!(text.contains(&dir.display().to_string()), "{text}");
        assert!(
            text.contains(&format!("process {} (a sweep)", std::process::id())),
            "{text}"
        );
        drop(held);
        assert!(!dir.join(LOCK_FILE).exists(), "released, the file is gone");
        drop(lock_folder(&dir, Busy::Refuse, "a sweep").unwrap());
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn writers_that_wait_take_turns() {
        let dir = scratch("wait");
        let inside = AtomicUsize::new(0);
        let most = AtomicUsize::new(0);
        std::thread::scope(|s| {
            for _ in 0..4 {
                s.spawn(|| {
                    for _ in 0..25 {
                        let _lock = lock_folder(&dir, Busy::Wait, "a run").unwrap();
                        let n = inside.fetch_add(1, Ordering::SeqCst) + 1;
                        most.fetch_max(n, Ordering::SeqCst);
                        std::thread::yield_now();
                        inside.fetch_sub(1, Ordering::SeqCst);
                    }
                });
            }
        });
        assert_eq!(most.load(Ordering::SeqCst), 1, "one writer at a time");
        assert!(!dir.join(LOCK_FILE).exists());
        fs::remove_dir_all(&dir).unwrap();
    }
}
