//! The command line: every subcommand's arguments, with the help text that
//! `--help` prints.

// The doc comments are also `--help` text, where `[check]` is a TOML table
// and `<case name>` a placeholder, not a link or an HTML tag.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

use crate::sweep;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use tricyclic::Method;

/// The tricyclic theory of a rolling missile's angular motion, on case files.
///
/// The theory (H. R. Vaughn, "A Detailed Development of the Tricyclic Theory",
/// Sandia Laboratories SC-M-67-2933, 1968) writes the complex angle of attack
/// xi = beta + i alpha of a rolling, slightly asymmetric missile as three
/// rotating arms: nutation K1, precession K2 and trim K3.
#[derive(Debug, Parser)]
#[command(name = "tricyclic-compare", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Debug, Subcommand)]
pub(crate) enum Command {
    /// Solve case files in closed form: roots, arms, stability, motion class.
    #[command(after_help = THEORY_EXAMPLES)]
    Theory(TheoryArgs),
    /// Run case files through the nonlinear rigid-body 6-DOF.
    #[command(after_help = SIXDOF_EXAMPLES)]
    Sixdof(SixdofArgs),
    /// Compare theory and 6-DOF on case files: errors, figures, batch report.
    #[command(after_help = RUN_EXAMPLES)]
    Run(RunArgs),
    /// Compare every case in a directory (default cases/) into results/: the main job.
    #[command(after_help = RUN_ALL_HELP)]
    RunAll(RunAllArgs),
    /// Check each case's error against the limits in its [check] table.
    Check(CheckArgs),
    /// Fit the tricyclic motion to an angle history and recover the coefficients.
    #[command(after_help = FIT_HELP)]
    Fit(FitArgs),
    /// Identify coefficients from several flights at once by fitting the 6-DOF.
    #[command(after_help = IDENTIFY_HELP)]
    Identify(IdentifyArgs),
    /// Draw the report's characteristic-motion families (its Figures 10 and 11).
    Patterns(PatternsArgs),
    /// Draw the arm diagram of a case at one time (the report's Figure 9).
    Arms(ArmsArgs),
    /// Run a parameter sweep: where the theory holds (parallel, resumable, shardable).
    #[command(after_help = SWEEP_HELP)]
    Sweep(SweepArgs),
    /// Combine the output directories of a sharded sweep into one points.csv.
    Merge(MergeArgs),
}

const IDENTIFY_HELP: &str = "\
A fit file names the coefficients every flight shares, by dotted case path
(deck cells by index, aero.deck.cm_magnus[0][12]; the terms a case adds to a
deck column, aero.deck.add.cm_magnus[1]), and the flights, each a case file
and its measured history:

  name = \"range-cubic\"
  free = [\"aero.cm_alpha\", \"aero.cm_alpha3\", \"aero.cm_q_plus_alphadot\"]

  [[flight]]
  case = \"cases/x.toml\"             # relative to the fit file
  history = \"data/shot1.csv\"
  set = { \"flight.speed\" = 2800.0 }  # optional: this flight's case values
  free_initial = [\"alpha_deg\", \"beta_deg\", \"alpha_dot_deg_s\", \"beta_dot_deg_s\"]
                                     # the default; \"spin_rad_s\", \"speed\" and
                                     # \"flight_path_deg\" may be added
  angles = \"body\"                   # optional: which angle columns, if several
  sigma = { angles_deg = 0.02, position = 0.01 }   # optional, else estimated

A history's header says what it holds: t_s (from launch) and alpha_deg,
beta_deg (the non-rolling aerodynamic angles), xi_alpha_deg, xi_beta_deg
(the total-angle form) or theta_deg, psi_deg (the body axis's pitch and yaw
in the inertial axes, as a spark range reports them), and optionally x, y,
z (the position, the case's length unit); any cell may be empty.

The 6-DOF, read in each history's own form, is fitted to every measured
value of every flight, each channel weighted by its noise, by Gauss-Newton
with Levenberg-Marquardt damping (sensitivities by central differences of
runs along the iterate's own steps), first on each flight's early part; it
starts from the median of the flights' linear-theory fits where they give a
coefficient (a flight whose fit fails is left out and named), else from the
case. The report gives each value with its standard error, each flight's
fitted initial state, residuals and noise, the correlations, the condition
number, and each flight's linear fit beside it; unknowns the flights cannot
determine or separate are named in warnings. Exit code 1 when the
iteration does not converge (the last iterate is reported).

Examples:
  tricyclic-compare identify cases/reference/vaughn1968_appendix_a_fit.toml
  tricyclic-compare identify fits/range.toml --json
  tricyclic-compare identify cases/range/shell_fit.toml --out results/identify/range-shell";

const SWEEP_HELP: &str = "\
A sweep file names a base case and axes, each setting one case field by its
dotted path (initial.alpha_deg, aero.cm_alpha3, flight.spin_rad_s,
sixdof.angle_law, ...) over values = [...], linspace = [start, stop, num],
logspace = [start, stop, num], random = [low, high] or latin = [low, high]
(with [sampling] num and seed). The points are the product of the axes.
An axis in rad/s may add per = \"omega1\": the figures then draw it over the
base case's nutation frequency w1 (a spin as p/w1, roll resonance at 1).

Writes DIR/points.csv (one row per point, in point order), DIR/sweep.json and,
for a whole sweep, the figures and DIR/index.html, a page of where the theory
holds over the sweep (the share of points, the boundary in words), its axes,
figures and failed points with why (open it in a browser). Into a folder that
holds more (a run's cases, an identification), the sweep's page is
DIR/sweep.html and DIR/index.html lists them all. Rows are journaled as points
finish: after a crash or kill, rerun with --resume to run only the missing
points.

Examples:
  tricyclic-compare sweep sweeps/small_angle.toml
  tricyclic-compare sweep sweeps/envelope.toml --threads 2 --out /tmp/env
  tricyclic-compare sweep big.toml --shard 3/16 --out shards/3
  tricyclic-compare merge shards/* --out big";

#[derive(Debug, Args)]
pub(crate) struct SweepArgs {
    /// The sweep file (TOML).
    #[arg(value_name = "SWEEP.toml")]
    pub(crate) sweep: PathBuf,

    /// Output directory [default: results/sweeps/<sweep name>].
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,

    /// Worker threads, 1 to 256 [default: one per core].
    #[arg(long, value_name = "N")]
    pub(crate) threads: Option<usize>,

    /// Run only the points whose index is K modulo N (0 <= K < N).
    #[arg(long, value_name = "K/N")]
    pub(crate) shard: Option<sweep::Shard>,

    /// Finish an interrupted sweep: run only the points not yet journaled.
    #[arg(long)]
    pub(crate) resume: bool,
}

#[derive(Debug, Args)]
pub(crate) struct MergeArgs {
    /// Shard output directories.
    #[arg(required = true, value_name = "DIR")]
    pub(crate) dirs: Vec<PathBuf>,

    /// Output directory of the merged sweep.
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
}

const RUN_ALL_HELP: &str = "\
Writes DIR/<case name>/ for every case (as run does), DIR/summary.csv of
exactly these cases, DIR/summary.md (the results table), DIR/patterns/ (the
report's Figures 10 and 11), DIR/index.html and DIR/<case name>/index.html:
whether the report's theory holds for each case at the agreement the report
claims (1.5 % of the peak angle; [check] agreement_percent), which term of
the error budget it takes where not, whether the extended theory holds, and
apart from them the regression verdict against each case's [check] limits;
then each case's own page with its budget, roots, arms, warnings and
figures. Open results/index.html in a browser.

Examples:
  tricyclic-compare run-all
  tricyclic-compare run-all --cases my-cases --out /tmp/mine
  tricyclic-compare run-all --readme README.md";
const RUN_EXAMPLES: &str = "\
For each case, writes DIR/<case name>/:
  history.csv     theory and 6-DOF angles and the error of every method on the grid
  summary.json    the theory report, 6-DOF step statistics, error metrics per method
  alpha_beta.svg  alpha against beta: theory markers, 6-DOF line (Figures 5 and 6)
  error.svg       |xi_theory - xi_6dof| against time, one line per method
  error_budget.svg  rel_max as each term the report left out is added
and DIR/summary.csv, one row per case, and DIR/index.html, one page of every
case in the folder (and its sweeps and identifications): whether the theory
holds for each, and the regression verdict against its [check] limits, each
row leading to the case's page DIR/<case name>/index.html (open it in a
browser). The error is measured as in the report:
rel_max = max |xi_theory - xi_6dof| / max |xi_6dof| over the grid.

With --reference FILE.csv the theory is compared with that history instead
of the 6-DOF, on the history's own times, with the same metrics (summary.json,
history.csv and alpha_beta.svg; no summary.csv row; on DIR/index.html with
the folder's other cases).

Examples:
  tricyclic-compare run cases/vaughn1968_tricyclic.toml --out /tmp/tri
  tricyclic-compare run cases/*.toml --method vaughn-simplified --t-end 3
  tricyclic-compare run cases/vaughn1968_epicyclic.toml --method epicyclic \\
      --reference cases/reference/vaughn1968_appendix_a_theory.csv --out /tmp/appendix-a";

#[derive(Debug, Args)]
pub(crate) struct RunArgs {
    /// Case files (TOML).
    #[arg(required = true, value_name = "CASE.toml")]
    pub(crate) cases: Vec<PathBuf>,

    /// Output directory.
    #[arg(long, default_value = "results", value_name = "DIR")]
    pub(crate) out: PathBuf,

    /// The theory method whose error is `error` in summary.json.
    #[arg(long, short, default_value = "exact", value_name = "M")]
    pub(crate) method: Method,

    /// End of the time grid in seconds [default: the case's run.t_end_s].
    #[arg(long, value_name = "S")]
    pub(crate) t_end: Option<f64>,

    /// Spacing of the time grid in seconds [default: the case's run.dt_s].
    #[arg(long, value_name = "S")]
    pub(crate) dt: Option<f64>,

    #[command(flatten)]
    pub(crate) reference: ReferenceArgs,
}

#[derive(Debug, Args)]
pub(crate) struct RunAllArgs {
    /// Directory of case files; every *.toml in it is run, in name order.
    #[arg(long, default_value = "cases", value_name = "DIR")]
    pub(crate) cases: PathBuf,

    /// Output directory.
    #[arg(long, default_value = "results", value_name = "DIR")]
    pub(crate) out: PathBuf,

    /// Also replace the results table between the markers in this README.
    #[arg(long, value_name = "FILE")]
    pub(crate) readme: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub(crate) struct CheckArgs {
    /// Case files (TOML), each with a [check] table.
    #[arg(required = true, value_name = "CASE.toml")]
    pub(crate) cases: Vec<PathBuf>,

    /// The method the [check] table's top-level limits apply to.
    #[arg(long, short, default_value = "exact", value_name = "M")]
    pub(crate) method: Method,

    /// With --reference, the [check.reference] limits are checked against
    /// that history instead.
    #[command(flatten)]
    pub(crate) reference: ReferenceArgs,
}

const FIT_HELP: &str = "\
Fits xi(t) = K1 e^{m1 t} + K2 e^{m2 t} + K3 e^{ipt} + K0 (xi = beta + i alpha)
to the history by nonlinear least squares (variable projection: the arms are
solved in closed form, the four root parameters iterated by
Levenberg-Marquardt), starting from the case's own roots, or from the data's
frequencies when those fit badly. Then reads the report's (73)-(75)
backwards: m1 + m2 and m1 m2 give Cm_alpha, Cm_q + Cm_alphadot and
Cm_pbeta; Im(m1 + m2) is checked against the case's p Ix/I; K3 gives
Cm_delta delta and phi_delta; K0 the path's turn rate G. Every value comes
with its standard error; the case's own values are shown beside it.

The history is a CSV with a header (lines starting with # are comments):
time in s and alpha, beta in deg in the non-rolling frame. Times need not
be uniform; an empty alpha or beta cell means that angle is missing there.
Without --history the case's own 6-DOF history on its grid is fitted.

Writes with --out DIR: fit.json (as --json), fit.csv (data, fit and
residual on the data's times) and fit.svg (alpha against beta: data as
markers, fit as a line; and the residual against time).

Examples:
  tricyclic-compare fit cases/vaughn1968_tricyclic_3s.toml
  tricyclic-compare fit cases/vaughn1968_tricyclic_3s.toml --history range.csv --json
  tricyclic-compare fit case.toml --history h.csv --t-column time --alpha-column a --beta-column b
  tricyclic-compare fit case.toml --history h.csv --t-start 0.2 --fit-spin --no-repose --out fit/
  tricyclic-compare fit case.toml --history spark_range.csv --angles body";

/// The angles a history holds (`fit --angles`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum AnglesArg {
    Aerodynamic,
    Total,
    Body,
}

impl AnglesArg {
    /// As the history reader names it.
    pub(crate) fn form(self) -> case::history::AngleForm {
        match self {
            AnglesArg::Aerodynamic => case::history::AngleForm::Aerodynamic,
            AnglesArg::Total => case::history::AngleForm::Total,
            AnglesArg::Body => case::history::AngleForm::Body,
        }
    }
}

/// The columns of an angle history CSV.
#[derive(Debug, Args)]
pub(crate) struct ColumnArgs {
    /// The history's time column (s).
    #[arg(long, default_value = "t_s", value_name = "NAME")]
    pub(crate) t_column: String,

    /// The history's alpha column (deg).
    #[arg(long, default_value = "alpha_deg", value_name = "NAME")]
    pub(crate) alpha_column: String,

    /// The history's beta column (deg).
    #[arg(long, default_value = "beta_deg", value_name = "NAME")]
    pub(crate) beta_column: String,
}

impl ColumnArgs {
    /// As the history reader takes them.
    pub(crate) fn columns(&self) -> case::history::Columns {
        case::history::Columns {
            t: self.t_column.clone(),
            alpha: self.alpha_column.clone(),
            beta: self.beta_column.clone(),
        }
    }
}

/// An external history to compare the theory with instead of the 6-DOF.
#[derive(Debug, Args)]
pub(crate) struct ReferenceArgs {
    /// Compare the theory with this angle history (CSV: t_s, alpha_deg,
    /// beta_deg, as for `fit`) instead of the 6-DOF, on its own times; one
    /// case only.
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) reference: Option<PathBuf>,

    #[command(flatten)]
    pub(crate) columns: ColumnArgs,
}

#[derive(Debug, Args)]
pub(crate) struct FitArgs {
    /// Case file (TOML): the body, flight condition and starting roots.
    #[arg(value_name = "CASE.toml")]
    pub(crate) case: PathBuf,

    /// The angle history (CSV) [default: the case's 6-DOF history].
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) history: Option<PathBuf>,

    #[command(flatten)]
    pub(crate) columns: ColumnArgs,

    /// Read the history's angles in this form, by its column names:
    /// aerodynamic (alpha_deg, beta_deg), total (xi_alpha_deg,
    /// xi_beta_deg: the theory's own form) or body (theta_deg, psi_deg: the
    /// body axis's pitch and yaw in the inertial axes, as a spark range
    /// gives them, reduced against the case's point-mass flight path)
    /// [default: the --alpha-column and --beta-column].
    #[arg(long, value_enum, value_name = "FORM", conflicts_with_all = ["alpha_column", "beta_column"])]
    pub(crate) angles: Option<AnglesArg>,

    /// Fit only from this time (s).
    #[arg(long, value_name = "S")]
    pub(crate) t_start: Option<f64>,

    /// Fit only up to this time (s).
    #[arg(long, value_name = "S")]
    pub(crate) t_end: Option<f64>,

    /// Fit the spin p too, instead of holding the case's.
    #[arg(long)]
    pub(crate) fit_spin: bool,

    /// Leave out the trim arm K3 e^{ipt}.
    #[arg(long)]
    pub(crate) no_trim: bool,

    /// Leave out the constant arm K0 (the yaw of repose).
    #[arg(long)]
    pub(crate) no_repose: bool,

    /// The model to invert: vaughn1968, or extended (with the case's forces
    /// turning the path, L; docs/model.md §17).
    #[arg(long, default_value = "vaughn1968", value_name = "MODEL")]
    pub(crate) model: tricyclic::budget::Model,

    /// Print the report as one JSON object instead of the table.
    #[arg(long)]
    pub(crate) json: bool,

    /// Also write DIR/fit.json, DIR/fit.csv and DIR/fit.svg.
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub(crate) struct IdentifyArgs {
    /// The fit file (TOML): free coefficients and [[flight]] tables.
    #[arg(value_name = "FIT.toml")]
    pub(crate) fit: PathBuf,

    /// Print the report as one JSON object instead of the table.
    #[arg(long)]
    pub(crate) json: bool,

    /// Also write DIR/identify.json, DIR/identify.csv, DIR/flight-K.svg and the page DIR/index.html (DIR/identify.html where the folder holds more).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,

    /// The most Gauss-Newton iterations.
    #[arg(long, default_value_t = 50, value_name = "N")]
    pub(crate) max_iterations: usize,
}

#[derive(Debug, Args)]
pub(crate) struct PatternsArgs {
    /// Output directory for figure10_zero_roll.svg and figure11_rolling.svg.
    #[arg(long, default_value = "results/patterns", value_name = "DIR")]
    pub(crate) out: PathBuf,
}

#[derive(Debug, Args)]
pub(crate) struct ArmsArgs {
    /// Case file (TOML).
    #[arg(value_name = "CASE.toml")]
    pub(crate) case: PathBuf,

    /// The time of the diagram (s).
    #[arg(long, value_name = "T")]
    pub(crate) at: f64,

    /// Form of the solution.
    #[arg(long, short, default_value = "exact", value_name = "M")]
    pub(crate) method: Method,

    /// Output file [default: arms_<case name>_t<T>.svg].
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

const SIXDOF_EXAMPLES: &str = "\
The 6-DOF integrates the full Euler equations with the complete inertia tensor,
nonlinear aerodynamics, gravity and constant or atmospheric dynamic pressure,
as set by the case's [vehicle], [aero], [flight] and [sixdof] tables. Output
angles are in the non-rolling (aeroballistic) frame.

Examples:
  tricyclic-compare sixdof cases/vaughn1968_tricyclic.toml
  tricyclic-compare sixdof cases/vaughn1968_tricyclic.toml --t-end 3 --csv tri.csv
  tricyclic-compare sixdof cases/*.toml --json

The case-file format is described in docs/reference/case-file.md.";

#[derive(Debug, Args)]
pub(crate) struct SixdofArgs {
    #[command(flatten)]
    pub(crate) common: CaseArgs,
}

const THEORY_EXAMPLES: &str = "\
Methods (report equation numbers):
  exact              exact roots and arms: (78), (83), (88), (89)
  vaughn-full        Vaughn's roots (129), (130) in the exact arms: (123)-(128)
  vaughn-simplified  Vaughn's roots, damping dropped in the arms: (131)-(136)
  epicyclic          as vaughn-simplified without the trim arm: (137)-(140)

Examples:
  tricyclic-compare theory cases/vaughn1968_tricyclic.toml
  tricyclic-compare theory cases/vaughn1968_tricyclic.toml --method vaughn-simplified --json
  tricyclic-compare theory cases/vaughn1968_epicyclic.toml --t-end 3 --dt 0.01 --csv epi.csv
  tricyclic-compare theory cases/*.toml --out /tmp/theory

The case-file format is described in docs/reference/case-file.md.";

/// What every per-case command takes: the cases, the grid, the output form.
#[derive(Debug, Args)]
pub(crate) struct CaseArgs {
    /// Case files (TOML).
    #[arg(required = true, value_name = "CASE.toml")]
    pub(crate) cases: Vec<PathBuf>,

    /// End of the time grid in seconds [default: the case's run.t_end_s].
    #[arg(long, value_name = "S")]
    pub(crate) t_end: Option<f64>,

    /// Spacing of the time grid in seconds [default: the case's run.dt_s].
    #[arg(long, value_name = "S")]
    pub(crate) dt: Option<f64>,

    /// Write the time history to FILE (columns in docs/reference/outputs.md); one case only.
    #[arg(long, value_name = "FILE")]
    pub(crate) csv: Option<PathBuf>,

    /// Print one JSON object per case (one per line) instead of the table.
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Debug, Args)]
pub(crate) struct TheoryArgs {
    #[command(flatten)]
    pub(crate) common: CaseArgs,

    /// Form of the solution: exact, vaughn-full, vaughn-simplified or epicyclic.
    #[arg(long, short, default_value = "exact", value_name = "M")]
    pub(crate) method: Method,

    /// The theory: vaughn1968 (the report's) or extended (with gravity, the
    /// forces and the coefficients along the flight; docs/model.md §17, §18).
    #[arg(long, default_value = "vaughn1968", value_name = "MODEL")]
    pub(crate) model: tricyclic::budget::Model,

    /// Also write DIR/<case name>/theory.json and theory.csv for each case.
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
}
