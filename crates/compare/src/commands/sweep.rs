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
    };
    eprintln!("{}", sweep::run(&sweep, &options)?);
    Ok(ExitCode::SUCCESS)
}

/// `merge`: the shards' points into one points.csv.
pub(super) fn merge(plan: &MergePlan) -> Result<ExitCode> {
    sweep::merge(&plan.dirs, &plan.out)?;
    eprintln!("{}", plan.out.join(SweepOutput::Points.name()).display());
    Ok(ExitCode::SUCCESS)
}
