//! User text as the tool shows it, on the terminal and on the pages.
//!
//! A case's description, a file's path, a fit file's flight or a message
//! that quotes them is the user's text: a newline in it would start a
//! second, forged message line, an escape sequence would be obeyed by the
//! terminal, a NUL printed as it is, and a bidirectional override would
//! reorder what follows it on the screen. Wherever such text is shown (the
//! messages on stderr, the tables and verdict lines on stdout, the HTML
//! pages), the characters of [`is_hidden`] are written escaped, as Rust's
//! `escape_debug` spells them (`\n`, `\0`, `\u{1b}`, `\u{202e}`), never
//! raw; every other character, ordinary non-ASCII text (é, Greek, CJK)
//! included, is shown as it is.
//!
//! The data files (summary.json, the CSV files) keep the user's text as
//! it is: JSON escapes what it must, and a CSV cell is quoted.

use std::borrow::Cow;
use std::fmt::{self, Write as _};

/// Whether `c` is shown escaped: a control character (C0, DEL, C1), a
/// bidirectional formatting character (the embeddings and overrides
/// U+202A-U+202E, the isolates U+2066-U+2069, the marks U+200E, U+200F
/// and U+061C), or a line or paragraph separator (U+2028, U+2029, which
/// start a line where they are honoured).
pub(crate) fn is_hidden(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}'
                | '\u{200e}'
                | '\u{200f}'
                | '\u{061c}'
                | '\u{2028}'
                | '\u{2029}'
        )
}

/// Writes `c` escaped, as `escape_debug` spells it.
fn escape_into(out: &mut impl fmt::Write, c: char) -> fmt::Result {
    let debug = c.escape_debug();
    // Every character of `is_hidden` is escaped by `escape_debug` (a test
    // holds it); the Unicode escape stands in should one not be.
    if debug.len() > 1 {
        write!(out, "{debug}")
    } else {
        write!(out, "{}", c.escape_unicode())
    }
}

/// `text` with `hidden` characters escaped, borrowed when it has none.
fn escaped(text: &str, hidden: impl Fn(char) -> bool) -> Cow<'_, str> {
    if !text.chars().any(&hidden) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        if hidden(c) {
            // Writing to a String cannot fail.
            let _ = escape_into(&mut out, c);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// `text` as one line: every character of [`is_hidden`] escaped, the
/// newline and the tab too. For a message, a table cell, a page.
pub(crate) fn shown(text: &str) -> Cow<'_, str> {
    escaped(text, is_hidden)
}

/// `text` whose line breaks are the tool's own (a table, a help text):
/// every character of [`is_hidden`] escaped but the newline. User text in
/// it goes in through [`Shown`], so that its own newlines are escaped.
pub(crate) fn shown_lines(text: &str) -> Cow<'_, str> {
    escaped(text, |c| c != '\n' && is_hidden(c))
}

/// A JSON text with every character of [`is_hidden`] that JSON leaves raw
/// (DEL, C1, the bidirectional characters; JSON escapes C0 itself) as its
/// `\uXXXX` escape: the same JSON value, safe on a terminal. Such a
/// character can only be inside a string, where the escape means it.
pub(crate) fn json_shown(json: &str) -> Cow<'_, str> {
    let hidden = |c: char| c != '\n' && is_hidden(c);
    if !json.chars().any(hidden) {
        return Cow::Borrowed(json);
    }
    let mut out = String::with_capacity(json.len() + 16);
    for c in json.chars() {
        if hidden(c) {
            // Every hidden character is in the Basic Multilingual Plane,
            // one `\uXXXX`. Writing to a String cannot fail.
            let _ = write!(out, "\\u{:04x}", u32::from(c));
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// User text in a `format!`: written as [`shown`] writes it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Shown<'a>(pub(crate) &'a str);

impl fmt::Display for Shown<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            if is_hidden(c) {
                escape_into(f, c)?;
            } else {
                f.write_char(c)?;
            }
        }
        Ok(())
    }
}

/// An error as one line: its chain joined by `: `, as `{:#}` joins it,
/// but with each reason said once. A cause that the message before it
/// already ends with (an error that prints its source and also gives it as
/// its source) is left out, and a message that the next cause begins with
/// (a context that repeats the file and the verb of the error it wraps)
/// gives way to that cause.
pub(crate) fn error_line(e: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in e.chain() {
        let text = cause.to_string();
        match parts.last_mut() {
            Some(last) if last.ends_with(&text) => {}
            Some(last) if text.starts_with(&format!("{last}: ")) => *last = text,
            _ => parts.push(text),
        }
    }
    parts.join(": ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hidden_characters_are_escaped_as_escape_debug_spells_them() {
        assert_eq!(shown("a\nb"), "a\\nb");
        assert_eq!(shown("\u{1b}[31mred"), "\\u{1b}[31mred");
        assert_eq!(shown("nul\0"), "nul\\0");
        assert_eq!(shown("\u{202e}txt.exe"), "\\u{202e}txt.exe");
        assert_eq!(shown("tab\there"), "tab\\there");
        assert_eq!(
            shown("\u{7f}\u{85}\u{9f}\u{2066}\u{2069}\u{200e}\u{200f}\u{61c}\u{2028}\u{2029}"),
            "\\u{7f}\\u{85}\\u{9f}\\u{2066}\\u{2069}\\u{200e}\\u{200f}\\u{61c}\\u{2028}\\u{2029}"
        );
        for c in (0..=0x10ffff_u32)
            .filter_map(char::from_u32)
            .filter(|&c| is_hidden(c))
        {
            assert!(
                c.escape_debug().len() > 1,
                "{:x} is not escaped",
                u32::from(c)
            );
        }
    }

    #[test]
    fn ordinary_text_is_shown_as_it_is() {
        let text = "café, αβγ, 中文, \"quoted\" and C:\\path, 🚀";
        assert!(matches!(shown(text), Cow::Borrowed(_)));
        assert_eq!(shown(text), text);
        assert_eq!(Shown(text).to_string(), text);
    }

    #[test]
    fn lines_keep_their_breaks_and_escape_the_rest() {
        assert_eq!(shown_lines("a\u{1b}b\nc\td\n"), "a\\u{1b}b\nc\\td\n");
        assert_eq!(
            format!("case {}\n", Shown("x\ny")),
            "case x\\ny\n",
            "user text in a table escapes its own newline"
        );
    }

    #[test]
    fn json_keeps_its_value_and_escapes_what_it_leaves_raw() {
        let value = "\u{7f}\u{202e}x\u{1b}";
        let json = serde_json::to_string(&value).unwrap();
        let safe = json_shown(&json);
        assert!(!safe.chars().any(is_hidden), "{safe}");
        assert_eq!(serde_json::from_str::<String>(&safe).unwrap(), value);
    }

    #[test]
    fn an_error_chain_says_each_reason_once() {
        let io = std::io::Error::from(std::io::ErrorKind::NotFound);
        let text = io.to_string();
        #[derive(Debug, thiserror::Error)]
        #[error("{0}")]
        struct Twice(#[from] std::io::Error);
        let e = anyhow::Error::new(Twice(io)).context("s0/sweep.json: cannot read");
        assert_eq!(
            error_line(&e),
            format!("s0/sweep.json: cannot read: {text}")
        );
        let e = anyhow::anyhow!("x.csv: cannot write: disk full")
            .context("x.csv: cannot write")
            .context("the run");
        assert_eq!(error_line(&e), "the run: x.csv: cannot write: disk full");
    }
}
