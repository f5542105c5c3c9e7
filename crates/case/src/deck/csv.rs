//! The CSV form of a deck (module docs of [`super`]): a header naming
//! `mach`, `alpha_deg` and coefficient columns, one row per grid pair in any
//! order, `#` comments; each error gives the line, where there is one.

use super::column_names;
use crate::history::quoted;
use flight::{DeckColumn, Num};
use std::collections::BTreeMap;

/// A deck read from CSV: the grid and the columns it gives.
#[derive(Debug)]
pub(super) struct CsvDeck {
    pub(crate) mach: Vec<f64>,
    pub(crate) alpha_deg: Vec<f64>,
    pub(crate) columns: Vec<(DeckColumn, Vec<Vec<f64>>)>,
    /// The line of each (Mach, angle) pair.
    pub(crate) lines: Vec<Vec<usize>>,
}

/// What is wrong with a deck file, and on which line where there is one.
pub(super) type CsvError = (Option<usize>, String);

/// One row of a deck file: its pair, its line and its coefficients.
struct CsvRow {
    mach: f64,
    alpha_deg: f64,
    line: usize,
    values: Vec<f64>,
}

/// Parses the CSV form (module docs): the deck and the line of each grid
/// pair, or the line (where there is one) and what is wrong.
pub(super) fn parse(text: &str) -> Result<CsvDeck, CsvError> {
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
        // The grid's own rules on each row, before the rows are matched
        // into a grid: a value beyond them would else read as a missing
        // pair of the grid it makes.
        for (name, value, rule) in [
            ("mach", m, flight::DeckRule::PositiveMach),
            ("alpha_deg", a, flight::DeckRule::AtMost90),
        ] {
            let broken = match rule {
                flight::DeckRule::PositiveMach => value <= 0.0,
                _ => value > 90.0,
            };
            if broken {
                return Err((
                    Some(line),
                    format!("column {name}: must be {}, got {}", rule, Num(value)),
                ));
            }
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<(CsvDeck, Vec<Vec<usize>>), CsvError> {
        super::parse(text).map(|d| {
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
