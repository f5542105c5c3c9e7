//! A case as a TOML table, and values set on it by dotted path: what sweep
//! points, identification trials and the Python package's `with_values`
//! build their cases from.
//!
//! | function | does |
//! |---|---|
//! | [`case_table`] | a case file as a table, its deck file read in as an inline deck |
//! | [`Files::set`] | sets values at dotted paths as the case file would give them: a path that names an input file ([`FILE_FIELDS`]) is read |
//! | [`set_path`] | sets `aero.cm_alpha` (any dotted path) to a value, making the tables on the way |
//! | [`schema_check`] | whether a changed table still fits the schema (unknown keys, types) |
//!
//! # Values that name a file
//!
//! The one case field that names an input file is `aero.deck.file`, the
//! deck's CSV ([`FILE_FIELDS`]). A value set there is read as the case
//! file would read it: relative to the folder of the values' case ([`Files`]:
//! a sweep's base case's folder, a fit file's flight's case's folder, a
//! Python case's own), bounded as every deck file is, and checked by the
//! deck's rules (an error names the file, its line and column). Its grid
//! and columns then *replace* the deck's (the base's inline deck, or the
//! one its file gave, is not merged with them); the deck's `scale` and
//! `add` stay, as they stand beside `file` in a case file. The table holds
//! what was read, not the name (as a loaded case does), so that every
//! value the models run with is in it. Values at paths that name a file,
//! or a table that holds one (`aero.deck`, `aero`), are set before the
//! others, so that `aero.deck.cm[1][0]` beside `aero.deck.file` changes a
//! cell of that file's deck, whatever the order they are given in. A
//! table value that gives both a file and the deck's lists
//! (`aero.deck = { file = "...", mach = [...] }`) is refused, as in a case
//! file, and so are values at one path twice or at a path inside another
//! (`aero.deck` and `aero.deck.file`, `aero.deck.cm` and
//! `aero.deck.cm[0][1]`), whose outcome would be their order ([`inside`]).

use crate::deck::DeckSection;
use crate::input::{self, InputError};
use crate::{Case, CaseError, ValidCase, describe_toml_error, plain_message};
use flight::DeckColumn;
use std::collections::BTreeMap;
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
    /// A file a value names cannot be read or breaks a rule: the error
    /// names the field, the file, and its line where it has one.
    #[error("{0}")]
    File(CaseError),
    /// One path given twice among values set together.
    #[error("`{path}` is given twice")]
    Twice { path: String },
    /// One path inside another among values set together (`aero.deck` and
    /// `aero.deck.file`, `aero.deck.cm` and `aero.deck.cm[0][1]`): which
    /// one wins would be the order they were given in.
    #[error("`{outer}` and `{inner}`: one is inside the other; give one")]
    Nested {
        /// The path that holds the other.
        outer: String,
        /// The path inside it.
        inner: String,
    },
    /// A value names a file that was not read before, where no file may be
    /// read ([`Files::set_read`]).
    #[error("{field}: {name}: not read when the values were checked")]
    NotRead {
        /// The field, `aero.deck.file`.
        field: &'static str,
        /// The file's name as given.
        name: String,
    },
}

/// The field of a deck's CSV file.
const DECK_FILE: &str = "aero.deck.file";

/// The case fields that name an input file, read where a value is set at
/// them (module docs): the schema has one, the deck's CSV.
pub const FILE_FIELDS: &[&str] = &[DECK_FILE];

/// Whether the dotted path `inner` is inside `outer`: a part of it, or an
/// element of it (`aero.deck.file` inside `aero.deck`, `aero.deck.cm[0][1]`
/// inside `aero.deck.cm`).
pub fn inside(inner: &str, outer: &str) -> bool {
    inner
        .strip_prefix(outer)
        .is_some_and(|rest| rest.starts_with('.') || rest.starts_with('['))
}

/// Whether setting `path` may put a file name in a table: it is a field
/// that names one, or a table that holds one (`aero.deck`, `aero`, ...).
pub fn names_a_file(path: &str) -> bool {
    FILE_FIELDS
        .iter()
        .any(|f| f == &path || (f.starts_with(path) && f[path.len()..].starts_with('.')))
}

/// The keys of a deck table that a deck file gives: the grid and the
/// columns (not `scale` and `add`, which stand beside `file`).
fn deck_list_key(key: &str) -> bool {
    key == "mach" || key == "alpha_deg" || DeckColumn::from_name(key).is_some()
}

/// The files that values set on case tables name, read relative to one
/// folder, each once (module docs): a sweep reads every file its axes name
/// when it is loaded, and its points take them from here.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Files {
    folder: PathBuf,
    /// Each deck file read, by its name as a value gave it: the grid and
    /// columns it gives, as a deck table's keys.
    decks: BTreeMap<String, toml::Table>,
}

impl Files {
    /// No file read yet; files are found relative to `folder` (an empty
    /// path: the current folder).
    pub fn in_folder(folder: impl Into<PathBuf>) -> Self {
        Self {
            folder: folder.into(),
            decks: BTreeMap::new(),
        }
    }

    /// The folder files are found relative to.
    pub fn folder(&self) -> &Path {
        &self.folder
    }

    /// The files read, by name, each with the deck keys it gave, in name
    /// order (for a fingerprint).
    pub fn read(&self) -> impl Iterator<Item = (&str, &toml::Table)> {
        self.decks.iter().map(|(k, v)| (k.as_str(), v))
    }

    /// Sets `values` on the case table `table` (module docs): the paths
    /// that name a file first, each file read (or taken from an earlier
    /// read) and put in place of its name.
    pub fn set<P: AsRef<str>>(
        &mut self,
        table: &mut toml::Value,
        values: impl IntoIterator<Item = (P, toml::Value)>,
    ) -> Result<(), TableError> {
        let folder = self.folder.clone();
        let decks = &mut self.decks;
        set_values(table, values, &mut |name| {
            if let Some(read) = decks.get(name) {
                return Ok(read.clone());
            }
            let read = read_deck_file(&folder, name)?;
            decks.insert(name.to_owned(), read.clone());
            Ok(read)
        })
    }

    /// As [`Self::set`], reading nothing: a file not read before is an
    /// error (a sweep's points, whose files were read when it was loaded).
    pub fn set_read<P: AsRef<str>>(
        &self,
        table: &mut toml::Value,
        values: impl IntoIterator<Item = (P, toml::Value)>,
    ) -> Result<(), TableError> {
        set_values(table, values, &mut |name| {
            self.decks
                .get(name)
                .cloned()
                .ok_or_else(|| TableError::NotRead {
                    field: DECK_FILE,
                    name: name.to_owned(),
                })
        })
    }
}

/// The grid and columns of the deck file `name`, found relative to
/// `folder`, read and checked as a case file's deck file is.
fn read_deck_file(folder: &Path, name: &str) -> Result<toml::Table, TableError> {
    let mut section = DeckSection {
        file: Some(name.to_owned()),
        ..DeckSection::default()
    };
    section.read_file(folder).map_err(TableError::File)?;
    // The file's own rules (a cell of cm at 0 deg, the grid's order), with
    // its lines; the rules with the rest of the case are the case's.
    section.deck().map_err(TableError::File)?;
    match toml::Value::try_from(&section.data).map_err(TableError::Deck)? {
        toml::Value::Table(t) => Ok(t),
        // A struct serializes as a table.
        other => Err(TableError::Schema {
            message: format!("{DECK_FILE}: {name}: read as {}", other.type_str()),
        }),
    }
}

/// Sets `values` on `table`, the paths that name a file first, a deck
/// file's keys got from `deck` by its name; a path given twice, or inside
/// another, is refused (the one set last would undo the other).
fn set_values<P: AsRef<str>>(
    table: &mut toml::Value,
    values: impl IntoIterator<Item = (P, toml::Value)>,
    deck: &mut dyn FnMut(&str) -> Result<toml::Table, TableError>,
) -> Result<(), TableError> {
    let mut values: Vec<(P, toml::Value)> = values.into_iter().collect();
    for (i, (p, _)) in values.iter().enumerate() {
        for (q, _) in &values[..i] {
            let (p, q) = (p.as_ref(), q.as_ref());
            if p == q {
                return Err(TableError::Twice { path: p.to_owned() });
            }
            if inside(p, q) || inside(q, p) {
                let (outer, inner) = if inside(p, q) { (q, p) } else { (p, q) };
                return Err(TableError::Nested {
                    outer: outer.to_owned(),
                    inner: inner.to_owned(),
                });
            }
        }
    }
    // Stable: in their own order within each kind.
    values.sort_by_key(|(p, _)| !names_a_file(p.as_ref()));
    for (path, value) in values {
        let path = path.as_ref();
        if path == DECK_FILE {
            let toml::Value::String(name) = value else {
                return Err(TableError::Schema {
                    message: format!(
                        "{DECK_FILE}: expected a file name in quotes, got {}",
                        value.type_str()
                    ),
                });
            };
            let lists = deck(&name)?;
            let deck_table = deck_table_mut(table, path)?;
            // Replaced, not merged: the file's grid and columns alone.
            deck_table.retain(|k, _| !deck_list_key(k) && k != "file");
            deck_table.extend(lists);
            continue;
        }
        set_path(table, path, value)?;
        if names_a_file(path) {
            resolve_deck_file(table, path, deck)?;
        }
    }
    Ok(())
}

/// The deck table of the case table `table`, made where it has none;
/// `path` names the value being set in errors.
fn deck_table_mut<'a>(
    table: &'a mut toml::Value,
    path: &str,
) -> Result<&'a mut toml::Table, TableError> {
    if table.get("aero").and_then(|a| a.get("deck")).is_none() {
        set_path(table, "aero.deck", toml::Value::Table(toml::Table::new()))?;
    }
    table
        .get_mut("aero")
        .and_then(|a| a.get_mut("deck"))
        .and_then(toml::Value::as_table_mut)
        .ok_or_else(|| TableError::NotATable {
            path: path.to_owned(),
            prefix: "aero.deck".to_owned(),
        })
}

/// A deck file named inside a table value set at `path` (`aero.deck = {
/// file = "..." }`), read and put in place of its name; beside the deck's
/// lists, refused as a case file's is.
fn resolve_deck_file(
    table: &mut toml::Value,
    path: &str,
    deck: &mut dyn FnMut(&str) -> Result<toml::Table, TableError>,
) -> Result<(), TableError> {
    let Some(deck_table) = table
        .get_mut("aero")
        .and_then(|a| a.get_mut("deck"))
        .and_then(toml::Value::as_table_mut)
    else {
        return Ok(());
    };
    let Some(file) = deck_table.remove("file") else {
        return Ok(());
    };
    let toml::Value::String(name) = file else {
        return Err(TableError::Schema {
            message: format!(
                "{path}: {DECK_FILE}: expected a file name in quotes, got {}",
                file.type_str()
            ),
        });
    };
    if let Some(inline) = deck_table.keys().find(|k| deck_list_key(k)) {
        return Err(TableError::File(CaseError::Parse {
            message: format!(
                "{DECK_FILE} and aero.deck.{inline}: give the deck inline or from a file, not both"
            ),
        }));
    }
    deck_table.extend(deck(&name)?);
    Ok(())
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
    fn a_deck_file_value_replaces_the_decks_lists_keeps_its_scale_and_is_read_once() {
        let dir = std::env::temp_dir().join(format!("case-table-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("d.csv"), "mach,alpha_deg,cn\n2,0,0\n2,10,0.5\n").unwrap();
        let mut v: toml::Value = toml::from_str(
            "[aero.deck]\nmach = [3.0]\nalpha_deg = [0.0, 5.0]\ncm = [[0.0, -1.0]]\nscale = { cn = 2.0 }\n",
        )
        .unwrap();
        let mut files = Files::in_folder(&dir);
        // The cell is set after the file, whatever the order given.
        let values = [
            ("aero.deck.cn[0][1]", toml::Value::Float(0.7)),
            ("aero.deck.file", toml::Value::String("d.csv".into())),
        ];
        files.set(&mut v, values.clone()).unwrap();
        let deck = v["aero"]["deck"].as_table().unwrap();
        let mut keys: Vec<&str> = deck.keys().map(String::as_str).collect();
        keys.sort_unstable();
        assert_eq!(keys, ["alpha_deg", "cn", "mach", "scale"]);
        assert_eq!(value_at(&v, "aero.deck.mach[0]"), Some(2.0));
        assert_eq!(value_at(&v, "aero.deck.cn[0][1]"), Some(0.7));
        assert_eq!(value_at(&v, "aero.deck.scale.cn"), Some(2.0));
        assert_eq!(files.read().count(), 1);
        // Read: taken again without the file.
        std::fs::remove_file(dir.join("d.csv")).unwrap();
        let mut again = v.clone();
        files.set_read(&mut again, values).unwrap();
        assert_eq!(again, v);
        let e = files
            .set_read(
                &mut again,
                [("aero.deck.file", toml::Value::String("e.csv".into()))],
            )
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "aero.deck.file: e.csv: not read when the values were checked"
        );
        let e = files
            .set(
                &mut again,
                [("aero.deck.file", toml::Value::String("e.csv".into()))],
            )
            .unwrap_err();
        assert!(e.to_string().starts_with("aero.deck.file: "), "{e}");
        assert!(e.to_string().contains("e.csv: cannot read the deck"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_paths_that_may_name_a_file_are_the_file_field_and_its_tables() {
        for p in ["aero.deck.file", "aero.deck", "aero"] {
            assert!(names_a_file(p), "{p}");
        }
        for p in [
            "aero.deck.fil",
            "aero.de",
            "a",
            "",
            "aero.deck.file.x",
            "aero.deck.cm",
        ] {
            assert!(!names_a_file(p), "{p}");
        }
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
