//! `sweep` and `merge`: a parameter sweep run into its folder, and the
//! folders of a sharded sweep merged into one ([`crate::sweep`]).
//!
//! Failed points are rows of `points.csv`, and how many is said on stderr
//! (`3 of 200 points failed: see ...`), the exit code 0; a sweep whose
//! every point failed has no result, and exits 1 with the first point's
//! reason, after its files are written. A shard never does (one shard of
//! failed points is a region of the sweep, and its exit code would hold
//! back the merge that depends on it): `merge` judges the whole sweep.

use super::plan::{MergePlan, SweepPlan};
use crate::files::SweepOutput;
use crate::sweep;
use anyhow::Result;
use std::process::ExitCode;

/// `sweep`: runs the sweep (or its shard) and says what it wrote.
pub(super) fn run_sweep(plan: &SweepPlan) -> Result<ExitCode> {
    let sweep = sweep::Sweep::load(&plan.file)?;
    let options = sweep::RunOptions {
        out: plan.out.clone().unwrap_or_else(|| sweep.default_out()),
        threads: plan.threads,
        shard: plan.shard,
        resume: plan.resume,
        progress: plan.progress,
        cancel: Default::default(),
    };
    let outcome = sweep::run(&sweep, &options)?;
    if plan.shard.n == 1 {
        write_pages(&options.out)?;
    }
    if plan.shard.n == 1 {
        outcome.check()?;
    }
    crate::terminal::say(&outcome.to_string());
    if let Some(failures) = outcome.failures() {
        crate::terminal::say(&failures);
    }
    Ok(ExitCode::SUCCESS)
}

/// The pages of a sweep's folder, under its lock: the sweep's alone, or
/// with what else the folder holds (`crate::folder`).
pub(crate) fn write_pages(out: &std::path::Path) -> Result<()> {
    let _lock = crate::lock::lock_folder(out, crate::lock::Busy::Wait, "a sweep's page")?;
    crate::folder::write_pages_kept(out)
}

/// `merge`: the shards' points into one points.csv.
pub(super) fn merge(plan: &MergePlan) -> Result<ExitCode> {
    let outcome = sweep::merge(&plan.dirs, &plan.out)?;
    outcome.check()?;
    crate::terminal::say(
        &plan
            .out
            .join(SweepOutput::Points.name())
            .display()
            .to_string(),
    );
    if let Some(failures) = outcome.failures() {
        crate::terminal::say(&failures);
    }
    Ok(ExitCode::SUCCESS)
}
