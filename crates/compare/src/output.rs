//! Writing output files so that a failure never leaves a partial file: each
//! file is written to a temporary name beside its destination and renamed
//! into place when complete.

use anyhow::{Context, Result};
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Writes `path` by calling `write` on a buffered temporary file, then
/// renaming it to `path`. On error the temporary file is removed.
pub fn write_atomic(path: &Path, write: impl FnOnce(&mut dyn Write) -> Result<()>) -> Result<()> {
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

/// `dir/.name.tmp` for `dir/name`.
fn temporary_name(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp"))
}

/// Builds the directory `dir` by calling `fill` on an empty temporary
/// directory beside it, then replacing `dir` with it. On error the temporary
/// directory is removed and any earlier `dir` is left as it was.
pub fn write_dir_atomic(dir: &Path, fill: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let tmp = temporary_name(dir);
    if tmp.exists() {
        fs::remove_dir_all(&tmp).with_context(|| {
            format!(
                "{}: cannot remove a stale temporary directory",
                tmp.display()
            )
        })?;
    }
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent)
            .with_context(|| format!("{}: cannot create", parent.display()))?;
    }
    let result = (|| {
        fs::create_dir(&tmp).with_context(|| format!("{}: cannot create", tmp.display()))?;
        fill(&tmp)?;
        if dir.exists() {
            fs::remove_dir_all(dir)
                .with_context(|| format!("{}: cannot replace", dir.display()))?;
        }
        fs::rename(&tmp, dir)
            .with_context(|| format!("{}: cannot rename to {}", tmp.display(), dir.display()))
    })();
    if result.is_err() {
        let _ = fs::remove_dir_all(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failed_writes_leave_nothing_behind() {
        let root = std::env::temp_dir().join(format!("compare-output-test-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        fs::create_dir_all(&root).unwrap();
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
}
