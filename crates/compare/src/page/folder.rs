//! What a run's folder holds, as its page shows it: each case's
//! `summary.json`, read back into the parts the page shows (the keys the
//! README documents; the others are ignored), and the files beside it.
//! Nothing here trusts the folder: a summary.json that cannot be read, is
//! not one the tool wrote, or is another case's, is a reason shown on the
//! page, never a failure of the command.

use super::{Verdict, files_in, folders_in};
use case::input;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The parts of `summary.json` the page shows (README, Output).
#[derive(Debug, Clone, Deserialize)]
pub(super) struct Summary {
    pub(super) case: String,
    #[serde(default)]
    pub(super) description: String,
    pub(super) method: String,
    #[serde(default)]
    pub(super) reference: Option<String>,
    pub(super) theory: Theory,
    #[serde(default)]
    pub(super) sixdof: Option<Steps>,
    pub(super) error_by_method: BTreeMap<String, MethodError>,
    pub(super) error_extended: MethodError,
    #[serde(default)]
    pub(super) error_budget: Vec<BudgetEntry>,
    #[serde(default)]
    pub(super) warnings: Vec<String>,
    #[serde(default)]
    pub(super) check: Option<Check>,
    #[serde(default)]
    pub(super) fit: Option<Fit>,
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct Theory {
    pub(super) equations: String,
    pub(super) classification: Classification,
    pub(super) lambda1_per_s: Option<f64>,
    pub(super) lambda2_per_s: Option<f64>,
    pub(super) omega1_rad_s: Option<f64>,
    pub(super) omega2_rad_s: Option<f64>,
    pub(super) p_rad_s: Option<f64>,
    pub(super) s_g: Option<f64>,
    pub(super) s_d: Option<f64>,
    pub(super) tau: Option<f64>,
    #[serde(default)]
    pub(super) arms: BTreeMap<String, Arm>,
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct Classification {
    pub(super) shape: String,
    pub(super) trend: String,
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct Arm {
    pub(super) magnitude_deg: Option<f64>,
    pub(super) phase_deg: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct Steps {
    pub(super) accepted_steps: u64,
    pub(super) rejected_steps: u64,
    pub(super) rhs_evals: u64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub(super) enum MethodError {
    Metrics {
        rel_max: Option<f64>,
        max_abs_deg: Option<f64>,
        rms_deg: Option<f64>,
        t_at_max_s: Option<f64>,
    },
    NotApplicable {
        error: String,
    },
}

impl MethodError {
    pub(super) fn rel_max(&self) -> Option<f64> {
        match self {
            Self::Metrics { rel_max, .. } => *rel_max,
            Self::NotApplicable { .. } => None,
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct BudgetEntry {
    pub(super) step: String,
    pub(super) rel_max: Option<f64>,
    #[serde(default)]
    pub(super) max_abs_deg: Option<f64>,
    #[serde(default)]
    pub(super) rms_deg: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct Check {
    pub(super) pass: bool,
    pub(super) method: String,
    pub(super) max_rel: Option<f64>,
    pub(super) max_abs_deg: Option<f64>,
    pub(super) verdicts: Vec<CheckLine>,
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct CheckLine {
    pub(super) pass: bool,
    pub(super) line: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub(super) enum Fit {
    Fitted {
        coefficients: BTreeMap<String, Option<Coefficient>>,
        #[serde(default)]
        residual_rms_deg: Option<f64>,
    },
    Failed {
        error: String,
    },
}

#[derive(Debug, Clone, Deserialize)]
pub(super) struct Coefficient {
    pub(super) value: Option<f64>,
    pub(super) se: Option<f64>,
    pub(super) case: Option<f64>,
}

/// The figures a case folder may hold, in the page's order, with what each
/// shows (its caption; its alt text adds the case's name).
pub(super) const FIGURES: [(&str, &str); 4] = [
    (
        "alpha_beta.svg",
        "alpha against beta: the theory at the grid's points (markers) and the 6-DOF (line), the report's Figures 5 and 6",
    ),
    (
        "error.svg",
        "the distance between the theory's and the 6-DOF's angles over time, every method",
    ),
    (
        "error_budget.svg",
        "the error budget: rel_max as each term the report left out is added",
    ),
    (
        "fit.svg",
        "the tricyclic motion fitted to the history, with its residuals",
    ),
];

/// A case as the page shows it: its summary (or why it cannot be read) and
/// the files of its folder.
pub(super) struct Shown {
    pub(super) name: String,
    pub(super) summary: std::result::Result<Summary, String>,
    /// The SVG files, in [`FIGURES`] order then by name.
    pub(super) figures: Vec<String>,
    /// The other files, by name.
    pub(super) files: Vec<String>,
}

impl Shown {
    pub(super) fn read(dir: &Path, name: &str) -> Self {
        let folder = dir.join(name);
        let file = folder.join("summary.json");
        let summary = input::read_text(&file, input::DOCUMENT_MAX_BYTES, "a summary.json")
            .map_err(|e| e.to_string())
            .and_then(|text| {
                serde_json::from_str::<Summary>(&text)
                    .map_err(|e| format!("summary.json is not a summary the tool wrote: {e}"))
            })
            .and_then(|s| {
                if s.case == name {
                    Ok(s)
                } else {
                    Err(format!(
                        "summary.json is of the case {:?}, not of its folder's",
                        s.case
                    ))
                }
            });
        let all = files_in(&folder);
        let mut figures: Vec<String> = FIGURES
            .iter()
            .map(|(f, _)| (*f).to_owned())
            .filter(|f| all.contains(f))
            .collect();
        figures.extend(
            all.iter()
                .filter(|f| f.ends_with(".svg") && !figures.contains(f))
                .cloned()
                .collect::<Vec<_>>(),
        );
        let files = all.into_iter().filter(|f| !f.ends_with(".svg")).collect();
        Self {
            name: name.to_owned(),
            summary,
            figures,
            files,
        }
    }

    pub(super) fn verdict(&self) -> Verdict {
        match &self.summary {
            Ok(s) => match &s.check {
                Some(c) if c.pass => Verdict::Pass,
                Some(_) => Verdict::Fail,
                None => Verdict::Unchecked,
            },
            Err(_) => Verdict::NotCompared,
        }
    }
}

/// The case folders of `dir` that hold a comparison against a reference
/// history (`run --reference`), by name: they have no row in summary.csv,
/// and the page lists them after its rows.
pub(crate) fn reference_cases(dir: &Path) -> Vec<String> {
    folders_in(dir)
        .into_iter()
        .filter(|name| {
            matches!(
                Shown::read(dir, name).summary,
                Ok(Summary {
                    reference: Some(_),
                    ..
                })
            )
        })
        .collect()
}
