//! What the tool prints, and the outputs it could not write.
//!
//! Every line the tool prints goes through here, never through
//! `println!` or `eprintln!`, which panic when the stream fails: on stdout
//! the tables, verdict lines and JSON of the commands ([`print`],
//! [`print_json`]); on stderr the messages (`tricyclic-compare: error:
//! ...`, `... note: ...`) and the summary lines of `sweep` and `merge`
//! ([`message`], [`say`]). User text in them is shown escaped
//! (`crate::text`).
//!
//! A stream that fails is an error, never a panic:
//!
//! - stdout closed by its reader (`... | head`, `EPIPE`) ends the command
//!   quietly, as before (the commands' `is_broken_pipe`);
//! - stdout that cannot take the text (`> /dev/full`, a full disk, a
//!   file-size limit) is an [`Unwritten`] error of `stdout`, which the
//!   command ends with;
//! - stderr that cannot take a message has no one left to tell: the message
//!   is dropped, the command goes on, and the process ends with the exit
//!   code of an output not written ([`OUTPUT_FAILED`]); a closed stderr
//!   (`EPIPE`) changes nothing.
//!
//! [`Unwritten`] is also the error of any output file the tool could not
//! write (the atomic writers of the `output` module, the lock, the sweep's
//! journal): whichever output failed, [`output_failed`] says so at the
//! end, and the binary exits with [`OUTPUT_FAILED`].

use crate::text;
use std::io::{self, Write};
use std::sync::atomic::{AtomicBool, Ordering};

/// The exit code of a command that could not write one of its outputs: a
/// file, stdout or stderr (a full disk, a file-size limit, `/dev/full`).
pub(crate) const OUTPUT_FAILED: u8 = 3;

/// Whether an output of this process could not be written.
static FAILED: AtomicBool = AtomicBool::new(false);

/// Whether an output (a file, stdout, stderr) of this process could not be
/// written: its exit code is then [`OUTPUT_FAILED`].
pub(crate) fn output_failed() -> bool {
    FAILED.load(Ordering::Relaxed)
}

/// An output that could not be written: which (a file's path, `stdout`),
/// what was being done, and the operating system's reason (its source).
#[derive(Debug, thiserror::Error)]
#[error("{what}: {doing}")]
pub(crate) struct Unwritten {
    what: String,
    doing: String,
    #[source]
    source: io::Error,
}

impl Unwritten {
    /// `what` (a file, shown as the user named it) could not be written,
    /// while `doing` (`cannot write`, `cannot create`), for `source`. A
    /// closed pipe aside, the process will end with [`OUTPUT_FAILED`].
    pub(crate) fn new(
        what: impl Into<String>,
        doing: impl Into<String>,
        source: io::Error,
    ) -> Self {
        if source.kind() != io::ErrorKind::BrokenPipe {
            FAILED.store(true, Ordering::Relaxed);
        }
        Self {
            what: what.into(),
            doing: doing.into(),
            source,
        }
    }

    /// `path` could not be written, for `source`.
    pub(crate) fn file(path: &std::path::Path, source: io::Error) -> Self {
        Self::new(path.display().to_string(), "cannot write", source)
    }
}

/// Writes `text` to stdout and flushes it.
fn to_stdout(text: &str) -> Result<(), Unwritten> {
    let mut out = io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| Unwritten::new("stdout", "cannot write", e))
}

/// Prints `text` on stdout: a table or lines whose line breaks are the
/// tool's own, every other hidden character escaped (user text in it
/// should go in through [`text::Shown`], which escapes its newlines too).
pub(crate) fn print(text: &str) -> Result<(), Unwritten> {
    to_stdout(&text::shown_lines(text))
}

/// Prints `line` and a newline on stdout, as [`print`].
pub(crate) fn print_line(line: &str) -> Result<(), Unwritten> {
    print(&format!("{line}\n"))
}

/// Prints the JSON text `json` on stdout, with the hidden characters JSON
/// leaves raw as their `\uXXXX` escapes: the same JSON.
pub(crate) fn print_json(json: &str) -> Result<(), Unwritten> {
    to_stdout(&text::json_shown(json))
}

/// Remembers that stderr could not take a message ([`output_failed`]),
/// but for a closed pipe.
pub(crate) fn stderr_failed(e: &io::Error) {
    if e.kind() != io::ErrorKind::BrokenPipe {
        FAILED.store(true, Ordering::Relaxed);
    }
}

/// Writes `text` to stderr; a failure is remembered ([`stderr_failed`]).
fn to_stderr(text: &str) {
    let mut err = io::stderr().lock();
    if let Err(e) = err.write_all(text.as_bytes()).and_then(|()| err.flush()) {
        stderr_failed(&e);
    }
}

/// Says `line` on stderr, as one line: every hidden character escaped,
/// its newlines too.
pub(crate) fn say(line: &str) {
    to_stderr(&format!("{}\n", text::shown(line)));
}

/// Says `text`, whose line breaks are its own (clap's usage message), on
/// stderr: every other hidden character escaped.
pub(crate) fn say_lines(text: &str) {
    to_stderr(&text::shown_lines(text));
}

/// The kind of a message on stderr.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// Something failed: a case, a file, the command.
    Error,
    /// Something the user should know, that did not fail the command (a
    /// figure not drawn, a folder another process holds).
    Note,
}

/// Says `tricyclic-compare: error: MESSAGE` (or `note:`) on stderr, as one
/// line.
pub(crate) fn message(kind: Kind, message: &str) {
    let word = match kind {
        Kind::Error => "error",
        Kind::Note => "note",
    };
    say(&format!("tricyclic-compare: {word}: {message}"));
}

/// Says the error `e` on stderr: its chain on one line, each reason once
/// ([`text::error_line`]).
pub(crate) fn error(e: &anyhow::Error) {
    message(Kind::Error, &text::error_line(e));
}
