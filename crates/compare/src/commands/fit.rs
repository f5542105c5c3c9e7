//! `fit`: the tricyclic motion fitted to an angle history, and the
//! coefficients it implies (docs/model.md §19; formats in
//! [`crate::report::fit`]).

use super::args::FitArgs;
use crate::output::{write_atomic, write_figure, write_text};
use crate::plot;
use crate::report::fit::{FitReport, fit_case};
use crate::report::truth::sixdof_observations;
use anyhow::{Context, Result, bail};
use case::ValidCase;
use case::history::{Columns, History, Window};
use std::path::Path;
use std::process::ExitCode;
use tricyclic::fit::{FitError, FitOptions, FitTerms, Observation};

/// The history to fit: its name in messages, its points, and each point's
/// line in the file (none for the 6-DOF's).
struct Data {
    name: String,
    obs: Vec<Observation>,
    lines: Option<Vec<u64>>,
    columns: Columns,
    notes: Vec<String>,
}

fn window(args: &FitArgs) -> Result<Window> {
    for (name, v) in [("--t-start", args.t_start), ("--t-end", args.t_end)] {
        if let Some(v) = v
            && !v.is_finite()
        {
            bail!("{name} must be a finite time in s, got {v}");
        }
    }
    if let (Some(a), Some(b)) = (args.t_start, args.t_end)
        && a > b
    {
        bail!("--t-start {a} is after --t-end {b}");
    }
    Ok(Window {
        t_start_s: args.t_start,
        t_end_s: args.t_end,
    })
}

fn data(args: &FitArgs, case: &ValidCase) -> Result<Data> {
    let columns = args.columns.columns();
    let w = window(args)?;
    match &args.history {
        Some(path) => {
            let h = History::read(path, &columns, w)?;
            Ok(Data {
                name: path.display().to_string(),
                obs: h.observations,
                lines: Some(h.lines),
                columns,
                notes: h.notes,
            })
        }
        None => {
            let run =
                crate::report::sixdof::run(case, case.grid()).map_err(|e| e.in_file(&args.case))?;
            let obs: Vec<Observation> = sixdof_observations(&run)
                .into_iter()
                .filter(|o| {
                    w.t_start_s.is_none_or(|a| o.t_s >= a) && w.t_end_s.is_none_or(|b| o.t_s <= b)
                })
                .collect();
            if obs.is_empty() {
                bail!(
                    "{}: no point of the 6-DOF's grid between --t-start and --t-end",
                    args.case.display()
                );
            }
            Ok(Data {
                name: "6-DOF".to_owned(),
                obs,
                lines: None,
                columns,
                notes: Vec::new(),
            })
        }
    }
}

/// `fit`: fits, prints the table or JSON, writes `--out`.
pub(super) fn fit(args: &FitArgs) -> Result<ExitCode> {
    let case = ValidCase::load(&args.case)?;
    if args.fit_spin && args.no_trim {
        bail!("--fit-spin needs the trim arm (p enters only K3 e^{{ipt}}): drop --no-trim");
    }
    window(args)?;
    let data = data(args, &case)?;
    let options = FitOptions {
        terms: FitTerms {
            trim: !args.no_trim,
            repose: !args.no_repose,
        },
        fit_spin: args.fit_spin,
    };
    let report = fit_case(&case, &data.name, &data.obs, args.model, options).map_err(|e| {
        match (&e.reason, &data.lines) {
            (FitError::TooFew { angles, unknowns }, Some(lines)) => anyhow::anyhow!(
                "{}:{}: columns {}, {}: the history has {angles} angles (lines {} to {}), too few for the fit's {unknowns} unknowns: give more points than half that, or leave arms out (--no-trim, --no-repose)",
                data.name,
                lines.last().copied().unwrap_or(0),
                data.columns.alpha,
                data.columns.beta,
                lines.first().copied().unwrap_or(0),
                lines.last().copied().unwrap_or(0),
            ),
            _ => anyhow::Error::new(e).context(format!("{}: cannot fit", args.case.display())),
        }
    })?;
    let mut report = report;
    report.warnings.extend(data.notes);
    if let Some(dir) = &args.out {
        write_files(&report, &data.obs, dir)?;
    }
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        print!("{}", report.table());
    }
    Ok(ExitCode::SUCCESS)
}

/// fit.json, fit.csv and fit.svg in `dir`.
fn write_files(report: &FitReport, obs: &[Observation], dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create", dir.display()))?;
    let _lock = crate::lock::lock_folder(dir, crate::lock::Busy::Wait, "fit --out")?;
    let mut json = serde_json::to_string_pretty(report)?;
    json.push('\n');
    write_text(&dir.join("fit.json"), &json)?;
    let csv = dir.join("fit.csv");
    write_atomic(&csv, |w| Ok(report.write_csv(obs, w)?))
        .with_context(|| format!("{}: cannot write", csv.display()))?;
    // A fit that cannot be drawn (times or angles beyond what a figure
    // shows) is a note, not a failure: fit.json and fit.csv are complete.
    write_figure(&dir.join("fit.svg"), || plot::fit::fit(report, obs))?;
    Ok(())
}
