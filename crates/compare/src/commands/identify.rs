//! `identify`: coefficients from several flights at once, by fitting the
//! 6-DOF (docs/model.md §22; formats in [`crate::identify::report`]).

use super::plan::{IdentifyPlan, Print};
use crate::files::IdentifyFile;
use crate::identify::{self, IdentifyReport, Spec};
use crate::output::{create_folder, remove_if_exists, write_atomic, write_figure, write_text};
use crate::plot;
use crate::terminal;
use anyhow::{Context, Result};
use case::history::AngleForm;
use num_complex::Complex64;
use std::path::Path;
use std::process::ExitCode;
use tricyclic::fit::Observation;

/// `identify`: fits, prints the table or JSON, writes `--out`; exit code 1
/// when the iteration did not converge.
pub(super) fn identify(plan: &IdentifyPlan) -> Result<ExitCode> {
    let spec = Spec::load(&plan.fit)?;
    let report = identify::identify(&spec, plan.options)
        .with_context(|| format!("{}: cannot identify", plan.fit.display()))?;
    if let Some(dir) = &plan.out {
        write_files(&report, dir)?;
    }
    match plan.print {
        Print::Json => terminal::print_json(&(serde_json::to_string(&report)? + "\n"))?,
        Print::Table => terminal::print(&report.table())?,
    }
    if report.converged {
        Ok(ExitCode::SUCCESS)
    } else {
        terminal::say(&format!(
            "{}: {} (the last iterate is reported)",
            plan.fit.display(),
            report.stop_reason
        ));
        Ok(ExitCode::FAILURE)
    }
}

/// The figure file of flight `k`.
fn figure_name(k: usize) -> String {
    format!("flight-{k}.svg")
}

/// identify.json, identify.csv and flight-K.svg in `dir`, then the
/// folder's pages (`crate::folder`); a figure of a flight the fit file no
/// longer has is removed.
fn write_files(report: &IdentifyReport, dir: &Path) -> Result<()> {
    create_folder(dir)?;
    let _lock = crate::lock::lock_folder(dir, crate::lock::Busy::Wait, "identify --out")?;
    let mut json = serde_json::to_string_pretty(report)?;
    json.push('\n');
    write_text(&dir.join(IdentifyFile::Json.name()), &json)?;
    let csv = dir.join(IdentifyFile::Csv.name());
    write_atomic(&csv, |w| Ok(report.write_csv(w)?))
        .with_context(|| format!("{}: cannot write", csv.display()))?;
    for (k, f) in report.flights.iter().enumerate() {
        let title = format!("flight[{k}]: {} with {}", f.history, f.case);
        let c = &f.curves;
        let form = AngleForm::ALL
            .into_iter()
            .find(|a| a.name() == f.form)
            .unwrap_or(AngleForm::Aerodynamic);
        // The figure draws a pair of angles as alpha and beta are drawn:
        // the history's first angle as alpha, its second as beta.
        let data: Vec<Observation> = c
            .data
            .iter()
            .map(|r| Observation {
                t_s: r.t_s,
                alpha_rad: r.angles_rad[0],
                beta_rad: r.angles_rad[1],
            })
            .collect();
        let at_data: Vec<Complex64> = c
            .sixdof_at_data
            .iter()
            .map(|s| identify::pair(form, s))
            .collect();
        let names = match form {
            AngleForm::Aerodynamic => ["alpha", "beta"],
            AngleForm::Total => ["xi_alpha", "xi_beta"],
            AngleForm::Body => ["theta", "psi"],
        };
        write_figure(&dir.join(figure_name(k)), || {
            plot::identify::flight(&plot::identify::FlightFigure {
                title: &title,
                names,
                data: &data,
                sixdof: &c.sixdof,
                linear: c.linear.as_deref(),
                sixdof_at_data: Some(&at_data),
                linear_at_data: c.linear_in_form_at_data.as_deref(),
            })
        })?;
    }
    let entries =
        std::fs::read_dir(dir).with_context(|| format!("{}: cannot list", dir.display()))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let stale = name
            .to_str()
            .and_then(|n| n.strip_prefix("flight-")?.strip_suffix(".svg"))
            .and_then(|k| k.parse::<usize>().ok())
            .is_some_and(|k| k >= report.flights.len() && figure_name(k) == name.to_string_lossy());
        if stale {
            remove_if_exists(&entry.path()).context("a stale figure")?;
        }
    }
    crate::folder::write_pages_kept(dir)
}
