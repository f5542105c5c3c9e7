//! Reading the tool's input files, bounded: a case, sweep or history file
//! must be a regular file (never a FIFO, which would block the read, nor a
//! device such as `/dev/zero`, which would never end it), it is read up to a
//! size limit and no further, and its text must be UTF-8, or the error says
//! on which line it is not.
//!
//! The limits, stated in docs/reference/command-line.md ("Limits and locks"), are far above any real file:
//! the bundled case files are 2 to 4 KiB and a 6-DOF history of a million
//! samples is about 200 MiB.

use std::io::Read;
use std::path::Path;

/// The largest case or sweep file (and `sweep.json`) read: 1 MiB.
pub const CASE_MAX_BYTES: u64 = 1 << 20;
/// The largest angle history read (`fit`, `--reference`): 256 MiB.
pub(crate) const HISTORY_MAX_BYTES: u64 = 256 << 20;
/// The largest file the tool rewrites in place (the `--readme` file, an
/// existing `summary.csv`): 64 MiB.
pub const DOCUMENT_MAX_BYTES: u64 = 64 << 20;

/// Why an input file was not read. The file is named by whoever reports it.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The operating system refused (not found, no permission, ...).
    /// Transparent: its words are the system's, said once (a message that
    /// printed them and also gave them as its source would say them twice).
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// Not a regular file.
    #[error("not a regular file (it is {kind}); give a file")]
    NotRegular {
        /// What it is: `a directory`, `a FIFO`, `a device`, ...
        kind: &'static str,
    },
    /// Larger than the limit.
    #[error("larger than the {} limit for {what}", bytes(*limit))]
    TooLarge {
        /// The limit in bytes.
        limit: u64,
        /// What the file is, e.g. `a case file`.
        what: &'static str,
    },
    /// Not UTF-8 text (where, said once, as for `Io`).
    #[error(transparent)]
    NotUtf8(#[from] NotUtf8),
}

/// Text that is not UTF-8: where the first byte that is not lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("line {line}, column {column}: {}", self.what())]
pub struct NotUtf8 {
    /// The line, from 1.
    pub(crate) line: usize,
    /// The byte's column on its line, from 1.
    pub(crate) column: usize,
    pub(crate) byte: u8,
    /// The byte's offset in the file.
    pub(crate) offset: usize,
}

impl NotUtf8 {
    /// What is wrong, without where.
    pub(crate) fn what(&self) -> String {
        format!(
            "not UTF-8 text (byte 0x{:02X}); save the file as UTF-8",
            self.byte
        )
    }
}

/// A size in the largest binary unit that divides it: `1 MiB`, `256 MiB`.
fn bytes(n: u64) -> String {
    if n >= 1 << 20 && n.is_multiple_of(1 << 20) {
        format!("{} MiB", n >> 20)
    } else if n >= 1 << 10 && n.is_multiple_of(1 << 10) {
        format!("{} KiB", n >> 10)
    } else {
        format!("{n} bytes")
    }
}

/// What a file that is not regular is, for a message.
fn kind(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_block_device() || t.is_char_device() {
            return "a device";
        }
    }
    "not a regular file"
}

/// The bytes of the regular file `path`, at most `limit` of them.
pub(crate) fn read_bytes(
    path: &Path,
    limit: u64,
    what: &'static str,
) -> Result<Vec<u8>, InputError> {
    // Checked before opening: opening a FIFO for reading blocks until a
    // writer comes.
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(InputError::NotRegular { kind: kind(&meta) });
    }
    if meta.len() > limit {
        return Err(InputError::TooLarge { limit, what });
    }
    let file = std::fs::File::open(path)?;
    // The length may have grown since: read one byte past the limit to tell.
    let mut data = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1).read_to_end(&mut data)?;
    if data.len() as u64 > limit {
        return Err(InputError::TooLarge { limit, what });
    }
    Ok(data)
}

/// The text of the regular file `path`, at most `limit` bytes of UTF-8.
pub fn read_text(path: &Path, limit: u64, what: &'static str) -> Result<String, InputError> {
    let data = read_bytes(path, limit, what)?;
    String::from_utf8(data).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        InputError::NotUtf8(not_utf8_at(e.as_bytes(), at))
    })
}

/// `data` as text, or where it is not UTF-8.
pub(crate) fn utf8(data: &[u8]) -> Result<&str, NotUtf8> {
    std::str::from_utf8(data).map_err(|e| not_utf8_at(data, e.valid_up_to()))
}

/// The line and column of byte `at` of `data`.
fn not_utf8_at(data: &[u8], at: usize) -> NotUtf8 {
    let before = &data[..at];
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    // Columns in characters: the bytes before `at` on its line are UTF-8.
    let column = std::str::from_utf8(&before[line_start..])
        .map_or(at - line_start, |s| s.chars().count())
        + 1;
    NotUtf8 {
        line: before.iter().filter(|&&b| b == b'\n').count() + 1,
        column,
        byte: data[at],
        offset: at,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_and_column_of_a_latin1_byte() {
        let e = utf8(b"t_s,alpha\n0,1\n1,caf\xe9\n").unwrap_err();
        assert_eq!(
            e,
            NotUtf8 {
                line: 3,
                column: 6,
                byte: 0xE9,
                offset: 19
            }
        );
        assert_eq!(
            e.to_string(),
            "line 3, column 6: not UTF-8 text (byte 0xE9); save the file as UTF-8"
        );
    }

    #[test]
    fn sizes_in_binary_units() {
        assert_eq!(bytes(CASE_MAX_BYTES), "1 MiB");
        assert_eq!(bytes(HISTORY_MAX_BYTES), "256 MiB");
        assert_eq!(bytes(3 << 10), "3 KiB");
        assert_eq!(bytes(1000), "1000 bytes");
    }
}
