//! One unit of work (a case, a sweep point) that panics must not take the
//! batch down with it: the panic is a bug, and it is reported as an error
//! of that unit, with the others going on.

use anyhow::{Result, bail};

/// `f()`, with a panic turned into an error that says it is a bug.
pub(crate) fn guarded<T>(what: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let why = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown cause".to_owned());
            bail!("{what}: internal error (a bug, please report it): {why}")
        }
    }
}
