//! `sixdof`: each case run through the 6-DOF; its report printed, its
//! history written with `--csv`.

use super::common::{each_case, in_file};
use super::plan::{CasesPlan, Print};
use crate::output::write_atomic;
use crate::report::sixdof::{self as sixdof_report, SixdofReport};
use anyhow::{Context, Result};
use case::ValidCase;
use std::process::ExitCode;

/// `sixdof`: runs each case through the 6-DOF, writes its history, prints
/// its report.
pub(super) fn sixdof(plan: &CasesPlan) -> Result<ExitCode> {
    each_case(plan, |path| {
        let case = ValidCase::load(path)?;
        let grid = plan.grid.of(&case).map_err(in_file(path))?;
        let run = sixdof_report::run(&case, &grid).map_err(in_file(path))?;
        let report = SixdofReport::new(&case, &run, &grid);
        if let Some(csv) = &plan.csv {
            write_atomic(csv, |w| {
                Ok(sixdof_report::write_history_csv(&run, case.units, w)?)
            })
            .with_context(|| format!("{}: cannot write the history", csv.display()))?;
        }
        Ok(match plan.print {
            Print::Json => serde_json::to_string(&report)? + "\n",
            Print::Table => report.table(),
        })
    })
}
