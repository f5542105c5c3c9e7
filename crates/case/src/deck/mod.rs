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
//! [aero.deck.add]                         # optional: a polynomial in alpha_t (rad) added
//! cm_magnus = [-0.05, 40.0]               # -0.05 alpha_t + 40 alpha_t^3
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
//! # Scale factors and added polynomials
//!
//! `[aero.deck.scale]` multiplies every value of a column by its factor:
//! a sweep varies a tabulated coefficient by its path, e.g.
//! `aero.deck.scale.cm`, without rewriting the table. `[aero.deck.add]`
//! adds a polynomial in the total angle (rad) to a column, odd powers for
//! `cm`, `cn` and `cm_magnus` (a_0 alpha_t + a_1 alpha_t^3 + ...), even ones
//! for the others (a_0 + a_1 alpha_t^2 + ...): the column is its scale times
//! its table plus the polynomial, at every angle (beyond the table's last
//! too); a column the deck does not tabulate is its polynomial alone. Each
//! term is a number field (`aero.deck.add.cm_magnus[1]`), so that a fit can
//! free the cubic part of a column apart from its linear part.

mod csv;

use crate::CaseError;
use flight::{Deck, DeckColumn, DeckData, Num};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The largest deck file read: 16 MiB (a deck of 20 Mach numbers, 40
/// angles and every column is about 60 KiB).
pub(crate) const DECK_MAX_BYTES: u64 = 16 << 20;

/// `[aero.deck]` as a case file writes it (module docs): the grid and
/// columns of [`DeckData`] (empty lists where not given), or a file to read
/// them from, and the scale factors.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DeckSection {
    /// A CSV file holding the deck, relative to the case file, in place of
    /// the inline lists.
    pub(crate) file: Option<String>,
    /// The inline lists (`mach`, `alpha_deg` and the columns), or those
    /// read from the file.
    pub data: DeckData,
    /// A factor per column (`[aero.deck.scale]`, default 1).
    pub(crate) scale: BTreeMap<String, f64>,
    /// Where a file's values came from, for errors (set when the file is
    /// read).
    pub(crate) source: Option<DeckSource>,
}

/// The keys of `[aero.deck]` beside [`DeckData`]'s.
#[derive(Serialize)]
struct Written<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    file: &'a Option<String>,
    #[serde(flatten)]
    data: &'a DeckData,
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    scale: &'a BTreeMap<String, f64>,
}

impl Serialize for DeckSection {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Written {
            file: &self.file,
            data: &self.data,
            scale: &self.scale,
        }
        .serialize(s)
    }
}

/// `file` and `scale` are taken from the table and the rest is read as
/// [`DeckData`], which refuses unknown keys (serde's `deny_unknown_fields`
/// does not combine with `flatten`, hence this by hand).
impl<'de> Deserialize<'de> for DeckSection {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let mut table = toml::Table::deserialize(d)?;
        let file = match table.remove("file") {
            Some(toml::Value::String(f)) => Some(f),
            Some(other) => {
                return Err(D::Error::custom(format!(
                    "file: expected a file name in quotes, got {}",
                    other.type_str()
                )));
            }
            None => None,
        };
        // Each value that does not fit is named by its field
        // (`aero.deck.cm[1][2]`), which the error's line is found by: the
        // parser's own span is the whole table's.
        let field_of = |under: &str, e: &serde_path_to_error::Error<toml::de::Error>| {
            let path = e.path().to_string();
            if path == "." || path.is_empty() {
                under.to_owned()
            } else if path.starts_with('[') {
                format!("{under}{path}")
            } else {
                format!("{under}.{path}")
            }
        };
        let scale = match table.remove("scale") {
            Some(v) => serde_path_to_error::deserialize(v).map_err(|e| {
                let field = field_of("aero.deck.scale", &e);
                D::Error::custom(format!("{field}: {}", e.inner().message()))
            })?,
            None => BTreeMap::new(),
        };
        let data = serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(
            |e: serde_path_to_error::Error<toml::de::Error>| {
                let m = e.inner().message();
                // The keys taken above are keys of the table too.
                if m.starts_with("unknown field") {
                    D::Error::custom(format!("{m}, `file`, `scale`"))
                } else {
                    D::Error::custom(format!("{}: {m}", field_of("aero.deck", &e)))
                }
            },
        )?;
        Ok(Self {
            file,
            data,
            scale,
            source: None,
        })
    }
}

/// The CSV file a deck was read from, and the line of each grid value.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct DeckSource {
    /// The file, as found from the case file.
    pub(crate) path: PathBuf,
    /// The line of (Mach row, angle) pair: `lines[row][index]`.
    pub(crate) lines: Vec<Vec<usize>>,
}

/// The fields of a deck column scaled by `[aero.deck.scale]`: the column
/// and its factor, `aero.deck.cm and aero.deck.scale.cm`, which a quantity
/// made of the column comes from.
pub(crate) fn scaled_column_field(column: DeckColumn) -> &'static str {
    match column {
        DeckColumn::Cm => "aero.deck.cm and aero.deck.scale.cm",
        DeckColumn::Cn => "aero.deck.cn and aero.deck.scale.cn",
        DeckColumn::CmQPlusAlphadot => {
            "aero.deck.cm_q_plus_alphadot and aero.deck.scale.cm_q_plus_alphadot"
        }
        DeckColumn::CmMagnus => "aero.deck.cm_magnus and aero.deck.scale.cm_magnus",
        DeckColumn::CAxial => "aero.deck.c_axial and aero.deck.scale.c_axial",
        DeckColumn::ClP => "aero.deck.cl_p and aero.deck.scale.cl_p",
        DeckColumn::ClDelta => "aero.deck.cl_delta and aero.deck.scale.cl_delta",
        DeckColumn::CmDelta => "aero.deck.cm_delta and aero.deck.scale.cm_delta",
    }
}

impl DeckSection {
    /// The field a quantity made of `column` comes from: the column, and
    /// its scale factor where `[aero.deck.scale]` gives one other than 1.
    pub(crate) fn field_of(&self, column: DeckColumn) -> &'static str {
        if self.factor(column) != 1.0 {
            scaled_column_field(column)
        } else {
            column_field(column)
        }
    }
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
    pub(crate) fn rows(&self, column: DeckColumn) -> Option<&Vec<Vec<f64>>> {
        self.data.rows(column)
    }

    /// Whether the deck gives `column`.
    pub(crate) fn has(&self, column: DeckColumn) -> bool {
        self.rows(column).is_some()
    }

    /// The largest size of a column's values, scaled (0 without it).
    pub(crate) fn max_abs(&self, column: DeckColumn) -> f64 {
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
    pub(crate) fn read_file(&mut self, case_dir: &Path) -> Result<(), CaseError> {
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
        self.data.mach = data.mach;
        self.data.alpha_deg = data.alpha_deg;
        for (column, rows) in data.columns {
            *self.data.rows_mut(column) = Some(rows);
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
        if !self.data.mach.is_empty() {
            return Some("mach");
        }
        if !self.data.alpha_deg.is_empty() {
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
    pub(crate) fn deck(&self) -> Result<Deck, CaseError> {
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
        if self.data.mach.is_empty() || self.data.alpha_deg.is_empty() {
            let missing = if self.data.mach.is_empty() {
                "aero.deck.mach"
            } else {
                "aero.deck.alpha_deg"
            };
            return Err(CaseError::Invalid {
                field: missing.to_owned(),
                rule: "given (or aero.deck.file)".to_owned(),
                value: "nothing".to_owned(),
            });
        }
        let mut data = self.data.clone();
        for column in DeckColumn::ALL {
            let factor = self.factor(column);
            let Some(rows) = data.rows_mut(column).as_mut().filter(|_| factor != 1.0) else {
                continue;
            };
            for (r, row) in rows.iter_mut().enumerate() {
                for (i, x) in row.iter_mut().enumerate() {
                    let scaled = *x * factor;
                    // A finite cell made infinite is the factor's fault,
                    // not the cell's.
                    if x.is_finite() && !scaled.is_finite() {
                        let (m, a) = (&self.data.mach, &self.data.alpha_deg);
                        let at = match (m.get(r), a.get(i)) {
                            (Some(m), Some(a)) => {
                                format!(" (at mach {}, alpha_deg {})", Num(*m), Num(*a))
                            }
                            _ => String::new(),
                        };
                        return Err(CaseError::Invalid {
                            field: format!("aero.deck.scale.{}", column.name()),
                            rule: format!(
                                "small enough that every scaled value is finite: it takes the deck's {} value {}{at} beyond the range of a double",
                                column.name(),
                                Num(*x)
                            ),
                            value: Num(factor).to_string(),
                        });
                    }
                    *x = scaled;
                }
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
        // A polynomial is the case file's own, even with the table from a
        // file.
        if let Some(source) = self.source.as_ref().filter(|_| !e.list.starts_with("add.")) {
            let line_of = |r: usize, i: usize| source.lines.get(r).and_then(|l| l.get(i)).copied();
            let line = match (e.list, e.row, e.index) {
                (_, Some(r), Some(i)) => line_of(r, i),
                // A Mach number or angle of the grid: its first row.
                ("mach", None, Some(r)) => line_of(r, 0),
                ("alpha_deg", None, Some(i)) => line_of(0, i),
                _ => None,
            };
            let (m, a) = (&self.data.mach, &self.data.alpha_deg);
            let at = match (e.row, e.index) {
                (Some(r), Some(i)) if r < m.len() && i < a.len() => {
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
