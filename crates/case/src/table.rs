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
    let parts: Vec<&str> = path.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(TableError::EmptyPart {
            path: path.to_owned(),
        });
    }
    let mut cur = v;
    for (i, part) in parts.iter().enumerate() {
        let table = cur.as_table_mut().ok_or_else(|| TableError::NotATable {
            path: path.to_owned(),
            prefix: parts[..i].join("."),
        })?;
        if i + 1 == parts.len() {
            table.insert(part.to_string(), value);
            return Ok(());
        }
        cur = table
            .entry(part.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    }
    unreachable!("a path has at least one part")
}

/// The table `v` as a case, checked against the case schema (unknown keys,
/// types) but not yet validated.
pub fn schema_check(v: toml::Value) -> Result<Case, TableError> {
    v.try_into()
        .map_err(|e: toml::de::Error| TableError::Schema {
            message: plain_message(e.message()),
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
}
