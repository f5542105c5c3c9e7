//! The repository's cases/ folder, bundled into the extension by build.rs:
//! its files' names, and the folder written once on disk so that a case's
//! deck file and a fit file's histories are found relative to it.

use crate::CaseError;
use pyo3::prelude::*;
use std::path::PathBuf;

mod data {
    include!(concat!(env!("OUT_DIR"), "/bundled.rs"));
}

/// The bundled cases/ folder's files, by their paths under it.
#[pyfunction]
pub(crate) fn bundled_names() -> Vec<&'static str> {
    data::BUNDLED.iter().map(|(name, _)| *name).collect()
}

/// The bundled cases/ folder on disk, written once per version and content
/// under the system's temporary folder (`tricyclic-compare-cases-<version>-
/// <hash>`), so that a case's deck file and a fit file's histories are
/// found relative to it as in the repository. It is written to a folder of
/// its own and renamed into place, so that no reader sees it half written.
fn bundled_dir() -> Result<PathBuf, String> {
    static DIR: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        // FNV-1a 64 of the paths and bytes: a changed file is a new folder.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for (name, bytes) in data::BUNDLED {
            for b in name
                .bytes()
                .chain([0])
                .chain(bytes.iter().copied())
                .chain([0])
            {
                h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
        let base = std::env::temp_dir();
        let dir = base.join(format!(
            "tricyclic-compare-cases-{}-{h:016x}",
            env!("CARGO_PKG_VERSION")
        ));
        if dir.join(".complete").exists() {
            return Ok(dir);
        }
        let fresh = base.join(format!(
            "tricyclic-compare-cases-{h:016x}.tmp-{}",
            std::process::id()
        ));
        let write = || -> std::io::Result<()> {
            let _ = std::fs::remove_dir_all(&fresh);
            for (name, bytes) in data::BUNDLED {
                let path = fresh.join(name);
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                std::fs::write(&path, bytes)?;
            }
            std::fs::write(fresh.join(".complete"), b"")
        };
        write().map_err(|e| format!("{}: cannot write the bundled cases: {e}", fresh.display()))?;
        if std::fs::rename(&fresh, &dir).is_err() {
            // Another process put it there first (or an incomplete one
            // is in the way): theirs if complete, else replaced.
            let _ = std::fs::remove_dir_all(&fresh);
            if !dir.join(".complete").exists() {
                let _ = std::fs::remove_dir_all(&dir);
                write().map_err(|e| format!("{}: cannot write: {e}", fresh.display()))?;
                std::fs::rename(&fresh, &dir).map_err(|e| {
                    format!("{}: cannot write the bundled cases: {e}", dir.display())
                })?;
            }
        }
        Ok(dir)
    })
    .clone()
}

#[pyfunction]
pub(crate) fn bundled_folder() -> PyResult<PathBuf> {
    bundled_dir().map_err(CaseError::new_err)
}
