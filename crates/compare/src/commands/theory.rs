//! `theory`: each case solved in closed form; its report printed, its
//! history written with `--csv`, its files with `--out`.

use super::common::{each_case, in_file};
use super::plan::{Print, TheoryPlan};
use crate::files::TheoryFile;
use crate::lock::{Busy, lock_folder};
use crate::output::{create_folder, write_atomic, write_dir_atomic};
use crate::report::theory::{TheoryReport, write_xi_csv};
use anyhow::{Context, Result};
use case::ValidCase;
use num_complex::Complex64;
use std::path::Path;
use std::process::ExitCode;
use tricyclic::TimeGrid;

/// `theory`: solves each case, writes its files, prints its report.
pub(super) fn theory(plan: &TheoryPlan) -> Result<ExitCode> {
    let cases = &plan.cases;
    each_case(cases, |path| {
        let case = ValidCase::load(path)?;
        let grid = cases.grid.of(&case).map_err(in_file(path))?;
        let (report, xi) = TheoryReport::with_history(&case, plan.model, plan.method, &grid)
            .map_err(in_file(path))?;
        if let Some(csv) = &cases.csv {
            write_atomic(csv, |w| Ok(write_xi_csv(&grid, &xi, w)?))
                .with_context(|| format!("{}: cannot write the history", csv.display()))?;
        }
        if let Some(dir) = &plan.out {
            write_case_dir(dir, &case, &report, (&grid, &xi))?;
        }
        Ok(match cases.print {
            Print::Json => serde_json::to_string(&report)? + "\n",
            Print::Table => report.table(),
        })
    })
}

/// Writes `DIR/<case name>/` of `theory --out DIR`: the files of
/// [`TheoryFile`], holding `dir`'s lock.
fn write_case_dir(
    dir: &Path,
    case: &ValidCase,
    report: &TheoryReport,
    history: (&TimeGrid, &[Complex64]),
) -> Result<()> {
    let case_dir = dir.join(case.name());
    create_folder(dir)?;
    let _lock = lock_folder(dir, Busy::Wait, "theory --out")?;
    write_dir_atomic(&case_dir, &TheoryFile::ALL.map(TheoryFile::name), |tmp| {
        for file in TheoryFile::ALL {
            let name = file.name();
            match file {
                TheoryFile::Json => {
                    let mut pretty = serde_json::to_string_pretty(report)?;
                    pretty.push('\n');
                    tmp.write(name, pretty.as_bytes())?;
                }
                TheoryFile::Csv => {
                    tmp.write_with(name, |w| Ok(write_xi_csv(history.0, history.1, w)?))?;
                }
            }
        }
        Ok(())
    })
    .with_context(|| format!("{}: cannot write the results", case_dir.display()))
}
