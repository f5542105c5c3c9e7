//! The one reader of the history formats (the parent's module docs): a
//! CSV's header and its rows of wanted cells, every cell checked, each
//! error naming the file, the line and the column.

use super::{HistoryError, quoted};
use std::path::Path;

/// The header's name of the column that byte `at` of `text` lies in (by
/// the commas before it on its line), or `field N` when the header does not
/// name it.
fn column_at(text: &[u8], at: usize) -> String {
    let line_start = text[..at]
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let field = text[line_start..at].iter().filter(|&&b| b == b',').count();
    let header = text
        .split(|&b| b == b'\n')
        .find(|l| !l.starts_with(b"#") && !l.is_empty());
    header
        .and_then(|h| std::str::from_utf8(h).ok())
        .and_then(|h| h.split(',').nth(field))
        .map(|name| name.trim().to_owned())
        .filter(|_| line_start > 0)
        .unwrap_or_else(|| format!("field {}", field + 1))
}

/// A column a history is read for.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Wanted<'a> {
    /// Its name in the header.
    pub(crate) name: &'a str,
    /// The option that names it (for the error of a missing column), or
    /// what to do instead.
    pub(crate) option: &'static str,
    /// Whether the header must have it (else its cells are all empty).
    pub(crate) required: bool,
    /// The largest size of a value, and the rule's words.
    pub(crate) limit: (f64, &'static str),
}

impl<'a> Wanted<'a> {
    /// An angle column (deg) the header must have.
    pub(crate) fn angle(name: &'a str, option: &'static str) -> Self {
        Self {
            name,
            option,
            required: true,
            limit: (1e6, "an angle of at most 1e6 deg in size"),
        }
    }
}

/// One data row: its line, its time and its wanted cells (`None`: empty,
/// or a column the header lacks).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Row {
    pub(crate) line: u64,
    pub(crate) t_s: f64,
    pub(crate) values: Vec<Option<f64>>,
}

/// A history's header and its rows of wanted cells, every cell checked:
/// the one reader of the history formats (module docs).
#[derive(Debug, Clone)]
pub(crate) struct Table {
    pub(crate) header: Vec<String>,
    /// The header's line.
    pub(crate) header_line: u64,
    pub(crate) rows: Vec<Row>,
}

impl Table {
    /// Whether the header has column `name`.
    pub(crate) fn has(&self, name: &str) -> bool {
        self.header.iter().any(|h| h == name)
    }

    /// Reads `text` (named `path` in errors): the time column `time` (its
    /// name and option) and the `wanted` ones.
    pub(crate) fn read(
        text: &[u8],
        path: &Path,
        time: (&str, &'static str),
        wanted: &[Wanted<'_>],
    ) -> Result<Self, HistoryError> {
        crate::input::utf8(text).map_err(|reason| HistoryError::NotUtf8 {
            path: path.to_owned(),
            column: column_at(text, reason.offset),
            reason,
        })?;
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text);
        let malformed = |e: csv::Error, width: usize| HistoryError::Malformed {
            path: path.to_owned(),
            line: e.position().map_or(0, csv::Position::line),
            width,
            reason: match e.kind() {
                csv::ErrorKind::UnequalLengths { len, .. } => format!("it has {len}"),
                _ => e.to_string(),
            },
        };
        let header = reader.headers().map_err(|e| malformed(e, 0))?.clone();
        if header.iter().all(str::is_empty) {
            return Err(HistoryError::Empty {
                path: path.to_owned(),
            });
        }
        let header_line = header.position().map_or(1, csv::Position::line);
        for (j, name) in header.iter().enumerate() {
            if let Some(i) = header.iter().take(j).position(|h| h == name) {
                return Err(HistoryError::DuplicateColumn {
                    path: path.to_owned(),
                    line: header_line,
                    column: name.to_owned(),
                    first: i + 1,
                    second: j + 1,
                });
            }
        }
        let find = |name: &str, option: &'static str| {
            header
                .iter()
                .position(|h| h == name)
                .ok_or_else(|| HistoryError::MissingColumn {
                    path: path.to_owned(),
                    line: header_line,
                    column: name.to_owned(),
                    available: header.iter().collect::<Vec<_>>().join(", "),
                    option,
                })
        };
        let it = find(time.0, time.1)?;
        let at: Vec<Option<usize>> = wanted
            .iter()
            .map(|w| match find(w.name, w.option) {
                Ok(i) => Ok(Some(i)),
                Err(e) if w.required => Err(e),
                Err(_) => Ok(None),
            })
            .collect::<Result<_, _>>()?;
        let mut rows = Vec::new();
        let mut previous: Option<f64> = None;
        let mut record = csv::StringRecord::new();
        loop {
            match reader.read_record(&mut record) {
                Ok(true) => {}
                Ok(false) => break,
                Err(e) => return Err(malformed(e, header.len())),
            }
            let line = record.position().map_or(0, csv::Position::line);
            let cell = |i: usize,
                        name: &str,
                        limit: Option<(f64, &'static str)>|
             -> Result<Option<f64>, HistoryError> {
                let text = record.get(i).unwrap_or("");
                let bad = |rule| HistoryError::Cell {
                    path: path.to_owned(),
                    line,
                    column: name.to_owned(),
                    rule,
                    text: quoted(text),
                };
                if text.is_empty() {
                    return match limit {
                        None => Err(bad("a time is required on every row")),
                        Some(_) => Ok(None),
                    };
                }
                let v: f64 = text.parse().map_err(|_| bad("a number"))?;
                if !v.is_finite() {
                    return Err(bad("finite"));
                }
                if let Some((most, rule)) = limit
                    && v.abs() > most
                {
                    return Err(bad(rule));
                }
                Ok(Some(v))
            };
            // The time is required; it is Some after the check.
            let t = cell(it, time.0, None)?.unwrap_or_default();
            let values = wanted
                .iter()
                .zip(&at)
                .map(|(w, i)| match i {
                    Some(i) => cell(*i, w.name, Some(w.limit)),
                    None => Ok(None),
                })
                .collect::<Result<Vec<_>, _>>()?;
            if let Some(prev) = previous
                && t <= prev
            {
                return Err(HistoryError::NotIncreasing {
                    path: path.to_owned(),
                    line,
                    column: time.0.to_owned(),
                    t,
                    previous: prev,
                });
            }
            previous = Some(t);
            rows.push(Row {
                line,
                t_s: t,
                values,
            });
        }
        Ok(Self {
            header: header.iter().map(str::to_owned).collect(),
            header_line,
            rows,
        })
    }
}
