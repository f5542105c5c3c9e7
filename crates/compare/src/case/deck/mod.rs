//! `[aero.deck]`: coefficients against the Mach number and the total angle
//! (docs/model.md §11.3), given inline or read from a CSV file, and the
//! rules between the deck and the rest of `[aero]`.
//!
//! ```toml
//! [aero.deck]
//! mach = [2.0, 2.5, 3.0]                  # strictly increasing, > 0, at least 1
//! alpha_deg = [0.0, 5.0, 10.0, 20.0]      # from 0, strictly increasing, at most 90
//! cm = [[0.0, -2.6, -5.8, -14.7],         # one row per Mach number,
//!       [0.0, -2.4, -5.4, -13.9],         # one value per angle
//!       [0.0, -2.2, -5.0, -13.1]]
//! c_axial = [[0.35, 0.36, 0.40, 0.52], [0.31, 0.32, 0.36, 0.47], [0.28, 0.29, 0.33, 0.43]]
//! # or, in place of mach, alpha_deg and the columns:
//! # file = "decks/rocket.csv"             # relative to the case file
//! [aero.deck.scale]                       # optional: a factor per column (default 1)
//! cm = 1.1
//! ```
//!
//! # The CSV form
//!
//! A header row naming the columns `mach`, `alpha_deg` and any of the
//! coefficient names (`cm`, `cn`, `cm_q_plus_alphadot`, `cm_magnus`,
//! `c_axial`, `cl_p`, `cl_delta`, `cm_delta`), in any order; then one row
//! per (mach, alpha_deg) pair of the full grid, in any order; lines starting
//! with `#` are comments (for provenance). The Mach numbers and angles of
//! the grid are the distinct values of those columns. Every pair must occur
//! exactly once and every cell must be a finite number: an error names the
//! file, the line, the column and the rule. The file's values are those of
//! the inline form, number for number, so the two forms give the same
//! results to the byte.
//!
//! # Scale factors
//!
//! `[aero.deck.scale]` multiplies every value of a column by its factor:
//! a sweep varies a tabulated coefficient by its path, e.g.
//! `aero.deck.scale.cm`, without rewriting the table.

mod csv;

use super::CaseError;
use flight::{Deck, DeckColumn, DeckData, Num};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The largest deck file read: 16 MiB (a deck of 20 Mach numbers, 40
/// angles and every column is about 60 KiB).
pub const DECK_MAX_BYTES: u64 = 16 << 20;

/// `[aero.deck]` as a case file writes it (module docs).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeckSection {
    /// A CSV file holding the deck, relative to the case file, in place of
    /// the inline lists.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// The Mach numbers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mach: Option<Vec<f64>>,
    /// The total angles (deg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<Vec<f64>>,
    /// Cm rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm: Option<Vec<Vec<f64>>>,
    /// CN rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cn: Option<Vec<Vec<f64>>>,
    /// Cm_q + Cm_alphadot rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_q_plus_alphadot: Option<Vec<Vec<f64>>>,
    /// Magnus moment rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_magnus: Option<Vec<Vec<f64>>>,
    /// C_A rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_axial: Option<Vec<Vec<f64>>>,
    /// Cl_p rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cl_p: Option<Vec<Vec<f64>>>,
    /// Cl_delta rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cl_delta: Option<Vec<Vec<f64>>>,
    /// Cm_delta rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_delta: Option<Vec<Vec<f64>>>,
    /// A factor per column (`[aero.deck.scale]`, default 1).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub scale: BTreeMap<String, f64>,
    /// Where a file's values came from, for errors (set when the file is
    /// read).
    #[serde(skip)]
    pub(crate) source: Option<DeckSource>,
}

/// The CSV file a deck was read from, and the line of each grid value.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct DeckSource {
    /// The file, as found from the case file.
    pub path: PathBuf,
    /// The line of (Mach row, angle) pair: `lines[row][index]`.
    pub lines: Vec<Vec<usize>>,
}

/// The field of a deck column in a case file.
pub(crate) fn column_field(column: DeckColumn) -> &'static str {
    match column {
        DeckColumn::Cm => "aero.deck.cm",
        DeckColumn::Cn => "aero.deck.cn",
        DeckColumn::CmQPlusAlphadot => "aero.deck.cm_q_plus_alphadot",
        DeckColumn::CmMagnus => "aero.deck.cm_magnus",
        DeckColumn::CAxial => "aero.deck.c_axial",
        DeckColumn::ClP => "aero.deck.cl_p",
        DeckColumn::ClDelta => "aero.deck.cl_delta",
        DeckColumn::CmDelta => "aero.deck.cm_delta",
    }
}

impl DeckSection {
    /// The rows given for `column`.
    pub fn rows(&self, column: DeckColumn) -> Option<&Vec<Vec<f64>>> {
        match column {
            DeckColumn::Cm => self.cm.as_ref(),
            DeckColumn::Cn => self.cn.as_ref(),
            DeckColumn::CmQPlusAlphadot => self.cm_q_plus_alphadot.as_ref(),
            DeckColumn::CmMagnus => self.cm_magnus.as_ref(),
            DeckColumn::CAxial => self.c_axial.as_ref(),
            DeckColumn::ClP => self.cl_p.as_ref(),
            DeckColumn::ClDelta => self.cl_delta.as_ref(),
            DeckColumn::CmDelta => self.cm_delta.as_ref(),
        }
    }

    fn rows_mut(&mut self, column: DeckColumn) -> &mut Option<Vec<Vec<f64>>> {
        match column {
            DeckColumn::Cm => &mut self.cm,
            DeckColumn::Cn => &mut self.cn,
            DeckColumn::CmQPlusAlphadot => &mut self.cm_q_plus_alphadot,
            DeckColumn::CmMagnus => &mut self.cm_magnus,
            DeckColumn::CAxial => &mut self.c_axial,
            DeckColumn::ClP => &mut self.cl_p,
            DeckColumn::ClDelta => &mut self.cl_delta,
            DeckColumn::CmDelta => &mut self.cm_delta,
        }
    }

    /// Whether the deck gives `column`.
    pub fn has(&self, column: DeckColumn) -> bool {
        self.rows(column).is_some()
    }

    /// The largest size of a column's values, scaled (0 without it).
    pub fn max_abs(&self, column: DeckColumn) -> f64 {
        let factor = self.factor(column).abs();
        self.rows(column).map_or(0.0, |rows| {
            rows.iter()
                .flatten()
                .fold(0.0_f64, |m, x| m.max((x * factor).abs()))
        })
    }

    /// The column's scale factor (1 unless `[aero.deck.scale]` gives one).
    fn factor(&self, column: DeckColumn) -> f64 {
        self.scale.get(column.name()).copied().unwrap_or(1.0)
    }

    /// Reads the deck's file, if it names one, into the inline lists, with
    /// the file found relative to `case_dir`. A deck given both ways, or a
    /// file that breaks a rule of the CSV form, is an error naming the file,
    /// the line and the column.
    pub fn read_file(&mut self, case_dir: &Path) -> Result<(), CaseError> {
        let Some(file) = self.file.clone() else {
            return Ok(());
        };
        if let Some(inline) = self.inline_field() {
            return Err(CaseError::Parse {
                message: format!(
                    "aero.deck.file and aero.deck.{inline}: give the deck inline or from a file, not both"
                ),
            });
        }
        let path = case_dir.join(&file);
        let text = crate::input::read_text(&path, DECK_MAX_BYTES, "a deck file").map_err(|e| {
            CaseError::DeckFile {
                path: path.clone(),
                line: match &e {
                    crate::input::InputError::NotUtf8(n) => Some(n.line),
                    _ => None,
                },
                what: format!("cannot read the deck: {e}"),
            }
        })?;
        let data = csv::parse(&text).map_err(|(line, what)| CaseError::DeckFile {
            path: path.clone(),
            line,
            what,
        })?;
        self.mach = Some(data.mach);
        self.alpha_deg = Some(data.alpha_deg);
        for (column, rows) in data.columns {
            *self.rows_mut(column) = Some(rows);
        }
        self.file = None;
        self.source = Some(DeckSource {
            path,
            lines: data.lines,
        });
        Ok(())
    }

    /// The first inline list given, if any.
    fn inline_field(&self) -> Option<&'static str> {
        if self.mach.is_some() {
            return Some("mach");
        }
        if self.alpha_deg.is_some() {
            return Some("alpha_deg");
        }
        DeckColumn::ALL
            .into_iter()
            .find(|&c| self.has(c))
            .map(DeckColumn::name)
    }

    /// The deck, with its scale factors applied, or the rule it breaks,
    /// named by its field (`aero.deck.cm[1][2]`) or, for a deck read from a
    /// file, by the file's line and column.
    pub fn deck(&self) -> Result<Deck, CaseError> {
        for (name, &factor) in &self.scale {
            let field = format!("aero.deck.scale.{name}");
            let Some(column) = DeckColumn::from_name(name) else {
                return Err(CaseError::Parse {
                    message: format!(
                        "{field}: `{name}` is not a deck column (one of {})",
                        column_names()
                    ),
                });
            };
            if !self.has(column) {
                return Err(CaseError::Parse {
                    message: format!("{field}: the deck has no {name} column to scale"),
                });
            }
            if !factor.is_finite() {
                return Err(CaseError::Invalid {
                    field,
                    rule: "finite".to_owned(),
                    value: Num(factor).to_string(),
                });
            }
        }
        let (Some(mach), Some(alpha_deg)) = (&self.mach, &self.alpha_deg) else {
            let missing = if self.mach.is_none() {
                "aero.deck.mach"
            } else {
                "aero.deck.alpha_deg"
            };
            return Err(CaseError::Invalid {
                field: missing.to_owned(),
                rule: "given (or aero.deck.file)".to_owned(),
                value: "nothing".to_owned(),
            });
        };
        let mut data = DeckData {
            mach: mach.clone(),
            alpha_deg: alpha_deg.clone(),
            ..DeckData::default()
        };
        for column in DeckColumn::ALL {
            let factor = self.factor(column);
            let rows = self.rows(column).map(|rows| {
                rows.iter()
                    .map(|r| {
                        r.iter()
                            .map(|x| if factor == 1.0 { *x } else { x * factor })
                            .collect()
                    })
                    .collect()
            });
            match column {
                DeckColumn::Cm => data.cm = rows,
                DeckColumn::Cn => data.cn = rows,
                DeckColumn::CmQPlusAlphadot => data.cm_q_plus_alphadot = rows,
                DeckColumn::CmMagnus => data.cm_magnus = rows,
                DeckColumn::CAxial => data.c_axial = rows,
                DeckColumn::ClP => data.cl_p = rows,
                DeckColumn::ClDelta => data.cl_delta = rows,
                DeckColumn::CmDelta => data.cm_delta = rows,
            }
        }
        Deck::try_from(data).map_err(|e| self.deck_error(e))
    }

    /// A deck rule broken, as a case error: by field inline, by line and
    /// column for a file.
    fn deck_error(&self, e: flight::DeckError) -> CaseError {
        let value = match e.rule {
            flight::DeckRule::MinMach
            | flight::DeckRule::MinAngles
            | flight::DeckRule::Rows
            | flight::DeckRule::RowLength => format!("{} values", Num(e.value)),
            _ => Num(e.value).to_string(),
        };
        if let Some(source) = &self.source {
            let line_of = |r: usize, i: usize| source.lines.get(r).and_then(|l| l.get(i)).copied();
            let line = match (e.list, e.row, e.index) {
                (_, Some(r), Some(i)) => line_of(r, i),
                // A Mach number or angle of the grid: its first row.
                ("mach", None, Some(r)) => line_of(r, 0),
                ("alpha_deg", None, Some(i)) => line_of(0, i),
                _ => None,
            };
            let at = match (e.row, e.index, &self.mach, &self.alpha_deg) {
                (Some(r), Some(i), Some(m), Some(a)) if r < m.len() && i < a.len() => {
                    format!(" (at mach {}, alpha_deg {})", Num(m[r]), Num(a[i]))
                }
                _ => String::new(),
            };
            return CaseError::DeckFile {
                path: source.path.clone(),
                line,
                what: format!("column {}: must be {}, got {value}{at}", e.list, e.rule),
            };
        }
        let field = format!(
            "aero.deck.{}{}{}",
            e.list,
            e.row.map_or(String::new(), |r| format!("[{r}]")),
            e.index.map_or(String::new(), |i| format!("[{i}]"))
        );
        CaseError::Invalid {
            field,
            rule: e.rule.phrase().to_owned(),
            value,
        }
    }
}

/// `cm, cn, ...`: every coefficient column a deck may have.
fn column_names() -> String {
    DeckColumn::ALL.map(DeckColumn::name).join(", ")
}
