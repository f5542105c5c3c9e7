//! `fit`: the tricyclic motion fitted to an angle history, and the
//! coefficients it implies (docs/model.md §19; formats in
//! [`crate::report::fit`]).

use super::plan::{FitData, FitPlan, Print};
use crate::files::FitFile;
use crate::output::{write_atomic, write_figure, write_text};
use crate::plot;
use crate::report::fit::{FitVerdict, Fitted, fit_case};
use crate::report::range::theory_observations;
use crate::report::truth::sixdof_observations;
use anyhow::{Context, Result, bail};
use case::ValidCase;
use case::history::{Columns, History, RangeHistory};
use std::path::Path;
use std::process::ExitCode;
use tricyclic::fit::{FitError, Observation};

/// The history to fit: its name in messages, its points, and where they
/// are in its file (none for the 6-DOF's).
struct Data {
    name: String,
    obs: Vec<Observation>,
    file: Option<InFile>,
    notes: Vec<String>,
}

/// Where a history's points are: each point's line, and the columns of
/// its angles.
struct InFile {
    lines: Vec<u64>,
    columns: Columns,
}

/// The history `plan` fits, within its window.
fn data(plan: &FitPlan, case: &ValidCase) -> Result<Data> {
    let w = plan.window;
    match &plan.data {
        FitData::History(file) => match file.form {
            None => {
                let h = History::read(&file.path, &file.columns, w)?;
                Ok(Data {
                    name: file.path.display().to_string(),
                    obs: h.observations,
                    file: Some(InFile {
                        lines: h.lines,
                        columns: file.columns.clone(),
                    }),
                    notes: h.notes,
                })
            }
            // The angles by form: in the theory's form against the flight
            // path (report::range), within the window.
            Some(form) => {
                let h = RangeHistory::read(&file.path, Some(form))?;
                let name = file.path.display().to_string();
                let converted =
                    theory_observations(case, &h).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
                let (lines, obs): (Vec<u64>, Vec<Observation>) = converted
                    .into_iter()
                    .filter(|(_, o)| {
                        w.t_start_s.is_none_or(|a| o.t_s >= a)
                            && w.t_end_s.is_none_or(|b| o.t_s <= b)
                    })
                    .map(|(i, o)| (h.lines[i], o))
                    .unzip();
                if obs.is_empty() {
                    bail!("{name}: no station with an angle between --t-start and --t-end");
                }
                let [alpha, beta] = form.columns();
                Ok(Data {
                    name,
                    obs,
                    file: Some(InFile {
                        lines,
                        columns: Columns {
                            t: "t_s".to_owned(),
                            alpha: alpha.to_owned(),
                            beta: beta.to_owned(),
                        },
                    }),
                    notes: Vec::new(),
                })
            }
        },
        FitData::Sixdof => {
            let run =
                crate::report::sixdof::run(case, case.grid()).map_err(|e| e.in_file(&plan.case))?;
            let obs: Vec<Observation> = sixdof_observations(&run)
                .into_iter()
                .filter(|o| {
                    w.t_start_s.is_none_or(|a| o.t_s >= a) && w.t_end_s.is_none_or(|b| o.t_s <= b)
                })
                .collect();
            if obs.is_empty() {
                bail!(
                    "{}: no point of the 6-DOF's grid between --t-start and --t-end",
                    plan.case.display()
                );
            }
            Ok(Data {
                name: "6-DOF".to_owned(),
                obs,
                file: None,
                notes: Vec::new(),
            })
        }
    }
}

/// `fit`: fits, prints the table or JSON, writes `--out`.
pub(super) fn fit(plan: &FitPlan) -> Result<ExitCode> {
    let case = ValidCase::load(&plan.case)?;
    let data = data(plan, &case)?;
    let mut fitted = fit_case(&case, &data.name, &data.obs, plan.model, plan.options).map_err(
        |e| match (&e.reason, &data.file) {
            (FitError::TooFew { angles, unknowns }, Some(InFile { lines, columns })) => anyhow::anyhow!(
                "{}:{}: columns {}, {}: the history has {angles} angles (lines {} to {}), too few for the fit's {unknowns} unknowns: give more points than half that, or leave arms out (--no-trim, --no-repose)",
                data.name,
                lines.last().copied().unwrap_or(0),
                columns.alpha,
                columns.beta,
                lines.first().copied().unwrap_or(0),
                lines.last().copied().unwrap_or(0),
            ),
            _ => anyhow::Error::new(e).context(format!("{}: cannot fit", plan.case.display())),
        },
    )?;
    fitted.report.warnings.extend(data.notes);
    if let Some(dir) = &plan.out {
        write_files(&fitted, &data.obs, dir)?;
    }
    let outcome = FitVerdict::of(&fitted.report);
    match plan.print {
        Print::Json => crate::terminal::print_json(&(serde_json::to_string(&outcome)? + "\n"))?,
        Print::Table => crate::terminal::print(&fitted.report.table())?,
    }
    // The numbers are printed (they say what went wrong), but a fit that
    // fails its own checks is no answer.
    match &outcome.failure {
        None => Ok(ExitCode::SUCCESS),
        Some(why) => {
            crate::terminal::message(
                crate::terminal::Kind::Error,
                &format!(
                    "{}: the fit of {} failed: {why}",
                    plan.case.display(),
                    data.name
                ),
            );
            Ok(ExitCode::from(1))
        }
    }
}

/// The files of [`FitFile`] in `dir`, holding its lock.
fn write_files(fitted: &Fitted, obs: &[Observation], dir: &Path) -> Result<()> {
    crate::output::create_folder(dir)?;
    let _lock = crate::lock::lock_folder(dir, crate::lock::Busy::Wait, "fit --out")?;
    for file in [FitFile::Json, FitFile::Csv, FitFile::Svg] {
        let path = dir.join(file.name());
        match file {
            FitFile::Json => {
                let mut json = serde_json::to_string_pretty(&FitVerdict::of(&fitted.report))?;
                json.push('\n');
                write_text(&path, &json)?;
            }
            FitFile::Csv => write_atomic(&path, |w| Ok(fitted.write_csv(obs, w)?))
                .with_context(|| format!("{}: cannot write", path.display()))?,
            // A fit that cannot be drawn (times or angles beyond what a
            // figure shows) is a note, not a failure: fit.json and fit.csv
            // are complete.
            FitFile::Svg => write_figure(&path, || plot::fit::fit(fitted, obs))?,
        }
    }
    Ok(())
}
