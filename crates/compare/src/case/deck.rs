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
        let data = parse_csv(&text).map_err(|(line, what)| CaseError::DeckFile {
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

/// `mach, alpha_deg, cm, ...`: every column a deck file may have.
fn column_names() -> String {
    DeckColumn::ALL.map(DeckColumn::name).join(", ")
}

/// A deck read from CSV: the grid and the columns it gives.
#[derive(Debug)]
struct CsvDeck {
    mach: Vec<f64>,
    alpha_deg: Vec<f64>,
    columns: Vec<(DeckColumn, Vec<Vec<f64>>)>,
    /// The line of each (Mach, angle) pair.
    lines: Vec<Vec<usize>>,
}

/// What is wrong with a deck file, and on which line where there is one.
type CsvError = (Option<usize>, String);

/// One row of a deck file: its pair, its line and its coefficients.
struct CsvRow {
    mach: f64,
    alpha_deg: f64,
    line: usize,
    values: Vec<f64>,
}

/// Parses the CSV form (module docs): the deck and the line of each grid
/// pair, or the line (where there is one) and what is wrong.
fn parse_csv(text: &str) -> Result<CsvDeck, CsvError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| (e.position().map(|p| p.line() as usize), e.to_string()))?
        .clone();
    if header.is_empty() || header.iter().all(str::is_empty) {
        return Err((
            None,
            format!(
                "empty: a deck file needs a header line naming its columns (mach, alpha_deg and any of {})",
                column_names()
            ),
        ));
    }
    // Which column of the row each name is.
    let (mut mach_at, mut alpha_at) = (None, None);
    let mut coefficients: Vec<(DeckColumn, usize)> = Vec::new();
    for (k, name) in header.iter().enumerate() {
        let slot = match name {
            "mach" => &mut mach_at,
            "alpha_deg" => &mut alpha_at,
            other => {
                let Some(column) = DeckColumn::from_name(other) else {
                    return Err((
                        Some(1),
                        format!(
                            "column `{other}` is not a deck column (mach, alpha_deg or one of {})",
                            column_names()
                        ),
                    ));
                };
                if coefficients.iter().any(|(c, _)| *c == column) {
                    return Err((Some(1), format!("column {other} is given twice")));
                }
                coefficients.push((column, k));
                continue;
            }
        };
        if slot.is_some() {
            return Err((Some(1), format!("column {name} is given twice")));
        }
        *slot = Some(k);
    }
    let (Some(mach_at), Some(alpha_at)) = (mach_at, alpha_at) else {
        let missing = if mach_at.is_none() {
            "mach"
        } else {
            "alpha_deg"
        };
        return Err((
            Some(1),
            format!(
                "no column {missing}: a deck file has columns mach, alpha_deg and the coefficients"
            ),
        ));
    };
    if coefficients.is_empty() {
        return Err((
            Some(1),
            format!("no coefficient column: give any of {}", column_names()),
        ));
    }
    let header_line = reader.position().line() as usize;
    // (mach, alpha) -> (line, values in `coefficients` order), keyed by the
    // bits of the two numbers (finite, so the bits order nothing but are
    // unique per value; -0 is refused with the rest below 0 by the deck's
    // rules, or equals 0 as the first angle).
    let mut rows: Vec<CsvRow> = Vec::new();
    let mut seen: BTreeMap<(u64, u64), usize> = BTreeMap::new();
    for record in reader.records() {
        let record =
            record.map_err(|e| (e.position().map(|p| p.line() as usize), e.to_string()))?;
        let line = record.position().map_or(header_line, |p| p.line() as usize);
        if record.len() != header.len() {
            return Err((
                Some(line),
                format!(
                    "{} fields, but the header names {}",
                    record.len(),
                    header.len()
                ),
            ));
        }
        let cell = |k: usize| -> Result<f64, CsvError> {
            let name = &header[k];
            let text = &record[k];
            match text.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                Ok(x) => Err((
                    Some(line),
                    format!("column {name}: must be finite, got {}", Num(x)),
                )),
                Err(_) if text.is_empty() => Err((
                    Some(line),
                    format!("column {name}: empty; every cell of a deck is a number"),
                )),
                Err(_) => Err((
                    Some(line),
                    format!("column {name}: `{}` is not a number", quoted(text)),
                )),
            }
        };
        let (m, a) = (cell(mach_at)?, cell(alpha_at)?);
        let values = coefficients
            .iter()
            .map(|&(_, k)| cell(k))
            .collect::<Result<Vec<_>, _>>()?;
        let key = (normal(m).to_bits(), normal(a).to_bits());
        if let Some(first) = seen.insert(key, line) {
            return Err((
                Some(line),
                format!(
                    "repeats mach {}, alpha_deg {} of line {first}: each pair is given once",
                    Num(m),
                    Num(a)
                ),
            ));
        }
        rows.push(CsvRow {
            mach: m,
            alpha_deg: a,
            line,
            values,
        });
    }
    let distinct = |pick: fn(&CsvRow) -> f64| {
        let mut v: Vec<f64> = rows.iter().map(pick).map(normal).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let mach = distinct(|r| r.mach);
    let alpha_deg = distinct(|r| r.alpha_deg);
    if rows.is_empty() {
        return Err((
            None,
            "no rows: a deck needs one row per (mach, alpha_deg) pair".to_owned(),
        ));
    }
    let index = |grid: &[f64], x: f64| {
        // Every value of the rows is in its grid.
        grid.binary_search_by(|g| g.total_cmp(&normal(x)))
            .expect("a row's value is in the grid it made")
    };
    let (n_m, n_a) = (mach.len(), alpha_deg.len());
    let mut lines = vec![vec![0usize; n_a]; n_m];
    let mut columns: Vec<(DeckColumn, Vec<Vec<f64>>)> = coefficients
        .iter()
        .map(|&(c, _)| (c, vec![vec![f64::NAN; n_a]; n_m]))
        .collect();
    for row in &rows {
        let (i, j) = (index(&mach, row.mach), index(&alpha_deg, row.alpha_deg));
        lines[i][j] = row.line;
        for ((_, grid), v) in columns.iter_mut().zip(&row.values) {
            grid[i][j] = *v;
        }
    }
    if rows.len() != n_m * n_a {
        // The first pair of the grid with no row.
        let (i, j) = (0..n_m)
            .flat_map(|i| (0..n_a).map(move |j| (i, j)))
            .find(|&(i, j)| lines[i][j] == 0)
            .expect("fewer rows than pairs leaves a pair without one");
        return Err((
            None,
            format!(
                "no row for mach {}, alpha_deg {}: the rows must cover every pair of the file's {n_m} Mach numbers and {n_a} angles ({} rows, {} given)",
                Num(mach[i]),
                Num(alpha_deg[j]),
                n_m * n_a,
                rows.len()
            ),
        ));
    }
    Ok(CsvDeck {
        mach,
        alpha_deg,
        columns,
        lines,
    })
}

/// -0 as 0, so that the two are one grid value.
fn normal(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x }
}

/// A cell as an error quotes it: at most 40 characters.
fn quoted(text: &str) -> String {
    if text.chars().count() <= 40 {
        text.to_owned()
    } else {
        let head: String = text.chars().take(40).collect();
        format!("{head}... ({} characters)", text.chars().count())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<(CsvDeck, Vec<Vec<usize>>), CsvError> {
        parse_csv(text).map(|d| {
            let lines = d.lines.clone();
            (d, lines)
        })
    }

    #[test]
    fn rows_in_any_order_make_the_grid() {
        let (d, lines) = parse(
            "# provenance\nmach,alpha_deg,cm,c_axial\n2.5,0,0,0.3\n2.0,5,-2.6,0.41\n2.0,0,0,0.4\n2.5,5,-2.4,0.31\n",
        )
        .expect("a valid deck");
        assert_eq!(d.mach, [2.0, 2.5]);
        assert_eq!(d.alpha_deg, [0.0, 5.0]);
        assert_eq!(d.columns[0].0, DeckColumn::Cm);
        assert_eq!(d.columns[0].1, [[0.0, -2.6], [0.0, -2.4]]);
        assert_eq!(d.columns[1].1, [[0.4, 0.41], [0.3, 0.31]]);
        assert_eq!(lines, [[5, 4], [3, 6]]);
    }

    #[test]
    fn a_missing_pair_a_duplicate_and_a_bad_cell_name_where() {
        let missing = parse("mach,alpha_deg,cm\n2,0,0\n2,5,-1\n3,0,0\n").unwrap_err();
        assert!(
            missing.1.contains("no row for mach 3, alpha_deg 5"),
            "{missing:?}"
        );
        let twice = parse("mach,alpha_deg,cm\n2,0,0\n2,5,-1\n2,5,-1\n").unwrap_err();
        assert_eq!(twice.0, Some(4));
        assert!(
            twice.1.contains("repeats mach 2, alpha_deg 5 of line 3"),
            "{twice:?}"
        );
        let bad = parse("mach,alpha_deg,cm\n2,0,0\n2,5,abc\n").unwrap_err();
        assert_eq!(
            bad,
            (Some(3), "column cm: `abc` is not a number".to_owned())
        );
        let inf = parse("mach,alpha_deg,cm\n2,0,0\n2,5,inf\n").unwrap_err();
        assert_eq!(inf.0, Some(3));
        assert!(inf.1.contains("column cm: must be finite"), "{inf:?}");
        let unknown = parse("mach,alpha_deg,cm_magus\n2,0,0\n").unwrap_err();
        assert!(
            unknown.1.contains("`cm_magus` is not a deck column"),
            "{unknown:?}"
        );
        let no_mach = parse("alpha_deg,cm\n0,0\n").unwrap_err();
        assert!(no_mach.1.contains("no column mach"), "{no_mach:?}");
    }
}
