//! The per-case commands: `theory`, `sixdof`, `run`, `run-all` and
//! `arms`.

use super::args::{ArmsArgs, CaseArgs, ColumnArgs, RunAllArgs, RunArgs, SixdofArgs, TheoryArgs};
use super::is_broken_pipe;
use crate::guard::guarded;
use crate::lock::{Busy, FolderLock, lock_folder};
use crate::output::{drawn, write_atomic, write_dir_atomic, write_text};
use crate::page;
use crate::plot;
use crate::report::comparison::Comparison;
use crate::report::sixdof::{self as sixdof_report, SixdofReport};
use crate::report::summary::CaseSummary;
use crate::report::theory::{TheoryReport, write_xi_csv};
use crate::report::truth::Reference;
use crate::report::{batch, history_csv};
use anyhow::{Context, Result, bail};
use case::history::{History, Window};
use case::input;
use case::{CaseError, ValidCase};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use tricyclic::Method;

/// A case error as an error of the case file `path`.
pub(super) fn in_file(path: &Path) -> impl FnOnce(CaseError) -> anyhow::Error + '_ {
    move |e| e.in_file(path).into()
}

pub(super) fn exit_code(failures: usize) -> ExitCode {
    if failures == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// Runs `one` on every case and prints what it returns; a case that fails
/// is reported on stderr and the others go on (exit code 1 at the end).
fn each_case(args: &CaseArgs, one: impl Fn(&Path) -> Result<String>) -> Result<ExitCode> {
    let CaseArgs {
        cases, csv, json, ..
    } = args;
    if csv.is_some() && cases.len() > 1 {
        bail!(
            "--csv writes one history: give one case file (theory --out DIR writes one per case)"
        );
    }
    let stdout = std::io::stdout();
    let mut failures = 0;
    for (n, path) in cases.iter().enumerate() {
        match guarded(&path.display().to_string(), || one(path)) {
            Ok(output) => {
                let mut out = stdout.lock();
                if n > 0 && !*json {
                    writeln!(out)?;
                }
                out.write_all(output.as_bytes())?;
            }
            Err(e) if is_broken_pipe(&e) => return Err(e),
            Err(e) => {
                eprintln!("tricyclic-compare: error: {e:#}");
                failures += 1;
            }
        }
    }
    Ok(exit_code(failures))
}

/// `theory`: solves each case, writes its files, prints its report.
pub(super) fn theory(args: &TheoryArgs) -> Result<ExitCode> {
    each_case(&args.common, |path| {
        let common = &args.common;
        let case = ValidCase::load(path)?;
        let grid = case
            .grid_with(common.t_end, common.dt)
            .map_err(in_file(path))?;
        let (report, xi) = TheoryReport::with_history(&case, args.model, args.method, &grid)
            .map_err(in_file(path))?;
        if let Some(csv) = &common.csv {
            write_atomic(csv, |w| Ok(write_xi_csv(&grid, &xi, w)?))
                .with_context(|| format!("{}: cannot write the history", csv.display()))?;
        }
        if let Some(dir) = &args.out {
            let case_dir = dir.join(case.name());
            std::fs::create_dir_all(dir)
                .with_context(|| format!("{}: cannot create", dir.display()))?;
            let _lock = lock_folder(dir, Busy::Wait, "theory --out")?;
            write_dir_atomic(&case_dir, &THEORY_FILES, |tmp| {
                let mut pretty = serde_json::to_string_pretty(&report)?;
                pretty.push('\n');
                std::fs::write(tmp.join("theory.json"), pretty)?;
                let file = std::fs::File::create(tmp.join("theory.csv"))?;
                write_xi_csv(&grid, &xi, std::io::BufWriter::new(file))?;
                Ok(())
            })
            .with_context(|| format!("{}: cannot write the results", case_dir.display()))?;
        }
        Ok(if common.json {
            serde_json::to_string(&report)? + "\n"
        } else {
            report.table()
        })
    })
}

/// `sixdof`: runs each case through the 6-DOF, writes its history, prints
/// its report.
pub(super) fn sixdof(args: &SixdofArgs) -> Result<ExitCode> {
    let common = &args.common;
    each_case(common, |path| {
        let case = ValidCase::load(path)?;
        let grid = case
            .grid_with(common.t_end, common.dt)
            .map_err(in_file(path))?;
        let run = sixdof_report::run(&case, &grid).map_err(in_file(path))?;
        let report = SixdofReport::new(&case, &run, &grid);
        if let Some(csv) = &common.csv {
            write_atomic(csv, |w| Ok(sixdof_report::write_history_csv(&run, w)?))
                .with_context(|| format!("{}: cannot write the history", csv.display()))?;
        }
        Ok(if common.json {
            serde_json::to_string(&report)? + "\n"
        } else {
            report.table()
        })
    })
}

/// The files `theory --out` writes in a case's folder.
const THEORY_FILES: [&str; 2] = ["theory.json", "theory.csv"];
/// The files `run` writes in a case's folder (against the 6-DOF).
const RUN_FILES: [&str; 5] = [
    "summary.json",
    "history.csv",
    "alpha_beta.svg",
    "error.svg",
    "error_budget.svg",
];
/// The files `run --reference` writes in a case's folder.
const REFERENCE_FILES: [&str; 3] = ["summary.json", "history.csv", "alpha_beta.svg"];

/// A compared case: its summary and its `[check]` rel_max limit, if any.
pub(super) type Compared = (CaseSummary, Option<f64>);

/// Writes `summary` as summary.json and `cmp`'s history.csv into `tmp`, the
/// data files, which come first: a figure never costs them.
fn write_data_files(cmp: &Comparison<'_>, summary: &CaseSummary, tmp: &Path) -> Result<()> {
    let mut json = serde_json::to_string_pretty(summary)?;
    json.push('\n');
    std::fs::write(tmp.join("summary.json"), json)?;
    let file = std::fs::File::create(tmp.join("history.csv"))?;
    history_csv::write(cmp, std::io::BufWriter::new(file))?;
    Ok(())
}

/// Writes into `tmp` the figure named `name` that `make` draws, or only a
/// note on stderr (naming the figure in `dir`, where it would have gone)
/// when it cannot be drawn.
fn figure(tmp: &Path, dir: &Path, name: &str, make: impl FnOnce() -> Result<String>) -> Result<()> {
    if let Some(svg) = drawn(&dir.join(name), make) {
        std::fs::write(tmp.join(name), svg)?;
    }
    Ok(())
}

/// Writes the files of a compared case into `tmp` (which exists and is
/// empty, and becomes `dir`): summary.json and history.csv, then the
/// figures error_budget.svg, alpha_beta.svg and error.svg (the last two
/// with a finer 6-DOF run, whose failure is a note, as a figure's is).
fn write_case_files(
    cmp: &Comparison<'_>,
    summary: &CaseSummary,
    tmp: &Path,
    dir: &Path,
) -> Result<()> {
    write_data_files(cmp, summary, tmp)?;
    figure(tmp, dir, "error_budget.svg", || {
        plot::comparison::error_budget(summary)
    })?;
    match cmp.fine_run() {
        Ok(fine) => {
            figure(tmp, dir, "alpha_beta.svg", || {
                plot::comparison::alpha_beta(cmp, &fine)
            })?;
            figure(tmp, dir, "error.svg", || {
                plot::comparison::error(cmp, &fine)
            })?;
        }
        Err(e) => eprintln!(
            "tricyclic-compare: note: {}: alpha_beta.svg and error.svg not drawn: \
             the finer 6-DOF run they need failed: {e}",
            dir.display()
        ),
    }
    Ok(())
}

/// Compares one case and writes its directory.
fn run_one(
    path: &Path,
    out: &Path,
    method: Method,
    t_end: Option<f64>,
    dt: Option<f64>,
    seen: &mut BTreeMap<String, PathBuf>,
) -> Result<Compared> {
    let case = ValidCase::load(path)?;
    if let Some(first) = seen.insert(case.name().to_owned(), path.to_owned()) {
        bail!(
            "{}: name {:?} is also the name of {}; each case writes DIR/<name>/",
            path.display(),
            case.name(),
            first.display()
        );
    }
    let grid = case.grid_with(t_end, dt).map_err(in_file(path))?;
    let cmp = Comparison::sixdof(&case, method, grid).map_err(in_file(path))?;
    let dir = out.join(case.name());
    let summary = CaseSummary::new(&cmp, Some(cmp.fit()));
    write_dir_atomic(&dir, &RUN_FILES, |tmp| {
        write_case_files(&cmp, &summary, tmp, &dir)
    })
    .with_context(|| format!("{}: cannot write the results", dir.display()))?;
    Ok((summary, case.case().check.as_ref().map(|c| c.max_rel)))
}

/// `run`: compares each case, writes its directory, then `summary.csv`
/// (the rows of the cases compared now replace theirs in an existing file,
/// whose other rows are kept: [`batch::merged_rows`]) and `index.html` of
/// every case in it. A failing case is reported and the others go on.
pub(super) fn run(
    cases: &[PathBuf],
    out: &Path,
    method: Method,
    t_end: Option<f64>,
    dt: Option<f64>,
) -> Result<ExitCode> {
    let (_lock, outcome) = compare_all(cases, out, method, t_end, dt)?;
    let summaries: Vec<CaseSummary> = outcome.compared.iter().map(|(s, _)| s.clone()).collect();
    if summaries.is_empty() {
        // Nothing compared: summary.csv, if there is one, still holds
        // exactly what it held.
        return Ok(exit_code(outcome.failed.len()));
    }
    let csv = out.join("summary.csv");
    let existing = read_summary_csv(&csv)?;
    let rows = batch::merged_rows(existing.as_deref(), out, &summaries);
    // The page shows every case of summary.csv, then the files that failed.
    let mut entries: Vec<page::run::Entry> = rows
        .iter()
        .filter_map(|r| r.first())
        .map(|name| page::run::Entry::Case(name.clone()))
        .collect();
    entries.extend(
        outcome
            .failed
            .iter()
            .map(|(path, why)| page::run::Entry::Failed(path.clone(), why.clone())),
    );
    write_atomic(&csv, |w| Ok(batch::write_rows(rows.into_iter(), w)?))
        .with_context(|| format!("{}: cannot write", csv.display()))?;
    write_page(out, entries)?;
    Ok(exit_code(outcome.failed.len()))
}

/// Writes the folder's index.html: `entries`, then the folder's reference
/// comparisons ([`page::run::with_references`]).
fn write_page(out: &Path, entries: Vec<page::run::Entry>) -> Result<()> {
    page::run::write(out, PAGE_TITLE, &page::run::with_references(out, entries))
}

/// The title of a run folder's index.html.
const PAGE_TITLE: &str = "The tricyclic theory against the 6-DOF";

/// An existing summary.csv's text (None when there is none).
fn read_summary_csv(csv: &Path) -> Result<Option<String>> {
    if std::fs::symlink_metadata(csv).is_err() {
        return Ok(None);
    }
    let text = input::read_text(csv, input::DOCUMENT_MAX_BYTES, "a summary.csv")
        .with_context(|| format!("{}: cannot read", csv.display()))?;
    Ok(Some(text))
}

/// What [`compare_all`] did: the number of failures, the compared cases and
/// the case files that failed with why, in the order given.
struct Outcome {
    compared: Vec<Compared>,
    failed: Vec<(PathBuf, String)>,
    /// Each case file's place: `Ok(i)`, `compared[i]`, or `Err(i)`,
    /// `failed[i]`.
    order: Vec<Result<usize, usize>>,
}

impl Outcome {
    /// The rows of index.html, one per case file, in order.
    fn page_entries(&self) -> Vec<page::run::Entry> {
        self.order
            .iter()
            .map(|o| match *o {
                Ok(i) => page::run::Entry::Case(self.compared[i].0.case.clone()),
                Err(i) => {
                    page::run::Entry::Failed(self.failed[i].0.clone(), self.failed[i].1.clone())
                }
            })
            .collect()
    }

    /// The rows of the Markdown table, one per case file, in order.
    fn table_rows(&self) -> Vec<batch::TableRow<'_>> {
        self.order
            .iter()
            .map(|o| match *o {
                Ok(i) => batch::TableRow::Compared(&self.compared[i].0, self.compared[i].1),
                Err(i) => batch::TableRow::Failed(&self.failed[i].0, &self.failed[i].1),
            })
            .collect()
    }
}

/// Compares every case into `out`, holding its lock (which the caller
/// keeps while it writes the folder's summaries).
fn compare_all(
    cases: &[PathBuf],
    out: &Path,
    method: Method,
    t_end: Option<f64>,
    dt: Option<f64>,
) -> Result<(FolderLock, Outcome)> {
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create", out.display()))?;
    let lock = lock_folder(out, Busy::Wait, "a run")?;
    let mut compared = Vec::new();
    let mut failed = Vec::new();
    let mut order = Vec::new();
    let mut seen = BTreeMap::new();
    let stdout = std::io::stdout();
    for path in cases {
        let one = guarded(&path.display().to_string(), || {
            run_one(path, out, method, t_end, dt, &mut seen)
        });
        match one {
            Ok((summary, limit)) => {
                writeln!(stdout.lock(), "{}", summary.table())?;
                order.push(Ok(compared.len()));
                compared.push((summary, limit));
            }
            Err(e) => {
                eprintln!("tricyclic-compare: error: {e:#}");
                order.push(Err(failed.len()));
                failed.push((path.clone(), first_line(&e)));
            }
        }
    }
    Ok((
        lock,
        Outcome {
            compared,
            failed,
            order,
        },
    ))
}

/// Every `*.toml` in a directory, in name order.
fn case_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("{}: cannot read the case directory", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    if files.is_empty() {
        bail!("{}: no *.toml case files", dir.display());
    }
    Ok(files)
}

/// `run-all`, the main job: every case into `out`, `summary.csv` of exactly
/// these cases (a case that failed keeps its earlier row), the batch table
/// `summary.md`, the characteristic-motion figures, the page `index.html`
/// ([`page::run`]), and optionally the README's table.
pub(super) fn run_all(args: &RunAllArgs) -> Result<ExitCode> {
    let out = &args.out;
    let (_lock, outcome) = compare_all(&case_files(&args.cases)?, out, Method::Exact, None, None)?;
    let failures = outcome.failed.len();
    let summaries: Vec<CaseSummary> = outcome.compared.iter().map(|(s, _)| s.clone()).collect();
    let csv = out.join("summary.csv");
    // With every case compared, the file holds exactly these cases, in name
    // order (rows of cases no longer in the directory are stale); a case
    // that failed keeps its earlier row.
    let rows: Vec<Vec<String>> = if failures == 0 {
        summaries.iter().map(batch::row).collect()
    } else {
        let existing = read_summary_csv(&csv)?;
        batch::merged_rows(existing.as_deref(), out, &summaries)
    };
    write_atomic(&csv, |w| Ok(batch::write_rows(rows.into_iter(), w)?))
        .with_context(|| format!("{}: cannot write", csv.display()))?;
    let table = batch::markdown_table(&outcome.table_rows());
    write_text(&out.join("summary.md"), &table)?;
    plot::patterns::draw(&out.join("patterns"))?;
    write_page(out, outcome.page_entries())?;
    if let Some(readme) = &args.readme {
        let text = input::read_text(readme, input::DOCUMENT_MAX_BYTES, "a README")
            .with_context(|| format!("{}: cannot read", readme.display()))?;
        let Some(updated) = batch::replace_readme_table(&text, &table) else {
            bail!(
                "{}: no results-table markers ({})",
                readme.display(),
                batch::README_START
            );
        };
        write_text(readme, &updated)?;
    }
    Ok(exit_code(failures))
}

/// The one case of `cases`, and the history `file` as its reference.
pub(super) fn reference_case(
    cases: &[PathBuf],
    file: &Path,
    columns: &ColumnArgs,
) -> Result<(PathBuf, ValidCase, Reference)> {
    let [path] = cases else {
        bail!(
            "--reference compares one case with one history: give one case file, got {}",
            cases.len()
        );
    };
    let case = ValidCase::load(path)?;
    let history = History::read(file, &columns.columns(), Window::default())?;
    Ok((path.clone(), case, Reference::new(history)?))
}

/// `run --reference FILE`: the theory against that history, into
/// `DIR/<case name>/` (formats in [`crate::report::summary`] and
/// [`crate::report::history_csv`]), and the folder's index.html.
pub(super) fn run_reference(args: &RunArgs, file: &Path) -> Result<ExitCode> {
    if args.t_end.is_some() || args.dt.is_some() {
        bail!(
            "--t-end and --dt set the 6-DOF's grid: with --reference the history's own times are used"
        );
    }
    let (path, case, reference) = reference_case(&args.cases, file, &args.reference.columns)?;
    let rc = Comparison::reference(&case, reference, args.method).map_err(in_file(&path))?;
    let summary = CaseSummary::new(&rc, Some(rc.fit()));
    let dir = args.out.join(case.name());
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("{}: cannot create", args.out.display()))?;
    let _lock = lock_folder(&args.out, Busy::Wait, "run --reference")?;
    write_dir_atomic(&dir, &REFERENCE_FILES, |tmp| {
        write_data_files(&rc, &summary, tmp)?;
        figure(tmp, &dir, "alpha_beta.svg", || {
            plot::comparison::reference_alpha_beta(&rc)
        })
    })
    .with_context(|| format!("{}: cannot write the results", dir.display()))?;
    // The page: the cases of summary.csv, then this and the folder's other
    // reference comparisons.
    let existing = read_summary_csv(&args.out.join("summary.csv"))?;
    let entries = batch::merged_rows(existing.as_deref(), &args.out, &[])
        .iter()
        .filter_map(|r| r.first())
        .map(|name| page::run::Entry::Case(name.clone()))
        .collect();
    write_page(&args.out, entries)?;
    print!("{}", summary.table());
    Ok(ExitCode::SUCCESS)
}

/// The error's message without the file it names first (which the verdict
/// line gives already).
pub(super) fn first_line(e: &anyhow::Error) -> String {
    let text = format!("{e:#}");
    let line = text.lines().next().unwrap_or_default();
    line.split_once(": ")
        .map_or(line, |(_, rest)| rest)
        .to_owned()
}

/// `arms`: the arm diagram of one case at one time.
pub(super) fn arms(args: &ArmsArgs) -> Result<ExitCode> {
    let case = ValidCase::load(&args.case)?;
    let solution = case
        .solve(args.method)
        .map_err(|reason| CaseError::Theory { reason })
        .map_err(in_file(&args.case))?;
    if !(args.at.is_finite() && args.at >= 0.0) {
        bail!("--at must be a finite time >= 0, got {}", args.at);
    }
    let n = 400;
    let path: Vec<num_complex::Complex64> = (0..=n)
        .map(|k| solution.xi(args.at * k as f64 / n as f64))
        .collect();
    // The time in the default name as the messages write numbers (short,
    // exponent form far from 1), so that no name runs to hundreds of digits.
    let file = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(format!(
            "arms_{}_t{}.svg",
            case.name(),
            flight::Num(args.at)
        ))
    });
    let title = format!(
        "{}: arms at t = {} s ({})",
        case.name(),
        args.at,
        args.method
    );
    let svg = plot::diagrams::arms(&title, &solution, args.at, &path).with_context(|| {
        format!(
            "{}: the arm diagram at t = {} s",
            args.case.display(),
            args.at
        )
    })?;
    write_text(&file, &svg)?;
    println!("{}", file.display());
    Ok(ExitCode::SUCCESS)
}
