//! `arms`: the arm diagram of one case at one time (the report's Figure 9).

use super::common::in_file;
use super::plan::ArmsPlan;
use crate::output::write_text;
use crate::plot;
use anyhow::{Context, Result};
use case::{CaseError, ValidCase};
use std::path::PathBuf;
use std::process::ExitCode;

/// `arms`: K1, K2, K3 head to tail at the plan's time, over the path of xi.
pub(super) fn arms(plan: &ArmsPlan) -> Result<ExitCode> {
    let case = ValidCase::load(&plan.case)?;
    let solution = case
        .solve(plan.method)
        .map_err(|reason| CaseError::Theory { reason })
        .map_err(in_file(&plan.case))?;
    let at = plan.at;
    let n = 400;
    let path: Vec<num_complex::Complex64> = (0..=n)
        .map(|k| solution.xi(at * k as f64 / n as f64))
        .collect();
    // The time in the default name as the messages write numbers (short,
    // exponent form far from 1), so that no name runs to hundreds of digits.
    let file = plan
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("arms_{}_t{}.svg", case.name(), flight::Num(at))));
    let title = format!("{}: t = {} s, {}", case.name(), at, plan.method);
    let svg = plot::diagrams::arms(&title, &solution, at, &path)
        .with_context(|| format!("{}: the arm diagram at t = {} s", plan.case.display(), at))?;
    write_text(&file, &svg)?;
    crate::terminal::print_line(&crate::text::shown(&file.display().to_string()))?;
    Ok(ExitCode::SUCCESS)
}
