//! `sweep` and `merge`: a parameter sweep run into its folder, and the
//! folders of a sharded sweep merged into one ([`crate::sweep`]).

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
    eprintln!("{outcome}");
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
    sweep::merge(&plan.dirs, &plan.out)?;
    eprintln!("{}", plan.out.join(SweepOutput::Points.name()).display());
    Ok(ExitCode::SUCCESS)
}
