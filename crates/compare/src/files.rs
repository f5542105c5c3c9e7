//! The files the tool writes, each named once: its file name and, for a
//! figure, the caption its page gives it. The commands write them by these
//! names (each file by one writer, in the command that owns it), the pages
//! find and caption them by these names, and the documented format tables
//! are held to them (tests/it/readme_formats.rs).
//!
//! | type | files |
//! |---|---|
//! | [`CaseFile`] | a compared case's folder `DIR/<case name>/` (`run`, `run-all`) |
//! | [`TheoryFile`] | `theory --out DIR`: `DIR/<case name>/` |
//! | [`FitFile`] | `fit --out DIR` |
//! | [`IdentifyFile`] | `identify --out DIR` (with a figure `flight-K.svg` per flight) |
//! | [`FolderFile`] | an output folder `DIR/` (`run`, `run-all`, and `sweep` and `identify` into the same folder) |
//! | [`SweepOutput`] | a sweep's folder |

/// What a case's theory was compared with: its alpha-beta figure draws the
/// two differently.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Against {
    /// The 6-DOF's run of the case.
    Sixdof,
    /// An external history (`run --reference`).
    Reference,
}

/// A file of a compared case's folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseFile {
    /// `summary.json`: the comparison.
    Summary,
    /// `history.csv`: both angles and every method's error on the grid.
    History,
    /// `alpha_beta.svg`: alpha against beta (the report's Figures 5 and 6).
    AlphaBeta,
    /// `error.svg`: every method's error against time.
    Error,
    /// `error_budget.svg`: the error budget.
    ErrorBudget,
    /// `amplitude_plane.svg`: the amplitude plane (the quasi-linear step
    /// only).
    AmplitudePlane,
    /// `arms.svg`: the arm sizes against time (the quasi-linear step only).
    Arms,
    /// `index.html`: the case's page (written with its folder's index).
    Page,
}

impl CaseFile {
    /// What `run` writes against the 6-DOF, in the order it writes them:
    /// the data first (a figure never costs them), then the figures.
    pub const SIXDOF: [CaseFile; 7] = [
        CaseFile::Summary,
        CaseFile::History,
        CaseFile::ErrorBudget,
        CaseFile::AlphaBeta,
        CaseFile::Error,
        CaseFile::AmplitudePlane,
        CaseFile::Arms,
    ];

    /// What `run --reference` writes, in order.
    pub const REFERENCE: [CaseFile; 3] =
        [CaseFile::Summary, CaseFile::History, CaseFile::AlphaBeta];

    /// The files of a comparison against `against`, in the order written.
    pub(crate) fn written(against: Against) -> &'static [CaseFile] {
        match against {
            Against::Sixdof => &Self::SIXDOF,
            Against::Reference => &Self::REFERENCE,
        }
    }

    /// The file name.
    pub const fn name(self) -> &'static str {
        match self {
            CaseFile::Summary => "summary.json",
            CaseFile::History => "history.csv",
            CaseFile::AlphaBeta => "alpha_beta.svg",
            CaseFile::Error => "error.svg",
            CaseFile::ErrorBudget => "error_budget.svg",
            CaseFile::AmplitudePlane => "amplitude_plane.svg",
            CaseFile::Arms => "arms.svg",
            CaseFile::Page => "index.html",
        }
    }

    /// What the figure shows, for a comparison against `against` (none for
    /// a data file).
    pub(crate) fn caption(self, against: Against) -> Option<&'static str> {
        Some(match (self, against) {
            (CaseFile::Summary | CaseFile::History | CaseFile::Page, _) => return None,
            (CaseFile::AlphaBeta, Against::Sixdof) => {
                "alpha against beta: the theory at the grid's points (markers) and the 6-DOF (line), the report's Figures 5 and 6"
            }
            (CaseFile::AlphaBeta, Against::Reference) => {
                "alpha against beta: the theory (line) and the reference history (markers)"
            }
            (CaseFile::Error, _) => {
                "the distance between the theory's and the 6-DOF's angles over time, in percent of the 6-DOF's peak angle, every method, with the case's agreement"
            }
            (CaseFile::ErrorBudget, _) => {
                "the error budget: rel_max as each term the report left out is added, with the case's agreement"
            }
            (CaseFile::AmplitudePlane, _) => {
                "the amplitude plane, K2 against K1: the theory's path, the 6-DOF's arms from windowed fits, the equilibria with their stability and flow lines of the amplitude equations"
            }
            (CaseFile::Arms, _) => {
                "the arms' sizes against time: the theory's K1, K2 and envelope K1 + K2, |K1 - K2|, the 6-DOF's total angle and its windowed fits' arms"
            }
        })
    }
}

/// A file of `theory --out DIR` in `DIR/<case name>/`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TheoryFile {
    /// `theory.json`: as `theory --json`.
    Json,
    /// `theory.csv`: as `theory --csv`.
    Csv,
}

impl TheoryFile {
    /// Every file, in the order written.
    pub(crate) const ALL: [TheoryFile; 2] = [TheoryFile::Json, TheoryFile::Csv];

    /// The file name.
    pub const fn name(self) -> &'static str {
        match self {
            TheoryFile::Json => "theory.json",
            TheoryFile::Csv => "theory.csv",
        }
    }
}

/// A file of `fit --out DIR`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitFile {
    /// `fit.json`: as `fit --json`.
    Json,
    /// `fit.csv`: data, fit and residual on the data's times.
    Csv,
    /// `fit.svg`: the fit and its residuals.
    Svg,
}

impl FitFile {
    /// The file name.
    pub const fn name(self) -> &'static str {
        match self {
            FitFile::Json => "fit.json",
            FitFile::Csv => "fit.csv",
            FitFile::Svg => "fit.svg",
        }
    }

    /// What the figure shows (none for a data file).
    pub(crate) fn caption(self) -> Option<&'static str> {
        match self {
            FitFile::Json | FitFile::Csv => None,
            FitFile::Svg => Some("the tricyclic motion fitted to the history, with its residuals"),
        }
    }
}

/// A file of `identify --out DIR`, besides each flight's figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IdentifyFile {
    /// `identify.json`: as `identify --json`.
    Json,
    /// `identify.csv`: each flight's data and curves.
    Csv,
}

impl IdentifyFile {
    /// The file name.
    pub const fn name(self) -> &'static str {
        match self {
            IdentifyFile::Json => "identify.json",
            IdentifyFile::Csv => "identify.csv",
        }
    }
}

/// The figures a case folder may hold, in the order its page shows them
/// (then any other figure, by name), with their captions for a comparison
/// against `against`: the comparison's, and a fit's (`fit --out` into the
/// case's folder).
pub(crate) fn case_figures(against: Against) -> [(&'static str, &'static str); 6] {
    let of = |f: CaseFile| (f.name(), f.caption(against).unwrap_or_default());
    [
        of(CaseFile::AlphaBeta),
        of(CaseFile::Error),
        of(CaseFile::ErrorBudget),
        of(CaseFile::AmplitudePlane),
        of(CaseFile::Arms),
        (
            FitFile::Svg.name(),
            FitFile::Svg.caption().unwrap_or_default(),
        ),
    ]
}

/// A file of a run's folder `DIR/`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FolderFile {
    /// `summary.csv`: one row per case.
    SummaryCsv,
    /// `summary.md`: the results table (`run-all`).
    SummaryMd,
    /// `index.html`: the folder's page.
    Page,
    /// `patterns/`: the characteristic-motion figures (`run-all`).
    Patterns,
    /// `sweep.html`: the page of the sweep whose files are in the folder,
    /// where the folder holds more than the sweep (else it is `index.html`).
    SweepPage,
    /// `identify.html`: the page of the identification whose files are in
    /// the folder, where the folder holds more than it (else `index.html`).
    IdentifyPage,
    /// `peers/`: the 6-DOF against other 6-DOFs flying the same flights,
    /// written by their cross-checks (`tools/peers/`), not by `run-all`;
    /// the page links its Markdown tables where the folder has it.
    Peers,
}

impl FolderFile {
    /// The file (or folder) name.
    pub const fn name(self) -> &'static str {
        match self {
            FolderFile::SummaryCsv => "summary.csv",
            FolderFile::SummaryMd => "summary.md",
            FolderFile::Page => "index.html",
            FolderFile::Patterns => "patterns",
            FolderFile::SweepPage => "sweep.html",
            FolderFile::IdentifyPage => "identify.html",
            FolderFile::Peers => "peers",
        }
    }
}

/// A file of a sweep's folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepOutput {
    /// `points.csv`: one row per point, in point order.
    Points,
    /// `points.journal.csv`: the rows as points finish (while the sweep runs).
    Journal,
    /// `sweep.json`: the sweep's name, fingerprint, shard, axes and columns.
    Info,
    /// `index.html`: the sweep's page.
    Page,
    /// `rel_max_map.svg`.
    RelMaxMap,
    /// `rel_max_map_quasi_linear.svg`.
    RelMaxMapQuasiLinear,
    /// `rel_max.svg`.
    RelMax,
    /// `max_abs_deg.svg`.
    MaxAbsDeg,
    /// `rms_deg.svg`.
    RmsDeg,
    /// `rel_max_quasi_linear.svg`.
    RelMaxQuasiLinear,
    /// `fit_coefficients.svg`.
    FitCoefficients,
    /// `rel_max_vs_coefficient_change.svg`.
    RelMaxVsCoefficientChange,
}

impl SweepOutput {
    /// The figures, in the order the sweep's page shows them.
    pub(crate) const FIGURES: [SweepOutput; 8] = [
        SweepOutput::RelMaxMap,
        SweepOutput::RelMaxMapQuasiLinear,
        SweepOutput::RelMax,
        SweepOutput::MaxAbsDeg,
        SweepOutput::RmsDeg,
        SweepOutput::RelMaxQuasiLinear,
        SweepOutput::FitCoefficients,
        SweepOutput::RelMaxVsCoefficientChange,
    ];

    /// The data files the sweep's page links to, in its order.
    pub(crate) const DATA: [SweepOutput; 2] = [SweepOutput::Points, SweepOutput::Info];

    /// The file name.
    pub const fn name(self) -> &'static str {
        match self {
            SweepOutput::Points => "points.csv",
            SweepOutput::Journal => "points.journal.csv",
            SweepOutput::Info => "sweep.json",
            SweepOutput::Page => "index.html",
            SweepOutput::RelMaxMap => "rel_max_map.svg",
            SweepOutput::RelMaxMapQuasiLinear => "rel_max_map_quasi_linear.svg",
            SweepOutput::RelMax => "rel_max.svg",
            SweepOutput::MaxAbsDeg => "max_abs_deg.svg",
            SweepOutput::RmsDeg => "rms_deg.svg",
            SweepOutput::RelMaxQuasiLinear => "rel_max_quasi_linear.svg",
            SweepOutput::FitCoefficients => "fit_coefficients.svg",
            SweepOutput::RelMaxVsCoefficientChange => "rel_max_vs_coefficient_change.svg",
        }
    }

    /// What the figure shows (none for a data file or the page).
    pub(crate) fn caption(self) -> Option<&'static str> {
        Some(match self {
            SweepOutput::Points | SweepOutput::Journal | SweepOutput::Info | SweepOutput::Page => {
                return None;
            }
            SweepOutput::RelMaxMap => {
                "heat map of the method's rel_max over the two axes, with the contour at the case's agreement (the report's 1.5 % unless its [check] says otherwise) and failed points crossed"
            }
            SweepOutput::RelMaxMapQuasiLinear => {
                "heat map of the quasi-linear extended theory's rel_max over the two axes"
            }
            SweepOutput::RelMax => {
                "rel_max against the axis (logarithmic, percent of the peak angle), with the case's agreement and failed points marked on the axis"
            }
            SweepOutput::MaxAbsDeg => "the largest angle error against the axis",
            SweepOutput::RmsDeg => "the rms angle error against the axis",
            SweepOutput::RelMaxQuasiLinear => {
                "the linear and the quasi-linear extended theory's rel_max against the axis"
            }
            SweepOutput::FitCoefficients => {
                "the effective Cm_alpha and Cm_q + Cm_alphadot fitted to the 6-DOF, relative to the case's"
            }
            SweepOutput::RelMaxVsCoefficientChange => {
                "rel_max against the coefficients' relative change per nutation period, both in percent"
            }
        })
    }
}
