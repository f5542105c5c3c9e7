//! TOML errors as one line: where (line, column, table), which key, and what.

/// Turns a TOML error into one line: where (line, column and the enclosing
/// table), the dotted key when the error is about a value, and what (the
/// parser's message, which names an unknown or missing key and lists the
/// expected ones).
///
/// The table is the last `[header]` at or before the error's line, so a
/// missing key, which the parser reports at the start of its table, is
/// blamed on that table and not on the one before it.
pub(super) fn describe(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim().replace('\n', " ");
    let Some(span) = e.span() else {
        return message;
    };
    let start = floor_char_boundary(text, span.start);
    let before = &text[..start];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let line = before.matches('\n').count() + 1;
    let column = before[line_start..].chars().count() + 1;
    let table = text[..line_end]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .and_then(|l| l.split(']').next())
        .map(|l| l.trim_start_matches('[').trim().to_owned());
    // A value error: the span lies after `key =` on its line.
    let this_line = &text[line_start..line_end];
    let key = this_line
        .split_once('=')
        .filter(|(k, _)| line_start + k.len() < start && !k.trim_start().starts_with('['))
        .map(|(k, _)| k.trim().trim_matches('"').to_owned())
        .filter(|k| !k.is_empty() && !k.contains(char::is_whitespace));
    let about_key = message.starts_with("missing field") || message.starts_with("unknown field");
    let what = match (&key, &table, about_key) {
        (Some(k), Some(t), false) => format!("{t}.{k}: {message}"),
        (Some(k), None, false) => format!("{k}: {message}"),
        _ => message,
    };
    match table {
        Some(t) => format!("line {line}, column {column}, in [{t}]: {what}"),
        None => format!("line {line}, column {column}: {what}"),
    }
}

/// The largest index <= `i` that is a char boundary of `s`.
fn floor_char_boundary(s: &str, i: usize) -> usize {
    let mut i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}
