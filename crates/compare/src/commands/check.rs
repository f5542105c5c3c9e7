//! `check`: each case against its `[check]` limits, or with `--reference`
//! its `[check.reference]` limits against a history; one verdict line per
//! limit ([`crate::report::check`]), exit code 1 on any failure.

use super::common::{exit_code, first_line, in_file, reference_case};
use super::is_broken_pipe;
use super::plan::{CheckAgainst, CheckPlan, HistoryFile, one_case};
use crate::guard::guarded;
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use crate::terminal;
use crate::text::Shown;
use anyhow::{Result, bail};
use case::ValidCase;
use std::process::ExitCode;

/// `check`: compares each case and checks it against its `[check]` table
/// (or, with `--reference`, its `[check.reference]` table against that
/// history).
pub(super) fn check(plan: &CheckPlan) -> Result<ExitCode> {
    match &plan.against {
        CheckAgainst::Limits => check_limits(plan),
        CheckAgainst::Reference(history) => check_reference(plan, history),
    }
}

/// Each case's `[check]` limits against its 6-DOF run.
fn check_limits(plan: &CheckPlan) -> Result<ExitCode> {
    let mut failed = 0;
    for path in &plan.cases {
        let one = guarded(&path.display().to_string(), || {
            let case = ValidCase::load(path)?;
            if case.case().check.is_none() {
                bail!("{}: no [check] table to check against", path.display());
            }
            let cmp =
                Comparison::sixdof(&case, plan.method, *case.grid()).map_err(in_file(path))?;
            print_verdicts(&CaseSummary::new(&cmp))
        });
        match one {
            Ok(true) => {}
            Ok(false) => failed += 1,
            Err(e) if is_broken_pipe(&e) => return Err(e),
            Err(e) => {
                // The verdict on stdout; the reason, as every command gives
                // it, on stderr.
                let path = path.display().to_string();
                terminal::print_line(&format!(
                    "FAIL {}: not compared: {}",
                    Shown(&path),
                    first_line(&e)
                ))?;
                terminal::error(&e);
                failed += 1;
            }
        }
    }
    if failed == 0 {
        terminal::print_line(&format!("all {} cases pass", plan.cases.len()))?;
    } else {
        terminal::print_line(&format!("{failed} of {} cases fail", plan.cases.len()))?;
    }
    Ok(exit_code(failed))
}

/// `check --reference FILE`: the case's `[check.reference]` limits against
/// that history.
fn check_reference(plan: &CheckPlan, history: &HistoryFile) -> Result<ExitCode> {
    let file = &history.path;
    let one = guarded(&file.display().to_string(), || {
        let path = one_case(&plan.cases)?;
        let (case, reference) = reference_case(path, history)?;
        let Some(limits) = case
            .case()
            .check
            .as_ref()
            .and_then(|c| c.reference.as_ref())
        else {
            bail!(
                "{}: no [check.reference] table to check against",
                path.display()
            );
        };
        let method = limits.method.unwrap_or(plan.method);
        let rc = Comparison::reference(&case, reference, method).map_err(in_file(path))?;
        print_verdicts(&CaseSummary::new(&rc))
    });
    match one {
        Ok(true) => {
            terminal::print_line("all 1 cases pass")?;
            Ok(ExitCode::SUCCESS)
        }
        Ok(false) => {
            terminal::print_line("1 of 1 cases fail")?;
            Ok(ExitCode::FAILURE)
        }
        Err(e) if is_broken_pipe(&e) => Err(e),
        Err(e) => {
            // The case against the file, and the whole first line of why.
            let case = plan
                .cases
                .first()
                .map_or_else(String::new, |c| format!("{} ", c.display()));
            let file = file.display().to_string();
            terminal::print_line(&format!(
                "FAIL {}against {}: not compared: {}",
                Shown(&case),
                Shown(&file),
                Shown(&crate::text::error_line(&e))
            ))?;
            terminal::error(&e);
            Ok(ExitCode::FAILURE)
        }
    }
}

/// Prints the verdicts of `summary`'s check; whether they all pass.
fn print_verdicts(summary: &CaseSummary) -> Result<bool> {
    let verdicts = summary.check.as_ref().map_or(&[][..], |c| &c.verdicts);
    for v in verdicts {
        terminal::print_line(&Shown(&v.line).to_string())?;
    }
    Ok(summary.check.as_ref().is_some_and(|c| c.pass))
}
