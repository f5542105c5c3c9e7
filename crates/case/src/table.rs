//! A case as a TOML table, and values set on it by dotted path: what sweep
//! points, identification trials and the Python package's `with_values`
//! build their cases from.
//!
//! | function | does |
//! |---|---|
//! | [`case_table`] | a case file as a table, its deck file read in as an inline deck |
//! | [`set_path`] | sets `aero.cm_alpha` (any dotted path) to a value, making the tables on the way |
//! | [`schema_check`] | whether a changed table still fits the schema (unknown keys, types) |

use crate::input::{self, InputError};
use crate::{Case, ValidCase, describe_toml_error, plain_message};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a case could not be made into, or changed as, a table.
#[derive(Debug, Error)]
pub enum TableError {
    /// A dotted path with an empty part, `aero..cm_alpha`.
    #[error("the path `{path}` has an empty part")]
    EmptyPart { path: String },
    /// A dotted path through a value that is not a table.
    #[error("the path `{path}`: `{prefix}` is not a table")]
    NotATable {
        path: String,
        /// Its part that is not a table.
        prefix: String,
    },
    /// The case file could not be read.
    #[error("{}: cannot read the case", path.display())]
    Read {
        /// The case file.
        path: PathBuf,
        /// Why.
        #[source]
        reason: InputError,
    },
    /// The case file is not TOML, or a table does not fit the case schema:
    /// where and what.
    #[error("{message}")]
    Schema {
        /// Where and what.
        message: String,
    },
    /// An index part (`cm[0][12]`) that is not a number, or past the end of
    /// its list, or into a value that is not a list.
    #[error("the path `{path}`: `{prefix}` {reason}")]
    Index {
        path: String,
        /// The part up to the index.
        prefix: String,
        /// What is wrong.
        reason: String,
    },
    /// The base case's deck could not be written as a table.
    #[error("the base case's deck as a table")]
    Deck(#[source] toml::ser::Error),
}

/// The case file `path` (already loaded as `valid`) as a TOML table, with
/// its deck file read in (`inline_deck_file`): what sweep points and
/// identification trials set their values on.
pub fn case_table(path: &Path, valid: &ValidCase) -> Result<toml::Value, TableError> {
    let text = input::read_text(path, input::CASE_MAX_BYTES, "a case file").map_err(|reason| {
        TableError::Read {
            path: path.to_owned(),
            reason,
        }
    })?;
    let mut table: toml::Value = toml::from_str(&text).map_err(|e| TableError::Schema {
        message: format!("{}: {}", path.display(), describe_toml_error(&text, &e)),
    })?;
    inline_deck_file(&mut table, valid)?;
    Ok(table)
}

/// A base case's deck file, read into the base as the inline deck it
/// holds, so that every point (and the fingerprint) has the deck's values
/// themselves and no point reads the file again.
fn inline_deck_file(base: &mut toml::Value, valid: &ValidCase) -> Result<(), TableError> {
    let names_a_file = base
        .get("aero")
        .and_then(|a| a.get("deck"))
        .is_some_and(|d| d.get("file").is_some());
    let (true, Some(deck)) = (names_a_file, &valid.aero.deck) else {
        return Ok(());
    };
    let inline = toml::Value::try_from(deck).map_err(TableError::Deck)?;
    // The base is a valid case: it has an [aero] table.
    if let Some(aero) = base.get_mut("aero").and_then(toml::Value::as_table_mut) {
        aero.insert("deck".to_owned(), inline);
    }
    Ok(())
}

/// Sets `path` in the table `v` to `value`, creating the tables on the way.
pub fn set_path(v: &mut toml::Value, path: &str, value: toml::Value) -> Result<(), TableError> {
    let parts = split(path)?;
    let mut cur = v;
    for (i, (key, indices)) in parts.iter().enumerate() {
        let prefix = || parts_text(&parts[..i]);
        let table = cur.as_table_mut().ok_or_else(|| TableError::NotATable {
            path: path.to_owned(),
            prefix: prefix(),
        })?;
        let last = i + 1 == parts.len();
        if indices.is_empty() {
            if last {
                table.insert((*key).to_string(), value);
                return Ok(());
            }
            cur = table
                .entry((*key).to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            continue;
        }
        // A list's element: the list must be there, and the index in it.
        let mut at = table.get_mut(*key).ok_or_else(|| TableError::Index {
            path: path.to_owned(),
            prefix: parts_text(&parts[..=i]),
            reason: "indexes a list the case does not have".to_owned(),
        })?;
        for (n, &index) in indices.iter().enumerate() {
            // The path up to this index: the parts before, the key, the
            // indices before.
            let here = || {
                let mut upto = parts[..=i].to_vec();
                upto[i].1.truncate(n);
                parts_text(&upto)
            };
            let list = at.as_array_mut().ok_or_else(|| TableError::Index {
                path: path.to_owned(),
                prefix: here(),
                reason: "is not a list".to_owned(),
            })?;
            let len = list.len();
            at = list.get_mut(index).ok_or_else(|| TableError::Index {
                path: path.to_owned(),
                prefix: here(),
                reason: format!("has {len} entries: index {index} is past its end"),
            })?;
        }
        if last {
            *at = value;
            return Ok(());
        }
        cur = at;
    }
    unreachable!("a path has at least one part")
}

/// The number at `path` (dotted, with list indices) in `v`, if there is
/// one.
pub fn value_at(v: &toml::Value, path: &str) -> Option<f64> {
    let mut cur = v;
    for (key, indices) in split(path).ok()? {
        cur = cur.get(key)?;
        for index in indices {
            cur = cur.get(index)?;
        }
    }
    match cur {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(n) => Some(*n as f64),
        _ => None,
    }
}

/// A path's parts: each key with its list indices (`cm[0][12]`).
type Parts<'a> = Vec<(&'a str, Vec<usize>)>;

/// Splits a dotted path into its parts, refusing empty ones and indices
/// that are not numbers.
fn split(path: &str) -> Result<Parts<'_>, TableError> {
    path.split('.')
        .map(|part| {
            let (key, rest) = part.split_at(part.find('[').unwrap_or(part.len()));
            if key.is_empty() {
                return Err(TableError::EmptyPart {
                    path: path.to_owned(),
                });
            }
            let mut indices = Vec::new();
            let mut rest = rest;
            while !rest.is_empty() {
                let bad = || TableError::Index {
                    path: path.to_owned(),
                    prefix: part.to_owned(),
                    reason: "has an index that is not [N], N a whole number".to_owned(),
                };
                let inner = rest.strip_prefix('[').ok_or_else(bad)?;
                let close = inner.find(']').ok_or_else(bad)?;
                indices.push(inner[..close].parse::<usize>().map_err(|_| bad())?);
                rest = &inner[close + 1..];
            }
            Ok((key, indices))
        })
        .collect()
}

/// Parts written back as a path.
fn parts_text(parts: &[(&str, Vec<usize>)]) -> String {
    parts
        .iter()
        .map(|(k, ix)| {
            format!(
                "{k}{}",
                ix.iter().map(|i| format!("[{i}]")).collect::<String>()
            )
        })
        .collect::<Vec<_>>()
        .join(".")
}

/// The table `v` as a case, checked against the case schema (unknown keys,
/// types) but not yet validated.
pub fn schema_check(v: toml::Value) -> Result<Case, TableError> {
    schema_value(v)
}

/// The table `v` as a `T` (a case, a sweep file), or why not, naming the
/// dotted path of the value at fault (`vehicle.ix: invalid type: string
/// "abc", expected f64`; `vehicle: unknown field ...` for a key the table
/// has no place for): a table from no file has no line to cite.
pub fn schema_value<T: serde::de::DeserializeOwned>(v: toml::Value) -> Result<T, TableError> {
    serde_path_to_error::deserialize(v).map_err(|e: serde_path_to_error::Error<toml::de::Error>| {
        let path = e.path().to_string();
        let what = plain_message(e.inner().message());
        TableError::Schema {
            message: if path == "." || path.is_empty() {
                what
            } else {
                format!("{path}: {what}")
            },
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_path_makes_its_tables_and_refuses_empty_parts_and_values_on_the_way() {
        let mut v = toml::Value::Table(toml::Table::new());
        set_path(&mut v, "aero.cm_alpha", toml::Value::Float(-30.0)).unwrap();
        assert_eq!(v["aero"]["cm_alpha"].as_float(), Some(-30.0));
        let e = set_path(&mut v, "aero..x", toml::Value::Float(1.0)).unwrap_err();
        assert_eq!(e.to_string(), "the path `aero..x` has an empty part");
        let e = set_path(&mut v, "aero.cm_alpha.x", toml::Value::Float(1.0)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the path `aero.cm_alpha.x`: `aero.cm_alpha` is not a table"
        );
    }

    #[test]
    fn a_path_indexes_lists_of_lists_and_names_an_index_past_the_end() {
        let mut v: toml::Value = toml::from_str(
            "[aero.deck]\ncm = [[0.0, 1.0], [0.0, 2.0]]\nadd = { cm_magnus = [0.5, 4.0] }\n",
        )
        .unwrap();
        set_path(&mut v, "aero.deck.cm[1][0]", toml::Value::Float(7.0)).unwrap();
        assert_eq!(value_at(&v, "aero.deck.cm[1][0]"), Some(7.0));
        assert_eq!(value_at(&v, "aero.deck.cm[0][1]"), Some(1.0));
        set_path(
            &mut v,
            "aero.deck.add.cm_magnus[1]",
            toml::Value::Float(40.0),
        )
        .unwrap();
        assert_eq!(value_at(&v, "aero.deck.add.cm_magnus[1]"), Some(40.0));
        let e = set_path(&mut v, "aero.deck.cm[1][5]", toml::Value::Float(1.0)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the path `aero.deck.cm[1][5]`: `aero.deck.cm[1]` has 2 entries: index 5 is past its end"
        );
        let e = set_path(&mut v, "aero.deck.cn[0]", toml::Value::Float(1.0)).unwrap_err();
        assert!(
            e.to_string()
                .contains("indexes a list the case does not have"),
            "{e}"
        );
        let e = set_path(&mut v, "aero.deck.cm[x]", toml::Value::Float(1.0)).unwrap_err();
        assert!(e.to_string().contains("not [N]"), "{e}");
        assert_eq!(value_at(&v, "aero.deck.cm[9][0]"), None);
    }
}
